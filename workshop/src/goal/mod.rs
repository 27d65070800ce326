//! Target configurations: partial goals over the world, and their validation.
//!
//! A [`Goal`] is a conjunction of [`Relation`]s: only what the user cares
//! about ("block_a on block_b", "block_e on table3", "arm1 empty"); every
//! other block may end anywhere. Relations are written in scenario files in
//! a small text syntax ([`Relation::parse`], [`Relation::describe`]):
//!
//! | text                | relation                      | PDDL goal atoms                  |
//! |---------------------|-------------------------------|----------------------------------|
//! | `a on b`            | [`Relation::On`]              | `(on a b)`                       |
//! | `a on table3`       | [`Relation::OnTable`] in zone | `(on-table a) (at a table3)`     |
//! | `a on table`        | [`Relation::OnTable`], any zone | `(on-table a)`                 |
//! | `a at table3`       | [`Relation::At`] (anywhere in a tower there) | `(at a table3)`   |
//! | `a clear`           | [`Relation::Clear`]           | `(clear a)`                      |
//! | `arm1 empty`        | [`Relation::ArmEmpty`]        | `(arm-empty arm1)`               |
//! | `arm1 holds a`      | [`Relation::Holding`]         | `(holding arm1 a)`               |
//!
//! [`Goal::validate`] runs before any planning and refuses goals that no plan
//! can reach for a reason that can be named: a block on itself, a cycle, two
//! blocks on one, a block in two places, a tower in two zones, and goals
//! that break a static rule (size, fragile, forbidden zone, a zone no arm
//! can bring the block to, a tower whose blocks can meet in no zone, an arm
//! asked to hold a block it can never reach). Each error quotes the offending relation(s) in
//! the text syntax. Passing validation does not prove the goal reachable
//! (that is the planner's job); failing it proves it unreachable.

use std::collections::BTreeSet;

use crate::world::ArmId;
use crate::world::BlockId;
use crate::world::Workspace;
use crate::world::ZoneId;
use crate::world::{Fact, Position, World};

mod validate;

/// One relation the goal asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Relation {
    /// `top` directly on `bottom`.
    On {
        /// The upper block.
        top: BlockId,
        /// The block directly below it.
        bottom: BlockId,
    },
    /// `block` on the table: of `zone` if given, of any zone otherwise.
    OnTable {
        /// The block at the bottom of its tower.
        block: BlockId,
        /// The zone whose table, if the goal says.
        zone: Option<ZoneId>,
    },
    /// `block` in `zone`, at any height of a tower there.
    At {
        /// The block.
        block: BlockId,
        /// The zone it must be in.
        zone: ZoneId,
    },
    /// Nothing on `block`, and no gripper holds it.
    Clear(BlockId),
    /// The arm holds nothing.
    ArmEmpty(ArmId),
    /// `arm` holds `block`.
    Holding {
        /// The arm.
        arm: ArmId,
        /// The block in its gripper.
        block: BlockId,
    },
}

impl Relation {
    /// Whether the relation holds in `world`.
    pub fn holds(&self, world: &World) -> bool {
        match *self {
            Relation::On { top, bottom } => world.position(top) == Some(Position::On(bottom)),
            Relation::OnTable { block, zone } => match world.position(block) {
                Some(Position::OnTable(z)) => zone.is_none_or(|g| g == z),
                _ => false,
            },
            Relation::At { block, zone } => world.zone_of(block) == Some(zone),
            Relation::Clear(block) => world.is_clear(block),
            Relation::ArmEmpty(arm) => world.held_all(arm).is_empty(),
            Relation::Holding { arm, block } => world.held_all(arm).contains(&block),
        }
    }

    /// The PDDL goal atoms this relation stands for.
    pub fn facts(&self) -> Vec<Fact> {
        match *self {
            Relation::On { top, bottom } => vec![Fact::On(top, bottom)],
            Relation::OnTable { block, zone } => {
                let mut v = vec![Fact::OnTable(block)];
                v.extend(zone.map(|z| Fact::At(block, z)));
                v
            }
            Relation::At { block, zone } => vec![Fact::At(block, zone)],
            Relation::Clear(block) => vec![Fact::Clear(block)],
            Relation::ArmEmpty(arm) => vec![Fact::ArmEmpty(arm)],
            Relation::Holding { arm, block } => vec![Fact::Holding(arm, block)],
        }
    }

