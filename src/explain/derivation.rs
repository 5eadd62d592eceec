//! The human-readable derivation printed by `lightlab explain`.

use std::fmt::Write;

use super::{num, rgb, Evaluation, Explanation, LightContribution, Term};
use crate::lighting::{Param, PreparedValue};

fn v3(v: [f32; 3]) -> String {
    format!("({}, {}, {})", num(v[0]), num(v[1]), num(v[2]))
}

fn term_line(out: &mut String, name: &str, t: &Term) {
    if !t.used {
        return;
    }
    let _ = write!(
        out,
        "      {name:<8} = {}\n                 = {}\n                 = {}",
        t.formula.as_deref().unwrap_or(""),
        t.substituted.as_deref().unwrap_or(""),
        v3(t.value)
    );
    if let Some(note) = &t.note {
        let _ = write!(out, "   ({note})");
    }
    out.push('\n');
}

fn light_block(out: &mut String, c: &LightContribution) {
    let mut head = format!("    light {} ({}", c.index, c.kind.name());
    if let Some(p) = c.position {
        let _ = write!(head, " at {}", v3(p));
    }
    if let Some(d) = c.direction {
        let _ = write!(head, ", direction {}", v3(d));
    }
    if let Some(f) = c.falloff {
        let _ = write!(head, ", {}", f.name());
    }
    let _ = writeln!(
        out,
        "{head}, I = {}, Cl = {})",
        rgb(c.intensity),
        rgb(c.colour)
    );
    let mut i_line = format!("      {}", c.i_formula);
    if let Some(d) = c.distance {
        let _ = write!(i_line, "; |p − p0| = {}", num(d));
    }
    if let Some(k) = c.cone {
        let _ = write!(i_line, "; cone factor {}", num(k));
    }
    let _ = writeln!(out, "{i_line}; i = {}", rgb(c.i));
    if let (Some(l), Some(nl)) = (c.l, c.n_dot_l) {
        let _ = writeln!(out, "      L = {}   N·L = {}", v3(l), num(nl));
    }
    match c.specular_vector {
        Some("R") => {
            if let (Some(r), Some(d)) = (c.r, c.r_dot_v) {
                let _ = writeln!(out, "      R = 2(N·L)N − L = {}   R·V = {}", v3(r), num(d));
            }
        }
        Some("H") => {
            if let (Some(h), Some(d)) = (c.h, c.n_dot_h) {
                let _ = writeln!(
                    out,
                    "      H = normalize(L + V) = {}   N·H = {}",
                    v3(h),
                    num(d)
                );
            }
        }
        _ => {}
    }
    for q in &c.quantities {
        let value = match q.value[..] {
            [x] => num(x),
            [r, g, b] => rgb([r, g, b]),
            _ => String::new(),
        };
        // A quantity named by its own formula (N·V) is said once.
        if q.name == q.formula {
            let _ = writeln!(out, "      {} = {value}", q.name);
        } else {
            let _ = writeln!(out, "      {} = {}   = {value}", q.name, q.formula);
        }
    }
    term_line(out, "ambient", &c.terms.ambient);
    term_line(out, "diffuse", &c.terms.diffuse);
    term_line(out, "specular", &c.terms.specular);
    if !(c.terms.ambient.used || c.terms.diffuse.used || c.terms.specular.used) {
        if let Some(note) = &c.terms.diffuse.note {
            let _ = writeln!(out, "      adds nothing: {note}");
        }
    }
    let _ = writeln!(out, "      light sum = {}", v3(c.sum));
}

fn evaluation_block(out: &mut String, e: &Explanation, ev: &Evaluation) {
    let at = match (ev.at, ev.vertex) {
        ("vertex", Some(k)) => format!(
            "vertex {} (weight {})",
            e.vertices.get(k).map_or(k as u32, |v| v.index),
            num(ev.weight)
        ),
        ("centroid", _) => "the polygon's centroid".to_string(),
        _ => "p".to_string(),
    };
    let _ = writeln!(out, "  lit at {at}:");
    let _ = writeln!(out, "    point {}", v3(ev.p));
    let _ = writeln!(out, "    N = {}", v3(ev.n));
    let _ = writeln!(out, "    V = normalize(eye − p) = {}", v3(ev.v));
    for c in &ev.lights {
        light_block(out, c);
    }
    let _ = writeln!(out, "    sum over lights = {}", v3(ev.sum));
    let _ = writeln!(out, "    clamped to [0, 1] = {}", v3(ev.clamped));
}

