//! The scene format of docs/SCENE_FORMAT.md as accepted: names and aliases, the forms a
//! list key takes, and the default of every key left out (values from the
//! docs/SCENE_FORMAT.md).

use glam::Vec3;
use lightlab::io::{parse_scene, Missing};
use lightlab::scene::{Colour, Falloff, LightType, LightingModel, ShadingModel, Shape};
use lightlab::Scene;

const HEAD: &str = r#""Height": 10, "Width": 10, "Depth": 10, "LightingModel": "Phong", "ShadingModel": "Gouraud""#;

fn load(text: &str) -> Scene {
    parse_scene(text, Some("s.json"), Missing::Refuse)
        .unwrap_or_else(|e| panic!("refused:\n{text}\n{e}"))
}

fn top(members: &str) -> Scene {
    load(&format!("{{{HEAD}, {members}}}"))
}

fn parallel(a: Vec3, b: Vec3) -> bool {
    a.normalize().dot(b.normalize()) > 1.0 - 1e-6
}

#[test]
fn lighting_model_names_and_aliases() {
    use LightingModel::*;
    for (name, model) in [
        ("Lambert", Lambert),
        ("Diffuse", Lambert),
        ("Lambertian", Lambert),
        ("lambert", Lambert),
        ("DIFFUSE", Lambert),
        ("Half-Lambert", HalfLambert),
        ("Mod-Lambert", HalfLambert),
        ("Diffuse-Wrap", HalfLambert),
        ("half_lambert", HalfLambert),
        ("Half Lambert", HalfLambert),
        ("modlambert", HalfLambert),
        ("diffuse wrap", HalfLambert),
        ("Phong", Phong),
        ("PHONG", Phong),
        ("Blinn-Phong", BlinnPhong),
        ("blinn_phong", BlinnPhong),
        ("BlinnPhong", BlinnPhong),
        ("blinn phong", BlinnPhong),
    ] {
        let text = format!("{{{}}}", HEAD.replace("\"Phong\"", &format!("\"{name}\"")));
        assert_eq!(load(&text).lighting, model, "{name}");
    }
}

#[test]
fn shading_model_names() {
    use ShadingModel::*;
    for (name, model) in [
        ("Flat", Flat),
        ("flat", Flat),
        ("Gouraud", Gouraud),
        ("GOURAUD", Gouraud),
        ("Phong", Phong),
        ("pHoNg", Phong),
        ("-phong_", Phong),
    ] {
        let text = format!(
            "{{{}}}",
            HEAD.replace("\"Gouraud\"", &format!("\"{name}\""))
        );
        assert_eq!(load(&text).shading, model, "{name}");
    }
}

#[test]
fn shape_light_type_and_falloff_names() {
    for (name, shape) in [
        ("sphere", Shape::Sphere),
        ("Sphere", Shape::Sphere),
        ("CUBE", Shape::Cube),
        ("torus", Shape::Torus),
        ("Tea-Pot", Shape::Teapot),
        ("tea pot", Shape::Teapot),
        ("TEA_POT", Shape::Teapot),
    ] {
        let s = top(&format!("\"Object\": {{\"type\": \"{name}\"}}"));
        assert_eq!(s.objects[0].shape, shape, "{name}");
    }
    for (name, kind) in [
        ("point", LightType::Point),
        ("Point", LightType::Point),
        ("spotlight", LightType::Spotlight),
        ("spot", LightType::Spotlight),
        ("Spot Light", LightType::Spotlight),
        ("SPOT", LightType::Spotlight),
        ("directional", LightType::Directional),
        ("Directional", LightType::Directional),
        ("ambient", LightType::Ambient),
        ("AMBIENT", LightType::Ambient),
    ] {
        let s = top(&format!("\"LightSource\": {{\"type\": \"{name}\"}}"));
        assert_eq!(s.lights[0].kind, kind, "{name}");
    }
    for (name, falloff) in [
        ("inverse-square", Falloff::InverseSquare),
        ("Inverse Square", Falloff::InverseSquare),
        ("inverse-linear", Falloff::InverseLinear),
        ("INVERSE_LINEAR", Falloff::InverseLinear),
        ("none", Falloff::None),
        ("None", Falloff::None),
    ] {
        let s = top(&format!(
            "\"LightSource\": {{\"type\": \"point\", \"falloff\": \"{name}\"}}"
        ));
        assert_eq!(s.lights[0].falloff, falloff, "{name}");
    }
}

