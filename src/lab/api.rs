//! The lab's routes and JSON API.

use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use super::assets;
use super::http::{Body, Request, Response};
use super::Shared;
use crate::compare::CompareBy;
use crate::error::{Error, ErrorCode, Problem};
use crate::explain::explain;
use crate::io::{
    asked_default, names, only_asked_keys_missing, parse_scene, scene_to_json, Missing,
};
use crate::render::encode::encode_rgb;
use crate::render::{check_size, Channel, RenderOptions, View};
use crate::scene::{LightingModel, Scene, ShadingModel};

/// Buffers a connection keeps from request to request.
#[derive(Default)]
pub(crate) struct Buffers {
    /// The request body.
    pub body: Vec<u8>,
    /// The picture being sent (RGBA, or RGB on its way to PNG).
    pub out: Vec<u8>,
    /// The PNG being sent.
    pub png: Vec<u8>,
}

impl Buffers {
    /// Buffers over this many bytes are let go after the answer, so one
    /// large picture does not keep its memory for the connection's life.
    const KEEP_BYTES: usize = 8 << 20;

    /// Lets go of any buffer that grew past [`Buffers::KEEP_BYTES`].
    pub fn trim(&mut self) {
        for b in [&mut self.body, &mut self.out, &mut self.png] {
            if b.capacity() > Self::KEEP_BYTES {
                *b = Vec::new();
            }
        }
    }
}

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

/// `POST /api/explain`: which pixel of which picture.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExplainRequest<'a> {
    /// The scene, as for [`RenderRequest::scene`].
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

pub(super) fn default_width() -> u64 {
    800
}

pub(super) fn default_height() -> u64 {
    600
}

/// Routes one request.
pub(crate) fn handle<'b>(
    req: &Request<'_>,
    shared: &Shared,
    bufs: &'b mut Buffers,
) -> Response<'b> {
    let get = matches!(req.method, "GET" | "HEAD");
    let post = req.method == "POST";
    match req.path {
        "/" | "/index.html" if get => Response::ok(
            "text/html; charset=utf-8",
            Body::Static(assets::INDEX_HTML.as_bytes()),
        ),
        "/app.js" if get => Response::ok(
            "text/javascript; charset=utf-8",
            Body::Static(assets::APP_JS.as_bytes()),
        ),
        "/code.js" if get => Response::ok(
            "text/javascript; charset=utf-8",
            Body::Static(assets::CODE_JS.as_bytes()),
        ),
        "/plots.js" if get => Response::ok(
            "text/javascript; charset=utf-8",
            Body::Static(assets::PLOTS_JS.as_bytes()),
        ),
        "/style.css" if get => Response::ok(
            "text/css; charset=utf-8",
            Body::Static(assets::STYLE_CSS.as_bytes()),
        ),
        "/favicon.ico" if get => Response::ok(
            "image/svg+xml",
            Body::Static(assets::FAVICON_SVG.as_bytes()),
        ),
        "/api/scene" if get => Response::json(200, shared.scene_json.clone().into_bytes()),
        "/api/models" if get => Response::json(200, super::catalogue::catalogue_json()),
        "/api/render" if post => api_render(req.body, shared, bufs),
        "/api/explain" if post => api_explain(req.body),
        "/api/check" if post => api_check(req.body),
        "/api/export" if post => super::export::api_export(req.body),
        "/api/plots" if post => super::plots::api_plots(req.body),
        "/" | "/index.html" | "/app.js" | "/code.js" | "/plots.js" | "/style.css" | "/favicon.ico"
        | "/api/scene"
        | "/api/models" => {
            wrong_method(req, "GET, HEAD")
        }
        "/api/render" | "/api/explain" | "/api/check" | "/api/export" | "/api/plots" => {
            wrong_method(req, "POST")
        }
        _ => Response::problem(
            404,
            Problem::new(
                ErrorCode::NotFound,
                "no such page; the lab serves /, /app.js, /code.js, /plots.js, /style.css, /api/scene, /api/models, /api/render, /api/explain, /api/check, /api/export and /api/plots",
            )
            .field("path")
            .value(short(req.path)),
        ),
    }
}

fn wrong_method(req: &Request<'_>, allow: &'static str) -> Response<'static> {
    Response::problem(
        405,
        Problem::new(
            ErrorCode::MethodNotAllowed,
            format!("{} accepts {allow}", short(req.path)),
        )
        .field("method")
        .value(short(req.method)),
    )
    .header("Allow", allow)
}

/// At most 200 characters of `s`, for echoing back in problems.
fn short(s: &str) -> String {
    if s.chars().count() <= 200 {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(200).collect();
        t.push('…');
        t
    }
}

/// Parses a JSON request body; a failure is a 400 answer.
pub(super) fn parse_body<'a, T: Deserialize<'a>>(body: &'a [u8]) -> Result<T, Response<'static>> {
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
pub(super) fn request_scene(raw: &RawValue, missing: Missing) -> Result<Scene, Error> {
    let text = raw.get();
    if text.starts_with('"') {
        let file: String = serde_json::from_str(text).map_err(|e| Error::one(body_problem(&e)))?;
        parse_scene(&file, Some("scene"), missing)
    } else {
        parse_scene(text, Some("scene"), missing)
    }
}

/// The model overrides of a request, or the problems with them.
pub(super) fn overrides(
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
pub(super) fn side(v: u64) -> u32 {
    u32::try_from(v).unwrap_or(u32::MAX)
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

fn api_render<'b>(body: &[u8], shared: &Shared, bufs: &'b mut Buffers) -> Response<'b> {
    let req: RenderRequest<'_> = match parse_body(body) {
        Ok(r) => r,
        Err(resp) => return resp,
    };
    match render_request(&req, shared, bufs) {
        Ok(resp) => resp,
        Err(err) => Response::refused(&err),
    }
}

/// Checks the size of a whole picture: docs/MODELS.md#camera's limit, then the lab's own.
pub(super) fn check_lab_size(width: u32, height: u32) -> Result<(), Error> {
    check_size(width, height)?;
    if width > super::MAX_SIDE || height > super::MAX_SIDE {
        return Err(Error::one(
            Problem::new(
                ErrorCode::ImageTooLarge,
                format!(
                    "the lab draws pictures of at most {0}x{0} pixels (a whole compare grid included)",
                    super::MAX_SIDE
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
pub(super) fn check_triangles(scene: &Scene) -> Result<(), Error> {
    let total: u64 = scene
        .objects
        .iter()
        .map(|o| o.shape.triangle_count(o.effective_detail()))
        .fold(0, u64::saturating_add);
    if total > super::MAX_TRIANGLES {
        return Err(Error::one(
            Problem::new(
                ErrorCode::InvalidMesh,
                format!(
                    "the lab draws scenes of at most {} triangles in all; lower the objects' detail",
                    super::MAX_TRIANGLES
                ),
            )
            .field("Object")
            .value(format!("{total} triangles")),
        ));
    }
    Ok(())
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

fn api_explain(body: &[u8]) -> Response<'static> {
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

fn api_check(body: &[u8]) -> Response<'static> {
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

#[cfg(test)]
mod tests {
    use super::*;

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
