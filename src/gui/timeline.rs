//! Moving through a plan's time: the timeline slider, a click on a Gantt
//! bar, the plan list's scrolling, and the window's comparison, as
//! operations of [`App`].
//!
//! A jump to time step `t` ([`App::seek`]) replays the plan's schedule from
//! the world the plan was made for through its first `t` time steps, with
//! the same executor and the same rules as an execution, and leaves a
//! paused execution at that boundary: Execute Plan and Step go on from
//! there, and the world is never shown between two places. A time step
//! that the simulation refuses stops the replay, and the world stays as it
//! was.

use workshop::world::World;

use super::app::{App, Execution, PlanInfo, View};
use super::comparison::CompareJob;

impl App {
    /// The time the Gantt chart's cursor shows, in time steps: during the
    /// animation of time step `k` (0-based), `k` plus the animation's
    /// progress; at rest, the number of time steps applied.
    pub fn time_now(&self) -> f32 {
        match &self.exec {
            Some(e) => match &e.anim {
                Some(a) => e.next.saturating_sub(1) as f32 + a.t.clamp(0.0, 1.0),
                None => e.next as f32,
            },
            None => 0.0,
        }
    }

    /// The time step boundary the world is at (0 before execution).
    pub fn time_step(&self) -> usize {
        self.exec.as_ref().map_or(0, |e| e.next)
    }

    /// Replays the plan to the boundary after its first `t` time steps
    /// and pauses there (see the module documentation).
    pub fn seek(&mut self, t: usize) {
        let Some(plan) = &self.plan else {
            self.error("no plan to move through: press Plan first".into());
            return;
        };
        let t = t.min(plan.schedule.makespan());
        let (world, last) = match replay(plan, t) {
            Ok(r) => r,
            Err(e) => {
                self.error(format!("cannot replay the plan: {e}"));
                return;
            }
        };
        let makespan = plan.schedule.makespan();
        let current = t
            .checked_sub(1)
            .map_or_else(Vec::new, |k| plan.schedule.time_steps[k].clone());
        self.exec = Some(Execution {
            next: t,
            paused: true,
            stop_after_step: false,
            anim: None,
            current,
            pending_action: None,
            done: t == makespan,
        });
        self.world = world;
        self.last_action = last;
        self.plan_scroll = None;
        self.grow_capacity();
    }

    /// Selects plan step `i` (a click on its Gantt bar or its plan row) and
    /// shows the world when its time step has been done.
    pub fn select_step(&mut self, i: usize) {
        let Some(t) = self.plan.as_ref().and_then(|p| p.schedule.time_of.get(i)) else {
            return;
        };
        let t = *t;
        self.seek(t + 1);
        self.selected = Some(i);
    }

    /// Starts the comparison on the current state (replacing a running
    /// one) and shows its view.
    pub fn start_comparison(&mut self) {
        if let Err(e) = self.goal.validate(&self.world) {
            self.error(format!("cannot compare: {e}"));
            return;
        }
        let planner = match self.backends().get(self.backend) {
            Ok(p) => p,
            Err(why) => {
                self.error(format!("{} is not available: {why}", self.backend.name()));
                return;
            }
        };
        self.view = View::Compare;
        self.compare_rows.clear();
        self.compared_on = Some((self.world.clone(), self.goal.clone()));
        self.compare = Some(CompareJob::start(
            planner,
            self.world.clone(),
            self.goal.clone(),
            self.scenario.name.clone(),
        ));
        self.info(format!(
            "comparing {} configurations with {} on the current state",
            super::comparison::COMPARE_CONFIGS.len(),
            self.backend.name()
        ));
    }

    pub fn cancel_comparison(&mut self) {
        match &self.compare {
            Some(job) => {
                job.cancel();
                self.info("cancelling the comparison".into());
            }
            None => self.error("no comparison is running".into()),
        }
    }

    /// Collects the comparison's finished rows.
    pub(super) fn poll_comparison(&mut self) {
        let Some(job) = &self.compare else { return };
        let (rows, over) = job.poll();
        let cancelled = job.is_cancelled();
        self.compare_rows.extend(rows);
        if over {
            self.compare = None;
            self.info(if cancelled {
                "comparison cancelled".to_string()
            } else {
                "comparison done: click a row to load its plan".to_string()
            });
        }
    }

