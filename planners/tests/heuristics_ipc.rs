//! Initial-state heuristic values on small IPC tasks, compared with Fast
//! Downward's.
//!
//! The table [`FD`] was recorded with the Fast Downward installed for
//! checking (up_fast_downward, revision 7ea275526), one run per
//! configuration and task, reading the first value it prints when search
//! starts ("Initial heuristic value for hmax: N" / "New best heuristic value
//! for ff: N"):
//!
//! ```text
//! fast-downward.py domain.pddl instance-N.pddl --search 'astar(hmax())'
//! fast-downward.py domain.pddl instance-N.pddl --search 'eager_greedy([add()])'
//! fast-downward.py domain.pddl instance-N.pddl --search 'eager_greedy([ff()])'
//! fast-downward.py domain.pddl instance-N.pddl --search 'astar(lmcut())'
//! ```
//!
//! The optimal cost is the plan cost of the `astar(lmcut())` run (or of
//! `astar(blind())` where Fast Downward refuses LM-cut) when it finished
//! within 30 s.
//!
//! Our values agree with Fast Downward's except for the cases listed in
//! [`DIFFERENT`], each with its reason. Fast Downward works on a
//! finite-domain (SAS+) encoding in which mutually exclusive facts share a
//! variable; on these domains that encoding leaves the delete relaxation
//! unchanged, so h-max and h-add agree everywhere, except where the
//! translator compiles quantified preconditions into axioms. FF's relaxed
//! plan and LM-cut's cuts also depend on how ties between equally cheap
//! supporters are broken, which follows the order in which facts of equal
//! cost are settled. That order follows the fact numbering, which the
//! grounder makes Fast Downward's (its variables in its order), so the
//! values agree; the one LM-cut difference left comes from the order in
//! which our backward cut search hands operators to the incremental h-max
//! update. For it, and on every
//! task, the values are cross-checked against each other and against the
//! optimal cost: h-max ≤ LM-cut ≤ optimal cost, and for tasks without
//! conditional effects h-max ≤ FF ≤ h-add.
//!
//! Skipped (with a message) when `ARMPLAN_IPC_DIR` is not set.

mod skip;

use std::path::Path;

use planners::config::HeuristicKind;
use planners::heuristics::{create, HValue, Heuristic, HeuristicError};
use planners::state::State;
use planners::task::{Cost, Task};

/// Fast Downward's initial h-values of one task.
struct Fd {
    domain: &'static str,
    instance: u32,
    hmax: Cost,
    add: Cost,
    ff: Cost,
    /// `None`: Fast Downward refuses LM-cut (conditional effects).
    lmcut: Option<Cost>,
    /// The optimal plan cost, when Fast Downward found it within 30 s.
    optimal: Option<Cost>,
}

const fn fd(
    domain: &'static str,
    instance: u32,
    hmax: Cost,
    add: Cost,
    ff: Cost,
    lmcut: Option<Cost>,
    optimal: Option<Cost>,
) -> Fd {
    Fd {
        domain,
        instance,
        hmax,
        add,
        ff,
        lmcut,
        optimal,
    }
}

