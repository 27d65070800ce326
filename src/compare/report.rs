//! Reports of a comparison: the Markdown table, CSV, a ratio summary, and
//! atomic file writes.
//!
//! The Markdown table is for people (units in the cells, `—` for "not
//! applicable"); the CSV is for tools (plain numbers in fixed units: seconds
//! and KiB, empty for "not applicable"). Both list the rows in the order
//! given.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Duration;

use anyhow::Context;

use super::Row;

const DASH: &str = "—";

/// `0.0123 s` style: three significant digits, at least millisecond
/// resolution.
pub fn seconds(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s >= 100.0 {
        format!("{s:.0} s")
    } else if s >= 10.0 {
        format!("{s:.1} s")
    } else if s >= 1.0 {
        format!("{s:.2} s")
    } else {
        format!("{s:.3} s")
    }
}

/// KiB as `12.3 MB` (MiB, written the way people read them).
pub fn memory(kb: u64) -> String {
    let mb = kb as f64 / 1024.0;
    if mb >= 100.0 {
        format!("{mb:.0} MB")
    } else {
        format!("{mb:.1} MB")
    }
}

/// `0.25×`, `12.3×`, and three decimals below 0.1 so that small ratios
/// stay distinguishable (`0.004×`).
pub fn ratio(x: f64) -> String {
    if x < 0.1 {
        format!("{x:.3}×")
    } else {
        format!("{x:.2}×")
    }
}

fn opt<T>(v: Option<T>, f: impl Fn(T) -> String) -> String {
    v.map(f).unwrap_or_else(|| DASH.to_string())
}

/// The Markdown table, header included; one line per row.
pub fn markdown(rows: &[Row], baseline: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| task | backend | configuration | solved | cost | cost lower bound | length | makespan | makespan lower bound | expanded | search time | total time | first / best plan at | peak memory | time vs {baseline} |"
    );
    s.push_str("|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for r in rows {
        let _ = writeln!(
            s,
            "| {} | {} | `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.task,
            r.backend,
            r.config,
            r.status,
            opt(r.cost, |c| c.to_string()),
            cost_bound_cell(r),
            opt(r.length, |l| l.to_string()),
            opt(r.makespan, |m| m.to_string()),
            opt(r.makespan_bound, |m| m.to_string()),
            opt(r.expanded, |e| e.to_string()),
            opt(r.search_time, seconds),
            seconds(r.total_time),
            plan_times_cell(r),
            opt(r.peak_memory_kb, memory),
            opt(r.ratio, ratio),
        );
    }
    s
}

/// `44 (optimal)` when the bound is the cost, `33 (h^LM-cut, gap 33%)`
/// otherwise, `—` without a plan or a bound.
fn cost_bound_cell(r: &Row) -> String {
    match (r.cost, r.cost_bound) {
        (Some(c), Some(b)) if b >= c => format!("{b} (optimal)"),
        (Some(c), Some(b)) => {
            let source = r.cost_bound_source.map_or("bound", |s| s.name());
            let gap = if b == 0 {
                "unbounded".to_string()
            } else {
                format!("{:.0}%", (c - b) as f64 / b as f64 * 100.0)
            };
            format!("{b} ({source}, gap {gap})")
        }
        _ => DASH.to_string(),
    }
}

/// `0.912 s / 4.21 s`, or a single time when the first plan is the best.
fn plan_times_cell(r: &Row) -> String {
    match (r.first_plan_at, r.best_plan_at) {
        (Some(f), Some(b)) if f == b => seconds(b),
        (Some(f), Some(b)) => format!("{} / {}", seconds(f), seconds(b)),
        _ => DASH.to_string(),
    }
}

/// The domain of a task, for the coverage table: the PDDL domain of a
/// PDDL task (`blocks/instance-5`), `scenarios` for a scenario file.
pub fn domain_of(task: &str) -> &str {
    task.split_once('/').map_or("scenarios", |(d, _)| d)
}

