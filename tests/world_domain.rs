//! The robot-arm domain against the assignment's sample domain: the sample
//! lets a second arm stack onto a block the first arm is holding (its
//! `pick-up` keeps `(clear ?b)`); ours does not.
//!
//! Plans are checked by the project's independent validator on the PDDL
//! itself, so the checks are about the domains, not the simulation; the
//! simulation's refusal is checked too.

use planners::config::{HeuristicKind, SearchConfig};
use planners::pddl::ast::RequirementKind;
use planners::pddl::{parse_domain, parse_task};
use planners::Limits;
use planners::{validate, FailureReason, Validation};
use planners::{Plan, PlanStep};
use workshop::execution::executor::execute;
use workshop::pddl::export::{domain, DOMAIN_PDDL};
use workshop::scenario::Scenario;

const SAMPLE_DOMAIN: &str = include_str!("data/assignment_domain.pddl");
const SAMPLE_PROBLEM: &str = include_str!("data/assignment_problem_two_arms.pddl");
const SAMPLE_PLAN: &str = include_str!("data/assignment_two_arms.plan");

fn steps(text: &str) -> Vec<PlanStep> {
    text.lines()
        .map(str::trim)
        .filter(|l| l.starts_with('('))
        .map(|l| {
            let words: Vec<&str> = l
                .trim_matches(|c| c == '(' || c == ')')
                .split_whitespace()
                .collect();
            PlanStep::new(words[0], &words[1..])
        })
        .collect()
}

fn plan(steps: Vec<PlanStep>) -> Plan {
    Plan {
        cost: steps.len() as u64,
        steps,
        general_cost: false,
    }
}

/// The 0-based steps that stack onto a block some other arm holds at that
/// moment, found by tracking the grippers through the plan.
fn stacks_onto_held_blocks(steps: &[PlanStep]) -> Vec<usize> {
    let mut held: std::collections::HashMap<String, String> = Default::default();
    let mut found = Vec::new();
    for (i, s) in steps.iter().enumerate() {
        let (arm, block) = (s.args[0].clone(), s.args[1].clone());
        match s.action.as_str() {
            "pick-up" | "unstack" => {
                held.insert(arm, block);
            }
            "put-down" => {
                held.remove(&arm);
            }
            "stack" => {
                if held.values().any(|b| *b == s.args[2]) {
                    found.push(i);
                }
                held.remove(&arm);
            }
            _ => {}
        }
    }
    found
}

#[test]
fn our_domain_stays_in_the_fast_downward_fragment() {
    let d = parse_domain(DOMAIN_PDDL, "domain.pddl").unwrap();
    let mut reqs: Vec<RequirementKind> = d.requirements.iter().map(|r| r.kind).collect();
    reqs.sort();
    assert_eq!(
        reqs,
        [
            RequirementKind::Strips,
            RequirementKind::Typing,
            RequirementKind::NegativePreconditions,
            RequirementKind::ActionCosts
        ]
    );
    assert_eq!(&d, domain());
}

#[test]
fn the_sample_domain_lets_an_arm_stack_onto_a_held_block() {
    let (d, p) = parse_task(planners::PddlText {
        domain: SAMPLE_DOMAIN,
        domain_file: "sample.pddl",
        problem: SAMPLE_PROBLEM,
        problem_file: "p.pddl",
    })
    .unwrap();
    let plan = steps(SAMPLE_PLAN);
    assert_eq!(plan.len(), 10);
    // A valid plan of the sample domain that reaches the goal...
    assert_eq!(
        validate(&d, &p, &self::plan(plan.clone())),
        Validation::Valid {
            length: 10,
            cost: 10
        }
    );
    // ...that twice stacks onto a block arm2 is holding: step 3 puts
    // block_d on block_e (picked up at step 2), step 9 puts block_a on
    // block_b (picked up at step 8).
    assert_eq!(stacks_onto_held_blocks(&plan), vec![2, 8]);
    assert_eq!(plan[2].to_string(), "(stack arm1 block_d block_e)");
    assert_eq!(plan[8].to_string(), "(stack arm1 block_a block_b)");
}

#[test]
fn our_domain_and_the_simulation_refuse_it() {
    let s = Scenario::default_scenario();
    // The sample plan's first three steps, with our zone arguments.
    let ours = steps(
        "(unstack arm1 block_d block_e table2)
         (pick-up arm2 block_e table2)
         (stack arm1 block_d block_e table2)",
    );
    let problem = workshop::pddl::export::problem(&s.world, &s.goal, &s.name);
    match validate(domain(), &problem, &plan(ours.clone())) {
        Validation::StepFailed(f) => {
            assert_eq!(f.index, 3);
            assert_eq!(
                f.reason,
                FailureReason::PreconditionFalse {
                    // A held block is neither clear nor in a zone.
                    unsatisfied: vec!["(clear block_e)".into(), "(at block_e table2)".into()]
                }
            );
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        validate(domain(), &problem, &plan(ours[..2].to_vec())),
        Validation::GoalNotReached { .. }
    ));
    let mut w = s.world.clone();
    let err = execute(&mut w, &plan(ours)).unwrap_err();
    assert_eq!(
        err.to_string(),
        "step 3 (stack arm1 block_d block_e table2): precondition (clear block_e) is false: block_e is held by arm2"
    );
}

#[test]
fn optimal_two_arm_plans_of_our_domain_never_stack_onto_held_blocks() {
    // Two arms legitimately reach cost 10 too (one holds block_d while the
    // other moves block_e), but through moves the simulation accepts.
    let s = Scenario::default_scenario();
    let planned = workshop::planning::plan(
        &s.world,
        &s.goal,
        &s.name,
        &planners::NativePlanner,
        &SearchConfig::astar(HeuristicKind::LmCut),
        &Limits::default(),
    )
    .unwrap();
    let plan = planned.outcome.plan().unwrap();
    assert_eq!(plan.cost, 10);
    assert!(stacks_onto_held_blocks(&plan.steps).is_empty());
    assert!(s.goal.holds(&planned.solution.unwrap().final_world));
}
