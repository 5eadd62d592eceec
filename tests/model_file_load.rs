//! Model files that load (docs/MODEL_FILES.md): every built-in model
//! written out by `lightlab model show` is a valid file of lightlab's
//! format with the built-in's parameters, and the `.brdf` files of
//! tests/data/models (written from the papers) load with the parameters
//! they declare.

mod common;

use std::path::Path;

use common::cli::{run, stderr, Dir};
use lightlab::lighting::params::ParamKind;
use lightlab::lighting::LightingModel;
use lightlab::model_file::{builtin_source, Entries, ModelFile, ModelKind, ModelValue, ParamType};

fn models_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/models"))
}

fn load(name: &str) -> ModelFile {
    let path = models_dir().join(name);
    ModelFile::load(&path).unwrap_or_else(|e| panic!("{name} does not load:\n{e}"))
}

#[test]
fn every_built_in_model_shown_is_a_valid_model_file() {
    for model in LightingModel::ALL {
        let d = model.descriptor();
        let text = builtin_source(model);
        let m = ModelFile::parse(&text, format!("{}.model", d.name))
            .unwrap_or_else(|e| panic!("{}:\n{e}\n{text}", d.title));
        assert_eq!(m.kind, ModelKind::Terms);
        assert_eq!(m.name, d.title);
        assert_eq!(m.summary, d.summary);
        assert!(m.notes.is_empty(), "{:?}", m.notes);
        // Every parameter the model reads, with its range, default and doc.
        let names: Vec<&str> = m.params.iter().map(|p| p.name.as_str()).collect();
        let keys: Vec<&str> = d.params.iter().map(|p| p.key()).collect();
        assert_eq!(names, keys, "{}", d.title);
        for (mp, &p) in m.params.iter().zip(d.params) {
            let s = p.spec();
            assert_eq!(mp.doc, s.doc);
            match s.kind {
                ParamKind::Number => {
                    assert_eq!(mp.ty, ParamType::Float);
                    assert_eq!((mp.min, mp.max), (s.min as f64, s.max as f64));
                    assert_eq!(mp.default, ModelValue::Float(d.default_of(p)));
                }
                ParamKind::Integer => {
                    assert_eq!(mp.ty, ParamType::Int);
                    assert_eq!((mp.min, mp.max), (s.min as f64, s.max as f64));
                    assert_eq!(mp.default, ModelValue::Int(d.default_of(p) as i32));
                }
                ParamKind::Colour => {
                    assert_eq!(mp.ty, ParamType::Colour);
                    let c = p.default_colour().map(|c| c as f32 / 255.0);
                    assert_eq!(mp.default, ModelValue::Colour(c));
                }
            }
        }
        // The three term functions, each found with its signature, and
        // one slot per parameter, all members of `material`.
        let Entries::Terms {
            ambient,
            diffuse,
            specular,
        } = m.entries
        else {
            panic!("{}: not a terms model", d.title)
        };
        for (name, h) in [
            ("ambient_term", ambient),
            ("diffuse_term", diffuse),
            ("specular_term", specular),
        ] {
            let h = h.unwrap_or_else(|| panic!("{}: no {name}", d.title));
            assert_eq!(m.module.functions[h].name.as_deref(), Some(name));
        }
        assert_eq!(m.slots.len(), m.params.len());
        for (i, slot) in m.slots.iter().enumerate() {
            assert_eq!(
                m.module.global_variables[slot.global].name.as_deref(),
                Some("material")
            );
            assert_eq!(slot.member, Some(i as u32));
        }
    }
}

