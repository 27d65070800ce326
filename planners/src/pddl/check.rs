//! Semantic checks: is every name declared, used with the right arity and
//! type, and declared only once?
//!
//! This module owns the rules that the grammar cannot express. It works on
//! the AST alone (plus the source text, to render diagnostics), so trees
//! built in code can be checked too. The checks, in the order they run:
//!
//! - domain: types (duplicates, cycles, undefined parents are declared
//!   implicitly, see below), constants, predicates, functions, actions
//!   (duplicate names and parameters, undefined types, predicates,
//!   functions, constants and free variables, arities, constant arguments of
//!   the wrong type);
//! - problem against its domain: the domain name, objects (duplicates,
//!   types), every `:init` fact and function value, the goal, the metric.
//!
//! Invariants: every check reports the first violation in source order as a
//! [`Diagnostic`] pointing at the offending token; lookups are hash maps, so
//! checking a problem is linear in its size.
//!
//! Leniencies, each because real PDDL (the IPC set, which Fast Downward
//! accepts) relies on it:
//! - requirements are not enforced: files use `:typing` or `:equality`
//!   under `:adl` alone (elevator-adl-full, assembly-adl) or declare no
//!   requirements at all (gripper, mystery);
//! - a parent type that is never declared itself (`a - vehicle` without
//!   `vehicle`) is declared implicitly as a subtype of `object`; the parser
//!   appends it to [`Domain::types`] so that the tree is complete;
//! - an object that repeats a domain constant with the same type is
//!   accepted;
//! - negative literals in `:init` are checked like facts, then dropped (the
//!   closed-world assumption makes them redundant).
//!
//! Variables are not type-checked against predicate parameters: passing a
//! variable of a supertype is legal PDDL (the atom is simply false for
//! objects outside the parameter's type). Constants and objects, whose types
//! are known, are.

use rustc_hash::{FxHashMap, FxHashSet};

use super::ast::{
    Atom, Condition, Domain, Effect, FunctionDecl, FunctionTerm, InitEntry, Name, NumericExpr,
    PredicateDecl, Problem, Span, Term, Type, TypedName,
};
use super::diagnostic::{Diagnostic, DiagnosticKind};
use super::parser::PResult;

/// The function every action-cost domain declares.
const TOTAL_COST: &str = "total-cost";

fn type_text(t: &Type) -> String {
    match t {
        Type::Named(n) => n.text.clone(),
        Type::Either(ns) => {
            let names: Vec<&str> = ns.iter().map(|n| n.as_str()).collect();
            format!("(either {})", names.join(" "))
        }
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// The type hierarchy as intervals of a depth-first walk from `object`:
/// `a` is a subtype of `b` exactly when `a`'s entry time lies within `b`'s
/// interval, which answers every subtype question in constant time however
/// deep the hierarchy is.
struct Types<'d> {
    interval: FxHashMap<&'d str, (u32, u32)>,
}

impl<'d> Types<'d> {
    fn is_declared(&self, name: &str) -> bool {
        name == "object" || self.interval.contains_key(name)
    }

    /// Whether `a` is `b` or one of its descendants.
    fn is_subtype(&self, a: &str, b: &str) -> bool {
        if a == b || b == "object" {
            return true;
        }
        match (self.interval.get(a), self.interval.get(b)) {
            (Some(&(a_in, _)), Some(&(b_in, b_out))) => b_in <= a_in && a_in < b_out,
            _ => false,
        }
    }

    /// Whether an object of type `obj` may fill a parameter of type `param`:
    /// some type it admits is a subtype of some type the parameter admits.
    fn compatible(&self, obj: &Type, param: &Type) -> bool {
        obj.names().iter().any(|o| {
            param
                .names()
                .iter()
                .any(|p| self.is_subtype(o.as_str(), p.as_str()))
        })
    }
}

/// Appends every parent type that is used but never declared, as a subtype
/// of `object` (see the module documentation).
pub(crate) fn add_implicit_types(d: &mut Domain) {
    let mut declared: FxHashSet<String> = d.types.iter().map(|t| t.name.text.clone()).collect();
    let mut implicit = Vec::new();
    for t in &d.types {
        for p in t.ty.names() {
            if p.text != "object" && declared.insert(p.text.clone()) {
                implicit.push(TypedName {
                    name: p.clone(),
                    ty: Type::object(),
                });
            }
        }
    }
    d.types.extend(implicit);
}

/// The variables in scope, counted per name (a quantifier may shadow a
/// parameter), so that a lookup costs the same however many variables an
/// action binds.
#[derive(Default)]
struct Scope<'c> {
    open: FxHashMap<&'c str, u32>,
}

