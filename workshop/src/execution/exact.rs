//! The shortest schedule of a plan: an exact branch and bound over every
//! order the plan's partial order allows and over every arm that can do each
//! move, with a lower bound that it proves or reports.
//!
//! **What may change.** A plan's steps keep their blocks and zones; what the
//! scheduler chooses is when each step acts and which arm does each *move*
//! (a grasp and the placing action that ends it, see
//! [`super::schedule`]). A move can go to any arm that reaches both of its
//! zones; a move of a block held at the start or still held at the end keeps
//! its arm, and so does every step of a travelling arm (its steps depend on
//! where it is) and of a two-gripper arm (its grasps and places need not
//! alternate). A travelling arm's moves and a two-gripper arm's steps are
//! *solo* steps: they keep their arm and leave what the search tracks of
//! the arm's gripper unchanged; a move's order comes from the travel facts
//! of the block order, and a two-gripper arm's steps keep their plan order.
//!
//! **The rules of a schedule** (the time model of [`super::schedule`]:
//! each step lasts its duration, which for a block action depends on the
//! arm that does it):
//! - the *block order*: step `j` starts after step `i` has ended when `i`
//!   comes first in the plan and the two interfere on a fact about blocks (the
//!   interference of [`super::schedule::interference`] over every fact but
//!   `arm-empty` and `holding`); a move's placing action starts after its
//!   grasp has ended;
//! - an arm does one action at a time and holds one block at a time: it
//!   grasps only when its gripper is empty, and the next action after a
//!   grasp is the move's placing action (possibly after waiting);
//! - at most one arm works in a zone at a time;
//! - the arms on one rail keep their order and leave room for each other
//!   ([`crate::world::rail`]).
//!
//! Every schedule that keeps these rules, read in time order, is a valid
//! plan of the same cost that reaches the same arrangement: the block facts
//! keep the producers and protections of the original plan, and each arm
//! alternates empty and holding exactly as the `arm-empty`/`holding` facts
//! require. The greedy scheduler of [`super::schedule`] keeps them too, so
//! it gives the first upper bound.
//!
//! **The lower bound** ([`lower_bound`]) counts each step at its shortest
//! duration over the arms that may do it, and is the largest of: the
//! longest chain of the block order (critical path, in time units), the
//! busiest zone's total time, and the time each group of arms must work
//! divided by the group's size (for every set of arms that is the only one
//! able to do some moves, those moves' time over the set's size, rounded
//! up; the set of all arms gives the plan's total time over the number of
//! arms). With unit durations these are step counts.
//!
//! **The search** tries makespans from the lower bound up: for a makespan
//! `T`, a depth-first search walks over *decision epochs*: time 0 and each
//! time a running step ends (some shortest schedule starts every step at
//! such a time: shifting a step earlier until it meets an end never breaks
//! a rule). At an epoch it chooses a set of ready steps (their predecessors
//! have ended) to start, with an arm for each grasp, that keeps the rules
//! together with the steps still running, then moves to the next end. The
//! set may be empty only while some step runs. A state (steps started,
//! what each arm holds, the time, the running steps and their ends) that
//! failed for `T` is remembered and not searched again; a partial schedule
//! is cut when some step's earliest start plus the chain after it, a
//! zone's remaining time or the arms' remaining work exceeds `T`. Arms with
//! the same reach and time factor, an empty gripper and no grasp pinned to
//! them are interchangeable, so only the first of them is tried for a
//! grasp. With unit durations every epoch is the next time step and
//! nothing runs across one. The first makespan that succeeds is optimal. At the deadline the search stops with the best schedule found
//! and the bound proved so far.
//!
//! Plans of more than 128 steps are not searched: they get the greedy
//! schedule and the lower bound.

use std::collections::HashSet;
use std::time::Instant;

use crate::world::{ArmId, Fact, Operation, Workspace, ZoneId};

use super::schedule::{interference_over, with_arm, Schedule};

/// The largest plan the exact search takes on (its sets of steps are
/// 128-bit masks).
pub const MAX_EXACT_STEPS: usize = 128;

/// A schedule with its proof status.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExactSchedule {
    /// The plan's steps in time order, each with the arm that does it.
    pub ops: Vec<Operation>,
    /// The schedule of [`ExactSchedule::ops`].
    pub schedule: Schedule,
    /// A proved lower bound on the makespan of any schedule of the plan.
    pub lower_bound: usize,
    /// Whether [`ExactSchedule::schedule`] is proved shortest (its makespan
    /// equals [`ExactSchedule::lower_bound`]).
    pub optimal: bool,
    /// The makespan of the greedy schedule the search started from
    /// ([`Schedule::best_of`]).
    pub greedy_makespan: usize,
}

