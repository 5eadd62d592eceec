//! Polygons (docs/MODELS.md#normals-and-shading) on hand-built polygons: its errors, points,
//! edges, bounds and surface normal, against values worked out by hand.

mod common;

use glam::Vec3;
use lightlab::geometry::{Mesh, Polygon, PolygonKind};
use lightlab::ErrorCode;

use common::{close, vec3 as v};

fn assert_code<T: std::fmt::Debug>(r: lightlab::error::Result<T>, code: ErrorCode, what: &str) {
    match r {
        Ok(x) => panic!("{what}: expected {code}, got Ok({x:?})"),
        Err(e) => {
            assert_eq!(e.code(), code, "{what}: {e}");
            assert_eq!(e.problems.len(), 1, "{what}: {e}");
            assert!(!e.problems[0].rule.is_empty(), "{what}: no rule given");
            // The message names the code, as every lightlab error does.
            assert!(e.to_string().starts_with(code.as_str()), "{what}: {e}");
        }
    }
}

/// A right triangle in the plane z = 0, counter-clockwise seen from +z.
fn right_triangle() -> Polygon {
    Polygon::new(&[v(0., 0., 0.), v(2., 0., 0.), v(0., 3., 0.)]).unwrap()
}

/// The unit square in the plane y = 0, counter-clockwise seen from +y.
fn floor_square() -> Polygon {
    Polygon::new(&[v(0., 0., 0.), v(0., 0., 1.), v(1., 0., 1.), v(1., 0., 0.)]).unwrap()
}

// ---------------------------------------------------------------- errors

#[test]
fn too_few_and_too_many_points() {
    let pts: Vec<Vec3> = (0..7).map(|i| v(i as f32, (i * i) as f32, 1.0)).collect();
    for n in 0..3 {
        assert_code(
            Polygon::new(&pts[..n]),
            ErrorCode::TooFewPoints,
            &format!("{n} points"),
        );
    }
    for n in 5..7 {
        assert_code(
            Polygon::new(&pts[..n]),
            ErrorCode::TooManyPoints,
            &format!("{n} points"),
        );
    }
    assert_eq!(
        Polygon::new(&pts[..3]).unwrap().kind(),
        PolygonKind::Triangle
    );
    assert_eq!(Polygon::new(&pts[..4]).unwrap().kind(), PolygonKind::Quad);

    // A stated kind: the count must match it.
    use PolygonKind::*;
    assert_code(
        Polygon::with_kind(Triangle, &pts[..2]),
        ErrorCode::TooFewPoints,
        "triangle of 2",
    );
    assert_code(
        Polygon::with_kind(Triangle, &pts[..4]),
        ErrorCode::TooManyPoints,
        "triangle of 4",
    );
    assert_code(
        Polygon::with_kind(Quad, &pts[..3]),
        ErrorCode::TooFewPoints,
        "quad of 3",
    );
    assert_code(
        Polygon::with_kind(Quad, &pts[..5]),
        ErrorCode::TooManyPoints,
        "quad of 5",
    );
    assert_eq!(
        Polygon::with_kind(Quad, &pts[..4]).unwrap().points(),
        &pts[..4]
    );
}

#[test]
fn non_finite_points_are_invalid_mesh() {
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        assert_code(
            Polygon::new(&[v(0., 0., 0.), v(1., bad, 0.), v(0., 1., 0.)]),
            ErrorCode::InvalidMesh,
            "non-finite corner",
        );
    }
}