    /// The relation in the scenario text syntax: `block_a on block_b`.
    pub fn describe(&self, ws: &Workspace) -> String {
        let b = |id| ws.block_name(id);
        match *self {
            Relation::On { top, bottom } => format!("{} on {}", b(top), b(bottom)),
            Relation::OnTable { block, zone } => match zone {
                Some(z) => format!("{} on {}", b(block), ws.zone_name(z)),
                None => format!("{} on table", b(block)),
            },
            Relation::At { block, zone } => format!("{} at {}", b(block), ws.zone_name(zone)),
            Relation::Clear(block) => format!("{} clear", b(block)),
            Relation::ArmEmpty(arm) => format!("{} empty", ws.arm_name(arm)),
            Relation::Holding { arm, block } => format!("{} holds {}", ws.arm_name(arm), b(block)),
        }
    }

    /// Reads the text syntax of the module documentation. Words are
    /// separated by whitespace; names are looked up in `ws`.
    pub fn parse(text: &str, ws: &Workspace) -> Result<Relation, GoalError> {
        let words: Vec<&str> = text.split_whitespace().collect();
        let relation = words.join(" ");
        let unknown = |kind: &'static str, name: &str| GoalError::Unknown {
            relation: relation.clone(),
            kind,
            name: name.to_string(),
        };
        let block = |name: &str| ws.block_id(name).ok_or_else(|| unknown("block", name));
        match words.as_slice() {
            [x, "on", "table"] => Ok(Relation::OnTable {
                block: block(x)?,
                zone: None,
            }),
            [x, "on", y] => {
                let top = block(x)?;
                if let Some(zone) = ws.zone_id(y) {
                    Ok(Relation::OnTable {
                        block: top,
                        zone: Some(zone),
                    })
                } else {
                    let bottom = ws.block_id(y).ok_or_else(|| unknown("block or zone", y))?;
                    Ok(Relation::On { top, bottom })
                }
            }
            [x, "at", z] => Ok(Relation::At {
                block: block(x)?,
                zone: ws.zone_id(z).ok_or_else(|| unknown("zone", z))?,
            }),
            [x, "clear"] => Ok(Relation::Clear(block(x)?)),
            [a, "empty"] => Ok(Relation::ArmEmpty(
                ws.arm_id(a).ok_or_else(|| unknown("arm", a))?,
            )),
            [a, "holds", x] => Ok(Relation::Holding {
                arm: ws.arm_id(a).ok_or_else(|| unknown("arm", a))?,
                block: block(x)?,
            }),
            _ => Err(GoalError::Syntax { relation }),
        }
    }

    /// The block whose place the relation fixes, if any (the top block of
    /// `on`, the block of `on table` and `holds`).
    fn placed_block(&self) -> Option<BlockId> {
        match *self {
            Relation::On { top, .. } => Some(top),
            Relation::OnTable { block, .. } | Relation::Holding { block, .. } => Some(block),
            _ => None,
        }
    }
}

