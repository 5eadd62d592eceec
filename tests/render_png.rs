//! `Renderer::render_png` (the picture compressed band by band as it is
//! drawn, which `lightlab render` writes) gives a valid PNG file that
//! decodes, with an independent decoder, to exactly the pixels
//! `Renderer::render` draws: every shading and lighting model, sizes that
//! are not whole bands, every instruction set this CPU has.

mod common;

use lightlab::render::{Cpu, Renderer};
use lightlab::scene::{LightingModel, Scene, ShadingModel, Shape};
use lightlab::RenderOptions;

use common::decode_png as decode;

fn options(w: u32, h: u32, shading: ShadingModel, lighting: LightingModel) -> RenderOptions {
    RenderOptions {
        shading: Some(shading),
        lighting: Some(lighting),
        ..RenderOptions::sized(w, h)
    }
}

#[test]
fn the_png_holds_exactly_the_rendered_pixels() {
    let mut teapot = Scene::default();
    teapot.objects[0].shape = Shape::Teapot;
    let scenes = [Scene::default(), teapot];
    let sizes = [(1, 1), (3, 70), (97, 33), (160, 120), (321, 64)];
    for isa in Cpu::available().map(Cpu::isa) {
        for scene in &scenes {
            for &(w, h) in &sizes {
                for shading in [
                    ShadingModel::Flat,
                    ShadingModel::Gouraud,
                    ShadingModel::Phong,
                ] {
                    for lighting in [LightingModel::Lambert, LightingModel::BlinnPhong] {
                        let o = options(w, h, shading, lighting);
                        let mut picture = Renderer::new();
                        picture.set_instruction_set(isa);
                        let want = picture.render(scene, &o).unwrap().data.clone();
                        assert!(want.iter().any(|&b| b != 0) || w * h < 4);
                        let mut png = Renderer::new();
                        png.set_instruction_set(isa);
                        let bytes = png.render_png(scene, &o).unwrap();
                        assert_eq!(
                            decode(&bytes),
                            (w, h, want),
                            "{isa:?} {w}x{h} {shading:?} {lighting:?}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn a_png_frame_keeps_no_picture_and_the_next_frame_does() {
    let scene = Scene::default();
    let o = options(64, 40, ShadingModel::Phong, LightingModel::Phong);
    let mut r = Renderer::new();
    let want = r.render(&scene, &o).unwrap().clone();
    assert!(r.fragment_at(32, 30).is_some());

    let bytes = r.render_png(&scene, &o).unwrap();
    assert_eq!(decode(&bytes).2, want.data);
    assert_eq!((r.image().width, r.image().height), (0, 0));
    assert!(r.image().data.is_empty());
    assert!(r.fragment_at(32, 30).is_none());

    // The same renderer draws pictures again, and PNGs of another size.
    assert_eq!(r.render(&scene, &o).unwrap(), &want);
    assert!(r.fragment_at(32, 30).is_some());
    let bigger = options(100, 90, ShadingModel::Gouraud, LightingModel::Lambert);
    let bytes = r.render_png(&scene, &bigger).unwrap();
    let mut fresh = Renderer::new();
    assert_eq!(
        decode(&bytes),
        (100, 90, fresh.render(&scene, &bigger).unwrap().data.clone())
    );
}

#[test]
fn a_bad_size_is_refused_as_by_render() {
    let mut r = Renderer::new();
    let scene = Scene::default();
    for (w, h) in [(0, 10), (10, 0), (9000, 10)] {
        let o = RenderOptions::sized(w, h);
        let png = r.render_png(&scene, &o).unwrap_err();
        let picture = Renderer::new().render(&scene, &o).unwrap_err();
        assert_eq!(png.problems[0].code, picture.problems[0].code, "{w}x{h}");
    }
}
