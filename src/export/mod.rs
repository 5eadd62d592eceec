//! `lightlab export`: a scene as code (`docs/EXPORT.md`): GLSL and WGSL
//! shaders for its lighting and shading models and all its lights, a
//! standalone WebGL2 page that draws it as `lightlab render` does, and its
//! meshes as OBJ.
//!
//! Every lighting model's shader code lives with its definition
//! ([`crate::lighting::LightingModel::shader`]); this module wraps it in
//! each language's declarations and entry points.

pub mod dialect;
mod header;
mod html;
pub mod mesh;
mod obj;
pub mod shader;
pub mod uniforms;

use crate::error::Result;
use crate::lighting::{PreparedLight, PreparedMaterial};
use crate::render::camera::Camera;
use crate::render::prepare::Geometry;
use crate::render::RenderOptions;
use crate::scene::Scene;

pub use dialect::Language;
pub use shader::{GlslVersion, ShaderSpec};

/// What `lightlab export` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// One self-contained HTML page drawing the scene with WebGL2.
    Html,
    /// A `#version 330 core` vertex and fragment shader (`.vert`, `.frag`).
    Glsl,
    /// One WGSL module.
    Wgsl,
    /// The meshes as Wavefront OBJ, with a `.mtl` of the base colours.
    Obj,
}

impl Format {
    /// Every format, in the order the help lists them.
    pub const ALL: [Format; 4] = [Format::Html, Format::Glsl, Format::Wgsl, Format::Obj];

    /// Its name, as `--format` takes it.
    pub fn name(self) -> &'static str {
        match self {
            Format::Html => "html",
            Format::Glsl => "glsl",
            Format::Wgsl => "wgsl",
            Format::Obj => "obj",
        }
    }

    /// The format named `name` (any case).
    pub fn from_name(name: &str) -> Option<Format> {
        Format::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(name.trim()))
    }

    /// The file extensions that ask for it.
    pub fn extensions(self) -> &'static [&'static str] {
        match self {
            Format::Html => &["html", "htm"],
            Format::Glsl => &["glsl", "vert", "frag"],
            Format::Wgsl => &["wgsl"],
            Format::Obj => &["obj"],
        }
    }

    /// The extensions of the files it writes next to each other.
    pub fn outputs(self) -> &'static [&'static str] {
        match self {
            Format::Html => &["html"],
            Format::Glsl => &["vert", "frag"],
            Format::Wgsl => &["wgsl"],
            Format::Obj => &["obj", "mtl"],
        }
    }

    /// Whether what it writes depends on the lighting and shading models,
    /// the size and the output encoding (the OBJ holds only the meshes).
    pub fn is_shaded(self) -> bool {
        match self {
            Format::Html | Format::Glsl | Format::Wgsl => true,
            Format::Obj => false,
        }
    }
}

/// A scene made ready for export: its models, camera, lights, meshes and
/// materials, as the renderer prepares them.
#[derive(Debug, Clone)]
pub struct Export {
    /// The models and the number of lights.
    pub spec: ShaderSpec,
    /// The camera at the export's size.
    pub camera: Camera,
    /// Encode the output with the sRGB curve.
    pub gamma: bool,
    /// The lights.
    pub lights: Vec<PreparedLight>,
    /// The tessellated scene.
    pub geometry: Geometry,
    /// Each surface's material, prepared for the lighting model.
    pub materials: Vec<PreparedMaterial>,
    /// Where the scene came from, for the header (a file name, or `the
    /// default scene`).
    pub source: String,
    scene: Scene,
}

impl Export {
    /// Prepares `scene` under `options` (size, model overrides, gamma);
    /// `source` names it in the files' headers.
    pub fn new(scene: &Scene, options: &RenderOptions, source: &str) -> Result<Export> {
        options.check()?;
        let lighting = options.lighting.unwrap_or(scene.lighting);
        let shading = options.shading.unwrap_or(scene.shading);
        let geometry = Geometry::build(scene)?;
        let lights: Vec<PreparedLight> = scene.lights.iter().map(PreparedLight::new).collect();
        let materials = geometry
            .surfaces
            .iter()
            .map(|s| PreparedMaterial::new(&s.material, lighting))
            .collect();
        Ok(Export {
            spec: ShaderSpec {
                lighting,
                shading,
                lights: lights.len(),
            },
            camera: Camera::new(&scene.observer, options.width, options.height),
            gamma: options.gamma,
            lights,
            geometry,
            materials,
            source: source.to_string(),
            scene: scene.clone(),
        })
    }

    /// The `#version 330 core` vertex and fragment shaders.
    pub fn glsl(&self) -> (String, String) {
        self.glsl_version(GlslVersion::Core330)
    }

    /// The vertex and fragment shaders in `version`.
    pub fn glsl_version(&self, version: GlslVersion) -> (String, String) {
        let header = header::header(self, Language::Glsl);
        shader::glsl(&self.spec, version, &header)
    }

    /// The WGSL module.
    pub fn wgsl(&self) -> String {
        let header = header::header(self, Language::Wgsl);
        shader::wgsl(&self.spec, &header)
    }

    /// The standalone WebGL2 page.
    pub fn html(&self) -> String {
        html::page(self)
    }

    /// The OBJ file (naming `mtl_file` as its material library) and the
    /// MTL file.
    pub fn obj(&self, mtl_file: &str) -> (String, String) {
        obj::files(self, mtl_file)
    }

    /// The triangles drawn (objects and room).
    pub fn triangles(&self) -> usize {
        self.geometry.triangles.len()
    }

    /// The scene exported.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }
}
