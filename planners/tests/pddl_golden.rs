//! Golden tests for PDDL diagnostics.
//!
//! Every `tests/data/pddl/bad/NAME.pddl` must fail with exactly the rendered
//! diagnostic (headline, source line, caret line) stored in `NAME.expected`.
//! A file whose first line is `; against: PATH` is a problem, checked with
//! `parse_task` against the domain at PATH (relative to `bad/`); any other
//! file is read with `parse_domain`. Diagnostics name the file by its bare
//! name, so the expected text does not depend on where the tests run.
//!
//! `ARMPLAN_BLESS=1` rewrites the `.expected` files from the current output
//! (review the diff before committing it).

use std::fs;
use std::path::{Path, PathBuf};

use planners::pddl::{parse_domain, parse_task};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/pddl")
}

fn bare_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The rendered diagnostic for one bad input, or a note that it parsed.
fn diagnose(path: &Path) -> String {
    let text = fs::read_to_string(path).expect("readable test input");
    let name = bare_name(path);
    let against = text
        .lines()
        .next()
        .and_then(|l| l.strip_prefix("; against: "))
        .map(|p| path.parent().expect("file in a folder").join(p.trim()));
    let result = match against {
        Some(domain_path) => {
            let dtext = fs::read_to_string(&domain_path)
                .unwrap_or_else(|e| panic!("{}: {e}", domain_path.display()));
            parse_task(planners::PddlText {
                domain: &dtext,
                domain_file: "domain.pddl",
                problem: &text,
                problem_file: &name,
            })
            .map(|_| ())
        }
        None => parse_domain(&text, &name).map(|_| ()),
    };
    match result {
        Ok(()) => "<parsed without error>".to_string(),
        Err(d) => d.to_string(),
    }
}

#[test]
fn every_bad_input_gives_its_expected_diagnostic() {
    let dir = data().join("bad");
    let mut inputs: Vec<PathBuf> = fs::read_dir(&dir)
        .expect("bad/ folder")
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "pddl"))
        .collect();
    inputs.sort();
    assert!(inputs.len() >= 90, "only {} bad inputs", inputs.len());
    let bless = std::env::var_os("ARMPLAN_BLESS").is_some();
    let mut failures = Vec::new();
    for input in &inputs {
        let got = diagnose(input);
        let expected_path = input.with_extension("expected");
        if bless {
            fs::write(&expected_path, format!("{got}\n")).expect("writable expected file");
            continue;
        }
        let expected = fs::read_to_string(&expected_path)
            .unwrap_or_else(|_| panic!("missing {}", expected_path.display()));
        if got != expected.trim_end_matches('\n') {
            failures.push(format!(
                "{}:\n--- expected\n{}\n--- got\n{got}\n",
                bare_name(input),
                expected.trim_end_matches('\n')
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every `.expected` file belongs to an input, so none is silently unused.
#[test]
fn no_orphan_expected_files() {
    for e in fs::read_dir(data().join("bad")).expect("bad/ folder") {
        let p = e.expect("directory entry").path();
        if p.extension().is_some_and(|e| e == "expected") {
            assert!(
                p.with_extension("pddl").is_file(),
                "{} has no input",
                p.display()
            );
        }
    }
}
