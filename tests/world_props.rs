//! Property tests of the simulation: random worlds and random operations
//! keep the invariants, refused operations change nothing, and parallel
//! schedules of random valid plans replay in any order within a time step.

use proptest::prelude::*;
use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use workshop::execution::executor::PlanExecutor;
use workshop::execution::schedule::Schedule;
use workshop::pddl::export::{problem, problem_text};
use workshop::pddl::import::import_text;
use workshop::scenario::generate::{generate, GenParams};
use workshop::scenario::Scenario;
use workshop::world::BlockId;
use workshop::world::World;
use workshop::world::ZoneId;
use workshop::world::{ArmId, Operation};

fn params() -> impl Strategy<Value = GenParams> {
    (1usize..10, 1usize..4, 1usize..6, any::<u64>()).prop_map(|(blocks, arms, zones, seed)| {
        GenParams {
            blocks,
            arms,
            zones,
            seed,
        }
    })
}

/// A random operation with ids mostly in range (sometimes one past the end,
/// to exercise the unknown-id refusal).
fn random_op(w: &World, rng: &mut StdRng) -> Operation {
    let ws = w.workspace();
    let arm = ArmId(rng.gen_range(0..=ws.arms().len()) as u32);
    let block = BlockId(rng.gen_range(0..=ws.blocks().len()) as u32);
    let other = BlockId(rng.gen_range(0..ws.blocks().len()) as u32);
    let zone = ZoneId(rng.gen_range(0..=ws.zones().len()) as u32);
    match rng.gen_range(0..4) {
        0 => Operation::PickUp { arm, block, zone },
        1 => Operation::PutDown { arm, block, zone },
        2 => Operation::Stack {
            arm,
            top: block,
            bottom: other,
            zone,
        },
        _ => Operation::Unstack {
            arm,
            top: block,
            bottom: other,
            zone,
        },
    }
}

/// A random valid plan: a walk of `len` applicable operations.
fn random_walk(w: &World, len: usize, rng: &mut StdRng) -> Vec<Operation> {
    let mut w = w.clone();
    let mut ops = Vec::new();
    for _ in 0..len {
        let choices = w.applicable();
        let Some(op) = choices.choose(rng) else {
            break;
        };
        w.apply(op).unwrap();
        ops.push(*op);
    }
    ops
}

/// The world of `s` with random block durations 1 to 3 and arm time
/// factors 1 to 2.
fn with_random_durations(s: &Scenario, rng: &mut StdRng) -> World {
    let mut file: toml::Value = toml::from_str(&s.to_toml()).unwrap();
    for (key, most) in [("blocks", 3), ("arms", 2)] {
        if let Some(list) = file.get_mut(key).and_then(|v| v.as_array_mut()) {
            for item in list {
                if let Some(t) = item.as_table_mut() {
                    t.insert(
                        "duration".into(),
                        toml::Value::Integer(rng.gen_range(1..=most)),
                    );
                }
            }
        }
    }
    Scenario::from_toml(&toml::to_string(&file).unwrap())
        .unwrap()
        .world
}

fn replay(start: &World, ops: &[Operation], order: &[usize]) -> Result<World, String> {
    let mut w = start.clone();
    for &i in order {
        w.apply(&ops[i])
            .map_err(|e| format!("step {}: {e}", i + 1))?;
    }
    Ok(w)
}

