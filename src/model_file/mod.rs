//! Model files: a lighting model written by a learner, in GLSL
//! (`docs/MODEL_FILES.md`).
//!
//! Two formats, one parsed representation ([`ModelFile`]):
//!
//! - **BRDF Explorer's `.brdf`** ([`ModelKind::Brdf`]), as that program
//!   reads it: the first line `analytic`, a `::begin parameters` block and
//!   a `::begin shader` block of GLSL defining
//!   `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`;
//! - **lightlab's own** ([`ModelKind::Terms`]): the first line
//!   `lightlab model`, a `::begin model` block (name, summary), a
//!   `::begin parameters` block with ranges and docs, and a
//!   `::begin shader` block defining any of `vec3 ambient_term(Local x)`,
//!   `vec3 diffuse_term(Local x)` and `vec3 specular_term(Local x)`, the
//!   functions of `lightlab export`'s shaders.
//!
//! Loading wraps the learner's shader text, verbatim, into a generated
//! `#version 450` fragment shader ([`ModelFile::shader`]), parses it with
//! naga's GLSL front end and validates it with naga's validator. The
//! result is a validated [`naga::Module`] with its
//! [`naga::valid::ModuleInfo`] and the handles of the functions lightlab
//! calls ([`Entries`]); every error is reported at the learner's
//! `FILE:LINE:COLUMN` ([`ModelFile::position`] maps any naga [`Span`] of
//! the generated shader back).
//!
//! # The parameters in the generated shader
//!
//! Each parameter is a global variable of the generated shader in naga's
//! `Private` address space, with no initialiser: whoever runs the module
//! fills it in per run ([`ModelFile::slots`] gives each parameter's
//! global, in the order of [`ModelFile::params`]). A `bool` parameter is a
//! `bool`, a colour a `vec3` (each channel 0..1), an `int` an `int`, a
//! `float` a `float`.
//!
//! - In a `.brdf` file each parameter is a global of its own name (BRDF
//!   Explorer makes them uniforms of their own names; naga accepts no
//!   `bool` in a uniform block, so lightlab makes them plain globals):
//!   `float n;`, `bool divide_by_NdotL;`, `vec3 tint;`.
//! - In lightlab's format they are the members of one global
//!   `Material material;` (struct `Material`, members in the order
//!   declared), read as `material.NAME` as in `lightlab export`'s shaders;
//!   a file with no parameters has no `material`.
//!
//! # Positions
//!
//! The generated shader is the prelude, then the shader block's lines
//! (one generated line per file line, each verbatim; in a `.brdf` file a
//! line starting with `#` is a comment, as BRDF Explorer reads it, and
//! becomes an empty line), then the epilogue. [`SourceMap`] records where
//! the learner's lines are, so a span maps to the file's line and column
//! (1-based, columns counting characters).

mod compile;
mod format;
mod glsl_names;
mod params;
mod show;

use std::path::{Path, PathBuf};

use naga::{Function, GlobalVariable, Handle, Span};

use crate::error::{ErrorCode, Result};

pub use compile::{MAX_ARRAY_COMPONENTS, MAX_EXPRESSIONS, MAX_FUNCTIONS};
pub use params::MAX_PARAMS;
pub use show::builtin_source;

/// The largest model file read, in bytes.
pub const MAX_BYTES: usize = 64 * 1024;

/// Model files for [`crate::io::read_text`].
const MODEL_FILE: crate::io::TextFile = crate::io::TextFile {
    max_bytes: MAX_BYTES,
    what: "a model file",
    content: "text",
};

/// Which format a model file is written in, and so what it computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ModelKind {
    /// BRDF Explorer's `.brdf`: one function `BRDF(L, V, N, X, Y)` = f,
    /// lit as c = π · f · (N·L)⁺ · i ⊙ Cl (`docs/MODELS.md`), no ambient
    /// term.
    Brdf,
    /// lightlab's own: the three term functions of `lightlab export`.
    Terms,
}

impl ModelKind {
    /// Its name in summaries, e.g. `BRDF Explorer .brdf`.
    pub fn title(self) -> &'static str {
        match self {
            ModelKind::Brdf => "BRDF Explorer .brdf",
            ModelKind::Terms => "lightlab model",
        }
    }
}

/// The type of a model parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ParamType {
    /// A `float` in MIN..=MAX.
    Float,
    /// An `int` in MIN..=MAX.
    Int,
    /// A `bool`.
    Bool,
    /// A colour, a `vec3` of channels 0..1 (written 0..255 in lightlab's
    /// format and in scenes, 0..1 in `.brdf` files).
    Colour,
}

