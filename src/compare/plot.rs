//! The comparison plots, as planning papers and Fast Downward's Lab draw
//! them:
//!
//! - **scatter plots**, one per pair of backends (each point a task under
//!   one configuration, the marker saying which) and one per pair of
//!   configurations (the marker saying which backend), of total time and
//!   of expanded states, on log-log axes with the same range on both, so
//!   that the diagonal is `y = x` at 45°: points below it are tasks where
//!   the y-axis side did better. A task solved by one side only sits on
//!   that side's opposite border (the "unsolved" line), as in Lab; a task
//!   neither solved is not drawn;
//! - a **coverage (cactus) plot**: for each backend × configuration, how
//!   many tasks it solves within a time limit, for every limit up to the
//!   run's.
//!
//! Each is drawn with plotters twice from the same code, into an SVG string
//! and into an RGB buffer encoded as PNG. The bitmap backend needs a font:
//! DejaVu Sans is embedded (crate `dejavu`) and registered with plotters
//! once, so the PNG is readable on a machine without system fonts.
//!
//! Only solved rows give values: a time limit is not a time.

use std::path::{Path, PathBuf};
use std::sync::Once;
use std::time::Duration;

use anyhow::Context;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::report::write_atomically;
use super::Row;

const FONT: &str = "sans-serif";
/// The side of a scatter plot's square chart (axes and labels included).
const CHART: u32 = 620;
/// The width of the legend beside a chart.
const LEGEND_WIDTH: u32 = 340;
/// The height of the title strip above a chart.
const TITLE: u32 = 36;
const LEGEND_LINE: i32 = 24;

/// Colours of the categories, in order; they repeat after the last.
const COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// The diagonal's colour; no other element uses it.
pub const DIAGONAL: RGBColor = RGBColor(90, 90, 90);
/// The colour of the "unsolved" border lines.
const BORDER: RGBColor = RGBColor(200, 60, 60);

/// What a scatter plot compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    TotalTime,
    Expanded,
}

impl Quantity {
    /// The axis label after the side's name, with the unit.
    fn axis(self) -> &'static str {
        match self {
            Quantity::TotalTime => "total time (s)",
            Quantity::Expanded => "expanded states",
        }
    }

    fn file_part(self) -> &'static str {
        match self {
            Quantity::TotalTime => "time",
            Quantity::Expanded => "expanded",
        }
    }

    /// Values below this are drawn at it: zero expansions, or times too
    /// short to show on a log axis.
    fn floor(self) -> f64 {
        match self {
            Quantity::TotalTime => 1e-3,
            Quantity::Expanded => 1.0,
        }
    }

    fn of(self, row: &Row) -> Option<f64> {
        if !row.status.is_solved() {
            return None;
        }
        match self {
            Quantity::TotalTime => Some(row.total_time.as_secs_f64()),
            Quantity::Expanded => row.expanded.map(|e| e as f64),
        }
    }
}

