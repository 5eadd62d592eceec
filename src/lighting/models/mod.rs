//! The lighting models, one file each (`docs/MODELS.md`).
//!
//! A model is a type implementing `Model`: its [`Descriptor`] (names,
//! parameters, the formulas `explain` prints) and its term math, written
//! once over lanes of any backend so that the renderer's lanes and the
//! scalar evaluations (`explain`, vertex lighting, plots) run the same
//! operations. The terms put each quantity they compute on the way into a
//! record (`Record`): nothing in the renderer, `explain`'s list of
//! quantities at one point, so the numbers explained are the ones the
//! terms computed. The list at the bottom of this file is the one place the
//! models are enumerated: it makes the [`LightingModel`] enum, its
//! [`LightingModel::ALL`] list and the exhaustive dispatch
//! `with_model!`. Everything else — scene-file names, the CLI,
//! the renderer, `explain`, `compare`, `lobe`, the lab and the docs' tables
//! — is driven from it.
//!
//! Adding a model is a new file here and one line in that list.

mod base;
mod microfacet;
mod record;
mod steps;

pub(crate) use record::{Record, Unrecorded};
pub(crate) use steps::Worked;
pub use steps::{num, rgb, Quantity, Step, Steps};

use glam::Vec3;
use serde::Serialize;

use super::params::Param;
use super::shader::ShaderTerms;
use super::terms::{Local, TermConstants, Terms};
use super::PreparedMaterial;
use crate::lanes::Backend;
use crate::spelling::fold;

/// How a model's terms read, as `explain` prints them (each term includes
/// i and ⊙ Cl); `None` where the model has no such term.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Formulas {
    /// The ambient term of a non-ambient light.
    pub ambient: Option<&'static str>,
    /// The diffuse term.
    pub diffuse: Option<&'static str>,
    /// The specular term.
    pub specular: Option<&'static str>,
}

/// Everything about a lighting model but its math.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Descriptor {
    /// The scene-file name, e.g. `Blinn-Phong` (also its display name).
    pub title: &'static str,
    /// The lower-case hyphenated name, e.g. `blinn-phong`: the name in JSON
    /// documents and bench rows, and the section of `docs/MODELS.md`.
    pub name: &'static str,
    /// Other names accepted for it.
    pub aliases: &'static [&'static str],
    /// Which part of the family it belongs to.
    pub group: Group,
    /// One line on what it models.
    pub summary: &'static str,
    /// The material parameters it reads.
    pub params: &'static [Param],
    /// Its own defaults for shared parameters (where the scene leaves them out).
    pub defaults: &'static [(Param, f32)],
    /// Its terms' formulas.
    pub formulas: Formulas,
    /// The colour its curves are drawn in.
    pub colour: [u8; 3],
}

impl Descriptor {
    /// The default of number parameter `p` under this model: its own, or
    /// the parameter's.
    pub fn default_of(&self, p: Param) -> f32 {
        self.defaults
            .iter()
            .find(|(q, _)| *q == p)
            .map_or(p.default_number(), |&(_, v)| v)
    }

    /// Whether the model reads parameter `p`.
    pub fn reads(&self, p: Param) -> bool {
        self.params.contains(&p)
    }

    /// Its section in the models document, e.g. `docs/MODELS.md#ggx`.
    pub fn doc_link(&self) -> String {
        format!("docs/MODELS.md#{}", self.name)
    }
}

/// The parts of the family (`docs/MODELS.md#the-family`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Group {
    /// Lambert, Half-Lambert, Phong, Blinn-Phong.
    Classic,
    /// Oren-Nayar, Minnaert.
    RoughDiffuse,
    /// Normalized Blinn-Phong, Cook-Torrance, GGX, Ward.
    Microfacet,
    /// Toon, Gooch.
    Stylised,
}

