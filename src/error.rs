//! Errors as values: every rejected input becomes one or more [`Problem`]s,
//! each with a stable [`ErrorCode`] (docs/SCENE_FORMAT.md#error-codes), the place it was found and the
//! rule it broke. An [`Error`] carries all problems found in one run.

use serde::Serialize;
use std::fmt;

macro_rules! error_codes {
    ($($variant:ident => $name:literal),* $(,)?) => {
        /// The stable error codes: those of the scene format
        /// (docs/SCENE_FORMAT.md#error-codes), with INVALID_FALLOFF and INVALID_OPTION added, then
        /// those of model files (docs/MODEL_FILES.md#errors), then those of the lab's HTTP
        /// answers.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
        pub enum ErrorCode {
            $(
                #[doc = $name]
                #[serde(rename = $name)]
                $variant,
            )*
        }

        impl ErrorCode {
            /// Every code, in the order the docs list them (the added ones beside their kin).
            pub const ALL: &'static [ErrorCode] = &[$(ErrorCode::$variant),*];

            /// The code as written in messages, e.g. `PARSE_ERROR`.
            pub fn as_str(self) -> &'static str {
                match self {
                    $(ErrorCode::$variant => $name,)*
                }
            }
        }
    };
}

error_codes! {
    InvalidFileName => "INVALID_FILE_NAME",
    InvalidFileType => "INVALID_FILE_TYPE",
    FileEmpty => "FILE_EMPTY",
    ParseError => "PARSE_ERROR",
    TypeMismatch => "TYPE_MISMATCH",
    UnknownField => "UNKNOWN_FIELD",
    MissingField => "MISSING_FIELD",
    InvalidR => "INVALID_R",
    InvalidG => "INVALID_G",
    InvalidB => "INVALID_B",
    CoefficientTooLow => "COEFFICIENT_TOO_LOW",
    CoefficientTooHigh => "COEFFICIENT_TOO_HIGH",
    HeightTooSmall => "HEIGHT_TOO_SMALL",
    HeightTooLarge => "HEIGHT_TOO_LARGE",
    WidthTooSmall => "WIDTH_TOO_SMALL",
    WidthTooLarge => "WIDTH_TOO_LARGE",
    DepthTooSmall => "DEPTH_TOO_SMALL",
    DepthTooLarge => "DEPTH_TOO_LARGE",
    InvalidObjectPosition => "INVALID_OBJECT_POSITION",
    InvalidLightPosition => "INVALID_LIGHT_POSITION",
    InvalidObsvPosition => "INVALID_OBSV_POSITION",
    OverlappingPositions => "OVERLAPPING_POSITIONS",
    InvalidShape => "INVALID_SHAPE",
    InvalidLightType => "INVALID_LIGHT_TYPE",
    InvalidFalloff => "INVALID_FALLOFF",
    InvalidNormals => "INVALID_NORMALS",
    InvalidShadingModel => "INVALID_SHADING_MODEL",
    InvalidLightingModel => "INVALID_LIGHTING_MODEL",
    InvalidDirection => "INVALID_DIRECTION",
    SamePoints => "SAME_POINTS",
    InvalidMesh => "INVALID_MESH",
    PolygonShapesMismatch => "POLYGON_SHAPES_MISMATCH",
    TooFewPoints => "TOO_FEW_POINTS",
    TooManyPoints => "TOO_MANY_POINTS",
    TooManyEntries => "TOO_MANY_ENTRIES",
    ImageTooLarge => "IMAGE_TOO_LARGE",
    NoDataToWrite => "NO_DATA_TO_WRITE",
    InvalidOption => "INVALID_OPTION",
    ModelParseError => "MODEL_PARSE_ERROR",
    ModelParameterError => "MODEL_PARAMETER_ERROR",
    ModelEntryError => "MODEL_ENTRY_ERROR",
    ModelTypeError => "MODEL_TYPE_ERROR",
    ModelTooLarge => "MODEL_TOO_LARGE",
    NotFound => "NOT_FOUND",
    MethodNotAllowed => "METHOD_NOT_ALLOWED",
    BodyTooLarge => "BODY_TOO_LARGE",
    HeadTooLarge => "HEAD_TOO_LARGE",
    ForbiddenHost => "FORBIDDEN_HOST",
    Busy => "BUSY",
    Internal => "INTERNAL",
}

impl fmt::Display for ErrorCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One thing wrong with an input: what, where, and which rule it broke.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Problem {
    /// The stable code.
    pub code: ErrorCode,
    /// The file the input came from, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// 1-based line, where known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<usize>,
    /// 1-based column, where known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub column: Option<usize>,
    /// The field path, e.g. `Object[0].base_colour`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    /// The offending value as written (or a short rendering of it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub value: Option<String>,
    /// The rule that was broken, in words (e.g. `0 < Height ≤ 100`).
    pub rule: String,
    /// The offending source line, for parse errors.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub snippet: Option<String>,
}

impl Problem {
    /// A problem with a code and a rule; add the rest with the builder methods.
    pub fn new(code: ErrorCode, rule: impl Into<String>) -> Self {
        Problem {
            code,
            file: None,
            line: None,
            column: None,
            field: None,
            value: None,
            rule: rule.into(),
            snippet: None,
        }
    }

    /// Sets the field path.
    pub fn field(mut self, field: impl Into<String>) -> Self {
        self.field = Some(field.into());
        self
    }

    /// Sets the offending value.
    pub fn value(mut self, value: impl Into<String>) -> Self {
        self.value = Some(value.into());
        self
    }

    /// Sets the file name.
    pub fn file(mut self, file: impl Into<String>) -> Self {
        self.file = Some(file.into());
        self
    }

    /// Sets the 1-based line and column.
    pub fn at(mut self, line: usize, column: usize) -> Self {
        self.line = Some(line);
        self.column = Some(column);
        self
    }
}

impl fmt::Display for Problem {
    /// `CODE file:line:col field = value: rule`, leaving out what is unknown.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.code)?;
        let mut place = String::new();
        if let Some(file) = &self.file {
            place.push_str(file);
        }
        if let (Some(l), Some(c)) = (self.line, self.column) {
            if !place.is_empty() {
                place.push(':');
            }
            place.push_str(&format!("{l}:{c}"));
        }
        if !place.is_empty() {
            write!(f, " {place}")?;
        }
        if let Some(field) = &self.field {
            write!(f, " {field}")?;
        }
        if let Some(value) = &self.value {
            write!(f, " = {value}")?;
        }
        write!(f, ": {}", self.rule)?;
        if let Some(snippet) = &self.snippet {
            write!(f, "\n    | {snippet}")?;
        }
        Ok(())
    }
}

/// The error type of lightlab: one or more problems, all found in one run.
#[derive(Debug, Clone, PartialEq, Serialize, thiserror::Error)]
pub struct Error {
    /// Every problem found, in the order found. Never empty.
    pub problems: Vec<Problem>,
}

impl Error {
    /// An error of a single problem.
    pub fn one(problem: Problem) -> Self {
        Error {
            problems: vec![problem],
        }
    }

    /// Shorthand for a single problem with a code and rule.
    pub fn new(code: ErrorCode, rule: impl Into<String>) -> Self {
        Error::one(Problem::new(code, rule))
    }

    /// The code of the first problem.
    pub fn code(&self) -> ErrorCode {
        self.problems[0].code
    }

    /// Whether any problem has `code`.
    pub fn has(&self, code: ErrorCode) -> bool {
        self.problems.iter().any(|p| p.code == code)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

impl From<Problem> for Error {
    fn from(p: Problem) -> Self {
        Error::one(p)
    }
}

/// Result with lightlab's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
