//! `lm_zg()`: the landmarks of Zhu and Givan ("Landmark Extraction via
//! Planning Graph Propagation", ICAPS 2003 Doctoral Consortium), Fast
//! Downward's `LandmarkFactoryZhuGivan`.
//!
//! Label propagation over the relaxed planning graph: every prop of the
//! initial state is labelled with itself; layer by layer, an applicable
//! operator gives each prop it may add (a conditional effect when its
//! condition is reached) the union of the labels of its preconditions and
//! of the effect's condition, and a prop keeps the intersection of what
//! its achievers give it, plus itself, until no label changes. The labels
//! of a goal prop in the last layer are landmarks (every relaxed plan,
//! hence every plan, makes them true before the goal), each naturally
//! ordered before the goal.
//!
//! What it finds, next to `lm_rhw()`: only simple landmarks, only natural
//! orderings to goals (no greedy-necessary ones, no orderings between
//! non-goal landmarks), and no landmarks from the domain transition
//! graphs; but it handles conditional effects exactly in the relaxation.
//! When a goal prop is unreachable even relaxed, the graph is that goal
//! alone, with no achiever, which the landmark heuristics read as a dead
//! end. Landmark ids follow our goal and prop order where Fast Downward
//! iterates hash sets; the sets and orderings are the same.

use super::fdr::{Fdr, Prop};
use super::graph::{LandmarkGraph, Ordering};
use super::rhw::compute_achievers;
use crate::task::Task;

/// Builds the Zhu/Givan landmark graph of `task`.
pub(crate) fn lm_zg(task: &Task, fdr: &Fdr) -> LandmarkGraph {
    let labels = propagate(fdr);
    let mut graph = LandmarkGraph::new();
    let goals: Vec<Prop> = task
        .goal()
        .iter()
        .map(|g| fdr.fact_prop[g.index()])
        .collect();
    if let Some(&g) = goals.iter().find(|&&g| labels[g as usize].is_empty()) {
        graph.add(vec![g], true);
        return graph;
    }
    for &g in &goals {
        let goal_node = match graph.simple(g) {
            Some(id) => {
                graph.landmark_mut(id).in_goal = true;
                id
            }
            None => graph.add(vec![g], true),
        };
        for &p in &labels[g as usize] {
            if p == g {
                continue;
            }
            let node = match graph.simple(p) {
                Some(id) => id,
                None => graph.add(vec![p], false),
            };
            graph.add_ordering(node, goal_node, Ordering::Natural);
        }
    }
    compute_achievers(fdr, &mut graph);
    graph
}

/// The labels of every prop at the fixpoint (sorted; empty for a prop
/// not reached).
fn propagate(fdr: &Fdr) -> Vec<Vec<Prop>> {
    let n = fdr.num_props();
    // Operators to look at again when a prop's label changes: those with
    // it in a precondition or an effect condition.
    let mut triggers: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut triggered = vec![false; fdr.ops.len()];
    for (o, op) in fdr.ops.iter().enumerate() {
        for &p in op.pre.iter().chain(op.effects.iter().flat_map(|e| &e.cond)) {
            triggers[p as usize].push(o);
        }
        // Operators without preconditions are applied in the first layer.
        triggered[o] = op.pre.is_empty();
    }
    let mut current: Vec<Vec<Prop>> = vec![Vec::new(); n];
    for &p in &fdr.init {
        current[p as usize] = vec![p];
        for &o in &triggers[p as usize] {
            triggered[o] = true;
        }
    }
    loop {
        let mut next = current.clone();
        let mut next_triggered = vec![false; fdr.ops.len()];
        let mut changed = false;
        for (o, op) in fdr.ops.iter().enumerate() {
            if !triggered[o] || op.pre.iter().any(|&p| current[p as usize].is_empty()) {
                continue;
            }
            let pre_labels = union(&current, &op.pre);
            for e in &op.effects {
                let target = &mut next[e.prop as usize];
                if target.len() == 1 || e.cond.iter().any(|&c| current[c as usize].is_empty()) {
                    continue;
                }
                let mut given = union(&current, &e.cond);
                given.extend_from_slice(&pre_labels);
                given.sort_unstable();
                given.dedup();
                if narrow(target, &given, e.prop) {
                    changed = true;
                    for &t in &triggers[e.prop as usize] {
                        next_triggered[t] = true;
                    }
                }
            }
        }
        current = next;
        triggered = next_triggered;
        if !changed {
            return current;
        }
    }
}

/// The union of the labels of `props`, sorted.
fn union(labels: &[Vec<Prop>], props: &[Prop]) -> Vec<Prop> {
    let mut out: Vec<Prop> = props
        .iter()
        .flat_map(|&p| labels[p as usize].iter().copied())
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// Intersects the label `target` of `prop` with `given` (the label of a
/// first reach is `given` itself), keeping `prop`; true if it changed.
fn narrow(target: &mut Vec<Prop>, given: &[Prop], prop: Prop) -> bool {
    let before = target.len();
    if target.is_empty() {
        *target = given.to_vec();
    } else {
        target.retain(|p| given.binary_search(p).is_ok());
    }
    if let Err(i) = target.binary_search(&prop) {
        target.insert(i, prop);
    }
    target.len() != before
}
