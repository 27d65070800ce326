//! Editing the goal by moving blocks between goal towers (Define Goal).
//!
//! The goal is a set of relations ([`Goal`]); the goal view shows it as
//! towers ([`Goal::towers`]). A [`GoalDraft`] is that tower form made
//! editable: towers (each standing in a zone, or on any zone's table), the
//! blocks the goal does not place (the *tray*), and the relations that fix
//! no tower (`clear`, `empty`, `holds`), kept as they are. Dropping a block
//! moves it together with the blocks the goal puts above it, the way a
//! hand would lift the top of a tower.
//!
//! Every drop is checked by building the resulting goal and running
//! [`Goal::validate`] on it against the current world, so the goal view
//! refuses exactly what planning would refuse (sizes, fragile blocks,
//! forbidden zones, zones no arm can bring the block to) and shows the same
//! message.

use workshop::goal::{Goal, Relation};
use workshop::world::BlockId;
use workshop::world::World;
use workshop::world::ZoneId;

/// Where a dragged block is dropped in the goal view.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DropTarget {
    /// On the table of this zone: a new tower there.
    Zone(ZoneId),
    /// On the table of whatever zone: a new tower whose zone is free.
    AnyZone,
    /// On top of the tower this block is in.
    Block(BlockId),
    /// Back to the tray: the goal no longer places it.
    Tray,
}

/// One goal tower, bottom to top.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DraftTower {
    /// The zone the goal puts the tower in, if it says.
    pub zone: Option<ZoneId>,
    /// Whether the bottom block must stand on the table.
    pub on_table: bool,
    pub blocks: Vec<BlockId>,
}

/// The goal in editable tower form.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct GoalDraft {
    pub towers: Vec<DraftTower>,
    /// Relations that fix no tower.
    pub extra: Vec<Relation>,
}

impl GoalDraft {
    pub fn from_goal(goal: &Goal) -> GoalDraft {
        let towers: Vec<DraftTower> = goal
            .towers()
            .into_iter()
            .map(|t| DraftTower {
                zone: t.zone,
                on_table: t.on_table,
                blocks: t.blocks,
            })
            .collect();
        let in_tower = |b: BlockId| towers.iter().any(|t| t.blocks.contains(&b));
        let extra = goal
            .relations
            .iter()
            .filter(|r| match **r {
                Relation::On { .. } | Relation::OnTable { .. } => false,
                Relation::At { block, .. } => !in_tower(block),
                _ => true,
            })
            .copied()
            .collect();
        GoalDraft { towers, extra }
    }

    pub fn to_goal(&self) -> Goal {
        let mut relations = Vec::new();
        for t in &self.towers {
            if t.on_table {
                relations.extend(Goal::tower(t.zone, &t.blocks));
            } else {
                relations.extend(Goal::tower(None, &t.blocks).into_iter().skip(1));
                if let (Some(z), Some(&bottom)) = (t.zone, t.blocks.first()) {
                    relations.push(Relation::At {
                        block: bottom,
                        zone: z,
                    });
                }
            }
        }
        relations.extend(self.extra.iter().copied());
        Goal::new(relations)
    }

    /// The tower and level of `block`, if the goal places it.
    pub fn find(&self, block: BlockId) -> Option<(usize, usize)> {
        self.towers
            .iter()
            .enumerate()
            .find_map(|(i, t)| t.blocks.iter().position(|&b| b == block).map(|l| (i, l)))
    }

    /// The blocks of `world` that no goal tower places, in id order.
    pub fn tray(&self, world: &World) -> Vec<BlockId> {
        world
            .workspace()
            .blocks()
            .iter()
            .map(|b| b.id)
            .filter(|&b| self.find(b).is_none())
            .collect()
    }

    /// The draft after moving `block` (and what stands on it) to `target`;
    /// only the structure is checked here.
    pub fn moved(&self, block: BlockId, target: DropTarget) -> Result<GoalDraft, String> {
        let mut next = self.clone();
        // Lift the block and everything the goal puts on it.
        let lifted = match next.find(block) {
            Some((t, level)) => {
                let lifted = next.towers[t].blocks.split_off(level);
                if next.towers[t].blocks.is_empty() {
                    next.towers.remove(t);
                }
                lifted
            }
            None => vec![block],
        };
        next.extra.retain(|r| match *r {
            Relation::Holding { block: b, .. } | Relation::At { block: b, .. } => {
                !lifted.contains(&b)
            }
            _ => true,
        });
        match target {
            DropTarget::Tray => {}
            DropTarget::Zone(z) => next.towers.push(DraftTower {
                zone: Some(z),
                on_table: true,
                blocks: lifted,
            }),
            DropTarget::AnyZone => next.towers.push(DraftTower {
                zone: None,
                on_table: true,
                blocks: lifted,
            }),
            DropTarget::Block(onto) => {
                if lifted.contains(&onto) {
                    return Err("a block cannot be put on itself or on a block above it".into());
                }
                let (t, _) = next
                    .find(onto)
                    .ok_or("that block is not in a goal tower: put it on a table first")?;
                let top = *next.towers[t].blocks.last().unwrap_or(&onto);
                next.extra.retain(|r| *r != Relation::Clear(top));
                next.towers[t].blocks.extend(lifted);
            }
        }
        Ok(next)
    }
}

