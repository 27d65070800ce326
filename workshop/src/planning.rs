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
//!    is an error here, not a surprise during animation;
//! 5. schedules it for several arms: the shortest schedule over every order
//!    the plan's partial order allows and every arm that can do each move
//!    ([`crate::execution::exact`], at most [`SCHEDULE_TIME`]; the greedy
//!    schedule of [`crate::execution::schedule`] is its first bound), with
//!    a proved lower bound on the makespan.
//!
//! "No plan", "time limit" and "cancelled" are [`Outcome`]s, not errors, as
//! in the `planners` crate.

use planners::config::SearchConfig;
use planners::pddl::ast::Problem;
use planners::task::Cost;
use planners::Plan;
use planners::{
    Limit, Limits, LowerBound, Outcome, PlanError, Planner, PlanningInput, Stats, Unsolvability,
};

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::execution::exact::schedule_exact;
use crate::execution::executor::{plan_steps, resolve, translate, ExecutionError, PlanExecutor};
use crate::execution::schedule::{PartialOrder, Schedule};
use crate::goal::{Goal, GoalError};
use crate::makespan::MakespanOutcome;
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
        /// The backend that returned the plan.
        backend: String,
        /// The first step the simulation refuses, and why.
        error: Box<ExecutionError>,
    },
    /// The independent validator refuses the backend's plan.
    #[error("the {backend} plan is not valid for the problem: {reason}")]
    PlanRejected {
        /// The backend that returned the plan.
        backend: String,
        /// The validator's verdict.
        reason: String,
    },
    /// The backend's plan executes but leaves the goal unsatisfied.
    #[error("the {backend} plan executes but misses the goal: {missing}")]
    GoalMissed {
        /// The backend that returned the plan.
        backend: String,
        /// The goal relations that do not hold at the end.
        missing: String,
    },
    /// [`plan_for_makespan`] was asked to plan a workspace whose actions do
    /// not all take one time unit; its search counts unit time steps, so it
    /// would not prove anything there (plan for cost and schedule exactly
    /// instead).
    #[error("the makespan search plans in unit time steps, and this workspace has durations other than 1; plan for cost and schedule that plan instead")]
    MakespanWithDurations,
}

/// How long the exact scheduler may search for the shortest schedule of a
/// plan before it settles for the best one found.
pub const SCHEDULE_TIME: Duration = Duration::from_secs(1);

impl From<GoalError> for PlanningError {
    fn from(e: GoalError) -> PlanningError {
        PlanningError::Goal(e)
    }
}

/// A plan that executes in the simulation, with its parallel schedule.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The plan that is executed and scheduled: the backend's steps in the
    /// order of the shortest schedule found, possibly with some moves handed
    /// to other arms for parallelism ([`crate::execution::exact`]); same
    /// steps, blocks and zones, same cost.
    pub plan: Plan,
    /// The plan as the backend returned it.
    pub planner_plan: Plan,
    /// `plan`'s steps as operations, in order.
    pub operations: Vec<Operation>,
    /// Which steps of `plan` must come before which, for any schedule.
    pub order: PartialOrder,
    /// The shortest parallel schedule found: `plan`'s steps in time steps.
    pub schedule: Schedule,
    /// A proved lower bound on the makespan of any schedule of the plan.
    pub makespan_lower_bound: usize,
    /// Whether `schedule` is proved to be the plan's shortest.
    pub makespan_optimal: bool,
    /// The makespan of the greedy list schedule of the plan, for comparison.
    pub greedy_makespan: usize,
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
    /// What the backend returned: a plan, or why there is none.
    pub outcome: Outcome,
    /// `Some` exactly when the outcome is [`Outcome::Solved`].
    pub solution: Option<Solution>,
    /// The plans an anytime search reported as it improved on them, in
    /// the order found (each cheaper than the one before, the last being
    /// the outcome's plan); empty for a single search, and for a backend
    /// that does not report its plans as it finds them (Fast Downward).
    pub improvements: Vec<Improvement>,
    /// An admissible lower bound on the cost of every plan, computed for a
    /// satisficing configuration ([`SearchConfig::is_optimal`] false) on
    /// the same problem; `None` for an optimal one, whose plan is its own
    /// bound, and when it could not be computed in time.
    pub lower_bound: Option<LowerBound>,
}

