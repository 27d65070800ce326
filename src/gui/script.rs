//! UI event scripts: `armplan gui --script FILE` plays one in the real
//! window (and `--record OUT` films it), as a person would use the window.
//!
//! A script is a text file, one command a line, `#` starting a comment:
//!
//! | command | does |
//! |---|---|
//! | `wait SECONDS` | lets the window run |
//! | `click NAME` | moves the pointer onto a widget and clicks it; NAME as `--test-events` prints it (`Plan`, `Backend(FastDownward)`, `Config(2)`) |
//! | `key KEY` | presses a key: one character, `Space`, `Enter`, `Escape`, `Backspace`, `Up`, `Down` |
//! | `drag BLOCK to TARGET` | in Define Goal, drags a goal block onto a block, a zone, `any` (the "any table" column) or `tray` |
//! | `scenario NAME` | opens Load Scenario and picks the scenario NAME |
//! | `config TEXT` | opens the configuration menu and picks the entry TEXT |
//! | `open FILE` | loads a scenario file that is not in the list (relative to the working directory) |
//! | `until planned [SECONDS]` | waits until the planner has finished (at most SECONDS, default 300) |
//! | `until executed [SECONDS]` | waits until the execution has ended (default 300) |
//! | `caption TEXT` | shows TEXT along the bottom of the window until the next `caption` (`caption` alone clears it) |
//!
//! [`parse`] checks the syntax (errors name line and column); [`Player`]
//! plays the commands frame by frame: pointer moves take
//! [`MOVE_SECONDS`], so that the pointer, which the recorder draws, glides
//! as a hand would move it. Names that depend on the window's state (a
//! widget, a block) are looked up when their command plays; one that does
//! not exist ends the script with an error naming its line. Pure: no
//! macroquad, driven by [`Player::frame`] with the frame's [`Ui`].

use std::path::PathBuf;

use workshop::world::BlockId;

use super::app::{App, ButtonId, Menu, UiEvent};
use super::geom::Pt;
use super::ui::{self, Key, Ui};

/// How long a pointer move to a widget or a drop place takes.
pub const MOVE_SECONDS: f32 = 0.6;

/// The default limit of `until`.
pub const UNTIL_SECONDS: f32 = 300.0;

/// What `until` waits for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Condition {
    Planned,
    Executed,
}

/// Where a dragged block goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Place {
    /// A block or a zone, by name.
    Named(String),
    Any,
    Tray,
}

/// One script command.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    Wait(f32),
    Click(String),
    Key(Key),
    Drag { block: String, to: Place },
    Scenario(String),
    Config(String),
    Open(PathBuf),
    Until(Condition, f32),
    Caption(Option<String>),
}

/// A command with the line it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    pub line: usize,
    pub command: Command,
}

/// A script error: where, and what.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{line}:{column}: {message}")]
pub struct ScriptError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

fn err(line: usize, column: usize, message: impl Into<String>) -> ScriptError {
    ScriptError {
        line,
        column,
        message: message.into(),
    }
}

fn seconds(text: &str, line: usize, column: usize) -> Result<f32, ScriptError> {
    match text.parse::<f32>() {
        Ok(s) if s.is_finite() && (0.0..=3600.0).contains(&s) => Ok(s),
        _ => Err(err(
            line,
            column,
            format!("`{text}` is not a number of seconds between 0 and 3600"),
        )),
    }
}

fn key(text: &str) -> Option<Key> {
    Some(match text {
        "Space" => Key::Space,
        "Enter" => Key::Enter,
        "Escape" => Key::Escape,
        "Backspace" => Key::Backspace,
        "Up" => Key::Up,
        "Down" => Key::Down,
        _ => {
            let mut chars = text.chars();
            let c = chars.next()?;
            if chars.next().is_some() {
                return None;
            }
            Key::Char(c)
        }
    })
}

