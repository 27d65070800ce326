//! Parallel arms: a sequential plan lifted to a partial order and scheduled
//! into time steps in which several arms act at once.
//!
//! **Partial order.** Each operation has PDDL preconditions, add effects and
//! delete effects over the fluent facts ([`Fact`]). Step `j` must stay after
//! an earlier step `i` when the two *interfere* (Graphplan's mutex relation,
//! Blum & Furst 1997):
//! - `i` adds a precondition of `j` ([`Reason::Supports`]),
//! - `i` deletes a precondition of `j` ([`Reason::Deletes`]): `j` only runs
//!   because a step in between re-added it, and `i` must stay before that
//!   step; keeping `i` before `j` as well is harmless and simpler,
//! - `j` deletes a precondition of `i` ([`Reason::Protects`]),
//! - one adds what the other deletes ([`Reason::Conflicts`]).
//!
//! Everything else commutes: two adjacent non-interfering steps can be
//! swapped without changing validity or the final state, so *every*
//! linearisation of this order is a valid plan reaching the same state
//! (bubble-sort argument over adjacent swaps). The `clear`, `arm-empty` and
//! `at` facts carry the physical constraints: a block cannot be taken from
//! a tower while another arm is stacking onto it, one arm's steps are
//! totally ordered through `arm-empty`/`holding`, and `(at ?bottom ?l)`
//! ties a stack to the tower under it.
//!
//! The graph keeps only the transitive reduction (an edge `i → j` is dropped
//! when a path `i → k → j` exists), which is what the GUI draws.
//!
//! **Time.** Every step has a duration in time units
//! ([`Workspace::duration`]: the block's duration times the arm's, or a
//! travelling arm's hop time; 1 by default). A step starting at `t` runs
//! during the time units `t .. t + duration`, its effects hold from its end,
//! and the makespan is the end of the last step. The rules for steps
//! running at once ([`Schedule::check`]):
//! - a step starts only after every step it must follow has ended;
//! - an arm does one thing at a time (its steps do not overlap);
//! - at most one arm works in a zone at a time (the collision rule);
//! - the arms on one rail keep their order in every time unit
//!   ([`rail_positions`]).
//!
//! **Schedule.** Steps are placed greedily in plan order at the earliest
//! start after all their predecessors have ended at which, over the step's
//! whole duration, their arm does nothing else, no other arm works in their
//! zone and the rails leave room. Two steps that run at once are therefore
//! never ordered, so any order among steps starting together is valid, and
//! the plan read in order of start times is valid. Greedy list scheduling is
//! not optimal in general, but it never exceeds the sequential time (the
//! sum of the durations). With every duration 1 the time units are the
//! unit time steps: a step per arm and zone per time step.
//!
//! **Arm reassignment.** The planner chooses arms without caring about
//! parallelism (plan cost does not depend on the arm), so a plan may give
//! every move to one arm. [`reassign_arms`] pairs each grasp (pick-up,
//! unstack) with the next placing action of the same arm into a *move*, and
//! greedily hands moves to other arms that reach both of the move's zones
//! and are idle over the move's whole span in the sequential plan. The
//! steps, their order, the blocks and the zones are unchanged, so the plan
//! stays valid, has the same cost and ends in the same arrangement; only
//! the arm arguments differ. [`Schedule::best_of`] keeps the reassignment
//! when it shortens the makespan.

use petgraph::graph::{DiGraph, NodeIndex};

use crate::world::Fact;
use crate::world::Workspace;
use crate::world::{ActionKind, ArmId, Operation};

/// Why one step must precede another; the fact is the one they share.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reason {
    /// The earlier step adds a precondition of the later one.
    Supports(Fact),
    /// The earlier step deletes a precondition of the later one.
    Deletes(Fact),
    /// The later step deletes a precondition of the earlier one.
    Protects(Fact),
    /// One step adds a fact the other deletes.
    Conflicts(Fact),
}

/// The PDDL preconditions, add and delete effects of an operation over the
/// fluent facts (static facts never interfere and are left out).
pub fn effects(op: &Operation) -> (Vec<Fact>, Vec<Fact>, Vec<Fact>) {
    match *op {
        Operation::PickUp { arm, block, zone } => {
            let pre = vec![
                Fact::ArmEmpty(arm),
                Fact::OnTable(block),
                Fact::At(block, zone),
                Fact::Clear(block),
            ];
            (pre.clone(), vec![Fact::Holding(arm, block)], pre)
        }
        Operation::PutDown { arm, block, zone } => (
            vec![Fact::Holding(arm, block)],
            vec![
                Fact::ArmEmpty(arm),
                Fact::OnTable(block),
                Fact::At(block, zone),
                Fact::Clear(block),
            ],
            vec![Fact::Holding(arm, block)],
        ),
        Operation::Stack {
            arm,
            top,
            bottom,
            zone,
        } => (
            vec![
                Fact::Holding(arm, top),
                Fact::Clear(bottom),
                Fact::At(bottom, zone),
            ],
            vec![
                Fact::ArmEmpty(arm),
                Fact::On(top, bottom),
                Fact::At(top, zone),
                Fact::Clear(top),
            ],
            vec![Fact::Holding(arm, top), Fact::Clear(bottom)],
        ),
        Operation::Unstack {
            arm,
            top,
            bottom,
            zone,
        } => {
            let pre = vec![
                Fact::ArmEmpty(arm),
                Fact::On(top, bottom),
                Fact::At(top, zone),
                Fact::Clear(top),
            ];
            (
                pre.clone(),
                vec![Fact::Holding(arm, top), Fact::Clear(bottom)],
                pre,
            )
        }
        Operation::Move { arm, from, to } => (
            vec![Fact::Over(arm, from)],
            vec![Fact::Over(arm, to)],
            vec![Fact::Over(arm, from)],
        ),
    }
}

