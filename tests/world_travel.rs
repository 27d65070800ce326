//! Travelling arms (`travel = true`) end to end: the simulation's refusals
//! with their words and PDDL atoms, plan steps of `domains/travel.pddl`
//! (`move`, `move-on-rail`) and their refusals, plan files with moves, the
//! PDDL round trip, import refusals, schedules that give a move its time
//! step and refuse arms of a rail that cross, the travel scenarios'
//! optima (the one-gripper variant of `travel-two-grippers` with both
//! backends), and the makespan objective with travel.

use planners::{Limits, NativePlanner, Plan, PlanStep, Planner, SearchConfig};
use workshop::execution::executor::{plan_steps, resolve, to_operation, to_plan_step};
use workshop::execution::schedule::{rail_positions, Schedule};
use workshop::pddl::export::{problem_text, travel_domain};
use workshop::pddl::import::import_text;
use workshop::planning::plan;
use workshop::scenario::Scenario;
use workshop::world::{ActionError, ArmId, BlockId, Operation, ZoneId};

#[path = "../planners/tests/skip/mod.rs"]
mod skip;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// t1: [a]  t2: -  t3: -  arm1 travels over t1..t3 from t1, hop cost 2;
/// arm2 does not travel and reaches t3 only.
const LINE: &str = r#"
name = "travel-line"
[[zones]]
name = "t1"
stacks = [["a"]]
[[zones]]
name = "t2"
[[zones]]
name = "t3"
[[arms]]
name = "arm1"
travel = true
travel_cost = 2
[[arms]]
name = "arm2"
reach = ["t3"]
[[blocks]]
name = "a"
[goal]
relations = ["a on t3"]
"#;

const A1: ArmId = ArmId(0);
const A2: ArmId = ArmId(1);
const A: BlockId = BlockId(0);
const T1: ZoneId = ZoneId(0);
const T2: ZoneId = ZoneId(1);
const T3: ZoneId = ZoneId(2);

fn line() -> Scenario {
    Scenario::from_toml(LINE).unwrap()
}

fn load(name: &str) -> Scenario {
    Scenario::load(format!("{ROOT}/scenarios/{name}.toml")).unwrap()
}

fn steps(lines: &[&str]) -> Plan {
    Plan {
        steps: lines
            .iter()
            .map(|l| {
                let mut w = l.split_whitespace();
                PlanStep {
                    action: w.next().unwrap().to_string(),
                    args: w.map(str::to_string).collect(),
                }
            })
            .collect(),
        cost: 0,
        general_cost: true,
    }
}

/// The refusal of `op` in `w`: its words and its PDDL atom, with `w`
/// unchanged.
fn refusal(w: &workshop::world::World, op: Operation) -> (String, String) {
    let mut after = w.clone();
    let e: ActionError = after.apply(&op).unwrap_err();
    assert_eq!(&after, w, "a refused operation changes nothing");
    let atom = workshop::execution::executor::precondition_in(w, &op, &e).unwrap();
    (e.to_string(), atom)
}

#[test]
fn moves_go_one_zone_at_a_time_inside_the_reach_and_cost_the_hop() {
    let s = line();
    let mut w = s.world.clone();
    assert_eq!(w.over(A1), Some(T1));
    assert_eq!(w.over(A2), None);
    let ev = w
        .apply(&Operation::Move {
            arm: A1,
            from: T1,
            to: T2,
        })
        .unwrap();
    assert_eq!(ev.cost, 2);
    assert_eq!(ev.block(), None);
    assert_eq!(ev.describe(s.workspace()), "arm1 moves from t1 to t2");
    assert_eq!(w.over(A1), Some(T2));
    // Each refusal, with its words and the atom of domains/travel.pddl.
    let cases = [
        (
            Operation::Move {
                arm: A1,
                from: T2,
                to: ZoneId(3),
            },
            "there is no zone with id 3",
        ),
        (
            Operation::Move {
                arm: A2,
                from: T3,
                to: T2,
            },
            "arm2 does not travel: it works in every zone of its reach without moving",
        ),
        (
            Operation::Move {
                arm: A1,
                from: T1,
                to: T2,
            },
            "arm1 is over t2, not over t1",
        ),
    ];
    for (op, words) in cases {
        let e = w.clone().apply(&op).unwrap_err();
        assert_eq!(e.to_string(), words);
    }
    assert_eq!(
        refusal(
            &w,
            Operation::Move {
                arm: A2,
                from: T3,
                to: T2
            }
        )
        .1,
        "(own-track arm2)"
    );
    assert_eq!(
        refusal(
            &w,
            Operation::Move {
                arm: A1,
                from: T1,
                to: T2
            }
        )
        .1,
        "(over arm1 t1)"
    );
    // Back to t1, then a jump of two zones.
    w.apply(&Operation::Move {
        arm: A1,
        from: T2,
        to: T1,
    })
    .unwrap();
    assert_eq!(
        refusal(
            &w,
            Operation::Move {
                arm: A1,
                from: T1,
                to: T3
            }
        ),
        (
            "t1 and t3 are not next to each other; an arm travels one zone at a time".into(),
            "(adjacent t1 t3)".into()
        )
    );
    // An arm that works away from the zone it is over.
    let put = Operation::PickUp {
        arm: A1,
        block: A,
        zone: T1,
    };
    w.apply(&put).unwrap();
    assert_eq!(
        refusal(
            &w,
            Operation::PutDown {
                arm: A1,
                block: A,
                zone: T2
            }
        ),
        (
            "arm1 is over t1, not over t2".into(),
            "(over arm1 t2)".into()
        )
    );
}

