//! Heuristics: estimates of the cost from a state to the nearest goal state.
//!
//! One interface ([`Heuristic`]), one file per implementation, as in Fast
//! Downward. Each implementation's module documentation says whether it is
//! admissible, consistent and safe, whether it computes preferred operators,
//! and which paper it follows.
//!
//! Heuristics are pure: they read the [`Task`] they were built for and a
//! borrowed state, and keep only scratch memory between calls.
//!
//! | heuristic | file | admissible | consistent | safe | preferred operators | paper |
//! |---|---|---|---|---|---|---|
//! | `blind()` | `blind` | yes | yes | yes | no | — |
//! | `goalcount()` | `goalcount` | no | no | yes | no | — |
//! | `hmax()` | `hmax` | yes | yes | yes | no | Bonet & Geffner 2001 |
//! | `add()` | `hadd` | no | no | yes | no | Bonet & Geffner 2001 |
//! | `ff()` | `ff` | no | no | yes | yes (helpful actions) | Hoffmann & Nebel 2001 |
//! | `lmcut()` | `lmcut` | yes | no | yes | no | Helmert & Domshlak 2009 |
//! | `landmark_sum(F, pref)` | `landmark_sum` | no | no | yes | with `pref=true` | Richter, Helmert & Westphal 2008 |
//! | `landmark_cost_partitioning(F, cost_partitioning)` | `landmark_cp` | yes | no | yes | no | Karpas & Domshlak 2009 |
//! | `bfws_novelty()` (native only; the engine `bfws()`) | `novelty` | no | no | yes | no | Lipovetzky & Geffner 2017 |
//!
//! `landmark_sum`, `landmark_cost_partitioning` and `bfws_novelty` are path-dependent: it keeps per-state data that the
//! search feeds through [`Heuristic::notify_initial`] and
//! [`Heuristic::notify_transition`], and reads it for the state named by
//! [`Heuristic::set_state_id`]. `eval_modify_costs(H, cost_type=one)`
//! builds `H` on a copy of the task with unit costs.
//!
//! The four relaxation heuristics share `relaxed`: the delete relaxation
//! laid out in flat arrays once per task, and a Dijkstra-like exploration
//! over a radix heap. Constructors allocate everything; `evaluate` does
//! not allocate (its buffers keep their capacity between calls).

mod blind;
mod ff;
mod goalcount;
mod hadd;
mod hmax;
mod landmark_cp;
mod landmark_sum;
mod lmcut;
mod novelty;
mod relaxed;

use crate::config::HeuristicKind;
use crate::state::StateId;
use crate::state::StateRef;
use crate::task::{Cost, OpId, Task};

pub use blind::Blind;
pub use ff::Ff;
pub use goalcount::GoalCount;
pub use hadd::HAdd;
pub use hmax::HMax;
pub use landmark_cp::LandmarkCostPartitioning;
pub use landmark_sum::LandmarkSum;
pub use lmcut::LmCut;

/// The value of a heuristic in a state: a finite estimate, or a proof that
/// no goal state is reachable from it (a dead end, h = infinity).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum HValue {
    /// An estimate of the cost to reach a goal.
    Finite(Cost),
    /// No goal state is reachable.
    DeadEnd,
}

impl HValue {
    /// The estimate, or `None` for a dead end.
    pub fn finite(self) -> Option<Cost> {
        match self {
            HValue::Finite(c) => Some(c),
            HValue::DeadEnd => None,
        }
    }

    /// Whether this is a dead end.
    pub fn is_dead_end(self) -> bool {
        self == HValue::DeadEnd
    }
}

/// A state evaluator.
pub trait Heuristic {
    /// The Fast Downward name of the heuristic (`lmcut`, `ff`, ...).
    fn name(&self) -> &'static str;

