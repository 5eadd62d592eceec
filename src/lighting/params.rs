//! The material parameters the lighting models read, each defined once: its
//! scene-file key, what kind of value it takes, its range, its default and
//! a line of documentation (`docs/MODELS.md#parameters`).
//!
//! Scene-file validation, the lab's sliders, the CLI's help and the docs'
//! tables are all driven by [`Param::ALL`] and [`Param::spec`]; a lighting
//! model lists the ones it reads in its
//! [`Descriptor`](super::models::Descriptor), and may give one of them a
//! default of its own (Half-Lambert's `kd`).

use serde::Serialize;

/// A material parameter of an object (a scene-file `Object` key).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Param {
    /// Base colour Cb.
    BaseColour,
    /// Specular colour Cs.
    SpecColour,
    /// Ambient coefficient ka.
    Ka,
    /// Diffuse coefficient kd.
    Kd,
    /// Specular coefficient ks.
    Ks,
    /// Shininess exponent alpha.
    Alpha,
    /// Surface roughness (Oren-Nayar's σ, the microfacet models' width).
    Roughness,
    /// Minnaert's darkening exponent k.
    MinnaertK,
    /// Toon's number of diffuse bands.
    Bands,
    /// Gooch's cool colour.
    CoolColour,
    /// Gooch's warm colour.
    WarmColour,
}

/// What kind of value a parameter takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ParamKind {
    /// A number in `min..=max`.
    Number,
    /// An integer in `min..=max`.
    Integer,
    /// An [r, g, b] colour, each channel an integer 0..=255.
    Colour,
}

/// A parameter's default value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ParamValue {
    /// A number.
    Number(f32),
    /// An integer.
    Integer(u32),
    /// A colour.
    Colour([u8; 3]),
}

impl ParamValue {
    /// The number (an integer as a number; 0 for a colour).
    pub const fn number(self) -> f32 {
        match self {
            ParamValue::Number(x) => x,
            ParamValue::Integer(n) => n as f32,
            ParamValue::Colour(_) => 0.0,
        }
    }
}

/// Everything about one parameter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParamSpec {
    /// The scene-file key, e.g. `roughness`.
    pub key: &'static str,
    /// Its name in the prepared material the lighting models read
    /// ([`super::PreparedMaterial`]) and in explain's document, e.g. `base`
    /// for `base_colour`.
    #[serde(skip)]
    pub prepared: &'static str,
    /// What it is, in a few words, e.g. `specular coefficient`.
    #[serde(skip)]
    pub name: &'static str,
    /// The symbol the formulas use, e.g. `Cb` or `ka`.
    pub symbol: &'static str,
    /// The kind of value.
    pub kind: ParamKind,
    /// The least value (numbers and integers).
    pub min: f32,
    /// The greatest value (numbers and integers).
    pub max: f32,
    /// The default where the scene leaves the key out (a lighting model
    /// may give its own, see [`super::models::Descriptor::defaults`]).
    pub default: ParamValue,
    /// One line of documentation.
    pub doc: &'static str,
}

impl ParamSpec {
    /// The rule in words, as error messages state it, e.g. `0 ≤ ka ≤ 1`.
    pub fn rule(&self) -> String {
        match self.kind {
            ParamKind::Number => format!("{} ≤ {} ≤ {}", self.min, self.key, self.max),
            ParamKind::Integer => format!("{} ≤ {} ≤ {}, integer", self.min, self.key, self.max),
            ParamKind::Colour => "each channel an integer 0..=255".to_string(),
        }
    }
}

const fn number(
    key: &'static str,
    name: &'static str,
    symbol: &'static str,
    min: f32,
    max: f32,
    default: f32,
    doc: &'static str,
) -> ParamSpec {
    ParamSpec {
        key,
        prepared: key,
        name,
        symbol,
        kind: ParamKind::Number,
        min,
        max,
        default: ParamValue::Number(default),
        doc,
    }
}

const fn integer(
    key: &'static str,
    name: &'static str,
    min: u32,
    max: u32,
    default: u32,
    doc: &'static str,
) -> ParamSpec {
    ParamSpec {
        key,
        prepared: key,
        name,
        symbol: key,
        kind: ParamKind::Integer,
        min: min as f32,
        max: max as f32,
        default: ParamValue::Integer(default),
        doc,
    }
}

const fn colour(
    key: &'static str,
    prepared: &'static str,
    name: &'static str,
    symbol: &'static str,
    default: [u8; 3],
    doc: &'static str,
) -> ParamSpec {
    ParamSpec {
        key,
        prepared,
        name,
        symbol,
        kind: ParamKind::Colour,
        min: 0.0,
        max: 255.0,
        default: ParamValue::Colour(default),
        doc,
    }
}

