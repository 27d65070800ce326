//! `goalcount()`: the number of goal facts that do not hold.
//!
//! Fast Downward's goal-count heuristic. It ignores operator costs and the
//! fact that one operator may achieve several goals, so it is neither a
//! lower nor an upper bound; it is cheap and goal-directed, which is what
//! greedy searches on simple tasks need.
//!
//! - admissible: no (one operator may achieve two goals); consistent: no;
//!   safe: yes (it never reports a dead end);
//! - preferred operators: none.
//!
//! No paper: it is folklore, used as a baseline since STRIPS-era planners.

use super::{HValue, Heuristic};
use crate::state::StateRef;
use crate::task::{FactId, Task};

/// The goal-count heuristic (see the module documentation).
#[derive(Clone, Debug)]
pub struct GoalCount<'t> {
    goal: &'t [FactId],
}

impl<'t> GoalCount<'t> {
    /// The heuristic for `task`.
    pub fn new(task: &'t Task) -> GoalCount<'t> {
        GoalCount { goal: task.goal() }
    }
}

impl Heuristic for GoalCount<'_> {
    fn name(&self) -> &'static str {
        "goalcount"
    }

    fn evaluate(&mut self, state: StateRef<'_>, _want_preferred: bool) -> HValue {
        let open = self.goal.iter().filter(|&&g| !state.contains(g)).count();
        HValue::Finite(open as u64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heuristics::testing::{op, task};
    use crate::state::State;

    #[test]
    fn counts_the_goal_facts_not_true() {
        // Goal {1, 2, 3}; the state {0, 2} misses 1 and 3. Costs play no role,
        // and an unreachable goal is still a finite count.
        let t = task(4, vec![op("x", &[0], &[1], &[], 7)], &[0, 2], &[1, 2, 3]);
        let mut h = GoalCount::new(&t);
        assert_eq!(
            h.evaluate(State::initial(&t).as_ref(), true),
            HValue::Finite(2)
        );
        assert!(h.preferred_operators().is_empty());
        let s = State::from_facts(4, &[FactId(1), FactId(2), FactId(3)]);
        assert_eq!(h.evaluate(s.as_ref(), false), HValue::Finite(0));
    }
}
