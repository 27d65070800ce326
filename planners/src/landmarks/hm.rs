//! `lm_hm(m=1)`: the h^m landmarks of Keyder, Richter and Helmert ("Sound
//! and Complete Landmarks for And/Or Graphs", ECAI 2010) for m = 1, Fast
//! Downward's `LandmarkFactoryHM` with `m=1`.
//!
//! A fixpoint over the relaxed planning graph, as in h^1 (= h^max):
//! each reached prop `p` keeps `LM(p)`, the props every relaxed path to
//! it makes true, as the intersection over its achievers `o` of
//! `pre(o)` and the `LM` of those preconditions; an operator's
//! "postcondition" is its effects plus its preconditions on variables it
//! does not change. An achiever that does not have `p` among its own
//! landmarks is a *first achiever* of `p`, and the preconditions shared by
//! all first achievers are greedy-necessarily ordered before `p`. The
//! landmarks are the goal props and their `LM`; after dropping from each
//! `LM(p)` what its greedy-necessary predecessors and the `LM` of its
//! other landmarks already imply (in prop order, as Fast Downward does),
//! the rest are natural orderings.
//!
//! What it finds, next to `lm_rhw()`: the same kind of simple landmarks
//! and orderings from the relaxation, with first achievers from the
//! fixpoint, but no disjunctive landmarks and none from the domain
//! transition graphs; with m = 1 there are no conjunctive landmarks.
//! Conditional effects are read as unconditional, as in Fast Downward,
//! which is why the landmark heuristics refuse `lm_hm` on tasks that have
//! them. Operators within one layer of the fixpoint are taken in operator
//! order, where Fast Downward iterates a hash map; the fixpoint, and so
//! the landmarks and orderings, do not depend on that order.

use super::fdr::{Fdr, Prop};
use super::graph::{LandmarkGraph, Ordering};
use crate::task::{OpId, Task};

/// Per prop: the fixpoint's data.
#[derive(Clone, Debug, Default)]
struct Entry {
    reached: bool,
    /// `LM(p)` without `p`, sorted.
    landmarks: Vec<Prop>,
    /// The preconditions every first achiever has, sorted.
    pre_landmarks: Vec<Prop>,
    first_achievers: Vec<OpId>,
}

/// Builds the h^1 landmark graph of `task`.
pub(crate) fn lm_hm1(task: &Task, fdr: &Fdr) -> LandmarkGraph {
    let mut table = fixpoint(fdr);
    let goals: Vec<Prop> = task
        .goal()
        .iter()
        .map(|g| fdr.fact_prop[g.index()])
        .collect();
    let mut graph = LandmarkGraph::new();
    let mut all: Vec<Prop> = Vec::new();
    for &g in &goals {
        all.extend_from_slice(&table[g as usize].landmarks);
        all.push(g);
        add_node(&mut graph, &table, g, true);
    }
    all.sort_unstable();
    all.dedup();
    for &p in &all {
        add_node(&mut graph, &table, p, false);
    }
    reduce(&mut table, &all);
    for &to in &all {
        let to_node = graph.simple(to);
        let e = &table[to as usize];
        let froms = e
            .pre_landmarks
            .iter()
            .map(|&p| (p, Ordering::GreedyNecessary))
            .chain(e.landmarks.iter().map(|&p| (p, Ordering::Natural)));
        for (from, t) in froms {
            if let (Some(f), Some(to)) = (graph.simple(from), to_node) {
                graph.add_ordering(f, to, t);
            }
        }
    }
    for id in graph.ids() {
        let p = graph.landmark(id).props[0];
        graph.landmark_mut(id).possible_achievers = fdr.achievers[p as usize].clone();
    }
    graph
}

fn add_node(graph: &mut LandmarkGraph, table: &[Entry], p: Prop, goal: bool) {
    if graph.simple(p).is_none() {
        let id = graph.add(vec![p], goal);
        graph.landmark_mut(id).first_achievers = table[p as usize].first_achievers.clone();
    }
}

