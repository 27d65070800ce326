//! Plan execution: plan steps become arm operations applied to the world.
//!
//! A plan (from either backend, or read from a `sas_plan` file) names
//! actions and objects as text. [`to_operation`] maps one step onto an
//! [`Operation`], refusing unknown action names, wrong arities and unknown
//! objects; [`PlanExecutor`] then applies the operations one at a time.
//!
//! Execution is atomic per step: a step either applies completely or is
//! refused by [`World::apply`], which changes nothing. A refused step stops
//! the execution, and the world stays as it was after the last step that
//! applied (that is, as before the failing step). The [`ExecutionError`]
//! says which step (1-based, as in the plan file), which action, why, and
//! which PDDL precondition was false.
//!
//! Translating every step happens before the first one runs, so a plan with
//! a misspelled name leaves the world untouched.
//!
//! Plans of the assignment's domain `blocks-world` name no zone in `stack`
//! and `unstack`. [`resolve`] translates them against the state at each
//! step (on a copy of the world), checking each step with the simulation's
//! rules as it goes, so a step that the sample domain allows and the
//! simulation does not (stacking onto a block another arm holds) is refused
//! with its reason before anything moves.
//!
//! The executor does not own the world: the caller (CLI, GUI) does, and may
//! draw it between steps.

use planners::task::Cost;
use planners::{Plan, PlanStep};

use crate::world::{ActionError, Event, World};
use crate::world::{ActionKind, Gripper, Hand, Operation, MOVE_ON_RAIL};
use crate::world::{ArmId, BlockId, Workspace, ZoneId};

/// Why a plan step does not name an operation of this workspace.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StepError {
    /// The step's action is none of the domain's.
    #[error("unknown action `{action}`; the domain has pick-up, put-down, stack and unstack")]
    UnknownAction {
        /// The action name as the plan writes it.
        action: String,
    },
    /// The step has too few or too many arguments for its action.
    #[error("`{action}` takes {expected} arguments, not {found}")]
    Arity {
        /// The action name as the plan writes it.
        action: String,
        /// How many arguments the action takes.
        expected: usize,
        /// How many the step gives.
        found: usize,
    },
    /// An argument names no object of the workspace, or one of the wrong
    /// kind (a block where an arm belongs).
    #[error("there is no {kind} named `{name}`")]
    UnknownObject {
        /// What the argument's position calls for: "arm", "block" or "zone".
        kind: &'static str,
        /// The argument as the plan writes it.
        name: String,
    },
    /// A table action of the wrong form for its zone: `pick-up`/`put-down`
    /// on a zone with slots, or `pick-up-slotted`/`put-down-slotted` on one
    /// without.
    #[error("{zone} {}; use `{expected}`", if *.slotted { "has slots" } else { "has no slots" })]
    SlotForm {
        /// The zone the table action is on.
        zone: String,
        /// Whether that zone has slots.
        slotted: bool,
        /// The action name to use instead (with the step's gripper suffix).
        expected: String,
    },
    /// A step whose form does not fit its arm: a gripper suffix on a
    /// one-gripper arm's action, or none on a two-gripper arm's.
    #[error("{arm} has {}; use `{expected}`", if *.two { "two grippers" } else { "one gripper" })]
    GripperForm {
        /// The arm of the step.
        arm: String,
        /// Whether that arm has two grippers.
        two: bool,
        /// The action name to use instead.
        expected: String,
    },
    /// A two-gripper arm's step that names another gripper than the one
    /// the block is in or goes to (a small block goes into the left gripper
    /// when it is free, a block that is not small into both).
    #[error("{arm} {why}; use `{expected}`")]
    WrongGripper {
        /// The two-gripper arm of the step.
        arm: String,
        /// Which gripper the block is in or must go to, as a phrase.
        why: String,
        /// The action name to use instead.
        expected: String,
    },
    /// A move of the wrong form for its arm: `move` for an arm on a
    /// travelling rail (which is `move-on-rail` with the rail), or
    /// `move-on-rail` for an arm on its own track or naming another rail.
    #[error("{arm} {why}; use `{expected}`")]
    MoveForm {
        /// The moving arm.
        arm: String,
        /// What is wrong with the step's form.
        why: String,
        /// The action name to use instead.
        expected: String,
    },
    /// The free-slot counts of a slotted step are not those of the state.
    #[error("{zone} has {free} free slots, so this step's counts must be {before} {after}")]
    WrongCount {
        /// The slotted zone of the step.
        zone: String,
        /// Its free slots in the state the step runs in.
        free: u32,
        /// The count object the step must give before the action.
        before: String,
        /// The count object the step must give after it.
        after: String,
    },
}

