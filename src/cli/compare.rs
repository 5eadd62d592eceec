//! `lightlab compare`.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use lightlab::compare::{compare_with_overlay, layout, CompareBy, GAP, LABEL_HEIGHT};
use lightlab::render::MAX_SIDE;
use lightlab::scene::{LightingModel, ShadingModel};
use lightlab::{ErrorCode, Problem, RenderOptions};

use super::common::{parse_lighting, parse_shading, parse_size};
use super::output::{self, Format};

/// What the sheet varies.
#[derive(ValueEnum, Debug, Clone, Copy)]
pub enum By {
    /// Every lighting model (a panel each, four to a row).
    Lighting,
    /// The three shading models (3 panels).
    Shading,
    /// Every combination (a row per lighting model, a column per shading model).
    Both,
    /// Every channel of one picture: its terms and the quantities they are
    /// made of (docs/MODELS.md#channels).
    Channel,
}

// Arguments of `lightlab compare` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// The scene file; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The PNG file to write (named .png, or without an extension); - writes
    /// it to standard output.
    #[arg(short, long, default_value = "compare.png")]
    pub output: PathBuf,
    /// Which models to vary.
    #[arg(long, value_enum, default_value = "lighting")]
    pub by: By,
    /// The size of each panel as WIDTHxHEIGHT.
    #[arg(long, default_value = "320x240")]
    pub size: String,
    /// The lighting model of every panel when varying shading only
    /// (refused with --by lighting or both).
    #[arg(long)]
    pub lighting: Option<String>,
    /// The shading model of every panel when varying lighting only
    /// (refused with --by shading or both).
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

impl By {
    fn of(self) -> CompareBy {
        match self {
            By::Lighting => CompareBy::Lighting,
            By::Shading => CompareBy::Shading,
            By::Both => CompareBy::Both,
            By::Channel => CompareBy::Channel,
        }
    }

    fn name(self) -> &'static str {
        match self {
            By::Lighting => "lighting",
            By::Shading => "shading",
            By::Both => "both",
            By::Channel => "channel",
        }
    }
}

/// The render options, with every problem of the flags: a model flag that
/// `--by` varies, a panel or sheet too large.
fn options(args: &CompareArgs) -> Result<RenderOptions, lightlab::Error> {
    let size = parse_size(&args.size);
    let lighting = args.lighting.as_deref().map(parse_lighting).transpose();
    let shading = args.shading.as_deref().map(parse_shading).transpose();
    let mut problems: Vec<Problem> = Vec::new();
    let errors = [
        size.as_ref().err(),
        lighting.as_ref().err(),
        shading.as_ref().err(),
    ];
    for e in errors.into_iter().flatten() {
        problems.extend(e.problems.iter().cloned());
    }
    let mut checks = Vec::new();
    if matches!(args.by, By::Lighting | By::Both) {
        checks.push(fixed_and_varied(
            args.lighting.as_deref(),
            "--lighting",
            args.by,
        ));
    }
    if matches!(args.by, By::Shading | By::Both) {
        checks.push(fixed_and_varied(
            args.shading.as_deref(),
            "--shading",
            args.by,
        ));
    }
    if let Ok((w, h)) = size {
        checks.push(sheet_fits(args.by, w, h, &args.size));
    }
    for e in checks.into_iter().filter_map(Result::err) {
        problems.extend(e.problems);
    }
    if !problems.is_empty() {
        return Err(lightlab::Error { problems });
    }
    let (width, height) = size?;
    Ok(RenderOptions {
        width,
        height,
        lighting: lighting?,
        shading: shading?,
        gamma: args.gamma,
    })
}

/// A model flag (`--lighting`, `--shading`) fixes the model that `--by`
/// varies: refused rather than ignored.
fn fixed_and_varied(value: Option<&str>, flag: &str, by: By) -> Result<(), lightlab::Error> {
    let Some(value) = value else { return Ok(()) };
    let model = flag.trim_start_matches('-');
    Err(Problem::new(
        ErrorCode::InvalidOption,
        format!(
            "{flag} sets one {model} model for every panel, but --by {} draws a panel for each {model} model; leave out {flag}, or vary the other model",
            by.name()
        ),
    )
    .field(flag)
    .value(value)
    .into())
}

/// The largest panel whose sheet for `by` fits in the image limits.
fn largest_panel(by: CompareBy) -> (u32, u32) {
    let (cols, rows) = by.grid();
    let w = (MAX_SIDE - (cols - 1) * GAP) / cols;
    let h = (MAX_SIDE - (rows - 1) * GAP) / rows - LABEL_HEIGHT;
    (w, h)
}

/// IMAGE_TOO_LARGE when the sheet of `width`×`height` panels is over the
/// image limits, naming the sheet's size and the largest panel that fits.
fn sheet_fits(by: By, width: u32, height: u32, text: &str) -> Result<(), lightlab::Error> {
    let of = by.of();
    let l = layout(
        of,
        width,
        height,
        LightingModel::default(),
        ShadingModel::default(),
    );
    if l.width <= MAX_SIDE && l.height <= MAX_SIDE {
        return Ok(());
    }
    let (cols, rows) = of.grid();
    let (mw, mh) = largest_panel(of);
    Err(Problem::new(
        ErrorCode::ImageTooLarge,
        format!(
            "with --by {} the sheet ({cols}×{rows} panels) would be {}x{} pixels, over {MAX_SIDE} on a side; each panel may be at most {mw}x{mh}",
            by.name(),
            l.width,
            l.height
        ),
    )
    .field("--size")
    .value(text)
    .into())
}

/// Runs `lightlab compare`.
pub fn run(args: CompareArgs) -> i32 {
    // Like `render`: this thread and one per core, each held to its own.
    let _pool = super::pool::one_thread_per_core();
    let pixel = args
        .overlay
        .as_deref()
        .map(|t| super::explain::parse_pixel(t, "--overlay"))
        .transpose();
    let checked = super::both(
        super::both(options(&args), pixel),
        output::check(&args.output, args.force, &[Format::Png]),
    );
    let (opts, pixel) = match checked {
        Ok((both, _)) => both,
        Err(e) => return super::report(&e),
    };
    if let Some(p) = pixel {
        let panel = (opts.width, opts.height);
        if let Err(e) = super::explain::pixel_inside(p, panel, "--overlay", "panel") {
            return super::report(&e);
        }
    }
    let scene = match super::scene_arg::load_scene_arg(args.scene.as_deref(), args.defaults) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let by = args.by.of();
    let sheet = match compare_with_overlay(&scene, &opts, by, pixel) {
        Ok(s) => s,
        Err(e) => return super::report(&e),
    };
    if let Err(e) = sheet
        .encode_png()
        .and_then(|png| output::write(&args.output, &png, args.force))
    {
        return super::report(&e);
    }
    output::announce(
        &args.output,
        format_args!(
            "wrote {} ({}x{})",
            output::shown(&args.output),
            sheet.width,
            sheet.height
        ),
    );
    0
}
