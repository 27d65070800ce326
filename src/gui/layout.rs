//! Pure geometry: where every region, zone, tower, block and arm goes for a
//! given window size.
//!
//! [`Layout::new`] splits the window into a toolbar, the workspace view, the
//! goal view and the information panel; [`SceneGeometry`] places one scene
//! (the workspace or the goal) inside its region. Everything scales with the
//! window: the block unit is the largest that fits the tallest tower the
//! scene may have to show (its *capacity*, in block units), the zones share
//! the width, and towers in a crowded zone are packed closer (blocks shrink
//! rather than overflow). Nothing here depends on time or on macroquad, so
//! the same numbers drive drawing, hit testing and the tests.
//!
//! Scene conventions: a block's drawn height equals its drawn width (cubes
//! are squares; cylinders are drawn in the same box), and its side grows
//! with its size relative to the largest block of the workspace
//! ([`size_factor`]). Arms hang from a rail at the top of the workspace; a
//! free or holding arm rests at its *home* point above the towers, so a
//! static world has exactly one picture.

use workshop::world::ArmId;
use workshop::world::Workspace;
use workshop::world::{Block, BlockId};
use workshop::world::{Spot, World};

use super::geom::{Pt, Rect};

/// The regions of the window.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    pub window: Rect,
    pub toolbar: Rect,
    pub workspace: Rect,
    /// The goal view, including its header row.
    pub goal: Rect,
    pub goal_header: Rect,
    pub goal_scene: Rect,
    pub panel: Rect,
    /// The base font size in pixels; headings and small print derive from it.
    pub font: f32,
}

impl Layout {
    pub fn new(width: f32, height: f32) -> Layout {
        let width = width.max(320.0);
        let height = height.max(240.0);
        let window = Rect::new(0.0, 0.0, width, height);
        let font = (height / 52.0)
            .clamp(11.0, 20.0)
            .min(width / 70.0)
            .max(10.0);
        let toolbar_h = (font * 2.6).round();
        let (toolbar, body) = window.split_top(toolbar_h);
        let panel_w = (width * 0.30).clamp(260.0_f32.min(width * 0.45), 520.0);
        let (main, panel) = body.split_left(width - panel_w);
        let (workspace, goal) = main.split_top(main.h * 0.64);
        let (goal_header, goal_scene) = goal.split_top((font * 2.2).round());
        Layout {
            window,
            toolbar,
            workspace,
            goal,
            goal_header,
            goal_scene,
            panel,
            font,
        }
    }
}

/// How much of the block unit a block of `size` takes, when the largest
/// block of the workspace has `max_size`: between 0.55 and 1.
pub fn size_factor(size: u32, max_size: u32) -> f32 {
    let max = max_size.max(1) as f32;
    0.55 + 0.45 * (size.min(max_size.max(1)) as f32 / max)
}

/// The height, in block units, of the tallest of `towers`.
pub fn towers_capacity<'a>(ws: &Workspace, towers: impl IntoIterator<Item = &'a [BlockId]>) -> f32 {
    let max_size = max_block_size(ws);
    towers
        .into_iter()
        .map(|t| {
            t.iter()
                .filter_map(|&b| ws.block(b))
                .map(|b| size_factor(b.size, max_size))
                .sum::<f32>()
        })
        .fold(0.0, f32::max)
}

/// The height in block units of the tallest tower of `world`.
pub fn world_capacity(world: &World) -> f32 {
    let ws = world.workspace();
    towers_capacity(
        ws,
        world
            .all_stacks()
            .iter()
            .flat_map(|z| z.iter().map(Vec::as_slice)),
    )
}

pub fn max_block_size(ws: &Workspace) -> u32 {
    ws.blocks().iter().map(|b| b.size).max().unwrap_or(1).max(1)
}

