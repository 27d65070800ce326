//! `hmax()`: the max heuristic of Bonet & Geffner (2001), "Planning as
//! heuristic search", Artificial Intelligence 129.
//!
//! In the delete relaxation, the cost of a fact is 0 if it holds and
//! otherwise the cheapest `cost(o) + max_{p ∈ pre(o)} h(p)` over its
//! achievers `o`; the value of a state is the most expensive goal fact.
//! It is computed by a Dijkstra-like exploration that stops once every
//! goal fact is settled. Two implementations give the same value:
//!
//! - for tasks with few facts (at most [`FactLayers::MAX_WORDS`] words of
//!   facts) and small operator costs (below [`FactLayers::MAX_SPAN`]),
//!   [`FactLayers`] keeps the facts reached at each cost as a bit set,
//!   the way a relaxed planning graph keeps its layers: a fact is settled
//!   by a word operation instead of a priority-queue entry, and an
//!   operator fires by or-ing its effect mask into the layer of its cost;
//! - otherwise, the shared exploration of [`super::relaxed`] with its
//!   priority queues.
//!
//! h-max is indifferent to how ties between equally cheap supporters are
//! broken, so the two agree on every state (a unit test checks it on
//! random states of hand-made and random tasks).
//! Conditional effects are relaxed operators whose precondition includes
//! the effect condition, as in Fast Downward's relaxed task.
//!
//! - admissible: yes; consistent: yes; safe: yes (a dead end means the goal
//!   is unreachable even ignoring deletes);
//! - preferred operators: none.

use super::relaxed::{Combine, Exploration, RelaxedTask, INF};
use super::{HValue, Heuristic};
use crate::state::StateRef;
use crate::task::Cost;
use crate::task::Task;

/// The h-max heuristic (see the module documentation).
#[derive(Clone, Debug)]
pub struct HMax {
    rt: RelaxedTask,
    ex: Exploration,
    layers: Option<FactLayers>,
}

impl HMax {
    /// The heuristic for `task`.
    pub fn new(task: &Task) -> HMax {
        let rt = RelaxedTask::new(task);
        let ex = Exploration::new(&rt);
        let layers = FactLayers::new(&rt);
        HMax { rt, ex, layers }
    }
}

/// h-max over bit sets of facts, for small tasks (see the module
/// documentation).
///
/// `ring` holds, for each of the next `span` costs, the facts offered at
/// that cost (Dial's buckets, as bit sets); [`FactLayers::run_words`] keeps
/// the set of settled facts in a local bit set. Settling the facts of the current cost counts down the unreached
/// preconditions of the operators they are preconditions of; an operator
/// whose count hits zero fires at the current cost plus its own, which is
/// its h-max value since facts settle in increasing cost order.
///
/// Invariants: `words <= MAX_WORDS`; every operator cost is `< span <=
/// MAX_SPAN`, so a fired operator's layer is within the ring and, unless
/// its cost is 0, not the current one.
#[derive(Clone, Debug)]
struct FactLayers {
    words: usize,
    pre_count: Vec<u32>,
    unsat: Vec<u32>,
    /// Per operator, its cost (a ring offset).
    cost: Vec<u32>,
    /// Per operator, its effects as `words` words.
    eff_mask: Vec<u64>,
    pre_of_start: Vec<u32>,
    pre_of: Vec<u32>,
    no_pre: Vec<u32>,
    goal: Vec<u64>,
    /// `ring_mask + 1` layers of `words` words: a power of two at least
    /// `span`, so that a layer index wraps with a mask.
    ring: Vec<u64>,
    ring_mask: usize,
    /// Whether every operator costs 1 (the common case, with its own loop).
    unit: bool,
    /// One more than the largest operator cost: a dead end is found after
    /// this many empty layers in a row.
    span: usize,
}

impl FactLayers {
    /// The most words of facts a task may have for [`FactLayers`]: firing
    /// an operator costs this many word operations.
    const MAX_WORDS: usize = 4;

