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

/// See the module documentation.
#[derive(Clone, Debug)]
pub struct SuccessorGenerator {
    nodes: Vec<Node>,
    ops: Vec<OpId>,
}

impl SuccessorGenerator {
    pub fn new(task: &Task) -> SuccessorGenerator {
        // The order is the numbering itself: rank and fact coincide.
        let rank: Vec<u32> = (0..task.facts.len() as u32).collect();
        // Each operator's precondition as ranks, sorted: the trie key.
        let mut keyed: Vec<(Vec<u32>, OpId)> = task
            .operators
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
            let next = k[depth];
            let n = rest.iter().take_while(|(k, _)| k[depth] == next).count();
            self.build(&rest[..n], depth + 1, order[next as usize], order);
            rest = &rest[n..];
        }
        self.nodes[index].skip = self.nodes.len() as u32;
    }

    /// Appends to `out` the operators applicable in `state` (see the module
    /// invariants for the order). `out` is not cleared.
    pub fn applicable(&self, state: StateRef<'_>, out: &mut Vec<OpId>) {
        let words = state.words();
        let nodes = &self.nodes[..];
        let mut i = 0;
        while i < nodes.len() {
            let n = nodes[i];
            let holds = n.fact == ROOT || (words[(n.fact >> 6) as usize] >> (n.fact & 63)) & 1 == 1;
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
    pub fn num_nodes(&self) -> usize {
        self.nodes.len()
    }

    /// Bytes held by the tree.
    pub fn memory_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.ops.capacity() * std::mem::size_of::<OpId>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;
    use crate::task::{Fact, FactId, Operator};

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
        Task {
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
        }
    }

    fn brute_force(t: &Task, s: &State) -> Vec<OpId> {
        (0..t.operators.len())
            .filter(|&i| s.as_ref().contains_all(&t.operators[i].pre))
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
    fn task_without_operators_has_no_successors() {
        let t = task(3, vec![]);
        let g = SuccessorGenerator::new(&t);
        let mut out = Vec::new();
        g.applicable(State::from_facts(3, &[FactId(1)]).as_ref(), &mut out);
        assert!(out.is_empty());
    }
}
