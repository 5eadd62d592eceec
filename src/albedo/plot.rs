//! Drawing albedo curves: ρ against the incidence θi from 0° to 90°, the
//! ρ = 1 line of a surface that keeps every bit of light, and a legend;
//! as a PNG through [`Image`] and as an SVG with the same geometry.

use std::fmt::Write;

use super::AlbedoCurve;
use crate::draw::{fill_rect, line, Pen};
use crate::error::Result;
use crate::lighting::models::num;
use crate::lobe::{check_plot_size, model_colour, nice_scale};
use crate::render::Image;
use crate::text::{draw_text, text_width};

const BACKGROUND: [u8; 3] = [18, 18, 26];
const GRID: [u8; 3] = [70, 70, 86];
const AXIS: [u8; 3] = [170, 170, 185];
const ONE: [u8; 3] = [255, 214, 60];

/// Where the plot area lies and how values map to it.
struct Frame {
    left: f32,
    right: f32,
    top: f32,
    bottom: f32,
    full_scale: f32,
    step: f32,
    /// Text scale: 1 below 480 pixels of width, 2 from there.
    text: u32,
    /// Where each curve's legend entry starts.
    legend: Vec<[f32; 2]>,
}

/// The largest albedo the plot shows: curves above it leave the plot at
/// its top edge.
const CEILING: f32 = 3.0;

/// Legend entries flow left to right in rows: (x, y) of each, and the
/// height they take.
fn legend(curves: &[AlbedoCurve], left: f32, right: f32, scale: u32) -> (Vec<[f32; 2]>, f32) {
    let row = 8.0 * scale as f32 + 6.0;
    let (mut x, mut y) = (left, 12.0);
    let mut out = Vec::new();
    for c in curves {
        let w = 30.0 + text_width(c.model.title(), scale) as f32 + 16.0;
        if x > left && x + w > right {
            x = left;
            y += row;
        }
        out.push([x, y]);
        x += w;
    }
    (out, y + row)
}

impl Frame {
    fn new(width: u32, height: u32, curves: &[AlbedoCurve]) -> Frame {
        let text = if width >= 480 { 2 } else { 1 };
        let glyph = 8.0 * text as f32;
        let max = curves
            .iter()
            .map(AlbedoCurve::max)
            .fold(1.0f32, f32::max)
            .min(CEILING);
        let (step, full_scale) = nice_scale(max * 1.05);
        let (left, right) = (12.0 + 5.0 * glyph, width as f32 - 12.0);
        let (legend, legend_bottom) = legend(curves, left, right, text);
        Frame {
            left,
            right,
            top: legend_bottom + 8.0,
            bottom: height as f32 - 20.0 - 2.0 * glyph,
            full_scale,
            step,
            text,
            legend,
        }
    }

    fn x(&self, degrees: f32) -> f32 {
        self.left + (self.right - self.left) * degrees / 90.0
    }

    fn y(&self, albedo: f32) -> f32 {
        self.bottom - (self.bottom - self.top) * albedo.min(self.full_scale) / self.full_scale
    }

    fn steps(&self) -> u32 {
        (self.full_scale / self.step).round() as u32
    }
}

/// The plot of `curves` as a `width`×`height` image.
pub fn albedo_png(curves: &[AlbedoCurve], width: u32, height: u32) -> Result<Image> {
    check_plot_size(width, height)?;
    let f = Frame::new(width, height, curves);
    let mut img = Image::new(width, height);
    fill_rect(&mut img, 0, 0, width as i64, height as i64, BACKGROUND);
    let glyph = 8 * f.text as i64;
    for k in 0..=f.steps() {
        let v = f.step * k as f32;
        let y = f.y(v);
        line(&mut img, [f.left, y], [f.right, y], Pen::dashed(GRID, 1, 3));
        let label = num(v);
        let tw = text_width(&label, f.text) as i64;
        draw_text(
            &mut img,
            f.left as i64 - 6 - tw,
            y as i64 - glyph / 2,
            &label,
            f.text,
            AXIS,
        );
    }
    for d in (0..=90).step_by(15) {
        let x = f.x(d as f32);
        line(&mut img, [x, f.top], [x, f.bottom], Pen::dashed(GRID, 1, 3));
        let label = format!("{d}°");
        let tw = text_width(&label, f.text) as i64;
        draw_text(
            &mut img,
            x as i64 - tw / 2,
            f.bottom as i64 + 6,
            &label,
            f.text,
            AXIS,
        );
    }
    let caption = "incidence θi";
    let tw = text_width(caption, f.text) as i64;
    draw_text(
        &mut img,
        ((f.left + f.right) / 2.0) as i64 - tw / 2,
        f.bottom as i64 + 10 + glyph,
        caption,
        f.text,
        AXIS,
    );
    line(
        &mut img,
        [f.left, f.y(1.0)],
        [f.right, f.y(1.0)],
        Pen::dashed(ONE, 2, 6),
    );
    draw_text(
        &mut img,
        f.right as i64 - 8 * glyph,
        f.y(1.0) as i64 - glyph - 4,
        "ρ = 1",
        f.text,
        ONE,
    );
    for c in curves {
        let pen = Pen::solid(model_colour(c.model), 2);
        for w in c.points.windows(2) {
            line(
                &mut img,
                [f.x(w[0].incidence as f32), f.y(w[0].albedo)],
                [f.x(w[1].incidence as f32), f.y(w[1].albedo)],
                pen,
            );
        }
    }
    for (c, &[x, y]) in curves.iter().zip(&f.legend) {
        let colour = model_colour(c.model);
        let mid = y + glyph as f32 / 2.0;
        line(&mut img, [x, mid], [x + 22.0, mid], Pen::solid(colour, 3));
        draw_text(
            &mut img,
            x as i64 + 30,
            y as i64,
            c.model.title(),
            f.text,
            colour,
        );
    }
    Ok(img)
}