/// The plan's structure as the search sees it.
struct Problem {
    n: usize,
    ops: Vec<Operation>,
    /// Per step: the steps that must act before it, as a mask.
    preds: Vec<u128>,
    /// Per step: the longest chain of the block order that starts with it,
    /// in time units at the shortest durations.
    tail: Vec<usize>,
    /// `dur[i][a]`: how long step `i` takes when arm `a` does it.
    dur: Vec<Vec<usize>>,
    /// Per step: its shortest duration over the arms that may do it.
    min_dur: Vec<usize>,
    /// Per step: its move.
    move_of: Vec<usize>,
    /// Per move: the arms that can do it.
    capable: Vec<Vec<ArmId>>,
    /// Per step: whether it is its move's grasp.
    is_grasp: Vec<bool>,
    /// Per arm: the move whose block it holds at the start.
    held_at_start: Vec<Option<usize>>,
    /// Per arm: its reach, for the interchangeability of arms.
    reach: Vec<Vec<ZoneId>>,
    /// Per arm: its time factor, for the interchangeability of arms.
    factor: Vec<u64>,
    /// Per step: whether it is a solo step (see the module documentation).
    solo: Vec<bool>,
    /// Per arm: whether a grasp is pinned to it (a block it still holds at
    /// the end), which makes it unlike every other arm.
    pinned: Vec<bool>,
    zones: usize,
    /// The workspace, for its rails ([`crate::world::rail`]).
    ws: Workspace,
}

/// Whether the fact is about an arm's gripper rather than about blocks.
fn is_gripper_fact(f: &Fact) -> bool {
    matches!(f, Fact::ArmEmpty(_) | Fact::Holding(..))
}

/// Whether `later` must act after `earlier` because of a fact about blocks.
fn block_interference(ws: &Workspace, earlier: &Operation, later: &Operation) -> bool {
    interference_over(Some(ws), earlier, later, |f| !is_gripper_fact(f)).is_some()
}

impl Problem {
    fn new(ws: &Workspace, ops: &[Operation]) -> Problem {
        let n = ops.len();
        let moves = super::schedule::moves(ops);
        let mut move_of = vec![0; n];
        let mut is_grasp = vec![false; n];
        let mut preds = vec![0u128; n];
        let arms = ws.arms().len();
        let mut held_at_start = vec![None; arms];
        let mut pinned = vec![false; arms];
        let mut capable = Vec::with_capacity(moves.len());
        for (m, mv) in moves.iter().enumerate() {
            if let Some(g) = mv.grasp {
                move_of[g] = m;
                is_grasp[g] = true;
            } else {
                held_at_start[mv.arm.index()] = Some(m);
            }
            if let Some(p) = mv.place {
                move_of[p] = m;
            }
            if let (Some(g), Some(p)) = (mv.grasp, mv.place) {
                preds[p] |= 1 << g;
                capable.push(capable_arms(ws, &ops[g], &ops[p], mv.arm));
            } else {
                capable.push(vec![mv.arm]);
                if mv.grasp.is_some() {
                    pinned[mv.arm.index()] = true;
                }
            }
        }
        for j in 0..n {
            for i in 0..j {
                if block_interference(ws, &ops[i], &ops[j]) {
                    preds[j] |= 1 << i;
                }
            }
        }
        // A two-gripper arm's steps keep their plan order (its grippers'
        // load is not tracked by the search, and the greedy schedule keeps
        // that order too).
        let mut last_of_arm: Vec<Option<usize>> = vec![None; arms];
        for (j, op) in ops.iter().enumerate() {
            let a = op.arm().index();
            if ws.two_grippers(op.arm()) {
                if let Some(i) = last_of_arm[a] {
                    preds[j] |= 1 << i;
                }
                last_of_arm[a] = Some(j);
            }
        }
        let (dur, min_dur, tail) = timing(ws, ops, &preds);
        let solo = ops
            .iter()
            .map(|op| op.is_move() || ws.two_grippers(op.arm()))
            .collect();
        Problem {
            n,
            ops: ops.to_vec(),
            solo,
            preds,
            tail,
            dur,
            min_dur,
            move_of,
            capable,
            is_grasp,
            held_at_start,
            reach: ws.arms().iter().map(|a| a.reach.clone()).collect(),
            factor: ws.arms().iter().map(|a| a.duration).collect(),
            pinned,
            zones: ws.zones().len(),
            ws: ws.clone(),
        }
    }

    fn all(&self) -> u128 {
        if self.n == 128 {
            u128::MAX
        } else {
            (1u128 << self.n) - 1
        }
    }
}

