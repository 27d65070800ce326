//! Visible skips, shared by every test that needs what a machine may lack:
//! the IPC tasks (`ARMPLAN_IPC_DIR`), an installed Fast Downward, a tool on
//! `PATH`, or anything else a test checks for itself. [`skip`] is the one
//! policy: it prints a `SKIPPED:` line naming the test, or fails the test
//! when the requirement's environment variable is `1` (`ARMPLAN_REQUIRE_FD`,
//! `ARMPLAN_REQUIRE_IPC`, ...; CI sets them), so CI cannot skip. The
//! planner's tests (its integration tests, and its unit tests through
//! `#[path]`) and the application's (`tests/`, through `#[path]`) use this
//! one module.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

use planners::fast_downward::FastDownward;

/// The IPC task folder named by `ARMPLAN_IPC_DIR`, or `None` after printing
/// a `SKIPPED:` line for `test`. Panics when `ARMPLAN_REQUIRE_IPC=1`.
pub fn ipc_dir(test: &str) -> Option<PathBuf> {
    match std::env::var_os("ARMPLAN_IPC_DIR").filter(|d| !d.is_empty()) {
        Some(d) => Some(PathBuf::from(d)),
        None => {
            skip(test, "ARMPLAN_REQUIRE_IPC", "ARMPLAN_IPC_DIR is not set");
            None
        }
    }
}

/// The installed Fast Downward (looked for also in the `.venv` that
/// `planners/install-fast-downward.sh` makes, from either crate's tests),
/// or `None` after printing a `SKIPPED:` line for `test`. Panics when
/// `ARMPLAN_REQUIRE_FD=1`.
pub fn fast_downward(test: &str) -> Option<FastDownward> {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let venvs = [here.join(".venv"), here.join("planners").join(".venv")];
    match FastDownward::locate(None, &venvs) {
        Ok(fd) => Some(fd),
        Err(e) => {
            let why = format!("fast downward is not installed ({e})");
            skip(test, "ARMPLAN_REQUIRE_FD", &why);
            None
        }
    }
}

/// Whether the program `tool` is on `PATH`; otherwise prints a `SKIPPED:`
/// line for `test` with the package that provides it, or panics when the
/// environment variable `require` is `1` (CI sets it, so that there the
/// test runs instead of skipping).
pub fn tool(test: &str, tool: &str, package: &str, require: &str) -> bool {
    let found = std::env::var_os("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|dir| dir.join(tool).is_file()));
    if found {
        return true;
    }
    let why = format!("{tool} is not installed (apt-get install {package})");
    skip(test, require, &why);
    false
}

/// Skips `test` because of `why`: prints `SKIPPED: {test}: {why}`, or
/// panics when the environment variable `require` is `1` (CI sets it, so
/// that there the test runs instead of skipping).
pub fn skip(test: &str, require: &str, why: &str) {
    if std::env::var(require).is_ok_and(|v| v == "1") {
        panic!("{require}=1 but {test} cannot run: {why}");
    }
    eprintln!("SKIPPED: {test}: {why}");
}
