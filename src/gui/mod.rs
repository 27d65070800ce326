//! The macroquad GUI: the only module that imports macroquad.
//!
//! Split so that everything but pixels is testable without a window:
//! - [`app`]: the state machine (modes, buttons, drag-and-drop, plan,
//!   execute, pause, step, reset), updated by [`app::UiEvent`]s and time;
//! - [`planning`]: the background planning thread, cancel and progress;
//! - [`goal_edit`]: the goal as editable towers, drops checked by the goal
//!   validator;
//! - [`layout`], [`geom`]: pure geometry, scaled to the window;
//! - [`animation`]: pure interpolation between the worlds before and after
//!   a time step;
//! - [`ui`]: the widgets of a frame and input mapping (pure);
//! - [`gantt`]: the Gantt chart's and the timeline's geometry (pure);
//! - [`timeline`]: jumps through the plan's time, and the comparison, as
//!   operations of the app;
//! - [`comparison`]: the background comparison of configurations;
//! - [`draw`]: macroquad drawing of all of the above.
//!
//! This file is the frame loop: input → `App::handle` → `App::update(dt)` →
//! `draw(&state)`, capped at [`MAX_FPS`] because under Xvfb there is no
//! vsync to pace it. It also runs the scripted modes of `armplan gui`:
//! `--screenshot` (optionally after planning and executing), `--bench-frames`
//! and `--test-events` (events, notices, the widgets' rectangles whenever
//! they change, and the arrangement whenever the world changes at rest,
//! printed to stdout one per line, for tests that drive the window with
//! xdotool).

pub mod animation;
pub mod app;
pub mod canvas;
pub mod comparison;
pub mod draw;
pub mod gantt;
pub mod geom;
pub mod goal_edit;
pub mod layout;
pub mod planning;
pub mod timeline;
pub mod ui;

use std::cell::RefCell;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::time::{Duration, Instant};

use macroquad::prelude::{
    get_char_pressed, is_key_pressed, is_mouse_button_down, is_mouse_button_pressed,
    is_mouse_button_released, load_ttf_font_from_bytes, mouse_position, mouse_wheel, next_frame,
    screen_height, screen_width, KeyCode, MouseButton,
};

use crate::repo::SCENARIO_DIR;
use workshop::scenario::Scenario;

use app::{App, Level, UiEvent};
use geom::Pt;
use layout::Layout;
use planning::{Backend, Backends};
use ui::{Key, Ui};

/// The frame-rate cap of the interactive window.
pub const MAX_FPS: f64 = 60.0;

/// What `armplan gui` was asked to do.
#[derive(Clone, Debug)]
pub struct GuiOptions {
    pub scenario: Option<PathBuf>,
    pub screenshot: Option<PathBuf>,
    pub after_plan: bool,
    pub after_execute: bool,
    /// Stop the screenshot in the middle of the first step (an arm lifting
    /// a block).
    pub after_step: bool,
    /// After planning (or at once), run the comparison to its end.
    pub after_compare: bool,
    pub bench_frames: Option<u32>,
    pub test_events: bool,
    pub width: u32,
    pub height: u32,
    pub search: Option<String>,
    pub backend: Option<String>,
    /// The view under the workspace at the start.
    pub view: app::View,
    pub objective: planning::Objective,
}

impl Default for GuiOptions {
    fn default() -> Self {
        GuiOptions {
            scenario: None,
            screenshot: None,
            after_plan: false,
            after_execute: false,
            after_step: false,
            after_compare: false,
            bench_frames: None,
            test_events: false,
            width: 1280,
            height: 800,
            search: None,
            backend: None,
            view: app::View::Goal,
            objective: planning::Objective::Cost,
        }
    }
}

/// What a window run ended with.
#[derive(Clone, Debug, Default)]
pub struct GuiReport {
    pub goal_reached: bool,
    /// Frames per second measured by `--bench-frames`.
    pub fps: Option<f64>,
    /// The screenshot written, or why it could not be.
    pub screenshot: Option<Result<PathBuf, String>>,
    /// The error notices shown during the run.
    pub errors: Vec<String>,
}