#[test]
fn bounds_constructor_counts_pairs() {
    use PolygonKind::*;
    let tri = right_triangle();
    let quad = floor_square();
    let tb = tri.bounds();
    let qb = quad.bounds();
    // A triangle has 6 (point, vector) bounds, a quad 8.
    assert_eq!(tb.len(), 6);
    assert_eq!(qb.len(), 8);
    assert_eq!(Polygon::from_bounds(Triangle, &tb).unwrap(), tri);
    assert_eq!(Polygon::from_bounds(Quad, &qb).unwrap(), quad);

    assert_code(
        Polygon::from_bounds(Triangle, &tb[..5]),
        ErrorCode::TooFewPoints,
        "5 bounds",
    );
    let mut seven = tb.clone();
    seven.push(tb[0]);
    assert_code(
        Polygon::from_bounds(Triangle, &seven),
        ErrorCode::TooManyPoints,
        "7 bounds",
    );
    assert_code(
        Polygon::from_bounds(Quad, &qb[..7]),
        ErrorCode::TooFewPoints,
        "quad, 7 bounds",
    );
    let mut nine = qb.clone();
    nine.push(qb[3]);
    assert_code(
        Polygon::from_bounds(Quad, &nine),
        ErrorCode::TooManyPoints,
        "quad, 9 bounds",
    );
    // Eight pairs are a quad's count, not a triangle's.
    assert_code(
        Polygon::from_bounds(Triangle, &qb),
        ErrorCode::TooManyPoints,
        "triangle, 8 bounds",
    );
    assert_code(
        Polygon::from_bounds(Quad, &tb),
        ErrorCode::TooFewPoints,
        "quad, 6 bounds",
    );

    // Six pairs over only two distinct corners: too few corners.
    let a = v(0., 0., 0.);
    let b = v(1., 0., 0.);
    let two = [
        (a, b - a),
        (a, b - a),
        (a, b - a),
        (b, a - b),
        (b, a - b),
        (b, a - b),
    ];
    assert_code(
        Polygon::from_bounds(Triangle, &two),
        ErrorCode::TooFewPoints,
        "2 corners",
    );

    // A vector that does not lead to a neighbour.
    let mut wrong = tb.clone();
    wrong[1].1 = v(5., 5., 5.);
    assert_code(
        Polygon::from_bounds(Triangle, &wrong),
        ErrorCode::InvalidMesh,
        "stray vector",
    );
    // A corner with three vectors (and another with one).
    let mut lopsided = tb.clone();
    lopsided[2] = (tb[0].0, tb[0].1);
    assert_code(
        Polygon::from_bounds(Triangle, &lopsided),
        ErrorCode::InvalidMesh,
        "3+1 vectors",
    );
    // Not finite.
    let mut nan = tb.clone();
    nan[4].1.x = f32::NAN;
    assert_code(
        Polygon::from_bounds(Triangle, &nan),
        ErrorCode::InvalidMesh,
        "NaN vector",
    );
}

#[test]
fn kind_names_and_invalid_shape() {
    assert_eq!(
        PolygonKind::from_name("triangle").unwrap(),
        PolygonKind::Triangle
    );
    assert_eq!(PolygonKind::from_name(" Quad ").unwrap(), PolygonKind::Quad);
    for bad in ["pentagon", "", "tri", "quads"] {
        assert_code(PolygonKind::from_name(bad), ErrorCode::InvalidShape, bad);
    }
    for k in [PolygonKind::Triangle, PolygonKind::Quad] {
        assert_eq!(PolygonKind::from_name(k.name()).unwrap(), k);
    }
    assert_eq!(PolygonKind::Triangle.arity(), 3);
    assert_eq!(PolygonKind::Quad.arity(), 4);
}

#[test]
fn mesh_errors() {
    let tri = right_triangle();
    let quad = floor_square();
    assert_code(Mesh::new(&[]), ErrorCode::InvalidMesh, "no polygons");
    assert_code(
        Mesh::new(&[tri.clone(), quad.clone()]),
        ErrorCode::PolygonShapesMismatch,
        "triangle then quad",
    );
    assert_code(
        Mesh::new(&[quad.clone(), quad.clone(), tri.clone()]),
        ErrorCode::PolygonShapesMismatch,
        "quads then a triangle",
    );
    // From raw corner lists every polygon error is reachable.
    let t = tri.points().to_vec();
    let q = quad.points().to_vec();
    assert_code(Mesh::from_polygons(&[]), ErrorCode::InvalidMesh, "no lists");
    assert_code(
        Mesh::from_polygons(&[t.clone(), q.clone()]),
        ErrorCode::PolygonShapesMismatch,
        "3 then 4",
    );
    assert_code(
        Mesh::from_polygons(&[t.clone(), t[..2].to_vec()]),
        ErrorCode::TooFewPoints,
        "a list of 2",
    );
    let mut five = q.clone();
    five.push(v(9., 9., 9.));
    assert_code(
        Mesh::from_polygons(&[q.clone(), five]),
        ErrorCode::TooManyPoints,
        "a list of 5",
    );
    let mut nan = t.clone();
    nan[2].z = f32::NAN;
    assert_code(
        Mesh::from_polygons(&[t.clone(), nan]),
        ErrorCode::InvalidMesh,
        "NaN",
    );
    // Indexed: whole polygons and in-range indices only.
    assert_code(
        Mesh::from_indexed(PolygonKind::Triangle, &t, &[]),
        ErrorCode::InvalidMesh,
        "no indices",
    );
    assert_code(
        Mesh::from_indexed(PolygonKind::Triangle, &t, &[0, 1]),
        ErrorCode::InvalidMesh,
        "2 indices",
    );
    assert_code(
        Mesh::from_indexed(PolygonKind::Triangle, &t, &[0, 1, 3]),
        ErrorCode::InvalidMesh,
        "index out of range",
    );
    // And a valid one of each kind.
    assert_eq!(Mesh::new(&[tri]).unwrap().kind, PolygonKind::Triangle);
    assert_eq!(Mesh::new(&[quad]).unwrap().kind, PolygonKind::Quad);
}

