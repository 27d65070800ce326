//! The workspace: wall, rail, tables with labels and reach strips, towers,
//! arms with their badges; [`draw_block`] is shared with the goal view.

use super::*;

/// Draws one block in `r`.
pub(super) fn draw_block(fonts: &Fonts, block: &Block, r: Rect, alpha: f32, goal_ok: Option<bool>) {
    let base = Rgba::from_model(block.colour).with_alpha(alpha);
    let edge = base.shade(-0.45);
    match block.shape {
        Shape::Cube => draw_cube(r, base, edge),
        Shape::Cylinder => draw_cylinder(r, base, edge),
    }
    draw_block_label(fonts, block, r, base, alpha);
    if block.fragile {
        draw_fragile_mark(r, alpha);
    }
    if goal_ok == Some(true) {
        draw_goal_tick(r);
    }
}

/// A cube in `r`: its face in `base`, a lit top bevel, a shaded right
/// one, and an `edge` outline.
fn draw_cube(r: Rect, base: Rgba, edge: Rgba) {
    fill(r, base);
    let bevel = (r.h * 0.14).max(2.0);
    fill(Rect::new(r.x, r.y, r.w, bevel), base.shade(0.35));
    fill(
        Rect::new(r.right() - bevel, r.y + bevel, bevel, r.h - bevel),
        base.shade(-0.18),
    );
    outline(r, 1.5, edge);
}

/// A cylinder standing in `r`, seen slightly from above, in `base` with
/// `edge` lines.
fn draw_cylinder(r: Rect, base: Rgba, edge: Rgba) {
    let ry = (r.h * 0.14).max(2.0);
    let body = Rect::new(r.x, r.y + ry, r.w, r.h - 2.0 * ry);
    // Bottom cap, body with a highlight band, top cap.
    draw_ellipse(r.centre().x, r.bottom() - ry, r.w / 2.0, ry, 0.0, c(edge));
    draw_ellipse(
        r.centre().x,
        r.bottom() - ry - 1.0,
        r.w / 2.0 - 0.5,
        ry,
        0.0,
        c(base.shade(-0.12)),
    );
    fill(body, base.shade(-0.12));
    fill(Rect::new(r.x + r.w * 0.12, body.y, r.w * 0.5, body.h), base);
    fill(
        Rect::new(r.x + r.w * 0.24, body.y, r.w * 0.14, body.h),
        base.shade(0.3),
    );
    draw_line(r.x, body.y, r.x, body.bottom(), 1.5, c(edge));
    draw_line(r.right(), body.y, r.right(), body.bottom(), 1.5, c(edge));
    draw_ellipse(r.centre().x, body.y, r.w / 2.0, ry, 0.0, c(edge));
    draw_ellipse(
        r.centre().x,
        body.y,
        r.w / 2.0 - 1.2,
        ry - 1.0,
        0.0,
        c(base.shade(0.3)),
    );
}

/// The block's short name centred on it, dark on a light `base` and white
/// on a dark one.
fn draw_block_label(fonts: &Fonts, block: &Block, r: Rect, base: Rgba, alpha: f32) {
    let label = block_label(&block.name);
    let size = (r.h * 0.42).clamp(7.0, 30.0);
    let ink = if base.luminance() > 0.6 {
        INK.with_alpha(alpha)
    } else {
        Rgba::new(1.0, 1.0, 1.0, alpha)
    };
    fonts.centred(
        &label,
        Rect::new(r.x, r.y + r.h * 0.06, r.w, r.h),
        size,
        ink,
        true,
    );
}

/// A fragile block's warning triangle in the top-left corner of `r`.
fn draw_fragile_mark(r: Rect, alpha: f32) {
    let s = (r.w * 0.3).clamp(6.0, 16.0);
    let (x, y) = (r.x + 2.0, r.y + 2.0);
    draw_triangle(
        Vec2::new(x + s / 2.0, y),
        Vec2::new(x, y + s),
        Vec2::new(x + s, y + s),
        c(Rgba::rgb8(255, 214, 0).with_alpha(alpha)),
    );
    draw_line(
        x + s / 2.0,
        y + s * 0.3,
        x + s / 2.0,
        y + s * 0.7,
        (s * 0.14).max(1.0),
        c(INK),
    );
    draw_circle(x + s / 2.0, y + s * 0.85, (s * 0.07).max(0.8), c(INK));
}

