//! The state registry: every state a search has seen, stored once.
//!
//! States are packed bit vectors (`crate::state`) of a fixed number of
//! words. The registry owns them in one contiguous arena (state `i` is
//! `arena[i * words .. (i + 1) * words]`) and numbers them densely with
//! [`StateId`]s in insertion order, so that per-state search data can live
//! in flat vectors indexed by id.
//!
//! Duplicate detection uses an open-addressing hash table of 64-byte
//! groups, one cache line each, probed group after group (linear probing on
//! groups). A group holds 12 slots: 12 one-byte tags and 12 four-byte state
//! ids. A tag is 8 bits of the state's hash taken from below the bits that
//! choose the group (never 0, which marks a free slot), so a probe compares
//! the 12 tags at once (SWAR on one 128-bit word, in the manner of
//! hashbrown's SwissTable groups) and touches the arena only for a tag
//! match: a lookup usually costs one cache miss in the table and one in the
//! arena, and a slot costs 16/3 bytes instead of the 8 of an (id, 32-bit
//! hash) pair. Hashing reads the raw words (`rustc_hash`'s Fx hash, spread
//! over the table by a Fibonacci multiplication); this is sound because
//! `crate::state` guarantees that unused bits are zero.
//!
//! Growth frees the table, allocates one twice its size and rebuilds it
//! from the arena (ids are dense, `0..len()`, and slots keep too few hash
//! bits to move them without rehashing), so two tables never coexist: the
//! peak is the new table, not one and a half of it.
//!
//! Invariants: the number of groups is a power of two and at most 3/4 of
//! the slots are used, so every probe sequence ends at a group with a free
//! slot; a slot is free iff its tag is 0; every id in the table is
//! `< len()`; no two registered states are equal. States are never removed,
//! so a state sits in the first free slot its probe sequence met when it
//! was inserted, and a lookup may stop at the first group with a free slot.

use std::hash::Hasher;

use rustc_hash::FxHasher;

use crate::state::StateRef;

pub use crate::state::StateId;

/// Slots per group: 12 tags and 12 ids fill a 64-byte cache line.
const LANES: usize = 12;

/// Bit `i` set for every lane `i`.
const ALL_LANES: u32 = (1 << LANES) - 1;

/// Twelve slots in one cache line. Lane `i` is the tag in byte `i` of
/// `tags` (little-endian: byte `i % 8` of word `i / 8`) and `ids[i]`; a tag
/// of 0 marks a free lane. Bytes `LANES..16` are padding, always 0, there
/// so that the tags load as one 16-byte vector; lane masks leave them out.
#[derive(Clone, Copy)]
#[repr(C, align(64))]
struct Group {
    tags: [u64; 2],
    ids: [u32; LANES],
}

const EMPTY_GROUP: Group = Group {
    tags: [0; 2],
    ids: [0; LANES],
};

/// Groups of a new registry (8 KB, as many slots as a small task needs).
const INITIAL_GROUPS: usize = 128;

impl Group {
    /// Bit `i` set iff lane `i` holds `tag` (0: iff lane `i` is free).
    #[inline]
    fn lanes_with(&self, tag: u8) -> u32 {
        lanes_with(self.tags, tag)
    }

    #[inline]
    fn first_free(&self) -> Option<usize> {
        let free = self.lanes_with(0);
        (free != 0).then(|| free.trailing_zeros() as usize)
    }

    /// Fills free lane `lane`.
    #[inline]
    fn set(&mut self, lane: usize, tag: u8, id: u32) {
        debug_assert!(tag != 0 && self.lanes_with(0) & (1 << lane) != 0);
        self.tags[lane / 8] |= u64::from(tag) << (8 * (lane % 8));
        self.ids[lane] = id;
    }
}

/// SSE2 (part of every x86-64 CPU): one 16-byte compare and a move-mask,
/// as hashbrown's SwissTable groups do.
#[cfg(target_arch = "x86_64")]
#[inline]
fn lanes_with(tags: [u64; 2], tag: u8) -> u32 {
    use std::arch::x86_64::{_mm_cmpeq_epi8, _mm_movemask_epi8, _mm_set1_epi8, _mm_set_epi64x};
    // SAFETY: these intrinsics only need SSE2, which every x86-64 CPU has
    // (the target enables it); they read no memory but their arguments.
    let mask = unsafe {
        let v = _mm_set_epi64x(tags[1] as i64, tags[0] as i64);
        _mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_set1_epi8(tag as i8)))
    };
    mask as u32 & ALL_LANES
}