/// Parses a script.
pub fn parse(text: &str) -> Result<Vec<Line>, ScriptError> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let body = raw.split('#').next().unwrap_or("");
        let trimmed = body.trim_start();
        if trimmed.trim().is_empty() {
            continue;
        }
        let col0 = body.len() - trimmed.len() + 1;
        let (word, rest) = trimmed
            .trim_end()
            .split_once(char::is_whitespace)
            .map_or((trimmed.trim_end(), ""), |(w, r)| (w, r.trim()));
        // The column where the argument starts.
        let arg_col = col0 + trimmed.find(rest).unwrap_or(word.len());
        let need = |what: &str| {
            if rest.is_empty() {
                Err(err(n, col0 + word.len(), format!("`{word}` needs {what}")))
            } else {
                Ok(rest)
            }
        };
        let command = match word {
            "wait" => Command::Wait(seconds(need("a number of seconds")?, n, arg_col)?),
            "click" => Command::Click(need("a widget name")?.to_string()),
            "key" => {
                let k = need("a key")?;
                Command::Key(key(k).ok_or_else(|| {
                    err(
                        n,
                        arg_col,
                        format!(
                            "unknown key `{k}`; use one character, Space, Enter, Escape, \
                             Backspace, Up or Down"
                        ),
                    )
                })?)
            }
            "drag" => drag(need("`BLOCK to TARGET`")?, n, arg_col)?,
            "scenario" => Command::Scenario(need("a scenario name")?.to_string()),
            "config" => Command::Config(need("a search configuration")?.to_string()),
            "open" => Command::Open(PathBuf::from(need("a file")?)),
            "until" => until(need("`planned` or `executed`")?, n, arg_col)?,
            "caption" => Command::Caption((!rest.is_empty()).then(|| rest.to_string())),
            other => {
                return Err(err(
                    n,
                    col0,
                    format!(
                        "unknown command `{other}`; use wait, click, key, drag, scenario, \
                         config, open, until or caption"
                    ),
                ))
            }
        };
        out.push(Line { line: n, command });
    }
    Ok(out)
}

/// The arguments of `drag` (`BLOCK to TARGET`), which start at column
/// `col` of line `n`.
fn drag(args: &str, n: usize, col: usize) -> Result<Command, ScriptError> {
    match args.split_whitespace().collect::<Vec<_>>().as_slice() {
        [block, "to", target] => Ok(Command::Drag {
            block: (*block).to_string(),
            to: match *target {
                "any" => Place::Any,
                "tray" => Place::Tray,
                t => Place::Named(t.to_string()),
            },
        }),
        _ => Err(err(
            n,
            col,
            "expected `drag BLOCK to TARGET` (a block, a zone, `any` or `tray`)",
        )),
    }
}

/// The arguments of `until` (`planned|executed [SECONDS]`), which start at
/// column `col` of line `n`.
fn until(args: &str, n: usize, col: usize) -> Result<Command, ScriptError> {
    let mut parts = args.split_whitespace();
    let cond = match parts.next() {
        Some("planned") => Condition::Planned,
        Some("executed") => Condition::Executed,
        other => {
            return Err(err(
                n,
                col,
                format!(
                    "unknown condition `{}`; use planned or executed",
                    other.unwrap_or("")
                ),
            ))
        }
    };
    let limit = match parts.next() {
        Some(s) => seconds(s, n, col + args.find(s).unwrap_or(0))?,
        None => UNTIL_SECONDS,
    };
    if let Some(extra) = parts.next() {
        return Err(err(
            n,
            col + args.find(extra).unwrap_or(0),
            format!("unexpected `{extra}`"),
        ));
    }
    Ok(Command::Until(cond, limit))
}

/// What the player is doing within the current command.
#[derive(Clone, Debug, PartialEq)]
enum Doing {
    /// About to start the command at `pc`.
    Start,
    Waiting(f32),
    /// Gliding the pointer to `to`; then `then`.
    Moving {
        from: Pt,
        to: Pt,
        t: f32,
        then: AfterMove,
    },
    Until {
        cond: Condition,
        left: f32,
    },
    /// Opened a menu; looking for `id` among its entries (scrolling).
    Seeking {
        id: ButtonId,
        tries: u32,
    },
}

