//! Lobe curves against the docs/MODELS.md#lighting-models formulas written out for the plane of
//! incidence, and the plots' geometry.

mod common;

use common::model_colour as oracle_colour;
use common::Scratch;
use lightlab::lighting::params::ParamValue;
use lightlab::lighting::Param;
use lightlab::lobe::{lobe_curves, lobe_png, lobe_svg, model_colour, LobeParams, PlotGeometry};
use lightlab::scene::LightingModel;
use lightlab::ErrorCode;

/// docs/MODELS.md#lighting-models and docs/MODELS.md#the-family in the plane of incidence: N = +y, L at −θi, V at θo
/// (degrees), white material and light, i = 1 (the shared f64 oracle).
fn oracle(model: LightingModel, p: &LobeParams, theta_o: f64) -> f64 {
    let ti = (p.incidence as f64).to_radians();
    let to = theta_o.to_radians();
    // cos 90° is 0, not f64's 6e-17 (which would make Minnaert's
    // (N·V)^(k−1) huge at grazing).
    let snap = |x: f64| if x.abs() < 1e-12 { 0.0 } else { x };
    let n = [0.0, 1.0, 0.0];
    let l = [-ti.sin(), snap(ti.cos()), 0.0];
    let vv = [to.sin(), snap(to.cos()), 0.0];
    oracle_colour(model, &p.material(), n, l, vv, [1.0; 3], [1.0; 3])[0]
}

/// Whether a Toon sample sits on one of its steps (a band edge, N·L·B a
/// whole number, or the highlight's edge, (N·H)^alpha = 0.5), where f32 and
/// f64 may fall on either side.
fn on_toon_edge(p: &LobeParams, theta_o: f64) -> bool {
    let ti = (p.incidence as f64).to_radians();
    let nl_b = ti.cos() * p.coefficients.bands as f64;
    let nh = ((theta_o.to_radians() - ti) / 2.0).cos();
    (nl_b - nl_b.round()).abs() < 1e-5 || (nh.max(0.0).powi(p.alpha() as i32) - 0.5).abs() < 1e-5
}

fn params(incidence: f32) -> LobeParams {
    LobeParams {
        incidence,
        ..LobeParams::default()
    }
    .with(Param::Ks, ParamValue::Number(0.5))
    .with(Param::Alpha, ParamValue::Integer(10))
}

#[test]
fn curves_follow_the_spec_formulas() {
    for inc in [0.0, 15.0, 45.0, 70.0, 89.0] {
        for (kd, alpha) in [(None, 10), (Some(0.5), 1), (Some(0.7), 0), (Some(0.9), 200)] {
            let mut p = params(inc).with(Param::Alpha, ParamValue::Integer(alpha));
            p.coefficients.kd = kd;
            let curves = lobe_curves(&LightingModel::ALL, &p, 181).unwrap();
            assert_eq!(curves.len(), LightingModel::COUNT);
            for c in &curves {
                assert_eq!(c.points.len(), 181);
                assert_eq!(c.points[0].angle, -90.0);
                assert_eq!(c.points[180].angle, 90.0);
                for pt in &c.points {
                    if c.model == LightingModel::Toon && on_toon_edge(&p, pt.angle as f64) {
                        continue;
                    }
                    let want = oracle(c.model, &p, pt.angle as f64);
                    assert!(
                        (want - pt.intensity as f64).abs() < 1e-4 * want.abs().max(1.0),
                        "{:?} inc {inc} kd {kd:?} alpha {alpha} at {}: {} vs {want}",
                        c.model,
                        pt.angle,
                        pt.intensity
                    );
                }
            }
        }
    }
}

#[test]
fn phong_peaks_at_the_mirror_direction_and_moves_with_incidence() {
    let mut peaks = Vec::new();
    for inc in [0.0f32, 10.0, 30.0, 45.0, 60.0, 75.0] {
        let c = &lobe_curves(&[LightingModel::Phong], &params(inc), 361).unwrap()[0];
        let peak = c.peak();
        assert!(
            (peak.angle - inc).abs() <= 0.5,
            "incidence {inc}: peak at {}",
            peak.angle
        );
        // At the mirror direction the specular term is ks: ka + kd cos θi + ks.
        let expect = 0.1 + (inc as f64).to_radians().cos() + 0.5;
        assert!((peak.intensity as f64 - expect).abs() < 1e-4);
        peaks.push(peak.angle);
    }
    assert!(peaks.windows(2).all(|w| w[1] > w[0]), "{peaks:?}");
}

