//! Atomic file writing (docs/SCENE_FORMAT.md#error-codes): never overwrite without permission, never
//! leave a half-written file, leave no temporary file behind, and replace
//! nothing but a regular file.
//!
//! What is at the destination decides ([`destination`]): nothing, or a
//! regular file that may be overwritten, is written; a symlink is followed to
//! its final target, which is written in its own directory (the link stays a
//! link) when it is a regular file and refused otherwise; a directory, a
//! device, a FIFO or a socket is refused, so that a rename never puts a file
//! where one of them was.
//!
//! On Linux the data is written to an unnamed file in the destination's
//! directory (`O_TMPFILE`), which gets a name only once it is complete: a
//! new file is linked into place, which fails (and so refuses) if the name
//! was taken meanwhile; a file that may be replaced is linked as
//! `.NAME.PID.tmp` and renamed over the destination. A process killed while
//! writing leaves nothing: an unnamed file disappears with its process.
//!
//! Elsewhere, and where the file system has no unnamed files, the data goes
//! to `.NAME.PID.tmp` directly and is renamed into place. A temporary file
//! left by a process that no longer exists (killed between writing and
//! renaming) is removed by the next write of the same destination.
//!
//! For tests, the environment variable `LIGHTLAB_TEST_PAUSE_WRITE` makes a
//! write stop for good once its data is written and synced, before it is
//! given the destination's name, after printing `lightlab: write paused` on
//! standard error; `LIGHTLAB_TEST_PORTABLE_WRITE` makes a write take the
//! portable path (a named temporary file) on every system.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Error, ErrorCode, Problem, Result};

/// The environment variable that pauses a write before it is named.
pub const PAUSE_VAR: &str = "LIGHTLAB_TEST_PAUSE_WRITE";
/// The environment variable that makes a write use a named temporary file.
pub const PORTABLE_VAR: &str = "LIGHTLAB_TEST_PORTABLE_WRITE";

/// Writes `bytes` to `path` through a temporary file in the same directory,
/// so readers see the old file or the whole new one.
///
/// Only a regular file is ever replaced, and only when `overwrite`: what
/// else may be at `path` is refused as [`destination`] says, with
/// INVALID_FILE_NAME. A symlink is followed, and its final target written
/// in the target's own directory. On any failure the destination is
/// untouched and no temporary file remains.
pub fn write_atomic(path: &Path, bytes: &[u8], overwrite: bool) -> Result<()> {
    let dest = destination(path, overwrite).map_err(|r| r.into_error(path))?;
    let target = Target::new(&dest);
    sweep_stale(&target.dir, &target.name);
    #[cfg(target_os = "linux")]
    if std::env::var_os(PORTABLE_VAR).is_none() {
        if let Some(done) = unnamed::write(&target, bytes, overwrite) {
            return done;
        }
    }
    write_named(&target, bytes, overwrite)
}

/// Why a path cannot be written (see [`destination`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    /// A directory is there (or a symlink's target is one).
    Directory,
    /// A regular file is there (or a symlink to one), and overwriting was
    /// not asked for.
    Exists,
    /// Something that is not a regular file is there: `kind` says what
    /// ("a FIFO"), `link` the symlink's own target when `path` is one.
    NotRegular {
        /// What is there, with its article.
        kind: &'static str,
        /// Where the symlink at the path points, when it is one.
        link: Option<PathBuf>,
    },
    /// A symlink whose target does not exist.
    Dangling {
        /// Where it points.
        link: PathBuf,
    },
    /// The path cannot be looked at.
    Unreadable(String),
}

impl Refusal {
    /// The rule broken, in words (speaking of the `overwrite` argument for
    /// [`Refusal::Exists`]; a command line gives its own flag instead).
    pub fn rule(&self) -> String {
        match self {
            Refusal::Directory => "the output path is a directory; name a file to write".into(),
            Refusal::Exists => {
                "the file exists; it is replaced only when the `overwrite` argument is true".into()
            }
            Refusal::NotRegular { kind, link } => {
                let what = match link {
                    Some(l) => format!("a symlink to {}, which is {kind}", l.display()),
                    None => (*kind).to_string(),
                };
                format!("the output path is {what}; only a regular file is ever replaced by a write")
            }
            Refusal::Dangling { link } => format!(
                "the output path is a symlink to {}, which does not exist; a symlink is written through only to a regular file",
                link.display()
            ),
            Refusal::Unreadable(why) => format!("cannot look at the output path: {why}"),
        }
    }

    /// The refusal as an error about `path` (INVALID_FILE_NAME).
    pub fn into_error(self, path: &Path) -> Error {
        Problem::new(ErrorCode::InvalidFileName, self.rule())
            .file(path.display().to_string())
            .into()
    }
}

