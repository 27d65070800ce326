//! The parser on hostile and mutated input: it returns `Ok` or `Err`, never
//! panics or overflows the stack; and on every `.pddl` file of the
//! repository, `parse(print(ast)) == ast`.

mod skip;

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use proptest::prelude::*;

use planners::pddl::diagnostic::DiagnosticKind;
use planners::pddl::{
    is_domain_text, parse_domain, parse_problem, parse_task, print_domain, print_problem,
};

fn repo_root() -> PathBuf {
    // The crate lives in `planners/` of the workspace.
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

fn good_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/pddl/good")
}

/// Every `.pddl` file under `dir`, skipping build output and hidden folders.
fn pddl_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        let name = e.file_name().to_string_lossy().into_owned();
        if p.is_dir() {
            if name != "target" && !name.starts_with('.') {
                pddl_files(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "pddl") {
            out.push(p);
        }
    }
}

/// The `(domain, problem)` pairs of `good/`.
fn good_tasks() -> Vec<(String, String)> {
    let mut v = Vec::new();
    let mut dirs: Vec<PathBuf> = fs::read_dir(good_dir())
        .expect("good/ folder")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    for d in dirs {
        let dt = fs::read_to_string(d.join("domain.pddl")).expect("good domain");
        let pt = fs::read_to_string(d.join("problem.pddl")).expect("good problem");
        v.push((dt, pt));
    }
    v
}

/// Checks `parse(print(ast)) == ast` for one file that parses; returns
/// whether it was a domain.
fn round_trip(text: &str, name: &str) -> Result<(), String> {
    if is_domain_text(text) {
        let d = parse_domain(text, name).map_err(|e| e.to_string())?;
        let printed = print_domain(&d);
        let again = parse_domain(&printed, "printed").map_err(|e| format!("{e}\n{printed}"))?;
        if again != d {
            return Err(format!("domain {name} changed in the round trip"));
        }
    } else {
        let p = parse_problem(text, name).map_err(|e| e.to_string())?;
        let printed = print_problem(&p);
        let again = parse_problem(&printed, "printed").map_err(|e| format!("{e}\n{printed}"))?;
        if again != p {
            return Err(format!("problem {name} changed in the round trip"));
        }
    }
    Ok(())
}

#[test]
fn every_good_pddl_file_in_the_repository_round_trips() {
    let mut files = Vec::new();
    pddl_files(&repo_root(), &mut files);
    files.sort();
    let mut checked = 0;
    for f in &files {
        // bad/ holds inputs that must fail; they are the golden tests' job.
        if f.components().any(|c| c.as_os_str() == "bad") {
            continue;
        }
        // Latin-1 in comments is accepted (tests/data/bytes/).
        let bytes = fs::read(f).expect("readable file");
        let text = planners::pddl::text::decode(&bytes, &f.display().to_string(), Some(b';'))
            .unwrap_or_else(|e| panic!("{e}"));
        round_trip(&text, &f.display().to_string()).unwrap_or_else(|e| panic!("{e}"));
        checked += 1;
    }
    assert!(checked >= 8, "only {checked} .pddl files found");
}

#[test]
fn good_tasks_pass_the_checks() {
    let tasks = good_tasks();
    assert_eq!(tasks.len(), 4);
    for (d, p) in &tasks {
        parse_task(planners::PddlText {
            domain: d,
            domain_file: "domain.pddl",
            problem: p,
            problem_file: "problem.pddl",
        })
        .unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn empty_and_blank_input_is_a_syntax_error() {
    for text in ["", "   \n\t", "; only a comment"] {
        let e = parse_domain(text, "e").unwrap_err();
        assert_eq!(e.kind, DiagnosticKind::Syntax);
        let e = parse_problem(text, "e").unwrap_err();
        assert_eq!(e.kind, DiagnosticKind::Syntax);
    }
}

#[test]
fn hundreds_of_thousands_of_nested_parentheses() {
    for text in [
        "(".repeat(300_000),
        format!("{}{}", "(".repeat(300_000), ")".repeat(300_000)),
        format!(
            "(define (domain d) (:action a :parameters () :precondition {}",
            "(and ".repeat(300_000)
        ),
    ] {
        let e = parse_domain(&text, "deep").unwrap_err();
        assert_eq!(e.message, "nesting deeper than 256 levels");
        assert_eq!(
            parse_problem(&text, "deep").unwrap_err().kind,
            DiagnosticKind::Syntax
        );
        assert_eq!(is_domain_text(&text), text.starts_with("(define"));
    }
}

#[test]
fn binary_garbage_is_an_error() {
    // A fixed pseudo-random byte sequence (xorshift), read as text the way
    // the CLI reads a file it cannot trust.
    let mut x: u32 = 2_463_534_242;
    let bytes: Vec<u8> = (0..100_000)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            (x >> 24) as u8
        })
        .collect();
    let text = String::from_utf8_lossy(&bytes);
    assert!(parse_domain(&text, "garbage").is_err());
    assert!(parse_problem(&text, "garbage").is_err());
    let mut with_header = String::from("(define (domain d) ");
    with_header.push_str(&text);
    assert!(parse_domain(&with_header, "garbage").is_err());
}