/// [`effects`] in `ws`: a pick-up or put-down on a zone with slots also
/// reads and changes the zone's free-slot count ([`Fact::FreeSlots`]), so
/// two of them on one slotted zone always keep their plan order (the count
/// each one needs is the one the plan gives it).
pub fn effects_in(ws: &Workspace, op: &Operation) -> (Vec<Fact>, Vec<Fact>, Vec<Fact>) {
    let (mut pre, mut add, mut del) = effects(op);
    let table = matches!(op, Operation::PickUp { .. } | Operation::PutDown { .. });
    if table && ws.slots(op.zone()).is_some() {
        let count = Fact::FreeSlots(op.zone());
        pre.push(count);
        add.push(count);
        del.push(count);
    }
    // A travelling arm works in the zone it is over, and an arm of a
    // travelling rail moves only into a zone no other arm of the rail is
    // over (`domains/travel.pddl`).
    match *op {
        Operation::Move { arm, from, to } => {
            if let Some(r) = ws.travel_rail_of(arm) {
                pre.push(Fact::Vacant(r as u32, to));
                del.push(Fact::Vacant(r as u32, to));
                add.push(Fact::Vacant(r as u32, from));
            }
        }
        _ if ws.travels(op.arm()) => pre.push(Fact::Over(op.arm(), op.zone())),
        _ => {}
    }
    (pre, add, del)
}

/// Why `later` must stay after `earlier`, if it must, in a workspace
/// without slotted zones (the model of `domain.pddl`); see
/// [`interference_in`] for any workspace.
pub fn interference(earlier: &Operation, later: &Operation) -> Option<Reason> {
    interference_over(None, earlier, later, |_| true)
}

/// Why `later` must stay after `earlier` in `ws`, if it must.
pub fn interference_in(ws: &Workspace, earlier: &Operation, later: &Operation) -> Option<Reason> {
    interference_over(Some(ws), earlier, later, |_| true)
}

/// [`interference`] (in `ws`, when given) counting only the facts that
/// `keep` accepts.
pub(crate) fn interference_over(
    ws: Option<&Workspace>,
    earlier: &Operation,
    later: &Operation,
    keep: impl Fn(&Fact) -> bool,
) -> Option<Reason> {
    let of = |op| match ws {
        Some(ws) => effects_in(ws, op),
        None => effects(op),
    };
    let (pre_i, add_i, del_i) = of(earlier);
    let (pre_j, add_j, del_j) = of(later);
    let common = |a: &[Fact], b: &[Fact]| a.iter().find(|f| keep(f) && b.contains(f)).copied();
    common(&add_i, &pre_j)
        .map(Reason::Supports)
        .or_else(|| common(&del_i, &pre_j).map(Reason::Deletes))
        .or_else(|| common(&pre_i, &del_j).map(Reason::Protects))
        .or_else(|| common(&add_i, &del_j).map(Reason::Conflicts))
        .or_else(|| common(&del_i, &add_j).map(Reason::Conflicts))
}

/// The partial order of a plan: node `i` is step `i` (0-based), edges are
/// the transitive reduction of the interference order.
#[derive(Clone, Debug)]
pub struct PartialOrder {
    graph: DiGraph<usize, Reason>,
}

impl PartialOrder {
    /// The order of `ops` in a workspace without slotted zones; see
    /// [`PartialOrder::in_workspace`].
    pub fn new(ops: &[Operation]) -> PartialOrder {
        PartialOrder::build(None, ops)
    }

    /// The order of `ops` in `ws` (slotted zones order their pick-ups and
    /// put-downs, [`effects_in`]).
    pub fn in_workspace(ws: &Workspace, ops: &[Operation]) -> PartialOrder {
        PartialOrder::build(Some(ws), ops)
    }

    fn build(ws: Option<&Workspace>, ops: &[Operation]) -> PartialOrder {
        let n = ops.len();
        let mut graph = DiGraph::with_capacity(n, n);
        for i in 0..n {
            graph.add_node(i);
        }
        // desc[i]: steps reachable from i. Filled from the last step back;
        // successors are visited in increasing order so that a successor
        // reachable through an earlier one is recognised as redundant.
        let mut desc: Vec<Vec<bool>> = vec![Vec::new(); n];
        for i in (0..n).rev() {
            let mut reach = vec![false; n];
            for j in i + 1..n {
                let Some(reason) = interference_over(ws, &ops[i], &ops[j], |_| true) else {
                    continue;
                };
                if reach[j] {
                    continue;
                }
                graph.add_edge(NodeIndex::new(i), NodeIndex::new(j), reason);
                reach[j] = true;
                for (k, r) in desc[j].iter().enumerate() {
                    if *r {
                        reach[k] = true;
                    }
                }
            }
            desc[i] = reach;
        }
        PartialOrder { graph }
    }

    /// The graph: node weights are 0-based step indices, equal to the node
    /// indices.
    pub fn graph(&self) -> &DiGraph<usize, Reason> {
        &self.graph
    }

    /// The direct predecessors of step `i`.
    pub fn predecessors(&self, i: usize) -> Vec<usize> {
        let mut p: Vec<usize> = self
            .graph
            .neighbors_directed(NodeIndex::new(i), petgraph::Direction::Incoming)
            .map(|n| n.index())
            .collect();
        p.sort_unstable();
        p
    }

    /// Whether step `i` must come before step `j` (directly or through
    /// other steps).
    pub fn precedes(&self, i: usize, j: usize) -> bool {
        i != j
            && petgraph::algo::has_path_connecting(
                &self.graph,
                NodeIndex::new(i),
                NodeIndex::new(j),
                None,
            )
    }
}

