//! Robot arms and the operations they can be told to perform.
//!
//! A [`RobotArm`] is the fixed description of an arm: its name and the zones
//! it reaches. What it holds is state and lives in [`crate::world::World`].
//! An [`Operation`] is one of the four PDDL actions with its arguments bound,
//! or, for an arm that travels ([`Travel`]), a move one zone along its
//! track; [`crate::world::World::apply`] checks it against every
//! precondition and performs it.
//!
//! Operations carry the zone explicitly, even for `stack` and `unstack`,
//! because the PDDL actions do (`(stack ?a ?top ?bottom ?l)`): a plan step
//! then maps onto exactly one operation and back, and the zone checked for
//! reach is the one the plan names.

use std::fmt;

use crate::world::BlockId;
use crate::world::ZoneId;

/// Index of an arm in [`crate::world::Workspace::arms`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ArmId(pub u32);

impl ArmId {
    /// The position in [`crate::world::Workspace::arms`], for indexing.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl fmt::Display for ArmId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "arm#{}", self.0)
    }
}

/// A robot arm with one gripper (one block at a time) or two grippers on
/// one wrist (two small blocks at a time, or one block that is not small
/// in both).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RobotArm {
    /// The arm's position in its workspace.
    pub id: ArmId,
    /// A valid PDDL name, lower-case (see [`crate::world::is_valid_name`]).
    pub name: String,
    /// The zones this arm can work in, sorted, without duplicates.
    pub reach: Vec<ZoneId>,
    /// 1 or 2 ([`crate::world::Workspace::new`] refuses other counts).
    pub grippers: u8,
    /// `Some` when the arm travels: it is over one zone at a time and
    /// moves zone by zone (`domains/travel.pddl`); `None`: it works in
    /// every zone of its reach without moving, and motion is free.
    pub travel: Option<Travel>,
    /// The arm's time factor (at least 1; scenario field `duration`,
    /// default 1): a pick-up, put-down, stack or unstack by this arm takes
    /// the block's [`crate::world::Block::duration`] times this.
    pub duration: u64,
}

/// How a travelling arm moves: where it starts and what one hop costs.
///
/// The zones lie along the arm's track in file order, adjacent zones one
/// hop apart; a move goes one hop, stays inside the arm's reach (which
/// [`crate::world::Workspace::new`] requires to be a run of adjacent
/// zones), costs `hop_cost` and takes `hop_time` time units.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Travel {
    /// The zone the arm is over at the start (the scenario's `position`;
    /// by default the first zone of its reach, or on a rail the rail's
    /// derived start).
    pub start: ZoneId,
    /// The cost of one hop (`travel_cost`, at least 1; default 1).
    pub hop_cost: u64,
    /// How long one hop takes, in time units (`travel_time`, at least 1;
    /// default 1).
    pub hop_time: u64,
}

impl RobotArm {
    /// A one-gripper arm.
    pub fn new(id: ArmId, name: impl Into<String>, reach: Vec<ZoneId>) -> RobotArm {
        RobotArm {
            id,
            name: name.into(),
            reach,
            grippers: 1,
            travel: None,
            duration: 1,
        }
    }

    /// Whether the arm travels (see [`Travel`]).
    pub fn travels(&self) -> bool {
        self.travel.is_some()
    }

    /// Whether the arm has two grippers on its wrist.
    pub fn has_two_grippers(&self) -> bool {
        self.grippers == 2
    }

    /// Whether `zone` is among the zones the arm can work in.
    pub fn can_reach(&self, zone: ZoneId) -> bool {
        self.reach.binary_search(&zone).is_ok()
    }
}

/// One gripper of a two-gripper arm's wrist.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Gripper {
    /// The gripper a small block goes into when both are free.
    Left,
    /// The other one, used when the left gripper is busy.
    Right,
}

impl Gripper {
    /// `left` or `right`, as in the action names of `domains/grippers.pddl`.
    pub fn name(self) -> &'static str {
        match self {
            Gripper::Left => "left",
            Gripper::Right => "right",
        }
    }
}

