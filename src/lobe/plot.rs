//! Drawing lobe plots: a PNG through [`Image`] and an SVG as text, with the
//! same geometry.
//!
//! The plot is the upper half-plane over the surface: the point of
//! incidence at the middle of the baseline, the normal straight up, a
//! sample (θo, r) at r·(sin θo, −cos θo) pixels·scale from that point
//! (image y grows downwards). Grid half-circles mark intensities, radial
//! lines every 30°; the incoming light is an arrow along L into the point,
//! the mirror direction a dashed line; a legend names each model's colour.

use std::fmt::Write;

use super::{LobeCurve, LobeParams, LobePoint};
use crate::draw::{arrow, fill_rect, line, Pen};
use crate::error::{Error, ErrorCode, Result};
use crate::lighting::models::num;
use crate::lighting::params::{Param, ParamValue};
use crate::render::{check_size, Image};
use crate::scene::LightingModel;
use crate::text::{draw_text, text_width};

pub(super) const BACKGROUND: [u8; 3] = [18, 18, 26];
pub(super) const GRID: [u8; 3] = [70, 70, 86];
pub(super) const AXIS: [u8; 3] = [170, 170, 185];
pub(super) const TEXT: [u8; 3] = [220, 220, 230];
pub(super) const LIGHT: [u8; 3] = [255, 214, 60];
pub(super) const MARGIN: f32 = 16.0;
/// The colour of the view direction V (as the explain overlay draws V).
pub(super) const VIEW: [u8; 3] = [80, 220, 240];

/// The colour of a model's curve.
pub fn model_colour(model: LightingModel) -> [u8; 3] {
    model.descriptor().colour
}

/// Where a lobe plot of a given size puts things.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotGeometry {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// The point of incidence, x (continuous pixel coordinates).
    pub cx: f32,
    /// The point of incidence, y: the baseline (the surface).
    pub cy: f32,
    /// Radius in pixels of the outer grid circle.
    pub radius: f32,
    /// The intensity at the outer grid circle.
    pub full_scale: f32,
    /// The intensity between neighbouring grid circles.
    pub step: f32,
}

impl PlotGeometry {
    /// The geometry of a `width`×`height` plot of `curves`.
    pub fn new(width: u32, height: u32, curves: &[LobeCurve]) -> PlotGeometry {
        let (w, h) = (width as f32, height as f32);
        let cy = h - 24.0;
        let radius = ((w - 2.0 * MARGIN) / 2.0).min(cy - 32.0).max(1.0);
        let max = curves.iter().map(LobeCurve::max).fold(0.0f32, f32::max);
        let (step, full_scale) = nice_scale(max);
        PlotGeometry {
            width,
            height,
            cx: w / 2.0,
            cy,
            radius,
            full_scale,
            step,
        }
    }

    /// Pixels per unit of intensity.
    pub fn scale(&self) -> f32 {
        self.radius / self.full_scale
    }

    /// The continuous pixel position of a sample.
    pub fn to_pixel(&self, p: &LobePoint) -> [f32; 2] {
        self.at(p.angle, p.intensity * self.scale())
    }

    /// The pixel `r` pixels from the point of incidence at angle `angle`
    /// (degrees from the normal, positive to the right).
    pub fn at(&self, angle: f32, r: f32) -> [f32; 2] {
        let t = angle.to_radians();
        [self.cx + r * t.sin(), self.cy - r * t.cos()]
    }
}

/// A grid step of 1, 2, 2.5 or 5 times a power of ten giving about four
/// circles, and the full scale (a whole number of steps ≥ `max`).
pub(crate) fn nice_scale(max: f32) -> (f32, f32) {
    if !(max > 0.0 && max.is_finite()) {
        return (0.25, 1.0);
    }
    let raw = max / 4.0;
    let mag = 10f32.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|k| k * mag)
        .find(|&s| s >= raw * 0.999)
        .unwrap_or(10.0 * mag);
    let n = (max / step - 1e-4).ceil().max(1.0);
    (step, n * step)
}

/// How large a plot's text is drawn: 1 up to 400 pixels wide (or 250
/// high), one step more for each 400 × 250 beyond, at most 4.
pub fn label_scale(width: u32, height: u32) -> u32 {
    (width / 400).min(height / 250).clamp(1, 4)
}

