//! What the integration tests share, one copy each:
//! - independent oracles: the docs/MODELS.md#camera camera, ray casts
//!   against ideal shapes and the docs/MODELS.md#lights and
//!   docs/MODELS.md#lighting-models formulas, all re-derived here in f64
//!   from the formulas of docs/MODELS.md (no lightlab code is used to
//!   compute expectations), with the f64 vector maths they use;
//! - comparisons ([`close`]), positions in text ([`at`]);
//! - files and the binary: the test data ([`data`]), scratch folders
//!   ([`Scratch`]) and running `lightlab` ([`run`], [`code`], [`stdout`],
//!   [`stderr`]).
#![allow(dead_code)]

pub mod cli;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

use glam::Vec3;

use lightlab::explain::{explain_rendered, Explanation};
use lightlab::render::Renderer;
use lightlab::scene::{LightingModel, Material, Observer, ShadingModel};

use lightlab::lighting::{Falloff, LightType};

pub type V = [f64; 3];

/// A point or vector (a `Vec3` or `[f32; 3]`) in f64.
pub fn v(a: impl Into<Vec3>) -> V {
    let a: Vec3 = a.into();
    [a.x as f64, a.y as f64, a.z as f64]
}
pub fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn mul(a: V, s: f64) -> V {
    [a[0] * s, a[1] * s, a[2] * s]
}
pub fn had(a: V, b: V) -> V {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}
pub fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn len(a: V) -> f64 {
    dot(a, a).sqrt()
}
pub fn norm(a: V) -> V {
    let l = len(a);
    if l == 0.0 {
        a
    } else {
        mul(a, 1.0 / l)
    }
}

/// The docs/MODELS.md#camera camera, written out again.
pub struct Cam {
    pub eye: V,
    pub f: V,
    pub r: V,
    pub u: V,
    pub t: f64,
    pub aspect: f64,
    pub w: f64,
    pub h: f64,
}

impl Cam {
    pub fn new(o: &Observer, w: u32, h: u32) -> Cam {
        let f = norm(v(o.direction));
        let up = if cross(f, [0.0, 1.0, 0.0]) == [0.0, 0.0, 0.0] {
            if f[1] > 0.0 {
                [0.0, 0.0, -1.0]
            } else {
                [0.0, 0.0, 1.0]
            }
        } else {
            [0.0, 1.0, 0.0]
        };
        let r = norm(cross(f, up));
        let u = cross(r, f);
        Cam {
            eye: v(o.position),
            f,
            r,
            u,
            t: ((o.fov as f64).to_radians() * 0.5).tan(),
            aspect: w as f64 / h as f64,
            w: w as f64,
            h: h as f64,
        }
    }

    /// Continuous pixel position of a world point (docs/MODELS.md#camera).
    pub fn project(&self, p: V) -> Option<(f64, f64)> {
        let d = sub(p, self.eye);
        let (x, y, z) = (dot(d, self.r), dot(d, self.u), dot(d, self.f));
        if z <= 0.0 {
            return None;
        }
        let ndc = (x / (z * self.t * self.aspect), y / (z * self.t));
        Some(((ndc.0 + 1.0) / 2.0 * self.w, (1.0 - ndc.1) / 2.0 * self.h))
    }

    /// Unit ray direction through continuous pixel position (px, py).
    pub fn ray(&self, px: f64, py: f64) -> V {
        let nx = px / self.w * 2.0 - 1.0;
        let ny = 1.0 - py / self.h * 2.0;
        norm(add(
            add(self.f, mul(self.r, nx * self.t * self.aspect)),
            mul(self.u, ny * self.t),
        ))
    }
}

/// Nearest positive hit of a ray with a sphere.
pub fn hit_sphere(o: V, d: V, c: V, radius: f64) -> Option<f64> {
    let oc = sub(o, c);
    let b = dot(oc, d);
    let cc = dot(oc, oc) - radius * radius;
    let disc = b * b - cc;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    let t = -b - s;
    if t > 1e-9 {
        Some(t)
    } else if -b + s > 1e-9 {
        Some(-b + s)
    } else {
        None
    }
}

/// Hit of a ray with the plane y = h.
pub fn hit_plane_y(o: V, d: V, h: f64) -> Option<f64> {
    if d[1].abs() < 1e-12 {
        return None;
    }
    let t = (h - o[1]) / d[1];
    (t > 1e-9).then_some(t)
}

/// A light for the oracle.
#[derive(Clone, Copy)]
pub struct L {
    pub kind: LightType,
    pub pos: V,
    pub dir: V,
    pub colour: V,
    pub intensity: V,
    pub angle: f64,
    pub falloff: Falloff,
}

