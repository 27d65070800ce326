//! The structural pass: from S-expressions to the AST.
//!
//! This module owns the PDDL grammar of the supported fragment (see the
//! module documentation of [`super`]): it walks the tree that
//! [`super::sexpr::read`] built and produces [`super::ast::Domain`] and
//! [`super::ast::Problem`] values, or the first [`Diagnostic`] with a precise
//! "expected X, found Y" message. It checks shape only; whether a name is
//! declared, or an argument has the right type, is `check.rs`'s job.
//!
//! Invariants:
//! - Recursion follows the S-expression tree, whose depth the reader caps at
//!   [`super::sexpr::MAX_DEPTH`], so no input can overflow the stack here.
//! - Every construct outside the fragment (durative actions, numeric fluents,
//!   derived predicates, preferences, constraints, timed initial literals,
//!   other metrics) is refused with [`DiagnosticKind::Unsupported`] at the
//!   token that introduces it, never skipped or read as something else.
//! - Keywords and names are matched case-insensitively; names are stored
//!   lower-cased, variables without their `?` (their span keeps it).
//!
//! Shape rules worth knowing: an action needs `:parameters` (as PDDL's
//! grammar says), then an optional `:precondition` and an optional
//! `:effect`, in that order; the sections of a domain or problem may come in
//! any order, each once (real files vary); `()` is the empty conjunction
//! wherever a condition or effect is expected; a name starts with a letter
//! and continues with letters, digits, `-` and `_`.

use super::ast::{
    Action, Atom, Condition, Domain, Effect, FunctionDecl, FunctionTerm, InitEntry, Metric, Name,
    NumericExpr, PredicateDecl, Problem, Requirement, RequirementKind, Span, Term, Type, TypedName,
};
use super::diagnostic::{Diagnostic, DiagnosticKind};
use super::sexpr::{read, shorten, SExpr};

pub(crate) type PResult<T> = Result<T, Box<Diagnostic>>;

/// Requirements that are well-known PDDL but outside the fragment; anything
/// else that is not in [`RequirementKind`] is reported as unknown.
const UNSUPPORTED_REQUIREMENTS: &[&str] = &[
    ":durative-actions",
    ":duration-inequalities",
    ":continuous-effects",
    ":fluents",
    ":numeric-fluents",
    ":object-fluents",
    ":derived-predicates",
    ":timed-initial-literals",
    ":preferences",
    ":constraints",
    ":time",
    ":domain-axioms",
    ":safety-constraints",
    ":expression-evaluation",
    ":open-world",
    ":true-negation",
    ":ucpop",
    ":action-expansions",
    ":foreach-expansions",
    ":dag-expansions",
    ":subgoals-through-axioms",
];

/// Heads that make a list a formula (or an effect) rather than an atom.
const CONNECTIVES: &[&str] = &[
    "and",
    "or",
    "not",
    "imply",
    "exists",
    "forall",
    "when",
    "=",
    "increase",
    "decrease",
    "assign",
    "scale-up",
    "scale-down",
    "preference",
];

/// The source being parsed, for diagnostics.
struct Parser<'t> {
    text: &'t str,
    file: &'t str,
}

/// The items of a list, consumed left to right, with the list's closing
/// parenthesis as the place to point at when an item is missing.
struct Items<'s, 'a> {
    items: &'s [SExpr<'a>],
    pos: usize,
    close: Span,
}

impl<'s, 'a> Items<'s, 'a> {
    fn of(items: &'s [SExpr<'a>], span: Span) -> Items<'s, 'a> {
        Items {
            items,
            pos: 0,
            close: Span::new(span.end.saturating_sub(1), span.end),
        }
    }

    fn next(&mut self) -> Option<&'s SExpr<'a>> {
        let e = self.items.get(self.pos);
        if e.is_some() {
            self.pos += 1;
        }
        e
    }

    fn peek(&self) -> Option<&'s SExpr<'a>> {
        self.items.get(self.pos)
    }

    fn rest(&self) -> &'s [SExpr<'a>] {
        &self.items[self.pos..]
    }
}

/// How a typed list's entries are written.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Entry {
    Variable,
    Name,
}

fn is_name(t: &str) -> bool {
    let mut cs = t.chars();
    matches!(cs.next(), Some(c) if c.is_ascii_alphabetic())
        && cs.all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
}

/// Lower-cased keyword text of an atom, for case-insensitive matching.
fn keyword(e: &SExpr) -> Option<String> {
    e.atom().map(|t| t.to_ascii_lowercase())
}

/// A non-negative integer such as `3` or `3.0`, or the diagnostic saying
/// why the token is not one (a syntax error when it is not a number at
/// all, so callers can say what they expected instead).
fn parse_number(t: &str) -> Result<i64, (DiagnosticKind, String)> {
    let (int, frac) = match t.split_once('.') {
        Some((i, f)) => (i, Some(f)),
        None => (t, None),
    };
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    let unsigned = int.strip_prefix(['-', '+']).unwrap_or(int);
    let numeric = digits(unsigned) && frac.is_none_or(|f| f.is_empty() || digits(f));
    if !numeric {
        return Err((
            DiagnosticKind::Syntax,
            format!("expected a number, found `{}`", shorten(t)),
        ));
    }
    if int.starts_with('-')
        && !(unsigned.bytes().all(|b| b == b'0')
            && frac.is_none_or(|f| f.bytes().all(|b| b == b'0')))
    {
        return Err((
            DiagnosticKind::Invalid,
            format!("expected a non-negative cost, found `{}`", shorten(t)),
        ));
    }
    if frac.is_some_and(|f| f.bytes().any(|b| b != b'0')) {
        return Err((
            DiagnosticKind::Unsupported,
            format!(
                "unsupported feature `{}`: action costs must be integers",
                shorten(t)
            ),
        ));
    }
    unsigned.parse::<i64>().map_err(|_| {
        (
            DiagnosticKind::Invalid,
            format!("number `{}` is too large", shorten(t)),
        )
    })
}

