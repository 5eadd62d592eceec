//! NormalMap (docs/MODELS.md#normals-and-shading): Flat gives each polygon's surface normal; Gouraud
//! and Phong give, at a vertex, the normalised sum of the surface normals of
//! all polygons sharing that position, interpolated (and renormalised)
//! inside a polygon. Expected values are worked out by hand.

mod common;

use glam::Vec3;
use lightlab::geometry::{Mesh, NormalMap, Polygon};
use lightlab::scene::{Material, Object, ShadingModel, Shape};

use common::{close, vec3 as v};

const MODELS: [ShadingModel; 3] = [
    ShadingModel::Flat,
    ShadingModel::Gouraud,
    ShadingModel::Phong,
];
const SMOOTH: [ShadingModel; 2] = [ShadingModel::Gouraud, ShadingModel::Phong];

fn object(shape: Shape, detail: u32) -> Object {
    Object {
        shape,
        position: Vec3::ZERO,
        size: 1.0,
        material: Material::default(),
        detail: Some(detail),
        normals: Default::default(),
    }
}

/// Three triangles meeting at the origin O: two in the plane z = 0 facing
/// +z, one in the plane x = 0 facing +x.
///
/// T0 = O, (0,1,0), (−1,0,0): (0,1,0) × (−1,0,0) = (0,0,1).
/// T1 = O, (−1,0,0), (0,−1,0): (−1,0,0) × (0,−1,0) = (0,0,1).
/// T2 = O, (0,1,0), (0,0,1): (0,1,0) × (0,0,1) = (1,0,0).
///
/// Vertex normals (normalised sums over the polygons at each position):
/// O: 2·(0,0,1) + (1,0,0) → (1,0,2)/√5 — a sum over polygons, not an
/// average of distinct directions, which would give (1,0,1)/√2;
/// (0,1,0): T0 + T2 → (1,0,1)/√2; (−1,0,0): T0 + T1 → (0,0,1);
/// (0,−1,0): T1 → (0,0,1); (0,0,1): T2 → (1,0,0).
fn roof() -> Mesh {
    let o = Vec3::ZERO;
    Mesh::new(&[
        Polygon::new(&[o, Vec3::Y, Vec3::NEG_X]).unwrap(),
        Polygon::new(&[o, Vec3::NEG_X, Vec3::NEG_Y]).unwrap(),
        Polygon::new(&[o, Vec3::Y, Vec3::Z]).unwrap(),
    ])
    .unwrap()
}

fn roof_vertex_normal(p: Vec3) -> Vec3 {
    let s5 = 5f32.sqrt();
    let s2 = 2f32.sqrt();
    match (p.x as i32, p.y as i32, p.z as i32) {
        (0, 0, 0) => v(1. / s5, 0., 2. / s5),
        (0, 1, 0) => v(1. / s2, 0., 1. / s2),
        (-1, 0, 0) | (0, -1, 0) => Vec3::Z,
        (0, 0, 1) => Vec3::X,
        _ => panic!("not a roof vertex: {p}"),
    }
}

#[test]
fn roof_vertex_normals_are_normalised_sums() {
    let m = roof();
    let want_surface = [Vec3::Z, Vec3::Z, Vec3::X];
    for model in MODELS {
        let nm = NormalMap::new(&m, model);
        assert_eq!(nm.model(), model);
        for (i, w) in want_surface.iter().enumerate() {
            assert!(
                close(nm.surface_normal(i), *w, 1e-7),
                "{model:?} polygon {i}"
            );
        }
        for (k, &p) in m.vertices().iter().enumerate() {
            assert!(
                close(nm.vertex_normal(k), roof_vertex_normal(p), 1e-6),
                "{p}"
            );
        }
        for (i, &surface) in want_surface.iter().enumerate() {
            let corners = m.polygon(i).points().to_vec();
            let got = nm.corner_normals(i);
            for (k, &c) in corners.iter().enumerate() {
                let want = if model == ShadingModel::Flat {
                    surface
                } else {
                    roof_vertex_normal(c)
                };
                assert!(
                    close(got[k], want, 1e-6),
                    "{model:?} polygon {i} corner {c}"
                );
                // At a corner the normal is the corner's.
                assert!(
                    close(nm.normal_at(i, c), want, 1e-6),
                    "{model:?} {i} at {c}"
                );
            }
        }
    }
}

