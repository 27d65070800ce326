//! LAMA's first iteration (`lama-first`) and the landmark-sum heuristic
//! in the native planner: plans validate, and where Fast Downward is
//! installed, expansions, plan costs and landmark graph sizes equal its
//! own.
//!
//! The IPC part needs `ARMPLAN_IPC_DIR` and Fast Downward; it skips with a
//! visible message without them (and fails without Fast Downward when
//! `ARMPLAN_REQUIRE_FD=1`).

mod fd_support;
mod search_support;
mod skip;

use fd_support::fast_downward;
use planners::{LandmarkStats, Limits, Outcome, Planner, PlanningInput};
use search_support::{config, solve, BLOCKS};

/// Three blocks on the table, goal the tower a on b on c.
const TOWER: &str = "(define (problem tower) (:domain blocks)
  (:objects a b c)
  (:init (clear a) (clear b) (clear c) (ontable a) (ontable b) (ontable c) (handempty))
  (:goal (and (on a b) (on b c))))";

/// c on a, a and b on the table; goal a on b on c (the Sussman anomaly).
const SUSSMAN: &str = "(define (problem sussman) (:domain blocks)
  (:objects a b c)
  (:init (clear b) (clear c) (on c a) (ontable a) (ontable b) (handempty))
  (:goal (and (on a b) (on b c))))";

fn solved_stats(outcome: &Outcome, what: &str) -> (u64, u64, u64, u64) {
    match outcome {
        Outcome::Solved { plan, stats } => {
            (stats.expanded, stats.evaluated, stats.generated, plan.cost)
        }
        other => panic!("{what}: expected a plan, got {other:?}"),
    }
}

#[test]
fn lama_first_and_landmark_sum_solve_hand_tasks_with_valid_plans() {
    let configs = [
        "lama-first",
        "lazy_greedy([landmark_sum(lm_rhw())])",
        "let(h, lmcount(lm_reasonable_orders_hps(lm_rhw()), pref=true), eager_greedy([h], preferred=[h]))",
        "lazy_wastar([ff(), landmark_sum(lm_rhw())], w=3, preferred=[ff()])",
    ];
    for problem in [TOWER, SUSSMAN] {
        for c in configs {
            let outcome = solve(BLOCKS, problem, c, &Limits::default());
            let (_, _, _, cost) = solved_stats(&outcome, c);
            // Both need at least 4 steps; the Sussman anomaly 6.
            assert!(cost >= 4, "{c}: cost {cost}");
            let Outcome::Solved { stats, .. } = &outcome else {
                unreachable!()
            };
            assert!(stats.landmarks.is_some(), "{c}: {stats:?}");
        }
    }
    // Fast Downward's lama-first on the tower: expanded 7, evaluated 8,
    // generated 18, plan length 4; 10 landmarks and 15 orderings.
    let outcome = solve(BLOCKS, TOWER, "lama-first", &Limits::default());
    assert_eq!(solved_stats(&outcome, "lama-first"), (7, 8, 18, 4));
    let Outcome::Solved { stats, .. } = outcome else {
        unreachable!()
    };
    assert_eq!(
        stats.landmarks,
        Some(LandmarkStats {
            landmarks: 10,
            disjunctive: 0,
            orderings: 15
        })
    );
}