/// Whether a token reads as a number (of any sign), for error messages that
/// must tell a misplaced number from a misspelt name.
fn looks_numeric(t: &str) -> bool {
    let t = t.strip_prefix(['-', '+']).unwrap_or(t);
    t.starts_with(|c: char| c.is_ascii_digit())
        && t.bytes().all(|b| b.is_ascii_digit() || b == b'.')
}

impl<'t> Parser<'t> {
    fn err(&self, kind: DiagnosticKind, span: Span, message: impl Into<String>) -> Box<Diagnostic> {
        Box::new(Diagnostic::new(kind, self.file, self.text, span, message))
    }

    fn syntax(&self, span: Span, message: impl Into<String>) -> Box<Diagnostic> {
        self.err(DiagnosticKind::Syntax, span, message)
    }

    fn unsupported(&self, span: Span, what: &str) -> Box<Diagnostic> {
        self.err(
            DiagnosticKind::Unsupported,
            span,
            format!("unsupported feature `{what}`"),
        )
    }

    /// "expected X, found Y", pointing at the found item or at the closing
    /// parenthesis when the list ended.
    fn expected(&self, what: &str, found: Option<&SExpr>, items: &Items) -> Box<Diagnostic> {
        match found {
            Some(e) => self.syntax(e.span(), format!("expected {what}, found {}", e.describe())),
            None => self.syntax(items.close, format!("expected {what}, found `)`")),
        }
    }

    /// Checks that a list has no items left.
    fn end(&self, items: &mut Items, after: &str) -> PResult<()> {
        match items.next() {
            None => Ok(()),
            Some(e) => Err(self.syntax(
                e.span(),
                format!("expected `)` after {after}, found {}", e.describe()),
            )),
        }
    }

    fn list<'s, 'a>(
        &self,
        e: Option<&'s SExpr<'a>>,
        what: &str,
        parent: &Items,
    ) -> PResult<Items<'s, 'a>> {
        match e {
            Some(SExpr::List(items, span)) => Ok(Items::of(items, *span)),
            other => Err(self.expected(what, other, parent)),
        }
    }

    fn name(&self, e: Option<&SExpr>, what: &str, parent: &Items) -> PResult<Name> {
        match e {
            Some(SExpr::Atom(t, span)) if is_name(t) => Ok(Name::spanned(*t, *span)),
            other => Err(self.expected(what, other, parent)),
        }
    }

    fn variable(&self, e: Option<&SExpr>, parent: &Items) -> PResult<Name> {
        match e {
            Some(SExpr::Atom(t, span)) if t.starts_with('?') && is_name(&t[1..]) => {
                Ok(Name::spanned(&t[1..], *span))
            }
            other => Err(self.expected("a variable such as ?x", other, parent)),
        }
    }

    fn term(&self, e: Option<&SExpr>, parent: &Items) -> PResult<Term> {
        match e {
            Some(SExpr::Atom(t, _)) if t.starts_with('?') => {
                self.variable(e, parent).map(Term::Variable)
            }
            Some(SExpr::Atom(t, span)) if is_name(t) => {
                Ok(Term::Constant(Name::spanned(*t, *span)))
            }
            other => Err(self.expected("a term (a variable such as ?x or a name)", other, parent)),
        }
    }

