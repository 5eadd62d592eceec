//! A polygon (docs/MODELS.md#normals-and-shading): a triangle or a quad given by its corners,
//! counter-clockwise seen from the side its normal points to.

use glam::Vec3;

use crate::error::{Error, ErrorCode, Result};

/// Whether a mesh's polygons are triangles or quads (never mixed, docs/MODELS.md#normals-and-shading).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PolygonKind {
    /// Three points per polygon.
    Triangle,
    /// Four points per polygon.
    Quad,
}

impl PolygonKind {
    /// Points per polygon: 3 or 4.
    pub fn arity(self) -> usize {
        match self {
            PolygonKind::Triangle => 3,
            PolygonKind::Quad => 4,
        }
    }

    /// The kind's name: `triangle` or `quad`.
    pub fn name(self) -> &'static str {
        match self {
            PolygonKind::Triangle => "triangle",
            PolygonKind::Quad => "quad",
        }
    }

    /// The kind named `name` (`triangle` or `quad`, case-insensitive).
    ///
    /// Errors: INVALID_SHAPE for any other name.
    pub fn from_name(name: &str) -> Result<PolygonKind> {
        match name.trim().to_ascii_lowercase().as_str() {
            "triangle" => Ok(PolygonKind::Triangle),
            "quad" => Ok(PolygonKind::Quad),
            _ => Err(Error::one(
                crate::error::Problem::new(
                    ErrorCode::InvalidShape,
                    "a polygon is a triangle or a quad",
                )
                .value(name),
            )),
        }
    }
}

/// A triangle or a quad: its corners, in order (counter-clockwise seen from
/// outside the shape it belongs to).
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    kind: PolygonKind,
    points: Vec<Vec3>,
}

impl Polygon {
    /// A polygon from its corners; 3 make a triangle and 4 a quad.
    ///
    /// Errors: TOO_FEW_POINTS for fewer than 3 points, TOO_MANY_POINTS for
    /// more than 4, INVALID_MESH for a point that is not finite.
    pub fn new(points: &[Vec3]) -> Result<Polygon> {
        let kind = match points.len() {
            3 => PolygonKind::Triangle,
            4 => PolygonKind::Quad,
            n => return Err(count_error(n, if n < 3 { 3 } else { 4 })),
        };
        Polygon::with_kind(kind, points)
    }

    /// A polygon of a stated kind.
    ///
    /// Errors: TOO_FEW_POINTS / TOO_MANY_POINTS when the number of points
    /// does not match the kind, INVALID_MESH for a point that is not finite.
    pub fn with_kind(kind: PolygonKind, points: &[Vec3]) -> Result<Polygon> {
        if points.len() != kind.arity() {
            return Err(count_error(points.len(), kind.arity()));
        }
        if let Some(p) = points.iter().find(|p| !p.is_finite()) {
            return Err(Error::new(
                ErrorCode::InvalidMesh,
                format!("a polygon's points must be finite, got {p}"),
            ));
        }
        Ok(Polygon {
            kind,
            points: points.to_vec(),
        })
    }

