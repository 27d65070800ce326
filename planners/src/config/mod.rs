//! Search configurations in Fast Downward's syntax.
//!
//! Users write the same strings for both backends:
//! `astar(lmcut())`, `lazy_greedy([ff()], preferred=[ff()])`,
//! `eager_wastar([add()], w=5)`, or an alias such as `seq-opt-lmcut`.
//! [`SearchConfig::parse`] turns such a string into a [`SearchConfig`]; its
//! `Display` writes the canonical Fast Downward form back, which is what the
//! Fast Downward adapter passes on the command line.

use std::fmt;

pub use crate::landmarks::LandmarkFactoryKind;
use crate::task::Cost;
pub use open_list::{Evaluator, OpenListKind, GLOBAL_SEED};

/// How operator costs are seen (Fast Downward's `cost_type`): as they are,
/// all 1, or each plus 1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CostType {
    /// `normal`: the task's costs.
    #[default]
    Normal,
    /// `one`: every operator costs 1.
    One,
    /// `plusone`: every operator costs its cost plus 1, except on a task
    /// whose operators all cost 1, where they keep cost 1 (as in Fast
    /// Downward).
    PlusOne,
}

impl CostType {
    /// The name as written in a configuration.
    pub fn name(self) -> &'static str {
        match self {
            CostType::Normal => "normal",
            CostType::One => "one",
            CostType::PlusOne => "plusone",
        }
    }

    /// The cost of an operator of cost `c` under this cost type.
    pub fn adjust(self, c: Cost) -> Cost {
        match self {
            CostType::Normal => c,
            CostType::One => 1,
            CostType::PlusOne => c.saturating_add(1),
        }
    }
}

/// How `landmark_cost_partitioning` splits operator costs between
/// landmarks (`cost_partitioning=`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CostPartitioning {
    /// `uniform`: equal shares, with action landmarks when `alm`.
    Uniform {
        /// `alm=`: whether action landmarks are used.
        alm: bool,
    },
    /// `optimal`: the best split, by linear programming.
    Optimal,
}

/// A heuristic without parameters, which `eval_modify_costs` can wrap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlainHeuristic {
    /// `blind()`.
    Blind,
    /// `goalcount()`.
    GoalCount,
    /// `hmax()`.
    HMax,
    /// `add()`.
    Add,
    /// `ff()`.
    Ff,
    /// `lmcut()`.
    LmCut,
}

impl PlainHeuristic {
    /// The heuristic as a [`HeuristicKind`] with the task's costs.
    pub fn kind(self) -> HeuristicKind {
        match self {
            PlainHeuristic::Blind => HeuristicKind::Blind,
            PlainHeuristic::GoalCount => HeuristicKind::GoalCount,
            PlainHeuristic::HMax => HeuristicKind::HMax,
            PlainHeuristic::Add => HeuristicKind::Add,
            PlainHeuristic::Ff => HeuristicKind::Ff,
            PlainHeuristic::LmCut => HeuristicKind::LmCut,
        }
    }
}

/// A heuristic named in a configuration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum HeuristicKind {
    /// `blind()`: 0 in goal states, the cheapest operator cost elsewhere.
    Blind,
    /// `goalcount()`: the number of unsatisfied goal facts.
    GoalCount,
    /// `hmax()`.
    HMax,
    /// `add()`.
    Add,
    /// `ff()`.
    Ff,
    /// `lmcut()`.
    LmCut,
    /// `landmark_sum(lm_factory=F, pref=P)` (old name `lmcount`), inside
    /// `eval_modify_costs(..., cost_type=C)` unless `cost_type` is normal.
    LandmarkSum {
        /// The landmark factory `F`.
        factory: LandmarkFactoryKind,
        /// Whether the heuristic computes preferred operators (`pref=`).
        pref: bool,
        /// The costs the heuristic sees.
        cost_type: CostType,
    },
    /// `landmark_cost_partitioning(lm_factory=F, cost_partitioning=M,
    /// alm=A)`, inside `eval_modify_costs(..., cost_type=C)` unless
    /// `cost_type` is normal.
    LandmarkCostPartitioning {
        /// The landmark factory `F`.
        factory: LandmarkFactoryKind,
        /// The split `M` (with `A`).
        method: CostPartitioning,
        /// The costs the heuristic sees.
        cost_type: CostType,
    },
    /// `bfws_novelty()`: best-first width search's novelty over the goal
    /// and landmark counts (native only; see `heuristics::novelty`).
    BfwsNovelty,
    /// `eval_modify_costs(H, cost_type=C)` of a heuristic without
    /// parameters, `C` not normal.
    CostAdapted {
        /// The heuristic `H`.
        of: PlainHeuristic,
        /// The costs it sees, `C`.
        cost_type: CostType,
    },
}

