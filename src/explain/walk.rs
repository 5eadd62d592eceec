//! The walk that explains a pixel: it finds what the pixel shows and
//! fills the [`Explanation`] with the lighting model's every step.

use crate::lighting::params::Param;
use glam::Vec3;

use super::document::{
    Combine, Evaluation, Explanation, LightContribution, MaterialInfo, NormalInfo, PolygonInfo,
    RayInfo, SurfaceInfo, Term, Terms, VertexInfo, BACKGROUND, FORMAT_VERSION,
};
use super::{num, rgb};
use crate::error::{Error, ErrorCode, Problem, Result};
use crate::lighting::light::LightSample;
use crate::lighting::models::{Step, Steps};
use crate::lighting::{
    half_vector, reflect, shade_traced, view_vector, worked_steps, LightTerms, PreparedLight,
    PreparedMaterial, Trace,
};
use crate::render::prepare::SurfaceKind;
use crate::render::shade::{flat_fragment, gouraud_fragment, phong_fragment, to_rgb8};
use crate::render::{RenderOptions, Renderer};
use crate::scene::{Falloff, LightType, LightingModel, Scene, ShadingModel};

/// Records every light's terms as the lighting model computes them.
#[derive(Debug, Default)]
struct Recorder {
    lights: Vec<(usize, LightTerms, Option<LightSample>)>,
}

impl Trace for Recorder {
    fn light(&mut self, index: usize, terms: &LightTerms, sample: Option<&LightSample>) {
        self.lights.push((index, *terms, sample.copied()));
    }
}

/// Explains pixel (x, y) of `scene` rendered with `options`: renders the
/// scene, then [`explain_rendered`].
pub fn explain(scene: &Scene, options: &RenderOptions, x: u32, y: u32) -> Result<Explanation> {
    check_pixel(options, x, y)?;
    let mut renderer = Renderer::new();
    renderer.render(scene, options)?;
    explain_rendered(&renderer, scene, options, x, y)
}

/// Refuses a pixel outside the image.
fn check_pixel(options: &RenderOptions, x: u32, y: u32) -> Result<()> {
    options.check()?;
    if x >= options.width || y >= options.height {
        return Err(Error::one(
            Problem::new(
                ErrorCode::TypeMismatch,
                format!(
                    "the pixel must lie in the {}x{} image: 0 ≤ X < {}, 0 ≤ Y < {}",
                    options.width, options.height, options.width, options.height
                ),
            )
            .field("pixel")
            .value(format!("{x},{y}")),
        ));
    }
    Ok(())
}