    /// A polygon from its bounds: (corner, edge vector) pairs, two
    /// per corner — 6 for a triangle, 8 for a quad. The corners are taken in the order they first
    /// appear; each corner's two vectors must lead to its neighbours in that
    /// order (next and previous, either way round), as [`Polygon::bounds`]
    /// gives them, so `from_bounds(kind, &p.bounds())` rebuilds `p`.
    ///
    /// Errors: TOO_FEW_POINTS / TOO_MANY_POINTS when there are fewer / more
    /// than 2 pairs per corner of `kind`, or fewer / more distinct corners
    /// than `kind` has; INVALID_MESH when a value is not finite, a corner
    /// does not have exactly two vectors, or a vector does not lead from its
    /// corner to a neighbouring corner.
    pub fn from_bounds(kind: PolygonKind, bounds: &[(Vec3, Vec3)]) -> Result<Polygon> {
        let want = 2 * kind.arity();
        if bounds.len() != want {
            let code = if bounds.len() < want {
                ErrorCode::TooFewPoints
            } else {
                ErrorCode::TooManyPoints
            };
            return Err(Error::new(
                code,
                format!(
                    "a {} has {want} (corner, edge) pairs, 2 per corner; got {}",
                    kind.name(),
                    bounds.len()
                ),
            ));
        }
        if let Some((p, v)) = bounds
            .iter()
            .find(|(p, v)| !p.is_finite() || !v.is_finite())
        {
            return Err(Error::new(
                ErrorCode::InvalidMesh,
                format!("a polygon's bounds must be finite, got ({p}, {v})"),
            ));
        }
        let mut corners: Vec<Vec3> = Vec::with_capacity(kind.arity());
        for &(p, _) in bounds {
            if !corners.contains(&p) {
                corners.push(p);
            }
        }
        if corners.len() != kind.arity() {
            return Err(count_error(corners.len(), kind.arity()));
        }
        let n = corners.len();
        for (i, &c) in corners.iter().enumerate() {
            let mut ends: Vec<Vec3> = bounds
                .iter()
                .filter(|(p, _)| *p == c)
                .map(|&(p, v)| p + v)
                .collect();
            if ends.len() != 2 {
                return Err(Error::new(
                    ErrorCode::InvalidMesh,
                    format!(
                        "corner {c} has {} edge vectors; each corner has 2",
                        ends.len()
                    ),
                ));
            }
            let mut want = [corners[(i + 1) % n], corners[(i + n - 1) % n]];
            let close = |a: Vec3, b: Vec3| a.distance(b) <= 1e-5 * (1.0 + b.length());
            let key = |v: &Vec3| (v.x, v.y, v.z);
            ends.sort_by(|a, b| {
                key(a)
                    .partial_cmp(&key(b))
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
            want.sort_by(|a, b| {
                key(a)
                    .partial_cmp(&key(b))
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
            if !(close(ends[0], want[0]) && close(ends[1], want[1])) {
                return Err(Error::new(
                    ErrorCode::InvalidMesh,
                    format!(
                        "the edge vectors at corner {c} must lead to its neighbours {} and {}",
                        want[0], want[1]
                    ),
                ));
            }
        }
        Ok(Polygon {
            kind,
            points: corners,
        })
    }

    /// A polygon of a known-valid kind and corner count, without checks.
    pub(crate) fn unchecked(kind: PolygonKind, points: Vec<Vec3>) -> Polygon {
        debug_assert_eq!(points.len(), kind.arity());
        Polygon { kind, points }
    }

    /// Triangle or quad.
    pub fn kind(&self) -> PolygonKind {
        self.kind
    }

    /// The corners, in winding order.
    pub fn points(&self) -> &[Vec3] {
        &self.points
    }

    /// The edges as (start, end) corner pairs in winding order, the last
    /// closing back to the first corner.
    pub fn edges(&self) -> Vec<(Vec3, Vec3)> {
        let n = self.points.len();
        (0..n)
            .map(|i| (self.points[i], self.points[(i + 1) % n]))
            .collect()
    }

    /// The edge vectors leaving corner `p` towards its two neighbours (next
    /// corner first, then previous), or none when `p` is not a corner. A corner repeated in a degenerate polygon gives
    /// the edges of its first occurrence.
    pub fn edges_at(&self, p: Vec3) -> Vec<Vec3> {
        let n = self.points.len();
        match self.points.iter().position(|&q| q == p) {
            Some(i) => vec![
                self.points[(i + 1) % n] - p,
                self.points[(i + n - 1) % n] - p,
            ],
            None => Vec::new(),
        }
    }

    /// Its bounds: every corner paired with each of its two edge
    /// vectors (towards the next corner, then the previous), corners in
    /// winding order — 6 pairs for a triangle, 8 for a quad.
    pub fn bounds(&self) -> Vec<(Vec3, Vec3)> {
        let n = self.points.len();
        (0..n)
            .flat_map(|i| {
                let p = self.points[i];
                [
                    (p, self.points[(i + 1) % n] - p),
                    (p, self.points[(i + n - 1) % n] - p),
                ]
            })
            .collect()
    }

    /// The unit surface normal (docs/MODELS.md#normals-and-shading): the normalised cross product of the
    /// two edges from one corner, the corner spanning the largest area, so a
    /// quad with a collapsed edge still has one. Zero for a degenerate
    /// (zero-area) polygon.
    pub fn surface_normal(&self) -> Vec3 {
        surface_normal_of(&self.points)
    }

    /// The centroid: the mean of the corners.
    pub fn centroid(&self) -> Vec3 {
        self.points.iter().sum::<Vec3>() / self.points.len() as f32
    }

    /// The triangles the polygon is split into: a triangle is itself, a
    /// quad (0,1,2,3) is (0,1,2) and (0,2,3) — the split the renderer uses.
    pub fn triangles(&self) -> Vec<[Vec3; 3]> {
        let p = &self.points;
        match self.kind {
            PolygonKind::Triangle => vec![[p[0], p[1], p[2]]],
            PolygonKind::Quad => vec![[p[0], p[1], p[2]], [p[0], p[2], p[3]]],
        }
    }

    /// The distance from `point` to the polygon (its filled area).
    pub fn distance_to(&self, point: Vec3) -> f32 {
        self.triangles()
            .iter()
            .map(|t| closest_on_triangle(point, t).0.distance(point))
            .fold(f32::INFINITY, f32::min)
    }
}

fn count_error(n: usize, want: usize) -> Error {
    let code = if n < want {
        ErrorCode::TooFewPoints
    } else {
        ErrorCode::TooManyPoints
    };
    Error::new(
        code,
        format!("a polygon has 3 points (triangle) or 4 (quad); this one needs {want} but has {n}"),
    )
}

/// The unit normal of a polygon given by its corners (see
/// [`Polygon::surface_normal`]); zero when degenerate.
pub(crate) fn surface_normal_of(points: &[Vec3]) -> Vec3 {
    let n = points.len();
    let mut best = Vec3::ZERO;
    for c in 0..n {
        let p = points[c];
        let cross = (points[(c + 1) % n] - p).cross(points[(c + n - 1) % n] - p);
        if cross.length_squared() > best.length_squared() {
            best = cross;
        }
    }
    let len = best.length();
    if len > 1e-12 && len.is_finite() {
        best / len
    } else {
        Vec3::ZERO
    }
}

/// The point of triangle `t` closest to `p` and its barycentric weights
/// (w0, w1, w2) of the three corners. Robust for degenerate triangles (a
/// segment or a point): the weights always sum to 1 and are finite.
pub(crate) fn closest_on_triangle(p: Vec3, t: &[Vec3; 3]) -> (Vec3, Vec3) {
    let [a, b, c] = *t;
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return (a, Vec3::X);
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return (b, Vec3::Y);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0 {
        let v = d1 / (d1 - d3);
        return (a + ab * v, Vec3::new(1.0 - v, v, 0.0));
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return (c, Vec3::Z);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0 {
        let w = d2 / (d2 - d6);
        return (a + ac * w, Vec3::new(1.0 - w, 0.0, w));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (b + (c - b) * w, Vec3::new(0.0, 1.0 - w, w));
    }
    let sum = va + vb + vc;
    if sum > 0.0 && sum.is_finite() {
        let v = vb / sum;
        let w = vc / sum;
        return (a + ab * v + ac * w, Vec3::new(1.0 - v - w, v, w));
    }
    // Degenerate (collinear or coincident corners): the best of the edges.
    let mut best = (a, Vec3::X);
    let mut best_d = a.distance_squared(p);
    for (i, j) in [(0usize, 1usize), (1, 2), (2, 0)] {
        let (s, e) = (t[i], t[j]);
        let d = e - s;
        let len2 = d.length_squared();
        let f = if len2 > 0.0 {
            ((p - s).dot(d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = s + d * f;
        let dist = q.distance_squared(p);
        if dist < best_d {
            best_d = dist;
            let mut w = Vec3::ZERO;
            w[i] = 1.0 - f;
            w[j] += f;
            best = (q, w);
        }
    }
    best
}
