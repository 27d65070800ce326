//! Golden files for the generator and the importer, and a folder of
//! scenario files that must fail with a given message.
//!
//! Run with `ARMPLAN_BLESS=1` to rewrite the golden files after an
//! intended change of the output; review the diff before committing.

mod golden_support;
use golden_support::golden;

use std::path::Path;

use workshop::pddl::export::problem_text;
use workshop::pddl::import::import_text;
use workshop::scenario::{Scenario, ScenarioError};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");

#[test]
fn the_default_problem_matches_its_golden_file() {
    let s = Scenario::default_scenario();
    golden(
        "five-blocks-two-arms.pddl",
        &problem_text(&s.world, &s.goal, &s.name),
    );
}

#[test]
fn a_hand_written_problem_imports_to_its_golden_scenario() {
    let text = std::fs::read_to_string(Path::new(DATA).join("hand_written_problem.pddl")).unwrap();
    let s = import_text(&text, "hand_written_problem.pddl").unwrap();
    let ws = s.workspace();
    // The held lid, the sizes recovered from fits-on (cup and lid equal,
    // base larger), the forbidden bench for the lid.
    assert_eq!(
        s.world.held(ws.arm_id("right").unwrap()),
        ws.block_id("lid")
    );
    let size = |n: &str| ws.blocks()[ws.block_id(n).unwrap().index()].size;
    assert_eq!((size("base"), size("cup"), size("lid")), (2, 1, 1));
    golden("hand_written_problem.toml", &s.to_toml());
    // And it plans: the goal is reachable through the cart.
    let planned = workshop::planning::plan(
        &s.world,
        &s.goal,
        &s.name,
        &planners::NativePlanner,
        &planners::config::SearchConfig::astar(planners::config::HeuristicKind::LmCut),
        &planners::Limits::default(),
    )
    .unwrap();
    assert!(s.goal.holds(&planned.solution.unwrap().final_world));
}

#[test]
fn bad_scenarios_fail_with_their_message() {
    let dir = Path::new(DATA).join("bad_scenarios");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 15);
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let expected = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# error: "))
            .unwrap_or_else(|| panic!("{}: first line must be `# error: MESSAGE`", file.display()));
        let message = match Scenario::from_toml(&text) {
            Err(e) => {
                assert!(!matches!(e, ScenarioError::Io { .. }));
                e.to_string()
            }
            Ok(s) => match s.goal.validate(&s.world) {
                Err(e) => e.to_string(),
                Ok(()) => panic!("{} loads and validates", file.display()),
            },
        };
        assert_eq!(message, expected, "{}", file.display());
    }
}
