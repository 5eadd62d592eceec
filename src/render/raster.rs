//! Drawing a set-up triangle into a band: its spans ([`super::spans`])
//! walked a block of lanes at a time, the depth test, and the shader's
//! colour of each pixel it wins, stored as the band's packed colour.
//!
//! Scan conversion works on horizontal bands of the image, one band per task,
//! so threads never share a pixel.

use glam::Vec3;

use super::setup::RasterTriangle;
use super::shade::{rgb8_lanes, LaneShader};
use super::spans::{Edges, SpanWalker, SPAN_ROWS};
use crate::lanes::{store_block, Backend, BlockOut, F8, M8};

/// Marks pixels not covered by any triangle in the id buffer.
#[cfg(test)]
pub const NO_TRIANGLE: u32 = u32::MAX;

/// Scan-converts `tri` (index `id`) into a band of a triangle-id buffer
/// covering image rows `y0..y0 + rows`, one pixel at a time: the plain
/// definition of coverage and depth test that [`draw_into_band`] is tested
/// against. `depth` and `ids` hold the band's pixels row-major, `width` per
/// row. Keeps the nearest (largest 1/w).
#[cfg(test)]
fn rasterize_into_band(
    tri: &RasterTriangle,
    id: u32,
    width: u32,
    y0: u32,
    rows: u32,
    depth: &mut [f32],
    ids: &mut [u32],
) {
    let Some((y_start, y_end, edges)) = Edges::in_band(tri, y0, rows) else {
        return;
    };
    let (x_start, x_end) = (tri.min_x, tri.max_x);
    let Edges {
        mut e_row,
        step_x,
        step_y,
    } = edges;
    let [da, db, dc] = tri.depth;
    for y in y_start..=y_end {
        let row = ((y - y0) * width) as usize;
        let mut e = e_row;
        let fy = y as f32 + 0.5;
        let mut z = da * (x_start as f32 + 0.5) + db * fy + dc;
        for x in x_start..=x_end {
            if (e[0] | e[1] | e[2]) >= 0 {
                let i = row + x as usize;
                if z > depth[i] {
                    depth[i] = z;
                    ids[i] = id;
                }
            }
            e[0] += step_x[0];
            e[1] += step_x[1];
            e[2] += step_x[2];
            z += da;
        }
        e_row[0] += step_y[0];
        e_row[1] += step_y[1];
        e_row[2] += step_y[2];
    }
}

