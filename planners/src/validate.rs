//! The independent plan validator.
//!
//! [`validate`] replays a [`Plan`] on the PDDL task itself: for each step it
//! instantiates the action schema from the AST (substituting the step's
//! objects for the parameters, after checking their types), evaluates the
//! precondition formula on the current state, applies the effects, and at
//! the end evaluates the goal. It never looks at a ground [`crate::task`]
//! and shares no code with the grounder, so a grounding or search bug
//! cannot hide behind it, and it trusts no planner.
//!
//! Semantics (PDDL's, as Fast Downward and VAL implement them):
//! - a state is the set of ground atoms that are true (closed world);
//! - conditions: atoms, `=` on object names, `not`, `and`, `or`, `imply`,
//!   and `exists`/`forall` over the objects (constants included) of the
//!   variable's type, subtypes included;
//! - effects are evaluated in the state before the step: every `when`
//!   condition is tested there and every `forall` expanded; then all
//!   deletes are applied, then all adds (adds win over deletes);
//! - cost: with `(:metric minimize (total-cost))`, a step costs the sum of
//!   its `increase (total-cost)` amounts (static function values from
//!   `:init`, conditional increases only when their condition held); without
//!   a metric every step costs 1.
//!
//! When something fails, the verdict says exactly what: the first failing
//! step and every false literal of its precondition (see [`Validation`]),
//! or the goal literals left unsatisfied.

use std::collections::{HashMap, HashSet};
use std::fmt;

use crate::pddl::ast::{
    Action, Atom, Condition, Domain, Effect, InitEntry, NumericExpr, Problem, Term, Type, TypedName,
};
use crate::plan::{Plan, PlanStep};
use crate::task::Cost;

/// The verdict on a plan: an outcome, not an error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Validation {
    /// Every step applies and the goal holds at the end.
    Valid {
        /// Number of steps.
        length: usize,
        /// Total cost of the steps.
        cost: Cost,
    },
    /// The first step that cannot be applied.
    StepFailed(StepFailure),
    /// Every step applies, but the goal does not hold at the end.
    GoalNotReached {
        /// Number of steps.
        length: usize,
        /// Total cost of the steps.
        cost: Cost,
        /// The goal's false literals, as in [`FailureReason::PreconditionFalse`].
        unsatisfied: Vec<String>,
    },
}

impl Validation {
    /// Whether the plan is valid.
    pub fn is_valid(&self) -> bool {
        matches!(self, Validation::Valid { .. })
    }
}

/// Why [`validate_and_check_cost`] refuses a plan.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PlanRejection {
    /// A step does not apply, or the goal is not reached.
    #[error("{0}")]
    Invalid(Validation),
    /// The plan is valid but does not cost what it claims.
    #[error("the plan claims cost {claimed} but its actions cost {actual}")]
    WrongCost {
        /// The cost the plan states ([`Plan::cost`]).
        claimed: Cost,
        /// The cost of its steps.
        actual: Cost,
    },
}

/// The check every plan a backend returns must pass: it is valid (see
/// [`validate`]) and costs what it claims.
pub fn validate_and_check_cost(
    domain: &Domain,
    problem: &Problem,
    plan: &Plan,
) -> Result<(), PlanRejection> {
    match validate(domain, problem, plan) {
        Validation::Valid { cost, .. } if cost == plan.cost => Ok(()),
        Validation::Valid { cost, .. } => Err(PlanRejection::WrongCost {
            claimed: plan.cost,
            actual: cost,
        }),
        invalid => Err(PlanRejection::Invalid(invalid)),
    }
}

/// Where and why a plan stops applying.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StepFailure {
    /// 1-based index of the step.
    pub index: usize,
    /// The step as written in a plan: `(stack a b)`.
    pub step: String,
    /// Why it does not apply.
    pub reason: FailureReason,
}

