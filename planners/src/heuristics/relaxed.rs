//! The delete relaxation of a [`Task`], laid out flat for the relaxed
//! exploration heuristics (h-max, h-add, FF, LM-cut), the Dijkstra-like
//! exploration they share, and its monotone priority queue.
//!
//! # Relaxed operators
//! A relaxed operator is a set of preconditions, a set of added facts and a
//! cost; deletes are ignored. Every task operator `o` yields
//! - one relaxed operator for its unconditional add effects
//!   (`pre = o.pre`, `eff = o.add`), and
//! - one relaxed operator per conditional effect
//!   (`pre = o.pre ∪ condition`, `eff = ce.add`),
//!
//! all with `o`'s cost and `o` as their origin. This is Fast Downward's
//! relaxed task with its unary operators grouped back by shared
//! precondition: every fact of `eff` gets the same value
//! `cost + agg(pre)`, so the values equal those of one unary operator per
//! effect, while each precondition list is stored and counted down once
//! (a shared counter) instead of once per effect. Effects that are also
//! preconditions are dropped (they can never improve a value), and so are
//! effects irrelevant to the goal (facts from which no chain of relaxed
//! operators leads to a goal fact) and relaxed operators left without
//! effects: none of them can change a goal value, a best supporter on the
//! way to the goal or an LM-cut cut, and every exploration skips them.
//!
//! Operators without preconditions are kept in [`RelaxedTask::no_pre`] and
//! fire when an exploration starts, as in Fast Downward.
//!
//! For LM-cut, [`RelaxedTask::with_artificial_goal`] adds two facts: an
//! always-true fact that becomes the single precondition of operators
//! without preconditions (so every operator has a precondition to serve as
//! its h-max supporter), and an artificial goal fact achieved by a zero-cost
//! operator whose preconditions are the task's goal.
//!
//! # Layout
//! Everything is a flat `Vec` with offsets (compressed rows): preconditions
//! and effects per operator, and per fact the operators that have it as a
//! precondition and those that add it. Indices are `u32` and never leave
//! the `heuristics` module; the outside world sees [`OpId`] only.
//!
//! Invariants: every index is `< num_facts()` / `< num_ops()`; each
//! precondition and effect list is sorted and duplicate-free; `pre ∩ eff`
//! is empty; every effect is relevant to the goal.

use crate::state::StateRef;
#[cfg(test)]
use crate::task::FactId;
use crate::task::{Cost, OpId, Task};

/// The cost of an unreached fact or an inapplicable operator.
pub(crate) const INF: Cost = Cost::MAX;

/// "No operator" / "no fact" in the index arrays.
pub(crate) const NONE: u32 = u32::MAX;

/// Adds two costs, saturating just below [`INF`] so that a huge but finite
/// sum is never mistaken for "unreached".
#[inline]
pub(crate) fn add_costs(a: Cost, b: Cost) -> Cost {
    a.saturating_add(b).min(INF - 1)
}

/// The delete relaxation of a task (see the module documentation).
#[derive(Clone, Debug)]
pub(crate) struct RelaxedTask {
    num_facts: usize,
    pre_start: Vec<u32>,
    pre: Vec<u32>,
    eff_start: Vec<u32>,
    eff: Vec<u32>,
    cost: Vec<Cost>,
    /// The task operator each relaxed operator comes from, `NONE` for the
    /// artificial goal operator.
    origin: Vec<u32>,
    pre_of_start: Vec<u32>,
    pre_of: Vec<u32>,
    eff_of_start: Vec<u32>,
    eff_of: Vec<u32>,
    no_pre: Vec<u32>,
    goal: Vec<u32>,
    /// With an artificial goal: (always-true fact, goal fact).
    artificial: Option<(u32, u32)>,
}

impl RelaxedTask {
    /// The relaxation used by h-max, h-add and FF.
    pub(crate) fn new(task: &Task) -> RelaxedTask {
        RelaxedTask::build(task, false)
    }

    /// The relaxation used by LM-cut, with an always-true fact and an
    /// artificial goal fact and operator (see the module documentation).
    pub(crate) fn with_artificial_goal(task: &Task) -> RelaxedTask {
        RelaxedTask::build(task, true)
    }

