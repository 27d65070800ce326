//! From a file's bytes to text, for the line-oriented formats of the
//! project: PDDL, plan files and scenario TOML.
//!
//! PDDL is ASCII by standard, but course files are often saved by editors
//! in Latin-1 or Windows-1252, with accented words in `;` comments. Bytes
//! that are not UTF-8 inside a comment (from the comment character to the
//! end of its line) become U+FFFD and the file is read; anywhere else, the
//! first invalid byte is a [`Diagnostic`] at its line and column, with the
//! caret display of every other PDDL error. Formats whose standard demands
//! UTF-8 everywhere (TOML) pass no comment character.

use super::ast::Span;
use super::diagnostic::{Diagnostic, DiagnosticKind};

/// `bytes` as text, invalid UTF-8 accepted only after `comment` on its
/// line (`Some(b';')` for PDDL and plan files, `None` for TOML). `file`
/// names the file in the error.
pub fn decode(bytes: &[u8], file: &str, comment: Option<u8>) -> Result<String, Box<Diagnostic>> {
    if let Ok(text) = std::str::from_utf8(bytes) {
        return Ok(text.to_string());
    }
    let mut text = String::with_capacity(bytes.len());
    let mut in_comment = false;
    let mut rest = bytes;
    // How many bytes of `bytes` precede `rest`.
    let mut consumed = 0;
    while !rest.is_empty() {
        let (valid, invalid_len) = match std::str::from_utf8(rest) {
            Ok(all) => (all, 0),
            Err(e) => {
                let valid = std::str::from_utf8(&rest[..e.valid_up_to()]).unwrap_or_default();
                // `None`: a sequence cut by the end of the file.
                (valid, e.error_len().unwrap_or(rest.len() - e.valid_up_to()))
            }
        };
        for c in valid.chars() {
            match c {
                '\n' => in_comment = false,
                c if comment.is_some_and(|m| c as u32 == u32::from(m)) => in_comment = true,
                _ => {}
            }
        }
        text.push_str(valid);
        if invalid_len == 0 {
            break;
        }
        let at = valid.len();
        if !in_comment {
            let line_end = rest[at..]
                .iter()
                .position(|&b| b == b'\n')
                .map_or(rest.len(), |i| at + i);
            let rest_of_line = &rest[at..line_end];
            return Err(Box::new(invalid_byte(&text, rest_of_line, file, comment)));
        }
        text.push(char::REPLACEMENT_CHARACTER);
        consumed += at + invalid_len;
        rest = &bytes[consumed..];
    }
    Ok(text)
}

/// The diagnostic for the first byte of `rest_of_line` (invalid UTF-8),
/// which follows the decoded `prefix`: the line is shown with replacement
/// characters.
fn invalid_byte(prefix: &str, rest_of_line: &[u8], file: &str, comment: Option<u8>) -> Diagnostic {
    let shown = format!("{prefix}{}", String::from_utf8_lossy(rest_of_line));
    let start = prefix.len();
    let where_allowed = match comment {
        Some(c) => format!(
            "; other bytes are accepted only in `{}` comments",
            c as char
        ),
        None => String::new(),
    };
    Diagnostic::new(
        DiagnosticKind::Syntax,
        file,
        &shown,
        Span {
            start,
            end: start + char::REPLACEMENT_CHARACTER.len_utf8(),
        },
        format!(
            "byte 0x{:02x} is not valid UTF-8{where_allowed}",
            rest_of_line[0]
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf8_is_read_as_is() {
        assert_eq!(
            decode("; é\n(a)".as_bytes(), "f", Some(b';')).unwrap(),
            "; é\n(a)"
        );
    }

    #[test]
    fn latin1_in_comments_is_accepted() {
        let bytes = b"; Mod\xe9lisation du probl\xe8me\n(define (x)) ; \xe0 la fin\n";
        let text = decode(bytes, "f", Some(b';')).unwrap();
        assert_eq!(
            text,
            "; Mod\u{fffd}lisation du probl\u{fffd}me\n(define (x)) ; \u{fffd} la fin\n"
        );
    }

    #[test]
    fn an_invalid_byte_outside_a_comment_is_located() {
        let bytes = b"; caf\xe9\n(define (probl\xe8me x))\n";
        let e = decode(bytes, "p.pddl", Some(b';')).unwrap_err();
        assert_eq!((e.line, e.column), (2, 15));
        assert_eq!(
            e.headline(),
            "p.pddl:2:15: byte 0xe8 is not valid UTF-8; other bytes are accepted only in `;` comments"
        );
        assert_eq!(e.source_line, "(define (probl\u{fffd}me x))");
    }

    #[test]
    fn without_a_comment_character_every_invalid_byte_is_an_error() {
        let e = decode(b"name = \"x\"\n# caf\xe9\n", "s.toml", None).unwrap_err();
        assert_eq!((e.line, e.column), (2, 6));
        assert_eq!(e.message, "byte 0xe9 is not valid UTF-8");
    }

    #[test]
    fn a_sequence_cut_by_the_end_of_the_file() {
        assert_eq!(
            decode(b"(a) ;\xe2\x82", "f", Some(b';')).unwrap(),
            "(a) ;\u{fffd}"
        );
        let e = decode(b"(a \xe2\x82", "f", Some(b';')).unwrap_err();
        assert_eq!((e.line, e.column), (1, 4));
    }
}
