//! `lmcut()`: the landmark-cut heuristic of Helmert & Domshlak (2009),
//! "Landmarks, critical paths and abstractions: what's the difference
//! anyway?", ICAPS 2009.
//!
//! LM-cut repeatedly finds a disjunctive action landmark (a cut), counts
//! its cheapest cost and subtracts that cost from every operator of the
//! cut, until h-max of the goal drops to 0. The sum of the cut costs is
//! the value. One round, on the relaxation of [`super::relaxed`] with the
//! artificial goal fact `G` and always-true fact (so every operator has a
//! precondition):
//! 1. h-max with the current (reduced) costs, keeping for each operator its
//!    h-max supporter: the precondition with the highest cost (the last one
//!    settled by the exploration). The justification graph has an edge
//!    `supporter(o) -> e` of weight `cost(o)` for every effect `e` of `o`.
//! 2. The goal zone: the facts from which `G` is reached through zero-cost
//!    edges, found backwards from `G` over achievers of cost 0. On the way,
//!    a zero-cost achiever whose preconditions tie for the maximum cost
//!    gets as supporter one on the border of the zone or already inside it,
//!    as in current Fast Downward (its default `border_detection` and
//!    `goal_zone_detection`). The zone then stops at the first facts that
//!    need a positive-cost operator, and later cuts share fewer operators,
//!    so the values rise (markedly on depots).
//! 3. The cut: every operator with an edge into the goal zone from a fact
//!    the state reaches along justification edges that stay outside the
//!    zone. Its cheapest cost `m > 0` is added to h and subtracted from
//!    every cut operator. The paper (and Fast Downward) search forward
//!    from the state over the whole justification graph; we look only at
//!    the operators into the zone, which are few, and check each one's
//!    supporter by a depth-first search back to the state that tries the
//!    h-max path first (answers are kept for the round). Same set, far
//!    less work, since the operators into the zone are few.
//! 4. h-max is then updated incrementally, as the paper suggests: only the
//!    effects of cut operators got cheaper, so a Dijkstra-like pass starts
//!    there and re-evaluates an operator's supporter only when its current
//!    supporter's cost dropped.
//!
//! Each fact keeps an intrusive list of the operators it supports, so the
//! update follows justification edges directly instead of testing every
//! operator a fact is a precondition of, and the operator that gave it its
//! cost (its achiever), which the cut's backward check tries first.
//! The first h-max exploration is complete (not stopped at the goal),
//! since later rounds depend on the supporters of every reachable
//! operator. Marks of the goal zone and of the backward check carry the
//! round's number, so starting a round clears them without touching the
//! facts.
//!
//! LM-cut's value depends on how ties between supporters are broken, and
//! we break them as Fast Downward does:
//! - the first exploration picks the last precondition settled; facts of
//!   equal cost settle last in, first out, starting from the state's facts
//!   pushed in increasing order and then the always-true fact, in the
//!   task's fact numbering, which the grounder makes Fast Downward's
//!   (`ground::sas_order`);
//! - a re-evaluation keeps the current supporter unless a precondition is
//!   strictly more expensive, scanning the preconditions in Fast Downward's
//!   order: those on variables the operator does not change first, then
//!   those it changes, in its translator's first variable numbering
//!   ([`crate::task::Task::fd_precondition_order`]); sorted by fact id
//!   instead, values and expansions differ from Fast Downward's (on
//!   mystery, for one);
//! - the update meets the operators a fact supports in increasing order,
//!   as Fast Downward, which scans the operators the fact is a
//!   precondition of. Our lists keep the order in which operators got
//!   their supporter, which is increasing after the first exploration; a
//!   list that an operator joined out of order is sorted before it is
//!   read (without that, expansions differ on depots).
//!
//! One tie stays ours: the cut's operators reach the update in the order
//! the backward check finds them. Fast Downward hands them over in its
//! forward search's order, which only a forward search yields; ordering
//! the cut that way (searching forward only in the rounds where two cut
//! operators offer different facts at one cost) makes LM-cut's counts equal
//! on depots as well, but costs far more work per evaluation, so the
//! backward order stays. The README's performance section gives the
//! expansion counts against Fast Downward's.
//!
//! - admissible: yes (each cut is a landmark and costs are partitioned);
//!   consistent: no; safe: yes (a dead end means h-max is infinite);
//! - preferred operators: none;
//! - conditional effects: not supported ([`LmCut::new`] fails), as in Fast
//!   Downward.

#[cfg(test)]
use super::relaxed::state_facts;
use super::relaxed::{add_costs, RadixHeap, RelaxedTask, INF, NONE};
use super::{HValue, Heuristic, HeuristicError};
use crate::state::StateRef;
use crate::task::{Cost, Task};

/// The LM-cut heuristic (see the module documentation).
#[derive(Clone, Debug)]
pub struct LmCut {
    rt: RelaxedTask,
    w: Work,
}

