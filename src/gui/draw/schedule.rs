//! The Schedule view (the Gantt chart and the timeline) and the Compare
//! view (the comparison table with its bars).
//!
//! The chart's lanes, bars and the timeline's track change only when the
//! plan or the time step does, so they go into the cached layer; the
//! cursor and the timeline's knob move during an animation and are drawn
//! every frame by [`draw_schedule_live`].

use super::*;
use crate::gui::comparison::COMPARE_CONFIGS;
use crate::gui::gantt::GanttView;
use crate::gui::ui::CompareView;
use workshop::world::ActionKind;

/// The header's text in the Schedule view.
pub(super) fn schedule_status(app: &App) -> (String, Rgba) {
    match &app.plan {
        Some(p) => (
            format!(
                "time {} of {} · {} · click a bar or the timeline, ← → step",
                app.time_step(),
                p.schedule.makespan(),
                p.makespan_text()
            ),
            MUTED,
        ),
        None => ("no plan yet".to_string(), MUTED),
    }
}

/// Black or white, whichever reads better on `bg`.
fn ink_on(bg: Rgba) -> Rgba {
    let lum = 0.299 * bg.r + 0.587 * bg.g + 0.114 * bg.b;
    if lum > 0.6 {
        INK
    } else {
        Rgba::new(1.0, 1.0, 1.0, 1.0)
    }
}

/// The chart: lanes with the arms' names, time-step numbers, the bars
/// (coloured by block, labelled ↑ for a grasp and ↓ for a placing action
/// with the block's short name), the timeline's track.
pub(super) fn draw_schedule(fonts: &Fonts, app: &App, g: &GanttView) {
    let Some(plan) = &app.plan else { return };
    let ws = app.world.workspace();
    let f = g.font;
    for (a, lane) in g.lanes.iter().enumerate() {
        if a % 2 == 1 {
            fill(*lane, Rgba::rgb8(240, 236, 226));
        }
        let name = ws.arms().get(a).map_or("", |arm| arm.name.as_str());
        draw_circle(lane.x + f * 0.4, lane.centre().y, f * 0.3, c(arm_colour(a)));
        let t = fonts.fit(name, f, g.label_w - f * 1.1, false);
        fonts.text(
            &t,
            lane.x + f * 0.9,
            lane.centre().y + f * 0.36,
            f,
            INK,
            false,
        );
    }
    // Time-step numbers, as many as fit.
    let every = ((f * 2.2) / g.col_w).ceil().max(1.0) as usize;
    for t in (0..g.makespan).step_by(every) {
        let label = format!("{}", t + 1);
        let w = fonts.width(&label, f * 0.85, false);
        let x = g.x_of(t as f32 + 0.5) - w / 2.0;
        fonts.text(
            &label,
            x,
            g.ticks.bottom() - f * 0.35,
            f * 0.85,
            MUTED,
            false,
        );
    }
    for t in 0..=g.makespan {
        let x = g.x_of(t as f32);
        let top = g.ticks.bottom();
        let bottom = g.lanes.last().map_or(top, |l| l.bottom());
        line(Pt::new(x, top), Pt::new(x, bottom), 1.0, LINE);
    }
    let now = app.time_step();
    let current = app.current_steps();
    for b in &g.bars {
        let op = plan.executor.operations()[b.step];
        let blk = op.block().and_then(|b| ws.block(b));
        let colour = blk.map_or(STEEL, |k| Rgba::from_model(k.colour));
        let future = b.time >= now && !current.contains(&b.step);
        let bg = if future {
            colour.with_alpha(0.55)
        } else {
            colour
        };
        rounded(b.rect, 3.0, bg);
        if app.selected == Some(b.step) {
            outline(b.rect.inset(-2.0), 2.0, ACCENT);
        } else if current.contains(&b.step) {
            outline(b.rect.inset(-1.0), 2.0, INK);
        }
        let arrow = match op.kind() {
            ActionKind::PickUp | ActionKind::Unstack => "↑",
            ActionKind::Move => "→",
            _ => "↓",
        };
        // A move is labelled with the zone the arm arrives over.
        let name = match op.block() {
            Some(block) => block_label(&ws.block_name(block)),
            None => ws.zone_name(op.zone()),
        };
        let label = format!("{arrow}{name}");
        let size = (b.rect.h * 0.62).min(f);
        if fonts.width(&label, size, true) <= b.rect.w - 2.0 {
            fonts.centred(&label, b.rect, size, ink_on(colour), true);
        }
    }
    let tr = g.timeline;
    rounded(tr, tr.h / 2.0, LINE);
}

/// What moves: the time cursor over the lanes and the timeline's knob.
pub(super) fn draw_schedule_live(app: &App, ui: &Ui) {
    let Some(g) = &ui.gantt else { return };
    let x = g.x_of(app.time_now());
    let top = g.ticks.y + g.ticks.h * 0.5;
    let bottom = g.lanes.last().map_or(top, |l| l.bottom());
    line(Pt::new(x, top), Pt::new(x, bottom), 2.0, ACCENT);
    let tr = g.timeline;
    rounded(
        Rect::new(tr.x, tr.y, (x - tr.x).max(0.0), tr.h),
        tr.h / 2.0,
        ACCENT,
    );
    let r = tr.h * 1.3;
    draw_circle(x, tr.centre().y, r, c(Rgba::new(1.0, 1.0, 1.0, 1.0)));
    draw_circle(x, tr.centre().y, r - 2.0, c(ACCENT));
}

