//! Fast Downward's exit codes, as a documented table.
//!
//! The table follows Fast Downward's own `driver/returncodes.py` and its
//! "Exit Codes" documentation page. The codes come in four blocks:
//!
//! | code | name | meaning | maps to |
//! |---|---|---|---|
//! | 0 | SUCCESS | a plan was found | solved |
//! | 1 | SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY | portfolios only: plan found, another component ran out of memory | solved |
//! | 2 | SEARCH_PLAN_FOUND_AND_OUT_OF_TIME | portfolios only: plan found, another component ran out of time | solved |
//! | 3 | SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY_AND_TIME | portfolios only: both of the above | solved |
//! | 10 | TRANSLATE_UNSOLVABLE | the translator proved the task unsolvable (documented as unused) | unsolvable |
//! | 11 | SEARCH_UNSOLVABLE | the task is provably unsolvable (also what A* returns after exhausting the space in current releases) | unsolvable |
//! | 12 | SEARCH_UNSOLVED_INCOMPLETE | the search ended without a plan | no plan found |
//! | 13 | SEARCH_UNSOLVABLE_WITHIN_BOUND | no plan within the cost bound | no plan found |
//! | 20 | TRANSLATE_OUT_OF_MEMORY | translator ran out of memory | memory limit |
//! | 21 | TRANSLATE_OUT_OF_TIME | translator ran out of time | time limit |
//! | 22 | SEARCH_OUT_OF_MEMORY | search ran out of memory | memory limit |
//! | 23 | SEARCH_OUT_OF_TIME | search ran out of time | time limit |
//! | 24 | SEARCH_OUT_OF_MEMORY_AND_TIME | portfolios only: one component each | time limit |
//! | 30 | TRANSLATE_CRITICAL_ERROR | translator crashed, or malformed PDDL | error |
//! | 31 | TRANSLATE_INPUT_ERROR | the PDDL is outside what the translator reads | input error |
//! | 32 | SEARCH_CRITICAL_ERROR | the search component crashed | error |
//! | 33 | SEARCH_INPUT_ERROR | bad search options or input | input error |
//! | 34 | SEARCH_UNSUPPORTED | the configuration does not support the task (e.g. axioms) | unsupported |
//! | 35 | DRIVER_CRITICAL_ERROR | the driver failed (e.g. setting resource limits) | error |
//! | 36 | DRIVER_INPUT_ERROR | wrong driver options or missing files | input error |
//! | 37 | DRIVER_UNSUPPORTED | an unsupported driver feature was requested | unsupported |
//!
//! Exit code 12 is deliberately *not* a proof: Fast Downward also returns it
//! when an incomplete search (greedy, with pruning) gives up, so the adapter
//! reports it as "no plan found". A process killed by a signal has no code;
//! the adapter reports that as a backend error unless it killed the process
//! itself (its own time limit, or cancellation).

use std::fmt;

use crate::planner::Limit;

/// What an exit code of a Fast Downward run means for the adapter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExitKind {
    /// A plan was found and written (0–3).
    Solved,
    /// The task was proved unsolvable (10, 11).
    Unsolvable,
    /// The search ended without a plan and without a proof (12, 13).
    NoPlanFound,
    /// A resource limit stopped the run (20–24).
    LimitReached(Limit),
    /// The input was refused (31, 33, 36).
    InputError,
    /// The configuration or a feature is unsupported (34, 37).
    Unsupported,
    /// A component crashed (30, 32, 35).
    CriticalError,
    /// Any code outside the documented table.
    Unknown,
}

/// A Fast Downward exit code together with its meaning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FdExitCode {
    /// The process's exit code.
    pub code: i32,
    /// What the code means for the outcome.
    pub kind: ExitKind,
    /// The name from Fast Downward's `returncodes.py`, or `UNKNOWN`.
    pub name: &'static str,
}

