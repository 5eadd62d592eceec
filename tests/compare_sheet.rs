//! The contact sheet: layout, labels, and every panel equal to the separate
//! render of its models.

mod common;

use lightlab::compare::{
    compare, compare_with_overlay, CompareBy, GAP, LABEL_BACKGROUND, LABEL_HEIGHT,
};
use lightlab::render::{Channel, Renderer, View};
use lightlab::scene::{LightingModel, ShadingModel};
use lightlab::{render, Image, RenderOptions, Scene};

use common::{run, Scratch};

const W: u32 = 120;
const H: u32 = 90;

fn crop(img: &Image, x: u32, y: u32, w: u32, h: u32) -> Image {
    let mut out = Image::new(w, h);
    for j in 0..h {
        for i in 0..w {
            out.set_pixel(i, j, img.pixel(x + i, y + j));
        }
    }
    out
}

/// (lighting, shading, channel) of the panel at (column, row), as the
/// layout is documented: the lighting models four a row, the shading models
/// in one row, for both a row per lighting model, a column per shading
/// model, and the channels four a row. `None` for a cell past the last
/// panel.
fn models(
    by: CompareBy,
    col: u32,
    row: u32,
    scene: &Scene,
) -> Option<(LightingModel, ShadingModel, Channel)> {
    let picture = Channel::Final;
    match by {
        CompareBy::Lighting => LightingModel::ALL
            .get((row * 4 + col) as usize)
            .map(|&l| (l, scene.shading, picture)),
        CompareBy::Shading => Some((scene.lighting, ShadingModel::ALL[col as usize], picture)),
        CompareBy::Both => Some((
            LightingModel::ALL[row as usize],
            ShadingModel::ALL[col as usize],
            picture,
        )),
        CompareBy::Channel => Channel::ALL
            .get((row * 4 + col) as usize)
            .map(|&c| (scene.lighting, scene.shading, c)),
    }
}

#[test]
fn sheets_have_the_documented_layout_labels_and_panels() {
    const { assert!(LABEL_HEIGHT >= 16, "room for 2x text") };
    let scene = Scene::default();
    let opts = RenderOptions::sized(W, H);
    let n = LightingModel::COUNT as u32;
    for (by, cols, rows) in [
        (CompareBy::Lighting, 4, n.div_ceil(4)),
        (CompareBy::Shading, 3, 1),
        (CompareBy::Both, 3, n),
        (CompareBy::Channel, 4, Channel::ALL.len().div_ceil(4) as u32),
    ] {
        let sheet = compare(&scene, &opts, by).unwrap();
        assert_eq!(sheet.width, cols * W + (cols - 1) * GAP, "{by:?}");
        assert_eq!(
            sheet.height,
            rows * (LABEL_HEIGHT + H) + (rows - 1) * GAP,
            "{by:?}"
        );
        let mut strips = Vec::new();
        for row in 0..rows {
            for col in 0..cols {
                let Some((l, s, c)) = models(by, col, row, &scene) else {
                    continue;
                };
                let x = col * (W + GAP);
                let label_y = row * (LABEL_HEIGHT + H + GAP);
                // The label strip carries text: pixels other than its background.
                let strip = crop(&sheet, x, label_y, W, LABEL_HEIGHT);
                let ink = strip
                    .data
                    .chunks(3)
                    .filter(|p| *p != LABEL_BACKGROUND)
                    .count();
                assert!(ink > 40, "{by:?} ({col},{row}): {ink} label pixels");
                // Its corner is the strip background, not render or text.
                assert_eq!(strip.pixel(0, 0), LABEL_BACKGROUND);
                strips.push(strip);
                // The panel is the render of its models, pixel for pixel.
                let mut renderer = Renderer::new();
                renderer.set_view(View {
                    channel: c,
                    light: None,
                });
                let single = renderer
                    .render(
                        &scene,
                        &RenderOptions {
                            lighting: Some(l),
                            shading: Some(s),
                            ..opts
                        },
                    )
                    .unwrap()
                    .clone();
                let panel = crop(&sheet, x, label_y + LABEL_HEIGHT, W, H);
                assert!(
                    panel == single,
                    "{by:?} panel ({col},{row}) = {l:?}/{s:?}/{c:?}"
                );
            }
        }
        // Every label is different (each names its own models).
        for a in 0..strips.len() {
            for b in a + 1..strips.len() {
                assert!(strips[a] != strips[b], "{by:?}: labels {a} and {b} alike");
            }
        }
    }
}

#[test]
fn the_fixed_model_comes_from_the_options() {
    let scene = Scene::default();
    let opts = RenderOptions {
        shading: Some(ShadingModel::Flat),
        ..RenderOptions::sized(W, H)
    };
    let sheet = compare(&scene, &opts, CompareBy::Lighting).unwrap();
    let phong = render(
        &scene,
        &RenderOptions {
            lighting: Some(LightingModel::Phong),
            ..opts
        },
    )
    .unwrap();
    let x = 2 * (W + GAP);
    assert!(crop(&sheet, x, LABEL_HEIGHT, W, H) == phong);
}

#[test]
fn tiny_panels_and_huge_sheets_are_handled() {
    let scene = Scene::default();
    // Labels too wide for the panel are cut, not a panic.
    let sheet = compare(&scene, &RenderOptions::sized(20, 10), CompareBy::Both).unwrap();
    assert_eq!(sheet.width, 3 * 20 + 2 * GAP);
    // A sheet beyond the size limit is refused with IMAGE_TOO_LARGE.
    let err = compare(&scene, &RenderOptions::sized(4000, 100), CompareBy::Both).unwrap_err();
    assert_eq!(err.problems[0].code, lightlab::ErrorCode::ImageTooLarge);
}

