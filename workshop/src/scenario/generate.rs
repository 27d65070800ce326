//! Random solvable scenarios (`armplan generate`).
//!
//! [`generate`] builds a workshop, a random legal initial arrangement and a
//! goal that is a random legal arrangement reachable under the reach and
//! forbidden-zone constraints, from a seed: the same parameters give the
//! same scenario (with this build's `rand`).
//!
//! **Why every generated scenario is solvable.** By construction:
//! 1. every zone is reached by at least one arm (the arms' reach windows
//!    cover all zones and overlap, see [`reach_windows`]);
//! 2. the initial arrangement is legal: every block is in a zone it may be
//!    in, and every tower respects sizes and fragility;
//! 3. every block's goal zone is chosen among the zones the block can be
//!    carried to from its initial zone ([`Workspace::zones_reachable_by`]:
//!    a zone is one move away when some arm reaches both and the block may
//!    be put there), and the goal towers respect sizes and fragility.
//!
//! A plan then exists: dismantle every tower in place (each top block is
//! picked up by an arm reaching its zone, 1, and put down on the same
//! zone's table, allowed by 2; zones have room for any number of towers);
//! carry each block, alone, along its path of zones to its goal zone (3);
//! in each zone, build the goal towers bottom up: the next block is a lone
//! block on the same zone's table, the tower's top is clear, and the stack
//! is legal by 3. The goal is a subset of the relations of that final
//! arrangement, so the same plan reaches it. The tests check this claim by
//! planning and executing generated scenarios.
//!
//! With the model's features (two grippers, slots, travel, a shared rail:
//! [`Features`]) that plan may not exist (a slotted zone has no room to
//! dismantle towers in place), so [`generate_with`] builds the other way
//! round: the goal is a legal arrangement and the initial state the end of
//! a random walk of legal operations from it, which can be walked back.

use std::sync::Arc;

use rand::rngs::StdRng;
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};

use crate::goal::{Goal, Relation};
use crate::scenario::Scenario;
use crate::world::World;
use crate::world::{ArmId, RobotArm};
use crate::world::{Block, BlockId, Colour, Shape};
use crate::world::{Workspace, MAX_ZONES};
use crate::world::{Zone, ZoneId};

/// What to generate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GenParams {
    /// The number of blocks, 1 to [`MAX_BLOCKS`].
    pub blocks: usize,
    /// The number of arms, 1 to [`MAX_ARMS`].
    pub arms: usize,
    /// The number of zones, 1 to [`MAX_ZONES`].
    pub zones: usize,
    /// The random generator's seed: equal parameters give equal scenarios.
    pub seed: u64,
}

impl Default for GenParams {
    fn default() -> GenParams {
        GenParams {
            blocks: 6,
            arms: 2,
            zones: 3,
            seed: 0,
        }
    }
}

/// The largest number of blocks [`generate`] accepts.
pub const MAX_BLOCKS: usize = 200;
/// The largest number of arms [`generate`] accepts.
pub const MAX_ARMS: usize = 8;

/// Parameters outside the supported ranges.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GenError {
    /// No blocks, or more than [`MAX_BLOCKS`]: the number asked for.
    #[error("--blocks must be between 1 and {MAX_BLOCKS}, not {0}")]
    Blocks(usize),
    /// No arms, or more than [`MAX_ARMS`]: the number asked for.
    #[error("--arms must be between 1 and {MAX_ARMS}, not {0}")]
    Arms(usize),
    /// No zones, or more than [`MAX_ZONES`]: the number asked for.
    #[error("--zones must be between 1 and {MAX_ZONES}, not {0}")]
    Zones(usize),
    /// A share of small blocks outside 0 to 1: the share asked for.
    #[error("--small-fraction must be between 0 and 1, not {0}")]
    SmallFraction(f64),
    /// Zero slots per zone.
    #[error("--slots must be at least 1")]
    ZeroSlots,
    /// More two-gripper arms than arms.
    #[error("--two-grippers {two} asks for more two-gripper arms than the {arms} arms")]
    TwoGripperArms {
        /// The number of two-gripper arms asked for.
        two: usize,
        /// The number of arms.
        arms: usize,
    },
    /// One rail for more arms than zones.
    #[error("--rail puts {arms} arms on one rail over {zones} zones; arms on one rail are never over one zone at once, so use at most as many arms as zones")]
    RailArms {
        /// The number of arms.
        arms: usize,
        /// The number of zones.
        zones: usize,
    },
    /// The workshop with the features is refused (the model's reason).
    #[error("the generated workshop with these features is refused: {0}")]
    Features(String),
}

