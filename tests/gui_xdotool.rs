//! Drives the real window as a person would: under Xvfb, `xdotool` moves
//! the mouse onto the Plan button and clicks, waits for the plan, then
//! clicks Execute Plan and waits until the app reports the goal reached.
//! The app runs with `--test-events`, which prints the button rectangles
//! (window coordinates) whenever they change, every UI event, every notice
//! and the arrangement whenever the world changes at rest to stdout.

mod gui_support;

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{self, Receiver};
use std::time::{Duration, Instant};

use gui_support::{armplan, gui_tools_present, scenario, Xvfb};

/// One window test at a time: two `Xvfb::start` at once may pick the same
/// display number.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

struct App {
    child: Child,
    lines: Receiver<String>,
    seen: Vec<String>,
}

impl App {
    /// Waits for a line starting with `prefix` (at most `secs` seconds).
    fn wait_for(&mut self, prefix: &str, secs: u64) -> String {
        let deadline = Instant::now() + Duration::from_secs(secs);
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok(l) => {
                    self.seen.push(l.clone());
                    if l.starts_with(prefix) {
                        return l;
                    }
                }
                Err(_) => panic!(
                    "no `{prefix}` line within {secs} s; the app printed:\n{}",
                    self.seen.join("\n")
                ),
            }
        }
    }

    /// The centre of button `name` from the `button NAME x y w h` lines
    /// (the latest, for menu entries printed each time a menu opens).
    fn button_centre(&self, name: &str) -> (i32, i32) {
        let line = self
            .seen
            .iter()
            .rev()
            .find(|l| l.starts_with(&format!("button {name} ")))
            .unwrap_or_else(|| panic!("no button {name} in {:?}", self.seen));
        let n: Vec<f32> = line
            .split_whitespace()
            .skip(2)
            .map(|v| v.parse().unwrap())
            .collect();
        ((n[0] + n[2] / 2.0) as i32, (n[1] + n[3] / 2.0) as i32)
    }
}

