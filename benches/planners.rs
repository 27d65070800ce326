//! Benchmarks of the native planner: parsing and grounding (separately) on
//! the largest shared IPC tasks, every heuristic on the initial state of a
//! fixed set of tasks, the four configurations of the performance goal
//! on small tasks, and the search engines alone (on pre-grounded tasks,
//! reported in expanded states per second).
//!
//! The IPC tasks are read from `ARMPLAN_IPC_DIR`; without it those groups
//! print `SKIPPED: ARMPLAN_IPC_DIR is not set` and measure nothing (the
//! searches still run on the scenarios). Sample
//! sizes are small and measurement times short, so a whole `cargo bench`
//! takes a few minutes on two cores; criterion's statistics still flag
//! changes of a few percent on these deterministic workloads.

use std::path::PathBuf;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use planners::config::{HeuristicKind, SearchConfig};
use planners::pddl::ast::{Domain, Problem};
use planners::state::State;
use planners::{Limits, Planner, PlanningInput};

/// The largest tasks of the shared set, by grounded size: parse and ground.
const LARGE: [(&str, u32); 6] = [
    ("blocksworld", 101),
    ("logistics", 32),
    ("depots", 22),
    ("driverlog", 20),
    ("gripper", 20),
    ("mystery", 14),
];

/// Medium tasks for heuristic evaluation of the initial state.
const HEURISTIC_TASKS: [(&str, u32); 4] = [
    ("blocksworld", 30),
    ("logistics", 20),
    ("depots", 5),
    ("gripper", 10),
];

/// Small tasks every configuration solves in well under a second.
const SEARCH_TASKS: [(&str, u32); 4] = [
    ("gripper", 2),
    ("blocksworld", 10),
    ("logistics", 5),
    ("depots", 1),
];

fn ipc_dir() -> Option<PathBuf> {
    match std::env::var_os("ARMPLAN_IPC_DIR").filter(|v| !v.is_empty()) {
        Some(d) => Some(PathBuf::from(d)),
        None => {
            eprintln!("SKIPPED: ARMPLAN_IPC_DIR is not set");
            None
        }
    }
}

struct Texts {
    name: String,
    domain: String,
    problem: String,
}

fn read(dir: &std::path::Path, domain: &str, n: u32) -> Texts {
    let d = dir.join(domain).join("domain.pddl");
    let p = dir
        .join(domain)
        .join("instances")
        .join(format!("instance-{n}.pddl"));
    Texts {
        name: format!("{domain}-{n}"),
        domain: std::fs::read_to_string(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())),
        problem: std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())),
    }
}

fn parse(t: &Texts) -> (Domain, Problem) {
    planners::pddl::parse_task(planners::PddlText {
        domain: &t.domain,
        domain_file: "domain.pddl",
        problem: &t.problem,
        problem_file: "problem.pddl",
    })
    .unwrap_or_else(|e| panic!("{}: {e}", t.name))
}

fn parsing_and_grounding(c: &mut Criterion) {
    let Some(dir) = ipc_dir() else { return };
    let tasks: Vec<Texts> = LARGE.iter().map(|(d, n)| read(&dir, d, *n)).collect();
    let mut group = c.benchmark_group("parse");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(2));
    for t in &tasks {
        group.bench_function(&t.name, |b| b.iter(|| parse(t)));
    }
    group.finish();
    let mut group = c.benchmark_group("ground");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));
    for t in &tasks {
        let (d, p) = parse(t);
        group.bench_function(&t.name, |b| {
            b.iter(|| {
                planners::ground::ground(&d, &p).unwrap_or_else(|e| panic!("{}: {e}", t.name))
            })
        });
    }
    group.finish();
}

fn heuristics(c: &mut Criterion) {
    let Some(dir) = ipc_dir() else { return };
    let mut group = c.benchmark_group("initial-h");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(1))
        .warm_up_time(Duration::from_millis(300));
    for (domain, n) in HEURISTIC_TASKS {
        let t = read(&dir, domain, n);
        let (d, p) = parse(&t);
        let task = planners::ground::ground(&d, &p).unwrap_or_else(|e| panic!("{}: {e}", t.name));
        let init = State::initial(&task);
        for kind in HeuristicKind::ALL {
            let mut h = planners::heuristics::create(kind, &task)
                .unwrap_or_else(|e| panic!("{}: {e}", t.name));
            group.bench_with_input(BenchmarkId::new(kind.name(), &t.name), &init, |b, s| {
                b.iter(|| h.evaluate(s.as_ref(), kind == HeuristicKind::Ff))
            });
        }
    }
    group.finish();
}

