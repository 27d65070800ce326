//! `landmark_sum(lm_factory, pref)`: the landmark-sum (landmark-count)
//! heuristic of LAMA (Richter, Helmert & Westphal 2008; Richter & Westphal
//! 2010), with the landmark progression of Büchner, Keller, Eriksson and
//! Helmert (ICAPS 2023), as Fast Downward's `landmark_sum` computes it.
//! Fast Downward's old name `lmcount` is accepted as an alias.
//!
//! Path-dependent: per registered state the search has reached, two
//! bitsets over the landmarks, *past* (achieved on every path the search
//! has found to the state) and *future* (still to be achieved on some such
//! path). The search reports the initial state and every transition it
//! follows ([`Heuristic::notify_initial`], [`Heuristic::notify_transition`]);
//! a state seen again through another path combines the paths: past is
//! intersected, future united. On a transition `s -> t`, a landmark stays
//! future if it was future in `s` and is false in `t`, or held in `s`
//! already; a goal landmark false in `t`, a landmark false in `t` that is
//! greedy-necessarily ordered before a landmark not past in `t`, and a
//! landmark with a reasonable predecessor not past in `t` become future.
//! In the initial state, landmarks false in it are future and not past, a
//! true one is future if some predecessor is false.
//!
//! h = the sum, over future landmarks, of the cheapest first achiever's
//! cost (of the cheapest possible achiever's, if the landmark is past);
//! infinite if some future landmark has no such achiever, or if the
//! natural orderings have a cycle. Not admissible; safe (it is infinite
//! only when some landmark cannot be achieved again); 0 in a goal state
//! whose path achieved every landmark in an order the orderings accept.
//!
//! Preferred operators (`pref=true`): the applicable operators with a
//! firing effect on a prop of a future landmark, as in Fast Downward
//! (which also omits the original LAMA's relaxed exploration towards the
//! nearest landmarks).

use super::{HValue, Heuristic};
use crate::landmarks::LandmarkStats;
use crate::landmarks::{self, LandmarkFactoryKind, Landmarks, Ordering};
use crate::state::StateId;
use crate::state::StateRef;
use crate::successor::SuccessorGenerator;
use crate::task::{Cost, OpId, Task};

/// See the module documentation.
pub struct LandmarkSum {
    lms: Landmarks,
    pref: bool,
    words: usize,
    /// Per state id: `words` words of past, then `words` of future.
    status: Vec<u64>,
    /// Per landmark: its cheapest first and possible achiever's cost.
    first_cost: Vec<Option<Cost>>,
    possible_cost: Vec<Option<Cost>>,
    goal_lms: Vec<usize>,
    /// (tail, its greedy-necessary children).
    gn_children: Vec<(usize, Vec<usize>)>,
    /// (head, its reasonable parents).
    reasonable_parents: Vec<(usize, Vec<usize>)>,
    /// Per landmark, all its parents (for the initial state).
    parents: Vec<Vec<usize>>,
    /// Per prop: the landmarks containing it.
    lms_of_prop: Vec<Vec<usize>>,
    natural_cycle: bool,
    current: Option<StateId>,
    successors: Option<SuccessorGenerator>,
    preferred: Vec<OpId>,
    scratch: Vec<bool>,
    applicable: Vec<OpId>,
}

impl LandmarkSum {
    /// Builds the landmark graph of `factory` for `task`; operator costs
    /// are `task`'s (pass a unit-cost task for `cost_type=one`).
    pub fn new(task: &Task, factory: LandmarkFactoryKind, pref: bool) -> LandmarkSum {
        let lms = landmarks::build(factory, task);
        let g = &lms.graph;
        let n = g.len();
        let cost = |ops: &[OpId]| ops.iter().map(|o| task.operator(*o).cost).min();
        let mut first_cost = Vec::with_capacity(n);
        let mut possible_cost = Vec::with_capacity(n);
        let mut goal_lms = Vec::new();
        let mut gn_children = Vec::new();
        let mut reasonable_parents = Vec::new();
        let mut parents = Vec::with_capacity(n);
        let mut lms_of_prop = vec![Vec::new(); lms.fdr.num_props()];
        for id in 0..n {
            let lm = g.landmark(id);
            first_cost.push(cost(&lm.first_achievers));
            possible_cost.push(cost(&lm.possible_achievers));
            if lm.in_goal {
                goal_lms.push(id);
            }
            let gn: Vec<usize> = g
                .children(id)
                .iter()
                .filter(|(_, &t)| t == Ordering::GreedyNecessary)
                .map(|(&c, _)| c)
                .collect();
            if !gn.is_empty() {
                gn_children.push((id, gn));
            }
            let rp: Vec<usize> = g
                .parents(id)
                .iter()
                .filter(|(_, &t)| t == Ordering::Reasonable)
                .map(|(&p, _)| p)
                .collect();
            if !rp.is_empty() {
                reasonable_parents.push((id, rp));
            }
            parents.push(g.parents(id).keys().copied().collect());
            for &p in &lm.props {
                lms_of_prop[p as usize].push(id);
            }
        }
        let natural_cycle = g.has_natural_cycle();
        LandmarkSum {
            pref,
            words: n.div_ceil(64).max(1),
            status: Vec::new(),
            first_cost,
            possible_cost,
            goal_lms,
            gn_children,
            reasonable_parents,
            parents,
            lms_of_prop,
            natural_cycle,
            current: None,
            successors: pref.then(|| SuccessorGenerator::new(task)),
            preferred: Vec::new(),
            scratch: vec![false; n],
            applicable: Vec::new(),
            lms,
        }
    }

