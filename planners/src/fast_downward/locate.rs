//! Finding a Fast Downward installation.
//!
//! Looked for in this order, the first hit wins:
//! 1. an explicit path (`--fd-path`, else the `FAST_DOWNWARD` environment
//!    variable): a `fast-downward.py` driver script or a `fast-downward`
//!    executable. An explicit path that does not exist is an error, not a
//!    reason to look elsewhere: the user asked for that one;
//! 2. the virtual environments the caller names, in order (an application
//!    passes where `planners/install-fast-downward.sh` made `planners/.venv`
//!    for it, e.g. found from its executable or the current directory);
//! 3. `fast-downward` or `fast-downward.py` on `PATH`.
//!
//! A driver script is run with the Python of the virtual environment that
//! contains it, when there is one: the driver starts the translator with its
//! own interpreter, and only that environment's Python has the translator
//! installed. Elsewhere it is run with `python3`.
//!
//! Nothing is executed here; the search only looks at the file system.

use std::ffi::{OsStr, OsString};
use std::path::{Path, PathBuf};

use crate::planner::PlanError;

/// The install command the "not found" error names.
pub(super) const INSTALL_COMMAND: &str = "planners/install-fast-downward.sh";

/// The environment variable naming an installation.
pub(super) const ENV_VAR: &str = "FAST_DOWNWARD";

/// A runnable Fast Downward.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Installation {
    /// The driver script or executable.
    pub program: PathBuf,
    /// The Python interpreter to run `program` with; `None` when `program`
    /// is an executable run directly.
    pub interpreter: Option<PathBuf>,
    /// Where it was found, for messages (`--fd-path`, `FAST_DOWNWARD`,
    /// `planners/.venv`, `PATH`).
    pub source: &'static str,
}

impl Installation {
    /// A command that runs this installation, before any argument.
    pub fn command(&self) -> std::process::Command {
        match &self.interpreter {
            Some(python) => {
                let mut c = std::process::Command::new(python);
                c.arg(&self.program);
                c
            }
            None => std::process::Command::new(&self.program),
        }
    }
}

/// Where to look; [`Search::from_environment`] fills it from the process's
/// environment, tests build their own.
#[derive(Clone, Debug, Default)]
pub(super) struct Search {
    /// `--fd-path`.
    pub explicit: Option<PathBuf>,
    /// The value of `FAST_DOWNWARD`, when set and not empty.
    pub env: Option<PathBuf>,
    /// Virtual environments to try, in order.
    pub venvs: Vec<PathBuf>,
    /// The value of `PATH`.
    pub path: Option<OsString>,
}

impl Search {
    pub(super) fn from_environment(explicit: Option<&Path>, venvs: &[PathBuf]) -> Search {
        let env = std::env::var_os(ENV_VAR)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from);
        Search {
            explicit: explicit.map(Path::to_path_buf),
            env,
            venvs: venvs.to_vec(),
            path: std::env::var_os("PATH"),
        }
    }
}

/// Finds Fast Downward as the module documentation describes: `explicit`
/// (`--fd-path`), `FAST_DOWNWARD`, the virtual environments `venvs`, `PATH`.
pub fn locate(explicit: Option<&Path>, venvs: &[PathBuf]) -> Result<Installation, PlanError> {
    locate_in(&Search::from_environment(explicit, venvs))
}

/// [`locate`] over an explicit [`Search`].
pub(super) fn locate_in(search: &Search) -> Result<Installation, PlanError> {
    for (given, source) in [(&search.explicit, "--fd-path"), (&search.env, ENV_VAR)] {
        if let Some(path) = given {
            return from_explicit(path, source);
        }
    }
    for venv in &search.venvs {
        if let Some(script) = script_in_venv(venv) {
            return Ok(Installation {
                interpreter: Some(venv_python(venv)),
                program: script,
                source: "planners/.venv",
            });
        }
    }
    if let Some(path) = &search.path {
        for dir in std::env::split_paths(path) {
            for name in ["fast-downward", "fast-downward.py"] {
                let candidate = dir.join(name);
                if is_executable(&candidate) {
                    return Ok(runnable(candidate, "PATH"));
                }
            }
        }
    }
    Err(PlanError::BackendUnavailable(format!(
        "fast downward is not installed: run `{INSTALL_COMMAND}` (it creates planners/.venv), \
         or point --fd-path or {ENV_VAR} at a fast-downward.py"
    )))
}

fn from_explicit(path: &Path, source: &'static str) -> Result<Installation, PlanError> {
    if !path.is_file() {
        return Err(PlanError::BackendUnavailable(format!(
            "{source} names `{}`, which is not a file; install fast downward with \
             `{INSTALL_COMMAND}` and use the path it prints",
            path.display()
        )));
    }
    let installation = runnable(path.to_path_buf(), source);
    if installation.interpreter.is_none() && !is_executable(path) {
        return Err(PlanError::BackendUnavailable(format!(
            "{source} names `{}`, which is neither a fast-downward.py script nor executable",
            path.display()
        )));
    }
    Ok(installation)
}

/// How to run a found file: a `.py` script with its environment's Python
/// (or `python3`), anything else directly.
fn runnable(program: PathBuf, source: &'static str) -> Installation {
    let is_script = program.extension() == Some(OsStr::new("py"));
    let interpreter = is_script.then(|| {
        enclosing_venv(&program)
            .map(|v| venv_python(&v))
            .unwrap_or_else(|| PathBuf::from("python3"))
    });
    Installation {
        program,
        interpreter,
        source,
    }
}

