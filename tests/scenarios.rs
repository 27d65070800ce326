//! Every scenario file: loads, has a valid goal, is planned by the native
//! backend, executed in the simulation and reaches its goal; optimal costs
//! where they are known; parallel schedules; PDDL and TOML round trips.

use std::path::PathBuf;

use workshop::pddl::export::{problem, problem_text};
use workshop::pddl::import::import_text;
use workshop::planning::{plan, Planned};
use workshop::scenario::Scenario;

/// The repository's scenarios folder.
const SCENARIO_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");
use planners::config::{HeuristicKind, SearchConfig};
use planners::Limits;
use planners::NativePlanner;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use workshop::scenario::generate::{generate, GenParams};
use workshop::world::World;

#[path = "../planners/tests/skip/mod.rs"]
mod skip;

/// The optimal plan costs, derived by hand and cross-checked with Fast
/// Downward's `astar(lmcut())` on the extracted problems. A block whose
/// place changes needs at least one grasp and one placing action (2); the
/// extra moves are the ones forced by order:
const OPTIMAL: &[(&str, u64)] = &[
    // b onto c, a onto b.
    ("simple-stack", 4),
    // All three blocks change place, and a 6-action plan exists: a to the
    // table, b onto a, c onto b.
    ("reverse-a-stack", 6),
    // Four blocks, each moved once straight to its place.
    ("multi-table-reorganisation", 8),
    // All six blocks change place; a must leave c before c moves but can
    // reach b only after b is on c: one extra move.
    ("block-sorting", 14),
    // All five change place; with one arm, d and a must each wait on a
    // table once (see the assignment's example): 7 moves.
    ("five-blocks-three-tables", 14),
    // With two arms, one holds d while the other moves e: 5 moves.
    ("five-blocks-two-arms", 10),
    // The puzzle: one tower per table, 2^4 - 1 moves (see the file).
    ("tower-of-hanoi", 30),
    // 2^5 - 1 moves.
    ("tower-of-hanoi-5", 62),
    // Six blocks, each moved once.
    ("two-arms-two-towers", 12),
    // Three blocks, each moved twice (arm1 to table2, arm2 to table3).
    ("hand-over", 12),
    // Three blocks, each moved twice, by table2 or the depot.
    ("forbidden-zones", 12),
    // All six change place; each egg waits for its tower under the other,
    // so one egg needs an extra move.
    ("fragile-blocks", 14),
    // See the file: bringing the pallet round (cost 4 + 20) beats carrying
    // the heavy block (cost 40).
    ("action-costs", 24),
    // Two blocks, each moved once; the rail changes the makespan, not the
    // actions (see the file).
    ("rail-shuttle", 4),
    // See the file: block_a and block_b each moved once, held together in
    // the two grippers, and the crate once with both.
    ("two-grippers", 6),
    // See the files: moves cost by distance. Two deliveries of two small
    // blocks (8 actions, 6 hops out, 3 back).
    ("travel-two-grippers", 17),
    // Each block to the arm next to it: 4 actions, 4 hops.
    ("travel-nearer-arm", 8),
    // A hand-over at table2 with arm2 moving out of the way and back.
    ("travel-rail", 10),
    // See the files: the small disks held together, 5 moves instead of 7.
    ("hanoi-two-grippers", 10),
    // The two-disk puzzle (6 actions) and its 6 hops.
    ("travel-slots", 12),
    // Both disks carried in one trip: 4 actions, 2 hops.
    ("travel-grippers-slots", 6),
    // Two blocks, each moved once; durations change the time, not the cost.
    ("heavy-blocks", 4),
];

/// Scenarios with two or more arms that share the work, where the
/// schedule must beat the plan length.
const PARALLEL: &[&str] = &[
    "five-blocks-two-arms",
    "two-arms-two-towers",
    "hand-over",
    "forbidden-zones",
    "large-warehouse",
];

fn scenario_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(SCENARIO_DIR)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

fn load(name: &str) -> Scenario {
    Scenario::load(format!("{SCENARIO_DIR}/{name}.toml")).unwrap()
}

