//! Relaxed reachability: which facts can ever become true, ignoring
//! deletes.
//!
//! Run before search to answer the most common question of our users ("why
//! does my planner find no plan?") with the goal atoms that no sequence of
//! actions can make true, instead of a silent exhausted search. In the
//! delete relaxation a fact, once reached, stays true, so the facts
//! reachable from the initial state are the least fixpoint of "an operator
//! whose preconditions are reached adds its effects" (Bonet & Geffner 2001
//! use the same fixpoint for h-max; a goal fact outside it makes h-max
//! infinite). Any real plan is a relaxed plan, so a goal fact outside the
//! fixpoint proves the task unsolvable.
//!
//! The fixpoint is computed in time linear in the task size with one
//! counter of unreached preconditions per operator and per conditional
//! effect (a conditional effect fires when its operator and its condition
//! are both reached), never by repeated sweeps over all operators.

use crate::state::StateRef;
use crate::task::{FactId, Task};

/// The facts relaxed-reachable from `state`, as a flag per fact.
pub(crate) fn reachable_facts(task: &Task, state: StateRef<'_>) -> Vec<bool> {
    let units = Units::of(task);
    let num_ops = task.operators().len();
    let mut missing = units.missing.clone();
    let mut reached = vec![false; task.facts().len()];
    let mut queue: Vec<FactId> = Vec::new();
    let reach = |f: FactId, reached: &mut Vec<bool>, queue: &mut Vec<FactId>| {
        if !reached[f.index()] {
            reached[f.index()] = true;
            queue.push(f);
        }
    };
    for f in state.facts() {
        reach(f, &mut reached, &mut queue);
    }
    let mut fired: Vec<usize> = (0..missing.len()).filter(|&u| missing[u] == 0).collect();
    loop {
        while let Some(u) = fired.pop() {
            if u < num_ops {
                let op = &task.operators()[u];
                for &f in &op.add {
                    reach(f, &mut reached, &mut queue);
                }
                for ci in 0..op.cond_effects.len() {
                    let cu = units.ce_base[u] + ci;
                    missing[cu] -= 1;
                    if missing[cu] == 0 {
                        fired.push(cu);
                    }
                }
            } else {
                let (oi, ci) = units.cond_effect[u - num_ops];
                for &f in &task.operators()[oi].cond_effects[ci].add {
                    reach(f, &mut reached, &mut queue);
                }
            }
        }
        let Some(f) = queue.pop() else { break };
        for &u in units.triggered_by(f) {
            let u = u as usize;
            missing[u] -= 1;
            if missing[u] == 0 {
                fired.push(u);
            }
        }
    }
    reached
}

/// The "units" of relaxed exploration: operators and conditional effects.
/// Unit `u < ops` is operator `u`; the others are conditional effects in
/// operator order.
struct Units {
    /// The (operator, index) of each conditional-effect unit.
    cond_effect: Vec<(usize, usize)>,
    /// The first conditional-effect unit of each operator.
    ce_base: Vec<usize>,
    /// How many conditions of each unit are not yet reached. A conditional
    /// effect fires only when its operator is reached too, so the operator
    /// counts as one more condition of the effect.
    missing: Vec<u32>,
    /// `triggers[triggers_start[f]..triggers_start[f + 1]]` are the units
    /// with fact `f` in their condition.
    triggers_start: Vec<u32>,
    triggers: Vec<u32>,
}

