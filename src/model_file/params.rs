//! The parameter lines of both formats (`docs/MODEL_FILES.md#parameters`).
//!
//! - `.brdf`: `float NAME MIN MAX DEFAULT`, `bool NAME DEFAULT` (0 or 1),
//!   `color NAME R G B` (each 0..1), as BRDF Explorer reads them;
//! - lightlab's: `float NAME MIN MAX DEFAULT "doc"`, `int NAME MIN MAX
//!   DEFAULT "doc"`, `bool NAME DEFAULT "doc"` (true, false, 1 or 0),
//!   `colour NAME R G B "doc"` (each an integer 0..255, as in scene files;
//!   `color` is accepted too); the doc is optional.
//!
//! Either may end with a comment (`#` or `//`).

use std::path::Path;

use super::format::at;
use super::glsl_names::{is_identifier, reserved, BUILTIN_FUNCTIONS};
use super::{ModelKind, ModelParam, ModelValue, ParamType};
use crate::error::{Error, ErrorCode, Problem, Result};
use crate::io::names::hint;

/// The most parameters a model file declares.
pub const MAX_PARAMS: usize = 64;

/// The longest parameter name.
const MAX_NAME: usize = 64;

/// One line of the parameters block.
pub(super) struct ParamLine<'a> {
    pub line: usize,
    pub raw: &'a str,
}

/// A word of a line and its 1-based column.
#[derive(Clone, Copy)]
struct Word<'a> {
    col: usize,
    text: &'a str,
}

/// A line split into words, its doc string and where the line ends.
struct Words<'a> {
    words: Vec<Word<'a>>,
    doc: Option<(usize, &'a str)>,
    end_col: usize,
}

/// Splits `raw` into words up to a comment; a `"…"` string is the doc
/// and ends the words. Err: (column, rule).
fn split(raw: &str) -> std::result::Result<Words<'_>, (usize, String)> {
    let mut words = Vec::new();
    let mut doc = None;
    let chars: Vec<(usize, char)> = raw.char_indices().collect();
    let col_of = |i: usize| i + 1; // index into `chars`
    let mut i = 0;
    let mut end_col = chars.len() + 1;
    while i < chars.len() {
        let (b, c) = chars[i];
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        if c == '#' || raw[b..].starts_with("//") {
            end_col = col_of(i);
            break;
        }
        if c == '"' {
            let Some(close) = (i + 1..chars.len()).find(|&j| chars[j].1 == '"') else {
                return Err((col_of(i), "the doc string has no closing `\"`".to_string()));
            };
            let text = &raw[chars[i + 1].0.min(raw.len())..chars[close].0];
            doc = Some((col_of(i), text));
            let rest = &raw[chars[close].0 + 1..];
            let rest_trim = rest.trim_start();
            if !(rest_trim.is_empty() || rest_trim.starts_with('#') || rest_trim.starts_with("//"))
            {
                let skipped = rest.chars().count() - rest_trim.chars().count();
                return Err((
                    col_of(close + 1 + skipped),
                    "nothing may follow the doc string but a comment".to_string(),
                ));
            }
            end_col = col_of(close + 1);
            break;
        }
        let start = i;
        while i < chars.len() && !chars[i].1.is_whitespace() && chars[i].1 != '"' {
            i += 1;
        }
        let end = chars.get(i).map_or(raw.len(), |&(b, _)| b);
        words.push(Word {
            col: col_of(start),
            text: &raw[b..end],
        });
    }
    Ok(Words {
        words,
        doc,
        end_col,
    })
}

/// Reads every parameter line, checking each and the names across lines.
pub(super) fn parse_param_lines(
    lines: &[ParamLine],
    kind: ModelKind,
    path: &Path,
) -> Result<Vec<ModelParam>> {
    let mut problems = Vec::new();
    let mut params: Vec<ModelParam> = Vec::new();
    let mut count = 0;
    for l in lines {
        let trimmed = l.raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') || trimmed.starts_with("//") {
            continue;
        }
        count += 1;
        if count > MAX_PARAMS {
            problems.push(at(
                ErrorCode::ModelTooLarge,
                path,
                l.line,
                1,
                format!("at most {MAX_PARAMS} parameters; this is parameter {count}"),
            ));
            break;
        }
        match param_line(l, kind, path) {
            Ok(p) => {
                if let Some(first) = params.iter().find(|q| q.name == p.name) {
                    let col = name_column(l.raw);
                    problems.push(
                        at(
                            ErrorCode::ModelParameterError,
                            path,
                            l.line,
                            col,
                            format!(
                                "a second parameter `{}`; the first is declared at line {}",
                                p.name, first.line
                            ),
                        )
                        .field(p.name.clone()),
                    );
                } else {
                    params.push(p);
                }
            }
            Err(p) => problems.push(*p),
        }
    }
    if problems.is_empty() {
        Ok(params)
    } else {
        Err(Error { problems })
    }
}

