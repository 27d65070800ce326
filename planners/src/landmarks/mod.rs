//! Landmarks: props (facts, or values "none of a variable's facts") that
//! every plan makes true at some point, and orderings between them, for
//! the landmark heuristics (`crate::heuristics::landmark_sum`).
//!
//! | factory | file | finds | omits relative to Fast Downward |
//! |---|---|---|---|
//! | `lm_rhw()` | `rhw` | goal facts; shared needed props of first achievers (greedy-necessary orderings); domain-transition-graph cut values (natural); disjunctive landmarks of one predicate, 2 to 4 props (greedy-necessary); natural orderings to landmarks unreachable before | the "effect always happens" test for conditional effects; landmark ids follow our order, not its hash-set order |
//! | `lm_reasonable_orders_hps(F)` | `reasonable` | `F`'s landmarks plus reasonable orderings (Hoffmann, Porteous, Sebastia 2004) | the same conditional-effect test |
//! | `lm_zg()` | `zg` | goal facts and every prop their relaxed planning graph labels hold (Zhu and Givan 2003), naturally ordered before the goal; conditional effects exactly in the relaxation | nothing; next to `lm_rhw`: no disjunctive landmarks, no greedy-necessary orderings, no orderings between non-goal landmarks, no domain-transition-graph landmarks |
//! | `lm_hm(m=1)` | `hm` | the h^1 fixpoint's landmarks (Keyder, Richter, Helmert 2010) with greedy-necessary orderings from shared preconditions of first achievers and reduced natural orderings | `m` other than 1 (no conjunctive landmarks); next to `lm_rhw`: no disjunctive or domain-transition-graph landmarks; conditional effects read as unconditional, so the landmark heuristics refuse it on tasks with them, as Fast Downward does |
//! | `lm_merged([F, ...])` | `merged` | the union of the factories' landmarks and orderings, as Fast Downward merges them (`seq-opt-bjolp` merges `lm_rhw` and `lm_hm(m=1)`) | more than four factories, reasonable orderings inside the list |
//!
//! They run on the finite-domain view of `fdr` ([`Fdr`]): the translator's
//! variables, from [`crate::task::Task::fact_var`], and its mutex groups,
//! from [`crate::task::Task::mutex_groups`]. On a hand-built task without
//! them every fact is a binary variable and only facts of one variable
//! are mutex, which finds fewer landmarks and orderings.

mod fdr;
mod graph;
mod hm;
mod merged;
mod reasonable;
mod rhw;
mod zg;

use std::fmt;

pub use fdr::{Fdr, Prop};
pub use graph::{Landmark, LandmarkGraph, Ordering};

use crate::task::Task;

/// The size of a landmark graph, as Fast Downward logs it ("Landmark graph
/// contains N landmarks, of which D are disjunctive ...", "... contains O
/// orderings").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct LandmarkStats {
    /// The number of landmarks.
    pub landmarks: usize,
    /// How many of them are disjunctive.
    pub disjunctive: usize,
    /// The number of orderings between them.
    pub orderings: usize,
}

/// A landmark factory that finds landmarks itself (the parts of
/// `lm_merged`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFactory {
    /// `lm_rhw()`.
    Rhw,
    /// `lm_zg()`.
    Zg,
    /// `lm_hm(m=1)`.
    Hm1,
}

impl BaseFactory {
    /// Whether the factory handles conditional effects; `lm_hm` treats
    /// them as unconditional, so the landmark heuristics refuse it on
    /// tasks that have them, as Fast Downward does.
    pub fn supports_conditional_effects(self) -> bool {
        self != BaseFactory::Hm1
    }
}

impl fmt::Display for BaseFactory {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            BaseFactory::Rhw => "lm_rhw()",
            BaseFactory::Zg => "lm_zg()",
            BaseFactory::Hm1 => "lm_hm(m=1)",
        })
    }
}

/// Most factories `lm_merged([...])` takes.
pub const MAX_MERGED: usize = 4;

