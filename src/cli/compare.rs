//! `armplan compare`: compare backends and search configurations on
//! scenarios and PDDL tasks.
//!
//! Argument parsing and glue around [`crate::compare`]: it builds the
//! backends, runs the grid with a progress bar on stderr, prints the
//! Markdown table (and a ratio summary when two backends ran) on stdout,
//! and writes the optional CSV and plot files atomically.
//!
//! Exit codes: 0 when every cell ran (whatever it found), 1 when a cell
//! ended in an error (a backend failure or an invalid plan), 2 for bad
//! arguments or unreadable tasks.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::{bail, Context};
use indicatif::{ProgressBar, ProgressStyle};
use planners::Limits;

use crate::compare::{self, report, Backend, Status};

#[derive(clap::Args, Debug)]
#[command(
    after_help = "Tasks are scenario files (*.toml) and/or a PDDL domain file followed by its \
                  problem files, e.g.\n  armplan compare --search 'astar(lmcut())' domain.pddl \
                  p1.pddl p2.pddl scenarios/tower-of-hanoi.toml"
)]
pub struct Args {
    /// Backends to run, comma-separated: native, fast-downward, portfolio
    /// [default: native,fast-downward, without the fast-downward cells when
    /// it is not installed; a backend named here must be installed]
    #[arg(long, value_delimiter = ',', value_name = "BACKENDS")]
    pub backends: Option<Vec<String>>,
    /// A search configuration in Fast Downward's syntax; repeat for several
    #[arg(
        long = "search",
        value_name = "CONFIG",
        default_value = "astar(lmcut())"
    )]
    pub searches: Vec<String>,
    /// The BACKEND:CONFIG whose total time the ratio column divides by
    /// (default: the first backend with the first configuration)
    #[arg(long, value_name = "BACKEND:CONFIG")]
    pub baseline: Option<String>,
    /// Also write the table as CSV to this file
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the plots, as SVG and PNG: FILE-STEM-coverage (tasks solved
    /// against time limit) and, per pair of backends and per pair of
    /// configurations, the log-log scatter plots FILE-STEM-time-A-vs-B and
    /// FILE-STEM-expanded-A-vs-B
    #[arg(long, value_name = "FILE-STEM")]
    pub plot: Option<PathBuf>,
    /// Wall-clock limit per run, in seconds (suffixes s, m, h accepted, as
    /// in `armplan plan`)
    #[arg(long, value_name = "SECONDS", default_value = "60", value_parser = super::plan::parse_seconds)]
    pub time_limit: Duration,
    /// Memory limit per run, in MiB (suffixes K, M, G accepted, as in
    /// `armplan plan`)
    #[arg(long, value_name = "MB", value_parser = super::plan::parse_megabytes)]
    pub memory_limit: Option<u64>,
    /// Runs at a time; above 1, timings share the CPU and are not comparable
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub jobs: usize,
    /// Runs of each cell; the fastest (by total time) is reported, so that
    /// a moment of interference from other processes does not decide a
    /// ratio. Cells that do not solve their task run once
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub repeat: usize,
    /// Fast Downward's fast-downward.py (default: FAST_DOWNWARD, planners/.venv, PATH)
    #[arg(long, value_name = "PATH")]
    pub fd_path: Option<PathBuf>,
    /// Scenario files and/or a domain file followed by its problem files
    #[arg(required = true, value_name = "TASK")]
    pub tasks: Vec<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.time_limit.is_zero() {
        bail!("--time-limit must be a positive number of seconds");
    }
    let configs = args
        .searches
        .iter()
        .map(|s| workshop::planning::parse_config(s).map_err(|e| anyhow::anyhow!("--search: {e}")))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let backends = make_backends(args.backends.as_deref(), args.fd_path.as_deref())?;
    let (base_backend, base_config) = baseline(args.baseline.as_deref(), &backends, &configs)?;
    let tasks = compare::tasks::load(&args.tasks)?;

    let limits = Limits {
        time: Some(args.time_limit),
        memory_mb: args.memory_limit,
        ..Limits::default()
    };
    if args.repeat == 0 {
        bail!("--repeat must be at least 1");
    }
    let cells = tasks.len() * backends.len() * configs.len();
    let bar = ProgressBar::new(cells as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} {elapsed_precise} {wide_msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let done = |row: &compare::Row| {
        bar.set_message(format!(
            "{} {} {}: {}",
            row.task, row.backend, row.config, row.status
        ));
        bar.inc(1);
    };
    let grid = compare::Grid {
        tasks: &tasks,
        backends: &backends,
        configs: &configs,
    };
    let mut rows = compare::run_grid(
        grid,
        &limits,
        args.jobs.max(1),
        args.repeat,
        &compare::validate_plan,
        &done,
    );
    bar.finish_and_clear();
    compare::apply_baseline(&mut rows, &base_backend, &base_config);

    print_reports(&rows, &format!("{base_backend}:{base_config}"), &backends);
    write_outputs(&args, &rows, limits.time.unwrap_or_default())?;
    let any_error = rows.iter().any(|r| matches!(r.status, Status::Error(_)));
    Ok(if any_error {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

/// The baseline of `--baseline BACKEND:CONFIG`, or the first backend with
/// the first configuration, as (backend name, configuration label).
fn baseline(
    arg: Option<&str>,
    backends: &[Backend],
    configs: &[planners::SearchConfig],
) -> anyhow::Result<(String, String)> {
    let Some(b) = arg else {
        return Ok((backends[0].name.clone(), compare::config_label(&configs[0])));
    };
    let (backend, config) = b
        .split_once(':')
        .context("--baseline must be BACKEND:CONFIG, e.g. fast-downward:astar(lmcut())")?;
    let config = workshop::planning::parse_config(config)
        .map(|c| compare::config_label(&c))
        .map_err(|e| anyhow::anyhow!("--baseline: {e}"))?;
    if !backends.iter().any(|x| x.name == backend) {
        bail!("--baseline names backend `{backend}`, which is not in --backends");
    }
    if !configs.iter().any(|c| compare::config_label(c) == config) {
        bail!("--baseline names configuration `{config}`, which is not a --search");
    }
    Ok((backend.to_string(), config))
}

/// The Markdown table, the coverage by domain, the ratio summary of the
/// first two backends on stdout, and the errors on stderr.
fn print_reports(rows: &[compare::Row], baseline: &str, backends: &[Backend]) {
    print!("{}", report::markdown(rows, baseline));
    println!();
    print!("{}", report::coverage_by_domain(rows));
    let names: Vec<&str> = backends.iter().map(|b| b.name.as_str()).collect();
    if names.len() >= 2 {
        println!();
        print!("{}", report::ratio_summary(rows, names[0], names[1]));
    }
    for e in &report::errors(rows) {
        eprintln!("armplan compare: {e}");
    }
}

/// The CSV and plot files asked for.
fn write_outputs(args: &Args, rows: &[compare::Row], time_limit: Duration) -> anyhow::Result<()> {
    if let Some(path) = &args.csv {
        report::write_atomically(path, report::csv(rows).as_bytes())?;
    }
    if let Some(stem) = &args.plot {
        let written = compare::plot::write(rows, stem, time_limit)?;
        let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
        eprintln!("armplan compare: wrote {}", names.join(", "));
    }
    Ok(())
}

/// The backends of `--backends`, or the default set without the ones this
/// machine lacks (each skip is said on stderr). A backend named explicitly
/// must be available: its absence is an error with the install hint.
fn make_backends(
    names: Option<&[String]>,
    fd_path: Option<&std::path::Path>,
) -> anyhow::Result<Vec<Backend>> {
    let mut backends = Vec::new();
    match names {
        Some(names) => {
            for name in names {
                let backend = crate::backend::Backend::parse_or_error(name.trim())?;
                let planner = crate::backend::planner(backend, fd_path)
                    .map_err(|why| anyhow::anyhow!("--backends {}: {why}", backend.name()))?;
                backends.push(Backend {
                    name: backend.name().to_string(),
                    planner,
                });
            }
        }
        None => {
            for backend in DEFAULT_BACKENDS {
                match crate::backend::planner(backend, fd_path) {
                    Ok(planner) => backends.push(Backend {
                        name: backend.name().to_string(),
                        planner,
                    }),
                    Err(why) => eprintln!(
                        "armplan compare: skipping the {} cells: {why}",
                        backend.name()
                    ),
                }
            }
        }
    }
    if backends.is_empty() {
        bail!("--backends names no backend");
    }
    Ok(backends)
}

/// What `compare` runs without `--backends`.
const DEFAULT_BACKENDS: [crate::backend::Backend; 2] = [
    crate::backend::Backend::Native,
    crate::backend::Backend::FastDownward,
];
