//! `lightlab init`: write the default scene as a scene file.

use std::path::PathBuf;

use clap::Args;
use lightlab::Scene;

// Arguments of `lightlab init` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct InitArgs {
    /// The scene file to write; - writes it to standard output.
    pub scene: PathBuf,
    /// Overwrite an existing file.
    #[arg(long)]
    pub force: bool,
}

/// Runs `lightlab init`: writes the default scene (docs/SCENE_FORMAT.md#the-default-scene), atomically,
/// refusing to overwrite an existing file unless `--force`.
pub fn run(args: InitArgs) -> i32 {
    let text = lightlab::io::scene_to_json(&Scene::default());
    match super::output::write(&args.scene, text.as_bytes(), args.force) {
        Ok(()) => {
            let shown = super::output::shown(&args.scene);
            // "to standard output" for -, else the path.
            let to = if args.scene.as_os_str() == super::output::STDOUT {
                shown
            } else {
                format!("to {shown}")
            };
            super::output::announce(&args.scene, format_args!("wrote the default scene {to}"));
            0
        }
        Err(e) => super::report(&e),
    }
}