/// Scan-converts `tri` into a band and shades the pixels it
/// wins, `B::LANES` at a time: the forward, early-depth-tested version of
/// the tests' `rasterize_into_band` (same coverage, same depth test) that also writes
/// the 8-bit colour of each visible pixel into `colours` (one word per
/// pixel, r | g << 8 | b << 16, sRGB-encoded when `gamma`; see
/// [`Backend::resolve`]). `depth` and `colours` hold
/// [`crate::lanes::MAX_LANES`] elements of padding past the band's pixels
/// (a block may be read and written back whole); a pixel's colour is
/// written only where its depth is.
///
/// Where the shader asks for it ([`LaneShader::GATHER`]) and the lanes can
/// gather in registers ([`Backend::GATHERS`]), the winning pixels of short
/// spans and span ends are packed into full lanes before shading.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw_into_band<B: Backend, S: LaneShader>(
    tri: &RasterTriangle,
    shader: &S,
    width: u32,
    y0: u32,
    rows: u32,
    depth: &mut [f32],
    colours: &mut [u32],
    gamma: bool,
) {
    let Some((y_start, y_end, edges)) = Edges::in_band(tri, y0, rows) else {
        return;
    };
    let (x_start, x_end) = (tri.min_x, tri.max_x);
    let Edges {
        e_row,
        step_x,
        step_y,
    } = edges;
    let [da, db, dc] = tri.depth;
    let planes = tri.bary;
    let [pa, pb, pc] = planes;
    let gather = S::GATHER && B::GATHERS;
    let mut pending = Pending::<B>::new();
    let mut walker = SpanWalker::new(&e_row, &step_x, &step_y);
    let mut y_first = y_start;
    while y_first <= y_end {
        // Each row's covered pixels form one run [lo, hi] (exact, in
        // integers). The runs of up to SPAN_ROWS rows are found first, in a
        // loop of their own: the walker's state is not kept (and spilled)
        // around every row's blocks.
        let count = ((y_end - y_first) as usize + 1).min(SPAN_ROWS);
        let mut spans = [(0i64, 0i64); SPAN_ROWS];
        walker.rows((x_end - x_start) as i64, &mut spans[..count]);
        let first = y_first;
        y_first += count as u32;
        for (y, &(lo, hi)) in (first..).zip(&spans[..count]) {
            if lo > hi {
                continue;
            }
            let (lo, hi) = (x_start + lo as u32, x_start + hi as u32);
            let row = ((y - y0) * width) as usize;
            let fy = y as f32 + 0.5;
            let z_row = F8::<B>::splat(db * fy + dc);
            let n_row = [
                F8::splat(pa.y * fy + pa.z),
                F8::splat(pb.y * fy + pb.z),
                F8::splat(pc.y * fy + pc.z),
            ];
            let mut x = lo;
            while x <= hi {
                let n = ((hi - x + 1) as usize).min(B::LANES);
                let i0 = row + x as usize;
                let xf = F8::ramp(x as f32 + 0.5);
                let z = F8::splat(da) * xf + z_row;
                // The band's depth buffer has MAX_LANES elements of padding, so a
                // whole block can always be read; lanes past `n` are masked.
                let old = F8::load(&depth[i0..i0 + B::LANES]);
                let win = z.gt(old).and(M8::first(n));
                if gather {
                    if win.any() {
                        z.store_depth(win, n, i0, depth);
                        if let Some(full) = pending.push(win, xf, fy, i0) {
                            shade_gathered(shader, &planes, &full, B::LANES, gamma, colours);
                        }
                    }
                } else if win.any() {
                    let b = if S::NEEDS_BARY {
                        lane_barycentrics(&planes, &n_row, xf)
                    } else {
                        [F8::splat(0.0); 3]
                    };
                    let c = shader.shade(&b);
                    let out = BlockOut { depth, colours };
                    if gamma {
                        store_block(rgb8_lanes(c, true, S::CLAMPED), z, win, n, i0, out);
                    } else {
                        store_block(rgb8_lanes(c, false, S::CLAMPED), z, win, n, i0, out);
                    }
                }
                x += B::LANES as u32;
            }
        }
    }
    if gather && pending.len > 0 {
        shade_gathered(shader, &planes, &pending.lanes, pending.len, gamma, colours);
    }
}

/// Pixels of one triangle waiting to be shaded, packed into the lowest
/// lanes of three registers: pixel centre x, pixel centre y and the pixel's
/// index in the band (as f32: exact, bands hold fewer than 2^24 pixels).
/// Their depth is already stored; their colour is written when
/// they are shaded, before the next triangle is drawn.
struct Pending<B: Backend> {
    lanes: [F8<B>; 3],
    len: usize,
}

impl<B: Backend> Pending<B> {
    #[inline(always)]
    fn new() -> Self {
        Pending {
            lanes: [F8::splat(0.5), F8::splat(0.5), F8::splat(0.0)],
            len: 0,
        }
    }

    /// Appends the winning lanes of a block at band index `i0` whose pixel
    /// centres are `xf`, `fy`; returns the full lanes when they fill up
    /// (the pixels that did not fit then wait in the lowest lanes).
    #[inline(always)]
    fn push(&mut self, win: M8<B>, xf: F8<B>, fy: f32, i0: usize) -> Option<[F8<B>; 3]> {
        let new = [
            xf.compress(win),
            F8::splat(fy),
            F8::ramp(i0 as f32).compress(win),
        ];
        let (len, count) = (self.len, win.count());
        let room = B::LANES - len;
        // The lanes len.. take the first new pixels.
        let into = M8::from_bits(((1u32 << count.min(room)) - 1) << len);
        let [px, py, at] = self.lanes;
        self.lanes = [
            px.expand(into, new[0]),
            py.expand(into, new[1]),
            at.expand(into, new[2]),
        ];
        if count < room {
            self.len = len + count;
            return None;
        }
        // Full: the pixels past `room` move to the lowest lanes.
        let full = self.lanes;
        let rest = M8::from_bits(((1u32 << count) - 1) & !((1u32 << room) - 1));
        self.lanes = [new[0].compress(rest), new[1], new[2].compress(rest)];
        self.len = count - room;
        Some(full)
    }
}

