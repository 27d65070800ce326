//! The native planning backend: grounding, a relaxed-reachability check,
//! heuristic search and plan validation, in-process.
//!
//! One call runs the whole pipeline under one set of [`Limits`]:
//!
//! 1. ground the task (`crate::ground`), with a watchdog thread that
//!    cancels grounding when the deadline passes or the caller cancels, so
//!    that a huge grounding cannot overrun the time limit;
//! 2. check relaxed reachability of the goal
//!    (`crate::search::reachability`): goal atoms that no action sequence
//!    can make true are reported by name as
//!    [`Unsolvability::GoalUnreachable`], before any search;
//! 3. build the configured heuristics and run the configured engine
//!    (`crate::search`);
//! 4. turn the operator sequence into a [`Plan`] and check it twice before
//!    returning it: replayed on the ground task, and by the independent
//!    validator on the AST (`crate::validate`). A plan failing either check
//!    is a bug of ours: the call returns [`PlanError::Backend`] with the
//!    reason, never an invalid plan.
//!
//! [`crate::solve`] and [`crate::solve_text`] are this backend's function
//! form; [`NativePlanner`] is its [`Planner`] form. Nothing here prints.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::config::{SearchConfig, SearchOptions};
use crate::ground::{self, GroundError, GroundOptions};
use crate::pddl::ast::{Atom, Condition, Domain, Problem, Span};
use crate::plan::{Plan, PlanStep};
use crate::planner::{
    Limit, Limits, Outcome, PlanError, Planner, PlanningInput, Progress, Stats, Unsolvability,
    UnsupportedConfig,
};
use crate::search::{self, reachability, EngineSpec, Evaluators, SearchOutcome, Stop};
use crate::search::{peak_memory_kb, Control};
use crate::state::{apply, State};
use crate::task::{Cost, OpId, Task};

/// The native backend (see the module documentation).
#[derive(Clone, Copy, Debug, Default)]
pub struct NativePlanner;

impl Planner for NativePlanner {
    fn name(&self) -> &str {
        "native"
    }

    fn solve(
        &self,
        input: PlanningInput<'_>,
        config: &SearchConfig,
        limits: &Limits,
    ) -> Result<Outcome, PlanError> {
        solve_from(input.domain, input.problem, config, limits, Instant::now())
    }
}

/// Parses the domain and problem texts, then solves as [`solve_from`];
/// parsing counts towards the grounding time and the time limit.
pub(crate) fn solve_text(
    text: crate::PddlText<'_>,
    config: &SearchConfig,
    limits: &Limits,
) -> Result<Outcome, PlanError> {
    let start = Instant::now();
    let (domain, problem) = crate::pddl::parse_task(text)?;
    solve_from(&domain, &problem, config, limits, start)
}

/// Solves a parsed task. `start` is when the call began: the time limit
/// and the reported grounding time (parsing included) count from it.
pub(crate) fn solve_from(
    domain: &Domain,
    problem: &Problem,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
) -> Result<Outcome, PlanError> {
    if config.heuristics.is_empty() && config.open.is_none() {
        // Only a configuration built in code can be like this; the parser
        // requires a heuristic (except in `eager(OPEN)` and `lazy(OPEN)`,
        // whose open list may order by g alone).
        return Err(UnsupportedConfig::NoHeuristic(config.to_string()).into());
    }
    let deadline = limits.time.map(|t| start + t);
    let mut stats = Stats::default();
    if limits.is_cancelled() {
        return Ok(Outcome::Cancelled {
            stats: finished(stats, start),
        });
    }

    let grounded = ground_watched(domain, problem, limits, deadline);
    stats.grounding_time = start.elapsed();
    let task = match grounded {
        Ok(task) => task,
        Err(GroundError::Cancelled) => {
            return Ok(grounding_stopped(limits, finished(stats, start)));
        }
        Err(e) => return Err(e.into()),
    };
    let task_bytes = search::task_memory_bytes(&task);
    if limits
        .memory_mb
        .is_some_and(|mb| task_bytes > mb.saturating_mul(1 << 20))
    {
        return Ok(Outcome::LimitReached {
            which: Limit::Memory,
            stats: finished(stats, start),
        });
    }

    stats.facts = Some(task.facts().len());
    stats.operators = Some(task.operators().len());
    let atoms = unreachable_goal_atoms(domain, problem, &task, limits, deadline);
    if !atoms.is_empty() {
        return Ok(Outcome::Unsolvable {
            reason: Unsolvability::GoalUnreachable { atoms },
            stats: finished(stats, start),
        });
    }

    let cx = SearchContext {
        task: &task,
        domain,
        problem,
        limits,
        deadline,
        start,
        task_bytes,
    };
    let search_start = Instant::now();
    let searched = iterate(&cx, config, &mut stats)?;
    stats.search_time = search_start.elapsed();
    cx.outcome(searched, stats)
}

