//! Plan files for a world: Fast Downward's `sas_plan` (with its `; cost`
//! trailer), the plans `armplan plan` writes, and plans of the
//! assignment's domain `blocks-world`, whose `stack` and `unstack` take
//! three arguments.
//!
//! [`read_plan`] parses against the world's problem (its objects) and
//! `domain.pddl`; when that fails on an arity, it tries the assignment's
//! domain, and keeps whichever reading gets further into the file, so the
//! error reported is the one about the form the file is written in. The
//! steps are then checked by [`crate::execution::executor::resolve`], which
//! gives the 3-argument steps their zones.

use planners::pddl::diagnostic::Diagnostic;
use planners::{parse_plan, Plan};

use crate::goal::Goal;
use crate::world::World;

/// Parses `text` (from `file`) as a plan for `world`: names, arities and
/// objects are checked here, with file, line and column; whether the steps
/// apply is [`crate::execution::executor::resolve`]'s job.
pub fn read_plan(text: &str, file: &str, world: &World) -> Result<Plan, Box<Diagnostic>> {
    let problem = crate::pddl::export::problem(world, &Goal::default(), "plan-file");
    let ours = parse_plan(
        text,
        file,
        crate::pddl::export::domain_for(world.workspace()),
        &problem,
    );
    let Err(ours) = ours else { return ours };
    match parse_plan(text, file, crate::pddl::assignment::domain(), &problem) {
        Ok(plan) => Ok(plan),
        Err(theirs) if (theirs.line, theirs.column) > (ours.line, ours.column) => Err(theirs),
        Err(_) => Err(ours),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    #[test]
    fn both_forms_are_read_and_errors_point_into_the_file() {
        let s = Scenario::default_scenario();
        let ours = read_plan(
            "(unstack arm1 block_d block_e table2)\n; cost = 1 (general cost)\n",
            "p",
            &s.world,
        )
        .unwrap();
        assert_eq!(ours.steps[0].args.len(), 4);
        assert_eq!(ours.cost, 1);
        let theirs = read_plan("(unstack arm1 block_d block_e)\n", "p", &s.world).unwrap();
        assert_eq!(theirs.steps[0].args, ["arm1", "block_d", "block_e"]);
        let err = read_plan(
            "(unstack arm1 block_d block_e)\n(stack arm1 block_d)\n",
            "p",
            &s.world,
        )
        .unwrap_err();
        assert!(
            err.to_string()
                .starts_with("p:2:1: action `stack` takes 3 arguments, found 2"),
            "{err}"
        );
        let err = read_plan("(pick-up arm1 block_z table1)\n", "p", &s.world).unwrap_err();
        assert!(
            err.to_string()
                .starts_with("p:1:15: unknown object `block_z`"),
            "{err}"
        );
    }
}
