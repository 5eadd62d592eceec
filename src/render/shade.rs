//! The fragment stage: one function per shading model (SPEC §4), from a
//! pixel's perspective-correct barycentrics to its colour.

use glam::Vec3;

use super::prepare::{Geometry, Lighting, Triangle};
use crate::lighting::{shade_traced, Trace};

/// What the shading stage knows about one pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fragment {
    /// The original triangle.
    pub triangle: Triangle,
    /// Index of that triangle in [`Geometry::triangles`].
    pub triangle_index: u32,
    /// Perspective-correct barycentric coordinates in the triangle.
    pub bary: Vec3,
}

impl Fragment {
    /// The world position interpolated from the triangle's vertices.
    #[inline]
    pub fn position(&self, g: &Geometry) -> Vec3 {
        let [a, b, c] = self.triangle.v;
        g.positions[a as usize] * self.bary.x
            + g.positions[b as usize] * self.bary.y
            + g.positions[c as usize] * self.bary.z
    }

    /// The interpolated vertex normal, renormalised (zero if it vanishes).
    #[inline]
    pub fn phong_normal(&self, g: &Geometry) -> Vec3 {
        let [a, b, c] = self.triangle.v;
        (g.normals[a as usize] * self.bary.x
            + g.normals[b as usize] * self.bary.y
            + g.normals[c as usize] * self.bary.z)
            .normalize_or_zero()
    }
}

/// Flat shading (SPEC §4): the polygon's colour, lit once at its centroid
/// with its surface normal.
#[inline]
pub fn flat_fragment(f: &Fragment, l: &Lighting) -> Vec3 {
    l.polygon_colours[f.triangle.polygon as usize]
}

/// Gouraud shading (SPEC §4): the clamped vertex colours interpolated
/// perspective-correctly.
#[inline]
pub fn gouraud_fragment(f: &Fragment, l: &Lighting) -> Vec3 {
    let [a, b, c] = f.triangle.v;
    let vc = &l.vertex_colours;
    vc[a as usize] * f.bary.x + vc[b as usize] * f.bary.y + vc[c as usize] * f.bary.z
}

/// Phong shading (SPEC §4): position and vertex normal interpolated
/// perspective-correctly, the normal renormalised, the lighting model
/// evaluated at the pixel.
#[inline]
pub fn phong_fragment<T: Trace>(f: &Fragment, g: &Geometry, l: &Lighting, trace: &mut T) -> Vec3 {
    let p = f.position(g);
    let n = f.phong_normal(g);
    let m = &g.surfaces[f.triangle.surface as usize].material;
    shade_traced(l.model, m, &l.lights, l.eye, p, n, trace)
}

/// A colour in 0..1 to 8-bit output (SPEC §1): clamped, optionally sRGB
/// encoded, times 255, rounded.
#[inline]
pub fn to_rgb8(c: Vec3, gamma: bool) -> [u8; 3] {
    let c = c.clamp(Vec3::ZERO, Vec3::ONE);
    let c = if gamma {
        Vec3::new(srgb(c.x), srgb(c.y), srgb(c.z))
    } else {
        c
    };
    [
        (c.x * 255.0).round() as u8,
        (c.y * 255.0).round() as u8,
        (c.z * 255.0).round() as u8,
    ]
}

/// The sRGB transfer curve (IEC 61966-2-1), linear 0..1 to encoded 0..1.
#[inline]
pub fn srgb(x: f32) -> f32 {
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    }
}
