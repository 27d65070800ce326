//! The relaxed task as a Datalog program (input of [`super::reachability`]).
//!
//! Predicate numbering: `0..P` are the domain's predicates, `P..P+T` the
//! interned types (static unary relations listing their members), and
//! `P+T..P+T+A` the actions (an action's relation holds the parameter
//! bindings under which it is relaxed-applicable).
//!
//! The relaxation of a precondition in negation normal form keeps what
//! every satisfying binding must have, and drops the rest, so that the
//! model stays an over-approximation:
//! - positive atoms become body atoms; equalities, inequalities and negated
//!   *static* atoms become filters; negated fluent atoms are dropped (as in
//!   Fast Downward's translator, negative conditions do not restrict
//!   relaxed reachability);
//! - an existential quantifier's variables become extra rule variables
//!   (ranging over their type), so `(exists (?t) (and (at ?t ?l) ...))`
//!   still joins on `at`;
//! - a disjunction becomes one rule per disjunct, a conjunction the product
//!   of its conjuncts' rule sets, both up to [`MAX_ALTERNATIVES`] rules per
//!   condition; beyond that, and under universal quantifiers, the part is
//!   relaxed to true.
//!
//! Each add effect gets one rule per alternative of its `when` condition:
//! `atom :- action(params), condition, types of the forall variables`.

use super::normalize::{Arg, Formula, LAtom, NormAction, Predicates};
use super::reachability::{Filter, RAtom, Rule};
use super::universe::{ObjId, TypeId, Universe};
use crate::ground::GroundError;
use crate::pddl::ast::{InitEntry, Problem, Term};

/// How many rules one relaxed condition may expand into.
const MAX_ALTERNATIVES: usize = 8;

/// One conjunctive alternative of a relaxed condition.
#[derive(Clone, Debug, Default)]
struct Alt {
    atoms: Vec<RAtom>,
    filters: Vec<Filter>,
    /// Existential variables whose types must be joined in.
    vars: Vec<(u32, TypeId)>,
}

impl Alt {
    fn merge(&mut self, other: &Alt) {
        self.atoms.extend(other.atoms.iter().cloned());
        self.filters.extend(other.filters.iter().cloned());
        self.vars.extend(other.vars.iter().copied());
    }

    fn is_trivial(&self) -> bool {
        self.atoms.is_empty() && self.filters.is_empty() && self.vars.is_empty()
    }
}

fn ratom(a: &LAtom) -> RAtom {
    RAtom {
        pred: a.pred,
        args: a.args.clone(),
    }
}

fn relax(f: &Formula, preds: &Predicates) -> Vec<Alt> {
    match f {
        Formula::True | Formula::Forall(..) => vec![Alt::default()],
        Formula::False => vec![],
        Formula::Lit { atom, positive } => {
            let mut alt = Alt::default();
            if *positive {
                alt.atoms.push(ratom(atom));
            } else if !preds.fluent[atom.pred as usize] {
                alt.filters.push(Filter::Absent(ratom(atom)));
            }
            vec![alt]
        }
        Formula::Eq { a, b, positive } => {
            let mut alt = Alt::default();
            alt.filters.push(if *positive {
                Filter::Eq(*a, *b)
            } else {
                Filter::Neq(*a, *b)
            });
            vec![alt]
        }
        Formula::And(parts) => {
            let mut alts = vec![Alt::default()];
            let mut relaxed: Vec<Vec<Alt>> = parts.iter().map(|p| relax(p, preds)).collect();
            // Single alternatives first, so that the product budget goes to
            // the disjunctive parts only.
            relaxed.sort_by_key(|r| r.len());
            for part in relaxed {
                if part.is_empty() {
                    return vec![];
                }
                if part.len() == 1 {
                    for a in &mut alts {
                        a.merge(&part[0]);
                    }
                } else if alts.len() * part.len() <= MAX_ALTERNATIVES {
                    let mut next = Vec::with_capacity(alts.len() * part.len());
                    for a in &alts {
                        for p in &part {
                            let mut m = a.clone();
                            m.merge(p);
                            next.push(m);
                        }
                    }
                    alts = next;
                }
            }
            alts
        }
        Formula::Or(parts) => {
            let mut alts = Vec::new();
            for p in parts {
                for a in relax(p, preds) {
                    if a.is_trivial() {
                        return vec![Alt::default()];
                    }
                    alts.push(a);
                }
            }
            if alts.len() > MAX_ALTERNATIVES {
                return vec![Alt::default()];
            }
            alts
        }
        Formula::Exists(vars, body) => {
            let mut alts = relax(body, preds);
            for a in &mut alts {
                a.vars.extend(vars.iter().copied());
            }
            alts
        }
    }
}

/// Every variable slot used in an atom list or filter list.
fn used_vars(atoms: &[RAtom], filters: &[Filter], out: &mut [bool]) {
    let mut mark = |a: &Arg| {
        if let Arg::Var(v) = a {
            out[*v as usize] = true;
        }
    };
    for a in atoms {
        a.args.iter().for_each(&mut mark);
    }
    for f in filters {
        match f {
            Filter::Eq(a, b) | Filter::Neq(a, b) => {
                mark(a);
                mark(b);
            }
            Filter::Absent(atom) => atom.args.iter().for_each(&mut mark),
        }
    }
}

