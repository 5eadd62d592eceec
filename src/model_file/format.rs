//! The block structure both formats share: the first line names the
//! format, then `::begin NAME` … `::end NAME` blocks and `#` comment lines
//! (`docs/MODEL_FILES.md#the-blocks`).

use std::path::Path;

use super::params::{parse_param_lines, ParamLine};
use super::{ModelKind, ModelParam, Note};
use crate::error::{Error, ErrorCode, Problem, Result};
use crate::io::names::hint;

/// A file's blocks, read and checked, before its GLSL is compiled.
#[derive(Debug)]
pub(super) struct Parsed {
    pub kind: ModelKind,
    pub name: String,
    pub summary: String,
    pub params: Vec<ModelParam>,
    pub shader: ShaderBlock,
    pub notes: Vec<Note>,
}

/// The shader block: the file's lines between `::begin shader` and
/// `::end shader`, one entry per file line (a `.brdf` comment line empty).
#[derive(Debug)]
pub(super) struct ShaderBlock {
    pub begin_line: usize,
    pub end_line: usize,
    pub lines: Vec<String>,
}

/// The blocks lightlab's format has.
const LIGHTLAB_BLOCKS: &[&str] = &["model", "parameters", "shader"];

/// A problem at `line:column` of `path`.
pub(super) fn at(
    code: ErrorCode,
    path: &Path,
    line: usize,
    column: usize,
    rule: impl Into<String>,
) -> Problem {
    Problem::new(code, rule)
        .file(path.display().to_string())
        .at(line, column)
}

/// The 1-based column of the first non-blank character of `raw`.
fn indent(raw: &str) -> usize {
    raw.chars().take_while(|c| c.is_whitespace()).count() + 1
}

/// An open block.
struct Open<'a> {
    name: &'a str,
    line: usize,
    lines: Vec<(usize, &'a str)>,
}

