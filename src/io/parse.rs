//! Scene-file text to [`Scene`]: JSON with comments and trailing commas,
//! case-insensitive keys, every problem collected with its line and column.
//!
//! The parser checks what the JSON says (types, names, integers, colour
//! channels); the value rules are those of [`crate::scene::validate`], run on
//! the resolved scene and then placed back at the text they came from.

use std::collections::HashMap;

use glam::Vec3;
use jsonc_parser::ast::{self, ObjectPropName, Value};
use jsonc_parser::common::{Range, Ranged};
use jsonc_parser::errors::ParseErrorKind;
use jsonc_parser::{parse_to_ast, CollectOptions, ParseOptions};

use super::names;
use super::Missing;
use crate::error::{Error, ErrorCode, Problem, Result};
use crate::lighting::params::{Param, ParamKind, ParamValue};
use crate::scene::validate::{self, MAX_LIGHTS, MAX_OBJECTS};
use crate::scene::{defaults, Colour, LightSource, LightingModel, Object, Observer, Scene, Shape};

/// Largest scene text accepted, in bytes (1 MiB: the largest scene, 64
/// objects and 16 lights written out in full, is under 64 KiB; the bound
/// keeps the memory a hostile file can make the reader use small).
pub const MAX_BYTES: usize = 1024 * 1024;
/// Deepest nesting of arrays and objects accepted.
pub const MAX_DEPTH: usize = 64;
/// Most problems reported for one file: the first ones in the text; the
/// last one reported says how many more were left out.
pub const MAX_PROBLEMS: usize = 100;
/// Most problems collected before sorting (bounds the memory a hostile
/// file can make the reader use).
const COLLECT_LIMIT: usize = 10 * MAX_PROBLEMS;

/// The top-level keys, as spelled in the SPEC.
pub const TOP_KEYS: &[&str] = &[
    "Height",
    "Width",
    "Depth",
    "LightingModel",
    "ShadingModel",
    "Room",
    "Object",
    "LightSource",
    "Observer",
];
/// The keys of an object: its shape and place, every material parameter
/// ([`Param::ALL`]) and the tessellation's `detail`.
pub const OBJECT_KEYS: &[&str] = &object_keys();

const fn object_keys() -> [&'static str; Param::ALL.len() + 4] {
    let mut keys = [""; Param::ALL.len() + 4];
    keys[0] = "type";
    keys[1] = "position";
    keys[2] = "size";
    let mut i = 0;
    while i < Param::ALL.len() {
        keys[3 + i] = Param::ALL[i].key();
        i += 1;
    }
    keys[Param::ALL.len() + 3] = "detail";
    keys
}
/// The keys of a light.
pub const LIGHT_KEYS: &[&str] = &[
    "type",
    "position",
    "direction",
    "light_colour",
    "intensity",
    "angle",
    "falloff",
];
/// The keys of the observer.
pub const OBSERVER_KEYS: &[&str] = &["position", "direction", "fov"];

/// The top-level keys that are asked for (or need `--defaults`) when missing.
pub const ASKED_KEYS: &[&str] = &["Height", "Width", "Depth", "ShadingModel", "LightingModel"];

