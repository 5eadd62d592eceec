#![allow(clippy::field_reassign_with_default)]
//! Every combination renders sensibly (issue: 4 shapes × 3 shading × 4
//! lighting × 4 light types; 16 lights and 64 objects; the room on or off;
//! the observer anywhere in the room, with objects partly behind it).
//!
//! The oracles are independent of the renderer: the docs/MODELS.md#camera camera and ray
//! casts against ideal spheres and boxes (tests/common), bounding spheres
//! that no drawn pixel may lie outside, interior points whose pixels must be
//! drawn, and the docs/MODELS.md#lighting-models ambient term, which is exact.

mod common;

use common::{add, dot, hit_sphere, mul, norm, sub, v, Cam, V};
use glam::Vec3;
use lightlab::render::Renderer;
use lightlab::scene::*;
use lightlab::RenderOptions;

const W: u32 = 48;
const H: u32 = 36;
const BLACK: [u8; 3] = [0, 0, 0];

const LIGHTING: [LightingModel; 4] = [
    LightingModel::Lambert,
    LightingModel::HalfLambert,
    LightingModel::Phong,
    LightingModel::BlinnPhong,
];
const SHADING: [ShadingModel; 3] = [
    ShadingModel::Flat,
    ShadingModel::Gouraud,
    ShadingModel::Phong,
];
const LIGHTS: [LightType; 4] = [
    LightType::Point,
    LightType::Spotlight,
    LightType::Directional,
    LightType::Ambient,
];

/// Base colour (200, 100, 50) and the same specular colour, so with white
/// lights every lit colour is k·(200, 100, 50) before rounding (docs/MODELS.md#lighting-models:
/// every term is a multiple of Cb or Cs).
fn material() -> Material {
    Material {
        base_colour: Colour::new(200, 100, 50),
        spec_colour: Colour::new(200, 100, 50),
        ka: 0.1,
        kd: Some(1.0),
        ks: 0.5,
        alpha: 10,
        ..Material::default()
    }
}

/// docs/MODELS.md#lighting-models ambient term for the material above under one white ambient
/// light of intensity 1: ka·i·Cb = 0.1·(200, 100, 50)/255, times 255.
const AMBIENT: [u8; 3] = [20, 10, 5];
/// The room's ambient colour: 0.1·(200, 200, 200).
const ROOM_AMBIENT: [u8; 3] = [20, 20, 20];

/// The radius of a sphere around `position` that holds the whole shape
/// (each shape fits the cube [−s, s]³, docs/SCENE_FORMAT.md; the sphere and torus fit
/// the ball of radius s).
fn bounding_radius(o: &Object) -> f64 {
    let s = o.size as f64;
    match o.shape {
        Shape::Sphere | Shape::Torus => s,
        Shape::Cube | Shape::Teapot => s * 3f64.sqrt(),
    }
}

/// A point inside the solid and a radius of ball around it that is inside
/// too: the centre for the sphere (the tessellation's inner ball is > 0.99 s
/// at the default detail), the cube (s) and the teapot (its body holds a
/// ball of 0.33 s around the centre of its bounding box, measured with
/// `Mesh::nearest_polygon`); for the torus the tube's centre circle at the
/// point facing the eye (the tube radius s/3).
fn interior(o: &Object, eye: V) -> (V, f64) {
    let c = v(o.position);
    let s = o.size as f64;
    match o.shape {
        Shape::Sphere => (c, 0.95 * s),
        Shape::Cube => (c, s),
        Shape::Teapot => (c, 0.3 * s),
        Shape::Torus => {
            let to_eye = sub(eye, c);
            let h = norm([to_eye[0], 0.0, to_eye[2]]);
            (add(c, mul(h, 2.0 * s / 3.0)), s / 3.0)
        }
    }
}

/// Distance from point p to the line of the unit ray (o, d), for points in
/// front of o (else infinity).
fn ray_distance(o: V, d: V, p: V) -> f64 {
    let op = sub(p, o);
    let t = dot(op, d);
    if t <= 0.0 {
        return f64::INFINITY;
    }
    (dot(op, op) - t * t).max(0.0).sqrt()
}

