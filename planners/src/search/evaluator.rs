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

use crate::config::{CostType, HeuristicKind, SearchConfig};
use crate::heuristics::{self, HValue, Heuristic, HeuristicError};
use crate::search::registry::StateId;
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
    /// A state that lazy search reopens: the open-list evaluators, and
    /// preferred operators from the path-dependent heuristics only. Fast
    /// Downward's lazy search evaluates without asking for preferred
    /// operators, so a heuristic whose value it has cached for the state
    /// (every heuristic but the path-dependent ones, whose cache entry a
    /// transition marks dirty) returns that value and no preferred
    /// operators.
    Reopened,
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
    /// Indices of the path-dependent heuristics.
    path_dependent: Vec<usize>,
}

/// Copies of a task with the operator costs that the heuristics of a
/// configuration see (`eval_modify_costs(H, cost_type=...)`) and that its
/// search sums (`cost_type=`), for the cost types that change some cost.
#[derive(Clone, Debug, Default)]
pub(crate) struct CostTasks {
    adapted: Vec<(CostType, Task)>,
}

impl CostTasks {
    /// The copies `config` needs for `task`.
    pub(crate) fn for_config(task: &Task, config: &SearchConfig) -> CostTasks {
        let mut adapted: Vec<(CostType, Task)> = Vec::new();
        let types = config
            .heuristics
            .iter()
            .chain(&config.preferred)
            .map(|h| h.cost_type())
            .chain([config.options.cost_type]);
        // As in Fast Downward, `plusone` on a task whose operators all
        // cost 1 leaves the costs at 1.
        let unit_cost = task.operators().iter().all(|o| o.cost == 1);
        for ct in types {
            if unit_cost && ct == CostType::PlusOne {
                continue;
            }
            let changes = task.operators().iter().any(|o| ct.adjust(o.cost) != o.cost);
            if changes && !adapted.iter().any(|(c, _)| *c == ct) {
                let t = task.with_adjusted_costs(|c| ct.adjust(c));
                adapted.push((ct, t));
            }
        }
        CostTasks { adapted }
    }

    /// `task` with costs seen as `ct` (`task` itself if that changes
    /// nothing).
    pub(crate) fn get<'a>(&'a self, task: &'a Task, ct: CostType) -> &'a Task {
        self.adapted
            .iter()
            .find(|(c, _)| *c == ct)
            .map_or(task, |(_, t)| t)
    }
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
        let path_dependent = (0..n)
            .filter(|&i| heuristics[i].is_path_dependent())
            .collect();
        Evaluators {
            path_dependent,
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
        Self::for_config_with(task, None, config)
    }

    /// Like [`Evaluators::for_config`], with the cost-adapted copies of
    /// `task` the configuration's heuristics need (see [`CostTasks`]);
    /// without them every heuristic sees `task`'s costs.
    pub(crate) fn for_config_with(
        task: &'h Task,
        costs: Option<&'h CostTasks>,
        config: &SearchConfig,
    ) -> Result<Self, HeuristicError> {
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
            .map(|&k| {
                let t = costs.map_or(task, |c| c.get(task, k.cost_type()));
                heuristics::create(k, t)
            })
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

    /// Tells the path-dependent heuristics that the search starts in
    /// `state`, registered as `id`.
    pub fn notify_initial(&mut self, id: StateId, state: StateRef<'_>) {
        for &i in &self.path_dependent {
            self.heuristics[i].notify_initial(id, state);
        }
    }

    /// Tells the path-dependent heuristics that the search follows `op`
    /// from `parent` to `child`.
    pub fn notify_transition(
        &mut self,
        parent: StateId,
        parent_state: StateRef<'_>,
        op: OpId,
        child: StateId,
        child_state: StateRef<'_>,
    ) {
        for &i in &self.path_dependent {
            self.heuristics[i].notify_transition(parent, parent_state, op, child, child_state);
        }
    }

    /// The landmark graph size of the first landmark heuristic.
    pub fn landmark_stats(&self) -> Option<crate::planner::LandmarkStats> {
        self.heuristics.iter().find_map(|h| h.landmark_stats())
    }

    /// Whether some heuristic is path-dependent.
    pub fn has_path_dependent(&self) -> bool {
        !self.path_dependent.is_empty()
    }

    /// [`Evaluators::evaluate`] of the registered state `id`.
    pub fn evaluate_at(&mut self, id: StateId, state: StateRef<'_>, want: Want) -> bool {
        for &i in &self.path_dependent {
            self.heuristics[i].set_state_id(id);
        }
        self.evaluate(state, want)
    }

    /// Evaluates `state`; returns true iff an open-list evaluator computed
    /// in this call says it is a dead end. Path-dependent heuristics
    /// evaluate the state last named to them (see
    /// [`Evaluators::evaluate_at`]).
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
            let pref = self.is_preferred[i]
                && collect
                && (want != Want::Reopened || self.heuristics[i].is_path_dependent());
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::search::test_support::{chain, roads};

    fn costs(task: &Task, ct: CostType) -> Vec<Cost> {
        let config = SearchConfig::parse(&format!(
            "astar(eval_modify_costs(hmax(), cost_type={}))",
            ct.name()
        ))
        .expect("parses");
        let tasks = CostTasks::for_config(task, &config);
        let t = tasks.get(task, ct);
        t.operators().iter().map(|o| o.cost).collect()
    }

    #[test]
    fn plusone_keeps_unit_costs_at_one_as_fast_downward_does() {
        let unit = chain(3);
        assert_eq!(costs(&unit, CostType::PlusOne), [1, 1, 1, 1]);
        assert_eq!(costs(&unit, CostType::One), [1, 1, 1, 1]);
        let mixed = roads(&["a", "b"], &[("a", "b", 3), ("b", "a", 1)], "a", "b");
        assert_eq!(costs(&mixed, CostType::PlusOne), [4, 2]);
        assert_eq!(costs(&mixed, CostType::One), [1, 1]);
        assert_eq!(costs(&mixed, CostType::Normal), [3, 1]);
    }
}