/// Where one arm is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmGeometry {
    /// The shoulder at rest, on the rail (the carriage slides along the
    /// rail within `reach_span`).
    pub base: Pt,
    /// Where the grip point rests when the arm is idle.
    pub home: Pt,
    /// The length of each of the two wrist links.
    pub link: f32,
    /// Which side the wrist's knuckle bends to (-1 left, +1 right).
    pub elbow_side: f32,
    /// The horizontal extent of the zones it reaches.
    pub reach_span: (f32, f32),
}

/// The angle of the wrist links from the vertical, in radians.
pub const KNUCKLE_ANGLE: f32 = 0.9;

/// The drawn joints of one arm, top to bottom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmJoints {
    pub carriage: Pt,
    pub column_end: Pt,
    pub knuckle: Pt,
    pub wrist: Pt,
}

/// One scene (workspace or goal) placed in its region.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneGeometry {
    pub area: Rect,
    /// One column per zone (and, for the goal view, possibly an "any zone"
    /// column after them): the whole column, from the top of the scene to
    /// the floor.
    pub columns: Vec<Rect>,
    /// The table tops, one per column, their top edge at `floor`.
    pub tables: Vec<Rect>,
    pub floor: f32,
    /// The side of the largest block, in pixels.
    pub unit: f32,
    pub max_size: u32,
    /// The y of the rail the arms hang from.
    pub rail: f32,
    /// The font size of the scene's labels (zone names, badges).
    pub font: f32,
    pub arms: Vec<ArmGeometry>,
}

impl SceneGeometry {
    /// Lays out `columns` zone columns in `area`, tall enough for towers of
    /// `capacity` block units, with arms when `arms` is true.
    pub fn new(
        area: Rect,
        columns: usize,
        capacity: f32,
        ws: &Workspace,
        arms: bool,
        font: f32,
    ) -> SceneGeometry {
        let columns = columns.max(1);
        let margin = (area.w * 0.02).clamp(6.0, 24.0);
        let inner = Rect::new(
            area.x + margin,
            area.y,
            (area.w - 2.0 * margin).max(1.0),
            area.h,
        );
        let gap = (inner.w * 0.025).clamp(4.0, 28.0);
        let col_w = ((inner.w - gap * (columns as f32 - 1.0)) / columns as f32).max(1.0);
        // Below the floor: the table slab, its label and, with arms, a row
        // of chips naming the arms that reach it. Above the rail: the arms'
        // state badges.
        let slab_max = 12.0;
        let below = if arms {
            slab_max + font * 3.3
        } else {
            slab_max + font * 1.6
        };
        let floor = area.bottom() - below;
        let rail = area.y + if arms { font * 2.6 } else { 0.0 };
        let top_base = if arms {
            rail + font * 1.2
        } else {
            area.y + font * 0.6
        };
        // Towers of `capacity` units must fit between the top of the
        // columns and the floor; with arms, above them go a held block, the
        // fingers, the wrist links and some clearance (`reserve` units).
        let reserve = if arms { 2.6 } else { 0.25 };
        let capacity = capacity.max(if arms { 3.0 } else { 2.0 });
        let unit = ((floor - top_base) / (capacity + reserve))
            .min(col_w / 2.4)
            .clamp(4.0, 96.0);
        let top = if arms {
            top_base + unit * 2.4
        } else {
            top_base
        };
        let slab = (unit * 0.2).clamp(4.0, slab_max);
        let columns_r: Vec<Rect> = (0..columns)
            .map(|i| Rect::new(inner.x + i as f32 * (col_w + gap), top, col_w, floor - top))
            .collect();
        let tables = columns_r
            .iter()
            .map(|c| Rect::new(c.x, floor, c.w, slab))
            .collect();
        let mut geo = SceneGeometry {
            area,
            columns: columns_r,
            tables,
            floor,
            unit,
            max_size: max_block_size(ws),
            rail,
            font,
            arms: Vec::new(),
        };
        if arms {
            geo.arms = geo.place_arms(ws, top);
        }
        geo
    }

