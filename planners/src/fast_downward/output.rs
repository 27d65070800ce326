//! Reading Fast Downward's log: statistics, progress lines, error messages.
//!
//! Fast Downward prints everything to stdout, one fact a line; the search
//! component prefixes each line with `[t=0.0051s, 10544 KB] `. The parser
//! strips that prefix and matches the lines it knows, ignoring the rest, so a
//! newer release that adds lines still parses. What it reads:
//!
//! - the translator's task size (`Translator facts: N`, `Translator
//!   operators: N`) and peak memory;
//! - the search summary (`Expanded N state(s).`, `Evaluated`, `Generated`,
//!   `Reopened`, `Dead ends`, `Search time`, `Total time`, `Plan length`,
//!   `Plan cost`, `Peak memory`), which Fast Downward prints only when the
//!   search ends by itself;
//! - progress lines (`f = 15, 599478 evaluated, 315539 expanded` or
//!   `g=2, 3 evaluated, 2 expanded`), the only counts available when the run
//!   is killed by a time limit;
//! - the first `Initial heuristic value for H: N`.
//!
//! Peak memory is the larger of the translator's and the search's, since the
//! two run one after the other and the larger one is what the machine needs.

use std::time::Duration;

use crate::planner::{Progress, Stats};
use crate::task::Cost;

/// Everything the adapter reads from one Fast Downward log.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FdLog {
    /// Counters and times of the search summary, or of the last progress
    /// line when the summary is missing.
    pub stats: Stats,
    /// Whether the search summary was printed (the search ended by itself).
    pub has_summary: bool,
    /// The search component's own total time (`Total time:`), which covers
    /// reading the translator's output and search.
    pub search_component_time: Option<Duration>,
    /// The translator's peak memory in KiB, when it printed it.
    pub translator_peak_kb: Option<u64>,
    /// The search component's peak memory in KiB, when it printed it.
    pub search_peak_kb: Option<u64>,
    /// The last progress line seen, as a [`Progress`].
    pub last_progress: Option<Progress>,
}

/// Parses a whole log.
pub(super) fn parse_log(stdout: &str) -> FdLog {
    let mut log = FdLog::default();
    for line in stdout.lines() {
        parse_line(&mut log, line);
    }
    log.finish();
    log
}

impl FdLog {
    /// Fills in what a summary would have said from the last progress line,
    /// and combines the two peak-memory figures.
    fn finish(&mut self) {
        if !self.has_summary {
            if let Some(p) = &self.last_progress {
                self.stats.expanded = p.expanded;
                self.stats.evaluated = p.evaluated;
            }
        }
        self.stats.peak_memory_kb = match (self.translator_peak_kb, self.search_peak_kb) {
            (Some(a), Some(b)) => Some(a.max(b)),
            (a, b) => a.or(b),
        };
    }
}

/// Removes the `[t=..., N KB] ` prefix of the search component's lines.
fn strip_prefix(line: &str) -> &str {
    let line = line.trim();
    if line.starts_with("[t=") {
        if let Some(end) = line.find("] ") {
            return line[end + 2..].trim();
        }
    }
    line
}

