#![allow(clippy::field_reassign_with_default)]
//! Behaviour the original project's system tests checked, as automatic
//! image checks, plus the camera mapping and clipping (docs/MODELS.md#camera).

mod common;

use common::*;
use glam::Vec3;
use lightlab::scene::defaults;
use lightlab::scene::*;
use lightlab::{render, ErrorCode, Image, RenderOptions};

const W: u32 = 200;
const H: u32 = 150;

/// A sphere alone (no room) lit by one point light, Phong shading.
fn lone_sphere(model: LightingModel) -> Scene {
    let mut s = Scene::default();
    s.room = false;
    s.lighting = model;
    s.shading = ShadingModel::Phong;
    s.objects[0].position = Vec3::new(5.0, 3.0, 5.0);
    s.objects[0].size = 2.0;
    s.objects[0].material.base_colour = Colour::new(180, 40, 40);
    s.objects[0].detail = Some(128);
    s.lights[0].position = Vec3::new(7.0, 7.0, 9.0);
    s.observer = Observer {
        position: Vec3::new(5.0, 3.0, 11.0),
        direction: Vec3::new(0.0, 0.0, -1.0),
        fov: 50.0,
    };
    s
}

/// Pixels whose centre ray hits the ideal sphere (shrunk a little so that
/// only pixels certainly on the mesh count).
fn sphere_pixels(s: &Scene) -> Vec<(u32, u32)> {
    let cam = Cam::new(&s.observer, W, H);
    let o = &s.objects[0];
    let mut out = Vec::new();
    for j in 0..H {
        for i in 0..W {
            if hit_sphere(
                cam.eye,
                cam.ray(i as f64 + 0.5, j as f64 + 0.5),
                v(o.position),
                o.size as f64 * 0.98,
            )
            .is_some()
            {
                out.push((i, j));
            }
        }
    }
    out
}

fn img(s: &Scene) -> Image {
    render(s, &RenderOptions::sized(W, H)).unwrap()
}

fn luma(c: [u8; 3]) -> u32 {
    c.iter().map(|&x| x as u32).sum()
}

#[test]
fn half_lambert_leaves_far_fewer_near_black_pixels_than_lambert() {
    let count_dark = |model| {
        let s = lone_sphere(model);
        let im = img(&s);
        sphere_pixels(&s)
            .iter()
            .filter(|&&(i, j)| luma(im.pixel(i, j)) < 15)
            .count()
    };
    let mut half = lone_sphere(LightingModel::HalfLambert);
    half.objects[0].material.kd = Some(0.5);
    let lambert = count_dark(LightingModel::Lambert);
    let half_dark = {
        let im = img(&half);
        sphere_pixels(&half)
            .iter()
            .filter(|&&(i, j)| luma(im.pixel(i, j)) < 15)
            .count()
    };
    assert!(
        lambert > 1000,
        "Lambert should leave the far side dark: {lambert}"
    );
    assert!(
        half_dark * 4 < lambert,
        "half-Lambert {half_dark} vs Lambert {lambert} near-black pixels"
    );
}

#[test]
fn raising_ks_brightens_the_highlight() {
    let peak = |ks: f32| {
        let mut s = lone_sphere(LightingModel::Phong);
        s.objects[0].material.ks = ks;
        let im = img(&s);
        sphere_pixels(&s)
            .iter()
            .map(|&(i, j)| im.pixel(i, j)[1] as u32)
            .max()
            .unwrap()
    };
    let (low, high) = (peak(0.1), peak(0.9));
    assert!(
        high > low + 40,
        "green peak (specular only, base has little green): ks 0.1 → {low}, ks 0.9 → {high}"
    );
}

#[test]
fn raising_alpha_shrinks_the_highlight() {
    let area = |alpha: u32| {
        let mut s = lone_sphere(LightingModel::BlinnPhong);
        s.objects[0].material.alpha = alpha;
        s.objects[0].material.ks = 1.0;
        // No blue in the base colour: blue comes from the specular term alone.
        s.objects[0].material.base_colour = Colour::new(180, 40, 0);
        let im = img(&s);
        sphere_pixels(&s)
            .iter()
            .filter(|&&(i, j)| im.pixel(i, j)[2] > 60)
            .count()
    };
    let (a10, a100) = (area(10), area(100));
    assert!(a100 > 0, "the highlight must not vanish");
    assert!(
        a100 * 3 < a10,
        "highlight area: alpha 10 → {a10} px, alpha 100 → {a100} px"
    );
}

