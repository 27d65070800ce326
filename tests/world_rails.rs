//! Arms on a shared rail: property tests over random generated scenarios
//! whose arms all hang on one rail. Whatever plan they run, the greedy and
//! the exact schedules keep the arms in order: at no time step have two
//! arms of the rail crossed or do they stand over one zone.

use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use workshop::execution::schedule::{rail_positions, Schedule};
use workshop::scenario::generate::{generate, GenParams};
use workshop::scenario::Scenario;
use workshop::world::{Operation, World};

/// `s` with every arm on the rail `main`, in file order, with the default
/// reach of a rail arm (the zones it can be over).
fn on_one_rail(s: &Scenario) -> Scenario {
    let mut text = String::new();
    for line in s.to_toml().lines() {
        if line.starts_with("reach = ") {
            continue;
        }
        text.push_str(line);
        text.push('\n');
        if line == "[[arms]]" {
            text.push_str("rail = \"main\"\n");
        }
    }
    Scenario::from_toml(&text).unwrap()
}

/// A random valid sequence of `len` operations from `world`.
fn random_walk(world: &World, len: usize, rng: &mut StdRng) -> Vec<Operation> {
    let mut w = world.clone();
    let mut ops = Vec::new();
    for _ in 0..len {
        let Some(&op) = w.applicable().choose(rng) else {
            break;
        };
        w.apply(&op).unwrap();
        ops.push(op);
    }
    ops
}

/// Checks the positions of a schedule: strictly increasing along the rail
/// at every time step, and each acting arm over the zone it works in.
fn check(s: &Scenario, ops: &[Operation], schedule: &Schedule) -> Result<(), TestCaseError> {
    let ws = s.workspace();
    let positions = rail_positions(ws, ops, schedule);
    prop_assert!(positions.is_ok(), "{:?}", positions);
    let positions = positions.unwrap();
    prop_assert_eq!(positions.len(), schedule.makespan() + 1);
    let rail = &ws.rails()[0];
    for (t, at) in positions.iter().enumerate() {
        let zones: Vec<usize> = rail
            .arms
            .iter()
            .map(|a| at[a.index()].unwrap().index())
            .collect();
        prop_assert!(
            zones.windows(2).all(|w| w[0] < w[1]),
            "time step {t}: {:?}",
            zones
        );
        if t > 0 {
            for &i in &schedule.time_steps[t - 1] {
                prop_assert_eq!(at[ops[i].arm().index()], Some(ops[i].zone()));
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn schedules_of_random_plans_keep_the_rail_order(
        arms in 2usize..4,
        extra_zones in 0usize..4,
        blocks in 1usize..8,
        seed in any::<u64>(),
        walk_seed in any::<u64>(),
        len in 0usize..14,
    ) {
        let p = GenParams { blocks, arms, zones: arms + extra_zones, seed };
        let s = on_one_rail(&generate(&p).unwrap());
        prop_assert_eq!(s.workspace().rails()[0].arms.len(), arms);
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let ops = random_walk(&s.world, len, &mut rng);
        let ws = s.workspace();
        let (greedy_ops, _, greedy) = Schedule::best_of(ws, &ops);
        check(&s, &greedy_ops, &greedy)?;
        let deadline = std::time::Instant::now() + std::time::Duration::from_millis(200);
        let exact = workshop::execution::exact::schedule_exact(ws, &ops, Some(deadline));
        check(&s, &exact.ops, &exact.schedule)?;
        prop_assert!(exact.schedule.makespan() <= greedy.makespan());
    }
}

#[test]
fn a_schedule_with_crossed_arms_is_refused() {
    let s = Scenario::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/rail-shuttle.toml"
    ))
    .unwrap();
    let ws = s.workspace();
    let id = |n: &str| ws.arm_id(n).unwrap();
    let z = |n: &str| ws.zone_id(n).unwrap();
    let b = |n: &str| ws.block_id(n).unwrap();
    let ops = [
        Operation::PickUp {
            arm: id("arm1"),
            block: b("block_a"),
            zone: z("table3"),
        },
        Operation::PickUp {
            arm: id("arm2"),
            block: b("block_b"),
            zone: z("table2"),
        },
        Operation::PutDown {
            arm: id("arm1"),
            block: b("block_a"),
            zone: z("table1"),
        },
        Operation::PutDown {
            arm: id("arm2"),
            block: b("block_b"),
            zone: z("table4"),
        },
    ];
    // Two arms on their own tracks would do it in two time steps.
    let crossed = Schedule {
        time_steps: vec![vec![0, 1], vec![2, 3]],
        time_of: vec![0, 0, 1, 1],
        durations: vec![1; 4],
    };
    let err = rail_positions(ws, &ops, &crossed).unwrap_err();
    assert_eq!(
        err.to_string(),
        "time step 1: the arms on rail main cannot keep their order: arm1 works in table3 and arm2 works in table2 (left to right the rail carries arm1, arm2)"
    );
    // The schedulers wait instead: three time steps, arms in order.
    let (_, schedule) = Schedule::of_in(ws, &ops);
    assert_eq!(schedule.makespan(), 3);
    let at = rail_positions(ws, &ops, &schedule).unwrap();
    let names = |t: usize| -> Vec<String> {
        [id("arm1"), id("arm2")]
            .iter()
            .map(|a| ws.zone_name(at[t][a.index()].unwrap()))
            .collect()
    };
    assert_eq!(names(0), ["table1", "table4"]);
    assert_eq!(names(1), ["table3", "table4"]);
    assert_eq!(names(2), ["table1", "table2"]);
    assert_eq!(names(3), ["table1", "table4"]);
    // Without the rail, the same plan takes two time steps.
    let free: String = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/rail-shuttle.toml"
    ))
    .unwrap()
    .lines()
    .filter(|l| !l.starts_with("rail = ") && !l.starts_with("position = "))
    .map(|l| format!("{l}\n"))
    .collect();
    let free = Scenario::from_toml(&free).unwrap();
    assert_eq!(Schedule::of_in(free.workspace(), &ops).1.makespan(), 2);
}
