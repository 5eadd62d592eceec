//! Lighting ahead of rasterisation (docs/MODELS.md#normals-and-shading):
//! Flat shading's colour per polygon and Gouraud shading's per vertex, lit
//! on the frame's lanes, eight points at a time where the CPU has AVX2.
//!
//! Each point is lit with [`shade8`], the lane function Phong shading runs
//! per pixel, given the surface's term constants: the same bits as the
//! scalar [`crate::lighting::shade`] that `explain` shows (and, for a
//! channel's masked constants, as `shade_with`), since every backend
//! computes the same bits as the one-lane evaluation.

use glam::Vec3;

use crate::lanes::{Backend, InstructionSet, V8};
use crate::lighting::{shade8, Model, PreparedLight, PreparedMaterial, TermConstants, Visit};
use crate::scene::LightingModel;

/// Lights the points `positions[i]` with unit normals `normals[i]` into
/// `out[i]`: the clamped colour under `model` on material `m`, light j
/// with the term constants `k[j]`, seen from `eye`, on the lanes of `isa`
/// (which the CPU must have). The three slices have the same length.
#[allow(clippy::too_many_arguments)]
pub(crate) fn light_points(
    isa: InstructionSet,
    model: LightingModel,
    m: &PreparedMaterial,
    lights: &[PreparedLight],
    k: &[TermConstants],
    eye: Vec3,
    positions: &[Vec3],
    normals: &[Vec3],
    out: &mut [Vec3],
) {
    assert!(positions.len() == out.len() && normals.len() == out.len());
    let points = Points {
        isa,
        m,
        lights,
        k,
        eye,
        positions,
        normals,
        out,
    };
    model.visit(points);
}

/// What [`light_points`] lights, for the model's [`Visit`].
struct Points<'a> {
    isa: InstructionSet,
    m: &'a PreparedMaterial,
    lights: &'a [PreparedLight],
    k: &'a [TermConstants],
    eye: Vec3,
    positions: &'a [Vec3],
    normals: &'a [Vec3],
    out: &'a mut [Vec3],
}

impl Visit for Points<'_> {
    type Output = ();
    fn visit<M: Model>(self) {
        match self.isa {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: the CPU has AVX2 (the caller's instruction set, detected).
            InstructionSet::Avx2 | InstructionSet::Avx512 => unsafe { light_avx2::<M>(self) },
            #[cfg(not(target_arch = "x86_64"))]
            InstructionSet::Avx2 | InstructionSet::Avx512 => {
                light_with::<M, crate::lanes::Native>(self)
            }
            InstructionSet::Baseline => light_with::<M, crate::lanes::Native>(self),
        }
    }
}

/// [`light_with`] compiled for AVX2, on [`crate::lanes::Avx`] lanes.
///
/// # Safety
/// The CPU must have AVX2, BMI1, BMI2, LZCNT and POPCNT.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt")]
unsafe fn light_avx2<M: Model>(points: Points<'_>) {
    light_with::<M, crate::lanes::Avx>(points)
}

/// The points lit `B::LANES` at a time (the last register filled up with
/// copies of the last point, whose colours are not kept).
#[inline(always)]
fn light_with<M: Model, B: Backend>(points: Points<'_>) {
    let Points {
        m,
        lights,
        k,
        eye,
        positions,
        normals,
        out,
        ..
    } = points;
    let n = B::LANES;
    for ((p, nn), o) in positions
        .chunks(n)
        .zip(normals.chunks(n))
        .zip(out.chunks_mut(n))
    {
        let c = shade8::<M, B, true>(m, lights, k, eye, lanes_of(p), lanes_of(nn));
        for (i, o) in o.iter_mut().enumerate() {
            *o = c.lane(i);
        }
    }
}

/// Up to `B::LANES` vectors in lanes (at least one), the last repeated.
#[inline(always)]
fn lanes_of<B: Backend>(v: &[Vec3]) -> V8<B> {
    V8::from_fn(|i| v[i.min(v.len() - 1)])
}
