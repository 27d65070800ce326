//! `armplan compare` through the real binary: what it runs when Fast
//! Downward is missing, the files it writes (their modes and the plots'
//! shape).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const DOMAIN: &str = "
(define (domain roads)
  (:requirements :strips)
  (:predicates (at ?x) (road ?x ?y))
  (:action move :parameters (?x ?y)
    :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)))))";

const TWO_STEPS: &str = "
(define (problem two) (:domain roads) (:objects a b c)
  (:init (at a) (road a b) (road b c))
  (:goal (at c)))";

const ONE_STEP: &str = "
(define (problem one) (:domain roads) (:objects a b)
  (:init (at a) (road a b))
  (:goal (at b)))";

/// A scratch directory with the domain and two problems.
fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("armplan-cli-compare-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("domain.pddl"), DOMAIN).unwrap();
    std::fs::write(dir.join("two.pddl"), TWO_STEPS).unwrap();
    std::fs::write(dir.join("one.pddl"), ONE_STEP).unwrap();
    dir
}

/// `armplan ARGS` in `dir` on a machine without Fast Downward: the
/// explicit `FAST_DOWNWARD` path wins over every other place `locate`
/// looks (the project's venv, `PATH`), and it does not exist.
fn without_fast_downward(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_armplan"))
        .current_dir(dir)
        .env("FAST_DOWNWARD", "/nonexistent/fast-downward.py")
        .env("PATH", "")
        .args(args)
        .output()
        .expect("armplan runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn compare_without_fast_downward_runs_the_native_cells_and_says_what_it_skipped() {
    let dir = scratch("fallback");
    let o = without_fast_downward(
        &dir,
        &[
            "compare",
            "--search",
            "astar(blind())",
            "domain.pddl",
            "one.pddl",
            "two.pddl",
        ],
    );
    let (out, err) = (text(&o.stdout), text(&o.stderr));
    assert_eq!(o.status.code(), Some(0), "stdout:\n{out}\nstderr:\n{err}");
    assert!(err.contains("skipping the fast-downward cells"), "{err}");
    assert!(err.contains("install-fast-downward.sh"), "{err}");
    let rows: Vec<&str> = out.lines().filter(|l| l.contains("| native |")).collect();
    assert_eq!(rows.len(), 2, "one native row per task:\n{out}");
    assert!(rows.iter().all(|r| r.contains("| yes |")), "{out}");
    assert!(!out.contains("| fast-downward |"), "{out}");
}

#[test]
fn compare_with_fast_downward_named_explicitly_fails_with_the_install_hint() {
    let dir = scratch("explicit");
    for backends in ["fast-downward", "native,fast-downward"] {
        let o = without_fast_downward(
            &dir,
            &["compare", "--backends", backends, "domain.pddl", "one.pddl"],
        );
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{backends}: {err}");
        assert!(err.contains("--backends fast-downward"), "{err}");
        assert!(err.contains("install-fast-downward.sh"), "{err}");
        assert!(o.stdout.is_empty(), "nothing ran: {}", text(&o.stdout));
    }
}

#[test]
fn plan_and_run_without_fast_downward_plan_natively_and_say_so() {
    let dir = scratch("plan");
    let o = without_fast_downward(
        &dir,
        &[
            "plan",
            "--backend",
            "fast-downward",
            "--search",
            "astar(blind())",
            "domain.pddl",
            "two.pddl",
        ],
    );
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        err.contains("planning with the native backend instead"),
        "{err}"
    );
    assert!(text(&o.stdout).contains("Solution found!"));

    let scenario = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/tower-of-hanoi.toml");
    let o = without_fast_downward(
        &dir,
        &["run", "--backend", "fast-downward", "--scenario", scenario],
    );
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(err.contains("armplan run: "), "{err}");
    assert!(
        err.contains("planning with the native backend instead"),
        "{err}"
    );
    assert!(
        text(&o.stdout).contains("planning with native"),
        "{}",
        text(&o.stdout)
    );
}

#[test]
fn compare_limits_take_the_suffixes_plan_takes() {
    let dir = scratch("limits");
    let run = |time: &str, memory: &str| {
        without_fast_downward(
            &dir,
            &[
                "compare",
                "--backends",
                "native",
                "--time-limit",
                time,
                "--memory-limit",
                memory,
                "domain.pddl",
                "one.pddl",
            ],
        )
    };
    let o = run("1m", "2G");
    assert_eq!(o.status.code(), Some(0), "stderr:\n{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("| yes |"), "{}", text(&o.stdout));
    let o = run("0", "512M");
    assert_ne!(o.status.code(), Some(0));
    assert!(
        text(&o.stderr).contains("--time-limit must be a positive number of seconds"),
        "{}",
        text(&o.stderr)
    );
    let o = run("30", "8X");
    assert_ne!(o.status.code(), Some(0));
    assert!(
        text(&o.stderr).contains("is not a whole number of megabytes"),
        "{}",
        text(&o.stderr)
    );
}
