//! Checking `-o FILE` before any work: the format its name asks for, and
//! whether it can be written (not a directory; not an existing file unless
//! `--force`); and writing it, or standard output for `-o -`.

use std::path::Path;

use lightlab::io::atomic::{destination, Refusal};
use lightlab::{Error, ErrorCode, Problem};

/// The output name that means standard output (`-o -`).
pub const STDOUT: &str = "-";

/// Whether `path` names standard output: `-`, or a path that leads to the
/// very file standard output is open on (`/dev/stdout`, `/dev/fd/1`, or
/// the file the shell redirected it to). That file is written as it is,
/// never replaced: it is the one the caller opened for the output.
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == STDOUT || is_open_as_stdout(path)
}

/// Whether what `path` leads to (through symlinks) is the file open as
/// standard output: the same device and inode.
#[cfg(unix)]
fn is_open_as_stdout(path: &Path) -> bool {
    match (rustix::fs::stat(path), rustix::fs::fstat(std::io::stdout())) {
        (Ok(there), Ok(out)) => there.st_dev == out.st_dev && there.st_ino == out.st_ino,
        _ => false,
    }
}

#[cfg(not(unix))]
fn is_open_as_stdout(_path: &Path) -> bool {
    false
}

/// The output as said after "wrote": the path, or "to standard output" for
/// `-`.
pub fn shown(path: &Path) -> String {
    if path.as_os_str() == STDOUT {
        "to standard output".to_string()
    } else {
        path.display().to_string()
    }
}

/// Says what was written: on standard output, or on standard error when
/// standard output holds the file itself.
pub fn announce(path: &Path, line: std::fmt::Arguments<'_>) {
    if is_stdout(path) {
        errln!("{line}");
    } else {
        outln!("{line}");
    }
}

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
/// `force`; everything else is refused with INVALID_FILE_NAME. Standard
/// output (see [`is_stdout`]) can always be written.
pub fn writable(path: &Path, force: bool) -> Result<(), Error> {
    if is_stdout(path) {
        return Ok(());
    }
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

/// Writes `bytes` to standard output (see [`is_stdout`]), otherwise to `path`
/// atomically. What is there is looked at again first (see [`writable`]),
/// so that a refusal is in the command line's words unless the path
/// changes in between.
pub fn write(path: &Path, bytes: &[u8], force: bool) -> Result<(), Error> {
    if is_stdout(path) {
        super::stdio::write_bytes(bytes);
        return Ok(());
    }
    writable(path, force)?;
    lightlab::io::write_atomic(path, bytes, force)
}
