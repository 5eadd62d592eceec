//! Save then load gives an equal scene, for generated valid scenes of every
//! shape, light type, model, colour and float; the default scene matches
//! docs/SCENE_FORMAT.md#the-default-scene and its saved file loads without asking for anything.

mod common;

use glam::Vec3;
use lightlab::io::{parse_scene, Missing};
use lightlab::scene::validate::validate;
use lightlab::scene::{
    Colour, Falloff, LightSource, LightType, LightingModel, Material, Object, Observer,
    ShadingModel, Shape,
};
use lightlab::Scene;
use proptest::prelude::*;
use proptest::strategy::ValueTree;

use common::{dot, len, norm, sub, v as f, Scratch};

// ------------------------------------------------------------ strategies

/// A fraction in [0, 1], often exactly a bound.
fn unit() -> impl Strategy<Value = f32> {
    prop_oneof![
        1 => Just(0.0f32),
        1 => Just(1.0f32),
        1 => Just(-0.0f32),
        6 => 0.0f32..=1.0,
    ]
}

/// A float in [lo, hi] (inclusive), often a bound.
fn closed(lo: f32, hi: f32) -> impl Strategy<Value = f32> {
    prop_oneof![1 => Just(lo), 1 => Just(hi), 6 => lo..=hi]
}

/// A float in (lo, hi), bounds excluded; the values next to them included.
fn open(lo: f32, hi: f32) -> impl Strategy<Value = f32> {
    let above = f32::from_bits(lo.to_bits() + 1);
    let below = f32::from_bits(hi.to_bits() - 1);
    prop_oneof![1 => Just(above), 1 => Just(below), 6 => above..=below]
}

/// A positive finite float, of any magnitude (subnormals included).
fn positive() -> impl Strategy<Value = f32> {
    prop_oneof![
        1 => Just(f32::MIN_POSITIVE),
        1 => Just(f32::from_bits(1)),
        1 => Just(f32::MAX),
        3 => 1e-3f32..1e3,
        3 => {
            use proptest::num::f32::*;
            POSITIVE | NORMAL | SUBNORMAL
        },
    ]
    .prop_filter("positive and finite", |x| *x > 0.0 && x.is_finite())
}

/// A room extent: 0 < v ≤ 100.
fn extent() -> impl Strategy<Value = f32> {
    prop_oneof![
        1 => Just(100.0f32),
        1 => Just(f32::from_bits(1)),
        6 => 0.01f32..=100.0,
    ]
}

/// Any finite float.
fn finite() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => -1e3f32..1e3,
        1 => {
            use proptest::num::f32::*;
            POSITIVE | NEGATIVE | NORMAL | SUBNORMAL | ZERO
        },
    ]
}

