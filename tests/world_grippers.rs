//! Two-gripper arms (`grippers = 2`, `small = true`) end to end: the
//! simulation's refusals, plan steps of `domains/grippers.pddl` and their
//! refusals, planning and replay with the native planner, the PDDL round
//! trip, import refusals, and a property test that the simulation and
//! `domains/grippers.pddl` agree.

mod world_support;
use planners::{Limits, NativePlanner, Plan, PlanStep, SearchConfig};
use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use workshop::execution::executor::{plan_steps, resolve, to_plan_step_in};
use workshop::pddl::export::{grippers_domain, problem, problem_text};
use workshop::pddl::import::import_text;
use workshop::planning::plan;
use workshop::scenario::generate::{generate, GenParams};
use workshop::scenario::Scenario;
use workshop::world::{ActionError, ArmId, BlockId, Hand, Operation, World, ZoneId};
use workshop::world::{Gripper, Spot};
use world_support::random_op;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// t1: [a] [b] [c]   t2: -   arm1 (two grippers) reaches both; a and b are
/// small, c is not; arm2 has one gripper.
const SMALL: &str = r#"
name = "grippers-small"
[[zones]]
name = "t1"
stacks = [["a"], ["b"], ["c"]]
[[zones]]
name = "t2"
[[arms]]
name = "arm1"
grippers = 2
[[arms]]
name = "arm2"
[[blocks]]
name = "a"
small = true
[[blocks]]
name = "b"
small = true
[[blocks]]
name = "c"
[goal]
relations = ["a on t2", "b on a", "c on t2"]
"#;

const A1: ArmId = ArmId(0);
const A2: ArmId = ArmId(1);
const A: BlockId = BlockId(0);
const B: BlockId = BlockId(1);
const C: BlockId = BlockId(2);
const T1: ZoneId = ZoneId(0);
const T2: ZoneId = ZoneId(1);

fn small() -> Scenario {
    Scenario::from_toml(SMALL).unwrap()
}

fn pick(arm: ArmId, block: BlockId) -> Operation {
    Operation::PickUp {
        arm,
        block,
        zone: T1,
    }
}

fn steps(texts: &[&str]) -> Plan {
    Plan {
        steps: texts
            .iter()
            .map(|t| {
                let mut words = t.split_whitespace().map(str::to_string);
                PlanStep {
                    action: words.next().unwrap(),
                    args: words.collect(),
                }
            })
            .collect(),
        cost: texts.len() as u64,
        general_cost: true,
    }
}

#[test]
fn small_blocks_fill_left_then_right_and_a_full_hand_refuses() {
    let s = small();
    let mut w = s.world.clone();
    assert_eq!(w.hand_for(&pick(A1, A)), Hand::One(Gripper::Left));
    let e = w.apply(&pick(A1, A)).unwrap();
    assert_eq!(e.to, Spot::Gripper(A1));
    assert_eq!(w.hand_for(&pick(A1, B)), Hand::One(Gripper::Right));
    let e = w.apply(&pick(A1, B)).unwrap();
    assert_eq!(e.to, Spot::RightGripper(A1));
    assert_eq!(w.grippers(A1), Some([Some(A), Some(B)]));
    assert_eq!(w.held_all(A1), vec![A, B]);
    // c is not small: both grippers would be needed.
    let before = w.clone();
    let err = w.apply(&pick(A1, C)).unwrap_err();
    assert_eq!(
        err.to_string(),
        "c is not small and needs both grippers of arm1, which holds a and b"
    );
    assert_eq!(w, before);
    // Putting a down frees the left gripper; the right one still holds b.
    let put = Operation::PutDown {
        arm: A1,
        block: A,
        zone: T2,
    };
    assert_eq!(w.hand_for(&put), Hand::One(Gripper::Left));
    w.apply(&put).unwrap();
    assert_eq!(w.grippers(A1), Some([None, Some(B)]));
    // Both the right gripper's block and new grasps are on offer.
    let offered = w.applicable();
    assert!(offered.contains(&Operation::PutDown {
        arm: A1,
        block: B,
        zone: T1
    }));
    // c needs both grippers, and the right one holds b.
    assert!(!offered.contains(&pick(A1, C)));
    assert!(offered.contains(&Operation::PickUp {
        arm: A1,
        block: A,
        zone: T2
    }));
    let err = w.apply(&pick(A1, C)).unwrap_err();
    assert_eq!(
        err,
        ActionError::NeedsBothGrippers {
            block: "c".into(),
            arm: "arm1".into(),
            busy: Gripper::Right,
            holding: "b".into(),
        }
    );
    assert_eq!(
        err.precondition(workshop::world::ActionKind::PickUp),
        Some("(free-right arm1)".into())
    );
    // The next small block goes into the free left gripper.
    w.apply(&Operation::PickUp {
        arm: A1,
        block: A,
        zone: T2,
    })
    .unwrap();
    assert_eq!(w.grippers(A1), Some([Some(A), Some(B)]));
    w.check_invariants().unwrap();
}