#[test]
fn the_overlay_draws_on_panels_only() {
    let scene = Scene::default();
    let opts = RenderOptions::sized(W, H);
    let plain = compare(&scene, &opts, CompareBy::Shading).unwrap();
    let over =
        compare_with_overlay(&scene, &opts, CompareBy::Shading, Some((W / 2, H / 2))).unwrap();
    assert_eq!((plain.width, plain.height), (over.width, over.height));
    for col in 0..3 {
        let x = col * (W + GAP);
        assert!(crop(&plain, x, 0, W, LABEL_HEIGHT) == crop(&over, x, 0, W, LABEL_HEIGHT));
        let a = crop(&plain, x, LABEL_HEIGHT, W, H);
        let b = crop(&over, x, LABEL_HEIGHT, W, H);
        let changed = a
            .data
            .chunks(3)
            .zip(b.data.chunks(3))
            .filter(|(p, q)| p != q)
            .count();
        assert!(changed > 30, "panel {col}: {changed} overlay pixels");
    }
    // A pixel outside the panel is an error.
    assert!(compare_with_overlay(&scene, &opts, CompareBy::Shading, Some((W, 0))).is_err());
}

#[test]
fn the_command_writes_the_sheet_and_never_overwrites() {
    let dir = Scratch::new("compare");
    let out = dir.join("grid.png");
    let run = |extra: &[&str]| {
        let args = [
            "compare", "-o", "grid.png", "--by", "shading", "--size", "40x30",
        ];
        run(&dir, &[&args[..], extra].concat())
    };
    let first = run(&[]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    let second = run(&[]);
    assert_eq!(second.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&second.stderr).contains("INVALID_FILE_NAME"));
    assert!(run(&["--force"]).status.success());
    let bad = run(&["--force", "--overlay", "nope"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn the_command_names_the_sheet_size_and_the_largest_panel() {
    // The sheet's size from the documented layout: cells GAP apart, each a
    // LABEL_HEIGHT strip above its panel, no outer margin.
    let sheet = |cols: u32, rows: u32, w: u32, h: u32| {
        (
            cols * w + (cols - 1) * GAP,
            rows * (LABEL_HEIGHT + h) + (rows - 1) * GAP,
        )
    };
    let dir = Scratch::new("sheet");
    for (by, flag) in [
        (CompareBy::Lighting, "lighting"),
        (CompareBy::Shading, "shading"),
        (CompareBy::Both, "both"),
    ] {
        let (cols, rows) = by.grid();
        // The largest panel, searched for side by side.
        let max_w = (1..=8192)
            .rev()
            .find(|&w| sheet(cols, rows, w, 1).0 <= 8192)
            .unwrap();
        let max_h = (1..=8192)
            .rev()
            .find(|&h| sheet(cols, rows, 1, h).1 <= 8192)
            .unwrap();
        for (w, h) in [(max_w + 1, 10), (10, max_h + 1), (8192, 8192)] {
            let size = format!("{w}x{h}");
            let out = run(
                &dir,
                &["compare", "--by", flag, "--size", &size, "-o", "sheet.png"],
            );
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{flag} {size}: {err}");
            let (sw, sh) = sheet(cols, rows, w, h);
            for text in [
                format!("IMAGE_TOO_LARGE --size = {size}: "),
                format!("would be {sw}x{sh} pixels"),
                format!("each panel may be at most {max_w}x{max_h}"),
            ] {
                assert!(err.contains(&text), "{flag} {size}: want {text:?} in {err}");
            }
        }
    }
    assert!(!dir.join("sheet.png").exists());
}

/// Whether `word`, drawn at scale 1 in the label colours, appears in
/// `strip` pixel for pixel.
fn shows(strip: &Image, word: &str) -> bool {
    use lightlab::compare::LABEL_TEXT;
    let (w, h) = (lightlab::text::text_width(word, 1), lightlab::text::GLYPH);
    let mut drawn = Image::new(w, h);
    for y in 0..h {
        for x in 0..w {
            drawn.set_pixel(x, y, LABEL_BACKGROUND);
        }
    }
    lightlab::text::draw_text(&mut drawn, 0, 0, word, 1, LABEL_TEXT);
    (0..=strip.height.saturating_sub(h))
        .any(|y| (0..=strip.width.saturating_sub(w)).any(|x| crop(strip, x, y, w, h) == drawn))
}

/// Panels too narrow for a label on one line (160 pixels: 19 characters)
/// show every word of it, the longest model names included, on lines of
/// their own.
#[test]
fn narrow_panels_show_every_word_of_their_labels() {
    let (w, h) = (160, 120);
    let scene = Scene::default();
    for by in [CompareBy::Both, CompareBy::Lighting] {
        let sheet = compare(&scene, &RenderOptions::sized(w, h), by).unwrap();
        let lay = lightlab::compare::layout(by, w, h, scene.lighting, scene.shading);
        for panel in &lay.panels {
            let strip = crop(&sheet, panel.x, panel.label_y, w, LABEL_HEIGHT);
            // The words of its models' names, split after hyphens too
            // (where a long name may be broken).
            let words = panel
                .label
                .split(", ")
                .flat_map(|part| part.split_whitespace().flat_map(|w| w.split_inclusive('-')));
            for word in words {
                assert!(shows(&strip, word), "{by:?}: {word:?} of {:?}", panel.label);
            }
        }
    }
}