impl HeuristicKind {
    /// Every heuristic, in the order error messages list them.
    pub const ALL: [HeuristicKind; 6] = [
        HeuristicKind::Blind,
        HeuristicKind::GoalCount,
        HeuristicKind::HMax,
        HeuristicKind::Add,
        HeuristicKind::Ff,
        HeuristicKind::LmCut,
    ];

    /// The name as written in a configuration, without parentheses.
    pub fn name(self) -> &'static str {
        match self {
            HeuristicKind::Blind => "blind",
            HeuristicKind::GoalCount => "goalcount",
            HeuristicKind::HMax => "hmax",
            HeuristicKind::Add => "add",
            HeuristicKind::Ff => "ff",
            HeuristicKind::LmCut => "lmcut",
            HeuristicKind::LandmarkSum { .. } => "landmark_sum",
            HeuristicKind::LandmarkCostPartitioning { .. } => "landmark_cost_partitioning",
            HeuristicKind::BfwsNovelty => "bfws_novelty",
            HeuristicKind::CostAdapted { of, .. } => of.kind().name(),
        }
    }

    /// The cost type the heuristic sees operator costs with.
    pub fn cost_type(self) -> CostType {
        match self {
            HeuristicKind::LandmarkSum { cost_type, .. }
            | HeuristicKind::LandmarkCostPartitioning { cost_type, .. }
            | HeuristicKind::CostAdapted { cost_type, .. } => cost_type,
            _ => CostType::Normal,
        }
    }

    /// The plain heuristic of this kind, if it is one.
    fn plain(self) -> Option<PlainHeuristic> {
        Some(match self {
            HeuristicKind::Blind => PlainHeuristic::Blind,
            HeuristicKind::GoalCount => PlainHeuristic::GoalCount,
            HeuristicKind::HMax => PlainHeuristic::HMax,
            HeuristicKind::Add => PlainHeuristic::Add,
            HeuristicKind::Ff => PlainHeuristic::Ff,
            HeuristicKind::LmCut => PlainHeuristic::LmCut,
            HeuristicKind::CostAdapted { of, .. } => of,
            HeuristicKind::LandmarkSum { .. }
            | HeuristicKind::LandmarkCostPartitioning { .. }
            | HeuristicKind::BfwsNovelty => return None,
        })
    }

    /// This heuristic with operator costs seen as `cost_type`.
    pub(super) fn with_cost_type(self, cost_type: CostType) -> HeuristicKind {
        match self {
            HeuristicKind::LandmarkSum { factory, pref, .. } => HeuristicKind::LandmarkSum {
                factory,
                pref,
                cost_type,
            },
            HeuristicKind::LandmarkCostPartitioning {
                factory, method, ..
            } => HeuristicKind::LandmarkCostPartitioning {
                factory,
                method,
                cost_type,
            },
            _ => match (self.plain(), cost_type) {
                (Some(of), CostType::Normal) => of.kind(),
                (Some(of), cost_type) => HeuristicKind::CostAdapted { of, cost_type },
                (None, _) => self,
            },
        }
    }

    /// Whether the heuristic never overestimates, so A* with it is optimal.
    pub fn is_admissible(self) -> bool {
        matches!(
            self,
            HeuristicKind::Blind
                | HeuristicKind::HMax
                | HeuristicKind::LmCut
                | HeuristicKind::LandmarkCostPartitioning {
                    cost_type: CostType::Normal,
                    ..
                }
        )
    }
}

