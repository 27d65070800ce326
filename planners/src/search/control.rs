//! Limits, cancellation and progress reports during search.
//!
//! The engines call [`Control::poll`] after every heuristic evaluation and
//! [`Control::tick`] once per expansion. Reading the clock and the cancel
//! flag costs a few nanoseconds, but a blind search expands millions of
//! states per second while an LM-cut evaluation on a large task can take a
//! millisecond, so no fixed "every N calls" suits both: the interval
//! between two reads adapts (doubling while reads come less than a quarter
//! of a millisecond apart, halving when they are more than a millisecond
//! apart), so the limits and the cancel flag are seen within about a
//! millisecond whatever the heuristic costs. Memory is checked and the
//! progress callback called every [`REPORT_EVERY`] expansions or
//! [`REPORT_INTERVAL`], whichever comes first.
//!
//! Memory is the planner's own: the engines report the bytes their data
//! structures hold (state arena, registry table, per-state records, open
//! list) plus what was charged up front for the task. This is deterministic
//! and independent of whatever else runs in the process (the GUI, other
//! planner threads), which the process's resident set size is not. The
//! process's peak resident set size is reported separately for the
//! statistics ([`peak_memory_kb`]).

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::planner::{Limit, Progress};

/// Expansions between two memory checks and progress reports (at most).
pub(super) const REPORT_EVERY: u64 = 4096;
/// Time between two memory checks and progress reports (at most).
pub(super) const REPORT_INTERVAL: Duration = Duration::from_millis(200);
/// Largest number of polls between two reads of the clock.
const MAX_INTERVAL: u64 = 1 << 16;

/// Why a search stopped before it finished.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// A time or memory limit.
    Limit(Limit),
    /// The cancel flag.
    Cancelled,
}

/// The limits and callbacks of one search.
pub struct Control<'a> {
    /// When the call started; elapsed times and progress count from here.
    pub start: Instant,
    /// When the time limit runs out.
    pub deadline: Option<Instant>,
    /// Bytes the search may hold in total (see the module documentation).
    pub memory_limit: Option<u64>,
    /// Bytes charged before search starts (the task, the heuristics).
    pub base_memory: u64,
    /// Set from another thread to stop the search.
    pub cancel: Option<&'a AtomicBool>,
    /// Called with progress snapshots.
    pub progress: Option<&'a (dyn Fn(&Progress) + Send + Sync)>,
    polls: u64,
    next_read: u64,
    interval: u64,
    last_read: Instant,
    expansions: u64,
    last_report: Instant,
    report_due: bool,
}

impl<'a> Control<'a> {
    /// No limits, no callbacks; `start` is when the call started.
    pub fn new(start: Instant) -> Control<'a> {
        let now = Instant::now();
        Control {
            start,
            deadline: None,
            memory_limit: None,
            base_memory: 0,
            cancel: None,
            progress: None,
            polls: 0,
            next_read: 0,
            interval: 1,
            last_read: now,
            expansions: 0,
            last_report: now,
            report_due: false,
        }
    }

    /// Checks the clock and the cancel flag now.
    pub fn check_now(&self) -> Option<Stop> {
        if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Some(Stop::Cancelled);
        }
        if self.deadline.is_some_and(|d| Instant::now() >= d) {
            return Some(Stop::Limit(Limit::Time));
        }
        None
    }

    /// Called after every unit of work (a heuristic evaluation); reads the
    /// clock and the cancel flag when the adaptive interval has passed.
    #[inline]
    pub fn poll(&mut self) -> Option<Stop> {
        self.polls += 1;
        if self.polls < self.next_read {
            return None;
        }
        self.read()
    }

    #[cold]
    fn read(&mut self) -> Option<Stop> {
        let now = Instant::now();
        let since = now - self.last_read;
        if since < Duration::from_micros(250) {
            self.interval = (self.interval * 2).min(MAX_INTERVAL);
        } else if since > Duration::from_millis(1) {
            self.interval = (self.interval / 2).max(1);
        }
        self.last_read = now;
        self.next_read = self.polls + self.interval;
        if now - self.last_report >= REPORT_INTERVAL {
            self.report_due = true;
        }
        if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Some(Stop::Cancelled);
        }
        if self.deadline.is_some_and(|d| now >= d) {
            return Some(Stop::Limit(Limit::Time));
        }
        None
    }

    /// Called once per expansion. `memory` is called, when a memory check
    /// is due, for the bytes the search's data structures hold; `snapshot`
    /// for the progress report.
    #[inline]
    pub fn tick(
        &mut self,
        memory: impl FnOnce() -> u64,
        snapshot: impl FnOnce() -> Progress,
    ) -> Option<Stop> {
        self.expansions += 1;
        if let Some(stop) = self.poll() {
            return Some(stop);
        }
        if self.report_due || self.expansions.is_multiple_of(REPORT_EVERY) {
            self.report_due = false;
            self.last_report = Instant::now();
            if let Some(limit) = self.memory_limit {
                if self.base_memory.saturating_add(memory()) > limit {
                    return Some(Stop::Limit(Limit::Memory));
                }
            }
            self.report(snapshot);
        }
        None
    }

    /// Calls the progress callback (also used on a new best f or h).
    pub fn report(&self, snapshot: impl FnOnce() -> Progress) {
        if let Some(p) = self.progress {
            let mut s = snapshot();
            s.elapsed = self.elapsed();
            p(&s);
        }
    }

    /// Time since [`Control::start`].
    pub fn elapsed(&self) -> Duration {
        self.start.elapsed()
    }
}

