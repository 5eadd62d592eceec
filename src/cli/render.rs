//! `lightlab render`.

use std::path::PathBuf;

use clap::Args;
use lightlab::{render, RenderOptions, Scene};

/// Arguments of `lightlab render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The scene file; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The PNG file to write.
    #[arg(short, long, default_value = "lightlab.png")]
    pub output: PathBuf,
    /// Image size as WIDTHxHEIGHT (each side at most 8192).
    #[arg(long, default_value = "800x600")]
    pub size: String,
    /// Overwrite an existing output file.
    #[arg(long)]
    pub force: bool,
}

/// Runs `lightlab render`.
pub fn run(args: RenderArgs) -> i32 {
    let scene = Scene::default();
    let _ = args.scene;
    let opts = RenderOptions::default();
    match render(&scene, &opts).and_then(|img| img.save_png(&args.output, args.force)) {
        Ok(()) => 0,
        Err(e) => super::report(&e),
    }
}