const BASE_COLOUR: ParamSpec = colour(
    "base_colour",
    "base",
    "base colour Cb",
    "Cb",
    [255, 255, 255],
    "the surface's own colour, lit by the diffuse and ambient terms",
);
const SPEC_COLOUR: ParamSpec = colour(
    "spec_colour",
    "spec",
    "specular colour Cs",
    "Cs",
    [255, 255, 255],
    "the colour of highlights (the microfacet models' reflectance at normal incidence)",
);
const KA: ParamSpec = number(
    "ka",
    "ambient coefficient",
    "ka",
    0.0,
    1.0,
    0.1,
    "how much of each light's intensity lights the surface everywhere",
);
const KD: ParamSpec = number(
    "kd",
    "diffuse coefficient",
    "kd",
    0.5,
    1.0,
    1.0,
    "the share of light scattered diffusely (Half-Lambert: the wrap)",
);
const KS: ParamSpec = number(
    "ks",
    "specular coefficient",
    "ks",
    0.0,
    1.0,
    0.5,
    "the strength of the specular highlight",
);
const ALPHA: ParamSpec = integer(
    "alpha",
    "shininess exponent",
    0,
    1000,
    10,
    "the shininess exponent: higher is a smaller, sharper highlight",
);
const ROUGHNESS: ParamSpec = number(
    "roughness",
    "roughness",
    "roughness",
    0.0,
    1.0,
    0.5,
    "how rough the surface is: Oren-Nayar's σ in radians, the microfacet models' width",
);
const MINNAERT_K: ParamSpec = number(
    "minnaert_k",
    "Minnaert's exponent k",
    "k",
    0.0,
    2.0,
    0.8,
    "Minnaert's exponent: below 1 brightens the rim (velvet, the Moon), 1 is Lambert",
);
const BANDS: ParamSpec = integer(
    "bands",
    "Toon's number of bands",
    2,
    16,
    3,
    "Toon's number of flat diffuse bands",
);
const COOL_COLOUR: ParamSpec = colour(
    "cool_colour",
    "cool",
    "Gooch's cool colour",
    "cool",
    [0, 0, 102],
    "Gooch's colour for surfaces facing away from the light",
);
const WARM_COLOUR: ParamSpec = colour(
    "warm_colour",
    "warm",
    "Gooch's warm colour",
    "warm",
    [102, 102, 0],
    "Gooch's colour for surfaces facing the light",
);

impl Param {
    /// How many parameters there are.
    pub const COUNT: usize = 11;

    /// Every parameter, in the order docs and the lab list them.
    pub const ALL: [Param; Param::COUNT] = [
        Param::BaseColour,
        Param::SpecColour,
        Param::Ka,
        Param::Kd,
        Param::Ks,
        Param::Alpha,
        Param::Roughness,
        Param::MinnaertK,
        Param::Bands,
        Param::CoolColour,
        Param::WarmColour,
    ];

    /// Its place in [`Param::ALL`] (the enum lists them in that order).
    #[inline(always)]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Its definition.
    pub const fn spec(self) -> &'static ParamSpec {
        match self {
            Param::BaseColour => &BASE_COLOUR,
            Param::SpecColour => &SPEC_COLOUR,
            Param::Ka => &KA,
            Param::Kd => &KD,
            Param::Ks => &KS,
            Param::Alpha => &ALPHA,
            Param::Roughness => &ROUGHNESS,
            Param::MinnaertK => &MINNAERT_K,
            Param::Bands => &BANDS,
            Param::CoolColour => &COOL_COLOUR,
            Param::WarmColour => &WARM_COLOUR,
        }
    }

    /// Its scene-file key.
    pub const fn key(self) -> &'static str {
        self.spec().key
    }

    /// The parameter whose scene-file key is `key` (exactly, lower case).
    pub fn from_key(key: &str) -> Option<Param> {
        Param::ALL.into_iter().find(|p| p.key() == key)
    }

    /// Its default number (0 for colours).
    pub const fn default_number(self) -> f32 {
        self.spec().default.number()
    }

    /// Its default integer (0 for others).
    pub const fn default_integer(self) -> u32 {
        match self.spec().default {
            ParamValue::Integer(n) => n,
            ParamValue::Number(_) | ParamValue::Colour(_) => 0,
        }
    }

    /// Its default colour (black for numbers).
    pub const fn default_colour(self) -> [u8; 3] {
        match self.spec().default {
            ParamValue::Number(_) | ParamValue::Integer(_) => [0, 0, 0],
            ParamValue::Colour(c) => c,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_parameter_indexes_its_place_in_the_list() {
        for (i, p) in Param::ALL.into_iter().enumerate() {
            assert_eq!(p.index(), i, "{p:?}");
        }
    }
}