    /// One more than the largest operator cost [`FactLayers`] handles: the
    /// number of layers in its ring.
    const MAX_SPAN: Cost = 64;

    /// The layered exploration of `rt`, if the task is small enough.
    fn new(rt: &RelaxedTask) -> Option<FactLayers> {
        let words = crate::state::words_for(rt.num_facts());
        let max_cost = rt.costs().iter().copied().max().unwrap_or(0);
        if words > Self::MAX_WORDS || max_cost >= Self::MAX_SPAN {
            return None;
        }
        let span = max_cost as usize + 1;
        let n = rt.num_ops();
        let mut eff_mask = vec![0u64; n * words];
        for o in 0..n {
            for &f in rt.eff(o as u32) {
                eff_mask[o * words + (f as usize >> 6)] |= 1 << (f & 63);
            }
        }
        let mut goal = vec![0u64; words];
        for &g in rt.goal() {
            goal[g as usize >> 6] |= 1 << (g & 63);
        }
        // Padded with empty lists up to the facts a `MAX_WORDS`-word set can
        // name (see `run_words`).
        let mut pre_of_start = Vec::with_capacity(64 * Self::MAX_WORDS + 1);
        let mut pre_of = Vec::new();
        pre_of_start.push(0);
        for f in 0..64 * Self::MAX_WORDS as u32 {
            if (f as usize) < rt.num_facts() {
                pre_of.extend_from_slice(rt.pre_of(f));
            }
            pre_of_start.push(pre_of.len() as u32);
        }
        Some(FactLayers {
            words,
            pre_count: rt.pre_counts(),
            unsat: vec![0; n],
            // Below `MAX_SPAN`, checked above.
            cost: rt.costs().iter().map(|&c| c as u32).collect(),
            eff_mask,
            pre_of_start,
            pre_of,
            no_pre: rt.no_pre().to_vec(),
            goal,
            ring: vec![0; span.next_power_of_two() * words],
            ring_mask: span.next_power_of_two() - 1,
            unit: rt.costs().iter().all(|&c| c == 1),
            span,
        })
    }

    /// The h-max value of `state` (`INF` for a dead end).
    fn run(&mut self, state: StateRef<'_>) -> Cost {
        // One copy of the loop per word count, so that the word loops
        // unroll and the bit sets live in registers.
        let s = state.words();
        match (self.words, self.unit) {
            (0, _) => self.run_words::<0, false>(s),
            (1, true) => self.run_words::<1, true>(s),
            (1, false) => self.run_words::<1, false>(s),
            (2, true) => self.run_words::<2, true>(s),
            (2, false) => self.run_words::<2, false>(s),
            (3, true) => self.run_words::<3, true>(s),
            (3, false) => self.run_words::<3, false>(s),
            (_, true) => self.run_words::<4, true>(s),
            (_, false) => self.run_words::<4, false>(s),
        }
    }

