//! `ff()`: the FF heuristic of Hoffmann & Nebel (2001), "The FF planning
//! system: fast plan generation through heuristic search", JAIR 14, in Fast
//! Downward's h-add-based form.
//!
//! FF extracts a relaxed plan and counts its cost. Where FF itself extracts
//! the plan from a relaxed planning graph, Fast Downward (and we) follow
//! best supporters of the additive heuristic (Bonet & Geffner 2001):
//! 1. run the h-add exploration of [`super::relaxed`], remembering for each
//!    fact the relaxed operator that gave it its cost (ties keep the first);
//! 2. mark backwards from the goal: a marked fact marks its best
//!    supporter's preconditions, and the supporter's task operator joins
//!    the relaxed plan;
//! 3. h = the sum of the costs of the relaxed plan's operators, each
//!    operator counted once even if several of its effects were used
//!    (this is where FF beats h-add's double counting).
//!
//! Which supporter wins a tie decides the relaxed plan, so FF's value
//! depends on the order in which facts of equal cost settle (the test
//! `equal_cost_supporters_go_to_the_fact_settled_first` shows such a tie).
//! That order follows the task's fact numbering, which the grounder makes
//! Fast Downward's (`ground::sas_order`), so our values are its values: on
//! the 17 IPC tasks and 13 scenarios of the comparison run, lazy greedy
//! search with FF expands the same states as Fast Downward's.
//!
//! Helpful actions (preferred operators) are the relaxed plan's operators
//! that are applicable in the state. As in Fast Downward, an operator
//! counts only if it was marked through a relaxed operator whose
//! preconditions all cost 0, i.e. hold in the state; with zero-cost
//! operators that test is weaker than applicability, so applicability is
//! checked as well. An operator marked only through a conditional effect
//! whose condition does not hold yet is therefore not preferred: applying
//! it now would not produce the effect the relaxed plan relies on.
//!
//! - admissible: no; consistent: no; safe: yes (a dead end means the goal
//!   is unreachable even ignoring deletes);
//! - preferred operators: yes, sorted by [`OpId`] without duplicates.

use super::relaxed::{Combine, Exploration, RelaxedTask, INF, NONE};
use super::{HValue, Heuristic};
use crate::state::StateRef;
use crate::task::{Cost, OpId, Task};

/// The FF heuristic (see the module documentation).
#[derive(Clone, Debug)]
pub struct Ff<'t> {
    task: &'t Task,
    rt: RelaxedTask,
    ex: Exploration,
    /// Marks of the current evaluation are equal to `stamp`, so resetting
    /// them is a counter increment.
    stamp: u32,
    fact_mark: Vec<u32>,
    op_mark: Vec<u32>,
    preferred_mark: Vec<u32>,
    stack: Vec<u32>,
    relaxed_plan: Vec<OpId>,
    preferred: Vec<OpId>,
}

impl<'t> Ff<'t> {
    /// The heuristic for `task`.
    pub fn new(task: &'t Task) -> Ff<'t> {
        let rt = RelaxedTask::new(task);
        let ex = Exploration::new(&rt);
        let (nf, no) = (rt.num_facts(), task.operators().len());
        Ff {
            task,
            ex,
            stamp: 0,
            fact_mark: vec![0; nf],
            op_mark: vec![0; no],
            preferred_mark: vec![0; no],
            stack: Vec::with_capacity(nf),
            relaxed_plan: Vec::with_capacity(no),
            preferred: Vec::with_capacity(no),
            rt,
        }
    }

    /// The relaxed plan of the last evaluation (the operators marked by
    /// following best supporters back from the goal), in marking order;
    /// empty after a dead end.
    pub fn relaxed_plan(&self) -> &[OpId] {
        &self.relaxed_plan
    }

    fn next_stamp(&mut self) -> u32 {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            // Once every 2^32 evaluations: old marks could alias.
            self.fact_mark.fill(0);
            self.op_mark.fill(0);
            self.preferred_mark.fill(0);
            self.stamp = 1;
        }
        self.stamp
    }