/// A plan an anytime search found and reported before its end.
#[derive(Clone, Debug)]
pub struct Improvement {
    /// The plan, as the backend reported it.
    pub plan: Arc<Plan>,
    /// When it was found, from the start of the backend's call.
    pub elapsed: Duration,
    /// States expanded until then.
    pub expanded: u64,
}

impl Planned {
    /// The backend's statistics, whatever the outcome.
    pub fn stats(&self) -> &Stats {
        self.outcome.stats()
    }

    /// The outcome's plan with its bound: `Optimal` when the configuration
    /// is optimal, else its [`Planned::lower_bound`].
    pub fn quality(&self, config: &SearchConfig) -> Option<Quality> {
        let plan = self.outcome.plan()?;
        Some(Quality::of(
            plan.cost,
            config.is_optimal(),
            self.lower_bound,
        ))
    }
}

/// How good a plan is known to be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Quality {
    /// An optimal search found it: its cost is the optimum.
    Optimal,
    /// A satisficing search found it; the bound is admissible and below
    /// its cost.
    Bounded(LowerBound),
    /// A satisficing search found it and no bound was computed.
    Unknown,
}

impl Quality {
    /// The quality of a plan of cost `cost`.
    pub fn of(cost: Cost, optimal: bool, bound: Option<LowerBound>) -> Quality {
        match bound {
            _ if optimal => Quality::Optimal,
            Some(bound) if bound.cost >= cost => Quality::Optimal,
            Some(bound) => Quality::Bounded(bound),
            None => Quality::Unknown,
        }
    }

    /// `plan cost 52, lower bound 44 (h^LM-cut of the initial state), gap
    /// 18%` (the gap relative to the bound), `plan cost 10, optimal`
    /// (proved by the search, or by a bound equal to the cost), or `plan
    /// cost 52, no lower bound computed`.
    pub fn describe(&self, cost: Cost) -> String {
        match self {
            Quality::Optimal => format!("plan cost {cost}, optimal"),
            Quality::Bounded(bound) => {
                let gap = bound
                    .gap(cost)
                    .map_or("unbounded".to_string(), |g| format!("{:.0}%", g * 100.0));
                format!(
                    "plan cost {cost}, lower bound {} ({} of the initial state), gap {gap}",
                    bound.cost,
                    bound.source.name(),
                )
            }
            Quality::Unknown => format!("plan cost {cost}, no lower bound computed"),
        }
    }
}

/// The application's configuration aliases, accepted besides the library's
/// (`seq-opt-lmcut`, `lama-first`) wherever a search configuration is read.
///
/// `armplan-sat` is our satisficing default, cheaper than `lama-first`:
/// lazy greedy search alternating between FF and goal count (goal facts are
/// the simplest landmarks; no landmark graph is built), with FF's helpful
/// actions as preferred operators and Fast Downward's boost of 1000, on the
/// real operator costs.
pub const ALIASES: [planners::config::Alias; 1] = [planners::config::Alias {
    name: "armplan-sat",
    expansion: "lazy_greedy([ff(), goalcount()], preferred=[ff()])",
}];

/// The default search of `armplan run` and of the window: optimal search
/// (`astar(lmcut())`) where it finishes quickly, the anytime
/// `seq-sat-lama-2011` otherwise, which reports each cheaper plan as it
/// finds it and keeps searching until the time limit (or until a bound
/// proves its plan optimal); the block count decides, as a proxy for the
/// size of the state space.
pub fn default_config(world: &World) -> &'static str {
    if world.workspace().blocks().len() <= OPTIMAL_DEFAULT_MAX_BLOCKS {
        OPTIMAL_DEFAULT
    } else {
        SATISFICING_DEFAULT
    }
}

