//! What every writing command does with what is already at its output
//! path: only a regular file is ever replaced (and only with `--force`); a
//! symlink is followed to a regular file and written through, and refused
//! when it dangles or ends elsewhere; a FIFO, a socket or a device is
//! refused with INVALID_FILE_NAME, exit status 1, a message naming the path
//! and what is there, and is left as it was.
#![cfg(unix)]

mod common;

use std::fs;
use std::os::unix::fs::{symlink, FileTypeExt};
use std::os::unix::net::UnixListener;
use std::path::Path;
use std::process::{Command, Output, Stdio};

use common::cli::{run, stderr, Dir};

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
    let err = stderr(out);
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

/// A node that is not a regular file, made in a test's folder.
#[derive(Debug, Clone, Copy)]
enum Node {
    Fifo,
    Socket,
}

#[test]
fn a_fifo_or_a_socket_is_refused_and_left_as_it_was() {
    for w in WRITERS {
        for node in [Node::Fifo, Node::Socket] {
            let dir = Dir::new(&format!("outputs-{node:?}-{}", w.name));
            let p = dir.0.join(w.file);
            // The socket's listener lives until the end of the case.
            let (_listener, words) = match node {
                Node::Fifo => {
                    mkfifo(&p);
                    (None, "is a FIFO")
                }
                Node::Socket => (Some(UnixListener::bind(&p).unwrap()), "is a socket"),
            };
            let out = w.run(&dir.0, w.file);
            assert_refused(w, &out, w.file, &[words, RULE]);
            let t = own_type(&p);
            let kept = match node {
                Node::Fifo => t.is_fifo(),
                Node::Socket => t.is_socket(),
            };
            assert!(kept, "{}: {node:?} kept", w.name);
            assert_eq!(dir.entries(), vec![w.file.to_string()], "{}", w.name);
        }
    }
}

#[test]
fn a_symlink_to_a_regular_file_is_written_through() {
    for w in WRITERS {
        let dir = Dir::new(&format!("outputs-link-{}", w.name));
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
        let err = stderr(&out);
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
        let dir = Dir::new(&format!("outputs-dangling-{}", w.name));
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
        let dir = Dir::new(&format!("outputs-link-fifo-{}", w.name));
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
            let dir = Dir::new(&format!("outputs-dev-{}", w.name));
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
        let dir = Dir::new(&format!("outputs-regular-{}", w.name));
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

impl Writer {
    /// The arguments that write to `path` with the one-file format where
    /// the name gives none (export's html).
    fn args_to(&self, path: &'static str) -> Vec<&'static str> {
        let mut args = self.args.to_vec();
        if self.name == "export" {
            args.splice(1..1, ["--format", "html"]);
        }
        args.push(path);
        args
    }
}

/// The bytes `w` writes to a file of its own.
fn file_bytes(w: &Writer) -> Vec<u8> {
    let dir = Dir::new(&format!("outputs-file-{}", w.name));
    let out = w.run(&dir.0, w.file);
    assert_eq!(out.status.code(), Some(0), "{}: {}", w.name, stderr(&out));
    fs::read(dir.0.join(w.file)).unwrap()
}

/// `-o -`, `-o /dev/stdout` and `-o /dev/fd/1` write to standard output
/// the very bytes the command writes to a file, create no file, and say so
/// on standard error.
#[test]
fn standard_output_is_written_by_any_of_its_names() {
    for w in WRITERS {
        let file = file_bytes(w);
        for (path, said) in [
            ("-", "to standard output"),
            ("/dev/stdout", "/dev/stdout"),
            ("/dev/fd/1", "/dev/fd/1"),
        ] {
            let dir = Dir::new(&format!("outputs-stdout-{}", w.name));
            let out = run(&dir.0, &w.args_to(path));
            let err = stderr(&out);
            assert_eq!(out.status.code(), Some(0), "{} -> {path}: {err}", w.name);
            assert!(out.stdout.starts_with(w.starts), "{} -> {path}", w.name);
            assert!(out.stdout == file, "{} -> {path}: the file's bytes", w.name);
            assert!(err.contains(said), "{} -> {path}: {err}", w.name);
            assert!(dir.entries().is_empty(), "{}: {:?}", w.name, dir.entries());
        }
    }
}

/// Standard output redirected to a file that exists (as a shell's `>`
/// makes it): `-o /dev/stdout` writes into it, without --force, and
/// leaves it the file it was; no other file appears.
#[test]
fn dev_stdout_redirected_to_a_file_writes_into_that_file() {
    for w in WRITERS {
        let file = file_bytes(w);
        let dir = Dir::new(&format!("outputs-redirected-{}", w.name));
        let target = dir.0.join("redirected");
        let args: Vec<&str> = w
            .args_to("/dev/stdout")
            .into_iter()
            .filter(|a| *a != "--force")
            .collect();
        let out = Command::new(common::cli::BIN)
            .args(&args)
            .current_dir(&dir.0)
            .stdin(Stdio::null())
            .stdout(fs::File::create(&target).unwrap())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{}: {}", w.name, stderr(&out));
        assert!(fs::read(&target).unwrap() == file, "{}", w.name);
        assert_eq!(dir.entries(), vec!["redirected".to_string()], "{}", w.name);
    }
}

/// What would put a second thing on standard output beside the file.
#[test]
fn a_second_output_beside_a_dash_is_refused() {
    let dir = Dir::new("outputs-stdout-second");
    let cases: [(&[&str], &str); 4] = [
        (&["lobe", "--svg", "-o", "-"], "INVALID_OPTION --svg"),
        (&["albedo", "--json", "-o", "-"], "INVALID_OPTION --json"),
        (
            &["export", "--format", "glsl", "-o", "-"],
            "INVALID_OPTION --output = -: --format glsl writes 2 files; standard output holds one",
        ),
        (
            &["export", "--format", "obj", "-o", "-"],
            "INVALID_OPTION --output = -: --format obj writes 2 files; standard output holds one",
        ),
    ];
    for (args, expected) in cases {
        let out = run(&dir.0, args);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert!(dir.entries().is_empty(), "{args:?}");
    }
}
