//! `armplan extract`: write the problem.pddl of a scenario's initial state
//! and goal.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use workshop::pddl::export::{problem_text, write_atomically};
use workshop::scenario::Scenario;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The scenario file (TOML)
    #[arg(long, short)]
    pub scenario: PathBuf,
    /// Where to write the problem; `-` or omitted prints it
    #[arg(long, short)]
    pub output: Option<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let s = Scenario::load(&args.scenario).context("cannot load the scenario")?;
    let text = problem_text(&s.world, &s.goal, &s.name);
    match args.output {
        Some(path) if path.as_os_str() != "-" => {
            write_atomically(&path, &text)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        _ => print!("{text}"),
    }
    Ok(ExitCode::SUCCESS)
}
