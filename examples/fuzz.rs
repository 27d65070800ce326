//! The fuzzing campaign: `cargo run --release --example fuzz -- SURFACE
//! --iterations N [--seconds S] [--seed K] [--failures DIR]`, SURFACE one
//! of pddl, plan, scenario, config, ui, all.
//!
//! The harnesses live in the `armplan` binary (its hidden `fuzz`
//! subcommand, `src/fuzz/`): the event-stream surface drives the window's
//! `App` state machine, which only the binary crate has, and all surfaces
//! share one engine. This example builds that binary with the same profile
//! and runs it, so the campaign is one cargo command on stable Rust.

use std::path::PathBuf;
use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let me = std::env::current_exe().expect("the example knows its own path");
    // target/PROFILE/examples/fuzz -> target/PROFILE
    let profile_dir: PathBuf = me
        .parent()
        .and_then(|examples| examples.parent())
        .expect("the example runs from cargo's target directory")
        .to_path_buf();
    let release = profile_dir.file_name().is_some_and(|n| n == "release");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut build = Command::new(cargo);
    build.args(["build", "--quiet", "--bin", "armplan"]);
    if release {
        build.arg("--release");
    }
    build.current_dir(env!("CARGO_MANIFEST_DIR"));
    match build.status() {
        Ok(s) if s.success() => {}
        Ok(s) => {
            eprintln!("fuzz: building armplan failed ({s})");
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("fuzz: cannot run cargo: {e}");
            return ExitCode::from(2);
        }
    }
    let armplan = profile_dir.join(format!("armplan{}", std::env::consts::EXE_SUFFIX));
    let status = Command::new(&armplan)
        .arg("fuzz")
        .args(std::env::args_os().skip(1))
        .status();
    match status {
        Ok(s) => ExitCode::from(s.code().unwrap_or(2).clamp(0, 255) as u8),
        Err(e) => {
            eprintln!("fuzz: cannot run {}: {e}", armplan.display());
            ExitCode::from(2)
        }
    }
}
