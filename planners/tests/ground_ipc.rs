//! Grounding every shared IPC task, with operator counts checked against
//! Fast Downward's translator.
//!
//! The table below was recorded by running Fast Downward 26.6's translator
//! (`fast-downward.py --translate domain.pddl instance-N.pddl`) on each task
//! and reading its "Translator operators: N" line. Our grounder keeps the
//! relaxed-reachable, goal-relevant operators that have an effect, as the
//! translator does; where the counts still differ, the reason is known and
//! checked exactly:
//!
//! - blocksworld: the translator's invariant synthesis finds that
//!   `(holding x)` and `(clear x)` (and `(on x x)` and `(clear x)`) are
//!   mutually exclusive and drops `(stack x x)` and `(unstack x x)`, whose
//!   preconditions need both. We do not compute mutexes: we have exactly
//!   those extra operators.
//! - depots: likewise `(lift h c c p)` and `(drop h c c p)` (a crate on
//!   itself), mutually exclusive preconditions found by the translator.
//! - elevator-adl-full: the translator compiles the universally quantified
//!   precondition of `stop` into axioms and, splitting what remains into
//!   disjuncts, emits identical copies of the same operator (4 copies of
//!   `(stop f0)` on instance 1). We expand the quantifiers, remove duplicate
//!   and subsumed disjuncts, and get exactly one operator per distinct
//!   operator name of the translator's output (the second table, counted
//!   from its `output.sas`).
//! - mystery, instance 1: the translator keeps `(feast rest rice rice
//!   kentucky bosnia)`, whose only effect moves `rice` from `bosnia` to
//!   `kentucky`: it judges relevance per finite-domain variable (the
//!   location of `rice` is relevant as a whole), we per fact (no relevant
//!   operator needs `(locale rice kentucky)`), so we drop it.
//!
//! The fact counts are not compared: ours counts STRIPS atoms and
//! complements, the translator's counts values of finite-domain variables.
//!
//! Every task grounds; none is too large for CI (the largest, mystery 14
//! with 45 872 operators, takes well under a second in the test profile).

mod skip;

use std::path::{Path, PathBuf};

use planners::ground::ground;
use planners::pddl::parse_task;
use planners::task::Task;

/// Fast Downward 26.6's "Translator operators" per domain, for instances
/// 1, 2, ... in order.
const FD_OPERATORS: &[(&str, &[usize])] = &[
    (
        "assembly-adl",
        &[
            114, 84, 190, 200, 188, 118, 230, 114, 138, 148, 156, 240, 152, 156, 270,
        ],
    ),
    (
        "blocksworld",
        &[
            32, 32, 32, 50, 50, 50, 72, 72, 72, 98, 98, 98, 128, 128, 128, 162, 162, 162, 200, 200,
            200, 242, 242, 242, 288, 288, 338, 338, 392, 392, 450, 450, 512, 512, 578, 578, 648,
            648, 722, 722, 800, 800, 882, 882, 968, 968, 1058, 1058, 1152, 1152, 1250, 1250, 1352,
            1352, 1458, 1458, 1568, 1568, 1682, 1682, 1800, 1800, 1922, 1922, 2048, 2048, 2178,
            2178, 2312, 2312, 2450, 2450, 2592, 2592, 2738, 2738, 2888, 2888, 3042, 3042, 3200,
            3200, 3362, 3362, 3528, 3528, 3698, 3698, 3872, 3872, 4050, 4050, 4232, 4232, 4418,
            4418, 4608, 4608, 4802, 4802, 5000, 5000,
        ],
    ),
    (
        "depots",
        &[
            72, 180, 336, 540, 792, 1632, 408, 912, 1812, 816, 1800, 3570, 984, 2080, 3990, 1404,
            2938, 5568, 2352, 5894, 8562, 22252,
        ],
    ),
    (
        "driverlog",
        &[
            88, 108, 108, 144, 168, 222, 252, 270, 384, 516, 574, 948, 1076, 1158, 2592, 4890,
            6170, 8360, 10010, 15456,
        ],
    ),
    (
        "elevator-adl-full",
        &[10, 10, 10, 10, 10, 24, 24, 24, 24, 24, 46, 46, 46, 46, 46],
    ),
    (
        "elevator-adl-simple",
        &[4, 4, 4, 4, 4, 15, 15, 15, 15, 15, 34, 34, 34, 34, 34],
    ),
    (
        "gripper",
        &[
            34, 50, 66, 82, 98, 114, 130, 146, 162, 178, 194, 210, 226, 242, 258, 274, 290, 306,
            322, 338,
        ],
    ),
    (
        "logistics",
        &[
            54, 54, 54, 66, 66, 66, 78, 78, 78, 78, 138, 138, 156, 156, 174, 174, 260, 260, 0, 284,
            308, 308, 570, 570, 610, 610, 650, 650, 360, 980, 2184, 3254, 840, 840, 888, 888, 936,
            936, 1162, 1162, 1218, 1218, 1274, 1274, 1536, 1536, 1600, 1600, 1664, 1664, 2484,
            2484, 2574, 2574, 2664, 2664, 3090, 3090, 3190, 3190, 3290, 3290, 3762, 3762, 3872,
            3872, 3982, 3982, 4500, 4500, 4620, 4620, 4740, 4740, 6422, 6422, 6578, 6578, 6734,
            6734, 7476, 7476, 7644, 7644,
        ],
    ),
    (
        "movie-adl",
        &[27, 32, 37, 42, 47, 52, 57, 62, 67, 72, 77, 82, 87, 92, 97],
    ),
    (
        "mystery",
        &[
            151, 3596, 1676, 210, 2325, 10539, 0, 2980, 2280, 36738, 310, 459, 17845, 45872, 16665,
            2226, 16616, 0, 6521, 7094, 5557, 18514, 7362, 3910, 154, 1536, 1161, 194, 1224, 4085,
        ],
    ),
    (
        "schedule-adl",
        &[
            49, 49, 49, 73, 73, 73, 97, 97, 97, 121, 121, 121, 145, 145, 145,
        ],
    ),
];

