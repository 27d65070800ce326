//! Files with bytes that are not UTF-8, through the real binary: Latin-1
//! in `;` comments of PDDL and plan files is accepted; anywhere else (and
//! anywhere in a TOML scenario) the error names the file, line and column
//! of the first invalid byte, with the caret display of every PDDL error.
//!
//! The expected messages are golden files in `tests/data/golden/bytes/`;
//! run with `ARMPLAN_BLESS=1` to rewrite them after an intended change.

mod golden_support;

use std::path::Path;
use std::process::{Command, Output};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

/// `armplan ARGS` in `tests/data/bytes`, so that messages name the files
/// by their short names.
fn armplan(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_armplan"))
        .current_dir(Path::new(DATA).join("bytes"))
        .args(args)
        .output()
        .expect("armplan runs")
}

/// The golden file `name` of this test, in `tests/data/golden/bytes`.
fn golden(name: &str, actual: &str) {
    golden_support::golden(&format!("bytes/{name}"), actual);
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn a_latin1_commented_problem_plans() {
    let plan_file = std::env::temp_dir().join(format!("armplan-bytes-{}.plan", std::process::id()));
    let o = armplan(&[
        "plan",
        "latin1-domain.pddl",
        "latin1-problem.pddl",
        "--search",
        "astar(blind())",
        "--plan-file",
        plan_file.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("Plan length: 2 step(s)."),
        "{}",
        text(&o.stdout)
    );
    let _ = std::fs::remove_file(&plan_file);
}

#[test]
fn a_latin1_byte_outside_a_pddl_comment_is_located() {
    let o = armplan(&[
        "plan",
        "latin1-domain.pddl",
        "bad/latin1-outside-comment.pddl",
        "--search",
        "astar(blind())",
    ]);
    assert_eq!(o.status.code(), Some(31), "a PDDL input error");
    golden("problem.stderr", &text(&o.stderr));
    let o = armplan(&[
        "ground",
        "latin1-domain.pddl",
        "bad/latin1-outside-comment.pddl",
    ]);
    assert_eq!(o.status.code(), Some(2));
    golden("ground.stderr", &text(&o.stderr));
}

#[test]
fn plan_files_accept_latin1_comments_and_locate_other_bytes() {
    let o = armplan(&[
        "validate",
        "latin1-domain.pddl",
        "latin1-problem.pddl",
        "latin1-comment.plan",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).starts_with("Plan valid"),
        "{}",
        text(&o.stdout)
    );
    let o = armplan(&[
        "validate",
        "latin1-domain.pddl",
        "latin1-problem.pddl",
        "latin1-outside-comment.plan",
    ]);
    assert_eq!(o.status.code(), Some(2));
    golden("plan.stderr", &text(&o.stderr));
}

#[test]
fn a_scenario_with_a_latin1_byte_is_located() {
    let o = armplan(&["run", "--scenario", "latin1.toml"]);
    assert_eq!(o.status.code(), Some(2));
    golden("scenario.stderr", &text(&o.stderr));
}
