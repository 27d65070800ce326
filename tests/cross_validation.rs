//! Cross-validation of the native planner against Fast Downward.
//!
//! Both backends run on every scenario of `scenarios/` and on a fixed set
//! of the shared IPC tasks small enough for CI (each solves in well under a
//! second with either backend; the whole file takes about a minute on two
//! cores). For every task:
//! - with an optimal configuration (`astar(lmcut())`, or `astar(hmax())`
//!   where the domain has conditional effects, which LM-cut does not
//!   support in either planner), both optimal costs are equal;
//! - every plan from either backend passes the project's validator and
//!   costs what it claims;
//! - when one backend proves the task unsolvable, the other finds no plan
//!   (the mystery set has unsolvable instances);
//! - a satisficing configuration (`lazy_greedy([ff()], preferred=[ff()])`)
//!   also runs on a subset, whose plans must be valid;
//! - on every scenario, both backends expand the same number of states
//!   under four configurations.
//!
//! Fast Downward missing: every test prints `SKIPPED: ...` and returns,
//! unless `ARMPLAN_REQUIRE_FD=1`, when it fails. IPC tasks: read from
//! `ARMPLAN_IPC_DIR`; unset, the IPC tests print `SKIPPED: ARMPLAN_IPC_DIR
//! is not set` and return.

use std::path::{Path, PathBuf};
use std::time::Duration;

use planners::config::{HeuristicKind, SearchConfig};
use planners::fast_downward::FastDownward;
use planners::pddl::ast::{Domain, Effect, Problem};
use planners::NativePlanner;
use planners::{Limits, Outcome, Planner, PlanningInput};

/// The IPC tasks of the suite: domain folder and instance numbers.
const IPC: [(&str, &[u32]); 10] = [
    ("blocksworld", &[1, 5, 10, 15]),
    ("gripper", &[1, 2]),
    ("logistics", &[1, 3, 5]),
    ("depots", &[1, 2]),
    ("driverlog", &[1, 3]),
    // 7 and 18 are unsolvable.
    ("mystery", &[1, 3, 7, 11, 18, 25, 27, 28]),
    ("movie-adl", &[1]),
    ("schedule-adl", &[1]),
    // Conditional effects: checked with h-max.
    ("elevator-adl-simple", &[1, 2]),
    ("elevator-adl-full", &[1]),
];

/// Tasks that also run the satisficing configuration.
const SATISFICING: [(&str, u32); 6] = [
    ("blocksworld", 10),
    ("gripper", 2),
    ("logistics", 5),
    ("depots", 2),
    ("driverlog", 3),
    ("mystery", 11),
];

/// Scenarios too large for an optimal search in CI: `large-warehouse` (21
/// blocks, 3 arms) exhausts the 60 s limit with both backends under
/// `astar(lmcut())`. They are cross-checked with the satisficing
/// configuration only, whose plans both backends must find and validate.
const OPTIMAL_OUT_OF_REACH: [&str; 1] = ["large-warehouse"];

const TIME_LIMIT: Duration = Duration::from_secs(60);

/// Expansion counts that differ from Fast Downward's on a scenario, with
/// native and Fast Downward's counts: an open tie-order difference of the
/// native planner's preferred-operator handling (the same task expands
/// equally under `lazy_greedy([ff()])`, `eager_greedy([ff()])` and the
/// optimal configurations). The test fails when a listed difference
/// disappears or changes, so the entry is removed with the fix.
const KNOWN_EXPANSION_DIFFERENCES: [(&str, &str, u64, u64); 1] = [(
    "tower-of-hanoi-5",
    "lazy_greedy([ff()], preferred=[ff()])",
    308,
    312,
)];

#[path = "../planners/tests/skip/mod.rs"]
mod skip;
use skip::fast_downward;

