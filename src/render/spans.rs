//! A triangle's spans: the run of covered pixels of each row of a band,
//! found exactly from its integer edge functions.

use super::setup::{RasterTriangle, HALF, SUB_BITS};

/// Rows whose runs of covered pixels [`draw_into_band`] finds in one go.
pub(super) const SPAN_ROWS: usize = 32;

/// A triangle's three edge functions at a pixel centre and their steps.
pub(super) struct Edges {
    /// E_k at the pixel centre the edges were set up at.
    pub e_row: [i64; 3],
    /// E_k's change one pixel to the right.
    pub step_x: [i64; 3],
    /// E_k's change one pixel down.
    pub step_y: [i64; 3],
}

impl Edges {
    /// The rows `y_start..=y_end` of the band `y0..y0 + rows` that `tri`'s
    /// bounding box covers, and its edges at (min_x, y_start); `None` when
    /// it misses the band.
    #[inline(always)]
    pub(super) fn in_band(tri: &RasterTriangle, y0: u32, rows: u32) -> Option<(u32, u32, Edges)> {
        let y_start = tri.min_y.max(y0);
        let y_end = tri.max_y.min(y0 + rows - 1);
        (y_start <= y_end).then(|| (y_start, y_end, Edges::at(tri, tri.min_x, y_start)))
    }

    /// The edge functions of `tri` at the centre of pixel (x, y). Edge k runs
    /// from vertex k to vertex k+1: E(p) = dx·(p.y − a.y) − dy·(p.x − a.x),
    /// biased by the top-left rule (docs/MODELS.md#camera): a pixel centre exactly on an
    /// edge is inside only if the edge is a left edge (dy < 0) or a top edge
    /// (dy = 0, dx > 0).
    #[inline(always)]
    pub(super) fn at(tri: &RasterTriangle, x: u32, y: u32) -> Edges {
        let mut e = Edges {
            e_row: [0; 3],
            step_x: [0; 3],
            step_y: [0; 3],
        };
        let px0 = ((x as i64) << SUB_BITS) + HALF;
        let py0 = ((y as i64) << SUB_BITS) + HALF;
        for k in 0..3 {
            let (ax, ay) = (tri.fx[k], tri.fy[k]);
            let (bx, by) = (tri.fx[(k + 1) % 3], tri.fy[(k + 1) % 3]);
            let (dx, dy) = (bx - ax, by - ay);
            let bias = if dy < 0 || (dy == 0 && dx > 0) { 0 } else { -1 };
            e.e_row[k] = dx * (py0 - ay) - dy * (px0 - ax) + bias;
            e.step_x[k] = -dy << SUB_BITS;
            e.step_y[k] = dx << SUB_BITS;
        }
        e
    }
}

/// The run of pixels [lo, hi] of a row inside all three edges: the x in
/// `x_start..=x_end` with `e[k] + step[k]·(x − x_start) ≥ 0` for every k,
/// where `e[k]` is edge k at pixel `x_start`. Empty when lo > hi.
/// `inv[k]` is 1/|step[k]| ([`span_reciprocals`]).
#[cfg_attr(not(test), allow(dead_code))] // the definition SpanWalker is tested against
#[inline(always)]
pub(super) fn row_span(
    e: &[i64; 3],
    step: &[i64; 3],
    inv: &[f64; 3],
    x_start: u32,
    x_end: u32,
) -> (u32, u32) {
    let (mut lo, mut hi) = (0i64, (x_end - x_start) as i64);
    for k in 0..3 {
        let (e, s) = (e[k], step[k]);
        if s > 0 {
            // t ≥ −e / s: the smallest such integer is ceil(−e / s) = −floor(e / s).
            lo = lo.max(-floor_div(e, s, inv[k]));
        } else if s < 0 {
            // t ≤ e / −s.
            hi = hi.min(floor_div(e, -s, inv[k]));
        } else if e < 0 {
            return (1, 0);
        }
    }
    if lo > hi {
        return (1, 0);
    }
    (x_start + lo as u32, x_start + hi as u32)
}

/// [`row_span`] row after row without a division: for each edge with a
/// step along the row, the quotient q = ⌊e / |step|⌋ that bounds the run and
/// its remainder, advanced by the row step's own quotient and remainder
/// (exact integers, as a line-drawing loop steps); for an edge without one,
/// its value e itself, which must not be negative.
pub(super) struct SpanWalker {
    /// Which bound each edge gives.
    side: [Side; 3],
    /// ⌊e / d⌋ for the current row (e for a [`Side::Flat`] edge).
    q: [i64; 3],
    /// e − q·d, in 0..d (0 for a flat edge).
    r: [i64; 3],
    /// ⌊step_y / d⌋ (step_y for a flat edge).
    dq: [i64; 3],
    /// step_y − dq·d, in 0..d (0 for a flat edge).
    dr: [i64; 3],
    /// d = |step_x| (`i64::MAX` for a flat edge: its remainder never carries).
    d: [i64; 3],
}

