//! A readable text form of a ground [`Task`], for `armplan ground --print`
//! and the grounder's golden tests.
//!
//! The form lists facts with their ids, the initial state, the goal, and
//! each operator with its cost, precondition, effects and conditional
//! effects, in the task's own order; empty lists are left out, so a diff
//! shows exactly what changed.

use std::fmt::Write;

use crate::task::{FactId, Task};

/// The facts, each preceded by a space.
fn facts(task: &Task, ids: &[FactId]) -> String {
    let mut s = String::new();
    for &f in ids {
        let _ = write!(s, " {}", task.fact(f));
    }
    s
}

/// The whole task as text (see the module documentation).
pub fn print_task(task: &Task) -> String {
    let mut s = String::new();
    // Writing to a String cannot fail.
    let _ = writeln!(s, "facts: {}", task.facts().len());
    for (i, f) in task.facts().iter().enumerate() {
        let _ = writeln!(s, "  {i} {f}");
    }
    let _ = writeln!(s, "init:{}", facts(task, task.init()));
    let _ = writeln!(s, "goal:{}", facts(task, task.goal()));
    let _ = writeln!(s, "operators: {}", task.operators().len());
    for o in task.operators() {
        let _ = writeln!(s, "  {} cost {}", o.plan_name(), o.cost);
        for (label, list) in [("pre", &o.pre), ("add", &o.add), ("del", &o.del)] {
            if !list.is_empty() {
                let _ = writeln!(s, "    {label}:{}", facts(task, list));
            }
        }
        for c in &o.cond_effects {
            let mut line = format!("    when{}:", facts(task, &c.condition));
            if !c.add.is_empty() {
                let _ = write!(line, " add{}", facts(task, &c.add));
            }
            if !c.del.is_empty() {
                if !c.add.is_empty() {
                    line.push(';');
                }
                let _ = write!(line, " del{}", facts(task, &c.del));
            }
            let _ = writeln!(s, "{line}");
        }
    }
    s
}
