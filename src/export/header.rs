//! The comment at the top of every exported shader: what it draws, its
//! conventions, every attribute and uniform, and this scene's values.

use super::dialect::Language;
use super::mesh::{surface_name, Layout};
use super::uniforms::{self, array_len, Value};
use super::Export;
use crate::render::camera::NEAR;

/// The header comment of `e`'s shaders in `language`.
pub fn header(e: &Export, language: Language) -> String {
    let spec = &e.spec;
    let d = spec.lighting.descriptor();
    let n = spec.lights;
    let mut h = Comment::default();
    h.line(&format!(
        "lightlab export: {} lighting (docs/MODELS.md#{}), {} shading, {n} light{}.",
        d.title,
        d.name,
        spec.shading.title(),
        if n == 1 { "" } else { "s" }
    ));
    h.line(&format!(
        "Scene: {}, drawn at {}x{} pixels.",
        e.source, e.camera.width, e.camera.height
    ));
    h.line("");
    h.line("Conventions (docs/MODELS.md#conventions): world space, right-handed, +y up;");
    h.line("colours linear 0..1; each light's terms summed, each channel clamped to [0, 1].");
    h.line("Front faces are counter-clockwise seen from outside: cull back faces. Depth");
    h.line("test: the nearer surface wins, the first drawn on a tie (LESS). No antialiasing.");
    h.line(match spec.shading {
        crate::scene::ShadingModel::Flat => {
            "Flat shading: each polygon lit once at its centroid with its surface normal."
        }
        crate::scene::ShadingModel::Gouraud => {
            "Gouraud shading: lit at the vertices, the clamped colours interpolated."
        }
        crate::scene::ShadingModel::Phong => {
            "Phong shading: position and normal interpolated, the model evaluated per pixel."
        }
    });
    h.line("");
    h.line("Vertex attributes (each a vec3, world space):");
    for a in Layout::of(spec.shading).attributes() {
        h.line(&format!(
            "  location {}  {:<14} {}",
            a.location, a.name, a.doc
        ));
    }
    h.line("");
    let binding = |b: u32| match language {
        Language::Glsl => String::from("std140"),
        Language::Wgsl => format!("@group(0) @binding({b})"),
    };
    let light_base = uniforms::lights_offset();
    h.line(&format!(
        "Uniform block Frame ({}; {} bytes = {light_base} + {} · {}):",
        binding(0),
        light_base + uniforms::LIGHT_STRIDE * array_len(n),
        uniforms::LIGHT_STRIDE,
        array_len(n)
    ));
    h.line("  offset type  name             meaning");
    h.raw(&uniforms::table(uniforms::FRAME, 0, "   "));
    h.line(&format!(
        "  {light_base:>4}  Light lights[{}], lights[k] at {light_base} + {} · k (LIGHT_COUNT = {n} used); lights[0]:",
        array_len(n),
        uniforms::LIGHT_STRIDE
    ));
    h.raw(&uniforms::table(uniforms::LIGHT, light_base, "   "));
    let (_, material_end) = uniforms::offsets(uniforms::MATERIAL);
    h.line(&format!(
        "Uniform block Material ({}; {} bytes), set for each object drawn:",
        binding(1),
        material_end.div_ceil(16) * 16
    ));
    h.line("  offset type  name             meaning");
    h.raw(&uniforms::table(uniforms::MATERIAL, 0, "   "));
    h.line("");
    h.line(&format!(
        "This scene's values (view_projection for {} depth, near plane {NEAR}):",
        match language {
            Language::Glsl => "OpenGL's −1..1",
            Language::Wgsl => "WebGPU's 0..1",
        }
    ));
    let range = uniforms::DepthRange::of(language);
    let values = uniforms::frame_values(&e.camera, range, e.gamma);
    for (f, v) in uniforms::FRAME.iter().zip(&values) {
        h.line(&format!("  frame.{} = {}", f.name, v.text()));
    }
    for (k, l) in e.lights.iter().enumerate() {
        let vals = uniforms::light_values(l);
        h.line(&format!(
            "  frame.lights[{k}]: {}",
            listing(uniforms::LIGHT, &vals)
        ));
    }
    let mut last: Option<String> = None;
    for (s, m) in e.geometry.surfaces.iter().zip(&e.materials) {
        let text = listing(uniforms::MATERIAL, &uniforms::material_values(m));
        let name = surface_name(e.scene(), s.kind);
        if last.as_deref() == Some(text.as_str()) {
            h.line(&format!("  {name}: the same"));
        } else {
            h.line(&format!("  {name}: {text}"));
        }
        last = Some(text);
    }
    h.0
}

/// `name value, name value, …`.
fn listing(fields: &[uniforms::Field], values: &[Value]) -> String {
    fields
        .iter()
        .zip(values)
        .map(|(f, v)| format!("{} {}", f.name, v.text()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Comment lines being written.
#[derive(Default)]
struct Comment(String);

impl Comment {
    /// `// s`, or `//` for an empty line.
    fn line(&mut self, s: &str) {
        if s.is_empty() {
            self.0.push_str("//\n");
        } else {
            self.0.push_str("// ");
            self.0.push_str(s);
            self.0.push('\n');
        }
    }

    /// Lines already commented.
    fn raw(&mut self, s: &str) {
        self.0.push_str(s);
    }
}
