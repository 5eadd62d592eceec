//! Triangle setup and scan conversion into a visibility buffer.
//!
//! Setup projects each clipped triangle to pixel coordinates, culls back
//! faces, snaps the vertices to a 1/256-pixel grid and precomputes:
//! - three integer edge functions, exact, with the top-left fill rule (docs/MODELS.md#camera);
//! - the plane of 1/w (depth, larger is nearer) over the screen;
//! - the planes of the perspective-correct barycentric numerators of the
//!   ORIGINAL triangle, so the shading stage recovers exact attributes even
//!   for clipped pieces.
//!
//! Scan conversion works on horizontal bands of the image, one band per task,
//! so threads never share a pixel.

use glam::Vec3;

use super::clip::{clip_triangle, inside_all, outside_frustum, ClipVertex};
use super::prepare::Triangle;
use super::shade::{rgb8_lanes, LaneShader};
use crate::lanes::{recip, store_block, Backend, BlockOut, F8, M8};

/// Sub-pixel precision: vertices snap to 1/2^SUB_BITS of a pixel.
pub const SUB_BITS: u32 = 8;
pub(super) const SUB: f32 = (1 << SUB_BITS) as f32;
const HALF: i64 = 1 << (SUB_BITS - 1);

/// A triangle ready for scan conversion and shading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RasterTriangle {
    /// Vertices in fixed-point pixel coordinates (x, y), interior on the
    /// positive side of every edge function.
    pub fx: [i64; 3],
    /// See `fx`.
    pub fy: [i64; 3],
    /// Inclusive pixel bounding box, clamped to the image.
    pub min_x: u32,
    /// See `min_x`.
    pub max_x: u32,
    /// See `min_x`.
    pub min_y: u32,
    /// See `min_x`.
    pub max_y: u32,
    /// 1/w at pixel (x, y) is `depth[0]·x + depth[1]·y + depth[2]`.
    pub depth: [f32; 3],
    /// Numerators of the original triangle's perspective-correct
    /// barycentrics: b_j = n_j(x, y) / Σ n_k(x, y), n_j = `bary[j]`·(x, y, 1).
    pub bary: [Vec3; 3],
    /// Index of the original triangle.
    pub triangle: u32,
}

impl RasterTriangle {
    /// Perspective-correct barycentric coordinates of the original triangle
    /// at continuous pixel position (px, py):
    /// n_j = a_j·px + (b_j·py + c_j), b = n / Σn (the scan converter's
    /// lane version computes the same bits).
    #[inline]
    pub fn barycentrics(&self, px: f32, py: f32) -> Vec3 {
        let n = self
            .bary
            .map(|plane| plane.x * px + (plane.y * py + plane.z));
        let sum = n[0] + n[1] + n[2];
        if sum != 0.0 {
            let r = recip(sum);
            Vec3::new(n[0] * r, n[1] * r, n[2] * r)
        } else {
            Vec3::X
        }
    }

    /// 1/w at continuous pixel position (px, py).
    #[inline]
    pub fn inv_w(&self, px: f32, py: f32) -> f32 {
        self.depth[0] * px + self.depth[1] * py + self.depth[2]
    }

    /// Whether the scan converter covers pixel (x, y): inside the bounding
    /// box and on the inner side of all three edges (top-left rule).
    #[inline]
    pub fn covers(&self, x: u32, y: u32) -> bool {
        (self.min_x..=self.max_x).contains(&x)
            && (self.min_y..=self.max_y).contains(&y)
            && Edges::at(self, x, y).e_row.iter().all(|&e| e >= 0)
    }

    /// The depth (1/w) the scan converter tests and stores at pixel (x, y),
    /// bit for bit: a·(x + ½) + (b·(y + ½) + c).
    #[inline]
    pub fn pixel_depth(&self, x: u32, y: u32) -> f32 {
        let [da, db, dc] = self.depth;
        da * (x as f32 + 0.5) + (db * (y as f32 + 0.5) + dc)
    }
}