/// `stats` completed with the call's total time and peak memory.
fn finished(mut stats: Stats, start: Instant) -> Stats {
    stats.total_time = start.elapsed();
    stats.peak_memory_kb = peak_memory_kb();
    stats
}

/// The outcome of a grounding that the watchdog stopped: cancelled if the
/// caller cancelled, else out of time.
fn grounding_stopped(limits: &Limits, stats: Stats) -> Outcome {
    if limits.is_cancelled() {
        Outcome::Cancelled { stats }
    } else {
        Outcome::LimitReached {
            which: Limit::Time,
            stats,
        }
    }
}

/// What every search phase of one call shares: the ground task, the AST
/// it came from (to validate plans), the limits and the clock.
struct SearchContext<'a> {
    task: &'a Task,
    domain: &'a Domain,
    problem: &'a Problem,
    limits: &'a Limits,
    deadline: Option<Instant>,
    /// When the call began.
    start: Instant,
    /// The ground task's memory, which counts towards the memory limit.
    task_bytes: u64,
}

/// What the search phases of one call found.
struct Searched {
    /// The cheapest plan, as operators, with its cost.
    best: Option<(Vec<OpId>, Cost)>,
    /// Why the iteration stopped early (a limit, cancellation), if it did.
    stopped: Option<Stop>,
}

/// Runs the searches of `config` on the task: one for a single search,
/// the phases of an iterated one, each bounded by the best cost so far.
/// Adds each phase's counts to `stats`; in an iteration, every better
/// plan is validated and reported through `limits.progress` as found.
fn iterate(
    cx: &SearchContext<'_>,
    config: &SearchConfig,
    stats: &mut Stats,
) -> Result<Searched, PlanError> {
    // Fast Downward's --if-unit-cost: every operator costs 1.
    let unit_cost = cx.task.operators().iter().all(|o| o.cost == 1);
    let chosen = config.for_task_costs(unit_cost);
    let config = &chosen;
    // A single search is an iteration of one phase.
    let single = [config.clone()];
    let phases: &[SearchConfig] = if config.phases.is_empty() {
        &single
    } else {
        &config.phases
    };
    let reports = config.phases.len() > 1 || config.options.repeat_last;
    let mut best: Option<(Vec<OpId>, Cost)> = None;
    let mut last_found = false;
    let mut done = 0usize;
    while let Some(index) = next_phase(done, phases.len(), &config.options, last_found) {
        let mut phase_config = phases[index].clone();
        if let Some((_, c)) = &best {
            phase_config.options.bound = Some(phase_config.options.bound.map_or(*c, |b| b.min(*c)));
        }
        done += 1;
        let mut run = run_phase(cx, &phase_config)?;
        add_phase_stats(stats, &mut run, done == 1);
        last_found = false;
        match run.outcome {
            SearchOutcome::Solved { plan: ops, .. } => {
                last_found = true;
                let cost = plan_cost(cx.task, &ops);
                if best.as_ref().is_none_or(|(_, b)| cost < *b) {
                    if reports {
                        cx.report_plan(stats, &ops, cost)?;
                    }
                    best = Some((ops, cost));
                }
            }
            SearchOutcome::Exhausted => {}
            SearchOutcome::Stopped(stop) => {
                return Ok(Searched {
                    best,
                    stopped: Some(stop),
                })
            }
        }
    }
    Ok(Searched {
        best,
        stopped: None,
    })
}

/// The index of the phase to run after `done` of the `count` phases, or
/// `None` when the iteration ends. As Fast Downward's iterated search:
/// the phases in order, then the last one again while it finds better
/// plans (`repeat_last`); a phase that finds nothing ends the iteration
/// unless `continue_on_fail`.
fn next_phase(done: usize, count: usize, opts: &SearchOptions, last_found: bool) -> Option<usize> {
    if done > 0 && !last_found && !opts.continue_on_fail {
        None
    } else if done < count {
        Some(done)
    } else if opts.repeat_last && last_found {
        Some(count - 1)
    } else {
        None
    }
}

