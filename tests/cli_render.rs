//! `lightlab render` as a user runs it: output file, size, overwriting,
//! limits, write failures and writes killed midway (docs/MODELS.md#camera, docs/SCENE_FORMAT.md#error-codes).

use std::fs;
use std::path::Path;
use std::process::Command;

mod common;

use common::{code, read_png as decode_png, run, stderr, Scratch, BIN};

fn set_mode(p: &Path, mode: u32) -> std::io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    fs::set_permissions(p, fs::Permissions::from_mode(mode))
}

/// A small valid scene file, with `object` as its one object's JSON.
fn scene_with_object(object: &str) -> String {
    format!(
        r#"{{
  "Height": 10, "Width": 10, "Depth": 10,
  "ShadingModel": "Gouraud", "LightingModel": "Lambert",
  "Object": [ {object} ],
  "LightSource": [ {{ "type": "point", "position": [8, 8, 8] }} ],
  "Observer": {{ "position": [5, 5, 9.5], "direction": [0, 0, -1] }}
}}"#
    )
}

#[test]
fn render_writes_lightlab_png_of_800x600() {
    let dir = Scratch::new("default");
    let out = run(dir.path(), &["render"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(
        dir.entries(),
        vec!["lightlab.png"],
        "only the picture, no temporary file"
    );
    let (w, h, data) = decode_png(&dir.join("lightlab.png"));
    assert_eq!((w, h), (800, 600));
    assert_eq!(data.len(), 800 * 600 * 3);
    // docs/SCENE_FORMAT.md#the-default-scene: the default sphere's lit side is bright; the picture is not blank.
    assert!(data.iter().any(|&c| c >= 200), "no bright pixel");
    assert!(data.iter().any(|&c| c < 50), "no dark pixel");
}

#[test]
fn output_name_and_size_are_respected() {
    let dir = Scratch::new("size");
    let out = run(
        dir.path(),
        &["render", "-o", "out.png", "--size", "320x240"],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(dir.entries(), vec!["out.png"]);
    let (w, h, _) = decode_png(&dir.join("out.png"));
    assert_eq!((w, h), (320, 240));
    // A path in a subdirectory, an odd size, the model flags and a scene file.
    fs::create_dir(dir.join("sub")).unwrap();
    fs::write(
        dir.join("scene.json"),
        scene_with_object(r#"{ "type": "teapot", "size": 2 }"#),
    )
    .unwrap();
    let out = run(
        dir.path(),
        &[
            "render",
            "scene.json",
            "-o",
            "sub/pot.png",
            "--size",
            "33x17",
            "--lighting",
            "blinn-phong",
            "--shading",
            "flat",
            "--gamma",
        ],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let (w, h, _) = decode_png(&dir.join("sub/pot.png"));
    assert_eq!((w, h), (33, 17));
    // The largest side allowed.
    let out = run(
        dir.path(),
        &["render", "-o", "wide.png", "--size", "8192x2"],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(decode_png(&dir.join("wide.png")).0, 8192);
}

#[test]
fn existing_output_needs_force() {
    let dir = Scratch::new("force");
    let old = b"not a picture, but someone's file\n".to_vec();
    fs::write(dir.join("out.png"), &old).unwrap();
    let out = run(dir.path(), &["render", "-o", "out.png", "--size", "64x48"]);
    let c = code(&out);
    assert!(c == 1 || c == 2, "exit code {c}");
    let err = stderr(&out);
    assert!(err.contains("INVALID_FILE_NAME"), "{err}");
    assert!(err.contains("out.png") && err.contains("--force"), "{err}");
    assert_eq!(
        fs::read(dir.join("out.png")).unwrap(),
        old,
        "the old file is untouched"
    );
    assert_eq!(dir.entries(), vec!["out.png"]);
    // Also for the default name.
    fs::write(dir.join("lightlab.png"), &old).unwrap();
    let out = run(dir.path(), &["render", "--size", "64x48"]);
    assert_ne!(code(&out), 0);
    assert_eq!(fs::read(dir.join("lightlab.png")).unwrap(), old);
    // --force overwrites, with a whole new picture.
    let out = run(
        dir.path(),
        &["render", "-o", "out.png", "--size", "64x48", "--force"],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(decode_png(&dir.join("out.png")).0, 64);
    assert_eq!(dir.entries(), vec!["lightlab.png", "out.png"]);
}

#[test]
fn size_above_8192_is_image_too_large() {
    let dir = Scratch::new("large");
    for size in ["9000x10", "10x9000", "8193x8193", "99999999999x1"] {
        let out = run(dir.path(), &["render", "--size", size]);
        assert_eq!(code(&out), 2, "{size}: {}", stderr(&out));
        let err = stderr(&out);
        assert!(err.contains("IMAGE_TOO_LARGE"), "{size}: {err}");
        assert!(err.contains("8192"), "{size}: the limit is named: {err}");
        assert!(err.contains("size"), "{size}: the flag is named: {err}");
    }
    for size in ["0x10", "axb", "640", "12x"] {
        let out = run(dir.path(), &["render", "--size", size]);
        assert_ne!(code(&out), 0, "{size}");
        assert!(
            stderr(&out).contains("--size") || stderr(&out).contains("size"),
            "{size}"
        );
    }
    assert!(
        dir.entries().is_empty(),
        "nothing written: {:?}",
        dir.entries()
    );
}

#[test]
fn tessellation_over_the_bound_is_a_clear_error() {
    let dir = Scratch::new("detail");
    // docs/SCENE_FORMAT.md: no shape exceeds 2 million triangles; each shape's largest
    // detail stays under it and one more is refused.
    for (shape, detail) in [
        ("sphere", 1401u64),
        ("cube", 401),
        ("torus", 1401),
        ("teapot", 177),
        ("sphere", 4_000_000_000),
    ] {
        let obj = format!(r#"{{ "type": "{shape}", "detail": {detail} }}"#);
        fs::write(dir.join("big.json"), scene_with_object(&obj)).unwrap();
        let out = run(dir.path(), &["render", "big.json", "-o", "big.png"]);
        let err = stderr(&out);
        assert_eq!(code(&out), 2, "{shape} {detail}: {err}");
        assert!(
            err.contains("Object[0].detail"),
            "{shape} {detail}: the field is named: {err}"
        );
        assert!(
            err.contains(&detail.to_string()),
            "{shape} {detail}: the value is named: {err}"
        );
        assert!(!dir.join("big.png").exists());
    }
}

/// 64 teapots each at the largest detail keep every shape under the scene format's
/// bound, but together they are 127 million triangles. lightlab must refuse
/// such a scene with a clear error rather than be killed for lack of memory.
/// The run is confined to 4 GiB of address space, so a failure cannot hurt
/// the machine.
#[test]
fn many_objects_at_the_largest_detail_are_refused_not_killed() {
    let dir = Scratch::new("total");
    let mut objects = Vec::new();
    for k in 0..64 {
        let (x, z) = (1.0 + (k % 8) as f64, 1.0 + (k / 8) as f64);
        objects.push(format!(
            r#"{{ "type": "teapot", "detail": 166, "size": 0.4, "position": [{x}, 1, {z}] }}"#
        ));
    }
    let scene = scene_with_object(&objects.join(", "));
    fs::write(dir.join("many.json"), scene).unwrap();
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v 4194304; exec '{BIN}' render many.json -o many.png --size 64x48"
        ))
        .current_dir(dir.path())
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{:?}: {err}", out.status);
    assert!(err.contains("detail") || err.contains("triangles"), "{err}");
    assert!(!dir.join("many.png").exists());
}

#[test]
fn write_failures_leave_no_file_behind() {
    let dir = Scratch::new("readonly");
    let ro = dir.join("ro");
    fs::create_dir(&ro).unwrap();
    set_mode(&ro, 0o555).unwrap();
    // Root ignores the mode: find out by trying, and then write as the
    // unprivileged user `nobody` (util-linux `setpriv`), whom it stops.
    let probe = ro.join("probe");
    let writable = fs::write(&probe, b"x").is_ok();
    let _ = fs::remove_file(&probe);
    let render_into_ro = ["render", "-o", "ro/out.png", "--size", "64x48"];
    let out = if !writable {
        Some(run(dir.path(), &render_into_ro))
    } else {
        let as_nobody = || {
            let mut c = Command::new("setpriv");
            c.args(["--reuid=65534", "--regid=65534", "--clear-groups"])
                .current_dir(dir.path())
                .stdin(std::process::Stdio::null());
            c
        };
        let can_drop = as_nobody().arg("true").status().is_ok_and(|s| s.success());
        can_drop.then(|| {
            as_nobody()
                .arg(BIN)
                .args(render_into_ro)
                .output()
                .expect("run lightlab as nobody")
        })
    };
    if let Some(out) = out {
        assert_ne!(code(&out), 0);
        let err = stderr(&out);
        assert!(err.contains("out.png"), "the file is named: {err}");
        assert!(
            fs::read_dir(&ro).unwrap().next().is_none(),
            "no partial or temporary file"
        );
    } else {
        eprintln!("note: a 0555 directory is writable here and `setpriv` cannot drop root; read-only part skipped");
    }
    set_mode(&ro, 0o755).unwrap();

    // A full disk, simulated with a file size limit of 8 KiB (SIGXFSZ
    // ignored, so writes fail with EFBIG): the PNG of a 400x300 render is
    // larger, so the write fails part-way. Works for root too.
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "trap '' XFSZ; ulimit -f 16; exec '{BIN}' render -o full.png --size 400x300"
        ))
        .current_dir(dir.path())
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{:?}: {err}", out.status);
    assert!(err.contains("full.png"), "{err}");
    assert_eq!(
        dir.entries(),
        vec!["ro"],
        "no partial full.png and no temporary file"
    );
    // And the same render without the limit succeeds (the limit was the cause).
    let out = run(
        dir.path(),
        &["render", "-o", "full.png", "--size", "400x300"],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(fs::metadata(dir.join("full.png")).unwrap().len() > 16384);

    // The output's directory is a file.
    fs::write(dir.join("plain"), b"x").unwrap();
    let out = run(
        dir.path(),
        &["render", "-o", "plain/out.png", "--size", "64x48"],
    );
    assert_ne!(code(&out), 0);
    assert_eq!(fs::read(dir.join("plain")).unwrap(), b"x");
    // The output is a directory.
    let out = run(
        dir.path(),
        &["render", "-o", "ro", "--size", "64x48", "--force"],
    );
    assert_ne!(code(&out), 0);
    assert!(
        stderr(&out).contains("INVALID_FILE_NAME"),
        "{}",
        stderr(&out)
    );
    assert!(ro.is_dir());
    assert_eq!(dir.entries(), vec!["full.png", "plain", "ro"]);
}

#[test]
fn unknown_model_names_list_the_allowed_values() {
    let dir = Scratch::new("bogus");
    let out = run(dir.path(), &["render", "--lighting", "bogus"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("INVALID_LIGHTING_MODEL"), "{err}");
    assert!(err.contains("--lighting") && err.contains("bogus"), "{err}");
    for allowed in ["lambert", "half-lambert", "phong", "blinn-phong"] {
        assert!(
            err.to_lowercase().contains(allowed),
            "{allowed} not listed: {err}"
        );
    }
    let out = run(dir.path(), &["render", "--shading", "bogus"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(err.contains("INVALID_SHADING_MODEL"), "{err}");
    assert!(err.contains("--shading"), "{err}");
    for allowed in ["flat", "gouraud", "phong"] {
        assert!(
            err.to_lowercase().contains(allowed),
            "{allowed} not listed: {err}"
        );
    }
    // Names match case-insensitively and ignore '-', '_' and spaces (docs/SCENE_FORMAT.md).
    let out = run(
        dir.path(),
        &[
            "render",
            "--lighting",
            "Blinn_Phong",
            "--shading",
            "GOURAUD",
            "--size",
            "32x24",
        ],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(dir.entries(), vec!["lightlab.png"]);
}

/// Starts `lightlab args` in `dir` with the test hook that pauses a write
/// once its data is written and synced, waits (on its standard error, not
/// on a clock) until it has paused, and kills it with SIGKILL.
fn kill_mid_write(dir: &Path, args: &[&str], portable: bool) {
    use std::io::{BufRead, BufReader};
    use std::os::unix::process::ExitStatusExt;
    let mut cmd = Command::new(BIN);
    cmd.args(args)
        .current_dir(dir)
        .env("LIGHTLAB_TEST_PAUSE_WRITE", "1")
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped());
    if portable {
        cmd.env("LIGHTLAB_TEST_PORTABLE_WRITE", "1");
    }
    let mut child = cmd.spawn().expect("start lightlab");
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    let said = lines.next().and_then(Result::ok);
    assert_eq!(
        said.as_deref(),
        Some("lightlab: write paused"),
        "{args:?} did not reach the write"
    );
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.signal(), Some(9), "{status:?}");
}

#[test]
fn a_write_killed_midway_leaves_no_file_and_no_temporary_file() {
    let dir = Scratch::new("kill");
    // A new picture: nothing at all is left.
    kill_mid_write(
        dir.path(),
        &["render", "-o", "new.png", "--size", "64x48"],
        false,
    );
    assert_eq!(dir.entries(), Vec::<String>::new());
    // A new scene file, likewise.
    kill_mid_write(dir.path(), &["init", "scene.json"], false);
    assert_eq!(dir.entries(), Vec::<String>::new());
    // Replacing a file (--force): the old one stays whole, nothing is added.
    let old = b"someone's file\n".to_vec();
    fs::write(dir.join("old.json"), &old).unwrap();
    kill_mid_write(dir.path(), &["init", "old.json", "--force"], false);
    assert_eq!(dir.entries(), vec!["old.json"]);
    assert_eq!(fs::read(dir.join("old.json")).unwrap(), old);
    // The hook pauses real writes: without it the same runs complete.
    let out = run(dir.path(), &["init", "old.json", "--force"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(fs::read_to_string(dir.join("old.json"))
        .unwrap()
        .contains("\"Height\""));
    assert_eq!(dir.entries(), vec!["old.json"]);
}

#[test]
fn a_temporary_file_left_by_a_killed_write_is_removed_by_the_next() {
    // The portable path (a named temporary file, used where there are no
    // unnamed files) can leave `.NAME.PID.tmp` when killed; the next write
    // of that file removes it, as its process no longer exists.
    let dir = Scratch::new("sweep");
    kill_mid_write(
        dir.path(),
        &["render", "-o", "p.png", "--size", "64x48"],
        true,
    );
    let left = dir.entries();
    assert_eq!(left.len(), 1, "{left:?}");
    assert!(
        left[0].starts_with(".p.png.") && left[0].ends_with(".tmp"),
        "{left:?}"
    );
    // A temporary file of a live process (this test's) is left alone.
    let live = format!(".p.png.{}.tmp", std::process::id());
    fs::write(dir.join(&live), b"a write in progress").unwrap();
    let out = run(dir.path(), &["render", "-o", "p.png", "--size", "64x48"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(dir.entries(), vec![live.clone(), "p.png".to_string()]);
    assert_eq!(decode_png(&dir.join("p.png")).0, 64);
    // Killed on the portable path while replacing: the old picture stays.
    let before = fs::read(dir.join("p.png")).unwrap();
    kill_mid_write(
        dir.path(),
        &["render", "-o", "p.png", "--size", "32x24", "--force"],
        true,
    );
    assert_eq!(fs::read(dir.join("p.png")).unwrap(), before);
    let out = run(
        dir.path(),
        &["render", "-o", "p.png", "--size", "32x24", "--force"],
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert_eq!(dir.entries(), vec![live, "p.png".to_string()]);
    assert_eq!(decode_png(&dir.join("p.png")).0, 32);
}

#[test]
fn an_output_that_is_a_directory_or_of_another_format_is_refused_at_once() {
    let dir = Scratch::new("outputs");
    fs::create_dir(dir.join("somedir")).unwrap();
    // A directory: said at once, with or without --force; never "exists".
    for force in [false, true] {
        let mut args = vec!["render", "-o", "somedir", "--size", "8x8"];
        if force {
            args.push("--force");
        }
        let out = run(dir.path(), &args);
        let err = stderr(&out);
        assert_eq!(code(&out), 1, "{err}");
        assert!(
            err.contains("INVALID_FILE_NAME somedir: the output path is a directory"),
            "{err}"
        );
        assert!(!err.contains("exists"), "{err}");
    }
    // A name of another format: refused, not written as PNG bytes.
    for name in ["out.jpg", "out.JPEG", "out.svg", "out.png.txt"] {
        let out = run(dir.path(), &["render", "-o", name, "--size", "8x8"]);
        let err = stderr(&out);
        assert_eq!(code(&out), 2, "{name}: {err}");
        assert!(
            err.contains(&format!("INVALID_FILE_TYPE --output = {name}")),
            "{err}"
        );
        assert!(err.contains("PNG (.png)"), "{err}");
    }
    assert_eq!(dir.entries(), vec!["somedir"]);
    // The extension matches case-insensitively, and a name without one is
    // taken as it is.
    for name in ["OUT.PNG", "plain"] {
        let out = run(dir.path(), &["render", "-o", name, "--size", "8x8"]);
        assert_eq!(code(&out), 0, "{name}: {}", stderr(&out));
        assert_eq!(decode_png(&dir.join(name)).0, 8);
    }
}
