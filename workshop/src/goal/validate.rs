//! [`Goal::validate`]: the checks a goal passes before any search, each a
//! named step that returns the first relation at fault.
//!
//! The steps run in a fixed order, and later steps read the indexes that
//! earlier ones built (where each block rests, what stands on it, the zone
//! of each goal tower), so the error reported is always the first one in
//! this order:
//! 1. a block on itself;
//! 2. a block in two places;
//! 3. two blocks on one;
//! 4. `clear` against a block on it or a gripper holding it;
//! 5. a gripper empty and holding, or holding two blocks;
//! 6. a cycle of `on` relations;
//! 7. a goal tower in two zones;
//! 8. sizes and fragility on every `on`;
//!    then no zone with slots asked to hold more towers than it has slots;
//! 9. every block of a tower with a goal zone allowed in it and carriable
//!    to it;
//! 10. a tower without a goal zone still has a zone all its blocks can
//!     reach;
//! 11. an arm asked to hold a block can get hold of it.

use crate::world::{BlockId, Workspace, World, ZoneId};

use super::{reachable_zones, Goal, GoalError, Relation};

impl Goal {
    /// Checks the goal against the world before planning (see the module
    /// documentation). Relations about the current world's unreachable
    /// zones are accepted when they already hold.
    pub fn validate(&self, world: &World) -> Result<(), GoalError> {
        let rels: Vec<Relation> = self.normalized().relations;
        let mut c = Checks::new(world, &rels);
        c.no_block_on_itself()?;
        c.one_place_per_block()?;
        c.one_block_on_each()?;
        c.clear_is_consistent()?;
        c.one_block_per_gripper()?;
        c.no_cycle()?;
        c.one_zone_per_tower()?;
        c.sizes_and_fragility()?;
        c.towers_fit_in_slots()?;
        c.zones_allowed_and_reachable()?;
        c.zoneless_towers_have_a_zone()?;
        c.held_blocks_graspable()
    }
}

/// The goal's relations and the indexes the checks build over them.
struct Checks<'a> {
    world: &'a World,
    ws: &'a Workspace,
    rels: &'a [Relation],
    /// Per block: the relation that fixes where it rests (on, on-table,
    /// held), from [`Checks::one_place_per_block`].
    placed: Vec<Option<&'a Relation>>,
    /// Per block: the `on` relation with it as the bottom, from
    /// [`Checks::one_block_on_each`].
    on_top: Vec<Option<&'a Relation>>,
    /// Per tower bottom: its goal zone and the relation that fixes it, from
    /// [`Checks::one_zone_per_tower`].
    tower_zone: Vec<Option<(ZoneId, &'a Relation)>>,
}

