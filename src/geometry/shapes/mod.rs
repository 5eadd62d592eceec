//! Tessellation of the scene's shapes (SPEC §3).

pub mod sphere;

use crate::error::Result;
use crate::geometry::mesh::Mesh;
use crate::scene::{Object, Shape};

/// The object's mesh in world space: shape at `detail`, scaled by `size`
/// and moved to `position`.
pub fn tessellate(object: &Object) -> Result<Mesh> {
    let detail = object.effective_detail();
    let mut mesh = match object.shape {
        Shape::Sphere => sphere::unit_sphere(detail, detail / 2)?,
        _ => sphere::unit_sphere(detail.max(8), detail.max(8) / 2)?,
    };
    mesh.transform(object.position, object.size);
    Ok(mesh)
}