/// Plan steps with their start times and durations.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// `time_steps[t]`: the 0-based plan steps that start at time `t`, in
    /// plan order; one entry per time unit up to the makespan (empty where
    /// nothing starts). Any order among the steps of one entry is valid.
    pub time_steps: Vec<Vec<usize>>,
    /// `time_of[i]`: the start time of plan step `i`.
    pub time_of: Vec<usize>,
    /// `durations[i]`: how many time units plan step `i` takes, at least 1
    /// ([`Workspace::duration`]).
    pub durations: Vec<usize>,
}

/// Every step's duration in `ws` (1 each without a workspace).
fn durations_of(ws: Option<&Workspace>, ops: &[Operation]) -> Vec<usize> {
    ops.iter()
        .map(|op| {
            ws.map_or(1, |ws| {
                usize::try_from(ws.duration(op)).unwrap_or(usize::MAX)
            })
        })
        .collect()
}

impl Schedule {
    /// Schedules `ops` (a valid sequential plan) as described in the module
    /// documentation, every step lasting one time unit.
    pub fn new(ops: &[Operation], order: &PartialOrder) -> Schedule {
        Schedule::build(None, ops, order)
    }

    /// [`Schedule::new`] in `ws`: each step takes its duration in `ws`, and
    /// a step also waits until the arms of its rail leave room for it
    /// ([`crate::world::rail`]).
    pub fn new_in(ws: &Workspace, ops: &[Operation], order: &PartialOrder) -> Schedule {
        Schedule::build(Some(ws), ops, order)
    }

    /// One step after the other in plan order, each taking its duration in
    /// `ws`: always a valid schedule of a valid plan.
    pub fn sequential(ws: &Workspace, ops: &[Operation]) -> Schedule {
        let durations = durations_of(Some(ws), ops);
        let mut time_of = Vec::with_capacity(ops.len());
        let mut now = 0;
        for d in &durations {
            time_of.push(now);
            now += d;
        }
        Schedule::from_starts(time_of, durations)
    }

    /// The schedule of steps starting at `time_of` and lasting `durations`.
    pub fn from_starts(time_of: Vec<usize>, durations: Vec<usize>) -> Schedule {
        let end = time_of
            .iter()
            .zip(&durations)
            .map(|(t, d)| t + d)
            .max()
            .unwrap_or(0);
        let mut time_steps = vec![Vec::new(); end];
        for (i, &t) in time_of.iter().enumerate() {
            time_steps[t].push(i);
        }
        Schedule {
            time_steps,
            time_of,
            durations,
        }
    }

    fn build(ws: Option<&Workspace>, ops: &[Operation], order: &PartialOrder) -> Schedule {
        let durations = durations_of(ws, ops);
        // running[u]: the steps running in time unit u.
        let mut running: Vec<Vec<usize>> = Vec::new();
        let mut time_of: Vec<usize> = Vec::with_capacity(ops.len());
        for (i, op) in ops.iter().enumerate() {
            let d = durations[i];
            let mut t = order
                .predecessors(i)
                .iter()
                .map(|&p| time_of[p] + durations[p])
                .max()
                .unwrap_or(0);
            let clashes = |u: usize| {
                running.get(u).is_some_and(|now: &Vec<usize>| {
                    now.iter()
                        .any(|&k| ops[k].arm() == op.arm() || ops[k].zone() == op.zone())
                        || ws.is_some_and(|ws| !rails_allow(ws, ops, now, op))
                })
            };
            while (t..t + d).any(clashes) {
                t += 1;
            }
            if running.len() < t + d {
                running.resize(t + d, Vec::new());
            }
            for now in &mut running[t..t + d] {
                now.push(i);
            }
            time_of.push(t);
        }
        Schedule::from_starts(time_of, durations)
    }

    /// Builds the partial order and the schedule of `ops` in a workspace
    /// without slotted zones; see [`Schedule::of_in`].
    pub fn of(ops: &[Operation]) -> (PartialOrder, Schedule) {
        let order = PartialOrder::new(ops);
        let schedule = Schedule::new(ops, &order);
        (order, schedule)
    }

    /// Builds the partial order and the schedule of `ops` in `ws`.
    pub fn of_in(ws: &Workspace, ops: &[Operation]) -> (PartialOrder, Schedule) {
        let order = PartialOrder::in_workspace(ws, ops);
        let schedule = Schedule::new_in(ws, ops, &order);
        (order, schedule)
    }

    /// The schedule of `ops`, or of [`reassign_arms`]`(ws, ops)` when that
    /// is shorter: returns the operations actually scheduled.
    pub fn best_of(ws: &Workspace, ops: &[Operation]) -> (Vec<Operation>, PartialOrder, Schedule) {
        let (order, schedule) = Schedule::of_in(ws, ops);
        let moved = reassign_arms(ws, ops);
        if moved.as_slice() != ops {
            let (order2, schedule2) = Schedule::of_in(ws, &moved);
            if schedule2.makespan() < schedule.makespan() {
                return (moved, order2, schedule2);
            }
        }
        (ops.to_vec(), order, schedule)
    }

    /// The end time of the last step (the number of time units).
    pub fn makespan(&self) -> usize {
        self.time_steps.len()
    }

    /// The time plan step `i` ends: its start plus its duration.
    pub fn end_of(&self, i: usize) -> usize {
        self.time_of[i] + self.durations[i]
    }

    /// `running()[u]`: the plan steps running in time unit `u` (started at
    /// `u` or before and not yet ended), in plan order; one entry per time
    /// unit up to the makespan. With unit durations it equals
    /// [`Schedule::time_steps`].
    pub fn running(&self) -> Vec<Vec<usize>> {
        let mut out = vec![Vec::new(); self.makespan()];
        for i in 0..self.time_of.len() {
            for now in out.iter_mut().take(self.end_of(i)).skip(self.time_of[i]) {
                now.push(i);
            }
        }
        out
    }