/// `a`, `b`, ..., `z`, `aa`, `ab`, ...
fn letters(mut i: usize) -> String {
    let mut s = Vec::new();
    loop {
        s.push(b'a' + (i % 26) as u8);
        if i < 26 {
            break;
        }
        i = i / 26 - 1;
    }
    s.reverse();
    String::from_utf8(s).unwrap_or_default()
}

/// Contiguous reach windows of `width` zones, one per arm, spread from the
/// first zone to the last. Consecutive windows overlap by at least one zone
/// when `width - 1 >= (zones - 1) / arms`, so blocks can be handed over
/// from any zone to any other.
pub fn reach_windows(zones: usize, arms: usize, width: usize) -> Vec<Vec<ZoneId>> {
    let width = width.clamp(1, zones);
    (0..arms)
        .map(|i| {
            let start = if arms == 1 {
                0
            } else {
                ((i * (zones - width)) as f64 / (arms - 1) as f64).round() as usize
            };
            (start..start + width).map(|z| ZoneId(z as u32)).collect()
        })
        .collect()
}

/// A random legal arrangement: each block (in random order) goes on a
/// random allowed zone (`zone_of`), either as a new tower or on a tower top
/// it may be stacked on.
fn arrange(
    ws: &Workspace,
    rng: &mut StdRng,
    zone_of: &dyn Fn(BlockId, &mut StdRng) -> ZoneId,
) -> Vec<Vec<Vec<BlockId>>> {
    let mut stacks: Vec<Vec<Vec<BlockId>>> = vec![Vec::new(); ws.zones().len()];
    let mut order: Vec<BlockId> = ws.blocks().iter().map(|b| b.id).collect();
    order.shuffle(rng);
    for b in order {
        let z = zone_of(b, rng).index();
        let tops: Vec<usize> = stacks[z]
            .iter()
            .enumerate()
            .filter(|(_, t)| t.last().is_some_and(|&top| ws.may_stack(b, top)))
            .map(|(i, _)| i)
            .collect();
        // Favour stacking so that towers, not rows of lone blocks, appear.
        if !tops.is_empty() && rng.gen_bool(0.7) {
            let i = tops[rng.gen_range(0..tops.len())];
            stacks[z][i].push(b);
        } else {
            stacks[z].push(vec![b]);
        }
    }
    stacks
}

/// The random workspace of `p`: zones `table1`..., arms with overlapping
/// windows of reach, blocks with random properties.
fn random_workspace(p: &GenParams, rng: &mut StdRng) -> Arc<Workspace> {
    let zones: Vec<Zone> = (0..p.zones)
        .map(|i| Zone::new(ZoneId(i as u32), format!("table{}", i + 1)))
        .collect();
    // The narrowest windows that still overlap, sometimes one zone wider.
    let min_width = if p.arms == 1 {
        p.zones
    } else {
        ((p.zones - 1).div_ceil(p.arms) + 1).min(p.zones)
    };
    let width = min_width + usize::from(rng.gen_bool(0.5));
    let arms: Vec<RobotArm> = reach_windows(p.zones, p.arms, width)
        .into_iter()
        .enumerate()
        .map(|(i, reach)| RobotArm {
            id: ArmId(i as u32),
            name: format!("arm{}", i + 1),
            reach,
            grippers: 1,
            travel: None,
            duration: 1,
        })
        .collect();
    let blocks: Vec<Block> = (0..p.blocks)
        .map(|i| {
            let mut b = Block::new(BlockId(i as u32), format!("block_{}", letters(i)));
            b.size = rng.gen_range(1..=3);
            b.shape = if rng.gen_bool(0.3) {
                Shape::Cylinder
            } else {
                Shape::Cube
            };
            b.colour = Colour::for_index(i);
            b.fragile = rng.gen_bool(0.15);
            b.move_cost = if rng.gen_bool(0.3) {
                rng.gen_range(2..=4)
            } else {
                1
            };
            // At most one forbidden zone, and never every zone.
            if p.zones > 1 && rng.gen_bool(0.2) {
                b.forbidden = vec![ZoneId(rng.gen_range(0..p.zones) as u32)];
            }
            b
        })
        .collect();
    // Zone lists are in range and names are unique and valid, so the
    // workspace invariants hold by construction.
    Arc::new(Workspace::new(zones, arms, blocks).expect("generated workspaces are valid"))
}

