//! Mesh queries (docs/MODELS.md#normals-and-shading): surfaces, edges, vertices, polygons at
//! a vertex, polygon and point membership, and `intersect(ray)` checked
//! against analytic ray–sphere and ray–box intersections (computed here in
//! f64, independently of the mesh code).

mod common;

use glam::Vec3;
use lightlab::geometry::{Mesh, Polygon, PolygonKind, Ray, RAY_T_MIN};
use lightlab::scene::{Material, Object, Shape};
use lightlab::ErrorCode;

use common::{add, dot, mul, norm, sub, v as d3, vec3 as v, V};

fn poly(p: &[Vec3]) -> Polygon {
    Polygon::new(p).unwrap()
}

fn object(shape: Shape, position: Vec3, size: f32, detail: u32) -> Object {
    Object {
        shape,
        position,
        size,
        material: Material::default(),
        detail: Some(detail),
        normals: Default::default(),
    }
}

/// A deterministic generator (xorshift64*), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    /// A uniformly distributed unit vector.
    fn unit(&mut self) -> [f64; 3] {
        loop {
            let p = [
                self.range(-1., 1.),
                self.range(-1., 1.),
                self.range(-1., 1.),
            ];
            let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            if l > 1e-3 && l <= 1.0 {
                return [p[0] / l, p[1] / l, p[2] / l];
            }
        }
    }
}