/// Parses one line into `log`; unknown lines are ignored.
pub(super) fn parse_line(log: &mut FdLog, raw: &str) {
    let line = strip_prefix(raw);
    let stats = &mut log.stats;
    if let Some(rest) = line.strip_prefix("Translator facts: ") {
        stats.facts = rest.trim().parse().ok();
    } else if let Some(rest) = line.strip_prefix("Translator operators: ") {
        stats.operators = rest.trim().parse().ok();
    } else if let Some(rest) = line.strip_prefix("Translator peak memory: ") {
        log.translator_peak_kb = parse_kb(rest);
    } else if let Some(rest) = line.strip_prefix("Peak memory: ") {
        log.search_peak_kb = parse_kb(rest);
    } else if let Some(n) = counted(line, "Expanded ") {
        stats.expanded = n;
        log.has_summary = true;
    } else if let Some(n) = counted(line, "Evaluated ") {
        stats.evaluated = n;
    } else if let Some(n) = counted(line, "Generated ") {
        stats.generated = n;
    } else if let Some(n) = counted(line, "Reopened ") {
        stats.reopened = n;
    } else if let Some(n) = counted(line, "Dead ends: ") {
        stats.dead_ends = n;
    } else if let Some(rest) = line.strip_prefix("Search time: ") {
        if let Some(d) = parse_seconds(rest) {
            stats.search_time = d;
        }
    } else if let Some(rest) = line.strip_prefix("Total time: ") {
        log.search_component_time = parse_seconds(rest);
    } else if let Some(rest) = line.strip_prefix("Plan length: ") {
        stats.plan_length = rest.split_whitespace().next().and_then(|n| n.parse().ok());
    } else if let Some(rest) = line.strip_prefix("Plan cost: ") {
        stats.plan_cost = rest.trim().parse::<Cost>().ok();
    } else if let Some(rest) = line.strip_prefix("Initial heuristic value for ") {
        if stats.initial_h.is_none() {
            // `lmcut: 9`; a dead-end initial state prints `infinity`,
            // which stays `None`.
            stats.initial_h = rest.rsplit(": ").next().and_then(|v| v.trim().parse().ok());
        }
    } else if let Some(rest) = line.strip_prefix("Landmark graph contains ") {
        // `130 landmarks, of which 0 are disjunctive and 0 are
        // conjunctive.` or `1785 orderings.`
        let words: Vec<&str> = rest.split_whitespace().collect();
        let lm = stats.landmarks.get_or_insert_with(Default::default);
        match words.as_slice() {
            [n, "landmarks,", "of", "which", d, ..] => {
                lm.landmarks = n.parse().unwrap_or(0);
                lm.disjunctive = d.parse().unwrap_or(0);
            }
            [n, "orderings."] => lm.orderings = n.parse().unwrap_or(0),
            _ => {}
        }
    } else if let Some(p) = parse_progress(line) {
        log.last_progress = Some(p);
    }
}

/// `Expanded 101 state(s).` → 101, for the summary lines only (not
/// `Expanded until last jump: ...`).
fn counted(line: &str, prefix: &str) -> Option<u64> {
    let rest = line.strip_prefix(prefix)?;
    let (number, tail) = rest.split_once(' ')?;
    if !tail.starts_with("state(s)") {
        return None;
    }
    number.parse().ok()
}

/// `10544 KB` → 10544.
fn parse_kb(s: &str) -> Option<u64> {
    s.trim().strip_suffix("KB")?.trim().parse().ok()
}

/// `0.002340s` → 2.34 ms.
fn parse_seconds(s: &str) -> Option<Duration> {
    let v: f64 = s.trim().strip_suffix('s')?.parse().ok()?;
    (v.is_finite() && v >= 0.0).then(|| Duration::from_secs_f64(v))
}

/// A progress line: `f = 15, 599478 evaluated, 315539 expanded` (A*) or
/// `g=2, 3 evaluated, 2 expanded` (greedy searches). The bound is the
/// f-value for A*; for greedy searches no bound is reported.
pub(super) fn parse_progress(line: &str) -> Option<Progress> {
    let line = strip_prefix(line);
    let (head, counts) = line.split_once(", ")?;
    let head = head.replace(' ', "");
    let bound = if let Some(f) = head.strip_prefix("f=") {
        Some(f.parse::<Cost>().ok()?)
    } else if let Some(g) = head.strip_prefix("g=") {
        g.parse::<Cost>().ok()?;
        None
    } else {
        return None;
    };
    let (evaluated, expanded) = counts.split_once(", ")?;
    let evaluated = evaluated.strip_suffix(" evaluated")?.parse().ok()?;
    let expanded = expanded.trim().strip_suffix(" expanded")?.parse().ok()?;
    Some(Progress {
        expanded,
        evaluated,
        generated: 0,
        bound,
        elapsed: Duration::ZERO,
        plan: None,
    })
}