/// A landmark factory named in a configuration: one [`BaseFactory`] or
/// `lm_merged` of several, optionally inside
/// `lm_reasonable_orders_hps(...)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LandmarkFactoryKind {
    parts: [Option<BaseFactory>; MAX_MERGED],
    /// Whether reasonable orderings are added (`lm_reasonable_orders_hps`).
    pub reasonable: bool,
}

impl LandmarkFactoryKind {
    /// `lm_rhw()`.
    pub const RHW: LandmarkFactoryKind = LandmarkFactoryKind::single(BaseFactory::Rhw, false);
    /// `lm_reasonable_orders_hps(lm_rhw())`.
    pub const RHW_REASONABLE: LandmarkFactoryKind =
        LandmarkFactoryKind::single(BaseFactory::Rhw, true);
    /// `lm_reasonable_orders_hps(lm_merged([lm_rhw(), lm_hm(m=1)]))`, the
    /// factory of `seq-opt-bjolp`.
    pub const BJOLP: LandmarkFactoryKind = LandmarkFactoryKind {
        parts: [Some(BaseFactory::Rhw), Some(BaseFactory::Hm1), None, None],
        reasonable: true,
    };

    /// The factory `base`, with reasonable orderings if `reasonable`.
    pub const fn single(base: BaseFactory, reasonable: bool) -> LandmarkFactoryKind {
        LandmarkFactoryKind {
            parts: [Some(base), None, None, None],
            reasonable,
        }
    }

    /// `lm_merged(parts)` (just the factory when there is one part);
    /// `None` for no part or more than [`MAX_MERGED`].
    pub fn merged(parts: &[BaseFactory], reasonable: bool) -> Option<LandmarkFactoryKind> {
        if parts.is_empty() || parts.len() > MAX_MERGED {
            return None;
        }
        let mut k = LandmarkFactoryKind {
            parts: [None; MAX_MERGED],
            reasonable,
        };
        for (slot, &p) in k.parts.iter_mut().zip(parts) {
            *slot = Some(p);
        }
        Some(k)
    }

    /// The factories merged, in order (one for a plain factory).
    pub fn parts(&self) -> impl Iterator<Item = BaseFactory> + '_ {
        self.parts.iter().flatten().copied()
    }

    /// Whether every part handles conditional effects.
    pub fn supports_conditional_effects(&self) -> bool {
        self.parts().all(BaseFactory::supports_conditional_effects)
    }
}

impl fmt::Display for LandmarkFactoryKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = self.parts().map(|p| p.to_string()).collect();
        let inner = if parts.len() == 1 {
            parts[0].clone()
        } else {
            format!("lm_merged([{}])", parts.join(", "))
        };
        if self.reasonable {
            write!(f, "lm_reasonable_orders_hps({inner})")
        } else {
            f.write_str(&inner)
        }
    }
}

/// A task's landmark graph with the finite-domain view it is stated in.
#[derive(Clone, Debug)]
pub struct Landmarks {
    /// The finite-domain view the landmarks' props belong to.
    pub fdr: Fdr,
    /// The landmarks and their orderings.
    pub graph: LandmarkGraph,
}

/// Runs the factory `kind` on `task`: each part, merged as Fast
/// Downward's `lm_merged` merges (see `merged`), then reasonable
/// orderings when asked for.
pub fn build(kind: LandmarkFactoryKind, task: &Task) -> Landmarks {
    let fdr = Fdr::new(task);
    let graphs: Vec<LandmarkGraph> = kind
        .parts()
        .map(|part| match part {
            BaseFactory::Rhw => rhw::lm_rhw(task, &fdr),
            BaseFactory::Zg => zg::lm_zg(task, &fdr),
            BaseFactory::Hm1 => hm::lm_hm1(task, &fdr),
        })
        .collect();
    let mut graph = if graphs.len() == 1 {
        graphs.into_iter().next().unwrap_or_default()
    } else {
        merged::merge(&graphs)
    };
    if kind.reasonable {
        reasonable::add_reasonable_orders(&fdr, &mut graph);
    }
    Landmarks { fdr, graph }
}

/// Hand-made tasks with finite-domain variables and mutex groups, for the
/// tests of the factories and of `landmark_sum`.
#[cfg(test)]
pub(crate) mod testing {
    use crate::task::{Fact, FactId, Operator, Task, TaskParts};

