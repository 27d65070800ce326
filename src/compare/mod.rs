//! The comparison harness behind `armplan compare`.
//!
//! It owns the grid `task × backend × configuration`: loading the tasks
//! ([`tasks`]), running each cell through the [`Planner`] trait with the
//! same [`Limits`], checking every returned plan with the project's
//! validator, and turning the results into [`Row`]s that [`report`] prints
//! as Markdown or CSV and [`plot`] draws.
//!
//! Invariants:
//! - rows come back in grid order (task, then backend, then configuration)
//!   whether the cells ran sequentially or in parallel, so reports are
//!   reproducible;
//! - a row's `total_time` is the wall-clock time from the parsed task to the
//!   validated plan, plus the time it took to read and parse the task's
//!   files, so both backends are charged for the same work;
//! - an in-process backend's peak memory is its cell's own: the process's
//!   peak is reset before each cell ([`reset_peak_memory`]);
//! - sequential is the default: timings taken while other cells share the
//!   CPU are not comparable, so parallel runs (`--jobs`) are for throughput.

pub mod plot;
pub mod report;
pub mod tasks;

use std::fmt;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use planners::config::SearchConfig;
use planners::task::Cost;
use planners::{Limit, Limits, Outcome, Planner, PlanningInput};

pub use tasks::Task;

/// How one cell of the grid ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// A plan was found and the validator accepted it.
    Solved,
    /// The backend proved that no plan exists.
    Unsolvable,
    /// The search ended without a plan and without a proof.
    NoPlan,
    Limit(Limit),
    Cancelled,
    /// The backend failed, or returned a plan the validator refused.
    Error(String),
}

impl Status {
    pub fn is_solved(&self) -> bool {
        *self == Status::Solved
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Status::Solved => "yes",
            Status::Unsolvable => "unsolvable",
            Status::NoPlan => "no plan",
            Status::Limit(Limit::Time) => "time limit",
            Status::Limit(Limit::Memory) => "memory limit",
            Status::Cancelled => "cancelled",
            Status::Error(_) => "error",
        })
    }
}

/// One cell of the grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub task: String,
    pub backend: String,
    pub config: String,
    pub status: Status,
    pub cost: Option<Cost>,
    pub length: Option<usize>,
    pub expanded: Option<u64>,
    pub search_time: Option<Duration>,
    pub total_time: Duration,
    pub peak_memory_kb: Option<u64>,
    /// `total_time` divided by the baseline's on the same task, when the
    /// baseline solved it and this row did too.
    pub ratio: Option<f64>,
    /// For a plan of a scenario: the makespan of the exact scheduler's
    /// schedule and the lower bound it proved (equal when it is optimal).
    pub makespan: Option<usize>,
    pub makespan_bound: Option<usize>,
    /// For a plan: an admissible lower bound on the task's optimal cost,
    /// the plan's cost when the configuration is optimal
    /// ([`planners::lower_bound`] on the same task otherwise, not charged
    /// to the row's times); with the heuristic that gave it (`None` for an
    /// optimal configuration).
    pub cost_bound: Option<Cost>,
    pub cost_bound_source: Option<planners::BoundSource>,
    /// For a plan: when the first plan and the returned (best) plan were
    /// found, from the start of the call. A single search's only plan is
    /// both, found at the end of its search; an anytime search reports
    /// each of its plans (the native planner does; Fast Downward's are
    /// read at the end, so both are its total time).
    pub first_plan_at: Option<Duration>,
    pub best_plan_at: Option<Duration>,
}

/// A backend in the grid, under the name the report uses.
pub struct Backend {
    pub name: String,
    pub planner: std::sync::Arc<dyn Planner>,
}

/// Checks a plan against its task; returns why it is invalid.
pub type PlanCheck = dyn Fn(&Task, &planners::Plan) -> Result<(), String> + Sync;

/// The project's validator as a [`PlanCheck`]: the plan must apply, reach
/// the goal, and cost what it claims.
pub fn validate_plan(task: &Task, plan: &planners::Plan) -> Result<(), String> {
    planners::validate_and_check_cost(&task.domain, &task.problem, plan).map_err(|e| e.to_string())
}