    /// Marks the relaxed plan after an exploration that reached the goal
    /// and returns its cost.
    fn mark(&mut self, state: StateRef<'_>, want_preferred: bool) -> Cost {
        let stamp = self.next_stamp();
        let mut h: Cost = 0;
        for &g in self.rt.goal() {
            if self.fact_mark[g as usize] != stamp {
                self.fact_mark[g as usize] = stamp;
                self.stack.push(g);
            }
        }
        while let Some(f) = self.stack.pop() {
            let r = self.ex.supporter(f);
            if r == NONE {
                continue; // true in the state
            }
            for &p in self.rt.pre(r) {
                if self.fact_mark[p as usize] != stamp {
                    self.fact_mark[p as usize] = stamp;
                    self.stack.push(p);
                }
            }
            let Some(o) = self.rt.origin(r) else { continue };
            if self.op_mark[o.index()] != stamp {
                self.op_mark[o.index()] = stamp;
                self.relaxed_plan.push(o);
                h = super::relaxed::add_costs(h, self.rt.cost(r));
            }
            if want_preferred
                && self.preferred_mark[o.index()] != stamp
                && self.ex.pre_cost(r) == 0
                && state.contains_all(&self.task.operator(o).pre)
            {
                self.preferred_mark[o.index()] = stamp;
                self.preferred.push(o);
            }
        }
        self.preferred.sort_unstable();
        h
    }
}