/// The file a write of `path` goes to, or why none may: `path` itself when
/// nothing is there, or a regular file is there and `overwrite`; a
/// symlink's final target when that is a regular file and `overwrite`.
/// A directory, a device, a FIFO or a socket (at `path` or at the end of
/// its symlinks) is always refused, and so is a dangling symlink; an
/// existing regular file is refused unless `overwrite`.
pub fn destination(path: &Path, overwrite: bool) -> std::result::Result<PathBuf, Refusal> {
    let unreadable = |e: std::io::Error| Refusal::Unreadable(e.to_string());
    let own = match fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(path.to_path_buf()),
        Err(e) => return Err(unreadable(e)),
    };
    let link = if own.file_type().is_symlink() {
        Some(fs::read_link(path).map_err(unreadable)?)
    } else {
        None
    };
    let meta = match &link {
        None => own,
        Some(l) => match fs::metadata(path) {
            Ok(m) => m,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(Refusal::Dangling { link: l.clone() })
            }
            Err(e) => return Err(unreadable(e)),
        },
    };
    match kind(&meta.file_type()) {
        Kind::Regular if !overwrite => Err(Refusal::Exists),
        Kind::Regular => match link {
            None => Ok(path.to_path_buf()),
            Some(_) => fs::canonicalize(path).map_err(unreadable),
        },
        Kind::Directory => Err(Refusal::Directory),
        Kind::Other(kind) => Err(Refusal::NotRegular { kind, link }),
    }
}

/// What a file is, as far as replacing it goes.
enum Kind {
    Regular,
    Directory,
    /// Anything else, named with its article ("a FIFO").
    Other(&'static str),
}

fn kind(t: &fs::FileType) -> Kind {
    if t.is_file() {
        return Kind::Regular;
    }
    if t.is_dir() {
        return Kind::Directory;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let named = [
            (t.is_char_device(), "a character device"),
            (t.is_block_device(), "a block device"),
            (t.is_fifo(), "a FIFO (named pipe)"),
            (t.is_socket(), "a socket"),
            (t.is_symlink(), "a symlink"),
        ];
        if let Some((_, name)) = named.iter().find(|(is, _)| *is) {
            return Kind::Other(name);
        }
    }
    Kind::Other("not a regular file")
}

/// Refuses, just before a temporary file takes its name, a destination
/// that has meanwhile become something other than a regular file.
fn still_replaceable(target: &Target) -> Result<()> {
    match fs::symlink_metadata(target.path) {
        Ok(m) => match kind(&m.file_type()) {
            Kind::Regular => Ok(()),
            Kind::Directory => Err(Refusal::Directory.into_error(target.path)),
            Kind::Other(kind) => {
                Err(Refusal::NotRegular { kind, link: None }.into_error(target.path))
            }
        },
        Err(_) => Ok(()),
    }
}

/// The destination of a write, and the names around it.
struct Target<'p> {
    path: &'p Path,
    /// The directory holding it (`.` for a bare file name).
    dir: PathBuf,
    /// Its file name.
    name: String,
    /// The temporary name this process uses for it.
    tmp: PathBuf,
}

impl<'p> Target<'p> {
    fn new(path: &'p Path) -> Self {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = dir.join(temp_name(&name, std::process::id()));
        Target {
            path,
            dir,
            name,
            tmp,
        }
    }

    fn problem(&self, rule: impl Into<String>) -> Error {
        Problem::new(ErrorCode::InvalidFileName, rule)
            .file(self.path.display().to_string())
            .into()
    }

    fn exists(&self) -> Error {
        Refusal::Exists.into_error(self.path)
    }

    fn io(&self, what: &str, e: std::io::Error) -> Error {
        self.problem(format!("{what}: {e}"))
    }
}

/// `.NAME.PID.tmp`: the temporary name of a write of `name` by process `pid`.
fn temp_name(name: &str, pid: u32) -> String {
    format!(".{name}.{pid}.tmp")
}

/// The process id in `file` when it is a temporary name for `name`.
fn temp_pid(file: &str, name: &str) -> Option<u32> {
    let rest = file.strip_prefix('.')?.strip_prefix(name)?;
    let digits = rest.strip_prefix('.')?.strip_suffix(".tmp")?;
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok()
}

/// Removes the temporary files for `name` in `dir` whose process no longer
/// exists. Best effort: a failure leaves the file for a later write.
fn sweep_stale(dir: &Path, name: &str) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let own = std::process::id();
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(pid) = file.to_str().and_then(|f| temp_pid(f, name)) else {
            continue;
        };
        if pid != own && !process_exists(pid) {
            let _ = fs::remove_file(entry.path());
        }
    }
}

