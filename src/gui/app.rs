//! The GUI's state machine: plain Rust, updated by [`UiEvent`]s and time.
//!
//! [`App`] owns the loaded scenario, the current world, the goal being
//! worked towards, the planner settings, the background planning job, the
//! current plan with its parallel schedule, and the execution in progress.
//! The frame loop feeds it events ([`App::handle`]) and elapsed time
//! ([`App::update`]) and draws what it exposes; it never mutates the app
//! otherwise. No macroquad here, so every button, drop and sequence is
//! unit-tested without a window.
//!
//! Invariants:
//! - the world changes only through [`workshop::world::World::apply`], one
//!   whole time step of the schedule at a time (a time step whose operation
//!   fails is rolled back entirely); between two frames the world is always
//!   at a step boundary, whatever the animation shows;
//! - an [`Animation`] only interpolates between the worlds before and after
//!   the step it plays; dropping it (Reset, Step, a new scenario) is always
//!   safe;
//! - at most one planning job is alive: a new Plan request, a new scenario
//!   and Cancel stop the previous one;
//! - nothing the user does panics: failures become [`Notice`]s with
//!   [`Level::Error`], and the previous state stays usable.

use std::path::{Path, PathBuf};
use std::time::Duration;

use planners::task::Cost;
use planners::Plan;
use planners::{Outcome, Progress, Stats};

use workshop::execution::executor::PlanExecutor;
use workshop::execution::schedule::Schedule;
use workshop::goal::Goal;
use workshop::scenario::Scenario;
use workshop::world::BlockId;
use workshop::world::World;

use super::animation::Animation;
use super::comparison::{CompareJob, CompareRow};
use super::goal_edit::{self, DropTarget};
use super::layout;
use super::planning::{
    self, Backend, Backends, Objective, PlanRequest, PlanResult, PlanningJob, CONFIGS,
};
use workshop::execution::plan_file::read_plan;
use workshop::planning::{given_plan, PlanningError, Solution};

/// How long one time step lasts at speed 1, in seconds.
pub const STEP_SECONDS: f32 = 1.6;
/// The speed slider's range (multiples of normal speed).
pub const MIN_SPEED: f32 = 0.25;
pub const MAX_SPEED: f32 = 8.0;

/// A button (or menu entry) of the window.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ButtonId {
    Extract,
    DefineGoal,
    Plan,
    Execute,
    Pause,
    Step,
    Reset,
    Load,
    Cancel,
    ClearGoal,
    GoalFromState,
    Backend(Backend),
    /// Opens the configuration menu.
    Configs,
    /// Selects a configuration of [`CONFIGS`].
    Config(usize),
    /// Selects a scenario of [`App::scenarios`].
    Scenario(usize),
    /// Starts typing a configuration string (the last entry of the
    /// configuration menu).
    TypeConfig,
    /// Opens the plan file menu.
    LoadPlan,
    /// Loads a plan file of [`App::plan_files`].
    PlanFile(usize),
    SpeedDown,
    SpeedUp,
    /// Closes an open menu.
    CloseMenu,
    /// Shows one of the views that share the goal view's place.
    View(View),
    /// Switches the objective between cost and makespan.
    Objective,
    /// Runs the comparison on the current state.
    Compare,
    /// Stops the running comparison.
    CancelCompare,
    /// Loads the plan of a row of the comparison table.
    CompareRow(usize),
    /// A bar of the Gantt chart (or a row of the plan list): selects that
    /// plan step.
    Bar(usize),
}

/// What the bottom of the main area shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum View {
    /// The goal arrangement (and its editor).
    #[default]
    Goal,
    /// The plan's schedule: the Gantt chart and the timeline.
    Schedule,
    /// The comparison of configurations.
    Compare,
}

/// Something the user did.
#[derive(Clone, Debug, PartialEq)]
pub enum UiEvent {
    Press(ButtonId),
    /// Scrolls the open menu by this many entries (wheel, Up/Down).
    ScrollMenu(i32),
    /// A character typed into the configuration string.
    TypeChar(char),
    /// Deletes the last typed character.
    Backspace,
    /// Submits the typed configuration string.
    SubmitTyped,
    SetSpeed(f32),
    /// Jumps to the boundary after this many time steps of the plan.
    Seek(usize),
    /// Scrolls the plan list so that this row is the first shown.
    ScrollPlanTo(usize),
    /// Loads a scenario file that is not in the list.
    #[cfg(test)]
    LoadFile(PathBuf),
    /// Starts dragging a block in the goal view (Define Goal only).
    Drag(BlockId),
    Drop(DropTarget),
    CancelDrag,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    Info,
    Error,
}

/// A message for the information panel (and, in test mode, stdout).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Notice {
    pub level: Level,
    pub text: String,
}

/// The most entries a menu shows at once; longer menus scroll (wheel,
/// Up/Down) and keys 1-9 choose among the entries shown.
pub const MENU_ROWS: usize = 9;

/// An entry of the Load Scenario menu.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioEntry {
    pub name: String,
    pub path: PathBuf,
}

/// The scenario files of `dir`, sorted by name.
pub fn list_scenarios(dir: &Path) -> Vec<ScenarioEntry> {
    let mut out: Vec<ScenarioEntry> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| ScenarioEntry {
            name: p
                .file_stem()
                .map_or_else(String::new, |s| s.to_string_lossy().into_owned()),
            path: p,
        })
        .collect();
    out.sort_by(|a, b| a.name.cmp(&b.name));
    out
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Menu {
    Scenarios,
    Configs,
    Plans,
}

/// The plan files in `dirs`: names ending in `.plan` or starting with
/// `sas_plan` (Fast Downward writes `sas_plan`, `sas_plan.1`, ...), sorted by
/// name within each folder, each file once.
pub fn list_plans(dirs: &[PathBuf]) -> Vec<ScenarioEntry> {
    let mut out: Vec<ScenarioEntry> = Vec::new();
    for dir in dirs {
        let mut here: Vec<ScenarioEntry> = std::fs::read_dir(dir)
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.path())
            .filter(|p| {
                let name = p
                    .file_name()
                    .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                p.is_file() && (name.ends_with(".plan") || name.starts_with("sas_plan"))
            })
            .map(|p| ScenarioEntry {
                name: p
                    .file_name()
                    .map_or_else(String::new, |s| s.to_string_lossy().into_owned()),
                path: p,
            })
            .collect();
        here.sort_by(|a, b| a.name.cmp(&b.name));
        for e in here {
            let canon = e.path.canonicalize().ok();
            if !out.iter().any(|o| o.path.canonicalize().ok() == canon) {
                out.push(e);
            }
        }
    }
    out
}

/// A plan ready to execute.
#[derive(Clone, Debug)]
pub struct PlanInfo {
    pub plan: Plan,
    pub executor: PlanExecutor,
    pub schedule: Schedule,
    pub stats: Stats,
    pub backend: Backend,
    pub config: String,
    /// The world the plan was made for.
    pub from: World,
    pub cost: Cost,
    /// A proved lower bound on the makespan of any schedule of the plan
    /// (of any plan, when the makespan search found it).
    pub makespan_bound: usize,
    /// Whether the makespan is proved shortest: for this plan, or for the
    /// task when the makespan search found it.
    pub makespan_optimal: bool,
    /// The plan came from the makespan search.
    pub makespan_search: bool,
    /// How good its cost is known to be, and the search's earlier plans.
    pub quality: PlanQuality,
}

/// How good a plan's cost is known to be, and the plans the anytime search
/// found before it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlanQuality {
    /// An optimal configuration found it: its cost is the optimum.
    pub optimal: bool,
    /// An admissible lower bound on the optimal cost (satisficing searches).
    pub lower_bound: Option<planners::LowerBound>,
    /// Each plan the search reported, as (cost, found after), this one
    /// last; empty for a single search.
    pub history: Vec<(Cost, Duration)>,
    /// The search is still running: a cheaper plan may replace this one.
    pub searching: bool,
}

