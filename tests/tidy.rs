//! Tidy checks over the source tree, in the style of rust-analyzer's: rules
//! of the architecture that the compiler does not check by itself.
//!
//! - every Rust file of the three crates starts with a `//!` doc comment;
//! - the model crate (`workshop`) and the planner library (`planners`)
//!   depend on no GUI, CLI, plotting or progress-bar crate, and import none;
//! - nothing outside the binary prints: no `print!`, `println!`, `eprint!`
//!   or `eprintln!` in the two libraries' non-test code;
//! - no placeholder or debugging macro (`todo`, `unimplemented`, `dbg`)
//!   anywhere, and no `.unwrap()`
//!   outside tests;
//! - every Rust file of the three crates is named in `ARCHITECTURE.md`'s
//!   code map (see [`names_file`]);
//! - no function outside tests is longer than [`MAX_FUNCTION_LINES`].
//!
//! Test code (a `#[cfg(test)] mod NAME { ... }` block, a `tests.rs` file
//! that a `#[cfg(test)] mod tests;` declares, and the libraries'
//! `test_support` modules) is exempt from the printing and `unwrap` rules.

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The crates whose sources are checked, with whether the crate may print.
const CRATES: [(&str, bool); 3] = [
    ("src", true),
    ("workshop/src", false),
    ("planners/src", false),
];

/// Crates the libraries must not depend on.
const APP_ONLY: [&str; 6] = [
    "macroquad",
    "clap",
    "plotters",
    "indicatif",
    "rayon",
    "ctrlc",
];

/// The longest function, in lines from `fn` to its closing brace, that a
/// reader is asked to hold in their head.
const MAX_FUNCTION_LINES: usize = 80;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .flatten()
        .map(|e| e.path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

fn files_of(krate: &str) -> Vec<PathBuf> {
    let mut files = Vec::new();
    rust_files(&Path::new(ROOT).join(krate), &mut files);
    assert!(!files.is_empty(), "no Rust file under {krate}");
    files
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The file's lines with their numbers, without `#[cfg(test)] mod` blocks.
fn non_test_lines(text: &str) -> Vec<(usize, &str)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let starts_test_module = lines[i].trim() == "#[cfg(test)]"
            && lines
                .get(i + 1)
                .is_some_and(|l| l.trim_start().starts_with("mod ") && l.trim_end().ends_with('{'));
        if starts_test_module {
            let indent = lines[i + 1].len() - lines[i + 1].trim_start().len();
            let close = format!("{}}}", " ".repeat(indent));
            i += 2;
            while i < lines.len() && lines[i].trim_end() != close {
                i += 1;
            }
            i += 1;
            continue;
        }
        out.push((i + 1, lines[i]));
        i += 1;
    }
    out
}

/// Whether the whole file is test code (see the module documentation).
fn is_test_file(p: &Path) -> bool {
    let under_test = |name: &str| {
        p.parent()
            .map(|d| d.join("mod.rs"))
            .and_then(|m| std::fs::read_to_string(m).ok())
            .is_some_and(|m| m.contains(&format!("#[cfg(test)]\nmod {name};")))
    };
    p.ends_with("test_support.rs") || (p.ends_with("tests.rs") && under_test("tests"))
}

/// Whether `line` calls a placeholder or debugging macro. The names are
/// joined at run time so that this file does not contain the calls it
/// looks for.
fn is_placeholder(line: &str) -> bool {
    ["todo", "unimplemented", "dbg"]
        .iter()
        .any(|m| uses(line, &format!("{m}!(")))
}

/// Whether `line` (code, not a comment) uses `token`.
fn uses(line: &str, token: &str) -> bool {
    let code = line.trim_start();
    !code.starts_with("//") && code.contains(token)
}

/// The functions of `lines` (numbered, as [`non_test_lines`] returns
/// them) longer than `max` lines: `(line, name, length)`. Code is as rustfmt writes it,
/// so a body ends at the first `}` line at the indentation of its `fn`.
fn long_functions(lines: &[(usize, &str)], max: usize) -> Vec<(usize, String, usize)> {
    let mut out = Vec::new();
    for (i, &(n, line)) in lines.iter().enumerate() {
        let code = line.trim_start();
        let indent = line.len() - code.len();
        let Some(name) = fn_name(code) else {
            continue;
        };
        // The signature ends at the first line that opens the body or ends
        // a bodiless declaration.
        let Some(open) = lines[i..]
            .iter()
            .position(|(_, l)| l.trim_end().ends_with('{') || l.trim_end().ends_with(';'))
        else {
            continue;
        };
        if lines[i + open].1.trim_end().ends_with(';')
            || lines[i + open].1.trim_end().ends_with('}')
        {
            continue;
        }
        let close = format!("{}}}", " ".repeat(indent));
        let Some(end) = lines[i + open..]
            .iter()
            .position(|(_, l)| l.trim_end() == close)
        else {
            continue;
        };
        let length = lines[i + open + end].0 - n + 1;
        if length > max {
            out.push((n, name, length));
        }
    }
    out
}

