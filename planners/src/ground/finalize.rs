//! From instantiated operators to the final [`Task`].
//!
//! 1. **Complement facts.** Every fluent atom `p` that occurs negatively in
//!    a precondition, an effect condition or the goal gets a complementary
//!    fact `not p`, true initially iff `p` is false, and every operator that
//!    changes `p` also changes `not p` so that exactly one of them holds:
//!    `not p` is deleted whenever `p` is added, and added whenever `p` is
//!    deleted *and no add of `p` fires* (adds win over deletes, so an
//!    operator that may both add and delete `p` adds `not p` only under the
//!    negation of every add condition; that negation may need further
//!    complements, so this runs to a fixpoint).
//! 2. **Mutex pruning and ground relaxed reachability.** Operators whose
//!    precondition contains two atoms of one mutex group (from invariant
//!    synthesis), and conditional effects whose condition does, can never
//!    fire and are removed, as Fast Downward's translator removes them.
//!    Then relaxed reachability from the initial state over the operators
//!    and conditional effects: operators and effects that can never fire
//!    are removed, and so are facts that can never become true.
//! 3. **Static facts and clean-up**, to a fixpoint: a fact that no
//!    remaining operator adds or deletes and that is true initially is
//!    removed from preconditions, effect conditions and the goal; effect
//!    conditions implied by the precondition are dropped, effects that
//!    cannot fire (a condition contradicts the precondition) or do nothing
//!    (adding a fact the precondition already requires, deleting one it
//!    requires false, deleting one the operator also adds) are removed, and
//!    operators left without effects are dropped, as Fast Downward's
//!    translator drops them.
//! 4. **Numbering.** The remaining facts are sorted by Fast Downward's
//!    `(variable, value)` order (`sas_order`, computed before relevance
//!    pruning, as the translator orders before pruning), then by name, and
//!    every fact list is sorted; the operators are sorted by action name,
//!    argument names and precondition, as Fast Downward sorts operators by
//!    name. Goal facts that are unreachable are kept (and false
//!    initially), so that an unsolvable goal stays visible in the task.

use rustc_hash::FxHashMap;

use super::instantiate::{dnf, sort_dedup, AtomId, Atoms, Lit, ProtoOp, G};
use super::normalize::Predicates;
use super::sas_order;
use super::universe::{ObjId, Universe};
use super::GroundError;
use crate::task::{ConditionalEffect, Cost, Fact, FactId, Operator, Task, TaskParts};

/// An operator over provisional fact numbers.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
struct Op {
    action: u32,
    args: Vec<ObjId>,
    pre: Vec<u32>,
    add: Vec<u32>,
    del: Vec<u32>,
    conds: Vec<Cond>,
    cost: Cost,
}

#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
struct Cond {
    cond: Vec<u32>,
    add: Vec<u32>,
    del: Vec<u32>,
}

/// What `finalize` needs besides the operators.
pub(crate) struct Inputs<'a> {
    pub universe: &'a Universe,
    pub preds: &'a Predicates,
    pub action_names: Vec<String>,
    pub atoms: &'a Atoms,
    /// Interned atoms that are true initially.
    pub init: Vec<AtomId>,
    pub goal: Vec<Lit>,
    pub uses_action_costs: bool,
    pub max_facts: usize,
    pub max_dnf: usize,
    pub prune_irrelevant: bool,
    /// Candidate mutex groups over atoms, for the fact order.
    pub groups: Vec<Vec<AtomId>>,
}

/// Fast Downward's fact order for the operators left after clean-up (see
/// `sas_order`): one sort key per provisional fact.
fn fact_keys(
    work: &[Op],
    inputs: &Inputs<'_>,
    reached: &[bool],
    atom_of_comp: &[AtomId],
    goal: &[u32],
) -> sas_order::Order {
    let n = inputs.atoms.len();
    let coverable: Vec<bool> = (0..n)
        .map(|a| inputs.preds.fluent[inputs.atoms.list[a].0 as usize])
        .collect();
    let name = |a: u32| -> (&str, Vec<&str>) {
        let (pred, args) = &inputs.atoms.list[a as usize];
        (
            inputs.preds.names[*pred as usize].as_str(),
            args.iter().map(|&o| inputs.universe.name(o)).collect(),
        )
    };
    let ops = work
        .iter()
        .map(|o| {
            let mut effects = vec![(&[][..], o.add.iter().chain(&o.del).copied().collect())];
            for c in &o.conds {
                effects.push((&c.cond[..], c.add.iter().chain(&c.del).copied().collect()));
            }
            sas_order::OpView {
                pre: &o.pre,
                effects,
            }
        })
        .collect();
    sas_order::fact_keys(sas_order::Inputs {
        num_facts: reached.len(),
        num_atoms: n,
        comp_atom: atom_of_comp,
        coverable: &coverable,
        survives: reached,
        name: &name,
        groups: &inputs.groups,
        ops,
        goal,
    })
}