/// Shades the first `n` gathered pixels `[px, py, at]` and writes their
/// colours.
#[inline(always)]
fn shade_gathered<B: Backend, S: LaneShader>(
    shader: &S,
    planes: &[Vec3; 3],
    lanes: &[F8<B>; 3],
    n: usize,
    gamma: bool,
    colours: &mut [u32],
) {
    let [px, py, at] = *lanes;
    // n_j = a_j·px + (b_j·py + c_j), as RasterTriangle::barycentrics.
    // (No closures here: they would not inherit the caller's target
    // features, and the lane operations would become calls.)
    let n_row = [
        F8::splat(planes[0].y) * py + F8::splat(planes[0].z),
        F8::splat(planes[1].y) * py + F8::splat(planes[1].z),
        F8::splat(planes[2].y) * py + F8::splat(planes[2].z),
    ];
    let c = shader.shade(&lane_barycentrics(planes, &n_row, px));
    F8::store_colours_at(rgb8_lanes(c, gamma, S::CLAMPED), at, n, colours);
}

/// [`RasterTriangle::barycentrics`] on the lanes' pixels, whose
/// `b_j·py + c_j` parts are `n_row`.
#[inline(always)]
fn lane_barycentrics<B: Backend>(planes: &[Vec3; 3], n_row: &[F8<B>; 3], px: F8<B>) -> [F8<B>; 3] {
    let n = [
        F8::splat(planes[0].x) * px + n_row[0],
        F8::splat(planes[1].x) * px + n_row[1],
        F8::splat(planes[2].x) * px + n_row[2],
    ];
    let sum = n[0] + n[1] + n[2];
    let r = sum.recip();
    let ok = sum.ne(F8::splat(0.0));
    [
        F8::select(ok, n[0] * r, F8::splat(1.0)),
        F8::select(ok, n[1] * r, F8::splat(0.0)),
        F8::select(ok, n[2] * r, F8::splat(0.0)),
    ]
}

#[cfg(test)]
mod tests {
    use super::super::clip::ClipVertex;
    use super::super::setup::{setup_triangle, snap, SUB, SUB_BITS};
    use super::super::spans::{floor_div, row_span, span_reciprocals};
    use super::*;

    fn cv(x: f32, y: f32) -> ClipVertex {
        // w = 1: clip coordinates are NDC.
        ClipVertex {
            x,
            y,
            w: 1.0,
            bary: Vec3::ZERO,
        }
    }

    /// Rasterises triangles into a full-image band and counts coverage.
    fn coverage(tris: &[[ClipVertex; 3]], w: u32, h: u32) -> Vec<u32> {
        let mut raster = Vec::new();
        for (i, t) in tris.iter().enumerate() {
            setup_triangle(t, i as u32, w, h, &mut raster);
        }
        let mut count = vec![0u32; (w * h) as usize];
        for (k, rt) in raster.iter().enumerate() {
            let mut depth = vec![0.0f32; (w * h) as usize];
            let mut ids = vec![NO_TRIANGLE; (w * h) as usize];
            rasterize_into_band(rt, k as u32, w, 0, h, &mut depth, &mut ids);
            for (c, &id) in count.iter_mut().zip(&ids) {
                *c += (id != NO_TRIANGLE) as u32;
            }
        }
        count
    }

