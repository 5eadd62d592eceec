//! Scene preparation: every surface's mesh in world space, flattened into
//! one vertex and triangle list, with normals (docs/MODELS.md#normals-and-shading) and, for Flat and
//! Gouraud shading, the colours lit per polygon or per vertex.

use glam::Vec3;
use rayon::prelude::*;

use super::channel::View;
use crate::error::Result;
use crate::geometry::room::{Wall, ROOM_SUBDIVISIONS};
use crate::geometry::{shapes, Mesh, PolygonKind};
use crate::lighting::{
    constants, shade, shade_with, PreparedLight, PreparedMaterial, TermConstants,
};
use crate::scene::{LightingModel, Material, Object, Scene, ShadingModel};

/// What a surface of the prepared scene is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SurfaceKind {
    /// The scene's object of this index.
    Object(usize),
    /// One of the room's six walls.
    Room(Wall),
}

/// One mesh of the prepared scene and where its data sits in the flat arrays.
#[derive(Debug, Clone)]
pub struct Surface {
    /// What it is.
    pub kind: SurfaceKind,
    /// Its material, as the scene gives it ([`Lighting::materials`] holds
    /// it prepared for the frame's lighting model).
    pub material: Material,
    /// The mesh in world space.
    pub mesh: Mesh,
    /// Index of its first vertex in [`Geometry::positions`].
    pub first_vertex: u32,
    /// Index of its first polygon in [`Geometry::polygon_normals`].
    pub first_polygon: u32,
}

/// One triangle to rasterise: three global vertex indices, the global
/// polygon it belongs to and its surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Triangle {
    /// Global vertex indices, counter-clockwise seen from outside.
    pub v: [u32; 3],
    /// Global polygon index.
    pub polygon: u32,
    /// Index into [`Geometry::surfaces`].
    pub surface: u32,
}

/// The world-space geometry of a scene: depends only on the shapes, their
/// placement and the room, so it is kept while only materials, lights or
/// models change.
#[derive(Debug, Clone, Default)]
pub struct Geometry {
    /// Every surface (objects first, then the room's walls).
    pub surfaces: Vec<Surface>,
    /// All vertex positions.
    pub positions: Vec<Vec3>,
    /// All vertex normals (docs/MODELS.md#normals-and-shading: normalised sum of the surface normals
    /// of the polygons sharing the welded position).
    pub normals: Vec<Vec3>,
    /// All polygons' unit surface normals (zero for degenerate polygons).
    pub polygon_normals: Vec<Vec3>,
    /// All polygons' centroids.
    pub centroids: Vec<Vec3>,
    /// The surface of each polygon.
    pub polygon_surface: Vec<u32>,
    /// All triangles (quads split into (0,1,2) and (0,2,3)).
    pub triangles: Vec<Triangle>,
}

/// The key deciding whether [`Geometry`] can be reused.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryKey {
    objects: Vec<(crate::scene::Shape, u32, [u32; 3], u32)>,
    room: Option<[u32; 3]>,
}

impl GeometryKey {
    /// The key of a scene's geometry.
    pub fn of(scene: &Scene) -> Self {
        GeometryKey {
            objects: scene.objects.iter().map(Self::object).collect(),
            room: Self::room(scene),
        }
    }

    /// Whether `scene` has this key, compared without allocating.
    pub fn matches(&self, scene: &Scene) -> bool {
        self.room == Self::room(scene)
            && self.objects.len() == scene.objects.len()
            && self
                .objects
                .iter()
                .zip(&scene.objects)
                .all(|(k, o)| *k == Self::object(o))
    }

    fn object(o: &Object) -> (crate::scene::Shape, u32, [u32; 3], u32) {
        (
            o.shape,
            o.effective_detail(),
            o.position.to_array().map(f32::to_bits),
            o.size.to_bits(),
        )
    }

    fn room(scene: &Scene) -> Option<[u32; 3]> {
        scene
            .room
            .then(|| scene.room_size().to_array().map(f32::to_bits))
    }
}

impl Geometry {
    /// Tessellates every object and the room.
    pub fn build(scene: &Scene) -> Result<Geometry> {
        shapes::check_scene_triangles(&scene.objects)?;
        let object_meshes: Vec<Mesh> = scene
            .objects
            .par_iter()
            .map(shapes::tessellate)
            .collect::<Result<Vec<_>>>()?;
        let mut g = Geometry::default();
        for (i, (mesh, object)) in object_meshes.into_iter().zip(&scene.objects).enumerate() {
            g.push(SurfaceKind::Object(i), &object.material, mesh);
        }
        if scene.room {
            for wall in Wall::ALL {
                g.push(
                    SurfaceKind::Room(wall),
                    &Material::room(),
                    wall.mesh(scene.room_size(), ROOM_SUBDIVISIONS),
                );
            }
        }
        Ok(g)
    }

    /// Takes the objects' materials from `scene` (whose shapes are the ones
    /// this geometry was built from).
    pub fn update_materials(&mut self, scene: &Scene) {
        for s in &mut self.surfaces {
            if let SurfaceKind::Object(i) = s.kind {
                if let Some(o) = scene.objects.get(i) {
                    s.material = o.material;
                }
            }
        }
    }

