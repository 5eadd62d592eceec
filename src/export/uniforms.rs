//! The exported shaders' uniforms: one table per block, from which the
//! declarations in both languages, the header comment and the bytes the
//! page uploads are all made, so they cannot disagree.
//!
//! The layout is GLSL's std140, which for these blocks is also WGSL's
//! uniform layout: every `vec3` starts a 16-byte slot and the scalar after
//! it fills the slot's last 4 bytes.

use glam::{Mat4, Vec3, Vec4};

use super::dialect::{wgsl_type, Language};
use crate::lighting::params::ParamKind;
use crate::lighting::{Falloff, LightType};
use crate::lighting::{Param, PreparedLight, PreparedMaterial, PreparedValue};
use crate::render::camera::{Camera, NEAR};

/// A uniform's type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `float` / `f32`.
    Float,
    /// `int` / `i32`.
    Int,
    /// `vec3` / `vec3f`.
    Vec3,
    /// `mat4` / `mat4x4f`.
    Mat4,
}

impl Kind {
    fn glsl(self) -> &'static str {
        match self {
            Kind::Float => "float",
            Kind::Int => "int",
            Kind::Vec3 => "vec3",
            Kind::Mat4 => "mat4",
        }
    }

    /// (alignment, size) in bytes.
    fn layout(self) -> (usize, usize) {
        match self {
            Kind::Float | Kind::Int => (4, 4),
            Kind::Vec3 => (16, 12),
            Kind::Mat4 => (16, 64),
        }
    }
}

/// One member of a block or struct.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field {
    /// Its name in both languages.
    pub name: &'static str,
    /// Its type.
    pub kind: Kind,
    /// What it holds, for the header comment.
    pub doc: &'static str,
}

const fn field(name: &'static str, kind: Kind, doc: &'static str) -> Field {
    Field { name, kind, doc }
}

/// The per-frame block's members before its light array.
pub const FRAME: &[Field] = &[
    field(
        "view_projection",
        Kind::Mat4,
        "world → clip space: the observer's pinhole camera (docs/MODELS.md#camera), near plane 0.001, no far plane",
    ),
    field("eye", Kind::Vec3, "the observer's position (world)"),
    field("srgb", Kind::Int, "1: encode the output with the sRGB curve; 0: linear"),
];

/// A light's members (`docs/MODELS.md#lights`).
pub const LIGHT: &[Field] = &[
    field("position", Kind::Vec3, "position p0 (point, spot)"),
    field(
        "kind",
        Kind::Int,
        "0 ambient, 1 point, 2 spot, 3 directional",
    ),
    field(
        "direction",
        Kind::Vec3,
        "unit direction the light travels (spot, directional)",
    ),
    field(
        "falloff",
        Kind::Int,
        "0 inverse square 1/d², 1 inverse linear 1/d, 2 none",
    ),
    field("colour", Kind::Vec3, "colour Cl, 0..1"),
    field("cos_outer", Kind::Float, "cos(angle): the spot's cone edge"),
    field("intensity", Kind::Vec3, "intensity I per channel"),
    field(
        "cone_scale",
        Kind::Float,
        "1 / (cos inner − cos outer), inner = 0.8 · angle (spot)",
    ),
];

/// The per-object material block (`docs/MODELS.md#parameters`): every
/// parameter under its scene-file key, in an order std140 packs without
/// gaps (each colour followed by a scalar), with the header comment's words.
const MATERIAL_LAYOUT: [(Param, &str); Param::ALL.len()] = [
    (Param::BaseColour, "base colour Cb, 0..1"),
    (Param::Ka, "ambient coefficient"),
    (Param::SpecColour, "specular colour Cs, 0..1"),
    (Param::Kd, "diffuse coefficient"),
    (Param::CoolColour, "Gooch's cool colour, 0..1"),
    (Param::Ks, "specular coefficient"),
    (Param::WarmColour, "Gooch's warm colour, 0..1"),
    (Param::Roughness, "roughness, 0..1"),
    (Param::Alpha, "shininess exponent"),
    (Param::MinnaertK, "Minnaert's exponent k"),
    (Param::Bands, "Toon's number of bands"),
];

