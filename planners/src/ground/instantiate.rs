//! Instantiation of the reachable action bindings into ground operators.
//!
//! For each binding of an action's parameters that relaxed reachability
//! found, the precondition and every effect condition are evaluated into a
//! ground formula: quantifiers are expanded over the typed objects, static
//! atoms are decided by `:init`, a fluent atom that is not relaxed-reachable
//! is false (so its negation is true), and only the remaining fluent
//! literals are kept. The ground precondition is then put in disjunctive
//! normal form and each disjunct becomes one operator with the same action
//! name and arguments; an effect condition's disjuncts become separate
//! conditional effects with the same effect.
//!
//! Literals are packed as `atom << 1 | negated`, so a conjunction sorted by
//! literal has an atom's two polarities next to each other and a
//! contradiction is found in one pass.

use std::sync::atomic::{AtomicBool, Ordering};

use rustc_hash::FxHashMap;

use super::normalize::{Arg, CostTerm, EffectGroup, Formula, LAtom, NormAction, Predicates};
use super::reachability::{Model, TupleMap};
use super::universe::{ObjId, TypeId, Universe};
use super::GroundError;
use crate::pddl::ast::{InitEntry, Problem, Term};
use crate::task::Cost;

/// An interned ground fluent atom.
pub(crate) type AtomId = u32;

/// A ground literal: `atom << 1 | negated`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Lit(pub u32);

impl Lit {
    pub(crate) fn new(atom: AtomId, positive: bool) -> Lit {
        Lit(atom << 1 | (!positive) as u32)
    }

    pub(crate) fn atom(self) -> AtomId {
        self.0 >> 1
    }

    pub(crate) fn positive(self) -> bool {
        self.0 & 1 == 0
    }

    pub(crate) fn negate(self) -> Lit {
        Lit(self.0 ^ 1)
    }
}

/// The interned ground atoms.
#[derive(Default)]
pub(crate) struct Atoms {
    /// Keyed by `[pred, args...]`.
    map: TupleMap,
    pub list: Vec<(u32, Box<[ObjId]>)>,
    key: Vec<u32>,
}

impl Atoms {
    fn key(&mut self, pred: u32, args: &[ObjId]) {
        self.key.clear();
        self.key.push(pred);
        self.key.extend(args.iter().map(|o| o.0));
    }

    pub(crate) fn intern(&mut self, pred: u32, args: &[ObjId]) -> AtomId {
        self.key(pred, args);
        let next = self.list.len() as AtomId;
        let id = self.map.get_or_insert(self.key.iter().copied(), next);
        if id == next {
            self.list.push((pred, args.into()));
        }
        id
    }

    /// The id of an atom that was interned before.
    pub(crate) fn get(&mut self, pred: u32, args: &[ObjId]) -> Option<AtomId> {
        self.key(pred, args);
        self.map.get(self.key.iter().copied())
    }

    pub(crate) fn len(&self) -> usize {
        self.list.len()
    }
}

/// A ground formula over fluent literals, with constants folded away
/// (no `True`/`False` below the root).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum G {
    True,
    False,
    Lit(Lit),
    And(Vec<G>),
    Or(Vec<G>),
}

/// A conditional effect before fact numbering.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct ProtoCond {
    pub cond: Vec<Lit>,
    pub add: Vec<AtomId>,
    pub del: Vec<AtomId>,
}

/// An operator before fact numbering and simplification.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct ProtoOp {
    pub action: u32,
    pub args: Vec<ObjId>,
    pub pre: Vec<Lit>,
    pub add: Vec<AtomId>,
    pub del: Vec<AtomId>,
    pub conds: Vec<ProtoCond>,
    pub cost: Cost,
}

/// The effects of one ground operator as they are collected.
#[derive(Default)]
struct GroundEffects {
    add: Vec<AtomId>,
    del: Vec<AtomId>,
    conds: Vec<ProtoCond>,
}

impl GroundEffects {
    /// Sorts and deduplicates every list of atoms.
    fn sort(&mut self) {
        sort_dedup(&mut self.add);
        sort_dedup(&mut self.del);
        for c in &mut self.conds {
            sort_dedup(&mut c.add);
            sort_dedup(&mut c.del);
        }
    }
}

