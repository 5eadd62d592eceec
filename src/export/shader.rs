//! The exported shaders: GLSL (a vertex and a fragment shader) and WGSL
//! (one module), for one lighting model, one shading model and a number of
//! lights, from the models' own code ([`crate::lighting::shader`]).
//!
//! Where the lighting happens is the shading model's
//! (`docs/MODELS.md#normals-and-shading`): Flat lights each polygon once at
//! its centroid with its surface normal and Gouraud each vertex, both in
//! the vertex stage; Phong lights every pixel in the fragment stage.

use super::dialect::{translate, Language};
use super::mesh::Layout;
use super::uniforms::{self, array_len};
use crate::lighting::shader::{LIGHTS, LOCAL, SHARED};
use crate::lighting::LightingModel;
use crate::scene::ShadingModel;

/// What a shader is made for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShaderSpec {
    /// The lighting model.
    pub lighting: LightingModel,
    /// The shading model.
    pub shading: ShadingModel,
    /// How many lights the frame block holds.
    pub lights: usize,
}

/// Which GLSL.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GlslVersion {
    /// `#version 330 core`, desktop OpenGL 3.3.
    Core330,
    /// `#version 300 es`, WebGL2 and OpenGL ES 3.0.
    Es300,
}

impl GlslVersion {
    fn preamble(self) -> &'static str {
        match self {
            GlslVersion::Core330 => "#version 330 core\n",
            GlslVersion::Es300 => "#version 300 es\nprecision highp float;\nprecision highp int;\n",
        }
    }
}

/// A GLSL vertex and fragment shader pair; `header` (comment lines) goes
/// after the version line of each.
pub fn glsl(spec: &ShaderSpec, version: GlslVersion, header: &str) -> (String, String) {
    let lang = Language::Glsl;
    let lit_in_vertex = spec.shading != ShadingModel::Phong;
    let mut vert = String::from(version.preamble());
    vert.push_str(header);
    vert.push_str(&declarations(spec, lang, lit_in_vertex));
    let mut frag = String::from(version.preamble());
    frag.push_str(header);
    frag.push_str(&declarations(spec, lang, !lit_in_vertex));
    frag.push_str(&translate(OUTPUT, lang));
    let layout = Layout::of(spec.shading);
    vert.push('\n');
    for a in layout.attributes() {
        vert.push_str(&format!(
            "layout(location = {}) in vec3 {};\n",
            a.location, a.name
        ));
    }
    match spec.shading {
        ShadingModel::Flat => {
            vert.push_str(
                "flat out vec3 v_colour;\n\nvoid main() {\n\
                 \x20   gl_Position = frame.view_projection * vec4(a_position, 1.0);\n\
                 \x20   // Flat shading: the polygon's colour, lit once at its centroid with its surface normal.\n\
                 \x20   v_colour = shade(a_centroid, a_face_normal);\n}\n",
            );
            frag.push_str(
                "\nflat in vec3 v_colour;\nlayout(location = 0) out vec4 out_colour;\n\nvoid main() {\n\
                 \x20   out_colour = vec4(encode_output(v_colour), 1.0);\n}\n",
            );
        }
        ShadingModel::Gouraud => {
            vert.push_str(
                "out vec3 v_colour;\n\nvoid main() {\n\
                 \x20   gl_Position = frame.view_projection * vec4(a_position, 1.0);\n\
                 \x20   // Gouraud shading: lit at the vertex; the clamped colours are interpolated.\n\
                 \x20   v_colour = shade(a_position, normalize_or_zero(a_normal));\n}\n",
            );
            frag.push_str(
                "\nin vec3 v_colour;\nlayout(location = 0) out vec4 out_colour;\n\nvoid main() {\n\
                 \x20   out_colour = vec4(encode_output(v_colour), 1.0);\n}\n",
            );
        }
        ShadingModel::Phong => {
            vert.push_str(
                "out vec3 v_position;\nout vec3 v_normal;\n\nvoid main() {\n\
                 \x20   gl_Position = frame.view_projection * vec4(a_position, 1.0);\n\
                 \x20   v_position = a_position;\n\
                 \x20   v_normal = a_normal;\n}\n",
            );
            frag.push_str(
                "\nin vec3 v_position;\nin vec3 v_normal;\nlayout(location = 0) out vec4 out_colour;\n\n\
                 void main() {\n\
                 \x20   // Phong shading: position and normal interpolated, the normal renormalised,\n\
                 \x20   // the lighting model evaluated at the pixel.\n\
                 \x20   vec3 colour = shade(v_position, normalize_or_zero(v_normal));\n\
                 \x20   out_colour = vec4(encode_output(colour), 1.0);\n}\n",
            );
        }
    }
    (vert, frag)
}

