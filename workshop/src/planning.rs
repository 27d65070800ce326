//! The planner interface: plan a world and a goal with any backend.
//!
//! [`plan`] is what the CLI and the GUI call. It
//! 1. validates the goal against the world ([`Goal::validate`]), so that an
//!    impossible goal is reported with its reason before any search;
//! 2. builds the problem AST ([`crate::pddl::export::problem`]) for the
//!    compiled-in domain;
//! 3. calls the backend through the [`Planner`] trait (the native engine or
//!    Fast Downward: the caller picks, this module does not care);
//! 4. when a plan comes back, checks it twice: with the independent PDDL
//!    validator (`planners::validate`) on the problem, and by translating
//!    it to operations and replaying it on a copy of the world, so that a
//!    plan either refuses (a backend bug or a domain/simulation mismatch)
//!    is an error here, not a surprise during animation; then lifts it to a
//!    partial order and a
//!    parallel schedule ([`crate::execution::schedule`]), handing moves to idle arms
//!    when that shortens the makespan.
//!
//! "No plan", "time limit" and "cancelled" are [`Outcome`]s, not errors, as
//! in the `planners` crate.

use planners::config::SearchConfig;
use planners::pddl::ast::Problem;
use planners::plan::Plan;
use planners::planner::{Limits, Outcome, PlanError, Planner, PlanningInput, Stats};

use crate::execution::executor::{resolve, to_plan_step, translate, ExecutionError, PlanExecutor};
use crate::execution::schedule::{PartialOrder, Schedule};
use crate::goal::{Goal, GoalError};
use crate::world::Operation;
use crate::world::World;

/// Why planning did not run or its result is unusable.
#[derive(Debug, thiserror::Error)]
pub enum PlanningError {
    /// The goal was refused before planning.
    ///
    /// The message includes the goal error's, so the goal error is not also
    /// the `source` (a CLI printing the chain would print it twice).
    #[error("the goal cannot be reached: {0}")]
    Goal(GoalError),
    /// The backend could not run.
    #[error(transparent)]
    Planner(#[from] PlanError),
    /// The backend returned a plan the simulation refuses.
    #[error("the {backend} plan does not execute in the simulation: {error}")]
    InvalidPlan {
        backend: String,
        error: Box<ExecutionError>,
    },
    /// The independent validator refuses the backend's plan.
    #[error("the {backend} plan is not valid for the problem: {reason}")]
    PlanRejected { backend: String, reason: String },
    /// The backend's plan executes but leaves the goal unsatisfied.
    #[error("the {backend} plan executes but misses the goal: {missing}")]
    GoalMissed { backend: String, missing: String },
}

impl From<GoalError> for PlanningError {
    fn from(e: GoalError) -> PlanningError {
        PlanningError::Goal(e)
    }
}

/// A plan that executes in the simulation, with its parallel schedule.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The plan that is executed and scheduled: the backend's plan, possibly
    /// with some moves handed to other arms for parallelism
    /// ([`crate::execution::schedule::reassign_arms`]); same steps in the same order,
    /// same blocks and zones, same cost.
    pub plan: Plan,
    /// The plan as the backend returned it.
    pub planner_plan: Plan,
    /// `plan`'s steps as operations, in order.
    pub operations: Vec<Operation>,
    pub order: PartialOrder,
    pub schedule: Schedule,
    /// The world after executing the plan.
    pub final_world: World,
}

impl Solution {
    /// A fresh executor over the plan, for running it step by step.
    pub fn executor(&self, world: &World) -> PlanExecutor {
        PlanExecutor::from_operations(world.workspace(), self.operations.clone())
    }
}

/// The result of [`plan`].
#[derive(Clone, Debug)]
pub struct Planned {
    /// The backend's name, as given by [`Planner::name`].
    pub backend: String,
    /// The problem that was planned on (what `armplan extract` writes).
    pub problem: Problem,
    pub outcome: Outcome,
    /// `Some` exactly when the outcome is [`Outcome::Solved`].
    pub solution: Option<Solution>,
}

