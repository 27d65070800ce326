//! Scenario files: a workshop, its initial arrangement and a goal, in TOML.
//!
//! The format is documented for users in `scenarios/README.md`; in short:
//!
//! ```toml
//! name = "reverse-a-stack"
//! description = "one arm turns a three-block tower upside down"
//! # travel = true             # every arm travels: moving costs and takes time
//!
//! [[zones]]
//! name = "table1"
//! stacks = [["block_c", "block_b", "block_a"]]   # towers, bottom to top
//! # slots = 1               # at most this many towers; omitted: any number
//!
//! [[arms]]
//! name = "arm1"
//! reach = ["table1"]          # omitted: every zone
//! # holding = "block_d"       # a block in the gripper at the start
//! # rail = "main"             # a shared rail: its arms keep their order
//! # position = "table1"       # where an arm on a rail, or one that travels, starts
//! # travel = true             # this arm travels (zone by zone, in file order)
//! # travel_cost = 2           # what one hop of a travelling arm costs; omitted: 1
//! # travel_time = 2           # how long one hop takes; omitted: 1
//! # duration = 2              # time factor: its actions take block duration × this
//! # grippers = 2              # two grippers on one wrist; omitted: 1
//! # holding_right = "block_e" # a two-gripper arm's right gripper (small)
//!
//! [[blocks]]
//! name = "block_a"            # shape, size, colour, fragile, move_cost,
//!                             # duration, small, forbidden / allowed
//!                             # zones are optional
//!
//! [goal]
//! towers = [{ zone = "table1", blocks = ["block_a", "block_b", "block_c"] }]
//! relations = ["block_c clear", "arm1 empty"]
//! ```
//!
//! Loading ([`Scenario::from_toml`]) resolves every name and builds the
//! [`Workspace`], [`World`] and [`Goal`]; it does not judge whether the goal
//! is reachable ([`Goal::validate`] does, before planning), so that a GUI
//! can load a scenario and let the user fix its goal. [`Scenario::to_toml`]
//! writes a scenario back; `from_toml(to_toml(s))` gives `s` again (goal
//! relations possibly in another order).
//!
//! The initial arrangement may break the static placement rules (a block
//! starting on a forbidden zone, a large block on a small one): those rules
//! constrain what arms do, not how the workshop was left.

use std::collections::BTreeSet;
use std::path::Path;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::goal::{Goal, GoalError, Relation};
use crate::world::World;
use crate::world::{ArmId, RobotArm};
use crate::world::{Block, BlockId, Colour, Shape};
use crate::world::{Workspace, WorkspaceError};
use crate::world::{Zone, ZoneId};

pub mod generate;

/// The file name of the scenario the application opens by default: the
/// assignment's five-block, three-table example (section 6.4) with two
/// arms, in the repository's `scenarios/` folder.
pub const DEFAULT_SCENARIO_FILE: &str = "five-blocks-two-arms.toml";

/// The text of the default scenario, compiled in so that a program using
/// the library works from any directory.
pub const DEFAULT_SCENARIO_TOML: &str =
    include_str!("../../../scenarios/five-blocks-two-arms.toml");

/// A loaded scenario.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Scenario {
    /// A valid PDDL name; used as the problem name.
    pub name: String,
    /// A sentence or two on what the scenario shows, for the window's
    /// scenario menu.
    pub description: String,
    /// The workspace and its initial state.
    pub world: World,
    /// The target configuration.
    pub goal: Goal,
}

