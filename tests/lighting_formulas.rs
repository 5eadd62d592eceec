//! Hand-derived values of the docs/MODELS.md#lights light intensities and docs/MODELS.md#lighting-models lighting
//! models. Each expected number is worked out in the comment beside it.

mod common;

use glam::Vec3;
use lightlab::lighting::light::{attenuation, cone_factor};
use lightlab::lighting::{evaluate, shade, PreparedLight, PreparedMaterial};
use lightlab::scene::defaults;
use lightlab::scene::*;

use common::assert_close;

/// How far a hand-derived value may be from lightlab's.
const TOL: f32 = 1e-5;

fn material(kd: f32, ks: f32, alpha: u32) -> PreparedMaterial {
    // kd is given, so no model's own default applies.
    PreparedMaterial::new(
        &Material {
            base_colour: Colour::new(255, 102, 0), // Cb = (1, 0.4, 0)
            spec_colour: Colour::new(255, 255, 255),
            ka: 0.2,
            kd: Some(kd),
            ks,
            alpha,
            ..Material::default()
        },
        LightingModel::Lambert,
    )
}

fn point_light(position: Vec3, intensity: f32) -> PreparedLight {
    let mut l = defaults::light(LightType::Point, Vec3::splat(10.0));
    l.position = position;
    l.intensity = Vec3::splat(intensity);
    PreparedLight::new(&l)
}

#[test]
fn point_light_falloffs() {
    // |p − p0| = 2: inverse-square I/4, inverse-linear I/2, none I.
    assert_eq!(attenuation(Falloff::InverseSquare, 2.0), 0.25);
    assert_eq!(attenuation(Falloff::InverseLinear, 2.0), 0.5);
    assert_eq!(attenuation(Falloff::None, 2.0), 1.0);
    let l = point_light(Vec3::new(0.0, 2.0, 0.0), 8.0);
    let s = l.sample(Vec3::ZERO).unwrap();
    assert_close(s.i, Vec3::splat(2.0), TOL); // 8 / 2²
    assert_close(s.l, Vec3::Y, TOL);
}

#[test]
fn spotlight_cone_edges() {
    let mut spot = defaults::light(LightType::Spotlight, Vec3::splat(10.0));
    spot.position = Vec3::ZERO;
    spot.direction = Vec3::new(0.0, -3.0, 0.0);
    spot.angle = 30.0;
    spot.falloff = Falloff::None;
    spot.intensity = Vec3::ONE;
    let l = PreparedLight::new(&spot);
    let at = |deg: f32| {
        let t = deg.to_radians();
        l.sample(Vec3::new(t.sin(), -t.cos(), 0.0)).unwrap().i.x
    };
    assert!((at(0.0) - 1.0).abs() < 1e-6, "on the axis");
    assert!((at(24.0) - 1.0).abs() < 1e-5, "inner = 0.8·30° = 24°: full");
    assert!(at(30.0).abs() < 1e-5, "outer edge: 0");
    assert_eq!(at(40.0), 0.0, "outside the cone");
    // Halfway in cosine between inner and outer gives 0.5.
    let (ci, co) = (24f32.to_radians().cos(), 30f32.to_radians().cos());
    assert!((cone_factor((ci + co) / 2.0, co, ci) - 0.5).abs() < 1e-5);
    assert!((at(27.0) - (27f32.to_radians().cos() - co) / (ci - co)).abs() < 1e-5);
}

#[test]
fn directional_light_travels_along_its_direction() {
    let mut d = defaults::light(LightType::Directional, Vec3::splat(10.0));
    d.direction = Vec3::new(0.0, -2.0, 0.0);
    d.intensity = Vec3::splat(0.7);
    let s = PreparedLight::new(&d)
        .sample(Vec3::new(3.0, 1.0, -4.0))
        .unwrap();
    assert_close(s.l, Vec3::Y, TOL); // L = −normalize(direction)
    assert_close(s.i, Vec3::splat(0.7), TOL); // i = I everywhere
}

#[test]
fn lambert_value() {
    // N = +y, light at 45°: N·L = √½; i = 2/(√2)² = 1 at distance √2.
    let l = point_light(Vec3::new(1.0, 1.0, 0.0), 2.0);
    let m = material(0.7, 0.5, 10);
    let (t, _) = evaluate(LightingModel::Lambert, &m, &l, Vec3::ZERO, Vec3::Y, Vec3::Y);
    let h = std::f32::consts::FRAC_1_SQRT_2;
    assert_close(t.diffuse, Vec3::new(h, 0.4 * h, 0.0), TOL); // max(0, N·L)·i·Cb, no kd
    assert_close(t.ambient + t.specular, Vec3::ZERO, TOL);
    // Unlit side: zero.
    let (t, _) = evaluate(
        LightingModel::Lambert,
        &m,
        &l,
        Vec3::ZERO,
        Vec3::NEG_Y,
        Vec3::Y,
    );
    assert_close(t.sum(), Vec3::ZERO, TOL);
}

