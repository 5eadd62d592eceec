//! The cartesian and 3D lobes against the formulas of docs/MODELS.md
//! (the shared f64 oracle): the graph's points read back to the oracle's
//! intensity at their angle, and every vertex of the 3D lobe lies at the
//! oracle's intensity along its own direction.

mod common;

use common::model_colour as oracle_colour;
use common::Scratch;
use glam::Vec3;
use lightlab::lighting::params::ParamValue;
use lightlab::lighting::Param;
use lightlab::lobe::{
    lobe_3d_png, lobe_cartesian_svg, lobe_curves, lobe_mesh, CartesianGeometry, LobeParams,
};
use lightlab::scene::LightingModel;

fn params() -> LobeParams {
    LobeParams {
        incidence: 40.0,
        ..LobeParams::default()
    }
    .with(Param::Ks, ParamValue::Number(0.5))
    .with(Param::Alpha, ParamValue::Integer(12))
}

/// The oracle's intensity towards unit `v` (N = +y, L at −θi in the xy-plane).
fn oracle(model: LightingModel, p: &LobeParams, v: Vec3) -> f64 {
    let ti = (p.incidence as f64).to_radians();
    let l = [-ti.sin(), ti.cos(), 0.0];
    let v = [v.x as f64, v.y as f64, v.z as f64];
    oracle_colour(
        model,
        &p.material(),
        [0.0, 1.0, 0.0],
        l,
        v,
        [1.0; 3],
        [1.0; 3],
    )[0]
}

#[test]
fn every_vertex_of_the_3d_lobe_is_at_the_intensity_along_its_direction() {
    let p = params();
    for model in LightingModel::ALL {
        let (mesh, largest) = lobe_mesh(model, &p).unwrap();
        let (mut ok, mut n) = (0usize, 0usize);
        let mut worst = (0.0f64, Vec3::ZERO);
        for &q in &mesh.positions {
            let r = q.length();
            if r < 1e-4 {
                continue;
            }
            let v = q / r;
            // Skip the horizon, where N·V = 0 and the models' limits differ
            // between f32 and f64 (Minnaert's (N·V)^(k−1), Ward's 1/√NV).
            if v.y < 0.02 {
                continue;
            }
            let want = oracle(model, &p, v).max(0.0);
            let err = (r as f64 - want).abs();
            n += 1;
            if err <= 2e-3 * want.max(1.0) {
                ok += 1;
            } else if err > worst.0 {
                worst = (err, v);
            }
        }
        // Toon's steps: a vertex right on a band edge may fall either way.
        let need = if model == LightingModel::Toon {
            0.98
        } else {
            1.0
        };
        assert!(
            ok as f64 >= need * n as f64,
            "{model:?}: {ok} of {n} vertices at the oracle's intensity; worst {} towards {}",
            worst.0,
            worst.1
        );
        assert!(largest > 0.0, "{model:?}");
    }
}

#[test]
fn the_lambert_lobe_is_a_hemisphere_of_radius_cos_incidence() {
    let p = params().with(Param::Ka, ParamValue::Number(0.0));
    let (mesh, largest) = lobe_mesh(LightingModel::Lambert, &p).unwrap();
    let r = 40f32.to_radians().cos();
    assert!((largest - r).abs() < 1e-5);
    for q in &mesh.positions {
        assert!((q.length() - r).abs() < 1e-5, "{q}");
        assert!(q.y >= -1e-6);
    }
}

#[test]
fn the_cartesian_graph_reads_back_to_the_oracle() {
    let p = params();
    let models = [
        LightingModel::Phong,
        LightingModel::Ggx,
        LightingModel::OrenNayar,
    ];
    let curves = lobe_curves(&models, &p, 181).unwrap();
    let (w, h) = (640, 400);
    let svg = lobe_cartesian_svg(&curves, &p, w, h).unwrap();
    let g = CartesianGeometry::new(w, h, &curves, lightlab::lobe::label_scale(w, h));
    for model in models {
        let tag = format!(r#"data-model="{}" points=""#, model.name());
        let start = svg
            .find(&tag)
            .unwrap_or_else(|| panic!("{model:?} polyline"))
            + tag.len();
        let points = &svg[start..start + svg[start..].find('"').unwrap()];
        let mut count = 0;
        for pair in points.split(' ') {
            let (x, y) = pair.split_once(',').unwrap();
            let (x, y): (f32, f32) = (x.parse().unwrap(), y.parse().unwrap());
            let angle = (x - g.left) / (g.right - g.left) * 180.0 - 90.0;
            let value = (g.bottom - y) / (g.bottom - g.top) * g.full_scale;
            if angle.abs() > 89.0 {
                continue;
            }
            let t = angle.to_radians();
            let want = oracle(model, &p, Vec3::new(t.sin(), t.cos(), 0.0));
            // Two decimals of a pixel are a thousandth of the full scale;
            // the angle read back is as close.
            assert!(
                (value as f64 - want).abs() < 0.01 * g.full_scale as f64,
                "{model:?} at {angle}°: graph {value}, oracle {want}"
            );
            count += 1;
        }
        assert!(count > 170, "{model:?}: {count} points");
    }
    // The light's side and the mirror direction are marked.
    assert!(svg.contains(r#"class="light""#) && svg.contains(r#"class="mirror""#));
}

#[test]
fn the_3d_plot_has_a_panel_per_curve_in_each_models_colour() {
    let p = params();
    let models = [LightingModel::Lambert, LightingModel::Phong];
    let curves = lobe_curves(&models, &p, 3).unwrap();
    let img = lobe_3d_png(&curves, &p, 400, 200).unwrap();
    assert_eq!((img.width, img.height), (400, 200));
    for (k, model) in models.iter().enumerate() {
        let c = model.descriptor().colour.map(|v| v as i32);
        // Pixels of the panel whose colour is a shade of the model's:
        // the same order of channels, clearly lit.
        let (x0, x1) = (k as u32 * 202, k as u32 * 202 + 198);
        let mut shaded = 0;
        for y in 40..200 {
            for x in x0..x1 {
                let i = 3 * (y * 400 + x) as usize;
                let px = [img.data[i], img.data[i + 1], img.data[i + 2]].map(|v| v as i32);
                let order = |a: [i32; 3]| {
                    let mut idx = [0, 1, 2];
                    idx.sort_by_key(|&j| -a[j]);
                    idx[0]
                };
                if px.iter().sum::<i32>() > 150
                    && order(px) == order(c)
                    && px[order(c)] > px.iter().sum::<i32>() / 2
                {
                    shaded += 1;
                }
            }
        }
        assert!(shaded > 2000, "{model:?}: {shaded} pixels of its colour");
    }
}

#[test]
fn the_cli_draws_each_plot_and_refuses_an_svg_3d_lobe() {
    let dir = Scratch::new("lobe-views");
    let run = |args: &[&str]| common::run(&dir, args);
    for (plot, file) in [
        ("polar", "p.svg"),
        ("cartesian", "c.svg"),
        ("cartesian", "c.png"),
        ("3d", "s.png"),
    ] {
        let o = run(&["lobe", "--lighting", "phong", "--plot", plot, "-o", file]);
        assert!(
            o.status.success(),
            "{plot} {file}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(dir.join(file).exists());
    }
    let o = run(&["lobe", "--plot", "3d", "-o", "s.svg"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).starts_with("INVALID_FILE_TYPE"));
    let o = run(&["lobe", "--plot", "3d", "--svg", "-o", "t.png"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).starts_with("INVALID_OPTION"));
    assert!(!dir.join("t.png").exists());
}
