//! The open list of the generic engines `eager(OPEN, ...)` and
//! `lazy(OPEN, ...)`: a tree of Fast Downward's open lists, built from a
//! [`OpenListKind`], with their evaluators computed from the heuristic
//! values and g of each entry.
//!
//! - `single(E)`: a [`BucketQueue`] keyed by `E`, FIFO among equal keys.
//! - `tiebreaking([E1, ...])`: keyed by the values compared
//!   lexicographically, FIFO among equal keys.
//! - `alt([L1, ...], boost=B)`: an entry goes into every sublist that
//!   takes it; removal takes from the non-empty sublist with the lowest
//!   priority counter (ties: the first) and increments it; on progress the
//!   `pref_only` `single` and `tiebreaking` sublists of the root get `B`
//!   subtracted (Fast Downward boosts only the root's direct sublists).
//! - `type_based([E1, ...])`: one bucket per distinct tuple of values, in
//!   order of creation; removal draws a bucket uniformly, then an entry of
//!   it uniformly, and swaps the last entry (and, when the bucket empties,
//!   the last bucket) into the hole, as Fast Downward does, with its
//!   random numbers ([`super::rng`]): lists with `random_seed=-1` share one
//!   generator seeded 2011 per search, the others have their own.
//!
//! Dead ends never reach the tree: the engines drop a state when one of
//! the open list's heuristics is infinite, which is what Fast Downward's
//! open lists decide when every heuristic is safe (as ours are).

use std::collections::{BTreeMap, HashMap, VecDeque};

use super::open_list::{BucketQueue, OpenList};
use super::rng::{Mt19937, FD_GLOBAL_SEED};
use crate::config::{Evaluator, HeuristicKind, OpenListKind, GLOBAL_SEED};
use crate::heuristics::HValue;
use crate::task::Cost;

/// An evaluator over the engine's heuristic values.
#[derive(Clone, Debug)]
enum Expr {
    /// The value of heuristic `i` of the evaluators.
    H(usize),
    G,
    Sum(Vec<Expr>),
    Weight(Box<Expr>, Cost),
}

impl Expr {
    fn new(e: &Evaluator, leaf: &dyn Fn(HeuristicKind) -> usize) -> Expr {
        match e {
            Evaluator::H(h) => Expr::H(leaf(*h)),
            Evaluator::G => Expr::G,
            Evaluator::Sum(terms) => Expr::Sum(terms.iter().map(|t| Expr::new(t, leaf)).collect()),
            Evaluator::Weight(inner, w) => Expr::Weight(Box::new(Expr::new(inner, leaf)), *w),
        }
    }

    /// The value, `None` when infinite.
    fn value(&self, g: Cost, values: &[HValue]) -> Option<Cost> {
        match self {
            Expr::H(i) => values[*i].finite(),
            Expr::G => Some(g),
            Expr::Sum(terms) => terms.iter().try_fold(0 as Cost, |acc, t| {
                Some(acc.saturating_add(t.value(g, values)?))
            }),
            Expr::Weight(inner, w) => inner.value(g, values).map(|v| v.saturating_mul(*w)),
        }
    }

    /// The value as a key component: infinite is the largest key.
    fn key(&self, g: Cost, values: &[HValue]) -> Cost {
        self.value(g, values).unwrap_or(Cost::MAX)
    }
}

#[derive(Clone, Debug)]
enum Node<T> {
    Single {
        eval: Expr,
        pref_only: bool,
        queue: BucketQueue<T>,
    },
    TieBreaking {
        evals: Vec<Expr>,
        pref_only: bool,
        queue: BTreeMap<Vec<Cost>, VecDeque<T>>,
    },
    Alt {
        subs: Vec<Node<T>>,
        priorities: Vec<i64>,
        boost: i64,
    },
    TypeBased {
        evals: Vec<Expr>,
        /// Index of the generator in [`OpenTree::rngs`].
        rng: usize,
        buckets: Vec<(Vec<Cost>, Vec<T>)>,
        index: HashMap<Vec<Cost>, usize>,
    },
}

