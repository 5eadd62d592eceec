//! Small raster drawing helpers on [`Image`]: rectangles, lines, circles and
//! arrows, clipped to the image (anything outside is simply not drawn).

use crate::picture::Image;

/// Sets pixel (x, y) if it lies in the image.
#[inline]
pub fn plot(img: &mut Image, x: i64, y: i64, c: [u8; 3]) {
    if x >= 0 && y >= 0 && (x as u64) < img.width as u64 && (y as u64) < img.height as u64 {
        img.set_pixel(x as u32, y as u32, c);
    }
}

/// Fills the rectangle with top-left (x, y) and the given size.
pub fn fill_rect(img: &mut Image, x: i64, y: i64, w: i64, h: i64, c: [u8; 3]) {
    let x0 = x.max(0);
    let y0 = y.max(0);
    let x1 = (x + w).min(img.width as i64);
    let y1 = (y + h).min(img.height as i64);
    for yy in y0..y1 {
        for xx in x0..x1 {
            img.set_pixel(xx as u32, yy as u32, c);
        }
    }
}

/// A square brush of side `width` centred on (x, y).
fn brush(img: &mut Image, x: i64, y: i64, width: u32, c: [u8; 3]) {
    let w = width.max(1) as i64;
    let o = (w - 1) / 2;
    for dy in 0..w {
        for dx in 0..w {
            plot(img, x - o + dx, y - o + dy, c);
        }
    }
}

/// How lines are drawn: colour, width of the square brush in pixels, and
/// dash length (0: solid; otherwise dashes of that many pixels separated by
/// gaps of the same length).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pen {
    /// Colour.
    pub colour: [u8; 3],
    /// Brush width in pixels.
    pub width: u32,
    /// Dash length in pixels, 0 for a solid line.
    pub dash: u32,
}

impl Pen {
    /// A solid pen.
    pub const fn solid(colour: [u8; 3], width: u32) -> Pen {
        Pen {
            colour,
            width,
            dash: 0,
        }
    }

    /// A dashed pen.
    pub const fn dashed(colour: [u8; 3], width: u32, dash: u32) -> Pen {
        Pen {
            colour,
            width,
            dash,
        }
    }
}

/// Draws the line from `a` to `b` (continuous pixel coordinates).
pub fn line(img: &mut Image, a: [f32; 2], b: [f32; 2], pen: Pen) {
    let ([x0, y0], [x1, y1]) = (a, b);
    if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
        return;
    }
    // Clip generously to keep the step count bounded for far-away ends.
    let limit = 4.0 * (img.width.max(img.height) as f32 + 16.0);
    let Some((x0, y0, x1, y1)) = clip_segment(x0, y0, x1, y1, -limit, limit) else {
        return;
    };
    let (dx, dy) = (x1 - x0, y1 - y0);
    let steps = dx.abs().max(dy.abs()).ceil().max(1.0) as i64;
    for s in 0..=steps {
        if pen.dash > 0 && (s / pen.dash as i64) % 2 == 1 {
            continue;
        }
        let t = s as f32 / steps as f32;
        let x = (x0 + dx * t).floor() as i64;
        let y = (y0 + dy * t).floor() as i64;
        brush(img, x, y, pen.width, pen.colour);
    }
}

/// Clips a segment to the square [lo, hi]² (Liang–Barsky).
fn clip_segment(
    x0: f32,
    y0: f32,
    x1: f32,
    y1: f32,
    lo: f32,
    hi: f32,
) -> Option<(f32, f32, f32, f32)> {
    let (dx, dy) = (x1 - x0, y1 - y0);
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for (p, q) in [(-dx, x0 - lo), (dx, hi - x0), (-dy, y0 - lo), (dy, hi - y0)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some((x0 + dx * t0, y0 + dy * t0, x0 + dx * t1, y0 + dy * t1))
}

/// Draws an arrow from `a` to `b` with a head of `head` pixels.
pub fn arrow(img: &mut Image, a: [f32; 2], b: [f32; 2], head: f32, pen: Pen) {
    line(img, a, b, pen);
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = (dx * dx + dy * dy).sqrt();
    if len < 3.0 || !len.is_finite() {
        return;
    }
    let (ux, uy) = (dx / len, dy / len);
    let h = head.min(len * 0.5);
    let solid = Pen { dash: 0, ..pen };
    for side in [-1.0f32, 1.0] {
        // 25° either side of the shaft.
        let (s, co) = (0.4226 * side, 0.9063);
        let bx = -(ux * co - uy * s);
        let by = -(uy * co + ux * s);
        line(img, b, [b[0] + bx * h, b[1] + by * h], solid);
    }
}

/// Draws a circle outline of radius `r` centred on (cx, cy).
pub fn circle(img: &mut Image, cx: f32, cy: f32, r: f32, width: u32, c: [u8; 3]) {
    if !(cx.is_finite() && cy.is_finite() && r.is_finite()) || r <= 0.0 {
        return;
    }
    let steps = ((r * 8.0).ceil() as usize).clamp(16, 100_000);
    for s in 0..steps {
        let a = s as f32 / steps as f32 * std::f32::consts::TAU;
        brush(
            img,
            (cx + r * a.cos()).floor() as i64,
            (cy + r * a.sin()).floor() as i64,
            width,
            c,
        );
    }
}

/// Fills a disc of radius `r` centred on (cx, cy).
pub fn disc(img: &mut Image, cx: f32, cy: f32, r: f32, c: [u8; 3]) {
    if !(cx.is_finite() && cy.is_finite() && r.is_finite()) || r <= 0.0 {
        return;
    }
    let (x0, x1) = ((cx - r).floor() as i64, (cx + r).ceil() as i64);
    let (y0, y1) = ((cy - r).floor() as i64, (cy + r).ceil() as i64);
    for y in y0..=y1 {
        for x in x0..=x1 {
            let (dx, dy) = (x as f32 + 0.5 - cx, y as f32 + 0.5 - cy);
            if dx * dx + dy * dy <= r * r {
                plot(img, x, y, c);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drawing_is_clipped_not_panicking() {
        let mut img = Image::new(10, 10);
        line(
            &mut img,
            [-100.0, -100.0],
            [1e9, 5.0],
            Pen::solid([255, 0, 0], 3),
        );
        circle(&mut img, 5.0, 5.0, 1e4, 1, [0, 255, 0]);
        disc(&mut img, -5.0, 5.0, 7.0, [0, 0, 255]);
        fill_rect(&mut img, -3, -3, 100, 2, [9, 9, 9]);
        arrow(
            &mut img,
            [f32::NAN, 0.0],
            [1.0, 1.0],
            4.0,
            Pen::solid([1, 1, 1], 1),
        );
        assert_eq!(img.pixel(0, 5), [0, 0, 255]);
    }

    #[test]
    fn horizontal_line_covers_its_pixels() {
        let mut img = Image::new(10, 3);
        line(
            &mut img,
            [1.5, 1.5],
            [8.5, 1.5],
            Pen::solid([255, 255, 255], 1),
        );
        for x in 1..=8 {
            assert_eq!(img.pixel(x, 1), [255, 255, 255]);
        }
        assert_eq!(img.pixel(0, 1), [0, 0, 0]);
        assert_eq!(img.pixel(9, 1), [0, 0, 0]);
    }
}
