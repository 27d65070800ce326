//! `lm_rhw()`: the landmarks of Richter, Helmert and Westphal (AAAI 2008,
//! "Landmarks Revisited"), Fast Downward's `LandmarkFactoryRpgSasp`.
//!
//! Backchaining from the goal facts (each a landmark): for every landmark
//! `L` not true initially, the relaxed exploration without `L` (no
//! operator that adds `L` unconditionally, no effect on `L`) gives the
//! props reachable before `L`, and with it the operators that may achieve
//! `L` first. Then:
//! 1. the props every such operator needs (its precondition, the other
//!    value of a binary variable it sets without testing, the conditions
//!    shared by its effects on `L`) are landmarks, greedy-necessarily
//!    ordered before `L`;
//! 2. a value of `L`'s variable that every path of the domain transition
//!    graph from the initial value to `L` passes through (over values
//!    reachable without `L`) is a landmark, naturally ordered before `L`;
//! 3. sets of 2 to 4 props of one predicate, one from each first
//!    achiever's needed props, none true initially, are disjunctive
//!    landmarks, greedy-necessarily ordered before `L`;
//! 4. at the end, `L` is naturally ordered before every simple landmark
//!    that is unreachable without `L` and no operator achieves together
//!    with `L`.
//!
//! A simple landmark replaces a disjunctive one containing its prop (the
//! disjunctive one's predecessors become natural predecessors of it); a
//! disjunctive candidate overlapping an existing landmark is not added.
//! Finally each landmark gets its possible achievers (operators with an
//! effect on it) and first achievers (those that may achieve it first).
//!
//! Differences from Fast Downward: props come from our finite-domain view
//! ([`super::fdr`]), which follows the translator's variables but may
//! differ where it adds `<none of those>` values; the order in which
//! candidate landmarks are found follows our operator and fact order,
//! where Fast Downward iterates hash sets, so landmark ids (not the sets)
//! can differ; the "effect always happens" test for conditional effects
//! is not done. No conjunctive landmarks, as in Fast Downward's `lm_rhw`.

use std::collections::{BTreeMap, BTreeSet, VecDeque};

use rustc_hash::FxHashMap;

use super::fdr::{Fdr, Prop};
use super::graph::{LandmarkGraph, Ordering};
use crate::task::{OpId, Task};

/// Most props of a disjunctive landmark, plus one (Fast Downward's limit).
const MAX_DISJUNCTION: usize = 5;

/// Builds the RHW landmark graph of `task` (see the module documentation).
pub(crate) fn lm_rhw(task: &Task, fdr: &Fdr) -> LandmarkGraph {
    let mut b = Builder {
        fdr,
        graph: LandmarkGraph::new(),
        open: VecDeque::new(),
        forward: FxHashMap::default(),
        dtg: dtg_successors(fdr),
        mark: vec![0; fdr.ops.len()],
        stamp: 0,
    };
    for &g in task.goal() {
        let p = fdr.fact_prop[g.index()];
        if b.graph.simple(p).is_none() {
            let id = b.graph.add(vec![p], true);
            b.open.push_back(id);
        }
    }
    while let Some(node) = b.open.pop_front() {
        if !b.graph.exists(node) {
            continue;
        }
        let props = b.graph.landmark(node).props.clone();
        if props.iter().any(|&p| fdr.is_init(p)) {
            continue;
        }
        let reached = fdr.reachable_without(&props);
        for p in b.shared_preconditions(&props, &reached) {
            b.add_simple(p, node, Ordering::GreedyNecessary);
        }
        b.lookahead(node, &props, &reached);
        if !b.graph.exists(node) {
            continue;
        }
        for set in b.disjunctive_preconditions(&props, &reached) {
            if set.len() < MAX_DISJUNCTION && !set.iter().any(|&p| fdr.is_init(p)) {
                b.add_disjunctive(set, node, Ordering::GreedyNecessary);
            }
        }
    }
    let forward = std::mem::take(&mut b.forward);
    let mut nodes: Vec<usize> = forward.keys().copied().collect();
    nodes.sort_unstable();
    for node in nodes {
        if !b.graph.exists(node) {
            continue;
        }
        for &p in &forward[&node] {
            if let Some(other) = b.graph.simple(p) {
                b.graph.add_ordering(node, other, Ordering::Natural);
            }
        }
    }
    let mut graph = b.graph;
    graph.compact();
    compute_achievers(fdr, &mut graph);
    graph
}