/// The action names of `domains/slots.pddl` for table actions on a zone
/// with slots; their arguments are those of `pick-up`/`put-down` followed
/// by the zone's free-slot counts before and after. A two-gripper arm's
/// forms (`domains/grippers-slots.pddl`, `domains/travel-slots.pddl`) add
/// the gripper suffix: `pick-up-slotted-left`.
pub const PICK_UP_SLOTTED: &str = "pick-up-slotted";
/// See [`PICK_UP_SLOTTED`].
pub const PUT_DOWN_SLOTTED: &str = "put-down-slotted";

/// The kind of a step's action and whether it is a slotted table action.
fn action_kind(name: &str) -> Option<(ActionKind, bool)> {
    match name {
        PICK_UP_SLOTTED => Some((ActionKind::PickUp, true)),
        PUT_DOWN_SLOTTED => Some((ActionKind::PutDown, true)),
        _ => ActionKind::from_pddl_name(name).map(|k| (k, false)),
    }
}

/// A two-gripper action name split into the action of `domain.pddl` (or
/// its slotted form) and the hand its suffix names: `stack-right` is
/// `stack` with the right gripper, `put-down-slotted-both` is
/// `put-down-slotted` with both. Other names come back unchanged, with no
/// hand.
fn split_hand(name: &str) -> (&str, Option<Hand>) {
    let hands = [
        Hand::One(Gripper::Left),
        Hand::One(Gripper::Right),
        Hand::Both,
    ];
    for hand in hands {
        if let Some(base) = name.strip_suffix(hand.suffix()) {
            if action_kind(base).is_some() {
                return (base, Some(hand));
            }
        }
    }
    (name, None)
}

/// Why a step could not be executed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StepFailure {
    /// The step names no operation of the workspace.
    #[error(transparent)]
    Translate(#[from] StepError),
    /// The simulation refused the operation: `precondition` is the PDDL
    /// atom that is false.
    #[error("{}{error}", .precondition.as_ref().map(|p| format!("precondition {p} is false: ")).unwrap_or_default())]
    Refused {
        /// Why the simulation refused it.
        error: ActionError,
        /// The false precondition as a PDDL atom, when one is to blame.
        precondition: Option<String>,
    },
}

/// A failed plan step. Returned boxed: it is large and rare.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("step {step} {action}: {reason}")]
pub struct ExecutionError {
    /// 1-based, as in plan files.
    pub step: usize,
    /// The step as written: `(stack arm1 block_a block_b table1)`.
    pub action: String,
    /// Why it failed.
    pub reason: StepFailure,
}

/// Maps a plan step onto an operation of `ws`.
pub fn to_operation(ws: &Workspace, step: &PlanStep) -> Result<Operation, StepError> {
    operation(ws, step, None)
}

/// Maps a plan step onto an operation in the state `world`: the forms of
/// `domain.pddl` as [`to_operation`] does, and also the 3-argument `stack`
/// and `unstack` of the assignment's domain, whose zone is the one the
/// tower stands in at this step (for a held block, the first zone the arm
/// reaches).
pub fn to_operation_in(world: &World, step: &PlanStep) -> Result<Operation, StepError> {
    operation(world.workspace(), step, Some(world))
}

fn operation(
    ws: &Workspace,
    step: &PlanStep,
    world: Option<&World>,
) -> Result<Operation, StepError> {
    if step.action == ActionKind::Move.pddl_name() || step.action == MOVE_ON_RAIL {
        return move_operation(ws, step);
    }
    let (base, hand) = split_hand(&step.action);
    let op = operation_of(ws, step, base, world).map_err(|e| match e {
        // The table form to use keeps the step's gripper.
        StepError::SlotForm {
            zone,
            slotted,
            expected,
        } => StepError::SlotForm {
            zone,
            slotted,
            expected: format!("{expected}{}", hand.map_or("", Hand::suffix)),
        },
        e => e,
    })?;
    let slotted = action_kind(base).is_some_and(|(_, s)| s);
    check_hand(ws, world, &op, hand, slotted)?;
    Ok(op)
}

