//! Decoding one entry of `LightSource`: its type, placement, colour,
//! intensity, cone and falloff.

use glam::Vec3;
use jsonc_parser::ast::Value;
use jsonc_parser::common::Ranged;

use super::keys::LIGHT_KEYS;
use super::names;
use super::problems::Ctx;
use super::values::suggested;
use crate::error::ErrorCode;
use crate::scene::{defaults, LightSource};

impl Ctx<'_> {
    pub(super) fn light(&mut self, v: &Value, i: usize, room: Vec3) -> LightSource {
        use crate::lighting::LightType;
        let path = format!("LightSource[{i}]");
        let mut placeholder = defaults::light(LightType::Point, room);
        placeholder.position = Vec3::NAN;
        let Value::Object(obj) = v else {
            self.mismatch(v, &path, "an object");
            return placeholder;
        };
        self.sites.insert(path.clone(), v.range());
        let f = self.fields(obj, &path, LIGHT_KEYS);
        let p = |k: &str| format!("{path}.{k}");
        let kind = match f.get("type") {
            Some(t) => self.name(
                t,
                &p("type"),
                names::light_type,
                names::LIGHT_TYPE_NAMES,
                ErrorCode::InvalidLightType,
            ),
            None => {
                self.report(
                    ErrorCode::MissingField,
                    v.range(),
                    &p("type"),
                    None,
                    "every light needs a `type`: one of point, spotlight, directional, ambient"
                        .into(),
                );
                None
            }
        };
        // With its `type` unknown, the light is checked as the type the name
        // suggests ("spotlite": a spotlight), and otherwise as a spotlight,
        // the type with every rule a light has.
        let kind = kind
            .or_else(|| suggested(f.get("type"), names::LIGHT_TYPE_NAMES, names::light_type))
            .unwrap_or(LightType::Spotlight);
        let mut l = defaults::light(kind, room);
        let mut direction_from = l.position;
        if let Some(x) = f.get("position") {
            match self.vec3(x, &p("position")) {
                Some(pos) => {
                    l.position = pos;
                    if pos.is_finite() {
                        direction_from = pos;
                    }
                }
                None => l.position = Vec3::NAN,
            }
        }
        l.direction = match f.get("direction") {
            Some(x) => self
                .vec3(x, &p("direction"))
                .unwrap_or_else(|| defaults::light_direction(room, direction_from)),
            None => defaults::light_direction(room, direction_from),
        };
        if let Some(x) = f.get("light_colour") {
            l.colour = self.colour(x, &p("light_colour")).unwrap_or(l.colour);
        }
        if let Some(x) = f.get("intensity") {
            let path = p("intensity");
            let got = match x {
                Value::NumberLit(_) => self.float(x, &path).map(Vec3::splat),
                Value::Array(_) => {
                    let want = "a number, or an [r, g, b] array of three numbers";
                    match self.triple(x, &path, want) {
                        Some(_) => self.vec3(x, &path),
                        None => None,
                    }
                }
                _ => {
                    self.mismatch(x, &path, "a number, or an [r, g, b] array of three numbers");
                    None
                }
            };
            l.intensity = got.unwrap_or(l.intensity);
        }
        if let Some(x) = f.get("angle") {
            l.angle = self.float(x, &p("angle")).unwrap_or(l.angle);
        }
        if let Some(x) = f.get("falloff") {
            l.falloff = self
                .name(
                    x,
                    &p("falloff"),
                    names::falloff,
                    names::FALLOFF_NAMES,
                    ErrorCode::InvalidFalloff,
                )
                .unwrap_or(l.falloff);
        }
        l
    }
}