    /// Evaluates `state`. When `want_preferred` is true and the heuristic
    /// supports preferred operators, it also records them for
    /// [`Heuristic::preferred_operators`].
    fn evaluate(&mut self, state: StateRef<'_>, want_preferred: bool) -> HValue;

    /// The preferred operators (operators applicable in the state) found by
    /// the last call to [`Heuristic::evaluate`] with `want_preferred`; empty
    /// for heuristics that compute none.
    fn preferred_operators(&self) -> &[OpId] {
        &[]
    }

    /// The size of the heuristic's landmark graph, for a landmark
    /// heuristic.
    fn landmark_stats(&self) -> Option<crate::landmarks::LandmarkStats> {
        None
    }

    /// Whether the value depends on the paths the search found to a state
    /// (then the search must call the `notify_*` methods and
    /// [`Heuristic::set_state_id`]).
    fn is_path_dependent(&self) -> bool {
        false
    }

    /// Names the registered state the next [`Heuristic::evaluate`] is for.
    fn set_state_id(&mut self, _id: StateId) {}

    /// The search starts in `state`, registered as `id`.
    fn notify_initial(&mut self, _id: StateId, _state: StateRef<'_>) {}

    /// The search follows `op` from `parent` to `child` (before it
    /// evaluates `child`, also when `child` was seen before).
    fn notify_transition(
        &mut self,
        _parent: StateId,
        _parent_state: StateRef<'_>,
        _op: OpId,
        _child: StateId,
        _child_state: StateRef<'_>,
    ) {
    }
}

/// Errors raised when a heuristic cannot be built for a task.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum HeuristicError {
    /// The heuristic does not support a feature the task uses (LM-cut and
    /// conditional effects, as in Fast Downward).
    #[error("heuristic {heuristic}() does not support {feature}")]
    Unsupported {
        /// The heuristic's name.
        heuristic: &'static str,
        /// The task's feature it lacks.
        feature: &'static str,
    },
}

/// Builds the heuristic named by `kind` for `task`.
///
/// Fails only for `lmcut()`, and the landmark heuristics with `lm_hm`, on
/// a task with conditional effects, which they do not support (as in Fast
/// Downward).
pub fn create<'t>(
    kind: HeuristicKind,
    task: &'t Task,
) -> Result<Box<dyn Heuristic + 't>, HeuristicError> {
    if let HeuristicKind::LandmarkSum { factory, .. }
    | HeuristicKind::LandmarkCostPartitioning { factory, .. } = kind
    {
        if !factory.supports_conditional_effects() && task.has_conditional_effects() {
            return Err(HeuristicError::Unsupported {
                heuristic: kind.name(),
                feature: "conditional effects with lm_hm (Fast Downward refuses them too)",
            });
        }
    }
    Ok(match kind {
        HeuristicKind::Blind => Box::new(Blind::new(task)),
        HeuristicKind::GoalCount => Box::new(GoalCount::new(task)),
        HeuristicKind::HMax => Box::new(HMax::new(task)),
        HeuristicKind::Add => Box::new(HAdd::new(task)),
        HeuristicKind::Ff => Box::new(Ff::new(task)),
        HeuristicKind::LmCut => Box::new(LmCut::new(task)?),
        HeuristicKind::LandmarkSum { factory, pref, .. } => {
            Box::new(LandmarkSum::new(task, factory, pref))
        }
        HeuristicKind::LandmarkCostPartitioning {
            factory, method, ..
        } => Box::new(LandmarkCostPartitioning::new(task, factory, method)),
        HeuristicKind::BfwsNovelty => Box::new(novelty::BfwsNovelty::new(task)),
        HeuristicKind::CostAdapted { of, .. } => return create(of.kind(), task),
    })
}

/// Builders of tiny hand-made tasks for the unit tests.
#[cfg(test)]
pub(crate) mod testing {
    use crate::task::{Cost, Fact, FactId, Operator, Task, TaskParts};

    fn facts(l: &[u32]) -> Vec<FactId> {
        let mut v: Vec<FactId> = l.iter().map(|&f| FactId(f)).collect();
        v.sort();
        v.dedup();
        v
    }

    /// An operator named `name` with the given fact numbers.
    pub(crate) fn op(name: &str, pre: &[u32], add: &[u32], del: &[u32], cost: Cost) -> Operator {
        Operator {
            action: name.to_string(),
            args: vec![],
            pre: facts(pre),
            add: facts(add),
            del: facts(del),
            cond_effects: vec![],
            cost,
        }
    }

    /// A task over facts `f0 .. f{n-1}`.
    pub(crate) fn task(
        num_facts: u32,
        operators: Vec<Operator>,
        init: &[u32],
        goal: &[u32],
    ) -> Task {
        let t = Task::from_parts(TaskParts {
            facts: (0..num_facts)
                .map(|i| Fact {
                    predicate: format!("f{i}"),
                    args: vec![],
                    negated: false,
                })
                .collect(),
            operators,
            init: facts(init),
            goal: facts(goal),
            uses_action_costs: true,
            fact_var: Vec::new(),
            mutex_groups: Vec::new(),
        });
        debug_assert_eq!(t.check(), Ok(()));
        t
    }

    // The hand-checked tasks below are shared by the unit tests of every
    // heuristic. Operator `oK` is `OpId(K - 1)`; `opt` is the optimal plan
    // cost. Each test file repeats the derivation of its own values.

    /// Facts a=0 b=1 c=2 d=3, init {a}, goal {c, d};
    /// o1: a -> b (1), o2: a -> c (1), o3: b -> d (1).
    ///
    /// h-max 2, h-add 3, FF 3, LM-cut 3, opt 3, blind 1, goal count 2.
    pub(crate) fn chain_and_fork() -> Task {
        task(
            4,
            vec![
                op("o1", &[0], &[1], &[], 1),
                op("o2", &[0], &[2], &[], 1),
                op("o3", &[1], &[3], &[], 1),
            ],
            &[0],
            &[2, 3],
        )
    }