/// Reads the blocks of `text`.
pub(super) fn parse(text: &str, path: &Path) -> Result<Parsed> {
    let lines: Vec<&str> = text.lines().collect();
    let first = lines.first().copied().unwrap_or("");
    let mut words = first.split_whitespace();
    let kind = match (words.next(), words.next()) {
        (Some("analytic"), _) => ModelKind::Brdf,
        (Some("lightlab"), Some("model")) => ModelKind::Terms,
        (Some("bparam"), _) => {
            return Err(at(
                ErrorCode::ModelParseError,
                path,
                1,
                indent(first),
                "this is a BRDF Explorer parameter file (`bparam`): it holds slider values \
                 for another .brdf file, not a model; load that .brdf file instead",
            )
            .into())
        }
        _ => {
            return Err(at(
                ErrorCode::ModelParseError,
                path,
                1,
                indent(first),
                format!(
                    "a model file's first line names its format: `analytic` (a BRDF Explorer \
                     .brdf file) or `lightlab model` (lightlab's own); found `{}`",
                    first.trim()
                ),
            )
            .into())
        }
    };
    let brdf = kind == ModelKind::Brdf;
    let mut problems = Vec::new();
    let mut notes = Vec::new();
    let mut summary_comment: Option<String> = None;
    let mut seen_block = false;
    let mut open: Option<Open> = None;
    let mut blocks: Vec<Open> = Vec::new();
    for (i, &raw) in lines.iter().enumerate().skip(1) {
        let n = i + 1;
        let trimmed = raw.trim();
        let mut words = trimmed.split_whitespace();
        let head = words.next().unwrap_or("");
        let in_shader = open.as_ref().is_some_and(|o| o.name == "shader");
        if head == "::begin" {
            let Some(name) = words.next() else {
                problems.push(at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    indent(raw),
                    "`::begin` names its block, e.g. `::begin shader`",
                ));
                continue;
            };
            if let Some(o) = &open {
                problems.push(at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    indent(raw),
                    format!(
                        "`::begin {name}` inside the `{}` block opened at line {}; blocks do \
                         not nest: close it with `::end {}` first",
                        o.name, o.line, o.name
                    ),
                ));
                continue;
            }
            seen_block = true;
            if let Some(earlier) = blocks.iter().find(|b| b.name == name) {
                problems.push(at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    indent(raw),
                    format!(
                        "a second `{name}` block; the first is at line {}",
                        earlier.line
                    ),
                ));
            }
            if !brdf && !LIGHTLAB_BLOCKS.contains(&name) {
                problems.push(at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    indent(raw),
                    format!(
                        "no block `{name}` in a lightlab model file: the blocks are model, \
                         parameters and shader{}",
                        hint(name, LIGHTLAB_BLOCKS)
                    ),
                ));
            }
            open = Some(Open {
                name,
                line: n,
                lines: Vec::new(),
            });
            continue;
        }
        if head == "::end" {
            let name = words.next().unwrap_or("");
            match open.take() {
                Some(o) if o.name == name => blocks.push(o),
                Some(o) => {
                    problems.push(at(
                        ErrorCode::ModelParseError,
                        path,
                        n,
                        indent(raw),
                        format!(
                            "`::end {name}` does not close the `{}` block opened at line {}; \
                             write `::end {}`",
                            o.name, o.line, o.name
                        ),
                    ));
                    open = Some(o);
                }
                None => problems.push(at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    indent(raw),
                    format!("`::end {name}` with no block open"),
                )),
            }
            continue;
        }
        if in_shader {
            // BRDF Explorer drops every line starting with `#`, even in
            // the shader; lightlab's format keeps the GLSL verbatim.
            let line = if brdf && trimmed.starts_with('#') {
                ""
            } else {
                raw
            };
            if let Some(o) = open.as_mut() {
                o.lines.push((n, line));
            }
            continue;
        }
        if trimmed.is_empty() {
            continue;
        }
        if let Some(comment) = trimmed.strip_prefix('#') {
            if !seen_block && summary_comment.is_none() && !comment.trim().is_empty() {
                summary_comment = Some(comment.trim().to_string());
            }
            continue;
        }
        match open.as_mut() {
            Some(o) => o.lines.push((n, raw)),
            None if brdf => notes.push(Note {
                line: n,
                message: "text outside any block is ignored, as BRDF Explorer ignores it"
                    .to_string(),
            }),
            None => problems.push(at(
                ErrorCode::ModelParseError,
                path,
                n,
                indent(raw),
                "text outside any block: write it in a `::begin …` block, or start the line \
                 with `#` to make it a comment",
            )),
        }
    }
    if let Some(o) = open {
        problems.push(at(
            ErrorCode::ModelParseError,
            path,
            o.line,
            1,
            format!(
                "the `{}` block opened here has no `::end {}`",
                o.name, o.name
            ),
        ));
    }
    if !problems.is_empty() {
        return Err(Error { problems });
    }

    let mut name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut summary = summary_comment.unwrap_or_default();
    let mut params = Vec::new();
    let mut shader = None;
    let mut param_lines: Option<(usize, Vec<(usize, &str)>)> = None;
    for b in &blocks {
        match b.name {
            "model" if !brdf => match header(b, path) {
                Ok((n, s)) => {
                    name = n;
                    summary = s;
                }
                Err(e) => problems.extend(e.problems),
            },
            "parameters" => param_lines = Some((b.line, b.lines.clone())),
            "shader" => {
                let end_line = b.line + b.lines.len() + 1;
                shader = Some(ShaderBlock {
                    begin_line: b.line,
                    end_line,
                    lines: b.lines.iter().map(|(_, l)| l.to_string()).collect(),
                })
            }
            "isFunc" if brdf => notes.push(Note {
                line: b.line,
                message: "the `isFunc` block (BRDF Explorer's importance sampling) is \
                          ignored: lightlab does not sample the BRDF"
                    .to_string(),
            }),
            other => notes.push(Note {
                line: b.line,
                message: format!(
                    "the `{other}` block is ignored: BRDF Explorer's analytic BRDFs read only \
                     the parameters and shader blocks"
                ),
            }),
        }
    }
    if !brdf && !blocks.iter().any(|b| b.name == "model") {
        problems.push(at(
            ErrorCode::ModelParseError,
            path,
            1,
            1,
            "no `::begin model` block: a lightlab model file names its model there \
             (`name My model`, `summary one line`)",
        ));
    }
    if let Some((_, lines)) = &param_lines {
        let list: Vec<ParamLine> = lines
            .iter()
            .map(|&(n, raw)| ParamLine { line: n, raw })
            .collect();
        match parse_param_lines(&list, kind, path) {
            Ok(p) => params = p,
            Err(e) => problems.extend(e.problems),
        }
    }
    let Some(shader) = shader else {
        problems.push(at(
            ErrorCode::ModelParseError,
            path,
            lines.len().max(1),
            1,
            match kind {
                ModelKind::Brdf => {
                    "no `::begin shader` block: a .brdf file's GLSL, defining `vec3 BRDF(vec3 L, \
                     vec3 V, vec3 N, vec3 X, vec3 Y)`, goes between `::begin shader` and \
                     `::end shader`"
                }
                ModelKind::Terms => {
                    "no `::begin shader` block: a lightlab model file's GLSL, defining \
                     `vec3 diffuse_term(Local x)` and its kin, goes between `::begin shader` \
                     and `::end shader`"
                }
            },
        ));
        return Err(Error { problems });
    };
    if !problems.is_empty() {
        return Err(Error { problems });
    }
    notes.sort_by_key(|n| n.line);
    Ok(Parsed {
        kind,
        name,
        summary,
        params,
        shader,
        notes,
    })
}

