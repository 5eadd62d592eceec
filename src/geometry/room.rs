//! The room (docs/MODELS.md#conventions): the box (0,0,0)..(width, height, depth) seen from
//! inside. Its floor, ceiling and four walls are six separate quad-grid
//! meshes, so their normals are not welded across the room's edges.
//!
//! The front of the room is the wall at z = depth, where the default
//! observer stands looking towards −z (so +x is to its right).

use glam::Vec3;

use crate::geometry::grid::box_face;
use crate::geometry::mesh::{Mesh, PolygonKind};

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
        let (axis, high) = self.placement();
        let n = subdivisions.max(1) as usize;
        let mut positions = Vec::with_capacity((n + 1) * (n + 1));
        let mut indices = Vec::with_capacity(4 * n * n);
        box_face(
            &mut positions,
            &mut indices,
            (Vec3::ZERO, size),
            axis,
            high,
            self.normal()[axis],
            subdivisions,
        );
        Mesh::from_indexed(PolygonKind::Quad, &positions, &indices)
            .expect("a box face grid is a valid mesh")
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