fn pixel_ray(cam: &Cam, i: u32, j: u32) -> V {
    cam.ray(i as f64 + 0.5, j as f64 + 0.5)
}

/// The scene of the matrix: one object in the middle of the room, no room,
/// the observer in front and a little above, the light beside the eye.
fn matrix_scene(shape: Shape, light: LightType) -> Scene {
    let mut s = Scene::default();
    s.room = false;
    let centre = Vec3::new(5.0, 5.0, 5.0);
    s.objects = vec![Object {
        shape,
        position: centre,
        size: 1.2,
        material: material(),
        detail: None,
        normals: Default::default(),
    }];
    s.observer = Observer {
        position: Vec3::new(5.0, 6.0, 9.5),
        direction: centre - Vec3::new(5.0, 6.0, 9.5),
        fov: 60.0,
    };
    let at = Vec3::new(5.3, 6.2, 9.4);
    let mut l = LightSource {
        kind: light,
        position: at,
        direction: centre - at,
        colour: Colour::WHITE,
        intensity: Vec3::splat(0.6),
        angle: 40.0,
        falloff: Falloff::None,
    };
    if light == LightType::Ambient {
        l.intensity = Vec3::ONE;
    }
    if light == LightType::Directional {
        l.direction = s.observer.direction;
    }
    s.lights = vec![l];
    s
}

/// Checks one rendered image of one object against the oracles. Returns
/// the number of drawn pixels.
fn check_single(scene: &Scene, image: &lightlab::Image, what: &str) -> usize {
    let cam = Cam::new(&scene.observer, image.width, image.height);
    let o = &scene.objects[0];
    let (c, rb) = (v(o.position), bounding_radius(o));
    let (p, rho) = interior(o, cam.eye);
    let ambient = scene.lights[0].kind == LightType::Ambient;
    let mut drawn = 0;
    let mut must = 0;
    for j in 0..image.height {
        for i in 0..image.width {
            let px = image.pixel(i, j);
            let d = pixel_ray(&cam, i, j);
            // Nothing outside the bounding sphere: no smear, no mirror image.
            if ray_distance(cam.eye, d, c) > rb + 1e-3 {
                assert_eq!(
                    px, BLACK,
                    "{what}: pixel ({i},{j}) outside the object's bound"
                );
                continue;
            }
            // Through the interior ball: the object, lit.
            if ray_distance(cam.eye, d, p) < 0.6 * rho {
                must += 1;
                assert_ne!(px, BLACK, "{what}: pixel ({i},{j}) must show the object");
            }
            if px == BLACK {
                continue;
            }
            drawn += 1;
            if ambient {
                // docs/MODELS.md#lighting-models: an ambient light adds ka·i·Cb in every model, and
                // that is all there is.
                assert_eq!(px, AMBIENT, "{what}: pixel ({i},{j})");
            } else {
                // Every lit colour is k·(200, 100, 50): r = 2g = 4b up to
                // rounding, and no channel clamps at these intensities.
                let [r, g, b] = px.map(|x| x as i32);
                assert!(
                    (2 * g - r).abs() <= 2 && (4 * b - r).abs() <= 3 && r <= 194,
                    "{what}: pixel ({i},{j}) = {px:?} is not a multiple of (200,100,50)"
                );
            }
        }
    }
    assert!(must > 0, "{what}: the interior ball covers no pixel centre");
    drawn
}

#[test]
fn every_shape_shading_lighting_and_light_type_renders() {
    let mut combos = 0;
    for shape in Shape::ALL {
        // One renderer per shape: the tessellation is kept between frames.
        let mut renderer = Renderer::new();
        for light in LIGHTS {
            let mut scene = matrix_scene(shape, light);
            for shading in SHADING {
                for lighting in LIGHTING {
                    scene.shading = shading;
                    scene.lighting = lighting;
                    let what = format!("{shape:?} {shading:?} {lighting:?} {light:?}");
                    let image = renderer
                        .render(&scene, &RenderOptions::sized(W, H))
                        .unwrap_or_else(|e| panic!("{what}: {e}"));
                    assert_eq!((image.width, image.height), (W, H));
                    let drawn = check_single(&scene, image, &what);
                    // The object is about a third of the picture's height.
                    assert!(drawn > 60, "{what}: only {drawn} pixels drawn");
                    combos += 1;
                }
            }
        }
    }
    assert_eq!(combos, 4 * 3 * 4 * 4);
}