#[test]
fn black_base_with_phong_leaves_only_the_highlight() {
    let mut s = lone_sphere(LightingModel::Phong);
    s.objects[0].material.base_colour = Colour::BLACK;
    s.objects[0].material.spec_colour = Colour::WHITE;
    let im = img(&s);
    let px = sphere_pixels(&s);
    let lit: Vec<_> = px
        .iter()
        .filter(|&&(i, j)| luma(im.pixel(i, j)) > 0)
        .collect();
    assert!(!lit.is_empty(), "the highlight is there");
    assert!(
        lit.len() * 3 < px.len(),
        "only the highlight is lit: {} of {} pixels",
        lit.len(),
        px.len()
    );
    for &&(i, j) in &lit {
        let c = im.pixel(i, j);
        assert!(
            c[0] == c[1] && c[1] == c[2],
            "highlight pixels are grey (white specular only), got {c:?}"
        );
    }
    // The highlight sits where the formula of docs/MODELS.md puts it: compare the centroid
    // of the brightest rendered pixels with that of the oracle's.
    let cam = Cam::new(&s.observer, W, H);
    let o = &s.objects[0];
    let lights: Vec<L> = s.lights.iter().map(L::of).collect();
    let oracle = |i: u32, j: u32| {
        let d = cam.ray(i as f64 + 0.5, j as f64 + 0.5);
        let t = hit_sphere(cam.eye, d, v(o.position), o.size as f64).unwrap();
        let p = add(cam.eye, mul(d, t));
        let n = norm(sub(p, v(o.position)));
        let c = to8(spec_colour(s.lighting, &o.material, &lights, cam.eye, p, n));
        luma(c)
    };
    let centroid = |f: &dyn Fn(u32, u32) -> u32| {
        let max = px.iter().map(|&(i, j)| f(i, j)).max().unwrap();
        let top: Vec<_> = px.iter().filter(|&&(i, j)| f(i, j) + 6 >= max).collect();
        let n = top.len() as f64;
        (
            top.iter().map(|p| p.0 as f64).sum::<f64>() / n,
            top.iter().map(|p| p.1 as f64).sum::<f64>() / n,
        )
    };
    let best = centroid(&oracle);
    let brightest = centroid(&|i, j| luma(im.pixel(i, j)));
    let dist = ((best.0 - brightest.0).powi(2) + (best.1 - brightest.1).powi(2)).sqrt();
    assert!(
        dist <= 1.5,
        "highlight centre {brightest:?} vs the formula's {best:?}"
    );
}

#[test]
fn moving_the_light_left_moves_the_brightest_pixel_left() {
    let brightest_x = |x: f32| {
        let mut s = lone_sphere(LightingModel::Lambert);
        s.lights[0].position.x = x;
        let im = img(&s);
        let px = sphere_pixels(&s);
        let max = px.iter().map(|&(i, j)| luma(im.pixel(i, j))).max().unwrap();
        let top: Vec<_> = px
            .iter()
            .filter(|&&(i, j)| luma(im.pixel(i, j)) + 3 >= max)
            .collect();
        top.iter().map(|p| p.0 as f64).sum::<f64>() / top.len() as f64
    };
    let (right, left) = (brightest_x(8.0), brightest_x(2.0));
    assert!(
        left + 10.0 < right,
        "brightest column: light at x=8 → {right:.1}, at x=2 → {left:.1}"
    );
}

/// Floor pixels: the centre ray meets y = 0 inside the room before any wall,
/// and misses the sphere.
fn floor_pixels(s: &Scene) -> Vec<(u32, u32, V)> {
    let cam = Cam::new(&s.observer, W, H);
    let o = &s.objects[0];
    let mut out = Vec::new();
    for j in 0..H {
        for i in 0..W {
            let d = cam.ray(i as f64 + 0.5, j as f64 + 0.5);
            let Some(t) = hit_plane_y(cam.eye, d, 0.0) else {
                continue;
            };
            let p = add(cam.eye, mul(d, t));
            let inside = p[0] > 0.05
                && p[0] < s.width as f64 - 0.05
                && p[2] > 0.05
                && p[2] < s.depth as f64 - 0.05;
            let blocked = hit_sphere(cam.eye, d, v(o.position), o.size as f64 * 1.05).is_some();
            if inside && !blocked {
                out.push((i, j, p));
            }
        }
    }
    out
}

