//! The 3D lobe: for every outgoing direction V over the hemisphere, the
//! point r(V)·V, r(V) the intensity the model reflects towards V (what the
//! polar plot shows in the plane of incidence, [`super::intensity_towards`]),
//! made into a mesh and drawn by lightlab's own rasteriser with Phong
//! shading, over a grey square of the surface, with N, L and the mirror
//! direction R drawn on top. The local frame is the polar plot's: N = +y,
//! the light in the xy-plane on the −x side, the mirror direction on +x.
//!
//! Several curves (models, alphas) make a grid of panels, one each.

use glam::Vec3;

use super::plot::{blank_plot, draw_title, title, LIGHT, MARGIN, VIEW};
use super::{intensity_towards, LobeCurve, LobeParams};
use crate::draw::{arrow, line, Pen};
use crate::error::Result;
use crate::geometry::{Mesh, NormalRule, PolygonKind};
use crate::lighting::models::num;
use crate::lighting::params::ParamValue;
use crate::lighting::{Falloff, LightType, Param};
use crate::render::{Camera, Image, RenderOptions, Renderer};
use crate::scene::{Colour, LightSource, LightingModel, Material, Observer, Scene, ShadingModel};
use crate::text::draw_text;

/// Rings of the mesh from the normal (θ = 0) to the horizon (θ = 90°).
pub const RINGS: u32 = 45;
/// Segments of the mesh around the normal.
pub const SEGMENTS: u32 = 120;
/// Space between panels, in pixels.
const GAP: u32 = 4;

/// The outgoing direction at polar angle `theta` from N and azimuth `phi`
/// from the mirror side (radians): V = (sin θ cos φ, cos θ, sin θ sin φ).
pub fn direction(theta: f32, phi: f32) -> Vec3 {
    Vec3::new(
        theta.sin() * phi.cos(),
        theta.cos(),
        theta.sin() * phi.sin(),
    )
}

/// The lobe of `model` under `params` as a mesh of quads: vertex (ring,
/// segment) at r(V)·V, wound so that the surface faces away from the
/// point of incidence. Returns the mesh and the largest r.
pub fn lobe_mesh(model: LightingModel, params: &LobeParams) -> Result<(Mesh, f32)> {
    let mut positions = Vec::with_capacity(((RINGS + 1) * SEGMENTS) as usize);
    let mut largest = 0.0f32;
    for ring in 0..=RINGS {
        let theta = std::f32::consts::FRAC_PI_2 * ring as f32 / RINGS as f32;
        for seg in 0..SEGMENTS {
            let phi = std::f32::consts::TAU * seg as f32 / SEGMENTS as f32;
            let v = direction(theta, phi);
            let r = intensity_towards(model, params, v);
            let r = if r.is_finite() { r.max(0.0) } else { 0.0 };
            largest = largest.max(r);
            positions.push(v * r);
        }
    }
    let at = |ring: u32, seg: u32| ring * SEGMENTS + seg % SEGMENTS;
    let mut indices = Vec::with_capacity((RINGS * SEGMENTS * 4) as usize);
    for ring in 0..RINGS {
        for seg in 0..SEGMENTS {
            // (θ, φ), (θ, φ+), (θ+, φ+), (θ+, φ): counter-clockwise seen
            // from outside.
            indices.extend([
                at(ring, seg),
                at(ring, seg + 1),
                at(ring + 1, seg + 1),
                at(ring + 1, seg),
            ]);
        }
    }
    Ok((
        Mesh::from_indexed(PolygonKind::Quad, &positions, &indices)?,
        largest,
    ))
}

/// Draws the 3D lobe of each of `curves` (their models and alphas, under
/// `params`) as a `width`×`height` image: one panel per curve.
pub fn lobe_3d_png(
    curves: &[LobeCurve],
    params: &LobeParams,
    width: u32,
    height: u32,
) -> Result<Image> {
    let (mut img, ts) = blank_plot(width, height)?;
    let glyph = 8 * ts;
    let title_h = MARGIN as u32 + glyph + 6;
    let n = curves.len().max(1) as u32;
    let cols = (n as f32).sqrt().ceil() as u32;
    let rows = n.div_ceil(cols);
    let pw = (width.saturating_sub((cols - 1) * GAP) / cols).max(1);
    let ph = (height.saturating_sub(title_h + (rows - 1) * GAP) / rows).max(1);
    let mut renderer = Renderer::new();
    for (k, c) in curves.iter().enumerate() {
        let (col, row) = (k as u32 % cols, k as u32 / cols);
        let (x0, y0) = (col * (pw + GAP), title_h + row * (ph + GAP));
        let alpha = c.alpha.map_or(params.alpha(), |(a, _)| a);
        let p = params.with(Param::Alpha, ParamValue::Integer(alpha));
        let panel = panel(&mut renderer, c, &p, pw, ph, ts)?;
        img.blit(&panel, x0, y0);
    }
    draw_title(&mut img, &title(params, curves, "°"), ts, MARGIN as i64 / 2);
    Ok(img)
}

