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
use super::core::Core;
use super::evaluator::{Evaluators, Want};
use super::narrow::CostVec;
use super::node::Status;
use super::open_list::KeyKind;
use super::registry::StateId;
use super::{EngineSpec, SearchOutcome, SearchResult, Stop};
use crate::heuristics::HValue;
use crate::state::{apply_into, State, StateRef};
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

/// The engine.
pub(crate) fn run(
    task: &Task,
    spec: &EngineSpec,
    evals: &mut Evaluators<'_>,
    control: &mut Control<'_>,
) -> SearchResult {
    let mut core = Core::new(task, spec, evals);
    let mut eager = Eager {
        cache: HCache {
            per_state: if spec.reopen_closed || spec.tree.is_some() || spec.lazy_evaluator {
                core.open_evals.len()
            } else {
                0
            },
            values: CostVec::default(),
        },
        reopen_closed: spec.reopen_closed,
        reinsert_open: spec.tree.is_some(),
        lazy_evaluator: spec.lazy_evaluator,
        is_astar: spec.key == KeyKind::FThenH && spec.tree.is_none(),
        last_f: None,
        child: vec![0; core.words],
        applicable: Vec::new(),
    };
    let ended = eager.search(&mut core, evals, control);
    core.finish(ended)
}

/// The state of the eager loop beyond the [`Core`].
struct Eager {
    cache: HCache,
    reopen_closed: bool,
    /// Whether an open state reached more cheaply goes into the open list
    /// again with its new g also without `reopen_closed`, as the installed
    /// Fast Downward's `eager` does (`update_open_node_parent`); the
    /// named engines keep the parent update only, as older versions did.
    reinsert_open: bool,
    /// `astar(H, lazy_evaluator=H)`: see [`Eager::reevaluate`].
    lazy_evaluator: bool,
    /// A* reports progress by f-layer, the other engines by best h.
    is_astar: bool,
    /// The f-value of the last A* expansion.
    last_f: Option<Cost>,
    /// Buffers for a successor state and the applicable operators.
    child: Vec<u64>,
    applicable: Vec<OpId>,
}

impl Eager {
    fn search(
        &mut self,
        core: &mut Core<'_, StateId>,
        evals: &mut Evaluators<'_>,
        control: &mut Control<'_>,
    ) -> Result<SearchOutcome, Stop> {
        let task = core.task;
        let initial = State::initial(task);
        let init_id = core.register_initial(initial.words(), evals)?;
        let dead = evals.evaluate_at(init_id, initial.as_ref(), Want::Values);
        core.stats.evaluated += 1;
        core.stats.initial_h = evals.first_value();
        if dead {
            // Fast Downward reports "Initial state is a dead end" and does not
            // count it among the dead ends of eager search.
            core.space.set_status(init_id, Status::DeadEnd);
            return Ok(SearchOutcome::Exhausted);
        }
        core.space.open_initial(init_id);
        if self.cache.per_state > 0 {
            self.cache
                .store(init_id, core.open_evals.iter().map(|&i| evals.values()[i]));
        }
        core.note_progress(evals);
        core.open.insert(0, evals.values(), false, init_id);

        let mut parent = vec![0u64; core.words];
        loop {
            let bound = if self.is_astar {
                self.last_f
            } else {
                core.first_best()
            };
            core.tick(control, || self.cache.values.memory_bytes() as u64, bound)?;

            // Take the next open state; entries of states closed since they
            // were inserted are stale.
            let id = loop {
                match core.open.pop() {
                    None => return Ok(SearchOutcome::Exhausted),
                    Some(id) if core.space.status(id) == Status::Open => break id,
                    Some(_) => continue,
                }
            };
            let g = core.space.g(id);
            parent.copy_from_slice(core.registry.get(id).words());
            let state = StateRef::new(&parent);
            if self.lazy_evaluator && !self.reevaluate(core, evals, id, g, state) {
                continue;
            }
            core.space.set_status(id, Status::Closed);
            core.stats.expanded += 1;

            if self.is_astar {
                let f = g + self.cache.get(id, 0).finite().unwrap_or(0);
                if self.last_f.is_none_or(|l| f > l) {
                    self.last_f = Some(f);
                    core.report(control, Some(f));
                }
            }

            if state.contains_all(task.goal()) {
                return Ok(SearchOutcome::Solved {
                    plan: core.space.path_to(id),
                    cost: g,
                });
            }
            self.expand(core, evals, control, id, state)?;
        }
    }

