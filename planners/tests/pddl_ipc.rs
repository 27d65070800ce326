//! Every IPC task under `ARMPLAN_IPC_DIR` parses, passes the semantic checks,
//! and survives a print/parse round trip unchanged.

mod skip;

use std::fs;
use std::path::{Path, PathBuf};

use planners::pddl::{
    check_problem, parse_domain, parse_problem, parse_task, print_domain, print_problem,
};

fn sorted_dir(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    v.sort();
    v
}

/// `(domain.pddl, [instance-N.pddl ...])` for each benchmark folder.
fn tasks(root: &Path) -> Vec<(PathBuf, Vec<PathBuf>)> {
    sorted_dir(root)
        .into_iter()
        .filter(|d| d.join("domain.pddl").is_file())
        .map(|d| {
            let instances = sorted_dir(&d.join("instances"))
                .into_iter()
                .filter(|p| p.extension().is_some_and(|e| e == "pddl"))
                .collect();
            (d.join("domain.pddl"), instances)
        })
        .collect()
}

#[test]
fn every_ipc_task_parses_checks_and_round_trips() {
    let Some(root) = skip::ipc_dir("pddl_ipc") else {
        return;
    };
    let all = tasks(&root);
    assert!(
        !all.is_empty(),
        "no benchmark folders in {}",
        root.display()
    );
    let mut problems = 0;
    for (domain_path, instances) in &all {
        let dtext = fs::read_to_string(domain_path).expect("readable domain");
        let dname = domain_path.display().to_string();
        let domain = parse_domain(&dtext, &dname).unwrap_or_else(|e| panic!("{e}"));
        let printed = print_domain(&domain);
        let again = parse_domain(&printed, "printed")
            .unwrap_or_else(|e| panic!("printed {dname} does not parse:\n{e}\n{printed}"));
        assert_eq!(again, domain, "round trip of {dname}");
        assert!(!instances.is_empty(), "no instances for {dname}");
        for path in instances {
            let ptext = fs::read_to_string(path).expect("readable problem");
            let pname = path.display().to_string();
            let (_, problem) = parse_task(planners::PddlText {
                domain: &dtext,
                domain_file: &dname,
                problem: &ptext,
                problem_file: &pname,
            })
            .unwrap_or_else(|e| panic!("{e}"));
            // The two-step path (parse, then check) agrees with parse_task.
            let alone = parse_problem(&ptext, &pname).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(alone, problem);
            check_problem(&domain, &alone, &ptext, &pname).unwrap_or_else(|e| panic!("{e}"));
            let printed = print_problem(&problem);
            let again = parse_problem(&printed, "printed")
                .unwrap_or_else(|e| panic!("printed {pname} does not parse:\n{e}"));
            assert_eq!(again, problem, "round trip of {pname}");
            parse_task(planners::PddlText {
                domain: &print_domain(&domain),
                domain_file: "printed domain",
                problem: &printed,
                problem_file: "printed problem",
            })
            .unwrap_or_else(|e| panic!("printed {pname} fails the checks:\n{e}"));
            problems += 1;
        }
    }
    // The shared set holds 11 domains and 353 instances (SOURCES.md); a
    // smaller count means the folder is incomplete, not that parsing passed.
    assert!(problems >= 353, "only {problems} IPC problems found");
}
