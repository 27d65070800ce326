//! Plans: sequences of ground action applications, and the `sas_plan` format.
//!
//! A [`Plan`] names actions and objects as text (`(pick-up arm1 a table1)`),
//! not by operator ids, so that a plan read from a file, one produced by
//! Fast Downward and one produced by native search are the same kind of
//! value and go through the same validator.
//!
//! [`parse_plan`] reads plan files. It checks what can be checked without
//! executing the plan (the action exists, the arity, the objects exist), so
//! that a typo is reported with its line and column; whether the steps
//! apply is [`crate::validate()`]'s job.

use std::fmt;

use crate::pddl::ast::{Domain, Problem, Span};
use crate::pddl::diagnostic::{Diagnostic, DiagnosticKind};
use crate::task::Cost;

/// One step of a plan: an action schema name and the objects bound to its
/// parameters, all lower-case.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PlanStep {
    /// The action's name, lower-case.
    pub action: String,
    /// The objects the action is applied to, in parameter order.
    pub args: Vec<String>,
}

impl PlanStep {
    /// The step `(action args...)`.
    pub fn new(action: impl Into<String>, args: &[&str]) -> PlanStep {
        PlanStep {
            action: action.into().to_lowercase(),
            args: args.iter().map(|a| a.to_lowercase()).collect(),
        }
    }
}

impl fmt::Display for PlanStep {
    /// `(action arg1 arg2)`, as in Fast Downward's `sas_plan`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}", self.action)?;
        for a in &self.args {
            write!(f, " {a}")?;
        }
        f.write_str(")")
    }
}

/// A sequential plan and its cost.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct Plan {
    /// The steps in execution order.
    pub steps: Vec<PlanStep>,
    /// The cost under the task's cost function (the number of steps for a
    /// task without action costs).
    pub cost: Cost,
    /// Whether `cost` comes from action costs (`general cost`) rather than
    /// counting steps (`unit cost`); decides the `sas_plan` trailer.
    pub general_cost: bool,
}

impl Plan {
    /// The number of steps.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Whether the plan has no steps (the goal holds initially).
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// The plan in Fast Downward's `sas_plan` format, trailer included:
    /// one `(action args)` per line, then `; cost = N (unit cost)` or
    /// `; cost = N (general cost)`.
    pub fn to_sas_plan(&self) -> String {
        let mut s = String::new();
        for step in &self.steps {
            s.push_str(&step.to_string());
            s.push('\n');
        }
        let kind = if self.general_cost {
            "general cost"
        } else {
            "unit cost"
        };
        s.push_str(&format!("; cost = {} ({kind})\n", self.cost));
        s
    }
}

/// Reads Fast Downward's `sas_plan` format and its usual variants: one
/// `(action arg...)` per line, optional parentheses, `;` comments
/// (including the `; cost = N (unit cost)` trailer), any case, blank lines,
/// and the `0: (action ...)` step numbers and `[1]` durations that other
/// planners and VAL write. Checks each step against the domain and
/// problem: an unknown action, an unknown object or a wrong arity is a
/// [`Diagnostic`] naming file, line and column.
///
/// The returned plan's `cost` is what the file *claims*: the number in its
/// last `; cost = N (...)` trailer, or the number of steps when it has
/// none; `general_cost` is whether the trailer says `general cost` (without
/// a trailer: whether the problem has a metric). The actual cost, computed
/// from the domain's action costs, is what [`crate::validate::validate`]
/// reports.
pub fn parse_plan(
    text: &str,
    file: &str,
    domain: &Domain,
    problem: &Problem,
) -> Result<Plan, Box<Diagnostic>> {
    let objects: std::collections::HashSet<&str> = domain
        .constants
        .iter()
        .chain(&problem.objects)
        .map(|o| o.name.as_str())
        .collect();
    let error = |kind, start: usize, end: usize, message: String| {
        Box::new(Diagnostic::new(
            kind,
            file,
            text,
            Span::new(start, end),
            message,
        ))
    };
    let mut steps = Vec::new();
    let mut claimed: Option<(Cost, bool)> = None;
    let mut line_start = 0;
    for line in text.split_inclusive('\n') {
        let offset = line_start;
        line_start += line.len();
        let (code, comment) = match line.find(';') {
            Some(i) => (&line[..i], Some(&line[i + 1..])),
            None => (line, None),
        };
        if let Some(c) = comment.and_then(cost_trailer) {
            claimed = Some(c);
        }
        let Some(tokens) = step_tokens(code, offset)
            .map_err(|(at, msg)| error(DiagnosticKind::Syntax, at, at + 1, msg))?
        else {
            continue;
        };
        steps.push(resolve_step(&tokens, domain, &objects, &error)?);
    }
    let (cost, general_cost) = claimed.unwrap_or((steps.len() as Cost, problem.metric.is_some()));
    Ok(Plan {
        steps,
        cost,
        general_cost,
    })
}

