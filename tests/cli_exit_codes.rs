//! The exit status of every subcommand, as the README's table says: 0
//! success; 2 invalid input (a scene with problems, an unknown flag, a
//! flag's value or combination refused); 1 anything else (a scene file that
//! does not exist, an output that exists or is a directory, a write that
//! fails, a port in use, standard output that cannot be written). Each
//! refusal also names its code and flag, and writes nothing. A reader of
//! standard output that goes away ends a command quietly, with 0.

use std::fs;
use std::path::Path;
use std::process::{Command, Output, Stdio};

mod common;

use common::{run, Scratch, BIN};

/// A scene whose only problem is an object outside the room.
const BAD_SCENE: &str = r#"{
  "Height": 10, "Width": 10, "Depth": 10,
  "LightingModel": "Phong", "ShadingModel": "Gouraud",
  "Object": {"type": "sphere", "position": [50, 1, 5]}
}"#;

/// A scratch folder holding a folder `a-dir` and the scene `bad.json`.
fn fixture(tag: &str) -> Scratch {
    let dir = Scratch::new(tag);
    fs::create_dir_all(dir.join("a-dir")).unwrap();
    fs::write(dir.join("bad.json"), BAD_SCENE).unwrap();
    dir
}

/// (arguments, exit status, text the error must hold).
type Case = (&'static [&'static str], i32, &'static str);

/// Every subcommand with a bad flag, a bad scene and a missing file (where
/// it reads one), and the other refusals of the table.
const CASES: &[Case] = &[
    // render
    (
        &["render", "--size", "0x10"],
        2,
        "NO_DATA_TO_WRITE --size = 0x10",
    ),
    (
        &["render", "--size", "9000x10"],
        2,
        "IMAGE_TOO_LARGE --size = 9000x10",
    ),
    (&["render", "--bogus"], 2, "--bogus"),
    (
        &["render", "-o", "out.jpg"],
        2,
        "INVALID_FILE_TYPE --output = out.jpg",
    ),
    (
        &["render", "bad.json"],
        2,
        "INVALID_OBJECT_POSITION bad.json",
    ),
    (
        &["render", "missing.json"],
        1,
        "INVALID_FILE_NAME missing.json",
    ),
    (
        &["render", "-o", "a-dir"],
        1,
        "INVALID_FILE_NAME a-dir: the output path is a directory",
    ),
    (
        &["render", "-o", "a-dir", "--force"],
        1,
        "the output path is a directory",
    ),
    (
        &["render", "-o", "no-dir/x.png", "--size", "8x8"],
        1,
        "INVALID_FILE_NAME no-dir/x.png",
    ),
    // compare
    (
        &["compare", "--by", "shading", "--shading", "gouraud"],
        2,
        "INVALID_OPTION --shading = gouraud",
    ),
    (
        &["compare", "--by", "lighting", "--lighting", "phong"],
        2,
        "INVALID_OPTION --lighting = phong",
    ),
    (
        &["compare", "--size", "8192x8192", "--by", "both"],
        2,
        "IMAGE_TOO_LARGE --size = 8192x8192",
    ),
    (
        &["compare", "--size", "0x10"],
        2,
        "NO_DATA_TO_WRITE --size = 0x10",
    ),
    (
        &["compare", "-o", "c.jpg"],
        2,
        "INVALID_FILE_TYPE --output = c.jpg",
    ),
    (
        &["compare", "bad.json"],
        2,
        "INVALID_OBJECT_POSITION bad.json",
    ),
    (
        &["compare", "missing.json"],
        1,
        "INVALID_FILE_NAME missing.json",
    ),
    (
        &["compare", "-o", "a-dir"],
        1,
        "the output path is a directory",
    ),
    // explain
    (
        &["explain", "--pixel", "1,2,3"],
        2,
        "TYPE_MISMATCH --pixel = 1,2,3",
    ),
    (
        &["explain", "--pixel", "1,1", "--size", "0x10"],
        2,
        "NO_DATA_TO_WRITE --size = 0x10",
    ),
    (
        &["explain", "--pixel", "5000,5000"],
        2,
        "the pixel must lie in the 800x600 picture",
    ),
    (
        &["explain", "--pixel", "1,1", "bad.json"],
        2,
        "INVALID_OBJECT_POSITION bad.json",
    ),
    (
        &["explain", "--pixel", "1,1", "missing.json"],
        1,
        "INVALID_FILE_NAME missing.json",
    ),
    // check
    (&["check", "--bogus", "bad.json"], 2, "--bogus"),
    (&["check"], 2, "<SCENE>"),
    (
        &["check", "bad.json"],
        2,
        "INVALID_OBJECT_POSITION bad.json",
    ),
    (
        &["check", "missing.json"],
        1,
        "INVALID_FILE_NAME missing.json",
    ),
    // init
    (&["init", "--bogus", "s.json"], 2, "--bogus"),
    (
        &["init", "bad.json"],
        1,
        "INVALID_FILE_NAME bad.json: the file exists",
    ),
    (
        &["init", "a-dir"],
        1,
        "INVALID_FILE_NAME a-dir: the output path is a directory",
    ),
    (
        &["init", "no-dir/s.json"],
        1,
        "INVALID_FILE_NAME no-dir/s.json",
    ),
    // lobe
    (
        &["lobe", "--size", "10x10", "-o", "l.png"],
        2,
        "NO_DATA_TO_WRITE --size = 10x10",
    ),
    (
        &["lobe", "-o", "l.jpg"],
        2,
        "INVALID_FILE_TYPE --output = l.jpg",
    ),
    (&["lobe", "--ka", "2"], 2, "--ka = 2"),
    (
        &["lobe", "-o", "a-dir"],
        1,
        "the output path is a directory",
    ),
    (
        &["lobe", "-o", "no-dir/l.png"],
        1,
        "INVALID_FILE_NAME no-dir/l.png",
    ),
    // serve (each refused before it listens)
    (
        &["serve", "--host", "0.0.0.0x", "--port", "0"],
        2,
        "INVALID_OPTION --host = 0.0.0.0x",
    ),
    (&["serve", "--port", "70000"], 2, "--port"),
    (
        &["serve", "bad.json", "--port", "0"],
        2,
        "INVALID_OBJECT_POSITION bad.json",
    ),
    (
        &["serve", "missing.json", "--port", "0"],
        1,
        "INVALID_FILE_NAME missing.json",
    ),
    // bench (refused before it measures)
    (
        &["bench", "--only", "no such case"],
        2,
        "INVALID_OPTION --only = no such case",
    ),
    (&["bench", "--frames", "0"], 2, "--frames"),
    (&["bench", "--threads", "0"], 2, "--threads"),
    (&["bench", "--isa", "mmx"], 2, "--isa"),
    // model
    (
        &["model", "show", "phongg"],
        2,
        "INVALID_LIGHTING_MODEL NAME = phongg",
    ),
    (
        &["model", "check", "bad.json"],
        2,
        "MODEL_PARSE_ERROR bad.json:1:1",
    ),
    (
        &["model", "check", "missing.brdf"],
        1,
        "INVALID_FILE_NAME missing.brdf",
    ),
    (&["model", "bogus"], 2, "bogus"),
];