/// Coverage per domain, as Lab's absolute report shows it: per domain and
/// backend × configuration, how many of the domain's tasks were solved,
/// and the sum over the domains.
pub fn coverage_by_domain(rows: &[Row]) -> String {
    let mut columns: Vec<String> = Vec::new();
    let mut domains: Vec<(&str, Vec<&str>)> = Vec::new();
    for r in rows {
        let column = format!("{}: `{}`", r.backend, r.config);
        if !columns.contains(&column) {
            columns.push(column);
        }
        let domain = domain_of(&r.task);
        let i = match domains.iter().position(|(d, _)| *d == domain) {
            Some(i) => i,
            None => {
                domains.push((domain, Vec::new()));
                domains.len() - 1
            }
        };
        if !domains[i].1.contains(&r.task.as_str()) {
            domains[i].1.push(&r.task);
        }
    }
    let solved = |domain: &str, column: &str| {
        rows.iter()
            .filter(|r| {
                domain_of(&r.task) == domain
                    && format!("{}: `{}`", r.backend, r.config) == column
                    && r.status.is_solved()
            })
            .count()
    };
    let mut s = String::new();
    let _ = writeln!(s, "| coverage | tasks | {} |", columns.join(" | "));
    let _ = writeln!(s, "|---|---:|{}", "---:|".repeat(columns.len()));
    for (domain, tasks) in &domains {
        let cells: Vec<String> = columns
            .iter()
            .map(|c| solved(domain, c).to_string())
            .collect();
        let _ = writeln!(s, "| {domain} | {} | {} |", tasks.len(), cells.join(" | "));
    }
    let total: usize = domains.iter().map(|(_, t)| t.len()).sum();
    let sums: Vec<String> = columns
        .iter()
        .map(|c| {
            let n: usize = domains.iter().map(|(d, _)| solved(d, c)).sum();
            format!("**{n}**")
        })
        .collect();
    let _ = writeln!(s, "| **sum** | **{total}** | {} |", sums.join(" | "));
    s
}

/// The errors of the rows that have one, one line each, for after the table.
pub fn errors(rows: &[Row]) -> Vec<String> {
    rows.iter()
        .filter_map(|r| match &r.status {
            super::Status::Error(e) => {
                Some(format!("{} / {} / {}: {e}", r.task, r.backend, r.config))
            }
            _ => None,
        })
        .collect()
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The CSV form: one header line, then one line per row.
pub fn csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "task,backend,configuration,status,cost,cost_lower_bound,cost_lower_bound_source,length,makespan,makespan_lower_bound,expanded,search_time_s,total_time_s,first_plan_s,best_plan_s,peak_memory_kb,ratio,error\n",
    );
    let num = |v: Option<String>| v.unwrap_or_default();
    for r in rows {
        let error = match &r.status {
            super::Status::Error(e) => e.clone(),
            _ => String::new(),
        };
        let fields = [
            r.task.clone(),
            r.backend.clone(),
            r.config.clone(),
            r.status.to_string(),
            num(r.cost.map(|c| c.to_string())),
            num(r.cost_bound.map(|c| c.to_string())),
            num(r.cost_bound_source.map(|s| s.name().to_string())),
            num(r.length.map(|l| l.to_string())),
            num(r.makespan.map(|m| m.to_string())),
            num(r.makespan_bound.map(|m| m.to_string())),
            num(r.expanded.map(|e| e.to_string())),
            num(r.search_time.map(|t| format!("{:.6}", t.as_secs_f64()))),
            format!("{:.6}", r.total_time.as_secs_f64()),
            num(r.first_plan_at.map(|t| format!("{:.6}", t.as_secs_f64()))),
            num(r.best_plan_at.map(|t| format!("{:.6}", t.as_secs_f64()))),
            num(r.peak_memory_kb.map(|m| m.to_string())),
            num(r.ratio.map(|x| format!("{x:.4}"))),
            error,
        ];
        let line: Vec<String> = fields.iter().map(|f| csv_field(f)).collect();
        s.push_str(&line.join(","));
        s.push('\n');
    }
    s
}

/// Geometric mean of positive values; `None` for an empty list.
pub fn geometric_mean(values: &[f64]) -> Option<f64> {
    let logs: Vec<f64> = values
        .iter()
        .filter(|v| **v > 0.0)
        .map(|v| v.ln())
        .collect();
    if logs.is_empty() {
        return None;
    }
    Some((logs.iter().sum::<f64>() / logs.len() as f64).exp())
}

