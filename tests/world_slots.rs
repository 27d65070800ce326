//! Table slots (`slots = N` on a zone) end to end: the simulation's refusal,
//! plan steps of `domains/slots.pddl`, the schedule's order, import
//! refusals, the PDDL round trip, and the two slot encodings of
//! `tests/data/slot_encodings/`.

mod world_support;
use planners::{Limits, NativePlanner, Outcome, Plan, PlanStep, SearchConfig};
use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use workshop::execution::executor::{plan_steps, resolve, to_plan_step_in};
use workshop::execution::plan_file::read_plan;
use workshop::execution::schedule::{PartialOrder, Schedule};
use workshop::pddl::export::{problem, problem_text, slots_domain};
use workshop::pddl::import::import_text;
use workshop::planning::plan;
use workshop::scenario::generate::{generate, GenParams};
use workshop::scenario::Scenario;
use workshop::world::{ActionError, ArmId, BlockId, Operation, Workspace, World, ZoneId};
use world_support::random_op;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// t1 (1 slot): [a]   t2 (unlimited): [b]   t3 (2 slots): -
/// Two arms reaching everything.
const SMALL: &str = r#"
name = "slots-small"
[[zones]]
name = "t1"
slots = 1
stacks = [["a"]]
[[zones]]
name = "t2"
stacks = [["b"]]
[[zones]]
name = "t3"
slots = 2
[[arms]]
name = "arm1"
[[arms]]
name = "arm2"
[[blocks]]
name = "a"
[[blocks]]
name = "b"
[goal]
relations = ["b on t1", "a on t3"]
"#;

const A1: ArmId = ArmId(0);
const A2: ArmId = ArmId(1);
const A: BlockId = BlockId(0);
const B: BlockId = BlockId(1);
const T1: ZoneId = ZoneId(0);
const T2: ZoneId = ZoneId(1);
const T3: ZoneId = ZoneId(2);

fn small() -> Scenario {
    Scenario::from_toml(SMALL).unwrap()
}

fn step(text: &str) -> PlanStep {
    let mut words = text.split_whitespace().map(str::to_string);
    PlanStep {
        action: words.next().unwrap(),
        args: words.collect(),
    }
}

fn steps(texts: &[&str]) -> Plan {
    Plan {
        steps: texts.iter().map(|t| step(t)).collect(),
        cost: texts.len() as u64,
        general_cost: true,
    }
}

#[test]
fn a_full_zone_refuses_a_put_down_and_nothing_changes() {
    let s = small();
    let mut w = s.world.clone();
    w.apply(&Operation::PickUp {
        arm: A1,
        block: B,
        zone: T2,
    })
    .unwrap();
    let before = w.clone();
    let put = Operation::PutDown {
        arm: A1,
        block: B,
        zone: T1,
    };
    let err = w.apply(&put).unwrap_err();
    assert_eq!(
        err,
        ActionError::NoFreeSlot {
            zone: "t1".into(),
            slots: 1
        }
    );
    assert_eq!(err.to_string(), "t1 has no free slot: its 1 slot is taken");
    assert_eq!(
        err.precondition(put.kind()).as_deref(),
        Some("(free-slots t1 count1)")
    );
    assert_eq!(w, before);
    // Stacking onto the tower of a full zone takes no slot.
    w.apply(&Operation::Stack {
        arm: A1,
        top: B,
        bottom: A,
        zone: T1,
    })
    .unwrap();
    assert_eq!(w.free_slots(T1), Some(0));
    assert_eq!(w.free_slots(T3), Some(2));
    assert_eq!(w.free_slots(T2), None);
}

