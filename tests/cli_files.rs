//! The files the commands write: created under the umask (0644 under the
//! usual 022, 0640 under 027), never the 0600 of a private temporary file,
//! and nothing left behind next to them.

#![cfg(unix)]

use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::Command;

const SCENARIO: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/tower-of-hanoi.toml");

/// `armplan ARGS` in `dir` under `umask`, through the shell (the test
/// harness cannot set a child's umask otherwise).
fn armplan_under_umask(dir: &Path, umask: &str, args: &[&str]) {
    let o = Command::new("sh")
        .current_dir(dir)
        .arg("-c")
        .arg(format!("umask {umask} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_armplan"))
        .args(args)
        .env("FAST_DOWNWARD", "/nonexistent/fast-downward.py")
        .output()
        .expect("sh runs");
    assert!(
        o.status.success(),
        "armplan {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Runs every command that writes a file, under `umask`, and returns the
/// directory with the files.
fn write_everything(name: &str, umask: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("armplan-files-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = |args: &[&str]| armplan_under_umask(&dir, umask, args);
    run(&["extract", "--scenario", SCENARIO, "-o", "problem.pddl"]);
    run(&["import", "problem.pddl", "-o", "imported.toml"]);
    run(&[
        "generate",
        "--blocks",
        "3",
        "--seed",
        "1",
        "-o",
        "generated.toml",
    ]);
    // The scenario has slotted zones, so its problem is one of the slots
    // domain.
    let domain = concat!(env!("CARGO_MANIFEST_DIR"), "/domains/slots.pddl");
    run(&[
        "plan",
        domain,
        "problem.pddl",
        "--search",
        "lazy_greedy([ff()], preferred=[ff()])",
        "--plan-file",
        "plan.txt",
    ]);
    run(&[
        "compare",
        "--backends",
        "native",
        "--search",
        "astar(blind())",
        "--search",
        "astar(hmax())",
        "--csv",
        "c.csv",
        "--plot",
        "cplot",
        "generated.toml",
    ]);
    dir
}

fn modes(dir: &Path) -> Vec<(String, u32)> {
    let mut modes: Vec<(String, u32)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let mode = e.metadata().unwrap().permissions().mode() & 0o777;
            (e.file_name().to_string_lossy().into_owned(), mode)
        })
        .collect();
    modes.sort();
    modes
}

#[test]
fn every_output_file_follows_the_umask() {
    for (umask, expected) in [("022", 0o644), ("027", 0o640)] {
        let dir = write_everything(umask, umask);
        let modes = modes(&dir);
        let names: Vec<&str> = modes.iter().map(|(n, _)| n.as_str()).collect();
        for wanted in [
            "c.csv",
            "cplot-coverage.png",
            "cplot-coverage.svg",
            "cplot-expanded-astar-blind-vs-astar-hmax.png",
            "cplot-expanded-astar-blind-vs-astar-hmax.svg",
            "cplot-time-astar-blind-vs-astar-hmax.png",
            "cplot-time-astar-blind-vs-astar-hmax.svg",
            "generated.toml",
            "imported.toml",
            "plan.txt",
            "problem.pddl",
        ] {
            assert!(names.contains(&wanted), "{wanted} missing from {names:?}");
        }
        assert!(
            !names.iter().any(|n| n.ends_with(".tmp")),
            "a temporary file was left behind: {names:?}"
        );
        for (name, mode) in &modes {
            assert_eq!(*mode, expected, "{name} under umask {umask}: {mode:o}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn a_replaced_file_keeps_its_mode() {
    let dir = std::env::temp_dir().join(format!("armplan-files-keep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("problem.pddl");
    std::fs::write(&out, "old").unwrap();
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o600)).unwrap();
    armplan_under_umask(
        &dir,
        "022",
        &["extract", "--scenario", SCENARIO, "-o", "problem.pddl"],
    );
    let mode = std::fs::metadata(&out).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600);
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("(define (problem"));
    let _ = std::fs::remove_dir_all(&dir);
}
