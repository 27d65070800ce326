//! The world state: where every block is, what every gripper holds, and the
//! rules that change it.
//!
//! A [`World`] is a [`Workspace`] (shared, fixed) plus the arrangement:
//! for each zone, its towers in display order, each bottom to top; for each
//! arm, the block in its gripper. That shape makes most illegal states
//! unrepresentable (a tower is a list, so towers are acyclic and a block has
//! at most one block on it; a gripper is an `Option`, so it holds at most one
//! block), which is why it was chosen over a bag of PDDL facts. The facts are
//! derived on demand ([`World::facts`]) for PDDL generation and for the
//! invariant check.
//!
//! Operations ([`Operation`]) are checked, then applied, and produce an
//! [`Event`] describing the move for animation ("arm1 moved block_a from
//! table1, tower 0, level 1, to its gripper"). A refused operation returns an
//! [`ActionError`] naming the broken rule and leaves the world unchanged: the
//! check runs completely before anything is mutated. The checks are the PDDL
//! preconditions of `domain.pddl`, in the same order, so the first false
//! precondition is the one reported.
//!
//! Invariants ([`World::check_invariants`], run after every operation in
//! debug builds and tests): each block is in exactly one place (one tower
//! position or one gripper); no tower is empty; a zone with slots has at
//! most that many towers; each travelling arm is over one zone of its
//! reach, and the arms of a travelling rail stand left to right; the
//! derived facts are
//! consistent (each arm is either empty or holds one block; each block is
//! exactly one of on the table, on a block, held; `clear` holds exactly for
//! blocks that nothing is on and no gripper holds; every block in a tower has
//! the zone of the tower's bottom block; following `on` downwards ends on the
//! table).
//!
//! A travelling arm ([`crate::world::Travel`]) is over one zone at a time
//! ([`World::over`]); it works only in that zone and moves one hop at a
//! time ([`Operation::Move`]), and arms of one travelling rail never move
//! over a zone another arm of the rail is over, so they never pass.
//!
//! The module does no IO and never prints.

use std::fmt;
use std::sync::Arc;

use planners::task::Cost;

use crate::world::BlockId;
use crate::world::Workspace;
use crate::world::ZoneId;
use crate::world::{ActionKind, ArmId, Gripper, Hand, Operation};

/// Where a block rests, in the vocabulary of the PDDL predicates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Position {
    /// The bottom of a tower on the table of this zone.
    OnTable(ZoneId),
    /// On top of another block (in the zone of that block's tower).
    On(BlockId),
    /// In the gripper of this arm.
    Held(ArmId),
}

/// An exact place in the drawing: a gripper or a slot of a tower.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Spot {
    /// The one gripper of an arm, or the left gripper (or whole hand) of a
    /// two-gripper arm.
    Gripper(ArmId),
    /// The right gripper of a two-gripper arm.
    RightGripper(ArmId),
    /// Tower `stack` of `zone` (index into [`World::stacks`]), `level` 0
    /// being the block on the table.
    Zone {
        /// The zone of the tower.
        zone: ZoneId,
        /// The tower's index among the zone's.
        stack: usize,
        /// The height in the tower, from 0.
        level: usize,
    },
}

/// What an applied operation did, for animation and logs.
///
/// `from` is a spot in the world *before* the operation, `to` a spot in the
/// world *after* it. Tower indices can shift: picking up a lone block
/// removes its tower, so the towers to its right move one index left;
/// putting a block down appends a new tower at the end of the zone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Event {
    /// The operation that was applied.
    pub op: Operation,
    /// Where the block was, in the world before it.
    pub from: Spot,
    /// Where the block is, in the world after it.
    pub to: Spot,
    /// The move cost of the block, which is what the action costs.
    pub cost: Cost,
}

impl Event {
    /// Which of the four actions was applied.
    pub fn kind(&self) -> ActionKind {
        self.op.kind()
    }

    /// The arm that moved.
    pub fn arm(&self) -> ArmId {
        self.op.arm()
    }

    /// The block that moved; `None` for an arm's move.
    pub fn block(&self) -> Option<BlockId> {
        self.op.block()
    }

    /// One line for logs: `arm1 unstacks block_a from block_b on table1`.
    pub fn describe(&self, ws: &Workspace) -> String {
        let arm = ws.arm_name(self.op.arm());
        let zone = ws.zone_name(self.op.zone());
        match self.op {
            Operation::PickUp { block, .. } => {
                format!("{arm} picks up {} from {zone}", ws.block_name(block))
            }
            Operation::PutDown { block, .. } => {
                format!("{arm} puts {} down on {zone}", ws.block_name(block))
            }
            Operation::Stack { top, bottom, .. } => format!(
                "{arm} stacks {} on {} on {zone}",
                ws.block_name(top),
                ws.block_name(bottom)
            ),
            Operation::Unstack { top, bottom, .. } => format!(
                "{arm} unstacks {} from {} on {zone}",
                ws.block_name(top),
                ws.block_name(bottom)
            ),
            Operation::Move { from, .. } => {
                format!("{arm} moves from {} to {zone}", ws.zone_name(from))
            }
        }
    }
}

/// A fluent fact of the PDDL domain, true in some world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Fact {
    /// `(arm-empty a)`: the arm holds nothing.
    ArmEmpty(ArmId),
    /// `(holding a b)`: the arm holds the block.
    Holding(ArmId, BlockId),
    /// `(on-table b)`: the block stands on its zone's table.
    OnTable(BlockId),
    /// `(on top bottom)`: the first block stands on the second.
    On(BlockId, BlockId),
    /// `(clear b)`: nothing stands on the block and no arm holds it.
    Clear(BlockId),
    /// `(at b z)`: the block is in the zone, at any height.
    At(BlockId, ZoneId),
    /// The free-slot count of a zone with slots, `(free-slots z countN)`
    /// for its current N. The count follows from the zone's towers, so the
    /// fact names only the zone; [`World::facts`] leaves it out, and the
    /// schedule uses it to order the table actions of one slotted zone.
    FreeSlots(ZoneId),
    /// `(free-left a)` / `(free-right a)`: that gripper of the two-gripper
    /// arm `a` is empty (two-gripper arms have no `arm-empty`).
    GripperFree(ArmId, Gripper),
    /// `(in-left a b)` / `(in-right a b)`: that gripper of `a` holds `b`; a
    /// block that is not small is in both.
    InGripper(ArmId, Gripper, BlockId),
    /// `(busy-left a)`: the left gripper of `a` holds a block, the
    /// precondition of taking a small block into the right gripper.
    LeftBusy(ArmId),
    /// `(over a z)`: the travelling arm `a` is over zone `z`.
    Over(ArmId, ZoneId),
    /// `(vacant r z)`: no arm of the travelling rail `r` (an index into
    /// [`Workspace::rails`]) is over zone `z`.
    Vacant(u32, ZoneId),
}

impl Fact {
    /// The PDDL atom, `(on block_a block_b)`.
    pub fn to_pddl(&self, ws: &Workspace) -> String {
        match *self {
            Fact::ArmEmpty(a) => format!("(arm-empty {})", ws.arm_name(a)),
            Fact::Holding(a, b) => format!("(holding {} {})", ws.arm_name(a), ws.block_name(b)),
            Fact::OnTable(b) => format!("(on-table {})", ws.block_name(b)),
            Fact::On(x, y) => format!("(on {} {})", ws.block_name(x), ws.block_name(y)),
            Fact::Clear(b) => format!("(clear {})", ws.block_name(b)),
            Fact::At(b, z) => format!("(at {} {})", ws.block_name(b), ws.zone_name(z)),
            Fact::FreeSlots(z) => format!("(free-slots {} ?n)", ws.zone_name(z)),
            Fact::GripperFree(a, g) => format!("(free-{} {})", g.name(), ws.arm_name(a)),
            Fact::InGripper(a, g, b) => {
                format!("(in-{} {} {})", g.name(), ws.arm_name(a), ws.block_name(b))
            }
            Fact::LeftBusy(a) => format!("(busy-left {})", ws.arm_name(a)),
            Fact::Over(a, z) => format!("(over {} {})", ws.arm_name(a), ws.zone_name(z)),
            Fact::Vacant(r, z) => format!("(vacant {} {})", rail_name(ws, r), ws.zone_name(z)),
        }
    }
}

/// The name of rail `r`, or `rail#N` for an index out of range.
pub(crate) fn rail_name(ws: &Workspace, r: u32) -> String {
    ws.rails()
        .get(r as usize)
        .map_or_else(|| format!("rail#{r}"), |rail| rail.name.clone())
}

