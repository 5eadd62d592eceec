//! Reading a scene file's text safely: bounded size, text only.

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
            "a directory, not a scene file".into(),
        ));
    }
    let file = fs::File::open(path).map_err(|e| {
        fail(
            ErrorCode::InvalidFileName,
            format!("cannot open the file: {e}"),
        )
    })?;
    let mut bytes = Vec::new();
    file.take(MAX_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| {
            fail(
                ErrorCode::InvalidFileName,
                format!("cannot read the file: {e}"),
            )
        })?;
    if bytes.len() > MAX_BYTES {
        return Err(fail(
            ErrorCode::InvalidFileType,
            format!("larger than {} MiB; not a scene file", MAX_BYTES >> 20),
        ));
    }
    if bytes.contains(&0) {
        return Err(fail(
            ErrorCode::InvalidFileType,
            "binary data (NUL bytes); a scene file is JSON text".into(),
        ));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        fail(
            ErrorCode::InvalidFileType,
            format!(
                "not UTF-8 text (invalid byte at offset {}); a scene file is JSON text",
                e.utf8_error().valid_up_to()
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
