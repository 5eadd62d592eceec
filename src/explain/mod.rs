//! `explain`: how one pixel got its colour.
//!
//! [`explain`] renders the scene with the renderer, asks it which triangle
//! is visible at the pixel and where in that triangle the pixel centre lies
//! (perspective-correct barycentrics), then evaluates the lighting model
//! again through the very code the renderer uses
//! ([`crate::lighting::shade_traced`]), recording every light's terms:
//!
//! - Flat shading (docs/MODELS.md#normals-and-shading): once, at the polygon's centroid with its surface
//!   normal;
//! - Gouraud shading: at each of the triangle's three vertices with its
//!   vertex normal, then the clamped colours weighted by the barycentrics;
//! - Phong shading: at the pixel's interpolated point with the interpolated,
//!   renormalised vertex normal.
//!
//! The result ([`Explanation`]) serialises to the JSON document described in
//! `docs/EXPLAIN_JSON.md`; its `final` colour equals the rendered pixel.

mod derivation;
mod overlay;

pub use crate::lighting::models::Quantity;
pub(crate) use crate::lighting::models::{num, rgb};
pub use derivation::derivation;
pub use overlay::{overlay, overlay_lights, OverlayStyle};

mod document;
mod walk;

pub use document::{
    Combine, Evaluation, Explanation, LightContribution, MaterialInfo, NormalInfo, PolygonInfo,
    RayInfo, SurfaceInfo, Term, Terms, VertexInfo, BACKGROUND, FORMAT_VERSION,
};
pub use walk::{explain, explain_rendered};
