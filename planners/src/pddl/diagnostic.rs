//! Located error messages for PDDL input.
//!
//! A [`Diagnostic`] is the one error type of the PDDL front end: it names the
//! file, the 1-based line and column, says in one line what is wrong, and
//! carries the offending source line so that its `Display` can draw a caret
//! under the token:
//!
//! ```text
//! domain.pddl:12:17: undefined predicate `ontable`
//!    12 |     :precondition (ontable ?x)
//!       |                    ^^^^^^^
//! ```
//!
//! Columns count characters, not bytes, so carets line up under non-ASCII
//! text; tabs in the source line are kept in the caret line for the same reason.

use std::fmt;

use super::ast::Span;

/// What kind of problem a diagnostic reports, so tests and callers can match
/// on it without parsing the message.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DiagnosticKind {
    /// The text is not well-formed PDDL (unbalanced parentheses, unexpected
    /// token, truncated file, binary data, nesting too deep).
    Syntax,
    /// Well-formed PDDL outside the supported fragment (durative actions,
    /// numeric fluents beyond action costs, derived predicates, preferences).
    Unsupported,
    /// A type, predicate, object, constant, function, variable or action is
    /// used but never declared.
    Undefined,
    /// A predicate or function is applied to the wrong number of arguments.
    Arity,
    /// An argument's type does not match the declared parameter type.
    TypeMismatch,
    /// The same name is declared twice.
    Duplicate,
    /// The problem's `(:domain ...)` does not name the domain it is read with.
    DomainMismatch,
    /// A requirement is used without being declared, or a construct is
    /// otherwise semantically invalid (e.g. a negative action cost).
    Invalid,
}

/// A located, one-line error about a PDDL file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Which stage found the problem.
    pub kind: DiagnosticKind,
    /// The file name as given by the caller (a path, or a label such as
    /// `<generated>`).
    pub file: String,
    /// 1-based line number.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// One line, lower-case start, no final dot.
    pub message: String,
    /// The text of the offending line, without its newline. Lines longer
    /// than [`MAX_SHOWN_CHARS`] are cut to a window around the caret (a
    /// one-line, many-megabyte file must not print megabytes).
    pub source_line: String,
    /// How many characters of the real line precede `source_line` (0 unless
    /// the line was cut).
    pub line_offset: usize,
    /// How many characters the caret underline spans (at least 1).
    pub caret_len: usize,
}

impl Diagnostic {
    /// Builds a diagnostic for `span` of `source` (the whole file text).
    ///
    /// Spans past the end of the text (a truncated file) point just after
    /// the last character.
    pub fn new(
        kind: DiagnosticKind,
        file: &str,
        source: &str,
        span: Span,
        message: impl Into<String>,
    ) -> Diagnostic {
        let start = floor_char_boundary(source, span.start.min(source.len()));
        let end = floor_char_boundary(source, span.end.clamp(start, source.len()));
        let line_start = source[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = source[start..]
            .find('\n')
            .map_or(source.len(), |i| start + i);
        let line = source[..start].bytes().filter(|&b| b == b'\n').count() + 1;
        let column = source[line_start..start].chars().count() + 1;
        let full_line = source[line_start..line_end].trim_end_matches('\r');
        let caret_end = end.min(line_end);
        let caret_len = source[start..caret_end]
            .chars()
            .count()
            .clamp(1, MAX_SHOWN_CHARS / 2);
        let (source_line, line_offset) = if full_line.chars().count() <= MAX_SHOWN_CHARS {
            (full_line.to_string(), 0)
        } else {
            let first = (column - 1).saturating_sub(MAX_SHOWN_CHARS / 4);
            let window: String = full_line
                .chars()
                .skip(first)
                .take(MAX_SHOWN_CHARS)
                .collect();
            (window, first)
        };
        Diagnostic {
            kind,
            file: file.to_string(),
            line,
            column,
            message: message.into(),
            source_line,
            line_offset,
            caret_len,
        }
    }

    /// `file:line:column: message`, the first line of the display form.
    pub fn headline(&self) -> String {
        format!(
            "{}:{}:{}: {}",
            self.file, self.line, self.column, self.message
        )
    }
}

/// The longest source line a diagnostic shows in full.
pub const MAX_SHOWN_CHARS: usize = 160;

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.headline())?;
        let number = self.line.to_string();
        let gutter = " ".repeat(number.len());
        // Replace control characters other than tab so that binary input
        // cannot garble the terminal; keep tabs so the caret stays aligned.
        let shown: String = self
            .source_line
            .chars()
            .map(|c| if c.is_control() && c != '\t' { '?' } else { c })
            .collect();
        writeln!(f, "{number} | {shown}")?;
        let pad: String = shown
            .chars()
            .take(self.column - 1 - self.line_offset)
            .map(|c| if c == '\t' { '\t' } else { ' ' })
            .collect();
        write!(f, "{gutter} | {pad}{}", "^".repeat(self.caret_len))
    }
}

impl std::error::Error for Diagnostic {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_at_line_and_column() {
        let src = "(define (domain d)\n  (:predicates (p ?x)))\n";
        let start = src.find("(p").unwrap() + 1;
        let d = Diagnostic::new(
            DiagnosticKind::Undefined,
            "d.pddl",
            src,
            Span::new(start, start + 1),
            "undefined thing `p`",
        );
        assert_eq!((d.line, d.column), (2, 17));
        assert_eq!(
            d.to_string(),
            "d.pddl:2:17: undefined thing `p`\n2 |   (:predicates (p ?x)))\n  |                 ^"
        );
    }

    #[test]
    fn long_lines_are_cut_around_the_caret() {
        let src = format!("{}bad{}", "x ".repeat(5000), " y".repeat(5000));
        let at = src.find("bad").unwrap();
        let d = Diagnostic::new(
            DiagnosticKind::Syntax,
            "long.pddl",
            &src,
            Span::new(at, at + 3),
            "stray token",
        );
        assert_eq!(d.column, at + 1);
        assert_eq!(d.source_line.chars().count(), MAX_SHOWN_CHARS);
        let shown = d.to_string();
        let lines: Vec<&str> = shown.lines().collect();
        let caret_col = lines[2].find('^').unwrap();
        assert_eq!(&lines[1][caret_col..caret_col + 3], "bad");
    }

    #[test]
    fn span_past_end_points_after_last_character() {
        let src = "(define";
        let d = Diagnostic::new(
            DiagnosticKind::Syntax,
            "t.pddl",
            src,
            Span::new(100, 100),
            "unexpected end of file",
        );
        assert_eq!((d.line, d.column, d.caret_len), (1, 8, 1));
    }
}
