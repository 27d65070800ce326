//! The comparison plot: total time and expansions per task, one series per
//! backend and configuration, both on logarithmic axes.
//!
//! Drawn with plotters twice from the same code, once into an SVG string
//! and once into an RGB buffer that is encoded as PNG. The bitmap backend
//! needs a font to draw text; DejaVu Sans is embedded (crate `dejavu`) and
//! registered with plotters once, so the PNG is readable on a machine
//! without any system fonts.
//!
//! Only solved rows are plotted: a time limit is not a time, and a missing
//! point says "not solved" more honestly than a point at the limit.

use std::path::Path;
use std::sync::Once;

use anyhow::{anyhow, Context};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;

use super::report::write_atomically;
use super::Row;

const WIDTH: u32 = 1400;
const HEIGHT: u32 = 640;
const FONT: &str = "sans-serif";

/// Colours of the series, in order; they repeat after the last.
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

/// What is plotted, extracted from the rows.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotData {
    /// Task names, in first-appearance order: the x axis.
    pub tasks: Vec<String>,
    /// One series per `backend: configuration`.
    pub series: Vec<Series>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub label: String,
    /// Per task: total seconds, when solved.
    pub time: Vec<Option<f64>>,
    /// Per task: expanded states, when solved.
    pub expanded: Vec<Option<f64>>,
}

impl PlotData {
    pub fn from_rows(rows: &[Row]) -> PlotData {
        let mut tasks: Vec<String> = Vec::new();
        let mut labels: Vec<String> = Vec::new();
        for r in rows {
            if !tasks.contains(&r.task) {
                tasks.push(r.task.clone());
            }
            let label = format!("{}: {}", r.backend, r.config);
            if !labels.contains(&label) {
                labels.push(label);
            }
        }
        let series = labels
            .into_iter()
            .map(|label| {
                let mut s = Series {
                    label,
                    time: vec![None; tasks.len()],
                    expanded: vec![None; tasks.len()],
                };
                for r in rows.iter().filter(|r| {
                    r.status.is_solved() && format!("{}: {}", r.backend, r.config) == s.label
                }) {
                    // The task is in `tasks` by construction.
                    let i = tasks.iter().position(|t| *t == r.task).unwrap_or(0);
                    s.time[i] = Some(r.total_time.as_secs_f64());
                    s.expanded[i] = r.expanded.map(|e| e as f64);
                }
                s
            })
            .collect();
        PlotData { tasks, series }
    }
}

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded font is a valid TrueType file; should it ever fail to
        // load, text is skipped rather than the plot refused.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// Writes `STEM.svg` and `STEM.png`, each atomically.
pub fn write(rows: &[Row], stem: &Path) -> anyhow::Result<()> {
    let data = PlotData::from_rows(rows);
    let (svg, png) = render(&data)?;
    write_atomically(&stem.with_extension("svg"), svg.as_bytes())?;
    write_atomically(&stem.with_extension("png"), &png)?;
    Ok(())
}

/// Renders the plot as SVG text and PNG bytes.
pub fn render(data: &PlotData) -> anyhow::Result<(String, Vec<u8>)> {
    register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height(data))).into_drawing_area();
        draw(&root, data).map_err(|e| anyhow!("cannot draw the svg plot: {e}"))?;
        root.present()
            .map_err(|e| anyhow!("cannot draw the svg plot: {e}"))?;
    }
    let h = height(data);
    let mut rgb = vec![0u8; (WIDTH * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (WIDTH, h)).into_drawing_area();
        draw(&root, data).map_err(|e| anyhow!("cannot draw the png plot: {e}"))?;
        root.present()
            .map_err(|e| anyhow!("cannot draw the png plot: {e}"))?;
    }
    let mut png = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut png, WIDTH, h);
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

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Height of one legend line.
const LEGEND_LINE: u32 = 22;

