//! The syntax of scene files: JSON with `//` and `/* */` comments, trailing
//! commas, unquoted keys and single-quoted strings, read into a syntax tree
//! that keeps every value's place in the text. The checks the JSON parser
//! leaves out (nesting depth, a missing comma, a text that is not a JSON
//! object at all) are made here, before and after it runs.

use jsonc_parser::ast::{self, Value};
use jsonc_parser::common::{Range, Ranged};
use jsonc_parser::errors::ParseErrorKind;
use jsonc_parser::{parse_to_ast, CollectOptions, ParseOptions};

use super::problems::Ctx;
use crate::error::{Error, ErrorCode, Problem, Result};

/// Largest scene text accepted, in bytes (1 MiB: the largest scene, 64
/// objects and 16 lights written out in full, is under 64 KiB; the bound
/// keeps the memory a hostile file can make the reader use small).
pub const MAX_BYTES: usize = 1024 * 1024;
/// Deepest nesting of arrays and objects accepted.
pub const MAX_DEPTH: usize = 64;

impl<'t> Ctx<'t> {
    /// The text's top-level JSON object, or the problem that makes the text
    /// unreadable as a scene file (which ends the reading).
    pub(super) fn root_object(&mut self) -> Result<ast::Object<'t>> {
        let text = self.text();
        if text.len() > MAX_BYTES {
            return Err(self.fatal(
                ErrorCode::InvalidFileType,
                format!("larger than {} MiB; not a scene file", MAX_BYTES >> 20),
            ));
        }
        if text.contains('\0') {
            return Err(self.fatal(
                ErrorCode::InvalidFileType,
                "binary data (NUL bytes); a scene file is JSON text".into(),
            ));
        }
        if text.trim().is_empty() {
            return Err(self.fatal(ErrorCode::FileEmpty, "the file is empty".into()));
        }
        match first_token(text) {
            None => {
                return Err(self.fatal(ErrorCode::FileEmpty, "the file holds only comments".into()))
            }
            Some(at) if !text[at..].starts_with('{') => return Err(self.not_a_scene(at)),
            Some(_) => {}
        }
        if let Some((at, rule)) = stray_character(text) {
            return Err(self.parse_error(at, format!("malformed JSON: {rule}")));
        }
        if let Some(at) = too_deep(text) {
            return Err(self.parse_error(
                at,
                format!("arrays and objects nested deeper than {MAX_DEPTH} levels"),
            ));
        }
        let parsed = match parse_to_ast(text, &CollectOptions::default(), &syntax()) {
            Ok(p) => p,
            Err(e) => {
                let kind = e.kind();
                let start = e.range().start;
                return Err(match kind {
                    ParseErrorKind::UnterminatedObject | ParseErrorKind::UnterminatedArray => {
                        // Reported where the text ends, naming the opening bracket.
                        let (line, col) = self.loc(start);
                        let open = text.get(start..).and_then(|t| t.chars().next());
                        let open = open.unwrap_or('{');
                        self.parse_error(
                            text.trim_end().len(),
                            format!(
                                "malformed JSON: {kind}: the `{open}` at line {line}, column {col} is never closed"
                            ),
                        )
                    }
                    _ => self.parse_error(start, format!("malformed JSON: {kind}")),
                });
            }
        };
        let Some(root) = parsed.value else {
            return Err(self.fatal(ErrorCode::FileEmpty, "the file holds only comments".into()));
        };
        // The JSON parser lets a missing comma between two members pass; JSON
        // (and so a scene file) needs it.
        if let Some(at) = missing_comma(text, &root) {
            return Err(self.parse_error(
                at,
                "malformed JSON: expected a comma before this member".into(),
            ));
        }
        match root {
            Value::Object(root) => Ok(root),
            other => {
                let p = Problem::new(
                    ErrorCode::InvalidFileType,
                    format!(
                        "a scene file is a JSON object {{ ... }}, not {}",
                        kind_of(&other)
                    ),
                )
                .value(self.src(other.range()));
                self.push(p, Some(other.start()));
                Err(self.stop())
            }
        }
    }

    /// PARSE_ERROR at byte `at`, with the line it is on.
    fn parse_error(&mut self, at: usize, rule: String) -> Error {
        let mut p = Problem::new(ErrorCode::ParseError, rule);
        p.snippet = Some(self.source.line_of(at));
        self.push(p, Some(at));
        self.stop()
    }

    /// INVALID_FILE_TYPE for a text whose first token (at byte `at`) does
    /// not open a JSON object: not a scene file at all.
    fn not_a_scene(&mut self, at: usize) -> Error {
        let rest = &self.text()[at..];
        let what = match rest.chars().next() {
            Some('[') => "a JSON array",
            Some('"' | '\'') => "a string",
            Some('-' | '0'..='9') => "a number",
            _ if rest.starts_with("true") || rest.starts_with("false") => "a boolean",
            _ if rest.starts_with("null") => "null",
            _ => "something that is not JSON",
        };
        let mut p = Problem::new(
            ErrorCode::InvalidFileType,
            format!("not a scene file: a scene file is a JSON object, starting with `{{`; this starts with {what}"),
        );
        p.snippet = Some(self.source.line_of(at));
        self.push(p, Some(at));
        self.stop()
    }
}