/// LM-cut's scratch memory, apart from the relaxed task it reads so that
/// both can be borrowed at once.
#[derive(Clone, Debug)]
struct Work {
    always_true: u32,
    goal: u32,
    pre_count: Vec<u32>,
    unsat: Vec<u32>,
    /// Per operator: its cost in the current round (reduced by the cuts).
    cost: Vec<Cost>,
    /// The supporters: per operator its h-max supporter (`NONE` while
    /// unreached), and per fact the operators it supports, as an
    /// intrusive doubly linked list, so the update follows
    /// justification edges without scanning every operator a fact is a
    /// precondition of.
    sups: SupporterLists,
    /// Per operator: the h-max cost of its supporter.
    supporter_cost: Vec<Cost>,
    /// Per fact: its h-max cost, `INF` if unreachable.
    fact_cost: Vec<Cost>,
    /// Per fact: the operator that gave it its current cost, `NONE` for
    /// the state's facts (and unreached ones). Following achievers and
    /// their supporters leads back to the state along justification edges.
    achiever: Vec<u32>,
    /// Per fact: `zone` if the current round found the state reaches it
    /// outside the goal zone, `zone + 1` if it found it does not (see
    /// [`Work::reaches_state`]).
    reach: Vec<u32>,
    /// Per fact: `visit_stamp` if the current backward search visited it.
    visited: Vec<u32>,
    visit_stamp: u32,
    /// The facts the current backward search visited.
    seen: Vec<u32>,
    /// The backward search's stack: a fact and its next achiever.
    back_stack: Vec<(u32, u32)>,
    /// The operators with an effect in the current goal zone, each once.
    into_zone_ops: Vec<u32>,
    /// Per fact: `zone` if it is in the goal zone of the current round,
    /// `zone + 1` if the forward search reached it, anything smaller if
    /// neither.
    mark: Vec<u32>,
    /// The goal-zone mark of the current round (even, grows by 2 a round).
    zone: u32,
    /// Per operator: `zone` if it has an effect in the goal zone of the
    /// current round (set when the effect joins the zone), so the forward
    /// search tells a cut operator in one test instead of scanning its
    /// effects.
    into_zone: Vec<u32>,
    /// The goal-zone search's stack: a fact and its next achiever.
    zone_stack: Vec<(u32, u32)>,
    cut: Vec<u32>,
    /// The operators one fact supports, in increasing order.
    ops_buf: Vec<u32>,
    queue: Queue,
}

impl LmCut {
    /// Builds LM-cut for `task`; fails on conditional effects.
    pub fn new(task: &Task) -> Result<LmCut, HeuristicError> {
        if task.has_conditional_effects() {
            return Err(HeuristicError::Unsupported {
                heuristic: "lmcut",
                feature: "conditional effects",
            });
        }
        let rt = RelaxedTask::with_artificial_goal(task);
        let (nf, no) = (rt.num_facts(), rt.num_ops());
        // `with_artificial_goal` always creates both artificial facts.
        let always_true = rt.always_true().unwrap_or(NONE);
        let goal = rt.goal()[0];
        let w = Work {
            always_true,
            goal,
            pre_count: rt.pre_counts(),
            unsat: vec![0; no],
            cost: vec![0; no],
            sups: SupporterLists {
                of: vec![NONE; no],
                head: vec![NONE; nf],
                tail: vec![NONE; nf],
                next: vec![NONE; no],
                prev: vec![NONE; no],
                unsorted: vec![false; nf],
            },
            supporter_cost: vec![INF; no],
            fact_cost: vec![INF; nf],
            achiever: vec![NONE; nf],
            reach: vec![0; nf],
            visited: vec![0; nf],
            visit_stamp: 0,
            seen: Vec::with_capacity(nf),
            back_stack: Vec::with_capacity(nf),
            into_zone_ops: Vec::with_capacity(no),
            mark: vec![0; nf],
            zone: 0,
            into_zone: vec![0; no],
            zone_stack: Vec::with_capacity(nf),
            cut: Vec::with_capacity(no),
            ops_buf: Vec::new(),
            queue: Queue::new(&rt),
        };
        Ok(LmCut { rt, w })
    }
}

/// Each operator's h-max supporter, and for each fact the list of the
/// operators it supports (see [`Work::sups`]).
#[derive(Clone, Debug)]
struct SupporterLists {
    /// Per operator: its supporter, `NONE` while unreached.
    of: Vec<u32>,
    /// Per fact: the first and the last operator it supports. Operators
    /// join at the end, so a fact's list is in the order its operators got
    /// it as supporter: after the first exploration, increasing operator
    /// order, the order in which Fast Downward's update meets them.
    head: Vec<u32>,
    tail: Vec<u32>,
    /// Per operator: the next and previous operators of its supporter's
    /// list.
    next: Vec<u32>,
    prev: Vec<u32>,
    /// Per fact: whether an operator joined its list after a higher
    /// numbered one, so that the list may be out of operator order.
    unsorted: Vec<bool>,
}

