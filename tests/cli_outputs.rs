//! What every writing command does with what is already at its output
//! path: only a regular file is ever replaced (and only with `--force`); a
//! symlink is followed to a regular file and written through, and refused
//! when it dangles or ends elsewhere; a FIFO, a socket or a device is
//! refused with INVALID_FILE_NAME, exit status 1, a message naming the path
//! and what is there, and is left as it was.
#![cfg(unix)]

use std::fs;
use std::os::unix::fs::{symlink, FileTypeExt};
use std::os::unix::net::UnixListener;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_lightlab");

/// A folder of its own for one test, removed afterwards.
struct Dir(PathBuf);

impl Dir {
    fn new(tag: &str) -> Dir {
        let p = std::env::temp_dir().join(format!("lightlab-outputs-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&p);
        fs::create_dir_all(&p).unwrap();
        Dir(p)
    }

    /// The names in the folder, sorted.
    fn entries(&self) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(&self.0)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }
}

impl Drop for Dir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .expect("run lightlab")
}

/// A writing command: its name, its arguments before the output path (the
/// path goes last, after `-o` where the command has it), the output's file
/// name, and how the bytes it writes begin.
struct Writer {
    name: &'static str,
    args: &'static [&'static str],
    file: &'static str,
    starts: &'static [u8],
}

const PNG: &[u8] = b"\x89PNG\r\n\x1a\n";

const WRITERS: &[Writer] = &[
    Writer {
        name: "render",
        args: &["render", "--size", "16x12", "--force", "-o"],
        file: "out.png",
        starts: PNG,
    },
    Writer {
        name: "compare",
        args: &["compare", "--size", "16x12", "--force", "-o"],
        file: "out.png",
        starts: PNG,
    },
    Writer {
        name: "lobe",
        args: &["lobe", "--force", "-o"],
        file: "out.png",
        starts: PNG,
    },
    Writer {
        name: "albedo",
        args: &["albedo", "--force", "-o"],
        file: "out.png",
        starts: PNG,
    },
    Writer {
        name: "export",
        args: &["export", "--force", "-o"],
        file: "out.html",
        starts: b"<!",
    },
    Writer {
        name: "init",
        args: &["init", "--force"],
        file: "out.json",
        starts: b"{",
    },
];

impl Writer {
    fn run(&self, dir: &Path, path: &str) -> Output {
        let mut args = self.args.to_vec();
        args.push(path);
        run(dir, &args)
    }

    fn run_without_force(&self, dir: &Path, path: &str) -> Output {
        let mut args: Vec<&str> = self
            .args
            .iter()
            .copied()
            .filter(|a| *a != "--force")
            .collect();
        args.push(path);
        run(dir, &args)
    }
}

/// The file type at `p`, its own (a symlink is not followed).
fn own_type(p: &Path) -> fs::FileType {
    fs::symlink_metadata(p).unwrap().file_type()
}

fn mkfifo(p: &Path) {
    let st = Command::new("mkfifo").arg(p).status().expect("mkfifo");
    assert!(st.success(), "mkfifo {}", p.display());
}

/// Asserts a refusal: exit status 1, INVALID_FILE_NAME naming `path`, and
/// each of `words` in the message; nothing written to standard output's
/// "wrote" line.
fn assert_refused(w: &Writer, out: &Output, path: &str, words: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{} -> {path}: {err}", w.name);
    let line = format!("INVALID_FILE_NAME {path}: ");
    assert!(err.contains(&line), "{} -> {path}: {err}", w.name);
    for word in words {
        assert!(
            err.contains(word),
            "{} -> {path}: {word:?} in {err}",
            w.name
        );
    }
    assert!(
        !String::from_utf8_lossy(&out.stdout).contains("wrote"),
        "{}: {}",
        w.name,
        String::from_utf8_lossy(&out.stdout)
    );
}

const RULE: &str = "only a regular file is ever replaced by a write";

#[test]
fn a_fifo_is_refused_and_left_a_fifo() {
    for w in WRITERS {
        let dir = Dir::new(&format!("fifo-{}", w.name));
        let p = dir.0.join(w.file);
        mkfifo(&p);
        let out = w.run(&dir.0, w.file);
        assert_refused(w, &out, w.file, &["is a FIFO", RULE]);
        assert!(own_type(&p).is_fifo(), "{}", w.name);
        assert_eq!(dir.entries(), vec![w.file.to_string()], "{}", w.name);
    }
}

#[test]
fn a_socket_is_refused_and_left_a_socket() {
    for w in WRITERS {
        let dir = Dir::new(&format!("socket-{}", w.name));
        let p = dir.0.join(w.file);
        let _listener = UnixListener::bind(&p).expect("bind a unix socket");
        let out = w.run(&dir.0, w.file);
        assert_refused(w, &out, w.file, &["is a socket", RULE]);
        assert!(own_type(&p).is_socket(), "{}", w.name);
        assert_eq!(dir.entries(), vec![w.file.to_string()], "{}", w.name);
    }
}

