//! Eager best-first search: A*, greedy best-first and weighted A*, as Fast
//! Downward's `eager` search engine runs them (Helmert 2006, "The Fast
//! Downward Planning System"; A*: Hart, Nilsson & Raphael 1968).
//!
//! States are evaluated when generated and inserted into the open list with
//! their values; the goal test happens when a state is taken out for
//! expansion, so with an admissible heuristic A* returns an optimal plan.
//! With `reopen_closed` (A*, weighted A*) a cheaper path to an open or
//! closed state updates its parent and puts it back on the open list with
//! its cached heuristic values (heuristics are not recomputed, as Fast
//! Downward caches them); without it (greedy), only the parent pointer is
//! updated, which can only shorten the returned plan. With preferred
//! operators, the expanded state is evaluated again by the preferred
//! heuristics to get them (Fast Downward does the same); successors reached
//! by one also enter the preferred-only queues.
//!
//! Invariants: a state is Open iff it was inserted and not yet expanded
//! since its last insertion; the g of a closed state is the cost of the
//! path its parents describe.

use super::control::Control;
use super::evaluator::{Evaluators, Want};
use super::narrow::CostVec;
use super::node::{SearchSpace, Status};
use super::open_list::{KeyKind, OpenList};
use super::registry::{StateId, StateRegistry};
use super::successor::SuccessorGenerator;
use super::{EngineSpec, SearchOutcome, SearchStats, REGISTRY_FULL};
use crate::heuristics::HValue;
use crate::planner::Progress;
use crate::state::{apply_into, words_for, State, StateRef};
use crate::task::{Cost, OpId, Task};

/// Cached heuristic values of each state, one per open-list evaluator,
/// for reinsertion after a cheaper path is found, in a
/// `super::narrow::CostVec` (one byte per value while all are below 255; a
/// dead end is `Cost::MAX`, kept exactly).
struct HCache {
    per_state: usize,
    values: CostVec,
}

const DEAD: Cost = Cost::MAX;

impl HCache {
    fn store(&mut self, id: StateId, values: impl Iterator<Item = HValue>) {
        let start = id.index() * self.per_state;
        // Entries of the states in between (dead ends, states not
        // evaluated yet) are never read before they are stored.
        while self.values.len() < start + self.per_state {
            self.values.push_zero();
        }
        for (i, v) in (start..start + self.per_state).zip(values) {
            self.values.set(i, v.finite().unwrap_or(DEAD));
        }
    }

    fn get(&self, id: StateId, k: usize) -> HValue {
        match self.values.get(id.index() * self.per_state + k) {
            DEAD => HValue::DeadEnd,
            c => HValue::Finite(c),
        }
    }
}

