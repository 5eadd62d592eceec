//! The explain document: the types [`super::explain`] fills and that
//! serialise to the JSON described in `docs/EXPLAIN_JSON.md`.

use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

use crate::lighting::models::Quantity;
use crate::lighting::{Param, PreparedMaterial};
use crate::scene::{Falloff, LightType, LightingModel, ShadingModel};

/// The version of the JSON document; bumped only on incompatible changes.
pub const FORMAT_VERSION: u32 = 1;

/// The colour of a pixel where nothing is hit (docs/MODELS.md#camera).
pub const BACKGROUND: [u8; 3] = [0, 0, 0];

/// Everything about one pixel's colour (see `docs/EXPLAIN_JSON.md`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Explanation {
    /// [`FORMAT_VERSION`].
    pub version: u32,
    /// The pixel asked about, (column, row), row 0 at the top.
    pub pixel: [u32; 2],
    /// The image size, (width, height).
    pub size: [u32; 2],
    /// The lighting model used.
    pub lighting: LightingModel,
    /// The shading model used.
    pub shading: ShadingModel,
    /// Whether the output is sRGB encoded (`--gamma`).
    pub gamma: bool,
    /// The observer's position.
    pub eye: [f32; 3],
    /// The camera ray through the pixel centre.
    pub ray: RayInfo,
    /// Whether the camera ray hit anything.
    pub hit: bool,
    /// The background colour (the final colour of a miss).
    pub background: [u8; 3],
    /// What was hit; `None` on a miss.
    pub surface: Option<SurfaceInfo>,
    /// The hit polygon and triangle; `None` on a miss.
    pub polygon: Option<PolygonInfo>,
    /// The visible point p on the surface (interpolated from the triangle's
    /// vertices); `None` on a miss.
    pub p: Option<[f32; 3]>,
    /// |p − eye|; `None` on a miss.
    pub distance: Option<f32>,
    /// Perspective-correct barycentric coordinates of p in the triangle,
    /// one per entry of `vertices`; `None` on a miss.
    pub barycentrics: Option<[f32; 3]>,
    /// The triangle's three vertices (empty on a miss).
    pub vertices: Vec<VertexInfo>,
    /// Where the normal came from; `None` on a miss.
    pub normal: Option<NormalInfo>,
    /// The surface material; `None` on a miss.
    pub material: Option<MaterialInfo>,
    /// The lighting model evaluations: one (Flat, Phong) or three (Gouraud).
    pub evaluations: Vec<Evaluation>,
    /// How the evaluations make the pixel's colour; `None` on a miss.
    pub combine: Option<Combine>,
    /// The pixel's colour in 0..1 before output encoding; `None` on a miss.
    pub colour: Option<[f32; 3]>,
    /// How `colour` becomes `final`.
    pub output: String,
    /// The final 0–255 colour, equal to the rendered pixel.
    #[serde(rename = "final")]
    pub final_colour: [u8; 3],
}

/// A camera ray.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RayInfo {
    /// The eye.
    pub origin: [f32; 3],
    /// Unit direction through the pixel centre.
    pub direction: [f32; 3],
}

/// The surface a pixel shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurfaceInfo {
    /// `"object"` or `"room"`.
    pub kind: &'static str,
    /// The object's index in the scene's `Object` list (objects only).
    pub object: Option<usize>,
    /// The object's shape name, e.g. `sphere` (objects only).
    pub shape: Option<&'static str>,
    /// The room surface, e.g. `floor` or `left wall` (room only).
    pub wall: Option<&'static str>,
    /// A readable name, e.g. `sphere (object 0)` or `floor`.
    pub name: String,
}