#[cfg(not(target_arch = "x86_64"))]
#[inline]
fn lanes_with(tags: [u64; 2], tag: u8) -> u32 {
    lanes_with_swar(tags, tag)
}

/// The same without SIMD, eight bytes per word at a time ("SIMD within a
/// register"): the bytes of `tags ^ broadcast(tag)` that are zero.
#[cfg_attr(all(target_arch = "x86_64", not(test)), allow(dead_code))]
fn lanes_with_swar(tags: [u64; 2], tag: u8) -> u32 {
    const LOW7: u64 = 0x7F7F_7F7F_7F7F_7F7F;
    const ONES: u64 = 0x0101_0101_0101_0101;
    let word_mask = |w: u64| -> u32 {
        let x = w ^ (ONES * u64::from(tag));
        // High bit of each zero byte, exactly: adding 0x7F to a byte's low
        // seven bits never carries into the next byte (the shorter
        // `(x - ONES) & !x` borrows and also marks a 0x01 above a 0x00).
        let zero = !(((x & LOW7).wrapping_add(LOW7)) | x | LOW7);
        // Gather the eight high bits into one byte.
        (((zero >> 7).wrapping_mul(0x0102_0408_1020_4080)) >> 56) as u32
    };
    (word_mask(tags[0]) | (word_mask(tags[1]) << 8)) & ALL_LANES
}

/// Where a probe for a state ended.
enum Probe {
    /// The state is registered under this id.
    Found(u32),
    /// The state is not registered; this free slot is where it goes.
    Free { group: usize, lane: usize },
}

/// The set of registered states (see the module documentation).
pub(super) struct StateRegistry {
    words: usize,
    arena: Vec<u64>,
    len: usize,
    groups: Vec<Group>,
    /// `64 - log2(groups.len())`: the shift that maps a 64-bit hash to its
    /// first group; the tag is the 8 bits below those.
    shift: u32,
}

/// Error returned when more states are registered than a [`StateId`] can
/// number (about four billion).
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("too many states for the state registry")]
pub(super) struct RegistryFull;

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
    // of the Fx hash, so taking the top bits as the group index (and the
    // next 8 as the tag) spreads states that differ in few bits.
    h.finish().wrapping_mul(0x9E37_79B9_7F4A_7C15)
}

/// The first group and the tag of `hash` in a table of `64 - shift` index
/// bits. The tag comes from the 8 bits below the index bits: the next best
/// mixed ones, and independent of the group, so states sharing a group
/// rarely share a tag. Tag 0 means free, so 0 becomes 1.
#[inline]
fn split(hash: u64, shift: u32) -> (usize, u8) {
    let group = (hash >> shift) as usize;
    let tag = (hash >> (shift - 8)) as u8;
    (group, tag | u8::from(tag == 0))
}

impl StateRegistry {
    /// An empty registry for states of `words` 64-bit words.
    pub(super) fn new(words: usize) -> StateRegistry {
        StateRegistry {
            words,
            arena: Vec::new(),
            len: 0,
            groups: vec![EMPTY_GROUP; INITIAL_GROUPS],
            shift: 64 - INITIAL_GROUPS.trailing_zeros(),
        }
    }

    /// Number of registered states.
    pub(super) fn len(&self) -> usize {
        self.len
    }