    fn build(task: &Task, artificial: bool) -> RelaxedTask {
        let n = task.facts().len();
        let num_facts = if artificial { n + 2 } else { n };
        let (always, goal_fact) = (n as u32, n as u32 + 1);
        let mut rt = RelaxedTask {
            num_facts,
            pre_start: vec![0],
            pre: Vec::new(),
            eff_start: vec![0],
            eff: Vec::new(),
            cost: Vec::new(),
            origin: Vec::new(),
            pre_of_start: Vec::new(),
            pre_of: Vec::new(),
            eff_of_start: Vec::new(),
            eff_of: Vec::new(),
            no_pre: Vec::new(),
            goal: task.goal().iter().map(|f| f.0).collect(),
            artificial: artificial.then_some((always, goal_fact)),
        };
        let cands = candidates(task);
        let relevant = relevant_facts(n, &cands, &rt.goal);
        rt.push_relevant(task, cands, &relevant);
        if artificial {
            let mut goal_pre = rt.goal.clone();
            if goal_pre.is_empty() {
                goal_pre.push(always);
            }
            rt.push_op(&goal_pre, &[goal_fact], 0, NONE);
            rt.goal = vec![goal_fact];
        }
        rt.index();
        rt
    }

    /// Adds the candidates as relaxed operators, with only their
    /// `relevant` effects, dropping those left without effects. With an
    /// artificial goal, preconditions are in Fast Downward's order and an
    /// operator without any gets the always-true fact.
    fn push_relevant(&mut self, task: &Task, cands: Vec<Candidate>, relevant: &[bool]) {
        for Candidate {
            mut pre,
            mut eff,
            cost,
            origin,
        } in cands
        {
            eff.retain(|&f| relevant[f as usize]);
            if eff.is_empty() {
                continue;
            }
            if let Some((always, _)) = self.artificial {
                if task.operators()[origin as usize].cond_effects.is_empty() {
                    // LM-cut breaks supporter ties in Fast Downward's order.
                    pre = task
                        .fd_precondition_order(OpId(origin))
                        .into_iter()
                        .map(|f| f.0)
                        .collect();
                }
                if pre.is_empty() {
                    pre.push(always);
                }
            }
            self.push_op(&pre, &eff, cost, origin);
        }
    }

    /// Builds the indexes by fact (and the list of operators without
    /// preconditions) once every operator is in.
    fn index(&mut self) {
        self.no_pre = (0..self.num_ops() as u32)
            .filter(|&o| self.pre(o).is_empty())
            .collect();
        let (s, l) = self.index_by_fact(|rt, o| rt.pre(o));
        self.pre_of_start = s;
        self.pre_of = l;
        let (s, l) = self.index_by_fact(|rt, o| rt.eff(o));
        self.eff_of_start = s;
        self.eff_of = l;
    }

    fn push_op(&mut self, pre: &[u32], eff: &[u32], cost: Cost, origin: u32) {
        self.pre.extend_from_slice(pre);
        self.pre_start.push(self.pre.len() as u32);
        self.eff.extend_from_slice(eff);
        self.eff_start.push(self.eff.len() as u32);
        self.cost.push(cost);
        self.origin.push(origin);
    }

    /// For each fact, the operators whose `list` contains it (counting
    /// sort into compressed rows; operators appear in increasing order).
    fn index_by_fact(&self, list: impl Fn(&RelaxedTask, u32) -> &[u32]) -> (Vec<u32>, Vec<u32>) {
        let mut start = vec![0u32; self.num_facts + 1];
        for o in 0..self.num_ops() as u32 {
            for &f in list(self, o) {
                start[f as usize + 1] += 1;
            }
        }
        for i in 0..self.num_facts {
            start[i + 1] += start[i];
        }
        let mut next = start.clone();
        let mut out = vec![0u32; start[self.num_facts] as usize];
        for o in 0..self.num_ops() as u32 {
            for &f in list(self, o) {
                out[next[f as usize] as usize] = o;
                next[f as usize] += 1;
            }
        }
        (start, out)
    }

    pub(crate) fn num_facts(&self) -> usize {
        self.num_facts
    }

