//! Lights and lighting models: the light intensity i(p) of SPEC §5 and the
//! four lighting models of SPEC §6, as plain functions of (N, L, V,
//! material, light).
//!
//! The renderer, `explain` and the lobe plots all call the same code here,
//! so what `explain` prints is what a pixel got.

pub mod lanes;
pub mod light;
pub mod models;

pub use light::{LightSample, PreparedLight};
pub use models::{
    evaluate, shade, shade_traced, specular_power, LightTerms, PreparedMaterial, TermConstants,
    Trace,
};
