//! Scene preparation: every surface's mesh in world space, flattened into
//! one vertex and triangle list, with normals (docs/MODELS.md#normals-and-shading) and, for Flat and
//! Gouraud shading, the colours lit per polygon or per vertex.

use std::ops::Range;

use glam::Vec3;
use rayon::prelude::*;

use super::camera::Camera;
use super::channel::{quantity, QuantityFrame, View};
use super::filling::{Filling, Stretch};
use super::light_ahead::light_points;
use crate::error::Result;
use crate::geometry::room::{Wall, ROOM_SUBDIVISIONS};
use crate::geometry::{shapes, Mesh, NormalRule, PolygonKind};
use crate::lanes::Cpu;
use crate::lighting::{constants, PreparedLight, PreparedMaterial, TermConstants};
use crate::scene::{LightingModel, Material, Object, Scene, ShadingModel};

/// Points (vertices or polygons) per task when lighting them for Gouraud
/// or Flat shading.
const POINT_CHUNK: usize = 512;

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
type ObjectKey = (crate::geometry::Shape, u32, [u32; 3], u32, NormalRule);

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
        shapes::check_scene_triangles(
            scene
                .objects
                .iter()
                .map(|o| (o.shape, o.effective_detail())),
        )?;
        // Every object and wall is tessellated at once, on all cores.
        let walls: &[Wall] = if scene.room { &Wall::ALL } else { &[] };
        let kinds: Vec<SurfaceKind> = (0..scene.objects.len())
            .map(SurfaceKind::Object)
            .chain(walls.iter().map(|&w| SurfaceKind::Room(w)))
            .collect();
        let room = Material::room();
        let parts: Vec<Tessellated> = kinds
            .par_iter()
            .map(|&kind| {
                let (mesh, rule, material) = match kind {
                    SurfaceKind::Object(i) => {
                        let o = &scene.objects[i];
                        (o.tessellate()?, o.normals, o.material)
                    }
                    SurfaceKind::Room(wall) => (
                        wall.mesh(scene.room_size(), ROOM_SUBDIVISIONS),
                        NormalRule::Welded,
                        room,
                    ),
                };
                Ok(Tessellated::of(kind, material, mesh, rule))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Geometry::flatten(parts))
    }

    /// The geometry of meshes given as they are (in world space), each
    /// with its material and normal rule, in place of a scene's objects and
    /// room: surface i is [`SurfaceKind::Object`]`(i)`.
    pub fn from_meshes(meshes: Vec<(Mesh, Material, NormalRule)>) -> Geometry {
        let parts = meshes
            .into_par_iter()
            .enumerate()
            .map(|(i, (mesh, material, rule))| {
                Tessellated::of(SurfaceKind::Object(i), material, mesh, rule)
            })
            .collect();
        Geometry::flatten(parts)
    }

    /// The flat arrays of `parts`, one surface each, in order: each
    /// surface's stretch of every array is filled in pieces of at most
    /// [`PIECE`] elements, all at once (so a large surface is copied by
    /// every core, and the fresh pages are touched on every core). Two
    /// passes over the pieces: every array but the triangles, with each
    /// polygon piece's triangles counted, then the triangles.
    fn flatten(parts: Vec<Tessellated>) -> Geometry {
        let vertices: Vec<usize> = parts.iter().map(|t| t.mesh.positions.len()).collect();
        let polygons: Vec<usize> = parts.iter().map(|t| t.surface_normals.len()).collect();
        // Each surface's first vertex and first polygon.
        let firsts: Vec<(u32, u32)> = vertices
            .iter()
            .zip(&polygons)
            .scan((0u32, 0u32), |(v, p), (&nv, &np)| {
                let first = (*v, *p);
                (*v, *p) = (*v + nv as u32, *p + np as u32);
                Some(first)
            })
            .collect();
        let vertex_pieces = Piece::all(&vertices);
        let polygon_pieces = Piece::all(&polygons);
        let vertex_lens = Piece::lens(&vertex_pieces);
        let polygon_lens = Piece::lens(&polygon_pieces);
        let vertex_count: usize = vertices.iter().sum();
        let mut positions = Filling::new(vertex_count);
        let mut normals = Filling::new(vertex_count);
        let polygon_count: usize = polygons.iter().sum();
        let mut polygon_normals = Filling::new(polygon_count);
        let mut centroids = Filling::new(polygon_count);
        let mut polygon_surface = Filling::new(polygon_count);
        // Polygon pieces first, so that their counts come out in order.
        let jobs: Vec<PieceJob> = polygon_pieces
            .iter()
            .zip(polygon_normals.stretches(&polygon_lens))
            .zip(centroids.stretches(&polygon_lens))
            .zip(polygon_surface.stretches(&polygon_lens))
            .map(
                |(((piece, normals), centroids), surfaces)| PieceJob::Polygons {
                    piece,
                    normals,
                    centroids,
                    surfaces,
                },
            )
            .chain(
                vertex_pieces
                    .iter()
                    .zip(positions.stretches(&vertex_lens))
                    .zip(normals.stretches(&vertex_lens))
                    .map(|((piece, positions), normals)| PieceJob::Vertices {
                        piece,
                        positions,
                        normals,
                    }),
            )
            .collect();
        let triangle_lens: Vec<usize> = jobs
            .into_par_iter()
            .filter_map(|job| job.fill(&parts))
            .collect();
        let mut triangles = Filling::new(triangle_lens.iter().sum());
        polygon_pieces
            .par_iter()
            .zip(triangles.stretches(&triangle_lens))
            .for_each(|(piece, mut out)| {
                let (first_vertex, first_polygon) = firsts[piece.part];
                parts[piece.part].for_each_triangle(piece.range(), |v, p| {
                    out.push(Triangle {
                        v: v.map(|k| first_vertex + k),
                        polygon: first_polygon + p as u32,
                        surface: piece.part as u32,
                    })
                });
                out.finish();
            });
        let (positions, normals) = (positions.into_vec(), normals.into_vec());
        let polygon_normals = polygon_normals.into_vec();
        let centroids = centroids.into_vec();
        let polygon_surface = polygon_surface.into_vec();
        let triangles = triangles.into_vec();
        let surfaces = parts
            .into_iter()
            .zip(firsts)
            .map(|(t, (first_vertex, first_polygon))| Surface {
                kind: t.kind,
                material: t.material,
                mesh: t.mesh,
                normals: t.rule,
                first_vertex,
                first_polygon,
            })
            .collect();
        Geometry {
            surfaces,
            positions,
            normals,
            polygon_normals,
            centroids,
            polygon_surface,
            triangles,
        }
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
}

