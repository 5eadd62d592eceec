//! Refusals with an honest code: a pixel outside the picture is a value
//! over its range, a port in use is BUSY, and the library's refusal to
//! overwrite speaks of its own argument rather than a command-line flag.

mod common;

use std::fs;
use std::path::PathBuf;
use std::process::Output;

use common::cli::{stderr, Dir};

/// Runs `lightlab ARGS` (commands that write nothing).
fn run(args: &[&str]) -> Output {
    common::cli::run(&std::env::temp_dir(), args)
}

#[test]
fn a_pixel_outside_the_picture_is_out_of_range() {
    // (size, pixel, the size named): each side one past the last pixel,
    // and both, at the default size and another.
    let cases = [
        (None, "800,10", "800x600"),
        (None, "10,600", "800x600"),
        (Some("16x12"), "16,11", "16x12"),
        (Some("16x12"), "15,12", "16x12"),
        (Some("16x12"), "4000000000,4000000000", "16x12"),
    ];
    for (size, pixel, named) in cases {
        let mut args = vec!["explain", "--pixel", pixel];
        if let Some(s) = size {
            args.extend(["--size", s]);
        }
        let out = run(&args);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        let (w, h) = named.split_once('x').unwrap();
        let expected = format!(
            "COEFFICIENT_TOO_HIGH --pixel = {pixel}: the pixel must lie in the {named} picture: 0 ≤ X < {w}, 0 ≤ Y < {h}"
        );
        assert!(err.contains(&expected), "{args:?}: {err}");
        assert!(!err.contains("TYPE_MISMATCH"), "{err}");
    }
    // The last pixel is inside.
    let out = run(&["explain", "--size", "16x12", "--pixel", "15,11"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // What is not two whole numbers is still a type mismatch.
    let out = run(&["explain", "--pixel", "x,3"]);
    assert!(stderr(&out).contains("TYPE_MISMATCH --pixel = x,3"));
}

#[test]
fn an_overlay_pixel_outside_the_panel_is_out_of_range() {
    let out = run(&[
        "compare",
        "--size",
        "32x24",
        "--overlay",
        "32,0",
        "-o",
        "never.png",
    ]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(
            "COEFFICIENT_TOO_HIGH --overlay = 32,0: the pixel must lie in the 32x24 panel"
        ),
        "{err}"
    );
    assert!(!std::path::Path::new("never.png").exists());
}

#[test]
fn a_port_in_use_is_busy() {
    let busy = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = busy.local_addr().unwrap().port().to_string();
    let out = run(&["serve", "--host", "127.0.0.1", "--port", &port]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let expected =
        format!("BUSY: cannot listen on 127.0.0.1:{port}: another program is using the port");
    assert!(err.contains(&expected), "{err}");
    assert!(err.contains("--port 0"), "{err}");
}

#[test]
fn the_library_refuses_to_overwrite_in_its_own_words() {
    let dir = Dir::new("refusals-library");
    let path: PathBuf = dir.0.join("taken.png");
    fs::write(&path, b"old").unwrap();
    let image = lightlab::Image::new(2, 2);
    let err = image.save_png(&path, false).unwrap_err();
    let scene = lightlab::Scene::default().save(&path, false).unwrap_err();
    for e in [err, scene] {
        assert_eq!(e.code(), lightlab::ErrorCode::InvalidFileName);
        let rule = &e.problems[0].rule;
        assert!(!rule.contains("--force"), "{rule}");
        assert!(rule.contains("`overwrite` argument"), "{rule}");
        assert_eq!(e.problems[0].file.as_deref(), Some(path.to_str().unwrap()));
    }
}
