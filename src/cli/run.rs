//! `armplan run`: load a scenario, check its goal, plan, execute the plan in
//! the simulation and report the outcome.
//!
//! The output is the plan as a step log grouped by parallel time step
//! (which arm does what, where), the plan length, cost and makespan, the
//! search statistics, the schedule as a text Gantt chart (a row per arm), the
//! final arrangement, and `goal reached` or why not.
//!
//! A satisficing search's plan comes with an admissible lower bound on the
//! optimal cost and the gap (`plan cost 52, lower bound 44 (h^LM-cut of the
//! initial state), gap 18%`); an anytime search (the default above 10
//! blocks, `seq-sat-lama-2011`) prints a line for each cheaper plan as it
//! finds it, runs until the time limit and executes the best one.
//!
//! | exit code | meaning |
//! |---|---|
//! | 0 | the plan was executed and the goal holds |
//! | 1 | the goal was not reached: refused before planning (with the relation at fault), proved unsolvable, no plan within the limits, or cancelled |
//! | 2 | an error: unreadable scenario, bad configuration, a backend that fails or returns a plan the simulation refuses |

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

use anyhow::Context;
use planners::config::SearchConfig;
use planners::Limits;

use crate::backend::Backend;
use crate::cli::report::{report, GOAL_NOT_REACHED};
use workshop::planning::{plan_for_makespan, plan_reporting, Planned, PlanningError};
use workshop::scenario::Scenario;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scenario file (TOML)
    #[arg(long, short)]
    pub scenario: PathBuf,
    /// The search configuration in Fast Downward's syntax, or an alias;
    /// `auto` is astar(lmcut()) up to 10 blocks and the anytime
    /// seq-sat-lama-2011 above, which searches for cheaper plans until the
    /// time limit
    #[arg(long, value_name = "CONFIG", default_value = "auto")]
    pub search: String,
    /// Which planner runs
    #[arg(long, value_enum, default_value_t = Backend::Native)]
    pub backend: Backend,
    /// Fast Downward's fast-downward.py or fast-downward executable, for
    /// --backend fast-downward (default: FAST_DOWNWARD, planners/.venv, PATH)
    #[arg(long, value_name = "PATH")]
    pub fd_path: Option<PathBuf>,
    /// Wall-clock limit for planning, in seconds
    #[arg(long, value_name = "SECONDS", default_value_t = 60.0)]
    pub time_limit: f64,
    /// Execute this plan file (ours, Fast Downward's sas_plan, or the
    /// assignment's 3-argument form) instead of planning
    #[arg(long, value_name = "PLANFILE")]
    pub plan: Option<PathBuf>,
    /// What the plan minimises: its cost (the sum of move costs, then the
    /// shortest schedule of that plan), or its makespan (the number of
    /// parallel time steps; the cost objective with --search takes over if
    /// the makespan search does not finish in half the time limit)
    #[arg(long, value_enum, default_value_t = Objective::Cost)]
    pub objective: Objective,
}

/// What `armplan run` minimises.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Objective {
    /// The plan's cost.
    #[default]
    Cost,
    /// The plan's makespan (parallel time steps).
    Makespan,
}

impl Default for Args {
    fn default() -> Args {
        Args {
            scenario: PathBuf::from(crate::repo::DEFAULT_SCENARIO),
            search: "auto".into(),
            backend: Backend::Native,
            fd_path: None,
            time_limit: 60.0,
            plan: None,
            objective: Objective::Cost,
        }
    }
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let s =
        crate::cli::plan_file::load_scenario(&args.scenario).context("cannot load the scenario")?;
    let search = match args.search.as_str() {
        "auto" => workshop::planning::default_config(&s.world),
        other => other,
    };
    let config = workshop::planning::parse_config(search)
        .map_err(|e| anyhow::anyhow!("invalid search configuration: {e}"))?;
    let time = Duration::try_from_secs_f64(args.time_limit)
        .map_err(|_| anyhow::anyhow!("--time-limit must be a non-negative number of seconds"))?;
    let planner = crate::backend::or_native("run", args.backend, args.fd_path.as_deref()).planner;
    let cancel = Arc::new(AtomicBool::new(false));
    let limits = Limits {
        time: Some(time),
        cancel: Some(cancel),
        ..Limits::default()
    };
    print_header(&s);
    if let Some(plan) = &args.plan {
        return crate::cli::plan_file::run(&s, plan);
    }
    if args.objective == Objective::Makespan {
        if !s.world.workspace().unit_durations() {
            println!("{DURATIONS_NOTE}");
        } else if let Some(code) = run_for_makespan(&s, time, &limits)? {
            return Ok(code);
        }
    }
    println!(
        "planning with {} and {}",
        planner.name(),
        config_name(&config)
    );
    let limits = Limits {
        progress: Some(print_improvements()),
        ..limits
    };
    let planned = match plan_reporting(
        &s.world,
        &s.goal,
        &s.name,
        planner.as_ref(),
        &config,
        &limits,
        &|b| {
            println!(
                "lower bound {} ({} of the initial state), computed in {:.3}s",
                b.cost,
                b.source.name(),
                b.time.as_secs_f64()
            )
        },
    ) {
        Ok(p) => p,
        Err(PlanningError::Goal(e)) => {
            println!("goal not reached: the goal is refused before planning: {e}");
            return Ok(ExitCode::from(GOAL_NOT_REACHED));
        }
        Err(e) => return Err(e).context("planning failed"),
    };
    let optimal = if config.is_optimal() {
        " (optimal)"
    } else {
        ""
    };
    if let Some(line) = quality_line(&planned, &config) {
        println!("{line}");
    }
    print!("{}", report(&s, &planned, optimal, ""));
    Ok(exit_code(&s, &planned))
}