/// A goal reachable from `world`: random towers in zones each block can be
/// carried to, and a few lone blocks' zones.
fn random_goal(ws: &Workspace, world: &World, rng: &mut StdRng) -> Vec<Relation> {
    // Goal zones among the zones each block can be carried to.
    let reachable: Vec<Vec<ZoneId>> = ws
        .blocks()
        .iter()
        .map(|b| {
            let from = world.zone_of(b.id).unwrap_or(ZoneId(0));
            ws.zones_reachable_by(b.id, from)
        })
        .collect();
    let target = arrange(ws, rng, &|b, rng| {
        let zs = &reachable[b.index()];
        zs[rng.gen_range(0..zs.len())]
    });
    let mut relations = Vec::new();
    for (z, towers) in target.iter().enumerate() {
        for tower in towers {
            let zone = Some(ZoneId(z as u32));
            if tower.len() >= 2 {
                relations.extend(Goal::tower(zone, tower));
            } else if rng.gen_bool(0.3) {
                relations.push(Relation::OnTable {
                    block: tower[0],
                    zone,
                });
            }
        }
    }
    if relations.is_empty() {
        // Single lone blocks everywhere: ask for the first one's place.
        if let Some((z, towers)) = target.iter().enumerate().find(|(_, t)| !t.is_empty()) {
            relations.push(Relation::OnTable {
                block: towers[0][0],
                zone: Some(ZoneId(z as u32)),
            });
        }
    }
    relations
}

/// Generates a scenario (see the module documentation).
pub fn generate(p: &GenParams) -> Result<Scenario, GenError> {
    if p.blocks == 0 || p.blocks > MAX_BLOCKS {
        return Err(GenError::Blocks(p.blocks));
    }
    if p.arms == 0 || p.arms > MAX_ARMS {
        return Err(GenError::Arms(p.arms));
    }
    if p.zones == 0 || p.zones > MAX_ZONES {
        return Err(GenError::Zones(p.zones));
    }
    let mut rng = StdRng::seed_from_u64(p.seed);
    let ws = random_workspace(p, &mut rng);
    let allowed = |b: BlockId| -> Vec<ZoneId> {
        ws.zones()
            .iter()
            .map(|z| z.id)
            .filter(|&z| ws.can_place(b, z))
            .collect()
    };
    let initial = arrange(&ws, &mut rng, &|b, rng| {
        let zs = allowed(b);
        zs[rng.gen_range(0..zs.len())]
    });
    let held = vec![None; ws.arms().len()];
    let world = World::new(ws.clone(), initial, held).expect("arrangements place every block once");

    let relations = random_goal(&ws, &world, &mut rng);
    Ok(Scenario {
        name: format!(
            "generated-b{}-a{}-z{}-s{}",
            p.blocks, p.arms, p.zones, p.seed
        ),
        description: format!(
            "random solvable scenario: armplan generate --blocks {} --arms {} --zones {} --seed {}",
            p.blocks, p.arms, p.zones, p.seed
        ),
        world,
        goal: Goal::new(relations),
    })
}

/// The model's optional features for [`generate_with`]; the default is
/// none of them (one gripper, unlimited zones, no travel, own tracks).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Features {
    /// How many arms, the first ones, have two grippers.
    pub two_gripper_arms: usize,
    /// The share of blocks, 0 to 1, that are small (fit in one gripper of a
    /// two-gripper arm): the first `round(share * blocks)` blocks.
    pub small_fraction: f64,
    /// Slots per zone (`None`: room for any number of towers). A zone
    /// whose generated goal arrangement has more towers gets that many.
    pub slots: Option<u32>,
    /// Whether every arm travels (hop cost 1).
    pub travel: bool,
    /// The name of one shared rail carrying every arm, left to right in
    /// arm order, each reaching the zones it can ever be over.
    pub rail: Option<String>,
}

