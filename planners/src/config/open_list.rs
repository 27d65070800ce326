//! The open lists and evaluators of Fast Downward's generic engines
//! `eager(OPEN, ...)` and `lazy(OPEN, ...)`: `single`, `tiebreaking`,
//! `alt` and `type_based`, over the evaluators `g()`, `sum([...])`,
//! `weight(E, w)` and the heuristics.
//!
//! These are configuration values only; `crate::search` builds the queues
//! they describe. `Display` writes Fast Downward's syntax with every
//! option that differs from its default.

use std::fmt;

use super::HeuristicKind;
use crate::task::Cost;

/// An evaluator of an open list.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Evaluator {
    /// A heuristic.
    H(HeuristicKind),
    /// `g()`: the path cost (in the search's cost type).
    G,
    /// `sum([E, ...])`: infinite when one term is.
    Sum(Vec<Evaluator>),
    /// `weight(E, w)`: `w` times `E`, infinite when `E` is.
    Weight(Box<Evaluator>, Cost),
}

/// `random_seed=-1`: Fast Downward's global random number generator.
pub const GLOBAL_SEED: i64 = -1;

/// An open list of `eager(...)` or `lazy(...)`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum OpenListKind {
    /// `single(E, pref_only=P)`: by `E`'s value, FIFO among equal values.
    Single {
        /// The evaluator `E`.
        eval: Evaluator,
        /// Only entries reached by a preferred operator.
        pref_only: bool,
    },
    /// `tiebreaking([E1, E2, ...], pref_only=P, unsafe_pruning=U)`: by
    /// the values compared lexicographically, FIFO among equal ones.
    TieBreaking {
        /// The evaluators, most significant first.
        evals: Vec<Evaluator>,
        /// Only entries reached by a preferred operator.
        pref_only: bool,
        /// `unsafe_pruning=`: prune states the first evaluator calls dead
        /// ends. Every heuristic of this planner is safe, so this changes
        /// nothing here; it is kept for printing.
        unsafe_pruning: bool,
    },
    /// `alt([L1, L2, ...], boost=B)`: takes turns between the sublists.
    Alt {
        /// The sublists.
        sublists: Vec<OpenListKind>,
        /// Priority boost of the `pref_only` sublists on progress.
        boost: i64,
    },
    /// `type_based([E1, ...], random_seed=S)`: buckets of equal values,
    /// a random bucket and a random entry of it per removal (Xie, Müller,
    /// Holte and Imai 2014).
    TypeBased {
        /// The evaluators whose values make an entry's type.
        evals: Vec<Evaluator>,
        /// [`GLOBAL_SEED`] or a seed of the list's own generator.
        seed: i64,
    },
}

impl Evaluator {
    /// Calls `f` on each heuristic of the evaluator, left to right.
    pub fn for_each_heuristic(&self, f: &mut impl FnMut(HeuristicKind)) {
        match self {
            Evaluator::H(h) => f(*h),
            Evaluator::G => {}
            Evaluator::Sum(terms) => terms.iter().for_each(|t| t.for_each_heuristic(f)),
            Evaluator::Weight(e, _) => e.for_each_heuristic(f),
        }
    }
}

impl OpenListKind {
    /// Calls `f` on each heuristic of the open list's evaluators, in the
    /// order they are written.
    pub fn for_each_heuristic(&self, f: &mut impl FnMut(HeuristicKind)) {
        match self {
            OpenListKind::Single { eval, .. } => eval.for_each_heuristic(f),
            OpenListKind::TieBreaking { evals, .. } | OpenListKind::TypeBased { evals, .. } => {
                evals.iter().for_each(|e| e.for_each_heuristic(f))
            }
            OpenListKind::Alt { sublists, .. } => {
                sublists.iter().for_each(|s| s.for_each_heuristic(f))
            }
        }
    }

    /// The distinct heuristics of the open list, in the order written.
    pub fn heuristics(&self) -> Vec<HeuristicKind> {
        let mut out: Vec<HeuristicKind> = Vec::new();
        self.for_each_heuristic(&mut |h| {
            if !out.contains(&h) {
                out.push(h);
            }
        });
        out
    }
}

fn list<T: fmt::Display>(items: &[T]) -> String {
    let v: Vec<String> = items.iter().map(|i| i.to_string()).collect();
    v.join(", ")
}

impl fmt::Display for Evaluator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Evaluator::H(h) => write!(f, "{h}"),
            Evaluator::G => f.write_str("g()"),
            Evaluator::Sum(terms) => write!(f, "sum([{}])", list(terms)),
            Evaluator::Weight(e, w) => write!(f, "weight({e}, {w})"),
        }
    }
}

impl fmt::Display for OpenListKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let pref = |p: bool| if p { ", pref_only=true" } else { "" };
        match self {
            OpenListKind::Single { eval, pref_only } => {
                write!(f, "single({eval}{})", pref(*pref_only))
            }
            OpenListKind::TieBreaking {
                evals,
                pref_only,
                unsafe_pruning,
            } => {
                let unsafe_ = if *unsafe_pruning {
                    ""
                } else {
                    ", unsafe_pruning=false"
                };
                write!(
                    f,
                    "tiebreaking([{}]{}{unsafe_})",
                    list(evals),
                    pref(*pref_only)
                )
            }
            OpenListKind::Alt { sublists, boost } => {
                let b = if *boost == 0 {
                    String::new()
                } else {
                    format!(", boost={boost}")
                };
                write!(f, "alt([{}]{b})", list(sublists))
            }
            OpenListKind::TypeBased { evals, seed } => {
                let s = if *seed == GLOBAL_SEED {
                    String::new()
                } else {
                    format!(", random_seed={seed}")
                };
                write!(f, "type_based([{}]{s})", list(evals))
            }
        }
    }
}
