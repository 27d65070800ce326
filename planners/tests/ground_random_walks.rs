//! The grounder against the validator on random walks.
//!
//! From the initial state of a ground task, random applicable operators are
//! applied; the walk, written as a plan, is then replayed by the validator,
//! which works on the PDDL task directly. Every step must apply there too,
//! the validator's cost must equal the sum of the operators' costs, and the
//! validator must find the goal satisfied exactly when the ground goal
//! holds. The tasks are grounded without relevance pruning, so every
//! operator can be drawn. The walks are deterministic (a fixed linear
//! congruential generator), so a failure reproduces.

mod skip;

use std::path::{Path, PathBuf};

use planners::ground::{ground_with, GroundOptions};
use planners::pddl::parse_task;
use planners::state::{apply, State};
use planners::task::Task;
use planners::{validate, Validation};
use planners::{Plan, PlanStep};

struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n as u64) as usize
    }
}

fn walks(domain: &Path, problem: &Path, count: usize, length: usize) -> Result<usize, String> {
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()));
    let (d, p) = parse_task(planners::PddlText {
        domain: &read(domain)?,
        domain_file: "domain",
        problem: &read(problem)?,
        problem_file: "problem",
    })
    .map_err(|e| e.to_string())?;
    let options = GroundOptions {
        prune_irrelevant: false,
        ..GroundOptions::default()
    };
    let task: Task = ground_with(&d, &p, &options).map_err(|e| e.to_string())?;
    let mut rng = Lcg(0x5eed ^ task.operators().len() as u64);
    let mut steps_checked = 0;
    for walk in 0..count {
        let mut state = State::initial(&task);
        let mut plan = Plan::default();
        let mut cost = 0;
        for _ in 0..length {
            let applicable: Vec<usize> = (0..task.operators().len())
                .filter(|&i| state.as_ref().contains_all(&task.operators()[i].pre))
                .collect();
            if applicable.is_empty() {
                break;
            }
            let op = &task.operators()[applicable[rng.below(applicable.len())]];
            state = apply(op, state.as_ref());
            cost += op.cost;
            plan.steps.push(PlanStep {
                action: op.action.clone(),
                args: op.args.clone(),
            });
        }
        let goal = state.as_ref().contains_all(task.goal());
        let verdict = validate(&d, &p, &plan);
        let agrees = match &verdict {
            Validation::Valid { length, cost: c } => goal && *length == plan.len() && *c == cost,
            Validation::GoalNotReached {
                length, cost: c, ..
            } => !goal && *length == plan.len() && *c == cost,
            Validation::StepFailed(_) => false,
        };
        if !agrees {
            return Err(format!(
                "walk {walk}: ground goal {goal}, cost {cost}; validator: {verdict}\nplan:\n{}",
                plan.to_sas_plan()
            ));
        }
        steps_checked += plan.len();
    }
    Ok(steps_checked)
}

#[test]
fn random_walks_on_hand_written_tasks_agree_with_the_validator() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ground");
    for task in ["arms", "costs", "lights"] {
        let dir = root.join(task);
        let steps = walks(&dir.join("domain.pddl"), &dir.join("problem.pddl"), 30, 30)
            .unwrap_or_else(|e| panic!("{task}: {e}"));
        assert!(steps > 0, "{task}: no step was ever applicable");
    }
}

#[test]
fn random_walks_on_ipc_tasks_agree_with_the_validator() {
    let Some(ipc) = skip::ipc_dir("random_walks_on_ipc_tasks_agree_with_the_validator") else {
        return;
    };
    let mut failures = Vec::new();
    let mut domains: Vec<PathBuf> = std::fs::read_dir(&ipc)
        .expect("ARMPLAN_IPC_DIR is readable")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("domain.pddl").is_file())
        .collect();
    domains.sort();
    for dir in &domains {
        for n in [1, 2, 7, 12] {
            let problem = dir.join("instances").join(format!("instance-{n}.pddl"));
            if !problem.is_file() {
                continue;
            }
            if let Err(e) = walks(&dir.join("domain.pddl"), &problem, 5, 40) {
                failures.push(format!("{} {n}: {e}", dir.display()));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