/// Projects a triangle's clip-space vertices, clips, culls and sets it up,
/// appending zero or more raster triangles to `out`.
/// (Inlined into the setup loop, so the vertices stay in registers; a
/// triangle that needs clipping goes to [`setup_clipped`].)
#[inline(always)]
pub fn setup_triangle(
    verts: &[ClipVertex; 3],
    triangle: u32,
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) {
    if outside_frustum(verts) {
        return;
    }
    if inside_all(verts) {
        setup_piece(verts, triangle, width, height, out);
        return;
    }
    setup_clipped(verts, triangle, width, height, out);
}

/// Triangle `tri`'s clip-space vertices (from the frame's `clip`), each
/// carrying its barycentric coordinates in the triangle: what
/// [`setup_triangle`] sets up.
#[inline(always)]
pub(super) fn vertices_of(tri: &Triangle, clip: &[ClipVertex]) -> [ClipVertex; 3] {
    let [a, b, c] = tri.v.map(|i| clip[i as usize]);
    [
        ClipVertex { bary: Vec3::X, ..a },
        ClipVertex { bary: Vec3::Y, ..b },
        ClipVertex { bary: Vec3::Z, ..c },
    ]
}

/// [`setup_triangle`] of a triangle that crosses a clipping plane: each
/// piece of its clipped polygon (a fan) set up in turn.
#[inline(never)]
pub(super) fn setup_clipped(
    verts: &[ClipVertex; 3],
    triangle: u32,
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) {
    let poly = clip_triangle(verts);
    for k in 1..poly.len.saturating_sub(1) {
        setup_piece(
            &[poly.v[0], poly.v[k], poly.v[k + 1]],
            triangle,
            width,
            height,
            out,
        );
    }
}

#[inline(always)]
fn setup_piece(
    v: &[ClipVertex; 3],
    triangle: u32,
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) {
    let (w, h) = (width as f32, height as f32);
    // Pixel coordinates (docs/MODELS.md#camera): column (ndc.x + 1)/2·W, row (1 − ndc.y)/2·H.
    let mut sx = [0.0f32; 3];
    let mut sy = [0.0f32; 3];
    let mut inv_w = [0.0f32; 3];
    for k in 0..3 {
        inv_w[k] = 1.0 / v[k].w;
        sx[k] = (v[k].x * inv_w[k] + 1.0) * 0.5 * w;
        sy[k] = (1.0 - v[k].y * inv_w[k]) * 0.5 * h;
    }
    let fx = [snap(sx[0]), snap(sx[1]), snap(sx[2])];
    let fy = [snap(sy[0]), snap(sy[1]), snap(sy[2])];
    let Some((fx, fy, [min_x, max_x, min_y, max_y])) = front_face_box(fx, fy, width, height) else {
        return;
    };
    // The same reordering as front_face_box's.
    let sx = [sx[0], sx[2], sx[1]];
    let sy = [sy[0], sy[2], sy[1]];
    let inv_w = [inv_w[0], inv_w[2], inv_w[1]];
    let bary_in = [v[0].bary, v[2].bary, v[1].bary];

    // Screen-space barycentric planes λ_k(x, y) = a_k x + b_k y + c_k (float).
    let area_f = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0]);
    if !drawable_area(area_f) {
        return;
    }
    let mut lambda = [Vec3::ZERO; 3];
    #[allow(clippy::needless_range_loop)]
    for k in 0..3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        // λ_k = cross(s_j − s_i, p − s_i) / area.
        let ex = sx[j] - sx[i];
        let ey = sy[j] - sy[i];
        lambda[k] = Vec3::new(-ey, ex, ey * sx[i] - ex * sy[i]) / area_f;
    }
    let depth_plane = lambda[0] * inv_w[0] + lambda[1] * inv_w[1] + lambda[2] * inv_w[2];
    // n_j = Σ_k B_k[j] · (1/w_k) · λ_k.
    let mut bary = [Vec3::ZERO; 3];
    for (j, b) in bary.iter_mut().enumerate() {
        *b = lambda[0] * (bary_in[0][j] * inv_w[0])
            + lambda[1] * (bary_in[1][j] * inv_w[1])
            + lambda[2] * (bary_in[2][j] * inv_w[2]);
    }
    out.push(RasterTriangle {
        fx,
        fy,
        min_x,
        max_x,
        min_y,
        max_y,
        depth: depth_plane.to_array(),
        bary,
        triangle,
    });
}