    fn place_arms(&self, ws: &Workspace, top: f32) -> Vec<ArmGeometry> {
        let n = ws.arms().len();
        // The grip point at rest: a held block hangs below it, clear of the
        // tallest tower (see `new`).
        let home_y = top - self.unit * 1.4;
        ws.arms()
            .iter()
            .enumerate()
            .map(|(i, arm)| {
                let cols: Vec<&Rect> = arm
                    .reach
                    .iter()
                    .filter_map(|z| self.columns.get(z.index()))
                    .collect();
                let (lo, hi) = if cols.is_empty() {
                    (self.area.x, self.area.right())
                } else {
                    (
                        cols.iter().map(|c| c.x).fold(f32::MAX, f32::min),
                        cols.iter().map(|c| c.right()).fold(f32::MIN, f32::max),
                    )
                };
                // Spread the arms' homes over the width, each above its own
                // reach.
                let spread = self.area.x + self.area.w * (i as f32 + 1.0) / (n as f32 + 1.0);
                let mut x = spread.clamp(lo + (hi - lo) * 0.15, hi - (hi - lo) * 0.15);
                // An arm on a shared rail rests over its start zone, so
                // that the arms of a rail rest in order, one per column.
                if let Some((r, k)) = ws.rail_of(arm.id) {
                    if let Some(c) = self.columns.get(ws.rails()[r].start[k].index()) {
                        x = c.centre().x;
                    }
                }
                // A gantry arm: the carriage slides along the rail, a
                // telescopic column drops from it, and a two-link wrist
                // (short links, fixed bend) carries the gripper. Long
                // two-link arms would have to fold flat at rest to cover
                // the tower heights; this shape stays compact at every
                // height.
                ArmGeometry {
                    base: Pt::new(x, self.rail),
                    home: Pt::new(x, home_y),
                    link: (self.unit * 0.42).max(5.0),
                    elbow_side: if i % 2 == 0 { 1.0 } else { -1.0 },
                    reach_span: (lo, hi),
                }
            })
            .collect()
    }

    /// The drawn side of `block` when its tower stands in a slot of width
    /// `pitch`.
    pub fn block_side(&self, block: &Block, pitch: f32) -> f32 {
        (self.unit * size_factor(block.size, self.max_size)).min(pitch * 0.9)
    }

    /// The centre x and the width of slot `stack` of `count` slots in
    /// `column`: slots are centred in the column and packed closer when the
    /// column is crowded.
    pub fn slot(&self, column: usize, stack: usize, count: usize) -> (f32, f32) {
        let Some(col) = self.columns.get(column) else {
            return (self.area.x, self.unit);
        };
        let count = count.max(1);
        let pitch = (self.unit * 1.25).min(col.w / count as f32);
        let first = col.centre().x - pitch * count as f32 / 2.0 + pitch / 2.0;
        (first + pitch * stack as f32, pitch)
    }

    /// The rectangles of the blocks of one tower standing in slot `stack` of
    /// `count` in `column`, bottom to top.
    pub fn tower_rects(
        &self,
        ws: &Workspace,
        column: usize,
        stack: usize,
        count: usize,
        tower: &[BlockId],
    ) -> Vec<Rect> {
        let (cx, pitch) = self.slot(column, stack, count);
        let mut y = self.floor;
        tower
            .iter()
            .map(|&b| {
                let side = ws
                    .block(b)
                    .map_or(self.unit, |blk| self.block_side(blk, pitch));
                y -= side;
                Rect::new(cx - side / 2.0, y, side, side)
            })
            .collect()
    }

    /// The rectangle of a block held at grip point `grip` (the middle of the
    /// block's top edge).
    pub fn held_rect(&self, block: &Block, grip: Pt) -> Rect {
        let side = self.block_side(block, f32::MAX);
        Rect::new(grip.x - side / 2.0, grip.y, side, side)
    }

    /// The length of the gripper's fingers.
    pub fn finger(&self) -> f32 {
        (self.unit * 0.42).max(4.0)
    }