/// A located plan diagnostic: kind, start and end byte, message.
type StepError<'e> = dyn Fn(DiagnosticKind, usize, usize, String) -> Box<Diagnostic> + 'e;

/// The step that `tokens` write: a known action, its number of
/// arguments, known objects. Names are lower-cased, as PDDL's are.
fn resolve_step(
    tokens: &StepTokens<'_>,
    domain: &Domain,
    objects: &std::collections::HashSet<&str>,
    error: &StepError,
) -> Result<PlanStep, Box<Diagnostic>> {
    let (action_tok, action_at) = &tokens.words[0];
    let action_name = action_tok.to_lowercase();
    let Some(action) = domain.action(&action_name) else {
        return Err(error(
            DiagnosticKind::Undefined,
            *action_at,
            action_at + action_tok.len(),
            format!("unknown action `{action_name}`"),
        ));
    };
    let args = &tokens.words[1..];
    if args.len() != action.parameters.len() {
        return Err(error(
            DiagnosticKind::Arity,
            tokens.start,
            tokens.end,
            format!(
                "action `{action_name}` takes {} argument{}, found {}",
                action.parameters.len(),
                if action.parameters.len() == 1 {
                    ""
                } else {
                    "s"
                },
                args.len()
            ),
        ));
    }
    let mut names = Vec::with_capacity(args.len());
    for (word, at) in args {
        let name = word.to_lowercase();
        if !objects.contains(name.as_str()) {
            return Err(error(
                DiagnosticKind::Undefined,
                *at,
                at + word.len(),
                format!("unknown object `{name}`"),
            ));
        }
        names.push(name);
    }
    Ok(PlanStep {
        action: action_name,
        args: names,
    })
}

/// The words of one step and where they are, in bytes of the whole text.
struct StepTokens<'t> {
    words: Vec<(&'t str, usize)>,
    start: usize,
    end: usize,
}

/// Splits one line (without its comment) into a step; `Ok(None)` for a
/// blank line; `Err((offset, message))` for malformed text. Offsets are in
/// bytes of the whole text (`offset` is where the line starts).
fn step_tokens(code: &str, offset: usize) -> Result<Option<StepTokens<'_>>, (usize, String)> {
    let lead = code.len() - code.trim_start().len();
    let mut t = code.trim();
    if t.is_empty() {
        return Ok(None);
    }
    let mut base = offset + lead;
    // An optional step number such as `0:` or `12.000:`.
    if let Some(colon) = t.find(':') {
        let number = &t[..colon];
        if !number.is_empty() && number.chars().all(|c| c.is_ascii_digit() || c == '.') {
            let after = &t[colon + 1..];
            base += colon + 1 + (after.len() - after.trim_start().len());
            t = after.trim();
        }
    }
    // An optional duration such as `[1]` or `[1.000]` after the step.
    if t.ends_with(']') {
        if let Some(open) = t.rfind('[') {
            if open > 0 {
                t = t[..open].trim_end();
            }
        }
    }
    if t.is_empty() {
        return Err((base, "empty plan step".into()));
    }
    let (inner, inner_base) = match t.strip_prefix('(') {
        Some(after) => match after.strip_suffix(')') {
            Some(inner) => (inner, base + 1),
            None => return Err((base + t.len(), "expected `)` at the end of the step".into())),
        },
        None => (t, base),
    };
    if let Some(i) = inner.find(['(', ')']) {
        return Err((
            inner_base + i,
            format!("unexpected `{}` inside a plan step", &inner[i..i + 1]),
        ));
    }
    let mut words = Vec::new();
    let mut i = 0;
    while i < inner.len() {
        let rest = &inner[i..];
        let skip = rest.len() - rest.trim_start().len();
        if skip > 0 {
            i += skip;
            continue;
        }
        let len = rest.find(char::is_whitespace).unwrap_or(rest.len());
        words.push((&rest[..len], inner_base + i));
        i += len;
    }
    if words.is_empty() {
        return Err((base, "empty plan step".into()));
    }
    Ok(Some(StepTokens {
        words,
        start: base,
        end: base + t.len(),
    }))
}

