//! Lifted relaxed reachability: a small Datalog engine.
//!
//! The grounder encodes the relaxed task (negative fluent conditions and
//! delete effects ignored) as Horn rules over relations of objects: one
//! relation per domain predicate, per type (static unary facts), and per
//! action (the bindings under which the action is relaxed-applicable). The
//! least model of the rules over the initial facts is an over-approximation
//! of every atom that can ever become true and of every action binding that
//! can ever be applicable; only those are instantiated.
//!
//! Evaluation is semi-naive. Round 0 joins every rule once over the initial
//! facts. After that, one tuple at a time: every newly derived tuple is put
//! on a queue, and when it is popped it is joined, in each rule where its
//! predicate occurs, with the tuples known so far, never with the whole
//! cross product again. A combination of tuples that contains a derived one
//! is found when the last of its derived tuples is popped, because the
//! others were inserted (and so are visible) before; static relations never
//! trigger anything after round 0. Each (rule, trigger position) pair has a
//! join order fixed when
//! the program is compiled: greedily the body atom with the smallest
//! estimated number of matches given the variables bound so far (static
//! relation sizes are known; fluent ones are estimated), so that joins
//! always go through the per-argument index of a bound variable when one
//! exists. Equalities, inequalities and negated static atoms are filters,
//! checked as soon as their variables are bound.
//!
//! Invariants: a relation never holds the same tuple twice; tuple ids are
//! insertion order; `index[pos][obj]` lists, in increasing order, the ids
//! of the tuples with `obj` at `pos`.

use std::sync::atomic::{AtomicBool, Ordering};

use rustc_hash::FxHashMap;

use super::normalize::Arg;
use super::universe::ObjId;
use super::GroundError;

/// An atom of a rule.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct RAtom {
    pub pred: u32,
    pub args: Vec<Arg>,
}

/// A test on a partial binding.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Filter {
    Eq(Arg, Arg),
    Neq(Arg, Arg),
    /// The atom is not in its relation; only used on static relations,
    /// which are complete before evaluation starts.
    Absent(RAtom),
}

impl Filter {
    fn vars(&self) -> Vec<u32> {
        let args: Vec<Arg> = match self {
            Filter::Eq(a, b) | Filter::Neq(a, b) => vec![*a, *b],
            Filter::Absent(atom) => atom.args.clone(),
        };
        args.into_iter()
            .filter_map(|a| match a {
                Arg::Var(v) => Some(v),
                Arg::Obj(_) => None,
            })
            .collect()
    }
}

/// `head :- body, filters`. Every variable of the head and of the filters
/// must occur in the body.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Rule {
    pub head: RAtom,
    pub body: Vec<RAtom>,
    pub filters: Vec<Filter>,
    pub num_vars: u32,
}

/// A hash map from short tuples of numbers to ids.
///
/// Tuples of at most 8 numbers below 65535 (every tuple of the IPC tasks)
/// are packed into one `u128` key, 16 bits per number plus one so that
/// lengths cannot collide; only longer tuples pay for a boxed slice.
#[derive(Default)]
pub(crate) struct TupleMap {
    small: FxHashMap<u128, u32>,
    big: FxHashMap<Box<[u32]>, u32>,
}

impl TupleMap {
    fn pack(t: impl ExactSizeIterator<Item = u32>) -> Option<u128> {
        if t.len() > 8 {
            return None;
        }
        let mut key: u128 = 0;
        for (i, x) in t.enumerate() {
            if x >= 0xffff {
                return None;
            }
            key |= ((x + 1) as u128) << (16 * i);
        }
        Some(key)
    }

    pub(crate) fn get<I>(&self, t: I) -> Option<u32>
    where
        I: ExactSizeIterator<Item = u32> + Clone,
    {
        match Self::pack(t.clone()) {
            Some(k) => self.small.get(&k).copied(),
            None => self.big.get(t.collect::<Vec<u32>>().as_slice()).copied(),
        }
    }

    /// Inserts `t` with id `id` unless present; returns the id it has.
    pub(crate) fn get_or_insert<I>(&mut self, t: I, id: u32) -> u32
    where
        I: ExactSizeIterator<Item = u32> + Clone,
    {
        match Self::pack(t.clone()) {
            Some(k) => *self.small.entry(k).or_insert(id),
            None => *self.big.entry(t.collect::<Box<[u32]>>()).or_insert(id),
        }
    }
}

