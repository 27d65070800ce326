//! Lifted invariant synthesis: mutex groups as Fast Downward's translator
//! finds them.
//!
//! Owns the search for *invariants* of the lifted task (Helmert 2009,
//! "Concise finite-domain representations for PDDL planning tasks", AIJ
//! 173(5-6), section 5) and their instantiation into *mutex groups*: sets
//! of reachable atoms of which at most one is true in every reachable
//! state. `ground/fd_order.rs` turns the groups into Fast Downward's
//! finite-domain variables, so the groups must be the very sets the
//! translator finds: which groups exist decides its variables, and its
//! variables decide the tie order that expansion counts depend on.
//!
//! An [`Invariant`] has `k` parameters and a set of [`Part`]s, at most one
//! per predicate. A part says which argument position of its predicate
//! holds each parameter; the one remaining position, if any, is *counted*:
//! it ranges over all objects. An *instance* binds the parameters to
//! objects; the invariant claims that every instance has at most one true
//! atom in every reachable state. It holds in the initial state for the
//! instances [`groups`] keeps, and it is preserved by every action when the
//! invariant is *balanced*: every add effect that can make an atom of some
//! instance true comes with a delete effect that makes another atom of the
//! same instance false, one that is guaranteed to be true before (or the
//! added atom was already true), and no action adds two different atoms of
//! one instance (the action is not *too heavy*).
//!
//! The search ([`synthesize`]) starts from one-part candidates (every
//! fluent predicate, every choice of counted position) and processes them
//! first in, first out: a balanced candidate is an invariant, a too heavy
//! one is dropped, and an unbalanced one is dropped but enqueues its
//! *refinements*: itself plus a part for a delete effect of the first
//! unbalanced action, chosen so that the delete covers the instance of the
//! unbalanced add effect. Candidates are deduplicated in a canonical form
//! (parts sorted by predicate, parameters numbered by the first part's
//! positions).
//!
//! The checks quantify over the ways action variables can be identified:
//! a check holds only if it holds for every partition of the variables
//! and constants involved that the precondition's (in)equalities allow
//! (distinct constants never merge). The partitions are enumerated, which
//! is cheap for the handful of variables a schema has; above
//! [`MAX_TERMS`] terms a check gives up on the safe side (too heavy,
//! unbalanced), as does any condition that is not a plain conjunction: the
//! only literals relied upon are the top-level conjuncts of a precondition
//! or effect condition. Missing an invariant costs a variable; claiming a
//! wrong one would break search, so every doubt goes to "not an
//! invariant". Types are ignored, as the translator ignores them here.
//!
//! Invariant of this module: every returned invariant is balanced for
//! every action, so every group [`groups`] returns is a set of reachable
//! atoms at most one of which is true in any reachable state.

// `ground/fd_order.rs` is the caller; until it is merged only the tests
// use this module.

use std::collections::VecDeque;

use rustc_hash::{FxHashMap, FxHashSet};

use super::normalize::{Arg, Formula, LAtom, NormAction, Predicates};
use super::universe::ObjId;

/// Most distinct terms one check enumerates the partitions of; beyond this
/// the check answers on the safe side (Bell(9) = 21147 partitions).
pub(crate) const MAX_TERMS: usize = 9;

/// The translator's default cap on processed candidates.
pub(crate) const DEFAULT_MAX_CANDIDATES: usize = 100_000;

/// A part: the atoms of `pred` whose argument at position `order[i]` is the
/// invariant's i-th parameter; the one other position, if any (`counted`),
/// ranges over all objects.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Part {
    pub pred: u32,
    pub order: Vec<usize>,
    pub counted: Option<usize>,
}

impl Part {
    /// The instance (parameter values) an atom of this part belongs to.
    fn instance<T: Copy>(&self, args: &[T]) -> Vec<T> {
        self.order.iter().map(|&p| args[p]).collect()
    }
}

/// At most one atom of each instance (binding of the parameters) is true in
/// every reachable state. Canonical form: parts sorted by predicate (one
/// per predicate), all with the same number of parameters, numbered so
/// that the first part's positions ascend.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Invariant {
    pub parts: Vec<Part>,
}

impl Invariant {
    /// The canonical form of the invariant with these parts.
    fn canonical(mut parts: Vec<Part>) -> Invariant {
        parts.sort();
        if let Some(first) = parts.first() {
            // perm[new] = old parameter index.
            let mut perm: Vec<usize> = (0..first.order.len()).collect();
            perm.sort_by_key(|&i| first.order[i]);
            for p in &mut parts {
                p.order = perm.iter().map(|&old| p.order[old]).collect();
            }
        }
        Invariant { parts }
    }

    fn part(&self, pred: u32) -> Option<&Part> {
        self.parts.iter().find(|p| p.pred == pred)
    }
}

/// The top-level conjuncts of a condition that the checks rely on.
#[derive(Clone, Debug, Default)]
struct Conj {
    /// Positive atoms, true whenever the condition holds.
    atoms: Vec<LAtom>,
    /// Pairs of terms that must be equal.
    eq: Vec<(Arg, Arg)>,
    /// Pairs of terms that must differ.
    neq: Vec<(Arg, Arg)>,
    /// Negative atoms, false whenever the condition holds.
    neg: Vec<LAtom>,
    /// The condition can never hold.
    unsat: bool,
}

impl Conj {
    fn of(f: &Formula) -> Conj {
        let mut c = Conj::default();
        c.add(f);
        c
    }