impl L {
    pub fn of(l: &lightlab::scene::LightSource) -> L {
        L {
            kind: l.kind,
            pos: v(l.position),
            dir: v(l.direction),
            colour: unit(l.colour.to_array()),
            intensity: v(l.intensity),
            angle: l.angle as f64,
            falloff: l.falloff,
        }
    }
}

pub fn unit(c: [u8; 3]) -> V {
    [
        c[0] as f64 / 255.0,
        c[1] as f64 / 255.0,
        c[2] as f64 / 255.0,
    ]
}

/// docs/MODELS.md#lights: (L, i(p)) for a non-ambient light.
pub fn light_at(l: &L, p: V) -> (V, V) {
    match l.kind {
        LightType::Directional => (mul(norm(l.dir), -1.0), l.intensity),
        _ => {
            let d = sub(l.pos, p);
            let dist = len(d);
            let att = match l.falloff {
                Falloff::InverseSquare => 1.0 / (dist * dist),
                Falloff::InverseLinear => 1.0 / dist,
                Falloff::None => 1.0,
            };
            let mut i = mul(l.intensity, att);
            if l.kind == LightType::Spotlight {
                let cos_t = dot(norm(l.dir), norm(sub(p, l.pos)));
                let outer = l.angle.to_radians();
                let inner = 0.8 * outer;
                let f = ((cos_t - outer.cos()) / (inner.cos() - outer.cos())).clamp(0.0, 1.0);
                i = mul(i, f);
            }
            (norm(d), i)
        }
    }
}

/// The diffuse coefficient: the material's, or docs/SCENE_FORMAT.md's default (0.5 under
/// Half-Lambert, 1 otherwise).
pub fn kd_of(model: LightingModel, m: &Material) -> f64 {
    match m.kd {
        Some(kd) => kd as f64,
        None if model == LightingModel::HalfLambert => 0.5,
        None => 1.0,
    }
}

/// docs/MODELS.md#cook-torrance: the Beckmann distribution D at N·H for width m.
pub fn beckmann(nh: f64, m: f64) -> f64 {
    use std::f64::consts::PI;
    let (m2, nh2) = (m * m, nh * nh);
    ((nh2 - 1.0) / (m2 * nh2)).exp() / (PI * m2 * nh2 * nh2)
}

/// docs/MODELS.md#cook-torrance: the V-cavity G = min(1, 2·NH·NV/VH, 2·NH·NL/VH).
pub fn v_cavity(nh: f64, nv: f64, nl: f64, vh: f64) -> f64 {
    1.0f64.min(2.0 * nh * nv / vh).min(2.0 * nh * nl / vh)
}

/// docs/MODELS.md#ggx: the Trowbridge-Reitz distribution D at N·H for a² = `a2`.
pub fn trowbridge_reitz(nh: f64, a2: f64) -> f64 {
    a2 / (std::f64::consts::PI * (nh * nh * (a2 - 1.0) + 1.0).powi(2))
}

/// docs/MODELS.md#ggx: Smith's G1(x) = 2x / (x + √(a² + (1 − a²)x²)).
pub fn smith_g1(x: f64, a2: f64) -> f64 {
    2.0 * x / (x + (a2 + (1.0 - a2) * x * x).sqrt())
}

/// docs/MODELS.md#cook-torrance: Schlick's F = Cs + (1 − Cs)(1 − VH)⁵, per channel.
pub fn schlick(cs: V, vh: f64) -> V {
    cs.map(|c| c + (1.0 - c) * (1.0 - vh).powi(5))
}

/// docs/MODELS.md#ward: tan²θh = (1 − NH²) / NH².
pub fn tan2_half(nh: f64) -> f64 {
    (1.0 - nh * nh) / (nh * nh)
}

/// docs/MODELS.md#ward: the lobe NL · exp(−tan²θh / a²) / (4a² · √(NL · NV)).
pub fn ward_lobe(nl: f64, nv: f64, nh: f64, a: f64) -> f64 {
    let a2 = a * a;
    nl * (-tan2_half(nh) / a2).exp() / (4.0 * a2 * (nl * nv).sqrt())
}

/// docs/MODELS.md#oren-nayar: (A_on, B_on) for σ = `sigma`.
pub fn oren_nayar_a_b(sigma: f64) -> (f64, f64) {
    let s2 = sigma * sigma;
    (1.0 - 0.5 * s2 / (s2 + 0.33), 0.45 * s2 / (s2 + 0.09))
}