/// Explains pixel (x, y) of the frame `renderer` has just rendered of
/// `scene` with `options` (they must be the scene and options of that frame:
/// the object shapes, the size and the gamma setting are read from them).
pub fn explain_rendered(
    renderer: &Renderer,
    scene: &Scene,
    options: &RenderOptions,
    x: u32,
    y: u32,
) -> Result<Explanation> {
    check_pixel(options, x, y)?;
    let image = renderer.image();
    let camera = match renderer.camera() {
        Some(c) if image.width == options.width && image.height == options.height => *c,
        _ => {
            return Err(Error::new(
                ErrorCode::NoDataToWrite,
                "the renderer has no frame of the requested size to explain",
            ))
        }
    };
    let g = renderer.geometry();
    let l = renderer.lighting();
    let ray = camera.pixel_ray(x, y);
    let mut e = Explanation {
        version: FORMAT_VERSION,
        pixel: [x, y],
        size: [options.width, options.height],
        lighting: l.model,
        shading: l.shading,
        gamma: options.gamma,
        eye: l.eye.to_array(),
        ray: RayInfo {
            origin: ray.origin.to_array(),
            direction: ray.direction.to_array(),
        },
        hit: false,
        background: BACKGROUND,
        surface: None,
        polygon: None,
        p: None,
        distance: None,
        barycentrics: None,
        vertices: Vec::new(),
        normal: None,
        material: None,
        evaluations: Vec::new(),
        combine: None,
        colour: None,
        output: "nothing is hit: the background colour".to_string(),
        final_colour: BACKGROUND,
    };
    let Some(f) = renderer.fragment_at(x, y) else {
        return Ok(e);
    };
    let tri = f.triangle;
    let surface = &g.surfaces[tri.surface as usize];
    let m = &l.materials[tri.surface as usize];
    let polygon = tri.polygon as usize;
    let local_polygon = tri.polygon - surface.first_polygon;
    let p = f.position(g);
    let bary = f.bary;
    let weights = [bary.x, bary.y, bary.z];

    e.hit = true;
    e.surface = Some(surface_info(surface.kind, scene));
    let corners = surface.mesh.polygon_indices(local_polygon as usize);
    let local: Vec<u32> = tri.v.iter().map(|&v| v - surface.first_vertex).collect();
    let part = u32::from(corners.len() == 4 && local[1] == corners[2]);
    e.polygon = Some(PolygonInfo {
        index: local_polygon,
        kind: if corners.len() == 4 {
            "quad"
        } else {
            "triangle"
        },
        part,
        triangle: f.triangle_index,
        face_normal: g.polygon_normals[polygon].to_array(),
        centroid: g.centroids[polygon].to_array(),
    });
    e.p = Some(p.to_array());
    e.distance = Some((p - l.eye).length());
    e.barycentrics = Some(weights);
    e.vertices = (0..3)
        .map(|k| VertexInfo {
            index: local[k],
            position: g.positions[tri.v[k] as usize].to_array(),
            normal: g.normals[tri.v[k] as usize].to_array(),
            weight: weights[k],
        })
        .collect();
    e.material = Some(MaterialInfo(*m));

    let lights = &l.lights[..];
    let rule = surface.normals.rule().to_string();
    let colour = match l.shading {
        ShadingModel::Flat => {
            // docs/MODELS.md#normals-and-shading: lit once at the centroid with the surface normal.
            let (c, n) = (g.centroids[polygon], g.polygon_normals[polygon]);
            let mut rec = Recorder::default();
            let clamped = shade_traced(l.model, m, lights, l.eye, c, n, &mut rec);
            e.normal = Some(NormalInfo {
                source: "face",
                description: format!(
                    "Flat shading: the polygon's surface normal, one colour per polygon, \
                     lit once at its centroid (polygon {local_polygon})"
                ),
                rule: rule.clone(),
                n: Some(n.to_array()),
            });
            e.evaluations.push(evaluation(
                "centroid", None, 1.0, c, n, l.eye, l.model, m, lights, &rec, clamped,
            ));
            // The pixel's colour from the renderer's own fragment stage (the
            // polygon colour it lit ahead of rasterisation, equal to `clamped`).
            let colour = flat_fragment(&f, l);
            e.combine = Some(Combine {
                formula: "the polygon's colour, the same at every pixel of the polygon".into(),
                weights: vec![1.0],
                value: colour.to_array(),
            });
            colour
        }
        ShadingModel::Gouraud => {
            // docs/MODELS.md#normals-and-shading: lit at each vertex with its vertex normal; the clamped
            // colours interpolated perspective-correctly.
            for (k, (&v, &weight)) in tri.v.iter().zip(&weights).enumerate() {
                let v = v as usize;
                let (pv, nv) = (g.positions[v], g.normals[v]);
                let mut rec = Recorder::default();
                let clamped = shade_traced(l.model, m, lights, l.eye, pv, nv, &mut rec);
                e.evaluations.push(evaluation(
                    "vertex",
                    Some(k),
                    weight,
                    pv,
                    nv,
                    l.eye,
                    l.model,
                    m,
                    lights,
                    &rec,
                    clamped,
                ));
            }
            e.normal = Some(NormalInfo {
                source: "vertex",
                description: "Gouraud shading: each vertex lit with its vertex normal; the \
                              clamped vertex colours interpolated perspective-correctly with \
                              the barycentric weights"
                    .into(),
                rule: rule.clone(),
                n: None,
            });
            // The interpolation by the renderer's own fragment stage, from
            // the vertex colours it lit ahead of rasterisation (equal to the
            // evaluations' `clamped`).
            let c = gouraud_fragment(&f, l);
            e.combine = Some(Combine {
                formula: "colour = w0·c0 + w1·c1 + w2·c2 (the clamped vertex colours, \
                          perspective-correct barycentric weights)"
                    .into(),
                weights: weights.to_vec(),
                value: c.to_array(),
            });
            c
        }
        ShadingModel::Phong => {
            // docs/MODELS.md#normals-and-shading: the interpolated position and renormalised normal,
            // evaluated by the renderer's own fragment function.
            let n = f.phong_normal(g);
            let mut rec = Recorder::default();
            let clamped = phong_fragment(&f, g, l, &mut rec);
            e.normal = Some(NormalInfo {
                source: "interpolated",
                description: "Phong shading: the vertex normals interpolated \
                              perspective-correctly with the barycentric weights and \
                              renormalised, N = normalize(w0·N0 + w1·N1 + w2·N2)"
                    .into(),
                rule: rule.clone(),
                n: Some(n.to_array()),
            });
            e.evaluations.push(evaluation(
                "point", None, 1.0, p, n, l.eye, l.model, m, lights, &rec, clamped,
            ));
            e.combine = Some(Combine {
                formula: "the colour evaluated at p".into(),
                weights: vec![1.0],
                value: clamped.to_array(),
            });
            clamped
        }
    };
    e.colour = Some(colour.to_array());
    e.output = if options.gamma {
        "final = round(255 · srgb(clamp(colour, 0, 1))) per channel (docs/MODELS.md#output, --gamma)".into()
    } else {
        "final = round(255 · clamp(colour, 0, 1)) per channel (docs/MODELS.md#output)".into()
    };
    e.final_colour = to_rgb8(colour, options.gamma);
    Ok(e)
}