    fn add(&mut self, f: &Formula) {
        match f {
            Formula::True => {}
            Formula::False => self.unsat = true,
            Formula::Lit {
                atom,
                positive: true,
            } => self.atoms.push(atom.clone()),
            Formula::Eq { a, b, positive } => {
                if *positive {
                    self.eq.push((*a, *b));
                } else {
                    self.neq.push((*a, *b));
                }
            }
            Formula::Lit {
                atom,
                positive: false,
            } => self.neg.push(atom.clone()),
            Formula::And(fs) => fs.iter().for_each(|f| self.add(f)),
            // Disjunctions and quantified conditions guarantee nothing the
            // checks use: relying on less is safe.
            Formula::Or(_) | Formula::Forall(..) | Formula::Exists(..) => {}
        }
    }
}

/// One effect group of an action, prepared for the checks.
struct Group {
    vars: Vec<u32>,
    cond: Conj,
    /// Whether the condition is literally `True`.
    unconditional: bool,
    raw_cond: Formula,
    adds: Vec<LAtom>,
    dels: Vec<LAtom>,
}

/// An action prepared for the checks.
struct Action {
    pre: Conj,
    groups: Vec<Group>,
    /// First slot free for renamed copies of quantified variables.
    num_vars: u32,
}

impl Action {
    fn new(a: &NormAction) -> Action {
        Action {
            pre: Conj::of(&a.pre),
            groups: a
                .effects
                .iter()
                .map(|g| Group {
                    vars: g.vars.iter().map(|&(s, _)| s).collect(),
                    cond: Conj::of(&g.cond),
                    unconditional: g.cond == Formula::True,
                    raw_cond: g.cond.clone(),
                    adds: g.adds.clone(),
                    dels: g.dels.clone(),
                })
                .collect(),
            num_vars: a.num_vars,
        }
    }

    fn adds_any(&self, inv: &Invariant) -> bool {
        self.groups
            .iter()
            .any(|g| g.adds.iter().any(|a| inv.part(a.pred).is_some()))
    }
}

/// What one check may assume about an identification of terms: the
/// (in)equalities of the conditions involved, and that no atom they
/// require true is one they require false.
#[derive(Default)]
struct Constraints {
    eq: Vec<(Arg, Arg)>,
    neq: Vec<(Arg, Arg)>,
    pos: Vec<LAtom>,
    neg: Vec<LAtom>,
}

impl Constraints {
    fn extend(&mut self, c: &Conj) {
        self.eq.extend_from_slice(&c.eq);
        self.neq.extend_from_slice(&c.neq);
        self.pos.extend_from_slice(&c.atoms);
        self.neg.extend_from_slice(&c.neg);
    }

    /// The positive and negative atoms that could clash (same predicate).
    fn clashing(&self) -> (Vec<&LAtom>, Vec<&LAtom>) {
        let pos: Vec<&LAtom> = self
            .pos
            .iter()
            .filter(|p| self.neg.iter().any(|n| n.pred == p.pred))
            .collect();
        let neg: Vec<&LAtom> = self
            .neg
            .iter()
            .filter(|n| self.pos.iter().any(|p| n.pred == p.pred))
            .collect();
        (pos, neg)
    }
}

/// The block of each term under one partition.
type Blocks<'a> = dyn Fn(Arg) -> usize + 'a;

/// The outcome of a check that may give up.
enum Found {
    Yes,
    No,
    TooMany,
}

/// Whether some partition of `terms` allowed by `cons` satisfies `test`.
/// `test` gets the block of a term through the closure it is handed.
fn exists_partition(
    terms: &[Arg],
    cons: &Constraints,
    test: &mut dyn FnMut(&Blocks) -> bool,
) -> Found {
    let mut terms = terms.to_vec();
    // Equality constraints connect terms the test may not mention, and
    // clashing literals constrain theirs.
    let (pos, neg) = cons.clashing();
    for &(a, b) in &cons.eq {
        push_terms(&mut terms, &[a, b]);
    }
    for l in pos.iter().chain(&neg) {
        push_terms(&mut terms, &l.args);
    }
    if terms.len() > MAX_TERMS {
        return Found::TooMany;
    }
    let n = terms.len();
    let index = |t: Arg| terms.iter().position(|&x| x == t);
    // Constraint pairs as term indices; pairs with a term outside the set
    // cannot be violated by any choice here (the term is free).
    let mut same = Vec::new();
    let mut differ = Vec::new();
    for &(a, b) in &cons.eq {
        if let (Some(i), Some(j)) = (index(a), index(b)) {
            same.push((i.min(j), i.max(j)));
        }
    }
    for &(a, b) in &cons.neq {
        if let (Some(i), Some(j)) = (index(a), index(b)) {
            if i == j {
                return Found::No;
            }
            differ.push((i.min(j), i.max(j)));
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            if let (Arg::Obj(x), Arg::Obj(y)) = (terms[i], terms[j]) {
                if x != y {
                    differ.push((i, j));
                }
            }
        }
    }
    let mut block = vec![0usize; n];
    let found = partitions(
        0,
        0,
        &mut block,
        &same,
        &differ,
        &mut |block: &[usize]| {
            let lookup = |t: Arg| {
                // Every term a test mentions is in `terms` (callers collect
                // them); were one missing, it would get a block of its own.
                terms.iter().position(|&x| x == t).map_or_else(
                    || match t {
                        Arg::Var(s) => n + 2 * s as usize,
                        Arg::Obj(o) => n + 2 * o.0 as usize + 1,
                    },
                    |i| block[i],
                )
            };
            let clash = pos
                .iter()
                .any(|p| neg.iter().any(|q| same_atom(&lookup, p, q)));
            !clash && test(&lookup)
        },
    );
    if found {
        Found::Yes
    } else {
        Found::No
    }
}