#[test]
fn a_block_that_is_not_small_takes_the_whole_hand() {
    let s = small();
    let mut w = s.world.clone();
    assert_eq!(w.hand_for(&pick(A1, C)), Hand::Both);
    w.apply(&pick(A1, C)).unwrap();
    assert_eq!(w.grippers(A1), Some([Some(C), Some(C)]));
    let before = w.clone();
    let err = w.apply(&pick(A1, A)).unwrap_err();
    assert_eq!(
        err.to_string(),
        "arm1 has no free gripper: it holds c in both grippers"
    );
    assert_eq!(w, before);
    // A one-gripper arm holds any block, small or not, in its one gripper.
    w.apply(&pick(A2, A)).unwrap();
    assert_eq!(w.held(A2), Some(A));
    assert_eq!(w.grippers(A2), None);
    assert_eq!(
        w.to_string(),
        "t1: [b]\nt2: -\narm1: left c, right c\narm2: holding a\n"
    );
}

#[test]
fn plan_steps_name_the_gripper_and_wrong_forms_are_refused() {
    let s = small();
    let ops = [pick(A1, A), pick(A1, B), pick(A2, C)];
    let texts: Vec<String> = plan_steps(&s.world, &ops)
        .iter()
        .map(|p| p.to_string())
        .collect();
    assert_eq!(
        texts,
        [
            "(pick-up-left arm1 a t1)",
            "(pick-up-right arm1 b t1)",
            "(pick-up arm2 c t1)"
        ]
    );
    let refused = |lines: &[&str]| resolve(&s.world, &steps(lines)).unwrap_err().to_string();
    assert_eq!(
        refused(&["pick-up arm1 a t1"]),
        "step 1 (pick-up arm1 a t1): arm1 has two grippers; use `pick-up-left`"
    );
    assert_eq!(
        refused(&["pick-up-left arm2 a t1"]),
        "step 1 (pick-up-left arm2 a t1): arm2 has one gripper; use `pick-up`"
    );
    assert_eq!(
        refused(&["pick-up-right arm1 a t1"]),
        "step 1 (pick-up-right arm1 a t1): arm1 takes the small a into its left gripper, which is free; use `pick-up-left`"
    );
    assert_eq!(
        refused(&["pick-up-left arm1 c t1"]),
        "step 1 (pick-up-left arm1 c t1): arm1 needs both grippers for c, which is not small; use `pick-up-both`"
    );
    assert_eq!(
        refused(&["pick-up-left arm1 a t1", "put-down-right arm1 a t2"]),
        "step 2 (put-down-right arm1 a t2): arm1 holds a in its left gripper; use `put-down-left`"
    );
    assert_eq!(
        refused(&["put-down-left arm1 a t2"]),
        "step 1 (put-down-left arm1 a t2): precondition (in-left arm1 a) is false: arm1 is not holding a (its gripper is empty)"
    );
    let ok = resolve(
        &s.world,
        &steps(&[
            "pick-up-left arm1 a t1",
            "pick-up-right arm1 b t1",
            "put-down-left arm1 a t2",
            "stack-right arm1 b a t2",
        ]),
    )
    .unwrap();
    assert_eq!(ok.len(), 4);
}

#[test]
fn planned_two_gripper_scenarios_are_valid_in_the_grippers_domain() {
    let config = SearchConfig::parse("astar(lmcut())").unwrap();
    let file = Scenario::load(format!("{ROOT}/scenarios/two-grippers.toml")).unwrap();
    // small: a and b move once each (4), c once (2); the scenario file's
    // header derives 6.
    for (s, cost) in [(small(), 6), (file, 6)] {
        let planned = plan(
            &s.world,
            &s.goal,
            &s.name,
            &NativePlanner,
            &config,
            &Limits::default(),
        )
        .unwrap();
        let sol = planned.solution.unwrap();
        assert_eq!(sol.plan.cost, cost, "{}", s.name);
        assert!(s.goal.holds(&sol.final_world));
        let verdict = planners::validate(grippers_domain(), &planned.problem, &sol.plan);
        assert_eq!(
            verdict,
            planners::Validation::Valid {
                length: cost as usize,
                cost
            }
        );
        // Replayed step by step through the simulation's rules.
        let ops = resolve(&s.world, &sol.plan).unwrap();
        let mut w = s.world.clone();
        for op in &ops {
            w.apply(op).unwrap();
        }
        assert!(w.same_arrangement(&sol.final_world));
        // The schedule replayed with each time step in reverse order: the
        // two-gripper arm's steps keep their order, so each lands in the
        // gripper its plan step names.
        let ex = sol.executor(&s.world);
        let mut w = s.world.clone();
        for t in &sol.schedule.time_steps {
            for &i in t.iter().rev() {
                ex.apply_index(&mut w, i).unwrap();
            }
        }
        assert!(w.same_arrangement(&sol.final_world));
    }
}