#[test]
fn half_lambert_values_including_the_unlit_side() {
    // Light straight along −N direction partially: N·L = −0.5 with the light at 120°.
    let a = 120f32.to_radians();
    let l = point_light(Vec3::new(a.sin(), a.cos(), 0.0), 1.0); // distance 1, i = 1
    let n = Vec3::Y;
    // kd = 0.5 (Valve): (−0.5·0.5 + 0.5)² = 0.0625.
    let (t, _) = evaluate(
        LightingModel::HalfLambert,
        &material(0.5, 0.0, 1),
        &l,
        Vec3::ZERO,
        n,
        n,
    );
    assert_close(t.diffuse, Vec3::new(0.0625, 0.025, 0.0), TOL);
    // kd = 1: the wrap is N·L = −0.5 < 0, clamped: 0 on the unlit side.
    let (t, _) = evaluate(
        LightingModel::HalfLambert,
        &material(1.0, 0.0, 1),
        &l,
        Vec3::ZERO,
        n,
        n,
    );
    assert_close(t.diffuse, Vec3::ZERO, TOL);
    // kd = 1 on the lit side: (N·L)² with N·L = 0.5 → 0.25.
    let b = 60f32.to_radians();
    let l2 = point_light(Vec3::new(b.sin(), b.cos(), 0.0), 1.0);
    let (t, _) = evaluate(
        LightingModel::HalfLambert,
        &material(1.0, 0.0, 1),
        &l2,
        Vec3::ZERO,
        n,
        n,
    );
    assert_close(t.diffuse, Vec3::new(0.25, 0.1, 0.0), TOL);
    // kd = 0.75 at N·L = 0 (the terminator): (0.25)² = 0.0625, light wraps past it.
    let l3 = point_light(Vec3::new(1.0, 0.0, 0.0), 1.0);
    let (t, _) = evaluate(
        LightingModel::HalfLambert,
        &material(0.75, 0.0, 1),
        &l3,
        Vec3::ZERO,
        n,
        n,
    );
    assert_close(t.diffuse, Vec3::new(0.0625, 0.025, 0.0), TOL);
}

#[test]
fn phong_and_blinn_phong_values() {
    // N = +y, L at 45° in the x-y plane, V the mirror direction at −45°:
    // R = 2(N·L)N − L = (−√½, √½, 0) = V → R·V = 1. H = normalize(L+V) = N → N·H = 1.
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let l = point_light(Vec3::new(1.0, 1.0, 0.0), 2.0); // i = 1
    let v = Vec3::new(-h, h, 0.0);
    let m = material(0.7, 0.5, 10);
    for model in [LightingModel::Phong, LightingModel::BlinnPhong] {
        let (t, _) = evaluate(model, &m, &l, Vec3::ZERO, Vec3::Y, v);
        assert_close(t.ambient, Vec3::new(0.2, 0.08, 0.0), TOL); // ka·i·Cb
        assert_close(t.diffuse, Vec3::new(0.7 * h, 0.7 * h * 0.4, 0.0), TOL); // kd·N·L·i·Cb
        assert_close(t.specular, Vec3::splat(0.5), TOL); // ks·1^10·i·Cs
    }
    // V straight up: R·V = √½ → (√½)^10 = 1/32; N·H = cos 22.5° → cos^10.
    let (t, _) = evaluate(LightingModel::Phong, &m, &l, Vec3::ZERO, Vec3::Y, Vec3::Y);
    assert_close(t.specular, Vec3::splat(0.5 / 32.0), TOL);
    let (t, _) = evaluate(
        LightingModel::BlinnPhong,
        &m,
        &l,
        Vec3::ZERO,
        Vec3::Y,
        Vec3::Y,
    );
    assert_close(
        t.specular,
        Vec3::splat(0.5 * 22.5f32.to_radians().cos().powi(10)),
        TOL,
    );
}

#[test]
fn specular_is_cut_off_where_n_dot_l_is_not_positive_and_zero_to_the_zero_is_one() {
    let l = point_light(Vec3::new(0.0, -1.0, 0.0), 1.0); // below the surface: N·L = −1
    for model in [LightingModel::Phong, LightingModel::BlinnPhong] {
        for alpha in [0, 10] {
            let (t, _) = evaluate(
                model,
                &material(0.7, 1.0, alpha),
                &l,
                Vec3::ZERO,
                Vec3::Y,
                Vec3::Y,
            );
            assert_close(t.specular, Vec3::ZERO, TOL);
            assert_close(t.diffuse, Vec3::ZERO, TOL);
            assert_close(t.ambient, Vec3::new(0.2, 0.08, 0.0), TOL); // the per-light ambient stays
        }
    }
    // alpha = 0 on the lit side with R·V < 0: max(0, R·V)^0 = 0^0 = 1.
    let l = point_light(Vec3::new(1.0, 1.0, 0.0), 2.0);
    let (t, _) = evaluate(
        LightingModel::Phong,
        &material(0.7, 0.5, 0),
        &l,
        Vec3::ZERO,
        Vec3::Y,
        Vec3::new(1.0, 0.0, 0.0).normalize(),
    );
    assert_close(t.specular, Vec3::splat(0.5), TOL);
}

#[test]
fn an_ambient_light_adds_ka_i_cb_in_every_model_and_the_sum_is_clamped() {
    let mut a = defaults::light(LightType::Ambient, Vec3::splat(10.0));
    a.intensity = Vec3::splat(2.0);
    a.colour = Colour::new(255, 255, 0); // Cl = (1, 1, 0)
    let a = PreparedLight::new(&a);
    let m = material(0.7, 0.5, 10);
    for model in LightingModel::ALL {
        let (t, s) = evaluate(model, &m, &a, Vec3::ZERO, Vec3::Y, Vec3::Y);
        assert!(s.is_none());
        assert_close(t.ambient, Vec3::new(0.4, 0.16, 0.0), TOL); // 0.2·2·(1, 0.4, 0)⊙(1, 1, 0)
        assert_close(t.diffuse + t.specular, Vec3::ZERO, TOL);
    }
    // Two strong lights: the sum is clamped per channel to [0, 1].
    let l = point_light(Vec3::new(0.0, 1.0, 0.0), 5.0);
    let c = shade(
        LightingModel::Lambert,
        &m,
        &[l, a],
        Vec3::new(0.0, 3.0, 0.0),
        Vec3::ZERO,
        Vec3::Y,
    );
    assert_close(c, Vec3::new(1.0, 1.0, 0.0), TOL); // (5.4, 2.16, 0) clamped
}
