//! The widgets of one frame and input mapping, as pure data.
//!
//! [`Ui::build`] turns the app state and the window [`Layout`] into the
//! list of buttons (with labels, shortcuts, enabled and active flags), the
//! speed slider, an open menu, the workspace scene geometry and the goal
//! view with its towers, tray and drop targets. Drawing and hit testing
//! both read this one value, so what is drawn is what is clicked; input
//! ([`Ui::pointer_down`], [`Ui::pointer_up`], [`shortcut`]) becomes
//! [`UiEvent`]s for [`App::handle`]. No macroquad here.
//!
//! Button widths are estimated from the label length (DejaVu Sans averages
//! about 0.56 em per character); the toolbar shrinks its font when the
//! window is too narrow for all the buttons.

use workshop::world::BlockId;
use workshop::world::ZoneId;

use super::app::{App, ButtonId, Menu, UiEvent, View, MAX_SPEED, MENU_ROWS, MIN_SPEED};
use super::gantt::GanttView;
use super::geom::{Pt, Rect};
use super::goal_edit::{DropTarget, GoalDraft};
use super::layout::{self, Layout, SceneGeometry};
use super::planning::{Backend, Objective, CONFIGS};

/// Average advance of a DejaVu Sans character, in em.
pub const CHAR_EM: f32 = 0.56;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WidgetKind {
    Button,
    /// A choice among several (backend): `active` marks the chosen one.
    Choice,
    /// Opens a menu; shows the current value.
    Dropdown,
    MenuEntry,
    /// A bar of the Gantt chart, drawn by the chart.
    Bar,
    /// A row of a table (the plan list, the comparison), drawn by its
    /// section.
    Row,
}

/// One clickable thing.
#[derive(Clone, Debug, PartialEq)]
pub struct Widget {
    pub id: ButtonId,
    pub rect: Rect,
    pub label: String,
    /// The keyboard shortcut, as shown on the key cap.
    pub key: Option<&'static str>,
    pub enabled: bool,
    pub active: bool,
    pub kind: WidgetKind,
    /// Font size of the label.
    pub font: f32,
}

/// An open menu: its frame and entries.
#[derive(Clone, Debug, PartialEq)]
pub struct MenuView {
    pub rect: Rect,
    pub title: String,
    pub entries: Vec<Widget>,
}

/// The goal view's geometry: goal towers, tray and drop targets.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalView {
    pub geo: SceneGeometry,
    /// The column of towers whose zone the goal leaves open.
    pub any_column: Option<usize>,
    /// Every block the goal places, with its rectangle and whether its goal
    /// relation (to what is under it) already holds in the world.
    pub blocks: Vec<(BlockId, Rect, bool)>,
    pub tray: Rect,
    pub tray_blocks: Vec<(BlockId, Rect)>,
}

/// Everything of one frame that is clicked or drawn at a computed place.
#[derive(Clone, Debug, PartialEq)]
pub struct Ui {
    pub layout: Layout,
    pub widgets: Vec<Widget>,
    /// The speed slider's track, and its label area before it.
    pub slider: Rect,
    pub menu: Option<MenuView>,
    pub scene: SceneGeometry,
    pub goal: GoalView,
    /// The heading row of the planner section in the panel.
    pub planner_area: Rect,
    /// The panel below the planner widgets, for the text sections.
    pub info_area: Rect,
    /// The text sections of the panel.
    pub panel: PanelLayout,
    /// The Gantt chart, in the Schedule view with a plan.
    pub gantt: Option<GanttView>,
    /// The comparison table, in the Compare view.
    pub compare: Option<CompareView>,
}

fn text_w(label: &str, font: f32) -> f32 {
    label.chars().count() as f32 * font * CHAR_EM
}

impl Ui {
    pub fn build(app: &App, layout: &Layout) -> Ui {
        let l = layout.clone();
        let font = l.font;
        let mut widgets = Vec::new();
        let slider = toolbar(app, &l, &mut widgets);
        let (planner_area, info_area) = planner_widgets(app, &l, &mut widgets);
        goal_header(app, &l, &mut widgets);
        let menu = app.menu.map(|m| menu_view(app, &l, &widgets, m));
        let panel = panel_layout(app, info_area, font);
        plan_rows(app, &panel, &mut widgets);
        let gantt = match (&app.plan, app.view) {
            (Some(plan), View::Schedule) => {
                let g = GanttView::new(
                    l.goal_scene.inset(font * 0.6),
                    plan,
                    app.world.workspace().arms().len(),
                    font * 0.85,
                );
                widgets.extend(g.bars.iter().map(|b| Widget {
                    id: ButtonId::Bar(b.step),
                    rect: b.rect,
                    label: String::new(),
                    key: None,
                    enabled: true,
                    active: app.selected == Some(b.step),
                    kind: WidgetKind::Bar,
                    font,
                }));
                Some(g)
            }
            _ => None,
        };
        let compare = (app.view == View::Compare).then(|| compare_view(app, &l, &mut widgets));
        let ws = app.world.workspace();
        let scene = SceneGeometry::new(
            l.workspace,
            ws.zones().len(),
            app.capacity(),
            ws,
            true,
            font,
        );
        let goal = goal_view(app, &l);
        Ui {
            layout: l,
            widgets,
            slider,
            menu,
            scene,
            goal,
            planner_area,
            info_area,
            panel,
            gantt,
            compare,
        }
    }

    /// The button under `p`, menus first.
    pub fn hit(&self, p: Pt) -> Option<ButtonId> {
        if let Some(m) = &self.menu {
            return Some(
                m.entries
                    .iter()
                    .find(|e| e.rect.contains(p))
                    .map_or(ButtonId::CloseMenu, |e| e.id),
            );
        }
        self.widgets
            .iter()
            // A disabled choice still answers, so that clicking it can say
            // why it is disabled.
            .find(|w| (w.enabled || w.kind == WidgetKind::Choice) && w.rect.contains(p))
            .map(|w| w.id)
    }

    /// The widget with `id`, if shown.
    pub fn widget(&self, id: ButtonId) -> Option<&Widget> {
        self.widgets.iter().find(|w| w.id == id)
    }

    /// The slider value at x.
    pub fn speed_at(&self, x: f32) -> f32 {
        let f = ((x - self.slider.x) / self.slider.w.max(1.0)).clamp(0.0, 1.0);
        MIN_SPEED * (MAX_SPEED / MIN_SPEED).powf(f)
    }