pub(crate) struct Instantiator<'a> {
    pub universe: &'a Universe,
    pub preds: &'a Predicates,
    pub model: &'a Model,
    pub atoms: Atoms,
    pub max_dnf: usize,
    functions: FxHashMap<(String, Vec<ObjId>), i64>,
    /// When set, fluent atoms are kept even if unreachable, and false
    /// static atoms too (used for goals, to report what cannot be reached).
    keep_false: bool,
    /// A reusable buffer for resolved atom arguments.
    args: Vec<ObjId>,
    /// How many more quantifier instances (and `forall` effect instances)
    /// may be expanded, so that a formula over huge types fails cleanly.
    budget: usize,
    max_instances: usize,
    exhausted: bool,
}

/// How [`Instantiator::operators`] costs and bounds the operators it makes.
#[derive(Clone, Copy)]
pub(crate) struct OperatorLimits<'a> {
    /// Whether the task has action costs (otherwise every operator costs 1).
    pub(crate) use_costs: bool,
    /// The most operators allowed in all.
    pub(crate) max_operators: usize,
    /// Set from another thread to stop grounding.
    pub(crate) cancel: Option<&'a AtomicBool>,
}

impl<'a> Instantiator<'a> {
    pub(crate) fn new(
        universe: &'a Universe,
        preds: &'a Predicates,
        model: &'a Model,
        problem: &Problem,
        max_dnf: usize,
        max_instances: usize,
    ) -> Result<Instantiator<'a>, GroundError> {
        let mut functions = FxHashMap::default();
        for entry in &problem.init {
            if let InitEntry::FunctionValue { term, value, .. } = entry {
                let args = term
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
                functions.insert((term.function.text.clone(), args), *value);
            }
        }
        Ok(Instantiator {
            universe,
            preds,
            model,
            atoms: Atoms::default(),
            max_dnf,
            functions,
            keep_false: false,
            args: Vec::new(),
            budget: max_instances,
            max_instances,
            exhausted: false,
        })
    }

    fn resolve(&self, args: &[Arg], binding: &[ObjId], out: &mut Vec<ObjId>) {
        out.clear();
        out.extend(args.iter().map(|a| match *a {
            Arg::Var(v) => binding[v as usize],
            Arg::Obj(o) => o,
        }));
    }

    /// Evaluates `f` under `binding` (every free variable bound).
    pub(crate) fn eval(&mut self, f: &Formula, binding: &mut [ObjId]) -> G {
        match f {
            Formula::True => G::True,
            Formula::False => G::False,
            Formula::Lit { atom, positive } => {
                let mut args = std::mem::take(&mut self.args);
                self.resolve(&atom.args, binding, &mut args);
                let rel = &self.model.relations[atom.pred as usize];
                let holds_somewhere = rel.contains(&args);
                let g = if self.preds.fluent[atom.pred as usize] {
                    if holds_somewhere || (self.keep_false && *positive) {
                        G::Lit(Lit::new(self.atoms.intern(atom.pred, &args), *positive))
                    } else if *positive {
                        G::False
                    } else {
                        G::True
                    }
                } else if holds_somewhere == *positive {
                    G::True
                } else if self.keep_false {
                    G::Lit(Lit::new(self.atoms.intern(atom.pred, &args), *positive))
                } else {
                    G::False
                };
                self.args = args;
                g
            }
            Formula::Eq { a, b, positive } => {
                let value = |a: &Arg| match *a {
                    Arg::Var(v) => binding[v as usize],
                    Arg::Obj(o) => o,
                };
                if (value(a) == value(b)) == *positive {
                    G::True
                } else {
                    G::False
                }
            }
            Formula::And(parts) => {
                let mut out = Vec::new();
                for p in parts {
                    match self.eval(p, binding) {
                        G::True => {}
                        G::False => return G::False,
                        G::And(inner) => out.extend(inner),
                        g => out.push(g),
                    }
                }
                make_and(out)
            }
            Formula::Or(parts) => {
                let mut out = Vec::new();
                for p in parts {
                    match self.eval(p, binding) {
                        G::False => {}
                        G::True => return G::True,
                        G::Or(inner) => out.extend(inner),
                        g => out.push(g),
                    }
                }
                make_or(out)
            }
            Formula::Forall(vars, body) | Formula::Exists(vars, body) => {
                let universal = matches!(f, Formula::Forall(..));
                let mut out = Vec::new();
                let short = self.expand(vars, 0, body, binding, universal, &mut out);
                if short {
                    return if universal { G::False } else { G::True };
                }
                if universal {
                    make_and(out)
                } else {
                    make_or(out)
                }
            }
        }
    }

    /// Evaluates `body` for every assignment of `vars[i..]`, collecting the
    /// non-neutral results; returns true when one result decides the
    /// quantifier (false under `forall`, true under `exists`).
    fn expand(
        &mut self,
        vars: &[(u32, TypeId)],
        i: usize,
        body: &Formula,
        binding: &mut [ObjId],
        universal: bool,
        out: &mut Vec<G>,
    ) -> bool {
        if i == vars.len() {
            if self.budget == 0 {
                // Reported by `check_budget`; stop expanding now.
                self.exhausted = true;
                return true;
            }
            self.budget -= 1;
            match self.eval(body, binding) {
                G::True if universal => {}
                G::False if !universal => {}
                G::True | G::False => return true,
                G::And(inner) if universal => out.extend(inner),
                G::Or(inner) if !universal => out.extend(inner),
                g => out.push(g),
            }
            return false;
        }
        let (slot, ty) = vars[i];
        let universe = self.universe;
        for &o in universe.members(ty) {
            binding[slot as usize] = o;
            if self.expand(vars, i + 1, body, binding, universal, out) {
                return true;
            }
        }
        false
    }

    /// Fails once the quantifier budget has run out (the last evaluation's
    /// result is then meaningless).
    pub(crate) fn check_budget(&self) -> Result<(), GroundError> {
        if self.exhausted {
            return Err(GroundError::TooLarge {
                what: "quantifier instances",
                limit: self.max_instances,
            });
        }
        Ok(())
    }

    /// Evaluates a goal-like formula keeping unreachable atoms as literals.
    pub(crate) fn eval_keeping_false(&mut self, f: &Formula, binding: &mut [ObjId]) -> G {
        self.keep_false = true;
        let g = self.eval(f, binding);
        self.keep_false = false;
        g
    }

    /// The ground operators of `action` under each binding in `bindings`
    /// (tuples of its relation in the model), appended to `out`.
    pub(crate) fn operators(
        &mut self,
        ai: usize,
        action: &NormAction,
        bindings: impl Iterator<Item = Vec<ObjId>>,
        limits: OperatorLimits<'_>,
        out: &mut Vec<ProtoOp>,
    ) -> Result<(), GroundError> {
        let OperatorLimits {
            use_costs,
            max_operators,
            cancel,
        } = limits;
        let used: Vec<Vec<bool>> = action
            .effects
            .iter()
            .map(|g| group_used_vars(g, action.num_vars))
            .collect();
        let simple = simple_literals(&action.pre);
        let mut binding = vec![ObjId(0); action.num_vars as usize];
        let mut args = Vec::new();
        for (count, params) in bindings.enumerate() {
            if count % 256 == 0 && cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(GroundError::Cancelled);
            }
            binding[..params.len()].copy_from_slice(&params);
            let pre_terms = match &simple {
                Some(lits) => vec![self.simple_precondition(lits, &binding)],
                None => {
                    let pre = self.eval(&action.pre, &mut binding);
                    self.check_budget()?;
                    if pre == G::False {
                        continue;
                    }
                    let terms = dnf(&pre, self.max_dnf)?;
                    if terms.is_empty() {
                        continue;
                    }
                    terms
                }
            };
            let mut effects = GroundEffects::default();
            for (group, used) in action.effects.iter().zip(&used) {
                if group.vars.is_empty() && group.cond == Formula::True {
                    // No `forall`, no `when`: nothing to expand or decide.
                    self.plain_effects(group, &binding, &mut args, &mut effects);
                } else {
                    self.expanded_effects(group, used, &mut binding, &mut args, &mut effects)?;
                }
            }
            effects.sort();
            let cost = if use_costs {
                self.cost(action, &binding)?
            } else {
                1
            };
            for term in pre_terms {
                out.push(ProtoOp {
                    action: ai as u32,
                    args: params.clone(),
                    pre: term,
                    add: effects.add.clone(),
                    del: effects.del.clone(),
                    conds: effects.conds.clone(),
                    cost,
                });
                if out.len() > max_operators {
                    return Err(GroundError::TooLarge {
                        what: "operators",
                        limit: max_operators,
                    });
                }
            }
        }
        Ok(())
    }

    /// The adds and deletes of an effect group without variables or
    /// condition, under `binding`. Deleting an atom that is never true
    /// does nothing, so such deletes are left out.
    fn plain_effects(
        &mut self,
        group: &EffectGroup,
        binding: &[ObjId],
        args: &mut Vec<ObjId>,
        effects: &mut GroundEffects,
    ) {
        for a in &group.adds {
            self.resolve(&a.args, binding, args);
            effects.add.push(self.atoms.intern(a.pred, args));
        }
        for a in &group.dels {
            self.resolve(&a.args, binding, args);
            if self.model.relations[a.pred as usize].contains(args) {
                effects.del.push(self.atoms.intern(a.pred, args));
            }
        }
    }

    /// The effects of a group with `forall` variables or a `when`
    /// condition: one instance per assignment of the variables it uses
    /// (`used`), each unconditional when its condition is true and
    /// conditional otherwise.
    fn expanded_effects(
        &mut self,
        group: &EffectGroup,
        used: &[bool],
        binding: &mut [ObjId],
        args: &mut Vec<ObjId>,
        effects: &mut GroundEffects,
    ) -> Result<(), GroundError> {
        let vars: Vec<(u32, TypeId)> = group
            .vars
            .iter()
            .copied()
            .filter(|(v, _)| used[*v as usize])
            .collect();
        if group
            .vars
            .iter()
            .any(|(_, t)| self.universe.members(*t).is_empty())
        {
            return Ok(());
        }
        let instances = vars.iter().try_fold(1usize, |n, (_, t)| {
            n.checked_mul(self.universe.members(*t).len())
        });
        match instances {
            Some(n) if n <= self.budget => self.budget -= n,
            _ => {
                self.exhausted = true;
                self.check_budget()?;
            }
        }
        let mut assignments = Vec::new();
        collect_assignments(self.universe, &vars, 0, binding, &mut assignments);
        for assignment in assignments {
            for (&(slot, _), &o) in vars.iter().zip(&assignment) {
                binding[slot as usize] = o;
            }
            let cond = self.eval(&group.cond, binding);
            self.check_budget()?;
            if cond == G::False {
                continue;
            }
            let mut instance = GroundEffects::default();
            self.plain_effects(group, binding, args, &mut instance);
            if instance.add.is_empty() && instance.del.is_empty() {
                continue;
            }
            for term in dnf(&cond, self.max_dnf)? {
                if term.is_empty() {
                    effects.add.extend_from_slice(&instance.add);
                    effects.del.extend_from_slice(&instance.del);
                } else {
                    effects.conds.push(ProtoCond {
                        cond: term,
                        add: instance.add.clone(),
                        del: instance.del.clone(),
                    });
                }
            }
        }
        Ok(())
    }

    /// The precondition term of a binding when the precondition is a
    /// conjunction of literals and equalities (see [`simple_literals`]):
    /// relaxed reachability joined the binding on every positive atom and
    /// checked every equality and negated static atom, so only the fluent
    /// literals remain to be looked up.
    fn simple_precondition(&mut self, lits: &[(&LAtom, bool)], binding: &[ObjId]) -> Vec<Lit> {
        let mut args = std::mem::take(&mut self.args);
        let mut term = Vec::with_capacity(lits.len());
        for &(atom, positive) in lits {
            if !self.preds.fluent[atom.pred as usize] {
                continue;
            }
            self.resolve(&atom.args, binding, &mut args);
            if positive || self.model.relations[atom.pred as usize].contains(&args) {
                term.push(Lit::new(self.atoms.intern(atom.pred, &args), positive));
            }
        }
        self.args = args;
        term.sort_unstable();
        term.dedup();
        term
    }

    fn cost(&self, action: &NormAction, binding: &[ObjId]) -> Result<Cost, GroundError> {
        let mut total: Cost = 0;
        for term in &action.cost {
            let value = match term {
                CostTerm::Const(n) => *n,
                CostTerm::Function { name, args } => {
                    let mut objs = Vec::new();
                    self.resolve(args, binding, &mut objs);
                    let key = (name.clone(), objs);
                    *self.functions.get(&key).ok_or_else(|| {
                        let mut text = format!("({name}");
                        for o in &key.1 {
                            text.push(' ');
                            text.push_str(self.universe.name(*o));
                        }
                        text.push(')');
                        GroundError::Invalid(format!(
                            "no value for {text} in :init (cost of action `{}`)",
                            action.name
                        ))
                    })?
                }
            };
            if value < 0 {
                return Err(GroundError::Invalid(format!(
                    "negative cost {value} of action `{}`",
                    action.name
                )));
            }
            total = total.saturating_add(value as Cost);
        }
        Ok(total)
    }
}