#[test]
fn a_move_outside_the_reach_and_into_a_rail_arm_s_zone_are_refused() {
    let s = load("travel-rail");
    let w = s.world.clone();
    // arm1 (table1..table3) is over table1, arm2 (table2..table4) over table2.
    assert_eq!(
        refusal(&w, Operation::Move { arm: A1, from: T1, to: T2 }),
        (
            "arm2 is over table2 on rail main; arms of one rail never share a zone or pass each other".into(),
            "(vacant main table2)".into()
        )
    );
    let mut w = w;
    for (from, to) in [(1, 2), (2, 3)] {
        w.apply(&Operation::Move {
            arm: A2,
            from: ZoneId(from),
            to: ZoneId(to),
        })
        .unwrap();
    }
    for (from, to) in [(0, 1), (1, 2)] {
        w.apply(&Operation::Move {
            arm: A1,
            from: ZoneId(from),
            to: ZoneId(to),
        })
        .unwrap();
    }
    assert_eq!(
        refusal(
            &w,
            Operation::Move {
                arm: A1,
                from: T3,
                to: ZoneId(3)
            }
        ),
        (
            "arm1 cannot travel to table4: it is outside its reach".into(),
            "(can-reach arm1 table4)".into()
        )
    );
}

#[test]
fn move_steps_name_the_rail_of_a_rail_arm_and_wrong_forms_are_refused() {
    let s = load("travel-rail");
    let ws = s.workspace();
    let mv = Operation::Move {
        arm: A2,
        from: T2,
        to: T3,
    };
    let step = to_plan_step(ws, &mv);
    assert_eq!(step.to_string(), "(move-on-rail arm2 main table2 table3)");
    assert_eq!(to_operation(ws, &step), Ok(mv));
    let wrong = |l: &str| {
        to_operation(ws, &steps(&[l]).steps[0])
            .unwrap_err()
            .to_string()
    };
    assert_eq!(
        wrong("move arm2 table2 table3"),
        "arm2 travels on rail main; use `(move-on-rail arm2 main table2 table3)`"
    );
    assert_eq!(
        wrong("move-on-rail arm2 side table2 table3"),
        "arm2 travels on rail main, not on side; use `(move-on-rail arm2 main table2 table3)`"
    );
    assert_eq!(wrong("move arm2 table2"), "`move` takes 3 arguments, not 2");
    let own = line();
    let op = Operation::Move {
        arm: A1,
        from: T1,
        to: T2,
    };
    assert_eq!(
        to_plan_step(own.workspace(), &op).to_string(),
        "(move arm1 t1 t2)"
    );
    let e = to_operation(
        own.workspace(),
        &steps(&["move-on-rail arm1 main t1 t2"]).steps[0],
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "arm1 travels on its own track, not on a shared rail; use `(move arm1 t1 t2)`"
    );
}