/// One WGSL module with the entry points `vertex_main` and
/// `fragment_main`; `header` (comment lines) first.
pub fn wgsl(spec: &ShaderSpec, header: &str) -> String {
    let lang = Language::Wgsl;
    let mut out = String::from(header);
    out.push_str(&declarations(spec, lang, true));
    out.push_str(&translate(OUTPUT, lang));
    let layout = Layout::of(spec.shading);
    out.push_str("\nstruct VertexInput {\n");
    for a in layout.attributes() {
        let name = a.name.trim_start_matches("a_");
        out.push_str(&format!("    @location({}) {name}: vec3f,\n", a.location));
    }
    out.push_str("}\n\nstruct Varyings {\n    @builtin(position) clip: vec4f,\n");
    match spec.shading {
        ShadingModel::Flat => out.push_str("    @location(0) @interpolate(flat) colour: vec3f,\n"),
        ShadingModel::Gouraud => out.push_str("    @location(0) colour: vec3f,\n"),
        ShadingModel::Phong => {
            out.push_str("    @location(0) position: vec3f,\n    @location(1) normal: vec3f,\n")
        }
    }
    out.push_str(
        "}\n\n@vertex\nfn vertex_main(input: VertexInput) -> Varyings {\n\
         \x20   var result: Varyings;\n\
         \x20   result.clip = frame.view_projection * vec4f(input.position, 1.0);\n",
    );
    match spec.shading {
        ShadingModel::Flat => out.push_str(
            "    // Flat shading: the polygon's colour, lit once at its centroid with its surface normal.\n\
             \x20   result.colour = shade(input.centroid, input.face_normal);\n",
        ),
        ShadingModel::Gouraud => out.push_str(
            "    // Gouraud shading: lit at the vertex; the clamped colours are interpolated.\n\
             \x20   result.colour = shade(input.position, normalize_or_zero(input.normal));\n",
        ),
        ShadingModel::Phong => out.push_str(
            "    result.position = input.position;\n    result.normal = input.normal;\n",
        ),
    }
    out.push_str(
        "    return result;\n}\n\n@fragment\nfn fragment_main(v: Varyings) -> @location(0) vec4f {\n",
    );
    match spec.shading {
        ShadingModel::Flat | ShadingModel::Gouraud => {
            out.push_str("    return vec4f(encode_output(v.colour), 1.0);\n}\n")
        }
        ShadingModel::Phong => out.push_str(
            "    // Phong shading: position and normal interpolated, the normal renormalised,\n\
             \x20   // the lighting model evaluated at the pixel.\n\
             \x20   let colour = shade(v.position, normalize_or_zero(v.normal));\n\
             \x20   return vec4f(encode_output(colour), 1.0);\n}\n",
        ),
    }
    out
}

