//! The benchmark cases of `lightlab bench` and `cargo bench`: the scenes,
//! sizes and models the speed targets are stated for.

use std::time::Instant;

use serde::Serialize;

use crate::error::Result;
use crate::geometry::Shape;
use crate::render::{InstructionSet, RenderOptions, Renderer};
use crate::scene::{LightingModel, Scene, ShadingModel};

/// One benchmark case: a named scene rendered at a size with given models.
#[derive(Debug, Clone)]
pub struct Case {
    /// The scene's name (`default`, `teapot`, `sphere-262k`, …).
    pub name: String,
    /// The scene.
    pub scene: Scene,
    /// Size and models.
    pub options: RenderOptions,
}

impl Case {
    /// `"scene shading lighting WIDTHxHEIGHT"`, e.g.
    /// `"default phong blinn-phong 1280x720"`.
    pub fn label(&self) -> String {
        format!(
            "{} {} {} {}x{}",
            self.name,
            self.shading().name(),
            self.lighting().name(),
            self.options.width,
            self.options.height
        )
    }

    /// The shading model rendered: the options', else the scene's.
    pub fn shading(&self) -> ShadingModel {
        self.options.shading.unwrap_or(self.scene.shading)
    }

    /// The lighting model rendered: the options', else the scene's.
    pub fn lighting(&self) -> LightingModel {
        self.options.lighting.unwrap_or(self.scene.lighting)
    }
}

/// The measured figures of one case.
#[derive(Debug, Clone, Serialize)]
pub struct Measurement {
    /// The scene's name.
    pub scene: String,
    /// Shading model, lower case.
    pub shading: String,
    /// Lighting model, lower case and hyphenated.
    pub lighting: String,
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Triangles in the scene.
    pub triangles: usize,
    /// Triangles that reached scan conversion.
    pub drawn: usize,
    /// Median milliseconds per frame.
    pub median_ms: f64,
    /// 95th-percentile milliseconds per frame.
    pub p95_ms: f64,
    /// Megapixels per second at the median.
    pub mpixel_per_s: f64,
    /// Million scene triangles per second at the median.
    pub mtriangles_per_s: f64,
    /// Worker threads used.
    pub threads: usize,
    /// The lanes' instruction set (`baseline`, `avx2` or `avx512`).
    pub instruction_set: String,
    /// Frames measured.
    pub frames: usize,
}

/// The default scene with a sphere of the given `detail` (64 by default).
pub fn default_with_detail(detail: u32) -> Scene {
    let mut s = Scene::default();
    s.objects[0].detail = Some(detail);
    s
}

/// The default scene with the sphere replaced by the teapot.
pub fn teapot_scene() -> Scene {
    let mut s = Scene::default();
    s.objects[0].shape = Shape::Teapot;
    s
}

fn case(
    name: &str,
    scene: Scene,
    w: u32,
    h: u32,
    shading: ShadingModel,
    lighting: LightingModel,
) -> Case {
    Case {
        name: name.to_string(),
        scene,
        options: RenderOptions {
            width: w,
            height: h,
            lighting: Some(lighting),
            shading: Some(shading),
            gamma: false,
        },
    }
}

/// The cases of the speed targets: default scene (Phong shading, Blinn-Phong
/// lighting) at 1280×720 and 640×480, Gouraud and Flat at 1280×720, the
/// 262,144-triangle sphere and the teapot at 1280×720, then the default
/// scene at 1280×720 with Phong shading under every other lighting model
/// ([`model_cases`]).
pub fn target_cases() -> Vec<Case> {
    let mut cases = classic_cases();
    cases.extend(
        model_cases()
            .into_iter()
            .filter(|c| c.options.lighting != Some(LightingModel::BlinnPhong)),
    );
    cases
}

/// The default scene at 1280×720 with Phong shading, one case per lighting
/// model.
pub fn model_cases() -> Vec<Case> {
    LightingModel::ALL
        .iter()
        .map(|&m| {
            case(
                "default",
                Scene::default(),
                1280,
                720,
                ShadingModel::Phong,
                m,
            )
        })
        .collect()
}

/// The speed targets' own cases (the first rows of [`target_cases`]).
pub fn classic_cases() -> Vec<Case> {
    use LightingModel::BlinnPhong as B;
    use ShadingModel::*;
    vec![
        case("default", Scene::default(), 1280, 720, Phong, B),
        case("default", Scene::default(), 640, 480, Phong, B),
        case("default", Scene::default(), 1280, 720, Gouraud, B),
        case("default", Scene::default(), 1280, 720, Flat, B),
        case("sphere-262k", default_with_detail(512), 1280, 720, Phong, B),
        case("teapot", teapot_scene(), 1280, 720, Phong, B),
        // The default scene with its own models (Lambert, Gouraud).
        case(
            "default-own",
            Scene::default(),
            1280,
            720,
            Gouraud,
            LightingModel::Lambert,
        ),
    ]
}

/// The scaling grid: 4 image sizes × 3 sphere tessellations (Phong, Blinn-Phong).
pub fn scaling_cases() -> Vec<Case> {
    let mut out = Vec::new();
    for (detail, name) in [(64, "sphere-4k"), (181, "sphere-32k"), (512, "sphere-262k")] {
        for (w, h) in [(320, 240), (640, 480), (1280, 720), (2560, 1440)] {
            out.push(case(
                name,
                default_with_detail(detail),
                w,
                h,
                ShadingModel::Phong,
                LightingModel::BlinnPhong,
            ));
        }
    }
    out
}

/// Renders `case` `frames` times after `warmup` frames and measures each,
/// with the widest instruction set the CPU has.
pub fn measure(case: &Case, warmup: usize, frames: usize) -> Result<Measurement> {
    measure_with(case, warmup, frames, crate::render::Cpu::detect().isa())
}

/// [`measure`] with the lanes compiled for `isa` (or the widest the CPU has,
/// if that is narrower).
pub fn measure_with(
    case: &Case,
    warmup: usize,
    frames: usize,
    isa: InstructionSet,
) -> Result<Measurement> {
    let mut r = Renderer::new();
    let isa = r.set_instruction_set(isa);
    for _ in 0..warmup {
        r.render(&case.scene, &case.options)?;
    }
    let mut times = Vec::with_capacity(frames);
    for _ in 0..frames.max(1) {
        let t = Instant::now();
        r.render(&case.scene, &case.options)?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let median = times[times.len() / 2];
    let p95 = times[((times.len() as f64 * 0.95).ceil() as usize).clamp(1, times.len()) - 1];
    let o = &case.options;
    let stats = r.stats();
    Ok(Measurement {
        scene: case.name.clone(),
        shading: case.shading().name().to_string(),
        lighting: case.lighting().name().to_string(),
        width: o.width,
        height: o.height,
        triangles: stats.triangles,
        drawn: stats.drawn,
        median_ms: median,
        p95_ms: p95,
        mpixel_per_s: (o.width as f64 * o.height as f64) / (median * 1e3),
        mtriangles_per_s: stats.triangles as f64 / (median * 1e3),
        threads: rayon::current_num_threads(),
        instruction_set: isa.name().to_string(),
        frames: times.len(),
    })
}
