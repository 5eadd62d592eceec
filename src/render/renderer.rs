//! The frame pipeline: prepare → vertex → setup/clip → bin → scan convert →
//! shade, with every buffer kept between frames.

use glam::Vec3;
use rayon::prelude::*;

use super::camera::Camera;
use super::clip::ClipVertex;
use super::image::Image;
use super::prepare::{Geometry, GeometryKey, Lighting};
use super::raster::{draw_into_band, setup_triangle, RasterTriangle, NO_TRIANGLE};
use super::shade::{same_unit_normal, FlatShader, Fragment, GouraudShader, PhongShader};
use super::RenderOptions;
use crate::error::Result;
use crate::lanes::{Backend, InstructionSet, MAX_LANES};
use crate::lighting::{Model, PreparedLight, PreparedMaterial, TermConstants, Visit};
use crate::scene::{Scene, ShadingModel};

/// Image rows per band: the unit of parallel work in scan conversion.
const BAND_ROWS: u32 = 32;
/// Triangles per setup task.
const SETUP_CHUNK: usize = 2048;

/// Counts from the last frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FrameStats {
    /// Triangles in the scene (objects and room).
    pub triangles: usize,
    /// Triangles that reached scan conversion (after culling and clipping).
    pub drawn: usize,
}

/// A reusable renderer. Keeps its buffers and the scene's tessellation
/// between frames, so re-rendering after a material, light or model change
/// re-tessellates nothing and allocates nothing.
#[derive(Debug, Default)]
pub struct Renderer {
    key: Option<GeometryKey>,
    geometry: Geometry,
    lighting: Lighting,
    camera: Option<Camera>,
    clip: Vec<ClipVertex>,
    setup_chunks: Vec<Vec<RasterTriangle>>,
    raster: Vec<RasterTriangle>,
    bins: Vec<Vec<u32>>,
    ids: Vec<u32>,
    image: Image,
    band_stride: usize,
    gamma: bool,
    stats: FrameStats,
    isa: Option<InstructionSet>,
    view: super::channel::View,
}

impl Default for Image {
    fn default() -> Self {
        Image::new(0, 0)
    }
}

impl Renderer {
    /// A renderer with empty buffers.
    pub fn new() -> Self {
        Self::default()
    }

