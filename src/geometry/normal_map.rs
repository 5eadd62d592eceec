//! A mesh's normal map (docs/MODELS.md#normals-and-shading): the normals a shading model lights a
//! mesh with, computed once.
//!
//! - Flat: every point of polygon i has its surface normal.
//! - Gouraud and Phong: each corner has its vertex normal (the normalised
//!   sum of the surface normals of all polygons sharing the welded
//!   position). Inside a polygon the normal is the barycentric
//!   interpolation of its corners' vertex normals, renormalised — what Phong
//!   shading lights each pixel with. (Gouraud lights only the corners and
//!   interpolates colours; its interior normal is given for explanations.)
//!
//! The renderer interpolates perspective-correctly per pixel on its own;
//! this type is the reference for single points (picking, explanations).

use glam::Vec3;

use crate::geometry::mesh::Mesh;
use crate::scene::ShadingModel;

/// Normals of one mesh for one shading model.
#[derive(Debug, Clone)]
pub struct NormalMap<'a> {
    mesh: &'a Mesh,
    model: ShadingModel,
    surface: Vec<Vec3>,
    vertex: Vec<Vec3>,
}

impl<'a> NormalMap<'a> {
    /// Computes the surface and vertex normals of `mesh` for `model`.
    pub fn new(mesh: &'a Mesh, model: ShadingModel) -> Self {
        NormalMap {
            mesh,
            model,
            surface: mesh.surface_normals(),
            vertex: mesh.vertex_normals(),
        }
    }

    /// The shading model.
    pub fn model(&self) -> ShadingModel {
        self.model
    }

    /// The mesh.
    pub fn mesh(&self) -> &'a Mesh {
        self.mesh
    }

    /// Surface normal of polygon `i` (zero for a degenerate polygon).
    ///
    /// Panics if `i` is not a polygon index of the mesh (as slice indexing
    /// does); the same holds for the other per-polygon and per-vertex
    /// accessors.
    pub fn surface_normal(&self, i: usize) -> Vec3 {
        self.surface[i]
    }

    /// Vertex normal of welded position `v` (zero only where the surface
    /// normals around it cancel or all polygons there are degenerate).
    pub fn vertex_normal(&self, v: usize) -> Vec3 {
        self.vertex[v]
    }

    /// The normals at polygon `i`'s corners for the shading model: the
    /// surface normal at every corner for Flat, the vertex normals otherwise.
    pub fn corner_normals(&self, i: usize) -> Vec<Vec3> {
        let idx = self.mesh.polygon_indices(i);
        match self.model {
            ShadingModel::Flat => vec![self.surface[i]; idx.len()],
            ShadingModel::Gouraud | ShadingModel::Phong => {
                idx.iter().map(|&j| self.vertex[j as usize]).collect()
            }
        }
    }

    /// The unit normal at `point` on polygon `i` (a point off the polygon is
    /// taken to its nearest point on it). Flat: the surface normal.
    /// Gouraud/Phong: the corners' vertex normals interpolated with the
    /// point's barycentric weights and renormalised; if they cancel, the
    /// surface normal. Zero only for a degenerate polygon without any
    /// usable normal; never NaN.
    pub fn normal_at(&self, i: usize, point: Vec3) -> Vec3 {
        if self.model == ShadingModel::Flat {
            return self.surface[i];
        }
        let w = self.mesh.corner_weights(i, point);
        let idx = self.mesh.polygon_indices(i);
        let sum: Vec3 = idx
            .iter()
            .zip(w)
            .map(|(&j, wk)| self.vertex[j as usize] * wk)
            .sum();
        let n = sum.normalize_or_zero();
        if n == Vec3::ZERO {
            self.surface[i]
        } else {
            n
        }
    }

    /// The normal map as a set of (point, normal) pairs. Flat: every
    /// corner of every polygon with that polygon's surface normal (a welded
    /// position appears once per polygon at it; degenerate polygons, which
    /// carry no normal, are left out). Gouraud and Phong: every welded
    /// vertex with its vertex normal, in vertex order.
    pub fn entries(&self) -> Vec<(Vec3, Vec3)> {
        match self.model {
            ShadingModel::Flat => (0..self.mesh.polygon_count())
                .filter(|&i| self.surface[i] != Vec3::ZERO)
                .flat_map(|i| {
                    let n = self.surface[i];
                    self.mesh
                        .polygon_indices(i)
                        .iter()
                        .map(move |&j| (self.mesh.positions[j as usize], n))
                })
                .collect(),
            ShadingModel::Gouraud | ShadingModel::Phong => self
                .mesh
                .positions
                .iter()
                .copied()
                .zip(self.vertex.iter().copied())
                .collect(),
        }
    }

    /// The normal at the point of the mesh
    /// nearest `point`, with the polygon it lies on; `None` for a mesh
    /// without polygons.
    pub fn normal_near(&self, point: Vec3) -> Option<(usize, Vec3)> {
        let (i, _) = self.mesh.nearest_polygon(point)?;
        Some((i, self.normal_at(i, point)))
    }
}
