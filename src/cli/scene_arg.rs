//! Loading the scene named on the command line, with the docs/SCENE_FORMAT.md#error-codes handling of
//! a missing scene size, shading model or lighting model.

use std::io::{BufRead, IsTerminal, Write};
use std::path::Path;

use lightlab::io::{self, Missing};
use lightlab::Scene;

/// Loads the scene at `path` (`None`: the built-in default scene).
///
/// When the file leaves out Height, Width, Depth, ShadingModel or
/// LightingModel: with `defaults` they take their defaults; otherwise, on an
/// interactive terminal, the user is asked whether to use the defaults;
/// otherwise loading stops with MISSING_FIELD naming each missing key and
/// the `--defaults` flag. On failure every problem is printed to stderr and
/// the exit code is returned (2 invalid scene, 1 other failures).
pub fn load_scene_arg(path: Option<&Path>, defaults: bool) -> Result<Scene, i32> {
    let Some(path) = path else {
        return Ok(Scene::default());
    };
    let text = io::read_scene_text(path).map_err(|e| super::report(&e))?;
    let file = path.display().to_string();
    let first = if defaults {
        Missing::UseDefaults
    } else {
        Missing::Refuse
    };
    let err = match io::parse_scene(&text, Some(&file), first) {
        Ok(scene) => return Ok(scene),
        Err(e) => e,
    };
    if let Some(keys) = io::only_asked_keys_missing(&err) {
        if std::io::stdin().is_terminal() && ask(&file, &keys) {
            return io::parse_scene(&text, Some(&file), Missing::UseDefaults)
                .map_err(|e| super::report(&e));
        }
    }
    Err(super::report(&err))
}

/// Asks on the terminal whether to use the defaults for `keys`.
fn ask(file: &str, keys: &[&str]) -> bool {
    let listed: Vec<String> = keys
        .iter()
        .map(|k| format!("{k} = {}", io::asked_default(k)))
        .collect();
    err!(
        "{file} leaves out {}; use the defaults ({})? [y/N] ",
        keys.join(", "),
        listed.join(", ")
    );
    let _ = std::io::stderr().flush();
    let mut line = String::new();
    if std::io::stdin().lock().read_line(&mut line).is_err() {
        return false;
    }
    matches!(line.trim().to_ascii_lowercase().as_str(), "y" | "yes")
}