#[test]
fn a_symlink_to_a_regular_file_is_written_through() {
    for w in WRITERS {
        let dir = Dir::new(&format!("link-{}", w.name));
        fs::create_dir(dir.0.join("elsewhere")).unwrap();
        let target = dir.0.join("elsewhere").join(w.file);
        fs::write(&target, b"old bytes").unwrap();
        let link = dir.0.join(w.file);
        symlink(Path::new("elsewhere").join(w.file), &link).unwrap();

        // Without --force the file it names is not replaced.
        let out = w.run_without_force(&dir.0, w.file);
        assert_refused(w, &out, w.file, &["the file exists", "--force"]);
        assert_eq!(fs::read(&target).unwrap(), b"old bytes", "{}", w.name);

        let out = w.run(&dir.0, w.file);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{}: {err}", w.name);
        assert!(own_type(&link).is_symlink(), "{}: still a symlink", w.name);
        assert_eq!(
            fs::read_link(&link).unwrap(),
            Path::new("elsewhere").join(w.file),
            "{}: pointing where it did",
            w.name
        );
        let bytes = fs::read(&target).unwrap();
        assert!(
            bytes.starts_with(w.starts),
            "{}: the target holds the new bytes",
            w.name
        );
        assert!(own_type(&target).is_file(), "{}", w.name);
        // No temporary file left in either folder.
        assert_eq!(
            dir.entries(),
            vec!["elsewhere".to_string(), w.file.to_string()]
        );
        let inner: Vec<_> = fs::read_dir(dir.0.join("elsewhere")).unwrap().collect();
        assert_eq!(inner.len(), 1, "{}", w.name);
    }
}

#[test]
fn a_dangling_symlink_is_refused_and_left_dangling() {
    for w in WRITERS {
        let dir = Dir::new(&format!("dangling-{}", w.name));
        let link = dir.0.join(w.file);
        symlink("nowhere/at-all", &link).unwrap();
        let out = w.run(&dir.0, w.file);
        assert_refused(
            w,
            &out,
            w.file,
            &["a symlink to nowhere/at-all", "does not exist"],
        );
        assert!(own_type(&link).is_symlink(), "{}", w.name);
        assert!(!dir.0.join("nowhere").exists(), "{}", w.name);
        assert_eq!(dir.entries(), vec![w.file.to_string()], "{}", w.name);
    }
}

#[test]
fn a_symlink_to_a_fifo_or_a_device_is_refused_and_both_are_left() {
    for w in WRITERS {
        let dir = Dir::new(&format!("link-fifo-{}", w.name));
        let fifo = dir.0.join("pipe");
        mkfifo(&fifo);
        let link = dir.0.join(w.file);
        symlink("pipe", &link).unwrap();
        let out = w.run(&dir.0, w.file);
        assert_refused(
            w,
            &out,
            w.file,
            &["a symlink to pipe, which is a FIFO", RULE],
        );
        assert!(own_type(&link).is_symlink(), "{}", w.name);
        assert!(own_type(&fifo).is_fifo(), "{}", w.name);

        let dev = dir.0.join(format!("null-{}", w.file));
        symlink("/dev/null", &dev).unwrap();
        let name = dev.file_name().unwrap().to_str().unwrap();
        let out = w.run(&dir.0, name);
        assert_refused(
            w,
            &out,
            name,
            &["a symlink to /dev/null, which is a character device", RULE],
        );
        assert!(own_type(&dev).is_symlink(), "{}", w.name);
        assert!(own_type(Path::new("/dev/null")).is_char_device());
    }
}

#[test]
fn a_character_device_is_refused_and_left_a_device() {
    // Export adds its format's extension to a name without one, so it never
    // names a device directly (its symlink case is above).
    for w in WRITERS.iter().filter(|w| w.name != "export") {
        for dev in ["/dev/null", "/dev/full"] {
            let dir = Dir::new(&format!("dev-{}", w.name));
            let out = w.run(&dir.0, dev);
            assert_refused(w, &out, dev, &["is a character device", RULE]);
            assert!(own_type(Path::new(dev)).is_char_device(), "{dev}");
            assert!(dir.entries().is_empty(), "{}", w.name);
        }
    }
}

#[test]
fn a_regular_file_is_replaced_only_with_force() {
    for w in WRITERS {
        let dir = Dir::new(&format!("regular-{}", w.name));
        let p = dir.0.join(w.file);
        fs::write(&p, b"old bytes").unwrap();
        let out = w.run_without_force(&dir.0, w.file);
        assert_refused(w, &out, w.file, &["the file exists", "--force"]);
        assert_eq!(fs::read(&p).unwrap(), b"old bytes", "{}", w.name);
        let out = w.run(&dir.0, w.file);
        assert_eq!(out.status.code(), Some(0), "{}", w.name);
        assert!(fs::read(&p).unwrap().starts_with(w.starts), "{}", w.name);
        assert_eq!(dir.entries(), vec![w.file.to_string()], "{}", w.name);
    }
}
