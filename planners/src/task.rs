//! The ground STRIPS task: what search and heuristics work on.
//!
//! A [`Task`] knows nothing about PDDL syntax: facts are numbered
//! ([`FactId`]), operators are numbered ([`OpId`]), and names are kept only to
//! print plans and explain results. The grounder (`crate::ground`) is the only
//! producer; it documents how PDDL names map onto this representation.
//!
//! Semantics of applying operator `o` in state `s` (a set of facts), as in
//! Fast Downward:
//! 1. `o` is applicable iff every fact of `o.pre` is in `s`;
//! 2. each conditional effect whose `condition` holds in `s` (the state
//!    *before* the operator) fires;
//! 3. the successor is `s` minus every deleted fact (of `o.del` and of fired
//!    conditional effects) plus every added fact: adds win over deletes.
//!
//! Invariants (checked by [`Task::check`] in tests and debug builds):
//! - every `FactId` in the task is `< facts.len()`;
//! - `pre`, `add`, `del`, `init`, `goal` and each conditional effect's lists
//!   are sorted and free of duplicates;
//! - the task has no static facts left: a fact that no operator adds or
//!   deletes and that is true initially has been compiled away.

use std::fmt;

/// Index of a fact in [`Task::facts`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FactId(pub u32);

impl FactId {
    /// The id as an index into [`Task::facts`].
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Index of an operator in [`Task::operators`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct OpId(pub u32);

impl OpId {
    /// The id as an index into [`Task::operators`].
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Operator and plan costs. Costs are non-negative integers, as in
/// Fast Downward's `:action-costs` support.
pub type Cost = u64;

/// A ground fact, printable as `(on a b)`.
///
/// Negative conditions on fluents are compiled into complementary facts by
/// the grounder; those have `negated == true` and print as `(not (on a b))`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Fact {
    /// The predicate's name.
    pub predicate: String,
    /// The objects, in argument order.
    pub args: Vec<String>,
    /// Whether this is the negation of the atom (a fact the grounder adds for negative conditions).
    pub negated: bool,
}

impl fmt::Display for Fact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.negated {
            f.write_str("(not ")?;
        }
        write!(f, "({}", self.predicate)?;
        for a in &self.args {
            write!(f, " {a}")?;
        }
        f.write_str(")")?;
        if self.negated {
            f.write_str(")")?;
        }
        Ok(())
    }
}

/// Effects that fire only when `condition` holds in the state before the
/// operator is applied.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ConditionalEffect {
    /// Facts that must hold before the operator for the effect to happen.
    pub condition: Vec<FactId>,
    /// Facts the effect makes true.
    pub add: Vec<FactId>,
    /// Facts the effect makes false.
    pub del: Vec<FactId>,
}

/// A ground operator.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Operator {
    /// The action schema's name, as written in plans (`pick-up`).
    pub action: String,
    /// The objects the schema's parameters are bound to, in order.
    pub args: Vec<String>,
    /// Facts that must hold for the operator to apply.
    pub pre: Vec<FactId>,
    /// Facts the operator makes true.
    pub add: Vec<FactId>,
    /// Facts the operator makes false (adds win over deletes).
    pub del: Vec<FactId>,
    /// Effects that happen only when their condition holds before the operator.
    pub cond_effects: Vec<ConditionalEffect>,
    /// The operator's cost (1 when the task has no action costs).
    pub cost: Cost,
}

impl Operator {
    /// The operator as a plan line: `(pick-up arm1 a table1)`.
    pub fn plan_name(&self) -> String {
        let mut s = format!("({}", self.action);
        for a in &self.args {
            s.push(' ');
            s.push_str(a);
        }
        s.push(')');
        s
    }
}

/// A ground STRIPS task with conditional effects and action costs.
///
/// The grounder makes tasks; [`Task::new`] builds one by hand from its
/// [`TaskParts`] and checks the invariants. The parts are read through the
/// accessors of the same names.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Task {
    facts: Vec<Fact>,
    operators: Vec<Operator>,
    init: Vec<FactId>,
    goal: Vec<FactId>,
    uses_action_costs: bool,
    fact_var: Vec<u32>,
    mutex_groups: Vec<Vec<FactId>>,
}

