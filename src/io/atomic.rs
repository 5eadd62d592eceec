//! Atomic file writing (SPEC §7): never overwrite without permission, never
//! leave a half-written file.

use std::fs;
use std::io::Write;
use std::path::Path;

use crate::error::{Error, ErrorCode, Problem, Result};

/// Writes `bytes` to `path` through a temporary file in the same directory
/// and a rename, so readers see the old file or the whole new one, and a run
/// interrupted at any point leaves no part of a file behind.
///
/// The file is not synced to the disk before the rename: that is left to
/// the operating system's write-back, as for any other program's output
/// (waiting for the disk took longer than rendering a frame).
///
/// An existing `path` is refused with INVALID_FILE_NAME unless `overwrite`;
/// a directory at `path` is always refused. On any failure the temporary file
/// is removed and the destination is untouched.
pub fn write_atomic(path: &Path, bytes: &[u8], overwrite: bool) -> Result<()> {
    let shown = path.display().to_string();
    if path.is_dir() {
        return Err(
            Problem::new(ErrorCode::InvalidFileName, "the output path is a directory")
                .file(shown)
                .into(),
        );
    }
    if path.exists() && !overwrite {
        return Err(Problem::new(
            ErrorCode::InvalidFileName,
            "the file exists; lightlab never overwrites a file unless --force is given",
        )
        .file(shown)
        .into());
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let io_err = |what: &str, e: std::io::Error| -> Error {
        Problem::new(ErrorCode::InvalidFileName, format!("{what}: {e}"))
            .file(shown.clone())
            .into()
    };
    let result = (|| {
        let mut f = fs::File::create(&tmp).map_err(|e| io_err("cannot create the file", e))?;
        f.write_all(bytes)
            .map_err(|e| io_err("cannot write the file", e))?;
        drop(f);
        if !overwrite && path.exists() {
            return Err(Problem::new(
                ErrorCode::InvalidFileName,
                "the file exists; lightlab never overwrites a file unless --force is given",
            )
            .file(shown.clone())
            .into());
        }
        fs::rename(&tmp, path).map_err(|e| io_err("cannot write the file", e))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}
