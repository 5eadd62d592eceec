//! The frame pipeline: prepare → vertex → setup/clip → bin → scan convert →
//! shade, with every buffer kept between frames.

use glam::Vec3;
use rayon::prelude::*;

use super::camera::Camera;
use super::clip::{ClipVertex, MAX_CLIPPED};
use super::encode::{assemble, Encoder, Segment};
use super::image::Image;
use super::prepare::{Geometry, GeometryKey, Lighting, Triangle};
use super::raster::draw_into_band;
use super::schedule::{BandPlan, Claims};
use super::setup::{setup_triangle, vertices_of, RasterTriangle};
use super::shade::{
    same_unit_normal, FlatShader, Fragment, GouraudShader, PhongShader, QuantityShader,
};
use super::RenderOptions;
use crate::error::{Error, ErrorCode, Result};
use crate::lanes::{Backend, Cpu, InstructionSet, OnLanes, MAX_LANES};
use crate::lighting::{with_model, Model, PreparedLight, PreparedMaterial, TermConstants};
use crate::scene::{Scene, ShadingModel};

/// Image rows per band: the unit of parallel work in scan conversion.
const BAND_ROWS: u32 = 32;
/// Triangles per setup task.
const SETUP_CHUNK: usize = 512;
/// Low bits of a drawn triangle's id that are its index in its setup
/// chunk ([`drawn`]); the chunk's index is in the bits above, so a frame
/// has at most 2^(32 − PIECE_BITS) chunks of [`SETUP_CHUNK`] triangles.
const PIECE_BITS: u32 = 16;
// A clipped triangle is set up as up to MAX_CLIPPED − 2 pieces: a chunk's
// pieces fit in the low bits.
const _: () = assert!(SETUP_CHUNK * (MAX_CLIPPED - 2) < 1 << PIECE_BITS);