/// The tick in the top-right corner of `r` of a block where the goal
/// wants it.
fn draw_goal_tick(r: Rect) {
    let rad = (r.w * 0.17).clamp(4.0, 10.0);
    let (cx, cy) = (r.right() - rad * 0.6, r.y + rad * 0.6);
    draw_circle(cx, cy, rad, c(OK));
    line(
        Pt::new(cx - rad * 0.5, cy),
        Pt::new(cx - rad * 0.1, cy + rad * 0.45),
        (rad * 0.3).max(1.2),
        Rgba::new(1.0, 1.0, 1.0, 1.0),
    );
    line(
        Pt::new(cx - rad * 0.15, cy + rad * 0.45),
        Pt::new(cx + rad * 0.55, cy - rad * 0.4),
        (rad * 0.3).max(1.2),
        Rgba::new(1.0, 1.0, 1.0, 1.0),
    );
}

/// Whether block `b` is carried by an arm or in flight in `pose`.
pub(super) fn carried(app: &App, pose: &ScenePose, b: BlockId) -> bool {
    pose.moving.contains(&b) || app.world.holder(b).is_some()
}

/// For every block, whether it is drawn where it rests in the current
/// world; the others are drawn every frame, the resting ones are cached.
pub(super) fn live_blocks(app: &App, ui: &Ui, pose: &ScenePose) -> Vec<bool> {
    let rest = app.animation().map(|_| still(&app.world, &ui.scene));
    app.world
        .workspace()
        .blocks()
        .iter()
        .map(|b| {
            let i = b.id.index();
            carried(app, pose, b.id)
                || rest
                    .as_ref()
                    .is_some_and(|r| r.blocks.get(i) != pose.blocks.get(i))
        })
        .collect()
}

/// What stands still in the workspace: floor, tables with their names and
/// reach chips, the rail, and the blocks that are not moving.
pub(super) fn draw_workspace_still(
    fonts: &Fonts,
    app: &App,
    geo: &SceneGeometry,
    pose: &ScenePose,
    live: &[bool],
) {
    let ws = app.world.workspace();
    // The wall is the frame's clear colour (`WALL`): no fill, which the
    // software renderer would pay for per pixel.
    draw_floor(geo);
    for zi in 0..ws.zones().len() {
        let label_y = draw_table(fonts, app, geo, zi);
        draw_reach_chips(fonts, app, geo, zi, label_y);
    }
    draw_rail(geo);
    for b in ws.blocks() {
        if !live.get(b.id.index()).copied().unwrap_or(true) {
            draw_block(fonts, b, pose.blocks[b.id.index()], 1.0, None);
        }
    }
}

/// The floor, from the tables' level to the bottom of the workspace.
fn draw_floor(geo: &SceneGeometry) {
    fill(
        Rect::new(
            geo.area.x,
            geo.floor,
            geo.area.w,
            geo.area.bottom() - geo.floor,
        ),
        WALL.shade(-0.05),
    );
}

/// Table `zi` with its legs, its name under it and, for a slotted zone,
/// its slots; returns the baseline of the name.
fn draw_table(fonts: &Fonts, app: &App, geo: &SceneGeometry, zi: usize) -> f32 {
    let zone = &app.world.workspace().zones()[zi];
    let font = geo.font;
    let t = geo.tables[zi];
    let leg = (t.w * 0.035).clamp(3.0, 8.0);
    let leg_h = font * 0.5;
    for lx in [t.x + t.w * 0.06, t.right() - t.w * 0.06 - leg] {
        fill(Rect::new(lx, t.bottom(), leg, leg_h), WOOD.shade(-0.3));
    }
    rounded(t, 2.0, WOOD);
    fill(
        Rect::new(t.x, t.y, t.w, (t.h * 0.35).max(1.0)),
        WOOD.shade(0.25),
    );
    let label_y = t.bottom() + leg_h + font * 0.95;
    let name_w = fonts.width(&zone.name, font, true);
    fonts.text(
        &zone.name,
        t.centre().x - name_w / 2.0,
        label_y,
        font,
        INK,
        true,
    );
    if let Some(slots) = zone.slots {
        draw_slots(
            t,
            label_y,
            name_w,
            font,
            slots,
            app.world.stacks(zone.id).len(),
        );
    }
    label_y
}

/// Under the name of table `zi` (baseline `label_y`), a chip in its
/// colour for every arm that reaches the table.
fn draw_reach_chips(fonts: &Fonts, app: &App, geo: &SceneGeometry, zi: usize, label_y: f32) {
    let ws = app.world.workspace();
    let (zone, t, font) = (&ws.zones()[zi], geo.tables[zi], geo.font);
    let chip = font * 0.72;
    let reaching: Vec<(usize, &str)> = ws
        .arms()
        .iter()
        .enumerate()
        .filter(|(_, a)| a.can_reach(zone.id))
        .map(|(i, a)| (i, a.name.as_str()))
        .collect();
    let widths: Vec<f32> = reaching
        .iter()
        .map(|(_, n)| fonts.width(n, chip, true) + chip * 1.1)
        .collect();
    let total: f32 = widths.iter().sum::<f32>() + chip * 0.4 * (widths.len().max(1) - 1) as f32;
    let mut x = t.centre().x - total / 2.0;
    let y = label_y + font * 0.45;
    for ((i, name), w) in reaching.iter().zip(&widths) {
        let r = Rect::new(x, y, *w, chip * 1.45);
        rounded(r, r.h / 2.0, arm_colour(*i));
        fonts.centred(name, r, chip, Rgba::new(1.0, 1.0, 1.0, 1.0), true);
        x += w + chip * 0.4;
    }
}