impl ParamType {
    /// Its GLSL type.
    pub fn glsl(self) -> &'static str {
        match self {
            ParamType::Float => "float",
            ParamType::Int => "int",
            ParamType::Bool => "bool",
            ParamType::Colour => "vec3",
        }
    }

    /// The word that declares it in lightlab's format.
    pub fn word(self) -> &'static str {
        match self {
            ParamType::Float => "float",
            ParamType::Int => "int",
            ParamType::Bool => "bool",
            ParamType::Colour => "colour",
        }
    }
}

/// A parameter's value, in the shader's units.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(untagged)]
pub enum ModelValue {
    /// A `float`.
    Float(f32),
    /// An `int`.
    Int(i32),
    /// A `bool`.
    Bool(bool),
    /// A colour, each channel 0..1.
    Colour([f32; 3]),
}

/// One declared parameter.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ModelParam {
    /// Its name: a GLSL identifier, the key a scene's `"parameters"` uses.
    pub name: String,
    /// Its type.
    pub ty: ParamType,
    /// The least value (floats and ints; 0 for bools and colours).
    pub min: f64,
    /// The greatest value (floats and ints; 1 for bools, 1 per channel for
    /// colours).
    pub max: f64,
    /// Its default.
    pub default: ModelValue,
    /// One line of documentation (may be empty; `.brdf` files have none).
    pub doc: String,
    /// The 1-based line of its declaration.
    pub line: usize,
}

impl ModelParam {
    /// The rule in words, as error messages state it, e.g. `0 ≤ alphaG ≤ 1`.
    pub fn rule(&self) -> String {
        match self.ty {
            ParamType::Float => format!("{} ≤ {} ≤ {}", self.min, self.name, self.max),
            ParamType::Int => format!("{} ≤ {} ≤ {}, integer", self.min, self.name, self.max),
            ParamType::Bool => format!("{} is true or false", self.name),
            ParamType::Colour => format!("{}: each channel an integer 0..=255", self.name),
        }
    }

    /// Whether the number `v` breaks the parameter's range: the code
    /// (COEFFICIENT_TOO_LOW or COEFFICIENT_TOO_HIGH) if it does. Not a
    /// number (NaN) counts as too high, as an infinite value does.
    pub fn range_code(&self, v: f64) -> Option<ErrorCode> {
        if v < self.min {
            Some(ErrorCode::CoefficientTooLow)
        } else if v > self.max || v.is_nan() {
            Some(ErrorCode::CoefficientTooHigh)
        } else {
            None
        }
    }
}

/// Where a parameter lives in the generated shader's module.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParamSlot {
    /// The global variable (`Private`, no initialiser).
    pub global: Handle<GlobalVariable>,
    /// The member of the global's struct (`material`'s), or `None` where
    /// the global is the parameter itself (`.brdf` files).
    pub member: Option<u32>,
}

/// The functions lightlab calls, as handles into [`ModelFile::module`]'s
/// functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Entries {
    /// `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`.
    Brdf(Handle<Function>),
    /// `vec3 ambient_term(Local x)` and its kin, each where defined (at
    /// least one is); a term not defined is 0.
    Terms {
        /// `ambient_term`.
        ambient: Option<Handle<Function>>,
        /// `diffuse_term`.
        diffuse: Option<Handle<Function>>,
        /// `specular_term`.
        specular: Option<Handle<Function>>,
    },
}

impl Entries {
    /// Each defined function with its name, in the order above.
    pub fn named(&self) -> Vec<(&'static str, Handle<Function>)> {
        match *self {
            Entries::Brdf(h) => vec![("BRDF", h)],
            Entries::Terms {
                ambient,
                diffuse,
                specular,
            } => [
                ("ambient_term", ambient),
                ("diffuse_term", diffuse),
                ("specular_term", specular),
            ]
            .into_iter()
            .filter_map(|(n, h)| h.map(|h| (n, h)))
            .collect(),
        }
    }
}

/// A 1-based line and column (columns count characters) in the learner's
/// file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
pub struct Position {
    /// The line.
    pub line: usize,
    /// The column.
    pub column: usize,
}

/// Where the learner's shader text lies in the generated shader.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SourceMap {
    /// The byte offset in the generated shader where the learner's first
    /// shader line starts.
    pub start: usize,
    /// The byte offset just past the learner's last shader line.
    pub end: usize,
    /// The file's line of the first shader line (the one after
    /// `::begin shader`).
    pub first_line: usize,
    /// The file's line of `::begin shader`.
    pub begin_line: usize,
    /// The file's line of `::end shader`.
    pub end_line: usize,
}

impl SourceMap {
    /// The file position of byte `offset` of `generated`, or `None` where
    /// the offset lies in lightlab's prelude or epilogue.
    pub fn position(&self, generated: &str, offset: usize) -> Option<Position> {
        if offset < self.start || offset > self.end || offset > generated.len() {
            return None;
        }
        let before = generated.get(self.start..offset)?;
        let line = self.first_line + before.matches('\n').count();
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        Some(Position { line, column })
    }

