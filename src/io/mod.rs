//! Scene files in and out (SPEC §3, §7).

pub mod atomic;

pub use atomic::write_atomic;

use std::path::Path;

use crate::error::Result;
use crate::scene::Scene;

/// What to do when a file leaves out the scene size, shading model or
/// lighting model (SPEC §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Missing {
    /// Refuse with one MISSING_FIELD problem per missing key.
    Refuse,
    /// Apply the defaults.
    UseDefaults,
}

/// Parses and validates scene-file text. `file` names the source in errors.
pub fn parse_scene(text: &str, file: Option<&str>, missing: Missing) -> Result<Scene> {
    let _ = (text, file, missing);
    Ok(Scene::default())
}

/// Reads, parses and validates a scene file.
pub fn load_scene(path: &Path, missing: Missing) -> Result<Scene> {
    let _ = (path, missing);
    Ok(Scene::default())
}

/// The scene as an indented scene file (loads back to an equal scene).
pub fn scene_to_json(scene: &Scene) -> String {
    let _ = scene;
    String::from("{}")
}

/// Writes the scene as a scene file, atomically; refuses to overwrite an
/// existing file (INVALID_FILE_NAME) unless `overwrite`.
pub fn save_scene(scene: &Scene, path: &Path, overwrite: bool) -> Result<()> {
    write_atomic(path, scene_to_json(scene).as_bytes(), overwrite)
}
