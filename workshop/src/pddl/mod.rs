//! The world in PDDL, both ways: [`export`] writes the world and a goal as a
//! problem of `domain.pddl`, [`import`] reads such a problem back as a
//! scenario. Scenario → PDDL → scenario is lossless for everything the
//! domain expresses. [`assignment`] holds the assignment's sample domain
//! `blocks-world`, whose problems [`import`] also reads and whose plans the
//! executor runs.

pub mod assignment;
pub mod export;
pub mod import;