/// Per configuration, the geometric means over the tasks both backends
/// solved of `a / b` for total time, expansions, expansions per second of
/// search time, and peak memory; as a Markdown table.
pub fn ratio_summary(rows: &[Row], a: &str, b: &str) -> String {
    let mut configs: Vec<&str> = Vec::new();
    for r in rows {
        if !configs.contains(&r.config.as_str()) {
            configs.push(&r.config);
        }
    }
    let mut s = format!(
        "| configuration | tasks solved by both | total time {a}/{b} | expanded {a}/{b} | expanded per second {a}/{b} | peak memory {a}/{b} |\n|---|---:|---:|---:|---:|---:|\n"
    );
    for config in configs {
        let mut time = Vec::new();
        let mut expanded = Vec::new();
        let mut speed = Vec::new();
        let mut mem = Vec::new();
        let mut both = 0;
        for ra in rows
            .iter()
            .filter(|r| r.backend == a && r.config == config && r.status.is_solved())
        {
            let Some(rb) = rows.iter().find(|r| {
                r.backend == b && r.config == config && r.task == ra.task && r.status.is_solved()
            }) else {
                continue;
            };
            both += 1;
            time.push(ra.total_time.as_secs_f64() / rb.total_time.as_secs_f64());
            if let (Some(ea), Some(eb)) = (ra.expanded, rb.expanded) {
                if ea > 0 && eb > 0 {
                    expanded.push(ea as f64 / eb as f64);
                }
                if let (Some(ta), Some(tb)) = (ra.search_time, rb.search_time) {
                    // Searches too short to time (a few microseconds) say
                    // nothing about speed.
                    if ta.as_secs_f64() > 1e-3 && tb.as_secs_f64() > 1e-3 && ea > 0 && eb > 0 {
                        speed.push((ea as f64 / ta.as_secs_f64()) / (eb as f64 / tb.as_secs_f64()));
                    }
                }
            }
            if let (Some(ma), Some(mb)) = (ra.peak_memory_kb, rb.peak_memory_kb) {
                mem.push(ma as f64 / mb as f64);
            }
        }
        let g = |v: &[f64]| opt(geometric_mean(v), |x| format!("{x:.3}"));
        let _ = writeln!(
            s,
            "| `{config}` | {both} | {} | {} | {} | {} |",
            g(&time),
            g(&expanded),
            g(&speed),
            g(&mem)
        );
    }
    s
}

