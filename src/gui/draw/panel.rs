//! The information panel: planner, messages, arms, blocks, last action
//! and the plan. Its arm and block lines describe the world as the
//! picture shows it ([`App::shown_world`]), through [`arm_state`] and
//! [`block_line`].

use super::*;
use crate::gui::ui::{heading_h, LAST_LINES};

/// An arm's state in the panel: `holding block_a` or `free`; for a
/// two-gripper arm each gripper's, `left block_a, right free`, or
/// `both block_c` for a block that needs the whole hand.
pub fn arm_state(world: &World, arm: ArmId) -> String {
    let ws = world.workspace();
    if let Some([left, right]) = world.grippers(arm) {
        let g = |b: Option<BlockId>| b.map_or("free".to_string(), |b| ws.block_name(b));
        return match (left, right) {
            (Some(l), Some(r)) if l == r => format!("both {}", ws.block_name(l)),
            _ => format!("left {}, right {}", g(left), g(right)),
        };
    }
    match world.held(arm) {
        Some(b) => format!("holding {}", world.workspace().block_name(b)),
        None => "free".to_string(),
    }
}

/// The panel's line for the shared rail `r` of `ws`: its name and its arms
/// in their order along it, which they keep, and whether they travel:
/// `rail main, left to right: arm1, arm2`.
pub fn rail_line(ws: &workshop::world::Workspace, r: usize) -> String {
    let Some(rail) = ws.rails().get(r) else {
        return String::new();
    };
    let arms: Vec<String> = rail.arms.iter().map(|&a| ws.arm_name(a)).collect();
    format!(
        "rail {}, left to right: {}{}",
        rail.name,
        arms.join(", "),
        if ws.rail_travels(r) {
            " (they travel, never passing)"
        } else {
            " (never passing)"
        }
    )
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
            let best = match app.planning_found() {
                (_, Some(cost)) => format!(" · best cost {cost}"),
                (Some(b), None) => format!(" · cost ≥ {}", b.cost),
                (None, None) => String::new(),
            };
            let text = format!(
                "{spin} {} {:.1} s{best} · {} expanded",
                if cancelling {
                    "cancelling…"
                } else {
                    "planning…"
                },
                elapsed.as_secs_f64(),
                p.expanded
            );
            // Cut before the Cancel button beside it.
            let room = ui
                .widget(crate::gui::app::ButtonId::Cancel)
                .map_or(pa.w, |w| w.rect.x - pa.x - f * 0.4);
            let text = fonts.fit(&text, small, room, true);
            fonts.text(&text, pa.x, status_y, small, ACCENT, true);
        }
        None => {
            let done = app.exec.as_ref().is_some_and(|e| e.done);
            let (text, col) = match (&app.plan, app.is_executing()) {
                (_, true) if app.is_paused() => ("paused".to_string(), Rgba::rgb8(239, 108, 0)),
                (_, true) => ("executing…".to_string(), ACCENT),
                (Some(_), false) if done && app.goal.holds(&app.world) => {
                    ("goal reached".to_string(), OK)
                }
                (Some(_), false) if done => ("plan executed, goal not reached".to_string(), ERROR),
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

/// A section heading at the top of `r`; returns the y below it.
fn heading(fonts: &Fonts, r: Rect, f: f32, t: &str) -> f32 {
    let y = r.y + f * 0.5;
    fonts.text(t, r.x, y + f, f * 0.95, INK, true);
    line(
        Pt::new(r.x, y + f * 1.35),
        Pt::new(r.right(), y + f * 1.35),
        1.0,
        LINE,
    );
    r.y + heading_h(f)
}

/// Text sections of the information panel, top to bottom, in the places
/// [`crate::gui::ui::PanelLayout`] gives them.
pub(super) fn draw_panel(fonts: &Fonts, app: &App, ui: &Ui) {
    let l = &ui.layout;
    // The panel is the clear colour too; a rule separates it.
    line(
        Pt::new(l.panel.x, l.panel.y),
        Pt::new(l.panel.x, l.panel.bottom()),
        1.0,
        LINE,
    );
    // What the picture shows at this instant, not the model's state after
    // the step being animated.
    let shown = app.shown_world();
    draw_planner_status(fonts, app, ui);
    let p = &ui.panel;
    let f = l.font;
    let y = heading(fonts, p.messages, f, "Messages");
    let msg_lines = message_lines(fonts, app, p.small, p.messages.w, p.msg_lines);
    for (k, (t, col)) in msg_lines.iter().enumerate() {
        let baseline = y + k as f32 * p.line_h + p.small;
        fonts.text(t, p.messages.x, baseline, p.small, *col, *col == ERROR);
    }
    draw_arms(fonts, app, ui, &shown);
    draw_blocks(fonts, app, ui, &shown);
    draw_last_action(fonts, app, ui);
    draw_plan(fonts, app, ui);
}

/// Every arm's state and reach.
fn draw_arms(fonts: &Fonts, app: &App, ui: &Ui, shown: &World) {
    let p = &ui.panel;
    let (x, small) = (p.arms.x, p.small);
    let mut y = heading(fonts, p.arms, ui.layout.font, "Arms");
    let ws = app.world.workspace();
    for (i, arm) in ws.arms().iter().enumerate() {
        draw_circle(
            x + small * 0.4,
            y + small * 0.62,
            small * 0.35,
            c(arm_colour(i)),
        );
        let state = arm_state(shown, arm.id);
        let names: Vec<String> = arm.reach.iter().map(|z| ws.zone_name(*z)).collect();
        // Zones in a row as a range, so every arm's row fits the panel.
        let reach = reach_range(&arm.reach, &names).unwrap_or_else(|| names.join(", "));
        // A travelling arm says where it is and what a hop costs.
        let text = match (shown.over(arm.id), arm.travel) {
            (Some(z), Some(t)) => format!(
                "{}: {state}, over {}   (travels {reach}{})",
                arm.name,
                ws.zone_name(z),
                if t.hop_cost == 1 {
                    String::new()
                } else {
                    format!(", hop cost {}", t.hop_cost)
                }
            ),
            _ => format!("{}: {state}   (reaches {reach})", arm.name),
        };
        let t = fonts.fit(&text, small, p.arms.w - small * 1.2, false);
        fonts.text(&t, x + small * 1.1, y + small, small, INK, false);
        y += p.line_h;
    }
    // One line per shared rail: its name and the order of its arms.
    for r in 0..ws.rails().len() {
        let t = fonts.fit(&rail_line(ws, r), small, p.arms.w - small * 1.2, false);
        fonts.text(&t, x + small * 1.1, y + small, small, INK, false);
        y += p.line_h;
    }
}

/// Every block's position, in one or two columns.
fn draw_blocks(fonts: &Fonts, app: &App, ui: &Ui, shown: &World) {
    let p = &ui.panel;
    let y = heading(fonts, p.blocks, ui.layout.font, "Blocks");
    let bl = p.small * 0.95;
    let blh = bl * 1.32;
    let cw = p.blocks.w / p.block_cols as f32;
    for (i, b) in app.world.workspace().blocks().iter().enumerate() {
        let (r, col) = (i % p.block_rows, i / p.block_rows);
        let bx = p.blocks.x + col as f32 * cw;
        let by = y + r as f32 * blh;
        let sw = bl * 0.8;
        fill(
            Rect::new(bx, by + bl * 0.15, sw, sw),
            Rgba::from_model(b.colour),
        );
        let t = fonts.fit(&block_line(shown, b.id), bl, cw - sw - bl * 0.8, false);
        fonts.text(&t, bx + sw + bl * 0.4, by + bl * 0.95, bl, INK, false);
    }
}

/// The last action executed, and the last problem.pddl written.
fn draw_last_action(fonts: &Fonts, app: &App, ui: &Ui) {
    let p = &ui.panel;
    let (x, w, small) = (p.last.x, p.last.w, p.small);
    let mut y = heading(fonts, p.last, ui.layout.font, "Last action");
    let text = app.last_action.as_deref().unwrap_or("none yet");
    let mut lines = fonts.wrap(text, small, w, false);
    if lines.len() > LAST_LINES {
        lines.truncate(LAST_LINES);
        if let Some(last) = lines.last_mut() {
            *last = fonts.fit(&format!("{last} …"), small, w, false);
        }
    }
    for t in &lines {
        fonts.text(t, x, y + small, small, INK, false);
        y += p.line_h;
    }
    if let Some(path) = &app.last_extract {
        let y = p.last.bottom() - p.line_h;
        let t = fonts.fit(
            &format!("problem.pddl: {}", path.display()),
            small,
            w,
            false,
        );
        fonts.text(&t, x, y + small, small, MUTED, false);
    }
}

/// The plan's statistics and its rows, scrolled as the layout says.
fn draw_plan(fonts: &Fonts, app: &App, ui: &Ui) {
    let p = &ui.panel;
    let (x, w, small, lh) = (p.plan.x, p.plan.w, p.small, p.line_h);
    let mut y = heading(fonts, p.plan, ui.layout.font, "Plan");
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
    let total = plan.plan.len();
    let shown_to = (p.first + p.rows).min(total);
    let q = &plan.quality;
    let planned = if q.searching {
        format!(
            "found after {:.1} s, searching on for cheaper",
            st.total_time.as_secs_f64()
        )
    } else {
        format!(
            "planned in {:.3} s · {} expanded",
            st.total_time.as_secs_f64(),
            st.expanded
        )
    };
    let quality: Vec<String> = [q.bound_text(plan.cost), q.history_text()]
        .into_iter()
        .filter(|t| !t.is_empty())
        .collect();
    let stats = [
        format!("backend {} · {}", plan.backend.name(), plan.config),
        format!(
            "length {} · cost {} · {}",
            total,
            plan.cost,
            plan.makespan_text(),
        ),
        format!(
            "{planned} · rows {}–{} of {total} (wheel, PgUp/PgDn)",
            (p.first + 1).min(total),
            shown_to,
        ),
        quality.join(" · "),
    ];
    for s in &stats {
        let t = fonts.fit(s, small, w, false);
        fonts.text(&t, x, y + small, small, MUTED, false);
        y += lh;
    }
    draw_plan_rows(fonts, app, plan, ui);
}

/// The rows of the plan shown in the panel's list (as scrolled), the
/// executing steps and the selected one highlighted, the executed ones
/// muted.
fn draw_plan_rows(fonts: &Fonts, app: &App, plan: &crate::gui::app::PlanInfo, ui: &Ui) {
    let p = &ui.panel;
    let (x, w, small, lh) = (p.plan.x, p.plan.w, p.small, p.line_h);
    let current = app.current_steps();
    let next = app.exec.as_ref().map(|e| e.next);
    let schedule = &plan.schedule;
    let mut y = p.list.y;
    for (i, step) in plan
        .plan
        .steps
        .iter()
        .enumerate()
        .skip(p.first)
        .take(p.rows)
    {
        let is_cur = current.contains(&i);
        let is_sel = app.selected == Some(i);
        let is_done = next.is_some_and(|n| schedule.time_of[i] < n) && !is_cur;
        let r = Rect::new(x - 4.0, y + 1.0, w + 8.0, lh - 1.0);
        if is_cur || is_sel {
            rounded(r, 4.0, ACCENT.with_alpha(if is_sel { 0.26 } else { 0.16 }));
            fill(Rect::new(r.x, r.y, 3.0, r.h), ACCENT);
        }
        let col = if is_cur || is_sel {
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

#[cfg(test)]
mod tests {
    use super::rail_line;
    use workshop::scenario::Scenario;

    fn load(name: &str) -> Scenario {
        Scenario::load(format!(
            "{}/scenarios/{name}.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap()
    }

    #[test]
    fn the_panel_names_each_rail_and_the_order_of_its_arms() {
        let s = load("rail-shuttle");
        assert_eq!(
            rail_line(s.workspace(), 0),
            "rail main, left to right: arm1, arm2 (never passing)"
        );
        let s = load("travel-rail");
        assert_eq!(s.workspace().rails().len(), 1);
        assert!(
            rail_line(s.workspace(), 0).ends_with("(they travel, never passing)"),
            "{}",
            rail_line(s.workspace(), 0)
        );
        assert_eq!(rail_line(load("two-grippers").workspace(), 0), "");
    }
}
