//! The command-line interface: argument parsing and glue; owns exit codes.
//!
//! Each subcommand lives in its own file and exposes an `Args` struct (clap)
//! and a `run` function returning the process exit code. Errors reach
//! [`main`] as `anyhow::Error` with context and are printed once, there.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

pub mod compare;
pub mod extract;
pub mod generate;
pub mod ground;
pub mod gui;
pub mod import;
pub mod plan;
pub mod plan_file;
pub mod report;
pub mod run;
pub mod validate;

#[derive(Parser, Debug)]
#[command(
    name = "armplan",
    version,
    about = "Planning for robot arms that stack blocks",
    long_about = "Planning for robot arms that stack blocks.\n\nWithout a subcommand, opens the workshop window on the default scenario."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Plan a PDDL task (a drop-in for `fast-downward.py DOMAIN PROBLEM --search CONFIG`)
    Plan(plan::Args),
    /// Validate a plan against a domain and problem
    Validate(validate::Args),
    /// Ground a PDDL task and print its size
    Ground(ground::Args),
    /// Compare backends and search configurations on scenarios and PDDL tasks
    Compare(compare::Args),
    /// Plan a scenario, execute the plan in the simulation and report the outcome
    Run(run::Args),
    /// Write the problem.pddl of a scenario
    Extract(extract::Args),
    /// Load a problem.pddl of the robot-arm domain as a scenario file
    Import(import::Args),
    /// Write a random solvable scenario
    Generate(generate::Args),
    /// Open the workshop window
    Gui(gui::Args),
    /// Run the fuzzing campaign (see `cargo run --release --example fuzz`)
    #[command(hide = true)]
    Fuzz(crate::fuzz::Args),
}

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => gui::run(gui::Args::default()),
        Some(Command::Plan(a)) => plan::run(a),
        Some(Command::Validate(a)) => validate::run(a),
        Some(Command::Ground(a)) => ground::run(a),
        Some(Command::Compare(a)) => compare::run(a),
        Some(Command::Run(a)) => run::run(a),
        Some(Command::Extract(a)) => extract::run(a),
        Some(Command::Import(a)) => import::run(a),
        Some(Command::Generate(a)) => generate::run(a),
        Some(Command::Gui(a)) => gui::run(a),
        Some(Command::Fuzz(a)) => crate::fuzz::run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("armplan: {e:#}");
            ExitCode::from(2)
        }
    }
}