/// docs/MODELS.md#oren-nayar: ((cos φ)⁺, sin α, tan β) at unit normal `n`
/// with `ll` towards the light and `vv` towards the eye.
pub fn oren_nayar_angles(n: V, ll: V, vv: V) -> (f64, f64, f64) {
    let (nl, nv) = (dot(n, ll), dot(n, vv));
    let ti = nl.max(0.0).acos();
    let tr = nv.max(0.0).acos();
    let (al, be) = (ti.max(tr), ti.min(tr));
    let lp = sub(ll, mul(n, nl));
    let vp = sub(vv, mul(n, nv));
    let cos_phi = if len(lp) < 1e-9 || len(vp) < 1e-9 {
        0.0
    } else {
        dot(norm(lp), norm(vp))
    };
    // β = 90° exactly where both face away: tan β is infinite, not tan of
    // f64's nearest to π/2.
    let tan_b = if nl.max(nv) <= 0.0 {
        f64::INFINITY
    } else {
        be.tan()
    };
    (cos_phi.max(0.0), al.sin(), tan_b)
}

/// docs/MODELS.md#toon: q = min(B − 1, ⌊(NL)⁺ · B⌋) / (B − 1).
pub fn toon_band(nl: f64, bands: u32) -> f64 {
    let b = bands as f64;
    (b - 1.0).min((nl.max(0.0) * b).floor()) / (b - 1.0)
}

/// ((x)⁺)^alpha, 0^0 counting as 1 (docs/MODELS.md#phong).
pub fn power(x: f64, alpha: i32) -> f64 {
    if alpha == 0 {
        1.0
    } else {
        x.max(0.0).powi(alpha)
    }
}

/// docs/MODELS.md#gooch: (k_cool, k_warm).
pub fn gooch_tones(m: &Material) -> (V, V) {
    let cb = unit(m.base_colour.to_array());
    (
        add(unit(m.cool_colour.to_array()), mul(cb, 0.2)),
        add(unit(m.warm_colour.to_array()), mul(cb, 0.6)),
    )
}

/// docs/MODELS.md#half-lambert: the wrap ((NL) · kd + (1 − kd))⁺.
pub fn half_lambert_wrap(nl: f64, kd: f64) -> f64 {
    (nl * kd + (1.0 - kd)).max(0.0)
}

