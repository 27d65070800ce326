//! `armplan validate`: validate a plan against a domain and problem,
//! independently of grounding and search.
//!
//! Prints the verdict of [`planners::validate`] on stdout. Exit
//! codes:
//!
//! | code | meaning |
//! |------|---------|
//! | 0 | the plan is valid |
//! | 1 | the plan is invalid: a step does not apply, the goal does not hold at the end, or the plan names an unknown action or object or has a wrong arity |
//! | 2 | unreadable input: a missing file, a PDDL error, or a plan file that is not in the plan format |

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use planners::parse_plan;
use planners::pddl::diagnostic::DiagnosticKind;
use planners::pddl::parse_task;
use planners::validate;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The PDDL domain file
    pub domain: PathBuf,
    /// The PDDL problem file
    pub problem: PathBuf,
    /// The plan, in Fast Downward's sas_plan format
    pub plan: PathBuf,
}

fn read(path: &Path, what: &str) -> anyhow::Result<String> {
    Ok(crate::input::read_pddl(path, what)?)
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let domain_text = read(&args.domain, "domain")?;
    let problem_text = read(&args.problem, "problem")?;
    let plan_text = read(&args.plan, "plan")?;
    let (domain, problem) = parse_task(planners::PddlText {
        domain: &domain_text,
        domain_file: &args.domain.display().to_string(),
        problem: &problem_text,
        problem_file: &args.problem.display().to_string(),
    })?;
    let plan = match parse_plan(
        &plan_text,
        &args.plan.display().to_string(),
        &domain,
        &problem,
    ) {
        Ok(plan) => plan,
        // Well-formed steps naming what the task does not have: the plan
        // is readable, and wrong.
        Err(d) if d.kind != DiagnosticKind::Syntax => {
            println!("Plan invalid: {d}");
            return Ok(ExitCode::from(1));
        }
        Err(d) => anyhow::bail!("{d}"),
    };
    let verdict = validate(&domain, &problem, &plan);
    println!("{verdict}");
    Ok(if verdict.is_valid() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
