//! Binds the generic engines `eager(OPEN, ...)` and `lazy(OPEN, ...)`,
//! their open lists and the evaluators `g()`, `sum` and `weight`, in Fast
//! Downward's parameter order.

use super::bind::{bind_args, check_plain, cost_type, flag, heuristic, non_negative};
use super::open_list::{Evaluator, OpenListKind, GLOBAL_SEED};
use super::options::ParamKind::{
    AnyInt, AnyStr, Bound, CostTypeP, Default as Def, Eval, EvalList, Flag, Verbosity,
};
use super::options::{p, req, Param};
use super::parser::{Arg, Expr};
use super::{error, ConfigError, Engine, HeuristicKind, SearchConfig, SearchOptions};

const ACCEPTED_OPEN: &str =
    "expected one of: single(E), tiebreaking([E, ...]), alt([OPEN, ...]), type_based([E, ...])";

const EAGER_PARAMS: &[Param] = &[
    req("open", Eval),
    p("reopen_closed", Flag),
    p("f_eval", Eval),
    p("preferred", EvalList),
    p("pruning", Def("null()")),
    p("cost_type", CostTypeP),
    p("bound", Bound),
    p("max_time", Def("infinity")),
    p("description", AnyStr),
    p("verbosity", Verbosity),
];

const LAZY_PARAMS: &[Param] = &[
    req("open", Eval),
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

/// `eager(open, reopen_closed, f_eval, preferred, ...)` or `lazy(open,
/// reopen_closed, preferred, ...)`. `f_eval` is checked and dropped: in
/// Fast Downward it only adds f-value lines to the log.
pub(super) fn generic_engine(
    input: &str,
    name: &str,
    col: usize,
    args: &[Arg],
    env: &[(String, HeuristicKind)],
) -> Result<SearchConfig, ConfigError> {
    let (engine, params) = if name == "eager" {
        (Engine::Eager, EAGER_PARAMS)
    } else {
        (Engine::Lazy, LAZY_PARAMS)
    };
    let bound = bind_args(input, name, col, params, args)?;
    let mut options = SearchOptions::default();
    let mut open = None;
    let mut preferred = Vec::new();
    for (param, value) in params.iter().zip(&bound) {
        let Some(value) = *value else { continue };
        match param.name {
            "open" => open = Some(open_list(input, value, env)?),
            "f_eval" => {
                evaluator(input, value, env)?;
            }
            "preferred" => preferred = heuristics(input, name, value, env)?,
            "reopen_closed" => {
                options.reopen_closed = flag(input, param.name, value)?.then_some(true)
            }
            "cost_type" => options.cost_type = cost_type(input, value)?,
            "bound" => {
                options.bound = match value {
                    Expr::Name(n, _) if n == "infinity" => None,
                    _ => Some(non_negative(input, param.name, value)?),
                }
            }
            "random_seed" => {
                seed(input, value)?;
            }
            _ => check_plain(input, name, param, value)?,
        }
    }
    let open = open.expect("required");
    Ok(SearchConfig {
        engine,
        heuristics: open.heuristics(),
        preferred,
        weight: 1,
        alias: None,
        options,
        phases: Vec::new(),
        non_unit: None,
        open: Some(open),
    })
}

/// The generic engine `text` stands for (a fixed expansion such as
/// `bfws()`'s), with errors reported against `input`.
pub(super) fn generic_engine_of(input: &str, text: &str) -> Result<SearchConfig, ConfigError> {
    let expr = super::parser::parse(text)?;
    let Expr::Call { name, col, args } = &expr else {
        return Err(error(input, 1, "bad expansion", text));
    };
    generic_engine(input, name, *col, args, &[]).map_err(|mut e| {
        e.input = input.to_string();
        e
    })
}

fn heuristics(
    input: &str,
    engine: &str,
    value: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<Vec<HeuristicKind>, ConfigError> {
    let Expr::List { items, .. } = value else {
        return Err(error(
            input,
            value.col(),
            format!("preferred of {engine} must be a list in brackets"),
            "expected `[`, as Fast Downward does",
        ));
    };
    items.iter().map(|e| heuristic(input, e, env)).collect()
}

/// A `random_seed`: -1 (the global generator) or a non-negative integer.
fn seed(input: &str, value: &Expr) -> Result<i64, ConfigError> {
    match value {
        Expr::Int(v, _) if *v >= GLOBAL_SEED && *v <= i64::from(i32::MAX) => Ok(*v),
        _ => Err(error(
            input,
            value.col(),
            "random_seed must be -1 or a non-negative integer",
            "expected -1 (the global generator) or a seed below 2^31",
        )),
    }
}

/// An open list: `single`, `tiebreaking`, `alt` or `type_based`.
pub(super) fn open_list(
    input: &str,
    expr: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<OpenListKind, ConfigError> {
    let Expr::Call { name, col, args } = expr else {
        return Err(error(
            input,
            expr.col(),
            "expected an open list",
            ACCEPTED_OPEN,
        ));
    };
    match name.as_str() {
        "single" => {
            const PARAMS: &[Param] = &[req("eval", Eval), p("pref_only", Flag)];
            let b = bind_args(input, name, *col, PARAMS, args)?;
            Ok(OpenListKind::Single {
                eval: evaluator(input, b[0].expect("required"), env)?,
                pref_only: opt_flag(input, "pref_only", b[1], false)?,
            })
        }
        "tiebreaking" => {
            const PARAMS: &[Param] = &[
                req("evals", EvalList),
                p("unsafe_pruning", Flag),
                p("pref_only", Flag),
            ];
            let b = bind_args(input, name, *col, PARAMS, args)?;
            Ok(OpenListKind::TieBreaking {
                evals: evaluators(input, name, b[0].expect("required"), env)?,
                unsafe_pruning: opt_flag(input, "unsafe_pruning", b[1], true)?,
                pref_only: opt_flag(input, "pref_only", b[2], false)?,
            })
        }
        "alt" => {
            const PARAMS: &[Param] = &[req("sublists", EvalList), p("boost", Bound)];
            let b = bind_args(input, name, *col, PARAMS, args)?;
            let items = non_empty_list(input, name, b[0].expect("required"))?;
            let sublists = items
                .iter()
                .map(|e| open_list(input, e, env))
                .collect::<Result<Vec<_>, _>>()?;
            let boost = match b[1] {
                Some(v) => i64::try_from(non_negative(input, "boost", v)?).unwrap_or(i64::MAX),
                None => 0,
            };
            Ok(OpenListKind::Alt { sublists, boost })
        }
        "type_based" => {
            const PARAMS: &[Param] = &[req("evaluators", EvalList), p("random_seed", AnyInt)];
            let b = bind_args(input, name, *col, PARAMS, args)?;
            Ok(OpenListKind::TypeBased {
                evals: evaluators(input, name, b[0].expect("required"), env)?,
                seed: match b[1] {
                    Some(v) => seed(input, v)?,
                    None => GLOBAL_SEED,
                },
            })
        }
        _ => Err(error(
            input,
            *col,
            format!("unknown open list `{name}`"),
            ACCEPTED_OPEN,
        )),
    }
}

fn opt_flag(
    input: &str,
    name: &str,
    value: Option<&Expr>,
    default: bool,
) -> Result<bool, ConfigError> {
    value.map_or(Ok(default), |v| flag(input, name, v))
}

fn non_empty_list<'e>(input: &str, owner: &str, expr: &'e Expr) -> Result<&'e [Expr], ConfigError> {
    match expr {
        Expr::List { items, col } if items.is_empty() => Err(error(
            input,
            *col,
            format!("{owner} needs at least one entry"),
            "expected a non-empty list",
        )),
        Expr::List { items, .. } => Ok(items),
        _ => Err(error(
            input,
            expr.col(),
            format!("the first argument of {owner} must be a list in brackets"),
            "expected `[`, as Fast Downward does",
        )),
    }
}

fn evaluators(
    input: &str,
    owner: &str,
    expr: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<Vec<Evaluator>, ConfigError> {
    non_empty_list(input, owner, expr)?
        .iter()
        .map(|e| evaluator(input, e, env))
        .collect()
}

/// An evaluator: `g()`, `sum([...])`, `weight(E, w)` or a heuristic.
pub(super) fn evaluator(
    input: &str,
    expr: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<Evaluator, ConfigError> {
    const LOG: [Param; 2] = [p("description", AnyStr), p("verbosity", Verbosity)];
    let Expr::Call { name, col, args } = expr else {
        return Ok(Evaluator::H(heuristic(input, expr, env)?));
    };
    let plain = |params: &[Param], b: &[Option<&Expr>]| -> Result<(), ConfigError> {
        for (param, v) in params.iter().zip(b) {
            if let (Some(v), AnyStr | Verbosity) = (v, param.kind) {
                check_plain(input, name, param, v)?;
            }
        }
        Ok(())
    };
    match name.as_str() {
        "g" => {
            let b = bind_args(input, name, *col, &LOG, args)?;
            plain(&LOG, &b)?;
            Ok(Evaluator::G)
        }
        "sum" => {
            let params = [req("evals", EvalList), LOG[0], LOG[1]];
            let b = bind_args(input, name, *col, &params, args)?;
            plain(&params, &b)?;
            Ok(Evaluator::Sum(evaluators(
                input,
                name,
                b[0].expect("required"),
                env,
            )?))
        }
        "weight" => {
            let params = [req("eval", Eval), req("weight", Bound), LOG[0], LOG[1]];
            let b = bind_args(input, name, *col, &params, args)?;
            plain(&params, &b)?;
            let e = evaluator(input, b[0].expect("required"), env)?;
            let w = non_negative(input, "weight", b[1].expect("required"))?;
            let w = u32::try_from(w).map_err(|_| {
                error(
                    input,
                    b[1].map_or(*col, |v| v.col()),
                    format!("weight {w} is out of range"),
                    "expected a non-negative integer below 2^32",
                )
            })?;
            Ok(Evaluator::Weight(Box::new(e), u64::from(w)))
        }
        _ => Ok(Evaluator::H(heuristic(input, expr, env)?)),
    }
}
