//! The overlay: light markers where the docs/MODELS.md#camera camera puts the lights, and
//! the vectors of an explained point drawn from that point in their screen
//! directions; and the `explain` command's output.

mod common;

use glam::Vec3;
use lightlab::explain::{explain, overlay, OverlayStyle};
use lightlab::scene::*;
use lightlab::{render, Image, RenderOptions};

const W: u32 = 320;
const H: u32 = 240;

/// docs/MODELS.md#camera projection, written out again (f64).
fn project(o: &Observer, p: Vec3) -> (f64, f64) {
    let v = |a: Vec3| [a.x as f64, a.y as f64, a.z as f64];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let norm = |a: [f64; 3]| {
        let l = dot(a, a).sqrt();
        [a[0] / l, a[1] / l, a[2] / l]
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let f = norm(v(o.direction));
    let r = norm(cross(f, [0.0, 1.0, 0.0]));
    let u = cross(r, f);
    let e = v(o.position);
    let d = {
        let q = v(p);
        [q[0] - e[0], q[1] - e[1], q[2] - e[2]]
    };
    let t = (o.fov as f64).to_radians().mul_add(0.5, 0.0).tan();
    let aspect = W as f64 / H as f64;
    let (x, y, z) = (dot(d, r), dot(d, u), dot(d, f));
    (
        (x / (z * t * aspect) + 1.0) / 2.0 * W as f64,
        (1.0 - y / (z * t)) / 2.0 * H as f64,
    )
}

fn scene() -> Scene {
    let mut s = Scene::default();
    // A light in view: above and to the right of the sphere.
    s.lights[0].position = Vec3::new(6.8, 3.2, 6.0);
    s.lighting = LightingModel::Phong;
    s.shading = ShadingModel::Phong;
    s
}

fn changed(a: &Image, b: &Image, x: i64, y: i64, r: i64) -> usize {
    let mut n = 0;
    for yy in (y - r).max(0)..=(y + r).min(H as i64 - 1) {
        for xx in (x - r).max(0)..=(x + r).min(W as i64 - 1) {
            if a.pixel(xx as u32, yy as u32) != b.pixel(xx as u32, yy as u32) {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn lights_are_marked_where_they_project() {
    let scene = scene();
    let opts = RenderOptions::sized(W, H);
    let plain = render(&scene, &opts).unwrap();
    let mut img = plain.clone();
    overlay(&mut img, &scene, None);
    let (lx, ly) = project(&scene.observer, scene.lights[0].position);
    assert!(lx > 10.0 && lx < W as f64 - 10.0 && ly > 10.0 && ly < H as f64 - 10.0);
    // The ring of radius 6 around the light: light-coloured pixels.
    let c = OverlayStyle::DEFAULT.light;
    let mut ring = 0;
    for k in 0..16 {
        let a = k as f64 / 16.0 * std::f64::consts::TAU;
        for dr in [-1.0, 0.0, 1.0] {
            let (x, y) = (lx + (6.0 + dr) * a.cos(), ly + (6.0 + dr) * a.sin());
            if img.pixel(x as u32, y as u32) == c {
                ring += 1;
                break;
            }
        }
    }
    assert!(ring >= 14, "ring {ring}/16");
    // Nothing is drawn far from the marker without an explanation.
    let total = changed(&plain, &img, W as i64 / 2, H as i64 / 2, W as i64);
    let near = changed(&plain, &img, lx as i64, ly as i64, 20);
    assert!(total > 30 && total - near < 40, "total {total} near {near}");
}

#[test]
fn vectors_start_at_the_point_and_follow_their_directions() {
    let scene = scene();
    let opts = RenderOptions::sized(W, H);
    let plain = render(&scene, &opts).unwrap();
    let (px, py) = (W / 2, H * 3 / 5);
    let e = explain(&scene, &opts, px, py).unwrap();
    assert!(e.hit && e.surface.as_ref().unwrap().kind == "object");
    let mut img = plain.clone();
    overlay(&mut img, &scene, Some(&e));
    let style = OverlayStyle::DEFAULT;
    let ev = &e.evaluations[0];
    let p = Vec3::from(ev.p);
    let (ox, oy) = project(&scene.observer, p);
    assert!((ox - (px as f64 + 0.5)).abs() < 0.01 && (oy - (py as f64 + 0.5)).abs() < 0.01);
    let light = &ev.lights[0];
    for (dir, colour, name) in [
        (ev.n, style.n, "N"),
        (light.l.unwrap(), style.l, "L"),
        (light.r.unwrap(), style.r, "R"),
    ] {
        // The screen direction of the vector, from two projected points.
        let (tx, ty) = project(&scene.observer, p + Vec3::from(dir) * 0.05);
        let (dx, dy) = (tx - ox, ty - oy);
        let len = dx.hypot(dy);
        assert!(len > 0.05, "{name} not foreshortened away");
        let (ux, uy) = (dx / len, dy / len);
        // Pixels of the vector's colour along its shaft, near the point.
        let mut on = 0;
        for s in [6.0, 9.0, 12.0, 15.0] {
            let found = (-1..=1).any(|k: i32| {
                let (x, y) = (ox + ux * s - uy * k as f64, oy + uy * s + ux * k as f64);
                img.pixel(x as u32, y as u32) == colour
            });
            on += found as u32;
        }
        assert!(on >= 3, "{name}: {on}/4 shaft samples");
    }
    // Blinn-Phong draws H instead of R.
    let opts_b = RenderOptions {
        lighting: Some(LightingModel::BlinnPhong),
        ..opts
    };
    let e = explain(&scene, &opts_b, px, py).unwrap();
    let mut img = render(&scene, &opts_b).unwrap();
    overlay(&mut img, &scene, Some(&e));
    assert!(img.data.chunks(3).any(|c| c == style.h));
    assert!(!img.data.chunks(3).any(|c| c == style.r));
}

#[test]
fn the_explain_command_prints_a_derivation_and_json() {
    let run = |args: &[&str]| common::run(common::root(), args);
    let base = [
        "explain",
        "--pixel",
        "80,70",
        "--size",
        "160x120",
        "--lighting",
        "blinn-phong",
    ];
    let out = run(&base);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "sphere (object 0)",
        "N·L",
        "H = normalize(L + V)",
        "specular",
        "final colour",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
    let mut args = base.to_vec();
    args.push("--json");
    let out = run(&args);
    assert!(out.status.success());
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let scene = Scene::default();
    let img = render(
        &scene,
        &RenderOptions {
            lighting: Some(LightingModel::BlinnPhong),
            ..RenderOptions::sized(160, 120)
        },
    )
    .unwrap();
    let px = img.pixel(80, 70);
    assert_eq!(j["final"], serde_json::json!(px));
    assert_eq!(j["shading"], "gouraud");
    // Bad pixels are input errors (exit 2), never panics.
    for bad in ["80", "x,y", "160,0", "-1,5"] {
        let out = run(&["explain", "--pixel", bad, "--size", "160x120"]);
        assert_eq!(out.status.code(), Some(2), "--pixel {bad}");
    }
}