/// The contents of a [`Task`], to build one with [`Task::new`].
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TaskParts {
    /// The facts, indexed by [`FactId`].
    pub facts: Vec<Fact>,
    /// The operators, indexed by [`OpId`].
    pub operators: Vec<Operator>,
    /// The facts true in the initial state.
    pub init: Vec<FactId>,
    /// The facts that must all hold in a goal state.
    pub goal: Vec<FactId>,
    /// Whether the problem declares `(:metric minimize (total-cost))`. When
    /// it does not, every operator costs 1, as in Fast Downward.
    pub uses_action_costs: bool,
    /// Per fact: the finite-domain variable (mutex group) it belongs to, as
    /// Fast Downward's translator first numbers its variables (before it
    /// orders them along the causal graph), `u32::MAX` for none; empty if
    /// unknown (a task built by hand). Only tie-breaking reads it: Fast
    /// Downward lists an operator's preconditions on the variables it
    /// changes in this order (see [`Task::fd_precondition_order`]).
    pub fact_var: Vec<u32>,
    /// The mutex groups of invariant synthesis over this task's facts
    /// (each sorted, at least two facts; at most one fact of a group holds
    /// in any reachable state), as Fast Downward's translator writes them
    /// to its output; empty if unknown (a task built by hand). Facts of one
    /// [`Task::fact_var`] variable are mutex too. The landmark factories
    /// read them (`crate::landmarks`).
    pub mutex_groups: Vec<Vec<FactId>>,
}

/// A broken invariant of a task (see the module documentation).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TaskError {
    /// A list names a fact that does not exist.
    #[error("{list}: fact id out of range")]
    FactOutOfRange {
        /// Which list (`init`, `goal`, or an operator's list).
        list: String,
    },
    /// A list is not sorted, or has duplicates.
    #[error("{list}: not sorted and duplicate-free")]
    NotSorted {
        /// Which list.
        list: String,
    },
    /// `fact_var` is neither empty nor one entry per fact.
    #[error("fact_var: one entry per fact, or none")]
    FactVarLength,
}

/// The size of a ground task, as the CLI reports it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TaskSize {
    /// Number of facts.
    pub facts: usize,
    /// Number of operators.
    pub operators: usize,
    /// Number of conditional effects over all operators.
    pub conditional_effects: usize,
}

impl fmt::Display for TaskSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} facts, {} operators", self.facts, self.operators)?;
        if self.conditional_effects > 0 {
            write!(f, ", {} conditional effects", self.conditional_effects)?;
        }
        Ok(())
    }
}

impl Task {
    /// A task built by hand from `parts`, if they satisfy the invariants
    /// listed in the module documentation.
    pub fn new(parts: TaskParts) -> Result<Task, TaskError> {
        let task = Task::from_parts(parts);
        task.check()?;
        Ok(task)
    }

    /// A task from `parts` the caller guarantees to satisfy the invariants
    /// (the grounder, and test builders that check them in debug builds).
    pub(crate) fn from_parts(parts: TaskParts) -> Task {
        let TaskParts {
            facts,
            operators,
            init,
            goal,
            uses_action_costs,
            fact_var,
            mutex_groups,
        } = parts;
        Task {
            facts,
            operators,
            init,
            goal,
            uses_action_costs,
            fact_var,
            mutex_groups,
        }
    }

    /// The facts, indexed by [`FactId`].
    #[inline]
    pub fn facts(&self) -> &[Fact] {
        &self.facts
    }

    /// The operators, indexed by [`OpId`].
    #[inline]
    pub fn operators(&self) -> &[Operator] {
        &self.operators
    }

    /// The facts true in the initial state, sorted.
    #[inline]
    pub fn init(&self) -> &[FactId] {
        &self.init
    }

