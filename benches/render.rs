//! Frame-time benchmark of the speed-target cases, with a peer.
//!
//! 1. `lightlab/<scene>/<shading>/<W>x<H>`: one criterion benchmark per case
//!    of [`lightlab::bench::classic_cases`], rendered with a reused
//!    [`Renderer`].
//! 2. `euc/<scene>/phong/<W>x<H>`: the same triangles drawn by the `euc`
//!    software rasteriser with an equivalent pipeline: per-pixel Blinn-Phong
//!    (docs/MODELS.md#lighting-models) on the interpolated world position and normal, the scene's
//!    lights and materials, a depth test, back-face culling, the camera of
//!    docs/MODELS.md#camera and a colour buffer of the same size.
//! 3. A plain table of medians measured in this process with
//!    [`Instant`]: `case | lightlab ms | euc ms | ratio | euc 1-thread ms`.
//!
//! `cargo bench --bench render` runs everything. Under `cargo test` (no
//! `--bench` argument) criterion runs each benchmark once and the table is
//! replaced by one frame per case, still checking that the peer's picture
//! matches ours.
//!
//! `euc` 0.5 draws on one thread and does not clip. The peer therefore
//! - clips at the near plane itself (and drops back faces there, which
//!   `euc`'s culling would drop anyway), in a parallel pass timed as part of
//!   its frame;
//! - draws horizontal bands of the image in parallel, one `euc` target per
//!   band, each band seeing all triangles through a projection that maps the
//!   band onto the whole NDC range. The "euc 1-thread" column is the same
//!   code in a one-thread pool, i.e. `euc` as it comes.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::Criterion;
use euc::rasterizer::Triangles;
use euc::{DepthStrategy, Interpolate, Pipeline, Target};
use glam::Vec3;
use rayon::prelude::*;

use lightlab::bench::{classic_cases, Case};
use lightlab::lighting::{Falloff, LightType};
use lightlab::lighting::{LightingModel, Param, PreparedLight, PreparedMaterial};
use lightlab::render::camera::NEAR;
use lightlab::render::prepare::Geometry;
use lightlab::render::{Camera, Image, Renderer};
use lightlab::scene::ShadingModel;

/// Frames measured per case for the table (after [`WARMUP`] frames).
const FRAMES: usize = 50;
/// Frames rendered before measuring.
const WARMUP: usize = 5;
/// Triangles per job of the peer's clipping pass.
const CLIP_CHUNK: usize = 4096;
/// The largest mean absolute difference per channel (in 1/255) between
/// the peer's picture and ours for the comparison to count as fair.
const MAX_MEAN_DIFF: f64 = 8.0;

// ---------------------------------------------------------------------------
// The peer: euc with a per-pixel Blinn-Phong pipeline.

/// A vertex and, interpolated, a fragment: world position and normal.
#[derive(Debug, Clone, Copy)]
struct Attr {
    p: Vec3,
    n: Vec3,
}

impl Interpolate for Attr {
    #[inline(always)]
    fn lerp2(a: Self, b: Self, x: f32, y: f32) -> Self {
        Attr {
            p: a.p * x + b.p * y,
            n: a.n * x + b.n * y,
        }
    }

    #[inline(always)]
    fn lerp3(a: Self, b: Self, c: Self, x: f32, y: f32, z: f32) -> Self {
        Attr {
            p: a.p * x + b.p * y + c.p * z,
            n: a.n * x + b.n * y + c.n * z,
        }
    }
}

/// Rows `rows` of a row-major image `width` wide, as an `euc` target.
struct Band<'a, T> {
    data: &'a mut [T],
    width: usize,
    rows: usize,
}

