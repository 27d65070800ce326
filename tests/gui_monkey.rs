//! The monkey test of the real window: under Xvfb, `xdotool` gives the
//! window 2000 random clicks (on its widgets and anywhere), drags and key
//! presses from a seeded generator, also while a plan is being computed
//! and executed. The window must not crash or hang: every `state` probe
//! (read by `--control-stdin`) is answered within seconds, the world's
//! invariants hold at every probe, and at the end the window still
//! answers and takes a screenshot that is a real picture.
//!
//! The app runs in a scratch folder, where Extract writes its
//! `problem.pddl`. Skips with a `SKIPPED:` line without Xvfb or xdotool
//! (a failure under `ARMPLAN_REQUIRE_GUI=1`).

mod gui_support;

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{self, Receiver};
use std::time::{Duration, Instant};

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use gui_support::{armplan, gui_tools_present, read_png, scenario, Scratch, Xvfb};

const ACTIONS: usize = 2000;
const SEED: u64 = 18;
/// Actions per xdotool call (one process start each).
const BATCH: usize = 10;
/// Seconds between two actions: about two frames of the window.
const GAP: &str = "0.03";
const WIDTH: u32 = 1280;
const HEIGHT: u32 = 800;

/// xdotool key names the window has shortcuts for, and a few it has not.
const KEYS: &[&str] = &[
    "p",
    "x",
    "s",
    "r",
    "space",
    "g",
    "e",
    "k",
    "l",
    "o",
    "b",
    "c",
    "Escape",
    "Return",
    "plus",
    "minus",
    "equal",
    "1",
    "2",
    "3",
    "9",
    "BackSpace",
    "Up",
    "Down",
    "a",
    "z",
    "Tab",
];

struct Window {
    child: Child,
    stdin: ChildStdin,
    lines: Receiver<String>,
    seen: Vec<String>,
    /// Every line that reports a panic.
    panics: Vec<String>,
    /// The UI events the window reported handling.
    events: usize,
    buttons: BTreeMap<String, (i32, i32, i32, i32)>,
}

impl Window {
    /// Takes the lines printed so far (noting widget rectangles).
    fn drain(&mut self) {
        while let Ok(l) = self.lines.try_recv() {
            self.note(l);
        }
    }

    fn note(&mut self, l: String) {
        if let Some(rest) = l.strip_prefix("button ") {
            let parts: Vec<&str> = rest.split_whitespace().collect();
            if parts.len() == 5 {
                let n: Vec<i32> = parts[1..]
                    .iter()
                    .filter_map(|v| v.parse::<f32>().ok().map(|f| f as i32))
                    .collect();
                if n.len() == 4 {
                    self.buttons
                        .insert(parts[0].to_string(), (n[0], n[1], n[2], n[3]));
                }
            }
        }
        if l.starts_with("event: ") {
            self.events += 1;
        }
        if l.contains("panicked") {
            self.panics.push(l.clone());
        }
        // Keep the tail only: the event lines of 2000 actions are many.
        if self.seen.len() > 400 {
            self.seen.drain(..200);
        }
        self.seen.push(l);
    }

    fn wait_for(&mut self, prefix: &str, secs: u64) -> String {
        let deadline = Instant::now() + Duration::from_secs(secs);
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok(l) => {
                    let hit = l.starts_with(prefix);
                    self.note(l.clone());
                    if hit {
                        return l;
                    }
                }
                Err(_) => panic!(
                    "the window gave no `{prefix}` line within {secs} s (hung or crashed: {:?}); \
                     its last lines:\n{}",
                    self.child.try_wait(),
                    self.seen.join("\n")
                ),
            }
        }
    }

    /// Asks for the state line; checks the invariants hold.
    fn probe(&mut self) -> String {
        self.drain();
        writeln!(self.stdin, "state").expect("the window's stdin is open");
        self.stdin.flush().expect("flush stdin");
        let state = self.wait_for("state: ", 15);
        assert!(
            state.starts_with("state: invariants ok;"),
            "the world breaks an invariant: {state}"
        );
        state
    }

    fn assert_alive(&mut self) {
        if let Ok(Some(status)) = self.child.try_wait() {
            self.drain();
            panic!(
                "the window exited ({status}); its last lines:\n{}",
                self.seen.join("\n")
            );
        }
    }
}

