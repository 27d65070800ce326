//! Grounding: from the typed AST to a ground STRIPS task.
//!
//! [`ground`] turns a [`Domain`] and a [`Problem`] into a [`Task`] whose
//! facts, operators, initial state and goal are what search and heuristics
//! work on. The stages, one file each:
//!
//! 1. `universe`: objects (constants and problem objects) and types;
//! 2. `normalize`: conditions in negation normal form, effects flattened
//!    into groups, names resolved to indices;
//! 3. `program` and `reachability`: the relaxed task as Datalog rules
//!    and its least model, computed semi-naively: which atoms and which
//!    action bindings are relaxed-reachable (instantiation by reachability,
//!    as Fast Downward's translator and pyperplan do, never by the
//!    Cartesian product of parameter domains);
//! 4. `instantiate`: each reachable binding's precondition and effect
//!    conditions evaluated with quantifiers expanded and static atoms
//!    decided, split into disjunctive normal form;
//! 5. `invariants`: mutex groups by lifted invariant synthesis, over the
//!    relaxed model's atoms;
//! 6. `finalize`: complementary facts for negative conditions, removal of
//!    operators whose precondition breaks a mutex group, ground relaxed
//!    reachability, removal of static facts and of operators that can
//!    never apply or do nothing, and the final numbering, in Fast
//!    Downward's `(variable, value)` order (`sas_order`).
//!
//! How names map across layers:
//!
//! | PDDL (AST)                                   | ground [`Task`]                                         |
//! |----------------------------------------------|---------------------------------------------------------|
//! | `Domain.constants` + `Problem.objects`       | the names in `Fact.args` and `Operator.args`            |
//! | a reachable fluent atom `(on a b)`           | `Task.facts[i]` = `Fact { predicate: "on", args: [a, b], negated: false }` |
//! | `(not (on a b))` in a condition or the goal  | a complement `Fact { .., negated: true }`               |
//! | a static atom (predicate no action changes) | nothing: decided during grounding                       |
//! | `Problem.init`                               | `Task.init` (plus complements of atoms false initially) |
//! | `Problem.goal`                               | `Task.goal` (must be a conjunction after expansion)     |
//! | action schema + parameter binding            | `Operator.action` + `Operator.args` (plan name)         |
//! | one disjunct of that binding's precondition  | one `Operator`, same `action` and `args`                |
//! | `:precondition`                              | `Operator.pre` (fluent literals only)                   |
//! | unconditional `:effect` literals             | `Operator.add` / `Operator.del`                         |
//! | `(when c e)`, `(forall (?x) (when c e))`     | `Operator.cond_effects`, one per ground instance and disjunct of `c` |
//! | `(increase (total-cost) x)` with `:metric`   | `Operator.cost` (sum of the increases, 0 without any); 1 without `:metric` |
//!
//! What the task leaves out, as Fast Downward's translator does:
//! operators and conditional effects that relaxed reachability shows can
//! never fire, static facts, operators without any effect, and (unless
//! [`GroundOptions::prune_irrelevant`] is off) operators and facts that
//! cannot matter for the goal. When some goal fact can never become true
//! the task is unsolvable: it then has no operators, and its goal keeps the
//! unreachable facts (false initially, added by nothing), so that callers
//! can report them.
//!
//! The operator counts are comparable with the translator's ("Translator
//! operators"), and equal on most IPC domains (see `tests/ground_ipc.rs`).
//! They differ where the translator splits or prunes differently: it
//! compiles universally quantified preconditions into axioms, and judges
//! relevance per finite-domain variable rather than per fact. Our fact count is STRIPS atoms (plus complements); the
//! translator's is values of finite-domain variables.
//!
//! Grounding never panics on a task the parser accepted, and fails cleanly
//! ([`GroundError::TooLarge`]) instead of exhausting memory on a huge one.

mod finalize;
mod instantiate;
mod invariants;
mod normalize;
mod print;
mod program;
mod reachability;
mod sas_order;
mod universe;

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use crate::pddl::ast::{Domain, Problem};
use crate::task::Task;

pub use print::print_task;

use instantiate::{dnf, AtomId, Instantiator, Lit};
use normalize::{Formula, Predicates, Scope};
use program::Program;
use universe::{ObjId, Universe};

