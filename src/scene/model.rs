//! The scene model: plain data types, one per part of a scene file
//! (Colour, Material, Object, LightSource, Observer, Scene).
//!
//! Every value here has already been validated (docs/SCENE_FORMAT.md); constructing one
//! by hand from Rust is allowed, and [`crate::scene::validate`] re-checks a
//! scene built that way. A scene is read from JSON only through
//! [`crate::io`], which validates it: the scene types serialise but do not
//! deserialise.

use glam::Vec3;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::geometry::Mesh;
use crate::lighting::params::ParamValue;
pub use crate::lighting::LightingModel;
use crate::lighting::Param;
// The kinds of light and their falloff belong to the lighting models; a
// scene names them here too.
/// The shapes an object can have belong to the geometry; a scene names them
/// here too.
pub use crate::geometry::Shape;
pub use crate::lighting::{Falloff, LightType};

/// An 8-bit-per-channel colour as written in scene files (docs/MODELS.md#conventions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Colour {
    /// Red, 0..=255.
    pub r: u8,
    /// Green, 0..=255.
    pub g: u8,
    /// Blue, 0..=255.
    pub b: u8,
}

impl Colour {
    /// White (255, 255, 255).
    pub const WHITE: Colour = Colour::new(255, 255, 255);
    /// Black (0, 0, 0).
    pub const BLACK: Colour = Colour::new(0, 0, 0);

    /// A colour from its three channels.
    pub const fn new(r: u8, g: u8, b: u8) -> Self {
        Colour { r, g, b }
    }

    /// The colour as used inside the computation: c / 255 per channel (docs/MODELS.md#output).
    pub fn to_unit(self) -> Vec3 {
        Vec3::new(self.r as f32, self.g as f32, self.b as f32) / 255.0
    }

    /// The channels as an array.
    pub fn to_array(self) -> [u8; 3] {
        [self.r, self.g, self.b]
    }
}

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

impl From<[u8; 3]> for Colour {
    fn from(c: [u8; 3]) -> Self {
        Colour::new(c[0], c[1], c[2])
    }
}

/// One object in the scene (docs/SCENE_FORMAT.md).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Object {
    /// Its shape.
    pub shape: Shape,
    /// Its centre, inside the room.
    pub position: Vec3,
    /// Half the edge of the cube it fits in; > 0.
    pub size: f32,
    /// Its material.
    pub material: Material,
    /// Tessellation fineness; `None` means the shape's own default.
    pub detail: Option<u32>,
    /// How its vertex normals are made (docs/MODELS.md#normal-rules).
    pub normals: crate::geometry::NormalRule,
}

impl Object {
    /// The detail actually used: the explicit one or the shape's default.
    pub fn effective_detail(&self) -> u32 {
        self.detail.unwrap_or_else(|| self.shape.default_detail())
    }

    /// The object's mesh in world space: its shape at its effective detail,
    /// scaled by `size` and moved to `position` (docs/SCENE_FORMAT.md).
    ///
    /// Errors: as [`crate::geometry::shapes::unit_shape`].
    pub fn tessellate(&self) -> Result<Mesh> {
        crate::geometry::tessellate(
            self.shape,
            self.effective_detail(),
            self.position,
            self.size,
        )
    }
}

/// One light source (docs/MODELS.md#lights). All fields are resolved: defaults have
/// been applied, so the renderer never guesses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LightSource {
    /// The kind of light.
    pub kind: LightType,
    /// Position p0 (used by point and spot lights).
    pub position: Vec3,
    /// Direction (used by spot and directional lights); not necessarily unit.
    pub direction: Vec3,
    /// Light colour Cl.
    pub colour: Colour,
    /// Intensity I per channel, each ≥ 0.
    pub intensity: Vec3,
    /// Spotlight cone half-angle in degrees, 0 < angle < 90.
    pub angle: f32,
    /// Distance falloff (point and spot only).
    pub falloff: Falloff,
}

/// The one observer: a pinhole camera (docs/MODELS.md#camera).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Observer {
    /// The eye position, inside the room.
    pub position: Vec3,
    /// The viewing direction, non-zero, not necessarily unit.
    pub direction: Vec3,
    /// Vertical field of view in degrees, 0 < fov < 180.
    pub fov: f32,
}

/// The shading models (docs/MODELS.md#normals-and-shading).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ShadingModel {
    /// One colour per polygon, lit at its centroid.
    Flat,
    /// Lit at the vertices, colours interpolated.
    #[default]
    Gouraud,
    /// Normals interpolated, lit at every pixel.
    Phong,
}

impl ShadingModel {
    /// All shading models, in the order the docs list them.
    pub const ALL: [ShadingModel; 3] = [
        ShadingModel::Flat,
        ShadingModel::Gouraud,
        ShadingModel::Phong,
    ];

    /// The canonical lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            ShadingModel::Flat => "flat",
            ShadingModel::Gouraud => "gouraud",
            ShadingModel::Phong => "phong",
        }
    }

    /// The display name, e.g. `Gouraud`.
    pub fn title(self) -> &'static str {
        match self {
            ShadingModel::Flat => "Flat",
            ShadingModel::Gouraud => "Gouraud",
            ShadingModel::Phong => "Phong",
        }
    }
}

/// A whole scene: one room, objects, lights and one observer (docs/SCENE_FORMAT.md).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scene {
    /// Room extent along x.
    pub width: f32,
    /// Room extent along y (up).
    pub height: f32,
    /// Room extent along z.
    pub depth: f32,
    /// The lighting model used for every surface.
    pub lighting: LightingModel,
    /// The shading model used for every surface.
    pub shading: ShadingModel,
    /// Whether the floor, ceiling and walls are drawn.
    pub room: bool,
    /// 1..=64 objects.
    pub objects: Vec<Object>,
    /// 1..=16 lights.
    pub lights: Vec<LightSource>,
    /// The observer.
    pub observer: Observer,
}

impl Scene {
    /// The room's size as a vector (width, height, depth).
    pub fn room_size(&self) -> Vec3 {
        Vec3::new(self.width, self.height, self.depth)
    }

    /// The room's centre.
    pub fn room_centre(&self) -> Vec3 {
        self.room_size() * 0.5
    }
}
