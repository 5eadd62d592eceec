//! Lobe plots: the reflected intensity of each lighting model as a function
//! of the outgoing direction: in the plane of incidence as a polar plot the
//! way BRDF explorers draw them ([`lobe_png`]) or as a graph against the
//! angle ([`lobe_cartesian_png`]), and over the whole hemisphere as a 3D
//! lobe drawn by the renderer ([`lobe_3d_png`]).
//!
//! The set-up: a surface point at the origin with normal N = +y, lit by one
//! directional light of intensity 1 and white colour arriving at
//! `incidence` degrees from the normal, from the −x side:
//! L = (−sin θi, cos θi, 0). The outgoing (view) direction sweeps the plane
//! of incidence, V(θo) = (sin θo, cos θo, 0) for θo from −90° to 90°
//! (positive towards the mirror side; the mirror direction is θo = θi).
//! The material is white (Cb = Cs = 1) with the given ka, kd, ks and alpha.
//! The intensity plotted at θo is the model's colour there before clamping
//! (docs/MODELS.md#lighting-models: every term, ambient included), computed by the same lighting
//! code the renderer uses ([`crate::lighting::evaluate`]).

mod cartesian;
mod plot;
mod solid;

pub(crate) use plot::nice_scale;

pub use cartesian::{lobe_cartesian_png, lobe_cartesian_svg, CartesianGeometry};
pub use solid::{direction, lobe_3d_png, lobe_mesh};

pub use plot::{check_plot_size, label_scale, lobe_png, lobe_svg, model_colour, PlotGeometry};

use glam::Vec3;

use crate::error::{Error, ErrorCode, Problem, Result};
use crate::lighting::params::ParamValue;
use crate::lighting::{evaluate, PreparedLight, PreparedMaterial};
use crate::lighting::{Falloff, LightType, Param, ParamKind};
use crate::scene::{validate, Colour, LightSource, LightingModel, Material};

/// The parameters of a lobe plot: the incidence and the material's
/// coefficients (the colours are white; `docs/MODELS.md#parameters`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LobeParams {
    /// Angle of the incoming light from the normal, degrees, 0..=90.
    pub incidence: f32,
    /// The coefficients, as a scene's material holds them (`kd` `None`:
    /// the model's default). Its colours are not read: a lobe is plotted
    /// for the white material of [`LobeParams::material`].
    pub coefficients: Material,
    /// Which terms are plotted.
    pub terms: LobeTerms,
    /// An outgoing angle to mark on the plot (degrees, −90..=90, positive
    /// on the mirror side): the view direction V of a point being explained.
    pub view: Option<f32>,
}

/// Which of a model's terms a lobe shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LobeTerms {
    /// Their sum: the model's colour before clamping.
    #[default]
    All,
    /// The ambient term alone.
    Ambient,
    /// The diffuse term alone.
    Diffuse,
    /// The specular term alone.
    Specular,
}

impl LobeTerms {
    /// Every choice, in the order the help lists them.
    pub const ALL: [LobeTerms; 4] = [
        LobeTerms::All,
        LobeTerms::Ambient,
        LobeTerms::Diffuse,
        LobeTerms::Specular,
    ];

    /// Its name, as `--terms` takes it.
    pub fn name(self) -> &'static str {
        match self {
            LobeTerms::All => "all",
            LobeTerms::Ambient => "ambient",
            LobeTerms::Diffuse => "diffuse",
            LobeTerms::Specular => "specular",
        }
    }

    /// The choice named `name` (any case).
    pub fn from_name(name: &str) -> Option<LobeTerms> {
        LobeTerms::ALL
            .into_iter()
            .find(|t| t.name().eq_ignore_ascii_case(name.trim()))
    }

    /// Its part of one light's terms.
    pub fn of(self, terms: &crate::lighting::LightTerms) -> Vec3 {
        match self {
            LobeTerms::All => terms.sum(),
            LobeTerms::Ambient => terms.ambient,
            LobeTerms::Diffuse => terms.diffuse,
            LobeTerms::Specular => terms.specular,
        }
    }
}