/// The fields of [`Doing::Moving`], for [`Player::moving`].
struct MoveState {
    from: Pt,
    to: Pt,
    t: f32,
    then: AfterMove,
}

#[derive(Clone, Debug, PartialEq)]
enum AfterMove {
    /// Press and release at the target.
    Click,
    /// Release the dragged block at the target.
    Drop,
    /// Press on a goal block, then glide to the drop place.
    PickUp { block: BlockId, to: Place },
}

/// Plays a script, frame by frame.
#[derive(Clone, Debug)]
pub struct Player {
    lines: Vec<Line>,
    pc: usize,
    doing: Doing,
    /// Where the pointer is, in window coordinates.
    pub pointer: Pt,
    /// Whether the pointer's button is held (a drag).
    pub pressed: bool,
    /// The caption to show.
    pub caption: Option<String>,
}

/// The outcome of a frame of the player.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Frame {
    pub events: Vec<UiEvent>,
    /// A scenario file to load (`open`).
    pub open: Option<PathBuf>,
}

fn centre(r: super::geom::Rect) -> Pt {
    Pt::new(r.x + r.w / 2.0, r.y + r.h / 2.0)
}

fn ease(t: f32) -> f32 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

fn block_named(app: &App, name: &str) -> Option<BlockId> {
    let ws = app.world.workspace();
    ws.blocks()
        .iter()
        .position(|b| b.name == name)
        .map(|i| BlockId(i as u32))
}

fn zone_named(app: &App, name: &str) -> Option<usize> {
    app.world
        .workspace()
        .zones()
        .iter()
        .position(|z| z.name == name)
}

/// Where to release a dragged block so that it lands on `to`, if that
/// place is in the goal view.
fn drop_point(app: &App, ui: &Ui, dragged: BlockId, to: &Place) -> Option<Pt> {
    let column_point = |col: usize| {
        let c = ui.goal.geo.columns.get(col)?;
        // Beside any tower of the column, just above the table.
        let p = Pt::new(c.x + c.w * 0.12, ui.goal.geo.floor - ui.goal.geo.unit * 0.2);
        Some(p)
    };
    match to {
        Place::Tray => Some(centre(ui.goal.tray)),
        Place::Any => column_point(ui.goal.any_column?),
        Place::Named(name) => {
            if let Some(b) = block_named(app, name) {
                if b == dragged {
                    return None;
                }
                let (_, r, _) = ui.goal.blocks.iter().find(|(x, _, _)| *x == b)?;
                Some(centre(*r))
            } else {
                column_point(zone_named(app, name)?)
            }
        }
    }
}

impl Player {
    pub fn new(lines: Vec<Line>, pointer: Pt) -> Player {
        Player {
            lines,
            pc: 0,
            doing: Doing::Start,
            pointer,
            pressed: false,
            caption: None,
        }
    }

    /// Whether every command has played.
    pub fn done(&self) -> bool {
        self.pc >= self.lines.len()
    }

    /// The line of the command playing (for messages).
    pub fn line(&self) -> usize {
        self.lines.get(self.pc).map_or(0, |l| l.line)
    }

    fn next(&mut self) {
        self.pc += 1;
        self.doing = Doing::Start;
    }

    fn fail(&self, message: impl std::fmt::Display) -> String {
        format!("script line {}: {message}", self.line())
    }

    fn glide(&mut self, to: Pt, then: AfterMove) {
        self.doing = Doing::Moving {
            from: self.pointer,
            to,
            t: 0.0,
            then,
        };
    }

    /// The widget `name` (as `{:?}` prints its id) of this frame: a button
    /// or an entry of the open menu.
    fn widget(ui: &Ui, name: &str) -> Option<Pt> {
        ui.widgets
            .iter()
            .chain(ui.menu.iter().flat_map(|m| m.entries.iter()))
            .find(|w| format!("{:?}", w.id) == name)
            .map(|w| centre(w.rect))
    }

