//! Recursive descent from tokens to the expression tree that [`super::bind`]
//! checks against the engines' signatures.

use super::lexer::{tokenize, Tok, Token};
use super::{error, ConfigError};

/// Deepest nesting of parentheses and brackets accepted; real
/// configurations nest three or four levels, and the limit keeps the
/// recursive parser's stack bounded on hostile input.
const MAX_DEPTH: usize = 64;

/// The parsed expression tree, before checking against signatures.
#[derive(Clone, Debug)]
pub(super) enum Expr {
    Call {
        name: String,
        col: usize,
        args: Vec<Arg>,
    },
    List {
        items: Vec<Expr>,
        col: usize,
    },
    Int(i64, usize),
    Name(String, usize),
    Str(String, usize),
}

impl Expr {
    pub(super) fn col(&self) -> usize {
        match self {
            Expr::Call { col, .. } | Expr::List { col, .. } => *col,
            Expr::Int(_, c) | Expr::Name(_, c) | Expr::Str(_, c) => *c,
        }
    }
}

#[derive(Clone, Debug)]
pub(super) struct Arg {
    pub(super) key: Option<(String, usize)>,
    pub(super) value: Expr,
}

struct Parser<'a> {
    input: &'a str,
    tokens: &'a [Token],
    pos: usize,
}

/// Tokenizes and parses a whole configuration string into one expression.
pub(super) fn parse(input: &str) -> Result<Expr, ConfigError> {
    let tokens = tokenize(input)?;
    let mut p = Parser {
        input,
        tokens: &tokens,
        pos: 0,
    };
    let expr = p.expr(0)?;
    let end = p.peek();
    if end.tok != Tok::End {
        return Err(error(
            input,
            end.col,
            format!("unexpected {} after the configuration", end.tok.describe()),
            "expected the end of the configuration",
        ));
    }
    Ok(expr)
}

impl Parser<'_> {
    fn peek(&self) -> &Token {
        // The token list always ends with `End`, and `pos` never passes it.
        &self.tokens[self.pos.min(self.tokens.len() - 1)]
    }

    fn next(&mut self) -> Token {
        let t = self.peek().clone();
        if t.tok != Tok::End {
            self.pos += 1;
        }
        t
    }

    fn unexpected(&self, t: &Token, expected: &str) -> ConfigError {
        error(
            self.input,
            t.col,
            format!("unexpected {}", t.tok.describe()),
            &format!("expected {expected}"),
        )
    }

    fn expr(&mut self, depth: usize) -> Result<Expr, ConfigError> {
        let t = self.next();
        if depth > MAX_DEPTH {
            return Err(error(
                self.input,
                t.col,
                "configuration nested too deeply",
                &format!("expected at most {MAX_DEPTH} levels of parentheses and brackets"),
            ));
        }
        match t.tok {
            Tok::Ident(name) => {
                if self.peek().tok != Tok::LParen {
                    return Ok(Expr::Name(name, t.col));
                }
                self.next();
                let mut args = Vec::new();
                if self.peek().tok == Tok::RParen {
                    self.next();
                    return Ok(Expr::Call {
                        name,
                        col: t.col,
                        args,
                    });
                }
                loop {
                    let key = match (&self.peek().tok, self.tokens.get(self.pos + 1).map(|t| &t.tok)) {
                        (Tok::Ident(k), Some(Tok::Equals)) => {
                            let k = (k.clone(), self.peek().col);
                            self.pos += 2;
                            Some(k)
                        }
                        _ => None,
                    };
                    let value = self.expr(depth + 1)?;
                    args.push(Arg { key, value });
                    let sep = self.next();
                    match sep.tok {
                        Tok::Comma => continue,
                        Tok::RParen => break,
                        _ => return Err(self.unexpected(&sep, "`,` or `)`")),
                    }
                }
                Ok(Expr::Call {
                    name,
                    col: t.col,
                    args,
                })
            }
            Tok::LBracket => {
                let mut items = Vec::new();
                if self.peek().tok == Tok::RBracket {
                    self.next();
                    return Ok(Expr::List { items, col: t.col });
                }
                loop {
                    items.push(self.expr(depth + 1)?);
                    let sep = self.next();
                    match sep.tok {
                        Tok::Comma => continue,
                        Tok::RBracket => break,
                        _ => return Err(self.unexpected(&sep, "`,` or `]`")),
                    }
                }
                Ok(Expr::List { items, col: t.col })
            }
            Tok::Int(v) => Ok(Expr::Int(v, t.col)),
            Tok::Str(s) => Ok(Expr::Str(s, t.col)),
            _ => Err(self.unexpected(
                &t,
                "a search such as astar(lmcut()), a heuristic such as ff(), a list `[...]` or a number",
            )),
        }
    }
}