    /// Every block's rectangle in a still picture of `world`: blocks in
    /// towers stand in their slots, held blocks hang from their arm's home
    /// (for a travelling arm: over the zone it is over).
    pub fn world_rects(&self, world: &World) -> Vec<Rect> {
        let ws = world.workspace();
        let mut rects = vec![Rect::default(); ws.blocks().len()];
        for (z, towers) in world.all_stacks().iter().enumerate() {
            for (s, tower) in towers.iter().enumerate() {
                for (b, r) in tower
                    .iter()
                    .zip(self.tower_rects(ws, z, s, towers.len(), tower))
                {
                    rects[b.index()] = r;
                }
            }
        }
        for arm in ws.arms() {
            for b in world.held_all(arm.id) {
                let spot = if world.held_right(arm.id) == Some(b) {
                    Spot::RightGripper(arm.id)
                } else {
                    Spot::Gripper(arm.id)
                };
                if let Some(r) = self.spot_rect(world, spot, b) {
                    rects[b.index()] = r;
                }
            }
        }
        rects
    }

    /// Where on the wrist at `home` the gripper `spot` of a two-gripper
    /// arm holds `block`: a small block in the left or right gripper hangs
    /// half a gripper left or right of the wrist, any other block under
    /// the middle of the hand.
    fn grip_point(&self, ws: &Workspace, spot: Spot, block: BlockId, home: Pt) -> Pt {
        let two = match spot {
            Spot::Gripper(a) | Spot::RightGripper(a) => ws.two_grippers(a),
            Spot::Zone { .. } => false,
        };
        if !two || !ws.is_small(block) {
            return home;
        }
        let dx = self.gripper_spread();
        match spot {
            Spot::RightGripper(_) => Pt::new(home.x + dx, home.y),
            _ => Pt::new(home.x - dx, home.y),
        }
    }

    /// How far each gripper of a two-gripper wrist sits from its middle.
    pub fn gripper_spread(&self) -> f32 {
        self.unit * 0.55
    }

    /// The rectangle of `spot` in `world` for `block` (used by animation for
    /// the source and target of a move).
    pub fn spot_rect(&self, world: &World, spot: Spot, block: BlockId) -> Option<Rect> {
        let ws = world.workspace();
        match spot {
            Spot::Gripper(arm) | Spot::RightGripper(arm) => {
                let g = self.arms.get(arm.index())?;
                // A travelling arm holds its blocks over the zone it is over.
                let home = match world.over(arm).and_then(|z| self.columns.get(z.index())) {
                    Some(col) => Pt::new(col.centre().x, g.home.y),
                    None => g.home,
                };
                let grip = self.grip_point(ws, spot, block, home);
                Some(self.held_rect(ws.block(block)?, grip))
            }
            Spot::Zone { zone, stack, level } => {
                let towers = world.stacks(zone);
                let tower = towers.get(stack)?;
                self.tower_rects(ws, zone.index(), stack, towers.len(), tower)
                    .get(level)
                    .copied()
            }
        }
    }

    /// The column under the point, if any (for dropping onto a table).
    pub fn column_at(&self, p: Pt) -> Option<usize> {
        self.columns.iter().position(|c| {
            p.x >= c.x && p.x < c.right() && p.y >= c.y && p.y < self.floor + self.unit * 0.5
        })
    }

    /// The home of an arm, or the middle of the scene's top for an unknown
    /// arm.
    pub fn home(&self, arm: ArmId) -> Pt {
        self.arms
            .get(arm.index())
            .map_or(Pt::new(self.area.centre().x, self.rail), |g| g.home)
    }

