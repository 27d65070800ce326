//! The seam between the application and planning backends.
//!
//! Both the native engine and the Fast Downward adapter implement
//! [`Planner`]. A call gets a parsed domain and problem, a
//! [`SearchConfig`] and [`Limits`], and returns an [`Outcome`]:
//! "no plan exists", "time limit reached" and "cancelled" are outcomes, not
//! errors; [`PlanError`] is reserved for input that cannot be planned on at
//! all and for backends that fail.
//!
//! Nothing here prints: progress goes through [`Limits::progress`].

use std::fmt;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use crate::config::SearchConfig;
use crate::pddl::ast::{Domain, Problem};
use crate::pddl::diagnostic::Diagnostic;
use crate::plan::Plan;
use crate::task::Cost;

/// A snapshot of a running search, passed to the progress callback.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Progress {
    /// States expanded so far.
    pub expanded: u64,
    /// States evaluated so far.
    pub evaluated: u64,
    /// Successors generated so far.
    pub generated: u64,
    /// The current f-value (A*) or best h-value (greedy searches).
    pub bound: Option<Cost>,
    /// Time since the call started.
    pub elapsed: Duration,
    /// An iterated (anytime) search reports each plan that improves on the
    /// best so far here, `bound` then being its cost; `None` in every
    /// other report.
    pub plan: Option<Arc<Plan>>,
}

/// The progress callback of [`Limits::progress`].
pub type ProgressFn = Arc<dyn Fn(&Progress) + Send + Sync>;

/// Resource limits and controls of one planner call.
#[derive(Clone, Default)]
pub struct Limits {
    /// Wall-clock limit for the whole call (parse, ground and search).
    pub time: Option<Duration>,
    /// Limit on the planner's own memory, in MiB.
    pub memory_mb: Option<u64>,
    /// Set to true from another thread to stop the call; it then returns
    /// [`Outcome::Cancelled`] promptly.
    pub cancel: Option<Arc<AtomicBool>>,
    /// Called every few thousand expansions.
    pub progress: Option<ProgressFn>,
}

impl Limits {
    /// Whether the cancel flag is set.
    pub fn is_cancelled(&self) -> bool {
        self.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
    }
}

impl fmt::Debug for Limits {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Limits")
            .field("time", &self.time)
            .field("memory_mb", &self.memory_mb)
            .field("cancel", &self.cancel)
            .field("progress", &self.progress.as_ref().map(|_| "callback"))
            .finish()
    }
}

/// Search statistics, in Fast Downward's vocabulary so both backends can be
/// compared line by line.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// States expanded (see `search` for the definitions).
    pub expanded: u64,
    /// States evaluated by the heuristics.
    pub evaluated: u64,
    /// Successors generated.
    pub generated: u64,
    /// Closed states reopened with a cheaper path.
    pub reopened: u64,
    /// States found to be dead ends.
    pub dead_ends: u64,
    /// The heuristic value of the initial state, when one was computed.
    pub initial_h: Option<Cost>,
    /// Size of the ground task (native: our grounder; Fast Downward: its
    /// translator's counts when it prints them).
    pub facts: Option<usize>,
    /// Number of ground operators, when known.
    pub operators: Option<usize>,
    /// Parsing and grounding (native) or translation (Fast Downward).
    pub grounding_time: Duration,
    /// Time spent searching.
    pub search_time: Duration,
    /// Wall-clock time of the whole call.
    pub total_time: Duration,
    /// Peak resident memory in KiB, when known.
    pub peak_memory_kb: Option<u64>,
    /// Number of steps of the plan found.
    pub plan_length: Option<usize>,
    /// Cost of the plan found.
    pub plan_cost: Option<Cost>,
    /// The landmark graph of a landmark heuristic, when one was built
    /// (Fast Downward: as its log reports it).
    pub landmarks: Option<LandmarkStats>,
}

pub use crate::landmarks::LandmarkStats;

/// Which limit stopped a call.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Limit {
    /// The wall-clock limit of [`Limits::time`].
    Time,
    /// The memory limit of [`Limits::memory_mb`].
    Memory,
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Limit::Time => "time limit",
            Limit::Memory => "memory limit",
        })
    }
}

/// Why a task was proved to have no plan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Unsolvability {
    /// Relaxed reachability fails: these goal atoms can never become true,
    /// whatever the actions do. Found before any search.
    GoalUnreachable {
        /// The unreachable goal atoms, as PDDL.
        atoms: Vec<String>,
    },
    /// A complete search explored every reachable state.
    SearchExhausted,
    /// The backend reported the task unsolvable without saying why.
    Reported,
}

impl fmt::Display for Unsolvability {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unsolvability::GoalUnreachable { atoms } => write!(
                f,
                "no action sequence can make these goal atoms true: {}",
                atoms.join(", ")
            ),
            Unsolvability::SearchExhausted => {
                f.write_str("every reachable state was explored and none satisfies the goal")
            }
            Unsolvability::Reported => f.write_str("the planner proved the task unsolvable"),
        }
    }
}