    /// Where the slider's knob is for `speed`, as a fraction of the track.
    pub fn slider_fraction(speed: f32) -> f32 {
        ((speed / MIN_SPEED).ln() / (MAX_SPEED / MIN_SPEED).ln()).clamp(0.0, 1.0)
    }

    /// A mouse press at `p`: a button, the slider, or picking up a goal
    /// block.
    pub fn pointer_down(&self, app: &App, p: Pt) -> Option<UiEvent> {
        if let Some(id) = self.hit(p) {
            return Some(UiEvent::Press(id));
        }
        if self.slider.inset(-6.0).contains(p) {
            return Some(UiEvent::SetSpeed(self.speed_at(p.x)));
        }
        if let Some(t) = self.timeline_at(p) {
            return Some(UiEvent::Seek(t));
        }
        if app.define_goal {
            let hit = self
                .goal
                .blocks
                .iter()
                .map(|(b, r, _)| (*b, *r))
                .chain(self.goal.tray_blocks.iter().copied())
                .find(|(_, r)| r.contains(p));
            if let Some((b, _)) = hit {
                return Some(UiEvent::Drag(b));
            }
        }
        None
    }

    /// The time step boundary of a click or drag at `p` on the timeline.
    pub fn timeline_at(&self, p: Pt) -> Option<usize> {
        let g = self.gantt.as_ref()?;
        g.timeline_hit().contains(p).then(|| g.time_at(p.x))
    }

    /// The mouse wheel at `p` (`down` when turned towards the user): the
    /// open menu, or the plan list under the pointer, scrolls.
    pub fn wheel(&self, app: &App, p: Pt, down: bool) -> Option<UiEvent> {
        let d: i32 = if down { 1 } else { -1 };
        if app.menu.is_some() {
            return Some(UiEvent::ScrollMenu(d));
        }
        (self.panel.list.contains(p) && app.plan.is_some()).then(|| self.scroll_plan(3 * d as i64))
    }

    fn scroll_plan(&self, rows: i64) -> UiEvent {
        UiEvent::ScrollPlanTo((self.panel.first as i64 + rows).max(0) as usize)
    }

    /// A key, with the keys whose meaning depends on the frame's layout
    /// (page up/down scroll the plan list by what it shows; left/right
    /// move the timeline by one time step); the rest as [`shortcut`].
    pub fn key(&self, app: &App, key: Key) -> Option<UiEvent> {
        if app.typing.is_some() || app.menu.is_some() {
            return shortcut(app, key);
        }
        let page = self.panel.rows.max(1) as i64;
        match (key, &app.plan) {
            (Key::PageDown, Some(_)) => Some(self.scroll_plan(page)),
            (Key::PageUp, Some(_)) => Some(self.scroll_plan(-page)),
            (Key::Right, Some(_)) => Some(UiEvent::Seek(app.time_step() + 1)),
            (Key::Left, Some(_)) => Some(UiEvent::Seek(app.time_step().saturating_sub(1))),
            _ => shortcut(app, key),
        }
    }

    /// A mouse release at `p`: drops a dragged block.
    pub fn pointer_up(&self, app: &App, p: Pt) -> Option<UiEvent> {
        let dragged = app.drag?;
        Some(match self.drop_target(dragged, p) {
            Some(t) => UiEvent::Drop(t),
            None => UiEvent::CancelDrag,
        })
    }

    /// What a block dropped at `p` lands on.
    pub fn drop_target(&self, dragged: BlockId, p: Pt) -> Option<DropTarget> {
        if self.goal.tray.contains(p) {
            return Some(DropTarget::Tray);
        }
        if let Some((b, _, _)) = self
            .goal
            .blocks
            .iter()
            .find(|(b, r, _)| *b != dragged && r.inset(-2.0).contains(p))
        {
            return Some(DropTarget::Block(*b));
        }
        let col = self.goal.geo.column_at(p)?;
        Some(if Some(col) == self.goal.any_column {
            DropTarget::AnyZone
        } else {
            DropTarget::Zone(ZoneId(col as u32))
        })
    }
}

trait UnionRows {
    fn union_rows(&self, other: &Rect) -> Rect;
}

impl UnionRows for Rect {
    /// The rectangle from this one's top to `other`'s bottom.
    fn union_rows(&self, other: &Rect) -> Rect {
        Rect::new(self.x, self.y, self.w, other.bottom() - self.y)
    }
}

fn widget_rect(widgets: &[Widget], id: ButtonId) -> Rect {
    widgets
        .iter()
        .find(|w| w.id == id)
        .map_or(Rect::new(0.0, 0.0, 0.0, 0.0), |w| w.rect)
}

/// A plain button.
fn button(id: ButtonId, rect: Rect, label: &str, key: Option<&'static str>, font: f32) -> Widget {
    Widget {
        id,
        rect,
        label: label.to_string(),
        key,
        enabled: true,
        active: false,
        kind: WidgetKind::Button,
        font,
    }
}

/// A toolbar button: id, label, key, enabled, active.
type Tool = (ButtonId, &'static str, &'static str, bool, bool);

/// The toolbar's buttons, in order, with their state.
fn tools(app: &App) -> [Tool; 9] {
    let executing = app.is_executing();
    let has_plan = app.plan.is_some();
    let pause_label = if app.is_paused() { "Resume" } else { "Pause" };
    [
        (ButtonId::Extract, "Extract Initial State", "E", true, false),
        (
            ButtonId::DefineGoal,
            "Define Goal",
            "G",
            true,
            app.define_goal,
        ),
        (ButtonId::Plan, "Plan", "P", true, app.is_planning()),
        (
            ButtonId::Execute,
            "Execute Plan",
            "X",
            has_plan,
            executing && !app.is_paused(),
        ),
        (
            ButtonId::Pause,
            pause_label,
            "Space",
            executing,
            app.is_paused(),
        ),
        (ButtonId::Step, "Step", "S", has_plan, false),
        (ButtonId::Reset, "Reset", "R", true, false),
        (
            ButtonId::Load,
            "Load Scenario",
            "L",
            true,
            app.menu == Some(Menu::Scenarios),
        ),
        (
            ButtonId::LoadPlan,
            "Load Plan",
            "O",
            true,
            app.menu == Some(Menu::Plans),
        ),
    ]
}