fn surface_info(kind: SurfaceKind, scene: &Scene) -> SurfaceInfo {
    match kind {
        SurfaceKind::Object(i) => {
            let shape = scene.objects.get(i).map_or("object", |o| o.shape.name());
            SurfaceInfo {
                kind: "object",
                object: Some(i),
                shape: Some(shape),
                wall: None,
                name: format!("{shape} (object {i})"),
            }
        }
        SurfaceKind::Room(w) => SurfaceInfo {
            kind: "room",
            object: None,
            shape: None,
            wall: Some(w.name()),
            name: w.name().to_string(),
        },
    }
}

#[allow(clippy::too_many_arguments)]
fn evaluation(
    at: &'static str,
    vertex: Option<usize>,
    weight: f32,
    p: Vec3,
    n: Vec3,
    eye: Vec3,
    model: LightingModel,
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    rec: &Recorder,
    clamped: Vec3,
) -> Evaluation {
    // V exactly as shade_traced computes it.
    let v = view_vector(eye, p);
    let mut sum = Vec3::ZERO;
    let contributions = rec
        .lights
        .iter()
        .map(|(k, terms, sample)| {
            sum += terms.sum();
            contribution(*k, &lights[*k], terms, sample.as_ref(), p, n, v, model, m)
        })
        .collect();
    Evaluation {
        at,
        vertex,
        weight,
        p: p.to_array(),
        n: n.to_array(),
        v: v.to_array(),
        lights: contributions,
        sum: sum.to_array(),
        clamped: clamped.to_array(),
    }
}

/// The docs/MODELS.md#lights formula for i(p).
fn i_formula(light: &PreparedLight) -> String {
    let base = match light.falloff {
        Falloff::InverseSquare => "I / |p − p0|²",
        Falloff::InverseLinear => "I / |p − p0|",
        Falloff::None => "I",
    };
    match light.kind {
        LightType::Point => format!("i = {base}"),
        LightType::Spotlight => format!(
            "i = {base} · clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1), \
             θ the angle between the spot direction and p − p0, inner = 0.8·outer"
        ),
        LightType::Directional => "i = I (everywhere)".into(),
        LightType::Ambient => "i = I (everywhere, no direction)".into(),
    }
}

