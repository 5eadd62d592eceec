//! The UV sphere (docs/SCENE_FORMAT.md: radius `size`, `detail` segments around,
//! `detail/2` rings).

use glam::Vec3;
use std::f32::consts::PI;

use crate::error::Result;
use crate::geometry::mesh::Mesh;
use crate::geometry::polygon::PolygonKind;

/// A unit sphere centred on the origin: `segments` around (≥ 3), `rings`
/// from pole to pole (≥ 2). All triangles; the pole rows are fans.
pub fn unit_sphere(segments: u32, rings: u32) -> Result<Mesh> {
    let segments = segments.max(3);
    let rings = rings.max(2);
    let mut positions = Vec::with_capacity(((rings + 1) * segments) as usize);
    // φ of each segment: 2π · seg / segments.
    let around = super::steps_round(2.0 * PI, segments);
    // Ring 0 is the north pole (+y), ring `rings` the south pole.
    for ring in 0..=rings {
        let theta = PI * ring as f32 / rings as f32;
        let (st, ct) = theta.sin_cos();
        for &(sp, cp) in &around {
            let p = if ring == 0 {
                Vec3::Y
            } else if ring == rings {
                Vec3::NEG_Y
            } else {
                Vec3::new(st * cp, ct, -st * sp)
            };
            positions.push(p);
        }
    }
    let at = |ring: u32, seg: u32| ring * segments + seg % segments;
    // Two triangles a quad, one in each of the two pole rows.
    let mut indices = Vec::with_capacity((3 * segments * (2 * rings - 2)) as usize);
    for ring in 0..rings {
        for seg in 0..segments {
            let a = at(ring, seg);
            let b = at(ring + 1, seg);
            let c = at(ring + 1, seg + 1);
            let d = at(ring, seg + 1);
            // Counter-clockwise seen from outside: a (upper), b (lower), c (lower, next), d (upper, next).
            if ring != 0 {
                indices.extend_from_slice(&[a, b, d]);
            }
            if ring != rings - 1 {
                indices.extend_from_slice(&[d, b, c]);
            }
        }
    }
    Mesh::from_indexed(PolygonKind::Triangle, &positions, &indices)
}
