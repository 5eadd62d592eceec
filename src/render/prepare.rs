//! Scene preparation: every surface's mesh in world space, flattened into
//! one vertex and triangle list, with normals (docs/MODELS.md#normals-and-shading) and, for Flat and
//! Gouraud shading, the colours lit per polygon or per vertex.

use glam::Vec3;
use rayon::prelude::*;

use super::camera::Camera;
use super::channel::{quantity, QuantityFrame, View};
use crate::error::Result;
use crate::geometry::room::{Wall, ROOM_SUBDIVISIONS};
use crate::geometry::{shapes, Mesh, NormalRule, PolygonKind};
use crate::lighting::{
    constants, shade, shade_with, PreparedLight, PreparedMaterial, TermConstants,
};
use crate::scene::{LightingModel, Material, Object, Scene, ShadingModel};

/// Vertices per task when lighting them for Gouraud shading.
const VERTEX_CHUNK: usize = 512;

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
    /// The mesh in world space (under [`NormalRule::Face`] each polygon
    /// has corners of its own).
    pub mesh: Mesh,
    /// The rule its vertex normals follow (docs/MODELS.md#normal-rules).
    pub normals: NormalRule,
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

/// What of an object its tessellation depends on: shape, detail, position,
/// size (as bits) and the normal rule.
type ObjectKey = (crate::scene::Shape, u32, [u32; 3], u32, NormalRule);

/// The key deciding whether [`Geometry`] can be reused.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryKey {
    objects: Vec<ObjectKey>,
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

    fn object(o: &Object) -> ObjectKey {
        (
            o.shape,
            o.effective_detail(),
            o.position.to_array().map(f32::to_bits),
            o.size.to_bits(),
            o.normals,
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
        // Every object and wall is tessellated at once, on all cores.
        let walls: &[Wall] = if scene.room { &Wall::ALL } else { &[] };
        let kinds: Vec<SurfaceKind> = (0..scene.objects.len())
            .map(SurfaceKind::Object)
            .chain(walls.iter().map(|&w| SurfaceKind::Room(w)))
            .collect();
        let meshes: Vec<Tessellated> = kinds
            .par_iter()
            .map(|&kind| {
                let (mesh, rule) = match kind {
                    SurfaceKind::Object(i) => {
                        let o = &scene.objects[i];
                        (shapes::tessellate(o)?, o.normals)
                    }
                    SurfaceKind::Room(wall) => (
                        wall.mesh(scene.room_size(), ROOM_SUBDIVISIONS),
                        NormalRule::Welded,
                    ),
                };
                Ok(Tessellated::of(mesh, rule))
            })
            .collect::<Result<Vec<_>>>()?;
        let mut g = Geometry::default();
        let (vertices, polygons) = meshes.iter().fold((0, 0), |(v, p), t| {
            (v + t.mesh.positions.len(), p + t.surface_normals.len())
        });
        g.positions.reserve_exact(vertices);
        g.normals.reserve_exact(vertices);
        g.polygon_normals.reserve_exact(polygons);
        g.centroids.reserve_exact(polygons);
        g.polygon_surface.reserve_exact(polygons);
        g.triangles.reserve(polygons * 2);
        let room = Material::room();
        for (kind, t) in kinds.into_iter().zip(meshes) {
            let material = match kind {
                SurfaceKind::Object(i) => &scene.objects[i].material,
                SurfaceKind::Room(_) => &room,
            };
            g.push(kind, material, t);
        }
        Ok(g)
    }

    /// The geometry of meshes given as they are (in world space), each
    /// with its material and normal rule, in place of a scene's objects and
    /// room: surface i is [`SurfaceKind::Object`]`(i)`.
    pub fn from_meshes(meshes: Vec<(Mesh, Material, NormalRule)>) -> Geometry {
        let mut g = Geometry::default();
        for (i, (mesh, material, rule)) in meshes.into_iter().enumerate() {
            g.push(
                SurfaceKind::Object(i),
                &material,
                Tessellated::of(mesh, rule),
            );
        }
        g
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

    fn push(&mut self, kind: SurfaceKind, material: &Material, t: Tessellated) {
        let Tessellated {
            mesh,
            rule,
            surface_normals,
            vertex_normals,
            centroids,
        } = t;
        let surface = self.surfaces.len() as u32;
        let first_vertex = self.positions.len() as u32;
        let first_polygon = self.polygon_normals.len() as u32;
        self.positions.extend_from_slice(&mesh.positions);
        self.normals.extend_from_slice(&vertex_normals);
        self.polygon_normals.extend_from_slice(&surface_normals);
        self.centroids.extend_from_slice(&centroids);
        self.polygon_surface
            .extend(std::iter::repeat_n(surface, surface_normals.len()));
        for (p, &normal) in surface_normals.iter().enumerate() {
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
            normals: rule,
            first_vertex,
            first_polygon,
        });
    }
}

