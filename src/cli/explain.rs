//! `lightlab explain`.

use std::path::PathBuf;

use clap::Args;
use lightlab::error::Problem;
use lightlab::{Error, ErrorCode};

use super::common::ModelArgs;

// Arguments of `lightlab explain` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct ExplainArgs {
    /// The scene file; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The pixel to explain, as X,Y (column, row; 0,0 is the top-left).
    #[arg(long)]
    pub pixel: String,
    #[command(flatten)]
    pub models: ModelArgs,
    /// Print the explanation as JSON (see docs/EXPLAIN_JSON.md).
    #[arg(long)]
    pub json: bool,
}

/// Parses `X,Y`.
pub fn parse_pixel(text: &str, field: &str) -> Result<(u32, u32), Error> {
    let bad = || {
        Error::one(
            Problem::new(
                ErrorCode::TypeMismatch,
                "the pixel is X,Y, two whole numbers, e.g. 400,300",
            )
            .field(field)
            .value(text),
        )
    };
    let (x, y) = text.trim().split_once(',').ok_or_else(bad)?;
    let x = x.trim().parse::<u32>().map_err(|_| bad())?;
    let y = y.trim().parse::<u32>().map_err(|_| bad())?;
    Ok((x, y))
}

/// Refuses a pixel outside a `width`×`height` picture: COEFFICIENT_TOO_HIGH
/// (the value is a number over its range) on `field`, naming the value and
/// the picture's size.
pub fn pixel_inside(
    (x, y): (u32, u32),
    (width, height): (u32, u32),
    field: &str,
    what: &str,
) -> Result<(), Error> {
    if x < width && y < height {
        return Ok(());
    }
    Err(Error::one(
        Problem::new(
            ErrorCode::CoefficientTooHigh,
            format!(
                "the pixel must lie in the {width}x{height} {what}: 0 ≤ X < {width}, 0 ≤ Y < {height}"
            ),
        )
        .field(field)
        .value(format!("{x},{y}")),
    ))
}

/// Runs `lightlab explain`.
pub fn run(args: ExplainArgs) -> i32 {
    // Like `render` (the pixel is explained from a rendered frame): this
    // thread and one per core, each held to its own.
    let _pool = super::pool::one_thread_per_core();
    let (x, y) = match parse_pixel(&args.pixel, "--pixel") {
        Ok(p) => p,
        Err(e) => return super::report(&e),
    };
    let opts = match args.models.options().and_then(|o| {
        pixel_inside((x, y), (o.width, o.height), "--pixel", "picture")?;
        Ok(o)
    }) {
        Ok(o) => o,
        Err(e) => return super::report(&e),
    };
    let scene = match super::scene_arg::load_scene_arg(args.scene.as_deref(), args.models.defaults)
    {
        Ok(s) => s,
        Err(code) => return code,
    };
    let e = match lightlab::explain::explain(&scene, &opts, x, y) {
        Ok(e) => e,
        Err(e) => return super::report(&e),
    };
    if args.json {
        match serde_json::to_string_pretty(&e) {
            Ok(s) => outln!("{s}"),
            Err(err) => {
                let e = Error::new(
                    ErrorCode::NoDataToWrite,
                    format!("JSON encoding failed: {err}"),
                );
                return super::report(&e);
            }
        }
    } else {
        out!("{}", lightlab::explain::derivation(&e));
    }
    0
}