/// Builds the app for `opts` (no window yet): a scenario that fails to load
/// is replaced by the default one, with the error shown in the panel.
pub fn build_app(opts: &GuiOptions, backends: Backends) -> anyhow::Result<App> {
    let dir = if Path::new(SCENARIO_DIR).is_dir() {
        PathBuf::from(SCENARIO_DIR)
    } else {
        PathBuf::from("scenarios")
    };
    let scenarios = app::list_scenarios(&dir);
    let (scenario, source, load_error) = match &opts.scenario {
        Some(p) => match Scenario::load(p) {
            Ok(s) => (s, p.display().to_string(), None),
            Err(e) => (
                Scenario::default_scenario(),
                "built-in".into(),
                Some(e.to_string()),
            ),
        },
        None => (Scenario::default_scenario(), "built-in".into(), None),
    };
    let mut app = App::new(scenario, source, scenarios, backends);
    if let Some(e) = load_error {
        app.notices.push(app::Notice {
            level: Level::Error,
            text: format!("cannot load scenario: {e}"),
        });
    }
    if let Some(b) = &opts.backend {
        let be = Backend::parse(b)
            .ok_or_else(|| anyhow::anyhow!("unknown backend `{b}`; use native or fast-downward"))?;
        app.handle(UiEvent::Press(app::ButtonId::Backend(be)));
    }
    if let Some(s) = &opts.search {
        app.choose_config(s).map_err(anyhow::Error::msg)?;
    }
    app.view = opts.view;
    app.objective = opts.objective;
    Ok(app)
}

/// Opens the window and runs until it is closed or the scripted mode ends.
pub fn run(opts: GuiOptions) -> anyhow::Result<GuiReport> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        anyhow::bail!("no display to open the window on: set DISPLAY, or run under `xvfb-run`");
    }
    let app = build_app(&opts, Backends::detect())?;
    let report = Rc::new(RefCell::new(GuiReport::default()));
    let conf = macroquad::window::Conf {
        window_title: "armplan — robot arm workshop".to_string(),
        window_width: opts.width as i32,
        window_height: opts.height as i32,
        window_resizable: true,
        high_dpi: false,
        sample_count: 1,
        ..Default::default()
    };
    let out = report.clone();
    macroquad::Window::from_config(conf, frame_loop(app, opts, out));
    let r = report.borrow().clone();
    Ok(r)
}

fn keys_pressed() -> Vec<Key> {
    let mut keys = Vec::new();
    while let Some(ch) = get_char_pressed() {
        match ch {
            ' ' => keys.push(Key::Space),
            '\r' | '\n' => keys.push(Key::Enter),
            c if !c.is_control() => keys.push(Key::Char(c)),
            _ => {}
        }
    }
    if is_key_pressed(KeyCode::Escape) {
        keys.push(Key::Escape);
    }
    for (code, key) in [
        (KeyCode::Backspace, Key::Backspace),
        (KeyCode::Up, Key::Up),
        (KeyCode::Down, Key::Down),
        (KeyCode::Left, Key::Left),
        (KeyCode::Right, Key::Right),
        (KeyCode::PageUp, Key::PageUp),
        (KeyCode::PageDown, Key::PageDown),
    ] {
        if is_key_pressed(code) {
            keys.push(key);
        }
    }
    keys
}

fn say(line: &str) {
    let mut out = std::io::stdout().lock();
    // A closed stdout (the test reading it went away) is not our problem.
    let _ = writeln!(out, "{line}");
    let _ = out.flush();
}

/// Script progress of `--screenshot` / `--bench-frames`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Script {
    Start,
    Planning,
    Comparing,
    Settle(u32),
    Bench { warmup: u32 },
    Done,
}

/// What a pointer drag is moving.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Drag {
    None,
    Speed,
    Timeline,
}

/// The frame loop's own state, besides the app.
struct Frames {
    opts: GuiOptions,
    report: Rc<RefCell<GuiReport>>,
    scripted: bool,
    script: Script,
    drag: Drag,
    /// Notices already printed / reported.
    printed: usize,
    /// `--test-events`: the widgets last announced, the menu announced,
    /// and the world last announced.
    announced: Vec<(app::ButtonId, [i32; 4])>,
    announced_ready: bool,
    announced_menu: Option<app::Menu>,
    announced_world: Option<workshop::world::World>,
    bench_start: Instant,
    bench_count: u32,
}

fn rect_key(r: geom::Rect) -> [i32; 4] {
    [r.x, r.y, r.w, r.h].map(|v| v.round() as i32)
}

