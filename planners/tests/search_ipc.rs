//! Every search configuration on the first instances of the shared IPC
//! domains; A* with an admissible heuristic must reach the optimal cost;
//! every plan must pass the independent validator (checked in
//! `search_support::solve`).
//!
//! Reads the folder named by `ARMPLAN_IPC_DIR` and skips, visibly, when it
//! is unset. The instances are the ones every configuration (blind A*
//! included) solves in well under a second, so the whole file stays quick
//! under `cargo test`.

mod search_support;

mod skip;

use std::path::{Path, PathBuf};

use planners::{Limits, Outcome, Unsolvability};
use search_support::{config, cost, solve, CONFIGS};

/// Optimal plan costs, as Fast Downward's `astar(lmcut())` finds them
/// (`fast-downward.py domain.pddl instance-N.pddl --search
/// 'astar(lmcut())'`); for the ADL domains, whose conditional effects
/// LM-cut does not support, Fast Downward's `astar(hmax())`.
const OPTIMA: &[(&str, u32, u64)] = &[
    ("blocksworld", 1, 6),
    ("blocksworld", 2, 10),
    ("blocksworld", 3, 6),
    ("blocksworld", 4, 12),
    ("blocksworld", 5, 10),
    ("blocksworld", 6, 16),
    ("gripper", 1, 11),
    ("gripper", 2, 17),
    ("logistics", 1, 20),
    ("logistics", 2, 19),
    ("depots", 1, 10),
    ("driverlog", 1, 7),
    ("driverlog", 3, 12),
    ("mystery", 1, 5),
    ("mystery", 3, 4),
    ("elevator-adl-simple", 1, 4),
    ("elevator-adl-full", 1, 4),
    ("schedule-adl", 1, 2),
    ("movie-adl", 1, 7),
];

fn read(dir: &Path, domain: &str, instance: u32) -> (String, String) {
    let d = dir.join(domain);
    let text =
        |p: PathBuf| std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    (
        text(d.join("domain.pddl")),
        text(d.join(format!("instances/instance-{instance}.pddl"))),
    )
}

/// Runs every configuration on the listed instances of `domain`.
fn check_domain(domain: &str) {
    let Some(dir) = skip::ipc_dir("search_ipc") else {
        return;
    };
    let adl = domain.ends_with("-adl") || domain.contains("-adl-");
    for &(_, instance, optimum) in OPTIMA.iter().filter(|(d, _, _)| *d == domain) {
        let (d, p) = read(&dir, domain, instance);
        for &c in CONFIGS {
            if adl && c.contains("lmcut") {
                continue;
            }
            let what = format!("{domain} {instance} {c}");
            let outcome = solve(&d, &p, c, &Limits::default());
            let found = cost(&outcome, &what);
            if config(c).is_optimal() {
                assert_eq!(found, optimum, "{what}: not optimal");
            } else {
                assert!(
                    found >= optimum,
                    "{what}: {found} is below the optimum {optimum}"
                );
            }
        }
    }
}

#[test]
fn blocksworld() {
    check_domain("blocksworld");
}

#[test]
fn gripper() {
    check_domain("gripper");
}

#[test]
fn logistics() {
    check_domain("logistics");
}

#[test]
fn depots() {
    check_domain("depots");
}

#[test]
fn driverlog() {
    check_domain("driverlog");
}

#[test]
fn mystery() {
    check_domain("mystery");
}

#[test]
fn adl_domains() {
    for d in [
        "elevator-adl-simple",
        "elevator-adl-full",
        "schedule-adl",
        "movie-adl",
    ] {
        check_domain(d);
    }
}

#[test]
fn mystery_7_is_proved_unsolvable_naming_the_unreachable_goal() {
    // Fast Downward's translator also proves it unsolvable (exit code 11).
    let Some(dir) = skip::ipc_dir("search_ipc") else {
        return;
    };
    let (d, p) = read(&dir, "mystery", 7);
    for c in ["astar(lmcut())", "lazy_greedy([ff()], preferred=[ff()])"] {
        let outcome = solve(&d, &p, c, &Limits::default());
        let Outcome::Unsolvable { reason, .. } = outcome else {
            panic!("{c}: {outcome:?}")
        };
        assert_eq!(
            reason,
            Unsolvability::GoalUnreachable {
                atoms: vec!["(craves jealousy muffin)".into()]
            }
        );
    }
}

#[test]
fn lmcut_is_refused_on_conditional_effects() {
    let Some(dir) = skip::ipc_dir("search_ipc") else {
        return;
    };
    let (d, p) = read(&dir, "elevator-adl-simple", 1);
    let err = planners::solve_text(
        planners::PddlText {
            domain: &d,
            domain_file: "d",
            problem: &p,
            problem_file: "p",
        },
        &config("astar(lmcut())"),
        &Limits::default(),
    )
    .expect_err("lmcut and conditional effects");
    assert!(err.to_string().contains("conditional effects"), "{err}");
}
