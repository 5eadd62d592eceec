//! Checking `-o FILE` before any work: the format its name asks for, and
//! whether it can be written (not a directory; not an existing file unless
//! `--force`).

use std::path::Path;

use lightlab::io::atomic::{destination, Refusal};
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

/// Whether `path` can be written (see `lightlab::io::atomic::destination`):
/// nothing there, or a regular file (a symlink's target included) with
/// `force`; everything else is refused with INVALID_FILE_NAME.
pub fn writable(path: &Path, force: bool) -> Result<(), Error> {
    match destination(path, force) {
        Ok(_) => Ok(()),
        Err(r) => Err(refusal(path, r)),
    }
}

/// The refusal in the command line's words: `--force` for the library's
/// `overwrite` argument.
fn refusal(path: &Path, r: Refusal) -> Error {
    let rule = match &r {
        Refusal::Exists => {
            "the file exists; lightlab never overwrites a file unless --force is given".to_string()
        }
        Refusal::Directory
        | Refusal::NotRegular { .. }
        | Refusal::Dangling { .. }
        | Refusal::Unreadable(_) => r.rule(),
    };
    Problem::new(ErrorCode::InvalidFileName, rule)
        .file(path.display().to_string())
        .into()
}

/// Writes `bytes` to `path` atomically. What is there is looked at again
/// first (see [`writable`]), so that a refusal is in the command line's
/// words unless the path changes in between.
pub fn write(path: &Path, bytes: &[u8], force: bool) -> Result<(), Error> {
    writable(path, force)?;
    lightlab::io::write_atomic(path, bytes, force)
}