/// Possible and first achievers of every landmark.
pub(super) fn compute_achievers(fdr: &Fdr, graph: &mut LandmarkGraph) {
    for id in graph.ids() {
        let props = graph.landmark(id).props.clone();
        let mut possible: Vec<OpId> = props
            .iter()
            .flat_map(|&p| fdr.achievers[p as usize].iter().copied())
            .collect();
        possible.sort_unstable();
        possible.dedup();
        let reached = fdr.reachable_without(&props);
        let first = possible
            .iter()
            .copied()
            .filter(|&o| fdr.possibly_reaches(o, &reached, &props))
            .collect();
        let lm = graph.landmark_mut(id);
        lm.possible_achievers = possible;
        lm.first_achievers = first;
    }
}

/// Per variable and value (as a prop): the values an operator can change
/// it to (Fast Downward's `build_dtg_successors`).
fn dtg_successors(fdr: &Fdr) -> Vec<BTreeSet<Prop>> {
    let mut succ = vec![BTreeSet::new(); fdr.num_props()];
    for op in &fdr.ops {
        let on_var = |list: &[Prop], v: u32| list.iter().copied().find(|&p| fdr.var(p) == v);
        for e in &op.effects {
            let v = fdr.var(e.prop);
            let pre = on_var(&op.pre, v);
            let cond = on_var(&e.cond, v);
            let sources: Vec<Prop> = match (pre, cond) {
                (Some(p), Some(c)) if p != c => continue,
                (Some(p), _) => vec![p],
                (None, Some(c)) => vec![c],
                (None, None) => fdr.props_of(v).collect(),
            };
            for s in sources {
                if s != e.prop {
                    succ[s as usize].insert(e.prop);
                }
            }
        }
    }
    succ
}

struct Builder<'a> {
    fdr: &'a Fdr,
    graph: LandmarkGraph,
    open: VecDeque<usize>,
    /// Per node: props it is naturally ordered before, if they turn out to
    /// be landmarks (step 4).
    forward: FxHashMap<usize, Vec<Prop>>,
    dtg: Vec<BTreeSet<Prop>>,
    mark: Vec<u32>,
    stamp: u32,
}