    /// Loads the plan of comparison row `i`, when the world and goal are
    /// still the ones compared.
    pub fn load_compared(&mut self, i: usize) {
        let Some(row) = self.compare_rows.get(i) else {
            return;
        };
        let Some((sol, stats)) = &row.solution else {
            let text = format!("{} has no plan: {}", row.config, row.status);
            self.error(text);
            return;
        };
        if self.compared_on.as_ref() != Some(&(self.world.clone(), self.goal.clone())) {
            self.error(
                "the state or the goal changed since the comparison: press Compare again".into(),
            );
            return;
        }
        let text = format!(
            "plan of {} loaded: {} steps, cost {}, makespan {}",
            row.config,
            sol.plan.len(),
            sol.plan.cost,
            sol.schedule.makespan()
        );
        self.plan = Some(PlanInfo::of(
            sol.clone(),
            stats.clone(),
            self.backend,
            row.config.clone(),
            &self.world,
        ));
        self.exec = None;
        self.selected = None;
        self.plan_scroll = None;
        self.info(text);
    }
}

/// The world after the first `t` time steps of `plan`, and the text of the
/// last of them.
fn replay(plan: &PlanInfo, t: usize) -> Result<(World, Option<String>), String> {
    let mut world = plan.from.clone();
    let mut last = None;
    for steps in &plan.schedule.time_steps[..t] {
        let mut texts = Vec::with_capacity(steps.len());
        for &i in steps {
            let ev = plan
                .executor
                .apply_index(&mut world, i)
                .map_err(|e| e.to_string())?;
            texts.push(ev.describe(world.workspace()));
        }
        last = Some(texts.join("; "));
    }
    Ok((world, last))
}

