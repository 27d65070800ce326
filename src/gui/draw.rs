//! Drawing with macroquad: turns the pure [`Ui`], [`App`] and
//! [`ScenePose`] into pixels. Reads state, never changes it.
//!
//! The look: a light workshop wall with wooden tables, blocks with a
//! bevelled top (cubes) or elliptical caps and a highlight band
//! (cylinders), slate-grey arms on a ceiling rail with an accent colour per
//! arm that is repeated on the reach strips under the tables and on the
//! arm's state badge. Text is DejaVu Sans, embedded, so the window looks
//! the same on every machine.

use macroquad::prelude::{draw_text_ex, measure_text, Color, Font, TextParams, Vec2};

// Shapes go through the recording canvas so that a layer can be cached.
use super::canvas::{
    self, draw_circle, draw_ellipse, draw_line, draw_poly, draw_rectangle, draw_rectangle_lines,
    draw_triangle, TextRun,
};

use workshop::world::Position;
use workshop::world::{ArmId, Block, BlockId, Shape, World};

use super::animation::{still, ArmPose, ScenePose};
use super::app::{App, Level};
use super::geom::{Pt, Rect, Rgba};
use super::layout::SceneGeometry;
use super::ui::{Ui, Widget, WidgetKind};

/// The two faces of the embedded font, and the text queued for drawing.
///
/// Text is not drawn where it is asked for but queued and drawn by
/// [`Fonts::flush`], regular face first, then bold. Each face has its own
/// glyph atlas, and every switch between a shape (no texture) and text (an
/// atlas) ends a draw call; Mesa's software renderer pays a lot per draw
/// call, so drawing a layer's shapes first and its text after is what
/// keeps the window above 60 frames per second under Xvfb.
pub struct Fonts {
    pub regular: Font,
    pub bold: Font,
    queue: std::cell::RefCell<Vec<TextRun>>,
}

pub fn c(c: Rgba) -> Color {
    Color::new(c.r, c.g, c.b, c.a)
}

const INK: Rgba = Rgba::rgb8(33, 37, 41);
const MUTED: Rgba = Rgba::rgb8(108, 117, 125);
/// The wall of the workshop and the frame's clear colour.
pub const WALL: Rgba = Rgba::rgb8(236, 240, 244);
const GOAL_BG: Rgba = Rgba::rgb8(246, 243, 234);
const LINE: Rgba = Rgba::rgb8(210, 215, 222);
const ACCENT: Rgba = Rgba::rgb8(25, 118, 210);
const ERROR: Rgba = Rgba::rgb8(198, 40, 40);
const OK: Rgba = Rgba::rgb8(46, 125, 50);
const WOOD: Rgba = Rgba::rgb8(141, 102, 72);
const STEEL: Rgba = Rgba::rgb8(120, 132, 145);

/// The accent colour of arm `i`.
pub fn arm_colour(i: usize) -> Rgba {
    const ARMS: [Rgba; 6] = [
        Rgba::rgb8(0, 137, 123),
        Rgba::rgb8(57, 73, 171),
        Rgba::rgb8(216, 67, 21),
        Rgba::rgb8(109, 76, 65),
        Rgba::rgb8(84, 110, 122),
        Rgba::rgb8(173, 20, 87),
    ];
    ARMS[i % ARMS.len()]
}

impl Fonts {
    pub fn new(regular: Font, bold: Font) -> Fonts {
        Fonts {
            regular,
            bold,
            queue: std::cell::RefCell::new(Vec::new()),
        }
    }

    /// Queues `s` at (`x`, `baseline`); returns its width.
    pub fn text(&self, s: &str, x: f32, baseline: f32, size: f32, colour: Rgba, bold: bool) -> f32 {
        let w = self.width(s, size, bold);
        self.queue.borrow_mut().push(TextRun {
            text: s.to_string(),
            x: x.round(),
            y: baseline.round(),
            size: size.round().max(6.0) as u16,
            colour: c(colour),
            bold,
        });
        w
    }

    /// Draws the queued text over everything drawn so far (or records it,
    /// inside [`canvas::record`]).
    pub fn flush(&self) {
        let queue = std::mem::take(&mut *self.queue.borrow_mut());
        let (regular, bold): (Vec<TextRun>, Vec<TextRun>) =
            queue.into_iter().partition(|t| !t.bold);
        for t in regular.into_iter().chain(bold) {
            if let Some(t) = canvas::text_or_record(t) {
                self.draw_now(&t);
            }
        }
    }

    /// Draws text at once, bypassing the queue.
    pub fn draw_now(&self, t: &TextRun) {
        let font = if t.bold { &self.bold } else { &self.regular };
        draw_text_ex(
            &t.text,
            t.x,
            t.y,
            TextParams {
                font: Some(font),
                font_size: t.size,
                color: t.colour,
                ..Default::default()
            },
        );
    }

