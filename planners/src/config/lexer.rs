//! The configuration tokenizer: names, integers, strings and punctuation, each
//! with its 1-based column.

use super::{error, ConfigError};

#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) enum Tok {
    Ident(String),
    Int(i64),
    Str(String),
    LParen,
    RParen,
    LBracket,
    RBracket,
    Comma,
    Equals,
    End,
}

impl Tok {
    pub(super) fn describe(&self) -> String {
        match self {
            Tok::Ident(s) => format!("name `{s}`"),
            Tok::Int(i) => format!("number `{i}`"),
            Tok::Str(s) => format!("string \"{s}\""),
            Tok::LParen => "`(`".into(),
            Tok::RParen => "`)`".into(),
            Tok::LBracket => "`[`".into(),
            Tok::RBracket => "`]`".into(),
            Tok::Comma => "`,`".into(),
            Tok::Equals => "`=`".into(),
            Tok::End => "end of the configuration".into(),
        }
    }
}

#[derive(Clone, Debug)]
pub(super) struct Token {
    pub(super) tok: Tok,
    /// 1-based column, in characters.
    pub(super) col: usize,
}

pub(super) fn tokenize(input: &str) -> Result<Vec<Token>, ConfigError> {
    let chars: Vec<char> = input.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let col = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        let single = match c {
            '(' => Some(Tok::LParen),
            ')' => Some(Tok::RParen),
            '[' => Some(Tok::LBracket),
            ']' => Some(Tok::RBracket),
            ',' => Some(Tok::Comma),
            '=' => Some(Tok::Equals),
            _ => None,
        };
        let (tok, next) = if let Some(tok) = single {
            (tok, i + 1)
        } else if c.is_ascii_alphabetic() || c == '_' {
            let end = scan(&chars, i, |c| c.is_ascii_alphanumeric() || c == '_');
            let word: String = chars[i..end].iter().collect();
            (Tok::Ident(word.to_ascii_lowercase()), end)
        } else if c.is_ascii_digit()
            || (c == '-' && chars.get(i + 1).is_some_and(char::is_ascii_digit))
        {
            integer(input, &chars, i)?
        } else if c == '"' {
            string(input, &chars, i)?
        } else {
            return Err(error(
                input,
                col,
                format!("unexpected character `{c}`"),
                "expected a name, a number, `(`, `)`, `[`, `]`, `,` or `=`",
            ));
        };
        tokens.push(Token { tok, col });
        i = next;
    }
    tokens.push(Token {
        tok: Tok::End,
        col: chars.len() + 1,
    });
    Ok(tokens)
}

/// The index of the first character from `from` on that is not `part`.
fn scan(chars: &[char], from: usize, part: impl Fn(char) -> bool) -> usize {
    chars[from..]
        .iter()
        .position(|&c| !part(c))
        .map_or(chars.len(), |n| from + n)
}

/// The integer that starts at `start` (a digit or `-` and a digit), and
/// the index after it.
fn integer(input: &str, chars: &[char], start: usize) -> Result<(Tok, usize), ConfigError> {
    let col = start + 1;
    let end = scan(chars, start + 1, |c| c.is_ascii_digit());
    if chars.get(end) == Some(&'.') {
        return Err(error(
            input,
            col,
            "the native planner takes whole numbers only",
            "expected an integer, as Fast Downward does for w and boost",
        ));
    }
    let text: String = chars[start..end].iter().collect();
    let value = text.parse::<i64>().map_err(|_| {
        error(
            input,
            col,
            format!("number `{text}` is too large"),
            "expected a smaller integer",
        )
    })?;
    Ok((Tok::Int(value), end))
}

/// The string whose opening `"` is at `start`, and the index after its
/// closing quote.
fn string(input: &str, chars: &[char], start: usize) -> Result<(Tok, usize), ConfigError> {
    let end = scan(chars, start + 1, |c| c != '"');
    if end == chars.len() {
        return Err(error(
            input,
            start + 1,
            "unterminated string",
            "expected a closing `\"`",
        ));
    }
    let text: String = chars[start + 1..end].iter().collect();
    Ok((Tok::Str(text), end + 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(input: &str) -> Vec<(Tok, usize)> {
        match tokenize(input) {
            Ok(ts) => ts.into_iter().map(|t| (t.tok, t.col)).collect(),
            Err(e) => panic!("{input}: {}", e.message),
        }
    }

    fn err(input: &str) -> (usize, String) {
        match tokenize(input) {
            Ok(_) => panic!("{input}: accepted"),
            Err(e) => (e.column, e.message),
        }
    }

    #[test]
    fn tokens_and_their_columns() {
        assert_eq!(
            toks(r#"Lazy(w=-5, [a_1], "x y")"#),
            vec![
                (Tok::Ident("lazy".into()), 1),
                (Tok::LParen, 5),
                (Tok::Ident("w".into()), 6),
                (Tok::Equals, 7),
                (Tok::Int(-5), 8),
                (Tok::Comma, 10),
                (Tok::LBracket, 12),
                (Tok::Ident("a_1".into()), 13),
                (Tok::RBracket, 16),
                (Tok::Comma, 17),
                (Tok::Str("x y".into()), 19),
                (Tok::RParen, 24),
                (Tok::End, 25),
            ]
        );
        assert_eq!(toks("7")[0], (Tok::Int(7), 1));
        assert_eq!(toks("\"\"")[0], (Tok::Str(String::new()), 1));
    }

    #[test]
    fn bad_characters_numbers_and_strings_are_located() {
        assert_eq!(err("a(1.5)").0, 3);
        assert_eq!(
            err("a(99999999999999999999)"),
            (3, "number `99999999999999999999` is too large".into())
        );
        assert_eq!(err("a(\"open"), (3, "unterminated string".into()));
        assert_eq!(err("a(-)"), (3, "unexpected character `-`".into()));
    }
}