/// Why a scenario file cannot be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file cannot be read.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The file, as given.
        path: String,
        /// The operating system's reason.
        message: String,
    },
    /// A byte that is not UTF-8 (TOML files are UTF-8 throughout), at its
    /// file, line and column.
    #[error("{0}")]
    Bytes(Box<planners::pddl::diagnostic::Diagnostic>),
    /// Malformed TOML or a field of the wrong type; the message has the
    /// line and column.
    #[error("{0}")]
    Toml(String),
    /// The zones, arms, blocks or rails do not form a valid workspace.
    #[error(transparent)]
    Workspace(#[from] WorkspaceError),
    /// A name that does not resolve, or a conflicting field.
    #[error("{0}")]
    Invalid(String),
    /// The goal cannot be read or is unreachable.
    #[error(transparent)]
    Goal(#[from] GoalError),
}

impl ScenarioError {
    /// The error with the file it came from in front.
    fn in_file(self, path: &Path) -> ScenarioError {
        match self {
            e @ (ScenarioError::Io { .. } | ScenarioError::Bytes(_)) => e,
            e => ScenarioError::Invalid(format!("{}: {e}", path.display())),
        }
    }
}

impl Scenario {
    /// Reads and loads a scenario file. Errors start with the path.
    pub fn load(path: impl AsRef<Path>) -> Result<Scenario, ScenarioError> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|e| ScenarioError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let text = planners::pddl::text::decode(&bytes, &path.display().to_string(), None)
            .map_err(ScenarioError::Bytes)?;
        Scenario::from_toml(&text).map_err(|e| e.in_file(path))
    }

    /// Loads a scenario from TOML text.
    pub fn from_toml(text: &str) -> Result<Scenario, ScenarioError> {
        let file: ScenarioFile = toml::from_str(text)
            .map_err(|e| ScenarioError::Toml(e.to_string().trim_end().to_string()))?;
        file.resolve()
    }

    /// The scenario as TOML text in the documented format.
    pub fn to_toml(&self) -> String {
        let file = ScenarioFile::from_scenario(self);
        // Every field is a string, number, bool or list of those: the
        // serializer cannot fail on this shape.
        toml::to_string(&file).expect("scenario files always serialize")
    }

    /// Loads the default scenario from the text compiled into the binary.
    pub fn default_scenario() -> Scenario {
        // The file is checked by the tests in this module.
        Scenario::from_toml(DEFAULT_SCENARIO_TOML).expect("the default scenario loads")
    }

    /// The workspace of the scenario.
    pub fn workspace(&self) -> &Workspace {
        self.world.workspace()
    }
}

#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    name: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    description: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    travel: Option<bool>,
    zones: Vec<ZoneFile>,
    arms: Vec<ArmFile>,
    #[serde(default)]
    blocks: Vec<BlockFile>,
    #[serde(default)]
    goal: GoalFile,
}

#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct ZoneFile {
    name: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    slots: Option<u32>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    stacks: Vec<Vec<String>>,
}

#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct ArmFile {
    name: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    reach: Option<Vec<String>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    grippers: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    holding: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    rail: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    position: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    travel: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    travel_cost: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    travel_time: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    duration: Option<u64>,
    holding_right: Option<String>,
}

#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct BlockFile {
    name: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    shape: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    size: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    colour: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    fragile: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    move_cost: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    duration: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    small: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    forbidden: Option<Vec<String>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    allowed: Option<Vec<String>>,
}

#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct GoalFile {
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    towers: Vec<TowerFile>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    relations: Vec<String>,
}

#[derive(Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct TowerFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    zone: Option<String>,
    blocks: Vec<String>,
}

fn invalid(message: String) -> ScenarioError {
    ScenarioError::Invalid(message)
}

/// The id of the block called `name`, which `what` refers to.
fn block_id(ws: &Workspace, name: &str, what: &str) -> Result<BlockId, ScenarioError> {
    ws.block_id(name).ok_or_else(|| {
        invalid(format!(
            "{what} names block `{name}`, which is not declared"
        ))
    })
}

impl ScenarioFile {
    /// Resolves every name and builds the scenario; each part is a step
    /// below, in the order the file's sections depend on each other.
    fn resolve(self) -> Result<Scenario, ScenarioError> {
        let zones = self.resolve_zones();
        let arms = self.resolve_arms()?;
        let blocks = self.resolve_blocks(&zones)?;
        let rails = self.resolve_rails()?;
        let ws = Arc::new(Workspace::new(zones, arms, blocks)?.with_rails(rails)?);
        let world = self.initial_world(&ws)?;
        let goal = self.resolve_goal(&ws)?;
        Ok(Scenario {
            name: self.name,
            description: self.description,
            world,
            goal,
        })
    }