/// What part of its hand an arm uses for an operation.
///
/// A one-gripper arm always uses its one gripper. A two-gripper arm takes a
/// small block into its left gripper when that is free and into its right
/// gripper otherwise (the two grippers are interchangeable, so fixing the
/// choice loses no plan and halves the hand's states), and a block that is
/// not small into both.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Hand {
    /// The gripper of a one-gripper arm.
    Only,
    /// One gripper of a two-gripper arm.
    One(Gripper),
    /// Both grippers of a two-gripper arm, for a block that is not small.
    Both,
}

impl Hand {
    /// The suffix of the action name in `domains/grippers.pddl`: `""`,
    /// `"-left"`, `"-right"` or `"-both"`.
    pub fn suffix(self) -> &'static str {
        match self {
            Hand::Only => "",
            Hand::One(Gripper::Left) => "-left",
            Hand::One(Gripper::Right) => "-right",
            Hand::Both => "-both",
        }
    }
}

/// The four actions of the domain, without arguments, and the move of a
/// travelling arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ActionKind {
    /// Take a lone block from a zone's table.
    PickUp,
    /// Put the held block on a zone's table.
    PutDown,
    /// Put the held block on another block.
    Stack,
    /// Take a block off the block below it.
    Unstack,
    /// `(move arm from to)` of `domains/travel.pddl`; an arm on a shared
    /// rail writes it `(move-on-rail arm rail from to)`.
    Move,
}

impl ActionKind {
    /// The four block actions of `domain.pddl`.
    pub const ALL: [ActionKind; 4] = [
        ActionKind::PickUp,
        ActionKind::PutDown,
        ActionKind::Stack,
        ActionKind::Unstack,
    ];

    /// The PDDL action name.
    pub fn pddl_name(self) -> &'static str {
        match self {
            ActionKind::PickUp => "pick-up",
            ActionKind::PutDown => "put-down",
            ActionKind::Stack => "stack",
            ActionKind::Unstack => "unstack",
            ActionKind::Move => "move",
        }
    }

    /// The kind of a block action of `domain.pddl`, or of `move`.
    pub fn from_pddl_name(name: &str) -> Option<ActionKind> {
        ActionKind::ALL
            .into_iter()
            .chain([ActionKind::Move])
            .find(|k| k.pddl_name() == name)
    }

    /// The number of PDDL parameters.
    pub fn arity(self) -> usize {
        match self {
            ActionKind::PickUp | ActionKind::PutDown | ActionKind::Move => 3,
            ActionKind::Stack | ActionKind::Unstack => 4,
        }
    }

    /// Whether the arm ends up holding the block (pick-up, unstack).
    pub fn grasps(self) -> bool {
        matches!(self, ActionKind::PickUp | ActionKind::Unstack)
    }
}

/// The action name of a move of an arm on a shared rail in
/// `domains/travel.pddl`: `(move-on-rail arm rail from to)`.
pub const MOVE_ON_RAIL: &str = "move-on-rail";

/// One arm command, with the same arguments as the PDDL action.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Operation {
    /// `(pick-up arm block zone)`: take a lone block from the table.
    PickUp {
        /// The arm that takes it.
        arm: ArmId,
        /// The block, alone on the table and clear.
        block: BlockId,
        /// The zone whose table it stands on.
        zone: ZoneId,
    },
    /// `(put-down arm block zone)`: put the held block on the table.
    PutDown {
        /// The arm that holds it.
        arm: ArmId,
        /// The held block.
        block: BlockId,
        /// The zone whose table receives it.
        zone: ZoneId,
    },
    /// `(stack arm top bottom zone)`: put the held `top` on `bottom`, which
    /// is in `zone`.
    Stack {
        /// The arm that holds `top`.
        arm: ArmId,
        /// The held block.
        top: BlockId,
        /// The clear block that receives it.
        bottom: BlockId,
        /// The zone of `bottom`'s tower.
        zone: ZoneId,
    },
    /// `(unstack arm top bottom zone)`: take `top` off `bottom` in `zone`.
    Unstack {
        /// The arm that takes `top`.
        arm: ArmId,
        /// The clear block taken.
        top: BlockId,
        /// The block it stood on.
        bottom: BlockId,
        /// The zone of the tower.
        zone: ZoneId,
    },
    /// `(move arm from to)`: a travelling arm goes one hop, from over
    /// `from` to over `to` (for an arm on a shared rail the PDDL step also
    /// names the rail, which the workspace knows).
    Move {
        /// The arm that travels.
        arm: ArmId,
        /// The zone it is over before the hop.
        from: ZoneId,
        /// The neighbouring zone it is over after it.
        to: ZoneId,
    },
}

