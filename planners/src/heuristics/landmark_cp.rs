//! `landmark_cost_partitioning(lm_factory, cost_partitioning=uniform|optimal,
//! alm=true)`: the admissible landmark heuristic (Karpas & Domshlak 2009,
//! "Cost-Optimal Planning with Landmarks"), as Fast Downward computes it.
//!
//! The landmarks to achieve in a state are the *future* ones of
//! landmark_sum's path-dependent accounting (this heuristic keeps its
//! statuses in a [`LandmarkSum`] without preferred operators). A future
//! landmark must be achieved by one of its first achievers, or, if it is
//! *past* (achieved before and required again), by one of its possible
//! achievers. Every plan from the state applies, for each future landmark,
//! one of these achievers; so an operator's cost may be split between the
//! landmarks it achieves, and the sum over landmarks of the cheapest share
//! among their achievers is a lower bound on the remaining cost:
//!
//! - `uniform`: each operator's cost is split equally between the future
//!   landmarks it achieves. With `alm=true` (the default) a future
//!   landmark with a single achiever makes that operator an action
//!   landmark: its whole cost is counted once, and the landmarks it
//!   achieves are left out of the split (Fast Downward's three passes).
//! - `optimal`: the split that maximises the sum, a linear program with
//!   one variable per future landmark and one constraint per operator
//!   (`sum of the landmarks it achieves <= its cost`), solved by the
//!   simplex method of this file.
//!
//! h is the partitioned sum rounded up after subtracting 0.01 (Fast
//! Downward's guard against rounding errors); infinite when a future
//! landmark has no achiever or the natural orderings have a cycle.
//! Admissible and safe; not consistent (path-dependent). Gives no
//! preferred operators (Fast Downward's `pref=false`, the default). The
//! uniform split does not allocate in `evaluate`; the optimal one builds
//! its linear program per state, as Fast Downward does.
//!
//! The LP solver is ours rather than a crate's: the program is a packing
//! problem (`A x <= b` with `b >= 0` and `x >= 0`), whose slack basis is
//! feasible, so a textbook simplex without a first phase solves it, and
//! the planner library keeps its short dependency list.

use super::{HValue, Heuristic, LandmarkSum};
use crate::config::CostPartitioning;
use crate::landmarks::{LandmarkFactoryKind, LandmarkStats};
use crate::state::{StateId, StateRef};
use crate::task::{Cost, OpId, Task};

/// Fast Downward's `epsilon` before rounding the partitioned sum up.
const EPSILON: f64 = 0.01;
/// Tolerance of the simplex method's comparisons.
const LP_EPS: f64 = 1e-9;

/// See the module documentation.
pub struct LandmarkCostPartitioning {
    statuses: LandmarkSum,
    method: CostPartitioning,
    /// Per operator: its cost.
    costs: Vec<Cost>,
    /// Per landmark: its first and possible achievers.
    first: Vec<Vec<OpId>>,
    possible: Vec<Vec<OpId>>,
    current: Option<StateId>,
    /// Per operator: scratch counts and marks.
    achieved: Vec<u32>,
    action_lm: Vec<bool>,
    /// Per operator: its LP row in the current state, if it has one.
    row_of: Vec<Option<usize>>,
    /// The future landmarks of the evaluated state, with whether each is
    /// past.
    future: Vec<(usize, bool)>,
}

impl LandmarkCostPartitioning {
    /// Builds the landmark graph of `factory` for `task`; operator costs
    /// are `task`'s.
    pub fn new(
        task: &Task,
        factory: LandmarkFactoryKind,
        method: CostPartitioning,
    ) -> LandmarkCostPartitioning {
        let statuses = LandmarkSum::new(task, factory, false);
        let g = &statuses.landmarks().graph;
        let first = (0..g.len())
            .map(|i| g.landmark(i).first_achievers.clone())
            .collect();
        let possible = (0..g.len())
            .map(|i| g.landmark(i).possible_achievers.clone())
            .collect();
        let n = task.operators().len();
        LandmarkCostPartitioning {
            statuses,
            method,
            costs: task.operators().iter().map(|o| o.cost).collect(),
            first,
            possible,
            current: None,
            achieved: vec![0; n],
            action_lm: vec![false; n],
            row_of: vec![None; n],
            future: Vec::new(),
        }
    }

    /// Collects the future landmarks of state `id` in `self.future` as
    /// (landmark, past); false if one of them has no relevant achiever.
    fn collect_future(&mut self, id: StateId) -> bool {
        self.future.clear();
        for i in 0..self.first.len() {
            if self.statuses.is_future(id, i) {
                let past = self.statuses.is_past(id, i);
                if achievers(&self.first, &self.possible, i, past).is_empty() {
                    return false;
                }
                self.future.push((i, past));
            }
        }
        true
    }

