//! Arms on a shared rail: they keep their left-to-right order and never
//! stand over one zone at once.
//!
//! A [`Rail`] is a ceiling track over every zone, in the zones' order (the
//! order of the file, left to right). The arms declared on it (`rail =
//! "main"` in a scenario) hang on it in the order of the file: the first is
//! the leftmost. An arm on a rail is over exactly one zone at every time
//! step; in a time step in which it acts, that is the zone it works in, and
//! otherwise it is anywhere that keeps the order (an idle arm moves aside).
//! Without travel, moving along the rail is free and takes no time step.
//!
//! The rule, for the arms `a0 < a1 < ... < a(m-1)` of one rail at positions
//! `p0, p1, ...`: `p0 < p1 < ... < p(m-1)` at every time step (strictly:
//! two arms of a rail are never over one zone). Arms on different rails, or
//! on none (each arm on its own track, the default), are not constrained.
//!
//! Consequences the model relies on:
//! - the `k`-th arm of `m` on a rail can only ever be over zones `k` to
//!   `zones - m + k`; [`crate::world::Workspace::with_rails`] refuses a
//!   reach outside that range, so every single action is possible on its
//!   own, and every valid plan has a schedule that keeps the rule (one
//!   action per time step, if need be);
//! - when the positions of two consecutive time steps are both strictly
//!   ordered, every arm moving straight from its old position to its new
//!   one at the same pace keeps the order at every moment in between
//!   (a convex combination of two increasing sequences is increasing), which
//!   is what the window's animation does.
//!
//! [`place`] answers whether a time step's working arms leave room for the
//! others, and where everyone stands.

use crate::world::{ArmId, Operation, Workspace, ZoneId};

/// A rail as a scenario declares it: its name, and its arms left to right
/// with their start zones (`None`: derived).
pub type RailSpec = (String, Vec<(ArmId, Option<ZoneId>)>);

/// A shared rail and the arms on it.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Rail {
    /// The rail's name in the scenario file (`rail = "main"`).
    pub name: String,
    /// The arms on the rail, left to right.
    pub arms: Vec<ArmId>,
    /// `start[k]`: the zone arm `arms[k]` is over at the start, strictly
    /// increasing.
    pub start: Vec<ZoneId>,
}

/// Why the rails of a workspace are refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum RailError {
    /// More arms on one rail than there are zones for them to stand over.
    #[error("rail {rail} carries {arms} arms but there are only {zones} zones; arms on one rail are never over one zone at once")]
    TooManyArms {
        /// The rail's name.
        rail: String,
        /// How many arms it carries.
        arms: usize,
        /// How many zones the workspace has.
        zones: usize,
    },
    #[error("arms {left} and {right} on rail {rail} start out of order: {left} comes first on the rail (it is declared first) and must start left of {right}, but it starts at {left_zone} and {right} at {right_zone}")]
    /// Two arms of a rail start in the opposite order to the rail's.
    OutOfOrder {
        /// The rail's name.
        rail: String,
        /// The arm declared first, which must stand further left.
        left: String,
        /// Where that arm starts.
        left_zone: String,
        /// The arm declared after it.
        right: String,
        /// Where that arm starts.
        right_zone: String,
    },
    #[error("arm {arm} on rail {rail} reaches {zone}, but it can never be over it: {left} arm(s) of the rail hang left of it and {right} right of it, and {zone} has {zones_left} zone(s) left of it and {zones_right} right of it")]
    /// An arm reaches a zone that its neighbours on the rail never let it
    /// stand over.
    ReachBlocked {
        /// The rail's name.
        rail: String,
        /// The arm whose reach is refused.
        arm: String,
        /// The zone it can never be over.
        zone: String,
        /// How many arms of the rail come before it.
        left: usize,
        /// How many come after it.
        right: usize,
        /// How many zones lie left of `zone`.
        zones_left: usize,
        /// How many lie right of it.
        zones_right: usize,
    },
    /// The arm of this name has a starting position but is on no rail and
    /// does not travel.
    #[error("arm {0} has a `position` but neither a `rail` nor `travel`; only arms on a rail or arms that travel have a position")]
    PositionWithoutRail(String),
}

