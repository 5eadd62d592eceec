//! Geometry: meshes, polygons, the shapes, the room, normals and ray hits
//! (docs/MODELS.md#normals-and-shading).

mod grid;
pub mod mesh;
pub mod normal_map;
pub mod normal_rule;
pub mod polygon;
pub mod query;
pub mod ray;
pub mod room;
pub mod shapes;
mod weld;

pub use mesh::Mesh;
pub use normal_map::NormalMap;
pub use normal_rule::NormalRule;
pub use polygon::{Polygon, PolygonKind};
pub use query::{triangle_corners, Hit, QUAD_SPLIT, RAY_T_MIN};
pub use ray::Ray;
pub use room::{room_meshes, Wall, ROOM_SUBDIVISIONS};
pub use shapes::{tessellate, Shape};
