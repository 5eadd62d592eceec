//! The cartesian lobe plot: reflected intensity (up) against the outgoing
//! angle θo (across, −90° to 90°), the same curves as the polar plot
//! ([`super::plot`]) read as a graph. A solid line marks the light's side
//! (θo = −θi), a dashed one the mirror direction (θo = θi).

use std::fmt::Write;

use super::plot::{
    blank_plot, draw_curves, draw_title, hex, nice_scale, title, AXIS, BACKGROUND, GRID, LIGHT,
    MARGIN, TEXT, VIEW,
};
use super::{check_plot_size, label_scale, LobeCurve, LobeParams, LobePoint};
use crate::draw::{line, Pen};
use crate::error::Result;
use crate::lighting::models::num;
use crate::render::Image;
use crate::text::{draw_text, text_width};

/// Where a cartesian plot of a given size puts things.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CartesianGeometry {
    /// Left edge of the axes box (θo = −90°).
    pub left: f32,
    /// Right edge (θo = 90°).
    pub right: f32,
    /// Top edge (the full scale).
    pub top: f32,
    /// Bottom edge (intensity 0).
    pub bottom: f32,
    /// The intensity at the top edge.
    pub full_scale: f32,
    /// The intensity between grid lines.
    pub step: f32,
}

impl CartesianGeometry {
    /// The geometry of a `width`×`height` plot of `curves`, leaving room
    /// for `legend` rows of text at scale `ts` above the axes.
    pub fn new(width: u32, height: u32, curves: &[LobeCurve], ts: u32) -> CartesianGeometry {
        let glyph = 8.0 * ts as f32;
        let max = curves.iter().map(LobeCurve::max).fold(0.0f32, f32::max);
        let (step, full_scale) = nice_scale(max);
        let legend = curves.len() as f32 * (glyph + 6.0);
        CartesianGeometry {
            left: MARGIN + 6.0 * glyph,
            right: width as f32 - MARGIN - glyph,
            top: (MARGIN + glyph + 12.0 + legend).min(height as f32 * 0.5),
            bottom: height as f32 - MARGIN - 2.0 * glyph,
            full_scale,
            step,
        }
    }

    /// The pixel of outgoing angle `angle` (degrees) and intensity `y`.
    pub fn at(&self, angle: f32, y: f32) -> [f32; 2] {
        let x = self.left + (angle + 90.0) / 180.0 * (self.right - self.left);
        let v = self.bottom - y / self.full_scale * (self.bottom - self.top);
        [x, v]
    }

    /// The pixel of a sample.
    pub fn to_pixel(&self, p: &LobePoint) -> [f32; 2] {
        self.at(p.angle, p.intensity)
    }

    /// The grid's intensities, 0 first.
    fn ticks(&self) -> Vec<f32> {
        let n = (self.full_scale / self.step).round() as u32;
        (0..=n).map(|k| self.step * k as f32).collect()
    }
}

/// The angles labelled on the horizontal axis.
const ANGLE_TICKS: [f32; 7] = [-90.0, -60.0, -30.0, 0.0, 30.0, 60.0, 90.0];

/// Draws the cartesian lobe plot of `curves` (from [`super::lobe_curves`]
/// with the same `params`) as a `width`×`height` image.
pub fn lobe_cartesian_png(
    curves: &[LobeCurve],
    params: &LobeParams,
    width: u32,
    height: u32,
) -> Result<Image> {
    let (mut img, ts) = blank_plot(width, height)?;
    let glyph = 8 * ts as i64;
    let g = CartesianGeometry::new(width, height, curves, ts);
    for y in g.ticks() {
        let [_, py] = g.at(0.0, y);
        let pen = if y == 0.0 {
            Pen::solid(AXIS, 1)
        } else {
            Pen::dashed(GRID, 1, 3)
        };
        line(&mut img, [g.left, py], [g.right, py], pen);
        let label = num(y);
        let tw = text_width(&label, ts) as i64;
        draw_text(
            &mut img,
            g.left as i64 - tw - 6,
            py as i64 - glyph / 2,
            &label,
            ts,
            AXIS,
        );
    }
    for a in ANGLE_TICKS {
        let [px, _] = g.at(a, 0.0);
        let pen = if a == -90.0 {
            Pen::solid(AXIS, 1)
        } else {
            Pen::dashed(GRID, 1, 3)
        };
        line(&mut img, [px, g.top], [px, g.bottom], pen);
        let label = format!("{}°", a as i32);
        let tw = text_width(&label, ts) as i64;
        draw_text(
            &mut img,
            px as i64 - tw / 2,
            g.bottom as i64 + 6,
            &label,
            ts,
            AXIS,
        );
    }
    let axis = "θo";
    let tw = text_width(axis, ts) as i64;
    draw_text(
        &mut img,
        (g.left + g.right) as i64 / 2 - tw / 2,
        g.bottom as i64 + 8 + glyph,
        axis,
        ts,
        AXIS,
    );
    // The light's side and the mirror direction.
    let inc = params.incidence;
    for (angle, label, pen) in [
        (-inc, "L", Pen::solid(LIGHT, 1)),
        (inc, "R", Pen::dashed(LIGHT, 1, 5)),
    ] {
        let [px, _] = g.at(angle, 0.0);
        line(&mut img, [px, g.top], [px, g.bottom], pen);
        draw_text(&mut img, px as i64 + 4, g.top as i64 + 2, label, ts, LIGHT);
    }
    if let Some(v) = params.view {
        let [px, _] = g.at(v, 0.0);
        line(&mut img, [px, g.top], [px, g.bottom], Pen::solid(VIEW, 2));
        draw_text(
            &mut img,
            px as i64 + 4,
            g.top as i64 + 4 + glyph,
            "V",
            ts,
            VIEW,
        );
    }
    draw_curves(&mut img, curves, |p| g.to_pixel(p));
    // Title on the first line, the legend below it.
    let title_scale = draw_title(&mut img, &title(params, curves, "°"), ts, MARGIN as i64);
    let row = glyph + 6;
    let top = MARGIN as i64 + 8 * title_scale as i64 + 8;
    for (k, c) in curves.iter().enumerate() {
        let y = top + k as i64 * row;
        let mid = (y + glyph / 2) as f32;
        line(
            &mut img,
            [g.left, mid],
            [g.left + 22.0, mid],
            Pen::solid(c.colour(), 3),
        );
        draw_text(&mut img, g.left as i64 + 30, y, &c.label(), ts, c.colour());
    }
    Ok(img)
}

