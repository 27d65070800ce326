//! Landmarks: props (facts, or values "none of a variable's facts") that
//! every plan makes true at some point, and orderings between them, for
//! the landmark heuristics (`crate::heuristics::landmark_sum`).
//!
//! | factory | file | finds | omits relative to Fast Downward |
//! |---|---|---|---|
//! | `lm_rhw()` | [`rhw`] | goal facts; shared needed props of first achievers (greedy-necessary orderings); domain-transition-graph cut values (natural); disjunctive landmarks of one predicate, 2 to 4 props (greedy-necessary); natural orderings to landmarks unreachable before | the "effect always happens" test for conditional effects; landmark ids follow our order, not its hash-set order |
//! | `lm_reasonable_orders_hps(F)` | [`reasonable`] | `F`'s landmarks plus reasonable orderings (Hoffmann, Porteous, Sebastia 2004) | the same conditional-effect test |
//!
//! Both run on the finite-domain view of [`fdr`]: the translator's
//! variables, from [`crate::task::Task::fact_var`], and its mutex groups,
//! from [`crate::task::Task::mutex_groups`]. On a hand-built task without
//! them every fact is a binary variable and only facts of one variable
//! are mutex, which finds fewer landmarks and orderings.

pub mod fdr;
pub mod graph;
pub mod reasonable;
pub mod rhw;

use std::fmt;

pub use fdr::{Fdr, Prop};
pub use graph::{Landmark, LandmarkGraph, Ordering};

use crate::task::Task;

/// A landmark factory named in a configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LandmarkFactoryKind {
    /// `lm_rhw()`.
    Rhw,
    /// `lm_reasonable_orders_hps(lm_rhw())`.
    RhwReasonable,
}

impl fmt::Display for LandmarkFactoryKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LandmarkFactoryKind::Rhw => f.write_str("lm_rhw()"),
            LandmarkFactoryKind::RhwReasonable => f.write_str("lm_reasonable_orders_hps(lm_rhw())"),
        }
    }
}

/// A task's landmark graph with the finite-domain view it is stated in.
#[derive(Clone, Debug)]
pub struct Landmarks {
    pub fdr: Fdr,
    pub graph: LandmarkGraph,
}

/// Runs the factory `kind` on `task`.
pub fn build(kind: LandmarkFactoryKind, task: &Task) -> Landmarks {
    let fdr = Fdr::new(task);
    let mut graph = rhw::lm_rhw(task, &fdr);
    if kind == LandmarkFactoryKind::RhwReasonable {
        reasonable::add_reasonable_orders(&fdr, &mut graph);
    }
    Landmarks { fdr, graph }
}
