//! Checks a parsed expression against the engines' signatures and builds the
//! [`SearchConfig`] it stands for.

use super::options::ParamKind::{
    AnyInt, AnyStr, Boost, Bound, CostTypeP, Default as Def, Eval, EvalList, Flag, LazyEval,
    Verbosity, Weight,
};
use super::options::{p, req, Param, ENGINES};
use super::parser::{Arg, Expr};
use super::{
    alias_names, error, Alias, ConfigError, CostPartitioning, CostType, HeuristicKind,
    LandmarkFactoryKind, SearchConfig, SearchOptions,
};
use crate::landmarks::BaseFactory;

fn accepted_searches(extra: &[Alias]) -> String {
    let aliases = alias_names(extra);
    format!(
        "expected one of: astar(H), eager_greedy([H, ...]), lazy_greedy([H, ...]), eager_wastar([H, ...], w=N), lazy_wastar([H, ...], w=N), eager(OPEN, ...), lazy(OPEN, ...), let(NAME, H, SEARCH), or an alias: {aliases}"
    )
}

fn accepted_heuristics(env: &[(String, HeuristicKind)]) -> String {
    let hs = HeuristicKind::ALL.map(|h| h.to_string()).join(", ")
        + ", landmark_sum(lm_factory=F, pref=P), landmark_cost_partitioning(lm_factory=F, cost_partitioning=M), eval_modify_costs(H, cost_type=C)";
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
    if name == "iterated" {
        return iterated(input, extra, *col, args, env);
    }
    if name == "eager" || name == "lazy" {
        return super::bind_open::generic_engine(input, name, *col, args, env);
    }
    if name == "bfws" {
        // Best-first width search: eager search on bfws_novelty().
        if let Some(a) = args.first() {
            return Err(error(
                input,
                a.value.col(),
                "bfws() takes no arguments",
                "expected bfws()",
            ));
        }
        let bfws = "eager(single(bfws_novelty()))";
        return super::bind_open::generic_engine_of(input, bfws);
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
        options: SearchOptions::default(),
        phases: Vec::new(),
        non_unit: None,
        open: None,
    };
    for (param, value) in params.iter().zip(&bound) {
        if let Some(value) = value {
            apply_arg(input, engine_name, param, value, env, &mut config)?;
        }
    }
    // Values equal to the engine's defaults are stored as defaults.
    if config.options.reopen_closed == Some(config.engine.reopens_closed_by_default()) {
        config.options.reopen_closed = None;
    }
    if config.options.boost == Some(config.engine.default_boost()) {
        config.options.boost = None;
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
        Weight => config.weight = weight(input, value)?,
        Def(_) | AnyStr | Verbosity => check_plain(input, engine_name, param, value)?,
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
        LazyEval => {
            let h = heuristic(input, value, env)?;
            if config.heuristics.first() != Some(&h) {
                return Err(error(
                    input,
                    value.col(),
                    "the native planner's lazy_evaluator must be the search's heuristic",
                    "expected astar(H, lazy_evaluator=H), as in seq-opt-bjolp",
                ));
            }
            config.options.lazy_evaluator = true;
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
    Ok(())
}

/// The weight `w=` of a weighted search: a non-negative integer below 2^32.
fn weight(input: &str, value: &Expr) -> Result<u32, ConfigError> {
    let Expr::Int(w, c) = value else {
        return Err(error(
            input,
            value.col(),
            "the weight must be a number",
            "expected a non-negative integer, e.g. w=5",
        ));
    };
    u32::try_from(*w).map_err(|_| {
        error(
            input,
            *c,
            format!("weight {w} is out of range"),
            "expected a non-negative integer below 2^32",
        )
    })
}

/// `iterated([S1, ...], repeat_last=, continue_on_fail=)`.
fn iterated(
    input: &str,
    extra: &[Alias],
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
            &accepted_searches(extra),
        ));
    }
    let mut phases = Vec::with_capacity(items.len());
    for item in items {
        let phase = search_config(input, extra, item, env)?;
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

pub(super) fn cost_type(input: &str, value: &Expr) -> Result<CostType, ConfigError> {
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

pub(super) fn flag(input: &str, name: &str, value: &Expr) -> Result<bool, ConfigError> {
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

pub(super) fn non_negative(input: &str, name: &str, value: &Expr) -> Result<u64, ConfigError> {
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
    if name == "landmark_cost_partitioning" {
        return cost_partitioning_heuristic(input, name, col, args);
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

/// `landmark_cost_partitioning(lm_factory, pref=false, prog_goal,
/// prog_gn, prog_r, cache_estimates, description, verbosity,
/// cost_partitioning=uniform, alm=true, lpsolver)`, in Fast Downward's
/// parameter order; `lpsolver` is accepted with any of its values (the
/// native planner has its own LP solver).
fn cost_partitioning_heuristic(
    input: &str,
    name: &str,
    col: usize,
    args: &[Arg],
) -> Result<HeuristicKind, ConfigError> {
    const PARAMS: &[Param] = &[
        req("lm_factory", Eval),
        p("pref", Def("false")),
        p("prog_goal", Def("true")),
        p("prog_gn", Def("true")),
        p("prog_r", Def("true")),
        p("cache_estimates", Def("true")),
        p("description", AnyStr),
        p("verbosity", Verbosity),
        p("cost_partitioning", Eval),
        p("alm", Flag),
        p("lpsolver", Eval),
    ];
    let bound = bind_args(input, name, col, PARAMS, args)?;
    check_plain_params(input, name, PARAMS, &bound)?;
    let factory = landmark_factory(input, bound[0].expect("required"))?;
    let alm = match bound[9] {
        Some(v) => flag(input, "alm", v)?,
        None => true,
    };
    let method = match bound[8] {
        None => CostPartitioning::Uniform { alm },
        Some(Expr::Name(n, _)) if n == "uniform" => CostPartitioning::Uniform { alm },
        Some(Expr::Name(n, _)) if n == "optimal" => CostPartitioning::Optimal,
        Some(v) => {
            return Err(error(
                input,
                v.col(),
                "unknown cost partitioning",
                "expected uniform or optimal",
            ))
        }
    };
    if let Some(v) = bound[10] {
        if !matches!(v, Expr::Name(n, _) if n == "cplex" || n == "soplex") {
            return Err(error(
                input,
                v.col(),
                "unknown LP solver",
                "expected cplex or soplex",
            ));
        }
    }
    Ok(HeuristicKind::LandmarkCostPartitioning {
        factory,
        method,
        cost_type: CostType::Normal,
    })
}

/// Checks the parameters of kinds `Def`, `AnyStr` and `Verbosity` of
/// `name` (see [`check_plain`]).
fn check_plain_params(
    input: &str,
    name: &str,
    params: &[Param],
    bound: &[Option<&Expr>],
) -> Result<(), ConfigError> {
    for (param, value) in params.iter().zip(bound) {
        if let Some(value) = value {
            check_plain(input, name, param, value)?;
        }
    }
    Ok(())
}

/// Checks `value` of a parameter that sets nothing: a `Def` must be Fast
/// Downward's default, an `AnyStr` a string, a `Verbosity` a level; other
/// kinds pass.
pub(super) fn check_plain(
    input: &str,
    name: &str,
    param: &Param,
    value: &Expr,
) -> Result<(), ConfigError> {
    match param.kind {
        Def(default) if render(value) != default => Err(error(
            input,
            value.col(),
            format!(
                "the native planner supports only {}={default} for {name} (Fast Downward's default)",
                param.name
            ),
            &format!("expected {default}, or leave {} out", param.name),
        )),
        AnyStr if !matches!(value, Expr::Str(..)) => Err(error(
            input,
            value.col(),
            format!("{} must be a string", param.name),
            "expected a string in double quotes",
        )),
        Verbosity
            if !matches!(value, Expr::Name(n, _) if ["silent", "normal", "verbose", "debug"].contains(&n.as_str())) =>
        {
            Err(error(
                input,
                value.col(),
                "unknown verbosity",
                "expected one of: silent, normal, verbose, debug",
            ))
        }
        _ => Ok(()),
    }
}

const ACCEPTED_FACTORIES: &str =
    "expected lm_rhw(), lm_zg(), lm_hm(m=1), lm_merged([F, ...]) or lm_reasonable_orders_hps(F)";

/// A landmark factory: `lm_rhw()`, `lm_zg()`, `lm_hm(m=1)`,
/// `lm_merged([...])` of those, or `lm_reasonable_orders_hps(F)` of one
/// of them.
fn landmark_factory(input: &str, expr: &Expr) -> Result<LandmarkFactoryKind, ConfigError> {
    let Expr::Call { name, col, args } = expr else {
        return Err(error(
            input,
            expr.col(),
            "expected a landmark factory",
            ACCEPTED_FACTORIES,
        ));
    };
    if name != "lm_reasonable_orders_hps" {
        return plain_factory(input, expr, false);
    }
    let Some(first) = args
        .first()
        .filter(|a| a.key.is_none() || a.key.as_ref().is_some_and(|(k, _)| k == "lm_factory"))
    else {
        return Err(error(
            input,
            *col,
            "lm_reasonable_orders_hps needs a landmark factory",
            ACCEPTED_FACTORIES,
        ));
    };
    factory_options(input, name, &args[1..], &[])?;
    plain_factory(input, &first.value, true)
}

/// Options of a factory call: `verbosity`, and `use_orders=true` and
/// the other flags of `flags` at their default `true`.
fn factory_options(
    input: &str,
    name: &str,
    args: &[Arg],
    flags: &[&str],
) -> Result<(), ConfigError> {
    for a in args {
        let ok = match &a.key {
            Some((k, _)) if k == "verbosity" => true,
            Some((k, _)) if k == "use_orders" || flags.contains(&k.as_str()) => {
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
}

/// A factory other than `lm_reasonable_orders_hps`, with reasonable
/// orderings added if `reasonable`.
fn plain_factory(
    input: &str,
    expr: &Expr,
    reasonable: bool,
) -> Result<LandmarkFactoryKind, ConfigError> {
    let Expr::Call { name, col, args } = expr else {
        return Err(error(
            input,
            expr.col(),
            "expected a landmark factory",
            ACCEPTED_FACTORIES,
        ));
    };
    if name == "lm_merged" {
        let Some(first) = args.first().filter(|a| {
            a.key.is_none() || a.key.as_ref().is_some_and(|(k, _)| k == "lm_factories")
        }) else {
            return Err(error(
                input,
                *col,
                "lm_merged needs a list of landmark factories",
                "expected lm_merged([F, ...])",
            ));
        };
        factory_options(input, name, &args[1..], &[])?;
        let Expr::List { items, col: lc } = &first.value else {
            return Err(error(
                input,
                first.value.col(),
                "the factories of lm_merged must be a list in brackets",
                "expected lm_merged([F, ...])",
            ));
        };
        let parts = items
            .iter()
            .map(|e| base_factory(input, e))
            .collect::<Result<Vec<_>, _>>()?;
        return LandmarkFactoryKind::merged(&parts, reasonable).ok_or_else(|| {
            error(
                input,
                *lc,
                format!(
                    "lm_merged takes 1 to {} factories, got {}",
                    crate::landmarks::MAX_MERGED,
                    parts.len()
                ),
                "expected lm_merged([F, ...])",
            )
        });
    }
    Ok(LandmarkFactoryKind::single(
        base_factory(input, expr)?,
        reasonable,
    ))
}

/// `lm_rhw()`, `lm_zg()` or `lm_hm(m=1)`, with Fast Downward's default
/// options.
fn base_factory(input: &str, expr: &Expr) -> Result<BaseFactory, ConfigError> {
    let Expr::Call { name, col, args } = expr else {
        return Err(error(
            input,
            expr.col(),
            "expected a landmark factory",
            ACCEPTED_FACTORIES,
        ));
    };
    match name.as_str() {
        "lm_rhw" => {
            factory_options(input, name, args, &["disjunctive_landmarks"])?;
            Ok(BaseFactory::Rhw)
        }
        "lm_zg" => {
            factory_options(input, name, args, &[])?;
            Ok(BaseFactory::Zg)
        }
        "lm_hm" => {
            // m (default 2), conjunctive_landmarks, use_orders, verbosity.
            let m_arg = args
                .iter()
                .enumerate()
                .find(|(i, a)| match &a.key {
                    Some((k, _)) => k == "m",
                    None => *i == 0,
                })
                .map(|(_, a)| a);
            let Some(m_arg) = m_arg.filter(|a| matches!(a.value, Expr::Int(1, _))) else {
                let c = m_arg.map_or(*col, |a| a.value.col());
                return Err(error(
                    input,
                    c,
                    "the native planner has lm_hm with m=1 only (Fast Downward's default is m=2)",
                    "expected lm_hm(m=1)",
                ));
            };
            let rest: Vec<Arg> = args
                .iter()
                .filter(|a| !std::ptr::eq(*a, m_arg))
                .cloned()
                .collect();
            factory_options(input, name, &rest, &["conjunctive_landmarks"])?;
            Ok(BaseFactory::Hm1)
        }
        "lm_reasonable_orders_hps" => Err(error(
            input,
            *col,
            "lm_reasonable_orders_hps inside another factory is not supported",
            "expected lm_reasonable_orders_hps(lm_merged([...])) around the whole factory",
        )),
        _ => Err(error(
            input,
            *col,
            format!("unknown landmark factory `{name}`"),
            ACCEPTED_FACTORIES,
        )),
    }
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
pub(super) fn bind_args<'e>(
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
            let example = if param.name == "open" {
                "an open list, e.g. lazy(single(ff()))"
            } else if param.kind == Eval {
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

pub(super) fn heuristic(
    input: &str,
    expr: &Expr,
    env: &[(String, HeuristicKind)],
) -> Result<HeuristicKind, ConfigError> {
    match expr {
        Expr::Call { name, col, args }
            if [
                "landmark_sum",
                "lmcount",
                "eval_modify_costs",
                "landmark_cost_partitioning",
            ]
            .contains(&name.as_str()) =>
        {
            parameterized_heuristic(input, name, *col, args, env)
        }
        Expr::Call { name, col, args } => {
            let native_only = [HeuristicKind::BfwsNovelty];
            let Some(kind) = HeuristicKind::ALL
                .into_iter()
                .chain(native_only)
                .find(|h| h.name() == name)
            else {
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