#[test]
fn roof_interior_normals_interpolate_and_renormalise() {
    let m = roof();
    let s5 = 5f32.sqrt();
    let s2 = 2f32.sqrt();
    // T0's centroid: the mean of O's (1,0,2)/√5, (0,1,0)'s (1,0,1)/√2 and
    // (−1,0,0)'s (0,0,1), normalised.
    let mean = (v(1. / s5, 0., 2. / s5) + v(1. / s2, 0., 1. / s2) + Vec3::Z) / 3.0;
    let want = mean / mean.length();
    let c = v(0., 1., 0.) / 3.0 + v(-1., 0., 0.) / 3.0;
    for model in SMOOTH {
        let nm = NormalMap::new(&m, model);
        let n = nm.normal_at(0, c);
        assert!(close(n, want, 1e-6), "{model:?}: {n} vs {want}");
        // Halfway along the edge O–(0,1,0): the two corners' normals only.
        let half = (v(1. / s5, 0., 2. / s5) + v(1. / s2, 0., 1. / s2)) * 0.5;
        let n = nm.normal_at(0, v(0., 0.5, 0.));
        assert!(close(n, half / half.length(), 1e-6), "{model:?}: {n}");
        // On T1 = O, (−1,0,0), (0,−1,0) the point (−0.2, −0.3, 0) has
        // weights 0.5, 0.2, 0.3; the last two corners' normals are +z.
        let mix = v(1. / s5, 0., 2. / s5) * 0.5 + Vec3::Z * 0.5;
        let n = nm.normal_at(1, v(-0.2, -0.3, 0.));
        assert!(close(n, mix / mix.length(), 1e-6), "{model:?}: {n}");
        // A point off the polygon is taken to its nearest point on it.
        assert!(close(nm.normal_at(0, c + v(0., 0., 7.)), want, 1e-6));
    }
    let flat = NormalMap::new(&m, ShadingModel::Flat);
    assert_eq!(flat.normal_at(0, c), Vec3::Z);
    assert_eq!(flat.normal_at(2, v(0., 0.2, 0.2)), Vec3::X);
}

#[test]
fn degenerate_polygons_add_nothing_and_never_give_nan() {
    let o = Vec3::ZERO;
    let mut polys = roof().surfaces();
    // A zero-area triangle at O: collinear corners.
    polys.push(Polygon::new(&[o, v(1., 1., 1.), v(2., 2., 2.)]).unwrap());
    let m = Mesh::new(&polys).unwrap();
    for model in MODELS {
        let nm = NormalMap::new(&m, model);
        assert_eq!(nm.surface_normal(3), Vec3::ZERO);
        let k = m.vertex_index(o).unwrap() as usize;
        assert!(
            close(nm.vertex_normal(k), roof_vertex_normal(o), 1e-6),
            "{model:?}"
        );
        // The degenerate triangle's own other corners touch no real polygon.
        let lone = m.vertex_index(v(1., 1., 1.)).unwrap() as usize;
        assert_eq!(nm.vertex_normal(lone), Vec3::ZERO);
        for p in [o, v(1., 1., 1.), v(0.5, 0.5, 0.5), v(3., -1., 2.)] {
            assert!(nm.normal_at(3, p).is_finite(), "{model:?} at {p}");
        }
        // Flat lists only polygons that carry a normal.
        if model == ShadingModel::Flat {
            assert_eq!(nm.entries().len(), 9);
        }
        assert!(nm
            .entries()
            .iter()
            .all(|(p, n)| p.is_finite() && n.is_finite()));
    }
}