    /// The facts that must all hold in a goal state, sorted.
    #[inline]
    pub fn goal(&self) -> &[FactId] {
        &self.goal
    }

    /// Whether the problem declares `(:metric minimize (total-cost))`. When
    /// it does not, every operator costs 1, as in Fast Downward.
    #[inline]
    pub fn uses_action_costs(&self) -> bool {
        self.uses_action_costs
    }

    /// Per fact: the finite-domain variable (mutex group) it belongs to, as
    /// Fast Downward's translator first numbers its variables (before it
    /// orders them along the causal graph), `u32::MAX` for none; empty if
    /// unknown (a task built by hand). Only tie-breaking reads it: Fast
    /// Downward lists an operator's preconditions on the variables it
    /// changes in this order (see [`Task::fd_precondition_order`]).
    #[inline]
    pub fn fact_var(&self) -> &[u32] {
        &self.fact_var
    }

    /// The facts, to edit in tests (which check the invariants after).
    #[cfg(test)]
    pub(crate) fn facts_mut(&mut self) -> &mut Vec<Fact> {
        &mut self.facts
    }

    /// The operators, to edit in tests.
    #[cfg(test)]
    pub(crate) fn operators_mut(&mut self) -> &mut Vec<Operator> {
        &mut self.operators
    }

    /// The initial state, to edit in tests.
    #[cfg(test)]
    pub(crate) fn init_mut(&mut self) -> &mut Vec<FactId> {
        &mut self.init
    }

    /// The goal, to edit in tests.
    #[cfg(test)]
    pub(crate) fn goal_mut(&mut self) -> &mut Vec<FactId> {
        &mut self.goal
    }

    /// The fact variables, to edit in tests.
    #[cfg(test)]
    pub(crate) fn fact_var_mut(&mut self) -> &mut Vec<u32> {
        &mut self.fact_var
    }

    /// The mutex groups of invariant synthesis over this task's facts (see
    /// [`TaskParts::mutex_groups`]); empty if unknown.
    #[inline]
    pub fn mutex_groups(&self) -> &[Vec<FactId>] {
        &self.mutex_groups
    }

    /// The same task with each operator cost `c` replaced by `adjust(c)`
    /// (Fast Downward's `cost_type`).
    pub(crate) fn with_adjusted_costs(&self, adjust: impl Fn(Cost) -> Cost) -> Task {
        let mut t = self.clone();
        for o in &mut t.operators {
            o.cost = adjust(o.cost);
        }
        t
    }

    /// The fact `id`.
    pub fn fact(&self, id: FactId) -> &Fact {
        &self.facts[id.index()]
    }

    /// The operator `id`.
    pub fn operator(&self, id: OpId) -> &Operator {
        &self.operators[id.index()]
    }

    /// The task's size.
    pub fn size(&self) -> TaskSize {
        TaskSize {
            facts: self.facts.len(),
            operators: self.operators.len(),
            conditional_effects: self.operators.iter().map(|o| o.cond_effects.len()).sum(),
        }
    }

    /// The precondition of operator `o` in the order Fast Downward's
    /// search component lists it: first the facts on variables the
    /// operator does not change (its prevail conditions), by fact id, then
    /// those on variables it changes, by [`Task::fact_var`] (the order its
    /// translator keeps effects in; variables are renumbered later, their
    /// effects not re-sorted). LM-cut breaks ties between equally expensive
    /// preconditions by this order. Without variables (a hand-built task)
    /// every fact is its own variable, changed when the operator deletes
    /// it and does not add it back.
    pub fn fd_precondition_order(&self, o: OpId) -> Vec<FactId> {
        let op = self.operator(o);
        let var = |f: FactId| self.fact_var.get(f.index()).copied().unwrap_or(u32::MAX);
        let changed = |p: FactId| {
            let deleted = op.del.binary_search(&p).is_ok() && op.add.binary_search(&p).is_err();
            deleted || (var(p) != u32::MAX && op.add.iter().any(|&q| q != p && var(q) == var(p)))
        };
        let (mut prevail, mut changes): (Vec<FactId>, Vec<FactId>) =
            op.pre.iter().partition(|&&p| !changed(p));
        prevail.sort_unstable();
        changes.sort_by_key(|&p| (var(p), p));
        prevail.extend(changes);
        prevail
    }