    fn fact(predicate: &str, args: &[&str]) -> Fact {
        Fact {
            predicate: predicate.into(),
            args: args.iter().map(|a| a.to_string()).collect(),
            negated: false,
        }
    }

    fn op(name: &str, pre: &[u32], add: &[u32], del: &[u32]) -> Operator {
        let ids = |v: &[u32]| {
            let mut v: Vec<FactId> = v.iter().map(|&f| FactId(f)).collect();
            v.sort();
            v
        };
        Operator {
            action: name.into(),
            args: vec![],
            pre: ids(pre),
            add: ids(add),
            del: ids(del),
            cond_effects: vec![],
            cost: 1,
        }
    }

    /// A truck at A or B (facts 0 = `(at t a)`, 1 = `(at t b)`, one
    /// variable), a package at A, in the truck or at B (2 = `(at p a)`,
    /// 3 = `(in p t)`, 4 = `(at p b)`, one variable); init {0, 2}, goal
    /// {4}. Operators: 0 drive-ab, 1 drive-ba, 2 load-a, 3 load-b,
    /// 4 unload-a, 5 unload-b, each of cost 1.
    pub(crate) fn truck_and_package() -> Task {
        let t = Task::from_parts(TaskParts {
            facts: vec![
                fact("at", &["t", "a"]),
                fact("at", &["t", "b"]),
                fact("at", &["p", "a"]),
                fact("in", &["p", "t"]),
                fact("at", &["p", "b"]),
            ],
            operators: vec![
                op("drive-ab", &[0], &[1], &[0]),
                op("drive-ba", &[1], &[0], &[1]),
                op("load-a", &[0, 2], &[3], &[2]),
                op("load-b", &[1, 4], &[3], &[4]),
                op("unload-a", &[0, 3], &[2], &[3]),
                op("unload-b", &[1, 3], &[4], &[3]),
            ],
            init: vec![FactId(0), FactId(2)],
            goal: vec![FactId(4)],
            uses_action_costs: false,
            fact_var: vec![0, 0, 1, 1, 1],
            mutex_groups: vec![
                vec![FactId(0), FactId(1)],
                vec![FactId(2), FactId(3), FactId(4)],
            ],
        });
        debug_assert_eq!(t.check(), Ok(()));
        t
    }

