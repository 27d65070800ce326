//! `armplan`: the robot-arm workshop application.
//!
//! The simulation (workspace, arms, blocks, scenarios, PDDL generation and
//! plan execution) never imports macroquad; only [`gui`] does. Planning goes
//! through the `planners` crate's `Planner` trait.
//!
//! Module map, in the order data flows:
//! - [`location`], [`block`], [`robot_arm`], [`workspace`]: the fixed
//!   description of a workshop (zones, blocks and their properties, arms and
//!   their reach);
//! - [`world`]: the arrangement and the rules (operations, events, errors,
//!   invariants);
//! - [`goal`]: target configurations and their validation;
//! - [`scenario`]: the TOML scenario format;
//! - [`pddl_generator`], [`problem_import`]: world ⇄ PDDL problem;
//! - [`planner_interface`], [`plan_executor`], [`schedule`]: planning a
//!   world, executing plans, scheduling several arms in parallel;
//! - [`scenario_gen`]: random solvable scenarios;
//! - [`compare`]: the backend and configuration comparison of `armplan compare`.

pub mod block;
pub mod cli;
pub mod compare;
pub mod goal;
pub mod gui;
pub mod location;
pub mod pddl_generator;
pub mod plan_executor;
pub mod planner_interface;
pub mod problem_import;
pub mod robot_arm;
pub mod scenario;
pub mod scenario_gen;
pub mod schedule;
pub mod workspace;
pub mod world;