    pub fn width(&self, s: &str, size: f32, bold: bool) -> f32 {
        let font = if bold { &self.bold } else { &self.regular };
        measure_text(s, Some(font), size.round().max(6.0) as u16, 1.0).width
    }

    /// Text centred in `r` (vertically on the cap height).
    pub fn centred(&self, s: &str, r: Rect, size: f32, colour: Rgba, bold: bool) {
        let w = self.width(s, size, bold);
        self.text(
            s,
            r.centre().x - w / 2.0,
            r.centre().y + size * 0.36,
            size,
            colour,
            bold,
        );
    }

    /// The longest prefix of `s` (with an ellipsis) that fits in `w`,
    /// measured in the face that will draw it (bold is wider).
    pub fn fit(&self, s: &str, size: f32, w: f32, bold: bool) -> String {
        if self.width(s, size, bold) <= w {
            return s.to_string();
        }
        let chars: Vec<char> = s.chars().collect();
        let (mut lo, mut hi) = (0, chars.len());
        while lo < hi {
            let mid = (lo + hi).div_ceil(2);
            let t: String = chars[..mid].iter().collect::<String>() + "…";
            if self.width(&t, size, bold) <= w {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        chars[..lo].iter().collect::<String>() + "…"
    }

    /// Greedy word wrap to width `w`, measured in the face that will draw
    /// the lines: wrapping bold text by the regular face's widths lets the
    /// lines run past `w`.
    pub fn wrap(&self, s: &str, size: f32, w: f32, bold: bool) -> Vec<String> {
        let mut lines = Vec::new();
        let mut cur = String::new();
        for word in s.split(' ') {
            let cand = if cur.is_empty() {
                word.to_string()
            } else {
                format!("{cur} {word}")
            };
            if self.width(&cand, size, bold) <= w || cur.is_empty() {
                cur = cand;
            } else {
                lines.push(std::mem::take(&mut cur));
                cur = word.to_string();
            }
        }
        if !cur.is_empty() {
            lines.push(cur);
        }
        lines
            .into_iter()
            .map(|l| self.fit(&l, size, w, bold))
            .collect()
    }
}

pub fn fill(r: Rect, colour: Rgba) {
    draw_rectangle(r.x, r.y, r.w, r.h, c(colour));
}

pub fn outline(r: Rect, t: f32, colour: Rgba) {
    draw_rectangle_lines(r.x, r.y, r.w, r.h, t, c(colour));
}

/// A filled rectangle with rounded corners of radius `rad`. The corners
/// are octagon quarters: the software renderer pays per triangle, and at
/// these sizes eight sides look round.
pub fn rounded(r: Rect, rad: f32, colour: Rgba) {
    let rad = rad.min(r.w / 2.0).min(r.h / 2.0).max(0.0);
    let col = c(colour);
    if rad < 2.0 {
        draw_rectangle(r.x, r.y, r.w, r.h, col);
        return;
    }
    draw_rectangle(r.x + rad, r.y, r.w - 2.0 * rad, r.h, col);
    draw_rectangle(r.x, r.y + rad, rad, r.h - 2.0 * rad, col);
    draw_rectangle(r.right() - rad, r.y + rad, rad, r.h - 2.0 * rad, col);
    for (x, y) in [
        (r.x + rad, r.y + rad),
        (r.right() - rad, r.y + rad),
        (r.x + rad, r.bottom() - rad),
        (r.right() - rad, r.bottom() - rad),
    ] {
        draw_poly(x, y, 8, rad, 22.5, col);
    }
}

fn line(a: Pt, b: Pt, t: f32, colour: Rgba) {
    draw_line(a.x, a.y, b.x, b.y, t, c(colour));
}

/// The short label of a block: its name without a `block_` prefix,
/// upper-cased; a name ending in a number keeps its initial and the
/// number (`disk3` → `D3`, `b12` → `B12`); at most three characters.
pub fn block_label(name: &str) -> String {
    let rest = name
        .strip_prefix("block_")
        .or_else(|| name.strip_prefix("block-"))
        .filter(|r| !r.is_empty())
        .unwrap_or(name);
    let digits: String = rest
        .chars()
        .rev()
        .take_while(|c| c.is_ascii_digit())
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    let label = match rest.chars().next() {
        Some(first) if !digits.is_empty() && digits.len() < rest.len() => {
            format!("{first}{digits}")
        }
        _ => rest.chars().take(3).collect(),
    };
    label.chars().take(3).collect::<String>().to_uppercase()
}

/// Draws one block in `r`.
pub fn draw_block(fonts: &Fonts, block: &Block, r: Rect, alpha: f32, goal_ok: Option<bool>) {
    let base = Rgba::from_model(block.colour).with_alpha(alpha);
    let edge = base.shade(-0.45);
    match block.shape {
        Shape::Cube => {
            fill(r, base);
            let bevel = (r.h * 0.14).max(2.0);
            fill(Rect::new(r.x, r.y, r.w, bevel), base.shade(0.35));
            fill(
                Rect::new(r.right() - bevel, r.y + bevel, bevel, r.h - bevel),
                base.shade(-0.18),
            );
            outline(r, 1.5, edge);
        }
        Shape::Cylinder => {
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
    }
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
    if block.fragile {
        // A warning triangle in the top-left corner.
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
    if let Some(ok) = goal_ok {
        if ok {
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
    }
}

/// The workspace: wall, rail, tables with labels and reach strips, towers,
/// arms with their badges.
/// Whether block `b` is carried by an arm or in flight in `pose`.
fn carried(app: &App, pose: &ScenePose, b: BlockId) -> bool {
    pose.moving.contains(&b) || app.world.holder(b).is_some()
}

/// For every block, whether it is drawn where it rests in the current
/// world; the others are drawn every frame, the resting ones are cached.
fn live_blocks(app: &App, ui: &Ui, pose: &ScenePose) -> Vec<bool> {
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
pub fn draw_workspace_still(
    fonts: &Fonts,
    app: &App,
    geo: &SceneGeometry,
    pose: &ScenePose,
    live: &[bool],
) {
    let ws = app.world.workspace();
    let font = geo.font;
    // The wall is the frame's clear colour (`WALL`): no fill, which the
    // software renderer would pay for per pixel.
    // Floor.
    fill(
        Rect::new(
            geo.area.x,
            geo.floor,
            geo.area.w,
            geo.area.bottom() - geo.floor,
        ),
        WALL.shade(-0.05),
    );
    // Tables with legs, their names, and a chip for every arm that
    // reaches them.
    for (zi, zone) in ws.zones().iter().enumerate() {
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
    // The rail, with each arm's travel marked in its colour.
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
    for b in ws.blocks() {
        if !live.get(b.id.index()).copied().unwrap_or(true) {
            draw_block(fonts, b, pose.blocks[b.id.index()], 1.0, None);
        }
    }
}

/// What moves in the workspace: the arms, the blocks they carry or that
/// are in flight, the fingers in front of them, and the arms' badges.
pub fn draw_workspace_live(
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

fn wrist_of(geo: &SceneGeometry, p: &ArmPose) -> Pt {
    Pt::new(p.grip.x, p.grip.y - geo.finger() * 0.55)
}

fn draw_arm(geo: &SceneGeometry, i: usize, g: &super::layout::ArmGeometry, p: &ArmPose) {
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

fn draw_fingers(geo: &SceneGeometry, p: &ArmPose) {
    let wrist = wrist_of(geo, p);
    let f = geo.finger();
    let t = (geo.unit * 0.09).clamp(2.0, 7.0);
    let jaw = p.jaw + t / 2.0;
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

/// An arm's state in the panel: `holding block_a` or `free`.
pub fn arm_state(world: &World, arm: ArmId) -> String {
    match world.held(arm) {
        Some(b) => format!("holding {}", world.workspace().block_name(b)),
        None => "free".to_string(),
    }
}

/// A block's line in the panel: `block_b on block_a · clear · fragile`.
pub fn block_line(world: &World, b: BlockId) -> String {
    let ws = world.workspace();
    let where_ = match world.position(b) {
        Some(Position::OnTable(z)) => format!("on {}", ws.zone_name(z)),
        Some(Position::On(u)) => format!("on {}", ws.block_name(u)),
        Some(Position::Held(a)) => format!("in {}", ws.arm_name(a)),
        None => "?".into(),
    };
    let clear = if world.is_clear(b) { " · clear" } else { "" };
    let frag = if ws.block(b).is_some_and(|b| b.fragile) {
        " · fragile"
    } else {
        ""
    };
    format!("{} {where_}{clear}{frag}", ws.block_name(b))
}

/// The state badge of arm `i`, in a row above the rail.
/// `shown` is the world as the picture shows it ([`App::shown_world`]).
fn draw_badge(fonts: &Fonts, shown: &World, geo: &SceneGeometry, i: usize) {
    let ws = shown.workspace();
    let (Some(arm), Some(g)) = (ws.arms().get(i), geo.arms.get(i)) else {
        return;
    };
    let (text, state) = match shown.held(arm.id) {
        Some(b) => (
            format!("{} · holding {}", arm.name, ws.block_name(b)),
            Rgba::rgb8(239, 108, 0),
        ),
        None => (format!("{} · free", arm.name), OK),
    };
    let size = geo.font * 0.88;
    let h = size * 1.75;
    let w = fonts.width(&text, size, true) + h * 1.3;
    let x = (g.home.x - w / 2.0).clamp(geo.area.x + 4.0, geo.area.right() - w - 4.0);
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

/// The goal view: header, goal towers on small tables, the tray.
pub fn draw_goal(fonts: &Fonts, app: &App, ui: &Ui) {
    let l = &ui.layout;
    let ws = app.world.workspace();
    let gv = &ui.goal;
    let geo = &gv.geo;
    fill(l.goal, GOAL_BG);
    line(
        Pt::new(l.goal.x, l.goal.y),
        Pt::new(l.goal.right(), l.goal.y),
        1.0,
        LINE,
    );
    let f = l.font;
    let shown = app.shown_world();
    let satisfied = app.goal.holds(&shown);
    let title = if app.define_goal {
        "Goal — drag blocks to define it"
    } else {
        "Goal"
    };
    let tw = fonts.text(
        title,
        l.goal_header.x + f * 0.8,
        l.goal_header.centre().y + f * 0.36,
        f,
        INK,
        true,
    );
    let status = if app.goal.is_empty() {
        ("empty: any arrangement".to_string(), MUTED)
    } else if satisfied {
        ("reached".to_string(), OK)
    } else {
        let n = app.goal.unsatisfied(&shown).len();
        (
            format!("{n} of {} relations to go", app.goal.relations.len()),
            MUTED,
        )
    };
    fonts.text(
        &status.0,
        l.goal_header.x + f * 1.6 + tw,
        l.goal_header.centre().y + f * 0.3,
        f * 0.85,
        status.1,
        false,
    );
    if app.define_goal {
        outline(l.goal_scene.inset(2.0), 2.0, ACCENT.with_alpha(0.6));
    }
    let small = geo.font;
    for (i, t) in geo.tables.iter().enumerate() {
        rounded(*t, 2.0, WOOD.shade(0.15));
        let name = if Some(i) == gv.any_column {
            "any table".to_string()
        } else {
            ws.zones()
                .get(i)
                .map_or_else(String::new, |z| z.name.clone())
        };
        let w = fonts.width(&name, small, false);
        fonts.text(
            &name,
            t.centre().x - w / 2.0,
            t.bottom() + small * 1.2,
            small,
            MUTED,
            false,
        );
    }
    for &(b, r, ok) in &gv.blocks {
        if app.drag == Some(b) {
            continue;
        }
        if let Some(blk) = ws.block(b) {
            draw_block(fonts, blk, r, 1.0, Some(ok));
        }
    }
    // The tray of blocks the goal does not place.
    let tray = gv.tray.inset(f * 0.35);
    rounded(tray, 6.0, Rgba::rgb8(236, 232, 220));
    fonts.text(
        "not in goal",
        tray.x + f * 0.4,
        tray.y + small * 1.3,
        small,
        MUTED,
        false,
    );
    for &(b, r) in &gv.tray_blocks {
        if app.drag == Some(b) {
            continue;
        }
        if let Some(blk) = ws.block(b) {
            draw_block(fonts, blk, r, 0.75, None);
        }
    }
    fonts.flush();
}

fn draw_widget(fonts: &Fonts, w: &Widget, hover: bool) {
    let r = w.rect;
    let (bg, fg, border) = match (w.enabled, w.active, w.kind) {
        (false, _, _) => (Rgba::rgb8(241, 243, 245), Rgba::rgb8(173, 181, 189), LINE),
        (true, true, WidgetKind::MenuEntry) => {
            (ACCENT.with_alpha(0.12), INK, ACCENT.with_alpha(0.0))
        }
        (true, true, _) => (ACCENT, Rgba::new(1.0, 1.0, 1.0, 1.0), ACCENT.shade(-0.2)),
        (true, false, WidgetKind::MenuEntry) => (
            if hover {
                Rgba::rgb8(232, 240, 254)
            } else {
                Rgba::new(1.0, 1.0, 1.0, 0.0)
            },
            INK,
            Rgba::new(0.0, 0.0, 0.0, 0.0),
        ),
        (true, false, _) => (
            if hover {
                Rgba::rgb8(232, 240, 254)
            } else {
                Rgba::new(1.0, 1.0, 1.0, 1.0)
            },
            INK,
            if hover {
                ACCENT
            } else {
                Rgba::rgb8(190, 197, 205)
            },
        ),
    };
    let rad = (r.h * 0.22).min(7.0);
    if border.a > 0.0 {
        rounded(r, rad, border);
        rounded(r.inset(1.0), rad - 1.0, bg);
    } else {
        rounded(r, rad, bg);
    }
    let size = w.font;
    let key_w = w
        .key
        .map_or(0.0, |k| fonts.width(k, size * 0.75, false) + size * 0.7);
    match w.kind {
        WidgetKind::Dropdown => {
            let label = fonts.fit(&w.label, size, r.w - size * 3.8, false);
            fonts.text(
                &label,
                r.x + size * 0.7,
                r.centre().y + size * 0.36,
                size,
                fg,
                false,
            );
            // A small down arrow at the right, then the key.
            let ax = r.right() - size * 1.1 - key_w;
            draw_triangle(
                Vec2::new(ax - size * 0.35, r.centre().y - size * 0.15),
                Vec2::new(ax + size * 0.35, r.centre().y - size * 0.15),
                Vec2::new(ax, r.centre().y + size * 0.25),
                c(fg),
            );
        }
        WidgetKind::MenuEntry => {
            fonts.text(
                &w.label,
                r.x + size * 0.7,
                r.centre().y + size * 0.36,
                size,
                fg,
                w.active,
            );
        }
        _ => {
            let lw = fonts.width(&w.label, size, true);
            let x = r.centre().x - (lw + key_w) / 2.0;
            fonts.text(&w.label, x, r.centre().y + size * 0.36, size, fg, true);
        }
    }
    if let Some(k) = w.key {
        if w.kind != WidgetKind::MenuEntry && r.w > key_w * 1.8 {
            let ks = size * 0.75;
            let kw = fonts.width(k, ks, false) + ks * 0.7;
            let lw = if w.kind == WidgetKind::Dropdown {
                0.0
            } else {
                fonts.width(&w.label, size, true)
            };
            let x = if w.kind == WidgetKind::Dropdown {
                r.right() - kw - size * 0.45
            } else {
                r.centre().x - (lw + key_w) / 2.0 + lw + size * 0.45
            };
            let kr = Rect::new(x, r.centre().y - ks * 0.75, kw, ks * 1.5);
            rounded(kr, 3.0, fg.with_alpha(0.12));
            fonts.centred(k, kr, ks, fg.with_alpha(0.8), false);
        }
    }
}

/// Toolbar, panel widgets and the speed slider.
pub fn draw_controls(fonts: &Fonts, app: &App, ui: &Ui, mouse: Pt) {
    let l = &ui.layout;
    line(
        Pt::new(0.0, l.toolbar.bottom()),
        Pt::new(l.toolbar.right(), l.toolbar.bottom()),
        1.0,
        LINE,
    );
    for w in &ui.widgets {
        draw_widget(
            fonts,
            w,
            ui.menu.is_none() && w.enabled && w.rect.contains(mouse),
        );
    }
    // Slider: track, filled part, knob, value.
    let s = ui.slider;
    let f = super::ui::Ui::slider_fraction(app.speed);
    rounded(Rect::new(s.x, s.centre().y - 3.0, s.w, 6.0), 3.0, LINE);
    rounded(
        Rect::new(s.x, s.centre().y - 3.0, s.w * f, 6.0),
        3.0,
        ACCENT,
    );
    draw_circle(
        s.x + s.w * f,
        s.centre().y,
        s.h * 0.75,
        c(Rgba::new(1.0, 1.0, 1.0, 1.0)),
    );
    draw_circle(s.x + s.w * f, s.centre().y, s.h * 0.75 - 2.0, c(ACCENT));
    let label = format!("speed {:.2}×", app.speed);
    let size = l.font * 0.8;
    let minus = ui
        .widget(super::app::ButtonId::SpeedDown)
        .map_or(s.x, |w| w.rect.x);
    let w = fonts.width(&label, size, false);
    fonts.text(
        &label,
        minus - w - size * 0.6,
        l.toolbar.centre().y + size * 0.36,
        size,
        MUTED,
        false,
    );
    fonts.flush();
}

/// An open menu, over everything.
pub fn draw_menu(fonts: &Fonts, ui: &Ui, mouse: Pt) {
    let Some(m) = &ui.menu else { return };
    fill(ui.layout.window, Rgba::new(0.0, 0.0, 0.0, 0.12));
    rounded(
        Rect::new(m.rect.x + 3.0, m.rect.y + 4.0, m.rect.w, m.rect.h),
        8.0,
        Rgba::new(0.0, 0.0, 0.0, 0.15),
    );
    rounded(m.rect, 8.0, Rgba::new(1.0, 1.0, 1.0, 1.0));
    let f = ui.layout.font;
    fonts.text(
        &m.title,
        m.rect.x + f * 0.8,
        m.rect.y + f * 1.5,
        f * 0.9,
        MUTED,
        true,
    );
    for (i, e) in m.entries.iter().enumerate() {
        draw_widget(fonts, e, e.rect.contains(mouse));
        if i < 9 {
            let k = format!("{}", i + 1);
            let kw = fonts.width(&k, f * 0.75, false);
            fonts.text(
                &k,
                e.rect.right() - kw - f * 0.6,
                e.rect.centre().y + f * 0.27,
                f * 0.75,
                MUTED,
                false,
            );
        }
    }
}

/// "table1–table3" when `reach` is three or more zones in a row (by
/// index), in order; `None` otherwise. `names` are the zones' names.
fn reach_range(reach: &[workshop::world::ZoneId], names: &[String]) -> Option<String> {
    let contiguous = reach.windows(2).all(|p| p[1].index() == p[0].index() + 1);
    match (names.first(), names.last()) {
        (Some(first), Some(last)) if reach.len() >= 3 && contiguous => {
            Some(format!("{first}–{last}"))
        }
        _ => None,
    }
}

/// Text sections of the information panel, top to bottom.
pub fn draw_panel(fonts: &Fonts, app: &App, ui: &Ui) {
    let l = &ui.layout;
    // The panel is the clear colour too; a rule separates it.
    line(
        Pt::new(l.panel.x, l.panel.y),
        Pt::new(l.panel.x, l.panel.bottom()),
        1.0,
        LINE,
    );
    let f = l.font;
    let small = f * 0.82;
    // What the picture shows at this instant, not the model's state after
    // the step being animated.
    let shown = app.shown_world();
    let pa = ui.planner_area;
    fonts.text("Planner", pa.x, pa.y + f * 1.1, f, INK, true);
    // Status row (above the info area, beside the Cancel button).
    let status_y = ui.info_area.y - f * 0.75;
    match app.planning_progress() {
        Some((p, elapsed, cancelling)) => {
            let spin = ["◐", "◓", "◑", "◒"][((elapsed.as_millis() / 150) % 4) as usize];
            let text = format!(
                "{spin} {} {:.1} s · {} expanded",
                if cancelling {
                    "cancelling…"
                } else {
                    "planning…"
                },
                elapsed.as_secs_f64(),
                p.expanded
            );
            fonts.text(&text, pa.x, status_y, small, ACCENT, true);
        }
        None => {
            let (text, col) = match (&app.plan, app.is_executing()) {
                (_, true) if app.is_paused() => ("paused".to_string(), Rgba::rgb8(239, 108, 0)),
                (_, true) => ("executing…".to_string(), ACCENT),
                (Some(_), false) => ("plan ready".to_string(), OK),
                (None, false) => ("no plan yet".to_string(), MUTED),
            };
            fonts.text(&text, pa.x, status_y, small, col, true);
        }
    }

    let area = ui.info_area;
    let mut y = area.y + f * 0.2;
    let lh = small * 1.38;
    let x = area.x;
    let w = area.w;
    let heading = |y: &mut f32, t: &str| {
        *y += f * 0.5;
        fonts.text(t, x, *y + f, f * 0.95, INK, true);
        line(
            Pt::new(x, *y + f * 1.35),
            Pt::new(x + w, *y + f * 1.35),
            1.0,
            LINE,
        );
        *y += f * 1.75;
    };
    let ws = app.world.workspace();

    // The sections below Messages have fixed heights; Messages gets what
    // is left after them and after at least `PLAN_ROWS` rows of the plan,
    // so the executing step stays visible on the large scenarios.
    const PLAN_ROWS: f32 = 6.0;
    let heading_h = f * 2.25;
    let n_blocks = ws.blocks().len();
    let cols = if n_blocks > 6 { 2 } else { 1 };
    let rows = n_blocks.div_ceil(cols);
    let bl = small * 0.95;
    let blh = bl * 1.32;
    let last_text = app.last_action.as_deref().unwrap_or("none yet");
    let last_lines: Vec<String> = fonts
        .wrap(last_text, small, w, false)
        .into_iter()
        .take(3)
        .collect();
    let below = 4.0 * heading_h
        + ws.arms().len() as f32 * lh
        + rows as f32 * blh
        + (last_lines.len() + usize::from(app.last_extract.is_some())) as f32 * lh
        + if app.plan.is_some() {
            (3.0 + PLAN_ROWS) * lh + small * 0.3
        } else {
            lh
        };
    let msg_room = ((area.bottom() - y - heading_h - below) / lh).floor();
    let max_msg_lines = msg_room.clamp(1.0, 7.0) as usize;

    // Messages: the last few, errors in red.
    heading(&mut y, "Messages");
    // Whole messages, newest last; the newest one alone if even it is
    // too long.
    let mut msg_lines: Vec<(String, Rgba)> = Vec::new();
    for n in app.notices.iter().rev().take(3) {
        let col = if n.level == Level::Error {
            ERROR
        } else {
            MUTED
        };
        let bold = n.level == Level::Error;
        let mut lines = fonts.wrap(&n.text, small, w, bold);
        lines.truncate(3);
        if msg_lines.len() + lines.len() > max_msg_lines {
            if msg_lines.is_empty() {
                lines.truncate(max_msg_lines);
                if let Some(last) = lines.last_mut() {
                    *last = fonts.fit(&format!("{last} …"), small, w, bold);
                }
            } else {
                break;
            }
        }
        for l in lines.into_iter().rev() {
            msg_lines.push((l, col));
        }
    }
    msg_lines.reverse();
    for (t, col) in &msg_lines {
        fonts.text(t, x, y + small, small, *col, *col == ERROR);
        y += lh;
    }

    heading(&mut y, "Arms");
    for (i, arm) in ws.arms().iter().enumerate() {
        draw_circle(
            x + small * 0.4,
            y + small * 0.62,
            small * 0.35,
            c(arm_colour(i)),
        );
        let state = arm_state(&shown, arm.id);
        let names: Vec<String> = arm.reach.iter().map(|z| ws.zone_name(*z)).collect();
        // Zones in a row as a range, so every arm's row fits the panel.
        let reach = reach_range(&arm.reach, &names).unwrap_or_else(|| names.join(", "));
        let text = format!("{}: {state}   (reaches {reach})", arm.name);
        let room = w - small * 1.2;
        let t = fonts.fit(&text, small, room, false);
        fonts.text(&t, x + small * 1.1, y + small, small, INK, false);
        y += lh;
    }

    heading(&mut y, "Blocks");
    let cw = w / cols as f32;
    for (i, b) in ws.blocks().iter().enumerate() {
        let (r, col) = (i % rows, i / rows);
        let bx = x + col as f32 * cw;
        let by = y + r as f32 * blh;
        let sw = bl * 0.8;
        fill(
            Rect::new(bx, by + bl * 0.15, sw, sw),
            Rgba::from_model(b.colour),
        );
        let t = fonts.fit(&block_line(&shown, b.id), bl, cw - sw - bl * 0.8, false);
        fonts.text(&t, bx + sw + bl * 0.4, by + bl * 0.95, bl, INK, false);
    }
    y += rows as f32 * blh;

    heading(&mut y, "Last action");
    for t in &last_lines {
        fonts.text(t, x, y + small, small, INK, false);
        y += lh;
    }
    if let Some(p) = &app.last_extract {
        let t = fonts.fit(&format!("problem.pddl: {}", p.display()), small, w, false);
        fonts.text(&t, x, y + small, small, MUTED, false);
        y += lh;
    }

    // Statistics and the plan share the rest.
    heading(&mut y, "Plan");
    let Some(plan) = &app.plan else {
        fonts.text(
            "press Plan (P) to compute one",
            x,
            y + small,
            small,
            MUTED,
            false,
        );
        return;
    };
    let st = &plan.stats;
    let stats = [
        format!("backend {} · {}", plan.backend.name(), plan.config),
        format!(
            "length {} · cost {} · makespan {}",
            plan.plan.len(),
            plan.cost,
            plan.schedule.makespan(),
        ),
        format!(
            "planned in {:.3} s · {} expanded · {} evaluated",
            st.total_time.as_secs_f64(),
            st.expanded,
            st.evaluated
        ),
    ];
    for s in &stats {
        let t = fonts.fit(s, small, w, false);
        fonts.text(&t, x, y + small, small, MUTED, false);
        y += lh;
    }
    y += small * 0.3;
    let current = app.current_steps();
    let done = app.steps_done();
    let avail = ((area.bottom() - y) / lh).floor().max(1.0) as usize;
    let total = plan.plan.len();
    let focus = current
        .first()
        .copied()
        .unwrap_or(done.min(total.saturating_sub(1)));
    let start = focus
        .saturating_sub(avail / 3)
        .min(total.saturating_sub(avail));
    let schedule = &plan.schedule;
    for (i, step) in plan.plan.steps.iter().enumerate().skip(start).take(avail) {
        let is_cur = current.contains(&i);
        let is_done = app.exec.is_some()
            && schedule.time_of[i] < app.exec.as_ref().map_or(0, |e| e.next)
            && !is_cur;
        let r = Rect::new(x - 4.0, y + 1.0, w + 8.0, lh - 1.0);
        if is_cur {
            rounded(r, 4.0, ACCENT.with_alpha(0.16));
            fill(Rect::new(r.x, r.y, 3.0, r.h), ACCENT);
        }
        let col = if is_cur {
            INK
        } else if is_done {
            MUTED.shade(0.3)
        } else {
            INK.shade(0.25)
        };
        let t = fonts.fit(
            &format!("{:>2}. t{:<2} {step}", i + 1, schedule.time_of[i] + 1),
            small,
            w,
            is_cur,
        );
        fonts.text(&t, x, y + small, small, col, is_cur);
        y += lh;
    }
}

/// The block being dragged in the goal view, and the drop target under
/// it: over everything, and never cached (it follows the mouse).
pub fn draw_drag(fonts: &Fonts, app: &App, ui: &Ui, mouse: Pt) {
    let ws = app.world.workspace();
    let gv = &ui.goal;
    let geo = &gv.geo;
    let tray = gv.tray.inset(ui.layout.font * 0.35);
    // The dragged block follows the mouse; the target under it is lit.
    if let Some(b) = app.drag {
        if let Some(t) = ui.drop_target(b, mouse) {
            let hl = match t {
                super::goal_edit::DropTarget::Block(x) => gv
                    .blocks
                    .iter()
                    .find(|(y, ..)| *y == x)
                    .map(|(_, r, _)| r.inset(-3.0)),
                super::goal_edit::DropTarget::Tray => Some(tray),
                super::goal_edit::DropTarget::Zone(z) => geo.columns.get(z.index()).copied(),
                super::goal_edit::DropTarget::AnyZone => {
                    gv.any_column.and_then(|i| geo.columns.get(i).copied())
                }
            };
            if let Some(r) = hl {
                outline(r, 2.0, ACCENT);
            }
        }
        if let Some(blk) = ws.block(b) {
            let side = geo.unit * super::layout::size_factor(blk.size, geo.max_size);
            draw_block(fonts, blk, Rect::centred(mouse, side, side), 0.85, None);
        }
    }
}

/// Tooltips, over everything, never cached.
pub fn draw_tooltip(fonts: &Fonts, app: &App, ui: &Ui, mouse: Pt) {
    let l = &ui.layout;
    // Why a disabled backend is disabled, on hover.
    for w in &ui.widgets {
        if w.kind == WidgetKind::Choice && !w.enabled && w.rect.contains(mouse) {
            if let super::app::ButtonId::Backend(be) = w.id {
                if let Some(why) = app.backends().unavailable(be) {
                    let tf = l.font * 0.8;
                    let width = (l.panel.w - tf * 2.0).max(100.0);
                    let lines = fonts.wrap(why, tf, width - tf * 1.4, false);
                    let h = lines.len() as f32 * tf * 1.35 + tf;
                    let x = (l.window.w - width - 6.0).max(0.0);
                    let r = Rect::new(x, w.rect.bottom() + 4.0, width, h);
                    rounded(r, 6.0, INK.with_alpha(0.92));
                    for (i, t) in lines.iter().enumerate() {
                        fonts.text(
                            t,
                            r.x + tf * 0.7,
                            r.y + tf * (1.25 + 1.35 * i as f32),
                            tf,
                            Rgba::new(1.0, 1.0, 1.0, 1.0),
                            false,
                        );
                    }
                }
            }
        }
    }
}

/// Draws a frame in three layers: what stands still (the workspace's
/// tables and resting blocks, the toolbar, the goal view, the information
/// panel) through `cache`; what moves (arms, carried and sliding blocks,
/// badges) over it; and the overlays (a dragged block, tooltips, an open
/// menu) over everything.
pub fn draw_frame(fonts: &Fonts, app: &App, ui: &Ui, mouse: Pt, cache: &mut canvas::LayerCache) {
    let pose = match app.animation() {
        Some(a) => a.pose(&ui.scene),
        None => still(&app.world, &ui.scene),
    };
    let live = live_blocks(app, ui, &pose);
    let chrome = canvas::record(|| {
        draw_workspace_still(fonts, app, &ui.scene, &pose, &live);
        fonts.flush();
        draw_goal(fonts, app, ui);
        fonts.flush();
        draw_panel(fonts, app, ui);
        fonts.flush();
        draw_controls(fonts, app, ui, mouse);
        fonts.flush();
    });
    let l = &ui.layout;
    cache.draw(chrome, l.window.w, l.window.h, c(WALL), &mut |t| {
        fonts.draw_now(t)
    });
    draw_workspace_live(fonts, app, &ui.scene, &pose, &live);
    fonts.flush();
    draw_drag(fonts, app, ui, mouse);
    fonts.flush();
    draw_tooltip(fonts, app, ui, mouse);
    fonts.flush();
    draw_menu(fonts, ui, mouse);
    fonts.flush();
}

#[cfg(test)]
mod tests {
    use super::{block_label, reach_range};

    #[test]
    fn contiguous_reaches_are_shown_as_a_range() {
        use workshop::world::ZoneId;
        let names = |n: &[&str]| n.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert_eq!(
            reach_range(
                &[ZoneId(0), ZoneId(1), ZoneId(2)],
                &names(&["table1", "table2", "table3"])
            )
            .as_deref(),
            Some("table1–table3")
        );
        // Two zones, or a gap: listed in full.
        assert_eq!(
            reach_range(&[ZoneId(0), ZoneId(1)], &names(&["a", "b"])),
            None
        );
        assert_eq!(
            reach_range(&[ZoneId(0), ZoneId(2), ZoneId(3)], &names(&["a", "c", "d"])),
            None
        );
    }

    #[test]
    fn block_labels_are_short() {
        assert_eq!(block_label("block_a"), "A");
        assert_eq!(block_label("disk3"), "D3");
        assert_eq!(block_label("b12"), "B12");
        assert_eq!(block_label("crate"), "CRA");
        assert_eq!(block_label("7"), "7");
    }
}
