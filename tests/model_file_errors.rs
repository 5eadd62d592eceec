//! Every refusal of a model file (docs/MODEL_FILES.md#errors), through
//! `lightlab model check`: its code, its FILE:LINE:COLUMN in the learner's
//! file (never in the generated shader), its message and exit status 2
//! (1 for a file that cannot be read).

mod common;

use common::cli::{run, stderr, Dir};

/// Writes `text` as `name` in a scratch folder and checks it: (exit
/// status, standard error).
fn check(name: &str, text: &str) -> (Option<i32>, String) {
    let dir = Dir::new("errors");
    std::fs::write(dir.0.join(name), text).unwrap();
    let o = run(&dir.0, &["model", "check", name]);
    assert!(
        o.stdout.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    (o.status.code(), stderr(&o))
}

/// The first line of the refusal of `text`, which exits with 2.
fn refusal(name: &str, text: &str) -> String {
    let (code, err) = check(name, text);
    assert_eq!(code, Some(2), "{err}");
    err.lines().next().unwrap_or("").to_string()
}

/// A `.brdf` file of `params` lines and `shader` lines.
fn brdf(params: &[&str], shader: &str) -> String {
    let mut s = String::from("analytic\n::begin parameters\n");
    for p in params {
        s.push_str(p);
        s.push('\n');
    }
    s.push_str("::end parameters\n::begin shader\n");
    s.push_str(shader);
    s.push_str("::end shader\n");
    s
}

const GOOD_BRDF: &str = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(1.0); }\n";

/// A lightlab file: header on lines 1-5, parameters from line 7, the
/// shader block after them.
fn own(params: &[&str], shader: &str) -> String {
    let mut s = String::from(
        "lightlab model\n::begin model\nname Test\nsummary a test\n::end model\n::begin parameters\n",
    );
    for p in params {
        s.push_str(p);
        s.push('\n');
    }
    s.push_str("::end parameters\n::begin shader\n");
    s.push_str(shader);
    s.push_str("::end shader\n");
    s
}

#[test]
fn a_glsl_syntax_error_is_at_its_line_in_the_file() {
    // Line 7 of the file is `    return vec3(1.0)`; naga finds the
    // missing `;` at the `}` of line 8.
    let text = brdf(
        &[],
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{\n    return vec3(1.0)\n}\n",
    );
    let (code, err) = check("syntax.brdf", &text);
    assert_eq!(code, Some(2));
    assert_eq!(
        err,
        "MODEL_PARSE_ERROR syntax.brdf:8:1: Expected Semicolon, found RightBrace\n    | }\n"
    );
}

#[test]
fn columns_count_characters_and_tabs_count_one() {
    // `\tfloat a = 1.0; /* ·· */ float b = ;`: the tab is column 1, the
    // `;` after `=` column 36 though it is byte 38.
    let text = brdf(
        &[],
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n\tfloat a = 1.0; /* ·· */ float b = ;\n    return vec3(a);\n}\n",
    );
    let line = refusal("columns.brdf", &text);
    assert!(
        line.starts_with("MODEL_PARSE_ERROR columns.brdf:6:36: "),
        "{line}"
    );
}

#[test]
fn a_brdf_comment_line_in_the_shader_keeps_the_lines_in_place() {
    // BRDF Explorer drops `#` lines even in the shader: here line 6 is
    // such a comment, and the error on line 7 is reported on line 7.
    let text = brdf(
        &[],
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n# not GLSL, a comment\n    return nothing;\n}\n",
    );
    let line = refusal("comment.brdf", &text);
    assert!(
        line.starts_with("MODEL_PARSE_ERROR comment.brdf:7:12: "),
        "{line}"
    );
    assert!(line.contains("nothing"), "{line}");
}

#[test]
fn a_type_error_is_at_its_expression_with_nagas_message() {
    let text = brdf(
        &[],
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{\n    return 1.0 + true;\n}\n",
    );
    let line = refusal("type.brdf", &text);
    assert!(
        line.starts_with("MODEL_TYPE_ERROR type.brdf:7:12: "),
        "{line}"
    );
    // naga's message, its types written as GLSL writes them.
    assert!(
        line.starts_with(
            "MODEL_TYPE_ERROR type.brdf:7:12: in function `BRDF`: Operation Add can't work with "
        ),
        "{line}"
    );
    assert!(
        line.contains("(of type `float`) and ") && line.ends_with("(of type `bool`)"),
        "{line}"
    );
}

