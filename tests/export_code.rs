//! `lightlab export`'s code, checked by other tools: naga parses and
//! validates the GLSL and WGSL of every lighting × shading combination,
//! naga's WGSL layout of the uniform blocks is the one the page uploads,
//! and tobj reads the OBJ back with the scene's triangles.
//!
//! naga reads GLSL 440 and later only, in Vulkan's flavour. The exported
//! shaders are `#version 330 core`; for naga the test raises the version
//! and gives the uniform blocks and the varyings the bindings and
//! locations that GLSL 3.30 leaves to the program (the page binds the
//! blocks with `uniformBlockBinding`; varyings match by name).

mod common;

use lightlab::export::uniforms::{self, Field};
use lightlab::export::{Export, GlslVersion};
use lightlab::render::Renderer;
use lightlab::scene::{LightingModel, ShadingModel};
use lightlab::{RenderOptions, Scene};

use common::{data_scene, run, Scratch};

fn trio() -> Scene {
    data_scene("export-trio.json")
}

fn export(scene: &Scene, lighting: LightingModel, shading: ShadingModel) -> Export {
    let opts = RenderOptions {
        lighting: Some(lighting),
        shading: Some(shading),
        ..RenderOptions::sized(320, 240)
    };
    Export::new(scene, &opts, "test scene").expect("exports")
}

/// The GLSL 3.30 `source` as naga reads it (see the module's note).
fn for_naga(source: &str) -> String {
    let mut out = String::new();
    let (mut ins, mut outs) = (0, 0);
    for line in source.lines() {
        let l = if line == "#version 330 core" {
            "#version 450 core".to_string()
        } else if line.starts_with("layout(std140) uniform Frame") {
            line.replace("layout(std140)", "layout(std140, binding = 0)")
        } else if line.starts_with("layout(std140) uniform Material") {
            line.replace("layout(std140)", "layout(std140, binding = 1)")
        } else if let Some(rest) = line.strip_prefix("out ").or(line.strip_prefix("flat out ")) {
            outs += 1;
            let flat = if line.starts_with("flat") {
                "flat "
            } else {
                ""
            };
            format!("layout(location = {}) {flat}out {rest}", outs - 1)
        } else if let Some(rest) = line.strip_prefix("in ").or(line.strip_prefix("flat in ")) {
            ins += 1;
            let flat = if line.starts_with("flat") {
                "flat "
            } else {
                ""
            };
            format!("layout(location = {}) {flat}in {rest}", ins - 1)
        } else {
            line.to_string()
        };
        out.push_str(&l);
        out.push('\n');
    }
    out
}

fn validate(module: &naga::Module, source: &str, what: &str) -> naga::valid::ModuleInfo {
    let mut v = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    );
    v.validate(module)
        .unwrap_or_else(|e| panic!("{what} is not valid:\n{}", e.emit_to_string(source)))
}

fn glsl_module(source: &str, stage: naga::ShaderStage, what: &str) -> naga::Module {
    let source = for_naga(source);
    let mut frontend = naga::front::glsl::Frontend::default();
    let module = frontend
        .parse(&naga::front::glsl::Options::from(stage), &source)
        .unwrap_or_else(|e| panic!("{what} does not parse:\n{}", e.emit_to_string(&source)));
    validate(&module, &source, what);
    module
}

fn wgsl_module(source: &str, what: &str) -> naga::Module {
    let module = naga::front::wgsl::parse_str(source)
        .unwrap_or_else(|e| panic!("{what} does not parse:\n{}", e.emit_to_string(source)));
    validate(&module, source, what);
    module
}

#[test]
fn every_combination_is_valid_glsl_and_wgsl() {
    let scenes = [
        ("the default scene", Scene::default()),
        ("the trio", trio()),
    ];
    for (name, scene) in &scenes {
        for lighting in LightingModel::ALL {
            for shading in ShadingModel::ALL {
                let e = export(scene, lighting, shading);
                let what = format!(
                    "{name}, {} lighting, {} shading",
                    lighting.title(),
                    shading.title()
                );
                let (vert, frag) = e.glsl();
                assert!(
                    vert.starts_with("#version 330 core\n")
                        && frag.starts_with("#version 330 core\n")
                );
                glsl_module(
                    &vert,
                    naga::ShaderStage::Vertex,
                    &format!("{what}: vertex shader"),
                );
                glsl_module(
                    &frag,
                    naga::ShaderStage::Fragment,
                    &format!("{what}: fragment shader"),
                );
                let wgsl = e.wgsl();
                let module = wgsl_module(&wgsl, &format!("{what}: WGSL"));
                let entries: Vec<&str> = module
                    .entry_points
                    .iter()
                    .map(|p| p.name.as_str())
                    .collect();
                assert_eq!(entries, ["vertex_main", "fragment_main"], "{what}");
                // The WebGL page's version differs only in its first lines.
                let (es_vert, _) = e.glsl_version(GlslVersion::Es300);
                assert!(es_vert.starts_with("#version 300 es\nprecision highp float;"));
                assert_eq!(
                    es_vert.lines().skip(3).collect::<Vec<_>>(),
                    vert.lines().skip(1).collect::<Vec<_>>()
                );
            }
        }
    }
}

