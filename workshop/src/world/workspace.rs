//! The workspace: the fixed part of a workshop (zones, arms, blocks).
//!
//! A [`Workspace`] owns every [`Zone`], [`RobotArm`] and [`Block`] and
//! answers the static questions the rules ask: can this arm reach that zone
//! (`can-reach`), may this block be put there (`can-place`), may this block
//! go on that one (`fits-on`, `fragile`). It never changes once built; the
//! changing part (which block is where, what each gripper holds) is
//! [`crate::world::World`], which shares the workspace through an `Arc` so
//! that cloning a world (undo, reset, the GUI's "before" state) is cheap.
//!
//! Invariants, established by [`Workspace::new`]:
//! - ids are indices: `zones[i].id == ZoneId(i)`, and likewise for arms and
//!   blocks;
//! - every name is a valid lower-case PDDL name ([`is_valid_name`]) and
//!   names are unique across zones, arms and blocks (PDDL objects share one
//!   namespace);
//! - there are 1 to [`MAX_ZONES`] zones and at least one arm;
//! - reach and forbidden lists are sorted, duplicate-free and name existing
//!   zones; sizes are at least 1;
//! - a zone's [`Zone::slots`] is at least 1, and when some zone has slots,
//!   no object is called `count` followed by digits (those are the
//!   free-slot numbers of the PDDL problem, see `domains/slots.pddl`);
//! - every arm has 1 or 2 grippers (slots, two grippers and travel combine
//!   freely: each combination has its domain file, see
//!   [`crate::pddl::export::domain_for`]);
//! - a travelling arm ([`crate::world::Travel`]) has a reach that is a run
//!   of adjacent zones (it moves zone by zone inside it), starts over a
//!   zone of its reach, and has a hop cost of at least 1, and the arms of
//!   one rail either all travel or none does.

use crate::world::{ArmId, RobotArm};
use crate::world::{Block, BlockId};
use crate::world::{Rail, RailError};
use crate::world::{Zone, ZoneId};

/// The largest number of zones a workspace may have. The assignment asks for
/// 3 to 5; the model allows a few more so hand-written problems still load,
/// and the GUI can rely on this bound for its layout.
pub const MAX_ZONES: usize = 8;

