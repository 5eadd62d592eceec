//! `explain`'s final colour is the rendered pixel: every shape × shading ×
//! lighting model, every pixel of a small image (through a frame rendered
//! once) and a sample of pixels through the one-call `explain`; a miss gives
//! the background.

use glam::Vec3;
use lightlab::explain::{explain, explain_rendered};
use lightlab::render::Renderer;
use lightlab::scene::*;
use lightlab::{render, RenderOptions};

const W: u32 = 64;
const H: u32 = 48;

/// A scene with one object of `shape` and one light of every type, with
/// coloured materials and lights so every channel differs.
fn scene(shape: Shape) -> Scene {
    let mut s = Scene::default();
    s.objects[0] = Object {
        shape,
        position: Vec3::new(5.0, 2.0, 5.0),
        size: 1.6,
        material: Material {
            base_colour: Colour::new(220, 140, 60),
            spec_colour: Colour::new(200, 255, 230),
            ka: 0.2,
            kd: Some(0.8),
            ks: 0.6,
            alpha: 12,
            roughness: 0.35,
            bands: 4,
            ..Material::default()
        },
        detail: None,
        normals: Default::default(),
    };
    let room = s.room_size();
    let mut spot = defaults::light(LightType::Spotlight, room);
    spot.position = Vec3::new(2.0, 7.0, 7.0);
    spot.direction = Vec3::new(5.0, 2.0, 5.0) - spot.position;
    spot.colour = Colour::new(120, 200, 255);
    spot.falloff = Falloff::InverseLinear;
    spot.intensity = Vec3::new(3.0, 2.5, 2.0);
    spot.angle = 25.0;
    let mut dir = defaults::light(LightType::Directional, room);
    dir.direction = Vec3::new(-1.0, -2.0, -0.5);
    dir.intensity = Vec3::splat(0.4);
    let mut amb = defaults::light(LightType::Ambient, room);
    amb.intensity = Vec3::splat(0.5);
    s.lights.push(spot);
    s.lights.push(dir);
    s.lights.push(amb);
    s
}

fn options(lighting: LightingModel, shading: ShadingModel) -> RenderOptions {
    RenderOptions {
        lighting: Some(lighting),
        shading: Some(shading),
        ..RenderOptions::sized(W, H)
    }
}

/// A fixed pseudo-random sequence of pixels.
fn sample_pixels(n: usize, seed: u64) -> Vec<(u32, u32)> {
    let mut state = seed;
    (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let a = (state >> 33) as u32;
            (a % W, (a / W) % H)
        })
        .collect()
}

#[test]
fn final_equals_rendered_pixel_for_every_combination() {
    let mut mismatches = Vec::new();
    let mut hits = 0usize;
    for shape in Shape::ALL {
        let scene = scene(shape);
        for shading in ShadingModel::ALL {
            for lighting in LightingModel::ALL {
                let opts = options(lighting, shading);
                let image = render(&scene, &opts).unwrap();
                let mut r = Renderer::new();
                r.render(&scene, &opts).unwrap();
                for y in 0..H {
                    for x in 0..W {
                        let e = explain_rendered(&r, &scene, &opts, x, y).unwrap();
                        assert!(e.hit, "room on: every pixel hits something");
                        hits += 1;
                        // The evaluations' colours are the ones the renderer lit.
                        let lit = r.lighting();
                        let poly = e.polygon.unwrap();
                        let tri = r.geometry().triangles[poly.triangle as usize];
                        for ev in &e.evaluations {
                            let stored = match (shading, ev.vertex) {
                                (ShadingModel::Flat, _) => {
                                    lit.polygon_colours[tri.polygon as usize]
                                }
                                (ShadingModel::Gouraud, Some(k)) => {
                                    lit.vertex_colours[tri.v[k] as usize]
                                }
                                _ => Vec3::from(e.colour.unwrap()),
                            };
                            assert_eq!(
                                ev.clamped,
                                stored.to_array(),
                                "{shape:?} {shading:?} {lighting:?} ({x},{y})"
                            );
                        }
                        assert_eq!(e.combine.as_ref().unwrap().value, e.colour.unwrap());
                        if e.final_colour != image.pixel(x, y) {
                            mismatches.push(format!(
                                "{shape:?} {shading:?} {lighting:?} ({x},{y}): explain {:?} render {:?}",
                                e.final_colour,
                                image.pixel(x, y)
                            ));
                        }
                    }
                }
                // The one-call form, which renders on its own.
                for (x, y) in sample_pixels(50, shape as u64 * 31 + lighting as u64) {
                    let e = explain(&scene, &opts, x, y).unwrap();
                    assert_eq!(
                        e.final_colour,
                        image.pixel(x, y),
                        "{shape:?} {shading:?} {lighting:?} ({x},{y})"
                    );
                    assert_eq!(e.lighting, lighting);
                    assert_eq!(e.shading, shading);
                }
            }
        }
    }
    // Every pixel of 4 shapes × 3 shading models × every lighting model.
    assert_eq!(hits, 4 * 3 * LightingModel::COUNT * (W * H) as usize);
    assert!(
        mismatches.is_empty(),
        "{} mismatches, first: {:?}",
        mismatches.len(),
        &mismatches[..mismatches.len().min(5)]
    );
}