/// See the module documentation.
#[derive(Clone, Debug)]
pub(super) struct OpenTree<T> {
    root: Node<T>,
    /// The generators: the global one first, then one per seeded list.
    rngs: Vec<Mt19937>,
}

impl<T: Copy> OpenTree<T> {
    /// The tree `kind` describes; `leaf` maps each heuristic to its index
    /// in the evaluators' values.
    pub(super) fn new(kind: &OpenListKind, leaf: &dyn Fn(HeuristicKind) -> usize) -> Self {
        let mut rngs = vec![Mt19937::new(FD_GLOBAL_SEED)];
        let root = Node::new(kind, leaf, &mut rngs);
        OpenTree { root, rngs }
    }

    /// Inserts `item`, reached with path cost `g` (and by a preferred
    /// operator iff `preferred`), whose heuristic values are `values`.
    pub(super) fn insert(&mut self, g: Cost, values: &[HValue], preferred: bool, item: T) {
        self.root.insert(g, values, preferred, item);
    }

    /// Removes the next entry.
    pub(super) fn pop(&mut self) -> Option<T> {
        if self.root.is_empty() {
            return None;
        }
        self.root.pop(&mut self.rngs)
    }

    /// Rewards progress: boosts the root's preferred-only sublists.
    pub(super) fn boost_preferred(&mut self) {
        if let Node::Alt {
            subs,
            priorities,
            boost,
        } = &mut self.root
        {
            for (sub, p) in subs.iter().zip(priorities) {
                if sub.only_preferred() {
                    *p -= *boost;
                }
            }
        }
    }

    pub(super) fn memory_bytes(&self) -> usize {
        self.root.memory_bytes()
    }
}

impl<T: Copy> Node<T> {
    fn new(
        kind: &OpenListKind,
        leaf: &dyn Fn(HeuristicKind) -> usize,
        rngs: &mut Vec<Mt19937>,
    ) -> Node<T> {
        let exprs = |es: &[Evaluator]| es.iter().map(|e| Expr::new(e, leaf)).collect();
        match kind {
            OpenListKind::Single { eval, pref_only } => Node::Single {
                eval: Expr::new(eval, leaf),
                pref_only: *pref_only,
                queue: BucketQueue::new(),
            },
            OpenListKind::TieBreaking {
                evals, pref_only, ..
            } => Node::TieBreaking {
                evals: exprs(evals),
                pref_only: *pref_only,
                queue: BTreeMap::new(),
            },
            OpenListKind::Alt { sublists, boost } => Node::Alt {
                subs: sublists.iter().map(|s| Node::new(s, leaf, rngs)).collect(),
                priorities: vec![0; sublists.len()],
                boost: *boost,
            },
            OpenListKind::TypeBased { evals, seed } => {
                let rng = if *seed == GLOBAL_SEED {
                    0
                } else {
                    // Seeds are checked to be below 2^31 when parsed.
                    rngs.push(Mt19937::new(*seed as u32));
                    rngs.len() - 1
                };
                Node::TypeBased {
                    evals: exprs(evals),
                    rng,
                    buckets: Vec::new(),
                    index: HashMap::new(),
                }
            }
        }
    }

    fn only_preferred(&self) -> bool {
        match self {
            Node::Single { pref_only, .. } | Node::TieBreaking { pref_only, .. } => *pref_only,
            Node::Alt { .. } | Node::TypeBased { .. } => false,
        }
    }

    fn insert(&mut self, g: Cost, values: &[HValue], preferred: bool, item: T) {
        if self.only_preferred() && !preferred {
            return;
        }
        match self {
            Node::Single { eval, queue, .. } => {
                if let Some(v) = eval.value(g, values) {
                    queue.push([v, 0], item);
                }
            }
            Node::TieBreaking { evals, queue, .. } => {
                let key = evals.iter().map(|e| e.key(g, values)).collect();
                queue.entry(key).or_default().push_back(item);
            }
            Node::Alt { subs, .. } => {
                for sub in subs {
                    sub.insert(g, values, preferred, item);
                }
            }
            Node::TypeBased {
                evals,
                buckets,
                index,
                ..
            } => {
                let key: Vec<Cost> = evals.iter().map(|e| e.key(g, values)).collect();
                match index.get(&key) {
                    Some(&b) => buckets[b].1.push(item),
                    None => {
                        index.insert(key.clone(), buckets.len());
                        buckets.push((key, vec![item]));
                    }
                }
            }
        }
    }

