//! `armplan fuzz SURFACE`: a mutation-fuzzing campaign over every input
//! surface of the project, run from the binary (hidden subcommand) because
//! one surface, the window's event stream, is the [`crate::gui::app::App`]
//! state machine, which only this crate has. `examples/fuzz.rs` builds the
//! binary and runs this subcommand, so `cargo run --release --example fuzz
//! -- SURFACE --iterations N` is the documented entry point.
//!
//! Surfaces ([`Surface`]): PDDL domain + problem, plan files, scenario
//! TOML, search configuration strings, and the window's event stream.
//! Inputs are the bundled files (and the IPC tasks when `ARMPLAN_IPC_DIR`
//! is set) mutated by [`mutate`]: bit flips, interesting bytes (a Latin-1
//! `é`, parentheses, quotes, newlines), deletions, duplications, tokens of
//! the format and splices from other seeds. The event stream is random
//! pointer presses, releases, drags and keys at the window's real widget
//! positions.
//!
//! Each input runs under [`std::panic::catch_unwind`] on a worker thread;
//! a watchdog on the calling thread reports an input that runs longer than
//! [`HANG`] as a hang and stops the campaign (the worker cannot be killed).
//! Besides panics, each surface checks properties that must hold for every
//! input it accepts (a configuration prints back to itself, an accepted
//! scenario exports to PDDL that parses, the world's invariants hold after
//! every event); a violation counts as a failure. Failing inputs are saved
//! under `--failures` for regression tests.

use std::io::Write as _;
use std::panic::AssertUnwindSafe;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

mod surfaces;
mod ui;

/// An input that runs longer than this is a hang.
pub const HANG: Duration = Duration::from_secs(5);

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Surface {
    /// A PDDL domain and problem: decoded, parsed, checked, grounded and
    /// searched (a few milliseconds), any plan validated
    Pddl,
    /// A plan file against a bundled task: parsed and validated
    Plan,
    /// A scenario TOML file: loaded, exported to PDDL, re-read
    Scenario,
    /// A search configuration string: parsed and printed back
    Config,
    /// Window events (clicks, drags, keys, frames) through the app's state
    /// machine, the world's invariants checked after each
    Ui,
    /// Every surface in turn
    All,
}

impl Surface {
    const EACH: [Surface; 5] = [
        Surface::Pddl,
        Surface::Plan,
        Surface::Scenario,
        Surface::Config,
        Surface::Ui,
    ];

    fn name(self) -> &'static str {
        match self {
            Surface::Pddl => "pddl",
            Surface::Plan => "plan",
            Surface::Scenario => "scenario",
            Surface::Config => "config",
            Surface::Ui => "ui",
            Surface::All => "all",
        }
    }
}

#[derive(clap::Args, Debug)]
pub struct Args {
    /// What to fuzz
    #[arg(value_enum)]
    pub surface: Surface,
    /// Inputs per surface
    #[arg(long, default_value_t = 10_000)]
    pub iterations: u64,
    /// Stop each surface after this many seconds even if fewer inputs ran
    #[arg(long, value_name = "SECONDS")]
    pub seconds: Option<f64>,
    /// The random seed; the same seed gives the same inputs
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Where failing inputs are saved
    #[arg(long, value_name = "DIR", default_value = "fuzz-failures")]
    pub failures: PathBuf,
}

/// One input surface: its seeds, how it makes an input, how it runs one.
pub trait Target {
    /// Makes the next input (by default, a mutated seed).
    fn input(&mut self, rng: &mut StdRng) -> Vec<u8>;
    /// Runs one input; `Err` is a violated property.
    fn run(&mut self, input: &[u8]) -> Result<(), String>;
    /// What to save when `input` failed (by default the input itself; the
    /// event stream saves the events since its last reset).
    fn artefact(&self, input: &[u8]) -> Vec<u8> {
        input.to_vec()
    }
}