    #[test]
    fn pixel_centres_on_shared_edges_belong_to_exactly_one_triangle() {
        // An 8×8 image; NDC ±1 maps to pixel 0..8, so NDC step 0.25 = 1 px and
        // the square's corners lie exactly on pixel centres (x.5).
        let p = |px: f32, py: f32| cv(px / 4.0 - 1.0, 1.0 - py / 4.0);
        let (a, b, c, d) = (p(1.5, 1.5), p(6.5, 1.5), p(6.5, 6.5), p(1.5, 6.5));
        // Counter-clockwise on screen as seen by the camera (y up in NDC).
        let tris = [[a, d, c], [a, c, b]];
        let count = coverage(&tris, 8, 8);
        for j in 0..8 {
            for i in 0..8 {
                let (x, y) = (i as f32 + 0.5, j as f32 + 0.5);
                let inside_closed = (1.5..=6.5).contains(&x) && (1.5..=6.5).contains(&y);
                let n = count[(j * 8 + i) as usize];
                // Interior and the diagonal: exactly once. The outer boundary
                // follows the top-left rule: top and left edges in, others out.
                let want = if inside_closed && x < 6.5 && y < 6.5 {
                    1
                } else {
                    0
                };
                assert_eq!(n, want, "pixel ({i}, {j}) covered {n} times");
            }
        }
    }