#[test]
fn plans_with_moves_read_from_a_sas_plan_and_a_bad_move_stops_before_it() {
    let s = line();
    let text = "(pick-up arm1 a t1)\n(move arm1 t1 t2)\n(move arm1 t2 t3)\n(put-down arm1 a t3)\n; cost = 6 (general cost)\n";
    let plan = workshop::execution::plan_file::read_plan(text, "sas_plan", &s.world).unwrap();
    let ops = resolve(&s.world, &plan).unwrap();
    let mut w = s.world.clone();
    let events = workshop::execution::executor::execute(&mut w, &plan).unwrap();
    assert_eq!(events.iter().map(|e| e.cost).sum::<u64>(), 6);
    assert!(s.goal.holds(&w));
    assert_eq!(plan_steps(&s.world, &ops), plan.steps);
    // A plan that puts the block down where the arm is not: refused at
    // step 3 with the atom, and the world stays as after step 2.
    let bad = steps(&["pick-up arm1 a t1", "move arm1 t1 t2", "put-down arm1 a t3"]);
    let mut w = s.world.clone();
    let e = workshop::execution::executor::execute(&mut w, &bad).unwrap_err();
    assert_eq!(
        e.to_string(),
        "step 3 (put-down arm1 a t3): precondition (over arm1 t3) is false: arm1 is over t2, not over t3"
    );
    assert_eq!(w.over(A1), Some(T2));
    assert_eq!(w.held(A1), Some(A));
}

#[test]
fn travel_problems_round_trip_byte_for_byte() {
    for s in [
        line(),
        load("travel-two-grippers"),
        load("travel-nearer-arm"),
        load("travel-rail"),
    ] {
        let text = problem_text(&s.world, &s.goal, &s.name);
        assert!(
            text.starts_with("; Generated by armplan from the simulation state; domain: domains/travel.pddl (robot-arm-workshop-travel).\n"),
            "{text}"
        );
        let back = import_text(&text, "p.pddl").unwrap();
        assert_eq!(problem_text(&back.world, &back.goal, &back.name), text);
        let again = Scenario::from_toml(&back.to_toml()).unwrap();
        assert_eq!(problem_text(&again.world, &again.goal, &again.name), text);
        for arm in s.workspace().arms() {
            assert_eq!(back.workspace().arms()[arm.id.index()].travel, arm.travel);
        }
        assert_eq!(back.workspace().rails(), s.workspace().rails());
    }
}

#[test]
fn imports_refuse_what_is_not_a_travel_state() {
    let s = line();
    let text = problem_text(&s.world, &s.goal, &s.name);
    let refused = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        import_text(&text.replace(from, to), "p.pddl")
            .unwrap_err()
            .to_string()
    };
    assert_eq!(
        refused("(over arm1 t1)", "(over arm1 t1)\n    (over arm1 t2)"),
        "arm1 travels, so it is over exactly one zone, but 2 (over arm1 Z) facts are given"
    );
    assert_eq!(
        refused("(= (hop-cost arm1) 2)", ""),
        "(= (hop-cost arm1) N) is missing; every travelling arm needs a hop cost"
    );
    assert_eq!(
        refused("(adjacent t2 t1)", ""),
        "(adjacent t2 t1) is missing; with travel the zones lie in their declaration order, each next to the one before and after it, both ways"
    );
    assert_eq!(
        refused("(over arm2 t3)", ""),
        "arm2 does not travel (neither (own-track arm2) nor (on-rail arm2 R)), so it must be over every zone of its reach and no other: give (over arm2 Z) for exactly its can-reach zones"
    );
    let rail = load("travel-rail");
    let text = problem_text(&rail.world, &rail.goal, &rail.name);
    let e = import_text(
        &text.replace("(vacant main table3)", "(vacant main table2)"),
        "p.pddl",
    )
    .unwrap_err();
    assert!(e.to_string().contains("vacant main table"), "{e}");
}