/// Why a goal cannot be reached (or cannot be read). Every message quotes
/// the offending relation in the scenario syntax.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum GoalError {
    /// A relation that is none of the scenario syntax's forms.
    #[error("goal relation `{relation}` is not understood; write `A on B`, `A on ZONE`, `A on table`, `A at ZONE`, `A clear`, `ARM empty` or `ARM holds A`")]
    Syntax {
        /// The relation as written.
        relation: String,
    },
    /// A relation naming an object the workspace does not have.
    #[error("goal relation `{relation}`: there is no {kind} named `{name}`")]
    Unknown {
        /// The relation as written.
        relation: String,
        /// What the name stands for there: "block", "zone" or "arm".
        kind: &'static str,
        /// The name that resolves to nothing.
        name: String,
    },
    /// `A on A`.
    #[error("goal relation `{relation}`: a block cannot be on itself")]
    OnItself {
        /// The relation as written.
        relation: String,
    },
    /// Two relations that put one block in two different places.
    #[error("goal relations `{first}` and `{second}` put {block} in two places")]
    TwoPlaces {
        /// The first relation, as written.
        first: String,
        /// The second one.
        second: String,
        /// The block they place twice.
        block: String,
    },
    /// Two relations that put two blocks directly on one block.
    #[error("goal relations `{first}` and `{second}` put two blocks on {block}")]
    TwoOnOne {
        /// The first relation, as written.
        first: String,
        /// The second one.
        second: String,
        /// The block below both.
        block: String,
    },
    /// `on` relations that go round in a circle.
    #[error("goal relations {} form a cycle", .relations.iter().map(|r| format!("`{r}`")).collect::<Vec<_>>().join(", "))]
    Cycle {
        /// The relations of the cycle, as written, in order.
        relations: Vec<String>,
    },
    /// Two relations that put blocks of one tower in different zones.
    #[error("goal relations `{first}` and `{second}` put one tower in two zones")]
    TwoZones {
        /// The first relation, as written.
        first: String,
        /// The second one.
        second: String,
    },
    /// Two relations that cannot both hold, for the reason `why`.
    #[error("goal relations `{first}` and `{second}` contradict each other: {why}")]
    Contradiction {
        /// The first relation, as written.
        first: String,
        /// The second one.
        second: String,
        /// Why they exclude each other, as a phrase.
        why: String,
    },
    /// An `on` relation that puts a block on a smaller one.
    #[error("goal relation `{relation}`: {top} (size {top_size}) is larger than {bottom} (size {bottom_size})")]
    TooLarge {
        /// The relation as written.
        relation: String,
        /// The upper block.
        top: String,
        /// Its size.
        top_size: u32,
        /// The lower block.
        bottom: String,
        /// Its size.
        bottom_size: u32,
    },
    /// `ARM empty` or `ARM holds A` for a two-gripper arm.
    #[error("goal relation `{relation}`: {arm} has two grippers, and goals do not say what a two-gripper arm holds (which gripper ends up with a small block is the plan's choice); state where the blocks stand instead")]
    TwoGripperHand {
        /// The relation as written.
        relation: String,
        /// The two-gripper arm.
        arm: String,
    },
    /// An `on` relation with a fragile block below.
    #[error("goal relation `{relation}`: {block} is fragile and cannot support anything")]
    Fragile {
        /// The relation as written.
        relation: String,
        /// The fragile block.
        block: String,
    },
    /// A relation that puts a block in a zone its rules forbid.
    #[error("goal relation `{relation}`: {block} may not be placed on {zone}")]
    Forbidden {
        /// The relation as written.
        relation: String,
        /// The block.
        block: String,
        /// The zone it may not go to.
        zone: String,
    },
    /// A relation about a zone that no arm reaches.
    #[error("goal relation `{relation}`: no arm can reach {zone}")]
    Unreachable {
        /// The relation as written.
        relation: String,
        /// The zone out of every arm's reach.
        zone: String,
    },
    /// A relation that needs a block in a zone that no chain of arms,
    /// handing it over through shared zones, brings it to.
    #[error("goal relation `{relation}`: no sequence of arms can carry {block} to {zone}")]
    CannotCarry {
        /// The relation as written.
        relation: String,
        /// The block.
        block: String,
        /// The zone it cannot be brought to.
        zone: String,
    },
    /// A tower whose blocks have no zone allowed to all of them.
    #[error("goal relation `{relation}`: no zone can hold the whole tower {}", .blocks.join(", "))]
    NoCommonZone {
        /// The relation as written.
        relation: String,
        /// The tower's blocks, bottom to top.
        blocks: Vec<String>,
    },
    /// More goal towers in a zone than it has slots.
    #[error("goal relation `{relation}`: {zone} has {slots} {} but the goal puts {towers} towers on it", if *.slots == 1 { "slot" } else { "slots" })]
    TooManyTowers {
        /// The relation that puts the last tower there, as written.
        relation: String,
        /// The slotted zone.
        zone: String,
        /// How many slots it has.
        slots: u32,
        /// How many towers the goal puts on it.
        towers: u32,
    },
    /// `ARM holds A` where the arm can never get hold of the block.
    #[error("goal relation `{relation}`: {arm} reaches no zone that {block} can be brought to")]
    CannotGrasp {
        /// The relation as written.
        relation: String,
        /// The arm.
        arm: String,
        /// The block it should hold.
        block: String,
    },
}