impl fmt::Display for HeuristicKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let inner = match *self {
            HeuristicKind::LandmarkSum { factory, pref, .. } => {
                format!("landmark_sum(lm_factory={factory}, pref={pref})")
            }
            HeuristicKind::LandmarkCostPartitioning {
                factory, method, ..
            } => match method {
                CostPartitioning::Optimal => format!(
                    "landmark_cost_partitioning(lm_factory={factory}, cost_partitioning=optimal)"
                ),
                CostPartitioning::Uniform { alm } => format!(
                    "landmark_cost_partitioning(lm_factory={factory}, cost_partitioning=uniform, alm={alm})"
                ),
            },
            _ => format!("{}()", self.name()),
        };
        match self.cost_type() {
            CostType::Normal => f.write_str(&inner),
            c => write!(f, "eval_modify_costs({inner}, cost_type={})", c.name()),
        }
    }
}

/// Which search engine runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Engine {
    /// `astar(h)`: best-first on g + h, ties broken on h, then FIFO.
    AStar,
    /// `eager_greedy([h...])`.
    EagerGreedy,
    /// `lazy_greedy([h...])`.
    LazyGreedy,
    /// `eager_wastar([h...], w=W)`.
    EagerWAStar,
    /// `lazy_wastar([h...], w=W)`.
    LazyWAStar,
    /// `eager(OPEN, ...)`: eager search on the open list
    /// [`SearchConfig::open`].
    Eager,
    /// `lazy(OPEN, ...)`: lazy search on the open list
    /// [`SearchConfig::open`].
    Lazy,
}

/// Fast Downward's default boost for preferred-operator queues of lazy
/// search (`lazy_greedy(..., boost=1000)`, `lazy_wastar(..., boost=1000)`);
/// its eager searches default to `boost=0`.
pub const LAZY_BOOST: i64 = 1000;

impl Engine {
    /// Whether Fast Downward's engine reopens closed states by default
    /// (A* and the weighted A* engines do, the greedy ones do not).
    pub fn reopens_closed_by_default(self) -> bool {
        matches!(
            self,
            Engine::AStar | Engine::EagerWAStar | Engine::LazyWAStar
        )
    }

    /// Fast Downward's default boost of the engine's preferred-operator
    /// queues ([`LAZY_BOOST`] for the lazy engines, 0 for the eager ones).
    pub fn default_boost(self) -> i64 {
        match self {
            Engine::LazyGreedy | Engine::LazyWAStar => LAZY_BOOST,
            // The generic engines have no boost of their own: `alt(...,
            // boost=)` has it.
            Engine::AStar
            | Engine::EagerGreedy
            | Engine::EagerWAStar
            | Engine::Eager
            | Engine::Lazy => 0,
        }
    }
}

/// A parsed search configuration.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct SearchConfig {
    /// The search loop and its open-list ordering.
    pub engine: Engine,
    /// The evaluated heuristics (one for `astar`; several alternate in the
    /// greedy and weighted searches, as Fast Downward's alternation open
    /// list; for `eager` and `lazy`, the distinct heuristics of
    /// [`SearchConfig::open`] in the order written).
    pub heuristics: Vec<HeuristicKind>,
    /// Heuristics whose preferred operators are used (`preferred=[...]`).
    pub preferred: Vec<HeuristicKind>,
    /// The weight of weighted A* (`w=`); 1 for the other engines.
    pub weight: u32,
    /// The alias the user wrote, if any (`seq-opt-lmcut`), kept so messages
    /// can echo it.
    pub alias: Option<String>,
    /// Engine options that differ from the engine's defaults.
    pub options: SearchOptions,
    /// For `iterated([S1, S2, ...], ...)`: the searches, run one after the
    /// other, each bounded by the best plan cost found so far (Fast
    /// Downward's `pass_bound=true`); the fields above are then those of
    /// `S1`, and [`SearchOptions::repeat_last`] and
    /// [`SearchOptions::continue_on_fail`] are the iteration's. Empty for
    /// a single search.
    pub phases: Vec<SearchConfig>,
    /// Fast Downward's `--if-unit-cost S1 --if-non-unit-cost S2`: when
    /// set, this configuration (the fields above) runs on tasks whose
    /// operators all cost 1, and `non_unit` on every other task. `None`
    /// for a configuration that runs on every task.
    pub non_unit: Option<Box<SearchConfig>>,
    /// The open list of the generic engines [`Engine::Eager`] and
    /// [`Engine::Lazy`]; `None` for the others, whose open list follows
    /// from the engine and [`SearchConfig::heuristics`].
    pub open: Option<OpenListKind>,
}

