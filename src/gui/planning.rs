//! Planning off the frame loop: one background thread per request, a
//! channel for the result, an atomic flag to cancel, a shared snapshot of
//! the search's progress.
//!
//! The app hands a [`PlanRequest`] (a copy of the world and goal, the
//! backend and the configuration) to [`PlanningJob::start`] and polls the
//! job once per frame; nothing here blocks the caller (the unit tests
//! wait for a job with its test-only `wait`). A job
//! that is dropped (a new Plan request, a new scenario, Cancel, closing the
//! window) sets its cancel flag, so the planner stops promptly and its
//! thread ends on its own; its result, if any, goes nowhere.
//!
//! Backends are behind the `planners` crate's [`Planner`] trait:
//! [`Backends`] finds the ones this machine has (Fast Downward may be
//! missing; its install hint is then what the GUI shows).

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use planners::config::SearchConfig;
use planners::task::Cost;
use planners::NativePlanner;
use planners::{Limits, LowerBound, Planner, Progress};

use workshop::goal::Goal;
use workshop::pddl::export;
use workshop::planning::{self, MakespanSearch, Planned, PlanningError, Solution};
use workshop::world::World;

pub use crate::backend::Backend;

/// The backends the window offers, one button each.
pub const OFFERED: [Backend; 2] = [Backend::Native, Backend::FastDownward];

/// The search configurations offered in the selector, in Fast Downward's
/// syntax so that both backends run the same strings.
pub const CONFIGS: [&str; 9] = [
    // The defaults of `workshop::planning::default_config`, in this order.
    "astar(lmcut())",
    "seq-sat-lama-2011",
    "lama-first",
    "lazy_greedy([ff()], preferred=[ff()])",
    // The assignment's FAQ: "for fast plan" and "for good compromise".
    "lazy_greedy([ff()])",
    "lazy_wastar([hmax()], w=5)",
    "eager_greedy([ff()], preferred=[ff()])",
    "eager_wastar([ff()], w=3)",
    "astar(blind())",
];

/// The backends available on this machine.
pub struct Backends {
    native: Arc<dyn Planner>,
    /// Fast Downward, or why it cannot be used (with the install hint).
    fast_downward: Result<Arc<dyn Planner>, String>,
}

impl Backends {
    /// Looks for Fast Downward (see `planners::fast_downward::locate`).
    pub fn detect() -> Backends {
        Backends {
            native: Arc::new(NativePlanner),
            fast_downward: crate::backend::planner(Backend::FastDownward, None),
        }
    }

    /// Only the native planner, and Fast Downward missing for `why` (tests,
    /// and the event-stream fuzzer, which must not start subprocesses).
    pub fn native_only(why: &str) -> Backends {
        Backends {
            native: Arc::new(NativePlanner),
            fast_downward: Err(why.to_string()),
        }
    }

    /// The planner of `backend`, or why it is unavailable.
    pub fn get(&self, backend: Backend) -> Result<Arc<dyn Planner>, String> {
        match backend {
            Backend::Native => Ok(self.native.clone()),
            Backend::FastDownward => self.fast_downward.clone(),
            Backend::Portfolio => Err("the window does not offer the portfolio".to_string()),
        }
    }

    /// Why `backend` is unavailable, if it is.
    pub fn unavailable(&self, backend: Backend) -> Option<&str> {
        match backend {
            Backend::Native => None,
            Backend::FastDownward => self.fast_downward.as_ref().err().map(String::as_str),
            Backend::Portfolio => Some("the window does not offer the portfolio"),
        }
    }
}

/// What a plan minimises, as `armplan run --objective` chooses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Objective {
    /// The sum of move costs (the configuration's search), then the
    /// shortest schedule of that plan.
    #[default]
    Cost,
    /// The number of parallel time steps (the makespan search), with the
    /// cost search as the fallback when it does not finish in
    /// [`MAKESPAN_SHARE`] of the time limit.
    Makespan,
}

impl Objective {
    pub fn name(self) -> &'static str {
        match self {
            Objective::Cost => "cost",
            Objective::Makespan => "makespan",
        }
    }
}

/// The part of the time limit the makespan search may take before the cost
/// search takes over (`armplan run` gives it half; the window, where a
/// person waits, a tenth).
pub const MAKESPAN_SHARE: u32 = 10;