/// Why an operation was refused. Every message names the objects involved
/// and the rule that is broken.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ActionError {
    /// An id that is not in the workspace (a bug in the caller, reported
    /// rather than panicking).
    #[error("there is no {what} with id {id}")]
    UnknownId {
        /// "arm", "block" or "zone".
        what: &'static str,
        /// The id that is out of range.
        id: u32,
    },
    /// A grasp by an arm that already holds a block.
    #[error("{arm} is already holding {block}")]
    ArmBusy {
        /// The arm asked to grasp.
        arm: String,
        /// The block it holds.
        block: String,
    },
    /// A put-down or stack of a block the arm does not hold.
    #[error("{arm} is not holding {block} ({})", match .holding {
        Some(h) => format!("it holds {h}"),
        None => "its gripper is empty".to_string(),
    })]
    NotHolding {
        /// The arm asked to let go.
        arm: String,
        /// The block the operation names.
        block: String,
        /// The block the arm holds instead, if any.
        holding: Option<String>,
    },
    /// An operation in a zone outside the arm's reach.
    #[error("{arm} cannot reach {zone}")]
    CannotReach {
        /// The arm asked to act.
        arm: String,
        /// The zone it cannot work in.
        zone: String,
    },
    /// An operation on a block that must stand in a zone but is in a
    /// gripper.
    #[error("{block} is held by {arm}")]
    HeldBy {
        /// The block in the air.
        block: String,
        /// The arm holding it.
        arm: String,
    },
    /// A pick-up of a block that stands on another block.
    #[error("{block} is on {below}, not on the table")]
    NotOnTable {
        /// The block the pick-up names.
        block: String,
        /// The block it stands on.
        below: String,
    },
    /// An operation naming a zone the block is not in.
    #[error("{block} is not at {zone} (it is at {actual})")]
    WrongZone {
        /// The block the operation names.
        block: String,
        /// The zone the operation names.
        zone: String,
        /// The zone the block is in.
        actual: String,
    },
    /// An unstack naming the wrong block below.
    #[error("{top} is not on {bottom} (it is {actual})")]
    NotOn {
        /// The block to take.
        top: String,
        /// The block the operation says it stands on.
        bottom: String,
        /// Where `top` actually is: `on block_c`, `on the table at table1`.
        actual: String,
    },
    /// `block` has `above` on it.
    #[error("{block} is under {above}")]
    NotClear {
        /// The block that must be clear.
        block: String,
        /// The block on top of it.
        above: String,
    },
    /// A put-down or stack in a zone the block's rules forbid.
    #[error("{block} may not be placed on {zone}")]
    Forbidden {
        /// The block being placed.
        block: String,
        /// The zone it may not go to.
        zone: String,
    },
    /// A stack of a block on a smaller one.
    #[error("{top} (size {top_size}) is larger than {bottom} (size {bottom_size})")]
    TooLarge {
        /// The block being stacked.
        top: String,
        /// Its size.
        top_size: u32,
        /// The block it would go on.
        bottom: String,
        /// That block's size.
        bottom_size: u32,
    },
    /// A stack onto a fragile block.
    #[error("{block} is fragile: nothing may be stacked on it")]
    Fragile {
        /// The fragile block.
        block: String,
    },
    /// A stack of a block onto itself.
    #[error("{block} cannot be stacked on itself")]
    OnItself {
        /// The block named twice.
        block: String,
    },
    /// A put-down on a zone whose slots all hold a tower.
    #[error("{zone} has no free slot: its {slots} {} taken", if *.slots == 1 { "slot is" } else { "slots are" })]
    NoFreeSlot {
        /// The full zone.
        zone: String,
        /// How many slots it has.
        slots: u32,
    },
    /// A grasp by a two-gripper arm whose grippers are both taken.
    #[error("{arm} has no free gripper: it holds {holding}")]
    HandFull {
        /// The arm asked to grasp.
        arm: String,
        /// What its grippers hold, as a phrase.
        holding: String,
    },
    /// A move by an arm that does not travel.
    #[error("{arm} does not travel: it works in every zone of its reach without moving")]
    DoesNotTravel {
        /// The arm asked to move.
        arm: String,
    },
    /// A move from a zone the arm is not over.
    #[error("{arm} is over {over}, not over {zone}")]
    NotOver {
        /// The arm asked to move.
        arm: String,
        /// The zone the move starts from.
        zone: String,
        /// The zone the arm is over.
        over: String,
    },
    /// A move between zones that are not neighbours.
    #[error("{from} and {to} are not next to each other; an arm travels one zone at a time")]
    NotAdjacent {
        /// The zone the move starts from.
        from: String,
        /// The zone it goes to.
        to: String,
    },
    /// A move to a zone outside the arm's reach.
    #[error("{arm} cannot travel to {zone}: it is outside its reach")]
    MoveOutOfReach {
        /// The arm asked to move.
        arm: String,
        /// The zone it cannot reach.
        zone: String,
    },
    /// A move onto a zone another arm of the same rail is over.
    #[error("{other} is over {zone} on rail {rail}; arms of one rail never share a zone or pass each other")]
    ZoneOccupied {
        /// The arm asked to move.
        arm: String,
        /// The zone it would move over.
        zone: String,
        /// The arm of the rail already over it.
        other: String,
        /// Their rail.
        rail: String,
    },
    /// A grasp of a block that is not small by a two-gripper arm that
    /// holds a small block in its `busy` gripper (the left one when both
    /// are busy, as that is the precondition the domain checks first).
    #[error("{block} is not small and needs both grippers of {arm}, which holds {holding}")]
    NeedsBothGrippers {
        /// The block to grasp.
        block: String,
        /// The two-gripper arm.
        arm: String,
        /// The gripper that is taken.
        busy: Gripper,
        /// The small block in it.
        holding: String,
    },
}

impl ActionError {
    /// The precondition of the PDDL action `kind` that is false, as an
    /// atom: `(clear block_c)`. `None` for [`ActionError::UnknownId`].
    pub fn precondition(&self, kind: ActionKind) -> Option<String> {
        Some(match self {
            ActionError::UnknownId { .. } => return None,
            ActionError::ArmBusy { arm, .. } => format!("(arm-empty {arm})"),
            ActionError::NotHolding { arm, block, .. } => format!("(holding {arm} {block})"),
            ActionError::CannotReach { arm, zone } => format!("(can-reach {arm} {zone})"),
            ActionError::HeldBy { block, .. } => match kind {
                ActionKind::PickUp => format!("(on-table {block})"),
                _ => format!("(clear {block})"),
            },
            ActionError::NotOnTable { block, .. } => format!("(on-table {block})"),
            ActionError::WrongZone { block, zone, .. } => format!("(at {block} {zone})"),
            ActionError::NotOn { top, bottom, .. } => format!("(on {top} {bottom})"),
            ActionError::NotClear { block, .. } => format!("(clear {block})"),
            ActionError::Forbidden { block, zone } => format!("(can-place {block} {zone})"),
            ActionError::TooLarge { top, bottom, .. } => format!("(fits-on {top} {bottom})"),
            ActionError::Fragile { block } => format!("(not (fragile {block}))"),
            ActionError::OnItself { block } => format!("(clear {block})"),
            // put-down-slotted needs (free-slots ?l ?n) with ?n = ?m + 1:
            // at least one free slot.
            ActionError::NoFreeSlot { zone, .. } => format!("(free-slots {zone} count1)"),
            // pick-up-right and unstack-right need the right gripper free.
            ActionError::HandFull { arm, .. } => format!("(free-right {arm})"),
            ActionError::NeedsBothGrippers { arm, busy, .. } => {
                format!("(free-{} {arm})", busy.name())
            }
            ActionError::DoesNotTravel { arm } => format!("(own-track {arm})"),
            ActionError::NotOver { arm, zone, .. } => format!("(over {arm} {zone})"),
            ActionError::NotAdjacent { from, to } => format!("(adjacent {from} {to})"),
            ActionError::MoveOutOfReach { arm, zone } => format!("(can-reach {arm} {zone})"),
            ActionError::ZoneOccupied { zone, rail, .. } => format!("(vacant {rail} {zone})"),
        })
    }
}

/// A broken invariant: a state the rules can never produce.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct InvariantError(pub String);

/// The world: a workspace and the current arrangement of its blocks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct World {
    workspace: Arc<Workspace>,
    /// `stacks[zone][tower]` lists a tower bottom to top; no tower is empty.
    stacks: Vec<Vec<Vec<BlockId>>>,
    /// `held[arm]`: the block in the arm's gripper (for a two-gripper arm:
    /// in its left gripper, or in its whole hand when not small).
    held: Vec<Option<BlockId>>,
    /// `right[arm]`: the small block in the right gripper of a two-gripper
    /// arm; always `None` for one-gripper arms and while the whole hand
    /// holds a block that is not small.
    right: Vec<Option<BlockId>>,
    /// `over[arm]`: the zone a travelling arm is over; `None` for arms
    /// that do not travel.
    over: Vec<Option<ZoneId>>,
    /// `spots[block]`: derived from `stacks` and `held`, rebuilt after each
    /// change, so that lookups are O(1).
    spots: Vec<Spot>,
}

impl World {
    /// A world with the given arrangement: `stacks[zone]` are the towers of
    /// each zone (bottom to top) and `held[arm]` what each gripper holds.
    ///
    /// Fails when the arrangement is not a state: wrong number of zones or
    /// arms, an unknown block, a block missing or placed twice, an empty
    /// tower.
    pub fn new(
        workspace: Arc<Workspace>,
        stacks: Vec<Vec<Vec<BlockId>>>,
        held: Vec<Option<BlockId>>,
    ) -> Result<World, InvariantError> {
        let right = vec![None; held.len()];
        World::with_right_grippers(workspace, stacks, held, right)
    }

