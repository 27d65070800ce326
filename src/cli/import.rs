//! `armplan import`: load a problem.pddl of the robot-arm domain, or of the
//! assignment's `blocks-world` domain, as a scenario file. For the latter,
//! what the model adds is printed as a note on stderr and written as a
//! comment into the scenario.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use workshop::pddl::export::write_atomically;
use workshop::pddl::import::import;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The problem file (PDDL, domain robot-arm-workshop or blocks-world)
    pub problem: PathBuf,
    /// Where to write the scenario; `-` or omitted prints it
    #[arg(long, short)]
    pub output: Option<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let file = args.problem.display().to_string();
    let text = crate::input::read_pddl(&args.problem, "problem")?;
    let imported = import(&text, &file).with_context(|| format!("cannot import {file}"))?;
    let s = &imported.scenario;
    let mut toml = format!(
        "# Imported by armplan from {file}. Shapes and colours are defaults (PDDL does not\n# describe them); sizes are the ranks of the problem's fits-on order.\n"
    );
    if let Some(notice) = imported.notice {
        eprintln!("armplan import: note: {notice}");
        toml.push_str(&format!("# Note: {notice}.\n"));
    }
    toml.push_str(&s.to_toml());
    match args.output {
        Some(path) if path.as_os_str() != "-" => {
            write_atomically(&path, &toml)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        _ => print!("{toml}"),
    }
    Ok(ExitCode::SUCCESS)
}
