//! Admissible lower bounds on the cost of every plan of a task, to say how
//! far a satisficing plan may be from the optimum.
//!
//! [`initial_lower_bound`] evaluates admissible heuristics on the initial
//! state of a ground task and keeps the largest value: every plan costs at
//! least that much, so a plan of cost `c` is within `c - bound` of the
//! optimum. The heuristics, cheapest first:
//!
//! - `lmcut()` (Helmert & Domshlak 2009), on tasks without conditional
//!   effects; `hmax()` on the others, which LM-cut does not support;
//! - with [`BoundOptions::landmarks`], also
//!   `landmark_cost_partitioning(lm_rhw(), cost_partitioning=optimal)`
//!   (Karpas & Domshlak 2009), whose landmark generation costs more (about
//!   twenty times LM-cut's evaluation on IPC blocksworld and depots); it
//!   is skipped when that estimate would pass the deadline. Neither
//!   evaluation can be interrupted once started.
//!
//! Each heuristic is one evaluation of one state, computed on the same
//! ground task the search plans on ([`lower_bound`] grounds a parsed task
//! as the native planner does, so a plan of another backend gets the bound
//! of the same PDDL).

use std::time::{Duration, Instant};

use crate::config::CostPartitioning;
use crate::heuristics::{HMax, HValue, Heuristic, LandmarkCostPartitioning, LmCut};
use crate::landmarks::LandmarkFactoryKind;
use crate::pddl::ast::{Domain, Problem};
use crate::planner::{Limits, PlanError};
use crate::state::{State, StateId};
use crate::task::{Cost, Task};

/// Which admissible heuristic gave a [`LowerBound`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BoundSource {
    /// `lmcut()` of the initial state.
    LmCut,
    /// `hmax()` of the initial state (tasks with conditional effects).
    HMax,
    /// `landmark_cost_partitioning(lm_rhw(), cost_partitioning=optimal)` of
    /// the initial state.
    LandmarkCostPartitioning,
}

impl BoundSource {
    /// How a report names it: `h^LM-cut`, `h^max`, `h^LM-opt`.
    pub fn name(self) -> &'static str {
        match self {
            BoundSource::LmCut => "h^LM-cut",
            BoundSource::HMax => "h^max",
            BoundSource::LandmarkCostPartitioning => "h^LM-opt",
        }
    }
}

/// An admissible lower bound on the cost of every plan of a task.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LowerBound {
    /// Every plan costs at least this much.
    pub cost: Cost,
    /// The heuristic that gave `cost` (the first one, on a tie).
    pub source: BoundSource,
    /// The time it took to compute, grounding included for
    /// [`lower_bound`].
    pub time: Duration,
}

impl LowerBound {
    /// The gap of a plan of cost `plan_cost` to this bound, as a fraction
    /// of the bound (`(plan - bound) / bound`, how much cheaper the optimum
    /// may be): 0 when the plan is proved optimal, `None` when the bound
    /// is 0 and the plan is not.
    pub fn gap(&self, plan_cost: Cost) -> Option<f64> {
        let over = plan_cost.saturating_sub(self.cost);
        match (over, self.cost) {
            (0, _) => Some(0.0),
            (_, 0) => None,
            (over, bound) => Some(over as f64 / bound as f64),
        }
    }
}

/// How many times LM-cut's time on the initial state the landmark
/// heuristic is expected to take (graph and evaluation).
const LANDMARK_FACTOR: u32 = 20;

/// What [`initial_lower_bound`] computes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BoundOptions {
    /// Also compute the optimal landmark cost partitioning (more expensive
    /// than LM-cut; see the module documentation).
    pub landmarks: bool,
    /// The landmark heuristic does not start when it is expected to end
    /// after this.
    pub deadline: Option<Instant>,
}

