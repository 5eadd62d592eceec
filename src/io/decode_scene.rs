//! Decoding a scene file's top-level object: the room, the two models and
//! the lists of objects and lights, with the defaults for what is left out.

use glam::Vec3;
use jsonc_parser::ast::{self, Value};

use super::keys::{Fields, TOP_KEYS};
use super::names;
use super::problems::Ctx;
use super::Missing;
use crate::error::{ErrorCode, Problem};
use crate::geometry::Shape;
use crate::scene::validate::{self, MAX_LIGHTS, MAX_OBJECTS};
use crate::scene::{defaults, LightingModel, Scene};

impl Ctx<'_> {
    pub(super) fn scene(&mut self, root: &ast::Object, missing: Missing) -> Scene {
        let f = self.fields(root, "", TOP_KEYS);
        let d = defaults::ROOM_EXTENT;
        let height = self.asked(&f, "Height", missing, |cx, v| cx.float(v, "Height"));
        let width = self.asked(&f, "Width", missing, |cx, v| cx.float(v, "Width"));
        let depth = self.asked(&f, "Depth", missing, |cx, v| cx.float(v, "Depth"));
        let lighting = self.asked(&f, "LightingModel", missing, |cx, v| {
            cx.name(
                v,
                "LightingModel",
                names::lighting,
                &LightingModel::ALL.map(LightingModel::title),
                ErrorCode::InvalidLightingModel,
            )
        });
        let shading = self.asked(&f, "ShadingModel", missing, |cx, v| {
            cx.name(
                v,
                "ShadingModel",
                names::shading,
                names::SHADING_NAMES,
                ErrorCode::InvalidShadingModel,
            )
        });
        let room_flag = match f.get("Room") {
            Some(Value::BooleanLit(b)) => b.value,
            Some(v) => {
                self.mismatch(v, "Room", "true or false");
                true
            }
            None => true,
        };
        let room = Vec3::new(width.unwrap_or(d), height.unwrap_or(d), depth.unwrap_or(d));
        // Defaults that depend on the room (positions, directions) are taken
        // from the valid extents, so an invalid extent is reported once, at
        // the extent, and not again at every defaulted position.
        let base = room.to_array().map(|v| {
            if v > 0.0 && v <= validate::MAX_EXTENT {
                v
            } else {
                d
            }
        });
        let base = Vec3::from(base);

        let objects = match f.get("Object") {
            None => vec![defaults::object(Shape::Sphere, base)],
            Some(v) => match self.entries(v, "Object", MAX_OBJECTS) {
                Some(list) => list
                    .into_iter()
                    .enumerate()
                    .map(|(i, e)| self.object(e, i, base))
                    .collect(),
                None => vec![defaults::object(Shape::Sphere, base)],
            },
        };
        let lights = match f.get("LightSource") {
            None => vec![defaults::light(crate::lighting::LightType::Point, base)],
            Some(v) => match self.entries(v, "LightSource", MAX_LIGHTS) {
                Some(list) => list
                    .into_iter()
                    .enumerate()
                    .map(|(i, e)| self.light(e, i, base))
                    .collect(),
                None => vec![defaults::light(crate::lighting::LightType::Point, base)],
            },
        };
        let observer = match f.get("Observer") {
            None => defaults::observer(base),
            Some(v) => self.observer(v, base),
        };
        Scene {
            width: room.x,
            height: room.y,
            depth: room.z,
            lighting: lighting.unwrap_or_default(),
            shading: shading.unwrap_or_default(),
            room: room_flag,
            objects,
            lights,
            observer,
        }
    }

    /// A top-level key whose absence is asked about (docs/SCENE_FORMAT.md#error-codes).
    pub(super) fn asked<T>(
        &mut self,
        f: &Fields,
        key: &'static str,
        missing: Missing,
        read: impl FnOnce(&mut Self, &Value) -> Option<T>,
    ) -> Option<T> {
        match f.get(key) {
            Some(v) => read(self, v),
            None => {
                if missing == Missing::Refuse {
                    let default = super::asked_default(key);
                    let p = Problem::new(
                        ErrorCode::MissingField,
                        format!(
                            "missing; run with --defaults (or answer yes when asked) to use the default {default}"
                        ),
                    )
                    .field(key);
                    self.push(p, None);
                }
                None
            }
        }
    }
}