/// The arrangement as one line, zone by zone, bottom to top, and what each
/// arm holds: `table1: a b | c; table2: -; arm1 holds d`. The window test
/// reads it to check the state a click shows.
pub fn arrangement(world: &World) -> String {
    let ws = world.workspace();
    let mut parts: Vec<String> = ws
        .zones()
        .iter()
        .enumerate()
        .map(|(z, zone)| {
            let stacks: Vec<String> = world.all_stacks()[z]
                .iter()
                .map(|s| {
                    s.iter()
                        .map(|&b| ws.block_name(b))
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect();
            let shown = if stacks.is_empty() {
                "-".to_string()
            } else {
                stacks.join(" | ")
            };
            format!("{}: {shown}", zone.name)
        })
        .collect();
    for arm in ws.arms() {
        if let Some(b) = world.held(arm.id) {
            parts.push(format!("{} holds {}", arm.name, ws.block_name(b)));
        }
    }
    parts.join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gui::app::{list_scenarios, ButtonId, UiEvent};
    use crate::gui::planning::Backends;
    use crate::repo::SCENARIO_DIR;
    use std::path::Path;
    use std::time::Duration;
    use workshop::scenario::Scenario;

    fn planned(name: &str) -> App {
        let sc = Scenario::load(format!("{SCENARIO_DIR}/{name}.toml")).unwrap();
        let mut app = App::new(
            sc,
            name.into(),
            list_scenarios(Path::new(SCENARIO_DIR)),
            Backends::native_only("-"),
        );
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(app.wait_for_planner(Duration::from_secs(120)));
        assert!(app.plan.is_some(), "{:?}", app.notices);
        app
    }

    #[test]
    fn seeking_replays_the_schedule_in_both_directions() {
        let mut app = planned("five-blocks-two-arms");
        let info = app.plan.clone().unwrap();
        let n = info.schedule.makespan();
        assert!(n >= 3);
        // The worlds at every boundary, by executing step by step.
        app.finish_execution();
        let end = app.world.clone();
        assert!(app.goal.holds(&end));
        let mut worlds = vec![info.from.clone()];
        let mut w = info.from.clone();
        for steps in &info.schedule.time_steps {
            for &i in steps {
                info.executor.apply_index(&mut w, i).unwrap();
            }
            worlds.push(w.clone());
        }
        // Backwards from the end, then forwards, then past the end.
        for t in (0..=n).rev().chain(1..n).chain([n + 5]) {
            app.handle(UiEvent::Seek(t));
            let t = t.min(n);
            assert_eq!(app.world, worlds[t], "time {t}");
            assert_eq!(app.time_step(), t);
            assert_eq!(app.time_now(), t as f32);
            assert!(app.animation().is_none());
        }
        // From a jump back, Execute goes on to the goal.
        app.handle(UiEvent::Seek(1));
        assert!(app.is_paused());
        app.handle(UiEvent::Press(ButtonId::Execute));
        for _ in 0..10_000 {
            if !app.is_executing() {
                break;
            }
            app.update(0.05);
        }
        assert_eq!(app.world, end);
        assert_eq!(app.notices.last().unwrap().text, "goal reached");
    }

    #[test]
    fn a_selected_step_shows_the_world_after_its_time_step() {
        let mut app = planned("five-blocks-two-arms");
        let info = app.plan.clone().unwrap();
        let last = info.plan.len() - 1;
        let t = info.schedule.time_of[last];
        app.handle(UiEvent::Press(ButtonId::Bar(last)));
        assert_eq!(app.selected, Some(last));
        assert_eq!(app.time_step(), t + 1);
        assert!(app.current_steps().contains(&last));
        assert!(app.goal.holds(&app.world), "the last step ends the plan");
        app.handle(UiEvent::Press(ButtonId::Bar(0)));
        assert_eq!(app.time_step(), info.schedule.time_of[0] + 1);
        assert!(!app.goal.holds(&app.world));
        // Without a plan, nothing moves and the panel says why.
        let mut fresh = planned("simple-stack");
        fresh.plan = None;
        let before = fresh.world.clone();
        fresh.handle(UiEvent::Seek(2));
        assert_eq!(fresh.world, before);
        assert!(fresh.notices.last().unwrap().text.contains("press Plan"));
    }

    #[test]
    fn the_makespan_objective_plans_for_the_shortest_parallel_time() {
        let sc = Scenario::load(format!("{SCENARIO_DIR}/two-arms-two-towers.toml")).unwrap();
        let mut app = App::new(sc, "t".into(), vec![], Backends::native_only("-"));
        app.handle(UiEvent::Press(ButtonId::Objective));
        assert_eq!(app.objective, crate::gui::planning::Objective::Makespan);
        app.handle(UiEvent::Press(ButtonId::Plan));
        assert!(app.wait_for_planner(Duration::from_secs(120)));
        let info = app.plan.as_ref().expect("a plan");
        assert!(info.makespan_search && info.makespan_optimal);
        // The README's table: makespan 6 for two-arms-two-towers.
        assert_eq!(info.schedule.makespan(), 6);
        assert_eq!(info.makespan_text(), "makespan 6 (optimal)");
        app.finish_execution();
        assert_eq!(app.notices.last().unwrap().text, "goal reached");
    }

    #[test]
    fn a_compared_plan_loads_only_on_the_state_compared() {
        let sc = Scenario::load(format!("{SCENARIO_DIR}/simple-stack.toml")).unwrap();
        let mut app = App::new(sc, "t".into(), vec![], Backends::native_only("-"));
        app.handle(UiEvent::Press(ButtonId::Compare));
        assert_eq!(app.view, View::Compare);
        for _ in 0..12_000 {
            if !app.is_comparing() {
                break;
            }
            app.update(0.0);
            std::thread::sleep(Duration::from_millis(10));
        }
        assert!(!app.is_comparing(), "the comparison ends");
        assert_eq!(app.compare_rows.len(), 5);
        app.handle(UiEvent::Press(ButtonId::CompareRow(2)));
        let info = app.plan.as_ref().expect("the row's plan is loaded");
        assert_eq!(info.config, "astar(lmcut())");
        assert_eq!(info.cost, 4);
        // After a step the world is not the one compared: refused.
        app.finish_execution();
        app.plan = None;
        app.handle(UiEvent::Press(ButtonId::CompareRow(0)));
        assert!(app.plan.is_none());
        assert!(app
            .notices
            .last()
            .unwrap()
            .text
            .contains("press Compare again"));
    }

    #[test]
    fn the_arrangement_line_names_every_zone_and_held_block() {
        let sc = Scenario::load(format!("{SCENARIO_DIR}/simple-stack.toml")).unwrap();
        let line = arrangement(&sc.world);
        for z in sc.world.workspace().zones() {
            assert!(line.contains(&format!("{}: ", z.name)), "{line}");
        }
        let mut w = sc.world.clone();
        let op = w.applicable()[0];
        w.apply(&op).unwrap();
        let arm = sc.world.workspace().arm_name(op.arm());
        assert!(arrangement(&w).contains(&format!("{arm} holds ")));
    }
}