fn ipc_task(dir: &Path, domain: &str, n: u32) -> Task {
    let d = dir.join(domain).join("domain.pddl");
    let p = dir
        .join(domain)
        .join("instances")
        .join(format!("instance-{n}.pddl"));
    let read =
        |f: &Path| std::fs::read_to_string(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
    let (dt, pt) = (read(&d), read(&p));
    let (domain_ast, problem) = planners::pddl::parse_task(planners::PddlText {
        domain: &dt,
        domain_file: &d.display().to_string(),
        problem: &pt,
        problem_file: &p.display().to_string(),
    })
    .unwrap_or_else(|e| panic!("{domain}-{n}: {e}"));
    Task {
        name: format!("{}/instance-{n}", domain_ast.name),
        domain: domain_ast,
        problem,
    }
}

/// A task of the suite: a name for messages, its domain and problem.
struct Task {
    name: String,
    domain: Domain,
    problem: Problem,
}

/// A scenario as the application plans it: the robot-arm domain and the
/// problem generated from the scenario's world and goal.
fn load_scenario(path: &Path) -> Task {
    let scenario = workshop::scenario::Scenario::load(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    Task {
        name: path.file_stem().unwrap().to_string_lossy().into_owned(),
        domain: workshop::pddl::export::domain_for(scenario.workspace()).clone(),
        problem: workshop::pddl::export::problem(&scenario.world, &scenario.goal, &scenario.name),
    }
}

/// The independent validator's verdict: the plan must apply, reach the
/// goal, and cost what it claims.
fn validate_plan(task: &Task, plan: &planners::Plan) -> Result<(), String> {
    planners::validate_and_check_cost(&task.domain, &task.problem, plan).map_err(|e| e.to_string())
}

fn has_conditional_effects(task: &Task) -> bool {
    fn walk(e: &Effect) -> bool {
        match e {
            Effect::When(..) => true,
            Effect::And(es, _) => es.iter().any(walk),
            Effect::Forall(_, e, _) => walk(e),
            _ => false,
        }
    }
    task.domain
        .actions
        .iter()
        .any(|a| a.effect.as_ref().is_some_and(walk))
}

fn optimal_config(task: &Task) -> SearchConfig {
    if has_conditional_effects(task) {
        SearchConfig::astar(HeuristicKind::HMax)
    } else {
        SearchConfig::astar(HeuristicKind::LmCut)
    }
}

fn solve(planner: &dyn Planner, task: &Task, config: &SearchConfig) -> Outcome {
    let input = PlanningInput {
        domain: &task.domain,
        problem: &task.problem,
    };
    let limits = Limits {
        time: Some(TIME_LIMIT),
        ..Limits::default()
    };
    planner
        .solve(input, config, &limits)
        .unwrap_or_else(|e| panic!("{} {} {config}: {e}", task.name, planner.name()))
}

/// The plan of an outcome, checked by the validator; `None` without a plan.
fn checked_cost(task: &Task, backend: &str, config: &SearchConfig, o: &Outcome) -> Option<u64> {
    let plan = o.plan()?;
    if let Err(why) = validate_plan(task, plan) {
        panic!("{} {backend} {config}: invalid plan: {why}", task.name);
    }
    Some(plan.cost)
}

fn is_proof(o: &Outcome) -> bool {
    matches!(o, Outcome::Unsolvable { .. })
}

/// Runs both backends on `task` with `config` and checks them against
/// each other. Returns a one-line summary for the test log.
fn cross_check(fd: &FastDownward, task: &Task, config: &SearchConfig) -> String {
    let native = solve(&NativePlanner, task, config);
    let reference = solve(fd, task, config);
    let n = checked_cost(task, "native", config, &native);
    let f = checked_cost(task, "fast-downward", config, &reference);
    let what = format!("{} {config}", task.name);
    if is_proof(&native) {
        assert!(
            f.is_none(),
            "{what}: native proved it unsolvable, fast downward found a plan"
        );
    }
    if is_proof(&reference) {
        assert!(
            n.is_none(),
            "{what}: fast downward proved it unsolvable, native found a plan"
        );
    }
    if config.is_optimal() {
        // Both searches are complete and well within the time limit on
        // these tasks: each must end with a plan or a proof.
        for (name, o) in [("native", &native), ("fast-downward", &reference)] {
            assert!(
                o.plan().is_some() || is_proof(o),
                "{what}: {name} ended without plan or proof: {o:?}"
            );
        }
        assert_eq!(
            n, f,
            "{what}: optimal costs differ (native vs fast downward)"
        );
    }
    format!("{what}: native {n:?}, fast downward {f:?}")
}

fn scenario_tasks() -> Vec<Task> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no scenario in {}", dir.display());
    files.iter().map(|f| load_scenario(f)).collect()
}

#[test]
fn scenarios_agree_with_fast_downward() {
    let Some(fd) = fast_downward("scenarios_agree_with_fast_downward") else {
        return;
    };
    for task in scenario_tasks() {
        if OPTIMAL_OUT_OF_REACH.iter().any(|s| task.name.contains(s)) {
            let config = SearchConfig::lazy_greedy_ff();
            for planner in [&NativePlanner as &dyn Planner, &fd] {
                let outcome = solve(planner, &task, &config);
                let cost = checked_cost(&task, planner.name(), &config, &outcome);
                assert!(
                    cost.is_some(),
                    "{} {} {config}: no plan: {outcome:?}",
                    task.name,
                    planner.name()
                );
                eprintln!(
                    "{} {config}: {} cost {cost:?} (optimal search out of reach in CI)",
                    task.name,
                    planner.name()
                );
            }
            continue;
        }
        eprintln!("{}", cross_check(&fd, &task, &optimal_config(&task)));
        eprintln!(
            "{}",
            cross_check(&fd, &task, &SearchConfig::lazy_greedy_ff())
        );
    }
}

/// The configurations of `scenario_expansion_counts_equal_fast_downwards`.
const EXPANSION_CONFIGS: [&str; 4] = [
    "astar(blind())",
    "astar(hmax())",
    "lazy_greedy([ff()], preferred=[ff()])",
    "astar(lmcut())",
];

/// On every scenario, the native searches expand exactly as many states as
/// Fast Downward's (the IPC counterpart is `planners/tests/fd_expansions.rs`).
/// Both planners run the same algorithms, so the counts differ only
/// through tie order. The scenarios exercise what those IPC tasks do not:
/// action costs, a negative precondition on a static predicate (the
/// translator's mutex groups then come from an exploration that ignores
/// it), goals on a variable's first value, and zero-cost operators.
/// `large-warehouse` runs lazy greedy FF only (see `OPTIMAL_OUT_OF_REACH`).
#[test]
fn scenario_expansion_counts_equal_fast_downwards() {
    let Some(fd) = fast_downward("scenario_expansion_counts_equal_fast_downwards") else {
        return;
    };
    let mut differences = Vec::new();
    for task in scenario_tasks() {
        for config in EXPANSION_CONFIGS {
            if OPTIMAL_OUT_OF_REACH.iter().any(|s| task.name.contains(s))
                && !config.starts_with("lazy")
            {
                continue;
            }
            let c = SearchConfig::parse(config).unwrap();
            let mut counts = Vec::new();
            for planner in [&NativePlanner as &dyn Planner, &fd] {
                match solve(planner, &task, &c) {
                    Outcome::Solved { stats, .. } => counts.push(stats.expanded),
                    other => panic!("{} {} {config}: {other:?}", task.name, planner.name()),
                }
            }
            let known = KNOWN_EXPANSION_DIFFERENCES
                .iter()
                .find(|(t, c, ..)| *t == task.name && *c == config);
            if let Some((_, _, native, fd)) = known {
                if counts != [*native, *fd] {
                    differences.push(format!(
                        "{} {config}: native {}, fast downward {} (listed as {native}, {fd} in KNOWN_EXPANSION_DIFFERENCES)",
                        task.name, counts[0], counts[1]
                    ));
                }
            } else if counts[0] != counts[1] {
                differences.push(format!(
                    "{} {config}: native {}, fast downward {}",
                    task.name, counts[0], counts[1]
                ));
            }
        }
    }
    assert!(differences.is_empty(), "{}", differences.join("\n"));
}

/// One test per group of domains, so that `cargo test` runs them side by
/// side.
fn ipc_group(test: &str, domains: &[&str]) {
    let Some(fd) = fast_downward(test) else {
        return;
    };
    let Some(dir) = skip::ipc_dir(test) else {
        return;
    };
    for (domain, instances) in IPC.iter().filter(|(d, _)| domains.contains(d)) {
        for &n in *instances {
            let task = ipc_task(&dir, domain, n);
            eprintln!("{}", cross_check(&fd, &task, &optimal_config(&task)));
            if SATISFICING.contains(&(domain, n)) {
                eprintln!(
                    "{}",
                    cross_check(&fd, &task, &SearchConfig::lazy_greedy_ff())
                );
            }
        }
    }
}

#[test]
fn ipc_strips_tasks_agree_with_fast_downward() {
    ipc_group(
        "ipc_strips_tasks_agree_with_fast_downward",
        &["blocksworld", "gripper", "logistics", "depots", "driverlog"],
    );
}

#[test]
fn ipc_mystery_and_adl_tasks_agree_with_fast_downward() {
    ipc_group(
        "ipc_mystery_and_adl_tasks_agree_with_fast_downward",
        &[
            "mystery",
            "movie-adl",
            "schedule-adl",
            "elevator-adl-simple",
            "elevator-adl-full",
        ],
    );
}
