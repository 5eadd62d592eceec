//! `lightlab lobe`.

use std::path::PathBuf;

use clap::Args;
use lightlab::lighting::Param;
use lightlab::lobe::{check_plot_size, lobe_curves, lobe_png, lobe_svg, LobeParams, SAMPLES};
use lightlab::scene::LightingModel;

use super::common::{parse_lighting, parse_size};
use super::output::{self, Format};
use super::size;

/// Arguments of `lightlab lobe`.
#[derive(Args, Debug)]
pub struct LobeArgs {
    /// The lighting models to plot (repeat or comma-separate); every model when left out.
    #[arg(long, value_delimiter = ',', long_help = super::common::lighting_help(
        "The lighting models to plot (repeat or comma-separate; every model when left out)"
    ))]
    pub lighting: Vec<String>,
    /// Angle of the incoming light from the normal, degrees (0..=90).
    #[arg(long, default_value_t = 45.0, allow_negative_numbers = true)]
    pub incidence: f32,
    /// Ambient coefficient (0..=1).
    #[arg(long, default_value_t = Param::Ka.default_number(), allow_negative_numbers = true)]
    pub ka: f32,
    /// Diffuse coefficient (0.5..=1); each model's own default when left out.
    #[arg(long, allow_negative_numbers = true)]
    pub kd: Option<f32>,
    /// Specular coefficient (0..=1).
    #[arg(long, default_value_t = Param::Ks.default_number(), allow_negative_numbers = true)]
    pub ks: f32,
    /// Shininess exponent (0..=1000).
    #[arg(long, default_value_t = Param::Alpha.default_integer())]
    pub alpha: u32,
    /// Roughness (0..=1): Oren-Nayar, Cook-Torrance, GGX, Ward.
    #[arg(long, default_value_t = Param::Roughness.default_number(), allow_negative_numbers = true)]
    pub roughness: f32,
    /// Minnaert's exponent k (0..=2).
    #[arg(long, default_value_t = Param::MinnaertK.default_number(), allow_negative_numbers = true)]
    pub minnaert_k: f32,
    /// Toon's number of bands (2..=16).
    #[arg(long, default_value_t = Param::Bands.default_integer())]
    pub bands: u32,
    /// The file to write: an SVG when the name ends in .svg, otherwise a PNG
    /// (named .png, or without an extension).
    #[arg(short, long, default_value = "lobe.png")]
    pub output: PathBuf,
    /// Also write the plot as SVG, next to the PNG with the extension .svg.
    #[arg(long)]
    pub svg: bool,
    /// Plot size as WIDTHxHEIGHT.
    #[arg(long, default_value = "640x400")]
    pub size: String,
    /// Overwrite existing output files.
    #[arg(long)]
    pub force: bool,
}

fn models(args: &LobeArgs) -> Result<Vec<LightingModel>, lightlab::Error> {
    if args.lighting.is_empty() {
        return Ok(LightingModel::ALL.to_vec());
    }
    let mut out = Vec::new();
    for name in &args.lighting {
        let m = parse_lighting(name)?;
        if !out.contains(&m) {
            out.push(m);
        }
    }
    Ok(out)
}

/// The plot size: `--size` checked for a lobe plot.
fn plot_size(text: &str) -> Result<(u32, u32), lightlab::Error> {
    let (w, h) = parse_size(text)?;
    check_plot_size(w, h).map_err(|e| size::on_flag(e, text))?;
    Ok((w, h))
}

/// The files to write, each with whether it is the SVG drawing.
fn outputs(args: &LobeArgs) -> Result<Vec<(PathBuf, bool)>, lightlab::Error> {
    let format = output::check(&args.output, args.force, &[Format::Png, Format::Svg])?;
    let mut writes = vec![(args.output.clone(), format == Format::Svg)];
    if args.svg && format == Format::Png {
        let svg = args.output.with_extension("svg");
        output::writable(&svg, args.force)?;
        writes.push((svg, true));
    }
    Ok(writes)
}

/// Runs `lightlab lobe`.
pub fn run(args: LobeArgs) -> i32 {
    let checked = super::both(
        super::both(models(&args), plot_size(&args.size)),
        outputs(&args),
    );
    let ((models, (width, height)), writes) = match checked {
        Ok(c) => c,
        Err(e) => return super::report(&e),
    };
    let params = LobeParams {
        incidence: args.incidence,
        ka: args.ka,
        kd: args.kd,
        ks: args.ks,
        alpha: args.alpha,
        roughness: args.roughness,
        minnaert_k: args.minnaert_k,
        bands: args.bands,
    };
    let curves = match lobe_curves(&models, &params, SAMPLES) {
        Ok(c) => c,
        Err(e) => return super::report(&e),
    };
    for (path, svg) in &writes {
        let result = if *svg {
            lobe_svg(&curves, &params, width, height)
                .and_then(|text| lightlab::io::write_atomic(path, text.as_bytes(), args.force))
        } else {
            lobe_png(&curves, &params, width, height).and_then(|img| img.save_png(path, args.force))
        };
        if let Err(e) = result {
            return super::report(&e);
        }
        println!("wrote {}", path.display());
    }
    0
}