/// The process's peak resident set size in KiB (`VmHWM` of
/// `/proc/self/status`), where the platform provides it.
pub(crate) fn peak_memory_kb() -> Option<u64> {
    proc_status_kb("VmHWM:")
}

/// The process's current resident set size in KiB (`VmRSS`).
#[cfg(test)]
pub(super) fn current_memory_kb() -> Option<u64> {
    proc_status_kb("VmRSS:")
}

fn proc_status_kb(field: &str) -> Option<u64> {
    let text = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = text.lines().find(|l| l.starts_with(field))?;
    line[field.len()..]
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cancel_flag_is_seen_within_the_adaptive_interval() {
        let flag = AtomicBool::new(false);
        let mut c = Control::new(Instant::now());
        c.cancel = Some(&flag);
        // Fast polls stretch the interval, but never beyond MAX_INTERVAL.
        for _ in 0..100_000 {
            assert_eq!(c.poll(), None);
        }
        assert!(c.interval <= MAX_INTERVAL);
        flag.store(true, Ordering::Relaxed);
        let stopped = (0..=MAX_INTERVAL).find_map(|_| c.poll());
        assert_eq!(stopped, Some(Stop::Cancelled));
    }

    #[test]
    fn a_set_flag_stops_the_first_poll() {
        let flag = AtomicBool::new(true);
        let mut c = Control::new(Instant::now());
        c.cancel = Some(&flag);
        assert_eq!(c.tick(|| 0, Progress::default), Some(Stop::Cancelled));
    }

    #[test]
    fn memory_limit_counts_base_and_search_memory() {
        let mut c = Control::new(Instant::now());
        c.memory_limit = Some(1000);
        c.base_memory = 600;
        let stopped = (0..REPORT_EVERY).find_map(|_| c.tick(|| 500, Progress::default));
        assert_eq!(stopped, Some(Stop::Limit(Limit::Memory)));
        let mut c = Control::new(Instant::now());
        c.memory_limit = Some(1000);
        let stopped = (0..REPORT_EVERY).find_map(|_| c.tick(|| 500, Progress::default));
        assert_eq!(stopped, None);
    }

    #[test]
    fn progress_is_reported_every_few_thousand_expansions() {
        let count = std::sync::atomic::AtomicU64::new(0);
        let callback = |p: &Progress| {
            assert_eq!(p.expanded, 7);
            count.fetch_add(1, Ordering::Relaxed);
        };
        let mut c = Control::new(Instant::now());
        c.progress = Some(&callback);
        let snapshot = || Progress {
            expanded: 7,
            ..Progress::default()
        };
        for _ in 0..3 * REPORT_EVERY {
            assert_eq!(c.tick(|| 0, snapshot), None);
        }
        assert!(count.load(Ordering::Relaxed) >= 3);
    }

    #[test]
    fn past_deadline_is_a_time_limit() {
        let mut c = Control::new(Instant::now());
        c.deadline = Some(Instant::now());
        assert_eq!(c.check_now(), Some(Stop::Limit(Limit::Time)));
    }

    #[cfg(target_os = "linux")]
    #[test]
    fn reads_peak_memory_on_linux() {
        // Current first: the peak read afterwards includes it.
        let now = current_memory_kb().expect("VmRSS on linux");
        let peak = peak_memory_kb().expect("VmHWM on linux");
        assert!(peak >= now && now > 0, "peak {peak} KiB, now {now} KiB");
    }
}