impl PlanQuality {
    /// `optimal`, `lower bound 42 (h^LM-opt), gap 10%`, or `` when
    /// nothing is known (a plan file).
    pub fn bound_text(&self, cost: Cost) -> String {
        let quality = workshop::planning::Quality::of(cost, self.optimal, self.lower_bound);
        match quality {
            workshop::planning::Quality::Optimal if self.optimal => "optimal".to_string(),
            workshop::planning::Quality::Optimal => "optimal (cost = lower bound)".to_string(),
            workshop::planning::Quality::Bounded(b) => {
                let gap = b
                    .gap(cost)
                    .map_or("unbounded".to_string(), |g| format!("{:.0}%", g * 100.0));
                format!("lower bound {} ({}), gap {gap}", b.cost, b.source.name())
            }
            workshop::planning::Quality::Unknown => String::new(),
        }
    }

    /// `5 plans, this one found after 4.2 s`, or `` for a single search
    /// (each plan's cost and time are in the messages as they arrive).
    pub fn history_text(&self) -> String {
        match self.history.last() {
            Some((_, t)) if self.history.len() > 1 => format!(
                "{} plans, this one found after {:.1} s",
                self.history.len(),
                t.as_secs_f64()
            ),
            Some((_, t)) => format!("first plan, found after {:.1} s", t.as_secs_f64()),
            None => String::new(),
        }
    }
}

impl PlanInfo {
    /// The plan of a checked `solution` made for `from`.
    pub fn of(
        solution: Solution,
        stats: Stats,
        backend: Backend,
        config: String,
        from: &World,
    ) -> PlanInfo {
        PlanInfo {
            executor: solution.executor(from),
            cost: solution.plan.cost,
            makespan_bound: solution.makespan_lower_bound,
            makespan_optimal: solution.makespan_optimal,
            makespan_search: false,
            quality: PlanQuality::default(),
            plan: solution.plan,
            schedule: solution.schedule,
            stats,
            backend,
            config,
            from: from.clone(),
        }
    }

    /// "makespan 8 (optimal)", "makespan 31 (≥ 27)".
    pub fn makespan_text(&self) -> String {
        let m = self.schedule.makespan();
        if self.makespan_optimal {
            let whose = if self.makespan_search {
                "optimal"
            } else {
                "shortest for this plan"
            };
            format!("makespan {m} ({whose})")
        } else {
            format!("makespan {m} (≥ {})", self.makespan_bound)
        }
    }
}

/// A plan being executed.
#[derive(Clone, Debug)]
pub struct Execution {
    /// The next time step of the schedule to apply.
    pub next: usize,
    pub paused: bool,
    /// Pause when the current step's animation ends (Step).
    pub stop_after_step: bool,
    pub anim: Option<Animation>,
    /// The plan steps of the time step applied last (for highlighting).
    pub current: Vec<usize>,
    /// What the step being animated does; it becomes
    /// [`App::last_action`] when its animation ends.
    pub pending_action: Option<String>,
    pub done: bool,
}

/// The whole GUI state.
pub struct App {
    pub scenarios: Vec<ScenarioEntry>,
    /// The Load Plan menu: plan files next to the scenario and in the
    /// current folder, listed when the menu opens.
    pub plan_files: Vec<ScenarioEntry>,
    /// The scenario as loaded: its world is what Reset returns to.
    pub scenario: Scenario,
    /// Where the scenario came from (a path, or "built-in").
    pub source: String,
    pub world: World,
    pub goal: Goal,
    pub define_goal: bool,
    pub backend: Backend,
    pub config: usize,
    config_chosen: bool,
    backends: Backends,
    job: Option<PlanningJob>,
    pub plan: Option<PlanInfo>,
    pub exec: Option<Execution>,
    pub speed: f32,
    pub notices: Vec<Notice>,
    pub last_action: Option<String>,
    pub menu: Option<Menu>,
    /// The first entry shown of the open menu (menus show at most
    /// [`MENU_ROWS`] entries at a time).
    pub menu_scroll: usize,
    /// A configuration string being typed, while the configuration menu
    /// is open.
    pub typing: Option<String>,
    /// A configuration typed by the user, when it is not one of
    /// [`CONFIGS`]; it wins over `config`.
    pub custom_config: Option<String>,
    pub drag: Option<BlockId>,
    /// Where Extract Initial State writes.
    pub extract_path: PathBuf,
    pub last_extract: Option<PathBuf>,
    pub time_limit: Duration,
    capacity: f32,
    /// What the bottom of the main area shows.
    pub view: View,
    /// The first row of the plan list, when the user scrolled it; `None`
    /// follows the executing step.
    pub plan_scroll: Option<usize>,
    /// The plan step picked on the Gantt chart or in the plan list.
    pub selected: Option<usize>,
    pub objective: Objective,
    pub(super) compare: Option<CompareJob>,
    /// The comparison's rows so far.
    pub compare_rows: Vec<CompareRow>,
    /// The world and goal the comparison ran on.
    pub(super) compared_on: Option<(World, Goal)>,
}

impl App {
    pub fn new(
        scenario: Scenario,
        source: String,
        scenarios: Vec<ScenarioEntry>,
        backends: Backends,
    ) -> App {
        let mut app = App {
            scenarios,
            plan_files: Vec::new(),
            world: scenario.world.clone(),
            goal: scenario.goal.clone(),
            scenario,
            source,
            define_goal: false,
            backend: Backend::Native,
            config: 0,
            config_chosen: false,
            backends,
            job: None,
            plan: None,
            exec: None,
            speed: 1.0,
            notices: Vec::new(),
            last_action: None,
            menu: None,
            menu_scroll: 0,
            typing: None,
            custom_config: None,
            drag: None,
            extract_path: PathBuf::from("problem.pddl"),
            last_extract: None,
            time_limit: Duration::from_secs(300),
            capacity: 0.0,
            view: View::Goal,
            plan_scroll: None,
            selected: None,
            objective: Objective::Cost,
            compare: None,
            compare_rows: Vec::new(),
            compared_on: None,
        };
        app.after_load();
        app
    }

    fn after_load(&mut self) {
        if !self.config_chosen {
            // `armplan run`'s policy: CONFIGS lists its two defaults first.
            self.config = usize::from(
                workshop::planning::default_config(&self.world)
                    != workshop::planning::OPTIMAL_DEFAULT,
            );
        }
        self.capacity = 0.0;
        self.grow_capacity();
        self.info(format!(
            "loaded {}: {}",
            self.scenario.name, self.scenario.description
        ));
    }

    /// Selects a configuration by its text (the CLI's `--search`); it need
    /// not be one of [`CONFIGS`]'s strings, only parse.
    pub fn choose_config(&mut self, text: &str) -> Result<(), String> {
        workshop::planning::parse_config(text).map_err(|e| e.to_string())?;
        let canonical = |s: &str| {
            workshop::planning::parse_config(s)
                .map(|c| c.to_string())
                .ok()
        };
        match CONFIGS.iter().position(|c| canonical(c) == canonical(text)) {
            Some(i) => {
                self.config = i;
                self.custom_config = None;
                self.config_chosen = true;
                Ok(())
            }
            None => {
                self.custom_config = Some(text.to_string());
                self.config_chosen = true;
                Ok(())
            }
        }
    }

    pub fn backends(&self) -> &Backends {
        &self.backends
    }

    /// The tallest tower, in block units, the workspace view must have room
    /// for; it only grows while a scenario is loaded, so the picture does
    /// not rescale during execution.
    pub fn capacity(&self) -> f32 {
        self.capacity
    }

    pub(super) fn grow_capacity(&mut self) {
        let ws = self.world.workspace();
        let goal_towers = self.goal.towers();
        let goal_cap = layout::towers_capacity(ws, goal_towers.iter().map(|t| t.blocks.as_slice()));
        let cap = layout::world_capacity(&self.world)
            .max(layout::world_capacity(&self.scenario.world))
            .max(goal_cap)
            .max(4.0);
        self.capacity = self.capacity.max(cap);
    }

