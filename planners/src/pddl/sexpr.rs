//! Tokenizer and S-expression reader: the first of the parser's two passes.
//!
//! This module owns the step from text to a tree of [`SExpr`]s, each with the
//! byte [`Span`] it was read from. It knows nothing about PDDL keywords; the
//! structural pass in `parser.rs` gives the tree its meaning.
//!
//! Invariants:
//! - Reading is linear in the input and never recurses: lists are built with
//!   an explicit stack, so hostile input cannot overflow the call stack.
//! - No tree is deeper than [`MAX_DEPTH`] lists. Deeper input is refused here,
//!   which bounds the recursion of every later pass over the tree and over
//!   the AST built from it (including `Drop` and `PartialEq`).
//! - An atom is a maximal run of characters other than whitespace, `(`, `)`
//!   and `;`. Control characters outside whitespace are refused, so binary
//!   input fails at its first offending byte with a located error.
//!
//! Tokens are recognised with nom combinators on `&str`; the byte offset of a
//! token is the length of the input minus the length of what is left.

use nom::branch::alt;
use nom::bytes::complete::{take_while, take_while1};
use nom::character::complete::char;
use nom::combinator::recognize;
use nom::multi::many0_count;
use nom::sequence::pair;
use nom::IResult;

use super::ast::Span;
use super::diagnostic::{Diagnostic, DiagnosticKind};

/// The deepest nesting of lists the reader accepts. Real PDDL rarely nests
/// beyond 20 levels; the cap only exists to refuse hostile input.
pub(super) const MAX_DEPTH: usize = 256;

/// A node of the S-expression tree.
#[derive(Clone, Debug)]
pub(super) enum SExpr<'a> {
    /// A token that is not a parenthesis, as written (not lower-cased).
    Atom(&'a str, Span),
    /// `( ... )`; the span covers both parentheses.
    List(Vec<SExpr<'a>>, Span),
}

impl<'a> SExpr<'a> {
    pub(super) fn span(&self) -> Span {
        match self {
            SExpr::Atom(_, s) | SExpr::List(_, s) => *s,
        }
    }

    /// The atom's text, if this is an atom.
    pub(super) fn atom(&self) -> Option<&'a str> {
        match self {
            SExpr::Atom(t, _) => Some(t),
            SExpr::List(..) => None,
        }
    }

    /// A short, one-line description for "found ..." messages: the atom in
    /// backquotes, or the list's head such as `(and ...)`.
    pub(super) fn describe(&self) -> String {
        match self {
            SExpr::Atom(t, _) => format!("`{}`", shorten(t)),
            SExpr::List(items, _) => match items.first() {
                None => "`()`".to_string(),
                Some(SExpr::Atom(t, _)) if items.len() == 1 => format!("`({})`", shorten(t)),
                Some(SExpr::Atom(t, _)) => format!("`({} ...)`", shorten(t)),
                Some(SExpr::List(..)) => "`((...) ...)`".to_string(),
            },
        }
    }
}

/// Cuts a token to a length that fits in a one-line message.
pub(super) fn shorten(t: &str) -> String {
    const MAX: usize = 40;
    if t.chars().count() <= MAX {
        t.to_string()
    } else {
        let mut s: String = t.chars().take(MAX).collect();
        s.push_str("...");
        s
    }
}

fn is_delimiter(c: char) -> bool {
    c.is_whitespace() || c == '(' || c == ')' || c == ';'
}

/// Whitespace (including a byte-order mark) and `;` comments.
fn skip_trivia(input: &str) -> IResult<&str, usize> {
    let whitespace = take_while1(|c: char| c.is_whitespace() || c == '\u{feff}');
    let comment = recognize(pair(char(';'), take_while(|c: char| c != '\n')));
    many0_count(alt((whitespace, comment)))(input)
}

fn atom(input: &str) -> IResult<&str, &str> {
    take_while1(|c: char| !is_delimiter(c) && c != '\u{feff}')(input)
}

/// A token of the input.
enum Token<'a> {
    Open,
    Close,
    Atom(&'a str),
    End,
}

struct Lexer<'a> {
    text: &'a str,
    rest: &'a str,
}

impl<'a> Lexer<'a> {
    fn offset(&self) -> usize {
        self.text.len() - self.rest.len()
    }

    /// The next token and the byte offset where it starts.
    fn next(&mut self, file: &str) -> Result<(Token<'a>, usize), Box<Diagnostic>> {
        // `skip_trivia` cannot fail: zero repetitions are fine and both
        // alternatives consume input when they succeed.
        if let Ok((rest, _)) = skip_trivia(self.rest) {
            self.rest = rest;
        }
        let start = self.offset();
        let Some(c) = self.rest.chars().next() else {
            return Ok((Token::End, start));
        };
        match c {
            '(' => {
                self.rest = &self.rest[1..];
                Ok((Token::Open, start))
            }
            ')' => {
                self.rest = &self.rest[1..];
                Ok((Token::Close, start))
            }
            _ => {
                let (rest, text) = atom(self.rest).map_err(|_| {
                    syntax(
                        file,
                        self.text,
                        Span::new(start, start + c.len_utf8()),
                        "unexpected character",
                    )
                })?;
                if let Some((i, bad)) = text.char_indices().find(|(_, c)| c.is_control()) {
                    let at = start + i;
                    return Err(syntax(
                        file,
                        self.text,
                        Span::new(at, at + bad.len_utf8()),
                        format!("unexpected character U+{:04X}", bad as u32),
                    ));
                }
                self.rest = rest;
                Ok((Token::Atom(text), start))
            }
        }
    }
}

fn syntax(file: &str, text: &str, span: Span, message: impl Into<String>) -> Box<Diagnostic> {
    Box::new(Diagnostic::new(
        DiagnosticKind::Syntax,
        file,
        text,
        span,
        message,
    ))
}