impl SupporterLists {
    /// Makes `f` the supporter of `o`, which has none.
    #[inline]
    fn link(&mut self, o: u32, f: u32) {
        let tail = self.tail[f as usize];
        self.prev[o as usize] = tail;
        self.next[o as usize] = NONE;
        if tail == NONE {
            self.head[f as usize] = o;
        } else {
            self.next[tail as usize] = o;
            if tail > o {
                self.unsorted[f as usize] = true;
            }
        }
        self.tail[f as usize] = o;
        self.of[o as usize] = f;
    }

    /// The operators `f` supports, in increasing order, into `out`.
    fn collect_sorted(&self, f: u32, out: &mut Vec<u32>) {
        out.clear();
        let mut o = self.head[f as usize];
        while o != NONE {
            out.push(o);
            o = self.next[o as usize];
        }
        if self.unsorted[f as usize] {
            out.sort_unstable();
        }
    }

    /// Removes `o` from its supporter's list.
    #[inline]
    fn unlink(&mut self, o: u32) {
        let (prev, next) = (self.prev[o as usize], self.next[o as usize]);
        if prev == NONE {
            self.head[self.of[o as usize] as usize] = next;
        } else {
            self.next[prev as usize] = next;
        }
        if next == NONE {
            self.tail[self.of[o as usize] as usize] = prev;
        } else {
            self.prev[next as usize] = prev;
        }
        self.of[o as usize] = NONE;
    }
}

/// The explorations' priority queue. Equally expensive facts leave last in,
/// first out in both forms, as from Fast Downward's bucket queue, which
/// decides LM-cut's supporter ties. Buckets indexed by cost when h-max
/// values are small (at most the number of facts times the largest
/// operator cost), where a push or a pop is a vector push or pop; a radix
/// heap otherwise.
#[derive(Clone, Debug)]
enum Queue {
    Buckets {
        buckets: Vec<Vec<u32>>,
        /// The bucket of the last popped key: no key below it is queued.
        cur: usize,
        len: usize,
    },
    Radix(RadixHeap),
}

impl Queue {
    /// The most buckets [`Queue::Buckets`] may use.
    const MAX_BUCKETS: u64 = 1 << 12;

    fn new(rt: &RelaxedTask) -> Queue {
        let max_cost = rt.costs().iter().copied().max().unwrap_or(0);
        let bound = max_cost.saturating_mul(rt.num_facts() as u64);
        if bound < Queue::MAX_BUCKETS {
            Queue::Buckets {
                buckets: vec![Vec::new(); bound as usize + 1],
                cur: 0,
                len: 0,
            }
        } else {
            Queue::Radix(RadixHeap::new(rt.num_facts()))
        }
    }

    fn clear(&mut self) {
        match self {
            Queue::Buckets { buckets, cur, len } => {
                if *len > 0 {
                    buckets.iter_mut().for_each(Vec::clear);
                }
                *cur = 0;
                *len = 0;
            }
            Queue::Radix(q) => q.clear(),
        }
    }

    /// Queues `item` at `key`, which is at least the last popped key (and
    /// a finite h-max value).
    #[inline]
    fn push(&mut self, key: Cost, item: u32) {
        match self {
            Queue::Buckets { buckets, cur, len } => {
                debug_assert!(key as usize >= *cur);
                buckets[key as usize].push(item);
                *len += 1;
            }
            Queue::Radix(q) => q.push(key, item),
        }
    }

    #[inline]
    fn pop(&mut self) -> Option<(Cost, u32)> {
        match self {
            Queue::Buckets { buckets, cur, len } => {
                if *len == 0 {
                    return None;
                }
                *len -= 1;
                loop {
                    if let Some(item) = buckets[*cur].pop() {
                        return Some((*cur as Cost, item));
                    }
                    *cur += 1;
                }
            }
            Queue::Radix(q) => q.pop(),
        }
    }
}

/// Offers `target`, the cost of reaching the effects of operator `o`, to
/// those effects: where it is an improvement, lowers their cost, records
/// `o` as their achiever and queues them.
#[inline]
fn offer(
    o: u32,
    effects: &[u32],
    target: Cost,
    fact_cost: &mut [Cost],
    achiever: &mut [u32],
    queue: &mut Queue,
) {
    for &e in effects {
        if target < fact_cost[e as usize] {
            fact_cost[e as usize] = target;
            achiever[e as usize] = o;
            queue.push(target, e);
        }
    }
}