/// The cartesian lobe plot as an SVG document, with the geometry of
/// [`lobe_cartesian_png`].
pub fn lobe_cartesian_svg(
    curves: &[LobeCurve],
    params: &LobeParams,
    width: u32,
    height: u32,
) -> Result<String> {
    check_plot_size(width, height)?;
    let ts = label_scale(width, height);
    let g = CartesianGeometry::new(width, height, curves, ts);
    let font = 12 * ts;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="monospace" font-size="{font}">"#
    );
    let t = title(params, curves, "°");
    let _ = writeln!(s, "<title>Lobe plot (cartesian): {t}</title>");
    let _ = writeln!(
        s,
        r#"<rect x="0" y="0" width="{width}" height="{height}" fill="{}"/>"#,
        hex(BACKGROUND)
    );
    let _ = writeln!(
        s,
        r#"<g class="grid" stroke="{}" stroke-dasharray="3 3">"#,
        hex(GRID)
    );
    for y in g.ticks() {
        let [_, py] = g.at(0.0, y);
        let _ = writeln!(
            s,
            r#"<line x1="{:.2}" y1="{py:.2}" x2="{:.2}" y2="{py:.2}"/>"#,
            g.left, g.right
        );
    }
    for a in ANGLE_TICKS {
        let [px, _] = g.at(a, 0.0);
        let _ = writeln!(
            s,
            r#"<line x1="{px:.2}" y1="{:.2}" x2="{px:.2}" y2="{:.2}"/>"#,
            g.top, g.bottom
        );
    }
    s.push_str("</g>\n");
    let _ = writeln!(s, r#"<g class="labels" fill="{}">"#, hex(AXIS));
    for y in g.ticks() {
        let [_, py] = g.at(0.0, y);
        let _ = writeln!(
            s,
            r#"<text x="{:.2}" y="{:.2}" text-anchor="end">{}</text>"#,
            g.left - 6.0,
            py + 4.0,
            num(y)
        );
    }
    for a in ANGLE_TICKS {
        let [px, _] = g.at(a, 0.0);
        let _ = writeln!(
            s,
            r#"<text x="{px:.2}" y="{:.2}" text-anchor="middle">{}°</text>"#,
            g.bottom + 16.0,
            a as i32
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.2}" y="{:.2}" text-anchor="middle">θo</text>"#,
        (g.left + g.right) / 2.0,
        g.bottom + 32.0
    );
    s.push_str("</g>\n");
    let inc = params.incidence;
    for (angle, label, class, dash) in [(-inc, "L", "light", ""), (inc, "R", "mirror", "5 5")] {
        let [px, _] = g.at(angle, 0.0);
        let _ = writeln!(
            s,
            r#"<line class="{class}" x1="{px:.2}" y1="{:.2}" x2="{px:.2}" y2="{:.2}" stroke="{}" stroke-dasharray="{dash}"/><text x="{:.2}" y="{:.2}" fill="{}">{label}</text>"#,
            g.top,
            g.bottom,
            hex(LIGHT),
            px + 4.0,
            g.top + 12.0,
            hex(LIGHT)
        );
    }
    if let Some(v) = params.view {
        let [px, _] = g.at(v, 0.0);
        let _ = writeln!(
            s,
            r#"<line class="view" x1="{px:.2}" y1="{:.2}" x2="{px:.2}" y2="{:.2}" stroke="{}" stroke-width="2"/><text x="{:.2}" y="{:.2}" fill="{}">V</text>"#,
            g.top,
            g.bottom,
            hex(VIEW),
            px + 4.0,
            g.top + 26.0,
            hex(VIEW)
        );
    }
    for c in curves {
        let points: Vec<String> = c
            .points
            .iter()
            .map(|p| {
                let [x, y] = g.to_pixel(p);
                format!("{x:.2},{y:.2}")
            })
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline class="lobe" data-model="{}" points="{}" fill="none" stroke="{}" stroke-width="2"/>"#,
            c.model.name(),
            points.join(" "),
            hex(c.colour())
        );
    }
    for (k, c) in curves.iter().enumerate() {
        let y = MARGIN + 8.0 * ts as f32 + 16.0 + k as f32 * (font as f32 + 6.0);
        let col = hex(c.colour());
        let _ = writeln!(
            s,
            r#"<line x1="{:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="{col}" stroke-width="3"/><text x="{:.2}" y="{:.2}" fill="{col}">{}</text>"#,
            g.left,
            g.left + 22.0,
            g.left + 30.0,
            y + 4.0,
            c.label()
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.2}" y="{:.2}" fill="{}" text-anchor="end">{t}</text>"#,
        width as f32 - MARGIN,
        MARGIN + 8.0,
        hex(TEXT)
    );
    s.push_str("</svg>\n");
    Ok(s)
}