// ---------------------------------------------------------- points, edges

#[test]
fn triangle_points_edges_and_bounds() {
    let t = right_triangle();
    let (a, b, c) = (v(0., 0., 0.), v(2., 0., 0.), v(0., 3., 0.));
    assert_eq!(t.points(), &[a, b, c]);
    assert_eq!(t.edges(), vec![(a, b), (b, c), (c, a)]);
    // getEdges: the two edge vectors leaving a corner, next corner first.
    assert_eq!(t.edges_at(a), vec![v(2., 0., 0.), v(0., 3., 0.)]);
    assert_eq!(t.edges_at(b), vec![v(-2., 3., 0.), v(-2., 0., 0.)]);
    assert_eq!(t.edges_at(c), vec![v(0., -3., 0.), v(2., -3., 0.)]);
    assert!(t.edges_at(v(1., 1., 0.)).is_empty(), "not a corner");
    assert!(
        t.edges_at(v(0., 0., 1e-6)).is_empty(),
        "near a corner is not a corner"
    );
    assert_eq!(
        t.bounds(),
        vec![
            (a, v(2., 0., 0.)),
            (a, v(0., 3., 0.)),
            (b, v(-2., 3., 0.)),
            (b, v(-2., 0., 0.)),
            (c, v(0., -3., 0.)),
            (c, v(2., -3., 0.)),
        ]
    );
    assert!(close(t.centroid(), v(2. / 3., 1., 0.), 1e-6));
    assert_eq!(t.triangles(), vec![[a, b, c]]);
}

#[test]
fn quad_points_edges_and_split() {
    let q = floor_square();
    let p = [v(0., 0., 0.), v(0., 0., 1.), v(1., 0., 1.), v(1., 0., 0.)];
    assert_eq!(q.points(), &p);
    assert_eq!(q.edges().len(), 4);
    assert_eq!(q.edges()[3], (p[3], p[0]), "the last edge closes the loop");
    // A quad corner has exactly two edges (at most two per vertex).
    for (i, &c) in p.iter().enumerate() {
        let e = q.edges_at(c);
        assert_eq!(e, vec![p[(i + 1) % 4] - c, p[(i + 3) % 4] - c]);
    }
    assert_eq!(q.bounds().len(), 8);
    assert!(close(q.centroid(), v(0.5, 0., 0.5), 1e-7));
    // The split shared with the renderer: (0,1,2) and (0,2,3).
    assert_eq!(q.triangles(), vec![[p[0], p[1], p[2]], [p[0], p[2], p[3]]]);
}

// ----------------------------------------------------------------- normals