/// What an edge bounds in each row, by the sign of its step along the row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    /// step > 0: the run's first pixel.
    Left,
    /// step < 0: the run's last pixel.
    Right,
    /// step = 0: the whole row, in or out.
    Flat,
}

impl SpanWalker {
    /// The walker at the first row, whose edge values are `e`.
    #[inline(always)]
    pub(super) fn new(e: &[i64; 3], step_x: &[i64; 3], step_y: &[i64; 3]) -> SpanWalker {
        let inv = span_reciprocals(step_x);
        let mut w = SpanWalker {
            side: [Side::Flat; 3],
            q: *e,
            r: [0; 3],
            dq: *step_y,
            dr: [0; 3],
            d: [i64::MAX; 3],
        };
        for k in 0..3 {
            if step_x[k] != 0 {
                let d = step_x[k].abs();
                w.side[k] = if step_x[k] > 0 {
                    Side::Left
                } else {
                    Side::Right
                };
                w.d[k] = d;
                w.q[k] = floor_div(e[k], d, inv[k]);
                w.r[k] = e[k] - w.q[k] * d;
                w.dq[k] = floor_div(step_y[k], d, inv[k]);
                w.dr[k] = step_y[k] - w.dq[k] * d;
            }
        }
        w
    }

    /// The runs of the next `spans.len()` rows from the current one (as
    /// [`row_span`], but as offsets from the row's first pixel `x_start`,
    /// in `0..=len`, and empty when lo > hi); then the walker is at the
    /// row after them. Edge by edge, each over all the rows: a loop holds
    /// one edge's state, in registers.
    #[inline(always)]
    pub(super) fn rows(&mut self, len: i64, spans: &mut [(i64, i64)]) {
        spans.fill((0, len));
        for k in 0..3 {
            let (mut q, mut r) = (self.q[k], self.r[k]);
            let (dq, dr, d) = (self.dq[k], self.dr[k], self.d[k]);
            // One row down: r + dr carries into q when it reaches d. (A
            // select, not a multiply by the carry: r's chain from row to
            // row stays three single-cycle steps.)
            macro_rules! step {
                () => {{
                    r += dr;
                    let over = r - d;
                    let carry = over >= 0;
                    r = if carry { over } else { r };
                    q += dq + carry as i64;
                }};
            }
            match self.side[k] {
                // t ≥ −e / s: the smallest such integer is −⌊e / s⌋.
                Side::Left => {
                    for span in spans.iter_mut() {
                        span.0 = span.0.max(-q);
                        step!();
                    }
                }
                // t ≤ e / −s: ⌊e / −s⌋.
                Side::Right => {
                    for span in spans.iter_mut() {
                        span.1 = span.1.min(q);
                        step!();
                    }
                }
                // Out where e < 0: hi = −1 lies below every lo.
                Side::Flat => {
                    for span in spans.iter_mut() {
                        if q < 0 {
                            span.1 = -1;
                        }
                        q += dq;
                    }
                }
            }
            self.q[k] = q;
            self.r[k] = r;
        }
    }
}

/// 1/|step[k]| for [`row_span`] (0 where a step is 0).
#[inline(always)]
pub(super) fn span_reciprocals(step: &[i64; 3]) -> [f64; 3] {
    let r = |s: i64| {
        if s != 0 {
            1.0 / s.unsigned_abs() as f64
        } else {
            0.0
        }
    };
    [r(step[0]), r(step[1]), r(step[2])]
}

/// ⌊e / s⌋ for s > 0, exactly, with `inv` = 1/s: the quotient estimated in
/// f64 (a multiply instead of a 64-bit division) and then corrected in
/// integers. Edge values stay far below 2^53, so the estimate is within 1
/// of the true quotient and one correction step makes it exact.
#[inline(always)]
pub(super) fn floor_div(e: i64, s: i64, inv: f64) -> i64 {
    let a = e as f64 * inv;
    let mut q = a as i64;
    if q as f64 > a {
        q -= 1;
    }
    // The largest q with q·s ≤ e.
    if q * s > e {
        q -= 1;
    } else if (q + 1) * s <= e {
        q += 1;
    }
    q
}