/// What a campaign on one surface found.
#[derive(Debug, Default)]
pub struct Report {
    pub inputs: u64,
    pub failures: u64,
    pub elapsed: Duration,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let surfaces: Vec<Surface> = match args.surface {
        Surface::All => Surface::EACH.to_vec(),
        s => vec![s],
    };
    quiet_panics();
    let mut failed = false;
    for surface in surfaces {
        let target = make_target(surface)?;
        let limit = args.seconds.map(Duration::from_secs_f64);
        let report = campaign(
            surface.name(),
            target,
            args.iterations,
            limit,
            args.seed,
            &args.failures,
        )?;
        println!(
            "{}: {} inputs, {} failures, {:.1} s",
            surface.name(),
            report.inputs,
            report.failures,
            report.elapsed.as_secs_f64()
        );
        failed |= report.failures > 0;
    }
    Ok(if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

fn make_target(surface: Surface) -> anyhow::Result<Box<dyn Target + Send>> {
    Ok(match surface {
        Surface::Pddl => Box::new(surfaces::Pddl::new()?),
        Surface::Plan => Box::new(surfaces::PlanFile::new()?),
        Surface::Scenario => Box::new(surfaces::ScenarioToml::new()?),
        Surface::Config => Box::new(surfaces::Config::new()),
        Surface::Ui => Box::new(ui::Events::new()?),
        Surface::All => unreachable!("split into surfaces by the caller"),
    })
}

thread_local! {
    /// The message of the last panic on this thread.
    static LAST_PANIC: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
    /// Whether this thread runs fuzzing inputs (its panics are recorded,
    /// not printed).
    static FUZZING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Panics on fuzzing workers are caught and reported by the campaign; the
/// default hook would print each one. Other threads keep the hook they had.
fn quiet_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(install_quiet_hook);
}

fn install_quiet_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !FUZZING.with(|f| f.get()) {
            return previous(info);
        }
        let message = match info.payload().downcast_ref::<&str>() {
            Some(s) => s.to_string(),
            None => match info.payload().downcast_ref::<String>() {
                Some(s) => s.clone(),
                None => "a panic".to_string(),
            },
        };
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("{message}{place}")));
    }));
}

/// The input being run and since when, for the watchdog.
struct Current {
    input: Mutex<Vec<u8>>,
    /// Microseconds since the campaign's start when it began; 0: idle.
    since_us: AtomicU64,
}

/// Runs `target` for `iterations` inputs (or until `limit`), on a worker
/// thread watched for hangs.
pub fn campaign(
    name: &str,
    mut target: Box<dyn Target + Send>,
    iterations: u64,
    limit: Option<Duration>,
    seed: u64,
    failures_dir: &Path,
) -> anyhow::Result<Report> {
    let start = Instant::now();
    let current = Arc::new(Current {
        input: Mutex::new(Vec::new()),
        since_us: AtomicU64::new(0),
    });
    let done = Arc::new(AtomicBool::new(false));
    let name_owned = name.to_string();
    let dir = failures_dir.to_path_buf();
    let worker = {
        let current = current.clone();
        let done = done.clone();
        std::thread::spawn(move || {
            FUZZING.with(|f| f.set(true));
            let budget = Budget {
                iterations,
                limit,
                seed,
                start,
            };
            let report = run_inputs(&mut *target, &budget, &current, &dir, &name_owned);
            done.store(true, Ordering::SeqCst);
            report
        })
    };
    watch_for_hangs(&done, &current, start, failures_dir, name);
    worker
        .join()
        .map_err(|_| anyhow::anyhow!("the fuzzing worker died"))
}

/// How many inputs a campaign runs, for how long, from which seed.
struct Budget {
    iterations: u64,
    limit: Option<Duration>,
    seed: u64,
    start: Instant,
}

/// Runs inputs of `target` within `budget`, publishing the current one in
/// `current` for the hang watch; each failing input is saved to `dir`,
/// and each distinct failure is reported once.
fn run_inputs(
    target: &mut (dyn Target + Send),
    budget: &Budget,
    current: &Current,
    dir: &Path,
    name: &str,
) -> Report {
    let start = budget.start;
    let mut rng = StdRng::seed_from_u64(budget.seed);
    let mut report = Report::default();
    let mut seen: Vec<String> = Vec::new();
    while report.inputs < budget.iterations && budget.limit.is_none_or(|l| start.elapsed() < l) {
        let input = target.input(&mut rng);
        if let Ok(mut slot) = current.input.lock() {
            slot.clone_from(&input);
        }
        let now = start.elapsed().as_micros() as u64;
        current.since_us.store(now.max(1), Ordering::SeqCst);
        let result = std::panic::catch_unwind(AssertUnwindSafe(|| target.run(&input)));
        current.since_us.store(0, Ordering::SeqCst);
        report.inputs += 1;
        let failure = match result {
            Ok(Ok(())) => None,
            Ok(Err(violation)) => Some(violation),
            Err(_) => Some(format!(
                "panic: {}",
                LAST_PANIC
                    .with(|p| p.borrow_mut().take())
                    .unwrap_or_default()
            )),
        };
        if let Some(why) = failure {
            report.failures += 1;
            let path = save(dir, name, report.inputs, &target.artefact(&input));
            // Each distinct failure once; the inputs all go to files.
            let key: String = why.chars().take(160).collect();
            if !seen.contains(&key) {
                eprintln!("{name}: input {}: {why} (saved to {path})", report.inputs);
                seen.push(key);
            }
        }
    }
    report.elapsed = start.elapsed();
    report
}

