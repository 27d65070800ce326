//! The Fast Downward backend: the reference planner behind the same
//! [`Planner`] trait as the native engine.
//!
//! One call runs Fast Downward's driver once, as a child process:
//!
//! ```text
//! Domain, Problem ──printer──► TempDir/{domain,problem}.pddl
//!     ──fast-downward.py [limits] domain problem --search CONFIG──►
//!     exit code + log + TempDir/sas_plan ──plan parser + validator──► Outcome
//! ```
//!
//! - [`locate()`] finds the installation, `process` runs it in a process
//!   group of its own and enforces the wall-clock limit and cancellation,
//!   `exit_code` is the documented table of Fast Downward's exit codes,
//!   `output` reads its statistics into the shared [`Stats`].
//! - Every call works in its own [`tempfile::TempDir`], which is also the
//!   child's working directory, so `sas_plan` and `output.sas` never land in
//!   the user's directory, concurrent calls never clash, and nothing is left
//!   behind once the call returns.
//! - Configurations are passed as `config.to_string()`, the canonical Fast
//!   Downward form of a [`SearchConfig`] (aliases are written expanded), so
//!   both backends run the same search.
//! - A plan Fast Downward reports is parsed with the project's plan parser
//!   and checked by the project's validator before it is returned: an
//!   invalid external plan is a [`PlanError::Backend`], never an outcome.
//!
//! Memory: `peak_memory_kb` is the largest resident set of any process of
//! the run (driver, translator, search) as the kernel reports it when the
//! driver is reaped; Fast Downward's own log figures are the fallback.
//!
//! Timing: `total_time` is the wall-clock time of the whole call, measured
//! here; `search_time` is what the search component reports; and
//! `grounding_time` is the rest of the driver's run before the search
//! component (Python start-up and the translator), i.e. the wall time minus
//! the search component's own total time.

mod exit_code;
mod locate;
mod output;
mod process;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::config::SearchConfig;
use crate::pddl::ast::{Domain, Problem};
use crate::plan::Plan;
use crate::planner::{
    Limit, Limits, Outcome, PlanError, Planner, PlanningInput, Stats, Unsolvability,
    UnsupportedConfig,
};

pub use exit_code::{ExitKind, FdExitCode, TABLE as EXIT_CODES};
pub use locate::{locate, Installation};
pub use output::FdLog;
pub use process::{live_group_members, Ending};

/// The backend's name, as the CLI and GUI spell it.
pub const NAME: &str = "fast-downward";

/// How many lines of Fast Downward's output an error message carries.
const MESSAGE_LINES: usize = 6;

/// The Fast Downward planner.
#[derive(Clone, Debug)]
pub struct FastDownward {
    installation: Installation,
    /// Where the per-call working directories are made; `None` for the
    /// system's temporary directory.
    temp_root: Option<PathBuf>,
    /// The name prefix of those directories.
    temp_prefix: String,
}

/// The default name prefix of the per-call working directories.
pub const DEFAULT_TEMP_PREFIX: &str = "fast-downward-";

/// One finished run of Fast Downward on two PDDL files.
#[derive(Clone, Debug)]
pub struct Run {
    /// How the process ended (exit code, signal, or a limit of ours).
    pub ending: Ending,
    /// What was read from the driver's log.
    pub log: FdLog,
    /// The text of `sas_plan`, when the run wrote one.
    pub sas_plan: Option<String>,
    /// Everything the driver wrote to standard output.
    pub stdout: String,
    /// Everything the driver wrote to standard error.
    pub stderr: String,
    /// The wall-clock time of the child process.
    pub wall: Duration,
    /// The driver's process id, which was also the process group id of
    /// every process of the run.
    pub pgid: i32,
    /// Peak resident memory of the driver, translator and search, from the
    /// kernel (see `process`).
    pub max_rss_kb: Option<u64>,
}

/// What a run means, before any plan is read.
// One verdict exists per Fast Downward run, so the size difference of its
// variants (an outcome with its statistics) costs nothing worth a box.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Fast Downward reports a plan; its text is `sas_plan`.
    Solved(String),
    /// Every other outcome; [`Outcome::Solved`] never appears here.
    Finished(Outcome),
}

impl FastDownward {
    /// The backend running `installation`.
    pub fn new(installation: Installation) -> FastDownward {
        FastDownward {
            installation,
            temp_root: None,
            temp_prefix: DEFAULT_TEMP_PREFIX.to_string(),
        }
    }