    /// Facts 0 = `(a)`, 1 = `(x 1)`, 2 = `(x 2)`, 3 = `(g)`, each its own
    /// variable; init {0}, goal {3}. Operators: 0 `(x 1) -> g`,
    /// 1 `(x 2) -> g`, 2 `a -> (x 1)`, 3 `a -> (x 2)`.
    pub(crate) fn two_ways() -> Task {
        let t = Task::from_parts(TaskParts {
            facts: vec![
                fact("a", &[]),
                fact("x", &["1"]),
                fact("x", &["2"]),
                fact("g", &[]),
            ],
            operators: vec![
                op("finish-1", &[1], &[3], &[]),
                op("finish-2", &[2], &[3], &[]),
                op("prepare-1", &[0], &[1], &[]),
                op("prepare-2", &[0], &[2], &[]),
            ],
            init: vec![FactId(0)],
            goal: vec![FactId(3)],
            uses_action_costs: false,
            fact_var: vec![],
            mutex_groups: vec![],
        });
        debug_assert_eq!(t.check(), Ok(()));
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::OpId;

    /// The landmarks as sorted strings (`!` marks goals, `|` joins the
    /// props of a disjunctive one), and the orderings as
    /// `from -type-> to`.
    fn describe(task: &Task, lms: &Landmarks) -> (Vec<String>, Vec<String>) {
        let g = &lms.graph;
        let name = |id: usize| {
            let lm = g.landmark(id);
            let props: Vec<String> = lm
                .props
                .iter()
                .map(|&p| match lms.fdr.prop_fact[p as usize] {
                    Some(f) => task.fact(f).to_string(),
                    None => format!("none{}", lms.fdr.var(p)),
                })
                .collect();
            format!("{}{}", if lm.in_goal { "!" } else { "" }, props.join("|"))
        };
        let mut nodes: Vec<String> = g.ids().into_iter().map(name).collect();
        nodes.sort();
        let mut edges = Vec::new();
        for id in g.ids() {
            for (&c, &t) in g.children(id) {
                let t = match t {
                    Ordering::GreedyNecessary => "gn",
                    Ordering::Natural => "nat",
                    Ordering::Reasonable => "r",
                };
                edges.push(format!("{} -{t}-> {}", name(id), name(c)));
            }
        }
        edges.sort();
        (nodes, edges)
    }

    #[test]
    fn rhw_on_a_truck_and_a_package() {
        // Backchaining from (at p b): its only achiever unload-b needs
        // (at t b) and (in p t) (greedy necessary); (at t b) needs (at t a)
        // (drive-ab); (in p t)'s first achiever is load-a only (load-b needs
        // the package at b already), so (at t a) and (at p a). The
        // package's domain transition graph from (at p a) to (at p b) goes
        // through (at p a) itself: a natural ordering (the one to (in p t)
        // is greedy necessary already, which is stronger).
        let t = testing::truck_and_package();
        let lms = build(LandmarkFactoryKind::RHW, &t);
        let (nodes, edges) = describe(&t, &lms);
        assert_eq!(
            nodes,
            ["!(at p b)", "(at p a)", "(at t a)", "(at t b)", "(in p t)"]
        );
        assert_eq!(
            edges,
            [
                "(at p a) -gn-> (in p t)",
                "(at p a) -nat-> !(at p b)",
                "(at t a) -gn-> (at t b)",
                "(at t a) -gn-> (in p t)",
                "(at t b) -gn-> !(at p b)",
                "(in p t) -gn-> !(at p b)",
            ]
        );
        // Achievers of (in p t): both loads may achieve it; first achiever
        // is load-a (op 2) only.
        let g = &lms.graph;
        let in_truck = g
            .simple(lms.fdr.fact_prop[3])
            .expect("(in p t) is a landmark");
        assert_eq!(g.landmark(in_truck).possible_achievers, [OpId(2), OpId(3)]);
        assert_eq!(g.landmark(in_truck).first_achievers, [OpId(2)]);
        // Every candidate for a reasonable ordering here is already
        // ordered more strongly (or does not interfere).
        let with_r = build(LandmarkFactoryKind::RHW_REASONABLE, &t);
        assert_eq!(describe(&t, &with_r), (nodes, edges));
    }

    #[test]
    fn rhw_finds_a_disjunctive_landmark_of_one_predicate() {
        // g is reached by finish-1 (needs (x 1)) or finish-2 (needs
        // (x 2)): no shared precondition, but {(x 1), (x 2)} is a
        // disjunctive landmark (both of predicate x); both ways to it need
        // (a). Both finish operators set g's binary variable without
        // testing it, so it still has its initial value "not g" (the none
        // value of variable 3, Fast Downward's NegatedAtom) when g is first
        // achieved: a greedy-necessary landmark, true initially.
        let t = testing::two_ways();
        let lms = build(LandmarkFactoryKind::RHW_REASONABLE, &t);
        let (nodes, edges) = describe(&t, &lms);
        assert_eq!(nodes, ["!(g)", "(a)", "(x 1)|(x 2)", "none3"]);
        assert_eq!(
            edges,
            [
                "(a) -gn-> (x 1)|(x 2)",
                "(x 1)|(x 2) -gn-> !(g)",
                "none3 -gn-> !(g)"
            ]
        );
        assert_eq!(lms.graph.num_disjunctive(), 1);
    }

    #[test]
    fn blocks_tower_gets_the_reasonable_ordering_and_fast_downwards_counts() {
        // Three blocks on the table, goal the tower a on b on c. Stacking a
        // on b first means unstacking it to put b on c: (on b c) is
        // reasonably ordered before (on a b) (every achiever of (on b c),
        // stack b c, adds (clear b), which is mutex with (on a b)), never
        // the other way round. Fast Downward's log for this task: 10
        // landmarks, 0 disjunctive; 12 orderings from lm_rhw, 15 with
        // reasonable orderings.
        let domain = BLOCKS;
        let problem = "(define (problem tower) (:domain blocks)
            (:objects a b c - block)
            (:init (clear a) (clear b) (clear c) (ontable a) (ontable b) (ontable c) (handempty))
            (:goal (and (on a b) (on b c))))";
        let (d, p) = crate::pddl::parse_task(crate::PddlText {
            domain,
            domain_file: "d.pddl",
            problem,
            problem_file: "p.pddl",
        })
        .expect("parses");
        let t = crate::ground::ground(&d, &p).expect("grounds");
        let rhw = build(LandmarkFactoryKind::RHW, &t);
        let lms = build(LandmarkFactoryKind::RHW_REASONABLE, &t);
        let (_, edges) = describe(&t, &lms);
        assert!(
            edges.contains(&"!(on b c) -r-> !(on a b)".to_string()),
            "{edges:?}"
        );
        assert!(
            !edges.iter().any(|e| e.starts_with("!(on a b) -")),
            "{edges:?}"
        );
        // Greedy necessary: the preconditions of pick-up and stack; natural:
        // a block leaves the table before it is stacked (its position's
        // domain transition graph passes through holding, already greedy
        // necessary, from ontable); reasonable: (on b c) and what it needs
        // after (holding b) is achieved (ontable b, holding b, both mutex
        // with or deleted by reaching the tower's top first).
        assert_eq!(
            edges,
            [
                "!(on b c) -r-> !(on a b)",
                "(clear a) -gn-> (holding a)",
                "(clear b) -gn-> !(on a b)",
                "(clear b) -gn-> (holding b)",
                "(clear c) -gn-> !(on b c)",
                "(handempty) -gn-> (holding a)",
                "(handempty) -gn-> (holding b)",
                "(holding a) -gn-> !(on a b)",
                "(holding b) -gn-> !(on b c)",
                "(holding b) -r-> !(on a b)",
                "(ontable a) -gn-> (holding a)",
                "(ontable a) -nat-> !(on a b)",
                "(ontable b) -gn-> (holding b)",
                "(ontable b) -nat-> !(on b c)",
                "(ontable b) -r-> !(on a b)",
            ]
        );
        assert_eq!(
            (lms.graph.len(), lms.graph.num_disjunctive()),
            (FD_TOWER.0, FD_TOWER.1)
        );
        assert_eq!(rhw.graph.num_orderings(), FD_TOWER.2);
        assert_eq!(lms.graph.num_orderings(), FD_TOWER.3);
    }