#[test]
fn a_value_returned_of_the_wrong_type_names_the_type_wanted() {
    let text = brdf(
        &[],
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n{\n    return 1.0;\n}\n",
    );
    assert_eq!(
        refusal("return.brdf", &text),
        "MODEL_TYPE_ERROR return.brdf:7:12: in function `BRDF`: the value returned is not a \
         `vec3`, the function's return type"
    );
}

#[test]
fn a_missing_or_mistyped_brdf_names_what_is_expected() {
    let text = brdf(&[], "vec3 brdf(vec3 L, vec3 V) { return L; }\n");
    assert_eq!(
        refusal("missing.brdf", &text),
        "MODEL_ENTRY_ERROR missing.brdf:4:1: no function `BRDF`: a .brdf file's shader block \
         defines `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`"
    );
    let text = brdf(
        &["float n 1 10 2"],
        "float sq(float x) { return x * x; }\nfloat BRDF(vec3 L, vec3 V, vec3 N) { return 1.0; }\n",
    );
    assert_eq!(
        refusal("signature.brdf", &text),
        "MODEL_ENTRY_ERROR signature.brdf:7:1: expected `vec3 BRDF(vec3 L, vec3 V, vec3 N, \
         vec3 X, vec3 Y)`, found `float BRDF(vec3 L, vec3 V, vec3 N)`"
    );
}

#[test]
fn a_lightlab_file_without_a_term_function_or_with_a_wrong_one_is_refused() {
    let text = own(&[], "vec3 shade(Local x) { return x.light; }\n");
    assert_eq!(
        refusal("none.model", &text),
        "MODEL_ENTRY_ERROR none.model:8:1: no term function: a lightlab model file's shader \
         block defines at least one of `vec3 ambient_term(Local x)`, `vec3 diffuse_term(Local \
         x)` and `vec3 specular_term(Local x)`"
    );
    let text = own(&[], "\nvec3 difuse_term(Local x) { return x.light; }\n");
    let line = refusal("typo.model", &text);
    assert!(
        line.starts_with("MODEL_ENTRY_ERROR typo.model:10:1: no term function"),
        "{line}"
    );
    assert!(
        line.ends_with("`difuse_term` is none of them: did you mean `diffuse_term`?"),
        "{line}"
    );
    let text = own(&[], "vec3 diffuse_term(vec3 n) { return n; }\n");
    assert_eq!(
        refusal("wrong.model", &text),
        "MODEL_ENTRY_ERROR wrong.model:9:1: expected `vec3 diffuse_term(Local x)`, found \
         `vec3 diffuse_term(vec3 n)`"
    );
}

