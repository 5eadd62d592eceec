//! The rules an object's vertex normals can follow: its `normals` key
//! (docs/MODELS.md#normal-rules).
//!
//! Every rule but `face` sums, at each welded position, the unit surface
//! normals n_f of the polygons sharing it, each with a weight w_f, and
//! normalises the sum:
//!
//! - `welded` (the default): w_f = 1, the plain sum;
//! - `angle-weighted`: w_f = the polygon's angle at that corner
//!   (Thürmer and Wüthrich 1998), so splitting a face into more polygons
//!   does not change the normal (a cube's corner is the diagonal however
//!   its faces are cut);
//! - `area-weighted`: w_f = the polygon's area, so large polygons pull the
//!   normal their way.
//!
//! `face` gives every polygon its own corners, each with the polygon's own
//! surface normal, under every shading model: nothing is shared, and even
//! Phong shading shows the facets.

use glam::Vec3;

use super::mesh::Mesh;

/// How an object's vertex normals are made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum NormalRule {
    /// The normalised sum of the surface normals sharing the position.
    #[default]
    Welded,
    /// The same sum, each normal weighted by the polygon's corner angle.
    AngleWeighted,
    /// The same sum, each normal weighted by the polygon's area.
    AreaWeighted,
    /// No sharing: each polygon's corners carry its own surface normal.
    Face,
}

impl NormalRule {
    /// Every rule, the default first.
    pub const ALL: [NormalRule; 4] = [
        NormalRule::Welded,
        NormalRule::AngleWeighted,
        NormalRule::AreaWeighted,
        NormalRule::Face,
    ];

    /// Its name in scene files.
    pub const fn name(self) -> &'static str {
        match self {
            NormalRule::Welded => "welded",
            NormalRule::AngleWeighted => "angle-weighted",
            NormalRule::AreaWeighted => "area-weighted",
            NormalRule::Face => "face",
        }
    }

    /// A short title for menus.
    pub fn title(self) -> &'static str {
        match self {
            NormalRule::Welded => "Welded (sum of the polygons' normals)",
            NormalRule::AngleWeighted => "Angle-weighted",
            NormalRule::AreaWeighted => "Area-weighted",
            NormalRule::Face => "Face (each polygon its own normal)",
        }
    }

    /// How a vertex normal comes about under this rule, in words (what
    /// `explain` says gave N).
    pub fn rule(self) -> &'static str {
        match self {
            NormalRule::Welded => {
                "welded: the normalised sum of the surface normals of the polygons sharing \
                 the vertex's position"
            }
            NormalRule::AngleWeighted => {
                "angle-weighted: the normalised sum of the surface normals of the polygons \
                 sharing the vertex's position, each times the polygon's angle at that corner"
            }
            NormalRule::AreaWeighted => {
                "area-weighted: the normalised sum of the surface normals of the polygons \
                 sharing the vertex's position, each times the polygon's area"
            }
            NormalRule::Face => {
                "face: every polygon has its own corners, each with the polygon's surface \
                 normal; nothing is shared"
            }
        }
    }

    /// The mesh to draw and its vertex normals under this rule, from a
    /// welded `mesh` and its `surface_normals` (one per polygon; zero for a
    /// degenerate polygon, which adds nothing). Only [`NormalRule::Face`]
    /// changes the mesh: it gives each polygon its own corners (so its
    /// positions repeat), in the same polygon order.
    pub fn apply(self, mesh: Mesh, surface_normals: &[Vec3]) -> (Mesh, Vec<Vec3>) {
        match self {
            NormalRule::Welded => {
                let normals = mesh.vertex_normals_from(surface_normals);
                (mesh, normals)
            }
            NormalRule::AngleWeighted => {
                let normals = weighted(&mesh, surface_normals, corner_angle);
                (mesh, normals)
            }
            NormalRule::AreaWeighted => {
                let normals = weighted(&mesh, surface_normals, |m, p, _| polygon_area(m, p));
                (mesh, normals)
            }
            NormalRule::Face => unwelded(&mesh, surface_normals),
        }
    }
}

