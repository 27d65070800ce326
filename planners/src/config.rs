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

/// How operator costs are seen (Fast Downward's `cost_type`): as they are,
/// all 1, or each plus 1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CostType {
    #[default]
    Normal,
    One,
    PlusOne,
}

impl CostType {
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

/// A heuristic without parameters, which `eval_modify_costs` can wrap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlainHeuristic {
    Blind,
    GoalCount,
    HMax,
    Add,
    Ff,
    LmCut,
}

impl PlainHeuristic {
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
        factory: LandmarkFactoryKind,
        pref: bool,
        cost_type: CostType,
    },
    /// `eval_modify_costs(H, cost_type=C)` of a heuristic without
    /// parameters, `C` not normal.
    CostAdapted {
        of: PlainHeuristic,
        cost_type: CostType,
    },
}

impl HeuristicKind {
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
            HeuristicKind::CostAdapted { of, .. } => of.kind().name(),
        }
    }

    /// The cost type the heuristic sees operator costs with.
    pub fn cost_type(self) -> CostType {
        match self {
            HeuristicKind::LandmarkSum { cost_type, .. }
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
            HeuristicKind::LandmarkSum { .. } => return None,
        })
    }

    /// This heuristic with operator costs seen as `cost_type`.
    fn with_cost_type(self, cost_type: CostType) -> HeuristicKind {
        match self {
            HeuristicKind::LandmarkSum { factory, pref, .. } => HeuristicKind::LandmarkSum {
                factory,
                pref,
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
            HeuristicKind::Blind | HeuristicKind::HMax | HeuristicKind::LmCut
        )
    }
}

impl fmt::Display for HeuristicKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let inner = match *self {
            HeuristicKind::LandmarkSum { factory, pref, .. } => {
                format!("landmark_sum(lm_factory={factory}, pref={pref})")
            }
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
}

/// A parsed search configuration.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct SearchConfig {
    pub engine: Engine,
    /// The evaluated heuristics (one for `astar`; several alternate in the
    /// greedy and weighted searches, as Fast Downward's alternation open list).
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
        }
    }

    /// Whether this configuration guarantees optimal plans.
    pub fn is_optimal(&self) -> bool {
        self.engine == Engine::AStar && self.heuristics.iter().all(|h| h.is_admissible())
    }
}

impl fmt::Display for SearchConfig {
    /// The canonical Fast Downward form (aliases are written expanded).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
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
            Engine::AStar => write!(f, "astar({hs}{opts})"),
            Engine::EagerGreedy => write!(f, "eager_greedy([{hs}]{pref}{opts})"),
            Engine::LazyGreedy => write!(f, "lazy_greedy([{hs}]{pref}{opts})"),
            Engine::EagerWAStar => {
                write!(f, "eager_wastar([{hs}]{pref}, w={}{opts})", self.weight)
            }
            Engine::LazyWAStar => write!(f, "lazy_wastar([{hs}]{pref}, w={}{opts})", self.weight),
        }
    }
}

/// A configuration string that could not be parsed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message} at column {column} of `{input}`; {accepted}")]
pub struct ConfigError {
    pub input: String,
    /// 1-based column of the offending character.
    pub column: usize,
    pub message: String,
    /// What is accepted at that point, e.g. "expected one of: astar, ...".
    pub accepted: String,
}

// ---------------------------------------------------------------------------
// Parsing.
//
// A configuration string is tokenized, parsed by recursive descent into a
// small expression tree (calls with positional and keyword arguments,
// lists, integers, names, strings), and the tree is then checked against
// the signatures of the engines and heuristics the native planner
// supports. The signatures and their positional order are Fast Downward's
// (as printed by `downward --help lazy_greedy` etc.), so a string Fast
// Downward accepts for these engines means the same here; options we do not
// implement are accepted only with Fast Downward's default value, and
// anything else is a [`ConfigError`] that says what is accepted there.

/// The aliases the native planner accepts (also in `--search`, for
/// convenience), with the configuration each stands for.
///
/// - `seq-opt-lmcut` is Fast Downward's alias of the same name.
/// - `lama-first` is Fast Downward's alias of the same name ([`LAMA_FIRST`]).
/// - `armplan-sat` is a cheaper satisficing configuration: lazy greedy
///   search alternating between FF and goal count (goal facts are the
///   simplest landmarks; no landmark graph is built), with FF's helpful
///   actions as preferred operators and Fast Downward's boost of 1000, on
///   the real operator costs.
pub const ALIASES: [(&str, &str); 3] = [
    ("seq-opt-lmcut", "astar(lmcut())"),
    ("lama-first", LAMA_FIRST),
    (
        "armplan-sat",
        "lazy_greedy([ff(), goalcount()], preferred=[ff()])",
    ),
];

/// Fast Downward's `lama-first`, as its driver defines it: lazy greedy
/// search alternating FF and the landmark-sum heuristic with RHW landmarks
/// and reasonable orderings, both on unit costs, with the preferred
/// operators of both (the landmark heuristic gives none with `pref=false`).
pub const LAMA_FIRST: &str = "let(hlm, eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()),pref=false),cost_type=one), let(hff, eval_modify_costs(ff(),cost_type=one), lazy_greedy([hff,hlm],preferred=[hff,hlm], cost_type=one,reopen_closed=false)))";

/// Fast Downward aliases that need components the native planner lacks.
const FAST_DOWNWARD_ONLY_ALIASES: [&str; 5] = [
    "lama",
    "seq-sat-lama-2011",
    "seq-opt-bjolp",
    "seq-sat-fd-autotune-1",
    "seq-sat-fd-autotune-2",
];

/// Deepest nesting of parentheses and brackets accepted; real
/// configurations nest three or four levels, and the limit keeps the
/// recursive parser's stack bounded on hostile input.
const MAX_DEPTH: usize = 64;

