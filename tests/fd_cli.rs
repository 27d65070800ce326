//! The command line with the Fast Downward backend: `armplan plan
//! --backend fast-downward` as a drop-in, and `armplan compare` end to end
//! (table, CSV, plot files).
//!
//! Tests that need Fast Downward skip with a visible message when it is
//! missing and fail when `ARMPLAN_REQUIRE_FD=1`.

use std::path::Path;
use std::process::Command;

const DOMAIN: &str = "(define (domain stack)
  (:requirements :strips)
  (:predicates (clear ?x) (ontable ?x) (holding ?x) (on ?x ?y) (handempty))
  (:action pick :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (holding ?x) (not (clear ?x)) (not (ontable ?x)) (not (handempty))))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (on ?x ?y) (clear ?x) (handempty) (not (holding ?x)) (not (clear ?y)))))";

const PROBLEM: &str = "(define (problem stack-ab) (:domain stack)
  (:objects a b)
  (:init (clear a) (clear b) (ontable a) (ontable b) (handempty))
  (:goal (on a b)))";

#[path = "../planners/tests/skip/mod.rs"]
mod skip;

fn fd_available(test: &str) -> bool {
    skip::fast_downward(test).is_some()
}

fn write_task(dir: &Path) {
    std::fs::write(dir.join("domain.pddl"), DOMAIN).unwrap();
    std::fs::write(dir.join("problem.pddl"), PROBLEM).unwrap();
}

fn armplan(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_armplan"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn plan_with_the_fast_downward_backend_writes_a_validated_sas_plan() {
    if !fd_available("plan_with_the_fast_downward_backend_writes_a_validated_sas_plan") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    write_task(dir.path());
    let out = armplan(
        dir.path(),
        &[
            "plan",
            "domain.pddl",
            "problem.pddl",
            "--search",
            "astar(lmcut())",
            "--backend",
            "fast-downward",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("Plan length: 2 step(s)."), "{stdout}");
    assert!(stdout.contains("Plan cost: 2"), "{stdout}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("sas_plan")).unwrap(),
        "(pick a)\n(stack a b)\n; cost = 2 (unit cost)\n"
    );
    // Fast Downward worked in a directory of its own.
    assert!(!dir.path().join("output.sas").exists());
}

#[test]
fn a_missing_fast_downward_falls_back_to_native_with_the_install_hint() {
    let dir = tempfile::tempdir().unwrap();
    write_task(dir.path());
    let out = armplan(
        dir.path(),
        &[
            "plan",
            "domain.pddl",
            "problem.pddl",
            "--search",
            "astar(lmcut())",
            "--backend",
            "fast-downward",
            "--fd-path",
            "/nonexistent/fast-downward.py",
        ],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("planners/install-fast-downward.sh"),
        "{stderr}"
    );
    assert!(stderr.contains("native backend instead"), "{stderr}");
    assert!(dir.path().join("sas_plan").exists());
}

#[test]
fn compare_prints_a_table_and_writes_csv_and_plots() {
    if !fd_available("compare_prints_a_table_and_writes_csv_and_plots") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    write_task(dir.path());
    std::fs::write(
        dir.path().join("problem2.pddl"),
        PROBLEM.replace("(on a b)", "(on b a)"),
    )
    .unwrap();
    let out = armplan(
        dir.path(),
        &[
            "compare",
            "--search",
            "astar(lmcut())",
            "--search",
            "lazy_greedy([ff()], preferred=[ff()])",
            "--baseline",
            "fast-downward:astar(lmcut())",
            "--csv",
            "out.csv",
            "--plot",
            "out",
            "domain.pddl",
            "problem.pddl",
            "problem2.pddl",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // 2 tasks x 2 backends x 2 configurations, after the two header lines.
    let table: Vec<&str> = stdout.lines().take_while(|l| !l.is_empty()).collect();
    assert_eq!(table.len(), 2 + 8, "{stdout}");
    assert!(table[0].starts_with("| task | backend | configuration | solved |"));
    for row in &table[2..] {
        assert!(row.contains("| yes | 2 | 2"), "{row}");
    }
    let baseline_rows: Vec<&&str> = table
        .iter()
        .filter(|r| r.contains("| fast-downward | `astar(lmcut())` |"))
        .collect();
    assert_eq!(baseline_rows.len(), 2);
    assert!(
        baseline_rows.iter().all(|r| r.ends_with("| 1.00× |")),
        "{baseline_rows:?}"
    );
    let csv = std::fs::read_to_string(dir.path().join("out.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 8);
    // The backends' scatter plot, a point per task and configuration.
    let svg =
        std::fs::read_to_string(dir.path().join("out-time-native-vs-fast-downward.svg")).unwrap();
    assert!(
        svg.contains("native: total time (s)"),
        "the x axis is labelled"
    );
    assert_eq!(
        svg.matches("<circle").count(),
        2 + 1,
        "two tasks and a legend marker"
    );
    for plot in ["out-coverage", "out-expanded-native-vs-fast-downward"] {
        let png = std::fs::read(dir.path().join(format!("{plot}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
    assert!(
        stdout.contains("| **sum** | **2** | **2** | **2** | **2** | **2** |"),
        "{stdout}"
    );
}