impl Drop for App {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn xdotool(display: &str, args: &[&str]) -> String {
    let out = Command::new("xdotool")
        .env("DISPLAY", display)
        .args(args)
        .output()
        .expect("run xdotool");
    assert!(
        out.status.success(),
        "xdotool {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

fn click(display: &str, window: &str, (x, y): (i32, i32)) {
    xdotool(
        display,
        &[
            "mousemove",
            "--window",
            window,
            &x.to_string(),
            &y.to_string(),
        ],
    );
    // Let a frame see the pointer over the button before pressing.
    std::thread::sleep(Duration::from_millis(150));
    xdotool(display, &["click", "1"]);
}

#[test]
fn clicking_plan_then_execute_reaches_the_goal() {
    if !gui_tools_present(&["Xvfb", "xdotool"]) {
        return;
    }
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let x = Xvfb::start(1280, 800);
    let (mut app, window) = start(&x, &scenario("simple-stack"));

    click(&x.display, &window, app.button_centre("Plan"));
    app.wait_for("event: Press(Plan)", 20);
    app.wait_for("notice: info: plan found", 120);

    click(&x.display, &window, app.button_centre("Execute"));
    app.wait_for("event: Press(Execute)", 20);
    let done = app.wait_for("notice: info: goal reached", 120);
    assert_eq!(done, "notice: info: goal reached");
    assert!(
        !app.seen.iter().any(|l| l.starts_with("notice: error")),
        "errors: {:?}",
        app.seen
    );
}

/// Starts the window on `scenario` and waits until it is ready.
fn start(x: &Xvfb, scenario: &std::path::Path) -> (App, String) {
    start_with(x, scenario, &[])
}

/// [`start`] with more arguments for `armplan gui`.
fn start_with(x: &Xvfb, scenario: &std::path::Path, more: &[&str]) -> (App, String) {
    let mut child = Command::new(armplan())
        .env("DISPLAY", &x.display)
        .args(["gui", "--test-events", "--size", "1280x800", "--scenario"])
        .arg(scenario)
        .args(more)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("start armplan gui");
    let stdout = child.stdout.take().expect("piped stdout");
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let mut app = App {
        child,
        lines: rx,
        seen: Vec::new(),
    };
    app.wait_for("ready", 60);
    let window = xdotool(&x.display, &["search", "--sync", "--name", "armplan"]);
    let window = window.lines().next().expect("a window id").to_string();
    (app, window)
}

/// Load Plan lists the plan files next to the scenario; choosing one
/// checks it and makes it the plan that Execute Plan runs.
#[test]
fn loading_a_plan_file_then_execute_reaches_the_goal() {
    if !gui_tools_present(&["Xvfb", "xdotool"]) {
        return;
    }
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = gui_support::Scratch::new("load-plan");
    let sc = dir.0.join("simple-stack.toml");
    std::fs::copy(scenario("simple-stack"), &sc).unwrap();
    std::fs::write(
        dir.0.join("tower.plan"),
        "(pick-up arm1 block_b table1)\n(stack arm1 block_b block_c)\n\
         (pick-up arm1 block_a table1)\n(stack arm1 block_a block_b)\n; cost = 4 (unit cost)\n",
    )
    .unwrap();
    let x = Xvfb::start(1280, 800);
    let (mut app, window) = start(&x, &sc);

    click(&x.display, &window, app.button_centre("LoadPlan"));
    app.wait_for("event: Press(LoadPlan)", 20);
    app.wait_for("button PlanFile(0) ", 20);
    click(&x.display, &window, app.button_centre("PlanFile(0)"));
    let loaded = app.wait_for("notice: info: plan loaded from ", 20);
    assert!(
        loaded.ends_with("tower.plan: 4 steps, cost 4, makespan 4"),
        "{loaded}"
    );

    click(&x.display, &window, app.button_centre("Execute"));
    app.wait_for("event: Press(Execute)", 20);
    app.wait_for("notice: info: goal reached", 120);
    assert!(
        !app.seen.iter().any(|l| l.starts_with("notice: error")),
        "errors: {:?}",
        app.seen
    );
}

/// The arrangement line the window prints (`world t=N: ...`), written
/// here independently from the model's accessors.
fn arrangement(world: &workshop::world::World) -> String {
    let ws = world.workspace();
    let mut parts: Vec<String> = ws
        .zones()
        .iter()
        .enumerate()
        .map(|(z, zone)| {
            let stacks: Vec<String> = world.all_stacks()[z]
                .iter()
                .map(|s| {
                    let names: Vec<String> = s.iter().map(|&b| ws.block_name(b)).collect();
                    names.join(" ")
                })
                .collect();
            let shown = if stacks.is_empty() {
                "-".to_string()
            } else {
                stacks.join(" | ")
            };
            format!("{}: {shown}", zone.name)
        })
        .collect();
    for arm in ws.arms() {
        if let Some(b) = world.held(arm.id) {
            parts.push(format!("{} holds {}", arm.name, ws.block_name(b)));
        }
    }
    parts.join("; ")
}

/// The Schedule view: a click on a Gantt bar selects that plan step and
/// shows the world when its time step is done; a click on the timeline
/// jumps back to an earlier time step. The expected worlds come from the
/// same plan made here with the model library and replayed step by step.
#[test]
fn clicking_a_gantt_bar_and_the_timeline_shows_the_state_at_that_time() {
    if !gui_tools_present(&["Xvfb", "xdotool"]) {
        return;
    }
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let sc_path = scenario("five-blocks-two-arms");
    let sc = workshop::scenario::Scenario::load(&sc_path).unwrap();
    let planned = workshop::planning::plan(
        &sc.world,
        &sc.goal,
        &sc.name,
        &planners::NativePlanner,
        &workshop::planning::parse_config("astar(lmcut())").unwrap(),
        &planners::Limits::default(),
    )
    .unwrap();
    let sol = planned.solution.unwrap();
    let executor = sol.executor(&sc.world);
    let world_at = |t: usize| {
        let mut w = sc.world.clone();
        for steps in &sol.schedule.time_steps[..t] {
            for &i in steps {
                executor.apply_index(&mut w, i).unwrap();
            }
        }
        arrangement(&w)
    };
    let x = Xvfb::start(1280, 800);
    let (mut app, window) = start_with(&x, &sc_path, &["--view", "schedule"]);
    click(&x.display, &window, app.button_centre("Plan"));
    app.wait_for("notice: info: plan found", 120);
    app.wait_for("timeline ", 20);

    // The bar of the plan's fourth step.
    let k = 3;
    let t = sol.schedule.time_of[k] + 1;
    click(&x.display, &window, app.button_centre(&format!("Bar({k})")));
    app.wait_for(&format!("event: Press(Bar({k}))"), 20);
    let shown = app.wait_for("world t=", 20);
    assert_eq!(shown, format!("world t={t}: {}", world_at(t)));

    // The timeline, one time step from its start.
    let line = app
        .seen
        .iter()
        .rev()
        .find(|l| l.starts_with("timeline "))
        .cloned()
        .unwrap();
    let n: Vec<f32> = line
        .split_whitespace()
        .skip(1)
        .map(|v| v.parse().unwrap())
        .collect();
    let (tx, ty, tw, th, makespan) = (n[0], n[1], n[2], n[3], n[4] as usize);
    assert_eq!(makespan, sol.schedule.makespan());
    let col = tw / makespan as f32;
    let at = ((tx + col) as i32, (ty + th / 2.0) as i32);
    click(&x.display, &window, at);
    app.wait_for("event: Seek(1)", 20);
    let shown = app.wait_for("world t=", 20);
    assert_eq!(shown, format!("world t=1: {}", world_at(1)));
    assert!(
        !app.seen.iter().any(|l| l.starts_with("notice: error")),
        "errors: {:?}",
        app.seen
    );
}
