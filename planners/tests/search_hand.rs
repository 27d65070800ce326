//! Every search configuration on small hand-written tasks whose optimal
//! costs are known by hand; unsolvable tasks of both kinds; configuration
//! errors that only the task reveals.

mod search_support;

use planners::NativePlanner;
use planners::{Limits, Outcome, PlanError, Planner, PlanningInput, Unsolvability};
use search_support::{config, cost, solve, BLOCKS, CONFIGS};

/// The Sussman anomaly: C on A, B on the table; goal A on B on C.
/// Optimal: unstack c a, put-down c, pick-up b, stack b c, pick-up a,
/// stack a b (6).
const SUSSMAN: &str = "
(define (problem sussman) (:domain blocks)
  (:objects a b c)
  (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty))
  (:goal (and (on a b) (on b c))))";

const TRAVEL: &str = "
(define (domain travel)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place))
  (:functions (total-cost) - number (dist ?a ?b - place) - number)
  (:action drive :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (dist ?a ?b)))))";

/// The cheapest route is not the shortest: s-g costs 10 in one step,
/// s-c-g 10 in two, s-a-b-g 7 in three. Optimal cost 7.
const TRAVEL_PROBLEM: &str = "
(define (problem route) (:domain travel)
  (:objects s a b c g - place)
  (:init (at s)
    (road s g) (= (dist s g) 10)
    (road s a) (= (dist s a) 2) (road a b) (= (dist a b) 2) (road b g) (= (dist b g) 3)
    (road s c) (= (dist s c) 1) (road c g) (= (dist c g) 9)
    (= (total-cost) 0))
  (:goal (at g))
  (:metric minimize (total-cost)))";

const GRIPPER: &str = "
(define (domain gripper)
  (:requirements :strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
  (:action move :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (carry ?obj ?gripper) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))";

/// Two balls, two grippers: pick, pick, move, drop, drop (5).
const GRIPPER_PROBLEM: &str = "
(define (problem two-balls) (:domain gripper)
  (:objects rooma roomb ball1 ball2 left right)
  (:init (room rooma) (room roomb) (ball ball1) (ball ball2) (gripper left) (gripper right)
    (at-robby rooma) (free left) (free right) (at ball1 rooma) (at ball2 rooma))
  (:goal (and (at ball1 roomb) (at ball2 roomb))))";

const LIGHTS: &str = "
(define (domain lights)
  (:requirements :strips :typing :negative-preconditions :conditional-effects)
  (:types room)
  (:predicates (on ?r - room) (broken ?r - room))
  (:action press :parameters (?r - room)
    :precondition (not (broken ?r))
    :effect (and (when (on ?r) (not (on ?r))) (when (not (on ?r)) (on ?r)))))";

/// r1 on, r2 off, r3 broken: press r2 is the whole plan (1); r1 must not be
/// pressed.
const LIGHTS_PROBLEM: &str = "
(define (problem two-rooms) (:domain lights)
  (:objects r1 r2 r3 - room)
  (:init (on r1) (broken r3))
  (:goal (and (on r1) (on r2))))";

const ROADS: &str = "
(define (domain roads)
  (:requirements :strips)
  (:predicates (at ?x) (road ?x ?y))
  (:action move :parameters (?x ?y)
    :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)))))";

const FUEL_LEVELS: &str = "
(define (domain fuel-levels)
  (:requirements :strips)
  (:predicates (at ?x) (road ?x ?y) (fuel ?f) (next ?f ?g))
  (:action move :parameters (?x ?y ?f ?g)
    :precondition (and (at ?x) (road ?x ?y) (fuel ?f) (next ?f ?g))
    :effect (and (at ?y) (not (at ?x)) (fuel ?g) (not (fuel ?f)))))";

