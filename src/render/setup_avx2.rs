//! Triangle setup eight triangles at a time, on AVX2.
//!
//! [`set_up_groups`] does for eight triangles at once what
//! [`setup_triangle`](super::setup::setup_triangle) does for one, with the
//! same operations in the same order in every lane: each IEEE operation is
//! exactly rounded and Rust fuses no multiply-adds, so the triangles it
//! leaves are the same bits. In lanes:
//! - the tests against the view frustum and the clipping planes
//!   (docs/MODELS.md#camera);
//! - for a triangle inside every clipping plane (nearly all of them): 1/w,
//!   the pixel positions, their snap to 1/256 of a pixel, the screen area
//!   and the planes of 1/w and of the barycentrics — twelve divisions a
//!   triangle, most of the scalar setup's time.
//!
//! Then one triangle at a time, in drawing order: the back-face test and
//! the bounding box in integers ([`front_face_box`]), and the push. A
//! triangle that crosses a clipping plane is clipped and set up as before
//! ([`setup_clipped`]).
//!
//! The snap converts in 32-bit integers (AVX2 has no conversion to 64): a
//! triangle inside the clipping planes has |ndc| ≤ 2 (the guard band), so
//! its pixel coordinates are within 1.5 · 8192 · 256 < 2^22 of the image
//! and the conversion is the scalar `as i64`'s.

use core::arch::x86_64::*;
use core::mem::{offset_of, size_of};

use glam::Vec3;

use super::camera::NEAR;
use super::clip::{ClipVertex, GUARD};
use super::prepare::Triangle;
use super::setup::{
    drawable_area, front_face_box, setup_clipped, vertices_of, RasterTriangle, SUB,
};

/// Triangles set up together.
const LANES: usize = 8;
// A ClipVertex (`repr(C)`) begins with x, y, w and one more f32: the
// four its first 16 bytes hold, which `pair` loads.
const _: () = assert!(
    offset_of!(ClipVertex, x) == 0
        && offset_of!(ClipVertex, y) == 4
        && offset_of!(ClipVertex, w) == 8
        && size_of::<ClipVertex>() >= 16
);

/// Sets up `tris`, triangles `first..` of the frame whose clip-space
/// vertices are `clip`, eight at a time, appending their drawn triangles to
/// `out` in order, as [`setup_triangle`](super::setup::setup_triangle)
/// would. Returns how many it set up: all but the last `tris.len() % 8`,
/// which are the caller's.
#[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt")]
pub(super) fn set_up_groups(
    tris: &[Triangle],
    first: usize,
    clip: &[ClipVertex],
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) -> usize {
    let groups = tris.chunks_exact(LANES);
    let done = tris.len() - groups.remainder().len();
    for (g, group) in groups.enumerate() {
        let group: &[Triangle; LANES] = group.try_into().expect("chunks_exact gives 8");
        set_up_group(group, first + g * LANES, clip, width, height, out);
    }
    done
}