    /// The id of the zone called `name`, which `what` refers to.
    fn zone_id(&self, name: &str, what: &str) -> Result<ZoneId, ScenarioError> {
        self.zones
            .iter()
            .position(|z| z.name == name)
            .map(|i| ZoneId(i as u32))
            .ok_or_else(|| invalid(format!("{what} names zone `{name}`, which is not declared")))
    }

    fn resolve_zones(&self) -> Vec<Zone> {
        self.zones
            .iter()
            .enumerate()
            .map(|(i, z)| Zone {
                id: ZoneId(i as u32),
                name: z.name.clone(),
                slots: z.slots,
            })
            .collect()
    }

    fn resolve_arms(&self) -> Result<Vec<RobotArm>, ScenarioError> {
        let mut arms = Vec::new();
        for (i, a) in self.arms.iter().enumerate() {
            let reach = match &a.reach {
                // On a rail, the zones the arm can be over: the arms left
                // and right of it need a zone each.
                None if a.rail.is_some() => {
                    let on_rail = |b: &&ArmFile| b.rail == a.rail;
                    let left = self.arms[..i].iter().filter(on_rail).count();
                    let right = self.arms[i + 1..].iter().filter(on_rail).count();
                    let end = self.zones.len().saturating_sub(right);
                    (left..end).map(|z| ZoneId(z as u32)).collect()
                }
                None => (0..self.zones.len()).map(|z| ZoneId(z as u32)).collect(),
                Some(names) => names
                    .iter()
                    .map(|n| self.zone_id(n, &format!("the reach of arm {}", a.name)))
                    .collect::<Result<Vec<_>, _>>()?,
            };
            let grippers = a.grippers.unwrap_or(1);
            if grippers != 1 && grippers != 2 {
                return Err(WorkspaceError::GripperCount {
                    arm: a.name.clone(),
                    count: grippers,
                }
                .into());
            }
            let travel = self.resolve_travel(a, &reach)?;
            arms.push(RobotArm {
                id: ArmId(i as u32),
                name: a.name.clone(),
                reach,
                grippers: grippers as u8,
                travel,
                duration: a.duration.unwrap_or(1),
            });
        }
        Ok(arms)
    }

    /// The travel of arm `a`: its own `travel`, else the file's; its start
    /// is its `position`, else the first zone of its reach (on a rail,
    /// [`Workspace::with_rails`] derives it); `travel_cost` and
    /// `travel_time` only with travel.
    fn resolve_travel(
        &self,
        a: &ArmFile,
        reach: &[ZoneId],
    ) -> Result<Option<crate::world::Travel>, ScenarioError> {
        let travels = a.travel.or(self.travel).unwrap_or(false);
        if !travels {
            let field = match (a.travel_cost, a.travel_time) {
                (Some(_), _) => "travel_cost",
                (None, Some(_)) => "travel_time",
                (None, None) => return Ok(None),
            };
            return Err(invalid(format!(
                "arm {} has `{field}` but does not travel; give `travel = true` (for the arm or the whole file)",
                a.name
            )));
        }
        let start = match &a.position {
            Some(n) => self.zone_id(n, &format!("the position of arm {}", a.name))?,
            None => reach.iter().copied().min().unwrap_or(ZoneId(0)),
        };
        Ok(Some(crate::world::Travel {
            start,
            hop_cost: a.travel_cost.unwrap_or(1),
            hop_time: a.travel_time.unwrap_or(1),
        }))
    }

    /// The shared rails, in the order of their first arm, each with its
    /// arms in file order (left to right) and their given positions.
    fn resolve_rails(&self) -> Result<Vec<crate::world::rail::RailSpec>, ScenarioError> {
        let mut rails: Vec<crate::world::rail::RailSpec> = Vec::new();
        for (i, a) in self.arms.iter().enumerate() {
            let position = match &a.position {
                Some(n) => Some(self.zone_id(n, &format!("the position of arm {}", a.name))?),
                None => None,
            };
            let travels = a.travel.or(self.travel).unwrap_or(false);
            let Some(rail) = &a.rail else {
                if position.is_some() && !travels {
                    return Err(WorkspaceError::from(
                        crate::world::RailError::PositionWithoutRail(a.name.clone()),
                    )
                    .into());
                }
                continue;
            };
            let entry = (ArmId(i as u32), position);
            match rails.iter_mut().find(|(n, _)| n == rail) {
                Some((_, arms)) => arms.push(entry),
                None => rails.push((rail.clone(), vec![entry])),
            }
        }
        Ok(rails)
    }

