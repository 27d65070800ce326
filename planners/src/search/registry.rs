//! The state registry: every state a search has seen, stored once.
//!
//! States are packed bit vectors (`crate::state`) of a fixed number of
//! words. The registry owns them in one contiguous arena (state `i` is
//! `arena[i * words .. (i + 1) * words]`) and numbers them densely with
//! [`StateId`]s in insertion order, so that per-state search data can live
//! in flat vectors indexed by id.
//!
//! Duplicate detection uses an open-addressing hash table with linear
//! probing whose slots hold a state id and 32 bits of the state's hash: a
//! probe compares the stored hash first and touches the arena only on a
//! hash match, so a lookup usually costs one cache miss in the table and one
//! in the arena. Hashing reads the raw words (`rustc_hash`'s Fx hash,
//! spread over the table by a Fibonacci multiplication); this is sound
//! because `crate::state` guarantees that unused bits are zero.
//!
//! Invariants: the table's length is a power of two and at most 3/4 full;
//! every id in the table is `< len()`; no two registered states are equal.

use std::hash::Hasher;

use rustc_hash::FxHasher;

use crate::state::StateRef;

/// Dense index of a registered state, in registration order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct StateId(pub u32);

impl StateId {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// One hash-table slot: `id == EMPTY` marks a free slot.
#[derive(Clone, Copy)]
struct Slot {
    id: u32,
    hash: u32,
}

const EMPTY: u32 = u32::MAX;
const EMPTY_SLOT: Slot = Slot { id: EMPTY, hash: 0 };

/// The set of registered states (see the module documentation).
pub struct StateRegistry {
    words: usize,
    arena: Vec<u64>,
    len: usize,
    table: Vec<Slot>,
    /// `64 - log2(table.len())`: the shift that maps a 64-bit hash to a slot.
    shift: u32,
}

/// Error returned when more states are registered than a [`StateId`] can
/// number (about four billion).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("too many states for the state registry")]
pub struct RegistryFull;

/// Word-wise equality; states are a few words long, where a loop beats a
/// `memcmp` call.
#[inline]
fn same_words(a: &[u64], b: &[u64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x == y)
}

fn hash_words(words: &[u64]) -> u64 {
    let mut h = FxHasher::default();
    for &w in words {
        h.write_u64(w);
    }
    // Fibonacci hashing: the high bits of the product depend on every bit
    // of the Fx hash, so taking the top bits as the slot index spreads
    // states that differ in few bits.
    h.finish().wrapping_mul(0x9E37_79B9_7F4A_7C15)
}

impl StateRegistry {
    /// An empty registry for states of `words` 64-bit words.
    pub fn new(words: usize) -> StateRegistry {
        let initial = 1024;
        StateRegistry {
            words,
            arena: Vec::new(),
            len: 0,
            table: vec![EMPTY_SLOT; initial],
            shift: 64 - initial.trailing_zeros(),
        }
    }

    /// Number of words of each state.
    pub fn words_per_state(&self) -> usize {
        self.words
    }

    /// Number of registered states.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The state registered as `id`.
    #[inline]
    pub fn get(&self, id: StateId) -> StateRef<'_> {
        let start = id.index() * self.words;
        StateRef::new(&self.arena[start..start + self.words])
    }

    /// The id of `state`, if it is registered.
    pub fn lookup(&self, state: &[u64]) -> Option<StateId> {
        debug_assert_eq!(state.len(), self.words);
        let hash = hash_words(state);
        let tag = (hash >> 32) as u32;
        let mask = self.table.len() - 1;
        let mut i = (hash >> self.shift) as usize;
        loop {
            let slot = self.table[i];
            if slot.id == EMPTY {
                return None;
            }
            if slot.hash == tag && same_words(self.words_of(slot.id), state) {
                return Some(StateId(slot.id));
            }
            i = (i + 1) & mask;
        }
    }

    /// Registers `state` if it is new. Returns its id and whether it was
    /// new.
    pub fn insert(&mut self, state: &[u64]) -> Result<(StateId, bool), RegistryFull> {
        debug_assert_eq!(state.len(), self.words);
        let hash = hash_words(state);
        let tag = (hash >> 32) as u32;
        let mask = self.table.len() - 1;
        let mut i = (hash >> self.shift) as usize;
        loop {
            let slot = self.table[i];
            if slot.id == EMPTY {
                break;
            }
            if slot.hash == tag && same_words(self.words_of(slot.id), state) {
                return Ok((StateId(slot.id), false));
            }
            i = (i + 1) & mask;
        }
        if self.len >= EMPTY as usize {
            return Err(RegistryFull);
        }
        let id = self.len as u32;
        // States are a few words: a loop beats a `memmove` call.
        for &w in state {
            self.arena.push(w);
        }
        self.len += 1;
        self.table[i] = Slot { id, hash: tag };
        if self.len * 4 > self.table.len() * 3 {
            self.grow();
        }
        Ok((StateId(id), true))
    }

    /// Bytes held by the arena and the table (capacity, not just use).
    pub fn memory_bytes(&self) -> usize {
        self.arena.capacity() * std::mem::size_of::<u64>()
            + self.table.capacity() * std::mem::size_of::<Slot>()
    }

    fn words_of(&self, id: u32) -> &[u64] {
        let start = id as usize * self.words;
        &self.arena[start..start + self.words]
    }

    /// Doubles the table and reinserts every state. The full hash is
    /// recomputed from the arena because slots keep only 32 of its bits.
    fn grow(&mut self) {
        let size = self.table.len() * 2;
        self.table = vec![EMPTY_SLOT; size];
        self.shift = 64 - size.trailing_zeros();
        let mask = size - 1;
        for id in 0..self.len as u32 {
            let hash = hash_words(self.words_of(id));
            let mut i = (hash >> self.shift) as usize;
            while self.table[i].id != EMPTY {
                i = (i + 1) & mask;
            }
            self.table[i] = Slot {
                id,
                hash: (hash >> 32) as u32,
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_states_get_one_id() {
        let mut r = StateRegistry::new(2);
        assert_eq!(r.insert(&[1, 2]), Ok((StateId(0), true)));
        assert_eq!(r.insert(&[2, 1]), Ok((StateId(1), true)));
        assert_eq!(r.insert(&[1, 2]), Ok((StateId(0), false)));
        assert_eq!(r.len(), 2);
        assert_eq!(r.get(StateId(1)).words(), &[2, 1]);
        assert_eq!(r.lookup(&[2, 1]), Some(StateId(1)));
        assert_eq!(r.lookup(&[3, 3]), None);
    }

    #[test]
    fn survives_growth() {
        let mut r = StateRegistry::new(1);
        for i in 0..10_000u64 {
            assert_eq!(r.insert(&[i * 7919]), Ok((StateId(i as u32), true)));
        }
        for i in 0..10_000u64 {
            assert_eq!(r.lookup(&[i * 7919]), Some(StateId(i as u32)));
            assert_eq!(r.get(StateId(i as u32)).words(), &[i * 7919]);
        }
        assert_eq!(r.lookup(&[1]), None);
        assert!(r.table.len() * 3 >= r.len() * 4);
    }

    #[test]
    fn zero_word_states_are_all_the_same_state() {
        let mut r = StateRegistry::new(0);
        assert_eq!(r.insert(&[]), Ok((StateId(0), true)));
        assert_eq!(r.insert(&[]), Ok((StateId(0), false)));
        assert!(r.get(StateId(0)).words().is_empty());
    }
}