#[test]
fn a_move_takes_its_arm_for_a_time_step_and_a_rail_schedule_that_crosses_is_refused() {
    let s = load("travel-rail");
    let ws = s.workspace();
    // arm2 out to table3, then arm1 into table2: the second waits for the
    // first (it needs table2 vacant).
    let ops = [
        Operation::Move {
            arm: A2,
            from: T2,
            to: T3,
        },
        Operation::Move {
            arm: A1,
            from: T1,
            to: T2,
        },
    ];
    let (_, schedule) = Schedule::of_in(ws, &ops);
    assert_eq!(schedule.time_steps, vec![vec![0], vec![1]]);
    assert!(rail_positions(ws, &ops, &schedule).is_ok());
    // arm1 first, while arm2 is still over table2: refused.
    let crossed = Schedule {
        time_steps: vec![vec![1], vec![0]],
        time_of: vec![1, 0],
        durations: vec![1; 2],
    };
    let e = rail_positions(ws, &ops, &crossed).unwrap_err();
    assert_eq!(e.time_step, 1);
    // Three hops of one arm take three time steps.
    let own = line();
    let hops = [
        Operation::Move {
            arm: A1,
            from: T1,
            to: T2,
        },
        Operation::Move {
            arm: A1,
            from: T2,
            to: T3,
        },
        Operation::Move {
            arm: A1,
            from: T3,
            to: T2,
        },
    ];
    assert_eq!(Schedule::of_in(own.workspace(), &hops).1.makespan(), 3);
}

/// The scenarios' optima (derived in their headers) and, for
/// travel-two-grippers, the one-gripper variant's 29.
#[test]
fn the_travel_scenarios_plan_to_their_derived_optima() {
    let config = SearchConfig::parse("astar(lmcut())").unwrap();
    let one_gripper = Scenario::from_toml(
        &std::fs::read_to_string(format!("{ROOT}/scenarios/travel-two-grippers.toml"))
            .unwrap()
            .replace("grippers = 2\n", ""),
    )
    .unwrap();
    assert!(!one_gripper.workspace().has_two_grippers());
    let mut cases = vec![
        (load("travel-two-grippers"), 17, 17),
        (one_gripper, 29, 29),
        (load("travel-nearer-arm"), 8, 4),
        (load("travel-rail"), 10, 9),
        // Pick-up, two hops of cost 2, put-down.
        (line(), 6, 4),
    ];
    let fd = skip::fast_downward("the_travel_scenarios_plan_to_their_derived_optima");
    for (s, cost, makespan) in cases.drain(..) {
        let mut planners: Vec<&dyn Planner> = vec![&NativePlanner];
        if let Some(fd) = &fd {
            planners.push(fd);
        }
        for planner in planners {
            let planned = plan(
                &s.world,
                &s.goal,
                &s.name,
                planner,
                &config,
                &Limits::default(),
            )
            .unwrap_or_else(|e| panic!("{} {}: {e}", s.name, planner.name()));
            let sol = planned.solution.unwrap();
            assert_eq!(sol.plan.cost, cost, "{} {}", s.name, planner.name());
            assert_eq!(
                sol.schedule.makespan(),
                makespan,
                "{} {}",
                s.name,
                planner.name()
            );
            assert!(s.goal.holds(&sol.final_world));
            let verdict = planners::validate(travel_domain(), &planned.problem, &sol.plan);
            assert!(
                matches!(verdict, planners::Validation::Valid { cost: c, .. } if c == cost),
                "{} {verdict:?}",
                s.name
            );
        }
    }
}

#[test]
fn the_nearer_arm_takes_each_block() {
    let s = load("travel-nearer-arm");
    let planned = plan(
        &s.world,
        &s.goal,
        &s.name,
        &NativePlanner,
        &SearchConfig::parse("astar(lmcut())").unwrap(),
        &Limits::default(),
    )
    .unwrap();
    let sol = planned.solution.unwrap();
    let ws = s.workspace();
    for op in sol.operations.iter().filter(|op| !op.is_move()) {
        let block = ws.block_name(op.block().unwrap());
        let arm = ws.arm_name(op.arm());
        let expected = if block == "block_a" { "arm2" } else { "arm1" };
        assert_eq!(arm, expected, "{block}");
    }
}

/// `--objective makespan` plans travel: moves are time steps, the
/// search's states include the arms' positions, and its plans execute.
#[test]
fn the_makespan_objective_counts_travel_time() {
    for (name, makespan) in [("travel-nearer-arm", 4), ("travel-rail", 9)] {
        let s = load(name);
        let (planned, search) =
            workshop::planning::plan_for_makespan(&s.world, &s.goal, &s.name, &Limits::default())
                .unwrap();
        let sol = planned.solution.unwrap();
        assert!(search.optimal, "{name}");
        assert_eq!(sol.schedule.makespan(), makespan, "{name}");
        assert!(s.goal.holds(&sol.final_world));
        assert!(sol.operations.iter().any(|op| op.is_move()), "{name}");
        assert!(rail_positions(s.workspace(), &sol.operations, &sol.schedule).is_ok());
    }
}