    /// [`World::new`] with the right grippers of two-gripper arms:
    /// `right[arm]` is the small block in the right gripper, `held[arm]`
    /// the block in the left gripper or, when not small, in the whole hand.
    pub fn with_right_grippers(
        workspace: Arc<Workspace>,
        stacks: Vec<Vec<Vec<BlockId>>>,
        held: Vec<Option<BlockId>>,
        right: Vec<Option<BlockId>>,
    ) -> Result<World, InvariantError> {
        let over = workspace
            .arms()
            .iter()
            .map(|a| a.travel.map(|t| t.start))
            .collect();
        let mut world = World {
            workspace,
            stacks,
            held,
            right,
            over,
            spots: Vec::new(),
        };
        world.reindex()?;
        world.check_invariants()?;
        Ok(world)
    }

    /// Every block on the table of the first zone, one tower each, and every
    /// gripper empty. Handy for tests and as a GUI starting point.
    ///
    /// When the first zone has fewer slots than there are blocks, the
    /// blocks that find no free slot there go to the next zones with room,
    /// and when no zone has room left, onto the last tower of the first
    /// zone (an initial arrangement is not held to sizes).
    pub fn all_on_first_zone(workspace: Arc<Workspace>) -> World {
        let mut stacks: Vec<Vec<Vec<BlockId>>> = vec![Vec::new(); workspace.zones().len()];
        for b in workspace.blocks() {
            let room = (0..stacks.len()).find(|&z| {
                workspace
                    .slots(ZoneId(z as u32))
                    .is_none_or(|n| stacks[z].len() < n as usize)
            });
            match room {
                Some(z) => stacks[z].push(vec![b.id]),
                // Every zone is full, so the first one has a tower.
                None => {
                    if let Some(t) = stacks[0].last_mut() {
                        t.push(b.id)
                    }
                }
            }
        }
        let held = vec![None; workspace.arms().len()];
        // Every block appears once, the workspace has at least one zone and
        // every slot count is at least 1 (`Workspace` invariants), so this
        // arrangement is valid.
        World::new(workspace, stacks, held).expect("the arrangement is a valid state")
    }

    /// The fixed part of the world: zones, arms, blocks and rails.
    pub fn workspace(&self) -> &Workspace {
        &self.workspace
    }

    /// The zone the travelling arm `arm` is over; `None` for an arm that
    /// does not travel.
    pub fn over(&self, arm: ArmId) -> Option<ZoneId> {
        self.over.get(arm.index()).copied().flatten()
    }

    /// The zones every arm is over (`None`: it does not travel).
    pub fn positions(&self) -> &[Option<ZoneId>] {
        &self.over
    }

    /// The shared workspace, to build another world on the same workshop.
    pub fn workspace_arc(&self) -> &Arc<Workspace> {
        &self.workspace
    }

    /// The towers of `zone`, in display order, each bottom to top. Empty for
    /// an unknown zone.
    pub fn stacks(&self, zone: ZoneId) -> &[Vec<BlockId>] {
        self.stacks.get(zone.index()).map_or(&[], |s| s.as_slice())
    }

    /// All towers: `all_stacks()[zone][tower][level]`.
    pub fn all_stacks(&self) -> &[Vec<Vec<BlockId>>] {
        &self.stacks
    }

    /// The block in `arm`'s gripper.
    pub fn held(&self, arm: ArmId) -> Option<BlockId> {
        self.held.get(arm.index()).copied().flatten()
    }

    /// The small block in the right gripper of a two-gripper arm.
    pub fn held_right(&self, arm: ArmId) -> Option<BlockId> {
        self.right.get(arm.index()).copied().flatten()
    }

    /// Every block `arm` holds: the one or left gripper's, then the right
    /// gripper's.
    pub fn held_all(&self, arm: ArmId) -> Vec<BlockId> {
        self.held(arm)
            .into_iter()
            .chain(self.held_right(arm))
            .collect()
    }

    /// What `arm` holds in each gripper of a two-gripper arm, a block that
    /// is not small in both; `None` for one-gripper arms.
    pub fn grippers(&self, arm: ArmId) -> Option<[Option<BlockId>; 2]> {
        if !self.workspace.two_grippers(arm) {
            return None;
        }
        let left = self.held(arm);
        let whole = left.filter(|&b| !self.workspace.is_small(b));
        Some([left, whole.or(self.held_right(arm))])
    }

    /// The part of its hand `op`'s arm uses in this world (see [`Hand`]):
    /// for a grasp, where the block goes; for a release, where it is.
    pub fn hand_for(&self, op: &Operation) -> Hand {
        let arm = op.arm();
        if !self.workspace.two_grippers(arm) {
            return Hand::Only;
        }
        let Some(block) = op.block() else {
            return Hand::Only;
        };
        if !self.workspace.is_small(block) {
            return Hand::Both;
        }
        let right = if op.kind().grasps() {
            self.held(arm).is_some()
        } else {
            self.held_right(arm) == Some(block)
        };
        Hand::One(if right { Gripper::Right } else { Gripper::Left })
    }

    /// The arm holding `block`, if any.
    pub fn holder(&self, block: BlockId) -> Option<ArmId> {
        match self.spot(block)? {
            Spot::Gripper(a) | Spot::RightGripper(a) => Some(a),
            Spot::Zone { .. } => None,
        }
    }

    /// The exact spot of `block`; `None` for an unknown id.
    pub fn spot(&self, block: BlockId) -> Option<Spot> {
        self.spots.get(block.index()).copied()
    }

    /// Where `block` rests; `None` for an unknown id.
    pub fn position(&self, block: BlockId) -> Option<Position> {
        Some(match self.spot(block)? {
            Spot::Gripper(a) | Spot::RightGripper(a) => Position::Held(a),
            Spot::Zone {
                zone, stack, level, ..
            } => {
                if level == 0 {
                    Position::OnTable(zone)
                } else {
                    Position::On(self.stacks[zone.index()][stack][level - 1])
                }
            }
        })
    }

    /// The zone `block` is in (`at`); `None` while it is held.
    pub fn zone_of(&self, block: BlockId) -> Option<ZoneId> {
        match self.spot(block)? {
            Spot::Zone { zone, .. } => Some(zone),
            Spot::Gripper(_) | Spot::RightGripper(_) => None,
        }
    }

    /// The block directly on `block`.
    pub fn above(&self, block: BlockId) -> Option<BlockId> {
        match self.spot(block)? {
            Spot::Zone { zone, stack, level } => {
                self.stacks[zone.index()][stack].get(level + 1).copied()
            }
            Spot::Gripper(_) | Spot::RightGripper(_) => None,
        }
    }

    /// The block directly under `block`.
    pub fn below(&self, block: BlockId) -> Option<BlockId> {
        match self.position(block)? {
            Position::On(b) => Some(b),
            _ => None,
        }
    }

    /// The number of free slots of `zone` (its slots minus its towers);
    /// `None` for a zone with room for any number of towers.
    pub fn free_slots(&self, zone: ZoneId) -> Option<u32> {
        let slots = self.workspace.slots(zone)?;
        Some(slots.saturating_sub(self.stacks(zone).len() as u32))
    }

    /// PDDL `clear`: nothing is on `block` and no gripper holds it.
    pub fn is_clear(&self, block: BlockId) -> bool {
        matches!(self.spot(block), Some(Spot::Zone { .. })) && self.above(block).is_none()
    }

    /// The fluent facts true in this world, sorted: the `:init` of the
    /// problem without its static part.
    pub fn facts(&self) -> Vec<Fact> {
        let mut facts = Vec::new();
        for (a, h) in self.held.iter().enumerate() {
            let arm = ArmId(a as u32);
            if let Some(hand) = self.grippers(arm) {
                for (g, held) in [Gripper::Left, Gripper::Right].into_iter().zip(hand) {
                    facts.push(match held {
                        Some(b) => Fact::InGripper(arm, g, b),
                        None => Fact::GripperFree(arm, g),
                    });
                }
                if hand[0].is_some() {
                    facts.push(Fact::LeftBusy(arm));
                }
                continue;
            }
            facts.push(match h {
                Some(b) => Fact::Holding(arm, *b),
                None => Fact::ArmEmpty(arm),
            });
        }
        facts.extend(self.travel_facts());
        for (z, towers) in self.stacks.iter().enumerate() {
            let zone = ZoneId(z as u32);
            for tower in towers {
                for (level, &b) in tower.iter().enumerate() {
                    facts.push(if level == 0 {
                        Fact::OnTable(b)
                    } else {
                        Fact::On(b, tower[level - 1])
                    });
                    facts.push(Fact::At(b, zone));
                }
                if let Some(&top) = tower.last() {
                    facts.push(Fact::Clear(top));
                }
            }
        }
        facts.sort();
        facts
    }

