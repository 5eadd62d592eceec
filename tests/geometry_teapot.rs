//! The Newell teapot (docs/SCENE_FORMAT.md): orientation, scale, seams, poles.

use glam::Vec3;
use lightlab::geometry::shapes::teapot::{patches, raw_teapot, unit_teapot, PATCH_COUNT};
use lightlab::geometry::{tessellate, Mesh, Shape};
use std::collections::{HashMap, HashSet};

fn bounds(m: &Mesh) -> (Vec3, Vec3) {
    m.positions.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    )
}

/// The patch a polygon came from: each patch is d×d consecutive quads.
fn patch_of(polygon: usize, d: u32) -> usize {
    polygon / (d * d) as usize
}

#[test]
fn data_has_32_patches_of_16_points_and_the_ring_4_more() {
    assert_eq!(PATCH_COUNT, 36);
    assert_eq!(patches().len(), PATCH_COUNT);
    // Data extent (z-up): x −3..3.525, y −2..2, z 0..3.15 → after the
    // rotation (x, z, −y) the control points span x −3..3.525, y 0..3.15
    // and z −2..2.
    let mut lo = Vec3::splat(f32::INFINITY);
    let mut hi = Vec3::splat(f32::NEG_INFINITY);
    for p in patches().iter().flatten().flatten() {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    assert_eq!(lo, Vec3::new(-3.0, 0.0, -2.0));
    assert_eq!(hi, Vec3::new(3.525, 3.15, 2.0));
}

#[test]
fn scaled_centred_and_y_up() {
    let position = Vec3::new(2.0, 1.0, 7.0);
    let size = 0.8;
    for d in [1, 2, 5, 8, 11] {
        let m = tessellate(Shape::Teapot, d, position, size).unwrap();
        let (lo, hi) = bounds(&m);
        let ext = hi - lo;
        // Largest extent 2s, along x (spout tip to handle).
        assert!((ext.x - 2.0 * size).abs() < 1e-5, "d {d} extent {ext}");
        assert!(
            ext.y < ext.z && ext.z < ext.x,
            "d {d}: y (up) is the smallest extent"
        );
        // Proportions: the surface spans the data's full height 0..3.15
        // (lid pole to bottom pole) and x from −3 (handle) to the spout tip,
        // which lies inside the control net's 3.525 (about 3.434).
        let ratio = ext.y / ext.x;
        assert!(
            ratio > 3.15 / 6.525 && ratio <= 3.15 / 6.3 + 1e-6,
            "d {d}: {ratio}"
        );
        // Bounding-box centre on position.
        assert!(((lo + hi) * 0.5 - position).length() < 1e-5, "d {d}");
    }
}

#[test]
fn spout_handle_lid_and_bottom_where_expected() {
    let m = unit_teapot(8).unwrap();
    let top = m
        .positions
        .iter()
        .cloned()
        .fold(Vec3::NEG_INFINITY, |a, p| if p.y > a.y { p } else { a });
    // The lid knob's top and the bottom's centre are single points (poles)
    // on one vertical axis, in the plane of symmetry.
    let (lo, hi) = bounds(&m);
    assert!((top.y - hi.y).abs() < 1e-6);
    let lowest: Vec<Vec3> = m
        .positions
        .iter()
        .cloned()
        .filter(|p| p.y == lo.y)
        .collect();
    assert_eq!(lowest.len(), 1, "the bottom pole is the one lowest vertex");
    assert!((top.x - lowest[0].x).abs() < 1e-6 && top.z == 0.0 && lowest[0].z == 0.0);
    // The axis is nearer the handle (data x = −3) than the spout tip.
    assert!(top.x < 0.0);
    // The bottom is nearly flat: a ring of vertices within 1% of the
    // height above the pole.
    let flat = m
        .positions
        .iter()
        .filter(|p| p.y - lo.y < 0.01 * (hi.y - lo.y))
        .count();
    assert!(flat > 8, "bottom vertices {flat}");
    // The spout tip (+x) is high, the handle (−x) mid-height.
    let tip = m
        .positions
        .iter()
        .cloned()
        .fold(Vec3::NEG_INFINITY, |a, p| if p.x > a.x { p } else { a });
    assert!(tip.y > 0.5 * (lo.y + hi.y));
    // Symmetric about the plane z = 0 (the data's y = 0).
    assert!((lo.z + hi.z).abs() < 1e-6);
}

/// Undirected edge → polygons using it.
fn edge_polygons(m: &Mesh) -> HashMap<(u32, u32), Vec<usize>> {
    let mut e: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
    for i in 0..m.polygon_count() {
        let idx = m.polygon_indices(i);
        for k in 0..4 {
            let (a, b) = (idx[k], idx[(k + 1) % 4]);
            if a != b {
                e.entry((a.min(b), a.max(b))).or_default().push(i);
            }
        }
    }
    e
}

/// Patches whose boundary the data leaves open: the rim's inner lip
/// The handle's ends (12–15) and the spout's ends (16–19), inside the body.
fn open_patch(p: usize) -> bool {
    matches!(p, 12..=19)
}

#[test]
fn seams_are_welded_without_cracks() {
    for d in [2, 3, 4, 7, 8, 16] {
        let m = raw_teapot(d).unwrap();
        let edges = edge_polygons(&m);
        let mut boundary = Vec::new();
        for (&(a, b), polys) in &edges {
            assert!(polys.len() <= 2, "d {d}: edge shared by {}", polys.len());
            if polys.len() == 1 {
                assert!(
                    open_patch(patch_of(polys[0], d)),
                    "d {d}: crack in patch {}",
                    patch_of(polys[0], d)
                );
                boundary.push((m.positions[a as usize], m.positions[b as usize]));
            }
        }
        // With the ring under the lid, 8 open boundary curves remain (2 + 2
        // handle ends, 2 + 2 spout ends, inside the body), d edges each.
        assert_eq!(boundary.len(), 8 * d as usize, "d {d}");
        // No two boundary edges lie on top of each other (an unwelded seam).
        for (i, &(a, b)) in boundary.iter().enumerate() {
            for &(c, e) in &boundary[i + 1..] {
                let close = (a.distance(c) < 1e-4 && b.distance(e) < 1e-4)
                    || (a.distance(e) < 1e-4 && b.distance(c) < 1e-4);
                assert!(!close, "d {d}: coincident boundary edges at {a} {b}");
            }
        }
        // No two welded positions nearly coincide (a failed weld).
        let mut cells: HashMap<[i64; 3], Vec<Vec3>> = HashMap::new();
        let cell = 1e-3;
        for &p in &m.positions {
            let k = (p / cell).floor();
            cells
                .entry([k.x as i64, k.y as i64, k.z as i64])
                .or_default()
                .push(p);
        }
        for (k, ps) in &cells {
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        let Some(qs) = cells.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) else {
                            continue;
                        };
                        for p in ps {
                            for q in qs {
                                assert!(p == q || p.distance(*q) > 1e-5, "d {d}: {p} ≈ {q}");
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn consistently_wound_and_outward() {
    for d in [2, 5, 8] {
        let m = raw_teapot(d).unwrap();
        // Each directed edge once: neighbouring polygons agree on winding.
        let mut directed = HashSet::new();
        for i in 0..m.polygon_count() {
            let idx = m.polygon_indices(i);
            for k in 0..4 {
                let (a, b) = (idx[k], idx[(k + 1) % 4]);
                if a != b {
                    assert!(
                        directed.insert((a, b)),
                        "d {d}: directed edge {a}->{b} twice"
                    );
                }
            }
        }
        // Per patch, normals point away from a centre: the body's vertical
        // axis at the patch's height for rim, body, lid and bottom; the
        // patch group's own centroid for the handle and spout tubes.
        let n_per = (d * d) as usize;
        let group_centre = |range: std::ops::Range<usize>| {
            let mut s = Vec3::ZERO;
            for i in range.start * n_per..range.end * n_per {
                s += m.centroid(i);
            }
            s / ((range.end - range.start) * n_per) as f32
        };
        let handle = group_centre(12..16);
        let spout = group_centre(16..20);
        for p in 0..PATCH_COUNT {
            let mut score = 0.0;
            for i in p * n_per..(p + 1) * n_per {
                let c = m.centroid(i);
                let centre = match p {
                    12..=15 => handle,
                    16..=19 => spout,
                    // Body sides face away from the axis at their height.
                    4..=11 => Vec3::new(0.0, c.y, 0.0),
                    // The bottom faces down: a point above it inside.
                    28..=31 => Vec3::new(0.0, c.y + 0.5, 0.0),
                    // The rim lip and the lid face up and out: a point
                    // below them on the axis.
                    _ => Vec3::new(0.0, c.y - 0.5, 0.0),
                };
                score += m.surface_normal(i).dot(c - centre);
            }
            assert!(score > 0.0, "d {d}: patch {p} faces inwards ({score})");
        }
        // Divergence theorem on the closed-up body: signed volume > 0.
        let mut vol = 0.0;
        for i in 0..m.polygon_count() {
            let idx = m.polygon_indices(i);
            let p: Vec<Vec3> = idx.iter().map(|&j| m.positions[j as usize]).collect();
            vol += p[0].dot(p[1].cross(p[2])) + p[0].dot(p[2].cross(p[3]));
        }
        assert!(vol / 6.0 > 20.0, "d {d}: signed volume {}", vol / 6.0);
    }
}

#[test]
fn poles_are_finite_and_point_along_the_axis() {
    for d in [2, 3, 8, 40, 166] {
        let m = unit_teapot(d).unwrap();
        let normals = m.vertex_normals();
        assert!(normals
            .iter()
            .all(|n| n.is_finite() && (n.length() - 1.0).abs() < 1e-4));
        let surface = m.surface_normals();
        assert!(surface.iter().all(|n| n.is_finite()));
        let (lo, hi) = bounds(&m);
        let top = m.positions.iter().position(|p| p.y == hi.y).unwrap();
        assert!(
            normals[top].dot(Vec3::Y) > 0.999,
            "d {d}: lid pole {}",
            normals[top]
        );
        // Quads around the poles have two equal corners but a normal.
        let degenerate = (0..m.polygon_count())
            .filter(|&i| {
                let idx = m.polygon_indices(i);
                (0..4).any(|k| idx[k] == idx[(k + 1) % 4])
            })
            .count();
        // Lid top (patches 20–23) and bottom (28–31): d quads each.
        assert_eq!(degenerate, 8 * d as usize, "d {d}");
        assert!(
            surface.iter().all(|n| n.length() > 0.5),
            "d {d}: no zero-area quad"
        );
        // The bottom's centre vertex: normal straight down.
        let bottom = m.positions.iter().position(|p| p.y == lo.y).unwrap();
        assert!(
            normals[bottom].dot(Vec3::NEG_Y) > 0.999,
            "d {d}: bottom pole"
        );
    }
}

/// The first hit of the ray o + t·d (t > 0) on the quad mesh `m`, by
/// Möller and Trumbore's ray-triangle test in f64 on each quad's two
/// triangles; the hit point.
fn first_hit(m: &Mesh, o: [f64; 3], d: [f64; 3]) -> Option<[f64; 3]> {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let at = |i: u32| {
        let p = m.positions[i as usize];
        [p.x as f64, p.y as f64, p.z as f64]
    };
    let mut best: Option<f64> = None;
    for i in 0..m.polygon_count() {
        let q = m.polygon_indices(i);
        for tri in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
            let (a, b, c) = (at(tri[0]), at(tri[1]), at(tri[2]));
            let (e1, e2) = (sub(b, a), sub(c, a));
            let p = cross(d, e2);
            let det = dot(e1, p);
            if det.abs() < 1e-12 {
                continue;
            }
            let s = sub(o, a);
            let u = dot(s, p) / det;
            let qv = cross(s, e1);
            let v = dot(d, qv) / det;
            let t = dot(e2, qv) / det;
            if u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 1e-9 && best.is_none_or(|b| t < b) {
                best = Some(t);
            }
        }
    }
    best.map(|t| [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]])
}

#[test]
fn no_sky_shows_between_the_lid_and_the_rim() {
    // In the data's units (y up after the rotation) the lid's outer edge is
    // the circle of radius 1.3 and the rim's inner lip that of radius 1.4,
    // both at height 2.4. A ray straight down between them once fell
    // through the teapot (back faces are culled) to the ground.
    let m = raw_teapot(8).unwrap();
    for k in 0..24 {
        let a = (k as f64 + 0.37) * std::f64::consts::TAU / 24.0;
        // (From radius 1.38 out, the rim's lip curls over the ring.)
        for r in [1.31, 1.34, 1.37] {
            let o = [r * a.cos(), 5.0, r * a.sin()];
            let hit = first_hit(&m, o, [0.0, -1.0, 0.0])
                .unwrap_or_else(|| panic!("the ray at radius {r}, angle {a} misses"));
            assert!(
                (hit[1] - 2.4).abs() < 1e-4,
                "radius {r}, angle {a}: first hit at height {}, not the ring's 2.4",
                hit[1]
            );
        }
    }
    // The ring faces up: its patches' surface normals point along +y.
    let n_per = 64;
    for p in 32..36 {
        for i in p * n_per..(p + 1) * n_per {
            let n = m.surface_normal(i);
            assert!(
                n.dot(Vec3::Y) > 0.9999,
                "ring patch {p} polygon {i}: normal {n}"
            );
        }
    }
}
