//! `planners`: a classical planner library.
//!
//! The pipeline, one module per stage:
//!
//! ```text
//! PDDL text ──pddl──► AST ──ground──► Task ──search + heuristics──► Plan ──validate──► verdict
//! ```
//!
//! - [`pddl`]: nom-based parser with located diagnostics, semantic checks, printer;
//! - [`ground`]: relaxed-reachability grounding of the AST into a STRIPS [`task::Task`];
//! - [`heuristics`], [`search`]: the native engine, configured by [`config`] strings in
//!   Fast Downward's syntax;
//! - [`Planner`]: the backend trait, implemented by [`NativePlanner`],
//!   [`FastDownward`] and [`Portfolio`], with its [`PlanningInput`],
//!   [`Limits`], [`Outcome`] and [`PlanError`];
//! - [`Plan`], [`validate()`]: plans and an independent validator that works on the AST.
//!
//! The API is the crate root's re-exports and the public modules; everything
//! else is internal. The library knows nothing about robots, arms or
//! graphics, and never prints.

#![warn(missing_docs, unreachable_pub)]

// Lets unit tests share the integration tests' modules, which name the
// crate `planners` (the skip policy of `tests/skip/mod.rs`).
#[cfg(test)]
extern crate self as planners;

pub mod bound;
pub mod config;
pub mod fast_downward;
pub mod ground;
pub mod heuristics;
pub mod landmarks;
mod native;
pub mod pddl;
mod plan;
mod planner;
mod portfolio;
pub mod search;
pub mod state;
mod successor;
pub mod task;
mod validate;

pub use bound::{lower_bound, BoundSource, LowerBound};
pub use config::{ConfigError, SearchConfig};
pub use fast_downward::FastDownward;
pub use native::NativePlanner;
pub use pddl::PddlText;
pub use plan::{parse_plan, Plan, PlanStep};
pub use planner::{
    LandmarkStats, Limit, Limits, Outcome, PlanError, Planner, PlanningInput, Progress, ProgressFn,
    Stats, Unsolvability, UnsupportedConfig,
};
pub use portfolio::Portfolio;
pub use task::{Cost, Task, TaskError, TaskParts};
pub use validate::{
    validate, validate_and_check_cost, FailureReason, PlanRejection, StepFailure, Validation,
};

/// Plans with the native backend: grounds `problem`, checks that its goal
/// is relaxed-reachable, searches with `config` within `limits`, and
/// returns the validated outcome (see [`NativePlanner`]). The GUI and the CLI call
/// this; nothing in it prints, progress goes through `limits.progress`.
pub fn solve(
    domain: &pddl::ast::Domain,
    problem: &pddl::ast::Problem,
    config: &config::SearchConfig,
    limits: &planner::Limits,
) -> Result<planner::Outcome, planner::PlanError> {
    native::solve_from(domain, problem, config, limits, std::time::Instant::now())
}

/// [`solve`] on PDDL texts; parsing counts towards the time limit and the
/// reported grounding time.
pub fn solve_text(
    text: PddlText<'_>,
    config: &config::SearchConfig,
    limits: &planner::Limits,
) -> Result<planner::Outcome, planner::PlanError> {
    native::solve_text(text, config, limits)
}
