//! Every docs/SCENE_FORMAT.md#error-codes error code a scene file can trigger, each fed a bad file and
//! checked for its code, field path and (where the text shows it) line and
//! column. Expected positions are found by searching the test's own text,
//! not taken from the reader.

mod common;

use std::collections::BTreeSet;

use lightlab::io::{load_scene, parse_scene, Missing};
use lightlab::{Error, ErrorCode, Problem};

use common::{at, at_nth, data, root, Scratch};

// ---------------------------------------------------------------- helpers

/// The five keys asked about when missing, given so no MISSING_FIELD appears.
const HEAD: &str = r#""Height": 10, "Width": 10, "Depth": 10, "LightingModel": "Phong", "ShadingModel": "Gouraud""#;
/// A valid object, light and observer (all positions distinct, in the room).
const OBJ: &str = r#"{"type": "sphere", "position": [5, 1, 5]}"#;
const LIGHT: &str = r#"{"type": "point", "position": [8, 8, 8]}"#;
const OBS: &str = r#"{"position": [5, 5, 9], "direction": [0, 0, -1]}"#;

/// A scene file, one top-level key per line.
fn scene_with(objects: &str, lights: &str, observer: &str) -> String {
    format!(
        "{{\n  {HEAD},\n  \"Object\": [{objects}],\n  \"LightSource\": [{lights}],\n  \"Observer\": {observer}\n}}\n"
    )
}

