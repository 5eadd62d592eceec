//! Checking `-o FILE` before any work: the format its name asks for, and
//! whether it can be written (not a directory; not an existing file unless
//! `--force`).

use std::path::Path;

use lightlab::{Error, ErrorCode, Problem};

/// A file format a subcommand writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// A PNG image (`.png`).
    Png,
    /// An SVG drawing (`.svg`).
    Svg,
}

impl Format {
    fn extension(self) -> &'static str {
        match self {
            Format::Png => "png",
            Format::Svg => "svg",
        }
    }

    fn title(self) -> &'static str {
        match self {
            Format::Png => "PNG",
            Format::Svg => "SVG",
        }
    }
}

/// The format `path` asks for among `formats` (the first when the name has
/// no extension), and whether `path` can be written; every problem found.
pub fn check(path: &Path, force: bool, formats: &[Format]) -> Result<Format, Error> {
    let mut problems = Vec::new();
    let format = match path.extension() {
        None => formats.first().copied(),
        Some(ext) => formats
            .iter()
            .copied()
            .find(|f| ext.eq_ignore_ascii_case(f.extension())),
    };
    if format.is_none() {
        let names: Vec<String> = formats
            .iter()
            .map(|f| format!("{} (.{})", f.title(), f.extension()))
            .collect();
        problems.push(
            Problem::new(
                ErrorCode::InvalidFileType,
                format!(
                    "this writes {}; name the file with that extension",
                    names.join(" or ")
                ),
            )
            .field("--output")
            .value(path.display().to_string()),
        );
    }
    if let Err(e) = writable(path, force) {
        problems.extend(e.problems);
    }
    match format {
        Some(f) if problems.is_empty() => Ok(f),
        _ => Err(Error { problems }),
    }
}

/// Whether `path` can be written: not a directory, and not an existing
/// file unless `force` (both INVALID_FILE_NAME).
pub fn writable(path: &Path, force: bool) -> Result<(), Error> {
    let shown = path.display().to_string();
    if path.is_dir() {
        return Err(Problem::new(
            ErrorCode::InvalidFileName,
            "the output path is a directory; name a file to write",
        )
        .file(shown)
        .into());
    }
    if !force && path.exists() {
        return Err(Problem::new(
            ErrorCode::InvalidFileName,
            "the file exists; lightlab never overwrites a file unless --force is given",
        )
        .file(shown)
        .into());
    }
    Ok(())
}
