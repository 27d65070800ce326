//! Open lists: the frontier of best-first search, ordered as Fast Downward
//! orders it so that expansion counts are comparable.
//!
//! - [`BucketQueue`]: entries keyed by a pair of integers, popped by
//!   smallest key (lexicographically) and FIFO among equal keys. It covers
//!   Fast Downward's `single(e)` (key `(e, 0)`) and `tiebreaking([e1, e2])`
//!   (key `(e1, e2)`) open lists. Buckets are FIFO deques in an ordered map
//!   from key to bucket: search problems have few distinct keys (a few
//!   hundred f/h values), so the map is small and every operation costs a
//!   short tree walk plus a deque push or pop, independent of the number of
//!   entries; entries themselves cost only their own size (4 bytes for an
//!   eager search's state id), unlike a binary heap of `(key, counter,
//!   entry)` triples.
//! - [`OpenList`]: Fast Downward's alternation open list (Röger & Helmert
//!   2010, "The More, the Merrier"; boosting as in Richter & Helmert 2009,
//!   "Preferred Operators and Deferred Evaluation in Satisficing Planning"):
//!   one sub-queue per evaluator, plus, when preferred operators are used, a
//!   sub-queue per evaluator that only takes entries reached by a preferred
//!   operator. An entry goes into every sub-queue that accepts it; popping
//!   takes from the non-empty sub-queue with the lowest priority counter
//!   (ties: the first), then increments that counter; boosting subtracts the
//!   boost amount from the counters of the preferred-only sub-queues, which
//!   then win the next `boost` pops. With one sub-queue this is just that
//!   queue.
//!
//! Entries are not unique: a state may sit in several sub-queues, or twice
//! in one after a cheaper path was found. The search skips stale entries
//! (closed states) when it pops them, as Fast Downward does.

use std::collections::{BTreeMap, VecDeque};

use crate::heuristics::HValue;
use crate::task::Cost;

/// A queue key, compared lexicographically.
pub(super) type Key = [Cost; 2];

/// Entries keyed by [`Key`], popped by smallest key, FIFO among equal keys.
///
/// Buckets live in a vector and an ordered map gives each key's bucket.
/// Two caches make the common cases O(1) without touching the map: the
/// bucket of the last key pushed (an expansion inserts its successors
/// under few distinct keys, lazy search under one) and the bucket of the
/// smallest key (popped until it is empty).
#[derive(Clone, Debug)]
pub(super) struct BucketQueue<T> {
    index: BTreeMap<Key, u32>,
    buckets: Vec<VecDeque<T>>,
    /// Indices of empty buckets, for reuse.
    free: Vec<u32>,
    last_push: Option<(Key, u32)>,
    /// The smallest key and its bucket, when known.
    min: Option<(Key, u32)>,
    len: usize,
}

impl<T> Default for BucketQueue<T> {
    fn default() -> Self {
        BucketQueue {
            index: BTreeMap::new(),
            buckets: Vec::new(),
            free: Vec::new(),
            last_push: None,
            min: None,
            len: 0,
        }
    }
}

impl<T> BucketQueue<T> {
    pub(super) fn new() -> BucketQueue<T> {
        BucketQueue::default()
    }

    #[cfg(test)]
    pub(super) fn len(&self) -> usize {
        self.len
    }

    pub(super) fn is_empty(&self) -> bool {
        self.len == 0
    }

    #[inline]
    pub(super) fn push(&mut self, key: Key, item: T) {
        let b = match self.last_push {
            Some((k, b)) if k == key => b,
            _ => self.bucket_for(key),
        };
        self.buckets[b as usize].push_back(item);
        self.len += 1;
    }

    fn bucket_for(&mut self, key: Key) -> u32 {
        let b = match self.index.get(&key) {
            Some(&b) => b,
            None => {
                let b = match self.free.pop() {
                    Some(b) => b,
                    None => {
                        self.buckets.push(VecDeque::new());
                        (self.buckets.len() - 1) as u32
                    }
                };
                self.index.insert(key, b);
                if self.min.is_some_and(|(m, _)| key < m) {
                    self.min = Some((key, b));
                }
                b
            }
        };
        self.last_push = Some((key, b));
        b
    }