impl Frames {
    /// `--test-events`: the widgets (whenever they change), `ready` once,
    /// a menu's entries when it opens, and the arrangement whenever the
    /// world changes at rest.
    fn announce(&mut self, app: &App, ui: &Ui, layout: &Layout) {
        if !self.opts.test_events {
            return;
        }
        let now: Vec<(app::ButtonId, [i32; 4])> = ui
            .widgets
            .iter()
            .map(|w| (w.id, rect_key(w.rect)))
            .collect();
        if now != self.announced {
            for (id, [x, y, w, h]) in &now {
                say(&format!("button {id:?} {x} {y} {w} {h}"));
            }
            if let Some(g) = &ui.gantt {
                let [x, y, w, h] = rect_key(g.timeline);
                say(&format!("timeline {x} {y} {w} {h} {}", g.makespan));
            }
            self.announced = now;
        }
        if !self.announced_ready {
            say(&format!("ready {} {}", layout.window.w, layout.window.h));
            self.announced_ready = true;
        }
        if app.menu != self.announced_menu {
            for w in ui.menu.iter().flat_map(|m| &m.entries) {
                let [x, y, ww, h] = rect_key(w.rect);
                say(&format!("button {:?} {x} {y} {ww} {h}", w.id));
            }
            self.announced_menu = app.menu;
        }
        if app.animation().is_none() && self.announced_world.as_ref() != Some(&app.world) {
            say(&format!(
                "world t={}: {}",
                app.time_step(),
                timeline::arrangement(&app.world)
            ));
            self.announced_world = Some(app.world.clone());
        }
    }

    /// The user's input of this frame, as events.
    fn input(&mut self, app: &App, ui: &Ui, mouse: Pt) -> Vec<UiEvent> {
        let mut events = Vec::new();
        if self.scripted {
            return events;
        }
        if is_mouse_button_pressed(MouseButton::Left) {
            let free = ui.menu.is_none() && ui.hit(mouse).is_none();
            self.drag = if free && ui.slider.inset(-6.0).contains(mouse) {
                Drag::Speed
            } else if free && ui.timeline_at(mouse).is_some() {
                Drag::Timeline
            } else {
                Drag::None
            };
            events.extend(ui.pointer_down(app, mouse));
        } else if is_mouse_button_down(MouseButton::Left) {
            match self.drag {
                Drag::Speed => events.push(UiEvent::SetSpeed(ui.speed_at(mouse.x))),
                Drag::Timeline => {
                    // Only a change of time step replays the world.
                    let t = ui.gantt.as_ref().map(|g| g.time_at(mouse.x));
                    if t.is_some_and(|t| t != app.time_step() || app.animation().is_some()) {
                        events.extend(t.map(UiEvent::Seek));
                    }
                }
                Drag::None => {}
            }
        }
        if is_mouse_button_released(MouseButton::Left) {
            self.drag = Drag::None;
            events.extend(ui.pointer_up(app, mouse));
        }
        for k in keys_pressed() {
            events.extend(ui.key(app, k));
        }
        let (_, wheel) = mouse_wheel();
        if wheel != 0.0 {
            events.extend(ui.wheel(app, mouse, wheel < 0.0));
        }
        events
    }

    /// Advances `--screenshot` / `--bench-frames`.
    fn script_step(&mut self, app: &mut App) {
        let opts = &self.opts;
        self.script = match self.script {
            Script::Start if self.scripted => {
                if opts.after_plan {
                    app.handle(UiEvent::Press(app::ButtonId::Plan));
                    Script::Planning
                } else if opts.after_compare {
                    app.handle(UiEvent::Press(app::ButtonId::Compare));
                    Script::Comparing
                } else {
                    Script::Settle(2)
                }
            }
            Script::Comparing if !app.is_comparing() => Script::Settle(2),
            Script::Planning if !app.is_planning() => {
                if opts.after_step && app.plan.is_some() {
                    app.handle(UiEvent::Press(app::ButtonId::Step));
                    app.update(0.0);
                    app.update(app::STEP_SECONDS * 0.68 / app.speed);
                } else if opts.after_execute && app.plan.is_some() {
                    if opts.bench_frames.is_some() {
                        // Benchmark while the animation plays.
                        app.handle(UiEvent::Press(app::ButtonId::Execute));
                    } else {
                        app.finish_execution();
                    }
                }
                if opts.after_compare {
                    app.handle(UiEvent::Press(app::ButtonId::Compare));
                    Script::Comparing
                } else {
                    Script::Settle(2)
                }
            }
            Script::Settle(0) if opts.bench_frames.is_some() => Script::Bench { warmup: 10 },
            Script::Settle(0) => Script::Done,
            Script::Settle(n) => Script::Settle(n - 1),
            Script::Bench { warmup: 0 } => {
                if self.bench_count == 0 {
                    self.bench_start = Instant::now();
                }
                self.bench_count += 1;
                Script::Bench { warmup: 0 }
            }
            Script::Bench { warmup } => Script::Bench { warmup: warmup - 1 },
            other => other,
        };
    }