/// The output encoding, in the GLSL subset.
const OUTPUT: &str = "
// The sRGB transfer curve (IEC 61966-2-1), linear 0..1 to encoded 0..1.
float srgb_encode(float c) {
    if (c <= 0.0031308) { return 12.92 * c; }
    return 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

// The colour as written out: linear, or sRGB-encoded when frame.srgb is 1
// (docs/MODELS.md#conventions).
vec3 encode_output(vec3 c) {
    if (frame.srgb == 0) { return c; }
    return vec3(srgb_encode(c.x), srgb_encode(c.y), srgb_encode(c.z));
}
";

/// The structs, uniforms and, where `lights` is set, the lighting code.
fn declarations(spec: &ShaderSpec, lang: Language, lights: bool) -> String {
    let mut out = String::new();
    out.push_str("\n// One light (docs/MODELS.md#lights).\n");
    out.push_str(&struct_decl("Light", uniforms::LIGHT, lang));
    out.push_str(&translate(
        &format!(
            "\n// The number of lights in the frame block.\nconst int LIGHT_COUNT = {};\n",
            spec.lights
        ),
        lang,
    ));
    out.push_str(&frame_block(spec.lights, lang));
    if !lights {
        return out;
    }
    out.push_str(&material_block(lang));
    out.push('\n');
    out.push_str(&translate(LOCAL, lang));
    out.push('\n');
    out.push_str(&translate(SHARED, lang));
    out.push('\n');
    out.push_str(&translate(LIGHTS, lang));
    out.push_str(&translate(&model_code(spec.lighting), lang));
    out.push_str(shade_fn(lang));
    out
}

/// A struct of `fields`.
fn struct_decl(name: &str, fields: &[uniforms::Field], lang: Language) -> String {
    match lang {
        Language::Glsl => format!("struct {name} {{\n{}}};\n", uniforms::members(fields, lang)),
        Language::Wgsl => format!("struct {name} {{\n{}}}\n", uniforms::members(fields, lang)),
    }
}

fn frame_block(lights: usize, lang: Language) -> String {
    let n = array_len(lights);
    let doc = "\n// What every object of the frame shares: the camera, the output encoding, the lights.\n";
    match lang {
        Language::Glsl => format!(
            "{doc}layout(std140) uniform Frame {{\n{}    Light lights[{n}];\n}} frame;\n",
            uniforms::members(uniforms::FRAME, lang)
        ),
        Language::Wgsl => format!(
            "{doc}struct Frame {{\n{}    lights: array<Light, {n}>,\n}}\n\
             @group(0) @binding(0) var<uniform> frame: Frame;\n",
            uniforms::members(uniforms::FRAME, lang)
        ),
    }
}

fn material_block(lang: Language) -> String {
    let doc = "\n// The material of the object being drawn (docs/MODELS.md#parameters).\n";
    match lang {
        Language::Glsl => format!(
            "{doc}layout(std140) uniform Material {{\n{}}} material;\n",
            uniforms::members(uniforms::MATERIAL, lang)
        ),
        Language::Wgsl => format!(
            "{doc}struct Material {{\n{}}}\n@group(0) @binding(1) var<uniform> material: Material;\n",
            uniforms::members(uniforms::MATERIAL, lang)
        ),
    }
}

/// The model's helpers and its three term functions, in the GLSL subset.
pub fn model_code(model: LightingModel) -> String {
    let d = model.descriptor();
    let code = model.shader();
    let mut out = format!("\n// ---- {} (docs/MODELS.md#{})\n", d.title, d.name);
    if !code.helpers.is_empty() {
        out.push('\n');
        out.push_str(code.helpers);
    }
    let terms = [
        ("ambient", code.ambient, d.formulas.ambient),
        ("diffuse", code.diffuse, d.formulas.diffuse),
        ("specular", code.specular, d.formulas.specular),
    ];
    for (term, body, formula) in terms {
        out.push('\n');
        match (body, formula) {
            (Some(body), formula) => {
                out.push_str(&format!(
                    "// The {term} term: {}.\nvec3 {term}_term(Local x) {{\n",
                    formula.unwrap_or("see docs/MODELS.md")
                ));
                for line in body.lines() {
                    let line = line.trim();
                    if !line.is_empty() {
                        out.push_str("    ");
                        out.push_str(line);
                    }
                    out.push('\n');
                }
                out.push_str("}\n");
            }
            (None, _) => out.push_str(&format!(
                "// {} has no {term} term.\nvec3 {term}_term(Local x) {{\n    return vec3(0.0);\n}}\n",
                d.title
            )),
        }
    }
    out
}

/// The sum over the lights, in each language.
fn shade_fn(lang: Language) -> &'static str {
    match lang {
        Language::Glsl => {
            "
// The colour at p with unit normal n: every light's terms summed, each
// channel clamped to [0, 1] (docs/MODELS.md#summing-the-lights).
vec3 shade(vec3 p, vec3 n) {
    vec3 v = normalize_or_zero(frame.eye - p);
    vec3 sum = vec3(0.0);
    for (int k = 0; k < LIGHT_COUNT; k++) {
        Light light = frame.lights[k];
        vec3 radiance = light.colour * light.intensity;
        if (light.kind == AMBIENT) {
            // An ambient light adds ka · I · Cb ⊙ Cl under every model.
            sum += material.ka * material.base_colour * radiance;
            continue;
        }
        LightSample s = sample_light(light, p);
        if (!s.defined) { continue; }
        Local x = Local(n, s.l, v, dot(n, s.l), dot(n, v), radiance * s.scale);
        sum += (ambient_term(x) + diffuse_term(x)) + specular_term(x);
    }
    return clamp(sum, 0.0, 1.0);
}
"
        }
        Language::Wgsl => {
            "
// The colour at p with unit normal n: every light's terms summed, each
// channel clamped to [0, 1] (docs/MODELS.md#summing-the-lights).
fn shade(p: vec3f, n: vec3f) -> vec3f {
    let v = normalize_or_zero(frame.eye - p);
    var sum = vec3f(0.0);
    for (var k = 0; k < LIGHT_COUNT; k++) {
        let light = frame.lights[k];
        let radiance = light.colour * light.intensity;
        if (light.kind == AMBIENT) {
            // An ambient light adds ka · I · Cb ⊙ Cl under every model.
            sum += material.ka * material.base_colour * radiance;
            continue;
        }
        let s = sample_light(light, p);
        if (!s.defined) { continue; }
        let x = Local(n, s.l, v, dot(n, s.l), dot(n, v), radiance * s.scale);
        sum += (ambient_term(x) + diffuse_term(x)) + specular_term(x);
    }
    return clamp(sum, vec3f(0.0), vec3f(1.0));
}
"
        }
    }
}
