//! Measures heuristic evaluations per second on one task.
//!
//! `cargo run --release -p planners --example heuristic_speed -- DOMAIN PROBLEM [STATES [HEURISTIC]]`
//!
//! Collects up to STATES (default 2000) distinct states by breadth-first
//! search from the initial state, then evaluates every heuristic on all of
//! them (repeating the pass until at least half a second has elapsed) and
//! prints the initial h-value and evaluations per second of each. FF is
//! timed with preferred operators requested, as lazy greedy search does.
//! With STATES = 0 it prints the initial h-values only. With
//! `search=CONFIG` in place of STATES it runs the native search instead
//! (`search='astar(lmcut())'`) and prints its statistics and speed, to
//! compare with Fast Downward's "Evaluations" and "Search time" lines.
//! Time is the thread's CPU time, so other processes on a busy machine
//! disturb the numbers less than they would wall time.

use std::collections::{HashSet, VecDeque};
use std::time::Instant;

use anyhow_free::Result;
use planners::config::HeuristicKind;
use planners::heuristics::create;
use planners::state::{apply, State};

/// Runs the native search with `config` and prints its speed.
fn run_search(task: &planners::task::Task, config: &str) -> Result<()> {
    use planners::search::{search, Control, EngineSpec, Evaluators, SearchOutcome};
    let config = planners::config::SearchConfig::parse(config).map_err(|e| e.to_string())?;
    let mut evaluators = Evaluators::for_config(task, &config).map_err(|e| e.to_string())?;
    let (t0, c0) = (Instant::now(), cpu_seconds());
    let mut control = Control::new(t0);
    let r = search(
        task,
        &EngineSpec::for_config(&config),
        &mut evaluators,
        &mut control,
    );
    let (wall, cpu) = (t0.elapsed().as_secs_f64(), cpu_seconds() - c0);
    let cost = match r.outcome {
        SearchOutcome::Solved { cost, .. } => format!("cost {cost}"),
        other => format!("{other:?}"),
    };
    println!(
        "{config}: {cost}, initial h {:?}, expanded {}, evaluated {}, search {wall:.3}s wall / {cpu:.3}s cpu, {:.0} evaluated/s cpu",
        r.stats.initial_h,
        r.stats.expanded,
        r.stats.evaluated,
        r.stats.evaluated as f64 / cpu
    );
    Ok(())
}

/// CPU time of this thread, in seconds.
fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

mod anyhow_free {
    pub type Result<T> = std::result::Result<T, String>;
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        return Err("usage: heuristic_speed DOMAIN PROBLEM [STATES]".into());
    }
    let limit: usize = match args.get(3).filter(|a| !a.starts_with("search=")) {
        Some(s) => s
            .parse()
            .map_err(|e| format!("bad state count {s:?}: {e}"))?,
        None => 2000,
    };
    let read = |p: &str| std::fs::read_to_string(p).map_err(|e| format!("cannot read {p}: {e}"));
    let (dt, pt) = (read(&args[1])?, read(&args[2])?);
    let t0 = Instant::now();
    let (domain, problem) = planners::pddl::parse_task(planners::PddlText {
        domain: &dt,
        domain_file: &args[1],
        problem: &pt,
        problem_file: &args[2],
    })
    .map_err(|d| d.to_string())?;
    let task = planners::ground::ground(&domain, &problem).map_err(|e| e.to_string())?;
    println!("task: {} (grounded in {:?})", task.size(), t0.elapsed());

    if let Some(config) = args.get(3).and_then(|a| a.strip_prefix("search=")) {
        return run_search(&task, config);
    }
    let init = State::initial(&task);
    let mut seen: HashSet<State> = HashSet::from([init.clone()]);
    let mut queue = VecDeque::from([init.clone()]);
    let mut states = Vec::new();
    while let Some(s) = queue.pop_front() {
        if states.len() >= limit {
            break;
        }
        for op in task.operators() {
            if s.as_ref().contains_all(&op.pre) {
                let t = apply(op, s.as_ref());
                if seen.insert(t.clone()) {
                    queue.push_back(t);
                }
            }
        }
        states.push(s);
    }
    println!("states: {}", states.len());

    let only = args.get(4).map(String::as_str);
    for kind in HeuristicKind::ALL {
        if only.is_some_and(|n| n != kind.name()) {
            continue;
        }
        let mut h = match create(kind, &task) {
            Ok(h) => h,
            Err(e) => {
                println!("{:10} {e}", kind.name());
                continue;
            }
        };
        let want_preferred = kind == HeuristicKind::Ff;
        let h0 = h.evaluate(init.as_ref(), want_preferred);
        if limit == 0 {
            println!("{:10} init {:?}", kind.name(), h0);
            continue;
        }
        let start = cpu_seconds();
        let mut evals = 0u64;
        let mut checksum = 0u64;
        while cpu_seconds() - start < 0.5 {
            for s in &states {
                checksum = checksum.wrapping_add(
                    h.evaluate(s.as_ref(), want_preferred)
                        .finite()
                        .unwrap_or(1 << 40),
                );
                evals += 1;
            }
        }
        let secs = cpu_seconds() - start;
        println!(
            "{:10} init {:?}  {:>10.0} evals/s  ({evals} evals, checksum {checksum})",
            kind.name(),
            h0,
            evals as f64 / secs
        );
    }
    Ok(())
}
