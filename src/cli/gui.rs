//! `armplan gui`: open the workshop window (the default when no subcommand
//! is given), or render it without user input for screenshots, benchmarks
//! and tests.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;

use crate::gui::app::View;
use crate::gui::planning::Objective;
use crate::gui::{self, GuiOptions};

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// The scenario to open (default: the built-in five-blocks-two-arms)
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Render one frame to this PNG file and exit, without user input
    #[arg(long, value_name = "OUT.png")]
    pub screenshot: Option<PathBuf>,
    /// Before the screenshot or benchmark: `plan`, `plan,execute` (to the
    /// end), or `plan,step` (stop in the middle of the first step); with
    /// `compare` too, the comparison runs to its end after them
    #[arg(long, value_name = "STEPS", value_delimiter = ',')]
    pub after: Vec<String>,
    /// Draw N frames as fast as possible and print the frames per second
    #[arg(long, value_name = "N")]
    pub bench_frames: Option<u32>,
    /// Print every UI event and notice to stdout (for driving tests)
    #[arg(long)]
    pub test_events: bool,
    /// Search configuration, in Fast Downward syntax
    #[arg(long, value_name = "CONFIG")]
    pub search: Option<String>,
    /// Planning backend: native or fast-downward
    #[arg(long, value_name = "NAME")]
    pub backend: Option<String>,
    /// Window size, WIDTHxHEIGHT
    #[arg(long, value_name = "WxH", default_value = "1280x800")]
    pub size: Option<String>,
    /// Play a script of UI events (clicks, keys, drags, waits; see
    /// docs/video/README.md), then close the window
    #[arg(long, value_name = "FILE")]
    pub script: Option<PathBuf>,
    /// Film the window while the script plays: OUT.gif (built in), or
    /// OUT.webm / OUT.mp4 / OUT.mkv (needs ffmpeg on PATH)
    #[arg(long, value_name = "OUT", requires = "script")]
    pub record: Option<PathBuf>,
    /// Frames per second of the recording
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub record_fps: u32,
    /// Scale the recording down by this factor (1 to 8)
    #[arg(long, value_name = "K", default_value_t = 1)]
    pub record_scale: u32,
    /// Read commands from stdin: `state` (prints the app's state and
    /// whether the world's invariants hold), `screenshot PATH`, `quit`
    #[arg(long, hide = true)]
    pub control_stdin: bool,
    /// What the area under the workspace shows at the start: goal,
    /// schedule (the Gantt chart and the timeline) or compare
    #[arg(long, value_name = "VIEW")]
    pub view: Option<String>,
    /// What Plan minimises: cost (the default) or makespan
    #[arg(long, value_name = "OBJECTIVE")]
    pub objective: Option<String>,
    /// Planning time limit, in seconds (default 300); an anytime search
    /// (seq-sat-lama-2011, the default above 10 blocks) runs until it, or
    /// until Cancel, which keeps its best plan
    #[arg(long, value_name = "SECONDS")]
    pub time_limit: Option<f64>,
}

fn parse_size(s: &str) -> anyhow::Result<(u32, u32)> {
    let (w, h) = s
        .split_once('x')
        .with_context(|| format!("window size `{s}` is not WIDTHxHEIGHT"))?;
    let w: u32 = w
        .trim()
        .parse()
        .with_context(|| format!("bad width in `{s}`"))?;
    let h: u32 = h
        .trim()
        .parse()
        .with_context(|| format!("bad height in `{s}`"))?;
    anyhow::ensure!(
        (320..=8192).contains(&w) && (240..=8192).contains(&h),
        "window size `{s}` is out of range (320x240 to 8192x8192)"
    );
    Ok((w, h))
}

pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let opts = options(args)?;
    let scripted = opts.screenshot.clone();
    let execute = opts.after_execute;
    let report = gui::run(opts).context("cannot run the workshop window")?;
    if let Some(Err(e)) = &report.screenshot {
        anyhow::bail!("{e}");
    }
    if let Some(Ok(p)) = &report.screenshot {
        println!("screenshot: {}", p.display());
    }
    for e in &report.errors {
        eprintln!("armplan gui: {e}");
    }
    match &report.recording {
        Some(Ok(r)) => println!(
            "recorded {}: {} frames, {:.1} s, {}x{}",
            r.path.display(),
            r.frames,
            r.seconds,
            r.width,
            r.height
        ),
        Some(Err(e)) => anyhow::bail!("{e}"),
        None => {}
    }
    if let Some(e) = &report.script_error {
        anyhow::bail!("{e}");
    }
    if scripted.is_some() && execute && !report.goal_reached {
        eprintln!("armplan gui: the goal was not reached");
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

/// The window's options from the command line.
fn options(args: Args) -> anyhow::Result<GuiOptions> {
    let mut opts = GuiOptions::default();
    set_after(&mut opts, &args.after)?;
    if let Some(s) = &args.size {
        (opts.width, opts.height) = parse_size(s)?;
    }
    if let Some(v) = &args.view {
        opts.view = match v.trim() {
            "goal" => View::Goal,
            "schedule" => View::Schedule,
            "compare" => View::Compare,
            other => anyhow::bail!("unknown --view `{other}`; use goal, schedule or compare"),
        };
    }
    if let Some(o) = &args.objective {
        opts.objective = match o.trim() {
            "cost" => Objective::Cost,
            "makespan" => Objective::Makespan,
            other => anyhow::bail!("unknown --objective `{other}`; use cost or makespan"),
        };
    }
    if let Some(t) = args.time_limit {
        opts.time_limit = Some(
            std::time::Duration::try_from_secs_f64(t)
                .ok()
                .filter(|d| !d.is_zero())
                .context("--time-limit must be a positive number of seconds")?,
        );
    }
    opts.scenario = args.scenario;
    opts.screenshot = args.screenshot;
    opts.bench_frames = args.bench_frames;
    opts.test_events = args.test_events;
    opts.search = args.search;
    opts.backend = args.backend;
    if let Some(path) = &args.script {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read the script {}", path.display()))?;
        let lines =
            gui::script::parse(&text).map_err(|e| anyhow::anyhow!("{}:{e}", path.display()))?;
        anyhow::ensure!(
            opts.screenshot.is_none() && opts.bench_frames.is_none() && !opts.after_plan,
            "--script plays on its own: it does not combine with --screenshot, --bench-frames or --after"
        );
        opts.script = Some(lines);
    }
    opts.record = args.record;
    opts.record_fps = args.record_fps;
    opts.record_scale = args.record_scale;
    opts.control_stdin = args.control_stdin;
    Ok(opts)
}

/// The `--after` steps.
fn set_after(opts: &mut GuiOptions, steps: &[String]) -> anyhow::Result<()> {
    for step in steps {
        match step.trim() {
            "plan" => opts.after_plan = true,
            "execute" => {
                opts.after_plan = true;
                opts.after_execute = true;
            }
            "step" => {
                opts.after_plan = true;
                opts.after_step = true;
            }
            "compare" => opts.after_compare = true,
            other => {
                anyhow::bail!(
                    "unknown --after step `{other}`; use plan, plan,execute, plan,step or compare"
                )
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_and_are_bounded() {
        assert_eq!(parse_size("1280x800").unwrap(), (1280, 800));
        assert!(parse_size("1280").is_err());
        assert!(parse_size("10x10").is_err());
        assert!(parse_size("axb").is_err());
    }
}