/// The configuration as the user named it: an alias by its name (its
/// expansion is long), anything else as Fast Downward's syntax.
fn config_name(config: &SearchConfig) -> String {
    config.alias.clone().unwrap_or_else(|| config.to_string())
}

/// A progress callback that prints a line for each plan an anytime search
/// reports, as it arrives.
fn print_improvements() -> planners::ProgressFn {
    let count = AtomicUsize::new(0);
    Arc::new(move |p: &planners::Progress| {
        if let Some(plan) = &p.plan {
            let n = count.fetch_add(1, Ordering::Relaxed) + 1;
            println!(
                "new plan {n}: cost {}, {} steps, found after {:.3}s ({} states expanded)",
                plan.cost,
                plan.len(),
                p.elapsed.as_secs_f64(),
                p.expanded
            );
        }
    })
}

/// For a satisficing search's plan: which of the anytime plans it is, and
/// its cost against the lower bound (`plan cost 52, lower bound 44 (...),
/// gap 18%`).
fn quality_line(planned: &Planned, config: &SearchConfig) -> Option<String> {
    let plan = planned.solution.as_ref()?;
    if config.is_optimal() {
        return None;
    }
    let quality = planned.quality(config)?.describe(plan.plan.cost);
    Some(match planned.improvements.last() {
        Some(best) => format!(
            "best plan: new plan {}, found after {:.3}s; {quality}",
            planned.improvements.len(),
            best.elapsed.as_secs_f64()
        ),
        None => quality,
    })
}

/// The scenario's size and goal, as `run` prints them first.
fn print_header(s: &Scenario) {
    let ws = s.world.workspace();
    println!(
        "scenario {}: {}, {}, {}",
        s.name,
        count(ws.blocks().len(), "block"),
        count(ws.zones().len(), "zone"),
        count(ws.arms().len(), "arm")
    );
    let goal: Vec<String> = s.goal.relations.iter().map(|r| r.describe(ws)).collect();
    println!("goal: {}", goal.join(", "));
}

/// What `--objective makespan` does on a scenario with durations other
/// than 1, whose time the makespan search (unit time steps) cannot count.
pub const DURATIONS_NOTE: &str = "the scenario has durations other than 1 and the makespan search counts unit time steps: planning for cost and scheduling that plan exactly (its makespan is the shortest for this plan, not proved over all plans)";

/// `--objective makespan`: the makespan search for half the time limit.
/// The exit code when it decided the run (a plan, or a refused goal);
/// `None` when it stopped, and the cost search is to run.
fn run_for_makespan(
    s: &Scenario,
    time: Duration,
    limits: &Limits,
) -> anyhow::Result<Option<ExitCode>> {
    let half = Limits {
        time: Some(time / 2),
        ..limits.clone()
    };
    println!(
        "planning for makespan, at most {:.1} s",
        time.as_secs_f64() / 2.0
    );
    match plan_for_makespan(&s.world, &s.goal, &s.name, &half) {
        Ok((planned, _)) if planned.solution.is_some() => {
            print!("{}", report(s, &planned, "", " (makespan-optimal)"));
            return Ok(Some(exit_code(s, &planned)));
        }
        Ok((planned, search)) => {
            println!(
                "makespan search: {} states expanded, stopped: every plan needs at least {} time steps",
                planned.stats().expanded,
                search.lower_bound
            );
        }
        Err(PlanningError::Goal(e)) => {
            println!("goal not reached: the goal is refused before planning: {e}");
            return Ok(Some(ExitCode::from(GOAL_NOT_REACHED)));
        }
        Err(e) => return Err(e).context("planning failed"),
    }
    Ok(None)
}

/// 0 when the plan reached the goal, [`GOAL_NOT_REACHED`] otherwise.
fn exit_code(s: &Scenario, planned: &Planned) -> ExitCode {
    ExitCode::from(match &planned.solution {
        Some(sol) if s.goal.holds(&sol.final_world) => 0,
        _ => GOAL_NOT_REACHED,
    })
}

/// "1 arm", "3 arms".
fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}