/// One per-task scatter plot of `x` against `y`.
#[derive(Clone, Debug, PartialEq)]
pub struct Scatter {
    pub quantity: Quantity,
    /// The two sides' names (backends or configurations).
    pub x: String,
    pub y: String,
    /// One marker per category (the configuration when backends are
    /// compared, the backend when configurations are).
    pub categories: Vec<Category>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Category {
    pub name: String,
    /// Per task that at least one side solved: its value on each side.
    pub points: Vec<(Option<f64>, Option<f64>)>,
}

/// First-appearance order of a key over the rows.
fn distinct(rows: &[Row], key: impl Fn(&Row) -> &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for r in rows {
        if !out.iter().any(|o| o == key(r)) {
            out.push(key(r).to_string());
        }
    }
    out
}

/// The scatter plots of a run: every pair of backends, then every pair of
/// configurations, each for total time and for expanded states.
pub fn scatters(rows: &[Row]) -> Vec<Scatter> {
    let backends = distinct(rows, |r| &r.backend);
    let configs = distinct(rows, |r| &r.config);
    let tasks = distinct(rows, |r| &r.task);
    let find = |task: &str, backend: &str, config: &str| {
        rows.iter()
            .find(|r| r.task == task && r.backend == backend && r.config == config)
    };
    let mut out = Vec::new();
    for quantity in [Quantity::TotalTime, Quantity::Expanded] {
        let value = |task: &str, backend: &str, config: &str| {
            find(task, backend, config).and_then(|r| quantity.of(r))
        };
        let points = |side: &dyn Fn(&str, bool) -> Option<f64>| {
            tasks
                .iter()
                .map(|t| (side(t, false), side(t, true)))
                .filter(|(x, y)| x.is_some() || y.is_some())
                .collect::<Vec<_>>()
        };
        for (i, a) in backends.iter().enumerate() {
            for b in &backends[i + 1..] {
                let categories = configs
                    .iter()
                    .map(|c| Category {
                        name: c.clone(),
                        points: points(&|t, second| value(t, if second { b } else { a }, c)),
                    })
                    .collect();
                out.push(Scatter {
                    quantity,
                    x: a.clone(),
                    y: b.clone(),
                    categories,
                });
            }
        }
        for (i, a) in configs.iter().enumerate() {
            for b in &configs[i + 1..] {
                let categories = backends
                    .iter()
                    .map(|be| Category {
                        name: be.clone(),
                        points: points(&|t, second| value(t, be, if second { b } else { a })),
                    })
                    .collect();
                out.push(Scatter {
                    quantity,
                    x: a.clone(),
                    y: b.clone(),
                    categories,
                });
            }
        }
    }
    out
}

/// One curve of the coverage plot: the sorted total times of the tasks a
/// backend × configuration solved.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub label: String,
    pub solved_times: Vec<f64>,
}

/// The coverage plot's curves, and how many tasks there are.
pub fn coverage(rows: &[Row]) -> (Vec<Curve>, usize) {
    let tasks = distinct(rows, |r| &r.task).len();
    let mut curves: Vec<Curve> = Vec::new();
    for r in rows {
        let label = format!("{}: {}", r.backend, r.config);
        let i = match curves.iter().position(|c| c.label == label) {
            Some(i) => i,
            None => {
                curves.push(Curve {
                    label,
                    solved_times: Vec::new(),
                });
                curves.len() - 1
            }
        };
        if let Some(t) = Quantity::TotalTime.of(r) {
            curves[i].solved_times.push(t);
        }
    }
    for c in &mut curves {
        c.solved_times.sort_by(f64::total_cmp);
    }
    (curves, tasks)
}

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded font is a valid TrueType file; should it ever fail to
        // load, text is skipped rather than the plot refused.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// A file-name-safe form of a backend or configuration name:
/// `astar(lmcut())` becomes `astar-lmcut`.
pub fn slug(name: &str) -> String {
    let mut s = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('-') {
            s.push('-');
        }
    }
    s.trim_matches('-').to_string()
}

/// `STEM-SUFFIX.EXT`, beside `stem`.
fn beside(stem: &Path, suffix: &str, ext: &str) -> PathBuf {
    let name = stem
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "compare".into());
    stem.with_file_name(format!("{name}-{suffix}.{ext}"))
}

/// Writes the coverage plot `STEM-coverage.{svg,png}` and the scatter plots
/// `STEM-{time,expanded}-A-vs-B.{svg,png}`, each atomically, and returns
/// the paths written. `time_limit` is the right end of the coverage plot.
pub fn write(rows: &[Row], stem: &Path, time_limit: Duration) -> anyhow::Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    let mut save = |suffix: &str, (svg, png): (String, Vec<u8>)| -> anyhow::Result<()> {
        for (ext, bytes) in [("svg", svg.as_bytes()), ("png", &png[..])] {
            let path = beside(stem, suffix, ext);
            write_atomically(&path, bytes)?;
            written.push(path);
        }
        Ok(())
    };
    let (curves, tasks) = coverage(rows);
    let figure = Coverage {
        curves,
        tasks,
        time_limit,
    };
    save("coverage", render(&figure)?)?;
    for s in scatters(rows) {
        let suffix = format!(
            "{}-{}-vs-{}",
            s.quantity.file_part(),
            slug(&s.x),
            slug(&s.y)
        );
        save(&suffix, render(&s)?)?;
    }
    Ok(written)
}

