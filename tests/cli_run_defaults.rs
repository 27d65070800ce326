//! `armplan run --scenario F` with no other option, as a new user runs it:
//! every bundled scenario whose default is the optimal search reaches its
//! goal, and says its plan is optimal; the anytime default of the larger
//! ones is checked on a short time limit (its plan, the line per plan and
//! the lower bound), not timed.

use std::process::{Command, Output};

/// The repository's scenarios folder.
const SCENARIO_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");

fn armplan(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_armplan"))
        .args(args)
        .output()
        .unwrap()
}

/// The bundled scenarios, with their block counts.
fn scenarios() -> Vec<(String, usize)> {
    let mut files: Vec<_> = std::fs::read_dir(SCENARIO_DIR)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let s = workshop::scenario::Scenario::load(&p).unwrap();
            (p.display().to_string(), s.world.workspace().blocks().len())
        })
        .collect()
}

#[test]
fn every_scenario_of_the_optimal_default_reaches_its_goal_with_no_option() {
    let small: Vec<_> = scenarios()
        .into_iter()
        .filter(|(_, n)| *n <= workshop::planning::OPTIMAL_DEFAULT_MAX_BLOCKS)
        .collect();
    assert!(small.len() >= 10, "{small:?}");
    for (file, _) in small {
        let out = armplan(&["run", "--scenario", &file]);
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{file}:\n{text}");
        assert!(
            text.contains("planning with native and astar(lmcut())"),
            "{file}:\n{text}"
        );
        assert!(text.contains(" (optimal), makespan"), "{file}:\n{text}");
        assert_eq!(text.lines().last(), Some("goal reached"), "{file}:\n{text}");
    }
}

#[test]
fn the_large_default_is_anytime_and_reports_each_plan_and_the_bound() {
    let large: Vec<_> = scenarios()
        .into_iter()
        .filter(|(_, n)| *n > workshop::planning::OPTIMAL_DEFAULT_MAX_BLOCKS)
        .collect();
    assert!(!large.is_empty());
    for (file, _) in large {
        let out = armplan(&["run", "--scenario", &file, "--time-limit", "30"]);
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{file}:\n{text}");
        assert!(
            text.contains("planning with native and seq-sat-lama-2011"),
            "{text}"
        );
        let costs: Vec<u64> = text
            .lines()
            .filter_map(|l| l.strip_prefix("new plan "))
            .map(|l| {
                let cost = l.split("cost ").nth(1).unwrap().split(',').next().unwrap();
                cost.parse().unwrap()
            })
            .collect();
        assert!(!costs.is_empty(), "{text}");
        assert!(costs.windows(2).all(|w| w[1] < w[0]), "{costs:?}");
        let bound: u64 = text
            .lines()
            .find_map(|l| l.strip_prefix("lower bound "))
            .and_then(|l| l.split(' ').next())
            .unwrap()
            .parse()
            .unwrap();
        let best = *costs.last().unwrap();
        assert!(bound <= best, "{text}");
        let summary = format!(", cost {best}, makespan");
        assert!(
            text.contains(&summary),
            "the best plan is executed:\n{text}"
        );
        let quality = text
            .lines()
            .find(|l| l.starts_with("best plan: new plan "))
            .unwrap();
        assert!(
            quality.contains(&format!("plan cost {best}, lower bound {bound} (")),
            "{quality}"
        );
        assert!(text.contains("\ngoal reached\n"), "{text}");
    }
}