impl<'c> Scope<'c> {
    fn contains(&self, v: &str) -> bool {
        self.open.get(v).is_some_and(|&n| n > 0)
    }

    fn open(&mut self, vars: &'c [TypedName]) {
        for v in vars {
            *self.open.entry(v.name.as_str()).or_default() += 1;
        }
    }

    fn close(&mut self, vars: &[TypedName]) {
        for v in vars {
            if let Some(n) = self.open.get_mut(v.name.as_str()) {
                *n = n.saturating_sub(1);
            }
        }
    }
}

struct Checker<'t, 'd> {
    text: &'t str,
    file: &'t str,
    types: Types<'d>,
    predicates: FxHashMap<&'d str, &'d PredicateDecl>,
    functions: FxHashMap<&'d str, &'d FunctionDecl>,
    /// Constants (domain) or constants and objects (problem), with types.
    objects: FxHashMap<&'d str, &'d Type>,
    /// "constant" in a domain, "object" in a problem, for messages.
    object_word: &'static str,
}

impl<'t, 'd> Checker<'t, 'd> {
    fn err(&self, kind: DiagnosticKind, span: Span, message: impl Into<String>) -> Box<Diagnostic> {
        Box::new(Diagnostic::new(kind, self.file, self.text, span, message))
    }

    fn ty(&self, t: &Type) -> PResult<()> {
        for n in t.names() {
            if !self.types.is_declared(n.as_str()) {
                return Err(self.err(
                    DiagnosticKind::Undefined,
                    n.span,
                    format!("undefined type `{n}`"),
                ));
            }
        }
        Ok(())
    }

    /// Types of a typed list are declared and its names are distinct;
    /// `prefix` is `?` for variables, `what` names the entries.
    fn typed_list(&self, list: &[TypedName], prefix: &str, what: &str) -> PResult<()> {
        let mut seen = FxHashSet::default();
        for t in list {
            self.ty(&t.ty)?;
            if !seen.insert(t.name.as_str()) {
                return Err(self.err(
                    DiagnosticKind::Duplicate,
                    t.name.span,
                    format!("duplicate {what} `{prefix}{}`", t.name),
                ));
            }
        }
        Ok(())
    }

