//! Every place that lists the lighting models lists all of them:
//! `lightlab --help`, the scene example's comment in README.md and
//! docs/SCENE_FORMAT.md, and the `lighting` field of docs/EXPLAIN_JSON.md.

mod common;

use std::path::PathBuf;

use lightlab::scene::LightingModel;

fn read(file: &str) -> String {
    std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(file)).unwrap()
}

/// Asserts that `text` (from `what`) names every model, as `name` gives it.
fn names_every_model(what: &str, text: &str, name: fn(LightingModel) -> String) {
    for model in LightingModel::ALL {
        assert!(
            text.contains(&name(model)),
            "{what} lacks {model:?}: {text}"
        );
    }
}

#[test]
fn help_names_every_lighting_model() {
    let out = common::cli::run(&std::env::temp_dir(), &["--help"]);
    assert!(out.status.success(), "{}", common::cli::stderr(&out));
    let help = String::from_utf8_lossy(&out.stdout);
    names_every_model("lightlab --help", &help, |m| m.title().to_string());
}

#[test]
fn the_scene_examples_comment_names_every_lighting_model() {
    for file in ["README.md", "docs/SCENE_FORMAT.md"] {
        let doc = read(file);
        let from = doc.find("\"LightingModel\": \"Blinn-Phong\"").unwrap();
        let to = from + doc[from..].find("\"ShadingModel\"").unwrap();
        names_every_model(file, &doc[from..to], |m| m.title().to_string());
    }
}

#[test]
fn the_explain_documents_lighting_field_names_every_model() {
    let doc = read("docs/EXPLAIN_JSON.md");
    let row = doc
        .lines()
        .find(|l| l.starts_with("| `lighting` |"))
        .unwrap();
    names_every_model("docs/EXPLAIN_JSON.md", row, |m| format!("`{}`", m.name()));
}