/// The literals of a precondition that is a conjunction of atoms,
/// negated atoms and (in)equalities, or `None`. Relaxed reachability relaxes
/// such a precondition into a single rule that checks all of it except the
/// negated fluent atoms.
fn simple_literals(f: &Formula) -> Option<Vec<(&LAtom, bool)>> {
    let parts: &[Formula] = match f {
        Formula::True => &[],
        Formula::And(parts) => parts,
        f => std::slice::from_ref(f),
    };
    let mut out = Vec::with_capacity(parts.len());
    for p in parts {
        match p {
            Formula::Lit { atom, positive } => out.push((atom, *positive)),
            Formula::Eq { .. } => {}
            _ => return None,
        }
    }
    Some(out)
}

fn group_used_vars(g: &EffectGroup, num_vars: u32) -> Vec<bool> {
    let mut used = vec![false; num_vars as usize];
    fn mark_args(args: &[Arg], used: &mut [bool]) {
        for a in args {
            if let Arg::Var(v) = a {
                used[*v as usize] = true;
            }
        }
    }
    fn mark(f: &Formula, used: &mut [bool]) {
        match f {
            Formula::True | Formula::False => {}
            Formula::Lit { atom, .. } => mark_args(&atom.args, used),
            Formula::Eq { a, b, .. } => mark_args(&[*a, *b], used),
            Formula::And(ps) | Formula::Or(ps) => ps.iter().for_each(|p| mark(p, used)),
            Formula::Forall(_, b) | Formula::Exists(_, b) => mark(b, used),
        }
    }
    mark(&g.cond, &mut used);
    for a in g.adds.iter().chain(&g.dels) {
        mark_args(&a.args, &mut used);
    }
    used
}