fn finite_vec() -> impl Strategy<Value = Vec3> {
    (finite(), finite(), finite()).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn nonzero_vec() -> impl Strategy<Value = Vec3> {
    finite_vec().prop_filter("non-zero", |v| *v != Vec3::ZERO)
}

/// A point inside a room of size `room` (bounds inclusive).
fn inside(room: Vec3) -> impl Strategy<Value = Vec3> {
    (unit(), unit(), unit()).prop_map(move |(a, b, c)| {
        // The product can round above the extent only if the fraction is 1.
        Vec3::new(a * room.x, b * room.y, c * room.z).min(room)
    })
}

fn colour() -> impl Strategy<Value = Colour> {
    any::<[u8; 3]>().prop_map(|[r, g, b]| Colour::new(r, g, b))
}

fn material() -> impl Strategy<Value = Material> {
    (
        colour(),
        colour(),
        closed(0.0, 1.0),
        prop::option::of(closed(0.5, 1.0)),
        closed(0.0, 1.0),
        prop_oneof![Just(0u32), Just(1000u32), 0u32..=1000],
        (
            closed(0.0, 1.0),
            closed(0.0, 2.0),
            2u32..=16,
            colour(),
            colour(),
        ),
    )
        .prop_map(
            |(
                base_colour,
                spec_colour,
                ka,
                kd,
                ks,
                alpha,
                (roughness, minnaert_k, bands, cool_colour, warm_colour),
            )| Material {
                base_colour,
                spec_colour,
                ka,
                kd,
                ks,
                alpha,
                roughness,
                minnaert_k,
                bands,
                cool_colour,
                warm_colour,
            },
        )
}

fn shape() -> impl Strategy<Value = Shape> {
    prop::sample::select(Shape::ALL.to_vec())
}

fn object(room: Vec3) -> impl Strategy<Value = Object> {
    (shape(), inside(room), positive(), material()).prop_flat_map(
        |(shape, position, size, material)| {
            let detail = prop_oneof![
                Just(None),
                Just(Some(shape.min_detail())),
                Just(Some(shape.max_detail())),
                (shape.min_detail()..=shape.max_detail()).prop_map(Some),
            ];
            detail.prop_map(move |detail| Object {
                shape,
                position,
                size,
                material,
                detail,
                normals: Default::default(),
            })
        },
    )
}

fn intensity() -> impl Strategy<Value = Vec3> {
    let channel = || {
        prop_oneof![
            1 => Just(0.0f32),
            3 => 0.0f32..100.0,
            1 => positive(),
        ]
    };
    prop_oneof![
        channel().prop_map(Vec3::splat),
        (channel(), channel(), channel()).prop_map(|(r, g, b)| Vec3::new(r, g, b)),
    ]
}

fn light(room: Vec3) -> impl Strategy<Value = LightSource> {
    (
        prop::sample::select(LightType::ALL.to_vec()),
        inside(room),
        finite_vec(),
        nonzero_vec(),
        colour(),
        intensity(),
        open(0.0, 90.0),
        prop::sample::select(vec![
            Falloff::InverseSquare,
            Falloff::InverseLinear,
            Falloff::None,
        ]),
    )
        .prop_map(
            |(kind, inside, anywhere, direction, colour, intensity, angle, falloff)| LightSource {
                kind,
                // Directional and ambient lights may sit anywhere.
                position: if kind.is_positional() {
                    inside
                } else {
                    anywhere
                },
                direction,
                colour,
                intensity,
                angle,
                falloff,
            },
        )
}

fn observer(room: Vec3) -> impl Strategy<Value = Observer> {
    (inside(room), nonzero_vec(), open(0.0, 180.0)).prop_map(|(position, direction, fov)| {
        Observer {
            position,
            direction,
            fov,
        }
    })
}

/// Valid scenes: every generated one passes the validator (positions that
/// happen to coincide are filtered out).
fn scene() -> impl Strategy<Value = Scene> {
    (extent(), extent(), extent())
        .prop_flat_map(|(width, height, depth)| {
            let room = Vec3::new(width, height, depth);
            let objects = prop_oneof![
                6 => prop::collection::vec(object(room), 1..=4),
                1 => prop::collection::vec(object(room), 60..=64),
            ];
            let lights = prop_oneof![
                6 => prop::collection::vec(light(room), 1..=4),
                1 => prop::collection::vec(light(room), 14..=16),
            ];
            (
                Just(room),
                prop::sample::select(LightingModel::ALL.to_vec()),
                prop::sample::select(ShadingModel::ALL.to_vec()),
                any::<bool>(),
                objects,
                lights,
                observer(room),
            )
        })
        .prop_map(
            |(room, lighting, shading, room_on, objects, lights, observer)| Scene {
                width: room.x,
                height: room.y,
                depth: room.z,
                lighting,
                shading,
                room: room_on,
                objects,
                lights,
                observer,
            },
        )
        .prop_filter("valid scenes only", |s| validate(s).is_ok())
}

// ------------------------------------------------------------ round trip

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn save_then_load_gives_an_equal_scene(s in scene()) {
        let text = s.to_json_string();
        // Every key is written, so nothing needs asking about.
        let back = parse_scene(&text, Some("saved.json"), Missing::Refuse);
        prop_assert_eq!(back.as_ref(), Ok(&s), "{}", text);
        // And saving the loaded scene writes the same text.
        prop_assert_eq!(back.unwrap().to_json_string(), text);
    }
}

#[test]
fn save_and_load_through_a_file() {
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let dir = Scratch::new("generated");
    let path = dir.join("generated.json");
    for _ in 0..50 {
        let s = scene().new_tree(&mut runner).unwrap().current();
        s.save(&path, true).unwrap();
        assert_eq!(Scene::load(&path).unwrap(), s);
        assert_eq!(lightlab::io::load_scene(&path, Missing::Refuse).unwrap(), s);
    }
    // Without permission an existing file is kept.
    let before = std::fs::read_to_string(&path).unwrap();
    let err = Scene::default().save(&path, false).unwrap_err();
    assert_eq!(err.code(), lightlab::ErrorCode::InvalidFileName);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
}

