//! Lights and lighting models (`docs/MODELS.md`): the light intensity i(p)
//! at a point, the material parameters, and the lighting models, one file
//! each under [`models`], written once over lanes of any backend.
//!
//! The renderer's lanes, `explain`, vertex lighting and the plots all run
//! the same term functions ([`shade`]), so what `explain` prints is what a
//! pixel got.

pub mod light;
mod material;
pub mod models;
pub mod params;
mod shade;
pub mod shader;
pub mod tables;
pub mod terms;

pub use light::{Falloff, LightSample, LightType, PreparedLight};
pub use material::{PreparedMaterial, PreparedValue};
pub(crate) use models::{with_model, Model};
pub use models::{Descriptor, LightingModel};
pub use params::{Param, ParamKind, ParamSpec};
#[cfg(test)]
pub(crate) use shade::shade_with;
pub(crate) use shade::{constants, light_terms, shade8};
pub use shade::{evaluate, shade, shade_traced, worked_steps, Trace};
pub use terms::{half_vector, reflect, specular_power, view_vector, LightTerms, TermConstants};
