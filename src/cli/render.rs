//! `lightlab render`.

use std::path::PathBuf;

use clap::Args;
use lightlab::render::{Channel, Renderer, View};
use lightlab::Scene;

use super::common::ModelArgs;
use super::output::{self, Format};

// Arguments of `lightlab render` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The scene file; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The PNG file to write (named .png, or without an extension); - writes
    /// it to standard output.
    #[arg(short, long, default_value = "lightlab.png")]
    pub output: PathBuf,
    #[command(flatten)]
    pub models: ModelArgs,
    /// Draw one channel: a term of the lighting model or a quantity it
    /// reads (docs/MODELS.md#channels).
    #[arg(long, default_value = "final", long_help = super::common::channel_help())]
    pub channel: String,
    /// Draw only this light's contribution (its index in the scene, from 0).
    #[arg(long)]
    pub light: Option<usize>,
    /// Overwrite an existing output file.
    #[arg(long)]
    pub force: bool,
    /// Print the triangle counts and where the time went to stderr.
    #[arg(long, short)]
    pub verbose: bool,
}

/// Runs `lightlab render`.
pub fn run(args: RenderArgs) -> i32 {
    let begun = std::time::Instant::now();
    // This thread becomes one of the render's worker threads instead of
    // waiting for them: one thread fewer to start and to compete for the
    // cores, and nothing waits for the other threads to start. Each is held
    // to a core of its own, so none waits behind another for a core (see
    // `pool`). (Without the pool, rayon's default one is used.)
    let _pool = super::pool::one_thread_per_core();
    let threads = begun.elapsed();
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
    let loaded = begun.elapsed();
    let mut renderer = Renderer::new();
    renderer.set_view(view);
    // The picture goes straight to PNG: each band is compressed as soon as
    // it is drawn, and no full-size buffer is ever touched.
    let png = match renderer.render_png(&scene, &opts) {
        Ok(png) => png,
        Err(e) => return super::report(&e),
    };
    let rendered = begun.elapsed();
    if let Some(note) = renderer.lighting().quantity.and_then(|q| q.scale_note()) {
        errln!(
            "the {} channel is shown {note}: its largest value at the scene's vertices \
             is white (docs/MODELS.md#channels)",
            channel.name()
        );
    }
    if let Err(e) = output::write(&args.output, &png, args.force) {
        return super::report(&e);
    }
    if args.verbose {
        let s = renderer.stats();
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        let written = begun.elapsed();
        errln!(
            "{}x{}: {} triangles, {} drawn, {} PNG bytes; threads {:.2} ms, scene {:.2} ms, \
             tessellation {:.2} ms, drawing and PNG encoding {:.2} ms, writing {:.2} ms, \
             total {:.2} ms",
            opts.width,
            opts.height,
            s.triangles,
            s.drawn,
            png.len(),
            ms(threads),
            ms(loaded - threads),
            ms(s.tessellation),
            ms(rendered - loaded - s.tessellation),
            ms(written - rendered),
            ms(written),
        );
    }
    output::announce(
        &args.output,
        format_args!("wrote {}", output::shown(&args.output)),
    );
    // The process ends now: its memory goes back with it, without freeing
    // the renderer's buffers one by one first.
    std::mem::forget(renderer);
    std::mem::forget(png);
    0
}

fn load(args: &RenderArgs) -> Result<Scene, i32> {
    super::scene_arg::load_scene_arg(args.scene.as_deref(), args.models.defaults)
}
