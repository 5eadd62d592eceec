//! `lightlab compare`.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use lightlab::compare::{compare_with_overlay, CompareBy};
use lightlab::RenderOptions;

use super::common::{parse_lighting, parse_shading, parse_size};

/// What the sheet varies.
#[derive(ValueEnum, Debug, Clone, Copy)]
pub enum By {
    /// The four lighting models (4 panels).
    Lighting,
    /// The three shading models (3 panels).
    Shading,
    /// Every combination (3 rows of shading × 4 columns of lighting).
    Both,
}

/// Arguments of `lightlab compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The scene file; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The PNG file to write.
    #[arg(short, long, default_value = "compare.png")]
    pub output: PathBuf,
    /// Which models to vary.
    #[arg(long, value_enum, default_value = "lighting")]
    pub by: By,
    /// The size of each panel as WIDTHxHEIGHT.
    #[arg(long, default_value = "320x240")]
    pub size: String,
    /// The lighting model of every panel when varying shading only.
    #[arg(long)]
    pub lighting: Option<String>,
    /// The shading model of every panel when varying lighting only.
    #[arg(long)]
    pub shading: Option<String>,
    /// Encode the panels with the sRGB curve.
    #[arg(long)]
    pub gamma: bool,
    /// Draw on every panel the lights and the vectors at panel pixel X,Y.
    #[arg(long, value_name = "X,Y")]
    pub overlay: Option<String>,
    /// Use the defaults for a missing scene size, shading or lighting model.
    #[arg(long)]
    pub defaults: bool,
    /// Overwrite an existing output file.
    #[arg(long)]
    pub force: bool,
}

fn options(args: &CompareArgs) -> Result<RenderOptions, lightlab::Error> {
    let (width, height) = parse_size(&args.size)?;
    let opts = RenderOptions {
        width,
        height,
        lighting: args.lighting.as_deref().map(parse_lighting).transpose()?,
        shading: args.shading.as_deref().map(parse_shading).transpose()?,
        gamma: args.gamma,
    };
    opts.check()?;
    Ok(opts)
}

/// Runs `lightlab compare`.
pub fn run(args: CompareArgs) -> i32 {
    let opts = match options(&args) {
        Ok(o) => o,
        Err(e) => return super::report(&e),
    };
    let pixel = match args.overlay.as_deref() {
        Some(t) => match super::explain::parse_pixel(t, "--overlay") {
            Ok(p) => Some(p),
            Err(e) => return super::report(&e),
        },
        None => None,
    };
    let scene = match super::scene_arg::load_scene_arg(args.scene.as_deref(), args.defaults) {
        Ok(s) => s,
        Err(code) => return code,
    };
    if !args.force && args.output.exists() {
        // Refuse before rendering; save_png checks again.
        let e = lightlab::Error::one(
            lightlab::Problem::new(
                lightlab::ErrorCode::InvalidFileName,
                "the file exists; lightlab never overwrites a file unless --force is given",
            )
            .file(args.output.display().to_string()),
        );
        return super::report(&e);
    }
    let by = match args.by {
        By::Lighting => CompareBy::Lighting,
        By::Shading => CompareBy::Shading,
        By::Both => CompareBy::Both,
    };
    let sheet = match compare_with_overlay(&scene, &opts, by, pixel) {
        Ok(s) => s,
        Err(e) => return super::report(&e),
    };
    if let Err(e) = sheet.save_png(&args.output, args.force) {
        return super::report(&e);
    }
    println!(
        "wrote {} ({}x{})",
        args.output.display(),
        sheet.width,
        sheet.height
    );
    0
}
