//! The four shapes (docs/MODELS.md#normals-and-shading): counts, closedness, orientation, fit,
//! exact radii, finite normals, detail limits.

use glam::Vec3;
use lightlab::geometry::{tessellate, Mesh, PolygonKind, Shape};
use lightlab::ErrorCode;
use std::collections::HashMap;

const POS: Vec3 = Vec3::new(4.0, 3.0, 6.5);
const SIZE: f32 = 1.7;

fn mesh(shape: Shape, detail: u32) -> Mesh {
    tessellate(shape, detail, POS, SIZE).unwrap()
}

/// Undirected edge → number of polygons using it (degenerate edges left out).
fn edge_use(m: &Mesh) -> HashMap<(u32, u32), usize> {
    let n = m.kind.arity();
    let mut e = HashMap::new();
    for idx in m.indices.chunks(n) {
        for k in 0..n {
            let (a, b) = (idx[k], idx[(k + 1) % n]);
            if a != b {
                *e.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
    }
    e
}

/// Directed edges used more than once: a sign of inconsistent winding.
fn repeated_directed_edges(m: &Mesh) -> usize {
    let n = m.kind.arity();
    let mut e: HashMap<(u32, u32), usize> = HashMap::new();
    for idx in m.indices.chunks(n) {
        for k in 0..n {
            let (a, b) = (idx[k], idx[(k + 1) % n]);
            if a != b {
                *e.entry((a, b)).or_insert(0) += 1;
            }
        }
    }
    e.values().filter(|&&c| c > 1).count()
}

/// Checks there is no NaN; vertex normals must be unit unless
/// `allow_zero_vertex_normals`.
fn assert_finite_normals(m: &Mesh, what: &str, allow_zero_vertex_normals: bool) {
    assert!(
        m.positions.iter().all(|p| p.is_finite()),
        "{what}: positions"
    );
    for (i, n) in m.surface_normals().iter().enumerate() {
        assert!(n.is_finite(), "{what}: surface normal {i}");
        let l = n.length();
        assert!(l == 0.0 || (l - 1.0).abs() < 1e-4, "{what}: |n| = {l}");
    }
    for (i, n) in m.vertex_normals().iter().enumerate() {
        assert!(n.is_finite(), "{what}: vertex normal {i}");
        let l = n.length();
        let ok = (l - 1.0).abs() < 1e-4 || (allow_zero_vertex_normals && l == 0.0);
        assert!(ok, "{what}: vertex normal {i} = {n}");
    }
}

/// The mesh fits [−s, s]³ around POS; returns the axes along which it
/// touches both opposite faces.
fn fit(m: &Mesh) -> Vec<usize> {
    let tol = 1e-4 * SIZE;
    let mut lo = Vec3::splat(f32::INFINITY);
    let mut hi = Vec3::splat(f32::NEG_INFINITY);
    for &p in &m.positions {
        lo = lo.min(p - POS);
        hi = hi.max(p - POS);
    }
    assert!(lo.min_element() >= -SIZE - tol, "lo {lo}");
    assert!(hi.max_element() <= SIZE + tol, "hi {hi}");
    (0..3)
        .filter(|&a| lo[a] <= -SIZE + tol && hi[a] >= SIZE - tol)
        .collect()
}

#[test]
fn exact_triangle_counts() {
    for shape in Shape::ALL {
        let mut details = vec![shape.min_detail(), shape.default_detail(), 5, 6, 10];
        details.retain(|&d| d >= shape.min_detail());
        for d in details {
            let m = mesh(shape, d);
            assert_eq!(
                m.triangle_count() as u64,
                shape.triangle_count(d),
                "{} at {d}",
                shape.name()
            );
            let kind = if shape == Shape::Sphere {
                PolygonKind::Triangle
            } else {
                PolygonKind::Quad
            };
            assert_eq!(m.kind, kind);
        }
    }
}

#[test]
fn sphere_cube_torus_closed_and_consistently_wound() {
    for shape in [Shape::Sphere, Shape::Cube, Shape::Torus] {
        for d in [shape.min_detail(), 4, 7, 16, shape.default_detail()] {
            let m = mesh(shape, d);
            let e = edge_use(&m);
            let open = e.values().filter(|&&c| c != 2).count();
            assert_eq!(
                open,
                0,
                "{} at {d}: edges not shared by exactly 2",
                shape.name()
            );
            assert_eq!(repeated_directed_edges(&m), 0, "{} at {d}", shape.name());
            assert!(m.boundary_edges().is_empty());
            // Euler characteristic: 2 for sphere and cube, 0 for a torus.
            let chi = m.positions.len() as i64 - e.len() as i64 + m.polygon_count() as i64;
            let want = if shape == Shape::Torus { 0 } else { 2 };
            assert_eq!(chi, want, "{} at {d}", shape.name());
        }
    }
}

#[test]
fn sphere_and_cube_normals_point_out() {
    for shape in [Shape::Sphere, Shape::Cube] {
        for d in [shape.min_detail(), 5, shape.default_detail()] {
            let m = mesh(shape, d);
            for i in 0..m.polygon_count() {
                let n = m.surface_normal(i);
                assert!(
                    n.dot(m.centroid(i) - POS) > 0.0,
                    "{} {d} polygon {i}",
                    shape.name()
                );
            }
            for (v, n) in m.vertex_normals().iter().enumerate() {
                assert!(n.dot(m.positions[v] - POS) > 0.0);
            }
        }
    }
}

/// The point of the torus's ring circle (radius 2s/3 in the plane y = 0
/// through POS) nearest `p`.
fn ring_point(p: Vec3) -> Vec3 {
    let q = p - POS;
    let flat = Vec3::new(q.x, 0.0, q.z).normalize();
    POS + flat * (2.0 * SIZE / 3.0)
}

#[test]
fn torus_geometry_and_outward_normals() {
    for d in [3, 4, 9, 48] {
        let m = mesh(Shape::Torus, d);
        for &p in &m.positions {
            let r = (p - ring_point(p)).length();
            assert!((r - SIZE / 3.0).abs() < 1e-5 * SIZE, "tube radius {r}");
        }
        for i in 0..m.polygon_count() {
            // The tube's centre under this quad: the mean of the ring-circle
            // points nearest its corners (robust at the coarsest details).
            let idx = m.polygon_indices(i);
            let tube_centre = idx
                .iter()
                .map(|&j| ring_point(m.positions[j as usize]))
                .sum::<Vec3>()
                / 4.0;
            let out = m.centroid(i) - tube_centre;
            assert!(m.surface_normal(i).dot(out) > 0.0, "d {d} polygon {i}");
        }
        // Axis +y: lies flat, height 2s/3.
        let ys: Vec<f32> = m.positions.iter().map(|p| p.y - POS.y).collect();
        let top = ys.iter().cloned().fold(f32::MIN, f32::max);
        assert!(top <= SIZE / 3.0 + 1e-5);
    }
}

#[test]
fn sphere_vertices_at_radius() {
    for d in [3, 4, 17, 64] {
        let m = mesh(Shape::Sphere, d);
        for &p in &m.positions {
            assert!(((p - POS).length() - SIZE).abs() < 1e-5 * SIZE);
        }
    }
}

#[test]
fn every_shape_fits_and_touches_two_opposite_faces() {
    for shape in Shape::ALL {
        // Even details: the torus then has vertices at φ = 0 and φ = π.
        for d in [4, 8, 12, shape.default_detail()] {
            let axes = fit(&mesh(shape, d));
            assert!(
                !axes.is_empty(),
                "{} at {d} touches no pair of faces",
                shape.name()
            );
            match shape {
                Shape::Sphere => assert!(axes.contains(&1)),
                Shape::Cube => assert_eq!(axes, vec![0, 1, 2]),
                Shape::Torus => assert!(axes.contains(&0)),
                Shape::Teapot => assert_eq!(axes, vec![0]),
            }
        }
        // Odd and minimum details still fit.
        fit(&mesh(shape, shape.min_detail()));
        fit(&mesh(shape, 7));
    }
}

#[test]
fn no_nan_at_any_detail() {
    for shape in Shape::ALL {
        for d in shape.min_detail()..=12 {
            // At detail 1 the teapot's handle and spout collapse into its
            // plane of symmetry (all their patch corners lie on it), so the
            // normals of their two sides cancel: zero, but never NaN.
            let coarse = shape == Shape::Teapot && d == 1;
            assert_finite_normals(&mesh(shape, d), &format!("{} at {d}", shape.name()), coarse);
        }
    }
}

#[test]
fn no_nan_at_the_largest_details() {
    for shape in Shape::ALL {
        let d = shape.max_detail();
        let m = mesh(shape, d);
        assert_eq!(m.triangle_count() as u64, shape.triangle_count(d));
        assert!(m.triangle_count() <= 2_000_000);
        assert_finite_normals(&m, &format!("{} at {d}", shape.name()), false);
    }
}

#[test]
fn detail_limits_are_errors() {
    for shape in [Shape::Sphere, Shape::Torus] {
        let e = tessellate(shape, 2, POS, SIZE).unwrap_err();
        assert_eq!(e.code(), ErrorCode::InvalidMesh);
        assert!(e.to_string().contains("at least 3"), "{e}");
    }
    let e = tessellate(Shape::Cube, 0, POS, SIZE).unwrap_err();
    assert_eq!(e.code(), ErrorCode::InvalidMesh);
    for shape in Shape::ALL {
        // The first detail over 2 million triangles, and an absurd one.
        let over = (shape.max_detail()..)
            .find(|&d| shape.triangle_count(d) > 2_000_000)
            .unwrap();
        for d in [over, u32::MAX / 2] {
            let e = tessellate(shape, d, POS, SIZE).unwrap_err();
            assert_eq!(e.code(), ErrorCode::InvalidMesh, "{} at {d}", shape.name());
            assert!(e.to_string().contains("2000000"), "{e}");
        }
    }
}

#[test]
fn default_detail_is_used_when_none() {
    for shape in Shape::ALL {
        let o = lightlab::scene::defaults::object(shape, Vec3::splat(10.0));
        assert_eq!(o.detail, None);
        let m = o.tessellate().unwrap();
        assert_eq!(
            m.triangle_count() as u64,
            shape.triangle_count(shape.default_detail())
        );
    }
}
