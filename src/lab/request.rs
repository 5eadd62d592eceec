//! What every route does with its request: the JSON body read into its
//! request type, the scene and the model overrides it carries, and the
//! lab's limits on the picture and the scene.

use serde::Deserialize;
use serde_json::value::RawValue;

use super::http::Response;
use super::{MAX_SIDE, MAX_TRIANGLES};
use crate::error::{Error, ErrorCode, Problem};
use crate::io::{names, parse_scene, Missing};
use crate::render::check_size;
use crate::scene::{LightingModel, Scene, ShadingModel};

/// The width of a picture a request leaves out, in pixels.
pub(crate) fn default_width() -> u64 {
    800
}

/// The height of a picture a request leaves out, in pixels.
pub(crate) fn default_height() -> u64 {
    600
}

/// Parses a JSON request body; a failure is a 400 answer.
pub(crate) fn parse_body<'a, T: Deserialize<'a>>(body: &'a [u8]) -> Result<T, Response<'static>> {
    if body.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(Response::problem(
            400,
            Problem::new(
                ErrorCode::FileEmpty,
                "the request body must be a JSON object",
            )
            .field("body"),
        ));
    }
    serde_json::from_slice(body).map_err(|e| Response::problem(400, body_problem(&e)))
}

/// A serde_json error as a problem in the request body.
fn body_problem(e: &serde_json::Error) -> Problem {
    use serde_json::error::Category;
    let full = e.to_string();
    // serde_json appends " at line L column C"; the problem has its own place.
    let msg = match full.rfind(" at line ") {
        Some(i) => full[..i].to_string(),
        None => full,
    };
    let quoted = || msg.split('`').nth(1).map(str::to_string);
    let (code, field) = match e.classify() {
        Category::Syntax | Category::Eof | Category::Io => (ErrorCode::ParseError, None),
        Category::Data if msg.starts_with("missing field") => (ErrorCode::MissingField, quoted()),
        Category::Data if msg.starts_with("unknown field") => (ErrorCode::UnknownField, quoted()),
        Category::Data => (ErrorCode::TypeMismatch, None),
    };
    let mut p = Problem::new(code, format!("request body: {msg}"))
        .field(field.unwrap_or_else(|| "body".into()));
    if e.line() > 0 {
        p = p.at(e.line(), e.column());
    }
    p
}

/// The scene sent with a request: an object goes to `parse_scene` as it was
/// written; a string is taken as a scene file's text.
pub(crate) fn request_scene(raw: &RawValue, missing: Missing) -> Result<Scene, Error> {
    let text = raw.get();
    if text.starts_with('"') {
        let file: String = serde_json::from_str(text).map_err(|e| Error::one(body_problem(&e)))?;
        parse_scene(&file, Some("scene"), missing)
    } else {
        parse_scene(text, Some("scene"), missing)
    }
}

/// The model overrides of a request, or the problems with them.
pub(crate) fn overrides(
    lighting: Option<&str>,
    shading: Option<&str>,
) -> Result<(Option<LightingModel>, Option<ShadingModel>), Error> {
    let mut problems = Vec::new();
    let l = lighting.and_then(|name| {
        names::lighting_model(name, "lighting")
            .map_err(|e| problems.extend(e.problems))
            .ok()
    });
    let s = shading.and_then(|name| {
        names::shading_model(name, "shading")
            .map_err(|e| problems.extend(e.problems))
            .ok()
    });
    if problems.is_empty() {
        Ok((l, s))
    } else {
        Err(Error { problems })
    }
}

/// A size from a request as a `u32` (anything larger is refused by
/// `check_size` just the same).
pub(crate) fn side(v: u64) -> u32 {
    u32::try_from(v).unwrap_or(u32::MAX)
}

/// Checks the size of a whole picture: docs/MODELS.md#camera's limit, then the lab's own.
pub(crate) fn check_lab_size(width: u32, height: u32) -> Result<(), Error> {
    check_size(width, height)?;
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(Error::one(
            Problem::new(
                ErrorCode::ImageTooLarge,
                format!(
                    "the lab draws pictures of at most {0}x{0} pixels (a whole compare grid included)",
                    MAX_SIDE
                ),
            )
            .field("size")
            .value(format!("{width}x{height}")),
        ));
    }
    Ok(())
}

/// Checks the scene's size in triangles against the lab's budget, so one
/// request cannot make the server tessellate gigabytes (each shape alone is
/// already bounded by docs/SCENE_FORMAT.md; 64 of them at their finest are not).
pub(crate) fn check_triangles(scene: &Scene) -> Result<(), Error> {
    let total: u64 = scene
        .objects
        .iter()
        .map(|o| o.shape.triangle_count(o.effective_detail()))
        .fold(0, u64::saturating_add);
    if total > MAX_TRIANGLES {
        return Err(Error::one(
            Problem::new(
                ErrorCode::InvalidMesh,
                format!(
                    "the lab draws scenes of at most {} triangles in all; lower the objects' detail",
                    MAX_TRIANGLES
                ),
            )
            .field("Object")
            .value(format!("{total} triangles")),
        ));
    }
    Ok(())
}

/// At most 200 characters of `s`, for echoing back in problems.
pub(crate) fn short(s: &str) -> String {
    if s.chars().count() <= 200 {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(200).collect();
        t.push('…');
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lab::check::CheckRequest;

    #[test]
    fn model_names_follow_the_scene_file_rules() {
        assert_eq!(
            names::lighting_model("Blinn_Phong", "lighting"),
            Ok(LightingModel::BlinnPhong)
        );
        assert_eq!(
            names::lighting_model("diffuse-wrap", "lighting"),
            Ok(LightingModel::HalfLambert)
        );
        assert_eq!(
            names::lighting_model("toon", "lighting"),
            Ok(LightingModel::Toon)
        );
        let e = names::lighting_model("phongg", "lighting").unwrap_err();
        let p = &e.problems[0];
        assert_eq!(p.code, ErrorCode::InvalidLightingModel);
        assert!(p.rule.contains("did you mean `Phong`"), "{}", p.rule);
        assert_eq!(
            names::shading_model("GOURAUD", "shading"),
            Ok(ShadingModel::Gouraud)
        );
        assert!(names::shading_model("smooth", "shading").is_err());
    }

    #[test]
    fn body_errors_name_the_field() {
        let e = serde_json::from_str::<CheckRequest>("{}").unwrap_err();
        let p = body_problem(&e);
        assert_eq!(p.code, ErrorCode::MissingField);
        assert_eq!(p.field.as_deref(), Some("text"));
        let e = serde_json::from_str::<CheckRequest>("{\"text\": 1}").unwrap_err();
        assert_eq!(body_problem(&e).code, ErrorCode::TypeMismatch);
        let e = serde_json::from_str::<CheckRequest>("{\"text\": ").unwrap_err();
        assert_eq!(body_problem(&e).code, ErrorCode::ParseError);
        let e = serde_json::from_str::<CheckRequest>("{\"text\": \"\", \"txet\": 1}").unwrap_err();
        let p = body_problem(&e);
        assert_eq!(p.code, ErrorCode::UnknownField);
        assert_eq!(p.field.as_deref(), Some("txet"));
    }
}