/// Engine options of Fast Downward's searches; `None` (and
/// [`CostType::Normal`]) is the engine's default, and parsing stores
/// `None` for a value equal to the default.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SearchOptions {
    /// `cost_type=`: the operator costs g is summed with.
    pub cost_type: CostType,
    /// `reopen_closed=`.
    pub reopen_closed: Option<bool>,
    /// `boost=`: the preferred-operator queues' priority boost on progress.
    pub boost: Option<i64>,
    /// `bound=`: only plans cheaper than this (in the search's costs).
    pub bound: Option<Cost>,
    /// `astar(H, lazy_evaluator=H)`: `H` is evaluated again before a
    /// state is expanded, and the state goes back into the open list if
    /// its value changed (path-dependent heuristics such as
    /// `landmark_cost_partitioning` learn from later paths).
    pub lazy_evaluator: bool,
    /// `iterated(..., repeat_last=)`: run the last search again while it
    /// finds better plans.
    pub repeat_last: bool,
    /// `iterated(..., continue_on_fail=)`: go on to the next search when
    /// one finds no plan.
    pub continue_on_fail: bool,
}

impl SearchConfig {
    /// `astar(h)`.
    pub fn astar(h: HeuristicKind) -> SearchConfig {
        SearchConfig {
            engine: Engine::AStar,
            heuristics: vec![h],
            preferred: vec![],
            weight: 1,
            alias: None,
            options: SearchOptions::default(),
            phases: Vec::new(),
            non_unit: None,
            open: None,
        }
    }

    /// `lazy_greedy([ff()], preferred=[ff()])`, the fast satisficing search.
    pub fn lazy_greedy_ff() -> SearchConfig {
        SearchConfig {
            engine: Engine::LazyGreedy,
            heuristics: vec![HeuristicKind::Ff],
            preferred: vec![HeuristicKind::Ff],
            weight: 1,
            alias: None,
            options: SearchOptions::default(),
            phases: Vec::new(),
            non_unit: None,
            open: None,
        }
    }

    /// Whether this configuration guarantees optimal plans.
    pub fn is_optimal(&self) -> bool {
        let one = |c: &SearchConfig| {
            c.engine == Engine::AStar && c.heuristics.iter().all(|h| h.is_admissible())
        };
        one(self) && self.non_unit.as_deref().is_none_or(one)
    }

    /// The configuration that runs on a task: `non_unit` when it is set and
    /// `unit_cost` is false (some operator does not cost 1), else this one
    /// without `non_unit`.
    pub fn for_task_costs(&self, unit_cost: bool) -> SearchConfig {
        let mut chosen = match (&self.non_unit, unit_cost) {
            (Some(other), false) => (**other).clone(),
            _ => self.clone(),
        };
        chosen.non_unit = None;
        chosen.alias = self.alias.clone();
        chosen
    }

    /// Whether the configuration is anytime: an iteration that can report
    /// more than one plan, each cheaper than the one before.
    pub fn is_anytime(&self) -> bool {
        let one = |c: &SearchConfig| c.phases.len() > 1 || c.options.repeat_last;
        one(self) || self.non_unit.as_deref().is_some_and(one)
    }

    /// The alias name when this configuration is one of Fast Downward's
    /// own aliases ([`ALIASES`], [`COST_ALIASES`]): its adapter passes
    /// `--alias NAME`, so that each Fast Downward version runs its own
    /// definition (the installed one has no `continue_on_fail` option
    /// and always continues after a failed phase, which newer versions
    /// spell `continue_on_fail=true`).
    pub fn fast_downward_alias(&self) -> Option<&str> {
        let name = self.alias.as_deref()?;
        let known =
            ALIASES.iter().any(|a| a.name == name) || COST_ALIASES.iter().any(|a| a.name == name);
        known.then_some(name)
    }