impl Heuristic for Ff<'_> {
    fn name(&self) -> &'static str {
        "ff"
    }

    fn evaluate(&mut self, state: StateRef<'_>, want_preferred: bool) -> HValue {
        self.relaxed_plan.clear();
        self.preferred.clear();
        if self.ex.run(&self.rt, state, Combine::Sum) == INF {
            return HValue::DeadEnd;
        }
        HValue::Finite(self.mark(state, want_preferred))
    }

    fn preferred_operators(&self) -> &[OpId] {
        &self.preferred
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::heuristics::testing::*;
    use crate::state::State;
    use crate::task::FactId;

    /// h, the relaxed plan sorted, and the preferred operators.
    fn ff(t: &Task) -> (HValue, Vec<u32>, Vec<u32>) {
        let mut h = Ff::new(t);
        let v = h.evaluate(State::initial(t).as_ref(), true);
        let mut plan: Vec<u32> = h.relaxed_plan().iter().map(|o| o.0).collect();
        plan.sort();
        (
            v,
            plan,
            h.preferred_operators().iter().map(|o| o.0).collect(),
        )
    }

    #[test]
    fn chain_and_fork_plans_all_three() {
        // Supporters: c <- o2, d <- o3, b <- o1: plan {o1, o2, o3}, cost 3.
        // o1 and o2 need only a, which holds: both are helpful.
        assert_eq!(
            ff(&chain_and_fork()),
            (HValue::Finite(3), vec![0, 1, 2], vec![0, 1])
        );
    }

    #[test]
    fn shared_prefix_follows_hadd_supporters() {
        // h-add: g1 costs 2 via o3 (3 via o2), so g1 <- o3, g2 <- o4,
        // g3 <- o5, p <- o1: plan {o1, o3, o4, o5}, cost 2 + 2 + 1 + 1 = 6,
        // one more than optimal. Applicable in {a}: o1 and o3.
        assert_eq!(
            ff(&shared_prefix()),
            (HValue::Finite(6), vec![0, 2, 3, 4], vec![0, 2])
        );
    }

    #[test]
    fn a_dead_end_has_no_plan_and_no_preferred_operators() {
        assert_eq!(ff(&dead_end()), (HValue::DeadEnd, vec![], vec![]));
    }

    #[test]
    fn an_operator_used_for_two_effects_counts_once() {
        // Goal {b, g}: b <- o1 (a -> b), g <- o1' ({a, c} -> g), c <- o2.
        // Plan {o1, o2}: 2 (h-add counts o1 twice: 3). o1 is marked through
        // a -> b, whose preconditions hold: both operators are helpful.
        assert_eq!(
            ff(&conditional(&[1, 3])),
            (HValue::Finite(2), vec![0, 1], vec![0, 1])
        );
    }

    #[test]
    fn a_conditional_effect_whose_condition_is_false_is_not_helpful() {
        // Goal {g}: g <- o1' ({a, c} -> g), c <- o2. o1 is applicable, but
        // it is marked only through o1', whose precondition c costs 1:
        // applying o1 now would not add g. Only o2 is helpful.
        assert_eq!(
            ff(&conditional(&[3])),
            (HValue::Finite(2), vec![0, 1], vec![1])
        );
    }

    #[test]
    fn zero_cost_operators_are_helpful_only_when_applicable() {
        // h <- o3, g <- o2, b <- o1: cost 0 + 1 + 0 = 1. o2's precondition b
        // costs 0 (reached by the zero-cost o1) but does not hold, so only o1
        // is helpful.
        assert_eq!(
            ff(&zero_cost()),
            (HValue::Finite(1), vec![0, 1, 2], vec![0])
        );
    }

    #[test]
    fn operators_without_preconditions_are_helpful() {
        // g <- o3, b <- o1, c <- o2: 2 + 1 + 1 = 4; o1 and o2 apply in {a}.
        assert_eq!(
            ff(&no_preconditions()),
            (HValue::Finite(4), vec![0, 1, 2], vec![0, 1])
        );
    }

    /// Two arms each hold a block; block o must end up on table A and on
    /// table B (two goal facts, as `on-table` and `at ?b table4` in the
    /// large warehouse). One arm reaches A and B, the other only A. Facts:
    /// 0 = arm 1 holds x, 1 = arm 2 holds y, 2/3 = arm 1/2 empty, 4/5 =
    /// arm 1/2 holds o, 6 = o on A, 7 = o on B; init {0, 1}, goal {6, 7}.
    /// `versatile` is the arm (1 or 2) that reaches both tables.
    fn two_arms(versatile: u32) -> Task {
        let mut ops = vec![
            op("put1", &[0], &[2], &[0], 1),
            op("put2", &[1], &[3], &[1], 1),
            op("take1", &[2], &[4], &[2], 1),
            op("take2", &[3], &[5], &[3], 1),
            op("downA1", &[4], &[6], &[4], 1),
            op("downA2", &[5], &[6], &[5], 1),
        ];
        let holds = if versatile == 1 { 4 } else { 5 };
        ops.push(op("downB", &[holds], &[7], &[holds], 1));
        task(8, ops, &[0, 1], &[6, 7])
    }

    #[test]
    fn equal_cost_supporters_go_to_the_fact_settled_first() {
        // Both "arm holds o" facts cost 2 and both down operators give
        // "o on A" cost 3: the tie goes to the arm whose fact settles
        // first. The state's facts are pushed in increasing order (0, then
        // 1) and equal costs leave the queue last in first out, so 1
        // settles first: put2 fires first, "arm 2 empty" is pushed first
        // and, popped last in the cost-1 bucket, makes take2 fire last:
        // "arm 2 holds o" is pushed last at cost 2 and settles first. Arm 2
        // supports "o on A".
        //
        // With arm 2 the versatile one, B is reached by arm 2 too: put2,
        // take2, downA2, downB = 4, the optimal relaxed plan. Renaming the
        // arms, so that arm 1 is the versatile one, gives 6 (two puts, two
        // takes, downA2, downB): the value depends on the numbering alone.
        // This is why the grounder numbers facts as Fast Downward does
        // (`ground::sas_order`): with its numbering our values are its
        // values.
        assert_eq!(
            ff(&two_arms(2)),
            (HValue::Finite(4), vec![1, 3, 5, 6], vec![1])
        );
        assert_eq!(
            ff(&two_arms(1)),
            (HValue::Finite(6), vec![0, 1, 2, 3, 5, 6], vec![0, 1])
        );
    }

    #[test]
    fn preferred_operators_are_computed_only_on_request_and_reset() {
        let t = chain_and_fork();
        let mut h = Ff::new(&t);
        let init = State::initial(&t);
        assert_eq!(h.evaluate(init.as_ref(), false), HValue::Finite(3));
        assert!(h.preferred_operators().is_empty());
        assert_eq!(h.evaluate(init.as_ref(), true), HValue::Finite(3));
        assert_eq!(h.preferred_operators(), &[OpId(0), OpId(1)]);
        // In {b, c} only d is missing: plan {o3}, helpful {o3}.
        let b_c = State::from_facts(4, &[FactId(1), FactId(2)]);
        assert_eq!(h.evaluate(b_c.as_ref(), true), HValue::Finite(1));
        assert_eq!(h.relaxed_plan(), &[OpId(2)]);
        assert_eq!(h.preferred_operators(), &[OpId(2)]);
        // A goal state: empty plan.
        let goal = State::from_facts(4, &[FactId(2), FactId(3)]);
        assert_eq!(h.evaluate(goal.as_ref(), true), HValue::Finite(0));
        assert!(h.relaxed_plan().is_empty() && h.preferred_operators().is_empty());
    }
}