fn f3(a: V) -> Vec3 {
    Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

/// The cube [−1, 1]³ built by hand: 8 corners, 6 quads wound
/// counter-clockwise seen from outside.
fn hand_cube() -> Vec<Polygon> {
    let c = |x: f32, y: f32, z: f32| v(x, y, z);
    vec![
        // +x: seen from +x, (y, z) go counter-clockwise as (−,−) (+,−) (+,+) (−,+).
        poly(&[
            c(1., -1., -1.),
            c(1., 1., -1.),
            c(1., 1., 1.),
            c(1., -1., 1.),
        ]),
        poly(&[
            c(-1., -1., -1.),
            c(-1., -1., 1.),
            c(-1., 1., 1.),
            c(-1., 1., -1.),
        ]),
        poly(&[
            c(-1., 1., -1.),
            c(-1., 1., 1.),
            c(1., 1., 1.),
            c(1., 1., -1.),
        ]),
        poly(&[
            c(-1., -1., -1.),
            c(1., -1., -1.),
            c(1., -1., 1.),
            c(-1., -1., 1.),
        ]),
        poly(&[
            c(-1., -1., 1.),
            c(1., -1., 1.),
            c(1., 1., 1.),
            c(-1., 1., 1.),
        ]),
        poly(&[
            c(-1., -1., -1.),
            c(-1., 1., -1.),
            c(1., 1., -1.),
            c(1., -1., -1.),
        ]),
    ]
}

/// The regular tetrahedron on alternate corners of [−1, 1]³.
fn hand_tetrahedron() -> Vec<Polygon> {
    let a = v(1., 1., 1.);
    let b = v(1., -1., -1.);
    let c = v(-1., 1., -1.);
    let d = v(-1., -1., 1.);
    vec![
        poly(&[a, b, c]),
        poly(&[a, d, b]),
        poly(&[a, c, d]),
        poly(&[b, d, c]),
    ]
}

#[test]
fn hand_cube_counts_and_normals() {
    let faces = hand_cube();
    let m = Mesh::new(&faces).unwrap();
    assert_eq!(m.kind, PolygonKind::Quad);
    assert_eq!(m.surfaces(), faces, "surfaces come back as given");
    assert_eq!(m.vertices().len(), 8, "24 corners weld to 8");
    assert_eq!(m.edges().len(), 12);
    assert!(m.boundary_edges().is_empty(), "closed");
    for (a, b) in m.edge_segments() {
        assert!(
            ((b - a).length() - 2.0).abs() < 1e-6,
            "every edge has length 2"
        );
        // An edge of the cube changes exactly one coordinate.
        assert_eq!(
            (b - a).abs().cmpgt(Vec3::splat(0.5)).bitmask().count_ones(),
            1
        );
    }
    // The cube corner: 3 faces.
    for &p in m.vertices() {
        assert_eq!(m.polygons_at(p), 3, "{p}");
        assert_eq!(m.polygons_sharing(p).len(), 3);
    }
    assert_eq!(m.polygons_sharing(v(1., 1., 1.)), vec![0, 2, 4]);
    assert_eq!(m.polygons_at(v(0., 0., 0.)), 0, "not a vertex");
    assert_eq!(
        m.polygons_at(v(1., 1., 0.999_999)),
        0,
        "near a vertex is not one"
    );
    // Each face's normal points out along its axis.
    let want = [
        Vec3::X,
        Vec3::NEG_X,
        Vec3::Y,
        Vec3::NEG_Y,
        Vec3::Z,
        Vec3::NEG_Z,
    ];
    for (i, w) in want.iter().enumerate() {
        assert_eq!(m.surface_normal(i), *w, "face {i}");
        assert_eq!(faces[i].surface_normal(), *w, "face {i}");
    }
}

#[test]
fn hand_tetrahedron_and_octahedron_counts() {
    let m = Mesh::new(&hand_tetrahedron()).unwrap();
    assert_eq!(
        (m.vertices().len(), m.edges().len(), m.polygon_count()),
        (4, 6, 4)
    );
    for &p in m.vertices() {
        assert_eq!(m.polygons_at(p), 3);
    }
    // Outward: the normal points away from the centre.
    for i in 0..4 {
        assert!(m.surface_normal(i).dot(m.centroid(i)) > 0.0);
    }
    // The octahedron: 4 triangles at each of its 6 corners.
    let ax = [Vec3::X, Vec3::Y, Vec3::Z];
    let mut faces = Vec::new();
    for sx in [1.0f32, -1.0] {
        for sy in [1.0f32, -1.0] {
            for sz in [1.0f32, -1.0] {
                let (a, b, c) = (ax[0] * sx, ax[1] * sy, ax[2] * sz);
                // Counter-clockwise from outside iff the octant has an even
                // number of negative signs.
                if sx * sy * sz > 0.0 {
                    faces.push(poly(&[a, b, c]));
                } else {
                    faces.push(poly(&[a, c, b]));
                }
            }
        }
    }
    let m = Mesh::new(&faces).unwrap();
    assert_eq!((m.vertices().len(), m.edges().len()), (6, 12));
    for &p in m.vertices() {
        assert_eq!(m.polygons_at(p), 4, "{p}");
    }
    for i in 0..8 {
        let n = m.surface_normal(i);
        let c = m.centroid(i);
        assert!((n - c.normalize()).length() < 1e-6, "face {i}: {n} vs {c}");
    }
}

#[test]
fn tessellated_cube_and_sphere_counts() {
    for d in [1u32, 2, 3, 5] {
        let m = object(Shape::Cube, Vec3::ZERO, 1.0, d)
            .tessellate()
            .unwrap();
        let n = d as usize;
        // V = 6n² + 2 (Euler with F = 6n², E = 12n²).
        assert_eq!(m.vertices().len(), 6 * n * n + 2, "detail {d}");
        assert_eq!(m.edges().len(), 12 * n * n, "detail {d}");
        for corner in [v(1., 1., 1.), v(-1., 1., -1.), v(1., -1., -1.)] {
            assert_eq!(m.polygons_at(corner), 3, "detail {d} corner {corner}");
        }
        if d == 2 {
            // On a cube edge (between two faces): 2 quads per face.
            assert_eq!(m.polygons_at(v(1., 0., 1.)), 4);
            // A face centre: 4 quads.
            assert_eq!(m.polygons_at(v(0., 0., 1.)), 4);
        }
    }
    let (segments, rings) = (12usize, 6usize);
    let m = object(Shape::Sphere, Vec3::ZERO, 1.0, segments as u32)
        .tessellate()
        .unwrap();
    assert_eq!(m.vertices().len(), segments * (rings - 1) + 2);
    // Each pole is a fan of `segments` triangles. A vertex of the ring next
    // to a pole has 2 fan triangles and 3 of the quad row below it (split
    // along one diagonal); every other vertex is in the regular triangle
    // grid: 6.
    assert_eq!(m.polygons_at(Vec3::Y), segments);
    assert_eq!(m.polygons_at(Vec3::NEG_Y), segments);
    let ring1 = (std::f32::consts::PI / rings as f32).cos();
    for &p in m.vertices() {
        let want = if p.y.abs() > 0.999 {
            segments
        } else if (p.y.abs() - ring1).abs() < 1e-4 {
            5
        } else {
            6
        };
        assert_eq!(m.polygons_at(p), want, "{p}");
    }
    // Euler: V − E + F = 2 for the closed sphere.
    let (nv, ne, nf) = (m.vertices().len(), m.edges().len(), m.polygon_count());
    assert_eq!(nv + nf, ne + 2);
}

#[test]
fn welding_shares_positions() {
    // Two triangles given separately share an edge by position only.
    let m = Mesh::from_polygons(&[
        vec![v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)],
        vec![v(1., 0., 0.), v(1., 1., 0.), v(0., 1., 0.)],
    ])
    .unwrap();
    assert_eq!(m.vertices().len(), 4);
    assert_eq!(m.edges().len(), 5);
    assert_eq!(m.boundary_edges().len(), 4);
    assert_eq!(m.polygons_at(v(1., 0., 0.)), 2);
    assert_eq!(m.polygons_at(v(0., 0., 0.)), 1);
    // −0 and +0 are one position.
    let m = Mesh::from_polygons(&[
        vec![v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)],
        vec![v(-0., 0., -0.), v(0., -1., 0.), v(1., 0., 0.)],
    ])
    .unwrap();
    assert_eq!(m.vertices().len(), 4);
}