impl Default for LobeParams {
    /// Incidence 45° and every coefficient at its default.
    fn default() -> Self {
        LobeParams::of_material(&Material::default())
    }
}

impl LobeParams {
    /// The coefficients of `material`, incidence 45°, every term, no view.
    pub fn of_material(material: &Material) -> LobeParams {
        LobeParams {
            incidence: 45.0,
            coefficients: *material,
            terms: LobeTerms::All,
            view: None,
        }
    }

    /// The same plot with parameter `p` set to `v`.
    pub fn with(mut self, p: Param, v: ParamValue) -> LobeParams {
        self.coefficients.set(p, v);
        self
    }

    /// The shininess exponent.
    pub fn alpha(&self) -> u32 {
        self.coefficients.alpha
    }

    /// The material plotted: these coefficients, with a white base and
    /// specular colour and Gooch's tones at their defaults.
    pub fn material(&self) -> Material {
        let mut m = Material {
            base_colour: Colour::WHITE,
            spec_colour: Colour::WHITE,
            ..Material::default()
        };
        for p in Param::ALL {
            let colour = p.spec().kind == ParamKind::Colour;
            if let Some(v) = self.coefficients.get(p).filter(|_| !colour) {
                m.set(p, v);
            }
        }
        m
    }

    /// Checks every parameter against its range, reporting all problems;
    /// each is named by its flag (`--ka`, `--minnaert-k`).
    pub fn check(&self) -> Result<()> {
        let mut problems = Vec::new();
        validate::material(&mut problems, &self.material(), |key| {
            format!("--{}", key.replace('_', "-"))
        });
        let v = self.incidence;
        if !(0.0..=90.0).contains(&v) {
            problems.push(
                Problem::new(ErrorCode::InvalidDirection, "0 ≤ incidence ≤ 90")
                    .field("--incidence")
                    .value(v.to_string()),
            );
        }
        if let Some(v) = self.view.filter(|v| !(-90.0..=90.0).contains(v)) {
            problems.push(
                Problem::new(ErrorCode::InvalidDirection, "−90 ≤ view ≤ 90")
                    .field("view")
                    .value(v.to_string()),
            );
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(Error { problems })
        }
    }

    /// The unit vector towards the light, L = (−sin θi, cos θi, 0).
    pub fn light_vector(&self) -> Vec3 {
        let t = self.incidence.to_radians();
        Vec3::new(-t.sin(), t.cos(), 0.0)
    }
}

/// One sample of a lobe.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LobePoint {
    /// Outgoing angle θo from the normal, degrees, −90..=90 (positive on the
    /// mirror side).
    pub angle: f32,
    /// Reflected intensity there.
    pub intensity: f32,
}

impl LobePoint {
    /// The point of the polar plot: intensity · (sin θo, cos θo), in the
    /// plane of incidence with the surface along x and the normal along y.
    pub fn polar(&self) -> (f32, f32) {
        let t = self.angle.to_radians();
        (self.intensity * t.sin(), self.intensity * t.cos())
    }
}

/// One model's lobe.
#[derive(Debug, Clone, PartialEq)]
pub struct LobeCurve {
    /// The lighting model.
    pub model: LightingModel,
    /// Samples by increasing angle, from −90° to 90°.
    pub points: Vec<LobePoint>,
    /// The shininess of this curve and its place among the ones plotted,
    /// when the plot compares several (`--alpha 10,100`).
    pub alpha: Option<(u32, usize)>,
}

impl LobeCurve {
    /// Its name in the legend: the model, and its alpha when several are
    /// plotted.
    pub fn label(&self) -> String {
        match self.alpha {
            Some((a, _)) => format!("{} α {a}", self.model.title()),
            None => self.model.title().to_string(),
        }
    }

