//! The keys of a scene file and how written keys are matched to them:
//! case-insensitively, each at most once, an unknown key reported with a
//! "did you mean" hint.

use std::collections::HashMap;

use jsonc_parser::ast::{self, ObjectPropName, Value};
use jsonc_parser::common::Ranged;

use super::names;
use super::paths::join;
use super::problems::Ctx;
use super::source::shorten;
use crate::error::{ErrorCode, Problem};
use crate::lighting::Param;

/// The top-level keys, as docs/SCENE_FORMAT.md spells them.
pub const TOP_KEYS: &[&str] = &[
    "Height",
    "Width",
    "Depth",
    "LightingModel",
    "ShadingModel",
    "Room",
    "Object",
    "LightSource",
    "Observer",
];
/// The keys of an object.
pub const OBJECT_KEYS: &[&str] = &object_keys();

/// An object's keys: its shape and place, every material parameter
/// ([`Param::ALL`]), the tessellation's `detail` and the `normals` rule.
const fn object_keys() -> [&'static str; Param::ALL.len() + 5] {
    let mut keys = [""; Param::ALL.len() + 5];
    keys[0] = "type";
    keys[1] = "position";
    keys[2] = "size";
    let mut i = 0;
    while i < Param::ALL.len() {
        keys[3 + i] = Param::ALL[i].key();
        i += 1;
    }
    keys[Param::ALL.len() + 3] = "detail";
    keys[Param::ALL.len() + 4] = "normals";
    keys
}
/// The keys of a light.
pub const LIGHT_KEYS: &[&str] = &[
    "type",
    "position",
    "direction",
    "light_colour",
    "intensity",
    "angle",
    "falloff",
];
/// The keys of the observer.
pub const OBSERVER_KEYS: &[&str] = &["position", "direction", "fov"];

/// The top-level keys that are asked for (or need `--defaults`) when missing.
pub const ASKED_KEYS: &[&str] = &["Height", "Width", "Depth", "ShadingModel", "LightingModel"];

/// The values of the known keys of one JSON object, by key.
pub(super) type Fields<'b, 'a> = HashMap<&'static str, &'b Value<'a>>;

impl Ctx<'_> {
    /// The known keys of `obj`, matched case-insensitively; unknown and
    /// repeated keys are reported as UNKNOWN_FIELD.
    pub(super) fn fields<'b, 'a>(
        &mut self,
        obj: &'b ast::Object<'a>,
        prefix: &str,
        known: &[&'static str],
    ) -> Fields<'b, 'a> {
        let mut out: Fields<'b, 'a> = HashMap::new();
        let mut first: HashMap<&'static str, usize> = HashMap::new();
        for prop in &obj.properties {
            let name = match &prop.name {
                ObjectPropName::String(s) => s.value.as_ref(),
                ObjectPropName::Word(w) => w.value,
            };
            let at = prop.name.range();
            match known.iter().find(|k| k.eq_ignore_ascii_case(name)) {
                Some(&key) => {
                    let path = join(prefix, key);
                    if let Some(&prev) = first.get(key) {
                        let (line, col) = self.loc(prev);
                        let written = shorten(name, 80);
                        let what = if name == key {
                            format!("`{key}`")
                        } else {
                            format!("`{written}` (keys match case-insensitively, so `{key}`)")
                        };
                        let p = Problem::new(
                            ErrorCode::UnknownField,
                            format!(
                                "duplicate key: {what} is already given at line {line}, column {col}; give each key once"
                            ),
                        )
                        .field(path)
                        .value(self.src(prop.value.range()));
                        self.push(p, Some(at.start));
                    } else {
                        first.insert(key, at.start);
                        self.sites.insert(path, prop.value.range());
                        out.insert(key, &prop.value);
                    }
                }
                None => {
                    let hint = names::hint(name, known);
                    let rule = if hint.is_empty() {
                        format!("unknown key; the keys here are {}", known.join(", "))
                    } else {
                        format!("unknown key{hint}")
                    };
                    let p = Problem::new(ErrorCode::UnknownField, rule)
                        .field(join(prefix, &shorten(name, 80)))
                        .value(self.src(prop.value.range()));
                    self.push(p, Some(at.start));
                }
            }
        }
        out
    }
}