    /// Names the per-call working directories `prefix...` instead of
    /// [`DEFAULT_TEMP_PREFIX`]`...`, so an application's leftovers are
    /// recognisable.
    pub fn with_temp_prefix(mut self, prefix: impl Into<String>) -> FastDownward {
        self.temp_prefix = prefix.into();
        self
    }

    /// Makes the per-call working directories inside `root` instead of the
    /// system's temporary directory.
    pub fn with_temp_root(mut self, root: impl Into<PathBuf>) -> FastDownward {
        self.temp_root = Some(root.into());
        self
    }

    /// Finds an installation (see [`locate()`]); `explicit` is `--fd-path`,
    /// `venvs` the virtual environments to look in.
    pub fn locate(explicit: Option<&Path>, venvs: &[PathBuf]) -> Result<FastDownward, PlanError> {
        locate::locate(explicit, venvs).map(FastDownward::new)
    }

    /// The installation this backend runs.
    pub fn installation(&self) -> &Installation {
        &self.installation
    }

    /// Runs Fast Downward on PDDL files with `work_dir` as its working
    /// directory (where it writes `sas_plan` and `output.sas`), under
    /// `limits`. `deadline` is when the call as a whole must end.
    pub fn run_files(
        &self,
        work_dir: &Path,
        domain: &Path,
        problem: &Path,
        config: &SearchConfig,
        limits: &Limits,
        deadline: Option<Instant>,
    ) -> Result<Run, PlanError> {
        let mut command = self.installation.command();
        command.current_dir(work_dir);
        if let Some(t) = limits.time {
            // Fast Downward's own limit is on CPU time and takes whole
            // seconds; ours, on wall-clock time, is the one that bites.
            let secs = t.as_secs() + u64::from(t.subsec_nanos() > 0);
            command
                .arg("--overall-time-limit")
                .arg(format!("{}s", secs.max(1)));
        }
        if let Some(mb) = limits.memory_mb {
            command
                .arg("--overall-memory-limit")
                .arg(format!("{}M", mb.max(1)));
        }
        match config.fast_downward_alias() {
            Some(alias) => command.arg("--alias").arg(alias).arg(domain).arg(problem),
            None => command
                .arg(domain)
                .arg(problem)
                .args(config.fast_downward_args()),
        };

        let started = Instant::now();
        let on_line = limits.progress.clone().map(|report| {
            let f: process::LineFn = Arc::new(move |line: &str| {
                if let Some(mut p) = output::parse_progress(line) {
                    p.elapsed = started.elapsed();
                    report(&p);
                }
            });
            f
        });
        let watch = process::Watch {
            deadline,
            cancel: limits.cancel.clone(),
            on_line,
        };
        let finished = process::run(command, &watch).map_err(|e| {
            PlanError::BackendUnavailable(format!(
                "cannot start fast downward `{}`: {e}; reinstall it with `{}`",
                self.installation.program.display(),
                locate::INSTALL_COMMAND
            ))
        })?;
        let sas_plan = read_plan_file(work_dir);
        Ok(Run {
            ending: finished.ending,
            log: output::parse_log(&finished.stdout),
            sas_plan,
            stdout: finished.stdout,
            stderr: finished.stderr,
            wall: finished.wall,
            pgid: finished.pgid,
            max_rss_kb: finished.max_rss_kb,
        })
    }
}

impl FastDownward {
    /// Solves a parsed task: prints it into a fresh working directory, runs
    /// Fast Downward there under `limits`, and interprets the result. A
    /// reported plan goes through `accept` (the plan text of `sas_plan` to a
    /// checked [`Plan`]) before it is returned; [`Planner::solve`] passes
    /// the project's plan parser and validator.
    pub fn solve_with(
        &self,
        input: PlanningInput<'_>,
        config: &SearchConfig,
        limits: &Limits,
        accept: &dyn Fn(&str) -> Result<Plan, PlanError>,
    ) -> Result<Outcome, PlanError> {
        let start = Instant::now();
        let deadline = limits.time.map(|t| start + t);
        if limits.is_cancelled() {
            return Ok(Outcome::Cancelled {
                stats: Stats::default(),
            });
        }
        let dir = work_dir(self.temp_root.as_deref(), &self.temp_prefix)?;
        let (domain_path, problem_path) = input_paths(dir.path());
        let write = |path: &Path, text: String| {
            std::fs::write(path, text).map_err(|e| PlanError::Backend {
                backend: NAME.to_string(),
                message: format!("cannot write {}: {e}", path.display()),
            })
        };
        write(&domain_path, crate::pddl::print_domain(input.domain))?;
        write(&problem_path, crate::pddl::print_problem(input.problem))?;
        let run = self.run_files(
            dir.path(),
            &domain_path,
            &problem_path,
            config,
            limits,
            deadline,
        )?;
        let mut stats = run_stats(&run, start.elapsed());
        match verdict(&run, config, stats.clone())? {
            Verdict::Finished(outcome) => Ok(outcome),
            Verdict::Solved(text) => {
                let plan = accept(&text)?;
                stats.plan_length.get_or_insert(plan.len());
                stats.plan_cost.get_or_insert(plan.cost);
                // Reading and checking the plan is part of the call.
                stats.total_time = start.elapsed();
                Ok(Outcome::Solved { plan, stats })
            }
        }
        // `dir` is dropped here: the working directory and everything Fast
        // Downward wrote into it are removed.
    }
}