#[test]
fn ambient_only_light_gives_the_exact_ambient_colour_on_a_flat_cube() {
    // A coloured ambient light and a non-default ka: c = ka·i·Cb ⊙ Cl
    // (docs/MODELS.md#lighting-models) = 0.25·0.8·(200, 100, 50)/255 ⊙ (255, 128, 64)/255, times
    // 255: (40.0, 10.04, 2.51) → (40, 10, 3).
    let want = [40u8, 10, 3];
    let mut scene = matrix_scene(Shape::Cube, LightType::Ambient);
    scene.shading = ShadingModel::Flat;
    scene.objects[0].material.ka = 0.25;
    scene.lights[0].intensity = Vec3::splat(0.8);
    scene.lights[0].colour = Colour::new(255, 128, 64);
    // Look straight at the +z face.
    scene.observer = Observer {
        position: Vec3::new(5.0, 5.0, 9.0),
        direction: Vec3::NEG_Z,
        fov: 50.0,
    };
    let (w, h) = (96, 72);
    let cam = Cam::new(&scene.observer, w, h);
    for lighting in LIGHTING {
        scene.lighting = lighting;
        let image = lightlab::render(&scene, &RenderOptions::sized(w, h)).unwrap();
        let mut face = 0;
        for j in 0..h {
            for i in 0..w {
                let d = pixel_ray(&cam, i, j);
                // Where the pixel's ray meets the plane z = 6.2 of the front face.
                let t = (6.2 - cam.eye[2]) / d[2];
                let q = add(cam.eye, mul(d, t));
                let inside = (q[0] - 5.0).abs() < 1.2 - 1e-3 && (q[1] - 5.0).abs() < 1.2 - 1e-3;
                let outside = (q[0] - 5.0).abs() > 1.2 + 1e-3 || (q[1] - 5.0).abs() > 1.2 + 1e-3;
                let px = image.pixel(i, j);
                if inside {
                    assert_eq!(px, want, "{lighting:?}: face pixel ({i},{j})");
                    face += 1;
                } else if outside {
                    assert_eq!(px, BLACK, "{lighting:?}: pixel ({i},{j}) off the face");
                }
            }
        }
        // The face is 2.4 wide at 2.8 from the eye: 2.4/2.8/(2·tan 25°)·72 ≈ 66 rows.
        assert!(face > 60 * 60, "{lighting:?}: {face} face pixels");
    }
    // Two ambient lights add up (docs/MODELS.md#lighting-models: sum over lights, then clamp).
    scene.lights.push(scene.lights[0]);
    scene.lights[1].colour = Colour::WHITE;
    scene.lights[1].position = Vec3::new(1.0, 1.0, 1.0);
    let image = lightlab::render(&scene, &RenderOptions::sized(w, h)).unwrap();
    // + 0.25·0.8·(200, 100, 50) = (40, 20, 10): (80.0, 30.04, 12.51) → (80, 30, 13).
    assert_eq!(image.pixel(w / 2, h / 2), [80, 30, 13]);
}