#[test]
fn reassignment_leaves_a_two_gripper_arm_its_moves() {
    // arm1 takes a and b together, then places b before a: its grasps and
    // places do not pair up in order, and arm2 (which reaches everything)
    // gets none of them.
    let s = small();
    let ops = resolve(
        &s.world,
        &steps(&[
            "pick-up-left arm1 a t1",
            "pick-up-right arm1 b t1",
            "put-down-right arm1 b t2",
            "put-down-left arm1 a t2",
        ]),
    )
    .unwrap();
    assert_eq!(
        workshop::execution::schedule::reassign_arms(s.workspace(), &ops),
        ops
    );
}

#[test]
fn the_same_task_with_one_gripper_costs_ten() {
    let text = std::fs::read_to_string(format!("{ROOT}/scenarios/two-grippers.toml")).unwrap();
    assert!(text.contains("\ngrippers = 2\n"));
    let s = Scenario::from_toml(&text.replace("\ngrippers = 2\n", "\n")).unwrap();
    let config = SearchConfig::parse("astar(lmcut())").unwrap();
    let planned = plan(
        &s.world,
        &s.goal,
        &s.name,
        &NativePlanner,
        &config,
        &Limits::default(),
    )
    .unwrap();
    assert_eq!(planned.solution.unwrap().plan.cost, 10);
}

/// The small workshop with arm1 holding a (left) and b (right), and with
/// arm1 holding c in both grippers.
fn held_states() -> Vec<World> {
    let s = small();
    let mut two = s.world.clone();
    two.apply(&pick(A1, A)).unwrap();
    two.apply(&pick(A1, B)).unwrap();
    let mut right_only = two.clone();
    right_only
        .apply(&Operation::PutDown {
            arm: A1,
            block: A,
            zone: T2,
        })
        .unwrap();
    let mut whole = s.world.clone();
    whole.apply(&pick(A1, C)).unwrap();
    vec![s.world.clone(), two, right_only, whole]
}

#[test]
fn two_gripper_problems_round_trip_byte_for_byte() {
    let s = small();
    for w in held_states() {
        let text = problem_text(&w, &s.goal, &s.name);
        assert!(text.starts_with(
            "; Generated by armplan from the simulation state; domain: domains/grippers.pddl (robot-arm-workshop-grippers).\n"
        ));
        let back = import_text(&text, "extracted.pddl").unwrap();
        assert!(back.world.same_arrangement(&w), "{text}");
        assert_eq!(problem_text(&back.world, &back.goal, &back.name), text);
        // Through the scenario file too.
        let toml = Scenario::from_toml(&back.to_toml()).unwrap();
        assert_eq!(toml.world, back.world);
    }
    let file = Scenario::load(format!("{ROOT}/scenarios/two-grippers.toml")).unwrap();
    let text = problem_text(&file.world, &file.goal, &file.name);
    let back = import_text(&text, "extracted.pddl").unwrap();
    assert_eq!(problem_text(&back.world, &back.goal, &back.name), text);
}

#[test]
fn two_gripper_problems_that_are_no_state_are_refused() {
    let s = small();
    let w = &held_states()[1];
    let text = problem_text(w, &s.goal, &s.name);
    let err = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        import_text(&text.replace(from, to), "p.pddl")
            .unwrap_err()
            .to_string()
    };
    assert_eq!(
        err("(busy-left arm1)", ""),
        "(busy-left arm1) must hold exactly when the left gripper of arm1 holds a block"
    );
    assert_eq!(
        err("(in-right arm1 b)", ""),
        "the right gripper of arm1 is neither free ((free-right arm1) is missing) nor holding a block"
    );
    assert_eq!(
        err("(in-right arm1 b)", "(in-right arm1 b) (free-right arm1)"),
        "the right gripper of arm1 is both free and holding b"
    );
    assert_eq!(
        err("(small b)", ""),
        "b is not small but in one gripper of arm1; it needs both (in-left and in-right)"
    );
    assert_eq!(
        err("(in-right arm1 b)", "(in-right arm1 b) (arm-empty arm1)"),
        "arm1 has both the one-gripper facts (arm-empty, holding) and the two-gripper facts (free-left, in-left...); give one kind"
    );
}

