//! Scene files in and out (docs/SCENE_FORMAT.md#error-codes).
//!
//! Reading accepts JSON with `//` and `/* */` comments and trailing commas;
//! keys match case-insensitively; every problem found is reported together,
//! each with its file, line, column, field path, value and rule. Writing uses
//! the the scene format's key spelling, writes every field and goes through a temporary
//! file and a rename. The format is described in `docs/SCENE_FORMAT.md`.

pub mod atomic;
mod decode_light;
mod decode_object;
mod decode_observer;
mod decode_scene;
mod jsonc;
mod keys;
pub mod names;
mod parse;
mod paths;
mod problems;
mod read;
mod source;
mod values;
mod write;

pub use atomic::write_atomic;
pub use jsonc::{MAX_BYTES, MAX_DEPTH};
pub use keys::{ASKED_KEYS, LIGHT_KEYS, OBJECT_KEYS, OBSERVER_KEYS, TOP_KEYS};
pub use problems::MAX_PROBLEMS;
pub use read::{read_scene_text, read_text, TextFile};

use std::path::Path;

use crate::error::{Error, ErrorCode, Result};
use crate::scene::Scene;

/// What to do when a file leaves out the scene size, shading model or
/// lighting model (docs/SCENE_FORMAT.md#error-codes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Missing {
    /// Refuse with one MISSING_FIELD problem per missing key.
    Refuse,
    /// Apply the defaults.
    UseDefaults,
}

/// Parses and validates scene-file text. `file` names the source in errors.
///
/// With [`Missing::Refuse`], each of [`ASKED_KEYS`] that is missing adds a
/// MISSING_FIELD problem; the rest of the file is still checked as if the
/// default were given, so when those are the only problems, parsing again
/// with [`Missing::UseDefaults`] succeeds. Other missing keys take their
/// docs/SCENE_FORMAT.md defaults in both modes.
pub fn parse_scene(text: &str, file: Option<&str>, missing: Missing) -> Result<Scene> {
    parse::parse(text, file, missing)
}

/// Reads, parses and validates a scene file (see [`read_scene_text`] for the
/// file-level checks and [`parse_scene`] for the rest).
pub fn load_scene(path: &Path, missing: Missing) -> Result<Scene> {
    let text = read_scene_text(path)?;
    parse_scene(&text, Some(&path.display().to_string()), missing)
}

/// The scene as an indented scene file (loads back to an equal scene).
///
/// Every field is written explicitly, with the scene format's spelling of the keys, so
/// a saved file loads without asking for defaults. `detail: None` is left
/// out. A light's intensity is one number when its channels are equal.
pub fn scene_to_json(scene: &Scene) -> String {
    write::to_json(scene)
}

/// Writes the scene as a scene file, atomically; refuses to overwrite an
/// existing file (INVALID_FILE_NAME) unless `overwrite`.
pub fn save_scene(scene: &Scene, path: &Path, overwrite: bool) -> Result<()> {
    write_atomic(path, scene_to_json(scene).as_bytes(), overwrite)
}

/// When `err` consists only of MISSING_FIELD problems for [`ASKED_KEYS`]
/// (the keys the user may be asked about), those keys; otherwise `None`.
pub fn only_asked_keys_missing(err: &Error) -> Option<Vec<&'static str>> {
    let mut keys = Vec::new();
    for p in &err.problems {
        let key = ASKED_KEYS
            .iter()
            .find(|k| p.code == ErrorCode::MissingField && p.field.as_deref() == Some(**k))?;
        keys.push(*key);
    }
    (!keys.is_empty()).then_some(keys)
}

/// The default used for each of [`ASKED_KEYS`], as shown to the user.
pub fn asked_default(key: &str) -> String {
    use crate::scene::{LightingModel, ShadingModel};
    match key {
        "ShadingModel" => ShadingModel::default().title().to_string(),
        "LightingModel" => LightingModel::default().title().to_string(),
        _ => crate::scene::defaults::ROOM_EXTENT.to_string(),
    }
}

impl Scene {
    /// Parses and validates scene-file text. Missing keys, the scene size
    /// and models included, take their defaults ([`Missing::UseDefaults`]):
    /// a library caller has nobody to ask. Use [`parse_scene`] with
    /// [`Missing::Refuse`] to insist on them.
    pub fn from_json_str(text: &str) -> Result<Scene> {
        parse_scene(text, None, Missing::UseDefaults)
    }

    /// Reads, parses and validates a scene file, with defaults for missing
    /// keys as in [`Scene::from_json_str`].
    pub fn load(path: impl AsRef<Path>) -> Result<Scene> {
        load_scene(path.as_ref(), Missing::UseDefaults)
    }

    /// The scene as indented scene-file text (see [`scene_to_json`]).
    pub fn to_json_string(&self) -> String {
        scene_to_json(self)
    }

    /// Writes the scene as a scene file, atomically; refuses to overwrite an
    /// existing file (INVALID_FILE_NAME) unless `overwrite`.
    pub fn save(&self, path: impl AsRef<Path>, overwrite: bool) -> Result<()> {
        save_scene(self, path.as_ref(), overwrite)
    }
}