fn unused() -> Term {
    Term {
        used: false,
        formula: None,
        substituted: None,
        note: None,
        value: [0.0; 3],
    }
}

fn term(formula: &str, substituted: String, note: Option<String>, value: Vec3) -> Term {
    Term {
        used: true,
        formula: Some(formula.to_string()),
        substituted: Some(substituted),
        note,
        value: value.to_array(),
    }
}

#[allow(clippy::too_many_arguments)]
fn contribution(
    index: usize,
    light: &PreparedLight,
    terms: &LightTerms,
    sample: Option<&LightSample>,
    p: Vec3,
    n: Vec3,
    v: Vec3,
    model: LightingModel,
    m: &PreparedMaterial,
) -> LightContribution {
    let positional = light.kind.is_positional();
    let cb_cl = format!(
        "({} ⊙ {})",
        rgb(m.colour(Param::BaseColour).to_array()),
        rgb(light.colour.to_array())
    );
    let mut c = LightContribution {
        index,
        kind: light.kind,
        position: positional.then(|| light.position.to_array()),
        direction: light.kind.is_directed().then(|| light.direction.to_array()),
        colour: light.colour.to_array(),
        intensity: light.intensity.to_array(),
        falloff: positional.then_some(light.falloff),
        i_formula: i_formula(light),
        distance: None,
        cone: None,
        i: [0.0; 3],
        l: None,
        n_dot_l: None,
        r: None,
        r_dot_v: None,
        h: None,
        n_dot_h: None,
        specular_vector: None,
        quantities: Vec::new(),
        terms: Terms {
            ambient: unused(),
            diffuse: unused(),
            specular: unused(),
        },
        sum: terms.sum().to_array(),
    };
    if light.kind == LightType::Ambient {
        // docs/MODELS.md#lighting-models: an ambient light adds ka · i · Cb ⊙ Cl in every model.
        c.i = light.intensity.to_array();
        c.terms.ambient = term(
            "ka · i · Cb ⊙ Cl",
            format!("{} · {} · {cb_cl}", num(m.number(Param::Ka)), rgb(c.i)),
            Some("an ambient light adds this in every lighting model".into()),
            terms.ambient,
        );
        return c;
    }
    let Some(s) = sample else {
        c.terms.diffuse = Term {
            note: Some("the light sits at p: no direction is defined, it adds nothing".into()),
            ..unused()
        };
        return c;
    };
    c.i = s.i.to_array();
    if positional {
        c.distance = Some(s.distance);
    }
    if light.kind == LightType::Spotlight {
        c.cone = Some(s.cone);
    }
    // The vectors of docs/MODELS.md#lighting-models, through the same functions the models use.
    let n_dot_l = n.dot(s.l);
    let r = reflect(n, s.l);
    let h = half_vector(s.l, v);
    c.l = Some(s.l.to_array());
    c.n_dot_l = Some(n_dot_l);
    c.r = Some(r.to_array());
    c.r_dot_v = Some(r.dot(v));
    c.h = Some(h.to_array());
    c.n_dot_h = Some(n.dot(h));
    let steps = worked_steps(model, m, light, p, n, v).unwrap_or_default();
    let formulas = model.descriptor().formulas;
    let Steps {
        specular_vector,
        quantities,
        ambient,
        diffuse,
        specular,
    } = steps;
    c.specular_vector = specular_vector;
    c.quantities = quantities;
    c.terms.ambient = worked(formulas.ambient, ambient, terms.ambient);
    c.terms.diffuse = worked(formulas.diffuse, diffuse, terms.diffuse);
    c.terms.specular = worked(formulas.specular, specular, terms.specular);
    c
}

/// A term from its formula and the model's worked step; unused where the
/// model has no such term.
fn worked(formula: Option<&str>, step: Option<Step>, value: Vec3) -> Term {
    match (formula, step) {
        (Some(formula), Some(step)) => term(formula, step.substituted, step.note, value),
        (Some(_), None) | (None, Some(_)) | (None, None) => unused(),
    }
}