/// Why a workspace description is rejected.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum WorkspaceError {
    /// This name of an object is not a valid PDDL name of ours.
    #[error("`{0}` is not a valid name: use lower-case letters, digits, `-` and `_`, starting with a letter")]
    InvalidName(String),
    /// This name of an object is a PDDL keyword or a name of the domain.
    #[error("`{0}` is reserved and cannot name an object")]
    ReservedName(String),
    /// Two objects share this name (PDDL has one namespace for them).
    #[error("the name `{0}` is used twice")]
    DuplicateName(String),
    /// No zones, or more than [`MAX_ZONES`]: the number given.
    #[error("a workspace needs 1 to {MAX_ZONES} zones, not {0}")]
    ZoneCount(usize),
    /// The workspace has no arm.
    #[error("a workspace needs at least one arm")]
    NoArm,
    /// This arm's reach or block's placement names a missing zone.
    #[error("{0} refers to a zone that does not exist")]
    UnknownZone(String),
    /// The block of this name has size 0.
    #[error("block {0} has size 0; sizes start at 1")]
    ZeroSize(String),
    /// The zone of this name has no slot at all.
    #[error("zone {0} has `slots = 0`; a zone needs at least 1 slot (omit `slots` for room for any number of towers)")]
    ZeroSlots(String),
    /// This name of an object is one of the count objects `count0`, ...
    #[error(
        "`{0}` is reserved for the free-slot counts of zones with slots and cannot name an object"
    )]
    CountName(String),
    /// The rails and the arms on them do not fit together.
    #[error(transparent)]
    Rail(#[from] crate::world::RailError),
    /// An arm with no gripper or more than two.
    #[error("arm {arm} has `grippers = {count}`; an arm has 1 or 2 grippers")]
    GripperCount {
        /// The arm's name.
        arm: String,
        /// The number of grippers given.
        count: u32,
    },
    /// A travelling arm whose hop would be free.
    #[error("arm {arm} has `travel_cost = 0`; a hop costs at least 1")]
    ZeroTravelCost {
        /// The arm's name.
        arm: String,
    },
    /// A travelling arm whose hop would take no time.
    #[error("arm {arm} has `travel_time = 0`; a hop takes at least 1 time unit")]
    ZeroTravelTime {
        /// The arm's name.
        arm: String,
    },
    /// An arm whose time factor is 0: its actions would take no time.
    #[error("arm {arm} has `duration = 0`; an arm's actions take at least 1 time unit")]
    ZeroArmDuration {
        /// The arm's name.
        arm: String,
    },
    /// A block whose handling would take no time.
    #[error("block {block} has `duration = 0`; an action on a block takes at least 1 time unit")]
    ZeroBlockDuration {
        /// The block's name.
        block: String,
    },
    /// A duration or hop time above [`MAX_DURATION`] (schedules hold one
    /// entry per time unit).
    #[error("{what} has `{field} = {value}`; durations are at most {MAX_DURATION} time units")]
    DurationTooLong {
        /// The block or arm, as `block NAME` or `arm NAME`.
        what: String,
        /// The scenario field: `duration` or `travel_time`.
        field: &'static str,
        /// The value given.
        value: u64,
    },
    /// A travelling arm that starts over a zone it cannot reach.
    #[error("arm {arm} travels and starts at {zone}, which is outside its reach ({reach})")]
    StartOutOfReach {
        /// The arm's name.
        arm: String,
        /// Its starting zone.
        zone: String,
        /// Its reach, as written.
        reach: String,
    },
    /// A travelling arm whose reach is not a run of neighbouring zones.
    #[error("arm {arm} travels zone by zone, so its reach must be zones next to each other, but it skips {zone}")]
    TravelReachGap {
        /// The arm's name.
        arm: String,
        /// The zone inside its reach's span that it does not reach.
        zone: String,
    },
    /// A rail carrying both travelling and fixed arms.
    #[error("rail {rail} carries {travelling}, which travels, and {fixed}, which does not; the arms of one rail all travel or none does")]
    RailMixedTravel {
        /// The rail's name.
        rail: String,
        /// A travelling arm on it.
        travelling: String,
        /// A fixed arm on it.
        fixed: String,
    },
    /// A rail of travelling arms whose name cannot be a PDDL object.
    #[error("rail `{0}` carries travelling arms, so it is a PDDL object and needs a valid name unused by zones, arms and blocks")]
    RailName(String),
}

/// Whether `name` is one of the count objects `count0`, `count1`... of
/// problems with slotted zones.
pub fn is_count_name(name: &str) -> bool {
    name.strip_prefix("count")
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|c| c.is_ascii_digit()))
}

/// Whether `name` can be a PDDL object name of ours: starts with a lower-case
/// ASCII letter, then lower-case letters, digits, `-` or `_`.
///
/// Requiring lower case keeps names identical through a PDDL round trip
/// (PDDL is case-insensitive and the parser lower-cases everything).
pub fn is_valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_lowercase())
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_')
}

/// Words that cannot be object names: `table` means "any zone" in goal
/// relations, and the PDDL type names would make printed problems confusing.
pub const RESERVED_NAMES: [&str; 6] = ["table", "object", "arm", "block", "location", "either"];

/// The fixed description of a workshop.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Workspace {
    zones: Vec<Zone>,
    arms: Vec<RobotArm>,
    blocks: Vec<Block>,
    /// The shared rails ([`crate::world::rail`]); empty by default.
    rails: Vec<Rail>,
}