#[test]
fn flat_gives_the_face_normal() {
    // The cube: each polygon's normal is its face's axis, wherever asked.
    let m = object(Shape::Cube, 3).tessellate().unwrap();
    let nm = NormalMap::new(&m, ShadingModel::Flat);
    for i in 0..m.polygon_count() {
        let c = m.centroid(i);
        // The face is the axis on which the centroid is at ±1.
        let axis = (0..3).find(|&a| (c[a].abs() - 1.0).abs() < 1e-6).unwrap();
        let mut want = Vec3::ZERO;
        want[axis] = c[axis].signum();
        assert_eq!(nm.normal_at(i, c), want, "polygon {i}");
        for &p in m.polygon(i).points() {
            assert_eq!(nm.normal_at(i, p), want);
            assert_eq!(nm.normal_at(i, p * 3.0), want, "off the polygon");
        }
        assert!(nm.corner_normals(i).iter().all(|&n| n == want));
    }
    // The sphere's triangles: the normalised cross product of two edges,
    // computed here in f64.
    let m = object(Shape::Sphere, 16).tessellate().unwrap();
    let nm = NormalMap::new(&m, ShadingModel::Flat);
    for i in 0..m.polygon_count() {
        let p: Vec<[f64; 3]> = m
            .polygon(i)
            .points()
            .iter()
            .map(|q| [q.x as f64, q.y as f64, q.z as f64])
            .collect();
        let e1 = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]];
        let e2 = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let want = v((n[0] / l) as f32, (n[1] / l) as f32, (n[2] / l) as f32);
        let got = nm.normal_at(i, m.centroid(i));
        assert!(close(got, want, 1e-5), "triangle {i}: {got} vs {want}");
        assert!(want.dot(m.centroid(i)) > 0.0, "outward");
    }
}

#[test]
fn cube_smooth_normals() {
    let k = 1.0 / 3f32.sqrt();
    let h = 1.0 / 2f32.sqrt();
    for detail in [1u32, 2, 3] {
        let m = object(Shape::Cube, detail).tessellate().unwrap();
        for model in SMOOTH {
            let nm = NormalMap::new(&m, model);
            for (j, &p) in m.vertices().iter().enumerate() {
                let on = p.abs().cmpgt(Vec3::splat(0.999)).bitmask().count_ones();
                let want = match on {
                    // A corner: one polygon of each of three faces → the diagonal.
                    3 => p.signum() * k,
                    // On an edge between two faces, as many polygons of each.
                    2 => {
                        let mut w = Vec3::ZERO;
                        for a in 0..3 {
                            if p[a].abs() > 0.999 {
                                w[a] = p[a].signum() * h;
                            }
                        }
                        w
                    }
                    // Inside a face: that face's normal.
                    _ => {
                        let a = (0..3).find(|&a| p[a].abs() > 0.999).unwrap();
                        let mut w = Vec3::ZERO;
                        w[a] = p[a].signum();
                        w
                    }
                };
                assert!(
                    close(nm.vertex_normal(j), want, 1e-6),
                    "detail {detail} at {p}"
                );
            }
        }
    }
    // Detail 1, Phong: the face centre interpolates four diagonals to the
    // face normal; an edge's midpoint, two diagonals to (1,0,1)/√2.
    let m = object(Shape::Cube, 1).tessellate().unwrap();
    let nm = NormalMap::new(&m, ShadingModel::Phong);
    let (top, n) = nm.normal_near(v(0., 1.5, 0.)).unwrap();
    assert_eq!(m.surface_normal(top), Vec3::Y);
    assert!(close(n, Vec3::Y, 1e-6), "{n}");
    let (i, n) = nm.normal_near(v(1.0, 0.0, 1.0)).unwrap();
    assert!(close(n, v(h, 0., h), 1e-6), "polygon {i}: {n}");
    // A quarter of the way along the top face's diagonal from (1,1,1).
    let (_, n) = nm.normal_near(v(0.5, 1.2, 0.5)).unwrap();
    // Weights 3/4 at (1,1,1) and 1/4 at (−1,1,−1): (0.5, 1, 0.5)/√3 → normalised.
    let want = v(0.5, 1., 0.5) / v(0.5, 1., 0.5).length();
    assert!(close(n, want, 1e-6), "{n} vs {want}");
}

