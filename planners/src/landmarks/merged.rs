//! `lm_merged([F1, F2, ...])`: the union of several factories' landmark
//! graphs, as Fast Downward's `LandmarkFactoryMerged` builds it.
//!
//! First every simple landmark of the graphs, in graph order, the first
//! graph's copy (with its achievers) winning; then every disjunctive
//! landmark none of whose props is already in a landmark; then every
//! ordering whose two ends have a match in the merged graph (a simple
//! landmark its prop's simple landmark, a disjunctive one the merged
//! disjunctive landmark holding all its props), the strongest type
//! winning between two landmarks.

use super::graph::LandmarkGraph;

/// The merged graph of `graphs`.
pub(crate) fn merge(graphs: &[LandmarkGraph]) -> LandmarkGraph {
    let mut merged = LandmarkGraph::new();
    for g in graphs {
        for id in g.ids() {
            let lm = g.landmark(id);
            if !lm.disjunctive && merged.simple(lm.props[0]).is_none() {
                let new = merged.add(lm.props.clone(), lm.in_goal);
                *merged.landmark_mut(new) = lm.clone();
            }
        }
    }
    for g in graphs {
        for id in g.ids() {
            let lm = g.landmark(id);
            let taken = lm
                .props
                .iter()
                .any(|&p| merged.simple(p).is_some() || merged.disjunctive_with(p).is_some());
            if lm.disjunctive && !taken {
                let new = merged.add(lm.props.clone(), lm.in_goal);
                *merged.landmark_mut(new) = lm.clone();
            }
        }
    }
    for g in graphs {
        for from in g.ids() {
            let Some(new_from) = matching(&merged, g, from) else {
                continue;
            };
            for (&to, &t) in g.children(from) {
                if let Some(new_to) = matching(&merged, g, to) {
                    merged.add_ordering(new_from, new_to, t);
                }
            }
        }
    }
    merged
}

/// The landmark of `merged` that landmark `id` of `g` is.
fn matching(merged: &LandmarkGraph, g: &LandmarkGraph, id: usize) -> Option<usize> {
    let lm = g.landmark(id);
    if !lm.disjunctive {
        return merged.simple(lm.props[0]);
    }
    let node = merged.disjunctive_with(lm.props[0])?;
    lm.props
        .iter()
        .all(|&p| merged.disjunctive_with(p) == Some(node))
        .then_some(node)
}