/// The engine; [`super::search`] owns the statistics it fills in.
pub(crate) fn run(
    task: &Task,
    spec: &EngineSpec,
    evals: &mut Evaluators<'_>,
    control: &mut Control<'_>,
    stats: &mut SearchStats,
) -> SearchOutcome {
    let words = words_for(task.facts.len());
    let successors = SuccessorGenerator::new(task);
    let mut registry = StateRegistry::new(words);
    let mut space = SearchSpace::new();
    let open_evals: Vec<usize> = evals.open().to_vec();
    let mut open: OpenList<StateId> =
        OpenList::new(spec.key, &open_evals, evals.uses_preferred(), spec.boost);
    let mut cache = HCache {
        per_state: if spec.reopen_closed {
            open_evals.len()
        } else {
            0
        },
        values: CostVec::default(),
    };
    let base_memory = (successors.memory_bytes()) as u64;
    let mut best_h: Vec<Option<Cost>> = vec![None; open_evals.len()];
    let is_astar = spec.key == KeyKind::FThenH;
    let mut last_f: Option<Cost> = None;

    let initial = State::initial(task);
    let Ok((init_id, _)) = registry.insert(initial.words()) else {
        return SearchOutcome::Stopped(REGISTRY_FULL);
    };
    space.ensure(init_id);
    evals.notify_initial(init_id, initial.as_ref());
    let dead = evals.evaluate_at(init_id, initial.as_ref(), Want::Values);
    stats.evaluated += 1;
    stats.initial_h = evals.first_value();
    if dead {
        // Fast Downward reports "Initial state is a dead end" and does not
        // count it among the dead ends of eager search.
        space.set_status(init_id, Status::DeadEnd);
        stats.registered = registry.len() as u64;
        return SearchOutcome::Exhausted;
    }
    space.open_initial(init_id);
    if spec.reopen_closed {
        cache.store(init_id, open_evals.iter().map(|&i| evals.values()[i]));
    }
    note_progress(evals, &open_evals, &mut best_h);
    open.insert(0, evals.values(), false, init_id);

    let mut parent = vec![0u64; words];
    let mut child = vec![0u64; words];
    let mut applicable: Vec<OpId> = Vec::new();
    loop {
        let memory = || {
            (registry.memory_bytes() + space.memory_bytes() + open.memory_bytes()) as u64
                + base_memory
                + cache.values.memory_bytes() as u64
        };
        let snapshot = || Progress {
            expanded: stats.expanded,
            evaluated: stats.evaluated,
            generated: stats.generated,
            bound: if is_astar { last_f } else { best_h[0] },
            elapsed: Default::default(),
            plan: None,
        };
        if let Some(stop) = control.tick(memory, snapshot) {
            stats.registered = registry.len() as u64;
            return SearchOutcome::Stopped(stop);
        }

        // Take the next open state; entries of states closed since they
        // were inserted are stale.
        let id = loop {
            match open.pop() {
                None => {
                    stats.registered = registry.len() as u64;
                    return SearchOutcome::Exhausted;
                }
                Some(id) if space.status(id) == Status::Open => break id,
                Some(_) => continue,
            }
        };
        space.set_status(id, Status::Closed);
        stats.expanded += 1;
        let g = space.g(id);
        parent.copy_from_slice(registry.get(id).words());
        let state = StateRef::new(&parent);

        if is_astar {
            let f = g + cache.get(id, 0).finite().unwrap_or(0);
            if last_f.is_none_or(|l| f > l) {
                last_f = Some(f);
                control.report(|| Progress {
                    expanded: stats.expanded,
                    evaluated: stats.evaluated,
                    generated: stats.generated,
                    bound: Some(f),
                    elapsed: Default::default(),
                    plan: None,
                });
            }
        }

        if state.contains_all(&task.goal) {
            stats.registered = registry.len() as u64;
            return SearchOutcome::Solved {
                plan: space.path_to(id),
                cost: g,
            };
        }

        if evals.uses_preferred() {
            evals.evaluate_at(id, state, Want::Preferred);
        }
        applicable.clear();
        successors.applicable(state, &mut applicable);
        for &op_id in &applicable {
            let op = task.operator(op_id);
            let new_g = g.saturating_add(op.cost);
            if spec.bound.is_some_and(|b| new_g >= b) {
                continue;
            }
            apply_into(op, state, &mut child);
            stats.generated += 1;
            let Ok((sid, _)) = registry.insert(&child) else {
                stats.registered = registry.len() as u64;
                return SearchOutcome::Stopped(REGISTRY_FULL);
            };
            space.ensure(sid);
            if evals.has_path_dependent() {
                evals.notify_transition(id, state, op_id, sid, StateRef::new(&child));
            }
            let preferred = evals.is_preferred_op(op_id);
            match space.status(sid) {
                Status::DeadEnd => {}
                Status::New => {
                    let dead = evals.evaluate_at(sid, StateRef::new(&child), Want::Values);
                    stats.evaluated += 1;
                    if let Some(stop) = control.poll() {
                        stats.registered = registry.len() as u64;
                        return SearchOutcome::Stopped(stop);
                    }
                    if dead {
                        space.set_status(sid, Status::DeadEnd);
                        stats.dead_ends += 1;
                        continue;
                    }
                    space.open(sid, id, op_id, new_g);
                    if spec.reopen_closed {
                        cache.store(sid, open_evals.iter().map(|&i| evals.values()[i]));
                    }
                    open.insert(new_g, evals.values(), preferred, sid);
                    if note_progress(evals, &open_evals, &mut best_h) {
                        open.boost_preferred();
                        if !is_astar {
                            control.report(|| Progress {
                                expanded: stats.expanded,
                                evaluated: stats.evaluated,
                                generated: stats.generated,
                                bound: best_h[0],
                                elapsed: Default::default(),
                                plan: None,
                            });
                        }
                    }
                }
                status @ (Status::Open | Status::Closed) => {
                    if new_g >= space.g(sid) {
                        continue;
                    }
                    if spec.reopen_closed {
                        if status == Status::Closed {
                            stats.reopened += 1;
                        }
                        space.open(sid, id, op_id, new_g);
                        for (k, &i) in open_evals.iter().enumerate() {
                            evals.set_value(i, cache.get(sid, k));
                        }
                        open.insert(new_g, evals.values(), preferred, sid);
                    } else {
                        space.set_parent(sid, id, op_id, new_g);
                    }
                }
            }
        }
    }
}