/// The toolbar's buttons and the speed controls; returns the slider's
/// track.
fn toolbar(app: &App, l: &Layout, widgets: &mut Vec<Widget>) -> Rect {
    let font = l.font;
    let tools = tools(app);
    let slider_w = (l.toolbar.w * 0.16).clamp(90.0, 220.0);
    let gap = (font * 0.45).round();
    let pad = font * 0.8;
    // The right end holds "speed N×", the - button, the slider, the +
    // button.
    let speed_label_w = text_w("speed 8.00×", font * 0.8) + gap;
    let right_w = speed_label_w + slider_w + font * 4.6 + gap * 2.0;
    let avail = l.toolbar.w - right_w - gap * (tools.len() as f32 + 1.0);
    let need: f32 = tools
        .iter()
        .map(|(_, label, key, ..)| {
            text_w(label, font) + text_w(key, font * 0.8) + pad * 2.0 + font * 0.6
        })
        .sum();
    let tf = if need > avail {
        font * (avail / need).max(0.55)
    } else {
        font
    };
    let bh = (l.toolbar.h - gap * 2.0).max(tf * 1.6);
    let mut x = l.toolbar.x + gap;
    for (id, label, key, enabled, active) in tools {
        let w = text_w(label, tf) + text_w(key, tf * 0.8) + pad * 2.0 * (tf / font) + tf * 0.6;
        let rect = Rect::new(
            x.round(),
            (l.toolbar.y + gap).round(),
            w.round(),
            bh.round(),
        );
        widgets.push(Widget {
            enabled,
            active,
            ..button(id, rect, label, Some(key), tf)
        });
        x += w + gap;
    }
    let slider = Rect::new(
        l.toolbar.right() - slider_w - gap - font * 1.6,
        l.toolbar.y + l.toolbar.h * 0.5 - font * 0.35,
        slider_w,
        font * 0.7,
    );
    let minus = Rect::new(slider.x - font * 1.9, l.toolbar.y + gap, font * 1.5, bh);
    let plus = Rect::new(
        slider.right() + font * 0.4,
        l.toolbar.y + gap,
        font * 1.5,
        bh,
    );
    // The label is the key.
    widgets.push(button(ButtonId::SpeedDown, minus, "-", None, tf));
    widgets.push(button(ButtonId::SpeedUp, plus, "+", None, tf));
    slider
}

/// The planner section at the top of the panel: backends, configuration
/// and objective, and Cancel while planning. Returns the section's area
/// (heading to status row) and the panel's area below it.
fn planner_widgets(app: &App, l: &Layout, widgets: &mut Vec<Widget>) -> (Rect, Rect) {
    let font = l.font;
    let gap = (font * 0.45).round();
    let p = l.panel.inset(font * 0.6);
    let row = (font * 1.9).round();
    let (heading, rest) = p.split_top(font * 1.6);
    let (backend_row, rest) = rest.split_top(row + gap);
    let half = (backend_row.w - gap) / 2.0;
    for (i, be) in crate::gui::planning::OFFERED.into_iter().enumerate() {
        let missing = app.backends().unavailable(be).is_some();
        let rect = Rect::new(
            backend_row.x + i as f32 * (half + gap),
            backend_row.y,
            half,
            row,
        );
        widgets.push(Widget {
            enabled: !missing,
            active: app.backend == be,
            kind: WidgetKind::Choice,
            ..button(ButtonId::Backend(be), rect, be.name(), None, font * 0.9)
        });
    }
    let (config_row, rest) = rest.split_top(row + gap);
    let objective_w = (text_w("makespan", font * 0.9) + text_w("M", font * 0.72) + font * 2.4)
        .min(config_row.w * 0.4)
        .round();
    widgets.push(Widget {
        active: app.menu == Some(Menu::Configs),
        kind: WidgetKind::Dropdown,
        ..button(
            ButtonId::Configs,
            Rect::new(
                config_row.x,
                config_row.y,
                config_row.w - objective_w - gap,
                row,
            ),
            app.config_text(),
            Some("K"),
            font * 0.9,
        )
    });
    widgets.push(Widget {
        active: app.objective == Objective::Makespan,
        kind: WidgetKind::Choice,
        ..button(
            ButtonId::Objective,
            Rect::new(
                config_row.right() - objective_w,
                config_row.y,
                objective_w,
                row,
            ),
            app.objective.name(),
            Some("M"),
            font * 0.9,
        )
    });
    let (status_row, info_area) = rest.split_top(row + gap);
    if app.is_planning() {
        let w = text_w("Cancel", font) + font * 2.8;
        widgets.push(Widget {
            enabled: !app.planning_progress().is_some_and(|p| p.2),
            ..button(
                ButtonId::Cancel,
                Rect::new(status_row.right() - w, status_row.y, w, row),
                "Cancel",
                Some("C"),
                font * 0.9,
            )
        });
    }
    (heading.union_rows(&status_row), info_area)
}

/// The goal view's header: the view tabs on the left; on the right the
/// Define Goal buttons, or the comparison's Compare / Cancel.
fn goal_header(app: &App, l: &Layout, widgets: &mut Vec<Widget>) {
    let font = l.font;
    let gap = (font * 0.45).round();
    let h = l.goal_header;
    let y = h.y + gap * 0.8;
    let bh = h.h - gap * 1.6;
    let mut x = h.x + gap;
    for (v, label, key) in [
        (View::Goal, "Goal", None),
        (View::Schedule, "Schedule", Some("T")),
        (View::Compare, "Compare", Some("V")),
    ] {
        let w =
            text_w(label, font * 0.9) + key.map_or(0.0, |k| text_w(k, font * 0.72)) + font * 2.2;
        widgets.push(Widget {
            active: app.view == v,
            kind: WidgetKind::Choice,
            ..button(
                ButtonId::View(v),
                Rect::new(x, y, w, bh),
                label,
                key,
                font * 0.9,
            )
        });
        x += w + gap * 0.5;
    }
    let right: Vec<(ButtonId, &str, Option<&'static str>, bool)> = if app.define_goal {
        vec![
            (ButtonId::DefineGoal, "Done", None, true),
            (ButtonId::GoalFromState, "Use current state", None, true),
            (ButtonId::ClearGoal, "Clear goal", None, true),
        ]
    } else if app.view == View::Compare {
        match app.comparison_progress() {
            Some((_, _, cancelling)) => {
                vec![(ButtonId::CancelCompare, "Cancel", None, !cancelling)]
            }
            None => vec![(ButtonId::Compare, "Run comparison", Some("V"), true)],
        }
    } else {
        Vec::new()
    };
    let mut x = h.right() - gap;
    for (id, label, key, enabled) in right {
        let w = text_w(label, font * 0.9)
            + key.map_or(0.0, |k| text_w(k, font * 0.72))
            + font * if key.is_some() { 2.6 } else { 1.6 };
        x -= w;
        widgets.push(Widget {
            enabled,
            ..button(id, Rect::new(x, y, w, bh), label, key, font * 0.9)
        });
        x -= gap;
    }
}