/// Every name is valid, not reserved, unique, and not a free-slot count's
/// name when a zone has slots.
fn check_names(zones: &[Zone], arms: &[RobotArm], blocks: &[Block]) -> Result<(), WorkspaceError> {
    let mut seen = std::collections::HashSet::new();
    let names = zones
        .iter()
        .map(|z| &z.name)
        .chain(arms.iter().map(|a| &a.name))
        .chain(blocks.iter().map(|b| &b.name));
    for name in names {
        if !is_valid_name(name) {
            return Err(WorkspaceError::InvalidName(name.clone()));
        }
        if RESERVED_NAMES.contains(&name.as_str()) {
            return Err(WorkspaceError::ReservedName(name.clone()));
        }
        if !seen.insert(name.clone()) {
            return Err(WorkspaceError::DuplicateName(name.clone()));
        }
    }
    let slotted = zones.iter().any(|z| z.slots.is_some());
    let names = zones
        .iter()
        .map(|z| &z.name)
        .chain(arms.iter().map(|a| &a.name))
        .chain(blocks.iter().map(|b| &b.name));
    if let Some(name) = names.filter(|_| slotted).find(|n| is_count_name(n)) {
        return Err(WorkspaceError::CountName(name.clone()));
    }
    Ok(())
}

/// Slots and grippers: no zone with no slot, and one or two grippers per
/// arm.
fn check_features(zones: &[Zone], arms: &[RobotArm]) -> Result<(), WorkspaceError> {
    if let Some(z) = zones.iter().find(|z| z.slots == Some(0)) {
        return Err(WorkspaceError::ZeroSlots(z.name.clone()));
    }
    if let Some(a) = arms.iter().find(|a| a.grippers != 1 && a.grippers != 2) {
        return Err(WorkspaceError::GripperCount {
            arm: a.name.clone(),
            count: u32::from(a.grippers),
        });
    }
    Ok(())
}