#[test]
fn list_keys_take_one_entry_or_an_array() {
    let one = top(r#""Object": {"type": "cube"}, "LightSource": {"type": "ambient"}"#);
    let arr = top(r#""Object": [{"type": "cube"}], "LightSource": [{"type": "ambient"}]"#);
    assert_eq!(one, arr);
    assert_eq!(one.objects.len(), 1);
    assert_eq!(one.lights.len(), 1);

    let obs = r#"{"position": [1, 2, 3], "direction": [1, 0, 0], "fov": 45}"#;
    let a = top(&format!("\"Observer\": {obs}"));
    let b = top(&format!("\"Observer\": [{obs}]"));
    assert_eq!(a, b);
    assert_eq!(a.observer.position, Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(a.observer.direction, Vec3::X);
    assert_eq!(a.observer.fov, 45.0);
}

#[test]
fn every_key_is_read() {
    let s = load(
        r#"{
        "Height": 20, "Width": 30, "Depth": 40,
        "LightingModel": "Half-Lambert", "ShadingModel": "Flat", "Room": false,
        "Object": {"type": "torus", "position": [1, 2, 3], "size": 2.5,
                   "base_colour": [1, 2, 3], "spec_colour": [4, 5, 6],
                   "ka": 0.25, "kd": 0.75, "ks": 0.125, "alpha": 7, "detail": 12},
        "LightSource": {"type": "spotlight", "position": [4, 5, 6], "direction": [0, -1, 0],
                        "light_colour": [7, 8, 9], "intensity": [1, 2, 3], "angle": 45,
                        "falloff": "none"},
        "Observer": {"position": [7, 8, 9], "direction": [0, 0, -2], "fov": 90}
    }"#,
    );
    assert_eq!((s.height, s.width, s.depth), (20.0, 30.0, 40.0));
    assert_eq!(s.lighting, LightingModel::HalfLambert);
    assert_eq!(s.shading, ShadingModel::Flat);
    assert!(!s.room);
    let o = &s.objects[0];
    assert_eq!(o.shape, Shape::Torus);
    assert_eq!(o.position, Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(o.size, 2.5);
    let m = &o.material;
    assert_eq!(m.base_colour, Colour::new(1, 2, 3));
    assert_eq!(m.spec_colour, Colour::new(4, 5, 6));
    assert_eq!((m.ka, m.kd, m.ks, m.alpha), (0.25, Some(0.75), 0.125, 7));
    assert_eq!(o.detail, Some(12));
    let l = &s.lights[0];
    assert_eq!(l.kind, LightType::Spotlight);
    assert_eq!(l.position, Vec3::new(4.0, 5.0, 6.0));
    assert_eq!(l.direction, Vec3::NEG_Y);
    assert_eq!(l.colour, Colour::new(7, 8, 9));
    assert_eq!(l.intensity, Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(l.angle, 45.0);
    assert_eq!(l.falloff, Falloff::None);
    assert_eq!(s.observer.position, Vec3::new(7.0, 8.0, 9.0));
    assert_eq!(s.observer.direction, Vec3::new(0.0, 0.0, -2.0));
    assert_eq!(s.observer.fov, 90.0);
}

#[test]
fn top_level_defaults() {
    // Only the asked keys given: everything else takes its docs/SCENE_FORMAT.md default.
    let s = load(&format!("{{{HEAD}}}"));
    assert!(s.room, "Room defaults to true");
    assert_eq!(s.objects.len(), 1, "one default sphere");
    assert_eq!(s.objects[0].shape, Shape::Sphere);
    assert_eq!(s.lights.len(), 1, "one default point light");
    assert_eq!(s.lights[0].kind, LightType::Point);
    assert_eq!(s.observer.fov, 60.0);

    // The asked keys' defaults (with --defaults): 10 each, Lambert, Gouraud.
    let s = parse_scene("{}", None, Missing::UseDefaults).unwrap();
    assert_eq!((s.height, s.width, s.depth), (10.0, 10.0, 10.0));
    assert_eq!(s.lighting, LightingModel::Lambert);
    assert_eq!(s.shading, ShadingModel::Gouraud);
    // The library default for text is the same.
    assert_eq!(Scene::from_json_str("{}").unwrap(), s);
}

#[test]
fn object_defaults() {
    let room = r#""Height": 10, "Width": 20, "Depth": 30, "LightingModel": "Phong", "ShadingModel": "Flat""#;
    let s = load(&format!("{{{room}, \"Object\": {{\"type\": \"teapot\"}}}}"));
    let o = &s.objects[0];
    // "room centre"
    assert_eq!(o.position, Vec3::new(10.0, 5.0, 15.0));
    assert_eq!(o.size, 1.0);
    assert_eq!(o.material.base_colour, Colour::new(255, 255, 255));
    assert_eq!(o.material.spec_colour, Colour::new(255, 255, 255));
    assert_eq!(o.material.ka, 0.1);
    // kd is left to the lighting model: 1, or 0.5 under Half-Lambert.
    assert_eq!(o.material.kd, None);
    assert_eq!(o.material.ks, 0.5);
    assert_eq!(o.material.alpha, 10);
    // "shape's own" detail.
    assert_eq!(o.detail, None);
    assert_eq!(o.effective_detail(), Shape::Teapot.default_detail());
}

#[test]
fn light_defaults() {
    let room = r#""Height": 10, "Width": 20, "Depth": 30, "LightingModel": "Phong", "ShadingModel": "Flat""#;
    let centre = Vec3::new(10.0, 5.0, 15.0);
    let light = |kind: &str| {
        let s = load(&format!(
            "{{{room}, \"LightSource\": {{\"type\": \"{kind}\"}}}}"
        ));
        (s.lights[0], s.observer)
    };
    for kind in ["point", "spotlight", "directional", "ambient"] {
        let (l, observer) = light(kind);
        assert_eq!(l.colour, Colour::new(255, 255, 255), "{kind}");
        assert_eq!(l.angle, 30.0, "{kind}");
        assert_eq!(l.falloff, Falloff::InverseSquare, "{kind}");
        // "near the top front right of the room": the front is the wall the
        // default observer stands by; right is to its right as it looks in.
        let p = l.position;
        assert!(p.y > 5.0, "{kind}: top, {p}");
        let front_z = if observer.position.z > 15.0 {
            30.0
        } else {
            0.0
        };
        assert!((p.z - 15.0) * (front_z - 15.0) > 0.0, "{kind}: front, {p}");
        let forward = observer.direction.normalize();
        let right = forward.cross(Vec3::Y);
        assert!((p - centre).dot(right) > 0.0, "{kind}: right, {p}");
        assert!(p.cmpge(Vec3::ZERO).all() && p.cmple(Vec3::new(20.0, 10.0, 30.0)).all());
        // "towards the room centre"
        assert!(parallel(l.direction, centre - p), "{kind}: {}", l.direction);
    }
    // "directional/ambient: 1"; point/spot: enough to light the scene (the
    // same for both, and more than a unit light at the distances involved).
    assert_eq!(light("directional").0.intensity, Vec3::ONE);
    assert_eq!(light("ambient").0.intensity, Vec3::ONE);
    let (point, spot) = (light("point").0.intensity, light("spotlight").0.intensity);
    assert_eq!(point, spot);
    assert!(point.x > 1.0 && point.x == point.y && point.y == point.z);

    // The direction's default follows a given position.
    let s = load(&format!(
        "{{{room}, \"LightSource\": {{\"type\": \"spot\", \"position\": [2, 8, 2]}}}}"
    ));
    assert!(parallel(
        s.lights[0].direction,
        centre - Vec3::new(2.0, 8.0, 2.0)
    ));
    // A number intensity applies to every channel.
    let s = load(&format!(
        "{{{room}, \"LightSource\": {{\"type\": \"point\", \"intensity\": 7}}}}"
    ));
    assert_eq!(s.lights[0].intensity, Vec3::splat(7.0));
}

#[test]
fn observer_defaults() {
    let room = r#""Height": 10, "Width": 20, "Depth": 30, "LightingModel": "Phong", "ShadingModel": "Flat""#;
    let s = load(&format!("{{{room}}}"));
    let o = s.observer;
    assert_eq!(o.fov, 60.0);
    assert!(
        o.position.cmpge(Vec3::ZERO).all() && o.position.cmple(Vec3::new(20.0, 10.0, 30.0)).all()
    );
    assert!(o.direction.length() > 0.0);
    // It sees the default object: the room centre is in front of it.
    assert!(o.direction.dot(Vec3::new(10.0, 5.0, 15.0) - o.position) > 0.0);
    // A position alone keeps the observer looking into the room, at the same
    // point as the default observer.
    let target = o.position + o.direction;
    let s = load(&format!(
        "{{{room}, \"Observer\": {{\"position\": [2, 2, 2]}}}}"
    ));
    assert_eq!(s.observer.fov, 60.0);
    assert!(parallel(
        s.observer.direction,
        target - Vec3::new(2.0, 2.0, 2.0)
    ));
    // A fov alone keeps the default position and direction.
    let s = load(&format!("{{{room}, \"Observer\": {{\"fov\": 30}}}}"));
    assert_eq!(
        (s.observer.position, s.observer.direction),
        (o.position, o.direction)
    );
    assert_eq!(s.observer.fov, 30.0);
}

#[test]
fn numbers_in_any_json_form() {
    let s = top(
        r#""Object": {"type": "cube", "position": [1E0, 2.50, 3e-0], "size": 25e-2, "alpha": 1.0e2, "detail": 4.0}"#,
    );
    let o = &s.objects[0];
    assert_eq!(o.position, Vec3::new(1.0, 2.5, 3.0));
    assert_eq!(o.size, 0.25);
    assert_eq!(o.material.alpha, 100);
    assert_eq!(o.detail, Some(4));
}

#[test]
fn byte_order_mark_and_unquoted_keys() {
    let s = load(&format!("\u{feff}{{{HEAD}}}"));
    assert_eq!(s.height, 10.0);
    let s = load(
        "{Height: 1, Width: 2, Depth: 3, LightingModel: 'phong', ShadingModel: 'flat', Object: {type: 'cube', position: [1, 1, 1], size: 0.2}}",
    );
    assert_eq!((s.height, s.width, s.depth), (1.0, 2.0, 3.0));
}

// JSON becomes a scene only through the validating reader: the scene types
// serialise but have no second, unvalidated way in through serde.
static_assertions::assert_not_impl_any!(Scene: serde::de::DeserializeOwned);
static_assertions::assert_not_impl_any!(lightlab::scene::Object: serde::de::DeserializeOwned);
static_assertions::assert_not_impl_any!(lightlab::scene::LightSource: serde::de::DeserializeOwned);
static_assertions::assert_not_impl_any!(lightlab::scene::Observer: serde::de::DeserializeOwned);
static_assertions::assert_not_impl_any!(lightlab::scene::Material: serde::de::DeserializeOwned);

#[test]
fn from_json_str_is_the_way_in_and_it_validates() {
    // What serde would have taken (the scene types' own field names) is not
    // a scene file, and a value the rules refuse is refused.
    let e = Scene::from_json_str(r#"{"objects": [], "lights": [], "observer": {}}"#).unwrap_err();
    assert!(e.has(lightlab::ErrorCode::UnknownField), "{e}");
    let e = Scene::from_json_str(r#"{"Width": 1000}"#).unwrap_err();
    assert!(e.has(lightlab::ErrorCode::WidthTooLarge), "{e}");
}