/// The integer half of [`setup_piece`]: a triangle's snapped vertices
/// reordered to positive area (vertices 1 and 2 swapped), so the interior
/// is where every edge function is positive, and its inclusive pixel
/// bounding box `[min_x, max_x, min_y, max_y]` clamped to the image; `None`
/// for a back face or a degenerate one, or a box with no pixel centre in
/// the image.
#[inline(always)]
pub(super) fn front_face_box(
    mut fx: [i64; 3],
    mut fy: [i64; 3],
    width: u32,
    height: u32,
) -> Option<([i64; 3], [i64; 3], [u32; 4])> {
    let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fy[1] - fy[0]) * (fx[2] - fx[0]);
    // Counter-clockwise seen from outside appears with negative area in
    // y-down pixel coordinates: keep those (front faces), drop the rest.
    if area >= 0 {
        return None;
    }
    fx.swap(1, 2);
    fy.swap(1, 2);
    // Pixel i's centre is i + 1/2: the pixels whose centres lie in [lo, hi]
    // are ceil(lo − 1/2) ..= floor(hi − 1/2) (>> floors, also below zero).
    let first = |lo: i64| (lo - HALF + (1 << SUB_BITS) - 1) >> SUB_BITS;
    let last = |hi: i64| (hi - HALF) >> SUB_BITS;
    let min_x = first(fx.iter().copied().min().unwrap_or(0)).max(0);
    let max_x = last(fx.iter().copied().max().unwrap_or(0)).min(width as i64 - 1);
    let min_y = first(fy.iter().copied().min().unwrap_or(0)).max(0);
    let max_y = last(fy.iter().copied().max().unwrap_or(0)).min(height as i64 - 1);
    if min_x > max_x || min_y > max_y {
        return None;
    }
    Some((fx, fy, [min_x, max_x, min_y, max_y].map(|b| b as u32)))
}

/// Whether a triangle of screen area `area_f` (pixels², either sign) has
/// barycentric planes: its area is neither zero nor infinite nor NaN.
#[inline(always)]
pub(super) fn drawable_area(area_f: f32) -> bool {
    area_f != 0.0 && area_f.is_finite()
}

/// A pixel coordinate in sub-pixel fixed point: `(x·SUB).round() as i64`
/// (half away from zero), without the library call `f32::round` becomes on
/// the x86-64 baseline: in f64, x·SUB ± 1/2 is exact and truncates to it.
#[inline(always)]
fn snap(x: f32) -> i64 {
    let t = (x * SUB) as f64;
    (t + 0.5f64.copysign(t)) as i64
}

/// Rows whose runs of covered pixels [`draw_into_band`] finds in one go.
const SPAN_ROWS: usize = 32;

/// A triangle's three edge functions at a pixel centre and their steps.
struct Edges {
    /// E_k at the pixel centre the edges were set up at.
    e_row: [i64; 3],
    /// E_k's change one pixel to the right.
    step_x: [i64; 3],
    /// E_k's change one pixel down.
    step_y: [i64; 3],
}

impl Edges {
    /// The rows `y_start..=y_end` of the band `y0..y0 + rows` that `tri`'s
    /// bounding box covers, and its edges at (min_x, y_start); `None` when
    /// it misses the band.
    #[inline(always)]
    fn in_band(tri: &RasterTriangle, y0: u32, rows: u32) -> Option<(u32, u32, Edges)> {
        let y_start = tri.min_y.max(y0);
        let y_end = tri.max_y.min(y0 + rows - 1);
        (y_start <= y_end).then(|| (y_start, y_end, Edges::at(tri, tri.min_x, y_start)))
    }