/// docs/MODELS.md#lighting-models and docs/MODELS.md#the-family: one non-ambient light's terms (ambient, diffuse,
/// specular; unclamped, each ⊙ Cl) at a point with unit normal `n`, unit
/// `ll` towards the light, unit `vv` towards the eye, intensity `i` per
/// channel and light colour `cl`. Phong's "A" is the ambient term, Gooch's
/// cool-to-warm tone the diffuse one.
pub fn model_terms(model: LightingModel, m: &Material, n: V, ll: V, vv: V, i: V, cl: V) -> [V; 3] {
    use std::f64::consts::PI;
    let zero = [0.0; 3];
    let cb = unit(m.base_colour.to_array());
    let cs = unit(m.spec_colour.to_array());
    let (ka, ks, alpha) = (m.ka as f64, m.ks as f64, m.alpha as i32);
    let kd = kd_of(model, m);
    let nl = dot(n, ll);
    let nv = dot(n, vv);
    let h = norm(add(ll, vv));
    let (nh, vh) = (dot(n, h), dot(vv, h));
    let r = sub(mul(n, 2.0 * nl), ll);
    let rv = dot(r, vv);
    let icb = had(i, cb);
    let ics = had(i, cs);
    // "A" and the diffuse term of Phong.
    let ambient = mul(icb, ka);
    let diffuse = mul(icb, kd * nl.max(0.0));
    // Specular terms of docs/MODELS.md#the-family are 0 where NL ≤ 0 or NV ≤ 0.
    let seen = nl > 0.0 && nv > 0.0;
    let rough = (m.roughness as f64).max(0.02);
    let [a, d, s] = match model {
        LightingModel::Lambert => [zero, mul(icb, nl.max(0.0)), zero],
        LightingModel::HalfLambert => {
            let w = half_lambert_wrap(nl, kd);
            [zero, mul(icb, w * w), zero]
        }
        LightingModel::Phong | LightingModel::BlinnPhong => {
            let x = if model == LightingModel::Phong {
                rv
            } else {
                nh
            };
            let s = if nl <= 0.0 { 0.0 } else { power(x, alpha) };
            [ambient, diffuse, mul(ics, ks * s)]
        }
        LightingModel::OrenNayar => {
            if nl <= 0.0 {
                [zero; 3]
            } else {
                let (a, b) = oren_nayar_a_b(m.roughness as f64);
                let (cos_phi, sin_a, tan_b) = oren_nayar_angles(n, ll, vv);
                let f = nl * (a + b * cos_phi * sin_a * tan_b);
                [zero, mul(icb, f), zero]
            }
        }
        LightingModel::Minnaert => {
            // 0 where NL ≤ 0 or NV ≤ 0, but for k = 1 (0^0 = 1: Lambert).
            let k = m.minnaert_k as f64;
            let view = if nv > 0.0 {
                nv.powf(k - 1.0)
            } else if k == 1.0 {
                1.0
            } else {
                0.0
            };
            if nl <= 0.0 {
                [zero; 3]
            } else {
                [zero, mul(icb, nl.powf(k) * view), zero]
            }
        }
        LightingModel::NormalizedBlinnPhong => {
            let s = if seen {
                (alpha as f64 + 8.0) / 8.0 * power(nh, alpha) * nl
            } else {
                0.0
            };
            [ambient, diffuse, mul(ics, ks * s)]
        }
        LightingModel::CookTorrance | LightingModel::Ggx => {
            let spec = if !seen {
                zero
            } else {
                let (d, g) = if model == LightingModel::CookTorrance {
                    (beckmann(nh, rough), v_cavity(nh, nv, nl, vh))
                } else {
                    let a2 = rough.powi(4);
                    (
                        trowbridge_reitz(nh, a2),
                        smith_g1(nl, a2) * smith_g1(nv, a2),
                    )
                };
                mul(had(i, schlick(cs, vh)), ks * PI * d * g / (4.0 * nv))
            };
            [ambient, diffuse, spec]
        }
        LightingModel::Ward => {
            let s = if seen {
                ward_lobe(nl, nv, nh, rough)
            } else {
                0.0
            };
            [ambient, diffuse, mul(ics, ks * s)]
        }
        LightingModel::Toon => {
            let q = toon_band(nl, m.bands);
            let on = seen && power(nh, alpha) >= 0.5;
            let spec = if on { mul(ics, ks) } else { zero };
            [ambient, mul(icb, kd * q), spec]
        }
        LightingModel::Gooch => {
            let t = (1.0 + nl) / 2.0;
            let (cool, warm) = gooch_tones(m);
            let tone = had(add(mul(cool, 1.0 - t), mul(warm, t)), i);
            let s = if seen { power(rv, alpha) } else { 0.0 };
            [zero, tone, mul(ics, ks * s)]
        }
    };
    [had(a, cl), had(d, cl), had(s, cl)]
}

/// The sum of [`model_terms`].
pub fn model_colour(model: LightingModel, m: &Material, n: V, ll: V, vv: V, i: V, cl: V) -> V {
    let [a, d, s] = model_terms(model, m, n, ll, vv, i, cl);
    add(add(a, d), s)
}

/// docs/MODELS.md#lighting-models: the final colour (clamped, 0..1) at p with unit normal n.
pub fn spec_colour(model: LightingModel, m: &Material, lights: &[L], eye: V, p: V, n: V) -> V {
    let cb = unit(m.base_colour.to_array());
    let ka = m.ka as f64;
    let vv = norm(sub(eye, p));
    let mut sum = [0.0; 3];
    for l in lights {
        if l.kind == LightType::Ambient {
            sum = add(sum, mul(had(had(l.intensity, cb), l.colour), ka));
            continue;
        }
        let (ll, i) = light_at(l, p);
        sum = add(sum, model_colour(model, m, n, ll, vv, i, l.colour));
    }
    sum.map(|x| x.clamp(0.0, 1.0))
}

pub fn to8(c: V) -> [u8; 3] {
    c.map(|x| (x * 255.0).round() as u8)
}

/// `explain` at every `step`-th pixel, from `first`, of a `size` picture of
/// `scene` under `lighting` and `shading` (rendered once): each pixel's
/// (x, y, explanation).
pub fn explain_grid(
    scene: &lightlab::Scene,
    lighting: LightingModel,
    shading: ShadingModel,
    size: (u32, u32),
    first: (u32, u32),
    step: usize,
) -> Vec<(u32, u32, Explanation)> {
    let opts = lightlab::RenderOptions {
        lighting: Some(lighting),
        shading: Some(shading),
        ..lightlab::RenderOptions::sized(size.0, size.1)
    };
    let mut r = Renderer::new();
    r.render(scene, &opts).unwrap();
    let mut out = Vec::new();
    for y in (first.1..size.1).step_by(step) {
        for x in (first.0..size.0).step_by(step) {
            out.push((x, y, explain_rendered(&r, scene, &opts, x, y).unwrap()));
        }
    }
    out
}