/// The Datalog program of the relaxed task, with its initial facts.
pub(crate) struct Program {
    pub arities: Vec<usize>,
    pub rules: Vec<Rule>,
    pub facts: Vec<(u32, Vec<ObjId>)>,
    pub first_type_pred: u32,
    pub first_action_pred: u32,
}

impl Program {
    pub(crate) fn type_pred(&self, t: TypeId) -> u32 {
        self.first_type_pred + t.0
    }

    pub(crate) fn action_pred(&self, a: usize) -> u32 {
        self.first_action_pred + a as u32
    }
}

/// The Datalog program of relaxed reachability: `:init` and type facts,
/// and rules for each action's head and add effects.
pub(crate) fn build(
    actions: &[NormAction],
    preds: &Predicates,
    universe: &Universe,
    problem: &Problem,
) -> Result<Program, GroundError> {
    let first_type_pred = preds.len() as u32;
    let first_action_pred = first_type_pred + universe.num_types() as u32;
    let mut arities = preds.arity.clone();
    arities.extend(std::iter::repeat_n(1, universe.num_types()));
    arities.extend(actions.iter().map(|a| a.params.len()));
    let mut program = Program {
        arities,
        rules: Vec::new(),
        facts: init_facts(preds, universe, problem)?,
        first_type_pred,
        first_action_pred,
    };
    for t in 0..universe.num_types() {
        let t = TypeId(t as u32);
        let p = program.type_pred(t);
        for &o in universe.members(t) {
            program.facts.push((p, vec![o]));
        }
    }
    for (ai, action) in actions.iter().enumerate() {
        program.add_action_rules(ai, action, preds);
    }
    Ok(program)
}

/// The `:init` atoms as facts of the program.
fn init_facts(
    preds: &Predicates,
    universe: &Universe,
    problem: &Problem,
) -> Result<Vec<(u32, Vec<ObjId>)>, GroundError> {
    let mut facts = Vec::new();
    for entry in &problem.init {
        let InitEntry::Atom(atom) = entry else {
            continue;
        };
        let pred = preds.get(&atom.predicate.text).ok_or_else(|| {
            GroundError::Invalid(format!(
                "undefined predicate `{}` in :init",
                atom.predicate.text
            ))
        })?;
        if preds.arity[pred as usize] != atom.args.len() {
            return Err(GroundError::Invalid(format!(
                "predicate `{}` applied to {} arguments instead of {} in :init",
                atom.predicate.text,
                atom.args.len(),
                preds.arity[pred as usize]
            )));
        }
        let args = atom
            .args
            .iter()
            .map(|t| match t {
                Term::Constant(n) => universe.object(&n.text).ok_or_else(|| {
                    GroundError::Invalid(format!("undefined object `{}` in :init", n.text))
                }),
                Term::Variable(n) => Err(GroundError::Invalid(format!(
                    "variable `?{}` in :init",
                    n.text
                ))),
            })
            .collect::<Result<Vec<_>, _>>()?;
        facts.push((pred, args));
    }
    Ok(facts)
}

impl Program {
    /// The rules of one action: its head (the action's parameters) from
    /// each relaxed alternative of its precondition, and each add effect
    /// from the head and each alternative of its condition.
    fn add_action_rules(&mut self, ai: usize, action: &NormAction, preds: &Predicates) {
        let head = RAtom {
            pred: self.action_pred(ai),
            args: (0..action.params.len() as u32).map(Arg::Var).collect(),
        };
        for alt in relax(&action.pre, preds) {
            let mut body = alt.atoms;
            for (i, &t) in action.params.iter().enumerate() {
                body.push(RAtom {
                    pred: self.type_pred(t),
                    args: vec![Arg::Var(i as u32)],
                });
            }
            for &(v, t) in &alt.vars {
                body.push(RAtom {
                    pred: self.type_pred(t),
                    args: vec![Arg::Var(v)],
                });
            }
            self.rules.push(Rule {
                head: head.clone(),
                body,
                filters: alt.filters,
                num_vars: action.num_vars,
            });
        }
        self.add_effect_rules(&head, action, preds);
    }

    /// The rules that derive `action`'s add effects from its `head`.
    fn add_effect_rules(&mut self, head: &RAtom, action: &NormAction, preds: &Predicates) {
        for group in &action.effects {
            if group.adds.is_empty() {
                continue;
            }
            for alt in relax(&group.cond, preds) {
                for add in &group.adds {
                    let add = ratom(add);
                    let mut body = vec![head.clone()];
                    body.extend(alt.atoms.iter().cloned());
                    let mut used = vec![false; action.num_vars as usize];
                    used_vars(std::slice::from_ref(&add), &alt.filters, &mut used);
                    used_vars(&alt.atoms, &[], &mut used);
                    for &(v, t) in &group.vars {
                        if used[v as usize] {
                            body.push(RAtom {
                                pred: self.type_pred(t),
                                args: vec![Arg::Var(v)],
                            });
                        }
                    }
                    for &(v, t) in &alt.vars {
                        body.push(RAtom {
                            pred: self.type_pred(t),
                            args: vec![Arg::Var(v)],
                        });
                    }
                    self.rules.push(Rule {
                        head: add,
                        body,
                        filters: alt.filters.clone(),
                        num_vars: action.num_vars,
                    });
                }
            }
        }
    }
}