/// Counts and times from the last frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FrameStats {
    /// Triangles in the scene (objects and room).
    pub triangles: usize,
    /// Triangles that reached scan conversion (after culling and clipping).
    pub drawn: usize,
    /// Time spent tessellating the scene in this frame (zero when the
    /// previous frame's tessellation was kept).
    pub tessellation: std::time::Duration,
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
    /// The drawn (set-up) triangles, in drawing order, as each setup task
    /// left them, each with its own bins; the first `chunks` are this
    /// frame's.
    setup_chunks: Vec<SetupChunk>,
    chunks: usize,
    /// The bands' estimated costs and drawing order.
    plan: BandPlan,
    image: Image,
    gamma: bool,
    stats: FrameStats,
    isa: Option<InstructionSet>,
    segments: Vec<Segment>,
    view: super::channel::View,
    /// Whether this frame's geometry was given ([`Renderer::render_meshes`]).
    given: bool,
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
        self.frame(scene, options, Target::Picture)?;
        Ok(&self.image)
    }

    /// Renders `meshes` (world space, each with its material and normal
    /// rule) in place of `scene`'s objects and room, lit by the scene's
    /// lights and seen by its observer, with the scene's models unless
    /// `options` overrides them. Surface i of [`Renderer::geometry`] is
    /// mesh i. (For pictures of things that are not scenes, such as a 3D
    /// lobe; `explain` explains scenes, not these.)
    pub fn render_meshes(
        &mut self,
        meshes: Vec<(
            crate::geometry::Mesh,
            crate::scene::Material,
            crate::geometry::NormalRule,
        )>,
        scene: &Scene,
        options: &RenderOptions,
    ) -> Result<&Image> {
        options.check()?;
        self.geometry = Geometry::from_meshes(meshes);
        // The next scene is tessellated afresh.
        self.key = None;
        self.given = true;
        let drawn = self.frame(scene, options, Target::Picture);
        self.given = false;
        drawn?;
        Ok(&self.image)
    }

    /// Renders `scene` as [`Renderer::render`] does (the same pixels) and
    /// returns the picture as the bytes of a PNG file, each band compressed
    /// by the thread that drew it as soon as it is drawn (see
    /// [`super::encode`]). The picture is not kept:
    /// afterwards [`Renderer::image`] is empty and [`Renderer::fragment_at`]
    /// finds nothing, until the next [`Renderer::render`].
    pub fn render_png(&mut self, scene: &Scene, options: &RenderOptions) -> Result<Vec<u8>> {
        self.frame(scene, options, Target::Png)?;
        let bands = options.height.div_ceil(BAND_ROWS) as usize;
        assemble(options.width, options.height, &self.segments[..bands])
    }

    /// One frame into `target`.
    fn frame(&mut self, scene: &Scene, options: &RenderOptions, target: Target) -> Result<()> {
        options.check()?;
        let (width, height) = (options.width, options.height);
        let lighting_model = options.lighting.unwrap_or(scene.lighting);
        let shading = options.shading.unwrap_or(scene.shading);
        // Prepare: tessellate only when the shapes or the room changed.
        let mut tessellation = std::time::Duration::ZERO;
        if self.given {
            // `render_meshes` set the geometry.
        } else if !self.key.as_ref().is_some_and(|k| k.matches(scene)) {
            let start = std::time::Instant::now();
            self.geometry = Geometry::build(scene)?;
            self.key = Some(GeometryKey::of(scene));
            tessellation = start.elapsed();
        } else {
            // Same shapes: only the materials may have changed.
            self.geometry.update_materials(scene);
        }
        let cpu = self.cpu();
        self.lighting.compute(
            &self.geometry,
            scene,
            lighting_model,
            shading,
            self.view,
            cpu,
        );
        let camera = Camera::new(&scene.observer, width, height);
        self.camera = Some(camera);
        self.gamma = options.gamma;

        // Vertex stage: world → clip space.
        let (sx, sy) = (
            1.0 / (camera.tan_half_fov * camera.aspect),
            1.0 / camera.tan_half_fov,
        );
        // Written once, in place, on every thread: a first frame's fresh
        // pages are touched by the thread that fills them, not cleared
        // first on one (and a kept vector's room is reused).
        self.geometry
            .positions
            .par_iter()
            .with_min_len(1024)
            .map(|&p| {
                let c = camera.to_camera(p);
                ClipVertex {
                    x: c.x * sx,
                    y: c.y * sy,
                    w: c.z,
                    bary: Vec3::ZERO,
                }
            })
            .collect_into_vec(&mut self.clip);

        // Setup: clip, cull, snap, precompute planes; in parallel chunks.
        let tris = &self.geometry.triangles;
        let chunks = tris.len().div_ceil(SETUP_CHUNK);
        if chunks > 1 << (32 - PIECE_BITS) {
            return Err(Error::new(
                ErrorCode::InvalidMesh,
                format!(
                    "{} triangles are too many to draw in one frame: at most {}",
                    tris.len(),
                    SETUP_CHUNK << (32 - PIECE_BITS)
                ),
            ));
        }
        if self.setup_chunks.len() < chunks {
            self.setup_chunks.resize_with(chunks, SetupChunk::default);
        }
        self.chunks = chunks;
        let bands = height.div_ceil(BAND_ROWS) as usize;
        let clip = &self.clip;
        self.setup_chunks[..chunks]
            .par_iter_mut()
            .enumerate()
            .for_each(|(c, chunk)| {
                let start = c * SETUP_CHUNK;
                let end = (start + SETUP_CHUNK).min(tris.len());
                chunk.set_up(cpu, &tris[start..end], start, clip, width, height);
                chunk.bin(bands);
            });
        let raster = &self.setup_chunks[..chunks];
        self.plan.clear(bands);
        for chunk in raster {
            self.plan.absorb(&chunk.plan);
        }

        // Scan conversion and shading, one band at a time on each thread,
        // the most expensive first (see [`super::schedule`]), into its
        // thread's band-sized buffers ([`BandScratch`]: they stay in cache),
        // then the band's pixels go to the image or to PNG rows.
        match target {
            Target::Picture => {
                if self.image.width != width || self.image.height != height {
                    self.image = Image::new(width, height);
                }
            }
            Target::Png => {
                // Nothing full-size: each band leaves only its compressed rows.
                self.image = Image::new(0, 0);
                if self.segments.len() < bands {
                    self.segments.resize_with(bands, Segment::default);
                }
            }
        }
        let frame = Frame {
            raster,
            geometry: &self.geometry,
            lighting: &self.lighting,
            gamma: self.gamma,
            width,
            cpu,
        };
        let band_bytes = 3 * (BAND_ROWS * width) as usize;
        let order = self.plan.order();
        let workers = rayon::current_num_threads().min(bands);
        let rows_of = |b: usize| BAND_ROWS.min(height - b as u32 * BAND_ROWS);
        match target {
            Target::Picture => {
                let claims = Claims::new(&mut self.image.data, band_bytes, order);
                for_each_band(&claims, workers, |b, rgb, scratch| {
                    let out = BandTarget::Picture(rgb);
                    draw_band(&frame, b, rows_of(b), out, scratch)
                })?
            }
            Target::Png => {
                let claims = Claims::new(&mut self.segments[..bands], 1, order);
                for_each_band(&claims, workers, |b, segment, scratch| {
                    let out = BandTarget::Png {
                        segment: &mut segment[0],
                        last: b + 1 == bands,
                    };
                    draw_band(&frame, b, rows_of(b), out, scratch)
                })?
            }
        }
        self.stats = FrameStats {
            triangles: tris.len(),
            drawn: raster.iter().map(|c| c.raster.len()).sum(),
            tessellation,
        };
        Ok(())
    }

    /// The instruction set the scan converter and shaders run with: the
    /// widest the CPU has unless [`Renderer::set_instruction_set`] chose a
    /// narrower one.
    pub fn instruction_set(&self) -> InstructionSet {
        self.cpu().isa()
    }

    /// The CPU's lanes the frame runs on: [`Renderer::instruction_set`].
    fn cpu(&self) -> Cpu {
        let best = Cpu::detect();
        self.isa.map_or(best, |i| best.narrowed(i))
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
        let id = self.visible_triangle(x, y)?;
        Some(fragment(
            drawn(&self.setup_chunks, id),
            x as f32 + 0.5,
            y as f32 + 0.5,
            &self.geometry,
        ))
    }

    /// The raster triangle the last frame drew at pixel (x, y): the scan
    /// converter's depth test replayed at that one pixel, over the band's
    /// triangles in drawing order, with the same coverage and depth bits
    /// (the frame keeps no id per pixel).
    fn visible_triangle(&self, x: u32, y: u32) -> Option<u32> {
        let b = (y / BAND_ROWS) as usize;
        let mut nearest = (0.0f32, None);
        for (c, chunk) in self.setup_chunks[..self.chunks].iter().enumerate() {
            for &i in chunk.band(b)? {
                let rt = &chunk.raster[i as usize];
                if rt.covers(x, y) {
                    let z = rt.pixel_depth(x, y);
                    if z > nearest.0 {
                        nearest = (z, Some((c as u32) << PIECE_BITS | i));
                    }
                }
            }
        }
        nearest.1
    }
}

