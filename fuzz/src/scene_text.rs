//! Structure-aware scene files: a tree of the format's own keys and names,
//! numbers near and past the rules' bounds, written out with the format's
//! freedoms (any key case, comments, trailing commas) and its pitfalls
//! (duplicate keys, wrong types, deep nesting).

use std::fmt::Write;
use std::sync::OnceLock;

use arbitrary::Arbitrary;
use lightlab::geometry::Shape;
use lightlab::io::{self, LIGHT_KEYS, OBJECT_KEYS, OBSERVER_KEYS, TOP_KEYS};
use lightlab::lighting::LightingModel;
use lightlab::scene::ShadingModel;

/// Near misses of the format's names: a typo, a separator and case the
/// reader forgives, an empty name.
const NEAR_MISSES: &[&str] = &["sphre", "spot", "BLINN_PHONG", " half lambert ", "Diffuse", ""];

/// Names the format knows, taken from the library's own lists so that a
/// model, shape or light type added there is fuzzed too: shapes, light
/// types, falloffs, normal rules, shading models, every lighting model's
/// names and aliases (and its lower-case key), then [`NEAR_MISSES`].
fn names() -> &'static [&'static str] {
    static NAMES: OnceLock<Vec<&'static str>> = OnceLock::new();
    NAMES.get_or_init(|| {
        let mut names: Vec<&'static str> = Vec::new();
        names.extend(Shape::ALL.map(Shape::name));
        names.extend(io::names::LIGHT_TYPE_NAMES);
        names.extend(io::names::FALLOFF_NAMES);
        names.extend(io::names::NORMALS_NAMES);
        names.extend(ShadingModel::ALL.map(ShadingModel::title));
        names.extend(LightingModel::names());
        names.extend(LightingModel::ALL.map(LightingModel::name));
        names.extend(NEAR_MISSES);
        names
    })
}

/// Numbers written as text: the rules' bounds and the JSON grammar's edges.
const NUMBER_TEXTS: &[&str] = &[
    "0",
    "-0",
    "1",
    "0.5",
    "100",
    "100.0000001",
    "1e400",
    "-1e400",
    "1e-400",
    "255",
    "256",
    "-1",
    "1000",
    "1400",
    "1401",
    "176",
    "400",
    "89.999",
    "90",
    "180",
    "3",
    "2",
    "4294967296",
    "18446744073709551616",
    "0.1e1",
    "1E2",
    "NaN",
    "Infinity",
    "01",
    ".5",
    "1.",
    "+1",
];

/// A key: one of the format's (in a chosen case) or any text.
#[derive(Debug, Arbitrary)]
pub enum Key {
    Top(u8, Case),
    Object(u8, Case),
    Light(u8, Case),
    Observer(u8, Case),
    Other(String),
}

/// How a known key is spelled.
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum Case {
    AsIs,
    Lower,
    Upper,
}

/// A JSON-ish value.
#[derive(Debug, Arbitrary)]
pub enum Node {
    Null,
    Bool(bool),
    Int(i64),
    Small(i8),
    Float(f64),
    Number(u8),
    Name(u8),
    Text(String),
    Triple([Num; 3]),
    Colour([u8; 3]),
    Array(Vec<Node>),
    Object(Vec<(Key, Node)>),
    /// An array of objects: how `Object` and `LightSource` are written.
    Entities(Vec<Vec<(Key, Node)>>),
    /// Nothing where a value belongs (`"key": ,`).
    Empty,
    /// Arrays nested this deep around a value.
    Deep(u8, Box<Node>),
}

/// A number in a triple.
#[derive(Debug, Clone, Copy, Arbitrary)]
pub enum Num {
    Int(i16),
    Float(f32),
    Text(u8),
}

/// A whole file: top-level entries and how to write them.
#[derive(Debug, Arbitrary)]
pub struct SceneText {
    pub entries: Vec<(Key, Node)>,
    pub comments: bool,
    pub trailing_commas: bool,
    pub bom: bool,
}

impl SceneText {
    /// The file's text.
    pub fn text(&self) -> String {
        let mut w = Writer {
            out: String::new(),
            comments: self.comments,
            trailing: self.trailing_commas,
        };
        if self.bom {
            w.out.push('\u{feff}');
        }
        if self.comments {
            w.out.push_str("// a scene\n");
        }
        w.object(&self.entries);
        w.out.push('\n');
        w.out
    }
}