#[test]
fn each_term_function_is_named_and_cites_the_models_section() {
    for lighting in LightingModel::ALL {
        let e = export(&Scene::default(), lighting, ShadingModel::Phong);
        let (_, frag) = e.glsl();
        let d = lighting.descriptor();
        assert!(
            frag.contains(&format!("docs/MODELS.md#{}", d.name)),
            "{}",
            d.title
        );
        for (term, formula) in [
            ("ambient", d.formulas.ambient),
            ("diffuse", d.formulas.diffuse),
            ("specular", d.formulas.specular),
        ] {
            assert!(
                frag.contains(&format!("vec3 {term}_term(Local x)")),
                "{} {term}",
                d.title
            );
            // The formula in the comment is the descriptor's.
            match formula {
                Some(f) => assert!(
                    frag.contains(&format!("// The {term} term: {f}.")),
                    "{} {term}",
                    d.title
                ),
                None => assert!(frag.contains(&format!("// {} has no {term} term.", d.title))),
            }
            // A model's code has a body exactly where it has a formula.
            let code = lighting.shader();
            let body = match term {
                "ambient" => code.ambient,
                "diffuse" => code.diffuse,
                _ => code.specular,
            };
            assert_eq!(body.is_some(), formula.is_some(), "{} {term}", d.title);
        }
    }
}

/// The byte offsets naga gives a WGSL struct's members.
fn member_offsets(module: &naga::Module, name: &str) -> (Vec<(String, u32)>, u32) {
    let ty = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no struct {name}"))
        .1;
    match &ty.inner {
        naga::TypeInner::Struct { members, span } => (
            members
                .iter()
                .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                .collect(),
            *span,
        ),
        other => panic!("{name} is {other:?}"),
    }
}

fn table_offsets(fields: &[Field]) -> Vec<(String, u32)> {
    let (offs, _) = uniforms::offsets(fields);
    fields
        .iter()
        .zip(offs)
        .map(|(f, o)| (f.name.to_string(), o as u32))
        .collect()
}

#[test]
fn wgsl_layout_is_the_packed_layout() {
    let scene = trio();
    let e = export(&scene, LightingModel::Ggx, ShadingModel::Phong);
    let module = wgsl_module(&e.wgsl(), "GGX");
    let (light, light_span) = member_offsets(&module, "Light");
    assert_eq!(light, table_offsets(uniforms::LIGHT));
    assert_eq!(light_span as usize, uniforms::LIGHT_STRIDE);
    let (material, material_span) = member_offsets(&module, "Material");
    assert_eq!(material, table_offsets(uniforms::MATERIAL));
    assert_eq!(
        material_span as usize,
        uniforms::material_bytes(&e.materials[0]).len()
    );
    let (frame, frame_span) = member_offsets(&module, "Frame");
    let mut want = table_offsets(uniforms::FRAME);
    want.push(("lights".into(), uniforms::lights_offset() as u32));
    assert_eq!(frame, want);
    let bytes = uniforms::frame_bytes(&e.camera, uniforms::DepthRange::ZeroToOne, false, &e.lights);
    assert_eq!(frame_span as usize, bytes.len());
    assert_eq!(bytes.len(), 80 + 64 * scene.lights.len());
}