    /// Renders `scene` and returns the image (valid until the next call).
    pub fn render(&mut self, scene: &Scene, options: &RenderOptions) -> Result<&Image> {
        options.check()?;
        let (width, height) = (options.width, options.height);
        let lighting_model = options.lighting.unwrap_or(scene.lighting);
        let shading = options.shading.unwrap_or(scene.shading);
        // Prepare: tessellate only when the shapes or the room changed.
        if !self.key.as_ref().is_some_and(|k| k.matches(scene)) {
            self.geometry = Geometry::build(scene)?;
            self.key = Some(GeometryKey::of(scene));
        } else {
            // Same shapes: only the materials may have changed.
            self.geometry.update_materials(scene);
        }
        self.lighting
            .compute(&self.geometry, scene, lighting_model, shading, self.view);
        let camera = Camera::new(&scene.observer, width, height);
        self.camera = Some(camera);
        self.gamma = options.gamma;

        // Vertex stage: world → clip space.
        let (sx, sy) = (
            1.0 / (camera.tan_half_fov * camera.aspect),
            1.0 / camera.tan_half_fov,
        );
        self.clip.resize(
            self.geometry.positions.len(),
            ClipVertex {
                x: 0.0,
                y: 0.0,
                w: 0.0,
                bary: Vec3::ZERO,
            },
        );
        self.clip
            .par_iter_mut()
            .zip(self.geometry.positions.par_iter())
            .with_min_len(1024)
            .for_each(|(cv, &p)| {
                let c = camera.to_camera(p);
                *cv = ClipVertex {
                    x: c.x * sx,
                    y: c.y * sy,
                    w: c.z,
                    bary: Vec3::ZERO,
                };
            });

        // Setup: clip, cull, snap, precompute planes; in parallel chunks.
        let tris = &self.geometry.triangles;
        let chunks = tris.len().div_ceil(SETUP_CHUNK);
        if self.setup_chunks.len() < chunks {
            self.setup_chunks.resize_with(chunks, Vec::new);
        }
        let clip = &self.clip;
        self.setup_chunks[..chunks]
            .par_iter_mut()
            .enumerate()
            .for_each(|(c, out)| {
                out.clear();
                let start = c * SETUP_CHUNK;
                let end = (start + SETUP_CHUNK).min(tris.len());
                for (t, tri) in tris[start..end].iter().enumerate() {
                    let mut v = tri.v.map(|i| clip[i as usize]);
                    v[0].bary = Vec3::X;
                    v[1].bary = Vec3::Y;
                    v[2].bary = Vec3::Z;
                    setup_triangle(&v, (start + t) as u32, width, height, out);
                }
            });
        self.raster.clear();
        for out in &self.setup_chunks[..chunks] {
            self.raster.extend_from_slice(out);
        }
        // Binning by bands of rows.
        let bands = height.div_ceil(BAND_ROWS) as usize;
        if self.bins.len() < bands {
            self.bins.resize_with(bands, Vec::new);
        }
        for bin in &mut self.bins[..bands] {
            bin.clear();
        }
        for (i, rt) in self.raster.iter().enumerate() {
            for b in (rt.min_y / BAND_ROWS)..=(rt.max_y / BAND_ROWS) {
                self.bins[b as usize].push(i as u32);
            }
        }

        // Scan conversion and shading, one band per task. Ids per band; the
        // depth buffer is each worker thread's own band-sized scratch (it
        // stays in cache and never goes to memory), with MAX_LANES elements of
        // padding so the scan converter can always read a whole block.
        let band_px = (BAND_ROWS * width) as usize;
        let band_stride = band_px + MAX_LANES;
        self.ids.resize(bands * band_stride, NO_TRIANGLE);
        self.band_stride = band_stride;
        if self.image.width != width || self.image.height != height {
            self.image = Image::new(width, height);
        }
        let frame = Frame {
            raster: &self.raster,
            bins: &self.bins,
            geometry: &self.geometry,
            lighting: &self.lighting,
            gamma: self.gamma,
            width,
            isa: self.instruction_set(),
        };
        self.image
            .data
            .par_chunks_mut(band_px * 3)
            .zip(self.ids.par_chunks_mut(band_stride))
            .enumerate()
            .for_each(|(b, (rgb, ids))| {
                BAND_DEPTH.with(|depth| {
                    let mut depth = depth.borrow_mut();
                    let len = rgb.len() / 3 + MAX_LANES;
                    if depth.len() < len {
                        depth.resize(len, 0.0);
                    }
                    draw_band(&frame, b, rgb, &mut depth[..len], ids);
                });
            });
        self.stats = FrameStats {
            triangles: tris.len(),
            drawn: self.raster.len(),
        };
        Ok(&self.image)
    }

    /// The instruction set the scan converter and shaders run with: the
    /// widest the CPU has unless [`Renderer::set_instruction_set`] chose a
    /// narrower one.
    pub fn instruction_set(&self) -> InstructionSet {
        let best = InstructionSet::detect();
        self.isa.map_or(best, |i| i.min(best))
    }

    /// Draws with `isa`, or the widest the CPU has if that is narrower.
    /// Every instruction set gives the same pixels; this is for tests and
    /// benchmarks. Returns the instruction set that will be used.
    pub fn set_instruction_set(&mut self, isa: InstructionSet) -> InstructionSet {
        self.isa = Some(isa);
        self.instruction_set()
    }

    /// Draws only what `view` shows: one channel of the lighting model
    /// and/or one light's contribution (`docs/MODELS.md#channels`); the
    /// whole picture by default. Check the light's index against the scene
    /// with [`super::channel::View::check`].
    pub fn set_view(&mut self, view: super::channel::View) {
        self.view = view;
    }

    /// The last frame's image.
    pub fn image(&self) -> &Image {
        &self.image
    }

    /// The last frame's image, mutable (to take it out of the renderer).
    pub fn image_mut(&mut self) -> &mut Image {
        &mut self.image
    }

