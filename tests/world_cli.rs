//! The robot-arm subcommands end to end: `run`, `extract`, `import` and
//! `generate`, through the real binary.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use workshop::pddl::export::problem_text;
use workshop::scenario::Scenario;

/// The repository's scenarios folder.
const SCENARIO_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");

fn armplan(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_armplan"))
        .args(args)
        .output()
        .unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("armplan-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn scenario(name: &str) -> String {
    format!("{SCENARIO_DIR}/{name}.toml")
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn run_plans_executes_and_reports_the_goal() {
    let o = armplan(&["run", "--scenario", &scenario("simple-stack")]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{}", stderr(&o));
    assert!(
        out.contains("plan: 4 steps, cost 4 (optimal), makespan 4 time steps"),
        "{out}"
    );
    assert!(
        out.contains("  t1  step   1  (pick-up arm1 block_b table1)"),
        "{out}"
    );
    assert!(
        out.contains("final arrangement:\n  table1: [block_c block_b block_a]\n"),
        "{out}"
    );
    assert!(out.ends_with("goal reached\n"), "{out}");
}

#[test]
fn run_shows_parallel_time_steps() {
    let o = armplan(&["run", "-s", &scenario("two-arms-two-towers")]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{out}");
    assert!(
        out.contains("plan: 12 steps, cost 12 (optimal), makespan 6 time steps"),
        "{out}"
    );
    // Every time step of the log has two steps: one per arm.
    let steps = out.lines().filter(|l| l.contains("  step ")).count();
    let time_steps = out
        .lines()
        .filter(|l| {
            let t = l.trim_start();
            t.starts_with('t')
                && t[1..].starts_with(|c: char| c.is_ascii_digit())
                && t.contains(" step ")
        })
        .count();
    assert_eq!((steps, time_steps), (12, 6), "{out}");
    // The chart: a header of six time steps, then one busy row per arm.
    let chart: Vec<&str> = out
        .lines()
        .skip_while(|l| *l != "schedule by arm:")
        .skip(1)
        .take(3)
        .collect();
    assert_eq!(chart[0].split_whitespace().count(), 6, "{out}");
    for arm in ["arm1", "arm2"] {
        let row = chart
            .iter()
            .find(|l| l.trim_start().starts_with(arm))
            .unwrap();
        assert!(
            !row.contains('.'),
            "{arm} waits in a schedule where both arms always work: {out}"
        );
    }
}

#[test]
fn impossible_goals_are_refused_before_any_search() {
    let dir = scratch("impossible");
    let text = std::fs::read_to_string(scenario("forbidden-zones"))
        .unwrap()
        .replace(
            "[goal]\n",
            "[goal]\nrelations = [\"block_glass on table2\"]\n",
        )
        .replace("towers = [{ zone = \"table3\", blocks = [\"block_crate\", \"block_c\", \"block_glass\"] }]\n", "");
    let file = dir.join("impossible.toml");
    std::fs::write(&file, text).unwrap();
    let o = armplan(&["run", "-s", path(&file)]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(1), "{out}{}", stderr(&o));
    assert!(
        out.contains("goal not reached: the goal is refused before planning: goal relation `block_glass on table2`: block_glass may not be placed on table2"),
        "{out}"
    );
    assert!(!out.contains("search:"), "no search may run: {out}");
}

#[test]
fn unsolvable_goals_are_reported_by_the_planner() {
    // table3 is reached by no arm, and block_b sits on block_a there: the
    // goal "block_a clear" passes the static checks but has no plan.
    let dir = scratch("unsolvable");
    let file = dir.join("stuck.toml");
    std::fs::write(
        &file,
        r#"name = "stuck"
[[zones]]
name = "table1"
[[zones]]
name = "table2"
[[zones]]
name = "table3"
stacks = [["block_a", "block_b"]]
[[arms]]
name = "arm1"
reach = ["table1", "table2"]
[[blocks]]
name = "block_a"
[[blocks]]
name = "block_b"
[goal]
relations = ["block_a clear"]
"#,
    )
    .unwrap();
    let o = armplan(&["run", "-s", path(&file)]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(1), "{out}{}", stderr(&o));
    assert!(out.contains("goal not reached: no plan exists"), "{out}");
}

#[test]
fn bad_inputs_are_errors_with_the_file_named() {
    let dir = scratch("bad");
    let file = dir.join("broken.toml");
    std::fs::write(&file, "name = \"x\"\n[[zones]]\nname = 3\n").unwrap();
    let o = armplan(&["run", "-s", path(&file)]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.starts_with("armplan: cannot load the scenario: "),
        "{err}"
    );
    assert!(err.contains("broken.toml"), "{err}");
    assert!(err.contains("line 3"), "{err}");
    let o = armplan(&[
        "run",
        "-s",
        &scenario("simple-stack"),
        "--search",
        "astar(lmcut(",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("invalid search configuration"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn extract_then_import_gives_the_scenario_back() {
    let dir = scratch("roundtrip");
    let pddl = dir.join("problem.pddl");
    let toml = dir.join("back.toml");
    let o = armplan(&[
        "extract",
        "--scenario",
        &scenario("fragile-blocks"),
        "-o",
        path(&pddl),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = Scenario::load(scenario("fragile-blocks")).unwrap();
    assert_eq!(
        std::fs::read_to_string(&pddl).unwrap(),
        problem_text(&s.world, &s.goal, &s.name)
    );
    let o = armplan(&["import", path(&pddl), "-o", path(&toml)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let back = Scenario::load(&toml).unwrap();
    assert_eq!(back.world.all_stacks(), s.world.all_stacks());
    assert_eq!(back.goal.normalized(), s.goal.normalized());
    // Only the two files are left: the writes went through temporary files.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    // Without -o, the text goes to stdout.
    let o = armplan(&["extract", "-s", &scenario("fragile-blocks")]);
    assert_eq!(stdout(&o), std::fs::read_to_string(&pddl).unwrap());
}

#[test]
fn import_refuses_problems_the_simulation_cannot_hold() {
    let dir = scratch("import-bad");
    let file = dir.join("p.pddl");
    std::fs::write(
        &file,
        "(define (problem p) (:domain robot-arm-workshop)
          (:objects arm1 - arm a - block t1 - location)
          (:init (arm-empty arm1) (on-table a) (clear a) (= (move-cost a) 1))
          (:goal (clear a)))",
    )
    .unwrap();
    let o = armplan(&["import", path(&file)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("a is on the table but (at a ...) is missing"),
        "{}",
        stderr(&o)
    );
    std::fs::write(
        &file,
        "(define (problem p) (:domain robot-arm-workshop) (:objects x - thing))",
    )
    .unwrap();
    let o = armplan(&["import", path(&file)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("p.pddl:1:"), "{}", stderr(&o));
}

#[test]
fn generate_writes_reproducible_solvable_scenarios() {
    let dir = scratch("generate");
    let a = dir.join("a.toml");
    let b = dir.join("b.toml");
    for f in [&a, &b] {
        let o = armplan(&[
            "generate",
            "--blocks",
            "7",
            "--arms",
            "2",
            "--zones",
            "4",
            "--seed",
            "11",
            "-o",
            path(f),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let text = std::fs::read_to_string(&a).unwrap();
    assert_eq!(text, std::fs::read_to_string(&b).unwrap());
    let s = Scenario::load(&a).unwrap();
    assert_eq!(s.workspace().blocks().len(), 7);
    assert_eq!(s.workspace().zones().len(), 4);
    let o = armplan(&[
        "run",
        "-s",
        path(&a),
        "--search",
        "lazy_greedy([ff()], preferred=[ff()])",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let o = armplan(&["generate", "--zones", "9"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--zones must be between 1 and 8, not 9"));
}

/// `armplan generate` with the model's features: each option (and all of
/// them together) writes a scenario that loads with the feature, records
/// the options in its header, and `armplan run` plans it to its goal.
#[test]
fn generate_takes_the_model_features() {
    let dir = scratch("generate-features");
    let cases: [(&str, &[&str]); 5] = [
        (
            "grippers",
            &["--two-grippers", "1", "--small-fraction", "0.5"],
        ),
        ("slots", &["--slots", "1"]),
        ("travel", &["--travel"]),
        ("rail", &["--rail", "main"]),
        (
            "all",
            &[
                "--two-grippers",
                "2",
                "--small-fraction",
                "0.5",
                "--slots",
                "2",
                "--travel",
                "--rail",
                "main",
            ],
        ),
    ];
    for (name, options) in cases {
        let file = dir.join(format!("{name}.toml"));
        let mut args = vec![
            "generate", "--blocks", "3", "--arms", "2", "--zones", "3", "--seed", "5",
        ];
        args.extend_from_slice(options);
        args.extend_from_slice(&["-o", path(&file)]);
        let o = armplan(&args);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let text = std::fs::read_to_string(&file).unwrap();
        assert!(
            text.lines().next().unwrap().contains(&options.join(" ")),
            "{text}"
        );
        let s = Scenario::load(&file).unwrap();
        let ws = s.workspace();
        assert_eq!(
            ws.has_two_grippers(),
            options.contains(&"--two-grippers"),
            "{name}"
        );
        assert_eq!(ws.has_slots(), options.contains(&"--slots"), "{name}");
        assert_eq!(ws.has_travel(), options.contains(&"--travel"), "{name}");
        assert_eq!(
            ws.rails().len(),
            usize::from(options.contains(&"--rail")),
            "{name}"
        );
        let o = armplan(&["run", "-s", path(&file), "--search", "astar(lmcut())"]);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stdout(&o));
    }
    let o = armplan(&["generate", "--arms", "4", "--zones", "3", "--rail", "main"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--rail puts 4 arms on one rail over 3 zones"),
        "{}",
        stderr(&o)
    );
    let o = armplan(&["generate", "--two-grippers", "3", "--arms", "2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--two-grippers 3 asks for more two-gripper arms than the 2 arms"));
}

/// No line of an error message appears twice: an error that includes its
/// cause's message in its own does not also report the cause as its
/// source (the CLI prints the whole chain).
#[test]
fn each_error_line_is_printed_once() {
    let dir = scratch("once");
    let bad_pddl = dir.join("bad.pddl");
    std::fs::write(
        &bad_pddl,
        "(define (problem p) (:domain robot-arm-workshop)\n  (:objects arm1 - arm a - thing))\n",
    )
    .unwrap();
    let bad_toml = dir.join("bad.toml");
    std::fs::write(&bad_toml, "name = \"x\"\n[[zones]]\nname = 3\n").unwrap();
    let runs: [&[&str]; 4] = [
        &["import", path(&bad_pddl)],
        &["run", "-s", path(&bad_toml)],
        &["extract", "-s", path(&bad_toml)],
        &[
            "plan",
            concat!(env!("CARGO_MANIFEST_DIR"), "/domain.pddl"),
            path(&bad_pddl),
            "--search",
            "astar(lmcut())",
        ],
    ];
    for args in runs {
        let o = armplan(args);
        let err = stderr(&o);
        assert_ne!(o.status.code(), Some(0), "{args:?}: {err}");
        let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
        assert!(!lines.is_empty(), "{args:?}: no error printed");
        for (i, l) in lines.iter().enumerate() {
            assert!(
                !lines[..i].contains(l),
                "{args:?}: `{l}` is printed more than once:\n{err}"
            );
        }
    }
}

/// The test data folder.
fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn import_reads_the_assignment_problem_with_a_notice() {
    let dir = scratch("assignment-import");
    let toml = dir.join("a.toml");
    let o = armplan(&[
        "import",
        &data("assignment_problem.pddl"),
        "-o",
        path(&toml),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.starts_with(
            "armplan import: note: the problem is for the assignment's domain `blocks-world`"
        ),
        "{err}"
    );
    assert!(err.contains("every arm reaches every zone"), "{err}");
    assert!(err.contains("no arm can stack onto a held block"), "{err}");
    let s = Scenario::load(&toml).unwrap();
    assert_eq!(
        s.world.to_string(),
        "table1: [block_b block_a] [block_c]\ntable2: [block_e block_d]\ntable3: -\narm1: empty\n"
    );
    let goal: Vec<String> = s
        .goal
        .relations
        .iter()
        .map(|r| r.describe(s.workspace()))
        .collect();
    assert_eq!(
        goal,
        [
            "block_e on table3",
            "block_d on block_e",
            "block_c on block_d",
            "block_b on block_c",
            "block_a on block_b"
        ]
    );
    // The imported scenario plans like any other: 14 moves is optimal
    // (Fast Downward's astar(lmcut()) on the assignment's domain agrees).
    let o = armplan(&["run", "-s", path(&toml)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("plan: 14 steps, cost 14 (optimal)"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn run_executes_fast_downwards_plan_for_the_assignment_domain() {
    // The problem file is imported on the fly; the plan's 3-argument
    // stack/unstack steps get their zones from the state.
    let o = armplan(&[
        "run",
        "-s",
        &data("assignment_problem.pddl"),
        "--plan",
        &data("assignment_problem.plan"),
    ]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{}", stderr(&o));
    assert!(
        out.contains("(14 steps)\nplan: 14 steps, cost 14, makespan 14 time steps (the shortest schedule of this plan; greedy: 14)\n"),
        "{out}"
    );
    assert!(
        out.contains("  t2  step   2  (stack arm1 block_d block_a table1)"),
        "{out}"
    );
    assert!(
        out.contains(" t14  step  14  (stack arm1 block_a block_b table3)"),
        "{out}"
    );
    assert!(
        out.ends_with(
            "  table3: [block_e block_d block_c block_b block_a]\n  arm1: empty\ngoal reached\n"
        ),
        "{out}"
    );
}

#[test]
fn the_plan_that_exploits_the_sample_domains_clear_bug_is_refused() {
    let o = armplan(&[
        "run",
        "-s",
        &data("assignment_problem_two_arms.pddl"),
        "--plan",
        &data("assignment_two_arms.plan"),
    ]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(1), "{out}{}", stderr(&o));
    assert!(
        out.contains("plan refused: step 3 (stack arm1 block_d block_e): precondition (clear block_e) is false: block_e is held by arm2\n"),
        "{out}"
    );
    // Nothing moved.
    assert!(
        out.contains(
            "  table1: [block_b block_a] [block_c]\n  table2: [block_e block_d]\n  table3: -\n"
        ),
        "{out}"
    );
    assert!(
        out.ends_with("goal not reached: the plan was refused\n"),
        "{out}"
    );
}

#[test]
fn run_executes_plan_files_in_our_form_and_reports_bad_ones() {
    let dir = scratch("plan-files");
    let good = dir.join("sas_plan");
    std::fs::write(
        &good,
        "(pick-up arm1 block_b table1)\n(stack arm1 block_b block_c table1)\n\
         (pick-up arm1 block_a table1)\n(stack arm1 block_a block_b table1)\n; cost = 4 (general cost)\n",
    )
    .unwrap();
    let o = armplan(&[
        "run",
        "-s",
        &scenario("simple-stack"),
        "--plan",
        path(&good),
    ]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{out}{}", stderr(&o));
    assert!(
        out.contains("plan: 4 steps, cost 4, makespan 4 time steps (the shortest schedule of this plan; greedy: 4)\n"),
        "{out}"
    );
    assert!(out.ends_with("final arrangement:\n  table1: [block_c block_b block_a]\n  table2: -\n  table3: -\n  arm1: empty\ngoal reached\n"), "{out}");
    // A step that does not apply: the first one, with the false atom.
    let bad = dir.join("bad.plan");
    std::fs::write(
        &bad,
        "(pick-up arm1 block_b table1)\n(pick-up arm1 block_a table1)\n",
    )
    .unwrap();
    let o = armplan(&["run", "-s", &scenario("simple-stack"), "--plan", path(&bad)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("plan refused: step 2 (pick-up arm1 block_a table1): precondition (arm-empty arm1) is false: arm1 is already holding block_b\n"),
        "{}",
        stdout(&o)
    );
    // A plan that executes but stops short of the goal: an outcome.
    std::fs::write(&bad, "(pick-up arm1 block_b table1)\n").unwrap();
    let o = armplan(&["run", "-s", &scenario("simple-stack"), "--plan", path(&bad)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stdout(&o).contains("goal not reached: "), "{}", stdout(&o));
    // An unreadable plan: an error naming file, line and column.
    std::fs::write(
        &bad,
        "(pick-up arm1 block_b table1)\n(pick-up arm1 block_z table1)\n",
    )
    .unwrap();
    let o = armplan(&["run", "-s", &scenario("simple-stack"), "--plan", path(&bad)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("bad.plan:2:15: unknown object `block_z`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn run_can_minimise_the_makespan_instead_of_the_cost() {
    let by_cost = armplan(&["run", "-s", &scenario("action-costs")]);
    let cost_out = stdout(&by_cost);
    assert!(
        cost_out.contains("plan: 6 steps, cost 24 (optimal), makespan 6 time steps"),
        "{cost_out}"
    );
    let o = armplan(&[
        "run",
        "-s",
        &scenario("action-costs"),
        "--objective",
        "makespan",
    ]);
    let out = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{out}");
    // Two arms working in parallel on dearer moves: shorter, costlier.
    assert!(out.contains("planning for makespan"), "{out}");
    assert!(
        out.contains("makespan 4 time steps (makespan-optimal)"),
        "{out}"
    );
    assert!(out.ends_with("goal reached\n"), "{out}");
}