/// Reads `cost = N (unit cost)` / `cost = N (general cost)` from a comment.
fn cost_trailer(comment: &str) -> Option<(Cost, bool)> {
    let rest = comment.trim().strip_prefix("cost")?.trim_start();
    let rest = rest.strip_prefix('=')?.trim_start();
    let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
    let cost = digits.parse().ok()?;
    let general = rest[digits.len()..].contains("general");
    Some((cost, general))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pddl::parse_task;

    const DOMAIN: &str = "(define (domain b)
      (:requirements :strips :typing)
      (:types block)
      (:predicates (on ?x ?y - block) (clear ?x - block))
      (:action move :parameters (?x ?y - block)
        :precondition (clear ?x) :effect (on ?x ?y))
      (:action noop :parameters () :effect ()))";
    const PROBLEM: &str = "(define (problem p) (:domain b) (:objects a c - block)
      (:init (clear a)) (:goal (on a c)))";

    fn parse(text: &str) -> Result<Plan, Box<Diagnostic>> {
        let (d, p) = parse_task(crate::PddlText {
            domain: DOMAIN,
            domain_file: "d.pddl",
            problem: PROBLEM,
            problem_file: "p.pddl",
        })
        .unwrap();
        parse_plan(text, "plan", &d, &p)
    }

    #[test]
    fn reads_sas_plan_and_its_variants() {
        let plan = parse(
            "; a comment\n(move a c)\n\nMOVE C A ; shouting, no parentheses\n0: (noop) [1]\n  1.000:   ( move a a )\n; cost = 4 (unit cost)\n",
        )
        .unwrap();
        assert_eq!(
            plan.steps,
            [
                PlanStep::new("move", &["a", "c"]),
                PlanStep::new("move", &["c", "a"]),
                PlanStep::new("noop", &[]),
                PlanStep::new("move", &["a", "a"]),
            ]
        );
        assert_eq!((plan.cost, plan.general_cost), (4, false));
    }

    #[test]
    fn cost_without_trailer_is_the_number_of_steps() {
        let plan = parse("(noop)\n(noop)").unwrap();
        assert_eq!((plan.cost, plan.general_cost), (2, false));
        let plan = parse("(noop)\n; cost = 17 (general cost)").unwrap();
        assert_eq!((plan.cost, plan.general_cost), (17, true));
    }

    #[test]
    fn unknown_action_object_and_arity_are_located() {
        let e = parse("(move a c)\n  (jump a)\n").unwrap_err();
        assert_eq!(e.kind, DiagnosticKind::Undefined);
        assert_eq!(e.headline(), "plan:2:4: unknown action `jump`");
        let e = parse("(move a zz)").unwrap_err();
        assert_eq!(e.headline(), "plan:1:9: unknown object `zz`");
        assert_eq!(
            e.to_string(),
            "plan:1:9: unknown object `zz`\n1 | (move a zz)\n  |         ^^"
        );
        let e = parse("(noop)\n(move a)").unwrap_err();
        assert_eq!(e.kind, DiagnosticKind::Arity);
        assert_eq!(
            e.headline(),
            "plan:2:1: action `move` takes 2 arguments, found 1"
        );
    }

    #[test]
    fn malformed_steps_are_syntax_errors() {
        let e = parse("(move a c").unwrap_err();
        assert_eq!(e.kind, DiagnosticKind::Syntax);
        assert_eq!(
            e.headline(),
            "plan:1:10: expected `)` at the end of the step"
        );
        let e = parse("(move (a) c)").unwrap_err();
        assert_eq!(e.headline(), "plan:1:7: unexpected `(` inside a plan step");
        let e = parse("()").unwrap_err();
        assert_eq!(e.headline(), "plan:1:1: empty plan step");
    }

    proptest::proptest! {
        #[test]
        fn arbitrary_text_never_panics(text in "[()\\[\\]:;. aAcmovenp0-9\n\té€]{0,80}") {
            if let Ok(plan) = parse(&text) {
                proptest::prop_assert!(plan.steps.len() <= text.lines().count());
            }
        }
    }
}