    /// The state registered as `id`.
    #[inline]
    pub(super) fn get(&self, id: StateId) -> StateRef<'_> {
        StateRef::new(self.words_of(id.0))
    }

    /// The id of `state`, if it is registered.
    #[cfg(test)]
    pub(super) fn lookup(&self, state: &[u64]) -> Option<StateId> {
        debug_assert_eq!(state.len(), self.words);
        let (group, tag) = split(hash_words(state), self.shift);
        match self.probe(state, group, tag) {
            Probe::Found(id) => Some(StateId(id)),
            Probe::Free { .. } => None,
        }
    }

    /// Registers `state` if it is new. Returns its id and whether it was
    /// new.
    pub(super) fn insert(&mut self, state: &[u64]) -> Result<(StateId, bool), RegistryFull> {
        debug_assert_eq!(state.len(), self.words);
        let (group, tag) = split(hash_words(state), self.shift);
        let (group, lane) = match self.probe(state, group, tag) {
            Probe::Found(id) => return Ok((StateId(id), false)),
            Probe::Free { group, lane } => (group, lane),
        };
        // Search data uses `u32::MAX` as "no state", so it is never an id.
        if self.len >= u32::MAX as usize {
            return Err(RegistryFull);
        }
        let id = self.len as u32;
        // States are a few words: a loop beats a `memmove` call.
        for &w in state {
            self.arena.push(w);
        }
        self.len += 1;
        self.groups[group].set(lane, tag, id);
        if self.len * 4 > self.groups.len() * LANES * 3 {
            self.grow();
        }
        Ok((StateId(id), true))
    }

    /// Bytes held by the arena and the table (capacity, not just use).
    pub(super) fn memory_bytes(&self) -> usize {
        self.arena.capacity() * std::mem::size_of::<u64>()
            + self.groups.capacity() * std::mem::size_of::<Group>()
    }

    #[inline]
    fn words_of(&self, id: u32) -> &[u64] {
        let start = id as usize * self.words;
        &self.arena[start..start + self.words]
    }

    /// Follows the probe sequence of `state` from `group`: the state's id,
    /// or the first free slot (see the module invariants for why a group
    /// with a free slot ends the search).
    #[inline(always)]
    fn probe(&self, state: &[u64], mut group: usize, tag: u8) -> Probe {
        let mask = self.groups.len() - 1;
        loop {
            let g = &self.groups[group];
            let mut hits = g.lanes_with(tag);
            while hits != 0 {
                let id = g.ids[hits.trailing_zeros() as usize];
                if same_words(self.words_of(id), state) {
                    return Probe::Found(id);
                }
                hits &= hits - 1;
            }
            if let Some(lane) = g.first_free() {
                return Probe::Free { group, lane };
            }
            group = (group + 1) & mask;
        }
    }

    /// Doubles the table and reinserts every state in id order, hashing it
    /// again from the arena (slots keep only 8 bits of the hash), so the
    /// old slots are not needed: the old block is freed before the new one
    /// is allocated and the two never coexist. (Reallocating would not
    /// avoid that: the standard allocator reallocates a block aligned to
    /// more than 16 bytes by allocating, copying and freeing.)
    fn grow(&mut self) {
        let size = self.groups.len() * 2;
        drop(std::mem::take(&mut self.groups));
        self.groups = vec![EMPTY_GROUP; size];
        self.shift -= 1;
        let mask = size - 1;
        let words = self.words;
        for id in 0..self.len as u32 {
            let start = id as usize * words;
            let (mut group, tag) = split(hash_words(&self.arena[start..start + words]), self.shift);
            loop {
                let g = &mut self.groups[group];
                if let Some(lane) = g.first_free() {
                    g.set(lane, tag, id);
                    break;
                }
                group = (group + 1) & mask;
            }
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
        // 10 000 states need 13 334 slots: 1024 groups of 12 hold only
        // 12 288, so the table has 2048 groups.
        assert_eq!(r.groups.len(), 2048);
        for i in 0..10_000u64 {
            assert_eq!(r.lookup(&[i * 7919]), Some(StateId(i as u32)));
            assert_eq!(r.get(StateId(i as u32)).words(), &[i * 7919]);
        }
        assert_eq!(r.lookup(&[1]), None);
        assert!(r.groups.len() * LANES * 3 >= r.len() * 4);
    }

    #[test]
    fn zero_word_states_are_all_the_same_state() {
        let mut r = StateRegistry::new(0);
        assert_eq!(r.insert(&[]), Ok((StateId(0), true)));
        assert_eq!(r.insert(&[]), Ok((StateId(0), false)));
        assert!(r.get(StateId(0)).words().is_empty());
    }

    #[test]
    fn lanes_with_marks_exactly_the_lanes_of_a_tag() {
        let mut g = EMPTY_GROUP;
        assert_eq!(g.first_free(), Some(0));
        assert_eq!(g.lanes_with(0), ALL_LANES);
        // Lanes 0..9 get tags 01 -- 02 01 80 ff 01 7f 01, lane 1 stays
        // free. Looking for 01, lane 1 is a 0x01 byte (00 ^ 01) above a
        // zero byte (lane 0 matches): the borrow of the shorter SWAR trick
        // would mark it, the exact version must not.
        for (lane, tag) in [
            (0, 1),
            (2, 2),
            (3, 1),
            (4, 0x80),
            (5, 0xFF),
            (6, 1),
            (7, 0x7F),
            (8, 1),
        ] {
            g.set(lane, tag, lane as u32 * 10);
        }
        assert_eq!(g.lanes_with(1), 0b1_0100_1001);
        assert_eq!(g.lanes_with(0x80), 0b1_0000);
        assert_eq!(g.lanes_with(0xFF), 0b10_0000);
        assert_eq!(g.lanes_with(0), ALL_LANES & !0b1_1111_1101);
        assert_eq!(g.lanes_with(3), 0);
        assert_eq!(g.first_free(), Some(1));
        assert_eq!(g.ids[8], 80);
        // The padding bytes are 0 but are no free lane.
        for lane in [1, 9, 10, 11] {
            g.set(lane, 0x42, 0);
        }
        assert_eq!(g.first_free(), None);
        assert_eq!(g.lanes_with(0x42), 0b1110_0000_0010);
        // The portable version agrees with the one in use, tag by tag.
        for tag in 0..=255u8 {
            assert_eq!(lanes_with_swar(g.tags, tag), g.lanes_with(tag), "{tag}");
        }
        // Lane 1 holds 01 above the free lane 0: only the free lanes.
        let mut free = EMPTY_GROUP;
        free.set(1, 0x01, 0);
        assert_eq!(lanes_with_swar(free.tags, 0), ALL_LANES & !0b10);
    }

    /// One-word states `[x]` for x = 0, 1, 2, ... whose first group in a
    /// new registry is `group` and, if given, whose tag is `tag`.
    fn colliding(group: usize, tag: Option<u8>, n: usize) -> Vec<u64> {
        let shift = 64 - INITIAL_GROUPS.trailing_zeros();
        (0u64..)
            .filter(|&x| {
                let (g, t) = split(hash_words(&[x]), shift);
                g == group && tag.is_none_or(|tag| t == tag)
            })
            .take(n)
            .collect()
    }

    #[test]
    fn states_with_equal_tags_in_one_group_stay_apart() {
        let (group, tag) = split(hash_words(&[0]), 64 - INITIAL_GROUPS.trailing_zeros());
        // Three states with the group and tag of [0]; the third is never
        // inserted and must not be found although its tag matches twice.
        let same = colliding(group, Some(tag), 3);
        assert_eq!(same[0], 0);
        let mut r = StateRegistry::new(1);
        assert_eq!(r.insert(&[same[0]]), Ok((StateId(0), true)));
        assert_eq!(r.insert(&[same[1]]), Ok((StateId(1), true)));
        assert_eq!(r.groups[group].lanes_with(tag).count_ones(), 2);
        assert_eq!(r.lookup(&[same[0]]), Some(StateId(0)));
        assert_eq!(r.lookup(&[same[1]]), Some(StateId(1)));
        assert_eq!(r.lookup(&[same[2]]), None);
        assert_eq!(r.insert(&[same[1]]), Ok((StateId(1), false)));
    }

    #[test]
    fn a_full_group_spills_into_the_next_and_growth_keeps_every_state() {
        // 13 states whose first group is the last one: the 13th wraps
        // around into group 0.
        let last = INITIAL_GROUPS - 1;
        let crowd = colliding(last, None, LANES + 1);
        let mut r = StateRegistry::new(1);
        for (i, &x) in crowd.iter().enumerate() {
            assert_eq!(r.insert(&[x]), Ok((StateId(i as u32), true)));
        }
        assert_eq!(r.groups[last].first_free(), None);
        assert_eq!(r.groups[0].ids[0], LANES as u32);
        assert_eq!(r.groups[0].first_free(), Some(1));
        for (i, &x) in crowd.iter().enumerate() {
            assert_eq!(r.lookup(&[x]), Some(StateId(i as u32)));
        }
        // Grow past the first doubling (128 groups, 1536 slots, hold 1152
        // states) and check the crowd again.
        let extra: Vec<u64> = (1u64 << 40..).take(1200).collect();
        for &x in &extra {
            r.insert(&[x]).unwrap();
        }
        assert_eq!(r.groups.len(), 2 * INITIAL_GROUPS);
        for (i, &x) in crowd.iter().chain(&extra).enumerate() {
            assert_eq!(r.lookup(&[x]), Some(StateId(i as u32)));
        }
        assert_eq!(r.len(), LANES + 1 + 1200);
    }
}