/// The largest admissible heuristic value of `task`'s initial state (see
/// the module documentation); `None` when the initial state is a dead end
/// (the task has no plan).
pub fn initial_lower_bound(task: &Task, options: &BoundOptions) -> Option<LowerBound> {
    let start = Instant::now();
    let init = State::initial(task);
    let (first, source) = match LmCut::new(task) {
        Ok(mut h) => (h.evaluate(init.as_ref(), false), BoundSource::LmCut),
        Err(_) => (
            HMax::new(task).evaluate(init.as_ref(), false),
            BoundSource::HMax,
        ),
    };
    let mut best = LowerBound {
        cost: first.finite()?,
        source,
        time: Duration::ZERO,
    };
    // The landmark heuristic's graph costs about LANDMARK_FACTOR times
    // LM-cut's evaluation; it is skipped when that would pass the deadline.
    let estimate = start.elapsed().saturating_mul(LANDMARK_FACTOR);
    let in_time = options
        .deadline
        .is_none_or(|d| Instant::now() + estimate < d);
    if options.landmarks && in_time {
        let mut h = LandmarkCostPartitioning::new(
            task,
            LandmarkFactoryKind::RHW,
            CostPartitioning::Optimal,
        );
        let id = StateId(0);
        h.notify_initial(id, init.as_ref());
        h.set_state_id(id);
        match h.evaluate(init.as_ref(), false) {
            HValue::Finite(c) if c > best.cost => {
                best.cost = c;
                best.source = BoundSource::LandmarkCostPartitioning;
            }
            HValue::Finite(_) => {}
            HValue::DeadEnd => return None,
        }
    }
    best.time = start.elapsed();
    Some(best)
}

/// Grounds `problem` as the native planner does and returns
/// [`initial_lower_bound`] of its task, the grounding time included;
/// `Ok(None)` when the initial state is a dead end, or when `limits`'
/// time passed or its cancel flag was raised during the grounding.
pub fn lower_bound(
    domain: &Domain,
    problem: &Problem,
    limits: &Limits,
    landmarks: bool,
) -> Result<Option<LowerBound>, PlanError> {
    let start = Instant::now();
    let deadline = limits.time.map(|t| start + t);
    let task = match crate::native::ground_watched(domain, problem, limits, deadline) {
        Ok(task) => task,
        Err(crate::ground::GroundError::Cancelled) => return Ok(None),
        Err(e) => return Err(e.into()),
    };
    let options = BoundOptions {
        landmarks,
        deadline,
    };
    Ok(initial_lower_bound(&task, &options).map(|b| LowerBound {
        time: start.elapsed(),
        ..b
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heuristics::testing::{op, task};

    /// Two goals, each reached by its own operator (costs 3 and 4), or
    /// both by one operator of cost 10: the optimum is 7.
    fn two_goals() -> Task {
        task(
            3,
            vec![
                op("a", &[0], &[1], &[], 3),
                op("b", &[0], &[2], &[], 4),
                op("both", &[0], &[1, 2], &[], 10),
            ],
            &[0],
            &[1, 2],
        )
    }

    #[test]
    fn the_bound_is_the_optimum_on_a_task_lmcut_solves_exactly() {
        let t = two_goals();
        let b = initial_lower_bound(&t, &BoundOptions::default()).unwrap();
        assert_eq!(b.cost, 7);
        assert_eq!(b.source, BoundSource::LmCut);
        let with_landmarks = BoundOptions {
            landmarks: true,
            deadline: None,
        };
        let b = initial_lower_bound(&t, &with_landmarks).unwrap();
        // The landmark partitioning finds no more than LM-cut here, and
        // the tie goes to LM-cut.
        assert_eq!((b.cost, b.source), (7, BoundSource::LmCut));
        assert_eq!(b.gap(14), Some(1.0));
        assert_eq!(b.gap(7), Some(0.0));
        let zero = LowerBound { cost: 0, ..b };
        assert_eq!(zero.gap(0), Some(0.0));
        assert_eq!(zero.gap(3), None);
    }

    #[test]
    fn a_dead_end_initial_state_has_no_bound() {
        let t = task(2, vec![op("a", &[1], &[0], &[], 1)], &[], &[0]);
        assert_eq!(initial_lower_bound(&t, &BoundOptions::default()), None);
    }
}
