//! Writes a benchmark case's frame (the triangles lightlab draws, their
//! vertex normals and materials, the lights and the camera) as JSON, so that
//! `tools/llvmpipe/compare.py` can draw the same frame with OpenGL.
//!
//! ```sh
//! cargo run --release --example export_frame -- "default phong blinn-phong 1280x720" frame.json
//! ```
//!
//! The case is one of `lightlab bench`'s (its "scene shading lighting
//! WIDTHxHEIGHT" label) whose lighting is Blinn-Phong, the model the OpenGL
//! side draws.

use std::process::ExitCode;

use serde_json::{json, Value};

use lightlab::bench::target_cases;
use lightlab::lighting::{Falloff, LightType};
use lightlab::lighting::{Param, PreparedLight, PreparedMaterial};
use lightlab::render::camera::{Camera, NEAR};
use lightlab::render::prepare::Geometry;
use lightlab::scene::LightingModel;

fn v3(v: glam::Vec3) -> Value {
    json!([v.x, v.y, v.z])
}

fn material(m: &PreparedMaterial) -> Value {
    json!({
        "base": v3(m.colour(Param::BaseColour)), "spec": v3(m.colour(Param::SpecColour)),
        "ka": m.number(Param::Ka), "kd": m.number(Param::Kd), "ks": m.number(Param::Ks), "alpha": m.integer(Param::Alpha),
    })
}

fn light(l: &PreparedLight) -> Value {
    let kind = match l.kind {
        LightType::Point => 0,
        LightType::Spotlight => 1,
        LightType::Directional => 2,
        LightType::Ambient => 3,
    };
    let falloff = match l.falloff {
        Falloff::InverseSquare => 2,
        Falloff::InverseLinear => 1,
        Falloff::None => 0,
    };
    json!({
        "kind": kind, "position": v3(l.position), "direction": v3(l.direction),
        "radiance": v3(l.radiance), "falloff": falloff,
        "cos_outer": l.cos_outer, "cone_scale": l.cone_scale,
    })
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [label, out] = &args[..] else {
        eprintln!("usage: export_frame \"default phong blinn-phong 1280x720\" frame.json");
        return ExitCode::from(2);
    };
    let Some(case) = target_cases().into_iter().find(|c| c.label() == *label) else {
        let labels: Vec<String> = target_cases().iter().map(|c| c.label()).collect();
        eprintln!("no case {label:?}; the cases are {labels:?}");
        return ExitCode::from(2);
    };
    let model = case.options.lighting.unwrap_or(case.scene.lighting);
    if model != LightingModel::BlinnPhong {
        eprintln!(
            "{label:?} is lit by {}; the OpenGL side draws Blinn-Phong",
            model.name()
        );
        return ExitCode::from(2);
    }
    let geometry = match Geometry::build(&case.scene) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    let (w, h) = (case.options.width, case.options.height);
    let camera = Camera::new(&case.scene.observer, w, h);
    // Each vertex belongs to one surface: its material index.
    let mut surface_of_vertex = vec![0u32; geometry.positions.len()];
    for (i, s) in geometry.surfaces.iter().enumerate() {
        let start = s.first_vertex as usize;
        surface_of_vertex[start..start + s.mesh.positions.len()].fill(i as u32);
    }
    let flat = |vs: &[glam::Vec3]| -> Vec<f32> { vs.iter().flat_map(|v| v.to_array()).collect() };
    let frame = json!({
        "case": label,
        "width": w, "height": h,
        "camera": {
            "eye": v3(camera.eye), "right": v3(camera.right), "up": v3(camera.up),
            "forward": v3(camera.forward), "tan_half_fov": camera.tan_half_fov,
            "aspect": camera.aspect, "near": NEAR,
        },
        "lights": case.scene.lights.iter().map(|l| light(&PreparedLight::new(l))).collect::<Vec<_>>(),
        "materials": geometry.surfaces.iter().map(|s| material(&PreparedMaterial::new(&s.material, model))).collect::<Vec<_>>(),
        "positions": flat(&geometry.positions),
        "normals": flat(&geometry.normals),
        "surface": surface_of_vertex,
        "triangles": geometry.triangles.iter().flat_map(|t| t.v).collect::<Vec<u32>>(),
    });
    if let Err(e) = std::fs::write(out, frame.to_string()) {
        eprintln!("cannot write {out}: {e}");
        return ExitCode::FAILURE;
    }
    println!(
        "wrote {out}: {} triangles, {} vertices, {w}x{h}",
        geometry.triangles.len(),
        geometry.positions.len()
    );
    ExitCode::SUCCESS
}
