//! explain's named quantities (N·H, D, G, F, wrap, …) against the formulas
//! of docs/MODELS.md, recomputed here in f64 from the N, L and V explain
//! reports, for every lighting model at many pixels of the default scene and
//! of the scenes in tests/data. A quantity the oracle does not know fails the
//! test, so a model cannot report a new one unchecked.

mod common;

use std::collections::BTreeSet;

use lightlab::explain::LightContribution;
use lightlab::scene::*;

use common::{
    add, beckmann, data_scene, dot, expect_close, explain_grid, gooch_tones, had,
    half_lambert_wrap, kd_of, mul, norm, oren_nayar_a_b, oren_nayar_angles, power, schlick,
    smith_g1, tan2_half, toon_band, trowbridge_reitz, unit, v, v_cavity, ward_lobe, V,
};

const W: u32 = 64;
const H: u32 = 48;

/// The floor, ceiling and walls' fixed material, as docs/MODELS.md#the-room
/// gives it.
fn room_material() -> Material {
    let m = Material::room();
    let grey = Colour::new(200, 200, 200);
    assert_eq!(
        (m.base_colour, m.ka, m.kd, m.ks),
        (grey, 0.1, Some(1.0), 0.0)
    );
    m
}

/// The quantities docs/MODELS.md gives model `model` for one light at unit
/// normal `n`, `ll` towards the light and `vv` towards the eye, in the
/// order the model reports them.
fn quantities(model: LightingModel, m: &Material, n: V, ll: V, vv: V) -> Vec<(&'static str, V)> {
    let one = |x: f64| [x; 3];
    let nl = dot(n, ll);
    let nv = dot(n, vv);
    let h = norm(add(ll, vv));
    let (nh, vh) = (dot(n, h), dot(vv, h));
    let rough = (m.roughness as f64).max(0.02);
    let cs = unit(m.spec_colour.to_array());
    match model {
        LightingModel::Lambert | LightingModel::Phong | LightingModel::BlinnPhong => vec![],
        LightingModel::HalfLambert => {
            vec![("wrap", one(half_lambert_wrap(nl, kd_of(model, m))))]
        }
        LightingModel::OrenNayar => {
            let sigma = m.roughness as f64;
            let (a, b) = oren_nayar_a_b(sigma);
            let (cos_phi, sin_a, tan_b) = oren_nayar_angles(n, ll, vv);
            vec![
                ("σ", one(sigma)),
                ("A", one(a)),
                ("B", one(b)),
                ("cos φ", one(cos_phi)),
                ("sin α", one(sin_a)),
                ("tan β", one(tan_b)),
            ]
        }
        LightingModel::Minnaert => vec![("k", one(m.minnaert_k as f64)), ("N·V", one(nv))],
        LightingModel::NormalizedBlinnPhong => {
            vec![("(alpha + 8)/8", one((m.alpha as f64 + 8.0) / 8.0))]
        }
        LightingModel::CookTorrance => vec![
            ("m", one(rough)),
            ("N·V", one(nv)),
            ("N·H", one(nh)),
            ("V·H", one(vh)),
            ("D", one(beckmann(nh, rough))),
            ("G", one(v_cavity(nh, nv, nl, vh))),
            ("F", schlick(cs, vh)),
        ],
        LightingModel::Ggx => {
            let a = rough * rough;
            let (gl, gv) = (smith_g1(nl, a * a), smith_g1(nv, a * a));
            vec![
                ("a", one(a)),
                ("N·V", one(nv)),
                ("N·H", one(nh)),
                ("V·H", one(vh)),
                ("D", one(trowbridge_reitz(nh, a * a))),
                ("G1(N·L)", one(gl)),
                ("G1(N·V)", one(gv)),
                ("G", one(gl * gv)),
                ("F", schlick(cs, vh)),
            ]
        }
        LightingModel::Ward => vec![
            ("a", one(rough)),
            ("N·V", one(nv)),
            ("N·H", one(nh)),
            ("tan²θh", one(tan2_half(nh))),
            ("lobe", one(ward_lobe(nl, nv, nh, rough))),
        ],
        LightingModel::Toon => vec![
            ("B", one(m.bands as f64)),
            ("q", one(toon_band(nl, m.bands))),
            ("max(0, N·H)^alpha", one(power(nh, m.alpha as i32))),
        ],
        LightingModel::Gooch => {
            let (cool, warm) = gooch_tones(m);
            vec![
                ("t", one((1.0 + nl) / 2.0)),
                ("k_cool", cool),
                ("k_warm", warm),
            ]
        }
    }
}