/// Runs one cell.
pub fn run_cell(
    task: &Task,
    backend: &Backend,
    config: &SearchConfig,
    limits: &Limits,
    check: &PlanCheck,
) -> Row {
    let input = PlanningInput {
        domain: &task.domain,
        problem: &task.problem,
    };
    reset_peak_memory();
    let found = std::sync::Arc::new(Mutex::new(Vec::new()));
    let limits = &Limits {
        progress: Some(plan_times(limits.progress.clone(), found.clone())),
        ..limits.clone()
    };
    let start = Instant::now();
    let result = backend.planner.solve(input, config, limits);
    let wall = start.elapsed() + task.load_time;
    let found = found.lock().map(|v| v.clone()).unwrap_or_default();
    let mut row = Row {
        task: task.name.clone(),
        backend: backend.name.clone(),
        config: config_label(config),
        status: Status::NoPlan,
        cost: None,
        length: None,
        expanded: None,
        search_time: None,
        total_time: wall,
        peak_memory_kb: None,
        ratio: None,
        makespan: None,
        makespan_bound: None,
        cost_bound: None,
        cost_bound_source: None,
        first_plan_at: None,
        best_plan_at: None,
    };
    let outcome = match result {
        Ok(o) => o,
        Err(e) => {
            row.status = Status::Error(e.to_string());
            return row;
        }
    };
    let stats = outcome.stats();
    row.expanded = Some(stats.expanded);
    row.search_time = Some(stats.search_time);
    row.peak_memory_kb = stats.peak_memory_kb;
    row.status = match &outcome {
        Outcome::Solved { plan, .. } => match check(task, plan) {
            Ok(()) => {
                row.cost = Some(plan.cost);
                row.length = Some(plan.len());
                if let Some((m, bound)) = task.world.as_ref().and_then(|w| makespan_of(w, plan)) {
                    row.makespan = Some(m);
                    row.makespan_bound = Some(bound);
                }
                let at_end = stats.total_time;
                row.first_plan_at = Some(found.first().copied().unwrap_or(at_end));
                row.best_plan_at = Some(found.last().copied().unwrap_or(at_end));
                set_cost_bound(&mut row, task, config, plan.cost);
                Status::Solved
            }
            Err(why) => Status::Error(format!("invalid plan: {why}")),
        },
        Outcome::Unsolvable { .. } => Status::Unsolvable,
        Outcome::NoPlanFound { .. } => Status::NoPlan,
        Outcome::LimitReached { which, .. } => Status::Limit(*which),
        Outcome::Cancelled { .. } => Status::Cancelled,
    };
    row
}

/// How a row names its configuration: an alias by its name (an alias's
/// expansion runs to thousands of characters), anything else in Fast
/// Downward's syntax.
pub fn config_label(config: &SearchConfig) -> String {
    config.alias.clone().unwrap_or_else(|| config.to_string())
}

/// A progress callback that records when each reported plan was found,
/// then passes the report on to `inner`.
fn plan_times(
    inner: Option<planners::ProgressFn>,
    into: std::sync::Arc<Mutex<Vec<Duration>>>,
) -> planners::ProgressFn {
    std::sync::Arc::new(move |p: &planners::Progress| {
        if p.plan.is_some() {
            if let Ok(mut v) = into.lock() {
                v.push(p.elapsed);
            }
        }
        if let Some(f) = &inner {
            f(p);
        }
    })
}

/// Fills the row's lower bound on the optimal cost (see [`Row::cost_bound`]).
fn set_cost_bound(row: &mut Row, task: &Task, config: &SearchConfig, cost: Cost) {
    if config.is_optimal() {
        row.cost_bound = Some(cost);
        return;
    }
    let limits = Limits {
        time: Some(workshop::planning::BOUND_TIME),
        ..Limits::default()
    };
    let landmarks = workshop::planning::BOUND_WITH_LANDMARKS;
    if let Ok(Some(b)) = planners::lower_bound(&task.domain, &task.problem, &limits, landmarks) {
        row.cost_bound = Some(b.cost.min(cost));
        row.cost_bound_source = Some(b.source);
    }
}

/// The exact scheduler's makespan of `plan` on `world`'s arms and the
/// lower bound it proved, within the time [`armplan run`] gives it; `None`
/// when the plan does not translate to the world's operations. Not charged
/// to the row's times: it is the same work whichever backend planned.
fn makespan_of(world: &workshop::world::World, plan: &planners::Plan) -> Option<(usize, usize)> {
    let ops = workshop::execution::executor::resolve(world, plan).ok()?;
    let deadline = Instant::now() + workshop::planning::SCHEDULE_TIME;
    let s = workshop::execution::exact::schedule_exact(world.workspace(), &ops, Some(deadline));
    Some((s.schedule.makespan(), s.lower_bound))
}

