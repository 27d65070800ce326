//! The typed PDDL abstract syntax tree.
//!
//! This module owns the in-memory form of a PDDL domain and problem, as the
//! parser produces it and the printer writes it back. Everything downstream
//! (semantic checks, grounding, the plan validator, the robot-arm problem
//! generator) reads this representation and nothing else.
//!
//! Invariants:
//! - Every name is stored lower-cased (PDDL names are case-insensitive), and
//!   variable names are stored without their leading `?`.
//! - Every node that a diagnostic may point at carries a [`Span`] into the
//!   source text it came from. Nodes built by hand (the problem generator,
//!   tests) use [`Span::default()`].
//! - Spans are metadata: two trees are equal when they say the same thing,
//!   wherever it was written. This is what makes `parse(print(ast)) == ast`
//!   a meaningful round-trip property.
//! - Untyped lists are typed `object`: `(?x ?y)` and `(?x ?y - object)` are
//!   the same tree.

use std::fmt;
use std::hash::{Hash, Hasher};

/// A byte range `start..end` in the source text a node was parsed from.
///
/// Spans compare equal to each other whatever their offsets (see the module
/// documentation), and hash to nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct Span {
    /// Offset of the first byte.
    pub start: usize,
    /// Offset one past the last byte.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Span {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn join(self, other: Span) -> Span {
        Span {
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }
}

impl PartialEq for Span {
    fn eq(&self, _other: &Span) -> bool {
        true
    }
}

impl Eq for Span {}

impl Hash for Span {
    fn hash<H: Hasher>(&self, _state: &mut H) {}
}

/// A name as written in the source, lower-cased, with its location.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Name {
    /// The name, lower-cased.
    pub text: String,
    /// Where it was written.
    pub span: Span,
}

impl Name {
    /// A name with no source location (for trees built in code). The text is
    /// lower-cased to keep the module invariant.
    pub fn new(text: impl Into<String>) -> Name {
        Name {
            text: text.into().to_lowercase(),
            span: Span::default(),
        }
    }

    /// A name found at `span` (lower-cased).
    pub fn spanned(text: impl Into<String>, span: Span) -> Name {
        Name {
            text: text.into().to_lowercase(),
            span,
        }
    }

    /// The text.
    pub fn as_str(&self) -> &str {
        &self.text
    }
}

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

/// The type of a typed-list entry: a single type name or `(either t1 t2 ...)`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Type {
    /// A single type name.
    Named(Name),
    /// `(either t1 t2 ...)`.
    Either(Vec<Name>),
}

impl Type {
    /// The root type `object`.
    pub fn object() -> Type {
        Type::Named(Name::new("object"))
    }

    /// The type names this type admits (one, or the members of `either`).
    pub fn names(&self) -> &[Name] {
        match self {
            Type::Named(n) => std::slice::from_ref(n),
            Type::Either(ns) => ns,
        }
    }
}

/// One entry of a typed list: `a b - block` yields two entries.
///
/// Used for objects, constants, parameters (name without `?`) and type
/// declarations (where `ty` is the parent type).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct TypedName {
    /// The declared name.
    pub name: Name,
    /// Its type (`object` when omitted).
    pub ty: Type,
}

impl TypedName {
    /// An entry with no source location.
    pub fn new(name: impl Into<String>, ty: impl Into<String>) -> TypedName {
        TypedName {
            name: Name::new(name),
            ty: Type::Named(Name::new(ty)),
        }
    }
}

/// A term: a variable (stored without `?`) or a constant/object name.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Term {
    /// A variable `?x`, stored without `?`.
    Variable(Name),
    /// An object or constant.
    Constant(Name),
}

impl Term {
    /// The variable's or constant's name.
    pub fn name(&self) -> &Name {
        match self {
            Term::Variable(n) | Term::Constant(n) => n,
        }
    }

    /// Where the term was written.
    pub fn span(&self) -> Span {
        self.name().span
    }
}

/// A predicate applied to terms: `(on ?x b)`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Atom {
    /// The predicate.
    pub predicate: Name,
    /// The arguments.
    pub args: Vec<Term>,
    /// Where the atom was written.
    pub span: Span,
}

impl Atom {
    /// A ground atom built in code: every argument is a constant.
    pub fn ground(predicate: &str, args: &[&str]) -> Atom {
        Atom {
            predicate: Name::new(predicate),
            args: args.iter().map(|a| Term::Constant(Name::new(*a))).collect(),
            span: Span::default(),
        }
    }
}

