//! `GET /api/models`: everything the page builds its menus and sliders
//! from — the lighting models (their descriptors), the material parameters
//! (range, default, kind), the shading models, the compare grids, the light
//! types and the shapes with their defaults — so the page repeats none of
//! the server's names, defaults or grid sizes.

use serde::Serialize;

use crate::compare::CompareBy;
use crate::geometry::NormalRule;
use crate::lighting::params::{Param, ParamSpec};
use crate::lighting::{Descriptor, LightingModel};
use crate::render::Channel;
use crate::scene::{defaults, LightType, ShadingModel, Shape};

/// The whole document.
#[derive(Debug, Serialize)]
pub struct Catalogue {
    /// Every lighting model, in menu order.
    pub lighting: Vec<ModelEntry>,
    /// Every material parameter, in the order the page shows them.
    pub params: Vec<&'static ParamSpec>,
    /// The shading models' names.
    pub shading: Vec<&'static str>,
    /// The compare choices and their grids.
    pub compare: Vec<CompareEntry>,
    /// The light types and their defaults.
    pub lights: Vec<LightEntry>,
    /// The shapes and their tessellation limits.
    pub shapes: Vec<ShapeEntry>,
    /// The channels a picture can show.
    pub channels: Vec<NamedEntry>,
    /// The rules an object's vertex normals can follow (its `normals` key).
    pub normals: Vec<NamedEntry>,
    /// The defaults a scene takes for what it leaves out.
    pub scene: SceneDefaults,
}

/// One lighting model.
#[derive(Debug, Serialize)]
pub struct ModelEntry {
    /// The descriptor (name, key, aliases, group, summary, params, own
    /// defaults, formulas, colour).
    #[serde(flatten)]
    pub descriptor: &'static Descriptor,
    /// Where it is documented, e.g. `docs/MODELS.md#ggx`.
    pub doc: String,
    /// The group's title.
    pub group_title: &'static str,
}

/// One compare choice.
#[derive(Debug, Serialize)]
pub struct CompareEntry {
    /// The request's `compare` value.
    pub value: &'static str,
    /// A label for the menu.
    pub label: String,
    /// Panels per row.
    pub columns: u32,
    /// Rows of panels.
    pub rows: u32,
}

/// One light type.
#[derive(Debug, Serialize)]
pub struct LightEntry {
    /// The scene-file name.
    pub name: &'static str,
    /// Its default intensity.
    pub intensity: f32,
    /// Whether it has a position.
    pub positional: bool,
    /// Whether it has a direction.
    pub directed: bool,
}

/// A choice with a name (the request's or the file's value) and a title.
#[derive(Debug, Serialize)]
pub struct NamedEntry {
    /// The value.
    pub name: &'static str,
    /// What it is, for the menu.
    pub title: &'static str,
}

/// One shape.
#[derive(Debug, Serialize)]
pub struct ShapeEntry {
    /// The scene-file name.
    pub name: &'static str,
    /// Its default `detail`.
    pub detail: u32,
    /// The least `detail`.
    pub min_detail: u32,
    /// The greatest `detail`.
    pub max_detail: u32,
}

/// Scene-wide defaults.
#[derive(Debug, Serialize)]
pub struct SceneDefaults {
    /// The room's extent on each axis.
    pub room: f32,
    /// The lighting model of a scene that names none.
    pub lighting: &'static str,
    /// The shading model of a scene that names none.
    pub shading: &'static str,
    /// A spotlight's cone half-angle, degrees.
    pub spot_angle: f32,
    /// The observer's vertical field of view, degrees.
    pub fov: f32,
    /// Where a light sits by default, as a share of the room's extents.
    pub light_at: [f32; 3],
    /// Where the observer stands by default, as a share of the room's extents.
    pub observer_at: [f32; 3],
    /// The point the observer looks at by default, as a share of the room's extents.
    pub observer_looks_at: [f32; 3],
}

/// The catalogue.
pub fn catalogue() -> Catalogue {
    let n = LightingModel::COUNT;
    let s = ShadingModel::ALL.len();
    let compare = |value, by: Option<CompareBy>, label: String| {
        let (columns, rows) = by.map_or((1, 1), CompareBy::grid);
        CompareEntry {
            value,
            label,
            columns,
            rows,
        }
    };
    Catalogue {
        lighting: LightingModel::ALL
            .iter()
            .map(|m| {
                let d = m.descriptor();
                ModelEntry {
                    descriptor: d,
                    doc: d.doc_link(),
                    group_title: d.group.title(),
                }
            })
            .collect(),
        params: Param::ALL.iter().map(|p| p.spec()).collect(),
        shading: ShadingModel::ALL.iter().map(|m| m.title()).collect(),
        compare: vec![
            compare("off", None, "Off".into()),
            compare(
                "lighting",
                Some(CompareBy::Lighting),
                format!("The {n} lighting models"),
            ),
            compare(
                "shading",
                Some(CompareBy::Shading),
                format!("The {s} shading models"),
            ),
            compare(
                "both",
                Some(CompareBy::Both),
                format!("All {} combinations", n * s),
            ),
            compare(
                "channel",
                Some(CompareBy::Channel),
                format!("The {} channels", Channel::ALL.len()),
            ),
        ],
        lights: LightType::ALL
            .iter()
            .map(|&t| LightEntry {
                name: t.name(),
                intensity: defaults::light_intensity(t).x,
                positional: t.is_positional(),
                directed: t.is_directed(),
            })
            .collect(),
        shapes: Shape::ALL
            .iter()
            .map(|&s| ShapeEntry {
                name: s.name(),
                detail: s.default_detail(),
                min_detail: s.min_detail(),
                max_detail: s.max_detail(),
            })
            .collect(),
        channels: Channel::ALL
            .iter()
            .map(|c| NamedEntry {
                name: c.name(),
                title: c.title(),
            })
            .collect(),
        normals: NormalRule::ALL
            .iter()
            .map(|r| NamedEntry {
                name: r.name(),
                title: r.title(),
            })
            .collect(),
        scene: SceneDefaults {
            room: defaults::ROOM_EXTENT,
            lighting: LightingModel::default().title(),
            shading: ShadingModel::default().title(),
            spot_angle: defaults::SPOT_ANGLE,
            fov: defaults::FOV,
            light_at: defaults::LIGHT_AT,
            observer_at: defaults::OBSERVER_AT,
            observer_looks_at: defaults::OBSERVER_LOOKS_AT,
        },
    }
}

/// The catalogue as JSON.
pub fn catalogue_json() -> Vec<u8> {
    serde_json::to_vec(&catalogue()).unwrap_or_default()
}
