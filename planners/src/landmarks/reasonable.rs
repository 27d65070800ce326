//! `lm_reasonable_orders_hps(F)`: the landmarks of factory `F` plus
//! reasonable orderings approximated as Hoffmann, Porteous and Sebastia
//! (JAIR 2004, "Ordered Landmarks in Planning") do, Fast Downward's
//! `LandmarkFactoryReasonableOrdersHPS`.
//!
//! For every simple landmark `A`: if `A` is a goal, every other simple
//! landmark `B` that interferes with it is ordered `B ->r A`; otherwise
//! the candidates are the natural (or stronger) predecessors `P != A` of
//! the landmarks `A` is greedy-necessarily ordered before, with all their
//! natural ancestors, and each candidate that interferes with `A` is
//! ordered before it. `B` interferes with `A` when `A` and `B` are mutex,
//! or every operator that achieves `A` also has an unconditional effect
//! `E` (on another variable) with `E` mutex with `B`.
//!
//! Differences from Fast Downward: its test for conditional effects that
//! always fire (a disjunction of conditions covering a whole domain) is
//! not done, so such effects never count as shared effects.

use std::collections::BTreeSet;

use rustc_hash::FxHashMap;

use super::fdr::{Fdr, Prop};
use super::graph::{LandmarkGraph, Ordering};

/// Adds the reasonable orderings to `graph` (see the module documentation).
pub(crate) fn add_reasonable_orders(fdr: &Fdr, graph: &mut LandmarkGraph) {
    let mut shared_effects: FxHashMap<Prop, Vec<Prop>> = FxHashMap::default();
    let ids = graph.ids();
    for &node in &ids {
        let lm = graph.landmark(node);
        if lm.disjunctive {
            continue;
        }
        let a = lm.props[0];
        let candidates: Vec<usize> = if lm.in_goal {
            ids.clone()
        } else {
            let mut set = BTreeSet::new();
            for (&child, &t) in graph.children(node) {
                if t < Ordering::GreedyNecessary {
                    continue;
                }
                for (&parent, &pt) in graph.parents(child) {
                    if graph.landmark(parent).disjunctive {
                        continue;
                    }
                    if pt >= Ordering::Natural && parent != node {
                        set.insert(parent);
                        collect_ancestors(graph, parent, &mut set);
                    }
                }
            }
            set.into_iter().collect()
        };
        for other in candidates {
            if other == node || graph.landmark(other).disjunctive {
                continue;
            }
            let b = graph.landmark(other).props[0];
            if interferes(fdr, &mut shared_effects, b, a) {
                graph.add_ordering(other, node, Ordering::Reasonable);
            }
        }
    }
}

fn collect_ancestors(graph: &LandmarkGraph, node: usize, set: &mut BTreeSet<usize>) {
    let mut stack = vec![node];
    while let Some(n) = stack.pop() {
        for (&p, &t) in graph.parents(n) {
            if t >= Ordering::Natural && set.insert(p) {
                stack.push(p);
            }
        }
    }
}

/// Whether achieving `b` before `a` forces achieving `b` again: Fast
/// Downward's `interferes(a, b)` for simple landmarks, which orders `a`
/// before `b`.
fn interferes(fdr: &Fdr, cache: &mut FxHashMap<Prop, Vec<Prop>>, a: Prop, b: Prop) -> bool {
    if a == b {
        return false;
    }
    if fdr.is_mutex(a, b) {
        return true;
    }
    let shared = cache.entry(a).or_insert_with(|| shared_effects(fdr, a));
    shared
        .iter()
        .any(|&e| e != a && e != b && fdr.is_mutex(e, b))
}

/// The unconditional effects on other variables than `a`'s that every
/// operator achieving `a` has, sorted.
fn shared_effects(fdr: &Fdr, a: Prop) -> Vec<Prop> {
    let v = fdr.var(a);
    let mut shared: Option<Vec<Prop>> = None;
    for &o in &fdr.achievers[a as usize] {
        let mut effects: Vec<Prop> = fdr.ops[o.index()]
            .effects
            .iter()
            .filter(|e| e.cond.is_empty() && fdr.var(e.prop) != v)
            .map(|e| e.prop)
            .collect();
        effects.sort_unstable();
        let s = match shared {
            None => effects,
            Some(s) => s
                .into_iter()
                .filter(|p| effects.binary_search(p).is_ok())
                .collect(),
        };
        if s.is_empty() {
            return s;
        }
        shared = Some(s);
    }
    shared.unwrap_or_default()
}