/// Whether f32 and f64 may disagree about the formulas' branches or blow
/// up their rounding here: a grazing light or eye, a half vector near the
/// tangent plane, or N·L on a Toon band edge.
fn degenerate(model: LightingModel, m: &Material, n: V, ll: V, vv: V) -> bool {
    let near = |x: f64| x.abs() < 1e-3;
    let (nl, nv) = (dot(n, ll), dot(n, vv));
    let h = norm(add(ll, vv));
    let band_edge = model == LightingModel::Toon && {
        let x = nl * m.bands as f64;
        (x - x.round()).abs() < 1e-4
    };
    near(nl) || near(nv) || near(dot(n, h)) || near(dot(vv, h)) || band_edge
}

/// Whether lightlab's `got` agrees with the oracle's `want` to f32 precision:
/// within 1e-4 relative or 1e-5 absolute, or both the same infinity, or
/// both not a number (where the formula has none, e.g. √ of a negative).
fn agrees(want: f64, got: f32) -> bool {
    let got = got as f64;
    want == got
        || (want.is_nan() && got.is_nan())
        || (want - got).abs() <= (1e-4 * want.abs()).max(1e-5)
}

/// Checks one light's quantities; adds the names checked to `seen`.
/// Returns whether the light was checked (not skipped as degenerate).
fn check_light(
    model: LightingModel,
    m: &Material,
    n: V,
    vv: V,
    c: &LightContribution,
    seen: &mut BTreeSet<&'static str>,
    what: &str,
) -> bool {
    let Some(l) = c.l else {
        // An ambient light (or a light at p) has no quantities.
        assert!(c.quantities.is_empty(), "{what}: {:?}", c.quantities);
        return false;
    };
    let ll = v(l);
    let want = quantities(model, m, n, ll, vv);
    let names: Vec<_> = want.iter().map(|(name, _)| *name).collect();
    let got: Vec<_> = c.quantities.iter().map(|q| q.name).collect();
    assert_eq!(
        got, names,
        "{what}: the quantities {model:?} reports are the ones the oracle knows, in order"
    );
    if degenerate(model, m, n, ll, vv) {
        return false;
    }
    for ((name, want), q) in want.iter().zip(&c.quantities) {
        let channels = if q.value.len() == 3 { 3 } else { 1 };
        assert_eq!(q.value.len(), channels, "{what} {name}: {:?}", q.value);
        for (ch, (&want, &got)) in want.iter().zip(&q.value).enumerate() {
            assert!(
                agrees(want, got),
                "{what} {name}{}: the formula gives {want}, explain says {got} ({:?}; N·L {}, N·V {})",
                if channels == 3 { format!("[{ch}]") } else { String::new() },
                q.formula,
                dot(n, ll),
                dot(n, vv),
            );
        }
        seen.insert(name);
    }
    true
}

/// The scenes: the default one and those of tests/data, each with a
/// material whose parameters differ from the defaults, so a quantity that
/// reads the wrong parameter shows.
fn scenes() -> Vec<(String, Scene)> {
    let mut out = vec![("the default scene".to_string(), Scene::default())];
    let mut tuned = Scene::default();
    tuned.objects[0].material = Material {
        base_colour: Colour::new(230, 120, 40),
        spec_colour: Colour::new(180, 220, 255),
        cool_colour: Colour::new(20, 40, 160),
        warm_colour: Colour::new(180, 140, 10),
        ka: 0.15,
        kd: Some(0.7),
        ks: 0.8,
        alpha: 16,
        roughness: 0.3,
        minnaert_k: 0.6,
        bands: 5,
    };
    out.push(("the default scene, tuned material".to_string(), tuned));
    for name in [
        "full-example.json",
        "valid-AllInputs.json",
        "export-trio.json",
    ] {
        out.push((format!("tests/data/{name}"), data_scene(name)));
    }
    out
}