#[test]
fn the_largest_scene_is_far_below_the_size_limit() {
    // 64 objects and 16 lights, every number needing nine digits.
    let mut s = Scene::default();
    let odd = |i: usize| 1.0 + i as f32 / 9.0 + 1e-6;
    s.objects = (0..64)
        .map(|i| Object {
            position: Vec3::new(odd(i), odd(i + 1), odd(i + 2)),
            size: odd(i),
            detail: Some(100),
            normals: Default::default(),
            material: Material {
                ka: 0.123_456_79,
                kd: Some(0.567_890_1),
                ks: 0.987_654_3,
                alpha: 999,
                roughness: 0.123_456_79,
                minnaert_k: 1.987_654_3,
                base_colour: Colour::new(255, 255, 255),
                spec_colour: Colour::new(255, 255, 255),
                ..Material::default()
            },
            ..s.objects[0]
        })
        .collect();
    s.lights = (0..16)
        .map(|i| LightSource {
            kind: LightType::Spotlight,
            position: Vec3::new(odd(i), 9.123_457, 9.234_568),
            direction: Vec3::new(-odd(i), -1.234_567_9, -2.345_678_9),
            intensity: Vec3::new(odd(i), odd(i + 1), odd(i + 2)),
            angle: 45.678_9,
            ..s.lights[0]
        })
        .collect();
    validate(&s).unwrap();
    let len = s.to_json_string().len();
    assert!(len < 64 * 1024, "{len} bytes");
    assert!(len * 16 < lightlab::io::MAX_BYTES, "{len} bytes");
}

#[test]
fn saved_default_scene_loads_without_asking() {
    let text = Scene::default().to_json_string();
    let back = parse_scene(&text, None, Missing::Refuse).unwrap();
    assert_eq!(back, Scene::default());
    let dir = Scratch::new("default");
    let path = dir.join("default.json");
    Scene::default().save(&path, false).unwrap();
    assert_eq!(
        lightlab::io::load_scene(&path, Missing::Refuse).unwrap(),
        Scene::default()
    );
}

#[test]
fn saved_file_uses_the_spec_keys() {
    let text = Scene::default().to_json_string();
    let v: serde_json::Value = serde_json::from_str(&text).expect("plain JSON");
    let top: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    for key in [
        "Height",
        "Width",
        "Depth",
        "LightingModel",
        "ShadingModel",
        "Room",
        "Object",
        "LightSource",
        "Observer",
    ] {
        assert!(top.contains(&key), "{key} in {text}");
    }
    let o = &v["Object"][0];
    for key in [
        "type",
        "position",
        "size",
        "base_colour",
        "spec_colour",
        "ka",
        "ks",
        "alpha",
        "roughness",
        "minnaert_k",
        "bands",
        "cool_colour",
        "warm_colour",
    ] {
        assert!(o.get(key).is_some(), "Object[0].{key} in {text}");
    }
    // A kd the scene leaves to the lighting model stays out.
    assert!(o.get("kd").is_none(), "{text}");
    let l = &v["LightSource"][0];
    for key in [
        "type",
        "position",
        "direction",
        "light_colour",
        "intensity",
        "angle",
        "falloff",
    ] {
        assert!(l.get(key).is_some(), "LightSource[0].{key} in {text}");
    }
    for key in ["position", "direction", "fov"] {
        assert!(v["Observer"].get(key).is_some(), "Observer.{key} in {text}");
    }
    // Indented, one member per line.
    assert!(text.lines().count() > 30, "{text}");
}

// ------------------------------------------------- the default scene (docs/SCENE_FORMAT.md#the-default-scene)

fn angle_deg(a: [f64; 3], b: [f64; 3]) -> f64 {
    dot(norm(a), norm(b)).clamp(-1.0, 1.0).acos().to_degrees()
}