impl Work {
    /// Step 1: complete h-max exploration from `state` with the original
    /// costs.
    fn hmax(&mut self, rt: &RelaxedTask, state: StateRef<'_>) {
        self.cost.copy_from_slice(rt.costs());
        self.unsat.copy_from_slice(&self.pre_count);
        self.sups.of.fill(NONE);
        self.sups.head.fill(NONE);
        self.sups.tail.fill(NONE);
        self.sups.unsorted.fill(false);
        self.fact_cost.fill(INF);
        self.achiever.fill(NONE);
        self.queue.clear();
        let Work {
            always_true,
            unsat,
            cost,
            sups,
            supporter_cost,
            fact_cost,
            achiever,
            queue,
            ..
        } = self;
        let (pre_of, eff) = (rt.pre_of_lists(), rt.eff_lists());
        // The order decides ties between supporters: the state's facts in
        // increasing order, then the always-true fact, as Fast Downward
        // pushes them (see `ground::sas_order` for the numbering).
        for f in state
            .facts()
            .map(|f| f.0)
            .chain(std::iter::once(*always_true))
        {
            fact_cost[f as usize] = 0;
            queue.push(0, f);
        }
        while let Some((c, f)) = queue.pop() {
            if c > fact_cost[f as usize] {
                continue;
            }
            for &o in pre_of.get(f) {
                let oi = o as usize;
                unsat[oi] -= 1;
                if unsat[oi] == 0 {
                    // Facts settle in increasing cost: `f` is the max.
                    sups.link(o, f);
                    supporter_cost[oi] = c;
                    offer(
                        o,
                        eff.get(o),
                        add_costs(c, cost[oi]),
                        fact_cost,
                        achiever,
                        queue,
                    );
                }
            }
        }
    }

    /// Starts a round: every fact becomes unmarked.
    fn next_round(&mut self) {
        if self.zone >= u32::MAX - 3 {
            self.mark.fill(0);
            self.into_zone.fill(0);
            self.reach.fill(0);
            self.zone = 0;
        }
        self.zone += 2;
    }

    /// Step 2: marks the goal zone.
    ///
    /// The search is depth-first, as the recursive definition: a fact's
    /// zero-cost achievers are taken in order, and the zone behind one
    /// achiever's supporter is complete before the next achiever's
    /// supporter ties are broken (which looks at the zone).
    fn mark_goal_zone(&mut self, rt: &RelaxedTask) {
        let zone = self.zone;
        self.into_zone_ops.clear();
        self.mark[self.goal as usize] = zone;
        self.enter_zone(rt, self.goal);
        self.zone_stack.push((self.goal, 0));
        while let Some(top) = self.zone_stack.last_mut() {
            let (f, i) = *top;
            let Some(&o) = rt.eff_of(f).get(i as usize) else {
                self.zone_stack.pop();
                continue;
            };
            top.1 += 1;
            if self.cost[o as usize] != 0 || self.sups.of[o as usize] == NONE {
                continue;
            }
            self.break_supporter_ties(rt, o);
            let s = self.sups.of[o as usize];
            if self.mark[s as usize] != zone {
                self.mark[s as usize] = zone;
                self.enter_zone(rt, s);
                self.zone_stack.push((s, 0));
            }
        }
    }

    /// Marks the achievers of `f`, which joins the goal zone, as operators
    /// into the zone.
    #[inline]
    fn enter_zone(&mut self, rt: &RelaxedTask, f: u32) {
        let zone = self.zone;
        for &a in rt.eff_of(f) {
            if self.into_zone[a as usize] != zone {
                self.into_zone[a as usize] = zone;
                self.into_zone_ops.push(a);
            }
        }
    }

    /// Re-chooses the supporter of the zero-cost operator `o` among its
    /// preconditions of the same (maximal) cost, as Fast Downward's LM-cut
    /// does by default (its `border_detection` and `goal_zone_detection`
    /// options): the first precondition, in order, that either has no
    /// zero-cost achiever (it lies on the border of the goal zone, so the
    /// zone stops there and the cut runs closer to the goal) or is already
    /// in the goal zone (so the zone does not grow for nothing). Either way
    /// the justification graph keeps its costs; only which of several
    /// equally expensive edges it uses changes, and with it how many
    /// operators the later cuts share.
    fn break_supporter_ties(&mut self, rt: &RelaxedTask, o: u32) {
        let sc = self.supporter_cost[o as usize];
        let zone = self.zone;
        for &p in rt.pre(o) {
            if self.fact_cost[p as usize] != sc {
                continue;
            }
            let border = rt.eff_of(p).iter().all(|&a| self.cost[a as usize] != 0);
            if border || self.mark[p as usize] == zone {
                if p != self.sups.of[o as usize] {
                    self.sups.unlink(o);
                    self.sups.link(o, p);
                }
                return;
            }
        }
    }

