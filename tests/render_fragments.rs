//! `Renderer::fragment_at` names, for every pixel, the triangle whose colour
//! the pixel got: the frame keeps no triangle id per pixel, so the lookup
//! replays the depth test at that pixel, and this checks the replay against
//! the picture itself (Flat and Gouraud colours recomputed from the
//! fragment must be the pixel's bytes), with overlapping objects, the room
//! off (uncovered pixels must have no fragment) and every instruction set.

use lightlab::render::shade::{flat_fragment, gouraud_fragment, to_rgb8};
use lightlab::render::{Cpu, Renderer};
use lightlab::scene::{LightingModel, ShadingModel};
use lightlab::{RenderOptions, Scene};

fn full_example() -> Scene {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/full-example.json"
    ))
    .unwrap();
    Scene::from_json_str(&text).unwrap()
}

#[test]
fn every_pixel_has_the_fragment_it_was_drawn_with() {
    let mut no_room = full_example();
    no_room.room = false;
    for scene in [full_example(), no_room] {
        for shading in [ShadingModel::Flat, ShadingModel::Gouraud] {
            for isa in Cpu::available().map(Cpu::isa) {
                let o = RenderOptions {
                    shading: Some(shading),
                    lighting: Some(LightingModel::Lambert),
                    ..RenderOptions::sized(150, 97)
                };
                let mut r = Renderer::new();
                r.set_instruction_set(isa);
                let image = r.render(&scene, &o).unwrap().clone();
                let (mut drawn, mut empty) = (0, 0);
                for y in 0..o.height {
                    for x in 0..o.width {
                        let pixel = image.pixel(x, y);
                        match r.fragment_at(x, y) {
                            Some(f) => {
                                let c = match shading {
                                    ShadingModel::Flat => flat_fragment(&f, r.lighting()),
                                    _ => gouraud_fragment(&f, r.lighting()),
                                };
                                assert_eq!(
                                    to_rgb8(c, false),
                                    pixel,
                                    "{isa:?} {shading:?} ({x}, {y})"
                                );
                                drawn += 1;
                            }
                            None => {
                                assert_eq!(pixel, [0, 0, 0], "({x}, {y}) has no fragment");
                                empty += 1;
                            }
                        }
                    }
                }
                assert!(drawn > 1000, "{drawn} pixels drawn");
                if scene.room {
                    assert_eq!(empty, 0);
                } else {
                    assert!(empty > 1000, "{empty} pixels empty");
                }
            }
        }
    }
}