    fn term_type(&self, t: &Term, scope: &Scope) -> PResult<Option<&'d Type>> {
        match t {
            Term::Variable(v) => {
                if scope.contains(v.as_str()) {
                    Ok(None)
                } else {
                    Err(self.err(
                        DiagnosticKind::Undefined,
                        v.span,
                        format!("undefined variable `?{v}`"),
                    ))
                }
            }
            Term::Constant(c) => match self.objects.get(c.as_str()) {
                Some(ty) => Ok(Some(*ty)),
                None => Err(self.err(
                    DiagnosticKind::Undefined,
                    c.span,
                    format!("undefined {} `{c}`", self.object_word),
                )),
            },
        }
    }

    /// Arguments against parameters: arity, bound variables, declared
    /// constants of matching types. `kind` is "predicate" or "function".
    fn args(
        &self,
        kind: &str,
        name: &Name,
        params: &[TypedName],
        args: &[Term],
        span: Span,
        scope: &Scope,
    ) -> PResult<()> {
        if args.len() != params.len() {
            return Err(self.err(
                DiagnosticKind::Arity,
                span,
                format!(
                    "{kind} `{name}` takes {} argument{}, found {}",
                    params.len(),
                    plural(params.len()),
                    args.len()
                ),
            ));
        }
        for (i, (a, p)) in args.iter().zip(params).enumerate() {
            if let Some(ty) = self.term_type(a, scope)? {
                if !self.types.compatible(ty, &p.ty) {
                    return Err(self.err(
                        DiagnosticKind::TypeMismatch,
                        a.span(),
                        format!(
                            "`{}` is of type `{}`, but argument {} of `{name}` must be of type `{}`",
                            a.name(),
                            type_text(ty),
                            i + 1,
                            type_text(&p.ty)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    fn atom(&self, a: &Atom, scope: &Scope) -> PResult<()> {
        let Some(decl) = self.predicates.get(a.predicate.as_str()) else {
            return Err(self.err(
                DiagnosticKind::Undefined,
                a.predicate.span,
                format!("undefined predicate `{}`", a.predicate),
            ));
        };
        self.args(
            "predicate",
            &a.predicate,
            &decl.params,
            &a.args,
            a.span,
            scope,
        )
    }

    fn function_term(&self, f: &FunctionTerm, scope: &Scope) -> PResult<()> {
        let Some(decl) = self.functions.get(f.function.as_str()) else {
            return Err(self.err(
                DiagnosticKind::Undefined,
                f.function.span,
                format!("undefined function `{}`", f.function),
            ));
        };
        self.args(
            "function",
            &f.function,
            &decl.params,
            &f.args,
            f.span,
            scope,
        )
    }

    fn condition<'c>(&self, c: &'c Condition, scope: &mut Scope<'c>) -> PResult<()> {
        match c {
            Condition::Atom(a) => self.atom(a, scope),
            Condition::Equals(a, b, _) => {
                self.term_type(a, scope)?;
                self.term_type(b, scope)?;
                Ok(())
            }
            Condition::Not(c, _) => self.condition(c, scope),
            Condition::And(cs, _) | Condition::Or(cs, _) => {
                cs.iter().try_for_each(|c| self.condition(c, scope))
            }
            Condition::Imply(a, b, _) => {
                self.condition(a, scope)?;
                self.condition(b, scope)
            }
            Condition::Exists(vars, body, _) | Condition::Forall(vars, body, _) => {
                self.typed_list(vars, "?", "variable")?;
                scope.open(vars);
                let r = self.condition(body, scope);
                scope.close(vars);
                r
            }
        }
    }

    fn effect<'c>(&self, e: &'c Effect, scope: &mut Scope<'c>) -> PResult<()> {
        match e {
            Effect::And(es, _) => es.iter().try_for_each(|e| self.effect(e, scope)),
            Effect::Add(a) | Effect::Delete(a, _) => self.atom(a, scope),
            Effect::Forall(vars, body, _) => {
                self.typed_list(vars, "?", "variable")?;
                scope.open(vars);
                let r = self.effect(body, scope);
                scope.close(vars);
                r
            }
            Effect::When(c, body, _) => {
                self.condition(c, scope)?;
                self.effect(body, scope)
            }
            Effect::IncreaseTotalCost(v, span) => {
                if !self.functions.contains_key(TOTAL_COST) {
                    return Err(self.err(
                        DiagnosticKind::Undefined,
                        *span,
                        format!("undefined function `{TOTAL_COST}`"),
                    ));
                }
                match v {
                    NumericExpr::Number(n, s) if *n < 0 => Err(self.err(
                        DiagnosticKind::Invalid,
                        *s,
                        format!("expected a non-negative cost, found `{n}`"),
                    )),
                    NumericExpr::Number(..) => Ok(()),
                    NumericExpr::Function(f) if f.function.text == TOTAL_COST => Err(self.err(
                        DiagnosticKind::Invalid,
                        f.span,
                        format!("`{TOTAL_COST}` cannot be the cost of an action"),
                    )),
                    NumericExpr::Function(f) => self.function_term(f, scope),
                }
            }
        }
    }
}

fn duplicate_names<'a>(
    c: &Checker,
    names: impl Iterator<Item = &'a Name>,
    what: &str,
) -> PResult<()> {
    let mut seen = FxHashSet::default();
    for n in names {
        if !seen.insert(n.as_str()) {
            return Err(c.err(
                DiagnosticKind::Duplicate,
                n.span,
                format!("duplicate {what} `{n}`"),
            ));
        }
    }
    Ok(())
}

/// Builds the type table, refusing duplicates, a parent of `object`,
/// undeclared parents and cycles. Implicit parents must have been added
/// already (see [`add_implicit_types`]).
fn type_table<'d>(d: &'d Domain, text: &str, file: &str) -> PResult<Types<'d>> {
    let err = |kind, span, msg: String| Box::new(Diagnostic::new(kind, file, text, span, msg));
    let (parent, children) = type_links(d, &err)?;
    for t in &d.types {
        // Every parent is a single name here (checked by `type_links`).
        if let Type::Named(p) = &t.ty {
            if p.text != "object" && !parent.contains_key(p.as_str()) {
                return Err(err(
                    DiagnosticKind::Undefined,
                    p.span,
                    format!("undefined type `{p}`"),
                ));
            }
        }
    }
    let interval = preorder_intervals(&children);
    if let Some(first) = d
        .types
        .iter()
        .find(|t| t.name.text != "object" && !interval.contains_key(t.name.as_str()))
    {
        return Err(cycle_through(d, first, &parent, &err));
    }
    Ok(Types { interval })
}

/// The parts of a problem's check that need the domain's tables.
impl<'d> Checker<'_, 'd> {
    /// The problem's objects: well typed, and no clash with a constant of
    /// another type. Adds them to the object table.
    fn problem_objects(&mut self, objects: &'d [TypedName]) -> PResult<()> {
        self.typed_list(objects, "", "object")?;
        for o in objects {
            match self.objects.get(o.name.as_str()) {
                Some(ty) if **ty == o.ty => {}
                // Only constants are in the table yet: duplicate objects were
                // refused by `typed_list` above.
                Some(ty) => {
                    return Err(self.err(
                        DiagnosticKind::Duplicate,
                        o.name.span,
                        format!(
                            "object `{}` is also a constant of the domain, of type `{}`",
                            o.name,
                            type_text(ty)
                        ),
                    ))
                }
                None => {
                    self.objects.insert(o.name.as_str(), &o.ty);
                }
            }
        }
        Ok(())
    }

    /// The facts and function values of `:init`: well formed, costs
    /// non-negative, no function given two values.
    fn init_values(&self, init: &[InitEntry]) -> PResult<()> {
        let mut values: FxHashSet<&FunctionTerm> = FxHashSet::default();
        for e in init {
            match e {
                InitEntry::Atom(a) => self.atom(a, &Scope::default())?,
                InitEntry::FunctionValue { term, value, span } => {
                    self.function_term(term, &Scope::default())?;
                    if *value < 0 {
                        return Err(self.err(
                            DiagnosticKind::Invalid,
                            *span,
                            format!("expected a non-negative cost, found `{value}`"),
                        ));
                    }
                    // `FunctionTerm` equality ignores spans, so this finds the
                    // same term written twice.
                    if !values.insert(term) {
                        let args: Vec<&str> = term.args.iter().map(|a| a.name().as_str()).collect();
                        let shown = if args.is_empty() {
                            format!("({})", term.function)
                        } else {
                            format!("({} {})", term.function, args.join(" "))
                        };
                        return Err(self.err(
                            DiagnosticKind::Duplicate,
                            term.span,
                            format!("duplicate value for `{shown}`"),
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// The negative literals of `:init`: well formed, and none also true.
    fn negative_init(&self, init: &[InitEntry], negatives: &[Atom]) -> PResult<()> {
        if !negatives.is_empty() {
            let positive: FxHashSet<&Atom> = init
                .iter()
                .filter_map(|e| match e {
                    InitEntry::Atom(a) => Some(a),
                    InitEntry::FunctionValue { .. } => None,
                })
                .collect();
            for a in negatives {
                self.atom(a, &Scope::default())?;
                if positive.contains(a) {
                    return Err(self.err(
                        DiagnosticKind::Invalid,
                        a.span,
                        format!(
                            "`({}{})` is both true and false in `:init`",
                            a.predicate,
                            a.args
                                .iter()
                                .map(|t| format!(" {}", t.name()))
                                .collect::<String>()
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// Each declared type's parent, and each type's children in declaration order.
type TypeLinks<'d> = (
    FxHashMap<&'d str, &'d str>,
    FxHashMap<&'d str, Vec<&'d str>>,
);

/// A located diagnostic of one file, as `type_table` builds them.
type MakeDiagnostic<'e> = dyn Fn(DiagnosticKind, Span, String) -> Box<Diagnostic> + 'e;

/// Each declared type's parent and each type's children, in declaration
/// order. Refuses a parent for `object`, `either` parents and a type
/// declared twice.
fn type_links<'d>(d: &'d Domain, err: &MakeDiagnostic) -> PResult<TypeLinks<'d>> {
    let mut parent: FxHashMap<&str, &str> = FxHashMap::default();
    let mut children: FxHashMap<&str, Vec<&str>> = FxHashMap::default();
    for t in &d.types {
        // The implicit root may be declared explicitly, as `object` or
        // `object - object`, but it can have no other parent.
        if t.name.text == "object" {
            if t.ty != Type::object() {
                return Err(err(
                    DiagnosticKind::Invalid,
                    t.name.span,
                    "type `object` cannot have a parent type".to_string(),
                ));
            }
            continue;
        }
        let Type::Named(p) = &t.ty else {
            return Err(err(
                DiagnosticKind::Unsupported,
                t.name.span,
                "unsupported feature `either` as a parent type".to_string(),
            ));
        };
        if parent.insert(t.name.as_str(), p.as_str()).is_some() {
            return Err(err(
                DiagnosticKind::Duplicate,
                t.name.span,
                format!("duplicate type `{}`", t.name),
            ));
        }
        children
            .entry(p.as_str())
            .or_default()
            .push(t.name.as_str());
    }
    Ok((parent, children))
}

/// The pre-order interval of every type reached from `object`: `a` is a
/// subtype of `b` when `a`'s interval lies inside `b`'s.
fn preorder_intervals<'d>(
    children: &FxHashMap<&'d str, Vec<&'d str>>,
) -> FxHashMap<&'d str, (u32, u32)> {
    // Depth-first walk from `object` with an explicit stack of (type, index
    // of the next child to visit). Every type has one parent, so what the
    // walk reaches is a tree, and what it does not reach hangs off a cycle.
    let mut interval: FxHashMap<&str, (u32, u32)> = FxHashMap::default();
    let mut clock = 0u32;
    let mut stack: Vec<(&str, usize)> = vec![("object", 0)];
    let mut entered: Vec<u32> = vec![0];
    while let Some((node, next)) = stack.last_mut() {
        let kids = children.get(*node).map_or(&[][..], |v| v.as_slice());
        if let Some(&child) = kids.get(*next) {
            *next += 1;
            clock += 1;
            stack.push((child, 0));
            entered.push(clock);
        } else {
            let name = *node;
            stack.pop();
            let start = entered.pop().unwrap_or(0);
            if name != "object" {
                interval.insert(name, (start, clock + 1));
            }
        }
    }
    interval
}

/// The error for a type hierarchy with a cycle; `first` is the first type
/// that the walk from `object` did not reach.
fn cycle_through(
    d: &Domain,
    first: &TypedName,
    parent: &FxHashMap<&str, &str>,
    err: &MakeDiagnostic,
) -> Box<Diagnostic> {
    // Walk up from the first unreached type until a type repeats: that
    // type lies on the cycle.
    let mut seen = FxHashSet::default();
    let mut cur = first.name.as_str();
    while seen.insert(cur) {
        cur = parent.get(cur).copied().unwrap_or(cur);
    }
    let at = d
        .types
        .iter()
        .find(|t| t.name.text == cur)
        .map_or(first.name.span, |t| t.name.span);
    err(
        DiagnosticKind::Invalid,
        at,
        format!("cyclic type hierarchy: `{cur}` is its own ancestor"),
    )
}

/// All domain-internal checks. Adds implicitly declared parent types first.
pub(crate) fn domain(d: &mut Domain, text: &str, file: &str) -> PResult<()> {
    add_implicit_types(d);
    let d: &Domain = d;
    let types = type_table(d, text, file)?;
    let mut c = Checker {
        text,
        file,
        types,
        predicates: FxHashMap::default(),
        functions: FxHashMap::default(),
        objects: FxHashMap::default(),
        object_word: "constant",
    };
    for t in &d.types {
        c.ty(&t.ty)?;
    }
    c.typed_list(&d.constants, "", "constant")?;
    c.objects = d
        .constants
        .iter()
        .map(|t| (t.name.as_str(), &t.ty))
        .collect();
    duplicate_names(&c, d.predicates.iter().map(|p| &p.name), "predicate")?;
    for p in &d.predicates {
        c.typed_list(&p.params, "?", "parameter")?;
    }
    c.predicates = d.predicates.iter().map(|p| (p.name.as_str(), p)).collect();
    duplicate_names(&c, d.functions.iter().map(|f| &f.name), "function")?;
    for f in &d.functions {
        c.typed_list(&f.params, "?", "parameter")?;
        if f.name.text == TOTAL_COST && !f.params.is_empty() {
            return Err(c.err(
                DiagnosticKind::Arity,
                f.params[0].name.span,
                format!(
                    "function `{TOTAL_COST}` takes no arguments, found {}",
                    f.params.len()
                ),
            ));
        }
    }
    c.functions = d.functions.iter().map(|f| (f.name.as_str(), f)).collect();
    duplicate_names(&c, d.actions.iter().map(|a| &a.name), "action")?;
    for a in &d.actions {
        c.typed_list(&a.parameters, "?", "parameter")?;
        let mut scope = Scope::default();
        scope.open(&a.parameters);
        if let Some(pre) = &a.precondition {
            c.condition(pre, &mut scope)?;
        }
        if let Some(eff) = &a.effect {
            c.effect(eff, &mut scope)?;
        }
    }
    Ok(())
}

/// Checks a problem against its (already checked) domain. `negatives` are
/// the negative literals of `:init`, which the AST does not keep.
pub(crate) fn problem(
    d: &Domain,
    p: &Problem,
    negatives: &[Atom],
    text: &str,
    file: &str,
) -> PResult<()> {
    // The domain was checked when it was parsed, so its type table cannot
    // fail; but a domain built in code may be unchecked, and then its
    // diagnostic is the honest answer (with a span into the wrong text, at
    // worst).
    let types = type_table(d, text, file)?;
    let mut c = Checker {
        text,
        file,
        types,
        predicates: d.predicates.iter().map(|p| (p.name.as_str(), p)).collect(),
        functions: d.functions.iter().map(|f| (f.name.as_str(), f)).collect(),
        objects: d
            .constants
            .iter()
            .map(|t| (t.name.as_str(), &t.ty))
            .collect(),
        object_word: "object",
    };
    if p.domain_name.text != d.name.text {
        return Err(c.err(
            DiagnosticKind::DomainMismatch,
            p.domain_name.span,
            format!(
                "problem is for domain `{}`, but the domain is `{}`",
                p.domain_name, d.name
            ),
        ));
    }
    c.problem_objects(&p.objects)?;
    c.init_values(&p.init)?;
    c.negative_init(&p.init, negatives)?;
    c.condition(&p.goal, &mut Scope::default())?;
    if let Some(m) = &p.metric {
        if !c.functions.contains_key(TOTAL_COST) {
            return Err(c.err(
                DiagnosticKind::Undefined,
                m.span,
                format!("undefined function `{TOTAL_COST}`"),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pddl::parser;

    fn check(src: &str) -> Result<Domain, String> {
        let mut d = parser::domain(src, "d").map_err(|e| e.headline())?;
        domain(&mut d, src, "d").map_err(|e| e.headline())?;
        Ok(d)
    }

    #[test]
    fn implicit_parent_types_are_appended() {
        let d = check("(define (domain d) (:types a - v b - object v - w))").unwrap();
        let names: Vec<(&str, &str)> = d
            .types
            .iter()
            .map(|t| (t.name.as_str(), t.ty.names()[0].as_str()))
            .collect();
        assert_eq!(
            names,
            vec![("a", "v"), ("b", "object"), ("v", "w"), ("w", "object")]
        );
    }

    #[test]
    fn subtypes_and_either() {
        let d = check("(define (domain d) (:types a - v b - object v - w))").unwrap();
        let t = type_table(&d, "", "d").unwrap();
        assert!(t.is_subtype("a", "w"));
        assert!(t.is_subtype("a", "object"));
        assert!(!t.is_subtype("w", "a"));
        assert!(!t.is_subtype("b", "w"));
        let either = Type::Either(vec![Name::new("b"), Name::new("v")]);
        assert!(t.compatible(&Type::Named(Name::new("a")), &either));
        assert!(!t.compatible(&Type::Named(Name::new("w")), &either));
    }

    #[test]
    fn cycles_and_duplicates() {
        assert_eq!(
            check("(define (domain d) (:types a - b b - a))").unwrap_err(),
            "d:1:28: cyclic type hierarchy: `a` is its own ancestor"
        );
        assert_eq!(
            check("(define (domain d) (:types a b a))").unwrap_err(),
            "d:1:32: duplicate type `a`"
        );
        assert_eq!(
            check("(define (domain d) (:predicates (p ?x ?x)))").unwrap_err(),
            "d:1:39: duplicate parameter `?x`"
        );
    }

    #[test]
    fn free_variables_constants_and_arity() {
        let base = "(define (domain d) (:types a b) (:constants k - b) (:predicates (p ?x - a))";
        assert_eq!(
            check(&format!(
                "{base} (:action x :parameters (?v) :precondition (p ?w)))"
            ))
            .unwrap_err(),
            "d:1:122: undefined variable `?w`"
        );
        assert_eq!(
            check(&format!("{base} (:action x :parameters () :effect (p k)))")).unwrap_err(),
            "d:1:114: `k` is of type `b`, but argument 1 of `p` must be of type `a`"
        );
        assert_eq!(
            check(&format!("{base} (:action x :parameters () :effect (p)))")).unwrap_err(),
            "d:1:111: predicate `p` takes 1 argument, found 0"
        );
        assert!(check(&format!(
            "{base} (:action x :parameters () :effect (forall (?y - a) (when (exists (?z) (= ?z ?y)) (p ?y)))))"
        ))
        .is_ok());
    }
}
