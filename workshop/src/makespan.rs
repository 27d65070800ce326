//! Planning for time: plans whose parallel execution is shortest.
//!
//! The cost objective ([`crate::planning`]) finds the cheapest sequence and
//! then schedules it; a plan with more steps can finish sooner when the arms
//! share the work better. This module searches the parallel steps directly,
//! as Graphplan's parallel plans do: a transition is a non-empty set of
//! operations that act in one time step, which is allowed when
//! - every operation is applicable in the state before the step;
//! - no two of them use the same arm or work in the same zone (the
//!   collision rule of [`crate::execution::schedule`]);
//! - no two interfere ([`crate::execution::schedule::interference`], both
//!   ways), so that every order within the step is valid and reaches the
//!   same arrangement;
//! - the arms on one rail keep their order ([`crate::world::rail`]).
//!
//! The search is A* on the number of time steps, with ties broken towards
//! the cheaper plan. Its heuristic ([`makespan_bound`]) is admissible: each
//! unsatisfied goal relation names a block that must still be grasped and
//! placed (two actions, one after the other) or only placed or grasped (one
//! action); distinct blocks need distinct actions, and a time step holds at
//! most one action per arm and per zone. So the first goal state taken from
//! the open list ends a makespan-optimal plan. States are arrangements
//! (where every block is, and where every travelling arm is), so towers
//! listed in another order are one state.
//!
//! Travel: a travelling arm's moves are operations like the others (one
//! time step per hop, one action per arm per step), so a makespan-optimal
//! plan counts the time its arms spend travelling; the bound ignores
//! moves and stays admissible. Moves into one zone never share a step (the
//! collision rule), and every operation of a step is applicable before it,
//! so arms of one travelling rail never pass.
//!
//! The search stops when its caller says so, or after [`MAX_STATES`] states; the
//! caller then falls back to the cost objective and the exact scheduler,
//! whose makespan is the best known and whose lower bound is reported.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use planners::task::Cost;

use crate::execution::schedule::interference_in;
use crate::goal::{Goal, Relation};
use crate::world::{BlockId, Operation, Position, World, ZoneId};

/// The most states the search keeps before it gives up.
pub const MAX_STATES: usize = 500_000;

/// A plan as parallel time steps.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParallelPlan {
    /// The operations of each time step, in an order that is valid (every
    /// order is).
    pub time_steps: Vec<Vec<Operation>>,
    /// The plan's cost (the sum of its operations' move costs).
    pub cost: Cost,
}

impl ParallelPlan {
    /// The number of time steps.
    pub fn makespan(&self) -> usize {
        self.time_steps.len()
    }

    /// The operations in time order.
    pub fn operations(&self) -> Vec<Operation> {
        self.time_steps.iter().flatten().copied().collect()
    }
}

/// What the search found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MakespanOutcome {
    /// A makespan-optimal plan.
    Solved {
        /// The plan.
        plan: ParallelPlan,
        /// States taken from the open list.
        expanded: usize,
    },
    /// No plan reaches the goal.
    Unsolvable {
        /// States taken from the open list.
        expanded: usize,
    },
    /// The deadline or the state cap came first.
    LimitReached {
        /// The largest f-value the search completed: a proved lower bound
        /// on the optimal makespan.
        lower_bound: usize,
        /// States taken from the open list.
        expanded: usize,
    },
}

/// An admissible estimate of the time steps from `world` to `goal` (see
/// the module documentation).
pub fn makespan_bound(world: &World, goal: &Goal) -> usize {
    let ws = world.workspace();
    // Per block: the actions it still needs (0, 1 or 2).
    let mut need = vec![0usize; ws.blocks().len()];
    let mut want = |b: BlockId, n: usize| need[b.index()] = need[b.index()].max(n);
    let moves = |b: BlockId| -> usize {
        if matches!(world.position(b), Some(Position::Held(_))) {
            1
        } else {
            2
        }
    };
    let mut unsatisfied = false;
    for r in &goal.relations {
        if r.holds(world) {
            continue;
        }
        unsatisfied = true;
        match *r {
            Relation::On { top: b, .. }
            | Relation::OnTable { block: b, .. }
            | Relation::At { block: b, .. } => want(b, moves(b)),
            Relation::Clear(b) => match world.above(b) {
                Some(c) => want(c, 2),
                None => want(b, 1),
            },
            Relation::Holding { block, .. } => want(block, 1),
            Relation::ArmEmpty(a) => {
                if let Some(b) = world.held(a) {
                    want(b, 1);
                }
            }
        }
    }
    if !unsatisfied {
        return 0;
    }
    let actions: usize = need.iter().sum();
    let per_step = ws.arms().len().min(ws.zones().len()).max(1);
    let longest = need.iter().copied().max().unwrap_or(0);
    longest.max(actions.div_ceil(per_step)).max(1)
}