    pub(crate) fn num_ops(&self) -> usize {
        self.cost.len()
    }

    #[inline]
    pub(crate) fn pre(&self, o: u32) -> &[u32] {
        self.pre_lists().get(o)
    }

    #[inline]
    pub(crate) fn eff(&self, o: u32) -> &[u32] {
        self.eff_lists().get(o)
    }

    /// The effect lists of all operators at once: operator `o`'s effects
    /// are `eff[start[o]..start[o + 1]]`. Hot loops bind the two slices
    /// once instead of going through [`RelaxedTask::eff`] per operator.
    #[inline]
    pub(crate) fn eff_lists(&self) -> Lists<'_> {
        Lists {
            start: &self.eff_start,
            items: &self.eff,
        }
    }

    /// The precondition lists of all operators at once (see
    /// [`RelaxedTask::eff_lists`]).
    #[inline]
    pub(crate) fn pre_lists(&self) -> Lists<'_> {
        Lists {
            start: &self.pre_start,
            items: &self.pre,
        }
    }

    /// For every fact, the operators it is a precondition of (see
    /// [`RelaxedTask::eff_lists`]).
    #[inline]
    pub(crate) fn pre_of_lists(&self) -> Lists<'_> {
        Lists {
            start: &self.pre_of_start,
            items: &self.pre_of,
        }
    }

    #[inline]
    pub(crate) fn cost(&self, o: u32) -> Cost {
        self.cost[o as usize]
    }

    pub(crate) fn costs(&self) -> &[Cost] {
        &self.cost
    }

    /// The task operator `o` comes from; `None` for the artificial goal
    /// operator.
    #[inline]
    pub(crate) fn origin(&self, o: u32) -> Option<OpId> {
        let x = self.origin[o as usize];
        (x != NONE).then_some(OpId(x))
    }

    /// The operators that have fact `f` as a precondition.
    #[inline]
    pub(crate) fn pre_of(&self, f: u32) -> &[u32] {
        self.pre_of_lists().get(f)
    }

    /// The operators that add fact `f` (its achievers).
    #[inline]
    pub(crate) fn eff_of(&self, f: u32) -> &[u32] {
        &self.eff_of
            [self.eff_of_start[f as usize] as usize..self.eff_of_start[f as usize + 1] as usize]
    }

    /// The operators without preconditions.
    pub(crate) fn no_pre(&self) -> &[u32] {
        &self.no_pre
    }

    /// The goal facts; with an artificial goal, only the artificial goal
    /// fact.
    pub(crate) fn goal(&self) -> &[u32] {
        &self.goal
    }

    /// The always-true fact, with an artificial goal.
    pub(crate) fn always_true(&self) -> Option<u32> {
        self.artificial.map(|(a, _)| a)
    }

    /// The number of preconditions of each operator.
    pub(crate) fn pre_counts(&self) -> Vec<u32> {
        self.pre_start.windows(2).map(|w| w[1] - w[0]).collect()
    }
}

/// A relaxed operator before the irrelevant effects are dropped: sorted,
/// duplicate-free preconditions and effects (none of them a
/// precondition), the cost and the task operator it comes from.
struct Candidate {
    pre: Vec<u32>,
    eff: Vec<u32>,
    cost: Cost,
    origin: u32,
}

/// The relaxed operators of `task` (see the module documentation), each
/// with at least one effect.
fn candidates(task: &Task) -> Vec<Candidate> {
    let mut cands = Vec::new();
    for (oi, op) in task.operators().iter().enumerate() {
        let groups = std::iter::once((&[][..], &op.add[..])).chain(
            op.cond_effects
                .iter()
                .map(|ce| (&ce.condition[..], &ce.add[..])),
        );
        for (condition, add) in groups {
            let mut pre: Vec<u32> = op.pre.iter().chain(condition).map(|f| f.0).collect();
            pre.sort_unstable();
            pre.dedup();
            let mut eff: Vec<u32> = add
                .iter()
                .map(|f| f.0)
                .filter(|f| pre.binary_search(f).is_err())
                .collect();
            eff.sort_unstable();
            eff.dedup();
            if !eff.is_empty() {
                cands.push(Candidate {
                    pre,
                    eff,
                    cost: op.cost,
                    origin: oi as u32,
                });
            }
        }
    }
    cands
}