/// Writes `contents` to `path` atomically, with the mode the umask gives
/// (see [`workshop::pddl::export::write_atomically`]).
pub fn write_atomically(path: &Path, contents: &[u8]) -> anyhow::Result<()> {
    workshop::pddl::export::write_atomically(path, contents)
        .with_context(|| format!("cannot write {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::super::tests::row;
    use super::super::Status;
    use super::*;

    #[test]
    fn coverage_is_counted_per_domain_with_a_sum() {
        let rows = vec![
            row("blocks/p1", "native", Status::Solved, 10),
            row("blocks/p1", "fd", Status::Solved, 10),
            row(
                "blocks/p2",
                "native",
                Status::Limit(planners::Limit::Time),
                10,
            ),
            row("blocks/p2", "fd", Status::Solved, 10),
            row("hanoi", "native", Status::Solved, 10),
            row("hanoi", "fd", Status::Error("x".into()), 10),
        ];
        assert_eq!(
            coverage_by_domain(&rows),
            "| coverage | tasks | native: `astar(lmcut())` | fd: `astar(lmcut())` |\n\
             |---|---:|---:|---:|\n\
             | blocks | 2 | 1 | 2 |\n\
             | scenarios | 1 | 1 | 0 |\n\
             | **sum** | **3** | **2** | **2** |\n"
        );
    }

    #[test]
    fn markdown_has_one_line_per_row_and_dashes_for_missing_values() {
        let mut r = row("gripper/instance-1", "native", Status::Solved, 12);
        r.ratio = Some(0.25);
        r.makespan = Some(3);
        r.makespan_bound = Some(2);
        let mut anytime = row("gripper/instance-3", "native", Status::Solved, 12);
        anytime.cost = Some(12);
        anytime.cost_bound = Some(8);
        anytime.cost_bound_source = Some(planners::BoundSource::LmCut);
        anytime.first_plan_at = Some(Duration::from_millis(100));
        anytime.best_plan_at = Some(Duration::from_millis(2500));
        let mut unsolved = row("gripper/instance-2", "native", Status::NoPlan, 2000);
        unsolved.cost = None;
        unsolved.length = None;
        unsolved.peak_memory_kb = None;
        r.cost_bound = Some(2);
        r.first_plan_at = Some(Duration::from_millis(11));
        r.best_plan_at = r.first_plan_at;
        let table = markdown(&[r, anytime, unsolved], "fast-downward:astar(lmcut())");
        let lines: Vec<&str> = table.lines().collect();
        assert_eq!(lines.len(), 5);
        assert_eq!(
            lines[2],
            "| gripper/instance-1 | native | `astar(lmcut())` | yes | 2 | 2 (optimal) | 2 | 3 | 2 | 10 | 0.006 s | 0.012 s | 0.011 s | 2.0 MB | 0.25× |"
        );
        // (12 - 8) / 8 = 50%.
        assert_eq!(
            lines[3],
            "| gripper/instance-3 | native | `astar(lmcut())` | yes | 12 | 8 (h^LM-cut, gap 50%) | 2 | — | — | 10 | 0.006 s | 0.012 s | 0.100 s / 2.50 s | 2.0 MB | — |"
        );
        assert_eq!(
            lines[4],
            "| gripper/instance-2 | native | `astar(lmcut())` | no plan | — | — | — | — | — | 10 | 1.00 s | 2.00 s | — | — | — |"
        );
    }

    #[test]
    fn small_ratios_keep_three_decimals() {
        assert_eq!(ratio(0.0042), "0.004×");
        assert_eq!(ratio(0.25), "0.25×");
        assert_eq!(ratio(6.234), "6.23×");
    }

    #[test]
    fn csv_has_the_bound_and_the_plan_times_in_plain_units() {
        let mut r = row("t", "native", Status::Solved, 1000);
        r.cost_bound = Some(1);
        r.cost_bound_source = Some(planners::BoundSource::LandmarkCostPartitioning);
        r.first_plan_at = Some(Duration::from_millis(250));
        r.best_plan_at = Some(Duration::from_millis(750));
        let text = csv(&[r]);
        assert_eq!(
            text.lines().nth(1).unwrap(),
            "t,native,astar(lmcut()),yes,2,1,h^LM-opt,2,,,10,0.500000,1.000000,0.250000,0.750000,2048,,"
        );
    }

    #[test]
    fn csv_quotes_fields_with_commas() {
        let mut r = row("t", "native", Status::Error("bad, very bad".into()), 1000);
        r.config = "lazy_greedy([ff()], preferred=[ff()])".into();
        let text = csv(&[r]);
        assert_eq!(
            text.lines().nth(1).unwrap(),
            "t,native,\"lazy_greedy([ff()], preferred=[ff()])\",error,2,,,2,,,10,0.500000,1.000000,,,2048,,\"bad, very bad\""
        );
    }

    #[test]
    fn summary_takes_geometric_means_over_tasks_both_solved() {
        let mut rows = vec![
            row("a", "native", Status::Solved, 10),
            row("a", "fd", Status::Solved, 40),
            row("b", "native", Status::Solved, 40),
            row("b", "fd", Status::Solved, 40),
            row("c", "native", Status::Solved, 1),
            row("c", "fd", Status::NoPlan, 40),
        ];
        rows[0].expanded = Some(20);
        let table = ratio_summary(&rows, "native", "fd");
        // time: sqrt(0.25 * 1) = 0.5; expanded: sqrt(2 * 1) = 1.414.
        assert!(
            table.contains("| `astar(lmcut())` | 2 | 0.500 | 1.414 |"),
            "{table}"
        );
    }

    #[test]
    fn atomic_write_replaces_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.csv");
        write_atomically(&p, b"old").unwrap();
        write_atomically(&p, b"new").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"new");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
