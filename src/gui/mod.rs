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
//! `--screenshot` (optionally after planning and executing), `--bench-frames`,
//! `--test-events` (events, notices, the widgets' rectangles whenever
//! they change, and the arrangement whenever the world changes at rest,
//! printed to stdout one per line, for tests that drive the window with
//! xdotool), `--control-stdin` (commands read from stdin: `state`,
//! `screenshot PATH`, `quit`), and `--script FILE` (a [`script`] of UI
//! events played in the window, filmed by [`record`] with `--record OUT`).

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
pub mod record;
pub mod script;
pub mod timeline;
pub mod ui;

use std::cell::RefCell;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::mpsc::{self, Receiver};
use std::time::{Duration, Instant};

use macroquad::prelude::{
    draw_rectangle, draw_text_ex, draw_triangle, get_char_pressed, is_key_pressed,
    is_mouse_button_down, is_mouse_button_pressed, is_mouse_button_released,
    load_ttf_font_from_bytes, measure_text, mouse_position, mouse_wheel, next_frame, screen_height,
    screen_width, vec2, Color, KeyCode, MouseButton, TextParams,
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
    /// A script of UI events to play; the window closes when it ends.
    pub script: Option<Vec<script::Line>>,
    /// Films the window into this file (`.gif`, or `.webm`/`.mp4`/`.mkv`
    /// through ffmpeg) while the script plays.
    pub record: Option<PathBuf>,
    /// Frames per second of the recording; the window's clock advances by
    /// one frame's time per recorded frame, however long a frame takes.
    pub record_fps: u32,
    /// The recording is the window scaled down by this factor.
    pub record_scale: u32,
    /// Reads commands from stdin (`state`, `screenshot PATH`, `quit`).
    pub control_stdin: bool,
    /// The planning time limit, instead of the window's default.
    pub time_limit: Option<std::time::Duration>,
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
            script: None,
            record: None,
            record_fps: 10,
            record_scale: 1,
            control_stdin: false,
            time_limit: None,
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
    /// The recording written, or why it could not be.
    pub recording: Option<Result<record::Recording, String>>,
    /// Why the script stopped before its end.
    pub script_error: Option<String>,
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
        let be = Backend::parse_or_error(b)?;
        app.handle(UiEvent::Press(app::ButtonId::Backend(be)));
    }
    if let Some(s) = &opts.search {
        app.choose_config(s).map_err(anyhow::Error::msg)?;
    }
    app.view = opts.view;
    app.objective = opts.objective;
    if let Some(t) = opts.time_limit {
        app.time_limit = t;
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
    /// `--script`: the player of the script's UI events.
    player: Option<script::Player>,
    /// `--record`: the encoder, made at the first frame.
    recorder: Option<record::Recorder>,
    /// `--control-stdin`: the lines read from stdin.
    control: Option<Receiver<String>>,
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

    /// `--script`: this frame's events from the script, and whether the
    /// script has ended (or stopped on an error); `None` without a script.
    fn play(&mut self, app: &mut App, ui: &Ui, dt: f32) -> Option<(Vec<UiEvent>, bool)> {
        let p = self.player.as_mut()?;
        let mut events = Vec::new();
        let mut ended = false;
        match p.frame(app, ui, dt) {
            Ok(f) => {
                events.extend(f.events);
                if let Some(path) = f.open {
                    app.load_path(&path);
                }
            }
            Err(e) => {
                self.report.borrow_mut().script_error = Some(e);
                ended = true;
            }
        }
        Some((events, ended || p.done()))
    }

    /// `--record`: hands this frame to the encoder (made at the first
    /// frame). False when the recording failed, which ends the loop.
    fn record_frame(&mut self) -> bool {
        let Some(path) = &self.opts.record else {
            return true;
        };
        let (w, h) = (screen_width() as u32, screen_height() as u32);
        let pushed = match &mut self.recorder {
            Some(r) => r.push(&screen_rgba(), w, h),
            None => record::Recorder::new(path, w, h, self.opts.record_fps, self.opts.record_scale)
                .and_then(|mut r| {
                    r.push(&screen_rgba(), w, h)?;
                    self.recorder = Some(r);
                    Ok(())
                }),
        };
        match pushed {
            Ok(()) => true,
            Err(e) => {
                self.report.borrow_mut().recording = Some(Err(e));
                false
            }
        }
    }

    /// `--control-stdin`: answers the commands read so far; true after
    /// `quit`.
    fn control(&self, app: &App) -> bool {
        let Some(rx) = &self.control else {
            return false;
        };
        let mut quit = false;
        while let Ok(line) = rx.try_recv() {
            quit |= control_command(app, line.trim());
        }
        quit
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
        player: None,
        recorder: None,
        control: None,
    };
    frames.player = frames.opts.script.clone().map(|lines| {
        script::Player::new(lines, Pt::new(screen_width() / 2.0, screen_height() / 2.0))
    });
    frames.control = frames.opts.control_stdin.then(control_lines);
    let mut last = Instant::now();
    loop {
        let frame_start = Instant::now();
        let dt = match &frames.opts.record {
            Some(_) => 1.0 / frames.opts.record_fps.max(1) as f32,
            None => (frame_start - last).as_secs_f32().min(0.1),
        };
        last = frame_start;
        let layout = Layout::new(screen_width(), screen_height());
        let ui = Ui::build(&app, &layout);
        frames.announce(&app, &ui, &layout);
        let (mx, my) = mouse_position();
        let mouse = Pt::new(mx, my);
        let (events, script_ended) = match frames.play(&mut app, &ui, dt) {
            Some(played) => played,
            None => (frames.input(&app, &ui, mouse), false),
        };
        for ev in events {
            if frames.opts.test_events && !matches!(ev, UiEvent::SetSpeed(_)) {
                say(&format!("event: {ev:?}"));
            }
            app.handle(ev);
        }
        frames.script_step(&mut app);
        app.update(if frozen { 0.0 } else { dt });
        frames.notices(&app);

        let ui = Ui::build(&app, &layout);
        let pointer = frames.player.as_ref().map_or(mouse, |p| p.pointer);
        // No clear: the cached chrome layer covers the whole window.
        draw::draw_frame(&fonts, &app, &ui, pointer, &mut cache);
        if let Some(p) = &frames.player {
            draw_overlay(&fonts, &ui, p.caption.as_deref(), p.pointer, p.pressed);
        }
        if !frames.record_frame() || frames.control(&app) || script_ended || frames.finish(&cache) {
            break;
        }
        next_frame().await;
        if !matches!(frames.script, Script::Bench { .. }) && frames.opts.record.is_none() {
            let budget = Duration::from_secs_f64(1.0 / MAX_FPS);
            if let Some(rest) = budget.checked_sub(frame_start.elapsed()) {
                std::thread::sleep(rest);
            }
        }
    }
    if let Some(r) = frames.recorder.take() {
        let mut rep = frames.report.borrow_mut();
        if rep.recording.is_none() {
            rep.recording = Some(r.finish());
        }
    }
}