/// The explanation as a readable step-by-step derivation.
pub fn derivation(e: &Explanation) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "pixel ({}, {}) of a {}x{} image; lighting {}, shading {}",
        e.pixel[0],
        e.pixel[1],
        e.size[0],
        e.size[1],
        e.lighting.title(),
        e.shading.title()
    );
    let _ = writeln!(
        out,
        "camera ray from the eye {} along {}",
        v3(e.ray.origin),
        v3(e.ray.direction)
    );
    if !e.hit {
        let _ = writeln!(out, "the ray hits nothing: the pixel shows the background");
        let [r, g, b] = e.final_colour;
        let _ = writeln!(out, "final colour ({r}, {g}, {b})");
        return out;
    }
    if let (Some(s), Some(poly)) = (&e.surface, &e.polygon) {
        let part = if poly.kind == "quad" {
            format!("a quad, its triangle {} of 2", poly.part + 1)
        } else {
            "a triangle".to_string()
        };
        let _ = writeln!(
            out,
            "hit: {}, polygon {} ({part}; frame triangle {})",
            s.name, poly.index, poly.triangle
        );
        let _ = writeln!(
            out,
            "  face normal {}, centroid {}",
            v3(poly.face_normal),
            v3(poly.centroid)
        );
    }
    if let (Some(p), Some(d)) = (e.p, e.distance) {
        let _ = writeln!(out, "p = {}, {} from the eye", v3(p), num(d));
    }
    let _ = writeln!(out, "triangle vertices (barycentric weights at p):");
    for v in &e.vertices {
        let _ = writeln!(
            out,
            "  vertex {:<6} weight {:<8} position {}  normal {}",
            v.index,
            num(v.weight),
            v3(v.position),
            v3(v.normal)
        );
    }
    if let Some(n) = &e.normal {
        let _ = writeln!(out, "normal: {}", n.description);
        let _ = writeln!(out, "  vertex normals {}", n.rule);
        if let Some(nn) = n.n {
            let _ = writeln!(out, "  N = {}", v3(nn));
        }
    }
    if let Some(m) = &e.material {
        // The parameters of the classic models, by their symbols.
        let classic = [
            Param::BaseColour,
            Param::SpecColour,
            Param::Ka,
            Param::Kd,
            Param::Ks,
            Param::Alpha,
        ];
        let values: Vec<String> = classic
            .iter()
            .map(|&p| {
                let value = match m.0.value(p) {
                    PreparedValue::Colour(c) => rgb(c.to_array()),
                    PreparedValue::Number(x) => num(x),
                    PreparedValue::Integer(n) => n.to_string(),
                };
                format!("{} = {value}", p.spec().symbol)
            })
            .collect();
        let _ = writeln!(out, "material: {}", values.join(", "));
    }
    for ev in &e.evaluations {
        evaluation_block(&mut out, e, ev);
    }
    if let Some(c) = &e.combine {
        let _ = writeln!(out, "pixel colour: {}", c.formula);
        if e.evaluations.len() > 1 {
            let terms: Vec<String> = e
                .evaluations
                .iter()
                .map(|ev| format!("{}·{}", num(ev.weight), v3(ev.clamped)))
                .collect();
            let _ = writeln!(out, "  = {}", terms.join(" + "));
        }
        let _ = writeln!(out, "  = {}", v3(c.value));
    }
    let _ = writeln!(out, "{}", e.output);
    let _ = writeln!(
        out,
        "final colour ({}, {}, {})",
        e.final_colour[0], e.final_colour[1], e.final_colour[2]
    );
    out
}