/// Adds the counts of one phase to the call's; the first phase also gives
/// the initial h-value and the landmark statistics.
fn add_phase_stats(stats: &mut Stats, run: &mut PhaseRun, first: bool) {
    stats.expanded += run.stats.expanded;
    stats.evaluated += run.stats.evaluated;
    stats.generated += run.stats.generated;
    stats.reopened += run.stats.reopened;
    stats.dead_ends += run.stats.dead_ends;
    if first {
        stats.initial_h = run.stats.initial_h;
        stats.landmarks = run.landmarks.take();
    }
}

/// The cost of an operator sequence on `task`.
fn plan_cost(task: &Task, ops: &[OpId]) -> Cost {
    ops.iter()
        .fold(0, |c: Cost, &o| c.saturating_add(task.operator(o).cost))
}

impl SearchContext<'_> {
    /// Reports a better plan of an iteration through the caller's
    /// progress callback, if any, after checking it.
    fn report_plan(&self, stats: &Stats, ops: &[OpId], cost: Cost) -> Result<(), PlanError> {
        let Some(report) = self.limits.progress.as_deref() else {
            return Ok(());
        };
        let plan = to_plan(self.task, ops, cost);
        check_plan(self.task, self.domain, self.problem, ops, &plan)?;
        report(&Progress {
            expanded: stats.expanded,
            evaluated: stats.evaluated,
            generated: stats.generated,
            bound: Some(cost),
            elapsed: self.start.elapsed(),
            plan: Some(Arc::new(plan)),
        });
        Ok(())
    }

    /// The call's outcome from what the search found: the best plan,
    /// checked, if there is one; else why there is none.
    fn outcome(&self, searched: Searched, mut stats: Stats) -> Result<Outcome, PlanError> {
        let start = self.start;
        Ok(match (searched.best, searched.stopped) {
            (Some((ops, cost)), _) => {
                let plan = to_plan(self.task, &ops, cost);
                check_plan(self.task, self.domain, self.problem, &ops, &plan)?;
                stats.plan_length = Some(plan.len());
                stats.plan_cost = Some(plan.cost);
                Outcome::Solved {
                    plan,
                    stats: finished(stats, start),
                }
            }
            (None, Some(Stop::Limit(which))) => Outcome::LimitReached {
                which,
                stats: finished(stats, start),
            },
            (None, Some(Stop::Cancelled)) => Outcome::Cancelled {
                stats: finished(stats, start),
            },
            // A first phase that exhausts its (unbounded) search proves the
            // task unsolvable; the phases after it only run with a bound.
            (None, None) => Outcome::Unsolvable {
                reason: Unsolvability::SearchExhausted,
                stats: finished(stats, start),
            },
        })
    }
}

/// What one search phase returns.
struct PhaseRun {
    outcome: SearchOutcome,
    stats: search::SearchStats,
    landmarks: Option<crate::planner::LandmarkStats>,
}

/// Runs one search on the task with `config` (a single search, not an
/// iteration).
fn run_phase(cx: &SearchContext<'_>, config: &SearchConfig) -> Result<PhaseRun, PlanError> {
    // Heuristics and the search see the costs their cost types ask for;
    // the plan's cost is the task's.
    let cost_tasks = search::CostTasks::for_config(cx.task, config);
    let search_task = cost_tasks.get(cx.task, config.options.cost_type);
    let mut evals = Evaluators::for_config_with(cx.task, Some(&cost_tasks), config)
        .map_err(UnsupportedConfig::from)?;
    let landmarks = evals.landmark_stats();
    let spec = EngineSpec::for_config(config);
    let mut control = Control::new(cx.start);
    control.deadline = cx.deadline;
    control.memory_limit = cx.limits.memory_mb.map(|mb| mb.saturating_mul(1 << 20));
    control.base_memory = cx.task_bytes;
    control.cancel = cx.limits.cancel.as_deref();
    control.progress = cx.limits.progress.as_deref();
    let result = search::search(search_task, &spec, &mut evals, &mut control);
    Ok(PhaseRun {
        outcome: result.outcome,
        stats: result.stats,
        landmarks,
    })
}