/// Enumerates restricted growth strings from position `i` (`used` blocks so
/// far) that respect the constraints; stops at the first leaf `leaf`
/// accepts.
fn partitions(
    i: usize,
    used: usize,
    block: &mut Vec<usize>,
    same: &[(usize, usize)],
    differ: &[(usize, usize)],
    leaf: &mut dyn FnMut(&[usize]) -> bool,
) -> bool {
    if i == block.len() {
        return leaf(block);
    }
    for b in 0..=used {
        block[i] = b;
        let ok = same
            .iter()
            .filter(|&&(_, j)| j == i)
            .all(|&(k, _)| block[k] == b)
            && differ
                .iter()
                .filter(|&&(_, j)| j == i)
                .all(|&(k, _)| block[k] != b);
        if ok && partitions(i + 1, used.max(b + 1), block, same, differ, leaf) {
            return true;
        }
    }
    false
}

fn push_terms(terms: &mut Vec<Arg>, args: &[Arg]) {
    for &a in args {
        if !terms.contains(&a) {
            terms.push(a);
        }
    }
}

/// Whether two atoms are equal under a partition.
fn same_atom(b: &Blocks, x: &LAtom, y: &LAtom) -> bool {
    x.pred == y.pred && x.args.iter().zip(&y.args).all(|(&s, &t)| b(s) == b(t))
}

fn same_terms(b: &Blocks, x: &[Arg], y: &[Arg]) -> bool {
    x.iter().zip(y).all(|(&s, &t)| b(s) == b(t))
}

/// `atom` with the slots in `vars` moved to fresh slots from `offset` on.
fn renamed(atom: &LAtom, vars: &[u32], offset: u32) -> LAtom {
    LAtom {
        pred: atom.pred,
        args: atom
            .args
            .iter()
            .map(|&a| rename_arg(a, vars, offset))
            .collect(),
    }
}

fn rename_arg(a: Arg, vars: &[u32], offset: u32) -> Arg {
    match a {
        Arg::Var(s) if vars.contains(&s) => Arg::Var(s + offset),
        a => a,
    }
}

fn renamed_conj(c: &Conj, vars: &[u32], offset: u32) -> Conj {
    let pair = |&(a, b): &(Arg, Arg)| (rename_arg(a, vars, offset), rename_arg(b, vars, offset));
    Conj {
        atoms: c.atoms.iter().map(|a| renamed(a, vars, offset)).collect(),
        eq: c.eq.iter().map(pair).collect(),
        neq: c.neq.iter().map(pair).collect(),
        neg: c.neg.iter().map(|a| renamed(a, vars, offset)).collect(),
        unsat: c.unsat,
    }
}

/// Whether `action` may add two different atoms of one instance of `inv`:
/// two add effects, or two instances of one quantified add effect, whose
/// instances can coincide while the atoms differ.
fn too_heavy(action: &Action, inv: &Invariant) -> bool {
    // (group, add) of every threatening add effect.
    let mut threats = Vec::new();
    for (gi, g) in action.groups.iter().enumerate() {
        if g.cond.unsat {
            continue;
        }
        for a in &g.adds {
            if let Some(p) = inv.part(a.pred) {
                threats.push((gi, a, p));
            }
        }
    }
    let offset = action.num_vars;
    for (i, &(gi, a1, p1)) in threats.iter().enumerate() {
        for &(gj, a2, p2) in &threats[i..] {
            let gs = &action.groups[gi];
            // The same instance of a quantified group, unless it is one
            // effect compared with itself.
            if !std::ptr::eq(a1, a2)
                && heavy_pair(
                    action,
                    GroupAdd {
                        group: gs,
                        atom: a1,
                        part: p1,
                    },
                    GroupAdd {
                        group: &action.groups[gj],
                        atom: a2,
                        part: p2,
                    },
                    None,
                )
            {
                return true;
            }
            // Two instances of the same quantified group.
            if gi == gj
                && !gs.vars.is_empty()
                && heavy_pair(
                    action,
                    GroupAdd {
                        group: gs,
                        atom: a1,
                        part: p1,
                    },
                    GroupAdd {
                        group: gs,
                        atom: a2,
                        part: p2,
                    },
                    Some(offset),
                )
            {
                return true;
            }
        }
    }
    false
}

/// An add effect of an action's effect group, with the invariant part it
/// matches.
#[derive(Clone, Copy)]
struct GroupAdd<'a> {
    group: &'a Group,
    atom: &'a LAtom,
    part: &'a Part,
}

/// Whether adds `first` and `second` (its group's quantified variables
/// renamed when `rename` is set) can be different atoms of one instance.
fn heavy_pair(
    action: &Action,
    first: GroupAdd<'_>,
    second: GroupAdd<'_>,
    rename: Option<u32>,
) -> bool {
    let GroupAdd {
        group: g1,
        atom: a1,
        part: p1,
    } = first;
    let GroupAdd {
        group: g2,
        atom: a2,
        part: p2,
    } = second;
    let (a2, c2) = match rename {
        Some(off) => (
            renamed(a2, &g2.vars, off),
            renamed_conj(&g2.cond, &g2.vars, off),
        ),
        None => (a2.clone(), g2.cond.clone()),
    };
    let mut cons = Constraints::default();
    cons.extend(&action.pre);
    cons.extend(&g1.cond);
    cons.extend(&c2);
    let mut terms = Vec::new();
    push_terms(&mut terms, &a1.args);
    push_terms(&mut terms, &a2.args);
    let i1 = p1.instance(&a1.args);
    let i2 = p2.instance(&a2.args);
    let known: Vec<&LAtom> = action
        .pre
        .atoms
        .iter()
        .chain(&g1.cond.atoms)
        .chain(&c2.atoms)
        .collect();
    for l in &known {
        if l.pred == a1.pred || l.pred == a2.pred {
            push_terms(&mut terms, &l.args);
        }
    }
    // Adds of atoms that are already true make nothing new true.
    let found = exists_partition(&terms, &cons, &mut |b| {
        same_terms(b, &i1, &i2)
            && !same_atom(b, a1, &a2)
            && !known
                .iter()
                .any(|l| same_atom(b, l, a1) || same_atom(b, l, &a2))
    });
    !matches!(found, Found::No)
}

