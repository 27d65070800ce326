//! The validator on known-good and known-bad plans, and the grounder
//! cross-checked against it.
//!
//! - `data/plans/<task>.plan`: Fast Downward's plans (`astar(blind())`) for
//!   the hand-written tasks of `data/ground/<task>/`;
//! - `data/plans/ipc/<domain>-<n>.plan`: Fast Downward's plans
//!   (`lazy_greedy([ff()], preferred=[ff()])`) for small IPC tasks, read
//!   from `ARMPLAN_IPC_DIR`;
//! - `data/plans/bad/<task>--<what>.plan`: broken plans for the
//!   hand-written tasks, with the exact verdict `armplan validate` prints in
//!   `<task>--<what>.expected`.
//!
//! Every good plan must be valid with the cost its `; cost = N` trailer
//! claims. Then, as an independent check of the grounder, each plan is
//! replayed on the ground task: every step must match an applicable
//! operator of the same name, the operators' costs must add up to the
//! validator's cost, and the last state must satisfy the ground goal. A bad
//! plan must fail the same way on the ground task: no applicable operator
//! at the step the validator rejects, or a final state outside the goal.

mod skip;

use std::path::{Path, PathBuf};

use planners::ground::{ground_with, GroundOptions};
use planners::pddl::ast::{Domain, Problem};
use planners::pddl::diagnostic::DiagnosticKind;
use planners::pddl::parse_task;
use planners::state::{apply, State};
use planners::task::{Cost, Task};
use planners::{parse_plan, Plan};
use planners::{validate, Validation};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

fn load(domain: &Path, problem: &Path) -> (Domain, Problem) {
    parse_task(planners::PddlText {
        domain: &read(domain),
        domain_file: "domain.pddl",
        problem: &read(problem),
        problem_file: "problem.pddl",
    })
    .unwrap_or_else(|e| panic!("{}: {e}", problem.display()))
}

fn files(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    v.sort();
    v
}

/// How a plan ends on the ground task.
#[derive(Debug, PartialEq, Eq)]
enum Replay {
    /// Every step applied; the cost and whether the goal holds.
    Done { cost: Cost, goal: bool },
    /// No operator of that name applies at this 1-based step.
    Stuck(usize),
}

/// Replays `plan` on the ground task by operator names (see the module
/// documentation). Several operators share a name when a disjunctive
/// precondition was split; at most one of them can apply with a different
/// effect, so the first applicable one is taken.
fn replay(task: &Task, plan: &Plan) -> Replay {
    let mut state = State::initial(task);
    let mut cost = 0;
    for (i, step) in plan.steps.iter().enumerate() {
        let name = step.to_string();
        let Some(op) = task
            .operators()
            .iter()
            .find(|o| o.plan_name() == name && state.as_ref().contains_all(&o.pre))
        else {
            return Replay::Stuck(i + 1);
        };
        state = apply(op, state.as_ref());
        cost += op.cost;
    }
    Replay::Done {
        cost,
        goal: state.as_ref().contains_all(task.goal()),
    }
}

fn full_task(d: &Domain, p: &Problem) -> Task {
    // Irrelevant operators are kept: another planner's plan may use them.
    let options = GroundOptions {
        prune_irrelevant: false,
        ..GroundOptions::default()
    };
    let task = ground_with(d, p, &options).expect("task grounds");
    task.check().expect("ground task is well-formed");
    task
}

/// Checks one good plan; returns a failure message.
fn check_good(domain: &Path, problem: &Path, plan_file: &Path) -> Result<(), String> {
    let (d, p) = load(domain, problem);
    let plan = parse_plan(&read(plan_file), "plan", &d, &p).map_err(|e| e.to_string())?;
    let claimed = plan.cost;
    match validate(&d, &p, &plan) {
        Validation::Valid { length, cost } => {
            if length != plan.len() || cost != claimed {
                return Err(format!(
                    "valid with length {length} and cost {cost}, the file claims cost {claimed}"
                ));
            }
            let task = full_task(&d, &p);
            let replayed = replay(&task, &plan);
            if replayed != (Replay::Done { cost, goal: true }) {
                return Err(format!(
                    "ground replay: {replayed:?}, expected cost {cost} reaching the goal"
                ));
            }
            Ok(())
        }
        v => Err(v.to_string()),
    }
}

#[test]
fn plans_of_the_hand_written_tasks_are_valid() {
    let plans = files(&data().join("plans"), "plan");
    assert!(plans.len() >= 3);
    for plan in plans {
        let task = plan
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default();
        let dir = data().join("ground").join(task);
        if let Err(e) = check_good(&dir.join("domain.pddl"), &dir.join("problem.pddl"), &plan) {
            panic!("{}: {e}", plan.display());
        }
    }
}

#[test]
fn bad_plans_report_the_exact_failure() {
    let plans = files(&data().join("plans/bad"), "plan");
    assert!(plans.len() >= 10);
    let mut failures = Vec::new();
    for plan_file in plans {
        let file_name = plan_file
            .file_name()
            .and_then(|s| s.to_str())
            .unwrap_or_default();
        let task = file_name.split("--").next().unwrap_or_default();
        let dir = data().join("ground").join(task);
        let (d, p) = load(&dir.join("domain.pddl"), &dir.join("problem.pddl"));
        // The same text as `armplan validate`.
        let (got, verdict) = match parse_plan(&read(&plan_file), file_name, &d, &p) {
            Err(e) if e.kind == DiagnosticKind::Syntax => (format!("{e}\n"), None),
            Err(e) => (format!("Plan invalid: {e}\n"), None),
            Ok(plan) => {
                let v = validate(&d, &p, &plan);
                (format!("{v}\n"), Some((plan, v)))
            }
        };
        let expected = read(&plan_file.with_extension("expected"));
        if got != expected {
            failures.push(format!(
                "{file_name}:\n--- expected\n{expected}--- got\n{got}"
            ));
        }
        // The ground task must reject the plan at the same place.
        if let Some((plan, v)) = verdict {
            let ground = replay(&full_task(&d, &p), &plan);
            let agrees = match &v {
                // A false precondition, or arguments of the wrong type
                // (for which no operator exists).
                Validation::StepFailed(f) => ground == Replay::Stuck(f.index),
                Validation::GoalNotReached { .. } => {
                    matches!(ground, Replay::Done { goal: false, .. })
                }
                Validation::Valid { .. } => false,
            };
            if !agrees {
                failures.push(format!(
                    "{file_name}: validator says {v:?}, ground replay {ground:?}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn plans_of_ipc_tasks_are_valid_and_replay_on_the_ground_task() {
    let Some(ipc) = skip::ipc_dir("plans_of_ipc_tasks_are_valid_and_replay_on_the_ground_task")
    else {
        return;
    };
    let plans = files(&data().join("plans/ipc"), "plan");
    assert!(plans.len() >= 30);
    let mut failures = Vec::new();
    for plan in &plans {
        let stem = plan
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default();
        let (domain, n) = stem
            .rsplit_once('-')
            .expect("plan files are named <domain>-<n>.plan");
        let dir = ipc.join(domain);
        let problem = dir.join("instances").join(format!("instance-{n}.pddl"));
        if let Err(e) = check_good(&dir.join("domain.pddl"), &problem, plan) {
            failures.push(format!("{stem}: {e}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