    /// The travel facts: `(over a z)` for each travelling arm, and
    /// `(vacant r z)` for each zone no arm of a travelling rail is over.
    pub fn travel_facts(&self) -> Vec<Fact> {
        let ws = &*self.workspace;
        let mut facts: Vec<Fact> = self
            .over
            .iter()
            .enumerate()
            .filter_map(|(a, z)| z.map(|z| Fact::Over(ArmId(a as u32), z)))
            .collect();
        for (r, rail) in ws.rails().iter().enumerate() {
            if !ws.rail_travels(r) {
                continue;
            }
            for z in ws.zones() {
                if !rail.arms.iter().any(|&a| self.over(a) == Some(z.id)) {
                    facts.push(Fact::Vacant(r as u32, z.id));
                }
            }
        }
        facts
    }

    /// Every operation that [`World::apply`] would accept now, arm by arm.
    /// Useful to offer legal moves in a GUI and to drive random walks in
    /// tests.
    pub fn applicable(&self) -> Vec<Operation> {
        let ws = &*self.workspace;
        let mut candidates = Vec::new();
        let tops: Vec<(ZoneId, BlockId)> = self
            .stacks
            .iter()
            .enumerate()
            .flat_map(|(z, towers)| {
                towers
                    .iter()
                    .filter_map(move |t| t.last().map(|&b| (ZoneId(z as u32), b)))
            })
            .collect();
        for arm in ws.arms() {
            let two = arm.has_two_grippers();
            if let Some(block) = self.held_right(arm.id) {
                self.releases(arm, block, &tops, &mut candidates);
            }
            if two && self.held(arm.id).is_some() && self.held_right(arm.id).is_none() {
                self.grasps(arm, &tops, &mut candidates);
            }
            match self.held(arm.id) {
                Some(block) => self.releases(arm, block, &tops, &mut candidates),
                None => self.grasps(arm, &tops, &mut candidates),
            }
            if let Some(from) = self.over(arm.id) {
                for to in [from.0.checked_sub(1), Some(from.0 + 1)]
                    .into_iter()
                    .flatten()
                {
                    candidates.push(Operation::Move {
                        arm: arm.id,
                        from,
                        to: ZoneId(to),
                    });
                }
            }
        }
        candidates.retain(|op| self.check(op).is_ok());
        candidates
    }

    /// The put-downs and stacks of `block` by `arm`, unchecked.
    fn releases(
        &self,
        arm: &crate::world::RobotArm,
        block: BlockId,
        tops: &[(ZoneId, BlockId)],
        candidates: &mut Vec<Operation>,
    ) {
        for &zone in &arm.reach {
            candidates.push(Operation::PutDown {
                arm: arm.id,
                block,
                zone,
            });
        }
        for &(zone, bottom) in tops {
            candidates.push(Operation::Stack {
                arm: arm.id,
                top: block,
                bottom,
                zone,
            });
        }
    }

    /// The pick-ups and unstacks of every top block by `arm`, unchecked.
    fn grasps(
        &self,
        arm: &crate::world::RobotArm,
        tops: &[(ZoneId, BlockId)],
        candidates: &mut Vec<Operation>,
    ) {
        for &(zone, block) in tops {
            candidates.push(match self.below(block) {
                None => Operation::PickUp {
                    arm: arm.id,
                    block,
                    zone,
                },
                Some(bottom) => Operation::Unstack {
                    arm: arm.id,
                    top: block,
                    bottom,
                    zone,
                },
            });
        }
    }

    /// Whether both worlds put every block in the same place and every
    /// gripper holds the same block, whatever the order of the towers within
    /// a zone (which PDDL does not express, and which changes when
    /// independent put-downs are reordered).
    pub fn same_arrangement(&self, other: &World) -> bool {
        *self.workspace == *other.workspace
            && self.held == other.held
            && self.right == other.right
            && self.over == other.over
            && (0..self.workspace.blocks().len()).all(|i| {
                let b = BlockId(i as u32);
                self.position(b) == other.position(b)
            })
    }

    /// Checks `op` against every precondition without changing anything, and
    /// returns the event that applying it would produce.
    pub fn check(&self, op: &Operation) -> Result<Event, ActionError> {
        self.check_ids(op)?;
        let (from, to) = match *op {
            Operation::PickUp { arm, block, zone } => self.check_pick_up(arm, block, zone)?,
            Operation::PutDown { arm, block, zone } => self.check_put_down(arm, block, zone)?,
            Operation::Stack {
                arm,
                top,
                bottom,
                zone,
            } => self.check_stack(arm, top, bottom, zone)?,
            Operation::Unstack {
                arm,
                top,
                bottom,
                zone,
            } => self.check_unstack(arm, top, bottom, zone)?,
            Operation::Move { arm, from, to } => self.check_move(arm, from, to)?,
        };
        let cost = match op.block() {
            Some(b) => self.workspace.block(b).map_or(0, |b| b.move_cost),
            None => self.workspace.hop_cost(op.arm()),
        };
        Ok(Event {
            op: *op,
            from,
            to,
            cost,
        })
    }

    /// `pick-up`'s preconditions, in the domain's order; the move's ends.
    fn check_pick_up(
        &self,
        arm: ArmId,
        block: BlockId,
        zone: ZoneId,
    ) -> Result<(Spot, Spot), ActionError> {
        let ws = &*self.workspace;
        self.require_room(arm, block)?;
        self.require_reach(arm, zone)?;
        let (z, stack, level) = self.require_in_zone(block)?;
        if level > 0 {
            return Err(ActionError::NotOnTable {
                block: ws.block_name(block),
                below: ws.block_name(self.stacks[z.index()][stack][level - 1]),
            });
        }
        self.require_zone(block, z, zone)?;
        self.require_clear(block)?;
        let from = Spot::Zone {
            zone,
            stack,
            level: 0,
        };
        Ok((from, self.grasp_spot(arm, block)))
    }

    /// `put-down`'s preconditions; a put-down starts a new tower.
    fn check_put_down(
        &self,
        arm: ArmId,
        block: BlockId,
        zone: ZoneId,
    ) -> Result<(Spot, Spot), ActionError> {
        self.require_holding(arm, block)?;
        self.require_reach(arm, zone)?;
        self.require_can_place(block, zone)?;
        if let Some(slots) = self.workspace.slots(zone) {
            if self.free_slots(zone) == Some(0) {
                return Err(ActionError::NoFreeSlot {
                    zone: self.workspace.zone_name(zone),
                    slots,
                });
            }
        }
        let to = Spot::Zone {
            zone,
            stack: self.stacks[zone.index()].len(),
            level: 0,
        };
        Ok((self.held_spot(arm, block), to))
    }

    /// `stack`'s preconditions, then the static rules on sizes and
    /// fragility.
    fn check_stack(
        &self,
        arm: ArmId,
        top: BlockId,
        bottom: BlockId,
        zone: ZoneId,
    ) -> Result<(Spot, Spot), ActionError> {
        let ws = &*self.workspace;
        self.require_holding(arm, top)?;
        if top == bottom {
            return Err(ActionError::OnItself {
                block: ws.block_name(top),
            });
        }
        let (z, stack, level) = self.require_in_zone(bottom)?;
        self.require_clear(bottom)?;
        self.require_zone(bottom, z, zone)?;
        self.require_reach(arm, zone)?;
        self.require_can_place(top, zone)?;
        let (t, b) = (&ws.blocks()[top.index()], &ws.blocks()[bottom.index()]);
        if !t.fits_on(b) {
            return Err(ActionError::TooLarge {
                top: t.name.clone(),
                top_size: t.size,
                bottom: b.name.clone(),
                bottom_size: b.size,
            });
        }
        if b.fragile {
            return Err(ActionError::Fragile {
                block: b.name.clone(),
            });
        }
        let to = Spot::Zone {
            zone,
            stack,
            level: level + 1,
        };
        Ok((self.held_spot(arm, top), to))
    }

    /// `unstack`'s preconditions, in the domain's order.
    fn check_unstack(
        &self,
        arm: ArmId,
        top: BlockId,
        bottom: BlockId,
        zone: ZoneId,
    ) -> Result<(Spot, Spot), ActionError> {
        let ws = &*self.workspace;
        self.require_room(arm, top)?;
        self.require_reach(arm, zone)?;
        let (z, stack, level) = self.require_in_zone(top)?;
        let below = (level > 0).then(|| self.stacks[z.index()][stack][level - 1]);
        if below != Some(bottom) {
            let actual = match below {
                Some(b) => format!("on {}", ws.block_name(b)),
                None => format!("on the table at {}", ws.zone_name(z)),
            };
            return Err(ActionError::NotOn {
                top: ws.block_name(top),
                bottom: ws.block_name(bottom),
                actual,
            });
        }
        self.require_zone(top, z, zone)?;
        self.require_clear(top)?;
        Ok((Spot::Zone { zone, stack, level }, self.grasp_spot(arm, top)))
    }