/// The header's text in the Compare view.
pub(super) fn compare_status(app: &App) -> (String, Rgba) {
    match app.comparison_progress() {
        Some((i, elapsed, cancelling)) => {
            let what = if cancelling { "cancelling" } else { "running" };
            let config = COMPARE_CONFIGS.get(i).copied().unwrap_or("");
            (
                format!(
                    "{what} {config} ({} of {}) · {:.1} s",
                    i + 1,
                    COMPARE_CONFIGS.len(),
                    elapsed.as_secs_f64()
                ),
                ACCENT,
            )
        }
        None if app.compare_rows.is_empty() => (
            format!(
                "extension 8's configurations and lama-first on the current state, {} s each",
                crate::gui::comparison::COMPARE_TIME.as_secs()
            ),
            MUTED,
        ),
        None => ("click a row to load its plan".to_string(), MUTED),
    }
}

/// The comparison table: a row per configuration, with bars of time,
/// expansions, cost and makespan scaled to each column's largest value.
pub(super) fn draw_compare(fonts: &Fonts, app: &App, ui: &Ui, cv: &CompareView) {
    let f = ui.layout.font * 0.85;
    let cols = cv.columns;
    let heads = [
        "configuration",
        "result",
        "time",
        "expanded",
        "cost",
        "makespan",
    ];
    for (i, h) in heads.iter().enumerate() {
        fonts.text(h, cols[i] + f * 0.3, cv.header.y + f * 1.2, f, MUTED, true);
    }
    line(
        Pt::new(cv.area.x, cv.header.bottom()),
        Pt::new(cv.area.right(), cv.header.bottom()),
        1.0,
        LINE,
    );
    let rows = &app.compare_rows;
    let max = |v: &dyn Fn(&crate::gui::comparison::CompareRow) -> f64| {
        rows.iter().map(v).fold(0.0, f64::max).max(1e-9)
    };
    let max_t = max(&|r| r.time.as_secs_f64());
    let max_e = max(&|r| r.expanded as f64);
    let max_c = max(&|r| r.cost.map_or(0.0, |c| c as f64));
    let max_m = max(&|r| r.makespan.map_or(0.0, |m| m as f64));
    let loaded = app.plan.as_ref().map(|p| p.config.as_str());
    for (i, rect) in cv.rows.iter().enumerate() {
        let y = rect.centre().y + f * 0.36;
        let Some(r) = rows.get(i) else {
            let running = app.is_comparing() && i == rows.len();
            let name = COMPARE_CONFIGS.get(i).copied().unwrap_or("");
            fonts.text(name, cols[0] + f * 0.3, y, f, MUTED, false);
            if running {
                fonts.text("running…", cols[1] + f * 0.3, y, f, ACCENT, false);
            }
            continue;
        };
        if loaded == Some(r.config.as_str()) && r.solution.is_some() {
            rounded(*rect, 4.0, ACCENT.with_alpha(0.14));
        }
        let name = fonts.fit(&r.config, f, cols[1] - cols[0] - f * 0.5, false);
        fonts.text(&name, cols[0] + f * 0.3, y, f, INK, false);
        let solved = r.solution.is_some();
        let status = fonts.fit(&r.status, f, cols[2] - cols[1] - f * 0.5, false);
        fonts.text(
            &status,
            cols[1] + f * 0.3,
            y,
            f,
            if solved { OK } else { ERROR },
            false,
        );
        draw_bars(fonts, r, *rect, &cols, [max_t, max_e, max_c, max_m], f);
    }
}

/// A row's four numbers, each over a bar scaled to its column's largest.
fn draw_bars(
    fonts: &Fonts,
    r: &crate::gui::comparison::CompareRow,
    rect: Rect,
    cols: &[f32; 7],
    max: [f64; 4],
    f: f32,
) {
    let y = rect.centre().y + f * 0.36;
    let [max_t, max_e, max_c, max_m] = max;
    let cells = [
        (
            r.time.as_secs_f64(),
            max_t,
            format!("{:.2} s", r.time.as_secs_f64()),
        ),
        (r.expanded as f64, max_e, r.expanded.to_string()),
        (
            r.cost.map_or(0.0, |c| c as f64),
            max_c,
            r.cost.map_or("–".into(), |c| c.to_string()),
        ),
        (
            r.makespan.map_or(0.0, |m| m as f64),
            max_m,
            r.makespan.map_or("–".into(), |m| m.to_string()),
        ),
    ];
    for (k, (v, m, text)) in cells.iter().enumerate() {
        let x0 = cols[k + 2] + f * 0.3;
        let w = (cols[k + 3] - cols[k + 2] - f * 0.6).max(1.0);
        let bar = Rect::new(
            x0,
            rect.y + rect.h * 0.2,
            (w * (v / m) as f32).max(1.0),
            rect.h * 0.6,
        );
        rounded(bar, 3.0, arm_colour(k).with_alpha(0.35));
        fonts.text(text, x0 + f * 0.2, y, f, INK, false);
    }
}