/// Removes the operators whose precondition, and the conditional effects
/// whose condition together with the precondition, contain two different
/// atoms of one mutex group: at most one atom of a group is true in any
/// reachable state, so they never fire.
fn drop_mutex_violations(work: &mut Vec<Op>, groups: &[Vec<AtomId>], num_facts: usize) {
    if groups.is_empty() {
        return;
    }
    let mut groups_of: Vec<Vec<u32>> = vec![Vec::new(); num_facts];
    for (g, atoms) in groups.iter().enumerate() {
        for &a in atoms {
            if (a as usize) < num_facts {
                groups_of[a as usize].push(g as u32);
            }
        }
    }
    let mut distinct: Vec<u32> = Vec::new();
    let mut seen: Vec<u32> = Vec::new();
    let mut violates = |facts: &mut dyn Iterator<Item = u32>| -> bool {
        distinct.clear();
        distinct.extend(facts);
        sort_dedup(&mut distinct);
        seen.clear();
        for &f in &distinct {
            seen.extend(groups_of[f as usize].iter().copied());
        }
        let before = seen.len();
        sort_dedup(&mut seen);
        seen.len() < before
    };
    work.retain(|o| !violates(&mut o.pre.iter().copied()));
    for o in work.iter_mut() {
        let pre = &o.pre;
        o.conds
            .retain(|c| !violates(&mut pre.iter().chain(&c.cond).copied()));
    }
}

/// Complement effects of one operator: `(condition, atom)` pairs meaning
/// "add (resp. delete) `not atom` when `condition` holds".
#[derive(Default, Clone)]
struct ComplementEffects {
    add: Vec<(Vec<Lit>, AtomId)>,
    del: Vec<(Vec<Lit>, AtomId)>,
}

fn contains<T: Ord>(sorted: &[T], x: &T) -> bool {
    sorted.binary_search(x).is_ok()
}

/// Step 1: decides which atoms need complements and computes, per
/// operator, the effects on them.
fn complements(
    ops: &[ProtoOp],
    goal: &[Lit],
    num_atoms: usize,
    max_dnf: usize,
) -> Result<(Vec<bool>, Vec<ComplementEffects>), GroundError> {
    let mut need = Needed {
        needed: vec![false; num_atoms],
        work: Vec::new(),
    };
    for op in ops {
        for &l in op.pre.iter().chain(op.conds.iter().flat_map(|c| &c.cond)) {
            need.lit(l);
        }
    }
    for &l in goal {
        need.lit(l);
    }
    if need.work.is_empty() {
        return Ok((need.needed, vec![ComplementEffects::default(); ops.len()]));
    }
    let touching = touching_operators(ops, num_atoms);
    let mut effects = vec![ComplementEffects::default(); ops.len()];
    while let Some(p) = need.work.pop() {
        for &oi in &touching[p as usize] {
            complement_effects(
                &ops[oi as usize],
                p,
                max_dnf,
                &mut need,
                &mut effects[oi as usize],
            )?;
        }
    }
    Ok((need.needed, effects))
}

/// The atoms whose complement some condition needs, and those of them
/// not yet given complement effects.
struct Needed {
    needed: Vec<bool>,
    work: Vec<AtomId>,
}

impl Needed {
    /// Marks the atom of a negative literal as needed.
    fn lit(&mut self, l: Lit) {
        if !l.positive() && !self.needed[l.atom() as usize] {
            self.needed[l.atom() as usize] = true;
            self.work.push(l.atom());
        }
    }
}

/// For each atom, the operators that add or delete it, in order.
fn touching_operators(ops: &[ProtoOp], num_atoms: usize) -> Vec<Vec<u32>> {
    let mut touching: Vec<Vec<u32>> = vec![Vec::new(); num_atoms];
    for (i, op) in ops.iter().enumerate() {
        let effects = op
            .add
            .iter()
            .chain(&op.del)
            .chain(op.conds.iter().flat_map(|c| c.add.iter().chain(&c.del)));
        for &a in effects {
            let list = &mut touching[a as usize];
            if list.last() != Some(&(i as u32)) {
                list.push(i as u32);
            }
        }
    }
    touching
}

/// The effects of `op` on the complement of `p`: `not p` is deleted
/// wherever `p` is added, and added where a delete of `p` fires and no
/// add does. The literals that condition needs are marked in `need`.
fn complement_effects(
    op: &ProtoOp,
    p: AtomId,
    max_dnf: usize,
    need: &mut Needed,
    eff: &mut ComplementEffects,
) -> Result<(), GroundError> {
    let mut adds: Vec<&[Lit]> = Vec::new();
    let mut dels: Vec<&[Lit]> = Vec::new();
    if contains(&op.add, &p) {
        adds.push(&[]);
    }
    if contains(&op.del, &p) {
        dels.push(&[]);
    }
    for c in &op.conds {
        if contains(&c.add, &p) {
            adds.push(&c.cond);
        }
        if contains(&c.del, &p) {
            dels.push(&c.cond);
        }
    }
    for a in &adds {
        eff.del.push((a.to_vec(), p));
    }
    if adds.iter().any(|a| a.is_empty()) {
        return Ok(());
    }
    for d in &dels {
        // `not p` is added when this delete fires and no add does.
        let mut known: Vec<Lit> = op.pre.iter().chain(d.iter()).copied().collect();
        sort_dedup(&mut known);
        let Some(clauses) = no_add_fires(&adds, &known) else {
            continue;
        };
        for term in dnf(&G::And(clauses), max_dnf)? {
            let mut cond: Vec<Lit> = d.iter().chain(&term).copied().collect();
            sort_dedup(&mut cond);
            if cond.windows(2).any(|w| w[0].atom() == w[1].atom()) {
                // Contradictory: this delete never fires alone.
                continue;
            }
            for &l in &term {
                need.lit(l);
            }
            eff.add.push((cond, p));
        }
    }
    Ok(())
}

