//! The goal view (goal towers on small tables, the tray) and the block
//! being dragged onto it.

use super::*;

/// The area under the workspace: its background, the status after the
/// view tabs, then the view chosen (goal, schedule or comparison).
pub(super) fn draw_goal(fonts: &Fonts, app: &App, ui: &Ui) {
    let l = &ui.layout;
    fill(l.goal, GOAL_BG);
    line(
        Pt::new(l.goal.x, l.goal.y),
        Pt::new(l.goal.right(), l.goal.y),
        1.0,
        LINE,
    );
    let f = l.font;
    let (status, colour) = match app.view {
        View::Goal => goal_status(app),
        View::Schedule => schedule_status(app),
        View::Compare => compare_status(app),
    };
    // After the last tab.
    let tabs_end = ui
        .widgets
        .iter()
        .filter(|w| matches!(w.id, ButtonId::View(_)))
        .map(|w| w.rect.right())
        .fold(l.goal_header.x, f32::max);
    let right_end = ui
        .widgets
        .iter()
        .filter(|w| l.goal_header.contains(w.rect.centre()) && !matches!(w.id, ButtonId::View(_)))
        .map(|w| w.rect.x)
        .fold(l.goal_header.right(), f32::min);
    let t = fonts.fit(&status, f * 0.85, right_end - tabs_end - f * 1.6, false);
    fonts.text(
        &t,
        tabs_end + f * 0.8,
        l.goal_header.centre().y + f * 0.3,
        f * 0.85,
        colour,
        false,
    );
    match (app.view, &ui.gantt, &ui.compare) {
        (View::Schedule, Some(g), _) => draw_schedule(fonts, app, g),
        (View::Schedule, None, _) => {
            fonts.text(
                "no plan yet: press Plan (P), then the schedule shows here",
                l.goal_scene.x + f,
                l.goal_scene.y + f * 2.0,
                f * 0.9,
                MUTED,
                false,
            );
        }
        (View::Compare, _, Some(cv)) => draw_compare(fonts, app, ui, cv),
        _ => draw_goal_scene(fonts, app, ui),
    }
    fonts.flush();
}

/// The goal view's status: reached, or how many relations are to go.
fn goal_status(app: &App) -> (String, Rgba) {
    let shown = app.shown_world();
    if app.define_goal {
        ("drag blocks to define the goal".to_string(), ACCENT)
    } else if app.goal.is_empty() {
        ("empty: any arrangement".to_string(), MUTED)
    } else if app.goal.holds(&shown) {
        ("reached".to_string(), OK)
    } else {
        let n = app.goal.unsatisfied(&shown).len();
        (
            format!("{n} of {} relations to go", app.goal.relations.len()),
            MUTED,
        )
    }
}

/// The goal towers on small tables and the tray.
fn draw_goal_scene(fonts: &Fonts, app: &App, ui: &Ui) {
    let l = &ui.layout;
    let ws = app.world.workspace();
    let gv = &ui.goal;
    let geo = &gv.geo;
    let f = l.font;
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

/// The block being dragged in the goal view, and the drop target under
/// it: over everything, and never cached (it follows the mouse).
pub(super) fn draw_drag(fonts: &Fonts, app: &App, ui: &Ui, mouse: Pt) {
    let ws = app.world.workspace();
    let gv = &ui.goal;
    let geo = &gv.geo;
    let tray = gv.tray.inset(ui.layout.font * 0.35);
    // The dragged block follows the mouse; the target under it is lit.
    if let Some(b) = app.drag {
        if let Some(t) = ui.drop_target(b, mouse) {
            let hl = match t {
                crate::gui::goal_edit::DropTarget::Block(x) => gv
                    .blocks
                    .iter()
                    .find(|(y, ..)| *y == x)
                    .map(|(_, r, _)| r.inset(-3.0)),
                crate::gui::goal_edit::DropTarget::Tray => Some(tray),
                crate::gui::goal_edit::DropTarget::Zone(z) => geo.columns.get(z.index()).copied(),
                crate::gui::goal_edit::DropTarget::AnyZone => {
                    gv.any_column.and_then(|i| geo.columns.get(i).copied())
                }
            };
            if let Some(r) = hl {
                outline(r, 2.0, ACCENT);
            }
        }
        if let Some(blk) = ws.block(b) {
            let side = geo.unit * crate::gui::layout::size_factor(blk.size, geo.max_size);
            draw_block(fonts, blk, Rect::centred(mouse, side, side), 0.85, None);
        }
    }
}