/// What to plan.
#[derive(Clone, Debug)]
pub struct PlanRequest {
    pub world: World,
    pub goal: Goal,
    /// The problem name (the scenario's).
    pub name: String,
    pub backend: Backend,
    pub config: SearchConfig,
    /// The text of the configuration as selected, for display.
    pub config_text: String,
    pub time_limit: Option<Duration>,
    pub objective: Objective,
}

/// What came back: as from [`workshop::planning::plan`], which the
/// CLI's `armplan run` calls too, so the window shows the same validated
/// plan and the same schedule (with moves handed to idle arms).
#[derive(Debug)]
pub struct PlanResult {
    pub request: PlanRequest,
    pub outcome: Result<Planned, PlanningError>,
    /// With [`Objective::Makespan`]: what the makespan search proved, and
    /// whether its plan is the one returned (false: it stopped at its
    /// limit and `outcome` is the cost search's).
    pub makespan: Option<(MakespanSearch, bool)>,
}

/// One planner call running on its own thread.
pub struct PlanningJob {
    cancel: Arc<AtomicBool>,
    progress: Arc<Mutex<Progress>>,
    found: Arc<Mutex<Found>>,
    rx: Receiver<PlanResult>,
    started: Instant,
    request: PlanRequest,
}

/// What a running search has found so far: its lower bound and, for an
/// anytime search, each plan it reported, the newest checked and scheduled
/// so that the window can show and execute it before the search ends.
#[derive(Clone, Debug, Default)]
pub struct Found {
    /// The admissible lower bound, once computed (satisficing searches).
    pub bound: Option<LowerBound>,
    /// Each plan reported so far: its cost and when it was found.
    pub plans: Vec<(Cost, Duration)>,
    /// The cheapest plan so far as a checked solution, with its index in
    /// `plans`; `None` until the first one is checked.
    pub best: Option<(usize, Solution)>,
}

impl PlanningJob {
    /// Starts planning `request` with `planner` on a new thread.
    pub fn start(planner: Arc<dyn Planner>, request: PlanRequest) -> PlanningJob {
        let cancel = Arc::new(AtomicBool::new(false));
        let progress = Arc::new(Mutex::new(Progress::default()));
        let found = Arc::new(Mutex::new(Found::default()));
        let (tx, rx) = mpsc::channel();
        let checker = start_checker(&request, planner.name(), found.clone());
        let limits = Limits {
            time: request.time_limit,
            memory_mb: None,
            cancel: Some(cancel.clone()),
            progress: Some({
                let progress = progress.clone();
                let found = found.clone();
                Arc::new(move |p: &Progress| {
                    if let Some(plan) = &p.plan {
                        if let Ok(mut f) = found.lock() {
                            f.plans.push((plan.cost, p.elapsed));
                        }
                        if let Ok(checker) = checker.lock() {
                            let _ = checker.send(plan.clone());
                        }
                    }
                    if let Ok(mut slot) = progress.lock() {
                        *slot = p.clone();
                    }
                })
            }),
        };
        let started = Instant::now();
        let on_bound = found.clone();
        let copy = request.clone();
        std::thread::spawn(move || {
            let on_bound = move |b: &LowerBound| {
                if let Ok(mut f) = on_bound.lock() {
                    f.bound = Some(*b);
                }
            };
            let result = run_request(planner.as_ref(), request, &limits, &on_bound);
            // The receiver is gone when the job was dropped: nobody wants
            // the result any more.
            let _ = tx.send(result);
        });
        PlanningJob {
            cancel,
            progress,
            found,
            rx,
            started,
            request: copy,
        }
    }

    /// What was asked for.
    pub fn request(&self) -> &PlanRequest {
        &self.request
    }

    /// What the search has found so far, when its best checked plan is
    /// newer than the first `shown` plans.
    pub fn found_if_newer(&self, shown: usize) -> Option<Found> {
        let f = self.found.lock().ok()?;
        let (index, _) = f.best.as_ref()?;
        (index + 1 > shown).then(|| f.clone())
    }

    /// The lower bound and the costs of the plans found so far.
    pub fn found_summary(&self) -> (Option<LowerBound>, Option<Cost>) {
        self.found
            .lock()
            .map_or((None, None), |f| (f.bound, f.plans.last().map(|(c, _)| *c)))
    }

    /// The result, if the planner has finished.
    pub fn poll(&self) -> Option<PlanResult> {
        self.rx.try_recv().ok()
    }

    /// Waits at most `timeout` for the result.
    #[cfg(test)]
    pub fn wait(&self, timeout: Duration) -> Option<PlanResult> {
        self.rx.recv_timeout(timeout).ok()
    }