    /// The arguments that make Fast Downward's planner run this
    /// configuration: `--search S`, or for a configuration with
    /// [`SearchConfig::non_unit`] `--if-unit-cost --search S1
    /// --if-non-unit-cost --search S2 --always`, as its driver expands the
    /// aliases `seq-sat-lama-2011` and `lama`.
    pub fn fast_downward_args(&self) -> Vec<String> {
        match &self.non_unit {
            None => vec!["--search".into(), self.to_string()],
            Some(other) => {
                let unit = self.for_task_costs(true);
                vec![
                    "--if-unit-cost".into(),
                    "--search".into(),
                    unit.to_string(),
                    "--if-non-unit-cost".into(),
                    "--search".into(),
                    other.to_string(),
                    "--always".into(),
                ]
            }
        }
    }
}

impl fmt::Display for SearchConfig {
    /// The canonical Fast Downward form (aliases are written expanded). A
    /// configuration with [`SearchConfig::non_unit`] has no search string
    /// in Fast Downward; it is written as the planner's command-line
    /// arguments ([`SearchConfig::fast_downward_args`]).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.non_unit.is_some() {
            return f.write_str(&self.fast_downward_args().join(" "));
        }
        if !self.phases.is_empty() {
            // continue_on_fail only when set: the installed Fast Downward
            // does not know the option (newer versions do).
            let phases: Vec<String> = self.phases.iter().map(|p| p.to_string()).collect();
            let fail = if self.options.continue_on_fail {
                ", continue_on_fail=true"
            } else {
                ""
            };
            return write!(
                f,
                "iterated([{}], repeat_last={}{fail})",
                phases.join(", "),
                self.options.repeat_last,
            );
        }
        let list = |hs: &[HeuristicKind]| {
            hs.iter()
                .map(|h| h.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let hs = list(&self.heuristics);
        let pref = if self.preferred.is_empty() {
            String::new()
        } else {
            format!(", preferred=[{}]", list(&self.preferred))
        };
        let o = &self.options;
        let mut opts = String::new();
        if o.cost_type != CostType::Normal {
            opts += &format!(", cost_type={}", o.cost_type.name());
        }
        if let Some(r) = o.reopen_closed {
            opts += &format!(", reopen_closed={r}");
        }
        if let Some(b) = o.boost {
            opts += &format!(", boost={b}");
        }
        if let Some(b) = o.bound {
            opts += &format!(", bound={b}");
        }

        match self.engine {
            // One heuristic object in both roles, as Fast Downward's
            // seq-opt-bjolp binds it.
            Engine::AStar if o.lazy_evaluator => write!(
                f,
                "let(lazy_h, {hs}, astar(lazy_h{opts}, lazy_evaluator=lazy_h))"
            ),
            Engine::AStar => write!(f, "astar({hs}{opts})"),
            Engine::EagerGreedy => write!(f, "eager_greedy([{hs}]{pref}{opts})"),
            Engine::LazyGreedy => write!(f, "lazy_greedy([{hs}]{pref}{opts})"),
            Engine::EagerWAStar => {
                write!(f, "eager_wastar([{hs}]{pref}, w={}{opts})", self.weight)
            }
            Engine::LazyWAStar => write!(f, "lazy_wastar([{hs}]{pref}, w={}{opts})", self.weight),
            Engine::Eager | Engine::Lazy => {
                let name = if self.engine == Engine::Eager {
                    "eager"
                } else {
                    "lazy"
                };
                match &self.open {
                    Some(open) => write!(f, "{name}({open}{pref}{opts})"),
                    None => write!(f, "{name}(single({hs}){pref}{opts})"),
                }
            }
        }
    }
}

/// A configuration string that could not be parsed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message} at column {column} of `{input}`; {accepted}")]
pub struct ConfigError {
    /// The configuration string as given.
    pub input: String,
    /// 1-based column of the offending character.
    pub column: usize,
    /// What is wrong at `column`.
    pub message: String,
    /// What is accepted at that point, e.g. "expected one of: astar, ...".
    pub accepted: String,
}

mod bind;
mod bind_open;
mod lexer;
mod open_list;
mod options;
mod parser;
#[cfg(test)]
mod tests;

