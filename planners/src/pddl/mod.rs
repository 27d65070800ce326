//! The PDDL front end: parsing, semantic checks and printing.
//!
//! This module owns the way from PDDL text to a checked [`ast::Domain`] and
//! [`ast::Problem`], and back to text. It is built in passes, one file each:
//!
//! ```text
//! text ──sexpr──► S-expressions ──parser──► AST ──check──► checked AST ──printer──► text
//! ```
//!
//! - `sexpr`: a nom tokenizer and an S-expression reader with byte spans,
//!   using an explicit stack and a depth cap, so hostile input cannot
//!   overflow the stack;
//! - `parser`: the grammar of the supported fragment, with "expected X,
//!   found Y" errors; everything outside the fragment is refused as
//!   [`diagnostic::DiagnosticKind::Unsupported`];
//! - `check`: undefined names, arities, types, duplicates, and the problem
//!   against its domain (with the leniencies real PDDL needs, listed there);
//! - `printer`: indented PDDL with `parse(print(ast)) == ast`.
//!
//! The supported fragment: `:strips`, `:typing` (hierarchies, `either`),
//! `:negative-preconditions`, `:disjunctive-preconditions`, `:equality`,
//! `:existential-preconditions`, `:universal-preconditions`,
//! `:quantified-preconditions`, `:conditional-effects`, `:adl`,
//! `:action-costs` (a `total-cost` function increased by constants or by
//! static function terms, and `(:metric minimize (total-cost))`), and
//! `:constants`. Names are case-insensitive and stored lower-cased.
//!
//! Every error is one [`Diagnostic`]: file, line, column, a one-line message
//! and the source line with a caret. Parsing is linear in the input size.

pub mod ast;
pub mod diagnostic;
pub mod text;

mod check;
mod parser;
mod printer;
mod sexpr;

use diagnostic::Diagnostic;

pub use printer::{print_domain, print_problem};

/// A domain and a problem as PDDL text, with the file names diagnostics
/// cite.
#[derive(Clone, Copy, Debug)]
pub struct PddlText<'a> {
    /// The domain's text.
    pub domain: &'a str,
    /// The domain's file name, for diagnostics.
    pub domain_file: &'a str,
    /// The problem's text.
    pub problem: &'a str,
    /// The problem's file name, for diagnostics.
    pub problem_file: &'a str,
}

/// Parses a domain and runs every domain-internal semantic check.
///
/// Parent types that are used but never declared are added to
/// [`ast::Domain::types`] as subtypes of `object` (a common leniency).
pub fn parse_domain(text: &str, file: &str) -> Result<ast::Domain, Box<Diagnostic>> {
    let mut d = parser::domain(text, file)?;
    check::domain(&mut d, text, file)?;
    Ok(d)
}

/// Parses a problem's syntax; [`check_problem`] checks it against a domain.
pub fn parse_problem(text: &str, file: &str) -> Result<ast::Problem, Box<Diagnostic>> {
    parser::problem(text, file).map(|(p, _)| p)
}

/// Checks a problem against its domain: the domain name, objects, every
/// `:init` fact and value, the goal and the metric.
///
/// `text` is the problem's source, which diagnostics quote. The negative
/// literals of `:init`, which the AST leaves out, are re-read from it and
/// checked too; a problem built in code may pass any text (even `""`).
pub fn check_problem(
    domain: &ast::Domain,
    problem: &ast::Problem,
    text: &str,
    file: &str,
) -> Result<(), Box<Diagnostic>> {
    let negatives = match parser::problem(text, file) {
        Ok((_, negatives)) => negatives,
        Err(_) => Vec::new(),
    };
    check::problem(domain, problem, &negatives, text, file)
}

/// Parses and checks both texts of `text`; the usual entry point.
/// Diagnostics cite `text`'s file names.
pub fn parse_task(text: PddlText<'_>) -> Result<(ast::Domain, ast::Problem), Box<Diagnostic>> {
    let domain = parse_domain(text.domain, text.domain_file)?;
    let (problem, negatives) = parser::problem(text.problem, text.problem_file)?;
    check::problem(
        &domain,
        &problem,
        &negatives,
        text.problem,
        text.problem_file,
    )?;
    Ok((domain, problem))
}

