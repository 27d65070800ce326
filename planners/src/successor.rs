//! The successor generator: the operators applicable in a state, without
//! testing every operator.
//!
//! A decision tree over precondition facts, in the spirit of Fast
//! Downward's successor generator (Helmert 2006, "The Fast Downward Planning
//! System", section 5.3), adapted to binary facts. Each operator's
//! preconditions are sorted by a global fact order; the tree is the trie of
//! these sorted lists. A node holds the operators whose preconditions are
//! all consumed on the path to it ("immediate" operators) and a list of
//! edges `(fact, child)`: the child holds the operators whose next
//! precondition is `fact`. Generation walks the tree from the root and
//! descends an edge only when its fact holds, so a precondition shared by
//! many operators is tested once, and an operator is reached only when all
//! of its preconditions hold (no applicability test is left to do).
//!
//! The global order is the fact numbering, which the grounder makes Fast
//! Downward's (`ground::sas_order`: facts grouped by finite-domain
//! variable, variables in causal-graph order). `applicable` therefore
//! yields operators in the lexicographic order of their sorted
//! preconditions, ties by operator id (operators are sorted by name), which
//! is the order in which Fast Downward's generator yields them
//! (lexicographically in their `(variable, value)` precondition lists), so
//! searches that break ties by insertion order try successors in the same
//! order as Fast Downward's.
//!
//! The tree is stored flattened in pre-order: each node records its test
//! fact, the range of its immediate operators, and `skip`, the index just
//! past its subtree. Generation is then one loop over the array: a node
//! whose fact holds emits its operators and the loop steps into its first
//! child (the next entry); a node whose fact fails jumps to `skip`. No
//! recursion, one bit test per visited node.
//!
//! Siblings that test facts of one finite-domain variable (a mutex group,
//! [`Task::fact_var`]) are tested at once: at most one of them holds in a
//! reachable state, so a group node finds the variable's true fact with a
//! bit scan over its (contiguous) facts and jumps straight to the sibling
//! that tests it, and whoever arrives at a further sibling after that
//! sibling's subtree jumps past the group: one bit scan instead of a test
//! per value (Blocksworld's variables have up to 16 values). Variables
//! holding a complement fact (`not p`, which may hold beside another value)
//! are not grouped.
//!
//! Invariants: every operator of the task appears in exactly one node; the
//! facts on a root-to-node path are exactly the precondition of each of the
//! node's immediate operators, so `applicable` returns exactly the
//! applicable operators (each once), in a fixed order for a given task;
//! `nodes[i].skip > i` and the subtree of node `i` is `i..nodes[i].skip`.

use crate::state::StateRef;
use crate::task::{OpId, Task};

#[derive(Clone, Copy, Debug)]
struct Node {
    /// The fact tested on entering the node (`ROOT` for the root).
    fact: u32,
    /// Index just past this node's subtree.
    skip: u32,
    ops_start: u32,
    ops_end: u32,
}

const ROOT: u32 = u32::MAX;
/// A group node: `ops_start` indexes `groups`, `skip` is past the group.
const GROUP: u32 = u32::MAX - 1;
/// A sibling inside a group, reached by the group node's jump (which
/// stands for its test); arriving at it otherwise means its predecessor's
/// subtree is done, so its `skip` is past the group.
const MEMBER: u32 = u32::MAX - 2;
const NO_NODE: u32 = u32::MAX;

/// The facts of one variable, `lo..lo + len`, and where the group's table
/// (`len` entries: the node testing fact `lo + v`, or `NO_NODE`) starts.
#[derive(Clone, Copy, Debug)]
struct Group {
    lo: u32,
    len: u32,
    table: u32,
}

/// See the module documentation.
#[derive(Clone, Debug)]
pub(crate) struct SuccessorGenerator {
    nodes: Vec<Node>,
    ops: Vec<OpId>,
    groups: Vec<Group>,
    tables: Vec<u32>,
    /// Per fact: its variable's range `(lo, len)` if its siblings may be
    /// grouped, `(0, 0)` if not.
    range: Vec<(u32, u32)>,
}