#[test]
fn slotted_plan_steps_name_the_counts_and_wrong_forms_are_refused() {
    let s = small();
    let ops = [
        Operation::PickUp {
            arm: A1,
            block: A,
            zone: T1,
        },
        Operation::PutDown {
            arm: A1,
            block: A,
            zone: T3,
        },
        Operation::PickUp {
            arm: A1,
            block: B,
            zone: T2,
        },
    ];
    let texts: Vec<String> = plan_steps(&s.world, &ops)
        .iter()
        .map(|p| p.to_string())
        .collect();
    assert_eq!(
        texts,
        [
            "(pick-up-slotted arm1 a t1 count0 count1)",
            "(put-down-slotted arm1 a t3 count2 count1)",
            "(pick-up arm1 b t2)",
        ]
    );
    // The same steps read back as the same operations.
    let plan = steps(&[
        "pick-up-slotted arm1 a t1 count0 count1",
        "put-down-slotted arm1 a t3 count2 count1",
        "pick-up arm1 b t2",
    ]);
    assert_eq!(resolve(&s.world, &plan).unwrap(), ops);
    let err = |texts: &[&str]| resolve(&s.world, &steps(texts)).unwrap_err().to_string();
    assert_eq!(
        err(&["pick-up arm1 a t1"]),
        "step 1 (pick-up arm1 a t1): t1 has slots; use `pick-up-slotted`"
    );
    assert_eq!(
        err(&["pick-up-slotted arm1 b t2 count0 count1"]),
        "step 1 (pick-up-slotted arm1 b t2 count0 count1): t2 has no slots; use `pick-up`"
    );
    assert_eq!(
        err(&["pick-up-slotted arm1 a t1 count1 count2"]),
        "step 1 (pick-up-slotted arm1 a t1 count1 count2): t1 has 0 free slots, so this step's counts must be count0 count1"
    );
    assert_eq!(
        err(&[
            "pick-up arm1 b t2",
            "put-down-slotted arm1 b t1 count1 count0"
        ]),
        "step 2 (put-down-slotted arm1 b t1 count1 count0): precondition (free-slots t1 count1) is false: t1 has no free slot: its 1 slot is taken"
    );
    assert_eq!(
        err(&["pick-up-slotted arm1 a t1 count0 count7"]),
        "step 1 (pick-up-slotted arm1 a t1 count0 count7): there is no count named `count7`"
    );
    // A plan file in the slotted form parses against the slots domain.
    let read = read_plan(
        "(pick-up-slotted arm1 a t1 count0 count1)\n; cost = 1 (general cost)\n",
        "sas_plan",
        &s.world,
    )
    .unwrap();
    assert_eq!(read.steps[0].action, "pick-up-slotted");
}

#[test]
fn table_actions_of_one_slotted_zone_keep_their_order() {
    // arm1 takes a off t1 (freeing its one slot), then arm2 puts b there:
    // the put-down needs the freed slot. In an unlimited zone the two would
    // be independent.
    let s = small();
    let ops = [
        Operation::PickUp {
            arm: A1,
            block: A,
            zone: T1,
        },
        Operation::PickUp {
            arm: A2,
            block: B,
            zone: T2,
        },
        Operation::PutDown {
            arm: A2,
            block: B,
            zone: T1,
        },
        Operation::PutDown {
            arm: A1,
            block: A,
            zone: T3,
        },
    ];
    let ws = s.workspace();
    let order = PartialOrder::in_workspace(ws, &ops);
    assert_eq!(order.predecessors(2), vec![0, 1]);
    assert!(!PartialOrder::new(&ops).precedes(0, 2));
    let (_, schedule) = Schedule::of_in(ws, &ops);
    assert!(schedule.time_of[0] < schedule.time_of[2]);
}

#[test]
fn planned_slot_scenarios_are_valid_in_the_slots_domain_and_replay() {
    let s = small();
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
    let sol = planned.solution.unwrap();
    // a to t3 (2 actions), b to t1 (2 actions): t1's slot is freed first.
    assert_eq!(sol.plan.cost, 4);
    assert!(s.goal.holds(&sol.final_world));
    let verdict = planners::validate(slots_domain(), &planned.problem, &sol.plan);
    assert_eq!(verdict, planners::Validation::Valid { length: 4, cost: 4 });
    // The schedule replayed with each time step in reverse order.
    let ex = sol.executor(&s.world);
    let mut w = s.world.clone();
    for t in &sol.schedule.time_steps {
        for &i in t.iter().rev() {
            ex.apply_index(&mut w, i).unwrap();
        }
    }
    assert!(w.same_arrangement(&sol.final_world));
}