/// The drawn triangle with id `id`: in setup chunk `id >> PIECE_BITS`, at
/// the index in `id`'s low [`PIECE_BITS`] bits. (The chunks are not joined
/// into one list: that would copy them all, and in a fresh process touch
/// as much memory again.)
#[inline(always)]
fn drawn(chunks: &[SetupChunk], id: u32) -> &RasterTriangle {
    &chunks[(id >> PIECE_BITS) as usize].raster[(id & ((1 << PIECE_BITS) - 1)) as usize]
}

/// What one setup task leaves: its drawn triangles, in drawing order, and
/// for each band the indices of those whose bounding box reaches it, with
/// the band's cost estimate (binned by the same task, while the triangles
/// are in its cache).
#[derive(Debug, Default)]
struct SetupChunk {
    raster: Vec<RasterTriangle>,
    /// The drawn triangles' indices, band after band, each band's in
    /// drawing order: band b's are `binned[bin_starts[b]..bin_starts[b + 1]]`.
    /// (One list, not one per band: a first frame makes one allocation
    /// here, not one growing list for each band.)
    binned: Vec<u32>,
    bin_starts: Vec<u32>,
    /// Where [`SetupChunk::bin`] writes each band's next index.
    bin_ends: Vec<u32>,
    plan: BandPlan,
}

impl SetupChunk {
    /// Sets up `tris`, triangles `first..` of the frame whose clip-space
    /// vertices are `clip`, as the chunk's drawn triangles, on `cpu`'s
    /// encodings: the same operations in the same order on each (no fused
    /// multiply-adds), so the same bits.
    fn set_up(
        &mut self,
        cpu: Cpu,
        tris: &[Triangle],
        first: usize,
        clip: &[ClipVertex],
        width: u32,
        height: u32,
    ) {
        let out = &mut self.raster;
        out.clear();
        // Room for every triangle (clipping rarely adds pieces), reserved
        // once: no growing copies, and only what is written is touched.
        out.reserve(tris.len());
        match cpu.isa() {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `cpu` proves the CPU has AVX2, BMI1/2, LZCNT and POPCNT
            // (AVX-512 CPUs have them too); only detection makes a Cpu.
            InstructionSet::Avx2 | InstructionSet::Avx512 => unsafe {
                set_up_avx2(tris, first, clip, width, height, out)
            },
            #[cfg(not(target_arch = "x86_64"))]
            InstructionSet::Avx2 | InstructionSet::Avx512 => {
                set_up_with(tris, first, clip, width, height, out)
            }
            InstructionSet::Baseline => set_up_with(tris, first, clip, width, height, out),
        }
    }