impl<T: Clone> Target for Band<'_, T> {
    type Item = T;

    #[inline(always)]
    fn size(&self) -> [usize; 2] {
        [self.width, self.rows]
    }

    #[inline(always)]
    unsafe fn set(&mut self, [x, y]: [usize; 2], item: T) {
        // SAFETY: euc only writes inside `size()`, so the index is in bounds.
        unsafe { *self.data.get_unchecked_mut(y * self.width + x) = item }
    }

    #[inline(always)]
    unsafe fn get(&self, [x, y]: [usize; 2]) -> T {
        // SAFETY: euc only reads inside `size()`, so the index is in bounds.
        unsafe { self.data.get_unchecked(y * self.width + x).clone() }
    }

    fn clear(&mut self, fill: T) {
        self.data.fill(fill);
    }
}

/// The uniforms of one draw call: camera, band mapping, material, lights.
struct BlinnPhong<'a> {
    camera: &'a Camera,
    /// Clip-space scale of camera x and y (docs/MODELS.md#camera: 1/(t·aspect), 1/t).
    sx: f32,
    sy: f32,
    /// The band's NDC y is `band_a · y + band_b` of the whole image's.
    band_a: f32,
    band_b: f32,
    material: &'a PreparedMaterial,
    lights: &'a [PreparedLight],
    eye: Vec3,
}

impl Pipeline for BlinnPhong<'_> {
    type Vertex = Attr;
    type VsOut = Attr;
    type Pixel = u32;

    /// docs/MODELS.md#camera: camera coordinates (x, y, z), NDC (x/(z·t·aspect), y/(z·t)),
    /// with clip w = z. Depth is −1/z: increasing with distance, so euc's
    /// "less passes" test keeps the nearest surface, with no far plane.
    #[inline(always)]
    fn vert(&self, v: &Attr) -> ([f32; 4], Attr) {
        let c = self.camera.to_camera(v.p);
        let y = c.y * self.sy;
        (
            [
                c.x * self.sx,
                y * self.band_a + c.z * self.band_b,
                -1.0,
                c.z,
            ],
            *v,
        )
    }

    #[inline(always)]
    fn frag(&self, a: &Attr) -> u32 {
        let c = blinn_phong(self.material, self.lights, self.eye, a.p, a.n);
        let q = |v: f32| (v * 255.0 + 0.5) as u32;
        (q(c.x) << 16) | (q(c.y) << 8) | q(c.z)
    }

    #[inline(always)]
    fn get_depth_strategy(&self) -> DepthStrategy {
        DepthStrategy::IfLessWrite
    }
}

/// Blinn-Phong (docs/MODELS.md#lighting-models) at world point `p` with interpolated normal `n`
/// (renormalised, docs/MODELS.md#normals-and-shading Phong shading), clamped to [0, 1].
/// Point lights (docs/MODELS.md#lights falloff) and ambient lights only.
#[inline(always)]
fn blinn_phong(
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    eye: Vec3,
    p: Vec3,
    n: Vec3,
) -> Vec3 {
    let n = n.normalize_or_zero();
    let v = (eye - p).normalize_or_zero();
    let mut sum = Vec3::ZERO;
    for light in lights {
        match light.kind {
            // An ambient light adds ka · i · Cb ⊙ Cl.
            LightType::Ambient => {
                sum += m.number(Param::Ka) * light.radiance * m.colour(Param::BaseColour)
            }
            _ => {
                let d = light.position - p;
                let dist2 = d.length_squared();
                let dist = dist2.sqrt();
                let l = d / dist;
                // docs/MODELS.md#lights: i(p) = I / d², I / d or I.
                let atten = match light.falloff {
                    Falloff::InverseSquare => 1.0 / dist2,
                    Falloff::InverseLinear => 1.0 / dist,
                    Falloff::None => 1.0,
                };
                // Cl ⊙ i(p).
                let li = light.radiance * atten;
                let ndl = n.dot(l);
                let mut c = m.colour(Param::BaseColour)
                    * (m.number(Param::Ka) + m.number(Param::Kd) * ndl.max(0.0));
                // No specular where N·L ≤ 0; 0^0 = 1 (powi(0, 0) is 1).
                if ndl > 0.0 {
                    let h = (l + v).normalize_or_zero();
                    c += m.colour(Param::SpecColour)
                        * (m.number(Param::Ks) * n.dot(h).max(0.0).powi(m.integer(Param::Alpha)));
                }
                sum += c * li;
            }
        }
    }
    sum.clamp(Vec3::ZERO, Vec3::ONE)
}