#[test]
fn blinn_phong_peaks_near_the_mirror_and_is_wider() {
    for inc in [20.0f32, 45.0, 60.0] {
        let c = lobe_curves(
            &[LightingModel::Phong, LightingModel::BlinnPhong],
            &params(inc),
            361,
        )
        .unwrap();
        let (phong, blinn) = (&c[0], &c[1]);
        assert!(
            (blinn.peak().angle - inc).abs() <= 1.0,
            "{}",
            blinn.peak().angle
        );
        // Same alpha: the half-vector lobe is broader, so it is brighter off the mirror.
        let off = |curve: &lightlab::lobe::LobeCurve| {
            curve
                .points
                .iter()
                .find(|p| (p.angle - (inc - 20.0)).abs() < 0.25)
                .unwrap()
                .intensity
        };
        assert!(off(blinn) > off(phong));
    }
}

#[test]
fn lambert_is_constant_a_half_circle_around_the_point_of_incidence() {
    for inc in [0.0f32, 30.0, 60.0] {
        let p = params(inc);
        let curves = lobe_curves(&[LightingModel::Lambert], &p, 361).unwrap();
        let want = (inc as f64).to_radians().cos();
        for pt in &curves[0].points {
            assert!((pt.intensity as f64 - want).abs() < 1e-6);
            let (x, y) = pt.polar();
            assert!(((x as f64).hypot(y as f64) - want).abs() < 1e-5);
        }
        // In the PNG, every pixel of the Lambert colour below the legend lies
        // on the circle of radius cos θi · scale around the point of incidence,
        // on both sides of the normal.
        let (w, h) = (400, 260);
        let img = lobe_png(&curves, &p, w, h).unwrap();
        let g = PlotGeometry::new(w, h, &curves);
        let r = want as f32 * g.scale();
        let colour = model_colour(LightingModel::Lambert);
        let (mut left, mut right, mut top) = (0, 0, false);
        for y in 40..h {
            for x in 0..w {
                if img.pixel(x, y) != colour {
                    continue;
                }
                let (dx, dy) = (x as f32 + 0.5 - g.cx, y as f32 + 0.5 - g.cy);
                let d = dx.hypot(dy);
                assert!(
                    (d - r).abs() < 2.5,
                    "inc {inc}: pixel ({x},{y}) at {d}, radius {r}"
                );
                assert!(dy <= 1.5, "above the surface");
                if dx < -r * 0.9 {
                    left += 1;
                }
                if dx > r * 0.9 {
                    right += 1;
                }
                top |= dx.abs() < 2.0 && dy < -r + 3.0;
            }
        }
        assert!(
            left > 5 && right > 5 && top,
            "inc {inc}: {left} {right} {top}"
        );
        // The same in the SVG: the Lambert polyline's points are on that circle.
        let svg = lobe_svg(&curves, &p, w, h).unwrap();
        let poly = svg
            .lines()
            .find(|l| l.contains("data-model=\"lambert\""))
            .expect("lambert polyline");
        let pts = poly
            .split("points=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        let mut n = 0;
        for xy in pts.split(' ') {
            let (x, y) = xy.split_once(',').unwrap();
            let (x, y): (f32, f32) = (x.parse().unwrap(), y.parse().unwrap());
            assert!(((x - g.cx).hypot(y - g.cy) - r).abs() < 0.05);
            n += 1;
        }
        assert_eq!(n, 361);
    }
}

#[test]
fn plots_show_every_model_with_a_legend() {
    let p = params(45.0);
    let curves = lobe_curves(&LightingModel::ALL, &p, 361).unwrap();
    let img = lobe_png(&curves, &p, 640, 400).unwrap();
    for m in LightingModel::ALL {
        let n = img
            .data
            .chunks(3)
            .filter(|px| *px == model_colour(m))
            .count();
        assert!(n > 200, "{m:?}: {n} pixels");
    }
    let colours: Vec<_> = LightingModel::ALL
        .iter()
        .map(|&m| model_colour(m))
        .collect();
    for a in 0..4 {
        for b in a + 1..4 {
            assert_ne!(colours[a], colours[b]);
        }
    }
    let svg = lobe_svg(&curves, &p, 640, 400).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for m in LightingModel::ALL {
        assert!(svg.contains(&format!("data-model=\"{}\"", m.name())));
        assert!(
            svg.contains(&format!(">{}</text>", m.title())),
            "legend {m:?}"
        );
    }
}

#[test]
fn bad_parameters_are_reported_together() {
    let p = LobeParams {
        incidence: 100.0,
        ..LobeParams::default()
    }
    .with(Param::Kd, ParamValue::Number(0.2))
    .with(Param::Ks, ParamValue::Number(1.5));
    let err = lobe_curves(&LightingModel::ALL, &p, 10).unwrap_err();
    let codes: Vec<_> = err.problems.iter().map(|p| p.code).collect();
    assert_eq!(
        codes,
        [
            ErrorCode::CoefficientTooLow,
            ErrorCode::CoefficientTooHigh,
            ErrorCode::InvalidDirection
        ]
    );
    let p = params(45.0);
    let curves = lobe_curves(&LightingModel::ALL, &p, 10).unwrap();
    assert!(lobe_png(&curves, &p, 10, 10).is_err());
    assert!(lobe_png(&curves, &p, 9000, 400).is_err());
}

#[test]
fn the_command_writes_png_and_svg() {
    let dir = Scratch::new("lobe");
    let png = dir.join("lobe.png");
    let run = |args: &[&str]| common::run(&dir, &[&["lobe"], args].concat());
    let o = png.to_str().unwrap();
    let ok = run(&[
        "--lighting",
        "blinn-phong",
        "--alpha",
        "10",
        "--ks",
        "0.5",
        "-o",
        o,
        "--svg",
    ]);
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert_eq!(&std::fs::read(&png).unwrap()[1..4], b"PNG");
    let svg = std::fs::read_to_string(dir.join("lobe.svg")).unwrap();
    assert!(svg.contains("data-model=\"blinn-phong\"") && !svg.contains("data-model=\"phong\""));
    // Never overwrites without --force.
    assert_eq!(run(&["-o", o]).status.code(), Some(1));
    // Comma-separated and repeated models.
    let ok = run(&[
        "--lighting",
        "phong,lambert",
        "--lighting",
        "half-lambert",
        "-o",
        o,
        "--force",
        "--svg",
    ]);
    assert!(ok.status.success());
    let svg = std::fs::read_to_string(dir.join("lobe.svg")).unwrap();
    assert_eq!(svg.matches("<polyline").count(), 3);
    // Bad input: exit 2 with the code.
    let bad = run(&["--lighting", "tooon-shading", "-o", o, "--force"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("INVALID_LIGHTING_MODEL"));
    let bad = run(&["--incidence", "-5", "-o", o, "--force"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn one_term_alone_and_several_alphas_in_one_plot() {
    use common::model_terms;
    use lightlab::lobe::{lobe_curves_alphas, LobeTerms};
    let p = LobeParams {
        terms: LobeTerms::Specular,
        ..params(30.0)
    };
    let curves = lobe_curves_alphas(
        &[LightingModel::Phong, LightingModel::Lambert],
        &p,
        &[10, 100],
        91,
    )
    .unwrap();
    // Lambert reads no alpha: one curve; Phong one per alpha, labelled.
    let labels: Vec<String> = curves.iter().map(|c| c.label()).collect();
    assert_eq!(labels, ["Phong α 10", "Phong α 100", "Lambert"]);
    assert_ne!(
        curves[0].colour(),
        curves[1].colour(),
        "the alphas are told apart"
    );
    for c in &curves {
        let alpha = c.alpha.map_or(p.alpha(), |(a, _)| a);
        let q = p.with(Param::Alpha, ParamValue::Integer(alpha));
        let ti = 30f64.to_radians();
        for pt in &c.points {
            let to = (pt.angle as f64).to_radians();
            let snap = |x: f64| if x.abs() < 1e-12 { 0.0 } else { x };
            let [_, _, s] = model_terms(
                c.model,
                &q.material(),
                [0.0, 1.0, 0.0],
                [-ti.sin(), snap(ti.cos()), 0.0],
                [to.sin(), snap(to.cos()), 0.0],
                [1.0; 3],
                [1.0; 3],
            );
            assert!(
                (pt.intensity as f64 - s[0]).abs() < 1e-4,
                "{} at {}: {} vs {}",
                c.label(),
                pt.angle,
                pt.intensity,
                s[0]
            );
        }
    }
    // Lambert has no specular term; Phong's sharper lobe is narrower.
    assert!(curves[2].points.iter().all(|pt| pt.intensity == 0.0));
    let width = |c: &lightlab::lobe::LobeCurve| {
        c.points
            .iter()
            .filter(|pt| pt.intensity > 0.5 * c.max())
            .count()
    };
    assert!(width(&curves[1]) < width(&curves[0]));
}
