//! `lightlab lobe`.

use std::path::PathBuf;

use clap::Args;
use clap::ValueEnum;
use lightlab::lighting::Param;
use lightlab::lobe::{
    lobe_3d_png, lobe_cartesian_png, lobe_cartesian_svg, lobe_curves_alphas, lobe_png, lobe_svg,
    LobeParams, LobeTerms, SAMPLES,
};

use super::material::{models, plot_size, MaterialFlags};
use super::output::{self, Format};

// Arguments of `lightlab lobe` (a plain comment: see `Command`).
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
    #[command(flatten)]
    pub material: MaterialFlags,
    /// Which terms to plot: all (their sum), ambient, diffuse or specular.
    #[arg(long, default_value = "all")]
    pub terms: String,
    /// The kind of plot.
    #[arg(long, value_enum, default_value = "polar")]
    pub plot: Plot,
    /// The file to write: an SVG when the name ends in .svg, otherwise a PNG
    /// (named .png, or without an extension); - writes the PNG to standard
    /// output.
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

/// The kinds of lobe plot.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plot {
    /// Intensity as the distance from the point of incidence, in the plane
    /// of incidence (BRDF explorers' plot).
    Polar,
    /// Intensity against the outgoing angle, in the plane of incidence.
    Cartesian,
    /// The lobe over the whole hemisphere, drawn by the renderer (PNG only;
    /// a panel per model and alpha).
    #[value(name = "3d")]
    Solid,
}

/// The files to write, each with whether it is the SVG drawing.
fn outputs(args: &LobeArgs) -> Result<Vec<(PathBuf, bool)>, lightlab::Error> {
    let formats: &[Format] = match args.plot {
        Plot::Polar | Plot::Cartesian => &[Format::Png, Format::Svg],
        Plot::Solid => &[Format::Png],
    };
    if args.plot == Plot::Solid && args.svg {
        return Err(lightlab::Error::one(
            lightlab::Problem::new(
                lightlab::ErrorCode::InvalidOption,
                "a 3D lobe is drawn by the renderer as a PNG; --svg draws only the polar and cartesian plots",
            )
            .field("--svg"),
        ));
    }
    if args.svg && output::is_stdout(&args.output) {
        return Err(lightlab::Error::one(
            lightlab::Problem::new(
                lightlab::ErrorCode::InvalidOption,
                "-o - writes the PNG to standard output, which holds one file; --svg needs a file name to write the SVG next to",
            )
            .field("--svg"),
        ));
    }
    let format = output::check(&args.output, args.force, formats)?;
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
        super::both(models(&args.lighting), plot_size(&args.size)),
        outputs(&args),
    );
    let ((models, (width, height)), writes) = match checked {
        Ok(c) => c,
        Err(e) => return super::report(&e),
    };
    if let Err(e) = args.material.read_by(&models) {
        return super::report(&e);
    }
    let terms = match LobeTerms::from_name(&args.terms) {
        Some(t) => t,
        None => {
            let names: Vec<&str> = LobeTerms::ALL.iter().map(|t| t.name()).collect();
            return super::report(&lightlab::Error::one(
                lightlab::Problem::new(
                    lightlab::ErrorCode::InvalidOption,
                    format!("one of {}", names.join(", ")),
                )
                .field("--terms")
                .value(args.terms.as_str()),
            ));
        }
    };
    let params = LobeParams {
        terms,
        ..args.material.params(args.incidence, args.ka)
    };
    // The 3-D lobe renders a frame per panel: on the same pool as `render`
    // (see `pool`). The flat plots draw on one thread and need none.
    let _pool = (args.plot == Plot::Solid).then(super::pool::one_thread_per_core);
    let curves = match lobe_curves_alphas(&models, &params, &args.material.alpha, SAMPLES) {
        Ok(c) => c,
        Err(e) => return super::report(&e),
    };
    for (path, svg) in &writes {
        let text = |t: lightlab::Result<String>| {
            t.and_then(|t| output::write(path, t.as_bytes(), args.force))
        };
        let png = |i: lightlab::Result<lightlab::Image>| {
            i.and_then(|i| i.encode_png())
                .and_then(|png| output::write(path, &png, args.force))
        };
        let result = match (*svg, args.plot) {
            (true, Plot::Polar) => text(lobe_svg(&curves, &params, width, height)),
            (true, Plot::Cartesian) => text(lobe_cartesian_svg(&curves, &params, width, height)),
            (false, Plot::Polar) => png(lobe_png(&curves, &params, width, height)),
            (false, Plot::Cartesian) => png(lobe_cartesian_png(&curves, &params, width, height)),
            // `outputs` names no SVG file for a 3D lobe.
            (_, Plot::Solid) => png(lobe_3d_png(&curves, &params, width, height)),
        };
        if let Err(e) = result {
            return super::report(&e);
        }
        output::announce(path, format_args!("wrote {}", output::shown(path)));
    }
    0
}