pub(crate) fn parse(text: &str, file: Option<&str>, missing: Missing) -> Result<Scene> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut cx = Ctx::new(text, file);
    if text.len() > MAX_BYTES {
        return Err(cx.fatal(
            ErrorCode::InvalidFileType,
            format!("larger than {} MiB; not a scene file", MAX_BYTES >> 20),
        ));
    }
    if text.contains('\0') {
        return Err(cx.fatal(
            ErrorCode::InvalidFileType,
            "binary data (NUL bytes); a scene file is JSON text".into(),
        ));
    }
    if text.trim().is_empty() {
        return Err(cx.fatal(ErrorCode::FileEmpty, "the file is empty".into()));
    }
    match first_token(text) {
        None => return Err(cx.fatal(ErrorCode::FileEmpty, "the file holds only comments".into())),
        Some(at) if !text[at..].starts_with('{') => return Err(cx.not_a_scene(at)),
        Some(_) => {}
    }
    if let Some(at) = too_deep(text) {
        return Err(cx.parse_error(
            at,
            format!("arrays and objects nested deeper than {MAX_DEPTH} levels"),
        ));
    }
    let parsed = match parse_to_ast(text, &CollectOptions::default(), &ParseOptions::default()) {
        Ok(p) => p,
        Err(e) => {
            let kind = e.kind();
            let start = e.range().start;
            return Err(match kind {
                ParseErrorKind::UnterminatedObject | ParseErrorKind::UnterminatedArray => {
                    // Reported where the text ends, naming the opening bracket.
                    let (line, col) = cx.loc(start);
                    let open = text.get(start..).and_then(|t| t.chars().next());
                    let open = open.unwrap_or('{');
                    cx.parse_error(
                        text.trim_end().len(),
                        format!(
                            "malformed JSON: {kind}: the `{open}` at line {line}, column {col} is never closed"
                        ),
                    )
                }
                _ => cx.parse_error(start, format!("malformed JSON: {kind}")),
            });
        }
    };
    let Some(root) = parsed.value else {
        return Err(cx.fatal(ErrorCode::FileEmpty, "the file holds only comments".into()));
    };
    // The JSON parser lets a missing comma between two members pass; JSON
    // (and so a scene file) needs it.
    if let Some(at) = missing_comma(text, &root) {
        return Err(cx.parse_error(
            at,
            "malformed JSON: expected a comma before this member".into(),
        ));
    }
    let Value::Object(root) = &root else {
        let mut p = Problem::new(
            ErrorCode::InvalidFileType,
            format!(
                "a scene file is a JSON object {{ ... }}, not {}",
                kind_of(&root)
            ),
        );
        p = p.value(cx.src(root.range()));
        cx.push(p, Some(root.start()));
        return Err(Error {
            problems: cx.problems,
        });
    };
    let scene = cx.scene(root, missing);
    cx.finish(scene)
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

fn kind_of(v: &Value) -> &'static str {
    match v {
        Value::StringLit(_) => "a string",
        Value::NumberLit(_) => "a number",
        Value::BooleanLit(_) => "a boolean",
        Value::Object(_) => "an object",
        Value::Array(_) => "an array",
        Value::NullKeyword(_) => "null",
    }
}

/// Whether two field paths name the same field or one contains the other.
fn related(a: &str, b: &str) -> bool {
    let inside = |long: &str, short: &str| {
        long.len() > short.len()
            && long.starts_with(short)
            && matches!(long.as_bytes()[short.len()], b'.' | b'[')
    };
    a == b || inside(a, b) || inside(b, a)
}

/// `path` with its last component (`.key` or `[i]`) removed.
fn parent(path: &str) -> Option<&str> {
    let cut = path.rfind(['.', '['])?;
    Some(&path[..cut])
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// Shortens `s` to at most `max` characters, collapsing whitespace runs.
fn shorten(s: &str, max: usize) -> String {
    let mut out = String::new();
    let mut n = 0;
    let mut last_space = false;
    for c in s.chars() {
        let c = if c.is_whitespace() { ' ' } else { c };
        if c == ' ' && last_space {
            continue;
        }
        last_space = c == ' ';
        if n == max {
            out.push('…');
            break;
        }
        out.push(c);
        n += 1;
    }
    out
}

type Fields<'b, 'a> = HashMap<&'static str, &'b Value<'a>>;

struct Ctx<'t> {
    text: &'t str,
    file: Option<String>,
    line_starts: Vec<usize>,
    problems: Vec<Problem>,
    /// Where each field's value was written.
    sites: HashMap<String, Range>,
    /// Fields already reported; the value rules skip them.
    errored: Vec<String>,
    /// Problems found beyond [`COLLECT_LIMIT`], counted only.
    dropped: usize,
}

impl<'t> Ctx<'t> {
    fn new(text: &'t str, file: Option<&str>) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Ctx {
            text,
            file: file.map(str::to_string),
            line_starts,
            problems: Vec::new(),
            sites: HashMap::new(),
            errored: Vec::new(),
            dropped: 0,
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    fn loc(&self, byte: usize) -> (usize, usize) {
        let byte = byte.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= byte).max(1);
        let start = self.line_starts[line - 1];
        let col = match self.text.get(start..byte) {
            Some(s) => s.chars().count(),
            None => byte - start,
        };
        (line, col + 1)
    }

