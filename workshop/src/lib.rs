//! `workshop`: the robot-arm workshop as a library: the simulated cell, its
//! rules, goals, scenario files, the bridge to PDDL, and plan execution with
//! several arms in parallel.
//!
//! It knows nothing of windows or command lines: it depends on the planner
//! library (`planners`) and on no GUI, CLI or plotting crate, and it never
//! prints. The `armplan` application (the crate at the repository's root)
//! builds the window and the command line on it.
//!
//! Module map, in the order data flows:
//! - [`world`]: the workshop and its rules: zones, blocks, arms, the fixed
//!   [`world::Workspace`] and the changing [`world::World`];
//! - [`goal`]: target configurations and their validation;
//! - [`scenario`]: the TOML scenario format, and random solvable scenarios;
//! - [`pddl`]: world and goal ⇄ PDDL problem of `domain.pddl`;
//! - [`planning`]: planning a world with a backend behind the `Planner`
//!   trait (goal validation, problem, plan check, schedule);
//! - [`execution`]: plan steps executed on the world, and the parallel
//!   schedule of several arms;
//! - [`makespan`]: planning for time: plans whose parallel execution is
//!   shortest.

#![warn(missing_docs, unreachable_pub)]

pub mod execution;
pub mod goal;
pub mod makespan;
pub mod pddl;
pub mod planning;
pub mod scenario;
pub mod world;