/// The clauses saying that none of the conditional adds `adds` fires,
/// given the `known` literals; `None` when one of them surely fires.
fn no_add_fires(adds: &[&[Lit]], known: &[Lit]) -> Option<Vec<G>> {
    let mut clauses: Vec<G> = Vec::new();
    for a in adds {
        if a.iter().any(|l| contains(known, &l.negate())) {
            // This add never fires together with the delete.
            continue;
        }
        let options: Vec<G> = a
            .iter()
            .filter(|l| !contains(known, l))
            .map(|l| G::Lit(l.negate()))
            .collect();
        if options.is_empty() {
            return None;
        }
        clauses.push(G::Or(options));
    }
    Some(clauses)
}

/// Builds the task from the instantiated operators: complements of the
/// atoms negative conditions need, relaxed reachability, static facts,
/// relevance, then Fast Downward's numbering of facts and operators.
pub(crate) fn finalize(ops: Vec<ProtoOp>, inputs: Inputs<'_>) -> Result<Task, GroundError> {
    let n = inputs.atoms.len();
    let (needed, comp_effects) = complements(&ops, &inputs.goal, n, inputs.max_dnf)?;
    let facts = FactNumbering::new(&needed, inputs.max_facts)?;
    let num_facts = facts.len();
    let mut work = with_complements(ops, comp_effects, &facts);
    let init = facts.initial_state(&inputs.init);
    let mut goal: Vec<u32> = facts.facts_of(&inputs.goal);

    // Operators whose precondition holds two atoms of one mutex group can
    // never apply (Fast Downward's translator drops them too), nor can
    // effects whose condition does; then ground relaxed reachability.
    drop_mutex_violations(&mut work, &inputs.groups, num_facts);
    let reached = relaxed_reachable(&work, &init, num_facts);
    drop_unreached(&mut work, &reached);
    remove_static_facts(&mut work, &mut goal, &init, &facts.opposite);
    drop_subsumed(&mut work);
    let sas_order::Order { keys, first_var } =
        fact_keys(&work, &inputs, &reached, &facts.atom_of_comp, &goal);
    if goal.iter().any(|&f| !reached[f as usize]) {
        // Some goal fact can never become true: the task is unsolvable, and
        // like Fast Downward's translator we keep only the goal to say so.
        work.clear();
    } else if inputs.prune_irrelevant {
        prune_irrelevant(&mut work, &goal, num_facts);
    }

    let used = used_facts(&work, &goal, num_facts);
    let kept = ordered_facts(&used, &keys, &facts, &inputs);
    let mut new_id: Vec<u32> = vec![u32::MAX; num_facts];
    for (i, (_, f)) in kept.iter().enumerate() {
        new_id[*f] = i as u32;
    }
    let map = |v: &[u32]| -> Vec<FactId> {
        let mut out: Vec<FactId> = v.iter().map(|&f| FactId(new_id[f as usize])).collect();
        out.sort_unstable();
        out.dedup();
        out
    };
    let order = operator_order(&work, &inputs);
    let operators = build_operators(work, order, &new_id, &inputs);
    let init_facts: Vec<u32> = (0..num_facts as u32)
        .filter(|&f| init[f as usize] && used[f as usize])
        .collect();
    let mutex_groups = kept_mutex_groups(&inputs.groups, &new_id);
    let task = Task::from_parts(TaskParts {
        mutex_groups,
        fact_var: kept.iter().map(|&(_, f)| first_var[f]).collect(),
        facts: kept.into_iter().map(|(f, _)| f).collect(),
        operators,
        init: map(&init_facts),
        goal: map(&goal),
        uses_action_costs: inputs.uses_action_costs,
    });
    debug_assert_eq!(task.check(), Ok(()));
    Ok(task)
}

/// The candidate mutex groups over the facts kept (renumbered by `new_id`;
/// atoms are provisional facts below `n`), each sorted, of two facts or
/// more, without repeats.
fn kept_mutex_groups(groups: &[Vec<AtomId>], new_id: &[u32]) -> Vec<Vec<FactId>> {
    let mut mutex_groups: Vec<Vec<FactId>> = groups
        .iter()
        .map(|g| {
            let mut v: Vec<FactId> = g
                .iter()
                .map(|&a| new_id[a as usize])
                .filter(|&i| i != u32::MAX)
                .map(FactId)
                .collect();
            v.sort_unstable();
            v.dedup();
            v
        })
        .filter(|g| g.len() >= 2)
        .collect();
    mutex_groups.sort();
    mutex_groups.dedup();
    mutex_groups
}