    fn src(&self, r: Range) -> String {
        shorten(self.text.get(r.start..r.end).unwrap_or(""), 80)
    }

    fn push(&mut self, mut p: Problem, at: Option<usize>) {
        if self.problems.len() >= COLLECT_LIMIT {
            self.dropped += 1;
            return;
        }
        if let Some(f) = &self.file {
            p = p.file(f.clone());
        }
        if let Some(b) = at {
            let (l, c) = self.loc(b);
            p = p.at(l, c);
        }
        self.problems.push(p);
    }

    /// A problem about the whole text.
    fn fatal(&mut self, code: ErrorCode, rule: String) -> Error {
        self.push(Problem::new(code, rule), None);
        Error {
            problems: std::mem::take(&mut self.problems),
        }
    }

    /// The source line holding byte `at`, for display: control characters
    /// (tabs) shown as spaces so columns still count characters, and a long
    /// line cut to a window around `at`, marked with `…`.
    fn line_of(&self, at: usize) -> String {
        const BEFORE: usize = 60;
        const WIDTH: usize = 120;
        let (line, col) = self.loc(at);
        let start = self.line_starts[line - 1];
        let end = self.text[start..]
            .find('\n')
            .map_or(self.text.len(), |i| start + i);
        let chars: Vec<char> = self.text[start..end]
            .trim_end()
            .chars()
            .map(|c| if c.is_control() { ' ' } else { c })
            .collect();
        let from = (col - 1).saturating_sub(BEFORE).min(chars.len());
        let to = (from + WIDTH).min(chars.len());
        let mut out = String::new();
        if from > 0 {
            out.push('…');
        }
        out.extend(&chars[from..to]);
        if to < chars.len() {
            out.push('…');
        }
        out
    }

    fn parse_error(&mut self, at: usize, rule: String) -> Error {
        let mut p = Problem::new(ErrorCode::ParseError, rule);
        p.snippet = Some(self.line_of(at));
        self.push(p, Some(at));
        Error {
            problems: std::mem::take(&mut self.problems),
        }
    }

    /// INVALID_FILE_TYPE for a text whose first token (at byte `at`) does
    /// not open a JSON object: not a scene file at all.
    fn not_a_scene(&mut self, at: usize) -> Error {
        let what = match self.text[at..].chars().next() {
            Some('[') => "a JSON array",
            Some('"' | '\'') => "a string",
            Some('-' | '0'..='9') => "a number",
            _ if self.text[at..].starts_with("true") || self.text[at..].starts_with("false") => {
                "a boolean"
            }
            _ if self.text[at..].starts_with("null") => "null",
            _ => "something that is not JSON",
        };
        let mut p = Problem::new(
            ErrorCode::InvalidFileType,
            format!("not a scene file: a scene file is a JSON object, starting with `{{`; this starts with {what}"),
        );
        p.snippet = Some(self.line_of(at));
        self.push(p, Some(at));
        Error {
            problems: std::mem::take(&mut self.problems),
        }
    }

    /// Reports a problem at `at` and marks `field` as reported.
    fn report(
        &mut self,
        code: ErrorCode,
        at: Range,
        field: &str,
        value: Option<String>,
        rule: String,
    ) {
        let mut p = Problem::new(code, rule).field(field);
        if let Some(v) = value {
            p = p.value(v);
        }
        self.push(p, Some(at.start));
        self.errored.push(field.to_string());
    }

    fn mismatch(&mut self, v: &Value, path: &str, want: &str) {
        let value = self.src(v.range());
        self.report(
            ErrorCode::TypeMismatch,
            v.range(),
            path,
            Some(value),
            format!("expected {want}, not {}", kind_of(v)),
        );
    }