/// A surface's mesh with what is computed from it alone: computed for every
/// surface at once before the flat arrays are filled.
struct Tessellated {
    kind: SurfaceKind,
    material: Material,
    mesh: Mesh,
    rule: NormalRule,
    surface_normals: Vec<Vec3>,
    vertex_normals: Vec<Vec3>,
}

impl Tessellated {
    fn of(kind: SurfaceKind, material: Material, mesh: Mesh, rule: NormalRule) -> Tessellated {
        let surface_normals = mesh.surface_normals();
        let (mesh, vertex_normals) = rule.apply(mesh, &surface_normals);
        Tessellated {
            kind,
            material,
            mesh,
            rule,
            surface_normals,
            vertex_normals,
        }
    }

    /// Calls `f` with each triangle of the surface's `polygons`, its
    /// corners' vertex indices and its polygon's index (both in the
    /// surface): each polygon's (0,1,2) and, for a quad, (0,2,3), leaving
    /// out degenerate polygons (no normal, docs/MODELS.md#normals-and-shading)
    /// and triangles with a repeated corner.
    fn for_each_triangle(&self, polygons: Range<usize>, mut f: impl FnMut([u32; 3], usize)) {
        for p in polygons {
            if self.surface_normals[p] == Vec3::ZERO {
                continue;
            }
            let idx = self.mesh.polygon_indices(p);
            let mut tri = |a: usize, b: usize, c: usize| {
                if idx[a] != idx[b] && idx[b] != idx[c] && idx[a] != idx[c] {
                    f([idx[a], idx[b], idx[c]], p);
                }
            };
            tri(0, 1, 2);
            if self.mesh.kind == PolygonKind::Quad {
                tri(0, 2, 3);
            }
        }
    }
}

