//! The torus (docs/SCENE_FORMAT.md): lying flat (axis +y), tube radius `size/3`, ring
//! radius `2·size/3`, so it fits [−size, size] across and [−size/3, size/3]
//! in height. All quads: `detail` segments around the ring and
//! max(3, detail/2) around the tube.

use glam::Vec3;
use std::f32::consts::TAU;

use crate::error::Result;
use crate::geometry::mesh::Mesh;
use crate::geometry::polygon::PolygonKind;

/// Ring radius of the unit torus.
pub const RING_RADIUS: f32 = 2.0 / 3.0;
/// Tube radius of the unit torus.
pub const TUBE_RADIUS: f32 = 1.0 / 3.0;

/// Segments around the tube for a torus of `detail`.
pub fn tube_segments(detail: u32) -> u32 {
    (detail / 2).max(3)
}

/// The unit torus centred on the origin with axis +y: `detail` (≥ 3)
/// segments around the ring, [`tube_segments`] around the tube, quads wound
/// counter-clockwise seen from outside. The seams are closed by index, so
/// the mesh is closed and welded.
pub fn unit_torus(detail: u32) -> Result<Mesh> {
    let ring = detail.max(3);
    let tube = tube_segments(detail);
    let mut positions = Vec::with_capacity((ring * tube) as usize);
    // Point (φ, θ): φ around the ring (about +y), θ around the tube.
    // ∂P/∂θ × ∂P/∂φ points out of the tube, so θ is the quad's first
    // direction and φ its second.
    // θ of each step round the tube: τ · i / tube.
    let round_tube = super::steps_round(TAU, tube);
    for j in 0..ring {
        let phi = TAU * j as f32 / ring as f32;
        let (sp, cp) = phi.sin_cos();
        for &(st, ct) in &round_tube {
            let r = RING_RADIUS + TUBE_RADIUS * ct;
            positions.push(Vec3::new(r * cp, TUBE_RADIUS * st, r * sp));
        }
    }
    let at = |i: u32, j: u32| (j % ring) * tube + (i % tube);
    let mut indices = Vec::with_capacity((4 * ring * tube) as usize);
    for j in 0..ring {
        for i in 0..tube {
            indices.extend_from_slice(&[at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    Mesh::from_indexed(PolygonKind::Quad, &positions, &indices)
}
