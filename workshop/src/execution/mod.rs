//! From a plan to moving arms: [`executor`] turns plan steps into checked
//! operations on the world, one whole step at a time; [`schedule`] lifts a
//! sequential plan to a partial order and spreads it over time steps in
//! which several arms act at once; [`exact`] finds the shortest such schedule
//! over every order and arm assignment the plan allows, with a lower bound;
//! [`plan_file`] reads plan files in our form and the assignment's.

pub mod exact;
pub mod executor;
pub mod plan_file;
pub mod schedule;