impl<'a> Checks<'a> {
    fn new(world: &'a World, rels: &'a [Relation]) -> Checks<'a> {
        let ws = world.workspace();
        let n = ws.blocks().len();
        Checks {
            world,
            ws,
            rels,
            placed: vec![None; n],
            on_top: vec![None; n],
            tower_zone: vec![None; n],
        }
    }

    fn d(&self, r: &Relation) -> String {
        r.describe(self.ws)
    }

    fn blocks(&self) -> impl Iterator<Item = BlockId> {
        (0..self.ws.blocks().len()).map(|b| BlockId(b as u32))
    }

    /// The block `b` stands on in the goal, if a relation says so.
    fn below(&self, b: BlockId) -> Option<BlockId> {
        match self.placed[b.index()] {
            Some(Relation::On { bottom, .. }) => Some(*bottom),
            _ => None,
        }
    }

    /// The bottom of `b`'s goal chain (acyclic once [`Checks::no_cycle`]
    /// passed).
    fn bottom_of(&self, mut b: BlockId) -> BlockId {
        while let Some(next) = self.below(b) {
            b = next;
        }
        b
    }

    fn no_block_on_itself(&self) -> Result<(), GoalError> {
        for r in self.rels {
            if let Relation::On { top, bottom } = *r {
                if top == bottom {
                    return Err(GoalError::OnItself {
                        relation: self.d(r),
                    });
                }
            }
        }
        Ok(())
    }

    /// Two relations fixing where a block rests, or a held block that is
    /// also given a zone.
    fn one_place_per_block(&mut self) -> Result<(), GoalError> {
        for r in self.rels {
            if let Some(b) = r.placed_block() {
                if let Some(prev) = self.placed[b.index()] {
                    return Err(GoalError::TwoPlaces {
                        first: self.d(prev),
                        second: self.d(r),
                        block: self.ws.block_name(b),
                    });
                }
                self.placed[b.index()] = Some(r);
            }
        }
        for r in self.rels {
            if let Relation::At { block, .. } = *r {
                if let Some(h @ Relation::Holding { .. }) = self.placed[block.index()] {
                    return Err(GoalError::TwoPlaces {
                        first: self.d(h),
                        second: self.d(r),
                        block: self.ws.block_name(block),
                    });
                }
            }
        }
        Ok(())
    }

    fn one_block_on_each(&mut self) -> Result<(), GoalError> {
        for r in self.rels {
            if let Relation::On { bottom, .. } = *r {
                if let Some(prev) = self.on_top[bottom.index()] {
                    return Err(GoalError::TwoOnOne {
                        first: self.d(prev),
                        second: self.d(r),
                        block: self.ws.block_name(bottom),
                    });
                }
                self.on_top[bottom.index()] = Some(r);
            }
        }
        Ok(())
    }

    /// `clear` against something on the block or a gripper holding it.
    fn clear_is_consistent(&self) -> Result<(), GoalError> {
        for r in self.rels {
            if let Relation::Clear(b) = *r {
                if let Some(o) = self.on_top[b.index()] {
                    return Err(GoalError::Contradiction {
                        first: self.d(r),
                        second: self.d(o),
                        why: format!(
                            "{} cannot be clear with a block on it",
                            self.ws.block_name(b)
                        ),
                    });
                }
                if let Some(h @ Relation::Holding { .. }) = self.placed[b.index()] {
                    return Err(GoalError::Contradiction {
                        first: self.d(r),
                        second: self.d(h),
                        why: "a held block is not clear".to_string(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Grippers: empty and holding, or holding two blocks.
    fn one_block_per_gripper(&self) -> Result<(), GoalError> {
        let mut grip: Vec<Option<&Relation>> = vec![None; self.ws.arms().len()];
        for r in self.rels {
            let arm = match *r {
                Relation::ArmEmpty(a) | Relation::Holding { arm: a, .. } => a,
                _ => continue,
            };
            if self.ws.two_grippers(arm) {
                return Err(GoalError::TwoGripperHand {
                    relation: self.d(r),
                    arm: self.ws.arm_name(arm),
                });
            }
            if let Some(prev) = grip[arm.index()] {
                return Err(GoalError::Contradiction {
                    first: self.d(prev),
                    second: self.d(r),
                    why: format!("{} holds at most one block", self.ws.arm_name(arm)),
                });
            }
            grip[arm.index()] = Some(r);
        }
        Ok(())
    }

    /// Each block has at most one block under it now, so going down either
    /// ends or comes back.
    fn no_cycle(&self) -> Result<(), GoalError> {
        let n = self.ws.blocks().len();
        for start in self.blocks() {
            let mut cur = start;
            let mut chain = Vec::new();
            while let Some(next) = self.below(cur) {
                chain.push(Relation::On {
                    top: cur,
                    bottom: next,
                });
                cur = next;
                if cur == start {
                    return Err(GoalError::Cycle {
                        relations: chain.iter().map(|r| self.d(r)).collect(),
                    });
                }
                if chain.len() > n {
                    break; // a cycle not through `start`; found from its own members
                }
            }
        }
        Ok(())
    }

    /// Towers and their zones: the bottom of each block's goal chain, and
    /// the relation that fixes the chain's zone.
    fn one_zone_per_tower(&mut self) -> Result<(), GoalError> {
        for r in self.rels {
            let (block, zone) = match *r {
                Relation::OnTable {
                    block,
                    zone: Some(z),
                } => (block, z),
                Relation::At { block, zone } => (block, zone),
                _ => continue,
            };
            let root = self.bottom_of(block).index();
            match self.tower_zone[root] {
                Some((z, prev)) if z != zone => {
                    return Err(GoalError::TwoZones {
                        first: self.d(prev),
                        second: self.d(r),
                    })
                }
                Some(_) => {}
                None => self.tower_zone[root] = Some((zone, r)),
            }
        }
        Ok(())
    }

    /// Static rules on `on`: sizes and fragility.
    fn sizes_and_fragility(&self) -> Result<(), GoalError> {
        for r in self.rels {
            if let Relation::On { top, bottom } = *r {
                let blocks = self.ws.blocks();
                let (t, b) = (&blocks[top.index()], &blocks[bottom.index()]);
                if !t.fits_on(b) {
                    return Err(GoalError::TooLarge {
                        relation: self.d(r),
                        top: t.name.clone(),
                        top_size: t.size,
                        bottom: b.name.clone(),
                        bottom_size: b.size,
                    });
                }
                if b.fragile {
                    return Err(GoalError::Fragile {
                        relation: self.d(r),
                        block: b.name.clone(),
                    });
                }
            }
        }
        Ok(())
    }

    /// A zone with slots holds at most that many goal towers: chains whose
    /// bottom block the goal puts on the table of that zone.
    fn towers_fit_in_slots(&self) -> Result<(), GoalError> {
        let mut towers = vec![0u32; self.ws.zones().len()];
        for r in self.rels {
            let Relation::OnTable { block, .. } = *r else {
                continue;
            };
            let Some((zone, _)) = self.tower_zone[block.index()] else {
                continue;
            };
            towers[zone.index()] += 1;
            if let Some(slots) = self.ws.slots(zone).filter(|&n| towers[zone.index()] > n) {
                return Err(GoalError::TooManyTowers {
                    relation: self.d(r),
                    zone: self.ws.zone_name(zone),
                    slots,
                    towers: towers[zone.index()],
                });
            }
        }
        Ok(())
    }

    /// Every block of a tower with a goal zone must be allowed there and be
    /// carriable there.
    fn zones_allowed_and_reachable(&self) -> Result<(), GoalError> {
        let ws = self.ws;
        for block in self.blocks() {
            let root = self.bottom_of(block);
            let Some((zone, why)) = self.tower_zone[root.index()] else {
                continue;
            };
            let relation = self.d(why);
            if !ws.can_place(block, zone) {
                return Err(GoalError::Forbidden {
                    relation,
                    block: ws.block_name(block),
                    zone: ws.zone_name(zone),
                });
            }
            let already = self
                .rels
                .iter()
                .filter(|r| mentions(r, block))
                .all(|r| r.holds(self.world));
            if ws.arms_reaching(zone).next().is_none() && !already {
                return Err(GoalError::Unreachable {
                    relation,
                    zone: ws.zone_name(zone),
                });
            }
            if !reachable_zones(self.world, block).contains(&zone) {
                return Err(GoalError::CannotCarry {
                    relation,
                    block: ws.block_name(block),
                    zone: ws.zone_name(zone),
                });
            }
        }
        Ok(())
    }

    /// Towers without a goal zone still need one zone every block of the
    /// tower can be brought to.
    fn zoneless_towers_have_a_zone(&self) -> Result<(), GoalError> {
        for r in self.rels {
            let Relation::On { bottom, .. } = *r else {
                continue;
            };
            // Check each tower once, from the relation on its bottom block.
            if self.below(bottom).is_some() || self.tower_zone[bottom.index()].is_some() {
                continue;
            }
            let mut members = vec![bottom];
            let mut cur = bottom;
            while let Some(Relation::On { top, .. }) = self.on_top[cur.index()] {
                members.push(*top);
                cur = *top;
            }
            let mut common = reachable_zones(self.world, bottom);
            for &m in &members[1..] {
                let z = reachable_zones(self.world, m);
                common.retain(|c| z.contains(c));
            }
            if common.is_empty() {
                return Err(GoalError::NoCommonZone {
                    relation: self.d(r),
                    blocks: members.iter().map(|&b| self.ws.block_name(b)).collect(),
                });
            }
        }
        Ok(())
    }

    /// An arm asked to hold a block must reach a zone the block can get to
    /// (or hold it already).
    fn held_blocks_graspable(&self) -> Result<(), GoalError> {
        for r in self.rels {
            let Relation::Holding { arm, block } = *r else {
                continue;
            };
            if self.world.held(arm) == Some(block) {
                continue;
            }
            let reach = self
                .ws
                .arm(arm)
                .map(|a| a.reach.clone())
                .unwrap_or_default();
            let zones = reachable_zones(self.world, block);
            if !reach.iter().any(|z| zones.contains(z)) {
                return Err(GoalError::CannotGrasp {
                    relation: self.d(r),
                    arm: self.ws.arm_name(arm),
                    block: self.ws.block_name(block),
                });
            }
        }
        Ok(())
    }
}

/// Whether `r` is about `block`.
fn mentions(r: &Relation, block: BlockId) -> bool {
    match *r {
        Relation::On { top, bottom } => top == block || bottom == block,
        Relation::OnTable { block: b, .. }
        | Relation::At { block: b, .. }
        | Relation::Clear(b)
        | Relation::Holding { block: b, .. } => b == block,
        Relation::ArmEmpty(_) => false,
    }
}
