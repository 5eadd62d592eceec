//! [`Scene`] to scene-file text: the scene format's key spelling, every field explicit,
//! indented, numbers in the shortest form that reads back identically.

use std::fmt::Write;

use glam::Vec3;

use crate::lighting::params::{Param, ParamValue};
use crate::scene::{Colour, LightSource, Object, Observer, Scene};

/// A number in the shortest decimal form that parses back to the same f32
/// (`10` rather than `10.0`). Non-finite values, which no valid scene holds,
/// are written as `null`.
fn num(x: f32) -> String {
    if !x.is_finite() {
        return "null".into();
    }
    let s = serde_json::to_string(&x).unwrap_or_else(|_| "null".into());
    match s.strip_suffix(".0") {
        Some(int) => int.to_string(),
        None => s,
    }
}

fn vec3(v: Vec3) -> String {
    format!("[{}, {}, {}]", num(v.x), num(v.y), num(v.z))
}

fn colour(c: Colour) -> String {
    format!("[{}, {}, {}]", c.r, c.g, c.b)
}

fn string(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_default()
}

/// Writes `"key": value` lines at `indent`, comma-separated.
fn members(out: &mut String, indent: &str, items: &[(&str, String)]) {
    for (i, (k, v)) in items.iter().enumerate() {
        let comma = if i + 1 < items.len() { "," } else { "" };
        let _ = writeln!(out, "{indent}\"{k}\": {v}{comma}");
    }
}

fn block(indent: &str, items: &[(&str, String)]) -> String {
    let mut out = String::from("{\n");
    members(&mut out, &format!("{indent}  "), items);
    out.push_str(indent);
    out.push('}');
    out
}

fn list<T>(things: &[T], f: impl Fn(&T) -> String) -> String {
    let inner: Vec<String> = things.iter().map(|t| format!("    {}", f(t))).collect();
    format!("[\n{}\n  ]", inner.join(",\n"))
}

fn object(o: &Object) -> String {
    let m = &o.material;
    let mut items = vec![
        ("type", string(o.shape.name())),
        ("position", vec3(o.position)),
        ("size", num(o.size)),
    ];
    // Every material parameter; a kd left to the lighting model stays out.
    for p in Param::ALL {
        let text = match m.get(p) {
            Some(ParamValue::Number(x)) => num(x),
            Some(ParamValue::Integer(n)) => n.to_string(),
            Some(ParamValue::Colour(c)) => colour(Colour::from(c)),
            None => continue,
        };
        items.push((p.key(), text));
    }
    if let Some(d) = o.detail {
        items.push(("detail", d.to_string()));
    }
    if o.normals != crate::geometry::NormalRule::default() {
        items.push(("normals", string(o.normals.name())));
    }
    block("    ", &items)
}

fn light(l: &LightSource) -> String {
    let i = l.intensity;
    let intensity = if i.x == i.y && i.y == i.z {
        num(i.x)
    } else {
        vec3(i)
    };
    block(
        "    ",
        &[
            ("type", string(l.kind.name())),
            ("position", vec3(l.position)),
            ("direction", vec3(l.direction)),
            ("light_colour", colour(l.colour)),
            ("intensity", intensity),
            ("angle", num(l.angle)),
            ("falloff", string(l.falloff.name())),
        ],
    )
}

fn observer(o: &Observer) -> String {
    block(
        "  ",
        &[
            ("position", vec3(o.position)),
            ("direction", vec3(o.direction)),
            ("fov", num(o.fov)),
        ],
    )
}

/// The scene as indented scene-file text.
pub(crate) fn to_json(scene: &Scene) -> String {
    let mut out = String::from("{\n");
    members(
        &mut out,
        "  ",
        &[
            ("Height", num(scene.height)),
            ("Width", num(scene.width)),
            ("Depth", num(scene.depth)),
            ("LightingModel", string(scene.lighting.title())),
            ("ShadingModel", string(scene.shading.title())),
            ("Room", scene.room.to_string()),
            ("Object", list(&scene.objects, object)),
            ("LightSource", list(&scene.lights, light)),
            ("Observer", observer(&scene.observer)),
        ],
    );
    out.push_str("}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn numbers() {
        assert_eq!(num(10.0), "10");
        assert_eq!(num(1.5), "1.5");
        assert_eq!(num(0.1), "0.1");
        assert_eq!(num(-0.0), "-0");
        assert_eq!(num(f32::NAN), "null");
        for x in [
            0.1f32,
            1.0 / 3.0,
            7.000_001,
            1e-7,
            3.4e38,
            f32::MIN_POSITIVE,
        ] {
            assert_eq!(num(x).parse::<f32>().unwrap(), x);
        }
    }
}