/// Where the arms of a rail stand in one time step, given the arms that
/// work (`fixed[k]`: the zone arm `k` of the rail works in, if it works)
/// and where each stood before (`previous[k]`), over `zones` zones.
///
/// Returns `None` when no strictly increasing positions agree with the
/// working arms. Otherwise idle arms stay where they were when they can,
/// and move aside by as little as the order needs.
pub fn place(fixed: &[Option<usize>], previous: &[usize], zones: usize) -> Option<Vec<usize>> {
    let m = fixed.len();
    if m == 0 {
        return Some(Vec::new());
    }
    if m > zones {
        return None;
    }
    // lo[k], hi[k]: the leftmost and rightmost positions of arm k that leave
    // room for the arms on either side.
    let mut lo = vec![0usize; m];
    for k in 0..m {
        let least = if k == 0 { 0 } else { lo[k - 1] + 1 };
        lo[k] = match fixed[k] {
            Some(z) if z < least => return None,
            Some(z) => z,
            None => least,
        };
    }
    let mut hi = vec![0usize; m];
    for k in (0..m).rev() {
        let most = if k + 1 == m {
            zones - 1
        } else {
            hi[k + 1].checked_sub(1)?
        };
        hi[k] = match fixed[k] {
            Some(z) if z > most => return None,
            Some(z) => z,
            None => most,
        };
    }
    if (0..m).any(|k| lo[k] > hi[k]) {
        return None;
    }
    let mut out: Vec<usize> = Vec::with_capacity(m);
    for k in 0..m {
        let wish = previous
            .get(k)
            .copied()
            .unwrap_or(lo[k])
            .clamp(lo[k], hi[k]);
        let p = match out.last() {
            Some(&before) => wish.max(before + 1),
            None => wish,
        };
        out.push(p);
    }
    Some(out)
}

/// Whether the arms of a rail, acting in the zones `fixed` says, leave room
/// for all of them on `zones` zones.
pub fn allows(fixed: &[Option<usize>], zones: usize) -> bool {
    place(fixed, &[], zones).is_some()
}

/// Whether the operations `ops`, acting in one time step, keep the rule on
/// every rail of `ws` (arms not on a rail are not constrained). Rails whose
/// arms travel are left out: their positions are state, and a plan's
/// partial order keeps them in order (a move into a zone waits for the
/// rail's arm leaving it, [`crate::execution::schedule::effects_in`]).
pub fn step_allowed<'a>(ws: &Workspace, ops: impl IntoIterator<Item = &'a Operation>) -> bool {
    if ws.rails().is_empty() {
        return true;
    }
    let mut fixed: Vec<Vec<Option<usize>>> = ws
        .rails()
        .iter()
        .map(|r| vec![None; r.arms.len()])
        .collect();
    for op in ops {
        if let Some((r, k)) = ws.rail_of(op.arm()) {
            fixed[r][k] = Some(op.zone().index());
        }
    }
    fixed
        .iter()
        .enumerate()
        .all(|(r, f)| ws.rail_travels(r) || allows(f, ws.zones().len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn working_arms_must_keep_their_order_and_leave_room() {
        // Two arms, three zones.
        assert_eq!(place(&[Some(0), Some(2)], &[0, 1], 3), Some(vec![0, 2]));
        assert_eq!(place(&[Some(2), Some(0)], &[0, 1], 3), None, "crossed");
        assert_eq!(place(&[Some(1), Some(1)], &[0, 1], 3), None, "one zone");
        // The left arm works at the right end: no room for the right one.
        assert_eq!(place(&[Some(2), None], &[0, 1], 3), None);
        // Three arms, three zones: each has exactly one place.
        assert_eq!(
            place(&[None, Some(1), None], &[0, 1, 2], 3),
            Some(vec![0, 1, 2])
        );
        assert_eq!(place(&[None, Some(0), None], &[0, 1, 2], 3), None);
    }

    #[test]
    fn idle_arms_stay_put_or_move_aside_by_the_least() {
        // The right arm stood at 1; the left one works at 1: it moves to 2.
        assert_eq!(place(&[Some(1), None], &[0, 1], 4), Some(vec![1, 2]));
        // It stood at 3: it stays.
        assert_eq!(place(&[Some(1), None], &[0, 3], 4), Some(vec![1, 3]));
        // The left arm stood at 2; the right works at 2: it moves to 1.
        assert_eq!(place(&[None, Some(2)], &[2, 3], 4), Some(vec![1, 2]));
        // Nobody works: everyone stays.
        assert_eq!(place(&[None, None], &[1, 3], 4), Some(vec![1, 3]));
        assert!(allows(&[None, None, None], 3));
        assert!(!allows(&[None, None, None, None], 3));
    }
}