/// The provisional numbering of facts: the `n` atoms first, then the
/// complements of the atoms that need one.
struct FactNumbering {
    n: usize,
    /// Per atom, the fact of its complement (`u32::MAX` for none).
    comp_of: Vec<u32>,
    /// Per complement, its atom.
    atom_of_comp: Vec<AtomId>,
    /// The opposite of each fact (`u32::MAX` when it has none).
    opposite: Vec<u32>,
}

impl FactNumbering {
    fn new(needed: &[bool], max_facts: usize) -> Result<FactNumbering, GroundError> {
        let n = needed.len();
        let mut comp_of: Vec<u32> = vec![u32::MAX; n];
        let mut atom_of_comp: Vec<AtomId> = Vec::new();
        for a in 0..n {
            if needed[a] {
                comp_of[a] = (n + atom_of_comp.len()) as u32;
                atom_of_comp.push(a as AtomId);
            }
        }
        let num_facts = n + atom_of_comp.len();
        if num_facts > max_facts {
            return Err(GroundError::TooLarge {
                what: "facts",
                limit: max_facts,
            });
        }
        let mut opposite: Vec<u32> = vec![u32::MAX; num_facts];
        for (i, &a) in atom_of_comp.iter().enumerate() {
            opposite[a as usize] = (n + i) as u32;
            opposite[n + i] = a;
        }
        Ok(FactNumbering {
            n,
            comp_of,
            atom_of_comp,
            opposite,
        })
    }

    fn len(&self) -> usize {
        self.n + self.atom_of_comp.len()
    }

    fn fact(&self, l: Lit) -> u32 {
        if l.positive() {
            l.atom()
        } else {
            self.comp_of[l.atom() as usize]
        }
    }

    fn facts_of(&self, ls: &[Lit]) -> Vec<u32> {
        let mut v: Vec<u32> = ls.iter().map(|&l| self.fact(l)).collect();
        sort_dedup(&mut v);
        v
    }

    /// [`FactNumbering::facts_of`], reusing the list's allocation (same
    /// element size).
    fn facts_of_owned(&self, ls: Vec<Lit>) -> Vec<u32> {
        let mut v: Vec<u32> = ls.into_iter().map(|l| self.fact(l)).collect();
        sort_dedup(&mut v);
        v
    }

    /// The initial state over all facts: the atoms of `init`, and the
    /// complements of the other atoms.
    fn initial_state(&self, init_atoms: &[AtomId]) -> Vec<bool> {
        let mut init = vec![false; self.len()];
        for &a in init_atoms {
            init[a as usize] = true;
        }
        for (i, &a) in self.atom_of_comp.iter().enumerate() {
            init[self.n + i] = !init[a as usize];
        }
        init
    }
}

/// The operators over fact numbers, with the effects on complements.
fn with_complements(
    ops: Vec<ProtoOp>,
    comp_effects: Vec<ComplementEffects>,
    facts: &FactNumbering,
) -> Vec<Op> {
    let mut work: Vec<Op> = Vec::with_capacity(ops.len());
    for (op, ce) in ops.into_iter().zip(comp_effects) {
        let mut o = Op {
            action: op.action,
            args: op.args,
            pre: facts.facts_of_owned(op.pre),
            add: op.add,
            del: op.del,
            conds: op
                .conds
                .into_iter()
                .map(|c| Cond {
                    cond: facts.facts_of_owned(c.cond),
                    add: c.add,
                    del: c.del,
                })
                .collect(),
            cost: op.cost,
        };
        for (cond, a) in ce.add {
            let f = facts.comp_of[a as usize];
            if cond.is_empty() {
                o.add.push(f);
            } else {
                o.conds.push(Cond {
                    cond: facts.facts_of(&cond),
                    add: vec![f],
                    del: vec![],
                });
            }
        }
        for (cond, a) in ce.del {
            let f = facts.comp_of[a as usize];
            if cond.is_empty() {
                o.del.push(f);
            } else {
                o.conds.push(Cond {
                    cond: facts.facts_of(&cond),
                    add: vec![],
                    del: vec![f],
                });
            }
        }
        sort_dedup(&mut o.add);
        sort_dedup(&mut o.del);
        merge_conds(&mut o.conds);
        work.push(o);
    }
    work
}

/// Drops operators, effects and deletes that need a fact outside `reached`.
fn drop_unreached(work: &mut Vec<Op>, reached: &[bool]) {
    work.retain(|o| o.pre.iter().all(|&f| reached[f as usize]));
    for o in work {
        o.conds
            .retain(|c| c.cond.iter().all(|&f| reached[f as usize]));
        o.del.retain(|&f| reached[f as usize]);
        for c in &mut o.conds {
            c.del.retain(|&f| reached[f as usize]);
        }
    }
}