impl SuccessorGenerator {
    pub(crate) fn new(task: &Task) -> SuccessorGenerator {
        // The order is the numbering itself: rank and fact coincide.
        let rank: Vec<u32> = (0..task.facts().len() as u32).collect();
        // Each operator's precondition as ranks, sorted: the trie key.
        let mut keyed: Vec<(Vec<u32>, OpId)> = task
            .operators()
            .iter()
            .enumerate()
            .map(|(i, op)| {
                let mut k: Vec<u32> = op.pre.iter().map(|f| rank[f.index()]).collect();
                k.sort_unstable();
                (k, OpId(i as u32))
            })
            .collect();
        // Sorting by key groups each node's operators contiguously: a node
        // is a range of this vector sharing a key prefix.
        keyed.sort();
        let mut gen = SuccessorGenerator {
            nodes: Vec::new(),
            ops: Vec::new(),
            groups: Vec::new(),
            tables: Vec::new(),
            range: variable_ranges(task),
        };
        gen.build(&keyed, 0, ROOT, &rank);
        gen
    }

    /// Appends, in pre-order, the node testing `fact` for `group`
    /// (operators sharing their first `depth` precondition ranks, sorted by
    /// key) and its subtree.
    fn build(&mut self, group: &[(Vec<u32>, OpId)], depth: usize, fact: u32, order: &[u32]) {
        let index = self.nodes.len();
        // Keys are sorted, so the operators whose keys end here come first.
        let done = group.iter().take_while(|(k, _)| k.len() == depth).count();
        let ops_start = self.ops.len() as u32;
        self.ops.extend(group[..done].iter().map(|&(_, op)| op));
        self.nodes.push(Node {
            fact,
            skip: 0,
            ops_start,
            ops_end: self.ops.len() as u32,
        });
        let mut rest = &group[done..];
        while let Some((k, _)) = rest.first() {
            // The children testing facts of `k[depth]`'s variable, when it
            // may be grouped and has more than one of them.
            let (lo, len) = self.range[k[depth] as usize];
            let first = k[depth];
            let in_var = rest
                .iter()
                .take_while(|(k, _)| len > 0 && k[depth] >= lo && k[depth] < lo + len)
                .count();
            let grouped = in_var > 0 && rest[in_var - 1].0[depth] != first;
            let same = if grouped {
                in_var
            } else {
                rest.iter()
                    .take_while(|(key, _)| key[depth] == first)
                    .count()
            };
            let (mut members, group_node) = (Vec::new(), self.nodes.len());
            let group_index = self.groups.len();
            if grouped {
                let table = self.tables.len() as u32;
                self.tables
                    .extend(std::iter::repeat_n(NO_NODE, len as usize));
                self.groups.push(Group { lo, len, table });
                self.nodes.push(Node {
                    fact: GROUP,
                    skip: 0,
                    ops_start: self.groups.len() as u32 - 1,
                    ops_end: 0,
                });
            }
            let mut part = &rest[..same];
            while let Some((k, _)) = part.first() {
                let next = k[depth];
                let n = part.iter().take_while(|(k, _)| k[depth] == next).count();
                if grouped {
                    let g = self.groups[group_index];
                    self.tables[(g.table + next - lo) as usize] = self.nodes.len() as u32;
                    members.push(self.nodes.len());
                }
                self.build(&part[..n], depth + 1, order[next as usize], order);
                part = &part[n..];
            }
            if grouped {
                let end = self.nodes.len() as u32;
                self.nodes[group_node].skip = end;
                for m in members {
                    self.nodes[m].fact = MEMBER;
                    self.nodes[m].skip = end;
                }
            }
            rest = &rest[same..];
        }
        self.nodes[index].skip = self.nodes.len() as u32;
    }

    /// Appends to `out` the operators applicable in `state` (see the module
    /// invariants for the order). `out` is not cleared.
    pub(crate) fn applicable(&self, state: StateRef<'_>, out: &mut Vec<OpId>) {
        let words = state.words();
        let nodes = &self.nodes[..];
        let mut i = 0;
        while i < nodes.len() {
            let mut n = nodes[i];
            let holds = if n.fact < MEMBER {
                (words[(n.fact >> 6) as usize] >> (n.fact & 63)) & 1 == 1
            } else if n.fact == GROUP {
                let g = self.groups[n.ops_start as usize];
                match first_set(words, g.lo, g.len) {
                    Some(v) if self.tables[(g.table + v) as usize] != NO_NODE => {
                        i = self.tables[(g.table + v) as usize] as usize;
                        n = nodes[i];
                        true
                    }
                    _ => false,
                }
            } else {
                n.fact == ROOT
            };
            if holds {
                if n.ops_start != n.ops_end {
                    out.extend_from_slice(&self.ops[n.ops_start as usize..n.ops_end as usize]);
                }
                i += 1;
            } else {
                i = n.skip as usize;
            }
        }
    }

