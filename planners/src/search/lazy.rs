//! Lazy best-first search (deferred evaluation): greedy and weighted A*, as
//! Fast Downward's `lazy` search engine runs them (Richter & Helmert 2009,
//! "Preferred Operators and Deferred Evaluation in Satisficing Planning";
//! the LAMA planner's search, Richter & Westphal 2010).
//!
//! The open list holds edges `(parent, operator)`, not states. An edge
//! enters with the parent's heuristic values (and, for weighted A*, the
//! child's g), so generating successors costs no heuristic evaluation; the
//! successor state is built and evaluated only when its edge is taken out.
//! If it is new (or, with reopening, reached more cheaply than before) it
//! is evaluated: a dead end is marked and dropped; otherwise it is closed,
//! tested for the goal, and expanded. Progress (a new best value of some
//! evaluator, not counting the initial state) boosts the preferred-only
//! queues by 1000, so that successors reached by preferred operators (FF's
//! helpful actions) are tried first for a while. Successors are inserted in
//! the successor generator's order: Fast Downward's defaults
//! `randomize_successors=false` and `preferred_successors_first=false`.
//!
//! Expansion counts depend on two orders: the order of the applicable
//! operators, which decides which of the equally keyed edges is taken
//! first, and the order in which FF's exploration settles facts of equal
//! cost (see `heuristics::ff`). Both follow the task's numbering, which the
//! grounder makes Fast Downward's (`ground::sas_order`): its variables in
//! its order, its operators sorted by name, and the successor generator
//! yields operators sorted by their preconditions in that numbering, as
//! Fast Downward's does, so `lazy_greedy([ff()], preferred=[ff()])`
//! expands the same states as Fast Downward's on the comparison tasks
//! (`tests/fd_expansions.rs` checks it). Greedy search is very sensitive to
//! these ties: another operator order can change its expansions by an
//! order of magnitude.
//!
//! Invariants: every state is New until its first evaluation and then
//! Closed or DeadEnd (lazy search has no Open states); a closed state's g is
//! the cost of the path its parents describe.

use super::control::Control;
use super::core::Core;
use super::evaluator::{Evaluators, Want};
use super::node::Status;
use super::registry::StateId;
use super::{EngineSpec, SearchOutcome, SearchResult, Stop};
use crate::state::{apply_into, State, StateRef};
use crate::task::{Cost, OpId, Task};

/// An open-list entry: the successor of `parent` under `op`.
#[derive(Clone, Copy, Debug)]
struct Edge {
    parent: StateId,
    op: OpId,
}

/// The engine.
pub(crate) fn run(
    task: &Task,
    spec: &EngineSpec,
    evals: &mut Evaluators<'_>,
    control: &mut Control<'_>,
) -> SearchResult {
    let mut core = Core::new(task, spec, evals);
    let mut lazy = Lazy {
        want: if evals.uses_preferred() {
            Want::Both
        } else {
            Want::Values
        },
        reopen_closed: spec.reopen_closed,
        current: StateId(0),
        edge: None,
        g: 0,
        buf: vec![0; core.words],
        applicable: Vec::new(),
    };
    let ended = lazy.search(&mut core, evals, control);
    core.finish(ended)
}

/// The state of the lazy loop beyond the [`Core`].
struct Lazy {
    /// What an evaluation computes: values, and preferred operators when
    /// some evaluator supplies them.
    want: Want,
    reopen_closed: bool,
    /// The state to handle next, the edge it was reached by (`None` for
    /// the initial state), and its g.
    current: StateId,
    edge: Option<Edge>,
    g: Cost,
    /// Buffers for the current state and its applicable operators.
    buf: Vec<u64>,
    applicable: Vec<OpId>,
}

impl Lazy {
    fn search(
        &mut self,
        core: &mut Core<'_, Edge>,
        evals: &mut Evaluators<'_>,
        control: &mut Control<'_>,
    ) -> Result<SearchOutcome, Stop> {
        let initial = State::initial(core.task);
        self.current = core.register_initial(initial.words(), evals)?;
        loop {
            core.tick(control, || 0, core.first_best())?;
            let status = core.space.status(self.current);
            let reopen = self.reopen_closed
                && status == Status::Closed
                && self.g < core.space.g(self.current);
            if status == Status::New || reopen {
                if let Some(solved) = self.visit(core, evals, control, reopen) {
                    return Ok(solved);
                }
            }
            if !self.take_next_edge(core)? {
                return Ok(SearchOutcome::Exhausted);
            }
        }
    }

