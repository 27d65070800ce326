//! `armplan plan`: plan a PDDL task, as a drop-in for
//! `fast-downward.py DOMAIN PROBLEM --search CONFIG`.
//!
//! It prints the lines Fast Downward prints for the same run ("Solution
//! found.", "Plan length: N step(s).", "Plan cost: N", "Expanded N
//! state(s).", "Search time: ...s", "Total time: ...s", "Peak memory: N KB",
//! ...), writes the plan in Fast Downward's `sas_plan` format to `sas_plan`
//! or `--plan-file` (atomically: a temporary file in the same directory,
//! then a rename, so a crash never leaves half a plan; like Fast Downward's
//! driver it first deletes a plan file left by an earlier run, so a stale
//! plan is never mistaken for this run's), and exits with Fast Downward's
//! exit codes (`driver/returncodes.py`):
//!
//! | code | meaning |
//! |---|---|
//! | 0 | plan found |
//! | 11 | proved unsolvable (goal atoms relaxed-unreachable, or the search space exhausted) |
//! | 12 | no plan found, without a proof (an incomplete search; the native engines are complete, so only another backend reports it) |
//! | 22 | memory limit reached |
//! | 23 | time limit reached |
//! | 31 | input error in the PDDL files (syntax, semantics, or a construct the grounder does not handle) |
//! | 32 | internal error of the planner (e.g. it found an invalid plan) |
//! | 33 | input error in the search configuration (Fast Downward's "usage error") |
//! | 34 | the configuration does not support the task (`lmcut()` with conditional effects) |
//! | 36 | input error of the command line: a file that cannot be read or written, a backend that is not available |
//! | 130 | interrupted by Ctrl-C (128 + SIGINT, the shell convention; Fast Downward has no code of its own for it) |
//!
//! An anytime configuration (an `iterated` search that can report several
//! plans, such as `seq-sat-lama-2011`) writes each better plan, as the
//! native planner reports it, to `P.1`, `P.2`, ... for the plan file `P`,
//! with a line on stdout, and no unnumbered plan file, as Fast Downward
//! does; the exit code is 0 when at least one plan was found, also when
//! the time limit ended the search.
//!
//! Besides `--search`, Fast Downward's driver options `--alias NAME` and
//! `--evaluator NAME=H` (also spelled `--heuristic`) are accepted: the
//! latter bind a heuristic for the search string, as `let(NAME, H, ...)`.
//!
//! On a terminal, a long search shows its progress on stderr (expanded
//! states, the current f or best h, elapsed time), and Ctrl-C stops it
//! cleanly (a second Ctrl-C exits at once).

use std::fmt::Write as _;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

use anyhow::Context;
use planners::config::{ConfigError, SearchConfig};
use planners::{Limit, Limits, Outcome, PlanError, Progress, Stats, Unsolvability};

/// Exit codes (see the module documentation): Fast Downward's, taken by
/// name from the planner library's one table of them, and the shell's for
/// an interrupt.
pub mod exit {
    use planners::fast_downward::FdExitCode;

    /// Fast Downward's code named `name`; a name not in its table stops
    /// the build.
    const fn fd(name: &str) -> u8 {
        match FdExitCode::code_of(name) {
            Some(code) => code as u8,
            None => panic!("not a Fast Downward exit code name"),
        }
    }

    pub const PLAN_FOUND: u8 = fd("SUCCESS");
    pub const UNSOLVABLE: u8 = fd("SEARCH_UNSOLVABLE");
    pub const NO_PLAN_FOUND: u8 = fd("SEARCH_UNSOLVED_INCOMPLETE");
    pub const OUT_OF_MEMORY: u8 = fd("SEARCH_OUT_OF_MEMORY");
    pub const OUT_OF_TIME: u8 = fd("SEARCH_OUT_OF_TIME");
    pub const PDDL_INPUT_ERROR: u8 = fd("TRANSLATE_INPUT_ERROR");
    pub const CRITICAL_ERROR: u8 = fd("SEARCH_CRITICAL_ERROR");
    pub const SEARCH_INPUT_ERROR: u8 = fd("SEARCH_INPUT_ERROR");
    pub const UNSUPPORTED: u8 = fd("SEARCH_UNSUPPORTED");
    pub const DRIVER_INPUT_ERROR: u8 = fd("DRIVER_INPUT_ERROR");
    /// 128 + SIGINT, as a shell reports a process that Ctrl-C ended.
    pub const INTERRUPTED: u8 = 130;
}

