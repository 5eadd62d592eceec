//! Questions asked of a mesh (docs/MODELS.md#normals-and-shading): polygons,
//! edges, vertices, polygons at a vertex, membership of a polygon or a
//! point, and ray intersection.
//!
//! Quad split: wherever a quad must be cut into triangles (here, and in the
//! renderer), quad (0, 1, 2, 3) becomes triangles (0, 1, 2) and (0, 2, 3)
//! — see [`QUAD_SPLIT`].

use glam::Vec3;
use std::collections::HashSet;

use crate::error::{Error, ErrorCode, Result};
use crate::geometry::mesh::Mesh;
use crate::geometry::polygon::{closest_on_triangle, Polygon, PolygonKind};
use crate::geometry::ray::Ray;

/// How a quad (0, 1, 2, 3) is split into two triangles, as corner numbers:
/// (0, 1, 2) and (0, 2, 3). The renderer splits quads the same way.
pub const QUAD_SPLIT: [[usize; 3]; 2] = [[0, 1, 2], [0, 2, 3]];

/// Rays only hit at distances above this, so a ray starting on a surface
/// does not hit the surface it starts on.
pub const RAY_T_MIN: f32 = 1e-5;

/// Where a ray first meets a mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// The polygon hit (index into the mesh's polygons).
    pub polygon: usize,
    /// Which triangle of the polygon: 0, or 1 for a quad's second triangle
    /// (see [`QUAD_SPLIT`]).
    pub triangle: usize,
    /// Distance along the ray: `point = ray.at(t)` (in units of the ray's
    /// direction length).
    pub t: f32,
    /// The hit point.
    pub point: Vec3,
    /// Barycentric weights of the hit triangle's three corners (sum 1).
    pub barycentric: Vec3,
    /// The same weights given to the polygon's corners (the fourth is 0 for
    /// a triangle; for a quad one corner not in the hit triangle gets 0).
    pub weights: [f32; 4],
}

/// The corners of the triangles a polygon of `kind` is split into.
pub fn triangle_corners(kind: PolygonKind) -> &'static [[usize; 3]] {
    match kind {
        PolygonKind::Triangle => &QUAD_SPLIT[..1],
        PolygonKind::Quad => &QUAD_SPLIT,
    }
}

fn spread(corners: [usize; 3], bary: Vec3) -> [f32; 4] {
    let mut w = [0.0; 4];
    for (k, &c) in corners.iter().enumerate() {
        w[c] += bary[k];
    }
    w
}

impl Mesh {
    /// A mesh from polygons, welding equal
    /// positions.
    ///
    /// Errors: INVALID_MESH for no polygons, POLYGON_SHAPES_MISMATCH when
    /// triangles and quads are mixed.
    pub fn new(polygons: &[Polygon]) -> Result<Mesh> {
        let Some(first) = polygons.first() else {
            return Err(Error::new(
                ErrorCode::InvalidMesh,
                "a mesh needs at least one polygon",
            ));
        };
        if let Some(i) = polygons.iter().position(|p| p.kind() != first.kind()) {
            return Err(Error::new(
                ErrorCode::PolygonShapesMismatch,
                format!(
                    "polygon {i} has {} points but polygon 0 has {}: a mesh is all triangles or all quads",
                    polygons[i].points().len(),
                    first.points().len()
                ),
            ));
        }
        let lists: Vec<Vec<Vec3>> = polygons.iter().map(|p| p.points().to_vec()).collect();
        Mesh::from_polygons(&lists)
    }

    /// Polygon `i` as a [`Polygon`].
    pub fn polygon(&self, i: usize) -> Polygon {
        let pts: Vec<Vec3> = self
            .polygon_indices(i)
            .iter()
            .map(|&j| self.positions[j as usize])
            .collect();
        Polygon::unchecked(self.kind, pts)
    }

