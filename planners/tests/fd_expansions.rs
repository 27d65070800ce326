//! Native searches expand exactly as many states as Fast Downward's.
//!
//! Both planners run the same algorithms, so their expansion counts differ
//! only through tie order. The grounder numbers facts and operators as
//! Fast Downward's translator does (`ground::sas_order`, fed by invariant
//! synthesis), which makes the orders, and so the counts, equal. This test
//! pins that on eight small IPC tasks: blind and h-max A* (whose values cannot
//! depend on ties, so only the successor order matters), lazy greedy FF
//! with preferred operators (which also depends on FF's supporter ties)
//! and LM-cut A*.
//!
//! Needs `ARMPLAN_IPC_DIR` and Fast Downward; skips with a visible message
//! without them (and fails without Fast Downward when
//! `ARMPLAN_REQUIRE_FD=1`).

mod fd_support;
mod skip;

use fd_support::fast_downward;
use planners::config::SearchConfig;
use planners::{Limits, Outcome, Planner, PlanningInput};

fn expanded(outcome: &Outcome, who: &str, task: &str, config: &str) -> u64 {
    match outcome {
        Outcome::Solved { stats, .. } => stats.expanded,
        other => panic!("{who} did not solve {task} with {config}: {other:?}"),
    }
}

#[test]
fn expansion_counts_equal_fast_downwards() {
    let Some(root) = skip::ipc_dir("fd_expansions") else {
        return;
    };
    let Some(fd) = fast_downward("expansion_counts_equal_fast_downwards") else {
        return;
    };
    let tasks: &[(&str, u32)] = &[
        ("blocksworld", 5),
        ("blocksworld", 10),
        ("gripper", 1),
        ("logistics", 1),
        ("depots", 1),
        ("driverlog", 1),
        ("mystery", 3),
        // LM-cut: 10 against 8 until preconditions followed Fast Downward's
        // order (`Task::fd_precondition_order`).
        ("mystery", 11),
    ];
    let configs = [
        "astar(blind())",
        "astar(hmax())",
        "lazy_greedy([ff()], preferred=[ff()])",
        "astar(lmcut())",
    ];
    let mut differences = Vec::new();
    for &(domain, instance) in tasks {
        let dir = root.join(domain);
        let domain_text = std::fs::read_to_string(dir.join("domain.pddl")).unwrap();
        let problem_path = dir.join(format!("instances/instance-{instance}.pddl"));
        let problem_text = std::fs::read_to_string(&problem_path).unwrap();
        let (d, p) = planners::pddl::parse_task(planners::PddlText {
            domain: &domain_text,
            domain_file: "domain.pddl",
            problem: &problem_text,
            problem_file: "problem.pddl",
        })
        .unwrap();
        let task = format!("{domain} {instance}");
        for config in configs {
            let c = SearchConfig::parse(config).unwrap();
            let native = planners::solve(&d, &p, &c, &Limits::default()).unwrap();
            let input = PlanningInput {
                domain: &d,
                problem: &p,
            };
            let theirs = fd.solve(input, &c, &Limits::default()).unwrap();
            let (n, f) = (
                expanded(&native, "native", &task, config),
                expanded(&theirs, "fast downward", &task, config),
            );
            if n != f {
                differences.push(format!("{task} {config}: native {n}, fast downward {f}"));
            }
        }
    }
    assert!(differences.is_empty(), "{}", differences.join("\n"));
}