fn venv_python(venv: &Path) -> PathBuf {
    let bin = venv.join("bin");
    let python = bin.join("python");
    if python.exists() {
        python
    } else {
        bin.join("python3")
    }
}

/// The nearest ancestor directory holding a `pyvenv.cfg`.
fn enclosing_venv(file: &Path) -> Option<PathBuf> {
    file.ancestors()
        .skip(1)
        .find(|d| d.join("pyvenv.cfg").is_file())
        .map(Path::to_path_buf)
}

/// `VENV/lib/python3.*/site-packages/up_fast_downward/downward/fast-downward.py`.
fn script_in_venv(venv: &Path) -> Option<PathBuf> {
    if !venv.join("pyvenv.cfg").is_file() {
        return None;
    }
    let mut libs: Vec<PathBuf> = std::fs::read_dir(venv.join("lib"))
        .ok()?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("python"))
        })
        .collect();
    libs.sort();
    libs.into_iter()
        .map(|lib| {
            lib.join("site-packages")
                .join("up_fast_downward")
                .join("downward")
                .join("fast-downward.py")
        })
        .find(|p| p.is_file())
}

fn is_executable(path: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt;
    path.metadata()
        .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::os::unix::fs::PermissionsExt;

    /// A fake virtual environment with the wheel's layout.
    fn fake_venv(root: &Path) -> (PathBuf, PathBuf) {
        let venv = root.join(".venv");
        let downward = venv.join("lib/python3.11/site-packages/up_fast_downward/downward");
        std::fs::create_dir_all(&downward).unwrap();
        std::fs::create_dir_all(venv.join("bin")).unwrap();
        std::fs::write(venv.join("pyvenv.cfg"), "home = /usr/bin\n").unwrap();
        std::fs::write(venv.join("bin/python"), "").unwrap();
        let script = downward.join("fast-downward.py");
        std::fs::write(&script, "").unwrap();
        (venv, script)
    }

    fn executable(path: &Path) {
        std::fs::write(path, "#!/bin/sh\n").unwrap();
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).unwrap();
    }

    #[test]
    fn venv_is_found_and_its_python_used() {
        let dir = tempfile::tempdir().unwrap();
        let (venv, script) = fake_venv(dir.path());
        let found = locate_in(&Search {
            venvs: vec![dir.path().join("missing"), venv.clone()],
            ..Search::default()
        })
        .unwrap();
        assert_eq!(found.program, script);
        assert_eq!(found.interpreter, Some(venv.join("bin/python")));
        assert_eq!(found.source, "planners/.venv");
    }

    #[test]
    fn explicit_path_wins_over_env_and_venv() {
        let dir = tempfile::tempdir().unwrap();
        let (venv, script) = fake_venv(dir.path());
        let exe = dir.path().join("fast-downward");
        executable(&exe);
        let found = locate_in(&Search {
            explicit: Some(exe.clone()),
            env: Some(script.clone()),
            venvs: vec![venv.clone()],
            path: None,
        })
        .unwrap();
        assert_eq!((found.program, found.interpreter), (exe, None));
        // The environment variable comes next; a script inside a venv runs
        // with that venv's python.
        let found = locate_in(&Search {
            env: Some(script.clone()),
            ..Search::default()
        })
        .unwrap();
        assert_eq!(found.source, ENV_VAR);
        assert_eq!(found.interpreter, Some(venv.join("bin/python")));
    }

    #[test]
    fn script_outside_a_venv_runs_with_python3() {
        let dir = tempfile::tempdir().unwrap();
        let script = dir.path().join("fast-downward.py");
        std::fs::write(&script, "").unwrap();
        let found = locate_in(&Search {
            explicit: Some(script),
            ..Search::default()
        })
        .unwrap();
        assert_eq!(found.interpreter, Some(PathBuf::from("python3")));
    }

    #[test]
    fn path_is_searched_last() {
        let dir = tempfile::tempdir().unwrap();
        let exe = dir.path().join("fast-downward");
        executable(&exe);
        let found = locate_in(&Search {
            path: Some(std::env::join_paths([Path::new("/nonexistent"), dir.path()]).unwrap()),
            ..Search::default()
        })
        .unwrap();
        assert_eq!((found.program, found.source), (exe, "PATH"));
    }

    #[test]
    fn missing_installation_names_the_install_command() {
        let err = locate_in(&Search::default()).unwrap_err();
        assert!(matches!(err, PlanError::BackendUnavailable(_)));
        assert!(err.to_string().contains(INSTALL_COMMAND), "{err}");
    }

    #[test]
    fn a_wrong_explicit_path_is_an_error_not_a_fallback() {
        let dir = tempfile::tempdir().unwrap();
        let (venv, _) = fake_venv(dir.path());
        let err = locate_in(&Search {
            explicit: Some(dir.path().join("nope.py")),
            venvs: vec![venv],
            ..Search::default()
        })
        .unwrap_err();
        assert!(err.to_string().contains("--fd-path names"), "{err}");
        // A plain file that is not executable and not a script is refused.
        let plain = dir.path().join("fast-downward");
        std::fs::write(&plain, "").unwrap();
        let err = locate_in(&Search {
            explicit: Some(plain),
            ..Search::default()
        })
        .unwrap_err();
        assert!(err.to_string().contains("neither"), "{err}");
    }
}