use crate::backend::Backend;

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The PDDL domain file
    pub domain: PathBuf,
    /// The PDDL problem file
    pub problem: PathBuf,
    /// The search configuration in Fast Downward's syntax, e.g. `astar(lmcut())`
    /// or `lazy_greedy([ff()], preferred=[ff()])`, or an alias (seq-opt-lmcut, lama-first, seq-sat-lama-2011, lama, armplan-sat)
    #[arg(long, value_name = "CONFIG")]
    pub search: Option<String>,
    /// A configuration alias, as Fast Downward's `--alias` (seq-opt-lmcut, lama-first, seq-sat-lama-2011, lama, armplan-sat)
    #[arg(long, value_name = "NAME", conflicts_with = "search")]
    pub alias: Option<String>,
    /// Binds a heuristic for the search string, as Fast Downward's `--evaluator h=ff()`
    #[arg(long = "evaluator", visible_alias = "heuristic", value_name = "NAME=H")]
    pub evaluators: Vec<String>,
    /// Which planner runs
    #[arg(long, value_enum, default_value_t = Backend::Native)]
    pub backend: Backend,
    /// Fast Downward's fast-downward.py or fast-downward executable, for
    /// --backend fast-downward (default: FAST_DOWNWARD, planners/.venv, PATH)
    #[arg(long, value_name = "PATH")]
    pub fd_path: Option<PathBuf>,
    /// Where the plan is written
    #[arg(long, value_name = "PATH", default_value = "sas_plan")]
    pub plan_file: PathBuf,
    /// Wall-clock limit for the whole run, in seconds (suffixes s, m, h accepted)
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub time_limit: Option<Duration>,
    /// Memory limit in MiB (suffixes K, M, G accepted)
    #[arg(long, value_name = "MB", value_parser = parse_megabytes)]
    pub memory_limit: Option<u64>,
}

/// `30`, `30s`, `2.5m`, `1h`.
pub(super) fn parse_seconds(s: &str) -> Result<Duration, String> {
    let t = s.trim();
    let (num, factor) = match t.char_indices().last() {
        Some((i, 's')) => (&t[..i], 1.0),
        Some((i, 'm')) => (&t[..i], 60.0),
        Some((i, 'h')) => (&t[..i], 3600.0),
        _ => (t, 1.0),
    };
    let v: f64 = num
        .parse()
        .map_err(|_| format!("`{s}` is not a number of seconds"))?;
    if !(v.is_finite() && v >= 0.0) {
        return Err(format!("`{s}` is not a non-negative number of seconds"));
    }
    Duration::try_from_secs_f64(v * factor).map_err(|e| format!("`{s}`: {e}"))
}

/// `512`, `512M`, `2G`, `100000K` (MiB).
pub(super) fn parse_megabytes(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let (num, kib) = match t.char_indices().last() {
        Some((i, 'k' | 'K')) => (&t[..i], 1u64),
        Some((i, 'm' | 'M')) => (&t[..i], 1024),
        Some((i, 'g' | 'G')) => (&t[..i], 1024 * 1024),
        _ => (t, 1024),
    };
    let v: u64 = num
        .parse()
        .map_err(|_| format!("`{s}` is not a whole number of megabytes"))?;
    Ok(v.saturating_mul(kib).div_ceil(1024))
}

