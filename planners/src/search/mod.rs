//! Heuristic search engines: eager best-first search (A*, greedy, weighted
//! A*) and lazy best-first search (greedy, weighted A*), as in Fast
//! Downward, on a ground [`Task`]; and Fast Downward's generic `eager(OPEN)`
//! and `lazy(OPEN)` on any tree of its open lists.
//!
//! The pieces, one file each:
//! - `registry`: packed states in one arena, deduplicated by a hash table
//!   ([`StateId`]s are dense);
//! - `node`: per-state g-value, parent edge and status in flat vectors;
//! - `narrow`: per-state costs in 1, 2 or 4 bytes, exact (a spill map);
//! - `successor`: a decision tree that yields the applicable operators;
//! - `open_list`: bucket queues with Fast Downward's tie-breaking, and its
//!   alternation open list with preferred-operator boosting;
//! - `open_tree`: the generic engines' open lists (`single`,
//!   `tiebreaking`, `alt`, `type_based`) and evaluators (`g`, `sum`,
//!   `weight`); `rng`: Fast Downward's random numbers for `type_based`;
//! - `evaluator`: the configured heuristics and their roles;
//! - `core`: what the two loops share: registry, search space, open list,
//!   statistics and the per-expansion check of limits and progress;
//! - `eager`, `lazy`: the two search loops;
//! - `reachability`: the relaxed-reachability check run before search;
//! - `control`: time and memory limits, cancellation, progress.
//!
//! Search is pure: it reads a task, calls heuristics and the callbacks of
//! [`Control`], and returns a [`SearchResult`]; it does no IO and never
//! prints.
//!
//! Statistics follow Fast Downward's definitions, checked against its
//! output on small tasks:
//! - *evaluated*: states whose heuristic values were computed (eager: the
//!   initial state and every newly generated state; lazy: every state taken
//!   from the open list for the first time, or reopened);
//! - *expanded*: eager: states taken from the open list for expansion,
//!   including the goal state the search stops at; lazy: states whose
//!   successors were generated (the goal state is not counted);
//! - *generated*: successor states generated (eager) or successor entries
//!   inserted (lazy), duplicates included, the initial state excluded;
//! - *reopened*: closed states put back on the open list with a cheaper
//!   path (eager A* and weighted A*) or expanded again (lazy weighted A*);
//! - *dead ends*: states whose open-list evaluator was infinite (as in Fast
//!   Downward, an initial dead end counts in lazy search but not in eager
//!   search).
//!
//! One deviation: the order in which operators are generated in a state
//! is our successor generator's, not Fast Downward's, so FIFO tie-breaking
//! can expand states of an f-layer (or h-plateau) in a different order and
//! the counts can differ slightly.

mod control;
mod core;
mod eager;
mod evaluator;
mod lazy;
mod narrow;
mod node;
mod open_list;
mod open_tree;
pub(crate) mod reachability;
mod registry;
mod rng;

pub(crate) use control::peak_memory_kb;
pub use control::{Control, Stop};
pub(crate) use evaluator::CostTasks;
pub use evaluator::Evaluators;
pub use registry::StateId;

use crate::config::{Engine, HeuristicKind, OpenListKind, SearchConfig};
use crate::planner::Limit;
use crate::task::{Cost, OpId, Task};
use open_list::KeyKind;

/// Which loop runs and how it orders and reopens states: the part of a
/// [`SearchConfig`] the engines need, with Fast Downward's defaults filled
/// in.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EngineSpec {
    /// Lazy (deferred) evaluation rather than eager.
    pub(crate) lazy: bool,
    /// The open list's ordering.
    pub(crate) key: KeyKind,
    /// Reopen closed states reached by a cheaper path (A*, weighted A*).
    pub(crate) reopen_closed: bool,
    /// Priority boost of preferred-only queues on progress.
    pub boost: i64,
    /// Successors whose g reaches this are not generated (`bound=`).
    pub bound: Option<Cost>,
    /// For `eager(OPEN)` and `lazy(OPEN)`: the open list, and its
    /// heuristics in the order of the evaluators' open-list indices.
    pub(crate) tree: Option<(OpenListKind, Vec<HeuristicKind>)>,
    /// `astar(H, lazy_evaluator=H)`: re-evaluate `H` before expansion.
    pub(crate) lazy_evaluator: bool,
}