    /// The landmark graph.
    pub fn landmarks(&self) -> &Landmarks {
        &self.lms
    }

    fn num_landmarks(&self) -> usize {
        self.first_cost.len()
    }

    /// Makes room for `id`: unseen states have every landmark past and
    /// none future (the neutral elements of intersection and union).
    fn ensure(&mut self, id: StateId) {
        let need = (id.index() + 1) * 2 * self.words;
        if self.status.len() < need {
            let words = self.words;
            let n = self.num_landmarks();
            let mut block = vec![0u64; 2 * words];
            for i in 0..n {
                block[i / 64] |= 1 << (i % 64);
            }
            while self.status.len() < need {
                self.status.extend_from_slice(&block);
            }
        }
    }

    fn bit(&self, id: StateId, future: bool, i: usize) -> bool {
        let base = (id.index() * 2 + usize::from(future)) * self.words;
        self.status[base + i / 64] >> (i % 64) & 1 == 1
    }

    fn set_bit(&mut self, id: StateId, future: bool, i: usize, v: bool) {
        let base = (id.index() * 2 + usize::from(future)) * self.words;
        let w = &mut self.status[base + i / 64];
        if v {
            *w |= 1 << (i % 64);
        } else {
            *w &= !(1 << (i % 64));
        }
    }

    fn holds(&self, lm: usize, state: StateRef<'_>) -> bool {
        let fdr = &self.lms.fdr;
        self.lms
            .graph
            .landmark(lm)
            .props
            .iter()
            .any(|&p| fdr.holds(p, state))
    }

    /// Whether landmark `i` is past / future in state `id` (after the
    /// search reported it).
    pub fn is_past(&self, id: StateId, i: usize) -> bool {
        self.bit(id, false, i)
    }

    /// Whether landmark `i` is future in state `id`.
    pub fn is_future(&self, id: StateId, i: usize) -> bool {
        self.bit(id, true, i)
    }

    fn value(&self, id: StateId) -> HValue {
        if self.natural_cycle {
            return HValue::DeadEnd;
        }
        let mut h: Cost = 0;
        for i in 0..self.num_landmarks() {
            if self.bit(id, true, i) {
                let c = if self.bit(id, false, i) {
                    self.possible_cost[i]
                } else {
                    self.first_cost[i]
                };
                match c {
                    Some(c) => h = h.saturating_add(c),
                    None => return HValue::DeadEnd,
                }
            }
        }
        HValue::Finite(h)
    }

    fn compute_preferred(&mut self, id: StateId, state: StateRef<'_>) {
        self.preferred.clear();
        let Some(successors) = &self.successors else {
            return;
        };
        self.applicable.clear();
        successors.applicable(state, &mut self.applicable);
        let fdr = &self.lms.fdr;
        for &o in &self.applicable {
            let op = &fdr.ops[o.index()];
            let hit = op.effects.iter().any(|e| {
                e.cond.iter().all(|&p| fdr.holds(p, state))
                    && self.lms_of_prop[e.prop as usize]
                        .iter()
                        .any(|&lm| self.bit(id, true, lm))
            });
            if hit {
                self.preferred.push(o);
            }
        }
    }
}

