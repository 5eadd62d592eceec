//! Quantity channels (docs/MODELS.md#channels) against analytic ray casts:
//! a sphere of known centre and radius is hit by each pixel's camera ray in
//! closed form, and the channel's pixel is compared with the quantity at
//! that exact point of the exact sphere — (N + 1)/2, max(0, N·L), the
//! inverse-square intensity, the cone factor, the linear depth. The
//! tessellated sphere is fine, so the two agree within 3/255 away from the
//! silhouette (a pixel whose neighbours all hit the sphere).

use glam::Vec3;
use lightlab::render::{Camera, Channel, Cpu, Renderer, View};
use lightlab::scene::ShadingModel;
use lightlab::{RenderOptions, Scene};

const W: u32 = 160;
const H: u32 = 120;
const CENTRE: Vec3 = Vec3::new(5.0, 4.0, 5.0);
const RADIUS: f32 = 2.0;

/// A sphere alone (no room), lit by `light`, seen from the front.
fn sphere_scene(light: &str) -> Scene {
    Scene::from_json_str(&format!(
        r#"{{ "Height": 10, "Width": 10, "Depth": 10, "Room": false,
              "LightingModel": "Phong", "ShadingModel": "Phong",
              "Object": [ {{ "type": "sphere", "position": [5, 4, 5], "size": 2, "detail": 256 }} ],
              "LightSource": [ {light} ],
              "Observer": {{ "position": [5, 4.5, 10], "direction": [0, -0.1, -1], "fov": 50 }} }}"#
    ))
    .unwrap()
}

fn channel(scene: &Scene, shading: ShadingModel, name: &str) -> Vec<u8> {
    let mut r = Renderer::new();
    r.set_view(View {
        channel: Channel::parse(name, "channel").unwrap(),
        light: None,
    });
    let opts = RenderOptions {
        shading: Some(shading),
        ..RenderOptions::sized(W, H)
    };
    r.render(scene, &opts).unwrap().data.clone()
}

/// The nearest hit of pixel (i, j)'s camera ray with the exact sphere.
fn hit(camera: &Camera, i: u32, j: u32) -> Option<Vec3> {
    let ray = camera.pixel_ray(i, j);
    let oc = ray.origin - CENTRE;
    let b = oc.dot(ray.direction);
    let c = oc.dot(oc) - RADIUS * RADIUS;
    let disc = b * b - c;
    (disc >= 0.0).then(|| ray.origin + ray.direction * (-b - disc.sqrt()))
}

/// For every interior pixel, the channel's pixel and the expected value at
/// the analytic hit; the share within 3/255, the count and the worst
/// difference.
fn agreement(scene: &Scene, pixels: &[u8], expected: impl Fn(Vec3) -> Vec3) -> (f64, usize, i32) {
    let camera = Camera::new(&scene.observer, W, H);
    let (mut ok, mut n, mut worst) = (0usize, 0usize, 0i32);
    for j in 1..H - 1 {
        for i in 1..W - 1 {
            let Some(p) = hit(&camera, i, j) else {
                continue;
            };
            let interior = [(i - 1, j), (i + 1, j), (i, j - 1), (i, j + 1)]
                .iter()
                .all(|&(x, y)| hit(&camera, x, y).is_some());
            if !interior {
                continue;
            }
            let want = expected(p).clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
            let at = 3 * (j * W + i) as usize;
            let diff = (0..3)
                .map(|c| (pixels[at + c] as i32 - want[c].round() as i32).abs())
                .max()
                .unwrap();
            worst = worst.max(diff);
            ok += (diff <= 3) as usize;
            n += 1;
        }
    }
    (ok as f64 / n.max(1) as f64, n, worst)
}

fn assert_agrees(what: &str, (share, n, worst): (f64, usize, i32)) {
    eprintln!(
        "{what}: {:.3} % of {n} pixels within 3/255, worst {worst}/255",
        share * 100.0
    );
    assert!(n > 5000, "{what}: only {n} interior pixels");
    assert!(
        share >= 0.999,
        "{what}: {:.3} % of {n} pixels within 3/255 (worst {worst})",
        share * 100.0
    );
}

const POINT: &str =
    r#"{ "type": "point", "position": [8, 9, 9], "intensity": 20, "falloff": "inverse-square" }"#;

#[test]
fn the_normal_channel_of_a_sphere_is_its_analytic_normal() {
    let scene = sphere_scene(POINT);
    let px = channel(&scene, ShadingModel::Phong, "normal");
    let n = |p: Vec3| ((p - CENTRE) / RADIUS + Vec3::ONE) * 0.5;
    assert_agrees("normal, Phong shading", agreement(&scene, &px, n));
    // Gouraud interpolates (N + 1)/2 from the vertices: on a fine sphere
    // that too is the normal.
    let px = channel(&scene, ShadingModel::Gouraud, "normal");
    assert_agrees("normal, Gouraud shading", agreement(&scene, &px, n));
}

