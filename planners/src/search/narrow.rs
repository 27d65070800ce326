//! Costs kept in 32 bits per state, exactly.
//!
//! Per-state search data (g-values, cached heuristic values) is stored in
//! flat vectors with one entry per registered state, millions of entries.
//! [`Cost`] is a `u64`, but real g- and h-values are small, so each entry
//! keeps a `u32` and a value that does not fit (one of at least 2^32 - 1,
//! including `Cost::MAX`, the dead-end marker) is stored as [`SPILLED`]
//! with the full value in a side map keyed by the entry's index. Nothing is
//! rounded or clamped: [`Spills::widen`] returns exactly what
//! [`Spills::narrow`] was given, for any `u64`.
//!
//! Invariant: the map holds a value for index `i` iff the entry at `i` is
//! [`SPILLED`]; callers pass the entry's previous 32-bit value to
//! [`Spills::narrow`] so that a replaced spill is removed.

use rustc_hash::FxHashMap;

use crate::task::Cost;

/// The 32-bit value of an entry whose cost lives in the spill map.
pub(crate) const SPILLED: u32 = u32::MAX;

/// The spill map of one vector of 32-bit costs (see the module docs).
#[derive(Clone, Debug, Default)]
pub(crate) struct Spills {
    wide: FxHashMap<usize, Cost>,
}

impl Spills {
    /// The 32-bit form of `cost` for the entry at `index`, whose current
    /// 32-bit value is `old` (any value for an entry never written, except
    /// [`SPILLED`]).
    #[inline]
    pub(crate) fn narrow(&mut self, index: usize, old: u32, cost: Cost) -> u32 {
        if old == SPILLED || cost >= Cost::from(SPILLED) {
            self.narrow_cold(index, old, cost)
        } else {
            cost as u32
        }
    }

    #[cold]
    fn narrow_cold(&mut self, index: usize, old: u32, cost: Cost) -> u32 {
        if old == SPILLED {
            self.wide.remove(&index);
        }
        match u32::try_from(cost) {
            Ok(c) if c != SPILLED => c,
            _ => {
                self.wide.insert(index, cost);
                SPILLED
            }
        }
    }

    /// The cost of the entry at `index` whose 32-bit value is `value`.
    #[inline]
    pub(crate) fn widen(&self, index: usize, value: u32) -> Cost {
        if value == SPILLED {
            self.widen_cold(index)
        } else {
            Cost::from(value)
        }
    }

    #[cold]
    fn widen_cold(&self, index: usize) -> Cost {
        // The module invariant: a SPILLED entry has its value in the map.
        self.wide[&index]
    }

    /// Bytes held by the map (capacity, one control byte per bucket).
    pub(crate) fn memory_bytes(&self) -> usize {
        self.wide.capacity() * (std::mem::size_of::<(usize, Cost)>() + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_costs_stay_inline_and_large_ones_round_trip_exactly() {
        let mut s = Spills::default();
        let mut entries = [0u32; 3];
        for (i, cost) in [(0, 7), (1, u64::from(u32::MAX) - 1), (2, 0)] {
            entries[i] = s.narrow(i, entries[i], cost);
            assert_eq!(s.widen(i, entries[i]), cost);
        }
        assert_eq!(entries, [7, u32::MAX - 1, 0]);
        assert!(s.wide.is_empty());
        // u32::MAX itself, a value just above and the dead-end marker spill.
        for (i, cost) in [(0, u64::from(u32::MAX)), (1, 1 << 40), (2, Cost::MAX)] {
            entries[i] = s.narrow(i, entries[i], cost);
            assert_eq!(entries[i], SPILLED);
            assert_eq!(s.widen(i, entries[i]), cost);
        }
        assert_eq!(s.wide.len(), 3);
        // A spilled entry replaced by a small cost leaves the map.
        entries[1] = s.narrow(1, entries[1], 5);
        assert_eq!(entries[1], 5);
        assert_eq!(s.wide.len(), 2);
        assert_eq!(s.widen(0, entries[0]), u64::from(u32::MAX));
        assert_eq!(s.widen(2, entries[2]), Cost::MAX);
        // And one replaced by another large cost keeps only the new one.
        entries[2] = s.narrow(2, entries[2], 1 << 33);
        assert_eq!(s.widen(2, entries[2]), 1 << 33);
        assert_eq!(s.wide.len(), 2);
    }
}