    /// The last frame's counts.
    pub fn stats(&self) -> FrameStats {
        self.stats
    }

    /// The prepared geometry of the last frame.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// The lighting of the last frame.
    pub fn lighting(&self) -> &Lighting {
        &self.lighting
    }

    /// The camera of the last frame.
    pub fn camera(&self) -> Option<&Camera> {
        self.camera.as_ref()
    }

    /// The fragment visible at pixel (x, y) in the last frame, or `None`
    /// where nothing was hit (or outside the image).
    pub fn fragment_at(&self, x: u32, y: u32) -> Option<Fragment> {
        if x >= self.image.width || y >= self.image.height {
            return None;
        }
        let (b, row) = (y / BAND_ROWS, y % BAND_ROWS);
        let i = b as usize * self.band_stride + (row * self.image.width + x) as usize;
        let id = self.ids[i];
        if id == NO_TRIANGLE {
            return None;
        }
        Some(fragment(
            &self.raster[id as usize],
            x as f32 + 0.5,
            y as f32 + 0.5,
            &self.geometry,
        ))
    }
}

#[inline]
fn fragment(rt: &RasterTriangle, x: f32, y: f32, g: &Geometry) -> Fragment {
    Fragment {
        triangle: g.triangles[rt.triangle as usize],
        triangle_index: rt.triangle,
        bary: rt.barycentrics(x, y),
    }
}

thread_local! {
    /// Each worker thread's depth buffer for the band it is drawing.
    static BAND_DEPTH: std::cell::RefCell<Vec<f32>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// What every band of a frame reads.
struct Frame<'a> {
    raster: &'a [RasterTriangle],
    bins: &'a [Vec<u32>],
    geometry: &'a Geometry,
    lighting: &'a Lighting,
    gamma: bool,
    width: u32,
    isa: InstructionSet,
}

