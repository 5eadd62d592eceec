//! `lightlab check` and `lightlab init`, run as the built binary.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

mod common;

use common::{at, code, root, run, stderr, stdout, Scratch, BIN};

/// Runs the binary with `args` in `dir`, stdin a pipe fed `input` (never
/// a terminal).
fn run_answering(dir: &Path, args: &[&str], input: &str) -> Output {
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    feed(&mut child, input);
    child.wait_with_output().unwrap()
}

/// Writes `input` to the child's stdin and closes it. A child may exit
/// without reading its input (it refuses a scene before any question is
/// asked): the broken pipe that leaves is not a failure.
fn feed(child: &mut std::process::Child, input: &str) {
    let mut stdin = child.stdin.take().expect("stdin is piped");
    match stdin.write_all(input.as_bytes()) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
        Err(e) => panic!("writing the child's stdin: {e}"),
    }
}

/// The problem lines of stderr (snippet lines, starting `    |`, left out).
fn problem_lines(o: &Output) -> Vec<String> {
    stderr(o)
        .lines()
        .filter(|l| !l.starts_with("    |"))
        .map(str::to_string)
        .collect()
}

// ---------------------------------------------------------------- check

#[test]
fn check_valid_scene_prints_ok_and_a_summary() {
    let o = run(root(), &["check", "tests/data/full-example.json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let out = stdout(&o);
    assert_eq!(out.lines().count(), 1, "{out}");
    let line = out.lines().next().unwrap();
    assert!(
        line.starts_with("ok tests/data/full-example.json: "),
        "{line}"
    );
    for part in [
        "room 10x6x12",
        "4 objects (sphere, cube, torus, teapot)",
        "4 lights (point, spotlight, directional, ambient)",
        "Blinn-Phong lighting",
        "Phong shading",
    ] {
        assert!(line.contains(part), "{part:?} in {line}");
    }
    assert_eq!(stderr(&o), "");

    // The seed's example (trailing commas) is fine too.
    let o = run(root(), &["check", "tests/data/valid-AllInputs.json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let line = stdout(&o);
    assert!(line.starts_with("ok "), "{line}");
    assert!(line.contains("room 50x50x50"), "{line}");
    assert!(line.contains("1 object (sphere)"), "{line}");
    assert!(line.contains("Phong lighting, Gouraud shading"), "{line}");
}

#[test]
fn check_invalid_scene_lists_every_problem() {
    let dir = Scratch::new("invalid");
    let text = "{\n  \"Height\": 10, \"Width\": 120, \"Depth\": 10,\n  \"LightingModel\": \"Phong\", \"ShadingModel\": \"Flat\",\n  \"Object\": [\n    {\"type\": \"sphere\", \"postion\": [5, 1, 5], \"base_colour\": [0, 0, 999]}\n  ],\n  \"Observer\": {\"fov\": \"wide\"}\n}\n";
    std::fs::write(dir.join("bad.json"), text).unwrap();
    let o = run(&dir, &["check", "bad.json"]);
    assert_eq!(code(&o), 2);
    assert_eq!(stdout(&o), "");
    let lines = problem_lines(&o);
    // (code, needle for the position, field, value, part of the rule)
    let expected = [
        (
            "WIDTH_TOO_LARGE",
            "120",
            "Width",
            Some("120"),
            "0 < Width ≤ 100",
        ),
        (
            "UNKNOWN_FIELD",
            "\"postion\"",
            "Object[0].postion",
            Some("[5, 1, 5]"),
            "did you mean `position`?",
        ),
        (
            "INVALID_B",
            "999",
            "Object[0].base_colour",
            Some("999"),
            "b must be an integer 0..=255",
        ),
        (
            "TYPE_MISMATCH",
            "\"wide\"",
            "Observer.fov",
            Some("\"wide\""),
            "expected a number, not a string",
        ),
    ];
    assert_eq!(lines.len(), expected.len(), "{}", stderr(&o));
    for (line, (code, needle, field, value, rule)) in lines.iter().zip(expected) {
        let (l, c) = at(text, needle);
        let mut head = format!("{code} bad.json:{l}:{c} {field}");
        if let Some(v) = value {
            head.push_str(&format!(" = {v}"));
        }
        assert!(
            line.starts_with(&format!("{head}: ")),
            "{line}\n  expected {head}"
        );
        assert!(line.contains(rule), "{line}\n  expected {rule}");
    }
}

#[test]
fn check_parse_error_shows_the_line() {
    let o = run(root(), &["check", "tests/data/valid-MissingData.json"]);
    assert_eq!(code(&o), 2);
    let err = stderr(&o);
    let mut lines = err.lines();
    let first = lines.next().unwrap();
    assert!(
        first.starts_with("PARSE_ERROR tests/data/valid-MissingData.json:36:19: "),
        "{first}"
    );
    // The offending line, its tab shown as a space so columns still match.
    assert_eq!(lines.next().unwrap(), "    |  \"ShadingModel\" : ,");
}

#[test]
fn check_missing_models_and_size_without_a_terminal() {
    let dir = Scratch::new("missing");
    std::fs::write(
        dir.join("scene.json"),
        "{\"Object\": {\"type\": \"cube\", \"position\": [1, 1, 1]}}",
    )
    .unwrap();
    // stdin is a pipe, not a terminal: no question is asked, even with a
    // "yes" waiting on it.
    // The megabyte of "y" is more than a pipe holds, so the write meets a
    // child that has exited without reading: what a fast child always does.
    let flood = "y\n".repeat(1 << 19);
    for input in ["", "y\n", flood.as_str()] {
        let o = run_answering(&dir, &["check", "scene.json"], input);
        assert_eq!(code(&o), 2, "{}", stderr(&o));
        assert_eq!(stdout(&o), "");
        let lines = problem_lines(&o);
        let mut keys: Vec<&str> = Vec::new();
        for line in &lines {
            assert!(line.starts_with("MISSING_FIELD scene.json "), "{line}");
            assert!(line.contains("--defaults"), "{line}");
            assert!(!line.contains("[y/N]"), "{line}");
            keys.push(line.split(' ').nth(2).unwrap().trim_end_matches(':'));
        }
        keys.sort();
        assert_eq!(
            keys,
            ["Depth", "Height", "LightingModel", "ShadingModel", "Width"]
        );
    }
    // One missing key: only that one is named.
    std::fs::write(
        dir.join("one.json"),
        "{\"Height\": 5, \"Width\": 5, \"Depth\": 5, \"LightingModel\": \"Phong\"}",
    )
    .unwrap();
    let o = run(&dir, &["check", "one.json"]);
    assert_eq!(code(&o), 2);
    let lines = problem_lines(&o);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0].starts_with("MISSING_FIELD one.json ShadingModel: "),
        "{}",
        lines[0]
    );
    assert!(lines[0].contains("--defaults"));

    // With --defaults the defaults are used.
    let o = run(&dir, &["check", "--defaults", "scene.json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let line = stdout(&o);
    assert!(line.starts_with("ok scene.json: room 10x10x10"), "{line}");
    assert!(line.contains("Lambert lighting, Gouraud shading"), "{line}");
}

#[test]
fn check_missing_fields_asks_on_a_terminal() {
    // `script` runs the command on a pseudo-terminal (util-linux).
    let has_script = Command::new("script")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_script {
        eprintln!("skipped: needs util-linux `script` for a pseudo-terminal");
        return;
    }
    let dir = Scratch::new("terminal");
    std::fs::write(
        dir.join("scene.json"),
        "{\"Width\": 4, \"Object\": {\"type\": \"cube\", \"position\": [1, 1, 1]}}",
    )
    .unwrap();
    let on_terminal = |answer: &str| {
        let mut child = Command::new("script")
            .args(["-qec", &format!("'{BIN}' check scene.json"), "/dev/null"])
            .current_dir(&dir)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        feed(&mut child, answer);
        child.wait_with_output().unwrap()
    };
    let o = on_terminal("y\n");
    let out = stdout(&o);
    assert_eq!(code(&o), 0, "{out}");
    assert!(
        out.contains("leaves out Height, Depth, LightingModel, ShadingModel"),
        "{out}"
    );
    assert!(out.contains("[y/N]"), "{out}");
    assert!(out.contains("ok scene.json: room 4x10x10"), "{out}");

    let o = on_terminal("n\n");
    let out = stdout(&o);
    assert_eq!(code(&o), 2, "{out}");
    assert!(out.contains("[y/N]"), "{out}");
    assert_eq!(out.matches("MISSING_FIELD").count(), 4, "{out}");
}

#[test]
fn check_file_level_errors() {
    let dir = Scratch::new("files");
    // Nonexistent: INVALID_FILE_NAME, an "other failure" (exit 1).
    let o = run(&dir, &["check", "nowhere.json"]);
    assert_eq!(code(&o), 1);
    assert!(
        stderr(&o).starts_with("INVALID_FILE_NAME nowhere.json: "),
        "{}",
        stderr(&o)
    );
    // A directory.
    std::fs::create_dir(dir.join("folder.json")).unwrap();
    let o = run(&dir, &["check", "folder.json"]);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).starts_with("INVALID_FILE_TYPE folder.json: "),
        "{}",
        stderr(&o)
    );
    // A binary file.
    std::fs::write(dir.join("image.json"), b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR").unwrap();
    let o = run(&dir, &["check", "image.json"]);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).starts_with("INVALID_FILE_TYPE image.json: "),
        "{}",
        stderr(&o)
    );
    // A document that is not JSON.
    std::fs::write(dir.join("notes.json"), "Height: 10\nWidth: 10\n").unwrap();
    let o = run(&dir, &["check", "notes.json"]);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).starts_with("INVALID_FILE_TYPE notes.json:1:1: "),
        "{}",
        stderr(&o)
    );
    // Empty and whitespace-only.
    for (name, content) in [("empty.json", ""), ("blank.json", "  \n\t\n")] {
        std::fs::write(dir.join(name), content).unwrap();
        let o = run(&dir, &["check", name]);
        assert_eq!(code(&o), 2);
        assert!(
            stderr(&o).starts_with(&format!("FILE_EMPTY {name}: ")),
            "{}",
            stderr(&o)
        );
    }
}