impl Group {
    /// Its title.
    pub fn title(self) -> &'static str {
        match self {
            Group::Classic => "Classic",
            Group::RoughDiffuse => "Rough diffuse",
            Group::Microfacet => "Energy-conserving and microfacet",
            Group::Stylised => "Stylised",
        }
    }
}

/// A lighting model: its descriptor and its math (crate-internal: its
/// terms run on the renderer's lanes, which only the crate may touch). A
/// model is a value: [`with_model!`] hands code a `&'static` one of the
/// model a [`LightingModel`] names, and the work is compiled once per model
/// with the model's math inlined.
pub(crate) trait Model: 'static {
    /// Names, parameters and formulas.
    const DESCRIPTOR: Descriptor;

    /// [`Model::terms`] as shader code, for `lightlab export`.
    const SHADER: ShaderTerms;

    /// The per-surface, per-light constants of its terms; `radiance` is
    /// I ⊙ Cl.
    fn constants(&self, m: &PreparedMaterial, radiance: Vec3) -> TermConstants;

    /// One non-ambient light's terms at the lanes' points, with the
    /// quantities computed on the way put in `r`.
    fn terms<B: Backend, R: Record<B>>(
        &self,
        x: &Local<B>,
        m: &PreparedMaterial,
        k: &TermConstants,
        r: &mut R,
    ) -> Terms<B>;

    /// The worked terms at one point, for `explain`: each term's formula
    /// with the point's numbers put in, written into `s`, which holds the
    /// quantities [`Model::terms`] recorded there.
    fn explain(&self, w: &Worked<'_>, s: &mut Steps);
}