/// A goal description (precondition, goal, effect condition).
///
/// The parser keeps the formula as written; normalisation (negation normal
/// form, quantifier expansion, splitting disjunctions) is the grounder's job.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Condition {
    /// An atom that must hold.
    Atom(Atom),
    /// `(= t1 t2)`, needs `:equality`.
    Equals(Term, Term, Span),
    /// `(not c)`.
    Not(Box<Condition>, Span),
    /// `(and ...)`; the empty precondition `()` is `And(vec![])`.
    And(Vec<Condition>, Span),
    /// `(or ...)`.
    Or(Vec<Condition>, Span),
    /// `(imply a b)`.
    Imply(Box<Condition>, Box<Condition>, Span),
    /// `(exists (?x - t) c)`.
    Exists(Vec<TypedName>, Box<Condition>, Span),
    /// `(forall (?x - t) c)`.
    Forall(Vec<TypedName>, Box<Condition>, Span),
}

impl Condition {
    /// The empty conjunction, which is always true.
    pub fn truth() -> Condition {
        Condition::And(Vec::new(), Span::default())
    }

    /// Where the condition was written.
    pub fn span(&self) -> Span {
        match self {
            Condition::Atom(a) => a.span,
            Condition::Equals(_, _, s)
            | Condition::Not(_, s)
            | Condition::And(_, s)
            | Condition::Or(_, s)
            | Condition::Imply(_, _, s)
            | Condition::Exists(_, _, s)
            | Condition::Forall(_, _, s) => *s,
        }
    }
}

/// A numeric expression allowed by `:action-costs`: a non-negative integer
/// constant or a static function term such as `(move-cost ?b)`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum NumericExpr {
    /// An integer constant.
    Number(i64, Span),
    /// A static function's value.
    Function(FunctionTerm),
}

/// A function applied to terms: `(move-cost ?b)`, `(total-cost)`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct FunctionTerm {
    /// The function.
    pub function: Name,
    /// The arguments.
    pub args: Vec<Term>,
    /// Where the term was written.
    pub span: Span,
}

/// An action effect.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Effect {
    /// `(and ...)`; the empty effect `()` is `And(vec![])`.
    And(Vec<Effect>, Span),
    /// An atom the action makes true.
    Add(Atom),
    /// `(not (p ...))`.
    Delete(Atom, Span),
    /// `(forall (?x - t) e)`, needs `:conditional-effects`.
    Forall(Vec<TypedName>, Box<Effect>, Span),
    /// `(when c e)`, needs `:conditional-effects`.
    When(Condition, Box<Effect>, Span),
    /// `(increase (total-cost) x)`, needs `:action-costs`. The only numeric
    /// effect the supported fragment allows.
    IncreaseTotalCost(NumericExpr, Span),
}

/// The PDDL requirement flags of the supported fragment.
///
/// Anything else is refused by the parser as an unsupported requirement.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RequirementKind {
    /// `:strips`.
    Strips,
    /// `:typing`.
    Typing,
    /// `:negative-preconditions`.
    NegativePreconditions,
    /// `:disjunctive-preconditions`.
    DisjunctivePreconditions,
    /// `:equality`.
    Equality,
    /// `:existential-preconditions`.
    ExistentialPreconditions,
    /// `:universal-preconditions`.
    UniversalPreconditions,
    /// `:quantified-preconditions` (existential and universal).
    QuantifiedPreconditions,
    /// `:conditional-effects`.
    ConditionalEffects,
    /// `:adl` (all of the above but action costs).
    Adl,
    /// `:action-costs`.
    ActionCosts,
}

impl RequirementKind {
    /// Every requirement of the fragment.
    pub const ALL: [RequirementKind; 11] = [
        RequirementKind::Strips,
        RequirementKind::Typing,
        RequirementKind::NegativePreconditions,
        RequirementKind::DisjunctivePreconditions,
        RequirementKind::Equality,
        RequirementKind::ExistentialPreconditions,
        RequirementKind::UniversalPreconditions,
        RequirementKind::QuantifiedPreconditions,
        RequirementKind::ConditionalEffects,
        RequirementKind::Adl,
        RequirementKind::ActionCosts,
    ];