/// The result of a planner call that ran.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// A plan was found and validated.
    Solved {
        /// The plan.
        plan: Plan,
        /// The call's statistics.
        stats: Stats,
    },
    /// Proved: no plan exists.
    Unsolvable {
        /// How it was proved.
        reason: Unsolvability,
        /// The call's statistics.
        stats: Stats,
    },
    /// The search ended without a plan but without a proof either (Fast
    /// Downward's exit code 12 after an incomplete search).
    NoPlanFound {
        /// The call's statistics.
        stats: Stats,
    },
    /// A limit of [`Limits`] stopped the call.
    LimitReached {
        /// The limit that was reached.
        which: Limit,
        /// The statistics until then.
        stats: Stats,
    },
    /// The cancel flag of [`Limits`] stopped the call.
    Cancelled {
        /// The statistics until then.
        stats: Stats,
    },
}

impl Outcome {
    /// The statistics of every outcome.
    pub fn stats(&self) -> &Stats {
        match self {
            Outcome::Solved { stats, .. }
            | Outcome::Unsolvable { stats, .. }
            | Outcome::NoPlanFound { stats }
            | Outcome::LimitReached { stats, .. }
            | Outcome::Cancelled { stats } => stats,
        }
    }

    /// The plan, if one was found.
    pub fn plan(&self) -> Option<&Plan> {
        match self {
            Outcome::Solved { plan, .. } => Some(plan),
            _ => None,
        }
    }
}

/// Why a configuration cannot be used on a task.
#[derive(Debug, thiserror::Error)]
pub enum UnsupportedConfig {
    /// A heuristic does not support a feature of the task.
    #[error(transparent)]
    Heuristic(#[from] crate::heuristics::HeuristicError),
    /// The configuration, built in code, names no open-list heuristic (the
    /// parser requires one).
    #[error("the configuration {0} names no heuristic for the open list")]
    NoHeuristic(String),
    /// Fast Downward exited with its "unsupported" code.
    #[error("fast downward cannot run `{config}` on this task ({code}): {message}")]
    FastDownward {
        /// The configuration, in Fast Downward's syntax.
        config: String,
        /// The exit code and its name.
        code: String,
        /// The last lines of Fast Downward's output.
        message: String,
    },
}

/// Why a planner call could not run.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    /// The domain or problem text is not valid PDDL of the supported fragment.
    #[error(transparent)]
    Pddl(#[from] Box<Diagnostic>),
    /// The task is valid PDDL but cannot be grounded (too large, or a
    /// construct the grounder does not handle).
    #[error(transparent)]
    Grounding(#[from] crate::ground::GroundError),
    /// The configuration cannot be used on this task (e.g. `lmcut()` on a
    /// task with conditional effects).
    #[error(transparent)]
    Config(#[from] UnsupportedConfig),
    /// The backend is not installed or not usable; the message says how to
    /// install it.
    #[error("{0}")]
    BackendUnavailable(String),
    /// The backend ran and failed (crash, unexpected output, invalid plan).
    #[error("{backend}: {message}")]
    Backend {
        /// The backend's name.
        backend: String,
        /// What went wrong.
        message: String,
    },
}

/// What a planner is asked to solve.
#[derive(Clone, Copy, Debug)]
pub struct PlanningInput<'a> {
    /// The domain.
    pub domain: &'a Domain,
    /// The problem, checked against the domain.
    pub problem: &'a Problem,
}

/// A planning backend.
pub trait Planner: Send + Sync {
    /// Short name used by the CLI and GUI (`native`, `fast-downward`).
    fn name(&self) -> &str;

    /// Solves the task with the given configuration and limits.
    fn solve(
        &self,
        input: PlanningInput<'_>,
        config: &SearchConfig,
        limits: &Limits,
    ) -> Result<Outcome, PlanError>;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The messages of an error and its sources, as `anyhow` prints a chain
    /// with `{:#}`.
    fn chain(e: &dyn std::error::Error) -> Vec<String> {
        std::iter::successors(Some(e), |e| e.source())
            .map(|e| e.to_string())
            .collect()
    }

    /// A PDDL error reads as its diagnostic, which the error chain names
    /// once, not again as the source.
    #[test]
    fn a_pddl_error_is_printed_once() {
        let text = crate::PddlText {
            domain: "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (q) :effect (p)))",
            domain_file: "d.pddl",
            problem: "(define (problem p) (:domain d) (:init) (:goal (p)))",
            problem_file: "p.pddl",
        };
        let diagnostic = crate::pddl::parse_task(text).unwrap_err();
        let shown = diagnostic.to_string();
        assert!(shown.contains("d.pddl:1:"), "{shown}");
        let e = PlanError::from(diagnostic);
        assert_eq!(chain(&e), [shown]);
    }
}
