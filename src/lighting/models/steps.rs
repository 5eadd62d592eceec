//! The worked numbers a model gives `explain`: its intermediate quantities
//! (D, G, F, q, …) and each term's formula with this point's numbers put in.

use crate::lighting::params::Param;
use glam::Vec3;
use serde::Serialize;

use crate::lanes::Scalar;
use crate::lighting::terms::Local;
use crate::lighting::PreparedMaterial;

/// What a model's `explain` works from: one point and one light.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Worked<'a> {
    /// N, L, V, N·L and the intensity scale at the point.
    pub x: &'a Local<Scalar>,
    /// The material.
    pub m: &'a PreparedMaterial,
    /// i(p) per channel.
    pub i: Vec3,
    /// The light's colour Cl.
    pub cl: Vec3,
}

impl Worked<'_> {
    /// N·L.
    pub fn nl(&self) -> f32 {
        self.x.nl.get(0)
    }

    /// N·V.
    pub fn nv(&self) -> f32 {
        self.x.nv().get(0)
    }

    /// N·H.
    pub fn nh(&self) -> f32 {
        self.x.n.dot(self.x.h()).get(0)
    }

    /// R·V.
    pub fn rv(&self) -> f32 {
        self.x.r().dot(self.x.v).get(0)
    }

    /// i, compactly.
    pub fn i_text(&self) -> String {
        rgb(self.i.to_array())
    }

    /// `(Cb ⊙ Cl)` with numbers.
    pub fn cb_cl(&self) -> String {
        format!(
            "({} ⊙ {})",
            rgb(self.m.colour(Param::BaseColour).to_array()),
            rgb(self.cl.to_array())
        )
    }

    /// `(Cs ⊙ Cl)` with numbers.
    pub fn cs_cl(&self) -> String {
        format!(
            "({} ⊙ {})",
            rgb(self.m.colour(Param::SpecColour).to_array()),
            rgb(self.cl.to_array())
        )
    }

    /// The note for a diffuse term that is 0 on the far side.
    pub fn far_side(&self) -> Option<String> {
        (self.nl() <= 0.0).then(|| "0 because N·L ≤ 0: the far side".to_string())
    }

    /// The note for a specular term of the grown family, 0 where N·L ≤ 0
    /// or N·V ≤ 0.
    pub fn unseen_or_unlit(&self) -> Option<String> {
        if self.nl() <= 0.0 {
            Some("0 because N·L ≤ 0: no highlight on the far side".into())
        } else if self.nv() <= 0.0 {
            Some("0 because N·V ≤ 0: the surface faces away from the eye".into())
        } else {
            None
        }
    }
}

/// A named intermediate value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Quantity {
    /// Its symbol, e.g. `D`.
    pub name: &'static str,
    /// How it is computed, e.g. `a² / (π·(NH²·(a² − 1) + 1)²)`.
    pub formula: &'static str,
    /// Its value (per channel where it has channels).
    pub value: Vec<f32>,
}

/// One term with numbers.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Step {
    /// The formula with this point's numbers substituted.
    pub substituted: String,
    /// A remark, e.g. why the term is zero.
    pub note: Option<String>,
}

impl Step {
    /// A step without a note.
    pub fn new(substituted: String) -> Self {
        Step {
            substituted,
            note: None,
        }
    }

    /// A step with a note where there is one.
    pub fn noted(substituted: String, note: Option<String>) -> Self {
        Step { substituted, note }
    }
}

/// A model's worked numbers at one point for one light.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Steps {
    /// The vector its specular term uses (`R` or `H`), if any.
    pub specular_vector: Option<&'static str>,
    /// Intermediate quantities, in the order they are computed.
    pub quantities: Vec<Quantity>,
    /// The ambient term.
    pub ambient: Option<Step>,
    /// The diffuse term.
    pub diffuse: Option<Step>,
    /// The specular term.
    pub specular: Option<Step>,
}

impl Steps {
    /// Adds a scalar quantity.
    pub fn quantity(&mut self, name: &'static str, formula: &'static str, value: f32) -> &mut Self {
        self.quantities.push(Quantity {
            name,
            formula,
            value: vec![value],
        });
        self
    }

    /// The recorded scalar quantity `name` (0 if none was recorded, which
    /// the explain tests would show as a wrong number).
    pub fn value(&self, name: &str) -> f32 {
        self.value3(name)[0]
    }

    /// The recorded per-channel quantity `name` (0 if none was recorded).
    pub fn value3(&self, name: &str) -> Vec3 {
        let q = self.quantities.iter().find(|q| q.name == name);
        debug_assert!(q.is_some(), "the terms record {name}");
        match q.map(|q| q.value.as_slice()) {
            Some(&[x]) => Vec3::splat(x),
            Some(&[r, g, b]) => Vec3::new(r, g, b),
            Some(_) | None => Vec3::ZERO,
        }
    }

    /// Adds a per-channel quantity.
    pub fn quantity3(
        &mut self,
        name: &'static str,
        formula: &'static str,
        value: Vec3,
    ) -> &mut Self {
        self.quantities.push(Quantity {
            name,
            formula,
            value: value.to_array().to_vec(),
        });
        self
    }
}

/// Formats a scalar for the substituted formulas: short, exact enough to
/// follow by hand; below 10⁻³ or from 10⁶ up, in scientific notation with
/// four figures after the point (`3.0000e38`, not 39 digits).
pub fn num(x: f32) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    if x.abs() < 1e-3 {
        return format!("{x:.3e}");
    }
    if x.abs() >= 1e6 {
        return format!("{x:.4e}");
    }
    let s = format!("{x:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Formats a per-channel value compactly: one number if all are equal.
pub fn rgb(c: [f32; 3]) -> String {
    if c[0] == c[1] && c[1] == c[2] {
        num(c[0])
    } else {
        format!("({}, {}, {})", num(c[0]), num(c[1]), num(c[2]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(0.5), "0.5");
        assert_eq!(num(1.0), "1");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(0.123456), "0.1235");
        assert_eq!(num(2e-5), "2.000e-5");
        assert_eq!(num(3e38), "3.0000e38");
        assert_eq!(num(-1234567.0), "-1.2346e6");
        assert_eq!(num(999999.0), "999999");
        assert_eq!(rgb([0.5, 0.5, 0.5]), "0.5");
        assert_eq!(rgb([1.0, 0.5, 0.0]), "(1, 0.5, 0)");
    }
}