/// Why a task could not be grounded.
#[derive(Debug, thiserror::Error)]
pub enum GroundError {
    /// The ground task would exceed a cap of [`GroundOptions`].
    #[error("ground task too large: more than {limit} {what}")]
    TooLarge {
        /// What there are too many of (atoms, operators, ...).
        what: &'static str,
        /// The cap.
        limit: usize,
    },
    /// The cancel flag of [`GroundOptions`] was set.
    #[error("grounding cancelled")]
    Cancelled,
    /// Valid PDDL that the grounder does not handle (a goal that stays
    /// disjunctive after expansion, a conditional action cost).
    #[error("unsupported: {0}")]
    Unsupported(String),
    /// Input the semantic checks should have refused (an undefined name, a
    /// missing or negative action cost).
    #[error("{0}")]
    Invalid(String),
}

/// Caps and controls of one grounding.
#[derive(Clone, Debug)]
pub struct GroundOptions {
    /// Most ground operators (and relaxed-reachable action bindings).
    pub max_operators: usize,
    /// Most facts (and relaxed-reachable atoms).
    pub max_facts: usize,
    /// Most disjuncts one condition may expand into in disjunctive normal
    /// form.
    pub max_disjuncts: usize,
    /// Most instances of quantified conditions and `forall` effects that
    /// grounding may expand in total.
    pub max_quantifier_instances: usize,
    /// Whether to remove operators and facts that cannot matter for the
    /// goal (see the module documentation). Plans of the pruned task are
    /// plans of the full one, and a task has a plan iff its pruned task
    /// has.
    pub prune_irrelevant: bool,
    /// Set to true from another thread to stop grounding with
    /// [`GroundError::Cancelled`].
    pub cancel: Option<Arc<AtomicBool>>,
}

impl Default for GroundOptions {
    fn default() -> GroundOptions {
        GroundOptions {
            max_operators: 5_000_000,
            max_facts: 5_000_000,
            max_disjuncts: 4096,
            max_quantifier_instances: 50_000_000,
            prune_irrelevant: true,
            cancel: None,
        }
    }
}

/// Grounds `problem` with the default [`GroundOptions`].
pub fn ground(domain: &Domain, problem: &Problem) -> Result<Task, GroundError> {
    ground_with(domain, problem, &GroundOptions::default())
}

/// Grounds `problem` (see the module documentation).
pub fn ground_with(
    domain: &Domain,
    problem: &Problem,
    options: &GroundOptions,
) -> Result<Task, GroundError> {
    let cancel = options.cancel.as_deref();
    let mut universe = Universe::new(domain, problem);
    let preds = Predicates::new(domain);
    let actions = domain
        .actions
        .iter()
        .map(|a| normalize::action(a, &mut universe, &preds))
        .collect::<Result<Vec<_>, _>>()?;
    let (goal, goal_vars) = {
        let mut scope = Scope::new(&mut universe, &preds, "the goal".into());
        let g = scope.condition(&problem.goal, true)?;
        (g, scope.num_vars)
    };
    let (program, model) = explore(&actions, &preds, &universe, problem, options)?;

    let mut inst = Instantiator::new(
        &universe,
        &preds,
        &model,
        problem,
        options.max_disjuncts,
        options.max_quantifier_instances,
    )?;
    let use_costs = problem.metric.is_some();
    let mut ops = Vec::new();
    for (ai, action) in actions.iter().enumerate() {
        let rel = &model.relations[program.action_pred(ai) as usize];
        inst.operators(
            ai,
            action,
            rel.iter().map(|t| t.to_vec()),
            instantiate::OperatorLimits {
                use_costs,
                max_operators: options.max_operators,
                cancel,
            },
            &mut ops,
        )?;
    }

    let goal_lits = ground_goal(&mut inst, &goal, goal_vars, options)?;
    let init = initial_atoms(&program, &preds, &mut inst);
    let mut atoms = std::mem::take(&mut inst.atoms);
    let lifted = Lifted {
        actions: &actions,
        preds: &preds,
        universe: &universe,
        problem,
    };
    let groups = mutex_groups(&lifted, &program, &model, options, &mut atoms)?;
    finalize::finalize(
        ops,
        finalize::Inputs {
            universe: &universe,
            preds: &preds,
            action_names: actions.iter().map(|a| a.name.clone()).collect(),
            atoms: &atoms,
            init,
            goal: goal_lits,
            uses_action_costs: use_costs,
            max_facts: options.max_facts,
            max_dnf: options.max_disjuncts,
            prune_irrelevant: options.prune_irrelevant,
            groups,
        },
    )
}

