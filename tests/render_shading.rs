#![allow(clippy::field_reassign_with_default)]
//! Flat and Gouraud shading against values derived from docs/MODELS.md#normals-and-shading and docs/MODELS.md#lighting-models.

mod common;

use common::*;
use glam::Vec3;
use lightlab::geometry::Shape;
use lightlab::scene::*;
use lightlab::{render, RenderOptions};

fn base_scene(shape: Shape, shading: ShadingModel) -> Scene {
    let mut s = Scene::default();
    s.room = false;
    s.shading = shading;
    s.lighting = LightingModel::Phong;
    s.objects[0] = Object {
        shape,
        position: Vec3::new(5.0, 5.0, 5.0),
        size: 1.5,
        material: Material {
            base_colour: Colour::new(90, 160, 220),
            ..Material::default()
        },
        detail: None,
        normals: Default::default(),
    };
    s.lights[0].position = Vec3::new(8.0, 9.0, 9.5);
    s.lights[0].intensity = Vec3::splat(30.0);
    s.observer = Observer {
        position: Vec3::new(8.5, 8.0, 9.0),
        direction: Vec3::new(-3.5, -3.0, -4.0),
        fov: 40.0,
    };
    s
}

/// Which face of the axis-aligned cube [c − s, c + s]³ a ray hits first:
/// (axis, positive side).
fn cube_face(o: V, d: V, c: V, s: f64) -> Option<(usize, bool)> {
    let (mut t0, mut t1, mut face) = (f64::NEG_INFINITY, f64::INFINITY, None);
    for a in 0..3 {
        let (lo, hi) = (c[a] - s, c[a] + s);
        if d[a].abs() < 1e-15 {
            if o[a] < lo || o[a] > hi {
                return None;
            }
            continue;
        }
        let (mut ta, mut tb) = ((lo - o[a]) / d[a], (hi - o[a]) / d[a]);
        let mut positive = false;
        if ta > tb {
            std::mem::swap(&mut ta, &mut tb);
            positive = true;
        }
        if ta > t0 {
            t0 = ta;
            face = Some((a, positive));
        }
        t1 = t1.min(tb);
    }
    (t0 <= t1 && t0 > 0.0).then_some(face).flatten()
}

#[test]
fn flat_cube_faces_are_one_colour_each_with_the_analytic_pixel_counts() {
    let (w, h) = (320u32, 240u32);
    let s = base_scene(Shape::Cube, ShadingModel::Flat);
    let im = render(&s, &RenderOptions::sized(w, h)).unwrap();
    let cam = Cam::new(&s.observer, w, h);
    let o = &s.objects[0];
    let (c, size) = (v(o.position), o.size as f64);
    let lights: Vec<L> = s.lights.iter().map(L::of).collect();
    // The formula at each face's centroid with its outward normal.
    let face_colour = |axis: usize, positive: bool| {
        let mut n = [0.0; 3];
        n[axis] = if positive { 1.0 } else { -1.0 };
        let p = add(c, mul(n, size));
        to8(spec_colour(s.lighting, &o.material, &lights, cam.eye, p, n))
    };
    let mut analytic = std::collections::HashMap::new();
    for j in 0..h {
        for i in 0..w {
            if let Some(f) = cube_face(cam.eye, cam.ray(i as f64 + 0.5, j as f64 + 0.5), c, size) {
                *analytic.entry(f).or_insert(0usize) += 1;
            }
        }
    }
    assert_eq!(analytic.len(), 3, "three faces visible: {analytic:?}");
    let colours: Vec<_> = analytic.keys().map(|&(a, p)| face_colour(a, p)).collect();
    assert!(
        colours[0] != colours[1] && colours[1] != colours[2] && colours[0] != colours[2],
        "{colours:?}"
    );
    let mut rendered_pixels = 0;
    for (&(axis, positive), &count) in &analytic {
        let want = face_colour(axis, positive);
        let got = (0..h)
            .flat_map(|j| (0..w).map(move |i| (i, j)))
            .filter(|&(i, j)| im.pixel(i, j) == want)
            .count();
        rendered_pixels += got;
        let err = (got as f64 - count as f64).abs() / count as f64;
        assert!(
            err < 0.01,
            "face {axis}{}: {got} px of {want:?}, analytic {count}",
            if positive { '+' } else { '-' }
        );
    }
    // Every covered pixel has one of the three face colours.
    let covered = im.data.chunks(3).filter(|p| p != &[0, 0, 0]).count();
    assert_eq!(covered, rendered_pixels);
}

#[test]
fn gouraud_pixels_at_projected_vertices_equal_the_formula_at_the_vertex() {
    let (w, h) = (800u32, 600u32);
    let mut s = base_scene(Shape::Sphere, ShadingModel::Gouraud);
    s.objects[0].detail = Some(16);
    s.objects[0].size = 2.5;
    let im = render(&s, &RenderOptions::sized(w, h)).unwrap();
    let cam = Cam::new(&s.observer, w, h);
    let o = &s.objects[0];
    let lights: Vec<L> = s.lights.iter().map(L::of).collect();
    // docs/MODELS.md#normals-and-shading vertex normals, recomputed in f64 from the mesh's polygons.
    let mesh = o.tessellate().unwrap();
    let n_poly = mesh.indices.len() / 3;
    let mut sums = vec![[0.0f64; 3]; mesh.positions.len()];
    for k in 0..n_poly {
        let idx = &mesh.indices[k * 3..k * 3 + 3];
        let p: Vec<V> = idx.iter().map(|&i| v(mesh.positions[i as usize])).collect();
        let n = norm(cross(sub(p[1], p[0]), sub(p[2], p[0])));
        for &i in idx {
            sums[i as usize] = add(sums[i as usize], n);
        }
    }
    let mut checked = 0;
    for (i, &p) in mesh.positions.iter().enumerate() {
        let (p, n) = (v(p), norm(sums[i]));
        // Only vertices facing the camera squarely (far from the silhouette).
        if dot(n, norm(sub(cam.eye, p))) < 0.35 {
            continue;
        }
        let (x, y) = cam.project(p).unwrap();
        if x < 1.0 || y < 1.0 || x > w as f64 - 1.0 || y > h as f64 - 1.0 {
            continue;
        }
        let want = to8(spec_colour(s.lighting, &o.material, &lights, cam.eye, p, n));
        // The nearest pixel centre is within half a pixel of the vertex; the
        // colour gradient there is small at this size, so allow 2/255.
        let got = im.pixel(x.floor() as u32, y.floor() as u32);
        for k in 0..3 {
            assert!(
                (want[k] as i32 - got[k] as i32).abs() <= 2,
                "vertex {i}: {got:?} vs formula {want:?}"
            );
        }
        checked += 1;
    }
    assert!(checked >= 10, "checked {checked} vertices");
}
