//! Fast Downward's fact order, computed on our STRIPS task.
//!
//! Searches break ties by the order in which they meet operators and
//! facts, so two planners with the same algorithms expand different
//! numbers of states when they number the task differently. Fast Downward
//! numbers its facts as `(variable, value)` pairs of the finite-domain
//! encoding its translator builds (Helmert 2009, "Concise finite-domain
//! representations for PDDL planning tasks", AIJ 173): each variable is a
//! mutex group of atoms found by invariant synthesis, its values the
//! group's atoms in name order, and the variables are ordered along the
//! causal graph (Helmert 2006, "The Fast Downward Planning System", JAIR
//! 26, section 5.2). This module computes that order for our facts, so
//! that the grounder can number them the same way and our searches meet
//! ties in Fast Downward's order.
//!
//! The steps, on the operators left after reachability and static-fact
//! removal:
//! 1. **Cover.** From the candidate groups (instances of invariants, over
//!    reachable fluent atoms), taken in name order (each group sorted by
//!    atom name, then the groups as lists), repeatedly take a largest
//!    group (the last queued among equals) and remove its atoms from the
//!    others, until no group has two atoms left; every atom not covered
//!    becomes a group of its own (a binary variable).
//! 2. **Variables.** The groups, in name order again; a group's position
//!    is its variable's provisional number, an atom's position in it (among
//!    the atoms still reachable) its value. Variables none of whose atoms
//!    any operator changes are dropped (constants).
//! 3. **Causal graph.** An arc from `u` to `v` (`u ≠ v`) weighs the number
//!    of operator effects on `v` whose operator has a precondition on `u`,
//!    or whose effect condition tests `u`.
//! 4. **Order.** The strongly connected components of the causal graph in
//!    topological order (Tarjan's algorithm from variable 0 upwards,
//!    successors in increasing order); inside a component, variables are
//!    taken one at a time, each time one whose arcs from the variables not
//!    yet taken weigh least (first come first served on ties), so the arcs
//!    that go against the order weigh little; arcs into goal variables
//!    weigh more (see [`max_dag`]), which puts goal variables last.
//!
//! Fast Downward's translator is not documented down to these tie rules;
//! they were established by comparing its `output.sas` (with and without
//! `--skip-variable-reordering`) on the IPC tasks and scenarios, where this
//! module reproduces its variable order exactly.
//!
//! The result is a sort key per fact: its variable's position in the order,
//! then its value. A complement fact `not p` (from a negative condition)
//! sorts right after `p`. Facts outside every kept variable sort last.
//!
//! The order changes nothing but numbering: the task is the same task.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};

use rustc_hash::{FxHashMap, FxHashSet};

/// An operator as this module sees it: its precondition and its effects,
/// each effect a condition and the facts it adds or deletes.
pub(super) struct OpView<'a> {
    pub pre: &'a [u32],
    pub effects: Vec<(&'a [u32], Vec<u32>)>,
}

/// What the order is computed from. Fact ids are the grounder's
/// provisional ones: atoms below `num_atoms`, complements above.
pub(super) struct Inputs<'a> {
    pub num_facts: usize,
    pub num_atoms: usize,
    /// For a complement `num_atoms + i`, the atom it negates.
    pub comp_atom: &'a [u32],
    /// Atoms that take part in groups: atoms of fluent predicates.
    pub coverable: &'a [bool],
    /// Facts still reachable once mutex-violating operators are gone.
    pub survives: &'a [bool],
    /// The name of an atom, `(predicate, arguments)`, the key of the value
    /// order.
    pub name: &'a dyn Fn(u32) -> (&'a str, Vec<&'a str>),
    /// Candidate groups over atom ids.
    pub groups: &'a [Vec<u32>],
    pub ops: Vec<OpView<'a>>,
    pub goal: &'a [u32],
}

