//! The cube (docs/MODELS.md#normals-and-shading).

use glam::Vec3;
use lightlab::geometry::shapes::unit_shape;
use lightlab::geometry::{tessellate, PolygonKind, Shape};
use std::collections::HashMap;

fn cube(detail: u32, position: Vec3, size: f32) -> lightlab::geometry::Mesh {
    tessellate(Shape::Cube, detail, position, size).unwrap()
}

#[test]
fn counts_closed_outward() {
    for detail in [1, 2, 3, 7] {
        let m = cube(detail, Vec3::new(5.0, 2.0, 3.0), 1.5);
        assert_eq!(m.kind, PolygonKind::Quad);
        assert_eq!(
            m.triangle_count() as u64,
            Shape::Cube.triangle_count(detail)
        );
        let d = detail as usize;
        // Welded: V − E + F = 2 with V = 6d² + 2 for a closed grid cube.
        assert_eq!(m.positions.len(), 6 * d * d + 2);
        let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
        for i in 0..m.polygon_count() {
            let idx = m.polygon_indices(i);
            for k in 0..4 {
                let (a, b) = (idx[k], idx[(k + 1) % 4]);
                *edges.entry((a.min(b), a.max(b))).or_default() += 1;
            }
            let n = m.surface_normal(i);
            assert!(n.dot(m.centroid(i) - Vec3::new(5.0, 2.0, 3.0)) > 0.0);
            // Axis-aligned face normal.
            assert!((n.abs().max_element() - 1.0).abs() < 1e-6);
        }
        assert!(edges.values().all(|&c| c == 2));
        for p in &m.positions {
            let q = (*p - Vec3::new(5.0, 2.0, 3.0)) / 1.5;
            assert!(q.abs().max_element() <= 1.0 + 1e-6);
            assert!((q.abs().max_element() - 1.0).abs() < 1e-5, "on the surface");
        }
    }
}

#[test]
fn corner_normal_is_the_diagonal() {
    let m = unit_shape(Shape::Cube, 3).unwrap();
    let normals = m.vertex_normals();
    let i = m.positions.iter().position(|&p| p == Vec3::ONE).unwrap();
    assert!((normals[i] - Vec3::ONE / 3f32.sqrt()).length() < 1e-6);
    let j = m.positions.iter().position(|&p| p == -Vec3::ONE).unwrap();
    assert!((normals[j] + Vec3::ONE / 3f32.sqrt()).length() < 1e-6);
}