    fn push(&mut self, kind: SurfaceKind, material: &Material, mesh: Mesh) {
        let surface = self.surfaces.len() as u32;
        let first_vertex = self.positions.len() as u32;
        let first_polygon = self.polygon_normals.len() as u32;
        self.positions.extend_from_slice(&mesh.positions);
        self.normals.extend(mesh.vertex_normals());
        for p in 0..mesh.polygon_count() {
            let normal = mesh.surface_normal(p);
            self.polygon_normals.push(normal);
            self.centroids.push(mesh.centroid(p));
            self.polygon_surface.push(surface);
            let polygon = first_polygon + p as u32;
            // Degenerate polygons carry no normal and add nothing (docs/MODELS.md#normals-and-shading).
            if normal == Vec3::ZERO {
                continue;
            }
            let idx = mesh.polygon_indices(p);
            let g = |k: usize| first_vertex + idx[k];
            let mut tri = |a: usize, b: usize, c: usize| {
                if idx[a] != idx[b] && idx[b] != idx[c] && idx[a] != idx[c] {
                    self.triangles.push(Triangle {
                        v: [g(a), g(b), g(c)],
                        polygon,
                        surface,
                    });
                }
            };
            tri(0, 1, 2);
            if mesh.kind == PolygonKind::Quad {
                tri(0, 2, 3);
            }
        }
        self.surfaces.push(Surface {
            kind,
            material: *material,
            mesh,
            first_vertex,
            first_polygon,
        });
    }
}

/// Per-frame lighting data: the models, lights and the colours lit ahead of
/// rasterisation for Flat (per polygon) and Gouraud (per vertex) shading.
#[derive(Debug, Clone, Default)]
pub struct Lighting {
    /// The lighting model in use.
    pub model: LightingModel,
    /// The shading model in use.
    pub shading: ShadingModel,
    /// The lights, prepared.
    pub lights: Vec<PreparedLight>,
    /// The observer's position.
    pub eye: Vec3,
    /// Flat shading: each polygon's clamped colour, lit at its centroid with
    /// its surface normal (docs/MODELS.md#normals-and-shading). Empty otherwise.
    pub polygon_colours: Vec<Vec3>,
    /// Gouraud shading: each vertex's clamped colour, lit with its vertex
    /// normal (docs/MODELS.md#normals-and-shading). Empty otherwise.
    pub vertex_colours: Vec<Vec3>,
    /// Each surface's material, prepared for the lighting model.
    pub materials: Vec<PreparedMaterial>,
    /// Each surface's [`TermConstants`] for every light, surface-major.
    pub constants: Vec<TermConstants>,
}

impl Lighting {
    /// Lights the geometry for the given models, keeping the terms `view`
    /// shows (`docs/MODELS.md#channels`).
    pub fn compute(
        &mut self,
        geometry: &Geometry,
        scene: &Scene,
        model: LightingModel,
        shading: ShadingModel,
        view: View,
    ) {
        self.model = model;
        self.shading = shading;
        self.eye = scene.observer.position;
        self.lights.clear();
        self.lights
            .extend(scene.lights.iter().map(PreparedLight::new));
        self.polygon_colours.clear();
        self.vertex_colours.clear();
        self.constants.clear();
        self.materials.clear();
        for s in &geometry.surfaces {
            let m = PreparedMaterial::new(&s.material, model);
            self.materials.push(m);
            self.constants.extend(
                self.lights
                    .iter()
                    .enumerate()
                    .map(|(k, l)| view.keep(k, constants(model, &m, l))),
            );
        }
        let (lights, eye, materials) = (&self.lights[..], self.eye, &self.materials[..]);
        let all = &self.constants[..];
        // The colour at p of surface s: the model as `explain` evaluates it,
        // or, for a channel, with the masked constants.
        let colour = |s: usize, m: &PreparedMaterial, p: Vec3, n: Vec3| {
            if view.is_picture() {
                shade(model, m, lights, eye, p, n)
            } else {
                let k = &all[s * lights.len()..(s + 1) * lights.len()];
                shade_with(model, m, lights, k, eye, p, n)
            }
        };
        match shading {
            ShadingModel::Flat => {
                let n = geometry.polygon_normals.len();
                self.polygon_colours.resize(n, Vec3::ZERO);
                self.polygon_colours
                    .par_iter_mut()
                    .enumerate()
                    .with_min_len(256)
                    .for_each(|(i, c)| {
                        let s = geometry.polygon_surface[i] as usize;
                        *c = colour(
                            s,
                            &materials[s],
                            geometry.centroids[i],
                            geometry.polygon_normals[i],
                        );
                    });
            }
            ShadingModel::Gouraud => {
                self.vertex_colours
                    .resize(geometry.positions.len(), Vec3::ZERO);
                for (si, (s, m)) in geometry.surfaces.iter().zip(materials).enumerate() {
                    let start = s.first_vertex as usize;
                    let end = start + s.mesh.positions.len();
                    self.vertex_colours[start..end]
                        .par_iter_mut()
                        .enumerate()
                        .with_min_len(256)
                        .for_each(|(k, c)| {
                            let v = start + k;
                            *c = colour(si, m, geometry.positions[v], geometry.normals[v]);
                        });
                }
            }
            ShadingModel::Phong => {}
        }
    }
}

impl Lighting {
    /// The term constants of every light on surface `surface`.
    #[inline]
    pub fn constants_of(&self, surface: u32) -> &[TermConstants] {
        let n = self.lights.len();
        let start = surface as usize * n;
        &self.constants[start..start + n]
    }
}

/// The material of an object, prepared for `model` (for callers outside
/// the pipeline).
pub fn object_material(object: &Object, model: LightingModel) -> PreparedMaterial {
    PreparedMaterial::new(&object.material, model)
}