/// The hit polygon.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PolygonInfo {
    /// The polygon's index in its surface's mesh.
    pub index: u32,
    /// `"triangle"` or `"quad"`.
    pub kind: &'static str,
    /// Which triangle of the polygon (a quad splits into (0,1,2) and (0,2,3)).
    pub part: u32,
    /// The triangle's index in the frame's triangle list.
    pub triangle: u32,
    /// The polygon's unit surface normal (docs/MODELS.md#normals-and-shading).
    pub face_normal: [f32; 3],
    /// The polygon's centroid.
    pub centroid: [f32; 3],
}

/// One vertex of the hit triangle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VertexInfo {
    /// The vertex's index in its surface's mesh.
    pub index: u32,
    /// Its world position.
    pub position: [f32; 3],
    /// Its vertex normal (docs/MODELS.md#normals-and-shading).
    pub normal: [f32; 3],
    /// Its barycentric weight at p.
    pub weight: f32,
}

/// Where the normal of the lighting evaluation came from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NormalInfo {
    /// `"face"` (Flat), `"vertex"` (Gouraud: each vertex its own normal) or
    /// `"interpolated"` (Phong).
    pub source: &'static str,
    /// In words, after docs/MODELS.md#normals-and-shading.
    pub description: String,
    /// The object's vertex-normal rule (its `normals` key:
    /// docs/MODELS.md#normal-rules) and how it made the vertex normals.
    pub rule: String,
    /// The normal N used at p (Flat: the face normal; Phong: the
    /// interpolated, renormalised vertex normal); `None` for Gouraud, whose
    /// evaluations each carry their own N.
    #[serde(rename = "N")]
    pub n: Option<[f32; 3]>,
}

/// A material as the lighting models see it (colours in 0..1): every
/// parameter of [`Param::ALL`], in that order, under its prepared name
/// ([`ParamSpec::prepared`](crate::lighting::ParamSpec::prepared)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaterialInfo(pub PreparedMaterial);

impl Serialize for MaterialInfo {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(Param::ALL.len()))?;
        for p in Param::ALL {
            map.serialize_entry(p.spec().prepared, &self.0.value(p))?;
        }
        map.end()
    }
}

/// One evaluation of the lighting model at a point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// `"point"` (Phong: at p), `"centroid"` (Flat) or `"vertex"` (Gouraud).
    pub at: &'static str,
    /// For `"vertex"`: which entry of [`Explanation::vertices`].
    pub vertex: Option<usize>,
    /// The weight of this evaluation in the pixel's colour (1, or the
    /// vertex's barycentric weight).
    pub weight: f32,
    /// The point evaluated.
    pub p: [f32; 3],
    /// The unit normal N used.
    #[serde(rename = "N")]
    pub n: [f32; 3],
    /// V = normalize(eye − p).
    #[serde(rename = "V")]
    pub v: [f32; 3],
    /// Every light's contribution, in scene order.
    pub lights: Vec<LightContribution>,
    /// The sum over all lights, unclamped.
    pub sum: [f32; 3],
    /// The sum with each channel clamped to [0, 1] (docs/MODELS.md#lighting-models).
    pub clamped: [f32; 3],
}