    /// The edge functions of `tri` at the centre of pixel (x, y). Edge k runs
    /// from vertex k to vertex k+1: E(p) = dx·(p.y − a.y) − dy·(p.x − a.x),
    /// biased by the top-left rule (docs/MODELS.md#camera): a pixel centre exactly on an
    /// edge is inside only if the edge is a left edge (dy < 0) or a top edge
    /// (dy = 0, dx > 0).
    #[inline(always)]
    fn at(tri: &RasterTriangle, x: u32, y: u32) -> Edges {
        let mut e = Edges {
            e_row: [0; 3],
            step_x: [0; 3],
            step_y: [0; 3],
        };
        let px0 = ((x as i64) << SUB_BITS) + HALF;
        let py0 = ((y as i64) << SUB_BITS) + HALF;
        for k in 0..3 {
            let (ax, ay) = (tri.fx[k], tri.fy[k]);
            let (bx, by) = (tri.fx[(k + 1) % 3], tri.fy[(k + 1) % 3]);
            let (dx, dy) = (bx - ax, by - ay);
            let bias = if dy < 0 || (dy == 0 && dx > 0) { 0 } else { -1 };
            e.e_row[k] = dx * (py0 - ay) - dy * (px0 - ax) + bias;
            e.step_x[k] = -dy << SUB_BITS;
            e.step_y[k] = dx << SUB_BITS;
        }
        e
    }
}

/// Marks pixels not covered by any triangle in the id buffer.
pub const NO_TRIANGLE: u32 = u32::MAX;

/// Scan-converts `tri` (index `id`) into a band of the visibility buffer
/// covering image rows `y0..y0 + rows`. `depth` and `ids` hold the band's
/// pixels row-major, `width` per row. Keeps the nearest (largest 1/w).
#[inline]
pub fn rasterize_into_band(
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
/// [`rasterize_into_band`] (same coverage, same depth test) that also writes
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

/// The run of pixels [lo, hi] of a row inside all three edges: the x in
/// `x_start..=x_end` with `e[k] + step[k]·(x − x_start) ≥ 0` for every k,
/// where `e[k]` is edge k at pixel `x_start`. Empty when lo > hi.
/// `inv[k]` is 1/|step[k]| ([`span_reciprocals`]).
#[cfg_attr(not(test), allow(dead_code))] // the definition SpanWalker is tested against
#[inline(always)]
fn row_span(e: &[i64; 3], step: &[i64; 3], inv: &[f64; 3], x_start: u32, x_end: u32) -> (u32, u32) {
    let (mut lo, mut hi) = (0i64, (x_end - x_start) as i64);
    for k in 0..3 {
        let (e, s) = (e[k], step[k]);
        if s > 0 {
            // t ≥ −e / s: the smallest such integer is ceil(−e / s) = −floor(e / s).
            lo = lo.max(-floor_div(e, s, inv[k]));
        } else if s < 0 {
            // t ≤ e / −s.
            hi = hi.min(floor_div(e, -s, inv[k]));
        } else if e < 0 {
            return (1, 0);
        }
    }
    if lo > hi {
        return (1, 0);
    }
    (x_start + lo as u32, x_start + hi as u32)
}

/// [`row_span`] row after row without a division: for each edge with a
/// step along the row, the quotient q = ⌊e / |step|⌋ that bounds the run and
/// its remainder, advanced by the row step's own quotient and remainder
/// (exact integers, as a line-drawing loop steps); for an edge without one,
/// its value e itself, which must not be negative.
struct SpanWalker {
    /// Which bound each edge gives.
    side: [Side; 3],
    /// ⌊e / d⌋ for the current row (e for a [`Side::Flat`] edge).
    q: [i64; 3],
    /// e − q·d, in 0..d (0 for a flat edge).
    r: [i64; 3],
    /// ⌊step_y / d⌋ (step_y for a flat edge).
    dq: [i64; 3],
    /// step_y − dq·d, in 0..d (0 for a flat edge).
    dr: [i64; 3],
    /// d = |step_x| (`i64::MAX` for a flat edge: its remainder never carries).
    d: [i64; 3],
}

/// What an edge bounds in each row, by the sign of its step along the row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// step > 0: the run's first pixel.
    Left,
    /// step < 0: the run's last pixel.
    Right,
    /// step = 0: the whole row, in or out.
    Flat,
}