/// The facts relevant to the goal in the relaxation: the goal facts and
/// the preconditions of candidates that add a relevant
/// fact. An irrelevant fact can never help to reach the goal, so dropping it
/// from every effect list changes no heuristic value, supporter or cut; it
/// only saves the explorations work.
fn relevant_facts(n: usize, cands: &[Candidate], goal: &[u32]) -> Vec<bool> {
    let mut achievers: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (i, cand) in cands.iter().enumerate() {
        for &f in &cand.eff {
            achievers[f as usize].push(i as u32);
        }
    }
    let mut relevant = vec![false; n];
    let mut used = vec![false; cands.len()];
    let mut stack: Vec<u32> = Vec::new();
    for &g in goal {
        if !relevant[g as usize] {
            relevant[g as usize] = true;
            stack.push(g);
        }
    }
    while let Some(f) = stack.pop() {
        for &c in &achievers[f as usize] {
            if std::mem::replace(&mut used[c as usize], true) {
                continue;
            }
            for &p in &cands[c as usize].pre {
                if !relevant[p as usize] {
                    relevant[p as usize] = true;
                    stack.push(p);
                }
            }
        }
    }
    relevant
}

/// The true facts of `state` as relaxed-task indices, in increasing order.
#[inline]
#[cfg(test)]
pub(crate) fn state_facts<'a>(state: StateRef<'a>) -> impl Iterator<Item = u32> + 'a {
    state.facts().map(|f: FactId| f.0)
}

/// Lists of indices stored back to back: list `i` is
/// `items[start[i]..start[i + 1]]`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Lists<'a> {
    start: &'a [u32],
    items: &'a [u32],
}

impl<'a> Lists<'a> {
    #[inline]
    pub(crate) fn get(self, i: u32) -> &'a [u32] {
        &self.items[self.start[i as usize] as usize..self.start[i as usize + 1] as usize]
    }
}

/// A monotone priority queue over `(cost, item)` pairs: a radix heap.
///
/// Dijkstra-like explorations only ever push keys that are at least the
/// last popped key, which a radix heap exploits: bucket `i > 0` holds keys
/// whose highest bit differing from the last popped key is bit `i - 1`, so
/// each entry moves to a lower bucket at most 64 times and pushes are
/// `O(1)`. Bucket 0 holds keys equal to the last popped key and is popped
/// last-in first-out. The buckets keep their capacity across
/// [`RadixHeap::clear`], so a warmed-up queue does not allocate.
///
/// The default value has no buckets and must not be pushed to: it is the
/// placeholder left while a queue is lent out with [`std::mem::take`].
#[derive(Clone, Debug, Default)]
pub(crate) struct RadixHeap {
    last: Cost,
    len: usize,
    buckets: Vec<Vec<(Cost, u32)>>,
}

#[inline]
fn bucket_of(key: Cost, last: Cost) -> usize {
    (Cost::BITS - (key ^ last).leading_zeros()) as usize
}

impl RadixHeap {
    pub(crate) fn new(capacity: usize) -> RadixHeap {
        let mut buckets: Vec<Vec<(Cost, u32)>> = (0..=Cost::BITS).map(|_| Vec::new()).collect();
        buckets[0].reserve(capacity);
        RadixHeap {
            last: 0,
            len: 0,
            buckets,
        }
    }

    /// Empties the queue; the next pushes may use any key `>= 0`.
    pub(crate) fn clear(&mut self) {
        if self.len > 0 {
            for b in &mut self.buckets {
                b.clear();
            }
        }
        self.last = 0;
        self.len = 0;
    }

    /// Adds `item` with priority `key`, which must be at least the last
    /// popped key.
    #[inline]
    pub(crate) fn push(&mut self, key: Cost, item: u32) {
        debug_assert!(key >= self.last, "radix heap keys must be monotone");
        self.buckets[bucket_of(key, self.last)].push((key, item));
        self.len += 1;
    }

