//! `bfws_novelty()`: the evaluation of best-first width search (Lipovetzky
//! and Geffner 2017, "Best-First Width Search: Exploration and
//! Exploitation in Classical Planning", AAAI), with novelty over the goal
//! count and the landmark count: the engine `bfws()` is
//! `eager(single(bfws_novelty()))`.
//!
//! A state `s` gets the triple `(w, #g, #l)`, compared lexicographically:
//! `#g` the goal facts false in `s`, `#l` the landmarks still to achieve
//! (`landmark_sum` over `lm_reasonable_orders_hps(lm_rhw())` on unit
//! costs, path-dependent), and `w` the novelty of `s` among the states
//! evaluated before with the same `(#g, #l)`: 1 if one of its facts is
//! new there, 2 if a pair of its facts is, 3 otherwise. Every state's
//! facts and pairs then enter the tables of its `(#g, #l)`. The triple is
//! packed into one value, `w` in the bits from 40, `#g` from 20, `#l`
//! below; a dead end of the landmark count is a dead end.
//!
//! Deviations: pairs are not tracked once the pair table holds
//! [`MAX_PAIRS`] entries (every state then has novelty 1 or 3), to bound
//! memory; evaluation allocates as the tables grow (the one heuristic
//! besides `landmark_cp`'s optimal partitioning that does).
//!
//! - admissible: no; consistent: no; safe: yes (dead ends are the
//!   landmark count's, which is safe);
//! - preferred operators: none; path-dependent: yes (the landmark count).

use rustc_hash::FxHashSet;

use super::landmark_sum::LandmarkSum;
use super::{HValue, Heuristic};
use crate::landmarks::{LandmarkFactoryKind, LandmarkStats};
use crate::state::{StateId, StateRef};
use crate::task::{Cost, FactId, OpId, Task};

/// Most fact pairs kept in the novelty-2 table.
pub(crate) const MAX_PAIRS: usize = 1 << 24;

/// See the module documentation.
pub(crate) struct BfwsNovelty<'t> {
    goal: &'t [FactId],
    landmarks: LandmarkSum,
    /// (partition, fact) seen.
    facts_seen: FxHashSet<(u64, u32)>,
    /// (partition, smaller fact, larger fact) seen.
    pairs_seen: FxHashSet<(u64, u32, u32)>,
    true_facts: Vec<u32>,
}

impl<'t> BfwsNovelty<'t> {
    /// The evaluation for `task`.
    pub(crate) fn new(task: &'t Task) -> BfwsNovelty<'t> {
        let unit = task.with_adjusted_costs(|_| 1);
        BfwsNovelty {
            goal: task.goal(),
            landmarks: LandmarkSum::new(&unit, LandmarkFactoryKind::RHW_REASONABLE, false),
            facts_seen: FxHashSet::default(),
            pairs_seen: FxHashSet::default(),
            true_facts: Vec::new(),
        }
    }

    /// The novelty of the facts in `self.true_facts` in `partition`, after
    /// which they are recorded there.
    fn novelty(&mut self, partition: u64) -> Cost {
        let mut w = 3;
        for &f in &self.true_facts {
            if self.facts_seen.insert((partition, f)) {
                w = 1;
            }
        }
        let track_pairs = self.pairs_seen.len() < MAX_PAIRS;
        for (i, &a) in self.true_facts.iter().enumerate() {
            for &b in &self.true_facts[i + 1..] {
                if track_pairs && self.pairs_seen.insert((partition, a, b)) && w == 3 {
                    w = 2;
                }
            }
        }
        w
    }
}

impl Heuristic for BfwsNovelty<'_> {
    fn name(&self) -> &'static str {
        "bfws_novelty"
    }

    fn evaluate(&mut self, state: StateRef<'_>, _want_preferred: bool) -> HValue {
        let Some(l) = self.landmarks.evaluate(state, false).finite() else {
            return HValue::DeadEnd;
        };
        let g = self.goal.iter().filter(|&&f| !state.contains(f)).count() as Cost;
        self.true_facts.clear();
        self.true_facts.extend(state.facts().map(|f| f.0));
        let partition = (g << 32) | l.min(u64::from(u32::MAX));
        let w = self.novelty(partition);
        let field = (1 << 20) - 1;
        HValue::Finite((w << 40) | (g.min(field) << 20) | l.min(field))
    }

    fn is_path_dependent(&self) -> bool {
        true
    }

    fn landmark_stats(&self) -> Option<LandmarkStats> {
        self.landmarks.landmark_stats()
    }

    fn set_state_id(&mut self, id: StateId) {
        self.landmarks.set_state_id(id);
    }

    fn notify_initial(&mut self, id: StateId, state: StateRef<'_>) {
        self.landmarks.notify_initial(id, state);
    }

    fn notify_transition(
        &mut self,
        parent: StateId,
        parent_state: StateRef<'_>,
        op: OpId,
        child: StateId,
        child_state: StateRef<'_>,
    ) {
        self.landmarks
            .notify_transition(parent, parent_state, op, child, child_state);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::landmarks::testing::truck_and_package;
    use crate::state::{apply, State};

    fn split(v: HValue) -> (Cost, Cost, Cost) {
        let v = v.finite().expect("finite");
        (v >> 40, (v >> 20) & 0xfffff, v & 0xfffff)
    }

    #[test]
    fn novelty_is_one_for_new_facts_two_for_new_pairs_three_else() {
        // Truck and package: the goal (at p b) is false, and lm_rhw's five
        // landmarks minus the two true initially ((at t a), (at p a),
        // accepted) leave three to achieve.
        let t = truck_and_package();
        let mut h = BfwsNovelty::new(&t);
        let init = State::initial(&t);
        h.notify_initial(StateId(0), init.as_ref());
        assert_eq!(split(h.evaluate(init.as_ref(), false)), (1, 1, 3));
        // The same state again in the same partition: nothing new.
        assert_eq!(split(h.evaluate(init.as_ref(), false)), (3, 1, 3));
        // drive-ab: (at t b) is achieved, but (at t a) is required again
        // (greedy-necessarily before (in p t), not achieved yet): still
        // three to achieve, and in that partition (at t b) is new.
        let s = apply(t.operator(OpId(0)), init.as_ref());
        h.notify_transition(StateId(0), init.as_ref(), OpId(0), StateId(1), s.as_ref());
        assert_eq!(split(h.evaluate(s.as_ref(), false)), (1, 1, 3));
        // A state of facts seen in that partition, in a new combination,
        // has novelty 2: {(at t a), (at p a)} was seen with l = 3 only,
        // so evaluate a state holding (at t b) and (at p a) under l = 2
        // first, then one holding (at t a) and (at p a) there.
        let mut h = BfwsNovelty::new(&t);
        h.true_facts = vec![0, 2];
        assert_eq!(h.novelty(7), 1);
        h.true_facts = vec![1, 3];
        assert_eq!(h.novelty(7), 1);
        h.true_facts = vec![0, 3];
        assert_eq!(h.novelty(7), 2, "facts seen, the pair new");
        h.true_facts = vec![1, 3];
        assert_eq!(h.novelty(7), 3);
        assert_eq!(h.novelty(8), 1, "another partition");
    }
}