#[test]
fn each_bad_parameter_line_names_its_line_and_column() {
    // (line, the refusal after the file name): parameter lines start at
    // line 3 of a .brdf file.
    let cases: &[(&[&str], &str)] = &[
        (
            &["vec4 c 0 1 0"],
            "3:1: `vec4` is not a parameter type: a parameter line starts with float, bool or \
             color (BRDF Explorer's)",
        ),
        (
            &["colour c 1 1 1"],
            "3:1: `colour` is not a parameter type: a parameter line starts with float, bool or \
             color (BRDF Explorer's); did you mean `color`?",
        ),
        (&["float a 2 1 1"], "3:9 a = 2: MIN 2 is greater than MAX 1"),
        (
            &["float a 0 1 2"],
            "3:13 a = 2: the default lies in MIN..=MAX: 0 ≤ a ≤ 1",
        ),
        (
            &["float a 0 1"],
            "3:12: `float NAME MIN MAX DEFAULT`: DEFAULT is missing",
        ),
        (&["float a 0 one 0"], "3:11 a = one: MAX is a finite number"),
        (
            &["float a 0 1 0.5 0.7"],
            "3:17 a = 0.7: `float NAME MIN MAX DEFAULT` ends after its last value; a comment \
             starts with `#`",
        ),
        (
            &["float a 0 1 0.5", "# a comment", "bool a 1"],
            "5:6 a: a second parameter `a`; the first is declared at line 3",
        ),
        (
            &["float 2a 0 1 0"],
            "3:7 2a: a parameter's name is a GLSL identifier: a letter or `_`, then letters, \
             digits and `_`",
        ),
        (
            &["float exp 0 1 0.5"],
            "3:7 exp: `exp` is a GLSL built-in function; a parameter of that name would hide it",
        ),
        (
            &["  bool main 1"],
            "3:8 main: `main` is a name of lightlab's generated shader (`main` and names \
             starting with `lightlab_`)",
        ),
        (
            &["float return 0 1 0"],
            "3:7 return: `return` cannot name a parameter: a GLSL keyword or reserved word",
        ),
        (&["bool b 2"], "3:8 b = 2: a bool's default is 0 or 1"),
        (&["color c 1 2 0"], "3:11 c = 2: G lies in 0..=1"),
    ];
    for (lines, expected) in cases {
        let text = brdf(lines, GOOD_BRDF);
        assert_eq!(
            refusal("p.brdf", &text),
            format!("MODEL_PARAMETER_ERROR p.brdf:{expected}"),
            "{lines:?}"
        );
    }
    // lightlab's format: parameter lines from line 7.
    let cases: &[(&[&str], &str)] = &[
        (
            &["int n 0 10 2.5 \"x\""],
            "7:12 n = 2.5: DEFAULT is a whole number",
        ),
        (
            &["colour c 0 256 0 \"tint\""],
            "7:12 c = 256: G is an integer 0..=255",
        ),
        (
            &["float a 0 1 0.5 \"doc"],
            "7:17: the doc string has no closing `\"`",
        ),
        (
            &["float a 0 1 0.5 \"doc\" more"],
            "7:23: nothing may follow the doc string but a comment",
        ),
        (
            &["float gl_x 0 1 0.5"],
            "7:7 gl_x: `gl_x` cannot name a parameter: GLSL reserves names starting with `gl_`",
        ),
    ];
    for (lines, expected) in cases {
        let text = own(lines, "vec3 diffuse_term(Local x) { return x.light; }\n");
        assert_eq!(
            refusal("p.model", &text),
            format!("MODEL_PARAMETER_ERROR p.model:{expected}"),
            "{lines:?}"
        );
    }
}

#[test]
fn every_bad_parameter_line_is_reported_in_one_run() {
    let text = brdf(&["float a 2 1 1", "float b 0 1 5", "bool c 1"], GOOD_BRDF);
    let (code, err) = check("all.brdf", &text);
    assert_eq!(code, Some(2));
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "{err}");
    assert!(lines[0].starts_with("MODEL_PARAMETER_ERROR all.brdf:3:9 "));
    assert!(lines[1].starts_with("MODEL_PARAMETER_ERROR all.brdf:4:13 "));
}

