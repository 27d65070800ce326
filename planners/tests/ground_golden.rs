//! Golden files for the grounder: each folder of `data/ground/` holds a
//! hand-written `domain.pddl` and `problem.pddl` and, in `expected.txt`,
//! the ground task as `planners::ground::print_task` writes it.
//!
//! The expected files were checked by hand (and the operator counts against
//! Fast Downward's translator: arms 8 = 8, costs 10 = 10; lights 11 against
//! 13, because the translator splits `light`'s disjunctive precondition
//! before deciding the static `in` and `broken` atoms and so emits two
//! copies each of `(light kitchen)` and `(light cellar)`).
//!
//! Run with `ARMPLAN_BLESS=1` to rewrite them after an intended change, and
//! review the diff.

use std::path::Path;

use planners::ground::{ground, print_task};
use planners::pddl::parse_task;

#[test]
fn ground_tasks_match_their_golden_files() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ground");
    let mut dirs: Vec<_> = std::fs::read_dir(&root)
        .expect("data/ground exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    assert!(
        dirs.len() >= 3,
        "golden tasks missing in {}",
        root.display()
    );
    let bless = std::env::var_os("ARMPLAN_BLESS").is_some();
    let mut failures = Vec::new();
    for dir in &dirs {
        let read = |f: &str| std::fs::read_to_string(dir.join(f)).expect("golden file exists");
        let (d, p) = parse_task(planners::PddlText {
            domain: &read("domain.pddl"),
            domain_file: "domain.pddl",
            problem: &read("problem.pddl"),
            problem_file: "problem.pddl",
        })
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        let task = ground(&d, &p).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        assert_eq!(task.check(), Ok(()), "{}", dir.display());
        let got = print_task(&task);
        let expected_path = dir.join("expected.txt");
        if bless {
            std::fs::write(&expected_path, &got).expect("expected.txt is writable");
            continue;
        }
        let expected = std::fs::read_to_string(&expected_path).unwrap_or_default();
        if got != expected {
            failures.push(format!(
                "{}:\n--- expected\n{expected}--- got\n{got}",
                dir.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