#[test]
fn every_truncation_of_a_good_domain_is_handled() {
    let (domain, problem) = &good_tasks()[2];
    for text in [domain, problem] {
        for cut in (0..text.len()).filter(|&i| text.is_char_boundary(i)) {
            let t = &text[..cut];
            // A prefix may only parse if what was cut was trailing space
            // or comment.
            if let Ok(d) = parse_domain(t, "cut") {
                assert_eq!(d, parse_domain(text, "full").expect("good domain"));
            }
            let _ = parse_problem(t, "cut");
        }
    }
}

/// A problem of the costs domain with `n` blocks in a tower: one `on`, one
/// `clear`, one cost per block.
fn big_problem(n: usize) -> String {
    let mut s = String::from("(define (problem big) (:domain blocks-costs)\n(:objects");
    for i in 0..n {
        s.push_str(&format!(" b{i}"));
    }
    s.push_str(" - block)\n(:init (handempty) (= (total-cost) 0)\n");
    for i in 0..n {
        if i + 1 < n {
            s.push_str(&format!("(on b{i} b{})\n", i + 1));
        } else {
            s.push_str(&format!("(ontable b{i})\n"));
        }
        s.push_str(&format!("(clear b{i}) (= (move-cost b{i}) {})\n", i % 7));
    }
    s.push_str(")\n(:goal (and (on b1 b0)))\n(:metric minimize (total-cost)))\n");
    s
}

#[test]
fn a_file_of_many_megabytes_parses() {
    // 70 000 blocks give 210 000 init entries, about 5 MB of text.
    let text = big_problem(70_000);
    assert!(text.len() > 4_000_000);
    let domain = fs::read_to_string(good_dir().join("costs/domain.pddl")).expect("domain");
    let (_, p) = parse_task(planners::PddlText {
        domain: &domain,
        domain_file: "domain.pddl",
        problem: &text,
        problem_file: "big.pddl",
    })
    .unwrap();
    assert_eq!(p.init.len(), 2 + 3 * 70_000);
    assert_eq!(p.objects.len(), 70_000);
}

/// One edit of a text: flip a byte, delete a range, duplicate a range, or
/// truncate. Positions are fractions of the length so that one strategy
/// fits every file.
#[derive(Clone, Debug)]
enum Edit {
    Flip(f64, u8),
    Delete(f64, usize),
    Duplicate(f64, usize),
    Truncate(f64),
}

fn edit_strategy() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (0.0..1.0f64, any::<u8>()).prop_map(|(p, b)| Edit::Flip(p, b)),
        (0.0..1.0f64, 1..40usize).prop_map(|(p, n)| Edit::Delete(p, n)),
        (0.0..1.0f64, 1..60usize).prop_map(|(p, n)| Edit::Duplicate(p, n)),
        (0.0..1.0f64).prop_map(Edit::Truncate),
    ]
}

fn apply(bytes: &mut Vec<u8>, e: &Edit) {
    let at = |p: f64, len: usize| ((p * len as f64) as usize).min(len);
    match *e {
        Edit::Flip(p, b) => {
            if !bytes.is_empty() {
                let i = at(p, bytes.len() - 1);
                bytes[i] ^= b;
            }
        }
        Edit::Delete(p, n) => {
            let i = at(p, bytes.len());
            let j = (i + n).min(bytes.len());
            bytes.drain(i..j);
        }
        Edit::Duplicate(p, n) => {
            let i = at(p, bytes.len());
            let j = (i + n).min(bytes.len());
            let copy: Vec<u8> = bytes[i..j].to_vec();
            bytes.splice(j..j, copy);
        }
        Edit::Truncate(p) => {
            let i = at(p, bytes.len());
            bytes.truncate(i);
        }
    }
}