#[test]
fn the_block_structure_is_checked() {
    let cases: &[(&str, &str)] = &[
        (
            "shader\n",
            "MODEL_PARSE_ERROR b.brdf:1:1: a model file's first line names its format: \
             `analytic` (a BRDF Explorer .brdf file) or `lightlab model` (lightlab's own); \
             found `shader`",
        ),
        (
            "bparam ggx.brdf\n::begin parameters\nfloat a 0 1 0.5\n::end parameters\n",
            "MODEL_PARSE_ERROR b.brdf:1:1: this is a BRDF Explorer parameter file (`bparam`): it \
             holds slider values for another .brdf file, not a model; load that .brdf file \
             instead",
        ),
        (
            "analytic\n\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return L; }\n",
            "MODEL_PARSE_ERROR b.brdf:3:1: the `shader` block opened here has no `::end shader`",
        ),
        (
            "analytic\n::begin parameters\n::begin shader\n::end shader\n",
            "MODEL_PARSE_ERROR b.brdf:3:1: `::begin shader` inside the `parameters` block \
             opened at line 2; blocks do not nest: close it with `::end parameters` first",
        ),
        (
            "analytic\n::begin parameters\n::end shader\n",
            "MODEL_PARSE_ERROR b.brdf:3:1: `::end shader` does not close the `parameters` block \
             opened at line 2; write `::end parameters`",
        ),
        (
            "analytic\n# only comments\n",
            "MODEL_PARSE_ERROR b.brdf:2:1: no `::begin shader` block: a .brdf file's GLSL, \
             defining `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`, goes between \
             `::begin shader` and `::end shader`",
        ),
    ];
    for (text, expected) in cases {
        assert_eq!(refusal("b.brdf", text), *expected, "{text}");
    }
    let own_cases: &[(&str, &str)] = &[
        (
            "lightlab model\n::begin model\nnmae X\n::end model\n",
            "MODEL_PARSE_ERROR o.model:3:1 nmae: the model block holds `name` and `summary` \
             lines; did you mean `name`?",
        ),
        (
            "lightlab model\n::begin model\nsummary s\n::end model\n::begin shader\n::end shader\n",
            "MODEL_PARSE_ERROR o.model:2:1 name: the model block names the model: add a line \
             `name My model`",
        ),
        (
            "lightlab model\n::begin model\nname X\n::end model\nstray\n::begin shader\n::end shader\n",
            "MODEL_PARSE_ERROR o.model:5:1: text outside any block: write it in a `::begin …` \
             block, or start the line with `#` to make it a comment",
        ),
        (
            "lightlab model\n::begin model\nname X\n::end model\n::begin shaders\n::end shaders\n",
            "MODEL_PARSE_ERROR o.model:5:1: no block `shaders` in a lightlab model file: the \
             blocks are model, parameters and shader; did you mean `shader`?",
        ),
    ];
    for (text, expected) in own_cases {
        assert_eq!(refusal("o.model", text), *expected, "{text}");
    }
}

#[test]
fn blocks_brdf_explorer_ignores_are_noted_and_the_file_loads() {
    let text = format!(
        "analytic\n{}::begin isFunc\nvec3 sampleBRDF() {{ }}\n::end isFunc\nstray text\n",
        brdf(&[], GOOD_BRDF).trim_start_matches("analytic\n")
    );
    let dir = Dir::new("notes");
    std::fs::write(dir.0.join("n.brdf"), text).unwrap();
    let o = run(&dir.0, &["model", "check", "n.brdf"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        stderr(&o),
        "note n.brdf:7: the `isFunc` block (BRDF Explorer's importance sampling) is ignored: \
         lightlab does not sample the BRDF\n\
         note n.brdf:10: text outside any block is ignored, as BRDF Explorer ignores it\n"
    );
}

#[test]
fn the_bounds_are_refused_with_clear_messages() {
    // 65 parameters: the 65th, on line 67, is refused.
    let params: Vec<String> = (0..65).map(|i| format!("float p{i} 0 1 0.5")).collect();
    let refs: Vec<&str> = params.iter().map(String::as_str).collect();
    assert_eq!(
        refusal("many.brdf", &brdf(&refs, GOOD_BRDF)),
        "MODEL_TOO_LARGE many.brdf:67:1: at most 64 parameters; this is parameter 65"
    );
    // An array of 2000 floats, declared on line 5.
    let text = brdf(
        &[],
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n    float a[2000];\n    a[0] = 1.0;\n    return vec3(a[0]);\n}\n",
    );
    let line = refusal("array.brdf", &text);
    assert!(line.starts_with("MODEL_TOO_LARGE array.brdf:6:"), "{line}");
    assert!(
        line.ends_with("`a` is too large: a variable holds at most 1024 numbers"),
        "{line}"
    );
    // A file over 64 KiB.
    let mut text = brdf(&[], GOOD_BRDF);
    text.push_str(&"# padding\n".repeat(7000));
    assert_eq!(
        refusal("big.brdf", &text),
        "INVALID_FILE_TYPE big.brdf: larger than 64 KiB; not a model file"
    );
    // Thousands of functions.
    let mut shader = String::new();
    for i in 0..300 {
        shader.push_str(&format!("float f{i}(float x) {{ return x; }}\n"));
    }
    shader.push_str(GOOD_BRDF);
    let line = refusal("functions.brdf", &brdf(&[], &shader));
    assert_eq!(
        line,
        "MODEL_TOO_LARGE functions.brdf:261:1: at most 256 functions"
    );
}