// A configuration string is tokenized ([`lexer`]), parsed by recursive
// descent into a small expression tree ([`parser`]: calls with positional
// and keyword arguments, lists, integers, names, strings), and the tree is
// then checked ([`bind`]) against the signatures ([`options`]) of the
// engines and heuristics the native planner supports. The signatures and
// their positional order are Fast Downward's (as printed by
// `downward --help lazy_greedy` etc.), so a string Fast Downward accepts for
// these engines means the same here; options we do not implement are
// accepted only with Fast Downward's default value, and anything else is a
// [`ConfigError`] that says what is accepted there.

/// A named configuration: `name` (written in `--search` or `--alias`)
/// stands for the configuration string `expansion`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Alias {
    /// The alias, lower-case, with at least one `-`.
    pub name: &'static str,
    /// The configuration it stands for, in Fast Downward's syntax.
    pub expansion: &'static str,
}

/// The aliases every parse accepts: Fast Downward's own aliases that the
/// native planner can run (`seq-opt-lmcut`, `lama-first`, `seq-opt-bjolp`; and those of
/// [`COST_ALIASES`]). Applications add theirs with
/// [`SearchConfig::parse_with`].
pub const ALIASES: [Alias; 3] = [
    Alias {
        name: "seq-opt-lmcut",
        expansion: "astar(lmcut())",
    },
    Alias {
        name: "lama-first",
        expansion: LAMA_FIRST,
    },
    Alias {
        name: "seq-opt-bjolp",
        expansion: SEQ_OPT_BJOLP,
    },
];

/// Fast Downward's `seq-opt-bjolp` (`driver/aliases.py`): A* with the
/// admissible landmark heuristic over the merged RHW and h^1 landmarks
/// with reasonable orderings, re-evaluated before each expansion.
pub const SEQ_OPT_BJOLP: &str = "let(lmc, landmark_cost_partitioning(lm_reasonable_orders_hps(lm_merged([lm_rhw(),lm_hm(m=1)]))),astar(lmc,lazy_evaluator=lmc))";

/// Fast Downward's `lama-first`, as its driver defines it: lazy greedy
/// search alternating FF and the landmark-sum heuristic with RHW landmarks
/// and reasonable orderings, both on unit costs, with the preferred
/// operators of both (the landmark heuristic gives none with `pref=false`).
pub const LAMA_FIRST: &str = "let(hlm, eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()),pref=false),cost_type=one), let(hff, eval_modify_costs(ff(),cost_type=one), lazy_greedy([hff,hlm],preferred=[hff,hlm], cost_type=one,reopen_closed=false)))";

/// A Fast Downward alias whose driver expansion depends on the task's
/// costs (`--if-unit-cost S1 --if-non-unit-cost S2`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CostAlias {
    /// The alias.
    pub name: &'static str,
    /// The configuration for tasks whose operators all cost 1.
    pub unit_cost: &'static str,
    /// The configuration for every other task.
    pub non_unit_cost: &'static str,
}

/// The aliases whose expansion depends on the task's costs:
/// `seq-sat-lama-2011` and `lama`, as Fast Downward's driver defines them
/// (`driver/aliases.py`, `_get_lama`); they differ only in `pref=` of the
/// landmark heuristic.
pub const COST_ALIASES: [CostAlias; 2] = [
    CostAlias {
        name: "seq-sat-lama-2011",
        unit_cost: LAMA_2011_UNIT,
        non_unit_cost: LAMA_2011_NON_UNIT,
    },
    CostAlias {
        name: "lama",
        unit_cost: LAMA_UNIT,
        non_unit_cost: LAMA_NON_UNIT,
    },
];

/// `seq-sat-lama-2011` on a unit-cost task: lazy greedy search with FF and
/// the landmark-sum heuristic (both with preferred operators), then lazy
/// weighted A* with w = 5, 3, 2, 1, the last repeated while it finds
/// cheaper plans, each bounded by the best plan's cost; a phase that finds
/// no cheaper plan does not end the iteration (`continue_on_fail=true`).
pub const LAMA_2011_UNIT: &str = "let(hlm, landmark_sum(lm_reasonable_orders_hps(lm_rhw()),pref=true), let(hff, ff(), iterated([lazy_greedy([hff,hlm],preferred=[hff,hlm]), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=5), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=3), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=2), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=1)],repeat_last=true,continue_on_fail=true)))";

