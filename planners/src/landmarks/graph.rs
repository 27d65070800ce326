//! The landmark graph: landmarks (a prop, or a disjunction of props that
//! some state on every plan makes true) and orderings between them.
//!
//! Ordering types, strongest first, as in Fast Downward: *greedy
//! necessary* (`a ->gn b`: `a` holds right before `b` is first achieved),
//! *natural* (`a` is achieved before `b` on every plan) and *reasonable*
//! (achieving `b` before `a` means achieving `b` again later). Between two
//! landmarks there is at most one ordering; adding a stronger one replaces
//! a weaker one.
//!
//! While a factory builds the graph, nodes may be removed (a disjunctive
//! landmark replaced by a simple one); [`LandmarkGraph::compact`] then
//! renumbers the remaining nodes densely, in creation order.

use std::collections::BTreeMap;

use rustc_hash::FxHashMap;

use super::fdr::Prop;
use crate::task::OpId;

/// An ordering between two landmarks (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Ordering {
    /// Reasonable (Hoffmann, Porteous and Sebastia 2004): achieving the
    /// second first would have to undo it to achieve the first.
    Reasonable = 1,
    /// Natural: the first is true at some point before the second in
    /// every plan.
    Natural = 2,
    /// Greedy-necessary: the first is true right before the second first
    /// becomes true, in every plan.
    GreedyNecessary = 3,
}

/// One landmark.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Landmark {
    /// Its props, sorted; more than one for a disjunctive landmark.
    pub props: Vec<Prop>,
    /// Whether one of several props suffices (a disjunctive landmark).
    pub disjunctive: bool,
    /// Whether it is a goal fact.
    pub in_goal: bool,
    /// Operators with an effect on one of its props.
    pub possible_achievers: Vec<OpId>,
    /// The possible achievers that may achieve it first: applicable, in the
    /// relaxation, without it.
    pub first_achievers: Vec<OpId>,
}

/// See the module documentation.
#[derive(Clone, Debug, Default)]
pub struct LandmarkGraph {
    nodes: Vec<Option<Landmark>>,
    children: Vec<BTreeMap<usize, Ordering>>,
    parents: Vec<BTreeMap<usize, Ordering>>,
    simple: FxHashMap<Prop, usize>,
    disjunctive: FxHashMap<Prop, usize>,
}

impl LandmarkGraph {
    /// An empty graph.
    pub(crate) fn new() -> LandmarkGraph {
        LandmarkGraph::default()
    }

    /// Adds a landmark over `props` (sorted, deduplicated by the caller);
    /// none of them may be in another landmark of the same kind.
    pub(crate) fn add(&mut self, props: Vec<Prop>, in_goal: bool) -> usize {
        let id = self.nodes.len();
        let disjunctive = props.len() > 1;
        for &p in &props {
            if disjunctive {
                self.disjunctive.insert(p, id);
            } else {
                self.simple.insert(p, id);
            }
        }
        self.nodes.push(Some(Landmark {
            props,
            disjunctive,
            in_goal,
            possible_achievers: Vec::new(),
            first_achievers: Vec::new(),
        }));
        self.children.push(BTreeMap::new());
        self.parents.push(BTreeMap::new());
        id
    }

    /// Removes node `id` and its orderings.
    pub(crate) fn remove(&mut self, id: usize) {
        if let Some(lm) = self.nodes[id].take() {
            for p in &lm.props {
                if lm.disjunctive {
                    self.disjunctive.remove(p);
                } else {
                    self.simple.remove(p);
                }
            }
        }
        for (c, _) in std::mem::take(&mut self.children[id]) {
            self.parents[c].remove(&id);
        }
        for (p, _) in std::mem::take(&mut self.parents[id]) {
            self.children[p].remove(&id);
        }
    }

    pub(crate) fn simple(&self, p: Prop) -> Option<usize> {
        self.simple.get(&p).copied()
    }

    /// The disjunctive landmark containing `p`.
    pub(crate) fn disjunctive_with(&self, p: Prop) -> Option<usize> {
        self.disjunctive.get(&p).copied()
    }

    /// Adds `from -> to` of type `t`, replacing a weaker ordering between
    /// them; a stronger or equal one stays.
    pub(crate) fn add_ordering(&mut self, from: usize, to: usize, t: Ordering) {
        if from == to {
            return;
        }
        match self.children[from].get(&to) {
            Some(&old) if old >= t => {}
            _ => {
                self.children[from].insert(to, t);
                self.parents[to].insert(from, t);
            }
        }
    }