/// Menu `m`'s title, entry labels and the widget it opens under.
fn menu_entries(app: &App, widgets: &[Widget], m: Menu) -> (&'static str, Vec<String>, Rect) {
    match m {
        Menu::Scenarios => (
            "Load scenario",
            app.scenarios.iter().map(|s| s.name.clone()).collect(),
            widget_rect(widgets, ButtonId::Load),
        ),
        Menu::Configs => (
            "Search configuration",
            CONFIGS
                .iter()
                .map(|c| c.to_string())
                .chain([match &app.typing {
                    Some(t) => format!("› {t}▏ (Enter)"),
                    None => "type a configuration…".to_string(),
                }])
                .collect(),
            widget_rect(widgets, ButtonId::Configs),
        ),
        Menu::Plans => (
            if app.plan_files.is_empty() {
                "Load plan: no *.plan or sas_plan files next to the scenario or here"
            } else {
                "Load plan"
            },
            app.plan_files.iter().map(|s| s.name.clone()).collect(),
            widget_rect(widgets, ButtonId::LoadPlan),
        ),
    }
}

/// Menu `m`, open under the widget that opened it.
fn menu_view(app: &App, l: &Layout, widgets: &[Widget], m: Menu) -> MenuView {
    let font = l.font;
    let gap = (font * 0.45).round();
    let (title, mut labels, anchor) = menu_entries(app, widgets, m);
    // Long menus show MENU_ROWS entries from `menu_scroll`, and say which.
    let total = labels.len();
    let first = app.menu_scroll.min(total.saturating_sub(MENU_ROWS));
    let title = if total > MENU_ROWS {
        format!(
            "{title} ({}–{} of {total}, ↑↓ or wheel)",
            first + 1,
            (first + MENU_ROWS).min(total)
        )
    } else {
        title.to_string()
    };
    labels = labels.into_iter().skip(first).take(MENU_ROWS).collect();
    let eh = (font * 1.7).round();
    let w = labels
        .iter()
        .map(|s| text_w(s, font) + font * 3.5)
        .fold(text_w(&title, font) + font * 2.0, f32::max)
        .min(l.window.w - 8.0);
    let h = eh * (labels.len() as f32 + 1.0) + gap * 2.0;
    let x = anchor.x.min(l.window.w - w - 4.0).max(4.0);
    let y = (anchor.bottom() + 2.0).min((l.window.h - h).max(0.0));
    let entries = labels
        .into_iter()
        .enumerate()
        .map(|(row, label)| {
            let i = first + row;
            let rect = Rect::new(
                x + gap,
                y + gap + eh * (row as f32 + 1.0),
                w - 2.0 * gap,
                eh,
            );
            Widget {
                active: match m {
                    Menu::Scenarios => app.scenarios[i].name == app.scenario.name,
                    Menu::Configs if i == CONFIGS.len() => app.typing.is_some(),
                    Menu::Configs => i == app.config && app.custom_config.is_none(),
                    Menu::Plans => false,
                },
                kind: WidgetKind::MenuEntry,
                ..button(menu_entry(m, i), rect, &label, None, font)
            }
        })
        .collect();
    MenuView {
        rect: Rect::new(x, y, w, h),
        title,
        entries,
    }
}

/// The most lines the Last action section shows.
pub const LAST_LINES: usize = 2;
/// The fewest plan rows the panel keeps room for, shrinking Messages.
pub const PLAN_ROWS: usize = 6;

/// The information panel's text sections, top to bottom, each rectangle
/// with its heading. The sizes depend only on counts (arms, blocks, plan
/// steps) and the font, so that hit testing and scrolling know where the
/// plan's rows are without measuring text.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelLayout {
    pub messages: Rect,
    pub msg_lines: usize,
    pub arms: Rect,
    pub blocks: Rect,
    pub block_cols: usize,
    pub block_rows: usize,
    pub last: Rect,
    /// The Plan heading and statistics.
    pub plan: Rect,
    /// The plan's rows.
    pub list: Rect,
    /// How many rows fit the list, and the first one shown.
    pub rows: usize,
    pub first: usize,
    /// The height of a text line (and of a plan row).
    pub line_h: f32,
    /// The font of the text lines.
    pub small: f32,
}

/// The height of a section heading.
pub fn heading_h(font: f32) -> f32 {
    font * 2.25
}

fn panel_layout(app: &App, area: Rect, f: f32) -> PanelLayout {
    let small = f * 0.82;
    let lh = small * 1.38;
    let hh = heading_h(f);
    let ws = app.world.workspace();
    let n_blocks = ws.blocks().len();
    let block_cols = if n_blocks > 6 { 2 } else { 1 };
    let block_rows = n_blocks.div_ceil(block_cols);
    let blh = small * 0.95 * 1.32;
    // A row per arm and one per shared rail.
    let arms_h = hh + (ws.arms().len() + ws.rails().len()) as f32 * lh;
    let blocks_h = hh + block_rows as f32 * blh;
    let last_h = hh + (LAST_LINES + usize::from(app.last_extract.is_some())) as f32 * lh;
    let (plan_h, list_min) = match &app.plan {
        Some(_) => (hh + 4.0 * lh + small * 0.3, PLAN_ROWS as f32 * lh),
        None => (hh + lh, 0.0),
    };
    let top = area.y + f * 0.2;
    let room = area.bottom() - top - hh - arms_h - blocks_h - last_h - plan_h - list_min;
    let msg_lines = (room / lh).floor().clamp(1.0, 5.0) as usize;
    let (messages, rest) =
        Rect::new(area.x, top, area.w, area.bottom() - top).split_top(hh + msg_lines as f32 * lh);
    let (arms, rest) = rest.split_top(arms_h);
    let (blocks, rest) = rest.split_top(blocks_h);
    let (last, rest) = rest.split_top(last_h);
    let (plan, list) = rest.split_top(plan_h);
    let rows = ((list.h / lh).floor().max(1.0)) as usize;
    PanelLayout {
        messages,
        msg_lines,
        arms,
        blocks,
        block_cols,
        block_rows,
        last,
        plan,
        list,
        rows,
        first: first_plan_row(app, rows),
        line_h: lh,
        small,
    }
}