    /// Removes an entry with the smallest key.
    #[inline]
    pub(crate) fn pop(&mut self) -> Option<(Cost, u32)> {
        if self.len == 0 {
            return None;
        }
        if self.buckets[0].is_empty() {
            self.refill();
        }
        self.len -= 1;
        self.buckets[0].pop()
    }

    /// Moves the entries of the lowest non-empty bucket down, around its
    /// smallest key. Called only when `len > 0` and bucket 0 is empty.
    fn refill(&mut self) {
        let Some(i) = (1..self.buckets.len()).find(|&i| !self.buckets[i].is_empty()) else {
            return;
        };
        let mut moved = std::mem::take(&mut self.buckets[i]);
        // `moved` is non-empty by the choice of `i`.
        let new_last = moved.iter().map(|e| e.0).min().unwrap_or(self.last);
        self.last = new_last;
        for &(k, v) in &moved {
            // Every key shares bits above `i - 1` with the new minimum, so
            // it lands in a bucket below `i`.
            self.buckets[bucket_of(k, new_last)].push((k, v));
        }
        moved.clear();
        self.buckets[i] = moved;
    }
}

/// The queue interface the explorations need: keys pushed are never below
/// the last popped key.
pub(crate) trait MonotoneQueue {
    fn push(&mut self, key: Cost, item: u32);
    fn pop(&mut self) -> Option<(Cost, u32)>;
}

impl MonotoneQueue for RadixHeap {
    #[inline]
    fn push(&mut self, key: Cost, item: u32) {
        RadixHeap::push(self, key, item)
    }

    #[inline]
    fn pop(&mut self) -> Option<(Cost, u32)> {
        RadixHeap::pop(self)
    }
}

/// Dial's bucket queue: a ring of `span` buckets for keys that exceed the
/// last popped key by less than `span`. h-max pushes `c + cost(o)` while
/// settling a fact of cost `c`, so with operator costs below `span` every
/// queued key fits the ring, and a push or pop is a vector push or pop:
/// no comparisons and no redistribution as in [`RadixHeap::refill`]. Ties
/// leave in another order than the radix heap's, which is why only h-max,
/// whose value ignores ties, uses it.
#[derive(Clone, Debug)]
pub(crate) struct DialQueue {
    buckets: Vec<Vec<u32>>,
    /// The bucket of `key`.
    cur: usize,
    /// The last popped key.
    key: Cost,
    len: usize,
}

impl DialQueue {
    /// The largest operator cost for which [`Exploration`] uses a ring
    /// (so at most this many buckets, plus one, are scanned between two
    /// keys).
    pub(crate) const MAX_SPAN: Cost = 64;

    /// A queue for operator costs up to `max_cost` (`< MAX_SPAN`).
    pub(crate) fn new(max_cost: Cost) -> DialQueue {
        DialQueue {
            buckets: vec![Vec::new(); max_cost as usize + 1],
            cur: 0,
            key: 0,
            len: 0,
        }
    }

    pub(crate) fn clear(&mut self) {
        if self.len > 0 {
            for b in &mut self.buckets {
                b.clear();
            }
        }
        self.cur = 0;
        self.key = 0;
        self.len = 0;
    }
}

impl MonotoneQueue for DialQueue {
    #[inline]
    fn push(&mut self, key: Cost, item: u32) {
        let span = self.buckets.len();
        debug_assert!(key >= self.key && key - self.key < span as Cost);
        let offset = (key - self.key) as usize;
        let mut b = self.cur + offset;
        if b >= span {
            b -= span;
        }
        self.buckets[b].push(item);
        self.len += 1;
    }

    #[inline]
    fn pop(&mut self) -> Option<(Cost, u32)> {
        if self.len == 0 {
            return None;
        }
        loop {
            if let Some(item) = self.buckets[self.cur].pop() {
                self.len -= 1;
                return Some((self.key, item));
            }
            self.cur += 1;
            if self.cur == self.buckets.len() {
                self.cur = 0;
            }
            self.key += 1;
        }
    }
}

/// How an operator's precondition costs combine in [`Exploration`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Combine {
    /// h-max: the most expensive precondition.
    Max,
    /// h-add: the sum of the precondition costs.
    Sum,
}

