//! The finite-domain (SAS+) view of a STRIPS [`Task`] that the landmark
//! factories work on, as Fast Downward's translator would present it.
//!
//! Variables are the task's [`Task::fact_var`] groups (a fact without a
//! variable, or every fact of a hand-built task, is a binary variable of
//! its own). A variable's values are its facts, in fact-id order, plus a
//! last "none" value when the variable can hold none of them: always for a
//! one-fact variable (Fast Downward's `NegatedAtom`), and for larger ones
//! when the initial state holds none of them or some effect deletes one
//! without adding another (`<none of those>`). Every value is a *prop*,
//! numbered densely, variable by variable.
//!
//! An operator's effect on a variable is the fact it adds, or the none
//! value when it only deletes (adds win over deletes, as in the task's
//! semantics); a conditional effect gives effects with its condition.
//!
//! Mutexes: two props of one variable, or two facts of one of the task's
//! mutex groups ([`Task::mutex_groups`]).

use rustc_hash::FxHashSet;

use crate::state::StateRef;
use crate::task::{FactId, OpId, Task};

/// A value of a finite-domain variable (see the module documentation).
pub type Prop = u32;

/// One effect: `prop` becomes true if every prop of `cond` holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Effect {
    pub(crate) prop: Prop,
    pub(crate) cond: Vec<Prop>,
}

/// An operator over props.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct FdrOp {
    pub(crate) pre: Vec<Prop>,
    pub(crate) effects: Vec<Effect>,
}

/// See the module documentation.
#[derive(Clone, Debug)]
pub struct Fdr {
    /// Per variable: its first prop; `var_start[v + 1]` ends it.
    pub(crate) var_start: Vec<Prop>,
    /// Per prop: its variable.
    pub(crate) prop_var: Vec<u32>,
    /// Per prop: its fact, `None` for a none value.
    pub prop_fact: Vec<Option<FactId>>,
    /// Per fact: its prop.
    pub(crate) fact_prop: Vec<Prop>,
    /// Per variable: the prop true initially.
    pub(crate) init: Vec<Prop>,
    /// Per operator of the task: its preconditions and effects as props.
    pub(crate) ops: Vec<FdrOp>,
    /// Per prop: the operators with an effect on it (conditional ones
    /// included), in operator order.
    pub(crate) achievers: Vec<Vec<OpId>>,
    /// Per prop: its disjunction class (the predicate of its fact, or of
    /// the fact a one-fact variable's none value negates), -1 for a none
    /// value of a larger variable.
    pub(crate) class: Vec<i32>,
    /// Fact pairs `(a, b)`, `a < b`, in a common mutex group.
    mutex: FxHashSet<(u32, u32)>,
}

impl Fdr {
    /// The finite-domain view of `task`.
    pub(crate) fn new(task: &Task) -> Fdr {
        let vars = Variables::of(task);
        let props = Props::number(task, &vars);
        let none_of = |v: usize| -> Prop { props.var_start[v + 1] - 1 };
        let init: Vec<Prop> = vars
            .facts
            .iter()
            .enumerate()
            .map(
                |(v, fs)| match fs.iter().find(|f| vars.in_init[f.index()]) {
                    Some(f) => props.fact_prop[f.index()],
                    None => none_of(v),
                },
            )
            .collect();
        let (ops, achievers) = translate_operators(task, &vars, &props);
        Fdr {
            var_start: props.var_start,
            prop_var: props.prop_var,
            prop_fact: props.prop_fact,
            fact_prop: props.fact_prop,
            init,
            ops,
            achievers,
            class: props.class,
            mutex: mutex_pairs(task),
        }
    }

    /// The number of props, over all variables.
    pub(crate) fn num_props(&self) -> usize {
        self.prop_var.len()
    }

    /// The props of variable `v`.
    pub(crate) fn props_of(&self, v: u32) -> std::ops::Range<Prop> {
        self.var_start[v as usize]..self.var_start[v as usize + 1]
    }

    /// The variable of prop `p`.
    pub fn var(&self, p: Prop) -> u32 {
        self.prop_var[p as usize]
    }

    /// The number of values of variable `v`.
    pub(crate) fn domain_size(&self, v: u32) -> usize {
        self.props_of(v).len()
    }

    /// Whether `p` holds in the initial state.
    pub(crate) fn is_init(&self, p: Prop) -> bool {
        self.init[self.var(p) as usize] == p
    }

    /// Whether `p` holds in `state`: its fact is true, or, for a none
    /// value, no fact of its variable is.
    pub(crate) fn holds(&self, p: Prop, state: StateRef<'_>) -> bool {
        match self.prop_fact[p as usize] {
            Some(f) => state.contains(f),
            None => self
                .props_of(self.var(p))
                .filter_map(|q| self.prop_fact[q as usize])
                .all(|f| !state.contains(f)),
        }
    }

    /// Whether `a` and `b` can never hold together (different values of
    /// one variable, or facts of one mutex group).
    pub(crate) fn is_mutex(&self, a: Prop, b: Prop) -> bool {
        if a == b {
            return false;
        }
        if self.var(a) == self.var(b) {
            return true;
        }
        match (self.prop_fact[a as usize], self.prop_fact[b as usize]) {
            (Some(x), Some(y)) => self.mutex.contains(&(x.0.min(y.0), x.0.max(y.0))),
            _ => false,
        }
    }