/// Runs one cell `repeat` times (at least once) and keeps the fastest run
/// by total time. Interference from other processes only ever slows a run
/// down, so the fastest of several is the steadiest measure of what the
/// backend itself costs; both backends get the same number of runs. A cell
/// that did not solve its task on the first run is not repeated (it is
/// usually a time limit, and would cost the limit again).
pub fn run_cell_repeated(
    task: &Task,
    backend: &Backend,
    config: &SearchConfig,
    limits: &Limits,
    check: &PlanCheck,
    repeat: usize,
) -> Row {
    let mut best = run_cell(task, backend, config, limits, check);
    for _ in 1..repeat {
        if !keep_faster(&mut best, || run_cell(task, backend, config, limits, check)) {
            break;
        }
    }
    best
}

/// One more run of a cell whose best row so far is `best`: runs it only if
/// `best` solved the task, and keeps the faster row, or the new one if it
/// failed (a later run failing is news the report must show). Returns
/// whether it ran.
fn keep_faster(best: &mut Row, run: impl FnOnce() -> Row) -> bool {
    if !best.status.is_solved() {
        return false;
    }
    let row = run();
    if !row.status.is_solved() || row.total_time < best.total_time {
        *best = row;
    }
    true
}

/// Resets this process's peak resident memory (`VmHWM`), which an
/// in-process backend reports as its peak: without the reset, every cell
/// would report the largest peak of all cells before it. Linux only (writing
/// `5` to `/proc/self/clear_refs`); elsewhere, or if it fails, peaks are
/// cumulative. Meaningless when cells run in parallel.
///
/// The reset sets the peak to the current resident set, which still holds
/// the heap that earlier cells freed but the allocator kept, and glibc
/// behaves differently after a large block was freed (see below). With
/// glibc, the allocator is first put back in a fresh process's state, so
/// the peak is this cell's own, as a separate `armplan plan` process would
/// report it (README, "Performance").
fn reset_peak_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: `malloc_trim` only returns free heap pages to the kernel; it
    // takes no pointers and is safe to call at any time.
    unsafe {
        // Large blocks from mmap, as in a fresh process: glibc raises this
        // threshold after a large block is freed, and a growing vector
        // then reallocates on the heap by copying, old and new copies both
        // resident, instead of remapping its pages.
        libc::mallopt(libc::M_MMAP_THRESHOLD, 128 * 1024);
        libc::malloc_trim(0);
    }
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// What [`run_grid`] runs: every task with every backend and every
/// configuration, one cell each.
#[derive(Clone, Copy)]
pub struct Grid<'a> {
    pub tasks: &'a [Task],
    pub backends: &'a [Backend],
    pub configs: &'a [SearchConfig],
}

/// Runs the whole grid, `jobs` cells at a time (1: sequentially, in order),
/// each cell `repeat` times (see [`run_cell_repeated`]), calling `done`
/// after each cell. Rows are returned in grid order.
///
/// Sequentially, the repeats are interleaved: a first pass runs every
/// cell once, and each further pass runs every cell that solved its task
/// again, so the runs of one cell are spread over the whole measurement.
/// A shared machine's speed drifts over minutes (README, "Performance");
/// back-to-back repeats could then catch one backend's cells in a slow
/// phase and the other's in a fast one, which interleaving evens out.
/// `done` sees each cell once, after the first pass.
pub fn run_grid(
    grid: Grid<'_>,
    limits: &Limits,
    jobs: usize,
    repeat: usize,
    check: &PlanCheck,
    done: &(dyn Fn(&Row) + Sync),
) -> Vec<Row> {
    let Grid {
        tasks,
        backends,
        configs,
    } = grid;
    let cells: Vec<(usize, usize, usize)> = (0..tasks.len())
        .flat_map(|t| {
            (0..backends.len()).flat_map(move |b| (0..configs.len()).map(move |c| (t, b, c)))
        })
        .collect();
    let run = |&(t, b, c): &(usize, usize, usize)| {
        let row = run_cell_repeated(&tasks[t], &backends[b], &configs[c], limits, check, repeat);
        done(&row);
        row
    };
    if jobs <= 1 {
        let once = |&(t, b, c): &(usize, usize, usize)| {
            run_cell(&tasks[t], &backends[b], &configs[c], limits, check)
        };
        let mut best: Vec<Row> = cells
            .iter()
            .map(|cell| {
                let row = once(cell);
                done(&row);
                row
            })
            .collect();
        for _ in 1..repeat {
            for (row, cell) in best.iter_mut().zip(&cells) {
                keep_faster(row, || once(cell));
            }
        }
        return best;
    }
    let slots: Vec<Mutex<Option<Row>>> = cells.iter().map(|_| Mutex::new(None)).collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build();
    let fill = || {
        rayon::scope(|s| {
            for (i, cell) in cells.iter().enumerate() {
                let slots = &slots;
                let run = &run;
                s.spawn(move |_| {
                    let row = run(cell);
                    // A poisoned slot means a cell panicked; that panic is
                    // propagated by the scope anyway.
                    if let Ok(mut slot) = slots[i].lock() {
                        *slot = Some(row);
                    }
                });
            }
        })
    };
    match pool {
        Ok(pool) => pool.install(fill),
        // No thread pool (resource exhaustion): rayon's global pool still
        // gives correct results.
        Err(_) => fill(),
    }
    slots
        .into_iter()
        .filter_map(|m| m.into_inner().ok().flatten())
        .collect()
}

