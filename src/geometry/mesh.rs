//! Polygon meshes (docs/MODELS.md#normals-and-shading): welded positions, polygons that are all
//! triangles or all quads, surface and vertex normals.

use glam::Vec3;
use rayon::prelude::*;

use super::polygon::{surface_normal_of, PolygonKind};
use super::weld::weld;
use crate::error::{Error, ErrorCode, Result};
use crate::lanes::{Backend, Native, F8, V8};

/// The fewest polygons or vertices a core is given when a mesh's
/// per-polygon or per-vertex work is shared out.
const PARALLEL_MIN: usize = 4096;

/// A polygon mesh with welded vertex positions.
///
/// `indices` holds `kind.arity()` indices into `positions` per polygon,
/// counter-clockwise seen from outside. Equal positions are welded when the
/// mesh is built, so a vertex normal is shared by all polygons touching that
/// position (docs/MODELS.md#normals-and-shading).
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Triangles or quads.
    pub kind: PolygonKind,
    /// Unique vertex positions.
    pub positions: Vec<Vec3>,
    /// Polygon corner indices, `kind.arity()` per polygon.
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Builds a mesh from polygon corner lists, welding equal positions.
    ///
    /// Errors: INVALID_MESH when there are no polygons or a point is not
    /// finite, POLYGON_SHAPES_MISMATCH when the polygons are not all of one
    /// kind, TOO_FEW_POINTS / TOO_MANY_POINTS for a polygon of fewer than 3 or
    /// more than 4 points.
    pub fn from_polygons(polygons: &[Vec<Vec3>]) -> Result<Mesh> {
        let first = polygons.first().ok_or_else(|| {
            Error::new(ErrorCode::InvalidMesh, "a mesh needs at least one polygon")
        })?;
        let kind = kind_of(first.len(), 0)?;
        let mut corners = Vec::with_capacity(polygons.len() * kind.arity());
        for (i, poly) in polygons.iter().enumerate() {
            let k = kind_of(poly.len(), i)?;
            if k != kind {
                return Err(Error::new(
                    ErrorCode::PolygonShapesMismatch,
                    format!(
                        "polygon {i} has {} points but polygon 0 has {}: a mesh is all triangles or all quads",
                        poly.len(),
                        first.len()
                    ),
                ));
            }
            for &p in poly {
                if !p.is_finite() {
                    return Err(Error::new(
                        ErrorCode::InvalidMesh,
                        format!("polygon {i} has a point that is not finite: {p}"),
                    ));
                }
                corners.push(p);
            }
        }
        let (positions, indices) = weld(&corners);
        Ok(Mesh {
            kind,
            positions,
            indices,
        })
    }

    /// Builds a mesh from positions and indices, welding equal positions.
    /// The caller guarantees `indices.len()` is a multiple of the arity and
    /// every index is in range (checked; INVALID_MESH otherwise).
    pub fn from_indexed(kind: PolygonKind, positions: &[Vec3], indices: &[u32]) -> Result<Mesh> {
        if indices.is_empty() || !indices.len().is_multiple_of(kind.arity()) {
            return Err(Error::new(
                ErrorCode::InvalidMesh,
                format!(
                    "{} indices do not make whole polygons of {} points",
                    indices.len(),
                    kind.arity()
                ),
            ));
        }
        let (welded, remap) = weld(positions);
        let mut out = Vec::with_capacity(indices.len());
        for &i in indices {
            let Some(&j) = remap.get(i as usize) else {
                return Err(Error::new(
                    ErrorCode::InvalidMesh,
                    format!(
                        "index {i} is out of range for {} positions",
                        positions.len()
                    ),
                ));
            };
            out.push(j);
        }
        Ok(Mesh {
            kind,
            positions: welded,
            indices: out,
        })
    }

    /// Number of polygons.
    pub fn polygon_count(&self) -> usize {
        self.indices.len() / self.kind.arity()
    }

    /// The corner indices of polygon `i`.
    pub fn polygon_indices(&self, i: usize) -> &[u32] {
        let n = self.kind.arity();
        &self.indices[i * n..i * n + n]
    }

    /// Number of triangles when quads are split in two.
    pub fn triangle_count(&self) -> usize {
        match self.kind {
            PolygonKind::Triangle => self.polygon_count(),
            PolygonKind::Quad => self.polygon_count() * 2,
        }
    }

    /// The unit surface normal of polygon `i` (docs/MODELS.md#normals-and-shading), or zero for a
    /// degenerate (zero-area) polygon. For a quad the corner whose two edges
    /// span the largest area is used, so a quad with a collapsed edge (a
    /// triangle in disguise, as at the teapot's poles) still gets its normal.
    pub fn surface_normal(&self, i: usize) -> Vec3 {
        match self.kind {
            PolygonKind::Triangle => surface_normal_of(&self.corners::<3>(i)),
            PolygonKind::Quad => surface_normal_of(&self.corners::<4>(i)),
        }
    }

    /// The corners of polygon `i` of `N` corners.
    fn corners<const N: usize>(&self, i: usize) -> [Vec3; N] {
        std::array::from_fn(|c| self.positions[self.indices[i * N + c] as usize])
    }

    /// All surface normals, one per polygon: [`Mesh::surface_normal`] of
    /// every polygon, the same bits, computed on lanes of polygons side by
    /// side (and on all cores for a large mesh).
    pub fn surface_normals(&self) -> Vec<Vec3> {
        match self.kind {
            PolygonKind::Triangle => self.surface_normals_of::<3>(),
            PolygonKind::Quad => self.surface_normals_of::<4>(),
        }
    }

    /// [`Mesh::surface_normals`] of polygons of `N` corners.
    fn surface_normals_of<const N: usize>(&self) -> Vec<Vec3> {
        let lanes = Native::LANES;
        let mut out = vec![Vec3::ZERO; self.polygon_count()];
        out.par_chunks_mut(lanes)
            .with_min_len(PARALLEL_MIN / lanes)
            .enumerate()
            .for_each(|(block, out)| {
                let first = block * lanes;
                // The corners of the block's polygons (the last one repeated
                // in the lanes past the mesh's end).
                let corner: [V8; N] = std::array::from_fn(|c| {
                    V8::from_fn(|l| {
                        let polygon = first + l.min(out.len() - 1);
                        self.positions[self.indices[polygon * N + c] as usize]
                    })
                });
                // `surface_normal_of`'s steps, lane by lane.
                let mut best = V8::splat(Vec3::ZERO);
                let mut best_squared = F8::splat(0.0);
                for c in 0..N {
                    let p = corner[c];
                    let next = corner[(c + 1) % N];
                    let prev = corner[(c + N - 1) % N];
                    let cross = (next - p).cross(prev - p);
                    let squared = cross.dot(cross);
                    let larger = squared.gt(best_squared);
                    best = V8::select(larger, cross, best);
                    best_squared = F8::select(larger, squared, best_squared);
                }
                let len = best_squared.sqrt();
                let normal = len
                    .gt(F8::splat(1e-12))
                    .and(len.ne(F8::splat(f32::INFINITY)));
                let unit = V8 {
                    x: best.x / len,
                    y: best.y / len,
                    z: best.z / len,
                };
                let unit = V8::select(normal, unit, V8::splat(Vec3::ZERO));
                for (l, n) in out.iter_mut().enumerate() {
                    *n = unit.lane(l);
                }
            });
        out
    }

    /// The centroid (mean of the corners) of polygon `i`.
    pub fn centroid(&self, i: usize) -> Vec3 {
        let idx = self.polygon_indices(i);
        idx.iter()
            .map(|&j| self.positions[j as usize])
            .sum::<Vec3>()
            / idx.len() as f32
    }

    /// Vertex normals (docs/MODELS.md#normals-and-shading): the normalised sum of the surface normals of
    /// all polygons sharing each (welded) position; zero where that sum is zero.
    pub fn vertex_normals(&self) -> Vec<Vec3> {
        self.vertex_normals_from(&self.surface_normals())
    }

    /// [`Mesh::vertex_normals`] from the mesh's [`Mesh::surface_normals`],
    /// for a caller that needs those too.
    pub fn vertex_normals_from(&self, surface_normals: &[Vec3]) -> Vec<Vec3> {
        let mut sum = vec![Vec3::ZERO; self.positions.len()];
        for (i, &n) in surface_normals
            .iter()
            .enumerate()
            .take(self.polygon_count())
        {
            let idx = self.polygon_indices(i);
            for (k, &j) in idx.iter().enumerate() {
                // A corner repeated inside one polygon counts once.
                if idx[..k].contains(&j) {
                    continue;
                }
                sum[j as usize] += n;
            }
        }
        sum.into_par_iter()
            .with_min_len(PARALLEL_MIN)
            .map(|v| v.normalize_or_zero())
            .collect()
    }

    /// Moves and scales the mesh in place: p ↦ centre + scale·p.
    pub fn transform(&mut self, centre: Vec3, scale: f32) {
        for p in &mut self.positions {
            *p = centre + *p * scale;
        }
    }
}