    pub(super) fn info(&mut self, text: String) {
        self.notices.push(Notice {
            level: Level::Info,
            text,
        });
    }

    pub(super) fn error(&mut self, text: String) {
        self.notices.push(Notice {
            level: Level::Error,
            text,
        });
    }

    pub fn is_planning(&self) -> bool {
        self.job.is_some()
    }

    pub fn is_comparing(&self) -> bool {
        self.compare.is_some()
    }

    /// The running comparison: the configuration being run (an index of
    /// [`super::comparison::COMPARE_CONFIGS`]), the elapsed time and
    /// whether it is being cancelled.
    pub fn comparison_progress(&self) -> Option<(usize, Duration, bool)> {
        self.compare
            .as_ref()
            .map(|j| (self.compare_rows.len(), j.elapsed(), j.is_cancelled()))
    }

    /// Progress of the running planner: the last report and the elapsed
    /// time.
    pub fn planning_progress(&self) -> Option<(Progress, Duration, bool)> {
        self.job
            .as_ref()
            .map(|j| (j.progress(), j.elapsed(), j.is_cancelled()))
    }

    /// The running search's lower bound and the cost of its newest plan,
    /// as far as known.
    pub fn planning_found(&self) -> (Option<planners::LowerBound>, Option<Cost>) {
        self.job
            .as_ref()
            .map_or((None, None), PlanningJob::found_summary)
    }

    /// Whether an execution is in progress (running or paused, not done).
    pub fn is_executing(&self) -> bool {
        self.exec.as_ref().is_some_and(|e| !e.done)
    }

    pub fn is_paused(&self) -> bool {
        self.exec.as_ref().is_some_and(|e| e.paused && !e.done)
    }

    /// The animation being played, if any.
    pub fn animation(&self) -> Option<&Animation> {
        self.exec.as_ref().and_then(|e| e.anim.as_ref())
    }

    /// The plan steps (0-based) of the time step shown as executing.
    pub fn current_steps(&self) -> &[usize] {
        self.exec.as_ref().map_or(&[], |e| e.current.as_slice())
    }

    /// The number of plan steps applied so far in the current execution.
    pub fn steps_done(&self) -> usize {
        match (&self.exec, &self.plan) {
            (Some(e), Some(p)) => p.schedule.time_steps[..e.next.min(p.schedule.makespan())]
                .iter()
                .map(Vec::len)
                .sum(),
            _ => 0,
        }
    }

    pub fn config_text(&self) -> &str {
        match &self.custom_config {
            Some(c) => c,
            None => CONFIGS[self.config.min(CONFIGS.len() - 1)],
        }
    }

    /// The number of entries of menu `m`.
    pub fn menu_len(&self, m: Menu) -> usize {
        match m {
            Menu::Scenarios => self.scenarios.len(),
            // The last entry is "type a configuration".
            Menu::Configs => CONFIGS.len() + 1,
            Menu::Plans => self.plan_files.len(),
        }
    }

    fn open_menu(&mut self, m: Menu) {
        self.menu = Some(m);
        self.menu_scroll = 0;
        self.typing = None;
    }

    /// Takes a typed configuration string: checked as `--search` is, with
    /// the same message when it does not parse.
    fn submit_typed(&mut self) {
        let Some(text) = self.typing.take() else {
            return;
        };
        let text = text.trim().to_string();
        match workshop::planning::parse_config(&text) {
            Ok(c) => {
                self.menu = None;
                let canonical = c.to_string();
                match CONFIGS.iter().position(|k| {
                    workshop::planning::parse_config(k)
                        .map(|x| x.to_string())
                        .ok()
                        == Some(canonical.clone())
                }) {
                    Some(i) => {
                        self.config = i;
                        self.custom_config = None;
                    }
                    None => self.custom_config = Some(text.clone()),
                }
                self.config_chosen = true;
                self.info(format!("configuration: {text}"));
            }
            Err(e) => {
                self.error(format!("invalid search configuration: {e}"));
                self.typing = Some(text);
            }
        }
    }

    /// Applies one user event.
    pub fn handle(&mut self, event: UiEvent) {
        match event {
            UiEvent::ScrollMenu(d) => {
                if let Some(m) = self.menu {
                    let max = self.menu_len(m).saturating_sub(MENU_ROWS);
                    self.menu_scroll =
                        (self.menu_scroll as i64 + i64::from(d)).clamp(0, max as i64) as usize;
                }
            }
            UiEvent::TypeChar(c) => {
                if let Some(t) = &mut self.typing {
                    t.push(c);
                }
            }
            UiEvent::Backspace => {
                if let Some(t) = &mut self.typing {
                    t.pop();
                }
            }
            UiEvent::SubmitTyped => self.submit_typed(),
            UiEvent::Press(b) => self.press(b),
            UiEvent::SetSpeed(s) => self.speed = s.clamp(MIN_SPEED, MAX_SPEED),
            UiEvent::Seek(t) => {
                self.selected = None;
                self.seek(t);
            }
            UiEvent::ScrollPlanTo(first) => {
                let n = self.plan.as_ref().map_or(0, |p| p.plan.len());
                self.plan_scroll = Some(first.min(n.saturating_sub(1)));
            }
            #[cfg(test)]
            UiEvent::LoadFile(path) => self.load_path(&path),
            UiEvent::Drag(b) => {
                if self.define_goal {
                    self.drag = Some(b);
                } else {
                    self.error("press Define Goal to edit the goal".into());
                }
            }
            UiEvent::CancelDrag => self.drag = None,
            UiEvent::Drop(target) => {
                if let Some(block) = self.drag.take() {
                    self.drop_block(block, target);
                }
            }
        }
    }

    fn press(&mut self, b: ButtonId) {
        if !matches!(
            b,
            ButtonId::Scenario(_)
                | ButtonId::Config(_)
                | ButtonId::PlanFile(_)
                | ButtonId::TypeConfig
        ) {
            self.menu = None;
            self.typing = None;
        }
        match b {
            ButtonId::Extract => self.extract(),
            ButtonId::DefineGoal => self.toggle_define_goal(),
            ButtonId::Plan => self.start_planning(),
            ButtonId::Execute => self.execute(),
            ButtonId::Pause => self.pause(),
            ButtonId::Step => self.step(),
            ButtonId::Reset => self.reset(),
            ButtonId::Load => self.open_menu(Menu::Scenarios),
            ButtonId::LoadPlan => {
                self.plan_files = list_plans(&self.plan_dirs());
                self.open_menu(Menu::Plans);
            }
            ButtonId::TypeConfig => {
                self.typing = Some(self.config_text().to_string());
            }
            ButtonId::PlanFile(i) => {
                self.menu = None;
                if let Some(e) = self.plan_files.get(i).cloned() {
                    self.load_plan_path(&e.path);
                }
            }
            ButtonId::Cancel => self.cancel_planning(),
            ButtonId::ClearGoal => self.set_goal(Goal::default(), "goal cleared"),
            ButtonId::GoalFromState => {
                let g = goal_edit::goal_from_world(&self.world);
                self.set_goal(g, "goal set to the current arrangement")
            }
            ButtonId::Backend(be) => match self.backends.unavailable(be) {
                Some(why) => {
                    let why = why.to_string();
                    self.error(format!("{} is not available: {why}", be.name()));
                }
                None => {
                    self.backend = be;
                    self.info(format!("backend: {}", be.name()));
                }
            },
            ButtonId::Configs => self.open_menu(Menu::Configs),
            ButtonId::Config(i) => {
                self.menu = None;
                self.typing = None;
                if i < CONFIGS.len() {
                    self.config = i;
                    self.custom_config = None;
                    self.config_chosen = true;
                    self.info(format!("configuration: {}", CONFIGS[i]));
                }
            }
            ButtonId::Scenario(i) => {
                self.menu = None;
                if let Some(e) = self.scenarios.get(i).cloned() {
                    self.load_path(&e.path);
                }
            }
            ButtonId::SpeedDown => self.speed = (self.speed / 1.5).clamp(MIN_SPEED, MAX_SPEED),
            ButtonId::SpeedUp => self.speed = (self.speed * 1.5).clamp(MIN_SPEED, MAX_SPEED),
            ButtonId::CloseMenu => {}
            ButtonId::View(_)
            | ButtonId::Objective
            | ButtonId::Compare
            | ButtonId::CancelCompare
            | ButtonId::CompareRow(_)
            | ButtonId::Bar(_) => self.press_schedule(b),
        }
    }