impl Operation {
    /// Which of the four actions this is.
    pub fn kind(&self) -> ActionKind {
        match self {
            Operation::PickUp { .. } => ActionKind::PickUp,
            Operation::PutDown { .. } => ActionKind::PutDown,
            Operation::Stack { .. } => ActionKind::Stack,
            Operation::Unstack { .. } => ActionKind::Unstack,
            Operation::Move { .. } => ActionKind::Move,
        }
    }

    /// The arm that carries it out.
    pub fn arm(&self) -> ArmId {
        match *self {
            Operation::PickUp { arm, .. }
            | Operation::PutDown { arm, .. }
            | Operation::Stack { arm, .. }
            | Operation::Unstack { arm, .. }
            | Operation::Move { arm, .. } => arm,
        }
    }

    /// The block that moves (the top block for stack and unstack); `None`
    /// for an arm's move.
    pub fn block(&self) -> Option<BlockId> {
        match *self {
            Operation::PickUp { block, .. } | Operation::PutDown { block, .. } => Some(block),
            Operation::Stack { top, .. } | Operation::Unstack { top, .. } => Some(top),
            Operation::Move { .. } => None,
        }
    }

    /// Whether this is an arm's move rather than a block action.
    pub fn is_move(&self) -> bool {
        matches!(self, Operation::Move { .. })
    }

    /// The block under the moving one, for stack and unstack.
    pub fn other_block(&self) -> Option<BlockId> {
        match *self {
            Operation::Stack { bottom, .. } | Operation::Unstack { bottom, .. } => Some(bottom),
            _ => None,
        }
    }

    /// The zone the arm works in, or for a move the zone it arrives over:
    /// every operation touches exactly one zone, which is what the
    /// collision rule of [`crate::execution::schedule`] is about (an arm
    /// arriving over a zone keeps other arms out of it in that time step).
    pub fn zone(&self) -> ZoneId {
        match *self {
            Operation::PickUp { zone, .. }
            | Operation::PutDown { zone, .. }
            | Operation::Stack { zone, .. }
            | Operation::Unstack { zone, .. } => zone,
            Operation::Move { to, .. } => to,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn action_names_round_trip_and_arities_match_the_domain() {
        for k in ActionKind::ALL {
            assert_eq!(ActionKind::from_pddl_name(k.pddl_name()), Some(k));
        }
        assert_eq!(ActionKind::from_pddl_name("pick"), None);
        assert_eq!(ActionKind::PickUp.arity(), 3);
        assert_eq!(ActionKind::Unstack.arity(), 4);
    }

    #[test]
    fn reach_is_a_sorted_set_lookup() {
        let arm = RobotArm::new(ArmId(0), "arm1", vec![ZoneId(0), ZoneId(2)]);
        assert!(arm.can_reach(ZoneId(0)));
        assert!(!arm.can_reach(ZoneId(1)));
        assert!(arm.can_reach(ZoneId(2)));
    }

    #[test]
    fn accessors_pick_the_moving_block_and_the_zone() {
        let op = Operation::Stack {
            arm: ArmId(1),
            top: BlockId(2),
            bottom: BlockId(3),
            zone: ZoneId(0),
        };
        assert_eq!(op.kind(), ActionKind::Stack);
        assert_eq!(op.arm(), ArmId(1));
        assert_eq!(op.block(), Some(BlockId(2)));
        assert_eq!(op.other_block(), Some(BlockId(3)));
        assert_eq!(op.zone(), ZoneId(0));
    }
}