#[test]
fn lama_first_expands_as_fast_downward_on_ipc_tasks() {
    let Some(root) = skip::ipc_dir("lama_first_expands_as_fast_downward_on_ipc_tasks") else {
        return;
    };
    let Some(fd) = fast_downward("lama_first_expands_as_fast_downward_on_ipc_tasks") else {
        return;
    };
    // Small enough for a test run; the landmark graphs of depots and
    // logistics 25 have disjunctive landmarks.
    let tasks: &[(&str, u32)] = &[
        ("blocksworld", 41),
        ("depots", 2),
        ("depots", 7),
        ("logistics", 10),
        ("logistics", 25),
    ];
    let c = config("lama-first");
    let mut differences = Vec::new();
    for &(domain, instance) in tasks {
        let dir = root.join(domain);
        let domain_text = std::fs::read_to_string(dir.join("domain.pddl")).unwrap();
        let problem_text =
            std::fs::read_to_string(dir.join(format!("instances/instance-{instance}.pddl")))
                .unwrap();
        let task = format!("{domain} {instance}");
        let native = solve(
            &domain_text,
            &problem_text,
            "lama-first",
            &Limits::default(),
        );
        let (d, p) = planners::pddl::parse_task(planners::PddlText {
            domain: &domain_text,
            domain_file: "domain.pddl",
            problem: &problem_text,
            problem_file: "problem.pddl",
        })
        .unwrap();
        let theirs = fd
            .solve(
                PlanningInput {
                    domain: &d,
                    problem: &p,
                },
                &c,
                &Limits::default(),
            )
            .unwrap();
        let n = solved_stats(&native, &format!("native {task}"));
        let f = solved_stats(&theirs, &format!("fast downward {task}"));
        if n != f {
            differences.push(format!(
                "{task}: native (expanded, evaluated, generated, cost) {n:?}, fast downward {f:?}"
            ));
        }
        let lm = |o: &Outcome| match o {
            Outcome::Solved { stats, .. } => stats.landmarks,
            _ => None,
        };
        if lm(&native) != lm(&theirs) || lm(&native).is_none() {
            differences.push(format!(
                "{task}: landmarks native {:?}, fast downward {:?}",
                lm(&native),
                lm(&theirs)
            ));
        }
    }
    assert!(differences.is_empty(), "{}", differences.join("\n"));
}

#[test]
fn unit_cost_search_reports_the_real_plan_cost() {
    // lama-first plans with unit costs (cost_type=one for the search and
    // both heuristics); the plan's cost is still the task's: `solve`
    // checks it against the validator. Fast Downward finds the Sussman
    // plan unstack c, put-down c, pick-up b, stack b c, pick-up a,
    // stack a b here: 1 + 1 + 1 + 1 + 5 + 5 = 14, expanding 9 states.
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/pddl/good/costs");
    let domain = std::fs::read_to_string(format!("{dir}/domain.pddl")).unwrap();
    let problem = std::fs::read_to_string(format!("{dir}/problem.pddl")).unwrap();
    let outcome = solve(&domain, &problem, "lama-first", &Limits::default());
    let Outcome::Solved { plan, .. } = &outcome else {
        panic!("{outcome:?}")
    };
    assert_eq!((plan.len(), plan.cost), (6, 14));
    assert_eq!(solved_stats(&outcome, "lama-first").0, 9);
    // With normal costs the search sums real costs; the same plan here.
    let normal = solve(
        &domain,
        &problem,
        "let(h, landmark_sum(lm_reasonable_orders_hps(lm_rhw())), lazy_greedy([ff(), h], preferred=[ff()]))",
        &Limits::default(),
    );
    assert!(matches!(normal, Outcome::Solved { .. }), "{normal:?}");
}

#[test]
fn iterated_search_reports_each_better_plan_and_ends_with_the_best() {
    use std::sync::{Arc, Mutex};
    // Greedy search on goal count first, then A* bounded by the best cost
    // so far, repeated while it improves: the A* phase finds an optimal
    // plan, its repetition (bounded by that cost) finds none and ends the
    // iteration.
    let iterated = "iterated([lazy_greedy([goalcount()]), astar(blind())], repeat_last=true, continue_on_fail=true)";
    let reported: Arc<Mutex<Vec<(u64, usize)>>> = Arc::default();
    let sink = reported.clone();
    let limits = Limits {
        progress: Some(Arc::new(move |p: &planners::Progress| {
            if let Some(plan) = &p.plan {
                assert_eq!(p.bound, Some(plan.cost));
                sink.lock().unwrap().push((plan.cost, plan.len()));
            }
        })),
        ..Limits::default()
    };
    for problem in [SUSSMAN, TOWER] {
        reported.lock().unwrap().clear();
        let outcome = solve(BLOCKS, problem, iterated, &limits);
        let optimum = search_support::cost(
            &solve(BLOCKS, problem, "astar(lmcut())", &Limits::default()),
            "astar",
        );
        let Outcome::Solved { plan, .. } = &outcome else {
            panic!("{outcome:?}")
        };
        assert_eq!(plan.cost, optimum);
        let costs: Vec<u64> = reported.lock().unwrap().iter().map(|r| r.0).collect();
        assert!(!costs.is_empty());
        assert!(costs.windows(2).all(|w| w[1] < w[0]), "{costs:?}");
        assert_eq!(costs.last(), Some(&optimum));
    }
    // Without continue_on_fail an iteration stops at the first phase that
    // finds nothing; a single search reports no plan through progress.
    reported.lock().unwrap().clear();
    let outcome = solve(BLOCKS, TOWER, "lama-first", &limits);
    assert!(matches!(outcome, Outcome::Solved { .. }));
    assert!(reported.lock().unwrap().is_empty());
}