    /// Prints (in test mode) and reports the new notices.
    fn notices(&mut self, app: &App) {
        let mut r = self.report.borrow_mut();
        for n in &app.notices[self.printed..] {
            let level = match n.level {
                Level::Info => "info",
                Level::Error => "error",
            };
            if self.opts.test_events {
                say(&format!("notice: {level}: {}", n.text));
            }
            if n.level == Level::Error {
                r.errors.push(n.text.clone());
            }
        }
        r.goal_reached = app.goal.holds(&app.world);
        self.printed = app.notices.len();
    }

    /// Ends the scripted modes: the screenshot, or the benchmark's figure.
    /// Returns whether the loop is over.
    fn finish(&mut self, cache: &canvas::LayerCache) -> bool {
        if self.script == Script::Done {
            if let Some(path) = &self.opts.screenshot {
                self.report.borrow_mut().screenshot = Some(save_screenshot(path));
            }
            return true;
        }
        let (Some(n), Script::Bench { warmup: 0 }) = (self.opts.bench_frames, self.script) else {
            return false;
        };
        if self.bench_count <= n {
            return false;
        }
        let secs = self.bench_start.elapsed().as_secs_f64();
        let fps = f64::from(n) / secs.max(1e-9);
        say(&format!(
            "bench: {n} frames in {secs:.3} s: {fps:.1} frames/s \
             (static layer redrawn {} times)",
            cache.redraws
        ));
        let mut r = self.report.borrow_mut();
        r.fps = Some(fps);
        if let Some(path) = &self.opts.screenshot {
            r.screenshot = Some(save_screenshot(path));
        }
        true
    }
}

fn load_fonts() -> draw::Fonts {
    let regular = load_ttf_font_from_bytes(dejavu::sans::regular());
    let bold = load_ttf_font_from_bytes(dejavu::sans::bold());
    match (regular, bold) {
        (Ok(regular), Ok(bold)) => draw::Fonts::new(regular, bold),
        // The embedded font always parses; fall back to macroquad's own
        // rather than failing if it ever does not.
        _ => draw::Fonts::new(
            macroquad::text::get_default_font(),
            macroquad::text::get_default_font(),
        ),
    }
}

async fn frame_loop(mut app: App, opts: GuiOptions, report: Rc<RefCell<GuiReport>>) {
    let fonts = load_fonts();
    let mut cache = canvas::LayerCache::new();
    let scripted = opts.screenshot.is_some() || opts.bench_frames.is_some();
    // A screenshot is deterministic: time stands still while it is taken.
    let frozen = opts.screenshot.is_some() && opts.bench_frames.is_none();
    let mut frames = Frames {
        opts,
        report,
        scripted,
        script: Script::Start,
        drag: Drag::None,
        printed: 0,
        announced: Vec::new(),
        announced_ready: false,
        announced_menu: None,
        announced_world: None,
        bench_start: Instant::now(),
        bench_count: 0,
    };
    let mut last = Instant::now();
    loop {
        let frame_start = Instant::now();
        let dt = (frame_start - last).as_secs_f32().min(0.1);
        last = frame_start;
        let layout = Layout::new(screen_width(), screen_height());
        let ui = Ui::build(&app, &layout);
        frames.announce(&app, &ui, &layout);
        let (mx, my) = mouse_position();
        let mouse = Pt::new(mx, my);
        for ev in frames.input(&app, &ui, mouse) {
            if frames.opts.test_events && !matches!(ev, UiEvent::SetSpeed(_)) {
                say(&format!("event: {ev:?}"));
            }
            app.handle(ev);
        }
        frames.script_step(&mut app);
        app.update(if frozen { 0.0 } else { dt });
        frames.notices(&app);

        let ui = Ui::build(&app, &layout);
        // No clear: the cached chrome layer covers the whole window.
        draw::draw_frame(&fonts, &app, &ui, mouse, &mut cache);
        if frames.finish(&cache) {
            break;
        }
        next_frame().await;
        if !matches!(frames.script, Script::Bench { .. }) {
            let budget = Duration::from_secs_f64(1.0 / MAX_FPS);
            if let Some(rest) = budget.checked_sub(frame_start.elapsed()) {
                std::thread::sleep(rest);
            }
        }
    }
}

/// Saves what was drawn this frame as a PNG.
fn save_screenshot(path: &Path) -> Result<PathBuf, String> {
    let mut image = macroquad::texture::get_screen_data();
    // The framebuffer's alpha is not meaningful; a screenshot is opaque.
    for px in image.bytes.chunks_exact_mut(4) {
        px[3] = 255;
    }
    // `export_png` panics on an unwritable path: check it first.
    std::fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    let p = path.to_string_lossy().into_owned();
    image.export_png(&p);
    Ok(path.to_path_buf())
}