fn collect_assignments(
    universe: &Universe,
    vars: &[(u32, TypeId)],
    i: usize,
    current: &mut [ObjId],
    out: &mut Vec<Vec<ObjId>>,
) {
    if i == vars.len() {
        out.push(vars.iter().map(|(v, _)| current[*v as usize]).collect());
        return;
    }
    let (slot, ty) = vars[i];
    for &o in universe.members(ty) {
        current[slot as usize] = o;
        collect_assignments(universe, vars, i + 1, current, out);
    }
}

pub(crate) fn sort_dedup<T: Ord>(v: &mut Vec<T>) {
    v.sort_unstable();
    v.dedup();
}

fn make_and(mut parts: Vec<G>) -> G {
    match parts.len() {
        0 => G::True,
        1 => parts.pop().unwrap_or(G::True),
        _ => G::And(parts),
    }
}

fn make_or(mut parts: Vec<G>) -> G {
    match parts.len() {
        0 => G::False,
        1 => parts.pop().unwrap_or(G::False),
        _ => G::Or(parts),
    }
}

/// Merges two sorted conjunctions; `None` if the result is contradictory.
fn conjoin(a: &[Lit], b: &[Lit]) -> Option<Vec<Lit>> {
    let mut out = Vec::with_capacity(a.len() + b.len());
    out.extend_from_slice(a);
    out.extend_from_slice(b);
    out.sort_unstable();
    out.dedup();
    if out.windows(2).any(|w| w[0].atom() == w[1].atom()) {
        return None;
    }
    Some(out)
}