#[test]
fn model_show_prints_the_file_and_model_check_accepts_it() {
    let dir = Dir::new("show");
    for model in LightingModel::ALL {
        let name = model.name();
        let o = run(&dir.0, &["model", "show", name]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let text = String::from_utf8(o.stdout).unwrap();
        assert_eq!(text, builtin_source(model));
        let file = format!("{name}.model");
        std::fs::write(dir.0.join(&file), &text).unwrap();
        let o = run(&dir.0, &["model", "check", &file]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let out = String::from_utf8(o.stdout).unwrap();
        let title = model.title();
        assert!(
            out.starts_with(&format!("ok {file}: lightlab model `{title}`, ")),
            "{out}"
        );
        assert!(
            out.trim_end()
                .ends_with("functions ambient_term, diffuse_term, specular_term"),
            "{out}"
        );
    }
    let o = run(&dir.0, &["model", "list"]);
    let names: Vec<&str> = LightingModel::ALL.iter().map(|m| m.name()).collect();
    assert_eq!(
        String::from_utf8(o.stdout).unwrap(),
        names.join("\n") + "\n"
    );
    let o = run(&dir.0, &["model", "show", "ggxx"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("INVALID_LIGHTING_MODEL NAME = ggxx: "),
        "{}",
        stderr(&o)
    );
}

/// (file, its parameters as `type name`, in order).
const BRDF_FILES: &[(&str, &[&str])] = &[
    ("lambert.brdf", &["colour albedo"]),
    ("blinn-phong.brdf", &["float n", "bool divide_by_NdotL"]),
    ("ggx.brdf", &["float alphaG", "float f0", "colour tint"]),
    ("oren-nayar.brdf", &["float sigma", "colour albedo"]),
    (
        "ward.brdf",
        &[
            "float alpha_x",
            "float alpha_y",
            "float rho_d",
            "float rho_s",
            "bool isotropic",
        ],
    ),
    ("constructs.brdf", &["float Kd", "bool flag"]),
    (
        "disney.brdf",
        &[
            "colour baseColor",
            "float metallic",
            "float subsurface",
            "float specular",
            "float roughness",
            "float specularTint",
            "float anisotropic",
            "float sheen",
            "float sheenTint",
            "float clearcoat",
            "float clearcoatGloss",
        ],
    ),
];

#[test]
fn the_brdf_files_written_from_the_papers_load() {
    for &(file, params) in BRDF_FILES {
        let m = load(file);
        assert_eq!(m.kind, ModelKind::Brdf);
        assert_eq!(m.name, file.trim_end_matches(".brdf"));
        assert!(!m.summary.is_empty(), "{file}: its first comment");
        let declared: Vec<String> = m
            .params
            .iter()
            .map(|p| format!("{} {}", p.ty.word(), p.name))
            .collect();
        assert_eq!(declared, params, "{file}");
        let Entries::Brdf(h) = m.entries else {
            panic!("{file}: not a BRDF")
        };
        assert_eq!(m.module.functions[h].name.as_deref(), Some("BRDF"));
        // Each parameter is a global of its own name.
        for (p, slot) in m.params.iter().zip(&m.slots) {
            assert_eq!(slot.member, None);
            let g = &m.module.global_variables[slot.global];
            assert_eq!(g.name.as_deref(), Some(p.name.as_str()));
            assert_eq!(g.space, naga::AddressSpace::Private);
            assert!(g.init.is_none());
        }
    }
    let bp = load("blinn-phong.brdf");
    assert_eq!(bp.params[0].default, ModelValue::Float(100.0));
    assert_eq!(bp.params[1].default, ModelValue::Bool(true));
    let lambert = load("lambert.brdf");
    assert_eq!(lambert.params[0].default, ModelValue::Colour([1.0; 3]));
}

#[test]
fn model_check_summarises_a_brdf_file() {
    let o = run(models_dir(), &["model", "check", "blinn-phong.brdf"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        String::from_utf8(o.stdout).unwrap(),
        "ok blinn-phong.brdf: BRDF Explorer .brdf `blinn-phong`, 2 parameters \
         (float n 1..1000 = 100, bool divide_by_NdotL = true), function BRDF\n"
    );
}

/// GLSL's implicit conversions that BRDF Explorer's files lean on, each
/// accepted: int arguments to float functions, int operands, int
/// initialisers, and an int returned from a float function (GLSL 4.20's
/// rule, which lightlab applies to naga's IR).
#[test]
fn implicit_int_to_float_conversions_are_accepted() {
    let text = "analytic\n::begin parameters\nfloat n 1 100 10\n::end parameters\n::begin shader\n\
        float zero_below(float x) { if (x < 0) return 0; return x; }\n\
        vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n\
        \x20   float a = max(0, dot(N, L));\n\
        \x20   float b = 2/(1 + a);\n\
        \x20   float c = 1;\n\
        \x20   float d = pow(a, 5) * clamp(b, 0, 1) + mix(1, 2, a);\n\
        \x20   return vec3(zero_below(a * b * c * d * n), 0, 1);\n\
        }\n::end shader\n";
    let m = ModelFile::parse(text, "conv.brdf").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.params.len(), 1);
}

/// A helper nothing calls is kept in the module (the generated `main`
/// calls nothing), and so is a parameter nothing reads.
#[test]
fn uncalled_functions_and_unread_parameters_are_kept() {
    let text = "analytic\n::begin parameters\nfloat unread 0 1 0.5\n::end parameters\n\
        ::begin shader\nfloat helper(float x) { return x; }\n\
        vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(1.0); }\n::end shader\n";
    let m = ModelFile::parse(text, "kept.brdf").unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = m
        .module
        .functions
        .iter()
        .filter_map(|(_, f)| f.name.as_deref())
        .collect();
    assert!(names.contains(&"helper"), "{names:?}");
    assert_eq!(m.slots.len(), 1);
}

/// The examples of docs/MODEL_FILES.md load, and its tables of codes and
/// limits are the library's.
#[test]
fn the_docs_examples_load_and_the_limits_are_the_documented_ones() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/MODEL_FILES.md"))
        .unwrap();
    let mut examples = 0;
    let mut rest = doc.as_str();
    while let Some(start) = rest.find("```text\n") {
        let body = &rest[start + 8..];
        let end = body.find("```").unwrap();
        let text = &body[..end];
        if text.starts_with("analytic\n") || text.starts_with("lightlab model\n") {
            ModelFile::parse(text, "example.brdf")
                .unwrap_or_else(|e| panic!("the example does not load:\n{e}\n{text}"));
            examples += 1;
        }
        rest = &body[end + 3..];
    }
    assert_eq!(examples, 2, "one example of each format");
    use lightlab::model_file::{
        MAX_ARRAY_COMPONENTS, MAX_BYTES, MAX_EXPRESSIONS, MAX_FUNCTIONS, MAX_PARAMS,
    };
    let rows = [
        format!("| file size | {} KiB |", MAX_BYTES / 1024),
        format!("| parameters | {MAX_PARAMS} |"),
        format!("| functions | {MAX_FUNCTIONS} |"),
        format!(
            "| expressions (naga's IR, all functions together) | {},{:03} |",
            MAX_EXPRESSIONS / 1000,
            MAX_EXPRESSIONS % 1000
        ),
        format!(
            "| one variable (an array's elements times their components) | {},{:03} numbers |",
            MAX_ARRAY_COMPONENTS / 1000,
            MAX_ARRAY_COMPONENTS % 1000
        ),
    ];
    for row in rows {
        assert!(doc.contains(&row), "docs/MODEL_FILES.md lacks `{row}`");
    }
    for code in lightlab::ErrorCode::ALL {
        let name = code.as_str();
        if name.starts_with("MODEL_") {
            assert!(
                doc.contains(&format!("| `{name}` |")),
                "{name} is not in the table"
            );
        }
    }
}

#[test]
fn a_model_file_can_be_shared_between_threads() {
    fn shared<T: Send + Sync>() {}
    shared::<ModelFile>();
    shared::<std::sync::Arc<ModelFile>>();
}

#[test]
fn the_source_map_counts_lines_and_characters() {
    use lightlab::model_file::{Position, SourceMap};
    let generated = "prelude\nab\n·cd\nepilogue\n";
    let map = SourceMap {
        start: 8,
        end: 8 + "ab\n·cd\n".len(),
        first_line: 10,
        begin_line: 9,
        end_line: 12,
    };
    let at = |o| map.position(generated, o);
    assert_eq!(
        at(8),
        Some(Position {
            line: 10,
            column: 1
        })
    );
    assert_eq!(
        at(9),
        Some(Position {
            line: 10,
            column: 2
        })
    );
    // '·' is two bytes, one character: `c` is column 2 of line 11.
    assert_eq!(
        at(11 + 2),
        Some(Position {
            line: 11,
            column: 2
        })
    );
    assert_eq!(at(3), None);
    // In the prelude: the `::begin shader` line; past the text: `::end shader`.
    let span = |a, b| naga::Span::new(a, b);
    assert_eq!(
        map.span_position(generated, span(2, 4)),
        Some(Position { line: 9, column: 1 })
    );
    assert_eq!(
        map.span_position(generated, span(22, 24)),
        Some(Position {
            line: 12,
            column: 1
        })
    );
}

/// Each type's values as declared: a lightlab colour's 0..255 channels
/// divided by 255, a `.brdf` colour's 0..1 kept, bools in both spellings,
/// comments after a line.
#[test]
fn each_parameter_type_reads_its_values() {
    let text = "lightlab model\n::begin model\nname T\n::end model\n::begin parameters\n\
        colour tint 255 51 0 \"the tint\"\n\
        int bands 2 16 3 \"bands\" // a comment\n\
        bool on false\n\
        float w -1 1 -0.5 # a comment\n\
        ::end parameters\n::begin shader\n\
        vec3 diffuse_term(Local x) { return material.tint * float(material.bands) * x.light; }\n\
        ::end shader\n";
    let m = ModelFile::parse(text, "t.model").unwrap_or_else(|e| panic!("{e}"));
    let values: Vec<(&str, ModelValue, &str)> = m
        .params
        .iter()
        .map(|p| (p.name.as_str(), p.default, p.doc.as_str()))
        .collect();
    assert_eq!(
        values,
        [
            ("tint", ModelValue::Colour([1.0, 0.2, 0.0]), "the tint"),
            ("bands", ModelValue::Int(3), "bands"),
            ("on", ModelValue::Bool(false), ""),
            ("w", ModelValue::Float(-0.5), ""),
        ]
    );
    assert_eq!((m.params[1].min, m.params[1].max), (2.0, 16.0));
    assert_eq!(m.params[3].rule(), "-1 ≤ w ≤ 1");
    assert_eq!(
        m.params[3].range_code(1.5),
        Some(lightlab::ErrorCode::CoefficientTooHigh)
    );
    assert_eq!(
        m.params[3].range_code(-2.0),
        Some(lightlab::ErrorCode::CoefficientTooLow)
    );
    assert_eq!(m.params[3].range_code(0.0), None);
    assert_eq!(m.param("bands").map(|p| p.line), Some(7));
    assert_eq!(m.param_names(), ["tint", "bands", "on", "w"]);
    let Entries::Terms {
        ambient,
        diffuse,
        specular,
    } = m.entries
    else {
        panic!("a terms model")
    };
    assert!(ambient.is_none() && diffuse.is_some() && specular.is_none());
    let brdf = "analytic\n::begin parameters\ncolor c 1 0.5 0.25\nbool b 0\n::end parameters\n\
        ::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return b ? c : L; }\n\
        ::end shader\n";
    let m = ModelFile::parse(brdf, "c.brdf").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.params[0].default, ModelValue::Colour([1.0, 0.5, 0.25]));
    assert_eq!(m.params[1].default, ModelValue::Bool(false));
}