/// The plot's caption: the incidence, then each number parameter that a
/// plotted model reads (alpha as the list plotted), and the terms shown
/// unless all; `degrees` is how the angle's unit is written.
pub(super) fn title(params: &LobeParams, curves: &[LobeCurve], degrees: &str) -> String {
    let m = params.material();
    let mut t = format!("incidence {}{degrees}", num(params.incidence));
    if params.terms != super::LobeTerms::All {
        t.push_str(&format!("  {} term", params.terms.name()));
    }
    let alphas: Vec<String> = curves
        .iter()
        .filter_map(|c| c.alpha.map(|(a, _)| a.to_string()))
        .fold(Vec::new(), |mut v, a| {
            if !v.contains(&a) {
                v.push(a);
            }
            v
        });
    for p in Param::ALL {
        if !curves.iter().any(|c| c.model.descriptor().reads(p)) {
            continue;
        }
        let value = match (m.get(p), p) {
            (Some(ParamValue::Number(x)), _) => num(x),
            (Some(ParamValue::Integer(_)), Param::Alpha) if !alphas.is_empty() => alphas.join(","),
            (Some(ParamValue::Integer(n)), _) => n.to_string(),
            (None, Param::Kd) => match curves {
                [c] => num(c.model.descriptor().default_of(Param::Kd)),
                _ => "default".to_string(),
            },
            (Some(ParamValue::Colour(_)) | None, _) => continue,
        };
        t.push_str(&format!("  {} {value}", p.key()));
    }
    t
}

/// Checks a plot size: each side at least 64 pixels (room for the axes and
/// labels) and within the image limits.
pub fn check_plot_size(width: u32, height: u32) -> Result<()> {
    check_size(width, height)?;
    if width < 64 || height < 64 {
        return Err(Error::new(
            ErrorCode::NoDataToWrite,
            format!("a lobe plot needs at least 64x64 pixels, not {width}x{height}"),
        ));
    }
    Ok(())
}

/// A `width`×`height` plot image filled with the background, after
/// checking its size, and the scale of its text ([`label_scale`]).
pub(super) fn blank_plot(width: u32, height: u32) -> Result<(Image, u32)> {
    check_plot_size(width, height)?;
    let mut img = Image::new(width, height);
    fill_rect(&mut img, 0, 0, width as i64, height as i64, BACKGROUND);
    Ok((img, label_scale(width, height)))
}

/// Draws `text` right-aligned at the top of `img`, `y` pixels down, at
/// scale `ts` or the largest smaller one that fits; returns that scale.
pub(super) fn draw_title(img: &mut Image, text: &str, ts: u32, y: i64) -> u32 {
    let width = img.width;
    let scale =
        crate::text::fitting_scale(text, width.saturating_sub(2 * MARGIN as u32), ts).unwrap_or(1);
    let tw = text_width(text, scale) as i64;
    draw_text(
        img,
        (width as i64 - MARGIN as i64 - tw).max(2),
        y,
        text,
        scale,
        TEXT,
    );
    scale
}

/// Draws each curve as a polyline in its colour, its samples placed by
/// `to_pixel`.
pub(super) fn draw_curves(
    img: &mut Image,
    curves: &[LobeCurve],
    to_pixel: impl Fn(&LobePoint) -> [f32; 2],
) {
    for c in curves {
        let pen = Pen::solid(c.colour(), 2);
        for w in c.points.windows(2) {
            line(img, to_pixel(&w[0]), to_pixel(&w[1]), pen);
        }
    }
}

