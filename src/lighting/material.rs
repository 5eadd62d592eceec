//! A material made ready for one lighting model: colours as 0..1, every
//! parameter resolved (the model's own default where the scene left a key
//! out, `docs/MODELS.md#parameters`).

use glam::Vec3;
use serde::{Serialize, Serializer};

use super::colour::Colour;
use super::models::LightingModel;
use super::params::{Param, ParamKind, ParamValue};

/// A surface material: the object keys the lighting models read
/// (`docs/MODELS.md#parameters`; each key's range and default are
/// defined once, in [`crate::lighting::Param`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Material {
    /// Base (diffuse) colour Cb.
    pub base_colour: Colour,
    /// Specular colour Cs.
    pub spec_colour: Colour,
    /// Ambient coefficient, 0..=1.
    pub ka: f32,
    /// Diffuse coefficient, 0.5..=1; `None` where the scene leaves it out:
    /// the lighting model's default then (1, or 0.5 under Half-Lambert).
    pub kd: Option<f32>,
    /// Specular coefficient, 0..=1.
    pub ks: f32,
    /// Shininess exponent, 0..=1000.
    pub alpha: u32,
    /// Roughness, 0..=1 (Oren-Nayar, Cook-Torrance, GGX, Ward).
    pub roughness: f32,
    /// Minnaert's exponent, 0..=2.
    pub minnaert_k: f32,
    /// Toon's number of bands, 2..=16.
    pub bands: u32,
    /// Gooch's cool colour.
    pub cool_colour: Colour,
    /// Gooch's warm colour.
    pub warm_colour: Colour,
}

impl Default for Material {
    /// Every parameter at its default ([`Param::spec`]), `kd` left to the model.
    fn default() -> Self {
        let colour = |p: Param| Colour::from(p.default_colour());
        Material {
            base_colour: colour(Param::BaseColour),
            spec_colour: colour(Param::SpecColour),
            ka: Param::Ka.default_number(),
            kd: None,
            ks: Param::Ks.default_number(),
            alpha: Param::Alpha.default_integer(),
            roughness: Param::Roughness.default_number(),
            minnaert_k: Param::MinnaertK.default_number(),
            bands: Param::Bands.default_integer(),
            cool_colour: colour(Param::CoolColour),
            warm_colour: colour(Param::WarmColour),
        }
    }
}

impl Material {
    /// The material of the room's floor, ceiling and walls
    /// (`docs/MODELS.md#the-room`): base (200,200,200), ka 0.1, kd 1, ks 0.
    pub fn room() -> Self {
        Material {
            base_colour: Colour::new(200, 200, 200),
            ka: 0.1,
            kd: Some(1.0),
            ks: 0.0,
            ..Material::default()
        }
    }

    /// The value of parameter `p`; `None` for a `kd` left to the model.
    pub fn get(&self, p: Param) -> Option<ParamValue> {
        let colour = |c: Colour| Some(ParamValue::Colour(c.to_array()));
        let number = |x: f32| Some(ParamValue::Number(x));
        match p {
            Param::BaseColour => colour(self.base_colour),
            Param::SpecColour => colour(self.spec_colour),
            Param::CoolColour => colour(self.cool_colour),
            Param::WarmColour => colour(self.warm_colour),
            Param::Ka => number(self.ka),
            Param::Kd => self.kd.map(ParamValue::Number),
            Param::Ks => number(self.ks),
            Param::Alpha => Some(ParamValue::Integer(self.alpha)),
            Param::Roughness => number(self.roughness),
            Param::MinnaertK => number(self.minnaert_k),
            Param::Bands => Some(ParamValue::Integer(self.bands)),
        }
    }

    /// Sets parameter `p` to `v` (a colour parameter takes a colour, an
    /// integer one an integer, the others a number; a value of another
    /// kind is ignored).
    pub fn set(&mut self, p: Param, v: ParamValue) {
        match (p, v) {
            (Param::BaseColour, ParamValue::Colour(c)) => self.base_colour = Colour::from(c),
            (Param::SpecColour, ParamValue::Colour(c)) => self.spec_colour = Colour::from(c),
            (Param::CoolColour, ParamValue::Colour(c)) => self.cool_colour = Colour::from(c),
            (Param::WarmColour, ParamValue::Colour(c)) => self.warm_colour = Colour::from(c),
            (Param::Ka, ParamValue::Number(x)) => self.ka = x,
            (Param::Kd, ParamValue::Number(x)) => self.kd = Some(x),
            (Param::Ks, ParamValue::Number(x)) => self.ks = x,
            (Param::Alpha, ParamValue::Integer(n)) => self.alpha = n,
            (Param::Roughness, ParamValue::Number(x)) => self.roughness = x,
            (Param::MinnaertK, ParamValue::Number(x)) => self.minnaert_k = x,
            (Param::Bands, ParamValue::Integer(n)) => self.bands = n,
            (
                Param::BaseColour | Param::SpecColour | Param::CoolColour | Param::WarmColour,
                ParamValue::Number(_) | ParamValue::Integer(_),
            )
            | (
                Param::Ka | Param::Kd | Param::Ks | Param::Roughness | Param::MinnaertK,
                ParamValue::Colour(_) | ParamValue::Integer(_),
            )
            | (Param::Alpha | Param::Bands, ParamValue::Colour(_) | ParamValue::Number(_)) => {}
        }
    }
}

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

    /// r' = max(roughness, 0.02): the microfacet models' width, kept off
    /// zero (`docs/MODELS.md#the-family`).
    #[inline(always)]
    pub fn rough(&self) -> f32 {
        self.number(Param::Roughness).max(0.02)
    }
}