/// The arms that can do the move of `grasp` and `place`, planned for
/// `arm`: every arm that reaches both zones, except that a move of a
/// travelling or two-gripper arm keeps its arm and no move goes to one.
fn capable_arms(ws: &Workspace, grasp: &Operation, place: &Operation, arm: ArmId) -> Vec<ArmId> {
    let fixed = |a: ArmId| ws.travels(a) || ws.two_grippers(a);
    if fixed(arm) {
        return vec![arm];
    }
    ws.arms()
        .iter()
        .filter(|a| !fixed(a.id) && a.can_reach(grasp.zone()) && a.can_reach(place.zone()))
        .map(|a| a.id)
        .collect()
}

/// Per step of `ops` with predecessor masks `preds`: its duration by each
/// arm, its shortest duration, and the chain after it at shortest
/// durations.
fn timing(ws: &Workspace, ops: &[Operation], preds: &[u128]) -> TimingOf {
    let n = ops.len();
    let min_dur = min_durations(ws, ops);
    let mut tail = min_dur.clone();
    for i in (0..n).rev() {
        for j in i + 1..n {
            if preds[j] >> i & 1 == 1 {
                tail[i] = tail[i].max(tail[j] + min_dur[i]);
            }
        }
    }
    let dur = ops
        .iter()
        .map(|op| {
            ws.arms()
                .iter()
                .map(|a| time_units(ws.duration(&with_arm(op, a.id))))
                .collect()
        })
        .collect();
    (dur, min_dur, tail)
}

/// What [`timing`] returns: durations by arm, shortest durations, tails.
type TimingOf = (Vec<Vec<usize>>, Vec<usize>, Vec<usize>);

/// A duration in time units as a `usize`.
fn time_units(d: u64) -> usize {
    usize::try_from(d).unwrap_or(usize::MAX)
}

/// Per step of `ops`: its shortest duration over the arms that may do it
/// (every capable arm of its move; its own arm for a step that keeps it).
fn min_durations(ws: &Workspace, ops: &[Operation]) -> Vec<usize> {
    let mut out: Vec<usize> = ops.iter().map(|op| time_units(ws.duration(op))).collect();
    for mv in super::schedule::moves(ops) {
        let (Some(g), Some(p)) = (mv.grasp, mv.place) else {
            continue;
        };
        for s in [g, p] {
            out[s] = capable_arms(ws, &ops[g], &ops[p], mv.arm)
                .iter()
                .map(|&a| time_units(ws.duration(&with_arm(&ops[s], a))))
                .min()
                .unwrap_or(out[s]);
        }
    }
    out
}

/// A proved lower bound on the makespan of any schedule of `ops` (see the
/// module documentation).
pub fn lower_bound(ws: &Workspace, ops: &[Operation]) -> usize {
    if ops.len() > MAX_EXACT_STEPS {
        // The chain bound needs the block order; the load bounds do not.
        return load_bound(ws, ops);
    }
    Problem::new(ws, ops).lower_bound(ws)
}

impl Problem {
    /// [`lower_bound`] of this problem's plan: the longest chain of the
    /// block order, or a load bound.
    fn lower_bound(&self, ws: &Workspace) -> usize {
        let chain = self.tail.iter().copied().max().unwrap_or(0);
        chain.max(load_bound(ws, &self.ops))
    }
}

/// The zone and arm-group load bounds.
fn load_bound(ws: &Workspace, ops: &[Operation]) -> usize {
    let min_dur = min_durations(ws, ops);
    let mut per_zone = vec![0usize; ws.zones().len()];
    for (op, d) in ops.iter().zip(&min_dur) {
        per_zone[op.zone().index()] += d;
    }
    let zone = per_zone.into_iter().max().unwrap_or(0);
    // Steps per set of capable arms; a set's steps go to its arms only.
    let moves = super::schedule::moves(ops);
    let mut groups: Vec<(Vec<ArmId>, usize)> = Vec::new();
    for mv in &moves {
        let steps: usize = [mv.grasp, mv.place]
            .iter()
            .flatten()
            .map(|&s| min_dur[s])
            .sum();
        let arms: Vec<ArmId> = match (mv.grasp, mv.place) {
            (Some(g), Some(p)) => capable_arms(ws, &ops[g], &ops[p], mv.arm),
            _ => vec![mv.arm],
        };
        match groups.iter_mut().find(|(a, _)| *a == arms) {
            Some((_, s)) => *s += steps,
            None => groups.push((arms, steps)),
        }
    }
    // A set of arms must do every step whose capable set it contains.
    let mut arm_bound = 0;
    for (arms, _) in &groups {
        let steps: usize = groups
            .iter()
            .filter(|(other, _)| other.iter().all(|a| arms.contains(a)))
            .map(|(_, s)| s)
            .sum();
        arm_bound = arm_bound.max(steps.div_ceil(arms.len().max(1)));
    }
    let total: usize = min_dur.iter().sum();
    let all_arms = total.div_ceil(ws.arms().len().max(1));
    zone.max(arm_bound).max(all_arms)
}

