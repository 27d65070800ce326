//! `blind()`: 0 in a goal state, the cheapest operator cost elsewhere.
//!
//! This is Fast Downward's blind heuristic: it distinguishes goal states
//! from the rest and nothing more, so A* with it is uniform-cost search with
//! goal-aware tie-breaking. Every non-goal state needs at least one more
//! operator, hence the minimum operator cost is a lower bound.
//!
//! - admissible: yes; consistent: yes; safe: yes (the only dead end it
//!   reports is a non-goal state of a task without operators, where Fast
//!   Downward would report `i32::MAX`);
//! - preferred operators: none.
//!
//! No paper: it is the baseline every search paper measures against.

use super::{HValue, Heuristic};
use crate::state::StateRef;
use crate::task::{Cost, FactId, Task};

/// The blind heuristic (see the module documentation).
#[derive(Clone, Debug)]
pub struct Blind<'t> {
    goal: &'t [FactId],
    /// The cheapest operator cost, `None` for a task without operators.
    min_cost: Option<Cost>,
}

impl<'t> Blind<'t> {
    /// The heuristic for `task`.
    pub fn new(task: &'t Task) -> Blind<'t> {
        Blind {
            goal: task.goal(),
            min_cost: task.operators().iter().map(|o| o.cost).min(),
        }
    }
}

impl Heuristic for Blind<'_> {
    fn name(&self) -> &'static str {
        "blind"
    }

    fn evaluate(&mut self, state: StateRef<'_>, _want_preferred: bool) -> HValue {
        if state.contains_all(self.goal) {
            return HValue::Finite(0);
        }
        match self.min_cost {
            Some(c) => HValue::Finite(c),
            None => HValue::DeadEnd,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heuristics::testing::{op, task};
    use crate::state::State;

    #[test]
    fn zero_in_goal_states_and_cheapest_cost_elsewhere() {
        // Facts a=0 g=1; operators of cost 3 and 2.
        let t = task(
            2,
            vec![op("x", &[0], &[1], &[], 3), op("y", &[1], &[0], &[], 2)],
            &[0],
            &[1],
        );
        let mut h = Blind::new(&t);
        let init = State::initial(&t);
        assert_eq!(h.evaluate(init.as_ref(), true), HValue::Finite(2));
        assert!(h.preferred_operators().is_empty());
        let goal = State::from_facts(2, &[FactId(1)]);
        assert_eq!(h.evaluate(goal.as_ref(), false), HValue::Finite(0));
    }

    #[test]
    fn zero_cost_operators_make_it_zero_everywhere() {
        let t = task(2, vec![op("x", &[0], &[1], &[], 0)], &[0], &[1]);
        let init = State::initial(&t);
        assert_eq!(
            Blind::new(&t).evaluate(init.as_ref(), false),
            HValue::Finite(0)
        );
    }

    #[test]
    fn a_task_without_operators_is_a_dead_end_outside_the_goal() {
        let t = task(2, vec![], &[0], &[1]);
        let mut h = Blind::new(&t);
        assert_eq!(
            h.evaluate(State::initial(&t).as_ref(), false),
            HValue::DeadEnd
        );
        let goal = State::from_facts(2, &[FactId(1)]);
        assert_eq!(h.evaluate(goal.as_ref(), false), HValue::Finite(0));
    }
}