/// The last lines of Fast Downward's output that say what went wrong,
/// without the driver's own bookkeeping lines (`INFO ...`, `... exit code:
/// N`, `Driver aborting ...`), joined with `; `. At most `max_lines` lines.
pub(super) fn error_message(stdout: &str, stderr: &str, max_lines: usize) -> String {
    let useful = |l: &&str| {
        let l = l.trim();
        !l.is_empty()
            && !l.starts_with("INFO ")
            && !l.starts_with("Driver aborting")
            && !l.starts_with("Remove intermediate file")
            && !l.contains(" exit code: ")
            && !l.starts_with("Peak memory:")
    };
    let mut lines: Vec<&str> = stdout.lines().filter(useful).collect();
    lines.extend(stderr.lines().filter(useful));
    let start = lines.len().saturating_sub(max_lines);
    lines[start..]
        .iter()
        .map(|l| strip_prefix(l))
        .collect::<Vec<_>>()
        .join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Abridged from a real run of `astar(lmcut())` on gripper instance 1.
    const SOLVED: &str = "\
INFO     Running translator.
Translator facts: 24
Translator operators: 34
Translator peak memory: 27620 KB
translate exit code: 0
[t=0.002829s, 10412 KB] Initial heuristic value for lmcut: 9
[t=0.003483s, 10412 KB] f = 10, 42 evaluated, 21 expanded
[t=0.005013s, 10544 KB] Solution found!
[t=0.005045s, 10544 KB] Plan length: 11 step(s).
[t=0.005045s, 10544 KB] Plan cost: 11
[t=0.005045s, 10544 KB] Expanded 101 state(s).
[t=0.005045s, 10544 KB] Reopened 0 state(s).
[t=0.005045s, 10544 KB] Evaluated 151 state(s).
[t=0.005045s, 10544 KB] Evaluations: 151
[t=0.005045s, 10544 KB] Generated 344 state(s).
[t=0.005045s, 10544 KB] Dead ends: 0 state(s).
[t=0.005045s, 10544 KB] Expanded until last jump: 92 state(s).
[t=0.005045s, 10544 KB] Search time: 0.002340s
[t=0.005045s, 10544 KB] Total time: 0.005045s
Solution found.
Peak memory: 10544 KB
";

    #[test]
    fn summary_of_a_solved_run() {
        let log = parse_log(SOLVED);
        assert!(log.has_summary);
        let s = &log.stats;
        assert_eq!(
            (
                s.expanded,
                s.evaluated,
                s.generated,
                s.reopened,
                s.dead_ends
            ),
            (101, 151, 344, 0, 0)
        );
        assert_eq!((s.facts, s.operators), (Some(24), Some(34)));
        assert_eq!((s.plan_length, s.plan_cost), (Some(11), Some(11)));
        assert_eq!(s.initial_h, Some(9));
        assert_eq!(s.search_time, Duration::from_micros(2340));
        assert_eq!(log.search_component_time, Some(Duration::from_micros(5045)));
        // The translator's 27620 KB is larger than the search's 10544 KB.
        assert_eq!(s.peak_memory_kb, Some(27620));
    }

    #[test]
    fn killed_run_keeps_the_last_progress_counts() {
        let log = parse_log(
            "[t=0.7s, 23924 KB] f = 14, 315539 evaluated, 158981 expanded\n\
             [t=1.4s, 36400 KB] f = 15, 599478 evaluated, 315539 expanded\n\
             Peak memory: 43556 KB\n\
             caught signal 24 -- exiting\n",
        );
        assert!(!log.has_summary);
        assert_eq!((log.stats.expanded, log.stats.evaluated), (315539, 599478));
        assert_eq!(log.stats.peak_memory_kb, Some(43556));
        assert_eq!(log.last_progress.unwrap().bound, Some(15));
    }

    #[test]
    fn progress_lines() {
        let p = parse_progress("[t=0.004917s, 10544 KB] g=2, 3 evaluated, 2 expanded").unwrap();
        assert_eq!((p.expanded, p.evaluated, p.bound), (2, 3, None));
        let p = parse_progress("f = 9, 1 evaluated, 0 expanded").unwrap();
        assert_eq!((p.expanded, p.evaluated, p.bound), (0, 1, Some(9)));
        assert_eq!(parse_progress("Plan cost: 11"), None);
        assert_eq!(parse_progress("f = x, 1 evaluated, 0 expanded"), None);
    }

    #[test]
    fn first_initial_h_wins_and_infinity_is_none() {
        let log =
            parse_log("Initial heuristic value for ff: 13\nInitial heuristic value for ff: 14\n");
        assert_eq!(log.stats.initial_h, Some(13));
        let log = parse_log("Initial heuristic value for lmcut: infinity\n");
        assert_eq!(log.stats.initial_h, None);
    }

    #[test]
    fn error_message_skips_driver_bookkeeping() {
        let stdout = "INFO     Running translator.\nParsing...\n\
                      Expected logical operator or predicate name\nGot: done3\n\
                      translate exit code: 31\n\nDriver aborting after translate\n\
                      INFO     Planner time: 0.16s\n";
        assert_eq!(
            error_message(stdout, "", 2),
            "Expected logical operator or predicate name; Got: done3"
        );
        assert_eq!(
            error_message("", "No feature defined for FunctionCallNode 'foo'.\n", 5),
            "No feature defined for FunctionCallNode 'foo'."
        );
    }
}
