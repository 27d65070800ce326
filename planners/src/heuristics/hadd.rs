//! `add()`: the additive heuristic of Bonet & Geffner (2001), "Planning as
//! heuristic search", Artificial Intelligence 129.
//!
//! In the delete relaxation, the cost of a fact is 0 if it holds and
//! otherwise the cheapest `cost(o) + Σ_{p ∈ pre(o)} h(p)` over its
//! achievers `o`; the value of a state is the sum over the goal facts. It
//! assumes subgoals are independent, so operators that serve several
//! subgoals are counted once per subgoal: informative, not a bound. It is
//! computed by the shared Dijkstra-like exploration of [`super::relaxed`];
//! conditional effects are relaxed operators whose precondition includes
//! the effect condition, as in Fast Downward's relaxed task. Sums saturate
//! just below infinity.
//!
//! - admissible: no; consistent: no; safe: yes (a dead end means the goal
//!   is unreachable even ignoring deletes);
//! - preferred operators: none (Fast Downward's `add()` computes them, but
//!   nobody uses them; FF's helpful actions come from [`super::ff`]).

use super::relaxed::{Combine, Exploration, RelaxedTask, INF};
use super::{HValue, Heuristic};
use crate::state::StateRef;
use crate::task::Task;

/// The h-add heuristic (see the module documentation).
#[derive(Clone, Debug)]
pub struct HAdd {
    rt: RelaxedTask,
    ex: Exploration,
}

impl HAdd {
    /// The heuristic for `task`.
    pub fn new(task: &Task) -> HAdd {
        let rt = RelaxedTask::new(task);
        let ex = Exploration::new(&rt);
        HAdd { rt, ex }
    }
}

impl Heuristic for HAdd {
    fn name(&self) -> &'static str {
        "add"
    }

    fn evaluate(&mut self, state: StateRef<'_>, _want_preferred: bool) -> HValue {
        match self.ex.run(&self.rt, state, Combine::Sum) {
            INF => HValue::DeadEnd,
            h => HValue::Finite(h),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heuristics::testing::*;
    use crate::state::State;
    use crate::task::FactId;

    fn hadd(t: &Task) -> HValue {
        HAdd::new(t).evaluate(State::initial(t).as_ref(), true)
    }

    #[test]
    fn chain_and_fork_is_three() {
        // c = 1, b = 1, d = 1 + 1 = 2: 1 + 2 = 3.
        assert_eq!(hadd(&chain_and_fork()), HValue::Finite(3));
    }

    #[test]
    fn shared_prefix_counts_the_prefix_per_goal() {
        // p = 2, g1 = min(2 + 1, 0 + 2) = 2, g2 = g3 = 2 + 1 = 3: 8.
        assert_eq!(hadd(&shared_prefix()), HValue::Finite(8));
    }

    #[test]
    fn an_unreachable_goal_is_a_dead_end() {
        assert_eq!(hadd(&dead_end()), HValue::DeadEnd);
    }

    #[test]
    fn conditional_effects_need_their_condition() {
        // b = 1, c = 1, g = 1 + (a = 0) + (c = 1) = 2.
        assert_eq!(hadd(&conditional(&[1, 3])), HValue::Finite(3));
        assert_eq!(hadd(&conditional(&[3])), HValue::Finite(2));
    }

    #[test]
    fn zero_cost_operators_add_nothing() {
        // b = 0, g = 1, h = 1.
        assert_eq!(hadd(&zero_cost()), HValue::Finite(1));
    }

    #[test]
    fn operators_without_preconditions_fire_at_the_start() {
        // b = 2, c = 1, g = 1 + 2 + 1 = 4.
        assert_eq!(hadd(&no_preconditions()), HValue::Finite(4));
    }

    #[test]
    fn evaluates_any_state() {
        // In {p} of shared_prefix: g1 = 1, g2 = 1, g3 = 1 (a is unreachable
        // but not needed): 3.
        let t = shared_prefix();
        let mut h = HAdd::new(&t);
        let p = State::from_facts(5, &[FactId(1)]);
        assert_eq!(h.evaluate(p.as_ref(), false), HValue::Finite(3));
        assert_eq!(
            h.evaluate(State::initial(&t).as_ref(), false),
            HValue::Finite(8)
        );
    }

    #[test]
    fn huge_costs_saturate_instead_of_overflowing() {
        // Two goals of cost 2^63 each: the sum saturates but stays finite.
        let big = 1u64 << 63;
        let t = task(
            3,
            vec![op("x", &[0], &[1], &[], big), op("y", &[0], &[2], &[], big)],
            &[0],
            &[1, 2],
        );
        assert_eq!(hadd(&t), HValue::Finite(u64::MAX - 1));
    }
}