impl SearchConfig {
    /// The configuration of an alias (see [`ALIASES`]).
    pub fn alias(name: &str) -> Option<SearchConfig> {
        let (_, expansion) = ALIASES.iter().find(|(a, _)| *a == name)?;
        let mut c = SearchConfig::parse(expansion).ok()?;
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
    /// `lmcut()`, `landmark_sum(lm_factory=F, pref=B)` (or `lmcount`) with
    /// `F` `lm_rhw()` or `lm_reasonable_orders_hps(lm_rhw())`,
    /// `eval_modify_costs(H, cost_type=C)`, or a name bound by `let`; the
    /// searches also take `cost_type=`, `reopen_closed=`, `boost=` and
    /// `bound=`; arguments by position (in Fast
    /// Downward's order) or by keyword; names case-insensitive; whitespace
    /// anywhere between tokens.
    pub fn parse(input: &str) -> Result<SearchConfig, ConfigError> {
        let trimmed = input.trim();
        if !trimmed.is_empty()
            && trimmed
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
            && trimmed.contains('-')
        {
            return parse_alias(input, trimmed);
        }
        let tokens = tokenize(input)?;
        let mut p = Parser {
            input,
            tokens: &tokens,
            pos: 0,
        };
        let expr = p.expr(0)?;
        let end = p.peek();
        if end.tok != Tok::End {
            return Err(error(
                input,
                end.col,
                format!("unexpected {} after the configuration", end.tok.describe()),
                "expected the end of the configuration",
            ));
        }
        let mut env = Vec::new();
        search_config(input, &expr, &mut env)
    }
}

fn parse_alias(input: &str, name: &str) -> Result<SearchConfig, ConfigError> {
    let lower = name.to_ascii_lowercase();
    if let Some(c) = SearchConfig::alias(&lower) {
        return Ok(c);
    }
    let column = input.chars().take_while(|c| c.is_whitespace()).count() + 1;
    let aliases = ALIASES.map(|(a, _)| a).join(", ");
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

#[derive(Clone, Debug, PartialEq, Eq)]
enum Tok {
    Ident(String),
    Int(i64),
    Str(String),
    LParen,
    RParen,
    LBracket,
    RBracket,
    Comma,
    Equals,
    End,
}

impl Tok {
    fn describe(&self) -> String {
        match self {
            Tok::Ident(s) => format!("name `{s}`"),
            Tok::Int(i) => format!("number `{i}`"),
            Tok::Str(s) => format!("string \"{s}\""),
            Tok::LParen => "`(`".into(),
            Tok::RParen => "`)`".into(),
            Tok::LBracket => "`[`".into(),
            Tok::RBracket => "`]`".into(),
            Tok::Comma => "`,`".into(),
            Tok::Equals => "`=`".into(),
            Tok::End => "end of the configuration".into(),
        }
    }
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    /// 1-based column, in characters.
    col: usize,
}

fn tokenize(input: &str) -> Result<Vec<Token>, ConfigError> {
    let chars: Vec<char> = input.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let col = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        let single = match c {
            '(' => Some(Tok::LParen),
            ')' => Some(Tok::RParen),
            '[' => Some(Tok::LBracket),
            ']' => Some(Tok::RBracket),
            ',' => Some(Tok::Comma),
            '=' => Some(Tok::Equals),
            _ => None,
        };
        if let Some(tok) = single {
            tokens.push(Token { tok, col });
            i += 1;
        } else if c.is_ascii_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let word: String = chars[start..i].iter().collect();
            tokens.push(Token {
                tok: Tok::Ident(word.to_ascii_lowercase()),
                col,
            });
        } else if c.is_ascii_digit()
            || (c == '-' && chars.get(i + 1).is_some_and(char::is_ascii_digit))
        {
            let start = i;
            i += 1;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if chars.get(i) == Some(&'.') {
                return Err(error(
                    input,
                    col,
                    "the native planner takes whole numbers only",
                    "expected an integer, as Fast Downward does for w and boost",
                ));
            }
            let text: String = chars[start..i].iter().collect();
            let value = text.parse::<i64>().map_err(|_| {
                error(
                    input,
                    col,
                    format!("number `{text}` is too large"),
                    "expected a smaller integer",
                )
            })?;
            tokens.push(Token {
                tok: Tok::Int(value),
                col,
            });
        } else if c == '"' {
            let start = i + 1;
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                i += 1;
            }
            if i == chars.len() {
                return Err(error(
                    input,
                    col,
                    "unterminated string",
                    "expected a closing `\"`",
                ));
            }
            let text: String = chars[start..i].iter().collect();
            i += 1;
            tokens.push(Token {
                tok: Tok::Str(text),
                col,
            });
        } else {
            return Err(error(
                input,
                col,
                format!("unexpected character `{c}`"),
                "expected a name, a number, `(`, `)`, `[`, `]`, `,` or `=`",
            ));
        }
    }
    tokens.push(Token {
        tok: Tok::End,
        col: chars.len() + 1,
    });
    Ok(tokens)
}

/// The parsed expression tree, before checking against signatures.
#[derive(Clone, Debug)]
enum Expr {
    Call {
        name: String,
        col: usize,
        args: Vec<Arg>,
    },
    List {
        items: Vec<Expr>,
        col: usize,
    },
    Int(i64, usize),
    Name(String, usize),
    Str(String, usize),
}

impl Expr {
    fn col(&self) -> usize {
        match self {
            Expr::Call { col, .. } | Expr::List { col, .. } => *col,
            Expr::Int(_, c) | Expr::Name(_, c) | Expr::Str(_, c) => *c,
        }
    }
}

#[derive(Clone, Debug)]
struct Arg {
    key: Option<(String, usize)>,
    value: Expr,
}

struct Parser<'a> {
    input: &'a str,
    tokens: &'a [Token],
    pos: usize,
}