macro_rules! lighting_models {
    ($($(#[$doc:meta])* $variant:ident => $module:ident :: $ty:ident,)*) => {
        lighting_models!(@with ($) $($(#[$doc])* $variant => $module::$ty,)*);
    };
    (@with ($d:tt) $($(#[$doc:meta])* $variant:ident => $module:ident :: $ty:ident,)*) => {
        $(mod $module;)*
        $(pub(crate) use $module::$ty;)*

        /// A lighting model (`docs/MODELS.md`).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum LightingModel {
            $($(#[$doc])* $variant,)*
        }

        impl LightingModel {
            /// How many lighting models there are.
            pub const COUNT: usize = [$(stringify!($variant),)*].len();

            /// Every lighting model, in the order docs, menus and sheets list them.
            pub const ALL: [LightingModel; Self::COUNT] = [$(LightingModel::$variant,)*];

            /// Its descriptor.
            pub fn descriptor(self) -> &'static Descriptor {
                match self {
                    $(LightingModel::$variant => &<$ty as Model>::DESCRIPTOR,)*
                }
            }

            /// Its terms as shader code (`lightlab export`).
            pub fn shader(self) -> &'static ShaderTerms {
                match self {
                    $(LightingModel::$variant => &<$ty as Model>::SHADER,)*
                }
            }
        }

        /// `with_model!(model, m => expr)`: `expr` with `m` bound to the
        /// `&'static` [`Model`] value that the [`LightingModel`] `model`
        /// names — the one dispatch over the models, an exhaustive match
        /// with one arm per model, each compiled with that model's math
        /// inlined.
        macro_rules! with_model {
            ($d model:expr, $d m:ident => $d body:expr) => {
                match $d model {
                    $($crate::lighting::LightingModel::$variant => {
                        let $d m: &'static $crate::lighting::models::$ty =
                            &$crate::lighting::models::$ty;
                        $d body
                    })*
                }
            };
        }
        pub(crate) use with_model;
    };
}

// The list: one line per model.
lighting_models! {
    /// max(0, N·L) diffuse.
    Lambert => lambert::Lambert,
    /// Diffuse wrap max(0, (N·L)·kd + (1 − kd))².
    HalfLambert => half_lambert::HalfLambert,
    /// Ambient + diffuse + mirror-reflection specular.
    Phong => phong::Phong,
    /// Ambient + diffuse + half-vector specular.
    BlinnPhong => blinn_phong::BlinnPhong,
    /// Rough diffuse (Oren and Nayar 1994).
    OrenNayar => oren_nayar::OrenNayar,
    /// Limb darkening or brightening (Minnaert 1941).
    Minnaert => minnaert::Minnaert,
    /// Blinn-Phong normalised to conserve energy.
    NormalizedBlinnPhong => normalized_blinn_phong::NormalizedBlinnPhong,
    /// Beckmann microfacets (Cook and Torrance 1982).
    CookTorrance => cook_torrance::CookTorrance,
    /// Trowbridge-Reitz microfacets (Walter et al. 2007).
    Ggx => ggx::Ggx,
    /// Isotropic Ward (1992).
    Ward => ward::Ward,
    /// Cel shading: banded diffuse, a hard highlight.
    Toon => toon::Toon,
    /// Cool-to-warm technical illustration (Gooch et al. 1998).
    Gooch => gooch::Gooch,
}

impl Default for LightingModel {
    /// Lambert, the default of a scene that names none (`docs/SCENE_FORMAT.md`).
    fn default() -> Self {
        LightingModel::Lambert
    }
}

impl LightingModel {
    /// The scene-file name, e.g. `Blinn-Phong`.
    pub fn title(self) -> &'static str {
        self.descriptor().title
    }

    /// The lower-case hyphenated key, e.g. `blinn-phong`.
    pub fn name(self) -> &'static str {
        self.descriptor().name
    }

    /// Every name accepted for a model, aliases included, in list order.
    pub fn names() -> Vec<&'static str> {
        LightingModel::ALL
            .iter()
            .flat_map(|m| {
                let d = m.descriptor();
                std::iter::once(d.title).chain(d.aliases.iter().copied())
            })
            .collect()
    }

    /// The model named `name` (or one of its aliases), matched ignoring
    /// case, '-', '_' and spaces.
    pub fn from_name(name: &str) -> Option<LightingModel> {
        let f = fold(name);
        LightingModel::ALL.iter().copied().find(|m| {
            let d = m.descriptor();
            fold(d.title) == f || d.aliases.iter().any(|a| fold(a) == f)
        })
    }

    /// Its index in [`LightingModel::ALL`].
    pub fn index(self) -> usize {
        LightingModel::ALL
            .iter()
            .position(|&m| m == self)
            .expect("every model is in the list")
    }
}

impl Serialize for LightingModel {
    /// As its key, e.g. `"blinn-phong"`.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> serde::Deserialize<'de> for LightingModel {
    /// From any accepted name.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        LightingModel::from_name(&name)
            .ok_or_else(|| serde::de::Error::custom(format!("`{name}` is not a lighting model")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_keys_are_unique_and_found() {
        // No name of one model folds like a name of another.
        for (i, a) in LightingModel::ALL.iter().enumerate() {
            for b in &LightingModel::ALL[i + 1..] {
                let (da, db) = (a.descriptor(), b.descriptor());
                for x in std::iter::once(&da.title).chain(da.aliases) {
                    for y in std::iter::once(&db.title).chain(db.aliases) {
                        assert_ne!(fold(x), fold(y), "{x} and {y} fold alike");
                    }
                }
            }
        }
        for m in LightingModel::ALL {
            let d = m.descriptor();
            assert_eq!(LightingModel::from_name(d.title), Some(m));
            assert_eq!(LightingModel::from_name(d.name), Some(m));
            for a in d.aliases {
                assert_eq!(LightingModel::from_name(a), Some(m));
            }
            assert_eq!(
                d.name,
                d.title.to_lowercase(),
                "the key is the name in lower case"
            );
            assert_eq!(LightingModel::ALL[m.index()], m);
        }
        assert_eq!(LightingModel::from_name("toon"), Some(LightingModel::Toon));
        assert_eq!(LightingModel::from_name("phongg"), None);
    }
}