/// The valid object with extra members.
fn obj(extra: &str) -> String {
    format!(r#"{{"type": "sphere", "position": [5, 1, 5], {extra}}}"#)
}

/// The valid light with extra members.
fn light(extra: &str) -> String {
    format!(r#"{{"type": "point", "position": [8, 8, 8], {extra}}}"#)
}

fn with_object(extra: &str) -> String {
    scene_with(&obj(extra), LIGHT, OBS)
}

fn with_light(extra: &str) -> String {
    scene_with(OBJ, &light(extra), OBS)
}

fn with_observer(observer: &str) -> String {
    scene_with(OBJ, LIGHT, observer)
}

/// Parses with [`Missing::Refuse`]; the text must be refused.
fn refuse(text: &str) -> Error {
    match parse_scene(text, Some("s.json"), Missing::Refuse) {
        Ok(s) => panic!("accepted:\n{text}\nas {s:?}"),
        Err(e) => {
            assert!(!e.problems.is_empty());
            e
        }
    }
}

fn pos(p: &Problem) -> Option<(usize, usize)> {
    Some((p.line?, p.column?))
}

/// The text must be refused with exactly one problem, of `code` at `field`.
fn one(text: &str, code: ErrorCode, field: &str) -> Problem {
    let err = refuse(text);
    assert_eq!(err.problems.len(), 1, "expected one problem, got:\n{err}");
    let p = err.problems[0].clone();
    assert_eq!(p.code, code, "{p}");
    assert_eq!(p.field.as_deref(), Some(field), "{p}");
    assert_eq!(p.file.as_deref(), Some("s.json"), "{p}");
    p
}

/// As [`one`], and the problem is placed where `needle` starts.
fn one_at(text: &str, code: ErrorCode, field: &str, needle: &str) -> Problem {
    let p = one(text, code, field);
    assert_eq!(pos(&p), Some(at(text, needle)), "{p}");
    p
}

fn accept(text: &str) -> lightlab::Scene {
    parse_scene(text, Some("s.json"), Missing::Refuse)
        .unwrap_or_else(|e| panic!("refused:\n{text}\n{e}"))
}

fn load_refused(path: &std::path::Path) -> Error {
    match load_scene(path, Missing::Refuse) {
        Ok(s) => panic!("accepted {}: {s:?}", path.display()),
        Err(e) => e,
    }
}

#[test]
fn the_base_scene_is_valid() {
    let s = accept(&scene_with(OBJ, LIGHT, OBS));
    assert_eq!(s.objects.len(), 1);
    assert_eq!(s.lights.len(), 1);
}

// ------------------------------------------------- the file as a whole

#[test]
fn nonexistent_file_is_invalid_file_name() {
    let dir = Scratch::new("no-such-scene");
    let path = dir.join("no-such-scene.json");
    let err = load_refused(&path);
    assert_eq!(err.problems.len(), 1);
    let p = &err.problems[0];
    assert_eq!(p.code, ErrorCode::InvalidFileName);
    assert_eq!(p.file.as_deref(), Some(path.display().to_string().as_str()));
    assert_eq!(p.field, None);
}

#[test]
fn directory_is_invalid_file_type() {
    let dir = Scratch::new("a-directory");
    let path = dir.join("a-directory.json");
    std::fs::create_dir_all(&path).unwrap();
    let err = load_refused(&path);
    assert_eq!(err.code(), ErrorCode::InvalidFileType, "{err}");
    assert_eq!(err.problems.len(), 1);
    assert!(err.problems[0].rule.contains("directory"), "{err}");
}

#[test]
fn binary_file_is_invalid_file_type() {
    // The first bytes of a PNG file.
    let dir = Scratch::new("picture");
    let path = dir.join("picture.json");
    std::fs::write(
        &path,
        b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x03\x20\x00\x00\x02\x58",
    )
    .unwrap();
    let err = load_refused(&path);
    assert_eq!(err.code(), ErrorCode::InvalidFileType, "{err}");
    assert_eq!(err.problems.len(), 1);
}

#[test]
fn non_utf8_file_is_invalid_file_type() {
    let dir = Scratch::new("latin1");
    let path = dir.join("latin1.json");
    std::fs::write(&path, b"{\"Height\": 10, \"name\": \"caf\xe9\"}").unwrap();
    assert_eq!(load_refused(&path).code(), ErrorCode::InvalidFileType);
}

#[test]
fn binary_text_is_invalid_file_type() {
    let err = refuse("{\"Height\": 10\0}");
    assert_eq!(err.code(), ErrorCode::InvalidFileType, "{err}");
}

#[test]
fn non_json_documents_are_invalid_file_type() {
    for (text, starts) in [
        ("Height: 10\nWidth: 10\n", "Height"),
        ("<?xml version=\"1.0\"?>\n<scene/>\n", "<?xml"),
        ("# My scene\n\nA sphere in a room.\n", "# My"),
        ("// a scene\n  [1, 2, 3]\n", "[1"),
        ("\"a string\"", "\"a string"),
        ("  42\n", "42"),
        ("true", "true"),
        ("null", "null"),
    ] {
        let err = refuse(text);
        assert_eq!(err.problems.len(), 1, "{text:?}: {err}");
        let p = &err.problems[0];
        assert_eq!(p.code, ErrorCode::InvalidFileType, "{text:?}: {p}");
        assert_eq!(pos(p), Some(at(text, starts)), "{text:?}: {p}");
    }
    // The same through a file.
    let dir = Scratch::new("notes");
    let path = dir.join("notes.json");
    std::fs::write(&path, "Height = 10\n").unwrap();
    assert_eq!(load_refused(&path).code(), ErrorCode::InvalidFileType);
}

#[test]
fn empty_and_whitespace_only_files_are_file_empty() {
    let dir = Scratch::new("empty");
    for (name, content) in [
        ("empty.json", ""),
        ("blank.json", " \n\t\r\n  \n"),
        ("bom.json", "\u{feff}"),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, content).unwrap();
        let err = load_refused(&path);
        assert_eq!(err.problems.len(), 1, "{name}: {err}");
        assert_eq!(err.code(), ErrorCode::FileEmpty, "{name}: {err}");
        assert_eq!(err.problems[0].field, None);
    }
    for text in [
        "",
        "   ",
        "\n\n\n",
        "\t \r\n",
        "// only a comment\n/* and another */\n",
    ] {
        assert_eq!(refuse(text).code(), ErrorCode::FileEmpty, "{text:?}");
    }
}

// ------------------------------------------------------------ PARSE_ERROR

#[test]
fn missing_data_file_is_parse_error_at_its_line_and_column() {
    let text = data("valid-MissingData.json");
    let err = refuse(&text);
    assert_eq!(err.problems.len(), 1, "{err}");
    let p = &err.problems[0];
    assert_eq!(p.code, ErrorCode::ParseError);
    // `"ShadingModel" : ,` — the comma where the value should be.
    let (line, col) = at(&text, "\"ShadingModel\" : ,");
    assert_eq!(pos(p), Some((line, col + "\"ShadingModel\" : ".len())));
    assert_eq!((line, col + 17), (36, 19));
    // The offending line is shown.
    assert_eq!(
        p.snippet.as_deref().map(str::trim),
        Some("\"ShadingModel\" : ,")
    );
    // And through the loader, with the file name.
    let path = root().join("tests/data/valid-MissingData.json");
    let err = load_refused(&path);
    assert_eq!(err.code(), ErrorCode::ParseError);
    assert_eq!(err.problems[0].line, Some(36));
}

/// JSON forbids raw control characters inside strings and knows four
/// whitespace characters: each case is refused at the character itself,
/// naming the rule.
#[test]
fn control_characters_in_strings_and_foreign_whitespace_are_refused_where_they_are() {
    let cases: [(String, &str, &str); 6] = [
        (
            with_object("\"normals\": \"wel\tded\""),
            "\tded",
            "a tab inside a string",
        ),
        (
            scene_with(OBJ, LIGHT, OBS).replace("\"Phong\"", "\"Pho\nng\""),
            "\nng",
            "a line break inside a string",
        ),
        (
            scene_with(OBJ, LIGHT, OBS).replace("\"Phong\"", "'Pho\rng'"),
            "\rng",
            "a line break inside a string",
        ),
        (
            scene_with(OBJ, LIGHT, OBS).replace("\"Gouraud\"", "\"Gour\u{1}aud\""),
            "\u{1}aud",
            "the control character U+0001 inside a string",
        ),
        (
            scene_with(OBJ, LIGHT, OBS).replace(",\n  \"Object\"", ",\u{c}\n  \"Object\""),
            "\u{c}\n  \"Object\"",
            "a form feed (U+000C) between values",
        ),
        (
            scene_with(OBJ, LIGHT, OBS).replace("\"Width\": 10", "\"Width\":\u{a0}10"),
            "\u{a0}10",
            "a no-break space (U+00A0) between values",
        ),
    ];
    for (text, needle, rule) in cases {
        let err = refuse(&text);
        assert_eq!(err.problems.len(), 1, "{text:?}: {err}");
        let p = &err.problems[0];
        assert_eq!(p.code, ErrorCode::ParseError, "{text:?}: {p}");
        assert_eq!(pos(p), Some(at(&text, needle)), "{text:?}: {p}");
        assert!(p.rule.contains(rule), "{text:?}: {}", p.rule);
        assert!(p.file.as_deref() == Some("s.json"), "{p}");
    }
    // The escaped forms, and any text in comments, are fine.
    for text in [
        with_object("\"normals\": \"welded\" /* a\ttab, a\u{c}form feed */"),
        scene_with(OBJ, LIGHT, OBS).replace("\"Phong\"", "\"Pho\\u006eg\""),
        scene_with(OBJ, LIGHT, OBS).replace(",\n", ",\r\n\t// \u{c}\n"),
    ] {
        parse_scene(&text, None, Missing::Refuse).unwrap_or_else(|e| panic!("{text:?}: {e}"));
    }
}

#[test]
fn malformed_json_reports_line_column_and_line() {
    // (text, where the problem is, the line shown)
    let cases: &[(&str, (usize, usize), &str)] = &[
        // a key with no value
        (
            "{\n  \"Height\": 10,\n  \"Width\": ,\n}",
            (3, 12),
            "  \"Width\": ,",
        ),
        // a missing comma between members
        (
            "{\n  \"Height\": 10\n  \"Width\": 10\n}",
            (3, 3),
            "  \"Width\": 10",
        ),
        // a missing comma inside an array
        (
            "{\"Object\": {\"type\": \"cube\", \"position\": [1 2 3]}}",
            (1, 44),
            "",
        ),
        // an unterminated string
        (
            "{\n  \"ShadingModel\": \"Gouraud\n}",
            (2, 19),
            "  \"ShadingModel\": \"Gouraud",
        ),
        // a bad escape
        ("{\"ShadingModel\": \"Gou\\qraud\"}", (1, 22), ""),
        // an exponent without digits
        ("{\"Height\": 1e}", (1, 14), ""),
        // NaN is not JSON
        ("{\n\"Height\": NaN}", (2, 11), "\"Height\": NaN}"),
        // two documents
        ("{} {}", (1, 4), "{} {}"),
        // an unclosed object: reported where the text ends
        (
            "{\n  \"Height\": 10,\n  \"Width\": 10\n",
            (3, 14),
            "  \"Width\": 10",
        ),
        // an unclosed array
        (
            "{\"Object\": [\n  {\"type\": \"cube\"}",
            (2, 19),
            "  {\"type\": \"cube\"}",
        ),
        // an unterminated block comment
        ("{\"Height\": 10, /* never closed\n}", (1, 16), ""),
    ];
    for (text, (line, col), shown) in cases {
        let err = refuse(text);
        assert_eq!(err.problems.len(), 1, "{text:?}: {err}");
        let p = &err.problems[0];
        assert_eq!(p.code, ErrorCode::ParseError, "{text:?}: {p}");
        assert_eq!(pos(p), Some((*line, *col)), "{text:?}: {p}");
        let expect_line = if shown.is_empty() {
            text.lines().nth(line - 1).unwrap()
        } else {
            shown
        };
        assert_eq!(p.snippet.as_deref(), Some(expect_line), "{text:?}: {p}");
    }
}

#[test]
fn unclosed_bracket_names_where_it_opened() {
    let text = "{\n  \"Object\": [\n    {\"type\": \"cube\"\n";
    let p = &refuse(text).problems[0];
    assert_eq!(p.code, ErrorCode::ParseError);
    let (l, c) = at(text, "{\"type\"");
    assert!(p.rule.contains(&format!("line {l}, column {c}")), "{p}");
}

#[test]
fn deep_nesting_is_parse_error_not_a_crash() {
    for text in [
        "[".repeat(100_000),
        format!("{{\"Object\": {}", "[".repeat(100_000)),
        format!("{{\"a\": {}1{}}}", "[".repeat(1000), "]".repeat(1000)),
        format!("{{{}", "{\"a\": ".repeat(10_000)),
    ] {
        let err = parse_scene(&text, None, Missing::UseDefaults).unwrap_err();
        assert!(
            matches!(
                err.code(),
                ErrorCode::ParseError | ErrorCode::InvalidFileType
            ),
            "{err}"
        );
    }
    let text = format!("{{\"a\": {}1{}}}", "[".repeat(1000), "]".repeat(1000));
    let p = &refuse(&text).problems[0];
    assert_eq!(p.code, ErrorCode::ParseError);
    assert!(p.rule.contains("nested"), "{p}");
}

#[test]
fn trailing_commas_and_comments_are_accepted() {
    let text = r#"
// A scene written by hand.
{
  /* the room */
  "Height": 10, "Width": 10, "Depth": 10,   // metres, say
  "LightingModel": "Phong", /* inline */ "ShadingModel": "Flat",
  "Object": [
    { "type": "cube", "position": [5, 1, 5,], "base_colour": [10, 20, 30,], },
  ],
  "LightSource": [ { "type": "point", "position": [8, 8, 8], }, ],
  "Observer": { "position": [5, 5, 9], "direction": [0, 0, -1], },
}
// the end
"#;
    let s = accept(text);
    assert_eq!(s.objects[0].material.base_colour.to_array(), [10, 20, 30]);
    assert_eq!(s.shading, lightlab::scene::ShadingModel::Flat);
    // tests/data/valid-AllInputs.json (trailing commas) loads.
    let s = accept(&data("valid-AllInputs.json"));
    assert_eq!((s.width, s.height, s.depth), (50.0, 50.0, 50.0));
}

#[test]
fn unquoted_keys_may_hold_underscores() {
    // The scene-format doc allows unquoted keys; `light_colour` and
    // `base_colour` hold an underscore.
    let text = "{Height:10, Width:10, Depth:10, LightingModel:'Phong', ShadingModel:'Flat', \
        Object:[{type:'cube', position:[5,1,5], base_colour:[1,2,3], spec_colour:[4,5,6]}], \
        LightSource:[{type:'point', light_colour:[255,0,0]}]}";
    let s = accept(text);
    assert_eq!(s.lights[0].colour.to_array(), [255, 0, 0]);
    assert_eq!(s.objects[0].material.base_colour.to_array(), [1, 2, 3]);
    assert_eq!(s.objects[0].material.spec_colour.to_array(), [4, 5, 6]);
    // An unquoted key that is not a key is still an unknown key, with its hint.
    let text = with_light("light_color: [1, 2, 3]");
    let p = one_at(
        &text,
        ErrorCode::UnknownField,
        "LightSource[0].light_color",
        "light_color",
    );
    assert!(p.rule.contains("did you mean `light_colour`?"), "{p}");
    // Numbers stay JSON numbers: the JSON5 forms are malformed JSON.
    for (number, what) in [
        ("0x0A", "Hexadecimal"),
        ("+10", "plus"),
        (".5", "decimal point"),
        ("10.", "decimal point"),
        ("Infinity", "token"),
        ("NaN", "token"),
    ] {
        let text = format!("{{\"Height\": {number}}}");
        let err = refuse(&text);
        assert_eq!(err.problems.len(), 1, "{number}: {err}");
        let p = &err.problems[0];
        assert_eq!(p.code, ErrorCode::ParseError, "{number}: {p}");
        assert!(p.rule.contains(what), "{number}: {p}");
        assert_eq!(pos(p), Some((1, 12)), "{number}: {p}");
    }
}

// ---------------------------------------------------------- TYPE_MISMATCH

#[test]
fn string_where_a_number_belongs_is_type_mismatch() {
    let text = scene_with(OBJ, LIGHT, OBS).replace("\"Height\": 10", "\"Height\": \"ten\"");
    let p = one_at(&text, ErrorCode::TypeMismatch, "Height", "\"ten\"");
    assert_eq!(p.value.as_deref(), Some("\"ten\""));

    let text = with_object(r#""ka": "0.5""#);
    one_at(&text, ErrorCode::TypeMismatch, "Object[0].ka", "\"0.5\"");

    let text = with_object(r#""base_colour": [255, "128", 0]"#);
    one_at(
        &text,
        ErrorCode::TypeMismatch,
        "Object[0].base_colour[1]",
        "\"128\"",
    );

    let text = scene_with(r#"{"type": "cube", "position": [5, "1", 5]}"#, LIGHT, OBS);
    one_at(
        &text,
        ErrorCode::TypeMismatch,
        "Object[0].position[1]",
        "\"1\"",
    );

    let text = with_light(r#""intensity": "bright""#);
    one_at(
        &text,
        ErrorCode::TypeMismatch,
        "LightSource[0].intensity",
        "\"bright\"",
    );

    let text = with_observer(r#"{"position": [5, 5, 9], "fov": "wide"}"#);
    one_at(&text, ErrorCode::TypeMismatch, "Observer.fov", "\"wide\"");
}

#[test]
fn other_type_mismatches() {
    let cases: Vec<(String, &str, &str)> = vec![
        (with_object(r#""size": true"#), "Object[0].size", "true"),
        (with_object(r#""alpha": 3.5"#), "Object[0].alpha", "3.5"),
        (with_object(r#""detail": [4]"#), "Object[0].detail", "[4]"),
        (
            with_object(r#""spec_colour": "white""#),
            "Object[0].spec_colour",
            "\"white\"",
        ),
        (
            with_object(r#""base_colour": [1, 2]"#),
            "Object[0].base_colour",
            "[1, 2]",
        ),
        (
            with_light(r#""direction": [1, 2, 3, 4]"#),
            "LightSource[0].direction",
            "[1, 2, 3, 4]",
        ),
        (
            with_light(r#""intensity": [1, null, 1]"#),
            "LightSource[0].intensity[1]",
            "null",
        ),
        (with_light(r#""falloff": 2"#), "LightSource[0].falloff", "2"),
        (
            scene_with(r#"{"type": 4}"#, LIGHT, OBS),
            "Object[0].type",
            "4",
        ),
        (scene_with("42", LIGHT, OBS), "Object[0]", "42"),
        (scene_with(OBJ, "\"sun\"", OBS), "LightSource[0]", "\"sun\""),
        (with_observer("\"here\""), "Observer", "\"here\""),
        (
            with_observer(r#"{"position": 5}"#),
            "Observer.position",
            "5",
        ),
    ];
    for (text, field, needle) in &cases {
        let p = one(text, ErrorCode::TypeMismatch, field);
        // The needle may also occur in the base text: the problem is at one
        // of its occurrences.
        let places: Vec<(usize, usize)> = (0..text.matches(needle).count())
            .map(|n| at_nth(text, needle, n))
            .collect();
        assert!(
            places.contains(&pos(&p).unwrap()),
            "{field}: {p} ({needle:?} at {places:?})"
        );
    }
    let top: Vec<(String, &str)> = vec![
        (format!("{{{HEAD}, \"Room\": \"yes\"}}"), "Room"),
        (format!("{{{HEAD}, \"Object\": 3}}"), "Object"),
        (format!("{{{HEAD}, \"LightSource\": null}}"), "LightSource"),
        (format!("{{{HEAD}, \"Observer\": [1]}}"), "Observer"),
        (
            format!("{{{HEAD}}}").replace("\"Gouraud\"", "3"),
            "ShadingModel",
        ),
    ];
    for (text, field) in &top {
        one(text, ErrorCode::TypeMismatch, field);
    }
}

// ---------------------------------------------------------- UNKNOWN_FIELD

#[test]
fn unknown_key_suggests_the_key_meant() {
    let text = scene_with(r#"{"type": "sphere", "postion": [5, 1, 5]}"#, LIGHT, OBS);
    let p = one_at(
        &text,
        ErrorCode::UnknownField,
        "Object[0].postion",
        "\"postion\"",
    );
    assert!(p.rule.contains("did you mean `position`?"), "{p}");

    let text = format!("{{{HEAD}, \"Heigth\": 10}}");
    let err = refuse(&text);
    let p = err
        .problems
        .iter()
        .find(|p| p.code == ErrorCode::UnknownField)
        .unwrap();
    assert_eq!(p.field.as_deref(), Some("Heigth"));
    assert!(p.rule.contains("did you mean `Height`?"), "{p}");

    let text = with_light(r#""colour": [1, 2, 3]"#);
    let p = one_at(
        &text,
        ErrorCode::UnknownField,
        "LightSource[0].colour",
        "\"colour\"",
    );
    assert!(p.rule.contains("`light_colour`"), "{p}");

    let text = with_observer(r#"{"position": [5, 5, 9], "FOV": 50, "zoom": 2}"#);
    let p = one_at(&text, ErrorCode::UnknownField, "Observer.zoom", "\"zoom\"");
    // No close key: the keys are listed instead.
    assert!(p.rule.contains("position, direction, fov"), "{p}");

    // Two letters swapped count as one slip, at the top level too.
    for (typo, meant) in [
        ("Widht", "Width"),
        ("Dpeth", "Depth"),
        ("Ovserver", "Observer"),
    ] {
        let text = format!("{{{HEAD}, \"{typo}\": 10}}");
        let p = one_at(&text, ErrorCode::UnknownField, typo, &format!("\"{typo}\""));
        assert!(p.rule.contains(&format!("did you mean `{meant}`?")), "{p}");
    }
    let text = with_object(r#""base_colour": [1, 2, 3], "bsae_colour": [1, 2, 3]"#);
    let p = one(&text, ErrorCode::UnknownField, "Object[0].bsae_colour");
    assert!(p.rule.contains("did you mean `base_colour`?"), "{p}");
}

#[test]
fn keys_match_case_insensitively_and_duplicates_are_refused() {
    let text = "{\"height\": 20, \"WIDTH\": 30, \"dEpTh\": 40, \"lightingmodel\": \"phong\", \"SHADINGMODEL\": \"flat\", \"object\": {\"TYPE\": \"cube\", \"Position\": [1, 1, 1], \"KA\": 0.3}}";
    let s = accept(text);
    assert_eq!((s.height, s.width, s.depth), (20.0, 30.0, 40.0));
    assert_eq!(s.objects[0].material.ka, 0.3);
    assert_eq!(s.objects[0].position, glam::Vec3::ONE);

    let text = with_object(r#""KA": 0.3, "ka": 0.4"#);
    let p = one_at(&text, ErrorCode::UnknownField, "Object[0].ka", "\"ka\"");
    assert!(p.rule.contains("duplicate"), "{p}");
    // The value shown is the repeated key's value, not its name; the rule
    // names both spellings and where the first one is.
    assert_eq!(p.value.as_deref(), Some("0.4"), "{p}");
    let (line, col) = at(&text, "\"KA\"");
    assert!(
        p.rule.contains("`ka`")
            && !p.rule.contains("`KA`")
            && p.rule.contains(&format!("line {line}, column {col}")),
        "{p}"
    );

    let text = format!("{{{HEAD}, \"height\": 12}}");
    let p = one_at(&text, ErrorCode::UnknownField, "Height", "\"height\"");
    assert_eq!(p.value.as_deref(), Some("12"), "{p}");
    assert!(
        p.to_string()
            .contains("Height = 12: duplicate key: `height`"),
        "{p}"
    );
    let text = format!("{{{HEAD}, \"Height\": 12}}");
    let p = one_at(&text, ErrorCode::UnknownField, "Height", "\"Height\": 12");
    assert!(
        p.rule
            .starts_with("duplicate key: `Height` is already given at line 1, column 2"),
        "{p}"
    );
}

// ---------------------------------------------------------- MISSING_FIELD

#[test]
fn missing_asked_keys_name_each_key_and_the_flag() {
    let body = r#""Object": {"type": "cube", "position": [1, 1, 1]}"#;
    let text = format!("{{{body}}}");
    let err = refuse(&text);
    let mut fields: Vec<&str> = err
        .problems
        .iter()
        .map(|p| {
            assert_eq!(p.code, ErrorCode::MissingField, "{p}");
            assert!(p.rule.contains("--defaults"), "{p}");
            p.field.as_deref().unwrap()
        })
        .collect();
    fields.sort();
    assert_eq!(
        fields,
        ["Depth", "Height", "LightingModel", "ShadingModel", "Width"]
    );
    // Each one alone.
    for key in ["Height", "Width", "Depth", "LightingModel", "ShadingModel"] {
        let head: Vec<&str> = HEAD
            .split(", ")
            .filter(|kv| !kv.starts_with(&format!("\"{key}\"")))
            .collect();
        let text = format!("{{{}, {body}}}", head.join(", "));
        let p = one(&text, ErrorCode::MissingField, key);
        assert!(p.rule.contains("--defaults"), "{p}");
    }
    // With the defaults they are filled in silently.
    let s = parse_scene(&text, None, Missing::UseDefaults).unwrap();
    assert_eq!((s.width, s.height, s.depth), (10.0, 10.0, 10.0));
}

#[test]
fn other_missing_fields() {
    let text = scene_with(r#"{"position": [5, 1, 5]}"#, LIGHT, OBS);
    one_at(
        &text,
        ErrorCode::MissingField,
        "Object[0].type",
        "{\"position\": [5, 1, 5]}",
    );

    let text = scene_with(OBJ, r#"{"position": [8, 8, 8]}"#, OBS);
    one_at(
        &text,
        ErrorCode::MissingField,
        "LightSource[0].type",
        "{\"position\": [8, 8, 8]}",
    );

    let text = scene_with("", LIGHT, OBS);
    one_at(&text, ErrorCode::MissingField, "Object", "[]");

    let text = scene_with(OBJ, "", OBS);
    one_at(&text, ErrorCode::MissingField, "LightSource", "[]");

    let text = with_observer("[]");
    one_at(&text, ErrorCode::MissingField, "Observer", "[]");
}

// --------------------------------------------------- INVALID_R / _G / _B

#[test]
fn colour_channels() {
    let text = with_object(r#""base_colour": [256, 0, 0]"#);
    let p = one_at(&text, ErrorCode::InvalidR, "Object[0].base_colour", "256");
    assert_eq!(p.value.as_deref(), Some("256"));

    let text = with_object(r#""spec_colour": [0, -1, 0]"#);
    one_at(&text, ErrorCode::InvalidG, "Object[0].spec_colour", "-1");

    let text = with_light(r#""light_colour": [0, 0, 12.5]"#);
    one_at(
        &text,
        ErrorCode::InvalidB,
        "LightSource[0].light_colour",
        "12.5",
    );

    // All three at once, each reported.
    let text = with_object(r#""base_colour": [300, 1e9, -0.5]"#);
    let codes: Vec<ErrorCode> = refuse(&text).problems.iter().map(|p| p.code).collect();
    assert_eq!(
        codes,
        [
            ErrorCode::InvalidR,
            ErrorCode::InvalidG,
            ErrorCode::InvalidB
        ]
    );

    // The bounds themselves are fine.
    let s = accept(&with_object(r#""base_colour": [0, 255, 7.0]"#));
    assert_eq!(s.objects[0].material.base_colour.to_array(), [0, 255, 7]);
}

// ------------------------------------ COEFFICIENT_TOO_LOW / _TOO_HIGH

#[test]
fn coefficient_ranges() {
    use ErrorCode::{CoefficientTooHigh as High, CoefficientTooLow as Low};
    // (member, code, field key, value as written)
    let object_cases = [
        ("\"ka\": -0.1", Low, "ka", "-0.1"),
        ("\"ka\": 1.1", High, "ka", "1.1"),
        ("\"kd\": 0.49", Low, "kd", "0.49"),
        ("\"kd\": 1.01", High, "kd", "1.01"),
        ("\"ks\": -1", Low, "ks", "-1"),
        ("\"ks\": 2", High, "ks", "2"),
        ("\"alpha\": -1", Low, "alpha", "-1"),
        ("\"alpha\": 1001", High, "alpha", "1001"),
        ("\"alpha\": 1e400", High, "alpha", "1e400"),
        ("\"size\": 0", Low, "size", "0"),
        ("\"size\": -2", Low, "size", "-2"),
        ("\"size\": 1e400", High, "size", "1e400"),
        ("\"detail\": 0", Low, "detail", "0"),
        ("\"detail\": 100000", High, "detail", "100000"),
    ];
    for (member, code, key, value) in object_cases {
        let text = with_object(member);
        let field = format!("Object[0].{key}");
        let p = one(&text, code, &field);
        assert_eq!(p.value.as_deref(), Some(value), "{p}");
        // The value starts after `"key": `.
        let (l, c) = at(&text, member);
        assert_eq!(pos(&p), Some((l, c + key.len() + 4)), "{p}");
    }
    let light_cases = [
        ("\"intensity\": -1", Low, "intensity", "-1"),
        (
            "\"intensity\": [1, -0.5, 1]",
            Low,
            "intensity",
            "[1, -0.5, 1]",
        ),
        ("\"intensity\": 1e400", High, "intensity", "1e400"),
        ("\"angle\": 0", Low, "angle", "0"),
        ("\"angle\": 90", High, "angle", "90"),
    ];
    for (member, code, key, value) in light_cases {
        let text = with_light(member);
        let p = one(&text, code, &format!("LightSource[0].{key}"));
        assert_eq!(p.value.as_deref(), Some(value), "{p}");
        let (l, c) = at(&text, member);
        assert_eq!(pos(&p), Some((l, c + key.len() + 4)), "{p}");
    }
    for (fov, code) in [("0", Low), ("-5", Low), ("180", High), ("1e400", High)] {
        let text = with_observer(&format!("{{\"position\": [5, 5, 9], \"fov\": {fov}}}"));
        let p = one(&text, code, "Observer.fov");
        assert_eq!(p.value.as_deref(), Some(fov));
    }
    // The bounds themselves are fine.
    accept(&with_object(r#""ka": 0, "kd": 0.5, "ks": 1, "alpha": 0"#));
    accept(&with_object(
        r#""ka": 1, "kd": 1, "ks": 0, "alpha": 1000, "size": 1e-3"#,
    ));
    accept(&with_light(r#""angle": 89.9, "intensity": 0"#));
    accept(&with_observer(r#"{"position": [5, 5, 9], "fov": 179.9}"#));
}

#[test]
fn detail_bounds_depend_on_the_shape() {
    // A sphere needs at least 3 segments around; a cube may have 1 per face.
    let text = scene_with(
        r#"{"type": "sphere", "position": [5, 1, 5], "detail": 2}"#,
        LIGHT,
        OBS,
    );
    one(&text, ErrorCode::CoefficientTooLow, "Object[0].detail");
    let s = accept(&scene_with(
        r#"{"type": "cube", "position": [5, 1, 5], "detail": 1}"#,
        LIGHT,
        OBS,
    ));
    assert_eq!(s.objects[0].detail, Some(1));
}

// ---------------------------------------- HEIGHT / WIDTH / DEPTH limits

#[test]
fn room_extents() {
    use ErrorCode::*;
    for (key, small, large) in [
        ("Height", HeightTooSmall, HeightTooLarge),
        ("Width", WidthTooSmall, WidthTooLarge),
        ("Depth", DepthTooSmall, DepthTooLarge),
    ] {
        for (v, code) in [
            ("0", small),
            ("-3", small),
            ("-1e400", small),
            ("100.5", large),
            ("1e400", large),
            ("1e309", large),
        ] {
            let head = HEAD.replace(&format!("\"{key}\": 10"), &format!("\"{key}\": {v}"));
            let text = format!(
                "{{\n  {head},\n  \"Object\": {{\"type\": \"cube\", \"position\": [1, 1, 1]}}\n}}"
            );
            let p = one(&text, code, key);
            assert_eq!(p.value.as_deref(), Some(v), "{p}");
            let (l, c) = at(&text, &format!("\"{key}\": {v}"));
            assert_eq!(pos(&p), Some((l, c + key.len() + 4)), "{p}");
        }
    }
    // 100 is allowed, and a small room is fine.
    let head = HEAD
        .replace("\"Height\": 10", "\"Height\": 100")
        .replace("\"Width\": 10", "\"Width\": 0.5");
    let s = accept(&format!(
        "{{{head}, \"Object\": {{\"type\": \"cube\", \"position\": [0.25, 1, 1], \"size\": 0.1}}, \"LightSource\": {{\"type\": \"point\", \"position\": [0.25, 50, 5]}}, \"Observer\": {{\"position\": [0.25, 2, 9], \"direction\": [0, 0, -1]}}}}"
    ));
    assert_eq!((s.height, s.width), (100.0, 0.5));
}

#[test]
fn invalid_room_is_reported_once() {
    // The defaulted positions depend on the room; they are not reported again.
    let text = format!("{{{}}}", HEAD.replace("\"Width\": 10", "\"Width\": -1"));
    one(&text, ErrorCode::WidthTooSmall, "Width");
}

// ------------------------------------------------------------- positions

#[test]
fn positions_outside_the_room() {
    let text = scene_with(r#"{"type": "cube", "position": [5, 10.5, 5]}"#, LIGHT, OBS);
    let p = one_at(
        &text,
        ErrorCode::InvalidObjectPosition,
        "Object[0].position",
        "[5, 10.5, 5]",
    );
    assert_eq!(p.value.as_deref(), Some("[5, 10.5, 5]"));

    let text = scene_with(
        r#"{"type": "cube", "position": [-0.001, 1, 1]}"#,
        LIGHT,
        OBS,
    );
    one(
        &text,
        ErrorCode::InvalidObjectPosition,
        "Object[0].position",
    );

    let text = scene_with(OBJ, r#"{"type": "spot", "position": [8, 8, 11]}"#, OBS);
    one_at(
        &text,
        ErrorCode::InvalidLightPosition,
        "LightSource[0].position",
        "[8, 8, 11]",
    );

    let text = scene_with(OBJ, r#"{"type": "point", "position": [8, 1e400, 8]}"#, OBS);
    one(
        &text,
        ErrorCode::InvalidLightPosition,
        "LightSource[0].position",
    );

    let text = with_observer(r#"{"position": [5, 5, 20], "direction": [0, 0, -1]}"#);
    one_at(
        &text,
        ErrorCode::InvalidObsvPosition,
        "Observer.position",
        "[5, 5, 20]",
    );

    // Bounds are inclusive; a directional or ambient light's position does
    // not matter and may lie anywhere.
    accept(&scene_with(
        r#"{"type": "cube", "position": [10, 10, 10]}, {"type": "cube", "position": [0, 0, 0]}"#,
        r#"{"type": "directional", "position": [50, 50, 50], "direction": [0, -1, 0]}, {"type": "ambient", "position": [-5, 0, 0]}"#,
        OBS,
    ));
}

#[test]
fn overlapping_positions() {
    let text = scene_with(OBJ, r#"{"type": "point", "position": [5, 1, 5]}"#, OBS);
    let p = one(
        &text,
        ErrorCode::OverlappingPositions,
        "LightSource[0].position",
    );
    assert_eq!(pos(&p), Some(at_nth(&text, "[5, 1, 5]", 1)));
    assert!(p.rule.contains("Object[0].position"), "{p}");

    let text = scene_with(&format!("{OBJ}, {OBJ}"), LIGHT, OBS);
    let p = one(&text, ErrorCode::OverlappingPositions, "Object[1].position");
    assert_eq!(pos(&p), Some(at_nth(&text, "[5, 1, 5]", 1)));

    let text = with_observer(r#"{"position": [8, 8, 8], "direction": [0, 0, -1]}"#);
    one(&text, ErrorCode::OverlappingPositions, "Observer.position");

    // Two objects left at the default position (the room centre).
    let text = scene_with(r#"{"type": "cube"}, {"type": "torus"}"#, LIGHT, OBS);
    one(&text, ErrorCode::OverlappingPositions, "Object[1].position");
}

// ------------------------------------------------------------------ names

#[test]
fn invalid_names() {
    let text = scene_with(r#"{"type": "sphre", "position": [5, 1, 5]}"#, LIGHT, OBS);
    let p = one_at(
        &text,
        ErrorCode::InvalidShape,
        "Object[0].type",
        "\"sphre\"",
    );
    assert!(p.rule.contains("did you mean `sphere`?"), "{p}");
    assert_eq!(p.value.as_deref(), Some("\"sphre\""));

    let text = scene_with(r#"{"type": "cone", "position": [5, 1, 5]}"#, LIGHT, OBS);
    let p = one(&text, ErrorCode::InvalidShape, "Object[0].type");
    assert!(p.rule.contains("sphere, cube, torus, teapot"), "{p}");

    let text = scene_with(OBJ, r#"{"type": "laser", "position": [8, 8, 8]}"#, OBS);
    one_at(
        &text,
        ErrorCode::InvalidLightType,
        "LightSource[0].type",
        "\"laser\"",
    );

    let text = with_light(r#""falloff": "quadratic""#);
    one_at(
        &text,
        ErrorCode::InvalidFalloff,
        "LightSource[0].falloff",
        "\"quadratic\"",
    );

    let text = with_object(r#""normals": "angle""#);
    let p = one_at(
        &text,
        ErrorCode::InvalidNormals,
        "Object[0].normals",
        "\"angle\"",
    );
    assert!(p.rule.contains("did you mean `angle-weighted`?"), "{p}");

    let text = scene_with(OBJ, LIGHT, OBS).replace("\"Gouraud\"", "\"Smooth\"");
    one_at(
        &text,
        ErrorCode::InvalidShadingModel,
        "ShadingModel",
        "\"Smooth\"",
    );

    let text = scene_with(OBJ, LIGHT, OBS).replace("\"Phong\"", "\"Phongg\"");
    let p = one_at(
        &text,
        ErrorCode::InvalidLightingModel,
        "LightingModel",
        "\"Phongg\"",
    );
    assert!(p.rule.contains("did you mean `Phong`?"), "{p}");
}

// ------------------------------------------------------- INVALID_DIRECTION

/// A problem's code, field and (line, column).
type Found = (ErrorCode, String, Option<(usize, usize)>);

/// The problems' code, field and place, in order.
fn found(err: &Error) -> Vec<Found> {
    err.problems
        .iter()
        .map(|p| (p.code, p.field.clone().unwrap_or_default(), pos(p)))
        .collect()
}

#[test]
fn an_unknown_type_hides_no_other_problem() {
    // A misspelt light type: checked as the type meant, so its position
    // outside the room is reported too.
    let text = scene_with(
        OBJ,
        r#"{"type": "spotlite", "position": [50, 50, 50], "angle": 95}"#,
        OBS,
    );
    assert_eq!(
        found(&refuse(&text)),
        [
            (
                ErrorCode::InvalidLightType,
                "LightSource[0].type".into(),
                Some(at(&text, "\"spotlite\""))
            ),
            (
                ErrorCode::InvalidLightPosition,
                "LightSource[0].position".into(),
                Some(at(&text, "[50, 50, 50]"))
            ),
            (
                ErrorCode::CoefficientTooHigh,
                "LightSource[0].angle".into(),
                Some(at(&text, "95"))
            ),
        ]
    );
    // Misspelt as a directional light, whose position does not matter.
    let text = scene_with(
        OBJ,
        r#"{"type": "directionl", "position": [50, 50, 50], "direction": [0, 0, 0]}"#,
        OBS,
    );
    let codes: Vec<ErrorCode> = refuse(&text).problems.iter().map(|p| p.code).collect();
    assert_eq!(
        codes,
        [ErrorCode::InvalidLightType, ErrorCode::InvalidDirection]
    );
    // No type suggested, and no type at all: every rule a light has applies.
    for light in [
        r#"{"type": "laser", "position": [-1, 5, 5], "direction": [0, 0, 0]}"#,
        r#"{"position": [-1, 5, 5], "direction": [0, 0, 0]}"#,
    ] {
        let text = scene_with(OBJ, light, OBS);
        let codes: Vec<ErrorCode> = refuse(&text).problems.iter().map(|p| p.code).collect();
        let first = if light.contains("laser") {
            ErrorCode::InvalidLightType
        } else {
            ErrorCode::MissingField
        };
        assert_eq!(
            codes,
            [
                first,
                ErrorCode::InvalidLightPosition,
                ErrorCode::InvalidDirection
            ],
            "{light}"
        );
    }

    // Objects: checked as the shape meant, detail included.
    let text = scene_with(
        r#"{"type": "teapt", "position": [5, 20, 5], "detail": 500, "ka": 2}"#,
        LIGHT,
        OBS,
    );
    assert_eq!(
        found(&refuse(&text)),
        [
            (
                ErrorCode::InvalidShape,
                "Object[0].type".into(),
                Some(at(&text, "\"teapt\""))
            ),
            (
                ErrorCode::InvalidObjectPosition,
                "Object[0].position".into(),
                Some(at(&text, "[5, 20, 5]"))
            ),
            (
                ErrorCode::CoefficientTooHigh,
                "Object[0].detail".into(),
                Some(at(&text, "500"))
            ),
            (
                ErrorCode::CoefficientTooHigh,
                "Object[0].ka".into(),
                Some(at(&text, "2}"))
            ),
        ]
    );
    let p = &refuse(&text).problems[2];
    assert!(p.rule.contains("for a teapot"), "{p}");
    // No shape suggested: a detail is refused only when no shape takes it.
    let text = scene_with(
        r#"{"type": "blob", "position": [5, 1, 5], "detail": 300}"#,
        LIGHT,
        OBS,
    );
    one(&text, ErrorCode::InvalidShape, "Object[0].type");
    let text = scene_with(
        r#"{"type": "blob", "position": [5, 1, 5], "detail": 5000}"#,
        LIGHT,
        OBS,
    );
    let err = refuse(&text);
    assert_eq!(err.problems.len(), 2, "{err}");
    let p = &err.problems[1];
    assert_eq!(p.code, ErrorCode::CoefficientTooHigh, "{p}");
    assert_eq!(pos(p), Some(at(&text, "5000")), "{p}");
    assert!(p.rule.contains("1 ≤ detail ≤ 1400"), "{p}");
    let text = scene_with(
        r#"{"type": "blob", "position": [5, 1, 5], "detail": 0}"#,
        LIGHT,
        OBS,
    );
    let err = refuse(&text);
    assert_eq!(err.problems[1].code, ErrorCode::CoefficientTooLow, "{err}");
}

#[test]
fn zero_directions() {
    let text = scene_with(
        OBJ,
        r#"{"type": "spotlight", "position": [8, 8, 8], "direction": [0, 0, 0]}"#,
        OBS,
    );
    let p = one_at(
        &text,
        ErrorCode::InvalidDirection,
        "LightSource[0].direction",
        "[0, 0, 0]",
    );
    assert_eq!(p.value.as_deref(), Some("[0, 0, 0]"));

    let text = scene_with(
        OBJ,
        r#"{"type": "directional", "direction": [0, -0, 0]}"#,
        OBS,
    );
    one(
        &text,
        ErrorCode::InvalidDirection,
        "LightSource[0].direction",
    );

    let text = with_observer(r#"{"position": [5, 5, 9], "direction": [0, 0, 0]}"#);
    one_at(
        &text,
        ErrorCode::InvalidDirection,
        "Observer.direction",
        "[0, 0, 0]",
    );

    let text = with_observer(r#"{"position": [5, 5, 9], "direction": [0, 1e400, 0]}"#);
    one(&text, ErrorCode::InvalidDirection, "Observer.direction");

    // Too short to normalise in 32-bit floats: as good as zero.
    let text = with_observer(r#"{"position": [5, 5, 9], "direction": [1e-30, 0, -1e-30]}"#);
    let p = one(&text, ErrorCode::InvalidDirection, "Observer.direction");
    assert!(p.rule.contains("normalise"), "{p}");

    // A point light's direction does not matter.
    accept(&scene_with(
        OBJ,
        r#"{"type": "point", "position": [8, 8, 8], "direction": [0, 0, 0]}"#,
        OBS,
    ));
}

// ------------------------------------------------------- TOO_MANY_ENTRIES

#[test]
fn too_many_entries() {
    let objects: Vec<String> = (0..65)
        .map(|i| {
            format!(
                r#"{{"type": "cube", "position": [{}, 1, 1]}}"#,
                i as f32 * 0.1
            )
        })
        .collect();
    let text = scene_with(&objects.join(", "), LIGHT, OBS);
    let p = one(&text, ErrorCode::TooManyEntries, "Object");
    assert_eq!(pos(&p), Some(at(&text, "[{\"type\": \"cube\"")));
    assert_eq!(p.value.as_deref(), Some("65 entries"));
    // 64 is fine.
    let s = accept(&scene_with(&objects[..64].join(", "), LIGHT, OBS));
    assert_eq!(s.objects.len(), 64);

    let lights: Vec<String> = (0..17)
        .map(|i| {
            format!(
                r#"{{"type": "point", "position": [{}, 9, 9]}}"#,
                i as f32 * 0.5
            )
        })
        .collect();
    let text = scene_with(OBJ, &lights.join(", "), OBS);
    one(&text, ErrorCode::TooManyEntries, "LightSource");
    let s = accept(&scene_with(OBJ, &lights[..16].join(", "), OBS));
    assert_eq!(s.lights.len(), 16);

    let text = with_observer(&format!("[{OBS}, {OBS}]"));
    one_at(
        &text,
        ErrorCode::TooManyEntries,
        "Observer",
        "[{\"position\"",
    );

    // The entries kept are still checked.
    let mut objects = objects;
    objects[3] = format!(
        r#"{{"type": "cube", "position": [{}, 1, 1], "ka": 7}}"#,
        3.0f32 * 0.1
    );
    let text = scene_with(&objects.join(", "), LIGHT, OBS);
    let err = refuse(&text);
    let got: Vec<(ErrorCode, &str)> = err
        .problems
        .iter()
        .map(|p| (p.code, p.field.as_deref().unwrap()))
        .collect();
    assert_eq!(
        got,
        [
            (ErrorCode::TooManyEntries, "Object"),
            (ErrorCode::CoefficientTooHigh, "Object[3].ka")
        ]
    );
}

// ------------------------------------------------------ all in one run

#[test]
fn all_problems_are_reported_in_one_run() {
    let text = "{\n  \"Height\": 10, \"Width\": 10, \"Depth\": 10,\n  \"LightingModel\": \"Phong\", \"ShadingModel\": \"Flat\",\n  \"Object\": [{\"type\": \"sphere\", \"postion\": [5, 1, 5], \"kd\": 0.1}],\n  \"LightSource\": {\"type\": \"point\", \"light_colour\": [0, 300, 0]}\n}\n";
    let err = refuse(text);
    let got: Vec<(ErrorCode, &str, (usize, usize))> = err
        .problems
        .iter()
        .map(|p| (p.code, p.field.as_deref().unwrap(), pos(p).unwrap()))
        .collect();
    assert_eq!(
        got,
        [
            (
                ErrorCode::UnknownField,
                "Object[0].postion",
                at(text, "\"postion\"")
            ),
            (
                ErrorCode::CoefficientTooLow,
                "Object[0].kd",
                at(text, "0.1")
            ),
            (
                ErrorCode::InvalidG,
                "LightSource[0].light_colour",
                at(text, "300")
            ),
        ]
    );
    // The rendered message lists each one on its own line.
    assert_eq!(err.to_string().lines().count(), 3, "{err}");
}

#[test]
fn problems_are_capped_and_the_rest_counted() {
    let members: Vec<String> = (0..500).map(|i| format!("\"k{i}\": {i}")).collect();
    let text = format!("{{{HEAD}, {}}}", members.join(", "));
    let err = refuse(&text);
    assert_eq!(err.problems.len(), lightlab::io::MAX_PROBLEMS);
    assert!(err
        .problems
        .iter()
        .all(|p| p.code == ErrorCode::UnknownField));
    assert_eq!(err.problems[0].field.as_deref(), Some("k0"));
    let last = err.problems.last().unwrap();
    assert!(last.rule.contains("400 more problems"), "{last}");
}

// ------------------------------------------------------------- coverage

/// Codes no scene file can cause: they belong to mesh construction, image
/// size and output writing.
const NOT_FROM_SCENE_FILES: &[ErrorCode] = &[
    ErrorCode::SamePoints,
    ErrorCode::InvalidMesh,
    ErrorCode::PolygonShapesMismatch,
    ErrorCode::TooFewPoints,
    ErrorCode::TooManyPoints,
    ErrorCode::ImageTooLarge,
    ErrorCode::NoDataToWrite,
    ErrorCode::InvalidOption,
    // Model files (docs/MODEL_FILES.md).
    ErrorCode::ModelParseError,
    ErrorCode::ModelParameterError,
    ErrorCode::ModelEntryError,
    ErrorCode::ModelTypeError,
    ErrorCode::ModelTooLarge,
    // The lab's HTTP answers.
    ErrorCode::NotFound,
    ErrorCode::MethodNotAllowed,
    ErrorCode::BodyTooLarge,
    ErrorCode::HeadTooLarge,
    ErrorCode::ForbiddenHost,
    ErrorCode::Busy,
    ErrorCode::Internal,
];

#[test]
fn every_scene_file_code_is_produced() {
    let scratch = Scratch::new("coverage");
    let dir = scratch.join("dir-for-coverage");
    std::fs::create_dir_all(&dir).unwrap();
    let mut seen: BTreeSet<&'static str> = BTreeSet::new();
    let mut note = |e: Error| {
        for p in &e.problems {
            seen.insert(p.code.as_str());
        }
    };
    note(load_refused(&scratch.join("missing.json")));
    note(load_refused(&dir));
    let texts = [
        String::new(),
        "{".into(),
        "hello".into(),
        scene_with(OBJ, LIGHT, OBS).replace("10,", "\"x\","),
        "{\"Height\": 0, \"Width\": 0, \"Depth\": 0, \"Heigth\": 1}".into(),
        "{\"Height\": 1000, \"Width\": 1000, \"Depth\": 1000}".into(),
        with_object(r#""base_colour": [-1, -1, -1], "ka": -1, "kd": 2"#),
        with_light(r#""falloff": "cubic""#),
        with_object(r#""normals": "smooth""#),
        scene_with(
            r#"{"type": "blob", "position": [11, 0, 0]}, {}"#,
            r#"{"type": "x"}, {"type": "spot", "position": [-1, 0, 0], "direction": [0, 0, 0]}"#,
            r#"[{"position": [-1, -1, -1]}, {}]"#,
        ),
        scene_with(OBJ, LIGHT, OBS)
            .replace("\"Phong\"", "\"x\"")
            .replace("\"Gouraud\"", "\"x\""),
        scene_with(OBJ, r#"{"type": "point", "position": [5, 1, 5]}"#, OBS),
    ];
    for t in &texts {
        note(refuse(t));
    }
    let all: BTreeSet<&str> = ErrorCode::ALL.iter().map(|c| c.as_str()).collect();
    let outside: BTreeSet<&str> = NOT_FROM_SCENE_FILES.iter().map(|c| c.as_str()).collect();
    let expected: BTreeSet<&str> = all.difference(&outside).copied().collect();
    assert_eq!(seen, expected);
}
