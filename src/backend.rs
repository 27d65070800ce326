//! The planning backends and the one place that builds them from a name.
//!
//! Every command that plans (`plan`, `run`, `compare`, the window) names a
//! [`Backend`] and gets its planner from [`planner`]. Fast Downward is the
//! only backend that can be missing; the fallback policy is:
//!
//! - a backend the user picked for one run (`plan --backend`, `run
//!   --backend`, the window's default) falls back to the native planner,
//!   with a message that says why and how to install it ([`or_native`]);
//! - `compare` without `--backends` runs the default set and skips the
//!   missing backend's cells, saying so;
//! - a backend named explicitly in `compare --backends` must be there:
//!   its absence is an error with the install hint ([`planner`]).

use std::path::Path;
use std::sync::Arc;

use planners::{NativePlanner, Planner, Portfolio};

/// A planning backend.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Backend {
    /// The embedded planner of the `planners` crate.
    #[default]
    Native,
    /// Fast Downward, run as a subprocess (install it with
    /// planners/install-fast-downward.sh); its plan is validated before use.
    /// When it is not installed, `plan` and `run` use the native planner
    /// instead, with a warning that says how to install it
    FastDownward,
    /// The native planner's portfolio of configurations, run in parallel
    /// (the search configuration is ignored)
    Portfolio,
}

impl Backend {
    /// Every backend, in the order the help text lists them.
    pub const ALL: [Backend; 3] = [Backend::Native, Backend::FastDownward, Backend::Portfolio];

    /// The name the command line uses (`--backend`, `--backends`) and the
    /// reports print.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Native => "native",
            Backend::FastDownward => planners::fast_downward::NAME,
            Backend::Portfolio => "portfolio",
        }
    }

    /// The backend named `name`; `fd` is short for Fast Downward.
    pub fn parse(name: &str) -> Option<Backend> {
        match name {
            "native" => Some(Backend::Native),
            "fast-downward" | "fd" => Some(Backend::FastDownward),
            "portfolio" => Some(Backend::Portfolio),
            _ => None,
        }
    }

    /// [`Backend::parse`] with the error the command line prints.
    pub fn parse_or_error(name: &str) -> anyhow::Result<Backend> {
        Backend::parse(name).ok_or_else(|| {
            let names: Vec<&str> = Backend::ALL.iter().map(|b| b.name()).collect();
            anyhow::anyhow!(
                "unknown backend `{name}`; expected one of: {}",
                names.join(", ")
            )
        })
    }
}

/// The planner of `backend`, or why this machine cannot run it (for Fast
/// Downward: where it was looked for and the install command).
/// `fd_path` is `--fd-path`.
pub fn planner(backend: Backend, fd_path: Option<&Path>) -> Result<Arc<dyn Planner>, String> {
    Ok(match backend {
        Backend::Native => Arc::new(NativePlanner),
        Backend::FastDownward => {
            // Its `Planner` impl reads `sas_plan` with the project's plan
            // parser and validates the plan before accepting it.
            Arc::new(workshop::planning::locate_fast_downward(fd_path).map_err(|e| e.to_string())?)
        }
        Backend::Portfolio => Arc::new(Portfolio::new(
            Arc::new(NativePlanner),
            Portfolio::default_members(),
        )),
    })
}

/// A backend resolved with the fallback to native.
pub struct Resolved {
    /// The backend that runs.
    pub backend: Backend,
    pub planner: Arc<dyn Planner>,
    /// Why the asked-for backend was replaced by the native planner.
    pub fallback: Option<String>,
}

/// The planner of `backend`, or the native planner when `backend` is not
/// available here, with the reason in [`Resolved::fallback`].
pub fn resolve(backend: Backend, fd_path: Option<&Path>) -> Resolved {
    match planner(backend, fd_path) {
        Ok(planner) => Resolved {
            backend,
            planner,
            fallback: None,
        },
        Err(why) => Resolved {
            backend: Backend::Native,
            planner: Arc::new(NativePlanner),
            fallback: Some(why),
        },
    }
}

/// [`resolve`], printing the fallback on stderr as `armplan COMMAND: ...`.
pub fn or_native(command: &str, backend: Backend, fd_path: Option<&Path>) -> Resolved {
    let resolved = resolve(backend, fd_path);
    if let Some(why) = &resolved.fallback {
        eprintln!("armplan {command}: {why}; planning with the native backend instead");
    }
    resolved
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_fd_is_short_for_fast_downward() {
        for b in Backend::ALL {
            assert_eq!(Backend::parse(b.name()), Some(b));
        }
        assert_eq!(Backend::parse("fd"), Some(Backend::FastDownward));
        assert_eq!(Backend::parse("pyperplan"), None);
        let e = Backend::parse_or_error("pyperplan")
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "unknown backend `pyperplan`; expected one of: native, fast-downward, portfolio"
        );
    }

    #[test]
    fn a_missing_fast_downward_falls_back_to_native_with_the_install_hint() {
        let missing = Path::new("/nonexistent/fast-downward.py");
        let why = planner(Backend::FastDownward, Some(missing)).err().unwrap();
        assert!(why.contains("/nonexistent/fast-downward.py"), "{why}");
        let r = resolve(Backend::FastDownward, Some(missing));
        assert_eq!(r.backend, Backend::Native);
        assert_eq!(r.planner.name(), "native");
        assert_eq!(r.fallback, Some(why));
        let native = resolve(Backend::Native, Some(missing));
        assert_eq!((native.backend, native.fallback), (Backend::Native, None));
    }
}