impl Planned {
    pub fn stats(&self) -> &Stats {
        self.outcome.stats()
    }
}

/// Plans `goal` from `world` with `planner` (see the module documentation).
/// `name` names the generated problem.
pub fn plan(
    world: &World,
    goal: &Goal,
    name: &str,
    planner: &dyn Planner,
    config: &SearchConfig,
    limits: &Limits,
) -> Result<Planned, PlanningError> {
    goal.validate(world)?;
    let domain = crate::pddl::export::domain();
    let problem = crate::pddl::export::problem(world, goal, name);
    let outcome = planner.solve(
        PlanningInput {
            domain,
            problem: &problem,
        },
        config,
        limits,
    )?;
    let backend = planner.name().to_string();
    let solution = match outcome.plan() {
        Some(plan) => {
            validate_plan(&problem, plan, &backend)?;
            Some(check_plan(world, goal, plan, &backend)?)
        }
        None => None,
    };
    Ok(Planned {
        backend,
        problem,
        outcome,
        solution,
    })
}

/// Checks `plan` with the independent validator on `problem`.
pub fn validate_plan(problem: &Problem, plan: &Plan, backend: &str) -> Result<(), PlanningError> {
    use planners::validate::{validate, Validation};
    let reject = |reason: String| PlanningError::PlanRejected {
        backend: backend.to_string(),
        reason,
    };
    match validate(crate::pddl::export::domain(), problem, plan) {
        Validation::Valid { .. } => Ok(()),
        Validation::StepFailed(f) => {
            Err(reject(format!("step {} {}: {}", f.index, f.step, f.reason)))
        }
        Validation::GoalNotReached { unsatisfied, .. } => Err(reject(format!(
            "the goal is not reached: {} stay false",
            unsatisfied.join(", ")
        ))),
    }
}