#[test]
fn polygon_membership() {
    let faces = hand_cube();
    let m = Mesh::new(&faces).unwrap();
    for f in &faces {
        assert!(m.contains_polygon(f));
        // Any starting corner: the same polygon.
        let p = f.points();
        for s in 1..4 {
            let rotated: Vec<Vec3> = (0..4).map(|k| p[(k + s) % 4]).collect();
            assert!(m.contains_polygon(&poly(&rotated)), "rotation {s}");
        }
        // Reversed: it faces the other way, so it is not the mesh's polygon.
        let reversed: Vec<Vec3> = p.iter().rev().copied().collect();
        assert!(!m.contains_polygon(&poly(&reversed)));
    }
    // Right corners in the wrong order (a bow tie).
    let p = faces[0].points();
    assert!(!m.contains_polygon(&poly(&[p[0], p[2], p[1], p[3]])));
    // A triangle is never in a quad mesh, even with a face's corners.
    assert!(!m.contains_polygon(&poly(&p[..3])));
    // A moved face is not in it.
    let moved: Vec<Vec3> = p.iter().map(|&q| q + v(0., 0., 1e-3)).collect();
    assert!(!m.contains_polygon(&poly(&moved)));
}

#[test]
fn points_on_the_mesh() {
    let m = Mesh::new(&hand_cube()).unwrap();
    let mut rng = Rng(7);
    for _ in 0..500 {
        // A random point on a random face: on the mesh.
        let axis = (rng.next() * 3.0) as usize % 3;
        let sign = if rng.next() < 0.5 { -1.0 } else { 1.0 };
        let mut p = [rng.range(-1., 1.), rng.range(-1., 1.), rng.range(-1., 1.)];
        p[axis] = sign;
        let p = f3(p);
        assert!(m.contains_point(p, 1e-6), "{p}");
        // Pushed 0.01 out along the face normal: off the mesh at 1e-3, on at 0.02.
        let mut n = Vec3::ZERO;
        n[axis] = sign as f32;
        let off = p + n * 0.01;
        assert!(!m.contains_point(off, 1e-3), "{off}");
        assert!(m.contains_point(off, 0.02), "{off}");
        let (_, d) = m.nearest_polygon(off).unwrap();
        assert!((d - 0.01).abs() < 1e-5, "{off}: {d}");
    }
    // Inside and outside the cube, away from the faces.
    assert!(!m.contains_point(Vec3::ZERO, 0.5));
    assert!(m.contains_point(Vec3::ZERO, 1.0 + 1e-6));
    assert!(!m.contains_point(v(3., 0., 0.), 1.9));
    assert!(m.contains_point(v(3., 0., 0.), 2.0 + 1e-6));
    assert!(!m.contains_point(v(f32::NAN, 0., 0.), 1.0));
    // Exactly at a corner and on an edge.
    assert!(m.contains_point(v(1., 1., 1.), 0.0));
    assert!(m.contains_point(v(1., 0.3, -1.), 0.0));
}