/// One job of the clipping pass: a run of one surface's triangles and the
/// vertex stream (three vertices per triangle) it produced this frame.
struct Job {
    surface: usize,
    triangles: std::ops::Range<usize>,
    stream: Vec<Attr>,
}

/// The peer renderer: the scene's geometry as plain triangles, the
/// buffers, and the per-frame vertex streams, all kept between frames.
struct EucPeer {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    /// Vertex indices of each surface's triangles.
    surface_triangles: Vec<Vec<[u32; 3]>>,
    materials: Vec<PreparedMaterial>,
    lights: Vec<PreparedLight>,
    camera: Camera,
    width: usize,
    height: usize,
    jobs: Vec<Job>,
    colour: Vec<u32>,
    depth: Vec<f32>,
}

impl EucPeer {
    fn new(case: &Case) -> EucPeer {
        let scene = &case.scene;
        let g = Geometry::build(scene).expect("benchmark scene builds");
        assert!(
            scene
                .lights
                .iter()
                .all(|l| matches!(l.kind, LightType::Point | LightType::Ambient)),
            "the peer pipeline handles point and ambient lights only"
        );
        let mut surface_triangles = vec![Vec::new(); g.surfaces.len()];
        for t in &g.triangles {
            surface_triangles[t.surface as usize].push(t.v);
        }
        let mut jobs = Vec::new();
        for (s, tris) in surface_triangles.iter().enumerate() {
            for start in (0..tris.len()).step_by(CLIP_CHUNK) {
                jobs.push(Job {
                    surface: s,
                    triangles: start..(start + CLIP_CHUNK).min(tris.len()),
                    stream: Vec::new(),
                });
            }
        }
        let (w, h) = (case.options.width, case.options.height);
        EucPeer {
            positions: g.positions.clone(),
            normals: g.normals.clone(),
            surface_triangles,
            materials: g
                .surfaces
                .iter()
                .map(|s| PreparedMaterial::new(&s.material, LightingModel::BlinnPhong))
                .collect(),
            lights: scene.lights.iter().map(PreparedLight::new).collect(),
            camera: Camera::new(&scene.observer, w, h),
            width: w as usize,
            height: h as usize,
            jobs,
            colour: vec![0; w as usize * h as usize],
            depth: vec![f32::INFINITY; w as usize * h as usize],
        }
    }

    /// Renders one frame on the current rayon pool (one band per thread).
    fn render(&mut self) {
        let cam = self.camera;
        let (eye, forward) = (cam.eye, cam.forward);
        let (positions, normals) = (&self.positions[..], &self.normals[..]);
        let surface_triangles = &self.surface_triangles;

        // Clipping pass: drop back faces, clip at the near plane (docs/MODELS.md#camera),
        // emit three vertices per triangle.
        self.jobs.par_iter_mut().for_each(|job| {
            job.stream.clear();
            for t in &surface_triangles[job.surface][job.triangles.clone()] {
                let v = t.map(|i| Attr {
                    p: positions[i as usize],
                    n: normals[i as usize],
                });
                let face = (v[1].p - v[0].p).cross(v[2].p - v[0].p);
                if face.dot(eye - v[0].p) <= 0.0 {
                    continue;
                }
                let z = v.map(|a| (a.p - eye).dot(forward) - NEAR);
                if z.iter().all(|&d| d >= 0.0) {
                    job.stream.extend_from_slice(&v);
                } else if z.iter().any(|&d| d > 0.0) {
                    clip_near(&v, &z, &mut job.stream);
                }
            }
        });

        // Drawing: horizontal bands in parallel, each an euc target.
        let bands = rayon::current_num_threads().max(1);
        let rows = self.height.div_ceil(bands);
        let (width, height) = (self.width, self.height);
        let sx = 1.0 / (cam.tan_half_fov * cam.aspect);
        let sy = 1.0 / cam.tan_half_fov;
        let (jobs, materials, lights) = (&self.jobs[..], &self.materials[..], &self.lights[..]);
        self.colour
            .par_chunks_mut(rows * width)
            .zip(self.depth.par_chunks_mut(rows * width))
            .enumerate()
            .for_each(|(b, (colour, depth))| {
                let r0 = b * rows;
                let n = colour.len() / width;
                let mut colour = Band {
                    data: colour,
                    width,
                    rows: n,
                };
                let mut depth = Band {
                    data: depth,
                    width,
                    rows: n,
                };
                colour.clear(0);
                depth.clear(f32::INFINITY);
                // Band row = (1 − y_b)/2 · n must equal image row − r0 with
                // image row = (1 − y)/2 · H: y_b = (H/n)·y + 1 − (H − 2·r0)/n.
                let band_a = height as f32 / n as f32;
                let band_b = 1.0 - (height as f32 - 2.0 * r0 as f32) / n as f32;
                for job in jobs {
                    let pipeline = BlinnPhong {
                        camera: &cam,
                        sx,
                        sy,
                        band_a,
                        band_b,
                        material: &materials[job.surface],
                        lights,
                        eye,
                    };
                    pipeline.draw::<Triangles<Band<f32>>, _>(
                        &job.stream,
                        &mut colour,
                        Some(&mut depth),
                    );
                }
            });
    }

