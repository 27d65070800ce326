//! `armplan ground`: ground a PDDL task and print its size and the
//! grounding time; `--print` also lists its facts and operators.
//!
//! Exit code 0 on success, 2 when the input cannot be read, parsed or
//! grounded (the message says why).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::Context;
use planners::ground::{ground_with, print_task, GroundOptions};
use planners::pddl::parse_task;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The PDDL domain file
    pub domain: PathBuf,
    /// The PDDL problem file
    pub problem: PathBuf,
    /// List the facts, the initial state, the goal and every operator
    #[arg(long)]
    pub print: bool,
    /// Keep operators and facts that cannot matter for the goal
    #[arg(long)]
    pub keep_irrelevant: bool,
}

fn read(path: &Path, what: &str) -> anyhow::Result<String> {
    Ok(crate::input::read_pddl(path, what)?)
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let domain_text = read(&args.domain, "domain")?;
    let problem_text = read(&args.problem, "problem")?;
    let start = Instant::now();
    let (domain, problem) = parse_task(planners::PddlText {
        domain: &domain_text,
        domain_file: &args.domain.display().to_string(),
        problem: &problem_text,
        problem_file: &args.problem.display().to_string(),
    })?;
    let parsed = start.elapsed();
    let options = GroundOptions {
        prune_irrelevant: !args.keep_irrelevant,
        ..GroundOptions::default()
    };
    let start = Instant::now();
    let task = ground_with(&domain, &problem, &options)
        .with_context(|| format!("cannot ground {}", args.problem.display()))?;
    let grounded = start.elapsed();
    let mut out = std::io::stdout().lock();
    let written = (|| -> std::io::Result<()> {
        writeln!(out, "{}", task.size())?;
        writeln!(
            out,
            "parsing time: {:.3} ms, grounding time: {:.3} ms",
            parsed.as_secs_f64() * 1e3,
            grounded.as_secs_f64() * 1e3
        )?;
        if args.print {
            write!(out, "{}", print_task(&task))?;
        }
        out.flush()
    })();
    match written {
        // `armplan ground --print | head` closes the pipe early: not an error.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(ExitCode::SUCCESS),
        other => other
            .map(|()| ExitCode::SUCCESS)
            .context("cannot write to standard output"),
    }
}