    /// Evaluates the current state, new or `reopen`ed: marks a dead end, or
    /// closes it and returns the plan if it is a goal state, or expands it
    /// by inserting one edge per applicable operator.
    fn visit(
        &mut self,
        core: &mut Core<'_, Edge>,
        evals: &mut Evaluators<'_>,
        control: &Control<'_>,
        reopen: bool,
    ) -> Option<SearchOutcome> {
        let task = core.task;
        let current = self.current;
        self.buf.copy_from_slice(core.registry.get(current).words());
        let state = StateRef::new(&self.buf);
        if let Some(e) = self.edge.filter(|_| evals.has_path_dependent()) {
            evals.notify_transition(e.parent, core.registry.get(e.parent), e.op, current, state);
        }
        let want = if reopen && self.want == Want::Both {
            Want::Reopened
        } else {
            self.want
        };
        let dead = evals.evaluate_at(current, state, want);
        core.stats.evaluated += 1;
        if self.edge.is_none() {
            core.stats.initial_h = evals.first_value();
        }
        if dead {
            core.space.set_status(current, Status::DeadEnd);
            core.stats.dead_ends += 1;
            return None;
        }
        match self.edge {
            None => core.space.open_initial(current),
            Some(e) => {
                if reopen {
                    core.stats.reopened += 1;
                }
                core.space.open(current, e.parent, e.op, self.g);
            }
        }
        core.space.set_status(current, Status::Closed);
        if state.contains_all(task.goal()) {
            return Some(SearchOutcome::Solved {
                plan: core.space.path_to(current),
                cost: self.g,
            });
        }
        // The initial state sets the first best values; only later
        // improvements count as progress (and boost).
        if core.note_progress(evals) && self.edge.is_some() {
            core.open.boost_preferred();
            core.report(control, core.first_best());
        }
        let from = (self.current, self.g);
        expand(core, evals, state, from, &mut self.applicable);
        None
    }

    /// Takes the next edge and makes its successor the current state;
    /// false when the open list is empty.
    fn take_next_edge(&mut self, core: &mut Core<'_, Edge>) -> Result<bool, Stop> {
        let Some(e) = core.open.pop() else {
            return Ok(false);
        };
        let op = core.task.operator(e.op);
        apply_into(op, core.registry.get(e.parent), &mut self.buf);
        self.current = core.register(&self.buf)?;
        self.g = core.space.g(e.parent).saturating_add(op.cost);
        self.edge = Some(e);
        Ok(true)
    }
}

