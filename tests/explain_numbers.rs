//! explain's numbers against the formulas of docs/MODELS.md, recomputed here in f64 from
//! the text (camera, normals, i(p), lighting models), and
//! its point p against an analytic ray–sphere intersection.

mod common;

use glam::Vec3;
use lightlab::explain::{explain_rendered, Evaluation, Explanation};
use lightlab::geometry::Shape;
use lightlab::lighting::{Falloff, LightType};
use lightlab::render::Renderer;
use lightlab::scene::*;
use lightlab::RenderOptions;

use common::{
    add, cross, dist, dot, expect_close, expect_close1, explain_grid, had, hit_sphere, model_terms,
    mul, norm, sub, unit, v, Cam, V,
};

const CENTRE: V = [5.0, 2.0, 5.0];
const RADIUS: f64 = 1.5;
const W: u32 = 96;
const H: u32 = 72;

fn scene() -> Scene {
    let mut s = Scene::default();
    s.objects[0] = Object {
        shape: Shape::Sphere,
        position: Vec3::new(5.0, 2.0, 5.0),
        size: 1.5,
        material: Material {
            base_colour: Colour::new(230, 120, 40),
            spec_colour: Colour::new(180, 220, 255),
            ka: 0.15,
            kd: Some(0.7),
            ks: 0.8,
            alpha: 16,
            ..Material::default()
        },
        detail: Some(256),
        normals: Default::default(),
    };
    let room = s.room_size();
    s.lights[0].position = Vec3::new(8.0, 7.0, 8.0);
    s.lights[0].intensity = Vec3::new(30.0, 25.0, 20.0);
    s.lights[0].colour = Colour::new(255, 240, 200);
    let mut spot = defaults::light(LightType::Spotlight, room);
    spot.position = Vec3::new(1.5, 6.0, 7.5);
    spot.direction = Vec3::new(3.5, -4.0, -2.5);
    spot.angle = 20.0;
    spot.falloff = Falloff::InverseLinear;
    spot.intensity = Vec3::splat(2.0);
    spot.colour = Colour::new(100, 180, 255);
    let mut dir = defaults::light(LightType::Directional, room);
    dir.direction = Vec3::new(0.5, -1.0, -1.5);
    dir.intensity = Vec3::splat(0.3);
    let mut amb = defaults::light(LightType::Ambient, room);
    amb.intensity = Vec3::splat(0.6);
    amb.colour = Colour::new(200, 255, 200);
    s.lights.extend([spot, dir, amb]);
    s
}