/// All orders of `steps`, in lexicographic order of positions.
fn permutations(steps: &[usize]) -> Vec<Vec<usize>> {
    if steps.len() <= 1 {
        return vec![steps.to_vec()];
    }
    let mut out = Vec::new();
    for i in 0..steps.len() {
        let mut rest = steps.to_vec();
        let first = rest.remove(i);
        for mut p in permutations(&rest) {
            p.insert(0, first);
            out.push(p);
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// domain.pddl and the simulation are the same rules: after a random
    /// valid walk, a random well-typed operation is accepted by the
    /// simulation exactly when the validator applies it on the generated
    /// problem, and a refusal names one of the validator's false
    /// preconditions.
    #[test]
    fn the_simulation_and_the_pddl_domain_agree_on_every_operation(
        p in params(),
        walk_seed in any::<u64>(),
        len in 0usize..12,
    ) {
        let s = generate(&p).unwrap();
        let ws = s.world.workspace();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let walk = random_walk(&s.world, len, &mut rng);
        let mut w = s.world.clone();
        for op in &walk {
            w.apply(op).unwrap();
        }
        let problem = problem(&s.world, &s.goal, &s.name);
        for _ in 0..8 {
            // In-range ids only: the validator would refuse unknown objects
            // for another reason.
            let mut op = random_op(&w, &mut rng);
            while workshop::execution::executor::to_operation(
                ws,
                &workshop::execution::executor::to_plan_step(ws, &op),
            )
            .is_err()
            {
                op = random_op(&w, &mut rng);
            }
            let mut steps: Vec<_> = walk
                .iter()
                .map(|o| workshop::execution::executor::to_plan_step(ws, o))
                .collect();
            steps.push(workshop::execution::executor::to_plan_step(ws, &op));
            let plan = planners::Plan { cost: 0, steps, general_cost: true };
            let verdict = planners::validate(workshop::pddl::export::domain(), &problem, &plan);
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
            match (w.check(&op), refused_by_pddl) {
                (Ok(_), None) => {}
                (Err(e), Some(false_pres)) => {
                    let named = e.precondition(op.kind()).unwrap();
                    prop_assert!(false_pres.contains(&named), "{} not in {:?} ({})", named, false_pres, e);
                }
                (sim, pddl) => panic!("disagreement on {op:?}: simulation {sim:?}, validator {pddl:?}"),
            }
        }
    }

    #[test]
    fn random_operations_keep_invariants_and_refusals_change_nothing(
        p in params(),
        walk_seed in any::<u64>(),
        attempts in 1usize..60,
    ) {
        let s = generate(&p).unwrap();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        // Start somewhere along a walk so that grippers may be full.
        let mut w = s.world.clone();
        for op in random_walk(&w.clone(), rng.gen_range(0..6), &mut rng) {
            w.apply(&op).unwrap();
        }
        let mut accepted = 0;
        for _ in 0..attempts {
            let op = random_op(&w, &mut rng);
            let before = w.clone();
            let checked = w.check(&op);
            match w.apply(&op) {
                Ok(event) => {
                    accepted += 1;
                    prop_assert_eq!(Ok(event), checked);
                    prop_assert!(w.check_invariants().is_ok(), "{:?}", w.check_invariants());
                    prop_assert_eq!(event.block(), op.block());
                }
                Err(e) => {
                    prop_assert_eq!(Err(e), checked);
                    prop_assert_eq!(&w, &before);
                }
            }
        }
        prop_assert!(accepted <= attempts);
    }

    #[test]
    fn schedules_replay_in_any_order_within_time_steps(
        p in params(),
        walk_seed in any::<u64>(),
        len in 0usize..24,
    ) {
        let s = generate(&p).unwrap();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let ops = random_walk(&s.world, len, &mut rng);
        let sequential = replay(&s.world, &ops, &(0..ops.len()).collect::<Vec<_>>()).unwrap();
        let (order, schedule) = Schedule::of(&ops);
        prop_assert!(schedule.makespan() <= ops.len());
        // The schedule's rules: one action per arm and per zone in a time
        // step, every step after its predecessors.
        for (t, step) in schedule.time_steps.iter().enumerate() {
            for (x, &i) in step.iter().enumerate() {
                prop_assert_eq!(schedule.time_of[i], t);
                for &j in &step[x + 1..] {
                    prop_assert_ne!(ops[i].arm(), ops[j].arm());
                    prop_assert_ne!(ops[i].zone(), ops[j].zone());
                    prop_assert!(!order.precedes(i, j) && !order.precedes(j, i));
                }
                for q in order.predecessors(i) {
                    prop_assert!(schedule.time_of[q] < t);
                }
            }
        }
        // Every order within each time step when there are few, a sample
        // of random ones otherwise.
        let orders: u64 = schedule
            .time_steps
            .iter()
            .map(|s| (1..=s.len() as u64).product::<u64>())
            .product();
        let mut linearisations: Vec<Vec<usize>> = Vec::new();
        if orders <= 200 {
            linearisations.push(Vec::new());
            for step in &schedule.time_steps {
                let mut next = Vec::new();
                for prefix in &linearisations {
                    for perm in permutations(step) {
                        let mut l = prefix.clone();
                        l.extend(perm);
                        next.push(l);
                    }
                }
                linearisations = next;
            }
        } else {
            for _ in 0..30 {
                let mut l = Vec::new();
                for step in &schedule.time_steps {
                    let mut s = step.clone();
                    s.shuffle(&mut rng);
                    l.extend(s);
                }
                linearisations.push(l);
            }
        }
        let expected = if orders <= 200 { orders } else { 30 };
        prop_assert_eq!(linearisations.len() as u64, expected);
        for l in &linearisations {
            let end = replay(&s.world, &ops, l);
            prop_assert!(end.is_ok(), "{:?}", end);
            prop_assert!(end.unwrap().same_arrangement(&sequential));
        }
    }

    #[test]
    fn reassigned_plans_stay_valid_and_end_in_the_same_arrangement(
        p in params(),
        walk_seed in any::<u64>(),
        len in 0usize..30,
    ) {
        let s = generate(&p).unwrap();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let ops = random_walk(&s.world, len, &mut rng);
        let all: Vec<usize> = (0..ops.len()).collect();
        let sequential = replay(&s.world, &ops, &all).unwrap();
        let moved = workshop::execution::schedule::reassign_arms(s.world.workspace(), &ops);
        prop_assert_eq!(moved.len(), ops.len());
        for (a, b) in ops.iter().zip(&moved) {
            prop_assert_eq!((a.kind(), a.block(), a.other_block(), a.zone()), (b.kind(), b.block(), b.other_block(), b.zone()));
        }
        let end = replay(&s.world, &moved, &all);
        prop_assert!(end.is_ok(), "{:?}", end);
        prop_assert!(end.unwrap().same_arrangement(&sequential));
        let (best, _, schedule) = Schedule::best_of(s.world.workspace(), &ops);
        prop_assert!(schedule.makespan() <= Schedule::of(&ops).1.makespan());
        for _ in 0..10 {
            let mut l = Vec::new();
            for step in &schedule.time_steps {
                let mut st = step.clone();
                st.shuffle(&mut rng);
                l.extend(st);
            }
            let end = replay(&s.world, &best, &l);
            prop_assert!(end.is_ok(), "{:?}", end);
            prop_assert!(end.unwrap().same_arrangement(&sequential));
        }
    }

    #[test]
    fn timed_schedules_keep_the_rules_and_beat_or_equal_the_greedy_one(
        p in params(),
        walk_seed in any::<u64>(),
        len in 0usize..12,
    ) {
        let s = generate(&p).unwrap();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let world = with_random_durations(&s, &mut rng);
        let ws = world.workspace();
        let ops = random_walk(&world, len, &mut rng);
        let all: Vec<usize> = (0..ops.len()).collect();
        let sequential = replay(&world, &ops, &all).unwrap();
        let deadline = std::time::Instant::now() + std::time::Duration::from_millis(200);
        let exact = workshop::execution::exact::schedule_exact(ws, &ops, Some(deadline));
        let (greedy_ops, _, greedy) = Schedule::best_of(ws, &ops);
        prop_assert_eq!(greedy.check(ws, &greedy_ops), Ok(()));
        prop_assert_eq!(exact.schedule.check(ws, &exact.ops), Ok(()));
        prop_assert!(exact.schedule.makespan() <= greedy.makespan());
        prop_assert!(exact.lower_bound <= exact.schedule.makespan());
        // In order of start times, any order among steps starting together,
        // the schedule executes and ends where the plan ends.
        for _ in 0..5 {
            let mut l = Vec::new();
            for step in &exact.schedule.time_steps {
                let mut st = step.clone();
                st.shuffle(&mut rng);
                l.extend(st);
            }
            let end = replay(&world, &exact.ops, &l);
            prop_assert!(end.is_ok(), "{:?}", end);
            prop_assert!(end.unwrap().same_arrangement(&sequential));
        }
    }

    #[test]
    fn exact_schedules_keep_the_rules_and_beat_or_equal_the_greedy_one(
        p in params(),
        walk_seed in any::<u64>(),
        len in 0usize..16,
    ) {
        let s = generate(&p).unwrap();
        let ws = s.world.workspace();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let ops = random_walk(&s.world, len, &mut rng);
        let all: Vec<usize> = (0..ops.len()).collect();
        let sequential = replay(&s.world, &ops, &all).unwrap();
        let deadline = std::time::Instant::now() + std::time::Duration::from_millis(200);
        let exact = workshop::execution::exact::schedule_exact(ws, &ops, Some(deadline));
        let greedy = Schedule::best_of(ws, &ops).2;
        prop_assert!(exact.schedule.makespan() <= greedy.makespan());
        prop_assert!(exact.lower_bound <= exact.schedule.makespan());
        prop_assert_eq!(exact.optimal, exact.lower_bound == exact.schedule.makespan());
        // The same steps, maybe by other arms, in time order.
        let key = |o: &Operation| (o.kind() as u8, o.block(), o.other_block(), o.zone());
        let mut before: Vec<_> = ops.iter().map(key).collect();
        let mut after: Vec<_> = exact.ops.iter().map(key).collect();
        before.sort();
        after.sort();
        prop_assert_eq!(before, after);
        for (t, step) in exact.schedule.time_steps.iter().enumerate() {
            for (x, &i) in step.iter().enumerate() {
                prop_assert_eq!(exact.schedule.time_of[i], t);
                for &j in &step[x + 1..] {
                    prop_assert_ne!(exact.ops[i].arm(), exact.ops[j].arm());
                    prop_assert_ne!(exact.ops[i].zone(), exact.ops[j].zone());
                }
            }
        }
        // Any order within each time step executes and ends where the plan
        // ends.
        for _ in 0..10 {
            let mut l = Vec::new();
            for step in &exact.schedule.time_steps {
                let mut st = step.clone();
                st.shuffle(&mut rng);
                l.extend(st);
            }
            let end = replay(&s.world, &exact.ops, &l);
            prop_assert!(end.is_ok(), "{:?}", end);
            prop_assert!(end.unwrap().same_arrangement(&sequential));
        }
    }

    #[test]
    fn generated_scenarios_survive_pddl_and_toml(p in params()) {
        let s = generate(&p).unwrap();
        let text = problem_text(&s.world, &s.goal, &s.name);
        let back = import_text(&text, "gen.pddl").unwrap();
        prop_assert_eq!(back.world.all_stacks(), s.world.all_stacks());
        prop_assert_eq!(back.goal.normalized(), s.goal.normalized());
        prop_assert_eq!(
            problem(&back.world, &back.goal, &back.name),
            problem(&s.world, &s.goal, &s.name)
        );
        let t = Scenario::from_toml(&s.to_toml()).unwrap();
        prop_assert_eq!(t.world, s.world);
        prop_assert_eq!(t.goal.normalized(), s.goal.normalized());
    }

    #[test]
    fn executors_refuse_the_same_steps_as_the_world(
        p in params(),
        walk_seed in any::<u64>(),
    ) {
        // A valid walk with one random operation spliced in: the executor
        // either runs it all or stops exactly at the first refused step,
        // leaving the world as the walk left it before that step.
        let s = generate(&p).unwrap();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let mut ops = random_walk(&s.world, 10, &mut rng);
        let at = rng.gen_range(0..=ops.len());
        let mut probe = s.world.clone();
        for op in &ops[..at] {
            probe.apply(op).unwrap();
        }
        ops.insert(at, random_op(&probe, &mut rng));
        let mut w = s.world.clone();
        let mut ex = PlanExecutor::from_operations(s.world.workspace(), ops.clone());
        let mut expected = s.world.clone();
        let mut failed_at = None;
        for (i, op) in ops.iter().enumerate() {
            if expected.apply(op).is_err() {
                failed_at = Some(i);
                break;
            }
        }
        match ex.run(&mut w) {
            Ok(events) => {
                prop_assert_eq!(failed_at, None);
                prop_assert_eq!(events.len(), ops.len());
            }
            Err(e) => {
                prop_assert_eq!(Some(e.step - 1), failed_at);
            }
        }
        prop_assert_eq!(w, expected);
    }
}

proptest! {
    // Each case runs a search; fewer cases keep the file fast.
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Random solvable scenarios (random workshop, arrangement and goal):
    /// the native planner's plan, executed in the simulation, reaches the
    /// goal, and so does any order of its parallel schedule.
    #[test]
    fn random_solvable_goals_are_reached_by_the_executed_plan(
        blocks in 1usize..8,
        arms in 1usize..4,
        zones in 1usize..6,
        seed in any::<u64>(),
    ) {
        let s = generate(&GenParams { blocks, arms, zones, seed }).unwrap();
        let planned = workshop::planning::plan(
            &s.world,
            &s.goal,
            &s.name,
            &planners::NativePlanner,
            &planners::config::SearchConfig::lazy_greedy_ff(),
            &planners::Limits::default(),
        )
        .unwrap();
        let sol = planned.solution.expect("generated scenarios are solvable");
        let mut w = s.world.clone();
        sol.executor(&s.world).run(&mut w).unwrap();
        prop_assert!(s.goal.holds(&w));
        let mut rng = StdRng::seed_from_u64(seed);
        let mut order = Vec::new();
        for step in &sol.schedule.time_steps {
            let mut st = step.clone();
            st.shuffle(&mut rng);
            order.extend(st);
        }
        let end = replay(&s.world, &sol.operations, &order).unwrap();
        prop_assert!(s.goal.holds(&end));
    }
}

/// `s` with every arm travelling (`travel = true` for the file): each arm
/// starts over the first zone of its reach (generated reaches are runs of
/// adjacent zones) and hops at cost 1; with `rail`, every arm on the rail
/// `main` with the rail's default reach and starts.
fn travelling(s: &Scenario, rail: bool) -> Scenario {
    travelling_with(s, rail, false)
}

/// [`travelling`], and with `two` every arm has two grippers and every
/// block is small.
fn travelling_with(s: &Scenario, rail: bool, two: bool) -> Scenario {
    let mut text = String::new();
    for (i, line) in s.to_toml().lines().enumerate() {
        if rail && line.starts_with("reach = ") {
            continue;
        }
        text.push_str(line);
        text.push('\n');
        if i == 0 {
            text.push_str("travel = true\n");
        }
        if rail && line == "[[arms]]" {
            text.push_str("rail = \"main\"\n");
        }
        if two && line == "[[arms]]" {
            text.push_str("grippers = 2\n");
        }
        if two && line == "[[blocks]]" {
            text.push_str("small = true\n");
        }
    }
    Scenario::from_toml(&text).unwrap()
}

/// A random well-typed operation of `w`'s workspace, one in three a move
/// from or to a random zone.
fn random_op_or_move(w: &World, rng: &mut StdRng) -> Operation {
    let ws = w.workspace();
    if rng.gen_range(0..3) == 0 {
        let zone = |rng: &mut StdRng| ZoneId(rng.gen_range(0..ws.zones().len()) as u32);
        let arm = ArmId(rng.gen_range(0..ws.arms().len()) as u32);
        let from = match w.over(arm) {
            Some(z) if rng.gen_bool(0.8) => z,
            _ => zone(rng),
        };
        return Operation::Move {
            arm,
            from,
            to: zone(rng),
        };
    }
    let mut op = random_op(w, rng);
    while op.block().is_some_and(|b| b.index() >= ws.blocks().len())
        || op.arm().index() >= ws.arms().len()
        || op.zone().index() >= ws.zones().len()
    {
        op = random_op(w, rng);
    }
    op
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// domains/travel.pddl and the simulation are the same rules: on
    /// random workshops whose arms travel (on their own tracks or on one
    /// rail), after a random valid walk (moves included), a random
    /// operation or move is accepted by the simulation exactly when the
    /// validator applies its step, a refusal names one of the validator's
    /// false preconditions, and a refused operation changes nothing.
    #[test]
    fn the_simulation_and_the_travel_domain_agree_on_every_operation(
        arms in 1usize..4,
        extra_zones in 0usize..4,
        blocks in 1usize..7,
        seed in any::<u64>(),
        rail in any::<bool>(),
        walk_seed in any::<u64>(),
        len in 0usize..16,
    ) {
        let p = GenParams { blocks, arms, zones: arms + extra_zones, seed };
        let s = travelling(&generate(&p).unwrap(), rail);
        let ws = s.world.workspace();
        prop_assert!(ws.arms().iter().all(|a| a.travels()));
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let walk = random_walk(&s.world, len, &mut rng);
        let mut w = s.world.clone();
        for op in &walk {
            w.apply(op).unwrap();
        }
        let problem = problem(&s.world, &s.goal, &s.name);
        let domain = workshop::pddl::export::travel_domain();
        let steps = workshop::execution::executor::plan_steps(&s.world, &walk);
        let walk_plan = planners::Plan { cost: 0, steps: steps.clone(), general_cost: true };
        let verdict = planners::validate(domain, &problem, &walk_plan);
        prop_assert!(
            matches!(verdict, planners::Validation::Valid { .. } | planners::Validation::GoalNotReached { .. }),
            "{:?}", verdict
        );
        for _ in 0..8 {
            let op = random_op_or_move(&w, &mut rng);
            let mut plan_steps = steps.clone();
            plan_steps.push(workshop::execution::executor::to_plan_step_in(&w, &op));
            let plan = planners::Plan { cost: 0, steps: plan_steps, general_cost: true };
            let verdict = planners::validate(domain, &problem, &plan);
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
                    let named = workshop::execution::executor::precondition_in(&w, &op, &e).unwrap();
                    prop_assert!(false_pres.contains(&named), "{} not in {:?} ({})", named, false_pres, e);
                }
                (sim, pddl) => panic!("disagreement on {op:?}: simulation {sim:?}, validator {pddl:?}"),
            }
            prop_assert_eq!(&w, &before);
        }
    }

    /// Plans of travelling arms (random walks with moves) schedule into
    /// time steps that replay in any order within a step, with every move
    /// taking its arm for a whole time step; the exact schedule is no
    /// longer than the greedy one; on a rail no time step has two arms
    /// crossed or over one zone. With `two`, the arms have two grippers.
    #[test]
    fn travel_schedules_replay_in_any_order_and_keep_the_rail(
        arms in 1usize..4,
        extra_zones in 0usize..4,
        blocks in 1usize..7,
        seed in any::<u64>(),
        rail in any::<bool>(),
        two in any::<bool>(),
        walk_seed in any::<u64>(),
        len in 0usize..20,
    ) {
        let p = GenParams { blocks, arms, zones: arms + extra_zones, seed };
        let s = travelling_with(&generate(&p).unwrap(), rail, two);
        let ws = s.world.workspace();
        let mut rng = StdRng::seed_from_u64(walk_seed);
        let ops = random_walk(&s.world, len, &mut rng);
        let all: Vec<usize> = (0..ops.len()).collect();
        let sequential = replay(&s.world, &ops, &all).unwrap();
        let deadline = std::time::Instant::now() + std::time::Duration::from_millis(200);
        let exact = workshop::execution::exact::schedule_exact(ws, &ops, Some(deadline));
        let (greedy_ops, _, greedy) = Schedule::best_of(ws, &ops);
        prop_assert!(exact.schedule.makespan() <= greedy.makespan());
        for (plan, schedule) in [(&greedy_ops, &greedy), (&exact.ops, &exact.schedule)] {
            for step in &schedule.time_steps {
                let mut arms_busy: Vec<ArmId> = step.iter().map(|&i| plan[i].arm()).collect();
                arms_busy.sort();
                arms_busy.dedup();
                prop_assert_eq!(arms_busy.len(), step.len(), "one action per arm and time step");
            }
            let positions = workshop::execution::schedule::rail_positions(ws, plan, schedule);
            prop_assert!(positions.is_ok(), "{:?}", positions);
            for _ in 0..6 {
                let mut l = Vec::new();
                for step in &schedule.time_steps {
                    let mut st = step.clone();
                    st.shuffle(&mut rng);
                    l.extend(st);
                }
                let end = replay(&s.world, plan, &l);
                prop_assert!(end.is_ok(), "{:?}", end);
                let end = end.unwrap();
                prop_assert!(end.same_arrangement(&sequential));
                prop_assert_eq!(end.positions(), sequential.positions());
            }
        }
    }
}
