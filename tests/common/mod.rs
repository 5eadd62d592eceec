//! Independent oracles for the render tests: the SPEC §2 camera, ray casts
//! against ideal shapes and the SPEC §5/§6 formulas, all re-derived here in
//! f64 from the SPEC text (no lightlab code is used to compute expectations).
#![allow(dead_code)]

use lightlab::scene::{Falloff, LightType, LightingModel, Material, Observer};

pub type V = [f64; 3];

pub fn v(a: glam::Vec3) -> V {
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

/// The SPEC §2 camera, written out again.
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

    /// Continuous pixel position of a world point (SPEC §2).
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

/// SPEC §5: (L, i(p)) for a non-ambient light.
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

/// SPEC §6: the final colour (clamped, 0..1) at p with unit normal n.
pub fn spec_colour(model: LightingModel, m: &Material, lights: &[L], eye: V, p: V, n: V) -> V {
    let cb = unit(m.base_colour.to_array());
    let cs = unit(m.spec_colour.to_array());
    let (ka, kd, ks, alpha) = (m.ka as f64, m.kd as f64, m.ks as f64, m.alpha as i32);
    let vv = norm(sub(eye, p));
    let mut sum = [0.0; 3];
    for l in lights {
        if l.kind == LightType::Ambient {
            sum = add(sum, mul(had(had(l.intensity, cb), l.colour), ka));
            continue;
        }
        let (ll, i) = light_at(l, p);
        let nl = dot(n, ll);
        let c = match model {
            LightingModel::Lambert => mul(had(had(i, cb), l.colour), nl.max(0.0)),
            LightingModel::HalfLambert => {
                let w = (nl * kd + (1.0 - kd)).max(0.0);
                mul(had(had(i, cb), l.colour), w * w)
            }
            LightingModel::Phong | LightingModel::BlinnPhong => {
                let s = if nl <= 0.0 {
                    0.0
                } else {
                    let x = if model == LightingModel::Phong {
                        let r = sub(mul(n, 2.0 * nl), ll);
                        dot(r, vv)
                    } else {
                        dot(n, norm(add(ll, vv)))
                    };
                    if alpha == 0 {
                        1.0
                    } else {
                        x.max(0.0).powi(alpha)
                    }
                };
                let a = mul(had(i, cb), ka);
                let d = mul(had(i, cb), kd * nl.max(0.0));
                let sp = mul(had(i, cs), ks * s);
                had(add(add(a, d), sp), l.colour)
            }
        };
        sum = add(sum, c);
    }
    sum.map(|x| x.clamp(0.0, 1.0))
}

pub fn to8(c: V) -> [u8; 3] {
    c.map(|x| (x * 255.0).round() as u8)
}