/// A travelling arm's hop cost, start and reach (sorted): see the module
/// documentation.
fn check_travel(zones: &[Zone], arm: &RobotArm) -> Result<(), WorkspaceError> {
    let Some(t) = arm.travel else {
        return Ok(());
    };
    if t.hop_cost == 0 {
        return Err(WorkspaceError::ZeroTravelCost {
            arm: arm.name.clone(),
        });
    }
    if t.hop_time == 0 {
        return Err(WorkspaceError::ZeroTravelTime {
            arm: arm.name.clone(),
        });
    }
    if let Some(w) = arm
        .reach
        .windows(2)
        .find(|w| w[1].index() != w[0].index() + 1)
    {
        let gap = ZoneId(w[0].0 + 1);
        return Err(WorkspaceError::TravelReachGap {
            arm: arm.name.clone(),
            zone: zones
                .get(gap.index())
                .map_or_else(|| gap.to_string(), |z| z.name.clone()),
        });
    }
    if !arm.can_reach(t.start) {
        let name = |z: ZoneId| {
            zones
                .get(z.index())
                .map_or_else(|| z.to_string(), |z| z.name.clone())
        };
        return Err(WorkspaceError::StartOutOfReach {
            arm: arm.name.clone(),
            zone: name(t.start),
            reach: arm
                .reach
                .iter()
                .map(|&z| name(z))
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    Ok(())
}

/// The longest block duration, arm time factor or hop time a workspace
/// accepts: a schedule holds an entry per time unit, so time stays small.
pub const MAX_DURATION: u64 = 100;

/// Sorts and deduplicates an arm's reach and checks that its zones exist
/// and its times are in range.
fn check_arm(a: &mut RobotArm, zone_count: usize) -> Result<(), WorkspaceError> {
    a.reach.sort();
    a.reach.dedup();
    if a.reach.iter().any(|z| z.index() >= zone_count) {
        return Err(WorkspaceError::UnknownZone(format!(
            "the reach of {}",
            a.name
        )));
    }
    if a.travel.is_some_and(|t| t.start.index() >= zone_count) {
        return Err(WorkspaceError::UnknownZone(format!(
            "the position of {}",
            a.name
        )));
    }
    if a.duration == 0 {
        return Err(WorkspaceError::ZeroArmDuration {
            arm: a.name.clone(),
        });
    }
    let hop_time = a.travel.map_or(1, |t| t.hop_time);
    for (field, value) in [("duration", a.duration), ("travel_time", hop_time)] {
        if value > MAX_DURATION {
            return Err(WorkspaceError::DurationTooLong {
                what: format!("arm {}", a.name),
                field,
                value,
            });
        }
    }
    Ok(())
}

/// Sorts and deduplicates a block's forbidden zones and checks that they
/// exist and that its size and duration are in range.
fn check_block(b: &mut Block, zone_count: usize) -> Result<(), WorkspaceError> {
    b.forbidden.sort();
    b.forbidden.dedup();
    if b.forbidden.iter().any(|z| z.index() >= zone_count) {
        return Err(WorkspaceError::UnknownZone(format!(
            "the forbidden zones of {}",
            b.name
        )));
    }
    if b.size == 0 {
        return Err(WorkspaceError::ZeroSize(b.name.clone()));
    }
    if b.duration == 0 {
        return Err(WorkspaceError::ZeroBlockDuration {
            block: b.name.clone(),
        });
    }
    if b.duration > MAX_DURATION {
        return Err(WorkspaceError::DurationTooLong {
            what: format!("block {}", b.name),
            field: "duration",
            value: b.duration,
        });
    }
    Ok(())
}

impl Workspace {
    /// Checks the invariants of the module documentation. Ids are
    /// reassigned from positions, so callers may leave them at any value;
    /// reach and forbidden lists are sorted and deduplicated.
    pub fn new(
        mut zones: Vec<Zone>,
        mut arms: Vec<RobotArm>,
        mut blocks: Vec<Block>,
    ) -> Result<Workspace, WorkspaceError> {
        if zones.is_empty() || zones.len() > MAX_ZONES {
            return Err(WorkspaceError::ZoneCount(zones.len()));
        }
        if arms.is_empty() {
            return Err(WorkspaceError::NoArm);
        }
        check_names(&zones, &arms, &blocks)?;
        check_features(&zones, &arms)?;
        let zone_count = zones.len();
        for (i, z) in zones.iter_mut().enumerate() {
            z.id = ZoneId(i as u32);
        }
        for (i, a) in arms.iter_mut().enumerate() {
            a.id = ArmId(i as u32);
            check_arm(a, zone_count)?;
            check_travel(&zones, a)?;
        }
        for (i, b) in blocks.iter_mut().enumerate() {
            b.id = BlockId(i as u32);
            check_block(b, zone_count)?;
        }
        Ok(Workspace {
            zones,
            arms,
            blocks,
            rails: Vec::new(),
        })
    }

    /// The workspace with its arms on `rails`, each given as its name and
    /// its arms left to right with their start zones (`None`: derived, see
    /// below). Checks the rules of [`crate::world::rail`]: no more arms on
    /// a rail than zones, start zones strictly increasing, and every zone of
    /// an arm's reach one it can be over. A derived start is the first zone
    /// of the arm's reach, or one right of the arm before it when that is
    /// further right. An arm on no rail has its own track.
    pub fn with_rails(
        mut self,
        rails: Vec<crate::world::rail::RailSpec>,
    ) -> Result<Workspace, WorkspaceError> {
        let zones = self.zones.len();
        let mut out = Vec::new();
        for (name, arms) in rails {
            let m = arms.len();
            if m > zones {
                return Err(RailError::TooManyArms {
                    rail: name,
                    arms: m,
                    zones,
                }
                .into());
            }
            for (k, &(arm, _)) in arms.iter().enumerate() {
                let a = self
                    .arm(arm)
                    .ok_or_else(|| WorkspaceError::UnknownZone(format!("rail {name}")))?;
                if let Some(&z) = a
                    .reach
                    .iter()
                    .find(|z| z.index() < k || z.index() + m > zones + k)
                {
                    return Err(RailError::ReachBlocked {
                        rail: name,
                        arm: a.name.clone(),
                        zone: self.zone_name(z),
                        left: k,
                        right: m - 1 - k,
                        zones_left: z.index(),
                        zones_right: zones - 1 - z.index(),
                    }
                    .into());
                }
            }
            let mut start: Vec<ZoneId> = Vec::with_capacity(m);
            for (k, &(arm, given)) in arms.iter().enumerate() {
                let z = match given {
                    Some(z) if z.index() >= zones => {
                        return Err(WorkspaceError::UnknownZone(format!(
                            "the position of {}",
                            self.arm_name(arm)
                        )))
                    }
                    Some(z) => z,
                    None => {
                        let first = self.arms[arm.index()]
                            .reach
                            .first()
                            .map_or(k, |z| z.index());
                        let after = start.last().map_or(0, |p| p.index() + 1);
                        ZoneId(first.max(after).min(zones - m + k) as u32)
                    }
                };
                if let Some(&before) = start.last() {
                    if z <= before {
                        return Err(RailError::OutOfOrder {
                            rail: name,
                            left: self.arm_name(arms[k - 1].0),
                            left_zone: self.zone_name(before),
                            right: self.arm_name(arm),
                            right_zone: self.zone_name(z),
                        }
                        .into());
                    }
                }
                start.push(z);
            }
            self.travel_on_rail(&name, &arms, &start)?;
            out.push(Rail {
                name,
                arms: arms.iter().map(|&(a, _)| a).collect(),
                start,
            });
        }
        self.rails = out;
        Ok(self)
    }

    /// The travelling arms of a rail start where the rail puts them (its
    /// start zones), all of its arms travel or none does, and a rail of
    /// travelling arms has a name that can be a PDDL object's.
    fn travel_on_rail(
        &mut self,
        name: &str,
        arms: &[(ArmId, Option<ZoneId>)],
        start: &[ZoneId],
    ) -> Result<(), WorkspaceError> {
        let travelling = arms.iter().find(|(a, _)| self.travels(*a));
        let fixed = arms.iter().find(|(a, _)| !self.travels(*a));
        match (travelling, fixed) {
            (None, _) => return Ok(()),
            (Some(t), Some(f)) => {
                return Err(WorkspaceError::RailMixedTravel {
                    rail: name.to_string(),
                    travelling: self.arm_name(t.0),
                    fixed: self.arm_name(f.0),
                })
            }
            (Some(_), None) => {}
        }
        let taken = |n: &str| {
            self.zones.iter().any(|z| z.name == n)
                || self.arms.iter().any(|a| a.name == n)
                || self.blocks.iter().any(|b| b.name == n)
        };
        if !is_valid_name(name) || RESERVED_NAMES.contains(&name) || taken(name) {
            return Err(WorkspaceError::RailName(name.to_string()));
        }
        for (&(arm, _), &z) in arms.iter().zip(start) {
            let a = &mut self.arms[arm.index()];
            if let Some(t) = a.travel.as_mut() {
                t.start = z;
            }
            check_travel(&self.zones, &self.arms[arm.index()])?;
        }
        Ok(())
    }

    /// The shared rails, in the order of their first arm.
    pub fn rails(&self) -> &[Rail] {
        &self.rails
    }

    /// The rail `arm` hangs on and its place on it (0: leftmost), if any.
    pub fn rail_of(&self, arm: ArmId) -> Option<(usize, usize)> {
        self.rails
            .iter()
            .enumerate()
            .find_map(|(r, rail)| rail.arms.iter().position(|&a| a == arm).map(|k| (r, k)))
    }

    /// The zones, in display order (`zones()[i].id == ZoneId(i)`).
    pub fn zones(&self) -> &[Zone] {
        &self.zones
    }

    /// The arms, indexed by [`ArmId`].
    pub fn arms(&self) -> &[RobotArm] {
        &self.arms
    }

    /// The blocks, indexed by [`BlockId`].
    pub fn blocks(&self) -> &[Block] {
        &self.blocks
    }

    /// The zone of an id, `None` if it is out of range.
    pub fn zone(&self, id: ZoneId) -> Option<&Zone> {
        self.zones.get(id.index())
    }

    /// The arm of an id, `None` if it is out of range.
    pub fn arm(&self, id: ArmId) -> Option<&RobotArm> {
        self.arms.get(id.index())
    }

    /// The block of an id, `None` if it is out of range.
    pub fn block(&self, id: BlockId) -> Option<&Block> {
        self.blocks.get(id.index())
    }

    /// The zone of this name, if there is one.
    pub fn zone_id(&self, name: &str) -> Option<ZoneId> {
        self.zones.iter().find(|z| z.name == name).map(|z| z.id)
    }

    /// The arm of this name, if there is one.
    pub fn arm_id(&self, name: &str) -> Option<ArmId> {
        self.arms.iter().find(|a| a.name == name).map(|a| a.id)
    }

    /// The block of this name, if there is one.
    pub fn block_id(&self, name: &str) -> Option<BlockId> {
        self.blocks.iter().find(|b| b.name == name).map(|b| b.id)
    }

    /// The name of a zone, or `zone#N` for an id that is out of range (so
    /// that error messages about bad ids never panic).
    pub fn zone_name(&self, id: ZoneId) -> String {
        self.zone(id)
            .map_or_else(|| id.to_string(), |z| z.name.clone())
    }

    /// The name of an arm, or `arm#N` for an id that is out of range.
    pub fn arm_name(&self, id: ArmId) -> String {
        self.arm(id)
            .map_or_else(|| id.to_string(), |a| a.name.clone())
    }

    /// The name of a block, or `block#N` for an id that is out of range.
    pub fn block_name(&self, id: BlockId) -> String {
        self.block(id)
            .map_or_else(|| id.to_string(), |b| b.name.clone())
    }

    /// Whether some zone has a limited number of slots; the problem is then
    /// one of `domains/slots.pddl` (or of a `-slots` domain with the other
    /// features).
    pub fn has_slots(&self) -> bool {
        self.zones.iter().any(|z| z.slots.is_some())
    }

    /// Whether some arm has two grippers; the problem is then one of
    /// `domains/grippers.pddl` (with slots `domains/grippers-slots.pddl`,
    /// with travel a travel domain).
    pub fn has_two_grippers(&self) -> bool {
        self.arms.iter().any(|a| a.has_two_grippers())
    }

    /// Whether some arm travels; the problem is then one of
    /// `domains/travel.pddl` (with slots `domains/travel-slots.pddl`).
    pub fn has_travel(&self) -> bool {
        self.arms.iter().any(|a| a.travels())
    }

    /// Whether `arm` travels (false for unknown ids).
    pub fn travels(&self, arm: ArmId) -> bool {
        self.arm(arm).is_some_and(|a| a.travels())
    }

    /// The cost of one hop of `arm`; 0 for an arm that does not travel.
    pub fn hop_cost(&self, arm: ArmId) -> u64 {
        self.arm(arm)
            .and_then(|a| a.travel)
            .map_or(0, |t| t.hop_cost)
    }

    /// How long `op` takes, in time units (the time model, see
    /// `scenarios/README.md`): a hop of a travelling arm takes the arm's
    /// `hop_time`; every other action takes its block's duration times its
    /// arm's. Unknown ids count as 1.
    pub fn duration(&self, op: &crate::world::Operation) -> u64 {
        let arm = self.arm(op.arm());
        match op.block() {
            None => arm.and_then(|a| a.travel).map_or(1, |t| t.hop_time),
            Some(b) => {
                let block = self.block(b).map_or(1, |b| b.duration);
                block.saturating_mul(arm.map_or(1, |a| a.duration))
            }
        }
    }

    /// Whether every action takes one time unit (no block or arm duration
    /// and no hop time other than 1): schedules are then in unit time steps.
    pub fn unit_durations(&self) -> bool {
        self.blocks.iter().all(|b| b.duration == 1)
            && self
                .arms
                .iter()
                .all(|a| a.duration == 1 && a.travel.is_none_or(|t| t.hop_time == 1))
    }

    /// Whether the arms of rail `r` travel (then the planner keeps their
    /// order, and their positions are state).
    pub fn rail_travels(&self, r: usize) -> bool {
        self.rails
            .get(r)
            .and_then(|rail| rail.arms.first())
            .is_some_and(|&a| self.travels(a))
    }

    /// The travelling rail `arm` hangs on, by index into [`Workspace::rails`].
    pub fn travel_rail_of(&self, arm: ArmId) -> Option<usize> {
        self.rail_of(arm)
            .map(|(r, _)| r)
            .filter(|&r| self.rail_travels(r))
    }

    /// Whether two zones are next to each other along the tracks (one hop
    /// apart in file order).
    pub fn adjacent(&self, a: ZoneId, b: ZoneId) -> bool {
        a.index().abs_diff(b.index()) == 1 && a.index().max(b.index()) < self.zones.len()
    }

    /// Whether `arm` has two grippers (false for unknown ids).
    pub fn two_grippers(&self, arm: ArmId) -> bool {
        self.arm(arm).is_some_and(|a| a.has_two_grippers())
    }

    /// Whether `block` is small (false for unknown ids).
    pub fn is_small(&self, block: BlockId) -> bool {
        self.block(block).is_some_and(|b| b.small)
    }

    /// The number of towers `zone` has room for; `None`: any number (and
    /// for unknown ids).
    pub fn slots(&self, zone: ZoneId) -> Option<u32> {
        self.zone(zone).and_then(|z| z.slots)
    }

    /// The largest number of slots of any zone (0 without slots): the
    /// count objects run from `count0` to `count{max_slots}`.
    pub fn max_slots(&self) -> u32 {
        self.zones.iter().filter_map(|z| z.slots).max().unwrap_or(0)
    }

    /// PDDL `can-reach`. False for unknown ids.
    pub fn can_reach(&self, arm: ArmId, zone: ZoneId) -> bool {
        self.arm(arm).is_some_and(|a| a.can_reach(zone))
    }

    /// PDDL `can-place`. False for unknown ids.
    pub fn can_place(&self, block: BlockId, zone: ZoneId) -> bool {
        zone.index() < self.zones.len() && self.block(block).is_some_and(|b| b.may_be_in(zone))
    }

    /// PDDL `fits-on`: `top` is not larger than `bottom`. False for unknown
    /// ids and for `top == bottom` (a block is never stacked on itself).
    pub fn fits_on(&self, top: BlockId, bottom: BlockId) -> bool {
        match (self.block(top), self.block(bottom)) {
            (Some(t), Some(b)) => top != bottom && t.fits_on(b),
            _ => false,
        }
    }

    /// Whether `top` may be stacked on `bottom` at all: sizes and fragility.
    pub fn may_stack(&self, top: BlockId, bottom: BlockId) -> bool {
        self.fits_on(top, bottom) && self.block(bottom).is_some_and(|b| !b.fragile)
    }

    /// The arms that reach `zone`.
    pub fn arms_reaching(&self, zone: ZoneId) -> impl Iterator<Item = ArmId> + '_ {
        self.arms
            .iter()
            .filter(move |a| a.can_reach(zone))
            .map(|a| a.id)
    }

    /// The zones `block` can be carried to from `from`, `from` included:
    /// zone `z2` is one move away from `z1` when some arm reaches both and
    /// the block may be put in `z2`. Used by goal validation ("no arm can
    /// bring block_a to table3") and by the scenario generator.
    pub fn zones_reachable_by(&self, block: BlockId, from: ZoneId) -> Vec<ZoneId> {
        let n = self.zones.len();
        let mut seen = vec![false; n];
        let mut queue = Vec::new();
        if from.index() < n {
            seen[from.index()] = true;
            queue.push(from);
        }
        while let Some(z) = queue.pop() {
            for arm in self.arms.iter().filter(|a| a.can_reach(z)) {
                for &z2 in &arm.reach {
                    if !seen[z2.index()] && self.can_place(block, z2) {
                        seen[z2.index()] = true;
                        queue.push(z2);
                    }
                }
            }
        }
        (0..n)
            .filter(|&i| seen[i])
            .map(|i| ZoneId(i as u32))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zone(name: &str) -> Zone {
        Zone::new(ZoneId(0), name)
    }

    fn arm(name: &str, reach: &[u32]) -> RobotArm {
        RobotArm {
            id: ArmId(0),
            name: name.into(),
            reach: reach.iter().map(|&z| ZoneId(z)).collect(),
            grippers: 1,
            travel: None,
            duration: 1,
        }
    }

    #[test]
    fn names_must_be_valid_unique_and_unreserved() {
        assert!(is_valid_name("block_a"));
        assert!(is_valid_name("t-3"));
        assert!(!is_valid_name("Block"));
        assert!(!is_valid_name("3d"));
        assert!(!is_valid_name(""));
        assert!(!is_valid_name("a b"));
        let err = Workspace::new(vec![zone("t1")], vec![arm("t1", &[0])], vec![]).unwrap_err();
        assert_eq!(err, WorkspaceError::DuplicateName("t1".into()));
        let err = Workspace::new(vec![zone("table")], vec![arm("a", &[0])], vec![]).unwrap_err();
        assert_eq!(err, WorkspaceError::ReservedName("table".into()));
        assert_eq!(
            err.to_string(),
            "`table` is reserved and cannot name an object"
        );
    }

    #[test]
    fn ids_are_reassigned_and_reach_sorted() {
        let ws = Workspace::new(
            vec![zone("t1"), zone("t2")],
            vec![arm("a1", &[1, 0, 1])],
            vec![Block::new(BlockId(7), "b")],
        )
        .unwrap();
        assert_eq!(ws.zones()[1].id, ZoneId(1));
        assert_eq!(ws.blocks()[0].id, BlockId(0));
        assert_eq!(ws.arms()[0].reach, vec![ZoneId(0), ZoneId(1)]);
        assert_eq!(ws.zone_id("t2"), Some(ZoneId(1)));
        assert_eq!(ws.block_name(BlockId(5)), "block#5");
    }

    #[test]
    fn bad_reach_and_zone_counts_are_refused() {
        let err = Workspace::new(vec![zone("t1")], vec![arm("a", &[3])], vec![]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the reach of a refers to a zone that does not exist"
        );
        let err = Workspace::new(vec![], vec![arm("a", &[])], vec![]).unwrap_err();
        assert_eq!(err, WorkspaceError::ZoneCount(0));
        let err = Workspace::new(vec![zone("t1")], vec![], vec![]).unwrap_err();
        assert_eq!(err, WorkspaceError::NoArm);
    }

    #[test]
    fn reachable_zones_follow_arm_overlaps_and_forbidden_zones() {
        // a1 reaches t1,t2; a2 reaches t2,t3; t4 is reached by nobody.
        let mut b = Block::new(BlockId(0), "b");
        let c = Block::new(BlockId(1), "c");
        b.forbidden = vec![ZoneId(1)];
        let ws = Workspace::new(
            vec![zone("t1"), zone("t2"), zone("t3"), zone("t4")],
            vec![arm("a1", &[0, 1]), arm("a2", &[1, 2])],
            vec![b, c],
        )
        .unwrap();
        assert_eq!(
            ws.zones_reachable_by(BlockId(1), ZoneId(0)),
            vec![ZoneId(0), ZoneId(1), ZoneId(2)]
        );
        // b may not be put in t2, the only way from t1 to t3.
        assert_eq!(
            ws.zones_reachable_by(BlockId(0), ZoneId(0)),
            vec![ZoneId(0)]
        );
        assert_eq!(
            ws.zones_reachable_by(BlockId(1), ZoneId(3)),
            vec![ZoneId(3)]
        );
        assert!(ws.fits_on(BlockId(0), BlockId(1)));
        assert!(!ws.fits_on(BlockId(0), BlockId(0)));
    }

    /// A rail error reads as itself, and an error chain (as `anyhow`
    /// prints it) names it once, not again as the source.
    #[test]
    fn a_rail_error_is_printed_once() {
        let rail = RailError::TooManyArms {
            rail: "r".into(),
            arms: 3,
            zones: 2,
        };
        let e = WorkspaceError::from(rail.clone());
        assert_eq!(e.to_string(), rail.to_string());
        assert!(std::error::Error::source(&e).is_none());
    }
}
