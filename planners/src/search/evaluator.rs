//! The heuristics one search uses, and the roles they play.
//!
//! A configuration names heuristics in two roles: open-list evaluators
//! (`lazy_greedy([ff(), goalcount()], ...)`) and preferred-operator sources
//! (`preferred=[ff()]`). [`Evaluators`] holds each distinct heuristic once,
//! so `lazy_greedy([ff()], preferred=[ff()])` computes FF once per state and
//! takes both the value and the helpful actions from that computation
//! (Fast Downward builds two FF objects for this string and computes FF
//! twice; the values are the same).
//!
//! Dead ends: a state is pruned when an open-list evaluator says it is one.
//! Every heuristic of this crate is safe (infinite only on states from
//! which no goal is reachable), which is what makes pruning sound; as in
//! Fast Downward, preferred-only heuristics do not prune.
//!
//! Invariant: `values()[i]` is the value of heuristic `i` in the state last
//! passed to [`Evaluators::evaluate`], for every heuristic that call
//! evaluated.

use crate::config::{HeuristicKind, SearchConfig};
use crate::heuristics::{self, HValue, Heuristic, HeuristicError};
use crate::state::StateRef;
use crate::task::{Cost, OpId, Task};

/// Which heuristics an evaluation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Want {
    /// The open-list evaluators (a newly generated state of eager search).
    Values,
    /// The preferred-operator sources, with their preferred operators (an
    /// expanded state of eager search).
    Preferred,
    /// Both (an expanded state of lazy search).
    Both,
}

/// See the module documentation.
pub struct Evaluators<'h> {
    heuristics: Vec<Box<dyn Heuristic + 'h>>,
    /// Per heuristic: whether it is an open-list evaluator.
    is_open: Vec<bool>,
    /// Per heuristic: whether its preferred operators are used.
    is_preferred: Vec<bool>,
    open: Vec<usize>,
    values: Vec<HValue>,
    preferred_ops: Vec<OpId>,
    /// `mark[op] == stamp` iff `op` is in `preferred_ops`.
    mark: Vec<u32>,
    stamp: u32,
}

impl<'h> Evaluators<'h> {
    /// Heuristics `heuristics`, of which those with indices in `open` feed
    /// the open list and those in `preferred` give preferred operators.
    /// `num_ops` is the task's operator count.
    pub fn new(
        heuristics: Vec<Box<dyn Heuristic + 'h>>,
        open: &[usize],
        preferred: &[usize],
        num_ops: usize,
    ) -> Evaluators<'h> {
        let n = heuristics.len();
        let mut is_open = vec![false; n];
        let mut is_preferred = vec![false; n];
        for &i in open {
            is_open[i] = true;
        }
        for &i in preferred {
            is_preferred[i] = true;
        }
        Evaluators {
            heuristics,
            is_open,
            is_preferred,
            open: open.to_vec(),
            values: vec![HValue::Finite(0); n],
            preferred_ops: Vec::new(),
            mark: vec![0; num_ops],
            stamp: 0,
        }
    }

    /// Builds the heuristics `config` names for `task`, each kind once.
    pub fn for_config(task: &'h Task, config: &SearchConfig) -> Result<Self, HeuristicError> {
        let mut kinds: Vec<HeuristicKind> = Vec::new();
        let index = |k: HeuristicKind, kinds: &mut Vec<HeuristicKind>| {
            if let Some(i) = kinds.iter().position(|&x| x == k) {
                i
            } else {
                kinds.push(k);
                kinds.len() - 1
            }
        };
        let open: Vec<usize> = config
            .heuristics
            .iter()
            .map(|&k| index(k, &mut kinds))
            .collect();
        let preferred: Vec<usize> = config
            .preferred
            .iter()
            .map(|&k| index(k, &mut kinds))
            .collect();
        let heuristics = kinds
            .iter()
            .map(|&k| heuristics::create(k, task))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Evaluators::new(
            heuristics,
            &open,
            &preferred,
            task.operators().len(),
        ))
    }

    /// Indices of the open-list evaluators, in configuration order (with
    /// repetitions if the configuration repeats a heuristic).
    pub fn open(&self) -> &[usize] {
        &self.open
    }

    /// Whether some evaluator supplies preferred operators.
    pub fn uses_preferred(&self) -> bool {
        self.is_preferred.iter().any(|&p| p)
    }

    /// Evaluates `state`; returns true iff an open-list evaluator computed
    /// in this call says it is a dead end.
    pub fn evaluate(&mut self, state: StateRef<'_>, want: Want) -> bool {
        let collect = want != Want::Values;
        if collect {
            self.stamp = self.stamp.wrapping_add(1);
            if self.stamp == 0 {
                // The stamp wrapped: old marks could collide with it.
                self.mark.iter_mut().for_each(|m| *m = 0);
                self.stamp = 1;
            }
            self.preferred_ops.clear();
        }
        let mut dead = false;
        for i in 0..self.heuristics.len() {
            let open = self.is_open[i] && want != Want::Preferred;
            let pref = self.is_preferred[i] && collect;
            if !open && !pref {
                continue;
            }
            let v = self.heuristics[i].evaluate(state, pref);
            self.values[i] = v;
            if open && v.is_dead_end() {
                dead = true;
            }
            if pref && !v.is_dead_end() {
                for &op in self.heuristics[i].preferred_operators() {
                    let m = &mut self.mark[op.index()];
                    if *m != self.stamp {
                        *m = self.stamp;
                        self.preferred_ops.push(op);
                    }
                }
            }
        }
        dead
    }

    /// The values of the last evaluation, indexed by heuristic.
    pub fn values(&self) -> &[HValue] {
        &self.values
    }

    /// Overwrites the value of heuristic `i` (a cached value, when a
    /// reopened state is reinserted without evaluating it again).
    pub fn set_value(&mut self, i: usize, v: HValue) {
        self.values[i] = v;
    }

    /// The preferred operators of the last evaluation that collected them.
    pub fn preferred_ops(&self) -> &[OpId] {
        &self.preferred_ops
    }

    /// Whether `op` is among [`Evaluators::preferred_ops`].
    #[inline]
    pub fn is_preferred_op(&self, op: OpId) -> bool {
        self.mark[op.index()] == self.stamp && self.stamp != 0
    }

    /// The value of the first open-list evaluator, if finite.
    pub fn first_value(&self) -> Option<Cost> {
        self.open.first().and_then(|&i| self.values[i].finite())
    }

    /// The heuristics' names, indexed like [`Evaluators::values`].
    pub fn names(&self) -> Vec<&'static str> {
        self.heuristics.iter().map(|h| h.name()).collect()
    }

    /// The number of heuristics.
    pub fn len(&self) -> usize {
        self.heuristics.len()
    }

    /// Whether there are no heuristics.
    pub fn is_empty(&self) -> bool {
        self.heuristics.is_empty()
    }
}