    /// The items of the single top-level `(define ...)` form, after
    /// `define`, and the header `(kind name)`.
    fn define<'s, 'a>(
        &self,
        exprs: &'s [SExpr<'a>],
        kind: &str,
    ) -> PResult<(Items<'s, 'a>, Name, Span)> {
        let what = format!("`(define ({kind} ...) ...)`");
        let Some(first) = exprs.first() else {
            return Err(self.syntax(
                Span::new(self.text.len(), self.text.len()),
                format!("expected {what}, found end of file"),
            ));
        };
        if let Some(extra) = exprs.get(1) {
            return Err(self.syntax(
                extra.span(),
                format!(
                    "expected end of file after the {kind} definition, found {}",
                    extra.describe()
                ),
            ));
        }
        let SExpr::List(items, span) = first else {
            return Err(self.syntax(
                first.span(),
                format!("expected {what}, found {}", first.describe()),
            ));
        };
        let mut items = Items::of(items, *span);
        match items.next() {
            Some(e) if keyword(e).as_deref() == Some("define") => {}
            other => return Err(self.expected("`define`", other, &items)),
        }
        let header_what = format!("`({kind} NAME)`");
        let header = items.next();
        let mut h = match header {
            Some(SExpr::List(hs, hspan)) => Items::of(hs, *hspan),
            other => return Err(self.expected(&header_what, other, &items)),
        };
        match h.next() {
            Some(e) if keyword(e).as_deref() == Some(kind) => {}
            _ => {
                let found = header.map(|e| e.describe()).unwrap_or_default();
                return Err(self.syntax(
                    header.map(|e| e.span()).unwrap_or(items.close),
                    format!("expected {header_what}, found {found}"),
                ));
            }
        }
        let name = self.name(h.next(), &format!("a {kind} name"), &h)?;
        self.end(&mut h, &format!("the {kind} name"))?;
        Ok((items, name, *span))
    }

    /// The section lists of a `define` body: each is a list headed by a
    /// `:keyword`. Returns the keyword, the section's items after it, and
    /// the section's span.
    fn section<'s, 'a>(&self, e: &'s SExpr<'a>) -> PResult<(String, Items<'s, 'a>, Span)> {
        let SExpr::List(items, span) = e else {
            return Err(self.syntax(
                e.span(),
                format!(
                    "expected a section such as `(:action ...)`, found {}",
                    e.describe()
                ),
            ));
        };
        let mut its = Items::of(items, *span);
        match its.next() {
            Some(SExpr::Atom(t, _)) if t.starts_with(':') => {
                Ok((t.to_ascii_lowercase(), its, *span))
            }
            other => Err(self.expected("a section keyword such as `:action`", other, &its)),
        }
    }

    fn requirements(&self, items: &mut Items) -> PResult<Vec<Requirement>> {
        let mut out = Vec::new();
        while let Some(e) = items.next() {
            match e {
                SExpr::Atom(t, span) if t.starts_with(':') => {
                    let lower = t.to_ascii_lowercase();
                    if let Some(kind) = RequirementKind::from_keyword(&lower) {
                        out.push(Requirement { kind, span: *span });
                    } else if UNSUPPORTED_REQUIREMENTS.contains(&lower.as_str()) {
                        return Err(self.err(
                            DiagnosticKind::Unsupported,
                            *span,
                            format!("unsupported requirement `{lower}`"),
                        ));
                    } else {
                        return Err(self.err(
                            DiagnosticKind::Unsupported,
                            *span,
                            format!("unknown requirement `{}`", shorten(&lower)),
                        ));
                    }
                }
                other => {
                    return Err(self.expected(
                        "a requirement such as `:strips`",
                        Some(other),
                        items,
                    ))
                }
            }
        }
        Ok(out)
    }

    /// A type: a name or `(either t1 t2 ...)`.
    fn ty(&self, e: Option<&SExpr>, parent: &Items) -> PResult<Type> {
        match e {
            Some(SExpr::Atom(..)) => self.name(e, "a type name", parent).map(Type::Named),
            Some(SExpr::List(items, span)) => {
                let mut its = Items::of(items, *span);
                match its.next() {
                    Some(h) if keyword(h).as_deref() == Some("either") => {}
                    _ => {
                        return Err(self.expected("a type name or `(either ...)`", e, parent));
                    }
                }
                let mut names = vec![self.name(its.next(), "a type name", &its)?];
                while let Some(n) = its.next() {
                    names.push(self.name(Some(n), "a type name", &its)?);
                }
                Ok(Type::Either(names))
            }
            None => Err(self.expected("a type after `-`", None, parent)),
        }
    }

    /// `a b - t c - (either u v) d`: names (or variables) with types; an
    /// untyped tail is of type `object`.
    fn typed_list(&self, items: &mut Items, entry: Entry) -> PResult<Vec<TypedName>> {
        let mut out: Vec<TypedName> = Vec::new();
        let mut pending = 0;
        while let Some(e) = items.next() {
            if e.atom() == Some("-") {
                if pending == 0 {
                    let what = match entry {
                        Entry::Variable => "a variable",
                        Entry::Name => "a name",
                    };
                    return Err(self.syntax(e.span(), format!("expected {what} before `-`")));
                }
                let ty = self.ty(items.next(), items)?;
                let n = out.len();
                for t in &mut out[n - pending..] {
                    t.ty = ty.clone();
                }
                pending = 0;
                continue;
            }
            let name = match entry {
                Entry::Variable => self.variable(Some(e), items)?,
                Entry::Name => self.name(Some(e), "a name", items)?,
            };
            out.push(TypedName {
                name,
                ty: Type::object(),
            });
            pending += 1;
        }
        Ok(out)
    }

    // ---------------------------------------------------------------- domain

    fn domain(&self) -> PResult<Domain> {
        let exprs = read(self.text, self.file)?;
        let (mut items, name, span) = self.define(&exprs, "domain")?;
        let mut domain = Domain {
            name,
            requirements: Vec::new(),
            types: Vec::new(),
            constants: Vec::new(),
            predicates: Vec::new(),
            functions: Vec::new(),
            actions: Vec::new(),
            span,
        };
        // Sections are accepted in any order (real files vary), but each of
        // the declaration sections at most once.
        let mut seen: Vec<String> = Vec::new();
        while let Some(e) = items.next() {
            let (key, mut its, sspan) = self.section(e)?;
            let key_span = e_head_span(e);
            if key != ":action" && seen.contains(&key) {
                return Err(self.err(
                    DiagnosticKind::Duplicate,
                    key_span,
                    format!("duplicate `{key}` section"),
                ));
            }
            match key.as_str() {
                ":requirements" => domain.requirements = self.requirements(&mut its)?,
                ":types" => {
                    domain.types = self.typed_list(&mut its, Entry::Name)?;
                    // A type with several parents has no meaning in our
                    // type model (single inheritance), so `either` is
                    // refused here rather than guessed at.
                    if let Some(t) = domain
                        .types
                        .iter()
                        .find(|t| matches!(t.ty, Type::Either(_)))
                    {
                        let at = t.ty.names().first().map_or(t.name.span, |n| n.span);
                        return Err(self.err(
                            DiagnosticKind::Unsupported,
                            at,
                            "unsupported feature `either` as a parent type",
                        ));
                    }
                }
                ":constants" => domain.constants = self.typed_list(&mut its, Entry::Name)?,
                ":predicates" => domain.predicates = self.predicates(&mut its)?,
                ":functions" => domain.functions = self.functions(&mut its)?,
                ":action" => domain.actions.push(self.action(&mut its, sspan)?),
                ":derived" | ":durative-action" | ":process" | ":event" | ":axiom"
                | ":constraints" | ":extends" | ":timeless" | ":domain-variables" => {
                    return Err(self.unsupported(key_span, &key))
                }
                _ => {
                    return Err(self.syntax(
                        key_span,
                        format!("unknown domain section `{}`", shorten(&key)),
                    ))
                }
            }
            if key != ":action" {
                seen.push(key);
            }
        }
        Ok(domain)
    }

    fn predicates(&self, items: &mut Items) -> PResult<Vec<PredicateDecl>> {
        let mut out = Vec::new();
        while let Some(e) = items.next() {
            let mut its = self.list(Some(e), "a predicate such as `(on ?x ?y)`", items)?;
            let name = self.name(its.next(), "a predicate name", &its)?;
            let params = self.typed_list(&mut its, Entry::Variable)?;
            out.push(PredicateDecl { name, params });
        }
        Ok(out)
    }

    /// `(f ?x - t) - number ...`; only numeric functions (action costs).
    fn functions(&self, items: &mut Items) -> PResult<Vec<FunctionDecl>> {
        let mut out = Vec::new();
        while let Some(e) = items.next() {
            if e.atom() == Some("-") {
                if out.is_empty() {
                    return Err(self.syntax(e.span(), "expected a function before `-`"));
                }
                match items.next() {
                    Some(t) if keyword(t).as_deref() == Some("number") => {}
                    Some(t @ SExpr::Atom(name, _)) => {
                        return Err(self.err(
                            DiagnosticKind::Unsupported,
                            t.span(),
                            format!(
                                "unsupported function type `{}`: only `number` functions (action costs) are supported",
                                shorten(&name.to_ascii_lowercase())
                            ),
                        ))
                    }
                    other => return Err(self.expected("`number` after `-`", other, items)),
                }
                continue;
            }
            let mut its = self.list(Some(e), "a function such as `(total-cost)`", items)?;
            let name = self.name(its.next(), "a function name", &its)?;
            let params = self.typed_list(&mut its, Entry::Variable)?;
            out.push(FunctionDecl { name, params });
        }
        Ok(out)
    }

    fn action(&self, items: &mut Items, span: Span) -> PResult<Action> {
        let name = self.name(items.next(), "an action name", items)?;
        match items.next() {
            Some(e) if keyword(e).as_deref() == Some(":parameters") => {}
            other => return Err(self.expected("`:parameters`", other, items)),
        }
        let mut ps = self.list(
            items.next(),
            "a parameter list such as `(?x - block)`",
            items,
        )?;
        let parameters = self.typed_list(&mut ps, Entry::Variable)?;
        let mut precondition = None;
        let mut effect = None;
        while let Some(k) = items.next() {
            let key = keyword(k).unwrap_or_default();
            match key.as_str() {
                ":precondition" if precondition.is_none() && effect.is_none() => {
                    let Some(e) = items.next() else {
                        return Err(self.expected("a precondition", None, items));
                    };
                    precondition = Some(self.condition(e)?);
                }
                ":effect" if effect.is_none() => {
                    let Some(e) = items.next() else {
                        return Err(self.expected("an effect", None, items));
                    };
                    effect = Some(self.effect(e, None)?);
                }
                ":precondition" | ":effect" => {
                    return Err(self.syntax(
                        k.span(),
                        format!(
                            "unexpected `{key}`: an action has one `:precondition` followed by one `:effect`"
                        ),
                    ))
                }
                ":vars" | ":duration" | ":condition" | ":expansion" | ":only-in-expansions" => {
                    return Err(self.unsupported(k.span(), &key))
                }
                _ => {
                    let what = if effect.is_some() {
                        "`)` after the effect"
                    } else if precondition.is_some() {
                        "`:effect` or `)`"
                    } else {
                        "`:precondition`, `:effect` or `)`"
                    };
                    return Err(self.expected(what, Some(k), items));
                }
            }
        }
        Ok(Action {
            name,
            parameters,
            precondition,
            effect,
            span,
        })
    }

    /// A goal description. `()` is the empty conjunction.
    fn condition(&self, e: &SExpr) -> PResult<Condition> {
        let SExpr::List(list, span) = e else {
            return Err(self.syntax(
                e.span(),
                format!(
                    "expected a condition such as `(on ?x ?y)` or `(and ...)`, found {}",
                    e.describe()
                ),
            ));
        };
        let span = *span;
        let mut items = Items::of(list, span);
        let Some(h) = items.next() else {
            return Ok(Condition::And(Vec::new(), span));
        };
        let key = keyword(h).unwrap_or_default();
        match key.as_str() {
            "and" | "or" => {
                let cs = items
                    .rest()
                    .iter()
                    .map(|c| self.condition(c))
                    .collect::<PResult<Vec<_>>>()?;
                Ok(if key == "and" {
                    Condition::And(cs, span)
                } else {
                    Condition::Or(cs, span)
                })
            }
            "not" => {
                let c = self.one_condition(
                    &mut items,
                    "a condition after `not`",
                    "the condition of `not`",
                )?;
                Ok(Condition::Not(Box::new(c), span))
            }
            "imply" => {
                let a = self.one(&mut items, "a condition after `imply`")?;
                let a = self.condition(a)?;
                let b = self.one_condition(
                    &mut items,
                    "a second condition in `imply`",
                    "the two conditions of `imply`",
                )?;
                Ok(Condition::Imply(Box::new(a), Box::new(b), span))
            }
            "exists" | "forall" => self.quantified_condition(&key, &mut items, span),
            "=" => self.equality(&mut items, span),
            "<" | ">" | "<=" | ">=" => Err(self.err(
                DiagnosticKind::Unsupported,
                h.span(),
                format!("unsupported feature `{key}`: numeric conditions"),
            )),
            "preference" => Err(self.unsupported(h.span(), "preference")),
            "when" | "increase" | "decrease" | "assign" | "scale-up" | "scale-down" => {
                Err(self.syntax(h.span(), format!("unexpected `{key}` in a condition")))
            }
            _ => Ok(Condition::Atom(self.atom(&mut items, h, span)?)),
        }
    }

    /// `(exists (VARS) CONDITION)` or `(forall ...)` after its head `key`.
    fn quantified_condition(&self, key: &str, items: &mut Items, span: Span) -> PResult<Condition> {
        let mut vs = self.list(
            items.next(),
            "a variable list such as `(?x - block)`",
            items,
        )?;
        let vars = self.typed_list(&mut vs, Entry::Variable)?;
        let body = self.one_condition(
            items,
            &format!("a condition after the variables of `{key}`"),
            &format!("the condition of `{key}`"),
        )?;
        Ok(if key == "exists" {
            Condition::Exists(vars, Box::new(body), span)
        } else {
            Condition::Forall(vars, Box::new(body), span)
        })
    }

    /// `(= T1 T2)` after its head.
    fn equality(&self, items: &mut Items, span: Span) -> PResult<Condition> {
        if let Some(e) = items.rest().iter().find(|e| matches!(e, SExpr::List(..))) {
            return Err(self.err(
                DiagnosticKind::Unsupported,
                e.span(),
                "unsupported feature `=` on numeric expressions",
            ));
        }
        let a = self.term(items.next(), items)?;
        let b = self.term(items.next(), items)?;
        self.end(items, "the two terms of `=`")?;
        Ok(Condition::Equals(a, b, span))
    }

    /// Exactly one more item, which is returned; `what` says what it is.
    fn one<'s, 'a>(&self, items: &mut Items<'s, 'a>, what: &str) -> PResult<&'s SExpr<'a>> {
        match items.next() {
            Some(e) => Ok(e),
            None => Err(self.expected(what, None, items)),
        }
    }

    /// Exactly one condition as the last item of a list; `what` describes
    /// it when it is missing, `last` when something follows it.
    fn one_condition(&self, items: &mut Items, what: &str, last: &str) -> PResult<Condition> {
        let e = self.one(items, what)?;
        let c = self.condition(e)?;
        self.end(items, last)?;
        Ok(c)
    }

    /// `(p t1 ...)` whose head `h` has been read.
    fn atom(&self, items: &mut Items, h: &SExpr, span: Span) -> PResult<Atom> {
        let predicate = match h {
            SExpr::Atom(t, s) if is_name(t) => Name::spanned(*t, *s),
            _ => {
                return Err(self.syntax(
                    h.span(),
                    format!(
                        "expected a predicate name or a connective such as `and`, found {}",
                        h.describe()
                    ),
                ))
            }
        };
        let mut args = Vec::new();
        while let Some(a) = items.next() {
            args.push(self.term(Some(a), items)?);
        }
        Ok(Atom {
            predicate,
            args,
            span,
        })
    }

    /// An effect; `inside` names the enclosing `forall` or `when`, if any.
    fn effect(&self, e: &SExpr, inside: Option<&str>) -> PResult<Effect> {
        let SExpr::List(list, span) = e else {
            return Err(self.syntax(
                e.span(),
                format!(
                    "expected an effect such as `(on ?x ?y)` or `(and ...)`, found {}",
                    e.describe()
                ),
            ));
        };
        let span = *span;
        let mut items = Items::of(list, span);
        let Some(h) = items.next() else {
            return Ok(Effect::And(Vec::new(), span));
        };
        let key = keyword(h).unwrap_or_default();
        match key.as_str() {
            "and" => {
                let es = items
                    .rest()
                    .iter()
                    .map(|c| self.effect(c, inside))
                    .collect::<PResult<Vec<_>>>()?;
                Ok(Effect::And(es, span))
            }
            "not" => self.delete_effect(&mut items, span),
            "forall" => self.forall_effect(&mut items, span),
            "when" => self.when_effect(&mut items, span),
            "increase" => self.cost_effect(&mut items, h, inside, span),
            "decrease" | "assign" | "scale-up" | "scale-down" => {
                Err(self.unsupported(h.span(), &key))
            }
            "or" | "imply" | "exists" | "=" | "preference" => {
                Err(self.syntax(h.span(), format!("unexpected `{key}` in an effect")))
            }
            _ => Ok(Effect::Add(self.atom(&mut items, h, span)?)),
        }
    }

    /// `(not ATOM)` in an effect, after its head.
    fn delete_effect(&self, items: &mut Items, span: Span) -> PResult<Effect> {
        let a = self.one(items, "an atom after `not`")?;
        let not_atom = || {
            self.syntax(
                a.span(),
                format!(
                    "expected an atom such as `(on ?x ?y)` after `not`, found {}",
                    a.describe()
                ),
            )
        };
        let SExpr::List(its, aspan) = a else {
            return Err(not_atom());
        };
        let mut ai = Items::of(its, *aspan);
        let atom = match ai.next() {
            Some(h) if !keyword(h).is_some_and(|k| CONNECTIVES.contains(&k.as_str())) => {
                self.atom(&mut ai, h, *aspan)?
            }
            _ => return Err(not_atom()),
        };
        self.end(items, "the atom of `not`")?;
        Ok(Effect::Delete(atom, span))
    }

    /// `(forall (VARS) EFFECT)`, after its head.
    fn forall_effect(&self, items: &mut Items, span: Span) -> PResult<Effect> {
        let mut vs = self.list(
            items.next(),
            "a variable list such as `(?x - block)`",
            items,
        )?;
        let vars = self.typed_list(&mut vs, Entry::Variable)?;
        let body = self.one(items, "an effect after the variables of `forall`")?;
        let body = self.effect(body, Some("forall"))?;
        self.end(items, "the effect of `forall`")?;
        Ok(Effect::Forall(vars, Box::new(body), span))
    }

    /// `(when CONDITION EFFECT)`, after its head.
    fn when_effect(&self, items: &mut Items, span: Span) -> PResult<Effect> {
        let c = self.one(items, "a condition after `when`")?;
        let c = self.condition(c)?;
        let body = self.one(items, "an effect after the condition of `when`")?;
        let body = self.effect(body, Some("when"))?;
        self.end(items, "the effect of `when`")?;
        Ok(Effect::When(c, Box::new(body), span))
    }

    /// `(increase (total-cost) COST)` whose head `h` has been read;
    /// `inside` names the enclosing `forall` or `when`, if any.
    fn cost_effect(
        &self,
        items: &mut Items,
        h: &SExpr,
        inside: Option<&str>,
        span: Span,
    ) -> PResult<Effect> {
        // A cost that depends on a condition or on quantified
        // objects is not an action cost in the sense of
        // `:action-costs`, and the grounder has no place for it.
        if let Some(k) = inside {
            return Err(self.err(
                DiagnosticKind::Unsupported,
                h.span(),
                format!("unsupported feature `increase` inside `{k}`"),
            ));
        }
        let target = self.one(items, "`(total-cost)` after `increase`")?;
        match target {
            SExpr::List(ts, _) if ts.len() == 1 && keyword(&ts[0]).as_deref() == Some("total-cost") => {}
            SExpr::List(ts, _) if ts.first().and_then(keyword).is_some_and(|k| k != "total-cost") => {
                return Err(self.err(
                    DiagnosticKind::Unsupported,
                    target.span(),
                    format!(
                        "unsupported feature `increase` of {}: only `(increase (total-cost) ...)` is supported",
                        target.describe()
                    ),
                ))
            }
            _ => {
                return Err(self.syntax(
                    target.span(),
                    format!("expected `(total-cost)`, found {}", target.describe()),
                ))
            }
        }
        let v = self.one(items, "a cost after `(total-cost)`")?;
        let v = self.numeric(v)?;
        self.end(items, "the cost")?;
        Ok(Effect::IncreaseTotalCost(v, span))
    }

    /// A cost: a non-negative integer or a function term `(f t1 ...)`.
    fn numeric(&self, e: &SExpr) -> PResult<NumericExpr> {
        match e {
            SExpr::Atom(t, span) => parse_number(t)
                .map(|n| NumericExpr::Number(n, *span))
                .map_err(|(kind, msg)| {
                    if kind == DiagnosticKind::Syntax {
                        self.syntax(
                            *span,
                            format!(
                                "expected a cost (a number or a function term such as `(move-cost ?x)`), found {}",
                                e.describe()
                            ),
                        )
                    } else {
                        self.err(kind, *span, msg)
                    }
                }),
            SExpr::List(items, span) => {
                let mut its = Items::of(items, *span);
                match its.peek() {
                    Some(h @ SExpr::Atom(t, _)) if ["+", "-", "*", "/"].contains(t) => {
                        Err(self.err(
                            DiagnosticKind::Unsupported,
                            h.span(),
                            format!("unsupported feature `{t}`: arithmetic in action costs"),
                        ))
                    }
                    _ => Ok(NumericExpr::Function(self.function_term(&mut its, *span, true)?)),
                }
            }
        }
    }

    /// `(f t1 ...)`; with `variables` false the arguments must be names.
    fn function_term(
        &self,
        items: &mut Items,
        span: Span,
        variables: bool,
    ) -> PResult<FunctionTerm> {
        let function = self.name(items.next(), "a function name", items)?;
        let mut args = Vec::new();
        while let Some(a) = items.next() {
            args.push(if variables {
                self.term(Some(a), items)?
            } else {
                Term::Constant(self.name(Some(a), "an object name", items)?)
            });
        }
        Ok(FunctionTerm {
            function,
            args,
            span,
        })
    }

    // --------------------------------------------------------------- problem

    /// The problem, and the negative literals of its `:init` (see
    /// [`Parser::init`]).
    fn problem(&self) -> PResult<(Problem, Vec<Atom>)> {
        let exprs = read(self.text, self.file)?;
        let (mut items, name, span) = self.define(&exprs, "problem")?;
        let domain_name = self.problem_domain(&mut items)?;
        let sections = self.problem_sections(&mut items)?;
        let missing = |what: &str| {
            self.syntax(
                items.close,
                format!("expected a `({what} ...)` section before the end of the problem"),
            )
        };
        let init = sections.init.ok_or_else(|| missing(":init"))?;
        let goal = sections.goal.ok_or_else(|| missing(":goal"))?;
        Ok((
            Problem {
                name,
                domain_name,
                requirements: sections.requirements,
                objects: sections.objects,
                init,
                goal,
                metric: sections.metric,
                span,
            },
            sections.negatives,
        ))
    }

    /// `(:domain NAME)`, the first item after the problem's name.
    fn problem_domain(&self, items: &mut Items) -> PResult<Name> {
        let mut d = self.list(items.next(), "`(:domain NAME)`", items)?;
        match d.next() {
            Some(k) if keyword(k).as_deref() == Some(":domain") => {}
            _ => {
                let e = items.items.get(items.pos - 1);
                return Err(self.expected("`(:domain NAME)`", e, items));
            }
        }
        let domain_name = self.name(d.next(), "a domain name", &d)?;
        self.end(&mut d, "the domain name")?;
        Ok(domain_name)
    }

    /// The problem's sections after `(:domain NAME)`, each at most once.
    fn problem_sections(&self, items: &mut Items) -> PResult<ProblemSections> {
        let mut out = ProblemSections::default();
        let mut seen: Vec<String> = Vec::new();
        while let Some(e) = items.next() {
            let (key, mut its, sspan) = self.section(e)?;
            let key_span = e_head_span(e);
            if seen.contains(&key) {
                return Err(self.err(
                    DiagnosticKind::Duplicate,
                    key_span,
                    format!("duplicate `{key}` section"),
                ));
            }
            match key.as_str() {
                // Requirements in a problem are not in PDDL's grammar, but
                // many files have them (and Fast Downward accepts them).
                ":requirements" => out.requirements = self.requirements(&mut its)?,
                ":objects" => out.objects = self.typed_list(&mut its, Entry::Name)?,
                ":init" => out.init = Some(self.init(&mut its, &mut out.negatives)?),
                ":goal" => {
                    let g = self.one(&mut its, "a goal condition")?;
                    out.goal = Some(self.condition(g)?);
                    self.end(&mut its, "the goal")?;
                }
                ":metric" => out.metric = Some(self.metric(&mut its, sspan)?),
                ":constraints" | ":length" => return Err(self.unsupported(key_span, &key)),
                ":domain" => {
                    return Err(self.err(
                        DiagnosticKind::Duplicate,
                        key_span,
                        "duplicate `:domain` section",
                    ))
                }
                _ => {
                    return Err(self.syntax(
                        key_span,
                        format!("unknown problem section `{}`", shorten(&key)),
                    ))
                }
            }
            seen.push(key);
        }
        Ok(out)
    }

    /// The facts of `:init`. Negative literals `(not (p a))` say nothing
    /// under the closed-world assumption; IPC files (movie) write them
    /// anyway and Fast Downward accepts them, so they are collected apart
    /// for the semantic check and left out of the AST.
    fn init(&self, items: &mut Items, negatives: &mut Vec<Atom>) -> PResult<Vec<InitEntry>> {
        let mut out = Vec::new();
        while let Some(e) = items.next() {
            let SExpr::List(list, span) = e else {
                return Err(self.expected("a fact such as `(on a b)`", Some(e), items));
            };
            let span = *span;
            let mut its = Items::of(list, span);
            let Some(h) = its.next() else {
                return Err(self.expected("a fact such as `(on a b)`", Some(e), items));
            };
            let key = keyword(h).unwrap_or_default();
            match key.as_str() {
                "=" => {
                    let term = match its.next() {
                        Some(SExpr::List(fl, fspan)) => {
                            self.function_term(&mut Items::of(fl, *fspan), *fspan, false)?
                        }
                        other => {
                            return Err(self.expected(
                                "a function term such as `(total-cost)`",
                                other,
                                &its,
                            ))
                        }
                    };
                    let v = self.one(&mut its, "a number after the function term")?;
                    let value = match v {
                        SExpr::Atom(t, vspan) => parse_number(t).map_err(|(kind, msg)| {
                            if kind == DiagnosticKind::Syntax {
                                self.syntax(
                                    *vspan,
                                    format!("expected a number, found {}", v.describe()),
                                )
                            } else {
                                self.err(kind, *vspan, msg)
                            }
                        })?,
                        SExpr::List(..) => {
                            return Err(self.syntax(
                                v.span(),
                                format!("expected a number, found {}", v.describe()),
                            ))
                        }
                    };
                    self.end(&mut its, "the value")?;
                    out.push(InitEntry::FunctionValue { term, value, span });
                }
                "not" => {
                    let a = self.one(&mut its, "a fact after `not`")?;
                    let SExpr::List(al, aspan) = a else {
                        return Err(self.expected("a fact such as `(on a b)`", Some(a), &its));
                    };
                    let mut ai = Items::of(al, *aspan);
                    let Some(ah) = ai.next() else {
                        return Err(self.expected("a fact such as `(on a b)`", Some(a), &its));
                    };
                    negatives.push(self.ground_atom(&mut ai, ah, *aspan)?);
                    self.end(&mut its, "the fact of `not`")?;
                }
                "at" if its.peek().and_then(SExpr::atom).is_some_and(looks_numeric) => {
                    return Err(self.unsupported(h.span(), "timed initial literals"));
                }
                "and" | "or" | "forall" | "exists" | "when" | "imply" => {
                    return Err(self.syntax(h.span(), format!("unexpected `{key}` in `:init`")));
                }
                _ => out.push(InitEntry::Atom(self.ground_atom(&mut its, h, span)?)),
            }
        }
        Ok(out)
    }

    fn ground_atom(&self, items: &mut Items, h: &SExpr, span: Span) -> PResult<Atom> {
        let predicate = self.name(Some(h), "a predicate name", items)?;
        let mut args = Vec::new();
        while let Some(a) = items.next() {
            args.push(Term::Constant(self.name(
                Some(a),
                "an object name",
                items,
            )?));
        }
        Ok(Atom {
            predicate,
            args,
            span,
        })
    }

    /// `(:metric minimize (total-cost))`, the only metric of the fragment.
    fn metric(&self, items: &mut Items, span: Span) -> PResult<Metric> {
        match items.next() {
            Some(k) if keyword(k).as_deref() == Some("minimize") => {}
            Some(k) if keyword(k).as_deref() == Some("maximize") => {
                return Err(self.err(
                    DiagnosticKind::Unsupported,
                    k.span(),
                    "unsupported metric `maximize`: only `minimize (total-cost)` is supported",
                ))
            }
            other => return Err(self.expected("`minimize`", other, items)),
        }
        match items.next() {
            Some(SExpr::List(es, _))
                if es.len() == 1 && keyword(&es[0]).as_deref() == Some("total-cost") => {}
            Some(e) => {
                return Err(self.err(
                    DiagnosticKind::Unsupported,
                    e.span(),
                    format!(
                        "unsupported metric {}: only `minimize (total-cost)` is supported",
                        e.describe()
                    ),
                ))
            }
            None => return Err(self.expected("`(total-cost)`", None, items)),
        }
        self.end(items, "the metric")?;
        Ok(Metric { span })
    }
}