impl FdExitCode {
    /// Looks a code up in the table of the module documentation.
    pub fn from_code(code: i32) -> FdExitCode {
        let (kind, name) = match code {
            0 => (ExitKind::Solved, "SUCCESS"),
            1 => (ExitKind::Solved, "SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY"),
            2 => (ExitKind::Solved, "SEARCH_PLAN_FOUND_AND_OUT_OF_TIME"),
            3 => (
                ExitKind::Solved,
                "SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY_AND_TIME",
            ),
            10 => (ExitKind::Unsolvable, "TRANSLATE_UNSOLVABLE"),
            11 => (ExitKind::Unsolvable, "SEARCH_UNSOLVABLE"),
            12 => (ExitKind::NoPlanFound, "SEARCH_UNSOLVED_INCOMPLETE"),
            13 => (ExitKind::NoPlanFound, "SEARCH_UNSOLVABLE_WITHIN_BOUND"),
            20 => (
                ExitKind::LimitReached(Limit::Memory),
                "TRANSLATE_OUT_OF_MEMORY",
            ),
            21 => (ExitKind::LimitReached(Limit::Time), "TRANSLATE_OUT_OF_TIME"),
            22 => (
                ExitKind::LimitReached(Limit::Memory),
                "SEARCH_OUT_OF_MEMORY",
            ),
            23 => (ExitKind::LimitReached(Limit::Time), "SEARCH_OUT_OF_TIME"),
            // Only portfolios return 24; time is what a user can raise to
            // get further, so it is the limit reported.
            24 => (
                ExitKind::LimitReached(Limit::Time),
                "SEARCH_OUT_OF_MEMORY_AND_TIME",
            ),
            30 => (ExitKind::CriticalError, "TRANSLATE_CRITICAL_ERROR"),
            31 => (ExitKind::InputError, "TRANSLATE_INPUT_ERROR"),
            32 => (ExitKind::CriticalError, "SEARCH_CRITICAL_ERROR"),
            33 => (ExitKind::InputError, "SEARCH_INPUT_ERROR"),
            34 => (ExitKind::Unsupported, "SEARCH_UNSUPPORTED"),
            35 => (ExitKind::CriticalError, "DRIVER_CRITICAL_ERROR"),
            36 => (ExitKind::InputError, "DRIVER_INPUT_ERROR"),
            37 => (ExitKind::Unsupported, "DRIVER_UNSUPPORTED"),
            _ => (ExitKind::Unknown, "UNKNOWN"),
        };
        FdExitCode { code, kind, name }
    }
}

impl fmt::Display for FdExitCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "exit code {} ({})", self.code, self.name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solved_block() {
        for code in 0..=3 {
            assert_eq!(FdExitCode::from_code(code).kind, ExitKind::Solved);
        }
    }

    #[test]
    fn twelve_is_not_a_proof() {
        assert_eq!(FdExitCode::from_code(12).kind, ExitKind::NoPlanFound);
        assert_eq!(FdExitCode::from_code(11).kind, ExitKind::Unsolvable);
    }

    #[test]
    fn limits() {
        assert_eq!(
            FdExitCode::from_code(22).kind,
            ExitKind::LimitReached(Limit::Memory)
        );
        assert_eq!(
            FdExitCode::from_code(23).kind,
            ExitKind::LimitReached(Limit::Time)
        );
        assert_eq!(
            FdExitCode::from_code(21).kind,
            ExitKind::LimitReached(Limit::Time)
        );
    }

    #[test]
    fn errors_and_unknown_codes() {
        assert_eq!(FdExitCode::from_code(31).kind, ExitKind::InputError);
        assert_eq!(FdExitCode::from_code(34).kind, ExitKind::Unsupported);
        assert_eq!(FdExitCode::from_code(32).kind, ExitKind::CriticalError);
        let unknown = FdExitCode::from_code(99);
        assert_eq!(unknown.kind, ExitKind::Unknown);
        assert_eq!(unknown.to_string(), "exit code 99 (UNKNOWN)");
        assert_eq!(
            FdExitCode::from_code(33).to_string(),
            "exit code 33 (SEARCH_INPUT_ERROR)"
        );
    }
}