/// The goal as one conjunction of literals over reachable atoms. A goal
/// false in every reachable state keeps the atoms that make it so, so
/// that the task shows why it is unsolvable.
fn ground_goal(
    inst: &mut Instantiator<'_>,
    goal: &Formula,
    goal_vars: u32,
    options: &GroundOptions,
) -> Result<Vec<Lit>, GroundError> {
    let mut binding = vec![ObjId(0); goal_vars as usize];
    let g = inst.eval(goal, &mut binding);
    inst.check_budget()?;
    let mut terms = dnf(&g, options.max_disjuncts)?;
    if terms.is_empty() {
        // The goal is false in every reachable state: keep the atoms that
        // make it so, so that the task shows why it is unsolvable.
        let g = inst.eval_keeping_false(goal, &mut binding);
        inst.check_budget()?;
        terms = dnf(&g, options.max_disjuncts)?;
        terms.truncate(1);
    }
    if terms.len() > 1 {
        return Err(GroundError::Unsupported(format!(
            "the goal is a disjunction of {} conjunctions after expanding quantifiers; only conjunctive goals can be grounded",
            terms.len()
        )));
    }
    Ok(terms.pop().unwrap_or_default())
}

/// The initial atoms: every fluent atom of `:init`, and the static ones
/// that a goal literal kept (a complement's initial value depends on
/// them).
fn initial_atoms(
    program: &Program,
    preds: &Predicates,
    inst: &mut Instantiator<'_>,
) -> Vec<AtomId> {
    let mut init = Vec::new();
    for (p, args) in &program.facts {
        if (*p as usize) < preds.len() {
            if preds.fluent[*p as usize] {
                init.push(inst.atoms.intern(*p, args));
            } else if let Some(a) = inst.atoms.get(*p, args) {
                init.push(a);
            }
        }
    }
    init
}

/// The relaxed task of `actions` as Datalog rules and its least model,
/// within the caps of `options`.
pub(crate) fn explore(
    actions: &[normalize::NormAction],
    preds: &Predicates,
    universe: &Universe,
    problem: &Problem,
    options: &GroundOptions,
) -> Result<(program::Program, reachability::Model), GroundError> {
    let program = program::build(actions, preds, universe, problem)?;
    let model = reachability::evaluate(
        &program.arities,
        &program.rules,
        &program.facts,
        universe.num_objects(),
        &reachability::EvalLimits {
            first_action_pred: program.first_action_pred,
            max_atoms: options.max_facts,
            max_actions: options.max_operators,
            cancel: options.cancel.as_deref(),
        },
    )?;
    Ok((program, model))
}

/// The normalized task before grounding.
#[derive(Clone, Copy)]
struct Lifted<'a> {
    actions: &'a [normalize::NormAction],
    preds: &'a Predicates,
    universe: &'a Universe,
    problem: &'a Problem,
}

