//! Pure interpolation between the world before and after one time step.
//!
//! The simulation has already applied the step when an [`Animation`]
//! starts: the model never waits for the picture. An animation only holds
//! the two worlds and the step's [`Event`]s and answers "what does the
//! scene look like at fraction `t`" ([`Animation::pose`]). Dropping it at
//! any moment (pause-and-step, reset, a new scenario) leaves nothing to undo.
//!
//! Each event is played as a gripper motion in five phases (fractions of
//! the step, [`PHASES`]): travel from home to above the block or target,
//! descend, close or open the gripper, rise, return home. A grasp
//! (pick-up, unstack) takes the block with it after the gripper closed; a
//! release (put-down, stack) carries it from the start and lets go when
//! the gripper opens. The events of one time step use different arms in
//! different zones, so they play at the same time without meeting. Blocks
//! that do not move but whose slot shifts (a tower removed or added beside
//! them) slide smoothly from their old slot to their new one.
//!
//! What the panel and the badges say follows the picture, not the model:
//! [`Animation::shown_world`] is the world with exactly the events applied
//! whose change the picture already shows ([`moment`]: a grasp when the
//! jaws have closed, a release when the gripper starts to open).

use workshop::world::{ActionKind, ArmId, BlockId, Gripper, Hand};
use workshop::world::{Event, World};

use super::geom::{smoothstep, Pt, Rect};
use super::layout::SceneGeometry;

/// The ends of the phases, as fractions of a step: travel, descend, grip,
/// rise, return.
pub const PHASES: [f32; 5] = [0.28, 0.46, 0.58, 0.76, 1.0];

/// The fraction of a step from which the picture shows an event's change:
/// a grasp (pick-up, unstack) holds the block once the jaws have closed
/// (the end of the grip phase); a release (put-down, stack) lets go when
/// the jaws start to open (the end of the descent). [`Animation::pose`]
/// switches [`ArmPose::holding`] at the same fractions.
pub fn moment(kind: ActionKind) -> f32 {
    if kind.grasps() {
        PHASES[2]
    } else {
        PHASES[1]
    }
}

/// Where an arm's gripper is and how far its jaws are apart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmPose {
    /// The grip point: the middle of the top edge of a held block.
    pub grip: Pt,
    /// Half the distance between the fingers.
    pub jaw: f32,
    /// The block between the fingers, if they are closed around one.
    pub holding: Option<BlockId>,
    /// For a two-gripper arm, the half-openings of its left and right
    /// grippers, which sit [`SceneGeometry::gripper_spread`] either side of
    /// `grip`; `None` for a one-gripper arm, whose fingers are `jaw` apart.
    pub jaws: Option<[f32; 2]>,
}

/// Everything that moves in a scene, at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenePose {
    /// `blocks[b]`: where block `b` is drawn.
    pub blocks: Vec<Rect>,
    /// `arms[a]`: the gripper of arm `a`.
    pub arms: Vec<ArmPose>,
    /// The blocks that are moving, drawn last so that they pass in front.
    pub moving: Vec<BlockId>,
}

/// The jaw of an open gripper.
pub fn open_jaw(geo: &SceneGeometry) -> f32 {
    geo.unit * 0.64
}

/// The jaw of an open gripper of a two-gripper wrist.
pub fn open_small_jaw(geo: &SceneGeometry) -> f32 {
    geo.gripper_spread() * 0.8
}

/// The jaw of a gripper of a two-gripper wrist closed on a block that
/// needs both: each gripper clamps the block's top.
pub fn clamp_jaw(geo: &SceneGeometry) -> f32 {
    geo.gripper_spread() * 0.4
}

/// The jaws of a two-gripper arm at rest in `world`, each open or closed
/// around its block (`blocks` are the blocks' rectangles).
fn still_jaws(world: &World, geo: &SceneGeometry, arm: ArmId, blocks: &[Rect]) -> Option<[f32; 2]> {
    let [left, right] = world.grippers(arm)?;
    let ws = world.workspace();
    let jaw = |b: Option<BlockId>| match b {
        None => open_small_jaw(geo),
        Some(b) if ws.is_small(b) => blocks[b.index()].w / 2.0,
        Some(_) => clamp_jaw(geo),
    };
    Some([jaw(left), jaw(right)])
}