/// The key of a search state: steps started, the time, what each arm
/// holds, and the running steps with their ends and arms.
type StateKey = (u128, usize, Vec<Option<usize>>, Vec<(usize, usize, ArmId)>);

/// The search for one makespan.
struct Search<'a> {
    p: &'a Problem,
    makespan: usize,
    failed: HashSet<StateKey>,
    deadline: Option<Instant>,
    nodes: u64,
    out_of_time: bool,
    /// The chosen (step, arm) sets on the current path, each with the
    /// epoch at which its steps start.
    path: Vec<(usize, Vec<(usize, ArmId)>)>,
    /// Per arm: the move whose block it holds now.
    holding: Vec<Option<usize>>,
    /// Per step: its end, once started.
    end: Vec<usize>,
    /// Per step: the arm that does it, once started.
    arm_of: Vec<ArmId>,
    /// The (step, arm) pairs chosen so far for the epoch being filled.
    chosen: Vec<(usize, ArmId)>,
}

impl Search<'_> {
    /// The steps of `done` still running at time `t`.
    fn running(&self, done: u128, t: usize) -> Vec<usize> {
        (0..self.p.n)
            .filter(|&i| done >> i & 1 == 1 && self.end[i] > t)
            .collect()
    }

    /// Whether the steps not in `done` can still finish by the makespan
    /// when the next epoch is `t`.
    fn can_finish(&self, done: u128, t: usize, running: &[usize]) -> bool {
        let p = self.p;
        let left = self.makespan.saturating_sub(t);
        let mut est = vec![0usize; p.n];
        let mut zone_load = vec![0usize; p.zones];
        let mut remaining = 0;
        for &k in running {
            zone_load[p.ops[k].zone().index()] += self.end[k] - t;
            remaining += self.end[k] - t;
        }
        for i in 0..p.n {
            if done >> i & 1 == 1 {
                continue;
            }
            remaining += p.min_dur[i];
            zone_load[p.ops[i].zone().index()] += p.min_dur[i];
            let mut e = t;
            let mut preds = p.preds[i];
            while preds != 0 {
                let k = preds.trailing_zeros() as usize;
                preds &= preds - 1;
                e = e.max(if done >> k & 1 == 1 {
                    self.end[k]
                } else {
                    est[k] + p.min_dur[k]
                });
            }
            est[i] = e;
            if e + p.tail[i] > self.makespan {
                return false;
            }
        }
        zone_load.iter().all(|&z| z <= left) && remaining <= left * p.reach.len()
    }

    /// Fills the epoch `t` onwards.
    fn fill(&mut self, done: u128, t: usize) -> bool {
        if done == self.p.all() {
            return true;
        }
        let running = self.running(done, t);
        if t >= self.makespan || !self.can_finish(done, t, &running) {
            return false;
        }
        self.nodes += 1;
        if self.nodes.is_multiple_of(1024) && self.deadline.is_some_and(|d| Instant::now() >= d) {
            self.out_of_time = true;
        }
        if self.out_of_time {
            return false;
        }
        let ends: Vec<(usize, usize, ArmId)> = running
            .iter()
            .map(|&k| (k, self.end[k], self.arm_of[k]))
            .collect();
        let key = (done, t, self.holding.clone(), ends);
        if self.failed.contains(&key) {
            return false;
        }
        let p = self.p;
        let mut ready: Vec<usize> = (0..p.n)
            .filter(|&i| {
                let mut preds = p.preds[i];
                if done >> i & 1 == 1 || preds & !done != 0 {
                    return false;
                }
                while preds != 0 {
                    let k = preds.trailing_zeros() as usize;
                    preds &= preds - 1;
                    if self.end[k] > t {
                        return false;
                    }
                }
                true
            })
            .collect();
        // Steps with the longest chain after them first: they are the ones
        // a short schedule cannot delay.
        ready.sort_by_key(|&i| std::cmp::Reverse(p.tail[i]));
        // The running steps keep their arms and zones busy.
        let used = running.iter().fold((0u64, 0u64), |(a, z), &k| {
            (
                a | 1 << self.arm_of[k].index(),
                z | 1 << p.ops[k].zone().index(),
            )
        });
        let chosen = std::mem::replace(
            &mut self.chosen,
            running.iter().map(|&k| (k, self.arm_of[k])).collect(),
        );
        let found = self.choose(&ready, 0, done, t, used, running.len());
        self.chosen = chosen;
        if found {
            return true;
        }
        if !self.out_of_time {
            self.failed.insert(key);
        }
        false
    }

    /// Chooses, from `ready[k..]`, more steps to start at epoch `t` (the
    /// arms and zones busy at `t` are the masks of `used`; the first
    /// `running` entries of `chosen` are the steps still running), then goes
    /// on to the next epoch.
    fn choose(
        &mut self,
        ready: &[usize],
        k: usize,
        done: u128,
        t: usize,
        used: (u64, u64),
        running: usize,
    ) -> bool {
        let p = self.p;
        let (arms_used, zones_used) = used;
        if k == ready.len() {
            return self.start_chosen(done, t, running);
        }
        let i = ready[k];
        let zone = p.ops[i].zone().index();
        if zones_used >> zone & 1 == 0 {
            let m = p.move_of[i];
            let candidates: Vec<ArmId> = if p.solo[i] {
                let arm = p.ops[i].arm();
                if arms_used >> arm.index() & 1 == 0 {
                    vec![arm]
                } else {
                    Vec::new()
                }
            } else if p.is_grasp[i] {
                self.free_arms(m, arms_used)
            } else {
                // The arm that holds the move's block places it.
                (0..self.holding.len())
                    .filter(|&a| self.holding[a] == Some(m) && arms_used >> a & 1 == 0)
                    .map(|a| ArmId(a as u32))
                    .collect()
            };
            for arm in candidates {
                if t + p.dur[i][arm.index()] > self.makespan || !self.rails_allow(i, arm) {
                    continue;
                }
                self.chosen.push((i, arm));
                let used = (arms_used | 1 << arm.index(), zones_used | 1 << zone);
                let ok = self.choose(ready, k + 1, done, t, used, running);
                self.chosen.pop();
                if ok {
                    return true;
                }
                if self.out_of_time {
                    return false;
                }
            }
        }
        self.choose(ready, k + 1, done, t, used, running)
    }

    /// Starts the steps chosen after the first `running` entries of
    /// `chosen` at epoch `t` and goes on to the next epoch: the first end
    /// after `t`.
    fn start_chosen(&mut self, done: u128, t: usize, running: usize) -> bool {
        let p = self.p;
        let new: Vec<(usize, ArmId)> = self.chosen[running..].to_vec();
        if new.is_empty() && running == 0 {
            return false;
        }
        let now = new.iter().fold(done, |d, &(i, _)| d | 1 << i);
        // Grasps take their arm, placing actions free it.
        let before = self.holding.clone();
        for &(i, arm) in &new {
            self.end[i] = t + p.dur[i][arm.index()];
            self.arm_of[i] = arm;
            if !p.solo[i] {
                self.holding[arm.index()] = if p.is_grasp[i] {
                    Some(p.move_of[i])
                } else {
                    None
                };
            }
        }
        let next = self
            .chosen
            .iter()
            .map(|&(i, _)| self.end[i])
            .min()
            .unwrap_or(t + 1);
        let chosen = std::mem::take(&mut self.chosen);
        if !new.is_empty() {
            self.path.push((t, new.clone()));
        }
        let found = self.fill(now, next);
        self.chosen = chosen;
        if found {
            return true;
        }
        if !new.is_empty() {
            self.path.pop();
        }
        self.holding = before;
        false
    }

    /// Whether step `i` done by `arm` may join the steps running or chosen
    /// at this epoch as far as the rails are concerned.
    fn rails_allow(&self, i: usize, arm: ArmId) -> bool {
        let p = self.p;
        if p.ws.rails().is_empty() {
            return true;
        }
        let ops: Vec<Operation> = self
            .chosen
            .iter()
            .map(|&(k, a)| with_arm(&p.ops[k], a))
            .chain([with_arm(&p.ops[i], arm)])
            .collect();
        crate::world::rail::step_allowed(&p.ws, &ops)
    }

    /// The arms that can grasp for move `m` now, one per class of
    /// interchangeable arms (same reach and time factor, empty gripper,
    /// not busy).
    fn free_arms(&self, m: usize, arms_used: u64) -> Vec<ArmId> {
        let p = self.p;
        let mut out: Vec<ArmId> = Vec::new();
        for &arm in &p.capable[m] {
            let a = arm.index();
            if self.holding[a].is_some() || arms_used >> a & 1 == 1 {
                continue;
            }
            let same = |o: &ArmId| {
                p.reach[o.index()] == p.reach[a]
                    && p.factor[o.index()] == p.factor[a]
                    && !p.pinned[o.index()]
                    && !p.pinned[a]
                    && p.ws.rail_of(*o).is_none()
                    && p.ws.rail_of(arm).is_none()
            };
            if out.iter().any(same) {
                continue;
            }
            out.push(arm);
        }
        out
    }
}