    fn resolve_blocks(&self, zones: &[Zone]) -> Result<Vec<Block>, ScenarioError> {
        self.blocks
            .iter()
            .enumerate()
            .map(|(i, b)| self.resolve_block(BlockId(i as u32), b, zones))
            .collect()
    }

    fn resolve_block(
        &self,
        id: BlockId,
        b: &BlockFile,
        zones: &[Zone],
    ) -> Result<Block, ScenarioError> {
        let mut block = Block::new(id, b.name.clone());
        if let Some(s) = &b.shape {
            block.shape = Shape::parse(s).ok_or_else(|| {
                invalid(format!(
                    "block {} has shape `{s}`; expected `cube` or `cylinder`",
                    b.name
                ))
            })?;
        }
        if let Some(size) = b.size {
            block.size = size;
        }
        if let Some(c) = &b.colour {
            block.colour = Colour::parse(c).ok_or_else(|| {
                invalid(format!(
                    "block {} has colour `{c}`; expected one of {} or `#rrggbb`",
                    b.name,
                    Colour::PALETTE.map(|(n, _)| n).join(", ")
                ))
            })?;
        }
        block.fragile = b.fragile.unwrap_or(false);
        block.small = b.small.unwrap_or(false);
        if let Some(cost) = b.move_cost {
            block.move_cost = cost;
        }
        block.duration = b.duration.unwrap_or(1);
        let what = format!("block {}", b.name);
        block.forbidden = match (&b.forbidden, &b.allowed) {
            (Some(_), Some(_)) => {
                return Err(invalid(format!(
                    "block {} gives both `forbidden` and `allowed`; give one",
                    b.name
                )))
            }
            (Some(f), None) => f
                .iter()
                .map(|n| self.zone_id(n, &what))
                .collect::<Result<Vec<_>, _>>()?,
            (None, Some(a)) => {
                let allowed = a
                    .iter()
                    .map(|n| self.zone_id(n, &what))
                    .collect::<Result<BTreeSet<_>, _>>()?;
                zones
                    .iter()
                    .map(|z| z.id)
                    .filter(|z| !allowed.contains(z))
                    .collect()
            }
            (None, None) => Vec::new(),
        };
        Ok(block)
    }

    /// The initial arrangement: the zones' towers and the arms' grippers.
    fn initial_world(&self, ws: &Arc<Workspace>) -> Result<World, ScenarioError> {
        let mut stacks = Vec::new();
        for z in &self.zones {
            let what = format!("zone {}", z.name);
            let mut towers = Vec::new();
            for tower in &z.stacks {
                if tower.is_empty() {
                    return Err(invalid(format!("zone {} has an empty tower", z.name)));
                }
                towers.push(
                    tower
                        .iter()
                        .map(|n| block_id(ws, n, &what))
                        .collect::<Result<Vec<_>, _>>()?,
                );
            }
            if let Some(slots) = z.slots.filter(|&n| towers.len() > n as usize) {
                return Err(invalid(format!(
                    "zone {} starts with {} towers but has {slots} {}; a zone with `slots = N` holds at most N towers",
                    z.name,
                    towers.len(),
                    if slots == 1 { "slot" } else { "slots" }
                )));
            }
            stacks.push(towers);
        }
        let held = self
            .arms
            .iter()
            .map(|a| {
                a.holding
                    .as_deref()
                    .map(|n| block_id(ws, n, &format!("arm {}", a.name)))
                    .transpose()
            })
            .collect::<Result<Vec<_>, _>>()?;
        let right = self.right_grippers(ws, &held)?;
        World::with_right_grippers(ws.clone(), stacks, held, right).map_err(|e| {
            invalid(format!(
                "the initial arrangement is not possible: {e}; list every block exactly once, in the stacks of a zone or as an arm's `holding`"
            ))
        })
    }