    /// Asks the planner to stop; it then reports `Cancelled`.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    pub fn is_cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// The last progress report (expanded states so far).
    pub fn progress(&self) -> Progress {
        self.progress.lock().map(|p| p.clone()).unwrap_or_default()
    }

    pub fn elapsed(&self) -> Duration {
        self.started.elapsed()
    }
}

impl Drop for PlanningJob {
    fn drop(&mut self) {
        self.cancel();
    }
}

/// A thread that checks and schedules each plan sent to it (an anytime
/// search's improvements, in order) and keeps the newest in `found.best`;
/// it ends when the sender is dropped with the search's limits. The
/// scheduling (up to a second) runs beside the search, not in it.
fn start_checker(
    request: &PlanRequest,
    backend: &str,
    found: Arc<Mutex<Found>>,
) -> Mutex<mpsc::Sender<Arc<planners::Plan>>> {
    let (tx, rx) = mpsc::channel::<Arc<planners::Plan>>();
    let world = request.world.clone();
    let goal = request.goal.clone();
    let backend = backend.to_string();
    std::thread::spawn(move || {
        let mut index = 0;
        while let Ok(mut plan) = rx.recv() {
            // Only the newest plan waiting is worth scheduling.
            while let Ok(newer) = rx.try_recv() {
                plan = newer;
                index += 1;
            }
            if let Ok(solution) = planning::check_plan(&world, &goal, &plan, &backend) {
                if let Ok(mut f) = found.lock() {
                    f.best = Some((index, solution));
                }
            }
            index += 1;
        }
    });
    Mutex::new(tx)
}

/// Plans `request` on the calling thread: the makespan search first when
/// the objective asks for it, then (or else) the configuration's search.
fn run_request(
    planner: &dyn Planner,
    request: PlanRequest,
    limits: &Limits,
    on_bound: &(dyn Fn(&LowerBound) + Sync),
) -> PlanResult {
    let mut makespan = None;
    // The makespan search counts unit time steps; with other durations the
    // cost plan is scheduled exactly instead (optimal for that plan only).
    if request.objective == Objective::Makespan && request.world.workspace().unit_durations() {
        let share = Limits {
            time: request.time_limit.map(|t| t / MAKESPAN_SHARE),
            ..limits.clone()
        };
        match planning::plan_for_makespan(&request.world, &request.goal, &request.name, &share) {
            Ok((planned, search)) if planned.solution.is_some() => {
                return PlanResult {
                    request,
                    outcome: Ok(planned),
                    makespan: Some((search, true)),
                };
            }
            Ok((planned, search)) => {
                let cancelled = matches!(planned.outcome, planners::Outcome::Cancelled { .. });
                if cancelled {
                    return PlanResult {
                        request,
                        outcome: Ok(planned),
                        makespan: Some((search, false)),
                    };
                }
                makespan = Some((search, false));
            }
            Err(e) => {
                return PlanResult {
                    request,
                    outcome: Err(e),
                    makespan: None,
                }
            }
        }
    }
    let outcome = planning::plan_reporting(
        &request.world,
        &request.goal,
        &request.name,
        planner,
        &request.config,
        limits,
        on_bound,
    );
    PlanResult {
        request,
        outcome,
        makespan,
    }
}