/// The shortest schedule of `ops` (a valid sequential plan in `ws`), or the
/// best one found by `deadline` (see the module documentation).
pub fn schedule_exact(
    ws: &Workspace,
    ops: &[Operation],
    deadline: Option<Instant>,
) -> ExactSchedule {
    let (greedy_ops, _, greedy) = Schedule::best_of(ws, ops);
    // Arms and zones are 64-bit masks in the search.
    let small = ops.len() <= MAX_EXACT_STEPS && ws.arms().len() <= 64 && ws.zones().len() <= 64;
    let p = small.then(|| Problem::new(ws, ops));
    let lower = match &p {
        Some(p) => p.lower_bound(ws),
        None => lower_bound(ws, ops),
    };
    let from_greedy = |ops: Vec<Operation>, schedule: Schedule, lower: usize| {
        let (ops, schedule) = in_time_order(&ops, &schedule);
        ExactSchedule {
            optimal: schedule.makespan() == lower,
            greedy_makespan: schedule.makespan(),
            ops,
            schedule,
            lower_bound: lower,
        }
    };
    let Some(p) = p.filter(|_| greedy.makespan() > lower) else {
        return from_greedy(greedy_ops, greedy, lower);
    };
    let mut proved = lower;
    for makespan in lower..greedy.makespan() {
        let mut search = Search {
            p: &p,
            makespan,
            failed: HashSet::new(),
            deadline,
            nodes: 0,
            out_of_time: false,
            path: Vec::new(),
            holding: p.held_at_start.clone(),
            end: vec![0; p.n],
            arm_of: p.ops.iter().map(|op| op.arm()).collect(),
            chosen: Vec::new(),
        };
        if search.fill(0, 0) {
            let (ops, schedule) = from_path(&p, &search.path);
            return ExactSchedule {
                ops,
                schedule,
                lower_bound: makespan,
                optimal: true,
                greedy_makespan: greedy.makespan(),
            };
        }
        if search.out_of_time {
            break;
        }
        proved = makespan + 1;
    }
    from_greedy(greedy_ops, greedy, proved)
}

