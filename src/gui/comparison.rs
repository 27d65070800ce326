//! The window's comparison (the assignment's extension 8 where the user
//! is): the four configurations of extension 8 and `lama-first`, run one
//! after the other on the current state and goal, on a background thread,
//! with one cancel flag for the whole run.
//!
//! Each run goes through [`workshop::planning::plan`], as the Plan button's
//! does, so every plan is validated, executed in the simulation and
//! scheduled (its makespan is the exact scheduler's). Rows arrive over a
//! channel as each run ends, so the table fills while the next one runs.
//! A row keeps its [`Solution`], which is what a click on the row loads;
//! the comparison remembers the world and goal it ran on, and a row is only
//! loaded while they are still the window's.
//!
//! Invariant: at most one comparison is alive; dropping its
//! [`CompareJob`] (a new comparison, a new scenario, Cancel) sets the flag,
//! and the thread stops at its next check.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver};
use std::sync::Arc;
use std::time::{Duration, Instant};

use planners::task::Cost;
use planners::{Limits, Outcome, Planner, Stats};

use workshop::goal::Goal;
use workshop::planning::{self, Solution};
use workshop::world::World;

/// What the comparison runs, in this order: extension 8's four
/// configurations, then `lama-first`.
pub const COMPARE_CONFIGS: [&str; 5] = [
    "astar(blind())",
    "astar(hmax())",
    "astar(lmcut())",
    "lazy_greedy([ff()])",
    "lama-first",
];

/// The wall-clock limit of each run.
pub const COMPARE_TIME: Duration = Duration::from_secs(20);

/// How one run ended.
#[derive(Clone, Debug)]
pub struct CompareRow {
    pub config: String,
    /// "solved", "no plan", "time limit", "cancelled" or the error.
    pub status: String,
    pub time: Duration,
    pub expanded: u64,
    pub cost: Option<Cost>,
    pub makespan: Option<usize>,
    /// The checked plan, with its statistics, when the run solved the task.
    pub solution: Option<(Solution, Stats)>,
}

/// One comparison running on its own thread.
pub struct CompareJob {
    cancel: Arc<AtomicBool>,
    rx: Receiver<CompareRow>,
    started: Instant,
}

impl CompareJob {
    /// Starts the runs of [`COMPARE_CONFIGS`] with `planner` on `world`
    /// and `goal`.
    pub fn start(planner: Arc<dyn Planner>, world: World, goal: Goal, name: String) -> CompareJob {
        let cancel = Arc::new(AtomicBool::new(false));
        let (tx, rx) = mpsc::channel();
        let flag = cancel.clone();
        std::thread::spawn(move || {
            for config in COMPARE_CONFIGS {
                if flag.load(Ordering::Relaxed) {
                    return;
                }
                let row = run_one(planner.as_ref(), &world, &goal, &name, config, &flag);
                // Nobody listens once the job is dropped.
                if tx.send(row).is_err() {
                    return;
                }
            }
        });
        CompareJob {
            cancel,
            rx,
            started: Instant::now(),
        }
    }

    /// The rows that arrived since the last call, and whether the run is
    /// over (every configuration reported or the thread stopped).
    pub fn poll(&self) -> (Vec<CompareRow>, bool) {
        let mut rows = Vec::new();
        loop {
            match self.rx.try_recv() {
                Ok(r) => rows.push(r),
                Err(mpsc::TryRecvError::Empty) => return (rows, false),
                Err(mpsc::TryRecvError::Disconnected) => return (rows, true),
            }
        }
    }

    /// Waits at most `timeout` for the next row.
    #[cfg(test)]
    pub fn wait(&self, timeout: Duration) -> Option<CompareRow> {
        self.rx.recv_timeout(timeout).ok()
    }

    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    pub fn is_cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    pub fn elapsed(&self) -> Duration {
        self.started.elapsed()
    }
}

impl Drop for CompareJob {
    fn drop(&mut self) {
        self.cancel();
    }
}