    /// The file position of a span's start: in the learner's text where it
    /// lies there; the `::begin shader` line where it lies in the prelude,
    /// the `::end shader` line where it lies past the learner's text (an
    /// unfinished function); `None` for a span with no place.
    pub fn span_position(&self, generated: &str, span: Span) -> Option<Position> {
        let range = span.to_range()?;
        if let Some(p) = self.position(generated, range.start) {
            return Some(p);
        }
        let line = if range.start < self.start {
            self.begin_line
        } else {
            self.end_line
        };
        Some(Position { line, column: 1 })
    }
}

/// A remark on a file that loads: something of it lightlab ignores.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct Note {
    /// The 1-based line it is about.
    pub line: usize,
    /// What is ignored, and why.
    pub message: String,
}

/// A loaded, validated model file.
#[derive(Debug, Clone)]
pub struct ModelFile {
    /// Its name: the `name` of lightlab's format, a `.brdf` file's stem.
    pub name: String,
    /// One line on what it models: the `summary` of lightlab's format, a
    /// `.brdf` file's first comment line (may be empty).
    pub summary: String,
    /// Its format.
    pub kind: ModelKind,
    /// Its parameters, in the order declared.
    pub params: Vec<ModelParam>,
    /// The path it was read from, as given (messages show it).
    pub path: PathBuf,
    /// The learner's text, the whole file.
    pub source: String,
    /// The generated `#version 450` fragment shader.
    pub shader: String,
    /// Where the learner's shader lines are in [`ModelFile::shader`].
    pub source_map: SourceMap,
    /// The generated shader as naga IR, validated.
    pub module: naga::Module,
    /// The validator's analysis of [`ModelFile::module`].
    pub info: naga::valid::ModuleInfo,
    /// The functions lightlab calls.
    pub entries: Entries,
    /// Each parameter's global, in the order of [`ModelFile::params`].
    pub slots: Vec<ParamSlot>,
    /// What lightlab ignores in the file (BRDF Explorer's `isFunc` block,
    /// sections it does not know).
    pub notes: Vec<Note>,
}

impl ModelFile {
    /// Reads and loads the model file at `path`.
    ///
    /// - a path that does not exist or cannot be read: INVALID_FILE_NAME;
    /// - a directory, binary data, text that is not UTF-8 or a file over
    ///   [`MAX_BYTES`]: INVALID_FILE_TYPE; an empty file: FILE_EMPTY;
    /// - otherwise the problems of [`ModelFile::parse`].
    pub fn load(path: impl AsRef<Path>) -> Result<ModelFile> {
        let path = path.as_ref();
        let text = crate::io::read_text(path, &MODEL_FILE)?;
        ModelFile::parse(&text, path)
    }

    /// Loads a model file's text; `path` names it in messages (and gives a
    /// `.brdf` file its name). Every problem names the file, line and
    /// column: MODEL_PARSE_ERROR (the format, GLSL syntax),
    /// MODEL_PARAMETER_ERROR (a parameter line), MODEL_ENTRY_ERROR (a
    /// missing or mistyped `BRDF` or term function), MODEL_TYPE_ERROR
    /// (naga's validation), MODEL_TOO_LARGE (the bounds: [`MAX_PARAMS`],
    /// [`MAX_FUNCTIONS`], [`MAX_EXPRESSIONS`], [`MAX_ARRAY_COMPONENTS`]).
    pub fn parse(text: &str, path: impl AsRef<Path>) -> Result<ModelFile> {
        let path = path.as_ref();
        let file = format::parse(text, path)?;
        compile::compile(file, text, path)
    }

    /// The parameter named `name` (exactly).
    pub fn param(&self, name: &str) -> Option<&ModelParam> {
        self.params.iter().find(|p| p.name == name)
    }

    /// Every parameter's name, for "did you mean" hints.
    pub fn param_names(&self) -> Vec<&str> {
        self.params.iter().map(|p| p.name.as_str()).collect()
    }

    /// The learner's file position of a span of [`ModelFile::shader`] (as
    /// [`SourceMap::span_position`]).
    pub fn position(&self, span: Span) -> Option<Position> {
        self.source_map.span_position(&self.shader, span)
    }

    /// `FILE:LINE:COLUMN` of a span, for messages (`FILE` alone where the
    /// span has no place).
    pub fn place(&self, span: Span) -> String {
        match self.position(span) {
            Some(p) => format!("{}:{}:{}", self.path.display(), p.line, p.column),
            None => self.path.display().to_string(),
        }
    }
}
