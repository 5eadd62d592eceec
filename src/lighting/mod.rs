//! Lights and lighting models (`docs/MODELS.md`): colours, lights and the
//! light intensity i(p) at a point, materials and their parameters, and the
//! lighting models, one file each under [`models`], written once over lanes
//! of any backend. A scene holds these values; this layer does not know the
//! scene.
//!
//! The renderer's lanes, `explain`, vertex lighting and the plots all run
//! the same term functions ([`shade`]), so what `explain` prints is what a
//! pixel got.

mod colour;
pub mod light;
mod material;
pub mod models;
pub mod params;
mod shade;
pub mod shader;
pub mod tables;
pub mod terms;

pub use colour::Colour;
pub use light::{Falloff, LightSample, LightSource, LightType, PreparedLight};
pub use material::{Material, PreparedMaterial, PreparedValue};
pub(crate) use models::{with_model, Model};
pub use models::{Descriptor, LightingModel};
pub use params::{Param, ParamKind, ParamSpec};
#[cfg(test)]
pub(crate) use shade::shade_with;
pub(crate) use shade::{constants, light_terms, shade8};
pub use shade::{evaluate, shade, shade_traced, worked_steps, Trace};
pub use terms::{half_vector, reflect, specular_power, view_vector, LightTerms, TermConstants};