/// [`set_up_groups`] for one group of eight triangles.
#[target_feature(enable = "avx2,bmi1,bmi2,lzcnt,popcnt")]
#[inline]
fn set_up_group(
    group: &[Triangle; LANES],
    first: usize,
    clip: &[ClipVertex],
    width: u32,
    height: u32,
    out: &mut Vec<RasterTriangle>,
) {
    // Each lane's vertices: x, y, w (and the first barycentric) of vertex
    // k of triangle i in one load each, transposed to one register per
    // coordinate and vertex (x[k] holds the x of vertex k of all eight).
    let zero = _mm256_setzero_ps();
    let (mut x, mut y, mut w) = ([zero; 3], [zero; 3], [zero; 3]);
    for k in 0..3 {
        let v: [&ClipVertex; LANES] = core::array::from_fn(|i| &clip[group[i].v[k] as usize]);
        let (r0, r1) = (pair(v[0], v[4]), pair(v[1], v[5]));
        let (r2, r3) = (pair(v[2], v[6]), pair(v[3], v[7]));
        let (t0, t1) = (_mm256_unpacklo_ps(r0, r1), _mm256_unpacklo_ps(r2, r3));
        let t2 = _mm256_unpackhi_ps(r0, r1);
        let t3 = _mm256_unpackhi_ps(r2, r3);
        x[k] = _mm256_shuffle_ps::<0x44>(t0, t1);
        y[k] = _mm256_shuffle_ps::<0xEE>(t0, t1);
        w[k] = _mm256_shuffle_ps::<0x44>(t2, t3);
    }

    let near = _mm256_set1_ps(NEAR);
    let guard = _mm256_set1_ps(GUARD);
    // outside_frustum: all three vertices beyond one plane of the frustum.
    let neg_w = [neg(w[0]), neg(w[1]), neg(w[2])];
    let near3 = [near; 3];
    let outside = _mm256_or_ps(
        _mm256_or_ps(
            all3::<_CMP_LT_OQ>(w, near3),
            _mm256_or_ps(all3::<_CMP_GT_OQ>(x, w), all3::<_CMP_LT_OQ>(x, neg_w)),
        ),
        _mm256_or_ps(all3::<_CMP_GT_OQ>(y, w), all3::<_CMP_LT_OQ>(y, neg_w)),
    );
    // inside_all: every vertex on the inner side of every clipping plane.
    let mut inside = _mm256_cmp_ps::<_CMP_EQ_OQ>(zero, zero);
    for k in 0..3 {
        let gw = _mm256_mul_ps(guard, w[k]);
        let distances = [
            _mm256_sub_ps(w[k], near),
            _mm256_sub_ps(gw, x[k]),
            _mm256_add_ps(gw, x[k]),
            _mm256_sub_ps(gw, y[k]),
            _mm256_add_ps(gw, y[k]),
        ];
        for d in distances {
            inside = _mm256_and_ps(inside, _mm256_cmp_ps::<_CMP_GE_OQ>(d, zero));
        }
    }
    let outside = _mm256_movemask_ps(outside) as u32;
    let inside = _mm256_movemask_ps(inside) as u32 & !outside;

    // setup_piece's arithmetic, in every lane (only `inside` lanes are used).
    let (mut fx, mut fy) = ([[0i32; LANES]; 3], [[0i32; LANES]; 3]);
    let mut area = [0.0f32; LANES];
    let mut depth = [[0.0f32; LANES]; 3];
    let mut bary = [[[0.0f32; LANES]; 3]; 3];
    if inside != 0 {
        let one = _mm256_set1_ps(1.0);
        let half = _mm256_set1_ps(0.5);
        let (wf, hf) = (_mm256_set1_ps(width as f32), _mm256_set1_ps(height as f32));
        let (mut inv_w, mut sx, mut sy) = ([zero; 3], [zero; 3], [zero; 3]);
        for k in 0..3 {
            inv_w[k] = _mm256_div_ps(one, w[k]);
            // Pixel coordinates (docs/MODELS.md#camera): column
            // (ndc.x + 1)/2·W, row (1 − ndc.y)/2·H.
            let ndc_x = _mm256_mul_ps(x[k], inv_w[k]);
            sx[k] = _mm256_mul_ps(_mm256_mul_ps(_mm256_add_ps(ndc_x, one), half), wf);
            let ndc_y = _mm256_mul_ps(y[k], inv_w[k]);
            sy[k] = _mm256_mul_ps(_mm256_mul_ps(_mm256_sub_ps(one, ndc_y), half), hf);
            store_i32(&mut fx[k], snap(sx[k]));
            store_i32(&mut fy[k], snap(sy[k]));
        }
        // The order front_face_box leaves the vertices in: 1 and 2 swapped.
        let sx = [sx[0], sx[2], sx[1]];
        let sy = [sy[0], sy[2], sy[1]];
        let inv_w = [inv_w[0], inv_w[2], inv_w[1]];
        // weight[m][j]: vertex m's barycentric j (X, Y, Z before the swap)
        // times its 1/w.
        let unit = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]];
        let mut weight = [[zero; 3]; 3];
        for m in 0..3 {
            for j in 0..3 {
                weight[m][j] = _mm256_mul_ps(_mm256_set1_ps(unit[m][j]), inv_w[m]);
            }
        }
        let area_f = _mm256_sub_ps(
            _mm256_mul_ps(_mm256_sub_ps(sx[1], sx[0]), _mm256_sub_ps(sy[2], sy[0])),
            _mm256_mul_ps(_mm256_sub_ps(sy[1], sy[0]), _mm256_sub_ps(sx[2], sx[0])),
        );
        // λ_k = (−ey, ex, ey·sx_i − ex·sy_i) / area, (ex, ey) = s_j − s_i.
        let mut lambda = [[zero; 3]; 3];
        for (k, lambda) in lambda.iter_mut().enumerate() {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            let ex = _mm256_sub_ps(sx[j], sx[i]);
            let ey = _mm256_sub_ps(sy[j], sy[i]);
            let c = _mm256_sub_ps(_mm256_mul_ps(ey, sx[i]), _mm256_mul_ps(ex, sy[i]));
            *lambda = [
                _mm256_div_ps(neg(ey), area_f),
                _mm256_div_ps(ex, area_f),
                _mm256_div_ps(c, area_f),
            ];
        }
        store_f32(&mut area, area_f);
        for c in 0..3 {
            store_f32(&mut depth[c], weighted(&lambda, c, inv_w));
            for j in 0..3 {
                let f = [weight[0][j], weight[1][j], weight[2][j]];
                store_f32(&mut bary[j][c], weighted(&lambda, c, f));
            }
        }
    }

    for (i, tri) in group.iter().enumerate() {
        let bit = 1 << i;
        let triangle = (first + i) as u32;
        if outside & bit != 0 {
            continue;
        }
        if inside & bit == 0 {
            setup_clipped(&vertices_of(tri, clip), triangle, width, height, out);
            continue;
        }
        let snapped = |f: &[[i32; LANES]; 3]| [0, 1, 2].map(|k| f[k][i] as i64);
        let Some((fx, fy, [min_x, max_x, min_y, max_y])) =
            front_face_box(snapped(&fx), snapped(&fy), width, height)
        else {
            continue;
        };
        if !drawable_area(area[i]) {
            continue;
        }
        let plane = |j: usize| Vec3::new(bary[j][0][i], bary[j][1][i], bary[j][2][i]);
        out.push(RasterTriangle {
            fx,
            fy,
            min_x,
            max_x,
            min_y,
            max_y,
            depth: [depth[0][i], depth[1][i], depth[2][i]],
            bary: [plane(0), plane(1), plane(2)],
            triangle,
        });
    }
}