#[rustfmt::skip]
const FD: &[Fd] = &[
    //  domain                 inst hmax add  ff  lmcut     optimal
    fd("blocksworld",          1,   2,   6,   6, Some(6),  Some(6)),
    fd("blocksworld",          2,   5,  10,   6, Some(6),  Some(10)),
    fd("blocksworld",          3,   3,   8,   6, Some(6),  Some(6)),
    fd("blocksworld",          4,   5,  12,   8, Some(8),  Some(12)),
    fd("blocksworld",          5,   4,   9,   7, Some(7),  Some(10)),
    fd("blocksworld",          6,   6,  25,   9, Some(9),  Some(16)),
    fd("blocksworld",          7,   4,  20,  11, Some(11), Some(12)),
    fd("blocksworld",          8,   3,  12,  10, Some(10), Some(10)),
    fd("gripper",              1,   2,  12,   9, Some(9),  Some(11)),
    fd("gripper",              2,   2,  18,  13, Some(13), Some(17)),
    fd("gripper",              3,   2,  24,  17, Some(17), Some(23)),
    fd("logistics",            1,   6,  24,  19, Some(19), Some(20)),
    fd("logistics",            2,   6,  21,  17, Some(17), Some(19)),
    fd("logistics",            3,   6,  15,  13, Some(13), Some(15)),
    fd("logistics",            4,   6,  33,  25, Some(25), Some(27)),
    fd("depots",               1,   4,  11,  10, Some(9),  Some(10)),
    fd("depots",               2,   5,  20,  14, Some(12), Some(15)),
    fd("depots",               3,   5,  40,  25, Some(17), Some(27)),
    fd("driverlog",            1,   6,   8,   8, Some(6),  Some(7)),
    fd("driverlog",            2,   4,  24,  15, Some(13), Some(19)),
    fd("driverlog",            3,   4,  14,  11, Some(10), Some(12)),
    fd("driverlog",            4,   4,  18,  15, Some(11), Some(16)),
    fd("mystery",              1,   4,   6,   5, Some(5),  Some(5)),
    fd("mystery",              2,   3,   9,   9, Some(5),  Some(7)),
    fd("mystery",              3,   3,   6,   5, Some(4),  Some(4)),
    fd("mystery",              4,   6,  12,   9, Some(7),  None),
    fd("mystery",              5,   6,  12,   8, Some(8),  None),
    fd("elevator-adl-simple",  1,   3,   3,   3, None,     Some(4)),
    fd("elevator-adl-simple",  2,   2,   3,   3, None,     Some(3)),
    fd("elevator-adl-simple",  3,   3,   3,   3, None,     Some(4)),
    fd("elevator-adl-full",    1,   3,   3,   3, None,     Some(4)),
    fd("elevator-adl-full",    2,   2,   3,   3, None,     Some(3)),
    fd("elevator-adl-full",    3,   3,   3,   3, None,     Some(4)),
    fd("assembly-adl",         1,   6,  41,  24, None,     None),
    fd("assembly-adl",         2,   6,  52,  24, None,     None),
    fd("movie-adl",            1,   1,   7,   7, Some(7),  Some(7)),
    fd("movie-adl",            2,   1,   7,   7, Some(7),  Some(7)),
    fd("schedule-adl",         1,   1,   2,   2, Some(2),  Some(2)),
    fd("schedule-adl",         2,   1,   2,   2, Some(2),  Some(2)),
];

/// What we compute where it differs from Fast Downward.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ours {
    Value(Cost),
    /// `create` refuses the heuristic (LM-cut on conditional effects).
    Unsupported,
}

/// Our values where they differ from [`FD`], and why.
const DIFFERENT: &[(&str, u32, HeuristicKind, Ours, &str)] = &[
    // Our cut is found backwards from the operators into the goal zone,
    // so its operators reach the incremental h-max update in another order
    // than Fast Downward's forward search gives them, and the update breaks
    // one supporter tie the other way. The cuts themselves are the same
    // sets (the unit tests check every round against a forward search).
    // Both 18 and 17 are admissible (h-max 5 ≤ 18 ≤ optimal 27).
    (
        "depots",
        3,
        HeuristicKind::LmCut,
        Ours::Value(18),
        "cut order",
    ),
    // Fast Downward's translator compiles the universally quantified
    // preconditions of assembly's actions into axioms (81 rules on instance
    // 1); its h-add charges each derived atom the sum of its axiom body and
    // adds those sums wherever derived atoms are used, so facts shared by
    // several derived atoms are counted again. We expand the quantifiers
    // into plain preconditions, where each fact counts once per operator.
    // h-max and FF agree.
    (
        "assembly-adl",
        1,
        HeuristicKind::Add,
        Ours::Value(33),
        "axioms",
    ),
    (
        "assembly-adl",
        2,
        HeuristicKind::Add,
        Ours::Value(32),
        "axioms",
    ),
    // Fast Downward's translator removes the conditional effects of
    // schedule's actions on these instances (relevance analysis per
    // finite-domain variable drops the variables they change), so its
    // LM-cut accepts the task; our ground task keeps them, and LM-cut
    // refuses conditional effects, as Fast Downward's does when it sees them
    // (it refuses elevator and assembly likewise).
    (
        "schedule-adl",
        1,
        HeuristicKind::LmCut,
        Ours::Unsupported,
        "conditional effects",
    ),
    (
        "schedule-adl",
        2,
        HeuristicKind::LmCut,
        Ours::Unsupported,
        "conditional effects",
    ),
];

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

fn load(root: &Path, domain: &str, instance: u32) -> Task {
    let dom = root.join(domain).join("domain.pddl");
    let prob = root
        .join(domain)
        .join("instances")
        .join(format!("instance-{instance}.pddl"));
    let (d, p) = planners::pddl::parse_task(planners::PddlText {
        domain: &read(&dom),
        domain_file: &dom.display().to_string(),
        problem: &read(&prob),
        problem_file: &prob.display().to_string(),
    })
    .unwrap_or_else(|e| panic!("{domain} {instance}: {e}"));
    planners::ground::ground(&d, &p).unwrap_or_else(|e| panic!("{domain} {instance}: {e}"))
}