/// Up to this many blocks [`default_config`] is the optimal search.
pub const OPTIMAL_DEFAULT_MAX_BLOCKS: usize = 10;
/// [`default_config`]'s optimal search.
pub const OPTIMAL_DEFAULT: &str = "astar(lmcut())";
/// [`default_config`]'s satisficing search.
pub const SATISFICING_DEFAULT: &str = "seq-sat-lama-2011";

/// Name prefix of Fast Downward's per-call working directories.
pub const FD_TEMP_PREFIX: &str = "armplan-fd-";

/// The virtual environments where `planners/install-fast-downward.sh` may
/// have put Fast Downward: `planners/.venv` in each ancestor of the
/// executable's directory (a build inside the repository), then in the
/// current directory, then `.venv` of the current directory.
pub fn fd_venvs() -> Vec<std::path::PathBuf> {
    let mut venvs = Vec::new();
    let mut push = |p: std::path::PathBuf| {
        if !venvs.contains(&p) {
            venvs.push(p);
        }
    };
    if let Ok(exe) = std::env::current_exe() {
        for dir in exe.ancestors().skip(1) {
            push(dir.join("planners").join(".venv"));
        }
    }
    if let Ok(cwd) = std::env::current_dir() {
        push(cwd.join("planners").join(".venv"));
        push(cwd.join(".venv"));
    }
    venvs
}

/// Finds Fast Downward for the application (`explicit` is `--fd-path`),
/// looking in [`fd_venvs`], with the application's temp prefix.
pub fn locate_fast_downward(
    explicit: Option<&std::path::Path>,
) -> Result<planners::FastDownward, PlanError> {
    planners::FastDownward::locate(explicit, &fd_venvs())
        .map(|fd| fd.with_temp_prefix(FD_TEMP_PREFIX))
}

/// Parses a search configuration or an alias, the application's included.
pub fn parse_config(text: &str) -> Result<SearchConfig, planners::ConfigError> {
    SearchConfig::parse_with(text, &ALIASES)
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
    plan_reporting(world, goal, name, planner, config, limits, &|_| {})
}

/// [`plan`], calling `on_bound` with the lower bound as soon as it is
/// known (the window shows it beside each plan of an anytime search as it
/// arrives; `armplan run` prints it).
///
/// For a satisficing configuration the bound ([`planners::lower_bound`] on
/// the problem, with the landmark heuristic when [`BOUND_WITH_LANDMARKS`])
/// is computed on a second thread while the backend searches, within
/// [`BOUND_TIME`] and `limits`' time and cancel flag, so that it delays
/// neither the first plan nor the search; the call returns when both are
/// done. Each plan the backend reports through `limits.progress` is
/// recorded as an [`Improvement`].
pub fn plan_reporting(
    world: &World,
    goal: &Goal,
    name: &str,
    planner: &dyn Planner,
    config: &SearchConfig,
    limits: &Limits,
    on_bound: &(dyn Fn(&LowerBound) + Sync),
) -> Result<Planned, PlanningError> {
    goal.validate(world)?;
    let domain = crate::pddl::export::domain_for(world.workspace());
    let problem = crate::pddl::export::problem(world, goal, name);
    let improvements = Arc::new(Mutex::new(Vec::new()));
    let search_limits = Limits {
        progress: Some(recording(limits.progress.clone(), improvements.clone())),
        ..limits.clone()
    };
    let input = PlanningInput {
        domain,
        problem: &problem,
    };
    let (outcome, lower_bound) = std::thread::scope(|scope| {
        let bound = (!config.is_optimal()).then(|| {
            scope.spawn(|| {
                let bound_limits = Limits {
                    time: Some(limits.time.map_or(BOUND_TIME, |t| t.min(BOUND_TIME))),
                    progress: None,
                    ..limits.clone()
                };
                // A task our grounder refuses fails the native search with
                // the reason; for another backend the plan is then only
                // unbounded.
                let b =
                    planners::lower_bound(domain, &problem, &bound_limits, BOUND_WITH_LANDMARKS)
                        .ok()
                        .flatten();
                if let Some(b) = &b {
                    on_bound(b);
                }
                b
            })
        });
        let outcome = planner.solve(input, config, &search_limits);
        (outcome, bound.and_then(|h| h.join().ok().flatten()))
    });
    let outcome = outcome?;
    let backend = planner.name().to_string();
    let solution = checked_solution(world, goal, &problem, &outcome, &backend)?;
    let improvements = improvements
        .lock()
        .map(|mut v| std::mem::take(&mut *v))
        .unwrap_or_default();
    Ok(Planned {
        backend,
        problem,
        outcome,
        solution,
        improvements,
        lower_bound,
    })
}