impl Planner for FastDownward {
    fn name(&self) -> &str {
        NAME
    }

    fn solve(
        &self,
        input: PlanningInput<'_>,
        config: &SearchConfig,
        limits: &Limits,
    ) -> Result<Outcome, PlanError> {
        self.solve_with(input, config, limits, &|text| {
            accept_plan(text, input.domain, input.problem)
        })
    }
}

/// The text of the plan a run wrote: `sas_plan`, or for an iterated
/// (anytime) search, which writes `sas_plan.1`, `sas_plan.2`, ... (each
/// better than the one before), the last of them.
fn read_plan_file(work_dir: &std::path::Path) -> Option<String> {
    if let Ok(text) = std::fs::read_to_string(work_dir.join("sas_plan")) {
        return Some(text);
    }
    let mut last = None;
    for n in 1.. {
        match std::fs::read_to_string(work_dir.join(format!("sas_plan.{n}"))) {
            Ok(text) => last = Some(text),
            Err(_) => break,
        }
    }
    last
}

/// Reads Fast Downward's `sas_plan` with the project's plan parser and
/// checks it with the project's validator: the plan must parse, apply step
/// by step, reach the goal, and cost what Fast Downward says it costs.
pub fn accept_plan(text: &str, domain: &Domain, problem: &Problem) -> Result<Plan, PlanError> {
    let refuse = |why: String| PlanError::Backend {
        backend: NAME.to_string(),
        message: format!("refusing the plan fast downward returned: {why}"),
    };
    let plan = crate::plan::parse_plan(text, "sas_plan", domain, problem)
        .map_err(|d| refuse(d.to_string()))?;
    crate::validate::validate_and_check_cost(domain, problem, &plan)
        .map_err(|e| refuse(e.to_string()))?;
    Ok(plan)
}

/// Builds the [`Stats`] of a run: the log's counters, and times measured
/// from `call_time` (the wall-clock time of the whole call).
pub fn run_stats(run: &Run, call_time: Duration) -> Stats {
    let mut stats = run.log.stats.clone();
    // The kernel's figure covers every process of the run and is resident
    // memory, like the native planner's; the log's is the fallback.
    stats.peak_memory_kb = run.max_rss_kb.or(stats.peak_memory_kb);
    stats.total_time = call_time;
    stats.grounding_time =
        call_time.saturating_sub(run.log.search_component_time.unwrap_or_default());
    stats
}

/// Interprets a run's ending and exit code (see `exit_code`).
pub fn verdict(run: &Run, config: &SearchConfig, stats: Stats) -> Result<Verdict, PlanError> {
    let backend_error = |what: String| {
        let message = output::error_message(&run.stdout, &run.stderr, MESSAGE_LINES);
        let message = if message.is_empty() {
            what
        } else {
            format!("{what}: {message}")
        };
        PlanError::Backend {
            backend: NAME.to_string(),
            message,
        }
    };
    let code = match run.ending {
        Ending::TimedOut => {
            return Ok(Verdict::Finished(Outcome::LimitReached {
                which: Limit::Time,
                stats,
            }))
        }
        Ending::Cancelled => return Ok(Verdict::Finished(Outcome::Cancelled { stats })),
        Ending::Signalled(sig) => return Err(backend_error(format!("killed by signal {sig}"))),
        Ending::Exited(code) => FdExitCode::from_code(code),
    };
    Ok(Verdict::Finished(match code.kind {
        ExitKind::Solved => {
            return match &run.sas_plan {
                Some(text) => Ok(Verdict::Solved(text.clone())),
                None => Err(backend_error(format!("{code} but no sas_plan was written"))),
            }
        }
        ExitKind::Unsolvable => Outcome::Unsolvable {
            reason: Unsolvability::Reported,
            stats,
        },
        ExitKind::NoPlanFound => Outcome::NoPlanFound { stats },
        ExitKind::LimitReached(which) => Outcome::LimitReached { which, stats },
        ExitKind::Unsupported => {
            let message = output::error_message(&run.stdout, &run.stderr, MESSAGE_LINES);
            return Err(UnsupportedConfig::FastDownward {
                config: config.to_string(),
                code: code.to_string(),
                message,
            }
            .into());
        }
        ExitKind::InputError | ExitKind::CriticalError | ExitKind::Unknown => {
            return Err(backend_error(code.to_string()))
        }
    }))
}