/// Elements of a surface that one task copies into the flat arrays.
const PIECE: usize = 1 << 14;

/// Elements `start..end` of surface `part`.
struct Piece {
    part: usize,
    start: usize,
    end: usize,
}

impl Piece {
    /// Surface i's `lens[i]` elements cut into pieces of at most [`PIECE`],
    /// in order.
    fn all(lens: &[usize]) -> Vec<Piece> {
        lens.iter()
            .enumerate()
            .flat_map(|(part, &n)| {
                (0..n.div_ceil(PIECE)).map(move |k| Piece {
                    part,
                    start: k * PIECE,
                    end: ((k + 1) * PIECE).min(n),
                })
            })
            .collect()
    }

    /// The pieces' lengths.
    fn lens(pieces: &[Piece]) -> Vec<usize> {
        pieces.iter().map(|p| p.end - p.start).collect()
    }

    fn range(&self) -> Range<usize> {
        self.start..self.end
    }
}

/// One task of [`Geometry::flatten`]'s first pass: a piece of a surface's
/// vertices or of its polygons, and its stretches of the flat arrays.
enum PieceJob<'a> {
    Vertices {
        piece: &'a Piece,
        positions: Stretch<'a, Vec3>,
        normals: Stretch<'a, Vec3>,
    },
    Polygons {
        piece: &'a Piece,
        normals: Stretch<'a, Vec3>,
        centroids: Stretch<'a, Vec3>,
        surfaces: Stretch<'a, u32>,
    },
}

impl PieceJob<'_> {
    /// Copies the piece into its stretches; for polygons, also counts
    /// their triangles.
    fn fill(self, parts: &[Tessellated]) -> Option<usize> {
        match self {
            PieceJob::Vertices {
                piece,
                mut positions,
                mut normals,
            } => {
                let t = &parts[piece.part];
                for v in piece.range() {
                    positions.push(t.mesh.positions[v]);
                    normals.push(t.vertex_normals[v]);
                }
                positions.finish();
                normals.finish();
                None
            }
            PieceJob::Polygons {
                piece,
                mut normals,
                mut centroids,
                mut surfaces,
            } => {
                let t = &parts[piece.part];
                for p in piece.range() {
                    normals.push(t.surface_normals[p]);
                    centroids.push(t.mesh.centroid(p));
                    surfaces.push(piece.part as u32);
                }
                normals.finish();
                centroids.finish();
                surfaces.finish();
                let mut triangles = 0;
                t.for_each_triangle(piece.range(), |_, _| triangles += 1);
                Some(triangles)
            }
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
    /// shows (`docs/MODELS.md#channels`), on `cpu`'s lanes.
    pub fn compute(
        &mut self,
        geometry: &Geometry,
        scene: &Scene,
        model: LightingModel,
        shading: ShadingModel,
        view: View,
        cpu: Cpu,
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
            let mut frame = QuantityFrame {
                quantity: q,
                light: view.light,
                eye: camera.eye,
                forward: camera.forward,
                depth_scale: if far > 0.0 { 1.0 / far } else { 0.0 },
                scale: 1.0,
            };
            frame.scale = frame.scale_for(&self.lights, &geometry.positions, &geometry.normals);
            frame
        });
        let (lights, eye, materials) = (&self.lights[..], self.eye, &self.materials[..]);
        let all = &self.constants[..];
        let frame = self.quantity;
        // The colours of surface s's points `p` with normals `n`: the model
        // (on the lanes, as `explain` evaluates it), with the surface's
        // constants (masked for a channel), or the quantity.
        let lit = |s: usize, p: &[Vec3], n: &[Vec3], out: &mut [Vec3]| {
            if let Some(frame) = &frame {
                for ((o, &p), &n) in out.iter_mut().zip(p).zip(n) {
                    *o = quantity(frame, lights, p, n);
                }
            } else {
                let k = &all[s * lights.len()..(s + 1) * lights.len()];
                light_points(cpu, model, &materials[s], lights, k, eye, p, n, out);
            }
        };
        let surfaces = &geometry.surfaces[..];
        match shading {
            ShadingModel::Flat => light_points_by_surface(
                &mut self.polygon_colours,
                surfaces,
                |s| s.first_polygon as usize,
                (&geometry.centroids, &geometry.polygon_normals),
                &lit,
            ),
            ShadingModel::Gouraud => light_points_by_surface(
                &mut self.vertex_colours,
                surfaces,
                |s| s.first_vertex as usize,
                (&geometry.positions, &geometry.normals),
                &lit,
            ),
            ShadingModel::Phong => {}
        }
    }
}