/// Whether sorted `a` is a subset of sorted `b`.
fn subset(a: &[Lit], b: &[Lit]) -> bool {
    let mut j = 0;
    for x in a {
        while j < b.len() && b[j] < *x {
            j += 1;
        }
        if j == b.len() || b[j] != *x {
            return false;
        }
        j += 1;
    }
    true
}

/// Drops duplicate terms and terms implied by a shorter one (absorption:
/// `a or (a and b)` is `a`). Quadratic, so skipped on very long lists.
fn absorb(terms: &mut Vec<Vec<Lit>>) {
    terms.sort_unstable_by(|a, b| a.len().cmp(&b.len()).then_with(|| a.cmp(b)));
    terms.dedup();
    if terms.len() > 512 {
        return;
    }
    let mut kept: Vec<Vec<Lit>> = Vec::with_capacity(terms.len());
    for t in terms.drain(..) {
        if !kept.iter().any(|k| subset(k, &t)) {
            kept.push(t);
        }
    }
    *terms = kept;
}

/// The disjunctive normal form of `g`: a list of sorted, consistent
/// conjunctions of literals (empty list: false; one empty term: true).
pub(crate) fn dnf(g: &G, cap: usize) -> Result<Vec<Vec<Lit>>, GroundError> {
    let too_large = || GroundError::TooLarge {
        what: "disjuncts in one condition",
        limit: cap,
    };
    Ok(match g {
        G::True => vec![vec![]],
        G::False => vec![],
        G::Lit(l) => vec![vec![*l]],
        G::Or(parts) => {
            let mut out = Vec::new();
            for p in parts {
                out.extend(dnf(p, cap)?);
                if out.len() > cap {
                    return Err(too_large());
                }
            }
            absorb(&mut out);
            out
        }
        G::And(parts) => {
            // Literals first: they prune contradictory products early.
            let mut acc: Vec<Vec<Lit>> = vec![vec![]];
            let mut lits: Vec<Lit> = Vec::new();
            let mut complex = Vec::new();
            for p in parts {
                match p {
                    G::Lit(l) => lits.push(*l),
                    p => complex.push(p),
                }
            }
            match conjoin(&lits, &[]) {
                Some(l) => acc[0] = l,
                None => return Ok(vec![]),
            }
            for p in complex {
                let terms = dnf(p, cap)?;
                let mut next = Vec::new();
                for a in &acc {
                    for t in &terms {
                        if let Some(m) = conjoin(a, t) {
                            next.push(m);
                        }
                    }
                    if next.len() > cap * 4 {
                        absorb(&mut next);
                        if next.len() > cap {
                            return Err(too_large());
                        }
                    }
                }
                absorb(&mut next);
                if next.len() > cap {
                    return Err(too_large());
                }
                acc = next;
                if acc.is_empty() {
                    break;
                }
            }
            acc
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn l(atom: u32, positive: bool) -> G {
        G::Lit(Lit::new(atom, positive))
    }

    fn terms(t: &[Vec<Lit>]) -> Vec<Vec<(u32, bool)>> {
        t.iter()
            .map(|c| c.iter().map(|l| (l.atom(), l.positive())).collect())
            .collect()
    }

    #[test]
    fn dnf_distributes_and_drops_contradictions() {
        // (a or b) and (not a or c)  ==  (a and c) or (b and not a) or (b and c)
        let g = G::And(vec![
            G::Or(vec![l(0, true), l(1, true)]),
            G::Or(vec![l(0, false), l(2, true)]),
        ]);
        let t = dnf(&g, 100).unwrap();
        assert_eq!(
            terms(&t),
            [
                vec![(0, true), (2, true)],
                vec![(0, false), (1, true)],
                vec![(1, true), (2, true)]
            ]
        );
    }

    #[test]
    fn dnf_absorbs_implied_terms() {
        // a or (a and b)  ==  a
        let g = G::Or(vec![l(0, true), G::And(vec![l(0, true), l(1, true)])]);
        assert_eq!(terms(&dnf(&g, 100).unwrap()), [vec![(0, true)]]);
    }

    #[test]
    fn dnf_cap_is_an_error() {
        // (a1 or b1) and ... and (a5 or b5) has 32 terms.
        let g = G::And(
            (0..5)
                .map(|i| G::Or(vec![l(2 * i, true), l(2 * i + 1, true)]))
                .collect(),
        );
        assert_eq!(dnf(&g, 32).unwrap().len(), 32);
        assert!(matches!(dnf(&g, 31), Err(GroundError::TooLarge { .. })));
    }
}
