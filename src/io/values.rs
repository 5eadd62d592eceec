//! Reading the values of a scene file: numbers, integers, points,
//! colours, names from a fixed set and lists, each checked for its JSON type
//! and reported (TYPE_MISMATCH and the colour and range codes) where it is
//! written. Range rules other than a colour's and an integer's come later,
//! from the validator.

use glam::Vec3;
use jsonc_parser::ast::Value;
use jsonc_parser::common::Ranged;

use super::jsonc::kind_of;
use super::names;
use super::problems::Ctx;
use crate::error::{ErrorCode, Problem};
use crate::scene::Colour;

impl Ctx<'_> {
    /// TYPE_MISMATCH: `v` is not `want`.
    pub(super) fn mismatch(&mut self, v: &Value, path: &str, want: &str) {
        let value = self.src(v.range());
        self.report(
            ErrorCode::TypeMismatch,
            v.range(),
            path,
            Some(value),
            format!("expected {want}, not {}", kind_of(v)),
        );
    }

    /// A number's text, or a TYPE_MISMATCH.
    pub(super) fn number<'a>(&mut self, v: &Value<'a>, path: &str) -> Option<&'a str> {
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
    pub(super) fn float(&mut self, v: &Value, path: &str) -> Option<f32> {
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
    pub(super) fn integer(&mut self, v: &Value, path: &str, rule: &str) -> Option<u32> {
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
    pub(super) fn triple<'b, 'a>(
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

    pub(super) fn vec3(&mut self, v: &Value, path: &str) -> Option<Vec3> {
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

    pub(super) fn colour(&mut self, v: &Value, path: &str) -> Option<Colour> {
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

    pub(super) fn string<'b>(&mut self, v: &'b Value, path: &str) -> Option<&'b str> {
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
    pub(super) fn name<T>(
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
    pub(super) fn entries<'b, 'a>(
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
}

/// The name a string `v` most likely meant, among `candidates` (the "did you
/// mean" of [`names::hint`]), parsed by `parse`.
pub(super) fn suggested<T>(
    v: Option<&&Value>,
    candidates: &[&str],
    parse: fn(&str) -> Option<T>,
) -> Option<T> {
    match v {
        Some(Value::StringLit(s)) => names::suggest(&s.value, candidates).and_then(parse),
        _ => None,
    }
}