/// The rail, with each arm's travel marked in its colour.
fn draw_rail(geo: &SceneGeometry) {
    fill(
        Rect::new(geo.area.x + 6.0, geo.rail - 4.0, geo.area.w - 12.0, 7.0),
        STEEL.shade(-0.35),
    );
    for (i, g) in geo.arms.iter().enumerate() {
        let (lo, hi) = g.reach_span;
        let off = i as f32 * 2.0;
        fill(
            Rect::new(lo + 2.0, geo.rail + 3.0 + off, hi - lo - 4.0, 2.0),
            arm_colour(i),
        );
    }
}

/// A slotted zone's slots as a row of boxes after its name, one per slot:
/// filled for a slot a tower stands in, hollow for a free one.
fn draw_slots(table: Rect, label_y: f32, name_w: f32, font: f32, slots: u32, towers: usize) {
    let side = font * 0.7;
    let gap = side * 0.3;
    let x0 = table.centre().x + name_w / 2.0 + font * 0.45;
    let y = label_y - font * 0.72;
    for k in 0..slots as usize {
        let r = Rect::new(x0 + k as f32 * (side + gap), y, side, side);
        if k < towers {
            fill(r, WOOD.shade(-0.3));
        }
        outline(r, 2.0, WOOD.shade(-0.5));
    }
}

/// What moves in the workspace: the arms, the blocks they carry or that
/// are in flight, the fingers in front of them, and the arms' badges.
pub(super) fn draw_workspace_live(
    fonts: &Fonts,
    app: &App,
    geo: &SceneGeometry,
    pose: &ScenePose,
    live: &[bool],
) {
    let ws = app.world.workspace();
    let moving = |b: BlockId| carried(app, pose, b);
    // Blocks that slide on a table (their stack is re-centred) stay
    // behind the arms; carried ones pass in front.
    for b in ws.blocks() {
        if live.get(b.id.index()).copied().unwrap_or(true) && !moving(b.id) {
            draw_block(fonts, b, pose.blocks[b.id.index()], 1.0, None);
        }
    }
    fonts.flush();
    for (i, g) in geo.arms.iter().enumerate() {
        if let Some(p) = pose.arms.get(i) {
            draw_arm(geo, i, g, p);
        }
    }
    for b in ws.blocks() {
        if moving(b.id) {
            draw_block(fonts, b, pose.blocks[b.id.index()], 1.0, None);
        }
    }
    // Fingers in front of held blocks.
    for p in &pose.arms {
        draw_fingers(geo, p);
    }
    let shown = app.shown_world();
    for i in 0..geo.arms.len() {
        draw_badge(fonts, &shown, geo, i);
    }
}

pub(super) fn wrist_of(geo: &SceneGeometry, p: &ArmPose) -> Pt {
    Pt::new(p.grip.x, p.grip.y - geo.finger() * 0.55)
}

pub(super) fn draw_arm(
    geo: &SceneGeometry,
    i: usize,
    g: &crate::gui::layout::ArmGeometry,
    p: &ArmPose,
) {
    let accent = arm_colour(i);
    let j = geo.arm_joints(g, wrist_of(geo, p));
    let thick = (geo.unit * 0.2).clamp(4.0, 14.0);
    // The telescopic column: a sleeve of fixed length under the carriage,
    // the rod sliding out of it.
    let sleeve_end = Pt::new(
        j.carriage.x,
        (j.carriage.y + (g.home.y - g.base.y) * 0.55).min(j.column_end.y),
    );
    line(
        j.carriage,
        j.column_end,
        thick * 0.55 + 2.0,
        STEEL.shade(-0.5),
    );
    line(j.carriage, j.column_end, thick * 0.55, STEEL.shade(0.35));
    line(j.carriage, sleeve_end, thick + 3.0, STEEL.shade(-0.5));
    line(j.carriage, sleeve_end, thick, STEEL.shade(0.1));
    // The carriage on the rail.
    rounded(
        Rect::centred(j.carriage, thick * 3.4, thick * 1.6),
        3.0,
        accent.shade(-0.1),
    );
    // The two-link wrist.
    for (a, b) in [(j.column_end, j.knuckle), (j.knuckle, j.wrist)] {
        line(a, b, thick * 0.8 + 2.5, STEEL.shade(-0.5));
        line(a, b, thick * 0.8, STEEL.shade(0.3));
    }
    for (pt, r) in [
        (j.carriage, thick * 0.45),
        (j.column_end, thick * 0.6),
        (j.knuckle, thick * 0.55),
        (j.wrist, thick * 0.5),
    ] {
        draw_circle(pt.x, pt.y, r + 1.5, c(STEEL.shade(-0.5)));
        draw_circle(pt.x, pt.y, r, c(accent));
    }
}

