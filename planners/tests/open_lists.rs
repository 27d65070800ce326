//! The generic engines `eager(OPEN, ...)` and `lazy(OPEN, ...)` with Fast
//! Downward's open lists `single`, `tiebreaking`, `alt` and `type_based`:
//! spelled as the named engines are defined, they expand exactly what the
//! named engines expand; type-based exploration finds valid plans; and
//! where Fast Downward is installed, expansions equal its own on IPC
//! tasks (type-based lists included, since the random numbers are drawn
//! as Fast Downward draws them).
//!
//! The IPC part needs `ARMPLAN_IPC_DIR` and Fast Downward; it skips with
//! a visible message without them (and fails without Fast Downward when
//! `ARMPLAN_REQUIRE_FD=1`).

mod fd_support;
mod search_support;
mod skip;

use fd_support::fast_downward;
use planners::{Limits, Outcome, Planner, PlanningInput};
use search_support::{config, solve, BLOCKS};

/// c on a, a and b on the table, d on the table; goal a on b on c on d.
const FOUR: &str = "(define (problem four) (:domain blocks)
  (:objects a b c d)
  (:init (clear b) (clear c) (clear d) (on c a) (ontable a) (ontable b) (ontable d) (handempty))
  (:goal (and (on a b) (on b c) (on c d))))";

/// The statistics that pin a search: expanded, evaluated, generated,
/// reopened, dead ends, plan cost.
fn pinned(outcome: &Outcome, what: &str) -> [u64; 6] {
    match outcome {
        Outcome::Solved { plan, stats } => [
            stats.expanded,
            stats.evaluated,
            stats.generated,
            stats.reopened,
            stats.dead_ends,
            plan.cost,
        ],
        other => panic!("{what}: expected a plan, got {other:?}"),
    }
}

#[test]
fn generic_engines_spelled_as_the_named_ones_expand_the_same_states() {
    let pairs = [
        (
            "astar(lmcut())",
            "eager(tiebreaking([sum([g(), lmcut()]), lmcut()], unsafe_pruning=false), reopen_closed=true)",
        ),
        ("eager_greedy([ff()])", "eager(single(ff()))"),
        (
            "eager_greedy([ff(), goalcount()], preferred=[ff()])",
            "eager(alt([single(ff()), single(ff(), pref_only=true), single(goalcount()), single(goalcount(), pref_only=true)]), preferred=[ff()])",
        ),
        (
            "eager_wastar([add()], w=3)",
            "eager(single(sum([g(), weight(add(), 3)])), reopen_closed=true)",
        ),
        (
            "lazy_greedy([ff()], preferred=[ff()])",
            "lazy(alt([single(ff()), single(ff(), pref_only=true)], boost=1000), preferred=[ff()])",
        ),
        ("lazy_greedy([goalcount()])", "lazy(single(goalcount()))"),
        (
            "lazy_wastar([ff()], w=2, preferred=[ff()])",
            "lazy(alt([single(sum([g(), weight(ff(), 2)])), single(sum([g(), weight(ff(), 2)]), pref_only=true)], boost=1000), preferred=[ff()], reopen_closed=true)",
        ),
        (
            "lama-first",
            "let(hlm, eval_modify_costs(landmark_sum(lm_reasonable_orders_hps(lm_rhw())), cost_type=one), let(hff, eval_modify_costs(ff(), cost_type=one), lazy(alt([single(hff), single(hff, pref_only=true), single(hlm), single(hlm, pref_only=true)], boost=1000), preferred=[hff, hlm], cost_type=one)))",
        ),
    ];
    for (named, generic) in pairs {
        let a = solve(BLOCKS, FOUR, named, &Limits::default());
        let b = solve(BLOCKS, FOUR, generic, &Limits::default());
        assert_eq!(
            pinned(&a, named),
            pinned(&b, generic),
            "{named} vs {generic}"
        );
    }
}