/// docs/MODELS.md#lights and docs/MODELS.md#lighting-models for one light at (p, n) seen from `eye`: checks every
/// number explain gives for it and returns the light's sum.
#[allow(clippy::too_many_arguments)]
fn check_light(
    model: LightingModel,
    m: &Material,
    light: &LightSource,
    c: &lightlab::explain::LightContribution,
    p: V,
    n: V,
    vv: V,
    what: &str,
) -> V {
    let tol = 1e-4;
    let cb = unit(m.base_colour.to_array());
    let cl = unit(light.colour.to_array());
    let big_i = v(light.intensity);
    let ka = m.ka as f64;
    expect_close(cl, c.colour, 1e-6, what);
    if light.kind == LightType::Ambient {
        // docs/MODELS.md#lighting-models: an ambient light adds ka · i · Cb ⊙ Cl, i = I (docs/MODELS.md#lights).
        expect_close(big_i, c.i, tol, what);
        assert!(c.l.is_none());
        let amb = mul(had(had(big_i, cb), cl), ka);
        expect_close(amb, c.terms.ambient.value, tol, what);
        assert!(!c.terms.diffuse.used && !c.terms.specular.used);
        expect_close(amb, c.sum, tol, what);
        return amb;
    }
    // docs/MODELS.md#lights: L and i(p).
    let (l, i) = match light.kind {
        LightType::Directional => (mul(norm(v(light.direction)), -1.0), big_i),
        _ => {
            let p0 = v(light.position);
            let d = dist(p0, p);
            let att = match light.falloff {
                Falloff::InverseSquare => 1.0 / (d * d),
                Falloff::InverseLinear => 1.0 / d,
                Falloff::None => 1.0,
            };
            expect_close1(d, c.distance.unwrap(), tol, what);
            let mut i = mul(big_i, att);
            if light.kind == LightType::Spotlight {
                let cos_t = dot(norm(v(light.direction)), norm(sub(p, p0)));
                let outer = (light.angle as f64).to_radians();
                let inner = 0.8 * outer;
                let k = ((cos_t - outer.cos()) / (inner.cos() - outer.cos())).clamp(0.0, 1.0);
                expect_close1(k, c.cone.unwrap(), 1e-3, what);
                i = mul(i, k);
            }
            (norm(sub(p0, p)), i)
        }
    };
    expect_close(l, c.l.unwrap(), tol, &format!("{what} L"));
    expect_close(i, c.i, tol, &format!("{what} i(p)"));
    // docs/MODELS.md#lighting-models: N·L, R, H.
    let nl = dot(n, l);
    let r = sub(mul(n, 2.0 * nl), l);
    let h = norm(add(l, vv));
    expect_close1(nl, c.n_dot_l.unwrap(), tol, &format!("{what} N·L"));
    expect_close(r, c.r.unwrap(), tol, &format!("{what} R"));
    expect_close(h, c.h.unwrap(), tol, &format!("{what} H"));
    expect_close1(dot(r, vv), c.r_dot_v.unwrap(), tol, &format!("{what} R·V"));
    expect_close1(dot(n, h), c.n_dot_h.unwrap(), tol, &format!("{what} N·H"));
    let [ambient, diffuse, specular] = model_terms(model, m, n, l, vv, i, cl);
    // A term is shown exactly where the model has it.
    let f = model.descriptor().formulas;
    assert_eq!(c.terms.ambient.used, f.ambient.is_some(), "{what}");
    assert_eq!(c.terms.diffuse.used, f.diffuse.is_some(), "{what}");
    assert_eq!(c.terms.specular.used, f.specular.is_some(), "{what}");
    expect_close(
        ambient,
        c.terms.ambient.value,
        tol,
        &format!("{what} ambient"),
    );
    expect_close(
        diffuse,
        c.terms.diffuse.value,
        tol,
        &format!("{what} diffuse"),
    );
    expect_close(
        specular,
        c.terms.specular.value,
        tol,
        &format!("{what} specular"),
    );
    let sum = add(add(ambient, diffuse), specular);
    expect_close(sum, c.sum, tol, &format!("{what} sum"));
    sum
}

/// Checks one evaluation against docs/MODELS.md#lighting-models at its own p and N and returns the
/// clamped colour.
fn check_evaluation(scene: &Scene, model: LightingModel, ev: &Evaluation, what: &str) -> V {
    let p = v(ev.p);
    let n = v(ev.n);
    assert!((dot(n, n) - 1.0).abs() < 1e-5, "{what}: N is unit");
    let eye = v(scene.observer.position);
    let vv = norm(sub(eye, p));
    expect_close(vv, ev.v, 1e-5, &format!("{what} V"));
    assert_eq!(ev.lights.len(), scene.lights.len());
    let m = &scene.objects[0].material;
    let mut sum = [0.0; 3];
    for (k, (light, c)) in scene.lights.iter().zip(&ev.lights).enumerate() {
        assert_eq!(c.index, k);
        let s = check_light(model, m, light, c, p, n, vv, &format!("{what} light {k}"));
        sum = add(sum, s);
    }
    expect_close(sum, ev.sum, 2e-4, &format!("{what} sum"));
    // docs/MODELS.md#lighting-models: each channel clamped to [0, 1].
    let clamped = sum.map(|x| x.clamp(0.0, 1.0));
    expect_close(clamped, ev.clamped, 2e-4, &format!("{what} clamped"));
    clamped
}