    /// The buttons of the views under the workspace and the objective.
    fn press_schedule(&mut self, b: ButtonId) {
        match b {
            ButtonId::View(v) => {
                if self.define_goal && v != View::Goal {
                    self.toggle_define_goal();
                }
                self.view = v;
            }
            ButtonId::Objective => {
                self.objective = match self.objective {
                    Objective::Cost => Objective::Makespan,
                    Objective::Makespan => Objective::Cost,
                };
                self.info(format!("objective: {}", self.objective.name()));
            }
            ButtonId::Compare => self.start_comparison(),
            ButtonId::CancelCompare => self.cancel_comparison(),
            ButtonId::CompareRow(i) => self.load_compared(i),
            ButtonId::Bar(i) => self.select_step(i),
            _ => {}
        }
    }

    /// Loads the scenario at `path`; on failure the current one stays.
    pub fn load_path(&mut self, path: &Path) {
        if path.extension().is_some_and(|e| e == "pddl") {
            return self.load_problem(path);
        }
        match Scenario::load(path) {
            Ok(sc) => {
                self.replace_scenario(sc, path.display().to_string());
            }
            Err(e) => self.error(format!("cannot load scenario: {e}")),
        }
    }

    /// Where the Load Plan menu looks: the scenario's folder, then the
    /// current one.
    fn plan_dirs(&self) -> Vec<PathBuf> {
        let mut dirs = Vec::new();
        if let Some(parent) = Path::new(&self.source).parent() {
            if !parent.as_os_str().is_empty() && parent.is_dir() {
                dirs.push(parent.to_path_buf());
            }
        }
        dirs.push(PathBuf::from("."));
        dirs
    }