// ------------------------------------------------------------- intersect

/// Distance along the unit ray to the ideal sphere, entering (or `None`).
fn ray_sphere(o: V, d: V, c: V, r: f64) -> Option<f64> {
    let oc = sub(o, c);
    let b = dot(oc, d);
    let disc = b * b - (dot(oc, oc) - r * r);
    if disc < 0.0 {
        return None;
    }
    let t = -b - disc.sqrt();
    (t > 0.0).then_some(t)
}

/// The worst radial depth of any point of a mesh whose corners lie on a
/// sphere of radius r around c: a point P = Σ wᵢ vᵢ of a polygon with unit
/// corner directions vᵢ has |P|² = Σ wᵢ wⱼ (vᵢ·vⱼ) ≥ min vᵢ·vⱼ = cos θ, θ the
/// widest angle between two corners of one polygon. So every point of the
/// mesh is at least r·√cos θ from c.
fn inner_radius(m: &Mesh, c: V, r: f64) -> f64 {
    let mut min_cos = 1.0f64;
    for i in 0..m.polygon_count() {
        let dirs: Vec<V> = m
            .polygon(i)
            .points()
            .iter()
            .map(|&p| norm(sub(d3(p), c)))
            .collect();
        for a in &dirs {
            for b in &dirs {
                min_cos = min_cos.min(dot(*a, *b));
            }
        }
    }
    r * min_cos.sqrt()
}

