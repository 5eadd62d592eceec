//! Geometry: meshes, polygons, the shapes, normals and ray hits (SPEC §4).

pub mod mesh;
pub mod ray;
pub mod shapes;

pub use mesh::{Mesh, PolygonKind};
pub use ray::Ray;