/// What one light contributes at one evaluation point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LightContribution {
    /// The light's index in the scene's `LightSource` list.
    pub index: usize,
    /// Its type, e.g. `point`.
    #[serde(rename = "type")]
    pub kind: LightType,
    /// Its position p0 (point, spotlight).
    pub position: Option<[f32; 3]>,
    /// Its unit direction of travel (spotlight, directional).
    pub direction: Option<[f32; 3]>,
    /// Its colour Cl in 0..1.
    pub colour: [f32; 3],
    /// Its intensity I per channel.
    pub intensity: [f32; 3],
    /// Its falloff (point, spotlight).
    pub falloff: Option<Falloff>,
    /// The docs/MODELS.md#lights formula for i(p) for this light.
    pub i_formula: String,
    /// |p − p0| (point, spotlight).
    pub distance: Option<f32>,
    /// The spotlight cone factor (spotlight).
    pub cone: Option<f32>,
    /// i(p) per channel; for an ambient light i = I. Zero when the light
    /// delivers nothing (a point light exactly at p).
    pub i: [f32; 3],
    /// L, the unit vector from p towards the light (not for ambient lights).
    #[serde(rename = "L")]
    pub l: Option<[f32; 3]>,
    /// N·L.
    pub n_dot_l: Option<f32>,
    /// R = 2(N·L)N − L.
    #[serde(rename = "R")]
    pub r: Option<[f32; 3]>,
    /// R·V.
    pub r_dot_v: Option<f32>,
    /// H = normalize(L + V).
    #[serde(rename = "H")]
    pub h: Option<[f32; 3]>,
    /// N·H.
    pub n_dot_h: Option<f32>,
    /// The vector the specular term uses: `"R"` (Phong, Gooch), `"H"`
    /// (Blinn-Phong and the microfacet models) or `None`.
    pub specular_vector: Option<&'static str>,
    /// The model's intermediate quantities (D, G, F, q, …), in the order
    /// they are computed.
    pub quantities: Vec<Quantity>,
    /// The three terms.
    pub terms: Terms,
    /// ambient + diffuse + specular.
    pub sum: [f32; 3],
}

/// The ambient, diffuse and specular terms of one light.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Terms {
    /// The ambient term.
    pub ambient: Term,
    /// The diffuse term.
    pub diffuse: Term,
    /// The specular term.
    pub specular: Term,
}

/// One term of a lighting model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Term {
    /// Whether the model (for this light) has this term at all.
    pub used: bool,
    /// The docs/MODELS.md#lighting-models formula; `None` when unused.
    pub formula: Option<String>,
    /// The formula with this point's scalars substituted; `None` when unused.
    pub substituted: Option<String>,
    /// A remark, e.g. why the term is zero.
    pub note: Option<String>,
    /// The term's value per channel (includes i(p) and ⊙ Cl).
    pub value: [f32; 3],
}

/// How the evaluations make the pixel's colour.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Combine {
    /// The formula in words.
    pub formula: String,
    /// The weights, one per evaluation.
    pub weights: Vec<f32>,
    /// The result in 0..1.
    pub value: [f32; 3],
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Colour, Material};

    #[test]
    fn the_material_serialises_under_the_documented_names() {
        let scene = Material {
            base_colour: Colour::new(10, 20, 30),
            spec_colour: Colour::new(40, 50, 60),
            ka: 0.25,
            ks: 0.75,
            alpha: 7,
            roughness: 0.3,
            minnaert_k: 1.5,
            bands: 5,
            cool_colour: Colour::new(1, 2, 3),
            warm_colour: Colour::new(4, 5, 6),
            ..Material::default()
        };
        let m = PreparedMaterial::new(&scene, LightingModel::HalfLambert);
        let got = serde_json::to_string(&MaterialInfo(m)).unwrap();
        // docs/EXPLAIN_JSON.md#material, in this order, from the fields.
        fn j(v: &impl Serialize) -> String {
            serde_json::to_string(v).unwrap()
        }
        let want = format!(
            "{{\"base\":{},\"spec\":{},\"ka\":{},\"kd\":{},\"ks\":{},\"alpha\":{},\
             \"roughness\":{},\"minnaert_k\":{},\"bands\":{},\"cool\":{},\"warm\":{}}}",
            j(&m.colour(Param::BaseColour).to_array()),
            j(&m.colour(Param::SpecColour).to_array()),
            j(&m.number(Param::Ka)),
            j(&m.number(Param::Kd)),
            j(&m.number(Param::Ks)),
            j(&m.integer(Param::Alpha)),
            j(&m.number(Param::Roughness)),
            j(&m.number(Param::MinnaertK)),
            j(&m.integer(Param::Bands)),
            j(&m.colour(Param::CoolColour).to_array()),
            j(&m.colour(Param::WarmColour).to_array()),
        );
        assert_eq!(got, want);
        assert_eq!(m.number(Param::Kd), 0.5, "Half-Lambert's own kd");
    }
}
