//! The scene's meshes as the exported shaders read them: per surface, the
//! vertex attributes of the shading model and the triangles the renderer
//! draws (degenerate polygons left out, quads split into two triangles).

use glam::Vec3;

use crate::render::prepare::{Geometry, SurfaceKind};
use crate::scene::{Scene, ShadingModel};

/// The vertex attributes of a shading model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Gouraud and Phong shading: `a_position` and `a_normal` (the welded
    /// vertex normal), indexed.
    Smooth,
    /// Flat shading: `a_position`, `a_centroid` and `a_face_normal` (of the
    /// triangle's polygon), three vertices per triangle.
    Flat,
}

/// One vertex attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Attribute {
    /// Its location.
    pub location: u32,
    /// Its name (`a_…`).
    pub name: &'static str,
    /// What it holds, for the header comment.
    pub doc: &'static str,
}

impl Layout {
    /// The layout of `shading`.
    pub fn of(shading: ShadingModel) -> Layout {
        match shading {
            ShadingModel::Flat => Layout::Flat,
            ShadingModel::Gouraud | ShadingModel::Phong => Layout::Smooth,
        }
    }

    /// Its attributes, each a vec3, in location order.
    pub fn attributes(self) -> &'static [Attribute] {
        const POSITION: Attribute = Attribute {
            location: 0,
            name: "a_position",
            doc: "the vertex position (world space)",
        };
        match self {
            Layout::Smooth => &[
                POSITION,
                Attribute {
                    location: 1,
                    name: "a_normal",
                    doc: "the unit vertex normal: the normalised sum of the surface normals of the polygons sharing the position (docs/MODELS.md#normals-and-shading)",
                },
            ],
            Layout::Flat => &[
                POSITION,
                Attribute {
                    location: 1,
                    name: "a_centroid",
                    doc: "the centroid of the vertex's polygon (the point Flat shading lights)",
                },
                Attribute {
                    location: 2,
                    name: "a_face_normal",
                    doc: "the unit surface normal of the vertex's polygon",
                },
            ],
        }
    }
}

/// One surface's mesh, ready to upload.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceMesh {
    /// A name for it: `object-0-sphere`, `room-floor`, ….
    pub name: String,
    /// Its index in the prepared scene's surfaces.
    pub surface: usize,
    /// The vertices, each the layout's attributes one after the other.
    pub vertices: Vec<f32>,
    /// Three vertex indices per triangle (Smooth); empty for Flat, whose
    /// vertices are the triangles' corners in order.
    pub indices: Vec<u32>,
    /// How many triangles it draws.
    pub triangles: usize,
}

/// The name of a surface of `scene`.
pub fn surface_name(scene: &Scene, kind: SurfaceKind) -> String {
    match kind {
        SurfaceKind::Object(i) => {
            let shape = scene.objects.get(i).map_or("object", |o| o.shape.name());
            format!("object-{i}-{shape}")
        }
        SurfaceKind::Room(wall) => format!("room-{}", wall.name().replace(' ', "-")),
    }
}

/// Every surface of `geometry` in `layout`, in drawing order.
pub fn surface_meshes(scene: &Scene, geometry: &Geometry, layout: Layout) -> Vec<SurfaceMesh> {
    let mut out: Vec<SurfaceMesh> = geometry
        .surfaces
        .iter()
        .enumerate()
        .map(|(i, s)| SurfaceMesh {
            name: surface_name(scene, s.kind),
            surface: i,
            vertices: Vec::new(),
            indices: Vec::new(),
            triangles: 0,
        })
        .collect();
    let push3 = |v: &mut Vec<f32>, p: Vec3| v.extend_from_slice(&p.to_array());
    if layout == Layout::Smooth {
        for (m, s) in out.iter_mut().zip(&geometry.surfaces) {
            let start = s.first_vertex as usize;
            let end = start + s.mesh.positions.len();
            for v in start..end {
                push3(&mut m.vertices, geometry.positions[v]);
                push3(&mut m.vertices, geometry.normals[v]);
            }
        }
    }
    for t in &geometry.triangles {
        let m = &mut out[t.surface as usize];
        m.triangles += 1;
        match layout {
            Layout::Smooth => {
                let first = geometry.surfaces[t.surface as usize].first_vertex;
                m.indices.extend(t.v.iter().map(|&v| v - first));
            }
            Layout::Flat => {
                let p = t.polygon as usize;
                for &v in &t.v {
                    push3(&mut m.vertices, geometry.positions[v as usize]);
                    push3(&mut m.vertices, geometry.centroids[p]);
                    push3(&mut m.vertices, geometry.polygon_normals[p]);
                }
            }
        }
    }
    out
}
