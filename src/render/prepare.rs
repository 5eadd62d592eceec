//! Scene preparation: every surface's mesh in world space, flattened into
//! one vertex and triangle list, with normals (docs/MODELS.md#normals-and-shading) and, for Flat and
//! Gouraud shading, the colours lit per polygon or per vertex.

use std::mem::MaybeUninit;
use std::ops::Range;

use glam::Vec3;
use rayon::prelude::*;

use super::camera::Camera;
use super::channel::{quantity, QuantityFrame, View};
use super::light_ahead::light_points;
use crate::error::Result;
use crate::geometry::room::{Wall, ROOM_SUBDIVISIONS};
use crate::geometry::{shapes, Mesh, NormalRule, PolygonKind};
use crate::lanes::InstructionSet;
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
        let room = Material::room();
        let parts: Vec<Tessellated> = kinds
            .par_iter()
            .map(|&kind| {
                let (mesh, rule, material) = match kind {
                    SurfaceKind::Object(i) => {
                        let o = &scene.objects[i];
                        (shapes::tessellate(o)?, o.normals, o.material)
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
    /// every core, and the fresh pages are touched on every core).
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
        let each_vertex = |v: fn(&Tessellated) -> &[Vec3]| {
            concat_parts(&Piece::lens(&vertex_pieces), |k, out| {
                let piece = &vertex_pieces[k];
                v(&parts[piece.part])[piece.range()]
                    .iter()
                    .for_each(|&x| out.push(x))
            })
        };
        let positions = each_vertex(|t| &t.mesh.positions);
        let normals = each_vertex(|t| &t.vertex_normals);
        let polygon_lens = Piece::lens(&polygon_pieces);
        let polygon_normals = concat_parts(&polygon_lens, |k, out| {
            let piece = &polygon_pieces[k];
            parts[piece.part].surface_normals[piece.range()]
                .iter()
                .for_each(|&n| out.push(n))
        });
        let centroids = concat_parts(&polygon_lens, |k, out| {
            let piece = &polygon_pieces[k];
            piece
                .range()
                .for_each(|p| out.push(parts[piece.part].mesh.centroid(p)))
        });
        let polygon_surface = concat_parts(&polygon_lens, |k, out| {
            let piece = &polygon_pieces[k];
            piece.range().for_each(|_| out.push(piece.part as u32))
        });
        // Each polygon piece's triangles, counted first: how many there are
        // decides where the piece's stretch begins.
        let triangle_lens: Vec<usize> = polygon_pieces
            .par_iter()
            .map(|piece| {
                let mut n = 0;
                parts[piece.part].for_each_triangle(piece.range(), |_, _| n += 1);
                n
            })
            .collect();
        let triangles = concat_parts(&triangle_lens, |k, out| {
            let piece = &polygon_pieces[k];
            let (first_vertex, first_polygon) = firsts[piece.part];
            parts[piece.part].for_each_triangle(piece.range(), |v, p| {
                out.push(Triangle {
                    v: v.map(|k| first_vertex + k),
                    polygon: first_polygon + p as u32,
                    surface: piece.part as u32,
                })
            })
        });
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

/// A part's stretch of a vector [`concat_parts`] is filling.
struct Stretch<'a, T> {
    slots: &'a mut [MaybeUninit<T>],
    written: usize,
}

impl<T> Stretch<'_, T> {
    /// Writes the stretch's next element (panics past its end).
    fn push(&mut self, value: T) {
        self.slots[self.written].write(value);
        self.written += 1;
    }
}

/// One vector of `lens.iter().sum()` elements: part i's `lens[i]`, pushed
/// in order by `fill(i, stretch)`, each part's stretch filled on its own,
/// all parts at once. Panics if a part pushes more or fewer than `lens[i]`.
fn concat_parts<T: Send>(lens: &[usize], fill: impl Fn(usize, &mut Stretch<T>) + Sync) -> Vec<T> {
    let total = lens.iter().sum();
    let mut out = Vec::with_capacity(total);
    let mut rest = &mut out.spare_capacity_mut()[..total];
    let mut stretches = Vec::with_capacity(lens.len());
    for &n in lens {
        let (slots, after) = rest.split_at_mut(n);
        stretches.push(Stretch { slots, written: 0 });
        rest = after;
    }
    stretches
        .into_par_iter()
        .enumerate()
        .for_each(|(i, mut stretch)| {
            fill(i, &mut stretch);
            assert_eq!(
                stretch.written,
                stretch.slots.len(),
                "a part pushes as many elements as counted"
            );
        });
    // SAFETY: the stretches cover the first `total` elements, and each
    // was written in full above (pushes are in order from its start, and
    // a part that pushes fewer than its length panics before this line).
    unsafe { out.set_len(total) };
    out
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
    /// shows (`docs/MODELS.md#channels`), on the lanes of `isa` (which the
    /// CPU must have: [`InstructionSet::detect`] or narrower).
    pub fn compute(
        &mut self,
        geometry: &Geometry,
        scene: &Scene,
        model: LightingModel,
        shading: ShadingModel,
        view: View,
        isa: InstructionSet,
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
                light_points(isa, model, &materials[s], lights, k, eye, p, n, out);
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
            for isa in InstructionSet::ALL {
                if isa > InstructionSet::detect() {
                    continue;
                }
                for model in LightingModel::ALL {
                    for shading in [ShadingModel::Flat, ShadingModel::Gouraud] {
                        for view in views {
                            let mut l = Lighting::default();
                            l.compute(&geometry, &scene, model, shading, view, isa);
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
                                    "{isa:?} {model:?} {shading:?} {view:?}: point {i} \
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

    #[test]
    #[should_panic(expected = "as many elements as counted")]
    fn a_part_with_fewer_elements_than_counted_is_refused() {
        let _: Vec<u32> = concat_parts(&[2, 3], |i, out| {
            for k in 0..2 {
                out.push((i * 10 + k) as u32);
            }
        });
    }

    #[test]
    fn parts_are_concatenated_in_order() {
        let v: Vec<u32> = concat_parts(&[2, 0, 3], |i, out| {
            for k in 0..[2, 0, 3][i] {
                out.push((i * 10 + k) as u32);
            }
        });
        assert_eq!(v, [0, 1, 20, 21, 22]);
    }
}
