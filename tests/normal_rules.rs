//! The `normals` rules of an object (docs/MODELS.md#normal-rules): where
//! they must agree they do, where they must differ they do, and each
//! weighted rule gives the sum the test computes itself from the polygons.

use glam::Vec3;
use lightlab::explain::explain;
use lightlab::geometry::{Mesh, NormalRule};
use lightlab::render::Renderer;
use lightlab::scene::ShadingModel;
use lightlab::{ErrorCode, RenderOptions, Scene};

/// A unit cube whose faces are cut into triangles unevenly: the top face
/// (y = 1) into three triangles fanning from the corner (1, 1, 1), the
/// others into two. At (1, 1, 1) the top face has three polygons, the +x
/// and +z faces two each, so a plain sum of the polygons' normals leans
/// towards +y; weighted by the corner angles the three faces count alike.
fn uneven_cube() -> Mesh {
    let v = |x: f32, y: f32, z: f32| Vec3::new(x, y, z);
    let quad = |a: Vec3, b: Vec3, c: Vec3, d: Vec3| vec![vec![a, b, c], vec![a, c, d]];
    let mut polys = Vec::new();
    // Faces counter-clockwise seen from outside.
    polys.extend(quad(
        v(1., 0., 0.),
        v(1., 1., 0.),
        v(1., 1., 1.),
        v(1., 0., 1.),
    )); // +x
    polys.extend(quad(
        v(0., 0., 0.),
        v(0., 0., 1.),
        v(0., 1., 1.),
        v(0., 1., 0.),
    )); // −x
    polys.extend(quad(
        v(0., 0., 0.),
        v(1., 0., 0.),
        v(1., 0., 1.),
        v(0., 0., 1.),
    )); // −y
    polys.extend(quad(
        v(0., 0., 1.),
        v(1., 0., 1.),
        v(1., 1., 1.),
        v(0., 1., 1.),
    )); // +z
    polys.extend(quad(
        v(0., 0., 0.),
        v(0., 1., 0.),
        v(1., 1., 0.),
        v(1., 0., 0.),
    )); // −z
        // +y: a fan from (1, 1, 1) over (0, 1, 1), (0, 1, 0.5), (0, 1, 0), (1, 1, 0) — three triangles.
    let top = v(1., 1., 1.);
    let rim = [v(1., 1., 0.), v(0., 1., 0.), v(0., 1., 0.5), v(0., 1., 1.)];
    for w in rim.windows(2) {
        polys.push(vec![top, w[0], w[1]]);
    }
    Mesh::from_polygons(&polys).unwrap()
}

fn normal_at(mesh: &Mesh, normals: &[Vec3], p: Vec3) -> Vec3 {
    let i = mesh.positions.iter().position(|&q| q == p).unwrap();
    normals[i]
}

#[test]
fn a_cube_corner_under_angle_weighting_is_the_diagonal_however_its_faces_are_cut() {
    let mesh = uneven_cube();
    let surface = mesh.surface_normals();
    let corner = Vec3::ONE;
    let diagonal = Vec3::ONE.normalize();
    let (m, n) = NormalRule::AngleWeighted.apply(mesh.clone(), &surface);
    let angle = normal_at(&m, &n, corner);
    assert!(
        (angle - diagonal).length() < 1e-5,
        "angle-weighted corner normal {angle}, not the diagonal"
    );
    // The plain sum counts each polygon touching the corner: the top
    // face's three triangles, and both triangles of the +x and +z faces
    // (each split along its diagonal through the corner).
    let (m, n) = NormalRule::Welded.apply(mesh, &surface);
    let welded = normal_at(&m, &n, corner);
    let expected = Vec3::new(2.0, 3.0, 2.0).normalize();
    assert!(
        (welded - expected).length() < 1e-5,
        "welded corner normal {welded}, expected {expected}"
    );
}

#[test]
fn a_real_cube_corner_is_the_diagonal_under_every_sharing_rule() {
    for rule in [
        NormalRule::Welded,
        NormalRule::AngleWeighted,
        NormalRule::AreaWeighted,
    ] {
        let mut scene = Scene::default();
        scene.objects[0].shape = lightlab::scene::Shape::Cube;
        scene.objects[0].normals = rule;
        let mut r = Renderer::new();
        r.render(&scene, &RenderOptions::sized(8, 6)).unwrap();
        let g = r.geometry();
        let s = &g.surfaces[0];
        let (c, size) = (scene.objects[0].position, scene.objects[0].size);
        let corner = c + Vec3::ONE * size;
        let i = (s.first_vertex as usize..s.first_vertex as usize + s.mesh.positions.len())
            .find(|&i| (g.positions[i] - corner).length() < 1e-5)
            .expect("a vertex at the corner");
        assert!(
            (g.normals[i] - Vec3::ONE.normalize()).length() < 1e-5,
            "{rule:?}: corner normal {}",
            g.normals[i]
        );
    }
}

/// A coarse teapot (its patches cut into 2×2 quads of very different
/// sizes) under Gouraud shading.
fn teapot(rule: NormalRule) -> Scene {
    let mut s = Scene::from_json_str(
        r#"{ "Height": 10, "Width": 10, "Depth": 10, "LightingModel": "Blinn-Phong", "ShadingModel": "Gouraud",
             "Object": [ { "type": "teapot", "position": [5, 3, 5], "size": 2.5, "detail": 2 } ],
             "LightSource": [ { "type": "point", "position": [8, 8, 8] } ],
             "Observer": { "position": [5, 5, 9.5], "direction": [0, -0.3, -1] } }"#,
    )
    .unwrap();
    s.objects[0].normals = rule;
    s
}