/// Replays `plan` on a copy of `world`, checks the goal, and schedules it.
pub fn check_plan(
    world: &World,
    goal: &Goal,
    plan: &Plan,
    backend: &str,
) -> Result<Solution, PlanningError> {
    let invalid = |error| PlanningError::InvalidPlan {
        backend: backend.to_string(),
        error,
    };
    let operations_as_planned = translate(world.workspace(), plan).map_err(invalid)?;
    let mut final_world = world.clone();
    PlanExecutor::from_operations(world.workspace(), operations_as_planned.clone())
        .run(&mut final_world)
        .map_err(invalid)?;
    let missing = goal.unsatisfied(&final_world);
    if !missing.is_empty() {
        return Err(PlanningError::GoalMissed {
            backend: backend.to_string(),
            missing: missing
                .iter()
                .map(|r| r.describe(world.workspace()))
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    Ok(scheduled(world, plan, operations_as_planned, final_world))
}

/// A plan given by the user (a plan file: [`crate::execution::plan_file`])
/// as a [`Solution`]: each step is checked by the simulation's rules on a
/// copy of `world`, the 3-argument steps of the assignment's domain get
/// their zones ([`resolve`]), the result is checked again by the
/// independent validator on the world's problem, then scheduled. Missing
/// the goal is not an error here: the caller reports it, as for any plan.
/// A refused step is [`PlanningError::InvalidPlan`] with `source` as the
/// backend name.
pub fn given_plan(
    world: &World,
    goal: &Goal,
    name: &str,
    plan: &Plan,
    source: &str,
) -> Result<Solution, PlanningError> {
    let operations = resolve(world, plan).map_err(|error| PlanningError::InvalidPlan {
        backend: source.to_string(),
        error,
    })?;
    let mut final_world = world.clone();
    let mut executor = PlanExecutor::from_operations(world.workspace(), operations.clone());
    let events = executor
        .run(&mut final_world)
        .map_err(|error| PlanningError::InvalidPlan {
            backend: source.to_string(),
            error,
        })?;
    let resolved = Plan {
        steps: operations
            .iter()
            .map(|op| to_plan_step(world.workspace(), op))
            .collect(),
        cost: events.iter().map(|e| e.cost).sum(),
        general_cost: true,
    };
    let problem = crate::pddl::export::problem(world, goal, name);
    use planners::validate::{validate, Validation};
    if let Validation::StepFailed(f) = validate(crate::pddl::export::domain(), &problem, &resolved)
    {
        return Err(PlanningError::PlanRejected {
            backend: source.to_string(),
            reason: format!("step {} {}: {}", f.index, f.step, f.reason),
        });
    }
    Ok(scheduled(world, &resolved, operations, final_world))
}

/// The solution of a plan whose operations replay on `world` to
/// `final_world`: lifted to a partial order and scheduled, with moves
/// handed to idle arms when that shortens the makespan.
fn scheduled(
    world: &World,
    plan: &Plan,
    operations_as_planned: Vec<Operation>,
    mut final_world: World,
) -> Solution {
    let (mut operations, mut order, mut schedule) =
        Schedule::best_of(world.workspace(), &operations_as_planned);
    if operations != operations_as_planned {
        // Reassignment keeps the plan valid by construction; replaying it is
        // cheap insurance that the executed plan is the one we checked.
        let mut again = world.clone();
        let replayed = PlanExecutor::from_operations(world.workspace(), operations.clone())
            .run(&mut again)
            .is_ok();
        debug_assert!(replayed && again.same_arrangement(&final_world));
        if !(replayed && again.same_arrangement(&final_world)) {
            operations = operations_as_planned.clone();
            (order, schedule) = Schedule::of(&operations);
        } else {
            final_world = again;
        }
    }
    let executed = Plan {
        steps: operations
            .iter()
            .map(|op| to_plan_step(world.workspace(), op))
            .collect(),
        cost: plan.cost,
        general_cost: plan.general_cost,
    };
    Solution {
        plan: executed,
        planner_plan: plan.clone(),
        operations,
        order,
        schedule,
        final_world,
    }
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::{AtomicUsize, Ordering};

    use super::*;
    use crate::goal::Relation;
    use crate::scenario::Scenario;
    use planners::plan::PlanStep;

    /// A backend that returns a fixed plan and counts its calls.
    struct Canned {
        steps: Vec<&'static str>,
        calls: AtomicUsize,
    }

    impl Planner for Canned {
        fn name(&self) -> &str {
            "canned"
        }

        fn solve(
            &self,
            input: PlanningInput<'_>,
            _config: &SearchConfig,
            _limits: &Limits,
        ) -> Result<Outcome, PlanError> {
            self.calls.fetch_add(1, Ordering::SeqCst);
            assert_eq!(input.problem.domain_name.text, input.domain.name.text);
            let steps: Vec<PlanStep> = self
                .steps
                .iter()
                .map(|l| {
                    let w: Vec<&str> = l.split_whitespace().collect();
                    PlanStep::new(w[0], &w[1..])
                })
                .collect();
            Ok(Outcome::Solved {
                plan: Plan {
                    cost: steps.len() as u64,
                    steps,
                    general_cost: true,
                },
                stats: Stats::default(),
            })
        }
    }

    /// Fast Downward's optimal two-arm plan for the default scenario
    /// (astar(lmcut()), cost 10).
    const TWO_ARMS: [&str; 10] = [
        "unstack arm1 block_d block_e table2",
        "pick-up arm2 block_e table2",
        "put-down arm2 block_e table3",
        "pick-up arm2 block_c table1",
        "stack arm1 block_d block_e table3",
        "stack arm2 block_c block_d table3",
        "unstack arm1 block_a block_b table1",
        "pick-up arm2 block_b table1",
        "stack arm2 block_b block_c table3",
        "stack arm1 block_a block_b table3",
    ];

    fn canned(steps: &[&'static str]) -> Canned {
        Canned {
            steps: steps.to_vec(),
            calls: AtomicUsize::new(0),
        }
    }

    #[test]
    fn a_plan_is_checked_and_scheduled() {
        let s = Scenario::default_scenario();
        let backend = canned(&TWO_ARMS);
        let config = SearchConfig::astar(planners::config::HeuristicKind::LmCut);
        let planned = plan(
            &s.world,
            &s.goal,
            &s.name,
            &backend,
            &config,
            &Limits::default(),
        )
        .unwrap();
        let sol = planned.solution.unwrap();
        assert_eq!(sol.operations.len(), 10);
        assert!(s.goal.holds(&sol.final_world));
        // Steps 1-2 (arm1 unstacks d, arm2 picks e) both touch table2, so
        // they cannot share a time step; the hand-checked schedule:
        // t0: unstack d (arm1, table2)     t1: pick-up e (arm2, table2)
        // t2: put-down e (arm2, table3)    t3: pick-up c (arm2, table1), stack d (arm1, table3)
        // t4: stack c (arm2, table3) ...
        assert_eq!(sol.schedule.time_steps[0], vec![0]);
        assert_eq!(sol.schedule.time_steps[1], vec![1]);
        assert_eq!(sol.schedule.time_steps[2], vec![2]);
        assert_eq!(sol.schedule.time_steps[3], vec![3, 4]);
        assert!(sol.schedule.makespan() < 10, "{:?}", sol.schedule);
        assert_eq!(planned.backend, "canned");
        assert_eq!(planned.problem.name.text, "five-blocks-two-arms");
    }

    #[test]
    fn impossible_goals_never_reach_the_backend() {
        let s = Scenario::default_scenario();
        let backend = canned(&TWO_ARMS);
        let goal = Goal::new(vec![Relation::On {
            top: crate::world::BlockId(0),
            bottom: crate::world::BlockId(0),
        }]);
        let err = plan(
            &s.world,
            &goal,
            "x",
            &backend,
            &SearchConfig::lazy_greedy_ff(),
            &Limits::default(),
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            "the goal cannot be reached: goal relation `block_a on block_a`: a block cannot be on itself"
        );
        assert_eq!(backend.calls.load(Ordering::SeqCst), 0);
    }

    #[test]
    fn a_bad_backend_plan_is_an_error() {
        let s = Scenario::default_scenario();
        let config = SearchConfig::lazy_greedy_ff();
        let bad = canned(&["pick-up arm1 block_b table1"]);
        let err = plan(&s.world, &s.goal, "x", &bad, &config, &Limits::default()).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the canned plan is not valid for the problem: step 1 (pick-up arm1 block_b table1): precondition not satisfied\n  false precondition: (clear block_b)"
        );
        let short = canned(&["pick-up arm1 block_c table1"]);
        let err = plan(&s.world, &s.goal, "x", &short, &config, &Limits::default()).unwrap_err();
        assert!(
            err.to_string().starts_with(
                "the canned plan is not valid for the problem: the goal is not reached: "
            ),
            "{err}"
        );
        // The simulation's own check, for plans that bypass the validator.
        let bad = canned(&["pick-up arm1 block_b table1"]);
        let steps = match bad
            .solve(
                PlanningInput {
                    domain: crate::pddl::export::domain(),
                    problem: &crate::pddl::export::problem(&s.world, &s.goal, "x"),
                },
                &config,
                &Limits::default(),
            )
            .unwrap()
        {
            Outcome::Solved { plan, .. } => plan,
            other => panic!("{other:?}"),
        };
        let err = check_plan(&s.world, &s.goal, &steps, "canned").unwrap_err();
        assert_eq!(
            err.to_string(),
            "the canned plan does not execute in the simulation: step 1 (pick-up arm1 block_b table1): precondition (clear block_b) is false: block_b is under block_a"
        );
        let err = check_plan(&s.world, &s.goal, &Plan::default(), "canned").unwrap_err();
        assert!(
            err.to_string()
                .starts_with("the canned plan executes but misses the goal: block_e on table3"),
            "{err}"
        );
    }
}