    /// Relaxed reachability from the initial state without the props of
    /// `excluded`: Fast Downward's landmark exploration
    /// (`compute_relaxed_reachability(excluded, use_unary_relaxation=false)`).
    /// An operator with an unconditional effect on an excluded prop is
    /// left out entirely, an effect on one (conditional ones included) is
    /// never applied. Returns one flag per prop.
    pub(crate) fn reachable_without(&self, excluded: &[Prop]) -> Vec<bool> {
        let np = self.num_props();
        let mut is_excluded = vec![false; np];
        for &p in excluded {
            is_excluded[p as usize] = true;
        }
        let mut reached = vec![false; np];
        let mut queue: Vec<Prop> = Vec::new();
        for &p in &self.init {
            if !is_excluded[p as usize] && !reached[p as usize] {
                reached[p as usize] = true;
                queue.push(p);
            }
        }
        // Unary operators: (op, effect index); missing preconditions count.
        let mut users: Vec<Vec<(u32, u32)>> = vec![Vec::new(); np];
        let mut missing: Vec<Vec<u32>> = Vec::with_capacity(self.ops.len());
        for (oi, o) in self.ops.iter().enumerate() {
            let op_excluded = o
                .effects
                .iter()
                .any(|e| e.cond.is_empty() && is_excluded[e.prop as usize]);
            let mut m = Vec::with_capacity(o.effects.len());
            for (ei, e) in o.effects.iter().enumerate() {
                if op_excluded || is_excluded[e.prop as usize] {
                    m.push(u32::MAX);
                    continue;
                }
                let n = (o.pre.len() + e.cond.len()) as u32;
                for &p in o.pre.iter().chain(&e.cond) {
                    users[p as usize].push((oi as u32, ei as u32));
                }
                if n == 0 && !reached[e.prop as usize] {
                    reached[e.prop as usize] = true;
                    queue.push(e.prop);
                }
                m.push(n);
            }
            missing.push(m);
        }
        let mut head = 0;
        while head < queue.len() {
            let p = queue[head];
            head += 1;
            for &(oi, ei) in &users[p as usize] {
                let m = &mut missing[oi as usize][ei as usize];
                *m -= 1;
                if *m == 0 {
                    let q = self.ops[oi as usize].effects[ei as usize].prop;
                    if !reached[q as usize] {
                        reached[q as usize] = true;
                        queue.push(q);
                    }
                }
            }
        }
        reached
    }

    /// Whether operator `o` may achieve one of `lm` first, given the props
    /// `reached` without it: its precondition is reached and some effect on
    /// a prop of `lm` has its condition reached.
    pub(crate) fn possibly_reaches(&self, o: OpId, reached: &[bool], lm: &[Prop]) -> bool {
        let op = &self.ops[o.index()];
        op.pre.iter().all(|&p| reached[p as usize])
            && op
                .effects
                .iter()
                .any(|e| lm.contains(&e.prop) && e.cond.iter().all(|&p| reached[p as usize]))
    }
}

/// The task's facts grouped into finite-domain variables, before their
/// values are numbered.
struct Variables {
    /// Per variable: its facts, in fact-id order; variables are in order
    /// of their first fact.
    facts: Vec<Vec<FactId>>,
    /// Per fact: its variable.
    of_fact: Vec<usize>,
    /// Per fact: whether it holds initially.
    in_init: Vec<bool>,
    /// Per variable: whether it has a none value (see the module
    /// documentation).
    has_none: Vec<bool>,
}

impl Variables {
    /// The variables of `task` (its [`Task::fact_var`] groups, a binary
    /// variable for every fact outside them) and which need a none value.
    fn of(task: &Task) -> Variables {
        let n = task.facts().len();
        let mut var_of_key: rustc_hash::FxHashMap<u32, usize> = Default::default();
        let mut facts: Vec<Vec<FactId>> = Vec::new();
        for f in 0..n {
            let key = task.fact_var().get(f).copied().unwrap_or(u32::MAX);
            let v = if key == u32::MAX {
                facts.push(Vec::new());
                facts.len() - 1
            } else {
                *var_of_key.entry(key).or_insert_with(|| {
                    facts.push(Vec::new());
                    facts.len() - 1
                })
            };
            facts[v].push(FactId(f as u32));
        }
        let mut of_fact = vec![0usize; n];
        for (v, fs) in facts.iter().enumerate() {
            for f in fs {
                of_fact[f.index()] = v;
            }
        }
        let mut in_init = vec![false; n];
        for f in task.init() {
            in_init[f.index()] = true;
        }
        let has_none = needs_none(task, &facts, &of_fact, &in_init);
        Variables {
            facts,
            of_fact,
            in_init,
            has_none,
        }
    }
}