#[test]
fn entries_are_the_point_normal_pairs() {
    let m = object(Shape::Cube, 1).tessellate().unwrap();
    let flat = NormalMap::new(&m, ShadingModel::Flat).entries();
    assert_eq!(flat.len(), 24, "4 corners × 6 faces");
    for (p, n) in &flat {
        // The corner lies on the face the normal names.
        assert!((p.dot(*n) - 1.0).abs() < 1e-6, "{p} {n}");
        assert_eq!(n.abs().max_element(), 1.0);
    }
    for model in SMOOTH {
        let e = NormalMap::new(&m, model).entries();
        assert_eq!(e.len(), 8, "one per welded corner");
        for (p, n) in e {
            assert!(close(n, p.signum() / 3f32.sqrt(), 1e-6), "{p}: {n}");
        }
    }
}

#[test]
fn sphere_smooth_normals_are_radial_and_poles_exact() {
    let m = object(Shape::Sphere, 64).tessellate().unwrap();
    for model in SMOOTH {
        let nm = NormalMap::new(&m, model);
        for (j, &p) in m.vertices().iter().enumerate() {
            let n = nm.vertex_normal(j);
            assert!((n.length() - 1.0).abs() < 1e-5);
            // The ideal normal is p itself (unit sphere); by symmetry the
            // poles' fans sum to exactly ±y.
            assert!(
                n.dot(p) > 0.9998,
                "{p}: {n} ({}°)",
                n.dot(p).acos().to_degrees()
            );
            if p.y.abs() == 1.0 {
                assert!(close(n, p, 1e-6), "pole {p}: {n}");
            }
        }
    }
}

#[test]
fn teapot_poles_and_every_polygon_give_finite_normals() {
    for detail in [1u32, 2, 8] {
        let m = object(Shape::Teapot, detail).tessellate().unwrap();
        let (lo, hi) = m
            .vertices()
            .iter()
            .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(a, b), &p| {
                (a.min(p), b.max(p))
            });
        for model in MODELS {
            let nm = NormalMap::new(&m, model);
            let mut pole_polygons = 0;
            for i in 0..m.polygon_count() {
                let poly = m.polygon(i);
                let pts = poly.points();
                let at_pole = pts.iter().any(|p| p.y == hi.y || p.y == lo.y);
                pole_polygons += at_pole as usize;
                let mut probes = vec![poly.centroid()];
                probes.extend_from_slice(pts);
                probes.push((pts[0] + pts[1]) * 0.5);
                probes.push((pts[1] + pts[2]) * 0.5);
                // At detail 1 the spout's two tip patches collapse to a line
                // (their four corners are collinear): zero area, so no normal
                // (docs/MODELS.md#normals-and-shading). Every other polygon, the poles' included, has one.
                let degenerate = m.surface_normal(i) == Vec3::ZERO;
                assert!(
                    !degenerate || (detail == 1 && !at_pole),
                    "detail {detail} polygon {i}"
                );
                for p in probes {
                    let n = nm.normal_at(i, p);
                    assert!(
                        n.is_finite(),
                        "detail {detail} {model:?} polygon {i} at {p}: {n}"
                    );
                    if !degenerate {
                        assert!(
                            (n.length() - 1.0).abs() < 1e-4,
                            "detail {detail} {model:?} polygon {i} (pole {at_pole}) at {p}: {n}"
                        );
                    }
                }
            }
            assert!(
                pole_polygons >= 8,
                "detail {detail}: {pole_polygons} pole polygons"
            );
            // The normal at the poles themselves.
            if model != ShadingModel::Flat {
                // The poles are the highest and lowest vertices (the axis is
                // not at x = 0: the teapot is centred on its bounding box).
                let top = *m.vertices().iter().find(|p| p.y == hi.y).unwrap();
                let (_, n) = nm.normal_near(top).unwrap();
                assert!(n.is_finite() && n.y > 0.99, "detail {detail} lid pole: {n}");
                let bottom = *m.vertices().iter().find(|p| p.y == lo.y).unwrap();
                let (_, n) = nm.normal_near(bottom).unwrap();
                assert!(
                    n.is_finite() && n.y < -0.99,
                    "detail {detail} bottom pole: {n}"
                );
            }
            assert!(nm
                .entries()
                .iter()
                .all(|(p, n)| p.is_finite() && n.is_finite()));
        }
    }
}