    /// Bins the chunk's triangles into `bands` bands of rows: counts each
    /// band's triangles (and adds up its cost estimate), then writes their
    /// indices in place, band by band, in drawing order.
    fn bin(&mut self, bands: usize) {
        let bands_of = |rt: &RasterTriangle| (rt.min_y / BAND_ROWS)..=(rt.max_y / BAND_ROWS);
        self.plan.clear(bands);
        let starts = &mut self.bin_starts;
        starts.clear();
        starts.resize(bands + 1, 0);
        for rt in &self.raster {
            for b in bands_of(rt) {
                starts[b as usize + 1] += 1;
                let rows =
                    rt.max_y.min(b * BAND_ROWS + BAND_ROWS - 1) - rt.min_y.max(b * BAND_ROWS) + 1;
                self.plan.add(b as usize, rows, rt.max_x - rt.min_x + 1);
            }
        }
        for b in 0..bands {
            starts[b + 1] += starts[b];
        }
        self.bin_ends.clear();
        self.bin_ends.extend_from_slice(&starts[..bands]);
        self.binned.clear();
        self.binned.resize(starts[bands] as usize, 0);
        for (i, rt) in self.raster.iter().enumerate() {
            for b in bands_of(rt) {
                let end = &mut self.bin_ends[b as usize];
                self.binned[*end as usize] = i as u32;
                *end += 1;
            }
        }
    }

    /// The indices of the chunk's triangles in band `b`, in drawing order
    /// (`None` past the last band binned).
    fn band(&self, b: usize) -> Option<&[u32]> {
        let (start, end) = (*self.bin_starts.get(b)?, *self.bin_starts.get(b + 1)?);
        Some(&self.binned[start as usize..end as usize])
    }
}

/// [`SetupChunk::set_up`]'s loop: each triangle's vertices, with their
/// barycentrics in it, to [`setup_triangle`].
#[inline(always)]
fn set_up_with(
    tris: &[Triangle],
    first: usize,
    clip: &[ClipVertex],
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) {
    for (t, tri) in tris.iter().enumerate() {
        let v = vertices_of(tri, clip);
        setup_triangle(&v, (first + t) as u32, width, height, out);
    }
}

/// [`SetupChunk::set_up`] on AVX2: eight triangles at a time
/// ([`super::setup_avx2`]), the last few as [`set_up_with`], compiled for
/// AVX2 too.
///
/// # Safety
/// The CPU must have AVX2, BMI1, BMI2, LZCNT and POPCNT.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt")]
unsafe fn set_up_avx2(
    tris: &[Triangle],
    first: usize,
    clip: &[ClipVertex],
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) {
    let done = super::setup_avx2::set_up_groups(tris, first, clip, width, height, out);
    set_up_with(&tris[done..], first + done, clip, width, height, out)
}

#[inline]
fn fragment(rt: &RasterTriangle, x: f32, y: f32, g: &Geometry) -> Fragment {
    Fragment {
        triangle: g.triangles[rt.triangle as usize],
        triangle_index: rt.triangle,
        bary: rt.barycentrics(x, y),
    }
}

/// Where a frame's pixels go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Target {
    /// The renderer's image.
    Picture,
    /// Compressed PNG rows, one segment per band.
    Png,
}

/// A worker thread's buffers for the band it is drawing: depth and packed
/// colour per pixel, each with [`MAX_LANES`] elements of padding past the
/// band's pixels (so the scan converter can always read and write back a
/// whole block), and the PNG encoder its rows go to when they are not the
/// image's.
#[derive(Debug, Default)]
struct BandScratch {
    depth: Vec<f32>,
    colours: Vec<u32>,
    encoder: Encoder,
}

/// Depth (cleared) and colours for a band of `pixels` pixels, from a
/// thread's buffers.
fn band_buffers<'a>(
    depth: &'a mut Vec<f32>,
    colours: &'a mut Vec<u32>,
    pixels: usize,
) -> (&'a mut [f32], &'a mut [u32]) {
    let len = pixels + MAX_LANES;
    if depth.len() < len {
        depth.resize(len, 0.0);
        colours.resize(len, 0);
    }
    let depth = &mut depth[..len];
    depth.fill(0.0);
    (depth, &mut colours[..len])
}