/// The longest name and summary.
const MAX_NAME: usize = 64;
const MAX_SUMMARY: usize = 200;

/// lightlab's `::begin model` block: `name TEXT` (required) and
/// `summary TEXT`.
fn header(b: &Open, path: &Path) -> Result<(String, String)> {
    const KEYS: &[&str] = &["name", "summary"];
    let mut problems = Vec::new();
    // Each key's line and value, once given.
    type Given = Option<(usize, String)>;
    let (mut name, mut summary): (Given, Given) = (None, None);
    for &(n, raw) in &b.lines {
        let trimmed = raw.trim();
        let key = trimmed.split_whitespace().next().unwrap_or("");
        let value = trimmed[key.len()..].trim().to_string();
        let col = indent(raw);
        let value_col = col + key.chars().count() + 1;
        let slot = match key {
            "name" => &mut name,
            "summary" => &mut summary,
            other => {
                problems.push(
                    at(
                        ErrorCode::ModelParseError,
                        path,
                        n,
                        col,
                        format!(
                            "the model block holds `name` and `summary` lines{}",
                            hint(other, KEYS)
                        ),
                    )
                    .field(other.to_string()),
                );
                continue;
            }
        };
        if let Some((first, _)) = slot {
            problems.push(
                at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    col,
                    format!("given twice; the first is at line {first}"),
                )
                .field(key.to_string()),
            );
            continue;
        }
        let limit = if key == "name" { MAX_NAME } else { MAX_SUMMARY };
        if value.chars().count() > limit {
            problems.push(
                at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    value_col,
                    format!("at most {limit} characters"),
                )
                .field(key.to_string()),
            );
            continue;
        }
        if key == "name" && value.is_empty() {
            problems.push(
                at(
                    ErrorCode::ModelParseError,
                    path,
                    n,
                    col,
                    "the model's name follows `name`, e.g. `name My GGX`",
                )
                .field("name"),
            );
            continue;
        }
        *slot = Some((n, value));
    }
    if name.is_none() && problems.is_empty() {
        problems.push(
            at(
                ErrorCode::ModelParseError,
                path,
                b.line,
                1,
                "the model block names the model: add a line `name My model`",
            )
            .field("name"),
        );
    }
    if !problems.is_empty() {
        return Err(Error { problems });
    }
    Ok((
        name.map(|(_, v)| v).unwrap_or_default(),
        summary.map(|(_, v)| v).unwrap_or_default(),
    ))
}