impl Parser<'_> {
    fn peek(&self) -> &Token {
        // The token list always ends with `End`, and `pos` never passes it.
        &self.tokens[self.pos.min(self.tokens.len() - 1)]
    }

    fn next(&mut self) -> Token {
        let t = self.peek().clone();
        if t.tok != Tok::End {
            self.pos += 1;
        }
        t
    }

    fn unexpected(&self, t: &Token, expected: &str) -> ConfigError {
        error(
            self.input,
            t.col,
            format!("unexpected {}", t.tok.describe()),
            &format!("expected {expected}"),
        )
    }

    fn expr(&mut self, depth: usize) -> Result<Expr, ConfigError> {
        let t = self.next();
        if depth > MAX_DEPTH {
            return Err(error(
                self.input,
                t.col,
                "configuration nested too deeply",
                &format!("expected at most {MAX_DEPTH} levels of parentheses and brackets"),
            ));
        }
        match t.tok {
            Tok::Ident(name) => {
                if self.peek().tok != Tok::LParen {
                    return Ok(Expr::Name(name, t.col));
                }
                self.next();
                let mut args = Vec::new();
                if self.peek().tok == Tok::RParen {
                    self.next();
                    return Ok(Expr::Call {
                        name,
                        col: t.col,
                        args,
                    });
                }
                loop {
                    let key = match (&self.peek().tok, self.tokens.get(self.pos + 1).map(|t| &t.tok)) {
                        (Tok::Ident(k), Some(Tok::Equals)) => {
                            let k = (k.clone(), self.peek().col);
                            self.pos += 2;
                            Some(k)
                        }
                        _ => None,
                    };
                    let value = self.expr(depth + 1)?;
                    args.push(Arg { key, value });
                    let sep = self.next();
                    match sep.tok {
                        Tok::Comma => continue,
                        Tok::RParen => break,
                        _ => return Err(self.unexpected(&sep, "`,` or `)`")),
                    }
                }
                Ok(Expr::Call {
                    name,
                    col: t.col,
                    args,
                })
            }
            Tok::LBracket => {
                let mut items = Vec::new();
                if self.peek().tok == Tok::RBracket {
                    self.next();
                    return Ok(Expr::List { items, col: t.col });
                }
                loop {
                    items.push(self.expr(depth + 1)?);
                    let sep = self.next();
                    match sep.tok {
                        Tok::Comma => continue,
                        Tok::RBracket => break,
                        _ => return Err(self.unexpected(&sep, "`,` or `]`")),
                    }
                }
                Ok(Expr::List { items, col: t.col })
            }
            Tok::Int(v) => Ok(Expr::Int(v, t.col)),
            Tok::Str(s) => Ok(Expr::Str(s, t.col)),
            _ => Err(self.unexpected(
                &t,
                "a search such as astar(lmcut()), a heuristic such as ff(), a list `[...]` or a number",
            )),
        }
    }
}