    /// `move`'s preconditions (`move-on-rail`'s for an arm on a
    /// travelling rail), in the domain's order; the hand moves with what it
    /// holds, so the event's ends are the arm's gripper.
    fn check_move(
        &self,
        arm: ArmId,
        from: ZoneId,
        to: ZoneId,
    ) -> Result<(Spot, Spot), ActionError> {
        let ws = &*self.workspace;
        let Some(over) = self.over(arm) else {
            return Err(ActionError::DoesNotTravel {
                arm: ws.arm_name(arm),
            });
        };
        if over != from {
            return Err(ActionError::NotOver {
                arm: ws.arm_name(arm),
                zone: ws.zone_name(from),
                over: ws.zone_name(over),
            });
        }
        if !ws.adjacent(from, to) {
            return Err(ActionError::NotAdjacent {
                from: ws.zone_name(from),
                to: ws.zone_name(to),
            });
        }
        if !ws.can_reach(arm, to) {
            return Err(ActionError::MoveOutOfReach {
                arm: ws.arm_name(arm),
                zone: ws.zone_name(to),
            });
        }
        if let Some(r) = ws.travel_rail_of(arm) {
            let mates = &ws.rails()[r].arms;
            if let Some(&other) = mates
                .iter()
                .find(|&&b| b != arm && self.over(b) == Some(to))
            {
                return Err(ActionError::ZoneOccupied {
                    arm: ws.arm_name(arm),
                    zone: ws.zone_name(to),
                    other: ws.arm_name(other),
                    rail: ws.rails()[r].name.clone(),
                });
            }
        }
        Ok((Spot::Gripper(arm), Spot::Gripper(arm)))
    }

    /// The gripper `block` goes to when `arm` grasps it (see [`Hand`]).
    fn grasp_spot(&self, arm: ArmId, block: BlockId) -> Spot {
        let two = self.workspace.two_grippers(arm);
        if two && self.workspace.is_small(block) && self.held(arm).is_some() {
            Spot::RightGripper(arm)
        } else {
            Spot::Gripper(arm)
        }
    }

    /// The gripper of `arm` that holds `block`.
    fn held_spot(&self, arm: ArmId, block: BlockId) -> Spot {
        if self.held_right(arm) == Some(block) {
            Spot::RightGripper(arm)
        } else {
            Spot::Gripper(arm)
        }
    }

    /// Checks `op` and performs it. On error nothing changes.
    pub fn apply(&mut self, op: &Operation) -> Result<Event, ActionError> {
        let event = self.check(op)?;
        match *op {
            Operation::PickUp { block, zone, .. } => {
                if let Spot::Zone { stack, .. } = event.from {
                    self.stacks[zone.index()].remove(stack);
                }
                self.grip(event.to, block);
            }
            Operation::PutDown { block, zone, .. } => {
                self.release(event.from);
                self.stacks[zone.index()].push(vec![block]);
            }
            Operation::Stack { top, zone, .. } => {
                if let Spot::Zone { stack, .. } = event.to {
                    self.stacks[zone.index()][stack].push(top);
                }
                self.release(event.from);
            }
            Operation::Unstack { top, zone, .. } => {
                if let Spot::Zone { stack, .. } = event.from {
                    self.stacks[zone.index()][stack].pop();
                }
                self.grip(event.to, top);
            }
            Operation::Move { arm, to, .. } => self.over[arm.index()] = Some(to),
        }
        let reindexed = self.reindex();
        debug_assert!(
            reindexed.is_ok() && self.check_invariants().is_ok(),
            "{op:?} broke an invariant: {:?} / {:?}",
            reindexed,
            self.check_invariants()
        );
        Ok(event)
    }

    /// Puts `block` into the gripper `spot`.
    fn grip(&mut self, spot: Spot, block: BlockId) {
        match spot {
            Spot::Gripper(a) => self.held[a.index()] = Some(block),
            Spot::RightGripper(a) => self.right[a.index()] = Some(block),
            Spot::Zone { .. } => {}
        }
    }

    /// Empties the gripper `spot`.
    fn release(&mut self, spot: Spot) {
        match spot {
            Spot::Gripper(a) => self.held[a.index()] = None,
            Spot::RightGripper(a) => self.right[a.index()] = None,
            Spot::Zone { .. } => {}
        }
    }

    /// Verifies the invariants listed in the module documentation.
    pub fn check_invariants(&self) -> Result<(), InvariantError> {
        let ws = &*self.workspace;
        let fail = |m: String| Err(InvariantError(m));
        let n = ws.blocks().len();
        if self.stacks.len() != ws.zones().len()
            || self.held.len() != ws.arms().len()
            || self.right.len() != ws.arms().len()
        {
            return fail("the arrangement does not match the workspace".into());
        }
        // Each block in exactly one place, and the index agrees.
        let mut seen = vec![0usize; n];
        for (z, towers) in self.stacks.iter().enumerate() {
            if let Some(slots) = ws.slots(ZoneId(z as u32)) {
                if towers.len() > slots as usize {
                    return fail(format!(
                        "{} has {} towers but only {slots} {}",
                        ws.zone_name(ZoneId(z as u32)),
                        towers.len(),
                        if slots == 1 { "slot" } else { "slots" }
                    ));
                }
            }
            for (s, tower) in towers.iter().enumerate() {
                if tower.is_empty() {
                    return fail(format!(
                        "{} has an empty tower",
                        ws.zone_name(ZoneId(z as u32))
                    ));
                }
                for (level, &b) in tower.iter().enumerate() {
                    let spot = Spot::Zone {
                        zone: ZoneId(z as u32),
                        stack: s,
                        level,
                    };
                    if self.spot(b) != Some(spot) {
                        return fail(format!("the index of {} is stale", ws.block_name(b)));
                    }
                    seen[b.index()] += 1;
                }
            }
        }
        for (a, h) in self.held.iter().enumerate() {
            if let Some(b) = *h {
                if self.spot(b) != Some(Spot::Gripper(ArmId(a as u32))) {
                    return fail(format!("the index of {} is stale", ws.block_name(b)));
                }
                seen[b.index()] += 1;
            }
        }
        for (a, r) in self.right.iter().enumerate() {
            let arm = ArmId(a as u32);
            if let Some(b) = *r {
                if self.spot(b) != Some(Spot::RightGripper(arm)) {
                    return fail(format!("the index of {} is stale", ws.block_name(b)));
                }
                self.check_right_gripper(arm, b)?;
                seen[b.index()] += 1;
            }
        }
        if let Some(b) = seen.iter().position(|&c| c != 1) {
            return fail(format!(
                "{} is in {} places",
                ws.block_name(BlockId(b as u32)),
                seen[b]
            ));
        }
        self.check_positions()?;
        self.check_facts()
    }

    /// Every travelling arm is over a zone of its reach, no other arm has
    /// a position, and the arms of a travelling rail stand strictly left
    /// to right.
    fn check_positions(&self) -> Result<(), InvariantError> {
        let ws = &*self.workspace;
        if self.over.len() != ws.arms().len() {
            return Err(InvariantError(
                "the positions do not match the workspace's arms".into(),
            ));
        }
        for arm in ws.arms() {
            match (arm.travels(), self.over(arm.id)) {
                (true, Some(z)) if arm.can_reach(z) => {}
                (false, None) => {}
                (true, Some(z)) => {
                    return Err(InvariantError(format!(
                        "{} is over {}, outside its reach",
                        arm.name,
                        ws.zone_name(z)
                    )))
                }
                (true, None) => {
                    return Err(InvariantError(format!(
                        "{} travels but is over no zone",
                        arm.name
                    )))
                }
                (false, Some(_)) => {
                    return Err(InvariantError(format!(
                        "{} does not travel but has a position",
                        arm.name
                    )))
                }
            }
        }
        for rail in ws.rails() {
            let at: Vec<Option<ZoneId>> = rail.arms.iter().map(|&a| self.over(a)).collect();
            if at.iter().all(Option::is_some) && at.windows(2).any(|w| w[0] >= w[1]) {
                return Err(InvariantError(format!(
                    "the arms of rail {} are not over zones left to right",
                    rail.name
                )));
            }
        }
        Ok(())
    }

    /// A block in the right gripper of `arm`: the arm has two grippers, the
    /// block is small, and the left gripper does not hold a block that
    /// needs the whole hand.
    fn check_right_gripper(&self, arm: ArmId, b: BlockId) -> Result<(), InvariantError> {
        let ws = &*self.workspace;
        let (an, bn) = (ws.arm_name(arm), ws.block_name(b));
        if !ws.two_grippers(arm) {
            return Err(InvariantError(format!(
                "{an} has one gripper and cannot hold {bn} in a right gripper"
            )));
        }
        if !ws.is_small(b) {
            return Err(InvariantError(format!(
                "{bn} is not small and needs both grippers of {an}"
            )));
        }
        if let Some(l) = self.held(arm).filter(|&l| !ws.is_small(l)) {
            return Err(InvariantError(format!(
                "{} is not small and needs both grippers of {an}, which also holds {bn}",
                ws.block_name(l)
            )));
        }
        Ok(())
    }

    /// The relational half of the invariant check, on the derived facts.
    fn check_facts(&self) -> Result<(), InvariantError> {
        let ws = &*self.workspace;
        let t = FactTally::of(self)?;
        let expected = |a: usize| {
            if ws.two_grippers(ArmId(a as u32)) {
                2
            } else {
                1
            }
        };
        if let Some(a) = (0..t.arm_state.len()).find(|&a| t.arm_state[a] != expected(a)) {
            return Err(InvariantError(format!(
                "{} is neither empty nor holding exactly one block",
                ws.arm_name(ArmId(a as u32))
            )));
        }
        for b in 0..ws.blocks().len() {
            t.check_block(ws, b)?;
        }
        Ok(())
    }