/// A search state: where every block is, and where every travelling arm
/// is (`None` for the others).
type Key = (Vec<Option<Position>>, Vec<Option<ZoneId>>);

/// The state key of `world`.
fn key(world: &World) -> Key {
    let blocks = (0..world.workspace().blocks().len())
        .map(|b| world.position(BlockId(b as u32)))
        .collect();
    (blocks, world.positions().to_vec())
}

/// Every allowed set of operations for one time step from `world` (see the
/// module documentation).
fn steps(world: &World) -> Vec<Vec<Operation>> {
    let ops = world.applicable();
    let mut out = Vec::new();
    let mut chosen: Vec<Operation> = Vec::new();
    fn extend(
        ws: &crate::world::Workspace,
        ops: &[Operation],
        k: usize,
        chosen: &mut Vec<Operation>,
        out: &mut Vec<Vec<Operation>>,
    ) {
        if k == ops.len() {
            if !chosen.is_empty() {
                out.push(chosen.clone());
            }
            return;
        }
        let op = ops[k];
        let fits = chosen.iter().all(|c| {
            c.arm() != op.arm()
                && c.zone() != op.zone()
                && interference_in(ws, c, &op).is_none()
                && interference_in(ws, &op, c).is_none()
        });
        if fits {
            chosen.push(op);
            if crate::world::rail::step_allowed(ws, chosen.iter()) {
                extend(ws, ops, k + 1, chosen, out);
            }
            chosen.pop();
        }
        extend(ws, ops, k + 1, chosen, out);
    }
    extend(world.workspace(), &ops, 0, &mut chosen, &mut out);
    out
}

/// A node of the search: its world, and how it was reached.
struct Node {
    world: World,
    g: usize,
    cost: Cost,
    parent: Option<(usize, Vec<Operation>)>,
}

/// Searches for a makespan-optimal plan from `world` to `goal` until `stop`
/// says so (it is asked every 256 expansions; see the module
/// documentation).
pub fn plan_makespan(world: &World, goal: &Goal, stop: &dyn Fn() -> bool) -> MakespanOutcome {
    let mut nodes = vec![Node {
        world: world.clone(),
        g: 0,
        cost: 0,
        parent: None,
    }];
    let mut best: HashMap<Key, (usize, Cost)> = HashMap::new();
    best.insert(key(world), (0, 0));
    // (f, g descending, cost, node): pop the smallest f, then the deepest
    // node, then the cheapest.
    let mut open = BinaryHeap::new();
    open.push(Reverse((
        makespan_bound(world, goal),
        Reverse(0usize),
        0 as Cost,
        0usize,
    )));
    let mut expanded = 0;
    let mut lower_bound = 0;
    while let Some(Reverse((f, _, _, n))) = open.pop() {
        let (g, cost) = (nodes[n].g, nodes[n].cost);
        if best.get(&key(&nodes[n].world)) != Some(&(g, cost)) {
            continue; // a better path to this state was found since
        }
        lower_bound = lower_bound.max(f);
        if goal.unsatisfied(&nodes[n].world).is_empty() {
            return MakespanOutcome::Solved {
                plan: path(&nodes, n),
                expanded,
            };
        }
        expanded += 1;
        let out_of_time = expanded.is_multiple_of(256) && stop();
        if out_of_time || nodes.len() > MAX_STATES {
            return MakespanOutcome::LimitReached {
                lower_bound,
                expanded,
            };
        }
        for step in steps(&nodes[n].world) {
            // An allowed step applies in any order (module documentation),
            // so applying it in list order cannot fail; a refusal would be
            // a bug of `steps`, and such a step is dropped, never half done.
            let mut next = nodes[n].world.clone();
            let Some(step_cost) = step
                .iter()
                .map(|op| next.apply(op).map(|event| event.cost))
                .sum::<Result<Cost, _>>()
                .ok()
            else {
                continue;
            };
            let (g2, cost2) = (g + 1, cost + step_cost);
            let k = key(&next);
            if best
                .get(&k)
                .is_some_and(|&(bg, bc)| (bg, bc) <= (g2, cost2))
            {
                continue;
            }
            best.insert(k, (g2, cost2));
            let h = makespan_bound(&next, goal);
            nodes.push(Node {
                world: next,
                g: g2,
                cost: cost2,
                parent: Some((n, step)),
            });
            open.push(Reverse((g2 + h, Reverse(g2), cost2, nodes.len() - 1)));
        }
    }
    MakespanOutcome::Unsolvable { expanded }
}