impl Drop for Window {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn xdotool(display: &str, args: &[String]) {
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
}

/// The xdotool commands of one random action. A click is a press and a
/// release with no delay (the window may see both in one frame, as it
/// would a fast click); a drag has a moment between its moves; each action
/// is followed by [`GAP`], so that the next one falls in a later frame
/// (presses within one frame would merge).
fn action(rng: &mut StdRng, w: &Window, win: &str) -> Vec<String> {
    let anywhere = |rng: &mut StdRng| {
        (
            rng.gen_range(0..WIDTH as i32),
            rng.gen_range(0..HEIGHT as i32),
        )
    };
    let mv = |(x, y): (i32, i32)| format!("mousemove --window {win} {x} {y}");
    let text = match rng.gen_range(0..100) {
        // A click on a widget (buttons, menu entries seen so far).
        0..=39 if !w.buttons.is_empty() => {
            let i = rng.gen_range(0..w.buttons.len());
            let (_, &(x, y, bw, bh)) = w.buttons.iter().nth(i).expect("a button");
            format!("{} click --delay 0 1", mv((x + bw / 2, y + bh / 2)))
        }
        // A click anywhere.
        0..=59 => format!("{} click --delay 0 1", mv(anywhere(rng))),
        // A drag from anywhere to anywhere, mostly starting in the goal
        // view (the lower part of the window), where blocks are dragged.
        60..=74 => {
            let (x0, mut y0) = anywhere(rng);
            if rng.gen_bool(0.7) {
                y0 = rng.gen_range(HEIGHT as i32 * 6 / 10..HEIGHT as i32);
            }
            let (x1, y1) = anywhere(rng);
            format!(
                "{} mousedown 1 sleep 0.02 {} sleep 0.02 {} mouseup 1",
                mv((x0, y0)),
                mv(((x0 + x1) / 2, (y0 + y1) / 2)),
                mv((x1, y1))
            )
        }
        // A key.
        75..=96 => format!("key --delay 0 {}", KEYS[rng.gen_range(0..KEYS.len())]),
        // A pause: planning and execution go on.
        _ => "sleep 0.2".to_string(),
    };
    format!("{text} sleep {GAP}")
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

#[test]
fn two_thousand_random_inputs_leave_the_window_answering() {
    if !gui_tools_present(&["Xvfb", "xdotool"]) {
        return;
    }
    let dir = Scratch::new("monkey");
    let x = Xvfb::start(WIDTH, HEIGHT);
    let mut child = Command::new(armplan())
        .current_dir(&dir.0)
        .env("DISPLAY", &x.display)
        .args(["gui", "--test-events", "--control-stdin"])
        .args(["--size", &format!("{WIDTH}x{HEIGHT}"), "--scenario"])
        .arg(scenario("five-blocks-two-arms"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start armplan gui");
    let stdin = child.stdin.take().expect("piped stdin");
    let (tx, rx) = mpsc::channel();
    for stream in [
        Box::new(child.stdout.take().expect("stdout")) as Box<dyn std::io::Read + Send>,
        Box::new(child.stderr.take().expect("stderr")),
    ] {
        let tx = tx.clone();
        std::thread::spawn(move || {
            for line in BufReader::new(stream).lines().map_while(Result::ok) {
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
    }
    let mut w = Window {
        child,
        stdin,
        lines: rx,
        seen: Vec::new(),
        panics: Vec::new(),
        events: 0,
        buttons: BTreeMap::new(),
    };
    w.wait_for("ready", 60);
    let out = Command::new("xdotool")
        .env("DISPLAY", &x.display)
        .args(["search", "--sync", "--name", "armplan"])
        .output()
        .expect("xdotool search");
    let win = String::from_utf8_lossy(&out.stdout)
        .lines()
        .next()
        .expect("a window id")
        .to_string();

    let started = Instant::now();
    let mut rng = StdRng::seed_from_u64(SEED);
    let mut busy_probes = 0;
    let mut done = 0;
    while done < ACTIONS {
        // Every 200 actions: plan and execute, then go on at once, so that
        // the monkey also plays while the plan is computed and executed.
        if done % 200 == 0 {
            let cmds: Vec<String> = ["key", "Escape", "key", "p", "sleep", "0.4", "key", "x"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            xdotool(&x.display, &cmds);
            let state = w.probe();
            if state.contains("planning true") || state.contains("executing true") {
                busy_probes += 1;
            }
        }
        let mut cmds = Vec::new();
        for _ in 0..BATCH.min(ACTIONS - done) {
            cmds.extend(action(&mut rng, &w, &win));
            done += 1;
        }
        xdotool(&x.display, &cmds);
        w.drain();
        w.assert_alive();
        if done % 100 == 0 {
            w.probe();
        }
        if done % 500 == 0 {
            eprintln!(
                "monkey: {done} actions in {:.1} s",
                started.elapsed().as_secs_f64()
            );
        }
    }

    // Still answering: a state line and a real screenshot.
    w.assert_alive();
    w.probe();
    let shot = dir.0.join("after-monkey.png");
    writeln!(w.stdin, "screenshot {}", shot.display()).expect("stdin");
    w.stdin.flush().expect("flush");
    let line = w.wait_for("screenshot", 20);
    assert_eq!(line, format!("screenshot: {}", shot.display()));
    let pic = read_png(&shot);
    assert_eq!((pic.width, pic.height), (WIDTH, HEIGHT));
    assert!(
        pic.colours() > 50,
        "a blank screenshot: {} colours",
        pic.colours()
    );
    assert!(
        busy_probes > 0,
        "no probe found the window planning or executing"
    );
    assert!(w.panics.is_empty(), "a thread panicked: {:?}", w.panics);
    eprintln!(
        "monkey: the window handled {} UI events; {busy_probes} of {} probes found it planning or executing",
        w.events,
        ACTIONS / 200
    );
    // Most actions are clicks on widgets and keys with a shortcut, each an
    // event; clicks on empty space and some keys are none.
    assert!(
        w.events > ACTIONS / 4,
        "only {} UI events for {ACTIONS} actions: the input does not reach the window",
        w.events
    );
    writeln!(w.stdin, "quit").expect("stdin");
    w.stdin.flush().expect("flush");
    let deadline = Instant::now() + Duration::from_secs(20);
    while Instant::now() < deadline {
        if let Ok(Some(status)) = w.child.try_wait() {
            assert!(status.success(), "the window exited with {status}");
            return;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    panic!("the window did not quit within 20 s of `quit`");
}