#[test]
fn type_based_exploration_finds_valid_plans() {
    for c in [
        "lazy(alt([single(ff()), single(ff(), pref_only=true), type_based([ff(), g()])]), preferred=[ff()])",
        "eager(alt([single(goalcount()), type_based([goalcount(), g()], random_seed=42)]))",
        "lazy(type_based([g()], random_seed=0))",
        "eager(alt([tiebreaking([ff(), g()]), type_based([ff()])], boost=100), preferred=[ff()])",
    ] {
        // `solve` validates the plan independently.
        let outcome = solve(BLOCKS, FOUR, c, &Limits::default());
        let [expanded, .., cost] = pinned(&outcome, c);
        assert!(cost >= 6 && expanded >= 6, "{c}: cost {cost}, expanded {expanded}");
        // Same seed, same search.
        let again = solve(BLOCKS, FOUR, c, &Limits::default());
        assert_eq!(pinned(&outcome, c), pinned(&again, c), "{c}");
    }
}

#[test]
fn generic_engines_expand_as_fast_downward_on_ipc_tasks() {
    let test = "generic_engines_expand_as_fast_downward_on_ipc_tasks";
    let Some(root) = skip::ipc_dir(test) else {
        return;
    };
    let Some(fd) = fast_downward(test) else {
        return;
    };
    let configs = [
        "lazy(alt([single(ff()), single(ff(), pref_only=true), type_based([ff(), g()])]), preferred=[ff()])",
        "eager(alt([single(ff()), type_based([ff(), g()], random_seed=5)], boost=100), preferred=[ff()])",
        "let(hlm, eval_modify_costs(landmark_sum(lm_reasonable_orders_hps(lm_rhw())), cost_type=one), let(hff, eval_modify_costs(ff(), cost_type=one), lazy(alt([single(hff), single(hff, pref_only=true), single(hlm), single(hlm, pref_only=true), type_based([hff, g()])], boost=1000), preferred=[hff, hlm], cost_type=one)))",
        "eager(tiebreaking([sum([g(), weight(ff(), 2)]), ff()]), reopen_closed=true)",
    ];
    let tasks: &[(&str, u32)] = &[("blocksworld", 12), ("depots", 2), ("logistics", 10)];
    let mut differences = Vec::new();
    for &(domain, instance) in tasks {
        let dir = root.join(domain);
        let domain_text = std::fs::read_to_string(dir.join("domain.pddl")).unwrap();
        let problem_text =
            std::fs::read_to_string(dir.join(format!("instances/instance-{instance}.pddl")))
                .unwrap();
        let (d, p) = planners::pddl::parse_task(planners::PddlText {
            domain: &domain_text,
            domain_file: "domain.pddl",
            problem: &problem_text,
            problem_file: "problem.pddl",
        })
        .unwrap();
        for c in configs {
            let native = solve(&domain_text, &problem_text, c, &Limits::default());
            let theirs = fd
                .solve(
                    PlanningInput {
                        domain: &d,
                        problem: &p,
                    },
                    &config(c),
                    &Limits::default(),
                )
                .unwrap();
            let n = pinned(&native, &format!("native {domain} {instance} {c}"));
            let f = pinned(&theirs, &format!("fast downward {domain} {instance} {c}"));
            // Fast Downward does not report reopened states per search in
            // every version the adapter reads; compare the rest.
            let strip = |s: [u64; 6]| [s[0], s[1], s[2], s[4], s[5]];
            if strip(n) != strip(f) {
                differences.push(format!(
                    "{domain} {instance} {c}: native (expanded, evaluated, generated, dead ends, cost) {:?}, fast downward {:?}",
                    strip(n),
                    strip(f)
                ));
            }
        }
    }
    assert!(differences.is_empty(), "{}", differences.join("\n"));
}

#[test]
fn bfws_finds_valid_plans_and_reads_as_eager_search_on_its_novelty() {
    // Best-first width search (novelty over the goal and landmark
    // counts): a native engine, spelled eager(single(bfws_novelty())).
    let a = solve(BLOCKS, FOUR, "bfws()", &Limits::default());
    let b = solve(
        BLOCKS,
        FOUR,
        "eager(single(bfws_novelty()))",
        &Limits::default(),
    );
    assert_eq!(pinned(&a, "bfws()"), pinned(&b, "eager"));
    let [expanded, .., cost] = pinned(&a, "bfws()");
    assert!(
        cost >= 6 && expanded >= 6,
        "cost {cost}, expanded {expanded}"
    );
    assert_eq!(
        config("bfws()").to_string(),
        "eager(single(bfws_novelty()))"
    );
}
