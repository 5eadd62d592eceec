//! Decoding one entry of `Object`: its shape, placement and material.

use glam::Vec3;
use jsonc_parser::ast::Value;
use jsonc_parser::common::Ranged;

use super::keys::OBJECT_KEYS;
use super::names;
use super::problems::Ctx;
use super::values::suggested;
use crate::error::ErrorCode;
use crate::geometry::Shape;
use crate::lighting::params::{Param, ParamKind, ParamValue};
use crate::scene::{defaults, Object};

impl Ctx<'_> {
    pub(super) fn object(&mut self, v: &Value, i: usize, room: Vec3) -> Object {
        let path = format!("Object[{i}]");
        let mut placeholder = defaults::object(Shape::Sphere, room);
        placeholder.position = Vec3::NAN;
        let Value::Object(obj) = v else {
            self.mismatch(v, &path, "an object");
            return placeholder;
        };
        self.sites.insert(path.clone(), v.range());
        let f = self.fields(obj, &path, OBJECT_KEYS);
        let p = |k: &str| format!("{path}.{k}");
        let shape = match f.get("type") {
            Some(t) => self.name(
                t,
                &p("type"),
                names::shape,
                names::SHAPE_NAMES,
                ErrorCode::InvalidShape,
            ),
            None => {
                self.report(
                    ErrorCode::MissingField,
                    v.range(),
                    &p("type"),
                    None,
                    format!(
                        "every object needs a `type`: one of {}",
                        names::SHAPE_NAMES.join(", ")
                    ),
                );
                None
            }
        };
        // With its `type` unknown, the object is checked as the shape the name
        // suggests ("sphre": a sphere), and otherwise as a sphere except for
        // `detail`, whose range depends on the shape.
        let shape = shape.or_else(|| suggested(f.get("type"), names::SHAPE_NAMES, names::shape));
        let mut o = defaults::object(shape.unwrap_or(Shape::Sphere), room);
        if let Some(x) = f.get("position") {
            o.position = self.vec3(x, &p("position")).unwrap_or(Vec3::NAN);
        }
        if let Some(x) = f.get("size") {
            o.size = self.float(x, &p("size")).unwrap_or(o.size);
        }
        // The material parameters (`docs/MODELS.md#parameters`), each read
        // by its kind; ranges are checked with the rest of the scene.
        for param in Param::ALL {
            let spec = param.spec();
            let Some(x) = f.get(spec.key) else {
                continue;
            };
            let path = p(spec.key);
            let value = match spec.kind {
                ParamKind::Colour => self
                    .colour(x, &path)
                    .map(|c| ParamValue::Colour(c.to_array())),
                ParamKind::Number => self.float(x, &path).map(ParamValue::Number),
                ParamKind::Integer => self
                    .integer(x, &path, &spec.rule())
                    .map(ParamValue::Integer),
            };
            if let Some(v) = value {
                o.material.set(param, v);
            }
        }
        if let Some(x) = f.get("normals") {
            o.normals = self
                .name(
                    x,
                    &p("normals"),
                    names::normals,
                    &names::NORMALS_NAMES,
                    ErrorCode::InvalidNormals,
                )
                .unwrap_or(o.normals);
        }
        if let Some(x) = f.get("detail") {
            match shape {
                Some(s) => {
                    let rule = format!(
                        "{} ≤ detail ≤ {} for a {}, integer",
                        s.min_detail(),
                        s.max_detail(),
                        s.name()
                    );
                    o.detail = self.integer(x, &p("detail"), &rule);
                }
                None => self.detail_of_any_shape(x, &p("detail")),
            }
        }
        o
    }

    /// A `detail` of an object whose shape is unknown: only a detail that no
    /// shape takes is reported.
    fn detail_of_any_shape(&mut self, v: &Value, path: &str) {
        let lo = Shape::ALL.map(Shape::min_detail).into_iter().min();
        let hi = Shape::ALL.map(Shape::max_detail).into_iter().max();
        let (lo, hi) = (lo.unwrap_or(1), hi.unwrap_or(u32::MAX));
        let rule = format!(
            "{lo} ≤ detail ≤ {hi} for some shape (the range depends on the object's `type`), integer"
        );
        if let Some(d) = self.integer(v, path, &rule) {
            let code = if d < lo {
                Some(ErrorCode::CoefficientTooLow)
            } else if d > hi {
                Some(ErrorCode::CoefficientTooHigh)
            } else {
                None
            };
            if let Some(code) = code {
                let value = self.src(v.range());
                self.report(code, v.range(), path, Some(value), rule);
            }
        }
        // The value rules would judge it by a sphere's range.
        self.errored.push(path.to_string());
    }
}