    /// The arms' `holding_right`: only on two-gripper arms, only small
    /// blocks, and not beside a block that needs the whole hand.
    fn right_grippers(
        &self,
        ws: &Workspace,
        held: &[Option<BlockId>],
    ) -> Result<Vec<Option<BlockId>>, ScenarioError> {
        let mut right = Vec::new();
        for (a, h) in self.arms.iter().zip(held) {
            let Some(name) = a.holding_right.as_deref() else {
                right.push(None);
                continue;
            };
            let b = block_id(ws, name, &format!("arm {}", a.name))?;
            if a.grippers.unwrap_or(1) != 2 {
                return Err(invalid(format!(
                    "arm {} has one gripper; `holding_right` needs `grippers = 2`",
                    a.name
                )));
            }
            if !ws.is_small(b) {
                return Err(invalid(format!(
                    "arm {} holds {name} in its right gripper, but {name} is not small; a block that is not small needs both grippers (give it as `holding`)",
                    a.name
                )));
            }
            if let Some(l) = h.filter(|&l| !ws.is_small(l)) {
                return Err(invalid(format!(
                    "arm {} holds {}, which is not small and needs both grippers, so its right gripper cannot also hold {name}",
                    a.name,
                    ws.block_name(l)
                )));
            }
            right.push(Some(b));
        }
        Ok(right)
    }

    fn resolve_goal(&self, ws: &Workspace) -> Result<Goal, ScenarioError> {
        let mut relations = Vec::new();
        for t in &self.goal.towers {
            let zone = t
                .zone
                .as_deref()
                .map(|n| self.zone_id(n, "a goal tower"))
                .transpose()?;
            let ids = t
                .blocks
                .iter()
                .map(|n| block_id(ws, n, "a goal tower"))
                .collect::<Result<Vec<_>, _>>()?;
            if ids.is_empty() {
                return Err(invalid("a goal tower has no blocks".into()));
            }
            relations.extend(Goal::tower(zone, &ids));
        }
        for r in &self.goal.relations {
            relations.push(Relation::parse(r, ws)?);
        }
        Ok(Goal::new(relations))
    }

    fn from_scenario(s: &Scenario) -> ScenarioFile {
        let ws = s.world.workspace();
        let all_zones = ws.zones().len();
        let zones = ws
            .zones()
            .iter()
            .map(|z| ZoneFile {
                name: z.name.clone(),
                slots: z.slots,
                stacks: s
                    .world
                    .stacks(z.id)
                    .iter()
                    .map(|t| t.iter().map(|&b| ws.block_name(b)).collect())
                    .collect(),
            })
            .collect();
        let every_arm_travels = ws.arms().iter().all(|a| a.travels());
        let arms = ws
            .arms()
            .iter()
            .map(|a| ArmFile {
                name: a.name.clone(),
                reach: (a.reach.len() != all_zones)
                    .then(|| a.reach.iter().map(|&z| ws.zone_name(z)).collect()),
                grippers: a.has_two_grippers().then_some(2),
                holding: s.world.held(a.id).map(|b| ws.block_name(b)),
                rail: ws.rail_of(a.id).map(|(r, _)| ws.rails()[r].name.clone()),
                position: match s.world.over(a.id) {
                    Some(z) => Some(ws.zone_name(z)),
                    None => ws
                        .rail_of(a.id)
                        .map(|(r, k)| ws.zone_name(ws.rails()[r].start[k])),
                },
                travel: (a.travels() && !every_arm_travels).then_some(true),
                travel_cost: a.travel.map(|t| t.hop_cost).filter(|&c| c != 1),
                travel_time: a.travel.map(|t| t.hop_time).filter(|&c| c != 1),
                duration: (a.duration != 1).then_some(a.duration),
                holding_right: s.world.held_right(a.id).map(|b| ws.block_name(b)),
            })
            .collect();
        let blocks = ws
            .blocks()
            .iter()
            .map(|b| BlockFile {
                name: b.name.clone(),
                shape: (b.shape != Shape::Cube).then(|| b.shape.name().to_string()),
                size: (b.size != 1).then_some(b.size),
                colour: Some(b.colour.to_string()),
                fragile: b.fragile.then_some(true),
                move_cost: (b.move_cost != 1).then_some(b.move_cost),
                duration: (b.duration != 1).then_some(b.duration),
                small: b.small.then_some(true),
                forbidden: (!b.forbidden.is_empty())
                    .then(|| b.forbidden.iter().map(|&z| ws.zone_name(z)).collect()),
                allowed: None,
            })
            .collect();
        ScenarioFile {
            name: s.name.clone(),
            description: s.description.clone(),
            travel: every_arm_travels.then_some(true),
            zones,
            arms,
            blocks,
            goal: goal_file(&s.goal, ws),
        }
    }
}