#[test]
fn slotted_problems_round_trip_byte_for_byte() {
    for s in [
        small(),
        Scenario::load(format!("{ROOT}/scenarios/tower-of-hanoi.toml")).unwrap(),
    ] {
        let text = problem_text(&s.world, &s.goal, &s.name);
        assert!(text.starts_with(
            "; Generated by armplan from the simulation state; domain: domains/slots.pddl (robot-arm-workshop-slots).\n"
        ));
        let back = import_text(&text, "extracted.pddl").unwrap();
        assert_eq!(back.workspace().zones(), s.workspace().zones());
        assert_eq!(problem_text(&back.world, &back.goal, &back.name), text);
        // Through the scenario file too (goal relations may change order).
        let toml = Scenario::from_toml(&back.to_toml()).unwrap();
        assert_eq!(toml.world, back.world);
        assert_eq!(toml.goal.normalized(), back.goal.normalized());
    }
}

#[test]
fn slotted_problems_that_are_no_state_are_refused() {
    let s = small();
    let text = problem_text(&s.world, &s.goal, &s.name);
    let err = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        import_text(&text.replace(from, to), "p.pddl")
            .unwrap_err()
            .to_string()
    };
    assert_eq!(
        err("(unlimited t2)", ""),
        "t2 has neither (unlimited t2) nor (free-slots t2 N)"
    );
    assert_eq!(
        err("(unlimited t2)", "(unlimited t2) (free-slots t2 count0)"),
        "t2 is both (unlimited t2) and has free slots; give one"
    );
    assert_eq!(
        err("(next count1 count2)", ""),
        "(next count1 count2) is missing; the counts must be linked up to count2"
    );
    assert_eq!(
        err("(next count1 count2)", "(next count1 count0)"),
        "(next count1 count0): `next` must link each count to the one after it (count1 to count2)"
    );
    assert_eq!(
        err(
            "(free-slots t3 count2)",
            "(free-slots t3 count2) (free-slots t3 count1)"
        ),
        "(free-slots t3 count1): t3 already has 2 free slots"
    );
}

