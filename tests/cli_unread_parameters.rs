//! `lobe` and `albedo` refuse a parameter typed on the command line that
//! none of the models plotted reads (`--lighting ggx --alpha 10,100` would
//! draw GGX once and ignore the flag): INVALID_OPTION, exit status 2, the
//! flag, its value and the models that do read it, and no file written.
//! Which model reads what is from docs/MODELS.md's parameter lists.

mod common;

use common::{code, run, stderr, stdout, Scratch};

/// Runs `lightlab` in `dir`: the exit status and all it printed.
fn lightlab(dir: &std::path::Path, args: &[&str]) -> (i32, String) {
    let out = run(dir, args);
    (code(&out), stdout(&out) + &stderr(&out))
}

#[test]
fn a_parameter_no_plotted_model_reads_is_refused() {
    let dir = Scratch::new("refused");
    for (args, flag, value) in [
        (
            &["lobe", "--lighting", "ggx", "--alpha", "10,100"][..],
            "--alpha",
            "10,100",
        ),
        (
            &["lobe", "--lighting", "lambert,phong", "--roughness", "0.3"][..],
            "--roughness",
            "0.3",
        ),
        (
            &["albedo", "--lighting", "ggx", "--alpha", "40"][..],
            "--alpha",
            "40",
        ),
    ] {
        let (code, text) = lightlab(&dir, args);
        assert_eq!(code, 2, "{args:?}: {text}");
        assert!(text.contains("INVALID_OPTION"), "{args:?}: {text}");
        assert!(
            text.contains(flag) && text.contains(value),
            "{args:?}: {text}"
        );
        // Phong reads alpha; Cook-Torrance reads roughness.
        let reader = if flag == "--alpha" {
            "phong"
        } else {
            "cook-torrance"
        };
        assert!(text.contains(reader), "{args:?}: {text}");
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert!(left.is_empty(), "{args:?} wrote {left:?}");
    }
}

#[test]
fn a_parameter_one_plotted_model_reads_is_taken() {
    let dir = Scratch::new("taken");
    for args in [
        &[
            "lobe",
            "--lighting",
            "ggx,phong",
            "--alpha",
            "10,100",
            "-o",
            "a.png",
        ][..],
        &[
            "lobe",
            "--lighting",
            "ggx",
            "--roughness",
            "0.3",
            "-o",
            "b.png",
        ][..],
        // Left at its default, a parameter is not "given": every model plots.
        &["lobe", "--lighting", "ggx", "-o", "c.png"][..],
    ] {
        let (code, text) = lightlab(&dir, args);
        assert_eq!(code, 0, "{args:?}: {text}");
    }
}