/// The sources the mutations start from: the good tasks, plus the IPC tasks
/// (the first instance of each domain) when `ARMPLAN_IPC_DIR` is set. Read
/// once, not once per generated case.
fn seeds() -> &'static [(String, String)] {
    static SEEDS: OnceLock<Vec<(String, String)>> = OnceLock::new();
    SEEDS.get_or_init(read_seeds)
}

fn read_seeds() -> Vec<(String, String)> {
    let mut v = good_tasks();
    match skip::ipc_dir("pddl_robustness (IPC seeds)") {
        None => {}
        Some(root) => {
            let mut dirs: Vec<PathBuf> = fs::read_dir(root)
                .expect("IPC folder")
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.join("domain.pddl").is_file())
                .collect();
            dirs.sort();
            for d in dirs {
                let dt = fs::read_to_string(d.join("domain.pddl")).expect("IPC domain");
                let pt = fs::read_to_string(d.join("instances/instance-1.pddl"))
                    .expect("IPC instance-1");
                v.push((dt, pt));
            }
        }
    }
    v
}

/// Runs every entry point on a mutated text; a parse that succeeds must
/// also round-trip through the printer.
fn exercise(domain: &str, problem: &str) {
    let _ = is_domain_text(domain);
    let _ = is_domain_text(problem);
    let d = parse_domain(domain, "d");
    let p = parse_problem(problem, "p");
    let _ = parse_task(planners::PddlText {
        domain,
        domain_file: "d",
        problem,
        problem_file: "p",
    });
    if let Ok(d) = &d {
        let again = parse_domain(&print_domain(d), "printed");
        assert_eq!(again.as_ref().ok(), Some(d), "domain round trip");
    }
    if let Ok(p) = &p {
        let again = parse_problem(&print_problem(p), "printed");
        assert_eq!(again.as_ref().ok(), Some(p), "problem round trip");
        if let Ok(d) = parse_domain(domain, "d") {
            let _ = planners::pddl::check_problem(&d, p, problem, "p");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn mutated_pddl_never_panics(
        seed in any::<prop::sample::Index>(),
        edit_domain in any::<bool>(),
        edits in prop::collection::vec(edit_strategy(), 1..6),
    ) {
        let all = seeds();
        let (domain, problem) = &all[seed.index(all.len())];
        let mut bytes = if edit_domain { domain.clone() } else { problem.clone() }.into_bytes();
        for e in &edits {
            apply(&mut bytes, e);
        }
        let mutated = String::from_utf8_lossy(&bytes).into_owned();
        if edit_domain {
            exercise(&mutated, problem);
        } else {
            exercise(domain, &mutated);
        }
    }
}

/// A chain of 20 000 types and an action with 20 000 parameters: the checks
/// answer subtype and scope questions without walking the chain or the
/// parameter list, and still give the right verdicts at both ends.
#[test]
fn deep_type_chains_and_wide_actions() {
    const N: usize = 20_000;
    let mut d = String::from("(define (domain chain) (:requirements :typing)\n(:types");
    for i in 1..N {
        d.push_str(&format!(" t{i} - t{}", i - 1));
    }
    d.push_str(" t0)\n(:predicates (top ?x - t0) (bottom ?x - t");
    d.push_str(&format!("{})", N - 1));
    d.push_str(")\n(:action wide :parameters (");
    for i in 0..N {
        d.push_str(&format!(" ?v{i}"));
    }
    d.push_str(") :precondition (and");
    for i in 0..N {
        d.push_str(&format!(" (top ?v{i})"));
    }
    d.push_str(")))\n");
    let domain = parse_domain(&d, "chain.pddl").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(domain.types.len(), N);
    let problem = |facts: &str| {
        format!(
            "(define (problem p) (:domain chain) (:objects deep - t{} high - t0) (:init {facts}) (:goal (and)))",
            N - 1
        )
    };
    parse_task(planners::PddlText {
        domain: &d,
        domain_file: "chain.pddl",
        problem: &problem("(top deep) (bottom deep)"),
        problem_file: "p",
    })
    .unwrap();
    let e = parse_task(planners::PddlText {
        domain: &d,
        domain_file: "chain.pddl",
        problem: &problem("(bottom high)"),
        problem_file: "p",
    })
    .unwrap_err();
    assert_eq!(e.kind, DiagnosticKind::TypeMismatch);
}