/// The most [`plan_reporting`] spends on the lower bound.
pub const BOUND_TIME: Duration = Duration::from_secs(3);
/// Whether the lower bound also takes the optimal landmark cost
/// partitioning (besides LM-cut).
pub const BOUND_WITH_LANDMARKS: bool = true;

/// A progress callback that records each reported plan in `into`, then
/// passes the report on to `inner`.
fn recording(
    inner: Option<planners::ProgressFn>,
    into: Arc<Mutex<Vec<Improvement>>>,
) -> planners::ProgressFn {
    Arc::new(move |p: &planners::Progress| {
        if let Some(plan) = &p.plan {
            if let Ok(mut v) = into.lock() {
                v.push(Improvement {
                    plan: plan.clone(),
                    elapsed: p.elapsed,
                    expanded: p.expanded,
                });
            }
        }
        if let Some(f) = &inner {
            f(p);
        }
    })
}

/// Plans `goal` from `world` for the shortest parallel execution
/// ([`crate::makespan`]) within `limits` (time and cancel flag), then checks
/// the plan as [`plan`] does. The search's own statistics fill
/// [`Stats::expanded`]; when it stops at its limit, the outcome is
/// [`Outcome::LimitReached`] and [`MakespanSearch::lower_bound`] says what it
/// proved. A workspace with durations other than 1
/// ([`crate::world::Workspace::unit_durations`]) is
/// [`PlanningError::MakespanWithDurations`].
pub fn plan_for_makespan(
    world: &World,
    goal: &Goal,
    name: &str,
    limits: &Limits,
) -> Result<(Planned, MakespanSearch), PlanningError> {
    goal.validate(world)?;
    if !world.workspace().unit_durations() {
        return Err(PlanningError::MakespanWithDurations);
    }
    let problem = crate::pddl::export::problem(world, goal, name);
    let started = Instant::now();
    let deadline = limits.time.map(|t| started + t);
    let cancel = limits.cancel.clone();
    let stop = move || {
        deadline.is_some_and(|d| Instant::now() >= d)
            || cancel
                .as_ref()
                .is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed))
    };
    let found = crate::makespan::plan_makespan(world, goal, &stop);
    let backend = MAKESPAN_BACKEND.to_string();
    let (outcome, search) = makespan_outcome(world, found, limits, started);
    let solution = checked_solution(world, goal, &problem, &outcome, &backend)?;
    let planned = Planned {
        backend,
        problem,
        outcome,
        solution,
        improvements: Vec::new(),
        lower_bound: None,
    };
    Ok((planned, search))
}

