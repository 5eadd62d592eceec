//! The Newell teapot (docs/SCENE_FORMAT.md): 32 bicubic Bézier patches from
//! `data/teapot.txt` and 4 flat ones that close it under the lid, each tessellated as a `detail`×`detail` grid of quads,
//! rotated from the data's z-up to +y-up by the proper rotation
//! (x, y, z) ↦ (x, z, −y), then centred (bounding-box centre) on the origin
//! and uniformly scaled so its largest extent is 2.
//!
//! Seams: neighbouring patches share their boundary control points, but a
//! shared boundary may run in opposite directions in the two patches (or as
//! a row in one and a column in the other), and a few control points are
//! duplicated under different indices. Every boundary point is therefore
//! evaluated from the boundary curve's four control points taken in a
//! canonical order (the lexicographically smaller of the sequence and its
//! reverse, by coordinates), so both patches produce bit-identical positions
//! that the mesh constructor welds. Corners are exactly control points.
//!
//! Poles: the lid's top and the bottom's centre repeat one control point
//! along a whole boundary row, so that row collapses to a single point and
//! the quads around it have two equal corners (triangles in disguise); their
//! surface normals come from the non-degenerate corner (see
//! [`Mesh::surface_normal`]). Orientation: ∂S/∂u × ∂S/∂v points out of the
//! teapot on every patch of the data, and the rotation is proper, so the
//! quads (u, v), (u+1, v), (u+1, v+1), (u, v+1) face outwards.
//!
//! The data is not closed: between the lid's outer edge (radius 1.3) and
//! the rim's inner lip (radius 1.4), both at height 2.4, it leaves a ring
//! of sky, which back-face culling turns into a hole seen from above. Four
//! flat patches of our own close it ([`RING_PATCH_COUNT`]), each between a
//! lid patch's outer row and the matching rim patch's inner row, so their
//! boundaries weld to both. The open ends of the handle and spout (where
//! they meet the body without sharing edges) stay boundaries, hidden inside
//! the body.

use glam::Vec3;
use std::sync::OnceLock;

use crate::error::Result;
use crate::geometry::mesh::Mesh;
use crate::geometry::polygon::PolygonKind;

/// The teapot data: control points (z-up) and patches.
const DATA: &str = include_str!("../../../data/teapot.txt");

/// Number of Bézier patches in the data.
pub const DATA_PATCH_COUNT: usize = 32;

/// Number of flat patches that close the ring between the lid and the rim
/// (patches 32–35).
pub const RING_PATCH_COUNT: usize = 4;

/// Number of patches tessellated: the data's and the ring's.
pub const PATCH_COUNT: usize = DATA_PATCH_COUNT + RING_PATCH_COUNT;

/// One patch: its 4×4 control net, `net[row][col]`, already rotated to +y-up.
/// `u` runs along a row (the column index), `v` down the rows.
pub type Patch = [[Vec3; 4]; 4];

/// The 32 patches of the Newell teapot, rotated to +y-up, in data order
/// (0–11 rim and body, 12–15 handle, 16–19 spout, 20–27 lid, 28–31 bottom),
/// then the 4 ring patches (32–35).
pub fn patches() -> &'static [Patch] {
    static PATCHES: OnceLock<Vec<Patch>> = OnceLock::new();
    PATCHES.get_or_init(|| {
        let mut patches = parse(DATA);
        let ring: Vec<Patch> = (24..28).map(|lid| ring_patch(&patches, lid)).collect();
        patches.extend(ring);
        patches
    })
}

/// The flat patch from the outer row of lid patch `lid` (rows run from the
/// lid's top outwards) to the rim's inner lip at the same angles: row 0 is
/// the lid's row 3, row 3 the rim patch's row 0 (in the lid's order), the
/// rows between on the straight lines joining them. It keeps the lid's
/// orientation, so it faces up, and shares both boundary curves' control
/// points, so its boundaries weld.
fn ring_patch(patches: &[Patch], lid: usize) -> Patch {
    let inner = patches[lid][3];
    let towards = |p: Vec3| Vec3::new(p.x, 0.0, p.z).normalize_or_zero();
    let same = |a: Vec3, b: Vec3| towards(a).distance(towards(b)) < 1e-4;
    let outer = patches[..4]
        .iter()
        .map(|rim| rim[0])
        .find_map(|row| {
            let reversed = [row[3], row[2], row[1], row[0]];
            if same(row[0], inner[0]) && same(row[3], inner[3]) {
                Some(row)
            } else if same(reversed[0], inner[0]) && same(reversed[3], inner[3]) {
                Some(reversed)
            } else {
                None
            }
        })
        .expect("teapot data: a rim patch at each lid patch's angles");
    let between = |t: f32| {
        let mut row = inner;
        for (p, (&a, &b)) in row.iter_mut().zip(inner.iter().zip(outer.iter())) {
            *p = a + (b - a) * t;
        }
        row
    };
    [inner, between(1.0 / 3.0), between(2.0 / 3.0), outer]
}