/// A fresh working directory for one call.
fn work_dir(root: Option<&Path>, prefix: &str) -> Result<tempfile::TempDir, PlanError> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(prefix);
    match root {
        Some(root) => builder.tempdir_in(root),
        None => builder.tempdir(),
    }
    .map_err(|e| PlanError::Backend {
        backend: NAME.to_string(),
        message: format!("cannot create a temporary directory: {e}"),
    })
}

/// The paths of the two PDDL files inside a call's working directory.
fn input_paths(dir: &Path) -> (PathBuf, PathBuf) {
    (dir.join("domain.pddl"), dir.join("problem.pddl"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::HeuristicKind;

    fn run_with(ending: Ending, stdout: &str, sas_plan: Option<&str>) -> Run {
        Run {
            ending,
            log: output::parse_log(stdout),
            sas_plan: sas_plan.map(str::to_string),
            stdout: stdout.to_string(),
            stderr: String::new(),
            wall: Duration::from_millis(10),
            pgid: 0,
            max_rss_kb: None,
        }
    }

    fn config() -> SearchConfig {
        SearchConfig::astar(HeuristicKind::LmCut)
    }

    #[test]
    fn exit_codes_become_outcomes() {
        let v = |code| {
            verdict(
                &run_with(Ending::Exited(code), "", None),
                &config(),
                Stats::default(),
            )
        };
        assert!(matches!(
            v(11).unwrap(),
            Verdict::Finished(Outcome::Unsolvable {
                reason: Unsolvability::Reported,
                ..
            })
        ));
        assert!(matches!(
            v(12).unwrap(),
            Verdict::Finished(Outcome::NoPlanFound { .. })
        ));
        assert!(matches!(
            v(22).unwrap(),
            Verdict::Finished(Outcome::LimitReached {
                which: Limit::Memory,
                ..
            })
        ));
        assert!(matches!(v(34), Err(PlanError::Config(_))));
        // A plan reported without a plan file is the backend's fault.
        assert!(matches!(v(0), Err(PlanError::Backend { .. })));
    }

    #[test]
    fn solved_run_hands_over_the_plan_text() {
        let run = run_with(Ending::Exited(0), "", Some("(a)\n; cost = 1 (unit cost)\n"));
        assert_eq!(
            verdict(&run, &config(), Stats::default()).unwrap(),
            Verdict::Solved("(a)\n; cost = 1 (unit cost)\n".to_string())
        );
    }

    #[test]
    fn errors_carry_fast_downwards_message() {
        let run = run_with(
            Ending::Exited(31),
            "Parsing...\nExpected logical operator or predicate name\nGot: done3\n\
             translate exit code: 31\n",
            None,
        );
        let err = verdict(&run, &config(), Stats::default()).unwrap_err();
        assert_eq!(
            err.to_string(),
            "fast-downward: exit code 31 (TRANSLATE_INPUT_ERROR): Parsing...; \
             Expected logical operator or predicate name; Got: done3"
        );
    }

    #[test]
    fn our_kills_are_outcomes_foreign_signals_errors() {
        let v = |ending| verdict(&run_with(ending, "", None), &config(), Stats::default());
        assert!(matches!(
            v(Ending::TimedOut).unwrap(),
            Verdict::Finished(Outcome::LimitReached {
                which: Limit::Time,
                ..
            })
        ));
        assert!(matches!(
            v(Ending::Cancelled).unwrap(),
            Verdict::Finished(Outcome::Cancelled { .. })
        ));
        let err = v(Ending::Signalled(11)).unwrap_err();
        assert!(err.to_string().contains("killed by signal 11"), "{err}");
    }

    #[test]
    fn grounding_time_is_what_precedes_the_search_component() {
        let run = run_with(
            Ending::Exited(0),
            "[t=0.1s, 1 KB] Total time: 0.250000s\n",
            None,
        );
        let stats = run_stats(&run, Duration::from_millis(400));
        assert_eq!(stats.total_time, Duration::from_millis(400));
        assert_eq!(stats.grounding_time, Duration::from_millis(150));
    }
}