    /// `lazy_evaluator`: evaluates the open state `id` (path cost `g`,
    /// packed in `state`) again before its expansion, as Fast Downward
    /// does. A dead end is marked and dropped; a changed value puts the
    /// state back into the open list with it. True if the state is to be
    /// expanded now.
    fn reevaluate(
        &mut self,
        core: &mut Core<'_, StateId>,
        evals: &mut Evaluators<'_>,
        id: StateId,
        g: Cost,
        state: StateRef<'_>,
    ) -> bool {
        let old = self.cache.get(id, 0);
        if evals.evaluate_at(id, state, Want::Values) {
            core.space.set_status(id, Status::DeadEnd);
            core.stats.dead_ends += 1;
            return false;
        }
        let values = core.open_evals.iter().map(|&i| evals.values()[i]);
        if values.clone().next() == Some(old) {
            return true;
        }
        self.cache.store(id, values);
        core.open.insert(g, evals.values(), false, id);
        false
    }

    /// Generates the successors of the closed state `id` (packed in
    /// `state`), evaluates the new ones and inserts them, and reopens or
    /// re-parents the ones reached more cheaply.
    fn expand(
        &mut self,
        core: &mut Core<'_, StateId>,
        evals: &mut Evaluators<'_>,
        control: &mut Control<'_>,
        id: StateId,
        state: StateRef<'_>,
    ) -> Result<(), Stop> {
        let task = core.task;
        let g = core.space.g(id);
        if evals.uses_preferred() {
            evals.evaluate_at(id, state, Want::Preferred);
        }
        self.applicable.clear();
        core.successors.applicable(state, &mut self.applicable);
        for &op_id in &self.applicable {
            let op = task.operator(op_id);
            let new_g = g.saturating_add(op.cost);
            if core.beyond_bound(new_g) {
                continue;
            }
            apply_into(op, state, &mut self.child);
            core.stats.generated += 1;
            let sid = core.register(&self.child)?;
            if evals.has_path_dependent() {
                evals.notify_transition(id, state, op_id, sid, StateRef::new(&self.child));
            }
            let preferred = evals.is_preferred_op(op_id);
            match core.space.status(sid) {
                Status::DeadEnd => {}
                Status::New => {
                    let dead = evals.evaluate_at(sid, StateRef::new(&self.child), Want::Values);
                    core.stats.evaluated += 1;
                    if let Some(stop) = control.poll() {
                        return Err(stop);
                    }
                    if dead {
                        core.space.set_status(sid, Status::DeadEnd);
                        core.stats.dead_ends += 1;
                        continue;
                    }
                    core.space.open(sid, id, op_id, new_g);
                    if self.cache.per_state > 0 {
                        self.cache
                            .store(sid, core.open_evals.iter().map(|&i| evals.values()[i]));
                    }
                    core.open.insert(new_g, evals.values(), preferred, sid);
                    if core.note_progress(evals) {
                        core.open.boost_preferred();
                        if !self.is_astar {
                            core.report(control, core.first_best());
                        }
                    }
                }
                status @ (Status::Open | Status::Closed) => {
                    if new_g >= core.space.g(sid) {
                        continue;
                    }
                    if self.reopen_closed || (self.reinsert_open && status == Status::Open) {
                        if status == Status::Closed {
                            core.stats.reopened += 1;
                        }
                        core.space.open(sid, id, op_id, new_g);
                        for (k, &i) in core.open_evals.iter().enumerate() {
                            evals.set_value(i, self.cache.get(sid, k));
                        }
                        core.open.insert(new_g, evals.values(), preferred, sid);
                    } else {
                        core.space.set_parent(sid, id, op_id, new_g);
                    }
                }
            }
        }
        Ok(())
    }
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
