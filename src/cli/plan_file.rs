//! `armplan run --plan FILE`: execute a plan file in the simulation instead
//! of planning.
//!
//! The plan may be in any form [`workshop::execution::plan_file::read_plan`]
//! reads (ours, Fast Downward's `sas_plan`, the assignment's 3-argument
//! `stack`/`unstack`). It is checked step by step by the simulation's rules
//! and by the validator ([`workshop::planning::given_plan`]), then reported
//! as a planned run is ([`crate::cli::report::execution_log`]). A refused
//! step is an outcome (exit code 1) that names the step and the false
//! precondition; nothing is executed then. Scenarios may also be given as
//! problem.pddl files of either domain, imported on the fly.

use std::path::Path;
use std::process::ExitCode;

use anyhow::Context;
use workshop::execution::plan_file::read_plan;
use workshop::pddl::import::import;
use workshop::planning::{given_plan, PlanningError};
use workshop::scenario::Scenario;

/// A scenario file, or a problem.pddl imported as one (its notice, for a
/// problem of the assignment's domain, goes to stderr).
pub fn load_scenario(path: &Path) -> anyhow::Result<Scenario> {
    if path.extension().is_some_and(|e| e == "pddl") {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {file}"))?;
        let imported = import(&text, &file).with_context(|| format!("cannot import {file}"))?;
        if let Some(n) = imported.notice {
            eprintln!("armplan: note: {n}");
        }
        return Ok(imported.scenario);
    }
    Ok(Scenario::load(path)?)
}

/// Executes the plan in `plan_path` on `s` and prints the report; the exit
/// code is 0 when the goal holds afterwards, 1 when the plan is refused or
/// misses the goal.
pub fn run(s: &Scenario, plan_path: &Path) -> anyhow::Result<ExitCode> {
    let file = plan_path.display().to_string();
    let text =
        std::fs::read_to_string(plan_path).with_context(|| format!("cannot read plan {file}"))?;
    let plan = read_plan(&text, &file, &s.world)?;
    println!("executing the plan in {file} ({} steps)", plan.len());
    match given_plan(&s.world, &s.goal, &s.name, &plan, &file) {
        Ok(sol) => {
            print!("{}", crate::cli::report::plan_summary(&sol, "", ""));
            print!("{}", crate::cli::report::execution_log(s, &sol));
            Ok(if s.goal.holds(&sol.final_world) {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(crate::cli::report::GOAL_NOT_REACHED)
            })
        }
        Err(PlanningError::InvalidPlan { error, .. }) => {
            println!("plan refused: {error}");
            println!("nothing was executed; the arrangement stays:");
            for line in s.world.to_string().lines() {
                println!("  {line}");
            }
            println!("goal not reached: the plan was refused");
            Ok(ExitCode::from(crate::cli::report::GOAL_NOT_REACHED))
        }
        Err(e) => Err(e).context("the plan cannot be executed"),
    }
}
