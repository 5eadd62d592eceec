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