/// Optimal cost and blind-search expansions of a problem.
fn blind(
    domain: &planners::pddl::ast::Domain,
    problem: &planners::pddl::ast::Problem,
) -> (u64, u64) {
    let config = SearchConfig::parse("astar(blind())").unwrap();
    match planners::solve(domain, problem, &config, &Limits::default()).unwrap() {
        Outcome::Solved { plan, stats, .. } => (plan.cost, stats.expanded),
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_free_slot_count_never_expands_more_than_slot_objects() {
    let dir = format!("{ROOT}/tests/data/slot_encodings");
    let objects_domain = std::fs::read_to_string(format!("{dir}/slot-objects.pddl")).unwrap();
    let objects_domain =
        planners::pddl::parse_domain(&objects_domain, "slot-objects.pddl").unwrap();
    let mut rows = Vec::new();
    for (scenario, objects) in [
        (
            format!("{ROOT}/scenarios/tower-of-hanoi.toml"),
            "tower-of-hanoi-objects.pddl",
        ),
        (
            format!("{dir}/hanoi-two-slots.toml"),
            "hanoi-two-slots-objects.pddl",
        ),
    ] {
        let s = Scenario::load(&scenario).unwrap();
        let counts = blind(slots_domain(), &problem(&s.world, &s.goal, &s.name));
        let text = std::fs::read_to_string(format!("{dir}/{objects}")).unwrap();
        let p = planners::pddl::parse_problem(&text, objects).unwrap();
        planners::pddl::check_problem(&objects_domain, &p, &text, objects).unwrap();
        let slots = blind(&objects_domain, &p);
        assert_eq!(counts.0, slots.0, "{scenario}: optimal costs");
        assert!(counts.1 <= slots.1, "{scenario}: {counts:?} {slots:?}");
        rows.push((counts, slots));
    }
    // One slot per zone: nothing interchangeable, the same states; two
    // slots per zone: the slot objects multiply them.
    assert_eq!(rows[0].0 .0, 30);
    assert_eq!(rows[0].0 .1, rows[0].1 .1);
    assert!(rows[1].0 .1 < rows[1].1 .1, "{rows:?}");
}

/// `s` with slots on its zones: zone `i` gets `extra[i]` more slots than
/// it has towers, or none when `extra[i]` is `None`.
fn with_slots(s: &Scenario, extra: &[Option<u32>]) -> World {
    let ws = s.workspace();
    let zones = ws
        .zones()
        .iter()
        .map(|z| {
            let mut z = z.clone();
            z.slots = extra[z.id.index()].map(|e| e + s.world.stacks(z.id).len() as u32);
            // A zone without towers and no extra slot still needs one.
            z.slots = z.slots.map(|n| n.max(1));
            z
        })
        .collect();
    let ws = std::sync::Arc::new(
        Workspace::new(zones, ws.arms().to_vec(), ws.blocks().to_vec()).unwrap(),
    );
    let held = ws.arms().iter().map(|a| s.world.held(a.id)).collect();
    World::new(ws, s.world.all_stacks().to_vec(), held).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// domains/slots.pddl and the simulation are the same rules on slotted
    /// workshops: after a random walk of applicable operations, a random
    /// operation is accepted by the simulation exactly when the validator
    /// applies its step, and a refusal names one of the validator's false
    /// preconditions; every state of the walk keeps the slot invariant.
    #[test]
    fn the_simulation_and_the_slots_domain_agree(
        blocks in 1usize..8,
        arms in 1usize..3,
        zones in 1usize..5,
        seed in any::<u64>(),
        extra in proptest::collection::vec(proptest::option::of(0u32..2), 5),
        len in 0usize..14,
    ) {
        let s = generate(&GenParams { blocks, arms, zones, seed }).unwrap();
        let mut extra = extra;
        // At least one slotted zone, so that the slots domain is used.
        extra[0] = Some(extra[0].unwrap_or(0));
        let start = with_slots(&s, &extra);
        let ws = start.workspace();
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
        let problem = problem(&start, &s.goal, &s.name);
        for _ in 0..8 {
            let op = random_op(&w, &mut rng);
            let mut plan_ops = walk.clone();
            let mut steps = plan_steps(&start, &plan_ops);
            steps.push(to_plan_step_in(&w, &op));
            plan_ops.push(op);
            let plan = Plan { cost: 0, steps, general_cost: true };
            let verdict = planners::validate(slots_domain(), &problem, &plan);
            let refused_by_pddl = match &verdict {
                planners::Validation::StepFailed(f) => {
                    prop_assert_eq!(f.index, walk.len() + 1, "{:?}", verdict);
                    match &f.reason {
                        planners::FailureReason::PreconditionFalse { unsatisfied } => Some(unsatisfied.clone()),
                        other => panic!("{other:?}"),
                    }
                }
                _ => None,
            };
            let before = w.clone();
            match (w.clone().apply(&op), refused_by_pddl) {
                (Ok(_), None) => {}
                (Err(e), Some(false_pres)) => {
                    let named = e.precondition(op.kind()).unwrap();
                    prop_assert!(false_pres.contains(&named), "{} not in {:?} ({})", named, false_pres, e);
                }
                (sim, pddl) => panic!("disagreement on {op:?} in {ws:?}: simulation {sim:?}, validator {pddl:?}"),
            }
            prop_assert_eq!(&w, &before);
        }
    }
}