/// How far the block a two-gripper arm's event moves sits from the
/// middle of its wrist: left or right by the spread for a small block, 0
/// for one that needs both grippers and for one-gripper arms.
fn grip_offset(world_before: &World, ev: &Event, geo: &SceneGeometry) -> f32 {
    match world_before.hand_for(&ev.op) {
        Hand::One(Gripper::Left) => -geo.gripper_spread(),
        Hand::One(Gripper::Right) => geo.gripper_spread(),
        Hand::Both | Hand::Only => 0.0,
    }
}

/// The still picture of `world`: arms at home, open when free and closed
/// around their block when holding.
pub fn still(world: &World, geo: &SceneGeometry) -> ScenePose {
    let blocks = geo.world_rects(world);
    let arms = world
        .workspace()
        .arms()
        .iter()
        .map(|arm| {
            let holding = world.held(arm.id);
            ArmPose {
                grip: home_in(world, geo, arm.id),
                jaw: holding.map_or(open_jaw(geo), |b| blocks[b.index()].w / 2.0),
                holding,
                jaws: still_jaws(world, geo, arm.id, &blocks),
            }
        })
        .collect();
    ScenePose {
        blocks,
        arms,
        moving: Vec::new(),
    }
}

/// One time step being played.
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    pub before: World,
    pub after: World,
    pub events: Vec<Event>,
    /// Progress through the step, 0 to 1.
    pub t: f32,
}

impl Animation {
    pub fn new(before: World, after: World, events: Vec<Event>) -> Animation {
        Animation {
            before,
            after,
            events,
            t: 0.0,
        }
    }

    pub fn is_done(&self) -> bool {
        self.t >= 1.0
    }

    /// Advances by `dt` of a step (a step lasts 1).
    pub fn advance(&mut self, dt: f32) {
        self.t = (self.t + dt.max(0.0)).min(1.0);
    }

    /// The world as the picture shows it now: `before` with the events
    /// whose [`moment`] has come applied, `after` once the step is over.
    /// The events of one time step use different arms in different zones,
    /// so any subset of them applies in plan order.
    pub fn shown_world(&self) -> World {
        if self.is_done() {
            return self.after.clone();
        }
        let mut w = self.before.clone();
        for ev in self.events.iter().filter(|ev| self.t >= moment(ev.kind())) {
            if w.apply(&ev.op).is_err() {
                // Not a time step of a schedule; show the model's state.
                return self.after.clone();
            }
        }
        w
    }

    /// The scene at the current progress.
    pub fn pose(&self, geo: &SceneGeometry) -> ScenePose {
        let start = still(&self.before, geo);
        let end = still(&self.after, geo);
        let s = smoothstep(self.t);
        let mut pose = ScenePose {
            blocks: start
                .blocks
                .iter()
                .zip(&end.blocks)
                .map(|(a, b)| a.lerp(b, s))
                .collect(),
            arms: if self.t >= 1.0 {
                end.arms.clone()
            } else {
                start.arms.clone()
            },
            moving: Vec::new(),
        };
        self.move_aside(geo, &mut pose);
        for ev in &self.events {
            match ev.block() {
                Some(block) => self.block_event(geo, ev, block, &mut pose),
                None => self.travel_event(geo, ev, &mut pose),
            }
        }
        pose
    }

    /// A travelling arm's move: over the whole step it slides along the
    /// rail from the column it was over to the next one, at the pace every
    /// arm of the step keeps. What it holds needs nothing more: its still
    /// pictures before and after hang the blocks under the arm's column,
    /// and blocks are interpolated at the same pace.
    fn travel_event(&self, geo: &SceneGeometry, ev: &Event, pose: &mut ScenePose) {
        let arm = ev.arm();
        let (from, to) = (
            home_in(&self.before, geo, arm),
            home_in(&self.after, geo, arm),
        );
        if let Some(p) = pose.arms.get_mut(arm.index()) {
            p.grip = from.lerp(to, smoothstep(self.t));
        }
    }