/// A `move` or `move-on-rail` step: arm, (rail,) from, to. Whether the
/// arm travels, is over `from` and may go to `to` is the simulation's
/// question; the form must fit the arm's track.
fn move_operation(ws: &Workspace, step: &PlanStep) -> Result<Operation, StepError> {
    let on_rail = step.action == MOVE_ON_RAIL;
    let arity = if on_rail { 4 } else { 3 };
    if step.args.len() != arity {
        return Err(StepError::Arity {
            action: step.action.clone(),
            expected: arity,
            found: step.args.len(),
        });
    }
    let unknown = |kind: &'static str, name: &str| StepError::UnknownObject {
        kind,
        name: name.to_string(),
    };
    let a = &step.args;
    let arm = ws.arm_id(&a[0]).ok_or_else(|| unknown("arm", &a[0]))?;
    let zone = |n: &str| ws.zone_id(n).ok_or_else(|| unknown("location", n));
    let (from, to) = (zone(&a[arity - 2])?, zone(&a[arity - 1])?);
    let rail = ws.travel_rail_of(arm).map(|r| ws.rails()[r].name.clone());
    let expected = || {
        let op = Operation::Move { arm, from, to };
        to_plan_step(ws, &op).to_string()
    };
    let why = match (&rail, on_rail) {
        (Some(r), false) => Some(format!("travels on rail {r}")),
        (None, true) => Some("travels on its own track, not on a shared rail".to_string()),
        (Some(r), true) if *r != a[1] => Some(format!("travels on rail {r}, not on {}", a[1])),
        _ => None,
    };
    if let Some(why) = why {
        return Err(StepError::MoveForm {
            arm: a[0].clone(),
            why,
            expected: expected(),
        });
    }
    Ok(Operation::Move { arm, from, to })
}

/// Checks the gripper a step names against its arm and, given the state,
/// against the gripper the simulation uses ([`World::hand_for`]).
/// `slotted`: the step is a slotted table action, whose expected name
/// keeps `-slotted`.
fn check_hand(
    ws: &Workspace,
    world: Option<&World>,
    op: &Operation,
    named: Option<Hand>,
    slotted: bool,
) -> Result<(), StepError> {
    let arm = ws.arm_name(op.arm());
    let two = ws.two_grippers(op.arm());
    let Some(block) = op.block() else {
        return Ok(());
    };
    let small = ws.is_small(block);
    let expected = match world {
        Some(w) => w.hand_for(op),
        None if !two => Hand::Only,
        None if !small => Hand::Both,
        None => match named {
            Some(h @ Hand::One(_)) => h,
            _ => Hand::One(Gripper::Left),
        },
    };
    let slot = if slotted { "-slotted" } else { "" };
    let name = |h: Hand| format!("{}{slot}{}", op.kind().pddl_name(), h.suffix());
    match named {
        None if two => Err(StepError::GripperForm {
            arm,
            two,
            expected: name(expected),
        }),
        Some(_) if !two => Err(StepError::GripperForm {
            arm,
            two,
            expected: name(Hand::Only),
        }),
        Some(h) if h != expected => {
            let block = ws.block_name(block);
            let why = match expected {
                Hand::Both => format!("needs both grippers for {block}, which is not small"),
                _ if !small => format!("holds {block} in one gripper only if it is small"),
                Hand::One(g) if op.kind().grasps() => format!(
                    "takes the small {block} into its {} gripper{}",
                    g.name(),
                    if g == Gripper::Left {
                        ", which is free"
                    } else {
                        ", as the left one is busy"
                    }
                ),
                Hand::One(g) => format!("holds {block} in its {} gripper", g.name()),
                Hand::Only => String::new(),
            };
            Err(StepError::WrongGripper {
                arm,
                why,
                expected: name(expected),
            })
        }
        _ => Ok(()),
    }
}