    /// Rebuilds `spots` from `stacks` and `held`; fails on unknown or
    /// repeated blocks.
    fn reindex(&mut self) -> Result<(), InvariantError> {
        let ws = &*self.workspace;
        let n = ws.blocks().len();
        if self.stacks.len() != ws.zones().len() {
            return Err(InvariantError(format!(
                "the arrangement has {} zones, the workspace {}",
                self.stacks.len(),
                ws.zones().len()
            )));
        }
        if self.held.len() != ws.arms().len() || self.right.len() != ws.arms().len() {
            return Err(InvariantError(format!(
                "the arrangement has {} grippers, the workspace {} arms",
                self.held.len(),
                ws.arms().len()
            )));
        }
        let mut spots: Vec<Option<Spot>> = vec![None; n];
        let mut place = |b: BlockId, spot: Spot| -> Result<(), InvariantError> {
            match spots.get_mut(b.index()) {
                None => Err(InvariantError(format!("{b} is not in the workspace"))),
                Some(Some(_)) => Err(InvariantError(format!(
                    "{} is placed twice",
                    ws.block_name(b)
                ))),
                Some(s) => {
                    *s = Some(spot);
                    Ok(())
                }
            }
        };
        for (z, towers) in self.stacks.iter().enumerate() {
            for (stack, tower) in towers.iter().enumerate() {
                for (level, &b) in tower.iter().enumerate() {
                    let zone = ZoneId(z as u32);
                    place(b, Spot::Zone { zone, stack, level })?;
                }
            }
        }
        for (a, h) in self.held.iter().enumerate() {
            if let Some(b) = *h {
                place(b, Spot::Gripper(ArmId(a as u32)))?;
            }
        }
        for (a, r) in self.right.iter().enumerate() {
            if let Some(b) = *r {
                place(b, Spot::RightGripper(ArmId(a as u32)))?;
            }
        }
        let mut out = Vec::with_capacity(n);
        for (i, s) in spots.into_iter().enumerate() {
            match s {
                Some(s) => out.push(s),
                None => {
                    return Err(InvariantError(format!(
                        "{} is nowhere",
                        ws.block_name(BlockId(i as u32))
                    )))
                }
            }
        }
        self.spots = out;
        Ok(())
    }

    fn check_ids(&self, op: &Operation) -> Result<(), ActionError> {
        let ws = &*self.workspace;
        if ws.arm(op.arm()).is_none() {
            return Err(ActionError::UnknownId {
                what: "arm",
                id: op.arm().0,
            });
        }
        for b in op.block().into_iter().chain(op.other_block()) {
            if ws.block(b).is_none() {
                return Err(ActionError::UnknownId {
                    what: "block",
                    id: b.0,
                });
            }
        }
        let from = match *op {
            Operation::Move { from, .. } => Some(from),
            _ => None,
        };
        if let Some(z) = std::iter::once(op.zone())
            .chain(from)
            .find(|&z| ws.zone(z).is_none())
        {
            return Err(ActionError::UnknownId {
                what: "zone",
                id: z.0,
            });
        }
        Ok(())
    }

    /// The grasp rule: a one-gripper arm's gripper is empty; a two-gripper
    /// arm has a free gripper for a small block, both for another.
    fn require_room(&self, arm: ArmId, block: BlockId) -> Result<(), ActionError> {
        let ws = &*self.workspace;
        let Some([left, right]) = self.grippers(arm) else {
            return self.require_empty(arm);
        };
        let holding = || {
            let names: Vec<String> = self
                .held_all(arm)
                .iter()
                .map(|&b| ws.block_name(b))
                .collect();
            match (left, right) {
                (Some(l), Some(r)) if l == r => format!("{} in both grippers", ws.block_name(l)),
                _ => names.join(" and "),
            }
        };
        if ws.is_small(block) {
            if left.is_some() && right.is_some() {
                return Err(ActionError::HandFull {
                    arm: ws.arm_name(arm),
                    holding: holding(),
                });
            }
            return Ok(());
        }
        let busy = match (left, right) {
            (None, None) => return Ok(()),
            (Some(_), _) => Gripper::Left,
            (None, Some(_)) => Gripper::Right,
        };
        Err(ActionError::NeedsBothGrippers {
            block: ws.block_name(block),
            arm: ws.arm_name(arm),
            busy,
            holding: holding(),
        })
    }

    fn require_empty(&self, arm: ArmId) -> Result<(), ActionError> {
        match self.held(arm) {
            None => Ok(()),
            Some(b) => Err(ActionError::ArmBusy {
                arm: self.workspace.arm_name(arm),
                block: self.workspace.block_name(b),
            }),
        }
    }

    fn require_holding(&self, arm: ArmId, block: BlockId) -> Result<(), ActionError> {
        if self.held_right(arm) == Some(block) {
            return Ok(());
        }
        match self.held(arm) {
            Some(b) if b == block => Ok(()),
            other => Err(ActionError::NotHolding {
                arm: self.workspace.arm_name(arm),
                block: self.workspace.block_name(block),
                holding: other.map(|b| self.workspace.block_name(b)),
            }),
        }
    }

    /// `(can-reach a z)`, then for a travelling arm `(over a z)`: it works
    /// only in the zone it is over.
    fn require_reach(&self, arm: ArmId, zone: ZoneId) -> Result<(), ActionError> {
        let ws = &*self.workspace;
        if !ws.can_reach(arm, zone) {
            return Err(ActionError::CannotReach {
                arm: ws.arm_name(arm),
                zone: ws.zone_name(zone),
            });
        }
        match self.over(arm) {
            Some(over) if over != zone => Err(ActionError::NotOver {
                arm: ws.arm_name(arm),
                zone: ws.zone_name(zone),
                over: ws.zone_name(over),
            }),
            _ => Ok(()),
        }
    }

    fn require_can_place(&self, block: BlockId, zone: ZoneId) -> Result<(), ActionError> {
        if self.workspace.can_place(block, zone) {
            Ok(())
        } else {
            Err(ActionError::Forbidden {
                block: self.workspace.block_name(block),
                zone: self.workspace.zone_name(zone),
            })
        }
    }

    /// The tower slot of `block`, or `HeldBy` when it is in a gripper.
    fn require_in_zone(&self, block: BlockId) -> Result<(ZoneId, usize, usize), ActionError> {
        match self.spots[block.index()] {
            Spot::Zone { zone, stack, level } => Ok((zone, stack, level)),
            Spot::Gripper(arm) | Spot::RightGripper(arm) => Err(ActionError::HeldBy {
                block: self.workspace.block_name(block),
                arm: self.workspace.arm_name(arm),
            }),
        }
    }

    fn require_zone(
        &self,
        block: BlockId,
        actual: ZoneId,
        zone: ZoneId,
    ) -> Result<(), ActionError> {
        if actual == zone {
            Ok(())
        } else {
            Err(ActionError::WrongZone {
                block: self.workspace.block_name(block),
                zone: self.workspace.zone_name(zone),
                actual: self.workspace.zone_name(actual),
            })
        }
    }

    fn require_clear(&self, block: BlockId) -> Result<(), ActionError> {
        match self.above(block) {
            None => Ok(()),
            Some(above) => Err(ActionError::NotClear {
                block: self.workspace.block_name(block),
                above: self.workspace.block_name(above),
            }),
        }
    }
}

/// The derived facts of a world, counted per block and per arm, for
/// [`World::check_invariants`].
struct FactTally {
    /// Per block: how many facts place it (held, on the table, on a block).
    places: Vec<usize>,
    below: Vec<Option<BlockId>>,
    /// Per block: how many blocks are on it.
    under: Vec<usize>,
    zone: Vec<Option<ZoneId>>,
    held: Vec<bool>,
    clear: Vec<bool>,
    /// Per arm: how many of `arm-empty` and `holding` hold for it.
    arm_state: Vec<usize>,
}

impl FactTally {
    fn of(world: &World) -> Result<FactTally, InvariantError> {
        let ws = &*world.workspace;
        let n = ws.blocks().len();
        let mut t = FactTally {
            places: vec![0; n],
            below: vec![None; n],
            under: vec![0; n],
            zone: vec![None; n],
            held: vec![false; n],
            clear: vec![false; n],
            arm_state: vec![0; ws.arms().len()],
        };
        for f in &world.facts() {
            match *f {
                Fact::ArmEmpty(a) => t.arm_state[a.index()] += 1,
                Fact::Holding(a, b) => {
                    t.arm_state[a.index()] += 1;
                    t.places[b.index()] += 1;
                    t.held[b.index()] = true;
                }
                Fact::GripperFree(a, _) => t.arm_state[a.index()] += 1,
                Fact::InGripper(a, g, b) => {
                    t.arm_state[a.index()] += 1;
                    // A block that is not small is in both grippers but
                    // rests in one place, the hand.
                    if g == Gripper::Left || ws.is_small(b) {
                        t.places[b.index()] += 1;
                    }
                    t.held[b.index()] = true;
                }
                Fact::LeftBusy(_) | Fact::Over(..) | Fact::Vacant(..) => {}
                Fact::OnTable(b) => t.places[b.index()] += 1,
                Fact::On(x, y) => {
                    t.places[x.index()] += 1;
                    t.below[x.index()] = Some(y);
                    t.under[y.index()] += 1;
                }
                Fact::Clear(b) => t.clear[b.index()] = true,
                // Not among the facts (see its documentation).
                Fact::FreeSlots(_) => {}
                Fact::At(b, z) => {
                    if t.zone[b.index()].replace(z).is_some() {
                        return Err(InvariantError(format!(
                            "{} is at two zones",
                            ws.block_name(b)
                        )));
                    }
                }
            }
        }
        Ok(t)
    }

