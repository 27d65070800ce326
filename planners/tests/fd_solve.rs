//! The Fast Downward adapter end to end on parsed tasks: printing into a
//! private working directory, outcomes, statistics, cleanup and
//! concurrent calls.

mod fd_support;
mod skip;

use std::time::Duration;

use fd_support::{fast_downward, TinyTask, ONCE, STACK, SWITCHES};
use planners::config::{HeuristicKind, SearchConfig};
use planners::{Limit, Limits, Outcome, PlanError, PlanningInput, Unsolvability};
use planners::{Plan, PlanStep};

fn parse(task: &TinyTask) -> (planners::pddl::ast::Domain, planners::pddl::ast::Problem) {
    planners::pddl::parse_task(planners::PddlText {
        domain: task.domain,
        domain_file: "domain.pddl",
        problem: task.problem,
        problem_file: "problem.pddl",
    })
    .unwrap()
}

/// A minimal reader of `sas_plan` for these tests, which check the adapter
/// and not the project's plan parser: one `(action args)` per line, and the
/// cost trailer.
fn read_plan(text: &str) -> Result<Plan, PlanError> {
    let mut plan = Plan::default();
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix("; cost = ") {
            let (n, kind) = rest.split_once(' ').unwrap();
            plan.cost = n.parse().unwrap();
            plan.general_cost = kind.contains("general");
        } else if let Some(inner) = line.strip_prefix('(').and_then(|l| l.strip_suffix(')')) {
            let words: Vec<&str> = inner.split_whitespace().collect();
            plan.steps.push(PlanStep::new(words[0], &words[1..]));
        }
    }
    Ok(plan)
}

fn entries(dir: &std::path::Path) -> usize {
    std::fs::read_dir(dir).unwrap().count()
}

#[test]
fn solves_in_a_private_directory_that_is_removed_afterwards() {
    let Some(fd) = fast_downward("solves_in_a_private_directory_that_is_removed_afterwards") else {
        return;
    };
    let root = tempfile::tempdir().unwrap();
    let fd = fd.with_temp_root(root.path());
    let (d, p) = parse(&STACK);
    let input = PlanningInput {
        domain: &d,
        problem: &p,
    };
    let outcome = fd
        .solve_with(
            input,
            &SearchConfig::astar(HeuristicKind::LmCut),
            &Limits::default(),
            &read_plan,
        )
        .unwrap();
    let Outcome::Solved { plan, stats } = outcome else {
        panic!("expected a plan, got {outcome:?}");
    };
    assert_eq!(
        plan.steps,
        vec![
            PlanStep::new("pick", &["a"]),
            PlanStep::new("stack", &["a", "b"])
        ]
    );
    assert_eq!(
        (plan.cost, stats.plan_cost, stats.plan_length),
        (2, Some(2), Some(2))
    );
    assert!(stats.total_time >= stats.search_time);
    assert!(stats.total_time > stats.grounding_time);
    assert_eq!(
        entries(root.path()),
        0,
        "the working directory was left behind"
    );
}

#[test]
fn exhausted_space_is_reported_unsolvable() {
    let Some(fd) = fast_downward("exhausted_space_is_reported_unsolvable") else {
        return;
    };
    let (d, p) = parse(&ONCE);
    let input = PlanningInput {
        domain: &d,
        problem: &p,
    };
    let outcome = fd
        .solve_with(
            input,
            &SearchConfig::astar(HeuristicKind::Blind),
            &Limits::default(),
            &read_plan,
        )
        .unwrap();
    assert!(
        matches!(
            outcome,
            Outcome::Unsolvable {
                reason: Unsolvability::Reported,
                ..
            }
        ),
        "{outcome:?}"
    );
}

#[test]
fn time_limit_is_an_outcome_and_cleans_up() {
    let Some(fd) = fast_downward("time_limit_is_an_outcome_and_cleans_up") else {
        return;
    };
    let root = tempfile::tempdir().unwrap();
    let fd = fd.with_temp_root(root.path());
    let (d, p) = parse(&SWITCHES);
    let input = PlanningInput {
        domain: &d,
        problem: &p,
    };
    let limits = Limits {
        time: Some(Duration::from_millis(1200)),
        ..Limits::default()
    };
    let outcome = fd
        .solve_with(
            input,
            &SearchConfig::astar(HeuristicKind::Blind),
            &limits,
            &read_plan,
        )
        .unwrap();
    assert!(
        matches!(
            outcome,
            Outcome::LimitReached {
                which: Limit::Time,
                ..
            }
        ),
        "{outcome:?}"
    );
    assert_eq!(entries(root.path()), 0);
}

#[test]
fn concurrent_calls_do_not_clash() {
    let Some(fd) = fast_downward("concurrent_calls_do_not_clash") else {
        return;
    };
    let root = tempfile::tempdir().unwrap();
    let fd = fd.with_temp_root(root.path());
    let (d, p) = parse(&STACK);
    let costs: Vec<u64> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..3)
            .map(|_| {
                s.spawn(|| {
                    let input = PlanningInput {
                        domain: &d,
                        problem: &p,
                    };
                    let o = fd
                        .solve_with(
                            input,
                            &SearchConfig::lazy_greedy_ff(),
                            &Limits::default(),
                            &read_plan,
                        )
                        .unwrap();
                    o.plan().map(|p| p.cost).unwrap()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(costs, vec![2, 2, 2]);
    assert_eq!(entries(root.path()), 0);
}

#[test]
fn a_rejected_plan_is_an_error_not_an_outcome() {
    let Some(fd) = fast_downward("a_rejected_plan_is_an_error_not_an_outcome") else {
        return;
    };
    let (d, p) = parse(&STACK);
    let input = PlanningInput {
        domain: &d,
        problem: &p,
    };
    let reject = |_: &str| -> Result<Plan, PlanError> {
        Err(PlanError::Backend {
            backend: "fast-downward".into(),
            message: "invalid plan".into(),
        })
    };
    let err = fd
        .solve_with(
            input,
            &SearchConfig::astar(HeuristicKind::LmCut),
            &Limits::default(),
            &reject,
        )
        .unwrap_err();
    assert!(matches!(err, PlanError::Backend { .. }), "{err}");
}