// ------------------------------------------------------------ comparisons

/// The distance between two points.
pub fn dist(a: V, b: V) -> f64 {
    len(sub(a, b))
}

/// Asserts that lightlab's `got` is within `tol` (distance) of the
/// oracle's `want`.
#[track_caller]
pub fn expect_close(want: V, got: [f32; 3], tol: f64, what: &str) {
    let d = dist(want, v(got));
    assert!(
        d <= tol,
        "{what}: expected {want:?}, lightlab says {got:?} (off by {d:e})"
    );
}

/// Asserts that lightlab's number `got` is within `tol` of the oracle's
/// `want`.
#[track_caller]
pub fn expect_close1(want: f64, got: f32, tol: f64, what: &str) {
    assert!(
        (want - got as f64).abs() <= tol,
        "{what}: expected {want}, lightlab says {got}"
    );
}

/// Whether `a` and `b` differ by at most `tol` in every component.
pub fn close(a: Vec3, b: Vec3, tol: f32) -> bool {
    (a - b).abs().max_element() <= tol
}

/// Asserts [`close`].
#[track_caller]
pub fn assert_close(a: Vec3, b: Vec3, tol: f32) {
    assert!(close(a, b, tol), "{a} != {b} (within {tol})");
}

/// Shorthand for a point or vector.
pub fn vec3(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::new(x, y, z)
}

/// 1-based line and column (in characters) of the `nth` (0-based)
/// occurrence of `needle` in `text`.
pub fn at_nth(text: &str, needle: &str, nth: usize) -> (usize, usize) {
    let byte = text
        .match_indices(needle)
        .nth(nth)
        .unwrap_or_else(|| panic!("{needle:?} not in the text"))
        .0;
    let before = &text[..byte];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, text[line_start..byte].chars().count() + 1)
}

/// 1-based line and column (in characters) of the first `needle` in `text`.
pub fn at(text: &str, needle: &str) -> (usize, usize) {
    at_nth(text, needle, 0)
}

// ------------------------------------------------------ files and the binary

/// A PNG file's (width, height, RGB bytes), decoded by the png crate's
/// decoder (not lightlab's encoder); the file must be 8-bit RGB.
pub fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let mut reader = png::Decoder::new(bytes).read_info().expect("a PNG header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("the PNG's image data");
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgb, png::BitDepth::Eight)
    );
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

/// [`decode_png`] of the file at `path`.
pub fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
    decode_png(&std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())))
}

/// The `lightlab` binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_lightlab");

/// The repository's root folder.
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The text of `tests/data/{name}`.
pub fn data(name: &str) -> String {
    std::fs::read_to_string(root().join("tests/data").join(name)).unwrap()
}

/// The scene file `tests/data/{name}`, loaded.
pub fn data_scene(name: &str) -> lightlab::Scene {
    lightlab::Scene::load(root().join("tests/data").join(name))
        .unwrap_or_else(|e| panic!("tests/data/{name}: {e}"))
}

/// A fresh, empty folder for one test, removed (with what it holds) when
/// dropped: `{tag}-{n}` in a folder named after the test file, under the
/// build's scratch folder (`CARGO_TARGET_TMPDIR`).
pub struct Scratch(pub PathBuf);

impl Scratch {
    pub fn new(tag: &str) -> Scratch {
        static N: AtomicUsize = AtomicUsize::new(0);
        let n = N.fetch_add(1, Ordering::SeqCst);
        let p = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(env!("CARGO_CRATE_NAME"))
            .join(format!("{tag}-{n}"));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Scratch(p)
    }

    pub fn path(&self) -> &Path {
        &self.0
    }

    /// Names of the entries in the folder, sorted.
    pub fn entries(&self) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(&self.0)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }
}

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        use std::os::unix::fs::PermissionsExt;
        // A test may have made the folder read-only.
        let _ = std::fs::set_permissions(&self.0, std::fs::Permissions::from_mode(0o755));
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Runs `lightlab` with `args` in `dir`, standard input empty (never a
/// terminal).
pub fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .expect("run lightlab")
}

/// The exit status; a process killed by a signal fails the test.
pub fn code(o: &Output) -> i32 {
    o.status
        .code()
        .unwrap_or_else(|| panic!("killed by a signal: {:?}\n{}", o.status, stderr(o)))
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
