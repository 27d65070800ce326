//! `armplan`: the robot-arm workshop application, a thin binary over the
//! `workshop` model and the `planners` library: the command line ([`cli`]),
//! the window ([`gui`]) and the backend comparison ([`compare`]).
//!
//! Only this crate prints and only [`gui`] imports macroquad.

mod backend;
mod cli;
mod compare;
mod fuzz;
mod gui;
mod input;
mod repo;

fn main() -> std::process::ExitCode {
    cli::main()
}
