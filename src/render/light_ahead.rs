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

use crate::lanes::{Backend, Cpu, OnLanes, V8};
use crate::lighting::{shade8, with_model, Model, PreparedLight, PreparedMaterial, TermConstants};
use crate::scene::LightingModel;

/// Lights the points `positions[i]` with unit normals `normals[i]` into
/// `out[i]`: the clamped colour under `model` on material `m`, light j
/// with the term constants `k[j]`, seen from `eye`, on `cpu`'s lanes. The
/// three slices have the same length.
#[allow(clippy::too_many_arguments)]
pub(crate) fn light_points(
    cpu: Cpu,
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
    with_model!(model, model => cpu.run8(Points {
        model,
        m,
        lights,
        k,
        eye,
        positions,
        normals,
        out,
    }))
}

/// What [`light_points`] lights, as a job on the lanes.
struct Points<'a, M> {
    model: &'a M,
    m: &'a PreparedMaterial,
    lights: &'a [PreparedLight],
    k: &'a [TermConstants],
    eye: Vec3,
    positions: &'a [Vec3],
    normals: &'a [Vec3],
    out: &'a mut [Vec3],
}

impl<M: Model> OnLanes for Points<'_, M> {
    type Output = ();

    /// The points lit `B::LANES` at a time (the last register filled up
    /// with copies of the last point, whose colours are not kept).
    #[inline(always)]
    fn run<B: Backend, W: Backend>(self) {
        let Points {
            model,
            m,
            lights,
            k,
            eye,
            positions,
            normals,
            out,
        } = self;
        let n = B::LANES;
        for ((p, nn), o) in positions
            .chunks(n)
            .zip(normals.chunks(n))
            .zip(out.chunks_mut(n))
        {
            let c = shade8::<M, B, true>(model, m, lights, k, eye, lanes_of(p), lanes_of(nn));
            for (i, o) in o.iter_mut().enumerate() {
                *o = c.lane(i);
            }
        }
    }
}

/// Up to `B::LANES` vectors in lanes (at least one), the last repeated.
#[inline(always)]
fn lanes_of<B: Backend>(v: &[Vec3]) -> V8<B> {
    V8::from_fn(|i| v[i.min(v.len() - 1)])
}
