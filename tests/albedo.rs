//! Directional albedo (docs/MODELS.md#directional-albedo): Lambert keeps exactly the
//! light it receives, Oren-Nayar at roughness 0 is Lambert, and every
//! model's ρ(θi) matches an independent quadrature of the test's own
//! formulas (tests/common), integrated over θv and φ instead of μ and φ.

mod common;

use common::{model_colour, root, run, V};
use lightlab::albedo::{albedo, albedo_curves, INCIDENCES};
use lightlab::lighting::params::ParamValue;
use lightlab::lighting::Param;
use lightlab::lobe::LobeParams;
use lightlab::scene::LightingModel;

/// ρ(θi) by the midpoint rule in θv ∈ [0, π/2] (weight sin θv) and
/// φ ∈ [0, 2π), from the f64 oracle, with ka = 0 and a white material.
fn quadrature(model: LightingModel, params: &LobeParams, degrees: f64) -> f64 {
    let white = params.with(Param::Ka, ParamValue::Number(0.0));
    let m = white.material();
    let t = degrees.to_radians();
    let l: V = [-t.sin(), t.cos(), 0.0];
    let n: V = [0.0, 1.0, 0.0];
    let (nt, np) = (400, 400);
    let (dt, dp) = (
        std::f64::consts::FRAC_PI_2 / nt as f64,
        2.0 * std::f64::consts::PI / np as f64,
    );
    let mut sum = 0.0;
    for i in 0..nt {
        let th = (i as f64 + 0.5) * dt;
        for j in 0..np {
            let ph = (j as f64 + 0.5) * dp;
            let v: V = [th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()];
            let c = model_colour(model, &m, n, l, v, [1.0; 3], [1.0; 3]);
            let mean = (c[0] + c[1] + c[2]) / 3.0;
            sum += mean * th.cos() * th.sin();
        }
    }
    sum * dt * dp / (std::f64::consts::PI * t.cos())
}

#[test]
fn lambert_keeps_all_the_light_at_every_angle() {
    let curves = albedo_curves(&[LightingModel::Lambert], &LobeParams::default()).unwrap();
    assert_eq!(curves[0].points.len(), INCIDENCES.count());
    for p in &curves[0].points {
        assert!(
            (p.albedo - 1.0).abs() < 0.005,
            "Lambert at {}°: {}",
            p.incidence,
            p.albedo
        );
    }
    assert!(curves[0].summary().contains("conserves energy"));
}

#[test]
fn oren_nayar_at_roughness_zero_is_lambert() {
    let params = LobeParams::default().with(Param::Roughness, ParamValue::Number(0.0));
    for deg in [0.0, 30.0, 60.0, 89.0] {
        let on = albedo(LightingModel::OrenNayar, &params, deg);
        let l = albedo(LightingModel::Lambert, &params, deg);
        assert!((on - l).abs() < 1e-5, "{deg}°: {on} vs {l}");
    }
    // Rougher loses light at normal incidence.
    let rough = LobeParams::default().with(Param::Roughness, ParamValue::Number(0.8));
    assert!(albedo(LightingModel::OrenNayar, &rough, 0.0) < 0.9);
}

#[test]
fn every_model_matches_an_independent_quadrature() {
    let params = LobeParams::default();
    for model in LightingModel::ALL {
        for deg in [0.0f32, 20.0, 45.0, 70.0, 85.0] {
            let got = albedo(model, &params, deg) as f64;
            let want = quadrature(model, &params, deg as f64);
            // Toon's steps and band edges converge slowly under either rule.
            let tol = if model == LightingModel::Toon {
                0.03
            } else {
                0.01
            };
            assert!(
                (got - want).abs() <= tol * want.abs().max(1.0),
                "{} at {deg}°: {got} vs the quadrature's {want}",
                model.title()
            );
        }
    }
}

#[test]
fn json_has_one_entry_per_model_and_degree() {
    let out = run(
        root(),
        &[
            "albedo",
            "--lighting",
            "lambert,ggx",
            "--roughness",
            "0.3",
            "--json",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let list = v.as_array().unwrap();
    assert_eq!(list.len(), 2 * 90);
    assert_eq!(list[0]["lighting"], "lambert");
    assert_eq!(list[0]["incidence"], 0);
    assert_eq!(list[90]["lighting"], "ggx");
    assert_eq!(list[179]["incidence"], 89);
    let ggx30 = list[90 + 30]["albedo"].as_f64().unwrap();
    let params = LobeParams::default().with(Param::Roughness, ParamValue::Number(0.3));
    assert!((ggx30 - albedo(LightingModel::Ggx, &params, 30.0) as f64).abs() < 1e-6);
    // Bad input names the flag.
    let bad = run(root(), &["albedo", "--roughness", "2"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--roughness"));
}

/// The table's header, column by column: every model's whole title, read
/// down its column (lines joined by a space, or by nothing after a hyphen),
/// over a column as wide as its numbers.
#[test]
fn the_table_names_every_model_in_full() {
    let out = common::cli::run(&std::env::temp_dir(), &["albedo"]);
    assert!(out.status.success(), "{}", common::cli::stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().skip(1).collect();
    // The header ends on the line that starts with θi; the first row of
    // numbers, at 0°, follows it.
    let last = lines
        .iter()
        .position(|l| l.trim_start().starts_with("θi"))
        .unwrap();
    let zero: Vec<char> = lines[last + 1].chars().collect();
    // Where each number of the 0° row ends: the right edge of its column.
    let ends: Vec<usize> = (1..zero.len())
        .filter(|&i| zero[i - 1] != ' ' && (i == zero.len() || zero[i] == ' '))
        .chain([zero.len()])
        .skip(1)
        .collect();
    assert_eq!(ends.len(), LightingModel::ALL.len(), "{}", lines[last + 1]);
    for (model, &end) in LightingModel::ALL.iter().zip(&ends) {
        let mut title = String::new();
        for line in &lines[..=last] {
            let chars: Vec<char> = line.chars().collect();
            let cell: String = chars[end.saturating_sub(12).min(chars.len())..end.min(chars.len())]
                .iter()
                .collect();
            let cell = cell.trim();
            if cell.is_empty() || cell == "θi" {
                continue;
            }
            if !(title.is_empty() || title.ends_with('-')) {
                title.push(' ');
            }
            title.push_str(cell);
        }
        assert_eq!(title, model.title(), "{text}");
    }
}
