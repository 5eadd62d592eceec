//! The lighting models as shader code, for `lightlab export`
//! (`docs/EXPORT.md`).
//!
//! Each model's terms are written once, as the bodies of three functions
//! in a small subset of GLSL that reads the same in WGSL once its
//! declarations are rewritten ([`crate::export::dialect`]): statements are
//! `TYPE name = expression;` (never assigned again), `if (condition) {
//! return …; }` and `return …;`; the types are `float`, `int`, `bool`,
//! `vec3` and the structs below; no ternaries, loops or `out` parameters.
//! The export tests validate every model's code in both languages.
//!
//! What the bodies see (`docs/MODELS.md#notation`): `x`, a [`LOCAL`]
//! (`x.n` N, `x.l` L, `x.v` V, `x.nl` N·L, `x.nv` N·V, `x.light` = i ⊙ Cl),
//! and the uniform `material` (`base_colour` Cb, `spec_colour` Cs, `ka`,
//! `kd`, `ks`, `alpha`, `roughness`, `minnaert_k`, `bands`, `cool_colour`,
//! `warm_colour`).

/// One model's shader code: helper functions, then the body of each term
/// function it has (`None` where [`super::Descriptor::formulas`] has no
/// such term; the term is then 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShaderTerms {
    /// Functions the bodies call (may be empty).
    pub helpers: &'static str,
    /// The body of `vec3 ambient_term(Local x)`.
    pub ambient: Option<&'static str>,
    /// The body of `vec3 diffuse_term(Local x)`.
    pub diffuse: Option<&'static str>,
    /// The body of `vec3 specular_term(Local x)`.
    pub specular: Option<&'static str>,
}

/// The geometry of one light at a point: what every term is a function of.
pub const LOCAL: &str = "\
// The geometry of one light at a point p (docs/MODELS.md#notation).
struct Local {
    vec3 n;      // N, the unit normal at p
    vec3 l;      // L, the unit vector from p towards the light
    vec3 v;      // V, the unit vector from p towards the eye
    float nl;    // N·L, not clamped
    float nv;    // N·V, not clamped
    vec3 light;  // i ⊙ Cl: the light's intensity at p times its colour, per channel
};

// Where a light is defined at p: L and the scale of its intensity,
// i = I · scale (docs/MODELS.md#lights).
struct LightSample {
    vec3 l;
    float scale;
    bool defined;
};
";

/// What every model's terms may call: π, the power with 0^0 = 1, R, H and
/// Schlick's Fresnel term (model files see these too, `docs/MODEL_FILES.md`).
pub const SHARED: &str = "\
const float PI = 3.14159265;

// max(0, x)^alpha, with 0^0 = 1.
float power(float x, int alpha) {
    if (alpha <= 0) { return 1.0; }
    return pow(max(x, 0.0), float(alpha));
}

// x^e for x ≥ 0, with 0^0 = 1 and 0^e = 0 for e > 0.
float power_f(float x, float e) {
    if (e == 0.0) { return 1.0; }
    if (x <= 0.0) { return 0.0; }
    return pow(x, e);
}

// v / |v|, or 0 where v is 0.
vec3 normalize_or_zero(vec3 v) {
    float len2 = dot(v, v);
    if (len2 <= 0.0) { return vec3(0.0); }
    return v * inversesqrt(len2);
}

// R = 2(N·L)N − L, the mirror direction of L.
vec3 mirror(Local x) {
    return 2.0 * x.nl * x.n - x.l;
}

// H = normalize(L + V), the half vector (0 where L = −V).
vec3 half_vector(Local x) {
    return normalize_or_zero(x.l + x.v);
}

// Schlick's Fresnel term F = Cs + (1 − Cs)(1 − V·H)⁵, per channel.
vec3 schlick(vec3 cs, float vh) {
    float f = max(1.0 - vh, 0.0);
    return cs + (1.0 - cs) * (f * f * f * f * f);
}
";

/// The light intensity i(p) of `docs/MODELS.md#lights`, for the exported
/// shaders' sum over the lights (after [`SHARED`]).
pub const LIGHTS: &str = "\
// The kinds of light and of distance falloff (docs/MODELS.md#lights).
const int AMBIENT = 0;
const int POINT = 1;
const int SPOT = 2;
const int DIRECTIONAL = 3;
const int INVERSE_SQUARE = 0;
const int INVERSE_LINEAR = 1;
const int NO_FALLOFF = 2;

// The distance attenuation from r = 1/d: 1/d², 1/d or 1.
float attenuation(int falloff, float r) {
    if (falloff == INVERSE_SQUARE) { return r * r; }
    if (falloff == INVERSE_LINEAR) { return r; }
    return 1.0;
}

// A spotlight's cone factor clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1),
// θ the angle between the spot's direction and the light's path to p; 1 for other lights.
float cone(Light light, vec3 l) {
    if (light.kind != SPOT) { return 1.0; }
    return clamp((-dot(l, light.direction) - light.cos_outer) * light.cone_scale, 0.0, 1.0);
}

// L and i(p) / I at p: directional lights shine along their direction with
// no falloff; point and spot lights fall off with distance, and are not
// defined at their own position.
LightSample sample_light(Light light, vec3 p) {
    if (light.kind == DIRECTIONAL) { return LightSample(-light.direction, 1.0, true); }
    vec3 to_light = light.position - p;
    float d2 = dot(to_light, to_light);
    if (d2 <= 1e-12) { return LightSample(vec3(0.0), 0.0, false); }
    float r = inversesqrt(d2);
    vec3 l = to_light * r;
    return LightSample(l, attenuation(light.falloff, r) * cone(light, l), true);
}
";

/// The ambient term of the models with an ambient coefficient:
/// ka · i · Cb ⊙ Cl.
pub const CLASSIC_AMBIENT: &str = "\
    return material.ka * material.base_colour * x.light;";

/// The diffuse term of the models built on Lambert:
/// kd · max(0, N·L) · i · Cb ⊙ Cl.
pub const CLASSIC_DIFFUSE: &str = "\
    return material.kd * max(0.0, x.nl) * material.base_colour * x.light;";