/// [`operation`] for the action name `base` without its gripper suffix.
fn operation_of(
    ws: &Workspace,
    step: &PlanStep,
    base: &str,
    world: Option<&World>,
) -> Result<Operation, StepError> {
    let (kind, slotted) = action_kind(base).ok_or_else(|| StepError::UnknownAction {
        action: step.action.clone(),
    })?;
    let towers = matches!(kind, ActionKind::Stack | ActionKind::Unstack);
    let zoneless = towers && world.is_some() && step.args.len() == 3;
    let arity = kind.arity() + if slotted { 2 } else { 0 };
    if step.args.len() != arity && !zoneless {
        return Err(StepError::Arity {
            action: step.action.clone(),
            expected: arity,
            found: step.args.len(),
        });
    }
    if slotted {
        return slotted_operation(ws, step, kind, world);
    }
    let unknown = |kind: &'static str, name: &str| StepError::UnknownObject {
        kind,
        name: name.to_string(),
    };
    let a = &step.args;
    let arm = ws.arm_id(&a[0]).ok_or_else(|| unknown("arm", &a[0]))?;
    let block = ws.block_id(&a[1]).ok_or_else(|| unknown("block", &a[1]))?;
    let named_zone = || {
        let zone_arg = a.last().map_or("", String::as_str);
        ws.zone_id(zone_arg)
            .ok_or_else(|| unknown("location", zone_arg))
    };
    let table_zone = |expected: &'static str| {
        let zone = named_zone()?;
        match ws.slots(zone) {
            None => Ok(zone),
            Some(_) => Err(StepError::SlotForm {
                zone: ws.zone_name(zone),
                slotted: true,
                expected: expected.to_string(),
            }),
        }
    };
    Ok(match kind {
        // Moves are read by `move_operation`; a move has no block.
        ActionKind::Move => {
            return Err(StepError::UnknownAction {
                action: step.action.clone(),
            })
        }
        ActionKind::PickUp => Operation::PickUp {
            arm,
            block,
            zone: table_zone(PICK_UP_SLOTTED)?,
        },
        ActionKind::PutDown => Operation::PutDown {
            arm,
            block,
            zone: table_zone(PUT_DOWN_SLOTTED)?,
        },
        ActionKind::Stack | ActionKind::Unstack => {
            let bottom = ws.block_id(&a[2]).ok_or_else(|| unknown("block", &a[2]))?;
            let zone = match world {
                // stack: the tower of the bottom block; unstack: of the top.
                Some(w) if zoneless && kind == ActionKind::Stack => tower_zone(w, arm, bottom),
                Some(w) if zoneless => tower_zone(w, arm, block),
                _ => named_zone()?,
            };
            tower_operation(kind, arm, block, bottom, zone)
        }
    })
}

/// A `stack` or `unstack` of `top` on or off `bottom` in `zone`.
fn tower_operation(
    kind: ActionKind,
    arm: ArmId,
    top: BlockId,
    bottom: BlockId,
    zone: ZoneId,
) -> Operation {
    if kind == ActionKind::Stack {
        Operation::Stack {
            arm,
            top,
            bottom,
            zone,
        }
    } else {
        Operation::Unstack {
            arm,
            top,
            bottom,
            zone,
        }
    }
}

/// A `pick-up-slotted` or `put-down-slotted` step: arm, block, zone, the
/// free-slot counts before and after. The counts are checked against
/// `world` when it is given (they are part of the state, not of the
/// operation).
fn slotted_operation(
    ws: &Workspace,
    step: &PlanStep,
    kind: ActionKind,
    world: Option<&World>,
) -> Result<Operation, StepError> {
    let unknown = |kind: &'static str, name: &str| StepError::UnknownObject {
        kind,
        name: name.to_string(),
    };
    let a = &step.args;
    let arm = ws.arm_id(&a[0]).ok_or_else(|| unknown("arm", &a[0]))?;
    let block = ws.block_id(&a[1]).ok_or_else(|| unknown("block", &a[1]))?;
    let zone = ws
        .zone_id(&a[2])
        .ok_or_else(|| unknown("location", &a[2]))?;
    let count = |name: &str| {
        name.strip_prefix("count")
            .and_then(|d| d.parse::<u32>().ok())
            .filter(|&n| n <= ws.max_slots() && crate::world::is_count_name(name))
            .ok_or_else(|| unknown("count", name))
    };
    let (before, after) = (count(&a[3])?, count(&a[4])?);
    if ws.slots(zone).is_none() {
        return Err(StepError::SlotForm {
            zone: ws.zone_name(zone),
            slotted: false,
            expected: kind.pddl_name().to_string(),
        });
    }
    if let Some(free) = world.and_then(|w| w.free_slots(zone)) {
        let expected = match kind {
            ActionKind::PickUp => (free, free + 1),
            _ => (free, free.wrapping_sub(1)),
        };
        // An empty zone's put-down is refused by the simulation with its
        // reason (no free slot); only counts that disagree with the state
        // are a translation error.
        if (before, after) != expected && !(kind == ActionKind::PutDown && free == 0) {
            return Err(StepError::WrongCount {
                zone: ws.zone_name(zone),
                free,
                before: crate::pddl::export::count_name(expected.0),
                after: crate::pddl::export::count_name(expected.1),
            });
        }
    }
    Ok(match kind {
        ActionKind::PickUp => Operation::PickUp { arm, block, zone },
        _ => Operation::PutDown { arm, block, zone },
    })
}