/// Records new best values of the open-list evaluators; true if one
/// improved (Fast Downward's "New best heuristic value", which triggers
/// boosting).
pub(crate) fn note_progress(
    evals: &Evaluators<'_>,
    open_evals: &[usize],
    best: &mut [Option<Cost>],
) -> bool {
    let mut improved = false;
    for (k, &i) in open_evals.iter().enumerate() {
        if let Some(v) = evals.values()[i].finite() {
            if best[k].is_none_or(|b| v < b) {
                best[k] = Some(v);
                improved = true;
            }
        }
    }
    improved
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::*;
    use crate::config::Engine;

    #[test]
    fn the_h_cache_returns_what_was_stored() {
        let mut c = HCache {
            per_state: 2,
            values: CostVec::default(),
        };
        // State 1 first: state 0's slots are filled but never read.
        c.store(
            StateId(1),
            [HValue::Finite(3), HValue::Finite(1 << 40)].into_iter(),
        );
        c.store(StateId(0), [HValue::DeadEnd, HValue::Finite(0)].into_iter());
        assert_eq!(c.values.len(), 4);
        assert_eq!(c.get(StateId(1), 0), HValue::Finite(3));
        assert_eq!(c.get(StateId(1), 1), HValue::Finite(1 << 40));
        assert_eq!(c.get(StateId(0), 0), HValue::DeadEnd);
        assert_eq!(c.get(StateId(0), 1), HValue::Finite(0));
    }

    #[test]
    fn counts_match_fast_downward_on_the_dead_end_roads() {
        // Fast Downward's numbers for these configurations on the same task
        // (tests/data-free: the PDDL is in test_support::dead_end_roads).
        let t = dead_end_roads();
        let cases: [(Engine, TestH, u64, u64, u64, u64); 6] = [
            // engine, heuristic, expanded, evaluated, generated, dead ends
            (Engine::AStar, TestH::Blind, 7, 7, 7, 0),
            (Engine::AStar, TestH::HMax, 4, 7, 6, 3),
            (Engine::AStar, TestH::GoalCount, 7, 7, 7, 0),
            (Engine::EagerGreedy, TestH::HMax, 4, 7, 6, 3),
            (Engine::EagerGreedy, TestH::GoalCount, 7, 7, 7, 0),
            (Engine::EagerWAStar, TestH::HMax, 4, 7, 6, 3),
        ];
        for (engine, h, expanded, evaluated, generated, dead_ends) in cases {
            let r = run_config(&t, engine, std::slice::from_ref(&h), &[], 2);
            let SearchOutcome::Solved { plan, cost } = &r.outcome else {
                panic!("{engine:?} {h:?}: {:?}", r.outcome)
            };
            assert_eq!(*cost, 3, "{engine:?} {h:?}");
            assert_eq!(plan_names(&t, plan), ["move a c", "move c e", "move e g"]);
            assert_eq!(
                (
                    r.stats.expanded,
                    r.stats.evaluated,
                    r.stats.generated,
                    r.stats.dead_ends
                ),
                (expanded, evaluated, generated, dead_ends),
                "{engine:?} {h:?}"
            );
        }
    }

    #[test]
    fn exhausts_an_unsolvable_task_as_fast_downward_does() {
        // Fast Downward: blind A* expands 3, evaluates 3, generates 2;
        // h-max expands 1 (both successors are dead ends).
        let t = fuel_roads();
        let r = run_config(&t, Engine::AStar, &[TestH::Blind], &[], 1);
        assert_eq!(r.outcome, SearchOutcome::Exhausted);
        assert_eq!(
            (r.stats.expanded, r.stats.evaluated, r.stats.generated),
            (3, 3, 2)
        );
        let r = run_config(&t, Engine::AStar, &[TestH::HMax], &[], 1);
        assert_eq!(r.outcome, SearchOutcome::Exhausted);
        assert_eq!(
            (
                r.stats.expanded,
                r.stats.evaluated,
                r.stats.generated,
                r.stats.dead_ends
            ),
            (1, 3, 2, 2)
        );
    }

    #[test]
    fn astar_is_optimal_with_action_costs() {
        // s -> a (1) -> g (10); s -> b (4) -> g (4); s -> g (9): optimum 8.
        let t = roads(
            &["s", "a", "b", "g"],
            &[
                ("s", "a", 1),
                ("a", "g", 10),
                ("s", "b", 4),
                ("b", "g", 4),
                ("s", "g", 9),
            ],
            "s",
            "g",
        );
        for h in [TestH::Blind, TestH::HMax] {
            let r = run_config(&t, Engine::AStar, &[h], &[], 1);
            let SearchOutcome::Solved { plan, cost } = &r.outcome else {
                panic!("{:?}", r.outcome)
            };
            assert_eq!(*cost, 8);
            assert_eq!(plan_names(&t, plan), ["move s b", "move b g"]);
        }
    }

    #[test]
    fn astar_reopens_when_an_inconsistent_heuristic_misleads_it() {
        // s -> a (1), s -> b (3), a -> b (1), b -> g (5). With h(a) = 4 and
        // h(b) = 0 (admissible, inconsistent), A* expands b via s first
        // (f = 3), then a (f = 5) finds b at g = 2 < 3: b is reopened.
        let t = roads(
            &["s", "a", "b", "g"],
            &[("s", "a", 1), ("s", "b", 3), ("a", "b", 1), ("b", "g", 5)],
            "s",
            "g",
        );
        let h = TestH::Table(vec![("s", 0), ("a", 4), ("b", 0), ("g", 0)]);
        let r = run_config(&t, Engine::AStar, &[h], &[], 1);
        let SearchOutcome::Solved { plan, cost } = &r.outcome else {
            panic!("{:?}", r.outcome)
        };
        assert_eq!(*cost, 7);
        assert_eq!(plan_names(&t, plan), ["move s a", "move a b", "move b g"]);
        assert_eq!(r.stats.reopened, 1);
    }

    #[test]
    fn greedy_without_reopening_still_takes_the_cheaper_parent() {
        // Same graph; greedy on that table expands s, then b (h 0 < 4),
        // which generates g at g = 8; g (h 0) is popped before a (h 4), so
        // the cheaper path through a is never seen and the plan costs 8.
        let t = roads(
            &["s", "a", "b", "g"],
            &[("s", "a", 1), ("s", "b", 3), ("a", "b", 1), ("b", "g", 5)],
            "s",
            "g",
        );
        let h = TestH::Table(vec![("s", 0), ("a", 4), ("b", 0), ("g", 0)]);
        let r = run_config(&t, Engine::EagerGreedy, &[h], &[], 1);
        let SearchOutcome::Solved { cost, .. } = &r.outcome else {
            panic!("{:?}", r.outcome)
        };
        assert_eq!(*cost, 8);
        assert_eq!(r.stats.reopened, 0);
    }

    #[test]
    fn initial_goal_state_gives_the_empty_plan() {
        let t = roads(&["s"], &[], "s", "s");
        let r = run_config(&t, Engine::AStar, &[TestH::Blind], &[], 1);
        assert_eq!(
            r.outcome,
            SearchOutcome::Solved {
                plan: vec![],
                cost: 0
            }
        );
        assert_eq!(r.stats.expanded, 1);
    }

    #[test]
    fn preferred_operators_feed_the_preferred_queue() {
        // Eager greedy with goal count (1 in every non-goal state) and
        // preferred operators from a heuristic that prefers the operators
        // of the plan. Without them, FIFO expands a, b1, b2, b3, c, e, g.
        // With them, pops alternate between the regular and the
        // preferred-only queue (ties go to the regular one): a (regular),
        // c (preferred), b1 (regular), e (preferred), and then g, which has
        // the smallest key of the regular queue: 5 expansions.
        let t = dead_end_roads();
        let plain = run_config(&t, Engine::EagerGreedy, &[TestH::GoalCount], &[], 1);
        let pref = run_config(
            &t,
            Engine::EagerGreedy,
            &[TestH::GoalCount],
            &[TestH::PreferOps(vec!["move a c", "move c e", "move e g"])],
            1,
        );
        for r in [&plain, &pref] {
            let SearchOutcome::Solved { cost, .. } = r.outcome else {
                panic!("{:?}", r.outcome)
            };
            assert_eq!(cost, 3);
        }
        assert_eq!(plain.stats.expanded, 7);
        assert_eq!(pref.stats.expanded, 5);
    }

    #[test]
    fn stops_when_cancelled() {
        let t = chain(2000);
        let flag = std::sync::atomic::AtomicBool::new(true);
        let spec = EngineSpec::for_config(&crate::config::SearchConfig::astar(
            crate::config::HeuristicKind::Blind,
        ));
        let mut evals = test_evaluators(&t, &[TestH::Blind], &[]);
        let mut control = Control::new(std::time::Instant::now());
        control.cancel = Some(&flag);
        let r = crate::search::search(&t, &spec, &mut evals, &mut control);
        assert_eq!(
            r.outcome,
            SearchOutcome::Stopped(super::super::Stop::Cancelled)
        );
        assert_eq!(r.stats.expanded, 0);
    }
}