/// Scratch memory and results of one h-max or h-add exploration
/// (Bonet & Geffner 2001), a generalised Dijkstra search over facts.
///
/// Each operator counts its unreached preconditions down; when the count
/// hits zero its effects are offered `cost(o) + agg(pre)`. Facts are
/// settled in increasing cost order, so for h-max the precondition that
/// completes an operator is its most expensive one. The exploration stops
/// as soon as every goal fact is settled: later facts cannot change the
/// goal value, and every supporter reachable backwards from the goal is
/// already final.
#[derive(Clone, Debug)]
pub(crate) struct Exploration {
    pre_count: Vec<u32>,
    unsat: Vec<u32>,
    /// Per operator: the aggregated precondition cost (h-add: sum so far).
    pre_cost: Vec<Cost>,
    /// Per fact: its cost, `INF` if unreached.
    fact_cost: Vec<Cost>,
    /// Per fact: the operator that gave it its cost, `NONE` for facts true
    /// in the state and unreached facts.
    supporter: Vec<u32>,
    is_goal: Vec<bool>,
    queue: RadixHeap,
    /// For h-max when every operator costs less than
    /// [`DialQueue::MAX_SPAN`]: the faster bucket ring.
    ring: Option<DialQueue>,
}

impl Exploration {
    pub(crate) fn new(rt: &RelaxedTask) -> Exploration {
        let mut is_goal = vec![false; rt.num_facts()];
        for &g in rt.goal() {
            is_goal[g as usize] = true;
        }
        Exploration {
            pre_count: rt.pre_counts(),
            unsat: vec![0; rt.num_ops()],
            pre_cost: vec![0; rt.num_ops()],
            fact_cost: vec![INF; rt.num_facts()],
            supporter: vec![NONE; rt.num_facts()],
            is_goal,
            queue: RadixHeap::new(rt.num_facts()),
            ring: rt
                .costs()
                .iter()
                .max()
                .filter(|&&c| c < DialQueue::MAX_SPAN)
                .map(|&c| DialQueue::new(c)),
        }
    }

    #[cfg(test)]
    pub(crate) fn fact_cost(&self, f: u32) -> Cost {
        self.fact_cost[f as usize]
    }

    #[inline]
    pub(crate) fn supporter(&self, f: u32) -> u32 {
        self.supporter[f as usize]
    }

    /// The aggregated precondition cost of operator `o` (meaningful for
    /// operators whose preconditions were all reached).
    #[inline]
    pub(crate) fn pre_cost(&self, o: u32) -> Cost {
        self.pre_cost[o as usize]
    }

    /// Runs the exploration from `state` and returns the goal's value:
    /// the max (h-max) or sum (h-add) of the goal facts' costs, `INF` if
    /// one is unreachable.
    pub(crate) fn run(&mut self, rt: &RelaxedTask, state: StateRef<'_>, combine: Combine) -> Cost {
        // The queues are lent to `run_impl` so that it can borrow `self`.
        let mut queue = std::mem::take(&mut self.queue);
        queue.clear();
        let h = match (combine, self.ring.take()) {
            (Combine::Max, Some(mut ring)) => {
                ring.clear();
                let h = self.run_impl::<false, _>(rt, state, &mut ring);
                self.ring = Some(ring);
                h
            }
            (Combine::Max, None) => self.run_impl::<false, _>(rt, state, &mut queue),
            (Combine::Sum, ring) => {
                self.ring = ring;
                self.run_impl::<true, _>(rt, state, &mut queue)
            }
        };
        self.queue = queue;
        h
    }

