//! Drawing with macroquad: turns the pure [`Ui`], [`App`] and
//! [`ScenePose`] into pixels. Reads state, never changes it.
//!
//! The look: a light workshop wall with wooden tables, blocks with a
//! bevelled top (cubes) or elliptical caps and a highlight band
//! (cylinders), slate-grey arms on a ceiling rail with an accent colour per
//! arm that is repeated on the reach strips under the tables and on the
//! arm's state badge. Text is DejaVu Sans, embedded, so the window looks
//! the same on every machine.
//!
//! One file per part of the window: [`workspace`], [`goal_view`],
//! [`panel`] and [`toolbar`] (with the menus and tooltips); this module
//! holds the fonts, the palette, the shape primitives and [`draw_frame`],
//! which draws the parts in order.

use macroquad::prelude::{draw_text_ex, measure_text, Color, Font, TextParams, Vec2};

// Shapes go through the recording canvas so that a layer can be cached.
use super::canvas::{
    self, draw_circle, draw_ellipse, draw_line, draw_poly, draw_rectangle, draw_rectangle_lines,
    draw_triangle, TextRun,
};

use workshop::world::Position;
use workshop::world::{ArmId, Block, BlockId, Shape, World};

use super::animation::{still, ArmPose, ScenePose};
use super::app::{App, ButtonId, Level, View};
use super::geom::{Pt, Rect, Rgba};
use super::layout::SceneGeometry;
use super::ui::{Ui, Widget, WidgetKind};

mod goal_view;
mod panel;
mod schedule;
mod toolbar;
mod workspace;

use goal_view::*;
use panel::*;
/// The panel's line texts, for the frame-state property test.
#[cfg(test)]
pub(crate) use panel::{arm_state, block_line};
use schedule::*;
use toolbar::*;
use workspace::*;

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
    draw_schedule_live(app, ui);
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
