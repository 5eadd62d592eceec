//! `lightlab render`.

use std::path::PathBuf;

use clap::Args;
use lightlab::render::{Channel, Renderer, View};
use lightlab::Scene;

use super::common::ModelArgs;
use super::output::{self, Format};

/// Arguments of `lightlab render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The scene file; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The PNG file to write (named .png, or without an extension).
    #[arg(short, long, default_value = "lightlab.png")]
    pub output: PathBuf,
    #[command(flatten)]
    pub models: ModelArgs,
    /// Draw one channel of the lighting model: final (the picture),
    /// ambient, diffuse or specular (docs/MODELS.md#channels).
    #[arg(long, default_value = "final")]
    pub channel: String,
    /// Draw only this light's contribution (its index in the scene, from 0).
    #[arg(long)]
    pub light: Option<usize>,
    /// Overwrite an existing output file.
    #[arg(long)]
    pub force: bool,
    /// Print the triangle counts and timing to stderr.
    #[arg(long, short)]
    pub verbose: bool,
}

/// Runs `lightlab render`.
pub fn run(args: RenderArgs) -> i32 {
    // The options first: they are cheap to check, and all reported together.
    let checked = super::both(
        super::both(
            args.models.options(),
            Channel::parse(&args.channel, "--channel"),
        ),
        output::check(&args.output, args.force, &[Format::Png]),
    );
    let (opts, channel) = match checked {
        Ok(((opts, channel), _)) => (opts, channel),
        Err(e) => return super::report(&e),
    };
    let scene = match load(&args) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let view = View {
        channel,
        light: args.light,
    };
    if let Err(e) = view.check(scene.lights.len(), "--light") {
        return super::report(&e);
    }
    let start = std::time::Instant::now();
    let mut renderer = Renderer::new();
    renderer.set_view(view);
    let result = renderer.render(&scene, &opts).map(|_| ());
    if let Err(e) = result {
        return super::report(&e);
    }
    let rendered = start.elapsed();
    if let Err(e) = renderer.image().save_png(&args.output, args.force) {
        return super::report(&e);
    }
    if args.verbose {
        let s = renderer.stats();
        eprintln!(
            "{}x{}: {} triangles, {} drawn; render {:.1} ms, total {:.1} ms",
            opts.width,
            opts.height,
            s.triangles,
            s.drawn,
            rendered.as_secs_f64() * 1e3,
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    println!("wrote {}", args.output.display());
    0
}

fn load(args: &RenderArgs) -> Result<Scene, i32> {
    super::scene_arg::load_scene_arg(args.scene.as_deref(), args.models.defaults)
}
