//! `POST /api/check`: a scene file's text validated as `lightlab check`
//! does, with the keys the page may offer defaults for.

use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use super::http::Response;
use super::request::{parse_body, short};
use crate::error::{ErrorCode, Problem};
use crate::io::{asked_default, only_asked_keys_missing, parse_scene, scene_to_json, Missing};
use crate::scene::Scene;

/// `POST /api/check`: the text of a scene file to validate.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckRequest {
    /// The scene file's text (comments and trailing commas allowed).
    pub text: String,
    /// Apply the defaults for a missing room size or model.
    #[serde(default)]
    pub defaults: bool,
    /// The file's name, used in the problems.
    #[serde(default)]
    pub file: Option<String>,
}

/// The answer of `POST /api/check`.
#[derive(Debug, Serialize)]
pub struct CheckAnswer {
    /// Whether the scene is valid.
    pub ok: bool,
    /// The scene as scene-file JSON (when valid).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scene: Option<Box<RawValue>>,
    /// Everything wrong with it (when invalid).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub problems: Vec<Problem>,
    /// When the only problems are a missing room size or model (the keys
    /// docs/SCENE_FORMAT.md#error-codes asks about): those keys. The page then asks whether to use
    /// the defaults and, on yes, checks again with `defaults: true`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub missing: Vec<String>,
    /// The default each of `missing` would take.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub defaults: Vec<AskedDefault>,
}

/// A key the page asks about and the default it would take.
#[derive(Debug, Serialize)]
pub struct AskedDefault {
    /// The key, e.g. `Width`.
    pub key: String,
    /// Its default, as shown to the user, e.g. `10` or `Gouraud`.
    pub default: String,
}

/// Answers `POST /api/check`.
pub(crate) fn api_check(body: &[u8]) -> Response<'static> {
    let req: CheckRequest = match parse_body(body) {
        Ok(r) => r,
        Err(resp) => return resp,
    };
    let file = req.file.as_deref().map(short);
    let missing = if req.defaults {
        Missing::UseDefaults
    } else {
        Missing::Refuse
    };
    let answer = match parse_scene(&req.text, file.as_deref(), missing) {
        Ok(scene) => CheckAnswer {
            ok: true,
            scene: Some(scene_raw(&scene)),
            problems: Vec::new(),
            missing: Vec::new(),
            defaults: Vec::new(),
        },
        Err(err) => {
            // docs/SCENE_FORMAT.md#error-codes: when only the size or the models are missing, the
            // page asks whether to use the defaults.
            let asked = if req.defaults {
                None
            } else {
                only_asked_keys_missing(&err)
            };
            let defaults = asked
                .iter()
                .flatten()
                .map(|k| AskedDefault {
                    key: (*k).to_string(),
                    default: asked_default(k),
                })
                .collect();
            CheckAnswer {
                ok: false,
                scene: None,
                problems: err.problems,
                missing: asked
                    .unwrap_or_default()
                    .into_iter()
                    .map(str::to_string)
                    .collect(),
                defaults,
            }
        }
    };
    let status = if answer.ok { 200 } else { 422 };
    match serde_json::to_vec(&answer) {
        Ok(json) => Response::json(status, json),
        Err(e) => Response::problem(
            500,
            Problem::new(ErrorCode::Internal, format!("JSON encoding failed: {e}")),
        ),
    }
}

/// The scene as scene-file JSON, ready to embed in an answer.
fn scene_raw(scene: &Scene) -> Box<RawValue> {
    let json = scene_to_json(scene);
    RawValue::from_string(json).unwrap_or_else(|_| {
        RawValue::from_string("{}".into()).expect("an empty object is valid JSON")
    })
}
