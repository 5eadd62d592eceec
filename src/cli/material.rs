//! What the plotting commands (`lobe`, `albedo`) share: the white
//! material's coefficients as flags, the list of models, the plot size.

use clap::Args;
use lightlab::lighting::Param;
use lightlab::lobe::{check_plot_size, LobeParams};
use lightlab::scene::LightingModel;

use super::common::{parse_lighting, parse_size};
use super::size;

// The coefficients of the white material a plot is made with
// (docs/MODELS.md#parameters); each model reads the ones it uses. A plain
// comment: see `Command`.
#[derive(Args, Debug, Clone)]
pub struct MaterialFlags {
    /// Diffuse coefficient (0.5..=1); each model's own default when left out.
    #[arg(long, allow_negative_numbers = true)]
    pub kd: Option<f32>,
    /// Specular coefficient (0..=1).
    #[arg(long, default_value_t = Param::Ks.default_number(), allow_negative_numbers = true)]
    pub ks: f32,
    /// Shininess exponent (0..=1000); lobe plots take several, comma-separated (10,100).
    #[arg(long, value_delimiter = ',', default_values_t = [Param::Alpha.default_integer()])]
    pub alpha: Vec<u32>,
    /// Roughness (0..=1): Oren-Nayar, Cook-Torrance, GGX, Ward.
    #[arg(long, default_value_t = Param::Roughness.default_number(), allow_negative_numbers = true)]
    pub roughness: f32,
    /// Minnaert's exponent k (0..=2).
    #[arg(long, default_value_t = Param::MinnaertK.default_number(), allow_negative_numbers = true)]
    pub minnaert_k: f32,
    /// Toon's number of bands (2..=16).
    #[arg(long, default_value_t = Param::Bands.default_integer())]
    pub bands: u32,
}

impl MaterialFlags {
    /// The plot parameters with these coefficients (and the first alpha).
    pub fn params(&self, incidence: f32, ka: f32) -> LobeParams {
        LobeParams {
            incidence,
            ka,
            kd: self.kd,
            ks: self.ks,
            alpha: self
                .alpha
                .first()
                .copied()
                .unwrap_or(Param::Alpha.default_integer()),
            roughness: self.roughness,
            minnaert_k: self.minnaert_k,
            bands: self.bands,
            terms: lightlab::lobe::LobeTerms::All,
            view: None,
        }
    }

    /// The one alpha of a command that plots one per model; more than one
    /// is refused (INVALID_OPTION).
    pub fn single_alpha(&self) -> Result<(), lightlab::Error> {
        if self.alpha.len() > 1 {
            return Err(lightlab::Error::one(
                lightlab::Problem::new(
                    lightlab::ErrorCode::InvalidOption,
                    "this command takes one alpha; lobe plots compare several",
                )
                .field("--alpha")
                .value(
                    self.alpha
                        .iter()
                        .map(u32::to_string)
                        .collect::<Vec<_>>()
                        .join(","),
                ),
            ));
        }
        Ok(())
    }
}

/// The models named by `--lighting` (repeated or comma-separated), each
/// once, in the order given; every model when none is named.
pub fn models(names: &[String]) -> Result<Vec<LightingModel>, lightlab::Error> {
    if names.is_empty() {
        return Ok(LightingModel::ALL.to_vec());
    }
    let mut out = Vec::new();
    for name in names {
        let m = parse_lighting(name)?;
        if !out.contains(&m) {
            out.push(m);
        }
    }
    Ok(out)
}

/// The plot size: `--size` checked for a plot.
pub fn plot_size(text: &str) -> Result<(u32, u32), lightlab::Error> {
    let (w, h) = parse_size(text)?;
    check_plot_size(w, h).map_err(|e| size::on_flag(e, text))?;
    Ok((w, h))
}