/// The steps of a search path in time order, with their arms.
fn from_path(p: &Problem, path: &[(usize, Vec<(usize, ArmId)>)]) -> (Vec<Operation>, Schedule) {
    let mut ops = Vec::with_capacity(p.n);
    let mut time_of = Vec::with_capacity(p.n);
    let mut durations = Vec::with_capacity(p.n);
    for (t, set) in path {
        let mut set = set.clone();
        set.sort_unstable();
        for (i, arm) in set {
            time_of.push(*t);
            durations.push(p.dur[i][arm.index()]);
            ops.push(with_arm(&p.ops[i], arm));
        }
    }
    (ops, Schedule::from_starts(time_of, durations))
}

/// A schedule's plan rewritten in time order (plan order among steps that
/// start together), with the schedule renumbered to match.
fn in_time_order(ops: &[Operation], schedule: &Schedule) -> (Vec<Operation>, Schedule) {
    let mut out = Vec::with_capacity(ops.len());
    let mut time_of = Vec::with_capacity(ops.len());
    let mut durations = Vec::with_capacity(ops.len());
    for (t, step) in schedule.time_steps.iter().enumerate() {
        for &i in step {
            time_of.push(t);
            durations.push(schedule.durations[i]);
            out.push(ops[i]);
        }
    }
    (out, Schedule::from_starts(time_of, durations))
}

#[cfg(test)]
mod tests {
    use rand::rngs::StdRng;
    use rand::seq::SliceRandom;
    use rand::SeedableRng;

    use super::*;
    use crate::execution::schedule::PartialOrder;
    use crate::scenario::generate::{generate, GenParams};
    use crate::world::World;

    fn walk(w: &World, len: usize, rng: &mut StdRng) -> Vec<Operation> {
        let mut w = w.clone();
        let mut ops = Vec::new();
        for _ in 0..len {
            let Some(op) = w.applicable().choose(rng).copied() else {
                break;
            };
            w.apply(&op).unwrap();
            ops.push(op);
        }
        ops
    }

    /// `world` after `ops` applied in order; panics on a refused one.
    fn replayed(world: &World, ops: &[Operation]) -> World {
        let mut w = world.clone();
        for op in ops {
            w.apply(op).unwrap();
        }
        w
    }