/// The syntax accepted (docs/SCENE_FORMAT.md, "Writing a scene file"): JSON
/// plus comments, trailing commas, unquoted keys (letters, digits, `_`, `-`
/// and `$`) and single-quoted strings. The other JSON5 extensions (hex
/// numbers, `+1`, `.5`, `Infinity`, `\x41` escapes) are refused, and a
/// missing comma is found by [`missing_comma`], which says where.
fn syntax() -> ParseOptions {
    ParseOptions {
        allow_comments: true,
        allow_loose_object_property_names: true,
        allow_trailing_commas: true,
        allow_missing_commas: true,
        allow_single_quoted_strings: true,
        allow_hexadecimal_numbers: false,
        allow_unary_plus_numbers: false,
        allow_bare_decimal_point_numbers: false,
        allow_non_finite_numbers: false,
        allow_extended_string_escapes: false,
    }
}

/// What kind of JSON value `v` is, for messages ("a string").
pub(super) fn kind_of(v: &Value) -> &'static str {
    match v {
        Value::StringLit(_) => "a string",
        Value::NumberLit(_) => "a number",
        Value::BooleanLit(_) => "a boolean",
        Value::Object(_) => "an object",
        Value::Array(_) => "an array",
        Value::NullKeyword(_) => "null",
    }
}

/// The byte offset of the first array element or object member (anywhere in
/// `v`) that is not separated from the one before it by a comma.
fn missing_comma(text: &str, v: &Value) -> Option<usize> {
    let ranges: Vec<Range> = match v {
        Value::Object(o) => o.properties.iter().map(|p| p.range()).collect(),
        Value::Array(a) => a.elements.iter().map(|e| e.range()).collect(),
        _ => return None,
    };
    for w in ranges.windows(2) {
        let gap = text.get(w[0].end..w[1].start).unwrap_or(",");
        if !has_comma(gap) {
            return Some(w[1].start);
        }
    }
    match v {
        Value::Object(o) => o
            .properties
            .iter()
            .find_map(|p| missing_comma(text, &p.value)),
        Value::Array(a) => a.elements.iter().find_map(|e| missing_comma(text, e)),
        _ => None,
    }
}

/// Whether the text between two JSON values (whitespace, comments and
/// commas only) holds a comma outside its comments.
fn has_comma(gap: &str) -> bool {
    let mut rest = gap;
    while let Some(i) = rest.find([',', '/']) {
        let tail = &rest[i..];
        if tail.starts_with(',') {
            return true;
        }
        rest = if let Some(after) = tail.strip_prefix("//") {
            after.find('\n').map_or("", |j| &after[j..])
        } else if let Some(after) = tail.strip_prefix("/*") {
            after.find("*/").map_or("", |j| &after[j + 2..])
        } else {
            &tail[1..]
        };
    }
    false
}

/// The byte offset of the first character that is not whitespace or part
/// of a comment; `None` when there is none.
fn first_token(text: &str) -> Option<usize> {
    let mut rest = text;
    loop {
        let trimmed = rest.trim_start();
        let at = text.len() - trimmed.len();
        if let Some(after) = trimmed.strip_prefix("//") {
            rest = after.find('\n').map_or("", |i| &after[i..]);
        } else if let Some(after) = trimmed.strip_prefix("/*") {
            // An unterminated block comment is left to the JSON parser.
            rest = match after.find("*/") {
                Some(i) => &after[i + 2..],
                None => return Some(at),
            };
        } else if trimmed.is_empty() {
            return None;
        } else {
            return Some(at);
        }
    }
}