/// The search string with `--evaluator` bindings wrapped around it.
fn search_string(args: &Args) -> Result<String, String> {
    let mut s = match (&args.search, &args.alias) {
        (Some(s), _) => s.clone(),
        (None, Some(a)) => a.clone(),
        (None, None) => {
            return Err("no search configuration: give --search CONFIG (e.g. --search 'astar(lmcut())') or --alias NAME".into())
        }
    };
    for binding in args.evaluators.iter().rev() {
        let Some((name, h)) = binding.split_once('=') else {
            return Err(format!(
                "--evaluator expects NAME=HEURISTIC, e.g. --evaluator 'h=ff()', got `{binding}`"
            ));
        };
        s = format!("let({}, {}, {s})", name.trim(), h.trim());
    }
    Ok(s)
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let start = Instant::now();
    let (config, domain_text, problem_text) = match read_inputs(&args) {
        Ok(inputs) => inputs,
        Err(code) => return Ok(code),
    };
    let cancel = Arc::new(AtomicBool::new(false));
    install_ctrl_c(cancel.clone());
    let resolved = crate::backend::or_native("plan", args.backend, args.fd_path.as_deref());
    let printer = std::io::stderr().is_terminal().then(progress_printer);
    let anytime = (config.is_anytime() && resolved.backend == Backend::Native)
        .then(|| Arc::new(AnytimeWriter::new(&args.plan_file, printer.is_some())));
    let limits = Limits {
        time: args.time_limit,
        memory_mb: args.memory_limit,
        cancel: Some(cancel.clone()),
        progress: progress_callback(anytime.clone(), printer.clone()),
    };
    print_config(&config);
    let text = planners::PddlText {
        domain: &domain_text,
        domain_file: &args.domain.display().to_string(),
        problem: &problem_text,
        problem_file: &args.problem.display().to_string(),
    };
    let result = solve(&resolved, text, &config, &limits);
    if printer.is_some() {
        // End the progress line.
        eprint!("\r\x1b[K");
    }
    let outcome = match result {
        Ok(o) => o,
        Err(e) => return Ok(report_error(&e)),
    };
    if let Some(e) = anytime.as_ref().and_then(|w| w.take_error()) {
        eprintln!("armplan plan: {e:#}");
        return Ok(ExitCode::from(exit::DRIVER_INPUT_ERROR));
    }
    let mut out = String::new();
    let code = report_outcome(&mut out, &config, &outcome, start);
    if let Some(plan) = outcome.plan() {
        out.push_str(&quality_line(text, &config, plan.cost));
    }
    // An anytime search wrote each of its plans as it found them (the best
    // one last), as Fast Downward does, and no unnumbered plan file.
    let written = anytime.as_ref().is_some_and(|w| w.count() > 0);
    if let Some(plan) = outcome.plan().filter(|_| !written) {
        if let Err(e) = write_atomically(&args.plan_file, &plan.to_sas_plan()) {
            print!("{out}");
            eprintln!("armplan plan: {e:#}");
            return Ok(ExitCode::from(exit::DRIVER_INPUT_ERROR));
        }
    }
    print!("{out}");
    Ok(ExitCode::from(code))
}

/// The configuration and the two PDDL texts of `args`, with the stale
/// plan files removed; or the exit code of the input error, said on
/// stderr.
fn read_inputs(args: &Args) -> Result<(SearchConfig, String, String), ExitCode> {
    let fail = |message: String, code: u8| {
        eprintln!("armplan plan: {message}");
        ExitCode::from(code)
    };
    let config_text = search_string(args).map_err(|m| fail(m, exit::SEARCH_INPUT_ERROR))?;
    let config = workshop::planning::parse_config(&config_text)
        .map_err(|e| fail(describe_config_error(&e), exit::SEARCH_INPUT_ERROR))?;
    let texts = crate::input::read_pddl(&args.domain, "domain")
        .and_then(|d| crate::input::read_pddl(&args.problem, "problem").map(|p| (d, p)));
    let (domain_text, problem_text) = texts.map_err(|e| {
        let code = match e {
            crate::input::ReadError::Io(_) => exit::DRIVER_INPUT_ERROR,
            crate::input::ReadError::Bytes(_) => exit::PDDL_INPUT_ERROR,
        };
        fail(e.to_string(), code)
    })?;
    remove_stale_plan(&args.plan_file)
        .map_err(|e| fail(format!("{e:#}"), exit::DRIVER_INPUT_ERROR))?;
    Ok((config, domain_text, problem_text))
}

/// The progress callback: the anytime plan writer and the terminal's
/// progress line, either, both or none.
fn progress_callback(
    anytime: Option<Arc<AnytimeWriter>>,
    printer: Option<planners::ProgressFn>,
) -> Option<planners::ProgressFn> {
    let Some(writer) = anytime else {
        return printer;
    };
    Some(Arc::new(move |progress: &Progress| {
        writer.report(progress);
        if let Some(p) = &printer {
            p(progress);
        }
    }))
}

/// The `Search configuration:` lines.
fn print_config(config: &SearchConfig) {
    match (&config.non_unit, &config.alias) {
        // An alias with Fast Downward's --if-unit-cost branches: the
        // grounded task decides which one runs.
        (Some(other), Some(alias)) => {
            println!("Search configuration: {alias}");
            println!(
                "  if every operator costs 1: {}",
                config.for_task_costs(true)
            );
            println!("  otherwise: {other}");
        }
        _ => println!("Search configuration: {config}"),
    }
}

