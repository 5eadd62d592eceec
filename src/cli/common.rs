//! Arguments shared by the subcommands that render.

use clap::Args;
use lightlab::error::Problem;
use lightlab::scene::{LightingModel, ShadingModel};
use lightlab::{Error, ErrorCode, RenderOptions};

// `--size`, `--lighting`, `--shading`, `--gamma`, `--defaults` (a plain
// comment: see `Command`).
#[derive(Args, Debug, Clone)]
pub struct ModelArgs {
    /// Image size as WIDTHxHEIGHT (each side 1..=8192).
    #[arg(long, default_value = "800x600")]
    pub size: String,
    /// Override the scene's lighting model.
    #[arg(long, long_help = lighting_help("Override the scene's lighting model"))]
    pub lighting: Option<String>,
    /// Override the scene's shading model (flat, gouraud, phong).
    #[arg(long)]
    pub shading: Option<String>,
    /// Encode the output with the sRGB curve.
    #[arg(long)]
    pub gamma: bool,
    /// Use the defaults for a missing scene size, shading or lighting model.
    #[arg(long)]
    pub defaults: bool,
}

/// The long help of a `--lighting` flag: `lead`, then every model, from the
/// model list.
pub fn lighting_help(lead: &str) -> String {
    let names: Vec<&str> = LightingModel::ALL.iter().map(|m| m.name()).collect();
    format!(
        "{lead}: {} (docs/MODELS.md; case, '-', '_' and spaces do not matter).",
        names.join(", ")
    )
}

/// The long help of `--channel`: every channel with what it shows.
pub fn channel_help() -> String {
    let lines: Vec<String> = lightlab::render::Channel::ALL
        .iter()
        .map(|c| format!("  {:<12} {}", c.name(), c.title()))
        .collect();
    format!(
        "Draw one channel (docs/MODELS.md#channels), under the same shading model:\n{}",
        lines.join("\n")
    )
}

impl ModelArgs {
    /// The render options these arguments ask for.
    pub fn options(&self) -> Result<RenderOptions, Error> {
        let (width, height) = parse_size(&self.size)?;
        let lighting = self.lighting.as_deref().map(parse_lighting).transpose()?;
        let shading = self.shading.as_deref().map(parse_shading).transpose()?;
        let opts = RenderOptions {
            width,
            height,
            lighting,
            shading,
            gamma: self.gamma,
        };
        opts.check()?;
        Ok(opts)
    }
}

/// Parses `WIDTHxHEIGHT`.
pub fn parse_size(text: &str) -> Result<(u32, u32), Error> {
    let bad = || {
        Error::one(
            Problem::new(
                ErrorCode::TypeMismatch,
                "the size is WIDTHxHEIGHT, two whole numbers, e.g. 1280x720",
            )
            .field("--size")
            .value(text),
        )
    };
    let (w, h) = text.trim().split_once(['x', 'X']).ok_or_else(bad)?;
    let parse = |s: &str| -> Result<u32, Error> {
        match s.trim().parse::<u64>() {
            Ok(v) if v > u32::MAX as u64 => Ok(u32::MAX),
            Ok(v) => Ok(v as u32),
            Err(_) => Err(bad()),
        }
    };
    super::size::checked(text, (parse(w)?, parse(h)?))
}

/// Parses a lighting model name or alias (`docs/MODELS.md`).
pub fn parse_lighting(text: &str) -> Result<LightingModel, Error> {
    lightlab::io::names::lighting_model(text, "--lighting")
}

/// Parses a shading model name.
pub fn parse_shading(text: &str) -> Result<ShadingModel, Error> {
    lightlab::io::names::shading_model(text, "--shading")
}
