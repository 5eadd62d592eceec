#![allow(clippy::field_reassign_with_default)]
//! Where a model of the family reduces to Lambert (docs/MODELS.md#oren-nayar,
//! #minnaert), it draws Lambert's picture: Oren-Nayar with roughness 0 and
//! Minnaert with k = 1, under every shading model and every kind of light.

use glam::Vec3;
use lightlab::scene::{defaults, Colour, LightType, LightingModel, Material, Scene, ShadingModel};
use lightlab::{render, RenderOptions};

/// A coloured sphere and a cube, lit by one light of each kind.
fn scene(lighting: LightingModel, material: Material) -> Scene {
    let mut s = Scene::default();
    s.room = false;
    s.lighting = lighting;
    let room = s.room_size();
    s.objects[0].material = material;
    let mut cube = defaults::object(lightlab::scene::Shape::Cube, room);
    cube.position = Vec3::new(7.0, 1.0, 4.0);
    cube.material = material;
    s.objects.push(cube);
    let mut spot = defaults::light(LightType::Spotlight, room);
    spot.position = Vec3::new(3.0, 8.0, 7.0);
    spot.direction = Vec3::new(5.0, 1.5, 5.0) - spot.position;
    spot.intensity = Vec3::splat(30.0);
    let mut sun = defaults::light(LightType::Directional, room);
    sun.direction = Vec3::new(1.0, -2.0, -1.0);
    sun.intensity = Vec3::splat(0.4);
    let mut sky = defaults::light(LightType::Ambient, room);
    sky.intensity = Vec3::splat(0.3);
    s.lights.extend([spot, sun, sky]);
    s
}

/// The largest channel difference between two pictures, and where.
fn largest_difference(a: &lightlab::Image, b: &lightlab::Image) -> (u8, usize) {
    a.data
        .iter()
        .zip(&b.data)
        .enumerate()
        .map(|(i, (x, y))| (x.abs_diff(*y), i / 3))
        .max()
        .unwrap()
}

fn check(model: LightingModel, material: Material) {
    for shading in ShadingModel::ALL {
        let opts = RenderOptions {
            shading: Some(shading),
            ..RenderOptions::sized(320, 240)
        };
        let lambert = render(&scene(LightingModel::Lambert, material), &opts).unwrap();
        let limit = render(&scene(model, material), &opts).unwrap();
        let lit = lambert
            .data
            .chunks(3)
            .filter(|p| p.iter().any(|&c| c > 20))
            .count();
        assert!(
            lit > 5000,
            "{shading:?}: too little of the picture is lit: {lit}"
        );
        let (d, at) = largest_difference(&lambert, &limit);
        assert!(
            d <= 1,
            "{model:?} {shading:?}: {d}/255 from Lambert at pixel ({}, {})",
            at % 320,
            at / 320
        );
    }
}

fn material() -> Material {
    Material {
        base_colour: Colour::new(230, 160, 90),
        ..Material::default()
    }
}

#[test]
fn oren_nayar_without_roughness_is_lambert() {
    check(
        LightingModel::OrenNayar,
        Material {
            roughness: 0.0,
            ..material()
        },
    );
}

#[test]
fn minnaert_with_k_one_is_lambert() {
    check(
        LightingModel::Minnaert,
        Material {
            minnaert_k: 1.0,
            ..material()
        },
    );
}

#[test]
fn the_limits_are_not_met_elsewhere() {
    // The same comparison tells the models apart away from their limits.
    for (model, m) in [
        (
            LightingModel::OrenNayar,
            Material {
                roughness: 0.8,
                ..material()
            },
        ),
        (
            LightingModel::Minnaert,
            Material {
                minnaert_k: 0.5,
                ..material()
            },
        ),
    ] {
        let opts = RenderOptions::sized(320, 240);
        let a = render(&scene(LightingModel::Lambert, m), &opts).unwrap();
        let b = render(&scene(model, m), &opts).unwrap();
        assert!(largest_difference(&a, &b).0 > 10, "{model:?}");
    }
}