/// Runs the chosen backend on the PDDL texts.
fn solve(
    resolved: &crate::backend::Resolved,
    text: planners::PddlText<'_>,
    config: &SearchConfig,
    limits: &Limits,
) -> Result<Outcome, PlanError> {
    match resolved.backend {
        Backend::Native => planners::solve_text(text, config, limits),
        // The project's parser reads the files first, so input errors get
        // the same located messages whichever backend runs.
        _ => planners::pddl::parse_task(text)
            .map_err(PlanError::from)
            .and_then(|(domain, problem)| {
                let input = planners::PlanningInput {
                    domain: &domain,
                    problem: &problem,
                };
                resolved.planner.solve(input, config, limits)
            }),
    }
}

/// `Plan quality: plan cost 52, lower bound 44 (h^LM-cut of the initial
/// state), gap 18%`, the bound computed on the native grounding of the same
/// files within [`workshop::planning::BOUND_TIME`] (not counted in the
/// times above), or `Plan quality: plan cost 10, optimal` for an optimal
/// configuration.
fn quality_line(
    text: planners::PddlText<'_>,
    config: &SearchConfig,
    cost: planners::Cost,
) -> String {
    let bound = (!config.is_optimal())
        .then(|| {
            let (domain, problem) = planners::pddl::parse_task(text).ok()?;
            let limits = Limits {
                time: Some(workshop::planning::BOUND_TIME),
                ..Limits::default()
            };
            let with_landmarks = workshop::planning::BOUND_WITH_LANDMARKS;
            planners::lower_bound(&domain, &problem, &limits, with_landmarks)
                .ok()
                .flatten()
        })
        .flatten();
    let quality = workshop::planning::Quality::of(cost, config.is_optimal(), bound);
    let time = bound.map_or(String::new(), |b| {
        format!(" (bound computed in {:.3}s)", b.time.as_secs_f64())
    });
    format!("Plan quality: {}{time}\n", quality.describe(cost))
}

fn describe_config_error(e: &ConfigError) -> String {
    // The message, then the input with a caret under the column.
    let caret = " ".repeat(e.column.saturating_sub(1)) + "^";
    format!(
        "invalid search configuration: {} at column {}\n  {}\n  {caret}\n{}",
        e.message, e.column, e.input, e.accepted
    )
}

fn report_error(e: &PlanError) -> ExitCode {
    eprintln!("armplan plan: {e}");
    ExitCode::from(match e {
        PlanError::Pddl(_) | PlanError::Grounding(_) => exit::PDDL_INPUT_ERROR,
        PlanError::Config(_) => exit::UNSUPPORTED,
        PlanError::BackendUnavailable(_) => exit::DRIVER_INPUT_ERROR,
        PlanError::Backend { .. } => exit::CRITICAL_ERROR,
    })
}

/// Writes the Fast Downward-style report of `outcome` into `out` and
/// returns the exit code.
fn report_outcome(
    out: &mut String,
    config: &SearchConfig,
    outcome: &Outcome,
    start: Instant,
) -> u8 {
    let stats = outcome.stats();
    if let (Some(f), Some(o)) = (stats.facts, stats.operators) {
        let _ = writeln!(out, "Ground task: {f} facts, {o} operators");
    }
    if let (Some(h), Some(kind)) = (stats.initial_h, config.heuristics.first()) {
        let _ = writeln!(out, "Initial heuristic value for {}: {h}", kind.name());
    }
    let code = match outcome {
        Outcome::Solved { plan, .. } => {
            let _ = writeln!(out, "Solution found!");
            for step in &plan.steps {
                let name = step.to_string();
                let name = &name[1..name.len() - 1];
                let _ = writeln!(out, "{name}");
            }
            let _ = writeln!(out, "Plan length: {} step(s).", plan.len());
            let _ = writeln!(out, "Plan cost: {}", plan.cost);
            exit::PLAN_FOUND
        }
        Outcome::Unsolvable { reason, .. } => {
            match reason {
                Unsolvability::GoalUnreachable { atoms } => {
                    let _ = writeln!(
                        out,
                        "Goal relaxed-unreachable: no action sequence can make these goal atoms true: {}",
                        atoms.join(", ")
                    );
                }
                Unsolvability::SearchExhausted => {
                    let _ = writeln!(out, "Completely explored state space -- no solution!");
                }
                Unsolvability::Reported => {}
            }
            let _ = writeln!(out, "Search terminated -- no plan exists!");
            exit::UNSOLVABLE
        }
        Outcome::NoPlanFound { .. } => {
            let _ = writeln!(out, "Search stopped without finding a solution.");
            exit::NO_PLAN_FOUND
        }
        Outcome::LimitReached { which, .. } => {
            let _ = writeln!(
                out,
                "{} has been reached.",
                match which {
                    Limit::Time => "Time limit",
                    Limit::Memory => "Memory limit",
                }
            );
            match which {
                Limit::Time => exit::OUT_OF_TIME,
                Limit::Memory => exit::OUT_OF_MEMORY,
            }
        }
        Outcome::Cancelled { .. } => {
            let _ = writeln!(out, "Interrupted: the search was cancelled.");
            exit::INTERRUPTED
        }
    };
    write_stats(out, stats, start);
    match outcome {
        Outcome::Solved { .. } => {
            let _ = writeln!(out, "Solution found.");
        }
        Outcome::Unsolvable { .. } => {
            let _ = writeln!(out, "Task is provably unsolvable.");
        }
        _ => {}
    }
    if let Some(kb) = stats.peak_memory_kb {
        let _ = writeln!(out, "Peak memory: {kb} KB");
    }
    code
}

