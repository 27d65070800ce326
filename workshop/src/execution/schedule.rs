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
//! **Schedule.** Steps are placed greedily in plan order into the earliest
//! time step after all their predecessors in which (1) their arm does
//! nothing else (an arm does one action per time step) and (2) no other arm
//! works in their zone (the collision rule). Two steps in one time step are
//! therefore never ordered, so any order within a time step is valid; the
//! makespan is the number of time steps. Greedy list scheduling is not
//! optimal in general, but it never exceeds the plan length.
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

/// Plan steps grouped into time steps.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// `time_steps[t]`: the 0-based plan steps acting at time `t`, in plan
    /// order. Any order within a time step is valid.
    pub time_steps: Vec<Vec<usize>>,
    /// `time_of[i]`: the time step of plan step `i`.
    pub time_of: Vec<usize>,
}

impl Schedule {
    /// Schedules `ops` (a valid sequential plan) as described in the module
    /// documentation.
    pub fn new(ops: &[Operation], order: &PartialOrder) -> Schedule {
        Schedule::build(None, ops, order)
    }

    /// [`Schedule::new`] in `ws`: a step also waits for a time step in which
    /// the arms of its rail leave room for it ([`crate::world::rail`]).
    pub fn new_in(ws: &Workspace, ops: &[Operation], order: &PartialOrder) -> Schedule {
        Schedule::build(Some(ws), ops, order)
    }

    fn build(ws: Option<&Workspace>, ops: &[Operation], order: &PartialOrder) -> Schedule {
        let mut time_steps: Vec<Vec<usize>> = Vec::new();
        let mut time_of = Vec::with_capacity(ops.len());
        for (i, op) in ops.iter().enumerate() {
            let mut t = order
                .predecessors(i)
                .iter()
                .map(|&p| time_of[p] + 1)
                .max()
                .unwrap_or(0);
            while t < time_steps.len()
                && (time_steps[t]
                    .iter()
                    .any(|&k| ops[k].arm() == op.arm() || ops[k].zone() == op.zone())
                    || ws.is_some_and(|ws| !rails_allow(ws, ops, &time_steps[t], op)))
            {
                t += 1;
            }
            if t == time_steps.len() {
                time_steps.push(Vec::new());
            }
            time_steps[t].push(i);
            time_of.push(t);
        }
        Schedule {
            time_steps,
            time_of,
        }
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

    /// The number of time steps.
    pub fn makespan(&self) -> usize {
        self.time_steps.len()
    }
}

/// The schedule as a text Gantt chart: a row per arm, a column per time
/// step, each cell the action's letter (`P`ick-up, `D` put-down, `S`tack,
/// `U`nstack) and the moved block's short name (the part after its last
/// `_`), `.` where the arm waits.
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
            cells[ops[i].arm().index()][t] = short(&ops[i]);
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

/// A time step in which the arms of a rail cannot all stand in order.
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
/// at the start (`t = 0`) and during time step `t` (1-based), `None` for an
/// arm on no rail. An arm that acts is over the zone it works in; an idle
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
    for (t, step) in schedule.time_steps.iter().enumerate() {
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

/// The earliest time step for `op` (plan step `i`) after every earlier
/// interfering step, in which neither its arm nor its zone is busy.
fn earliest(
    ws: &Workspace,
    ops: &[Operation],
    time_of: &[usize],
    steps: &[Vec<usize>],
    i: usize,
    op: &Operation,
) -> usize {
    let mut t = (0..i)
        .filter(|&k| interference_in(ws, &ops[k], op).is_some())
        .map(|k| time_of[k] + 1)
        .max()
        .unwrap_or(0);
    while t < steps.len()
        && (steps[t]
            .iter()
            .any(|&k| ops[k].arm() == op.arm() || ops[k].zone() == op.zone())
            || !rails_allow(ws, ops, &steps[t], op))
    {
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
    let mut time_of = vec![0; n];
    let mut steps: Vec<Vec<usize>> = Vec::new();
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
            let mut best = (earliest(ws, &ops, &time_of, &steps, i, &ops[i]), original);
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
                let t = earliest(ws, &ops, &time_of, &steps, i, &with_arm(&ops[i], arm.id));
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
        let t = earliest(ws, &ops, &time_of, &steps, i, &ops[i]);
        if t == steps.len() {
            steps.push(Vec::new());
        }
        steps[t].push(i);
        time_of[i] = t;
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