fn check_pixel(scene: &Scene, cam: &Cam, e: &Explanation, x: u32, y: u32) -> bool {
    let what = format!("{:?}/{:?} ({x},{y})", e.lighting, e.shading);
    // docs/MODELS.md#camera: the ray through the pixel centre.
    let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
    let d = cam.ray(px, py);
    expect_close(d, e.ray.direction, 1e-5, &format!("{what} ray"));
    let Some(s) = &e.surface else {
        assert!(
            hit_sphere(cam.eye, d, CENTRE, RADIUS).is_none(),
            "{what}: missed the sphere"
        );
        return false;
    };
    let p = v(e.p.unwrap());
    if s.object != Some(0) {
        return false;
    }
    // The analytic hit, for pixels not grazing the silhouette.
    let t = hit_sphere(cam.eye, d, CENTRE, RADIUS).expect("the ray meets the ideal sphere");
    let pa = add(cam.eye, mul(d, t));
    let na = norm(sub(pa, CENTRE));
    if -dot(na, d) > 0.2 {
        assert!(dist(pa, p) < 1e-3, "{what}: p {p:?} vs analytic {pa:?}");
    }
    assert!(
        (dist(p, CENTRE) - RADIUS).abs() < 4e-4,
        "{what}: p on the sphere: |p − c| = {}",
        dist(p, CENTRE)
    );
    expect_close1(
        dist(p, cam.eye),
        e.distance.unwrap(),
        1e-4,
        &format!("{what} distance"),
    );
    // p lies on the ray through the pixel centre: it projects back there.
    let (qx, qy) = cam.project(p).expect("p is in front of the eye");
    assert!(
        (qx - px).abs() < 1e-2 && (qy - py).abs() < 1e-2,
        "{what}: p projects to ({qx},{qy})"
    );
    // The barycentrics reproduce p from the vertices. (They are those of the
    // exact triangle while coverage uses vertices snapped to 1/256 pixel, so
    // at the edge of a sub-pixel triangle a weight may dip just below 0.)
    let w = v(e.barycentrics.unwrap());
    assert!(
        (w.iter().sum::<f64>() - 1.0).abs() < 1e-5,
        "{what}: weights sum"
    );
    assert!(
        w.iter().all(|&x| (-0.02..=1.02).contains(&x)),
        "{what}: {w:?}"
    );
    let verts: Vec<V> = e.vertices.iter().map(|vx| v(vx.position)).collect();
    let pw = (0..3).fold([0.0; 3], |acc, k| add(acc, mul(verts[k], w[k])));
    expect_close(pw, e.p.unwrap(), 1e-4, &format!("{what} p from weights"));
    // docs/MODELS.md#normals-and-shading vertex normals of a fine sphere are radial.
    for vx in &e.vertices {
        expect_close(
            norm(sub(v(vx.position), CENTRE)),
            vx.normal,
            1e-3,
            &format!("{what} vertex normal"),
        );
    }
    let normal = e.normal.as_ref().unwrap();
    let colour = match e.shading {
        ShadingModel::Flat => {
            // docs/MODELS.md#normals-and-shading: the polygon's surface normal, at its centroid.
            assert_eq!(normal.source, "face");
            let poly = e.polygon.unwrap();
            if poly.kind == "triangle" {
                let fnorm = norm(cross(sub(verts[1], verts[0]), sub(verts[2], verts[0])));
                expect_close(
                    fnorm,
                    normal.n.unwrap(),
                    1e-4,
                    &format!("{what} face normal"),
                );
                let centroid = mul(add(add(verts[0], verts[1]), verts[2]), 1.0 / 3.0);
                expect_close(
                    centroid,
                    e.evaluations[0].p,
                    1e-5,
                    &format!("{what} centroid"),
                );
            }
            assert!(dot(v(normal.n.unwrap()), na) > 0.99, "{what}: outward");
            assert_eq!(e.evaluations.len(), 1);
            assert_eq!(e.evaluations[0].at, "centroid");
            expect_close(v(normal.n.unwrap()), e.evaluations[0].n, 1e-6, &what);
            check_evaluation(scene, e.lighting, &e.evaluations[0], &what)
        }
        ShadingModel::Gouraud => {
            // docs/MODELS.md#normals-and-shading: each vertex lit with its vertex normal, the clamped
            // colours interpolated with the barycentric weights.
            assert_eq!(normal.source, "vertex");
            assert_eq!(e.evaluations.len(), 3);
            let mut c = [0.0; 3];
            for (k, ev) in e.evaluations.iter().enumerate() {
                assert_eq!(ev.vertex, Some(k));
                expect_close(verts[k], ev.p, 1e-6, &format!("{what} vertex {k} p"));
                expect_close(
                    v(e.vertices[k].normal),
                    ev.n,
                    1e-6,
                    &format!("{what} vertex {k} N"),
                );
                expect_close1(w[k], ev.weight, 1e-7, &what);
                let ck = check_evaluation(scene, e.lighting, ev, &format!("{what} vertex {k}"));
                c = add(c, mul(ck, w[k]));
            }
            c
        }
        ShadingModel::Phong => {
            // docs/MODELS.md#normals-and-shading: the interpolated vertex normal, renormalised, at p.
            assert_eq!(normal.source, "interpolated");
            let ni = norm((0..3).fold([0.0; 3], |acc, k| {
                add(acc, mul(v(e.vertices[k].normal), w[k]))
            }));
            expect_close(
                ni,
                normal.n.unwrap(),
                1e-4,
                &format!("{what} interpolated N"),
            );
            assert!(dot(ni, norm(sub(p, CENTRE))) > 0.9999, "{what}: N radial");
            assert_eq!(e.evaluations.len(), 1);
            expect_close(p, e.evaluations[0].p, 1e-6, &what);
            check_evaluation(scene, e.lighting, &e.evaluations[0], &what)
        }
    };
    expect_close(colour, e.colour.unwrap(), 2e-4, &format!("{what} colour"));
    // docs/MODELS.md#conventions: the output is the clamped result times 255, rounded.
    for ch in 0..3 {
        let expect = colour[ch].clamp(0.0, 1.0) * 255.0;
        assert!(
            (expect - e.final_colour[ch] as f64).abs() <= 0.5 + 1e-3,
            "{what}: final {:?} vs {colour:?}",
            e.final_colour
        );
    }
    true
}