fn kind_of(points: usize, polygon: usize) -> Result<PolygonKind> {
    match points {
        3 => Ok(PolygonKind::Triangle),
        4 => Ok(PolygonKind::Quad),
        n if n < 3 => Err(Error::new(
            ErrorCode::TooFewPoints,
            format!("polygon {polygon} has {n} points; a polygon has 3 or 4"),
        )),
        n => Err(Error::new(
            ErrorCode::TooManyPoints,
            format!("polygon {polygon} has {n} points; a polygon has 3 or 4"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::shapes::unit_shape;
    use crate::geometry::shapes::Shape;

    fn bits(v: &[Vec3]) -> Vec<[u32; 3]> {
        v.iter().map(|p| p.to_array().map(f32::to_bits)).collect()
    }

    /// The lanes give each polygon the bits of [`Mesh::surface_normal`].
    fn lanes_match_one_by_one(mesh: &Mesh) {
        let one_by_one: Vec<Vec3> = (0..mesh.polygon_count())
            .map(|i| mesh.surface_normal(i))
            .collect();
        assert_eq!(bits(&mesh.surface_normals()), bits(&one_by_one));
    }

    #[test]
    fn every_shape_gets_each_polygons_own_normal() {
        for shape in [Shape::Sphere, Shape::Cube, Shape::Torus, Shape::Teapot] {
            for detail in [3, 8, 37] {
                lanes_match_one_by_one(&unit_shape(shape, detail).unwrap());
            }
        }
    }

    #[test]
    fn degenerate_huge_and_tiny_polygons_too() {
        let mut next = crate::lanes::xorshift(0x9e37_79b9);
        let scales = [1.0, 1e-7, 1e-20, 1e19, 3e38];
        let positions: Vec<Vec3> = (0..400)
            .map(|_| {
                let s = scales[next() as usize % scales.len()];
                let mut c = || (next() % 2001) as f32 / 1000.0 - 1.0;
                Vec3::new(c(), c(), c()) * s
            })
            .collect();
        for kind in [PolygonKind::Triangle, PolygonKind::Quad] {
            for polygons in [1, 7, 8, 9, 101] {
                // Corners drawn from a few positions, so that some repeat.
                let indices: Vec<u32> = (0..polygons * kind.arity())
                    .map(|_| next() % if next().is_multiple_of(4) { 3 } else { 400 })
                    .collect();
                let mesh = Mesh {
                    kind,
                    positions: positions.clone(),
                    indices,
                };
                lanes_match_one_by_one(&mesh);
            }
        }
    }
}