#[test]
fn a_file_that_cannot_be_read_exits_with_1() {
    let dir = Dir::new("unread");
    let o = run(&dir.0, &["model", "check", "no-such.brdf"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stderr(&o), "INVALID_FILE_NAME no-such.brdf: no such file\n");
    std::fs::write(dir.0.join("empty.brdf"), "\n\n").unwrap();
    let o = run(&dir.0, &["model", "check", "empty.brdf"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o), "FILE_EMPTY empty.brdf: the file is empty\n");
}

/// Cut short anywhere, or with any one line left out, a model file is
/// refused or loaded, never a crash.
#[test]
fn no_prefix_and_no_line_left_out_crashes_the_loader() {
    use lightlab::model_file::ModelFile;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/models");
    let mut texts = Vec::new();
    for name in ["ggx.brdf", "disney.brdf", "ward.brdf"] {
        texts.push(std::fs::read_to_string(format!("{dir}/{name}")).unwrap());
    }
    texts.push(lightlab::model_file::builtin_source(
        lightlab::lighting::LightingModel::Gooch,
    ));
    let mut runs = 0;
    for text in &texts {
        let cuts: Vec<usize> = (0..text.len())
            .step_by(23)
            .filter(|&i| text.is_char_boundary(i))
            .collect();
        for i in cuts {
            let _ = ModelFile::parse(&text[..i], "cut.brdf");
            runs += 1;
        }
        let lines: Vec<&str> = text.lines().collect();
        for skip in 0..lines.len() {
            let without: Vec<&str> = lines
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != skip)
                .map(|(_, l)| *l)
                .collect();
            let _ = ModelFile::parse(&without.join("\n"), "line.brdf");
            runs += 1;
        }
    }
    assert!(runs > 500, "{runs}");
}

/// What docs/MODEL_FILES.md says naga's front end refuses, and what the
/// prelude's names mean for a learner's own definitions.
#[test]
fn what_the_docs_say_is_refused_is_refused_at_its_line() {
    // A uniform of the learner's own (line 5).
    let text = brdf(&[], &format!("uniform float u;\n{GOOD_BRDF}"));
    let line = refusal("uniform.brdf", &text);
    assert!(
        line.starts_with("MODEL_PARSE_ERROR uniform.brdf:5:"),
        "{line}"
    );
    assert!(line.contains("layout(binding=X)"), "{line}");
    // An int variable returned from a float function (line 5).
    let text = brdf(
        &[],
        &format!("float f(float x) {{ int i = 1; return i; }}\n{GOOD_BRDF}"),
    );
    let line = refusal("return.brdf", &text);
    assert!(
        line.starts_with("MODEL_TYPE_ERROR return.brdf:5:"),
        "{line}"
    );
    // A helper of lightlab's prelude defined again (line 9 of a lightlab file).
    let text = own(
        &[],
        "float power(float x, int a) { return x; }\nvec3 diffuse_term(Local x) { return x.light; }\n",
    );
    let line = refusal("power.model", &text);
    assert!(
        line.starts_with("MODEL_PARSE_ERROR power.model:9:"),
        "{line}"
    );
    // A `#define` is GLSL in lightlab's format, a comment in a .brdf file.
    let shader = "#define TWO 2.0\nvec3 diffuse_term(Local x) { return TWO * x.light; }\n";
    let dir = Dir::new("define");
    std::fs::write(dir.0.join("define.model"), own(&[], shader)).unwrap();
    let o = run(&dir.0, &["model", "check", "define.model"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = brdf(
        &[],
        "#define TWO 2.0\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return TWO * L; }\n",
    );
    let line = refusal("define.brdf", &text);
    assert!(
        line.starts_with("MODEL_PARSE_ERROR define.brdf:6:"),
        "{line}"
    );
    assert!(line.contains("TWO"), "{line}");
}