/// Per variable: whether it needs a none value: it has one fact, the
/// initial state holds none of its facts, or some effect deletes one of
/// its facts without adding another.
fn needs_none(
    task: &Task,
    facts: &[Vec<FactId>],
    of_fact: &[usize],
    in_init: &[bool],
) -> Vec<bool> {
    let mut has_none: Vec<bool> = facts
        .iter()
        .map(|fs| fs.len() == 1 || !fs.iter().any(|f| in_init[f.index()]))
        .collect();
    for o in task.operators() {
        let mut groups: Vec<(&[FactId], &[FactId])> = vec![(&o.add, &o.del)];
        for ce in &o.cond_effects {
            groups.push((&ce.add, &ce.del));
        }
        for (add, del) in &groups {
            for d in *del {
                let v = of_fact[d.index()];
                let re_added = add.iter().chain(&o.add).any(|a| of_fact[a.index()] == v);
                if !re_added {
                    has_none[v] = true;
                }
            }
        }
    }
    has_none
}

/// The props of the variables, numbered densely variable by variable
/// (the fields of the same names of [`Fdr`]).
struct Props {
    var_start: Vec<Prop>,
    prop_var: Vec<u32>,
    prop_fact: Vec<Option<FactId>>,
    fact_prop: Vec<Prop>,
    class: Vec<i32>,
}

impl Props {
    /// Numbers the values of `vars`: each variable's facts, then its none
    /// value if it has one; classes are predicates in order of first use.
    fn number(task: &Task, vars: &Variables) -> Props {
        let mut var_start = Vec::with_capacity(vars.facts.len() + 1);
        let mut prop_var = Vec::new();
        let mut prop_fact = Vec::new();
        let mut fact_prop = vec![0; task.facts().len()];
        let mut class = Vec::new();
        let mut predicates: rustc_hash::FxHashMap<&str, i32> = Default::default();
        let mut class_of = |f: FactId| -> i32 {
            let name = task.facts()[f.index()].predicate.as_str();
            let next = predicates.len() as i32;
            *predicates.entry(name).or_insert(next)
        };
        for (v, fs) in vars.facts.iter().enumerate() {
            var_start.push(prop_var.len() as Prop);
            for &f in fs {
                fact_prop[f.index()] = prop_var.len() as Prop;
                prop_var.push(v as u32);
                prop_fact.push(Some(f));
                class.push(class_of(f));
            }
            if vars.has_none[v] {
                prop_var.push(v as u32);
                prop_fact.push(None);
                class.push(if fs.len() == 1 { class_of(fs[0]) } else { -1 });
            }
        }
        var_start.push(prop_var.len() as Prop);
        Props {
            var_start,
            prop_var,
            prop_fact,
            fact_prop,
            class,
        }
    }
}

/// The task's operators over props, and per prop the operators with an
/// effect on it (the [`Fdr::ops`] and [`Fdr::achievers`] fields).
fn translate_operators(
    task: &Task,
    vars: &Variables,
    props: &Props,
) -> (Vec<FdrOp>, Vec<Vec<OpId>>) {
    let fact_prop = &props.fact_prop;
    let none_of = |v: usize| -> Prop { props.var_start[v + 1] - 1 };
    let effects_of = |add: &[FactId], del: &[FactId], also_add: &[FactId]| -> Vec<Prop> {
        let mut out: Vec<Prop> = add.iter().map(|f| fact_prop[f.index()]).collect();
        for d in del {
            let v = vars.of_fact[d.index()];
            let re_added = add
                .iter()
                .chain(also_add)
                .any(|a| vars.of_fact[a.index()] == v);
            if !re_added && vars.has_none[v] {
                out.push(none_of(v));
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    };
    let mut ops = Vec::with_capacity(task.operators().len());
    let mut achievers = vec![Vec::new(); props.prop_var.len()];
    for (oi, o) in task.operators().iter().enumerate() {
        let pre: Vec<Prop> = o.pre.iter().map(|f| fact_prop[f.index()]).collect();
        let mut effects: Vec<Effect> = effects_of(&o.add, &o.del, &[])
            .into_iter()
            .map(|prop| Effect {
                prop,
                cond: Vec::new(),
            })
            .collect();
        for ce in &o.cond_effects {
            let cond: Vec<Prop> = ce.condition.iter().map(|f| fact_prop[f.index()]).collect();
            for prop in effects_of(&ce.add, &ce.del, &o.add) {
                effects.push(Effect {
                    prop,
                    cond: cond.clone(),
                });
            }
        }
        for e in &effects {
            let a = &mut achievers[e.prop as usize];
            if a.last() != Some(&OpId(oi as u32)) {
                a.push(OpId(oi as u32));
            }
        }
        ops.push(FdrOp { pre, effects });
    }
    (ops, achievers)
}

/// The fact pairs `(a, b)`, `a < b`, that share one of the task's mutex
/// groups.
fn mutex_pairs(task: &Task) -> FxHashSet<(u32, u32)> {
    let mut mutex = FxHashSet::default();
    for g in task.mutex_groups() {
        for (i, a) in g.iter().enumerate() {
            for b in &g[i + 1..] {
                let (x, y) = (a.0.min(b.0), a.0.max(b.0));
                mutex.insert((x, y));
            }
        }
    }
    mutex
}
