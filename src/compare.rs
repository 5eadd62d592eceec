//! `compare`: one scene under several models, as a contact sheet.
//!
//! The sheet is a grid of cells, each a label strip of [`LABEL_HEIGHT`]
//! pixels naming the panel's models above a panel of the requested size
//! holding the render itself, untouched. Cells are [`GAP`] pixels apart and
//! the sheet has no outer margin:
//!
//! - [`CompareBy::Lighting`]: every lighting model, in rows of at most
//!   [`MAX_COLUMNS`] (twelve models: 4 × 3);
//! - [`CompareBy::Shading`]: one row of 3 panels (Flat, Gouraud, Phong);
//! - [`CompareBy::Both`]: a row per lighting model, a column per shading
//!   model;
//! - [`CompareBy::Channel`]: every channel of one picture
//!   (docs/MODELS.md#channels), in rows of at most [`MAX_COLUMNS`].
//!
//! The model not varied is the one `options` overrides or the scene's own.

use crate::draw::fill_rect;
use crate::error::Result;
use crate::explain::{explain_rendered, overlay};
use crate::render::{Channel, Image, RenderOptions, Renderer, View};
use crate::scene::{LightingModel, Scene, ShadingModel};
use crate::text::{draw_text, fitting_scale, text_width, GLYPH};

/// Height of the label strip above each panel, in pixels.
pub const LABEL_HEIGHT: u32 = 24;
/// Space between neighbouring cells, in pixels.
pub const GAP: u32 = 4;
/// Colour of the gaps between cells.
pub const SHEET_BACKGROUND: [u8; 3] = [24, 24, 24];
/// Colour of the label strips.
pub const LABEL_BACKGROUND: [u8; 3] = [48, 48, 56];
/// Colour of the label text.
pub const LABEL_TEXT: [u8; 3] = [255, 255, 255];

/// Which models a contact sheet varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompareBy {
    /// Every lighting model ([`LightingModel::ALL`]).
    Lighting,
    /// The three shading models.
    Shading,
    /// Every combination: a row per lighting model, a column per shading model.
    Both,
    /// Every channel of the picture ([`Channel::ALL`]).
    Channel,
}

/// What one panel draws: its models, its channel and its label.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PanelSpec {
    /// The lighting model.
    pub lighting: LightingModel,
    /// The shading model.
    pub shading: ShadingModel,
    /// The channel drawn.
    pub channel: Channel,
    /// The label.
    pub label: String,
}

/// Most panels in a row of a sheet that varies one kind of model.
pub const MAX_COLUMNS: u32 = 4;

impl CompareBy {
    /// What each panel draws, row by row; the model not varied is
    /// `lighting` / `shading`.
    pub fn panels(self, lighting: LightingModel, shading: ShadingModel) -> Vec<PanelSpec> {
        let spec = |lighting, shading, channel, label: String| PanelSpec {
            lighting,
            shading,
            channel,
            label,
        };
        let picture = Channel::Final;
        match self {
            CompareBy::Lighting => LightingModel::ALL
                .iter()
                .map(|&l| spec(l, shading, picture, l.title().to_string()))
                .collect(),
            CompareBy::Shading => ShadingModel::ALL
                .iter()
                .map(|&s| spec(lighting, s, picture, s.title().to_string()))
                .collect(),
            CompareBy::Both => LightingModel::ALL
                .iter()
                .flat_map(|&l| {
                    ShadingModel::ALL
                        .iter()
                        .map(move |&s| spec(l, s, picture, format!("{}, {}", l.title(), s.title())))
                })
                .collect(),
            CompareBy::Channel => Channel::ALL
                .iter()
                .map(|&c| spec(lighting, shading, c, c.label().to_string()))
                .collect(),
        }
    }

    /// (columns, rows) of the sheet, from the number of panels: at most
    /// [`MAX_COLUMNS`] a row when one kind of model varies, a column per
    /// shading model for [`CompareBy::Both`].
    pub fn grid(self) -> (u32, u32) {
        let (lighting, shading, channels) = (
            LightingModel::ALL.len() as u32,
            ShadingModel::ALL.len() as u32,
            Channel::ALL.len() as u32,
        );
        let (count, columns) = match self {
            CompareBy::Lighting => (lighting, lighting.min(MAX_COLUMNS)),
            CompareBy::Shading => (shading, shading.min(MAX_COLUMNS)),
            CompareBy::Both => (lighting * shading, shading),
            CompareBy::Channel => (channels, channels.min(MAX_COLUMNS)),
        };
        (columns, count.div_ceil(columns))
    }
}

/// One panel of a sheet: its models and where it sits.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Panel {
    /// The lighting model rendered.
    pub lighting: LightingModel,
    /// The shading model rendered.
    pub shading: ShadingModel,
    /// The channel drawn.
    pub channel: Channel,
    /// Column in the grid.
    pub column: u32,
    /// Row in the grid.
    pub row: u32,
    /// Left edge of the cell (label strip and panel) in the sheet.
    pub x: u32,
    /// Top of the label strip.
    pub label_y: u32,
    /// Top of the panel (the render), `label_y + LABEL_HEIGHT`.
    pub y: u32,
    /// The label text.
    pub label: String,
}

/// The layout of a sheet.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Layout {
    /// Sheet width in pixels.
    pub width: u32,
    /// Sheet height in pixels.
    pub height: u32,
    /// Panel width (each render).
    pub panel_width: u32,
    /// Panel height (each render).
    pub panel_height: u32,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
}