/// The sections of a problem file as they are read; `:init` and `:goal`
/// are required, the caller says so when they are missing.
#[derive(Default)]
struct ProblemSections {
    requirements: Vec<Requirement>,
    objects: Vec<TypedName>,
    init: Option<Vec<InitEntry>>,
    negatives: Vec<Atom>,
    goal: Option<Condition>,
    metric: Option<Metric>,
}

/// The span of a section's keyword (its first item), or of the section.
fn e_head_span(e: &SExpr) -> Span {
    match e {
        SExpr::List(items, span) => items.first().map_or(*span, |h| h.span()),
        SExpr::Atom(_, span) => *span,
    }
}

/// Parses a domain's syntax (no semantic checks).
pub(crate) fn domain(text: &str, file: &str) -> PResult<Domain> {
    Parser { text, file }.domain()
}

/// Parses a problem's syntax, returning it and the negative literals of its
/// `:init`, which the AST does not keep.
pub(crate) fn problem(text: &str, file: &str) -> PResult<(Problem, Vec<Atom>)> {
    Parser { text, file }.problem()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dom(src: &str) -> Domain {
        domain(src, "d.pddl").unwrap()
    }

    fn derr(src: &str) -> String {
        domain(src, "d.pddl").unwrap_err().headline()
    }

    #[test]
    fn parses_a_typed_strips_domain() {
        let d = dom(
            "(define (domain B) (:requirements :strips :TYPING) (:types block)
            (:predicates (on ?x ?y - block) (clear ?x))
            (:action Stack :parameters (?x - block ?y) :precondition (and (clear ?y))
             :effect (and (not (clear ?y)) (on ?x ?y))))",
        );
        assert_eq!(d.name.text, "b");
        assert_eq!(
            d.requirements.iter().map(|r| r.kind).collect::<Vec<_>>(),
            vec![RequirementKind::Strips, RequirementKind::Typing]
        );
        assert_eq!(d.types, vec![TypedName::new("block", "object")]);
        assert_eq!(
            d.predicates[0].params,
            vec![TypedName::new("x", "block"), TypedName::new("y", "block")]
        );
        assert_eq!(d.predicates[1].params, vec![TypedName::new("x", "object")]);
        let a = &d.actions[0];
        assert_eq!(a.name.text, "stack");
        assert_eq!(
            a.parameters,
            vec![TypedName::new("x", "block"), TypedName::new("y", "object")]
        );
        let on = Atom {
            predicate: Name::new("on"),
            args: vec![
                Term::Variable(Name::new("x")),
                Term::Variable(Name::new("y")),
            ],
            span: Span::default(),
        };
        let clear_y = Atom {
            predicate: Name::new("clear"),
            args: vec![Term::Variable(Name::new("y"))],
            span: Span::default(),
        };
        assert_eq!(
            a.precondition,
            Some(Condition::And(
                vec![Condition::Atom(clear_y.clone())],
                Span::default()
            ))
        );
        assert_eq!(
            a.effect,
            Some(Effect::And(
                vec![Effect::Delete(clear_y, Span::default()), Effect::Add(on)],
                Span::default()
            ))
        );
    }

    #[test]
    fn spans_point_into_the_source() {
        let src = "(define (domain b) (:predicates (p ?x)))";
        let d = dom(src);
        let p = &d.predicates[0];
        assert_eq!(&src[p.name.span.start..p.name.span.end], "p");
        let x = &p.params[0].name;
        assert_eq!(&src[x.span.start..x.span.end], "?x");
    }

    #[test]
    fn either_types_and_costs() {
        let d = dom("(define (domain c) (:types a b)
            (:functions (total-cost) - number (f ?x - (either a b)) - number)
            (:action go :parameters (?x - (either a b))
             :effect (and (increase (total-cost) (f ?x)) (increase (total-cost) 3))))");
        assert_eq!(
            d.functions[1].params[0].ty,
            Type::Either(vec![Name::new("a"), Name::new("b")])
        );
        let Some(Effect::And(es, _)) = &d.actions[0].effect else {
            panic!("expected a conjunction");
        };
        assert!(matches!(
            es[1],
            Effect::IncreaseTotalCost(NumericExpr::Number(3, _), _)
        ));
    }

    #[test]
    fn missing_parameters_keyword() {
        assert_eq!(
            derr("(define (domain d) (:action a :effect (p)))"),
            "d.pddl:1:31: expected `:parameters`, found `:effect`"
        );
    }

    #[test]
    fn parameter_must_be_a_variable() {
        assert_eq!(
            derr("(define (domain d) (:action a :parameters (?a b)))"),
            "d.pddl:1:47: expected a variable such as ?x, found `b`"
        );
    }

    #[test]
    fn unsupported_constructs_are_refused() {
        assert_eq!(
            derr("(define (domain d) (:requirements :durative-actions))"),
            "d.pddl:1:35: unsupported requirement `:durative-actions`"
        );
        assert_eq!(
            derr("(define (domain d) (:derived (p) (q)))"),
            "d.pddl:1:21: unsupported feature `:derived`"
        );
        assert_eq!(
            derr("(define (domain d) (:action a :parameters () :effect (decrease (f) 1)))"),
            "d.pddl:1:55: unsupported feature `decrease`"
        );
    }

    #[test]
    fn costs_must_be_non_negative_integers() {
        let e = domain(
            "(define (domain d) (:action a :parameters () :effect (increase (total-cost) -2)))",
            "d",
        )
        .unwrap_err();
        assert_eq!(e.kind, DiagnosticKind::Invalid);
        assert_eq!(e.message, "expected a non-negative cost, found `-2`");
        assert_eq!(parse_number("4.0"), Ok(4));
        assert_eq!(parse_number("-0"), Ok(0));
        assert!(parse_number("2.5").is_err());
        assert!(parse_number("99999999999999999999").is_err());
    }

    #[test]
    fn problem_with_costs_and_negative_init() {
        let (p, neg) = problem(
            "(define (problem p) (:domain D) (:objects a b - block c)
              (:init (on a b) (not (on b a)) (= (cost a) 4) (= (total-cost) 0))
              (:goal (on b a)) (:metric minimize (total-cost)))",
            "p.pddl",
        )
        .unwrap();
        assert_eq!(p.domain_name.text, "d");
        assert_eq!(
            p.objects,
            vec![
                TypedName::new("a", "block"),
                TypedName::new("b", "block"),
                TypedName::new("c", "object")
            ]
        );
        assert_eq!(p.init.len(), 3);
        assert_eq!(neg, vec![Atom::ground("on", &["b", "a"])]);
        assert!(matches!(
            &p.init[1],
            InitEntry::FunctionValue { value: 4, .. }
        ));
        assert!(p.metric.is_some());
    }

    #[test]
    fn problem_errors() {
        let perr = |s: &str| problem(s, "p").unwrap_err().headline();
        assert_eq!(
            perr("(define (problem p) (:domain d) (:init (at ?x)) (:goal (and)))"),
            "p:1:44: expected an object name, found `?x`"
        );
        assert_eq!(
            perr("(define (problem p) (:domain d) (:init) (:goal (and)) (:metric maximize (total-cost)))"),
            "p:1:64: unsupported metric `maximize`: only `minimize (total-cost)` is supported"
        );
        assert_eq!(
            perr("(define (problem p) (:domain d) (:init))"),
            "p:1:40: expected a `(:goal ...)` section before the end of the problem"
        );
        assert_eq!(
            perr("(define (domain p))"),
            "p:1:9: expected `(problem NAME)`, found `(domain ...)`"
        );
    }
}