/// Distinct operator names in the translator's `output.sas` for
/// elevator-adl-full instances 1..=15 (see the module documentation).
const FD_ELEVATOR_FULL_DISTINCT: &[usize] =
    &[4, 4, 4, 4, 4, 15, 15, 15, 15, 15, 34, 34, 34, 34, 34];

fn instances(dir: &Path) -> Vec<(usize, PathBuf)> {
    let mut out: Vec<(usize, PathBuf)> = std::fs::read_dir(dir.join("instances"))
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter_map(|p| {
            let stem = p
                .file_stem()?
                .to_str()?
                .strip_prefix("instance-")?
                .parse()
                .ok()?;
            Some((stem, p))
        })
        .collect();
    out.sort();
    out
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

fn ground_file(domain: &Path, problem: &Path) -> Result<Task, String> {
    let (d, p) = parse_task(planners::PddlText {
        domain: &read(domain),
        domain_file: &domain.display().to_string(),
        problem: &read(problem),
        problem_file: &problem.display().to_string(),
    })
    .map_err(|e| e.to_string())?;
    let task = ground(&d, &p).map_err(|e| e.to_string())?;
    task.check().map_err(|e| e.to_string())?;
    Ok(task)
}

fn count(task: &Task, actions: &[&str], same: (usize, usize)) -> usize {
    task.operators()
        .iter()
        .filter(|o| actions.contains(&o.action.as_str()) && o.args[same.0] == o.args[same.1])
        .count()
}

/// The count Fast Downward's translator would report for our task, given
/// the differences explained in the module documentation.
fn comparable(domain: &str, instance: usize, task: &Task) -> usize {
    let ours = task.operators().len();
    match domain {
        "blocksworld" => ours - count(task, &["stack", "unstack"], (0, 1)),
        "depots" => ours - count(task, &["lift", "drop"], (1, 2)),
        "mystery" if instance == 1 => ours + 1,
        _ => ours,
    }
}

#[test]
fn every_ipc_task_grounds_with_fast_downward_operator_counts() {
    let Some(root) = skip::ipc_dir("ground_ipc") else {
        return;
    };
    let mut domains: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", root.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("domain.pddl").is_file())
        .collect();
    domains.sort();
    assert!(
        !domains.is_empty(),
        "no domain folders in {}",
        root.display()
    );
    let mut failures = Vec::new();
    let mut grounded = 0;
    for dir in &domains {
        let name = dir.file_name().and_then(|n| n.to_str()).unwrap_or_default();
        let table = FD_OPERATORS
            .iter()
            .find(|(d, _)| *d == name)
            .map(|(_, t)| *t);
        for (i, problem) in instances(dir) {
            let task = match ground_file(&dir.join("domain.pddl"), &problem) {
                Ok(t) => t,
                Err(e) => {
                    failures.push(format!("{name} {i}: {e}"));
                    continue;
                }
            };
            grounded += 1;
            let expected = if name == "elevator-adl-full" {
                FD_ELEVATOR_FULL_DISTINCT.get(i - 1).copied()
            } else {
                table.and_then(|t| t.get(i - 1).copied())
            };
            match expected {
                Some(fd) => {
                    let ours = comparable(name, i, &task);
                    if ours != fd {
                        failures.push(format!(
                            "{name} {i}: {} operators ({ours} comparable), Fast Downward {fd}",
                            task.operators().len()
                        ));
                    }
                }
                None => eprintln!("{name} {i}: no Fast Downward count recorded"),
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    eprintln!("grounded {grounded} IPC tasks");
}

#[test]
fn the_table_covers_every_shared_instance() {
    let Some(root) = skip::ipc_dir("ground_ipc") else {
        return;
    };
    for (domain, counts) in FD_OPERATORS {
        let dir = root.join(domain);
        assert_eq!(instances(&dir).len(), counts.len(), "instances of {domain}");
    }
}