/// The 1-based line and column (in characters) of a byte offset, as
/// [`Diagnostic`] counts them.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (
        before.bytes().filter(|&b| b == b'\n').count() + 1,
        before[line_start..].chars().count() + 1,
    )
}

/// Reads the whole text as a sequence of top-level S-expressions.
///
/// Fails on an unbalanced parenthesis, a control character, or nesting
/// deeper than [`MAX_DEPTH`].
pub(super) fn read<'a>(text: &'a str, file: &str) -> Result<Vec<SExpr<'a>>, Box<Diagnostic>> {
    let mut lexer = Lexer { text, rest: text };
    // The open lists: where each started and the items read so far. The
    // bottom entry collects the top-level expressions.
    let mut stack: Vec<(usize, Vec<SExpr<'a>>)> = vec![(0, Vec::new())];
    loop {
        let (token, start) = lexer.next(file)?;
        match token {
            Token::Open => {
                if stack.len() > MAX_DEPTH {
                    return Err(syntax(
                        file,
                        text,
                        Span::new(start, start + 1),
                        format!("nesting deeper than {MAX_DEPTH} levels"),
                    ));
                }
                stack.push((start, Vec::new()));
            }
            Token::Close => {
                if stack.len() == 1 {
                    return Err(syntax(
                        file,
                        text,
                        Span::new(start, start + 1),
                        "unexpected `)` with no matching `(`",
                    ));
                }
                // The stack holds at least two entries here, checked above.
                let (open, items) = stack.pop().expect("stack has an open list");
                let list = SExpr::List(items, Span::new(open, start + 1));
                if let Some((_, parent)) = stack.last_mut() {
                    parent.push(list);
                }
            }
            Token::Atom(t) => {
                let atom = SExpr::Atom(t, Span::new(start, start + t.len()));
                if let Some((_, items)) = stack.last_mut() {
                    items.push(atom);
                }
            }
            Token::End => {
                if let Some(&(open, _)) = stack.get(1..).and_then(|s| s.last()) {
                    let (line, column) = line_column(text, open);
                    return Err(syntax(
                        file,
                        text,
                        Span::new(text.len(), text.len()),
                        format!(
                            "unexpected end of file: the `(` at line {line}, column {column} is never closed"
                        ),
                    ));
                }
                // Exactly the bottom entry is left.
                return Ok(stack.pop().map(|(_, items)| items).unwrap_or_default());
            }
        }
    }
}

/// Whether the first tokens of `text` are `tokens` (atoms compared
/// case-insensitively; `(` and `)` stand for parentheses). Reads only as
/// many tokens as it compares.
pub(super) fn starts_with(text: &str, tokens: &[&str]) -> bool {
    let mut lexer = Lexer { text, rest: text };
    tokens.iter().all(|want| match lexer.next("") {
        Ok((Token::Open, _)) => *want == "(",
        Ok((Token::Close, _)) => *want == ")",
        Ok((Token::Atom(t), _)) => t.eq_ignore_ascii_case(want),
        Ok((Token::End, _)) | Err(_) => false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(e: &SExpr) -> String {
        match e {
            SExpr::Atom(t, s) => format!("{t}@{}..{}", s.start, s.end),
            SExpr::List(items, s) => {
                let inner: Vec<String> = items.iter().map(shape).collect();
                format!("[{}]@{}..{}", inner.join(" "), s.start, s.end)
            }
        }
    }

    #[test]
    fn reads_lists_atoms_and_spans() {
        let src = "(a ?b) ; comment (x\n(c (d))";
        let es = read(src, "t").unwrap();
        let shapes: Vec<String> = es.iter().map(shape).collect();
        assert_eq!(
            shapes,
            vec![
                "[a@1..2 ?b@3..5]@0..6",
                "[c@21..22 [d@24..25]@23..26]@20..27"
            ]
        );
    }

    #[test]
    fn empty_and_comment_only_text_has_no_expressions() {
        assert!(read("", "t").unwrap().is_empty());
        assert!(read("  ; nothing\n", "t").unwrap().is_empty());
    }

    #[test]
    fn unclosed_list_names_the_open_parenthesis() {
        let e = read("(a\n (b c)", "t.pddl").unwrap_err();
        assert_eq!(
            e.headline(),
            "t.pddl:2:7: unexpected end of file: the `(` at line 1, column 1 is never closed"
        );
    }

    #[test]
    fn stray_close_is_an_error() {
        let e = read("(a))", "t").unwrap_err();
        assert_eq!((e.line, e.column), (1, 4));
        assert_eq!(e.message, "unexpected `)` with no matching `(`");
    }

    #[test]
    fn deep_nesting_is_refused_without_recursion() {
        let src = "(".repeat(300_000);
        let e = read(&src, "t").unwrap_err();
        assert_eq!(e.message, format!("nesting deeper than {MAX_DEPTH} levels"));
        assert_eq!(e.column, MAX_DEPTH + 1);
        let ok = format!("{}{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert_eq!(read(&ok, "t").unwrap().len(), 1);
    }

    #[test]
    fn control_characters_are_refused() {
        let e = read("(a b\u{1}c)", "t").unwrap_err();
        assert_eq!(e.message, "unexpected character U+0001");
        assert_eq!(e.column, 5);
    }

    #[test]
    fn describe_is_short() {
        let es = read("(and (p) x) () (p)", "t").unwrap();
        assert_eq!(es[0].describe(), "`(and ...)`");
        assert_eq!(es[1].describe(), "`()`");
        assert_eq!(es[2].describe(), "`(p)`");
        let long = "x".repeat(100);
        assert_eq!(shorten(&long).len(), 43);
    }
}