/// The zone a 3-argument `stack` or `unstack` works in: the zone of
/// `block`'s tower. A held block is in no zone; then the first zone `arm`
/// reaches stands in. The simulation checks the arm's reach before it looks
/// for the block, so with that zone the refusal is about the block (held by
/// another arm), not about the zone.
fn tower_zone(world: &World, arm: ArmId, block: BlockId) -> ZoneId {
    let ws = world.workspace();
    world.zone_of(block).unwrap_or_else(|| {
        (0..ws.zones().len() as u32)
            .map(ZoneId)
            .find(|&z| ws.can_reach(arm, z))
            .unwrap_or(ZoneId(0))
    })
}

/// Translates and checks `plan` step by step on a copy of `world`, so that
/// each 3-argument `stack`/`unstack` of the assignment's domain gets its
/// zone from the state at that step. Every step goes through the
/// simulation's rules ([`World::apply`]); the first step that is not an
/// operation or is refused is the error, and `world` is untouched either way.
pub fn resolve(world: &World, plan: &Plan) -> Result<Vec<Operation>, Box<ExecutionError>> {
    let mut w = world.clone();
    let mut ops = Vec::with_capacity(plan.len());
    for (i, s) in plan.steps.iter().enumerate() {
        let fail = |reason| {
            Box::new(ExecutionError {
                step: i + 1,
                action: s.to_string(),
                reason,
            })
        };
        let op = to_operation_in(&w, s).map_err(|e| fail(e.into()))?;
        w.apply(&op).map_err(|error| {
            fail(StepFailure::Refused {
                precondition: precondition_in(&w, &op, &error),
                error,
            })
        })?;
        ops.push(op);
    }
    Ok(ops)
}

/// The false PDDL precondition of `op`, refused in `world` with `error`:
/// [`ActionError::precondition`], except that a two-gripper arm that does
/// not hold the block lacks `(in-left a b)` or `(in-right a b)` (the
/// gripper its step names), not `(holding a b)`.
pub fn precondition_in(world: &World, op: &Operation, error: &ActionError) -> Option<String> {
    let ws = world.workspace();
    if let ActionError::NotHolding { arm, block, .. } = error {
        if ws.two_grippers(op.arm()) {
            let side = match world.hand_for(op) {
                Hand::One(Gripper::Right) => "right",
                _ => "left",
            };
            return Some(format!("(in-{side} {arm} {block})"));
        }
    }
    error.precondition(op.kind())
}

/// The plan step of `op` applied in `world`: [`to_plan_step`]'s, except
/// that a two-gripper arm's step names the gripper the state gives, and a
/// pick-up or put-down on a zone with slots is `pick-up-slotted` or
/// `put-down-slotted` (with the gripper suffix for a two-gripper arm) with
/// the zone's free-slot counts before and after.
pub fn to_plan_step_in(world: &World, op: &Operation) -> PlanStep {
    let ws = world.workspace();
    let mut step = to_plan_step(ws, op);
    let suffix = if ws.two_grippers(op.arm()) && !op.is_move() {
        world.hand_for(op).suffix()
    } else {
        ""
    };
    if !suffix.is_empty() {
        step.action = format!("{}{suffix}", op.kind().pddl_name());
    }
    let table = matches!(op, Operation::PickUp { .. } | Operation::PutDown { .. });
    if let Some(free) = world.free_slots(op.zone()).filter(|_| table) {
        // A put-down on a full zone is written as the step that would need
        // one free slot (count1 to count0), whose false precondition is
        // the one the simulation names ((free-slots z count1)); a pick-up
        // from an empty zone (which the simulation refuses: no block there)
        // as the one that would need a tower there.
        let slots = ws.slots(op.zone()).unwrap_or(1).max(1);
        let (action, before, after) = match op.kind() {
            ActionKind::PickUp => {
                let before = free.min(slots - 1);
                (PICK_UP_SLOTTED, before, before + 1)
            }
            _ => (PUT_DOWN_SLOTTED, free.max(1), free.max(1) - 1),
        };
        step.action = format!("{action}{suffix}");
        step.args.push(crate::pddl::export::count_name(before));
        step.args.push(crate::pddl::export::count_name(after));
    }
    step
}

/// The plan steps of `ops` executed from `world` ([`to_plan_step_in`] on
/// the state before each step). Steps after one the simulation refuses
/// keep the counts of the state before the refused step.
pub fn plan_steps(world: &World, ops: &[Operation]) -> Vec<PlanStep> {
    let mut w = world.clone();
    ops.iter()
        .map(|op| {
            let step = to_plan_step_in(&w, op);
            let _ = w.apply(op);
            step
        })
        .collect()
}