/// Grounds with a watchdog: a helper thread polls the caller's cancel flag
/// and the deadline every few milliseconds and raises the grounder's
/// cancel flag when either fires.
pub(crate) fn ground_watched(
    domain: &Domain,
    problem: &Problem,
    limits: &Limits,
    deadline: Option<Instant>,
) -> Result<Task, GroundError> {
    let stop = Arc::new(AtomicBool::new(false));
    let done = AtomicBool::new(false);
    let options = GroundOptions {
        cancel: Some(stop.clone()),
        ..GroundOptions::default()
    };
    if deadline.is_none() && limits.cancel.is_none() {
        return ground::ground_with(domain, problem, &options);
    }
    std::thread::scope(|scope| {
        scope.spawn(|| {
            while !done.load(Ordering::Relaxed) {
                let late = deadline.is_some_and(|d| Instant::now() >= d);
                if late || limits.is_cancelled() {
                    stop.store(true, Ordering::Relaxed);
                    return;
                }
                std::thread::sleep(Duration::from_millis(2));
            }
        });
        let result = ground::ground_with(domain, problem, &options);
        done.store(true, Ordering::Relaxed);
        result
    })
}

/// The goal atoms of `task` that are not relaxed-reachable, by name.
///
/// When some goal atom is unreachable, the grounder keeps the goal but
/// drops every operator (as Fast Downward's translator does), so in the
/// ground task every goal atom false initially looks unreachable, also
/// those some action could make true. To name only the culprits, each
/// candidate is then grounded alone as the goal: it is unreachable iff
/// that task's goal is unreachable too. This costs one grounding per
/// candidate, only on this failure path.
fn unreachable_goal_atoms(
    domain: &Domain,
    problem: &Problem,
    task: &Task,
    limits: &Limits,
    deadline: Option<Instant>,
) -> Vec<String> {
    let unreachable = |t: &Task| reachability::unreachable_goals(t, State::initial(t).as_ref());
    let candidates = unreachable(task);
    if candidates.is_empty() || candidates.len() == 1 || !task.operators().is_empty() {
        return candidates
            .iter()
            .map(|&f| task.fact(f).to_string())
            .collect();
    }
    candidates
        .iter()
        .filter(|&&f| {
            let fact = task.fact(f);
            let args: Vec<&str> = fact.args.iter().map(|a| a.as_str()).collect();
            let atom = Condition::Atom(Atom::ground(&fact.predicate, &args));
            let goal = if fact.negated {
                Condition::Not(Box::new(atom), Span::default())
            } else {
                atom
            };
            let single = Problem {
                goal,
                ..problem.clone()
            };
            // If this grounding fails (cancelled, too large), keep the
            // atom: it is at least a candidate.
            ground_watched(domain, &single, limits, deadline)
                .map_or(true, |t| !unreachable(&t).is_empty())
        })
        .map(|&f| task.fact(f).to_string())
        .collect()
}

/// The plan named as the PDDL actions the operators instantiate.
fn to_plan(task: &Task, ops: &[OpId], cost: Cost) -> Plan {
    Plan {
        steps: ops
            .iter()
            .map(|&o| {
                let op = task.operator(o);
                PlanStep {
                    action: op.action.clone(),
                    args: op.args.clone(),
                }
            })
            .collect(),
        cost,
        general_cost: task.uses_action_costs(),
    }
}

/// Checks a found plan by replaying it on the ground task and with the
/// independent validator; a failure is a bug, reported as a backend error.
fn check_plan(
    task: &Task,
    domain: &Domain,
    problem: &Problem,
    ops: &[OpId],
    plan: &Plan,
) -> Result<(), PlanError> {
    let bug = |message: String| PlanError::Backend {
        backend: "native".into(),
        message: format!("internal error, the plan found is invalid: {message}"),
    };
    let mut state = State::initial(task);
    let mut cost: Cost = 0;
    for (i, &o) in ops.iter().enumerate() {
        let op = task.operator(o);
        if !state.as_ref().contains_all(&op.pre) {
            return Err(bug(format!(
                "step {} {} is not applicable",
                i + 1,
                op.plan_name()
            )));
        }
        state = apply(op, state.as_ref());
        cost += op.cost;
    }
    if !state.as_ref().contains_all(task.goal()) {
        return Err(bug("the goal does not hold at the end".into()));
    }
    if cost != plan.cost {
        return Err(bug(format!(
            "its cost is {cost}, the search reported {}",
            plan.cost
        )));
    }
    crate::validate::validate_and_check_cost(domain, problem, plan).map_err(|e| bug(e.to_string()))
}