impl Heuristic for LandmarkSum {
    fn name(&self) -> &'static str {
        "landmark_sum"
    }

    fn evaluate(&mut self, state: StateRef<'_>, want_preferred: bool) -> HValue {
        let Some(id) = self.current else {
            // Not told which state this is: the initial state by default.
            self.notify_initial(StateId(0), state);
            return self.evaluate(state, want_preferred);
        };
        self.ensure(id);
        let h = self.value(id);
        if want_preferred && self.pref {
            self.compute_preferred(id, state);
        } else {
            self.preferred.clear();
        }
        h
    }

    fn preferred_operators(&self) -> &[OpId] {
        &self.preferred
    }

    fn is_path_dependent(&self) -> bool {
        true
    }

    fn landmark_stats(&self) -> Option<LandmarkStats> {
        let g = &self.lms.graph;
        Some(LandmarkStats {
            landmarks: g.len(),
            disjunctive: g.num_disjunctive(),
            orderings: g.num_orderings(),
        })
    }

    fn set_state_id(&mut self, id: StateId) {
        self.current = Some(id);
    }

    fn notify_initial(&mut self, id: StateId, state: StateRef<'_>) {
        self.ensure(id);
        self.current = Some(id);
        let n = self.num_landmarks();
        for i in 0..n {
            self.scratch[i] = self.holds(i, state);
        }
        for i in 0..n {
            if self.scratch[i] {
                let some_parent_false = self.parents[i].iter().any(|&p| !self.scratch[p]);
                if some_parent_false {
                    self.set_bit(id, true, i, true);
                }
            } else {
                self.set_bit(id, false, i, false);
                self.set_bit(id, true, i, true);
            }
        }
    }

    fn notify_transition(
        &mut self,
        parent: StateId,
        parent_state: StateRef<'_>,
        _op: OpId,
        child: StateId,
        child_state: StateRef<'_>,
    ) {
        self.current = Some(child);
        if parent == child {
            return;
        }
        self.ensure(parent.max(child));
        let n = self.num_landmarks();
        for i in 0..n {
            self.scratch[i] = self.holds(i, child_state);
        }
        for i in 0..n {
            if !self.bit(parent, true, i) {
                continue;
            }
            if !self.scratch[i] {
                self.set_bit(child, true, i, true);
                if !self.bit(parent, false, i) {
                    self.set_bit(child, false, i, false);
                }
            } else if self.holds(i, parent_state) {
                self.set_bit(child, true, i, true);
            }
        }
        for k in 0..self.goal_lms.len() {
            let g = self.goal_lms[k];
            if !self.scratch[g] {
                self.set_bit(child, true, g, true);
            }
        }
        for k in 0..self.gn_children.len() {
            let tail = self.gn_children[k].0;
            if self.scratch[tail] {
                continue;
            }
            let needed = self.gn_children[k]
                .1
                .iter()
                .any(|&c| !self.bit(child, false, c));
            if needed {
                self.set_bit(child, true, tail, true);
            }
        }
        for k in 0..self.reasonable_parents.len() {
            let head = self.reasonable_parents[k].0;
            let needed = self.reasonable_parents[k]
                .1
                .iter()
                .any(|&p| !self.bit(child, false, p));
            if needed {
                self.set_bit(child, true, head, true);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::landmarks::testing::truck_and_package;
    use crate::state::{apply, State};

    /// Follows `ops` from the initial state, registering the i-th state
    /// reached as `StateId(i)`; returns h of every state on the way.
    fn values_along(h: &mut LandmarkSum, task: &Task, ops: &[u32]) -> Vec<HValue> {
        let mut state = State::initial(task);
        h.notify_initial(StateId(0), state.as_ref());
        let mut out = vec![h.evaluate(state.as_ref(), false)];
        for (i, &o) in ops.iter().enumerate() {
            let next = apply(task.operator(OpId(o)), state.as_ref());
            let (parent, child) = (StateId(i as u32), StateId(i as u32 + 1));
            h.notify_transition(parent, state.as_ref(), OpId(o), child, next.as_ref());
            h.set_state_id(child);
            out.push(h.evaluate(next.as_ref(), false));
            state = next;
        }
        out
    }

    #[test]
    fn counts_future_landmarks_along_a_path() {
        // Landmarks (see landmarks::tests): (at p b), (at t b), (in p t),
        // (at t a), (at p a); the last two hold initially and have no
        // predecessors, so h(init) = 3. Plan load-a, drive-ab, unload-b:
        // each achieves one of the three, h = 2, 1, 0.
        let t = truck_and_package();
        let mut h = LandmarkSum::new(&t, LandmarkFactoryKind::RHW_REASONABLE, false);
        assert_eq!(h.landmark_stats().map(|s| s.landmarks), Some(5));
        let plan = [2, 0, 5];
        assert_eq!(
            values_along(&mut h, &t, &plan),
            [3, 2, 1, 0].map(HValue::Finite)
        );
        // In the goal state every landmark is past and none future.
        for i in 0..5 {
            assert!(h.is_past(StateId(3), i) && !h.is_future(StateId(3), i));
        }
    }

    #[test]
    fn a_greedy_necessary_landmark_is_needed_again() {
        // Driving to b first achieves (at t b), but (in p t) is still to
        // come and (at t a) is greedy-necessarily ordered before it and now
        // false: (at t a) is needed again. h = (at p b) + (in p t) +
        // (at t a) = 3. Driving back achieves (at t a), but now (at t b),
        // greedy-necessarily ordered before the goal, which is not past,
        // is false and needed again: h = (at p b) + (in p t) + (at t b) = 3.
        let t = truck_and_package();
        let mut h = LandmarkSum::new(&t, LandmarkFactoryKind::RHW_REASONABLE, false);
        assert_eq!(
            values_along(&mut h, &t, &[0, 1]),
            [3, 3, 3].map(HValue::Finite)
        );
        let tb = landmark_of(&h, &t, 1);
        assert!(h.is_past(StateId(2), tb) && h.is_future(StateId(2), tb));
    }

    #[test]
    fn a_state_reached_by_two_paths_keeps_what_both_achieved() {
        // State 1 (package in the truck at a) is reached by load-a from
        // the initial state, then again by drive-ab, drive-ba, load-a,
        // which also achieved (at t b). Past is intersected: (at t b) is
        // not past in state 1, since the first path did not achieve it.
        let t = truck_and_package();
        let mut h = LandmarkSum::new(&t, LandmarkFactoryKind::RHW_REASONABLE, false);
        let init = State::initial(&t);
        h.notify_initial(StateId(0), init.as_ref());
        // Path A: load-a to state 1 (package in truck).
        let s1 = apply(t.operator(OpId(2)), init.as_ref());
        h.notify_transition(StateId(0), init.as_ref(), OpId(2), StateId(1), s1.as_ref());
        h.set_state_id(StateId(1));
        assert_eq!(h.evaluate(s1.as_ref(), false), HValue::Finite(2));
        // Path B to state 2: drive-ab, drive-ba (truck back at a); then
        // load-a from state 2 reaches the same state as state 1, reported
        // as state 1 again.
        let s2a = apply(t.operator(OpId(0)), init.as_ref());
        h.notify_transition(StateId(0), init.as_ref(), OpId(0), StateId(2), s2a.as_ref());
        let s2 = apply(t.operator(OpId(1)), s2a.as_ref());
        h.notify_transition(StateId(2), s2a.as_ref(), OpId(1), StateId(3), s2.as_ref());
        assert_eq!(s2.words(), init.words());
        // Path B's state 3 (= the initial facts) has (at t b) past.
        assert!(h.is_past(StateId(3), landmark_of(&h, &t, 1)));
        let s1b = apply(t.operator(OpId(2)), s2.as_ref());
        assert_eq!(s1b.words(), s1.words());
        h.notify_transition(StateId(3), s2.as_ref(), OpId(2), StateId(1), s1b.as_ref());
        h.set_state_id(StateId(1));
        // Path A did not achieve (at t b): it stays not past, and future.
        let tb = landmark_of(&h, &t, 1);
        assert!(!h.is_past(StateId(1), tb) && h.is_future(StateId(1), tb));
        assert_eq!(h.evaluate(s1.as_ref(), false), HValue::Finite(2));
    }

    fn landmark_of(h: &LandmarkSum, _t: &Task, fact: usize) -> usize {
        let lms = h.landmarks();
        lms.graph
            .simple(lms.fdr.fact_prop[fact])
            .expect("the fact is a landmark")
    }

    #[test]
    fn preferred_operators_achieve_future_landmarks() {
        // In the initial state load-a achieves (in p t) and drive-ab
        // achieves (at t b), both future: both preferred.
        let t = truck_and_package();
        let mut h = LandmarkSum::new(&t, LandmarkFactoryKind::RHW, true);
        let init = State::initial(&t);
        h.notify_initial(StateId(0), init.as_ref());
        assert_eq!(h.evaluate(init.as_ref(), true), HValue::Finite(3));
        let mut pref = h.preferred_operators().to_vec();
        pref.sort();
        assert_eq!(pref, [OpId(0), OpId(2)]);
        // Without pref=true there are none.
        let mut h = LandmarkSum::new(&t, LandmarkFactoryKind::RHW, false);
        h.notify_initial(StateId(0), init.as_ref());
        h.evaluate(init.as_ref(), true);
        assert!(h.preferred_operators().is_empty());
    }

    #[test]
    fn an_unachievable_landmark_is_a_dead_end() {
        // Without unload-b the goal (at p b) has no achiever at all.
        let mut t = truck_and_package();
        t.operators_mut().truncate(5);
        let mut h = LandmarkSum::new(&t, LandmarkFactoryKind::RHW, false);
        let init = State::initial(&t);
        h.notify_initial(StateId(0), init.as_ref());
        assert_eq!(h.evaluate(init.as_ref(), false), HValue::DeadEnd);
    }
}
