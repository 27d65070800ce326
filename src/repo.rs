//! Where the application finds the repository's files when it runs from a
//! checkout: the bundled scenarios, and the default scenario's path.
//!
//! These are the source tree's paths, fixed when the binary is built; the
//! window falls back to the working directory's `scenarios/` when the
//! source tree is gone, and the default scenario's text is compiled in.

/// The scenarios directory of the source tree.
pub(crate) const SCENARIO_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios");

/// The default scenario's file in the source tree (its text is
/// [`workshop::scenario::DEFAULT_SCENARIO_TOML`]).
pub(crate) const DEFAULT_SCENARIO: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/scenarios/five-blocks-two-arms.toml"
);