/// The plan step of an operation: `(unstack arm1 block_a block_b table1)`,
/// in the form of `domain.pddl` (for zones with slots see
/// [`to_plan_step_in`]). A two-gripper arm's step names `-both` for a block
/// that is not small and `-left` for a small one: which gripper holds a
/// small block depends on the state, which [`to_plan_step_in`] knows.
pub fn to_plan_step(ws: &Workspace, op: &Operation) -> PlanStep {
    let Some(block) = op.block() else {
        return move_step(ws, op);
    };
    let mut args = vec![ws.arm_name(op.arm()), ws.block_name(block)];
    args.extend(op.other_block().map(|b| ws.block_name(b)));
    args.push(ws.zone_name(op.zone()));
    let hand = match (ws.two_grippers(op.arm()), ws.is_small(block)) {
        (false, _) => Hand::Only,
        (true, false) => Hand::Both,
        (true, true) => Hand::One(Gripper::Left),
    };
    PlanStep {
        action: format!("{}{}", op.kind().pddl_name(), hand.suffix()),
        args,
    }
}

/// The plan step of a move: `(move arm from to)`, or for an arm on a
/// travelling rail `(move-on-rail arm rail from to)`.
fn move_step(ws: &Workspace, op: &Operation) -> PlanStep {
    let Operation::Move { arm, from, to } = *op else {
        return PlanStep {
            action: op.kind().pddl_name().to_string(),
            args: Vec::new(),
        };
    };
    let mut args = vec![ws.arm_name(arm)];
    let action = match ws.travel_rail_of(arm) {
        Some(r) => {
            args.push(ws.rails()[r].name.clone());
            MOVE_ON_RAIL
        }
        None => ActionKind::Move.pddl_name(),
    };
    args.push(ws.zone_name(from));
    args.push(ws.zone_name(to));
    PlanStep {
        action: action.to_string(),
        args,
    }
}

/// Translates every step of `plan`; the first bad step is the error.
pub fn translate(ws: &Workspace, plan: &Plan) -> Result<Vec<Operation>, Box<ExecutionError>> {
    plan.steps
        .iter()
        .enumerate()
        .map(|(i, s)| {
            to_operation(ws, s).map_err(|e| {
                Box::new(ExecutionError {
                    step: i + 1,
                    action: s.to_string(),
                    reason: e.into(),
                })
            })
        })
        .collect()
}

/// Executes a translated plan step by step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlanExecutor {
    steps: Vec<PlanStep>,
    ops: Vec<Operation>,
    next: usize,
    cost: Cost,
}

impl PlanExecutor {
    /// Translates the whole plan up front (see the module documentation).
    pub fn new(ws: &Workspace, plan: &Plan) -> Result<PlanExecutor, Box<ExecutionError>> {
        Ok(PlanExecutor {
            ops: translate(ws, plan)?,
            steps: plan.steps.clone(),
            next: 0,
            cost: 0,
        })
    }

    /// An executor for operations built in code (the GUI's manual moves,
    /// tests).
    pub fn from_operations(ws: &Workspace, ops: Vec<Operation>) -> PlanExecutor {
        PlanExecutor {
            steps: ops.iter().map(|op| to_plan_step(ws, op)).collect(),
            ops,
            next: 0,
            cost: 0,
        }
    }

    /// The plan's steps as operations of the workspace, in plan order.
    pub fn operations(&self) -> &[Operation] {
        &self.ops
    }

    /// The number of steps of the plan, run or not.
    pub fn len(&self) -> usize {
        self.ops.len()
    }

    /// Whether the plan has no step (its goal held from the start).
    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// The 0-based index of the next step to run.
    pub fn next_index(&self) -> usize {
        self.next
    }

    /// Whether every step has run.
    pub fn is_finished(&self) -> bool {
        self.next >= self.ops.len()
    }

    /// The summed cost of the steps applied so far.
    pub fn cost(&self) -> Cost {
        self.cost
    }

    /// Applies the step at `index` (0-based) without moving the cursor; used
    /// to replay a parallel schedule in any order.
    pub fn apply_index(
        &self,
        world: &mut World,
        index: usize,
    ) -> Result<Event, Box<ExecutionError>> {
        let op = &self.ops[index];
        // A refused operation leaves the world unchanged, so the state in
        // which it was refused is `world` itself.
        world.apply(op).map_err(|error| {
            Box::new(ExecutionError {
                step: index + 1,
                action: self.steps[index].to_string(),
                reason: StepFailure::Refused {
                    precondition: precondition_in(world, op, &error),
                    error,
                },
            })
        })
    }

