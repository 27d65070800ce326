//! Property tests of the heuristics on random tiny tasks, against
//! definitions computed the slow, obvious way:
//! - h-max and h-add by fixpoint iteration over the task's operators and
//!   conditional effects (Bonet & Geffner's equations, read directly);
//! - h+ (the optimal delete-relaxed plan cost) by trying every subset of
//!   operators;
//! - h* (the optimal plan cost) by Dijkstra over the explicit state space.
//!
//! and the orderings between them: h-max ≤ LM-cut ≤ h+ ≤ h*, h+ ≤ FF ≤ h-add
//! (h-max ≤ h* with conditional effects), landmark cost partitioning
//! uniform ≤ optimal ≤ h* (each state taken as the initial state of its
//! path-dependent accounting), FF's relaxed plan reaches the goal
//! and costs FF's value, and preferred operators are applicable operators
//! of that plan.

use std::collections::{BinaryHeap, HashMap};

use planners::config::{CostPartitioning, LandmarkFactoryKind};
use planners::heuristics::{Ff, HAdd, HMax, HValue, Heuristic, LandmarkCostPartitioning, LmCut};
use planners::state::StateId;
use planners::state::{apply, State};
use planners::task::{ConditionalEffect, Cost, Fact, FactId, OpId, Operator, Task, TaskParts};
use proptest::prelude::*;

const INF: Cost = Cost::MAX;

fn facts_of(mask: u8, n: u32) -> Vec<FactId> {
    (0..n).filter(|i| mask >> i & 1 == 1).map(FactId).collect()
}

type RawOp = (u8, u8, u8, Cost, Option<(u8, u8)>);

fn build(n: u32, raw_ops: &[RawOp], init: u8, goal: u8) -> Task {
    let operators = raw_ops
        .iter()
        .enumerate()
        .map(|(i, &(pre, add, del, cost, ce))| Operator {
            action: format!("o{i}"),
            args: vec![],
            pre: facts_of(pre, n),
            add: facts_of(add, n),
            del: facts_of(del, n),
            cond_effects: ce
                .map(|(cond, add)| ConditionalEffect {
                    condition: facts_of(cond, n),
                    add: facts_of(add, n),
                    del: vec![],
                })
                .into_iter()
                .collect(),
            cost,
        })
        .collect();
    Task::new(TaskParts {
        facts: (0..n)
            .map(|i| Fact {
                predicate: format!("f{i}"),
                args: vec![],
                negated: false,
            })
            .collect(),
        operators,
        init: facts_of(init, n),
        goal: facts_of(goal, n),
        uses_action_costs: true,
        fact_var: Vec::new(),
        mutex_groups: Vec::new(),
    })
    .expect("facts_of gives sorted, in-range fact lists")
}

/// Random tasks over at most 5 facts and 6 operators; conditional effects
/// only when `conditional`.
fn tasks(conditional: bool) -> impl Strategy<Value = Task> {
    (2u32..=5).prop_flat_map(move |n| {
        let m = (1u16 << n) - 1;
        let mask = move || (0..=m).prop_map(|x| x as u8);
        let ce = if conditional {
            prop::option::weighted(0.4, (mask(), mask())).boxed()
        } else {
            Just(None).boxed()
        };
        let op = (mask(), mask(), mask(), 0u64..=3, ce);
        (prop::collection::vec(op, 1..=6), mask(), mask())
            .prop_map(move |(ops, init, goal)| build(n, &ops, init, goal))
    })
}

/// The relaxed operators of `task`: (pre, add, cost, origin).
fn relaxed_ops(task: &Task) -> Vec<(Vec<FactId>, Vec<FactId>, Cost, usize)> {
    let mut out = Vec::new();
    for (i, o) in task.operators().iter().enumerate() {
        out.push((o.pre.clone(), o.add.clone(), o.cost, i));
        for ce in &o.cond_effects {
            let mut pre = o.pre.clone();
            pre.extend(&ce.condition);
            pre.sort();
            pre.dedup();
            out.push((pre, ce.add.clone(), o.cost, i));
        }
    }
    out
}

/// Bonet & Geffner's h-max (`sum == false`) or h-add by fixpoint iteration.
fn fixpoint(task: &Task, state: &State, sum: bool) -> Cost {
    let n = task.facts().len();
    let mut cost: Vec<Cost> = (0..n)
        .map(|f| {
            if state.contains(FactId(f as u32)) {
                0
            } else {
                INF
            }
        })
        .collect();
    let agg = |cost: &[Cost], l: &[FactId]| -> Cost {
        if l.iter().any(|f| cost[f.index()] == INF) {
            return INF;
        }
        let it = l.iter().map(|f| cost[f.index()]);
        if sum {
            it.sum()
        } else {
            it.max().unwrap_or(0)
        }
    };
    let ops = relaxed_ops(task);
    loop {
        let mut changed = false;
        for (pre, add, c, _) in &ops {
            let p = agg(&cost, pre);
            if p == INF {
                continue;
            }
            for f in add {
                if p + c < cost[f.index()] {
                    cost[f.index()] = p + c;
                    changed = true;
                }
            }
        }
        if !changed {
            return agg(&cost, task.goal());
        }
    }
}

