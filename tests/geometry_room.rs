//! The room's six surfaces (docs/MODELS.md#conventions): inward normals, exact coverage.

use glam::Vec3;
use lightlab::geometry::{room_meshes, Wall, ROOM_SUBDIVISIONS};

#[test]
fn six_meshes_with_inward_normals_covering_each_wall() {
    let size = Vec3::new(10.0, 6.0, 8.0);
    let centre = size * 0.5;
    let meshes = room_meshes(size, ROOM_SUBDIVISIONS);
    assert_eq!(meshes.len(), 6);
    let n = ROOM_SUBDIVISIONS as usize;
    for (wall, mesh) in Wall::ALL.iter().zip(&meshes) {
        assert_eq!(mesh.polygon_count(), n * n, "{}", wall.name());
        assert_eq!(mesh.positions.len(), (n + 1) * (n + 1));
        let mut area = 0.0;
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for p in &mesh.positions {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        for i in 0..mesh.polygon_count() {
            let normal = mesh.surface_normal(i);
            assert!((normal - wall.normal()).length() < 1e-6, "{}", wall.name());
            // Inward: towards the room centre.
            assert!(normal.dot(centre - mesh.centroid(i)) > 0.0);
            let idx = mesh.polygon_indices(i);
            let p: Vec<Vec3> = idx.iter().map(|&j| mesh.positions[j as usize]).collect();
            area += 0.5
                * ((p[1] - p[0]).cross(p[2] - p[0]).length()
                    + (p[2] - p[0]).cross(p[3] - p[0]).length());
        }
        for v in mesh.vertex_normals() {
            assert!((v - wall.normal()).length() < 1e-6);
        }
        // The mesh spans the wall exactly: bounds are the room's bounds with
        // the wall's own axis collapsed.
        let a = wall.normal().abs();
        let axis = if a.x > 0.5 {
            0
        } else if a.y > 0.5 {
            1
        } else {
            2
        };
        let at = if wall.normal()[axis] > 0.0 {
            0.0
        } else {
            size[axis]
        };
        let mut want_lo = Vec3::ZERO;
        let mut want_hi = size;
        want_lo[axis] = at;
        want_hi[axis] = at;
        assert_eq!(lo, want_lo, "{}", wall.name());
        assert_eq!(hi, want_hi, "{}", wall.name());
        let mut dims = size;
        dims[axis] = 1.0;
        let want_area = dims.x * dims.y * dims.z;
        assert!(
            (area - want_area).abs() < 1e-3 * want_area,
            "{}",
            wall.name()
        );
    }
}

#[test]
fn wall_names() {
    let names: Vec<&str> = Wall::ALL.iter().map(|w| w.name()).collect();
    assert_eq!(
        names,
        [
            "floor",
            "ceiling",
            "left wall",
            "right wall",
            "back wall",
            "front wall"
        ]
    );
    assert_eq!(Wall::Floor.normal(), Vec3::Y);
    assert_eq!(Wall::Ceiling.normal(), Vec3::NEG_Y);
    assert_eq!(Wall::Left.normal(), Vec3::X);
    assert_eq!(Wall::Right.normal(), Vec3::NEG_X);
    assert_eq!(Wall::Back.normal(), Vec3::Z);
    assert_eq!(Wall::Front.normal(), Vec3::NEG_Z);
}

#[test]
fn zero_subdivisions_still_gives_one_quad() {
    let meshes = room_meshes(Vec3::splat(10.0), 0);
    assert!(meshes.iter().all(|m| m.polygon_count() == 1));
}