/// A goal tower for drawing: blocks bottom to top, as far as the goal fixes
/// them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GoalTower {
    /// The zone the goal puts the tower in, if it says.
    pub zone: Option<ZoneId>,
    /// Bottom to top.
    pub blocks: Vec<BlockId>,
    /// Whether the goal says the bottom block stands on the table (rather
    /// than the chain floating on whatever is below).
    pub on_table: bool,
}

/// A partial target configuration: all of `relations` must hold.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Goal {
    /// The relations, in the order the scenario lists them.
    pub relations: Vec<Relation>,
}

impl Goal {
    /// The goal that all of `relations` hold, unvalidated (see
    /// [`Goal::validate`]).
    pub fn new(relations: Vec<Relation>) -> Goal {
        Goal { relations }
    }

    /// The relations of a tower standing on the table: `blocks` bottom to
    /// top, the bottom one on `zone`'s table (any zone's if `None`).
    pub fn tower(zone: Option<ZoneId>, blocks: &[BlockId]) -> Vec<Relation> {
        let mut rels = Vec::new();
        if let Some(&bottom) = blocks.first() {
            rels.push(Relation::OnTable {
                block: bottom,
                zone,
            });
        }
        for w in blocks.windows(2) {
            rels.push(Relation::On {
                top: w[1],
                bottom: w[0],
            });
        }
        rels
    }

    /// Whether the goal asks for nothing (and so holds everywhere).
    pub fn is_empty(&self) -> bool {
        self.relations.is_empty()
    }

    /// Whether every relation holds in `world`.
    pub fn holds(&self, world: &World) -> bool {
        self.relations.iter().all(|r| r.holds(world))
    }

    /// The relations not (yet) true in `world`.
    pub fn unsatisfied(&self, world: &World) -> Vec<Relation> {
        self.relations
            .iter()
            .filter(|r| !r.holds(world))
            .copied()
            .collect()
    }

    /// The PDDL goal atoms, sorted, without duplicates.
    pub fn facts(&self) -> Vec<Fact> {
        let set: BTreeSet<Fact> = self.relations.iter().flat_map(|r| r.facts()).collect();
        set.into_iter().collect()
    }

    /// The same goal with relations sorted and deduplicated, for comparing
    /// goals regardless of how they were written.
    pub fn normalized(&self) -> Goal {
        let set: BTreeSet<Relation> = self.relations.iter().copied().collect();
        Goal {
            relations: set.into_iter().collect(),
        }
    }

    /// The goal's towers for drawing: maximal chains of `on` relations
    /// (bottom to top) and lone `on table` blocks. Relations that fix no
    /// tower (`clear`, `empty`, `holds`, `at` of a block in no chain) are not
    /// drawn as towers. Assumes a validated goal; on a goal with cycles the
    /// cyclic part is left out.
    pub fn towers(&self) -> Vec<GoalTower> {
        let mut upper = std::collections::BTreeMap::new();
        let mut lower = std::collections::BTreeMap::new();
        let mut in_chain = BTreeSet::new();
        for r in &self.relations {
            if let Relation::On { top, bottom } = *r {
                upper.insert(bottom, top);
                lower.insert(top, bottom);
                in_chain.insert(top);
                in_chain.insert(bottom);
            }
        }
        let mut table_zone = std::collections::BTreeMap::new();
        let mut at_zone = std::collections::BTreeMap::new();
        for r in &self.relations {
            match *r {
                Relation::OnTable { block, zone } => {
                    table_zone.insert(block, zone);
                    in_chain.insert(block);
                }
                Relation::At { block, zone } => {
                    at_zone.insert(block, zone);
                }
                _ => {}
            }
        }
        let mut towers = Vec::new();
        for &b in &in_chain {
            if lower.contains_key(&b) {
                continue;
            }
            let mut blocks = vec![b];
            let mut cur = b;
            while let Some(&t) = upper.get(&cur) {
                if blocks.contains(&t) {
                    break;
                }
                blocks.push(t);
                cur = t;
            }
            let zone = table_zone
                .get(&b)
                .copied()
                .flatten()
                .or_else(|| blocks.iter().find_map(|x| at_zone.get(x).copied()));
            towers.push(GoalTower {
                zone,
                blocks,
                on_table: table_zone.contains_key(&b),
            });
        }
        towers
    }
}