impl Features {
    /// Whether no feature is asked for.
    pub fn is_none(&self) -> bool {
        self.two_gripper_arms == 0 && self.slots.is_none() && !self.travel && self.rail.is_none()
    }
}

/// Generates a scenario with `features`: [`generate`] itself when there are
/// none. Otherwise the workshop of [`generate`] gets the features, the
/// arrangement [`generate`] starts from becomes the goal (every block's
/// place), and the initial state is where a random walk of legal
/// operations (moves included) from that arrangement ends, blocks in hand
/// and arms' positions included.
///
/// **Why it is solvable.** Every operation can be undone right after it:
/// a pick-up by the put-down of the same block in the same zone by the
/// same arm (the slot it freed is free, the block was allowed there, the
/// arm reaches the zone and is over it), a put-down by the pick-up, a stack
/// by the unstack and the other way round, a move by the move back (the
/// zone it left is vacant). A two-gripper arm's undo uses the same gripper:
/// after a small block leaves the left gripper, the left one is free, so
/// it takes the block back; after it leaves the right one, the left one is
/// still busy. So the walk's undos, last first, are a plan from the
/// initial state to the goal.
pub fn generate_with(p: &GenParams, features: &Features) -> Result<Scenario, GenError> {
    let base = generate(p)?;
    if features.is_none() {
        return Ok(base);
    }
    if !(0.0..=1.0).contains(&features.small_fraction) {
        return Err(GenError::SmallFraction(features.small_fraction));
    }
    if features.slots == Some(0) {
        return Err(GenError::ZeroSlots);
    }
    if features.two_gripper_arms > p.arms {
        return Err(GenError::TwoGripperArms {
            two: features.two_gripper_arms,
            arms: p.arms,
        });
    }
    if features.rail.is_some() && p.arms > p.zones {
        return Err(GenError::RailArms {
            arms: p.arms,
            zones: p.zones,
        });
    }
    let anchor = base.world.all_stacks().to_vec();
    let ws = featured_workspace(base.workspace(), &anchor, features, None)?;
    let held = vec![None; ws.arms().len()];
    let goal_world = World::new(Arc::new(ws), anchor.clone(), held)
        .map_err(|e| GenError::Features(e.to_string()))?;
    let mut rng = StdRng::seed_from_u64(p.seed ^ 0x5eed_f00d);
    let mut w = goal_world.clone();
    for _ in 0..4 * p.blocks + 2 * p.arms {
        let choices = w.applicable();
        let Some(op) = choices.choose(&mut rng) else {
            break;
        };
        w.apply(op).map_err(|e| GenError::Features(e.to_string()))?;
    }
    // The initial state is the walk's end: the workspace's start positions
    // are where the travelling arms stopped.
    let positions: Vec<Option<ZoneId>> =
        w.workspace().arms().iter().map(|a| w.over(a.id)).collect();
    let ws = featured_workspace(base.workspace(), &anchor, features, Some(&positions))?;
    let arms = ws.arms().len() as u32;
    let held: Vec<Option<BlockId>> = (0..arms).map(|a| w.held(ArmId(a))).collect();
    let right: Vec<Option<BlockId>> = (0..arms).map(|a| w.held_right(ArmId(a))).collect();
    let world = World::with_right_grippers(Arc::new(ws), w.all_stacks().to_vec(), held, right)
        .map_err(|e| GenError::Features(e.to_string()))?;
    let mut relations = Vec::new();
    for (z, towers) in anchor.iter().enumerate() {
        for tower in towers {
            relations.extend(Goal::tower(Some(ZoneId(z as u32)), tower));
        }
    }
    Ok(Scenario {
        name: base.name,
        description: format!(
            "random solvable scenario with features: {}",
            base.description
                .trim_start_matches("random solvable scenario: ")
        ),
        world,
        goal: Goal::new(relations),
    })
}

