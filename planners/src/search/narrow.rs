//! Per-state costs in as few bytes as their values need, exactly.
//!
//! Per-state search data (g-values, cached heuristic values) lives in flat
//! vectors with one entry per registered state, millions of entries.
//! [`Cost`] is a `u64`, but real g- and h-values are small: a [`CostVec`]
//! stores every entry in 8 bits while all values stored so far are below
//! 255, and widens all entries once to 16 and then to 32 bits when a larger
//! value arrives (a unit-cost search never leaves 8 bits: 1 byte per state
//! instead of 8). The largest value of each width is the *spilled* marker:
//! a value of 2^32 - 1 or more (including `Cost::MAX`, the dead-end marker)
//! is stored as the marker with its full value in a side map keyed by the
//! entry's index, so nothing is ever rounded or clamped: [`CostVec::get`]
//! returns exactly what [`CostVec::set`] was given, for any `u64`.
//!
//! Invariants: an entry is the marker of the current width iff the spill
//! map holds its value; every other entry is its value; widening maps the
//! old marker to the new one.

use rustc_hash::FxHashMap;

use crate::task::Cost;

/// The entries, in the narrowest width that holds every value stored so
/// far (see the module documentation).
#[derive(Clone, Debug)]
enum Entries {
    U8(Vec<u8>),
    U16(Vec<u16>),
    U32(Vec<u32>),
}

/// A vector of costs (see the module documentation).
#[derive(Clone, Debug)]
pub(crate) struct CostVec {
    entries: Entries,
    spills: FxHashMap<usize, Cost>,
}

impl Default for CostVec {
    fn default() -> Self {
        CostVec {
            entries: Entries::U8(Vec::new()),
            spills: FxHashMap::default(),
        }
    }
}

impl CostVec {
    #[inline]
    pub(crate) fn len(&self) -> usize {
        match &self.entries {
            Entries::U8(v) => v.len(),
            Entries::U16(v) => v.len(),
            Entries::U32(v) => v.len(),
        }
    }

    /// Grows or shrinks to `len` entries; new entries are 0.
    pub(crate) fn resize(&mut self, len: usize) {
        if len < self.len() {
            self.spills.retain(|&i, _| i < len);
        }
        match &mut self.entries {
            Entries::U8(v) => v.resize(len, 0),
            Entries::U16(v) => v.resize(len, 0),
            Entries::U32(v) => v.resize(len, 0),
        }
    }

    /// Appends an entry of cost 0.
    #[inline]
    pub(crate) fn push_zero(&mut self) {
        match &mut self.entries {
            Entries::U8(v) => v.push(0),
            Entries::U16(v) => v.push(0),
            Entries::U32(v) => v.push(0),
        }
    }

    #[inline]
    pub(crate) fn get(&self, i: usize) -> Cost {
        let (value, marker) = match &self.entries {
            Entries::U8(v) => (u32::from(v[i]), u32::from(u8::MAX)),
            Entries::U16(v) => (u32::from(v[i]), u32::from(u16::MAX)),
            Entries::U32(v) => (v[i], u32::MAX),
        };
        if value == marker {
            self.spilled(i)
        } else {
            Cost::from(value)
        }
    }

    #[cold]
    fn spilled(&self, i: usize) -> Cost {
        // The module invariant: a marker entry has its value in the map.
        self.spills[&i]
    }

    /// Sets entry `i` (which must exist) to `cost`.
    #[inline]
    pub(crate) fn set(&mut self, i: usize, cost: Cost) {
        // The common case: the value fits and no spill is replaced.
        match &mut self.entries {
            Entries::U8(v) if cost < Cost::from(u8::MAX) && v[i] != u8::MAX => v[i] = cost as u8,
            Entries::U16(v) if cost < Cost::from(u16::MAX) && v[i] != u16::MAX => {
                v[i] = cost as u16
            }
            Entries::U32(v) if cost < Cost::from(u32::MAX) && v[i] != u32::MAX => {
                v[i] = cost as u32
            }
            _ => self.set_cold(i, cost),
        }
    }

