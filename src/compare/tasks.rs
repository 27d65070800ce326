//! The tasks of a comparison, read from the command line's `TASK...` list.
//!
//! The list mixes scenario files (`*.toml`) and PDDL files: a PDDL domain
//! file (recognised by its `(define (domain`, see
//! [`planners::pddl::is_domain_text`]) applies to the problem files that
//! follow it, until the next domain file. So
//! `domain.pddl p1.pddl p2.pddl scenarios/hanoi.toml` is three tasks.
//!
//! Each task is parsed once, up front; the time it took is kept in
//! [`Task::load_time`] and charged to every run of the task.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::bail;
use planners::pddl::ast::{Domain, Problem};

/// A parsed task.
#[derive(Clone, Debug)]
pub struct Task {
    /// `DOMAIN/PROBLEM-FILE-STEM` for PDDL tasks (the domain's PDDL name),
    /// the file stem for scenarios.
    pub name: String,
    pub domain: Domain,
    pub problem: Problem,
    /// Reading and parsing the task's files.
    pub load_time: Duration,
    /// The world whose arms a plan's makespan is measured on: a scenario's,
    /// or that of a problem of the robot-arm domain; `None` for other PDDL
    /// tasks.
    pub world: Option<workshop::world::World>,
}

/// Reads the task list, in order.
pub fn load(paths: &[PathBuf]) -> anyhow::Result<Vec<Task>> {
    let mut tasks = Vec::new();
    // The current domain: its AST, its file, the time it took to parse, and
    // whether a problem used it yet.
    let mut domain: Option<(Domain, PathBuf, Duration, bool)> = None;
    for path in paths {
        if path.extension().is_some_and(|e| e == "toml") {
            tasks.push(load_scenario(path)?);
            continue;
        }
        let start = Instant::now();
        let text = crate::input::read_pddl(path, "task")?;
        let file = path.display().to_string();
        if planners::pddl::is_domain_text(&text) {
            if let Some((_, prev, _, false)) = &domain {
                bail!(
                    "domain file {} is not followed by any problem file",
                    prev.display()
                );
            }
            let d = planners::pddl::parse_domain(&text, &file)?;
            domain = Some((d, path.clone(), start.elapsed(), false));
            continue;
        }
        let Some((d, _, domain_time, used)) = &mut domain else {
            bail!(
                "{} is not a domain file and no domain file comes before it \
                 (give a domain file, then its problem files)",
                path.display()
            );
        };
        let problem = planners::pddl::parse_problem(&text, &file)
            .and_then(|p| planners::pddl::check_problem(d, &p, &text, &file).map(|()| p))?;
        *used = true;
        let load_time = *domain_time + start.elapsed();
        // A problem of the robot-arm domain has arms to schedule on: its
        // world is what `armplan import` reads from it.
        let world = (d.name.text == workshop::pddl::export::DOMAIN_NAME)
            .then(|| workshop::pddl::import::import(&text, &file).ok())
            .flatten()
            .map(|i| i.scenario.world);
        tasks.push(Task {
            name: format!("{}/{}", d.name, stem(path)),
            domain: d.clone(),
            problem,
            load_time,
            world,
        });
    }
    if let Some((_, prev, _, false)) = &domain {
        bail!(
            "domain file {} is not followed by any problem file",
            prev.display()
        );
    }
    if tasks.is_empty() {
        bail!("no task given: name scenario files, or a domain file followed by problem files");
    }
    Ok(tasks)
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| path.display().to_string())
}

/// A scenario file: the robot-arm domain and the problem generated from
/// the scenario's world and goal, as the GUI and `armplan run` plan it.
pub fn load_scenario(path: &Path) -> anyhow::Result<Task> {
    let start = Instant::now();
    let scenario = workshop::scenario::Scenario::load(path)?;
    let domain = workshop::pddl::export::domain_for(scenario.workspace()).clone();
    let problem = workshop::pddl::export::problem(&scenario.world, &scenario.goal, &scenario.name);
    Ok(Task {
        name: stem(path),
        domain,
        problem,
        load_time: start.elapsed(),
        world: Some(scenario.world),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOMAIN: &str = "(define (domain d) (:predicates (p)) \
        (:action a :parameters () :precondition () :effect (p)))";
    const PROBLEM: &str = "(define (problem q) (:domain d) (:init) (:goal (p)))";

    fn files(names_and_texts: &[(&str, &str)]) -> (tempfile::TempDir, Vec<PathBuf>) {
        let dir = tempfile::tempdir().unwrap();
        let paths = names_and_texts
            .iter()
            .map(|(n, t)| {
                let p = dir.path().join(n);
                std::fs::write(&p, t).unwrap();
                p
            })
            .collect();
        (dir, paths)
    }

    #[test]
    fn a_domain_applies_to_the_problems_after_it() {
        let (_dir, paths) = files(&[
            ("domain.pddl", DOMAIN),
            ("p1.pddl", PROBLEM),
            ("p2.pddl", PROBLEM),
        ]);
        let tasks = load(&paths).unwrap();
        let names: Vec<&str> = tasks.iter().map(|t| t.name.as_str()).collect();
        assert_eq!(names, ["d/p1", "d/p2"]);
    }

    #[test]
    fn a_problem_before_any_domain_is_refused() {
        let (_dir, paths) = files(&[("p1.pddl", PROBLEM), ("domain.pddl", DOMAIN)]);
        let err = load(&paths).unwrap_err().to_string();
        assert!(err.contains("no domain file comes before it"), "{err}");
    }

    #[test]
    fn scenarios_and_pddl_tasks_mix() {
        let (dir, mut paths) = files(&[("domain.pddl", DOMAIN), ("p1.pddl", PROBLEM)]);
        let scenario = dir.path().join("default.toml");
        std::fs::write(&scenario, workshop::scenario::DEFAULT_SCENARIO_TOML).unwrap();
        paths.insert(0, scenario);
        let tasks = load(&paths).unwrap();
        let names: Vec<&str> = tasks.iter().map(|t| t.name.as_str()).collect();
        assert_eq!(names, ["default", "d/p1"]);
        assert_eq!(
            tasks[0].domain.name.text,
            workshop::pddl::export::DOMAIN_NAME
        );
    }

    #[test]
    fn problems_of_the_robot_arm_domain_keep_their_world() {
        let sc = workshop::scenario::Scenario::default_scenario();
        let problem = workshop::pddl::export::problem_text(&sc.world, &sc.goal, "p");
        let (_dir, paths) = files(&[
            ("domain.pddl", workshop::pddl::export::DOMAIN_PDDL),
            ("p.pddl", &problem),
            ("toy.pddl", DOMAIN),
            ("q.pddl", PROBLEM),
        ]);
        let tasks = load(&paths).unwrap();
        let world = tasks[0].world.as_ref().expect("imported");
        assert_eq!(
            world.workspace().arms().len(),
            sc.world.workspace().arms().len()
        );
        assert_eq!(world.all_stacks(), sc.world.all_stacks());
        assert!(tasks[1].world.is_none(), "another domain has no arms");
    }

    #[test]
    fn a_domain_without_problems_is_refused() {
        let (_dir, paths) = files(&[("domain.pddl", DOMAIN)]);
        let err = load(&paths).unwrap_err().to_string();
        assert!(err.contains("is not followed by any problem file"), "{err}");
    }
}
