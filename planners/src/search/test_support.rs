//! Tiny hand-built tasks and test-only heuristics for the engines' unit
//! tests, so that the engines are tested independently of the real
//! heuristics (which have their own tests).

use super::control::Control;
use super::evaluator::Evaluators;
use super::{EngineSpec, SearchResult};
use crate::config::{Engine, HeuristicKind, SearchConfig};
use crate::heuristics::{HValue, Heuristic};
use crate::state::StateRef;
use crate::task::{Cost, Fact, FactId, OpId, Operator, Task, TaskParts};

/// A road map: facts `(at x)`, one operator `move x y` per road, in the
/// given order, with the given costs (action costs are used when a cost is
/// not 1).
pub(crate) fn roads(places: &[&str], edges: &[(&str, &str, Cost)], init: &str, goal: &str) -> Task {
    let at = |p: &str| FactId(places.iter().position(|&x| x == p).expect("known place") as u32);
    let facts = places
        .iter()
        .map(|p| Fact {
            predicate: "at".into(),
            args: vec![p.to_string()],
            negated: false,
        })
        .collect();
    let operators = edges
        .iter()
        .map(|&(x, y, cost)| Operator {
            action: "move".into(),
            args: vec![x.into(), y.into()],
            pre: vec![at(x)],
            add: vec![at(y)],
            del: vec![at(x)],
            cond_effects: vec![],
            cost,
        })
        .collect();
    let t = Task::from_parts(TaskParts {
        facts,
        operators,
        init: vec![at(init)],
        goal: vec![at(goal)],
        uses_action_costs: edges.iter().any(|e| e.2 != 1),
        fact_var: Vec::new(),
        mutex_groups: Vec::new(),
    });
    debug_assert_eq!(t.check(), Ok(()));
    t
}

/// The task Fast Downward's statistics in the engine tests were taken
/// from:
///
/// ```text
/// (define (domain roads) (:requirements :strips)
///   (:predicates (at ?x) (road ?x ?y))
///   (:action move :parameters (?x ?y)
///     :precondition (and (at ?x) (road ?x ?y))
///     :effect (and (at ?y) (not (at ?x)))))
/// (define (problem p) (:domain roads) (:objects a b1 b2 b3 c e g)
///   (:init (at a) (road a b1) (road a b2) (road a b3) (road a c)
///          (road c e) (road e g) (road b1 b2))
///   (:goal (at g)))
/// ```
///
/// b1, b2 and b3 are dead ends. The operators are listed in name order, the
/// order in which Fast Downward's translator lists them.
pub(crate) fn dead_end_roads() -> Task {
    roads(
        &["a", "b1", "b2", "b3", "c", "e", "g"],
        &[
            ("a", "b1", 1),
            ("a", "b2", 1),
            ("a", "b3", 1),
            ("a", "c", 1),
            ("b1", "b2", 1),
            ("c", "e", 1),
            ("e", "g", 1),
        ],
        "a",
        "g",
    )
}

/// An unsolvable task: every move burns the only fuel, and the goal needs
/// the fuel back. Fast Downward's PDDL: `roads` with `(fuel)` in the
/// precondition and deleted by `move`, objects a b c, roads a-b, b-c, a-c,
/// init `(at a) (fuel)`, goal `(and (at c) (fuel))`.
pub(crate) fn fuel_roads() -> Task {
    let mut t = roads(
        &["a", "b", "c"],
        &[("a", "b", 1), ("a", "c", 1), ("b", "c", 1)],
        "a",
        "c",
    );
    let fuel = FactId(t.facts().len() as u32);
    t.facts_mut().push(Fact {
        predicate: "fuel".into(),
        args: vec![],
        negated: false,
    });
    for op in t.operators_mut() {
        op.pre.push(fuel);
        op.del.push(fuel);
        op.del.sort();
    }
    t.init_mut().push(fuel);
    t.goal_mut().push(fuel);
    debug_assert_eq!(t.check(), Ok(()));
    t
}

