//! Reading the text files users give: PDDL and plan files.
//!
//! The bytes go through [`planners::pddl::text::decode`]: bytes that are
//! not UTF-8 are accepted inside `;` comments (course files saved in
//! Latin-1) and are located errors with a caret anywhere else. Scenario
//! files are read by `workshop::scenario::Scenario::load`, with the same
//! decoder and no comment exemption (TOML must be UTF-8 throughout).

use std::path::Path;

use anyhow::Context;
use planners::pddl::diagnostic::Diagnostic;

/// Why a file could not be read as text.
#[derive(Debug)]
pub enum ReadError {
    /// The file system refused (missing file, permissions).
    Io(anyhow::Error),
    /// A byte that is not UTF-8 outside a comment.
    Bytes(Box<Diagnostic>),
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadError::Io(e) => write!(f, "{e:#}"),
            ReadError::Bytes(d) => write!(f, "{d}"),
        }
    }
}

impl std::error::Error for ReadError {}

/// The text of a PDDL or plan file (`what` names it in the I/O error:
/// "domain", "problem", "plan").
pub fn read_pddl(path: &Path, what: &str) -> Result<String, ReadError> {
    let bytes = std::fs::read(path)
        .with_context(|| format!("cannot read {what} {}", path.display()))
        .map_err(ReadError::Io)?;
    planners::pddl::text::decode(&bytes, &path.display().to_string(), Some(b';'))
        .map_err(ReadError::Bytes)
}