/// The material block's members, made from the material layout table (`MATERIAL_LAYOUT`).
pub const MATERIAL: &[Field] = &{
    let mut out = [field("", Kind::Float, ""); MATERIAL_LAYOUT.len()];
    let mut i = 0;
    while i < out.len() {
        let (p, doc) = MATERIAL_LAYOUT[i];
        let kind = match p.spec().kind {
            ParamKind::Number => Kind::Float,
            ParamKind::Integer => Kind::Int,
            ParamKind::Colour => Kind::Vec3,
        };
        out[i] = field(p.key(), kind, doc);
        i += 1;
    }
    out
};

/// The size in bytes of one [`LIGHT`] in the array (a multiple of 16).
pub const LIGHT_STRIDE: usize = 64;

/// Each field's byte offset, and the end of the last one.
pub fn offsets(fields: &[Field]) -> (Vec<usize>, usize) {
    let mut at = 0usize;
    let mut out = Vec::with_capacity(fields.len());
    for f in fields {
        let (align, size) = f.kind.layout();
        at = at.div_ceil(align) * align;
        out.push(at);
        at += size;
    }
    (out, at)
}

/// The byte offset of the light array in the frame block.
pub fn lights_offset() -> usize {
    offsets(FRAME).1.div_ceil(16) * 16
}

/// The number of array elements declared for `lights` lights (at least
/// one: neither language has empty arrays).
pub fn array_len(lights: usize) -> usize {
    lights.max(1)
}

/// A uniform's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A float.
    Float(f32),
    /// An int.
    Int(i32),
    /// A vec3.
    Vec3(Vec3),
    /// A column-major 4×4 matrix.
    Mat4(Mat4),
}

impl Value {
    fn kind(&self) -> Kind {
        match self {
            Value::Float(_) => Kind::Float,
            Value::Int(_) => Kind::Int,
            Value::Vec3(_) => Kind::Vec3,
            Value::Mat4(_) => Kind::Mat4,
        }
    }

    /// The value as shader source would write it.
    pub fn text(&self) -> String {
        let v3 = |v: Vec3| format!("({}, {}, {})", v.x, v.y, v.z);
        match self {
            Value::Float(x) => format!("{x}"),
            Value::Int(i) => format!("{i}"),
            Value::Vec3(v) => v3(*v),
            Value::Mat4(m) => {
                let r: Vec<String> = (0..4)
                    .map(|i| {
                        let row = m.row(i);
                        format!("[{} {} {} {}]", row.x, row.y, row.z, row.w)
                    })
                    .collect();
                format!("rows {}", r.join(" "))
            }
        }
    }
}

/// Writes `values` (one per field, in order) at their std140 offsets into
/// `out` from byte `base`.
fn pack_into(fields: &[Field], values: &[Value], base: usize, out: &mut Vec<u8>) {
    assert_eq!(fields.len(), values.len(), "one value per field");
    let (offs, end) = offsets(fields);
    if out.len() < base + end {
        out.resize(base + end, 0);
    }
    for ((f, v), off) in fields.iter().zip(values).zip(offs) {
        assert_eq!(f.kind, v.kind(), "{} is a {:?}", f.name, f.kind);
        let at = base + off;
        let mut put =
            |k: usize, bytes: [u8; 4]| out[at + 4 * k..at + 4 * k + 4].copy_from_slice(&bytes);
        match v {
            Value::Float(x) => put(0, x.to_le_bytes()),
            Value::Int(i) => put(0, i.to_le_bytes()),
            Value::Vec3(v) => {
                for (k, c) in v.to_array().into_iter().enumerate() {
                    put(k, c.to_le_bytes());
                }
            }
            Value::Mat4(m) => {
                for (k, c) in m.to_cols_array().into_iter().enumerate() {
                    put(k, c.to_le_bytes());
                }
            }
        }
    }
}