    fn run_impl<const SUM: bool, Q: MonotoneQueue>(
        &mut self,
        rt: &RelaxedTask,
        state: StateRef<'_>,
        queue: &mut Q,
    ) -> Cost {
        self.unsat.copy_from_slice(&self.pre_count);
        self.pre_cost.fill(0);
        self.fact_cost.fill(INF);
        self.supporter.fill(NONE);
        let mut open_goals = rt.goal().len();
        if open_goals == 0 {
            return 0;
        }
        // The state's facts in increasing order: facts of equal cost leave
        // the queue last in first out, and this is the order in which Fast
        // Downward's exploration meets them once the grounder numbers facts
        // as it does (`ground::sas_order`), so supporter ties, which decide
        // FF's relaxed plan, go the same way.
        for f in state.facts() {
            self.fact_cost[f.index()] = 0;
            queue.push(0, f.0);
        }
        for &o in rt.no_pre() {
            self.fire(rt, o, rt.cost(o), queue);
        }
        while let Some((c, f)) = queue.pop() {
            if c > self.fact_cost[f as usize] {
                continue; // a stale entry: `f` was settled cheaper already
            }
            if self.is_goal[f as usize] {
                open_goals -= 1;
                if open_goals == 0 {
                    break;
                }
            }
            for &o in rt.pre_of(f) {
                let oi = o as usize;
                if SUM {
                    self.pre_cost[oi] = add_costs(self.pre_cost[oi], c);
                } else {
                    // Facts settle in increasing order: the last one is the max.
                    self.pre_cost[oi] = c;
                }
                self.unsat[oi] -= 1;
                if self.unsat[oi] == 0 {
                    self.fire(rt, o, add_costs(self.pre_cost[oi], rt.cost(o)), queue);
                }
            }
        }
        let goal = rt.goal().iter().map(|&g| self.fact_cost[g as usize]);
        if SUM {
            goal.fold(0, |acc, c| {
                if c == INF || acc == INF {
                    INF
                } else {
                    add_costs(acc, c)
                }
            })
        } else {
            goal.max().unwrap_or(0)
        }
    }

