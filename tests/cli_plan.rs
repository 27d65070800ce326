//! `armplan plan` as a drop-in for `fast-downward.py DOMAIN PROBLEM
//! --search CONFIG`: its output lines, its `sas_plan` file and Fast
//! Downward's exit codes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const DOMAIN: &str = "
(define (domain roads)
  (:requirements :strips)
  (:predicates (at ?x) (road ?x ?y))
  (:action move :parameters (?x ?y)
    :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)))))";

const SOLVABLE: &str = "
(define (problem p) (:domain roads) (:objects a b c)
  (:init (at a) (road a b) (road b c))
  (:goal (at c)))";

const UNREACHABLE: &str = "
(define (problem p) (:domain roads) (:objects a b c)
  (:init (at a) (road a b))
  (:goal (at c)))";

/// A scratch directory with the domain and the given problem.
fn scratch(name: &str, problem: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("armplan-cli-plan-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("domain.pddl"), DOMAIN).unwrap();
    std::fs::write(dir.join("problem.pddl"), problem).unwrap();
    dir
}

fn plan(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_armplan"))
        .current_dir(dir)
        .arg("plan")
        .args(args)
        .output()
        .expect("armplan runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn a_plan_is_printed_and_written_to_sas_plan() {
    let dir = scratch("solved", SOLVABLE);
    std::fs::write(dir.join("sas_plan"), "stale").unwrap();
    let o = plan(
        &dir,
        &["domain.pddl", "problem.pddl", "--search", "astar(lmcut())"],
    );
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let out = stdout(&o);
    for line in [
        "Solution found!",
        "move a b",
        "Plan length: 2 step(s).",
        "Plan cost: 2",
        "Expanded 3 state(s).",
        "Solution found.",
    ] {
        assert!(out.lines().any(|l| l == line), "missing `{line}` in\n{out}");
    }
    for prefix in [
        "Search time: ",
        "Total time: ",
        "Peak memory: ",
        "Ground task: ",
    ] {
        assert!(
            out.lines().any(|l| l.starts_with(prefix)),
            "no {prefix} in\n{out}"
        );
    }
    assert_eq!(
        std::fs::read_to_string(dir.join("sas_plan")).unwrap(),
        "(move a b)\n(move b c)\n; cost = 2 (unit cost)\n"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plan_file_alias_and_evaluator_options() {
    let dir = scratch("options", SOLVABLE);
    let o = plan(
        &dir,
        &[
            "domain.pddl",
            "problem.pddl",
            "--evaluator",
            "h=ff()",
            "--search",
            "lazy_greedy([h], preferred=[h])",
            "--plan-file",
            "out/plan.txt",
        ],
    );
    // The plan file's directory does not exist: an input error of the
    // command line, after the search succeeded.
    assert_eq!(o.status.code(), Some(36), "{o:?}");
    std::fs::create_dir_all(dir.join("out")).unwrap();
    let o = plan(
        &dir,
        &[
            "domain.pddl",
            "problem.pddl",
            "--alias",
            "seq-opt-lmcut",
            "--plan-file",
            "out/plan.txt",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert!(dir.join("out/plan.txt").exists());
    assert!(!dir.join("sas_plan").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn unreachable_goals_exit_with_11_and_are_named() {
    let dir = scratch("unsolvable", UNREACHABLE);
    std::fs::write(dir.join("sas_plan"), "stale").unwrap();
    let o = plan(
        &dir,
        &["domain.pddl", "problem.pddl", "--search", "astar(blind())"],
    );
    assert_eq!(o.status.code(), Some(11), "{o:?}");
    let out = stdout(&o);
    assert!(out.contains("these goal atoms true: (at c)"), "{out}");
    assert!(out.contains("Task is provably unsolvable."), "{out}");
    assert!(!dir.join("sas_plan").exists(), "the stale plan is removed");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn input_errors_use_fast_downwards_codes() {
    let dir = scratch("errors", SOLVABLE);
    // 33: a bad configuration, with the column and what is accepted.
    let o = plan(
        &dir,
        &["domain.pddl", "problem.pddl", "--search", "astar(nosuch())"],
    );
    assert_eq!(o.status.code(), Some(33), "{o:?}");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("unknown heuristic `nosuch` at column 7"),
        "{err}"
    );
    assert!(err.contains("lmcut()"), "{err}");
    // 33 as well: no configuration at all.
    let o = plan(&dir, &["domain.pddl", "problem.pddl"]);
    assert_eq!(o.status.code(), Some(33), "{o:?}");
    // 31: a PDDL error, located.
    std::fs::write(
        dir.join("bad.pddl"),
        "(define (problem p) (:domain roads) (:goal (at)))",
    )
    .unwrap();
    let o = plan(
        &dir,
        &["domain.pddl", "bad.pddl", "--search", "astar(blind())"],
    );
    assert_eq!(o.status.code(), Some(31), "{o:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("bad.pddl:1:"),
        "{o:?}"
    );
    // 36: a file that does not exist.
    let o = plan(
        &dir,
        &["domain.pddl", "missing.pddl", "--search", "astar(blind())"],
    );
    assert_eq!(o.status.code(), Some(36), "{o:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_time_limit_of_zero_exits_with_23() {
    let dir = scratch("timeout", SOLVABLE);
    let o = plan(
        &dir,
        &[
            "domain.pddl",
            "problem.pddl",
            "--search",
            "astar(blind())",
            "--time-limit",
            "0",
        ],
    );
    assert_eq!(o.status.code(), Some(23), "{o:?}");
    assert!(stdout(&o).contains("Time limit has been reached."));
    assert!(!dir.join("sas_plan").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_anytime_search_writes_each_better_plan_to_a_numbered_file() {
    // Greedy search on the goal count takes the one-road way to d (cost
    // 10); A* bounded by 10 then finds the three-road way (cost 3), and
    // its repetition bounded by 3 finds nothing.
    let domain = "(define (domain roads-c)
  (:requirements :strips :action-costs)
  (:predicates (at ?x) (road ?x ?y))
  (:functions (total-cost) (len ?x ?y))
  (:action move :parameters (?x ?y)
    :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)) (increase (total-cost) (len ?x ?y)))))";
    let problem = "(define (problem p) (:domain roads-c) (:objects a b c d)
  (:init (at a) (road a d) (road a b) (road b c) (road c d)
    (= (len a d) 10) (= (len a b) 1) (= (len b c) 1) (= (len c d) 1) (= (total-cost) 0))
  (:goal (at d))
  (:metric minimize (total-cost)))";
    let dir = scratch("anytime", problem);
    std::fs::write(dir.join("domain.pddl"), domain).unwrap();
    // Plan files of an earlier run go, as Fast Downward's driver removes
    // them: sas_plan and the numbered ones up to the first gap.
    for stale in ["sas_plan", "sas_plan.1", "sas_plan.2", "sas_plan.3"] {
        std::fs::write(dir.join(stale), "stale").unwrap();
    }
    let search = "iterated([lazy_greedy([goalcount()]), astar(blind())], repeat_last=true)";
    let o = plan(&dir, &["domain.pddl", "problem.pddl", "--search", search]);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let out = stdout(&o);
    assert!(
        out.contains("New plan 1: cost 10, 1 step(s)") && out.contains("written to sas_plan.1"),
        "{out}"
    );
    assert!(out.contains("New plan 2: cost 3, 3 step(s)"), "{out}");
    assert!(out.contains("Plan cost: 3"), "{out}");
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    assert_eq!(
        read("sas_plan.1"),
        "(move a d)\n; cost = 10 (general cost)\n"
    );
    assert_eq!(
        read("sas_plan.2"),
        "(move a b)\n(move b c)\n(move c d)\n; cost = 3 (general cost)\n"
    );
    assert!(!dir.join("sas_plan.3").exists() && !dir.join("sas_plan").exists());
    // --plan-file P numbers P.
    let o = plan(
        &dir,
        &[
            "domain.pddl",
            "problem.pddl",
            "--search",
            search,
            "--plan-file",
            "best",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert!(stdout(&o).contains("written to best.2"));
    assert_eq!(read("best.2"), read("sas_plan.2"));
    std::fs::remove_dir_all(&dir).unwrap();
}