    /// Plays `dt` seconds of the script: the events to hand to the app
    /// this frame, or an error (naming the script line) that ends it.
    pub fn frame(&mut self, app: &App, ui: &Ui, dt: f32) -> Result<Frame, String> {
        let mut out = Frame::default();
        let Some(line) = self.lines.get(self.pc).cloned() else {
            return Ok(out);
        };
        match self.doing.clone() {
            Doing::Start => self.start(line.command, app, ui, &mut out)?,
            Doing::Waiting(left) => {
                if left - dt <= 0.0 {
                    self.next();
                } else {
                    self.doing = Doing::Waiting(left - dt);
                }
            }
            Doing::Moving { from, to, t, then } => {
                self.moving(MoveState { from, to, t, then }, app, ui, dt, &mut out)?
            }
            Doing::Until { cond, left } => {
                let over = match cond {
                    Condition::Planned => !app.is_planning(),
                    Condition::Executed => !app.is_executing(),
                };
                if over {
                    self.next();
                } else if left - dt <= 0.0 {
                    return Err(self.fail(format!("still not {cond:?} after the time limit")));
                } else {
                    self.doing = Doing::Until {
                        cond,
                        left: left - dt,
                    };
                }
            }
            Doing::Seeking { id, tries } => {
                let name = format!("{id:?}");
                if let Some(p) = Self::widget(ui, &name) {
                    self.glide(p, AfterMove::Click);
                } else if tries > 40 || ui.menu.is_none() {
                    return Err(self.fail(format!("no menu entry `{name}`")));
                } else {
                    out.events.push(UiEvent::ScrollMenu(1));
                    self.doing = Doing::Seeking {
                        id,
                        tries: tries + 1,
                    };
                }
            }
        }
        Ok(out)
    }

    /// Starts the script line `command`: events go to `out`.
    fn start(
        &mut self,
        command: Command,
        app: &App,
        ui: &Ui,
        out: &mut Frame,
    ) -> Result<(), String> {
        match command {
            Command::Wait(s) => self.doing = Doing::Waiting(s),
            Command::Click(name) => match Self::widget(ui, &name) {
                Some(p) => self.glide(p, AfterMove::Click),
                None => return Err(self.fail(format!("no widget `{name}` in the window"))),
            },
            Command::Key(k) => {
                out.events.extend(ui::shortcut(app, k));
                self.next();
            }
            Command::Drag { block, to } => {
                if !app.define_goal {
                    return Err(self.fail("drag needs Define Goal on (click DefineGoal)"));
                }
                let b = block_named(app, &block)
                    .ok_or_else(|| self.fail(format!("no block `{block}`")))?;
                let from = ui
                    .goal
                    .blocks
                    .iter()
                    .map(|(x, r, _)| (*x, *r))
                    .chain(ui.goal.tray_blocks.iter().copied())
                    .find(|(x, _)| *x == b)
                    .map(|(_, r)| centre(r))
                    .ok_or_else(|| self.fail(format!("`{block}` is not in the goal view")))?;
                self.glide(from, AfterMove::PickUp { block: b, to });
            }
            Command::Scenario(name) => {
                let i = app
                    .scenarios
                    .iter()
                    .position(|s| s.name == name)
                    .ok_or_else(|| self.fail(format!("no scenario `{name}` in the list")))?;
                self.open_menu(app, ui, Menu::Scenarios, ButtonId::Scenario(i))?;
            }
            Command::Config(text) => {
                let i = super::planning::CONFIGS
                    .iter()
                    .position(|c| *c == text)
                    .ok_or_else(|| self.fail(format!("no configuration `{text}` in the menu")))?;
                self.open_menu(app, ui, Menu::Configs, ButtonId::Config(i))?;
            }
            Command::Open(path) => {
                out.open = Some(path);
                self.next();
            }
            Command::Until(cond, left) => self.doing = Doing::Until { cond, left },
            Command::Caption(text) => {
                self.caption = text;
                self.next();
            }
        }
        Ok(())
    }