    /// Step 3: collects the cut into `self.cut`.
    ///
    /// The cut is every operator with an effect in the goal zone whose
    /// supporter the state reaches along justification edges that stay
    /// outside the zone. Rather than searching forward from the state over
    /// the whole justification graph (as the paper and Fast Downward do),
    /// only the candidates are looked at, the operators into the zone: for
    /// each, a depth-first search goes back from its supporter through
    /// achievers and their supporters until it meets the state. The fact's
    /// own cheapest achiever is tried first, so the first path tried is
    /// usually the h-max path and the search stops at once. The set is the
    /// same as the forward search's (the tests check it); only its order
    /// differs.
    fn find_cut(&mut self, rt: &RelaxedTask) {
        self.cut.clear();
        let zone = self.zone;
        for i in 0..self.into_zone_ops.len() {
            let o = self.into_zone_ops[i];
            let s = self.sups.of[o as usize];
            // Unreached, or a zero-cost operator whose supporter is in the
            // zone itself: not an edge from outside.
            if s == NONE || self.mark[s as usize] == zone {
                continue;
            }
            if self.reaches_state(rt, s) {
                self.cut.push(o);
            }
        }
    }

    /// Whether the state reaches `f` along justification edges outside the
    /// goal zone: searching backwards from `f`, a fact is reached from one
    /// of its achievers that is not into the zone and whose supporter is
    /// outside the zone, down to a fact without achiever (a fact of the
    /// state, or the always-true fact). Answers are kept for the round:
    /// every fact on a successful path is reached; every fact a failed
    /// search visited is not (it saw all of their backward-reachable
    /// facts).
    fn reaches_state(&mut self, rt: &RelaxedTask, f: u32) -> bool {
        let zone = self.zone;
        match self.reach[f as usize] {
            r if r == zone => return true,
            r if r == zone + 1 => return false,
            _ => {}
        }
        if self.visit_stamp == u32::MAX {
            self.visited.fill(0);
            self.visit_stamp = 0;
        }
        self.visit_stamp += 1;
        let stamp = self.visit_stamp;
        self.visited[f as usize] = stamp;
        self.seen.clear();
        self.seen.push(f);
        self.back_stack.clear();
        self.back_stack.push((f, 0));
        while let Some(top) = self.back_stack.last_mut() {
            let (g, i) = *top;
            if self.achiever[g as usize] == NONE || self.reach[g as usize] == zone {
                // A fact of the state (it has no achiever), or one this
                // round already found reached: the path on the stack is a
                // witness.
                for &(h, _) in &self.back_stack {
                    self.reach[h as usize] = zone;
                }
                return true;
            }
            // Achiever 0 is `g`'s cheapest one, then all of them in order.
            let recorded = self.achiever[g as usize];
            let a = if i == 0 {
                Some(recorded)
            } else {
                rt.eff_of(g).get(i as usize - 1).copied()
            };
            let Some(a) = a else {
                self.back_stack.pop();
                continue;
            };
            top.1 += 1;
            if (i > 0 && a == recorded) || self.into_zone[a as usize] == zone {
                continue;
            }
            let p = self.sups.of[a as usize];
            if p == NONE
                || self.mark[p as usize] == zone
                || self.visited[p as usize] == stamp
                || self.reach[p as usize] == zone + 1
            {
                continue;
            }
            self.visited[p as usize] = stamp;
            self.seen.push(p);
            self.back_stack.push((p, 0));
        }
        for &h in &self.seen {
            self.reach[h as usize] = zone + 1;
        }
        false
    }

    /// Step 3 as the paper states it, the reference for [`Work::find_cut`]
    /// in the tests: searching forward from the state's facts along
    /// justification edges that stay outside the goal zone, every operator
    /// with an edge into the zone.
    #[cfg(test)]
    fn forward_cut(&mut self, rt: &RelaxedTask, state: StateRef<'_>) {
        let Work {
            always_true,
            sups,
            mark,
            zone,
            into_zone,
            cut,
            ..
        } = self;
        let zone = *zone;
        let eff = rt.eff_lists();
        let mut stack = Vec::new();
        for f in state_facts(state).chain(std::iter::once(*always_true)) {
            // A state fact in the goal zone would mean h-max(G) = 0.
            debug_assert_ne!(mark[f as usize], zone);
            mark[f as usize] = zone + 1;
            stack.push(f);
        }
        while let Some(f) = stack.pop() {
            let mut o = sups.head[f as usize];
            while o != NONE {
                if into_zone[o as usize] == zone {
                    cut.push(o);
                } else {
                    for &e in eff.get(o) {
                        if mark[e as usize] < zone {
                            mark[e as usize] = zone + 1;
                            stack.push(e);
                        }
                    }
                }
                o = sups.next[o as usize];
            }
        }
    }

    /// Checks the cut of [`Work::find_cut`] against the forward search's:
    /// the same operators, each once. Run in every round of the unit tests.
    #[cfg(test)]
    fn check_cut(&mut self, rt: &RelaxedTask, state: StateRef<'_>) {
        let mut found = std::mem::take(&mut self.cut);
        self.forward_cut(rt, state);
        let mut reference = std::mem::replace(&mut self.cut, found.clone());
        found.sort_unstable();
        reference.sort_unstable();
        assert_eq!(found, reference, "cut");
    }