/// The byte offset of the first character JSON does not allow where it
/// stands, and the rule it breaks, skipping comments the way the JSON
/// scanner does:
/// - inside a string that is closed, a control character (U+0000 to
///   U+001F: a raw tab or line break), which JSON writes as an escape
///   (`\t`, `\n`, `\u000c`);
/// - between tokens, whitespace other than JSON's four (space, tab, line
///   feed, carriage return), such as a form feed or a no-break space.
fn stray_character(text: &str) -> Option<(usize, String)> {
    let mut chars = text.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        match c {
            '"' | '\'' => {
                while let Some((j, d)) = chars.next() {
                    match d {
                        '\\' => {
                            chars.next();
                        }
                        _ if d == c => break,
                        // An unclosed string runs to the end of the text.
                        '\u{0}'..='\u{1f}' if !closes(chars.clone(), c) => return None,
                        '\u{0}'..='\u{1f}' => {
                            let what = match d {
                                '\t' => "a tab".to_string(),
                                '\n' | '\r' => "a line break".to_string(),
                                _ => format!("the control character U+{:04X}", u32::from(d)),
                            };
                            let escape = match d {
                                '\t' => "\\t".to_string(),
                                '\n' => "\\n".to_string(),
                                '\r' => "\\r".to_string(),
                                _ => format!("\\u{:04x}", u32::from(d)),
                            };
                            let unclosed = if matches!(d, '\n' | '\r') {
                                " (or the string's closing quote is missing)"
                            } else {
                                ""
                            };
                            return Some((
                                j,
                                format!(
                                    "{what} inside a string; JSON strings hold no control \
                                     characters: write it as `{escape}`{unclosed}"
                                ),
                            ));
                        }
                        _ => {}
                    }
                }
            }
            '/' if chars.peek().map(|&(_, d)| d) == Some('/') => {
                for (_, d) in chars.by_ref() {
                    if d == '\n' {
                        break;
                    }
                }
            }
            '/' if chars.peek().map(|&(_, d)| d) == Some('*') => {
                chars.next();
                let mut star = false;
                for (_, d) in chars.by_ref() {
                    if star && d == '/' {
                        break;
                    }
                    star = d == '*';
                }
            }
            ' ' | '\t' | '\n' | '\r' => {}
            _ if c.is_whitespace() || c.is_control() => {
                let what = match c {
                    '\u{c}' => "a form feed (U+000C)".to_string(),
                    '\u{b}' => "a vertical tab (U+000B)".to_string(),
                    '\u{a0}' => "a no-break space (U+00A0)".to_string(),
                    _ => format!("the character U+{:04X}", u32::from(c)),
                };
                return Some((
                    i,
                    format!(
                        "{what} between values; JSON's whitespace is only spaces, tabs, \
                         line feeds and carriage returns"
                    ),
                ));
            }
            _ => {}
        }
    }
    None
}

/// Whether the string whose rest `chars` holds is closed by `quote`; an
/// unclosed string is left to the JSON parser, which reports it at its
/// opening quote.
fn closes(mut chars: impl Iterator<Item = (usize, char)>, quote: char) -> bool {
    while let Some((_, d)) = chars.next() {
        if d == '\\' {
            chars.next();
        } else if d == quote {
            return true;
        }
    }
    false
}

/// The byte offset of the first bracket nested deeper than [`MAX_DEPTH`],
/// skipping strings and comments the way the JSON scanner does. The JSON
/// parser recurses per level, so deep input is refused before parsing.
fn too_deep(text: &str) -> Option<usize> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            q @ (b'"' | b'\'') => {
                i += 1;
                while i < b.len() && b[i] != q {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                i += 2;
                while i + 1 < b.len() && !(b[i] == b'*' && b[i + 1] == b'/') {
                    i += 1;
                }
                i += 1;
            }
            b'[' | b'{' => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Some(i);
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_scan_skips_strings_and_comments() {
        assert_eq!(too_deep(&"[".repeat(64)), None);
        assert_eq!(too_deep(&"[".repeat(65)), Some(64));
        let s = format!(
            "\"{}\" // {}\n /* {} */",
            "[".repeat(100),
            "{".repeat(100),
            "[".repeat(100)
        );
        assert_eq!(too_deep(&s), None);
        assert_eq!(too_deep(r#"'\'[[[' ["#), None);
    }
}