    /// A block action: the five phases of the module documentation.
    fn block_event(&self, geo: &SceneGeometry, ev: &Event, block: BlockId, pose: &mut ScenePose) {
        let ws = self.before.workspace();
        let arm = ev.arm();
        let Some(blk) = ws.block(block) else {
            return;
        };
        // A two-gripper arm moves the gripper in use over the block; a
        // travelling arm works from the column it is over.
        let off = grip_offset(&self.before, ev, geo);
        let home = home_in(&self.before, geo, arm);
        let home = Pt::new(home.x + off, home.y);
        let grasp = ev.kind().grasps();
        // The block's rectangle at the spot it leaves (grasp) or reaches
        // (release), in the world where that spot exists.
        let spot = if grasp {
            geo.spot_rect(&self.before, ev.from, block)
        } else {
            geo.spot_rect(&self.after, ev.to, block)
        };
        let Some(spot) = spot else { return };
        let target = spot.top_centre();
        let path = Path {
            home,
            above: Pt::new(target.x, home.y),
            target,
            open: open_jaw(geo),
            closed: spot.w / 2.0,
        };
        let (grip, jaw, closed_on, rect) = path.at(self.t, grasp, spot, |g| geo.held_rect(blk, g));
        let holding = closed_on.then_some(block);
        if let Some(a) = pose.arms.get_mut(arm.index()) {
            let mut jaws = a.jaws;
            if let Some(j) = jaws.as_mut() {
                match self.before.hand_for(&ev.op) {
                    Hand::One(Gripper::Left) => j[0] = jaw,
                    Hand::One(Gripper::Right) => j[1] = jaw,
                    _ => {
                        // Both grippers close on the block's top.
                        let k = (jaw - path.open).abs() / (path.closed - path.open).abs().max(1e-3);
                        let c = open_small_jaw(geo)
                            + (clamp_jaw(geo) - open_small_jaw(geo)) * k.min(1.0);
                        *j = [c, c];
                    }
                }
            }
            *a = ArmPose {
                grip: Pt::new(grip.x - off, grip.y),
                jaw,
                holding,
                jaws,
            };
        }
        if let Some(r) = pose.blocks.get_mut(block.index()) {
            *r = rect;
        }
        pose.moving.push(block);
    }
}

/// The gripper's path for one block action: from home to above the spot,
/// down to it, and back, with the jaws' openings.
struct Path {
    home: Pt,
    above: Pt,
    target: Pt,
    open: f32,
    closed: f32,
}

impl Path {
    /// At fraction `t` of the step: the grip point, the jaw, whether the
    /// jaws are closed on the block, and the block's rectangle (`spot` on
    /// the table, `held(grip)` in the gripper).
    fn at(
        &self,
        t: f32,
        grasp: bool,
        spot: Rect,
        held: impl Fn(Pt) -> Rect,
    ) -> (Pt, f32, bool, Rect) {
        let phase = |i: usize| {
            let lo = if i == 0 { 0.0 } else { PHASES[i - 1] };
            smoothstep((t - lo) / (PHASES[i] - lo))
        };
        let (open, closed) = (self.open, self.closed);
        // Before the grip a grasp's gripper is open and a release's closed on
        // the block; after it the other way round.
        let carry = |g: Pt, carrying: bool| {
            if carrying {
                (g, closed, true, held(g))
            } else {
                (g, open, false, spot)
            }
        };
        if t < PHASES[0] {
            carry(self.home.lerp(self.above, phase(0)), !grasp)
        } else if t < PHASES[1] {
            carry(self.above.lerp(self.target, phase(1)), !grasp)
        } else if t < PHASES[2] {
            let p = phase(2);
            if grasp {
                (self.target, open + (closed - open) * p, false, spot)
            } else {
                let r = held(self.target).lerp(&spot, p);
                (self.target, closed + (open - closed) * p, false, r)
            }
        } else if t < PHASES[3] {
            carry(self.target.lerp(self.above, phase(3)), grasp)
        } else {
            carry(self.above.lerp(self.home, phase(4)), grasp)
        }
    }
}