fn path(nodes: &[Node], mut n: usize) -> ParallelPlan {
    let cost = nodes[n].cost;
    let mut time_steps = Vec::new();
    while let Some((parent, step)) = &nodes[n].parent {
        time_steps.push(step.clone());
        n = *parent;
    }
    time_steps.reverse();
    ParallelPlan { time_steps, cost }
}

#[cfg(test)]
mod tests {
    use std::collections::HashSet;

    use super::*;
    use crate::scenario::generate::{generate, GenParams};
    use crate::scenario::Scenario;

    /// The optimal makespan by breadth-first search over the same steps.
    fn bfs(world: &World, goal: &Goal, limit: usize) -> Option<usize> {
        let mut layer = vec![world.clone()];
        let mut seen: HashSet<Key> = HashSet::from([key(world)]);
        for depth in 0..=limit {
            if layer.iter().any(|w| goal.unsatisfied(w).is_empty()) {
                return Some(depth);
            }
            let mut next = Vec::new();
            for w in &layer {
                for step in steps(w) {
                    let mut v = w.clone();
                    for op in &step {
                        v.apply(op).unwrap();
                    }
                    if seen.insert(key(&v)) {
                        next.push(v);
                    }
                }
            }
            layer = next;
        }
        None
    }

    /// Every order within every time step executes and reaches the goal.
    fn check_plan(world: &World, goal: &Goal, plan: &ParallelPlan) {
        let mut w = world.clone();
        for step in &plan.time_steps {
            let mut reversed = w.clone();
            for op in step.iter().rev() {
                reversed.apply(op).unwrap();
            }
            for op in step {
                w.apply(op).unwrap();
            }
            assert!(w.same_arrangement(&reversed));
            for (i, a) in step.iter().enumerate() {
                for b in &step[i + 1..] {
                    assert_ne!(a.arm(), b.arm());
                    assert_ne!(a.zone(), b.zone());
                }
            }
        }
        assert!(goal.unsatisfied(&w).is_empty());
    }

    #[test]
    fn makespans_equal_breadth_first_search_on_small_scenarios() {
        for seed in 0..25 {
            let s = generate(&GenParams {
                blocks: 4,
                arms: 2,
                zones: 3,
                seed,
            })
            .unwrap();
            let outcome = plan_makespan(&s.world, &s.goal, &|| false);
            let MakespanOutcome::Solved { plan, .. } = outcome else {
                panic!("seed {seed}: {outcome:?}");
            };
            check_plan(&s.world, &s.goal, &plan);
            assert_eq!(
                Some(plan.makespan()),
                bfs(&s.world, &s.goal, plan.makespan()),
                "seed {seed}"
            );
            assert!(makespan_bound(&s.world, &s.goal) <= plan.makespan());
        }
    }

    #[test]
    fn two_arms_beat_the_cost_optimal_plans_schedule_on_the_default_scenario() {
        let s = Scenario::default_scenario();
        let MakespanOutcome::Solved { plan, .. } = plan_makespan(&s.world, &s.goal, &|| false)
        else {
            panic!("the default scenario is solvable");
        };
        check_plan(&s.world, &s.goal, &plan);
        // The cost-optimal plan (10 steps) schedules in 8 time steps.
        assert!(plan.makespan() <= 8, "makespan {}", plan.makespan());
        let mut end = s.world.clone();
        for op in plan.operations() {
            end.apply(&op).unwrap();
        }
        assert_eq!(makespan_bound(&end, &s.goal), 0);
    }

    #[test]
    fn a_passed_deadline_reports_a_bound() {
        let s = generate(&GenParams {
            blocks: 9,
            arms: 3,
            zones: 5,
            seed: 11,
        })
        .unwrap();
        match plan_makespan(&s.world, &s.goal, &|| true) {
            MakespanOutcome::LimitReached { lower_bound, .. } => {
                assert!(lower_bound >= makespan_bound(&s.world, &s.goal));
            }
            MakespanOutcome::Solved { plan, .. } => check_plan(&s.world, &s.goal, &plan),
            MakespanOutcome::Unsolvable { .. } => panic!("generated scenarios are solvable"),
        }
    }
}
