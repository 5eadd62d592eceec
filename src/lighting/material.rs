//! A material made ready for one lighting model: colours as 0..1, every
//! parameter resolved (the model's own default where the scene left a key
//! out, `docs/MODELS.md#parameters`).

use glam::Vec3;
use serde::{Serialize, Serializer};

use super::models::LightingModel;
use super::params::Param;
use crate::scene::Material;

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

/// A material as the lighting models read it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedMaterial {
    /// Base colour Cb.
    pub base: Vec3,
    /// Specular colour Cs.
    pub spec: Vec3,
    /// Ambient coefficient ka.
    pub ka: f32,
    /// Diffuse coefficient kd.
    pub kd: f32,
    /// Specular coefficient ks.
    pub ks: f32,
    /// Shininess exponent alpha.
    pub alpha: i32,
    /// Roughness, 0..1.
    pub roughness: f32,
    /// Minnaert's exponent k.
    pub minnaert_k: f32,
    /// Toon's number of bands.
    pub bands: u32,
    /// Gooch's cool colour (0..1).
    pub cool: Vec3,
    /// Gooch's warm colour (0..1).
    pub warm: Vec3,
}

impl PreparedMaterial {
    /// Prepares a scene material for `model`: a coefficient the scene left
    /// out takes the model's default for it ([`super::models::Descriptor::default_of`]).
    pub fn new(m: &Material, model: LightingModel) -> Self {
        let d = model.descriptor();
        PreparedMaterial {
            base: m.base_colour.to_unit(),
            spec: m.spec_colour.to_unit(),
            ka: m.ka,
            kd: m.kd.unwrap_or_else(|| d.default_of(Param::Kd)),
            ks: m.ks,
            alpha: m.alpha.min(i32::MAX as u32) as i32,
            roughness: m.roughness,
            minnaert_k: m.minnaert_k,
            bands: m.bands,
            cool: m.cool_colour.to_unit(),
            warm: m.warm_colour.to_unit(),
        }
    }

    /// The value of parameter `p` (the one place that names each field by
    /// its parameter).
    pub fn value(&self, p: Param) -> PreparedValue {
        let number = PreparedValue::Number;
        let colour = PreparedValue::Colour;
        match p {
            Param::BaseColour => colour(self.base),
            Param::SpecColour => colour(self.spec),
            Param::Ka => number(self.ka),
            Param::Kd => number(self.kd),
            Param::Ks => number(self.ks),
            Param::Alpha => PreparedValue::Integer(self.alpha),
            Param::Roughness => number(self.roughness),
            Param::MinnaertK => number(self.minnaert_k),
            Param::Bands => PreparedValue::Integer(self.bands.min(i32::MAX as u32) as i32),
            Param::CoolColour => colour(self.cool),
            Param::WarmColour => colour(self.warm),
        }
    }

    /// r' = max(roughness, 0.02): the microfacet models' width, kept off
    /// zero (`docs/MODELS.md#the-family`).
    #[inline]
    pub fn rough(&self) -> f32 {
        self.roughness.max(0.02)
    }
}
