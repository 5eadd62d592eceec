//! `lightlab export`.

use std::path::{Path, PathBuf};

use clap::Args;
use lightlab::export::{Export, Format};
use lightlab::{Error, ErrorCode, Problem, RenderOptions};

use super::common::{parse_lighting, parse_shading, parse_size};
use super::output;

// Arguments of `lightlab export` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct ExportArgs {
    /// The scene file; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The file to write. Its extension picks the format when --format is
    /// not given: .html, .glsl (writes OUT.vert and OUT.frag), .wgsl, or
    /// .obj (writes OUT.obj and OUT.mtl). - writes to standard output the
    /// one file of --format html or wgsl.
    #[arg(short, long)]
    pub output: PathBuf,
    /// What to write: html, glsl, wgsl or obj.
    #[arg(long)]
    pub format: Option<String>,
    /// Picture size as WIDTHxHEIGHT (html: the canvas; glsl, wgsl: the
    /// projection in the header) [default: 800x600].
    #[arg(long)]
    pub size: Option<String>,
    /// Override the scene's lighting model.
    #[arg(long, long_help = super::common::lighting_help("Override the scene's lighting model"))]
    pub lighting: Option<String>,
    /// Override the scene's shading model (flat, gouraud, phong).
    #[arg(long)]
    pub shading: Option<String>,
    /// Encode the output with the sRGB curve.
    #[arg(long)]
    pub gamma: bool,
    /// Use the defaults for a missing scene size, shading or lighting model.
    #[arg(long)]
    pub defaults: bool,
    /// Overwrite existing output files.
    #[arg(long)]
    pub force: bool,
}

/// Runs `lightlab export`.
pub fn run(args: ExportArgs) -> i32 {
    let checked = super::both(options(&args), outputs(&args));
    let (opts, (format, files)) = match checked {
        Ok(v) => v,
        Err(e) => return super::report(&e),
    };
    let scene = match super::scene_arg::load_scene_arg(args.scene.as_deref(), args.defaults) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let source = args.scene.as_ref().map_or_else(
        || "the default scene".to_string(),
        |p| p.display().to_string(),
    );
    let export = match Export::new(&scene, &opts, &source) {
        Ok(e) => e,
        Err(e) => return super::report(&e),
    };
    let texts: Vec<String> = match format {
        Format::Html => vec![export.html()],
        Format::Glsl => {
            let (vert, frag) = export.glsl();
            vec![vert, frag]
        }
        Format::Wgsl => vec![export.wgsl()],
        Format::Obj => {
            let mtl_name = files[1]
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            let (obj, mtl) = export.obj(&mtl_name);
            vec![obj, mtl]
        }
    };
    for (path, text) in files.iter().zip(&texts) {
        if let Err(e) = output::write(path, text.as_bytes(), args.force) {
            return super::report(&e);
        }
    }
    let names: Vec<String> = files.iter().map(|p| output::shown(p)).collect();
    output::announce(&args.output, format_args!("wrote {}", names.join(", ")));
    0
}

/// The render options the flags ask for; with the OBJ format, which holds
/// only the meshes, every flag that would change nothing is refused.
fn options(args: &ExportArgs) -> Result<RenderOptions, Error> {
    let size_text = args.size.as_deref().unwrap_or("800x600");
    let size = parse_size(size_text);
    let lighting = args.lighting.as_deref().map(parse_lighting).transpose();
    let shading = args.shading.as_deref().map(parse_shading).transpose();
    let ((width, height), (lighting, shading)) = super::both(size, super::both(lighting, shading))?;
    Ok(RenderOptions {
        width,
        height,
        lighting,
        shading,
        gamma: args.gamma,
    })
}

/// The format and the files to write, each checked as writable.
fn outputs(args: &ExportArgs) -> Result<(Format, Vec<PathBuf>), Error> {
    let out = &args.output;
    let by_ext = out.extension().map(|ext| {
        let ext = ext.to_string_lossy().to_ascii_lowercase();
        let format = Format::ALL
            .into_iter()
            .find(|f| f.extensions().contains(&ext.as_str()));
        (ext, format)
    });
    let asked = match &args.format {
        None => None,
        Some(name) => Some(Format::from_name(name).ok_or_else(|| {
            let names: Vec<&str> = Format::ALL.iter().map(|f| f.name()).collect();
            Error::one(
                Problem::new(
                    ErrorCode::InvalidOption,
                    format!("the format is one of {}", names.join(", ")),
                )
                .field("--format")
                .value(name.as_str()),
            )
        })?),
    };
    let format = match (asked, &by_ext) {
        (Some(f), None) => f,
        (Some(f), Some((_, Some(g)))) if f == *g => f,
        (Some(f), Some((ext, _))) => {
            return Err(file_type(
                out,
                format!(
                    "--format {} writes {}; name the file with one of those extensions or none, not .{ext}",
                    f.name(),
                    f.extensions()
                        .iter()
                        .map(|e| format!(".{e}"))
                        .collect::<Vec<_>>()
                        .join(" or ")
                ),
            ))
        }
        (None, Some((_, Some(f)))) => *f,
        (None, _) => {
            return Err(file_type(
                out,
                "export writes .html, .glsl (OUT.vert and OUT.frag), .wgsl or .obj (OUT.obj and OUT.mtl); \
                 name the file with one of those extensions, or give --format"
                    .to_string(),
            ))
        }
    };
    if !format.is_shaded() {
        let given = [
            ("--size", args.size.is_some()),
            ("--lighting", args.lighting.is_some()),
            ("--shading", args.shading.is_some()),
            ("--gamma", args.gamma),
        ];
        let problems: Vec<Problem> = given
            .iter()
            .filter(|(_, on)| *on)
            .map(|(flag, _)| {
                Problem::new(
                    ErrorCode::InvalidOption,
                    format!("the OBJ holds only the meshes; {flag} would change nothing in it"),
                )
                .field(*flag)
            })
            .collect();
        if !problems.is_empty() {
            return Err(Error { problems });
        }
    }
    let base = match &by_ext {
        Some((_, Some(_))) => out.with_extension(""),
        _ => out.clone(),
    };
    let files: Vec<PathBuf> = match (output::is_stdout(out), format.outputs()) {
        (true, [_]) => vec![out.clone()],
        (true, several) => {
            return Err(Error::one(
                Problem::new(
                    ErrorCode::InvalidOption,
                    format!(
                        "--format {} writes {} files; standard output holds one: name the files (-o OUT)",
                        format.name(),
                        several.len()
                    ),
                )
                .field("--output")
                .value(out.display().to_string()),
            ))
        }
        (false, exts) => exts
            .iter()
            .map(|ext| with_added_extension(&base, ext))
            .collect(),
    };
    let mut problems = Vec::new();
    for f in &files {
        if let Err(e) = output::writable(f, args.force) {
            problems.extend(e.problems);
        }
    }
    if problems.is_empty() {
        Ok((format, files))
    } else {
        Err(Error { problems })
    }
}

/// `base` with `.ext` added (keeping any dot already in its name).
fn with_added_extension(base: &Path, ext: &str) -> PathBuf {
    let mut s = base.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

fn file_type(out: &Path, message: String) -> Error {
    Error::one(
        Problem::new(ErrorCode::InvalidFileType, message)
            .field("--output")
            .value(out.display().to_string()),
    )
}