    /// The last frame as an RGB image.
    fn image(&self) -> Image {
        let mut img = Image::new(self.width as u32, self.height as u32);
        for (px, &c) in img.data.chunks_exact_mut(3).zip(&self.colour) {
            px.copy_from_slice(&[(c >> 16) as u8, (c >> 8) as u8, c as u8]);
        }
        img
    }
}

/// Clips triangle `v` with signed distances `z` to the near plane (some
/// positive, some negative) and appends the one or two triangles left.
/// Positions and normals are linear in world space, so they are clipped
/// by the same factor.
fn clip_near(v: &[Attr; 3], z: &[f32; 3], out: &mut Vec<Attr>) {
    let mut poly = [v[0]; 4];
    let mut len = 0;
    for i in 0..3 {
        let j = (i + 1) % 3;
        if z[i] >= 0.0 {
            poly[len] = v[i];
            len += 1;
        }
        if (z[i] >= 0.0) != (z[j] >= 0.0) {
            let t = z[i] / (z[i] - z[j]);
            poly[len] = Attr::lerp2(v[i], v[j], 1.0 - t, t);
            len += 1;
        }
    }
    for k in 1..len.saturating_sub(1) {
        out.extend_from_slice(&[poly[0], poly[k], poly[k + 1]]);
    }
}

// ---------------------------------------------------------------------------
// Measurement and comparison.

/// `default/phong/1280x720`.
fn case_id(case: &Case) -> String {
    let shading = case.options.shading.unwrap_or(case.scene.shading).name();
    format!(
        "{}/{}/{}x{}",
        case.name, shading, case.options.width, case.options.height
    )
}

/// Whether the case is the per-pixel pipeline the peer implements.
fn is_phong(case: &Case) -> bool {
    case.options.shading.unwrap_or(case.scene.shading) == ShadingModel::Phong
}