    /// The facts about block `b` are those of one place in one tower.
    fn check_block(&self, ws: &Workspace, b: usize) -> Result<(), InvariantError> {
        let name = |i: usize| ws.block_name(BlockId(i as u32));
        let fail = |what: String| Err(InvariantError(what));
        if self.places[b] != 1 {
            return fail(format!("{} rests in {} places", name(b), self.places[b]));
        }
        if self.under[b] > 1 {
            return fail(format!("{} blocks are on {}", self.under[b], name(b)));
        }
        if self.clear[b] != (self.under[b] == 0 && !self.held[b]) {
            return fail(format!("(clear {}) is inconsistent", name(b)));
        }
        if self.held[b] == self.zone[b].is_some() {
            return fail(format!("the zone of {} is inconsistent", name(b)));
        }
        if let Some(y) = self.below[b] {
            if self.zone[b] != self.zone[y.index()] {
                return fail(format!(
                    "{} and {} are in one tower but in different zones",
                    name(b),
                    ws.block_name(y)
                ));
            }
        }
        // Acyclic: going down from b reaches the table in < n steps.
        let mut cur = b;
        let mut steps = 0;
        while let Some(y) = self.below[cur] {
            cur = y.index();
            steps += 1;
            if steps > self.places.len() {
                return fail(format!("the tower of {} is a cycle", name(b)));
            }
        }
        Ok(())
    }
}