/// `ws` with `features`: the arms' grippers, travel (starting over
/// `positions` when given) and rail, the small blocks, and the zones'
/// slots (at least the towers of `anchor`).
fn featured_workspace(
    ws: &Workspace,
    anchor: &[Vec<Vec<BlockId>>],
    features: &Features,
    positions: Option<&[Option<ZoneId>]>,
) -> Result<Workspace, GenError> {
    let zone_count = ws.zones().len();
    let arm_count = ws.arms().len();
    let mut zones = ws.zones().to_vec();
    if let Some(n) = features.slots {
        for (z, zone) in zones.iter_mut().enumerate() {
            zone.slots = Some(n.max(anchor[z].len() as u32));
        }
    }
    let mut arms = ws.arms().to_vec();
    for (k, arm) in arms.iter_mut().enumerate() {
        if k < features.two_gripper_arms {
            arm.grippers = 2;
        }
        if features.rail.is_some() {
            // The zones the k-th of m arms on one rail can ever be over.
            arm.reach = (k..=zone_count - arm_count + k)
                .map(|z| ZoneId(z as u32))
                .collect();
        }
        if features.travel {
            let start = positions
                .and_then(|p| p[k])
                .or_else(|| arm.reach.first().copied())
                .unwrap_or(ZoneId(0));
            arm.travel = Some(crate::world::Travel {
                start,
                hop_cost: 1,
                hop_time: 1,
            });
        }
    }
    let small = (features.small_fraction * ws.blocks().len() as f64).round() as usize;
    let mut blocks = ws.blocks().to_vec();
    for b in blocks.iter_mut().take(small) {
        b.small = true;
    }
    let out = Workspace::new(zones, arms, blocks).map_err(|e| GenError::Features(e.to_string()))?;
    match &features.rail {
        None => Ok(out),
        Some(name) => {
            let spec = (0..arm_count)
                .map(|k| {
                    let arm = ArmId(k as u32);
                    (arm, positions.and_then(|p| p[k]))
                })
                .collect();
            out.with_rails(vec![(name.clone(), spec)])
                .map_err(|e| GenError::Features(e.to_string()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn letters_count_like_spreadsheet_columns() {
        assert_eq!(letters(0), "a");
        assert_eq!(letters(25), "z");
        assert_eq!(letters(26), "aa");
        assert_eq!(letters(27), "ab");
        assert_eq!(letters(26 + 26 * 26), "aaa");
    }

    #[test]
    fn reach_windows_cover_and_overlap() {
        let w = reach_windows(5, 2, 3);
        assert_eq!(w[0], vec![ZoneId(0), ZoneId(1), ZoneId(2)]);
        assert_eq!(w[1], vec![ZoneId(2), ZoneId(3), ZoneId(4)]);
        // Starts 0, round(0.5) = 1, 1.
        let w = reach_windows(3, 3, 2);
        assert_eq!(
            w,
            vec![
                vec![ZoneId(0), ZoneId(1)],
                vec![ZoneId(1), ZoneId(2)],
                vec![ZoneId(1), ZoneId(2)],
            ]
        );
        assert_eq!(reach_windows(4, 1, 4)[0].len(), 4);
    }

    #[test]
    fn generation_is_deterministic_and_valid() {
        for seed in 0..30 {
            for (blocks, arms, zones) in [(5, 1, 3), (8, 2, 4), (12, 3, 5), (3, 2, 1)] {
                let p = GenParams {
                    blocks,
                    arms,
                    zones,
                    seed,
                };
                let s = generate(&p).unwrap();
                assert_eq!(s, generate(&p).unwrap());
                assert!(!s.goal.is_empty());
                s.goal
                    .validate(&s.world)
                    .unwrap_or_else(|e| panic!("{p:?}: {e}"));
                // Initial towers are legal.
                let ws = s.workspace();
                for z in ws.zones() {
                    for t in s.world.stacks(z.id) {
                        for w in t.windows(2) {
                            assert!(ws.may_stack(w[1], w[0]), "{p:?}");
                        }
                        assert!(t.iter().all(|&b| ws.can_place(b, z.id)));
                    }
                }
                // The scenario survives TOML.
                let back = Scenario::from_toml(&s.to_toml()).unwrap();
                assert_eq!(back.world, s.world);
            }
        }
    }

    #[test]
    fn bad_parameters_are_refused() {
        let p = |blocks, arms, zones| GenParams {
            blocks,
            arms,
            zones,
            seed: 1,
        };
        assert_eq!(generate(&p(0, 1, 3)), Err(GenError::Blocks(0)));
        assert_eq!(generate(&p(3, 0, 3)), Err(GenError::Arms(0)));
        assert_eq!(
            generate(&p(3, 1, 9)).unwrap_err().to_string(),
            "--zones must be between 1 and 8, not 9"
        );
    }
}
