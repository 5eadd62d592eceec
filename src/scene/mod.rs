//! The scene: model types, defaults and validation (SPEC §3, §8).

pub mod defaults;
pub mod model;
pub mod validate;

pub use model::*;