/// Removes static facts (never changed by an effect) from conditions and
/// the goal, and what a static false fact disables, then cleans the
/// operators; to a fixpoint, since removing effects can make more facts
/// static.
fn remove_static_facts(work: &mut Vec<Op>, goal: &mut Vec<u32>, init: &[bool], opposite: &[u32]) {
    let effect_entries = |work: &[Op]| -> usize {
        work.iter()
            .map(|o| {
                o.add.len()
                    + o.del.len()
                    + o.conds
                        .iter()
                        .map(|c| c.add.len() + c.del.len())
                        .sum::<usize>()
            })
            .sum()
    };
    let mut entries = effect_entries(work);
    loop {
        let mut changed = vec![false; init.len()];
        for o in work.iter() {
            for &f in o
                .add
                .iter()
                .chain(&o.del)
                .chain(o.conds.iter().flat_map(|c| c.add.iter().chain(&c.del)))
            {
                changed[f as usize] = true;
            }
        }
        let is_static_true = |f: u32| init[f as usize] && !changed[f as usize];
        let is_static_false = |f: u32| !init[f as usize] && !changed[f as usize];
        work.retain(|o| !o.pre.iter().any(|&f| is_static_false(f)));
        for o in work.iter_mut() {
            o.pre.retain(|&f| !is_static_true(f));
            o.conds
                .retain(|c| !c.cond.iter().any(|&f| is_static_false(f)));
            for c in &mut o.conds {
                c.cond.retain(|&f| !is_static_true(f));
            }
        }
        work.retain_mut(|o| clean(o, opposite));
        goal.retain(|&f| !is_static_true(f));
        let now = effect_entries(work);
        if now == entries {
            break;
        }
        entries = now;
    }
}

/// Which facts an operator or the goal mentions.
fn used_facts(work: &[Op], goal: &[u32], num_facts: usize) -> Vec<bool> {
    let mut used = vec![false; num_facts];
    for o in work {
        for &f in o.pre.iter().chain(&o.add).chain(&o.del).chain(
            o.conds
                .iter()
                .flat_map(|c| c.cond.iter().chain(&c.add).chain(&c.del)),
        ) {
            used[f as usize] = true;
        }
    }
    for &f in goal {
        used[f as usize] = true;
    }
    used
}

/// The used facts with their provisional numbers, in the task's order: by
/// Fast Downward's variable key, then by name.
fn ordered_facts(
    used: &[bool],
    keys: &[u64],
    facts: &FactNumbering,
    inputs: &Inputs<'_>,
) -> Vec<(Fact, usize)> {
    let n = facts.n;
    let describe = |f: usize| -> Fact {
        let (atom, negated) = if f < n {
            (f, false)
        } else {
            (facts.atom_of_comp[f - n] as usize, true)
        };
        let (pred, args) = &inputs.atoms.list[atom];
        Fact {
            predicate: inputs.preds.names[*pred as usize].clone(),
            args: args
                .iter()
                .map(|&o| inputs.universe.name(o).to_string())
                .collect(),
            negated,
        }
    };
    let mut kept: Vec<(Fact, usize)> = (0..used.len())
        .filter(|&f| used[f])
        .map(|f| (describe(f), f))
        .collect();
    kept.sort_by(|a, b| {
        (keys[a.1], &a.0.predicate, &a.0.args, a.0.negated).cmp(&(
            keys[b.1],
            &b.0.predicate,
            &b.0.args,
            b.0.negated,
        ))
    });
    kept
}

/// The order of the operators in the task, as Fast Downward sorts them by
/// name: by action name, then argument names, then precondition (for the
/// disjuncts of one binding). Returns a permutation of `work`'s indices.
fn operator_order(work: &[Op], inputs: &Inputs<'_>) -> Vec<u32> {
    let universe = inputs.universe;
    let mut rank = vec![0u32; universe.num_objects()];
    {
        let mut by_name: Vec<u32> = (0..universe.num_objects() as u32).collect();
        by_name.sort_by(|&a, &b| universe.name(ObjId(a)).cmp(universe.name(ObjId(b))));
        for (r, &o) in by_name.iter().enumerate() {
            rank[o as usize] = r as u32;
        }
    }
    let mut action_rank = vec![0u32; inputs.action_names.len()];
    {
        let mut by_name: Vec<usize> = (0..inputs.action_names.len()).collect();
        by_name.sort_by(|&a, &b| inputs.action_names[a].cmp(&inputs.action_names[b]));
        for (r, &a) in by_name.iter().enumerate() {
            action_rank[a] = r as u32;
        }
    }
    // A flat key (action, argument ranks) when it fits in 128 bits.
    let mut order: Vec<u32> = (0..work.len() as u32).collect();
    let packed: Option<Vec<u128>> = work
        .iter()
        .map(|o| {
            // 16 bits for the action and for each argument's rank.
            if o.args.len() > 7 || o.action >= 1 << 16 {
                return None;
            }
            let mut k = (action_rank[o.action as usize] as u128) << 112;
            for (i, &a) in o.args.iter().enumerate() {
                let r = rank[a.0 as usize] as u128 + 1;
                if r >= 1 << 16 {
                    return None;
                }
                k |= r << (96 - 16 * i);
            }
            Some(k)
        })
        .collect();
    let tie = |a: usize, b: usize| {
        (&work[a].pre, &work[a].add, &work[a].del).cmp(&(&work[b].pre, &work[b].add, &work[b].del))
    };
    match packed {
        Some(keys) => order.sort_unstable_by(|&a, &b| {
            keys[a as usize]
                .cmp(&keys[b as usize])
                .then_with(|| tie(a as usize, b as usize))
        }),
        None => order.sort_unstable_by(|&a, &b| {
            let (x, y) = (&work[a as usize], &work[b as usize]);
            (
                action_rank[x.action as usize],
                x.args
                    .iter()
                    .map(|&o| rank[o.0 as usize])
                    .collect::<Vec<_>>(),
            )
                .cmp(&(
                    action_rank[y.action as usize],
                    y.args
                        .iter()
                        .map(|&o| rank[o.0 as usize])
                        .collect::<Vec<_>>(),
                ))
                .then_with(|| tie(a as usize, b as usize))
        }),
    }
    order
}