/// Removes from each `LM(p)` of the landmarks `all` (in prop order) its
/// greedy-necessary predecessors and the `LM` of its other landmarks.
fn reduce(table: &mut [Entry], all: &[Prop]) {
    for &p in all {
        let e = &table[p as usize];
        let mut remove = e.pre_landmarks.clone();
        for &q in &e.landmarks {
            remove.extend_from_slice(&table[q as usize].landmarks);
        }
        remove.sort_unstable();
        remove.dedup();
        table[p as usize]
            .landmarks
            .retain(|x| remove.binary_search(x).is_err());
    }
}

/// An operator of the fixpoint: sorted preconditions and postcondition.
struct PmOp {
    pre: Vec<Prop>,
    post: Vec<Prop>,
}

fn pm_ops(fdr: &Fdr) -> Vec<PmOp> {
    fdr.ops
        .iter()
        .map(|op| {
            let mut pre = op.pre.clone();
            pre.sort_unstable();
            pre.dedup();
            let mut post: Vec<Prop> = op.effects.iter().map(|e| e.prop).collect();
            let changed: Vec<u32> = post.iter().map(|&p| fdr.var(p)).collect();
            post.extend(pre.iter().filter(|&&p| !changed.contains(&fdr.var(p))));
            post.sort_unstable();
            post.dedup();
            PmOp { pre, post }
        })
        .collect()
}

/// The fixpoint (see the module documentation), layer by layer: the
/// operators whose preconditions are reached or whose preconditions'
/// landmarks changed are applied in the next layer.
fn fixpoint(fdr: &Fdr) -> Vec<Entry> {
    let ops = pm_ops(fdr);
    let n = fdr.num_props();
    let mut table: Vec<Entry> = vec![Entry::default(); n];
    let mut users: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut unsatisfied: Vec<usize> = ops.iter().map(|o| o.pre.len()).collect();
    for (o, op) in ops.iter().enumerate() {
        for &p in &op.pre {
            users[p as usize].push(o);
        }
    }
    let mut next = vec![false; ops.len()];
    for &p in &fdr.init {
        table[p as usize].reached = true;
        for &o in &users[p as usize] {
            unsatisfied[o] -= 1;
        }
    }
    for (o, &u) in unsatisfied.iter().enumerate() {
        next[o] = u == 0;
    }
    while next.iter().any(|&t| t) {
        let current = std::mem::replace(&mut next, vec![false; ops.len()]);
        for (o, op) in ops.iter().enumerate().filter(|&(o, _)| current[o]) {
            let mut lms: Vec<Prop> = op.pre.clone();
            for &q in &op.pre {
                lms.extend_from_slice(&table[q as usize].landmarks);
            }
            lms.sort_unstable();
            lms.dedup();
            for &p in &op.post {
                let e = &mut table[p as usize];
                let changed = if !e.reached {
                    e.reached = true;
                    e.landmarks = lms.clone();
                    e.pre_landmarks = op.pre.clone();
                    e.first_achievers.push(OpId(o as u32));
                    for &u in &users[p as usize] {
                        unsatisfied[u] -= 1;
                        next[u] |= unsatisfied[u] == 0;
                    }
                    false
                } else {
                    let before = e.landmarks.len();
                    e.landmarks.retain(|x| lms.binary_search(x).is_ok());
                    if lms.binary_search(&p).is_err() {
                        if !e.first_achievers.contains(&OpId(o as u32)) {
                            e.first_achievers.push(OpId(o as u32));
                        }
                        e.pre_landmarks.retain(|x| op.pre.binary_search(x).is_ok());
                    }
                    e.landmarks.len() != before
                };
                if changed {
                    for &u in &users[p as usize] {
                        next[u] |= unsatisfied[u] == 0;
                    }
                }
            }
        }
    }
    for e in &mut table {
        e.first_achievers.sort_unstable();
    }
    table
}
