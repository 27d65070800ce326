//! Shared helpers of the `search_*` integration tests: the configurations
//! every test runs, and a solve-and-check function that validates every
//! plan independently.

#![allow(dead_code)]

use planners::config::SearchConfig;
use planners::{validate, Validation};
use planners::{Limits, Outcome};

/// Four-operator blocksworld (one hand), the domain of the hand-checked
/// and the limit tests.
pub const BLOCKS: &str = "
(define (domain blocks)
  (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))";

/// Every engine, every heuristic, both preferred-operator roles and both
/// aliases.
pub const CONFIGS: &[&str] = &[
    "astar(blind())",
    "astar(goalcount())",
    "astar(hmax())",
    "astar(add())",
    "astar(ff())",
    "astar(lmcut())",
    "eager_greedy([ff()])",
    "eager_greedy([add()], preferred=[ff()])",
    "eager_greedy([ff(), goalcount()])",
    "lazy_greedy([ff()], preferred=[ff()])",
    "lazy_greedy([goalcount()])",
    "lazy_greedy([hmax(), add()], preferred=[ff()])",
    "eager_wastar([ff()], w=3)",
    "eager_wastar([lmcut()], w=1)",
    "lazy_wastar([add()], w=2, preferred=[ff()])",
    "seq-opt-lmcut",
    "lazy_greedy([ff(), goalcount()], preferred=[ff()])",
];

pub fn config(s: &str) -> SearchConfig {
    SearchConfig::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"))
}

/// Solves the task with `config` and checks what every outcome must
/// satisfy: a plan passes the independent validator with the reported
/// cost, and the statistics are filled in.
pub fn solve(domain: &str, problem: &str, config_text: &str, limits: &Limits) -> Outcome {
    let c = config(config_text);
    let outcome = planners::solve_text(
        planners::PddlText {
            domain,
            domain_file: "domain.pddl",
            problem,
            problem_file: "problem.pddl",
        },
        &c,
        limits,
    )
    .unwrap_or_else(|e| panic!("{config_text}: {e}"));
    if let Outcome::Solved { plan, stats } = &outcome {
        let (d, p) = planners::pddl::parse_task(planners::PddlText {
            domain,
            domain_file: "domain.pddl",
            problem,
            problem_file: "problem.pddl",
        })
        .expect("parses");
        match validate(&d, &p, plan) {
            Validation::Valid { cost, length } => {
                assert_eq!((length, cost), (plan.len(), plan.cost), "{config_text}");
            }
            v => panic!("{config_text}: invalid plan: {v}"),
        }
        assert_eq!(stats.plan_length, Some(plan.len()));
        assert_eq!(stats.plan_cost, Some(plan.cost));
        assert!(stats.expanded >= 1, "{config_text}: {stats:?}");
        assert!(stats.facts.is_some() && stats.operators.is_some());
        assert!(stats.total_time >= stats.search_time);
        if cfg!(target_os = "linux") {
            assert!(stats.peak_memory_kb.is_some());
        }
    }
    outcome
}

/// The plan's cost, or a panic naming the outcome.
pub fn cost(outcome: &Outcome, what: &str) -> u64 {
    match outcome {
        Outcome::Solved { plan, .. } => plan.cost,
        other => panic!("{what}: expected a plan, got {other:?}"),
    }
}
