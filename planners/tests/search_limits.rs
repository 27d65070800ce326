//! Limits and controls: a time limit yields `LimitReached { Time }`, the
//! cancel flag `Cancelled`, a memory limit `LimitReached { Memory }`, and
//! progress reports arrive while searching. The task is a 12-block tower
//! reversal that blind A* cannot finish in any reasonable time, so only the
//! limits can end these searches; each test also sets a generous time
//! limit so that a limit that fails to fire shows up as a wrong outcome,
//! not a hang.

mod search_support;

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use planners::{Limit, Limits, Outcome, Progress};
use search_support::{solve, BLOCKS};

/// A tower b1 (top) .. b12 (bottom) to be reversed.
fn reversal() -> String {
    let n = 12;
    let objects: Vec<String> = (1..=n).map(|i| format!("b{i}")).collect();
    let mut init = vec![
        "(handempty)".to_string(),
        "(clear b1)".into(),
        format!("(ontable b{n})"),
    ];
    let mut goal = vec![format!("(ontable b1)")];
    for i in 1..n {
        init.push(format!("(on b{i} b{})", i + 1));
        goal.push(format!("(on b{} b{i})", i + 1));
    }
    format!(
        "(define (problem reversal) (:domain blocks) (:objects {}) (:init {}) (:goal (and {})))",
        objects.join(" "),
        init.join(" "),
        goal.join(" ")
    )
}

/// A time limit that only fires if a test's own limit did not.
const BACKSTOP: Duration = Duration::from_secs(60);

#[test]
fn a_tiny_time_limit_is_reached() {
    for limit in [Duration::ZERO, Duration::from_millis(100)] {
        for c in ["astar(blind())", "lazy_greedy([blind()])"] {
            let limits = Limits {
                time: Some(limit),
                ..Limits::default()
            };
            let outcome = solve(BLOCKS, &reversal(), c, &limits);
            assert!(
                matches!(
                    outcome,
                    Outcome::LimitReached {
                        which: Limit::Time,
                        ..
                    }
                ),
                "{c} with {limit:?}: {outcome:?}"
            );
        }
    }
}

#[test]
fn a_set_cancel_flag_stops_before_any_work() {
    let limits = Limits {
        time: Some(BACKSTOP),
        cancel: Some(Arc::new(AtomicBool::new(true))),
        ..Limits::default()
    };
    let outcome = solve(BLOCKS, &reversal(), "astar(blind())", &limits);
    let Outcome::Cancelled { stats } = outcome else {
        panic!("{outcome:?}")
    };
    assert_eq!(stats.expanded, 0);
}

#[test]
fn cancelling_during_search_stops_it_promptly() {
    // The progress callback raises the flag the first time it is called;
    // the search must notice within one polling interval (at most 2^16
    // evaluations), however fast or slow the heuristic.
    for c in [
        "astar(blind())",
        "eager_greedy([ff()])",
        "lazy_greedy([blind()])",
    ] {
        let flag = Arc::new(AtomicBool::new(false));
        let at_cancel = Arc::new(AtomicU64::new(u64::MAX));
        let progress = {
            let (flag, at_cancel) = (flag.clone(), at_cancel.clone());
            Arc::new(move |p: &Progress| {
                if !flag.swap(true, Ordering::SeqCst) {
                    at_cancel.store(p.evaluated, Ordering::SeqCst);
                }
            })
        };
        let limits = Limits {
            time: Some(BACKSTOP),
            cancel: Some(flag.clone()),
            progress: Some(progress),
            ..Limits::default()
        };
        let outcome = solve(BLOCKS, &reversal(), c, &limits);
        let Outcome::Cancelled { stats } = &outcome else {
            panic!("{c}: {outcome:?}")
        };
        let at = at_cancel.load(Ordering::SeqCst);
        assert!(at != u64::MAX, "{c}: the callback was called");
        assert!(
            stats.evaluated <= at + (1 << 16) + 1,
            "{c}: {} evaluations after cancelling at {at}",
            stats.evaluated - at
        );
    }
}

#[test]
fn cancelling_from_another_thread() {
    let flag = Arc::new(AtomicBool::new(false));
    let limits = Limits {
        time: Some(BACKSTOP),
        cancel: Some(flag.clone()),
        ..Limits::default()
    };
    let canceller = {
        let flag = flag.clone();
        std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(200));
            flag.store(true, Ordering::SeqCst);
        })
    };
    let outcome = solve(BLOCKS, &reversal(), "astar(hmax())", &limits);
    canceller.join().unwrap();
    assert!(matches!(outcome, Outcome::Cancelled { .. }), "{outcome:?}");
}

#[test]
fn a_memory_limit_is_reached() {
    for c in ["astar(blind())", "lazy_greedy([blind()])"] {
        let limits = Limits {
            time: Some(BACKSTOP),
            memory_mb: Some(2),
            ..Limits::default()
        };
        let outcome = solve(BLOCKS, &reversal(), c, &limits);
        let Outcome::LimitReached {
            which: Limit::Memory,
            stats,
        } = &outcome
        else {
            panic!("{c}: {outcome:?}")
        };
        assert!(stats.expanded > 0, "{c}: the search ran before the limit");
    }
}

#[test]
fn progress_reports_grow_while_searching() {
    let seen: Arc<Mutex<Vec<Progress>>> = Arc::default();
    let progress = {
        let seen = seen.clone();
        Arc::new(move |p: &Progress| seen.lock().unwrap().push(p.clone()))
    };
    let limits = Limits {
        // Long enough for several reports (every 4096 expansions or 200 ms).
        time: Some(Duration::from_millis(1500)),
        progress: Some(progress),
        ..Limits::default()
    };
    let outcome = solve(BLOCKS, &reversal(), "astar(blind())", &limits);
    assert!(
        matches!(outcome, Outcome::LimitReached { .. }),
        "{outcome:?}"
    );
    let seen = seen.lock().unwrap();
    assert!(seen.len() >= 2, "{} reports", seen.len());
    for w in seen.windows(2) {
        assert!(w[0].expanded <= w[1].expanded && w[0].elapsed <= w[1].elapsed);
    }
    // A* reports its f-layer; the blind heuristic's f starts at 1.
    assert!(seen.iter().all(|p| p.bound.is_some_and(|f| f >= 1)));
    assert_eq!(
        seen.last().map(|p| p.expanded <= outcome.stats().expanded),
        Some(true)
    );
}