    /// Removes the oldest entry of the smallest key.
    pub(super) fn pop(&mut self) -> Option<(Key, T)> {
        let (key, b) = match self.min {
            Some(m) => m,
            None => {
                let (&k, &b) = self.index.iter().next()?;
                self.min = Some((k, b));
                (k, b)
            }
        };
        let bucket = &mut self.buckets[b as usize];
        // A bucket in the index is never empty, so `item` is `Some`.
        let item = bucket.pop_front()?;
        self.len -= 1;
        if bucket.is_empty() {
            self.index.remove(&key);
            self.free.push(b);
            self.min = None;
            if self.last_push.is_some_and(|(k, _)| k == key) {
                self.last_push = None;
            }
        }
        Some((key, item))
    }

    /// The smallest key present.
    #[cfg(test)]
    pub(super) fn min_key(&self) -> Option<Key> {
        match self.min {
            Some((k, _)) => Some(k),
            None => self.index.keys().next().copied(),
        }
    }

    /// Approximate bytes held (entries and per-bucket overhead).
    pub(super) fn memory_bytes(&self) -> usize {
        let per_bucket = std::mem::size_of::<Key>() + std::mem::size_of::<VecDeque<T>>() + 24;
        self.buckets
            .iter()
            .map(|b| b.capacity() * std::mem::size_of::<T>() + per_bucket)
            .sum()
    }
}

/// How a sub-queue turns evaluator values into a key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum KeyKind {
    /// `tiebreaking([sum([g(), h]), h])`: A*.
    FThenH,
    /// `single(h)`: greedy search.
    H,
    /// `single(sum([g(), weight(h, w)]))`: weighted A*.
    WeightedF(Cost),
}

impl KeyKind {
    /// The key for an entry with path cost `g` and heuristic value `h`, or
    /// `None` when `h` is infinite (the sub-queue does not take dead ends).
    pub(crate) fn key(self, g: Cost, h: HValue) -> Option<Key> {
        let h = h.finite()?;
        Some(match self {
            KeyKind::FThenH => [g.saturating_add(h), h],
            KeyKind::H => [h, 0],
            KeyKind::WeightedF(w) => [g.saturating_add(w.saturating_mul(h)), 0],
        })
    }
}

#[derive(Clone, Debug)]
struct SubQueue<T> {
    queue: BucketQueue<T>,
    kind: KeyKind,
    /// Index of the evaluator value this queue reads.
    evaluator: usize,
    preferred_only: bool,
    priority: i64,
}

/// The alternation open list (see the module documentation).
#[derive(Clone, Debug)]
pub(super) struct OpenList<T> {
    subs: Vec<SubQueue<T>>,
    boost: i64,
}

impl<T: Copy> OpenList<T> {
    /// An open list with one sub-queue per evaluator index in `evaluators`
    /// (keyed by `kind`), followed, if `with_preferred`, by a
    /// preferred-only sub-queue per evaluator, in Fast Downward's order:
    /// `[e1, e1 preferred, e2, e2 preferred, ...]`.
    pub(super) fn new(
        kind: KeyKind,
        evaluators: &[usize],
        with_preferred: bool,
        boost: i64,
    ) -> Self {
        let mut subs = Vec::new();
        for &e in evaluators {
            let mut push = |preferred_only| {
                subs.push(SubQueue {
                    queue: BucketQueue::new(),
                    kind,
                    evaluator: e,
                    preferred_only,
                    priority: 0,
                })
            };
            push(false);
            if with_preferred {
                push(true);
            }
        }
        OpenList { subs, boost }
    }

    /// Inserts `item`, reached with path cost `g`, whose evaluator values
    /// are `values` (indexed by the evaluator indices given to
    /// [`OpenList::new`]) and which was reached by a preferred operator iff
    /// `preferred`. Sub-queues whose evaluator is infinite skip it.
    pub(super) fn insert(&mut self, g: Cost, values: &[HValue], preferred: bool, item: T) {
        for sub in &mut self.subs {
            if sub.preferred_only && !preferred {
                continue;
            }
            if let Some(key) = sub.kind.key(g, values[sub.evaluator]) {
                sub.queue.push(key, item);
            }
        }
    }

    /// Removes the next entry (see the module documentation for the
    /// alternation rule).
    pub(super) fn pop(&mut self) -> Option<T> {
        let mut best: Option<usize> = None;
        for (i, sub) in self.subs.iter().enumerate() {
            if sub.queue.is_empty() {
                continue;
            }
            if best.is_none_or(|b| sub.priority < self.subs[b].priority) {
                best = Some(i);
            }
        }
        let sub = &mut self.subs[best?];
        sub.priority += 1;
        sub.queue.pop().map(|(_, item)| item)
    }

