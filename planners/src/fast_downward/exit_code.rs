//! Fast Downward's exit codes, as a documented table.
//!
//! [`TABLE`] follows Fast Downward's own `driver/returncodes.py` and its
//! "Exit Codes" documentation page: for each code its name, its meaning and
//! what the adapter makes of it. The codes come in four blocks: plans found
//! (0–3), no plan (10–13), resource limits (20–24) and errors (30–37).
//!
//! Exit code 12 is deliberately *not* a proof: Fast Downward also returns it
//! when an incomplete search (greedy, with pruning) gives up, so the adapter
//! reports it as "no plan found". A process killed by a signal has no code;
//! the adapter reports that as a backend error unless it killed the process
//! itself (its own time limit, or cancellation).

use std::fmt;

use crate::planner::Limit;

/// Fast Downward's exit codes: code, name, meaning, and what it means for
/// the adapter. Any other code is [`ExitKind::Unknown`].
pub const TABLE: [(i32, &str, ExitKind, &str); 21] = [
    (0, "SUCCESS", ExitKind::Solved, "a plan was found"),
    (1, "SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY", ExitKind::Solved, "portfolios only: plan found, another component ran out of memory"),
    (2, "SEARCH_PLAN_FOUND_AND_OUT_OF_TIME", ExitKind::Solved, "portfolios only: plan found, another component ran out of time"),
    (3, "SEARCH_PLAN_FOUND_AND_OUT_OF_MEMORY_AND_TIME", ExitKind::Solved, "portfolios only: both of the above"),
    (10, "TRANSLATE_UNSOLVABLE", ExitKind::Unsolvable, "the translator proved the task unsolvable (documented as unused)"),
    (11, "SEARCH_UNSOLVABLE", ExitKind::Unsolvable, "the task is provably unsolvable (also what A* returns after exhausting the space in current releases)"),
    (12, "SEARCH_UNSOLVED_INCOMPLETE", ExitKind::NoPlanFound, "the search ended without a plan"),
    (13, "SEARCH_UNSOLVABLE_WITHIN_BOUND", ExitKind::NoPlanFound, "no plan within the cost bound"),
    (20, "TRANSLATE_OUT_OF_MEMORY", ExitKind::LimitReached(Limit::Memory), "translator ran out of memory"),
    (21, "TRANSLATE_OUT_OF_TIME", ExitKind::LimitReached(Limit::Time), "translator ran out of time"),
    (22, "SEARCH_OUT_OF_MEMORY", ExitKind::LimitReached(Limit::Memory), "search ran out of memory"),
    (23, "SEARCH_OUT_OF_TIME", ExitKind::LimitReached(Limit::Time), "search ran out of time"),
    // Only portfolios return 24; time is what a user can raise to get
    // further, so it is the limit reported.
    (24, "SEARCH_OUT_OF_MEMORY_AND_TIME", ExitKind::LimitReached(Limit::Time), "portfolios only: one component each"),
    (30, "TRANSLATE_CRITICAL_ERROR", ExitKind::CriticalError, "translator crashed, or malformed PDDL"),
    (31, "TRANSLATE_INPUT_ERROR", ExitKind::InputError, "the PDDL is outside what the translator reads"),
    (32, "SEARCH_CRITICAL_ERROR", ExitKind::CriticalError, "the search component crashed"),
    (33, "SEARCH_INPUT_ERROR", ExitKind::InputError, "bad search options or input"),
    (34, "SEARCH_UNSUPPORTED", ExitKind::Unsupported, "the configuration does not support the task (e.g. axioms)"),
    (35, "DRIVER_CRITICAL_ERROR", ExitKind::CriticalError, "the driver failed (e.g. setting resource limits)"),
    (36, "DRIVER_INPUT_ERROR", ExitKind::InputError, "wrong driver options or missing files"),
    (37, "DRIVER_UNSUPPORTED", ExitKind::Unsupported, "an unsupported driver feature was requested"),
];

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
    /// Looks a code up in [`TABLE`].
    pub fn from_code(code: i32) -> FdExitCode {
        let (kind, name) = TABLE
            .iter()
            .find(|(c, ..)| *c == code)
            .map_or((ExitKind::Unknown, "UNKNOWN"), |&(_, name, kind, _)| {
                (kind, name)
            });
        FdExitCode { code, kind, name }
    }
}

impl FdExitCode {
    /// The code named `name` in [`TABLE`] (`"SEARCH_UNSOLVABLE"` is 11),
    /// for drop-in replacements that return Fast Downward's codes;
    /// usable in constants.
    pub const fn code_of(name: &str) -> Option<i32> {
        let mut i = 0;
        while i < TABLE.len() {
            if same_bytes(TABLE[i].1.as_bytes(), name.as_bytes()) {
                return Some(TABLE[i].0);
            }
            i += 1;
        }
        None
    }
}

/// `a == b`, in a `const fn`.
const fn same_bytes(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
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
    fn codes_are_found_by_name() {
        assert_eq!(FdExitCode::code_of("SEARCH_UNSOLVABLE"), Some(11));
        assert_eq!(FdExitCode::code_of("DRIVER_INPUT_ERROR"), Some(36));
        assert_eq!(FdExitCode::code_of("SEARCH_UNSOLVABL"), None);
        for (code, name, ..) in TABLE {
            assert_eq!(FdExitCode::code_of(name), Some(code), "{name}");
        }
    }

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