    /// One frame of the pointer's glide; at its end, what the glide was for.
    fn moving(
        &mut self,
        m: MoveState,
        app: &App,
        ui: &Ui,
        dt: f32,
        out: &mut Frame,
    ) -> Result<(), String> {
        let MoveState { from, to, t, then } = m;
        let t = t + dt / MOVE_SECONDS;
        let k = ease(t);
        self.pointer = Pt::new(from.x + (to.x - from.x) * k, from.y + (to.y - from.y) * k);
        if t < 1.0 {
            self.doing = Doing::Moving { from, to, t, then };
            return Ok(());
        }
        self.pointer = to;
        match then {
            AfterMove::Click => {
                out.events.extend(ui.pointer_down(app, to));
                self.next();
            }
            AfterMove::Drop => {
                out.events.extend(ui.pointer_up(app, to));
                self.pressed = false;
                self.next();
            }
            AfterMove::PickUp { block, to: place } => {
                out.events.extend(ui.pointer_down(app, to));
                self.pressed = true;
                let target = drop_point(app, ui, block, &place).ok_or_else(|| {
                    self.fail(format!("{place:?} is not a place in the goal view"))
                })?;
                self.glide(target, AfterMove::Drop);
            }
        }
        Ok(())
    }

    /// Clicks the button that opens `menu` (unless it is open), then seeks
    /// the entry `id`.
    fn open_menu(&mut self, app: &App, ui: &Ui, menu: Menu, id: ButtonId) -> Result<(), String> {
        if app.menu == Some(menu) {
            self.doing = Doing::Seeking { id, tries: 0 };
            return Ok(());
        }
        let opener = match menu {
            Menu::Scenarios => "Load",
            _ => "Configs",
        };
        let p =
            Self::widget(ui, opener).ok_or_else(|| self.fail(format!("no `{opener}` button")))?;
        // Click the opener; the command starts again with the menu open.
        self.lines.insert(
            self.pc,
            Line {
                line: self.line(),
                command: Command::Click(opener.to_string()),
            },
        );
        self.glide(p, AfterMove::Click);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_parse_and_errors_say_where() {
        let s = parse(
            "# a demo\nwait 1.5\nclick Plan   # go\nkey X\ndrag block_a to table3\n\
             until planned 20\ncaption Hello there\ncaption\nscenario hand-over\n",
        )
        .unwrap();
        assert_eq!(s.len(), 8);
        assert_eq!(
            s[0],
            Line {
                line: 2,
                command: Command::Wait(1.5)
            }
        );
        assert_eq!(s[1].command, Command::Click("Plan".into()));
        assert_eq!(s[2].command, Command::Key(Key::Char('X')));
        assert_eq!(
            s[3].command,
            Command::Drag {
                block: "block_a".into(),
                to: Place::Named("table3".into())
            }
        );
        assert_eq!(s[4].command, Command::Until(Condition::Planned, 20.0));
        assert_eq!(s[5].command, Command::Caption(Some("Hello there".into())));
        assert_eq!(s[6].command, Command::Caption(None));
        assert_eq!(s[7].line, 9);

        let e = parse("wait 1\n  jump 3\n").unwrap_err();
        assert_eq!((e.line, e.column), (2, 3));
        assert!(e.message.contains("unknown command `jump`"), "{e}");
        let e = parse("wait forever\n").unwrap_err();
        assert_eq!((e.line, e.column), (1, 6));
        let e = parse("drag block_a table3\n").unwrap_err();
        assert_eq!((e.line, e.column), (1, 6));
        let e = parse("until done\n").unwrap_err();
        assert!(e.message.contains("unknown condition `done`"), "{e}");
        let e = parse("key Tab\n").unwrap_err();
        assert_eq!((e.line, e.column), (1, 5));
        let e = parse("click\n").unwrap_err();
        assert_eq!((e.line, e.column), (1, 6));
    }
}