    /// Number of tree nodes (for statistics and tests).
    #[cfg(test)]
    pub(super) fn num_nodes(&self) -> usize {
        self.nodes.len()
    }

    /// Bytes held by the tree.
    pub(super) fn memory_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.ops.capacity() * std::mem::size_of::<OpId>()
    }
}

/// The first fact of `lo..lo + len` set in `words`, relative to `lo`.
#[inline]
fn first_set(words: &[u64], lo: u32, len: u32) -> Option<u32> {
    let (mut w, last) = ((lo >> 6) as usize, ((lo + len - 1) >> 6) as usize);
    let mut bits = words[w] & (!0u64 << (lo & 63));
    loop {
        if w == last {
            let end = (lo + len) & 63;
            if end != 0 {
                bits &= (1u64 << end) - 1;
            }
        }
        if bits != 0 {
            return Some((w as u32) * 64 + bits.trailing_zeros() - lo);
        }
        if w == last {
            return None;
        }
        w += 1;
        bits = words[w];
    }
}

/// Per fact: the range of its variable's facts when the variable's
/// siblings may be grouped (at least two facts, numbered contiguously, no
/// complement fact among them), else `(0, 0)`.
fn variable_ranges(task: &Task) -> Vec<(u32, u32)> {
    let n = task.facts().len();
    let mut out = vec![(0, 0); n];
    if task.fact_var().len() != n {
        return out;
    }
    // Facts per variable, to tell a contiguous run from a piece of one.
    let mut count: rustc_hash::FxHashMap<u32, usize> = Default::default();
    for &v in task.fact_var() {
        *count.entry(v).or_insert(0) += 1;
    }
    let mut start = 0;
    while start < n {
        let v = task.fact_var()[start];
        let mut end = start + 1;
        while end < n && task.fact_var()[end] == v {
            end += 1;
        }
        let contiguous = count[&v] == end - start;
        let plain = task.facts()[start..end].iter().all(|f| !f.negated);
        if v != u32::MAX && end - start > 1 && contiguous && plain {
            for r in &mut out[start..end] {
                *r = (start as u32, (end - start) as u32);
            }
        }
        start = end;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;
    use crate::task::{Fact, FactId, Operator, TaskParts};

    fn op(name: &str, pre: &[u32]) -> Operator {
        Operator {
            action: name.into(),
            args: vec![],
            pre: pre.iter().map(|&f| FactId(f)).collect(),
            add: vec![],
            del: vec![],
            cond_effects: vec![],
            cost: 1,
        }
    }

    fn task(num_facts: usize, ops: Vec<Operator>) -> Task {
        Task::from_parts(TaskParts {
            facts: (0..num_facts)
                .map(|i| Fact {
                    predicate: format!("p{i}"),
                    args: vec![],
                    negated: false,
                })
                .collect(),
            operators: ops,
            init: vec![],
            goal: vec![],
            uses_action_costs: false,
            fact_var: Vec::new(),
            mutex_groups: Vec::new(),
        })
    }

    fn brute_force(t: &Task, s: &State) -> Vec<OpId> {
        (0..t.operators().len())
            .filter(|&i| s.as_ref().contains_all(&t.operators()[i].pre))
            .map(|i| OpId(i as u32))
            .collect()
    }

    #[test]
    fn shared_preconditions_form_one_branch() {
        // Facts: 0 = handempty, 1..=2 = clear a/b, 3 = holding.
        let t = task(
            4,
            vec![
                op("pick-a", &[0, 1]),
                op("pick-b", &[0, 2]),
                op("drop", &[3]),
                op("noop", &[]),
            ],
        );
        let g = SuccessorGenerator::new(&t);
        // Root (noop), fact 0 (handempty, most frequent) with children 1
        // and 2, and fact 3: 5 nodes.
        assert_eq!(g.num_nodes(), 5);
        let s = State::from_facts(4, &[FactId(0), FactId(2)]);
        let mut out = Vec::new();
        g.applicable(s.as_ref(), &mut out);
        out.sort();
        assert_eq!(out, [OpId(1), OpId(3)]);
    }

    #[test]
    fn matches_brute_force_on_every_state_of_a_small_task() {
        let ops = vec![
            op("a", &[0, 1, 2]),
            op("b", &[0, 1]),
            op("c", &[1, 3]),
            op("d", &[4]),
            op("e", &[0, 4]),
            op("f", &[]),
            op("g", &[2, 3, 4]),
            op("h", &[0, 1]),
        ];
        let t = task(5, ops);
        let g = SuccessorGenerator::new(&t);
        for bits in 0u32..32 {
            let facts: Vec<FactId> = (0..5).filter(|i| bits >> i & 1 == 1).map(FactId).collect();
            let s = State::from_facts(5, &facts);
            let mut out = Vec::new();
            g.applicable(s.as_ref(), &mut out);
            let mut sorted = out.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted.len(), out.len(), "duplicates in {out:?}");
            assert_eq!(sorted, brute_force(&t, &s), "state bits {bits:05b}");
        }
    }

    #[test]
    fn grouped_variables_match_brute_force_on_every_mutex_state() {
        // Facts 0..3 one variable (at most one true), 4..5 another, 6 and 7
        // binary; operators test them in every combination.
        let mut ops = Vec::new();
        for a in [None, Some(0), Some(1), Some(2), Some(3)] {
            for b in [None, Some(4), Some(5)] {
                for c in [None, Some(6)] {
                    let pre: Vec<u32> = [a, b, c, Some(7).filter(|_| a == Some(2))]
                        .into_iter()
                        .flatten()
                        .collect();
                    ops.push(op("o", &pre));
                }
            }
        }
        let mut t = task(8, ops);
        *t.fact_var_mut() = vec![0, 0, 0, 0, 1, 1, 2, 3];
        let g = SuccessorGenerator::new(&t);
        // Grouping changes nothing but the tests: the same operators in
        // the same order as without variables.
        let mut plain = t.clone();
        plain.fact_var_mut().clear();
        let p = SuccessorGenerator::new(&plain);
        assert!(g.groups.len() >= 2, "{:?}", g.groups);
        for a in [None, Some(0), Some(1), Some(2), Some(3)] {
            for b in [None, Some(4), Some(5)] {
                for rest in 0..4u32 {
                    let mut facts: Vec<FactId> = [a, b].into_iter().flatten().map(FactId).collect();
                    facts.extend((0..2).filter(|i| rest >> i & 1 == 1).map(|i| FactId(6 + i)));
                    let s = State::from_facts(8, &facts);
                    let (mut x, mut y) = (Vec::new(), Vec::new());
                    g.applicable(s.as_ref(), &mut x);
                    p.applicable(s.as_ref(), &mut y);
                    assert_eq!(x, y, "state {facts:?}");
                    let mut sorted = x.clone();
                    sorted.sort();
                    assert_eq!(sorted, brute_force(&t, &s), "state {facts:?}");
                }
            }
        }
    }

    #[test]
    fn first_set_scans_across_words() {
        let s = State::from_facts(200, &[FactId(5), FactId(70), FactId(130)]);
        let w = s.as_ref().words();
        assert_eq!(first_set(w, 0, 5), None);
        assert_eq!(first_set(w, 0, 6), Some(5));
        assert_eq!(first_set(w, 6, 64), None);
        assert_eq!(first_set(w, 6, 65), Some(64));
        assert_eq!(first_set(w, 71, 60), Some(59));
        assert_eq!(first_set(w, 131, 69), None);
    }

    #[test]
    fn task_without_operators_has_no_successors() {
        let t = task(3, vec![]);
        let g = SuccessorGenerator::new(&t);
        let mut out = Vec::new();
        g.applicable(State::from_facts(3, &[FactId(1)]).as_ref(), &mut out);
        assert!(out.is_empty());
    }
}
