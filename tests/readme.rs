//! Runs every console example of `README.md` and `scenarios/README.md` and
//! compares its output with what the README shows, so that a change of
//! behaviour fails here instead of leaving the documentation stale.
//!
//! A console example is a ```` ```console ```` block: lines starting with
//! `$ ` are commands (a trailing `\` continues one on the next line), the
//! lines up to the next command are its expected output, stdout and stderr
//! together, as a terminal shows them. The commands run one after another
//! through `bash` in one scratch folder per README (so `extract` can write
//! the `problem.pddl` that `plan` reads), where the repository's
//! `domain.pddl`, `scenarios/`, `tests/` and `planners/` are linked, with
//! the `armplan` under test first on `PATH`. `echo $?` works: each command
//! starts from the exit status of the one before.
//!
//! The comparison is snapbox's: `...` on a line of its own stands for any
//! lines (the README's trimmed outputs), `[..]` for any text within a line.
//! Timing and memory figures (`0.004171s`, `0.355 ms`, `5652 KB`, `7.3 MB`,
//! time ratios such as `2.26×`) are turned into `[..]` before comparing, so
//! the README can show real figures and every other character is checked.
//! snapbox rather than trycmd: trycmd runs one registered binary per line
//! and has no shell, while the README's examples are shell sessions (pipes
//! into `head`/`tail`, `echo $?`, `$ARMPLAN_IPC_DIR`), which readers can
//! paste as they are.
//!
//! An example that needs what the machine may lack skips with a `SKIPPED:`
//! line through the shared skip rules: the IPC tasks (`ARMPLAN_IPC_DIR`;
//! a failure with `ARMPLAN_REQUIRE_IPC=1`), Fast Downward
//! (`ARMPLAN_REQUIRE_FD=1`), Xvfb (`ARMPLAN_REQUIRE_GUI=1`). The examples
//! after a skipped one in the same README still run; none of them reads
//! what a skippable one writes. The Fast Downward installer's example is
//! never run (it creates a venv in the repository and downloads from PyPI);
//! [`NOT_RUN`] names it and the test checks that it is still there.

mod gui_support;
use gui_support::skip;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use snapbox::report::Palette;

/// Examples that are shown but not run, by their first command, with the
/// reason.
const NOT_RUN: &[(&str, &str)] = &[(
    "planners/install-fast-downward.sh",
    "it creates planners/.venv in the repository and downloads from PyPI",
)];

/// One console example: its commands, each with its expected output.
#[derive(Debug)]
struct Example {
    /// 1-based line of the opening fence.
    line: usize,
    commands: Vec<Step>,
}

#[derive(Debug)]
struct Step {
    /// 1-based line of the `$ ` line.
    line: usize,
    command: String,
    expected: String,
}

/// The console examples of a Markdown text, fences possibly indented (in a
/// list item).
fn examples(markdown: &str) -> Vec<Example> {
    let mut out = Vec::new();
    let lines: Vec<&str> = markdown.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let trimmed = lines[i].trim_start();
        let indent = lines[i].len() - trimmed.len();
        if trimmed != "```console" {
            i += 1;
            continue;
        }
        let fence_line = i + 1;
        let mut body = Vec::new();
        i += 1;
        while i < lines.len() && lines[i].trim() != "```" {
            let l = lines[i];
            let cut = l.len() - l.trim_start().len();
            body.push((i + 1, &l[cut.min(indent)..]));
            i += 1;
        }
        i += 1;
        out.push(Example {
            line: fence_line,
            commands: steps(&body),
        });
    }
    out
}

fn steps(body: &[(usize, &str)]) -> Vec<Step> {
    let mut steps: Vec<Step> = Vec::new();
    let mut continuing = false;
    for &(n, l) in body {
        if continuing {
            let step = steps.last_mut().expect("a command to continue");
            step.command.push('\n');
            step.command.push_str(l);
            continuing = l.ends_with('\\');
        } else if let Some(cmd) = l.strip_prefix("$ ") {
            steps.push(Step {
                line: n,
                command: cmd.to_string(),
                expected: String::new(),
            });
            continuing = cmd.ends_with('\\');
        } else if let Some(step) = steps.last_mut() {
            step.expected.push_str(l);
            step.expected.push('\n');
        }
    }
    steps
}