    /// The flag as written in PDDL, with its colon.
    pub fn keyword(self) -> &'static str {
        match self {
            RequirementKind::Strips => ":strips",
            RequirementKind::Typing => ":typing",
            RequirementKind::NegativePreconditions => ":negative-preconditions",
            RequirementKind::DisjunctivePreconditions => ":disjunctive-preconditions",
            RequirementKind::Equality => ":equality",
            RequirementKind::ExistentialPreconditions => ":existential-preconditions",
            RequirementKind::UniversalPreconditions => ":universal-preconditions",
            RequirementKind::QuantifiedPreconditions => ":quantified-preconditions",
            RequirementKind::ConditionalEffects => ":conditional-effects",
            RequirementKind::Adl => ":adl",
            RequirementKind::ActionCosts => ":action-costs",
        }
    }

    /// Parses a flag written with its colon, case-insensitively.
    pub fn from_keyword(s: &str) -> Option<RequirementKind> {
        let s = s.to_ascii_lowercase();
        RequirementKind::ALL.into_iter().find(|r| r.keyword() == s)
    }
}

/// A requirement flag as written.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Requirement {
    /// Which flag.
    pub kind: RequirementKind,
    /// Where it was written.
    pub span: Span,
}

/// `(p ?x - t ...)` in `:predicates`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PredicateDecl {
    /// The predicate's name.
    pub name: Name,
    /// Its parameters and their types.
    pub params: Vec<TypedName>,
}

/// `(f ?x - t ...) - number` in `:functions`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct FunctionDecl {
    /// The function's name.
    pub name: Name,
    /// Its parameters and their types.
    pub params: Vec<TypedName>,
}

/// An action schema of the domain.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Action {
    /// The action's name.
    pub name: Name,
    /// Its parameters (names without `?`) and their types.
    pub parameters: Vec<TypedName>,
    /// `None` when the action has no `:precondition`.
    pub precondition: Option<Condition>,
    /// `None` when the action has no `:effect`.
    pub effect: Option<Effect>,
    /// Where the action was written.
    pub span: Span,
}

/// A parsed `(define (domain ...))`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Domain {
    /// The domain's name.
    pub name: Name,
    /// The `:requirements` as written.
    pub requirements: Vec<Requirement>,
    /// Type declarations; `ty` is the parent type (`object` when omitted).
    pub types: Vec<TypedName>,
    /// The `:constants`, usable in every problem of the domain.
    pub constants: Vec<TypedName>,
    /// The `:predicates`.
    pub predicates: Vec<PredicateDecl>,
    /// The `:functions` (static action costs and `total-cost`).
    pub functions: Vec<FunctionDecl>,
    /// The action schemas.
    pub actions: Vec<Action>,
    /// Where the domain was written.
    pub span: Span,
}

impl Domain {
    /// Whether `:requirements` lists `kind` (implied flags are not expanded).
    pub fn has_requirement(&self, kind: RequirementKind) -> bool {
        self.requirements.iter().any(|r| r.kind == kind)
    }

    /// The action named `name` (lower-case).
    pub fn action(&self, name: &str) -> Option<&Action> {
        self.actions.iter().find(|a| a.name.text == name)
    }

    /// The predicate named `name` (lower-case).
    pub fn predicate(&self, name: &str) -> Option<&PredicateDecl> {
        self.predicates.iter().find(|p| p.name.text == name)
    }
}

/// One fact of `:init`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum InitEntry {
    /// A ground atom (every argument is a `Term::Constant`).
    Atom(Atom),
    /// `(= (f o1 ...) n)`.
    FunctionValue {
        /// The function term.
        term: FunctionTerm,
        /// Its value.
        value: i64,
        /// Where the entry was written.
        span: Span,
    },
}

/// `(:metric minimize (total-cost))`, the only metric the fragment allows.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Metric {
    /// Where the metric was written.
    pub span: Span,
}

/// A parsed `(define (problem ...))`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Problem {
    /// The problem's name.
    pub name: Name,
    /// The name given in `(:domain ...)`.
    pub domain_name: Name,
    /// The problem's own `:requirements`.
    pub requirements: Vec<Requirement>,
    /// The `:objects`.
    pub objects: Vec<TypedName>,
    /// The `:init` facts and function values.
    pub init: Vec<InitEntry>,
    /// The `:goal`.
    pub goal: Condition,
    /// The `:metric`, when given.
    pub metric: Option<Metric>,
    /// Where the problem was written.
    pub span: Span,
}