/// The [`Outcome`] and [`MakespanSearch`] of the makespan search's result
/// `found` on `world`, with its statistics since `started`; a search
/// stopped at its limit is [`Outcome::Cancelled`] if `limits`' cancel flag
/// is set, else [`Outcome::LimitReached`].
fn makespan_outcome(
    world: &World,
    found: MakespanOutcome,
    limits: &Limits,
    started: Instant,
) -> (Outcome, MakespanSearch) {
    let stats = |expanded: usize| Stats {
        expanded: expanded as u64,
        search_time: started.elapsed(),
        total_time: started.elapsed(),
        ..Stats::default()
    };
    match found {
        MakespanOutcome::Solved {
            plan: parallel,
            expanded,
        } => {
            let plan = Plan {
                steps: plan_steps(world, &parallel.operations()),
                cost: parallel.cost,
                general_cost: true,
            };
            let search = MakespanSearch {
                lower_bound: parallel.makespan(),
                optimal: true,
            };
            (
                Outcome::Solved {
                    plan,
                    stats: stats(expanded),
                },
                search,
            )
        }
        MakespanOutcome::Unsolvable { expanded } => (
            Outcome::Unsolvable {
                reason: Unsolvability::SearchExhausted,
                stats: stats(expanded),
            },
            MakespanSearch {
                lower_bound: 0,
                optimal: false,
            },
        ),
        MakespanOutcome::LimitReached {
            lower_bound,
            expanded,
        } => {
            let cancelled = limits
                .cancel
                .as_ref()
                .is_some_and(|c| c.load(std::sync::atomic::Ordering::Relaxed));
            let outcome = if cancelled {
                Outcome::Cancelled {
                    stats: stats(expanded),
                }
            } else {
                Outcome::LimitReached {
                    which: Limit::Time,
                    stats: stats(expanded),
                }
            };
            (
                outcome,
                MakespanSearch {
                    lower_bound,
                    optimal: false,
                },
            )
        }
    }
}

/// The name [`plan_for_makespan`]'s results carry as their backend.
pub const MAKESPAN_BACKEND: &str = "native (makespan)";

/// What the makespan search proved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MakespanSearch {
    /// A lower bound on the makespan of every plan of the task.
    pub lower_bound: usize,
    /// Whether the plan found is makespan-optimal.
    pub optimal: bool,
}

/// The solution of `outcome`'s plan, if it has one: checked by the
/// validator on `problem`, replayed on `world` and scheduled.
fn checked_solution(
    world: &World,
    goal: &Goal,
    problem: &Problem,
    outcome: &Outcome,
    backend: &str,
) -> Result<Option<Solution>, PlanningError> {
    let Some(plan) = outcome.plan() else {
        return Ok(None);
    };
    validate_plan(problem, plan, backend)?;
    check_plan(world, goal, plan, backend).map(Some)
}

/// Checks `plan` with the independent validator on `problem`, cost
/// included.
pub fn validate_plan(problem: &Problem, plan: &Plan, backend: &str) -> Result<(), PlanningError> {
    use planners::{PlanRejection, Validation};
    let reject = |reason: String| PlanningError::PlanRejected {
        backend: backend.to_string(),
        reason,
    };
    let domain = crate::pddl::export::domain_named(problem.domain_name.as_str())
        .unwrap_or_else(crate::pddl::export::domain);
    match planners::validate_and_check_cost(domain, problem, plan) {
        Ok(()) => Ok(()),
        Err(PlanRejection::Invalid(Validation::StepFailed(f))) => {
            Err(reject(format!("step {} {}: {}", f.index, f.step, f.reason)))
        }
        Err(PlanRejection::Invalid(Validation::GoalNotReached { unsatisfied, .. })) => {
            Err(reject(format!(
                "the goal is not reached: {} stay false",
                unsatisfied.join(", ")
            )))
        }
        Err(other) => Err(reject(other.to_string())),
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
        steps: plan_steps(world, &operations),
        cost: events.iter().map(|e| e.cost).sum(),
        general_cost: true,
    };
    let problem = crate::pddl::export::problem(world, goal, name);
    use planners::{validate, Validation};
    if let Validation::StepFailed(f) = validate(
        crate::pddl::export::domain_for(world.workspace()),
        &problem,
        &resolved,
    ) {
        return Err(PlanningError::PlanRejected {
            backend: source.to_string(),
            reason: format!("step {} {}: {}", f.index, f.step, f.reason),
        });
    }
    Ok(scheduled(world, &resolved, operations, final_world))
}