/// The mutex groups of invariant synthesis, over interned atoms (see
/// `invariants`). Groups are instantiated over the atoms of a relaxed
/// exploration that ignores negative conditions, as Fast Downward's
/// translator does, because which groups become variables depends on
/// their sizes; that exploration is run again only when some action has a
/// negative condition.
fn mutex_groups(
    lifted: &Lifted<'_>,
    program: &program::Program,
    model: &reachability::Model,
    options: &GroundOptions,
    atoms: &mut instantiate::Atoms,
) -> Result<Vec<Vec<instantiate::AtomId>>, GroundError> {
    let Lifted {
        actions,
        preds,
        universe,
        problem,
    } = *lifted;
    let invs = invariants::synthesize(actions, preds, invariants::DEFAULT_MAX_CANDIDATES);
    if invs.is_empty() {
        return Ok(Vec::new());
    }
    let relaxed = invariants::without_negative_conditions(actions);
    let same = relaxed.iter().zip(actions).all(|(r, a)| {
        r.pre == a.pre
            && r.effects
                .iter()
                .zip(&a.effects)
                .all(|(x, y)| x.cond == y.cond)
    });
    let relaxed_model;
    let model = if same {
        model
    } else {
        relaxed_model = explore(&relaxed, preds, universe, problem, options)?.1;
        &relaxed_model
    };
    let mut init = Vec::new();
    for (p, args) in &program.facts {
        if (*p as usize) < preds.len() && preds.fluent[*p as usize] {
            init.push((*p, args.clone()));
        }
    }
    let mut reachable = Vec::new();
    for p in 0..preds.len() {
        if preds.fluent[p] {
            for t in model.relations[p].iter() {
                reachable.push((p as u32, t.to_vec()));
            }
        }
    }
    Ok(invariants::groups(&invs, &init, &reachable)
        .into_iter()
        .map(|g| {
            // Atoms only the exploration without negative conditions
            // reaches are interned too: they count for the cover's group
            // sizes, and no operator uses them.
            g.into_iter()
                .map(|(p, args)| atoms.intern(p, &args))
                .collect()
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pddl::parse_task;
    use crate::task::Cost;

    fn ground_text(domain: &str, problem: &str) -> Result<Task, GroundError> {
        let (d, p) = parse_task(crate::PddlText {
            domain,
            domain_file: "d.pddl",
            problem,
            problem_file: "p.pddl",
        })
        .expect("test task parses");
        ground(&d, &p)
    }

    fn printed(domain: &str, problem: &str) -> String {
        let task = ground_text(domain, problem).expect("test task grounds");
        assert_eq!(task.check(), Ok(()));
        print_task(&task)
    }

    /// Like `printed`, but keeping what is irrelevant for the goal.
    fn printed_full(domain: &str, problem: &str) -> String {
        let (d, p) = parse_task(crate::PddlText {
            domain,
            domain_file: "d.pddl",
            problem,
            problem_file: "p.pddl",
        })
        .expect("test task parses");
        let options = GroundOptions {
            prune_irrelevant: false,
            ..GroundOptions::default()
        };
        let task = ground_with(&d, &p, &options).expect("test task grounds");
        assert_eq!(task.check(), Ok(()));
        print_task(&task)
    }

    const MOVE: &str = "(define (domain move)
      (:requirements :strips :typing)
      (:types place)
      (:predicates (at ?p - place) (road ?a ?b - place) (visited ?p - place))
      (:action go
        :parameters (?a ?b - place)
        :precondition (and (at ?a) (road ?a ?b))
        :effect (and (not (at ?a)) (at ?b) (visited ?b))))";

    /// A truck `t` between places `a` and `b`, a package `p`. Invariant
    /// synthesis finds {at(t, ?)} and {at(p, ?), in(p, ?)}; both become
    /// finite-domain variables, values in name order. The causal graph has
    /// one arc, truck -> package (loading needs the truck's place), so the
    /// truck's variable comes first although its atoms sort after the
    /// package's. `check` needs the truck at two places at once, which
    /// the mutex group rules out: it is dropped before reachability, so
    /// `(checked)` is unreachable (relaxed reachability alone would reach
    /// it, and the irrelevant operators are kept here).
    #[test]
    fn facts_are_numbered_by_fast_downwards_variables_and_mutex_violations_dropped() {
        let domain = "(define (domain truck)
          (:requirements :strips :typing :equality)
          (:types place locatable - object truck package - locatable)
          (:predicates (at ?x - locatable ?l - place) (in ?p - package ?t - truck) (checked))
          (:action drive :parameters (?t - truck ?from ?to - place)
            :precondition (at ?t ?from)
            :effect (and (at ?t ?to) (not (at ?t ?from))))
          (:action load :parameters (?p - package ?t - truck ?l - place)
            :precondition (and (at ?t ?l) (at ?p ?l))
            :effect (and (in ?p ?t) (not (at ?p ?l))))
          (:action unload :parameters (?p - package ?t - truck ?l - place)
            :precondition (and (at ?t ?l) (in ?p ?t))
            :effect (and (at ?p ?l) (not (in ?p ?t))))
          (:action check :parameters (?t - truck ?l1 ?l2 - place)
            :precondition (and (at ?t ?l1) (at ?t ?l2) (not (= ?l1 ?l2)))
            :effect (checked)))";
        let problem = "(define (problem move-p) (:domain truck)
          (:objects t - truck p - package a b - place)
          (:init (at t a) (at p a))
          (:goal (at p b)))";
        let text = printed_full(domain, problem);
        let facts: Vec<&str> = text.lines().skip(1).take(5).collect();
        assert_eq!(
            facts,
            [
                "  0 (at t a)",
                "  1 (at t b)",
                "  2 (at p a)",
                "  3 (at p b)",
                "  4 (in p t)"
            ],
            "{text}"
        );
        assert!(text.starts_with("facts: 5\n"), "{text}");
        assert!(!text.contains("check"), "{text}");
        assert!(!text.contains("(checked)"), "{text}");
    }

    #[test]
    fn strips_task_by_reachability_with_static_roads_compiled_away() {
        // Roads x->y, y->z, and w->x from the unreachable w: only the two
        // reachable moves are instantiated; `road` is static and vanishes.
        let problem = "(define (problem p) (:domain move)
          (:objects w x y z - place)
          (:init (at x) (road x y) (road y z) (road w x))
          (:goal (visited z)))";
        assert_eq!(
            printed_full(MOVE, problem),
            "facts: 5
  0 (at x)
  1 (at y)
  2 (at z)
  3 (visited z)
  4 (visited y)
init: (at x)
goal: (visited z)
operators: 2
  (go x y) cost 1
    pre: (at x)
    add: (at y) (visited y)
    del: (at x)
  (go y z) cost 1
    pre: (at y)
    add: (at z) (visited z)
    del: (at y)
"
        );
    }

    #[test]
    fn irrelevant_operators_are_pruned_unless_asked_not_to() {
        // From x one can go to y (towards the goal) or to q (a dead end
        // that matters for nothing).
        let problem = "(define (problem p) (:domain move)
          (:objects x y q - place)
          (:init (at x) (road x y) (road x q))
          (:goal (at y)))";
        let (d, p) = parse_task(crate::PddlText {
            domain: MOVE,
            domain_file: "d",
            problem,
            problem_file: "p",
        })
        .unwrap();
        let pruned = ground(&d, &p).unwrap();
        let names: Vec<String> = pruned.operators().iter().map(|o| o.plan_name()).collect();
        assert_eq!(names, ["(go x y)"]);
        // `(visited y)` is added but never needed: gone from the facts.
        let facts: Vec<String> = pruned.facts().iter().map(|f| f.to_string()).collect();
        assert_eq!(facts, ["(at x)", "(at y)"]);
        let options = GroundOptions {
            prune_irrelevant: false,
            ..GroundOptions::default()
        };
        let full = ground_with(&d, &p, &options).unwrap();
        let names: Vec<String> = full.operators().iter().map(|o| o.plan_name()).collect();
        assert_eq!(names, ["(go x q)", "(go x y)"]);
        // Sorted by name: the task's own order is Fast Downward's.
        let mut facts: Vec<String> = full.facts().iter().map(|f| f.to_string()).collect();
        facts.sort();
        assert_eq!(
            facts,
            ["(at q)", "(at x)", "(at y)", "(visited q)", "(visited y)"]
        );
    }

    #[test]
    fn unreachable_goal_leaves_no_operators_and_keeps_the_goal_fact() {
        let problem = "(define (problem p) (:domain move)
          (:objects x y z - place)
          (:init (at x) (road x y))
          (:goal (visited z)))";
        assert_eq!(
            printed(MOVE, problem),
            "facts: 1
  0 (visited z)
init:
goal: (visited z)
operators: 0
"
        );
    }

    const SWITCH: &str = "(define (domain switch)
      (:requirements :adl)
      (:types lamp)
      (:constants master - lamp)
      (:predicates (on ?l - lamp) (broken ?l - lamp) (power))
      (:action toggle
        :parameters (?l - lamp)
        :precondition (and (not (broken ?l)) (or (power) (= ?l master)))
        :effect (and (when (on ?l) (not (on ?l)))
                     (when (not (on ?l)) (on ?l))))
      (:action cut
        :parameters ()
        :precondition (power)
        :effect (and (not (power))
                     (forall (?l - lamp) (when (not (= ?l master)) (not (on ?l)))))))";

    #[test]
    fn adl_negation_disjunction_equality_and_conditional_effects() {
        // Lamps `master` (a domain constant) and `a`; `b` is broken (a
        // static negative precondition, decided while grounding). `on` is
        // tested negatively, so it gets complement facts kept in step by
        // every operator that changes it. `toggle a` needs `(power)`;
        // `toggle master` has a disjunction that is true by equality.
        // `cut` switches off every lamp but `master`: `a` unconditionally,
        // and `b`, which can never be on, not at all.
        let problem = "(define (problem p) (:domain switch)
          (:objects a b - lamp)
          (:init (power) (broken b) (on a))
          (:goal (and (on master) (not (on a)))))";
        assert_eq!(
            printed(SWITCH, problem),
            "facts: 5
  0 (power)
  1 (on master)
  2 (not (on master))
  3 (on a)
  4 (not (on a))
init: (power) (not (on master)) (on a)
goal: (on master) (not (on a))
operators: 3
  (cut) cost 1
    pre: (power)
    add: (not (on a))
    del: (power) (on a)
  (toggle a) cost 1
    pre: (power)
    when (on a): add (not (on a)); del (on a)
    when (not (on a)): add (on a); del (not (on a))
  (toggle master) cost 1
    when (on master): add (not (on master)); del (on master)
    when (not (on master)): add (on master); del (not (on master))
"
        );
    }

    #[test]
    fn disjunctive_precondition_splits_into_operators_with_one_plan_name() {
        let domain = "(define (domain d)
          (:requirements :adl)
          (:predicates (p) (q) (r) (done))
          (:action go :parameters ()
            :precondition (and (r) (or (p) (q)))
            :effect (done))
          (:action setp :parameters () :precondition (r) :effect (p))
          (:action setq :parameters () :precondition (r) :effect (q)))";
        let problem = "(define (problem x) (:domain d) (:init (r)) (:goal (done)))";
        let task = ground_text(domain, problem).unwrap();
        let go: Vec<String> = task
            .operators()
            .iter()
            .filter(|o| o.action == "go")
            .map(|o| {
                format!(
                    "{} {}",
                    o.plan_name(),
                    o.pre
                        .iter()
                        .map(|&f| task.fact(f).to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                )
            })
            .collect();
        // `(r)` is static (true, never changed) and disappears.
        assert_eq!(go, ["(go) (p)", "(go) (q)"]);
    }

    #[test]
    fn quantified_precondition_expands_over_typed_objects() {
        let domain = "(define (domain d)
          (:requirements :adl :typing)
          (:types item)
          (:predicates (ready ?i - item) (shipped))
          (:action prepare :parameters (?i - item) :effect (ready ?i))
          (:action ship :parameters ()
            :precondition (forall (?i - item) (ready ?i))
            :effect (shipped)))";
        let problem =
            "(define (problem x) (:domain d) (:objects i1 i2 - item) (:init) (:goal (shipped)))";
        let task = ground_text(domain, problem).unwrap();
        let ship = task
            .operators()
            .iter()
            .find(|o| o.action == "ship")
            .unwrap();
        let mut pre: Vec<String> = ship.pre.iter().map(|&f| task.fact(f).to_string()).collect();
        pre.sort();
        assert_eq!(pre, ["(ready i1)", "(ready i2)"]);
    }

    #[test]
    fn complements_follow_adds_that_win_over_deletes() {
        // `flip` deletes (p) unconditionally and adds it back when (q): when
        // both happen, (p) stays true, so (not p) must be added only when
        // (q) is false, which needs the complement of (q) in turn.
        let domain = "(define (domain d)
          (:requirements :adl)
          (:predicates (p) (q) (goal-reached))
          (:action flip :parameters () :precondition (p)
            :effect (and (not (p)) (when (q) (p))))
          (:action setq :parameters () :effect (q))
          (:action finish :parameters () :precondition (not (p)) :effect (goal-reached)))";
        let problem = "(define (problem x) (:domain d) (:init (p)) (:goal (goal-reached)))";
        assert_eq!(
            printed(domain, problem),
            "facts: 5
  0 (q)
  1 (not (q))
  2 (p)
  3 (not (p))
  4 (goal-reached)
init: (not (q)) (p)
goal: (goal-reached)
operators: 3
  (finish) cost 1
    pre: (not (p))
    add: (goal-reached)
  (flip) cost 1
    pre: (p)
    del: (p)
    when (q): add (p)
    when (not (q)): add (not (p))
  (setq) cost 1
    add: (q)
    del: (not (q))
"
        );
    }

    #[test]
    fn action_costs_come_from_increases_and_static_function_values() {
        let domain = "(define (domain d)
          (:requirements :strips :typing :action-costs)
          (:types b)
          (:predicates (done ?x - b) (free))
          (:functions (total-cost) - number (weight ?x - b) - number)
          (:action heavy :parameters (?x - b) :precondition (free)
            :effect (and (done ?x) (increase (total-cost) (weight ?x)) (increase (total-cost) 2)))
          (:action light :parameters (?x - b) :precondition (free) :effect (done ?x)))";
        let with_metric = "(define (problem x) (:domain d) (:objects a c - b)
          (:init (free) (= (weight a) 5) (= (weight c) 0) (= (total-cost) 0))
          (:goal (and (done a) (done c))) (:metric minimize (total-cost)))";
        let task = ground_text(domain, with_metric).unwrap();
        let costs: Vec<(String, Cost)> = task
            .operators()
            .iter()
            .map(|o| (o.plan_name(), o.cost))
            .collect();
        assert_eq!(
            costs,
            [
                ("(heavy a)".to_string(), 7),
                ("(heavy c)".to_string(), 2),
                ("(light a)".to_string(), 0),
                ("(light c)".to_string(), 0)
            ]
        );
        assert!(task.uses_action_costs());
        let without = with_metric.replace("(:metric minimize (total-cost))", "");
        let task = ground_text(domain, &without).unwrap();
        assert!(task.operators().iter().all(|o| o.cost == 1));
        assert!(!task.uses_action_costs());
    }

    #[test]
    fn missing_function_value_is_an_error() {
        let domain = "(define (domain d)
          (:requirements :strips :action-costs)
          (:predicates (done ?x))
          (:functions (total-cost) - number (weight ?x) - number)
          (:action go :parameters (?x) :effect (and (done ?x) (increase (total-cost) (weight ?x)))))";
        let problem = "(define (problem x) (:domain d) (:objects a)
          (:init (= (total-cost) 0)) (:goal (done a)) (:metric minimize (total-cost)))";
        let err = ground_text(domain, problem).unwrap_err();
        assert_eq!(
            err.to_string(),
            "no value for (weight a) in :init (cost of action `go`)"
        );
    }

    #[test]
    fn goal_contradicting_static_facts_is_unreachable() {
        // `(road x y)` is static and true: a goal demanding it false can
        // never hold, and the task says so with an unreachable goal fact.
        let problem = "(define (problem p) (:domain move)
          (:objects x y - place)
          (:init (at x) (road x y))
          (:goal (and (visited y) (not (road x y)))))";
        let task = ground_text(MOVE, problem).unwrap();
        assert!(task.operators().is_empty());
        let mut goal: Vec<String> = task
            .goal()
            .iter()
            .map(|&f| task.fact(f).to_string())
            .collect();
        goal.sort();
        assert_eq!(goal, ["(not (road x y))", "(visited y)"]);
        assert!(!task.init().iter().any(|f| task.goal().contains(f)));
    }

    #[test]
    fn disjunctive_goal_is_unsupported() {
        let domain = "(define (domain d) (:requirements :adl)
          (:predicates (p) (q))
          (:action a :parameters () :effect (p))
          (:action b :parameters () :effect (q)))";
        let problem = "(define (problem x) (:domain d) (:init) (:goal (or (p) (q))))";
        let err = ground_text(domain, problem).unwrap_err();
        assert!(matches!(err, GroundError::Unsupported(_)), "{err}");
        assert_eq!(
            err.to_string(),
            "unsupported: the goal is a disjunction of 2 conjunctions after expanding quantifiers; only conjunctive goals can be grounded"
        );
    }

    #[test]
    fn caps_and_cancellation_stop_grounding() {
        let problem = "(define (problem p) (:domain move)
          (:objects x y z - place)
          (:init (at x) (road x y) (road y z) (road z x))
          (:goal (visited z)))";
        let (d, p) = parse_task(crate::PddlText {
            domain: MOVE,
            domain_file: "d",
            problem,
            problem_file: "p",
        })
        .unwrap();
        let small = GroundOptions {
            max_operators: 2,
            ..GroundOptions::default()
        };
        let err = ground_with(&d, &p, &small).unwrap_err();
        assert!(
            matches!(err, GroundError::TooLarge { limit: 2, .. }),
            "{err}"
        );
        let cancel = Arc::new(AtomicBool::new(true));
        let cancelled = GroundOptions {
            cancel: Some(cancel),
            ..GroundOptions::default()
        };
        assert!(matches!(
            ground_with(&d, &p, &cancelled),
            Err(GroundError::Cancelled)
        ));
        assert_eq!(ground(&d, &p).unwrap().operators().len(), 3);
    }
}