    fn is_empty(&self) -> bool {
        match self {
            Node::Single { queue, .. } => queue.is_empty(),
            Node::TieBreaking { queue, .. } => queue.is_empty(),
            Node::Alt { subs, .. } => subs.iter().all(|s| s.is_empty()),
            Node::TypeBased { buckets, .. } => buckets.is_empty(),
        }
    }

    fn pop(&mut self, rngs: &mut [Mt19937]) -> Option<T> {
        match self {
            Node::Single { queue, .. } => queue.pop().map(|(_, item)| item),
            Node::TieBreaking { queue, .. } => {
                let mut first = queue.first_entry()?;
                let item = first.get_mut().pop_front();
                if first.get().is_empty() {
                    first.remove();
                }
                item
            }
            Node::Alt {
                subs, priorities, ..
            } => {
                let mut best: Option<usize> = None;
                for (i, sub) in subs.iter().enumerate() {
                    if !sub.is_empty() && best.is_none_or(|b| priorities[i] < priorities[b]) {
                        best = Some(i);
                    }
                }
                let best = best?;
                priorities[best] += 1;
                subs[best].pop(rngs)
            }
            Node::TypeBased {
                rng,
                buckets,
                index,
                ..
            } => {
                let rng = &mut rngs[*rng];
                let b = rng.below(u32::try_from(buckets.len()).ok()?) as usize;
                let bucket = &mut buckets[b].1;
                let pos = rng.below(u32::try_from(bucket.len()).ok()?) as usize;
                let item = bucket.swap_remove(pos);
                if bucket.is_empty() {
                    let last_key = buckets.last()?.0.clone();
                    index.insert(last_key, b);
                    index.remove(&buckets[b].0);
                    buckets.swap_remove(b);
                }
                Some(item)
            }
        }
    }

    fn memory_bytes(&self) -> usize {
        let t = std::mem::size_of::<T>();
        match self {
            Node::Single { queue, .. } => queue.memory_bytes(),
            Node::TieBreaking { queue, evals, .. } => queue
                .values()
                .map(|b| b.capacity() * t + 48 + 8 * evals.len())
                .sum(),
            Node::Alt { subs, .. } => subs.iter().map(|s| s.memory_bytes()).sum(),
            Node::TypeBased { buckets, evals, .. } => buckets
                .iter()
                .map(|(_, b)| b.capacity() * t + 96 + 16 * evals.len())
                .sum(),
        }
    }
}

/// The open list of a search: the fixed alternation list of the named
/// engines (`lazy_greedy`, `astar`, ...), or a tree for `eager` and `lazy`.
#[derive(Clone, Debug)]
pub(super) enum Frontier<T> {
    Fixed(OpenList<T>),
    Tree(OpenTree<T>),
}

impl<T: Copy> Frontier<T> {
    #[inline]
    pub(super) fn insert(&mut self, g: Cost, values: &[HValue], preferred: bool, item: T) {
        match self {
            Frontier::Fixed(o) => o.insert(g, values, preferred, item),
            Frontier::Tree(o) => o.insert(g, values, preferred, item),
        }
    }

    #[inline]
    pub(super) fn pop(&mut self) -> Option<T> {
        match self {
            Frontier::Fixed(o) => o.pop(),
            Frontier::Tree(o) => o.pop(),
        }
    }

    pub(super) fn boost_preferred(&mut self) {
        match self {
            Frontier::Fixed(o) => o.boost_preferred(),
            Frontier::Tree(o) => o.boost_preferred(),
        }
    }