/// Writes the problem of `world` and `goal` to `path` atomically, returning
/// the absolute path written.
pub fn extract_problem(
    world: &World,
    goal: &Goal,
    name: &str,
    path: &Path,
) -> std::io::Result<std::path::PathBuf> {
    let text = export::problem_text(world, goal, name);
    export::write_atomically(path, &text)?;
    Ok(std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use workshop::scenario::Scenario;

    fn request(sc: &Scenario, config: &str) -> PlanRequest {
        PlanRequest {
            world: sc.world.clone(),
            goal: sc.goal.clone(),
            name: sc.name.clone(),
            backend: Backend::Native,
            config: workshop::planning::parse_config(config).unwrap(),
            config_text: config.to_string(),
            time_limit: Some(Duration::from_secs(60)),
            objective: Objective::Cost,
        }
    }

    #[test]
    fn every_offered_configuration_parses() {
        for c in CONFIGS {
            assert!(workshop::planning::parse_config(c).is_ok(), "{c}");
        }
        assert_eq!(Backend::parse("fd"), Some(Backend::FastDownward));
        assert_eq!(
            Backend::parse(Backend::Native.name()),
            Some(Backend::Native)
        );
        assert_eq!(Backend::parse("pyperplan"), None);
    }

    #[test]
    fn a_job_plans_the_default_scenario_optimally_in_the_background() {
        let sc = Scenario::default_scenario();
        let backends = Backends::native_only("not looked for");
        let job = PlanningJob::start(
            backends.get(Backend::Native).unwrap(),
            request(&sc, "astar(lmcut())"),
        );
        let result = job
            .wait(Duration::from_secs(120))
            .expect("the planner answers");
        let planned = result.outcome.expect("the default scenario plans");
        let solution = planned.solution.expect("and has a plan");
        assert_eq!(solution.plan.cost, 10, "the known optimum");
        let mut world = sc.world.clone();
        workshop::execution::executor::execute(&mut world, &solution.plan).unwrap();
        assert!(sc.goal.holds(&world));
        assert_eq!(
            backends.unavailable(Backend::FastDownward),
            Some("not looked for")
        );
    }

    /// A backend that reports the native planner's greedy plan, then its
    /// optimal one, as an anytime search reports its improvements.
    struct TwoPlans;

    impl Planner for TwoPlans {
        fn name(&self) -> &str {
            "native"
        }

        fn solve(
            &self,
            input: planners::PlanningInput<'_>,
            _config: &SearchConfig,
            limits: &Limits,
        ) -> Result<planners::Outcome, planners::PlanError> {
            let greedy = SearchConfig::lazy_greedy_ff();
            let optimal = SearchConfig::astar(planners::config::HeuristicKind::LmCut);
            let mut last = None;
            for (i, config) in [greedy, optimal].iter().enumerate() {
                let outcome = NativePlanner.solve(input, config, &Limits::default())?;
                let plan = outcome.plan().expect("solvable").clone();
                if let Some(report) = &limits.progress {
                    report(&Progress {
                        elapsed: Duration::from_millis(10 * (i as u64 + 1)),
                        plan: Some(Arc::new(plan)),
                        ..Progress::default()
                    });
                }
                last = Some(outcome);
            }
            Ok(last.expect("two searches ran"))
        }
    }

    #[test]
    fn each_reported_plan_is_checked_and_the_newest_is_ready_to_execute() {
        let sc = Scenario::default_scenario();
        let job = PlanningJob::start(Arc::new(TwoPlans), request(&sc, "seq-sat-lama-2011"));
        let result = job
            .wait(Duration::from_secs(120))
            .expect("the planner answers");
        let planned = result.outcome.expect("plans");
        assert_eq!(planned.improvements.len(), 2);
        // The checker thread may still be scheduling the second plan.
        let started = Instant::now();
        let found = loop {
            if let Some(f) = job.found_if_newer(1) {
                break f;
            }
            assert!(started.elapsed() < Duration::from_secs(60), "never checked");
            std::thread::sleep(Duration::from_millis(10));
        };
        let (index, solution) = found.best.expect("the newest plan");
        assert_eq!(index, 1);
        assert_eq!(solution.plan.cost, 10, "the optimal plan, last");
        assert!(sc.goal.holds(&solution.final_world));
        let costs: Vec<_> = found.plans.iter().map(|(c, _)| *c).collect();
        assert_eq!(costs[1], 10);
        assert!(costs[0] >= 10);
        assert_eq!(found.plans[1].1, Duration::from_millis(20));
        let bound = found.bound.expect("a satisficing search is bounded");
        assert!(bound.cost <= 10);
        assert_eq!(job.found_summary(), (Some(bound), Some(10)));
        assert!(job.found_if_newer(2).is_none(), "nothing newer than plan 2");
    }

    #[test]
    fn a_cancelled_job_reports_cancelled() {
        let sc = Scenario::load(format!(
            "{}/large-warehouse.toml",
            crate::repo::SCENARIO_DIR
        ))
        .unwrap();
        let job = PlanningJob::start(Arc::new(NativePlanner), request(&sc, "astar(blind())"));
        job.cancel();
        let result = job
            .wait(Duration::from_secs(120))
            .expect("the planner answers");
        // Cancelled before or during the search: a blind search on the
        // large scenario cannot finish before its first cancel check.
        match result.outcome.map(|p| p.outcome) {
            Ok(planners::Outcome::Cancelled { .. }) => {}
            other => panic!("expected cancelled, got {other:?}"),
        }
        assert!(job.is_cancelled());
    }
}