fn hex(c: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// The plot of `curves` as SVG text.
pub fn albedo_svg(curves: &[AlbedoCurve], width: u32, height: u32) -> Result<String> {
    check_plot_size(width, height)?;
    let f = Frame::new(width, height, curves);
    let font = 12 * f.text;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="monospace" font-size="{font}">"#
    );
    let names: Vec<&str> = curves.iter().map(|c| c.model.title()).collect();
    let _ = writeln!(s, "<title>Directional albedo: {}</title>", names.join(", "));
    let _ = writeln!(
        s,
        r#"<rect width="{width}" height="{height}" fill="{}"/>"#,
        hex(BACKGROUND)
    );
    let _ = writeln!(
        s,
        r#"<g class="grid" stroke="{}" stroke-dasharray="3 3">"#,
        hex(GRID)
    );
    for k in 0..=f.steps() {
        let y = f.y(f.step * k as f32);
        let _ = writeln!(
            s,
            r#"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}"/>"#,
            f.left, f.right
        );
    }
    for d in (0..=90).step_by(15) {
        let x = f.x(d as f32);
        let _ = writeln!(
            s,
            r#"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{:.1}"/>"#,
            f.top, f.bottom
        );
    }
    let _ = writeln!(s, "</g>\n<g fill=\"{}\">", hex(AXIS));
    for k in 0..=f.steps() {
        let v = f.step * k as f32;
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="end" dominant-baseline="middle">{}</text>"#,
            f.left - 6.0,
            f.y(v),
            num(v)
        );
    }
    for d in (0..=90).step_by(15) {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" dominant-baseline="hanging">{d}°</text>"#,
            f.x(d as f32),
            f.bottom + 6.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle" dominant-baseline="hanging">incidence θi</text></g>"#,
        (f.left + f.right) / 2.0,
        f.bottom + 10.0 + font as f32
    );
    let y1 = f.y(1.0);
    let _ = writeln!(
        s,
        r#"<line class="one" x1="{:.1}" y1="{y1:.1}" x2="{:.1}" y2="{y1:.1}" stroke="{c}" stroke-width="2" stroke-dasharray="6 6"/><text x="{:.1}" y="{:.1}" fill="{c}" text-anchor="end">ρ = 1</text>"#,
        f.left,
        f.right,
        f.right,
        y1 - 6.0,
        c = hex(ONE)
    );
    for (c, &[x, y]) in curves.iter().zip(&f.legend) {
        let colour = hex(model_colour(c.model));
        let points: Vec<String> = c
            .points
            .iter()
            .map(|p| format!("{:.2},{:.2}", f.x(p.incidence as f32), f.y(p.albedo)))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline class="curve" data-model="{}" fill="none" stroke="{colour}" stroke-width="2" points="{}"/>"#,
            c.model.name(),
            points.join(" ")
        );
        let _ = writeln!(
            s,
            r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{colour}" stroke-width="3"/><text x="{:.1}" y="{:.1}" fill="{colour}" dominant-baseline="middle">{}</text>"#,
            x,
            y + font as f32 / 2.0,
            x + 22.0,
            y + font as f32 / 2.0,
            x + 30.0,
            y + font as f32 / 2.0,
            c.model.title()
        );
    }
    s.push_str("</svg>\n");
    Ok(s)
}