    /// Checks the incremental h-max against a fixpoint computation with
    /// the current costs: every fact's cost, and every reached operator's
    /// supporter being a most expensive precondition. Run after every round
    /// of the unit tests.
    #[cfg(test)]
    fn check_hmax(&self, rt: &RelaxedTask, state: StateRef<'_>) {
        let mut c = vec![INF; rt.num_facts()];
        for f in state_facts(state).chain(std::iter::once(self.always_true)) {
            c[f as usize] = 0;
        }
        let mut changed = true;
        while changed {
            changed = false;
            for o in 0..rt.num_ops() as u32 {
                let pre = rt.pre(o).iter().map(|&p| c[p as usize]).max().unwrap_or(0);
                if pre == INF {
                    continue;
                }
                for &e in rt.eff(o) {
                    if pre + self.cost[o as usize] < c[e as usize] {
                        c[e as usize] = pre + self.cost[o as usize];
                        changed = true;
                    }
                }
            }
        }
        assert_eq!(c, self.fact_cost, "incremental h-max");
        for o in 0..rt.num_ops() as u32 {
            let pre = rt.pre(o).iter().map(|&p| c[p as usize]).max().unwrap_or(0);
            let s = self.sups.of[o as usize];
            assert_eq!(s == NONE, pre == INF, "operator {o} reached");
            if s != NONE {
                assert_eq!((c[s as usize], self.supporter_cost[o as usize]), (pre, pre));
            }
        }
    }

    /// Step 4: updates h-max after the costs of the cut operators dropped.
    /// Only their effects got cheaper, so a Dijkstra-like pass starts
    /// there; each fact it settles re-evaluates the operators it supports.
    fn update_hmax(&mut self, rt: &RelaxedTask) {
        self.queue.clear();
        let Work {
            cost,
            supporter_cost,
            fact_cost,
            achiever,
            cut,
            queue,
            ..
        } = self;
        let eff = rt.eff_lists();
        for &o in cut.iter() {
            let oi = o as usize;
            offer(
                o,
                eff.get(o),
                add_costs(supporter_cost[oi], cost[oi]),
                fact_cost,
                achiever,
                queue,
            );
        }
        while let Some((c, f)) = self.queue.pop() {
            if c <= self.fact_cost[f as usize] {
                self.update_supported(rt, f, c);
            }
        }
    }

    /// Re-evaluates the operators `f` supports, now that `f` costs `c`,
    /// in increasing order, as Fast Downward meets them (it scans the
    /// operators `f` is a precondition of): straight from the list while
    /// it is in order, else from a sorted copy. No operator joins `f`'s
    /// list meanwhile (a new supporter costs more than `f`).
    #[inline]
    fn update_supported(&mut self, rt: &RelaxedTask, f: u32, c: Cost) {
        let in_order = !self.sups.unsorted[f as usize];
        let mut i = 0;
        let mut o = if in_order {
            self.sups.head[f as usize]
        } else {
            self.sups.collect_sorted(f, &mut self.ops_buf);
            self.ops_buf.first().copied().unwrap_or(NONE)
        };
        while o != NONE {
            // `o` may move to another list below.
            let next = if in_order {
                self.sups.next[o as usize]
            } else {
                i += 1;
                self.ops_buf.get(i).copied().unwrap_or(NONE)
            };
            if self.supporter_cost[o as usize] > c {
                self.reevaluate(rt, o, f, c);
            }
            o = next;
        }
    }

    /// Operator `o`'s supporter `f` got cheaper (now `c`), so the most
    /// expensive precondition may now be another: it becomes the
    /// supporter (`f` stays on ties), and if the supporter's cost dropped,
    /// the effects are offered the lower cost.
    #[inline]
    fn reevaluate(&mut self, rt: &RelaxedTask, o: u32, f: u32, c: Cost) {
        let oi = o as usize;
        let mut best = (f, c);
        for &p in rt.pre_lists().get(o) {
            let pc = self.fact_cost[p as usize];
            if pc > best.1 {
                best = (p, pc);
            }
        }
        if best.0 != f {
            self.sups.unlink(o);
            self.sups.link(o, best.0);
        }
        if best.1 < self.supporter_cost[oi] {
            self.supporter_cost[oi] = best.1;
            offer(
                o,
                rt.eff_lists().get(o),
                add_costs(best.1, self.cost[oi]),
                &mut self.fact_cost,
                &mut self.achiever,
                &mut self.queue,
            );
        }
    }
}