#[test]
fn a_spotlight_lights_a_disc_on_the_floor_and_leaves_the_rest_dark() {
    let mut s = Scene::default();
    s.objects[0].position = Vec3::new(2.0, 1.0, 2.0);
    s.objects[0].size = 1.0;
    let mut spot = defaults::light(LightType::Spotlight, s.room_size());
    spot.position = Vec3::new(5.0, 9.0, 5.0);
    spot.direction = Vec3::new(0.0, -1.0, 0.0);
    spot.angle = 25.0;
    spot.intensity = Vec3::splat(80.0);
    s.lights = vec![spot];
    s.observer = Observer {
        position: Vec3::new(5.0, 7.0, 9.9),
        direction: Vec3::new(0.0, -1.0, -0.9),
        fov: 70.0,
    };
    let im = img(&s);
    let floor = floor_pixels(&s);
    assert!(floor.len() > 5000);
    let radius = 9.0 * 25f64.to_radians().tan();
    let (mut inside_lit, mut inside, mut outside_dark, mut outside) = (0, 0, 0, 0);
    for &(i, j, p) in &floor {
        let r = ((p[0] - 5.0).powi(2) + (p[2] - 5.0).powi(2)).sqrt();
        let c = luma(im.pixel(i, j));
        if r < radius * 0.7 {
            inside += 1;
            inside_lit += (c > 60) as usize;
        } else if r > radius * 1.15 {
            outside += 1;
            outside_dark += (c == 0) as usize;
        }
    }
    assert!(inside > 500 && outside > 500);
    assert!(
        inside_lit as f64 > 0.99 * inside as f64,
        "disc lit: {inside_lit}/{inside}"
    );
    assert!(
        outside_dark as f64 > 0.99 * outside as f64,
        "outside dark: {outside_dark}/{outside}"
    );
}

#[test]
fn a_directional_light_with_lambert_gives_every_floor_pixel_one_colour() {
    for shading in ShadingModel::ALL {
        let mut s = Scene::default();
        s.shading = shading;
        s.objects[0].position = Vec3::new(8.0, 1.0, 2.0);
        s.objects[0].size = 1.0;
        let mut light = defaults::light(LightType::Directional, s.room_size());
        light.direction = Vec3::new(0.3, -1.0, -0.2);
        s.lights = vec![light];
        let im = img(&s);
        let floor = floor_pixels(&s);
        assert!(floor.len() > 5000);
        let first = im.pixel(floor[0].0, floor[0].1);
        let n_l = 1.0 / (0.09f64 + 1.0 + 0.04).sqrt();
        let want = to8([200.0 / 255.0 * n_l; 3]);
        assert_eq!(first, want, "{shading:?}: floor colour vs max(0, N·L)·Cb");
        for &(i, j, _) in &floor {
            assert_eq!(im.pixel(i, j), first, "{shading:?}: floor pixel ({i}, {j})");
        }
    }
}

#[test]
fn a_point_of_known_position_lands_on_the_pixel_the_spec_says() {
    // Observer looking along −z: r = +x, u = +y. With fov 90 (t = 1) and a
    // 2:1 image, the point (6, 5.5, 5) seen from (5, 5, 10) has camera
    // coordinates (1, 0.5, 5), ndc (0.1, 0.1), pixel (110, 45) at 200×100.
    let mut s = Scene::default();
    s.room = false;
    s.objects[0].position = Vec3::new(6.0, 5.5, 5.0);
    s.objects[0].size = 0.1;
    s.lights[0].kind = LightType::Ambient;
    s.lights[0].intensity = Vec3::splat(10.0);
    s.observer = Observer {
        position: Vec3::new(5.0, 5.0, 10.0),
        direction: Vec3::new(0.0, 0.0, -1.0),
        fov: 90.0,
    };
    let im = render(&s, &RenderOptions::sized(200, 100)).unwrap();
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0.0);
    for j in 0..100 {
        for i in 0..200 {
            if luma(im.pixel(i, j)) > 0 {
                sx += i as f64 + 0.5;
                sy += j as f64 + 0.5;
                n += 1.0;
            }
        }
    }
    assert!(n >= 1.0, "the marker is visible");
    assert!(
        (sx / n - 110.0).abs() < 0.75 && (sy / n - 45.0).abs() < 0.75,
        "centroid ({}, {})",
        sx / n,
        sy / n
    );
    let cam = lightlab::render::Camera::new(&s.observer, 200, 100);
    let p = cam.project(Vec3::new(6.0, 5.5, 5.0)).unwrap();
    assert!(
        (p.x - 110.0).abs() < 1e-4 && (p.y - 45.0).abs() < 1e-4,
        "{p}"
    );
    // Looking straight down: up becomes +z, so +x is to the left... checked by the oracle.
    let down = Observer {
        position: Vec3::new(5.0, 9.0, 5.0),
        direction: Vec3::new(0.0, -2.0, 0.0),
        fov: 60.0,
    };
    let cam = lightlab::render::Camera::new(&down, 100, 100);
    let oracle = Cam::new(&down, 100, 100);
    let q = Vec3::new(6.0, 1.0, 4.0);
    let got = cam.project(q).unwrap();
    let want = oracle.project(v(q)).unwrap();
    assert!((got.x as f64 - want.0).abs() < 1e-3 && (got.y as f64 - want.1).abs() < 1e-3);
}

