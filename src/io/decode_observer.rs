//! Decoding `Observer`: the camera's position, direction and field of
//! view (one object, or an array holding exactly one).

use glam::Vec3;
use jsonc_parser::ast::Value;
use jsonc_parser::common::Ranged;

use super::keys::OBSERVER_KEYS;
use super::problems::Ctx;
use crate::error::{ErrorCode, Problem};
use crate::scene::{defaults, Observer};

impl Ctx<'_> {
    pub(super) fn observer(&mut self, v: &Value, room: Vec3) -> Observer {
        let mut o = defaults::observer(room);
        let v = match v {
            Value::Array(a) => {
                match a.elements.len() {
                    0 => {
                        self.report(
                            ErrorCode::MissingField,
                            v.range(),
                            "Observer",
                            Some("[]".into()),
                            "exactly one observer (leave the key out for the default)".into(),
                        );
                        return o;
                    }
                    1 => {}
                    n => {
                        // The first is still read and checked.
                        let p = Problem::new(
                            ErrorCode::TooManyEntries,
                            "exactly one observer; only the first was checked",
                        )
                        .field("Observer")
                        .value(format!("{n} entries"));
                        self.push(p, Some(v.start()));
                    }
                }
                &a.elements[0]
            }
            _ => v,
        };
        let Value::Object(obj) = v else {
            self.mismatch(v, "Observer", "an object");
            return o;
        };
        self.sites.insert("Observer".into(), v.range());
        let f = self.fields(obj, "Observer", OBSERVER_KEYS);
        // Without a direction the observer looks at the point the default
        // observer looks at, from wherever it stands.
        let target = o.position + o.direction;
        if let Some(x) = f.get("position") {
            o.position = self.vec3(x, "Observer.position").unwrap_or(Vec3::NAN);
            if o.position.is_finite() && o.position != target {
                o.direction = target - o.position;
            }
        }
        if let Some(x) = f.get("direction") {
            o.direction = self.vec3(x, "Observer.direction").unwrap_or(o.direction);
        }
        if let Some(x) = f.get("fov") {
            o.fov = self.float(x, "Observer.fov").unwrap_or(o.fov);
        }
        o
    }
}