#[test]
fn every_subcommand_exits_as_the_readme_says() {
    let dir = fixture("table");
    let before = dir.entries();
    let mut failures = Vec::new();
    for (args, status, says) in CASES {
        let out = run(&dir.0, args);
        let err = String::from_utf8_lossy(&out.stderr);
        if out.status.code() != Some(*status) || !err.contains(says) {
            failures.push(format!(
                "{args:?}: exit {:?} (want {status}), stderr:\n{err}(want it to hold {says:?})",
                out.status.code()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(dir.entries(), before, "a refused run wrote something");
    // Every subcommand is in the table.
    for sub in [
        "render", "serve", "bench", "check", "init", "explain", "compare", "lobe", "model",
    ] {
        let n = CASES.iter().filter(|(a, _, _)| a[0] == sub).count();
        assert!(n >= 2, "{sub} has {n} cases");
    }
}

#[test]
fn a_port_in_use_is_exit_1() {
    let dir = fixture("port");
    let busy = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = busy.local_addr().unwrap().port().to_string();
    let out = run(&dir.0, &["serve", "--host", "127.0.0.1", "--port", &port]);
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot listen"));
}

#[test]
fn problems_of_several_flags_are_reported_together() {
    let dir = fixture("together");
    let out = run(&dir.0, &["render", "--size", "0x10", "-o", "out.jpg"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--size") && err.contains("out.jpg"), "{err}");
    let out = run(
        &dir.0,
        &[
            "compare",
            "--by",
            "both",
            "--lighting",
            "phong",
            "--shading",
            "flat",
            "--size",
            "4000x10",
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 3, "{err}");
    assert!(
        err.contains("--lighting") && err.contains("--shading") && err.contains("IMAGE_TOO_LARGE"),
        "{err}"
    );
}

/// Every subcommand that prints to standard output, with what it writes.
const PRINTING: &[(&[&str], Option<&str>)] = &[
    (
        &["render", "--size", "64x48", "-o", "out.png"],
        Some("out.png"),
    ),
    (&["init", "scene.json"], Some("scene.json")),
    (&["check", "scene.json"], None),
    (&["explain", "--pixel", "400,300"], None),
    (&["explain", "--pixel", "400,300", "--json"], None),
    (
        &[
            "compare",
            "--by",
            "shading",
            "--size",
            "64x48",
            "-o",
            "sheet.png",
        ],
        Some("sheet.png"),
    ),
    (&["lobe", "-o", "lobe.png"], Some("lobe.png")),
    (&["albedo", "--lighting", "lambert"], None),
    (&["albedo", "--lighting", "lambert", "--json"], None),
    (&["model", "show", "ggx"], None),
    (&["model", "list"], None),
    (
        &["export", "--format", "obj", "-o", "scene.obj"],
        Some("scene.obj"),
    ),
    (
        &[
            "bench",
            "--frames",
            "1",
            "--only",
            "default phong blinn-phong 640x480",
        ],
        None,
    ),
];

/// Runs each of [`PRINTING`] in turn in one directory with standard output
/// `out()`, and returns each run's output.
fn run_printing(dir: &Path, out: impl Fn() -> Stdio) -> Vec<(String, Output)> {
    PRINTING
        .iter()
        .map(|(args, _)| {
            let o = Command::new(BIN)
                .args(*args)
                .current_dir(dir)
                .stdin(Stdio::null())
                .stdout(out())
                .stderr(Stdio::piped())
                .output()
                .expect("run lightlab");
            (args.join(" "), o)
        })
        .collect()
}

/// A pipe whose reading end is closed before the command starts: its
/// first write to it fails (EPIPE).
fn closed_pipe() -> Stdio {
    let (reader, writer) = std::io::pipe().expect("a pipe");
    drop(reader);
    Stdio::from(writer)
}

#[test]
fn a_reader_that_has_gone_ends_the_output_quietly_with_exit_0() {
    let dir = fixture("gone");
    for (args, out) in run_printing(&dir.0, closed_pipe) {
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args}: {err}");
        assert!(!err.contains("panicked"), "{args}: {err}");
    }
    // What the commands write to files was written before they printed.
    for (args, file) in PRINTING {
        if let Some(f) = file {
            assert!(dir.0.join(f).is_file(), "{}: no {f}", args.join(" "));
        }
    }
}

#[cfg(target_os = "linux")]
#[test]
fn standard_output_that_cannot_be_written_is_exit_1() {
    let dir = fixture("full");
    let full = || Stdio::from(fs::File::create("/dev/full").expect("/dev/full"));
    for (args, out) in run_printing(&dir.0, full) {
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args}: {err}");
        assert!(!err.contains("panicked"), "{args}: {err}");
        assert!(
            err.contains("cannot write to standard output"),
            "{args}: {err}"
        );
    }
}

#[test]
fn a_standard_error_that_cannot_be_written_leaves_the_exit_code_as_it_is() {
    let dir = fixture("err-gone");
    let cases: &[(&[&str], i32)] = &[
        (&["render", "--size", "0x10"], 2),
        (&["check", "missing.json"], 1),
        (
            &["render", "--size", "64x48", "-o", "out.png", "--verbose"],
            0,
        ),
        (&["albedo", "--lighting", "lambert", "-o", "albedo.svg"], 0),
    ];
    for (args, code) in cases {
        let out = Command::new(BIN)
            .args(*args)
            .current_dir(&dir.0)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(closed_pipe())
            .output()
            .expect("run lightlab");
        assert_eq!(out.status.code(), Some(*code), "{}", args.join(" "));
    }
    assert!(dir.0.join("out.png").is_file() && dir.0.join("albedo.svg").is_file());
}
