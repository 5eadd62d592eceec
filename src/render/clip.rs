//! Clipping in clip space (docs/MODELS.md#camera: geometry behind the camera or closer than
//! the near plane is clipped, never drawn mirrored).
//!
//! A clip-space vertex is (x, y, w) with x = x_cam / (t·aspect), y = y_cam / t
//! and w = z_cam, so NDC = (x / w, y / w). Triangles are clipped against the
//! near plane w ≥ NEAR and a guard band |x|, |y| ≤ GUARD·w that keeps screen
//! coordinates small enough for exact fixed-point edge functions. Each clipped
//! vertex carries its barycentric coordinates in the original triangle, so
//! attributes are always interpolated from the original vertices.

use glam::Vec3;

use super::camera::NEAR;

/// The guard band, in NDC units: triangles are clipped to |ndc| ≤ GUARD.
pub const GUARD: f32 = 2.0;

/// A clip-space vertex with its barycentric coordinates in the original
/// triangle: six `f32` in this order (`repr(C)`: the AVX2 setup loads x,
/// y and w together).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub struct ClipVertex {
    /// Clip-space x.
    pub x: f32,
    /// Clip-space y.
    pub y: f32,
    /// Clip-space w (camera depth).
    pub w: f32,
    /// Barycentric coordinates in the original triangle.
    pub bary: Vec3,
}

/// The most vertices a triangle clipped by five planes can have.
pub const MAX_CLIPPED: usize = 8;

/// A clipped polygon, stored inline (no allocation).
#[derive(Debug, Clone, Copy)]
pub struct ClippedPolygon {
    /// The vertices; only the first `len` are valid.
    pub v: [ClipVertex; MAX_CLIPPED],
    /// Number of valid vertices (0 when fully clipped away).
    pub len: usize,
}

#[inline]
fn plane_distance(plane: usize, v: &ClipVertex) -> f32 {
    match plane {
        0 => v.w - NEAR,
        1 => GUARD * v.w - v.x,
        2 => GUARD * v.w + v.x,
        3 => GUARD * v.w - v.y,
        _ => GUARD * v.w + v.y,
    }
}

/// Whether all three vertices are inside every clipping plane (the common case).
#[inline]
pub fn inside_all(t: &[ClipVertex; 3]) -> bool {
    t.iter()
        .all(|v| (0..5).all(|p| plane_distance(p, v) >= 0.0))
}

/// Whether the triangle lies entirely outside the view frustum (|ndc| ≤ 1,
/// w ≥ NEAR) on the outside of one plane, so it can be dropped unclipped.
#[inline]
pub fn outside_frustum(t: &[ClipVertex; 3]) -> bool {
    let all = |f: fn(&ClipVertex) -> bool| f(&t[0]) && f(&t[1]) && f(&t[2]);
    all(|v| v.w < NEAR)
        || all(|v| v.x > v.w)
        || all(|v| v.x < -v.w)
        || all(|v| v.y > v.w)
        || all(|v| v.y < -v.w)
}

/// Clips a triangle against the near plane and the guard band
/// (Sutherland–Hodgman); the result is a convex polygon of up to 8 vertices.
pub fn clip_triangle(t: &[ClipVertex; 3]) -> ClippedPolygon {
    let mut a = ClippedPolygon {
        v: [t[0]; MAX_CLIPPED],
        len: 3,
    };
    a.v[..3].copy_from_slice(t);
    let mut b = ClippedPolygon {
        v: [t[0]; MAX_CLIPPED],
        len: 0,
    };
    for plane in 0..5 {
        b.len = 0;
        for i in 0..a.len {
            let p = a.v[i];
            let q = a.v[(i + 1) % a.len];
            let dp = plane_distance(plane, &p);
            let dq = plane_distance(plane, &q);
            if dp >= 0.0 {
                push(&mut b, p);
            }
            if (dp >= 0.0) != (dq >= 0.0) {
                let s = dp / (dp - dq);
                push(&mut b, lerp(&p, &q, s));
            }
        }
        std::mem::swap(&mut a, &mut b);
        if a.len < 3 {
            a.len = 0;
            break;
        }
    }
    a
}

#[inline]
fn push(poly: &mut ClippedPolygon, v: ClipVertex) {
    if poly.len < MAX_CLIPPED {
        poly.v[poly.len] = v;
        poly.len += 1;
    }
}

#[inline]
fn lerp(p: &ClipVertex, q: &ClipVertex, s: f32) -> ClipVertex {
    ClipVertex {
        x: p.x + (q.x - p.x) * s,
        y: p.y + (q.y - p.y) * s,
        w: p.w + (q.w - p.w) * s,
        bary: p.bary + (q.bary - p.bary) * s,
    }
}