/// The image height: the two panels, and a legend below them in two columns.
fn height(data: &PlotData) -> u32 {
    HEIGHT + LEGEND_LINE * (data.series.len() as u32).div_ceil(2) + 16
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, data: &PlotData) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (charts, legend) = root.split_vertically(HEIGHT);
    // The legend sits under the panels, where it cannot hide any point.
    for (k, series) in data.series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let x = 90 + (k as i32 % 2) * (WIDTH as i32 / 2);
        let y = 8 + (k as i32 / 2) * LEGEND_LINE as i32 + LEGEND_LINE as i32 / 2;
        legend.draw(&PathElement::new(
            vec![(x, y), (x + 28, y)],
            colour.stroke_width(3),
        ))?;
        legend.draw(&Circle::new((x + 14, y), 4, colour.filled()))?;
        legend.draw_text(
            &series.label,
            &(FONT, 15)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Left, VPos::Center)),
            (x + 38, y),
        )?;
    }
    let panels = charts.split_evenly((1, 2));
    let time: Vec<Vec<Option<f64>>> = data.series.iter().map(|s| s.time.clone()).collect();
    let expanded: Vec<Vec<Option<f64>>> = data.series.iter().map(|s| s.expanded.clone()).collect();
    panel(&panels[0], data, &time, "total time (s, log scale)", 1e-4)?;
    panel(
        &panels[1],
        data,
        &expanded,
        "expanded states (log scale)",
        1.0,
    )?;
    Ok(())
}

/// One log-scale panel; values below `floor` (zero expansions, unmeasurably
/// short times) are drawn at `floor`.
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &PlotData,
    values: &[Vec<Option<f64>>],
    title: &str,
    floor: f64,
) -> DrawResult<DB> {
    let present: Vec<f64> = values
        .iter()
        .flatten()
        .flatten()
        .map(|v| v.max(floor))
        .collect();
    let lo = present.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = present.iter().cloned().fold(0.0, f64::max);
    let (lo, hi) = if present.is_empty() {
        (floor, floor * 10.0)
    } else {
        (lo / 2.0, (hi * 2.0).max(lo * 10.0))
    };
    let n = data.tasks.len().max(1) as i32;
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 20))
        .margin(12)
        .x_label_area_size(150)
        .y_label_area_size(70)
        .build_cartesian_2d((0..n).into_segmented(), (lo..hi).log_scale())?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(data.tasks.len().max(1))
        .x_label_formatter(&|_| String::new())
        .y_label_style((FONT, 13))
        .y_label_formatter(&|y| format_number(*y))
        .draw()?;
    // Task names, drawn by hand: rotated, their ends just under the axis,
    // reading upwards, so that long names never cross into the plot.
    let base = area.get_base_pixel();
    for (i, name) in data.tasks.iter().enumerate() {
        let (x, y) = chart.backend_coord(&(SegmentValue::CenterOf(i as i32), lo));
        area.draw_text(
            name,
            &(FONT, 13)
                .into_font()
                .transform(FontTransform::Rotate270)
                .color(&BLACK)
                .pos(Pos::new(HPos::Right, VPos::Center)),
            (x - base.0, y - base.1 + 8),
        )?;
    }
    for (k, ys) in values.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let points: Vec<(SegmentValue<i32>, f64)> = ys
            .iter()
            .enumerate()
            .filter_map(|(i, y)| y.map(|y| (SegmentValue::CenterOf(i as i32), y.max(floor))))
            .collect();
        chart.draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))?;
        chart.draw_series(
            points
                .into_iter()
                .map(|p| Circle::new(p, 4, colour.filled())),
        )?;
    }
    Ok(())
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

#[cfg(test)]
mod tests {
    use super::super::tests::row;
    use super::super::Status;
    use super::*;

    #[test]
    fn only_solved_rows_become_points() {
        let rows = vec![
            row("a", "native", Status::Solved, 10),
            row("a", "fd", Status::Solved, 200),
            row("b", "native", Status::Limit(planners::Limit::Time), 1000),
            row("b", "fd", Status::Solved, 300),
        ];
        let data = PlotData::from_rows(&rows);
        assert_eq!(data.tasks, ["a", "b"]);
        assert_eq!(data.series.len(), 2);
        assert_eq!(data.series[0].label, "native: astar(lmcut())");
        assert_eq!(data.series[0].time, vec![Some(0.01), None]);
        assert_eq!(data.series[1].expanded, vec![Some(10.0), Some(10.0)]);
    }

    #[test]
    fn renders_svg_with_labels_and_a_png() {
        let rows = vec![
            row("gripper/instance-1", "native", Status::Solved, 10),
            row("gripper/instance-1", "fd", Status::Solved, 200),
        ];
        let (svg, png) = render(&PlotData::from_rows(&rows)).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..40.min(svg.len())]);
        assert!(svg.contains("gripper/instance-1"));
        assert!(svg.contains("native: astar(lmcut())"));
        assert_eq!(&png[1..4], b"PNG");
    }

    #[test]
    fn axis_numbers() {
        assert_eq!(format_number(0.001), "0.001");
        assert_eq!(format_number(20.0), "20");
        assert_eq!(format_number(1e6), "1e6");
    }
}