/// The task's operators in `order`, with facts renumbered by `new_id`;
/// each is built from its own data, moved rather than copied.
fn build_operators(
    work: Vec<Op>,
    order: Vec<u32>,
    new_id: &[u32],
    inputs: &Inputs<'_>,
) -> Vec<Operator> {
    let universe = inputs.universe;
    let names: Vec<String> = (0..universe.num_objects() as u32)
        .map(|o| universe.name(ObjId(o)).to_string())
        .collect();
    let map_owned = |v: Vec<u32>| -> Vec<FactId> {
        // Maps in place (same size), then restores the order.
        let mut out: Vec<FactId> = v.into_iter().map(|f| FactId(new_id[f as usize])).collect();
        out.sort_unstable();
        out.dedup();
        out
    };
    let mut slots: Vec<Option<Op>> = work.into_iter().map(Some).collect();
    order
        .into_iter()
        .filter_map(|i| slots[i as usize].take())
        .map(|o| {
            let mut cond_effects: Vec<ConditionalEffect> = o
                .conds
                .into_iter()
                .map(|c| ConditionalEffect {
                    condition: map_owned(c.cond),
                    add: map_owned(c.add),
                    del: map_owned(c.del),
                })
                .collect();
            cond_effects.sort_by(|a, b| {
                (&a.condition, &a.add, &a.del).cmp(&(&b.condition, &b.add, &b.del))
            });
            Operator {
                action: inputs.action_names[o.action as usize].clone(),
                args: o
                    .args
                    .iter()
                    .map(|&a| names[a.0 as usize].clone())
                    .collect(),
                pre: map_owned(o.pre),
                add: map_owned(o.add),
                del: map_owned(o.del),
                cond_effects,
                cost: o.cost,
            }
        })
        .collect()
}

/// Removes what cannot matter for reaching the goal (Fast Downward's
/// translator does the same on finite-domain variables).
///
/// A fact is relevant if it is in the goal, or in the precondition of a
/// relevant operator, or in the condition of a relevant conditional effect.
/// An operator is relevant if it adds a relevant fact; a conditional effect
/// of a relevant operator is relevant if it adds or deletes one. Since
/// every precondition and goal is a conjunction of positive facts, an
/// irrelevant operator can be dropped from any plan (it adds nothing that
/// is ever needed, and deleting less never hurts), and an irrelevant fact
/// is never tested. Deletes of relevant facts are always kept, so every
/// plan of the pruned task is a plan of the full one.
fn prune_irrelevant(ops: &mut Vec<Op>, goal: &[u32], num_facts: usize) {
    let relevance = Relevance::of(ops, goal, num_facts);
    let all = std::mem::take(ops);
    ops.extend(
        all.into_iter()
            .enumerate()
            .filter_map(|(oi, o)| relevance.prune(oi, o)),
    );
}

/// Which facts, operators and conditional effects can matter for the
/// goal (see [`prune_irrelevant`]).
struct Relevance {
    fact: Vec<bool>,
    op: Vec<bool>,
    cond: Vec<Vec<bool>>,
}