/// The plans the anytime search `config_text` reports on the task, as
/// (cost, states expanded so far), each checked by the validator, and the
/// call's outcome.
fn anytime_plans(domain: &str, problem: &str, config_text: &str) -> (Vec<(u64, u64)>, Outcome) {
    use std::sync::{Arc, Mutex};
    let reported: Arc<Mutex<Vec<(planners::Plan, u64)>>> = Arc::default();
    let sink = reported.clone();
    let limits = Limits {
        progress: Some(Arc::new(move |p: &planners::Progress| {
            if let Some(plan) = &p.plan {
                sink.lock().unwrap().push(((**plan).clone(), p.expanded));
            }
        })),
        ..Limits::default()
    };
    let outcome = solve(domain, problem, config_text, &limits);
    let (d, p) = planners::pddl::parse_task(planners::PddlText {
        domain,
        domain_file: "domain.pddl",
        problem,
        problem_file: "problem.pddl",
    })
    .expect("parses");
    let plans = reported.lock().unwrap().clone();
    let mut costs = Vec::new();
    for (plan, expanded) in plans {
        match planners::validate(&d, &p, &plan) {
            planners::Validation::Valid { cost, .. } => assert_eq!(cost, plan.cost),
            v => panic!("{config_text}: invalid anytime plan: {v}"),
        }
        costs.push((plan.cost, expanded));
    }
    (costs, outcome)
}

#[test]
fn seq_sat_lama_2011_improves_until_optimal_on_hand_tasks() {
    // The last phase (lazy weighted A* with w = 1, bounded by the best
    // cost) is repeated until it finds nothing cheaper, which proves the
    // last plan optimal. The costs task has operators of cost 5, so the
    // alias runs its non-unit-cost branch there.
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/pddl/good/costs");
    let costs_domain = std::fs::read_to_string(format!("{dir}/domain.pddl")).unwrap();
    let costs_problem = std::fs::read_to_string(format!("{dir}/problem.pddl")).unwrap();
    let tasks = [
        (BLOCKS, TOWER),
        (BLOCKS, SUSSMAN),
        (costs_domain.as_str(), costs_problem.as_str()),
    ];
    for (domain, problem) in tasks {
        let optimum = search_support::cost(
            &solve(domain, problem, "astar(lmcut())", &Limits::default()),
            "astar",
        );
        for alias in ["seq-sat-lama-2011", "lama"] {
            let (plans, outcome) = anytime_plans(domain, problem, alias);
            let Outcome::Solved { plan, .. } = &outcome else {
                panic!("{alias}: {outcome:?}")
            };
            assert!(!plans.is_empty(), "{alias}");
            assert!(
                plans.windows(2).all(|w| w[1].0 < w[0].0),
                "{alias}: {plans:?}"
            );
            assert_eq!(plans.last().map(|p| p.0), Some(plan.cost), "{alias}");
            assert_eq!(plan.cost, optimum, "{alias}: {plans:?}");
        }
    }
    // On the costs task the first phase plans on unit costs, as
    // lama-first does (cost 14, see unit_cost_search_reports_the_real_plan_cost).
    let (plans, _) = anytime_plans(&costs_domain, &costs_problem, "seq-sat-lama-2011");
    assert_eq!(plans[0].0, 14, "{plans:?}");
}

/// Fast Downward's anytime log as (plan cost, states expanded so far) per
/// plan, and the states expanded in all: each phase prints "Plan cost: N"
/// (when it found a plan) before its "Expanded N state(s).", and the
/// cumulative statistics repeat the total at the end.
fn fast_downward_anytime(stdout: &str) -> (Vec<(u64, u64)>, u64) {
    let mut plans = Vec::new();
    let mut expanded = 0;
    let mut cost = None;
    let mut in_cumulative = false;
    for line in stdout.lines() {
        // Lines start with "[t=..., ... KB] ".
        let text = line.split_once("] ").map_or(line, |(_, rest)| rest);
        if text.starts_with("Cumulative statistics") {
            in_cumulative = true;
        } else if let Some(c) = text.strip_prefix("Plan cost: ") {
            cost = c.trim().parse().ok();
        } else if let Some(n) = text.strip_prefix("Expanded ") {
            let n: u64 = n.split(' ').next().and_then(|n| n.parse().ok()).unwrap();
            if in_cumulative {
                assert_eq!(n, expanded, "cumulative expansions");
                break;
            }
            expanded += n;
            if let Some(c) = cost.take() {
                plans.push((c, expanded));
            }
        }
    }
    (plans, expanded)
}

