//! The two shading languages the models' code is written for: GLSL as
//! written, and WGSL by rewriting the declarations of the GLSL subset of
//! [`crate::lighting::shader`].
//!
//! The rewrite works line by line:
//! - `struct S {` fields `TYPE name; // …` become `name: T, // …`, and the
//!   closing `};` becomes `}`;
//! - `const TYPE NAME = v;` becomes `const NAME: T = v;`;
//! - a function `TYPE f(TYPE a, TYPE b) {` becomes `fn f(a: T, b: T) -> T {`;
//! - a statement `TYPE name = e;` becomes `let name = e;`;
//! - in code (not comments) the constructors `vec3(`, `float(` and `int(`
//!   become `vec3f(`, `f32(` and `i32(`, and `inversesqrt(` `inverseSqrt(`.

/// A shading language.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Language {
    /// GLSL (`#version 330 core`, or `300 es` for WebGL2).
    Glsl,
    /// WGSL (WebGPU).
    Wgsl,
}

/// `code` (in the GLSL subset) in `language`.
pub fn translate(code: &str, language: Language) -> String {
    match language {
        Language::Glsl => code.to_string(),
        Language::Wgsl => to_wgsl(code),
    }
}

/// The WGSL name of a subset type.
pub fn wgsl_type(glsl: &str) -> &str {
    match glsl {
        "float" => "f32",
        "int" => "i32",
        "vec3" => "vec3f",
        "vec4" => "vec4f",
        "mat4" => "mat4x4f",
        other => other,
    }
}

/// Whether `word` is a type of the subset (or one of its structs).
fn is_type(word: &str) -> bool {
    matches!(
        word,
        "float" | "int" | "bool" | "vec3" | "vec4" | "mat4" | "Local" | "Light" | "LightSample"
    )
}

fn to_wgsl(code: &str) -> String {
    let mut out = String::with_capacity(code.len() + code.len() / 8);
    let mut in_struct = false;
    for line in code.lines() {
        let (text, comment) = split_comment(line);
        let indent = &line[..line.len() - line.trim_start().len()];
        let body = text.trim();
        let rewritten = if body.starts_with("struct ") {
            in_struct = true;
            body.to_string()
        } else if in_struct && body == "};" {
            in_struct = false;
            "}".to_string()
        } else if in_struct && !body.is_empty() {
            field(body)
        } else if let Some(rest) = body.strip_prefix("const ") {
            constant(rest)
        } else if let Some(f) = function(body) {
            f
        } else {
            statement(body)
        };
        let rewritten = constructors(&rewritten);
        out.push_str(indent);
        out.push_str(&rewritten);
        if let Some(c) = comment {
            if !rewritten.is_empty() {
                out.push(' ');
            }
            out.push_str(c);
        }
        out.push('\n');
    }
    if !code.ends_with('\n') {
        out.pop();
    }
    out
}

/// The code of a line and its `//` comment (trailing spaces of the code kept
/// off).
fn split_comment(line: &str) -> (&str, Option<&str>) {
    match line.find("//") {
        Some(i) => (line[..i].trim_end(), Some(&line[i..])),
        None => (line.trim_end(), None),
    }
}

/// `TYPE name;` → `name: T,`.
fn field(body: &str) -> String {
    let decl = body.trim_end_matches(';');
    match decl.split_once(' ') {
        Some((ty, name)) if is_type(ty) => format!("{}: {},", name.trim(), wgsl_type(ty)),
        _ => body.to_string(),
    }
}

/// `TYPE NAME = v;` (after `const `) → `const NAME: T = v;`.
fn constant(rest: &str) -> String {
    match rest.split_once(' ') {
        Some((ty, tail)) if is_type(ty) => match tail.split_once(" = ") {
            Some((name, value)) => format!("const {name}: {} = {value}", wgsl_type(ty)),
            None => format!("const {rest}"),
        },
        _ => format!("const {rest}"),
    }
}

/// `TYPE f(TYPE a, TYPE b) {` → `fn f(a: T, b: T) -> T {`.
fn function(body: &str) -> Option<String> {
    let head = body.strip_suffix('{')?.trim_end();
    let (ty, rest) = head.split_once(' ')?;
    if !is_type(ty) {
        return None;
    }
    let open = rest.find('(')?;
    let name = &rest[..open];
    if name.is_empty() || !name.chars().all(|c| c.is_alphanumeric() || c == '_') {
        return None;
    }
    let params = rest[open + 1..].strip_suffix(')')?;
    let mut out = Vec::new();
    for p in params.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (pty, pname) = p.split_once(' ')?;
        out.push(format!("{}: {}", pname.trim(), wgsl_type(pty)));
    }
    Some(format!(
        "fn {name}({}) -> {} {{",
        out.join(", "),
        wgsl_type(ty)
    ))
}

/// `TYPE name = e;` → `let name = e;`; other statements unchanged.
fn statement(body: &str) -> String {
    if let Some((ty, rest)) = body.split_once(' ') {
        if is_type(ty) {
            if let Some((name, value)) = rest.split_once(" = ") {
                if name.chars().all(|c| c.is_alphanumeric() || c == '_') {
                    return format!("let {name} = {value}");
                }
            }
        }
    }
    body.to_string()
}

/// The type constructors and built-ins spelt differently in WGSL.
fn constructors(code: &str) -> String {
    const RENAMES: [(&str, &str); 4] = [
        ("vec3(", "vec3f("),
        ("float(", "f32("),
        ("int(", "i32("),
        ("inversesqrt(", "inverseSqrt("),
    ];
    let mut out = String::with_capacity(code.len());
    let bytes = code.as_bytes();
    let mut i = 0;
    'outer: while i < code.len() {
        let starts_word = i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts_word {
            for (from, to) in RENAMES {
                if code[i..].starts_with(from) {
                    out.push_str(to);
                    i += from.len();
                    continue 'outer;
                }
            }
        }
        let c = code[i..].chars().next().unwrap_or(' ');
        out.push(c);
        i += c.len_utf8();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations_become_wgsl() {
        let glsl = "\
// A comment stays.
const float PI = 3.14159265;
struct Local {
    vec3 n;      // N
    float nl;
};
float power(float x, int alpha) {
    if (alpha <= 0) { return 1.0; }
    vec3 h = normalize(vec3(1.0)); // H
    // An indented comment keeps its place.
    return pow(max(x, 0.0), float(alpha)) * inversesqrt(2.0);
}";
        let wgsl = "\
// A comment stays.
const PI: f32 = 3.14159265;
struct Local {
    n: vec3f, // N
    nl: f32,
}
fn power(x: f32, alpha: i32) -> f32 {
    if (alpha <= 0) { return 1.0; }
    let h = normalize(vec3f(1.0)); // H
    // An indented comment keeps its place.
    return pow(max(x, 0.0), f32(alpha)) * inverseSqrt(2.0);
}";
        assert_eq!(translate(glsl, Language::Wgsl), wgsl);
        assert_eq!(translate(glsl, Language::Glsl), glsl);
    }

    #[test]
    fn names_ending_like_constructors_are_kept() {
        assert_eq!(constructors("myvec3(a) + point(b)"), "myvec3(a) + point(b)");
        assert_eq!(constructors("a*vec3(b)"), "a*vec3f(b)");
    }
}