/// Median milliseconds of `frames` calls of `frame` after `warmup` calls.
fn median_ms(warmup: usize, frames: usize, mut frame: impl FnMut()) -> f64 {
    for _ in 0..warmup {
        frame();
    }
    let mut t: Vec<f64> = (0..frames.max(1))
        .map(|_| {
            let start = Instant::now();
            frame();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// How two pictures differ: mean absolute difference per channel (in
/// 1/255), the number of pixels that differ at all, the largest difference.
struct Diff {
    mean: f64,
    pixels: usize,
    max: u8,
}

fn image_diff(a: &Image, b: &Image) -> Diff {
    assert_eq!((a.width, a.height), (b.width, b.height));
    let (mut total, mut pixels, mut max) = (0u64, 0, 0);
    for (x, y) in a.data.chunks_exact(3).zip(b.data.chunks_exact(3)) {
        let d = [0, 1, 2].map(|k| x[k].abs_diff(y[k]));
        total += d.iter().map(|&v| u64::from(v)).sum::<u64>();
        let m = d.into_iter().max().unwrap_or(0);
        pixels += usize::from(m > 0);
        max = max.max(m);
    }
    Diff {
        mean: total as f64 / a.data.len() as f64,
        pixels,
        max,
    }
}

/// Checks that the peer draws what we draw; writes both pictures to the
/// folder named by `LIGHTLAB_BENCH_PNG` when it is set.
fn check_peer(case: &Case, renderer: &mut Renderer, peer: &mut EucPeer) -> Diff {
    let ours = renderer
        .render(&case.scene, &case.options)
        .expect("benchmark case renders")
        .clone();
    peer.render();
    let theirs = peer.image();
    let diff = image_diff(&ours, &theirs);
    if let Some(dir) = std::env::var_os("LIGHTLAB_BENCH_PNG") {
        let stem = case_id(case).replace('/', "-");
        for (who, img) in [("lightlab", &ours), ("euc", &theirs)] {
            let path = std::path::Path::new(&dir).join(format!("{stem}-{who}.png"));
            let png = img.encode_png().expect("PNG encodes");
            std::fs::write(&path, png).expect("PNG written");
        }
    }
    assert!(
        diff.mean < MAX_MEAN_DIFF,
        "{}: the peer's picture differs from ours by {:.2}/255 per channel on average",
        case.label(),
        diff.mean
    );
    diff
}

fn criterion_groups(c: &mut Criterion, cases: &[Case]) {
    let mut group = c.benchmark_group("lightlab");
    group
        .sample_size(30)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    for case in cases {
        let mut renderer = Renderer::new();
        group.bench_function(case_id(case), |b| {
            b.iter(|| {
                black_box(
                    renderer
                        .render(&case.scene, &case.options)
                        .expect("benchmark case renders"),
                );
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("euc");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    for case in cases.iter().filter(|c| is_phong(c)) {
        let mut peer = EucPeer::new(case);
        group.bench_function(case_id(case), |b| {
            b.iter(|| {
                peer.render();
                black_box(&peer.colour);
            })
        });
    }
    group.finish();
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let benchmarking = args.iter().any(|a| a == "--bench") && !args.iter().any(|a| a == "--test");
    let cases = classic_cases();

    let mut c = Criterion::default().configure_from_args();
    criterion_groups(&mut c, &cases);
    c.final_summary();

    let (warmup, frames) = if benchmarking {
        (WARMUP, FRAMES)
    } else {
        (0, 1)
    };
    let threads = rayon::current_num_threads();
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool");
    let mut rows = Vec::new();
    for case in &cases {
        let mut renderer = Renderer::new();
        let ours = median_ms(warmup, frames, || {
            black_box(
                renderer
                    .render(&case.scene, &case.options)
                    .expect("benchmark case renders"),
            );
        });
        if !is_phong(case) {
            rows.push(format!("{} | {ours:.2} | - | - | -", case_id(case)));
            continue;
        }
        let mut peer = EucPeer::new(case);
        let diff = check_peer(case, &mut renderer, &mut peer);
        let theirs = median_ms(warmup, frames, || peer.render());
        let theirs_1 = one_thread.install(|| median_ms(warmup, frames, || peer.render()));
        rows.push(format!(
            "{} | {ours:.2} | {theirs:.2} | {:.2} | {theirs_1:.2}  \
             (picture: mean |diff| {:.4}/255, {} pixels differ, by at most {}/255)",
            case_id(case),
            theirs / ours,
            diff.mean,
            diff.pixels,
            diff.max
        ));
    }
    println!();
    println!(
        "median of {frames} frames; lightlab and euc on {threads} threads \
         (euc: {threads} bands), euc 1-thread: euc as it comes"
    );
    println!("case | lightlab ms | euc ms | ratio (euc/lightlab) | euc 1-thread ms");
    for row in rows {
        println!("{row}");
    }
}