/// The fingers of an arm: one pair, or for a two-gripper arm two pairs on
/// one wrist, either side of its middle, each open or closed.
pub(super) fn draw_fingers(geo: &SceneGeometry, p: &ArmPose) {
    let wrist = wrist_of(geo, p);
    match p.jaws {
        None => draw_finger_pair(geo, wrist, p.jaw),
        Some([left, right]) => {
            let s = geo.gripper_spread();
            let t = (geo.unit * 0.09).clamp(2.0, 7.0);
            // The bar that carries both grippers.
            fill(
                Rect::new(wrist.x - s - t, wrist.y - t * 1.6, 2.0 * (s + t), t),
                STEEL.shade(-0.5),
            );
            draw_finger_pair(geo, Pt::new(wrist.x - s, wrist.y), left);
            draw_finger_pair(geo, Pt::new(wrist.x + s, wrist.y), right);
        }
    }
}

/// One gripper: a palm at `wrist` and two fingers `jaw` either side.
fn draw_finger_pair(geo: &SceneGeometry, wrist: Pt, jaw: f32) {
    let f = geo.finger();
    let t = (geo.unit * 0.09).clamp(2.0, 7.0);
    let jaw = jaw + t / 2.0;
    // The palm, then a finger on each side reaching below the grip point.
    fill(
        Rect::new(wrist.x - jaw - t / 2.0, wrist.y - t, 2.0 * jaw + t, t * 1.4),
        STEEL.shade(-0.4),
    );
    for s in [-1.0, 1.0] {
        let x = wrist.x + s * jaw;
        let r = Rect::new(x - t / 2.0, wrist.y, t, f);
        fill(r, STEEL.shade(-0.25));
        outline(r, 1.0, STEEL.shade(-0.55));
        // The tip turns inwards.
        fill(
            Rect::new(
                if s < 0.0 { x } else { x - t },
                wrist.y + f - t * 0.7,
                t,
                t * 0.7,
            ),
            STEEL.shade(-0.4),
        );
    }
}

/// The state badge of arm `i`, in a row above the rail.
/// `shown` is the world as the picture shows it ([`App::shown_world`]).
pub(super) fn draw_badge(fonts: &Fonts, shown: &World, geo: &SceneGeometry, i: usize) {
    let ws = shown.workspace();
    let (Some(arm), Some(_)) = (ws.arms().get(i), geo.arms.get(i)) else {
        return;
    };
    let hand = super::panel::arm_state(shown, arm.id);
    let (text, state) = match shown.held(arm.id).or(shown.held_right(arm.id)) {
        Some(_) if arm.has_two_grippers() => {
            (format!("{} · {hand}", arm.name), Rgba::rgb8(239, 108, 0))
        }
        None if arm.has_two_grippers() => (format!("{} · {hand}", arm.name), OK),
        Some(b) => (
            format!("{} · holding {}", arm.name, ws.block_name(b)),
            Rgba::rgb8(239, 108, 0),
        ),
        None => (format!("{} · free", arm.name), OK),
    };
    // A travelling arm's badge says where it is, and rides with it.
    let text = match shown.over(arm.id) {
        Some(z) => format!("{text} · over {}", ws.zone_name(z)),
        None => text,
    };
    let home = crate::gui::animation::home_in(shown, geo, arm.id);
    let size = geo.font * 0.88;
    let h = size * 1.75;
    let w = fonts.width(&text, size, true) + h * 1.3;
    let x = (home.x - w / 2.0).clamp(geo.area.x + 4.0, geo.area.right() - w - 4.0);
    let r = Rect::new(x, geo.area.y + (geo.rail - geo.area.y - h) * 0.45, w, h);
    rounded(r, h / 2.0, arm_colour(i));
    rounded(r.inset(1.5), h / 2.0 - 1.5, Rgba::new(1.0, 1.0, 1.0, 1.0));
    draw_circle(r.x + h / 2.0, r.centre().y, size * 0.32, c(state));
    fonts.text(
        &text,
        r.x + h * 0.9,
        r.centre().y + size * 0.36,
        size,
        INK,
        true,
    );
}