    /// The known keys of `obj`, matched case-insensitively; unknown and
    /// repeated keys are reported as UNKNOWN_FIELD.
    fn fields<'b, 'a>(
        &mut self,
        obj: &'b ast::Object<'a>,
        prefix: &str,
        known: &[&'static str],
    ) -> Fields<'b, 'a> {
        let mut out: Fields<'b, 'a> = HashMap::new();
        let mut first: HashMap<&'static str, usize> = HashMap::new();
        for prop in &obj.properties {
            let name = match &prop.name {
                ObjectPropName::String(s) => s.value.as_ref(),
                ObjectPropName::Word(w) => w.value,
            };
            let at = prop.name.range();
            match known.iter().find(|k| k.eq_ignore_ascii_case(name)) {
                Some(&key) => {
                    let path = join(prefix, key);
                    if let Some(&prev) = first.get(key) {
                        let (line, col) = self.loc(prev);
                        let mut p = Problem::new(
                            ErrorCode::UnknownField,
                            format!(
                                "duplicate key: `{key}` is already given at line {line}, column {col} (keys match case-insensitively); give each key once"
                            ),
                        )
                        .field(path);
                        p = p.value(shorten(name, 80));
                        self.push(p, Some(at.start));
                    } else {
                        first.insert(key, at.start);
                        self.sites.insert(path, prop.value.range());
                        out.insert(key, &prop.value);
                    }
                }
                None => {
                    let hint = names::hint(name, known);
                    let rule = if hint.is_empty() {
                        format!("unknown key; the keys here are {}", known.join(", "))
                    } else {
                        format!("unknown key{hint}")
                    };
                    let p = Problem::new(ErrorCode::UnknownField, rule)
                        .field(join(prefix, &shorten(name, 80)))
                        .value(self.src(prop.value.range()));
                    self.push(p, Some(at.start));
                }
            }
        }
        out
    }

    /// A number's text, or a TYPE_MISMATCH.
    fn number<'a>(&mut self, v: &Value<'a>, path: &str) -> Option<&'a str> {
        match v {
            Value::NumberLit(n) => Some(n.value),
            _ => {
                self.mismatch(v, path, "a number");
                None
            }
        }
    }

    /// A number as the nearest f32 (parsed directly, so a shortest
    /// round-trip rendering of an f32 reads back as the identical value).
    /// Range rules come later, from the validator.
    fn float(&mut self, v: &Value, path: &str) -> Option<f32> {
        let text = self.number(v, path)?;
        match text.parse::<f32>() {
            Ok(x) => Some(x),
            Err(_) => {
                self.mismatch(v, path, "a valid number");
                None
            }
        }
    }

    /// A non-negative integer ≤ u32::MAX; out-of-range values are reported
    /// as COEFFICIENT_TOO_LOW / COEFFICIENT_TOO_HIGH with `rule`, fractions
    /// as TYPE_MISMATCH.
    fn integer(&mut self, v: &Value, path: &str, rule: &str) -> Option<u32> {
        let text = self.number(v, path)?;
        let x: f64 = text.parse().unwrap_or(f64::NAN);
        let value = Some(self.src(v.range()));
        if x < 0.0 {
            self.report(
                ErrorCode::CoefficientTooLow,
                v.range(),
                path,
                value,
                rule.into(),
            );
            None
        } else if x > u32::MAX as f64 {
            self.report(
                ErrorCode::CoefficientTooHigh,
                v.range(),
                path,
                value,
                rule.into(),
            );
            None
        } else if x.fract() != 0.0 || x.is_nan() {
            self.report(
                ErrorCode::TypeMismatch,
                v.range(),
                path,
                value,
                format!("expected an integer, not a fraction ({rule})"),
            );
            None
        } else {
            Some(x as u32)
        }
    }

    /// Exactly three elements, or a TYPE_MISMATCH.
    fn triple<'b, 'a>(
        &mut self,
        v: &'b Value<'a>,
        path: &str,
        want: &str,
    ) -> Option<[&'b Value<'a>; 3]> {
        match v {
            Value::Array(a) if a.elements.len() == 3 => {
                Some([&a.elements[0], &a.elements[1], &a.elements[2]])
            }
            Value::Array(a) => {
                let value = self.src(v.range());
                self.report(
                    ErrorCode::TypeMismatch,
                    v.range(),
                    path,
                    Some(value),
                    format!("expected {want}, not {} elements", a.elements.len()),
                );
                None
            }
            _ => {
                self.mismatch(v, path, want);
                None
            }
        }
    }

    fn vec3(&mut self, v: &Value, path: &str) -> Option<Vec3> {
        let els = self.triple(v, path, "an [x, y, z] array of three numbers")?;
        let mut out = [0.0f32; 3];
        let mut ok = true;
        for (i, e) in els.iter().enumerate() {
            match self.float(e, &format!("{path}[{i}]")) {
                Some(x) => out[i] = x,
                None => ok = false,
            }
        }
        if !ok {
            self.errored.push(path.to_string());
        }
        ok.then(|| Vec3::from(out))
    }

    fn colour(&mut self, v: &Value, path: &str) -> Option<Colour> {
        let els = self.triple(v, path, "an [r, g, b] array of three integers 0..=255")?;
        let mut out = [0u8; 3];
        let mut ok = true;
        let channels = [
            (ErrorCode::InvalidR, "r"),
            (ErrorCode::InvalidG, "g"),
            (ErrorCode::InvalidB, "b"),
        ];
        for (i, (e, (code, ch))) in els.iter().zip(channels).enumerate() {
            let Value::NumberLit(n) = e else {
                // A string (or anything else) where a number belongs.
                ok = false;
                self.mismatch(e, &format!("{path}[{i}]"), "an integer 0..=255");
                continue;
            };
            let x = n.value.parse::<f64>().unwrap_or(f64::NAN);
            if (0.0..=255.0).contains(&x) && x.fract() == 0.0 {
                out[i] = x as u8;
            } else {
                ok = false;
                let value = self.src(e.range());
                self.report(
                    code,
                    e.range(),
                    path,
                    Some(value),
                    format!("{ch} must be an integer 0..=255"),
                );
            }
        }
        ok.then(|| Colour::new(out[0], out[1], out[2]))
    }

    fn string<'b>(&mut self, v: &'b Value, path: &str) -> Option<&'b str> {
        match v {
            Value::StringLit(s) => Some(s.value.as_ref()),
            _ => {
                self.mismatch(v, path, "a string");
                None
            }
        }
    }

    /// A name from a fixed set, matched by `parse`; otherwise `code` with a
    /// "did you mean" hint.
    fn name<T>(
        &mut self,
        v: &Value,
        path: &str,
        parse: fn(&str) -> Option<T>,
        candidates: &[&str],
        code: ErrorCode,
    ) -> Option<T> {
        let s = self.string(v, path)?;
        if let Some(x) = parse(s) {
            return Some(x);
        }
        let rule = names::name_rule(s, candidates, candidates);
        let value = self.src(v.range());
        self.report(code, v.range(), path, Some(value), rule);
        None
    }

    /// The elements of a list key that also accepts a single object; more
    /// than `max` are reported (TOO_MANY_ENTRIES) and only the first `max`
    /// read. `None` when the value is neither an array nor an object.
    fn entries<'b, 'a>(
        &mut self,
        v: &'b Value<'a>,
        key: &str,
        max: usize,
    ) -> Option<Vec<&'b Value<'a>>> {
        match v {
            Value::Array(a) => {
                if a.elements.len() > max {
                    // Not marked as reported: the first `max` entries are
                    // still checked by the value rules.
                    let p = Problem::new(
                        ErrorCode::TooManyEntries,
                        format!(
                            "{key} takes at most {max} entries; only the first {max} were checked"
                        ),
                    )
                    .field(key)
                    .value(format!("{} entries", a.elements.len()));
                    self.push(p, Some(v.start()));
                }
                Some(a.elements.iter().take(max).collect())
            }
            Value::Object(_) => Some(vec![v]),
            _ => {
                self.mismatch(v, key, "an array of objects, or one object");
                None
            }
        }
    }

    fn scene(&mut self, root: &ast::Object, missing: Missing) -> Scene {
        let f = self.fields(root, "", TOP_KEYS);
        let d = defaults::ROOM_EXTENT;
        let height = self.asked(&f, "Height", missing, |cx, v| cx.float(v, "Height"));
        let width = self.asked(&f, "Width", missing, |cx, v| cx.float(v, "Width"));
        let depth = self.asked(&f, "Depth", missing, |cx, v| cx.float(v, "Depth"));
        let lighting = self.asked(&f, "LightingModel", missing, |cx, v| {
            cx.name(
                v,
                "LightingModel",
                names::lighting,
                &LightingModel::ALL.map(LightingModel::title),
                ErrorCode::InvalidLightingModel,
            )
        });
        let shading = self.asked(&f, "ShadingModel", missing, |cx, v| {
            cx.name(
                v,
                "ShadingModel",
                names::shading,
                names::SHADING_NAMES,
                ErrorCode::InvalidShadingModel,
            )
        });
        let room_flag = match f.get("Room") {
            Some(Value::BooleanLit(b)) => b.value,
            Some(v) => {
                self.mismatch(v, "Room", "true or false");
                true
            }
            None => true,
        };
        let room = Vec3::new(width.unwrap_or(d), height.unwrap_or(d), depth.unwrap_or(d));
        // Defaults that depend on the room (positions, directions) are taken
        // from the valid extents, so an invalid extent is reported once, at
        // the extent, and not again at every defaulted position.
        let base = room.to_array().map(|v| {
            if v > 0.0 && v <= validate::MAX_EXTENT {
                v
            } else {
                d
            }
        });
        let base = Vec3::from(base);

        let objects = match f.get("Object") {
            None => vec![defaults::object(Shape::Sphere, base)],
            Some(v) => match self.entries(v, "Object", MAX_OBJECTS) {
                Some(list) => list
                    .into_iter()
                    .enumerate()
                    .map(|(i, e)| self.object(e, i, base))
                    .collect(),
                None => vec![defaults::object(Shape::Sphere, base)],
            },
        };
        let lights = match f.get("LightSource") {
            None => vec![defaults::light(crate::scene::LightType::Point, base)],
            Some(v) => match self.entries(v, "LightSource", MAX_LIGHTS) {
                Some(list) => list
                    .into_iter()
                    .enumerate()
                    .map(|(i, e)| self.light(e, i, base))
                    .collect(),
                None => vec![defaults::light(crate::scene::LightType::Point, base)],
            },
        };
        let observer = match f.get("Observer") {
            None => defaults::observer(base),
            Some(v) => self.observer(v, base),
        };
        Scene {
            width: room.x,
            height: room.y,
            depth: room.z,
            lighting: lighting.unwrap_or_default(),
            shading: shading.unwrap_or_default(),
            room: room_flag,
            objects,
            lights,
            observer,
        }
    }

    /// A top-level key whose absence is asked about (SPEC §7).
    fn asked<T>(
        &mut self,
        f: &Fields,
        key: &'static str,
        missing: Missing,
        read: impl FnOnce(&mut Self, &Value) -> Option<T>,
    ) -> Option<T> {
        match f.get(key) {
            Some(v) => read(self, v),
            None => {
                if missing == Missing::Refuse {
                    let default = super::asked_default(key);
                    let p = Problem::new(
                        ErrorCode::MissingField,
                        format!(
                            "missing; run with --defaults (or answer yes when asked) to use the default {default}"
                        ),
                    )
                    .field(key);
                    self.push(p, None);
                }
                None
            }
        }
    }

    fn object(&mut self, v: &Value, i: usize, room: Vec3) -> Object {
        let path = format!("Object[{i}]");
        let mut placeholder = defaults::object(Shape::Sphere, room);
        placeholder.position = Vec3::NAN;
        let Value::Object(obj) = v else {
            self.mismatch(v, &path, "an object");
            return placeholder;
        };
        self.sites.insert(path.clone(), v.range());
        let f = self.fields(obj, &path, OBJECT_KEYS);
        let p = |k: &str| format!("{path}.{k}");
        let shape = match f.get("type") {
            Some(t) => self.name(
                t,
                &p("type"),
                names::shape,
                names::SHAPE_NAMES,
                ErrorCode::InvalidShape,
            ),
            None => {
                self.report(
                    ErrorCode::MissingField,
                    v.range(),
                    &p("type"),
                    None,
                    format!(
                        "every object needs a `type`: one of {}",
                        names::SHAPE_NAMES.join(", ")
                    ),
                );
                None
            }
        };
        if shape.is_none() {
            // The detail range depends on the shape.
            self.errored.push(p("detail"));
        }
        let mut o = defaults::object(shape.unwrap_or(Shape::Sphere), room);
        if let Some(x) = f.get("position") {
            o.position = self.vec3(x, &p("position")).unwrap_or(Vec3::NAN);
        }
        if let Some(x) = f.get("size") {
            o.size = self.float(x, &p("size")).unwrap_or(o.size);
        }
        // The material parameters (`docs/MODELS.md#parameters`), each read
        // by its kind; ranges are checked with the rest of the scene.
        for param in Param::ALL {
            let spec = param.spec();
            let Some(x) = f.get(spec.key) else {
                continue;
            };
            let path = p(spec.key);
            let value = match spec.kind {
                ParamKind::Colour => self
                    .colour(x, &path)
                    .map(|c| ParamValue::Colour(c.to_array())),
                ParamKind::Number => self.float(x, &path).map(ParamValue::Number),
                ParamKind::Integer => self
                    .integer(x, &path, &spec.rule())
                    .map(ParamValue::Integer),
            };
            if let Some(v) = value {
                o.material.set(param, v);
            }
        }
        if let Some(x) = f.get("detail") {
            let s = o.shape;
            let rule = format!(
                "{} ≤ detail ≤ {} for a {}, integer",
                s.min_detail(),
                s.max_detail(),
                s.name()
            );
            o.detail = self.integer(x, &p("detail"), &rule);
        }
        o
    }

    fn light(&mut self, v: &Value, i: usize, room: Vec3) -> LightSource {
        use crate::scene::LightType;
        let path = format!("LightSource[{i}]");
        let mut placeholder = defaults::light(LightType::Point, room);
        placeholder.position = Vec3::NAN;
        let Value::Object(obj) = v else {
            self.mismatch(v, &path, "an object");
            return placeholder;
        };
        self.sites.insert(path.clone(), v.range());
        let f = self.fields(obj, &path, LIGHT_KEYS);
        let p = |k: &str| format!("{path}.{k}");
        let kind = match f.get("type") {
            Some(t) => self.name(
                t,
                &p("type"),
                names::light_type,
                names::LIGHT_TYPE_NAMES,
                ErrorCode::InvalidLightType,
            ),
            None => {
                self.report(
                    ErrorCode::MissingField,
                    v.range(),
                    &p("type"),
                    None,
                    "every light needs a `type`: one of point, spotlight, directional, ambient"
                        .into(),
                );
                None
            }
        };
        let mut l = defaults::light(kind.unwrap_or(LightType::Point), room);
        let mut direction_from = l.position;
        if kind.is_none() {
            // The position rules depend on the type.
            l.position = Vec3::NAN;
            self.errored.push(p("position"));
        }
        if let Some(x) = f.get("position") {
            match self.vec3(x, &p("position")) {
                Some(pos) => {
                    if kind.is_some() {
                        l.position = pos;
                    }
                    if pos.is_finite() {
                        direction_from = pos;
                    }
                }
                None => l.position = Vec3::NAN,
            }
        }
        l.direction = match f.get("direction") {
            Some(x) => self
                .vec3(x, &p("direction"))
                .unwrap_or_else(|| defaults::light_direction(room, direction_from)),
            None => defaults::light_direction(room, direction_from),
        };
        if let Some(x) = f.get("light_colour") {
            l.colour = self.colour(x, &p("light_colour")).unwrap_or(l.colour);
        }
        if let Some(x) = f.get("intensity") {
            let path = p("intensity");
            let got = match x {
                Value::NumberLit(_) => self.float(x, &path).map(Vec3::splat),
                Value::Array(_) => {
                    let want = "a number, or an [r, g, b] array of three numbers";
                    match self.triple(x, &path, want) {
                        Some(_) => self.vec3(x, &path),
                        None => None,
                    }
                }
                _ => {
                    self.mismatch(x, &path, "a number, or an [r, g, b] array of three numbers");
                    None
                }
            };
            l.intensity = got.unwrap_or(l.intensity);
        }
        if let Some(x) = f.get("angle") {
            l.angle = self.float(x, &p("angle")).unwrap_or(l.angle);
        }
        if let Some(x) = f.get("falloff") {
            l.falloff = self
                .name(
                    x,
                    &p("falloff"),
                    names::falloff,
                    names::FALLOFF_NAMES,
                    ErrorCode::InvalidLightType,
                )
                .unwrap_or(l.falloff);
        }
        l
    }

    fn observer(&mut self, v: &Value, room: Vec3) -> Observer {
        let mut o = defaults::observer(room);
        let v = match v {
            Value::Array(a) => {
                match a.elements.len() {
                    0 => {
                        self.report(
                            ErrorCode::MissingField,
                            v.range(),
                            "Observer",
                            Some("[]".into()),
                            "exactly one observer (leave the key out for the default)".into(),
                        );
                        return o;
                    }
                    1 => {}
                    n => {
                        // The first is still read and checked.
                        let p = Problem::new(
                            ErrorCode::TooManyEntries,
                            "exactly one observer; only the first was checked",
                        )
                        .field("Observer")
                        .value(format!("{n} entries"));
                        self.push(p, Some(v.start()));
                    }
                }
                &a.elements[0]
            }
            _ => v,
        };
        let Value::Object(obj) = v else {
            self.mismatch(v, "Observer", "an object");
            return o;
        };
        self.sites.insert("Observer".into(), v.range());
        let f = self.fields(obj, "Observer", OBSERVER_KEYS);
        // Without a direction the observer looks at the point the default
        // observer looks at, from wherever it stands.
        let target = o.position + o.direction;
        if let Some(x) = f.get("position") {
            o.position = self.vec3(x, "Observer.position").unwrap_or(Vec3::NAN);
            if o.position.is_finite() && o.position != target {
                o.direction = target - o.position;
            }
        }
        if let Some(x) = f.get("direction") {
            o.direction = self.vec3(x, "Observer.direction").unwrap_or(o.direction);
        }
        if let Some(x) = f.get("fov") {
            o.fov = self.float(x, "Observer.fov").unwrap_or(o.fov);
        }
        o
    }

    /// Runs the value rules, places their problems in the text, and returns
    /// the scene or every problem found, in the order of the text.
    fn finish(mut self, scene: Scene) -> Result<Scene> {
        for p in validate::problems(&scene) {
            let field = p.field.clone().unwrap_or_default();
            if self.errored.iter().any(|e| related(e, &field)) {
                continue;
            }
            let mut p = p;
            let mut path = Some(field.as_str());
            let mut exact = true;
            let mut at = None;
            while let Some(f) = path {
                if let Some(r) = self.sites.get(f) {
                    at = Some(*r);
                    break;
                }
                path = parent(f);
                exact = false;
            }
            if let (Some(r), true) = (at, exact) {
                p.value = Some(self.src(r));
            }
            self.push(p, at.map(|r| r.start));
        }
        if self.problems.is_empty() {
            return Ok(scene);
        }
        let total = self.problems.len() + self.dropped;
        let mut problems = self.problems;
        problems.sort_by_key(|p| (p.line.is_none(), p.line, p.column));
        problems.truncate(MAX_PROBLEMS);
        if total > MAX_PROBLEMS {
            if let Some(last) = problems.last_mut() {
                let more = total - MAX_PROBLEMS;
                last.rule
                    .push_str(&format!(" ({more} more problems in this file not shown)"));
            }
        }
        Err(Error { problems })
    }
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

    #[test]
    fn paths() {
        assert!(related("Object[0]", "Object[0].position"));
        assert!(related("Object[0].position", "Object[0].position"));
        assert!(!related("Object[1]", "Object[10].position"));
        assert_eq!(parent("Object[0].position"), Some("Object[0]"));
        assert_eq!(parent("Object[0]"), Some("Object"));
        assert_eq!(parent("Object"), None);
    }

    #[test]
    fn line_and_column() {
        let cx = Ctx::new("ab\nçd\n", None);
        assert_eq!(cx.loc(0), (1, 1));
        assert_eq!(cx.loc(3), (2, 1));
        assert_eq!(cx.loc(5), (2, 2));
        assert_eq!(cx.loc(7), (3, 1));
    }
}