/// The search tasks: every scenario of `scenarios/`, and the small IPC
/// tasks when `ARMPLAN_IPC_DIR` is set.
fn search_tasks() -> Vec<(String, Domain, Problem)> {
    let mut tasks = Vec::new();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    files.retain(|p| p.extension().is_some_and(|e| e == "toml"));
    files.sort();
    for f in files {
        let s = workshop::scenario::Scenario::load(&f)
            .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let name = f.file_stem().unwrap().to_string_lossy().into_owned();
        let problem = workshop::pddl::export::problem(&s.world, &s.goal, &s.name);
        let domain = workshop::pddl::export::domain_for(s.workspace()).clone();
        tasks.push((name, domain, problem));
    }
    if let Some(dir) = ipc_dir() {
        for (domain, n) in SEARCH_TASKS {
            let t = read(&dir, domain, n);
            let (d, p) = parse(&t);
            tasks.push((t.name, d, p));
        }
    }
    tasks
}

fn searches(c: &mut Criterion) {
    let configs = [
        SearchConfig::astar(HeuristicKind::LmCut),
        SearchConfig::astar(HeuristicKind::HMax),
        SearchConfig::astar(HeuristicKind::Blind),
        SearchConfig::lazy_greedy_ff(),
    ];
    let mut group = c.benchmark_group("search");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(300));
    let planner = planners::NativePlanner;
    for (name, d, p) in search_tasks() {
        for config in &configs {
            group.bench_with_input(
                BenchmarkId::new(config.to_string(), &name),
                &config,
                |b, config| {
                    b.iter(|| {
                        let input = PlanningInput {
                            domain: &d,
                            problem: &p,
                        };
                        let outcome = planner
                            .solve(input, config, &Limits::default())
                            .unwrap_or_else(|e| panic!("{name}: {e}"));
                        assert!(outcome.plan().is_some(), "{name} {config}: no plan");
                        outcome
                    })
                },
            );
        }
    }
    group.finish();
}

/// Search engines alone, each on a task where it expands many states:
/// (configuration, domain, instance).
const ENGINE_TASKS: [(&str, &str, u32); 6] = [
    ("astar(blind())", "logistics", 4),
    ("astar(blind())", "gripper", 4),
    ("astar(hmax())", "driverlog", 3),
    ("astar(lmcut())", "logistics", 4),
    ("lazy_greedy([ff()], preferred=[ff()])", "driverlog", 2),
    ("eager_greedy([add()], preferred=[ff()])", "depots", 3),
];

/// The search engines on pre-grounded tasks (grounding excluded, heuristic
/// construction included), with the expansions of one run as throughput,
/// so criterion reports expanded states per second.
fn engines(c: &mut Criterion) {
    use planners::search::{self, Control, EngineSpec, Evaluators};
    let Some(dir) = ipc_dir() else { return };
    let mut group = c.benchmark_group("engine");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(300));
    for (config, domain, n) in ENGINE_TASKS {
        let t = read(&dir, domain, n);
        let (d, p) = parse(&t);
        let task = planners::ground::ground(&d, &p).unwrap_or_else(|e| panic!("{}: {e}", t.name));
        let config = SearchConfig::parse(config).unwrap_or_else(|e| panic!("{e}"));
        let spec = EngineSpec::for_config(&config);
        let run = || {
            let mut evals = Evaluators::for_config(&task, &config)
                .unwrap_or_else(|e| panic!("{}: {e}", t.name));
            let mut control = Control::new(std::time::Instant::now());
            search::search(&task, &spec, &mut evals, &mut control)
        };
        let first = run();
        assert!(
            matches!(first.outcome, search::SearchOutcome::Solved { .. }),
            "{} {config}: {:?}",
            t.name,
            first.outcome
        );
        group.throughput(Throughput::Elements(first.stats.expanded));
        group.bench_function(BenchmarkId::new(config.to_string(), &t.name), |b| {
            b.iter(run)
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    parsing_and_grounding,
    heuristics,
    searches,
    engines
);
criterion_main!(benches);
