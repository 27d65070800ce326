//! Parsing, display and error tests of search configurations.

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
        non_unit: None,
        open: None,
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
    let app = [Alias {
        name: "app-sat",
        expansion: "lazy_greedy([ff(), goalcount()], preferred=[ff()])",
    }];
    let c = SearchConfig::parse_with(" App-Sat ", &app).expect("app-sat is an alias of app");
    assert_eq!(
        (c.engine, c.heuristics.as_slice(), c.preferred.as_slice()),
        (Engine::LazyGreedy, &[Ff, GoalCount][..], &[Ff][..])
    );
    assert_eq!(c.alias.as_deref(), Some("app-sat"));
    assert_eq!(err("app-sat").message, "unknown alias `app-sat`");
    let e = SearchConfig::parse_with("astar", &app).unwrap_err();
    assert!(
        e.accepted
            .contains("seq-opt-lmcut, lama-first, seq-opt-bjolp, app-sat"),
        "{e}"
    );
    let e = err("seq-sat-fd-autotune-1");
    assert!(e.message.contains("Fast Downward backend"), "{e}");
    let e = err("seq-opt-foo");
    assert_eq!(e.message, "unknown alias `seq-opt-foo`");
    assert!(e.accepted.contains("seq-opt-lmcut"));
}

#[test]
fn lama_first_is_fast_downwards_alias() {
    let c = ok("lama-first");
    let hlm = LandmarkSum {
        factory: LandmarkFactoryKind::RHW_REASONABLE,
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
            factory: LandmarkFactoryKind::RHW,
            pref: true,
            cost_type: CostType::Normal,
        }]
    );
    // eval_modify_costs with normal costs is the heuristic itself.
    assert_eq!(
        ok("astar(eval_modify_costs(ff(), cost_type=normal))").heuristics,
        [Ff]
    );
    let c =
        ok("lazy_wastar([ff()], w=3, reopen_closed=false, boost=100, bound=40, cost_type=plusone)");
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
    let e = err("astar(landmark_sum(lm_exhaust()))");
    assert_eq!(e.message, "unknown landmark factory `lm_exhaust`");
    assert!(e.accepted.contains("lm_merged([F, ...])"), "{e}");
    let e = err("astar(landmark_sum(lm_hm()))");
    assert!(e.message.contains("m=1 only"), "{e}");
    let e = err("astar(landmark_sum(lm_hm(m=2)))");
    assert_eq!(e.column, 28, "at the 2");
    let e = err("astar(landmark_sum(lm_merged([lm_reasonable_orders_hps(lm_rhw())])))");
    assert!(e.message.contains("inside another factory"), "{e}");
    let e = err("astar(landmark_sum(lm_merged([])))");
    assert!(e.message.contains("1 to 4 factories"), "{e}");
    let e = err("astar(lmcut(), lazy_evaluator=ff())");
    assert!(e.message.contains("lazy_evaluator must be"), "{e}");
    // The factories and lazy_evaluator print back as they parse.
    for s in [
        "astar(landmark_sum(lm_zg()))",
        "astar(landmark_cost_partitioning(lm_hm(m=1, conjunctive_landmarks=true)))",
        "astar(landmark_sum(lm_reasonable_orders_hps(lm_merged([lm_zg(), lm_rhw(), lm_hm(1)]))))",
        "seq-opt-bjolp",
        "astar(lmcut(), lazy_evaluator=lmcut())",
    ] {
        let c = ok(s);
        assert_eq!(
            ok(&c.to_string()).to_string(),
            c.to_string(),
            "{s} prints as {c}"
        );
    }
    assert!(ok("seq-opt-bjolp").options.lazy_evaluator);
    assert_eq!(
        ok("seq-opt-bjolp").to_string(),
        "let(lazy_h, landmark_cost_partitioning(lm_factory=lm_reasonable_orders_hps(lm_merged([lm_rhw(), lm_hm(m=1)])), cost_partitioning=uniform, alm=true), astar(lazy_h, lazy_evaluator=lazy_h))"
    );
    let e = err("astar(landmark_sum(lm_exhaust()))");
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
        "unknown heuristic `foo` at column 7 of `astar(foo())`; expected one of: blind(), goalcount(), hmax(), add(), ff(), lmcut(), landmark_sum(lm_factory=F, pref=P), landmark_cost_partitioning(lm_factory=F, cost_partitioning=M), eval_modify_costs(H, cost_type=C)"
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