/// Whether a process with this id exists (on systems that cannot tell,
/// always true, so nothing is removed).
fn process_exists(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Some(pid) = i32::try_from(pid)
            .ok()
            .and_then(rustix::process::Pid::from_raw)
        else {
            return true;
        };
        // Signal 0 only asks: "no such process" is the one answer meaning gone
        // (a process of another user answers "not permitted").
        rustix::process::test_kill_process(pid) != Err(rustix::io::Errno::SRCH)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// The test hook: with [`PAUSE_VAR`] set, stops here for good.
fn pause_if_asked() {
    if std::env::var_os(PAUSE_VAR).is_some() {
        eprintln!("lightlab: write paused");
        loop {
            std::thread::park();
        }
    }
}

/// Makes the directory's new entry durable (best effort).
fn sync_dir(dir: &Path) {
    if let Ok(d) = fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

/// The portable path: a named temporary file, then a rename.
fn write_named(target: &Target, bytes: &[u8], overwrite: bool) -> Result<()> {
    let tmp = &target.tmp;
    let result = (|| {
        let mut f = fs::File::create(tmp).map_err(|e| target.io("cannot create the file", e))?;
        f.write_all(bytes)
            .map_err(|e| target.io("cannot write the file", e))?;
        f.sync_all()
            .map_err(|e| target.io("cannot write the file", e))?;
        drop(f);
        pause_if_asked();
        if !overwrite && target.path.exists() {
            return Err(target.exists());
        }
        still_replaceable(target)?;
        fs::rename(tmp, target.path).map_err(|e| target.io("cannot write the file", e))
    })();
    if result.is_err() {
        let _ = fs::remove_file(tmp);
    } else {
        sync_dir(&target.dir);
    }
    result
}

/// Linux: an unnamed file (`O_TMPFILE`), named once complete.
#[cfg(target_os = "linux")]
mod unnamed {
    use std::fs;
    use std::io::Write;
    use std::os::fd::AsRawFd;

    use rustix::fs::{linkat, openat, AtFlags, Mode, OFlags, CWD};
    use rustix::io::Errno;

    use super::{pause_if_asked, still_replaceable, sync_dir, Target};
    use crate::error::Result;

    /// Writes through an unnamed file; `None` when this system or file
    /// system has none (the caller then takes the portable path).
    pub(super) fn write(target: &Target, bytes: &[u8], overwrite: bool) -> Option<Result<()>> {
        // Naming an unnamed file goes through /proc/self/fd.
        if !std::path::Path::new("/proc/self/fd").is_dir() {
            return None;
        }
        let flags = OFlags::WRONLY | OFlags::TMPFILE | OFlags::CLOEXEC;
        let fd = match openat(CWD, &target.dir, flags, Mode::from_raw_mode(0o666)) {
            Ok(fd) => fd,
            // No O_TMPFILE here (EISDIR is what kernels without it answer).
            Err(Errno::OPNOTSUPP | Errno::ISDIR | Errno::INVAL | Errno::NOSYS) => return None,
            Err(e) => return Some(Err(target.io("cannot create the file", e.into()))),
        };
        let mut f = fs::File::from(fd);
        Some(name(target, &mut f, bytes, overwrite))
    }

    fn name(target: &Target, f: &mut fs::File, bytes: &[u8], overwrite: bool) -> Result<()> {
        f.write_all(bytes)
            .map_err(|e| target.io("cannot write the file", e))?;
        f.sync_all()
            .map_err(|e| target.io("cannot write the file", e))?;
        pause_if_asked();
        let fd_path = format!("/proc/self/fd/{}", f.as_raw_fd());
        let link = |to: &std::path::Path| linkat(CWD, &fd_path, CWD, to, AtFlags::SYMLINK_FOLLOW);
        if !overwrite {
            // Linking fails if the name exists: no file is ever replaced.
            return match link(target.path) {
                Ok(()) => {
                    sync_dir(&target.dir);
                    Ok(())
                }
                Err(Errno::EXIST) => Err(target.exists()),
                Err(e) => Err(target.io("cannot write the file", e.into())),
            };
        }
        // A link cannot replace a file; a rename can.
        let tmp = &target.tmp;
        let mut linked = link(tmp);
        if linked == Err(Errno::EXIST) {
            // Left by an earlier process with this id: not a live write.
            let _ = fs::remove_file(tmp);
            linked = link(tmp);
        }
        let result = linked
            .map_err(|e| target.io("cannot write the file", e.into()))
            .and_then(|()| still_replaceable(target))
            .and_then(|()| {
                fs::rename(tmp, target.path).map_err(|e| target.io("cannot write the file", e))
            });
        match result {
            Ok(()) => {
                sync_dir(&target.dir);
                Ok(())
            }
            Err(e) => {
                let _ = fs::remove_file(tmp);
                Err(e)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporary_names() {
        assert_eq!(temp_name("a.png", 42), ".a.png.42.tmp");
        assert_eq!(temp_pid(".a.png.42.tmp", "a.png"), Some(42));
        assert_eq!(temp_pid(".a.png.tmp", "a.png"), None);
        assert_eq!(temp_pid(".a.png.4x.tmp", "a.png"), None);
        assert_eq!(temp_pid(".b.png.42.tmp", "a.png"), None);
        assert_eq!(temp_pid(".a.png.42.tmp.x", "a.png"), None);
    }

    #[test]
    fn this_process_exists() {
        assert!(process_exists(std::process::id()));
    }
}
