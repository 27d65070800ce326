//! Packed states: one bit per fact.
//!
//! A state of a task with `n` facts is `words_for(n)` 64-bit words; fact `f`
//! is bit `f % 64` of word `f / 64`. Search stores states contiguously in an
//! arena and hands heuristics a borrowed [`StateRef`], so evaluating a state
//! never allocates or copies it.
//!
//! Invariant: bits at positions `>= n` are always zero, so two states of the
//! same task are equal iff their words are equal (the state registry hashes
//! and compares raw words).

use crate::task::{FactId, Operator, Task};

/// Dense index of a state registered by a search, in registration order;
/// heuristics that keep per-state data (`landmark_sum`) index it by this.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct StateId(pub u32);

impl StateId {
    /// The id as an index into per-state vectors.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Number of 64-bit words a state of `num_facts` facts needs.
pub fn words_for(num_facts: usize) -> usize {
    num_facts.div_ceil(64)
}

/// A borrowed packed state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StateRef<'a> {
    words: &'a [u64],
}

impl<'a> StateRef<'a> {
    /// The state packed in `words` (bit `i` is fact `i`).
    pub fn new(words: &'a [u64]) -> StateRef<'a> {
        StateRef { words }
    }

    /// The packed words.
    pub fn words(&self) -> &'a [u64] {
        self.words
    }

    /// Whether fact `f` is true.
    #[inline]
    pub fn contains(&self, f: FactId) -> bool {
        let i = f.index();
        (self.words[i >> 6] >> (i & 63)) & 1 == 1
    }

    /// Whether every fact of `facts` is true.
    #[inline]
    pub fn contains_all(&self, facts: &[FactId]) -> bool {
        facts.iter().all(|&f| self.contains(f))
    }

    /// The true facts, in increasing order.
    pub fn facts(&self) -> impl Iterator<Item = FactId> + 'a {
        self.words.iter().enumerate().flat_map(|(wi, &w)| {
            let mut bits = w;
            std::iter::from_fn(move || {
                if bits == 0 {
                    return None;
                }
                let b = bits.trailing_zeros();
                bits &= bits - 1;
                Some(FactId((wi as u32) * 64 + b))
            })
        })
    }

    /// An owned copy.
    pub fn to_owned_state(&self) -> State {
        State {
            words: self.words.to_vec(),
        }
    }
}

/// An owned packed state.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct State {
    words: Vec<u64>,
}

impl State {
    /// The state of a task with `num_facts` facts in which exactly `facts`
    /// are true.
    pub fn from_facts(num_facts: usize, facts: &[FactId]) -> State {
        let mut s = State {
            words: vec![0; words_for(num_facts)],
        };
        for &f in facts {
            s.insert(f);
        }
        s
    }

    /// The initial state of `task`.
    pub fn initial(task: &Task) -> State {
        State::from_facts(task.facts().len(), task.init())
    }

    /// A borrowed view.
    pub fn as_ref(&self) -> StateRef<'_> {
        StateRef::new(&self.words)
    }

    /// The packed words (bit `i` is fact `i`).
    pub fn words(&self) -> &[u64] {
        &self.words
    }

    /// Makes fact `f` true.
    #[inline]
    pub fn insert(&mut self, f: FactId) {
        let i = f.index();
        self.words[i >> 6] |= 1 << (i & 63);
    }

    /// Makes fact `f` false.
    #[inline]
    pub fn remove(&mut self, f: FactId) {
        let i = f.index();
        self.words[i >> 6] &= !(1 << (i & 63));
    }

    /// Whether fact `f` is true.
    #[inline]
    pub fn contains(&self, f: FactId) -> bool {
        self.as_ref().contains(f)
    }
}

/// Writes into `out` the successor of `state` under `op` (which must be
/// applicable), following the semantics in `crate::task`: conditional
/// effects are evaluated in `state`, deletes are applied before adds.
///
/// `out` must have the same length as `state`; it is overwritten.
pub fn apply_into(op: &Operator, state: StateRef<'_>, out: &mut [u64]) {
    out.copy_from_slice(state.words());
    let clear = |out: &mut [u64], f: FactId| {
        let i = f.index();
        out[i >> 6] &= !(1 << (i & 63));
    };
    let set = |out: &mut [u64], f: FactId| {
        let i = f.index();
        out[i >> 6] |= 1 << (i & 63);
    };
    for &f in &op.del {
        clear(out, f);
    }
    for ce in &op.cond_effects {
        if state.contains_all(&ce.condition) {
            for &f in &ce.del {
                clear(out, f);
            }
        }
    }
    for &f in &op.add {
        set(out, f);
    }
    for ce in &op.cond_effects {
        if state.contains_all(&ce.condition) {
            for &f in &ce.add {
                set(out, f);
            }
        }
    }
}

/// The successor of `state` under `op`, as a new state.
pub fn apply(op: &Operator, state: StateRef<'_>) -> State {
    let mut words = vec![0; state.words().len()];
    apply_into(op, state, &mut words);
    State { words }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::ConditionalEffect;

    #[test]
    fn facts_round_trip_through_bits() {
        let facts = [FactId(0), FactId(63), FactId(64), FactId(129)];
        let s = State::from_facts(130, &facts);
        assert_eq!(s.words().len(), 3);
        assert_eq!(s.as_ref().facts().collect::<Vec<_>>(), facts);
        assert!(!s.contains(FactId(1)));
    }

    #[test]
    fn adds_win_over_deletes_and_conditions_read_the_old_state() {
        let op = Operator {
            action: "o".into(),
            args: vec![],
            pre: vec![],
            add: vec![FactId(1)],
            del: vec![FactId(0), FactId(1)],
            cond_effects: vec![ConditionalEffect {
                condition: vec![FactId(0)],
                add: vec![FactId(2)],
                del: vec![],
            }],
            cost: 1,
        };
        let s = State::from_facts(3, &[FactId(0)]);
        let t = apply(&op, s.as_ref());
        assert_eq!(
            t.as_ref().facts().collect::<Vec<_>>(),
            [FactId(1), FactId(2)]
        );
    }
}