#[test]
fn seq_sat_lama_2011_has_fast_downwards_two_branches() {
    let c = ok("seq-sat-lama-2011");
    assert_eq!(c.alias.as_deref(), Some("seq-sat-lama-2011"));
    assert_eq!(c.fast_downward_alias(), Some("seq-sat-lama-2011"));
    assert!(c.is_anytime() && !c.is_optimal());
    let hlm = |cost_type| LandmarkSum {
        factory: LandmarkFactoryKind::RHW_REASONABLE,
        pref: true,
        cost_type,
    };
    let hff = |cost_type| match cost_type {
        CostType::Normal => Ff,
        cost_type => CostAdapted {
            of: PlainHeuristic::Ff,
            cost_type,
        },
    };
    // Unit costs: lazy greedy, then lazy weighted A* with w = 5, 3, 2, 1,
    // all on the task's costs.
    let unit = c.for_task_costs(true);
    assert!(unit.non_unit.is_none());
    let engines: Vec<(Engine, u32)> = unit.phases.iter().map(|p| (p.engine, p.weight)).collect();
    assert_eq!(
        engines,
        [
            (Engine::LazyGreedy, 1),
            (Engine::LazyWAStar, 5),
            (Engine::LazyWAStar, 3),
            (Engine::LazyWAStar, 2),
            (Engine::LazyWAStar, 1)
        ]
    );
    for p in &unit.phases {
        let hs = [hff(CostType::Normal), hlm(CostType::Normal)];
        assert_eq!(
            (p.heuristics.as_slice(), p.preferred.as_slice()),
            (&hs[..], &hs[..])
        );
        assert_eq!(p.options, SearchOptions::default());
    }
    assert!(unit.options.repeat_last && unit.options.continue_on_fail);
    // Other costs: a first greedy phase on unit costs, then the same
    // phases with heuristics on costs plus one.
    let other = c.for_task_costs(false);
    assert_eq!(other.phases.len(), 6);
    let first = &other.phases[0];
    let ones = [hff(CostType::One), hlm(CostType::One)];
    assert_eq!(first.heuristics, ones);
    assert_eq!(first.options.cost_type, CostType::One);
    let plus = [hff(CostType::PlusOne), hlm(CostType::PlusOne)];
    for p in &other.phases[1..] {
        assert_eq!(
            (p.heuristics.as_slice(), p.preferred.as_slice()),
            (&plus[..], &plus[..])
        );
        assert_eq!(p.options.cost_type, CostType::Normal);
    }
    assert_eq!(other.phases[1].engine, Engine::LazyGreedy);
    assert_eq!(other.phases[5].weight, 1);
    assert!(other.options.repeat_last && other.options.continue_on_fail);
    // Fast Downward's command line: both branches, or the alias itself.
    let args = c.fast_downward_args();
    assert_eq!(args[0], "--if-unit-cost");
    assert_eq!(args[3], "--if-non-unit-cost");
    assert_eq!(ok(&args[2]).phases, unit.phases);
    assert_eq!(ok(&args[5]).phases, other.phases);
    // lama differs only in the landmark heuristic's preferred operators.
    let lama = ok("lama").for_task_costs(true);
    assert!(matches!(
        lama.phases[0].heuristics[1],
        LandmarkSum { pref: false, .. }
    ));
    // A configuration written out is not an alias of Fast Downward's.
    assert_eq!(ok("astar(lmcut())").fast_downward_alias(), None);
    assert_eq!(
        ok("seq-opt-lmcut").fast_downward_alias(),
        Some("seq-opt-lmcut")
    );
}