/// Whether applying the relaxed versions of `ops` (a set) in `state`
/// reaches the goal.
fn relaxed_reaches(task: &Task, state: &State, ops: &[usize]) -> bool {
    let mut s = state.clone();
    loop {
        let mut changed = false;
        for (pre, add, _, origin) in relaxed_ops(task) {
            if ops.contains(&origin) && pre.iter().all(|&f| s.contains(f)) {
                for f in add {
                    if !s.contains(f) {
                        s.insert(f);
                        changed = true;
                    }
                }
            }
        }
        if !changed {
            return task.goal().iter().all(|&g| s.contains(g));
        }
    }
}

/// h+: the cheapest operator set whose relaxation reaches the goal.
fn h_plus(task: &Task, state: &State) -> Cost {
    let k = task.operators().len();
    (0u32..1 << k)
        .filter_map(|subset| {
            let ops: Vec<usize> = (0..k).filter(|i| subset >> i & 1 == 1).collect();
            relaxed_reaches(task, state, &ops)
                .then(|| ops.iter().map(|&i| task.operators()[i].cost).sum())
        })
        .min()
        .unwrap_or(INF)
}

/// h*: Dijkstra over the explicit state space.
fn h_star(task: &Task, start: &State) -> Cost {
    let mut best: HashMap<State, Cost> = HashMap::new();
    let mut queue = BinaryHeap::new();
    best.insert(start.clone(), 0);
    queue.push(std::cmp::Reverse((0, start.words().to_vec())));
    while let Some(std::cmp::Reverse((g, words))) = queue.pop() {
        let s = State::from_facts(task.facts().len(), &[]);
        let mut s = s;
        for f in 0..task.facts().len() {
            if words[f / 64] >> (f % 64) & 1 == 1 {
                s.insert(FactId(f as u32));
            }
        }
        if best.get(&s).is_some_and(|&b| b < g) {
            continue;
        }
        if s.as_ref().contains_all(task.goal()) {
            return g;
        }
        for o in task.operators() {
            if s.as_ref().contains_all(&o.pre) {
                let t = apply(o, s.as_ref());
                let c = g + o.cost;
                if best.get(&t).is_none_or(|&b| c < b) {
                    best.insert(t.clone(), c);
                    queue.push(std::cmp::Reverse((c, t.words().to_vec())));
                }
            }
        }
    }
    INF
}

fn value(h: HValue) -> Cost {
    h.finite().unwrap_or(INF)
}

/// Every state of `task` (at most 32).
fn states(task: &Task) -> Vec<State> {
    let n = task.facts().len() as u32;
    (0u8..(1u16 << n) as u8)
        .map(|m| State::from_facts(n as usize, &facts_of(m, n)))
        .chain(std::iter::once(State::initial(task)))
        .collect()
}

/// Checks FF in `state`, given h-max there and, for STRIPS tasks, h+.
fn check_ff(
    task: &Task,
    state: &State,
    ff: &mut Ff<'_>,
    hmax: Cost,
    hplus: Option<Cost>,
) -> Result<(), TestCaseError> {
    let h = value(ff.evaluate(state.as_ref(), true));
    prop_assert_eq!(h == INF, hmax == INF);
    if h == INF {
        prop_assert!(ff.relaxed_plan().is_empty() && ff.preferred_operators().is_empty());
        return Ok(());
    }
    if let Some(hplus) = hplus {
        prop_assert!(hplus <= h, "h+ {} > ff {}", hplus, h);
    }
    let plan: Vec<usize> = ff.relaxed_plan().iter().map(|o| o.index()).collect();
    prop_assert!(
        relaxed_reaches(task, state, &plan),
        "relaxed plan {:?} fails",
        plan
    );
    let mut sorted = plan.clone();
    sorted.sort();
    sorted.dedup();
    prop_assert_eq!(sorted.len(), plan.len(), "an operator was counted twice");
    prop_assert_eq!(
        plan.iter().map(|&i| task.operators()[i].cost).sum::<Cost>(),
        h
    );
    let pref = ff.preferred_operators();
    prop_assert!(pref.windows(2).all(|w| w[0] < w[1]));
    for &OpId(o) in pref {
        prop_assert!(plan.contains(&(o as usize)));
        prop_assert!(state
            .as_ref()
            .contains_all(&task.operators()[o as usize].pre));
    }
    // Without zero-cost operators and conditional effects, the helpful
    // actions are exactly the applicable operators of the relaxed plan.
    if task
        .operators()
        .iter()
        .all(|o| o.cost > 0 && o.cond_effects.is_empty())
    {
        let applicable: Vec<u32> = ff
            .relaxed_plan()
            .iter()
            .filter(|o| state.as_ref().contains_all(&task.operator(**o).pre))
            .map(|o| o.0)
            .collect();
        let mut applicable = applicable;
        applicable.sort();
        prop_assert_eq!(pref.iter().map(|o| o.0).collect::<Vec<_>>(), applicable);
    }
    Ok(())
}

