//! The scene's triangle limit is a rule of the scene: `check` refuses what
//! `render` would refuse, with the same code and message, and a scene just
//! under the limit passes both. The counts come from the tessellation
//! itself (the meshes built), not from a number written down here.

mod common;

use std::fs;

use common::cli::{run, stderr, Dir};
use lightlab::geometry::shapes::{unit_shape, MAX_SCENE_TRIANGLES};
use lightlab::scene::Shape;

/// Triangles in the mesh of `shape` at `detail`, as tessellated.
fn built(shape: Shape, detail: u32) -> u64 {
    unit_shape(shape, detail).unwrap().triangle_count() as u64
}

/// Two spheres at their finest detail and a cube at `cube`.
fn scene(cube: u32) -> String {
    let sphere = Shape::Sphere.max_detail();
    format!(
        r#"{{
  "Height": 10, "Width": 10, "Depth": 10,
  "LightingModel": "Lambert", "ShadingModel": "Flat", "Room": false,
  "Object": [
    {{"type": "sphere", "position": [2, 2, 2], "size": 0.5, "detail": {sphere}}},
    {{"type": "sphere", "position": [5, 2, 2], "size": 0.5, "detail": {sphere}}},
    {{"type": "cube", "position": [8, 2, 2], "size": 0.5, "detail": {cube}}}
  ],
  "LightSource": {{"type": "point", "position": [5, 8, 8]}}
}}"#
    )
}

#[test]
fn check_refuses_what_render_refuses_and_passes_what_it_draws() {
    let spheres = 2 * built(Shape::Sphere, Shape::Sphere.max_detail());
    assert!(spheres < MAX_SCENE_TRIANGLES);
    // The finest cube that still fits beside the spheres, and one finer.
    let under = (1..=Shape::Cube.max_detail())
        .take_while(|&d| spheres + built(Shape::Cube, d) <= MAX_SCENE_TRIANGLES)
        .last()
        .expect("some cube fits");
    let over = under + 1;
    let over_total = spheres + built(Shape::Cube, over);
    assert!(over_total > MAX_SCENE_TRIANGLES);

    let dir = Dir::new("triangles");
    fs::write(dir.0.join("under.json"), scene(under)).unwrap();
    fs::write(dir.0.join("over.json"), scene(over)).unwrap();

    let check = run(&dir.0, &["check", "over.json"]);
    let render = run(
        &dir.0,
        &["render", "over.json", "--size", "16x12", "-o", "over.png"],
    );
    let (check_err, render_err) = (stderr(&check), stderr(&render));
    assert_eq!(check.status.code(), Some(2), "{check_err}");
    assert_eq!(render.status.code(), Some(2), "{render_err}");
    assert_eq!(check_err, render_err);
    assert!(check_err.contains("INVALID_MESH"), "{check_err}");
    for words in [
        format!("would have {over_total} triangles"),
        format!("at most {MAX_SCENE_TRIANGLES}"),
        format!(
            "Object[0], a sphere at detail {}",
            Shape::Sphere.max_detail()
        ),
        "Object[1], a sphere".to_string(),
        format!(
            "Object[2], a cube at detail {over}: {}",
            built(Shape::Cube, over)
        ),
    ] {
        assert!(check_err.contains(&words), "{words:?} in {check_err}");
    }
    assert!(!dir.0.join("over.png").exists());

    let check = run(&dir.0, &["check", "under.json"]);
    assert_eq!(check.status.code(), Some(0), "{}", stderr(&check));
    let render = run(
        &dir.0,
        &["render", "under.json", "--size", "16x12", "-o", "under.png"],
    );
    assert_eq!(render.status.code(), Some(0), "{}", stderr(&render));
    assert!(dir.0.join("under.png").is_file());
}