    /// The plan steps that have ended by time `t` (`end <= t`), in order of
    /// their start times: a prefix of the plan's partial order, so applying
    /// them in this order to the initial world gives the world at time `t`.
    pub fn ended_by(&self, t: usize) -> Vec<usize> {
        let mut done: Vec<usize> = (0..self.time_of.len())
            .filter(|&i| self.end_of(i) <= t)
            .collect();
        done.sort_by_key(|&i| (self.time_of[i], i));
        done
    }

    /// Checks the rules of the module documentation for `ops` (a valid
    /// sequential plan in `ws`) and this schedule: sizes and durations,
    /// the partial order of `ops`, one thing at a time per arm, one arm at a
    /// time per zone, and the rails.
    pub fn check(&self, ws: &Workspace, ops: &[Operation]) -> Result<(), ScheduleViolation> {
        let n = ops.len();
        if self.time_of.len() != n || self.durations.len() != n {
            return Err(ScheduleViolation::Size {
                steps: n,
                scheduled: self.time_of.len().min(self.durations.len()),
            });
        }
        for (i, op) in ops.iter().enumerate() {
            let wanted = durations_of(Some(ws), std::slice::from_ref(op))[0];
            if self.durations[i] != wanted || self.end_of(i) > self.makespan() {
                return Err(ScheduleViolation::Duration {
                    step: i + 1,
                    duration: self.durations[i],
                    wanted,
                });
            }
            if !self.time_steps[self.time_of[i]].contains(&i) {
                return Err(ScheduleViolation::Size {
                    steps: n,
                    scheduled: self.time_steps.iter().map(Vec::len).sum(),
                });
            }
        }
        let order = PartialOrder::in_workspace(ws, ops);
        for e in order.graph().edge_indices() {
            let Some((a, b)) = order.graph().edge_endpoints(e) else {
                continue;
            };
            let (i, j) = (a.index(), b.index());
            if self.time_of[j] < self.end_of(i) {
                return Err(ScheduleViolation::Order {
                    earlier: i + 1,
                    later: j + 1,
                });
            }
        }
        for (u, now) in self.running().iter().enumerate() {
            for (x, &i) in now.iter().enumerate() {
                for &j in &now[x + 1..] {
                    if ops[i].arm() == ops[j].arm() {
                        return Err(ScheduleViolation::ArmBusy {
                            time: u + 1,
                            arm: ws.arm_name(ops[i].arm()),
                            steps: (i + 1, j + 1),
                        });
                    }
                    if ops[i].zone() == ops[j].zone() {
                        return Err(ScheduleViolation::ZoneBusy {
                            time: u + 1,
                            zone: ws.zone_name(ops[i].zone()),
                            steps: (i + 1, j + 1),
                        });
                    }
                }
            }
        }
        rail_positions(ws, ops, self)?;
        Ok(())
    }
}

/// A rule of the time model that a schedule breaks ([`Schedule::check`]).
/// Steps are 1-based plan steps, times 1-based time units.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ScheduleViolation {
    /// The schedule does not place every plan step exactly once.
    #[error("the schedule places {scheduled} steps of a plan of {steps}")]
    Size {
        /// The plan's length.
        steps: usize,
        /// How many steps the schedule places.
        scheduled: usize,
    },
    /// A step lasts another time than its block and arm give it, or runs
    /// past the makespan.
    #[error("step {step} lasts {duration} time units; its block and arm give {wanted}")]
    Duration {
        /// The step.
        step: usize,
        /// Its duration in the schedule.
        duration: usize,
        /// Its duration in the workspace.
        wanted: usize,
    },
    /// A step starts before a step it must follow has ended.
    #[error("step {later} starts before step {earlier} ends, and it must follow it")]
    Order {
        /// The step that must end first.
        earlier: usize,
        /// The step that starts too early.
        later: usize,
    },
    /// An arm does two things at once.
    #[error("time {time}: {arm} does steps {} and {} at once", steps.0, steps.1)]
    ArmBusy {
        /// The time unit.
        time: usize,
        /// The arm.
        arm: String,
        /// The two steps.
        steps: (usize, usize),
    },
    /// Two arms work in one zone at once.
    #[error("time {time}: steps {} and {} both work in {zone}", steps.0, steps.1)]
    ZoneBusy {
        /// The time unit.
        time: usize,
        /// The zone.
        zone: String,
        /// The two steps.
        steps: (usize, usize),
    },
    /// The arms of a rail would pass each other.
    #[error(transparent)]
    Rail(#[from] RailViolation),
}

