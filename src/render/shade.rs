//! The fragment stage: one shader per shading model (docs/MODELS.md#normals-and-shading), from a
//! pixel's perspective-correct barycentrics to its colour.
//!
//! Each model has two forms that compute the same bits:
//! - scalar functions ([`flat_fragment`], [`gouraud_fragment`],
//!   [`phong_fragment`]) for one [`Fragment`], used by `explain` and tests;
//! - lane shaders ([`FlatShader`], [`GouraudShader`], `PhongShader`) that
//!   the scan converter runs on a register of pixels at a time (eight
//!   neighbours, or sixteen gathered pixels of one triangle on AVX-512).

use glam::Vec3;

use super::channel::{quantity, QuantityFrame};
use super::prepare::{Geometry, Lighting, Triangle};
use crate::lanes::{clamp01, normalize_or_zero, Backend, F8, V8};
use crate::lighting::{
    shade8, shade_traced, Model, PreparedLight, PreparedMaterial, TermConstants, Trace,
};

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

/// Interpolates three vertex values with barycentrics `b`:
/// `(a·b.x + b·b.y) + c·b.z`, the order the lane shaders use.
#[inline(always)]
pub fn interpolate(v: [Vec3; 3], b: Vec3) -> Vec3 {
    v[0] * b.x + v[1] * b.y + v[2] * b.z
}

/// [`interpolate`] on the lanes.
#[inline(always)]
fn interpolate8<B: Backend>(v: &[Vec3; 3], b: &[F8<B>; 3]) -> V8<B> {
    V8::splat(v[0]).scale(b[0]) + V8::splat(v[1]).scale(b[1]) + V8::splat(v[2]).scale(b[2])
}

/// The Phong-shading normal from three vertex normals (docs/MODELS.md#normals-and-shading): their
/// interpolation, renormalised (zero if it vanishes). Where the three are
/// one and the same unit normal (a flat wall) that is the normal itself.
#[inline(always)]
pub fn phong_normal(n: [Vec3; 3], b: Vec3) -> Vec3 {
    if same_unit_normal(&n) {
        n[0]
    } else {
        normalize_or_zero(interpolate(n, b))
    }
}

/// Whether three vertex normals are bit-identical and of unit length (so
/// interpolating and renormalising them gives the normal back).
#[inline(always)]
pub fn same_unit_normal(n: &[Vec3; 3]) -> bool {
    n[0] == n[1] && n[1] == n[2] && n[0].length_squared() == 1.0
}

impl Fragment {
    /// The world position interpolated from the triangle's vertices.
    #[inline]
    pub fn position(&self, g: &Geometry) -> Vec3 {
        interpolate(self.triangle.v.map(|i| g.positions[i as usize]), self.bary)
    }

    /// The interpolated vertex normal, renormalised (see [`phong_normal`]).
    #[inline]
    pub fn phong_normal(&self, g: &Geometry) -> Vec3 {
        phong_normal(self.triangle.v.map(|i| g.normals[i as usize]), self.bary)
    }
}

/// Flat shading (docs/MODELS.md#normals-and-shading): the polygon's colour, lit once at its centroid
/// with its surface normal.
#[inline]
pub fn flat_fragment(f: &Fragment, l: &Lighting) -> Vec3 {
    l.polygon_colours[f.triangle.polygon as usize]
}

/// Gouraud shading (docs/MODELS.md#normals-and-shading): the clamped vertex colours interpolated
/// perspective-correctly.
#[inline]
pub fn gouraud_fragment(f: &Fragment, l: &Lighting) -> Vec3 {
    interpolate(f.triangle.v.map(|i| l.vertex_colours[i as usize]), f.bary)
}