/// What was drawn this frame, as opaque RGBA rows from the top (the
/// framebuffer's rows run from the bottom, and its alpha means nothing).
fn screen_rgba() -> Vec<u8> {
    let image = macroquad::texture::get_screen_data();
    let row = usize::from(image.width) * 4;
    let mut out = Vec::with_capacity(image.bytes.len());
    for r in image.bytes.chunks_exact(row).rev() {
        out.extend_from_slice(r);
    }
    for px in out.chunks_exact_mut(4) {
        px[3] = 255;
    }
    out
}

/// Saves what was drawn this frame as a PNG, atomically (a temporary file
/// beside it, then a rename), so a reader never sees half an image.
fn save_screenshot(path: &Path) -> Result<PathBuf, String> {
    let (w, h) = (screen_width() as u32, screen_height() as u32);
    let rgba = screen_rgba();
    let png = encode_png(&rgba, w, h).map_err(|e| format!("cannot encode the screenshot: {e}"))?;
    workshop::pddl::export::write_atomically(path, png)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path.to_path_buf())
}

fn encode_png(rgba: &[u8], w: u32, h: u32) -> Result<Vec<u8>, png::EncodingError> {
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, w, h);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header()?;
        writer.write_image_data(rgba)?;
    }
    Ok(bytes)
}

