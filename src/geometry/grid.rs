//! Quad grids on the faces of an axis-aligned box, shared by the cube
//! (docs/SCENE_FORMAT.md) and the room (docs/MODELS.md#conventions).

use glam::Vec3;

/// Appends to `positions`/`indices` an `n`×`n` grid of quads covering the
/// face of the box `lo..hi` perpendicular to `axis` (0 = x, 1 = y, 2 = z), at
/// `hi` when `high` and at `lo` otherwise, wound counter-clockwise seen from
/// the side `normal_sign` (+1 or −1) points to along `axis`.
///
/// Grid coordinates are `lo + (hi − lo)·(k/n)` on every face, so points on an
/// edge shared by two faces have bit-identical coordinates and weld, and the
/// outermost points lie exactly on `lo` and `hi`.
///
/// Returns whether the face's points are all distinct, as welding tells
/// them apart: its coordinates strictly increase along both of its axes
/// (they do unless the box is thinner there than the float spacing). Such
/// a face alone is already welded: [`Mesh::from_indexed`] would give back
/// its points and indices as they are.
///
/// [`Mesh::from_indexed`]: crate::geometry::mesh::Mesh::from_indexed
pub(crate) fn box_face(
    positions: &mut Vec<Vec3>,
    indices: &mut Vec<u32>,
    (lo, hi): (Vec3, Vec3),
    axis: usize,
    high: bool,
    normal_sign: f32,
    n: u32,
) -> bool {
    let n = n.max(1);
    let a1 = (axis + 1) % 3;
    let a2 = (axis + 2) % 3;
    // e_a1 × e_a2 = e_axis (cyclic order), so (u, v) = (a1, a2) winds
    // counter-clockwise seen from +axis; swap for −axis.
    let (ua, va) = if normal_sign > 0.0 {
        (a1, a2)
    } else {
        (a2, a1)
    };
    let coord = |a: usize, k: u32| lo[a] + (hi[a] - lo[a]) * (k as f32 / n as f32);
    let base = positions.len() as u32;
    let fixed = if high { hi[axis] } else { lo[axis] };
    for j in 0..=n {
        for i in 0..=n {
            let mut p = Vec3::ZERO;
            p[axis] = fixed;
            p[ua] = coord(ua, i);
            p[va] = coord(va, j);
            positions.push(p);
        }
    }
    let at = |i: u32, j: u32| base + j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            indices.extend_from_slice(&[at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    // Strictly increasing: no two equal, and never both −0 and +0 (which
    // welding takes as one).
    let increasing = |a: usize| (0..n).all(|k| coord(a, k) < coord(a, k + 1));
    increasing(ua) && increasing(va)
}
