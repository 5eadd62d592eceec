//! docs/SCENE_FORMAT.md stays true to the code: its full example is the
//! tested example file and loads; every error code is in its table, and each
//! example message is what `lightlab check` prints for the file it names.

mod common;

use std::collections::BTreeMap;

use lightlab::ErrorCode;

use common::{root, run};

fn doc() -> String {
    std::fs::read_to_string(root().join("docs/SCENE_FORMAT.md")).unwrap()
}

#[test]
fn full_example_is_the_example_file_and_loads() {
    let doc = doc();
    let after = doc
        .split("<!-- full-example -->\n```jsonc\n")
        .nth(1)
        .expect("the full example block");
    let example = &after[..after.find("\n```").unwrap() + 1];
    let file = std::fs::read_to_string(root().join("tests/data/full-example.json")).unwrap();
    assert_eq!(example, file);
    let s = lightlab::io::parse_scene(example, None, lightlab::io::Missing::Refuse).unwrap();
    assert_eq!(s.objects.len(), 4);
    assert_eq!(s.lights.len(), 4);

    // The `check` output shown under it.
    let o = run(root(), &["check", "tests/data/full-example.json"]);
    let shown = String::from_utf8(o.stdout).unwrap();
    assert!(
        doc.contains(&format!(
            "$ lightlab check tests/data/full-example.json\n{shown}```"
        )),
        "{shown}"
    );
}

/// The error table: code → example message (`None` for "—").
fn error_table(doc: &str) -> BTreeMap<String, Option<String>> {
    let table = doc
        .split("## Error codes")
        .nth(1)
        .expect("an error codes section");
    let mut rows = BTreeMap::new();
    for line in table.lines().filter(|l| l.starts_with("| `")) {
        let code = line[3..].split('`').next().unwrap().to_string();
        let last = line.trim_end_matches('|').trim_end();
        let cell = last.rsplit(" | ").next().unwrap().trim();
        let example = if cell == "—" {
            None
        } else {
            let inner = cell
                .strip_prefix("``")
                .and_then(|c| c.strip_suffix("``"))
                .unwrap_or_else(|| panic!("example of {code} is not in ``: {cell}"));
            Some(inner.to_string())
        };
        assert!(rows.insert(code.clone(), example).is_none(), "{code} twice");
    }
    rows
}

#[test]
fn every_error_code_is_in_the_table() {
    let rows = error_table(&doc());
    let documented: Vec<&str> = rows.keys().map(String::as_str).collect();
    let mut all: Vec<&str> = ErrorCode::ALL.iter().map(|c| c.as_str()).collect();
    all.sort();
    assert_eq!(documented, all);
}

#[test]
fn error_examples_are_real_check_output() {
    let dir = root().join("tests/data/errors");
    let rows = error_table(&doc());
    let mut checked = 0;
    for (code, example) in &rows {
        let Some(example) = example else { continue };
        assert!(example.starts_with(&format!("{code} ")), "{example}");
        // The file is the second word, up to its `:line:column` or `:`.
        let file = example
            .split(' ')
            .nth(1)
            .unwrap()
            .split(':')
            .next()
            .unwrap();
        let o = run(&dir, &["check", file]);
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(err.lines().next(), Some(example.as_str()), "{file}");
        // Each example file has exactly this one problem.
        assert_eq!(
            err.lines().filter(|l| !l.starts_with("    |")).count(),
            1,
            "{err}"
        );
        let expected_exit = if code == "INVALID_FILE_NAME" { 1 } else { 2 };
        assert_eq!(o.status.code(), Some(expected_exit), "{file}");
        checked += 1;
    }
    // Every code a scene file can trigger has an example.
    assert_eq!(checked, 30);
    assert!(!dir.join("no-such-file.json").exists());
}

#[test]
fn parse_error_example_in_the_text_is_real() {
    // The two-line PARSE_ERROR example under "Checking a scene".
    let o = run(
        &root().join("tests/data/errors"),
        &["check", "parse-error.json"],
    );
    let err = String::from_utf8(o.stderr).unwrap();
    assert!(doc().contains(&format!("```text\n{err}```")), "{err}");
}