const SCATTER_SIZE: (u32, u32) = (CHART + LEGEND_WIDTH, CHART + TITLE);
/// The coverage plot's chart, above its legend.
const COVERAGE_CHART: (u32, u32) = (900, 480);

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// A figure drawn on any plotters backend.
pub trait Figure {
    fn size(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

impl Figure for Scatter {
    fn size(&self) -> (u32, u32) {
        SCATTER_SIZE
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        draw_scatter(root, self)
    }
}

/// The coverage plot of a run.
pub struct Coverage {
    pub curves: Vec<Curve>,
    pub tasks: usize,
    pub time_limit: Duration,
}

impl Figure for Coverage {
    fn size(&self) -> (u32, u32) {
        let legend = LEGEND_LINE as u32 * self.curves.len() as u32 + 24;
        (COVERAGE_CHART.0, TITLE + COVERAGE_CHART.1 + legend)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        draw_coverage(root, &self.curves, self.tasks, self.time_limit)
    }
}

/// Renders `figure` as SVG text and PNG bytes.
pub fn render(figure: &impl Figure) -> anyhow::Result<(String, Vec<u8>)> {
    let (w, h) = figure.size();
    register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        figure.draw(&root).context("cannot draw the svg plot")?;
        root.present().context("cannot draw the svg plot")?;
    }
    let mut rgb = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        figure.draw(&root).context("cannot draw the png plot")?;
        root.present().context("cannot draw the png plot")?;
    }
    let mut png = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut png, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder
            .write_header()
            .context("cannot encode the png plot")?;
        writer
            .write_image_data(&rgb)
            .context("cannot encode the png plot")?;
    }
    Ok((svg, png))
}

/// The powers of ten around `values` (after `floor`): the lower end at or
/// below the smallest, the border strictly above the largest, where the
/// tasks solved by one side only are drawn.
fn log_range(values: impl Iterator<Item = f64>, floor: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for v in values {
        lo = lo.min(v.max(floor));
        hi = hi.max(v.max(floor));
    }
    if !lo.is_finite() {
        return (floor, floor * 10.0);
    }
    // A decade below a smallest value that sits near one, so that its
    // points are not drawn on the axis.
    let lo = 10f64.powf((lo / 1.5).log10().floor());
    let hi = 10f64.powf(hi.log10().floor() + 1.0);
    (lo, hi)
}

/// Where a log axis that should start at the power of ten `lo` starts: a
/// hair below it. plotters labels the powers of ten from
/// `10^ceil(log10(start))`, and `log10` of a power of ten computed in
/// floating point can land just above the integer (`log10(0.001)` gives
/// -2.9999999999999996), which would leave the lowest decade unlabelled.
fn axis_start(lo: f64) -> f64 {
    lo * (1.0 - 1e-9)
}

/// Axis numbers: `0.001`, `20`, `1e6`.
fn format_number(v: f64) -> String {
    if v >= 1e5 {
        format!("{v:.0e}")
    } else if v >= 1.0 {
        format!("{v:.0}")
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The marker of category `k`: its colour and one of four shapes.
fn marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    k: usize,
    at: (i32, i32),
) -> DrawResult<DB> {
    let style = COLOURS[k % COLOURS.len()].stroke_width(2);
    match k % 4 {
        0 => area.draw(&Circle::new(at, 4, style)),
        1 => area.draw(&TriangleMarker::new(at, 5, style)),
        2 => area.draw(&Cross::new(at, 4, style)),
        _ => area.draw(&Rectangle::new(
            [(at.0 - 4, at.1 - 4), (at.0 + 4, at.1 + 4)],
            style,
        )),
    }
}

fn title<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, text: &str) -> DrawResult<DB> {
    area.draw_text(
        text,
        &(FONT, 18)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Center)),
        (16, TITLE as i32 / 2),
    )
}