/// Inserts an edge per applicable operator (found into `applicable`) of
/// the state `from` = (id, g), packed in `state`, keyed by its values and
/// the successor's g.
fn expand(
    core: &mut Core<'_, Edge>,
    evals: &Evaluators<'_>,
    state: StateRef<'_>,
    (parent, g): (StateId, Cost),
    applicable: &mut Vec<OpId>,
) {
    let task = core.task;
    applicable.clear();
    core.successors.applicable(state, applicable);
    core.stats.generated += applicable.len() as u64;
    for &op in applicable.iter() {
        let new_g = g.saturating_add(task.operator(op).cost);
        if core.beyond_bound(new_g) {
            continue;
        }
        let preferred = evals.is_preferred_op(op);
        core.open
            .insert(new_g, evals.values(), preferred, Edge { parent, op });
    }
    core.stats.expanded += 1;
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::*;
    use crate::config::Engine;

    #[test]
    fn counts_match_fast_downward_on_the_dead_end_roads() {
        // Fast Downward's statistics for the same configurations on the
        // same task (its PDDL is in test_support::dead_end_roads).
        let t = dead_end_roads();
        let cases: [(Engine, Vec<TestH>, [u64; 4]); 4] = [
            // engine, heuristics, [expanded, evaluated, generated, dead ends]
            (Engine::LazyGreedy, vec![TestH::HMax], [3, 7, 6, 3]),
            (Engine::LazyGreedy, vec![TestH::GoalCount], [6, 7, 7, 0]),
            (
                Engine::LazyGreedy,
                vec![TestH::GoalCount, TestH::HMax],
                [3, 7, 6, 3],
            ),
            (Engine::LazyWAStar, vec![TestH::HMax], [3, 7, 6, 3]),
        ];
        for (engine, hs, expected) in cases {
            let r = run_config(&t, engine, &hs, &[], 2);
            let SearchOutcome::Solved { plan, cost } = &r.outcome else {
                panic!("{engine:?} {hs:?}: {:?}", r.outcome)
            };
            assert_eq!(*cost, 3);
            assert_eq!(plan_names(&t, plan), ["move a c", "move c e", "move e g"]);
            let s = r.stats;
            assert_eq!(
                [s.expanded, s.evaluated, s.generated, s.dead_ends],
                expected,
                "{engine:?} {hs:?}"
            );
        }
    }

    #[test]
    fn preferred_operators_with_boost_match_fast_downward() {
        // Fast Downward's lazy_greedy([ff()], preferred=[ff()]) on this
        // task: expanded 3, evaluated 5, generated 6, dead ends 1. FF is
        // h-max here (one path), and its helpful actions are the plan's
        // operators. Trace: a; regular queue first (priorities tie): b1,
        // a dead end; preferred queue: c, progress, boost; then e and g
        // from the boosted preferred queue.
        let t = dead_end_roads();
        let r = run_config(
            &t,
            Engine::LazyGreedy,
            &[TestH::HMax],
            &[TestH::PreferOps(vec!["move a c", "move c e", "move e g"])],
            1,
        );
        assert!(matches!(r.outcome, SearchOutcome::Solved { cost: 3, .. }));
        let s = r.stats;
        assert_eq!(
            [s.expanded, s.evaluated, s.generated, s.dead_ends],
            [3, 5, 6, 1]
        );
        assert_eq!(s.initial_h, Some(3));
    }

    #[test]
    fn exhausts_an_unsolvable_task_as_fast_downward_does() {
        let t = fuel_roads();
        let r = run_config(&t, Engine::LazyGreedy, &[TestH::HMax], &[], 1);
        assert_eq!(r.outcome, SearchOutcome::Exhausted);
        let s = r.stats;
        assert_eq!(
            [s.expanded, s.evaluated, s.generated, s.dead_ends],
            [1, 3, 2, 2]
        );
        let r = run_config(&t, Engine::LazyGreedy, &[TestH::GoalCount], &[], 1);
        assert_eq!(r.outcome, SearchOutcome::Exhausted);
        let s = r.stats;
        assert_eq!(
            [s.expanded, s.evaluated, s.generated, s.dead_ends],
            [3, 3, 2, 0]
        );
    }

    #[test]
    fn lazy_wastar_reopens_a_state_reached_more_cheaply() {
        // s -> a (1), s -> b (3), a -> b (1), b -> g (5), with h(a) = 4 and
        // h(b) = 0 and w = 1. Edges carry the parent's h: from s (h 0) all
        // get g + 0, so s->a (1) is taken before s->b (3). a's successor
        // edge a->b has key 2 + 4 = 6, s->b key 3: b is expanded at g = 3
        // first, its edge b->g has key 8; then a->b (6) reaches b at g = 2:
        // reopened. b->g again at g = 7 wins over 8.
        let t = roads(
            &["s", "a", "b", "g"],
            &[("s", "a", 1), ("s", "b", 3), ("a", "b", 1), ("b", "g", 5)],
            "s",
            "g",
        );
        let h = TestH::Table(vec![("s", 0), ("a", 4), ("b", 0), ("g", 0)]);
        let r = run_config(&t, Engine::LazyWAStar, std::slice::from_ref(&h), &[], 1);
        let SearchOutcome::Solved { plan, cost } = &r.outcome else {
            panic!("{:?}", r.outcome)
        };
        assert_eq!(*cost, 7);
        assert_eq!(plan_names(&t, plan), ["move s a", "move a b", "move b g"]);
        assert_eq!(r.stats.reopened, 1);
        // Lazy greedy does not reopen: it keeps b's first path.
        let r = run_config(&t, Engine::LazyGreedy, &[h], &[], 1);
        assert!(matches!(r.outcome, SearchOutcome::Solved { cost: 8, .. }));
        assert_eq!(r.stats.reopened, 0);
    }

    #[test]
    fn stops_at_the_time_limit() {
        let t = chain(5000);
        let spec = EngineSpec::for_config(&crate::config::SearchConfig::lazy_greedy_ff());
        let mut evals = test_evaluators(&t, &[TestH::GoalCount], &[]);
        let mut control = Control::new(std::time::Instant::now());
        control.deadline = Some(std::time::Instant::now());
        let r = crate::search::search(&t, &spec, &mut evals, &mut control);
        assert_eq!(
            r.outcome,
            SearchOutcome::Stopped(super::super::Stop::Limit(crate::planner::Limit::Time))
        );
    }
}