impl Relevance {
    /// Backward relevance from the goal over preconditions and the
    /// conditions of relevant effects.
    fn of(ops: &[Op], goal: &[u32], num_facts: usize) -> Relevance {
        const UNCONDITIONAL: u32 = u32::MAX;
        let mut adders: Vec<Vec<(u32, u32)>> = vec![Vec::new(); num_facts];
        let mut cond_deleters: Vec<Vec<(u32, u32)>> = vec![Vec::new(); num_facts];
        for (oi, o) in ops.iter().enumerate() {
            for &f in &o.add {
                adders[f as usize].push((oi as u32, UNCONDITIONAL));
            }
            for (ci, c) in o.conds.iter().enumerate() {
                for &f in &c.add {
                    adders[f as usize].push((oi as u32, ci as u32));
                }
                for &f in &c.del {
                    cond_deleters[f as usize].push((oi as u32, ci as u32));
                }
            }
        }
        let mut fact_rel = vec![false; num_facts];
        let mut op_rel = vec![false; ops.len()];
        let mut cond_rel: Vec<Vec<bool>> = ops.iter().map(|o| vec![false; o.conds.len()]).collect();
        let mut queue: Vec<u32> = Vec::new();
        fn mark(f: u32, fact_rel: &mut [bool], queue: &mut Vec<u32>) {
            if !fact_rel[f as usize] {
                fact_rel[f as usize] = true;
                queue.push(f);
            }
        }
        for &f in goal {
            mark(f, &mut fact_rel, &mut queue);
        }
        while let Some(f) = queue.pop() {
            let touched = adders[f as usize]
                .iter()
                .chain(&cond_deleters[f as usize])
                .copied();
            for (oi, ci) in touched {
                let is_adder =
                    ci == UNCONDITIONAL || contains(&ops[oi as usize].conds[ci as usize].add, &f);
                if !op_rel[oi as usize] {
                    if !is_adder {
                        // A conditional delete matters only in a relevant operator;
                        // it is looked at again if the operator becomes relevant.
                        continue;
                    }
                    op_rel[oi as usize] = true;
                    let o = &ops[oi as usize];
                    for &p in &o.pre {
                        mark(p, &mut fact_rel, &mut queue);
                    }
                    // Conditional effects of a newly relevant operator that
                    // touch facts already known to be relevant.
                    for (cj, c) in o.conds.iter().enumerate() {
                        if c.add.iter().chain(&c.del).any(|&g| fact_rel[g as usize])
                            && !cond_rel[oi as usize][cj]
                        {
                            cond_rel[oi as usize][cj] = true;
                            for &p in &c.cond {
                                mark(p, &mut fact_rel, &mut queue);
                            }
                        }
                    }
                }
                if ci != UNCONDITIONAL && !cond_rel[oi as usize][ci as usize] {
                    cond_rel[oi as usize][ci as usize] = true;
                    for &p in &ops[oi as usize].conds[ci as usize].cond {
                        mark(p, &mut fact_rel, &mut queue);
                    }
                }
            }
        }
        Relevance {
            fact: fact_rel,
            op: op_rel,
            cond: cond_rel,
        }
    }

    /// Operator `oi` without its irrelevant effects, or `None` when it is
    /// irrelevant or has no effect left.
    fn prune(&self, oi: usize, mut o: Op) -> Option<Op> {
        let fact_rel = &self.fact;
        if !self.op[oi] {
            return None;
        }
        o.add.retain(|&f| fact_rel[f as usize]);
        o.del.retain(|&f| fact_rel[f as usize]);
        let rel = &self.cond[oi];
        let mut ci = 0;
        o.conds.retain_mut(|c| {
            let keep = rel[ci];
            ci += 1;
            c.add.retain(|&f| fact_rel[f as usize]);
            c.del.retain(|&f| fact_rel[f as usize]);
            keep && !(c.add.is_empty() && c.del.is_empty())
        });
        (!(o.add.is_empty() && o.del.is_empty() && o.conds.is_empty())).then_some(o)
    }
}

/// Merges conditional effects with the same condition.
fn merge_conds(conds: &mut Vec<Cond>) {
    if conds.len() < 2 {
        for c in conds.iter_mut() {
            sort_dedup(&mut c.add);
            sort_dedup(&mut c.del);
        }
        return;
    }
    let mut by_cond: FxHashMap<Vec<u32>, usize> = FxHashMap::default();
    let mut out: Vec<Cond> = Vec::with_capacity(conds.len());
    for c in conds.drain(..) {
        match by_cond.get(&c.cond) {
            Some(&i) => {
                out[i].add.extend(c.add);
                out[i].del.extend(c.del);
            }
            None => {
                by_cond.insert(c.cond.clone(), out.len());
                out.push(c);
            }
        }
    }
    for c in &mut out {
        sort_dedup(&mut c.add);
        sort_dedup(&mut c.del);
    }
    out.sort();
    *conds = out;
}