/// Why a step cannot be applied.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FailureReason {
    /// The domain has no action of that name.
    UnknownAction,
    /// The action takes `expected` parameters, the step gives `found`.
    WrongArity {
        /// The action's number of parameters.
        expected: usize,
        /// The step's number of arguments.
        found: usize,
    },
    /// An argument is not an object or constant of the task.
    UnknownObject {
        /// The argument.
        object: String,
    },
    /// An argument is not of its parameter's type.
    WrongType {
        /// The parameter's name.
        parameter: String,
        /// The object given for it.
        object: String,
        /// The parameter's type.
        expected: String,
    },
    /// The precondition is false in the state before the step. Each entry
    /// is one reason, with the step's objects substituted: a false atom
    /// `(clear b)`, a true atom that must be false `(not (holding a))`, a
    /// false equality, or for compound parts a sentence such as
    /// `every disjunct of (or (p a) (q a)) is false` or
    /// `(visited r2) (as (in lamp r2) holds)` for an implication.
    PreconditionFalse {
        /// The reasons, one per false part.
        unsatisfied: Vec<String>,
    },
    /// The step's cost needs a function value that `:init` does not give.
    UndefinedCost {
        /// The function term, as PDDL.
        term: String,
    },
}

impl fmt::Display for FailureReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FailureReason::UnknownAction => f.write_str("unknown action"),
            FailureReason::WrongArity { expected, found } => write!(
                f,
                "the action takes {expected} argument{}, the step gives {found}",
                if *expected == 1 { "" } else { "s" }
            ),
            FailureReason::UnknownObject { object } => write!(f, "unknown object `{object}`"),
            FailureReason::WrongType {
                parameter,
                object,
                expected,
            } => write!(
                f,
                "`{object}` is not of type `{expected}` (parameter `?{parameter}`)"
            ),
            FailureReason::PreconditionFalse { unsatisfied } => {
                f.write_str("precondition not satisfied")?;
                for u in unsatisfied {
                    write!(f, "\n  false precondition: {u}")?;
                }
                Ok(())
            }
            FailureReason::UndefinedCost { term } => {
                write!(
                    f,
                    "no value for {term} in :init, needed for the step's cost"
                )
            }
        }
    }
}

impl fmt::Display for Validation {
    /// What `armplan validate` prints.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Validation::Valid { length, cost } => write!(
                f,
                "Plan valid: {length} step{}, cost {cost}",
                if *length == 1 { "" } else { "s" }
            ),
            Validation::StepFailed(s) => {
                write!(f, "Plan invalid: step {} {}: {}", s.index, s.step, s.reason)
            }
            Validation::GoalNotReached {
                length,
                unsatisfied,
                ..
            } => {
                write!(
                    f,
                    "Plan invalid: the goal does not hold after all {length} step{}",
                    if *length == 1 { "" } else { "s" }
                )?;
                for u in unsatisfied {
                    write!(f, "\n  unsatisfied goal: {u}")?;
                }
                Ok(())
            }
        }
    }
}

/// Replays `plan` on the task (see the module documentation).
pub fn validate(domain: &Domain, problem: &Problem, plan: &Plan) -> Validation {
    let world = World::new(domain, problem);
    let mut state: HashSet<String> = problem
        .init
        .iter()
        .filter_map(|e| match e {
            InitEntry::Atom(a) => Some(atom_key(
                &a.predicate.text,
                a.args.iter().map(|t| t.name().as_str()),
            )),
            InitEntry::FunctionValue { .. } => None,
        })
        .collect();
    let mut cost: Cost = 0;
    for (i, step) in plan.steps.iter().enumerate() {
        let fail = |reason| {
            Validation::StepFailed(StepFailure {
                index: i + 1,
                step: step.to_string(),
                reason,
            })
        };
        let (action, env) = match world.bind(step) {
            Ok(x) => x,
            Err(reason) => return fail(reason),
        };
        let mut eval = Eval {
            world: &world,
            state: &state,
            env,
        };
        if let Some(pre) = &action.precondition {
            if !eval.holds(pre) {
                return fail(FailureReason::PreconditionFalse {
                    unsatisfied: eval.explain(pre, true),
                });
            }
        }
        let mut adds = Vec::new();
        let mut dels = Vec::new();
        let mut step_cost: Cost = 0;
        if let Some(effect) = &action.effect {
            if let Err(term) = eval.effect(effect, &mut adds, &mut dels, &mut step_cost) {
                return fail(FailureReason::UndefinedCost { term });
            }
        }
        for d in &dels {
            state.remove(d);
        }
        state.extend(adds);
        cost = cost.saturating_add(if world.metric { step_cost } else { 1 });
    }
    let mut eval = Eval {
        world: &world,
        state: &state,
        env: Vec::new(),
    };
    if eval.holds(&problem.goal) {
        Validation::Valid {
            length: plan.len(),
            cost,
        }
    } else {
        Validation::GoalNotReached {
            length: plan.len(),
            cost,
            unsatisfied: eval.explain(&problem.goal, true),
        }
    }
}

