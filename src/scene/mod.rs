//! The scene: model types, defaults and validation (docs/SCENE_FORMAT.md#the-default-scene).

pub mod defaults;
pub mod model;
pub mod validate;

pub use model::*;
