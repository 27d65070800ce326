//! The window's event stream through the app's state machine: what the
//! frame loop of `crate::gui` does with real input (build the widgets from
//! the state and the window size, turn a press, a release or a key into
//! [`UiEvent`]s, let the app handle them, advance a frame), without a
//! window. Planning runs on its background threads as in the window, so
//! events arrive during planning and during execution.
//!
//! One input is one user action (8 bytes: what, and where or which): a
//! click on a widget, a click anywhere, a drag of a goal block to a point,
//! a key, a drag of the speed slider, a few frames, or a window resize.
//! The app lives across inputs and is rebuilt every [`RESET_EVERY`]
//! inputs; a failure saves the actions since the last rebuild. After each
//! action the world's invariants must hold, and handling the action must
//! not take longer than [`SLOW`] (the window would freeze).

use std::time::{Duration, Instant};

use rand::rngs::StdRng;
use rand::Rng;

use crate::gui::app::{App, UiEvent};
use crate::gui::geom::Pt;
use crate::gui::layout::Layout;
use crate::gui::planning::Backends;
use crate::gui::ui::{Key, Ui};

use super::Target;

/// Inputs between two rebuilds of the app.
pub const RESET_EVERY: usize = 256;
/// Longer than this for one action freezes the window noticeably.
pub const SLOW: Duration = Duration::from_secs(2);
const ACTION: usize = 8;

const KEYS: [Key; 31] = [
    Key::Char('e'),
    Key::Char('g'),
    Key::Char('p'),
    Key::Char('x'),
    Key::Char('s'),
    Key::Char('r'),
    Key::Char('l'),
    Key::Char('c'),
    Key::Char('k'),
    Key::Char('b'),
    Key::Char('-'),
    Key::Char('+'),
    Key::Char('1'),
    Key::Char('2'),
    Key::Char('3'),
    Key::Char('4'),
    Key::Char('9'),
    Key::Char('P'),
    Key::Char('X'),
    Key::Char('?'),
    Key::Space,
    Key::Escape,
    Key::Enter,
    Key::Char('='),
    Key::Char('t'),
    Key::Char('v'),
    Key::Char('m'),
    Key::Left,
    Key::Right,
    Key::PageUp,
    Key::PageDown,
];

pub struct Events {
    app: App,
    size: (f32, f32),
    since_reset: Vec<u8>,
    scratch: tempfile::TempDir,
}

impl Events {
    pub fn new() -> anyhow::Result<Events> {
        let scratch = tempfile::tempdir()?;
        Ok(Events {
            app: new_app(&scratch),
            size: (1280.0, 800.0),
            since_reset: Vec::new(),
            scratch,
        })
    }
}

fn new_app(scratch: &tempfile::TempDir) -> App {
    let scenarios =
        crate::gui::app::list_scenarios(std::path::Path::new(crate::repo::SCENARIO_DIR));
    let mut app = App::new(
        workshop::scenario::Scenario::default_scenario(),
        "built-in".into(),
        scenarios,
        Backends::native_only("the fuzzer runs the native planner only"),
    );
    // Extract Initial State writes here, not into the working directory.
    app.extract_path = scratch.path().join("problem.pddl");
    app.time_limit = Duration::from_secs(2);
    app
}

/// A point of the window from two bytes each for x and y.
fn point(b: &[u8], (w, h): (f32, f32)) -> Pt {
    let x = u16::from_le_bytes([b[0], b[1]]) as f32 / 65535.0 * w;
    let y = u16::from_le_bytes([b[2], b[3]]) as f32 / 65535.0 * h;
    Pt::new(x, y)
}

impl Events {
    /// One action: the events it gives, as the frame loop would produce
    /// them, handled by the app, then a frame.
    fn act(&mut self, a: &[u8]) {
        let app = &mut self.app;
        let layout = Layout::new(self.size.0, self.size.1);
        let ui = Ui::build(app, &layout);
        let events: Vec<UiEvent> = match a[0] % 8 {
            // A click on a widget (menus included), the most common action.
            0 | 1 => match widget_centre(&ui, a[1]) {
                Some(p) => press_and_release(app, &layout, &ui, p, p),
                None => Vec::new(),
            },
            // A click anywhere.
            2 => {
                let p = point(&a[1..5], self.size);
                press_and_release(app, &layout, &ui, p, p)
            }
            // A drag of a goal block (or of whatever is there) to a point.
            3 => {
                let from =
                    goal_block_centre(&ui, a[1]).unwrap_or_else(|| point(&a[1..5], self.size));
                press_and_release(app, &layout, &ui, from, point(&a[3..7], self.size))
            }
            4 => ui
                .key(app, KEYS[a[1] as usize % KEYS.len()])
                .into_iter()
                .collect(),
            // The speed slider, dragged to a point.
            5 => vec![UiEvent::SetSpeed(
                ui.speed_at(ui.slider.x + ui.slider.w * a[1] as f32 / 255.0),
            )],
            6 => {
                run_frames(app, a);
                Vec::new()
            }
            // A resize, to anything from tiny to large.
            _ => {
                self.size = (80.0 + a[1] as f32 * 10.0, 60.0 + a[2] as f32 * 6.0);
                Vec::new()
            }
        };
        for e in events {
            app.handle(e);
        }
        app.update(0.016);
    }
}

