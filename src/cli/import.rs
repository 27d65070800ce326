//! `armplan import`: load a problem.pddl of the robot-arm domain as a
//! scenario file.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use workshop::pddl::export::write_atomically;
use workshop::pddl::import::import_text;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The problem file (PDDL, domain robot-arm-workshop)
    pub problem: PathBuf,
    /// Where to write the scenario; `-` or omitted prints it
    #[arg(long, short)]
    pub output: Option<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let file = args.problem.display().to_string();
    let text = crate::input::read_pddl(&args.problem, "problem")?;
    let s = import_text(&text, &file).with_context(|| format!("cannot import {file}"))?;
    let toml = format!(
        "# Imported by armplan from {file}. Shapes and colours are defaults (PDDL does not\n# describe them); sizes are the ranks of the problem's fits-on order.\n{}",
        s.to_toml()
    );
    match args.output {
        Some(path) if path.as_os_str() != "-" => {
            write_atomically(&path, &toml)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        _ => print!("{toml}"),
    }
    Ok(ExitCode::SUCCESS)
}