/// Three units of fuel; b1, b2 and b3 are one-way dead ends (relevant
/// ones: moving there burns fuel the plan needs). The only plan is
/// a-c-e-g (3).
const DEAD_ENDS: &str = "
(define (problem one-way) (:domain fuel-levels)
  (:objects a b1 b2 b3 c e g f0 f1 f2 f3)
  (:init (at a) (fuel f3) (next f3 f2) (next f2 f1) (next f1 f0)
    (road a b1) (road a b2) (road b1 b3) (road a c) (road c e) (road e g) (road c a))
  (:goal (at g)))";

/// No road leads to g or h: relaxed reachability proves it unsolvable.
const NO_ROAD: &str = "
(define (problem no-road) (:domain roads)
  (:objects a b g h)
  (:init (at a) (road a b) (road b a))
  (:goal (and (at b) (at g) (at h))))";

const FUEL: &str = "
(define (domain fuel-roads)
  (:requirements :strips)
  (:predicates (at ?x) (road ?x ?y) (fuel))
  (:action move :parameters (?x ?y)
    :precondition (and (at ?x) (road ?x ?y) (fuel))
    :effect (and (at ?y) (not (at ?x)) (not (fuel)))))";

/// Relaxed-reachable (fuel is never deleted in the relaxation) but
/// unsolvable: every move burns the only fuel, and the goal wants it back.
const FUEL_PROBLEM: &str = "
(define (problem burn) (:domain fuel-roads)
  (:objects a b c)
  (:init (at a) (fuel) (road a b) (road b c) (road a c))
  (:goal (and (at c) (fuel))))";

fn every_config_solves(domain: &str, problem: &str, optimum: u64, skip_lmcut: bool) {
    for &c in CONFIGS {
        if skip_lmcut && c.contains("lmcut") {
            continue;
        }
        let outcome = solve(domain, problem, c, &Limits::default());
        let found = cost(&outcome, c);
        if config(c).is_optimal() {
            assert_eq!(found, optimum, "{c} must be optimal");
        } else {
            assert!(
                found >= optimum,
                "{c} found {found} below the optimum {optimum}"
            );
        }
    }
}

#[test]
fn sussman_anomaly() {
    every_config_solves(BLOCKS, SUSSMAN, 6, false);
}

#[test]
fn action_costs_the_cheapest_route_is_not_the_shortest() {
    every_config_solves(TRAVEL, TRAVEL_PROBLEM, 7, false);
    let outcome = solve(TRAVEL, TRAVEL_PROBLEM, "astar(lmcut())", &Limits::default());
    let Outcome::Solved { plan, .. } = outcome else {
        panic!("{outcome:?}")
    };
    assert_eq!(
        plan.to_sas_plan(),
        "(drive s a)\n(drive a b)\n(drive b g)\n; cost = 7 (general cost)\n"
    );
}

#[test]
fn gripper_with_two_balls() {
    every_config_solves(GRIPPER, GRIPPER_PROBLEM, 5, false);
}

#[test]
fn conditional_effects_and_negative_preconditions() {
    every_config_solves(LIGHTS, LIGHTS_PROBLEM, 1, true);
    let err = planners::solve_text(
        planners::PddlText {
            domain: LIGHTS,
            domain_file: "d",
            problem: LIGHTS_PROBLEM,
            problem_file: "p",
        },
        &config("astar(lmcut())"),
        &Limits::default(),
    )
    .expect_err("lmcut does not support conditional effects");
    assert!(matches!(err, PlanError::Config(_)), "{err:?}");
    assert_eq!(
        err.to_string(),
        "heuristic lmcut() does not support conditional effects"
    );
}