/// Replaces timing and memory figures by `[..]`: a number followed by
/// `s`, `ms`, `KB`, `MB` (with or without a space) or `×`, where the unit
/// ends the word.
fn redact_figures(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        let starts_number =
            chars[i].is_ascii_digit() && (i == 0 || !chars[i - 1].is_alphanumeric());
        if starts_number {
            let mut j = i;
            while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
                j += 1;
            }
            let mut k = j;
            if k < chars.len() && chars[k] == ' ' {
                k += 1;
            }
            let rest: String = chars[k..chars.len().min(k + 2)].iter().collect();
            let unit_len = ["ms", "KB", "MB", "s", "×"]
                .iter()
                .find(|u| rest.starts_with(**u))
                .map(|u| u.chars().count());
            if let Some(len) = unit_len {
                let end = k + len;
                let word_ends = end >= chars.len() || !chars[end].is_alphanumeric();
                if word_ends {
                    out.push_str("[..]");
                    i = end;
                    continue;
                }
            }
            out.extend(&chars[i..j]);
            i = j;
            continue;
        }
        out.push(chars[i]);
        i += 1;
    }
    out
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// What an example needs from the machine, or `None` when it can run.
fn missing(example: &Example) -> Option<String> {
    let text: String = example
        .commands
        .iter()
        .map(|s| s.command.as_str())
        .collect::<Vec<_>>()
        .join("\n");
    let name = format!("readme example at line {}", example.line);
    if text.contains("ARMPLAN_IPC_DIR") && skip::ipc_dir(&name).is_none() {
        return Some("ARMPLAN_IPC_DIR".into());
    }
    if text.contains("--backend fast-downward") && skip::fast_downward(&name).is_none() {
        return Some("fast downward".into());
    }
    if text.contains("xvfb-run") && !gui_support::gui_tools_present(&["xvfb-run", "Xvfb"]) {
        return Some("xvfb-run".into());
    }
    None
}

/// A scratch folder in which the README's relative paths resolve.
fn scratch(tag: &str) -> gui_support::Scratch {
    let dir = gui_support::Scratch::new(tag);
    for name in ["domain.pddl", "scenarios", "tests", "planners"] {
        std::os::unix::fs::symlink(root().join(name), dir.0.join(name)).expect("link into scratch");
    }
    dir
}

/// Runs `command` in `dir` after a command that exited with `status`;
/// returns its output (stdout and stderr merged) and exit status.
fn run(dir: &Path, command: &str, status: i32) -> (String, i32) {
    let bin = Path::new(env!("CARGO_BIN_EXE_armplan"))
        .parent()
        .expect("the binary's folder")
        .to_path_buf();
    let path = std::env::var_os("PATH").unwrap_or_default();
    let mut paths = vec![bin];
    paths.extend(std::env::split_paths(&path));
    let script = format!("(exit {status}); {{\n{command}\n}} 2>&1");
    let out = Command::new("bash")
        .arg("-c")
        .arg(&script)
        .current_dir(dir)
        .env("PATH", std::env::join_paths(paths).expect("PATH"))
        .env("NO_COLOR", "1")
        .stdin(Stdio::null())
        .output()
        .expect("run bash");
    let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
    text.push_str(&String::from_utf8_lossy(&out.stderr));
    (text, out.status.code().unwrap_or(-1))
}