/// One configuration's run.
fn run_one(
    planner: &dyn Planner,
    world: &World,
    goal: &Goal,
    name: &str,
    config: &str,
    cancel: &Arc<AtomicBool>,
) -> CompareRow {
    let started = Instant::now();
    let mut row = CompareRow {
        config: config.to_string(),
        status: String::new(),
        time: Duration::ZERO,
        expanded: 0,
        cost: None,
        makespan: None,
        solution: None,
    };
    let parsed = match planning::parse_config(config) {
        Ok(c) => c,
        Err(e) => {
            row.status = format!("bad configuration: {e}");
            return row;
        }
    };
    let limits = Limits {
        time: Some(COMPARE_TIME),
        cancel: Some(cancel.clone()),
        ..Limits::default()
    };
    let planned = planning::plan(world, goal, name, planner, &parsed, &limits);
    row.time = started.elapsed();
    match planned {
        Ok(p) => {
            let stats = p.stats().clone();
            row.expanded = stats.expanded;
            row.status = match &p.outcome {
                Outcome::Solved { .. } => "solved".to_string(),
                Outcome::Unsolvable { .. } => "unsolvable".to_string(),
                Outcome::NoPlanFound { .. } => "no plan".to_string(),
                Outcome::LimitReached { which, .. } => format!("{which}"),
                Outcome::Cancelled { .. } => "cancelled".to_string(),
            };
            if let Some(sol) = p.solution {
                row.cost = Some(sol.plan.cost);
                row.makespan = Some(sol.schedule.makespan());
                row.solution = Some((sol, stats));
            }
        }
        Err(e) => row.status = e.to_string(),
    }
    row
}

#[cfg(test)]
mod tests {
    use super::*;
    use planners::NativePlanner;
    use workshop::scenario::Scenario;

    #[test]
    fn the_comparison_runs_every_configuration_and_keeps_their_plans() {
        let sc =
            Scenario::load(format!("{}/simple-stack.toml", crate::repo::SCENARIO_DIR)).unwrap();
        let job = CompareJob::start(
            Arc::new(NativePlanner),
            sc.world.clone(),
            sc.goal.clone(),
            sc.name.clone(),
        );
        let mut rows = Vec::new();
        while let Some(r) = job.wait(Duration::from_secs(120)) {
            rows.push(r);
        }
        let configs: Vec<&str> = rows.iter().map(|r| r.config.as_str()).collect();
        assert_eq!(configs, COMPARE_CONFIGS);
        for r in &rows {
            assert_eq!(r.status, "solved", "{}", r.config);
            let (sol, _) = r.solution.as_ref().unwrap();
            assert!(sc.goal.holds(&sol.final_world));
        }
        // The optimal configurations agree on the optimal cost of 4.
        for r in &rows[..3] {
            assert_eq!(r.cost, Some(4), "{}", r.config);
        }
        assert_eq!(rows[0].makespan, Some(4), "one arm: no parallelism");
        assert!(rows[0].expanded > rows[2].expanded, "blind expands more");
    }

    #[test]
    fn a_cancelled_comparison_stops() {
        let sc = Scenario::load(format!(
            "{}/large-warehouse.toml",
            crate::repo::SCENARIO_DIR
        ))
        .unwrap();
        let job = CompareJob::start(
            Arc::new(NativePlanner),
            sc.world.clone(),
            sc.goal.clone(),
            sc.name.clone(),
        );
        job.cancel();
        let mut rows = Vec::new();
        while let Some(r) = job.wait(Duration::from_secs(60)) {
            rows.push(r);
        }
        // Blind search on the large warehouse cannot finish before its
        // first cancel check; nothing runs after it.
        assert!(rows.len() <= 1, "{rows:?}");
        assert!(rows.iter().all(|r| r.status == "cancelled"), "{rows:?}");
        assert!(job.is_cancelled());
    }
}