/// Sort key of each provisional fact (see the module documentation).
pub(super) fn fact_keys(inp: Inputs<'_>) -> Order {
    // The candidates in name order, which decides the cover's ties.
    let candidates = in_name_order(inp.groups, inp.name);
    let groups = in_name_order(&cover(candidates, inp.coverable, inp.num_atoms), inp.name);
    let (var_of, value_of) = first_variables(&inp, &groups);
    // Step 2: drop constants, renumber the rest in order.
    let (dense, n) = changed_variables(&inp.ops, &var_of, groups.len());
    let var = |f: u32| -> Option<u32> {
        let v = var_of[f as usize];
        (v != NO_VAR && dense[v as usize] != NO_VAR).then(|| dense[v as usize])
    };
    // Step 3: the weighted causal graph.
    let graph = causal_graph(&inp.ops, n, &var);
    // Step 4: the order. Goal variables weigh more as targets (see
    // `max_dag`).
    let mut goal_var = vec![false; n];
    for &f in inp.goal {
        if let Some(v) = var(f) {
            goal_var[v as usize] = true;
        }
    }
    let mut position = vec![u32::MAX; n];
    let mut next = 0u32;
    for scc in sccs(&graph) {
        let ordered = if scc.len() > 1 {
            max_dag(&graph, &scc, &goal_var)
        } else {
            scc
        };
        for v in ordered {
            position[v as usize] = next;
            next += 1;
        }
    }
    Order {
        keys: (0..inp.num_facts as u32)
            .map(|f| match var(f) {
                Some(v) => ((position[v as usize] as u64) << 32) | value_of[f as usize] as u64,
                None => u64::MAX,
            })
            .collect(),
        first_var: var_of,
    }
}

/// No variable: the fact is in no group, or its variable was dropped.
const NO_VAR: u32 = u32::MAX;

/// Each fact's variable (its group's number in name order) and value,
/// complements right after the atom they negate.
fn first_variables(inp: &Inputs<'_>, groups: &[Vec<u32>]) -> (Vec<u32>, Vec<u32>) {
    let mut var_of = vec![NO_VAR; inp.num_facts];
    let mut value_of = vec![0u32; inp.num_facts];
    for (v, g) in groups.iter().enumerate() {
        // Values are numbered among the atoms that survive reachability
        // (Fast Downward drops unreachable values before ordering).
        let mut i = 0u32;
        for a in g {
            var_of[*a as usize] = v as u32;
            value_of[*a as usize] = 2 * i;
            if inp.survives[*a as usize] {
                i += 1;
            }
        }
    }
    for (i, &a) in inp.comp_atom.iter().enumerate() {
        let f = inp.num_atoms + i;
        var_of[f] = var_of[a as usize];
        value_of[f] = value_of[a as usize] + 1;
    }
    (var_of, value_of)
}