/// Where a band's finished pixels go.
enum BandTarget<'a> {
    /// The band's rows of the image (RGB).
    Picture(&'a mut [u8]),
    /// Compressed into the band's PNG segment, row by row; `last` for the
    /// picture's last band.
    Png {
        segment: &'a mut Segment,
        last: bool,
    },
}

thread_local! {
    /// Each worker thread's band buffers.
    static BAND_SCRATCH: std::cell::RefCell<BandScratch> = std::cell::RefCell::new(BandScratch::default());
}

/// What every band of a frame reads.
struct Frame<'a> {
    /// This frame's setup chunks, in drawing order.
    raster: &'a [SetupChunk],
    geometry: &'a Geometry,
    lighting: &'a Lighting,
    gamma: bool,
    width: u32,
    cpu: Cpu,
}

/// Runs `draw` on each band's chunk that `claims` hands out, on `workers`
/// threads at once, each with its own band buffers, until every band is
/// drawn (or one fails).
fn for_each_band<T: Send>(
    claims: &Claims<'_, T>,
    workers: usize,
    draw: impl Fn(usize, &mut [T], &mut BandScratch) -> Result<()> + Sync,
) -> Result<()> {
    (0..workers).into_par_iter().try_for_each(|_| {
        BAND_SCRATCH.with(|scratch| {
            let scratch = &mut scratch.borrow_mut();
            while let Some((b, chunk)) = claims.next() {
                draw(b, chunk, scratch)?;
            }
            Ok(())
        })
    })
}

/// Clears band `b` (`rows` rows) and draws every triangle binned to it
/// with the frame's shading model, on the lanes of the frame's [`Cpu`],
/// then hands its pixels to `out`.
fn draw_band(
    frame: &Frame<'_>,
    b: usize,
    rows: u32,
    out: BandTarget<'_>,
    scratch: &mut BandScratch,
) -> Result<()> {
    frame.cpu.run(Band {
        frame,
        b,
        rows,
        out,
        scratch,
    })
}

/// One band of a frame, as a job on the lanes: the scan converter on
/// eight lanes, Phong shading on the widest (sixteen on AVX-512: gathered
/// pixels shaded sixteen at a time).
struct Band<'a, 'f> {
    frame: &'a Frame<'f>,
    b: usize,
    rows: u32,
    out: BandTarget<'a>,
    scratch: &'a mut BandScratch,
}

impl OnLanes for Band<'_, '_> {
    type Output = Result<()>;
    #[inline(always)]
    fn run<B: Backend, P: Backend>(self) -> Result<()> {
        draw_band_with::<B, P>(self.frame, self.b, self.rows, self.out, self.scratch)
    }
}