/// `seq-sat-lama-2011` on a task with other costs: first lazy greedy on
/// unit costs (as `lama-first`), then lazy greedy and lazy weighted A*
/// (w = 5, 3, 2, 1, the last repeated) with heuristics on costs plus one
/// and the search on the task's costs.
pub const LAMA_2011_NON_UNIT: &str = "let(hlm1, eval_modify_costs(landmark_sum(lm_reasonable_orders_hps(lm_rhw()),pref=true),cost_type=one), let(hff1, eval_modify_costs(ff(),cost_type=one), let(hlm2, eval_modify_costs(landmark_sum(lm_reasonable_orders_hps(lm_rhw()),pref=true),cost_type=plusone), let(hff2, eval_modify_costs(ff(),cost_type=plusone), iterated([lazy_greedy([hff1,hlm1],preferred=[hff1,hlm1],cost_type=one,reopen_closed=false), lazy_greedy([hff2,hlm2],preferred=[hff2,hlm2],reopen_closed=false), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=5), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=3), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=2), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=1)],repeat_last=true,continue_on_fail=true)))))";

/// Fast Downward's `lama`: [`LAMA_2011_UNIT`] with `pref=false`.
pub const LAMA_UNIT: &str = "let(hlm, landmark_sum(lm_reasonable_orders_hps(lm_rhw()),pref=false), let(hff, ff(), iterated([lazy_greedy([hff,hlm],preferred=[hff,hlm]), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=5), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=3), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=2), lazy_wastar([hff,hlm],preferred=[hff,hlm],w=1)],repeat_last=true,continue_on_fail=true)))";

/// Fast Downward's `lama`: [`LAMA_2011_NON_UNIT`] with `pref=false`.
pub const LAMA_NON_UNIT: &str = "let(hlm1, eval_modify_costs(landmark_sum(lm_reasonable_orders_hps(lm_rhw()),pref=false),cost_type=one), let(hff1, eval_modify_costs(ff(),cost_type=one), let(hlm2, eval_modify_costs(landmark_sum(lm_reasonable_orders_hps(lm_rhw()),pref=false),cost_type=plusone), let(hff2, eval_modify_costs(ff(),cost_type=plusone), iterated([lazy_greedy([hff1,hlm1],preferred=[hff1,hlm1],cost_type=one,reopen_closed=false), lazy_greedy([hff2,hlm2],preferred=[hff2,hlm2],reopen_closed=false), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=5), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=3), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=2), lazy_wastar([hff2,hlm2],preferred=[hff2,hlm2],w=1)],repeat_last=true,continue_on_fail=true)))))";

/// Fast Downward aliases that need components the native planner lacks.
const FAST_DOWNWARD_ONLY_ALIASES: [&str; 2] = ["seq-sat-fd-autotune-1", "seq-sat-fd-autotune-2"];

impl SearchConfig {
    /// The configuration of an alias of [`ALIASES`].
    pub fn alias(name: &str) -> Option<SearchConfig> {
        SearchConfig::alias_with(name, &[])
    }

    /// The configuration of an alias of [`ALIASES`] or of `extra` (which
    /// wins on equal names).
    pub fn alias_with(name: &str, extra: &[Alias]) -> Option<SearchConfig> {
        let mut c = match extra.iter().chain(&ALIASES).find(|a| a.name == name) {
            Some(alias) => SearchConfig::parse(alias.expansion).ok()?,
            None => {
                let alias = COST_ALIASES.iter().find(|a| a.name == name)?;
                let mut c = SearchConfig::parse(alias.unit_cost).ok()?;
                c.non_unit = Some(Box::new(SearchConfig::parse(alias.non_unit_cost).ok()?));
                c
            }
        };
        c.alias = Some(name.to_string());
        Some(c)
    }