    /// The joints of an arm whose wrist is at `wrist`: the carriage on the
    /// rail above it, the bottom of the telescopic column, the knuckle of
    /// the two-link wrist, and the wrist itself.
    pub fn arm_joints(&self, arm: &ArmGeometry, wrist: Pt) -> ArmJoints {
        let (sin, cos) = KNUCKLE_ANGLE.sin_cos();
        let column_end = Pt::new(wrist.x, wrist.y - 2.0 * arm.link * cos);
        ArmJoints {
            carriage: Pt::new(wrist.x, arm.base.y),
            column_end,
            knuckle: Pt::new(
                wrist.x + arm.elbow_side * arm.link * sin,
                wrist.y - arm.link * cos,
            ),
            wrist,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use workshop::scenario::Scenario;

    #[test]
    fn window_regions_tile_the_window() {
        let l = Layout::new(1280.0, 800.0);
        assert_eq!(l.toolbar.y, 0.0);
        assert_eq!(l.workspace.y, l.toolbar.bottom());
        assert_eq!(l.goal.y, l.workspace.bottom());
        assert_eq!(l.goal.bottom(), 800.0);
        assert_eq!(l.panel.right(), 1280.0);
        assert_eq!(l.workspace.right(), l.panel.x);
        assert!(l.panel.w >= 260.0);
        // A tiny window still gives positive regions.
        let s = Layout::new(100.0, 50.0);
        assert!(s.workspace.w > 0.0 && s.goal_scene.h > 0.0);
    }

    #[test]
    fn size_factors_span_055_to_1() {
        assert_eq!(size_factor(3, 3), 1.0);
        assert!((size_factor(1, 3) - 0.7).abs() < 1e-6);
        assert_eq!(size_factor(1, 1), 1.0);
        assert_eq!(size_factor(9, 3), 1.0);
    }

    #[test]
    fn towers_stand_on_the_floor_inside_their_zone_and_fit_under_the_arms() {
        let sc = Scenario::default_scenario();
        let l = Layout::new(1280.0, 800.0);
        let cap = world_capacity(&sc.world).max(5.0);
        let geo = SceneGeometry::new(l.workspace, 3, cap, sc.workspace(), true, l.font);
        let rects = geo.world_rects(&sc.world);
        let ws = sc.workspace();
        let a = ws.block_id("block_a").unwrap();
        let b = ws.block_id("block_b").unwrap();
        // block_a stands on block_b, which stands on the floor.
        let (ra, rb) = (rects[a.index()], rects[b.index()]);
        assert!((rb.bottom() - geo.floor).abs() < 1e-3);
        assert!((ra.bottom() - rb.y).abs() < 1e-3);
        assert!(ra.x >= geo.columns[0].x && ra.right() <= geo.columns[0].right());
        // A five-block tower plus a held block fit below the arms' homes.
        let top = geo.floor - 5.0 * geo.unit;
        for arm in &geo.arms {
            assert!(arm.home.y + geo.unit <= top + 1e-3);
        }
    }

    #[test]
    fn crowded_zones_pack_slots_inside_the_column() {
        let sc = Scenario::default_scenario();
        let l = Layout::new(800.0, 600.0);
        let geo = SceneGeometry::new(l.workspace, 3, 3.0, sc.workspace(), true, l.font);
        let col = geo.columns[1];
        let (first, pitch) = geo.slot(1, 0, 12);
        let (last, _) = geo.slot(1, 11, 12);
        assert!(first - pitch / 2.0 >= col.x - 1e-3);
        assert!(last + pitch / 2.0 <= col.right() + 1e-3);
        let blk = &sc.workspace().blocks()[0];
        assert!(geo.block_side(blk, pitch) < pitch);
    }

    #[test]
    fn arm_joints_hang_below_the_rail_with_links_of_their_length() {
        let sc = Scenario::default_scenario();
        let l = Layout::new(1280.0, 800.0);
        let geo = SceneGeometry::new(l.workspace, 3, 5.0, sc.workspace(), true, l.font);
        let arm = geo.arms[0];
        for target in [
            arm.home,
            Pt::new(geo.columns[2].centre().x, geo.floor - 10.0),
        ] {
            let j = geo.arm_joints(&arm, target);
            assert_eq!(j.carriage, Pt::new(target.x, geo.rail));
            assert!(j.column_end.y > j.carriage.y, "the column hangs down");
            assert!((j.column_end.dist(j.knuckle) - arm.link).abs() < 1e-3);
            assert!((j.knuckle.dist(j.wrist) - arm.link).abs() < 1e-3);
            assert_eq!(j.wrist, target);
        }
    }
}