/// The schedule as a text Gantt chart: a row per arm, a column per time
/// unit, an action's first cell its letter (`P`ick-up, `D` put-down,
/// `S`tack, `U`nstack, `M`ove) and the moved block's short name (the part
/// after its last `_`), followed by `=` for each further time unit it
/// lasts, `.` where the arm waits.
///
/// ```text
///         t1  t2  t3
///   arm1  Pa  Sa  .
///   arm2  .   Ub  Db
/// ```
pub fn gantt(ws: &Workspace, ops: &[Operation], schedule: &Schedule) -> String {
    let short = |op: &Operation| {
        let letter = match op.kind() {
            ActionKind::PickUp => 'P',
            ActionKind::PutDown => 'D',
            ActionKind::Stack => 'S',
            ActionKind::Unstack => 'U',
            // A move: M and the zone the arm arrives over.
            ActionKind::Move => 'M',
        };
        let name = match op.block() {
            Some(b) => ws.block_name(b),
            // A move names the zone it arrives over by its number
            // (`table3`: M3), or in full when it has none.
            None => {
                let zone = ws.zone_name(op.zone());
                let digits = zone.trim_start_matches(|c: char| !c.is_ascii_digit());
                if digits.is_empty() || !digits.bytes().all(|c| c.is_ascii_digit()) {
                    zone
                } else {
                    digits.to_string()
                }
            }
        };
        let tail = name.rsplit('_').next().unwrap_or(&name).to_string();
        format!("{letter}{tail}")
    };
    let arms = ws.arms();
    let mut cells = vec![vec![".".to_string(); schedule.makespan()]; arms.len()];
    for (t, step) in schedule.time_steps.iter().enumerate() {
        for &i in step {
            let row = &mut cells[ops[i].arm().index()];
            row[t] = short(&ops[i]);
            for cell in row.iter_mut().take(schedule.end_of(i)).skip(t + 1) {
                *cell = "=".to_string();
            }
        }
    }
    let header: Vec<String> = (1..=schedule.makespan()).map(|t| format!("t{t}")).collect();
    let width: Vec<usize> = (0..schedule.makespan())
        .map(|t| {
            cells
                .iter()
                .map(|row| row[t].len())
                .chain([header[t].len()])
                .max()
                .unwrap_or(1)
        })
        .collect();
    let label = arms.iter().map(|a| a.name.len()).max().unwrap_or(0);
    let row = |first: &str, cols: &[String]| {
        let mut line = format!("  {first:label$}");
        for (c, w) in cols.iter().zip(&width) {
            line.push_str(&format!("  {c:w$}"));
        }
        line.trim_end().to_string() + "\n"
    };
    let mut out = row("", &header);
    for (a, arm) in arms.iter().enumerate() {
        out.push_str(&row(&arm.name, &cells[a]));
    }
    out
}

/// Whether `op` may join the steps `step` of `ops` in one time step as far
/// as the rails of `ws` are concerned (rails without travel; the order of a
/// travelling rail's arms is kept by the partial order).
fn rails_allow(ws: &Workspace, ops: &[Operation], step: &[usize], op: &Operation) -> bool {
    crate::world::rail::step_allowed(ws, step.iter().map(|&k| &ops[k]).chain([op]))
}

/// A time unit in which the arms of a rail cannot all stand in order.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("time step {time_step}: the arms on rail {rail} cannot keep their order: {detail}")]
pub struct RailViolation {
    /// 1-based, as the Gantt chart numbers them.
    pub time_step: usize,
    /// The rail whose arms would pass each other.
    pub rail: String,
    /// Which arms stand where, as a phrase for the message.
    pub detail: String,
}

/// Where every arm on a rail stands: `positions[t][a]` is arm `a`'s zone
/// at the start (`t = 0`) and during time unit `t` (1-based), `None` for an
/// arm on no rail. An arm that acts is over the zone it works in for the
/// whole of the action (a move: the zone it arrives over); an idle
/// arm stays where it was unless the order makes it move aside
/// ([`crate::world::rail::place`]); an arm of a travelling rail moves only
/// by its own moves, so idle it stays where it is. Refuses a schedule in
/// which a time step's working arms on one rail have crossed, share a zone,
/// or leave too little room for the others.
pub fn rail_positions(
    ws: &Workspace,
    ops: &[Operation],
    schedule: &Schedule,
) -> Result<Vec<Vec<Option<crate::world::ZoneId>>>, RailViolation> {
    use crate::world::ZoneId;
    let mut now: Vec<Option<ZoneId>> = vec![None; ws.arms().len()];
    for rail in ws.rails() {
        for (&a, &z) in rail.arms.iter().zip(&rail.start) {
            now[a.index()] = Some(z);
        }
    }
    let mut out = vec![now.clone()];
    for (t, step) in schedule.running().iter().enumerate() {
        for (r, rail) in ws.rails().iter().enumerate() {
            let previous: Vec<usize> = rail
                .arms
                .iter()
                .map(|a| now[a.index()].map_or(0, |z| z.index()))
                .collect();
            let travels = ws.rail_travels(r);
            let mut fixed: Vec<Option<usize>> =
                previous.iter().map(|&p| travels.then_some(p)).collect();
            for &i in step {
                if let Some(k) = rail.arms.iter().position(|&a| a == ops[i].arm()) {
                    fixed[k] = Some(ops[i].zone().index());
                }
            }
            let Some(placed) = crate::world::rail::place(&fixed, &previous, ws.zones().len())
            else {
                let working: Vec<String> = rail
                    .arms
                    .iter()
                    .zip(&fixed)
                    .filter_map(|(&a, z)| {
                        z.map(|z| {
                            format!(
                                "{} works in {}",
                                ws.arm_name(a),
                                ws.zone_name(ZoneId(z as u32))
                            )
                        })
                    })
                    .collect();
                let order: Vec<String> = rail.arms.iter().map(|&a| ws.arm_name(a)).collect();
                return Err(RailViolation {
                    time_step: t + 1,
                    rail: rail.name.clone(),
                    detail: format!(
                        "{} (left to right the rail carries {})",
                        working.join(" and "),
                        order.join(", ")
                    ),
                });
            };
            for (&a, p) in rail.arms.iter().zip(placed) {
                now[a.index()] = Some(ZoneId(p as u32));
            }
        }
        out.push(now.clone());
    }
    Ok(out)
}

/// A grasp and the placing action that ends it, by one arm. `grasp` is
/// `None` for a block held at the start, `place` is `None` for a block
/// still held at the end: such moves keep their arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Move {
    pub(crate) grasp: Option<usize>,
    pub(crate) place: Option<usize>,
    pub(crate) arm: ArmId,
}

impl Move {
    /// The span of plan steps during which the arm is busy, inclusive.
    fn span(&self, len: usize) -> (usize, usize) {
        (self.grasp.unwrap_or(0), self.place.unwrap_or(len))
    }