/// The first plan row shown: where the user scrolled to, or else so that
/// the selected or executing step is in view, a third down the list.
fn first_plan_row(app: &App, rows: usize) -> usize {
    let total = app.plan.as_ref().map_or(0, |p| p.plan.len());
    let last_first = total.saturating_sub(rows);
    if let Some(s) = app.plan_scroll {
        return s.min(last_first);
    }
    let focus = app
        .selected
        .or_else(|| app.current_steps().first().copied())
        .unwrap_or(app.steps_done().min(total.saturating_sub(1)));
    focus.saturating_sub(rows / 3).min(last_first)
}

/// The shown plan rows as widgets: a click selects the step.
fn plan_rows(app: &App, p: &PanelLayout, widgets: &mut Vec<Widget>) {
    let total = app.plan.as_ref().map_or(0, |plan| plan.plan.len());
    for (row, i) in (p.first..total).take(p.rows).enumerate() {
        let rect = Rect::new(
            p.list.x - 4.0,
            p.list.y + row as f32 * p.line_h + 1.0,
            p.list.w + 8.0,
            p.line_h - 1.0,
        );
        widgets.push(Widget {
            active: app.selected == Some(i),
            kind: WidgetKind::Row,
            ..button(ButtonId::Bar(i), rect, "", None, p.small)
        });
    }
}

/// The comparison table: a row per configuration run so far.
#[derive(Clone, Debug, PartialEq)]
pub struct CompareView {
    pub area: Rect,
    /// The header row, then one per row of [`App::compare_rows`].
    pub header: Rect,
    pub rows: Vec<Rect>,
    /// The x of each column's left edge (configuration, result, time,
    /// expanded, cost, makespan) and the table's right edge.
    pub columns: [f32; 7],
}

fn compare_view(app: &App, l: &Layout, widgets: &mut Vec<Widget>) -> CompareView {
    let area = l.goal_scene.inset(l.font * 0.6);
    let rh = (l.font * 1.7).round().min(area.h / 7.0).max(8.0);
    let header = Rect::new(area.x, area.y, area.w, rh);
    let rows: Vec<Rect> = (0..crate::gui::comparison::COMPARE_CONFIGS.len())
        .map(|i| Rect::new(area.x, area.y + rh * (i as f32 + 1.0), area.w, rh))
        .collect();
    let fr = [0.0, 0.24, 0.38, 0.53, 0.69, 0.83, 1.0];
    let columns = fr.map(|f| area.x + area.w * f);
    for (i, r) in app.compare_rows.iter().enumerate() {
        if let Some(rect) = rows.get(i) {
            widgets.push(Widget {
                enabled: r.solution.is_some(),
                kind: WidgetKind::Row,
                ..button(ButtonId::CompareRow(i), *rect, &r.config, None, l.font)
            });
        }
    }
    CompareView {
        area,
        header,
        rows,
        columns,
    }
}

/// Lays out the goal towers, the "any table" column and the tray.
fn goal_view(app: &App, l: &Layout) -> GoalView {
    let ws = app.world.workspace();
    let draft = GoalDraft::from_goal(&app.goal);
    let floating = draft.towers.iter().any(|t| t.zone.is_none());
    let any_column = (floating || app.define_goal).then_some(ws.zones().len());
    let columns = ws.zones().len() + usize::from(any_column.is_some());
    let (scene_area, tray) = l.goal_scene.split_left(l.goal_scene.w * 0.78);
    let cap = layout::towers_capacity(ws, draft.towers.iter().map(|t| t.blocks.as_slice()));
    let geo = SceneGeometry::new(scene_area, columns, cap.max(2.0), ws, false, l.font * 0.85);
    let blocks = goal_tower_blocks(app, &draft, &geo, columns, any_column);
    let tray_blocks = tray_blocks(app, &draft, &geo, tray, l.font);
    GoalView {
        geo,
        any_column,
        blocks,
        tray,
        tray_blocks,
    }
}

/// Every block of the goal's towers with its rectangle in `geo` (towers
/// grouped by column in their order, those without a zone in
/// `any_column`) and whether its own goal relation holds in the world.
fn goal_tower_blocks(
    app: &App,
    draft: &GoalDraft,
    geo: &SceneGeometry,
    columns: usize,
    any_column: Option<usize>,
) -> Vec<(BlockId, Rect, bool)> {
    let ws = app.world.workspace();
    let col_of =
        |t: &super::goal_edit::DraftTower| t.zone.map_or(any_column.unwrap_or(0), |z| z.index());
    let mut blocks = Vec::new();
    for col in 0..columns {
        let here: Vec<_> = draft.towers.iter().filter(|t| col_of(t) == col).collect();
        for (s, t) in here.iter().enumerate() {
            let rects = geo.tower_rects(ws, col, s, here.len(), &t.blocks);
            for (level, (&b, r)) in t.blocks.iter().zip(rects).enumerate() {
                let rel_holds = if level == 0 {
                    base_holds(app, t, b)
                } else {
                    app.world.below(b) == Some(t.blocks[level - 1])
                };
                // The mark is the block's own relation, whether or not the
                // blocks under it are in place yet (as the README says).
                blocks.push((b, r, rel_holds));
            }
        }
    }
    blocks
}

/// Whether the bottom block `b` of goal tower `t` stands where the tower
/// wants it: on its zone's table, on any table, or anywhere if the tower
/// need not stand on a table.
fn base_holds(app: &App, t: &super::goal_edit::DraftTower, b: BlockId) -> bool {
    match t.zone {
        _ if !t.on_table => true,
        Some(z) => app.world.position(b) == Some(workshop::world::Position::OnTable(z)),
        None => matches!(
            app.world.position(b),
            Some(workshop::world::Position::OnTable(_))
        ),
    }
}

