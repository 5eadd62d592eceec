//! `POST /api/export`: the lab's Code view. The scene and models the page
//! shows, as the GLSL and WGSL `lightlab export` writes, and the
//! standalone WebGL2 page for download.

use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use super::http::Response;
use super::request::{
    check_lab_size, check_triangles, default_height, default_width, overrides, parse_body,
    request_scene, side,
};
use crate::error::{Error, ErrorCode, Problem};
use crate::export::{Export, Format};
use crate::io::Missing;
use crate::render::RenderOptions;

/// `POST /api/export`: a scene, how it is drawn, and what to export.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExportRequest<'a> {
    /// The scene, as for `POST /api/render`.
    #[serde(borrow)]
    pub scene: &'a RawValue,
    /// Picture width in pixels (default 800).
    #[serde(default = "default_width")]
    pub width: u64,
    /// Picture height in pixels (default 600).
    #[serde(default = "default_height")]
    pub height: u64,
    /// Overrides the scene's lighting model.
    #[serde(default)]
    pub lighting: Option<String>,
    /// Overrides the scene's shading model.
    #[serde(default)]
    pub shading: Option<String>,
    /// Apply the sRGB curve.
    #[serde(default)]
    pub gamma: bool,
    /// `code` (default: the GLSL and WGSL as JSON) or `html` (the page).
    #[serde(default)]
    pub format: Option<String>,
}

/// The answer for `format: "code"`.
#[derive(Debug, Serialize)]
struct Code {
    /// `#version 330 core` vertex shader.
    vertex: String,
    /// `#version 330 core` fragment shader.
    fragment: String,
    /// The WGSL module.
    wgsl: String,
    /// The lighting and shading models' names.
    lighting: &'static str,
    shading: &'static str,
}

/// Answers `POST /api/export`.
pub(crate) fn api_export(body: &[u8]) -> Response<'static> {
    let req: ExportRequest<'_> = match parse_body(body) {
        Ok(r) => r,
        Err(resp) => return resp,
    };
    let format = match req.format.as_deref().map(str::trim) {
        None | Some("code") => None,
        Some(name) if Format::from_name(name) == Some(Format::Html) => Some(Format::Html),
        Some(other) => {
            return Response::problem(
                400,
                Problem::new(ErrorCode::TypeMismatch, "one of code, html")
                    .field("format")
                    .value(other.chars().take(200).collect::<String>()),
            )
        }
    };
    let run = || -> Result<Export, Error> {
        let (w, h) = (side(req.width), side(req.height));
        check_lab_size(w, h)?;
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
        Export::new(&scene, &opts, "the lab's scene")
    };
    let export = match run() {
        Ok(e) => e,
        Err(err) => return Response::refused(&err),
    };
    match format {
        Some(_) => {
            let name = format!(
                "lightlab-{}-{}.html",
                export.spec.lighting.name(),
                export.spec.shading.name()
            );
            Response::ok(
                "text/html; charset=utf-8",
                super::http::Body::Owned(export.html().into_bytes()),
            )
            .header(
                "Content-Disposition",
                format!("attachment; filename=\"{name}\""),
            )
        }
        None => {
            let (vertex, fragment) = export.glsl();
            let code = Code {
                vertex,
                fragment,
                wgsl: export.wgsl(),
                lighting: export.spec.lighting.title(),
                shading: export.spec.shading.title(),
            };
            match serde_json::to_vec(&code) {
                Ok(json) => Response::json(200, json),
                Err(e) => Response::problem(
                    500,
                    Problem::new(ErrorCode::Internal, format!("JSON encoding failed: {e}")),
                ),
            }
        }
    }
}