/// `(pred a b)`, the key of a ground atom in a state.
fn atom_key<'a>(pred: &str, args: impl Iterator<Item = &'a str>) -> String {
    let mut s = format!("({pred}");
    for a in args {
        s.push(' ');
        s.push_str(a);
    }
    s.push(')');
    s
}

/// Variable name to object, innermost binding last.
type Bindings<'t> = Vec<(&'t str, String)>;

/// The task's objects and types, and its static function values.
struct World<'t> {
    domain: &'t Domain,
    /// Object name to its declared type names.
    objects: HashMap<&'t str, Vec<&'t str>>,
    /// Objects in declaration order (constants first), for quantifiers.
    order: Vec<&'t str>,
    /// Type name to its parent type names.
    parents: HashMap<&'t str, Vec<&'t str>>,
    functions: HashMap<String, i64>,
    metric: bool,
}

impl<'t> World<'t> {
    fn new(domain: &'t Domain, problem: &'t Problem) -> World<'t> {
        let mut objects: HashMap<&str, Vec<&str>> = HashMap::new();
        let mut order = Vec::new();
        for o in domain.constants.iter().chain(&problem.objects) {
            let entry = objects.entry(o.name.as_str()).or_insert_with(|| {
                order.push(o.name.as_str());
                Vec::new()
            });
            entry.extend(o.ty.names().iter().map(|n| n.as_str()));
        }
        let mut parents: HashMap<&str, Vec<&str>> = HashMap::new();
        for t in &domain.types {
            parents
                .entry(t.name.as_str())
                .or_default()
                .extend(t.ty.names().iter().map(|n| n.as_str()));
        }
        let functions = problem
            .init
            .iter()
            .filter_map(|e| match e {
                InitEntry::FunctionValue { term, value, .. } => Some((
                    atom_key(
                        &term.function.text,
                        term.args.iter().map(|t| t.name().as_str()),
                    ),
                    *value,
                )),
                InitEntry::Atom(_) => None,
            })
            .collect();
        World {
            domain,
            objects,
            order,
            parents,
            functions,
            metric: problem.metric.is_some(),
        }
    }

    /// Whether type `t` is `ancestor` or one of its descendants.
    fn is_subtype(&self, t: &str, ancestor: &str) -> bool {
        if ancestor == "object" || t == ancestor {
            return true;
        }
        let mut seen = vec![t];
        let mut i = 0;
        while i < seen.len() {
            for &p in self.parents.get(seen[i]).into_iter().flatten() {
                if p == ancestor {
                    return true;
                }
                if !seen.contains(&p) {
                    seen.push(p);
                }
            }
            i += 1;
        }
        false
    }

    fn has_type(&self, object: &str, ty: &Type) -> bool {
        let Some(declared) = self.objects.get(object) else {
            return false;
        };
        ty.names().iter().any(|want| {
            want.as_str() == "object" || declared.iter().any(|d| self.is_subtype(d, want.as_str()))
        })
    }

    fn objects_of<'s>(&'s self, ty: &'s Type) -> impl Iterator<Item = &'t str> + 's {
        self.order
            .iter()
            .copied()
            .filter(move |o| self.has_type(o, ty))
    }

    /// The step's action and the parameter bindings, after checking them.
    fn bind(&self, step: &PlanStep) -> Result<(&'t Action, Bindings<'t>), FailureReason> {
        let action = self
            .domain
            .action(&step.action)
            .ok_or(FailureReason::UnknownAction)?;
        if action.parameters.len() != step.args.len() {
            return Err(FailureReason::WrongArity {
                expected: action.parameters.len(),
                found: step.args.len(),
            });
        }
        let mut env = Vec::with_capacity(step.args.len());
        for (p, arg) in action.parameters.iter().zip(&step.args) {
            if !self.objects.contains_key(arg.as_str()) {
                return Err(FailureReason::UnknownObject {
                    object: arg.clone(),
                });
            }
            if !self.has_type(arg, &p.ty) {
                return Err(FailureReason::WrongType {
                    parameter: p.name.text.clone(),
                    object: arg.clone(),
                    expected: type_text(&p.ty),
                });
            }
            env.push((p.name.as_str(), arg.clone()));
        }
        Ok((action, env))
    }
}