    /// With `UNIT` (every operator costs 1), only the next layer can
    /// receive facts, so it is kept in registers (`next`) and `ring` is not
    /// used. Its inner steps are the inlined `count_down`, `settle_layer`
    /// and `settle_next_layer`.
    fn run_words<const W: usize, const UNIT: bool>(&mut self, state: &[u64]) -> Cost {
        debug_assert_eq!((state.len(), self.words), (W, W));
        let mut reached = [0u64; W];
        reached.copy_from_slice(&state[..W]);
        let mut goal = [0u64; W];
        goal.copy_from_slice(&self.goal[..W]);
        if covers(&reached, &goal) {
            return 0;
        }
        let mask = self.ring_mask;
        let ring = &mut self.ring[..(mask + 1) * W];
        if !UNIT {
            // The unit-cost loop keeps its next layer in `next` instead.
            ring.fill(0);
        }
        let unsat = &mut self.unsat[..];
        unsat.copy_from_slice(&self.pre_count);
        let (cost, eff_mask) = (&self.cost[..], &self.eff_mask[..]);
        let (pre_of_start, pre_of) = (&self.pre_of_start[..], &self.pre_of[..]);
        // Offers the effects of operator `o` at the current cost (ring
        // slot `cur`) plus its own.
        let offer = |ring: &mut [u64], o: usize, cur: usize| {
            let b = (cur + cost[o] as usize) & mask;
            let eff = &eff_mask[o * W..o * W + W];
            let layer = &mut ring[b * W..b * W + W];
            for i in 0..W {
                layer[i] |= eff[i];
            }
        };
        let mut key: Cost = 0;
        let mut cur = 0usize;
        let mut next = [0u64; W];
        for &o in &self.no_pre {
            if UNIT {
                or_into(&mut next, &eff_mask[o as usize * W..o as usize * W + W]);
            } else {
                offer(ring, o as usize, cur);
            }
        }
        // `fresh` holds the facts settled at `key` whose operators have
        // not been counted down yet; first the state's facts.
        let mut fresh = reached;
        loop {
            count_down(&fresh, pre_of_start, pre_of, unsat, |o| {
                if UNIT {
                    debug_assert!((o + 1) * W <= eff_mask.len());
                    // SAFETY: `eff_mask` has `W` words per operator and
                    // `o` is an operator.
                    or_into(&mut next, unsafe {
                        eff_mask.get_unchecked(o * W..o * W + W)
                    });
                } else {
                    offer(ring, o, cur);
                }
            });
            if UNIT {
                // The facts first reached by the operators just fired,
                // one layer up.
                if !settle_layer(&mut fresh, &mut reached, &next) {
                    return INF; // nothing left to settle: a dead end
                }
                next = [0; W];
                key += 1;
            } else {
                // The next facts to settle: the current layer again
                // (zero-cost operators may have added to it), else the
                // next non-empty one.
                let Some(skipped) =
                    settle_next_layer(&mut fresh, &mut reached, ring, cur, mask, self.span)
                else {
                    return INF; // nothing left to settle: a dead end
                };
                cur = (cur + skipped) & mask;
                key += skipped as Cost;
            }
            if covers(&reached, &goal) {
                return key;
            }
        }
    }
}

/// Settles the first non-empty layer of the ring from slot `cur` on
/// (`cur` itself first: zero-cost operators may have added to it) into
/// `fresh` and `reached`, clearing each layer it reads. Returns how many
/// slots it moved past, or `None` when `span` layers in a row are empty
/// (a dead end).
#[inline(always)]
fn settle_next_layer<const W: usize>(
    fresh: &mut [u64; W],
    reached: &mut [u64; W],
    ring: &mut [u64],
    mut cur: usize,
    mask: usize,
    span: usize,
) -> Option<usize> {
    let mut empty_layers = 0;
    loop {
        let layer = &mut ring[cur * W..cur * W + W];
        let any = settle_layer(fresh, reached, layer);
        layer.fill(0);
        if any {
            return Some(empty_layers);
        }
        empty_layers += 1;
        if empty_layers >= span {
            return None;
        }
        cur = (cur + 1) & mask;
    }
}

/// Counts down the unsatisfied preconditions of the operators of every
/// fact in `fresh`, calling `fire` with each operator whose last one it was.
#[inline(always)]
fn count_down<const W: usize>(
    fresh: &[u64; W],
    pre_of_start: &[u32],
    pre_of: &[u32],
    unsat: &mut [u32],
    mut fire: impl FnMut(usize),
) {
    for (wi, &word) in fresh.iter().enumerate() {
        let mut bits = word;
        while bits != 0 {
            let f = wi * 64 + bits.trailing_zeros() as usize;
            bits &= bits - 1;
            debug_assert!(f + 1 < pre_of_start.len());
            // SAFETY: `f < 64 * W` and `pre_of_start` has
            // `64 * MAX_WORDS + 1 > 64 * W` entries, each at most
            // `pre_of.len()`, in increasing order (built in `new`).
            let list = unsafe {
                let lo = *pre_of_start.get_unchecked(f) as usize;
                let hi = *pre_of_start.get_unchecked(f + 1) as usize;
                pre_of.get_unchecked(lo..hi)
            };
            for &o in list {
                let o = o as usize;
                debug_assert!(o < unsat.len());
                // SAFETY: every entry of `pre_of` is an operator index,
                // below `unsat.len()` (the number of operators), built in
                // `new`.
                let u = unsafe { unsat.get_unchecked_mut(o) };
                *u -= 1;
                if *u == 0 {
                    fire(o);
                }
            }
        }
    }
}

