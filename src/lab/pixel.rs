//! `POST /api/explain`: how one pixel of the picture got its colour
//! ([`crate::explain::Explanation`] as JSON).

use serde::Deserialize;
use serde_json::value::RawValue;

use super::http::Response;
use super::request::{
    check_lab_size, check_triangles, default_height, default_width, overrides, parse_body,
    request_scene, side,
};
use crate::error::{Error, ErrorCode, Problem};
use crate::explain::explain;
use crate::io::Missing;
use crate::render::RenderOptions;

/// `POST /api/explain`: which pixel of which picture.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExplainRequest<'a> {
    /// The scene, as for [`super::picture::RenderRequest::scene`].
    #[serde(borrow)]
    pub scene: &'a RawValue,
    /// Width of the picture in pixels (default 800).
    #[serde(default = "default_width")]
    pub width: u64,
    /// Height of the picture in pixels (default 600).
    #[serde(default = "default_height")]
    pub height: u64,
    /// Pixel column, 0 at the left.
    pub x: u64,
    /// Pixel row, 0 at the top.
    pub y: u64,
    /// Overrides the scene's lighting model.
    #[serde(default)]
    pub lighting: Option<String>,
    /// Overrides the scene's shading model.
    #[serde(default)]
    pub shading: Option<String>,
    /// Apply the sRGB curve.
    #[serde(default)]
    pub gamma: bool,
}

/// Answers `POST /api/explain`.
pub(crate) fn api_explain(body: &[u8]) -> Response<'static> {
    let req: ExplainRequest<'_> = match parse_body(body) {
        Ok(r) => r,
        Err(resp) => return resp,
    };
    let run = || -> Result<Vec<u8>, Error> {
        let (w, h) = (side(req.width), side(req.height));
        check_lab_size(w, h)?;
        let mut problems = Vec::new();
        if req.x >= u64::from(w) {
            problems.push(
                Problem::new(ErrorCode::TypeMismatch, format!("0 ≤ x < {w} (the width)"))
                    .field("x")
                    .value(req.x.to_string()),
            );
        }
        if req.y >= u64::from(h) {
            problems.push(
                Problem::new(ErrorCode::TypeMismatch, format!("0 ≤ y < {h} (the height)"))
                    .field("y")
                    .value(req.y.to_string()),
            );
        }
        if !problems.is_empty() {
            return Err(Error { problems });
        }
        let (lighting, shading) = overrides(req.lighting.as_deref(), req.shading.as_deref())?;
        let scene = request_scene(req.scene, Missing::UseDefaults)?;
        check_triangles(&scene)?;
        let opts = RenderOptions {
            width: w,
            height: h,
            lighting,
            shading,
            gamma: req.gamma,
        };
        let explanation = explain(&scene, &opts, req.x as u32, req.y as u32)?;
        serde_json::to_vec(&explanation)
            .map_err(|e| Error::new(ErrorCode::Internal, format!("JSON encoding failed: {e}")))
    };
    match run() {
        Ok(json) => Response::json(200, json),
        Err(err) => Response::refused(&err),
    }
}