/// One curve's panel: the lobe, the surface, N, L, R and the label.
fn panel(
    renderer: &mut Renderer,
    curve: &LobeCurve,
    params: &LobeParams,
    width: u32,
    height: u32,
    ts: u32,
) -> Result<Image> {
    let (mesh, largest) = lobe_mesh(curve.model, params)?;
    // The scale of the picture: the lobe, or the unit when it is tiny.
    let size = largest.max(0.25);
    let colour = curve.colour();
    let lobe = Material {
        base_colour: Colour::new(colour[0], colour[1], colour[2]),
        ka: 0.3,
        kd: Some(0.8),
        ks: 0.25,
        alpha: 24,
        ..Material::default()
    };
    let ground = Material {
        base_colour: Colour::new(90, 90, 100),
        ka: 0.4,
        kd: Some(0.6),
        ks: 0.0,
        ..Material::default()
    };
    let half = 1.25 * size;
    let below = -0.002 * size;
    let surface = Mesh::from_indexed(
        PolygonKind::Quad,
        &[
            Vec3::new(-half, below, -half),
            Vec3::new(-half, below, half),
            Vec3::new(half, below, half),
            Vec3::new(half, below, -half),
        ],
        &[0, 1, 2, 3],
    )?;
    let target = Vec3::new(0.0, 0.3 * size, 0.0);
    let eye = target + Vec3::new(1.3, 1.35, 2.4).normalize() * 3.6 * size;
    let light = |kind, direction: Vec3, intensity: f32| LightSource {
        kind,
        position: Vec3::ZERO,
        direction,
        colour: Colour::WHITE,
        intensity: Vec3::splat(intensity),
        angle: 30.0,
        falloff: Falloff::None,
    };
    let scene = Scene {
        width: 1.0,
        height: 1.0,
        depth: 1.0,
        lighting: LightingModel::BlinnPhong,
        shading: ShadingModel::Phong,
        room: false,
        objects: Vec::new(),
        lights: vec![
            light(LightType::Directional, Vec3::new(-0.4, -1.0, -0.6), 0.8),
            light(LightType::Ambient, Vec3::ZERO, 1.0),
        ],
        observer: Observer {
            position: eye,
            direction: target - eye,
            fov: 40.0,
        },
    };
    let options = RenderOptions::sized(width, height);
    let mut img = renderer
        .render_meshes(
            vec![
                (mesh, lobe, NormalRule::Welded),
                (surface, ground, NormalRule::Welded),
            ],
            &scene,
            &options,
        )?
        .clone();
    // N, L and R over the picture.
    let camera = Camera::new(&scene.observer, width, height);
    let to = |p: Vec3| camera.project(p).map(|v| [v.x, v.y]);
    let l = params.light_vector();
    let r = Vec3::new(-l.x, l.y, -l.z);
    let origin = to(Vec3::ZERO);
    if let (Some(o), Some(n)) = (origin, to(Vec3::Y * 1.1 * size)) {
        arrow(&mut img, o, n, 8.0, Pen::solid([235, 235, 235], 2));
        let g = 8 * ts as i64;
        draw_text(
            &mut img,
            n[0] as i64 + 4,
            n[1] as i64 - g,
            "N",
            ts,
            [235, 235, 235],
        );
    }
    if let (Some(o), Some(a)) = (origin, to(l * 1.2 * size)) {
        arrow(&mut img, a, o, 9.0, Pen::solid(LIGHT, 2));
        draw_text(&mut img, a[0] as i64 - 12, a[1] as i64 - 12, "L", ts, LIGHT);
    }
    if let (Some(o), Some(m)) = (origin, to(r * 1.2 * size)) {
        line(&mut img, o, m, Pen::dashed(LIGHT, 1, 5));
        draw_text(&mut img, m[0] as i64 + 4, m[1] as i64 - 4, "R", ts, LIGHT);
    }
    if let Some(v) = params.view {
        let t = v.to_radians();
        if let (Some(o), Some(e)) = (origin, to(Vec3::new(t.sin(), t.cos(), 0.0) * 1.2 * size)) {
            line(&mut img, o, e, Pen::solid(VIEW, 2));
            draw_text(&mut img, e[0] as i64 + 4, e[1] as i64 - 4, "V", ts, VIEW);
        }
    }
    let label = format!("{}  max {}", curve.label(), num(largest));
    draw_text(&mut img, 6, 6, &label, ts, colour);
    Ok(img)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mesh_faces_away_from_the_point_of_incidence() {
        let params = LobeParams::default();
        let (mesh, largest) = lobe_mesh(LightingModel::Lambert, &params).unwrap();
        assert!(largest > 0.5);
        let normals = mesh.surface_normals();
        let mut outward = 0;
        let mut counted = 0;
        for (p, n) in normals.iter().enumerate() {
            if *n == Vec3::ZERO {
                continue;
            }
            counted += 1;
            outward += (n.dot(mesh.centroid(p)) > 0.0) as usize;
        }
        assert!(outward * 10 > counted * 9, "{outward} of {counted}");
    }
}