/// How clip-space depth is laid out: OpenGL's −1..1 or WebGPU's 0..1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DepthRange {
    /// z/w in −1..1 (OpenGL, WebGL).
    MinusOneToOne,
    /// z/w in 0..1 (WebGPU).
    ZeroToOne,
}

impl DepthRange {
    /// The depth range of a language's API.
    pub fn of(language: Language) -> DepthRange {
        match language {
            Language::Glsl => DepthRange::MinusOneToOne,
            Language::Wgsl => DepthRange::ZeroToOne,
        }
    }
}

/// World → clip space for `camera`: x and y as the renderer projects them
/// (camera coordinates scaled by 1/(t·aspect) and 1/t), w the distance
/// along the view direction, z so that the near plane maps to the depth
/// range's near end and infinity to its far end.
pub fn view_projection(camera: &Camera, range: DepthRange) -> Mat4 {
    let (sx, sy) = (
        1.0 / (camera.tan_half_fov * camera.aspect),
        1.0 / camera.tan_half_fov,
    );
    let row = |axis: Vec3, scale: f32, offset: f32| {
        Vec4::new(
            axis.x * scale,
            axis.y * scale,
            axis.z * scale,
            -axis.dot(camera.eye) * scale + offset,
        )
    };
    let near_offset = match range {
        // z = w − 2·near: z/w = 1 − 2·near/w, −1 at the near plane.
        DepthRange::MinusOneToOne => -2.0 * NEAR,
        // z = w − near: z/w = 1 − near/w, 0 at the near plane.
        DepthRange::ZeroToOne => -NEAR,
    };
    Mat4::from_cols(
        row(camera.right, sx, 0.0),
        row(camera.up, sy, 0.0),
        row(camera.forward, 1.0, near_offset),
        row(camera.forward, 1.0, 0.0),
    )
    .transpose()
}

/// The frame block's values.
pub fn frame_values(camera: &Camera, range: DepthRange, gamma: bool) -> Vec<Value> {
    vec![
        Value::Mat4(view_projection(camera, range)),
        Value::Vec3(camera.eye),
        Value::Int(gamma as i32),
    ]
}

/// A light's values.
pub fn light_values(l: &PreparedLight) -> Vec<Value> {
    let kind = match l.kind {
        LightType::Ambient => 0,
        LightType::Point => 1,
        LightType::Spotlight => 2,
        LightType::Directional => 3,
    };
    let falloff = match l.falloff {
        Falloff::InverseSquare => 0,
        Falloff::InverseLinear => 1,
        Falloff::None => 2,
    };
    vec![
        Value::Vec3(l.position),
        Value::Int(kind),
        Value::Vec3(l.direction),
        Value::Int(falloff),
        Value::Vec3(l.colour),
        Value::Float(l.cos_outer),
        Value::Vec3(l.intensity),
        Value::Float(l.cone_scale),
    ]
}

/// A material's values, one per member of [`MATERIAL`].
pub fn material_values(m: &PreparedMaterial) -> Vec<Value> {
    MATERIAL_LAYOUT
        .iter()
        .map(|&(p, _)| match m.value(p) {
            PreparedValue::Number(x) => Value::Float(x),
            PreparedValue::Integer(n) => Value::Int(n),
            PreparedValue::Colour(c) => Value::Vec3(c),
        })
        .collect()
}

/// The frame block's bytes.
pub fn frame_bytes(
    camera: &Camera,
    range: DepthRange,
    gamma: bool,
    lights: &[PreparedLight],
) -> Vec<u8> {
    let mut out = Vec::new();
    pack_into(FRAME, &frame_values(camera, range, gamma), 0, &mut out);
    let base = lights_offset();
    out.resize(base + LIGHT_STRIDE * array_len(lights.len()), 0);
    for (k, l) in lights.iter().enumerate() {
        pack_into(LIGHT, &light_values(l), base + k * LIGHT_STRIDE, &mut out);
    }
    out
}

