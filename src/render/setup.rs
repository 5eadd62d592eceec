//! Triangle setup: each clipped triangle projected to pixel coordinates,
//! back faces culled, the vertices snapped to a 1/256-pixel grid, and
//! precomputed:
//! - three integer edge functions, exact, with the top-left fill rule (docs/MODELS.md#camera);
//! - the plane of 1/w (depth, larger is nearer) over the screen;
//! - the planes of the perspective-correct barycentric numerators of the
//!   ORIGINAL triangle, so the shading stage recovers exact attributes even
//!   for clipped pieces.

use glam::Vec3;

use super::clip::{clip_triangle, inside_all, outside_frustum, ClipVertex};
use super::prepare::Triangle;
use super::spans::Edges;
use crate::lanes::recip;

/// Sub-pixel precision: vertices snap to 1/2^SUB_BITS of a pixel.
pub const SUB_BITS: u32 = 8;
pub(super) const SUB: f32 = (1 << SUB_BITS) as f32;
pub(super) const HALF: i64 = 1 << (SUB_BITS - 1);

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
/// triangle that needs clipping goes to `setup_clipped`.)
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
pub(super) fn snap(x: f32) -> i64 {
    let t = (x * SUB) as f64;
    (t + 0.5f64.copysign(t)) as i64
}