/// The name of the function that `code` (a trimmed line) declares, if any.
fn fn_name(code: &str) -> Option<String> {
    let mut words = code.split_whitespace();
    let mut word = words.next()?;
    while [
        "pub",
        "pub(crate)",
        "pub(super)",
        "const",
        "async",
        "unsafe",
        "extern",
    ]
    .contains(&word)
        || word.starts_with("pub(")
    {
        word = words.next()?;
    }
    if word != "fn" {
        return None;
    }
    let name: String = words
        .next()?
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    (!name.is_empty()).then_some(name)
}

/// The sections of a Markdown text: each heading line with the lines up to
/// the next heading.
fn sections(text: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for line in text.lines() {
        if line.starts_with('#') || out.is_empty() {
            out.push(String::new());
        }
        if let Some(last) = out.last_mut() {
            last.push_str(line);
            last.push('\n');
        }
    }
    out
}

/// Whether one of `sections` names `file`, a path such as
/// `workshop/src/pddl/import.rs`: a section holds the whole path, or the
/// path below the crate's `src/` in backticks (`` `pddl/import.rs` ``), or
/// it names the file's folder (`workshop/src/pddl/`, `` `pddl/` ``) and the
/// file by its name or module name in backticks (`` `import.rs` ``,
/// `` `import` ``); a folder's `mod.rs` is named with its folder.
fn names_file(sections: &[String], file: &str) -> bool {
    let Some(at) = file.find("src/") else {
        return false;
    };
    let (root, below) = file.split_at(at + "src/".len());
    let (folder, name) = below.rsplit_once('/').unwrap_or(("", below));
    let module = name.trim_end_matches(".rs");
    let mut folder_names = vec![format!("{root}{folder}/")];
    if folder.is_empty() {
        folder_names[0] = root.to_string();
    } else {
        folder_names.push(format!("`{folder}/`"));
        if let Some((_, last)) = folder.rsplit_once('/') {
            folder_names.push(format!("`{last}/`"));
        }
    }
    sections.iter().any(|s| {
        if s.contains(file) || s.contains(&format!("`{below}`")) {
            return true;
        }
        folder_names.iter().any(|f| s.contains(f.as_str()))
            && ((name == "mod.rs" && !folder.is_empty())
                || s.contains(&format!("`{name}`"))
                || s.contains(&format!("`{module}`")))
    })
}

fn relative(p: &Path) -> String {
    p.strip_prefix(ROOT).unwrap_or(p).display().to_string()
}

#[test]
fn every_file_is_in_the_code_map() {
    let map = sections(&read(&Path::new(ROOT).join("ARCHITECTURE.md")));
    let mut missing = Vec::new();
    for (krate, _) in CRATES {
        for f in files_of(krate) {
            let file = relative(&f);
            if !names_file(&map, &file) {
                missing.push(file);
            }
        }
    }
    assert!(
        missing.is_empty(),
        "files ARCHITECTURE.md's code map does not name (give each a one-line purpose): {missing:#?}"
    );
}

#[test]
fn the_code_map_check_reads_paths_folders_and_names() {
    let map = sections(
        "# Map\n## `planners/src/search/` (`eager`)\n`lazy.rs`: lazy.\n## Model\n`pddl/import.rs` and `workshop/src/lib.rs`\n",
    );
    for named in [
        "planners/src/search/eager.rs",
        "planners/src/search/lazy.rs",
        "planners/src/search/mod.rs",
        "workshop/src/pddl/import.rs",
        "workshop/src/lib.rs",
    ] {
        assert!(names_file(&map, named), "{named}");
    }
    for unnamed in [
        "planners/src/search/node.rs",
        "planners/src/heuristics/lazy.rs",
        "workshop/src/pddl/export.rs",
        "workshop/src/world/mod.rs",
    ] {
        assert!(!names_file(&map, unnamed), "{unnamed}");
    }
}