impl EngineSpec {
    /// The engine Fast Downward runs for `config`, with its defaults:
    /// `astar` = eager, `tiebreaking([g + h, h])`, reopening;
    /// `eager_greedy` = eager, `single(h)`, no reopening, boost 0;
    /// `eager_wastar` = eager, `single(g + w h)`, reopening, boost 0;
    /// `lazy_greedy` = lazy, `single(h)`, no reopening, boost 1000;
    /// `lazy_wastar` = lazy, `single(g + w h)`, reopening, boost 1000;
    /// `eager(OPEN)` and `lazy(OPEN)`: the open list `OPEN`, no reopening.
    /// Options the configuration sets ([`crate::config::SearchOptions`])
    /// override these defaults.
    pub fn for_config(config: &SearchConfig) -> EngineSpec {
        let mut spec = EngineSpec::defaults(config);
        let o = &config.options;
        if let Some(r) = o.reopen_closed {
            spec.reopen_closed = r;
        }
        if let Some(b) = o.boost {
            spec.boost = b;
        }
        spec.bound = o.bound;
        spec
    }

    fn defaults(config: &SearchConfig) -> EngineSpec {
        let w = Cost::from(config.weight);
        let (lazy, key) = match config.engine {
            Engine::AStar => (false, KeyKind::FThenH),
            Engine::EagerGreedy => (false, KeyKind::H),
            Engine::EagerWAStar => (false, KeyKind::WeightedF(w)),
            Engine::LazyGreedy => (true, KeyKind::H),
            Engine::LazyWAStar => (true, KeyKind::WeightedF(w)),
            Engine::Eager => (false, KeyKind::H),
            Engine::Lazy => (true, KeyKind::H),
        };
        let tree = config
            .open
            .clone()
            .map(|open| (open, config.heuristics.clone()));
        EngineSpec {
            lazy,
            key,
            reopen_closed: config.engine.reopens_closed_by_default(),
            boost: config.engine.default_boost(),
            bound: None,
            tree,
            lazy_evaluator: config.options.lazy_evaluator,
        }
    }
}

/// Search statistics (see the module documentation for the definitions).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// States expanded.
    pub expanded: u64,
    /// States evaluated.
    pub evaluated: u64,
    /// Successors generated.
    pub generated: u64,
    /// Closed states reopened.
    pub reopened: u64,
    /// Dead ends found.
    pub dead_ends: u64,
    /// The first open-list evaluator's value in the initial state (`None`
    /// when it is a dead end).
    pub initial_h: Option<Cost>,
    /// Number of registered states.
    pub registered: u64,
}

/// How a search ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SearchOutcome {
    /// A plan: the operators from the initial state to a goal state, and
    /// their total cost.
    Solved {
        /// The operators in order.
        plan: Vec<OpId>,
        /// Their total cost.
        cost: Cost,
    },
    /// Every state reachable without passing through a dead end was
    /// expanded, and none is a goal: the task is unsolvable (all our
    /// searches are complete and our heuristics are safe).
    Exhausted,
    /// A limit or the cancel flag stopped the search.
    Stopped(Stop),
}

/// A search's outcome and statistics.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SearchResult {
    /// How the search ended.
    pub outcome: SearchOutcome,
    /// The statistics, whatever the outcome.
    pub stats: SearchStats,
}

/// Runs the search `spec` on `task` with `evaluators`, within `control`.
pub fn search(
    task: &Task,
    spec: &EngineSpec,
    evaluators: &mut Evaluators<'_>,
    control: &mut Control<'_>,
) -> SearchResult {
    let run = if spec.lazy { lazy::run } else { eager::run };
    run(task, spec, evaluators, control)
}

/// An estimate of the bytes `task` holds, charged to the memory limit
/// before search (heuristics build structures of the same order).
pub fn task_memory_bytes(task: &Task) -> u64 {
    let ids = |n: usize| (n * std::mem::size_of::<crate::task::FactId>()) as u64;
    let ops: u64 = task
        .operators()
        .iter()
        .map(|o| {
            std::mem::size_of::<crate::task::Operator>() as u64
                + ids(o.pre.len() + o.add.len() + o.del.len())
                + o.cond_effects
                    .iter()
                    .map(|c| ids(c.condition.len() + c.add.len() + c.del.len()) + 72)
                    .sum::<u64>()
                + (o.action.len() + o.args.iter().map(|a| a.len() + 24).sum::<usize>()) as u64
        })
        .sum();
    let facts: u64 = task
        .facts()
        .iter()
        .map(|f| {
            64 + (f.predicate.len() + f.args.iter().map(|a| a.len() + 24).sum::<usize>()) as u64
        })
        .sum();
    ops + facts
}

/// The stop reason for a full state registry: it holds as many states as
/// ids can number, which only a memory limit far above any real machine's
/// would allow; report it as running out of memory.
pub(crate) const REGISTRY_FULL: Stop = Stop::Limit(Limit::Memory);

#[cfg(test)]
pub(crate) mod test_support;
