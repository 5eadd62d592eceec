//! # lightlab
//!
//! Local-illumination lighting models and shading models (Flat, Gouraud,
//! Phong), rendered by lightlab's own software rasteriser. The lighting
//! models run from the classic Lambert and Phong through rough diffuse and
//! microfacet models to stylised ones; [`LightingModel::ALL`] lists them and
//! `docs/MODELS.md` gives each one's formulas.
//!
//! [`LightingModel::ALL`]: lighting::LightingModel::ALL
//!
//! ```no_run
//! use lightlab::{render, RenderOptions, Scene};
//!
//! let scene = Scene::default();
//! let image = render(&scene, &RenderOptions::default()).unwrap();
//! image.save_png("lightlab.png", false).unwrap();
//! ```

pub mod albedo;
pub mod bench;
pub mod compare;
pub mod draw;
pub mod error;
pub mod explain;
pub mod export;
pub mod geometry;
pub mod interp;
pub mod io;
pub mod lab;
pub(crate) mod lanes;
pub mod lighting;
pub mod lobe;
pub mod model_file;
pub mod picture;
pub mod render;
pub mod scene;
pub mod spelling;
pub mod text;

pub use error::{Error, ErrorCode, Problem, Result};
pub use render::{render, Image, RenderOptions};
pub use scene::Scene;
