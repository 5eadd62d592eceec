//! `lightlab check`: load and validate a scene file.

use std::path::PathBuf;

use clap::Args;
use lightlab::Scene;

// Arguments of `lightlab check` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The scene file to check.
    pub scene: PathBuf,
    /// Use the defaults for a missing Height, Width, Depth, ShadingModel or
    /// LightingModel without asking.
    #[arg(long)]
    pub defaults: bool,
}

/// Runs `lightlab check`: prints `ok` and a summary (exit 0), or every
/// problem found (exit 2 for an invalid scene, 1 for other failures).
pub fn run(args: CheckArgs) -> i32 {
    match super::scene_arg::load_scene_arg(Some(&args.scene), args.defaults) {
        Ok(scene) => {
            outln!("ok {}: {}", args.scene.display(), summary(&scene));
            0
        }
        Err(code) => code,
    }
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// A one-line summary: room size, objects, lights, models.
pub fn summary(scene: &Scene) -> String {
    let shapes: Vec<&str> = scene.objects.iter().map(|o| o.shape.name()).collect();
    let lights: Vec<&str> = scene.lights.iter().map(|l| l.kind.name()).collect();
    format!(
        "room {}x{}x{} (width x height x depth), {} ({}), {} ({}), {} lighting, {} shading",
        scene.width,
        scene.height,
        scene.depth,
        plural(scene.objects.len(), "object", "objects"),
        shapes.join(", "),
        plural(scene.lights.len(), "light", "lights"),
        lights.join(", "),
        scene.lighting.title(),
        scene.shading.title(),
    )
}