/// Where `arm` rests in `world`: over the column of the zone it is over
/// when it travels, otherwise its home ([`SceneGeometry::home`]).
pub fn home_in(world: &World, geo: &SceneGeometry, arm: ArmId) -> Pt {
    let home = geo.home(arm);
    match world.over(arm).and_then(|z| geo.columns.get(z.index())) {
        Some(col) => Pt::new(col.centre().x, home.y),
        None => home,
    }
}

impl Animation {
    /// Idle arms on a shared rail that stand in the way of this step's
    /// working arms slide aside along the rail during the travel phase and
    /// come back during the return phase, in step with the working arms
    /// (see [`workshop::world::rail`]: every arm then moves between two
    /// ordered positions at the same pace, so no two arms of a rail ever
    /// cross or meet over one zone).
    fn move_aside(&self, geo: &SceneGeometry, pose: &mut ScenePose) {
        let ws = self.before.workspace();
        // A travelling rail's arms move only by their own moves.
        for rail in ws
            .rails()
            .iter()
            .enumerate()
            .filter(|(r, _)| !ws.rail_travels(*r))
            .map(|(_, rail)| rail)
        {
            let mut fixed = vec![None; rail.arms.len()];
            for ev in &self.events {
                if let Some(k) = rail.arms.iter().position(|&a| a == ev.arm()) {
                    fixed[k] = Some(ev.op.zone().index());
                }
            }
            let start: Vec<usize> = rail.start.iter().map(|z| z.index()).collect();
            let Some(placed) = workshop::world::rail::place(&fixed, &start, ws.zones().len())
            else {
                continue;
            };
            for (k, &arm) in rail.arms.iter().enumerate() {
                if fixed[k].is_some() || placed[k] == start[k] {
                    continue;
                }
                let (Some(g), Some(col), Some(p)) = (
                    geo.arms.get(arm.index()),
                    geo.columns.get(placed[k]),
                    pose.arms.get_mut(arm.index()),
                ) else {
                    continue;
                };
                let aside = Pt::new(col.centre().x, g.home.y);
                let t = self.t;
                let grip = if t < PHASES[0] {
                    g.home.lerp(aside, smoothstep(t / PHASES[0]))
                } else if t < PHASES[3] {
                    aside
                } else {
                    aside.lerp(g.home, smoothstep((t - PHASES[3]) / (1.0 - PHASES[3])))
                };
                let dx = grip.x - p.grip.x;
                p.grip = grip;
                if let Some(b) = p.holding {
                    if let Some(r) = pose.blocks.get_mut(b.index()) {
                        r.x += dx;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gui::layout::Layout;
    use workshop::scenario::Scenario;
    use workshop::world::Operation;

    fn setup() -> (Scenario, SceneGeometry) {
        let sc = Scenario::default_scenario();
        let l = Layout::new(1280.0, 800.0);
        let geo = SceneGeometry::new(l.workspace, 3, 6.0, sc.workspace(), true, l.font);
        (sc, geo)
    }

    fn unstack_a(sc: &Scenario) -> (World, World, Event) {
        let ws = sc.workspace();
        let op = Operation::Unstack {
            arm: ws.arm_id("arm1").unwrap(),
            top: ws.block_id("block_a").unwrap(),
            bottom: ws.block_id("block_b").unwrap(),
            zone: ws.zone_id("table1").unwrap(),
        };
        let before = sc.world.clone();
        let mut after = before.clone();
        let ev = after.apply(&op).unwrap();
        (before, after, ev)
    }

    #[test]
    fn the_ends_of_a_step_are_the_still_pictures() {
        let (sc, geo) = setup();
        let (before, after, ev) = unstack_a(&sc);
        let mut anim = Animation::new(before.clone(), after.clone(), vec![ev]);
        assert_eq!(anim.pose(&geo).blocks, still(&before, &geo).blocks);
        assert_eq!(anim.pose(&geo).arms, still(&before, &geo).arms);
        anim.advance(5.0);
        assert!(anim.is_done());
        let end = anim.pose(&geo);
        assert_eq!(end.blocks, still(&after, &geo).blocks);
        assert_eq!(end.arms, still(&after, &geo).arms);
    }

    #[test]
    fn a_grasp_descends_closes_then_lifts_the_block() {
        let (sc, geo) = setup();
        let (before, after, ev) = unstack_a(&sc);
        let a = sc.workspace().block_id("block_a").unwrap().index();
        let start_rect = still(&before, &geo).blocks[a];
        let mut anim = Animation::new(before, after, vec![ev]);
        // End of the descent: the gripper is on the block's top, still open,
        // and the block has not moved.
        anim.t = PHASES[1] + 1e-4;
        let p = anim.pose(&geo);
        assert!(p.arms[0].grip.dist(start_rect.top_centre()) < 0.5);
        assert!(p.arms[0].jaw > start_rect.w / 2.0);
        assert_eq!(p.blocks[a], start_rect);
        assert_eq!(p.arms[0].holding, None);
        // Halfway up: closed on the block, which rose with the gripper.
        anim.t = (PHASES[2] + PHASES[3]) / 2.0;
        let p = anim.pose(&geo);
        assert_eq!(p.arms[0].holding, Some(BlockId(a as u32)));
        assert!((p.arms[0].jaw - start_rect.w / 2.0).abs() < 1e-3);
        assert!(p.blocks[a].y < start_rect.y - 1.0);
        assert!((p.blocks[a].y - p.arms[0].grip.y).abs() < 1e-3);
        assert_eq!(p.moving, vec![BlockId(a as u32)]);
        // The idle arm stays at home.
        assert_eq!(p.arms[1].grip, geo.home(workshop::world::ArmId(1)));
    }

    #[test]
    fn a_release_lowers_then_lets_go_at_the_target() {
        let (sc, geo) = setup();
        let (_, held_world, _) = unstack_a(&sc);
        let ws = sc.workspace();
        let op = Operation::PutDown {
            arm: ws.arm_id("arm1").unwrap(),
            block: ws.block_id("block_a").unwrap(),
            zone: ws.zone_id("table3").unwrap(),
        };
        let mut after = held_world.clone();
        let ev = after.apply(&op).unwrap();
        let a = ws.block_id("block_a").unwrap().index();
        let end_rect = still(&after, &geo).blocks[a];
        let mut anim = Animation::new(held_world, after, vec![ev]);
        anim.t = PHASES[0] + 0.01;
        let p = anim.pose(&geo);
        assert_eq!(p.arms[0].holding, Some(BlockId(a as u32)));
        assert!((p.arms[0].grip.x - end_rect.top_centre().x).abs() < 1e-3);
        anim.t = PHASES[2] + 0.01;
        let p = anim.pose(&geo);
        assert_eq!(p.arms[0].holding, None);
        assert_eq!(p.blocks[a], end_rect);
    }

    /// Random generated scenarios with every arm on one rail, random valid
    /// plans, their greedy schedule played frame by frame: at every sampled
    /// moment the rail's arms are strictly in order, and while they work
    /// (between travel and return) and at the ends of each step they are
    /// over different zones.
    #[test]
    fn a_travelling_arm_slides_to_the_next_column_with_its_block() {
        let sc = Scenario::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenarios/travel-nearer-arm.toml"
        ))
        .unwrap();
        let ws = sc.workspace();
        let l = Layout::new(1280.0, 800.0);
        let geo = SceneGeometry::new(l.workspace, ws.zones().len(), 6.0, ws, true, l.font);
        let (arm, b) = (ws.arm_id("arm2").unwrap(), ws.block_id("block_a").unwrap());
        let mut w = sc.world.clone();
        let (t5, t4) = (ws.zone_id("table5").unwrap(), ws.zone_id("table4").unwrap());
        w.apply(&Operation::Move {
            arm,
            from: t5,
            to: t4,
        })
        .unwrap();
        w.apply(&Operation::PickUp {
            arm,
            block: b,
            zone: t4,
        })
        .unwrap();
        let before = w.clone();
        let ev = w
            .apply(&Operation::Move {
                arm,
                from: t4,
                to: t5,
            })
            .unwrap();
        let mut anim = Animation::new(before, w, vec![ev]);
        let (x4, x5) = (geo.columns[3].centre().x, geo.columns[4].centre().x);
        let mut last = f32::MIN;
        for f in 0..=20 {
            anim.t = f as f32 / 20.0;
            let p = anim.pose(&geo);
            let g = p.arms[arm.index()].grip;
            assert!(
                g.x >= last - 1e-3 && g.x >= x4 - 1e-3 && g.x <= x5 + 1e-3,
                "{g:?}"
            );
            last = g.x;
            // The held block rides under the gripper.
            let r = p.blocks[b.index()];
            assert!((r.centre().x - g.x).abs() < 1.0, "{r:?} {g:?}");
        }
        assert!((last - x5).abs() < 1e-3);
        assert!((still(&anim.before, &geo).arms[arm.index()].grip.x - x4).abs() < 1e-3);
    }

    #[test]
    fn arms_on_one_rail_are_never_drawn_crossed() {
        use rand::seq::SliceRandom;
        use rand::{Rng, SeedableRng};
        use workshop::execution::schedule::Schedule;
        use workshop::scenario::generate::{generate, GenParams};
        let l = Layout::new(1280.0, 800.0);
        let mut rng = rand::rngs::StdRng::seed_from_u64(16);
        let mut moments = 0;
        // Without travel idle arms move aside; with travel every arm moves
        // by its own moves, one zone per time step.
        for (case, travel) in (0..60).flat_map(|c| [(c, false), (c, true)]) {
            let arms = rng.gen_range(2..4);
            let p = GenParams {
                blocks: rng.gen_range(1..8),
                arms,
                zones: arms + rng.gen_range(0..3),
                seed: case,
            };
            let mut text = String::new();
            for (n, line) in generate(&p).unwrap().to_toml().lines().enumerate() {
                if !line.starts_with("reach = ") {
                    text.push_str(line);
                    text.push('\n');
                }
                if n == 0 && travel {
                    text.push_str("travel = true\n");
                }
                if line == "[[arms]]" {
                    text.push_str("rail = \"main\"\n");
                }
            }
            let sc = Scenario::from_toml(&text).unwrap();
            let ws = sc.workspace();
            let geo = SceneGeometry::new(l.workspace, ws.zones().len(), 6.0, ws, true, l.font);
            let mut w = sc.world.clone();
            let mut ops = Vec::new();
            for _ in 0..12 {
                let Some(&op) = w.applicable().choose(&mut rng) else {
                    break;
                };
                w.apply(&op).unwrap();
                ops.push(op);
            }
            let (ops, _, schedule) = Schedule::best_of(ws, &ops);
            let column = |x: f32| geo.columns.iter().position(|c| c.x <= x && x < c.right());
            let mut world = sc.world.clone();
            for step in &schedule.time_steps {
                let before = world.clone();
                let events: Vec<Event> = step
                    .iter()
                    .map(|&i| world.apply(&ops[i]).unwrap())
                    .collect();
                let mut anim = Animation::new(before, world.clone(), events);
                for f in 0..=40 {
                    anim.t = f as f32 / 40.0;
                    let pose = anim.pose(&geo);
                    let xs: Vec<f32> = ws.rails()[0]
                        .arms
                        .iter()
                        .map(|a| pose.arms[a.index()].grip.x)
                        .collect();
                    assert!(
                        xs.windows(2).all(|p| p[0] < p[1]),
                        "case {case} (travel {travel}): crossed at {}: {xs:?}",
                        anim.t
                    );
                    let still = anim.t <= 0.0 || anim.t >= 1.0;
                    if still || (!travel && PHASES[0] <= anim.t && anim.t < PHASES[3]) {
                        let cols: Vec<Option<usize>> = xs.iter().map(|&x| column(x)).collect();
                        assert!(
                            cols.windows(2).all(|p| p[0].is_some() && p[0] < p[1]),
                            "case {case}: one zone at {}: {cols:?}",
                            anim.t
                        );
                    }
                    moments += 1;
                }
            }
        }
        assert!(moments > 1000, "{moments}");
    }
}