#[test]
fn dead_ends_are_pruned_and_counted_as_fast_downward_counts_them() {
    every_config_solves(FUEL_LEVELS, DEAD_ENDS, 3, false);
    // Fast Downward's statistics for these configurations on the same PDDL
    // (expanded, evaluated, generated, dead ends). Blind search and goal
    // count see one state fewer than Fast Downward: our grounder's
    // fact-level relevance pruning drops a little more than its
    // variable-level one.
    let expected: [(&str, [u64; 4]); 4] = [
        ("astar(hmax())", [4, 7, 6, 2]),
        ("astar(lmcut())", [4, 7, 6, 2]),
        ("eager_greedy([ff()])", [4, 7, 6, 2]),
        ("lazy_greedy([ff()], preferred=[ff()])", [3, 5, 6, 1]),
    ];
    for (c, counts) in expected {
        let outcome = solve(FUEL_LEVELS, DEAD_ENDS, c, &Limits::default());
        let s = outcome.stats();
        assert_eq!(
            [s.expanded, s.evaluated, s.generated, s.dead_ends],
            counts,
            "{c}"
        );
    }
}

#[test]
fn unreachable_goal_atoms_are_named_before_search() {
    for &c in CONFIGS {
        let outcome = solve(ROADS, NO_ROAD, c, &Limits::default());
        let Outcome::Unsolvable { reason, stats } = outcome else {
            panic!("{c}: {outcome:?}")
        };
        assert_eq!(
            reason,
            Unsolvability::GoalUnreachable {
                atoms: vec!["(at g)".into(), "(at h)".into()]
            },
            "{c}"
        );
        assert_eq!(stats.expanded, 0, "no search runs");
        assert!(stats.facts.is_some() && stats.operators.is_some());
    }
}

#[test]
fn exhausted_search_proves_unsolvability() {
    for &c in CONFIGS {
        let outcome = solve(FUEL, FUEL_PROBLEM, c, &Limits::default());
        assert!(
            matches!(
                outcome,
                Outcome::Unsolvable {
                    reason: Unsolvability::SearchExhausted,
                    ..
                }
            ),
            "{c}: {outcome:?}"
        );
    }
}

#[test]
fn solve_the_planner_trait_and_solve_text_agree() {
    let (d, p) = planners::pddl::parse_task(planners::PddlText {
        domain: BLOCKS,
        domain_file: "d",
        problem: SUSSMAN,
        problem_file: "p",
    })
    .unwrap();
    let c = config("astar(lmcut())");
    let limits = Limits::default();
    let a = planners::solve(&d, &p, &c, &limits).unwrap();
    let b = NativePlanner
        .solve(
            PlanningInput {
                domain: &d,
                problem: &p,
            },
            &c,
            &limits,
        )
        .unwrap();
    let t = planners::solve_text(
        planners::PddlText {
            domain: BLOCKS,
            domain_file: "d",
            problem: SUSSMAN,
            problem_file: "p",
        },
        &c,
        &limits,
    )
    .unwrap();
    assert_eq!(NativePlanner.name(), "native");
    for o in [&a, &b, &t] {
        assert_eq!(o.plan(), a.plan());
        assert_eq!(o.stats().expanded, a.stats().expanded);
        // Fast Downward's LM-cut value on this task is 5 too.
        assert_eq!(o.stats().initial_h, Some(5));
    }
}

#[test]
fn pddl_errors_are_errors_with_a_location() {
    let err = planners::solve_text(planners::PddlText { domain: BLOCKS, domain_file: "domain.pddl", problem: "(define (problem p) (:domain blocks) (:objects a) (:init (ontable a) (clear a) (handempty)) (:goal (on a)))", problem_file: "problem.pddl" }, &config("astar(blind())"), &Limits::default())
    .expect_err("arity error");
    let PlanError::Pddl(d) = err else {
        panic!("{err:?}")
    };
    assert_eq!(d.file, "problem.pddl");
}

#[test]
fn a_configuration_without_heuristics_is_an_error() {
    let mut c = config("eager_greedy([ff()])");
    c.heuristics.clear();
    let err = planners::solve_text(
        planners::PddlText {
            domain: BLOCKS,
            domain_file: "d",
            problem: SUSSMAN,
            problem_file: "p",
        },
        &c,
        &Limits::default(),
    )
    .expect_err("no heuristic");
    assert!(matches!(err, PlanError::Config(_)), "{err:?}");
}
