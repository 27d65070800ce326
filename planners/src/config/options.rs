//! The signatures of the search engines the native planner runs, in Fast
//! Downward's parameter order, and what each parameter accepts.

use super::Engine;

/// What a parameter of an engine accepts.
#[derive(Clone, Copy, Debug)]
pub(super) enum ParamKind {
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
    /// `lazy_evaluator` of `astar`: the search's own heuristic, evaluated
    /// again before expansion.
    LazyEval,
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
pub(super) struct Param {
    pub(super) name: &'static str,
    pub(super) kind: ParamKind,
    pub(super) required: bool,
}

pub(super) const fn p(name: &'static str, kind: ParamKind) -> Param {
    Param {
        name,
        kind,
        required: false,
    }
}

pub(super) const fn req(name: &'static str, kind: ParamKind) -> Param {
    Param {
        name,
        kind,
        required: true,
    }
}

use ParamKind::{
    AnyInt, AnyStr, Boost, Bound, CostTypeP, Default as Def, Eval, EvalList, Flag, LazyEval,
    Verbosity, Weight,
};

const ASTAR_PARAMS: &[Param] = &[
    req("eval", Eval),
    p("lazy_evaluator", LazyEval),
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

pub(super) const ENGINES: [(&str, Engine, &[Param]); 5] = [
    ("astar", Engine::AStar, ASTAR_PARAMS),
    ("eager_greedy", Engine::EagerGreedy, EAGER_GREEDY_PARAMS),
    ("lazy_greedy", Engine::LazyGreedy, LAZY_GREEDY_PARAMS),
    ("eager_wastar", Engine::EagerWAStar, EAGER_WASTAR_PARAMS),
    ("lazy_wastar", Engine::LazyWAStar, LAZY_WASTAR_PARAMS),
];

impl PartialEq for ParamKind {
    fn eq(&self, other: &ParamKind) -> bool {
        std::mem::discriminant(self) == std::mem::discriminant(other)
    }
}