/// The goal after dropping `block` on `target`, validated against `world`;
/// the error is the reason to show.
pub fn drop_block(
    goal: &Goal,
    world: &World,
    block: BlockId,
    target: DropTarget,
) -> Result<Goal, String> {
    let next = GoalDraft::from_goal(goal).moved(block, target)?.to_goal();
    next.validate(world).map_err(|e| e.to_string())?;
    Ok(next)
}

/// The arrangement of `world` as a goal: every tower where it stands.
/// Held blocks are left out.
pub fn goal_from_world(world: &World) -> Goal {
    let mut relations = Vec::new();
    for (z, towers) in world.all_stacks().iter().enumerate() {
        for tower in towers {
            relations.extend(Goal::tower(Some(ZoneId(z as u32)), tower));
        }
    }
    Goal::new(relations)
}

#[cfg(test)]
mod tests {
    use super::*;
    use workshop::scenario::Scenario;

    fn load(name: &str) -> Scenario {
        Scenario::load(format!("{}/{name}.toml", crate::repo::SCENARIO_DIR)).unwrap()
    }

    #[test]
    fn draft_round_trips_the_default_goal() {
        let sc = Scenario::default_scenario();
        let draft = GoalDraft::from_goal(&sc.goal);
        assert_eq!(draft.towers.len(), 1);
        assert_eq!(draft.towers[0].blocks.len(), 5);
        assert_eq!(draft.to_goal().normalized(), sc.goal.normalized());
        assert!(draft.tray(&sc.world).is_empty());
    }

    #[test]
    fn dropping_moves_the_block_with_what_stands_on_it() {
        let sc = Scenario::default_scenario();
        let ws = sc.workspace();
        let id = |n: &str| ws.block_id(n).unwrap();
        // Goal: e-d-c-b-a on table3. Lift c (with b and a) onto table1.
        let g = drop_block(
            &sc.goal,
            &sc.world,
            id("block_c"),
            DropTarget::Zone(ZoneId(0)),
        )
        .unwrap();
        let d = GoalDraft::from_goal(&g);
        let t1 = d.towers.iter().find(|t| t.zone == Some(ZoneId(0))).unwrap();
        assert_eq!(t1.blocks, vec![id("block_c"), id("block_b"), id("block_a")]);
        let t3 = d.towers.iter().find(|t| t.zone == Some(ZoneId(2))).unwrap();
        assert_eq!(t3.blocks, vec![id("block_e"), id("block_d")]);
        // Then a onto d: a leaves the c tower and ends on top of d.
        let g = drop_block(
            &g,
            &sc.world,
            id("block_a"),
            DropTarget::Block(id("block_e")),
        )
        .unwrap();
        assert!(g.relations.contains(&Relation::On {
            top: id("block_a"),
            bottom: id("block_d")
        }));
        // To the tray: b is no longer placed, and a no longer on it.
        let g = drop_block(&g, &sc.world, id("block_b"), DropTarget::Tray).unwrap();
        assert!(GoalDraft::from_goal(&g)
            .tray(&sc.world)
            .contains(&id("block_b")));
        assert!(!g
            .relations
            .iter()
            .any(|r| matches!(r, Relation::On { top, .. } if *top == id("block_b"))));
    }

    #[test]
    fn illegal_drops_are_refused_with_the_rule() {
        let sc = load("tower-of-hanoi");
        let ws = sc.workspace();
        let mut by_size: Vec<_> = ws.blocks().iter().collect();
        by_size.sort_by_key(|b| b.size);
        let (small, big) = (by_size[0].id, by_size[by_size.len() - 1].id);
        // In the scenario's goal the big disk carries the others: lifting
        // it onto the small one would put the small one on itself.
        let err = drop_block(&sc.goal, &sc.world, big, DropTarget::Block(small)).unwrap_err();
        assert!(err.contains("on a block above it"), "{err}");
        let g = drop_block(&Goal::default(), &sc.world, small, DropTarget::AnyZone).unwrap();
        let err = drop_block(&g, &sc.world, big, DropTarget::Block(small)).unwrap_err();
        assert!(err.contains("is larger than"), "{err}");

        let sc = load("fragile-blocks");
        let ws = sc.workspace();
        let fragile = ws.blocks().iter().find(|b| b.fragile).unwrap().id;
        let other = ws.blocks().iter().find(|b| !b.fragile).unwrap().id;
        let g = drop_block(&Goal::default(), &sc.world, fragile, DropTarget::AnyZone).unwrap();
        let err = drop_block(&g, &sc.world, other, DropTarget::Block(fragile)).unwrap_err();
        assert!(err.contains("fragile"), "{err}");

        let sc = load("forbidden-zones");
        let ws = sc.workspace();
        let b = ws
            .blocks()
            .iter()
            .find(|b| !b.forbidden.is_empty())
            .unwrap();
        let err = drop_block(
            &Goal::default(),
            &sc.world,
            b.id,
            DropTarget::Zone(b.forbidden[0]),
        )
        .unwrap_err();
        assert!(err.contains("may not be placed"), "{err}");

        let sc = Scenario::default_scenario();
        let a = sc.workspace().block_id("block_a").unwrap();
        let err = drop_block(&sc.goal, &sc.world, a, DropTarget::Block(a)).unwrap_err();
        assert!(err.contains("on itself"), "{err}");
    }

    #[test]
    fn the_current_state_as_goal_holds_now() {
        let sc = Scenario::default_scenario();
        let g = goal_from_world(&sc.world);
        assert!(g.holds(&sc.world));
        assert!(!sc.goal.holds(&sc.world));
        assert_eq!(g.relations.len(), 5);
    }
}
