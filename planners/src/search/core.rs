//! What the eager and lazy engines share: the state registry, the search
//! space, the open list with its evaluators, the best heuristic values seen,
//! the statistics, and the per-expansion check of limits and progress.
//!
//! An engine builds a [`Core`], runs its loop on it returning
//! `Err(stop)` when a limit, the cancel flag or a full registry stops it,
//! and hands the result to [`Core::finish`], which fills in the statistics
//! every outcome reports.

use super::control::Control;
use super::evaluator::Evaluators;
use super::node::SearchSpace;
use super::open_list::OpenList;
use super::open_tree::{Frontier, OpenTree};
use super::registry::{StateId, StateRegistry};
use super::{EngineSpec, SearchOutcome, SearchResult, SearchStats, Stop, REGISTRY_FULL};
use crate::planner::Progress;
use crate::state::words_for;
use crate::successor::SuccessorGenerator;
use crate::task::{Cost, Task};

/// The bookkeeping of one search, with open-list entries of type `E`
/// (states for eager search, edges for lazy search).
pub(crate) struct Core<'t, E> {
    pub(crate) task: &'t Task,
    pub(crate) successors: SuccessorGenerator,
    pub(crate) registry: StateRegistry,
    pub(crate) space: SearchSpace,
    /// The evaluators whose values key the open list, as indices into the
    /// [`Evaluators`]' values.
    pub(crate) open_evals: Vec<usize>,
    pub(crate) open: Frontier<E>,
    /// The best finite value seen of each open-list evaluator.
    pub(crate) best_h: Vec<Option<Cost>>,
    pub(crate) stats: SearchStats,
    /// Words of a packed state.
    pub(crate) words: usize,
    /// Successors whose g reaches this are not generated (`bound=`).
    bound: Option<Cost>,
    /// Bytes held by structures that do not grow during search.
    base_memory: u64,
}

impl<'t, E: Copy> Core<'t, E> {
    /// An empty search of `task` with the open list `spec` and `evals`
    /// describe.
    pub(crate) fn new(task: &'t Task, spec: &EngineSpec, evals: &Evaluators<'_>) -> Self {
        let words = words_for(task.facts().len());
        let successors = SuccessorGenerator::new(task);
        let open_evals: Vec<usize> = evals.open().to_vec();
        let open = match &spec.tree {
            None => Frontier::Fixed(OpenList::new(
                spec.key,
                &open_evals,
                evals.uses_preferred(),
                spec.boost,
            )),
            Some((kind, heuristics)) => {
                let leaf = |h| {
                    let pos = heuristics.iter().position(|&x| x == h).unwrap_or(0);
                    open_evals[pos]
                };
                Frontier::Tree(OpenTree::new(kind, &leaf))
            }
        };
        Core {
            task,
            base_memory: successors.memory_bytes() as u64,
            successors,
            registry: StateRegistry::new(words),
            space: SearchSpace::new(),
            best_h: vec![None; open_evals.len()],
            open_evals,
            open,
            stats: SearchStats::default(),
            words,
            bound: spec.bound,
        }
    }

    /// Registers the packed state `words` and makes room for its node; a
    /// full registry stops the search.
    #[inline]
    pub(crate) fn register(&mut self, words: &[u64]) -> Result<StateId, Stop> {
        let Ok((id, _)) = self.registry.insert(words) else {
            return Err(REGISTRY_FULL);
        };
        self.space.ensure(id);
        Ok(id)
    }

    /// Registers the initial state `words` and tells the path-dependent
    /// evaluators that the search starts there.
    pub(crate) fn register_initial(
        &mut self,
        words: &[u64],
        evals: &mut Evaluators<'_>,
    ) -> Result<StateId, Stop> {
        let id = self.register(words)?;
        evals.notify_initial(id, self.registry.get(id));
        Ok(id)
    }

    /// Whether the bound prunes a successor reached with cost `g`.
    #[inline]
    pub(crate) fn beyond_bound(&self, g: Cost) -> bool {
        self.bound.is_some_and(|b| g >= b)
    }

    /// The counters reported to the progress callback, with `bound` as the
    /// engine's current bound.
    pub(crate) fn progress(&self, bound: Option<Cost>) -> Progress {
        Progress {
            expanded: self.stats.expanded,
            evaluated: self.stats.evaluated,
            generated: self.stats.generated,
            bound,
            elapsed: Default::default(),
            plan: None,
        }
    }

    /// The check before each expansion: time, memory (`extra_memory` is
    /// what the engine holds beyond this core), cancellation, and periodic
    /// progress reports with `bound`.
    #[inline]
    pub(crate) fn tick(
        &self,
        control: &mut Control<'_>,
        extra_memory: impl FnOnce() -> u64,
        bound: Option<Cost>,
    ) -> Result<(), Stop> {
        let memory = || {
            (self.registry.memory_bytes() + self.space.memory_bytes() + self.open.memory_bytes())
                as u64
                + self.base_memory
                + extra_memory()
        };
        match control.tick(memory, || self.progress(bound)) {
            Some(stop) => Err(stop),
            None => Ok(()),
        }
    }

    /// Reports progress with `bound` now (a new best value or f-layer).
    pub(crate) fn report(&self, control: &Control<'_>, bound: Option<Cost>) {
        control.report(|| self.progress(bound));
    }

    /// Records new best values of the open-list evaluators after an
    /// evaluation; true if one improved (Fast Downward's "New best
    /// heuristic value", which triggers boosting).
    #[inline]
    pub(crate) fn note_progress(&mut self, evals: &Evaluators<'_>) -> bool {
        let mut improved = false;
        for (best, &i) in self.best_h.iter_mut().zip(&self.open_evals) {
            if let Some(v) = evals.values()[i].finite() {
                if best.is_none_or(|b| v < b) {
                    *best = Some(v);
                    improved = true;
                }
            }
        }
        improved
    }

    /// The best value seen of the first open-list evaluator.
    pub(crate) fn first_best(&self) -> Option<Cost> {
        self.best_h.first().copied().flatten()
    }

    /// The result of a search that ended with `ended` (`Err` for a stop).
    pub(crate) fn finish(mut self, ended: Result<SearchOutcome, Stop>) -> SearchResult {
        self.stats.registered = self.registry.len() as u64;
        SearchResult {
            outcome: ended.unwrap_or_else(SearchOutcome::Stopped),
            stats: self.stats,
        }
    }
}