/// Landmark cost partitioning (uniform with and without action
/// landmarks, optimal) in the initial state and in each successor of it,
/// reached through the path-dependent accounting as a search reaches it
/// (the landmarks are the initial state's, so other states are outside
/// the heuristic's definition): uniform <= optimal <= h*, for the
/// landmarks of every factory (`lm_hm` only on tasks without conditional
/// effects, which it does not support).
fn check_landmark_cost_partitioning(task: &Task) -> Result<(), TestCaseError> {
    use planners::landmarks::BaseFactory;
    let factories = [
        LandmarkFactoryKind::RHW,
        LandmarkFactoryKind::single(BaseFactory::Zg, false),
        LandmarkFactoryKind::single(BaseFactory::Hm1, false),
        LandmarkFactoryKind::BJOLP,
    ];
    for factory in factories {
        if factory.supports_conditional_effects() || !task.has_conditional_effects() {
            check_factory_cost_partitioning(task, factory)?;
        }
    }
    Ok(())
}

fn check_factory_cost_partitioning(
    task: &Task,
    factory: LandmarkFactoryKind,
) -> Result<(), TestCaseError> {
    let cp = |method| LandmarkCostPartitioning::new(task, factory, method);
    let mut hs = [
        cp(CostPartitioning::Uniform { alm: true }),
        cp(CostPartitioning::Uniform { alm: false }),
        cp(CostPartitioning::Optimal),
    ];
    let init = State::initial(task);
    let mut values = |s: &State, reached: &dyn Fn(&mut LandmarkCostPartitioning)| {
        hs.iter_mut()
            .map(|h| {
                reached(h);
                value(h.evaluate(s.as_ref(), false))
            })
            .collect::<Vec<Cost>>()
    };
    let check = |s: &State, v: Vec<Cost>| {
        let star = h_star(task, s);
        prop_assert!(
            v[0] <= v[2] && v[1] <= v[2],
            "{factory}: uniform {:?} > optimal",
            v
        );
        prop_assert!(
            v[2] <= star,
            "{factory}: optimal cost partitioning {} > h* {}",
            v[2],
            star
        );
        Ok(())
    };
    let v = values(&init, &|h| h.notify_initial(StateId(0), init.as_ref()));
    check(&init, v)?;
    for (k, o) in task.operators().iter().enumerate() {
        if init.as_ref().contains_all(&o.pre) {
            let t = apply(o, init.as_ref());
            let (op, id) = (OpId(k as u32), StateId(k as u32 + 1));
            let v = values(&t, &|h| {
                h.notify_transition(StateId(0), init.as_ref(), op, id, t.as_ref())
            });
            check(&t, v)?;
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn strips_heuristics_respect_their_definitions_and_order(task in tasks(false)) {
        let mut hmax = HMax::new(&task);
        let mut hadd = HAdd::new(&task);
        let mut ff = Ff::new(&task);
        let mut lmcut = LmCut::new(&task).expect("no conditional effects");
        check_landmark_cost_partitioning(&task)?;
        for s in states(&task) {
            let (max, add) = (value(hmax.evaluate(s.as_ref(), false)), value(hadd.evaluate(s.as_ref(), false)));
            prop_assert_eq!(max, fixpoint(&task, &s, false));
            prop_assert_eq!(add, fixpoint(&task, &s, true));
            let hplus = h_plus(&task, &s);
            let star = h_star(&task, &s);
            let lm = value(lmcut.evaluate(s.as_ref(), false));
            prop_assert!(max <= lm, "h-max {} > lmcut {}", max, lm);
            prop_assert!(lm <= hplus, "lmcut {} > h+ {}", lm, hplus);
            prop_assert!(hplus <= star, "h+ {} > h* {}", hplus, star);
            prop_assert_eq!(lm == INF, max == INF);
            check_ff(&task, &s, &mut ff, max, Some(hplus))?;
            let f = value(ff.evaluate(s.as_ref(), false));
            prop_assert!(f <= add, "ff {} > h-add {}", f, add);
        }
    }

    #[test]
    fn conditional_effects_follow_the_relaxed_task(task in tasks(true)) {
        let mut hmax = HMax::new(&task);
        let mut hadd = HAdd::new(&task);
        let mut ff = Ff::new(&task);
        for s in states(&task) {
            let max = value(hmax.evaluate(s.as_ref(), false));
            prop_assert_eq!(max, fixpoint(&task, &s, false));
            prop_assert_eq!(value(hadd.evaluate(s.as_ref(), false)), fixpoint(&task, &s, true));
            // h+ over operator sets is no bound here: a relaxed plan may
            // need an operator twice (once to make an effect condition true),
            // while FF, as Fast Downward's, counts each operator once.
            let star = h_star(&task, &s);
            prop_assert!(max <= star, "h-max {} > h* {}", max, star);
            check_ff(&task, &s, &mut ff, max, None)?;
        }
    }
}
