//! `POST /api/plots`: the lab's lobe and energy view. For the lighting
//! model and the material of the object the controls edit, the lobe in the
//! plane of incidence (polar and cartesian) and over the hemisphere (3D),
//! with V marked when the page sends the explained point's view angle, and
//! the directional albedo curve
//! with its sentence saying where the model creates or loses energy
//! (`docs/MODELS.md#directional-albedo`).

use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use super::http::Response;
use super::request::{overrides, parse_body, request_scene};
use crate::albedo::{albedo_curves, albedo_svg};
use crate::error::{Error, ErrorCode, Problem};
use crate::io::Missing;
use base64::engine::general_purpose::STANDARD;
use base64::Engine;

use crate::lobe::{lobe_3d_png, lobe_cartesian_svg, lobe_curves, lobe_svg, LobeParams, SAMPLES};

/// The size of each plot, in SVG units.
const PLOT_SIZE: (u32, u32) = (480, 300);

/// `POST /api/plots`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotsRequest<'a> {
    /// The scene, as for `POST /api/render`.
    #[serde(borrow)]
    pub scene: &'a RawValue,
    /// Overrides the scene's lighting model.
    #[serde(default)]
    pub lighting: Option<String>,
    /// The object whose material is plotted (default 0).
    #[serde(default)]
    pub object: usize,
    /// The light's angle from the normal, degrees (default 45).
    #[serde(default)]
    pub incidence: Option<f32>,
    /// An outgoing angle to mark, degrees (−90..=90, positive on the
    /// mirror side).
    #[serde(default)]
    pub view: Option<f32>,
}

/// The answer.
#[derive(Debug, Serialize)]
struct Plots {
    /// The lighting model's title.
    lighting: &'static str,
    /// The incidence plotted, degrees.
    incidence: f32,
    /// The polar lobe (SVG).
    lobe: String,
    /// The cartesian lobe (SVG).
    cartesian: String,
    /// The 3D lobe, drawn by the renderer, as a `data:image/png;base64,` URL.
    solid: String,
    /// The directional albedo curve (SVG).
    albedo: String,
    /// Where the model creates or loses energy, in a sentence.
    summary: String,
}

/// Answers `POST /api/plots`.
pub(crate) fn api_plots(body: &[u8]) -> Response<'static> {
    let req: PlotsRequest<'_> = match parse_body(body) {
        Ok(r) => r,
        Err(resp) => return resp,
    };
    let run = || -> Result<Plots, Error> {
        let (lighting, _) = overrides(req.lighting.as_deref(), None)?;
        let scene = request_scene(req.scene, Missing::UseDefaults)?;
        let model = lighting.unwrap_or(scene.lighting);
        let object = scene.objects.get(req.object).ok_or_else(|| {
            Error::one(
                Problem::new(
                    ErrorCode::InvalidOption,
                    format!("the scene has {} objects", scene.objects.len()),
                )
                .field("object")
                .value(req.object.to_string()),
            )
        })?;
        let own = LobeParams::of_material(&object.material);
        let params = LobeParams {
            incidence: req.incidence.unwrap_or(own.incidence),
            view: req.view,
            ..own
        };
        let curves = lobe_curves(&[model], &params, SAMPLES)?;
        let (w, h) = PLOT_SIZE;
        let albedo = albedo_curves(&[model], &params)?;
        Ok(Plots {
            lighting: model.title(),
            incidence: params.incidence,
            lobe: lobe_svg(&curves, &params, w, h)?,
            cartesian: lobe_cartesian_svg(&curves, &params, w, h)?,
            solid: format!(
                "data:image/png;base64,{}",
                STANDARD.encode(lobe_3d_png(&curves, &params, w, h)?.encode_png()?)
            ),
            albedo: albedo_svg(&albedo, w, h)?,
            summary: albedo.first().map(|c| c.summary()).unwrap_or_default(),
        })
    };
    match run() {
        Ok(plots) => match serde_json::to_vec(&plots) {
            Ok(json) => Response::json(200, json),
            Err(e) => Response::problem(
                500,
                Problem::new(ErrorCode::Internal, format!("JSON encoding failed: {e}")),
            ),
        },
        Err(err) => Response::refused(&err),
    }
}
