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
//! - [`draw`]: macroquad drawing of all of the above.
//!
//! This file is the frame loop: input → `App::handle` → `App::update(dt)` →
//! `draw(&state)`, capped at [`MAX_FPS`] because under Xvfb there is no
//! vsync to pace it. It also runs the scripted modes of `armplan gui`:
//! `--screenshot` (optionally after planning and executing), `--bench-frames`
//! and `--test-events` (events and notices printed to stdout, one per line,
//! for tests that drive the window with xdotool).

pub mod animation;
pub mod app;
pub mod canvas;
pub mod draw;
pub mod geom;
pub mod goal_edit;
pub mod layout;
pub mod planning;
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
    pub bench_frames: Option<u32>,
    pub test_events: bool,
    pub width: u32,
    pub height: u32,
    pub search: Option<String>,
    pub backend: Option<String>,
}

impl Default for GuiOptions {
    fn default() -> Self {
        GuiOptions {
            scenario: None,
            screenshot: None,
            after_plan: false,
            after_execute: false,
            after_step: false,
            bench_frames: None,
            test_events: false,
            width: 1280,
            height: 800,
            search: None,
            backend: None,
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
    Settle(u32),
    Bench { warmup: u32 },
    Done,
}

async fn frame_loop(mut app: App, opts: GuiOptions, report: Rc<RefCell<GuiReport>>) {
    let regular = load_ttf_font_from_bytes(dejavu::sans::regular());
    let bold = load_ttf_font_from_bytes(dejavu::sans::bold());
    let fonts = match (regular, bold) {
        (Ok(regular), Ok(bold)) => draw::Fonts::new(regular, bold),
        // The embedded font always parses; fall back to macroquad's own
        // rather than failing if it ever does not.
        _ => draw::Fonts::new(
            macroquad::text::get_default_font(),
            macroquad::text::get_default_font(),
        ),
    };
    let mut cache = canvas::LayerCache::new();
    let scripted = opts.screenshot.is_some() || opts.bench_frames.is_some();
    let mut script = Script::Start;
    let mut slider_drag = false;
    let mut printed = 0;
    let mut announced = false;
    let mut announced_menu = None;
    let mut last = Instant::now();
    let mut bench_start = Instant::now();
    let mut bench_count = 0u32;
    loop {
        let frame_start = Instant::now();
        let dt = (frame_start - last).as_secs_f32().min(0.1);
        last = frame_start;
        let layout = Layout::new(screen_width(), screen_height());
        let ui = Ui::build(&app, &layout);
        if opts.test_events && !announced {
            for w in &ui.widgets {
                let r = w.rect;
                say(&format!(
                    "button {:?} {} {} {} {}",
                    w.id,
                    r.x.round(),
                    r.y.round(),
                    r.w.round(),
                    r.h.round()
                ));
            }
            say(&format!("ready {} {}", layout.window.w, layout.window.h));
            announced = true;
        }
        // A menu's entries, once each time it opens.
        if opts.test_events && app.menu != announced_menu {
            for w in ui.menu.iter().flat_map(|m| &m.entries) {
                let r = w.rect;
                say(&format!(
                    "button {:?} {} {} {} {}",
                    w.id,
                    r.x.round(),
                    r.y.round(),
                    r.w.round(),
                    r.h.round()
                ));
            }
            announced_menu = app.menu;
        }

        // Input.
        let (mx, my) = mouse_position();
        let mouse = Pt::new(mx, my);
        let mut events = Vec::new();
        if !scripted {
            if is_mouse_button_pressed(MouseButton::Left) {
                slider_drag = ui.menu.is_none()
                    && ui.hit(mouse).is_none()
                    && ui.slider.inset(-6.0).contains(mouse);
                events.extend(ui.pointer_down(&app, mouse));
            } else if slider_drag && is_mouse_button_down(MouseButton::Left) {
                events.push(UiEvent::SetSpeed(ui.speed_at(mouse.x)));
            }
            if is_mouse_button_released(MouseButton::Left) {
                slider_drag = false;
                events.extend(ui.pointer_up(&app, mouse));
            }
            for k in keys_pressed() {
                events.extend(ui::shortcut(&app, k));
            }
            let (_, wheel) = mouse_wheel();
            if app.menu.is_some() && wheel != 0.0 {
                events.push(UiEvent::ScrollMenu(if wheel > 0.0 { -1 } else { 1 }));
            }
        }
        for ev in events {
            if opts.test_events && !matches!(ev, UiEvent::SetSpeed(_)) {
                say(&format!("event: {ev:?}"));
            }
            app.handle(ev);
        }

        // Scripted modes.
        match script {
            Script::Start if scripted => {
                if opts.after_plan {
                    app.handle(UiEvent::Press(app::ButtonId::Plan));
                    script = Script::Planning;
                } else {
                    script = Script::Settle(2);
                }
            }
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
                script = Script::Settle(2);
            }
            Script::Settle(0) => {
                script = if opts.bench_frames.is_some() {
                    Script::Bench { warmup: 10 }
                } else {
                    Script::Done
                };
            }
            Script::Settle(n) => script = Script::Settle(n - 1),
            Script::Bench { warmup: 0 } => {
                if bench_count == 0 {
                    bench_start = Instant::now();
                }
                bench_count += 1;
            }
            Script::Bench { warmup } => script = Script::Bench { warmup: warmup - 1 },
            _ => {}
        }

        // A screenshot is deterministic: time stands still while it is taken.
        let frozen = opts.screenshot.is_some() && opts.bench_frames.is_none();
        app.update(if frozen { 0.0 } else { dt });
        if opts.test_events || scripted {
            for n in &app.notices[printed..] {
                let level = match n.level {
                    Level::Info => "info",
                    Level::Error => "error",
                };
                if opts.test_events {
                    say(&format!("notice: {level}: {}", n.text));
                }
            }
        }
        {
            let mut r = report.borrow_mut();
            for n in &app.notices[printed..] {
                if n.level == Level::Error {
                    r.errors.push(n.text.clone());
                }
            }
            r.goal_reached = app.goal.holds(&app.world);
        }
        printed = app.notices.len();

        // Draw.
        let ui = Ui::build(&app, &layout);
        // No clear: the cached chrome layer covers the whole window.
        draw::draw_frame(&fonts, &app, &ui, mouse, &mut cache);

        if script == Script::Done {
            if let Some(path) = &opts.screenshot {
                report.borrow_mut().screenshot = Some(save_screenshot(path));
            }
            break;
        }
        if let (Some(n), Script::Bench { warmup: 0 }) = (opts.bench_frames, script) {
            if bench_count > n {
                let secs = bench_start.elapsed().as_secs_f64();
                let fps = f64::from(n) / secs.max(1e-9);
                say(&format!(
                    "bench: {n} frames in {secs:.3} s: {fps:.1} frames/s \
                     (static layer redrawn {} times)",
                    cache.redraws
                ));
                report.borrow_mut().fps = Some(fps);
                if let Some(path) = &opts.screenshot {
                    report.borrow_mut().screenshot = Some(save_screenshot(path));
                }
                break;
            }
        }

        next_frame().await;
        let bench = matches!(script, Script::Bench { .. });
        if !bench {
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