#[test]
fn generic_engines_parse_their_open_lists_and_print_back() {
    use super::{Evaluator as E, OpenListKind as O};
    let c = ok(
        "lazy(alt([single(ff()), single(ff(), pref_only=true), type_based([ff(), g()])]), preferred=[ff()])",
    );
    assert_eq!(c.engine, Engine::Lazy);
    assert_eq!(c.heuristics, [Ff]);
    assert_eq!(c.preferred, [Ff]);
    assert_eq!(
        c.open,
        Some(O::Alt {
            sublists: vec![
                O::Single {
                    eval: E::H(Ff),
                    pref_only: false
                },
                O::Single {
                    eval: E::H(Ff),
                    pref_only: true
                },
                O::TypeBased {
                    evals: vec![E::H(Ff), E::G],
                    seed: -1
                },
            ],
            boost: 0,
        })
    );
    // Positional arguments in Fast Downward's order: eager(open,
    // reopen_closed, f_eval, preferred); tiebreaking(evals,
    // unsafe_pruning, pref_only); weight(eval, weight).
    let c = ok("eager(tiebreaking([sum([g(), weight(add(), 3)]), goalcount()], false), true, sum([g(), add()]), [ff()])");
    assert_eq!(c.engine, Engine::Eager);
    assert_eq!(c.heuristics, [Add, GoalCount]);
    assert_eq!(c.options.reopen_closed, Some(true));
    assert_eq!(
        c.to_string(),
        "eager(tiebreaking([sum([g(), weight(add(), 3)]), goalcount()], unsafe_pruning=false), preferred=[ff()], reopen_closed=true)"
    );
    for s in [
        "lazy(alt([single(ff()), single(ff(), pref_only=true), type_based([ff(), g()])]), preferred=[ff()])",
        "eager(alt([tiebreaking([ff(), g()], pref_only=true), type_based([g()], random_seed=4)], boost=100), cost_type=one, bound=30)",
        "let(h, ff(), lazy(alt([single(h), alt([single(goalcount())])], boost=7), preferred=[h], reopen_closed=true))",
        "lazy(single(g()))",
    ] {
        let c = ok(s);
        assert_eq!(ok(&c.to_string()), c, "{s} prints as {c}");
    }
}

#[test]
fn generic_engine_errors_are_located() {
    let e = err("lazy(open_list(ff()))");
    assert_eq!(
        (e.column, e.message.as_str()),
        (6, "unknown open list `open_list`")
    );
    assert!(e.accepted.contains("type_based([E, ...])"), "{e}");
    let e = err("lazy(type_based([]))");
    assert_eq!(e.column, 17);
    assert!(e.message.contains("at least one"), "{e}");
    let e = err("eager(single(ff(), pref_only=maybe))");
    assert_eq!(e.column, 30);
    let e = err("lazy(type_based([ff()], random_seed=-2))");
    assert_eq!(e.column, 37);
    let e = err("lazy(alt(single(ff())))");
    assert!(e.message.contains("list in brackets"), "{e}");
    let e = err("eager(single(weight(ff())))");
    assert!(
        e.message.contains("weight needs the argument `weight`"),
        "{e}"
    );
    let e = err("lazy(single(ff()), randomize_successors=true)");
    assert!(e.message.contains("randomize_successors=false"), "{e}");
    let e = err("bfws(ff())");
    assert_eq!(
        (e.column, e.message.as_str()),
        (6, "bfws() takes no arguments")
    );
    let e = err("eager()");
    assert_eq!(e.message, "eager needs the argument `open`");
    assert!(e.accepted.contains("single(ff())"), "{e}");
    let e = err("lazy(single(sum(g())))");
    assert!(e.message.contains("list in brackets"), "{e}");
}