/// Whether the add effect `add` of group `gi` can make an atom of some
/// instance true without making another atom of it false: for some
/// identification of variables, the added atom is not a guaranteed-true
/// atom, and no delete effect that fires with it removes a
/// guaranteed-true atom of the same instance that no add effect of the
/// action adds back (the added atom itself included).
fn add_unbalanced(action: &Action, gi: usize, add: &LAtom, part: &Part, inv: &Invariant) -> bool {
    let g = &action.groups[gi];
    let known: Vec<&LAtom> = action.pre.atoms.iter().chain(&g.cond.atoms).collect();
    // Deletes that fire whenever the add does.
    let mut dels: Vec<(&LAtom, &Part)> = Vec::new();
    for h in &action.groups {
        let fires = h.vars.iter().all(|v| g.vars.contains(v))
            && (h.unconditional || h.raw_cond == g.raw_cond);
        if !fires {
            continue;
        }
        for d in &h.dels {
            if let Some(p) = inv.part(d.pred) {
                dels.push((d, p));
            }
        }
    }
    // Every add effect that may fire with this one, including other
    // instances of its own quantified group (renamed): a delete of an atom
    // that is also added removes nothing, since adds win.
    let mut adds: Vec<LAtom> = Vec::new();
    for (hi, h) in action.groups.iter().enumerate() {
        if h.cond.unsat {
            continue;
        }
        for a in &h.adds {
            if dels.iter().any(|(d, _)| d.pred == a.pred) {
                adds.push(a.clone());
                if hi == gi && !h.vars.is_empty() {
                    adds.push(renamed(a, &h.vars, action.num_vars));
                }
            }
        }
    }
    let mut terms = Vec::new();
    push_terms(&mut terms, &add.args);
    for (d, _) in &dels {
        push_terms(&mut terms, &d.args);
    }
    for a in &adds {
        push_terms(&mut terms, &a.args);
    }
    for l in &known {
        if l.pred == add.pred || dels.iter().any(|(d, _)| d.pred == l.pred) {
            push_terms(&mut terms, &l.args);
        }
    }
    let mut cons = Constraints::default();
    cons.extend(&action.pre);
    cons.extend(&g.cond);
    let inst = part.instance(&add.args);
    let found = exists_partition(&terms, &cons, &mut |b| {
        let already_true = known.iter().any(|l| same_atom(b, l, add));
        if already_true {
            return false;
        }
        let balanced = dels.iter().any(|&(d, p)| {
            same_terms(b, &p.instance(&d.args), &inst)
                && !same_atom(b, d, add)
                && !adds.iter().any(|a| same_atom(b, d, a))
                && known.iter().any(|l| same_atom(b, l, d))
        });
        !balanced
    });
    !matches!(found, Found::No)
}

/// The refinements of `inv` that could balance `add` (matching `part`):
/// `inv` plus a part for a delete effect of a new predicate whose instance
/// is the add's.
fn refinements(action: &Action, add: &LAtom, part: &Part, inv: &Invariant) -> Vec<Invariant> {
    let inst = part.instance(&add.args);
    let mut out = Vec::new();
    for g in &action.groups {
        for d in &g.dels {
            if inv.part(d.pred).is_some() {
                continue;
            }
            // For each parameter, the positions of the delete holding the
            // add's term for it.
            let choices: Vec<Vec<usize>> = inst
                .iter()
                .map(|t| (0..d.args.len()).filter(|&j| d.args[j] == *t).collect())
                .collect();
            let mut order = Vec::with_capacity(inst.len());
            orders(&choices, &mut order, &mut |order: &[usize]| {
                let rest: Vec<usize> = (0..d.args.len()).filter(|j| !order.contains(j)).collect();
                if rest.len() <= 1 {
                    let mut parts = inv.parts.clone();
                    parts.push(Part {
                        pred: d.pred,
                        order: order.to_vec(),
                        counted: rest.first().copied(),
                    });
                    out.push(Invariant::canonical(parts));
                }
            });
        }
    }
    out
}

/// Calls `f` with every choice of distinct positions, one from each list.
fn orders(choices: &[Vec<usize>], order: &mut Vec<usize>, f: &mut dyn FnMut(&[usize])) {
    let i = order.len();
    if i == choices.len() {
        f(order);
        return;
    }
    for &j in &choices[i] {
        if !order.contains(&j) {
            order.push(j);
            orders(choices, order, f);
            order.pop();
        }
    }
}

/// What checking one candidate gives.
enum Verdict {
    Invariant,
    /// Not an invariant; its refinements (possibly none) are to be tried.
    Refine(Vec<Invariant>),
}

fn check(actions: &[Action], inv: &Invariant) -> Verdict {
    for a in actions {
        if a.pre.unsat || !a.adds_any(inv) {
            continue;
        }
        if too_heavy(a, inv) {
            return Verdict::Refine(Vec::new());
        }
        for (gi, g) in a.groups.iter().enumerate() {
            if g.cond.unsat {
                continue;
            }
            for add in &g.adds {
                let Some(part) = inv.part(add.pred) else {
                    continue;
                };
                if add_unbalanced(a, gi, add, part, inv) {
                    return Verdict::Refine(refinements(a, add, part, inv));
                }
            }
        }
    }
    Verdict::Invariant
}