#[test]
fn seq_sat_lama_2011_finds_fast_downwards_plans_on_ipc_tasks() {
    let name = "seq_sat_lama_2011_finds_fast_downwards_plans_on_ipc_tasks";
    let Some(root) = skip::ipc_dir(name) else {
        return;
    };
    let Some(fd) = fast_downward(name) else {
        return;
    };
    // Tasks on which both planners run every phase to the end (the last
    // one repeated until it finds nothing cheaper) within a second; two
    // of them improve on the first plan.
    let tasks: &[(&str, u32)] = &[("blocksworld", 6), ("blocksworld", 9), ("depots", 1)];
    let c = config("seq-sat-lama-2011");
    let mut differences = Vec::new();
    for &(domain, instance) in tasks {
        let dir = root.join(domain);
        let domain_file = dir.join("domain.pddl");
        let problem_file = dir.join(format!("instances/instance-{instance}.pddl"));
        let domain_text = std::fs::read_to_string(&domain_file).unwrap();
        let problem_text = std::fs::read_to_string(&problem_file).unwrap();
        let (native, outcome) = anytime_plans(&domain_text, &problem_text, "seq-sat-lama-2011");
        let Outcome::Solved { stats, .. } = &outcome else {
            panic!("{domain} {instance}: {outcome:?}")
        };
        let work = tempfile::tempdir().unwrap();
        let run = fd
            .run_files(
                work.path(),
                &domain_file,
                &problem_file,
                &c,
                &Limits::default(),
                None,
            )
            .unwrap();
        let (theirs, total) = fast_downward_anytime(&run.stdout);
        if native != theirs || stats.expanded != total {
            differences.push(format!(
                "{domain} {instance}: native plans (cost, expanded) {native:?} of {} expansions, fast downward {theirs:?} of {total}",
                stats.expanded
            ));
        }
    }
    assert!(differences.is_empty(), "{}", differences.join("\n"));
}

#[test]
fn landmark_cost_partitioning_expands_as_fast_downward_on_ipc_tasks() {
    let name = "landmark_cost_partitioning_expands_as_fast_downward_on_ipc_tasks";
    let Some(root) = skip::ipc_dir(name) else {
        return;
    };
    let Some(fd) = fast_downward(name) else {
        return;
    };
    // Uniform cost partitioning only: the installed Fast Downward has no
    // LP solver for the optimal one.
    let configs = [
        "astar(landmark_cost_partitioning(lm_rhw()))",
        "astar(landmark_cost_partitioning(lm_reasonable_orders_hps(lm_rhw()), alm=false))",
    ];
    let tasks: &[(&str, u32)] = &[("blocksworld", 6), ("depots", 1), ("logistics", 5)];
    let mut differences = Vec::new();
    for c in configs {
        for &(domain, instance) in tasks {
            let dir = root.join(domain);
            let domain_text = std::fs::read_to_string(dir.join("domain.pddl")).unwrap();
            let problem_text =
                std::fs::read_to_string(dir.join(format!("instances/instance-{instance}.pddl")))
                    .unwrap();
            let native = solve(&domain_text, &problem_text, c, &Limits::default());
            let (d, p) = planners::pddl::parse_task(planners::PddlText {
                domain: &domain_text,
                domain_file: "domain.pddl",
                problem: &problem_text,
                problem_file: "problem.pddl",
            })
            .unwrap();
            let input = PlanningInput {
                domain: &d,
                problem: &p,
            };
            let theirs = fd.solve(input, &config(c), &Limits::default()).unwrap();
            let n = solved_stats(&native, &format!("native {domain} {instance}"));
            let f = solved_stats(&theirs, &format!("fast downward {domain} {instance}"));
            // Expansions and plan costs; both are optimal, so costs agree
            // whatever the tie-breaking.
            if (n.0, n.3) != (f.0, f.3) {
                differences.push(format!(
                    "{c} on {domain} {instance}: native (expanded, evaluated, generated, cost) {n:?}, fast downward {f:?}"
                ));
            }
        }
    }
    assert!(differences.is_empty(), "{}", differences.join("\n"));
}