#[test]
fn geometry_behind_the_camera_is_clipped_not_mirrored() {
    // A sphere only behind the observer: nothing at all may be drawn.
    let mut s = Scene::default();
    s.room = false;
    s.objects[0].position = Vec3::new(5.0, 5.0, 8.0);
    s.objects[0].size = 1.0;
    s.lights[0].kind = LightType::Ambient;
    s.observer = Observer {
        position: Vec3::new(5.0, 5.0, 5.0),
        direction: Vec3::new(0.0, 0.0, -1.0),
        fov: 60.0,
    };
    let im = img(&s);
    assert!(
        im.data.iter().all(|&b| b == 0),
        "a sphere behind the camera drew pixels"
    );
    // A sphere straddling the eye's plane: only the part in front is drawn,
    // exactly where the oracle's ray cast hits it.
    s.objects[0].position = Vec3::new(6.2, 5.0, 5.3);
    s.objects[0].size = 1.0;
    s.objects[0].detail = Some(256);
    let im = img(&s);
    let cam = Cam::new(&s.observer, W, H);
    let (mut agree, mut total) = (0, 0);
    for j in 0..H {
        for i in 0..W {
            let d = cam.ray(i as f64 + 0.5, j as f64 + 0.5);
            // With the camera outside the sphere, the visible hit is the front one.
            let hit = hit_sphere(cam.eye, d, v(s.objects[0].position), 1.0).is_some();
            let drawn = luma(im.pixel(i, j)) > 0;
            total += 1;
            agree += (hit == drawn) as usize;
        }
    }
    assert!(
        agree as f64 > 0.99 * total as f64,
        "coverage matches the ray cast: {agree}/{total}"
    );
}

#[test]
fn sizes_above_8192_are_refused() {
    let s = Scene::default();
    let e = render(&s, &RenderOptions::sized(8193, 10)).unwrap_err();
    assert_eq!(e.code(), ErrorCode::ImageTooLarge);
    let e = render(&s, &RenderOptions::sized(10, 100_000)).unwrap_err();
    assert_eq!(e.code(), ErrorCode::ImageTooLarge);
}

#[test]
fn the_default_scene_shows_the_whole_sphere_lit_bright_on_one_side_dark_on_the_other() {
    let s = Scene::default();
    let im = render(&s, &RenderOptions::default()).unwrap();
    let cam = Cam::new(&s.observer, 800, 600);
    let o = &s.objects[0];
    let c = v(o.position);
    // The whole sphere is in view: its silhouette points project inside the image.
    for k in 0..64 {
        let a = k as f64 / 64.0 * std::f64::consts::TAU;
        let p = add(c, [a.cos() * 1.5, a.sin() * 1.5, 0.0]);
        let (x, y) = cam.project(p).unwrap();
        assert!(x > 0.0 && x < 800.0 && y > 0.0 && y < 600.0);
    }
    let (cx, cy) = cam.project(c).unwrap();
    let mut max = 0;
    let mut min = 255 * 3;
    for j in 0..600 {
        for i in 0..800 {
            if hit_sphere(cam.eye, cam.ray(i as f64 + 0.5, j as f64 + 0.5), c, 1.45).is_some() {
                let l = im.pixel(i, j);
                max = max.max(*l.iter().max().unwrap());
                min = min.min(luma(l));
            }
        }
    }
    assert!(max >= 200, "lit side bright: {max}");
    assert!(min < 10, "far side dark: {min}");
    assert!((cx - 400.0).abs() < 100.0 && (cy - 300.0).abs() < 150.0);
}