/// Until `done`, checks that no input has run longer than `HANG`; a hang
/// saves the input and ends the process with status 1, since the worker
/// thread cannot be stopped.
fn watch_for_hangs(
    done: &AtomicBool,
    current: &Current,
    start: Instant,
    failures_dir: &Path,
    name: &str,
) {
    while !done.load(Ordering::SeqCst) {
        std::thread::sleep(Duration::from_millis(50));
        let since = current.since_us.load(Ordering::SeqCst);
        if since > 0 {
            let running = start.elapsed().saturating_sub(Duration::from_micros(since));
            if running > HANG {
                let input = current.input.lock().map(|i| i.clone()).unwrap_or_default();
                let path = save(failures_dir, name, 0, &input);
                eprintln!(
                    "{name}: an input has run for {:.1} s, more than {} s: a hang (saved to {path})",
                    running.as_secs_f64(),
                    HANG.as_secs()
                );
                std::io::stderr().flush().ok();
                std::process::exit(1);
            }
        }
    }
}

/// Saves a failing input as `DIR/NAME-INDEX.bin`; returns the path (or why
/// it could not be saved).
fn save(dir: &Path, name: &str, index: u64, bytes: &[u8]) -> String {
    let path = dir.join(format!("{name}-{index}.bin"));
    match std::fs::create_dir_all(dir)
        .and_then(|()| workshop::pddl::export::write_atomically(&path, bytes))
    {
        Ok(()) => path.display().to_string(),
        Err(e) => format!("nowhere: cannot write {}: {e}", path.display()),
    }
}

/// Bytes that often break parsers: a Latin-1 `é`, a lone UTF-8 lead byte,
/// NUL, structure and line ends.
const INTERESTING: &[u8] = &[
    0x00, 0xe9, 0xc3, 0xff, b'(', b')', b'[', b']', b'"', b'\'', b'\n', b'\r', b';', b'#', b'=',
    b'-', b'?', b':', b',', b' ', b'\t', b'0', b'9',
];

/// Mutates `seed` by one to four edits; `tokens` are the format's words,
/// `others` the seeds to splice from.
pub fn mutate(rng: &mut StdRng, seed: &[u8], tokens: &[&str], others: &[Vec<u8>]) -> Vec<u8> {
    let mut b = seed.to_vec();
    for _ in 0..rng.gen_range(1..=4) {
        let len = b.len();
        let at = if len == 0 { 0 } else { rng.gen_range(0..len) };
        match rng.gen_range(0..8) {
            0 if len > 0 => b[at] ^= 1 << rng.gen_range(0..8),
            1 if len > 0 => b[at] = INTERESTING[rng.gen_range(0..INTERESTING.len())],
            2 if len > 0 => {
                let n = rng.gen_range(1..=16.min(len - at));
                b.drain(at..at + n);
            }
            3 if len > 0 => {
                let n = rng.gen_range(1..=64.min(len - at));
                let copy = b[at..at + n].to_vec();
                let to = rng.gen_range(0..=len);
                b.splice(to..to, copy);
            }
            4 | 5 if !tokens.is_empty() => {
                let t = tokens[rng.gen_range(0..tokens.len())];
                b.splice(at..at, t.bytes());
            }
            6 if !others.is_empty() => {
                let other = &others[rng.gen_range(0..others.len())];
                if !other.is_empty() {
                    let from = rng.gen_range(0..other.len());
                    let n = rng.gen_range(1..=128.min(other.len() - from));
                    let end = (at + rng.gen_range(0..=16)).min(len);
                    b.splice(at..end, other[from..from + n].iter().copied());
                }
            }
            7 if len > 0 => b.truncate(at),
            _ => b.insert(
                at.min(len),
                INTERESTING[rng.gen_range(0..INTERESTING.len())],
            ),
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A target that panics on inputs starting with `!` and reports a
    /// violation on `?`.
    struct Picky;

    impl Target for Picky {
        fn input(&mut self, rng: &mut StdRng) -> Vec<u8> {
            vec![[b'!', b'?', b'.'][rng.gen_range(0..3)]]
        }
        fn run(&mut self, input: &[u8]) -> Result<(), String> {
            match input[0] {
                b'!' => panic!("bang"),
                b'?' => Err("violated".into()),
                _ => Ok(()),
            }
        }
    }

    #[test]
    fn panics_and_violations_are_counted_and_saved() {
        quiet_panics();
        let dir = tempfile::tempdir().unwrap();
        let report = campaign("picky", Box::new(Picky), 300, None, 1, dir.path()).unwrap();
        assert_eq!(report.inputs, 300);
        let saved = std::fs::read_dir(dir.path()).unwrap().count() as u64;
        assert_eq!(saved, report.failures);
        // About two thirds of the inputs fail; all of them, not fewer.
        assert!(
            (150..=250).contains(&report.failures),
            "{}",
            report.failures
        );
    }

    #[test]
    fn mutation_is_deterministic_per_seed_and_changes_the_input() {
        let seed = b"(define (domain d))".to_vec();
        let run = |s| {
            let mut rng = StdRng::seed_from_u64(s);
            (0..50)
                .map(|_| mutate(&mut rng, &seed, &["(not "], &[]))
                .collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert!(run(3).iter().any(|m| *m != seed));
    }
}