#[test]
fn n_dot_l_attenuation_and_depth_are_the_analytic_ones() {
    let scene = sphere_scene(POINT);
    let light = Vec3::new(8.0, 9.0, 9.0);
    let px = channel(&scene, ShadingModel::Phong, "ndotl");
    let ndotl = |p: Vec3| {
        let n = (p - CENTRE) / RADIUS;
        Vec3::splat(n.dot((light - p).normalize()).max(0.0))
    };
    assert_agrees("ndotl", agreement(&scene, &px, ndotl));

    let px = channel(&scene, ShadingModel::Phong, "attenuation");
    let falloff = |p: Vec3| Vec3::splat(20.0 / (light - p).length_squared());
    assert_agrees("attenuation", agreement(&scene, &px, falloff));

    // Depth: 0 at the eye, 1 at the farthest vertex, which on a fine
    // sphere is the far pole seen along the viewing direction.
    let camera = Camera::new(&scene.observer, W, H);
    let far = (CENTRE - camera.eye).dot(camera.forward) + RADIUS;
    let px = channel(&scene, ShadingModel::Phong, "depth");
    let depth = |p: Vec3| Vec3::splat((p - camera.eye).dot(camera.forward) / far);
    assert_agrees("depth", agreement(&scene, &px, depth));
}

#[test]
fn the_spot_channel_is_the_cone_factor() {
    // A spotlight above the sphere, aimed at its centre: 1 within
    // 0.8·angle of the axis, 0 outside angle, linear in the cosine between.
    let scene = sphere_scene(
        r#"{ "type": "spotlight", "position": [5, 9, 5], "direction": [0, -1, 0], "angle": 20 }"#,
    );
    let px = channel(&scene, ShadingModel::Phong, "spot");
    let (outer, inner) = (20f32.to_radians().cos(), (0.8 * 20f32).to_radians().cos());
    let cone = |p: Vec3| {
        let cos = (p - Vec3::new(5.0, 9.0, 5.0)).normalize().dot(-Vec3::Y);
        Vec3::splat(((cos - outer) / (inner - outer)).clamp(0.0, 1.0))
    };
    assert_agrees("spot", agreement(&scene, &px, cone));
    // Some of the sphere is inside the cone and some outside.
    let lit = px.chunks(3).filter(|p| p[0] == 255).count();
    assert!(lit > 500, "{lit} pixels fully inside the cone");
}

#[test]
fn quantity_channels_are_the_same_bits_on_every_instruction_set() {
    let scene = Scene::default();
    for name in ["normal", "ndotl", "attenuation", "spot", "depth"] {
        for shading in ShadingModel::ALL {
            let mut pictures = Vec::new();
            for isa in Cpu::available().map(Cpu::isa) {
                let mut r = Renderer::new();
                r.set_instruction_set(isa);
                r.set_view(View {
                    channel: Channel::parse(name, "channel").unwrap(),
                    light: None,
                });
                let opts = RenderOptions {
                    shading: Some(shading),
                    ..RenderOptions::sized(W, H)
                };
                pictures.push((isa, r.render(&scene, &opts).unwrap().data.clone()));
            }
            for (isa, p) in &pictures[1..] {
                assert!(
                    *p == pictures[0].1,
                    "{name} under {shading:?}: {isa:?} differs from {:?}",
                    pictures[0].0
                );
            }
        }
    }
}

#[test]
fn flat_shading_gives_a_quantity_one_value_per_polygon() {
    // Under Flat shading the normal channel is the polygon's own normal
    // at every pixel: a cube facing the camera shows one colour per face.
    let scene = Scene::from_json_str(
        r#"{ "Height": 10, "Width": 10, "Depth": 10, "Room": false,
             "LightingModel": "Phong", "ShadingModel": "Flat",
             "Object": [ { "type": "cube", "position": [5, 5, 5], "size": 2, "detail": 1 } ],
             "LightSource": [ { "type": "directional", "direction": [0, 0, -1] } ],
             "Observer": { "position": [5, 5, 10], "direction": [0, 0, -1] } }"#,
    )
    .unwrap();
    let px = channel(&scene, ShadingModel::Flat, "normal");
    let centre = 3 * ((H / 2) * W + W / 2) as usize;
    // The front face's normal is +z: (N + 1)/2 = (0.5, 0.5, 1).
    assert_eq!(&px[centre..centre + 3], &[128, 128, 255]);
}

#[test]
fn a_sum_over_one_is_divided_by_its_largest_value_at_the_vertices() {
    // Two directional lights from the same direction: N·L sums to 2·(N·L)⁺,
    // largest (2, within the tessellation) where N is the direction, so the
    // channel shows (N·L)⁺ itself rather than a saturated 2·(N·L)⁺.
    let d = Vec3::new(1.0, 2.0, 2.0).normalize();
    let dir = |d: Vec3| {
        format!(
            r#"{{ "type": "directional", "direction": [{}, {}, {}] }}"#,
            -d.x, -d.y, -d.z
        )
    };
    let scene = sphere_scene(&format!("{}, {}", dir(d), dir(d)));
    let px = channel(&scene, ShadingModel::Phong, "ndotl");
    let one = |p: Vec3| Vec3::splat(((p - CENTRE) / RADIUS).dot(d).max(0.0));
    assert_agrees("ndotl of two lights", agreement(&scene, &px, one));

    // One point light of intensity 120, inverse-square (scene positions
    // must differ, so not two at one place): 120/d² exceeds 1 and is
    // largest at the sphere's nearest point to the light, at
    // d₀ = |light − centre| − r, so the channel shows d₀²/d².
    let at = Vec3::new(8.0, 9.0, 9.0);
    let point = r#"{ "type": "point", "position": [8, 9, 9], "intensity": 120, "falloff": "inverse-square" }"#;
    let scene = sphere_scene(point);
    let px = channel(&scene, ShadingModel::Phong, "attenuation");
    let d0 = (at - CENTRE).length() - RADIUS;
    let share = |p: Vec3| Vec3::splat(d0 * d0 / (at - p).length_squared());
    assert_agrees(
        "attenuation of a bright light",
        agreement(&scene, &px, share),
    );
}