impl Builder<'_> {
    /// The props operator `o` needs to achieve `lm` (Fast Downward's
    /// `approximate_preconditions_to_achieve_landmark`), sorted.
    fn needed(&self, o: OpId, lm: &[Prop]) -> Vec<Prop> {
        let fdr = self.fdr;
        let op = &fdr.ops[o.index()];
        let mut out: Vec<Prop> = op.pre.clone();
        // A binary variable set without testing it still has its initial
        // value when the landmark on it is first reached.
        for e in &op.effects {
            let v = fdr.var(e.prop);
            if fdr.domain_size(v) == 2 && !op.pre.iter().any(|&p| fdr.var(p) == v) {
                let init = fdr.init[v as usize];
                if lm.iter().any(|&l| fdr.var(l) == v && l != init) {
                    out.push(init);
                }
            }
        }
        // The conditions shared by every effect that achieves the landmark.
        let mut shared: Option<Vec<Prop>> = None;
        for e in op.effects.iter().filter(|e| lm.contains(&e.prop)) {
            if e.cond.is_empty() {
                shared = Some(Vec::new());
                break;
            }
            shared = Some(match shared {
                None => e.cond.clone(),
                Some(s) => s.into_iter().filter(|p| e.cond.contains(p)).collect(),
            });
        }
        out.extend(shared.unwrap_or_default());
        out.sort_unstable();
        out.dedup();
        out
    }

    fn shared_preconditions(&self, lm: &[Prop], reached: &[bool]) -> Vec<Prop> {
        let mut shared: Option<Vec<Prop>> = None;
        for &l in lm {
            for &o in &self.fdr.achievers[l as usize] {
                if !self.fdr.possibly_reaches(o, reached, lm) {
                    continue;
                }
                let need = self.needed(o, lm);
                let s = match shared {
                    None => need,
                    Some(s) => s
                        .into_iter()
                        .filter(|p| need.binary_search(p).is_ok())
                        .collect(),
                };
                if s.is_empty() {
                    return s;
                }
                shared = Some(s);
            }
        }
        shared.unwrap_or_default()
    }

    fn disjunctive_preconditions(&self, lm: &[Prop], reached: &[bool]) -> Vec<Vec<Prop>> {
        let mut ops: Vec<OpId> = lm
            .iter()
            .flat_map(|&l| self.fdr.achievers[l as usize].iter().copied())
            .collect();
        ops.sort_unstable();
        ops.dedup();
        let mut num_ops = 0;
        let mut by_class: BTreeMap<i32, (BTreeSet<Prop>, BTreeSet<OpId>)> = BTreeMap::new();
        for o in ops {
            if !self.fdr.possibly_reaches(o, reached, lm) {
                continue;
            }
            num_ops += 1;
            for p in self.needed(o, lm) {
                let class = self.fdr.class[p as usize];
                if class < 0 || self.graph.simple(p).is_some() {
                    continue;
                }
                let entry = by_class.entry(class).or_default();
                entry.0.insert(p);
                entry.1.insert(o);
            }
        }
        by_class
            .into_values()
            .filter(|(props, used)| used.len() == num_ops && props.len() > 1)
            .map(|(props, _)| props.into_iter().collect())
            .collect()
    }

    /// Step 2 and the props for step 4.
    fn lookahead(&mut self, node: usize, lm: &[Prop], reached: &[bool]) {
        let fdr = self.fdr;
        self.stamp += 1;
        for &l in lm {
            for &o in &fdr.achievers[l as usize] {
                self.mark[o.index()] = self.stamp;
            }
        }
        let unreachable: Vec<Prop> = (0..fdr.num_props() as Prop)
            .filter(|&p| {
                !reached[p as usize]
                    && !lm.contains(&p)
                    && !fdr.achievers[p as usize]
                        .iter()
                        .any(|o| self.mark[o.index()] == self.stamp)
            })
            .collect();
        self.forward.insert(node, unreachable);
        if lm.len() != 1 {
            return;
        }
        let l = lm[0];
        let v = fdr.var(l);
        let init = fdr.init[v as usize];
        let critical: Vec<Prop> = fdr
            .props_of(v)
            .filter(|&x| reached[x as usize] && self.critical(init, l, x, reached))
            .collect();
        for x in critical {
            self.add_simple(x, node, Ordering::Natural);
        }
    }

    /// Whether every path of the domain transition graph from `init` to
    /// `target` over reached values passes through `excluded`.
    fn critical(&self, init: Prop, target: Prop, excluded: Prop, reached: &[bool]) -> bool {
        if excluded == init {
            return true;
        }
        let mut seen = BTreeSet::from([init]);
        let mut queue = VecDeque::from([init]);
        while let Some(x) = queue.pop_front() {
            for &s in &self.dtg[x as usize] {
                if s == target {
                    return false;
                }
                if !reached[s as usize] || s == excluded {
                    continue;
                }
                if seen.insert(s) {
                    queue.push_back(s);
                }
            }
        }
        true
    }

    fn add_simple(&mut self, p: Prop, node: usize, t: Ordering) {
        if let Some(s) = self.graph.simple(p) {
            self.graph.add_ordering(s, node, t);
            return;
        }
        let id = self.graph.add(vec![p], false);
        self.open.push_back(id);
        self.graph.add_ordering(id, node, t);
        if let Some(d) = self.graph.disjunctive_with(p) {
            let parents: Vec<usize> = self.graph.parents(d).keys().copied().collect();
            self.open.retain(|&x| x != d);
            self.forward.remove(&d);
            self.graph.remove(d);
            for parent in parents {
                self.graph.add_ordering(parent, id, Ordering::Natural);
            }
        }
    }

    fn add_disjunctive(&mut self, props: Vec<Prop>, node: usize, t: Ordering) {
        if props.iter().any(|&p| self.graph.simple(p).is_some()) {
            return;
        }
        let existing: Vec<Option<usize>> = props
            .iter()
            .map(|&p| self.graph.disjunctive_with(p))
            .collect();
        if existing.iter().any(|e| e.is_some()) {
            // Overlaps: order only a landmark that contains all of them.
            if let Some(d) = existing[0] {
                if existing.iter().all(|&e| e == Some(d)) {
                    self.graph.add_ordering(d, node, t);
                }
            }
            return;
        }
        let id = self.graph.add(props, false);
        self.open.push_back(id);
        self.graph.add_ordering(id, node, t);
    }
}