/// The first four floats of `a` (x, y, w, …) in the low half and those of
/// `b` in the high half.
#[target_feature(enable = "avx2")]
#[inline]
fn pair(a: &ClipVertex, b: &ClipVertex) -> __m256 {
    let (a, b) = (a as *const ClipVertex, b as *const ClipVertex);
    // SAFETY: each ClipVertex holds at least 16 bytes of f32 (asserted above).
    unsafe { _mm256_loadu2_m128(b.cast(), a.cast()) }
}

/// Σ_k λ_k[c] · f_k, summed left to right as `Vec3`'s `+` does.
#[target_feature(enable = "avx2")]
#[inline]
fn weighted(lambda: &[[__m256; 3]; 3], c: usize, f: [__m256; 3]) -> __m256 {
    _mm256_add_ps(
        _mm256_add_ps(
            _mm256_mul_ps(lambda[0][c], f[0]),
            _mm256_mul_ps(lambda[1][c], f[1]),
        ),
        _mm256_mul_ps(lambda[2][c], f[2]),
    )
}

/// Whether `CMP` holds for all three vertices: `a[k] CMP b[k]` for each k.
#[target_feature(enable = "avx2")]
#[inline]
fn all3<const CMP: i32>(a: [__m256; 3], b: [__m256; 3]) -> __m256 {
    _mm256_and_ps(
        _mm256_and_ps(
            _mm256_cmp_ps::<CMP>(a[0], b[0]),
            _mm256_cmp_ps::<CMP>(a[1], b[1]),
        ),
        _mm256_cmp_ps::<CMP>(a[2], b[2]),
    )
}

/// −v, as the scalar `-` (the sign bit flipped).
#[target_feature(enable = "avx2")]
#[inline]
fn neg(v: __m256) -> __m256 {
    _mm256_xor_ps(v, _mm256_set1_ps(-0.0))
}

/// The raster's `snap` in lanes: `(x·SUB) as f64`, plus ½ with x's sign,
/// truncated; in 32 bits, exact for the coordinates of a triangle inside
/// the clipping planes (see the module's notes).
#[target_feature(enable = "avx2")]
#[inline]
fn snap(s: __m256) -> __m256i {
    let t = _mm256_mul_ps(s, _mm256_set1_ps(SUB));
    let sign = _mm256_set1_pd(-0.0);
    let half = _mm256_set1_pd(0.5);
    let (low, high) = (
        _mm256_cvtps_pd(_mm256_castps256_ps128(t)),
        _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(t)),
    );
    // t + copysign(½, t), truncated.
    let low = _mm256_add_pd(low, _mm256_or_pd(_mm256_and_pd(low, sign), half));
    let high = _mm256_add_pd(high, _mm256_or_pd(_mm256_and_pd(high, sign), half));
    _mm256_set_m128i(_mm256_cvttpd_epi32(high), _mm256_cvttpd_epi32(low))
}

#[target_feature(enable = "avx2")]
#[inline]
fn store_f32(to: &mut [f32; LANES], v: __m256) {
    // SAFETY: `to` holds eight f32.
    unsafe { _mm256_storeu_ps(to.as_mut_ptr(), v) }
}