/// The normalised sum, at each vertex, of the surface normals of the
/// polygons using it, polygon p's weighted by `weight(mesh, p, corner)`;
/// a corner repeated inside one polygon counts once.
fn weighted(
    mesh: &Mesh,
    surface_normals: &[Vec3],
    weight: impl Fn(&Mesh, usize, usize) -> f32,
) -> Vec<Vec3> {
    let mut sum = vec![Vec3::ZERO; mesh.positions.len()];
    for (p, &n) in surface_normals
        .iter()
        .enumerate()
        .take(mesh.polygon_count())
    {
        if n == Vec3::ZERO {
            continue;
        }
        let idx = mesh.polygon_indices(p);
        for (k, &j) in idx.iter().enumerate() {
            if idx[..k].contains(&j) {
                continue;
            }
            let w = weight(mesh, p, k);
            if w.is_finite() {
                sum[j as usize] += n * w;
            }
        }
    }
    sum.into_iter().map(Vec3::normalize_or_zero).collect()
}

/// Polygon `p`'s interior angle at corner `k`, in radians: between the
/// edges to the nearest corners before and after it at other vertices (so
/// a quad with a collapsed edge has its triangle's angles). Zero where an
/// edge has no length.
fn corner_angle(mesh: &Mesh, p: usize, k: usize) -> f32 {
    let idx = mesh.polygon_indices(p);
    let n = idx.len();
    let at = idx[k];
    let other = |step: usize| {
        (1..n)
            .map(|d| idx[(k + d * step) % n])
            .find(|&j| j != at)
            .map(|j| mesh.positions[j as usize])
    };
    let here = mesh.positions[at as usize];
    match (other(n - 1), other(1)) {
        (Some(prev), Some(next)) => {
            let (a, b) = (
                (prev - here).normalize_or_zero(),
                (next - here).normalize_or_zero(),
            );
            if a == Vec3::ZERO || b == Vec3::ZERO {
                0.0
            } else {
                a.dot(b).clamp(-1.0, 1.0).acos()
            }
        }
        _ => 0.0,
    }
}

/// Polygon `p`'s area: ½|e1 × e2| for a triangle, ½|d1 × d2| (its
/// diagonals) for a quad.
fn polygon_area(mesh: &Mesh, p: usize) -> f32 {
    let c: Vec<Vec3> = mesh
        .polygon_indices(p)
        .iter()
        .map(|&j| mesh.positions[j as usize])
        .collect();
    match c.as_slice() {
        [a, b, d] => 0.5 * (*b - *a).cross(*d - *a).length(),
        [a, b, d, e] => 0.5 * (*d - *a).cross(*e - *b).length(),
        _ => 0.0,
    }
}

/// `mesh` with every polygon on corners of its own, and those corners'
/// normals: the polygon's surface normal.
fn unwelded(mesh: &Mesh, surface_normals: &[Vec3]) -> (Mesh, Vec<Vec3>) {
    let mut positions = Vec::with_capacity(mesh.indices.len());
    let mut normals = Vec::with_capacity(mesh.indices.len());
    for p in 0..mesh.polygon_count() {
        let n = surface_normals.get(p).copied().unwrap_or(Vec3::ZERO);
        for &j in mesh.polygon_indices(p) {
            positions.push(mesh.positions[j as usize]);
            normals.push(n);
        }
    }
    let indices = (0..positions.len() as u32).collect();
    (
        Mesh {
            kind: mesh.kind,
            positions,
            indices,
        },
        normals,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_the_default_comes_first() {
        assert_eq!(NormalRule::ALL[0], NormalRule::default());
        for (i, a) in NormalRule::ALL.iter().enumerate() {
            for b in &NormalRule::ALL[i + 1..] {
                assert_ne!(a.name(), b.name());
            }
        }
    }

    #[test]
    fn a_right_triangle_has_the_angles_of_one() {
        let m = Mesh::from_polygons(&[vec![Vec3::ZERO, Vec3::X, Vec3::Y]]).unwrap();
        let a: Vec<f32> = (0..3).map(|k| corner_angle(&m, 0, k)).collect();
        assert!((a[0] - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((a[1] - std::f32::consts::FRAC_PI_4).abs() < 1e-6);
        assert!((a[0] + a[1] + a[2] - std::f32::consts::PI).abs() < 1e-5);
        assert!((polygon_area(&m, 0) - 0.5).abs() < 1e-7);
    }
}
