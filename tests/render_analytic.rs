#![allow(clippy::field_reassign_with_default)]
//! The rendered sphere against an analytic ray cast of the ideal sphere
//! (docs/MODELS.md#camera camera, docs/MODELS.md#lights lights, docs/MODELS.md#lighting-models formulas, computed independently in f64).

mod common;

use common::*;
use glam::Vec3;
use lightlab::scene::defaults;
use lightlab::scene::*;
use lightlab::{render, RenderOptions};

const W: u32 = 160;
const H: u32 = 120;

fn sphere_scene(light: LightSource, model: LightingModel) -> Scene {
    let mut scene = Scene::default();
    scene.room = false;
    scene.lighting = model;
    scene.shading = ShadingModel::Phong;
    scene.objects = vec![Object {
        shape: Shape::Sphere,
        position: Vec3::new(5.0, 4.0, 5.0),
        size: 2.0,
        material: Material {
            base_colour: Colour::new(200, 120, 60),
            spec_colour: Colour::new(255, 255, 230),
            ka: 0.2,
            kd: Some(0.8),
            ks: 0.6,
            alpha: 12,
            roughness: 0.4,
            minnaert_k: 0.7,
            bands: 4,
            ..Material::default()
        },
        detail: Some(384),
        normals: Default::default(),
    }];
    scene.lights = vec![light];
    scene.observer = Observer {
        position: Vec3::new(4.0, 5.0, 11.0),
        direction: Vec3::new(0.15, -0.15, -1.0),
        fov: 50.0,
    };
    scene
}

/// Fraction of fully-covered sphere pixels within 2/255 of the oracle.
fn agreement(scene: &Scene) -> (f64, usize) {
    let img = render(scene, &RenderOptions::sized(W, H)).unwrap();
    let cam = Cam::new(&scene.observer, W, H);
    let o = &scene.objects[0];
    let (c, r) = (v(o.position), o.size as f64);
    let lights: Vec<L> = scene.lights.iter().map(L::of).collect();
    let (mut total, mut good) = (0usize, 0usize);
    for j in 0..H {
        for i in 0..W {
            // The pixel's whole footprint must be on the (slightly shrunk) sphere.
            let corners = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)];
            if !corners.iter().all(|(dx, dy)| {
                hit_sphere(cam.eye, cam.ray(i as f64 + dx, j as f64 + dy), c, r * 0.995).is_some()
            }) {
                continue;
            }
            let d = cam.ray(i as f64 + 0.5, j as f64 + 0.5);
            let t = hit_sphere(cam.eye, d, c, r).unwrap();
            let p = add(cam.eye, mul(d, t));
            let n = norm(sub(p, c));
            let want = to8(spec_colour(
                scene.lighting,
                &o.material,
                &lights,
                cam.eye,
                p,
                n,
            ));
            let got = img.pixel(i, j);
            total += 1;
            if (0..3).all(|k| (want[k] as i32 - got[k] as i32).abs() <= 2) {
                good += 1;
            }
        }
    }
    (good as f64 / total as f64, total)
}

/// The share of pixels that must agree: Toon's band edges flip on the last
/// bit of N·L, so a pixel on an edge may take either band.
fn required(model: LightingModel) -> f64 {
    if model == LightingModel::Toon {
        0.97
    } else {
        0.99
    }
}

fn check(light: LightSource) {
    for model in LightingModel::ALL {
        let scene = sphere_scene(light, model);
        let (frac, total) = agreement(&scene);
        eprintln!(
            "{model:?}, {:?} light: {:.2}% of {total} pixels",
            light.kind,
            frac * 100.0
        );
        assert!(total > 3000, "too few sphere pixels to judge: {total}");
        assert!(
            frac >= required(model),
            "{model:?} with a {:?} light: only {:.2}% of {total} pixels within 2/255",
            light.kind,
            frac * 100.0
        );
    }
}

#[test]
fn directional_light_matches_the_ideal_sphere_for_every_model() {
    let room = Vec3::splat(10.0);
    let mut light = defaults::light(LightType::Directional, room);
    light.direction = Vec3::new(-1.0, -0.7, -0.8);
    light.intensity = Vec3::splat(0.9);
    check(light);
}

#[test]
fn point_light_matches_the_ideal_sphere_for_every_model() {
    let room = Vec3::splat(10.0);
    let mut light = defaults::light(LightType::Point, room);
    light.position = Vec3::new(8.0, 8.0, 9.0);
    light.intensity = Vec3::new(40.0, 36.0, 30.0);
    check(light);
}

#[test]
fn spot_and_ambient_lights_match_the_ideal_sphere() {
    let room = Vec3::splat(10.0);
    let mut spot = defaults::light(LightType::Spotlight, room);
    spot.position = Vec3::new(5.0, 9.5, 8.0);
    spot.direction = Vec3::new(0.0, -5.5, -3.0);
    spot.angle = 20.0;
    spot.falloff = Falloff::InverseLinear;
    spot.intensity = Vec3::splat(6.0);
    let mut ambient = defaults::light(LightType::Ambient, room);
    ambient.intensity = Vec3::splat(0.8);
    ambient.colour = Colour::new(200, 220, 255);
    for model in LightingModel::ALL {
        let mut scene = sphere_scene(spot, model);
        scene.lights.push(ambient);
        let (frac, total) = agreement(&scene);
        eprintln!(
            "{model:?}, spot and ambient: {:.2}% of {total} pixels",
            frac * 100.0
        );
        assert!(frac >= required(model), "{model:?}: {:.2}%", frac * 100.0);
    }
}