/// The solution of a plan whose operations replay on `world` to
/// `final_world`: scheduled as briefly as the exact scheduler finds within
/// [`SCHEDULE_TIME`], and lifted to the partial order of that sequence.
fn scheduled(
    world: &World,
    plan: &Plan,
    operations_as_planned: Vec<Operation>,
    mut final_world: World,
) -> Solution {
    let exact = schedule_exact(
        world.workspace(),
        &operations_as_planned,
        Some(Instant::now() + SCHEDULE_TIME),
    );
    let mut operations = exact.ops;
    let mut schedule = exact.schedule;
    if operations != operations_as_planned {
        // The scheduler keeps the plan valid by construction; replaying it
        // is cheap insurance that the executed plan is the one we checked.
        let mut again = world.clone();
        let replayed = PlanExecutor::from_operations(world.workspace(), operations.clone())
            .run(&mut again)
            .is_ok();
        debug_assert!(replayed && again.same_arrangement(&final_world));
        if !(replayed && again.same_arrangement(&final_world)) {
            operations = operations_as_planned.clone();
            schedule = Schedule::of_in(world.workspace(), &operations).1;
        } else {
            final_world = again;
        }
    }
    if crate::execution::schedule::rail_positions(world.workspace(), &operations, &schedule)
        .is_err()
    {
        // Both schedulers keep the rails by construction; one step at a
        // time always keeps them (`Workspace::with_rails` checks every
        // arm's reach against its rail).
        debug_assert!(false, "a schedule broke the rail order");
        schedule = Schedule::sequential(world.workspace(), &operations);
    }
    let order = PartialOrder::in_workspace(world.workspace(), &operations);
    let executed = Plan {
        steps: plan_steps(world, &operations),
        cost: plan.cost,
        general_cost: plan.general_cost,
    };
    Solution {
        plan: executed,
        planner_plan: plan.clone(),
        operations,
        order,
        makespan_lower_bound: exact.lower_bound.min(schedule.makespan()),
        makespan_optimal: exact.optimal && schedule.makespan() == exact.lower_bound,
        greedy_makespan: exact.greedy_makespan,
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
    use planners::PlanStep;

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
    fn planning_for_makespan_beats_the_cost_plans_schedule_and_checks_the_plan() {
        let s = Scenario::default_scenario();
        let (planned, search) =
            plan_for_makespan(&s.world, &s.goal, "default", &Limits::default()).unwrap();
        let sol = planned.solution.expect("solved");
        assert!(search.optimal);
        // The schedule of the makespan-optimal plan is as short as the plan.
        assert_eq!(sol.schedule.makespan(), search.lower_bound);
        assert!(sol.makespan_optimal);
        let config = SearchConfig::parse("astar(lmcut())").unwrap();
        let by_cost = plan(
            &s.world,
            &s.goal,
            "default",
            &planners::NativePlanner,
            &config,
            &Limits::default(),
        )
        .unwrap()
        .solution
        .unwrap();
        assert!(sol.schedule.makespan() <= by_cost.schedule.makespan());
        assert!(sol.plan.cost >= by_cost.plan.cost);
        assert!(s.goal.holds(&sol.final_world));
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

    /// A backend that reports `plans` (cost, steps) through the progress
    /// callback as an anytime search does, and returns the last.
    struct Anytime {
        plans: Vec<Vec<&'static str>>,
    }

    impl Planner for Anytime {
        fn name(&self) -> &str {
            "anytime"
        }

        fn solve(
            &self,
            input: PlanningInput<'_>,
            config: &SearchConfig,
            limits: &Limits,
        ) -> Result<Outcome, PlanError> {
            let mut last = None;
            for (i, steps) in self.plans.iter().enumerate() {
                let Outcome::Solved { plan, .. } = canned(steps).solve(input, config, limits)?
                else {
                    unreachable!("canned always solves");
                };
                if let Some(report) = &limits.progress {
                    report(&planners::Progress {
                        expanded: i as u64 + 1,
                        elapsed: Duration::from_millis(i as u64 + 1),
                        plan: Some(Arc::new(plan.clone())),
                        ..planners::Progress::default()
                    });
                }
                last = Some(plan);
            }
            Ok(Outcome::Solved {
                plan: last.unwrap_or_default(),
                stats: Stats::default(),
            })
        }
    }

    #[test]
    fn a_satisficing_plan_gets_an_admissible_bound_and_its_improvements() {
        let s = Scenario::default_scenario();
        // A detour of two more moves (d to table1 and back), then the
        // optimal plan.
        let mut detour = vec![
            "unstack arm1 block_d block_e table2",
            "put-down arm1 block_d table2",
            "pick-up arm1 block_d table2",
        ];
        detour.extend_from_slice(&TWO_ARMS[1..]);
        let backend = Anytime {
            plans: vec![detour, TWO_ARMS.to_vec()],
        };
        let seen = Mutex::new(Vec::new());
        let config = SearchConfig::lazy_greedy_ff();
        let planned = plan_reporting(
            &s.world,
            &s.goal,
            &s.name,
            &backend,
            &config,
            &Limits::default(),
            &|b| seen.lock().unwrap().push(b.cost),
        )
        .unwrap();
        let costs: Vec<Cost> = planned.improvements.iter().map(|i| i.plan.cost).collect();
        assert_eq!(costs, [12, 10]);
        assert_eq!(planned.improvements[1].elapsed, Duration::from_millis(2));
        let bound = planned
            .lower_bound
            .expect("a satisficing search is bounded");
        // The optimum is 10 (TWO_ARMS, Fast Downward's astar(lmcut())).
        assert!(bound.cost > 0 && bound.cost <= 10, "{bound:?}");
        assert_eq!(*seen.lock().unwrap(), [bound.cost]);
        let quality = planned.quality(&config).unwrap();
        if bound.cost == 10 {
            assert_eq!(quality, Quality::Optimal);
        } else {
            assert_eq!(quality, Quality::Bounded(bound));
        }
        // An optimal configuration needs no bound: its plan is optimal.
        let optimal = SearchConfig::astar(planners::config::HeuristicKind::LmCut);
        let planned = plan(
            &s.world,
            &s.goal,
            &s.name,
            &canned(&TWO_ARMS),
            &optimal,
            &Limits::default(),
        )
        .unwrap();
        assert_eq!(planned.lower_bound, None);
        assert!(planned.improvements.is_empty());
        assert_eq!(planned.quality(&optimal), Some(Quality::Optimal));
    }

    #[test]
    fn quality_says_the_bound_and_the_gap_relative_to_it() {
        let bound = LowerBound {
            cost: 44,
            source: planners::BoundSource::LmCut,
            time: Duration::ZERO,
        };
        // (52 - 44) / 44 = 18.2%, the example.
        assert_eq!(
            Quality::of(52, false, Some(bound)).describe(52),
            "plan cost 52, lower bound 44 (h^LM-cut of the initial state), gap 18%"
        );
        assert_eq!(Quality::of(44, false, Some(bound)), Quality::Optimal);
        assert_eq!(
            Quality::of(52, true, None).describe(52),
            "plan cost 52, optimal"
        );
        assert_eq!(
            Quality::of(52, false, None).describe(52),
            "plan cost 52, no lower bound computed"
        );
        let zero = LowerBound { cost: 0, ..bound };
        assert_eq!(
            Quality::of(3, false, Some(zero)).describe(3),
            "plan cost 3, lower bound 0 (h^LM-cut of the initial state), gap unbounded"
        );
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
