//! Manipulable objects: blocks and their fixed properties.
//!
//! A [`Block`] holds what never changes while arms work: name, shape, size,
//! colour, whether it is fragile, what moving it costs and the zones it may
//! not be put in. Where a block *is* belongs to [`crate::world::World`].
//!
//! The two stacking rules live here so that the simulation, the goal
//! validator and the PDDL generator agree on them:
//! - a block only goes on a block at least as large ([`Block::fits_on`]);
//! - a fragile block supports nothing ([`Block::fragile`]).
//!
//! Shape and colour are for drawing only: the PDDL domain does not express
//! them, so a problem imported from PDDL gets defaults ([`Shape::Cube`],
//! [`Colour::for_index`]).

use std::fmt;

use planners::task::Cost;

use crate::world::ZoneId;

/// Index of a block in [`crate::world::Workspace::blocks`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BlockId(pub u32);

impl BlockId {
    /// The position in [`crate::world::Workspace::blocks`], for indexing.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl fmt::Display for BlockId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "block#{}", self.0)
    }
}

/// How a block is drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Shape {
    /// Drawn as a square; the default.
    #[default]
    Cube,
    /// Drawn with rounded ends.
    Cylinder,
}

impl Shape {
    /// The shape's name in scenario files: `cube` or `cylinder`.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Cube => "cube",
            Shape::Cylinder => "cylinder",
        }
    }

    /// The shape a scenario file names, if `s` is [`Shape::name`] of one.
    pub fn parse(s: &str) -> Option<Shape> {
        match s {
            "cube" => Some(Shape::Cube),
            "cylinder" => Some(Shape::Cylinder),
            _ => None,
        }
    }
}

/// An RGB colour for drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Colour {
    /// Red, 0 to 255.
    pub r: u8,
    /// Green, 0 to 255.
    pub g: u8,
    /// Blue, 0 to 255.
    pub b: u8,
}

impl Colour {
    /// The colour of red, green and blue components 0 to 255.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Colour {
        Colour { r, g, b }
    }

    /// The named colours of the assignment's GUI example, in its order.
    pub const PALETTE: [(&'static str, Colour); 8] = [
        ("red", Colour::rgb(220, 50, 47)),
        ("blue", Colour::rgb(38, 110, 210)),
        ("green", Colour::rgb(60, 170, 60)),
        ("yellow", Colour::rgb(230, 200, 40)),
        ("orange", Colour::rgb(240, 140, 20)),
        ("purple", Colour::rgb(150, 70, 190)),
        ("pink", Colour::rgb(240, 130, 180)),
        ("cyan", Colour::rgb(40, 200, 210)),
    ];

    /// The default colour of the `index`-th block: the palette, cycled.
    pub fn for_index(index: usize) -> Colour {
        Colour::PALETTE[index % Colour::PALETTE.len()].1
    }

    /// Parses a palette name (`red`) or a hex triple (`#1e90ff`).
    pub fn parse(s: &str) -> Option<Colour> {
        if let Some((_, c)) = Colour::PALETTE.iter().find(|(n, _)| *n == s) {
            return Some(*c);
        }
        let hex = s.strip_prefix('#')?;
        if hex.len() != 6 || !hex.is_ascii() {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
        Some(Colour::rgb(byte(0)?, byte(2)?, byte(4)?))
    }
}

impl fmt::Display for Colour {
    /// The palette name when there is one, else `#rrggbb`; [`Colour::parse`]
    /// reads both back.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match Colour::PALETTE.iter().find(|(_, c)| c == self) {
            Some((name, _)) => f.write_str(name),
            None => write!(f, "#{:02x}{:02x}{:02x}", self.r, self.g, self.b),
        }
    }
}

/// A block and its fixed properties.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Block {
    /// The block's position in its workspace.
    pub id: BlockId,
    /// A valid PDDL name, lower-case (see [`crate::world::is_valid_name`]).
    pub name: String,
    /// How the window draws it; the rules ignore it.
    pub shape: Shape,
    /// At least 1. Only the order of sizes matters to the rules.
    pub size: u32,
    /// How the window fills it; the rules ignore it.
    pub colour: Colour,
    /// Nothing may be stacked on a fragile block.
    pub fragile: bool,
    /// What every action handling this block costs (PDDL `move-cost`).
    pub move_cost: Cost,
    /// How long every action handling this block takes, in time units (at
    /// least 1; scenario field `duration`, default 1). An arm's own
    /// [`crate::world::RobotArm::duration`] multiplies it.
    pub duration: u64,
    /// Zones this block may not be in, sorted, without duplicates.
    pub forbidden: Vec<ZoneId>,
    /// A small block fits in one gripper of a two-gripper arm; a block that
    /// is not small needs the whole hand (both grippers). One-gripper arms
    /// hold any block in their one gripper.
    pub small: bool,
}

impl Block {
    /// A unit-cost, unit-duration, size-1 cube with the default colour of its index and no
    /// forbidden zone.
    pub fn new(id: BlockId, name: impl Into<String>) -> Block {
        Block {
            id,
            name: name.into(),
            shape: Shape::Cube,
            size: 1,
            colour: Colour::for_index(id.index()),
            fragile: false,
            move_cost: 1,
            duration: 1,
            forbidden: Vec::new(),
            small: false,
        }
    }

    /// Whether this block may be stacked on `bottom` as far as sizes go
    /// (PDDL `fits-on`). Fragility is a separate rule.
    pub fn fits_on(&self, bottom: &Block) -> bool {
        self.size <= bottom.size
    }

    /// Whether this block may be in `zone` (PDDL `can-place`).
    pub fn may_be_in(&self, zone: ZoneId) -> bool {
        self.forbidden.binary_search(&zone).is_err()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_print_and_parse_back() {
        for (name, c) in Colour::PALETTE {
            assert_eq!(c.to_string(), name);
            assert_eq!(Colour::parse(name), Some(c));
        }
        let odd = Colour::rgb(0x1e, 0x90, 0xff);
        assert_eq!(odd.to_string(), "#1e90ff");
        assert_eq!(Colour::parse("#1e90ff"), Some(odd));
        assert_eq!(Colour::parse("#1e90f"), None);
        assert_eq!(Colour::parse("#1e90fg"), None);
        assert_eq!(Colour::parse("mauve"), None);
    }

    #[test]
    fn size_rule_allows_equal_and_larger_bottoms_only() {
        let mut small = Block::new(BlockId(0), "small");
        let mut big = Block::new(BlockId(1), "big");
        small.size = 1;
        big.size = 3;
        assert!(small.fits_on(&big));
        assert!(!big.fits_on(&small));
        assert!(small.fits_on(&small.clone()));
    }

    #[test]
    fn forbidden_zones_are_looked_up() {
        let mut b = Block::new(BlockId(0), "b");
        b.forbidden = vec![ZoneId(1), ZoneId(3)];
        assert!(b.may_be_in(ZoneId(0)));
        assert!(!b.may_be_in(ZoneId(1)));
        assert!(b.may_be_in(ZoneId(2)));
        assert!(!b.may_be_in(ZoneId(3)));
    }
}