    /// All polygons.
    pub fn surfaces(&self) -> Vec<Polygon> {
        (0..self.polygon_count()).map(|i| self.polygon(i)).collect()
    }

    /// The unique welded vertex positions.
    pub fn vertices(&self) -> &[Vec3] {
        &self.positions
    }

    /// The unique undirected edges as sorted pairs of
    /// position indices `[a, b]` with `a < b`, in ascending order. Edges
    /// collapsed to a point (a degenerate polygon's) are left out.
    pub fn edges(&self) -> Vec<[u32; 2]> {
        let mut set = HashSet::new();
        self.for_each_edge(|a, b| {
            set.insert([a.min(b), a.max(b)]);
        });
        let mut v: Vec<[u32; 2]> = set.into_iter().collect();
        v.sort_unstable();
        v
    }

    /// The unique undirected edges as their two end positions
    /// (`end − start` is the edge vector), in the order
    /// of [`Mesh::edges`].
    pub fn edge_segments(&self) -> Vec<(Vec3, Vec3)> {
        self.edges()
            .into_iter()
            .map(|[a, b]| (self.positions[a as usize], self.positions[b as usize]))
            .collect()
    }

    /// Edges used by exactly one polygon (sorted pairs, ascending): where
    /// the surface is open. Empty for a closed mesh.
    pub fn boundary_edges(&self) -> Vec<[u32; 2]> {
        let mut count = std::collections::HashMap::new();
        self.for_each_edge(|a, b| {
            *count.entry([a.min(b), a.max(b)]).or_insert(0u32) += 1;
        });
        let mut v: Vec<[u32; 2]> = count
            .into_iter()
            .filter(|&(_, c)| c == 1)
            .map(|(e, _)| e)
            .collect();
        v.sort_unstable();
        v
    }

    fn for_each_edge(&self, mut f: impl FnMut(u32, u32)) {
        let n = self.kind.arity();
        for idx in self.indices.chunks_exact(n) {
            for k in 0..n {
                let (a, b) = (idx[k], idx[(k + 1) % n]);
                if a != b {
                    f(a, b);
                }
            }
        }
    }

    /// The index of the welded vertex at exactly `position`, if any.
    pub fn vertex_index(&self, position: Vec3) -> Option<u32> {
        self.positions
            .iter()
            .position(|&p| p == position)
            .map(|i| i as u32)
    }

    /// The polygons that have `position` as a corner (the polygons sharing
    /// that vertex, docs/MODELS.md#normals-and-shading), in ascending order; empty when it is not a
    /// vertex of the mesh.
    pub fn polygons_sharing(&self, position: Vec3) -> Vec<usize> {
        let Some(v) = self.vertex_index(position) else {
            return Vec::new();
        };
        let n = self.kind.arity();
        self.indices
            .chunks_exact(n)
            .enumerate()
            .filter(|(_, idx)| idx.contains(&v))
            .map(|(i, _)| i)
            .collect()
    }

    /// How many polygons have `position` as a corner; 0 when it is not a vertex of the mesh.
    pub fn polygons_at(&self, position: Vec3) -> usize {
        self.polygons_sharing(position).len()
    }

    /// Whether `polygon` is one of the mesh's polygons: the same kind and the same corners in the same cyclic
    /// order, starting at any corner. A reversed polygon (facing the other
    /// way) is not the same polygon.
    pub fn contains_polygon(&self, polygon: &Polygon) -> bool {
        if polygon.kind() != self.kind {
            return false;
        }
        let pts = polygon.points();
        let n = pts.len();
        (0..self.polygon_count()).any(|i| {
            let idx = self.polygon_indices(i);
            (0..n).any(|shift| {
                (0..n).all(|k| self.positions[idx[(k + shift) % n] as usize] == pts[k])
            })
        })
    }