#[test]
fn goals_about_a_two_gripper_hand_are_refused_with_a_reason() {
    let text = SMALL.replace(
        r#"relations = ["a on t2", "b on a", "c on t2"]"#,
        r#"relations = ["arm1 empty"]"#,
    );
    let s = Scenario::from_toml(&text).unwrap();
    assert_eq!(
        s.goal.validate(&s.world).unwrap_err().to_string(),
        "goal relation `arm1 empty`: arm1 has two grippers, and goals do not say what a two-gripper arm holds (which gripper ends up with a small block is the plan's choice); state where the blocks stand instead"
    );
    // A one-gripper arm's hand is still a goal.
    let text = SMALL.replace(
        r#"relations = ["a on t2", "b on a", "c on t2"]"#,
        r#"relations = ["arm2 holds a"]"#,
    );
    let s = Scenario::from_toml(&text).unwrap();
    s.goal.validate(&s.world).unwrap();
}

/// `s` with two grippers on the arms `two` marks (arm 0 always) and
/// `small = true` on the blocks `small` marks.
fn with_grippers(s: &Scenario, two: &[bool], small: &[bool]) -> World {
    let ws = s.workspace();
    let arms = ws
        .arms()
        .iter()
        .map(|a| {
            let mut a = a.clone();
            a.grippers = if a.id.index() == 0 || two[a.id.index()] {
                2
            } else {
                1
            };
            a
        })
        .collect();
    let blocks = ws
        .blocks()
        .iter()
        .map(|b| {
            let mut b = b.clone();
            b.small = small[b.id.index()];
            b
        })
        .collect();
    let ws = std::sync::Arc::new(
        workshop::world::Workspace::new(ws.zones().to_vec(), arms, blocks).unwrap(),
    );
    World::new(
        ws,
        s.world.all_stacks().to_vec(),
        vec![None; s.workspace().arms().len()],
    )
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// domains/grippers.pddl and the simulation are the same rules: after a
    /// random walk of applicable operations on a workshop with two-gripper
    /// arms and small blocks, a random operation is accepted by the
    /// simulation exactly when the validator applies its step (written with
    /// the gripper the state gives it), and a refused operation leaves the
    /// world unchanged.
    #[test]
    fn the_simulation_and_the_grippers_domain_agree(
        blocks in 1usize..8,
        arms in 1usize..3,
        zones in 1usize..5,
        seed in any::<u64>(),
        two in proptest::collection::vec(any::<bool>(), 3),
        small in proptest::collection::vec(any::<bool>(), 8),
        len in 0usize..14,
    ) {
        let s = generate(&GenParams { blocks, arms, zones, seed }).unwrap();
        let start = with_grippers(&s, &two, &small);
        let mut rng = StdRng::seed_from_u64(seed);
        let mut w = start.clone();
        let mut walk = Vec::new();
        for _ in 0..len {
            let ops = w.applicable();
            let Some(op) = ops.choose(&mut rng) else { break };
            w.apply(op).unwrap();
            w.check_invariants().unwrap();
            walk.push(*op);
        }
        // The walk itself is a valid plan of the grippers domain.
        let problem = problem(&start, &s.goal, &s.name);
        let walk_plan = Plan { cost: 0, steps: plan_steps(&start, &walk), general_cost: true };
        let verdict = planners::validate(grippers_domain(), &problem, &walk_plan);
        let walk_valid = matches!(
            verdict,
            planners::Validation::Valid { .. } | planners::Validation::GoalNotReached { .. }
        );
        prop_assert!(walk_valid, "{:?}", verdict);
        for _ in 0..8 {
            let op = random_op(&w, &mut rng);
            let mut steps = plan_steps(&start, &walk);
            steps.push(to_plan_step_in(&w, &op));
            let plan = Plan { cost: 0, steps, general_cost: true };
            let verdict = planners::validate(grippers_domain(), &problem, &plan);
            let refused_by_pddl = match &verdict {
                planners::Validation::StepFailed(f) => {
                    prop_assert_eq!(f.index, walk.len() + 1, "{:?}", verdict);
                    true
                }
                _ => false,
            };
            let before = w.clone();
            let sim = w.clone().apply(&op);
            prop_assert_eq!(sim.is_err(), refused_by_pddl, "{:?}: simulation {:?}, validator {:?}", op, sim, verdict);
            prop_assert_eq!(&w, &before);
        }
    }
}