#[test]
fn intersect_agrees_with_the_analytic_sphere() {
    for (centre, size, detail, seed) in [
        (v(0., 0., 0.), 1.0f32, 24u32, 1u64),
        (v(5., 4., 6.), 1.5, 64, 2),
        (v(2., 8., 3.), 0.25, 9, 3),
    ] {
        let m = object(Shape::Sphere, centre, size, detail)
            .tessellate()
            .unwrap();
        let (c, r) = (d3(centre), size as f64);
        // The premise of the bound: every corner is on the ideal sphere.
        for &p in m.vertices() {
            let e = (dot(sub(d3(p), c), sub(d3(p), c)).sqrt() - r).abs();
            assert!(
                e < 1e-5 * r.max(1.0) * 10.0,
                "corner {p} off the sphere by {e}"
            );
        }
        let r_in = inner_radius(&m, c, r);
        assert!(
            r_in < r && r_in > if detail >= 24 { 0.95 * r } else { 0.5 * r },
            "detail {detail}: inner radius {r_in}"
        );
        let slack = 1e-5 * (1.0 + c.iter().fold(r, |a, x| a.max(x.abs())));
        let mut rng = Rng(seed);
        let (mut hits, mut misses) = (0, 0);
        for k in 0..3000 {
            let origin = add(c, mul(rng.unit(), r * rng.range(1.5, 6.0)));
            let target = add(c, mul(rng.unit(), r * rng.range(0.0, 1.4)));
            let ray = Ray::new(f3(origin), f3(sub(target, origin))).unwrap();
            let (o, d) = (d3(ray.origin), d3(ray.direction));
            // Closest approach of the ray's line to the centre.
            let along = dot(sub(c, o), d);
            let closest = dot(sub(c, o), sub(c, o)) - along * along;
            let closest = closest.max(0.0).sqrt();
            let hit = m.intersect(&ray);
            if closest > r + slack {
                assert!(
                    hit.is_none(),
                    "ray {k} passes {closest} from the centre but hits the mesh"
                );
                misses += 1;
                continue;
            }
            if closest < r_in - slack {
                let h = hit.unwrap_or_else(|| {
                    panic!("ray {k} passes {closest} < {r_in} from the centre and misses")
                });
                // The mesh lies between the inner ball and the sphere, so the
                // first hit comes after entering the sphere and before
                // entering the inner ball.
                let t_out = ray_sphere(o, d, c, r).unwrap();
                let t_in = ray_sphere(o, d, c, r_in).unwrap();
                let t = h.t as f64;
                assert!(
                    t >= t_out - slack && t <= t_in + slack,
                    "ray {k}: t {t} not in [{t_out}, {t_in}]"
                );
                hits += 1;
            }
            if let Some(h) = hit {
                // The point is on the ray, within the tessellation error of
                // the sphere, and on the polygon reported.
                let p = d3(h.point);
                assert!((h.point - ray.at(h.t)).length() < 1e-5);
                let rho = dot(sub(p, c), sub(p, c)).sqrt();
                assert!(
                    rho >= r_in - slack && rho <= r + slack,
                    "ray {k}: hit at radius {rho}, outside [{r_in}, {r}]"
                );
                assert!(m.distance_to_polygon(h.polygon, h.point) < 1e-4 * r as f32 + 1e-5);
                let w: f32 = h.weights.iter().sum();
                assert!((w - 1.0).abs() < 1e-5);
                let corners = m.polygon(h.polygon);
                let blend: Vec3 = corners
                    .points()
                    .iter()
                    .zip(h.weights)
                    .map(|(&q, w)| q * w)
                    .sum();
                assert!((blend - h.point).length() < 1e-4 * (1.0 + r as f32));
                // Front face first: the outward normal faces the ray.
                assert!(
                    m.surface_normal(h.polygon).dot(ray.direction) < 0.0,
                    "ray {k}"
                );
            }
        }
        assert!(hits > 1000 && misses > 100, "hits {hits}, misses {misses}");
    }
}

/// The ideal box c ± s: entry distance and the entered face's outward
/// normal, or the exit when the origin is inside.
fn ray_box(o: V, d: V, c: V, s: f64) -> Option<(f64, V)> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    let (mut n0, mut n1) = ([0.0; 3], [0.0; 3]);
    for a in 0..3 {
        let (lo, hi) = (c[a] - s, c[a] + s);
        if d[a] == 0.0 {
            if o[a] < lo || o[a] > hi {
                return None;
            }
            continue;
        }
        let (ta, tb) = ((lo - o[a]) / d[a], (hi - o[a]) / d[a]);
        let (near, far, near_n, far_n) = if ta < tb {
            (ta, tb, -1.0, 1.0)
        } else {
            (tb, ta, 1.0, -1.0)
        };
        if near > t0 {
            t0 = near;
            n0 = [0.0; 3];
            n0[a] = near_n;
        }
        if far < t1 {
            t1 = far;
            n1 = [0.0; 3];
            n1[a] = far_n;
        }
    }
    if t0 > t1 || t1 <= 0.0 {
        return None;
    }
    if t0 > 0.0 {
        Some((t0, n0))
    } else {
        // Inside: the exit face, whose outward normal points along the ray.
        Some((t1, n1))
    }
}