/// The lines of stdin, read on their own thread (`--control-stdin`).
fn control_lines() -> Receiver<String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let stdin = std::io::stdin();
        let mut line = String::new();
        while stdin.read_line(&mut line).is_ok_and(|n| n > 0) {
            if tx.send(std::mem::take(&mut line)).is_err() {
                break;
            }
        }
    });
    rx
}

/// Answers one `--control-stdin` command on stdout; true for `quit`.
fn control_command(app: &App, line: &str) -> bool {
    let (cmd, arg) = line.split_once(' ').unwrap_or((line, ""));
    match cmd {
        "state" => say(&state_line(app)),
        "screenshot" if !arg.is_empty() => match save_screenshot(Path::new(arg.trim())) {
            Ok(p) => say(&format!("screenshot: {}", p.display())),
            Err(e) => say(&format!("screenshot failed: {e}")),
        },
        "quit" => return true,
        "" => {}
        other => say(&format!(
            "unknown command `{other}`; use state, screenshot PATH or quit"
        )),
    }
    false
}

/// One line on the app's state, for tests that drive the window.
fn state_line(app: &App) -> String {
    let invariants = match app.world.check_invariants() {
        Ok(()) => "ok".to_string(),
        Err(e) => format!("broken ({e})"),
    };
    format!(
        "state: invariants {invariants}; planning {}; executing {}; plan {}; goal {}; define goal {}; notices {}",
        app.is_planning(),
        app.is_executing(),
        app.plan.as_ref().map_or(0, |p| p.plan.steps.len()),
        if app.goal.holds(&app.world) { "reached" } else { "open" },
        app.define_goal,
        app.notices.len()
    )
}

/// The script's caption, and the pointer (an arrow, filled while the
/// button is held), which a recording would not show otherwise. The
/// caption sits in the upper part of the workspace, below the arms'
/// rail: the goal view below, where blocks are dragged, stays visible.
fn draw_overlay(fonts: &draw::Fonts, ui: &Ui, caption: Option<&str>, pointer: Pt, pressed: bool) {
    if let Some(text) = caption {
        let area = ui.scene.area;
        let size = (screen_height() * 0.028).clamp(14.0, 28.0);
        let dims = measure_text(text, Some(&fonts.bold), size as u16, 1.0);
        let pad = size * 0.6;
        let bw = (dims.width + 2.0 * pad).min(screen_width());
        let bh = size + 2.0 * pad * 0.8;
        let x = (area.x + (area.w - bw) / 2.0).max(0.0);
        let y = area.y + area.h * 0.3;
        draw_rectangle(x, y, bw, bh, Color::new(0.08, 0.09, 0.11, 0.86));
        draw_text_ex(
            text,
            x + pad,
            y + bh / 2.0 + dims.offset_y / 2.0,
            TextParams {
                font: Some(&fonts.bold),
                font_size: size as u16,
                color: Color::new(1.0, 1.0, 1.0, 1.0),
                ..Default::default()
            },
        );
    }
    let (x, y) = (pointer.x, pointer.y);
    let s = 18.0;
    let outline = Color::new(1.0, 1.0, 1.0, 1.0);
    let fill = if pressed {
        Color::new(0.85, 0.2, 0.15, 1.0)
    } else {
        Color::new(0.1, 0.1, 0.1, 1.0)
    };
    let tip = vec2(x, y);
    draw_triangle(
        tip,
        vec2(x - 2.0, y + s + 3.0),
        vec2(x + s * 0.75, y + s * 0.7),
        outline,
    );
    draw_triangle(
        vec2(x + 0.5, y + 2.5),
        vec2(x - 0.2, y + s),
        vec2(x + s * 0.6, y + s * 0.68),
        fill,
    );
}