fn as_u32s(t: &[ObjId]) -> impl ExactSizeIterator<Item = u32> + Clone + '_ {
    t.iter().map(|o| o.0)
}

/// The tuples of one predicate.
pub(crate) struct Relation {
    arity: usize,
    len: usize,
    data: Vec<ObjId>,
    lookup: TupleMap,
    /// `index[pos][obj]`: the tuples with `obj` at position `pos`.
    index: Vec<Vec<Vec<u32>>>,
}

impl Relation {
    fn new(arity: usize, num_objects: usize) -> Relation {
        Relation {
            arity,
            len: 0,
            data: Vec::new(),
            lookup: TupleMap::default(),
            index: vec![vec![Vec::new(); num_objects]; arity],
        }
    }

    pub(crate) fn len(&self) -> usize {
        self.len
    }

    pub(crate) fn tuple(&self, i: u32) -> &[ObjId] {
        let s = i as usize * self.arity;
        &self.data[s..s + self.arity]
    }

    pub(crate) fn contains(&self, t: &[ObjId]) -> bool {
        self.lookup.get(as_u32s(t)).is_some()
    }

    fn contains_values<I>(&self, t: I) -> bool
    where
        I: ExactSizeIterator<Item = u32> + Clone,
    {
        self.lookup.get(t).is_some()
    }

    /// Inserts `t`; returns its id if it is new.
    fn insert(&mut self, t: &[ObjId]) -> Option<u32> {
        let id = self.len as u32;
        if self.lookup.get_or_insert(as_u32s(t), id) != id {
            return None;
        }
        self.len += 1;
        self.data.extend_from_slice(t);
        for (pos, o) in t.iter().enumerate() {
            self.index[pos][o.0 as usize].push(id);
        }
        Some(id)
    }

    pub(crate) fn iter(&self) -> impl Iterator<Item = &[ObjId]> + '_ {
        (0..self.len as u32).map(move |i| self.tuple(i))
    }
}

/// The least model: one relation per predicate of the program.
pub(crate) struct Model {
    pub relations: Vec<Relation>,
}

/// Caps on the model, so that a huge task fails cleanly.
pub(crate) struct EvalLimits<'a> {
    /// Predicates `>= first_action_pred` are action bindings and count
    /// against `max_actions`; the others against `max_atoms`.
    pub first_action_pred: u32,
    pub max_atoms: usize,
    pub max_actions: usize,
    pub cancel: Option<&'a AtomicBool>,
}

struct Step {
    atom: usize,
    /// Filters that become checkable once this atom is matched.
    filters: Vec<usize>,
}

struct JoinPlan {
    rule: usize,
    /// The body atom matched against the new tuple; `None` for round 0.
    trigger: Option<usize>,
    /// Filters checkable right after matching the trigger atom.
    filters: Vec<usize>,
    steps: Vec<Step>,
}

const UNBOUND: u32 = u32::MAX;

/// Computes the least model of `rules` over `facts`.
///
/// `arities[p]` is the arity of predicate `p`; objects are `0..num_objects`.
/// Errors: a cap of `limits` is exceeded, `limits.cancel` was set, or a
/// rule is malformed (an internal error).
pub(crate) fn evaluate(
    arities: &[usize],
    rules: &[Rule],
    facts: &[(u32, Vec<ObjId>)],
    num_objects: usize,
    limits: &EvalLimits<'_>,
) -> Result<Model, GroundError> {
    let mut model = Model {
        relations: arities
            .iter()
            .map(|&a| Relation::new(a, num_objects))
            .collect(),
    };
    for (p, t) in facts {
        model.relations[*p as usize].insert(t);
    }
    for rule in rules {
        check_rule(rule, arities)?;
    }
    let (sizes, triggers) = join_plans(arities, rules, &model, num_objects);
    let mut engine = Engine {
        rules,
        out: Vec::new(),
        binding: Vec::new(),
        out_limit: limits
            .max_atoms
            .saturating_add(limits.max_actions)
            .saturating_mul(4),
        cancel: limits.cancel,
        steps: 0,
        stopped: false,
    };
    let mut queue: Vec<(u32, u32)> = Vec::new();
    let mut counts = [0usize; 2];
    // Round 0 joins every rule once over the initial facts. Every later
    // combination contains a derived tuple, and is found when the last of
    // its derived tuples is popped from the queue.
    for (ri, rule) in rules.iter().enumerate() {
        let plan = compile(ri, rule, None, &sizes, num_objects);
        engine.binding.clear();
        engine.binding.resize(rule.num_vars as usize, UNBOUND);
        if engine.filters_pass(&model, ri, &plan.filters) {
            engine.join(&model, &plan, 0);
        }
        insert_derived(
            &mut engine,
            &mut model,
            arities,
            &mut queue,
            &mut counts,
            limits,
        )?;
        check_cancel(limits)?;
    }
    let mut head = 0;
    while head < queue.len() {
        if head % 1024 == 0 {
            check_cancel(limits)?;
        }
        let (pred, id) = queue[head];
        head += 1;
        for plan in &triggers[pred as usize] {
            engine.trigger(&model, plan, id);
        }
        insert_derived(
            &mut engine,
            &mut model,
            arities,
            &mut queue,
            &mut counts,
            limits,
        )?;
    }
    Ok(model)
}