impl Heuristic for LmCut {
    fn name(&self) -> &'static str {
        "lmcut"
    }

    fn evaluate(&mut self, state: StateRef<'_>, _want_preferred: bool) -> HValue {
        let (rt, w) = (&self.rt, &mut self.w);
        w.hmax(rt, state);
        if w.fact_cost[w.goal as usize] == INF {
            return HValue::DeadEnd;
        }
        let mut h: Cost = 0;
        while w.fact_cost[w.goal as usize] != 0 {
            w.next_round();
            w.mark_goal_zone(rt);
            w.find_cut(rt);
            #[cfg(test)]
            w.check_cut(rt, state);
            let Some(m) = w.cut.iter().map(|&o| w.cost[o as usize]).min() else {
                // Unreachable: a finite h-max(G) > 0 has a justification
                // path from the state into the goal zone. Stop rather than
                // loop.
                debug_assert!(false, "lmcut found an empty cut");
                break;
            };
            debug_assert!(m > 0, "a cut operator of cost 0 lies in the goal zone");
            h = add_costs(h, m);
            for &o in &w.cut {
                w.cost[o as usize] -= m;
            }
            w.update_hmax(rt);
            #[cfg(test)]
            w.check_hmax(rt, state);
        }
        HValue::Finite(h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heuristics::testing::*;
    use crate::state::State;
    use crate::task::FactId;

    fn lmcut(t: &Task) -> HValue {
        let mut h = LmCut::new(t).expect("no conditional effects");
        h.evaluate(State::initial(t).as_ref(), true)
    }

    #[test]
    fn chain_and_fork_is_three() {
        // h-max: b = c = 1, d = 2; G's supporter is d.
        // Round 1: zone {G, d}; cut {o3} (edge b -> d), m = 1; d = 1,
        //   G = max(c, d) = 1.
        // Round 2: zone {G, c} or {G, d, b} depending on G's supporter; the
        //   cut is {o2} or {o1}, m = 1. Round 3 cuts the other one, m = 1.
        // h = 3 = the optimal cost (each operator is a landmark).
        assert_eq!(lmcut(&chain_and_fork()), HValue::Finite(3));
    }

    #[test]
    fn shared_prefix_is_five() {
        // h-max: p = 2, g1 = 2 (o3), g2 = g3 = 3.
        // Rounds cut {o5} (1) and {o4} (1): g2 = g3 = 2, G = 2. Then either
        //   {o2, o3} (1; g1 = 1 via o3) followed by {o1} (2), or
        //   {o1} (2; g1 = 1 via o2) followed by {o2, o3} (1).
        // Either way h = 1 + 1 + 1 + 2 = 5 = the optimal cost.
        assert_eq!(lmcut(&shared_prefix()), HValue::Finite(5));
    }

    #[test]
    fn an_unreachable_goal_is_a_dead_end() {
        assert_eq!(lmcut(&dead_end()), HValue::DeadEnd);
    }

    #[test]
    fn zero_cost_operators_extend_the_goal_zone() {
        // h-max: b = 0, g = 1, h = 1. Zone: G, h, and g (h's achiever o3
        // costs 0); g's achiever o2 costs 1, so b stays outside although it
        // costs 0. The forward search reaches b through o1 and cuts {o2}
        // (edge b -> g), m = 1; then every cost is 0.
        assert_eq!(lmcut(&zero_cost()), HValue::Finite(1));
    }

    #[test]
    fn operators_without_preconditions_hang_off_the_always_true_fact() {
        // h-max: b = 2, c = 1, g = 3 (supporter b).
        // Round 1: zone {G, g}, cut {o3}, m = 1; g = 2.
        // Round 2: zone {G, g, b}, cut {o1} (edge from the always-true
        //   fact), m = 2; b = 0, o3's supporter becomes c, g = 1.
        // Round 3: zone {G, g, c}, cut {o2}, m = 1. h = 1 + 2 + 1 = 4.
        assert_eq!(lmcut(&no_preconditions()), HValue::Finite(4));
    }

    #[test]
    fn conditional_effects_are_unsupported() {
        assert_eq!(
            LmCut::new(&conditional(&[3])).err(),
            Some(HeuristicError::Unsupported {
                heuristic: "lmcut",
                feature: "conditional effects"
            })
        );
    }

    #[test]
    fn goal_states_and_empty_goals_are_zero_and_rounds_reset() {
        let t = shared_prefix();
        let mut h = LmCut::new(&t).expect("STRIPS");
        let goal = State::from_facts(5, &[FactId(2), FactId(3), FactId(4)]);
        assert_eq!(h.evaluate(goal.as_ref(), false), HValue::Finite(0));
        // {p}: each goal needs its own cost-1 operator: 3.
        let p = State::from_facts(5, &[FactId(1)]);
        assert_eq!(h.evaluate(p.as_ref(), false), HValue::Finite(3));
        assert_eq!(
            h.evaluate(State::initial(&t).as_ref(), false),
            HValue::Finite(5)
        );
        let empty = task(1, vec![], &[], &[]);
        assert_eq!(lmcut(&empty), HValue::Finite(0));
    }

    /// Facts a, p, q, r, g (numbered by `ids`), init {a}, goal {g};
    /// o1: a -> p (1), o2: r -> q (0), o3: {p, q} -> g (0), o4: a -> r (1).
    fn tie(ids: [u32; 5]) -> Task {
        let [a, p, q, r, g] = ids;
        task(
            5,
            vec![
                op("o1", &[a], &[p], &[], 1),
                op("o2", &[r], &[q], &[], 0),
                op("o3", &[p, q], &[g], &[], 0),
                op("o4", &[a], &[r], &[], 1),
            ],
            &[a],
            &[g],
        )
    }

    #[test]
    fn zero_cost_achievers_take_a_border_supporter_on_ties() {
        // h-max: p = 1, r = 1, q = 0 + 1 = 1, g = 1: o3's preconditions tie.
        // p's only achiever o1 costs 1 (p is on the border of the goal
        // zone), q's achiever o2 costs 0: whichever settled last, o3 gets p,
        // the zone is {G, g, p} and the first cut is {o1}. Then o3's
        // supporter becomes q, the zone {G, g, q, r}, the cut {o4}: h = 2.
        for ids in [[0, 1, 2, 3, 4], [0, 2, 1, 3, 4], [4, 3, 2, 1, 0]] {
            let t = tie(ids);
            let mut h = LmCut::new(&t).expect("STRIPS");
            let init = State::initial(&t);
            let (rt, w) = (&h.rt, &mut h.w);
            w.hmax(rt, init.as_ref());
            w.next_round();
            w.mark_goal_zone(rt);
            let (p, q, r) = (ids[1], ids[2], ids[3]);
            assert_eq!(w.sups.of[2], p, "numbering {ids:?}");
            assert_eq!(w.mark[p as usize], w.zone);
            assert_ne!(w.mark[q as usize], w.zone);
            assert_ne!(w.mark[r as usize], w.zone);
            w.find_cut(rt);
            assert_eq!(w.cut, [0]);
            assert_eq!(h.evaluate(init.as_ref(), false), HValue::Finite(2));
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]

        /// Random tiny tasks: every round's incremental h-max is checked
        /// against a fixpoint (see `check_hmax`), and LM-cut lies between
        /// h-max and the cost of all operators together (which bounds h+
        /// when the goal is relaxed-reachable).
        #[test]
        fn incremental_hmax_stays_exact(
            ops in proptest::collection::vec((0u8..32, 0u8..32, 0u64..=3), 1..=7),
            init in 0u8..32,
            goal in 0u8..32,
        ) {
            let bits = |m: u8| -> Vec<u32> { (0..5).filter(|i| m >> i & 1 == 1).collect() };
            let operators = ops
                .iter()
                .enumerate()
                .map(|(i, &(pre, add, c))| op(&format!("o{i}"), &bits(pre), &bits(add), &[], c))
                .collect();
            let t = task(5, operators, &bits(init), &bits(goal));
            let mut lm = LmCut::new(&t).expect("STRIPS");
            let buckets = matches!(lm.w.queue, Queue::Buckets { .. });
            proptest::prop_assert!(buckets);
            // The same with the radix heap, which must leave ties in the
            // same order.
            let mut radix = LmCut::new(&t).expect("STRIPS");
            radix.w.queue = Queue::Radix(RadixHeap::new(radix.rt.num_facts()));
            let mut hmax = crate::heuristics::HMax::new(&t);
            let total: Cost = t.operators().iter().map(|o| o.cost).sum();
            for m in 0u8..32 {
                let s = State::from_facts(5, &bits(m).into_iter().map(FactId).collect::<Vec<_>>());
                let (l, h) = (lm.evaluate(s.as_ref(), false), hmax.evaluate(s.as_ref(), false));
                proptest::prop_assert_eq!(l, radix.evaluate(s.as_ref(), false));
                proptest::prop_assert_eq!(&lm.w.sups.of, &radix.w.sups.of);
                proptest::prop_assert_eq!(l.is_dead_end(), h.is_dead_end());
                if let (HValue::Finite(l), HValue::Finite(h)) = (l, h) {
                    proptest::prop_assert!(h <= l && l <= total, "h-max {} lmcut {} total {}", h, l, total);
                }
            }
        }
    }

    #[test]
    fn a_cut_with_two_operators_counts_the_cheaper() {
        // Facts a=0 g=1; x: a -> g (3), y: a -> g (5). One cut {x, y}: 3.
        let t = task(
            2,
            vec![op("x", &[0], &[1], &[], 3), op("y", &[0], &[1], &[], 5)],
            &[0],
            &[1],
        );
        assert_eq!(lmcut(&t), HValue::Finite(3));
    }
}