/// The dense number of each variable some operator changes (`NO_VAR` for
/// constants), and how many there are.
fn changed_variables(ops: &[OpView<'_>], var_of: &[u32], num_vars: usize) -> (Vec<u32>, usize) {
    let mut changed = vec![false; num_vars];
    for op in ops {
        for (_, facts) in &op.effects {
            for &f in facts {
                let v = var_of[f as usize];
                if v != NO_VAR {
                    changed[v as usize] = true;
                }
            }
        }
    }
    let mut dense = vec![NO_VAR; num_vars];
    let mut n = 0u32;
    for (v, &c) in changed.iter().enumerate() {
        if c {
            dense[v] = n;
            n += 1;
        }
    }
    (dense, n as usize)
}

/// The causal graph over the `n` kept variables: an arc from each
/// precondition or condition variable to each effect variable of an
/// operator, weighted by how many operator effects induce it. Arcs are
/// sorted by target.
fn causal_graph(
    ops: &[OpView<'_>],
    n: usize,
    var: &dyn Fn(u32) -> Option<u32>,
) -> Vec<Vec<(u32, u32)>> {
    let mut weights: Vec<FxHashMap<u32, u32>> = vec![FxHashMap::default(); n];
    let mut sources: Vec<u32> = Vec::new();
    let mut targets: Vec<u32> = Vec::new();
    for op in ops {
        let pre_vars: Vec<u32> = op.pre.iter().filter_map(|&f| var(f)).collect();
        for (cond, facts) in &op.effects {
            targets.clear();
            targets.extend(facts.iter().filter_map(|&f| var(f)));
            targets.sort_unstable();
            targets.dedup();
            sources.clear();
            sources.extend(pre_vars.iter().copied());
            sources.extend(cond.iter().filter_map(|&f| var(f)));
            for &t in &targets {
                for &s in &sources {
                    if s != t {
                        *weights[s as usize].entry(t).or_insert(0) += 1;
                    }
                }
            }
        }
    }
    weights
        .into_iter()
        .map(|m| {
            let mut e: Vec<(u32, u32)> = m.into_iter().collect();
            e.sort_unstable();
            e
        })
        .collect()
}

/// What [`fact_keys`] computes, per fact.
pub(super) struct Order {
    /// The sort key: its variable's position in the order, then its value;
    /// `u64::MAX` outside every kept variable.
    pub keys: Vec<u64>,
    /// Its variable's number before the causal-graph reordering (the
    /// groups in name order), `u32::MAX` if none. Fast Downward keeps an
    /// operator's effects in this order (see [`crate::task::Task::fact_var`]).
    pub first_var: Vec<u32>,
}

/// The atom name of the value order: `(predicate, arguments)`.
type Name<'a> = (&'a str, Vec<&'a str>);

/// `groups` with each group sorted by atom name (duplicates removed) and
/// the groups sorted as lists of names.
fn in_name_order<'a>(groups: &[Vec<u32>], name: &dyn Fn(u32) -> Name<'a>) -> Vec<Vec<u32>> {
    let mut named: Vec<Vec<(u32, Name<'a>)>> = groups
        .iter()
        .map(|g| {
            let mut g: Vec<(u32, Name<'a>)> = g.iter().map(|&a| (a, name(a))).collect();
            g.sort_by(|x, y| x.1.cmp(&y.1));
            g.dedup_by(|x, y| x.0 == y.0);
            g
        })
        .collect();
    named.sort_by(|x, y| x.iter().map(|e| &e.1).cmp(y.iter().map(|e| &e.1)));
    named
        .into_iter()
        .map(|g| g.into_iter().map(|(a, _)| a).collect())
        .collect()
}

/// Step 1: the greedy cover. Groups wait in buckets by size; the largest
/// is taken (last in first out among equals) and its atoms removed from
/// every other group, which then moves to its new size's bucket when it
/// next reaches the top of its old one.
fn cover(groups: Vec<Vec<u32>>, coverable: &[bool], num_atoms: usize) -> Vec<Vec<u32>> {
    let mut sets: Vec<Vec<u32>> = groups
        .into_iter()
        .map(|mut g| {
            g.retain(|&a| (a as usize) < num_atoms && coverable[a as usize]);
            g
        })
        .collect();
    let max = sets.iter().map(Vec::len).max().unwrap_or(0);
    let mut buckets: Vec<Vec<usize>> = vec![Vec::new(); max + 1];
    let mut of_atom: FxHashMap<u32, Vec<usize>> = FxHashMap::default();
    for (i, g) in sets.iter().enumerate() {
        buckets[g.len()].push(i);
        for &a in g {
            of_atom.entry(a).or_default().push(i);
        }
    }
    let mut covered = vec![false; num_atoms];
    let mut chosen: Vec<Vec<u32>> = Vec::new();
    let mut size = max;
    while size > 1 {
        let Some(i) = buckets[size].pop() else {
            size -= 1;
            continue;
        };
        let len = sets[i].len();
        if len != size {
            buckets[len].push(i);
            continue;
        }
        let taken = std::mem::take(&mut sets[i]);
        for &a in &taken {
            covered[a as usize] = true;
            for &j in &of_atom[&a] {
                if let Some(k) = sets[j].iter().position(|&x| x == a) {
                    sets[j].remove(k);
                }
            }
        }
        chosen.push(taken);
    }
    for a in 0..num_atoms {
        if coverable[a] && !covered[a] {
            chosen.push(vec![a as u32]);
        }
    }
    chosen
}

/// Strongly connected components in topological order (Tarjan's
/// algorithm, roots tried in increasing order, successors in the order of
/// the adjacency lists; components come out in reverse topological order
/// and are reversed). A component lists its vertices in the order the
/// search reached them.
fn sccs(graph: &[Vec<(u32, u32)>]) -> Vec<Vec<u32>> {
    let n = graph.len();
    const UNSEEN: u32 = u32::MAX;
    let mut index = vec![UNSEEN; n];
    let mut low = vec![0u32; n];
    let mut on_stack = vec![false; n];
    let mut stack: Vec<u32> = Vec::new();
    let mut out: Vec<Vec<u32>> = Vec::new();
    let mut counter = 0u32;
    // Explicit call stack: (vertex, next edge to try).
    let mut calls: Vec<(u32, usize)> = Vec::new();
    for root in 0..n as u32 {
        if index[root as usize] != UNSEEN {
            continue;
        }
        calls.push((root, 0));
        index[root as usize] = counter;
        low[root as usize] = counter;
        counter += 1;
        stack.push(root);
        on_stack[root as usize] = true;
        while let Some(&mut (v, ref mut e)) = calls.last_mut() {
            let edges = &graph[v as usize];
            if *e < edges.len() {
                let w = edges[*e].0;
                *e += 1;
                if index[w as usize] == UNSEEN {
                    index[w as usize] = counter;
                    low[w as usize] = counter;
                    counter += 1;
                    stack.push(w);
                    on_stack[w as usize] = true;
                    calls.push((w, 0));
                } else if on_stack[w as usize] {
                    low[v as usize] = low[v as usize].min(index[w as usize]);
                }
                continue;
            }
            calls.pop();
            if let Some(&(u, _)) = calls.last() {
                low[u as usize] = low[u as usize].min(low[v as usize]);
            }
            if low[v as usize] == index[v as usize] {
                let start = stack
                    .iter()
                    .rposition(|&x| x == v)
                    .expect("a root is on the stack");
                let comp: Vec<u32> = stack.drain(start..).collect();
                for &x in &comp {
                    on_stack[x as usize] = false;
                }
                out.push(comp);
            }
        }
    }
    out.reverse();
    out
}

/// Orders one strongly connected component (see step 4).
///
/// Greedy: the next variable is one whose incoming arcs from the variables
/// not yet placed weigh least, first come first served among equals (the
/// component's order, then the order in which weights dropped). An arc
/// into a goal variable counts twice, plus a constant [`GOAL_BONUS`] that
/// is never paid off, so goal variables come after the others of their
/// component. These are the weights Fast Downward's translator
/// reproduces from its historical preprocessor, and we follow them so that
/// the order is the same.
fn max_dag(graph: &[Vec<(u32, u32)>], scc: &[u32], goal_var: &[bool]) -> Vec<u32> {
    let inside: FxHashSet<u32> = scc.iter().copied().collect();
    let mut edges: FxHashMap<u32, Vec<(u32, u64)>> = FxHashMap::default();
    let mut incoming: FxHashMap<u32, u64> = scc.iter().map(|&v| (v, 0)).collect();
    for &u in scc {
        let out = edges.entry(u).or_default();
        for &(w, wt) in &graph[u as usize] {
            if inside.contains(&w) {
                if goal_var[w as usize] {
                    out.push((w, GOAL_BONUS + wt as u64));
                }
                out.push((w, wt as u64));
            }
        }
        for &(w, wt) in out.iter() {
            *incoming.get_mut(&w).expect("w is inside") += wt;
        }
    }
    let mut waiting: FxHashMap<u64, VecDeque<u32>> = FxHashMap::default();
    let mut heap: BinaryHeap<Reverse<u64>> = BinaryHeap::new();
    for &v in scc {
        let w = incoming[&v];
        waiting
            .entry(w)
            .or_insert_with(|| {
                heap.push(Reverse(w));
                VecDeque::new()
            })
            .push_back(v);
    }
    let mut done: FxHashSet<u32> = FxHashSet::default();
    let mut result = Vec::with_capacity(scc.len());
    while let Some(&Reverse(key)) = heap.peek() {
        let q = waiting.get_mut(&key).expect("every heap key has a queue");
        let mut pick = None;
        while let Some(v) = q.pop_front() {
            if !done.contains(&v) && incoming[&v] == key {
                pick = Some(v);
                break;
            }
        }
        if q.is_empty() {
            waiting.remove(&key);
            heap.pop();
        }
        let Some(v) = pick else { continue };
        done.insert(v);
        result.push(v);
        for &(w, wt) in &edges[&v] {
            let wt = wt % GOAL_BONUS;
            if wt == 0 || done.contains(&w) {
                continue;
            }
            let nw = incoming[&w] - wt;
            incoming.insert(w, nw);
            waiting
                .entry(nw)
                .or_insert_with(|| {
                    heap.push(Reverse(nw));
                    VecDeque::new()
                })
                .push_back(w);
        }
    }
    result
}

/// See [`max_dag`].
const GOAL_BONUS: u64 = 100_000;

#[cfg(test)]
mod tests {
    use super::*;

    /// Adjacency lists with weights from `(source, target, weight)` arcs.
    fn graph(n: usize, arcs: &[(u32, u32, u32)]) -> Vec<Vec<(u32, u32)>> {
        let mut g = vec![Vec::new(); n];
        for &(s, t, w) in arcs {
            g[s as usize].push((t, w));
        }
        for e in &mut g {
            e.sort_unstable();
        }
        g
    }

    #[test]
    fn cover_takes_the_largest_group_last_in_first_out_and_shrinks_the_rest() {
        // [0 1 2] goes first; [2 3] loses 2; of the two groups of size 2
        // that were queued, the later one, [3 4], is taken; [2 3] has
        // nothing left; 5 is left over and becomes its own group.
        let groups = vec![vec![0, 1, 2], vec![2, 3], vec![3, 4]];
        assert_eq!(
            cover(groups, &[true; 6], 6),
            vec![vec![0, 1, 2], vec![3, 4], vec![5]]
        );
        // Atoms that may not be covered (static predicates) are ignored.
        let coverable = [true, true, false, true];
        assert_eq!(
            cover(vec![vec![0, 1, 2], vec![2, 3]], &coverable, 4),
            vec![vec![0, 1], vec![3]]
        );
    }

    #[test]
    fn components_come_in_topological_order_with_vertices_as_reached() {
        // 0 <-> 1 -> 2, and 3 alone. Tarjan from 0 reaches 1, then 2,
        // whose component is complete first; {0, 1} follows, then {3}.
        // Reversed: {3}, {0, 1} (in the order reached), {2}.
        let g = graph(4, &[(0, 1, 1), (1, 0, 1), (1, 2, 1)]);
        assert_eq!(sccs(&g), vec![vec![3], vec![0, 1], vec![2]]);
        // 2 -> 1 -> 0: sources first.
        let g = graph(3, &[(2, 1, 1), (1, 0, 1)]);
        assert_eq!(sccs(&g), vec![vec![2], vec![1], vec![0]]);
    }

    #[test]
    fn a_component_is_ordered_by_least_incoming_weight() {
        // Arcs 0->1 (5), 1->0 (1), 1->2 (2), 2->0 (3). Incoming weights:
        // 0: 4, 1: 5, 2: 2. Take 2; 0 drops to 1: take 0; 1 drops to 0.
        let g = graph(3, &[(0, 1, 5), (1, 0, 1), (1, 2, 2), (2, 0, 3)]);
        assert_eq!(max_dag(&g, &[0, 1, 2], &[false; 3]), vec![2, 0, 1]);
        // With 2 a goal variable its arcs weigh 100 000 more, and twice:
        // 2 starts at 100 004, so 0 (4) goes first, then 1 (5 - 5 = 0),
        // then 2.
        assert_eq!(
            max_dag(&g, &[0, 1, 2], &[false, false, true]),
            vec![0, 1, 2]
        );
        // Equal weights: first come first served, in the component's order.
        let g = graph(2, &[(0, 1, 1), (1, 0, 1)]);
        assert_eq!(max_dag(&g, &[1, 0], &[false; 2]), vec![1, 0]);
    }
}