#[test]
fn every_models_quantities_follow_the_formulas() {
    for (label, scene) in scenes() {
        for lighting in LightingModel::ALL {
            let mut seen = BTreeSet::new();
            let mut checked = 0;
            for shading in ShadingModel::ALL {
                for (x, y, e) in explain_grid(&scene, lighting, shading, (W, H), (2, 1), 4) {
                    let Some(surface) = &e.surface else {
                        continue;
                    };
                    let m = match surface.object {
                        Some(k) => scene.objects[k].material,
                        None => room_material(),
                    };
                    for (j, ev) in e.evaluations.iter().enumerate() {
                        let (n, vv) = (v(ev.n), v(ev.v));
                        for c in &ev.lights {
                            let what = format!(
                                "{label}: {lighting:?}/{shading:?} ({x},{y}) {} evaluation {j} light {}",
                                surface.name, c.index
                            );
                            if check_light(lighting, &m, n, vv, c, &mut seen, &what) {
                                checked += 1;
                            }
                        }
                    }
                }
            }
            assert!(
                checked > 100,
                "{label}: {lighting:?}: only {checked} lights checked"
            );
            // Every quantity the model names was compared somewhere.
            let all = quantities(lighting, &Material::default(), [0.0; 3], [0.0; 3], [0.0; 3]);
            let named: BTreeSet<_> = all.iter().map(|(name, _)| *name).collect();
            assert_eq!(seen, named, "{label}: {lighting:?}");
        }
    }
}

/// Half-Lambert's wrap reads the kd of the surface hit: the object's own,
/// Half-Lambert's default 0.5 where the scene leaves it out, and the room's
/// fixed 1 (docs/MODELS.md#the-room), and squared it is the diffuse term,
/// whose formula shows the clamp docs/MODELS.md#half-lambert gives it.
#[test]
fn half_lamberts_wrap_reads_the_surfaces_kd() {
    for kd in [Some(0.7), None] {
        let mut scene = Scene::default();
        scene.objects[0].material.kd = kd;
        scene.lights.retain(|l| l.kind != LightType::Ambient);
        let (mut object, mut room, mut clamped) = (0, 0, 0);
        let (model, phong) = (LightingModel::HalfLambert, ShadingModel::Phong);
        for (x, y, e) in explain_grid(&scene, model, phong, (W, H), (0, 0), 3) {
            let Some(surface) = &e.surface else {
                continue;
            };
            let want_kd = match surface.object {
                Some(_) => {
                    object += 1;
                    kd.unwrap_or(0.5) as f64
                }
                None => {
                    room += 1;
                    1.0
                }
            };
            let ev = &e.evaluations[0];
            for c in &ev.lights {
                let nl = dot(v(ev.n), v(c.l.unwrap()));
                let wrap = c.quantities[0].value[0] as f64;
                let what = format!("kd {kd:?} ({x},{y}) {} light {}", surface.name, c.index);
                assert!(
                    (wrap - half_lambert_wrap(nl, want_kd)).abs() < 1e-5,
                    "{what}: wrap {wrap}, N·L {nl}"
                );
                // c = max(0, (N·L)·kd + (1 − kd))² · i · Cb ⊙ Cl.
                let term = &c.terms.diffuse;
                assert_eq!(
                    term.formula.as_deref(),
                    Some("max(0, (N·L)·kd + (1 − kd))² · i · Cb ⊙ Cl")
                );
                let substituted = term.substituted.as_deref().unwrap();
                assert!(substituted.starts_with("max(0, ("), "{what}: {substituted}");
                if nl * want_kd + (1.0 - want_kd) < -1e-5 {
                    clamped += 1;
                    assert_eq!(wrap, 0.0, "{what}");
                    let note = term.note.as_deref().unwrap_or_default();
                    assert!(note.contains("negative, taken as 0"), "{what}: {note:?}");
                }
                let cb = match surface.object {
                    Some(k) => unit(scene.objects[k].material.base_colour.to_array()),
                    None => [200.0 / 255.0; 3],
                };
                let want = mul(had(had(v(c.i), cb), v(c.colour)), wrap * wrap);
                expect_close(
                    want,
                    c.terms.diffuse.value,
                    1e-5,
                    &format!("{what}: diffuse"),
                );
            }
        }
        assert!(object > 20 && room > 20, "object {object} room {room}");
        assert!(
            clamped > 0 || kd.is_none(),
            "kd {kd:?}: no wrap below 0 seen"
        );
    }
}