impl Units {
    fn of(task: &Task) -> Units {
        let n = task.facts().len();
        let num_ops = task.operators().len();
        let mut cond_effect = Vec::new();
        let mut ce_base = vec![0usize; num_ops];
        for (oi, op) in task.operators().iter().enumerate() {
            ce_base[oi] = num_ops + cond_effect.len();
            cond_effect.extend((0..op.cond_effects.len()).map(|ci| (oi, ci)));
        }
        let num_units = num_ops + cond_effect.len();
        let mut missing = vec![0u32; num_units];
        let mut triggers_start = vec![0u32; n + 1];
        let each_condition = |f: &mut dyn FnMut(usize, FactId)| {
            let mut u = num_ops;
            for (oi, op) in task.operators().iter().enumerate() {
                for &p in &op.pre {
                    f(oi, p);
                }
                for ce in &op.cond_effects {
                    for &p in &ce.condition {
                        f(u, p);
                    }
                    u += 1;
                }
            }
        };
        each_condition(&mut |u, p| {
            missing[u] += 1;
            triggers_start[p.index() + 1] += 1;
        });
        for i in 0..n {
            triggers_start[i + 1] += triggers_start[i];
        }
        let mut fill = triggers_start.clone();
        let mut triggers = vec![0u32; triggers_start[n] as usize];
        each_condition(&mut |u, p| {
            triggers[fill[p.index()] as usize] = u as u32;
            fill[p.index()] += 1;
        });
        for m in &mut missing[num_ops..] {
            *m += 1;
        }
        Units {
            cond_effect,
            ce_base,
            missing,
            triggers_start,
            triggers,
        }
    }

    /// The units with `f` in their condition.
    fn triggered_by(&self, f: FactId) -> &[u32] {
        let s = self.triggers_start[f.index()] as usize;
        let e = self.triggers_start[f.index() + 1] as usize;
        &self.triggers[s..e]
    }
}

/// The goal facts of `task` that are not relaxed-reachable from `state`,
/// in goal order.
pub(crate) fn unreachable_goals(task: &Task, state: StateRef<'_>) -> Vec<FactId> {
    let reached = reachable_facts(task, state);
    task.goal()
        .iter()
        .copied()
        .filter(|g| !reached[g.index()])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;
    use crate::task::{ConditionalEffect, Fact, Operator, TaskParts};

    fn fact(name: &str) -> Fact {
        Fact {
            predicate: name.into(),
            args: vec![],
            negated: false,
        }
    }

    fn op(pre: &[u32], add: &[u32], ces: Vec<ConditionalEffect>) -> Operator {
        Operator {
            action: "o".into(),
            args: vec![],
            pre: pre.iter().map(|&f| FactId(f)).collect(),
            add: add.iter().map(|&f| FactId(f)).collect(),
            del: vec![],
            cond_effects: ces,
            cost: 1,
        }
    }

    #[test]
    fn chains_operators_and_conditional_effects() {
        // 0 -> 1 -> 2; operator 2 (pre 1) adds 3 when 2 holds; 4 needs 5,
        // which nothing adds.
        let ce = ConditionalEffect {
            condition: vec![FactId(2)],
            add: vec![FactId(3)],
            del: vec![],
        };
        let t = Task::from_parts(TaskParts {
            facts: ["a", "b", "c", "d", "e", "f"].map(fact).to_vec(),
            operators: vec![
                op(&[0], &[1], vec![]),
                op(&[1], &[2], vec![]),
                op(&[1], &[], vec![ce]),
                op(&[5], &[4], vec![]),
            ],
            init: vec![FactId(0)],
            goal: vec![FactId(3), FactId(4)],
            uses_action_costs: false,
            fact_var: Vec::new(),
            mutex_groups: Vec::new(),
        });
        let s = State::initial(&t);
        assert_eq!(
            reachable_facts(&t, s.as_ref()),
            [true, true, true, true, false, false]
        );
        assert_eq!(unreachable_goals(&t, s.as_ref()), [FactId(4)]);
    }

    #[test]
    fn operators_without_preconditions_fire_from_the_start() {
        let t = Task::from_parts(TaskParts {
            facts: ["a", "b"].map(fact).to_vec(),
            operators: vec![op(&[], &[1], vec![])],
            init: vec![],
            goal: vec![FactId(1)],
            uses_action_costs: false,
            fact_var: Vec::new(),
            mutex_groups: Vec::new(),
        });
        assert!(unreachable_goals(&t, State::initial(&t).as_ref()).is_empty());
    }
}