#[target_feature(enable = "avx2")]
#[inline]
fn store_i32(to: &mut [i32; LANES], v: __m256i) {
    // SAFETY: `to` holds eight i32.
    unsafe { _mm256_storeu_si256(to.as_mut_ptr().cast(), v) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::InstructionSet;
    use crate::render::setup::setup_triangle;

    /// A triangle's every field as bits: NaN or not, −0 or +0, the same.
    fn bits(rt: &RasterTriangle) -> Vec<u64> {
        let mut b: Vec<u64> = rt.fx.iter().chain(&rt.fy).map(|&v| v as u64).collect();
        b.extend([rt.min_x, rt.max_x, rt.min_y, rt.max_y, rt.triangle].map(u64::from));
        b.extend(rt.depth.iter().map(|v| u64::from(v.to_bits())));
        b.extend(
            rt.bary
                .iter()
                .flat_map(|p| p.to_array())
                .map(|v| u64::from(v.to_bits())),
        );
        b
    }

    /// The scalar setup of every triangle, in order.
    fn scalar(
        tris: &[Triangle],
        clip: &[ClipVertex],
        width: u32,
        height: u32,
    ) -> Vec<RasterTriangle> {
        let mut out = Vec::new();
        for (t, tri) in tris.iter().enumerate() {
            setup_triangle(&vertices_of(tri, clip), t as u32, width, height, &mut out);
        }
        out
    }

    /// Deterministic pseudo-random numbers in [0, 1).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f32 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    /// Clip-space vertices of every kind setup meets: well inside the
    /// view, beyond the frustum's planes, across the guard band and the
    /// near plane, exactly on a clipping plane, behind the camera, and not
    /// numbers at all.
    fn vertices(rng: &mut Lcg, n: usize) -> Vec<ClipVertex> {
        (0..n)
            .map(|i| {
                let w = match i % 7 {
                    0 => NEAR * rng.next(),
                    1 => -rng.next(),
                    2 => NEAR,
                    _ => 0.01 + 20.0 * rng.next(),
                };
                let spread = match i % 5 {
                    0 => 3.0,
                    1 => 1e-3,
                    _ => 1.2,
                };
                let mut x = (2.0 * rng.next() - 1.0) * spread * w;
                let mut y = (2.0 * rng.next() - 1.0) * spread * w;
                match i % 29 {
                    3 => x = GUARD * w,
                    4 => y = -GUARD * w,
                    5 => x = f32::NAN,
                    6 => y = f32::INFINITY,
                    _ => {}
                }
                ClipVertex {
                    x,
                    y,
                    w: if i % 31 == 7 { f32::INFINITY } else { w },
                    bary: Vec3::ZERO,
                }
            })
            .collect()
    }

    #[test]
    fn eight_at_a_time_is_the_scalar_setup_bit_for_bit() {
        if crate::lanes::Cpu::detect().isa() == InstructionSet::Baseline {
            eprintln!("no AVX2 here: nothing to compare");
            return;
        }
        let mut rng = Lcg(7);
        let clip = vertices(&mut rng, 4000);
        let pick = |rng: &mut Lcg, near: u32| -> u32 {
            (near + (rng.next() * 40.0) as u32).min(clip.len() as u32 - 1)
        };
        // Neighbouring vertices (small triangles of either winding) and
        // repeated ones (degenerate triangles).
        let tris: Vec<Triangle> = (0..20_003u32)
            .map(|t| {
                let a = (rng.next() * clip.len() as f32) as u32 % clip.len() as u32;
                let b = pick(&mut rng, a);
                let c = if t % 97 == 0 { b } else { pick(&mut rng, a) };
                Triangle {
                    v: [a, b, c],
                    polygon: t,
                    surface: 0,
                }
            })
            .collect();
        let mut kinds = (0, 0);
        for (width, height) in [(640, 480), (1, 1), (8192, 8192), (333, 197)] {
            let want = scalar(&tris, &clip, width, height);
            let mut got = Vec::new();
            // SAFETY: the CPU has AVX2 and the rest (detected above).
            let done = unsafe { set_up_groups(&tris, 0, &clip, width, height, &mut got) };
            assert_eq!(done, tris.len() / 8 * 8);
            for (t, tri) in tris.iter().enumerate().skip(done) {
                setup_triangle(&vertices_of(tri, &clip), t as u32, width, height, &mut got);
            }
            assert_eq!(got.len(), want.len(), "{width}x{height}");
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(bits(g), bits(w), "{width}x{height}: {g:?} against {w:?}");
            }
            // Both paths were taken: whole triangles and clipped pieces.
            let mut per: std::collections::HashMap<u32, usize> = Default::default();
            for rt in &want {
                *per.entry(rt.triangle).or_default() += 1;
            }
            kinds.0 += per.values().filter(|&&n| n == 1).count();
            kinds.1 += per.values().filter(|&&n| n > 1).count();
        }
        assert!(
            kinds.0 > 1000 && kinds.1 > 100,
            "drawn whole, clipped into pieces: {kinds:?}"
        );
    }
}