/// The band loop on lanes of backend `B`, and of `P` for Phong shading.
#[inline(always)]
fn draw_band_with<B: Backend, P: Backend>(
    frame: &Frame<'_>,
    b: usize,
    rows: u32,
    out: BandTarget<'_>,
    scratch: &mut BandScratch,
) -> Result<()> {
    let width = frame.width;
    let y0 = b as u32 * BAND_ROWS;
    let pixels = (rows * width) as usize;
    let BandScratch {
        depth,
        colours,
        encoder,
    } = scratch;
    // `rgb`: the band's packed colours, which the draw macros below write;
    // they become RGB bytes when the band is done.
    let (depth, rgb) = band_buffers(depth, colours, pixels);
    let (g, l, gamma) = (frame.geometry, frame.lighting, frame.gamma);
    // The band's triangles in drawing order: chunk by chunk.
    let binned = frame.raster.iter().flat_map(|chunk| {
        let band = chunk.band(b).unwrap_or_default();
        band.iter().map(|&i| &chunk.raster[i as usize])
    });
    for rt in binned {
        let tri = &g.triangles[rt.triangle as usize];
        let v = [tri.v[0] as usize, tri.v[1] as usize, tri.v[2] as usize];
        macro_rules! draw {
            ($shader:expr) => {
                draw_into_band::<B, _>(rt, &$shader, width, y0, rows, depth, rgb, gamma)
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
                let positions = [g.positions[v[0]], g.positions[v[1]], g.positions[v[2]]];
                let flat = same_unit_normal(&normals);
                match &l.quantity {
                    // A quantity channel: the quantity in place of the model.
                    Some(frame) => draw!(QuantityShader {
                        positions,
                        normals,
                        flat,
                        frame,
                        lights: &l.lights,
                    }),
                    None => with_model!(l.model, model => PhongDraw::<P> {
                        rt,
                        band: BandOut {
                            width,
                            y0,
                            rows,
                            gamma,
                        },
                        flat,
                        positions,
                        normals,
                        material: &l.materials[tri.surface as usize],
                        lights: &l.lights,
                        constants: l.constants_of(tri.surface),
                        eye: l.eye,
                        buffers: (&mut *depth, &mut *rgb),
                        lanes: std::marker::PhantomData,
                    }
                    .draw(model)),
                }
            }
        }
    }
    match out {
        BandTarget::Picture(picture) => P::resolve(depth, rgb, picture),
        BandTarget::Png { segment, last } => {
            // Row by row into the encoder: no band of RGB bytes is kept.
            let mut writer = encoder.begin(segment, width, rows as usize, last)?;
            for r in 0..rows as usize {
                let at = r * width as usize;
                P::resolve(&depth[at..], &rgb[at..], writer.row());
                writer.push()?;
            }
            writer.finish()?;
        }
    }
    Ok(())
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
/// model's own lane shader.
struct PhongDraw<'a, P: Backend> {
    rt: &'a RasterTriangle,
    band: BandOut,
    flat: bool,
    positions: [Vec3; 3],
    normals: [Vec3; 3],
    material: &'a PreparedMaterial,
    lights: &'a [PreparedLight],
    constants: &'a [TermConstants],
    eye: Vec3,
    /// The band's depth and packed colours.
    buffers: (&'a mut [f32], &'a mut [u32]),
    lanes: std::marker::PhantomData<P>,
}

impl<P: Backend> PhongDraw<'_, P> {
    /// Draws the triangle under `model`.
    #[inline(always)]
    fn draw<M: Model>(self, model: &M) {
        let BandOut {
            width,
            y0,
            rows,
            gamma,
        } = self.band;
        let (depth, colours) = self.buffers;
        let specular = self
            .constants
            .iter()
            .any(|k| k.specular != glam::Vec3::ZERO);
        let shader = PhongShader {
            positions: self.positions,
            normals: self.normals,
            material: self.material,
            lights: self.lights,
            constants: self.constants,
            eye: self.eye,
            model,
            flat: self.flat,
            specular,
        };
        draw_into_band::<P, _>(self.rt, &shader, width, y0, rows, depth, colours, gamma)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A raster triangle whose bounding box is rows `min_y..=max_y` of
    /// columns 0..=3 (binning reads nothing else).
    fn boxed(min_y: u32, max_y: u32) -> RasterTriangle {
        RasterTriangle {
            fx: [0; 3],
            fy: [0; 3],
            min_x: 0,
            max_x: 3,
            min_y,
            max_y,
            depth: [0.0; 3],
            bary: [Vec3::ZERO; 3],
            triangle: 0,
        }
    }

    #[test]
    fn each_band_lists_the_triangles_reaching_it_in_drawing_order() {
        let r = BAND_ROWS;
        let boxes = [
            (0, 0),
            (5, r + 8),
            (r - 1, r),
            (2 * r, 2 * r),
            (10, 3 * r + 4),
            (3 * r - 1, 3 * r - 1),
            (r + 1, 2 * r - 1),
        ];
        let mut chunk = SetupChunk::default();
        // Four bands, then two, then four again: a chunk's lists are kept
        // and reused from frame to frame.
        for bands in [4usize, 2, 4] {
            // The boxes inside the first `bands` bands, in drawing order.
            let inside: Vec<(u32, u32)> = boxes
                .iter()
                .copied()
                .filter(|&(_, hi)| hi < bands as u32 * r)
                .collect();
            chunk.raster = inside.iter().map(|&(lo, hi)| boxed(lo, hi)).collect();
            chunk.bin(bands);
            for b in 0..bands {
                let (top, bottom) = (b as u32 * r, b as u32 * r + r - 1);
                let expected: Vec<u32> = (0..inside.len() as u32)
                    .filter(|&k| {
                        let (lo, hi) = inside[k as usize];
                        lo <= bottom && hi >= top
                    })
                    .collect();
                assert_eq!(chunk.band(b), Some(&expected[..]), "band {b} of {bands}");
            }
            assert_eq!(chunk.band(bands), None, "past the last of {bands} bands");
        }
    }
}