/// Whether a text is a domain file (`(define (domain ...`), ignoring
/// comments, whitespace and case. Used by `armplan compare`.
pub fn is_domain_text(text: &str) -> bool {
    sexpr::starts_with(text, &["(", "define", "(", "domain"])
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOMAIN: &str = "; blocks
(define (domain blocks)
  (:requirements :strips :typing :action-costs)
  (:types block)
  (:predicates (on ?x ?y - block) (clear ?x - block))
  (:functions (total-cost) - number (move-cost ?b - block) - number)
  (:action move
    :parameters (?x ?y - block)
    :precondition (and (clear ?x) (clear ?y) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (not (clear ?y)) (increase (total-cost) (move-cost ?x)))))";

    const PROBLEM: &str = "(define (problem p) (:domain BLOCKS)
  (:objects a b - block)
  (:init (clear a) (clear b) (= (move-cost a) 2) (= (move-cost b) 3) (= (total-cost) 0))
  (:goal (on a b))
  (:metric minimize (total-cost)))";

    #[test]
    fn task_parses_checks_and_round_trips() {
        let (d, p) = parse_task(PddlText {
            domain: DOMAIN,
            domain_file: "d.pddl",
            problem: PROBLEM,
            problem_file: "p.pddl",
        })
        .unwrap();
        assert_eq!(d.actions.len(), 1);
        assert_eq!(p.init.len(), 5);
        let d2 = parse_domain(&print_domain(&d), "printed").unwrap();
        let p2 = parse_problem(&print_problem(&p), "printed").unwrap();
        assert_eq!(d2, d);
        assert_eq!(p2, p);
    }

    /// Corners of the printer: an `object` group before a typed one,
    /// `either`, empty preconditions and effects, nested `when`, implicit
    /// parent types, numbers written as `3.0`, negative `:init` literals.
    #[test]
    fn unusual_trees_round_trip() {
        let d = parse_domain(
            "(define (domain odd) (:requirements :adl :action-costs)
              (:types a b - v)
              (:constants k - object j - a)
              (:predicates (p ?x - object ?y - a ?z) (q ?x - (either a b)) (r))
              (:functions (total-cost))
              (:action one :parameters (?x ?y - a ?w) :precondition ()
               :effect (and (when (r) (when (q ?y) (and))) (increase (total-cost) 3.0)))
              (:action two :parameters () :effect ()))",
            "odd.pddl",
        )
        .unwrap();
        assert_eq!(d.types.last(), Some(&ast::TypedName::new("v", "object")));
        let printed = print_domain(&d);
        assert!(printed.contains("(p ?x - object ?y - a ?z)"), "{printed}");
        assert_eq!(parse_domain(&printed, "printed").unwrap(), d);
        let text = "(define (problem o) (:domain odd) (:objects m - b n)
            (:init (not (r)) (q m) (p n j k)) (:goal (and)))";
        let (_, p) = parse_task(PddlText {
            domain: &printed,
            domain_file: "printed",
            problem: text,
            problem_file: "o.pddl",
        })
        .unwrap();
        assert_eq!(p.init.len(), 2);
        assert_eq!(parse_problem(&print_problem(&p), "printed").unwrap(), p);
    }

    #[test]
    fn problem_against_the_wrong_domain() {
        let other = PROBLEM.replace("BLOCKS", "other");
        let e = parse_task(PddlText {
            domain: DOMAIN,
            domain_file: "d.pddl",
            problem: &other,
            problem_file: "p.pddl",
        })
        .unwrap_err();
        assert_eq!(e.kind, diagnostic::DiagnosticKind::DomainMismatch);
        assert_eq!(
            e.headline(),
            "p.pddl:1:30: problem is for domain `other`, but the domain is `blocks`"
        );
    }

    #[test]
    fn negative_init_literals_are_checked_by_check_problem() {
        let d = parse_domain(DOMAIN, "d.pddl").unwrap();
        let text = PROBLEM.replace("(clear b)", "(not (clear c))");
        let p = parse_problem(&text, "p.pddl").unwrap();
        let e = check_problem(&d, &p, &text, "p.pddl").unwrap_err();
        assert_eq!(e.message, "undefined object `c`");
        // A problem built in code has no text to re-read.
        assert!(check_problem(&d, &parse_problem(PROBLEM, "p").unwrap(), "", "gen").is_ok());
    }

    #[test]
    fn recognises_domain_text() {
        assert!(is_domain_text(DOMAIN));
        assert!(is_domain_text("  ( DEFINE ;c\n (Domain x"));
        assert!(!is_domain_text(PROBLEM));
        assert!(!is_domain_text(""));
        assert!(!is_domain_text("(define"));
    }
}