    /// Rewards progress: the preferred-only sub-queues get `boost` pops
    /// ahead of the others.
    pub(super) fn boost_preferred(&mut self) {
        if self.boost == 0 {
            return;
        }
        for sub in &mut self.subs {
            if sub.preferred_only {
                sub.priority -= self.boost;
            }
        }
    }

    #[cfg(test)]
    pub(super) fn is_empty(&self) -> bool {
        self.subs.iter().all(|s| s.queue.is_empty())
    }

    /// Total entries over all sub-queues.
    #[cfg(test)]
    pub(super) fn len(&self) -> usize {
        self.subs.iter().map(|s| s.queue.len()).sum()
    }

    pub(super) fn memory_bytes(&self) -> usize {
        self.subs.iter().map(|s| s.queue.memory_bytes()).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bucket_queue_pops_smallest_key_then_fifo() {
        let mut q = BucketQueue::new();
        q.push([3, 1], 'a');
        q.push([2, 5], 'b');
        q.push([2, 4], 'c');
        q.push([2, 4], 'd');
        q.push([3, 0], 'e');
        assert_eq!(q.len(), 5);
        assert_eq!(q.min_key(), Some([2, 4]));
        let order: Vec<char> = std::iter::from_fn(|| q.pop().map(|(_, x)| x)).collect();
        assert_eq!(order, ['c', 'd', 'b', 'e', 'a']);
        assert!(q.is_empty());
        assert_eq!(q.pop(), None);
    }

    #[test]
    fn bucket_queue_caches_stay_right_when_keys_come_and_go() {
        let mut q = BucketQueue::new();
        q.push([5, 0], 1);
        q.push([5, 0], 2);
        assert_eq!(q.pop(), Some(([5, 0], 1)));
        // A smaller key arrives while the min bucket is cached.
        q.push([3, 0], 3);
        q.push([5, 0], 4);
        assert_eq!(q.min_key(), Some([3, 0]));
        assert_eq!(q.pop(), Some(([3, 0], 3)));
        // The emptied bucket is reused for a new key.
        q.push([4, 0], 5);
        q.push([4, 0], 6);
        let order: Vec<(Key, i32)> = std::iter::from_fn(|| q.pop()).collect();
        assert_eq!(order, [([4, 0], 5), ([4, 0], 6), ([5, 0], 2), ([5, 0], 4)]);
        assert!(q.is_empty() && q.min_key().is_none());
        q.push([1, 1], 7);
        assert_eq!(q.pop(), Some(([1, 1], 7)));
    }

    #[test]
    fn astar_key_breaks_ties_on_h() {
        let k = |g, h| KeyKind::FThenH.key(g, HValue::Finite(h)).unwrap();
        assert!(k(3, 2) < k(4, 2));
        assert!(k(4, 1) < k(3, 2), "equal f = 5: lower h first");
        assert_eq!(KeyKind::FThenH.key(0, HValue::DeadEnd), None);
        assert_eq!(
            KeyKind::WeightedF(3).key(2, HValue::Finite(4)),
            Some([14, 0])
        );
        assert_eq!(KeyKind::H.key(9, HValue::Finite(4)), Some([4, 0]));
    }

    #[test]
    fn alternation_takes_turns_and_boost_favours_preferred() {
        let h = |v| HValue::Finite(v);
        let mut o = OpenList::new(KeyKind::H, &[0], true, 2);
        // Regular queue: 1..=4 (h = 5); preferred-only queue: 3, 4.
        o.insert(0, &[h(5)], false, 1);
        o.insert(0, &[h(5)], false, 2);
        o.insert(0, &[h(5)], true, 3);
        o.insert(0, &[h(5)], true, 4);
        assert_eq!(o.len(), 6);
        // Priorities (0, 0): the regular queue first, then alternate.
        assert_eq!(o.pop(), Some(1));
        assert_eq!(o.pop(), Some(3));
        // Priorities (1, 1); boost: (1, -1), so two preferred pops.
        o.boost_preferred();
        assert_eq!(o.pop(), Some(4));
        // The preferred queue is empty now, so the regular one serves.
        assert_eq!(o.pop(), Some(2));
        assert_eq!(o.pop(), Some(3));
        assert_eq!(o.pop(), Some(4));
        assert_eq!(o.pop(), None);
    }

    #[test]
    fn dead_ends_are_not_inserted() {
        let mut o = OpenList::new(KeyKind::H, &[0, 1], false, 0);
        o.insert(0, &[HValue::DeadEnd, HValue::Finite(1)], false, 7);
        assert_eq!(o.len(), 1);
        assert_eq!(o.pop(), Some(7));
        assert!(o.is_empty());
    }
}