    /// Runs the next step. `None` when the plan is finished. After an error
    /// the cursor stays on the failing step.
    pub fn step(&mut self, world: &mut World) -> Option<Result<Event, Box<ExecutionError>>> {
        if self.is_finished() {
            return None;
        }
        let result = self.apply_index(world, self.next);
        if let Ok(e) = &result {
            self.cost += e.cost;
            self.next += 1;
        }
        Some(result)
    }

    /// Runs the remaining steps; stops at the first failure.
    pub fn run(&mut self, world: &mut World) -> Result<Vec<Event>, Box<ExecutionError>> {
        let mut events = Vec::new();
        while let Some(r) = self.step(world) {
            events.push(r?);
        }
        Ok(events)
    }
}

/// Executes a whole plan on `world`; on failure `world` is as before the
/// failing step.
pub fn execute(world: &mut World, plan: &Plan) -> Result<Vec<Event>, Box<ExecutionError>> {
    PlanExecutor::new(world.workspace(), plan)?.run(world)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    fn steps(lines: &[&str]) -> Plan {
        let steps: Vec<PlanStep> = lines
            .iter()
            .map(|l| {
                let words: Vec<&str> = l.split_whitespace().collect();
                PlanStep::new(words[0], &words[1..])
            })
            .collect();
        Plan {
            cost: steps.len() as Cost,
            steps,
            general_cost: false,
        }
    }

    /// The assignment's sample plan (section 6.5), with our zone arguments
    /// added to stack and unstack.
    const ASSIGNMENT_PLAN: [&str; 16] = [
        "unstack arm1 block_a block_b table1",
        "put-down arm1 block_a table1",
        "pick-up arm1 block_b table1",
        "put-down arm1 block_b table3",
        "unstack arm1 block_d block_e table2",
        "put-down arm1 block_d table2",
        "pick-up arm1 block_e table2",
        "put-down arm1 block_e table3",
        "pick-up arm1 block_c table1",
        "stack arm1 block_c block_e table3",
        "pick-up arm1 block_d table2",
        "stack arm1 block_d block_c table3",
        "pick-up arm1 block_b table3",
        "stack arm1 block_b block_d table3",
        "pick-up arm1 block_a table1",
        "stack arm1 block_a block_b table3",
    ];

    #[test]
    fn a_good_plan_runs_to_the_goal() {
        let s = Scenario::default_scenario();
        let mut w = s.world.clone();
        // Fast Downward's optimal one-arm plan (astar(lmcut()), cost 14).
        let plan = steps(&[
            "unstack arm1 block_d block_e table2",
            "put-down arm1 block_d table3",
            "pick-up arm1 block_e table2",
            "put-down arm1 block_e table3",
            "pick-up arm1 block_d table3",
            "stack arm1 block_d block_e table3",
            "pick-up arm1 block_c table1",
            "stack arm1 block_c block_d table3",
            "unstack arm1 block_a block_b table1",
            "put-down arm1 block_a table1",
            "pick-up arm1 block_b table1",
            "stack arm1 block_b block_c table3",
            "pick-up arm1 block_a table1",
            "stack arm1 block_a block_b table3",
        ]);
        let mut ex = PlanExecutor::new(w.workspace(), &plan).unwrap();
        assert!(!s.goal.holds(&w));
        let events = ex.run(&mut w).unwrap();
        assert_eq!(events.len(), 14);
        assert_eq!(ex.cost(), 14);
        assert!(ex.is_finished());
        assert!(ex.step(&mut w).is_none());
        assert!(s.goal.holds(&w), "{w}");
    }

    #[test]
    fn the_assignment_sample_plan_runs_but_misses_its_goal() {
        // It builds e, c, d, b, a (bottom to top); the goal is e, d, c, b, a.
        let s = Scenario::default_scenario();
        let mut w = s.world.clone();
        execute(&mut w, &steps(&ASSIGNMENT_PLAN)).unwrap();
        let missed: Vec<String> = s
            .goal
            .unsatisfied(&w)
            .iter()
            .map(|r| r.describe(w.workspace()))
            .collect();
        assert_eq!(
            missed,
            [
                "block_d on block_e",
                "block_c on block_d",
                "block_b on block_c"
            ]
        );
    }

    #[test]
    fn a_failing_step_stops_with_the_world_before_it() {
        let s = Scenario::default_scenario();
        let mut w = s.world.clone();
        let plan = steps(&[
            "unstack arm1 block_a block_b table1",
            "pick-up arm2 block_b table1",
            "stack arm2 block_b block_a table1",
        ]);
        let mut ex = PlanExecutor::new(w.workspace(), &plan).unwrap();
        ex.step(&mut w).unwrap().unwrap();
        ex.step(&mut w).unwrap().unwrap();
        let after_two = w.clone();
        let err = ex.step(&mut w).unwrap().unwrap_err();
        assert_eq!(
            err.to_string(),
            "step 3 (stack arm2 block_b block_a table1): precondition (clear block_a) is false: block_a is held by arm1"
        );
        assert_eq!(err.step, 3);
        assert_eq!(w, after_two);
        assert_eq!(ex.next_index(), 2);
        let mut w = s.world.clone();
        let err = execute(&mut w, &plan).unwrap_err();
        assert_eq!(err.step, 3);
        assert_eq!(w, after_two);
    }

    #[test]
    fn bad_names_and_arities_fail_before_anything_runs() {
        let s = Scenario::default_scenario();
        let ws = s.workspace();
        let err = |lines: &[&str]| {
            PlanExecutor::new(ws, &steps(lines))
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            err(&["pick-up arm1 block_c table1", "grab arm1 block_a"]),
            "step 2 (grab arm1 block_a): unknown action `grab`; the domain has pick-up, put-down, stack and unstack"
        );
        assert_eq!(
            err(&["stack arm1 block_a block_b"]),
            "step 1 (stack arm1 block_a block_b): `stack` takes 4 arguments, not 3"
        );
        assert_eq!(
            err(&["pick-up arm9 block_c table1"]),
            "step 1 (pick-up arm9 block_c table1): there is no arm named `arm9`"
        );
        assert_eq!(
            err(&["unstack arm1 block_a block_q table1"]),
            "step 1 (unstack arm1 block_a block_q table1): there is no block named `block_q`"
        );
        assert_eq!(
            err(&["put-down arm1 block_a table7"]),
            "step 1 (put-down arm1 block_a table7): there is no location named `table7`"
        );
    }

    #[test]
    fn operations_and_plan_steps_convert_both_ways() {
        let s = Scenario::default_scenario();
        let ws = s.workspace();
        for line in [
            "pick-up arm1 block_c table1",
            "put-down arm2 block_a table3",
            "stack arm1 block_a block_b table2",
            "unstack arm2 block_d block_e table2",
        ] {
            let step = &steps(&[line]).steps[0];
            let op = to_operation(ws, step).unwrap();
            assert_eq!(&to_plan_step(ws, &op), step);
        }
    }

    #[test]
    fn resolve_gives_three_argument_steps_the_zone_of_the_tower() {
        let s = Scenario::default_scenario();
        let ws = s.workspace();
        // Default scenario: table1 [block_b block_a] [block_c], table2
        // [block_e block_d], two arms reaching every zone.
        let ops = resolve(
            &s.world,
            &steps(&[
                "unstack arm1 block_d block_e",
                "stack arm1 block_d block_c",
                "unstack arm1 block_d block_c table1",
            ]),
        )
        .unwrap();
        let text: Vec<String> = ops
            .iter()
            .map(|op| to_plan_step(ws, op).to_string())
            .collect();
        assert_eq!(
            text,
            [
                "(unstack arm1 block_d block_e table2)",
                "(stack arm1 block_d block_c table1)",
                "(unstack arm1 block_d block_c table1)"
            ]
        );
        // Stacking onto a block the other arm holds: the sample domain's
        // bug, refused by the simulation at that step.
        let err = resolve(
            &s.world,
            &steps(&[
                "unstack arm1 block_d block_e",
                "pick-up arm2 block_e table2",
                "stack arm1 block_d block_e",
            ]),
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            "step 3 (stack arm1 block_d block_e): precondition (clear block_e) is false: block_e is held by arm2"
        );
        // Arity is still checked: 3 arguments for stack, never 2.
        let err = resolve(&s.world, &steps(&["stack arm1 block_d"])).unwrap_err();
        assert_eq!(
            err.to_string(),
            "step 1 (stack arm1 block_d): `stack` takes 4 arguments, not 2"
        );
        // Without a state (translate), the zone must be named.
        assert!(translate(ws, &steps(&["unstack arm1 block_d block_e"])).is_err());
    }
}