/// A surface's mesh with what is computed from it alone: computed for every
/// surface at once before the flat arrays are filled.
struct Tessellated {
    mesh: Mesh,
    rule: NormalRule,
    surface_normals: Vec<Vec3>,
    vertex_normals: Vec<Vec3>,
    centroids: Vec<Vec3>,
}

impl Tessellated {
    fn of(mesh: Mesh, rule: NormalRule) -> Tessellated {
        let surface_normals = mesh.surface_normals();
        let centroids = (0..mesh.polygon_count())
            .map(|p| mesh.centroid(p))
            .collect();
        let (mesh, vertex_normals) = rule.apply(mesh, &surface_normals);
        Tessellated {
            mesh,
            rule,
            surface_normals,
            vertex_normals,
            centroids,
        }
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
    /// A quantity channel's frame: the quantity is drawn in place of the
    /// lighting model (`docs/MODELS.md#channels`). `None` for the picture
    /// and the term channels.
    pub quantity: Option<QuantityFrame>,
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
        self.quantity = view.channel.quantity().map(|q| {
            let camera = Camera::new(&scene.observer, 1, 1);
            let far = geometry
                .positions
                .iter()
                .map(|&p| camera.to_camera(p).z)
                .fold(0.0f32, f32::max);
            QuantityFrame {
                quantity: q,
                light: view.light,
                eye: camera.eye,
                forward: camera.forward,
                depth_scale: if far > 0.0 { 1.0 / far } else { 0.0 },
            }
        });
        let (lights, eye, materials) = (&self.lights[..], self.eye, &self.materials[..]);
        let all = &self.constants[..];
        let frame = self.quantity;
        // The colour at p of surface s: the model as `explain` evaluates it,
        // or, for a channel, with the masked constants, or the quantity.
        let colour = |s: usize, m: &PreparedMaterial, p: Vec3, n: Vec3| {
            if let Some(frame) = &frame {
                quantity(frame, lights, p, n)
            } else if view.is_picture() {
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
                let n = geometry.positions.len();
                self.vertex_colours.resize(n, Vec3::ZERO);
                let surfaces = &geometry.surfaces[..];
                // One pass over every surface's vertices (one parallel
                // dispatch, not one per surface).
                self.vertex_colours
                    .par_chunks_mut(VERTEX_CHUNK)
                    .enumerate()
                    .for_each(|(c, out)| {
                        let start = c * VERTEX_CHUNK;
                        // The surface of the chunk's first vertex; the next
                        // ones as their vertices begin.
                        let mut s = surfaces
                            .partition_point(|s| s.first_vertex as usize <= start)
                            .saturating_sub(1);
                        for (k, out_colour) in out.iter_mut().enumerate() {
                            let v = start + k;
                            while surfaces
                                .get(s + 1)
                                .is_some_and(|next| next.first_vertex as usize <= v)
                            {
                                s += 1;
                            }
                            *out_colour = colour(
                                s,
                                &materials[s],
                                geometry.positions[v],
                                geometry.normals[v],
                            );
                        }
                    });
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