/// The invariants of the lifted task, found by processing at most
/// `max_candidates` candidates (the translator's default is
/// [`DEFAULT_MAX_CANDIDATES`]). Only fluent predicates take part.
pub(crate) fn synthesize(
    actions: &[NormAction],
    preds: &Predicates,
    max_candidates: usize,
) -> Vec<Invariant> {
    let actions: Vec<Action> = actions.iter().map(Action::new).collect();
    let mut queue = VecDeque::new();
    let mut seen = FxHashSet::default();
    for pred in 0..preds.len() {
        if !preds.fluent[pred] {
            continue;
        }
        let n = preds.arity[pred];
        for counted in std::iter::once(None).chain((0..n).map(Some)) {
            let inv = Invariant::canonical(vec![Part {
                pred: pred as u32,
                order: (0..n).filter(|&i| Some(i) != counted).collect(),
                counted,
            }]);
            if seen.insert(inv.clone()) {
                queue.push_back(inv);
            }
        }
    }
    let mut found = Vec::new();
    let mut processed = 0;
    while let Some(inv) = queue.pop_front() {
        if processed == max_candidates {
            break;
        }
        processed += 1;
        match check(&actions, &inv) {
            Verdict::Invariant => found.push(inv),
            Verdict::Refine(next) => {
                for r in next {
                    if seen.insert(r.clone()) {
                        queue.push_back(r);
                    }
                }
            }
        }
    }
    found
}

/// `actions` with every negative literal of their preconditions and
/// effect conditions relaxed to true. The translator's relaxed exploration
/// ignores negative conditions, static ones included, while ours
/// (`program`) keeps negated static atoms as filters; grounding these
/// actions instead gives the translator's reachable atoms, whose groups
/// are the translator's groups (its greedy choice of variables depends on
/// group sizes, before unreachable values are pruned).
pub(crate) fn without_negative_conditions(actions: &[NormAction]) -> Vec<NormAction> {
    fn relax(f: &Formula) -> Formula {
        match f {
            Formula::Lit {
                positive: false, ..
            } => Formula::True,
            Formula::And(fs) => Formula::And(fs.iter().map(relax).collect()),
            Formula::Or(fs) => Formula::Or(fs.iter().map(relax).collect()),
            Formula::Forall(vs, body) => Formula::Forall(vs.clone(), Box::new(relax(body))),
            Formula::Exists(vs, body) => Formula::Exists(vs.clone(), Box::new(relax(body))),
            f => f.clone(),
        }
    }
    actions
        .iter()
        .map(|a| {
            let mut a = a.clone();
            a.pre = relax(&a.pre);
            for g in &mut a.effects {
                g.cond = relax(&g.cond);
            }
            a
        })
        .collect()
}

/// The mutex groups: for every invariant and every instance with exactly
/// one atom true in `init` (instances with none, or with two or more, are
/// not groups), the atoms of `reachable` matching one of its parts under
/// that binding, when they are at least two (as in the translator, where a
/// lone atom is left to a binary variable). The order of groups and of
/// atoms within one is unspecified; two invariants may give the same
/// group twice.
pub(crate) fn groups(
    invs: &[Invariant],
    init: &[(u32, Vec<ObjId>)],
    reachable: &[(u32, Vec<ObjId>)],
) -> Vec<Vec<(u32, Vec<ObjId>)>> {
    let mut out = Vec::new();
    for inv in invs {
        let mut count: FxHashMap<Vec<ObjId>, usize> = FxHashMap::default();
        for (pred, args) in init {
            if let Some(p) = inv.part(*pred) {
                *count.entry(p.instance(args)).or_default() += 1;
            }
        }
        let mut members: FxHashMap<Vec<ObjId>, Vec<(u32, Vec<ObjId>)>> = FxHashMap::default();
        for (pred, args) in reachable {
            if let Some(p) = inv.part(*pred) {
                let inst = p.instance(args);
                if count.get(&inst) == Some(&1) {
                    members.entry(inst).or_default().push((*pred, args.clone()));
                }
            }
        }
        let mut insts: Vec<_> = count.into_iter().filter(|&(_, c)| c == 1).collect();
        insts.sort();
        for (inst, _) in insts {
            let group = members.remove(&inst).unwrap_or_default();
            // A single atom is no group for the translator: it becomes a
            // binary variable like any fact no group covers.
            if group.len() >= 2 {
                out.push(group);
            }
        }
    }
    out
}