/// The column of a line's second word (the name).
fn name_column(raw: &str) -> usize {
    split(raw)
        .ok()
        .and_then(|w| w.words.get(1).map(|w| w.col))
        .unwrap_or(1)
}

/// One parameter line.
fn param_line(
    l: &ParamLine,
    kind: ModelKind,
    path: &Path,
) -> std::result::Result<ModelParam, Box<Problem>> {
    let err = |col: usize, rule: String| -> Box<Problem> {
        Box::new(at(ErrorCode::ModelParameterError, path, l.line, col, rule))
    };
    let w = split(l.raw).map_err(|(col, rule)| err(col, rule))?;
    let brdf = kind == ModelKind::Brdf;
    let Some(&ty_word) = w.words.first() else {
        return Err(err(1, "a parameter line starts with its type".to_string()));
    };
    let types: &[&str] = match kind {
        ModelKind::Brdf => &["float", "bool", "color"],
        ModelKind::Terms => &["float", "int", "bool", "colour", "color"],
    };
    let ty = match (ty_word.text, kind) {
        ("float", _) => ParamType::Float,
        ("bool", _) => ParamType::Bool,
        ("color", _) | ("colour", ModelKind::Terms) => ParamType::Colour,
        ("int", ModelKind::Terms) => ParamType::Int,
        (other, _) => {
            let list = match kind {
                ModelKind::Brdf => "float, bool or color (BRDF Explorer's)",
                ModelKind::Terms => "float, int, bool or colour",
            };
            return Err(err(
                ty_word.col,
                format!(
                    "`{other}` is not a parameter type: a parameter line starts with \
                     {list}{}",
                    hint(other, types)
                ),
            ));
        }
    };
    let shape = match (ty, brdf) {
        (ParamType::Float, true) => "float NAME MIN MAX DEFAULT",
        (ParamType::Float, false) => "float NAME MIN MAX DEFAULT \"doc\"",
        (ParamType::Int, _) => "int NAME MIN MAX DEFAULT \"doc\"",
        (ParamType::Bool, true) => "bool NAME DEFAULT",
        (ParamType::Bool, false) => "bool NAME DEFAULT \"doc\"",
        (ParamType::Colour, true) => "color NAME R G B (each 0..1)",
        (ParamType::Colour, false) => "colour NAME R G B \"doc\" (each 0..255)",
    };
    let values = match ty {
        ParamType::Float | ParamType::Int | ParamType::Colour => 3,
        ParamType::Bool => 1,
    };
    let labels: &[&str] = match ty {
        ParamType::Float | ParamType::Int => &["NAME", "MIN", "MAX", "DEFAULT"],
        ParamType::Bool => &["NAME", "DEFAULT"],
        ParamType::Colour => &["NAME", "R", "G", "B"],
    };
    if w.words.len() < values + 2 {
        let missing = labels[w.words.len() - 1];
        return Err(err(w.end_col, format!("`{shape}`: {missing} is missing")));
    }
    if let Some(extra) = w.words.get(values + 2) {
        return Err(Box::new(
            at(
                ErrorCode::ModelParameterError,
                path,
                l.line,
                extra.col,
                format!("`{shape}` ends after its last value; a comment starts with `#`"),
            )
            .field(w.words[1].text.to_string())
            .value(extra.text.to_string()),
        ));
    }
    if let (true, Some((col, _))) = (brdf, w.doc) {
        return Err(err(
            col,
            "BRDF Explorer's parameter lines have no doc string; a comment starts with `#`"
                .to_string(),
        ));
    }
    let name_word = w.words[1];
    let name = name_word.text;
    let name_err = |rule: String| -> Box<Problem> {
        Box::new(
            at(
                ErrorCode::ModelParameterError,
                path,
                l.line,
                name_word.col,
                rule,
            )
            .field(name.to_string()),
        )
    };
    if !is_identifier(name) {
        return Err(name_err(
            "a parameter's name is a GLSL identifier: a letter or `_`, then letters, digits \
             and `_`"
                .to_string(),
        ));
    }
    if name.chars().count() > MAX_NAME {
        return Err(name_err(format!("at most {MAX_NAME} characters")));
    }
    if let Some(why) = reserved(name) {
        return Err(name_err(format!("`{name}` cannot name a parameter: {why}")));
    }
    if brdf {
        if BUILTIN_FUNCTIONS.contains(&name) {
            return Err(name_err(format!(
                "`{name}` is a GLSL built-in function; a parameter of that name would hide it"
            )));
        }
        if name == "main" || name.starts_with("lightlab_") {
            return Err(name_err(format!(
                "`{name}` is a name of lightlab's generated shader (`main` and names starting \
                 with `lightlab_`)"
            )));
        }
    }
    let field = |p: Problem| Box::new(p.field(name.to_string()));
    let number = |word: Word, what: &str| -> std::result::Result<f64, Box<Problem>> {
        let bad = |rule: String| {
            field(
                at(ErrorCode::ModelParameterError, path, l.line, word.col, rule)
                    .value(word.text.to_string()),
            )
        };
        let integer = ty == ParamType::Int || (ty == ParamType::Colour && !brdf);
        if integer {
            word.text
                .parse::<i32>()
                .map(f64::from)
                .map_err(|_| bad(format!("{what} is a whole number")))
        } else {
            match word.text.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(bad(format!("{what} is a finite number"))),
            }
        }
    };
    let doc = w.doc.map(|(_, d)| d.trim().to_string()).unwrap_or_default();
    match ty {
        ParamType::Float | ParamType::Int => {
            let (wmin, wmax, wdef) = (w.words[2], w.words[3], w.words[4]);
            let (min, max, default) = (
                number(wmin, "MIN")?,
                number(wmax, "MAX")?,
                number(wdef, "DEFAULT")?,
            );
            if min > max {
                return Err(field(
                    at(
                        ErrorCode::ModelParameterError,
                        path,
                        l.line,
                        wmin.col,
                        format!("MIN {min} is greater than MAX {max}"),
                    )
                    .value(wmin.text.to_string()),
                ));
            }
            if !(min..=max).contains(&default) {
                return Err(field(
                    at(
                        ErrorCode::ModelParameterError,
                        path,
                        l.line,
                        wdef.col,
                        format!("the default lies in MIN..=MAX: {min} ≤ {name} ≤ {max}"),
                    )
                    .value(wdef.text.to_string()),
                ));
            }
            let default = match ty {
                ParamType::Int => ModelValue::Int(default as i32),
                _ => ModelValue::Float(default as f32),
            };
            Ok(ModelParam {
                name: name.to_string(),
                ty,
                min,
                max,
                default,
                doc,
                line: l.line,
            })
        }
        ParamType::Bool => {
            let wdef = w.words[2];
            let value = match (wdef.text, brdf) {
                ("1", _) | ("true", false) => true,
                ("0", _) | ("false", false) => false,
                (other, _) => {
                    let rule = if brdf {
                        "a bool's default is 0 or 1"
                    } else {
                        "a bool's default is true, false, 1 or 0"
                    };
                    return Err(field(
                        at(ErrorCode::ModelParameterError, path, l.line, wdef.col, rule)
                            .value(other.to_string()),
                    ));
                }
            };
            Ok(ModelParam {
                name: name.to_string(),
                ty,
                min: 0.0,
                max: 1.0,
                default: ModelValue::Bool(value),
                doc,
                line: l.line,
            })
        }
        ParamType::Colour => {
            let mut c = [0f32; 3];
            for (k, ch) in ["R", "G", "B"].iter().enumerate() {
                let word = w.words[2 + k];
                let v = number(word, ch)?;
                let (top, rule) = if brdf {
                    (1.0, format!("{ch} lies in 0..=1"))
                } else {
                    (255.0, format!("{ch} is an integer 0..=255"))
                };
                if !(0.0..=top).contains(&v) {
                    return Err(field(
                        at(ErrorCode::ModelParameterError, path, l.line, word.col, rule)
                            .value(word.text.to_string()),
                    ));
                }
                c[k] = (v / top) as f32;
            }
            Ok(ModelParam {
                name: name.to_string(),
                ty,
                min: 0.0,
                max: 1.0,
                default: ModelValue::Colour(c),
                doc,
                line: l.line,
            })
        }
    }
}