/// The scalar code explain uses is one definition; the lanes are compiled
/// for several instruction sets. Each one this CPU has must draw exactly the
/// baseline's pixels (so explain, which matches the widest, matches all).
#[test]
fn every_instruction_set_draws_the_same_pixels() {
    use lightlab::render::{Cpu, InstructionSet};
    let available: Vec<_> = Cpu::available().map(Cpu::isa).collect();
    assert_eq!(available[0], InstructionSet::Baseline);
    for shape in Shape::ALL {
        let scene = scene(shape);
        for shading in ShadingModel::ALL {
            for lighting in LightingModel::ALL {
                let opts = RenderOptions {
                    gamma: shape == Shape::Torus,
                    ..RenderOptions::sized(160, 120)
                };
                let opts = RenderOptions {
                    lighting: Some(lighting),
                    shading: Some(shading),
                    ..opts
                };
                let mut base = Renderer::new();
                assert_eq!(
                    base.set_instruction_set(InstructionSet::Baseline),
                    InstructionSet::Baseline
                );
                let want = base.render(&scene, &opts).unwrap().data.clone();
                for &isa in &available[1..] {
                    let mut r = Renderer::new();
                    assert_eq!(r.set_instruction_set(isa), isa);
                    let got = &r.render(&scene, &opts).unwrap().data;
                    let differ = want.iter().zip(got).filter(|(a, b)| a != b).count();
                    assert_eq!(
                        differ,
                        0,
                        "{} vs baseline: {shape:?} {shading:?} {lighting:?}",
                        isa.name()
                    );
                }
            }
        }
    }
    eprintln!(
        "instruction sets compared: {:?}",
        available.iter().map(|i| i.name()).collect::<Vec<_>>()
    );
}

#[test]
fn the_object_is_reported_where_it_is_drawn() {
    for shape in Shape::ALL {
        let scene = scene(shape);
        // The point of the object's middle nearest the observer (for the
        // torus, on its ring, not in its hole).
        let o = scene.objects[0];
        let near = o.position + Vec3::new(0.0, 0.0, o.size * 2.0 / 3.0);
        let cam = lightlab::render::Camera::new(&scene.observer, W, H);
        let q = cam.project(near).unwrap();
        let e = explain(&scene, &RenderOptions::sized(W, H), q.x as u32, q.y as u32).unwrap();
        let s = e.surface.expect("hit");
        assert_eq!(s.kind, "object", "{shape:?}");
        assert_eq!(s.object, Some(0));
        assert_eq!(s.shape, Some(shape.name()));
        // The bottom row sees the floor.
        let e = explain(&scene, &RenderOptions::sized(W, H), 1, H - 1).unwrap();
        assert_eq!(e.surface.unwrap().wall, Some("floor"));
    }
}

#[test]
fn gamma_output_matches_too() {
    let scene = scene(Shape::Torus);
    let opts = RenderOptions {
        gamma: true,
        ..options(LightingModel::BlinnPhong, ShadingModel::Phong)
    };
    let image = render(&scene, &opts).unwrap();
    for (x, y) in sample_pixels(50, 7) {
        let e = explain(&scene, &opts, x, y).unwrap();
        assert!(e.gamma);
        assert_eq!(e.final_colour, image.pixel(x, y), "({x},{y})");
    }
}

#[test]
fn a_miss_says_so_and_gives_the_background() {
    let mut scene = scene(Shape::Sphere);
    scene.room = false;
    let opts = options(LightingModel::Phong, ShadingModel::Phong);
    let image = render(&scene, &opts).unwrap();
    // The top-left corner looks above the sphere into the empty room.
    let e = explain(&scene, &opts, 0, 0).unwrap();
    assert!(!e.hit);
    assert_eq!(e.final_colour, [0, 0, 0]);
    assert_eq!(e.final_colour, e.background);
    assert_eq!(image.pixel(0, 0), [0, 0, 0]);
    assert!(e.surface.is_none() && e.p.is_none() && e.evaluations.is_empty());
    let json = serde_json::to_value(&e).unwrap();
    assert_eq!(json["hit"], false);
    assert_eq!(json["final"], serde_json::json!([0, 0, 0]));
    assert!(json["surface"].is_null());
    // Every pixel: a hit ⇔ the sphere is there, misses are background.
    let mut r = Renderer::new();
    r.render(&scene, &opts).unwrap();
    let (mut hit, mut miss) = (0, 0);
    for y in 0..H {
        for x in 0..W {
            let e = explain_rendered(&r, &scene, &opts, x, y).unwrap();
            assert_eq!(e.final_colour, image.pixel(x, y));
            if e.hit {
                hit += 1;
            } else {
                miss += 1;
                assert_eq!(e.final_colour, [0, 0, 0]);
            }
        }
    }
    assert!(hit > 50 && miss > 50, "hit {hit} miss {miss}");
}

#[test]
fn a_pixel_outside_the_image_is_an_error_not_a_panic() {
    let scene = scene(Shape::Cube);
    let err = explain(&scene, &RenderOptions::sized(W, H), W, 0).unwrap_err();
    assert_eq!(err.problems[0].field.as_deref(), Some("pixel"));
    assert!(explain(&scene, &RenderOptions::sized(W, H), 0, H).is_err());
    let err = explain(&scene, &RenderOptions::sized(9000, 10), 0, 0).unwrap_err();
    assert_eq!(err.problems[0].code, lightlab::ErrorCode::ImageTooLarge);
}
