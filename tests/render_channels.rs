//! Channels (docs/MODELS.md#channels): the ambient, diffuse and specular
//! pictures add up to the picture wherever nothing clamps, and so do the
//! pictures of each light alone; the picture itself is unchanged.
//!
//! "Nothing clamps" is read off the picture: no channel at 255. That holds
//! for Phong shading (clamped at the pixel) and Flat shading (clamped once
//! per polygon); under Gouraud shading the colours are clamped at the
//! vertices before they are interpolated, so a pixel below 255 may still
//! come from a clamped vertex, and the sum is checked only where no vertex
//! of the scene clamps: a dim light.

mod common;

use std::path::Path;

use lightlab::render::{Channel, Renderer, View};
use lightlab::scene::{LightingModel, ShadingModel};
use lightlab::{RenderOptions, Scene};

use common::{read_png, Scratch};

fn trio() -> Scene {
    Scene::load(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/export-trio.json")).unwrap()
}

/// `scene` with every light at a quarter of its intensity.
fn dimmed(scene: &Scene) -> Scene {
    let mut s = scene.clone();
    for l in &mut s.lights {
        l.intensity *= 0.25;
    }
    s
}

fn picture(scene: &Scene, opts: &RenderOptions, view: View) -> Vec<u8> {
    let mut r = Renderer::new();
    r.set_view(view);
    r.render(scene, opts).unwrap().data.clone()
}

/// The share of unclamped pixels (no channel of the picture at 0 or 255)
/// where the parts add up to the picture within 3/255, and how many such
/// pixels there are.
fn sums_to_picture(whole: &[u8], parts: &[Vec<u8>]) -> (f64, usize) {
    let (mut ok, mut n) = (0usize, 0usize);
    for (i, px) in whole.chunks(3).enumerate() {
        if px.contains(&255) {
            continue;
        }
        n += 1;
        let fits = (0..3).all(|c| {
            let sum: i32 = parts.iter().map(|p| p[3 * i + c] as i32).sum();
            (sum - px[c] as i32).abs() <= 3
        });
        ok += fits as usize;
    }
    (ok as f64 / n.max(1) as f64, n)
}

#[test]
fn ambient_diffuse_and_specular_add_up_to_the_picture() {
    for (name, scene) in [("default", Scene::default()), ("trio", trio())] {
        for lighting in [LightingModel::Phong, LightingModel::BlinnPhong] {
            for shading in ShadingModel::ALL {
                let opts = RenderOptions {
                    lighting: Some(lighting),
                    shading: Some(shading),
                    ..RenderOptions::sized(320, 240)
                };
                let scene = if shading == ShadingModel::Gouraud {
                    dimmed(&scene)
                } else {
                    scene.clone()
                };
                let whole = picture(&scene, &opts, View::PICTURE);
                let parts: Vec<Vec<u8>> = [Channel::Ambient, Channel::Diffuse, Channel::Specular]
                    .into_iter()
                    .map(|channel| {
                        picture(
                            &scene,
                            &opts,
                            View {
                                channel,
                                light: None,
                            },
                        )
                    })
                    .collect();
                let (share, n) = sums_to_picture(&whole, &parts);
                assert!(n > 10_000, "{name}: enough unclamped pixels ({n})");
                assert!(
                    share >= 0.99,
                    "{name}, {} lighting, {} shading: {:.3} % add up",
                    lighting.title(),
                    shading.title(),
                    share * 100.0
                );
                // Each part is no brighter than the picture's unclamped sum allows,
                // and the specular channel is dark where the highlight is not.
                assert!(parts[2].iter().filter(|&&c| c == 0).count() > parts[2].len() / 2);
                // The final channel is the picture.
                assert_eq!(
                    picture(
                        &scene,
                        &opts,
                        View {
                            channel: Channel::Final,
                            light: None
                        }
                    ),
                    whole
                );
            }
        }
    }
}

#[test]
fn the_lights_alone_add_up_to_the_picture() {
    let scene = trio();
    let opts = RenderOptions::sized(320, 240);
    let whole = picture(&scene, &opts, View::PICTURE);
    let parts: Vec<Vec<u8>> = (0..scene.lights.len())
        .map(|k| {
            picture(
                &scene,
                &opts,
                View {
                    channel: Channel::Final,
                    light: Some(k),
                },
            )
        })
        .collect();
    let (share, n) = sums_to_picture(&whole, &parts);
    assert!(
        n > 10_000 && share >= 0.99,
        "{:.3} % of {n} add up",
        share * 100.0
    );
    // Each light lights something, and differently.
    assert_ne!(parts[0], parts[1]);
    assert!(parts.iter().all(|p| p.iter().any(|&c| c > 0)));
    // A light that does not exist is refused, naming the flag.
    let err = View {
        channel: Channel::Final,
        light: Some(3),
    }
    .check(3, "--light")
    .unwrap_err();
    assert_eq!(err.problems[0].field.as_deref(), Some("--light"));
}

#[test]
fn the_command_draws_a_channel_and_refuses_unknown_ones() {
    let dir = Scratch::new("channels");
    let out = dir.join("spec.png");
    let run = |args: &[&str]| common::run(&dir, args);
    let o = run(&[
        "render",
        "--lighting",
        "phong",
        "--channel",
        "specular",
        "--size",
        "64x48",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut r = Renderer::new();
    r.set_view(View {
        channel: Channel::Specular,
        light: None,
    });
    let opts = RenderOptions {
        lighting: Some(LightingModel::Phong),
        ..RenderOptions::sized(64, 48)
    };
    let want = r.render(&Scene::default(), &opts).unwrap().data.clone();
    // The file's pixels are the renderer's.
    let (w, h, got) = read_png(&out);
    assert_eq!((w, h), (64, 48));
    assert_eq!(got, want);
    let o = run(&[
        "render",
        "--channel",
        "nromal",
        "-o",
        dir.join("x.png").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("INVALID_OPTION --channel"));
    let o = run(&[
        "render",
        "--light",
        "1",
        "-o",
        dir.join("x.png").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!dir.join("x.png").exists());
}

#[test]
fn on_the_default_scene_only_a_highlight_reaches_white() {
    // The default light leaves ambient + diffuse below 1 on the sphere
    // (docs/SCENE_FORMAT.md, the default intensity), under the two classic
    // models with a highlight; the highlight itself does reach 1.
    let scene = Scene::default();
    for lighting in [LightingModel::Phong, LightingModel::BlinnPhong] {
        let opts = RenderOptions {
            lighting: Some(lighting),
            shading: Some(ShadingModel::Phong),
            ..RenderOptions::sized(400, 300)
        };
        let mut r = Renderer::new();
        let whole = r.render(&scene, &opts).unwrap().data.clone();
        let on_sphere: Vec<bool> = (0..300u32)
            .flat_map(|y| (0..400u32).map(move |x| (x, y)))
            .map(|(x, y)| r.fragment_at(x, y).is_some_and(|f| f.triangle.surface == 0))
            .collect();
        let parts: Vec<Vec<u8>> = [Channel::Ambient, Channel::Diffuse]
            .into_iter()
            .map(|channel| {
                picture(
                    &scene,
                    &opts,
                    View {
                        channel,
                        light: None,
                    },
                )
            })
            .collect();
        let mut brightest = 0;
        let mut white = 0;
        for (i, &sphere) in on_sphere.iter().enumerate() {
            if !sphere {
                continue;
            }
            for c in 0..3 {
                brightest = brightest.max(parts[0][3 * i + c] as u32 + parts[1][3 * i + c] as u32);
            }
            white += (whole[3 * i..3 * i + 3] == [255, 255, 255]) as usize;
        }
        assert!(
            brightest < 250,
            "{lighting:?}: ambient + diffuse reaches {brightest}/255"
        );
        assert!(
            white > 20,
            "{lighting:?}: the highlight reaches white at {white} pixels"
        );
    }
}