/// A material block's bytes (padded to a multiple of 16).
pub fn material_bytes(m: &PreparedMaterial) -> Vec<u8> {
    let mut out = Vec::new();
    pack_into(MATERIAL, &material_values(m), 0, &mut out);
    out.resize(out.len().div_ceil(16) * 16, 0);
    out
}

/// The members of a struct or block in `language`, one per line, each
/// indented by four spaces, with its doc as a comment.
pub fn members(fields: &[Field], language: Language) -> String {
    let mut out = String::new();
    for f in fields {
        let decl = match language {
            Language::Glsl => format!("{} {};", f.kind.glsl(), f.name),
            Language::Wgsl => format!("{}: {},", f.name, wgsl_type(f.kind.glsl())),
        };
        out.push_str(&format!("    {decl:<26} // {}\n", f.doc));
    }
    out
}

/// The header comment's table of a block: offset, type, name, doc.
pub fn table(fields: &[Field], base: usize, indent: &str) -> String {
    let (offs, _) = offsets(fields);
    let mut out = String::new();
    for (f, off) in fields.iter().zip(offs) {
        out.push_str(&format!(
            "//{indent}{:>4}  {:<5} {:<16} {}\n",
            base + off,
            f.kind.glsl(),
            f.name,
            f.doc
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn std140_offsets() {
        let (o, end) = offsets(FRAME);
        assert_eq!(o, vec![0, 64, 76]);
        assert_eq!(end, 80);
        assert_eq!(lights_offset(), 80);
        let (o, end) = offsets(LIGHT);
        assert_eq!(o, vec![0, 12, 16, 28, 32, 44, 48, 60]);
        assert_eq!(end, LIGHT_STRIDE);
        let (o, end) = offsets(MATERIAL);
        assert_eq!(o, vec![0, 12, 16, 28, 32, 44, 48, 60, 64, 68, 72]);
        assert_eq!(end, 76);
    }

    #[test]
    fn the_material_block_holds_every_parameter_once() {
        for p in Param::ALL {
            let n = MATERIAL_LAYOUT.iter().filter(|(q, _)| *q == p).count();
            assert_eq!(n, 1, "{p:?}");
        }
        let m = PreparedMaterial::new(
            &crate::scene::Material::default(),
            crate::scene::LightingModel::Phong,
        );
        for (f, v) in MATERIAL.iter().zip(material_values(&m)) {
            assert_eq!(f.kind, v.kind(), "{}", f.name);
        }
    }

    #[test]
    fn the_matrix_projects_as_the_renderer_does() {
        let scene = crate::Scene::default();
        let camera = Camera::new(&scene.observer, 640, 480);
        for range in [DepthRange::MinusOneToOne, DepthRange::ZeroToOne] {
            let m = view_projection(&camera, range);
            for p in [Vec3::new(0.3, -0.2, 0.1), Vec3::new(-1.0, 0.5, -2.0)] {
                let clip = m * p.extend(1.0);
                let c = camera.to_camera(p);
                let ndc = camera.camera_to_ndc(c);
                assert!((clip.x / clip.w - ndc.x).abs() < 1e-5);
                assert!((clip.y / clip.w - ndc.y).abs() < 1e-5);
                assert!((clip.w - c.z).abs() < 1e-4);
                let z = clip.z / clip.w;
                let near = match range {
                    DepthRange::MinusOneToOne => 1.0 - 2.0 * NEAR / c.z,
                    DepthRange::ZeroToOne => 1.0 - NEAR / c.z,
                };
                assert!((z - near).abs() < 1e-5, "{z} {near}");
            }
        }
    }
}