/// The layout of the sheet for `by` with panels of `width`×`height`, the
/// fixed model being `lighting` / `shading`.
pub fn layout(
    by: CompareBy,
    width: u32,
    height: u32,
    lighting: LightingModel,
    shading: ShadingModel,
) -> Layout {
    let (cols, rows) = by.grid();
    let mut panels = Vec::new();
    for (k, spec) in by.panels(lighting, shading).into_iter().enumerate() {
        let (column, row) = (k as u32 % cols, k as u32 / cols);
        let x = column * (width + GAP);
        let label_y = row * (LABEL_HEIGHT + height + GAP);
        panels.push(Panel {
            lighting: spec.lighting,
            shading: spec.shading,
            channel: spec.channel,
            column,
            row,
            x,
            label_y,
            y: label_y + LABEL_HEIGHT,
            label: spec.label,
        });
    }
    Layout {
        width: cols * width + (cols - 1) * GAP,
        height: rows * (LABEL_HEIGHT + height) + (rows - 1) * GAP,
        panel_width: width,
        panel_height: height,
        panels,
    }
}

/// Renders the contact sheet; `options` gives the size of each panel.
pub fn compare(scene: &Scene, options: &RenderOptions, by: CompareBy) -> Result<Image> {
    compare_with_overlay(scene, options, by, None)
}

/// [`compare`], optionally drawing on every panel the overlay of pixel
/// (x, y) of that panel ([`crate::explain::overlay`]: the lights and the
/// vectors of the explained point).
pub fn compare_with_overlay(
    scene: &Scene,
    options: &RenderOptions,
    by: CompareBy,
    overlay_pixel: Option<(u32, u32)>,
) -> Result<Image> {
    options.check()?;
    let (w, h) = (options.width, options.height);
    let mut lay = layout(
        by,
        w,
        h,
        options.lighting.unwrap_or(scene.lighting),
        options.shading.unwrap_or(scene.shading),
    );
    crate::render::check_size(lay.width, lay.height)?;
    let mut sheet = Image::new(lay.width, lay.height);
    fill_rect(
        &mut sheet,
        0,
        0,
        lay.width as i64,
        lay.height as i64,
        SHEET_BACKGROUND,
    );
    let mut renderer = Renderer::new();
    for panel in &mut lay.panels {
        let opts = RenderOptions {
            lighting: Some(panel.lighting),
            shading: Some(panel.shading),
            ..*options
        };
        renderer.set_view(View {
            channel: panel.channel,
            light: None,
        });
        renderer.render(scene, &opts)?;
        // A quantity scaled to fit says so in its label.
        if let Some(note) = renderer.lighting().quantity.and_then(|q| q.scale_note()) {
            panel.label = format!("{} {note}", panel.label);
        }
        let mut img = renderer.image().clone();
        if let Some((x, y)) = overlay_pixel {
            let e = explain_rendered(&renderer, scene, &opts, x, y)?;
            overlay(&mut img, scene, Some(&e));
        }
        sheet.blit(&img, panel.x, panel.y);
    }
    let style = label_style(&lay.panels, w);
    for (panel, lines) in lay.panels.iter().zip(&style.lines) {
        draw_label(&mut sheet, panel, w, style.scale, lines);
    }
    Ok(sheet)
}

/// How a sheet's labels are drawn: one text style for the whole sheet.
#[derive(Debug, Clone, PartialEq, Eq)]
struct LabelStyle {
    /// The text's scale: 2 when every label fits on one line at 2, else 1.
    scale: u32,
    /// Each panel's label in lines: one line when every label fits on one
    /// at scale 1, else each part of a label (the lighting and the shading
    /// model) wrapped on lines of its own at word breaks
    /// ([`crate::text::wrap`]).
    lines: Vec<Vec<String>>,
}

/// The label style of `panels`, each `width` pixels wide: the text keeps 4
/// pixels from either side of the strip.
fn label_style(panels: &[Panel], width: u32) -> LabelStyle {
    let room = width.saturating_sub(8);
    let all_fit = |s: u32| {
        panels
            .iter()
            .all(|p| fitting_scale(&p.label, room, s) == Some(s))
    };
    let one_line = |scale| LabelStyle {
        scale,
        lines: panels.iter().map(|p| vec![p.label.clone()]).collect(),
    };
    if all_fit(2) {
        return one_line(2);
    }
    if all_fit(1) {
        return one_line(1);
    }
    let chars = (room / GLYPH) as usize;
    let lines = panels
        .iter()
        .map(|p| {
            p.label
                .split(", ")
                .flat_map(|part| crate::text::wrap(part, chars))
                .collect()
        })
        .collect();
    LabelStyle { scale: 1, lines }
}

/// The label strip: `lines` at `scale`, each centred, the lines spaced
/// evenly down the strip (2 pixels apart where there is room, closer for
/// three lines at scale 1).
fn draw_label(sheet: &mut Image, panel: &Panel, width: u32, scale: u32, lines: &[String]) {
    // Draw into a strip-sized image first, so nothing spills out.
    let mut strip = Image::new(width, LABEL_HEIGHT);
    fill_rect(
        &mut strip,
        0,
        0,
        width as i64,
        LABEL_HEIGHT as i64,
        LABEL_BACKGROUND,
    );
    let count = lines.len().max(1) as u32;
    let line_h = (GLYPH * scale + 2).min(LABEL_HEIGHT / count);
    let gap = line_h.saturating_sub(GLYPH * scale);
    let total = line_h * count - gap;
    let mut y = (LABEL_HEIGHT.saturating_sub(total) / 2) as i64;
    for line in lines {
        let x = (width.saturating_sub(text_width(line, scale)) / 2) as i64;
        draw_text(&mut strip, x, y, line, scale, LABEL_TEXT);
        y += line_h as i64;
    }
    sheet.blit(&strip, panel.x, panel.label_y);
}