    /// The distance from `point` to the nearest polygon and that polygon's
    /// index; `None` for a mesh without polygons.
    pub fn nearest_polygon(&self, point: Vec3) -> Option<(usize, f32)> {
        let mut best: Option<(usize, f32)> = None;
        for i in 0..self.polygon_count() {
            let d = self.distance_to_polygon(i, point);
            if best.is_none_or(|(_, bd)| d < bd) {
                best = Some((i, d));
            }
        }
        best
    }

    /// The distance from `point` to polygon `i` (its filled area).
    pub fn distance_to_polygon(&self, i: usize, point: Vec3) -> f32 {
        let idx = self.polygon_indices(i);
        triangle_corners(self.kind)
            .iter()
            .map(|c| {
                let t = c.map(|k| self.positions[idx[k] as usize]);
                closest_on_triangle(point, &t).0.distance(point)
            })
            .fold(f32::INFINITY, f32::min)
    }

    /// Whether `point` lies on the mesh, within `tolerance` of some polygon.
    pub fn contains_point(&self, point: Vec3, tolerance: f32) -> bool {
        (0..self.polygon_count()).any(|i| self.distance_to_polygon(i, point) <= tolerance)
    }

    /// Weights of polygon `i`'s corners for the point of the polygon closest
    /// to `point` (barycentric in the nearer triangle of the split, see
    /// [`QUAD_SPLIT`]); they sum to 1, the fourth is 0 for a triangle.
    pub fn corner_weights(&self, i: usize, point: Vec3) -> [f32; 4] {
        let idx = self.polygon_indices(i);
        let mut best = (f32::INFINITY, [0.0; 4]);
        for c in triangle_corners(self.kind) {
            let t = c.map(|k| self.positions[idx[k] as usize]);
            let (q, bary) = closest_on_triangle(point, &t);
            let d = q.distance_squared(point);
            if d < best.0 {
                best = (d, spread(*c, bary));
            }
        }
        best.1
    }

    /// The first polygon the ray
    /// hits and the point where it hits it (see [`Mesh::intersect`] for the
    /// rules and for the hit's details).
    pub fn first_polygon_hit(&self, ray: &Ray) -> Option<(Polygon, Vec3)> {
        self.intersect(ray)
            .map(|h| (self.polygon(h.polygon), h.point))
    }

    /// The first polygon the ray hits: smallest
    /// `t` above [`RAY_T_MIN`], either side of the polygon. Möller–Trumbore
    /// on each polygon's triangles (quads split as [`QUAD_SPLIT`]);
    /// degenerate triangles are never hit.
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        let d = ray.direction;
        if !d.is_finite() || !ray.origin.is_finite() || d == Vec3::ZERO {
            return None;
        }
        let mut best: Option<Hit> = None;
        for i in 0..self.polygon_count() {
            let idx = self.polygon_indices(i);
            for (tri, c) in triangle_corners(self.kind).iter().enumerate() {
                let [p0, p1, p2] = c.map(|k| self.positions[idx[k] as usize]);
                let e1 = p1 - p0;
                let e2 = p2 - p0;
                let pv = d.cross(e2);
                let det = e1.dot(pv);
                if det == 0.0 || !det.is_finite() {
                    continue;
                }
                let inv = 1.0 / det;
                let s = ray.origin - p0;
                let u = s.dot(pv) * inv;
                if !(0.0..=1.0).contains(&u) {
                    continue;
                }
                let q = s.cross(e1);
                let v = d.dot(q) * inv;
                if v < 0.0 || u + v > 1.0 {
                    continue;
                }
                let t = e2.dot(q) * inv;
                if t <= RAY_T_MIN || !t.is_finite() || best.is_some_and(|b| t >= b.t) {
                    continue;
                }
                let bary = Vec3::new(1.0 - u - v, u, v);
                best = Some(Hit {
                    polygon: i,
                    triangle: tri,
                    t,
                    point: ray.at(t),
                    barycentric: bary,
                    weights: spread(*c, bary),
                });
            }
        }
        best
    }
}