#[test]
fn intersect_agrees_with_the_analytic_box() {
    for (centre, size, detail, seed) in [
        (v(0., 0., 0.), 1.0f32, 1u32, 11u64),
        (v(3., 2., 7.), 0.75, 4, 12),
    ] {
        let m = object(Shape::Cube, centre, size, detail)
            .tessellate()
            .unwrap();
        let (c, s) = (d3(centre), size as f64);
        let tol = 2e-5 * (1.0 + c.iter().fold(s, |a, x| a.max(x.abs())));
        let mut rng = Rng(seed);
        let (mut hits, mut misses) = (0, 0);
        for k in 0..3000 {
            let origin = add(c, mul(rng.unit(), s * rng.range(2.0, 8.0)));
            let target = add(
                c,
                [
                    rng.range(-1.6, 1.6) * s,
                    rng.range(-1.6, 1.6) * s,
                    rng.range(-1.6, 1.6) * s,
                ],
            );
            let ray = Ray::new(f3(origin), f3(sub(target, origin))).unwrap();
            let (o, d) = (d3(ray.origin), d3(ray.direction));
            let hit = m.intersect(&ray);
            // Rays within `tol` of an edge are ambiguous; test against a
            // slightly larger and a slightly smaller box.
            let outer = ray_box(o, d, c, s + tol);
            let inner = ray_box(o, d, c, s - tol);
            match (inner, outer) {
                (Some((_, n)), _) => {
                    let h = hit.unwrap_or_else(|| panic!("ray {k} misses a box it crosses"));
                    let (t_exact, n_exact) = ray_box(o, d, c, s).unwrap();
                    assert!(
                        (h.t as f64 - t_exact).abs() < 4.0 * tol,
                        "ray {k}: t {} vs {t_exact}",
                        h.t
                    );
                    let p = d3(h.point);
                    let want = add(o, mul(d, t_exact));
                    assert!(
                        dot(sub(p, want), sub(p, want)).sqrt() < 4.0 * tol,
                        "ray {k}"
                    );
                    // Away from the edges the face is unambiguous.
                    if n == n_exact {
                        assert_eq!(m.surface_normal(h.polygon), f3(n_exact), "ray {k}");
                    }
                    // The hit point lies on the box surface: one coordinate at ±s.
                    let on_face = (0..3).any(|a| ((p[a] - c[a]).abs() - s).abs() < 2.0 * tol);
                    assert!(on_face, "ray {k}: {p:?}");
                    hits += 1;
                }
                (None, None) => {
                    assert!(hit.is_none(), "ray {k} misses the box but hits the mesh");
                    misses += 1;
                }
                (None, Some(_)) => {}
            }
        }
        assert!(hits > 800 && misses > 800, "hits {hits}, misses {misses}");

        // From inside: every ray hits the exit face, at the slab distance.
        for k in 0..500 {
            let origin = add(
                c,
                [
                    rng.range(-0.9, 0.9) * s,
                    rng.range(-0.9, 0.9) * s,
                    rng.range(-0.9, 0.9) * s,
                ],
            );
            let ray = Ray::new(f3(origin), f3(rng.unit())).unwrap();
            let (o, d) = (d3(ray.origin), d3(ray.direction));
            let (t, n) = ray_box(o, d, c, s).unwrap();
            let h = m
                .intersect(&ray)
                .unwrap_or_else(|| panic!("inside ray {k} escapes"));
            assert!((h.t as f64 - t).abs() < 4.0 * tol, "inside ray {k}");
            // Either side of a polygon counts: the exit face's outward
            // normal points along the ray.
            assert!(
                dot(d3(m.surface_normal(h.polygon)), d) > 0.0,
                "inside ray {k}"
            );
            assert!(dot(n, d) > 0.0);
        }
    }
}

#[test]
fn first_polygon_hit_names_the_polygon_and_point() {
    let faces = hand_cube();
    let m = Mesh::new(&faces).unwrap();
    // Straight down onto the top face at (0.25, 1, −0.5).
    let ray = Ray::new(v(0.25, 5., -0.5), v(0., -2., 0.)).unwrap();
    let (p, at) = m.first_polygon_hit(&ray).unwrap();
    assert_eq!(p, faces[2], "the +y face");
    assert!(m.contains_polygon(&p));
    assert!((at - v(0.25, 1., -0.5)).length() < 1e-6);
    let h = m.intersect(&ray).unwrap();
    assert_eq!(h.polygon, 2);
    assert!(
        (h.t - 4.0).abs() < 1e-6,
        "unit direction: t is the distance"
    );
    // Along −x from far right: the +x face at x = 1, 5 away.
    let ray = Ray::new(v(6., 0.5, 0.5), v(-1., 0., 0.)).unwrap();
    let (p, at) = m.first_polygon_hit(&ray).unwrap();
    assert_eq!(p.surface_normal(), Vec3::X);
    assert!((at - v(1., 0.5, 0.5)).length() < 1e-6);
    // Pointing away, or passing by: nothing.
    assert!(m
        .first_polygon_hit(&Ray::new(v(6., 0., 0.), Vec3::X).unwrap())
        .is_none());
    assert!(m
        .first_polygon_hit(&Ray::new(v(6., 1.01, 0.), Vec3::NEG_X).unwrap())
        .is_none());
}

