//! The cube (docs/SCENE_FORMAT.md: axis-aligned, edge `2·size`): each face a
//! `detail`×`detail` grid of quads, so Flat shading gives one colour per face.

use glam::Vec3;

use crate::error::Result;
use crate::geometry::grid::box_face;
use crate::geometry::mesh::Mesh;
use crate::geometry::polygon::PolygonKind;

/// The cube [−1, 1]³ centred on the origin, each face a `detail`×`detail`
/// grid of quads (`detail` ≥ 1), wound counter-clockwise seen from outside.
/// Edges and corners are welded, so a corner's vertex normal is the
/// normalised diagonal (docs/MODELS.md#normals-and-shading).
pub fn unit_cube(detail: u32) -> Result<Mesh> {
    let n = detail.max(1);
    let mut positions = Vec::with_capacity(6 * ((n + 1) * (n + 1)) as usize);
    let mut indices = Vec::with_capacity(24 * (n * n) as usize);
    for axis in 0..3 {
        for high in [false, true] {
            let sign = if high { 1.0 } else { -1.0 };
            box_face(
                &mut positions,
                &mut indices,
                (Vec3::NEG_ONE, Vec3::ONE),
                axis,
                high,
                sign,
                n,
            );
        }
    }
    Mesh::from_indexed(PolygonKind::Quad, &positions, &indices)
}