/// Simplifies one operator's effects in place; false when the operator
/// has no effect left (or can never be applied).
fn clean(o: &mut Op, opposite: &[u32]) -> bool {
    let opp = |f: u32| opposite[f as usize];
    let has_opp_in = |f: u32, set: &[u32]| opp(f) != u32::MAX && contains(set, &opp(f));
    let Op {
        pre,
        add,
        del,
        conds,
        ..
    } = o;
    if pre.iter().any(|&f| has_opp_in(f, pre)) {
        return false;
    }
    if !conds.is_empty() {
        conds.retain_mut(|c| {
            c.cond.retain(|f| !contains(pre, f));
            // A condition that contradicts the precondition or itself never
            // holds when the operator is applied.
            !c.cond
                .iter()
                .any(|&f| has_opp_in(f, pre) || has_opp_in(f, &c.cond))
        });
        // Effects whose condition is implied by the precondition are
        // unconditional.
        if conds.iter().any(|c| c.cond.is_empty()) {
            for c in conds.iter_mut().filter(|c| c.cond.is_empty()) {
                add.append(&mut c.add);
                del.append(&mut c.del);
            }
            conds.retain(|c| !c.cond.is_empty());
            sort_dedup(add);
            sort_dedup(del);
        }
        merge_conds(conds);
    }
    // Adds win over deletes.
    del.retain(|f| !contains(add, f));
    for c in conds.iter_mut() {
        let Cond {
            cond,
            add: cadd,
            del: cdel,
        } = c;
        cdel.retain(|&f| !contains(add, &f) && !contains(cadd, &f));
        // Deleting a fact that is known to be false does nothing.
        cdel.retain(|&f| !(has_opp_in(f, pre) || has_opp_in(f, cond)));
    }
    del.retain(|&f| !has_opp_in(f, pre));
    // Adding a fact that is known to be true does nothing, unless some
    // delete of it could otherwise take effect.
    let deleted_somewhere = |f: &u32| contains(del, f) || conds.iter().any(|c| contains(&c.del, f));
    if !conds.is_empty() {
        let mut redundant_cond_adds: Vec<(usize, u32)> = Vec::new();
        for (ci, c) in conds.iter().enumerate() {
            for &f in &c.add {
                if (contains(pre, &f) || contains(&c.cond, &f)) && !deleted_somewhere(&f) {
                    redundant_cond_adds.push((ci, f));
                }
            }
        }
        for (ci, f) in redundant_cond_adds {
            conds[ci].add.retain(|&g| g != f);
        }
    }
    let deleted_somewhere = |f: &u32| contains(del, f) || conds.iter().any(|c| contains(&c.del, f));
    add.retain(|f| !contains(pre, f) || deleted_somewhere(f));
    conds.retain(|c| !c.add.is_empty() || !c.del.is_empty());
    !(add.is_empty() && del.is_empty() && conds.is_empty())
}

/// Among operators with the same action and arguments (the disjuncts of
/// one binding's precondition, which instantiation emits consecutively),
/// drops duplicates and those whose precondition contains another's with
/// the same effects: static facts gone, split disjunctions can become
/// equal or nested.
fn drop_subsumed(ops: &mut Vec<Op>) {
    let all = std::mem::take(ops);
    let mut group: Vec<Op> = Vec::new();
    let flush = |group: &mut Vec<Op>, out: &mut Vec<Op>| {
        if group.len() > 1 {
            group.sort_by(|a, b| a.pre.len().cmp(&b.pre.len()).then_with(|| a.cmp(b)));
            let mut kept: Vec<Op> = Vec::new();
            for o in group.drain(..) {
                let subsumed = kept.iter().any(|k| {
                    k.add == o.add
                        && k.del == o.del
                        && k.conds == o.conds
                        && k.cost == o.cost
                        && k.pre.iter().all(|f| contains(&o.pre, f))
                });
                if !subsumed {
                    kept.push(o);
                }
            }
            out.extend(kept);
        } else {
            out.append(group);
        }
    };
    for o in all {
        if group
            .last()
            .is_some_and(|g| g.action != o.action || g.args != o.args)
        {
            flush(&mut group, ops);
        }
        group.push(o);
    }
    flush(&mut group, ops);
}

/// The facts reachable in the delete relaxation, by the usual counter
/// algorithm: an operator (or conditional effect) fires once all the
/// facts it needs are reached.
fn relaxed_reachable(ops: &[Op], init: &[bool], num_facts: usize) -> Vec<bool> {
    // Units: an operator's unconditional part, then each conditional effect.
    struct Unit<'a> {
        needs: usize,
        adds: &'a [u32],
    }
    let mut units: Vec<Unit> = Vec::new();
    let mut watchers: Vec<Vec<u32>> = vec![Vec::new(); num_facts];
    for o in ops {
        let u = units.len() as u32;
        units.push(Unit {
            needs: o.pre.len(),
            adds: &o.add,
        });
        for &f in &o.pre {
            watchers[f as usize].push(u);
        }
        for c in &o.conds {
            let u = units.len() as u32;
            let mut needs: Vec<u32> = o.pre.iter().chain(&c.cond).copied().collect();
            sort_dedup(&mut needs);
            units.push(Unit {
                needs: needs.len(),
                adds: &c.add,
            });
            for f in needs {
                watchers[f as usize].push(u);
            }
        }
    }
    let mut reached = init.to_vec();
    let mut queue: Vec<u32> = (0..num_facts as u32)
        .filter(|&f| init[f as usize])
        .collect();
    let fire = |u: usize, reached: &mut Vec<bool>, queue: &mut Vec<u32>, units: &[Unit]| {
        for &f in units[u].adds {
            if !reached[f as usize] {
                reached[f as usize] = true;
                queue.push(f);
            }
        }
    };
    for u in 0..units.len() {
        if units[u].needs == 0 {
            fire(u, &mut reached, &mut queue, &units);
        }
    }
    let mut head = 0;
    while head < queue.len() {
        let f = queue[head];
        head += 1;
        for &u in &watchers[f as usize] {
            let unit = &mut units[u as usize];
            unit.needs -= 1;
            if unit.needs == 0 {
                fire(u as usize, &mut reached, &mut queue, &units);
            }
        }
    }
    reached
}