/// Phong shading (docs/MODELS.md#normals-and-shading): position and vertex normal interpolated
/// perspective-correctly, the normal renormalised, the lighting model
/// evaluated at the pixel.
#[inline]
pub fn phong_fragment<T: Trace>(f: &Fragment, g: &Geometry, l: &Lighting, trace: &mut T) -> Vec3 {
    let p = f.position(g);
    let n = f.phong_normal(g);
    let m = &l.materials[f.triangle.surface as usize];
    shade_traced(l.model, m, &l.lights, l.eye, p, n, trace)
}

/// A quantity channel under Phong shading (docs/MODELS.md#channels): the
/// quantity at the interpolated position with the renormalised normal,
/// where [`phong_fragment`] evaluates the lighting model. (Under Flat and
/// Gouraud shading the quantity is lit ahead of rasterisation in place of
/// the colour, so [`flat_fragment`] and [`gouraud_fragment`] give it.)
#[inline]
pub fn quantity_fragment(f: &Fragment, g: &Geometry, l: &Lighting, frame: &QuantityFrame) -> Vec3 {
    quantity(frame, &l.lights, f.position(g), f.phong_normal(g))
}

/// A colour in 0..1 to 8-bit output (docs/MODELS.md#conventions): clamped, optionally sRGB
/// encoded, times 255, rounded half up.
#[inline]
pub fn to_rgb8(c: Vec3, gamma: bool) -> [u8; 3] {
    let mut c = [clamp01(c.x), clamp01(c.y), clamp01(c.z)];
    if gamma {
        c = c.map(srgb);
    }
    c.map(|v| (v * 255.0 + 0.5) as i32 as u8)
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

/// The lanes' colours to 8-bit output: [`to_rgb8`] lane by lane up to the last
/// step, c·255 + 0.5 per channel, which the block store truncates to bytes.
/// `clamped` when `c` is already clamped to 0..1 ([`LaneShader::CLAMPED`]):
/// clamping again would give the same bits.
#[inline(always)]
pub(crate) fn rgb8_lanes<B: Backend>(c: V8<B>, gamma: bool, clamped: bool) -> [F8<B>; 3] {
    let mut c = if clamped { c } else { c.clamp01() };
    if gamma {
        for ch in [&mut c.x, &mut c.y, &mut c.z] {
            let mut a = ch.to_array();
            for v in a.as_mut() {
                *v = srgb(*v);
            }
            *ch = F8::from_array(a);
        }
    }
    // Clamped to 0..=1 (NaN became 0), so c·255 + 0.5 lies in 0.5..=255.5
    // and truncates to 0..=255, as `to_rgb8` does.
    let (k, half) = (F8::splat(255.0), F8::splat(0.5));
    [c.x * k + half, c.y * k + half, c.z * k + half]
}

/// A fragment shader on the lanes' pixels of one triangle.
pub(crate) trait LaneShader {
    /// Whether [`LaneShader::shade`] reads the barycentrics.
    const NEEDS_BARY: bool;
    /// Whether the scan converter should gather the pixels of partial
    /// blocks into whole ones before shading (worth it where shading costs
    /// far more than gathering).
    const GATHER: bool = false;
    /// Whether [`LaneShader::shade`]'s colours are clamped to 0..1 already
    /// (else the output stage clamps them).
    const CLAMPED: bool = false;
    /// The colours of the lanes' pixels with barycentrics `b` (0..1, up to
    /// rounding unless [`LaneShader::CLAMPED`]).
    fn shade<B: Backend>(&self, b: &[F8<B>; 3]) -> V8<B>;
}

/// Flat shading on the lanes: one colour per polygon.
#[derive(Debug, Clone, Copy)]
pub struct FlatShader {
    /// The polygon's clamped colour.
    pub colour: Vec3,
}

impl LaneShader for FlatShader {
    const NEEDS_BARY: bool = false;
    #[inline(always)]
    fn shade<B: Backend>(&self, _: &[F8<B>; 3]) -> V8<B> {
        V8::splat(self.colour)
    }
}

/// Gouraud shading on the lanes: interpolated vertex colours.
#[derive(Debug, Clone, Copy)]
pub struct GouraudShader {
    /// The three vertices' clamped colours.
    pub colours: [Vec3; 3],
}

impl LaneShader for GouraudShader {
    const NEEDS_BARY: bool = true;
    #[inline(always)]
    fn shade<B: Backend>(&self, b: &[F8<B>; 3]) -> V8<B> {
        interpolate8(&self.colours, b)
    }
}

/// Phong shading on the lanes: the lighting model `M` (see [`shade8`]) per
/// pixel. `flat` when the triangle's three normals are one
/// ([`same_unit_normal`]), so the normal needs no interpolation; `specular`
/// unless no light has a specular constant on the surface (ks = 0), so the
/// specular term need not be computed. Both are fields, not type
/// parameters of the shader, so the scan converter is compiled once per
/// model and instruction set, not four times; `specular` picks between two
/// inlined copies of [`shade8`], so a surface without it never computes
/// the term.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PhongShader<'a, M: Model> {
    /// The three vertices' positions.
    pub positions: [Vec3; 3],
    /// The three vertices' normals.
    pub normals: [Vec3; 3],
    /// The surface's material.
    pub material: &'a PreparedMaterial,
    /// The lights.
    pub lights: &'a [PreparedLight],
    /// The lights' term constants on this material.
    pub constants: &'a [TermConstants],
    /// The observer's position.
    pub eye: Vec3,
    /// The lighting model.
    pub model: &'a M,
    /// Whether the three normals are one.
    pub flat: bool,
    /// Whether any light has a specular constant on the surface.
    pub specular: bool,
}

