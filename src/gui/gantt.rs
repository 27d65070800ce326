//! The Gantt chart's geometry, pure: one lane per arm, a bar per plan step
//! in its time slot, the time axis, and the timeline slider under it.
//!
//! Time runs left to right from the lanes' label column, one column per
//! time unit: time unit `t` (0-based) occupies `[x_of(t), x_of(t + 1))`,
//! and the boundary after `t` time units is at `x_of(t)`, which is where the
//! cursor stands when the world is at that boundary. An action's bar spans
//! its duration, from its start to its end (one column with unit
//! durations). The timeline under the lanes uses the same axis, so a click
//! at `x` jumps to the boundary nearest to `x` ([`GanttView::time_at`]).
//! Drawing (`draw/schedule.rs`) and hit testing both read this one value.

use super::app::PlanInfo;
use super::geom::Rect;

/// One plan step's bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Bar {
    /// The plan step (0-based).
    pub step: usize,
    /// The lane (the arm's index).
    pub lane: usize,
    /// The time unit it starts in (0-based).
    pub time: usize,
    /// How many time units it lasts.
    pub duration: usize,
    pub rect: Rect,
}

/// The chart of one plan in its area.
#[derive(Clone, Debug, PartialEq)]
pub struct GanttView {
    pub area: Rect,
    /// The row of time-step numbers above the lanes.
    pub ticks: Rect,
    /// One lane per arm, the label column included.
    pub lanes: Vec<Rect>,
    /// The width of the lanes' label column.
    pub label_w: f32,
    /// The x of time 0 and the width of one time step.
    pub axis_x: f32,
    pub col_w: f32,
    pub makespan: usize,
    pub bars: Vec<Bar>,
    /// The timeline slider's track, on the time axis.
    pub timeline: Rect,
    pub font: f32,
}

impl GanttView {
    /// Lays out the chart of `plan` for `arms` arms in `area`.
    pub fn new(area: Rect, plan: &PlanInfo, arms: usize, font: f32) -> GanttView {
        let arms = arms.max(1);
        let makespan = plan.schedule.makespan();
        let label_w = (font * 4.2).round();
        let ticks_h = (font * 1.4).round();
        let timeline_h = (font * 2.2).round();
        let lanes_h = (area.h - ticks_h - timeline_h).max(arms as f32 * 6.0);
        let lane_h = (lanes_h / arms as f32).min(font * 2.8).max(6.0);
        let axis_x = area.x + label_w;
        let col_w = ((area.right() - axis_x - font * 0.6) / makespan.max(1) as f32).max(1.0);
        let ticks = Rect::new(area.x, area.y, area.w, ticks_h);
        let lanes: Vec<Rect> = (0..arms)
            .map(|a| Rect::new(area.x, ticks.bottom() + a as f32 * lane_h, area.w, lane_h))
            .collect();
        let lanes_bottom = ticks.bottom() + arms as f32 * lane_h;
        let bars = plan
            .executor
            .operations()
            .iter()
            .enumerate()
            .filter_map(|(i, op)| {
                let lane = op.arm().index();
                let t = *plan.schedule.time_of.get(i)?;
                let d = plan.schedule.durations.get(i).copied().unwrap_or(1);
                let l = lanes.get(lane)?;
                let pad = (lane_h * 0.12).clamp(1.0, 4.0);
                let gap = if col_w > 6.0 { 1.0 } else { 0.0 };
                Some(Bar {
                    step: i,
                    lane,
                    time: t,
                    duration: d,
                    rect: Rect::new(
                        axis_x + t as f32 * col_w + gap,
                        l.y + pad,
                        (col_w * d as f32 - 2.0 * gap).max(1.0),
                        (lane_h - 2.0 * pad).max(1.0),
                    ),
                })
            })
            .collect();
        let track_h = (font * 0.5).round().max(4.0);
        let timeline = Rect::new(
            axis_x,
            lanes_bottom + (timeline_h - track_h) / 2.0,
            col_w * makespan as f32,
            track_h,
        );
        GanttView {
            area,
            ticks,
            lanes,
            label_w,
            axis_x,
            col_w,
            makespan,
            bars,
            timeline,
            font,
        }
    }

    /// The x of time `t` (in time steps; fractions during an animation).
    pub fn x_of(&self, t: f32) -> f32 {
        self.axis_x + t * self.col_w
    }

    /// The boundary nearest to `x`, within `0..=makespan`.
    pub fn time_at(&self, x: f32) -> usize {
        let t = ((x - self.axis_x) / self.col_w).round();
        (t.max(0.0) as usize).min(self.makespan)
    }

    /// The area that takes timeline clicks and drags: the track, with room
    /// around it for the knob.
    pub fn timeline_hit(&self) -> Rect {
        let pad = self.font * 0.6;
        Rect::new(
            self.timeline.x - pad,
            self.timeline.y - pad,
            self.timeline.w + 2.0 * pad,
            self.timeline.h + 2.0 * pad,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gui::app::{list_scenarios, App, ButtonId, UiEvent};
    use crate::gui::planning::Backends;
    use crate::repo::SCENARIO_DIR;
    use std::path::Path;
    use std::time::Duration;
    use workshop::scenario::Scenario;

    #[test]
    fn bars_sit_in_their_arm_lane_and_time_slot_without_overlap() {
        let sc = Scenario::load(format!("{SCENARIO_DIR}/five-blocks-two-arms.toml")).unwrap();
        let mut app = App::new(
            sc,
            "t".into(),
            list_scenarios(Path::new(SCENARIO_DIR)),
            Backends::native_only("-"),
        );
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(app.wait_for_planner(Duration::from_secs(120)));
        let plan = app.plan.as_ref().unwrap();
        let area = Rect::new(10.0, 500.0, 880.0, 250.0);
        let g = GanttView::new(area, plan, 2, 15.0);
        assert_eq!(g.bars.len(), plan.plan.len());
        for b in &g.bars {
            let op = plan.executor.operations()[b.step];
            assert_eq!(b.lane, op.arm().index());
            assert_eq!(b.time, plan.schedule.time_of[b.step]);
            assert!(g.lanes[b.lane].contains(b.rect.centre()));
            assert!(b.rect.x >= g.x_of(b.time as f32));
            assert_eq!(b.duration, plan.schedule.durations[b.step]);
            assert!(b.rect.right() <= g.x_of((b.time + b.duration) as f32) + 0.01);
            for o in &g.bars {
                let apart = o.step == b.step
                    || o.rect.right() <= b.rect.x
                    || b.rect.right() <= o.rect.x
                    || o.rect.bottom() <= b.rect.y
                    || b.rect.bottom() <= o.rect.y;
                assert!(apart, "bars of steps {} and {} overlap", o.step, b.step);
            }
        }
        assert!(g
            .area
            .contains(crate::gui::geom::Pt::new(g.timeline.right(), g.timeline.y)));
        // The timeline's ends are time 0 and the makespan; outside clamps.
        assert_eq!(g.time_at(g.timeline.x), 0);
        assert_eq!(g.time_at(g.timeline.right()), g.makespan);
        assert_eq!(g.time_at(g.x_of(2.4)), 2);
        assert_eq!(g.time_at(-100.0), 0);
        assert_eq!(g.time_at(1e6), g.makespan);
    }
}