/// The blocks no goal tower places, in a grid in the tray (below its
/// label), each scaled by its size.
fn tray_blocks(
    app: &App,
    draft: &GoalDraft,
    geo: &SceneGeometry,
    tray: Rect,
    font: f32,
) -> Vec<(BlockId, Rect)> {
    let ws = app.world.workspace();
    let tray_list = draft.tray(&app.world);
    let tray_inner = tray.inset(font * 0.6);
    let label_h = font * 1.4;
    let area = Rect::new(
        tray_inner.x,
        tray_inner.y + label_h,
        tray_inner.w,
        (tray_inner.h - label_h).max(1.0),
    );
    let cell = tray_cell(area, tray_list.len()).min(geo.unit * 1.2);
    let per_row = ((area.w / cell).floor() as usize).max(1);
    tray_list
        .iter()
        .enumerate()
        .map(|(i, &b)| {
            let (r, c) = (i / per_row, i % per_row);
            let side = ws.block(b).map_or(cell * 0.8, |blk| {
                cell * 0.8 * layout::size_factor(blk.size, geo.max_size)
            });
            let centre = Pt::new(
                area.x + cell * (c as f32 + 0.5),
                area.y + cell * (r as f32 + 0.5),
            );
            (b, Rect::centred(centre, side, side))
        })
        .collect()
}

/// The side of the square grid cell in which `count` blocks fit `area`:
/// the largest that fits, shrunk by a tenth at a time, and no smaller
/// than about 6 pixels.
fn tray_cell(area: Rect, count: usize) -> f32 {
    let n = count.max(1);
    let mut cell = area.w.min(area.h).max(1.0);
    while cell > 6.0 {
        let per_row = (area.w / cell).floor().max(1.0) as usize;
        let rows = n.div_ceil(per_row);
        if rows as f32 * cell <= area.h {
            break;
        }
        cell *= 0.9;
    }
    cell
}

/// A key press, independent of the windowing library.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    Char(char),
    Space,
    Escape,
    Enter,
    Backspace,
    Up,
    Down,
    Left,
    Right,
    PageUp,
    PageDown,
}

/// The button of entry `i` (counted from the top, scrolled or not) of
/// menu `m`.
fn menu_entry(m: Menu, i: usize) -> ButtonId {
    match m {
        Menu::Scenarios => ButtonId::Scenario(i),
        Menu::Configs if i == CONFIGS.len() => ButtonId::TypeConfig,
        Menu::Configs => ButtonId::Config(i),
        Menu::Plans => ButtonId::PlanFile(i),
    }
}