/// 64 objects on an 8×8 grid in the plane z = 3, cycling through the
/// shapes, seen from the front; 16 lights in front of them, four of each
/// type. The ambient ones (1 in all) keep every surface above black: each
/// adds ka·i·Cb in every lighting model (docs/MODELS.md#lighting-models).
fn crowded_scene() -> Scene {
    let mut s = Scene::default();
    s.room = false;
    s.objects.clear();
    for row in 0..8 {
        for col in 0..8 {
            s.objects.push(Object {
                shape: Shape::ALL[(row * 8 + col) % 4],
                position: Vec3::new(1.5 + col as f32, 2.0 + row as f32 * 6.0 / 7.0, 3.0),
                size: 0.35,
                material: material(),
                detail: None,
                normals: Default::default(),
            });
        }
    }
    s.lights.clear();
    for a in 0..4 {
        for b in 0..4 {
            let kind = LIGHTS[(a + b) % 4];
            let position = Vec3::new(2.0 + 2.0 * a as f32, 2.0 + 2.0 * b as f32, 8.0);
            s.lights.push(LightSource {
                kind,
                position,
                direction: Vec3::new(5.0, 5.0, 3.0) - position,
                colour: Colour::WHITE,
                // Small enough that no sum of them clamps (see the checks).
                intensity: Vec3::splat(match kind {
                    LightType::Point | LightType::Spotlight => 1.0,
                    LightType::Directional => 0.05,
                    LightType::Ambient => 0.25,
                }),
                angle: 45.0,
                falloff: Falloff::InverseSquare,
            });
        }
    }
    s.observer = Observer {
        position: Vec3::new(5.0, 5.0, 9.9),
        direction: Vec3::NEG_Z,
        fov: 60.0,
    };
    s
}

#[test]
fn sixteen_lights_and_sixty_four_objects_render() {
    let mut scene = crowded_scene();
    assert_eq!((scene.objects.len(), scene.lights.len()), (64, 16));
    let (w, h) = (160, 120);
    let cam = Cam::new(&scene.observer, w, h);
    let mut renderer = Renderer::new();
    for (shading, lighting) in [
        (ShadingModel::Flat, LightingModel::Lambert),
        (ShadingModel::Gouraud, LightingModel::HalfLambert),
        (ShadingModel::Phong, LightingModel::Phong),
        (ShadingModel::Phong, LightingModel::BlinnPhong),
    ] {
        scene.shading = shading;
        scene.lighting = lighting;
        scene.room = false;
        let what = format!("{shading:?} {lighting:?}");
        let image = renderer
            .render(&scene, &RenderOptions::sized(w, h))
            .unwrap()
            .clone();
        for j in 0..h {
            for i in 0..w {
                let d = pixel_ray(&cam, i, j);
                let px = image.pixel(i, j);
                let near_any = scene
                    .objects
                    .iter()
                    .any(|o| ray_distance(cam.eye, d, v(o.position)) <= bounding_radius(o) + 1e-3);
                if !near_any {
                    assert_eq!(px, BLACK, "{what}: pixel ({i},{j}) between the objects");
                } else if px != BLACK {
                    let [r, g, b] = px.map(|x| x as i32);
                    assert!(
                        (2 * g - r).abs() <= 2 && (4 * b - r).abs() <= 3 && r < 255,
                        "{what}: pixel ({i},{j}) = {px:?}"
                    );
                }
            }
        }
        // Each object shows at the pixel of its interior point.
        for (k, o) in scene.objects.iter().enumerate() {
            let (p, rho) = interior(o, cam.eye);
            let (x, y) = cam.project(p).unwrap();
            let (i, j) = (x.floor() as u32, y.floor() as u32);
            assert!(
                ray_distance(cam.eye, pixel_ray(&cam, i, j), p) < rho,
                "object {k}"
            );
            assert_ne!(
                image.pixel(i, j),
                BLACK,
                "{what}: object {k} ({:?}) missing",
                o.shape
            );
        }
        // The room on: it closes every gap.
        scene.room = true;
        let image = renderer
            .render(&scene, &RenderOptions::sized(w, h))
            .unwrap();
        let holes = image.data.chunks_exact(3).filter(|p| *p == BLACK).count();
        assert_eq!(
            holes, 0,
            "{what}: {holes} background pixels inside the room"
        );
    }
}

// ------------------------------------------------------------ the observer

/// An ideal shape for the per-pixel oracle.
#[derive(Clone, Copy)]
enum Ideal {
    Sphere(V, f64),
    Box(V, f64),
}