#[test]
fn the_obj_holds_the_scenes_triangles() {
    let dir = Scratch::new("obj");
    for (name, scene) in [("default", Scene::default()), ("trio", trio())] {
        let e = export(&scene, scene.lighting, scene.shading);
        let (obj, mtl) = e.obj(&format!("{name}.mtl"));
        let obj_path = dir.join(format!("{name}.obj"));
        std::fs::write(&obj_path, obj).unwrap();
        std::fs::write(dir.join(format!("{name}.mtl")), mtl).unwrap();
        let (models, materials) =
            tobj::load_obj(&obj_path, &tobj::GPU_LOAD_OPTIONS).expect("tobj reads it");
        let materials = materials.expect("tobj reads the .mtl");
        let triangles: usize = models.iter().map(|m| m.mesh.indices.len() / 3).sum();
        // The renderer's count of the same scene, counted independently.
        let mut r = Renderer::new();
        r.render(&scene, &RenderOptions::sized(64, 48)).unwrap();
        assert_eq!(triangles, r.stats().triangles, "{name}");
        assert_eq!(triangles, e.triangles());
        // One model per object and per wall; a material for each.
        let walls = if scene.room { 6 } else { 0 };
        assert_eq!(models.len(), scene.objects.len() + walls, "{name}");
        assert_eq!(materials.len(), models.len());
        assert!(models[0].name.starts_with("object-0-"));
        // Normals are unit and as many as the positions.
        for m in &models {
            assert_eq!(m.mesh.normals.len(), m.mesh.positions.len());
            for n in m.mesh.normals.chunks(3) {
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                assert!((len - 1.0).abs() < 1e-4, "{name}: |n| = {len}");
            }
        }
        // Kd is the base colour of object 0.
        let kd = materials[0].diffuse.expect("Kd");
        let want = scene.objects[0].material.base_colour.to_unit();
        for c in 0..3 {
            assert!((kd[c] - want[c]).abs() < 1e-6);
        }
    }
}

#[test]
fn the_command_writes_each_format_and_refuses_what_it_cannot_honour() {
    let dir = Scratch::new("cli");
    let ok = |args: &[&str], files: &[&str]| {
        let out = run(&dir, args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        for f in files {
            let text =
                std::fs::read_to_string(dir.join(f)).unwrap_or_else(|_| panic!("{f} written"));
            assert!(!text.is_empty());
        }
    };
    ok(&["export", "-o", "a.glsl"], &["a.vert", "a.frag"]);
    ok(
        &["export", "-o", "b", "--format", "glsl"],
        &["b.vert", "b.frag"],
    );
    ok(
        &["export", "-o", "c.wgsl", "--lighting", "ggx"],
        &["c.wgsl"],
    );
    ok(&["export", "-o", "d.html", "--size", "64x48"], &["d.html"]);
    ok(&["export", "-o", "e.obj"], &["e.obj", "e.mtl"]);
    let page = std::fs::read_to_string(dir.join("d.html")).unwrap();
    assert!(page.contains(
        r#"<canvas id="picture" width="64" height="48" style="width: 64px; height: 48px">"#
    ));
    assert!(
        !page.contains("http://") && !page.contains("https://"),
        "nothing fetched"
    );
    assert!(std::fs::read_to_string(dir.join("e.obj"))
        .unwrap()
        .contains("mtllib e.mtl"));

    let refused = |args: &[&str], code: i32, says: &[&str]| {
        let out = run(&dir, args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(code), "{args:?}: {err}");
        for s in says {
            assert!(err.contains(s), "{args:?} should say {s}: {err}");
        }
    };
    // Never overwrite: the existing file is named, nothing is written.
    refused(
        &["export", "-o", "a.glsl"],
        1,
        &["INVALID_FILE_NAME", "a.vert", "--force"],
    );
    ok(&["export", "-o", "a.glsl", "--force"], &["a.vert"]);
    refused(
        &["export", "-o", "x.txt"],
        2,
        &["INVALID_FILE_TYPE", "--format"],
    );
    refused(&["export", "-o", "x"], 2, &["INVALID_FILE_TYPE"]);
    refused(
        &["export", "-o", "x.obj", "--format", "wgsl"],
        2,
        &["INVALID_FILE_TYPE", ".wgsl"],
    );
    refused(
        &["export", "-o", "x", "--format", "png"],
        2,
        &["INVALID_OPTION", "--format", "html, glsl, wgsl, obj"],
    );
    refused(
        &["export", "-o", "x.obj", "--gamma", "--lighting", "ggx"],
        2,
        &["INVALID_OPTION", "--gamma", "--lighting"],
    );
    refused(
        &["export", "-o", "x.wgsl", "--lighting", "phongg"],
        2,
        &["INVALID_LIGHTING_MODEL", "Phong"],
    );
    refused(
        &["export", "-o", "x.html", "--size", "9000x10"],
        2,
        &["IMAGE_TOO_LARGE"],
    );
    assert!(
        !dir.join("x.wgsl").exists() && !dir.join("x.html").exists() && !dir.join("x.obj").exists()
    );
}
