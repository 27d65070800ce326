//! A portfolio backend: several configurations race on threads, the first
//! plan wins and the others are cancelled.
//!
//! Different searches are fast on different tasks (greedy search with FF's
//! helpful actions on most, blind-ish searches where heuristics mislead), so
//! running a few side by side answers sooner on the whole than any single
//! one: what the GUI wants when a user presses "plan". The requested
//! configuration always races too, next to the portfolio's members.
//!
//! Semantics:
//! - the first [`Outcome::Solved`] is returned at once; every other member
//!   is cancelled through its [`Limits::cancel`] flag and joined before the
//!   call returns, so no thread outlives it;
//! - the plan is the first found, not the best: with an optimal
//!   configuration requested, the result is optimal only if the optimal
//!   member finished first. The portfolio is a satisficing backend;
//! - without a plan: a proof of unsolvability from any member wins, then a
//!   limit, then "no plan found"; an error is returned only when every
//!   member failed;
//! - the caller's cancel flag is watched and passed on to every member.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::sync::Arc;
use std::time::Duration;

use crate::config::{HeuristicKind, SearchConfig};
use crate::planner::{Limits, Outcome, PlanError, Planner, PlanningInput};

/// The backend's name, as the CLI and GUI spell it.
pub(crate) const NAME: &str = "portfolio";

/// How often the coordinator looks at the caller's cancel flag.
const POLL: Duration = Duration::from_millis(10);

/// Several configurations of one planner, raced.
pub struct Portfolio {
    planner: Arc<dyn Planner>,
    members: Vec<SearchConfig>,
}

impl Portfolio {
    /// A portfolio trying `members` in order with `planner`.
    pub fn new(planner: Arc<dyn Planner>, members: Vec<SearchConfig>) -> Portfolio {
        Portfolio { planner, members }
    }

    /// The default members: lazy greedy search with FF and preferred
    /// operators, eager greedy search with h-add, and weighted A* (w = 3)
    /// with FF: three different searches with different heuristics, so
    /// that they fail on different tasks.
    pub fn default_members() -> Vec<SearchConfig> {
        let mut eager_add = SearchConfig::lazy_greedy_ff();
        eager_add.engine = crate::config::Engine::EagerGreedy;
        eager_add.heuristics = vec![HeuristicKind::Add];
        eager_add.preferred = vec![];
        let mut wastar = SearchConfig::lazy_greedy_ff();
        wastar.engine = crate::config::Engine::EagerWAStar;
        wastar.preferred = vec![];
        wastar.weight = 3;
        vec![SearchConfig::lazy_greedy_ff(), eager_add, wastar]
    }

    /// The configurations one call races: `requested`, then every member
    /// that differs from it.
    pub fn race_of(&self, requested: &SearchConfig) -> Vec<SearchConfig> {
        let mut all = vec![requested.clone()];
        for m in &self.members {
            if !all.iter().any(|c| c.to_string() == m.to_string()) {
                all.push(m.clone());
            }
        }
        all
    }
}

impl Planner for Portfolio {
    fn name(&self) -> &str {
        NAME
    }

    fn solve(
        &self,
        input: PlanningInput<'_>,
        config: &SearchConfig,
        limits: &Limits,
    ) -> Result<Outcome, PlanError> {
        let race = self.race_of(config);
        let stop = Arc::new(AtomicBool::new(false));
        let member_limits = Limits {
            cancel: Some(stop.clone()),
            ..limits.clone()
        };
        let (tx, rx) = mpsc::channel();
        std::thread::scope(|s| {
            for (i, c) in race.iter().enumerate() {
                let tx = tx.clone();
                let member_limits = &member_limits;
                let planner = &self.planner;
                s.spawn(move || {
                    let result = planner.solve(input, c, member_limits);
                    // The receiver lives until every member has reported.
                    let _ = tx.send((i, result));
                });
            }
            drop(tx);
            let mut results = Vec::with_capacity(race.len());
            let mut winner = None;
            while results.len() < race.len() {
                if limits.is_cancelled() {
                    stop.store(true, Ordering::Relaxed);
                }
                match rx.recv_timeout(POLL) {
                    Ok((_, Ok(solved @ Outcome::Solved { .. }))) if winner.is_none() => {
                        stop.store(true, Ordering::Relaxed);
                        winner = Some(solved);
                        results.push(Ok(Outcome::Cancelled {
                            stats: Default::default(),
                        }));
                    }
                    Ok((_, result)) => results.push(result),
                    Err(mpsc::RecvTimeoutError::Timeout) => {}
                    Err(mpsc::RecvTimeoutError::Disconnected) => break,
                }
            }
            match winner {
                Some(w) => Ok(w),
                None => combine(results, limits.is_cancelled()),
            }
        })
    }
}

