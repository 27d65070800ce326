//! The committed technical report, `docs/report/report.pdf`, against its
//! template and its data.
//!
//! The PDF must have 5 to 8 pages and the assignment's nine section titles,
//! numbered in order (read with `pdftotext`, from poppler-utils; without it
//! the PDF tests skip with a `SKIPPED:` line, and fail when
//! `ARMPLAN_REQUIRE_PDFTOTEXT=1`, as `.ci/run` sets). Its tables must come
//! from data: the Typst source draws tables only through `data-table`, from
//! one CSV file of `docs/report/data/tables/` each, and every cell of those
//! files is in the PDF's text, so the committed PDF was compiled from the
//! committed data.

use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "../planners/tests/skip/mod.rs"]
mod skip;

/// The template's sections (assignment, section 6.3), in order.
const SECTIONS: [&str; 9] = [
    "Introduction",
    "System architecture",
    "PDDL modelling",
    "Implementation",
    "The graphical interface",
    "Tests and results",
    "Extensions",
    "Conclusion",
    "Appendices",
];

fn report_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/report")
}

/// The PDF's text, one string per page, or `None` when the test skips.
fn pdf_pages(test: &str) -> Option<Vec<String>> {
    if !skip::tool(
        test,
        "pdftotext",
        "poppler-utils",
        "ARMPLAN_REQUIRE_PDFTOTEXT",
    ) {
        return None;
    }
    let out = Command::new("pdftotext")
        .arg(report_dir().join("report.pdf"))
        .arg("-")
        .output()
        .expect("pdftotext runs");
    assert!(
        out.status.success(),
        "pdftotext failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).expect("pdftotext writes UTF-8");
    // pdftotext ends every page with a form feed.
    let mut pages: Vec<String> = text.split('\u{c}').map(str::to_string).collect();
    if pages.last().is_some_and(|p| p.trim().is_empty()) {
        pages.pop();
    }
    Some(pages)
}

/// Whitespace runs as single spaces, so a cell wrapped over two lines still
/// matches.
fn squeeze(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The fields of CSV text (RFC 4180: quoted fields may hold commas and
/// doubled quotes), row by row.
fn parse_csv(text: &str) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    for line in text.lines().filter(|l| !l.is_empty()) {
        let mut fields = Vec::new();
        let mut field = String::new();
        let mut quoted = false;
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match (c, quoted) {
                ('"', true) if chars.peek() == Some(&'"') => {
                    field.push('"');
                    chars.next();
                }
                ('"', _) => quoted = !quoted,
                (',', false) => fields.push(std::mem::take(&mut field)),
                (c, _) => field.push(c),
            }
        }
        fields.push(field);
        rows.push(fields);
    }
    rows
}

#[test]
fn csv_fields_are_split_at_unquoted_commas_only() {
    let rows = parse_csv("a,\"b, c\",\"say \"\"hi\"\"\"\n1,,3\n");
    assert_eq!(rows[0], ["a", "b, c", "say \"hi\""]);
    assert_eq!(rows[1], ["1", "", "3"]);
}

#[test]
fn the_report_has_five_to_eight_pages_and_the_template_sections_in_order() {
    let Some(pages) = pdf_pages("the report's pages and sections") else {
        return;
    };
    assert!(
        (5..=8).contains(&pages.len()),
        "report.pdf has {} pages; the assignment asks for 5 to 8",
        pages.len()
    );
    let text = squeeze(&pages.join(" "));
    let mut from = 0;
    for (i, title) in SECTIONS.iter().enumerate() {
        let heading = format!("{} {}", i + 1, title);
        match text[from..].find(&heading) {
            Some(at) => from += at + heading.len(),
            None => panic!("report.pdf has no heading `{heading}` after the previous section"),
        }
    }
}

/// The names given to `data-table("...")` in the report's Typst source.
fn tables_in_source(source: &str) -> Vec<String> {
    source
        .split("data-table(\"")
        .skip(1)
        .map(|rest| rest.split('"').next().unwrap_or_default().to_string())
        .collect()
}

#[test]
fn tables_are_drawn_only_from_data_files() {
    let dir = report_dir();
    let mut sources = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("docs/report exists") {
        let path = entry.expect("readable entry").path();
        if path.extension().is_some_and(|e| e == "typ") {
            let text = std::fs::read_to_string(&path).expect("readable source");
            sources.push((path, text));
        }
    }
    assert!(sources.len() >= 2, "report.typ and lib.typ");
    // `table(` is called once: in lib.typ's data-table, which prints the
    // cells of a CSV file. No table is written out in the source.
    let calls: Vec<&Path> = sources
        .iter()
        .flat_map(|(p, t)| {
            t.match_indices("table(")
                .filter(|(at, _)| !t[..*at].ends_with('-') && !t[..*at].ends_with('.'))
                .map(move |_| p.as_path())
        })
        .collect();
    assert_eq!(
        calls.len(),
        1,
        "table( is called outside data-table: {calls:?}"
    );
    assert!(calls[0].ends_with("lib.typ"));
    let used: Vec<String> = sources
        .iter()
        .flat_map(|(_, t)| tables_in_source(t))
        .collect();
    let mut files: Vec<String> = std::fs::read_dir(dir.join("data/tables"))
        .expect("docs/report/data/tables exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "csv"))
        .map(|p| {
            p.file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    files.sort();
    let mut shown = used.clone();
    shown.sort();
    shown.dedup();
    assert_eq!(
        shown, files,
        "every table file is shown, and every shown table has its file"
    );
}

#[test]
fn every_table_cell_is_in_the_pdf() {
    let Some(pages) = pdf_pages("the report's table cells") else {
        return;
    };
    let text = squeeze(&pages.join(" "));
    let dir = report_dir().join("data/tables");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dir).expect("docs/report/data/tables exists") {
        let path = entry.expect("readable entry").path();
        if path.extension().is_none_or(|e| e != "csv") {
            continue;
        }
        let csv = std::fs::read_to_string(&path).expect("readable table");
        for (line, row) in parse_csv(&csv).iter().enumerate() {
            for cell in row.iter().map(|c| squeeze(c)).filter(|c| !c.is_empty()) {
                assert!(
                    text.contains(&cell),
                    "{}:{}: `{cell}` is not in report.pdf: rebuild it with docs/report/build.sh --from-data",
                    path.display(),
                    line + 1
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 0, "the tables have cells");
}