/// Draws the lobe plot of `curves` (from [`super::lobe_curves`] with the
/// same `params`) as a `width`×`height` image.
pub fn lobe_png(
    curves: &[LobeCurve],
    params: &LobeParams,
    width: u32,
    height: u32,
) -> Result<Image> {
    let (mut img, ts) = blank_plot(width, height)?;
    let g = PlotGeometry::new(width, height, curves);
    let glyph = 8 * ts as i64;
    // Grid: half-circles at each step, radial lines every 30°.
    let circles = (g.full_scale / g.step).round() as u32;
    for k in 1..=circles {
        let r = g.radius * k as f32 / circles as f32;
        let n = (r * 0.5).ceil().max(12.0) as u32;
        let pen = Pen::dashed(GRID, 1, 3);
        for s in 0..n {
            if s % 2 == 1 {
                continue;
            }
            let a0 = -90.0 + 180.0 * s as f32 / n as f32;
            let a1 = -90.0 + 180.0 * (s + 1) as f32 / n as f32;
            line(&mut img, g.at(a0, r), g.at(a1, r), Pen { dash: 0, ..pen });
        }
        let label = num(g.step * k as f32);
        let [x, y] = g.at(90.0, r);
        let tw = text_width(&label, ts) as i64;
        let left = (x as i64 - tw / 2).min(width as i64 - tw - 2);
        draw_text(&mut img, left, y as i64 + 6, &label, ts, AXIS);
    }
    for a in [-60.0, -30.0, 30.0, 60.0] {
        line(
            &mut img,
            g.at(a, 0.0),
            g.at(a, g.radius),
            Pen::dashed(GRID, 1, 3),
        );
    }
    for a in [-60.0f32, -30.0, 0.0, 30.0, 60.0] {
        let label = format!("{}°", a as i32);
        let [x, y] = g.at(a, g.radius + 6.0 + glyph as f32);
        let tw = text_width(&label, ts) as f32;
        draw_text(
            &mut img,
            (x - tw / 2.0) as i64,
            y as i64 - glyph / 2,
            &label,
            ts,
            AXIS,
        );
    }
    // The surface and the normal.
    line(
        &mut img,
        [g.cx - g.radius - 8.0, g.cy],
        [g.cx + g.radius + 8.0, g.cy],
        Pen::solid(AXIS, 2),
    );
    arrow(
        &mut img,
        [g.cx, g.cy],
        g.at(0.0, g.radius * 0.25),
        7.0,
        Pen::solid(AXIS, 1),
    );
    let [nx, ny] = g.at(0.0, g.radius * 0.25);
    draw_text(
        &mut img,
        nx as i64 + 5,
        ny as i64 - glyph / 2,
        "N",
        ts,
        AXIS,
    );
    // The light arriving along −L, and the mirror direction.
    let inc = params.incidence;
    arrow(
        &mut img,
        g.at(-inc, g.radius),
        g.at(-inc, 6.0),
        9.0,
        Pen::solid(LIGHT, 2),
    );
    let [lx, ly] = g.at(-inc, g.radius + 10.0);
    draw_text(
        &mut img,
        lx as i64 - glyph / 2,
        ly as i64 - glyph / 2,
        "L",
        ts,
        LIGHT,
    );
    line(
        &mut img,
        [g.cx, g.cy],
        g.at(inc, g.radius),
        Pen::dashed(LIGHT, 1, 5),
    );
    let [rx, ry] = g.at(inc, g.radius + 10.0);
    draw_text(
        &mut img,
        rx as i64 - glyph / 2,
        ry as i64 - glyph / 2,
        "R",
        ts,
        LIGHT,
    );
    // The view direction being explained.
    if let Some(v) = params.view {
        line(
            &mut img,
            [g.cx, g.cy],
            g.at(v, g.radius),
            Pen::solid(VIEW, 2),
        );
        let [vx, vy] = g.at(v, g.radius + 10.0);
        draw_text(
            &mut img,
            vx as i64 - glyph / 2,
            vy as i64 - glyph / 2,
            "V",
            ts,
            VIEW,
        );
    }
    draw_curves(&mut img, curves, |p| g.to_pixel(p));
    // The title on the first line (top right), the legend below it.
    let title_scale = draw_title(&mut img, &title(params, curves, "°"), ts, MARGIN as i64);
    let scale = if width >= 480 { ts.max(2) } else { ts };
    let row = 8 * scale as i64 + 6;
    let top = MARGIN as i64 + 8 * title_scale as i64 + 8;
    for (k, c) in curves.iter().enumerate() {
        let y = top + k as i64 * row;
        let colour = c.colour();
        let mid = (y + 4 * scale as i64) as f32;
        line(
            &mut img,
            [MARGIN, mid],
            [MARGIN + 22.0, mid],
            Pen::solid(colour, 3),
        );
        draw_text(&mut img, MARGIN as i64 + 30, y, &c.label(), scale, colour);
    }
    Ok(img)
}