fn write_stats(out: &mut String, s: &Stats, start: Instant) {
    let _ = writeln!(out, "Expanded {} state(s).", s.expanded);
    let _ = writeln!(out, "Reopened {} state(s).", s.reopened);
    let _ = writeln!(out, "Evaluated {} state(s).", s.evaluated);
    let _ = writeln!(out, "Generated {} state(s).", s.generated);
    let _ = writeln!(out, "Dead ends: {} state(s).", s.dead_ends);
    let secs = |d: Duration| d.as_secs_f64();
    let _ = writeln!(out, "Grounding time: {:.6}s", secs(s.grounding_time));
    let _ = writeln!(out, "Search time: {:.6}s", secs(s.search_time));
    // The planner's total plus reading the files and parsing the
    // configuration, which the library call does not see.
    let total = s.total_time.max(start.elapsed());
    let _ = writeln!(out, "Total time: {:.6}s", secs(total));
}

/// A progress callback that redraws one stderr line at most ten times a
/// second.
fn progress_printer() -> planners::ProgressFn {
    let last = Mutex::new(None::<Instant>);
    Arc::new(move |p: &Progress| {
        let Ok(mut last) = last.lock() else { return };
        if last.is_some_and(|t| t.elapsed() < Duration::from_millis(100)) {
            return;
        }
        *last = Some(Instant::now());
        let bound = p.bound.map_or(String::from("-"), |b| b.to_string());
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r\x1b[K[{:.1}s] expanded {}, evaluated {}, f/h {bound}",
            p.elapsed.as_secs_f64(),
            p.expanded,
            p.evaluated
        );
        let _ = err.flush();
    })
}

/// Ctrl-C sets `cancel`; a second Ctrl-C exits at once. The handler can be
/// installed once per process; later calls share the first flag's fate,
/// which is fine for a command that plans once.
fn install_ctrl_c(cancel: Arc<AtomicBool>) {
    static INSTALLED: OnceLock<()> = OnceLock::new();
    INSTALLED.get_or_init(|| {
        let _ = ctrlc::set_handler(move || {
            if cancel.swap(true, Ordering::SeqCst) {
                std::process::exit(i32::from(exit::INTERRUPTED));
            }
        });
    });
}

/// Deletes the plan files left by an earlier run, `P` and `P.1`, `P.2`,
/// ... up to the first missing number (Fast Downward's driver does the
/// same), so that a failed run leaves no plan behind.
fn remove_stale_plan(path: &Path) -> anyhow::Result<()> {
    let remove = |p: &Path| match std::fs::remove_file(p) {
        Ok(()) => Ok(true),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(false),
        Err(e) => Err(e).with_context(|| format!("cannot remove the old plan {}", p.display())),
    };
    remove(path)?;
    for n in 1.. {
        if !remove(&numbered(path, n))? {
            break;
        }
    }
    Ok(())
}

/// `P.n`, the name of the `n`-th plan of an anytime search.
fn numbered(path: &Path, n: usize) -> PathBuf {
    let mut name = path.as_os_str().to_os_string();
    name.push(format!(".{n}"));
    PathBuf::from(name)
}