/// The centre of the widget (menu entries included) that `pick` chooses,
/// if there is any widget.
fn widget_centre(ui: &Ui, pick: u8) -> Option<Pt> {
    let targets: Vec<Pt> = ui
        .widgets
        .iter()
        .chain(ui.menu.iter().flat_map(|m| m.entries.iter()))
        .map(|w| Pt::new(w.rect.x + w.rect.w / 2.0, w.rect.y + w.rect.h / 2.0))
        .collect();
    (!targets.is_empty()).then(|| targets[pick as usize % targets.len()])
}

/// The centre of the goal block (on the goal view or in its tray) that
/// `pick` chooses, if the goal view shows any block.
fn goal_block_centre(ui: &Ui, pick: u8) -> Option<Pt> {
    let blocks: Vec<Pt> = ui
        .goal
        .blocks
        .iter()
        .map(|(_, r, _)| *r)
        .chain(ui.goal.tray_blocks.iter().map(|(_, r)| *r))
        .map(|r| Pt::new(r.x + r.w / 2.0, r.y + r.h / 2.0))
        .collect();
    (!blocks.is_empty()).then(|| blocks[pick as usize % blocks.len()])
}

/// A press at `from`, whose event the app handles at once, and a release
/// at `to` on the widgets rebuilt from the new state: the events of the
/// release, still to be handled.
fn press_and_release(app: &mut App, layout: &Layout, ui: &Ui, from: Pt, to: Pt) -> Vec<UiEvent> {
    if let Some(e) = ui.pointer_down(app, from) {
        app.handle(e);
    }
    let ui = Ui::build(app, layout);
    ui.pointer_up(app, to).into_iter().collect()
}

/// Frames, as the window draws them (up to a tenth of a second each),
/// with a real pause so that planning threads progress.
fn run_frames(app: &mut App, a: &[u8]) {
    for _ in 0..1 + a[1] % 8 {
        app.update(a[2] as f32 / 255.0 * 0.1);
    }
    if a[3].is_multiple_of(4) {
        std::thread::sleep(Duration::from_micros(200));
    }
}

impl Target for Events {
    fn input(&mut self, rng: &mut StdRng) -> Vec<u8> {
        (0..ACTION).map(|_| rng.gen()).collect()
    }

    fn run(&mut self, input: &[u8]) -> Result<(), String> {
        if self.since_reset.len() >= RESET_EVERY * ACTION {
            self.app = new_app(&self.scratch);
            self.size = (1280.0, 800.0);
            self.since_reset.clear();
        }
        self.since_reset.extend_from_slice(input);
        let mut a = [0u8; ACTION];
        for (d, s) in a.iter_mut().zip(input) {
            *d = *s;
        }
        let start = Instant::now();
        self.act(&a);
        let took = start.elapsed();
        self.app
            .world
            .check_invariants()
            .map_err(|e| format!("the world breaks an invariant: {e}"))?;
        if took > SLOW {
            return Err(format!(
                "one action took {:.1} s: the window would freeze",
                took.as_secs_f64()
            ));
        }
        Ok(())
    }

    fn artefact(&self, _input: &[u8]) -> Vec<u8> {
        self.since_reset.clone()
    }
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;

    /// Short monkey runs through the real widget layout: every action
    /// keeps the world consistent, and in most runs some action plans (a
    /// run can wander off into menus and goal edits; over four runs of a
    /// thousand actions, planning has to happen).
    #[test]
    fn a_thousand_random_actions_keep_the_world_consistent() {
        let mut runs_that_planned = 0;
        for seed in 0..4 {
            let mut events = Events::new().unwrap();
            let mut rng = StdRng::seed_from_u64(seed);
            let mut planned = false;
            for i in 0..1000 {
                let input = events.input(&mut rng);
                assert_eq!(events.run(&input), Ok(()), "seed {seed}, action {i}");
                planned |= events.app.plan.is_some();
            }
            runs_that_planned += usize::from(planned);
        }
        assert!(runs_that_planned > 0, "no run found a plan");
    }
}
