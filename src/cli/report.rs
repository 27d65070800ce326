//! The report of an executed plan, shared by `armplan run` after planning
//! and by `armplan run --plan` for a given plan: the summary line, the step
//! log by time step, the text Gantt chart, the final arrangement and whether
//! the goal holds.

use std::fmt::Write as _;

use planners::Outcome;
use workshop::planning::{Planned, Solution};
use workshop::scenario::Scenario;

/// Not reaching the goal is an outcome with its own exit code.
pub(crate) const GOAL_NOT_REACHED: u8 = 1;

/// The text `run` prints after planning; `cost_note` follows the cost
/// (` (optimal)` or nothing), `makespan_note` the makespan when the plan
/// itself is makespan-optimal.
pub fn report(s: &Scenario, planned: &Planned, cost_note: &str, makespan_note: &str) -> String {
    let stats = planned.stats();
    let mut out = String::new();
    let Some(sol) = &planned.solution else {
        let why = match &planned.outcome {
            Outcome::Unsolvable { reason, .. } => format!("no plan exists: {reason}"),
            Outcome::NoPlanFound { .. } => "the search ended without a plan".to_string(),
            Outcome::LimitReached { which, .. } => format!("the {which} was reached"),
            Outcome::Cancelled { .. } => "planning was cancelled".to_string(),
            Outcome::Solved { .. } => "the plan was refused".to_string(),
        };
        let _ = writeln!(
            out,
            "search: {} states expanded in {:.3}s",
            stats.expanded,
            stats.total_time.as_secs_f64()
        );
        let _ = writeln!(out, "goal not reached: {why}");
        return out;
    };
    let search = format!(
        "search: {} states expanded in {:.3}s\n",
        stats.expanded,
        stats.total_time.as_secs_f64()
    );
    out.push_str(&plan_summary(sol, cost_note, makespan_note));
    out.push_str(&search);
    out.push_str(&execution_log(s, sol));
    out
}

/// `plan: N steps, cost C, makespan M time steps (...)`; `optimal` follows
/// the cost (` (optimal)` or nothing). The makespan's note is
/// `makespan_note` when given; otherwise it says whether the schedule is
/// proved the plan's shortest, or gives the proved lower bound.
pub fn plan_summary(sol: &Solution, optimal: &str, makespan_note: &str) -> String {
    let makespan_note = if !makespan_note.is_empty() {
        makespan_note.to_string()
    } else if sol.makespan_optimal {
        format!(
            " (the shortest schedule of this plan; greedy: {})",
            sol.greedy_makespan
        )
    } else {
        format!(
            " (lower bound {}; greedy: {})",
            sol.makespan_lower_bound, sol.greedy_makespan
        )
    };
    format!(
        "plan: {} steps, cost {}{optimal}, makespan {} time steps{makespan_note}\n",
        sol.plan.len(),
        sol.plan.cost,
        sol.schedule.makespan()
    )
}

/// The step log of an executable plan by time step, the final arrangement
/// and whether the goal holds.
pub fn execution_log(s: &Scenario, sol: &Solution) -> String {
    let ws = s.world.workspace();
    let mut out = String::new();
    let width = sol
        .plan
        .steps
        .iter()
        .map(|p| p.to_string().len())
        .max()
        .unwrap_or(0);
    let mut world = s.world.clone();
    let executor = sol.executor(&s.world);
    for (t, step) in sol.schedule.time_steps.iter().enumerate() {
        for (k, &i) in step.iter().enumerate() {
            let time = if k == 0 {
                format!("t{}", t + 1)
            } else {
                String::new()
            };
            let text = sol.plan.steps[i].to_string();
            match executor.apply_index(&mut world, i) {
                Ok(e) => {
                    let _ = writeln!(
                        out,
                        "{time:>4}  step {:>3}  {text:<width$}  {}",
                        i + 1,
                        e.describe(ws)
                    );
                }
                Err(e) => {
                    // `plan` replayed the plan already; a refusal here would
                    // mean the schedule is wrong. Report it rather than panic.
                    let _ = writeln!(out, "goal not reached: {e}");
                    return out;
                }
            }
        }
    }
    let _ = writeln!(out, "schedule by arm:");
    out.push_str(&workshop::execution::schedule::gantt(
        sol.final_world.workspace(),
        &sol.operations,
        &sol.schedule,
    ));
    let _ = writeln!(out, "final arrangement:");
    for line in world.to_string().lines() {
        let _ = writeln!(out, "  {line}");
    }
    let missing = s.goal.unsatisfied(&world);
    if missing.is_empty() {
        let _ = writeln!(out, "goal reached");
    } else {
        let m: Vec<String> = missing.iter().map(|r| r.describe(ws)).collect();
        let _ = writeln!(out, "goal not reached: {} do not hold", m.join(", "));
    }
    out
}