    /// The shortest schedule by brute force: every arm for every free move,
    /// and for each such plan every map of steps to time steps below
    /// `limit` that keeps its partial order (arms and zones once per time
    /// step). Assignments whose sequential plan is not valid (an arm asked
    /// to grasp while it holds a block) are skipped.
    fn brute_force(world: &World, ops: &[Operation], limit: usize) -> usize {
        let ws = world.workspace();
        let moves = super::super::schedule::moves(ops);
        let choices: Vec<Vec<ArmId>> = moves
            .iter()
            .map(|mv| match (mv.grasp, mv.place) {
                (Some(g), Some(p)) => ws
                    .arms()
                    .iter()
                    .filter(|a| a.can_reach(ops[g].zone()) && a.can_reach(ops[p].zone()))
                    .map(|a| a.id)
                    .collect(),
                _ => vec![mv.arm],
            })
            .collect();
        let mut best = limit;
        let mut pick = vec![0usize; moves.len()];
        loop {
            let mut plan = ops.to_vec();
            for (m, mv) in moves.iter().enumerate() {
                for s in [mv.grasp, mv.place].into_iter().flatten() {
                    plan[s] = with_arm(&plan[s], choices[m][pick[m]]);
                }
            }
            let mut w = world.clone();
            if plan.iter().all(|op| w.apply(op).is_ok()) {
                let order = PartialOrder::in_workspace(world.workspace(), &plan);
                let mut times = vec![0; plan.len()];
                let durations: Vec<usize> =
                    plan.iter().map(|op| ws.duration(op) as usize).collect();
                best = best.min(shortest(&plan, &durations, &order, &mut times, 0, best));
            }
            // Next assignment, as an odometer.
            let mut m = 0;
            while m < moves.len() {
                pick[m] += 1;
                if pick[m] < choices[m].len() {
                    break;
                }
                pick[m] = 0;
                m += 1;
            }
            if m == moves.len() {
                return best;
            }
        }
    }

    /// The shortest makespan below `limit` over every choice of integer
    /// start times for `plan[i..]` that keeps the partial order (a step
    /// starts after its predecessors end) and never runs two steps of one
    /// arm or one zone at once; `limit` if there is none.
    fn shortest(
        plan: &[Operation],
        dur: &[usize],
        order: &PartialOrder,
        times: &mut Vec<usize>,
        i: usize,
        limit: usize,
    ) -> usize {
        if i == plan.len() {
            return (0..plan.len())
                .map(|k| times[k] + dur[k])
                .max()
                .unwrap_or(0);
        }
        let mut best = limit;
        let earliest = order
            .predecessors(i)
            .iter()
            .map(|&p| times[p] + dur[p])
            .max()
            .unwrap_or(0);
        let mut t = earliest;
        while t + dur[i] <= best {
            let clash = (0..i).any(|k| {
                times[k] < t + dur[i]
                    && t < times[k] + dur[k]
                    && (plan[k].arm() == plan[i].arm() || plan[k].zone() == plan[i].zone())
            });
            if clash {
                t += 1;
                continue;
            }
            times[i] = t;
            best = best.min(shortest(plan, dur, order, times, i + 1, best));
            t += 1;
        }
        best
    }

    /// `s` with random block durations 1 to 3 and arm time factors 1 to 2.
    fn with_random_durations(s: &crate::scenario::Scenario, rng: &mut StdRng) -> World {
        use rand::Rng;
        let mut file: toml::Value = toml::from_str(&s.to_toml()).unwrap();
        for (key, most) in [("blocks", 3), ("arms", 2)] {
            if let Some(list) = file.get_mut(key).and_then(|v| v.as_array_mut()) {
                for item in list {
                    if let Some(t) = item.as_table_mut() {
                        t.insert(
                            "duration".into(),
                            toml::Value::Integer(rng.gen_range(1..=most)),
                        );
                    }
                }
            }
        }
        crate::scenario::Scenario::from_toml(&toml::to_string(&file).unwrap())
            .unwrap()
            .world
    }

    #[test]
    fn exact_makespans_with_durations_equal_brute_force_on_tiny_plans() {
        let mut improved = 0;
        for seed in 0..40u64 {
            let s = generate(&GenParams {
                blocks: 3,
                arms: 2,
                zones: 3,
                seed,
            })
            .unwrap();
            let mut rng = StdRng::seed_from_u64(seed);
            let world = with_random_durations(&s, &mut rng);
            let ws = world.workspace();
            let ops = walk(&world, 6, &mut rng);
            let greedy = Schedule::best_of(ws, &ops).2.makespan();
            let exact = schedule_exact(ws, &ops, None);
            assert!(exact.optimal, "seed {seed}");
            assert_eq!(exact.schedule.check(ws, &exact.ops), Ok(()), "seed {seed}");
            let brute = brute_force(&world, &ops, greedy);
            assert!(
                exact.schedule.makespan() <= brute,
                "seed {seed}: exact {} brute {brute}",
                exact.schedule.makespan()
            );
            assert!(lower_bound(ws, &ops) <= exact.schedule.makespan());
            if exact.schedule.makespan() < greedy {
                improved += 1;
            }
            let (end, sequential) = (replayed(&world, &exact.ops), replayed(&world, &ops));
            assert!(end.same_arrangement(&sequential), "seed {seed}");
        }
        assert!(improved > 0, "the exact schedule never beat the greedy one");
    }