#[test]
fn every_module_has_a_doc_comment() {
    let mut missing = Vec::new();
    for (krate, _) in CRATES {
        for f in files_of(krate) {
            if !read(&f).starts_with("//!") {
                missing.push(relative(&f));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "files without a `//!` module doc: {missing:?}"
    );
}

#[test]
fn the_libraries_depend_on_no_application_crate() {
    for manifest in ["workshop/Cargo.toml", "planners/Cargo.toml"] {
        let text = read(&Path::new(ROOT).join(manifest));
        for dep in APP_ONLY {
            let declared = text.lines().any(|l| {
                l.trim_start().starts_with(&format!("{dep} "))
                    || l.trim_start().starts_with(&format!("{dep}="))
            });
            assert!(!declared, "{manifest} depends on {dep}");
        }
    }
    let mut found = Vec::new();
    for krate in ["workshop/src", "planners/src"] {
        for f in files_of(krate) {
            let text = read(&f);
            for (n, line) in non_test_lines(&text) {
                for dep in APP_ONLY {
                    if uses(line, &format!("{dep}::")) {
                        found.push(format!("{}:{n}: {}", relative(&f), line.trim()));
                    }
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "application crates used by a library: {found:#?}"
    );
}

#[test]
fn only_the_binary_prints() {
    let mut found = Vec::new();
    for (krate, may_print) in CRATES {
        if may_print {
            continue;
        }
        for f in files_of(krate) {
            if is_test_file(&f) {
                continue;
            }
            let text = read(&f);
            for (n, line) in non_test_lines(&text) {
                if ["print!(", "println!(", "eprint!(", "eprintln!("]
                    .iter()
                    .any(|m| uses(line, m))
                {
                    found.push(format!("{}:{n}: {}", relative(&f), line.trim()));
                }
            }
        }
    }
    assert!(found.is_empty(), "printing outside the binary: {found:#?}");
}

#[test]
fn no_placeholders_and_no_unwrap_outside_tests() {
    let mut found = Vec::new();
    for (krate, _) in CRATES {
        for f in files_of(krate) {
            let text = read(&f);
            for (n, line) in text.lines().enumerate() {
                if is_placeholder(line) {
                    found.push(format!("{}:{}: {}", relative(&f), n + 1, line.trim()));
                }
            }
            if is_test_file(&f) {
                continue;
            }
            for (n, line) in non_test_lines(&text) {
                if uses(line, ".unwrap()") {
                    found.push(format!("{}:{n}: {}", relative(&f), line.trim()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "placeholders or unwrap outside tests: {found:#?}"
    );
}

#[test]
fn functions_are_short() {
    let mut found = Vec::new();
    for (krate, _) in CRATES {
        for f in files_of(krate) {
            if is_test_file(&f) {
                continue;
            }
            let text = read(&f);
            for (n, name, length) in long_functions(&non_test_lines(&text), MAX_FUNCTION_LINES) {
                found.push(format!("{}:{n}: fn {name}, {length} lines", relative(&f)));
            }
        }
    }
    assert!(
        found.is_empty(),
        "functions longer than {MAX_FUNCTION_LINES} lines (split them into named steps): {found:#?}"
    );
}

#[test]
fn long_functions_are_found_whatever_their_doc_comment_says() {
    let body = |name: &str, doc: &str| {
        let mut t = format!("{doc}pub(crate) fn {name}(\n    a: u32,\n) -> u32 {{\n");
        t += &"    a;\n".repeat(5);
        t += "}\n";
        t
    };
    let text = body("long", "/// Adds.\n")
        + &body("kernel", "/// One loop, kept whole.\n#[inline]\n")
        + "fn short() {}\ntrait T {\n    fn decl(&self);\n}\n";
    let lines: Vec<(usize, &str)> = text.lines().enumerate().map(|(i, l)| (i + 1, l)).collect();
    assert_eq!(
        long_functions(&lines, 8),
        [(2, "long".to_string(), 9), (13, "kernel".to_string(), 9)]
    );
    assert!(long_functions(&lines, 9).is_empty());
    assert_eq!(fn_name("pub(crate) const fn x<T>()"), Some("x".to_string()));
    assert_eq!(fn_name("let f = 1;"), None);
}

#[test]
fn the_test_module_filter_drops_exactly_the_test_module() {
    let text =
        "//! doc\nfn a() {}\n#[cfg(test)]\nmod tests {\n    fn b() { x.unwrap() }\n}\nfn c() {}\n";
    let kept: Vec<&str> = non_test_lines(text).into_iter().map(|(_, l)| l).collect();
    assert_eq!(kept, ["//! doc", "fn a() {}", "fn c() {}"]);
}

#[test]
fn placeholders_are_recognised_in_code_but_not_in_comments() {
    let call = |m: &str| format!("    let x = {m}!(\"later\");");
    assert!(is_placeholder(&call("todo")));
    assert!(is_placeholder(&call("dbg")));
    assert!(!is_placeholder(&format!("    // {}", call("todo").trim())));
    assert!(!is_placeholder("    let todo = 1;"));
}