#[test]
fn rays_starting_on_the_surface_and_bad_rays() {
    let m = Mesh::new(&hand_cube()).unwrap();
    // Leaving the top face outward: does not hit the face it starts on.
    let up = Ray::new(v(0.2, 1., 0.3), Vec3::Y).unwrap();
    assert!(m.intersect(&up).is_none());
    // Starting on the top face going in: the bottom face, 2 away.
    let down = Ray::new(v(0.2, 1., 0.3), Vec3::NEG_Y).unwrap();
    let h = m.intersect(&down).unwrap();
    assert_eq!(m.surface_normal(h.polygon), Vec3::NEG_Y);
    assert!((h.t - 2.0).abs() < 1e-6 && h.t > RAY_T_MIN);
    // Zero and non-finite directions are refused by Ray::new…
    for d in [Vec3::ZERO, v(f32::NAN, 0., 1.), v(f32::INFINITY, 0., 0.)] {
        let e = Ray::new(Vec3::ZERO, d).unwrap_err();
        assert_eq!(e.code(), ErrorCode::InvalidDirection, "{d}");
    }
    // …and hit nothing when built by hand, as do non-finite origins.
    for (o, d) in [
        (v(5., 0., 0.), Vec3::ZERO),
        (v(5., 0., 0.), v(f32::NAN, 0., 0.)),
        (v(f32::NAN, 0., 0.), Vec3::NEG_X),
        (v(f32::INFINITY, 0., 0.), Vec3::NEG_X),
    ] {
        assert!(
            m.intersect(&Ray {
                origin: o,
                direction: d
            })
            .is_none(),
            "{o} {d}"
        );
    }
    // A degenerate polygon is never hit.
    let flat = Mesh::from_polygons(&[vec![v(0., 0., 0.), v(1., 1., 0.), v(2., 2., 0.)]]).unwrap();
    assert!(flat
        .intersect(&Ray::new(v(1., 1., 5.), Vec3::NEG_Z).unwrap())
        .is_none());
}

#[test]
fn intersect_finds_the_nearest_of_several_objects() {
    // Two cubes in a row along −z; a third behind the origin.
    let mut lists = Vec::new();
    for (dz, s) in [(-3.0f32, 1.0f32), (-10.0, 2.0), (4.0, 1.0)] {
        for f in hand_cube() {
            lists.push(
                f.points()
                    .iter()
                    .map(|&p| p * s + v(0., 0., dz))
                    .collect::<Vec<_>>(),
            );
        }
    }
    let m = Mesh::from_polygons(&lists).unwrap();
    let h = m
        .intersect(&Ray::new(Vec3::ZERO, Vec3::NEG_Z).unwrap())
        .unwrap();
    assert!(
        (h.t - 2.0).abs() < 1e-6,
        "the near face of the nearer cube, {}",
        h.t
    );
    assert_eq!(h.polygon / 6, 0);
    // Offset past the first cube: the big one, at z = −8.
    let h = m
        .intersect(&Ray::new(v(1.5, 0., 0.), Vec3::NEG_Z).unwrap())
        .unwrap();
    assert!((h.t - 8.0).abs() < 1e-6, "{}", h.t);
    assert_eq!(h.polygon / 6, 1);
    // Backwards: the cube behind, at z = 3.
    let h = m
        .intersect(&Ray::new(Vec3::ZERO, Vec3::Z).unwrap())
        .unwrap();
    assert!((h.t - 3.0).abs() < 1e-6);
    assert_eq!(h.polygon / 6, 2);
}
