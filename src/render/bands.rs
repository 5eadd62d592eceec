//! Drawing the frame's bands: each band's binned triangles scan-converted
//! and shaded on the lanes of the frame's [`Cpu`], in a worker thread's
//! own buffers, then resolved into the picture or compressed PNG rows.

use glam::Vec3;
use rayon::prelude::*;

use super::chunks::SetupChunk;
use super::prepare::{Geometry, Lighting};
use super::raster::draw_into_band;
use super::schedule::Claims;
use super::setup::RasterTriangle;
use super::shade::{same_unit_normal, FlatShader, GouraudShader, PhongShader, QuantityShader};
use crate::error::Result;
use crate::lanes::{Backend, Cpu, OnLanes, MAX_LANES};
use crate::lighting::{with_model, Model, PreparedLight, PreparedMaterial, TermConstants};
use crate::picture::encode::{Encoder, Segment};
use crate::scene::ShadingModel;

/// Image rows per band: the unit of parallel work in scan conversion.
pub(super) const BAND_ROWS: u32 = 32;
/// A worker thread's buffers for the band it is drawing: depth and packed
/// colour per pixel, each with [`MAX_LANES`] elements of padding past the
/// band's pixels (so the scan converter can always read and write back a
/// whole block), and the PNG encoder its rows go to when they are not the
/// image's.
#[derive(Debug, Default)]
pub(super) struct BandScratch {
    depth: Vec<f32>,
    colours: Vec<u32>,
    encoder: Encoder,
}

/// Depth (cleared) and colours for a band of `pixels` pixels, from a
/// thread's buffers.
pub(super) fn band_buffers<'a>(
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
pub(super) enum BandTarget<'a> {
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
pub(super) struct Frame<'a> {
    /// This frame's setup chunks, in drawing order.
    pub(super) raster: &'a [SetupChunk],
    pub(super) geometry: &'a Geometry,
    pub(super) lighting: &'a Lighting,
    pub(super) gamma: bool,
    pub(super) width: u32,
    pub(super) cpu: Cpu,
}

/// Runs `draw` on each band's chunk that `claims` hands out, on `workers`
/// threads at once, each with its own band buffers, until every band is
/// drawn (or one fails).
pub(super) fn for_each_band<T: Send>(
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
pub(super) fn draw_band(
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