    /// Fast Downward's uniform cost partitioning over `self.future`.
    fn uniform(&mut self, alm: bool) -> f64 {
        let (first, possible) = (&self.first, &self.possible);
        let achieved = &mut self.achieved;
        let action_lm = &mut self.action_lm;
        achieved.iter_mut().for_each(|c| *c = 0);
        action_lm.iter_mut().for_each(|m| *m = false);
        let mut action_cost = 0.0;
        for &(i, past) in &self.future {
            let ops = achievers(first, possible, i, past);
            if alm && ops.len() == 1 {
                let o = ops[0].index();
                if !action_lm[o] {
                    action_lm[o] = true;
                    action_cost += self.costs[o] as f64;
                }
            } else {
                for o in ops {
                    achieved[o.index()] += 1;
                }
            }
        }
        // Landmarks covered by an action landmark count for nothing more;
        // their achievers share their cost between fewer landmarks. (A
        // single achiever of an action landmark was never counted; the
        // wrapping subtraction mirrors Fast Downward's, and that count is
        // never read.)
        let mut cost = 0.0;
        for &(i, past) in &self.future {
            let ops = achievers(first, possible, i, past);
            if ops.iter().any(|o| action_lm[o.index()]) {
                for o in ops {
                    let c = &mut achieved[o.index()];
                    *c = c.wrapping_sub(1);
                }
            }
        }
        for &(i, past) in &self.future {
            let ops = achievers(first, possible, i, past);
            if ops.iter().any(|o| action_lm[o.index()]) {
                continue;
            }
            let share = ops
                .iter()
                .map(|o| self.costs[o.index()] as f64 / f64::from(achieved[o.index()]))
                .fold(f64::MAX, f64::min);
            cost += share;
        }
        action_cost + cost
    }

    /// The optimal cost partitioning over `self.future` (allocates its LP).
    fn optimal(&mut self) -> f64 {
        let mut rows: Vec<OpId> = Vec::new();
        for &(i, past) in &self.future {
            for &o in achievers(&self.first, &self.possible, i, past) {
                if self.row_of[o.index()].is_none() {
                    self.row_of[o.index()] = Some(rows.len());
                    rows.push(o);
                }
            }
        }
        let n = self.future.len();
        let mut a = vec![vec![0.0; n]; rows.len()];
        for (j, &(i, past)) in self.future.iter().enumerate() {
            for o in achievers(&self.first, &self.possible, i, past) {
                if let Some(r) = self.row_of[o.index()] {
                    a[r][j] = 1.0;
                }
            }
        }
        let b: Vec<f64> = rows.iter().map(|o| self.costs[o.index()] as f64).collect();
        for o in &rows {
            self.row_of[o.index()] = None;
        }
        max_packing(a, b)
    }
}

/// The relevant achievers of landmark `i`: its possible achievers if it is
/// `past` (achieved before, required again), its first achievers if not.
fn achievers<'a>(
    first: &'a [Vec<OpId>],
    possible: &'a [Vec<OpId>],
    i: usize,
    past: bool,
) -> &'a [OpId] {
    if past {
        &possible[i]
    } else {
        &first[i]
    }
}