    /// Loads the plan file at `path` for the current world: read in any
    /// accepted form, every step checked by the simulation's rules, then
    /// scheduled, ready for Execute Plan. A refused plan names the first
    /// failing step and its false precondition; nothing moves.
    pub fn load_plan_path(&mut self, path: &Path) {
        let file = path.display().to_string();
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) => return self.error(format!("cannot read plan {file}: {e}")),
        };
        let plan = match read_plan(&text, &file, &self.world) {
            Ok(p) => p,
            Err(d) => return self.error(format!("cannot read plan: {d}")),
        };
        match given_plan(&self.world, &self.goal, &self.scenario.name, &plan, &file) {
            Ok(sol) => {
                let info = PlanInfo::of(
                    sol,
                    Stats::default(),
                    self.backend,
                    format!("plan file {file}"),
                    &self.world,
                );
                self.info(format!(
                    "plan loaded from {file}: {} steps, cost {}, makespan {}",
                    info.plan.len(),
                    info.cost,
                    info.schedule.makespan()
                ));
                self.plan = Some(info);
                self.exec = None;
                self.selected = None;
                self.plan_scroll = None;
            }
            Err(PlanningError::InvalidPlan { error, .. }) => {
                self.error(format!("plan refused: {error}; nothing was executed"))
            }
            Err(e) => self.error(e.to_string()),
        }
    }

    /// Imports a problem.pddl (of `domain.pddl` or the assignment's
    /// `blocks-world`) as the scenario; the import's notice is shown.
    fn load_problem(&mut self, path: &Path) {
        let file = path.display().to_string();
        let imported = std::fs::read_to_string(path)
            .map_err(|e| e.to_string())
            .and_then(|t| workshop::pddl::import::import(&t, &file).map_err(|e| e.to_string()));
        match imported {
            Ok(i) => {
                self.replace_scenario(i.scenario, file);
                if let Some(n) = i.notice {
                    self.info(format!("note: {n}"));
                }
            }
            Err(e) => self.error(format!("cannot load {file}: {e}")),
        }
    }

    /// Replaces the scenario (stops planning and execution).
    pub fn replace_scenario(&mut self, sc: Scenario, source: String) {
        self.job = None;
        self.compare = None;
        self.compare_rows.clear();
        self.compared_on = None;
        self.selected = None;
        self.plan_scroll = None;
        self.plan = None;
        self.exec = None;
        self.drag = None;
        self.define_goal = false;
        self.last_action = None;
        self.world = sc.world.clone();
        self.goal = sc.goal.clone();
        self.scenario = sc;
        self.source = source;
        self.after_load();
    }

    fn extract(&mut self) {
        let path = self.extract_path.clone();
        match planning::extract_problem(&self.world, &self.goal, &self.scenario.name, &path) {
            Ok(abs) => {
                self.info(format!("wrote {}", abs.display()));
                self.last_extract = Some(abs);
            }
            Err(e) => self.error(format!("cannot write {}: {e}", path.display())),
        }
    }

    fn toggle_define_goal(&mut self) {
        if self.define_goal {
            self.define_goal = false;
            self.drag = None;
            self.info(format!(
                "goal defined: {} relations",
                self.goal.relations.len()
            ));
            return;
        }
        if self.is_executing() {
            self.stop_execution("execution stopped to edit the goal");
        }
        self.define_goal = true;
        self.view = View::Goal;
        self.info(
            "define the goal: drag blocks in the goal view onto a table, another block or the tray"
                .into(),
        );
    }

    fn set_goal(&mut self, goal: Goal, what: &str) {
        self.goal = goal;
        self.invalidate_plan();
        self.grow_capacity();
        self.info(what.to_string());
    }

    fn invalidate_plan(&mut self) {
        self.job = None;
        self.selected = None;
        self.plan_scroll = None;
        self.plan = None;
        self.exec = None;
    }

    fn drop_block(&mut self, block: BlockId, target: DropTarget) {
        let ws = self.world.workspace();
        let name = ws.block_name(block);
        let place = match target {
            DropTarget::Zone(z) => ws.zone_name(z),
            DropTarget::AnyZone => "any table".to_string(),
            DropTarget::Block(b) => ws.block_name(b),
            DropTarget::Tray => "the tray".to_string(),
        };
        match goal_edit::drop_block(&self.goal, &self.world, block, target) {
            Ok(g) => self.set_goal(g, &format!("goal: {name} onto {place}")),
            Err(why) => self.error(format!("cannot put {name} on {place}: {why}")),
        }
    }

    fn start_planning(&mut self) {
        if let Err(e) = self.goal.validate(&self.world) {
            self.error(format!("cannot plan: {e}"));
            return;
        }
        let planner = match self.backends.get(self.backend) {
            Ok(p) => p,
            Err(why) => {
                self.error(format!("{} is not available: {why}", self.backend.name()));
                return;
            }
        };
        let config_text = self.config_text().to_string();
        let config = match workshop::planning::parse_config(&config_text) {
            Ok(c) => c,
            Err(e) => {
                self.error(format!("bad configuration: {e}"));
                return;
            }
        };
        if self.is_executing() {
            self.stop_execution("execution stopped to plan again");
        }
        if self.job.take().is_some() {
            self.info("previous planning cancelled".into());
        }
        self.define_goal = false;
        self.drag = None;
        self.job = Some(PlanningJob::start(
            planner,
            PlanRequest {
                world: self.world.clone(),
                goal: self.goal.clone(),
                name: self.scenario.name.clone(),
                backend: self.backend,
                config,
                config_text: config_text.to_string(),
                time_limit: Some(self.time_limit),
                objective: self.objective,
            },
        ));
        self.info(match self.objective {
            Objective::Cost => format!("planning with {} {config_text}", self.backend.name()),
            Objective::Makespan => format!(
                "planning for makespan (then {} {config_text} if it does not finish in {} s)",
                self.backend.name(),
                (self.time_limit / planning::MAKESPAN_SHARE).as_secs()
            ),
        });
    }

    fn cancel_planning(&mut self) {
        match &self.job {
            Some(job) => {
                job.cancel();
                self.info("cancelling the planner".into());
            }
            None => self.error("nothing to cancel: no planner is running".into()),
        }
    }

    fn take_result(&mut self, r: PlanResult) {
        let PlanResult {
            request,
            outcome,
            makespan,
        } = r;
        if let Some((search, false)) = makespan {
            self.info(format!(
                "the makespan search stopped at its limit (every plan needs at least {} time steps); the cost search's plan follows",
                search.lower_bound
            ));
        }
        let (outcome, solution, quality) = match outcome {
            Ok(planned) => {
                let quality = PlanQuality {
                    optimal: request.config.is_optimal() && makespan.is_none(),
                    lower_bound: planned.lower_bound,
                    history: planned
                        .improvements
                        .iter()
                        .map(|i| (i.plan.cost, i.elapsed))
                        .collect(),
                    searching: false,
                };
                (planned.outcome, planned.solution, quality)
            }
            Err(PlanningError::Planner(e)) => {
                self.error(format!("planner error: {e}"));
                return;
            }
            Err(e) => {
                self.error(e.to_string());
                return;
            }
        };
        match outcome {
            Outcome::Solved { stats, .. } => {
                // `plan` returns a solution with every solved outcome.
                let Some(solution) = solution else {
                    self.error("the planner's plan was not checked".into());
                    return;
                };
                let config = match makespan {
                    Some((_, true)) => "makespan search".to_string(),
                    _ => request.config_text,
                };
                if self.keep_executed_interim(&quality, solution.plan.cost) {
                    return;
                }
                let mut info =
                    PlanInfo::of(solution, stats, request.backend, config, &request.world);
                info.quality = quality;
                if let Some((search, true)) = makespan {
                    info.makespan_search = true;
                    info.makespan_optimal = search.optimal;
                    info.makespan_bound = info.makespan_bound.max(search.lower_bound);
                }
                self.info(format!(
                    "plan found: {} steps, cost {}, {} in {:.2} s, {} expanded",
                    info.plan.len(),
                    info.cost,
                    info.makespan_text(),
                    info.stats.total_time.as_secs_f64(),
                    info.stats.expanded
                ));
                self.plan = Some(info);
                self.exec = None;
                self.selected = None;
                self.plan_scroll = None;
            }
            Outcome::Unsolvable { reason, .. } => self.error(format!("no plan: {reason}")),
            Outcome::NoPlanFound { .. } => self
                .error("no plan found: the search ended without a plan and without a proof".into()),
            Outcome::LimitReached { which, .. } => {
                self.error(format!("no plan: the {which} was reached"))
            }
            Outcome::Cancelled { .. } => self.info("planning cancelled".into()),
        }
    }

    /// When the plan being executed (or executed) is an earlier plan of the
    /// search that just ended, it stays: the final result only updates its
    /// history and says how the best plan compares. True when it stayed.
    fn keep_executed_interim(&mut self, quality: &PlanQuality, best_cost: Cost) -> bool {
        let Some(plan) = &mut self.plan else {
            return false;
        };
        if self.exec.is_none() || !plan.quality.searching {
            return false;
        }
        plan.quality.searching = false;
        plan.quality.lower_bound = quality.lower_bound;
        let cost = plan.cost;
        self.info(format!(
            "planning ended with a plan of cost {best_cost}; the plan being executed (cost {cost}) stays"
        ));
        true
    }

    /// Shows the newest plan of a running anytime search, checked and
    /// scheduled, so that Execute Plan can run it before the search ends;
    /// not while a plan is being executed.
    fn take_interim(&mut self) {
        let Some(job) = &self.job else { return };
        if self.exec.is_some() {
            return;
        }
        let shown = self
            .plan
            .as_ref()
            .filter(|p| p.quality.searching)
            .map_or(0, |p| p.quality.history.len());
        let Some(found) = job.found_if_newer(shown) else {
            return;
        };
        let Some((index, solution)) = found.best else {
            return;
        };
        let request = job.request();
        let stats = Stats {
            total_time: found.plans[index].1,
            ..Stats::default()
        };
        let mut info = PlanInfo::of(
            solution,
            stats,
            request.backend,
            request.config_text.clone(),
            &request.world,
        );
        info.quality = PlanQuality {
            optimal: false,
            lower_bound: found.bound,
            history: found.plans[..=index].to_vec(),
            searching: true,
        };
        self.info(format!(
            "new plan {}: cost {}, found after {:.1} s; Execute Plan runs it, the search goes on",
            index + 1,
            info.cost,
            found.plans[index].1.as_secs_f64()
        ));
        self.plan = Some(info);
        self.selected = None;
        self.plan_scroll = None;
    }

    fn execute(&mut self) {
        if let Some(e) = &mut self.exec {
            if !e.done {
                e.paused = false;
                e.stop_after_step = false;
                return;
            }
        }
        if self.begin_execution() {
            self.info("executing the plan".into());
        }
    }

    /// Creates a fresh execution of the current plan; false (with a notice)
    /// when there is none or it does not start from the current world.
    fn begin_execution(&mut self) -> bool {
        let Some(plan) = &self.plan else {
            self.error("no plan to execute: press Plan first".into());
            return false;
        };
        if plan.from != self.world {
            let already = self.exec.as_ref().is_some_and(|e| e.done);
            self.error(if already {
                "the plan has been executed: press Reset to run it again".into()
            } else {
                "the world has changed since this plan was made: press Plan again".into()
            });
            return false;
        }
        self.exec = Some(Execution {
            next: 0,
            paused: false,
            stop_after_step: false,
            anim: None,
            current: Vec::new(),
            pending_action: None,
            done: false,
        });
        true
    }

    fn pause(&mut self) {
        match &mut self.exec {
            Some(e) if !e.done => {
                e.paused = !e.paused;
                e.stop_after_step = false;
            }
            _ => self.error("nothing is executing".into()),
        }
    }

    fn step(&mut self) {
        if !self.is_executing() && !self.begin_execution() {
            return;
        }
        let Some(e) = &mut self.exec else { return };
        if e.anim.take().is_some() {
            // Finish the step being shown (the world already is after it).
            e.paused = true;
            e.stop_after_step = false;
            if let Some(text) = e.pending_action.take() {
                self.last_action = Some(text);
            }
        } else {
            e.paused = false;
            e.stop_after_step = true;
        }
    }

    fn stop_execution(&mut self, why: &str) {
        self.exec = None;
        self.info(why.to_string());
    }

    fn reset(&mut self) {
        self.exec = None;
        self.world = self.scenario.world.clone();
        self.last_action = None;
        self.info("reset to the initial state".into());
    }

    /// The world as the window shows it: during an animation, the state
    /// of the picture at that instant ([`Animation::shown_world`]); else
    /// the world. The panel, the badges and the goal's progress use it.
    pub fn shown_world(&self) -> World {
        self.animation()
            .map_or_else(|| self.world.clone(), Animation::shown_world)
    }

    /// Advances time by `dt` seconds: collects a finished plan, plays the
    /// animation, applies the next time step when the previous one has
    /// been shown.
    pub fn update(&mut self, dt: f32) {
        self.poll_comparison();
        if let Some(job) = &self.job {
            if let Some(r) = job.poll() {
                self.job = None;
                self.take_result(r);
            } else {
                self.take_interim();
            }
        }
        let speed = self.speed;
        let Some(e) = &mut self.exec else { return };
        let mut shown = None;
        if let Some(anim) = &mut e.anim {
            if !e.paused {
                anim.advance(dt * speed / STEP_SECONDS);
            }
            if anim.is_done() {
                e.anim = None;
                shown = e.pending_action.take();
                if e.stop_after_step {
                    e.paused = true;
                    e.stop_after_step = false;
                }
            }
        }
        let next = e.anim.is_none() && !e.paused && !e.done;
        if shown.is_some() {
            self.last_action = shown;
        }
        if next {
            self.apply_next_time_step(true);
        }
    }

    /// Applies the next time step of the schedule (with an animation when
    /// `animate`), or finishes the execution.
    fn apply_next_time_step(&mut self, animate: bool) {
        let (Some(plan), Some(e)) = (&self.plan, &mut self.exec) else {
            return;
        };
        let Some(steps) = plan.schedule.time_steps.get(e.next) else {
            e.done = true;
            e.current.clear();
            let text = if self.goal.holds(&self.world) {
                "goal reached".to_string()
            } else {
                let ws = self.world.workspace();
                let missing: Vec<String> = self
                    .goal
                    .unsatisfied(&self.world)
                    .iter()
                    .map(|r| r.describe(ws))
                    .collect();
                format!(
                    "plan executed but the goal is not reached: {}",
                    missing.join(", ")
                )
            };
            if self.goal.holds(&self.world) {
                self.info(text);
            } else {
                self.error(text);
            }
            return;
        };
        let before = self.world.clone();
        let mut world = before.clone();
        let mut events = Vec::with_capacity(steps.len());
        for &i in steps {
            match plan.executor.apply_index(&mut world, i) {
                Ok(ev) => events.push(ev),
                Err(err) => {
                    // Roll the whole time step back: the world stays at the
                    // boundary before it.
                    self.exec = None;
                    self.error(format!("execution stopped: {err}"));
                    return;
                }
            }
        }
        let ws = world.workspace();
        let text: Vec<String> = events.iter().map(|ev| ev.describe(ws)).collect();
        e.current = steps.clone();
        e.next += 1;
        self.selected = None;
        self.plan_scroll = None;
        e.anim = animate.then(|| Animation::new(before, world.clone(), events));
        if animate {
            e.pending_action = Some(text.join("; "));
        } else {
            self.last_action = Some(text.join("; "));
        }
        self.world = world;
        self.grow_capacity();
    }

    /// Runs the rest of the current execution (starting one if needed)
    /// without animation: the screenshot mode's "execute to the end".
    pub fn finish_execution(&mut self) {
        if !self.is_executing() && !self.begin_execution() {
            return;
        }
        while self.is_executing() {
            if let Some(e) = &mut self.exec {
                e.anim = None;
                e.paused = false;
            }
            self.apply_next_time_step(false);
        }
    }

    /// Blocks until the planning job ends or `timeout` passes, then
    /// collects its result.
    #[cfg(test)]
    pub fn wait_for_planner(&mut self, timeout: Duration) -> bool {
        let Some(job) = &self.job else { return true };
        match job.wait(timeout) {
            Some(r) => {
                self.job = None;
                self.take_result(r);
                true
            }
            None => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::repo::SCENARIO_DIR;

    fn app_for(name: &str) -> App {
        let sc = Scenario::load(format!("{SCENARIO_DIR}/{name}.toml")).unwrap();
        App::new(
            sc,
            name.into(),
            list_scenarios(Path::new(SCENARIO_DIR)),
            Backends::native_only("fast downward is not installed"),
        )
    }

    fn last(app: &App) -> &Notice {
        app.notices.last().unwrap()
    }

    fn plan(app: &mut App) {
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(app.is_planning());
        assert!(app.wait_for_planner(Duration::from_secs(120)));
        assert!(app.plan.is_some(), "{:?}", app.notices);
    }

    /// Runs frames of `dt` seconds until the execution is over (bounded).
    fn run_frames(app: &mut App, dt: f32) -> usize {
        let mut frames = 0;
        while app.is_executing() && frames < 100_000 {
            app.update(dt);
            frames += 1;
        }
        frames
    }

    #[test]
    fn plan_then_execute_reaches_the_goal_with_animation() {
        let mut app = app_for("simple-stack");
        plan(&mut app);
        assert_eq!(
            app.plan.as_ref().unwrap().cost,
            4,
            "astar(lmcut()) is the default"
        );
        app.handle(UiEvent::Press(ButtonId::Execute));
        let frames = run_frames(&mut app, 1.0 / 60.0);
        // Four steps of STEP_SECONDS at 60 frames per second.
        assert!(frames >= 4 * (STEP_SECONDS * 60.0) as usize - 4, "{frames}");
        assert_eq!(last(&app).text, "goal reached");
        assert!(app.goal.holds(&app.world));
        assert!(app.last_action.as_deref().unwrap().contains("stacks"));
        // Executing again needs a reset first.
        app.handle(UiEvent::Press(ButtonId::Execute));
        assert_eq!(last(&app).level, Level::Error);
        app.handle(UiEvent::Press(ButtonId::Reset));
        assert_eq!(app.world, app.scenario.world);
        app.handle(UiEvent::Press(ButtonId::Execute));
        assert!(app.is_executing());
    }

    #[test]
    fn pause_freezes_the_animation_and_the_world_stays_on_a_step_boundary() {
        let mut app = app_for("simple-stack");
        plan(&mut app);
        app.handle(UiEvent::Press(ButtonId::Execute));
        app.update(0.1); // applies step 1 and starts its animation
        app.update(0.3);
        let t = app.animation().unwrap().t;
        assert!(t > 0.0 && t < 1.0);
        let after_first = app.world.clone();
        app.handle(UiEvent::Press(ButtonId::Pause));
        assert!(app.is_paused());
        for _ in 0..100 {
            app.update(0.1);
        }
        assert_eq!(app.animation().unwrap().t, t);
        assert_eq!(app.world, after_first);
        assert_eq!(app.steps_done(), 1);
        // Resume with Pause again, then Reset in the middle of a step.
        app.handle(UiEvent::Press(ButtonId::Pause));
        app.update(0.2);
        assert!(app.animation().unwrap().t > t);
        app.handle(UiEvent::Press(ButtonId::Reset));
        assert!(app.animation().is_none());
        assert_eq!(app.world, app.scenario.world);
    }

    #[test]
    fn step_advances_exactly_one_time_step() {
        let mut app = app_for("simple-stack");
        plan(&mut app);
        app.handle(UiEvent::Press(ButtonId::Step));
        app.update(0.01);
        assert_eq!(app.steps_done(), 1);
        run_frames_until_paused(&mut app);
        assert_eq!(app.steps_done(), 1);
        assert!(app.animation().is_none());
        // Step during an animation completes it and pauses.
        app.handle(UiEvent::Press(ButtonId::Step));
        app.update(0.05);
        assert!(app.animation().is_some());
        app.handle(UiEvent::Press(ButtonId::Step));
        assert!(app.animation().is_none() && app.is_paused());
        assert_eq!(app.steps_done(), 2);
        // Execute resumes to the end.
        app.handle(UiEvent::Press(ButtonId::Execute));
        run_frames(&mut app, 0.05);
        assert_eq!(last(&app).text, "goal reached");
    }

    fn run_frames_until_paused(app: &mut App) {
        for _ in 0..10_000 {
            if app.is_paused() {
                return;
            }
            app.update(0.05);
        }
        panic!("never paused");
    }

    #[test]
    fn two_arms_execute_time_steps_in_parallel() {
        let mut app = app_for("two-arms-two-towers");
        plan(&mut app);
        let info = app.plan.as_ref().unwrap();
        let makespan = info.schedule.makespan();
        assert!(makespan < info.plan.len(), "two arms overlap");
        let widest = info.schedule.time_steps.iter().map(Vec::len).max().unwrap();
        app.handle(UiEvent::Press(ButtonId::Execute));
        let mut seen_parallel = false;
        let mut frames = 0;
        while app.is_executing() && frames < 100_000 {
            app.update(0.05);
            if let Some(a) = app.animation() {
                seen_parallel |= a.events.len() == widest && widest > 1;
            }
            frames += 1;
        }
        assert!(seen_parallel);
        assert_eq!(last(&app).text, "goal reached");
    }

    #[test]
    fn a_new_plan_request_replaces_the_running_one() {
        let mut app = app_for("large-warehouse");
        // Optimal blind search on the large scenario runs long: cancel it.
        app.config = CONFIGS.iter().position(|c| *c == "astar(blind())").unwrap();
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(app.is_planning());
        app.handle(UiEvent::Press(ButtonId::Cancel));
        assert!(app.planning_progress().unwrap().2, "the flag is set");
        assert!(app.wait_for_planner(Duration::from_secs(120)));
        assert_eq!(last(&app).text, "planning cancelled");
        // Plan twice with a fast single search: the first is dropped.
        app.config = CONFIGS
            .iter()
            .position(|c| *c == "lazy_greedy([ff()], preferred=[ff()])")
            .unwrap();
        app.handle(UiEvent::Press(ButtonId::Plan));
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(app
            .notices
            .iter()
            .any(|n| n.text == "previous planning cancelled"));
        assert!(app.wait_for_planner(Duration::from_secs(120)));
        assert!(app.plan.is_some(), "{:?}", app.notices);
        app.finish_execution();
        assert_eq!(last(&app).text, "goal reached");
    }

    #[test]
    fn unreachable_goals_and_missing_backends_are_reported_not_fatal() {
        let mut app = app_for("simple-stack");
        app.handle(UiEvent::Press(ButtonId::Backend(Backend::FastDownward)));
        assert_eq!(last(&app).level, Level::Error);
        assert!(last(&app).text.contains("fast downward is not installed"));
        assert_eq!(app.backend, Backend::Native);
        // Execute without a plan.
        app.handle(UiEvent::Press(ButtonId::Execute));
        assert!(last(&app).text.contains("press Plan first"));
        // A goal the validator refuses: a block on itself is impossible to
        // build with drops, so write it directly.
        let a = app.world.workspace().blocks()[0].id;
        app.goal = Goal::new(vec![workshop::goal::Relation::On { top: a, bottom: a }]);
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(!app.is_planning());
        assert!(
            last(&app).text.starts_with("cannot plan: "),
            "{:?}",
            last(&app)
        );
        // Pause and Step with nothing to run.
        app.handle(UiEvent::Press(ButtonId::Pause));
        assert_eq!(last(&app).text, "nothing is executing");
        app.handle(UiEvent::Press(ButtonId::Cancel));
        assert_eq!(last(&app).level, Level::Error);
    }

    #[test]
    fn an_unreachable_goal_is_reported_with_its_atoms() {
        // arm1 only reaches t1 and arm2 only t2, where block a stands:
        // nothing can ever bring a into arm1's gripper.
        let sc = Scenario::from_toml(
            r#"
name = "apart"
description = "two arms that never meet"
[[zones]]
name = "t1"
[[zones]]
name = "t2"
stacks = [["a"]]
[[arms]]
name = "arm1"
reach = ["t1"]
[[arms]]
name = "arm2"
reach = ["t2"]
[[blocks]]
name = "a"
[goal]
relations = ["arm1 holds a"]
"#,
        )
        .unwrap();
        let mut app = App::new(sc, "test".into(), vec![], Backends::native_only("-"));
        app.handle(UiEvent::Press(ButtonId::Plan));
        if app.is_planning() {
            assert!(app.wait_for_planner(Duration::from_secs(120)));
        }
        let n = last(&app);
        assert_eq!(n.level, Level::Error);
        assert!(
            n.text.contains("(holding arm1 a)") || n.text.starts_with("cannot plan: "),
            "{}",
            n.text
        );
        assert!(app.plan.is_none());
        assert_eq!(app.world, app.scenario.world);
    }

    #[test]
    fn define_goal_drag_and_drop_edits_the_goal_and_refuses_illegal_drops() {
        let mut app = app_for("fragile-blocks");
        let ws = app.world.workspace().clone();
        let fragile = ws.blocks().iter().find(|b| b.fragile).unwrap().id;
        let other = ws.blocks().iter().find(|b| !b.fragile).unwrap().id;
        // Dragging needs Define Goal.
        app.handle(UiEvent::Drag(other));
        assert!(app.drag.is_none());
        app.handle(UiEvent::Press(ButtonId::DefineGoal));
        assert!(app.define_goal);
        app.handle(UiEvent::Press(ButtonId::ClearGoal));
        assert!(app.goal.is_empty());
        app.handle(UiEvent::Drag(fragile));
        app.handle(UiEvent::Drop(DropTarget::Zone(workshop::world::ZoneId(0))));
        assert_eq!(app.goal.relations.len(), 1, "{:?}", app.notices);
        app.handle(UiEvent::Drag(other));
        app.handle(UiEvent::Drop(DropTarget::Block(fragile)));
        assert_eq!(last(&app).level, Level::Error);
        assert!(last(&app).text.contains("fragile"), "{}", last(&app).text);
        assert_eq!(
            app.goal.relations.len(),
            1,
            "the refused drop changed nothing"
        );
        // Use the current state as the goal: it holds at once.
        app.handle(UiEvent::Press(ButtonId::GoalFromState));
        assert!(app.goal.holds(&app.world));
        app.handle(UiEvent::Press(ButtonId::DefineGoal));
        assert!(!app.define_goal);
        // Planning for a goal that already holds gives an empty plan that
        // executes to "goal reached" at once.
        plan(&mut app);
        assert_eq!(app.plan.as_ref().unwrap().plan.len(), 0);
        app.handle(UiEvent::Press(ButtonId::Execute));
        app.update(0.01);
        assert_eq!(last(&app).text, "goal reached");
    }

    #[test]
    fn loading_a_bad_scenario_keeps_the_current_one() {
        let mut app = app_for("simple-stack");
        let dir = std::env::temp_dir().join(format!("armplan-gui-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let bad = dir.join("bad.toml");
        std::fs::write(&bad, "name = \"x\"\n[[zones]]\nname = 3\n").unwrap();
        app.handle(UiEvent::LoadFile(bad));
        assert_eq!(last(&app).level, Level::Error);
        assert!(last(&app).text.starts_with("cannot load scenario: "));
        assert_eq!(app.scenario.name, "simple-stack");
        // The menu lists the scenarios directory and loads from it.
        app.handle(UiEvent::Press(ButtonId::Load));
        assert_eq!(app.menu, Some(Menu::Scenarios));
        let i = app
            .scenarios
            .iter()
            .position(|s| s.name == "tower-of-hanoi")
            .unwrap();
        app.handle(UiEvent::Press(ButtonId::Scenario(i)));
        assert_eq!(app.menu, None);
        assert_eq!(app.scenario.name, "tower-of-hanoi");
        // Extract writes problem.pddl and reports its path.
        app.extract_path = dir.join("problem.pddl");
        app.handle(UiEvent::Press(ButtonId::Extract));
        let written = app.last_extract.clone().unwrap();
        let text = std::fs::read_to_string(&written).unwrap();
        assert!(text.contains("(define (problem"));
        assert!(last(&app).text.starts_with("wrote "));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn speed_and_configuration_controls_are_clamped_and_checked() {
        let mut app = app_for("simple-stack");
        app.handle(UiEvent::SetSpeed(100.0));
        assert_eq!(app.speed, MAX_SPEED);
        app.handle(UiEvent::Press(ButtonId::SpeedDown));
        assert!(app.speed < MAX_SPEED);
        app.handle(UiEvent::SetSpeed(0.0));
        assert_eq!(app.speed, MIN_SPEED);
        assert!(app
            .choose_config("lazy_greedy([ff()],preferred=[ff()])")
            .is_ok());
        assert_eq!(CONFIGS[app.config], "lazy_greedy([ff()], preferred=[ff()])");
        assert!(app.choose_config("astar(").is_err());
        app.handle(UiEvent::Press(ButtonId::Configs));
        assert_eq!(app.menu, Some(Menu::Configs));
        app.handle(UiEvent::Press(ButtonId::Config(0)));
        assert_eq!(app.config_text(), "astar(lmcut())");
        // The large scenario defaults to the anytime configuration unless
        // the user chose one.
        let big = app_for("large-warehouse");
        assert_eq!(CONFIGS[big.config], "seq-sat-lama-2011");
    }

    #[test]
    fn plan_quality_says_the_bound_the_gap_and_the_plans_found() {
        let bound = planners::LowerBound {
            cost: 42,
            source: planners::BoundSource::LandmarkCostPartitioning,
            time: Duration::ZERO,
        };
        let q = PlanQuality {
            optimal: false,
            lower_bound: Some(bound),
            history: vec![
                (108, Duration::from_millis(900)),
                (46, Duration::from_millis(3100)),
            ],
            searching: true,
        };
        // (46 - 42) / 42 = 9.5%.
        assert_eq!(q.bound_text(46), "lower bound 42 (h^LM-opt), gap 10%");
        assert_eq!(q.history_text(), "2 plans, this one found after 3.1 s");
        assert_eq!(q.bound_text(42), "optimal (cost = lower bound)");
        let optimal = PlanQuality {
            optimal: true,
            ..PlanQuality::default()
        };
        assert_eq!(optimal.bound_text(10), "optimal");
        assert_eq!(optimal.history_text(), "");
        assert_eq!(PlanQuality::default().bound_text(10), "", "a plan file");
    }

    #[test]
    fn load_plan_checks_the_file_against_the_current_world() {
        let dir = std::env::temp_dir().join(format!("armplan-app-plans-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let mut app = app_for("five-blocks-two-arms");
        // Two arms and the assignment's clear bug.
        let bad = dir.join("bug.plan");
        std::fs::write(
            &bad,
            "(unstack arm1 block_d block_e)\n(pick-up arm2 block_e table2)\n(stack arm1 block_d block_e)\n",
        )
        .unwrap();
        let before = app.world.clone();
        app.load_plan_path(&bad);
        assert_eq!(last(&app).level, Level::Error);
        assert!(
            last(&app).text.starts_with("plan refused: step 3 (stack arm1 block_d block_e): precondition (clear block_e) is false: block_e is held by arm2"),
            "{:?}",
            last(&app)
        );
        assert!(app.plan.is_none());
        assert_eq!(app.world, before);
        let good = dir.join("sas_plan");
        std::fs::write(
            &good,
            "(unstack arm1 block_d block_e)\n; cost = 1 (unit cost)\n",
        )
        .unwrap();
        app.load_plan_path(&good);
        assert_eq!(last(&app).level, Level::Info, "{:?}", last(&app));
        assert_eq!(app.plan.as_ref().map(|p| p.plan.len()), Some(1));
        // The menu lists both files of the folder.
        let listed: Vec<String> = list_plans(std::slice::from_ref(&dir))
            .into_iter()
            .map(|e| e.name)
            .collect();
        assert_eq!(listed, ["bug.plan", "sas_plan"]);
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Plays `ops` (a valid sequence) in the window's app frame by frame
    /// (`dts` cycled as frame times) and checks at every frame that the
    /// panel's arm and block lines and "Last action" say what the picture
    /// shows at that instant.
    fn check_frames(ops: Vec<workshop::world::Operation>, dts: &[f32]) -> Result<(), String> {
        use crate::gui::draw::{arm_state, block_line};
        use crate::gui::layout::{Layout, SceneGeometry};
        let mut app = app_for("five-blocks-two-arms");
        let ws = app.world.workspace_arc().clone();
        let (_order, schedule) = Schedule::of(&ops);
        let executor = PlanExecutor::from_operations(&ws, ops.clone());
        // The text of each time step, as "Last action" should show it once
        // that step's animation is over.
        let mut w = app.world.clone();
        let texts: Vec<String> = schedule
            .time_steps
            .iter()
            .map(|steps| {
                let t: Vec<String> = steps
                    .iter()
                    .map(|&i| executor.apply_index(&mut w, i).unwrap().describe(&ws))
                    .collect();
                t.join("; ")
            })
            .collect();
        app.plan = Some(PlanInfo {
            plan: Plan {
                steps: ops
                    .iter()
                    .map(|op| workshop::execution::executor::to_plan_step(&ws, op))
                    .collect(),
                cost: 0,
                general_cost: true,
            },
            executor,
            schedule,
            stats: Stats::default(),
            backend: Backend::Native,
            config: "test".into(),
            from: app.world.clone(),
            cost: 0,
            makespan_bound: 0,
            makespan_optimal: false,
            makespan_search: false,
            quality: PlanQuality::default(),
        });
        app.handle(UiEvent::Press(ButtonId::Execute));
        let l = Layout::new(1280.0, 800.0);
        let geo = SceneGeometry::new(
            l.workspace,
            ws.zones().len(),
            app.capacity(),
            &ws,
            true,
            l.font,
        );
        let mut frame = 0;
        while app.is_executing() && frame < 20_000 {
            app.update(dts[frame % dts.len()]);
            frame += 1;
            let shown = app.shown_world();
            let Some(anim) = app.animation() else {
                if shown != app.world {
                    return Err(format!(
                        "frame {frame}: no animation, yet the shown world differs"
                    ));
                }
                continue;
            };
            let pose = anim.pose(&geo);
            for arm in ws.arms() {
                let drawn = pose.arms[arm.id.index()].holding;
                let want = drawn.map_or("free".to_string(), |b| {
                    format!("holding {}", ws.block_name(b))
                });
                let said = arm_state(&shown, arm.id);
                if said != want {
                    return Err(format!(
                        "frame {frame} t={:.3}: panel says {} {said}, the picture {want}",
                        anim.t, arm.name
                    ));
                }
            }
            for b in ws.blocks() {
                let holder = pose.arms.iter().position(|a| a.holding == Some(b.id));
                let said = block_line(&shown, b.id);
                let in_arm = holder.map(|a| format!("{} in {}", b.name, ws.arms()[a].name));
                if in_arm.as_deref().is_some_and(|t| !said.starts_with(t))
                    || (in_arm.is_none() && said.contains(" in arm"))
                {
                    return Err(format!("frame {frame} t={:.3}: panel line `{said}`, the picture holds it in {holder:?}", anim.t));
                }
            }
            // During time step k, "Last action" is still step k-1.
            let k = app.exec.as_ref().map_or(0, |e| e.next) - 1;
            let want = k.checked_sub(1).map(|j| texts[j].clone());
            if app.last_action != want {
                return Err(format!(
                    "frame {frame}: last action {:?} during step {k}, want {want:?}",
                    app.last_action
                ));
            }
        }
        if app.last_action.as_ref() != texts.last() {
            return Err(format!("at the end: last action {:?}", app.last_action));
        }
        Ok(())
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]
        #[test]
        fn the_panel_matches_the_picture_at_every_frame(
            choices in proptest::collection::vec(0usize..1000, 1..10),
            dts in proptest::collection::vec(0.005f32..0.2, 1..8),
        ) {
            let sc = Scenario::load(format!("{SCENARIO_DIR}/five-blocks-two-arms.toml")).unwrap();
            let mut w = sc.world.clone();
            let mut ops = Vec::new();
            for c in choices {
                let options = w.applicable();
                if options.is_empty() {
                    break;
                }
                let op = options[c % options.len()];
                w.apply(&op).unwrap();
                ops.push(op);
            }
            if let Err(e) = check_frames(ops, &dts) {
                return Err(proptest::test_runner::TestCaseError::fail(e));
            }
        }
    }
}