/// The event a key stands for. While a configuration is typed, keys type;
/// with a menu open, digits choose among the entries shown and Up/Down
/// scroll.
pub fn shortcut(app: &App, key: Key) -> Option<UiEvent> {
    let press = |b| Some(UiEvent::Press(b));
    if app.typing.is_some() {
        return match key {
            Key::Char(c) => Some(UiEvent::TypeChar(c)),
            Key::Space => Some(UiEvent::TypeChar(' ')),
            Key::Backspace => Some(UiEvent::Backspace),
            Key::Enter => Some(UiEvent::SubmitTyped),
            Key::Escape => press(ButtonId::CloseMenu),
            Key::Up | Key::Down | Key::Left | Key::Right | Key::PageUp | Key::PageDown => None,
        };
    }
    if let Some(m) = app.menu {
        match key {
            Key::Char(c @ '1'..='9') => {
                let i = app.menu_scroll + (c as usize - '1' as usize);
                return (i < app.menu_len(m)).then(|| UiEvent::Press(menu_entry(m, i)));
            }
            Key::Up => return Some(UiEvent::ScrollMenu(-1)),
            Key::Down => return Some(UiEvent::ScrollMenu(1)),
            _ => {}
        }
    }
    match key {
        Key::Up
        | Key::Down
        | Key::Left
        | Key::Right
        | Key::PageUp
        | Key::PageDown
        | Key::Backspace => None,
        Key::Escape => {
            if app.drag.is_some() {
                Some(UiEvent::CancelDrag)
            } else {
                press(ButtonId::CloseMenu)
            }
        }
        Key::Space => press(ButtonId::Pause),
        Key::Enter => None,
        Key::Char(c) => match c.to_ascii_lowercase() {
            'e' => press(ButtonId::Extract),
            'g' => press(ButtonId::DefineGoal),
            'p' => press(ButtonId::Plan),
            'x' => press(ButtonId::Execute),
            's' => press(ButtonId::Step),
            'r' => press(ButtonId::Reset),
            'l' => press(ButtonId::Load),
            'o' => press(ButtonId::LoadPlan),
            'c' => press(ButtonId::Cancel),
            'k' => press(ButtonId::Configs),
            'm' => press(ButtonId::Objective),
            't' => press(ButtonId::View(if app.view == View::Schedule {
                View::Goal
            } else {
                View::Schedule
            })),
            'v' => press(ButtonId::Compare),
            'b' => press(ButtonId::Backend(match app.backend {
                Backend::Native => Backend::FastDownward,
                Backend::FastDownward | Backend::Portfolio => Backend::Native,
            })),
            '-' => press(ButtonId::SpeedDown),
            '+' | '=' => press(ButtonId::SpeedUp),
            _ => None,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gui::app::list_scenarios;
    use crate::gui::planning::Backends;
    use crate::repo::SCENARIO_DIR;
    use workshop::scenario::Scenario;

    fn app() -> App {
        App::new(
            Scenario::default_scenario(),
            "built-in".into(),
            list_scenarios(std::path::Path::new(SCENARIO_DIR)),
            Backends::native_only("fast downward is not installed"),
        )
    }

    #[test]
    fn toolbar_buttons_fit_the_window_and_do_not_overlap() {
        let app = app();
        for (w, h) in [(1280.0, 800.0), (800.0, 600.0), (1920.0, 1080.0)] {
            let ui = Ui::build(&app, &Layout::new(w, h));
            let tools: Vec<&Widget> = ui
                .widgets
                .iter()
                .filter(|w| ui.layout.toolbar.contains(w.rect.centre()))
                .collect();
            assert_eq!(tools.len(), 11, "9 buttons and the two speed buttons");
            for a in &tools {
                assert!(a.rect.right() <= w + 0.5, "{} at {w}", a.label);
                for b in &tools {
                    if a.id != b.id {
                        let apart =
                            a.rect.right() <= b.rect.x + 0.5 || b.rect.right() <= a.rect.x + 0.5;
                        assert!(apart, "{} and {} overlap at {w}", a.label, b.label);
                    }
                }
            }
        }
    }

    #[test]
    fn clicks_and_keys_map_to_the_buttons() {
        let mut app = app();
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        let plan = ui.widget(ButtonId::Plan).unwrap().rect.centre();
        assert_eq!(
            ui.pointer_down(&app, plan),
            Some(UiEvent::Press(ButtonId::Plan))
        );
        // Execute is disabled without a plan: clicking it does nothing.
        let exec = ui.widget(ButtonId::Execute).unwrap();
        assert!(!exec.enabled);
        assert_eq!(ui.pointer_down(&app, exec.rect.centre()), None);
        // The missing backend is shown disabled.
        let fd = ui.widget(ButtonId::Backend(Backend::FastDownward)).unwrap();
        assert!(!fd.enabled);
        assert_eq!(
            ui.pointer_down(&app, fd.rect.centre()),
            Some(UiEvent::Press(ButtonId::Backend(Backend::FastDownward)))
        );
        assert_eq!(
            shortcut(&app, Key::Char('P')),
            Some(UiEvent::Press(ButtonId::Plan))
        );
        assert_eq!(
            shortcut(&app, Key::Space),
            Some(UiEvent::Press(ButtonId::Pause))
        );
        // The slider maps its ends to the speed range.
        assert!((ui.speed_at(ui.slider.x) - MIN_SPEED).abs() < 1e-4);
        assert!((ui.speed_at(ui.slider.right()) - MAX_SPEED).abs() < 1e-3);
        assert!((Ui::slider_fraction(1.0) - 0.4).abs() < 1e-4);
        // With the scenario menu open, a click outside closes it and digits
        // choose entries.
        app.handle(UiEvent::Press(ButtonId::Load));
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        let m = ui.menu.as_ref().unwrap();
        assert_eq!(m.entries.len(), app.scenarios.len().min(MENU_ROWS));
        assert_eq!(
            ui.pointer_down(&app, m.entries[2].rect.centre()),
            Some(UiEvent::Press(ButtonId::Scenario(2)))
        );
        assert_eq!(
            ui.pointer_down(&app, Pt::new(1279.0, 799.0)),
            Some(UiEvent::Press(ButtonId::CloseMenu))
        );
        assert_eq!(
            shortcut(&app, Key::Char('3')),
            Some(UiEvent::Press(ButtonId::Scenario(2)))
        );
    }

    #[test]
    fn goal_blocks_are_dragged_and_dropped_on_targets() {
        let mut app = app();
        app.handle(UiEvent::Press(ButtonId::DefineGoal));
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        let ws = app.world.workspace();
        let a = ws.block_id("block_a").unwrap();
        let e = ws.block_id("block_e").unwrap();
        let (_, ra, _) = *ui.goal.blocks.iter().find(|(b, ..)| *b == a).unwrap();
        assert_eq!(ui.pointer_down(&app, ra.centre()), Some(UiEvent::Drag(a)));
        app.handle(UiEvent::Drag(a));
        // Over table1's column: a zone drop; over the tray: back to the tray.
        let t1 = ui.goal.geo.columns[0].centre();
        assert_eq!(
            ui.pointer_up(&app, t1),
            Some(UiEvent::Drop(DropTarget::Zone(ZoneId(0))))
        );
        assert_eq!(
            ui.pointer_up(&app, ui.goal.tray.centre()),
            Some(UiEvent::Drop(DropTarget::Tray))
        );
        let (_, re, _) = *ui.goal.blocks.iter().find(|(b, ..)| *b == e).unwrap();
        assert_eq!(
            ui.pointer_up(&app, re.centre()),
            Some(UiEvent::Drop(DropTarget::Block(e)))
        );
        let any = ui.goal.geo.columns[ui.goal.any_column.unwrap()].centre();
        assert_eq!(
            ui.pointer_up(&app, any),
            Some(UiEvent::Drop(DropTarget::AnyZone))
        );
        // Dropping it to the tray through the app moves it there.
        app.handle(UiEvent::Drop(DropTarget::Tray));
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        assert_eq!(ui.goal.tray_blocks.len(), 1);
        assert_eq!(ui.goal.tray_blocks[0].0, a);
    }

    #[test]
    fn goal_marks_follow_the_world() {
        use workshop::goal::Relation;
        let app = app();
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        // Each mark is its block's own relation, as the goal says.
        let own = |b: BlockId| {
            app.goal.relations.iter().find(|r| match r {
                Relation::On { top, .. } => *top == b,
                Relation::OnTable { block, .. } => *block == b,
                _ => false,
            })
        };
        let mut some_hold = false;
        for (b, _, ok) in &ui.goal.blocks {
            let rel = own(*b).expect("every placed block has a relation here");
            assert_eq!(*ok, rel.holds(&app.world), "{rel:?}");
            some_hold |= *ok;
        }
        assert!(some_hold, "the default goal keeps a pair that is in place");
        assert!(!ui.goal.blocks.iter().all(|(_, _, ok)| *ok));
        let mut app = app;
        app.goal = crate::gui::goal_edit::goal_from_world(&app.world);
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        assert!(ui.goal.blocks.iter().all(|(_, _, ok)| *ok));
    }

    #[test]
    fn a_goal_mark_needs_only_the_blocks_own_relation() {
        use workshop::goal::{Goal, Relation};
        let mut app = app();
        let ws = app.world.workspace().clone();
        // In the default scenario block_a is on block_b, which is on
        // table1; the goal wants that pair on table3.
        let a = ws.block_id("block_a").unwrap();
        let b = ws.block_id("block_b").unwrap();
        assert_eq!(app.world.below(a), Some(b));
        let t3 = ws.zone_id("table3").unwrap();
        app.goal = Goal::new(vec![
            Relation::OnTable {
                block: b,
                zone: Some(t3),
            },
            Relation::On { top: a, bottom: b },
        ]);
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        let mark = |x| ui.goal.blocks.iter().find(|(k, ..)| *k == x).unwrap().2;
        assert!(mark(a), "a is on b, as the goal says");
        assert!(!mark(b), "b is not on table3 yet");
    }

    #[test]
    fn the_plan_list_scrolls_and_follows_the_executing_step() {
        let mut app = app();
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(app.wait_for_planner(std::time::Duration::from_secs(120)));
        let n = app.plan.as_ref().unwrap().plan.len();
        // A short window, so that the list shows fewer rows than the plan.
        let layout = Layout::new(1280.0, 560.0);
        let ui = Ui::build(&app, &layout);
        let rows = ui.panel.rows;
        assert!(rows < n, "{rows} rows for {n} steps");
        assert_eq!(ui.panel.first, 0);
        let ev = ui.key(&app, Key::PageDown).unwrap();
        assert_eq!(ev, UiEvent::ScrollPlanTo(rows));
        app.handle(ev);
        let ui = Ui::build(&app, &layout);
        assert_eq!(ui.panel.first, rows.min(n - rows));
        // The wheel over the list scrolls it back by three rows.
        let up = ui.wheel(&app, ui.panel.list.centre(), false).unwrap();
        app.handle(up);
        let ui = Ui::build(&app, &layout);
        assert_eq!(ui.panel.first, rows.min(n - rows).saturating_sub(3));
        // A row is a widget: clicking it selects that step.
        let shown: Vec<ButtonId> = ui
            .widgets
            .iter()
            .filter(|w| w.kind == WidgetKind::Row)
            .map(|w| w.id)
            .collect();
        assert_eq!(shown.len(), rows);
        assert_eq!(shown[0], ButtonId::Bar(ui.panel.first));
        // Executing follows the step being executed again.
        app.handle(UiEvent::Press(ButtonId::Execute));
        while app.steps_done() < n - 1 && app.is_executing() {
            app.update(0.2);
        }
        assert_eq!(app.plan_scroll, None);
        let ui = Ui::build(&app, &layout);
        let focus = app.current_steps()[0];
        assert!(
            (ui.panel.first..ui.panel.first + rows).contains(&focus),
            "step {focus} not in rows from {}",
            ui.panel.first
        );
    }

    #[test]
    fn long_menus_scroll_and_say_where_they_are() {
        let mut app = app();
        let n = app.scenarios.len();
        assert!(
            n > MENU_ROWS,
            "the test wants more than {MENU_ROWS} scenarios"
        );
        app.handle(UiEvent::Press(ButtonId::Load));
        let build = |app: &App| Ui::build(app, &Layout::new(1280.0, 800.0));
        let ui = build(&app);
        let m = ui.menu.as_ref().unwrap();
        assert_eq!(m.entries.len(), MENU_ROWS);
        assert!(m.title.contains(&format!("(1–9 of {n}")), "{}", m.title);
        assert_eq!(m.entries[0].id, ButtonId::Scenario(0));
        // Down scrolls by one, the wheel's far scroll stops at the end.
        let down = shortcut(&app, Key::Down).unwrap();
        assert_eq!(down, UiEvent::ScrollMenu(1));
        app.handle(down);
        assert_eq!(
            build(&app).menu.unwrap().entries[0].id,
            ButtonId::Scenario(1)
        );
        app.handle(UiEvent::ScrollMenu(100));
        let ui = build(&app);
        let m = ui.menu.as_ref().unwrap();
        assert_eq!(m.entries.last().unwrap().id, ButtonId::Scenario(n - 1));
        assert!(
            m.title
                .contains(&format!("({}–{n} of {n}", n - MENU_ROWS + 1)),
            "{}",
            m.title
        );
        // Digits choose among the entries shown.
        assert_eq!(
            shortcut(&app, Key::Char('9')),
            Some(UiEvent::Press(ButtonId::Scenario(n - 1)))
        );
        app.handle(shortcut(&app, Key::Up).unwrap());
        assert_eq!(
            shortcut(&app, Key::Char('1')),
            Some(UiEvent::Press(ButtonId::Scenario(n - MENU_ROWS - 1)))
        );
    }

    #[test]
    fn the_configuration_menu_takes_a_typed_string() {
        let mut app = app();
        app.handle(UiEvent::Press(ButtonId::Configs));
        // The menu is longer than it shows: scroll to its end.
        app.handle(UiEvent::ScrollMenu(100));
        let ui = Ui::build(&app, &Layout::new(1280.0, 800.0));
        let labels: Vec<&str> = ui
            .menu
            .as_ref()
            .unwrap()
            .entries
            .iter()
            .map(|e| e.label.as_str())
            .collect();
        assert!(labels.contains(&"lazy_wastar([hmax()], w=5)"), "{labels:?}");
        assert!(labels.contains(&"lazy_greedy([ff()])"), "{labels:?}");
        assert_eq!(labels.last(), Some(&"type a configuration…"));
        let type_in = |app: &mut App, text: &str| {
            app.handle(UiEvent::Press(ButtonId::TypeConfig));
            while app.typing.as_ref().is_some_and(|t| !t.is_empty()) {
                app.handle(shortcut(app, Key::Backspace).unwrap());
            }
            for c in text.chars() {
                let key = if c == ' ' { Key::Space } else { Key::Char(c) };
                // While typing, letters are text, not shortcuts.
                let ev = shortcut(app, key).unwrap();
                assert_eq!(ev, UiEvent::TypeChar(c));
                app.handle(ev);
            }
            app.handle(shortcut(app, Key::Enter).unwrap());
        };
        // The FAQ's configuration is one of the list.
        type_in(&mut app, "lazy_wastar([hmax()], w=5)");
        assert_eq!(app.menu, None);
        assert_eq!(app.config_text(), "lazy_wastar([hmax()], w=5)");
        assert_eq!(app.custom_config, None);
        // Any other configuration that parses is taken as typed.
        app.handle(UiEvent::Press(ButtonId::Configs));
        type_in(&mut app, "eager_wastar([ff()], w=7)");
        assert_eq!(app.config_text(), "eager_wastar([ff()], w=7)");
        // One that does not: the message of --search, and the text stays.
        app.handle(UiEvent::Press(ButtonId::Configs));
        type_in(&mut app, "astar(lmcut(");
        let want = format!(
            "invalid search configuration: {}",
            planners::config::SearchConfig::parse("astar(lmcut(").unwrap_err()
        );
        assert_eq!(app.notices.last().unwrap().text, want);
        assert_eq!(app.typing.as_deref(), Some("astar(lmcut("));
        assert_eq!(app.config_text(), "eager_wastar([ff()], w=7)");
    }
}