/// The answer when no member found a plan (see the module documentation).
fn combine(
    results: Vec<Result<Outcome, PlanError>>,
    cancelled: bool,
) -> Result<Outcome, PlanError> {
    let rank = |o: &Outcome| match o {
        Outcome::Unsolvable { .. } => 0,
        Outcome::LimitReached { .. } => 1,
        Outcome::NoPlanFound { .. } => 2,
        Outcome::Cancelled { .. } | Outcome::Solved { .. } => 3,
    };
    let mut oks = Vec::new();
    let mut errors = Vec::new();
    for r in results {
        match r {
            Ok(o) => oks.push(o),
            Err(e) => errors.push(e),
        }
    }
    oks.sort_by_key(|o| rank(o));
    let mut oks = oks.into_iter();
    match oks.next() {
        Some(proof @ Outcome::Unsolvable { .. }) => Ok(proof),
        _ if cancelled => Ok(Outcome::Cancelled {
            stats: Default::default(),
        }),
        Some(o) => Ok(o),
        None => match errors.into_iter().next() {
            Some(e) => Err(e),
            None => Ok(Outcome::NoPlanFound {
                stats: Default::default(),
            }),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::{Plan, PlanStep};
    use crate::planner::{Limit, Stats, Unsolvability};
    use std::sync::atomic::AtomicUsize;
    use std::time::Instant;

    /// What the mock does for one configuration.
    #[derive(Clone)]
    enum Act {
        /// Solve after this long, with a plan of this many steps.
        SolveAfter(Duration, usize),
        /// Run until cancelled.
        UntilCancelled,
        Unsolvable,
        Limit,
        Fail,
    }

    struct Mock {
        acts: Vec<(SearchConfig, Act)>,
        finished: AtomicUsize,
    }

    impl Planner for Mock {
        fn name(&self) -> &str {
            "mock"
        }

        fn solve(
            &self,
            _input: PlanningInput<'_>,
            config: &SearchConfig,
            limits: &Limits,
        ) -> Result<Outcome, PlanError> {
            let act = self
                .acts
                .iter()
                .find(|(c, _)| c == config)
                .map(|(_, a)| a.clone())
                .unwrap_or(Act::Fail);
            let stats = Stats::default();
            let start = Instant::now();
            let result = match act {
                Act::SolveAfter(d, n) => loop {
                    if limits.is_cancelled() {
                        break Ok(Outcome::Cancelled { stats });
                    }
                    if start.elapsed() >= d {
                        let plan = Plan {
                            steps: vec![PlanStep::new("a", &[]); n],
                            cost: n as u64,
                            general_cost: false,
                        };
                        break Ok(Outcome::Solved { plan, stats });
                    }
                    std::thread::sleep(Duration::from_millis(1));
                },
                Act::UntilCancelled => loop {
                    if limits.is_cancelled() {
                        break Ok(Outcome::Cancelled { stats });
                    }
                    std::thread::sleep(Duration::from_millis(1));
                },
                Act::Unsolvable => Ok(Outcome::Unsolvable {
                    reason: Unsolvability::SearchExhausted,
                    stats,
                }),
                Act::Limit => Ok(Outcome::LimitReached {
                    which: Limit::Time,
                    stats,
                }),
                Act::Fail => Err(crate::planner::UnsupportedConfig::NoHeuristic(
                    "mock failure".into(),
                )
                .into()),
            };
            self.finished.fetch_add(1, Ordering::SeqCst);
            result
        }
    }

    fn configs() -> (SearchConfig, SearchConfig, SearchConfig) {
        let members = Portfolio::default_members();
        (
            SearchConfig::astar(HeuristicKind::LmCut),
            members[0].clone(),
            members[1].clone(),
        )
    }

    fn run(acts: Vec<(SearchConfig, Act)>, limits: &Limits) -> (Result<Outcome, PlanError>, usize) {
        let (requested, a, b) = configs();
        let mock = Arc::new(Mock {
            acts,
            finished: AtomicUsize::new(0),
        });
        let portfolio = Portfolio::new(mock.clone(), vec![a, b]);
        let domain = crate::pddl::parse_domain("(define (domain d))", "d").unwrap();
        let problem = crate::pddl::parse_problem(
            "(define (problem p) (:domain d) (:init) (:goal (and)))",
            "p",
        )
        .unwrap();
        let input = PlanningInput {
            domain: &domain,
            problem: &problem,
        };
        let result = portfolio.solve(input, &requested, limits);
        (result, mock.finished.load(Ordering::SeqCst))
    }

    #[test]
    fn the_first_plan_wins_and_the_others_are_stopped() {
        let (requested, a, b) = configs();
        let (result, finished) = run(
            vec![
                (requested, Act::UntilCancelled),
                (a, Act::SolveAfter(Duration::from_millis(30), 3)),
                (b, Act::SolveAfter(Duration::from_secs(30), 1)),
            ],
            &Limits::default(),
        );
        assert_eq!(result.unwrap().plan().map(Plan::len), Some(3));
        // Every member returned before the call did.
        assert_eq!(finished, 3);
    }

    #[test]
    fn a_proof_beats_limits_and_errors() {
        let (requested, a, b) = configs();
        let (result, _) = run(
            vec![
                (requested, Act::Limit),
                (a, Act::Unsolvable),
                (b, Act::Fail),
            ],
            &Limits::default(),
        );
        assert!(matches!(result, Ok(Outcome::Unsolvable { .. })));
        let (requested, a, b) = configs();
        let (result, _) = run(
            vec![(requested, Act::Fail), (a, Act::Limit), (b, Act::Fail)],
            &Limits::default(),
        );
        assert!(matches!(result, Ok(Outcome::LimitReached { .. })));
    }

    #[test]
    fn an_error_only_when_every_member_failed() {
        let (result, _) = run(vec![], &Limits::default());
        assert_eq!(
            result.unwrap_err().to_string(),
            "the configuration mock failure names no heuristic for the open list"
        );
    }

    #[test]
    fn the_callers_cancel_flag_stops_every_member() {
        let (requested, a, b) = configs();
        let cancel = Arc::new(AtomicBool::new(false));
        let setter = {
            let cancel = cancel.clone();
            std::thread::spawn(move || {
                std::thread::sleep(Duration::from_millis(30));
                cancel.store(true, Ordering::Relaxed);
            })
        };
        let limits = Limits {
            cancel: Some(cancel),
            ..Limits::default()
        };
        let (result, finished) = run(
            vec![
                (requested, Act::UntilCancelled),
                (a, Act::UntilCancelled),
                (b, Act::UntilCancelled),
            ],
            &limits,
        );
        setter.join().unwrap();
        assert!(matches!(result, Ok(Outcome::Cancelled { .. })));
        assert_eq!(finished, 3);
    }

    #[test]
    fn the_requested_configuration_races_once() {
        let members = Portfolio::default_members();
        let p = Portfolio::new(
            Arc::new(Mock {
                acts: vec![],
                finished: AtomicUsize::new(0),
            }),
            members.clone(),
        );
        let race = p.race_of(&members[0]);
        assert_eq!(race.len(), members.len());
        let race = p.race_of(&SearchConfig::astar(HeuristicKind::Blind));
        assert_eq!(race.len(), members.len() + 1);
        assert_eq!(race[0].to_string(), "astar(blind())");
    }
}