    #[test]
    fn a_heavy_block_and_a_slow_arm_take_eight_time_units() {
        // scenarios/heavy-blocks.toml, planned with every move by the slow
        // arm: the scheduler gives block_h to arm1 (see the file for the
        // hand derivation of 8 and of the chain bound 7).
        let s = crate::scenario::Scenario::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/heavy-blocks.toml"
        ))
        .unwrap();
        let ws = s.world.workspace();
        let id = |n: &str| ws.block_id(n).unwrap();
        let (arm2, t1, t2, t3) = (ArmId(1), ZoneId(0), ZoneId(1), ZoneId(2));
        let ops = [
            Operation::PickUp {
                arm: arm2,
                block: id("block_h"),
                zone: t1,
            },
            Operation::PutDown {
                arm: arm2,
                block: id("block_h"),
                zone: t2,
            },
            Operation::PickUp {
                arm: arm2,
                block: id("block_a"),
                zone: t3,
            },
            Operation::Stack {
                arm: arm2,
                top: id("block_a"),
                bottom: id("block_h"),
                zone: t2,
            },
        ];
        assert_eq!(lower_bound(ws, &ops), 7);
        let exact = schedule_exact(ws, &ops, None);
        assert_eq!(exact.schedule.makespan(), 8);
        assert!(exact.optimal);
        assert_eq!(exact.lower_bound, 8);
        assert_eq!(exact.schedule.check(ws, &exact.ops), Ok(()));
        let ends: Vec<usize> = (0..4).map(|i| exact.schedule.end_of(i)).collect();
        assert_eq!(*ends.iter().max().unwrap(), 8);
    }

    #[test]
    fn exact_makespans_equal_brute_force_on_tiny_plans() {
        let mut improved = 0;
        for seed in 0..60u64 {
            let s = generate(&GenParams {
                blocks: 4,
                arms: 2,
                zones: 3,
                seed,
            })
            .unwrap();
            let ws = s.world.workspace();
            let mut rng = StdRng::seed_from_u64(seed);
            let ops = walk(&s.world, 7, &mut rng);
            let greedy = Schedule::best_of(ws, &ops).2.makespan();
            let exact = schedule_exact(ws, &ops, None);
            assert!(
                exact.optimal,
                "seed {seed}: no deadline, so the search finishes"
            );
            assert_eq!(exact.schedule.makespan(), exact.lower_bound, "seed {seed}");
            let brute = brute_force(&s.world, &ops, greedy);
            // The exact search also reorders one arm's moves, which the
            // brute force's per-plan partial orders keep in plan order.
            assert!(
                exact.schedule.makespan() <= brute,
                "seed {seed}: exact {} brute {brute}",
                exact.schedule.makespan()
            );
            assert!(lower_bound(ws, &ops) <= exact.schedule.makespan());
            if exact.schedule.makespan() < greedy {
                improved += 1;
            }
            // Read in time order, the schedule is a valid plan reaching the
            // same arrangement.
            let (end, sequential) = (replayed(&s.world, &exact.ops), replayed(&s.world, &ops));
            assert!(end.same_arrangement(&sequential), "seed {seed}");
        }
        assert!(improved > 0, "the exact schedule never beat the greedy one");
    }

    #[test]
    fn the_lower_bound_counts_the_busiest_zone_and_the_chain() {
        let s = generate(&GenParams {
            blocks: 3,
            arms: 3,
            zones: 1,
            seed: 7,
        })
        .unwrap();
        let ws = s.world.workspace();
        let mut rng = StdRng::seed_from_u64(1);
        let ops = walk(&s.world, 6, &mut rng);
        // One zone: every step waits for the zone.
        assert_eq!(lower_bound(ws, &ops), ops.len());
        let exact = schedule_exact(ws, &ops, None);
        assert_eq!(exact.schedule.makespan(), ops.len());
        assert!(exact.optimal);
    }

    #[test]
    fn a_passed_deadline_returns_a_valid_schedule_and_a_bound() {
        let s = generate(&GenParams {
            blocks: 9,
            arms: 3,
            zones: 5,
            seed: 3,
        })
        .unwrap();
        let ws = s.world.workspace();
        let mut rng = StdRng::seed_from_u64(3);
        let ops = walk(&s.world, 40, &mut rng);
        let exact = schedule_exact(ws, &ops, Some(Instant::now()));
        assert!(exact.lower_bound <= exact.schedule.makespan());
        assert_eq!(exact.ops.len(), ops.len());
        replayed(&s.world, &exact.ops);
    }
}
