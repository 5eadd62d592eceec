//! A material made ready for one lighting model: colours as 0..1, every
//! parameter resolved (the model's own default where the scene left a key
//! out, `docs/MODELS.md#parameters`).

use glam::Vec3;
use serde::{Serialize, Serializer};

use super::models::LightingModel;
use super::params::{Param, ParamKind, ParamValue};
use crate::scene::{Colour, Material};

/// A parameter's value as the lighting models read it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PreparedValue {
    /// A number.
    Number(f32),
    /// An integer.
    Integer(i32),
    /// A colour, each channel in 0..1.
    Colour(Vec3),
}

impl Serialize for PreparedValue {
    /// A number, an integer, or a colour as `[r, g, b]`.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match *self {
            PreparedValue::Number(x) => s.serialize_f32(x),
            PreparedValue::Integer(n) => s.serialize_i32(n),
            PreparedValue::Colour(c) => c.to_array().serialize(s),
        }
    }
}

/// A material as the lighting models read it: one value per parameter of
/// [`Param::ALL`], indexed by the parameter (`docs/MODELS.md#parameters`).
/// A colour is held as its three channels in 0..1, a number or an integer
/// as the first of the three (an integer within f32's exact range).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedMaterial {
    values: [Vec3; Param::COUNT],
}

impl PreparedMaterial {
    /// Prepares a scene material for `model`: a coefficient the scene left
    /// out takes the model's default for it ([`super::models::Descriptor::default_of`]).
    pub fn new(m: &Material, model: LightingModel) -> Self {
        let d = model.descriptor();
        let values = Param::ALL.map(|p| match m.get(p) {
            Some(ParamValue::Colour(c)) => Colour::from(c).to_unit(),
            Some(ParamValue::Number(x)) => Vec3::new(x, 0.0, 0.0),
            Some(ParamValue::Integer(n)) => {
                Vec3::new(n.min(i32::MAX as u32) as i32 as f32, 0.0, 0.0)
            }
            None => Vec3::new(d.default_of(p), 0.0, 0.0),
        });
        PreparedMaterial { values }
    }

    /// Number parameter `p`.
    #[inline(always)]
    pub fn number(&self, p: Param) -> f32 {
        debug_assert_eq!(p.spec().kind, ParamKind::Number, "{p:?} is a number");
        self.values[p.index()].x
    }

    /// Integer parameter `p`.
    #[inline(always)]
    pub fn integer(&self, p: Param) -> i32 {
        debug_assert_eq!(p.spec().kind, ParamKind::Integer, "{p:?} is an integer");
        self.values[p.index()].x as i32
    }

    /// Colour parameter `p`, each channel in 0..1.
    #[inline(always)]
    pub fn colour(&self, p: Param) -> Vec3 {
        debug_assert_eq!(p.spec().kind, ParamKind::Colour, "{p:?} is a colour");
        self.values[p.index()]
    }

    /// The value of parameter `p`, of its kind.
    pub fn value(&self, p: Param) -> PreparedValue {
        match p.spec().kind {
            ParamKind::Number => PreparedValue::Number(self.number(p)),
            ParamKind::Integer => PreparedValue::Integer(self.integer(p)),
            ParamKind::Colour => PreparedValue::Colour(self.colour(p)),
        }
    }

    /// The same material with parameter `p` set to `v` (a number or an
    /// integer as the first channel).
    pub fn with(mut self, p: Param, v: Vec3) -> Self {
        self.values[p.index()] = v;
        self
    }

    /// r' = max(roughness, 0.02): the microfacet models' width, kept off
    /// zero (`docs/MODELS.md#the-family`).
    #[inline(always)]
    pub fn rough(&self) -> f32 {
        self.number(Param::Roughness).max(0.02)
    }
}