    /// Whether any operator has conditional effects (some heuristics, like
    /// LM-cut, do not support them).
    pub fn has_conditional_effects(&self) -> bool {
        self.operators.iter().any(|o| !o.cond_effects.is_empty())
    }

    /// The smallest operator cost, 0 for a task without operators.
    pub fn min_operator_cost(&self) -> Cost {
        self.operators.iter().map(|o| o.cost).min().unwrap_or(0)
    }

    /// Checks the invariants listed in the module documentation.
    pub fn check(&self) -> Result<(), TaskError> {
        let n = self.facts.len();
        let list_ok = |what: &str, l: &[FactId]| -> Result<(), TaskError> {
            if l.iter().any(|f| f.index() >= n) {
                return Err(TaskError::FactOutOfRange { list: what.into() });
            }
            if l.windows(2).any(|w| w[0] >= w[1]) {
                return Err(TaskError::NotSorted { list: what.into() });
            }
            Ok(())
        };
        if !self.fact_var.is_empty() && self.fact_var.len() != n {
            return Err(TaskError::FactVarLength);
        }
        for g in &self.mutex_groups {
            list_ok("mutex group", g)?;
        }
        list_ok("init", &self.init)?;
        list_ok("goal", &self.goal)?;
        for o in &self.operators {
            let name = o.plan_name();
            list_ok(&format!("{name} pre"), &o.pre)?;
            list_ok(&format!("{name} add"), &o.add)?;
            list_ok(&format!("{name} del"), &o.del)?;
            for ce in &o.cond_effects {
                list_ok(&format!("{name} effect condition"), &ce.condition)?;
                list_ok(&format!("{name} conditional add"), &ce.add)?;
                list_ok(&format!("{name} conditional del"), &ce.del)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn op(pre: &[u32], add: &[u32], del: &[u32]) -> Operator {
        let ids = |v: &[u32]| v.iter().map(|&f| FactId(f)).collect();
        Operator {
            action: "o".into(),
            args: Vec::new(),
            pre: ids(pre),
            add: ids(add),
            del: ids(del),
            cond_effects: Vec::new(),
            cost: 1,
        }
    }

    #[test]
    fn preconditions_come_prevail_first_then_changed_variables_in_variable_order() {
        // Facts a b c d e; variables (first numbering): d = 0, {b, c} = 1,
        // e = 2, a = 3.
        let fact = |n: &str| Fact {
            predicate: n.into(),
            args: Vec::new(),
            negated: false,
        };
        let mut t = Task {
            facts: ["a", "b", "c", "d", "e"].into_iter().map(fact).collect(),
            operators: vec![
                // b and d change (deleted), a and e do not.
                op(&[0, 1, 3, 4], &[2], &[1, 3]),
                // b changes because c, of b's variable, is added; a is
                // deleted and added back, so it does not change.
                op(&[0, 1], &[0, 2], &[0]),
            ],
            init: Vec::new(),
            goal: Vec::new(),
            uses_action_costs: false,
            fact_var: vec![3, 1, 1, 0, 2],
            mutex_groups: Vec::new(),
        };
        let order = |t: &Task, o: u32| -> Vec<u32> {
            t.fd_precondition_order(OpId(o))
                .iter()
                .map(|f| f.0)
                .collect()
        };
        // Prevail a, e by id; then d (variable 0) before b (variable 1).
        assert_eq!(order(&t, 0), [0, 4, 3, 1]);
        assert_eq!(order(&t, 1), [0, 1]);
        // Without variables a fact changes only when it is deleted for good.
        t.fact_var.clear();
        assert_eq!(order(&t, 0), [0, 4, 1, 3]);
        assert_eq!(order(&t, 1), [0, 1]);
    }
}