/// A path `p0 -> p1 -> ... -> p(n-1)` with back edges, goal at the end:
/// a task that takes many expansions with a blind heuristic.
pub(crate) fn chain(n: usize) -> Task {
    let names: Vec<String> = (0..n).map(|i| format!("p{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let mut edges = Vec::new();
    for i in 0..n - 1 {
        edges.push((refs[i], refs[i + 1], 1));
        edges.push((refs[i + 1], refs[i], 1));
    }
    roads(&refs, &edges, refs[0], refs[n - 1])
}

/// The plan as `action args` strings.
pub(crate) fn plan_names(t: &Task, plan: &[OpId]) -> Vec<String> {
    plan.iter()
        .map(|&o| {
            let op = t.operator(o);
            std::iter::once(op.action.as_str())
                .chain(op.args.iter().map(|a| a.as_str()))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

/// Test-only heuristics.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum TestH {
    /// 0 in goal states, the cheapest operator cost elsewhere.
    Blind,
    /// Unsatisfied goal facts.
    GoalCount,
    /// h-max computed by naive fixpoint sweeps (dead end if unreachable).
    HMax,
    /// A fixed value per `(at x)` fact.
    Table(Vec<(&'static str, Cost)>),
    /// Always 0; prefers the applicable operators among the named ones.
    PreferOps(Vec<&'static str>),
}

struct Impl<'t> {
    kind: TestH,
    task: &'t Task,
    preferred: Vec<OpId>,
}

impl Heuristic for Impl<'_> {
    fn name(&self) -> &'static str {
        "test"
    }

    fn evaluate(&mut self, state: StateRef<'_>, want_preferred: bool) -> HValue {
        let t = self.task;
        let is_goal = state.contains_all(t.goal());
        self.preferred.clear();
        match &self.kind {
            TestH::Blind => HValue::Finite(if is_goal { 0 } else { t.min_operator_cost() }),
            TestH::GoalCount => {
                HValue::Finite(t.goal().iter().filter(|&&g| !state.contains(g)).count() as Cost)
            }
            TestH::HMax => {
                let mut cost: Vec<Option<Cost>> = (0..t.facts().len())
                    .map(|i| state.contains(FactId(i as u32)).then_some(0))
                    .collect();
                loop {
                    let mut changed = false;
                    for op in t.operators() {
                        let pre = op
                            .pre
                            .iter()
                            .map(|p| cost[p.index()])
                            .try_fold(0, |m, c| c.map(|c| m.max(c)));
                        let Some(pre) = pre else { continue };
                        for a in &op.add {
                            let c = pre + op.cost;
                            if cost[a.index()].is_none_or(|old| c < old) {
                                cost[a.index()] = Some(c);
                                changed = true;
                            }
                        }
                    }
                    if !changed {
                        break;
                    }
                }
                t.goal()
                    .iter()
                    .map(|g| cost[g.index()])
                    .try_fold(0, |m, c| c.map(|c| m.max(c)))
                    .map_or(HValue::DeadEnd, HValue::Finite)
            }
            TestH::Table(values) => {
                let v = values
                    .iter()
                    .find(|(p, _)| {
                        t.facts()
                            .iter()
                            .position(|f| f.args.first().is_some_and(|a| a == p))
                            .is_some_and(|i| state.contains(FactId(i as u32)))
                    })
                    .map_or(0, |&(_, v)| v);
                HValue::Finite(v)
            }
            TestH::PreferOps(names) => {
                if want_preferred {
                    for (i, op) in t.operators().iter().enumerate() {
                        let name = plan_names(t, &[OpId(i as u32)]).remove(0);
                        if names.contains(&name.as_str()) && state.contains_all(&op.pre) {
                            self.preferred.push(OpId(i as u32));
                        }
                    }
                }
                HValue::Finite(0)
            }
        }
    }

    fn preferred_operators(&self) -> &[OpId] {
        &self.preferred
    }
}

/// Evaluators for `open` (open-list heuristics) and `preferred`
/// (preferred-operator sources); equal test heuristics are shared.
pub(crate) fn test_evaluators<'t>(
    t: &'t Task,
    open: &[TestH],
    preferred: &[TestH],
) -> Evaluators<'t> {
    let mut kinds: Vec<TestH> = Vec::new();
    let mut index = |h: &TestH| {
        if let Some(i) = kinds.iter().position(|k| k == h) {
            i
        } else {
            kinds.push(h.clone());
            kinds.len() - 1
        }
    };
    let open_idx: Vec<usize> = open.iter().map(&mut index).collect();
    let pref_idx: Vec<usize> = preferred.iter().map(&mut index).collect();
    let hs: Vec<Box<dyn Heuristic + 't>> = kinds
        .into_iter()
        .map(|kind| {
            Box::new(Impl {
                kind,
                task: t,
                preferred: Vec::new(),
            }) as Box<dyn Heuristic + 't>
        })
        .collect();
    Evaluators::new(hs, &open_idx, &pref_idx, t.operators().len())
}

/// Runs `engine` with the test heuristics and weight `w`, without limits.
pub(crate) fn run_config(
    t: &Task,
    engine: Engine,
    open: &[TestH],
    preferred: &[TestH],
    w: u32,
) -> SearchResult {
    let config = SearchConfig {
        engine,
        // The kinds only matter for the engine spec; the heuristics come
        // from `open` and `preferred`.
        heuristics: vec![HeuristicKind::Blind; open.len()],
        preferred: vec![HeuristicKind::Blind; preferred.len()],
        weight: w,
        alias: None,
        options: Default::default(),
        phases: Vec::new(),
        non_unit: None,
        open: None,
    };
    let spec = EngineSpec::for_config(&config);
    let mut evals = test_evaluators(t, open, preferred);
    let mut control = Control::new(std::time::Instant::now());
    super::search(t, &spec, &mut evals, &mut control)
}