impl<M: Model> LaneShader for PhongShader<'_, M> {
    const NEEDS_BARY: bool = true;
    const GATHER: bool = true;
    // shade8 clamps the sum of the lights.
    const CLAMPED: bool = true;
    #[inline(always)]
    fn shade<B: Backend>(&self, b: &[F8<B>; 3]) -> V8<B> {
        let p = interpolate8(&self.positions, b);
        let n = if self.flat {
            V8::splat(self.normals[0])
        } else {
            interpolate8(&self.normals, b).normalize_or_zero()
        };
        // The specular flag is a type parameter inside (so a surface
        // without specular constants does not compute the term at all), the
        // branch out here: one scan converter per model either way.
        if self.specular {
            shade8::<M, B, true>(
                self.model,
                self.material,
                self.lights,
                self.constants,
                self.eye,
                p,
                n,
            )
        } else {
            shade8::<M, B, false>(
                self.model,
                self.material,
                self.lights,
                self.constants,
                self.eye,
                p,
                n,
            )
        }
    }
}

/// A quantity channel under Phong shading on the lanes: each pixel's
/// quantity from the interpolated position and normal (as [`PhongShader`]
/// interpolates them), lane by lane with the scalar [`quantity`] that
/// [`quantity_fragment`] calls, so the two give the same bits.
#[derive(Debug, Clone, Copy)]
pub(crate) struct QuantityShader<'a> {
    /// The three vertices' positions.
    pub positions: [Vec3; 3],
    /// The three vertices' normals.
    pub normals: [Vec3; 3],
    /// Whether the three normals are one ([`same_unit_normal`]).
    pub flat: bool,
    /// The quantity and what it reads.
    pub frame: &'a QuantityFrame,
    /// The lights.
    pub lights: &'a [PreparedLight],
}

impl LaneShader for QuantityShader<'_> {
    const NEEDS_BARY: bool = true;
    #[inline(always)]
    fn shade<B: Backend>(&self, b: &[F8<B>; 3]) -> V8<B> {
        let p = interpolate8(&self.positions, b);
        let n = if self.flat {
            V8::splat(self.normals[0])
        } else {
            interpolate8(&self.normals, b).normalize_or_zero()
        };
        V8::from_fn(|i| quantity(self.frame, self.lights, p.lane(i), n.lane(i)))
    }
}