/// Writes grounded goal chains as towers (`on table` of the bottom block
/// plus the `on` relations above it) and everything else as relations.
/// Reading the file back gives the same set of relations.
fn goal_file(goal: &Goal, ws: &Workspace) -> GoalFile {
    let rels = goal.normalized().relations;
    let mut used = vec![false; rels.len()];
    let upper = |b: BlockId| {
        rels.iter()
            .position(|r| matches!(*r, Relation::On { bottom, .. } if bottom == b))
    };
    let mut towers = Vec::new();
    for (i, r) in rels.iter().enumerate() {
        let Relation::OnTable { block, zone } = *r else {
            continue;
        };
        used[i] = true;
        let mut blocks = vec![block];
        let mut cur = block;
        while let Some(j) = upper(cur) {
            let Relation::On { top, .. } = rels[j] else {
                break;
            };
            if used[j] {
                break;
            }
            used[j] = true;
            blocks.push(top);
            cur = top;
        }
        towers.push(TowerFile {
            zone: zone.map(|z| ws.zone_name(z)),
            blocks: blocks.iter().map(|&b| ws.block_name(b)).collect(),
        });
    }
    let relations = rels
        .iter()
        .zip(&used)
        .filter(|(_, u)| !**u)
        .map(|(r, _)| r.describe(ws))
        .collect();
    GoalFile { towers, relations }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::Position;

    #[test]
    fn durations_and_travel_times_load_last_and_round_trip() {
        let text = r#"
name = "timed"
[[zones]]
name = "table1"
stacks = [["block_a"]]
[[zones]]
name = "table2"
[[arms]]
name = "arm1"
travel = true
travel_time = 4
duration = 2
[[blocks]]
name = "block_a"
duration = 3
"#;
        let s = Scenario::from_toml(text).unwrap();
        let ws = s.workspace();
        let (arm, block) = (ArmId(0), BlockId(0));
        let hop = crate::world::Operation::Move {
            arm,
            from: ZoneId(0),
            to: ZoneId(1),
        };
        let pick = crate::world::Operation::PickUp {
            arm,
            block,
            zone: ZoneId(0),
        };
        // A hop takes the travel time (the arm's factor is for block
        // actions); a pick-up takes block duration x arm factor.
        assert_eq!(ws.duration(&hop), 4);
        assert_eq!(ws.duration(&pick), 6);
        assert!(!ws.unit_durations());
        let back = Scenario::from_toml(&s.to_toml()).unwrap();
        assert_eq!(back.world, s.world);
        assert_eq!(back.workspace().duration(&hop), 4);
        assert!(Scenario::default_scenario().workspace().unit_durations());
    }

    const SMALL: &str = r##"
name = "small"
description = "two zones, one arm"

[[zones]]
name = "t1"
stacks = [["a", "b"]]

[[zones]]
name = "t2"

[[arms]]
name = "arm1"
holding = "c"

[[blocks]]
name = "a"
size = 2
shape = "cylinder"
colour = "#102030"

[[blocks]]
name = "b"
fragile = true
move_cost = 3
forbidden = ["t2"]

[[blocks]]
name = "c"
allowed = ["t2"]

[goal]
towers = [{ zone = "t2", blocks = ["a", "c"] }]
relations = ["b clear", "arm1 empty"]
"##;

    #[test]
    fn a_small_scenario_loads_with_every_field() {
        let s = Scenario::from_toml(SMALL).unwrap();
        let ws = s.workspace();
        assert_eq!(s.name, "small");
        assert_eq!(ws.arms()[0].reach, vec![ZoneId(0), ZoneId(1)]);
        let a = &ws.blocks()[0];
        assert_eq!(
            (a.size, a.shape, a.colour),
            (2, Shape::Cylinder, Colour::rgb(0x10, 0x20, 0x30))
        );
        let b = &ws.blocks()[1];
        assert!(b.fragile);
        assert_eq!(b.move_cost, 3);
        assert_eq!(b.forbidden, vec![ZoneId(1)]);
        assert_eq!(ws.blocks()[2].forbidden, vec![ZoneId(0)]);
        assert_eq!(s.world.position(BlockId(1)), Some(Position::On(BlockId(0))));
        assert_eq!(s.world.held(ArmId(0)), Some(BlockId(2)));
        let goal: Vec<String> = s.goal.relations.iter().map(|r| r.describe(ws)).collect();
        assert_eq!(goal, ["a on t2", "c on a", "b clear", "arm1 empty"]);
    }

    #[test]
    fn scenarios_survive_writing_and_reading() {
        let s = Scenario::from_toml(SMALL).unwrap();
        let text = s.to_toml();
        let back = Scenario::from_toml(&text).unwrap();
        assert_eq!(back.world, s.world);
        assert_eq!(back.goal.normalized(), s.goal.normalized());
        assert_eq!(back.description, s.description);
        assert!(text.contains("blocks = [\"a\", \"c\"]"), "{text}");
    }

    #[test]
    fn loading_errors_say_what_is_wrong() {
        let err = |text: &str| Scenario::from_toml(text).unwrap_err().to_string();
        let base = "name = \"x\"\n[[zones]]\nname = \"t1\"\n";
        assert_eq!(
            err(&format!(
                "{base}stacks = [[\"q\"]]\n[[arms]]\nname = \"a\"\n"
            )),
            "zone t1 names block `q`, which is not declared"
        );
        assert_eq!(
            err(&format!("{base}[[arms]]\nname = \"a\"\nreach = [\"t9\"]\n")),
            "the reach of arm a names zone `t9`, which is not declared"
        );
        assert_eq!(
            err(&format!("{base}[[arms]]\nname = \"a\"\n[[blocks]]\nname = \"b\"\n")),
            "the initial arrangement is not possible: b is nowhere; list every block exactly once, in the stacks of a zone or as an arm's `holding`"
        );
        assert!(err(&format!("{base}colour = 3\n")).contains("line 4"));
        assert!(err("name = \"x\"\nzones = []\narms = []\nspeed = 2\n")
            .contains("unknown field `speed`"));
        assert_eq!(
            err(&format!(
                "{base}stacks = [[\"b\"]]\n[[arms]]\nname = \"a\"\n[[blocks]]\nname = \"b\"\ncolour = \"mauve\"\n"
            )),
            "block b has colour `mauve`; expected one of red, blue, green, yellow, orange, purple, pink, cyan or `#rrggbb`"
        );
        assert_eq!(
            err(&format!(
                "{base}stacks = [[\"b\"]]\n[[arms]]\nname = \"a\"\n[[blocks]]\nname = \"b\"\n[goal]\nrelations = [\"b under b\"]\n"
            )),
            "goal relation `b under b` is not understood; write `A on B`, `A on ZONE`, `A on table`, `A at ZONE`, `A clear`, `ARM empty` or `ARM holds A`"
        );
        assert_eq!(
            err("name = \"x\"\n[[zones]]\nname = \"T1\"\n[[arms]]\nname = \"a\"\n"),
            "`T1` is not a valid name: use lower-case letters, digits, `-` and `_`, starting with a letter"
        );
    }

    #[test]
    fn the_default_scenario_loads() {
        let s = Scenario::default_scenario();
        assert_eq!(s.workspace().arms().len(), 2);
        assert_eq!(s.workspace().blocks().len(), 5);
        s.goal.validate(&s.world).unwrap();
        let file = format!(
            "{}/../scenarios/{DEFAULT_SCENARIO_FILE}",
            env!("CARGO_MANIFEST_DIR")
        );
        assert_eq!(Scenario::load(file).unwrap(), s);
    }
}