/// The estimated size of every relation, which orders joins, and for
/// each derived predicate the joins that a new tuple of it triggers.
/// Only derived predicates can have new tuples after round 0, so only
/// they trigger joins.
fn join_plans(
    arities: &[usize],
    rules: &[Rule],
    model: &Model,
    num_objects: usize,
) -> (Vec<f64>, Vec<Vec<JoinPlan>>) {
    let derived: Vec<bool> = {
        let mut d = vec![false; arities.len()];
        for r in rules {
            d[r.head.pred as usize] = true;
        }
        d
    };
    let sizes: Vec<f64> = (0..arities.len())
        .map(|p| {
            if derived[p] {
                (num_objects.max(2) as f64).powi(arities[p] as i32)
            } else {
                model.relations[p].len() as f64
            }
        })
        .collect();
    let mut triggers: Vec<Vec<JoinPlan>> = (0..arities.len()).map(|_| Vec::new()).collect();
    for (ri, rule) in rules.iter().enumerate() {
        for k in 0..rule.body.len() {
            if derived[rule.body[k].pred as usize] {
                let plan = compile(ri, rule, Some(k), &sizes, num_objects);
                triggers[rule.body[k].pred as usize].push(plan);
            }
        }
    }
    (sizes, triggers)
}

fn check_cancel(limits: &EvalLimits<'_>) -> Result<(), GroundError> {
    if limits.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
        return Err(GroundError::Cancelled);
    }
    Ok(())
}

/// Every variable of a rule's head and filters must occur in its body, and
/// atoms must have their predicate's arity: otherwise a join could emit an
/// unbound value.
fn check_rule(rule: &Rule, arities: &[usize]) -> Result<(), GroundError> {
    let mut bound = vec![false; rule.num_vars as usize];
    for a in rule.body.iter().chain(std::iter::once(&rule.head)) {
        if a.pred as usize >= arities.len() || arities[a.pred as usize] != a.args.len() {
            return Err(GroundError::Invalid(
                "internal error: malformed reachability rule".into(),
            ));
        }
    }
    for a in &rule.body {
        for arg in &a.args {
            if let Arg::Var(v) = arg {
                if *v >= rule.num_vars {
                    return Err(GroundError::Invalid(
                        "internal error: malformed reachability rule".into(),
                    ));
                }
                bound[*v as usize] = true;
            }
        }
    }
    let head_vars = rule.head.args.iter().filter_map(|a| match a {
        Arg::Var(v) => Some(*v),
        Arg::Obj(_) => None,
    });
    let filter_vars = rule.filters.iter().flat_map(|f| f.vars());
    if head_vars
        .chain(filter_vars)
        .any(|v| v >= rule.num_vars || !bound[v as usize])
    {
        return Err(GroundError::Invalid(
            "internal error: reachability rule with an unbound variable".into(),
        ));
    }
    Ok(())
}