/// What a parameter of an engine accepts.
#[derive(Clone, Copy, Debug)]
enum ParamKind {
    /// One heuristic.
    Eval,
    /// A list `[...]` of heuristics.
    EvalList,
    /// A non-negative integer weight.
    Weight,
    /// An option we do not implement, accepted only with Fast Downward's
    /// default value (written as Fast Downward writes it).
    Default(&'static str),
    /// Any integer (`random_seed`: it matters only with randomization,
    /// which is off).
    AnyInt,
    /// Any string (`description`: a label for logs).
    AnyStr,
    /// `silent`, `normal`, `verbose` or `debug` (the native planner does
    /// not log, so any level is accepted).
    Verbosity,
    /// Not supported at all (`lazy_evaluator`).
    Unsupported,
    /// `normal`, `one` or `plusone`.
    CostTypeP,
    /// `true` or `false` (`reopen_closed`).
    Flag,
    /// A non-negative integer (`boost`).
    Boost,
    /// A non-negative integer or `infinity` (`bound`).
    Bound,
}

#[derive(Clone, Copy, Debug)]
struct Param {
    name: &'static str,
    kind: ParamKind,
    required: bool,
}

const fn p(name: &'static str, kind: ParamKind) -> Param {
    Param {
        name,
        kind,
        required: false,
    }
}

const fn req(name: &'static str, kind: ParamKind) -> Param {
    Param {
        name,
        kind,
        required: true,
    }
}

use ParamKind::{
    AnyInt, AnyStr, Boost, Bound, CostTypeP, Default as Def, Eval, EvalList, Flag, Unsupported,
    Verbosity, Weight,
};

const ASTAR_PARAMS: &[Param] = &[
    req("eval", Eval),
    p("lazy_evaluator", Unsupported),
    p("pruning", Def("null()")),
    p("cost_type", CostTypeP),
    p("bound", Bound),
    p("max_time", Def("infinity")),
    p("description", AnyStr),
    p("verbosity", Verbosity),
];
const EAGER_GREEDY_PARAMS: &[Param] = &[
    req("evals", EvalList),
    p("preferred", EvalList),
    p("boost", Boost),
    p("pruning", Def("null()")),
    p("cost_type", CostTypeP),
    p("bound", Bound),
    p("max_time", Def("infinity")),
    p("description", AnyStr),
    p("verbosity", Verbosity),
];
const LAZY_GREEDY_PARAMS: &[Param] = &[
    req("evals", EvalList),
    p("boost", Boost),
    p("reopen_closed", Flag),
    p("preferred", EvalList),
    p("randomize_successors", Def("false")),
    p("preferred_successors_first", Def("false")),
    p("random_seed", AnyInt),
    p("cost_type", CostTypeP),
    p("bound", Bound),
    p("max_time", Def("infinity")),
    p("description", AnyStr),
    p("verbosity", Verbosity),
];
const EAGER_WASTAR_PARAMS: &[Param] = &[
    req("evals", EvalList),
    p("preferred", EvalList),
    p("reopen_closed", Flag),
    p("boost", Boost),
    p("w", Weight),
    p("pruning", Def("null()")),
    p("cost_type", CostTypeP),
    p("bound", Bound),
    p("max_time", Def("infinity")),
    p("description", AnyStr),
    p("verbosity", Verbosity),
];
const LAZY_WASTAR_PARAMS: &[Param] = &[
    req("evals", EvalList),
    p("preferred", EvalList),
    p("reopen_closed", Flag),
    p("boost", Boost),
    p("w", Weight),
    p("randomize_successors", Def("false")),
    p("preferred_successors_first", Def("false")),
    p("random_seed", AnyInt),
    p("cost_type", CostTypeP),
    p("bound", Bound),
    p("max_time", Def("infinity")),
    p("description", AnyStr),
    p("verbosity", Verbosity),
];

const ENGINES: [(&str, Engine, &[Param]); 5] = [
    ("astar", Engine::AStar, ASTAR_PARAMS),
    ("eager_greedy", Engine::EagerGreedy, EAGER_GREEDY_PARAMS),
    ("lazy_greedy", Engine::LazyGreedy, LAZY_GREEDY_PARAMS),
    ("eager_wastar", Engine::EagerWAStar, EAGER_WASTAR_PARAMS),
    ("lazy_wastar", Engine::LazyWAStar, LAZY_WASTAR_PARAMS),
];

fn accepted_searches() -> String {
    let aliases = ALIASES.map(|(a, _)| a).join(", ");
    format!(
        "expected one of: astar(H), eager_greedy([H, ...]), lazy_greedy([H, ...]), eager_wastar([H, ...], w=N), lazy_wastar([H, ...], w=N), let(NAME, H, SEARCH), or an alias: {aliases}"
    )
}

fn accepted_heuristics(env: &[(String, HeuristicKind)]) -> String {
    let hs = HeuristicKind::ALL.map(|h| h.to_string()).join(", ")
        + ", landmark_sum(lm_factory=F, pref=P), eval_modify_costs(H, cost_type=C)";
    if env.is_empty() {
        format!("expected one of: {hs}")
    } else {
        let names: Vec<&str> = env.iter().map(|(n, _)| n.as_str()).collect();
        format!(
            "expected one of: {hs}, or a name bound by let: {}",
            names.join(", ")
        )
    }
}

fn search_config(
    input: &str,
    expr: &Expr,
    env: &mut Vec<(String, HeuristicKind)>,
) -> Result<SearchConfig, ConfigError> {
    let Expr::Call { name, col, args } = expr else {
        return Err(error(
            input,
            expr.col(),
            "expected a search engine call",
            &accepted_searches(),
        ));
    };
    if name == "let" {
        return let_binding(input, *col, args, env);
    }
    if name == "iterated" {
        return iterated(input, *col, args, env);
    }
    let Some(&(engine_name, engine, params)) = ENGINES.iter().find(|(n, _, _)| n == name) else {
        let message = if HeuristicKind::ALL.iter().any(|h| h.name() == name) {
            format!("`{name}()` is a heuristic, not a search engine (try astar({name}()))")
        } else {
            format!("unknown search engine `{name}`")
        };
        return Err(error(input, *col, message, &accepted_searches()));
    };
    let bound = bind_args(input, engine_name, *col, params, args)?;
    let mut config = SearchConfig {
        engine,
        heuristics: Vec::new(),
        preferred: Vec::new(),
        weight: 1,
        alias: None,
        options: SearchOptions::default(),
        phases: Vec::new(),
    };
    for (param, value) in params.iter().zip(&bound) {
        let Some(value) = value else { continue };
        match param.kind {
            Eval => config.heuristics = vec![heuristic(input, value, env)?],
            EvalList => {
                let list = heuristic_list(input, engine_name, param.name, value, env)?;
                if param.name == "evals" {
                    if list.is_empty() {
                        return Err(error(
                            input,
                            value.col(),
                            format!("{engine_name} needs at least one heuristic"),
                            &accepted_heuristics(env),
                        ));
                    }
                    config.heuristics = list;
                } else {
                    config.preferred = list;
                }
            }
            Weight => {
                let Expr::Int(w, c) = value else {
                    return Err(error(
                        input,
                        value.col(),
                        "the weight must be a number",
                        "expected a non-negative integer, e.g. w=5",
                    ));
                };
                config.weight = u32::try_from(*w).map_err(|_| {
                    error(
                        input,
                        *c,
                        format!("weight {w} is out of range"),
                        "expected a non-negative integer below 2^32",
                    )
                })?;
            }
            Def(default) => {
                if render(value) != default {
                    return Err(error(
                        input,
                        value.col(),
                        format!(
                            "the native planner supports only {}={default} for {engine_name} (Fast Downward's default)",
                            param.name
                        ),
                        &format!("expected {default}, or leave {} out", param.name),
                    ));
                }
            }
            AnyInt => {
                if !matches!(value, Expr::Int(..)) {
                    return Err(error(
                        input,
                        value.col(),
                        format!("{} must be an integer", param.name),
                        "expected an integer",
                    ));
                }
            }
            AnyStr => {
                if !matches!(value, Expr::Str(..)) {
                    return Err(error(
                        input,
                        value.col(),
                        format!("{} must be a string", param.name),
                        "expected a string in double quotes",
                    ));
                }
            }
            Verbosity => {
                let ok = matches!(value, Expr::Name(n, _) if ["silent", "normal", "verbose", "debug"].contains(&n.as_str()));
                if !ok {
                    return Err(error(
                        input,
                        value.col(),
                        "unknown verbosity",
                        "expected one of: silent, normal, verbose, debug",
                    ));
                }
            }
            Unsupported => {
                return Err(error(
                    input,
                    value.col(),
                    format!("{} is not supported by the native planner", param.name),
                    &format!("expected no {} argument", param.name),
                ));
            }
            CostTypeP => config.options.cost_type = cost_type(input, value)?,
            Flag => config.options.reopen_closed = Some(flag(input, param.name, value)?),
            Boost => {
                let b = non_negative(input, param.name, value)?;
                config.options.boost = Some(i64::try_from(b).unwrap_or(i64::MAX));
            }
            Bound => {
                config.options.bound = match value {
                    Expr::Name(n, _) if n == "infinity" => None,
                    _ => Some(non_negative(input, param.name, value)?),
                }
            }
        }
    }
    // Values equal to the engine's defaults are stored as defaults.
    let defaults = crate::search::EngineSpec::for_config(&SearchConfig {
        options: SearchOptions::default(),
        phases: Vec::new(),
        ..config.clone()
    });
    if config.options.reopen_closed == Some(defaults.reopen_closed) {
        config.options.reopen_closed = None;
    }
    if config.options.boost == Some(defaults.boost) {
        config.options.boost = None;
    }
    Ok(config)
}

/// `iterated([S1, ...], repeat_last=, continue_on_fail=)`.
fn iterated(
    input: &str,
    col: usize,
    args: &[Arg],
    env: &mut Vec<(String, HeuristicKind)>,
) -> Result<SearchConfig, ConfigError> {
    const PARAMS: &[Param] = &[
        req("algorithm_configs", EvalList),
        p("pass_bound", Def("true")),
        p("repeat_last", Flag),
        p("continue_on_fail", Flag),
        p("continue_on_solve", Def("true")),
        p("cost_type", Def("normal")),
        p("bound", Def("infinity")),
        p("max_time", Def("infinity")),
        p("description", AnyStr),
        p("verbosity", Verbosity),
    ];
    let bound = bind_args(input, "iterated", col, PARAMS, args)?;
    check_plain_params(input, "iterated", PARAMS, &bound)?;
    let list = bound[0].expect("required");
    let Expr::List { items, .. } = list else {
        return Err(error(
            input,
            list.col(),
            "the searches of iterated must be a list in brackets",
            "expected iterated([SEARCH, ...])",
        ));
    };
    if items.is_empty() {
        return Err(error(
            input,
            list.col(),
            "iterated needs at least one search",
            &accepted_searches(),
        ));
    }
    let mut phases = Vec::with_capacity(items.len());
    for item in items {
        let phase = search_config(input, item, env)?;
        if !phase.phases.is_empty() {
            return Err(error(
                input,
                item.col(),
                "iterated searches cannot be nested",
                "expected a single search",
            ));
        }
        phases.push(phase);
    }
    let mut config = phases[0].clone();
    config.options.repeat_last = match bound[2] {
        Some(v) => flag(input, "repeat_last", v)?,
        None => false,
    };
    config.options.continue_on_fail = match bound[3] {
        Some(v) => flag(input, "continue_on_fail", v)?,
        None => false,
    };
    config.phases = phases;
    Ok(config)
}

fn cost_type(input: &str, value: &Expr) -> Result<CostType, ConfigError> {
    match value {
        Expr::Name(n, _) if n == "normal" => Ok(CostType::Normal),
        Expr::Name(n, _) if n == "one" => Ok(CostType::One),
        Expr::Name(n, _) if n == "plusone" => Ok(CostType::PlusOne),
        _ => Err(error(
            input,
            value.col(),
            "unknown cost_type",
            "expected one of: normal, one, plusone",
        )),
    }
}

fn flag(input: &str, name: &str, value: &Expr) -> Result<bool, ConfigError> {
    match value {
        Expr::Name(n, _) if n == "true" => Ok(true),
        Expr::Name(n, _) if n == "false" => Ok(false),
        _ => Err(error(
            input,
            value.col(),
            format!("{name} must be true or false"),
            "expected true or false",
        )),
    }
}

fn non_negative(input: &str, name: &str, value: &Expr) -> Result<u64, ConfigError> {
    match value {
        Expr::Int(v, _) if *v >= 0 => Ok(*v as u64),
        _ => Err(error(
            input,
            value.col(),
            format!("{name} must be a non-negative integer"),
            "expected a non-negative integer",
        )),
    }
}

/// `landmark_sum(...)` / `lmcount(...)` and `eval_modify_costs(...)`.
fn parameterized_heuristic(
    input: &str,
    name: &str,
    col: usize,
    args: &[Arg],
    env: &[(String, HeuristicKind)],
) -> Result<HeuristicKind, ConfigError> {
    if name == "eval_modify_costs" {
        const PARAMS: &[Param] = &[
            req("nested", Eval),
            p("cost_type", CostTypeP),
            p("cache_estimates", Def("true")),
            p("description", AnyStr),
            p("verbosity", Verbosity),
        ];
        let bound = bind_args(input, name, col, PARAMS, args)?;
        check_plain_params(input, name, PARAMS, &bound)?;
        let nested = heuristic(input, bound[0].expect("required"), env)?;
        let ct = match bound[1] {
            Some(v) => cost_type(input, v)?,
            None => CostType::Normal,
        };
        return Ok(nested.with_cost_type(ct));
    }
    const PARAMS: &[Param] = &[
        req("lm_factory", Eval),
        p("pref", Flag),
        p("prog_goal", Def("true")),
        p("prog_gn", Def("true")),
        p("prog_r", Def("true")),
        p("axioms", Def("approximate_negative_cycles")),
        p("cache_estimates", Def("true")),
        p("description", AnyStr),
        p("verbosity", Verbosity),
    ];
    let bound = bind_args(input, name, col, PARAMS, args)?;
    check_plain_params(input, name, PARAMS, &bound)?;
    let factory = landmark_factory(input, bound[0].expect("required"))?;
    let pref = match bound[1] {
        Some(v) => flag(input, "pref", v)?,
        None => false,
    };
    Ok(HeuristicKind::LandmarkSum {
        factory,
        pref,
        cost_type: CostType::Normal,
    })
}

/// Checks the parameters of kinds `Def`, `AnyStr` and `Verbosity`.
fn check_plain_params(
    input: &str,
    name: &str,
    params: &[Param],
    bound: &[Option<&Expr>],
) -> Result<(), ConfigError> {
    for (param, value) in params.iter().zip(bound) {
        let Some(value) = value else { continue };
        match param.kind {
            Def(default) if render(value) != default => {
                return Err(error(
                    input,
                    value.col(),
                    format!(
                        "the native planner supports only {}={default} for {name} (Fast Downward's default)",
                        param.name
                    ),
                    &format!("expected {default}, or leave {} out", param.name),
                ));
            }
            AnyStr if !matches!(value, Expr::Str(..)) => {
                return Err(error(
                    input,
                    value.col(),
                    format!("{} must be a string", param.name),
                    "expected a string in double quotes",
                ));
            }
            Verbosity if !matches!(value, Expr::Name(n, _) if ["silent", "normal", "verbose", "debug"].contains(&n.as_str())) =>
            {
                return Err(error(
                    input,
                    value.col(),
                    "unknown verbosity",
                    "expected one of: silent, normal, verbose, debug",
                ));
            }
            _ => {}
        }
    }
    Ok(())
}

/// `lm_rhw()` or `lm_reasonable_orders_hps(lm_rhw())`.
fn landmark_factory(input: &str, expr: &Expr) -> Result<LandmarkFactoryKind, ConfigError> {
    const ACCEPTED: &str = "expected lm_rhw() or lm_reasonable_orders_hps(lm_rhw())";
    let Expr::Call { name, col, args } = expr else {
        return Err(error(
            input,
            expr.col(),
            "expected a landmark factory",
            ACCEPTED,
        ));
    };
    let only_options = |args: &[Arg], skip: usize| -> Result<(), ConfigError> {
        for a in args.iter().skip(skip) {
            let ok = match &a.key {
                Some((k, _)) if k == "verbosity" => true,
                Some((k, _)) if k == "use_orders" || k == "disjunctive_landmarks" => {
                    render(&a.value) == "true"
                }
                _ => false,
            };
            if !ok {
                return Err(error(
                    input,
                    a.value.col(),
                    format!("unsupported argument of {name}"),
                    "expected only Fast Downward's defaults",
                ));
            }
        }
        Ok(())
    };
    match name.as_str() {
        "lm_rhw" => {
            only_options(args, 0)?;
            Ok(LandmarkFactoryKind::Rhw)
        }
        "lm_reasonable_orders_hps" => {
            let Some(first) = args.first().filter(|a| {
                a.key.is_none() || a.key.as_ref().is_some_and(|(k, _)| k == "lm_factory")
            }) else {
                return Err(error(
                    input,
                    *col,
                    "lm_reasonable_orders_hps needs a landmark factory",
                    ACCEPTED,
                ));
            };
            if landmark_factory(input, &first.value)? != LandmarkFactoryKind::Rhw {
                return Err(error(
                    input,
                    first.value.col(),
                    "unsupported landmark factory",
                    ACCEPTED,
                ));
            }
            only_options(args, 1)?;
            Ok(LandmarkFactoryKind::RhwReasonable)
        }
        _ => Err(error(
            input,
            *col,
            format!("unknown landmark factory `{name}`"),
            ACCEPTED,
        )),
    }
}

/// `let(name, heuristic, search)`.
fn let_binding(
    input: &str,
    col: usize,
    args: &[Arg],
    env: &mut Vec<(String, HeuristicKind)>,
) -> Result<SearchConfig, ConfigError> {
    if let Some(a) = args.iter().find(|a| a.key.is_some()) {
        let (k, c) = a.key.clone().unwrap_or_default();
        return Err(error(
            input,
            c,
            format!("let takes no keyword arguments (got `{k}=`)"),
            "expected let(NAME, H, SEARCH)",
        ));
    }
    if args.len() != 3 {
        return Err(error(
            input,
            col,
            format!("let takes 3 arguments, got {}", args.len()),
            "expected let(NAME, H, SEARCH)",
        ));
    }
    let Expr::Name(name, _) = &args[0].value else {
        return Err(error(
            input,
            args[0].value.col(),
            "the first argument of let must be a name",
            "expected let(NAME, H, SEARCH), e.g. let(h, ff(), lazy_greedy([h], preferred=[h]))",
        ));
    };
    let kind = heuristic(input, &args[1].value, env)?;
    env.push((name.clone(), kind));
    let result = search_config(input, &args[2].value, env);
    env.pop();
    result
}

/// Matches arguments to `params`: positional ones in order, then keyword
/// ones by name. Returns one optional value per parameter.
fn bind_args<'e>(
    input: &str,
    engine: &str,
    col: usize,
    params: &[Param],
    args: &'e [Arg],
) -> Result<Vec<Option<&'e Expr>>, ConfigError> {
    let mut bound: Vec<Option<&Expr>> = vec![None; params.len()];
    let names: Vec<&str> = params.iter().map(|p| p.name).collect();
    let mut seen_keyword = false;
    for (i, arg) in args.iter().enumerate() {
        let index = match &arg.key {
            None => {
                if seen_keyword {
                    return Err(error(
                        input,
                        arg.value.col(),
                        "positional argument after a keyword argument",
                        &format!("expected a keyword argument, one of: {}", names.join(", ")),
                    ));
                }
                if i >= params.len() {
                    return Err(error(
                        input,
                        arg.value.col(),
                        format!("too many arguments to {engine}"),
                        &format!(
                            "expected at most {} arguments: {}",
                            params.len(),
                            names.join(", ")
                        ),
                    ));
                }
                i
            }
            Some((k, c)) => {
                seen_keyword = true;
                let Some(index) = names.iter().position(|n| n == k) else {
                    return Err(error(
                        input,
                        *c,
                        format!("unknown parameter `{k}` of {engine}"),
                        &format!("expected one of: {}", names.join(", ")),
                    ));
                };
                index
            }
        };
        if bound[index].is_some() {
            let c = arg.key.as_ref().map_or(arg.value.col(), |(_, c)| *c);
            return Err(error(
                input,
                c,
                format!("parameter `{}` of {engine} given twice", params[index].name),
                "expected each parameter at most once",
            ));
        }
        bound[index] = Some(&arg.value);
    }
    for (param, value) in params.iter().zip(&bound) {
        if param.required && value.is_none() {
            let example = if param.kind == Eval {
                "a heuristic, e.g. astar(lmcut())"
            } else {
                "a list of heuristics, e.g. [ff()]"
            };
            return Err(error(
                input,
                col,
                format!("{engine} needs the argument `{}`", param.name),
                &format!("expected {example}"),
            ));
        }
    }
    Ok(bound)
}

