//! The setup pass: the frame's triangles set up in chunks, one chunk per
//! task, and each chunk's drawn triangles binned to the bands they reach.

use super::bands::BAND_ROWS;
use super::clip::{ClipVertex, MAX_CLIPPED};
use super::prepare::Triangle;
use super::schedule::BandPlan;
use super::setup::{setup_triangle, vertices_of, RasterTriangle};
use crate::lanes::{Cpu, InstructionSet};

/// Triangles per setup task.
pub(super) const SETUP_CHUNK: usize = 512;
/// Low bits of a drawn triangle's id that are its index in its setup
/// chunk ([`drawn`]); the chunk's index is in the bits above, so a frame
/// has at most 2^(32 − PIECE_BITS) chunks of [`SETUP_CHUNK`] triangles.
pub(super) const PIECE_BITS: u32 = 16;
// A clipped triangle is set up as up to MAX_CLIPPED − 2 pieces: a chunk's
// pieces fit in the low bits.
const _: () = assert!(SETUP_CHUNK * (MAX_CLIPPED - 2) < 1 << PIECE_BITS);

/// The drawn triangle with id `id`: in setup chunk `id >> PIECE_BITS`, at
/// the index in `id`'s low [`PIECE_BITS`] bits. (The chunks are not joined
/// into one list: that would copy them all, and in a fresh process touch
/// as much memory again.)
#[inline(always)]
pub(super) fn drawn(chunks: &[SetupChunk], id: u32) -> &RasterTriangle {
    &chunks[(id >> PIECE_BITS) as usize].raster[(id & ((1 << PIECE_BITS) - 1)) as usize]
}

/// What one setup task leaves: its drawn triangles, in drawing order, and
/// for each band the indices of those whose bounding box reaches it, with
/// the band's cost estimate (binned by the same task, while the triangles
/// are in its cache).
#[derive(Debug, Default)]
pub(super) struct SetupChunk {
    pub(super) raster: Vec<RasterTriangle>,
    /// The drawn triangles' indices, band after band, each band's in
    /// drawing order: band b's are `binned[bin_starts[b]..bin_starts[b + 1]]`.
    /// (One list, not one per band: a first frame makes one allocation
    /// here, not one growing list for each band.)
    binned: Vec<u32>,
    bin_starts: Vec<u32>,
    /// Where [`SetupChunk::bin`] writes each band's next index.
    bin_ends: Vec<u32>,
    pub(super) plan: BandPlan,
}

impl SetupChunk {
    /// Sets up `tris`, triangles `first..` of the frame whose clip-space
    /// vertices are `clip`, as the chunk's drawn triangles, on `cpu`'s
    /// encodings: the same operations in the same order on each (no fused
    /// multiply-adds), so the same bits.
    pub(super) fn set_up(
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
    pub(super) fn bin(&mut self, bands: usize) {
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
    pub(super) fn band(&self, b: usize) -> Option<&[u32]> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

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