/// Entry distance of the unit ray (o, d) into the box c ± s, for an origin
/// outside it.
fn hit_box(o: V, d: V, c: V, s: f64) -> Option<f64> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for a in 0..3 {
        let (lo, hi) = (c[a] - s, c[a] + s);
        if d[a].abs() < 1e-15 {
            if o[a] < lo || o[a] > hi {
                return None;
            }
            continue;
        }
        let (ta, tb) = ((lo - o[a]) / d[a], (hi - o[a]) / d[a]);
        t0 = t0.max(ta.min(tb));
        t1 = t1.min(ta.max(tb));
    }
    (t0 <= t1 && t0 > 0.0).then_some(t0)
}

/// What a pixel's ray sees first: `Some(k)` for object k, `None` for the
/// room or the background. With `outer` every surface is moved out a
/// little, without it in: past the tessellation error for the spheres (the
/// default-detail mesh lies between 0.995 r and r) and past rounding for
/// the boxes. Where the two answers agree, the pixel is certain.
fn first_seen(o: V, d: V, shapes: &[Ideal], outer: bool) -> Option<usize> {
    let mut best: Option<(f64, usize)> = None;
    for (k, s) in shapes.iter().enumerate() {
        let t = match *s {
            Ideal::Sphere(c, r) if outer => hit_sphere(o, d, c, r + 1e-3),
            Ideal::Sphere(c, r) => hit_sphere(o, d, c, 0.994 * r - 1e-3),
            Ideal::Box(c, h) if outer => hit_box(o, d, c, h + 1e-3),
            Ideal::Box(c, h) => hit_box(o, d, c, h - 1e-3),
        };
        if let Some(t) = t {
            if best.is_none_or(|(bt, _)| t < bt) {
                best = Some((t, k));
            }
        }
    }
    best.map(|(_, k)| k)
}

/// Colours of the per-pixel scenes: under one white ambient light of
/// intensity 1 each object shows ka·Cb exactly (docs/MODELS.md#lighting-models).
const OBJECT_BASE: [[u8; 3]; 3] = [[200, 100, 50], [50, 200, 100], [100, 50, 200]];

fn ambient_of(base: [u8; 3]) -> [u8; 3] {
    base.map(|c| (0.1 * c as f64).round() as u8)
}

/// Renders `scene` (ambient light only, objects from `ideal`) and checks every
/// pixel against the ray-cast oracle. Returns the counts of object pixels.
fn check_against_ray_cast(
    scene: &Scene,
    ideal: &[Ideal],
    w: u32,
    h: u32,
    what: &str,
) -> Vec<usize> {
    let image = lightlab::render(scene, &RenderOptions::sized(w, h)).unwrap();
    let cam = Cam::new(&scene.observer, w, h);
    let colours: Vec<[u8; 3]> = OBJECT_BASE.iter().map(|&b| ambient_of(b)).collect();
    let nothing = if scene.room { ROOM_AMBIENT } else { BLACK };
    let mut counts = vec![0; ideal.len()];
    let mut unsure = 0;
    for j in 0..h {
        for i in 0..w {
            let d = pixel_ray(&cam, i, j);
            let small = first_seen(cam.eye, d, ideal, false);
            let big = first_seen(cam.eye, d, ideal, true);
            let px = image.pixel(i, j);
            let seen = match colours.iter().position(|&c| c == px) {
                Some(k) => Some(k),
                None => {
                    assert_eq!(px, nothing, "{what}: pixel ({i},{j}) is {px:?}");
                    None
                }
            };
            if let Some(k) = seen {
                counts[k] += 1;
            }
            if small == big {
                assert_eq!(
                    seen, small,
                    "{what}: pixel ({i},{j}) shows {seen:?}, the ray cast {small:?}"
                );
            } else {
                unsure += 1;
                assert!(
                    seen == small || seen == big,
                    "{what}: pixel ({i},{j}) shows {seen:?}, the ray cast {small:?} or {big:?}"
                );
            }
        }
    }
    assert!(
        unsure * 10 < (w * h) as usize,
        "{what}: {unsure} silhouette pixels"
    );
    counts
}