    /// Its colour: the model's, lighter for each further alpha.
    pub fn colour(&self) -> [u8; 3] {
        let c = self.model.descriptor().colour;
        match self.alpha {
            Some((_, k)) if k > 0 => {
                let t = (0.45 * k as f32 / (k as f32 + 1.0)).min(0.6);
                c.map(|v| (v as f32 + (255.0 - v as f32) * t).round() as u8)
            }
            _ => c,
        }
    }

    /// The sample of largest intensity (the first of equal ones).
    pub fn peak(&self) -> LobePoint {
        self.points
            .iter()
            .copied()
            .fold(None, |best: Option<LobePoint>, p| match best {
                Some(b) if b.intensity >= p.intensity => Some(b),
                _ => Some(p),
            })
            .unwrap_or(LobePoint {
                angle: 0.0,
                intensity: 0.0,
            })
    }

    /// The largest intensity.
    pub fn max(&self) -> f32 {
        self.peak().intensity
    }
}

/// The intensity of `model` reflected towards outgoing angle `angle`
/// (degrees from the normal) under `params`.
pub fn intensity(model: LightingModel, params: &LobeParams, angle: f32) -> f32 {
    let t = angle.to_radians();
    intensity_towards(model, params, Vec3::new(t.sin(), t.cos(), 0.0))
}

/// The intensity of `model` reflected towards the unit outgoing direction
/// `v` (N = +y, the light as [`LobeParams::light_vector`]) under `params`.
pub fn intensity_towards(model: LightingModel, params: &LobeParams, v: Vec3) -> f32 {
    let light = PreparedLight::new(&LightSource {
        kind: LightType::Directional,
        position: Vec3::ZERO,
        // The light travels along −L.
        direction: -params.light_vector(),
        colour: Colour::WHITE,
        intensity: Vec3::ONE,
        angle: 30.0,
        falloff: Falloff::None,
    });
    let material = PreparedMaterial::new(&params.material(), model);
    let (terms, _) = evaluate(model, &material, &light, Vec3::ZERO, Vec3::Y, v);
    params.terms.of(&terms).x
}

/// The lobes of `models` under `params`, each sampled at `samples` evenly
/// spaced outgoing angles from −90° to 90° (at least 2).
pub fn lobe_curves(
    models: &[LightingModel],
    params: &LobeParams,
    samples: usize,
) -> Result<Vec<LobeCurve>> {
    lobe_curves_alphas(models, params, &[params.alpha()], samples)
}

/// [`lobe_curves`] for each shininess of `alphas` (the models that read
/// no alpha once): a curve per model and alpha, labelled with its alpha
/// when there are several.
pub fn lobe_curves_alphas(
    models: &[LightingModel],
    params: &LobeParams,
    alphas: &[u32],
    samples: usize,
) -> Result<Vec<LobeCurve>> {
    let mut problems = Vec::new();
    for &alpha in alphas {
        if let Err(e) = params
            .with(Param::Alpha, ParamValue::Integer(alpha))
            .check()
        {
            for p in e.problems {
                if !problems.contains(&p) {
                    problems.push(p);
                }
            }
        }
    }
    if !problems.is_empty() {
        return Err(Error { problems });
    }
    let n = samples.max(2);
    let several = alphas.len() > 1;
    let mut out = Vec::new();
    for &model in models {
        let reads = model.descriptor().reads(Param::Alpha);
        for (k, &alpha) in alphas.iter().enumerate() {
            if k > 0 && !reads {
                continue;
            }
            let p = params.with(Param::Alpha, ParamValue::Integer(alpha));
            out.push(LobeCurve {
                model,
                points: (0..n)
                    .map(|s| {
                        let angle = -90.0 + 180.0 * s as f32 / (n - 1) as f32;
                        LobePoint {
                            angle,
                            intensity: intensity(model, &p, angle),
                        }
                    })
                    .collect(),
                alpha: (several && reads).then_some((alpha, k)),
            });
        }
    }
    Ok(out)
}

/// The default number of samples of a plotted lobe (every half degree).
pub const SAMPLES: usize = 361;