/// The optimum of `max sum_j x_j` subject to `a x <= b`, `x >= 0`, for
/// `b >= 0` (so `x = 0` is feasible), by the simplex method on a condensed
/// tableau with Bland's rule (no cycling). Infinite if unbounded.
fn max_packing(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> f64 {
    let m = b.len();
    let n = a.first().map_or(0, |r| r.len());
    // Variables 0..n are the x_j, n..n+m the slacks. Row i reads
    // basic[i] = b[i] - sum_k a[i][k] * nonbasic[k]; the objective
    // z = z0 + sum_k d[k] * nonbasic[k].
    let mut nonbasic: Vec<usize> = (0..n).collect();
    let mut basic: Vec<usize> = (n..n + m).collect();
    let mut d = vec![1.0; n];
    let mut z0 = 0.0;
    loop {
        // Bland: the entering variable of smallest label among those that
        // improve z.
        let entering = (0..n)
            .filter(|&k| d[k] > LP_EPS)
            .min_by_key(|&k| nonbasic[k]);
        let Some(j) = entering else {
            return z0;
        };
        let mut leave: Option<(usize, f64)> = None;
        for i in 0..m {
            if a[i][j] > LP_EPS {
                let ratio = b[i] / a[i][j];
                let better = match leave {
                    None => true,
                    Some((r, best)) => {
                        ratio < best - LP_EPS || (ratio <= best + LP_EPS && basic[i] < basic[r])
                    }
                };
                if better {
                    leave = Some((i, ratio));
                }
            }
        }
        let Some((r, _)) = leave else {
            return f64::INFINITY;
        };
        let p = a[r][j];
        let pivot_row: Vec<f64> = a[r].iter().map(|v| v / p).collect();
        let br = b[r] / p;
        for i in 0..m {
            if i == r {
                continue;
            }
            let f = a[i][j];
            if f.abs() > 0.0 {
                for k in 0..n {
                    if k != j {
                        a[i][k] -= f * pivot_row[k];
                    }
                }
                a[i][j] = -f / p;
                b[i] -= f * br;
            }
        }
        let dj = d[j];
        for k in 0..n {
            if k != j {
                d[k] -= dj * pivot_row[k];
            }
        }
        d[j] = -dj / p;
        z0 += dj * br;
        a[r] = pivot_row;
        a[r][j] = 1.0 / p;
        b[r] = br;
        std::mem::swap(&mut basic[r], &mut nonbasic[j]);
    }
}

impl Heuristic for LandmarkCostPartitioning {
    fn name(&self) -> &'static str {
        "landmark_cost_partitioning"
    }

    fn evaluate(&mut self, state: StateRef<'_>, _want_preferred: bool) -> HValue {
        // The statuses' own evaluation registers the state (the initial
        // state when none was named) and reports the dead ends of a
        // natural cycle or of a landmark without achievers.
        if self.statuses.evaluate(state, false).is_dead_end() {
            return HValue::DeadEnd;
        }
        let id = self.current.unwrap_or(StateId(0));
        if !self.collect_future(id) {
            return HValue::DeadEnd;
        }
        let h = match self.method {
            CostPartitioning::Uniform { alm } => self.uniform(alm),
            CostPartitioning::Optimal => self.optimal(),
        };
        if !h.is_finite() {
            return HValue::DeadEnd;
        }
        HValue::Finite((h - EPSILON).ceil().max(0.0) as Cost)
    }

    fn is_path_dependent(&self) -> bool {
        true
    }

    fn landmark_stats(&self) -> Option<LandmarkStats> {
        self.statuses.landmark_stats()
    }

    fn set_state_id(&mut self, id: StateId) {
        self.current = Some(id);
        self.statuses.set_state_id(id);
    }

    fn notify_initial(&mut self, id: StateId, state: StateRef<'_>) {
        self.current = Some(id);
        self.statuses.notify_initial(id, state);
    }

    fn notify_transition(
        &mut self,
        parent: StateId,
        parent_state: StateRef<'_>,
        op: OpId,
        child: StateId,
        child_state: StateRef<'_>,
    ) {
        self.current = Some(child);
        self.statuses
            .notify_transition(parent, parent_state, op, child, child_state);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::landmarks::testing::{truck_and_package, two_ways};
    use crate::state::State;

    fn initial_h(task: &Task, method: CostPartitioning) -> HValue {
        let mut h =
            LandmarkCostPartitioning::new(task, LandmarkFactoryKind::RHW_REASONABLE, method);
        let s = State::initial(task);
        h.notify_initial(StateId(0), s.as_ref());
        h.evaluate(s.as_ref(), false)
    }

    #[test]
    fn hand_tasks_get_their_optimal_cost_from_the_initial_state() {
        let methods = [
            CostPartitioning::Uniform { alm: true },
            CostPartitioning::Uniform { alm: false },
            CostPartitioning::Optimal,
        ];
        for method in methods {
            // Truck: (at p b), (in p t) and (at t b) are future, each with
            // one first achiever (unload-b, load-a, drive-ab) of cost 1.
            assert_eq!(initial_h(&truck_and_package(), method), HValue::Finite(3));
            // Two ways: (g) (finish-1 or finish-2) and the disjunctive
            // (x 1)|(x 2) (prepare-1 or prepare-2); each operator achieves
            // one of them, so each landmark gets a whole cost of 1.
            assert_eq!(initial_h(&two_ways(), method), HValue::Finite(2));
        }
    }

    #[test]
    fn the_simplex_solves_small_packing_programs() {
        // max x + y, x + y <= 3, x <= 2: 3.
        let v = max_packing(vec![vec![1.0, 1.0], vec![1.0, 0.0]], vec![3.0, 2.0]);
        assert!((v - 3.0).abs() < 1e-9, "{v}");
        // Three landmarks, each pair shares an operator of cost 2: the
        // best split gives each landmark 1, total 3 (uniform gives 3 too).
        let pairs = vec![
            vec![1.0, 1.0, 0.0],
            vec![0.0, 1.0, 1.0],
            vec![1.0, 0.0, 1.0],
        ];
        let v = max_packing(pairs, vec![2.0, 2.0, 2.0]);
        assert!((v - 3.0).abs() < 1e-9, "{v}");
        // A landmark achieved only by a cost-0 operator adds nothing;
        // x0 alone <= 5 gives 5.
        let v = max_packing(vec![vec![1.0, 0.0], vec![0.0, 1.0]], vec![5.0, 0.0]);
        assert!((v - 5.0).abs() < 1e-9, "{v}");
        // No landmark: 0.
        assert_eq!(max_packing(vec![], vec![]), 0.0);
    }
}