    /// Parses a configuration in Fast Downward's syntax, or an alias.
    ///
    /// Accepted: `astar(H)`, `eager_greedy([H, ...], preferred=[H, ...])`,
    /// `lazy_greedy([H, ...], preferred=[H, ...])`,
    /// `eager_wastar([H, ...], preferred=[...], w=N)`,
    /// `lazy_wastar([H, ...], preferred=[...], w=N)`, `let(name, H, SEARCH)`,
    /// `iterated([SEARCH, ...], repeat_last=B, continue_on_fail=B)`, with
    /// `H` one of `blind()`, `goalcount()`, `hmax()`, `add()`, `ff()`,
    /// `lmcut()`, `landmark_sum(lm_factory=F, pref=B)` (or `lmcount`),
    /// `landmark_cost_partitioning(lm_factory=F,
    /// cost_partitioning=uniform|optimal, alm=B)`, with
    /// `F` `lm_rhw()`, `lm_zg()`, `lm_hm(m=1)`, `lm_merged([F, ...])` of
    /// those, or `lm_reasonable_orders_hps(F)`,
    /// `eval_modify_costs(H, cost_type=C)`, or a name bound by `let`; the
    /// searches also take `cost_type=`, `reopen_closed=`, `boost=` and
    /// `bound=`, and `astar` `lazy_evaluator=` (its own heuristic); the
    /// generic engines `eager(OPEN, reopen_closed=, f_eval=, preferred=)`
    /// and `lazy(OPEN, reopen_closed=, preferred=)` with `OPEN` one of
    /// `single(E, pref_only=)`, `tiebreaking([E, ...], unsafe_pruning=,
    /// pref_only=)`, `alt([OPEN, ...], boost=)`, `type_based([E, ...],
    /// random_seed=)` and `E` a heuristic, `g()`, `sum([E, ...])` or
    /// `weight(E, N)`; `bfws()` (best-first width search, native only);
    /// arguments by position (in Fast Downward's order) or by
    /// keyword; names case-insensitive; whitespace anywhere between tokens.
    /// The aliases are those of [`ALIASES`] and [`COST_ALIASES`].
    pub fn parse(input: &str) -> Result<SearchConfig, ConfigError> {
        SearchConfig::parse_with(input, &[])
    }

    /// [`SearchConfig::parse`], accepting the aliases of `extra` too (an
    /// application's own named configurations).
    pub fn parse_with(input: &str, extra: &[Alias]) -> Result<SearchConfig, ConfigError> {
        let trimmed = input.trim();
        if !trimmed.is_empty()
            && trimmed
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
            && (trimmed.contains('-')
                || SearchConfig::alias_with(&trimmed.to_ascii_lowercase(), extra).is_some())
        {
            return parse_alias(input, trimmed, extra);
        }
        let expr = parser::parse(input)?;
        bind::search_config(input, extra, &expr, &mut Vec::new())
    }
}

/// The names of the aliases of `extra` and [`ALIASES`], comma-separated.
fn alias_names(extra: &[Alias]) -> String {
    let names: Vec<&str> = ALIASES
        .iter()
        .chain(extra)
        .map(|a| a.name)
        .chain(COST_ALIASES.iter().map(|a| a.name))
        .collect();
    names.join(", ")
}

fn parse_alias(input: &str, name: &str, extra: &[Alias]) -> Result<SearchConfig, ConfigError> {
    let lower = name.to_ascii_lowercase();
    if let Some(c) = SearchConfig::alias_with(&lower, extra) {
        return Ok(c);
    }
    let column = input.chars().take_while(|c| c.is_whitespace()).count() + 1;
    let aliases = alias_names(extra);
    let message = if FAST_DOWNWARD_ONLY_ALIASES.contains(&lower.as_str()) {
        format!(
            "alias `{name}` needs heuristics the native planner does not have (use it with the Fast Downward backend)"
        )
    } else {
        format!("unknown alias `{name}`")
    };
    Err(error(
        input,
        column,
        message,
        &format!(
            "expected one of the aliases {aliases}, or a search such as astar(lmcut()) or lazy_greedy([ff()], preferred=[ff()])"
        ),
    ))
}

fn error(input: &str, column: usize, message: impl Into<String>, accepted: &str) -> ConfigError {
    ConfigError {
        input: input.to_string(),
        column,
        message: message.into(),
        accepted: accepted.to_string(),
    }
}
