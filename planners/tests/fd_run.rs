//! Runs the real Fast Downward on PDDL files through the adapter's process
//! layer: exit codes, statistics, the plan file, limits and cancellation,
//! and that no process outlives a call.

mod fd_support;
mod skip;

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use fd_support::{fast_downward, TinyTask, ONCE, STACK, SWITCHES};
use planners::config::{HeuristicKind, SearchConfig};
use planners::fast_downward::live_group_members;
use planners::fast_downward::{Ending, Run};
use planners::Limits;

fn write_task(dir: &std::path::Path, task: &TinyTask) -> (PathBuf, PathBuf) {
    let d = dir.join("domain.pddl");
    let p = dir.join("problem.pddl");
    std::fs::write(&d, task.domain).unwrap();
    std::fs::write(&p, task.problem).unwrap();
    (d, p)
}

fn run(
    fd: &planners::fast_downward::FastDownward,
    task: &TinyTask,
    config: &SearchConfig,
    limits: &Limits,
) -> (Run, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let (d, p) = write_task(dir.path(), task);
    let deadline = limits.time.map(|t| Instant::now() + t);
    let run = fd
        .run_files(dir.path(), &d, &p, config, limits, deadline)
        .unwrap();
    (run, dir)
}

#[test]
fn solves_a_tiny_task_and_reports_its_statistics() {
    let Some(fd) = fast_downward("solves_a_tiny_task_and_reports_its_statistics") else {
        return;
    };
    let (run, _dir) = run(
        &fd,
        &STACK,
        &SearchConfig::astar(HeuristicKind::LmCut),
        &Limits::default(),
    );
    assert_eq!(run.ending, Ending::Exited(0), "{}", run.stdout);
    assert_eq!(
        run.sas_plan.as_deref(),
        Some("(pick a)\n(stack a b)\n; cost = 2 (unit cost)\n")
    );
    let s = &run.log.stats;
    assert_eq!((s.plan_length, s.plan_cost), (Some(2), Some(2)));
    assert_eq!(s.initial_h, Some(2));
    assert!(run.log.has_summary);
    assert!(s.expanded >= 2 && s.generated >= s.expanded, "{s:?}");
    assert!(s.peak_memory_kb.is_some());
    // A Python interpreter alone is resident with more than 5 MiB.
    assert!(
        run.max_rss_kb.is_some_and(|kb| kb > 5 * 1024),
        "{:?}",
        run.max_rss_kb
    );
}

#[test]
fn a_complete_search_that_exhausts_the_space_exits_11() {
    let Some(fd) = fast_downward("a_complete_search_that_exhausts_the_space_exits_11") else {
        return;
    };
    let (run, _dir) = run(
        &fd,
        &ONCE,
        &SearchConfig::astar(HeuristicKind::Blind),
        &Limits::default(),
    );
    assert_eq!(run.ending, Ending::Exited(11), "{}", run.stdout);
    assert_eq!(run.sas_plan, None);
}

#[test]
fn the_time_limit_kills_every_process_of_the_run() {
    let Some(fd) = fast_downward("the_time_limit_kills_every_process_of_the_run") else {
        return;
    };
    let limits = Limits {
        time: Some(Duration::from_millis(1500)),
        ..Limits::default()
    };
    let (run, _dir) = run(
        &fd,
        &SWITCHES,
        &SearchConfig::astar(HeuristicKind::Blind),
        &limits,
    );
    // Either our wall-clock kill or Fast Downward's own CPU limit stops it.
    assert!(
        matches!(run.ending, Ending::TimedOut | Ending::Exited(23)),
        "{:?}",
        run.ending
    );
    assert_no_survivors(&run);
}

#[test]
fn cancelling_kills_every_process_of_the_run() {
    let Some(fd) = fast_downward("cancelling_kills_every_process_of_the_run") else {
        return;
    };
    let cancel = Arc::new(AtomicBool::new(false));
    let setter = {
        let cancel = cancel.clone();
        std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(800));
            cancel.store(true, Ordering::Relaxed);
        })
    };
    let limits = Limits {
        cancel: Some(cancel),
        ..Limits::default()
    };
    let (run, _dir) = run(
        &fd,
        &SWITCHES,
        &SearchConfig::astar(HeuristicKind::Blind),
        &limits,
    );
    setter.join().unwrap();
    assert_eq!(run.ending, Ending::Cancelled);
    assert_no_survivors(&run);
}

/// No process of the run (driver, translator or search) is left: all of
/// them ran in the process group led by the driver we spawned, and a
/// survivor would still be a live member of that group. Killed processes
/// take a moment to be reaped by init, hence the bounded wait.
fn assert_no_survivors(run: &Run) {
    for _ in 0..100 {
        if live_group_members(run.pgid).is_empty() {
            return;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    panic!(
        "processes left behind in group {}: {:?}",
        run.pgid,
        live_group_members(run.pgid)
    );
}

#[test]
fn a_configuration_fast_downward_refuses_carries_its_message() {
    let Some(fd) = fast_downward("a_configuration_fast_downward_refuses_carries_its_message")
    else {
        return;
    };
    // Writing the configuration by hand: our own parser would refuse it.
    let dir = tempfile::tempdir().unwrap();
    let (d, p) = write_task(dir.path(), &STACK);
    let mut config = SearchConfig::lazy_greedy_ff();
    // A greedy search without any heuristic: `eager_greedy([])`.
    config.engine = planners::config::Engine::EagerGreedy;
    config.heuristics.clear();
    config.preferred.clear();
    let run = fd
        .run_files(dir.path(), &d, &p, &config, &Limits::default(), None)
        .unwrap();
    assert!(
        matches!(run.ending, Ending::Exited(33) | Ending::Exited(36)),
        "{:?}: {}",
        run.ending,
        run.stdout
    );
    let err = planners::fast_downward::verdict(&run, &config, Default::default()).unwrap_err();
    assert!(
        err.to_string().starts_with("fast-downward: exit code 3"),
        "{err}"
    );
}
