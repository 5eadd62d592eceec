//! Triangle setup and scan conversion into a visibility buffer.
//!
//! Setup projects each clipped triangle to pixel coordinates, culls back
//! faces, snaps the vertices to a 1/256-pixel grid and precomputes:
//! - three integer edge functions, exact, with the top-left fill rule (SPEC §2);
//! - the plane of 1/w (depth, larger is nearer) over the screen;
//! - the planes of the perspective-correct barycentric numerators of the
//!   ORIGINAL triangle, so the shading stage recovers exact attributes even
//!   for clipped pieces.
//!
//! Scan conversion works on horizontal bands of the image, one band per task,
//! so threads never share a pixel.

use glam::Vec3;

use super::clip::{clip_triangle, inside_all, outside_frustum, ClipVertex};

/// Sub-pixel precision: vertices snap to 1/2^SUB_BITS of a pixel.
pub const SUB_BITS: u32 = 8;
const SUB: f32 = (1 << SUB_BITS) as f32;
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
    /// at continuous pixel position (px, py).
    #[inline]
    pub fn barycentrics(&self, px: f32, py: f32) -> Vec3 {
        let p = Vec3::new(px, py, 1.0);
        let n = Vec3::new(
            self.bary[0].dot(p),
            self.bary[1].dot(p),
            self.bary[2].dot(p),
        );
        let sum = n.x + n.y + n.z;
        if sum != 0.0 {
            n / sum
        } else {
            Vec3::new(1.0, 0.0, 0.0)
        }
    }

    /// 1/w at continuous pixel position (px, py).
    #[inline]
    pub fn inv_w(&self, px: f32, py: f32) -> f32 {
        self.depth[0] * px + self.depth[1] * py + self.depth[2]
    }
}

/// Projects a triangle's clip-space vertices, clips, culls and sets it up,
/// appending zero or more raster triangles to `out`.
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

fn setup_piece(
    v: &[ClipVertex; 3],
    triangle: u32,
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) {
    let (w, h) = (width as f32, height as f32);
    // Pixel coordinates (SPEC §2): column (ndc.x + 1)/2·W, row (1 − ndc.y)/2·H.
    let mut sx = [0.0f32; 3];
    let mut sy = [0.0f32; 3];
    let mut inv_w = [0.0f32; 3];
    for k in 0..3 {
        inv_w[k] = 1.0 / v[k].w;
        sx[k] = (v[k].x * inv_w[k] + 1.0) * 0.5 * w;
        sy[k] = (1.0 - v[k].y * inv_w[k]) * 0.5 * h;
    }
    let mut fx = sx.map(|x| (x * SUB).round() as i64);
    let mut fy = sy.map(|y| (y * SUB).round() as i64);
    let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fy[1] - fy[0]) * (fx[2] - fx[0]);
    // Counter-clockwise seen from outside appears with negative area in
    // y-down pixel coordinates: keep those (front faces), drop the rest.
    if area >= 0 {
        return;
    }
    // Reorder to positive area so the interior is where every edge function > 0.
    fx.swap(1, 2);
    fy.swap(1, 2);
    let sx = [sx[0], sx[2], sx[1]];
    let sy = [sy[0], sy[2], sy[1]];
    let inv_w = [inv_w[0], inv_w[2], inv_w[1]];
    let bary_in = [v[0].bary, v[2].bary, v[1].bary];

    // Pixel i's centre is i + 1/2: the pixels whose centres lie in [lo, hi]
    // are ceil(lo − 1/2) ..= floor(hi − 1/2) (>> floors, also below zero).
    let first = |lo: i64| (lo - HALF + (1 << SUB_BITS) - 1) >> SUB_BITS;
    let last = |hi: i64| (hi - HALF) >> SUB_BITS;
    let min_x = first(fx.iter().copied().min().unwrap_or(0)).max(0);
    let max_x = last(fx.iter().copied().max().unwrap_or(0)).min(width as i64 - 1);
    let min_y = first(fy.iter().copied().min().unwrap_or(0)).max(0);
    let max_y = last(fy.iter().copied().max().unwrap_or(0)).min(height as i64 - 1);
    if min_x > max_x || min_y > max_y {
        return;
    }

    // Screen-space barycentric planes λ_k(x, y) = a_k x + b_k y + c_k (float).
    let area_f = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0]);
    if area_f == 0.0 || !area_f.is_finite() {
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
        min_x: min_x as u32,
        max_x: max_x as u32,
        min_y: min_y as u32,
        max_y: max_y as u32,
        depth: depth_plane.to_array(),
        bary,
        triangle,
    });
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
    let y_start = tri.min_y.max(y0);
    let y_end = tri.max_y.min(y0 + rows - 1);
    if y_start > y_end {
        return;
    }
    let (x_start, x_end) = (tri.min_x, tri.max_x);
    // Edge k runs from vertex k to vertex k+1: E(p) = dx·(p.y − a.y) − dy·(p.x − a.x).
    let mut e_row = [0i64; 3];
    let mut step_x = [0i64; 3];
    let mut step_y = [0i64; 3];
    let px0 = ((x_start as i64) << SUB_BITS) + HALF;
    let py0 = ((y_start as i64) << SUB_BITS) + HALF;
    for k in 0..3 {
        let (ax, ay) = (tri.fx[k], tri.fy[k]);
        let (bx, by) = (tri.fx[(k + 1) % 3], tri.fy[(k + 1) % 3]);
        let (dx, dy) = (bx - ax, by - ay);
        // Top-left rule: a pixel centre exactly on an edge is inside only if
        // the edge is a left edge (dy < 0) or a top edge (dy = 0, dx > 0).
        let bias = if dy < 0 || (dy == 0 && dx > 0) { 0 } else { -1 };
        e_row[k] = dx * (py0 - ay) - dy * (px0 - ax) + bias;
        step_x[k] = -dy << SUB_BITS;
        step_y[k] = dx << SUB_BITS;
    }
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
    fn back_faces_are_culled() {
        let p = |px: f32, py: f32| cv(px / 4.0 - 1.0, 1.0 - py / 4.0);
        let count = coverage(&[[p(1.0, 1.0), p(6.0, 1.0), p(6.0, 6.0)]], 8, 8);
        assert!(count.iter().all(|&c| c == 0));
    }
}
