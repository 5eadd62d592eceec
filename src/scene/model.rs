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
pub use crate::lighting::LightingModel;
// A colour, a material and a light belong to the lighting models; a scene
// holds them.
pub use crate::lighting::{Colour, LightSource, Material};
// The kinds of light and their falloff belong to the lighting models; a
// scene names them here too.
/// The shapes an object can have belong to the geometry; a scene names them
/// here too.
pub use crate::geometry::Shape;
pub use crate::lighting::{Falloff, LightType};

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