    /// Facts a=0 p=1 g1=2 g2=3 g3=4, init {a}, goal {g1, g2, g3};
    /// o1: a -> p (2), o2: p -> g1 (1), o3: a -> g1 (2), o4: p -> g2 (1),
    /// o5: p -> g3 (1).
    ///
    /// All differ: h-max 3, LM-cut 5, opt 5 (o1 o2 o4 o5), FF 6 (h-add
    /// prefers o3 for g1), h-add 8.
    pub(crate) fn shared_prefix() -> Task {
        task(
            5,
            vec![
                op("o1", &[0], &[1], &[], 2),
                op("o2", &[1], &[2], &[], 1),
                op("o3", &[0], &[2], &[], 2),
                op("o4", &[1], &[3], &[], 1),
                op("o5", &[1], &[4], &[], 1),
            ],
            &[0],
            &[2, 3, 4],
        )
    }

    /// Facts a=0 b=1 g=2, init {a}, goal {b, g}; o1: a -> b (1). Nothing
    /// adds g: every relaxation heuristic reports a dead end.
    pub(crate) fn dead_end() -> Task {
        task(3, vec![op("o1", &[0], &[1], &[], 1)], &[0], &[1, 2])
    }

    /// Facts a=0 b=1 c=2 g=3, init {a}, goal `goal`;
    /// o1: pre {a}, add {b}, when {c} add {g} (1); o2: a -> c (1).
    ///
    /// Relaxed operators: o1 a -> b, o1' {a, c} -> g, o2 a -> c.
    /// Goal {b, g}: h-max 2, h-add 3, FF 2 (o1 counted once), opt 2.
    /// Goal {g}: h-max 2, h-add 2, FF 2, opt 2.
    pub(crate) fn conditional(goal: &[u32]) -> Task {
        let mut o1 = op("o1", &[0], &[1], &[], 1);
        o1.cond_effects.push(crate::task::ConditionalEffect {
            condition: vec![FactId(2)],
            add: vec![FactId(3)],
            del: vec![],
        });
        task(4, vec![o1, op("o2", &[0], &[2], &[], 1)], &[0], goal)
    }

    /// Facts a=0 b=1 g=2 h=3, init {a}, goal {h};
    /// o1: a -> b (0), o2: b -> g (1), o3: g -> h (0).
    ///
    /// h-max, h-add, FF, LM-cut and opt are all 1; blind is 0.
    pub(crate) fn zero_cost() -> Task {
        task(
            4,
            vec![
                op("o1", &[0], &[1], &[], 0),
                op("o2", &[1], &[2], &[], 1),
                op("o3", &[2], &[3], &[], 0),
            ],
            &[0],
            &[3],
        )
    }

    /// Facts a=0 b=1 c=2 g=3, init {a}, goal {g};
    /// o1: {} -> b (2), o2: a -> c (1), o3: {b, c} -> g (1).
    ///
    /// h-max 3, h-add 4, FF 4, LM-cut 4, opt 4.
    pub(crate) fn no_preconditions() -> Task {
        task(
            4,
            vec![
                op("o1", &[], &[1], &[], 2),
                op("o2", &[0], &[2], &[], 1),
                op("o3", &[1, 2], &[3], &[], 1),
            ],
            &[0],
            &[3],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{op, task};
    use super::*;
    use crate::state::State;
    use crate::task::ConditionalEffect;

    #[test]
    fn create_builds_every_kind_under_its_fast_downward_name() {
        let t = task(2, vec![op("o", &[0], &[1], &[], 1)], &[0], &[1]);
        let s = State::initial(&t);
        for kind in HeuristicKind::ALL {
            let mut h = create(kind, &t).expect("a STRIPS task supports every heuristic");
            assert_eq!(h.name(), kind.name());
            assert_eq!(h.evaluate(s.as_ref(), false), HValue::Finite(1));
        }
    }

    #[test]
    fn create_refuses_lmcut_with_conditional_effects() {
        let mut o = op("o", &[0], &[], &[], 1);
        o.cond_effects.push(ConditionalEffect {
            condition: vec![],
            add: vec![crate::task::FactId(1)],
            del: vec![],
        });
        let t = task(2, vec![o], &[0], &[1]);
        let err = create(HeuristicKind::LmCut, &t).err();
        assert_eq!(
            err,
            Some(HeuristicError::Unsupported {
                heuristic: "lmcut",
                feature: "conditional effects"
            })
        );
        assert_eq!(
            err.map(|e| e.to_string()).as_deref(),
            Some("heuristic lmcut() does not support conditional effects")
        );
        assert!(create(HeuristicKind::Ff, &t).is_ok());
    }
}