impl PartialEq for ParamKind {
    fn eq(&self, other: &ParamKind) -> bool {
        std::mem::discriminant(self) == std::mem::discriminant(other)
    }
}

fn heuristic(
    input: &str,
    expr: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<HeuristicKind, ConfigError> {
    match expr {
        Expr::Call { name, col, args }
            if ["landmark_sum", "lmcount", "eval_modify_costs"].contains(&name.as_str()) =>
        {
            parameterized_heuristic(input, name, *col, args, env)
        }
        Expr::Call { name, col, args } => {
            let Some(kind) = HeuristicKind::ALL.into_iter().find(|h| h.name() == name) else {
                let message = if ENGINES.iter().any(|(n, _, _)| n == name) {
                    format!("`{name}` is a search engine, not a heuristic")
                } else {
                    format!("unknown heuristic `{name}`")
                };
                return Err(error(input, *col, message, &accepted_heuristics(env)));
            };
            if let Some(a) = args.first() {
                let c = a.key.as_ref().map_or(a.value.col(), |(_, c)| *c);
                return Err(error(
                    input,
                    c,
                    format!("{name}() takes no arguments in the native planner"),
                    "expected `)`",
                ));
            }
            Ok(kind)
        }
        Expr::Name(name, col) => {
            if let Some((_, kind)) = env.iter().rev().find(|(n, _)| n == name) {
                return Ok(*kind);
            }
            let message = if HeuristicKind::ALL.iter().any(|h| h.name() == name) {
                format!("write `{name}()` with parentheses")
            } else {
                format!("unknown name `{name}`")
            };
            Err(error(input, *col, message, &accepted_heuristics(env)))
        }
        _ => Err(error(
            input,
            expr.col(),
            "expected a heuristic",
            &accepted_heuristics(env),
        )),
    }
}

fn heuristic_list(
    input: &str,
    engine: &str,
    param: &str,
    expr: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<Vec<HeuristicKind>, ConfigError> {
    let Expr::List { items, .. } = expr else {
        let hint = match expr {
            Expr::Call { name, .. } => format!(" (write [{name}()])"),
            Expr::Name(name, _) => format!(" (write [{name}])"),
            _ => String::new(),
        };
        return Err(error(
            input,
            expr.col(),
            format!("{param} of {engine} must be a list in brackets{hint}"),
            "expected `[`, as Fast Downward does",
        ));
    };
    items.iter().map(|e| heuristic(input, e, env)).collect()
}

/// An argument written back in Fast Downward's spelling, to compare with a
/// default value.
fn render(e: &Expr) -> String {
    match e {
        Expr::Call { name, args, .. } if args.is_empty() => format!("{name}()"),
        Expr::Call { name, .. } => format!("{name}(...)"),
        Expr::List { .. } => "[...]".into(),
        Expr::Int(v, _) => v.to_string(),
        Expr::Name(n, _) => n.clone(),
        Expr::Str(s, _) => format!("\"{s}\""),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use HeuristicKind::*;

    fn ok(s: &str) -> SearchConfig {
        SearchConfig::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"))
    }

    fn err(s: &str) -> ConfigError {
        match SearchConfig::parse(s) {
            Ok(c) => panic!("{s} parsed as {c:?}"),
            Err(e) => e,
        }
    }

    fn config(engine: Engine, h: &[HeuristicKind], pref: &[HeuristicKind], w: u32) -> SearchConfig {
        SearchConfig {
            engine,
            heuristics: h.to_vec(),
            preferred: pref.to_vec(),
            weight: w,
            alias: None,
            options: Default::default(),
            phases: Vec::new(),
        }
    }

    #[test]
    fn parses_the_documented_forms() {
        assert_eq!(ok("astar(lmcut())"), SearchConfig::astar(LmCut));
        assert_eq!(ok("astar(eval=blind())"), SearchConfig::astar(Blind));
        assert_eq!(
            ok("eager_greedy([ff(), goalcount()], preferred=[ff()])"),
            config(Engine::EagerGreedy, &[Ff, GoalCount], &[Ff], 1)
        );
        assert_eq!(
            ok("lazy_greedy([ff()], preferred=[ff()])"),
            SearchConfig::lazy_greedy_ff()
        );
        assert_eq!(
            ok("eager_wastar([add()], w=5)"),
            config(Engine::EagerWAStar, &[Add], &[], 5)
        );
        assert_eq!(
            ok("lazy_wastar([hmax()], w=3, preferred=[add()])"),
            config(Engine::LazyWAStar, &[HMax], &[Add], 3)
        );
    }

    #[test]
    fn ignores_whitespace_and_case() {
        assert_eq!(
            ok("  LAZY_GREEDY( [ FF( ) ] ,\n\tpreferred = [ff()] ) "),
            SearchConfig::lazy_greedy_ff()
        );
    }

    #[test]
    fn positional_arguments_follow_fast_downwards_order() {
        // lazy_greedy(evals, boost, reopen_closed, preferred, ...) and
        // lazy_wastar(evals, preferred, reopen_closed, boost, w, ...), as
        // `downward --help` prints them.
        assert_eq!(
            ok("lazy_greedy([ff()], 1000, false, [ff()])"),
            SearchConfig::lazy_greedy_ff()
        );
        assert_eq!(
            ok("lazy_wastar([ff()], [], true, 1000, 3)"),
            config(Engine::LazyWAStar, &[Ff], &[], 3)
        );
        assert_eq!(
            ok("eager_greedy([ff()], [add()], 0)"),
            config(Engine::EagerGreedy, &[Ff], &[Add], 1)
        );
    }

    #[test]
    fn accepts_fast_downward_defaults_of_unimplemented_options() {
        assert_eq!(
            ok("lazy_greedy([ff()], preferred=[ff()], boost=1000, reopen_closed=false, cost_type=normal, verbosity=silent)"),
            SearchConfig::lazy_greedy_ff()
        );
        assert_eq!(
            ok("astar(lmcut(), pruning=null(), bound=infinity, description=\"x\")"),
            SearchConfig::astar(LmCut)
        );
        let e = err("lazy_greedy([ff()], randomize_successors=true)");
        assert_eq!(e.column, 42);
        assert!(e.message.contains("only randomize_successors=false"), "{e}");
    }

    #[test]
    fn let_binds_a_heuristic_for_both_roles() {
        assert_eq!(
            ok("let(h, ff(), lazy_greedy([h], preferred=[h]))"),
            SearchConfig::lazy_greedy_ff()
        );
        assert_eq!(
            ok("let(a, add(), let(b, goalcount(), eager_greedy([a, b])))"),
            config(Engine::EagerGreedy, &[Add, GoalCount], &[], 1)
        );
        let e = err("let(h, ff(), astar(g))");
        assert_eq!(e.message, "unknown name `g`");
        assert!(e.accepted.contains("bound by let: h"), "{e}");
    }

    #[test]
    fn aliases_expand_and_remember_their_name() {
        let c = ok("seq-opt-lmcut");
        assert_eq!(c.engine, Engine::AStar);
        assert_eq!(c.heuristics, [LmCut]);
        assert_eq!(c.alias.as_deref(), Some("seq-opt-lmcut"));
        let c = ok(" armplan-sat ");
        assert_eq!(
            (c.engine, c.heuristics.as_slice(), c.preferred.as_slice()),
            (Engine::LazyGreedy, &[Ff, GoalCount][..], &[Ff][..])
        );
        let e = err("seq-sat-lama-2011");
        assert!(e.message.contains("Fast Downward backend"), "{e}");
        let e = err("seq-opt-foo");
        assert_eq!(e.message, "unknown alias `seq-opt-foo`");
        assert!(e.accepted.contains("seq-opt-lmcut"));
    }

    #[test]
    fn lama_first_is_fast_downwards_alias() {
        let c = ok("lama-first");
        let hlm = LandmarkSum {
            factory: LandmarkFactoryKind::RhwReasonable,
            pref: false,
            cost_type: CostType::One,
        };
        let hff = CostAdapted {
            of: PlainHeuristic::Ff,
            cost_type: CostType::One,
        };
        assert_eq!(c.engine, Engine::LazyGreedy);
        assert_eq!(c.heuristics, [hff, hlm]);
        assert_eq!(c.preferred, [hff, hlm]);
        assert_eq!(c.options.cost_type, CostType::One);
        // reopen_closed=false is lazy_greedy's default.
        assert_eq!(c.options.reopen_closed, None);
        assert_eq!(
            c.to_string(),
            "lazy_greedy([eval_modify_costs(ff(), cost_type=one), eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()), pref=false), cost_type=one)], preferred=[eval_modify_costs(ff(), cost_type=one), eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()), pref=false), cost_type=one)], cost_type=one)"
        );
        let mut round = ok(&c.to_string());
        round.alias = c.alias.clone();
        assert_eq!(round, c);
    }

    #[test]
    fn iterated_parses_its_phases_and_prints_them_back() {
        let c = ok("let(h, ff(), iterated([lazy_greedy([h], preferred=[h]), lazy_wastar([h], preferred=[h], w=5)], repeat_last=true))");
        assert_eq!(c.phases.len(), 2);
        assert_eq!(c.phases[0], SearchConfig::lazy_greedy_ff());
        assert_eq!(
            (c.phases[1].engine, c.phases[1].weight),
            (Engine::LazyWAStar, 5)
        );
        assert!(c.options.repeat_last && !c.options.continue_on_fail);
        // The first phase's fields stand for the iteration's.
        assert_eq!(c.engine, Engine::LazyGreedy);
        assert_eq!(
            c.to_string(),
            "iterated([lazy_greedy([ff()], preferred=[ff()]), lazy_wastar([ff()], preferred=[ff()], w=5)], repeat_last=true)"
        );
        assert_eq!(ok(&c.to_string()), c);
        let e = err("iterated([])");
        assert_eq!(e.message, "iterated needs at least one search");
        let e = err("iterated([iterated([astar(blind())])])");
        assert_eq!(e.message, "iterated searches cannot be nested");
        let e = err("iterated([astar(blind())], pass_bound=false)");
        assert!(e.message.contains("only pass_bound=true"), "{e}");
    }

    #[test]
    fn landmark_sum_and_search_options_parse() {
        assert_eq!(
            ok("astar(lmcount(lm_rhw(), pref=true))").heuristics,
            [LandmarkSum {
                factory: LandmarkFactoryKind::Rhw,
                pref: true,
                cost_type: CostType::Normal,
            }]
        );
        // eval_modify_costs with normal costs is the heuristic itself.
        assert_eq!(
            ok("astar(eval_modify_costs(ff(), cost_type=normal))").heuristics,
            [Ff]
        );
        let c = ok(
            "lazy_wastar([ff()], w=3, reopen_closed=false, boost=100, bound=40, cost_type=plusone)",
        );
        assert_eq!(
            c.options,
            SearchOptions {
                cost_type: CostType::PlusOne,
                reopen_closed: Some(false),
                boost: Some(100),
                bound: Some(40),
                ..SearchOptions::default()
            }
        );
        assert_eq!(ok(&c.to_string()), c);
        let spec = crate::search::EngineSpec::for_config(&c);
        assert_eq!(
            (spec.reopen_closed, spec.boost, spec.bound),
            (false, 100, Some(40))
        );
        let e = err("astar(landmark_sum(lm_zg()))");
        assert_eq!(e.message, "unknown landmark factory `lm_zg`");
        assert_eq!(e.column, 20);
        let e = err("astar(landmark_sum(lm_rhw(), prog_gn=false))");
        assert!(e.message.contains("only prog_gn=true"), "{e}");
        let e = err("lazy_greedy([ff()], cost_type=two)");
        assert_eq!(e.message, "unknown cost_type");
        let e = err("lazy_greedy([ff()], bound=-1)");
        assert_eq!(e.message, "bound must be a non-negative integer");
    }

    #[test]
    fn display_round_trips_through_parse() {
        let lists: [&[HeuristicKind]; 3] = [&[Ff], &[Add, GoalCount], &[]];
        for engine in [
            Engine::EagerGreedy,
            Engine::LazyGreedy,
            Engine::EagerWAStar,
            Engine::LazyWAStar,
        ] {
            for h in &lists[..2] {
                for pref in lists {
                    let w = if matches!(engine, Engine::EagerWAStar | Engine::LazyWAStar) {
                        7
                    } else {
                        1
                    };
                    let c = config(engine, h, pref, w);
                    assert_eq!(ok(&c.to_string()), c, "{c}");
                }
            }
        }
        for h in HeuristicKind::ALL {
            assert_eq!(
                ok(&SearchConfig::astar(h).to_string()),
                SearchConfig::astar(h)
            );
        }
    }

    #[test]
    fn errors_point_at_the_problem_and_list_what_is_accepted() {
        let e = err("astra(lmcut())");
        assert_eq!(
            (e.column, e.message.as_str()),
            (1, "unknown search engine `astra`")
        );
        assert!(e.accepted.contains("astar(H)") && e.accepted.contains("lazy_greedy"));
        let e = err("astar(lmcount2())");
        assert_eq!(
            (e.column, e.message.as_str()),
            (7, "unknown heuristic `lmcount2`")
        );
        assert!(e.accepted.contains("lmcut()") && e.accepted.contains("goalcount()"));
        let e = err("eager_greedy(ff())");
        assert_eq!(e.column, 14);
        assert!(e.message.contains("write [ff()]"), "{e}");
        let e = err("eager_wastar([ff()], w=2.5)");
        assert_eq!(e.column, 24);
        let e = err("eager_wastar([ff()], w=-1)");
        assert!(e.message.contains("out of range"), "{e}");
        let e = err("astar()");
        assert_eq!(e.message, "astar needs the argument `eval`");
        let e = err("astar(lmcut()) x");
        assert_eq!(
            (e.column, e.message.as_str()),
            (16, "unexpected name `x` after the configuration")
        );
        let e = err("astar(lmcut()");
        assert_eq!(e.column, 14);
        assert!(e.accepted.contains("`)`"));
        let e = err("astar(lmcut(), eval=ff())");
        assert!(e.message.contains("given twice"), "{e}");
        let e = err("astar(lmcut(), 1, 2, 3, 4, 5, 6, 7, 8)");
        assert!(e.message.contains("too many arguments"), "{e}");
        let e = err("lazy_greedy([ff()], prefered=[ff()])");
        assert_eq!(e.message, "unknown parameter `prefered` of lazy_greedy");
        assert!(e.accepted.contains("preferred"));
        let e = err("eager_greedy([])");
        assert!(e.message.contains("at least one heuristic"), "{e}");
        let e = err("ff()");
        assert!(e.message.contains("is a heuristic"), "{e}");
        let e = err("astar(lmcut(cost_type=one))");
        assert!(e.message.contains("takes no arguments"), "{e}");
        let e = err("astar(lmcut)");
        assert_eq!(e.message, "write `lmcut()` with parentheses");
        let e = err("");
        assert_eq!(e.column, 1);
        let e = err("astar(lmcut()) ;");
        assert_eq!(e.message, "unexpected character `;`");
        // The Display form names the column and the alternatives.
        assert_eq!(
            err("astar(foo())").to_string(),
            "unknown heuristic `foo` at column 7 of `astar(foo())`; expected one of: blind(), goalcount(), hmax(), add(), ff(), lmcut(), landmark_sum(lm_factory=F, pref=P), eval_modify_costs(H, cost_type=C)"
        );
    }

    #[test]
    fn hostile_input_is_an_error_not_a_crash() {
        let deep = "astar(".repeat(100_000);
        let e = err(&deep);
        assert!(e.message.contains("nested too deeply"), "{e}");
        let brackets = "[".repeat(100_000);
        assert!(SearchConfig::parse(&brackets).is_err());
        assert!(SearchConfig::parse("astar(\"unterminated").is_err());
        assert!(SearchConfig::parse("eager_wastar([ff()], w=99999999999999999999999)").is_err());
        assert!(SearchConfig::parse("é(ß)").is_err());
    }
}