fn ambient_scene(
    objects: &[(Shape, Vec3, f32)],
    observer: Observer,
    room: bool,
) -> (Scene, Vec<Ideal>) {
    let mut s = Scene::default();
    s.room = room;
    s.objects = objects
        .iter()
        .enumerate()
        .map(|(k, &(shape, position, size))| Object {
            shape,
            position,
            size,
            material: Material {
                base_colour: Colour::new(OBJECT_BASE[k][0], OBJECT_BASE[k][1], OBJECT_BASE[k][2]),
                ..material()
            },
            detail: None,
            normals: Default::default(),
        })
        .collect();
    s.lights = vec![LightSource {
        kind: LightType::Ambient,
        position: Vec3::new(0.5, 9.5, 0.5),
        direction: Vec3::NEG_Y,
        colour: Colour::WHITE,
        intensity: Vec3::ONE,
        angle: 30.0,
        falloff: Falloff::None,
    }];
    s.observer = observer;
    let ideal = objects
        .iter()
        .map(|&(shape, p, size)| match shape {
            Shape::Sphere => Ideal::Sphere(v(p), size as f64),
            Shape::Cube => Ideal::Box(v(p), size as f64),
            _ => unreachable!("only spheres and cubes have a simple ray cast"),
        })
        .collect();
    (s, ideal)
}

fn obs(position: [f32; 3], direction: [f32; 3], fov: f32) -> Observer {
    Observer {
        position: Vec3::from(position),
        direction: Vec3::from(direction),
        fov,
    }
}

#[test]
fn observer_anywhere_in_the_room() {
    let objects = [
        (Shape::Cube, Vec3::new(5.0, 5.0, 2.5), 1.0),
        (Shape::Sphere, Vec3::new(7.0, 3.5, 4.0), 1.2),
        (Shape::Cube, Vec3::new(2.5, 2.0, 6.5), 0.8),
    ];
    let observers = [
        // The room centre, looking at the far wall.
        obs([5.0, 5.0, 5.0], [0.0, 0.0, -1.0], 60.0),
        // A top corner, looking down across the room.
        obs([0.4, 9.6, 9.6], [1.0, -1.0, -1.0], 70.0),
        // Low by the floor, looking up steeply.
        obs([4.0, 0.3, 8.0], [0.3, 1.0, -0.4], 80.0),
        // Straight down and straight up (the up-vector special cases).
        obs([5.0, 9.5, 4.0], [0.0, -1.0, 0.0], 90.0),
        obs([6.0, 0.5, 3.0], [0.0, 1.0, 0.0], 90.0),
        // Close to a wall, looking along it.
        obs([9.7, 4.0, 9.0], [-0.05, 0.0, -1.0], 100.0),
        // Between the objects, looking back at the front wall.
        obs([5.0, 4.0, 5.5], [0.1, 0.2, 1.0], 60.0),
        // Very wide and very narrow fields of view.
        obs([8.0, 8.0, 9.0], [-1.0, -1.0, -2.0], 150.0),
        obs([5.0, 5.0, 9.5], [0.0, 0.0, -1.0], 8.0),
        obs([3.0, 6.0, 8.0], [0.5, -0.4, -1.0], 175.0),
    ];
    for (n, o) in observers.iter().enumerate() {
        for (room, shading) in [
            (true, ShadingModel::Gouraud),
            (false, ShadingModel::Phong),
            (true, ShadingModel::Flat),
        ] {
            let (mut scene, ideal) = ambient_scene(&objects, *o, room);
            scene.shading = shading;
            let what = format!("observer {n} room {room} {shading:?}");
            check_against_ray_cast(&scene, &ideal, 64, 48, &what);
        }
    }
}