// ----------------------------------------------------------------- init

#[test]
fn init_writes_a_scene_that_check_accepts() {
    let dir = Scratch::new("init");
    let o = run(&dir, &["init", "scene.json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let text = std::fs::read_to_string(dir.join("scene.json")).unwrap();
    // Indented, readable JSON.
    assert!(text.starts_with("{\n  \""), "{text}");
    serde_json::from_str::<serde_json::Value>(&text).expect("plain JSON");
    // No --defaults needed: every key is written.
    let o = run(&dir, &["check", "scene.json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let line = stdout(&o);
    assert!(line.starts_with("ok scene.json: room 10x10x10"), "{line}");
    assert!(
        line.contains("1 object (sphere), 1 light (point)"),
        "{line}"
    );
    assert!(line.contains("Lambert lighting, Gouraud shading"), "{line}");
    // And it is the default scene.
    assert_eq!(
        lightlab::Scene::load(dir.join("scene.json")).unwrap(),
        lightlab::Scene::default()
    );
}

#[test]
fn init_refuses_an_existing_file_unless_forced() {
    let dir = Scratch::new("init-existing");
    let path = dir.join("mine.json");
    std::fs::write(&path, "my own scene, keep me").unwrap();
    let o = run(&dir, &["init", "mine.json"]);
    assert_eq!(code(&o), 1);
    assert!(
        stderr(&o).starts_with("INVALID_FILE_NAME mine.json: "),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("--force"), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        "my own scene, keep me"
    );

    let o = run(&dir, &["init", "--force", "mine.json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        lightlab::Scene::default().to_json_string()
    );
    // No temporary files are left behind.
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["mine.json"]);

    // A directory is never replaced.
    std::fs::create_dir(dir.join("sub")).unwrap();
    let o = run(&dir, &["init", "--force", "sub"]);
    assert_eq!(code(&o), 1);
    assert!(
        stderr(&o).starts_with("INVALID_FILE_NAME sub: "),
        "{}",
        stderr(&o)
    );
    assert!(dir.join("sub").is_dir());
}