/// Legend entries from `top` down, with markers (scatter plots) or line
/// samples (coverage).
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[String],
    line_markers: bool,
) -> DrawResult<DB> {
    let top = if line_markers { 12 } else { 60 };
    for (k, entry) in entries.iter().enumerate() {
        let y = top + k as i32 * LEGEND_LINE;
        let colour = COLOURS[k % COLOURS.len()];
        if line_markers {
            area.draw(&PathElement::new(
                vec![(8, y), (36, y)],
                colour.stroke_width(3),
            ))?;
        } else {
            marker(area, k, (22, y))?;
        }
        area.draw_text(
            entry,
            &(FONT, 14)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Left, VPos::Center)),
            (44, y),
        )?;
    }
    Ok(())
}

fn draw_scatter<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &Scatter) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(TITLE);
    let what = match s.quantity {
        Quantity::TotalTime => "Total time",
        Quantity::Expanded => "Expanded states",
    };
    title(&top, &format!("{what}: {} vs {}", s.x, s.y))?;
    let (chart_area, legend_area) = body.split_horizontally(CHART);
    let floor = s.quantity.floor();
    let values = s
        .categories
        .iter()
        .flat_map(|c| c.points.iter())
        .flat_map(|&(x, y)| [x, y])
        .flatten();
    let (lo, border) = log_range(values, floor);
    // The border is one decade above the largest value; the axes end a
    // little beyond it so that its points are not cut in half.
    let hi = border * 1.5;
    // Equal label areas on both axes keep the plotting area square.
    let mut chart = ChartBuilder::on(&chart_area)
        .margin(16)
        .x_label_area_size(64)
        .y_label_area_size(64)
        .build_cartesian_2d(
            (axis_start(lo)..hi).log_scale(),
            (axis_start(lo)..hi).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc(format!("{}: {}", s.x, s.quantity.axis()))
        .y_desc(format!("{}: {}", s.y, s.quantity.axis()))
        .axis_desc_style((FONT, 15))
        .label_style((FONT, 13))
        .x_label_formatter(&|v| format_number(*v))
        .y_label_formatter(&|v| format_number(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    chart.draw_series(LineSeries::new(
        vec![(lo, lo), (hi, hi)],
        DIAGONAL.stroke_width(1),
    ))?;
    for line in [
        vec![(border, lo), (border, hi)],
        vec![(lo, border), (hi, border)],
    ] {
        chart.draw_series(LineSeries::new(line, BORDER.stroke_width(1)))?;
    }
    chart.draw_series(std::iter::once(Text::new(
        "unsolved",
        (border * 1.05, lo * 1.3),
        (FONT, 12).into_font().color(&BORDER),
    )))?;
    let plot = chart.plotting_area().strip_coord_spec();
    for (k, c) in s.categories.iter().enumerate() {
        for &(x, y) in &c.points {
            let at = chart.backend_coord(&(
                x.map_or(border, |v| v.max(floor)),
                y.map_or(border, |v| v.max(floor)),
            ));
            let base = plot.get_base_pixel();
            marker(&plot, k, (at.0 - base.0, at.1 - base.1))?;
        }
    }
    draw_scatter_legend(&legend_area, s)
}

/// The scatter plot's legend: a marker per category with its task count,
/// and how to read the diagonal and the border of unsolved tasks.
fn draw_scatter_legend<DB: DrawingBackend>(
    legend_area: &DrawingArea<DB, Shift>,
    s: &Scatter,
) -> DrawResult<DB> {
    let entries: Vec<String> = s
        .categories
        .iter()
        .map(|c| format!("{} ({} tasks)", c.name, c.points.len()))
        .collect();
    legend(legend_area, &entries, false)?;
    legend_area.draw_text(
        "below the diagonal: the y axis side is better;",
        &(FONT, 12).into_font().color(&BLACK),
        (8, 60 + entries.len() as i32 * LEGEND_LINE + 8),
    )?;
    legend_area.draw_text(
        "on the red line: solved by one side only",
        &(FONT, 12).into_font().color(&BLACK),
        (8, 60 + entries.len() as i32 * LEGEND_LINE + 26),
    )?;
    Ok(())
}

fn draw_coverage<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curves: &[Curve],
    tasks: usize,
    time_limit: Duration,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(TITLE);
    title(
        &top,
        &format!("Coverage: tasks solved (of {tasks}) within a time limit"),
    )?;
    let (chart_area, legend_area) = body.split_vertically(COVERAGE_CHART.1);
    let floor = Quantity::TotalTime.floor();
    let limit = time_limit.as_secs_f64().max(floor * 10.0);
    let (lo, _) = log_range(
        curves.iter().flat_map(|c| c.solved_times.iter().copied()),
        floor,
    );
    let hi = limit.max(lo * 10.0);
    let mut chart = ChartBuilder::on(&chart_area)
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(64)
        .build_cartesian_2d(
            (axis_start(lo)..hi).log_scale(),
            0.0..(tasks.max(1) as f64 * 1.05),
        )?;
    chart
        .configure_mesh()
        .x_desc("time limit (s)")
        .y_desc("tasks solved")
        .axis_desc_style((FONT, 15))
        .label_style((FONT, 13))
        .x_label_formatter(&|v| format_number(*v))
        // Whole tasks only.
        .y_label_formatter(&|v| {
            if v.fract() == 0.0 {
                format!("{v:.0}")
            } else {
                String::new()
            }
        })
        .y_labels((tasks + 1).clamp(2, 11))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    for (k, c) in curves.iter().enumerate() {
        // A step up at each solved task's time, flat to the limit.
        let mut points = vec![(lo, 0.0)];
        for (i, &t) in c.solved_times.iter().enumerate() {
            let t = t.clamp(lo, hi);
            points.push((t, i as f64));
            points.push((t, i as f64 + 1.0));
        }
        points.push((hi, c.solved_times.len() as f64));
        let colour = COLOURS[k % COLOURS.len()];
        chart.draw_series(LineSeries::new(points, colour.stroke_width(2)))?;
    }
    let entries: Vec<String> = curves
        .iter()
        .map(|c| format!("{} ({})", c.label, c.solved_times.len()))
        .collect();
    legend(&legend_area, &entries, true)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::tests::row;
    use super::super::Status;
    use super::*;

    fn with_config(mut r: Row, config: &str) -> Row {
        r.config = config.into();
        r
    }

    #[test]
    fn a_pair_of_backends_gives_one_point_per_task_solved_by_either() {
        let rows = vec![
            row("a", "native", Status::Solved, 10),
            row("a", "fd", Status::Solved, 200),
            row("b", "native", Status::Limit(planners::Limit::Time), 1000),
            row("b", "fd", Status::Solved, 300),
            row("c", "native", Status::Unsolvable, 1),
            row("c", "fd", Status::Unsolvable, 1),
        ];
        let s = scatters(&rows);
        // Time and expansions, one backend pair, no configuration pair.
        assert_eq!(s.len(), 2);
        assert_eq!((s[0].x.as_str(), s[0].y.as_str()), ("native", "fd"));
        assert_eq!(s[0].quantity, Quantity::TotalTime);
        assert_eq!(
            s[0].categories[0].points,
            [(Some(0.01), Some(0.2)), (None, Some(0.3))]
        );
        assert_eq!(
            s[1].categories[0].points,
            [(Some(10.0), Some(10.0)), (None, Some(10.0))]
        );
    }

    #[test]
    fn configurations_are_compared_per_backend() {
        let rows = vec![
            row("a", "native", Status::Solved, 10),
            with_config(row("a", "native", Status::Solved, 20), "astar(blind())"),
        ];
        let s = scatters(&rows);
        assert_eq!(s.len(), 2);
        assert_eq!(
            (s[0].x.as_str(), s[0].y.as_str()),
            ("astar(lmcut())", "astar(blind())")
        );
        assert_eq!(s[0].categories[0].name, "native");
        assert_eq!(s[0].categories[0].points, [(Some(0.01), Some(0.02))]);
    }

    #[test]
    fn coverage_curves_are_sorted_solved_times() {
        let rows = vec![
            row("a", "native", Status::Solved, 30),
            row("b", "native", Status::Solved, 10),
            row("c", "native", Status::Limit(planners::Limit::Time), 1000),
        ];
        let (curves, tasks) = coverage(&rows);
        assert_eq!(tasks, 3);
        assert_eq!(curves[0].label, "native: astar(lmcut())");
        assert_eq!(curves[0].solved_times, [0.01, 0.03]);
    }

    #[test]
    fn ranges_are_decades_with_the_border_above_the_largest_value() {
        assert_eq!(log_range([0.02, 0.5].into_iter(), 1e-3), (0.01, 1.0));
        assert_eq!(log_range([1.0, 10.0].into_iter(), 1e-3), (0.1, 100.0));
        assert_eq!(log_range([0.0].into_iter(), 1.0), (0.1, 10.0));
        assert_eq!(log_range(std::iter::empty(), 1.0), (1.0, 10.0));
    }

    /// The `points` of every `<polyline>` drawn in `colour` (`#RRGGBB`).
    fn polylines(svg: &str, colour: &str) -> Vec<Vec<(f64, f64)>> {
        svg.split("<polyline")
            .skip(1)
            .filter(|e| e.contains(&format!("stroke=\"{colour}\"")))
            .map(|e| {
                let points = e
                    .split("points=\"")
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap();
                points
                    .split_whitespace()
                    .map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect()
            })
            .collect()
    }

    /// The centres of every `<circle>`.
    fn circles(svg: &str) -> Vec<(f64, f64)> {
        let attr = |e: &str, name: &str| -> f64 {
            e.split(&format!(" {name}=\""))
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap()
        };
        svg.split("<circle")
            .skip(1)
            .map(|e| (attr(e, "cx"), attr(e, "cy")))
            .collect()
    }

    /// The content of every `<text>`, trimmed.
    fn texts(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .filter_map(|e| {
                let body = &e[e.find('>')? + 1..];
                Some(body[..body.find("</text>")?].trim().to_string())
            })
            .collect()
    }

    fn hex(c: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
    }

    /// The time axes start at 0.001 s here (the fastest run took 0.01 s):
    /// that lowest decade has its label, once.
    #[test]
    fn the_lowest_tick_of_a_log_axis_is_labelled() {
        let rows = vec![
            row("a", "native", Status::Solved, 10),
            row("a", "fd", Status::Solved, 200),
        ];
        let time = scatters(&rows).remove(0);
        let (svg, _) = render(&time).unwrap();
        let texts = texts(&svg);
        let lowest = texts.iter().filter(|t| *t == "0.001").count();
        assert_eq!(lowest, 2, "one on each axis: {texts:?}");
        for decade in [1000.0, 0.001, 1e-6] {
            let start = axis_start(decade);
            assert!(start < decade && start > decade * 0.999);
        }
    }

    /// Three tasks: both solve `a`, only fd solves `b`, only native `c`.
    #[test]
    fn a_scatter_plot_has_labelled_axes_the_diagonal_and_a_point_per_task() {
        let rows = vec![
            row("a", "native", Status::Solved, 10),
            row("a", "fd", Status::Solved, 200),
            row("b", "native", Status::Limit(planners::Limit::Time), 1000),
            row("b", "fd", Status::Solved, 300),
            row("c", "native", Status::Solved, 20),
            row("c", "fd", Status::Limit(planners::Limit::Time), 1000),
            row("d", "native", Status::Unsolvable, 5),
            row("d", "fd", Status::Unsolvable, 5),
        ];
        let time = scatters(&rows).remove(0);
        assert_eq!(time.quantity, Quantity::TotalTime);
        let (svg, png) = render(&time).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let texts = texts(&svg);
        for label in [
            "native: total time (s)",
            "fd: total time (s)",
            "astar(lmcut()) (3 tasks)",
            "Total time: native vs fd",
        ] {
            assert!(
                texts.iter().any(|t| t == label),
                "{label} missing from {texts:?}"
            );
        }

        // The diagonal: one line from the bottom-left corner to the
        // top-right one, at 45 degrees (the same range on both axes).
        let diagonal = polylines(&svg, &hex(DIAGONAL));
        assert_eq!(diagonal.len(), 1);
        let [(x0, y0), (x1, y1)] = diagonal[0][..] else {
            panic!("{:?}", diagonal[0])
        };
        assert!(x1 > x0 && y1 < y0, "up and to the right");
        assert!(
            ((x1 - x0) - (y0 - y1)).abs() <= 1.0,
            "45 degrees: {:?}",
            diagonal[0]
        );

        // Three points (d, solved by neither, is not drawn) and the legend's
        // marker: all circles, this being the first category.
        let circles = circles(&svg);
        assert_eq!(circles.len(), 3 + 1, "{circles:?}");
        // The unsolved border lines: x = border (vertical), y = border.
        let borders = polylines(&svg, &hex(BORDER));
        assert_eq!(borders.len(), 2);
        let border_x = borders[0][0].0;
        let border_y = borders[1][0].1;
        let on_x_border = circles
            .iter()
            .filter(|c| (c.0 - border_x).abs() <= 1.0)
            .count();
        let on_y_border = circles
            .iter()
            .filter(|c| (c.1 - border_y).abs() <= 1.0)
            .count();
        assert_eq!(
            (on_x_border, on_y_border),
            (1, 1),
            "b and c sit on the borders"
        );
    }

    #[test]
    fn the_coverage_plot_has_one_curve_per_configuration() {
        let rows = vec![
            row("a", "native", Status::Solved, 10),
            row("a", "fd", Status::Solved, 200),
            row("b", "native", Status::Solved, 30),
            row("b", "fd", Status::Limit(planners::Limit::Time), 1000),
        ];
        let (curves, tasks) = coverage(&rows);
        let figure = Coverage {
            curves,
            tasks,
            time_limit: Duration::from_secs(1),
        };
        let (svg, _) = render(&figure).unwrap();
        let texts = texts(&svg);
        for label in [
            "time limit (s)",
            "tasks solved",
            "native: astar(lmcut()) (2)",
        ] {
            assert!(
                texts.iter().any(|t| t == label),
                "{label} missing from {texts:?}"
            );
        }
        // The legend's line samples have two points; the curves more.
        let curve = |colour| -> Vec<Vec<(f64, f64)>> {
            polylines(&svg, &hex(colour))
                .into_iter()
                .filter(|p| p.len() > 2)
                .collect()
        };
        let (native, fd) = (curve(COLOURS[0]), curve(COLOURS[1]));
        assert_eq!((native.len(), fd.len()), (1, 1));
        // A start, two points per solved task, the end at the limit.
        assert_eq!(native[0].len(), 1 + 2 * 2 + 1);
        assert_eq!(fd[0].len(), 1 + 2 + 1);
    }

    #[test]
    fn names_become_file_names() {
        assert_eq!(slug("astar(lmcut())"), "astar-lmcut");
        assert_eq!(
            slug("lazy_greedy([ff()], preferred=[ff()])"),
            "lazy-greedy-ff-preferred-ff"
        );
        assert_eq!(slug("fast-downward"), "fast-downward");
    }

    #[test]
    fn axis_numbers() {
        assert_eq!(format_number(0.001), "0.001");
        assert_eq!(format_number(20.0), "20");
        assert_eq!(format_number(1e6), "1e6");
    }
}
