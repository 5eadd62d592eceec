//! Tessellation of the scene's shapes (docs/SCENE_FORMAT.md). Every shape is built at
//! unit size centred on the origin (fitting [−1, 1]³ and touching two
//! opposite faces of it), then scaled by `size` and moved to `position`.

pub mod cube;
pub mod sphere;
pub mod teapot;
pub mod torus;

use crate::error::{Error, ErrorCode, Result};
use crate::geometry::mesh::Mesh;
use crate::scene::{Object, Shape};

/// The most triangles one shape's mesh may have (docs/SCENE_FORMAT.md).
pub const MAX_TRIANGLES: u64 = 2_000_000;

/// The most triangles all of a scene's objects together may have: keeps a
/// render of 64 objects at their finest detail an error, not an
/// out-of-memory kill (a scene at the limit renders in about 400 MB).
pub const MAX_SCENE_TRIANGLES: u64 = 4_000_000;

/// Checks the objects' total triangle count against [`MAX_SCENE_TRIANGLES`]
/// before anything is tessellated (INVALID_MESH naming `Object`).
pub fn check_scene_triangles(objects: &[Object]) -> Result<()> {
    let total: u64 = objects
        .iter()
        .map(|o| o.shape.triangle_count(o.effective_detail().min(1 << 20)))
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

/// The object's mesh in world space: its shape at its effective detail,
/// scaled by `size` and moved to `position` (docs/SCENE_FORMAT.md).
///
/// Errors: as [`unit_shape`].
pub fn tessellate(object: &Object) -> Result<Mesh> {
    let mut mesh = unit_shape(object.shape, object.effective_detail())?;
    mesh.transform(object.position, object.size);
    Ok(mesh)
}