/// Runs the examples of one README; returns the mismatches, each located.
fn check_readme(file: &str) -> Vec<String> {
    let path = root().join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
    let dir = scratch(&file.replace(['/', '.'], "-"));
    let root_text = root().display().to_string();
    let mut failures = Vec::new();
    let mut not_run_seen = Vec::new();
    for example in examples(&text) {
        let first = example.commands.first().map(|s| s.command.as_str());
        if let Some((cmd, why)) = NOT_RUN.iter().find(|(c, _)| Some(*c) == first) {
            eprintln!("{file}:{}: not run: `{cmd}`: {why}", example.line);
            not_run_seen.push(*cmd);
            continue;
        }
        if let Some(what) = missing(&example) {
            eprintln!("{file}:{}: example skipped: needs {what}", example.line);
            continue;
        }
        let mut status = 0;
        for step in &example.commands {
            let (actual, code) = run(&dir.0, &step.command, status);
            status = code;
            let expected = redact_figures(&step.expected).replace("/path/to/armplan", &root_text);
            if let Err(e) = snapbox::Assert::new().palette(Palette::plain()).try_eq(
                Some(&format!("{file}:{}", step.line)),
                actual.into(),
                expected.into(),
            ) {
                failures.push(format!("{file}:{}: `$ {}`\n{e}", step.line, step.command));
            }
        }
    }
    for (cmd, _) in NOT_RUN {
        if file == "README.md" {
            assert!(
                not_run_seen.contains(cmd),
                "NOT_RUN names `{cmd}`, which README.md no longer shows"
            );
        }
    }
    failures
}

#[test]
fn readme_console_examples_print_what_they_show() {
    let failures = check_readme("README.md");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn scenarios_readme_console_examples_print_what_they_show() {
    let failures = check_readme("scenarios/README.md");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn the_readme_has_console_examples_to_check() {
    let text = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    let found = examples(&text);
    assert!(found.len() >= 10, "only {} console examples", found.len());
    assert!(found.iter().all(|e| !e.commands.is_empty()));
    let text = std::fs::read_to_string(root().join("scenarios/README.md")).expect("README");
    assert!(
        !examples(&text).is_empty(),
        "scenarios/README.md has no console example"
    );
}

#[test]
fn examples_are_parsed_with_continuations_and_indented_fences() {
    let md = "text\n  ```console\n  $ armplan a \\\n      b\n  out 1\n  $ echo $?\n  0\n  ```\n";
    let ex = examples(md);
    assert_eq!(ex.len(), 1);
    assert_eq!(ex[0].line, 2);
    assert_eq!(ex[0].commands.len(), 2);
    assert_eq!(ex[0].commands[0].command, "armplan a \\\n    b");
    assert_eq!(ex[0].commands[0].expected, "out 1\n");
    assert_eq!(ex[0].commands[1].line, 6);
    assert_eq!(ex[0].commands[1].expected, "0\n");
}

#[test]
fn figures_are_redacted_and_counts_kept() {
    assert_eq!(
        redact_figures("Search time: 0.012746s\nPeak memory: 5652 KB"),
        "Search time: [..]\nPeak memory: [..]"
    );
    assert_eq!(
        redact_figures("plan found: 10 steps, cost 10, makespan 8 (0.03 s, 30 expanded)"),
        "plan found: 10 steps, cost 10, makespan 8 ([..], 30 expanded)"
    );
    assert_eq!(
        redact_figures("| 50 | 0.001 s | 7.3 MB | 2.26× | 10 step(s). block2 x3s"),
        "| 50 | [..] | [..] | [..] | 10 step(s). block2 x3s"
    );
    assert_eq!(
        redact_figures("parsing time: 0.355 ms, 8 time steps"),
        "parsing time: [..], 8 time steps"
    );
}

/// The README embeds `docs/demo.gif` (made by `docs/video/build.sh gif`):
/// it is there, is a GIF of several frames, and stays within 5 MB.
#[test]
fn the_readme_gif_is_committed_and_small() {
    let text = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    assert!(
        text.contains("](docs/demo.gif)"),
        "README.md no longer embeds docs/demo.gif"
    );
    let path = root().join("docs/demo.gif");
    let size = std::fs::metadata(&path).expect("docs/demo.gif").len();
    assert!(size <= 5 * 1024 * 1024, "docs/demo.gif is {size} bytes");
    let file = std::fs::File::open(&path).expect("docs/demo.gif");
    let mut d = gif::DecodeOptions::new().read_info(file).expect("a gif");
    let mut frames = 0;
    while d.read_next_frame().expect("a frame").is_some() {
        frames += 1;
    }
    assert!(frames > 10, "{frames} frames");
}