    /// Offers cost `target` to the effects of operator `o`. Ties keep the
    /// earlier supporter, as in Fast Downward.
    #[inline]
    fn fire<Q: MonotoneQueue>(&mut self, rt: &RelaxedTask, o: u32, target: Cost, queue: &mut Q) {
        for &e in rt.eff(o) {
            if target < self.fact_cost[e as usize] {
                self.fact_cost[e as usize] = target;
                self.supporter[e as usize] = o;
                queue.push(target, e);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heuristics::testing::{op, task};
    use crate::state::State;
    use crate::task::ConditionalEffect;

    #[test]
    fn radix_heap_pops_in_key_order() {
        let mut q = RadixHeap::new(4);
        for (k, v) in [(5, 0), (3, 1), (9, 2), (3, 3), (1000, 4)] {
            q.push(k, v);
        }
        assert_eq!(q.pop().map(|e| e.0), Some(3));
        assert_eq!(q.pop().map(|e| e.0), Some(3));
        q.push(4, 5);
        q.push(1 << 40, 6);
        let rest: Vec<_> = std::iter::from_fn(|| q.pop()).collect();
        assert_eq!(rest, [(4, 5), (5, 0), (9, 2), (1000, 4), (1 << 40, 6)]);
        q.clear();
        q.push(0, 7);
        assert_eq!(q.pop(), Some((0, 7)));
        assert_eq!(q.pop(), None);
    }

    #[test]
    fn dial_queue_pops_in_key_order_around_the_ring() {
        // Span 3 (costs up to 2): keys stay within 2 of the last popped.
        let mut q = DialQueue::new(2);
        q.push(0, 0);
        q.push(2, 1);
        q.push(1, 2);
        assert_eq!(q.pop(), Some((0, 0)));
        q.push(2, 3);
        assert_eq!(q.pop(), Some((1, 2)));
        q.push(3, 4);
        // Bucket 2 is last-in first-out; key 3 wraps to bucket 0.
        let rest: Vec<_> = std::iter::from_fn(|| q.pop()).collect();
        assert_eq!(rest, [(2, 3), (2, 1), (3, 4)]);
        q.push(5, 5);
        assert_eq!(q.pop(), Some((5, 5)));
        q.clear();
        q.push(1, 6);
        assert_eq!(q.pop(), Some((1, 6)));
        assert_eq!(q.pop(), None);
    }

    #[test]
    fn state_facts_come_in_increasing_order() {
        let s = State::from_facts(
            200,
            &[FactId(0), FactId(5), FactId(63), FactId(64), FactId(199)],
        );
        let up: Vec<u32> = state_facts(s.as_ref()).collect();
        assert_eq!(up, [0, 5, 63, 64, 199]);
    }

    #[test]
    fn conditional_effects_become_operators_with_the_condition_added() {
        // Facts a=0 b=1 c=2 g=3; o: pre {a}, add {a, b}, when {c} add {g}.
        let mut o = op("o", &[0], &[0, 1], &[], 4);
        o.cond_effects.push(ConditionalEffect {
            condition: vec![FactId(2)],
            add: vec![FactId(3)],
            del: vec![],
        });
        let t = task(4, vec![o, op("empty", &[1], &[], &[0], 1)], &[0], &[1, 3]);
        let rt = RelaxedTask::new(&t);
        // The effect `a` is also a precondition and is dropped; the
        // delete-only operator `empty` is dropped entirely.
        assert_eq!(rt.num_ops(), 2);
        assert_eq!((rt.pre(0), rt.eff(0), rt.cost(0)), (&[0][..], &[1][..], 4));
        assert_eq!((rt.pre(1), rt.eff(1)), (&[0, 2][..], &[3][..]));
        assert_eq!(rt.origin(1), Some(OpId(0)));
        assert_eq!(rt.pre_of(0), &[0, 1]);
        assert_eq!(rt.pre_of(2), &[1]);
        assert_eq!(rt.eff_of(3), &[1]);
    }

    #[test]
    fn effects_irrelevant_to_the_goal_are_dropped() {
        // Facts a=0 b=1 c=2 d=3 g=4, goal {g}.
        // x: a -> {b, d}; y: b -> g; z: d -> c. Relevant: g, b (y's
        // precondition), a (x's). d and c lead nowhere: x keeps only b, z
        // goes.
        let t = task(
            5,
            vec![
                op("x", &[0], &[1, 3], &[], 1),
                op("y", &[1], &[4], &[], 1),
                op("z", &[3], &[2], &[], 1),
            ],
            &[0],
            &[4],
        );
        let rt = RelaxedTask::new(&t);
        assert_eq!(rt.num_ops(), 2);
        assert_eq!((rt.pre(0), rt.eff(0)), (&[0][..], &[1][..]));
        assert_eq!((rt.pre(1), rt.eff(1)), (&[1][..], &[4][..]));
        assert!(rt.pre_of(3).is_empty());
    }

    #[test]
    fn artificial_goal_gives_every_operator_a_precondition() {
        // Facts a=0 b=1; o0: {} -> {a}; o1: {a} -> {b}; goal {b}.
        let t = task(
            2,
            vec![op("o0", &[], &[0], &[], 1), op("o1", &[0], &[1], &[], 1)],
            &[],
            &[1],
        );
        let plain = RelaxedTask::new(&t);
        assert_eq!(plain.no_pre(), &[0]);
        let rt = RelaxedTask::with_artificial_goal(&t);
        assert_eq!(rt.num_facts(), 4);
        assert_eq!(rt.always_true(), Some(2));
        assert!(rt.no_pre().is_empty());
        assert_eq!(rt.pre(0), &[2]);
        assert_eq!((rt.pre(2), rt.eff(2), rt.cost(2)), (&[1][..], &[3][..], 0));
        assert_eq!(rt.origin(2), None);
        assert_eq!(rt.goal(), &[3]);
    }

    #[test]
    fn exploration_computes_hmax_and_hadd() {
        // Facts a=0 b=1 c=2 d=3; o1: a->b (1), o2: a->c (2), o3: {b,c}->d (1).
        // h-max(d) = max(1, 2) + 1 = 3; h-add(d) = 1 + 2 + 1 = 4.
        let t = task(
            4,
            vec![
                op("o1", &[0], &[1], &[], 1),
                op("o2", &[0], &[2], &[], 2),
                op("o3", &[1, 2], &[3], &[], 1),
            ],
            &[0],
            &[3],
        );
        let rt = RelaxedTask::new(&t);
        let mut ex = Exploration::new(&rt);
        let s = State::initial(&t);
        assert_eq!(ex.run(&rt, s.as_ref(), Combine::Max), 3);
        assert_eq!(ex.run(&rt, s.as_ref(), Combine::Sum), 4);
        assert_eq!(ex.supporter(3), 2);
        assert_eq!(ex.pre_cost(2), 3);
        assert_eq!(ex.fact_cost(2), 2);
    }
}
