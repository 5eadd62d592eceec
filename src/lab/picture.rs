//! `POST /api/render`: the picture, one panel or a compare grid, as raw
//! RGBA bytes or a PNG, with headers describing its panels.

use serde::Deserialize;
use serde_json::value::RawValue;

use super::buffers::Buffers;
use super::http::{Body, Response};
use super::request::{
    check_lab_size, check_triangles, default_height, default_width, overrides, parse_body,
    request_scene, short, side,
};
use super::Shared;
use crate::compare::CompareBy;
use crate::error::{Error, ErrorCode, Problem};
use crate::io::{names, Missing};
use crate::picture::encode::encode_rgb;
use crate::render::{Channel, RenderOptions, View};
use crate::scene::{LightingModel, Scene, ShadingModel};

/// `POST /api/render`: a scene and how to draw it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderRequest<'a> {
    /// The scene, as a scene-file JSON object (or a string holding a scene file).
    #[serde(borrow)]
    pub scene: &'a RawValue,
    /// Width of one panel in pixels (default 800).
    #[serde(default = "default_width")]
    pub width: u64,
    /// Height of one panel in pixels (default 600).
    #[serde(default = "default_height")]
    pub height: u64,
    /// Overrides the scene's lighting model.
    #[serde(default)]
    pub lighting: Option<String>,
    /// Overrides the scene's shading model.
    #[serde(default)]
    pub shading: Option<String>,
    /// `lighting`, `shading` or `both`: a grid of panels, one per model.
    #[serde(default)]
    pub compare: Option<String>,
    /// Apply the sRGB curve (docs/MODELS.md#conventions).
    #[serde(default)]
    pub gamma: bool,
    /// `rgba` (default: raw bytes) or `png`.
    #[serde(default)]
    pub format: Option<String>,
    /// The channel drawn: `final` (default) or another of
    /// [`Channel::ALL`]'s names (docs/MODELS.md#channels).
    #[serde(default)]
    pub channel: Option<String>,
    /// Only this light's contribution.
    #[serde(default)]
    pub light: Option<usize>,
}

/// The panels of a picture: columns, rows, and each panel's models and
/// channel (`None`: the request's own).
struct Layout {
    columns: u32,
    rows: u32,
    panels: Vec<(LightingModel, ShadingModel, Option<Channel>)>,
}

/// The `compare` of a request: none, or which models the panels vary
/// (the same choice as `lightlab compare --by`).
fn compare_by(compare: Option<&str>) -> Result<Option<CompareBy>, Error> {
    match compare.map(names::fold).as_deref() {
        None | Some("") | Some("none") | Some("off") => Ok(None),
        Some("lighting") => Ok(Some(CompareBy::Lighting)),
        Some("shading") => Ok(Some(CompareBy::Shading)),
        Some("both") => Ok(Some(CompareBy::Both)),
        Some("channel") => Ok(Some(CompareBy::Channel)),
        Some(_) => Err(Error::one(
            Problem::new(
                ErrorCode::TypeMismatch,
                "one of off, lighting, shading, both, channel",
            )
            .field("compare")
            .value(short(compare.unwrap_or_default())),
        )),
    }
}

fn layout(
    compare: Option<&str>,
    scene: &Scene,
    lighting: Option<LightingModel>,
    shading: Option<ShadingModel>,
) -> Result<Layout, Error> {
    let l0 = lighting.unwrap_or(scene.lighting);
    let s0 = shading.unwrap_or(scene.shading);
    Ok(match compare_by(compare)? {
        None => Layout {
            columns: 1,
            rows: 1,
            panels: vec![(l0, s0, None)],
        },
        Some(by) => {
            let (columns, rows) = by.grid();
            Layout {
                columns,
                rows,
                panels: by
                    .panels(l0, s0)
                    .into_iter()
                    .map(|p| {
                        let channel = (by == CompareBy::Channel).then_some(p.channel);
                        (p.lighting, p.shading, channel)
                    })
                    .collect(),
            }
        }
    })
}

/// Answers `POST /api/render`.
pub(crate) fn api_render<'b>(body: &[u8], shared: &Shared, bufs: &'b mut Buffers) -> Response<'b> {
    let req: RenderRequest<'_> = match parse_body(body) {
        Ok(r) => r,
        Err(resp) => return resp,
    };
    match render_request(&req, shared, bufs) {
        Ok(resp) => resp,
        Err(err) => Response::refused(&err),
    }
}

/// Encodes 8-bit RGB pixels as PNG into `out`, with the renderer's own
/// encoder ([`encode_rgb`]: the one `lightlab render` writes with).
/// The size is checked before drawing, so a failure is the lab's own.
fn encode_png(rgb: &[u8], width: u32, height: u32, out: &mut Vec<u8>) -> Result<(), Error> {
    *out = encode_rgb(width, height, rgb).map_err(|e| {
        let why: Vec<&str> = e.problems.iter().map(|p| p.rule.as_str()).collect();
        Error::new(ErrorCode::Internal, why.join("; "))
    })?;
    Ok(())
}