    #[test]
    fn floor_div_is_exact_floor_division() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        // Edge values reach about (8192·256)² · 2; steps are multiples of 256.
        let limit = 1i64 << 44;
        let mut cases = vec![(0, 256), (-1, 256), (255, 256), (256, 256), (-256, 256)];
        for _ in 0..200_000 {
            let s = ((rnd() % (1 << 22)) as i64 + 1) << SUB_BITS;
            let e = (rnd() % (2 * limit as u64)) as i64 - limit;
            // Also values right at and next to multiples of s.
            let m = e - e.rem_euclid(s);
            cases.extend([(e, s), (m, s), (m - 1, s), (m + 1, s)]);
        }
        for (e, s) in cases {
            let inv = 1.0 / s as f64;
            assert_eq!(floor_div(e, s, inv), e.div_euclid(s), "{e} / {s}");
        }
    }

    #[test]
    fn span_walker_steps_exactly_as_row_span_solves() {
        let mut seed = 0x5851_f42d_4c95_7f2du64;
        let mut rnd = move |n: u64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed % n
        };
        for _ in 0..20_000 {
            // Edge functions of random triangles in 1/256 px, as Edges::at
            // sets them up: values up to ~2^40, steps multiples of 256.
            let mut e = [0i64; 3];
            let mut step_x = [0i64; 3];
            let mut step_y = [0i64; 3];
            for k in 0..3 {
                let pick = |r: u64| r as i64 - (1 << 20);
                step_x[k] = if rnd(8) == 0 {
                    0
                } else {
                    pick(rnd(1 << 21)) << SUB_BITS
                };
                step_y[k] = if rnd(8) == 0 {
                    0
                } else {
                    pick(rnd(1 << 21)) << SUB_BITS
                };
                e[k] = rnd(1 << 41) as i64 - (1 << 40);
            }
            let (x_start, x_end) = (rnd(5000) as u32, 0);
            let x_end = x_start + x_end + rnd(3000) as u32;
            let inv = span_reciprocals(&step_x);
            let mut walker = SpanWalker::new(&e, &step_x, &step_y);
            // Rows in runs of several lengths, as the scan converter asks.
            let mut rows_left = 40;
            while rows_left > 0 {
                let count = (1 + rnd(SPAN_ROWS as u64) as usize).min(rows_left);
                let mut spans = [(0i64, 0i64); SPAN_ROWS];
                walker.rows((x_end - x_start) as i64, &mut spans[..count]);
                for &(lo, hi) in &spans[..count] {
                    let want = row_span(&e, &step_x, &inv, x_start, x_end);
                    let got = (x_start as i64 + lo, x_start as i64 + hi);
                    let empty = |(lo, hi): (i64, i64)| lo > hi;
                    let want = (want.0 as i64, want.1 as i64);
                    assert!(
                        got == want || (empty(got) && empty(want)),
                        "{e:?} {step_x:?}: {got:?} against {want:?}"
                    );
                    for k in 0..3 {
                        e[k] += step_y[k];
                    }
                }
                rows_left -= count;
            }
        }
    }

    #[test]
    fn snapping_rounds_half_away_from_zero_like_f32_round() {
        let mut seed = 0x1234_5678u32;
        let mut xs = vec![
            0.0,
            -0.0,
            0.5 / SUB,
            -0.5 / SUB,
            1.5 / SUB,
            -2.5 / SUB,
            8191.998,
        ];
        xs.extend([f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30]);
        xs.push(f32::from_bits((0.5f32 / SUB).to_bits() - 1));
        for _ in 0..100_000 {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            xs.push(f32::from_bits(seed) % 20_000.0);
        }
        for x in xs {
            assert_eq!(snap(x), (x * SUB).round() as i64, "{x:e}");
        }
    }

    #[test]
    fn back_faces_are_culled() {
        let p = |px: f32, py: f32| cv(px / 4.0 - 1.0, 1.0 - py / 4.0);
        let count = coverage(&[[p(1.0, 1.0), p(6.0, 1.0), p(6.0, 6.0)]], 8, 8);
        assert!(count.iter().all(|&c| c == 0));
    }

    /// Marks every pixel it is asked to shade with its triangle: red 255,
    /// green the triangle's index.
    struct Mark(u32);
    impl LaneShader for Mark {
        const NEEDS_BARY: bool = false;
        fn shade<B: crate::lanes::Backend>(&self, _: &[F8<B>; 3]) -> crate::lanes::V8<B> {
            crate::lanes::V8::splat(Vec3::new(1.0, self.0 as f32 / 255.0, 0.0))
        }
    }

    #[test]
    fn span_rasteriser_covers_exactly_what_the_edge_test_covers() {
        // Random triangles, many sliver and off-screen ones, into bands of
        // several heights: the visible ids must agree pixel for pixel.
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f32 / (1u64 << 53) as f32
        };
        let (w, h) = (37u32, 29u32);
        for _ in 0..400 {
            let mut tris = Vec::new();
            for _ in 0..4 {
                let v = [0, 1, 2].map(|_| {
                    let mut c = cv(rnd() * 3.0 - 1.5, rnd() * 3.0 - 1.5);
                    c.w = 0.5 + rnd() * 2.0;
                    c.x *= c.w;
                    c.y *= c.w;
                    c
                });
                tris.push(v);
            }
            let mut raster = Vec::new();
            for (i, t) in tris.iter().enumerate() {
                setup_triangle(t, i as u32, w, h, &mut raster);
            }
            let n = (w * h) as usize;
            let (mut d1, mut i1) = (vec![0.0f32; n], vec![NO_TRIANGLE; n]);
            let mut d2 = vec![0.0f32; n];
            let mut colours = vec![0u32; n];
            for (k, rt) in raster.iter().enumerate() {
                rasterize_into_band(rt, k as u32, w, 0, h, &mut d1, &mut i1);
                for y0 in (0..h).step_by(5) {
                    let rows = 5.min(h - y0);
                    let r = (y0 * w) as usize..((y0 + rows) * w) as usize;
                    // A band's depth and colours with their padding.
                    let mut band = d2[r.clone()].to_vec();
                    band.extend([0.0; crate::lanes::MAX_LANES]);
                    let mut band_colours = colours[r.clone()].to_vec();
                    band_colours.extend([0; crate::lanes::MAX_LANES]);
                    draw_into_band::<crate::lanes::Native, _>(
                        rt,
                        &Mark(k as u32),
                        w,
                        y0,
                        rows,
                        &mut band,
                        &mut band_colours,
                        false,
                    );
                    d2[r.clone()].copy_from_slice(&band[..r.len()]);
                    colours[r.clone()].copy_from_slice(&band_colours[..r.len()]);
                }
            }
            // The same triangle at every pixel.
            for (k, &id) in i1.iter().enumerate() {
                let drawn = colours[k] & 0xff == 255;
                assert_eq!(drawn, id != NO_TRIANGLE);
                if drawn {
                    assert_eq!(colours[k] >> 8 & 0xff, id, "pixel {k}");
                }
            }
            // Resolved: the marked colour where drawn, black elsewhere.
            let mut rgb = vec![7u8; 3 * n];
            crate::lanes::Native::resolve(&d2, &colours, &mut rgb);
            for (k, &id) in i1.iter().enumerate() {
                let want = if id != NO_TRIANGLE {
                    [255, id as u8, 0]
                } else {
                    [0, 0, 0]
                };
                assert_eq!(rgb[3 * k..3 * k + 3], want);
            }
        }
    }
}