/// Moves the tuples the last joins derived into the model and queues the
/// new ones.
fn insert_derived(
    engine: &mut Engine<'_>,
    model: &mut Model,
    arities: &[usize],
    queue: &mut Vec<(u32, u32)>,
    counts: &mut [usize; 2],
    limits: &EvalLimits<'_>,
) -> Result<(), GroundError> {
    if engine.stopped {
        check_cancel(limits)?;
        return Err(GroundError::TooLarge {
            what: "reachable atoms and action bindings",
            limit: limits.max_atoms.saturating_add(limits.max_actions),
        });
    }
    let mut t: Vec<ObjId> = Vec::new();
    let mut i = 0;
    while i < engine.out.len() {
        let pred = engine.out[i];
        let arity = arities[pred as usize];
        t.clear();
        t.extend(engine.out[i + 1..i + 1 + arity].iter().map(|&o| ObjId(o)));
        i += 1 + arity;
        if let Some(id) = model.relations[pred as usize].insert(&t) {
            queue.push((pred, id));
            let kind = (pred >= limits.first_action_pred) as usize;
            counts[kind] += 1;
            if counts[0] > limits.max_atoms {
                return Err(GroundError::TooLarge {
                    what: "reachable atoms",
                    limit: limits.max_atoms,
                });
            }
            if counts[1] > limits.max_actions {
                return Err(GroundError::TooLarge {
                    what: "reachable action bindings",
                    limit: limits.max_actions,
                });
            }
        }
    }
    engine.out.clear();
    Ok(())
}

/// Chooses the join order of `rule` when triggered at body position `k`
/// (or, with `None`, for the initial full join).
fn compile(
    ri: usize,
    rule: &Rule,
    k: Option<usize>,
    sizes: &[f64],
    num_objects: usize,
) -> JoinPlan {
    let mut bound = vec![false; rule.num_vars as usize];
    let bind_atom = |bound: &mut Vec<bool>, a: &RAtom| {
        for arg in &a.args {
            if let Arg::Var(v) = arg {
                bound[*v as usize] = true;
            }
        }
    };
    if let Some(k) = k {
        bind_atom(&mut bound, &rule.body[k]);
    }
    let mut scheduled = vec![false; rule.filters.len()];
    let take_filters = |bound: &[bool], scheduled: &mut Vec<bool>| -> Vec<usize> {
        let mut out = Vec::new();
        for (fi, f) in rule.filters.iter().enumerate() {
            if !scheduled[fi] && f.vars().iter().all(|&v| bound[v as usize]) {
                scheduled[fi] = true;
                out.push(fi);
            }
        }
        out
    };
    let filters = take_filters(&bound, &mut scheduled);
    let mut remaining: Vec<usize> = (0..rule.body.len()).filter(|&i| Some(i) != k).collect();
    let mut steps = Vec::new();
    let n = num_objects.max(2) as f64;
    while !remaining.is_empty() {
        let estimate = |i: usize| -> f64 {
            let a = &rule.body[i];
            let mut nb = 0;
            let mut free = 0;
            for arg in &a.args {
                match arg {
                    Arg::Obj(_) => nb += 1,
                    Arg::Var(v) if bound[*v as usize] => nb += 1,
                    Arg::Var(_) => free += 1,
                }
            }
            if free == 0 {
                0.0
            } else {
                sizes[a.pred as usize] / n.powi(nb)
            }
        };
        let (best_pos, _) = remaining
            .iter()
            .enumerate()
            .map(|(pos, &i)| (pos, estimate(i)))
            .fold(
                (0, f64::INFINITY),
                |acc, x| if x.1 < acc.1 { x } else { acc },
            );
        let atom = remaining.remove(best_pos);
        bind_atom(&mut bound, &rule.body[atom]);
        let filters = take_filters(&bound, &mut scheduled);
        steps.push(Step { atom, filters });
    }
    JoinPlan {
        rule: ri,
        trigger: k,
        filters,
        steps,
    }
}

struct Engine<'r> {
    rules: &'r [Rule],
    /// Derived head tuples, flattened as `pred, args...`.
    out: Vec<u32>,
    binding: Vec<u32>,
    /// A single join may derive at most this many numbers into `out`
    /// before evaluation stops: a join can explode before any cap on the
    /// model is checked.
    out_limit: usize,
    cancel: Option<&'r AtomicBool>,
    /// Join steps so far, to check `cancel` now and then.
    steps: u64,
    /// Set when a join stopped early (cancelled or `out_limit` reached).
    stopped: bool,
}

