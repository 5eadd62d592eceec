//! `lightlab albedo`.

use std::path::PathBuf;

use clap::Args;
use lightlab::albedo::{albedo_curves, albedo_png, albedo_svg, AlbedoPoint};

use super::material::{models, plot_size, MaterialFlags};
use super::output::{self, Format};

// Arguments of `lightlab albedo` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct AlbedoArgs {
    /// The lighting models (repeat or comma-separate); every model when left out.
    #[arg(long, value_delimiter = ',', long_help = super::common::lighting_help(
        "The lighting models (repeat or comma-separate; every model when left out)"
    ))]
    pub lighting: Vec<String>,
    #[command(flatten)]
    pub material: MaterialFlags,
    /// Print the curves as JSON: one {"lighting", "incidence", "albedo"} per model and degree.
    #[arg(long)]
    pub json: bool,
    /// Also draw the curves into this file (.png or .svg); - writes the PNG
    /// to standard output in place of the table.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Plot size as WIDTHxHEIGHT.
    #[arg(long, default_value = "640x400")]
    pub size: String,
    /// Overwrite an existing output file.
    #[arg(long)]
    pub force: bool,
}

/// Runs `lightlab albedo`.
pub fn run(args: AlbedoArgs) -> i32 {
    let out = args
        .output
        .as_ref()
        .map(|p| output::check(p, args.force, &[Format::Png, Format::Svg]))
        .transpose();
    let to_stdout = args.output.as_deref().is_some_and(output::is_stdout);
    let json = if to_stdout && args.json {
        Err(lightlab::Error::one(
            lightlab::Problem::new(
                lightlab::ErrorCode::InvalidOption,
                "-o - writes the plot to standard output, which holds one file; --json prints there too: name a file for the plot",
            )
            .field("--json"),
        ))
    } else {
        Ok(())
    };
    let checked = super::both(
        super::both(models(&args.lighting), plot_size(&args.size)),
        super::both(super::both(out, json), args.material.single_alpha()),
    );
    let ((models, (width, height)), ((format, ()), ())) = match checked {
        Ok(c) => c,
        Err(e) => return super::report(&e),
    };
    if let Err(e) = args.material.read_by(&models) {
        return super::report(&e);
    }
    let params = args.material.params(0.0, 0.0);
    let curves = match albedo_curves(&models, &params) {
        Ok(c) => c,
        Err(e) => return super::report(&e),
    };
    if let (Some(path), Some(format)) = (&args.output, format) {
        let result = match format {
            Format::Svg => albedo_svg(&curves, width, height)
                .and_then(|text| output::write(path, text.as_bytes(), args.force)),
            Format::Png => albedo_png(&curves, width, height)
                .and_then(|img| img.encode_png())
                .and_then(|png| output::write(path, &png, args.force)),
        };
        if let Err(e) = result {
            return super::report(&e);
        }
        errln!("wrote {}", output::shown(path));
    }
    if to_stdout {
        return 0;
    }
    if args.json {
        let points: Vec<&AlbedoPoint> = curves.iter().flat_map(|c| &c.points).collect();
        match serde_json::to_string_pretty(&points) {
            Ok(text) => outln!("{text}"),
            Err(e) => {
                errln!("JSON encoding failed: {e}");
                return 1;
            }
        }
    } else {
        outln!(
            "directional albedo ρ(θi) (docs/MODELS.md#directional-albedo): white material, ka = 0"
        );
        // Each model's title over as many header lines as its column needs.
        let titles: Vec<Vec<String>> = curves
            .iter()
            .map(|c| lightlab::text::wrap(c.model.title(), COLUMN))
            .collect();
        let rows = titles.iter().map(Vec::len).max().unwrap_or(1);
        for row in 0..rows {
            let last = row + 1 == rows;
            out!("{:>6}", if last { "θi" } else { "" });
            for lines in &titles {
                // Titles end on the last header line, over their numbers.
                let line = (row + lines.len())
                    .checked_sub(rows)
                    .and_then(|k| lines.get(k));
                out!(" {:>COLUMN$}", line.map_or("", String::as_str));
            }
            outln!();
        }
        for deg in (0..=85).step_by(5).chain([89]) {
            out!("{:>5}°", deg);
            for c in &curves {
                out!(" {:>COLUMN$.4}", c.points[deg as usize].albedo);
            }
            outln!();
        }
        for c in &curves {
            outln!("{}", c.summary());
        }
    }
    0
}

/// The width of a model's column in the table.
const COLUMN: usize = 12;
