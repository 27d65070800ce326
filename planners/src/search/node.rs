//! Per-state search information: status, g-value and the edge a state was
//! reached by, in flat vectors indexed by [`StateId`].
//!
//! This is Fast Downward's `SearchSpace`/`SearchNodeInfo`, laid out as
//! three flat vectors: 8-byte edge records (parent, operator), a byte of
//! status, and the g-values in a `super::narrow::CostVec` (one byte per
//! state while every g is below 255, wider only when needed, exact for any
//! `u64` [`Cost`]: g is never clamped), so that a search that registers
//! millions of states allocates a handful of large vectors, not one object
//! per state. The record of a state exists from the moment the registry
//! numbers it; ids are dense, so [`SearchSpace::ensure`] only ever appends.
//!
//! Invariants: `parent`/`op` of a non-initial open or closed state name a
//! registered state and an operator applicable in it whose successor is
//! this state; following parents from any state reaches the initial state
//! (g-values only decrease when a parent is replaced, so the parent graph
//! stays a tree, also with zero-cost operators, since a replacement needs a
//! strictly smaller g).

use super::narrow::CostVec;
use super::registry::StateId;
use crate::task::{Cost, OpId};

/// Where a state is in the search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Status {
    /// Registered, but not reached by the search yet (lazy search registers
    /// a state before deciding what to do with it).
    New,
    Open,
    Closed,
    /// Proved to have no path to a goal; never expanded.
    DeadEnd,
}

/// The edge a state was reached by.
#[derive(Clone, Copy, Debug)]
struct Info {
    parent: u32,
    op: u32,
}

const NONE: u32 = u32::MAX;

const NEW_INFO: Info = Info {
    parent: NONE,
    op: NONE,
};

/// See the module documentation.
#[derive(Clone, Debug, Default)]
pub(super) struct SearchSpace {
    info: Vec<Info>,
    status: Vec<Status>,
    g: CostVec,
}

impl SearchSpace {
    pub(super) fn new() -> SearchSpace {
        SearchSpace::default()
    }

    /// Makes room for `id` (states are registered in id order, so this
    /// appends at most the missing records, as `New`).
    #[inline(always)]
    pub(super) fn ensure(&mut self, id: StateId) {
        if id.index() == self.info.len() {
            // The common case: the registry has just numbered a new state.
            self.info.push(NEW_INFO);
            self.status.push(Status::New);
            self.g.push_zero();
        } else if id.index() > self.info.len() {
            self.fill_to(id);
        }
    }

    #[cold]
    fn fill_to(&mut self, id: StateId) {
        self.info.resize(id.index() + 1, NEW_INFO);
        self.status.resize(id.index() + 1, Status::New);
        self.g.resize(id.index() + 1);
    }

    #[inline]
    pub(super) fn status(&self, id: StateId) -> Status {
        self.status[id.index()]
    }

    #[inline]
    pub(super) fn set_status(&mut self, id: StateId, status: Status) {
        self.status[id.index()] = status;
    }

    #[inline]
    pub(super) fn g(&self, id: StateId) -> Cost {
        self.g.get(id.index())
    }

    /// Opens the initial state: g = 0, no parent.
    pub(super) fn open_initial(&mut self, id: StateId) {
        self.ensure(id);
        self.info[id.index()] = NEW_INFO;
        self.g.set(id.index(), 0);
        self.status[id.index()] = Status::Open;
    }

    /// Records that `id` is reached from `parent` by `op` with path cost
    /// `g`, and marks it open (this also reopens a closed state).
    #[inline]
    pub(super) fn open(&mut self, id: StateId, parent: StateId, op: OpId, g: Cost) {
        self.set_parent(id, parent, op, g);
        self.status[id.index()] = Status::Open;
    }

    /// Replaces the edge `id` was reached by, keeping its status (Fast
    /// Downward's `update_parent`, used when closed states are not
    /// reopened).
    #[inline]
    pub(super) fn set_parent(&mut self, id: StateId, parent: StateId, op: OpId, g: Cost) {
        self.info[id.index()] = Info {
            parent: parent.0,
            op: op.0,
        };
        self.g.set(id.index(), g);
    }

    /// The operators on the path from the initial state to `id`, in order.
    pub(super) fn path_to(&self, id: StateId) -> Vec<OpId> {
        let mut ops = Vec::new();
        let mut cur = id.index();
        // The parent graph is a tree rooted at the initial state (module
        // invariant); the length bound guards against a bug looping forever.
        while self.info[cur].parent != NONE && ops.len() <= self.info.len() {
            ops.push(OpId(self.info[cur].op));
            cur = self.info[cur].parent as usize;
        }
        ops.reverse();
        ops
    }

    pub(super) fn memory_bytes(&self) -> usize {
        self.info.capacity() * std::mem::size_of::<Info>()
            + self.status.capacity() * std::mem::size_of::<Status>()
            + self.g.memory_bytes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_follows_parents_back_to_the_initial_state() {
        let mut s = SearchSpace::new();
        s.open_initial(StateId(0));
        s.ensure(StateId(2));
        s.open(StateId(1), StateId(0), OpId(7), 1);
        s.open(StateId(2), StateId(1), OpId(3), 2);
        assert_eq!(s.path_to(StateId(2)), [OpId(7), OpId(3)]);
        assert_eq!(s.path_to(StateId(0)), []);
        // A cheaper parent replaces the edge but keeps the status.
        s.set_status(StateId(2), Status::Closed);
        s.set_parent(StateId(2), StateId(0), OpId(9), 1);
        assert_eq!(s.status(StateId(2)), Status::Closed);
        assert_eq!(s.g(StateId(2)), 1);
        assert_eq!(s.path_to(StateId(2)), [OpId(9)]);
    }

    #[test]
    fn g_values_beyond_32_bits_are_kept_exactly() {
        assert_eq!(std::mem::size_of::<Info>(), 8);
        let mut s = SearchSpace::new();
        s.open_initial(StateId(0));
        s.ensure(StateId(2));
        let big = (1u64 << 32) + 3;
        s.open(StateId(1), StateId(0), OpId(0), big);
        s.open(StateId(2), StateId(1), OpId(1), Cost::MAX);
        assert_eq!(s.g(StateId(0)), 0);
        assert_eq!(s.g(StateId(1)), big);
        assert_eq!(s.g(StateId(2)), Cost::MAX);
        // A cheaper path that fits in 32 bits replaces the spilled value.
        s.set_parent(StateId(2), StateId(0), OpId(2), u64::from(u32::MAX) - 1);
        assert_eq!(s.g(StateId(2)), u64::from(u32::MAX) - 1);
        assert_eq!(s.g(StateId(1)), big);
        assert_eq!(s.path_to(StateId(2)), [OpId(2)]);
    }
}