/// Fills `out` with the colours of the frame's points (polygons under
/// Flat shading, vertices under Gouraud) at positions `p` with normals `n`:
/// `lit(s, p, n, out)` for each run of points of one surface s, where
/// `first(surface)` is a surface's first point. One parallel pass over
/// every surface's points in [`POINT_CHUNK`] chunks, not one per surface.
fn light_points_by_surface<L>(
    out: &mut Vec<Vec3>,
    surfaces: &[Surface],
    first: impl Fn(&Surface) -> usize + Sync,
    (p, n): (&[Vec3], &[Vec3]),
    lit: &L,
) where
    L: Fn(usize, &[Vec3], &[Vec3], &mut [Vec3]) + Sync,
{
    debug_assert_eq!(p.len(), n.len());
    out.resize(p.len(), Vec3::ZERO);
    out.par_chunks_mut(POINT_CHUNK)
        .enumerate()
        .for_each(|(c, out)| {
            for_each_run(surfaces, &first, c * POINT_CHUNK, out, |s, range, out| {
                lit(s, &p[range.clone()], &n[range], out)
            });
        });
}

/// Calls `f(s, range, out)` for each run of `out` that belongs to one
/// surface s, in order: `out` holds the frame's points (vertices or
/// polygons) from `start` on, and `first(surface)` is a surface's first
/// point (the surfaces' points follow one another in order).
fn for_each_run(
    surfaces: &[Surface],
    first: impl Fn(&Surface) -> usize,
    start: usize,
    out: &mut [Vec3],
    mut f: impl FnMut(usize, std::ops::Range<usize>, &mut [Vec3]),
) {
    let end = start + out.len();
    // The surface of the first point: the last one starting at or before it.
    let mut s = surfaces
        .partition_point(|x| first(x) <= start)
        .saturating_sub(1);
    let mut at = start;
    while at < end {
        while surfaces.get(s + 1).is_some_and(|next| first(next) <= at) {
            s += 1;
        }
        let stop = surfaces.get(s + 1).map_or(end, |next| first(next).min(end));
        f(s, at..stop, &mut out[at - start..stop - start]);
        at = stop;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::{shade, shade_with};
    use crate::render::Channel;

    /// Flat and Gouraud shading's colours, lit on the lanes of every
    /// instruction set this CPU has, are bit for bit the scalar colours
    /// `explain` shows: [`shade`] for the picture, [`shade_with`] with the
    /// masked constants for a channel, point by point (surface runs that
    /// begin and end inside the lanes' registers and the tasks' chunks).
    #[test]
    fn lighting_ahead_on_the_lanes_is_the_scalar_lighting() {
        let text = include_str!("../../tests/data/full-example.json");
        let full = crate::io::parse_scene(text, None, crate::io::Missing::Refuse).unwrap();
        let views = [
            View::PICTURE,
            View {
                channel: Channel::Diffuse,
                light: Some(0),
            },
            View {
                channel: Channel::Specular,
                light: None,
            },
        ];
        let mut checked = 0;
        for scene in [Scene::default(), full] {
            let geometry = Geometry::build(&scene).unwrap();
            for cpu in Cpu::available() {
                for model in LightingModel::ALL {
                    for shading in [ShadingModel::Flat, ShadingModel::Gouraud] {
                        for view in views {
                            let mut l = Lighting::default();
                            l.compute(&geometry, &scene, model, shading, view, cpu);
                            let (colours, points): (&[Vec3], Vec<(u32, Vec3, Vec3)>) = match shading
                            {
                                ShadingModel::Flat => (
                                    &l.polygon_colours,
                                    (0..geometry.centroids.len())
                                        .map(|i| {
                                            (
                                                geometry.polygon_surface[i],
                                                geometry.centroids[i],
                                                geometry.polygon_normals[i],
                                            )
                                        })
                                        .collect(),
                                ),
                                ShadingModel::Gouraud => (
                                    &l.vertex_colours,
                                    geometry
                                        .surfaces
                                        .iter()
                                        .enumerate()
                                        .flat_map(|(s, surface)| {
                                            let n = surface.mesh.positions.len();
                                            let first = surface.first_vertex as usize;
                                            (first..first + n).map(move |v| (s as u32, v))
                                        })
                                        .map(|(s, v)| {
                                            (s, geometry.positions[v], geometry.normals[v])
                                        })
                                        .collect(),
                                ),
                                ShadingModel::Phong => {
                                    unreachable!("Phong shading lights no points ahead")
                                }
                            };
                            assert_eq!(colours.len(), points.len());
                            for (i, (&got, &(s, p, n))) in colours.iter().zip(&points).enumerate() {
                                let m = &l.materials[s as usize];
                                let want = if view.is_picture() {
                                    shade(model, m, &l.lights, l.eye, p, n)
                                } else {
                                    let k = l.constants_of(s);
                                    shade_with(model, m, &l.lights, k, l.eye, p, n)
                                };
                                assert_eq!(
                                    got.to_array().map(f32::to_bits),
                                    want.to_array().map(f32::to_bits),
                                    "{cpu:?} {model:?} {shading:?} {view:?}: point {i} \
                                     of surface {s}, {got} against {want}"
                                );
                                checked += 1;
                            }
                        }
                    }
                }
            }
        }
        assert!(checked > 100_000, "{checked}");
    }

    /// The flat arrays hold each surface's mesh, in surface order, under
    /// every normal rule: positions, surface normals, centroids and
    /// surfaces polygon by polygon, and the triangles each polygon splits
    /// into, enumerated here afresh.
    #[test]
    fn the_flat_arrays_are_the_surfaces_one_after_another() {
        let text = include_str!("../../tests/data/full-example.json");
        let mut scene = crate::io::parse_scene(text, None, crate::io::Missing::Refuse).unwrap();
        for rule in NormalRule::ALL {
            for o in &mut scene.objects {
                o.normals = rule;
            }
            let g = Geometry::build(&scene).unwrap();
            assert_eq!(g.surfaces.len(), scene.objects.len() + 6);
            let (mut vertex, mut polygon) = (0usize, 0usize);
            let mut triangles = g.triangles.iter();
            for (s, surface) in g.surfaces.iter().enumerate() {
                let mesh = &surface.mesh;
                assert_eq!(surface.first_vertex as usize, vertex);
                assert_eq!(surface.first_polygon as usize, polygon);
                let n = mesh.positions.len();
                assert_eq!(g.positions[vertex..vertex + n], mesh.positions[..]);
                let normals = mesh.surface_normals();
                let polygons = normals.len();
                assert_eq!(g.polygon_normals[polygon..polygon + polygons], normals[..]);
                for (p, normal) in normals.iter().enumerate() {
                    let global = polygon + p;
                    assert_eq!(g.centroids[global], mesh.centroid(p));
                    assert_eq!(g.polygon_surface[global], s as u32);
                    if *normal == Vec3::ZERO {
                        continue;
                    }
                    let idx = mesh.polygon_indices(p);
                    let splits: &[[usize; 3]] = if idx.len() == 4 {
                        &[[0, 1, 2], [0, 2, 3]]
                    } else {
                        &[[0, 1, 2]]
                    };
                    for &[a, b, c] in splits {
                        let v = [idx[a], idx[b], idx[c]];
                        if v[0] == v[1] || v[1] == v[2] || v[0] == v[2] {
                            continue;
                        }
                        let t = triangles.next().expect("a triangle for every split");
                        assert_eq!(t.v, v.map(|i| vertex as u32 + i));
                        assert_eq!((t.polygon, t.surface), (global as u32, s as u32));
                    }
                }
                vertex += n;
                polygon += polygons;
            }
            assert!(
                triangles.next().is_none(),
                "no triangles beyond the surfaces'"
            );
            assert_eq!(
                (g.positions.len(), g.normals.len(), g.polygon_normals.len()),
                (vertex, vertex, polygon)
            );
            assert_eq!(
                (g.centroids.len(), g.polygon_surface.len()),
                (polygon, polygon)
            );
        }
    }
}