    #[cold]
    fn set_cold(&mut self, i: usize, cost: Cost) {
        self.spills.remove(&i);
        if cost >= Cost::from(u32::MAX) {
            self.spills.insert(i, cost);
        } else {
            while cost >= self.marker() {
                self.widen();
            }
        }
        // `cost` is below the marker here, or the marker itself for a spill.
        let raw = cost.min(self.marker());
        match &mut self.entries {
            Entries::U8(v) => v[i] = raw as u8,
            Entries::U16(v) => v[i] = raw as u16,
            Entries::U32(v) => v[i] = raw as u32,
        }
    }

    /// The spilled marker of the current width.
    fn marker(&self) -> Cost {
        match &self.entries {
            Entries::U8(_) => Cost::from(u8::MAX),
            Entries::U16(_) => Cost::from(u16::MAX),
            Entries::U32(_) => Cost::from(u32::MAX),
        }
    }

    /// Doubles the width of every entry, the marker becoming the new one.
    fn widen(&mut self) {
        let wider = match &self.entries {
            Entries::U8(v) => Entries::U16(
                v.iter()
                    .map(|&x| if x == u8::MAX { u16::MAX } else { u16::from(x) })
                    .collect(),
            ),
            Entries::U16(v) => Entries::U32(
                v.iter()
                    .map(|&x| {
                        if x == u16::MAX {
                            u32::MAX
                        } else {
                            u32::from(x)
                        }
                    })
                    .collect(),
            ),
            // 32 bits is the widest; larger values spill instead.
            Entries::U32(_) => return,
        };
        self.entries = wider;
    }

    /// Bytes held (capacity; the map with one control byte per bucket).
    pub(crate) fn memory_bytes(&self) -> usize {
        let entries = match &self.entries {
            Entries::U8(v) => v.capacity(),
            Entries::U16(v) => v.capacity() * 2,
            Entries::U32(v) => v.capacity() * 4,
        };
        entries + self.spills.capacity() * (std::mem::size_of::<(usize, Cost)>() + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn width(c: &CostVec) -> u32 {
        match c.entries {
            Entries::U8(_) => 8,
            Entries::U16(_) => 16,
            Entries::U32(_) => 32,
        }
    }

    #[test]
    fn values_stay_exact_through_every_width_and_spill() {
        let mut c = CostVec::default();
        c.resize(4);
        c.push_zero();
        assert_eq!(c.len(), 5);
        c.set(0, 254);
        c.set(1, Cost::MAX);
        assert_eq!(
            (width(&c), c.get(0), c.get(1), c.get(4)),
            (8, 254, Cost::MAX, 0)
        );
        // 255 is the 8-bit marker, so it needs 16 bits.
        c.set(2, 255);
        assert_eq!(
            (width(&c), c.get(0), c.get(1), c.get(2)),
            (16, 254, Cost::MAX, 255)
        );
        c.set(3, 65_535);
        assert_eq!(width(&c), 32);
        c.set(4, u64::from(u32::MAX) - 1);
        assert_eq!(
            (0..5).map(|i| c.get(i)).collect::<Vec<_>>(),
            [254, Cost::MAX, 255, 65_535, u64::from(u32::MAX) - 1]
        );
        assert_eq!(c.spills.len(), 1);
        // u32::MAX and beyond spill; a spilled entry set to a small value
        // leaves the map.
        c.set(0, u64::from(u32::MAX));
        c.set(2, 1 << 40);
        c.set(1, 7);
        assert_eq!(
            (0..3).map(|i| c.get(i)).collect::<Vec<_>>(),
            [u64::from(u32::MAX), 7, 1 << 40]
        );
        assert_eq!(c.spills.len(), 2);
        c.resize(1);
        assert_eq!(c.spills.len(), 1);
        assert_eq!(c.get(0), u64::from(u32::MAX));
    }

    #[test]
    fn a_spill_in_eight_bits_survives_widening() {
        let mut c = CostVec::default();
        c.resize(2);
        c.set(0, 1 << 33);
        assert_eq!((width(&c), c.get(0)), (8, 1 << 33));
        c.set(1, 1000);
        assert_eq!((width(&c), c.get(0), c.get(1)), (16, 1 << 33, 1000));
        // Replacing the spill by a value that fits frees the marker.
        c.set(0, 3);
        assert_eq!((c.get(0), c.spills.len()), (3, 0));
    }
}