struct Writer {
    out: String,
    comments: bool,
    trailing: bool,
}

fn pick<'a>(table: &[&'a str], i: u8) -> &'a str {
    table[usize::from(i) % table.len()]
}

impl Writer {
    fn string(&mut self, s: &str) {
        // serde_json writes any text as a valid JSON string.
        self.out
            .push_str(&serde_json::to_string(s).expect("a string serialises"));
    }

    fn key(&mut self, key: &Key) {
        let (table, i, case) = match key {
            Key::Top(i, c) => (TOP_KEYS, *i, *c),
            Key::Object(i, c) => (OBJECT_KEYS, *i, *c),
            Key::Light(i, c) => (LIGHT_KEYS, *i, *c),
            Key::Observer(i, c) => (OBSERVER_KEYS, *i, *c),
            Key::Other(s) => return self.string(s),
        };
        let k = pick(table, i);
        let k = match case {
            Case::AsIs => k.to_string(),
            Case::Lower => k.to_lowercase(),
            Case::Upper => k.to_uppercase(),
        };
        self.string(&k);
    }

    fn num(&mut self, n: Num) {
        match n {
            Num::Int(i) => write!(self.out, "{i}").expect("writing to a String"),
            Num::Float(f) if f.is_finite() => {
                write!(self.out, "{f:?}").expect("writing to a String")
            }
            Num::Float(_) => self.out.push_str("1e39"),
            Num::Text(i) => self.out.push_str(pick(NUMBER_TEXTS, i)),
        }
    }

    fn sep(&mut self, first: &mut bool) {
        if !*first {
            self.out.push(',');
        }
        *first = false;
    }

    fn close(&mut self, any: bool, bracket: char) {
        if any && self.trailing {
            self.out.push(',');
        }
        if self.comments {
            self.out.push_str(" /* end */ ");
        }
        self.out.push(bracket);
    }

    fn object(&mut self, entries: &[(Key, Node)]) {
        self.out.push('{');
        let mut first = true;
        for (k, v) in entries {
            self.sep(&mut first);
            self.out.push('\n');
            self.key(k);
            self.out.push_str(": ");
            self.node(v);
        }
        self.close(!entries.is_empty(), '}');
    }

    fn node(&mut self, node: &Node) {
        match node {
            Node::Null => self.out.push_str("null"),
            Node::Bool(b) => write!(self.out, "{b}").expect("writing to a String"),
            Node::Int(i) => write!(self.out, "{i}").expect("writing to a String"),
            Node::Small(i) => write!(self.out, "{i}").expect("writing to a String"),
            Node::Float(f) if f.is_finite() => {
                write!(self.out, "{f:?}").expect("writing to a String")
            }
            Node::Float(_) => self.out.push_str("-1e309"),
            Node::Number(i) => self.out.push_str(pick(NUMBER_TEXTS, *i)),
            Node::Name(i) => {
                let name = pick(names(), *i);
                self.string(name);
            }
            Node::Text(s) => self.string(s),
            Node::Triple(t) => {
                self.out.push('[');
                for (i, n) in t.iter().enumerate() {
                    if i > 0 {
                        self.out.push_str(", ");
                    }
                    self.num(*n);
                }
                self.close(true, ']');
            }
            Node::Colour(c) => {
                write!(self.out, "[{}, {}, {}]", c[0], c[1], c[2]).expect("writing to a String")
            }
            Node::Array(items) => {
                self.out.push('[');
                let mut first = true;
                for item in items {
                    self.sep(&mut first);
                    self.node(item);
                }
                self.close(!items.is_empty(), ']');
            }
            Node::Object(entries) => self.object(entries),
            Node::Entities(list) => {
                self.out.push('[');
                let mut first = true;
                for entries in list {
                    self.sep(&mut first);
                    if self.comments {
                        self.out.push_str("\n// next\n");
                    }
                    self.object(entries);
                }
                self.close(!list.is_empty(), ']');
            }
            Node::Empty => {}
            Node::Deep(n, inner) => {
                let n = usize::from(*n);
                self.out.push_str(&"[".repeat(n));
                self.node(inner);
                self.out.push_str(&"]".repeat(n));
            }
        }
    }
}
