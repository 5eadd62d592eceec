//! Scene-file text to [`Scene`]: JSON with comments and trailing commas,
//! case-insensitive keys, every problem collected with its line and column.
//!
//! The steps, one file each: the syntax ([`super::jsonc`]), the keys
//! ([`super::keys`]), the values ([`super::values`]), the scene's parts
//! (`decode_scene`, `decode_object`, `decode_light`, `decode_observer`) and
//! the collected problems ([`super::problems`]). The parser checks what the
//! JSON says (types, names, integers, colour channels); the value rules are
//! those of [`crate::scene::validate`], run on the resolved scene and then
//! placed back at the text they came from.

use super::problems::Ctx;
use super::Missing;
use crate::error::Result;
use crate::scene::Scene;

/// Parses and validates scene-file text; `file` names the source in problems.
pub(crate) fn parse(text: &str, file: Option<&str>, missing: Missing) -> Result<Scene> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut cx = Ctx::new(text, file);
    let root = cx.root_object()?;
    let scene = cx.scene(&root, missing);
    cx.finish(scene)
}