    pub(super) fn memory_bytes(&self) -> usize {
        match self {
            Frontier::Fixed(o) => o.memory_bytes(),
            Frontier::Tree(o) => o.memory_bytes(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::SearchConfig;

    fn tree(open: &str) -> OpenTree<u32> {
        let c = SearchConfig::parse(&format!("lazy({open})")).expect("parses");
        let hs = c.heuristics.clone();
        let leaf = move |h: HeuristicKind| hs.iter().position(|&x| x == h).expect("leaf");
        OpenTree::new(c.open.as_ref().expect("generic"), &leaf)
    }

    fn h(v: Cost) -> HValue {
        HValue::Finite(v)
    }

    #[test]
    fn single_and_tiebreaking_order_by_their_evaluators() {
        // sum([g(), weight(ff(), 2)]): g + 2 h.
        let mut t = tree("single(sum([g(), weight(ff(), 2)]))");
        t.insert(5, &[h(1)], false, 1); // 7
        t.insert(0, &[h(3)], false, 2); // 6
        t.insert(1, &[h(3)], false, 3); // 7
        assert_eq!(
            [t.pop(), t.pop(), t.pop(), t.pop()],
            [Some(2), Some(1), Some(3), None]
        );
        let mut t = tree("tiebreaking([sum([g(), ff()]), ff(), g()])");
        t.insert(2, &[h(2)], false, 1); // (4, 2, 2)
        t.insert(3, &[h(1)], false, 2); // (4, 1, 3)
        t.insert(1, &[h(4)], false, 3); // (5, 4, 1)
        t.insert(3, &[h(1)], false, 4); // (4, 1, 3), after 2
        let order: Vec<u32> = std::iter::from_fn(|| t.pop()).collect();
        assert_eq!(order, [2, 4, 1, 3]);
    }

    #[test]
    fn alternation_boosts_only_preferred_sublists_of_the_root() {
        let mut t = tree("alt([single(ff()), single(ff(), pref_only=true)], boost=2)");
        for (item, pref) in [(1, false), (2, false), (3, true), (4, true)] {
            t.insert(0, &[h(5)], pref, item);
        }
        assert_eq!(t.pop(), Some(1));
        assert_eq!(t.pop(), Some(3));
        t.boost_preferred();
        // Priorities (1, -1): the preferred sublist serves twice, but it
        // holds only 4; then the regular one.
        assert_eq!(t.pop(), Some(4));
        assert_eq!(t.pop(), Some(2));
        assert_eq!(t.pop(), Some(3));
        assert_eq!(t.pop(), Some(4));
        assert_eq!(t.pop(), None);
    }

    #[test]
    fn type_based_draws_buckets_then_entries_with_fast_downwards_numbers() {
        let mut t = tree("type_based([ff(), g()], random_seed=7)");
        // Types (h, g): (1, 0) holds 10, 11, 12; (2, 1) holds 20; (1, 1)
        // holds 30.
        for (item, hv, g) in [(10, 1, 0), (20, 2, 1), (11, 1, 0), (30, 1, 1), (12, 1, 0)] {
            t.insert(g, &[h(hv)], false, item);
        }
        // Replay the draws: bucket index, then position, with swap-remove
        // of entries and of emptied buckets.
        let mut rng = Mt19937::new(7);
        let mut buckets: Vec<Vec<u32>> = vec![vec![10, 11, 12], vec![20], vec![30]];
        let mut expected = Vec::new();
        while !buckets.is_empty() {
            let b = rng.below(buckets.len() as u32) as usize;
            let p = rng.below(buckets[b].len() as u32) as usize;
            expected.push(buckets[b].swap_remove(p));
            if buckets[b].is_empty() {
                buckets.swap_remove(b);
            }
        }
        let got: Vec<u32> = std::iter::from_fn(|| t.pop()).collect();
        assert_eq!(got, expected);
        let mut sorted = got.clone();
        sorted.sort();
        assert_eq!(sorted, [10, 11, 12, 20, 30]);
        // An entry inserted after a bucket emptied lands in a new bucket.
        t.insert(0, &[h(9)], false, 99);
        assert_eq!(t.pop(), Some(99));
    }

    #[test]
    fn seeds_select_generators() {
        let t = tree("alt([type_based([ff()]), type_based([g()], random_seed=3), type_based([ff()], random_seed=-1)])");
        assert_eq!(t.rngs.len(), 2, "the global generator and seed 3's");
    }
}