impl SpanWalker {
    /// The walker at the first row, whose edge values are `e`.
    #[inline(always)]
    fn new(e: &[i64; 3], step_x: &[i64; 3], step_y: &[i64; 3]) -> SpanWalker {
        let inv = span_reciprocals(step_x);
        let mut w = SpanWalker {
            side: [Side::Flat; 3],
            q: *e,
            r: [0; 3],
            dq: *step_y,
            dr: [0; 3],
            d: [i64::MAX; 3],
        };
        for k in 0..3 {
            if step_x[k] != 0 {
                let d = step_x[k].abs();
                w.side[k] = if step_x[k] > 0 {
                    Side::Left
                } else {
                    Side::Right
                };
                w.d[k] = d;
                w.q[k] = floor_div(e[k], d, inv[k]);
                w.r[k] = e[k] - w.q[k] * d;
                w.dq[k] = floor_div(step_y[k], d, inv[k]);
                w.dr[k] = step_y[k] - w.dq[k] * d;
            }
        }
        w
    }

    /// The runs of the next `spans.len()` rows from the current one (as
    /// [`row_span`], but as offsets from the row's first pixel `x_start`,
    /// in `0..=len`, and empty when lo > hi); then the walker is at the
    /// row after them. Edge by edge, each over all the rows: a loop holds
    /// one edge's state, in registers.
    #[inline(always)]
    fn rows(&mut self, len: i64, spans: &mut [(i64, i64)]) {
        spans.fill((0, len));
        for k in 0..3 {
            let (mut q, mut r) = (self.q[k], self.r[k]);
            let (dq, dr, d) = (self.dq[k], self.dr[k], self.d[k]);
            // One row down: r + dr carries into q when it reaches d. (A
            // select, not a multiply by the carry: r's chain from row to
            // row stays three single-cycle steps.)
            macro_rules! step {
                () => {{
                    r += dr;
                    let over = r - d;
                    let carry = over >= 0;
                    r = if carry { over } else { r };
                    q += dq + carry as i64;
                }};
            }
            match self.side[k] {
                // t ≥ −e / s: the smallest such integer is −⌊e / s⌋.
                Side::Left => {
                    for span in spans.iter_mut() {
                        span.0 = span.0.max(-q);
                        step!();
                    }
                }
                // t ≤ e / −s: ⌊e / −s⌋.
                Side::Right => {
                    for span in spans.iter_mut() {
                        span.1 = span.1.min(q);
                        step!();
                    }
                }
                // Out where e < 0: hi = −1 lies below every lo.
                Side::Flat => {
                    for span in spans.iter_mut() {
                        if q < 0 {
                            span.1 = -1;
                        }
                        q += dq;
                    }
                }
            }
            self.q[k] = q;
            self.r[k] = r;
        }
    }
}

/// 1/|step[k]| for [`row_span`] (0 where a step is 0).
#[inline(always)]
fn span_reciprocals(step: &[i64; 3]) -> [f64; 3] {
    let r = |s: i64| {
        if s != 0 {
            1.0 / s.unsigned_abs() as f64
        } else {
            0.0
        }
    };
    [r(step[0]), r(step[1]), r(step[2])]
}

/// ⌊e / s⌋ for s > 0, exactly, with `inv` = 1/s: the quotient estimated in
/// f64 (a multiply instead of a 64-bit division) and then corrected in
/// integers. Edge values stay far below 2^53, so the estimate is within 1
/// of the true quotient and one correction step makes it exact.
#[inline(always)]
fn floor_div(e: i64, s: i64, inv: f64) -> i64 {
    let a = e as f64 * inv;
    let mut q = a as i64;
    if q as f64 > a {
        q -= 1;
    }
    // The largest q with q·s ≤ e.
    if q * s > e {
        q -= 1;
    } else if (q + 1) * s <= e {
        q += 1;
    }
    q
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