#[test]
fn numbers_follow_the_spec_formulas_for_every_model() {
    let scene = scene();
    let cam = Cam::new(&scene.observer, W, H);
    for shading in ShadingModel::ALL {
        for lighting in LightingModel::ALL {
            let mut on_sphere = 0;
            for (x, y, e) in explain_grid(&scene, lighting, shading, (W, H), (2, 1), 3) {
                if check_pixel(&scene, &cam, &e, x, y) {
                    on_sphere += 1;
                }
            }
            assert!(
                on_sphere > 40,
                "{lighting:?}/{shading:?}: {on_sphere} sphere samples"
            );
        }
    }
}

#[test]
fn the_far_side_and_zero_alpha_are_explained() {
    let mut scene = scene();
    scene.lights.truncate(1);
    scene.objects[0].material.alpha = 0;
    let cam = Cam::new(&scene.observer, W, H);
    let (mut lit, mut dark) = (0, 0);
    let (phong, size) = (ShadingModel::Phong, (W, H));
    for (x, y, e) in explain_grid(&scene, LightingModel::Phong, phong, size, (0, 0), 2) {
        if !check_pixel(&scene, &cam, &e, x, y) {
            continue;
        }
        let c = &e.evaluations[0].lights[0];
        let spec = &c.terms.specular;
        if c.n_dot_l.unwrap() <= 0.0 {
            dark += 1;
            assert_eq!(spec.value, [0.0; 3]);
            assert!(spec.note.as_deref().unwrap().contains("N·L ≤ 0"));
        } else {
            lit += 1;
            // 0^0 = 1: the specular term is ks · i · Cs ⊙ Cl.
            assert!(spec.note.as_deref().unwrap().contains("0^0"));
            assert!(spec.value[2] > 0.0);
        }
    }
    assert!(lit > 10 && dark > 10, "lit {lit} dark {dark}");
}

#[test]
fn the_json_document_has_the_documented_fields() {
    let scene = scene();
    let opts = RenderOptions {
        lighting: Some(LightingModel::BlinnPhong),
        shading: Some(ShadingModel::Gouraud),
        ..RenderOptions::sized(W, H)
    };
    let mut r = Renderer::new();
    r.render(&scene, &opts).unwrap();
    let e = explain_rendered(&r, &scene, &opts, W / 2, H / 2).unwrap();
    let j = serde_json::to_value(&e).unwrap();
    for key in [
        "version",
        "pixel",
        "size",
        "lighting",
        "shading",
        "gamma",
        "eye",
        "ray",
        "hit",
        "background",
        "surface",
        "polygon",
        "p",
        "distance",
        "barycentrics",
        "vertices",
        "normal",
        "material",
        "evaluations",
        "combine",
        "colour",
        "output",
        "final",
    ] {
        assert!(j.get(key).is_some(), "missing {key}");
    }
    assert_eq!(j["lighting"], "blinn-phong");
    assert_eq!(j["shading"], "gouraud");
    assert_eq!(j["final"], serde_json::json!(e.final_colour));
    let light = &j["evaluations"][0]["lights"][0];
    for key in [
        "index",
        "type",
        "position",
        "direction",
        "colour",
        "intensity",
        "falloff",
        "i_formula",
        "distance",
        "cone",
        "i",
        "L",
        "n_dot_l",
        "R",
        "r_dot_v",
        "H",
        "n_dot_h",
        "specular_vector",
        "terms",
        "sum",
    ] {
        assert!(light.get(key).is_some(), "missing light field {key}");
    }
    assert_eq!(light["specular_vector"], "H");
    assert_eq!(
        light["terms"]["specular"]["formula"],
        "ks · max(0, N·H)^alpha · i · Cs ⊙ Cl"
    );
    assert_eq!(j["evaluations"][0]["N"].as_array().unwrap().len(), 3);
}