/// The integration tests' shared skip policy, for the test below that
/// needs the IPC tasks and Fast Downward (its items are `pub` for the
/// test crates that include it).
#[cfg(test)]
#[path = "../../tests/skip/mod.rs"]
#[allow(unreachable_pub)]
mod skip_policy;

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;
    use std::path::Path;
    use std::process::Stdio;

    use super::skip_policy as skip;
    use super::*;
    use crate::ground::universe::Universe;
    use crate::ground::{explore, normalize};
    use crate::pddl::parse_task;

    /// What the module finds for one task, in readable form.
    struct Found {
        /// Invariants as `{p(X,?) q(X)}`, parts sorted by name, sorted.
        invariants: Vec<String>,
        /// Groups as sets of atoms `p(a, b)`, as Fast Downward prints them.
        groups: BTreeSet<BTreeSet<String>>,
        /// How many groups there are, counting duplicates.
        num_groups: usize,
    }

    fn show_invariant(inv: &Invariant, preds: &Predicates) -> String {
        const NAMES: [&str; 6] = ["X", "Y", "Z", "U", "V", "W"];
        let mut parts: Vec<String> = inv
            .parts
            .iter()
            .map(|p| {
                let args: Vec<String> = (0..preds.arity[p.pred as usize])
                    .map(|j| match p.order.iter().position(|&o| o == j) {
                        Some(i) => NAMES.get(i).copied().unwrap_or("P").to_string(),
                        None => "?".to_string(),
                    })
                    .collect();
                format!("{}({})", preds.names[p.pred as usize], args.join(","))
            })
            .collect();
        parts.sort();
        format!("{{{}}}", parts.join(" "))
    }

    fn analyse(domain: &str, problem: &str) -> Found {
        let (d, p) = parse_task(crate::PddlText {
            domain,
            domain_file: "d.pddl",
            problem,
            problem_file: "p.pddl",
        })
        .expect("test task parses");
        let mut universe = Universe::new(&d, &p);
        let preds = Predicates::new(&d);
        let actions: Vec<NormAction> = d
            .actions
            .iter()
            .map(|a| normalize::action(a, &mut universe, &preds).expect("action normalises"))
            .collect();
        let relaxed = without_negative_conditions(&actions);
        let (program, model) =
            explore(&relaxed, &preds, &universe, &p, &Default::default()).expect("model computes");
        let fluent = |p: u32| (p as usize) < preds.len() && preds.fluent[p as usize];
        let init: Vec<(u32, Vec<ObjId>)> = program
            .facts
            .iter()
            .filter(|(p, _)| fluent(*p))
            .cloned()
            .collect();
        let reachable: Vec<(u32, Vec<ObjId>)> = (0..preds.len() as u32)
            .filter(|&p| fluent(p))
            .flat_map(|p| {
                model.relations[p as usize]
                    .iter()
                    .map(move |t| (p, t.to_vec()))
            })
            .collect();
        let invs = synthesize(&actions, &preds, DEFAULT_MAX_CANDIDATES);
        let mut invariants: Vec<String> = invs.iter().map(|i| show_invariant(i, &preds)).collect();
        invariants.sort();
        let gs = groups(&invs, &init, &reachable);
        let show_atom = |(p, args): &(u32, Vec<ObjId>)| {
            let args: Vec<&str> = args.iter().map(|&o| universe.name(o)).collect();
            format!("{}({})", preds.names[*p as usize], args.join(", ")).to_lowercase()
        };
        Found {
            invariants,
            num_groups: gs.len(),
            groups: gs
                .iter()
                .map(|g| g.iter().map(show_atom).collect())
                .collect(),
        }
    }

    const BLOCKS: &str = "(define (domain blocks)
      (:requirements :strips)
      (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
      (:action pick-up :parameters (?x)
        :precondition (and (clear ?x) (ontable ?x) (handempty))
        :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
      (:action put-down :parameters (?x)
        :precondition (holding ?x)
        :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
      (:action stack :parameters (?x ?y)
        :precondition (and (holding ?x) (clear ?y))
        :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
      (:action unstack :parameters (?x ?y)
        :precondition (and (on ?x ?y) (clear ?x) (handempty))
        :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))";

    #[test]
    fn blocksworld_invariants_are_the_three_known_ones() {
        let f = analyse(
            BLOCKS,
            "(define (problem p) (:domain blocks) (:objects a b)
              (:init (on a b) (ontable b) (clear a) (handempty))
              (:goal (on b a)))",
        );
        // Where a block is; what is on a block; what the hand holds.
        assert_eq!(
            f.invariants,
            [
                "{clear(X) holding(X) on(?,X)}",
                "{handempty() holding(?)}",
                "{holding(X) on(X,?) ontable(X)}",
            ]
        );
        let set = |xs: &[&str]| xs.iter().map(|s| s.to_string()).collect::<BTreeSet<_>>();
        // Without an inequality, `(stack a a)` is relaxed-reachable, so
        // `(on a a)` is a reachable atom and belongs to two groups.
        let expected: BTreeSet<BTreeSet<String>> = [
            set(&["clear(a)", "holding(a)", "on(a, a)", "on(b, a)"]),
            set(&["clear(b)", "holding(b)", "on(a, b)", "on(b, b)"]),
            set(&["handempty()", "holding(a)", "holding(b)"]),
            set(&["holding(a)", "on(a, a)", "on(a, b)", "ontable(a)"]),
            set(&["holding(b)", "on(b, a)", "on(b, b)", "ontable(b)"]),
        ]
        .into_iter()
        .collect();
        assert_eq!(f.groups, expected);
        assert_eq!(f.num_groups, 5);
    }

    fn strings(xs: &[&str]) -> Vec<String> {
        xs.iter().map(|s| s.to_string()).collect()
    }

    const GRIPPER: &str = "(define (domain gripper)
      (:requirements :strips)
      (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
      (:action move :parameters (?from ?to)
        :precondition (and (room ?from) (room ?to) (at-robby ?from))
        :effect (and (at-robby ?to) (not (at-robby ?from))))
      (:action pick :parameters (?obj ?room ?gripper)
        :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)
                           (at ?obj ?room) (at-robby ?room) (free ?gripper))
        :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
      (:action drop :parameters (?obj ?room ?gripper)
        :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)
                           (carry ?obj ?gripper) (at-robby ?room))
        :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))";

    #[test]
    fn gripper_invariants_place_the_robot_the_balls_and_the_grippers() {
        let f = analyse(
            GRIPPER,
            "(define (problem p) (:domain gripper) (:objects r1 r2 b1 left)
              (:init (room r1) (room r2) (ball b1) (gripper left)
                     (at-robby r1) (at b1 r1) (free left))
              (:goal (at b1 r2)))",
        );
        // `move` has no `(not (= ?from ?to))`: moving to the room the
        // robot is in adds an atom that is already true, which is fine.
        assert_eq!(
            f.invariants,
            strings(&[
                "{at(X,?) carry(X,?)}",
                "{at-robby(?)}",
                "{carry(?,X) free(X)}"
            ])
        );
        let expected: BTreeSet<BTreeSet<String>> = [
            vec!["at-robby(r1)", "at-robby(r2)"],
            vec!["at(b1, r1)", "at(b1, r2)", "carry(b1, left)"],
            vec!["carry(b1, left)", "free(left)"],
        ]
        .iter()
        .map(|g| g.iter().map(|s| s.to_string()).collect())
        .collect();
        assert_eq!(f.groups, expected);
    }

    /// Two objects move at once; only the inequality keeps the two add
    /// effects out of one instance.
    fn pair_move(precondition_extra: &str) -> String {
        format!(
            "(define (domain pair)
              (:requirements :strips :equality)
              (:predicates (at ?x ?l))
              (:action move2 :parameters (?x ?y ?k1 ?k2 ?l1 ?l2)
                :precondition (and (at ?x ?k1) (at ?y ?k2) {precondition_extra})
                :effect (and (not (at ?x ?k1)) (not (at ?y ?k2)) (at ?x ?l1) (at ?y ?l2))))"
        )
    }

    const PAIR_PROBLEM: &str = "(define (problem p) (:domain pair) (:objects a b l m)
      (:init (at a l) (at b m)) (:goal (at a m)))";

    #[test]
    fn an_inequality_keeps_two_adds_apart() {
        let f = analyse(&pair_move("(not (= ?x ?y))"), PAIR_PROBLEM);
        assert_eq!(f.invariants, strings(&["{at(X,?)}"]));
        // Every object can be anywhere (objects are untyped).
        let group = |x: &str| -> BTreeSet<String> {
            ["a", "b", "l", "m"]
                .iter()
                .map(|l| format!("at({x}, {l})"))
                .collect()
        };
        assert_eq!(f.groups, [group("a"), group("b")].into_iter().collect());
    }

    #[test]
    fn without_the_inequality_the_action_is_too_heavy() {
        // With ?x = ?y it adds (at x l1) and (at x l2): two places at once.
        let f = analyse(&pair_move(""), PAIR_PROBLEM);
        assert!(f.invariants.is_empty(), "{:?}", f.invariants);
        assert_eq!(f.num_groups, 0);
    }

    #[test]
    fn two_instances_of_a_quantified_add_are_too_heavy() {
        // `spread` puts the thing everywhere at once; `step` alone would
        // keep one place per thing.
        let domain = "(define (domain spread)
          (:requirements :adl)
          (:predicates (at ?x ?l) (link ?k ?l))
          (:action step :parameters (?x ?k ?l)
            :precondition (and (at ?x ?k) (link ?k ?l))
            :effect (and (not (at ?x ?k)) (at ?x ?l)))
          (:action spread :parameters (?x ?k)
            :precondition (at ?x ?k)
            :effect (and (not (at ?x ?k)) (forall (?l) (when (link ?k ?l) (at ?x ?l))))))";
        let problem = "(define (problem p) (:domain spread) (:objects t u v)
          (:init (at t u) (link u v)) (:goal (at t v)))";
        assert!(analyse(domain, problem).invariants.is_empty());
        // The same domain with `spread` adding a single atom is fine.
        let single = domain.replace("(forall (?l) (when (link ?k ?l) (at ?x ?l)))", "(at ?x ?k)");
        assert_eq!(
            analyse(&single, problem).invariants,
            strings(&["{at(X,?)}"])
        );
    }

    #[test]
    fn a_delete_that_is_added_back_balances_nothing() {
        // `f` deletes and re-adds `(a ?x)`: adds win, so `(a x)` stays
        // true next to the new `(b x)`, and {a(X) b(X)} is no invariant
        // (the translator agrees: both facts stay binary variables). What
        // remains is about `a` alone, which `f` never changes: its only
        // add is of an atom already true.
        let domain = "(define (domain t) (:requirements :strips)
          (:predicates (a ?x) (b ?x))
          (:action f :parameters (?x) :precondition (a ?x)
            :effect (and (not (a ?x)) (a ?x) (b ?x))))";
        let problem = "(define (problem p) (:domain t) (:objects o) (:init (a o)) (:goal (b o)))";
        assert_eq!(
            analyse(domain, problem).invariants,
            strings(&["{a(?)}", "{a(X)}"])
        );
        // Without the re-add, `(a x)` really goes and `(b x)` takes its
        // place; `a` is never added, so `a` alone is trivially invariant.
        let moved = domain.replace("(not (a ?x)) (a ?x) (b ?x)", "(not (a ?x)) (b ?x)");
        let f = analyse(&moved, problem);
        assert_eq!(
            f.invariants,
            strings(&["{a(?) b(?)}", "{a(?)}", "{a(X) b(X)}", "{a(X)}"])
        );
        // {a(o), b(o)} twice, from {a(?) b(?)} and {a(X) b(X)}: the
        // translator also makes two variables of it.
        assert_eq!(f.num_groups, 2);
        assert_eq!(f.groups.len(), 1);
    }

    #[test]
    fn groups_need_exactly_one_true_initial_atom_and_two_members() {
        let inv = Invariant::canonical(vec![Part {
            pred: 0,
            order: vec![0],
            counted: Some(1),
        }]);
        let o = |i| ObjId(i);
        let atom = |x, y| (0u32, vec![o(x), o(y)]);
        // Instance 1 has one true atom and two reachable ones; 2 has two
        // true atoms; 3 has none; 4 has a single reachable atom.
        let init = [atom(1, 5), atom(2, 5), atom(2, 6), atom(4, 5)];
        let reachable = [
            atom(1, 5),
            atom(1, 6),
            atom(2, 5),
            atom(2, 6),
            atom(3, 5),
            atom(3, 6),
            atom(4, 5),
        ];
        let mut gs = groups(&[inv], &init, &reachable);
        gs.iter_mut().for_each(|g| g.sort());
        assert_eq!(gs, [vec![atom(1, 5), atom(1, 6)]]);
    }

    #[test]
    fn canonical_form_ignores_the_order_of_parts_and_parameters() {
        // {p(X,Y) q(Y,X)} written from either side.
        let a = Invariant::canonical(vec![
            Part {
                pred: 0,
                order: vec![0, 1],
                counted: None,
            },
            Part {
                pred: 1,
                order: vec![1, 0],
                counted: Some(2),
            },
        ]);
        let b = Invariant::canonical(vec![
            Part {
                pred: 1,
                order: vec![0, 1],
                counted: Some(2),
            },
            Part {
                pred: 0,
                order: vec![1, 0],
                counted: None,
            },
        ]);
        assert_eq!(a, b);
        assert_eq!(a.parts[1].order, vec![1, 0]);
    }

    #[test]
    fn negative_conditions_are_relaxed_like_the_translators() {
        let f = analyse(
            "(define (domain d)
              (:requirements :strips :negative-preconditions)
              (:predicates (at ?x ?l) (fragile ?l))
              (:action go :parameters (?x ?k ?l)
                :precondition (and (at ?x ?k) (not (fragile ?l)))
                :effect (and (not (at ?x ?k)) (at ?x ?l))))",
            "(define (problem p) (:domain d) (:objects t u v)
              (:init (at t u) (fragile v)) (:goal (at t u)))",
        );
        // `(at t v)` is unreachable, but the translator's relaxed
        // exploration (ignoring the static negative condition) reaches
        // it, and its group has it.
        let group: BTreeSet<String> = ["at(t, t)", "at(t, u)", "at(t, v)"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        assert_eq!(f.groups, [group].into_iter().collect());
    }

    /// The groups of Fast Downward's translator for one task: with
    /// `--full-encoding` every group becomes a variable of its own, and
    /// with `--keep-unreachable-facts` and `--keep-unimportant-variables`
    /// nothing is removed from it afterwards. Variables with a
    /// `NegatedAtom` value are single facts that no group covers.
    fn fd_groups(
        fd: &crate::fast_downward::Installation,
        domain: &Path,
        problem: &Path,
    ) -> Vec<BTreeSet<String>> {
        let dir = tempfile::tempdir().expect("temporary directory");
        let status = fd
            .command()
            .current_dir(dir.path())
            .arg("--translate")
            .arg(domain)
            .arg(problem)
            .args([
                "--translate-options",
                "--full-encoding",
                "--keep-unimportant-variables",
                "--keep-unreachable-facts",
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .expect("the translator runs");
        assert!(status.success(), "the translator failed on {problem:?}");
        let sas = std::fs::read_to_string(dir.path().join("output.sas")).expect("output.sas");
        let mut out = Vec::new();
        let mut lines = sas.lines();
        while let Some(line) = lines.next() {
            if line != "begin_variable" {
                continue;
            }
            let _name = lines.next();
            let layer = lines.next();
            let n: usize = lines
                .next()
                .and_then(|l| l.parse().ok())
                .expect("a value count");
            let values: Vec<&str> = (0..n).filter_map(|_| lines.next()).collect();
            // Derived variables (layer >= 0) come from axioms, not groups.
            if layer != Some("-1") || values.iter().any(|v| v.starts_with("NegatedAtom")) {
                continue;
            }
            out.push(
                values
                    .iter()
                    .filter_map(|v| v.strip_prefix("Atom "))
                    .map(|v| v.to_lowercase())
                    .collect(),
            );
        }
        out
    }

    /// What the Fast Downward variable order relies on: on the STRIPS
    /// targets (and one task of each ADL domain), the groups (with their
    /// multiplicity) equal the translator's.
    #[test]
    fn groups_equal_the_translators_on_the_ipc_targets() {
        let test = "groups_equal_the_translators_on_the_ipc_targets";
        let Some(ipc) = skip::ipc_dir(test) else {
            return;
        };
        let Some(fd) = skip::fast_downward(test) else {
            return;
        };
        let fd = fd.installation();
        let targets: [(&str, &[u32]); 11] = [
            ("blocksworld", &[5, 10, 15]),
            ("gripper", &[1, 2, 3]),
            ("logistics", &[1, 5, 10]),
            ("depots", &[1, 2, 3]),
            ("driverlog", &[1, 3]),
            ("mystery", &[1, 3, 11]),
            // ADL: few groups, but conditional and quantified effects.
            ("assembly-adl", &[1]),
            ("elevator-adl-full", &[1]),
            ("elevator-adl-simple", &[1]),
            ("movie-adl", &[1]),
            ("schedule-adl", &[1]),
        ];
        let mut report = Vec::new();
        let mut mismatches = 0;
        for (name, instances) in targets {
            let dir = Path::new(&ipc).join(name);
            let domain_path = dir.join("domain.pddl");
            let domain = std::fs::read_to_string(&domain_path).expect("domain file");
            for i in instances {
                let problem_path = dir.join("instances").join(format!("instance-{i}.pddl"));
                let problem = std::fs::read_to_string(&problem_path).expect("problem file");
                let ours = analyse(&domain, &problem);
                let listed = fd_groups(fd, &domain_path, &problem_path);
                let count = listed.len();
                let theirs: BTreeSet<BTreeSet<String>> = listed.into_iter().collect();
                if ours.groups == theirs && ours.num_groups == count {
                    report.push(format!("{name} {i}: {count} groups equal"));
                } else {
                    mismatches += 1;
                    let only_ours: Vec<_> = ours.groups.difference(&theirs).collect();
                    let only_theirs: Vec<_> = theirs.difference(&ours.groups).collect();
                    report.push(format!(
                        "{name} {i}: MISMATCH ({} groups, fd {count}), invariants {:?}\n  only ours: {only_ours:?}\n  only fd: {only_theirs:?}",
                        ours.num_groups, ours.invariants
                    ));
                }
            }
        }
        eprintln!("{}", report.join("\n"));
        assert_eq!(mismatches, 0, "{}", report.join("\n"));
    }
}
