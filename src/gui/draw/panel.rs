//! The information panel: planner, messages, arms, blocks, last action
//! and the plan. Its arm and block lines describe the world as the
//! picture shows it ([`App::shown_world`]), through [`arm_state`] and
//! [`block_line`].

use super::*;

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

/// "table1–table3" when `reach` is three or more zones in a row (by
/// index), in order; `None` otherwise. `names` are the zones' names.
pub(super) fn reach_range(reach: &[workshop::world::ZoneId], names: &[String]) -> Option<String> {
    let contiguous = reach.windows(2).all(|p| p[1].index() == p[0].index() + 1);
    match (names.first(), names.last()) {
        (Some(first), Some(last)) if reach.len() >= 3 && contiguous => {
            Some(format!("{first}–{last}"))
        }
        _ => None,
    }
}

/// The planner heading and its status row (above the info area, beside
/// the Cancel button): planning progress, or the plan's state.
fn draw_planner_status(fonts: &Fonts, app: &App, ui: &Ui) {
    let f = ui.layout.font;
    let small = f * 0.82;
    let pa = ui.planner_area;
    fonts.text("Planner", pa.x, pa.y + f * 1.1, f, INK, true);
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
}

/// The Messages section's lines: whole messages (at most three lines
/// each), newest last, within `max` lines; the newest one alone, cut, if
/// even it is too long. Errors are red and bold, and wrapped as such.
fn message_lines(fonts: &Fonts, app: &App, small: f32, w: f32, max: usize) -> Vec<(String, Rgba)> {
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
        if msg_lines.len() + lines.len() > max {
            if msg_lines.is_empty() {
                lines.truncate(max);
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
    msg_lines
}

/// Text sections of the information panel, top to bottom.
pub(super) fn draw_panel(fonts: &Fonts, app: &App, ui: &Ui) {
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
    draw_planner_status(fonts, app, ui);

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
    let msg_lines = message_lines(fonts, app, small, w, max_msg_lines);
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
