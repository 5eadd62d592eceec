//! Tessellation of the scene's shapes (docs/SCENE_FORMAT.md). Every shape is built at
//! unit size centred on the origin (fitting [−1, 1]³ and touching two
//! opposite faces of it), then scaled by `size` and moved to `position`.

pub mod cube;
pub mod sphere;
pub mod teapot;
pub mod torus;

use glam::Vec3;
use serde::{Deserialize, Serialize};

use crate::error::{Error, ErrorCode, Result};
use crate::geometry::mesh::Mesh;

/// The shapes an object can have (docs/SCENE_FORMAT.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    /// A sphere of radius `size`.
    Sphere,
    /// An axis-aligned cube of edge `2·size`.
    Cube,
    /// A torus lying flat (axis +y), tube radius size/3, ring radius 2·size/3.
    Torus,
    /// The Newell teapot scaled so its largest extent is `2·size`.
    Teapot,
}

impl Shape {
    /// All shapes, in the order the docs list them.
    pub const ALL: [Shape; 4] = [Shape::Sphere, Shape::Cube, Shape::Torus, Shape::Teapot];

    /// The canonical lower-case name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Cube => "cube",
            Shape::Torus => "torus",
            Shape::Teapot => "teapot",
        }
    }

    /// The smallest `detail` accepted.
    pub fn min_detail(self) -> u32 {
        match self {
            Shape::Sphere | Shape::Torus => 3,
            Shape::Cube | Shape::Teapot => 1,
        }
    }

    /// The largest `detail` accepted: no shape exceeds 2 million triangles (docs/SCENE_FORMAT.md).
    pub fn max_detail(self) -> u32 {
        match self {
            Shape::Sphere | Shape::Torus => 1400,
            Shape::Cube => 400,
            Shape::Teapot => 166,
        }
    }

    /// Triangles in the shape's mesh at `detail` (quads count as two):
    /// - sphere: `detail` segments around, rings = max(2, detail/2),
    ///   2·segments·(rings − 1) triangles (the pole rows are fans);
    /// - cube: each face a `detail`×`detail` grid of quads, 12·detail²;
    /// - torus: `detail` segments around the ring, max(3, detail/2) around
    ///   the tube, all quads;
    /// - teapot: each of its 36 patches (the data's 32 Bézier patches and
    ///   the 4 that close the ring under the lid) a `detail`×`detail` grid of
    ///   quads, 72·detail².
    pub fn triangle_count(self, detail: u32) -> u64 {
        let d = detail as u64;
        match self {
            Shape::Sphere => 2 * d * ((d / 2).max(2) - 1),
            Shape::Cube => 12 * d * d,
            Shape::Torus => 2 * d * (d / 2).max(3),
            Shape::Teapot => 72 * d * d,
        }
    }

    /// The shape's own default `detail` (tessellation fineness).
    pub fn default_detail(self) -> u32 {
        match self {
            Shape::Sphere => 64,
            Shape::Cube => 1,
            Shape::Torus => 48,
            Shape::Teapot => 8,
        }
    }
}

/// The most triangles one shape's mesh may have (docs/SCENE_FORMAT.md).
pub const MAX_TRIANGLES: u64 = 2_000_000;

/// The most triangles all of a scene's objects together may have: keeps a
/// render of 64 objects at their finest detail an error, not an
/// out-of-memory kill (a scene at the limit renders in about 400 MB).
pub const MAX_SCENE_TRIANGLES: u64 = 4_000_000;

/// Checks the total triangle count of a scene's objects, each given as its
/// shape and detail, against [`MAX_SCENE_TRIANGLES`] before anything is
/// tessellated (INVALID_MESH naming `Object`).
pub fn check_scene_triangles(objects: impl IntoIterator<Item = (Shape, u32)>) -> Result<()> {
    let total: u64 = objects
        .into_iter()
        .map(|(shape, detail)| shape.triangle_count(detail.min(1 << 20)))
        .fold(0u64, u64::saturating_add);
    if total > MAX_SCENE_TRIANGLES {
        return Err(Error::one(
            crate::error::Problem::new(
                ErrorCode::InvalidMesh,
                format!(
                    "the objects together would have {total} triangles; at most \
                     {MAX_SCENE_TRIANGLES} are allowed in one scene (lower their detail)"
                ),
            )
            .field("Object")
            .value(total.to_string()),
        ));
    }
    Ok(())
}

/// The unit-size mesh of `shape` at `detail`, centred on the origin.
///
/// Errors: INVALID_MESH when `detail` is below [`Shape::min_detail`] or the
/// mesh would exceed [`MAX_TRIANGLES`] triangles (checked before anything is
/// allocated).
pub fn unit_shape(shape: Shape, detail: u32) -> Result<Mesh> {
    if detail < shape.min_detail() {
        return Err(Error::new(
            ErrorCode::InvalidMesh,
            format!(
                "a {}'s detail must be at least {} (got {detail})",
                shape.name(),
                shape.min_detail()
            ),
        ));
    }
    // Any detail above MAX_TRIANGLES is far over the limit for every shape;
    // refusing it first also keeps the count below from overflowing.
    let triangles = if u64::from(detail) > MAX_TRIANGLES {
        u64::MAX
    } else {
        shape.triangle_count(detail)
    };
    if triangles > MAX_TRIANGLES {
        return Err(Error::new(
            ErrorCode::InvalidMesh,
            format!(
                "a {} at detail {detail} would have {} triangles; at most {MAX_TRIANGLES} are allowed (detail ≤ {})",
                shape.name(),
                if triangles == u64::MAX { "far over".to_string() } else { triangles.to_string() },
                shape.max_detail()
            ),
        ));
    }
    match shape {
        Shape::Sphere => sphere::unit_sphere(detail, detail / 2),
        Shape::Cube => cube::unit_cube(detail),
        Shape::Torus => torus::unit_torus(detail),
        Shape::Teapot => teapot::unit_teapot(detail),
    }
}

/// The sines and cosines of `n` equal steps round a `turn`: entry k is
/// `(turn · k / n).sin_cos()`, the angle rounded as the shapes write it.
/// Worked out once for a shape's inner loop instead of once per point.
pub(super) fn steps_round(turn: f32, n: u32) -> Vec<(f32, f32)> {
    (0..n)
        .map(|k| (turn * k as f32 / n as f32).sin_cos())
        .collect()
}

/// The mesh of `shape` at `detail` in world space: scaled by `size` and
/// moved to `position` (docs/SCENE_FORMAT.md).
///
/// Errors: as [`unit_shape`].
pub fn tessellate(shape: Shape, detail: u32, position: Vec3, size: f32) -> Result<Mesh> {
    let mut mesh = unit_shape(shape, detail)?;
    mesh.transform(position, size);
    Ok(mesh)
}