#[test]
fn objects_behind_the_camera_produce_no_pixels() {
    // The observer in the middle of the room looking along −z; each shape
    // in turn wholly behind it (z > 5), off-axis so a mirrored image would
    // land inside the picture.
    let eye = obs([5.0, 5.0, 5.0], [0.0, 0.0, -1.0], 60.0);
    for shape in Shape::ALL {
        for (position, size) in [
            (Vec3::new(5.5, 4.5, 7.0), 1.0),
            (Vec3::new(4.0, 6.0, 9.0), 0.8),
            (Vec3::new(5.0, 5.0, 6.5), 1.2),
        ] {
            let mut s = matrix_scene(shape, LightType::Ambient);
            s.objects[0].position = position;
            s.objects[0].size = size;
            s.observer = eye;
            for shading in SHADING {
                s.shading = shading;
                let image = lightlab::render(&s, &RenderOptions::sized(W, H)).unwrap();
                let drawn = image.data.chunks_exact(3).filter(|p| *p != BLACK).count();
                assert_eq!(
                    drawn, 0,
                    "{shape:?} at {position} behind the eye: {drawn} pixels"
                );
                // With the room on, only the room shows.
                s.room = true;
                let image = lightlab::render(&s, &RenderOptions::sized(W, H)).unwrap();
                assert!(
                    image.data.chunks_exact(3).all(|p| p == ROOM_AMBIENT),
                    "{shape:?} at {position} behind the eye, room on"
                );
                s.room = false;
            }
        }
    }
}

#[test]
fn objects_partly_behind_the_camera_are_clipped_not_mirrored() {
    // A cube beside the eye reaching from behind it to in front of it, and
    // a sphere on the other side doing the same; then the eye turned so
    // that a big cube fills one side of the view and extends behind.
    let cases = [
        (
            vec![
                (Shape::Cube, Vec3::new(6.3, 5.0, 5.0), 1.0),
                (Shape::Sphere, Vec3::new(3.9, 5.2, 5.0), 1.0),
            ],
            obs([5.0, 5.0, 5.0], [0.0, 0.0, -1.0], 90.0),
        ),
        (
            vec![
                (Shape::Cube, Vec3::new(5.0, 3.2, 5.0), 1.5),
                (Shape::Sphere, Vec3::new(5.0, 5.0, 1.5), 0.7),
            ],
            obs([5.0, 5.0, 5.0], [0.0, -0.3, -1.0], 100.0),
        ),
        (
            vec![(Shape::Sphere, Vec3::new(6.8, 5.0, 4.2), 1.5)],
            obs([5.0, 5.0, 4.0], [0.0, 0.0, -1.0], 120.0),
        ),
        (
            vec![
                (Shape::Cube, Vec3::new(2.0, 5.0, 5.0), 1.5),
                (Shape::Cube, Vec3::new(6.0, 5.0, 2.0), 0.5),
            ],
            obs([4.0, 5.0, 5.0], [0.3, 0.0, -1.0], 120.0),
        ),
    ];
    for (n, (objects, o)) in cases.iter().enumerate() {
        for room in [false, true] {
            let (scene, ideal) = ambient_scene(objects, *o, room);
            let what = format!("case {n} room {room}");
            let counts = check_against_ray_cast(&scene, &ideal, 96, 72, &what);
            // Each object is partly in view, not clipped away entirely.
            for (k, c) in counts.iter().enumerate() {
                assert!(*c > 20, "{what}: object {k} shows {c} pixels");
            }
        }
    }
}

#[test]
fn tiny_and_thin_images() {
    let objects = [
        (Shape::Sphere, Vec3::new(5.0, 5.0, 5.0), 1.5),
        (Shape::Cube, Vec3::new(6.5, 4.0, 3.0), 1.0),
    ];
    let o = obs([4.0, 5.5, 9.0], [0.2, -0.1, -1.0], 60.0);
    for (w, h) in [(1, 1), (2, 1), (1, 2), (3, 200), (200, 3), (7, 5)] {
        for room in [false, true] {
            let (scene, ideal) = ambient_scene(&objects, o, room);
            let what = format!("{w}x{h} room {room}");
            let image = lightlab::render(&scene, &RenderOptions::sized(w, h)).unwrap();
            assert_eq!(image.data.len(), (w * h * 3) as usize, "{what}");
            if w * h >= 20 {
                check_against_ray_cast(&scene, &ideal, w, h, &what);
            }
        }
    }
}