/// Writes each improved plan of an anytime search to `P.1`, `P.2`, ... as
/// the progress callback reports it, and prints a line for it on stdout.
struct AnytimeWriter {
    path: PathBuf,
    /// Whether a progress line on stderr must be cleared first.
    clear_line: bool,
    state: Mutex<AnytimeState>,
}

#[derive(Default)]
struct AnytimeState {
    count: usize,
    error: Option<anyhow::Error>,
}

impl AnytimeWriter {
    fn new(path: &Path, clear_line: bool) -> AnytimeWriter {
        AnytimeWriter {
            path: path.to_path_buf(),
            clear_line,
            state: Mutex::new(AnytimeState::default()),
        }
    }

    fn report(&self, progress: &Progress) {
        let Some(plan) = &progress.plan else { return };
        let Ok(mut state) = self.state.lock() else {
            return;
        };
        if state.error.is_some() {
            return;
        }
        let path = numbered(&self.path, state.count + 1);
        if let Err(e) = write_atomically(&path, &plan.to_sas_plan()) {
            state.error = Some(e);
            return;
        }
        state.count += 1;
        if self.clear_line {
            eprint!("\r\x1b[K");
        }
        println!(
            "New plan {}: cost {}, {} step(s), found after {:.3}s and {} expansion(s), written to {}",
            state.count,
            plan.cost,
            plan.len(),
            progress.elapsed.as_secs_f64(),
            progress.expanded,
            path.display()
        );
    }

    /// How many plans were written.
    fn count(&self) -> usize {
        self.state.lock().map_or(0, |s| s.count)
    }

    /// The error that stopped the writing of plans, if any.
    fn take_error(&self) -> Option<anyhow::Error> {
        self.state.lock().ok().and_then(|mut s| s.error.take())
    }
}

/// Writes `text` to `path` atomically, with the mode the umask gives
/// (see [`workshop::pddl::export::write_atomically`]).
pub fn write_atomically(path: &Path, text: &str) -> anyhow::Result<()> {
    workshop::pddl::export::write_atomically(path, text)
        .with_context(|| format!("cannot write the plan to {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_and_memory_limits_accept_fast_downward_suffixes() {
        assert_eq!(parse_seconds("30"), Ok(Duration::from_secs(30)));
        assert_eq!(parse_seconds("30s"), Ok(Duration::from_secs(30)));
        assert_eq!(parse_seconds("1.5m"), Ok(Duration::from_secs(90)));
        assert_eq!(parse_seconds("1h"), Ok(Duration::from_secs(3600)));
        assert!(parse_seconds("-1").is_err());
        assert!(parse_seconds("soon").is_err());
        assert_eq!(parse_megabytes("512"), Ok(512));
        assert_eq!(parse_megabytes("2G"), Ok(2048));
        assert_eq!(parse_megabytes("1536K"), Ok(2));
        assert!(parse_megabytes("lots").is_err());
    }

    #[test]
    fn evaluator_bindings_wrap_the_search_in_let() {
        let args = Args {
            search: Some("lazy_greedy([h], preferred=[h])".into()),
            evaluators: vec!["h=ff()".into(), "g = goalcount()".into()],
            ..Args::default()
        };
        let s = search_string(&args).unwrap();
        assert_eq!(
            s,
            "let(h, ff(), let(g, goalcount(), lazy_greedy([h], preferred=[h])))"
        );
        assert_eq!(
            workshop::planning::parse_config(&s).unwrap(),
            SearchConfig::lazy_greedy_ff()
        );
        let args = Args {
            alias: Some("seq-opt-lmcut".into()),
            ..Args::default()
        };
        assert_eq!(search_string(&args).unwrap(), "seq-opt-lmcut");
        assert!(search_string(&Args::default()).is_err());
    }

    #[test]
    fn plans_are_written_atomically_and_replace_old_ones() {
        let dir = std::env::temp_dir().join(format!("armplan-plan-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("sas_plan");
        write_atomically(&path, "old\n").unwrap();
        write_atomically(&path, "(a)\n; cost = 1 (unit cost)\n").unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "(a)\n; cost = 1 (unit cost)\n"
        );
        let leftovers: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(leftovers, [std::ffi::OsString::from("sas_plan")]);
        remove_stale_plan(&path).unwrap();
        assert!(!path.exists());
        remove_stale_plan(&path).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
