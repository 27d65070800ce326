//! `armplan`: the robot-arm workshop application, a thin binary over the
//! `workshop` model and the `planners` library: the command line ([`cli`]),
//! the window ([`gui`]) and the backend comparison ([`compare`]).
//!
//! Only this crate prints and only [`gui`] imports macroquad.

mod cli;
mod compare;
mod gui;
mod repo;

fn main() -> std::process::ExitCode {
    cli::main()
}