fn type_text(t: &Type) -> String {
    match t {
        Type::Named(n) => n.text.clone(),
        Type::Either(ns) => {
            let names: Vec<&str> = ns.iter().map(|n| n.as_str()).collect();
            format!("(either {})", names.join(" "))
        }
    }
}

/// Evaluation of conditions and effects under variable bindings.
struct Eval<'w, 't> {
    world: &'w World<'t>,
    state: &'w HashSet<String>,
    env: Bindings<'t>,
}

impl<'t> Eval<'_, 't> {
    /// The object a term denotes; an unbound variable (which the semantic
    /// checks rule out) is shown as `?x` and matches nothing.
    fn term(&self, t: &Term) -> String {
        match t {
            Term::Constant(n) => n.text.clone(),
            Term::Variable(n) => self
                .env
                .iter()
                .rev()
                .find(|(v, _)| *v == n.as_str())
                .map_or_else(|| format!("?{}", n.text), |(_, o)| o.clone()),
        }
    }

    fn atom(&self, a: &Atom) -> String {
        let args: Vec<String> = a.args.iter().map(|t| self.term(t)).collect();
        atom_key(&a.predicate.text, args.iter().map(|s| s.as_str()))
    }

    fn holds(&mut self, c: &'t Condition) -> bool {
        match c {
            Condition::Atom(a) => self.state.contains(&self.atom(a)),
            Condition::Equals(a, b, _) => self.term(a) == self.term(b),
            Condition::Not(c, _) => !self.holds(c),
            Condition::And(cs, _) => cs.iter().all(|c| self.holds(c)),
            Condition::Or(cs, _) => cs.iter().any(|c| self.holds(c)),
            Condition::Imply(a, b, _) => !self.holds(a) || self.holds(b),
            Condition::Exists(vars, body, _) => {
                let mut found = false;
                self.each_binding(vars, &mut |e| {
                    found = e.holds(body);
                    !found
                });
                found
            }
            Condition::Forall(vars, body, _) => {
                let mut all = true;
                self.each_binding(vars, &mut |e| {
                    all = e.holds(body);
                    all
                });
                all
            }
        }
    }

    /// Calls `f` with each assignment of `vars` bound, while it returns true.
    fn each_binding(&mut self, vars: &'t [TypedName], f: &mut dyn FnMut(&mut Self) -> bool) {
        self.bind_from(vars, 0, f);
    }

    fn bind_from(
        &mut self,
        vars: &'t [TypedName],
        i: usize,
        f: &mut dyn FnMut(&mut Self) -> bool,
    ) -> bool {
        if i == vars.len() {
            return f(self);
        }
        let world = self.world;
        for o in world.objects_of(&vars[i].ty) {
            self.env.push((vars[i].name.as_str(), o.to_string()));
            let go_on = self.bind_from(vars, i + 1, f);
            self.env.pop();
            if !go_on {
                return false;
            }
        }
        true
    }

    /// Why `c` does not evaluate to `want` (it must not): the literals and
    /// parts at fault, with the current bindings substituted (see
    /// [`FailureReason::PreconditionFalse`]).
    fn explain(&mut self, c: &'t Condition, want: bool) -> Vec<String> {
        match c {
            Condition::Atom(_) | Condition::Equals(..) => {
                let text = self.render(c);
                vec![if want { text } else { format!("(not {text})") }]
            }
            Condition::Not(inner, _) => self.explain(inner, !want),
            Condition::And(cs, _) if want => {
                let mut out = Vec::new();
                for c in cs {
                    if !self.holds(c) {
                        out.extend(self.explain(c, true));
                    }
                }
                out
            }
            Condition::Or(cs, _) if !want => {
                let mut out = Vec::new();
                for c in cs {
                    if self.holds(c) {
                        out.extend(self.explain(c, false));
                    }
                }
                out
            }
            Condition::And(..) => vec![format!("every conjunct of {} holds", self.render(c))],
            Condition::Or(..) => vec![format!("every disjunct of {} is false", self.render(c))],
            Condition::Imply(a, b, _) if want => {
                let because = self.render(a);
                self.explain(b, true)
                    .into_iter()
                    .map(|e| format!("{e} (as {because} holds)"))
                    .collect()
            }
            Condition::Imply(a, b, _) => {
                let mut out = Vec::new();
                if !self.holds(a) {
                    out.extend(self.explain(a, true));
                }
                if self.holds(b) {
                    out.extend(self.explain(b, false));
                }
                out
            }
            Condition::Forall(vars, body, _) | Condition::Exists(vars, body, _) => {
                let universal = matches!(c, Condition::Forall(..));
                if universal != want {
                    // `exists` that must hold, or `forall` that must not:
                    // no single instance is to blame.
                    let what = if want {
                        "no object satisfies"
                    } else {
                        "every object satisfies"
                    };
                    return vec![format!("{what} {}", self.render(c))];
                }
                // `forall` that must hold (or `exists` that must not): every
                // instance that evaluates the wrong way is to blame.
                let mut out = Vec::new();
                self.each_binding(vars, &mut |e| {
                    if e.holds(body) != want {
                        out.extend(e.explain(body, want));
                    }
                    true
                });
                out
            }
        }
    }

    /// The condition as PDDL with bound variables replaced by objects.
    fn render(&self, c: &Condition) -> String {
        let list = |head: &str, cs: &[Condition]| -> String {
            let parts: Vec<String> = cs.iter().map(|c| self.render(c)).collect();
            format!("({head} {})", parts.join(" "))
        };
        match c {
            Condition::Atom(a) => self.atom(a),
            Condition::Equals(a, b, _) => format!("(= {} {})", self.term(a), self.term(b)),
            Condition::Not(c, _) => format!("(not {})", self.render(c)),
            Condition::And(cs, _) => list("and", cs),
            Condition::Or(cs, _) => list("or", cs),
            Condition::Imply(a, b, _) => format!("(imply {} {})", self.render(a), self.render(b)),
            Condition::Exists(vars, body, _) | Condition::Forall(vars, body, _) => {
                let head = if matches!(c, Condition::Exists(..)) {
                    "exists"
                } else {
                    "forall"
                };
                let vs: Vec<String> = vars
                    .iter()
                    .map(|v| format!("?{} - {}", v.name.text, type_text(&v.ty)))
                    .collect();
                // Inner occurrences of the quantified variables stay
                // variables: shadow any outer binding of the same name.
                let shadow: Vec<(&str, String)> = vars
                    .iter()
                    .map(|v| (v.name.as_str(), format!("?{}", v.name.text)))
                    .collect();
                let mut inner = Eval {
                    world: self.world,
                    state: self.state,
                    env: self.env.clone(),
                };
                inner.env.extend(shadow);
                format!("({head} ({}) {})", vs.join(" "), inner.render(body))
            }
        }
    }

    /// Collects the effect's adds and deletes (evaluated in the current
    /// state) and its cost; `Err(term)` for a missing function value.
    fn effect(
        &mut self,
        e: &'t Effect,
        adds: &mut Vec<String>,
        dels: &mut Vec<String>,
        cost: &mut Cost,
    ) -> Result<(), String> {
        match e {
            Effect::And(es, _) => {
                for e in es {
                    self.effect(e, adds, dels, cost)?;
                }
            }
            Effect::Add(a) => adds.push(self.atom(a)),
            Effect::Delete(a, _) => dels.push(self.atom(a)),
            Effect::When(c, body, _) => {
                if self.holds(c) {
                    self.effect(body, adds, dels, cost)?;
                }
            }
            Effect::Forall(vars, body, _) => {
                let mut result = Ok(());
                self.each_binding(vars, &mut |e| {
                    result = e.effect(body, adds, dels, cost);
                    result.is_ok()
                });
                result?;
            }
            Effect::IncreaseTotalCost(x, _) => {
                let value = match x {
                    NumericExpr::Number(n, _) => *n,
                    NumericExpr::Function(f) => {
                        let args: Vec<String> = f.args.iter().map(|t| self.term(t)).collect();
                        let key = atom_key(&f.function.text, args.iter().map(|s| s.as_str()));
                        *self.world.functions.get(&key).ok_or(key)?
                    }
                };
                *cost = cost.saturating_add(value.max(0) as Cost);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pddl::parse_task;

    const BLOCKS: &str = "(define (domain blocks)
      (:requirements :strips :typing)
      (:types block)
      (:predicates (on ?x ?y - block) (ontable ?x - block) (clear ?x - block)
                   (handempty) (holding ?x - block))
      (:action pick-up :parameters (?x - block)
        :precondition (and (clear ?x) (ontable ?x) (handempty))
        :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
      (:action stack :parameters (?x ?y - block)
        :precondition (and (holding ?x) (clear ?y))
        :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y))))";
    const TWO: &str = "(define (problem two) (:domain blocks) (:objects a b - block)
      (:init (clear a) (clear b) (ontable a) (ontable b) (handempty))
      (:goal (on a b)))";

    fn check(domain: &str, problem: &str, steps: &[(&str, &[&str])]) -> Validation {
        let (d, p) = parse_task(crate::PddlText {
            domain,
            domain_file: "d.pddl",
            problem,
            problem_file: "p.pddl",
        })
        .unwrap();
        let plan = Plan {
            steps: steps
                .iter()
                .map(|(a, args)| PlanStep::new(*a, args))
                .collect(),
            ..Plan::default()
        };
        validate(&d, &p, &plan)
    }

    #[test]
    fn a_good_plan_is_valid_with_unit_costs() {
        let v = check(BLOCKS, TWO, &[("pick-up", &["a"]), ("stack", &["a", "b"])]);
        assert_eq!(v, Validation::Valid { length: 2, cost: 2 });
        assert_eq!(v.to_string(), "Plan valid: 2 steps, cost 2");
    }

    #[test]
    fn first_failing_step_lists_every_false_precondition() {
        // After picking up `a`, `b` cannot be picked up: the hand is full.
        let v = check(BLOCKS, TWO, &[("pick-up", &["a"]), ("pick-up", &["b"])]);
        assert_eq!(
            v,
            Validation::StepFailed(StepFailure {
                index: 2,
                step: "(pick-up b)".into(),
                reason: FailureReason::PreconditionFalse {
                    unsatisfied: vec!["(handempty)".into()]
                }
            })
        );
        // Stacking without holding, onto a block just picked up.
        let v = check(BLOCKS, TWO, &[("pick-up", &["b"]), ("stack", &["a", "b"])]);
        assert_eq!(
            v.to_string(),
            "Plan invalid: step 2 (stack a b): precondition not satisfied
  false precondition: (holding a)
  false precondition: (clear b)"
        );
    }

    #[test]
    fn a_plan_that_stops_short_reports_the_goal() {
        let v = check(BLOCKS, TWO, &[("pick-up", &["a"])]);
        assert_eq!(
            v,
            Validation::GoalNotReached {
                length: 1,
                cost: 1,
                unsatisfied: vec!["(on a b)".into()]
            }
        );
        assert_eq!(
            v.to_string(),
            "Plan invalid: the goal does not hold after all 1 step\n  unsatisfied goal: (on a b)"
        );
    }

    #[test]
    fn unknown_action_arity_object_and_type_are_failing_steps() {
        let reason = |steps: &[(&str, &[&str])]| match check(BLOCKS, TWO, steps) {
            Validation::StepFailed(f) => f.reason,
            v => panic!("expected a failing step, got {v:?}"),
        };
        assert_eq!(reason(&[("fly", &["a"])]), FailureReason::UnknownAction);
        assert_eq!(
            reason(&[("stack", &["a"])]),
            FailureReason::WrongArity {
                expected: 2,
                found: 1
            }
        );
        assert_eq!(
            reason(&[("pick-up", &["c"])]),
            FailureReason::UnknownObject { object: "c".into() }
        );
        let typed = "(define (domain t) (:requirements :typing) (:types block table)
          (:predicates (clean ?x - block))
          (:action wipe :parameters (?x - block) :effect (clean ?x)))";
        let problem = "(define (problem p) (:domain t) (:objects a - block t1 - table)
          (:init) (:goal (clean a)))";
        let v = check(typed, problem, &[("wipe", &["t1"])]);
        assert_eq!(
            v.to_string(),
            "Plan invalid: step 1 (wipe t1): `t1` is not of type `block` (parameter `?x`)"
        );
    }

    const LIGHTS: &str = "(define (domain lights)
      (:requirements :adl)
      (:types lamp room)
      (:constants hall - room)
      (:predicates (in ?l - lamp ?r - room) (on ?l - lamp) (visited ?r - room) (at ?r - room)
                   (broken ?l - lamp))
      (:action walk :parameters (?from ?to - room)
        :precondition (and (at ?from) (not (= ?from ?to)))
        :effect (and (at ?to) (visited ?to) (not (at ?from))))
      (:action light :parameters (?r - room)
        :precondition (and (at ?r)
                           (or (visited hall) (exists (?l - lamp) (and (in ?l ?r) (not (broken ?l))))))
        :effect (forall (?l - lamp) (when (and (in ?l ?r) (not (broken ?l))) (on ?l))))
      (:action report :parameters ()
        :precondition (forall (?l - lamp) (imply (on ?l) (visited hall)))
        :effect (visited hall)))";
    const HOUSE: &str = "(define (problem house) (:domain lights)
      (:objects kitchen - room l1 l2 l3 - lamp)
      (:init (at kitchen) (in l1 kitchen) (in l2 kitchen) (broken l2) (in l3 hall) (broken l3))
      (:goal (forall (?l - lamp) (imply (in ?l kitchen) (on ?l)))))";

    #[test]
    fn adl_conditions_and_conditional_effects() {
        // l2 is broken, so the goal (every kitchen lamp on) cannot hold.
        let v = check(LIGHTS, HOUSE, &[("light", &["kitchen"])]);
        assert_eq!(
            v,
            Validation::GoalNotReached {
                length: 1,
                cost: 1,
                unsatisfied: vec!["(on l2) (as (in l2 kitchen) holds)".into()]
            }
        );
        // After lighting the kitchen, `report` needs the hall visited.
        let v = check(LIGHTS, HOUSE, &[("light", &["kitchen"]), ("report", &[])]);
        assert_eq!(
            v.to_string(),
            "Plan invalid: step 2 (report): precondition not satisfied
  false precondition: (visited hall) (as (on l1) holds)"
        );
        // In the hall, no lamp works and the hall is not yet visited.
        let v = check(
            LIGHTS,
            HOUSE,
            &[("walk", &["kitchen", "hall"]), ("walk", &["hall", "hall"])],
        );
        assert_eq!(
            v.to_string(),
            "Plan invalid: step 2 (walk hall hall): precondition not satisfied
  false precondition: (not (= hall hall))"
        );
        let broken_hall = HOUSE.replace("(at kitchen)", "(at hall)");
        let v = check(LIGHTS, &broken_hall, &[("light", &["hall"])]);
        assert_eq!(
            v.to_string(),
            "Plan invalid: step 1 (light hall): precondition not satisfied
  false precondition: every disjunct of (or (visited hall) (exists (?l - lamp) (and (in ?l hall) (not (broken ?l))))) is false"
        );
    }

    #[test]
    fn action_costs_use_static_function_values() {
        let domain = "(define (domain c) (:requirements :typing :action-costs)
          (:types b)
          (:predicates (done ?x - b))
          (:functions (total-cost) - number (w ?x - b) - number)
          (:action do :parameters (?x - b)
            :effect (and (done ?x) (increase (total-cost) (w ?x)) (increase (total-cost) 1))))";
        let problem = "(define (problem p) (:domain c) (:objects x y - b)
          (:init (= (w x) 4) (= (w y) 0) (= (total-cost) 0))
          (:goal (and (done x) (done y))) (:metric minimize (total-cost)))";
        let v = check(domain, problem, &[("do", &["x"]), ("do", &["y"])]);
        assert_eq!(v, Validation::Valid { length: 2, cost: 6 });
        let no_value = problem.replace("(= (w y) 0)", "");
        let v = check(domain, &no_value, &[("do", &["x"]), ("do", &["y"])]);
        assert_eq!(
            v.to_string(),
            "Plan invalid: step 2 (do y): no value for (w y) in :init, needed for the step's cost"
        );
        let unit = problem.replace("(:metric minimize (total-cost))", "");
        let v = check(domain, &unit, &[("do", &["x"]), ("do", &["y"])]);
        assert_eq!(v, Validation::Valid { length: 2, cost: 2 });
    }

    #[test]
    fn adds_win_over_deletes() {
        // `toggle` deletes and adds `(p)` at once: it stays true.
        let domain = "(define (domain t) (:requirements :strips)
          (:predicates (p) (q))
          (:action toggle :parameters () :precondition (p) :effect (and (not (p)) (p) (q))))";
        let problem = "(define (problem x) (:domain t) (:init (p)) (:goal (and (p) (q))))";
        let v = check(domain, problem, &[("toggle", &[]), ("toggle", &[])]);
        assert_eq!(v, Validation::Valid { length: 2, cost: 2 });
    }
}