fn render_request<'b>(
    req: &RenderRequest<'_>,
    shared: &Shared,
    bufs: &'b mut Buffers,
) -> Result<Response<'b>, Error> {
    let (pw, ph) = (side(req.width), side(req.height));
    check_lab_size(pw, ph)?;
    let png = match req.format.as_deref().map(names::fold).as_deref() {
        None | Some("rgba") | Some("raw") => false,
        Some("png") => true,
        Some(_) => {
            return Err(Error::one(
                Problem::new(ErrorCode::InvalidFileType, "one of rgba, png")
                    .field("format")
                    .value(short(req.format.as_deref().unwrap_or_default())),
            ))
        }
    };
    let (lighting, shading) = overrides(req.lighting.as_deref(), req.shading.as_deref())?;
    let channel = req
        .channel
        .as_deref()
        .map_or(Ok(Channel::Final), |c| Channel::parse(c, "channel"))?;
    let scene = request_scene(req.scene, Missing::UseDefaults)?;
    check_triangles(&scene)?;
    let view = View {
        channel,
        light: req.light,
    };
    view.check(scene.lights.len(), "light")?;
    let layout = layout(req.compare.as_deref(), &scene, lighting, shading)?;
    let (w, h) = (
        pw.saturating_mul(layout.columns),
        ph.saturating_mul(layout.rows),
    );
    check_lab_size(w, h)?;

    let started = std::time::Instant::now();
    let mut renderer = shared.renderers.take();
    renderer.set_view(view);
    let (w_us, pw_us, ph_us) = (w as usize, pw as usize, ph as usize);
    let channels = if png { 3 } else { 4 };
    let direct_png = png && layout.panels.len() == 1;
    if !direct_png {
        bufs.out.clear();
        bufs.out.resize(w_us * h as usize * channels, 255);
    }
    for (i, &(l, s, channel)) in layout.panels.iter().enumerate() {
        renderer.set_view(View {
            channel: channel.unwrap_or(view.channel),
            ..view
        });
        let opts = RenderOptions {
            width: pw,
            height: ph,
            lighting: Some(l),
            shading: Some(s),
            gamma: req.gamma,
        };
        let img = renderer.render(&scene, &opts)?;
        if img.width != pw || img.height != ph || img.data.len() != pw_us * ph_us * 3 {
            return Err(Error::new(
                ErrorCode::Internal,
                "the renderer returned a picture of the wrong size",
            ));
        }
        if direct_png {
            encode_png(&img.data, pw, ph, &mut bufs.png)?;
            continue;
        }
        let (col, row) = (i % layout.columns as usize, i / layout.columns as usize);
        for y in 0..ph_us {
            let src = &img.data[y * pw_us * 3..(y + 1) * pw_us * 3];
            let start = ((row * ph_us + y) * w_us + col * pw_us) * channels;
            let dst = &mut bufs.out[start..start + pw_us * channels];
            if channels == 3 {
                dst.copy_from_slice(src);
            } else {
                for (d, s) in dst.chunks_exact_mut(4).zip(src.chunks_exact(3)) {
                    d[..3].copy_from_slice(s);
                }
            }
        }
    }
    drop(renderer);
    if png && !direct_png {
        encode_png(&bufs.out, w, h, &mut bufs.png)?;
    }
    let took = started.elapsed().as_secs_f64() * 1000.0;
    let panels: Vec<String> = layout
        .panels
        .iter()
        .map(|(l, s, c)| match c {
            Some(c) => format!("{}/{}/{}", l.name(), s.name(), c.name()),
            None => format!("{}/{}", l.name(), s.name()),
        })
        .collect();
    let (content_type, body) = if png {
        ("image/png", Body::Borrowed(bufs.png.as_slice()))
    } else {
        (
            "application/octet-stream",
            Body::Borrowed(bufs.out.as_slice()),
        )
    };
    Ok(Response::ok(content_type, body)
        .header("X-Width", w.to_string())
        .header("X-Height", h.to_string())
        .header("X-Columns", layout.columns.to_string())
        .header("X-Rows", layout.rows.to_string())
        .header("X-Panel-Width", pw.to_string())
        .header("X-Panel-Height", ph.to_string())
        .header("X-Panels", panels.join(","))
        .header("Server-Timing", format!("render;dur={took:.1}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layouts_have_one_panel_per_model() {
        let scene = Scene::default();
        let one = layout(None, &scene, None, None).unwrap();
        assert_eq!((one.columns, one.rows, one.panels.len()), (1, 1, 1));
        // Every model once, at most four a row: twelve models in 4 × 3.
        let n = LightingModel::COUNT;
        let l = layout(Some("lighting"), &scene, None, None).unwrap();
        assert_eq!((l.columns, l.rows, l.panels.len()), (4, 3, n));
        assert!(l.panels.len() <= (l.columns * l.rows) as usize);
        let s = layout(Some("Shading"), &scene, None, None).unwrap();
        assert_eq!((s.columns, s.rows, s.panels.len()), (3, 1, 3));
        // A row per lighting model, a column per shading model.
        let b = layout(Some("both"), &scene, None, None).unwrap();
        assert_eq!((b.columns, b.rows as usize, b.panels.len()), (3, n, 3 * n));
        assert_eq!(
            b.panels[3],
            (LightingModel::ALL[1], ShadingModel::Flat, None)
        );
        // Every channel, four a row, each panel naming its own.
        let c = layout(Some("channel"), &scene, None, None).unwrap();
        assert_eq!((c.columns, c.panels.len()), (4, Channel::ALL.len()));
        assert_eq!(c.panels[4].2, Some(Channel::ALL[4]));
        assert!(layout(Some("colour"), &scene, None, None).is_err());
    }
}
