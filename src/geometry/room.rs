//! The room (docs/MODELS.md#conventions): the box (0,0,0)..(width, height, depth) seen from
//! inside. Its floor, ceiling and four walls are six separate quad-grid
//! meshes, so their normals are not welded across the room's edges.
//!
//! The front of the room is the wall at z = depth, where the default
//! observer stands looking towards −z (so +x is to its right).

use glam::Vec3;

use crate::geometry::grid::box_face;
use crate::geometry::mesh::Mesh;
use crate::geometry::polygon::PolygonKind;

/// Default subdivisions of each room surface: fine enough that a spotlight's
/// disc on the floor shows under Gouraud shading.
pub const ROOM_SUBDIVISIONS: u32 = 24;

/// One of the room's six surfaces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Wall {
    /// y = 0, normal +y.
    Floor,
    /// y = height, normal −y.
    Ceiling,
    /// x = 0, normal +x.
    Left,
    /// x = width, normal −x.
    Right,
    /// z = 0, normal +z (the wall the default observer faces).
    Back,
    /// z = depth, normal −z (behind the default observer).
    Front,
}

impl Wall {
    /// All six, in the order [`room_meshes`] returns their meshes.
    pub const ALL: [Wall; 6] = [
        Wall::Floor,
        Wall::Ceiling,
        Wall::Left,
        Wall::Right,
        Wall::Back,
        Wall::Front,
    ];

    /// The surface's name, e.g. `floor` or `left wall` (for explanations).
    pub fn name(self) -> &'static str {
        match self {
            Wall::Floor => "floor",
            Wall::Ceiling => "ceiling",
            Wall::Left => "left wall",
            Wall::Right => "right wall",
            Wall::Back => "back wall",
            Wall::Front => "front wall",
        }
    }

    /// The axis the surface is perpendicular to (0 = x, 1 = y, 2 = z) and
    /// whether it lies at the room's far end of that axis.
    fn placement(self) -> (usize, bool) {
        match self {
            Wall::Floor => (1, false),
            Wall::Ceiling => (1, true),
            Wall::Left => (0, false),
            Wall::Right => (0, true),
            Wall::Back => (2, false),
            Wall::Front => (2, true),
        }
    }

    /// The unit normal, pointing into the room.
    pub fn normal(self) -> Vec3 {
        let (axis, high) = self.placement();
        let mut n = Vec3::ZERO;
        n[axis] = if high { -1.0 } else { 1.0 };
        n
    }

    /// The surface's mesh for a room of `size` (width, height, depth): a
    /// `subdivisions`×`subdivisions` grid of quads (at least 1×1) covering
    /// it exactly, wound counter-clockwise seen from inside the room.
    pub fn mesh(self, size: Vec3, subdivisions: u32) -> Mesh {
        let (positions, indices, distinct) = self.grid(size, subdivisions);
        if distinct {
            // Nothing to weld: the grid is the welded mesh as it is.
            return Mesh {
                kind: PolygonKind::Quad,
                positions,
                indices,
            };
        }
        Mesh::from_indexed(PolygonKind::Quad, &positions, &indices)
            .expect("a box face grid is a valid mesh")
    }

    /// The surface's grid as [`box_face`] lays it (points and quads' corner
    /// indices), and whether its points are all distinct.
    fn grid(self, size: Vec3, subdivisions: u32) -> (Vec<Vec3>, Vec<u32>, bool) {
        let (axis, high) = self.placement();
        let n = subdivisions.max(1) as usize;
        let mut positions = Vec::with_capacity((n + 1) * (n + 1));
        let mut indices = Vec::with_capacity(4 * n * n);
        let distinct = box_face(
            &mut positions,
            &mut indices,
            (Vec3::ZERO, size),
            axis,
            high,
            self.normal()[axis],
            subdivisions,
        );
        (positions, indices, distinct)
    }
}

/// The room's six surface meshes, in [`Wall::ALL`] order (floor, ceiling,
/// left, right, back, front), each a `subdivisions`×`subdivisions` quad grid
/// with normals pointing into the room (the camera is inside). Use
/// [`ROOM_SUBDIVISIONS`] unless there is a reason not to.
pub fn room_meshes(size: Vec3, subdivisions: u32) -> Vec<Mesh> {
    Wall::ALL
        .iter()
        .map(|w| w.mesh(size, subdivisions))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bits(v: &[Vec3]) -> Vec<[u32; 3]> {
        v.iter().map(|p| p.to_array().map(f32::to_bits)).collect()
    }

    #[test]
    fn each_wall_is_its_grid_welded() {
        let sizes = [
            Vec3::splat(10.0),
            Vec3::new(7.3, 2.5, 11.9),
            Vec3::new(1e-30, 3.0, 1e30),
            // Thinner than the float spacing: points collapse and weld.
            Vec3::new(1e-45, 1.0, 3e-45),
            Vec3::new(16_777_216.0, 1.0, 1.0),
        ];
        for size in sizes {
            for n in [1, 2, 3, ROOM_SUBDIVISIONS, 97] {
                for wall in Wall::ALL {
                    let (positions, indices, _) = wall.grid(size, n);
                    let welded =
                        Mesh::from_indexed(PolygonKind::Quad, &positions, &indices).unwrap();
                    let mesh = wall.mesh(size, n);
                    assert_eq!(mesh.kind, PolygonKind::Quad);
                    assert_eq!(
                        bits(&mesh.positions),
                        bits(&welded.positions),
                        "{wall:?} {size} {n}"
                    );
                    assert_eq!(mesh.indices, welded.indices, "{wall:?} {size} {n}");
                }
            }
        }
    }

    #[test]
    fn distinct_grids_are_told_apart_from_collapsed_ones() {
        for wall in Wall::ALL {
            assert!(
                wall.grid(Vec3::splat(10.0), ROOM_SUBDIVISIONS).2,
                "{wall:?}"
            );
            let (positions, _, distinct) = wall.grid(Vec3::splat(1e-45), ROOM_SUBDIVISIONS);
            assert!(!distinct, "{wall:?}");
            assert!(
                wall.mesh(Vec3::splat(1e-45), ROOM_SUBDIVISIONS)
                    .positions
                    .len()
                    < positions.len()
            );
        }
    }
}