    fn pinned(&self) -> bool {
        self.grasp.is_none() || self.place.is_none()
    }
}

/// The moves of a plan, in the order their first step comes.
pub(crate) fn moves(ops: &[Operation]) -> Vec<Move> {
    let mut open: std::collections::HashMap<ArmId, usize> = Default::default();
    let mut moves: Vec<Move> = Vec::new();
    for (i, op) in ops.iter().enumerate() {
        let arm = op.arm();
        if op.is_move() {
            continue;
        }
        if op.kind().grasps() {
            open.insert(arm, moves.len());
            moves.push(Move {
                grasp: Some(i),
                place: None,
                arm,
            });
        } else {
            match open.remove(&arm) {
                Some(m) => moves[m].place = Some(i),
                None => moves.push(Move {
                    grasp: None,
                    place: Some(i),
                    arm,
                }),
            }
        }
    }
    moves
}

/// `op` done by `arm` instead.
pub(crate) fn with_arm(op: &Operation, arm: ArmId) -> Operation {
    match *op {
        Operation::PickUp { block, zone, .. } => Operation::PickUp { arm, block, zone },
        Operation::PutDown { block, zone, .. } => Operation::PutDown { arm, block, zone },
        Operation::Stack {
            top, bottom, zone, ..
        } => Operation::Stack {
            arm,
            top,
            bottom,
            zone,
        },
        Operation::Unstack {
            top, bottom, zone, ..
        } => Operation::Unstack {
            arm,
            top,
            bottom,
            zone,
        },
        Operation::Move { from, to, .. } => Operation::Move { arm, from, to },
    }
}

/// The earliest start for `op` (plan step `i`, lasting `d`) after every
/// earlier interfering step has ended, at which neither its arm nor its
/// zone is busy and the rails leave room over its whole duration
/// (`running[u]`: the steps running in time unit `u`).
fn earliest(
    ws: &Workspace,
    ops: &[Operation],
    ends: &[usize],
    running: &[Vec<usize>],
    i: usize,
    op: &Operation,
) -> usize {
    let d = durations_of(Some(ws), std::slice::from_ref(op))[0];
    let mut t = (0..i)
        .filter(|&k| interference_in(ws, &ops[k], op).is_some())
        .map(|k| ends[k])
        .max()
        .unwrap_or(0);
    let clashes = |u: usize| {
        running.get(u).is_some_and(|now: &Vec<usize>| {
            now.iter()
                .any(|&k| ops[k].arm() == op.arm() || ops[k].zone() == op.zone())
                || !rails_allow(ws, ops, now, op)
        })
    };
    while (t..t + d).any(clashes) {
        t += 1;
    }
    t
}