    /// Fast Downward's counts for the tower task: landmarks, disjunctive,
    /// orderings of lm_rhw, orderings with reasonable orderings.
    const FD_TOWER: (usize, usize, usize, usize) = (10, 0, 12, 15);

    /// Four-operator blocksworld.
    pub(crate) const BLOCKS: &str = r#"(define (domain blocks)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)
               (handempty) (holding ?x - block))
  (:action pick-up :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
"#;

    #[test]
    fn zg_labels_give_every_prop_before_the_goal_natural_orderings_only() {
        // Labels: (at t b) {(at t a)}, (in p t) {(at t a), (at p a)} from
        // load-a; unload-b gives (at p b) all four plus itself. Only
        // natural orderings into the goal.
        let t = testing::truck_and_package();
        let lms = build(LandmarkFactoryKind::single(BaseFactory::Zg, false), &t);
        let (nodes, edges) = describe(&t, &lms);
        assert_eq!(
            nodes,
            ["!(at p b)", "(at p a)", "(at t a)", "(at t b)", "(in p t)"]
        );
        assert_eq!(
            edges,
            [
                "(at p a) -nat-> !(at p b)",
                "(at t a) -nat-> !(at p b)",
                "(at t b) -nat-> !(at p b)",
                "(in p t) -nat-> !(at p b)",
            ]
        );
        // Two ways to (g): the labels of (x 1) and (x 2) intersect to
        // {(a)}; no disjunctive landmark, unlike lm_rhw.
        let t = testing::two_ways();
        let lms = build(LandmarkFactoryKind::single(BaseFactory::Zg, false), &t);
        assert_eq!(
            describe(&t, &lms),
            (
                vec!["!(g)".into(), "(a)".into()],
                vec!["(a) -nat-> !(g)".into()]
            )
        );
        let g = lms
            .graph
            .simple(lms.fdr.fact_prop[3])
            .expect("goal landmark");
        assert_eq!(lms.graph.landmark(g).first_achievers, [OpId(0), OpId(1)]);
    }

    #[test]
    fn hm1_orders_shared_preconditions_greedy_necessarily_and_reduces_the_rest() {
        // h^1 landmarks: LM(at t b) = {(at t a)}, LM(in p t) = {(at t a),
        // (at p a)}, LM(at p b) = all four. First achievers: drive-ab,
        // load-a (load-b needs (at p b), a landmark of (in p t) there),
        // unload-b. Their preconditions are greedy-necessary; reducing
        // LM(at p b) by them and by what (at t b) and (in p t) imply leaves
        // (at t a) and (at p a) as natural orderings.
        let t = testing::truck_and_package();
        let lms = build(LandmarkFactoryKind::single(BaseFactory::Hm1, false), &t);
        let (nodes, edges) = describe(&t, &lms);
        assert_eq!(
            nodes,
            ["!(at p b)", "(at p a)", "(at t a)", "(at t b)", "(in p t)"]
        );
        assert_eq!(
            edges,
            [
                "(at p a) -gn-> (in p t)",
                "(at p a) -nat-> !(at p b)",
                "(at t a) -gn-> (at t b)",
                "(at t a) -gn-> (in p t)",
                "(at t a) -nat-> !(at p b)",
                "(at t b) -gn-> !(at p b)",
                "(in p t) -gn-> !(at p b)",
            ]
        );
        let g = &lms.graph;
        let in_truck = g.simple(lms.fdr.fact_prop[3]).expect("(in p t)");
        assert_eq!(g.landmark(in_truck).first_achievers, [OpId(2)]);
        assert_eq!(g.landmark(in_truck).possible_achievers, [OpId(2), OpId(3)]);
        let t = testing::two_ways();
        let lms = build(LandmarkFactoryKind::single(BaseFactory::Hm1, false), &t);
        assert_eq!(
            describe(&t, &lms),
            (
                vec!["!(g)".into(), "(a)".into()],
                vec!["(a) -nat-> !(g)".into()]
            )
        );
    }

    #[test]
    fn merged_takes_the_union_of_landmarks_and_orderings() {
        // lm_rhw's six orderings on the truck task plus h^1's natural
        // (at t a) -> (at p b); on two ways, lm_rhw's disjunctive landmark
        // (no prop of it is a simple landmark of either) with its
        // orderings, and both factories' ordering from (a) to (g), the
        // greedy-necessary one of lm_rhw being none.
        let t = testing::truck_and_package();
        let lms = build(LandmarkFactoryKind::BJOLP, &t);
        let rhw = build(LandmarkFactoryKind::RHW_REASONABLE, &t);
        let (nodes, edges) = describe(&t, &lms);
        assert_eq!(nodes, describe(&t, &rhw).0);
        assert_eq!(edges.len(), 7, "{edges:?}");
        assert!(edges.contains(&"(at t a) -nat-> !(at p b)".to_string()));
        let t = testing::two_ways();
        let kind = LandmarkFactoryKind::merged(&[BaseFactory::Zg, BaseFactory::Rhw], false)
            .expect("two parts");
        let (nodes, edges) = describe(&t, &build(kind, &t));
        assert_eq!(nodes, ["!(g)", "(a)", "(x 1)|(x 2)", "none3"]);
        assert_eq!(
            edges,
            [
                "(a) -gn-> (x 1)|(x 2)",
                "(a) -nat-> !(g)",
                "(x 1)|(x 2) -gn-> !(g)",
                "none3 -gn-> !(g)"
            ]
        );
        assert_eq!(kind.to_string(), "lm_merged([lm_zg(), lm_rhw()])");
        assert_eq!(
            LandmarkFactoryKind::BJOLP.to_string(),
            "lm_reasonable_orders_hps(lm_merged([lm_rhw(), lm_hm(m=1)]))"
        );
    }
}
