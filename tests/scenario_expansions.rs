//! On every scenario, the native searches expand exactly as many states as
//! Fast Downward's (the IPC counterpart is `planners/tests/fd_expansions.rs`).
//!
//! Both planners run the same algorithms, so their counts differ only
//! through tie order. The scenarios exercise what the IPC tasks of that
//! test do not: action costs, a negative precondition on a static
//! predicate (the translator's mutex groups then come from an exploration
//! that ignores it), goals whose value is a variable's first, and zero-cost
//! operators. Configurations: blind and h-max A*, lazy greedy FF with
//! preferred operators, and LM-cut A* (whose value depends on the order of
//! each operator's preconditions, which follows Fast Downward's).
//! `large-warehouse` runs lazy greedy FF only: the optimal searches do not
//! finish within a minute with either planner.
//!
//! Fast Downward missing: prints `SKIPPED: ...` and returns, unless
//! `ARMPLAN_REQUIRE_FD=1`, when it fails.

use std::path::{Path, PathBuf};
use std::time::Duration;

use armplan::compare::tasks;
use planners::config::SearchConfig;
use planners::fast_downward::FastDownward;
use planners::native::NativePlanner;
use planners::planner::{Limits, Outcome, Planner, PlanningInput};

fn fast_downward(test: &str) -> Option<FastDownward> {
    match FastDownward::locate(None) {
        Ok(fd) => Some(fd),
        Err(e) => {
            if std::env::var("ARMPLAN_REQUIRE_FD").is_ok_and(|v| v == "1") {
                panic!("ARMPLAN_REQUIRE_FD=1 but fast downward is unavailable: {e}");
            }
            eprintln!("SKIPPED: {test}: fast downward is not installed ({e})");
            None
        }
    }
}

const CONFIGS: [&str; 4] = [
    "astar(blind())",
    "astar(hmax())",
    "lazy_greedy([ff()], preferred=[ff()])",
    "astar(lmcut())",
];

#[test]
fn scenario_expansion_counts_equal_fast_downwards() {
    let Some(fd) = fast_downward("scenario_expansion_counts_equal_fast_downwards") else {
        return;
    };
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 10, "scenarios missing in {}", dir.display());
    let limits = Limits {
        time: Some(Duration::from_secs(60)),
        ..Limits::default()
    };
    let mut differences = Vec::new();
    for f in &files {
        let task = tasks::load_scenario(f).unwrap_or_else(|e| panic!("{}: {e:#}", f.display()));
        let input = PlanningInput {
            domain: &task.domain,
            problem: &task.problem,
        };
        for config in CONFIGS {
            if task.name.contains("large-warehouse") && !config.starts_with("lazy") {
                continue;
            }
            let c = SearchConfig::parse(config).unwrap();
            let mut counts = Vec::new();
            for planner in [&NativePlanner as &dyn Planner, &fd] {
                let outcome = planner
                    .solve(input, &c, &limits)
                    .unwrap_or_else(|e| panic!("{} {} {config}: {e}", task.name, planner.name()));
                match outcome {
                    Outcome::Solved { stats, .. } => counts.push(stats.expanded),
                    other => panic!("{} {} {config}: {other:?}", task.name, planner.name()),
                }
            }
            if counts[0] != counts[1] {
                differences.push(format!(
                    "{} {config}: native {}, fast downward {}",
                    task.name, counts[0], counts[1]
                ));
            }
        }
    }
    assert!(differences.is_empty(), "{}", differences.join("\n"));
}
