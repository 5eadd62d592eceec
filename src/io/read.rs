//! Reading a scene file's or a model file's text safely: bounded size,
//! text only.

use std::fs;
use std::io::Read;
use std::path::Path;

use super::jsonc::MAX_BYTES;
use crate::error::{ErrorCode, Problem, Result};

/// Reads a scene file as text.
///
/// - a path that does not exist, or cannot be opened or read: INVALID_FILE_NAME;
/// - a directory, a file over 1 MiB, binary data (NUL bytes) or text that
///   is not UTF-8: INVALID_FILE_TYPE;
/// - an empty or whitespace-only file: FILE_EMPTY.
///
/// A leading UTF-8 byte-order mark is dropped.
pub fn read_scene_text(path: &Path) -> Result<String> {
    read_text(path, &SCENE_FILE)
}

/// What kind of text file is read, for [`read_text`]'s limit and wording.
#[derive(Debug, Clone, Copy)]
pub struct TextFile {
    /// The most bytes the file may hold.
    pub max_bytes: usize,
    /// What it is, with its article, e.g. `a scene file`.
    pub what: &'static str,
    /// What it holds, e.g. `JSON text`.
    pub content: &'static str,
}

/// Scene files: JSON text, at most 1 MiB.
pub const SCENE_FILE: TextFile = TextFile {
    max_bytes: MAX_BYTES,
    what: "a scene file",
    content: "JSON text",
};

/// The size `bytes` in words: `1 MiB`, `64 KiB`.
fn size_text(bytes: usize) -> String {
    if bytes >= 1 << 20 && bytes.is_multiple_of(1 << 20) {
        format!("{} MiB", bytes >> 20)
    } else {
        format!("{} KiB", bytes >> 10)
    }
}

/// Reads a text file of kind `kind` with the rules of [`read_scene_text`]
/// (its size limit and wording those of `kind`).
pub fn read_text(path: &Path, kind: &TextFile) -> Result<String> {
    let shown = path.display().to_string();
    let fail = |code: ErrorCode, rule: String| -> crate::error::Error {
        Problem::new(code, rule).file(shown.clone()).into()
    };
    let meta = match fs::metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(fail(ErrorCode::InvalidFileName, "no such file".into()));
        }
        Err(e) => {
            return Err(fail(
                ErrorCode::InvalidFileName,
                format!("cannot read the file: {e}"),
            ))
        }
    };
    if meta.is_dir() {
        return Err(fail(
            ErrorCode::InvalidFileType,
            format!("a directory, not {}", kind.what),
        ));
    }
    let file = fs::File::open(path).map_err(|e| {
        fail(
            ErrorCode::InvalidFileName,
            format!("cannot open the file: {e}"),
        )
    })?;
    let mut bytes = Vec::new();
    file.take(kind.max_bytes as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| {
            fail(
                ErrorCode::InvalidFileName,
                format!("cannot read the file: {e}"),
            )
        })?;
    if bytes.len() > kind.max_bytes {
        return Err(fail(
            ErrorCode::InvalidFileType,
            format!(
                "larger than {}; not {}",
                size_text(kind.max_bytes),
                kind.what
            ),
        ));
    }
    if bytes.contains(&0) {
        return Err(fail(
            ErrorCode::InvalidFileType,
            format!("binary data (NUL bytes); {} is {}", kind.what, kind.content),
        ));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        fail(
            ErrorCode::InvalidFileType,
            format!(
                "not UTF-8 text (invalid byte at offset {}); {} is {}",
                e.utf8_error().valid_up_to(),
                kind.what,
                kind.content
            ),
        )
    })?;
    let text = match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    };
    if text.trim().is_empty() {
        return Err(fail(ErrorCode::FileEmpty, "the file is empty".into()));
    }
    Ok(text)
}