impl Engine<'_> {
    fn value(&self, a: Arg) -> u32 {
        match a {
            Arg::Var(v) => self.binding[v as usize],
            Arg::Obj(o) => o.0,
        }
    }

    fn filters_pass(&self, model: &Model, ri: usize, filters: &[usize]) -> bool {
        let rule = &self.rules[ri];
        filters.iter().all(|&fi| match &rule.filters[fi] {
            Filter::Eq(a, b) => self.value(*a) == self.value(*b),
            Filter::Neq(a, b) => self.value(*a) != self.value(*b),
            Filter::Absent(atom) => !model.relations[atom.pred as usize]
                .contains_values(atom.args.iter().map(|a| self.value(*a))),
        })
    }

    fn emit(&mut self, ri: usize) {
        if self.out.len() > self.out_limit {
            self.stopped = true;
            return;
        }
        let head = &self.rules[ri].head;
        self.out.push(head.pred);
        for a in &head.args {
            let v = self.value(*a);
            debug_assert!(v != UNBOUND, "head variable not bound by the body");
            self.out.push(v);
        }
    }

    fn trigger(&mut self, model: &Model, plan: &JoinPlan, id: u32) {
        let rule = &self.rules[plan.rule];
        self.binding.clear();
        self.binding.resize(rule.num_vars as usize, UNBOUND);
        let Some(k) = plan.trigger else {
            return;
        };
        let tuple = model.relations[rule.body[k].pred as usize].tuple(id);
        if !self.unify(&rule.body[k].args, tuple, &mut Vec::new()) {
            return;
        }
        if !self.filters_pass(model, plan.rule, &plan.filters) {
            return;
        }
        self.join(model, plan, 0);
    }

    /// Binds the unbound variables of `args` to `tuple`; false on a clash.
    /// The newly bound variables are pushed to `newly`.
    fn unify(&mut self, args: &[Arg], tuple: &[ObjId], newly: &mut Vec<u32>) -> bool {
        for (a, o) in args.iter().zip(tuple) {
            match *a {
                Arg::Obj(c) => {
                    if c != *o {
                        return false;
                    }
                }
                Arg::Var(v) => {
                    let slot = &mut self.binding[v as usize];
                    if *slot == UNBOUND {
                        *slot = o.0;
                        newly.push(v);
                    } else if *slot != o.0 {
                        return false;
                    }
                }
            }
        }
        true
    }

    fn join(&mut self, model: &Model, plan: &JoinPlan, step: usize) {
        if self.stopped {
            return;
        }
        self.steps += 1;
        if self.steps & 0xffff == 0 && self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            self.stopped = true;
            return;
        }
        if step == plan.steps.len() {
            self.emit(plan.rule);
            return;
        }
        let rules = self.rules;
        let rule = &rules[plan.rule];
        let s = &plan.steps[step];
        let atom = &rule.body[s.atom];
        let rel = &model.relations[atom.pred as usize];
        // The bound position with the fewest candidate tuples.
        let mut best: Option<&[u32]> = None;
        let mut all_bound = true;
        for (pos, a) in atom.args.iter().enumerate() {
            let v = self.value(*a);
            if v == UNBOUND {
                all_bound = false;
                continue;
            }
            let list = &rel.index[pos][v as usize];
            if best.is_none_or(|b| list.len() < b.len()) {
                best = Some(list);
            }
        }
        let mut newly = Vec::new();
        if all_bound {
            if rel.contains_values(atom.args.iter().map(|a| self.value(*a)))
                && self.filters_pass(model, plan.rule, &s.filters)
            {
                self.join(model, plan, step + 1);
            }
            return;
        }
        let mut visit = |this: &mut Self, id: u32| {
            newly.clear();
            if this.unify(&atom.args, rel.tuple(id), &mut newly)
                && this.filters_pass(model, plan.rule, &s.filters)
            {
                this.join(model, plan, step + 1);
            }
            for &v in &newly {
                this.binding[v as usize] = UNBOUND;
            }
        };
        match best {
            Some(list) => {
                for &id in list {
                    visit(self, id);
                }
            }
            None => {
                for id in 0..rel.len() as u32 {
                    visit(self, id);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(i: u32) -> Arg {
        Arg::Var(i)
    }

    fn o(i: u32) -> ObjId {
        ObjId(i)
    }

    fn no_limits() -> EvalLimits<'static> {
        EvalLimits {
            first_action_pred: u32::MAX,
            max_atoms: usize::MAX,
            max_actions: usize::MAX,
            cancel: None,
        }
    }

    #[test]
    fn transitive_closure_of_a_chain() {
        // edge(0,1), edge(1,2), edge(2,3); path(x,y) :- edge(x,y);
        // path(x,z) :- path(x,y), edge(y,z).
        let rules = vec![
            Rule {
                head: RAtom {
                    pred: 1,
                    args: vec![v(0), v(1)],
                },
                body: vec![RAtom {
                    pred: 0,
                    args: vec![v(0), v(1)],
                }],
                filters: vec![],
                num_vars: 2,
            },
            Rule {
                head: RAtom {
                    pred: 1,
                    args: vec![v(0), v(2)],
                },
                body: vec![
                    RAtom {
                        pred: 1,
                        args: vec![v(0), v(1)],
                    },
                    RAtom {
                        pred: 0,
                        args: vec![v(1), v(2)],
                    },
                ],
                filters: vec![],
                num_vars: 3,
            },
        ];
        let facts = vec![
            (0, vec![o(0), o(1)]),
            (0, vec![o(1), o(2)]),
            (0, vec![o(2), o(3)]),
        ];
        let m = evaluate(&[2, 2], &rules, &facts, 4, &no_limits()).unwrap();
        let mut paths: Vec<Vec<u32>> = m.relations[1]
            .iter()
            .map(|t| t.iter().map(|o| o.0).collect())
            .collect();
        paths.sort();
        assert_eq!(paths, [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]);
    }

    #[test]
    fn filters_and_constants_restrict_bindings() {
        // q(x, y) :- p(x), p(y), x != y, not s(x), where s is static {1}.
        // r() :- q(2, x).
        let rules = vec![
            Rule {
                head: RAtom {
                    pred: 1,
                    args: vec![v(0), v(1)],
                },
                body: vec![
                    RAtom {
                        pred: 0,
                        args: vec![v(0)],
                    },
                    RAtom {
                        pred: 0,
                        args: vec![v(1)],
                    },
                ],
                filters: vec![
                    Filter::Neq(v(0), v(1)),
                    Filter::Absent(RAtom {
                        pred: 2,
                        args: vec![v(0)],
                    }),
                ],
                num_vars: 2,
            },
            Rule {
                head: RAtom {
                    pred: 3,
                    args: vec![],
                },
                body: vec![RAtom {
                    pred: 1,
                    args: vec![Arg::Obj(o(2)), v(0)],
                }],
                filters: vec![],
                num_vars: 1,
            },
        ];
        let facts = vec![
            (0, vec![o(0)]),
            (0, vec![o(1)]),
            (0, vec![o(2)]),
            (2, vec![o(1)]),
        ];
        let m = evaluate(&[1, 2, 1, 0], &rules, &facts, 3, &no_limits()).unwrap();
        let mut q: Vec<Vec<u32>> = m.relations[1]
            .iter()
            .map(|t| t.iter().map(|o| o.0).collect())
            .collect();
        q.sort();
        assert_eq!(q, [[0, 1], [0, 2], [2, 0], [2, 1]]);
        assert_eq!(m.relations[3].len(), 1);
    }

    #[test]
    fn an_exploding_join_stops_before_filling_memory() {
        // big(a, b, c, d) :- p(a), p(b), p(c), p(d) over 100 objects is one
        // round-0 join of 10^8 tuples.
        let p = |i| RAtom {
            pred: 0,
            args: vec![v(i)],
        };
        let rules = vec![Rule {
            head: RAtom {
                pred: 1,
                args: vec![v(0), v(1), v(2), v(3)],
            },
            body: vec![p(0), p(1), p(2), p(3)],
            filters: vec![],
            num_vars: 4,
        }];
        let facts: Vec<_> = (0..100).map(|i| (0, vec![o(i)])).collect();
        let limits = EvalLimits {
            max_atoms: 1000,
            max_actions: 1000,
            ..no_limits()
        };
        let err = evaluate(&[1, 4], &rules, &facts, 100, &limits)
            .err()
            .unwrap();
        assert!(matches!(err, GroundError::TooLarge { .. }), "{err}");
    }

    #[test]
    fn atom_cap_stops_evaluation() {
        let rules = vec![Rule {
            head: RAtom {
                pred: 1,
                args: vec![v(0), v(1)],
            },
            body: vec![
                RAtom {
                    pred: 0,
                    args: vec![v(0)],
                },
                RAtom {
                    pred: 0,
                    args: vec![v(1)],
                },
            ],
            filters: vec![],
            num_vars: 2,
        }];
        let facts: Vec<_> = (0..10).map(|i| (0, vec![o(i)])).collect();
        let limits = EvalLimits {
            max_atoms: 50,
            ..no_limits()
        };
        let err = evaluate(&[1, 2], &rules, &facts, 10, &limits)
            .err()
            .unwrap();
        assert!(matches!(err, GroundError::TooLarge { .. }));
    }
}