#[test]
fn default_scene_matches_spec_section_8() {
    let s = Scene::default();
    // "a 10×10×10 room"
    assert_eq!((s.width, s.height, s.depth), (10.0, 10.0, 10.0));
    // docs/SCENE_FORMAT.md: Room defaults to true.
    assert!(s.room);
    // "Gouraud shading, Lambert lighting"
    assert_eq!(s.shading, ShadingModel::Gouraud);
    assert_eq!(s.lighting, LightingModel::Lambert);

    // "one white sphere of size 1.5 resting on the floor near the room's centre"
    assert_eq!(s.objects.len(), 1);
    let o = &s.objects[0];
    assert_eq!(o.shape, Shape::Sphere);
    assert_eq!(o.size, 1.5);
    assert_eq!(o.material.base_colour, Colour::new(255, 255, 255));
    // A sphere of size s has radius s (docs/SCENE_FORMAT.md): resting on the floor y = 0.
    assert_eq!(o.position.y - o.size, 0.0);
    assert!((o.position.x - 5.0).abs() <= 1.0 && (o.position.z - 5.0).abs() <= 1.0);
    // The other material values are the docs/SCENE_FORMAT.md defaults.
    assert_eq!(o.material.spec_colour, Colour::new(255, 255, 255));
    assert_eq!(
        (
            o.material.ka,
            o.material.kd,
            o.material.ks,
            o.material.alpha
        ),
        (0.1, None, 0.5, 10)
    );
    assert_eq!(o.detail, None);

    // "the observer near the front wall looking at the sphere"
    let eye = s.observer.position;
    let near_wall = eye.z.min(s.depth - eye.z);
    assert!(near_wall <= 1.0, "observer {eye} is not near a front wall");
    // The front wall is the one the observer is near.
    let front_z = if eye.z > s.depth / 2.0 { s.depth } else { 0.0 };
    let to_sphere = sub(f(o.position), f(eye));
    assert!(angle_deg(f(s.observer.direction), to_sphere) < 1.0);
    // docs/MODELS.md#camera: fov defaults to 60.
    assert_eq!(s.observer.fov, 60.0);
    // "The whole sphere is in view": its angular radius plus its offset from
    // the view axis fits in half the vertical field of view (the narrower
    // one at the default 800×600).
    let offset = angle_deg(f(s.observer.direction), to_sphere);
    let radius = (o.size as f64 / len(to_sphere)).asin().to_degrees();
    assert!(offset + radius < s.observer.fov as f64 / 2.0);
    // The observer is outside the sphere.
    assert!(len(to_sphere) > o.size as f64);

    // "one white point light above and in front of it to one side"
    assert_eq!(s.lights.len(), 1);
    let l = &s.lights[0];
    assert_eq!(l.kind, LightType::Point);
    assert_eq!(l.colour, Colour::new(255, 255, 255));
    assert!(l.position.y > o.position.y + o.size, "above the sphere");
    // In front: between the sphere and the front wall.
    assert!(
        (l.position.z - o.position.z) * (front_z - o.position.z) > 0.0,
        "in front of the sphere"
    );
    assert!((l.position.x - o.position.x).abs() >= 1.0, "to one side");
    // docs/SCENE_FORMAT.md light defaults.
    assert_eq!(l.angle, 30.0);
    assert_eq!(l.falloff, Falloff::InverseSquare);
    let c = f(Vec3::splat(5.0));
    assert!(angle_deg(f(l.direction), sub(c, f(l.position))) < 1e-4);
    assert_eq!(l.intensity.x, l.intensity.y);
    assert_eq!(l.intensity.y, l.intensity.z);

    // "its lit side is bright (some pixel ≥ 200) and its far side dark":
    // Lambert (docs/MODELS.md#lighting-models) with inverse-square falloff (docs/MODELS.md#lights) on the white sphere, at
    // the points of the sphere the observer sees.
    let centre = f(o.position);
    let r = o.size as f64;
    let (mut brightest, mut darkest) = (0.0f64, f64::MAX);
    let n = 200;
    for i in 0..=n {
        let theta = std::f64::consts::PI * i as f64 / n as f64;
        for j in 0..2 * n {
            let phi = std::f64::consts::PI * j as f64 / n as f64;
            let normal = [
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            ];
            let p = [
                centre[0] + r * normal[0],
                centre[1] + r * normal[1],
                centre[2] + r * normal[2],
            ];
            if dot(normal, sub(f(eye), p)) <= 0.0 {
                continue; // facing away from the observer
            }
            let to_light = sub(f(l.position), p);
            let d2 = dot(to_light, to_light);
            let value = dot(normal, norm(to_light)).max(0.0) * l.intensity.x as f64 / d2;
            let byte = (value.min(1.0) * 255.0).round();
            brightest = brightest.max(byte);
            darkest = darkest.min(byte);
        }
    }
    assert!(brightest >= 200.0, "brightest visible point {brightest}");
    assert!(darkest <= 10.0, "darkest visible point {darkest}");

    // And the default scene is valid.
    assert_eq!(validate(&s), Ok(()));
}

#[test]
fn default_scene_matches_its_saved_text() {
    // The saved default scene, as docs/SCENE_FORMAT.md#the-default-scene describes it, written out here.
    let v: serde_json::Value = serde_json::from_str(&Scene::default().to_json_string()).unwrap();
    assert_eq!(v["Height"], 10);
    assert_eq!(v["Width"], 10);
    assert_eq!(v["Depth"], 10);
    assert_eq!(v["LightingModel"], "Lambert");
    assert_eq!(v["ShadingModel"], "Gouraud");
    assert_eq!(v["Room"], true);
    assert_eq!(v["Object"].as_array().unwrap().len(), 1);
    assert_eq!(v["Object"][0]["type"], "sphere");
    assert_eq!(v["Object"][0]["size"], 1.5);
    assert_eq!(
        v["Object"][0]["base_colour"],
        serde_json::json!([255, 255, 255])
    );
    assert_eq!(v["LightSource"].as_array().unwrap().len(), 1);
    assert_eq!(v["LightSource"][0]["type"], "point");
    assert_eq!(
        v["LightSource"][0]["light_colour"],
        serde_json::json!([255, 255, 255])
    );
    assert_eq!(v["Observer"]["fov"], 60);
}