impl fmt::Display for World {
    /// The arrangement, one line per zone and per arm, towers bottom to top:
    ///
    /// ```text
    /// table1: [block_b block_a] [block_c]
    /// table2: -
    /// arm1: holding block_d
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ws = &*self.workspace;
        for zone in ws.zones() {
            write!(f, "{}:", zone.name)?;
            let towers = self.stacks(zone.id);
            if towers.is_empty() {
                write!(f, " -")?;
            }
            for tower in towers {
                let names: Vec<_> = tower.iter().map(|&b| ws.block_name(b)).collect();
                write!(f, " [{}]", names.join(" "))?;
            }
            writeln!(f)?;
        }
        for arm in ws.arms() {
            if let Some(hand) = self.grippers(arm.id) {
                let side = |b: Option<BlockId>| b.map_or("empty".to_string(), |b| ws.block_name(b));
                writeln!(
                    f,
                    "{}: left {}, right {}",
                    arm.name,
                    side(hand[0]),
                    side(hand[1])
                )?;
                continue;
            }
            match self.held(arm.id) {
                Some(b) => writeln!(f, "{}: holding {}", arm.name, ws.block_name(b))?,
                None => writeln!(f, "{}: empty", arm.name)?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::Block;
    use crate::world::RobotArm;
    use crate::world::Zone;

    /// t1: [a b] [c]   t2: [d]   t3: -
    /// arm1 reaches t1, t2; arm2 reaches t2, t3.
    /// a is size 3, b size 2, c size 1 and fragile, d size 2 and may not be
    /// on t3.
    fn world() -> World {
        let zones = ["t1", "t2", "t3"]
            .iter()
            .map(|n| Zone::new(ZoneId(0), n.to_string()))
            .collect();
        let arms = vec![
            RobotArm {
                id: ArmId(0),
                name: "arm1".into(),
                reach: vec![ZoneId(0), ZoneId(1)],
                grippers: 1,
                travel: None,
                duration: 1,
            },
            RobotArm {
                id: ArmId(1),
                name: "arm2".into(),
                reach: vec![ZoneId(1), ZoneId(2)],
                grippers: 1,
                travel: None,
                duration: 1,
            },
        ];
        let mut blocks: Vec<Block> = ["a", "b", "c", "d"]
            .iter()
            .enumerate()
            .map(|(i, n)| Block::new(BlockId(i as u32), *n))
            .collect();
        blocks[0].size = 3;
        blocks[1].size = 2;
        blocks[2].fragile = true;
        blocks[3].size = 2;
        blocks[3].forbidden = vec![ZoneId(2)];
        blocks[3].move_cost = 5;
        let ws = Arc::new(Workspace::new(zones, arms, blocks).unwrap());
        World::new(
            ws,
            vec![
                vec![vec![BlockId(0), BlockId(1)], vec![BlockId(2)]],
                vec![vec![BlockId(3)]],
                vec![],
            ],
            vec![None, None],
        )
        .unwrap()
    }

    const A: BlockId = BlockId(0);
    const B: BlockId = BlockId(1);
    const C: BlockId = BlockId(2);
    const D: BlockId = BlockId(3);
    const ARM1: ArmId = ArmId(0);
    const ARM2: ArmId = ArmId(1);
    const T1: ZoneId = ZoneId(0);
    const T2: ZoneId = ZoneId(1);
    const T3: ZoneId = ZoneId(2);

    /// Applies `op`, expecting the error `msg`, and checks nothing changed.
    fn refused(w: &mut World, op: Operation, msg: &str) {
        let before = w.clone();
        let err = w.apply(&op).unwrap_err();
        assert_eq!(err.to_string(), msg);
        assert_eq!(*w, before);
    }

    #[test]
    fn queries_describe_the_arrangement() {
        let w = world();
        assert_eq!(w.position(A), Some(Position::OnTable(T1)));
        assert_eq!(w.position(B), Some(Position::On(A)));
        assert_eq!(w.above(A), Some(B));
        assert_eq!(w.below(B), Some(A));
        assert!(!w.is_clear(A));
        assert!(w.is_clear(B));
        assert_eq!(w.zone_of(D), Some(T2));
        assert_eq!(w.position(BlockId(9)), None);
        assert_eq!(
            w.to_string(),
            "t1: [a b] [c]\nt2: [d]\nt3: -\narm1: empty\narm2: empty\n"
        );
        let ws = w.workspace();
        let facts: Vec<String> = w.facts().iter().map(|f| f.to_pddl(ws)).collect();
        assert_eq!(
            facts,
            [
                "(arm-empty arm1)",
                "(arm-empty arm2)",
                "(on-table a)",
                "(on-table c)",
                "(on-table d)",
                "(on b a)",
                "(clear b)",
                "(clear c)",
                "(clear d)",
                "(at a t1)",
                "(at b t1)",
                "(at c t1)",
                "(at d t2)",
            ]
        );
    }

    #[test]
    fn pick_up_and_put_down_produce_events_with_spots() {
        let mut w = world();
        let e = w
            .apply(&Operation::PickUp {
                arm: ARM1,
                block: C,
                zone: T1,
            })
            .unwrap();
        assert_eq!(
            e.from,
            Spot::Zone {
                zone: T1,
                stack: 1,
                level: 0
            }
        );
        assert_eq!(e.to, Spot::Gripper(ARM1));
        assert_eq!(e.cost, 1);
        assert_eq!(w.held(ARM1), Some(C));
        assert!(!w.is_clear(C));
        assert_eq!(w.zone_of(C), None);
        let e = w
            .apply(&Operation::PutDown {
                arm: ARM1,
                block: C,
                zone: T2,
            })
            .unwrap();
        assert_eq!(
            e.to,
            Spot::Zone {
                zone: T2,
                stack: 1,
                level: 0
            }
        );
        assert_eq!(e.describe(w.workspace()), "arm1 puts c down on t2");
        assert_eq!(
            w.to_string(),
            "t1: [a b]\nt2: [d] [c]\nt3: -\narm1: empty\narm2: empty\n"
        );
    }

    #[test]
    fn unstack_and_stack_move_the_top_block() {
        let mut w = world();
        let e = w
            .apply(&Operation::Unstack {
                arm: ARM1,
                top: B,
                bottom: A,
                zone: T1,
            })
            .unwrap();
        assert_eq!(
            e.from,
            Spot::Zone {
                zone: T1,
                stack: 0,
                level: 1
            }
        );
        assert!(w.is_clear(A));
        let e = w
            .apply(&Operation::Stack {
                arm: ARM1,
                top: B,
                bottom: D,
                zone: T2,
            })
            .unwrap();
        assert_eq!(
            e.to,
            Spot::Zone {
                zone: T2,
                stack: 0,
                level: 1
            }
        );
        assert_eq!(w.position(B), Some(Position::On(D)));
        assert_eq!(w.zone_of(B), Some(T2));
    }

    #[test]
    fn every_pick_up_precondition_has_its_own_message() {
        let mut w = world();
        let pick = |arm, block, zone| Operation::PickUp { arm, block, zone };
        refused(&mut w, pick(ARM2, C, T1), "arm2 cannot reach t1");
        refused(&mut w, pick(ARM1, B, T1), "b is on a, not on the table");
        refused(&mut w, pick(ARM1, D, T1), "d is not at t1 (it is at t2)");
        refused(&mut w, pick(ARM1, A, T1), "a is under b");
        w.apply(&pick(ARM1, C, T1)).unwrap();
        refused(&mut w, pick(ARM1, D, T2), "arm1 is already holding c");
        refused(&mut w, pick(ARM2, C, T2), "c is held by arm1");
        refused(
            &mut w,
            Operation::PickUp {
                arm: ArmId(7),
                block: C,
                zone: T2,
            },
            "there is no arm with id 7",
        );
    }

    #[test]
    fn every_put_down_and_stack_precondition_has_its_own_message() {
        let mut w = world();
        refused(
            &mut w,
            Operation::PutDown {
                arm: ARM2,
                block: D,
                zone: T2,
            },
            "arm2 is not holding d (its gripper is empty)",
        );
        w.apply(&Operation::PickUp {
            arm: ARM2,
            block: D,
            zone: T2,
        })
        .unwrap();
        refused(
            &mut w,
            Operation::PutDown {
                arm: ARM2,
                block: D,
                zone: T3,
            },
            "d may not be placed on t3",
        );
        refused(
            &mut w,
            Operation::PutDown {
                arm: ARM2,
                block: C,
                zone: T2,
            },
            "arm2 is not holding c (it holds d)",
        );
        let stack = |arm, top, bottom, zone| Operation::Stack {
            arm,
            top,
            bottom,
            zone,
        };
        refused(
            &mut w,
            stack(ARM2, D, D, T2),
            "d cannot be stacked on itself",
        );
        refused(&mut w, stack(ARM2, D, A, T1), "a is under b");
        refused(
            &mut w,
            stack(ARM2, D, B, T2),
            "b is not at t2 (it is at t1)",
        );
        refused(&mut w, stack(ARM2, D, B, T1), "arm2 cannot reach t1");
        refused(&mut w, stack(ARM2, D, C, T1), "arm2 cannot reach t1");
        // Hand d over to arm1 through t2, then try the size and fragile rules.
        w.apply(&Operation::PutDown {
            arm: ARM2,
            block: D,
            zone: T2,
        })
        .unwrap();
        w.apply(&Operation::PickUp {
            arm: ARM1,
            block: D,
            zone: T2,
        })
        .unwrap();
        refused(
            &mut w,
            stack(ARM1, D, C, T1),
            "d (size 2) is larger than c (size 1)",
        );
        // Equal sizes are fine: d (2) on b (2).
        w.apply(&stack(ARM1, D, B, T1)).unwrap();
        assert_eq!(w.position(D), Some(Position::On(B)));
    }

    #[test]
    fn fragile_blocks_support_nothing() {
        // A workspace where the fragile block is the largest, so only the
        // fragile rule refuses.
        let zones = vec![Zone::new(ZoneId(0), "t")];
        let arms = vec![RobotArm {
            id: ArmId(0),
            name: "arm1".into(),
            reach: vec![ZoneId(0)],
            grippers: 1,
            travel: None,
            duration: 1,
        }];
        let mut big = Block::new(BlockId(0), "big");
        big.size = 5;
        big.fragile = true;
        let small = Block::new(BlockId(1), "small");
        let ws = Arc::new(Workspace::new(zones, arms, vec![big, small]).unwrap());
        let mut w = World::new(
            ws,
            vec![vec![vec![BlockId(0)], vec![BlockId(1)]]],
            vec![None],
        )
        .unwrap();
        w.apply(&Operation::PickUp {
            arm: ArmId(0),
            block: BlockId(1),
            zone: ZoneId(0),
        })
        .unwrap();
        let op = Operation::Stack {
            arm: ArmId(0),
            top: BlockId(1),
            bottom: BlockId(0),
            zone: ZoneId(0),
        };
        let before = w.clone();
        let err = w.apply(&op).unwrap_err();
        assert_eq!(
            err.to_string(),
            "big is fragile: nothing may be stacked on it"
        );
        assert_eq!(
            err.precondition(ActionKind::Stack).unwrap(),
            "(not (fragile big))"
        );
        assert_eq!(w, before);
    }

    #[test]
    fn unstack_names_where_the_block_really_is() {
        let mut w = world();
        let unstack = |arm, top, bottom, zone| Operation::Unstack {
            arm,
            top,
            bottom,
            zone,
        };
        refused(
            &mut w,
            unstack(ARM1, B, C, T1),
            "b is not on c (it is on a)",
        );
        refused(
            &mut w,
            unstack(ARM1, C, A, T1),
            "c is not on a (it is on the table at t1)",
        );
        refused(&mut w, unstack(ARM2, B, A, T1), "arm2 cannot reach t1");
        refused(
            &mut w,
            unstack(ARM1, A, B, T1),
            "a is not on b (it is on the table at t1)",
        );
    }

    #[test]
    fn preconditions_are_reported_as_pddl_atoms() {
        let w = world();
        let op = Operation::PickUp {
            arm: ARM1,
            block: A,
            zone: T1,
        };
        let err = w.check(&op).unwrap_err();
        assert_eq!(err.precondition(op.kind()).unwrap(), "(clear a)");
        let op = Operation::PickUp {
            arm: ARM2,
            block: A,
            zone: T1,
        };
        let err = w.check(&op).unwrap_err();
        assert_eq!(err.precondition(op.kind()).unwrap(), "(can-reach arm2 t1)");
    }

    #[test]
    fn move_costs_are_reported_in_events() {
        let mut w = world();
        let e = w
            .apply(&Operation::PickUp {
                arm: ARM2,
                block: D,
                zone: T2,
            })
            .unwrap();
        assert_eq!(e.cost, 5);
    }

    #[test]
    fn applicable_operations_are_exactly_the_accepted_ones() {
        let w = world();
        let ws = w.workspace();
        let names: Vec<String> = w
            .applicable()
            .iter()
            .map(|op| crate::execution::executor::to_plan_step(ws, op).to_string())
            .collect();
        // arm1 reaches t1 and t2 (tops b, c, d); arm2 reaches t2 (top d).
        assert_eq!(
            names,
            [
                "(unstack arm1 b a t1)",
                "(pick-up arm1 c t1)",
                "(pick-up arm1 d t2)",
                "(pick-up arm2 d t2)",
            ]
        );
        let mut w2 = w.clone();
        w2.apply(&Operation::PickUp {
            arm: ARM2,
            block: D,
            zone: T2,
        })
        .unwrap();
        let names: Vec<String> = w2
            .applicable()
            .iter()
            .map(|op| crate::execution::executor::to_plan_step(ws, op).to_string())
            .collect();
        // d (size 2) fits on b (2) and not on c (1, fragile); d may not go
        // on t3; arm2 does not reach t1.
        assert_eq!(
            names,
            [
                "(unstack arm1 b a t1)",
                "(pick-up arm1 c t1)",
                "(put-down arm2 d t2)",
            ]
        );
    }

    #[test]
    fn arrangements_compare_without_tower_order() {
        let w = world();
        let ws = w.workspace_arc().clone();
        let swapped = World::new(
            ws,
            vec![vec![vec![C], vec![A, B]], vec![vec![D]], vec![]],
            vec![None, None],
        )
        .unwrap();
        assert_ne!(swapped, w);
        assert!(swapped.same_arrangement(&w));
        let mut moved = w.clone();
        moved
            .apply(&Operation::PickUp {
                arm: ARM1,
                block: C,
                zone: T1,
            })
            .unwrap();
        assert!(!moved.same_arrangement(&w));
    }

    #[test]
    fn bad_arrangements_are_refused() {
        let w = world();
        let ws = w.workspace_arc().clone();
        let err = World::new(
            ws.clone(),
            vec![vec![vec![A, B, A]], vec![vec![C, D]], vec![]],
            vec![None, None],
        )
        .unwrap_err();
        assert_eq!(err.to_string(), "a is placed twice");
        let err = World::new(
            ws.clone(),
            vec![vec![vec![A, B]], vec![vec![C]], vec![]],
            vec![None, None],
        )
        .unwrap_err();
        assert_eq!(err.to_string(), "d is nowhere");
        let err = World::new(
            ws.clone(),
            vec![vec![vec![A, B], vec![]], vec![vec![C]], vec![]],
            vec![None, Some(D)],
        )
        .unwrap_err();
        assert_eq!(err.to_string(), "t1 has an empty tower");
        let err = World::new(ws, vec![vec![vec![A, B, C, D]]], vec![None, None]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the arrangement has 1 zones, the workspace 3"
        );
    }

    #[test]
    fn held_blocks_are_in_no_zone_and_not_clear() {
        let w = world();
        let ws = w.workspace_arc().clone();
        let w = World::new(
            ws,
            vec![vec![vec![A, B]], vec![vec![C]], vec![]],
            vec![None, Some(D)],
        )
        .unwrap();
        assert_eq!(w.position(D), Some(Position::Held(ARM2)));
        assert_eq!(w.holder(D), Some(ARM2));
        assert!(!w.is_clear(D));
        assert!(w.facts().contains(&Fact::Holding(ARM2, D)));
        assert!(!w
            .facts()
            .iter()
            .any(|f| matches!(f, Fact::At(b, _) if *b == D)));
    }
}