/// `ops` (a valid sequential plan in `ws`) with moves handed to other arms
/// where that lets them start earlier (see the module documentation).
pub fn reassign_arms(ws: &Workspace, ops: &[Operation]) -> Vec<Operation> {
    let n = ops.len();
    let mut moves = moves(ops);
    let mut ops = ops.to_vec();
    let mut move_of_grasp = vec![None; n];
    for (m, mv) in moves.iter().enumerate() {
        if let Some(g) = mv.grasp {
            move_of_grasp[g] = Some(m);
        }
    }
    let mut ends = vec![0; n];
    let mut running: Vec<Vec<usize>> = Vec::new();
    // When `op` would end if scheduled now.
    let end = |ops: &[Operation], ends: &[usize], running: &[Vec<usize>], i, op: &Operation| {
        earliest(ws, ops, ends, running, i, op)
            + durations_of(Some(ws), std::slice::from_ref(op))[0]
    };
    for i in 0..n {
        // A two-gripper arm's grasps and places do not pair up one after
        // the other (it may take two blocks before it places one), and a
        // travelling arm's steps depend on where it is, so their moves keep
        // their arm and no move is handed to them.
        let two = |arm: ArmId| ws.two_grippers(arm) || ws.travels(arm);
        if let Some(m) = move_of_grasp[i].filter(|&m| !moves[m].pinned() && !two(moves[m].arm)) {
            let (g, p) = moves[m].span(n);
            let zones = (ops[g].zone(), ops[p].zone());
            let free = |arm: ArmId, moves: &[Move]| {
                moves.iter().enumerate().all(|(k, other)| {
                    let (a, b) = other.span(n);
                    k == m || other.arm != arm || b < g || a > p
                })
            };
            let original = moves[m].arm;
            let mut best = (end(&ops, &ends, &running, i, &ops[i]), original);
            for arm in ws.arms() {
                if arm.id == original
                    || arm.has_two_grippers()
                    || arm.travels()
                    || !arm.can_reach(zones.0)
                    || !arm.can_reach(zones.1)
                    || !free(arm.id, &moves)
                {
                    continue;
                }
                let t = end(&ops, &ends, &running, i, &with_arm(&ops[i], arm.id));
                if t < best.0 {
                    best = (t, arm.id);
                }
            }
            if best.1 != original {
                moves[m].arm = best.1;
                ops[g] = with_arm(&ops[g], best.1);
                ops[p] = with_arm(&ops[p], best.1);
            }
        }
        let t = earliest(ws, &ops, &ends, &running, i, &ops[i]);
        ends[i] = end(&ops, &ends, &running, i, &ops[i]);
        if running.len() < ends[i] {
            running.resize(ends[i], Vec::new());
        }
        for now in &mut running[t..ends[i]] {
            now.push(i);
        }
    }
    ops
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::ArmId;
    use crate::world::BlockId;
    use crate::world::ZoneId;

    const A1: ArmId = ArmId(0);
    const A2: ArmId = ArmId(1);
    const T1: ZoneId = ZoneId(0);
    const T2: ZoneId = ZoneId(1);
    const T3: ZoneId = ZoneId(2);
    const T4: ZoneId = ZoneId(3);

    fn pick(arm: ArmId, b: u32, zone: ZoneId) -> Operation {
        Operation::PickUp {
            arm,
            block: BlockId(b),
            zone,
        }
    }

    fn put(arm: ArmId, b: u32, zone: ZoneId) -> Operation {
        Operation::PutDown {
            arm,
            block: BlockId(b),
            zone,
        }
    }

    #[test]
    fn the_gantt_chart_has_a_row_per_arm_and_a_column_per_time_step() {
        let ws = crate::scenario::Scenario::default_scenario()
            .world
            .workspace()
            .clone();
        let d = ws.block_id("block_d").unwrap();
        let ops = [
            Operation::PickUp {
                arm: A1,
                block: d,
                zone: T1,
            },
            Operation::PutDown {
                arm: A1,
                block: d,
                zone: T2,
            },
        ];
        let (_, schedule) = Schedule::of(&ops);
        let chart = gantt(&ws, &ops, &schedule);
        assert_eq!(chart, "        t1  t2\n  arm1  Pd  Dd\n  arm2  .   .\n");
    }

    #[test]
    fn independent_arms_in_separate_zones_run_in_parallel() {
        // arm1 moves block 0 from t1 to t2 while arm2 moves block 1 from t3
        // to t4.
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A2, 1, T3),
            put(A2, 1, T4),
        ];
        let (order, s) = Schedule::of(&ops);
        assert_eq!(order.predecessors(1), vec![0]);
        assert_eq!(order.predecessors(2), Vec::<usize>::new());
        assert_eq!(order.predecessors(3), vec![2]);
        assert_eq!(s.time_steps, vec![vec![0, 2], vec![1, 3]]);
        assert_eq!(s.makespan(), 2);
        assert!(matches!(
            order
                .graph()
                .edges_connecting(NodeIndex::new(0), NodeIndex::new(1))
                .next()
                .unwrap()
                .weight(),
            Reason::Supports(Fact::Holding(..))
        ));
    }

    #[test]
    fn the_collision_rule_keeps_arms_out_of_each_other_s_zone() {
        // Same as above, but arm2's block starts on t1 too: the two pick-ups
        // do not interfere logically, yet both happen in t1.
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A2, 1, T1),
            put(A2, 1, T4),
        ];
        let (order, s) = Schedule::of(&ops);
        assert!(!order.precedes(0, 2));
        assert_eq!(s.time_steps, vec![vec![0], vec![1, 2], vec![3]]);
    }

    #[test]
    fn one_arm_is_sequential() {
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A1, 1, T3),
            put(A1, 1, T4),
        ];
        let (order, s) = Schedule::of(&ops);
        // put(0) -> pick(1) through arm-empty; the reduction drops 0 -> 2.
        assert_eq!(order.predecessors(2), vec![1]);
        assert!(order.precedes(0, 3));
        assert_eq!(order.graph().edge_count(), 3);
        assert_eq!(s.makespan(), 4);
    }

    #[test]
    fn stacking_waits_for_the_tower_it_builds_on() {
        // arm1 puts block 0 on t2; arm2 then stacks block 1 on it. arm2's
        // pick-up of block 1 on t3 can happen at once.
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A2, 1, T3),
            Operation::Stack {
                arm: A2,
                top: BlockId(1),
                bottom: BlockId(0),
                zone: T2,
            },
        ];
        let (order, s) = Schedule::of(&ops);
        assert_eq!(order.predecessors(3), vec![1, 2]);
        assert_eq!(s.time_steps, vec![vec![0, 2], vec![1], vec![3]]);
    }

    #[test]
    fn moves_are_handed_to_idle_arms_that_reach_both_zones() {
        use crate::world::Block;
        use crate::world::RobotArm;
        use crate::world::Zone;
        let zones = (1..=4)
            .map(|i| Zone::new(ZoneId(0), format!("t{i}")))
            .collect();
        let arm = |name: &str, reach: Vec<ZoneId>| RobotArm {
            id: ArmId(0),
            name: name.into(),
            reach,
            grippers: 1,
            travel: None,
            duration: 1,
        };
        // arm1 reaches everything, arm2 only t3 and t4.
        let ws = Workspace::new(
            zones,
            vec![arm("arm1", vec![T1, T2, T3, T4]), arm("arm2", vec![T3, T4])],
            (0..2)
                .map(|i| Block::new(BlockId(i), format!("b{i}")))
                .collect(),
        )
        .unwrap();
        // arm1 does both moves; the second one (t3 -> t4) can go to arm2.
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A1, 1, T3),
            put(A1, 1, T4),
        ];
        let moved = reassign_arms(&ws, &ops);
        assert_eq!(
            moved,
            [
                pick(A1, 0, T1),
                put(A1, 0, T2),
                pick(A2, 1, T3),
                put(A2, 1, T4)
            ]
        );
        let (best, _, s) = Schedule::best_of(&ws, &ops);
        assert_eq!(best, moved);
        assert_eq!(s.makespan(), 2);
        // The first move cannot go to arm2 (it does not reach t1).
        let ops = [
            pick(A1, 1, T3),
            put(A1, 1, T4),
            pick(A1, 0, T1),
            put(A1, 0, T2),
        ];
        let moved = reassign_arms(&ws, &ops);
        assert_eq!(moved[0].arm(), A1);
        assert_eq!(
            moved[2].arm(),
            A1,
            "arm1 is idle by then, so it keeps the move"
        );
        // A block held at the start keeps its arm.
        let ops = [put(A1, 1, T4), pick(A1, 0, T1), put(A1, 0, T2)];
        assert_eq!(reassign_arms(&ws, &ops)[0].arm(), A1);
    }

    /// Two arms over four tables, block 0 heavy (`duration = 3`), arm2
    /// slow (`duration = 2`).
    fn timed() -> Workspace {
        use crate::world::{Block, RobotArm, Zone};
        let zones = (1..=4)
            .map(|i| Zone::new(ZoneId(0), format!("t{i}")))
            .collect();
        let mut arms = vec![
            RobotArm::new(A1, "arm1", vec![T1, T2, T3, T4]),
            RobotArm::new(A2, "arm2", vec![T1, T2, T3, T4]),
        ];
        arms[1].duration = 2;
        let mut blocks: Vec<Block> = (0..2)
            .map(|i| Block::new(BlockId(i), format!("b{i}")))
            .collect();
        blocks[0].duration = 3;
        Workspace::new(zones, arms, blocks).unwrap()
    }

    #[test]
    fn steps_last_their_block_s_duration_times_their_arm_s() {
        let ws = timed();
        assert_eq!(ws.duration(&pick(A1, 0, T1)), 3);
        assert_eq!(ws.duration(&pick(A2, 0, T1)), 6);
        assert_eq!(ws.duration(&pick(A2, 1, T1)), 2);
        assert_eq!(ws.duration(&pick(A1, 1, T1)), 1);
        assert!(!ws.unit_durations());
        // arm1 carries the heavy block t1 -> t2 (0-3, 3-6) while arm2
        // carries block 1 t3 -> t4 (0-2, 2-4).
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A2, 1, T3),
            put(A2, 1, T4),
        ];
        let (_, s) = Schedule::of_in(&ws, &ops);
        assert_eq!(s.time_of, vec![0, 3, 0, 2]);
        assert_eq!(s.durations, vec![3, 3, 2, 2]);
        assert_eq!(s.makespan(), 6);
        assert_eq!(s.time_steps.len(), 6);
        assert_eq!(s.time_steps[1], Vec::<usize>::new());
        assert_eq!(s.running()[2], vec![0, 3]);
        assert_eq!(s.ended_by(4), vec![0, 2, 3]);
        assert_eq!(s.check(&ws, &ops), Ok(()));
        assert_eq!(
            gantt(&ws, &ops, &s),
            "        t1   t2  t3   t4   t5  t6\n  arm1  Pb0  =   =    Db0  =   =\n  arm2  Pb1  =   Db1  =    .   .\n"
        );
        assert_eq!(Schedule::sequential(&ws, &ops).makespan(), 10);
        // Both blocks from t1: the zone is busy for the heavy pick-up, so
        // arm2's pick-up waits until 3.
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A2, 1, T1),
            put(A2, 1, T4),
        ];
        let (_, s) = Schedule::of_in(&ws, &ops);
        assert_eq!(s.time_of, vec![0, 3, 3, 5]);
        assert_eq!(s.makespan(), 7);
        assert_eq!(s.check(&ws, &ops), Ok(()));
    }

    #[test]
    fn the_schedule_check_names_the_rule_a_schedule_breaks() {
        let ws = timed();
        let ops = [
            pick(A1, 0, T1),
            put(A1, 0, T2),
            pick(A2, 1, T1),
            put(A2, 1, T4),
        ];
        let bad = Schedule::from_starts(vec![0, 3, 1, 3], vec![3, 3, 2, 2]);
        assert_eq!(
            bad.check(&ws, &ops).map_err(|e| e.to_string()),
            Err("time 2: steps 1 and 3 both work in t1".to_string())
        );
        let early = Schedule::from_starts(vec![0, 2, 3, 5], vec![3, 3, 2, 2]);
        assert_eq!(
            early.check(&ws, &ops),
            Err(ScheduleViolation::Order {
                earlier: 1,
                later: 2
            })
        );
        let short = Schedule::from_starts(vec![0, 3, 6, 8], vec![3, 3, 1, 2]);
        assert!(matches!(
            short.check(&ws, &ops),
            Err(ScheduleViolation::Duration { step: 3, .. })
        ));
        // One arm's next grasp while it still places a block: its gripper
        // is not free before the put-down ends.
        let ops = [pick(A1, 0, T1), put(A1, 0, T2), pick(A1, 1, T3)];
        let both = Schedule::from_starts(vec![0, 3, 4], vec![3, 3, 1]);
        assert_eq!(
            both.check(&ws, &ops),
            Err(ScheduleViolation::Order {
                earlier: 2,
                later: 3
            })
        );
    }

    #[test]
    fn interference_covers_deletes_and_conflicts() {
        let unstack = Operation::Unstack {
            arm: A1,
            top: BlockId(1),
            bottom: BlockId(0),
            zone: T1,
        };
        // Picking block 0 up needs it clear, which the unstack adds.
        assert_eq!(
            interference(&unstack, &pick(A2, 0, T1)),
            Some(Reason::Supports(Fact::Clear(BlockId(0))))
        );
        // A stack onto block 0 deletes (clear 0), which a later pick-up of 0
        // needs: the pick-up may not move before it.
        let stack = Operation::Stack {
            arm: A2,
            top: BlockId(2),
            bottom: BlockId(0),
            zone: T1,
        };
        assert_eq!(
            interference(&stack, &pick(A1, 0, T1)),
            Some(Reason::Deletes(Fact::Clear(BlockId(0))))
        );
        // One step deletes what the other adds: kept in order.
        assert_eq!(
            interference(&pick(A1, 1, T2), &put(A2, 1, T2)),
            Some(Reason::Conflicts(Fact::OnTable(BlockId(1))))
        );
        assert_eq!(interference(&pick(A1, 0, T1), &pick(A2, 1, T2)), None);
    }
}
