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
//! - [`planner`]: the [`planner::Planner`] trait, implemented by [`native`] and
//!   [`fast_downward`];
//! - [`plan`], [`validate`]: plans and an independent validator that works on the AST.
//!
//! The library knows nothing about robots, arms or graphics, and never prints.

pub mod config;
pub mod fast_downward;
pub mod ground;
pub mod heuristics;
pub mod landmarks;
pub mod native;
pub mod pddl;
pub mod plan;
pub mod planner;
pub mod portfolio;
pub mod search;
pub mod state;
pub mod task;
pub mod validate;

/// Plans with the native backend: grounds `problem`, checks that its goal
/// is relaxed-reachable, searches with `config` within `limits`, and
/// returns the validated outcome (see [`native`]). The GUI and the CLI call
/// this; nothing in it prints, progress goes through `limits.progress`.
pub fn solve(
    domain: &pddl::ast::Domain,
    problem: &pddl::ast::Problem,
    config: &config::SearchConfig,
    limits: &planner::Limits,
) -> Result<planner::Outcome, planner::PlanError> {
    native::solve_from(domain, problem, config, limits, std::time::Instant::now())
}

/// [`solve`] on PDDL texts (file names are for diagnostics); parsing counts
/// towards the time limit and the reported grounding time.
pub fn solve_text(
    domain_text: &str,
    domain_file: &str,
    problem_text: &str,
    problem_file: &str,
    config: &config::SearchConfig,
    limits: &planner::Limits,
) -> Result<planner::Outcome, planner::PlanError> {
    native::solve_text(
        domain_text,
        domain_file,
        problem_text,
        problem_file,
        config,
        limits,
    )
}
