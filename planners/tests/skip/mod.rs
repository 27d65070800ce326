//! Visible skips, shared by the integration tests that need the IPC tasks
//! (`ARMPLAN_IPC_DIR`) or an installed Fast Downward: each prints a
//! `SKIPPED:` line naming the test; a missing Fast Downward fails the
//! test when `ARMPLAN_REQUIRE_FD=1`, missing IPC tasks when
//! `ARMPLAN_REQUIRE_IPC=1`, so CI cannot skip them. The planner's
//! tests and the application's (`tests/`, through `#[path]`) use this one
//! module.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

use planners::fast_downward::FastDownward;

/// The IPC task folder named by `ARMPLAN_IPC_DIR`, or `None` after printing
/// a `SKIPPED:` line for `test`. Panics when `ARMPLAN_REQUIRE_IPC=1`.
pub fn ipc_dir(test: &str) -> Option<PathBuf> {
    match std::env::var_os("ARMPLAN_IPC_DIR").filter(|d| !d.is_empty()) {
        Some(d) => Some(PathBuf::from(d)),
        None => {
            if std::env::var("ARMPLAN_REQUIRE_IPC").is_ok_and(|v| v == "1") {
                panic!("ARMPLAN_REQUIRE_IPC=1 but ARMPLAN_IPC_DIR is not set ({test})");
            }
            eprintln!("SKIPPED: {test}: ARMPLAN_IPC_DIR is not set");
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
            if std::env::var("ARMPLAN_REQUIRE_FD").is_ok_and(|v| v == "1") {
                panic!("ARMPLAN_REQUIRE_FD=1 but fast downward is unavailable: {e}");
            }
            eprintln!("SKIPPED: {test}: fast downward is not installed ({e})");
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
    if std::env::var(require).is_ok_and(|v| v == "1") {
        panic!("{require}=1 but {tool} is not installed (apt-get install {package})");
    }
    eprintln!("SKIPPED: {test}: {tool} is not installed (apt-get install {package})");
    false
}
