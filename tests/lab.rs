//! The Lab experiment of `benches/lab/` on two tiny tasks, through Lab's
//! local environment: the runs happen, the parser fills Lab's attributes,
//! and the absolute report and scatter plots are written.
//!
//! Lab comes from `benches/lab/install-lab.sh` (or `LAB_PYTHON`, the
//! Python of a venv that has it). When the venv cannot be made (no
//! python3-venv, no access to PyPI) the test says so and skips, unless
//! `ARMPLAN_REQUIRE_LAB=1` (CI), where that is a failure.

use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "../planners/tests/skip/mod.rs"]
mod skip;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

const DOMAIN: &str = "(define (domain roads)
  (:requirements :strips)
  (:predicates (at ?x) (road ?x ?y))
  (:action move :parameters (?x ?y)
    :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)))))";

const ONE: &str = "(define (problem one) (:domain roads) (:objects a b)
  (:init (at a) (road a b)) (:goal (at b)))";

const TWO: &str = "(define (problem two) (:domain roads) (:objects a b c)
  (:init (at a) (road a b) (road b c)) (:goal (at c)))";

/// Lab's Python, or why there is none.
fn lab_python() -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("LAB_PYTHON").filter(|p| !p.is_empty()) {
        return Ok(PathBuf::from(p));
    }
    let script = Path::new(ROOT).join("benches/lab/install-lab.sh");
    let out = Command::new("bash")
        .arg(&script)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", script.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} failed: {}",
            script.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    let last = stdout.lines().last().unwrap_or_default().trim().to_string();
    Ok(PathBuf::from(last))
}

#[test]
fn the_lab_experiment_runs_two_tiny_tasks_and_reports() {
    let python = match lab_python() {
        Ok(p) => p,
        Err(why) => {
            skip::skip(
                "the_lab_experiment_runs_two_tiny_tasks_and_reports",
                "ARMPLAN_REQUIRE_LAB",
                &format!("Lab is not available: {why}"),
            );
            return;
        }
    };
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [
        ("domain.pddl", DOMAIN),
        ("one.pddl", ONE),
        ("two.pddl", TWO),
    ] {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    let d = dir.path();
    let suite = format!(
        "{0}/domain.pddl:{0}/one.pddl {0}/domain.pddl:{0}/two.pddl",
        d.display()
    );
    let exp = d.join("exp");
    let out = Command::new(&python)
        .arg(Path::new(ROOT).join("benches/lab/experiment.py"))
        .arg("--all")
        .current_dir(d)
        .env("ARMPLAN", env!("CARGO_BIN_EXE_armplan"))
        .env("LAB_SUITE", &suite)
        .env("LAB_EXP_DIR", &exp)
        .env("LAB_TIME_LIMIT", "60")
        // armplan only: this test is about Lab and the parser, and runs
        // whether Fast Downward is installed or not.
        .env("FAST_DOWNWARD", "/nonexistent/fast-downward.py")
        .output()
        .expect("python runs");
    let log = format!(
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "the experiment failed:\n{log}");

    let eval = PathBuf::from(format!("{}-eval", exp.display()));
    // One line per run, from Lab's fetched properties: algorithm, domain,
    // problem, outcome, coverage, cost, expansions, and whether the times
    // and the memory were read. A* counts the goal state's expansion (as
    // Fast Downward does): 2 and 3 states on the 1- and 2-step roads;
    // lazy greedy finds the goal when it evaluates it: 1 and 2.
    let summary = Command::new(&python)
        .arg("-c")
        .arg(
            "import json, sys\n\
             runs = json.load(open(sys.argv[1]))\n\
             for r in sorted(runs.values(), key=lambda r: (r['algorithm'], r['problem'])):\n\
             \x20   print(r['algorithm'], r['domain'], r['problem'], r['error'], r['coverage'], \
             r.get('cost'), r.get('expansions'), 'search_time' in r, 'total_time' in r, \
             r.get('memory', 0) > 0)",
        )
        .arg(eval.join("properties"))
        .output()
        .expect("python runs");
    let summary = String::from_utf8_lossy(&summary.stdout).into_owned();
    assert_eq!(
        summary,
        "armplan-ff roads one.pddl success 1 1 1 True True True\n\
         armplan-ff roads two.pddl success 1 2 2 True True True\n\
         armplan-lmcut roads one.pddl success 1 1 2 True True True\n\
         armplan-lmcut roads two.pddl success 1 2 3 True True True\n",
        "{log}"
    );
    let report = std::fs::read_to_string(eval.join("report.html")).unwrap();
    assert!(
        report.contains("coverage"),
        "the absolute report has coverage"
    );
    for attribute in ["total_time", "expansions"] {
        let plot = eval.join(format!(
            "scatter-{attribute}-armplan-lmcut-vs-armplan-ff.png"
        ));
        let bytes = std::fs::read(&plot).unwrap_or_else(|e| panic!("{}: {e}", plot.display()));
        assert_eq!(&bytes[1..4], b"PNG");
    }
}