/// Clears band `b` and draws every triangle binned to it with the frame's
/// shading model, on the lanes of the frame's [`InstructionSet`] (which the
/// CPU has: [`Renderer::instruction_set`] never exceeds what it detects).
fn draw_band(frame: &Frame<'_>, b: usize, rgb: &mut [u8], depth: &mut [f32], ids: &mut [u32]) {
    match frame.isa {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX-512 F/VL/BW/DQ and AVX2 (detected).
        InstructionSet::Avx512 => unsafe { draw_band_avx512(frame, b, rgb, depth, ids) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: the CPU has AVX2, BMI1/2 and LZCNT (detected).
        InstructionSet::Avx2 => unsafe { draw_band_avx2(frame, b, rgb, depth, ids) },
        _ => {
            draw_band_with::<crate::lanes::Native, crate::lanes::Native>(frame, b, rgb, depth, ids)
        }
    }
}

/// [`draw_band_with`] compiled for AVX2, on [`crate::lanes::Avx`] lanes.
///
/// # Safety
/// The CPU must have AVX2, BMI1, BMI2 and LZCNT.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,bmi1,bmi2,lzcnt")]
unsafe fn draw_band_avx2(
    frame: &Frame<'_>,
    b: usize,
    rgb: &mut [u8],
    depth: &mut [f32],
    ids: &mut [u32],
) {
    draw_band_with::<crate::lanes::Avx, crate::lanes::Avx>(frame, b, rgb, depth, ids);
}

/// [`draw_band_with`] on [`crate::lanes::Avx512`] lanes: the scan converter
/// on the same eight lanes as AVX2, compiled with AVX-512 encodings (mask
/// registers, broadcast memory operands, 32 registers), and gathered pixels
/// shaded sixteen at a time.
///
/// # Safety
/// The CPU must have AVX-512 F, VL, BW and DQ and everything
/// [`draw_band_avx2`] needs.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,avx512f,avx512vl,avx512bw,avx512dq")]
unsafe fn draw_band_avx512(
    frame: &Frame<'_>,
    b: usize,
    rgb: &mut [u8],
    depth: &mut [f32],
    ids: &mut [u32],
) {
    draw_band_with::<crate::lanes::Avx, crate::lanes::Avx512Wide>(frame, b, rgb, depth, ids);
}

/// The band loop on lanes of backend `B`, and of `P` for Phong shading.
#[inline(always)]
fn draw_band_with<B: Backend, P: Backend>(
    frame: &Frame<'_>,
    b: usize,
    rgb: &mut [u8],
    depth: &mut [f32],
    ids: &mut [u32],
) {
    let width = frame.width;
    let y0 = b as u32 * BAND_ROWS;
    let rows = (rgb.len() / (3 * width as usize)) as u32;
    depth.fill(0.0);
    ids.fill(NO_TRIANGLE);
    rgb.fill(0);
    let (g, l, gamma) = (frame.geometry, frame.lighting, frame.gamma);
    for &t in &frame.bins[b] {
        let rt = &frame.raster[t as usize];
        let tri = &g.triangles[rt.triangle as usize];
        let v = [tri.v[0] as usize, tri.v[1] as usize, tri.v[2] as usize];
        macro_rules! draw {
            ($shader:expr) => {
                draw_into_band::<B, _>(rt, t, &$shader, width, y0, rows, depth, ids, rgb, gamma)
            };
        }
        match l.shading {
            ShadingModel::Flat => draw!(FlatShader {
                colour: l.polygon_colours[tri.polygon as usize],
            }),
            ShadingModel::Gouraud => draw!(GouraudShader {
                colours: [
                    l.vertex_colours[v[0]],
                    l.vertex_colours[v[1]],
                    l.vertex_colours[v[2]],
                ],
            }),
            ShadingModel::Phong => {
                let normals = [g.normals[v[0]], g.normals[v[1]], g.normals[v[2]]];
                l.model.visit(PhongDraw::<P> {
                    rt,
                    t,
                    band: BandOut {
                        width,
                        y0,
                        rows,
                        gamma,
                    },
                    flat: same_unit_normal(&normals),
                    positions: [g.positions[v[0]], g.positions[v[1]], g.positions[v[2]]],
                    normals,
                    material: &l.materials[tri.surface as usize],
                    lights: &l.lights,
                    constants: l.constants_of(tri.surface),
                    eye: l.eye,
                    buffers: (&mut *depth, &mut *ids, &mut *rgb),
                    lanes: std::marker::PhantomData,
                });
            }
        }
    }
}

/// Where a band's pixels go.
#[derive(Debug, Clone, Copy)]
struct BandOut {
    width: u32,
    y0: u32,
    rows: u32,
    gamma: bool,
}

/// One triangle of a band under Phong shading, drawn with the lighting
/// model's own lane shader ([`LightingModel::visit`](crate::lighting::LightingModel::visit)).
struct PhongDraw<'a, P: Backend> {
    rt: &'a RasterTriangle,
    t: u32,
    band: BandOut,
    flat: bool,
    positions: [Vec3; 3],
    normals: [Vec3; 3],
    material: &'a PreparedMaterial,
    lights: &'a [PreparedLight],
    constants: &'a [TermConstants],
    eye: Vec3,
    buffers: (&'a mut [f32], &'a mut [u32], &'a mut [u8]),
    lanes: std::marker::PhantomData<P>,
}

impl<P: Backend> Visit for PhongDraw<'_, P> {
    type Output = ();
    #[inline(always)]
    fn visit<M: Model>(self) {
        let BandOut {
            width,
            y0,
            rows,
            gamma,
        } = self.band;
        let (depth, ids, rgb) = self.buffers;
        macro_rules! draw {
            ($flat:literal) => {
                draw_into_band::<P, _>(
                    self.rt,
                    self.t,
                    &PhongShader::<M, $flat> {
                        positions: self.positions,
                        normals: self.normals,
                        material: self.material,
                        lights: self.lights,
                        constants: self.constants,
                        eye: self.eye,
                        model: std::marker::PhantomData,
                    },
                    width,
                    y0,
                    rows,
                    depth,
                    ids,
                    rgb,
                    gamma,
                )
            };
        }
        if self.flat {
            draw!(true)
        } else {
            draw!(false)
        }
    }
}
