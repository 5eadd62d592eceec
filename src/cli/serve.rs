//! `lightlab serve`: the interactive lab page.

use std::io::{BufRead, IsTerminal, Write};
use std::path::PathBuf;

use clap::Args;
use lightlab::io::{load_scene, Missing};
use lightlab::lab::Lab;
use lightlab::Scene;

/// Arguments of `lightlab serve`.
#[derive(Args, Debug)]
pub struct ServeArgs {
    /// The scene the page starts from; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The port to listen on; 0 picks a free one (the address is printed).
    #[arg(long, default_value_t = 7878)]
    pub port: u16,
    /// The address to listen on. The default serves this machine only.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
    /// Use the defaults for a missing room size, shading or lighting model
    /// without asking.
    #[arg(long)]
    pub defaults: bool,
}

/// Runs `lightlab serve`: prints the page's address and serves until stopped.
pub fn run(args: ServeArgs) -> i32 {
    let scene = match &args.scene {
        None => Scene::default(),
        Some(path) => match load(path, args.defaults) {
            Ok(scene) => scene,
            Err(code) => return code,
        },
    };
    let host = args.host.trim_start_matches('[').trim_end_matches(']');
    let lab = match Lab::bind((host, args.port), &scene) {
        Ok(lab) => lab,
        Err(e) => {
            eprintln!("cannot listen on {}:{}: {e}", args.host, args.port);
            return 1;
        }
    };
    let mut out = std::io::stdout();
    let _ = writeln!(out, "lightlab lab: {}", lab.url());
    let _ = writeln!(out, "Open it in a browser; press Ctrl+C to stop.");
    let _ = out.flush();
    match lab.run() {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("the lab stopped: {e}");
            1
        }
    }
}

/// Loads the starting scene, asking on a terminal whether to use the
/// defaults for a missing size or model (SPEC §7).
fn load(path: &std::path::Path, defaults: bool) -> Result<Scene, i32> {
    let missing = if defaults {
        Missing::UseDefaults
    } else {
        Missing::Refuse
    };
    match load_scene(path, missing) {
        Ok(scene) => Ok(scene),
        Err(err) => {
            let askable = !defaults
                && err.has(lightlab::ErrorCode::MissingField)
                && std::io::stdin().is_terminal();
            if askable {
                if let Ok(scene) = load_scene(path, Missing::UseDefaults) {
                    eprintln!("{err}");
                    if ask("Use the defaults for the missing values? [y/N] ") {
                        return Ok(scene);
                    }
                    return Err(super::exit_code(&err));
                }
            }
            Err(super::report(&err))
        }
    }
}

fn ask(question: &str) -> bool {
    eprint!("{question}");
    let _ = std::io::stderr().flush();
    let mut line = String::new();
    if std::io::stdin().lock().read_line(&mut line).is_err() {
        return false;
    }
    matches!(line.trim().to_ascii_lowercase().as_str(), "y" | "yes")
}
