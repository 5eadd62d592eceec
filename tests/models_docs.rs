//! `docs/MODELS.md` stays true to the model list: its tables are the ones
//! made from the descriptors and parameter definitions, and every model
//! has its own section, where `explain` and the lab link to it.

use lightlab::lighting::tables::{channels_table, models_table, params_table};
use lightlab::lighting::LightingModel;

fn doc() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/MODELS.md")).unwrap()
}

/// The text between `<!-- {name} table ... -->` and `<!-- end of {name} table -->`.
fn table(doc: &str, name: &str) -> String {
    let start = doc
        .find(&format!("<!-- {name} table"))
        .unwrap_or_else(|| panic!("no {name} table marker"));
    let body = &doc[start..];
    let body = &body[body.find("-->").unwrap() + 4..];
    let end = body
        .find(&format!("<!-- end of {name} table -->"))
        .unwrap_or_else(|| panic!("no end of the {name} table"));
    body[..end].to_string()
}

#[test]
fn the_tables_are_made_from_the_model_list() {
    let doc = doc();
    assert_eq!(
        table(&doc, "models"),
        models_table(),
        "docs/MODELS.md's models table differs from the model list; paste this:\n{}",
        models_table()
    );
    assert_eq!(
        table(&doc, "channels"),
        channels_table(),
        "docs/MODELS.md's channels table differs; paste this:\n{}",
        channels_table()
    );
    assert_eq!(
        table(&doc, "parameters"),
        params_table(),
        "docs/MODELS.md's parameters table differs; paste this:\n{}",
        params_table()
    );
}

#[test]
fn every_model_has_its_section() {
    let doc = doc();
    for m in LightingModel::ALL {
        let d = m.descriptor();
        // GitHub's anchor for "### Name" is the name in lower case.
        assert!(
            doc.lines().any(|l| l == format!("### {}", d.title)),
            "docs/MODELS.md has no section `### {}`",
            d.title
        );
        assert_eq!(
            d.doc_link(),
            format!("docs/MODELS.md#{}", d.title.to_lowercase())
        );
        // Every term explain prints is multiplied by the light's colour.
        for f in [d.formulas.ambient, d.formulas.diffuse, d.formulas.specular]
            .into_iter()
            .flatten()
        {
            assert!(f.contains("⊙ Cl"), "{}: {f}", d.title);
        }
    }
}

/// The file at `path` from the repository root.
fn read(path: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// The `` `name` `` items of a Markdown list, in order.
fn code_items(text: &str) -> Vec<&str> {
    text.split('`').skip(1).step_by(2).collect()
}

/// Each place that lists the lighting models lists every one, in the
/// model list's order: the scene example's comment (README, docs and the
/// example file), the README's opening, `docs/EXPLAIN_JSON.md`'s
/// `lighting` field.
#[test]
fn every_list_of_the_lighting_models_names_them_all() {
    let titles: Vec<&str> = LightingModel::ALL.iter().map(|m| m.title()).collect();
    let names: Vec<&str> = LightingModel::ALL.iter().map(|m| m.name()).collect();

    // `"LightingModel": "Blinn-Phong", // or A, B,\n  // C, D` up to "ShadingModel".
    for path in [
        "README.md",
        "docs/SCENE_FORMAT.md",
        "tests/data/full-example.json",
    ] {
        let text = read(path);
        let from = text
            .find("\"LightingModel\": \"Blinn-Phong\", // or ")
            .unwrap_or_else(|| panic!("{path}: no example LightingModel line"));
        let rest = &text[from..];
        let comment = &rest[..rest.find("\"ShadingModel\"").unwrap()];
        let listed: Vec<&str> = comment["\"LightingModel\": \"Blinn-Phong\", // or ".len()..]
            .split([',', '\n', '/'])
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .collect();
        let others: Vec<&str> = titles
            .iter()
            .copied()
            .filter(|t| *t != "Blinn-Phong")
            .collect();
        assert_eq!(listed, others, "{path}'s example comment");
    }

    // The README's opening, in bold, Normalized Blinn-Phong with a space.
    let readme = read("README.md");
    let intro = &readme[readme.find("lightlab shows how lighting models").unwrap()..];
    let intro = &intro[..intro.find("shading\nmodels").unwrap()];
    let bold: Vec<String> = intro
        .split("**")
        .skip(1)
        .step_by(2)
        .flat_map(|s| s.split(',').map(|t| t.trim().replace(' ', "-")))
        .filter(|s| !s.is_empty())
        .collect();
    assert_eq!(bold, titles, "README's opening");

    // docs/EXPLAIN_JSON.md's `lighting` row.
    let explain = read("docs/EXPLAIN_JSON.md");
    let row = explain
        .lines()
        .find(|l| l.starts_with("| `lighting` |"))
        .expect("the lighting row");
    let listed = code_items(
        row.rsplit('|')
            .nth(1)
            .unwrap()
            .split(':')
            .next_back()
            .unwrap(),
    );
    assert_eq!(listed, names, "docs/EXPLAIN_JSON.md's lighting row");
}