/// Our initial value of `kind`, or `Unsupported`.
fn ours(task: &Task, kind: HeuristicKind) -> Ours {
    match create(kind, task) {
        Ok(mut h) => match h.evaluate(State::initial(task).as_ref(), true) {
            HValue::Finite(v) => Ours::Value(v),
            // No task of the table is relaxed-unsolvable.
            HValue::DeadEnd => Ours::Value(Cost::MAX),
        },
        Err(HeuristicError::Unsupported { .. }) => Ours::Unsupported,
    }
}

#[test]
fn initial_values_agree_with_fast_downward() {
    let Some(root) = skip::ipc_dir("heuristics_ipc") else {
        return;
    };
    let mut failures = Vec::new();
    for row in FD {
        let task = load(&root, row.domain, row.instance);
        let name = format!("{} {}", row.domain, row.instance);
        let fd_values = [
            (HeuristicKind::HMax, Ours::Value(row.hmax)),
            (HeuristicKind::Add, Ours::Value(row.add)),
            (HeuristicKind::Ff, Ours::Value(row.ff)),
            (
                HeuristicKind::LmCut,
                row.lmcut.map_or(Ours::Unsupported, Ours::Value),
            ),
        ];
        let mut got = Vec::new();
        for (kind, fd_value) in fd_values {
            let expected = DIFFERENT
                .iter()
                .find(|d| d.0 == row.domain && d.1 == row.instance && d.2 == kind)
                .map_or(fd_value, |d| d.3);
            let value = ours(&task, kind);
            if value != expected {
                failures.push(format!(
                    "{name} {kind}: ours {value:?}, expected {expected:?} (Fast Downward {fd_value:?})"
                ));
            }
            got.push(value);
        }
        // Cross-checks that hold whatever the tie-breaking.
        let v = |o: Ours| match o {
            Ours::Value(v) => Some(v),
            Ours::Unsupported => None,
        };
        let (hmax, add, ff, lmcut) = (v(got[0]), v(got[1]), v(got[2]), v(got[3]));
        if let (Some(h), Some(l)) = (hmax, lmcut) {
            if h > l {
                failures.push(format!("{name}: h-max {h} > LM-cut {l}"));
            }
        }
        if let Some(opt) = row.optimal {
            for (what, x) in [("h-max", hmax), ("LM-cut", lmcut)] {
                if x.is_some_and(|x| x > opt) {
                    failures.push(format!("{name}: {what} {x:?} > optimal {opt}"));
                }
            }
        }
        let ordered = hmax <= ff && ff <= add;
        if !task.has_conditional_effects() && !ordered {
            failures.push(format!(
                "{name}: not h-max {hmax:?} ≤ FF {ff:?} ≤ h-add {add:?}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn ff_prefers_applicable_operators_of_its_relaxed_plan() {
    let Some(root) = skip::ipc_dir("heuristics_ipc") else {
        return;
    };
    for (domain, instance) in [
        ("blocksworld", 6),
        ("logistics", 4),
        ("depots", 3),
        ("driverlog", 2),
    ] {
        let task = load(&root, domain, instance);
        let mut ff = planners::heuristics::Ff::new(&task);
        let init = State::initial(&task);
        let h = ff.evaluate(init.as_ref(), true);
        assert!(
            h.finite().is_some_and(|h| h > 0),
            "{domain} {instance}: {h:?}"
        );
        let plan = ff.relaxed_plan();
        let cost: Cost = plan.iter().map(|&o| task.operator(o).cost).sum();
        assert_eq!(HValue::Finite(cost), h, "{domain} {instance}");
        let preferred = ff.preferred_operators();
        // Unit costs, no conditional effects: some operator of the relaxed
        // plan needs only facts of the state, and it is helpful.
        assert!(!preferred.is_empty(), "{domain} {instance}");
        for &o in preferred {
            assert!(plan.contains(&o), "{domain} {instance}");
            assert!(
                init.as_ref().contains_all(&task.operator(o).pre),
                "{domain} {instance}"
            );
        }
        let applicable_in_plan = plan
            .iter()
            .filter(|&&o| init.as_ref().contains_all(&task.operator(o).pre))
            .count();
        assert_eq!(preferred.len(), applicable_in_plan, "{domain} {instance}");
    }
}