/// Parses the embedded data. It is compiled in and checked by the tests, so
/// a malformed file is a build defect and panics.
fn parse(text: &str) -> Vec<Patch> {
    let mut lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    let count = |line: Option<&str>, key: &str| -> usize {
        let line = line.unwrap_or_default();
        let rest = line
            .strip_prefix(key)
            .unwrap_or_else(|| panic!("teapot data: expected '{key} N', got '{line}'"));
        rest.trim().parse().expect("teapot data: bad count")
    };
    let n_points = count(lines.next(), "points");
    let points: Vec<Vec3> = (0..n_points)
        .map(|_| {
            let v: Vec<f32> = lines
                .next()
                .expect("teapot data: missing point")
                .split_whitespace()
                .map(|t| t.parse().expect("teapot data: bad coordinate"))
                .collect();
            assert_eq!(v.len(), 3, "teapot data: a point has 3 coordinates");
            // z-up to +y-up: (x, y, z) ↦ (x, z, −y), a proper rotation.
            Vec3::new(v[0], v[2], -v[1])
        })
        .collect();
    let n_patches = count(lines.next(), "patches");
    assert_eq!(n_patches, DATA_PATCH_COUNT, "teapot data: patch count");
    (0..n_patches)
        .map(|_| {
            let idx: Vec<usize> = lines
                .next()
                .expect("teapot data: missing patch")
                .split_whitespace()
                .map(|t| t.parse().expect("teapot data: bad index"))
                .collect();
            assert_eq!(idx.len(), 16, "teapot data: a patch has 16 indices");
            let mut net = [[Vec3::ZERO; 4]; 4];
            for (k, &i) in idx.iter().enumerate() {
                net[k / 4][k % 4] = points[i];
            }
            net
        })
        .collect()
}

/// Cubic Bernstein weights at `t`.
fn bernstein(t: f32) -> [f32; 4] {
    let s = 1.0 - t;
    [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t]
}

/// The cubic Bézier curve of `c` at `t`, summed in a fixed order.
fn curve(c: &[Vec3; 4], t: f32) -> Vec3 {
    let b = bernstein(t);
    c[0] * b[0] + c[1] * b[1] + c[2] * b[2] + c[3] * b[3]
}

/// Sort key of a point: its coordinates' bits, −0 taken as +0.
fn key(p: Vec3) -> [u32; 3] {
    [
        (p.x + 0.0).to_bits(),
        (p.y + 0.0).to_bits(),
        (p.z + 0.0).to_bits(),
    ]
}

/// Point `k` of `n` along the boundary curve `c`, evaluated from the
/// canonical order of its control points so any two patches sharing this
/// boundary (in either direction) get the same bits.
fn boundary_point(c: [Vec3; 4], k: u32, n: u32) -> Vec3 {
    if c.iter().all(|&p| key(p) == key(c[0])) {
        return c[0]; // A pole: the whole boundary is one point.
    }
    let rev = [c[3], c[2], c[1], c[0]];
    let forward = c.map(key);
    let backward = rev.map(key);
    let (c, k) = if backward < forward || (backward == forward && 2 * k > n) {
        (rev, n - k)
    } else {
        (c, k)
    };
    curve(&c, k as f32 / n as f32)
}

/// The point at grid position (i, j) of `n` on `patch` (u = i/n, v = j/n).
fn patch_point(patch: &Patch, i: u32, j: u32, n: u32) -> Vec3 {
    let col = |c: usize| [patch[0][c], patch[1][c], patch[2][c], patch[3][c]];
    if j == 0 {
        boundary_point(patch[0], i, n)
    } else if j == n {
        boundary_point(patch[3], i, n)
    } else if i == 0 {
        boundary_point(col(0), j, n)
    } else if i == n {
        boundary_point(col(3), j, n)
    } else {
        let u = i as f32 / n as f32;
        let v = j as f32 / n as f32;
        let rows = [
            curve(&patch[0], u),
            curve(&patch[1], u),
            curve(&patch[2], u),
            curve(&patch[3], u),
        ];
        curve(&rows, v)
    }
}

/// The teapot as in the data's units, rotated to +y-up but not yet centred
/// or scaled: [`PATCH_COUNT`]·`detail`² quads, welded.
pub fn raw_teapot(detail: u32) -> Result<Mesh> {
    let n = detail.max(1);
    let per = ((n + 1) * (n + 1)) as usize;
    let mut positions = Vec::with_capacity(PATCH_COUNT * per);
    let mut indices = Vec::with_capacity(PATCH_COUNT * 4 * (n * n) as usize);
    for patch in patches() {
        let base = positions.len() as u32;
        for j in 0..=n {
            for i in 0..=n {
                positions.push(patch_point(patch, i, j, n));
            }
        }
        let at = |i: u32, j: u32| base + j * (n + 1) + i;
        for j in 0..n {
            for i in 0..n {
                indices.extend_from_slice(&[
                    at(i, j),
                    at(i + 1, j),
                    at(i + 1, j + 1),
                    at(i, j + 1),
                ]);
            }
        }
    }
    Mesh::from_indexed(PolygonKind::Quad, &positions, &indices)
}

/// The unit teapot: [`raw_teapot`] with its bounding-box centre moved to the
/// origin and scaled uniformly so its largest extent is 2 (it fits
/// [−1, 1]³ and touches the two faces across its longest axis, x: spout to
/// handle).
pub fn unit_teapot(detail: u32) -> Result<Mesh> {
    let mut mesh = raw_teapot(detail)?;
    let (lo, hi) = bounds(&mesh.positions);
    let centre = (lo + hi) * 0.5;
    let scale = 2.0 / (hi - lo).max_element();
    for p in &mut mesh.positions {
        *p = ((*p - centre) * scale).clamp(Vec3::NEG_ONE, Vec3::ONE);
    }
    Ok(mesh)
}

/// The axis-aligned bounding box of `points`.
fn bounds(points: &[Vec3]) -> (Vec3, Vec3) {
    points.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    )
}