    /// Whether node `id` exists (was not removed).
    pub(crate) fn exists(&self, id: usize) -> bool {
        self.nodes.get(id).is_some_and(|n| n.is_some())
    }

    /// The landmark of node `id`.
    ///
    /// # Panics
    /// If the node was removed (a factory bug).
    pub fn landmark(&self, id: usize) -> &Landmark {
        self.nodes[id].as_ref().expect("landmark node exists")
    }

    pub(crate) fn landmark_mut(&mut self, id: usize) -> &mut Landmark {
        self.nodes[id].as_mut().expect("landmark node exists")
    }

    /// Node ids in creation order (removed ones skipped).
    pub fn ids(&self) -> Vec<usize> {
        (0..self.nodes.len()).filter(|&i| self.exists(i)).collect()
    }

    /// The landmarks ordered after landmark `id`, with the ordering type.
    pub fn children(&self, id: usize) -> &BTreeMap<usize, Ordering> {
        &self.children[id]
    }

    /// The landmarks ordered before landmark `id`, with the ordering type.
    pub fn parents(&self, id: usize) -> &BTreeMap<usize, Ordering> {
        &self.parents[id]
    }

    /// Renumbers the nodes densely in creation order.
    pub(crate) fn compact(&mut self) {
        let mut new_id = vec![usize::MAX; self.nodes.len()];
        let mut next = 0;
        for (i, n) in self.nodes.iter().enumerate() {
            if n.is_some() {
                new_id[i] = next;
                next += 1;
            }
        }
        let remap = |m: &BTreeMap<usize, Ordering>| -> BTreeMap<usize, Ordering> {
            m.iter().map(|(&k, &t)| (new_id[k], t)).collect()
        };
        let mut g = LandmarkGraph::new();
        for i in 0..self.nodes.len() {
            if let Some(lm) = self.nodes[i].take() {
                let id = g.add(lm.props.clone(), lm.in_goal);
                *g.landmark_mut(id) = lm;
                g.children[id] = remap(&self.children[i]);
                g.parents[id] = remap(&self.parents[i]);
            }
        }
        *self = g;
    }

    /// The number of nodes (after compaction, ids are
    /// `0..len()`).
    pub fn len(&self) -> usize {
        self.nodes.iter().filter(|n| n.is_some()).count()
    }

    /// Whether the graph has no landmark.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The number of disjunctive landmarks.
    pub fn num_disjunctive(&self) -> usize {
        self.nodes
            .iter()
            .flatten()
            .filter(|n| n.disjunctive)
            .count()
    }

    /// The number of orderings, of all types.
    pub fn num_orderings(&self) -> usize {
        self.children.iter().map(|c| c.len()).sum()
    }

    /// The number of orderings of type `t`.
    pub fn num_orderings_of(&self, t: Ordering) -> usize {
        self.children
            .iter()
            .map(|c| c.values().filter(|&&x| x == t).count())
            .sum()
    }

    /// Whether the natural (or stronger) orderings contain a cycle; then
    /// the task is unsolvable.
    pub(crate) fn has_natural_cycle(&self) -> bool {
        // 0 = unvisited, 1 = on the stack, 2 = done.
        let mut state = vec![0u8; self.nodes.len()];
        for start in self.ids() {
            if state[start] != 0 {
                continue;
            }
            let mut stack: Vec<(usize, Vec<usize>)> = vec![(start, self.natural_children(start))];
            state[start] = 1;
            while let Some((node, rest)) = stack.last_mut() {
                match rest.pop() {
                    Some(c) => match state[c] {
                        1 => return true,
                        0 => {
                            state[c] = 1;
                            let cs = self.natural_children(c);
                            stack.push((c, cs));
                        }
                        _ => {}
                    },
                    None => {
                        state[*node] = 2;
                        stack.pop();
                    }
                }
            }
        }
        false
    }

    fn natural_children(&self, id: usize) -> Vec<usize> {
        self.children[id]
            .iter()
            .filter(|(_, &t)| t >= Ordering::Natural)
            .map(|(&c, _)| c)
            .collect()
    }
}
