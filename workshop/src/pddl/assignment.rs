//! The assignment's sample domain `blocks-world` (its §3.3), and what the
//! robot-arm model makes of its problems and plans.
//!
//! The domain is kept verbatim in `tests/data/assignment_domain.pddl` and
//! compiled in from there. Against `domain.pddl` it lacks reach, forbidden
//! zones, sizes, fragility and costs; its `stack` and `unstack` take three
//! arguments (no zone); `at` is only kept for blocks on the table; and its
//! `pick-up` does not delete `(clear ?b)`, so a second arm may stack onto a
//! block that the first is holding. The simulation has no such state:
//! plans of this domain run through the simulation's rules
//! ([`crate::execution::executor::resolve`]), which refuse that step.

use std::sync::OnceLock;

use planners::pddl::ast::Domain;

/// The text of the assignment's sample domain, compiled in.
pub const DOMAIN_PDDL: &str = include_str!("../../../tests/data/assignment_domain.pddl");

/// The name in `(define (domain ...))` of the assignment's sample domain.
pub const DOMAIN_NAME: &str = "blocks-world";

/// What the robot-arm model adds to a `blocks-world` problem, for the user.
pub const NOTICE: &str = "the problem is for the assignment's domain `blocks-world`; the robot-arm model adds what that domain does not say: every arm reaches every zone, no zone is forbidden, all blocks have size 1 (any block fits on any other), none is fragile, every move costs 1, every block of a tower is at the zone of its bottom block, and picking a block up makes it not clear (so no arm can stack onto a held block, which the sample domain allows)";

/// The domain, parsed once.
pub fn domain() -> &'static Domain {
    static DOMAIN: OnceLock<Domain> = OnceLock::new();
    DOMAIN.get_or_init(|| {
        // A fixed file parsed by this module's test: failing is a build defect.
        planners::pddl::parse_domain(DOMAIN_PDDL, "assignment_domain.pddl")
            .unwrap_or_else(|d| panic!("the assignment's domain does not parse: {d}"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_domain_parses_with_three_argument_stack() {
        let d = domain();
        assert_eq!(d.name.as_str(), DOMAIN_NAME);
        assert_eq!(d.action("stack").unwrap().parameters.len(), 3);
        assert_eq!(d.action("pick-up").unwrap().parameters.len(), 3);
    }
}
