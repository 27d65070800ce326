//! Zones (tables) of the workspace.
//!
//! A [`Zone`] is one zone where towers of blocks stand: `table1`,
//! `depot_zone`. Its PDDL type is `location`. A zone has room for any number
//! of towers unless it has [`Zone::slots`]: then at most that many towers
//! stand on its table (a Tower of Hanoi peg is a zone with one slot). Which arm reaches it and which block may be put in it are
//! properties of the arm ([`crate::world::RobotArm::reach`]) and of the
//! block ([`crate::world::Block::forbidden`]), because that is how the PDDL
//! domain states them (`can-reach`, `can-place`).
//!
//! Zones are identified across modules by [`ZoneId`], their index in
//! [`crate::world::Workspace::zones`]; names are for people and PDDL.

use std::fmt;

/// Index of a zone in [`crate::world::Workspace::zones`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ZoneId(pub u32);

impl ZoneId {
    /// The position in [`crate::world::Workspace::zones`], for indexing.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl fmt::Display for ZoneId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "zone#{}", self.0)
    }
}

/// A zone of the workspace (a table, a depot).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Zone {
    /// The zone's position in its workspace.
    pub id: ZoneId,
    /// A valid PDDL name, lower-case (see [`crate::world::is_valid_name`]).
    pub name: String,
    /// At most this many towers stand on the zone's table; `None`: any
    /// number. Never `Some(0)` in a [`crate::world::Workspace`].
    pub slots: Option<u32>,
}

impl Zone {
    /// A zone with room for any number of towers.
    pub fn new(id: ZoneId, name: impl Into<String>) -> Zone {
        Zone {
            id,
            name: name.into(),
            slots: None,
        }
    }
}