#[test]
fn surface_normals_by_hand() {
    // (2,0,0) × (0,3,0) = (0,0,6) → +z.
    assert!(close(right_triangle().surface_normal(), Vec3::Z, 1e-7));
    // (0,0,1) × (1,0,0) = (0,1,0) → +y.
    assert!(close(floor_square().surface_normal(), Vec3::Y, 1e-7));
    // (−1,1,0) × (−1,0,1) = (1,1,1) → (1,1,1)/√3.
    let tilted = Polygon::new(&[v(1., 0., 0.), v(0., 1., 0.), v(0., 0., 1.)]).unwrap();
    let k = 1.0 / 3f32.sqrt();
    assert!(close(tilted.surface_normal(), Vec3::splat(k), 1e-6));
    // Reversed winding: the opposite side.
    let reversed = Polygon::new(&[v(0., 0., 1.), v(0., 1., 0.), v(1., 0., 0.)]).unwrap();
    assert!(close(reversed.surface_normal(), Vec3::splat(-k), 1e-6));
    // A quad in the plane x = 3: from corner (3,0,0) the edges are (0,0,1)
    // to the next corner and (0,1,0) to the previous; (0,0,1) × (0,1,0) = (−1,0,0).
    let wall = Polygon::new(&[v(3., 0., 0.), v(3., 0., 1.), v(3., 1., 1.), v(3., 1., 0.)]).unwrap();
    assert!(close(wall.surface_normal(), Vec3::NEG_X, 1e-7));
    // Far from the origin and tiny: still unit length.
    let far = Polygon::new(&[
        v(1e4, 1e4, 1e4),
        v(1e4 + 1e-2, 1e4, 1e4),
        v(1e4, 1e4 + 1e-2, 1e4),
    ])
    .unwrap();
    let n = far.surface_normal();
    assert!(close(n, Vec3::Z, 1e-3), "{n}");
    assert!((n.length() - 1.0).abs() < 1e-5);
}

#[test]
fn degenerate_polygons_have_zero_normal_never_nan() {
    // A quad with a collapsed edge is a triangle in disguise (the teapot's
    // poles): it keeps the triangle's normal.
    let pole = Polygon::new(&[v(0., 0., 0.), v(1., 0., 0.), v(1., 0., 0.), v(0., 1., 0.)]).unwrap();
    assert!(close(pole.surface_normal(), Vec3::Z, 1e-7));
    // Three collinear corners, one repeated point, all at one place: no area,
    // no normal (docs/MODELS.md#normals-and-shading), and nothing NaN.
    for pts in [
        vec![v(0., 0., 0.), v(1., 1., 1.), v(2., 2., 2.)],
        vec![v(0., 0., 0.), v(0., 0., 0.), v(2., 0., 0.)],
        vec![v(4., 5., 6.); 3],
        vec![v(4., 5., 6.); 4],
        vec![v(0., 0., 0.), v(1., 0., 0.), v(1., 0., 0.), v(0., 0., 0.)],
    ] {
        let p = Polygon::new(&pts).unwrap();
        assert_eq!(p.surface_normal(), Vec3::ZERO, "{pts:?}");
        assert!(p.centroid().is_finite());
        let d = p.distance_to(v(0.3, 0.7, -0.2));
        assert!(d.is_finite() && d >= 0.0, "{pts:?}: {d}");
    }
}

#[test]
fn distance_to_the_filled_polygon() {
    let t = right_triangle();
    // Above the inside: the height.
    assert!((t.distance_to(v(0.5, 0.5, 4.)) - 4.).abs() < 1e-6);
    // Beyond a corner: the distance to the corner.
    assert!((t.distance_to(v(-1., 0., 0.)) - 1.).abs() < 1e-6);
    assert!((t.distance_to(v(-3., -4., 0.)) - 5.).abs() < 1e-6);
    // Beyond the hypotenuse (2,0)–(0,3): from (2,3), 6/√13 away.
    let want = 6.0 / 13f32.sqrt();
    assert!((t.distance_to(v(2., 3., 0.)) - want).abs() < 1e-5);
    // On the polygon: zero.
    assert!(t.distance_to(v(0.5, 1.0, 0.)) < 1e-7);
    // A quad: both halves of the split count.
    let q = floor_square();
    assert!(q.distance_to(v(0.9, 0., 0.1)) < 1e-7, "in triangle (0,2,3)");
    assert!(q.distance_to(v(0.1, 0., 0.9)) < 1e-7, "in triangle (0,1,2)");
    assert!((q.distance_to(v(0.5, -2., 0.5)) - 2.).abs() < 1e-6);
    assert!((q.distance_to(v(2., 0., 0.5)) - 1.).abs() < 1e-6);
}