/// Fills the `ratio` column: each solved row's total time divided by the
/// baseline's (backend and configuration as written in the rows) on the
/// same task, when the baseline solved it.
pub fn apply_baseline(rows: &mut [Row], backend: &str, config: &str) {
    let base: Vec<(String, Duration)> = rows
        .iter()
        .filter(|r| r.backend == backend && r.config == config && r.status.is_solved())
        .map(|r| (r.task.clone(), r.total_time))
        .collect();
    for row in rows.iter_mut() {
        row.ratio = None;
        if !row.status.is_solved() {
            continue;
        }
        if let Some((_, t)) = base.iter().find(|(task, _)| *task == row.task) {
            if !t.is_zero() {
                row.ratio = Some(row.total_time.as_secs_f64() / t.as_secs_f64());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn row(task: &str, backend: &str, status: Status, total_ms: u64) -> Row {
        Row {
            task: task.into(),
            backend: backend.into(),
            config: "astar(lmcut())".into(),
            status,
            cost: Some(2),
            length: Some(2),
            expanded: Some(10),
            search_time: Some(Duration::from_millis(total_ms / 2)),
            total_time: Duration::from_millis(total_ms),
            peak_memory_kb: Some(2048),
            ratio: None,
            makespan: None,
            makespan_bound: None,
            cost_bound: None,
            cost_bound_source: None,
            first_plan_at: None,
            best_plan_at: None,
        }
    }

    #[test]
    fn ratios_are_against_the_baseline_on_the_same_task() {
        let mut rows = vec![
            row("a", "native", Status::Solved, 10),
            row("a", "fast-downward", Status::Solved, 40),
            row("b", "native", Status::Limit(Limit::Time), 1000),
            row("b", "fast-downward", Status::Solved, 300),
            row("c", "native", Status::Solved, 5),
            row("c", "fast-downward", Status::Unsolvable, 50),
        ];
        apply_baseline(&mut rows, "fast-downward", "astar(lmcut())");
        let ratios: Vec<Option<f64>> = rows.iter().map(|r| r.ratio).collect();
        assert_eq!(
            ratios,
            vec![Some(0.25), Some(1.0), None, Some(1.0), None, None]
        );
    }

    /// Delegates to the native planner after sleeping the next duration of
    /// its schedule (the last one from then on); a row's `expanded` is the
    /// call's number, so it tells which run the row came from.
    struct Scheduled {
        sleeps_ms: Vec<u64>,
        calls: std::sync::Arc<std::sync::atomic::AtomicUsize>,
        solve: bool,
    }

    impl Planner for Scheduled {
        fn name(&self) -> &str {
            "scheduled"
        }

        fn solve(
            &self,
            input: PlanningInput<'_>,
            config: &SearchConfig,
            limits: &Limits,
        ) -> Result<Outcome, planners::PlanError> {
            let call = self.calls.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            let ms = self.sleeps_ms[call.min(self.sleeps_ms.len() - 1)];
            std::thread::sleep(Duration::from_millis(ms));
            let mut outcome = planners::NativePlanner.solve(input, config, limits)?;
            if let Outcome::Solved { stats, .. } = &mut outcome {
                stats.expanded = call as u64;
            }
            if !self.solve {
                return Ok(Outcome::NoPlanFound {
                    stats: outcome.stats().clone(),
                });
            }
            Ok(outcome)
        }
    }

    fn one_step_task() -> Task {
        let domain = planners::pddl::parse_domain(
            "(define (domain d) (:predicates (p)) (:action a :parameters () :effect (p)))",
            "d.pddl",
        )
        .expect("domain");
        let problem = planners::pddl::parse_problem(
            "(define (problem q) (:domain d) (:init) (:goal (p)))",
            "q.pddl",
        )
        .expect("problem");
        Task {
            name: "q".into(),
            domain,
            problem,
            load_time: Duration::ZERO,
            world: None,
        }
    }

    /// A scheduled backend and the handle on its call count.
    fn scheduled(
        sleeps_ms: &[u64],
        solve: bool,
    ) -> (Backend, std::sync::Arc<std::sync::atomic::AtomicUsize>) {
        let calls = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let backend = Backend {
            name: "scheduled".into(),
            planner: std::sync::Arc::new(Scheduled {
                sleeps_ms: sleeps_ms.to_vec(),
                calls: calls.clone(),
                solve,
            }),
        };
        (backend, calls)
    }

    #[test]
    fn scenario_rows_carry_the_exact_makespan_and_its_bound() {
        let path =
            std::path::Path::new(crate::repo::SCENARIO_DIR).join("five-blocks-two-arms.toml");
        let task = tasks::load_scenario(&path).unwrap();
        let native = Backend {
            name: "native".into(),
            planner: std::sync::Arc::new(planners::NativePlanner),
        };
        let config = workshop::planning::parse_config("astar(lmcut())").unwrap();
        let row = run_cell(&task, &native, &config, &Limits::default(), &validate_plan);
        assert_eq!(row.status, Status::Solved);
        assert_eq!(row.length, Some(10));
        // The README's table: 10 steps, shortest schedule 8, proved.
        assert_eq!(row.makespan, Some(8));
        assert_eq!(row.makespan_bound, Some(8));
        // A PDDL task has no arms to schedule on.
        let pddl = run_cell(
            &one_step_task(),
            &native,
            &config,
            &Limits::default(),
            &validate_plan,
        );
        assert_eq!(pddl.status, Status::Solved);
        assert_eq!((pddl.makespan, pddl.makespan_bound), (None, None));
    }

    #[test]
    fn repeated_cells_keep_the_fastest_run() {
        let task = one_step_task();
        let config = workshop::planning::parse_config("astar(blind())").expect("config");
        let (backend, calls) = scheduled(&[60, 1, 40], true);
        let limits = Limits::default();
        let row = run_cell_repeated(&task, &backend, &config, &limits, &validate_plan, 3);
        assert_eq!(calls.load(std::sync::atomic::Ordering::SeqCst), 3);
        assert_eq!(row.status, Status::Solved);
        // The second run (call 1) slept 1 ms against 60 and 40.
        assert_eq!(row.expanded, Some(1));
        assert!(row.total_time < Duration::from_millis(40));
    }

    #[test]
    fn sequential_repeats_are_interleaved_across_cells() {
        // Two cells share one backend's schedule: back to back, the first
        // cell would get the two slow runs; interleaved, each cell gets one
        // slow and one fast run.
        let task = one_step_task();
        let configs = [
            workshop::planning::parse_config("astar(blind())").expect("config"),
            workshop::planning::parse_config("astar(hmax())").expect("config"),
        ];
        let (backend, calls) = scheduled(&[60, 60, 1, 1], true);
        let rows = run_grid(
            Grid {
                tasks: std::slice::from_ref(&task),
                backends: std::slice::from_ref(&backend),
                configs: &configs,
            },
            &Limits::default(),
            1,
            2,
            &validate_plan,
            &|_| {},
        );
        assert_eq!(calls.load(std::sync::atomic::Ordering::SeqCst), 4);
        assert_eq!(rows.len(), 2);
        for row in &rows {
            assert_eq!(row.status, Status::Solved);
            assert!(row.total_time < Duration::from_millis(40), "{row:?}");
        }
    }

    #[test]
    fn unsolved_cells_run_once_in_a_repeated_grid() {
        let task = one_step_task();
        let config = workshop::planning::parse_config("astar(blind())").expect("config");
        let (backend, calls) = scheduled(&[0], false);
        let rows = run_grid(
            Grid {
                tasks: std::slice::from_ref(&task),
                backends: std::slice::from_ref(&backend),
                configs: std::slice::from_ref(&config),
            },
            &Limits::default(),
            1,
            5,
            &validate_plan,
            &|_| {},
        );
        assert_eq!(rows.len(), 1);
        assert_eq!(rows[0].status, Status::NoPlan);
        assert_eq!(calls.load(std::sync::atomic::Ordering::SeqCst), 1);
    }

    #[test]
    fn status_words() {
        assert_eq!(Status::Solved.to_string(), "yes");
        assert_eq!(Status::Limit(Limit::Memory).to_string(), "memory limit");
        assert_eq!(Status::Error("x".into()).to_string(), "error");
    }
}