/// The zones `block` can end up in from where it is now (its zone, or the
/// zones its holder may put it down in).
pub fn reachable_zones(world: &World, block: BlockId) -> BTreeSet<ZoneId> {
    let ws = world.workspace();
    let starts: Vec<ZoneId> = match world.position(block) {
        None => Vec::new(),
        Some(Position::Held(arm)) => ws
            .arm(arm)
            .map(|a| a.reach.clone())
            .unwrap_or_default()
            .into_iter()
            .filter(|&z| ws.can_place(block, z))
            .collect(),
        Some(_) => world.zone_of(block).into_iter().collect(),
    };
    starts
        .into_iter()
        .flat_map(|z| ws.zones_reachable_by(block, z))
        .collect()
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::world::Block;
    use crate::world::RobotArm;
    use crate::world::Zone;

    /// t1: [a b] [c]   t2: [d]   t3: -   t4: [e] (reached by nobody)
    /// arm1 reaches t1, t2; arm2 reaches t2, t3.
    /// a size 3, b size 2, c size 1 fragile, d size 2 may not be on t3.
    fn world() -> World {
        let zones = ["t1", "t2", "t3", "t4"]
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
        let mut blocks: Vec<Block> = ["a", "b", "c", "d", "e"]
            .iter()
            .enumerate()
            .map(|(i, n)| Block::new(BlockId(i as u32), *n))
            .collect();
        blocks[0].size = 3;
        blocks[1].size = 2;
        blocks[2].fragile = true;
        blocks[3].size = 2;
        blocks[3].forbidden = vec![ZoneId(2)];
        let ws = Arc::new(Workspace::new(zones, arms, blocks).unwrap());
        World::new(
            ws,
            vec![
                vec![vec![BlockId(0), BlockId(1)], vec![BlockId(2)]],
                vec![vec![BlockId(3)]],
                vec![],
                vec![vec![BlockId(4)]],
            ],
            vec![None, None],
        )
        .unwrap()
    }

    fn goal(w: &World, rels: &[&str]) -> Goal {
        Goal::new(
            rels.iter()
                .map(|r| Relation::parse(r, w.workspace()).unwrap())
                .collect(),
        )
    }

    fn invalid(rels: &[&str]) -> String {
        let w = world();
        goal(&w, rels).validate(&w).unwrap_err().to_string()
    }

    #[test]
    fn relations_parse_and_print_back() {
        let w = world();
        let ws = w.workspace();
        for text in [
            "a on b",
            "a on t3",
            "a on table",
            "a at t2",
            "c clear",
            "arm1 empty",
            "arm2 holds d",
        ] {
            assert_eq!(Relation::parse(text, ws).unwrap().describe(ws), text);
        }
        assert_eq!(
            Relation::parse("  a   on\tb ", ws).unwrap(),
            Relation::On {
                top: BlockId(0),
                bottom: BlockId(1)
            }
        );
        assert_eq!(
            Relation::parse("x on b", ws).unwrap_err().to_string(),
            "goal relation `x on b`: there is no block named `x`"
        );
        assert_eq!(
            Relation::parse("a on nowhere", ws).unwrap_err().to_string(),
            "goal relation `a on nowhere`: there is no block or zone named `nowhere`"
        );
        assert!(matches!(
            Relation::parse("a under b", ws),
            Err(GoalError::Syntax { .. })
        ));
    }

    #[test]
    fn relations_hold_as_in_the_world() {
        let w = world();
        let g = goal(
            &w,
            &[
                "b on a",
                "a on t1",
                "a on table",
                "b at t1",
                "c clear",
                "arm1 empty",
            ],
        );
        assert!(g.holds(&w));
        let g = goal(&w, &["a on t2", "a clear", "arm1 holds a"]);
        assert_eq!(g.unsatisfied(&w).len(), 3);
    }

    #[test]
    fn facts_expand_zone_tables_into_two_atoms() {
        let w = world();
        let ws = w.workspace();
        let g = goal(&w, &["b on a", "a on t2"]);
        let atoms: Vec<String> = g.facts().iter().map(|f| f.to_pddl(ws)).collect();
        assert_eq!(atoms, ["(on-table a)", "(on b a)", "(at a t2)"]);
    }

    #[test]
    fn structural_contradictions_name_the_relations() {
        assert_eq!(
            invalid(&["a on a"]),
            "goal relation `a on a`: a block cannot be on itself"
        );
        assert_eq!(
            invalid(&["d on a", "d on b"]),
            "goal relations `d on a` and `d on b` put d in two places"
        );
        assert_eq!(
            invalid(&["d on a", "d on table"]),
            "goal relations `d on a` and `d on table` put d in two places"
        );
        assert_eq!(
            invalid(&["b on a", "d on a"]),
            "goal relations `b on a` and `d on a` put two blocks on a"
        );
        assert_eq!(
            invalid(&["b on d", "d on b"]),
            "goal relations `b on d`, `d on b` form a cycle"
        );
        assert_eq!(
            invalid(&["a clear", "b on a"]),
            "goal relations `a clear` and `b on a` contradict each other: a cannot be clear with a block on it"
        );
        assert_eq!(
            invalid(&["arm1 empty", "arm1 holds a"]),
            "goal relations `arm1 empty` and `arm1 holds a` contradict each other: arm1 holds at most one block"
        );
        assert_eq!(
            invalid(&["arm1 holds a", "a at t1"]),
            "goal relations `arm1 holds a` and `a at t1` put a in two places"
        );
        assert_eq!(
            invalid(&["b on a", "a on t1", "b at t2"]),
            "goal relations `a on t1` and `b at t2` put one tower in two zones"
        );
    }

    #[test]
    fn static_rules_are_checked_before_planning() {
        assert_eq!(
            invalid(&["a on b"]),
            "goal relation `a on b`: a (size 3) is larger than b (size 2)"
        );
        assert_eq!(
            invalid(&["e on c"]),
            "goal relation `e on c`: c is fragile and cannot support anything"
        );
        assert_eq!(
            invalid(&["d on t3"]),
            "goal relation `d on t3`: d may not be placed on t3"
        );
        // d is on the tower whose bottom is on t3.
        assert_eq!(
            invalid(&["b on t3", "d on b"]),
            "goal relation `b on t3`: d may not be placed on t3"
        );
        assert_eq!(
            invalid(&["a on t4"]),
            "goal relation `a on t4`: no arm can reach t4"
        );
        assert_eq!(
            invalid(&["e on t1"]),
            "goal relation `e on t1`: no sequence of arms can carry e to t1"
        );
    }

    #[test]
    fn towers_need_a_common_zone_and_grasps_a_reachable_block() {
        // e is stuck on t4 (no arm), so e and a can meet nowhere.
        assert_eq!(
            invalid(&["e on a"]),
            "goal relation `e on a`: no zone can hold the whole tower a, e"
        );
        assert_eq!(
            invalid(&["b on a", "e on b"]),
            "goal relation `b on a`: no zone can hold the whole tower a, b, e"
        );
        assert_eq!(
            invalid(&["arm1 holds e"]),
            "goal relation `arm1 holds e`: arm1 reaches no zone that e can be brought to"
        );
        let w = world();
        // d may not be on t3, but arm2 can take it on t2.
        goal(&w, &["arm2 holds d"]).validate(&w).unwrap();
        goal(&w, &["c on a"]).validate(&w).unwrap();
    }

    #[test]
    fn goals_that_already_hold_in_unreachable_zones_are_fine() {
        let w = world();
        goal(&w, &["e on t4", "e clear"]).validate(&w).unwrap();
        goal(&w, &["a on t3", "b on a", "d on t1"])
            .validate(&w)
            .unwrap();
        goal(&w, &[]).validate(&w).unwrap();
    }

    #[test]
    fn towers_are_chains_of_on_relations() {
        let w = world();
        let g = goal(
            &w,
            &["b on a", "a on t2", "d on c", "e on table", "c clear"],
        );
        let towers = g.towers();
        assert_eq!(
            towers,
            vec![
                GoalTower {
                    zone: Some(ZoneId(1)),
                    blocks: vec![BlockId(0), BlockId(1)],
                    on_table: true
                },
                GoalTower {
                    zone: None,
                    blocks: vec![BlockId(2), BlockId(3)],
                    on_table: false
                },
                GoalTower {
                    zone: None,
                    blocks: vec![BlockId(4)],
                    on_table: true
                },
            ]
        );
    }
}