#[test]
fn the_weighted_rules_give_the_sums_computed_from_the_polygons() {
    for rule in [NormalRule::AngleWeighted, NormalRule::AreaWeighted] {
        let scene = teapot(rule);
        let mut r = Renderer::new();
        r.render(&scene, &RenderOptions::sized(8, 6)).unwrap();
        let g = r.geometry();
        let s = &g.surfaces[0];
        let mesh = &s.mesh;
        // The test's own sum at every vertex: polygon corners with their
        // angle (from the neighbouring distinct corners) or area.
        let mut sum = vec![Vec3::ZERO; mesh.positions.len()];
        for p in 0..mesh.polygon_count() {
            let idx = mesh.polygon_indices(p);
            let pts: Vec<Vec3> = idx.iter().map(|&j| mesh.positions[j as usize]).collect();
            let normal = g.polygon_normals[s.first_polygon as usize + p];
            if normal == Vec3::ZERO {
                continue;
            }
            let area = 0.5 * (pts[2] - pts[0]).cross(pts[3] - pts[1]).length();
            let mut seen = Vec::new();
            for k in 0..4 {
                if seen.contains(&idx[k]) {
                    continue;
                }
                seen.push(idx[k]);
                let distinct = |step: usize| {
                    (1..4)
                        .map(|d| idx[(k + d * step) % 4])
                        .find(|&j| j != idx[k])
                        .map(|j| mesh.positions[j as usize])
                };
                let w = match rule {
                    NormalRule::AngleWeighted => {
                        let (a, b) = (distinct(3).unwrap(), distinct(1).unwrap());
                        let (a, b) = ((a - pts[k]).normalize(), (b - pts[k]).normalize());
                        (a.dot(b) as f64).clamp(-1.0, 1.0).acos() as f32
                    }
                    _ => area,
                };
                sum[idx[k] as usize] += normal * w;
            }
        }
        let mut worst = 0f32;
        for (v, want) in sum.iter().enumerate() {
            let want = want.normalize_or_zero();
            let got = g.normals[s.first_vertex as usize + v];
            worst = worst.max((got - want).length());
        }
        assert!(
            worst < 1e-4,
            "{rule:?}: a vertex normal {worst} from the test's sum"
        );
    }
}

#[test]
fn the_rules_differ_on_a_coarse_teapot_under_gouraud_shading() {
    let pictures: Vec<(NormalRule, Vec<u8>)> = NormalRule::ALL
        .iter()
        .map(|&rule| {
            let mut r = Renderer::new();
            let img = r
                .render(&teapot(rule), &RenderOptions::sized(240, 180))
                .unwrap();
            (rule, img.data.clone())
        })
        .collect();
    for (i, (a, pa)) in pictures.iter().enumerate() {
        for (b, pb) in &pictures[i + 1..] {
            let differ = pa
                .chunks(3)
                .zip(pb.chunks(3))
                .filter(|(x, y)| x.iter().zip(y.iter()).any(|(p, q)| p.abs_diff(*q) > 3))
                .count();
            assert!(
                differ > 200,
                "{a:?} and {b:?} differ in only {differ} pixels"
            );
        }
    }
}

#[test]
fn face_normals_are_the_polygons_own_under_every_shading_model() {
    let scene = teapot(NormalRule::Face);
    for shading in ShadingModel::ALL {
        let opts = RenderOptions {
            shading: Some(shading),
            ..RenderOptions::sized(240, 180)
        };
        let e = explain(&scene, &opts, 120, 100).unwrap();
        let normal = e.normal.as_ref().unwrap();
        assert!(normal.rule.starts_with("face"), "{}", normal.rule);
        let face = Vec3::from(e.polygon.as_ref().unwrap().face_normal);
        for v in &e.vertices {
            assert!(
                (Vec3::from(v.normal) - face).length() < 1e-6,
                "{shading:?}: a vertex normal {:?} is not the face's {face}",
                v.normal
            );
        }
        if let Some(n) = normal.n {
            assert!(
                (Vec3::from(n) - face).length() < 1e-5,
                "{shading:?}: N = {n:?}"
            );
        }
    }
}

#[test]
fn explain_names_the_rule_and_files_take_and_refuse_names() {
    let scene = Scene::from_json_str(
        r#"{ "Height": 10, "Width": 10, "Depth": 10, "LightingModel": "Phong", "ShadingModel": "Phong",
             "Object": [ { "type": "sphere", "position": [5, 3, 5], "size": 2, "normals": "Area_Weighted" } ],
             "LightSource": [ { "type": "point", "position": [8, 8, 8] } ],
             "Observer": { "position": [5, 5, 9.5], "direction": [0, -0.3, -1] } }"#,
    )
    .unwrap();
    assert_eq!(scene.objects[0].normals, NormalRule::AreaWeighted);
    let e = explain(&scene, &RenderOptions::sized(80, 60), 40, 30).unwrap();
    assert!(e.normal.unwrap().rule.starts_with("area-weighted"));
    // A saved scene keeps the rule.
    let text = lightlab::io::scene_to_json(&scene);
    assert!(text.contains(r#""normals": "area-weighted""#), "{text}");
    assert_eq!(
        Scene::from_json_str(&text).unwrap().objects[0].normals,
        NormalRule::AreaWeighted
    );

    let err = Scene::from_json_str(
        r#"{ "Height": 10, "Width": 10, "Depth": 10, "LightingModel": "Phong", "ShadingModel": "Phong",
             "Object": [ { "type": "sphere", "normals": "smooth" } ] }"#,
    )
    .unwrap_err();
    let p = &err.problems[0];
    assert_eq!(p.code, ErrorCode::InvalidNormals);
    assert_eq!(p.field.as_deref(), Some("Object[0].normals"));
    assert!(
        p.rule
            .contains("welded, angle-weighted, area-weighted, face"),
        "{}",
        p.rule
    );
}