fn solve(s: &Scenario, config: &SearchConfig) -> Planned {
    plan(
        &s.world,
        &s.goal,
        &s.name,
        &NativePlanner,
        config,
        &Limits::default(),
    )
    .unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

/// Replays the schedule with a random order inside each time step.
fn replay_shuffled(s: &Scenario, planned: &Planned, rng: &mut StdRng) -> World {
    let sol = planned.solution.as_ref().unwrap();
    let ex = sol.executor(&s.world);
    let mut w = s.world.clone();
    for step in &sol.schedule.time_steps {
        let mut order = step.clone();
        order.shuffle(rng);
        for i in order {
            ex.apply_index(&mut w, i)
                .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        }
    }
    w
}

#[test]
fn the_scenario_set_is_complete() {
    let names: Vec<String> = scenario_files()
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for (name, _) in OPTIMAL {
        assert!(names.iter().any(|n| n == name), "missing {name}");
    }
    assert!(names.iter().any(|n| n == "large-warehouse"));
    let large = load("large-warehouse");
    assert!(large.workspace().blocks().len() >= 20);
    assert_eq!(large.workspace().arms().len(), 3);
    for s in scenario_files().iter().map(|p| Scenario::load(p).unwrap()) {
        let zones = s.workspace().zones().len();
        assert!((3..=5).contains(&zones), "{}: {zones} zones", s.name);
        s.goal
            .validate(&s.world)
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        assert!(!s.goal.holds(&s.world), "{} starts solved", s.name);
    }
}

#[test]
fn every_scenario_is_planned_executed_and_reaches_its_goal() {
    let config = SearchConfig::lazy_greedy_ff();
    let mut rng = StdRng::seed_from_u64(5);
    for path in scenario_files() {
        let s = Scenario::load(&path).unwrap();
        let planned = solve(&s, &config);
        let sol = planned
            .solution
            .as_ref()
            .unwrap_or_else(|| panic!("{}: {:?}", s.name, planned.outcome));
        assert!(s.goal.holds(&sol.final_world), "{}", s.name);
        // The independent validator accepts the plan as returned and as
        // executed (moves possibly handed to other arms), at the same cost.
        let domain = workshop::pddl::export::domain_for(s.workspace());
        for p in [&sol.planner_plan, &sol.plan] {
            assert_eq!(
                planners::validate(domain, &planned.problem, p),
                planners::Validation::Valid {
                    length: p.len(),
                    cost: sol.planner_plan.cost
                },
                "{}",
                s.name
            );
        }
        // Executing the plan step by step gives the same world.
        let mut w = s.world.clone();
        sol.executor(&s.world).run(&mut w).unwrap();
        assert_eq!(w, sol.final_world);
        // Any order within the time steps reaches the goal too.
        for _ in 0..5 {
            let end = replay_shuffled(&s, &planned, &mut rng);
            assert!(s.goal.holds(&end), "{}", s.name);
            assert!(end.same_arrangement(&sol.final_world));
        }
    }
}

#[test]
fn optimal_search_finds_the_known_optimal_costs() {
    let config = SearchConfig::astar(HeuristicKind::LmCut);
    for &(name, cost) in OPTIMAL {
        let s = load(name);
        let planned = solve(&s, &config);
        let plan = planned.outcome.plan().unwrap();
        assert_eq!(plan.cost, cost, "{name}");
    }
}

#[test]
fn the_cheapest_plan_of_the_cost_scenario_is_not_the_shortest() {
    let s = load("action-costs");
    let config = SearchConfig::astar(HeuristicKind::LmCut);
    let cheapest = solve(&s, &config);
    let plan = cheapest.outcome.plan().unwrap();
    assert_eq!((plan.len(), plan.cost), (6, 24));
    // The same workshop with unit costs: the shortest plan carries the
    // heavy block, 4 actions.
    let unit = Scenario::from_toml(
        &std::fs::read_to_string(format!("{SCENARIO_DIR}/action-costs.toml"))
            .unwrap()
            .replace("move_cost = 10", "move_cost = 1"),
    )
    .unwrap();
    let shortest = solve(&unit, &config);
    let short = shortest.outcome.plan().unwrap();
    assert_eq!((short.len(), short.cost), (4, 4));
    // It carries the heavy block: 4 actions that cost 4 x 10 = 40 > 24 with
    // the real move costs.
    let heavy = s.workspace().block_id("block_heavy").unwrap();
    let heavy_moves = shortest
        .solution
        .as_ref()
        .unwrap()
        .operations
        .iter()
        .filter(|op| op.block() == Some(heavy))
        .count();
    assert_eq!(heavy_moves, 4);
}

#[test]
fn arms_work_in_parallel() {
    let config = SearchConfig::lazy_greedy_ff();
    for &name in PARALLEL {
        let s = load(name);
        let planned = solve(&s, &config);
        let sol = planned.solution.unwrap();
        assert!(
            sol.schedule.makespan() < sol.plan.len(),
            "{name}: makespan {} for {} steps",
            sol.schedule.makespan(),
            sol.plan.len()
        );
    }
    // Two independent halves of six actions each run side by side.
    let s = load("two-arms-two-towers");
    let planned = solve(&s, &SearchConfig::astar(HeuristicKind::LmCut));
    let sol = planned.solution.unwrap();
    assert_eq!(sol.plan.len(), 12);
    assert_eq!(sol.schedule.makespan(), 6);
}

#[test]
fn the_heavy_block_scenario_takes_its_hand_derived_makespan() {
    // See scenarios/heavy-blocks.toml: cost 4, makespan 8 proved optimal for
    // the plan, the chain bound alone gives 7.
    let s = load("heavy-blocks");
    let ws = s.workspace();
    assert_eq!(
        ws.block(ws.block_id("block_h").unwrap()).unwrap().duration,
        3
    );
    assert!(!ws.unit_durations());
    let planned = solve(&s, &SearchConfig::astar(HeuristicKind::LmCut));
    let sol = planned.solution.unwrap();
    assert_eq!(sol.plan.cost, 4);
    assert_eq!(sol.schedule.makespan(), 8);
    assert!(sol.makespan_optimal);
    assert_eq!(sol.makespan_lower_bound, 8);
    assert_eq!(
        workshop::execution::exact::lower_bound(ws, &sol.operations),
        7
    );
    sol.schedule.check(ws, &sol.operations).unwrap();
    // arm1 carries the heavy block: two actions of 3 time units.
    for (i, op) in sol.operations.iter().enumerate() {
        if op.block() == ws.block_id("block_h") {
            assert_eq!(ws.arm_name(op.arm()), "arm1");
            assert_eq!(sol.schedule.durations[i], 3);
        }
    }
}

#[test]
fn scenarios_survive_pddl_and_toml_round_trips() {
    for path in scenario_files() {
        let s = Scenario::load(&path).unwrap();
        let text = problem_text(&s.world, &s.goal, &s.name);
        let back = import_text(&text, "extracted.pddl").unwrap();
        // Everything PDDL expresses comes back: the arrangement (tower
        // order included), the goal, and the problem itself.
        assert_eq!(back.world.all_stacks(), s.world.all_stacks(), "{}", s.name);
        assert_eq!(back.goal.normalized(), s.goal.normalized(), "{}", s.name);
        assert_eq!(
            problem(&back.world, &back.goal, &back.name),
            problem(&s.world, &s.goal, &s.name),
            "{}",
            s.name
        );
        let (a, b) = (s.workspace(), back.workspace());
        assert_eq!(a.zones(), b.zones());
        // Durations are not part of PDDL (they change no cost): an imported
        // arm has the default ones.
        let timeless = |ws: &workshop::world::Workspace| -> Vec<workshop::world::RobotArm> {
            ws.arms()
                .iter()
                .map(|arm| {
                    let mut arm = arm.clone();
                    arm.duration = 1;
                    if let Some(t) = &mut arm.travel {
                        t.hop_time = 1;
                    }
                    arm
                })
                .collect()
        };
        assert_eq!(timeless(a), timeless(b));
        for (x, y) in a.blocks().iter().zip(b.blocks()) {
            assert_eq!(
                (&x.name, x.fragile, x.move_cost, &x.forbidden),
                (&y.name, y.fragile, y.move_cost, &y.forbidden)
            );
        }
        for x in a.blocks() {
            for y in a.blocks() {
                assert_eq!(a.fits_on(x.id, y.id), b.fits_on(x.id, y.id));
            }
        }
        let t = Scenario::from_toml(&s.to_toml()).unwrap();
        assert_eq!(t.world, s.world, "{}", s.name);
        assert_eq!(t.goal.normalized(), s.goal.normalized());
        assert_eq!((t.name, t.description), (s.name, s.description));
    }
}

#[test]
fn generated_scenarios_are_solved() {
    let config = SearchConfig::lazy_greedy_ff();
    for seed in 0..12 {
        for (blocks, arms, zones) in [(4, 1, 3), (6, 2, 3), (8, 2, 4), (10, 3, 5)] {
            let p = GenParams {
                blocks,
                arms,
                zones,
                seed,
            };
            let s = generate(&p).unwrap();
            let planned = solve(&s, &config);
            let sol = planned
                .solution
                .unwrap_or_else(|| panic!("{p:?}: {:?}", planned.outcome));
            assert!(s.goal.holds(&sol.final_world), "{p:?}");
        }
    }
}

#[test]
fn fast_downward_agrees_with_the_known_optimal_costs() {
    let Some(fd) = skip::fast_downward("fast_downward_agrees_with_the_known_optimal_costs") else {
        return;
    };
    let config = SearchConfig::astar(HeuristicKind::LmCut);
    for &(name, cost) in OPTIMAL {
        let s = load(name);
        // The same interface the GUI uses, with the other backend behind it:
        // the plan is validated, replayed in the simulation and scheduled.
        let planned = plan(&s.world, &s.goal, &s.name, &fd, &config, &Limits::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(planned.backend, "fast-downward");
        let sol = planned
            .solution
            .unwrap_or_else(|| panic!("{name}: no plan"));
        assert_eq!(sol.plan.cost, cost, "{name}");
        assert!(s.goal.holds(&sol.final_world), "{name}");
    }
}
