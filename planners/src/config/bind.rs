//! Checks a parsed expression against the engines' signatures and builds the
//! [`SearchConfig`] it stands for.

use super::options::ParamKind::{
    AnyInt, AnyStr, Default as Def, Eval, EvalList, Unsupported, Verbosity, Weight,
};
use super::options::{Param, ENGINES};
use super::parser::{Arg, Expr};
use super::{alias_names, error, Alias, ConfigError, HeuristicKind, SearchConfig};

fn accepted_searches(extra: &[Alias]) -> String {
    let aliases = alias_names(extra);
    format!(
        "expected one of: astar(H), eager_greedy([H, ...]), lazy_greedy([H, ...]), eager_wastar([H, ...], w=N), lazy_wastar([H, ...], w=N), let(NAME, H, SEARCH), or an alias: {aliases}"
    )
}

fn accepted_heuristics(env: &[(String, HeuristicKind)]) -> String {
    let hs = HeuristicKind::ALL.map(|h| h.to_string()).join(", ");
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

/// The search configuration `expr` stands for; `env` holds the names bound
/// by enclosing `let`s.
pub(super) fn search_config(
    input: &str,
    extra: &[Alias],
    expr: &Expr,
    env: &mut Vec<(String, HeuristicKind)>,
) -> Result<SearchConfig, ConfigError> {
    let Expr::Call { name, col, args } = expr else {
        return Err(error(
            input,
            expr.col(),
            "expected a search engine call",
            &accepted_searches(extra),
        ));
    };
    if name == "let" {
        return let_binding(input, extra, *col, args, env);
    }
    let Some(&(engine_name, engine, params)) = ENGINES.iter().find(|(n, _, _)| n == name) else {
        let message = if HeuristicKind::ALL.iter().any(|h| h.name() == name) {
            format!("`{name}()` is a heuristic, not a search engine (try astar({name}()))")
        } else {
            format!("unknown search engine `{name}`")
        };
        return Err(error(input, *col, message, &accepted_searches(extra)));
    };
    let bound = bind_args(input, engine_name, *col, params, args)?;
    let mut config = SearchConfig {
        engine,
        heuristics: Vec::new(),
        preferred: Vec::new(),
        weight: 1,
        alias: None,
    };
    for (param, value) in params.iter().zip(&bound) {
        if let Some(value) = value {
            apply_arg(input, engine_name, param, value, env, &mut config)?;
        }
    }
    Ok(config)
}

/// Checks one bound argument of `engine_name` against its parameter and
/// records what it sets in `config`.
fn apply_arg(
    input: &str,
    engine_name: &str,
    param: &Param,
    value: &Expr,
    env: &[(String, HeuristicKind)],
    config: &mut SearchConfig,
) -> Result<(), ConfigError> {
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
    }
    Ok(())
}

/// `let(name, heuristic, search)`.
fn let_binding(
    input: &str,
    extra: &[Alias],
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
    let result = search_config(input, extra, &args[2].value, env);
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

fn heuristic(
    input: &str,
    expr: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<HeuristicKind, ConfigError> {
    match expr {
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