pub(super) fn hex(c: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

fn pt(p: [f32; 2]) -> String {
    format!("{:.2},{:.2}", p[0], p[1])
}

/// The lobe plot of `curves` as an SVG document of `width`×`height` units,
/// with the same geometry as [`lobe_png`].
pub fn lobe_svg(
    curves: &[LobeCurve],
    params: &LobeParams,
    width: u32,
    height: u32,
) -> Result<String> {
    check_plot_size(width, height)?;
    let g = PlotGeometry::new(width, height, curves);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="monospace" font-size="{}">"#,
        12 * label_scale(width, height)
    );
    let _ = writeln!(
        s,
        "<title>Lobe plot: {}</title>",
        title(params, curves, "°")
    );
    let _ = writeln!(
        s,
        r#"<rect x="0" y="0" width="{width}" height="{height}" fill="{}"/>"#,
        hex(BACKGROUND)
    );
    // Grid.
    let circles = (g.full_scale / g.step).round() as u32;
    let _ = writeln!(
        s,
        r#"<g class="grid" stroke="{}" fill="none" stroke-dasharray="3 3">"#,
        hex(GRID)
    );
    for k in 1..=circles {
        let r = g.radius * k as f32 / circles as f32;
        let (a, b) = (g.at(-90.0, r), g.at(90.0, r));
        let _ = writeln!(
            s,
            r#"<path d="M {} A {r:.2} {r:.2} 0 0 1 {}"/>"#,
            pt(a),
            pt(b)
        );
    }
    for a in [-60.0, -30.0, 30.0, 60.0] {
        let _ = writeln!(
            s,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}"/>"#,
            g.cx,
            g.cy,
            g.at(a, g.radius)[0],
            g.at(a, g.radius)[1]
        );
    }
    s.push_str("</g>\n");
    let _ = writeln!(
        s,
        r#"<g class="labels" fill="{}" text-anchor="middle">"#,
        hex(AXIS)
    );
    for k in 1..=circles {
        let r = g.radius * k as f32 / circles as f32;
        let _ = writeln!(
            s,
            r#"<text x="{:.2}" y="{:.2}">{}</text>"#,
            g.cx + r,
            g.cy + 16.0,
            num(g.step * k as f32)
        );
    }
    for a in [-60.0f32, -30.0, 0.0, 30.0, 60.0] {
        let [x, y] = g.at(a, g.radius + 12.0);
        let _ = writeln!(
            s,
            r#"<text x="{x:.2}" y="{:.2}">{}°</text>"#,
            y + 4.0,
            a as i32
        );
    }
    s.push_str("</g>\n");
    // Surface, normal, light, mirror direction.
    let _ = writeln!(
        s,
        r#"<line class="surface" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}" stroke-width="2"/>"#,
        g.cx - g.radius - 8.0,
        g.cy,
        g.cx + g.radius + 8.0,
        g.cy,
        hex(AXIS)
    );
    let n = g.at(0.0, g.radius * 0.25);
    let _ = writeln!(
        s,
        r#"<line class="normal" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}"/><text x="{:.2}" y="{:.2}" fill="{}">N</text>"#,
        g.cx,
        g.cy,
        n[0],
        n[1],
        hex(AXIS),
        n[0] + 5.0,
        n[1],
        hex(AXIS)
    );
    let inc = params.incidence;
    let (l0, l1) = (g.at(-inc, g.radius), g.at(-inc, 6.0));
    let _ = writeln!(
        s,
        r#"<line class="light" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}" stroke-width="2"/>"#,
        l0[0],
        l0[1],
        l1[0],
        l1[1],
        hex(LIGHT)
    );
    let ll = g.at(-inc, g.radius + 12.0);
    let _ = writeln!(
        s,
        r#"<text x="{:.2}" y="{:.2}" fill="{}" text-anchor="middle">L</text>"#,
        ll[0],
        ll[1],
        hex(LIGHT)
    );
    let m = g.at(inc, g.radius);
    let _ = writeln!(
        s,
        r#"<line class="mirror" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}" stroke-dasharray="5 5"/>"#,
        g.cx,
        g.cy,
        m[0],
        m[1],
        hex(LIGHT)
    );
    if let Some(v) = params.view {
        let (e, t) = (g.at(v, g.radius), g.at(v, g.radius + 12.0));
        let _ = writeln!(
            s,
            r#"<line class="view" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}" stroke-width="2"/><text x="{:.2}" y="{:.2}" fill="{}" text-anchor="middle">V</text>"#,
            g.cx,
            g.cy,
            e[0],
            e[1],
            hex(VIEW),
            t[0],
            t[1],
            hex(VIEW)
        );
    }
    // Curves.
    for c in curves {
        let points: Vec<String> = c.points.iter().map(|p| pt(g.to_pixel(p))).collect();
        let _ = writeln!(
            s,
            r#"<polyline class="lobe" data-model="{}" points="{}" fill="none" stroke="{}" stroke-width="2"/>"#,
            c.model.name(),
            points.join(" "),
            hex(c.colour())
        );
    }
    // Legend and title.
    let font = 16 * label_scale(width, height);
    for (k, c) in curves.iter().enumerate() {
        let y = MARGIN + 8.0 + k as f32 * (font as f32 + 4.0);
        let col = hex(c.colour());
        let _ = writeln!(
            s,
            r#"<line x1="{MARGIN}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="{col}" stroke-width="3"/><text x="{:.2}" y="{:.2}" fill="{col}" font-size="{font}">{}</text>"#,
            MARGIN + 22.0,
            MARGIN + 30.0,
            y + 5.0,
            c.label()
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.2}" y="{:.2}" fill="{}" text-anchor="end">{}</text>"#,
        width as f32 - MARGIN,
        MARGIN + 8.0,
        hex(TEXT),
        title(params, curves, "°")
    );
    s.push_str("</svg>\n");
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_scales() {
        assert_eq!(nice_scale(1.0), (0.25, 1.0));
        assert_eq!(nice_scale(0.0), (0.25, 1.0));
        let (s, f) = nice_scale(0.707);
        assert!((s - 0.2).abs() < 1e-6 && (f - 0.8).abs() < 1e-6, "{s} {f}");
        let (s, f) = nice_scale(1.3);
        assert!((s - 0.5).abs() < 1e-6 && (f - 1.5).abs() < 1e-6, "{s} {f}");
    }
}