/// `fresh` becomes the facts of `layer` not yet `reached`, and they are
/// reached; whether there were any.
#[inline(always)]
fn settle_layer<const W: usize>(
    fresh: &mut [u64; W],
    reached: &mut [u64; W],
    layer: &[u64],
) -> bool {
    let mut any = 0;
    for i in 0..W {
        fresh[i] = layer[i] & !reached[i];
        any |= fresh[i];
        reached[i] |= fresh[i];
    }
    any != 0
}

/// `acc |= bits`, word by word.
#[inline]
fn or_into(acc: &mut [u64], bits: &[u64]) {
    for (a, b) in acc.iter_mut().zip(bits) {
        *a |= b;
    }
}

/// Whether every bit of `sub` is set in `set`.
#[inline]
fn covers(set: &[u64], sub: &[u64]) -> bool {
    set.iter().zip(sub).all(|(&s, &g)| g & !s == 0)
}

impl Heuristic for HMax {
    fn name(&self) -> &'static str {
        "hmax"
    }

    fn evaluate(&mut self, state: StateRef<'_>, _want_preferred: bool) -> HValue {
        let h = match &mut self.layers {
            Some(layers) => layers.run(state),
            None => self.ex.run(&self.rt, state, Combine::Max),
        };
        match h {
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

    fn hmax(t: &Task) -> HValue {
        HMax::new(t).evaluate(State::initial(t).as_ref(), true)
    }

    #[test]
    fn chain_and_fork_is_two() {
        // c = 1 (o2), b = 1 (o1), d = 1 + 1 = 2 (o3): max(1, 2) = 2.
        assert_eq!(hmax(&chain_and_fork()), HValue::Finite(2));
    }

    #[test]
    fn shared_prefix_is_three() {
        // p = 2, g1 = min(2 + 1, 0 + 2) = 2, g2 = g3 = 2 + 1 = 3: max 3.
        assert_eq!(hmax(&shared_prefix()), HValue::Finite(3));
    }

    #[test]
    fn an_unreachable_goal_is_a_dead_end() {
        assert_eq!(hmax(&dead_end()), HValue::DeadEnd);
    }

    #[test]
    fn conditional_effects_need_their_condition() {
        // b = 1, c = 1, g = 1 + max(a = 0, c = 1) = 2.
        assert_eq!(hmax(&conditional(&[1, 3])), HValue::Finite(2));
        assert_eq!(hmax(&conditional(&[3])), HValue::Finite(2));
    }

    #[test]
    fn zero_cost_operators_add_nothing() {
        // b = 0, g = 0 + 1 = 1, h = 1 + 0 = 1.
        assert_eq!(hmax(&zero_cost()), HValue::Finite(1));
    }

    #[test]
    fn operators_without_preconditions_fire_at_the_start() {
        // b = 2 (o1 needs nothing), c = 1, g = max(2, 1) + 1 = 3.
        assert_eq!(hmax(&no_preconditions()), HValue::Finite(3));
    }

    #[test]
    fn evaluations_are_independent_of_earlier_ones() {
        // In the state {b} of chain_and_fork, c is unreachable (only o2,
        // which needs a, adds it); in {a, d} the goal needs c only: 1.
        let t = chain_and_fork();
        let mut h = HMax::new(&t);
        let init = State::initial(&t);
        let only_b = State::from_facts(4, &[FactId(1)]);
        let a_d = State::from_facts(4, &[FactId(0), FactId(3)]);
        let goal = State::from_facts(4, &[FactId(2), FactId(3)]);
        assert_eq!(h.evaluate(only_b.as_ref(), false), HValue::DeadEnd);
        assert_eq!(h.evaluate(init.as_ref(), false), HValue::Finite(2));
        assert_eq!(h.evaluate(a_d.as_ref(), false), HValue::Finite(1));
        assert_eq!(h.evaluate(goal.as_ref(), false), HValue::Finite(0));
        assert_eq!(h.evaluate(init.as_ref(), false), HValue::Finite(2));
    }

    /// A small linear congruential generator: deterministic random tasks
    /// without a dependency.
    struct Lcg(u64);

    impl Lcg {
        fn below(&mut self, n: u64) -> u64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 33) % n
        }

        fn facts(&mut self, n: u32, max: u64) -> Vec<u32> {
            (0..self.below(max + 1))
                .map(|_| self.below(n as u64) as u32)
                .collect()
        }
    }

    /// Random tasks over `n` facts with operator costs below `max_cost`.
    fn random_task(rng: &mut Lcg, n: u32, max_cost: u64) -> Task {
        let ops = (0..rng.below(3 * n as u64) + 1)
            .map(|i| {
                let (pre, add) = (rng.facts(n, 3), rng.facts(n, 3));
                op(&format!("o{i}"), &pre, &add, &[], rng.below(max_cost))
            })
            .collect();
        let (init, goal) = (rng.facts(n, 4), rng.facts(n, 4));
        task(n, ops, &init, &goal)
    }

    #[test]
    fn the_layers_agree_with_the_queue_exploration_on_random_states() {
        // Unit costs (the two-layer loop), costs 0..3 with zero-cost
        // operators (the ring), and one to four words of facts.
        let mut rng = Lcg(7);
        let mut finite = 0;
        for round in 0..400 {
            let n = [3, 10, 64, 65, 130, 250][round % 6];
            let max_cost = if round % 2 == 0 { 1 } else { 4 };
            let mut t = random_task(&mut rng, n, max_cost);
            if max_cost == 1 {
                t.operators_mut().iter_mut().for_each(|o| o.cost = 1);
            }
            let rt = RelaxedTask::new(&t);
            let mut ex = Exploration::new(&rt);
            let mut layers = FactLayers::new(&rt).expect("a small task gets the layers");
            assert!(layers.unit || max_cost != 1);
            for _ in 0..5 {
                let facts: Vec<FactId> =
                    rng.facts(n, n as u64 / 2).into_iter().map(FactId).collect();
                let s = State::from_facts(n as usize, &facts);
                let want = ex.run(&rt, s.as_ref(), Combine::Max);
                assert_eq!(
                    layers.run(s.as_ref()),
                    want,
                    "round {round}, state {facts:?}"
                );
                finite += usize::from(want != INF && want > 0);
            }
        }
        // The comparison is not vacuous: many states have a positive value.
        assert!(
            finite > 200,
            "only {finite} states with a positive finite value"
        );
    }

    #[test]
    fn large_tasks_and_costs_use_the_queue_exploration() {
        let cheap = task(300, vec![op("o", &[0], &[1], &[], 1)], &[0], &[1]);
        assert!(FactLayers::new(&RelaxedTask::new(&cheap)).is_none());
        let dear = task(4, vec![op("o", &[0], &[1], &[], 64)], &[0], &[1]);
        assert!(FactLayers::new(&RelaxedTask::new(&dear)).is_none());
        assert_eq!(hmax(&dear), HValue::Finite(64));
        let small = task(4, vec![op("o", &[0], &[1], &[], 63)], &[0], &[1]);
        assert!(FactLayers::new(&RelaxedTask::new(&small)).is_some());
        assert_eq!(hmax(&small), HValue::Finite(63));
    }

    #[test]
    fn an_empty_goal_is_zero() {
        let t = task(1, vec![], &[], &[]);
        assert_eq!(hmax(&t), HValue::Finite(0));
    }
}
