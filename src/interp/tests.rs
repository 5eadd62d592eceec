//! The interpreter against independent computations: small GLSL models
//! parsed and validated by naga, run over batches, compared with the same
//! formulas in f64; every backend's lanes against the one-lane run, bit
//! for bit; the limits and the non-finite report with their lines.

use glam::Vec3;
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use naga::{Function, Handle, Module, Span};

use super::*;
use crate::lanes::{Backend, Native, Scalar};

struct Model {
    source: String,
    module: Module,
    info: ModuleInfo,
}

/// `body` in a fragment shader, parsed and validated.
fn model(body: &str) -> Model {
    let source = format!("#version 450\n{body}\nlayout(location = 0) out vec4 o;\nvoid main() {{ o = vec4(0.0); }}\n");
    let mut fe = naga::front::glsl::Frontend::default();
    let module = fe
        .parse(
            &naga::front::glsl::Options::from(naga::ShaderStage::Fragment),
            &source,
        )
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    let info = Validator::new(ValidationFlags::all(), Capabilities::empty())
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    Model {
        source,
        module,
        info,
    }
}

impl Model {
    fn function(&self, name: &str) -> Handle<Function> {
        self.module
            .functions
            .iter()
            .find(|(_, f)| f.name.as_deref() == Some(name))
            .map(|(h, _)| h)
            .unwrap_or_else(|| panic!("no function {name}"))
    }

    fn compile(&self, name: &str) -> Result<Program, InterpError> {
        Program::compile(
            &self.module,
            &self.info,
            self.function(name),
            Limits::default(),
        )
    }

    fn program(&self, name: &str) -> Program {
        self.compile(name).unwrap_or_else(|e| panic!("{name}: {e}"))
    }

    /// The line (1 = `#version`) of a span.
    fn line(&self, span: Span) -> u32 {
        span.location(&self.source).line_number
    }

    /// The line holding `text`.
    fn line_of(&self, text: &str) -> u32 {
        self.source
            .lines()
            .position(|l| l.contains(text))
            .unwrap_or_else(|| panic!("no line with {text}")) as u32
            + 1
    }
}

/// Each lane's result bits and non-finite report, for the lanes whose
/// input slots are `rows`, run in batches on backend `B`.
fn eval<B: Backend>(p: &Program, g: &Globals, rows: &[Vec<f32>]) -> Vec<(Vec<u32>, Option<Span>)> {
    let mut runner = p.runner::<B>();
    let mut inputs = Inputs::new(p);
    let mut out = Outputs::new(p);
    let mut all = Vec::new();
    for batch in rows.chunks(Program::batch::<B>()) {
        for (lane, row) in batch.iter().enumerate() {
            for (slot, &v) in row.iter().enumerate() {
                inputs.set_f32(slot, lane, v);
            }
        }
        runner
            .run(&inputs, g, batch.len(), &mut out, None)
            .unwrap_or_else(|e| panic!("{e}"));
        for lane in 0..batch.len() {
            let bits = (0..p.result_slots()).map(|s| out.bits(s, lane)).collect();
            all.push((bits, out.non_finite(lane)));
        }
    }
    all
}

fn floats(bits: &[u32]) -> Vec<f32> {
    bits.iter().map(|&b| f32::from_bits(b)).collect()
}

/// Uniform random numbers in [lo, hi).
fn uniform(next: &mut impl FnMut() -> u32, lo: f32, hi: f32) -> f32 {
    lo + (hi - lo) * ((next() >> 8) as f32 / (1u32 << 24) as f32)
}

fn unit(next: &mut impl FnMut() -> u32) -> Vec3 {
    loop {
        let v = Vec3::new(
            uniform(next, -1.0, 1.0),
            uniform(next, -1.0, 1.0),
            uniform(next, -1.0, 1.0),
        );
        if v.length() > 0.1 && v.length() < 1.0 {
            return v.normalize();
        }
    }
}

/// Rows of three unit vectors n, l, v.
fn nlv_rows(count: usize, seed: u32) -> Vec<Vec<f32>> {
    let mut next = crate::lanes::xorshift(seed);
    (0..count)
        .map(|_| {
            let (n, l, v) = (unit(&mut next), unit(&mut next), unit(&mut next));
            [n, l, v].iter().flat_map(|x| x.to_array()).collect()
        })
        .collect()
}

fn d3(row: &[f32], i: usize) -> [f64; 3] {
    [
        row[3 * i] as f64,
        row[3 * i + 1] as f64,
        row[3 * i + 2] as f64,
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalize(a: [f64; 3]) -> [f64; 3] {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

fn close(got: f32, want: f64, rel: f64) -> bool {
    (got as f64 - want).abs() <= rel * want.abs().max(1.0)
}

const BLINN_PHONG: &str = "
const float PI = 3.14159265;
float shininess = 32.0;
vec3 blinn(vec3 n, vec3 l, vec3 v) {
    vec3 h = normalize(l + v);
    float d = max(dot(n, l), 0.0);
    float s = pow(max(dot(n, h), 0.0), shininess);
    return vec3(d, d * 0.5, 0.25) + vec3(s) * (shininess + 8.0) / (8.0 * PI);
}";

#[test]
fn blinn_phong_matches_f64() {
    let m = model(BLINN_PHONG);
    let p = m.program("blinn");
    let g = Globals::by_name(&m.module, &[("shininess", Value::F32(20.0))]).unwrap();
    let rows = nlv_rows(1000, 0x1234_5678);
    for (row, (bits, bad)) in rows.iter().zip(eval::<Native>(&p, &g, &rows)) {
        let (n, l, v) = (d3(row, 0), d3(row, 1), d3(row, 2));
        let h = normalize([l[0] + v[0], l[1] + v[1], l[2] + v[2]]);
        let d = dot(n, l).max(0.0);
        let s = dot(n, h).max(0.0).powf(20.0) * 28.0 / (8.0 * std::f64::consts::PI);
        let got = floats(&bits);
        for (k, want) in [d + s, d * 0.5 + s, 0.25 + s].into_iter().enumerate() {
            assert!(
                close(got[k], want, 1e-5),
                "channel {k}: {} ≠ {want}",
                got[k]
            );
        }
        assert_eq!(bad, None);
    }
}

const GGX: &str = "
const float PI = 3.14159265;
layout(std140, binding = 0) uniform Material { float alphaG; vec3 tint; } material;
float D_GGX(float nh, float a) {
    float a2 = a * a;
    float t = nh * nh * (a2 - 1.0) + 1.0;
    return a2 / (PI * t * t);
}
float G1(float nx, float a) {
    float a2 = a * a;
    return 2.0 * nx / (nx + sqrt(a2 + (1.0 - a2) * nx * nx));
}
vec3 ggx(vec3 n, vec3 l, vec3 v) {
    float nl = dot(n, l);
    float nv = dot(n, v);
    if (nl <= 0.0 || nv <= 0.0) {
        return vec3(0.0);
    }
    vec3 h = normalize(l + v);
    float a = material.alphaG;
    float f = D_GGX(max(dot(n, h), 0.0), a) * G1(nl, a) * G1(nv, a) / (4.0 * nl * nv);
    return material.tint * f;
}";

fn ggx_globals(m: &Model, alpha: f32) -> Globals {
    let material = Value::Struct(vec![
        ("alphaG".to_string(), Value::F32(alpha)),
        (
            "tint".to_string(),
            Value::Vector(vec![Value::F32(1.0), Value::F32(0.5), Value::F32(0.25)]),
        ),
    ]);
    Globals::by_name(&m.module, &[("material", material)]).unwrap()
}

#[test]
fn walters_ggx_matches_f64_with_divergent_early_returns() {
    let m = model(GGX);
    let p = m.program("ggx");
    let g = ggx_globals(&m, 0.3);
    let rows = nlv_rows(2000, 0x9e37_79b9);
    let (mut lit, mut dark) = (0, 0);
    for (row, (bits, bad)) in rows.iter().zip(eval::<Native>(&p, &g, &rows)) {
        let (n, l, v) = (d3(row, 0), d3(row, 1), d3(row, 2));
        let (nl, nv) = (dot(n, l), dot(n, v));
        let got = floats(&bits);
        assert_eq!(bad, None);
        if nl <= 0.0 || nv <= 0.0 {
            dark += 1;
            assert_eq!(got, [0.0; 3]);
            continue;
        }
        lit += 1;
        let h = normalize([l[0] + v[0], l[1] + v[1], l[2] + v[2]]);
        let a2 = 0.09f64;
        let nh = dot(n, h).max(0.0);
        let t = nh * nh * (a2 - 1.0) + 1.0;
        let dd = a2 / (std::f64::consts::PI * t * t);
        let g1 = |x: f64| 2.0 * x / (x + (a2 + (1.0 - a2) * x * x).sqrt());
        let f = dd * g1(nl) * g1(nv) / (4.0 * nl * nv);
        for (k, tint) in [1.0, 0.5, 0.25].into_iter().enumerate() {
            // Near grazing angles 1/(nl·nv) magnifies f32's rounding.
            let rel = 1e-5 / (nl * nv).min(1.0);
            assert!(close(got[k], f * tint, rel), "{} ≠ {}", got[k], f * tint);
        }
    }
    assert!(lit > 100 && dark > 100, "{lit} lit, {dark} dark");
}

const LOOPS: &str = "
float series(float x) {
    float s = 0.0;
    float t = 1.0;
    for (int i = 1; i < 30; i++) {
        s += t;
        t *= x / float(i);
    }
    return s;
}
float triangle(float x) {
    int n = int(x);
    float s = 0.0;
    int i = 0;
    while (true) {
        if (i >= n) { break; }
        i++;
        if (i % 3 == 0) { continue; }
        s += float(i);
    }
    return s;
}
float spin(float x) {
    float s = 0.0;
    while (x > -1.0) {
        s += x;
    }
    return s;
}";

#[test]
fn loops_sum_series_and_stop_per_lane() {
    let m = model(LOOPS);
    let series = m.program("series");
    let rows: Vec<Vec<f32>> = (0..300).map(|i| vec![i as f32 * 0.01 - 1.0]).collect();
    for (row, (bits, _)) in rows
        .iter()
        .zip(eval::<Native>(&series, &Globals::default(), &rows))
    {
        let x = row[0] as f64;
        let (mut s, mut t) = (0.0f64, 1.0f64);
        for i in 1..30 {
            s += t;
            t *= x / i as f64;
        }
        assert!(close(f32::from_bits(bits[0]), s, 1e-6), "series({x})");
    }
    // Each lane its own number of iterations, with break and continue.
    let tri = m.program("triangle");
    let rows: Vec<Vec<f32>> = (0..200).map(|i| vec![(i % 70) as f32 + 0.5]).collect();
    for (row, (bits, _)) in rows
        .iter()
        .zip(eval::<Native>(&tri, &Globals::default(), &rows))
    {
        let n = row[0] as i64;
        let want: i64 = (1..=n).filter(|i| i % 3 != 0).sum();
        assert_eq!(f32::from_bits(bits[0]), want as f32, "triangle({n})");
    }
}

#[test]
fn an_endless_loop_is_too_slow_at_its_line() {
    let m = model(LOOPS);
    let p = m.program("spin");
    let mut runner = p.runner::<Native>();
    let mut inputs = Inputs::new(&p);
    let mut out = Outputs::new(&p);
    inputs.set_f32(0, 0, 1.0);
    match runner.run(&inputs, &Globals::default(), 1, &mut out, None) {
        Err(InterpError::TooSlow { span, limit }) => {
            assert_eq!(m.line(span), m.line_of("while (x > -1.0)"));
            assert_eq!(limit, Limits::default().max_loop_iterations);
        }
        other => panic!("not too slow: {other:?}"),
    }
    // A lane that leaves at once does not: the loop ends with the batch.
    inputs.set_f32(0, 0, -2.0);
    runner
        .run(&inputs, &Globals::default(), 1, &mut out, None)
        .unwrap();
    assert_eq!(out.f32(0, 0), 0.0);
}

const BRANCHES: &str = "
float branchy(float x) {
    if (x < 0.0) {
        return -1.0;
    }
    float y = x;
    if (x > 0.5) {
        if (x > 0.75) { y = 3.0; } else { y = 2.0; }
    } else {
        y = 1.0;
        return y * 10.0;
    }
    return y;
}
int picked(int k) {
    int r = 0;
    switch (k) {
        case 0: r = 10; break;
        case 1: r = 20;
        case 2: r += 5; break;
        default: r = -1;
    }
    return r;
}
float table(float x) {
    float arr[4] = float[4](1.0, 2.0, 3.0, 4.0);
    int i = int(x) % 4;
    arr[i] = x;
    return arr[3 - i] + arr[i] * 10.0;
}";

#[test]
fn nested_ifs_and_early_returns_diverge_per_lane() {
    let m = model(BRANCHES);
    let p = m.program("branchy");
    let rows: Vec<Vec<f32>> = (0..100).map(|i| vec![i as f32 * 0.02 - 0.5]).collect();
    for (row, (bits, _)) in rows
        .iter()
        .zip(eval::<Native>(&p, &Globals::default(), &rows))
    {
        let x = row[0];
        let want = if x < 0.0 {
            -1.0
        } else if x > 0.75 {
            3.0
        } else if x > 0.5 {
            2.0
        } else {
            10.0
        };
        assert_eq!(f32::from_bits(bits[0]), want, "branchy({x})");
    }
}

#[test]
fn switches_fall_through_and_arrays_take_indices_per_lane() {
    let m = model(BRANCHES);
    let p = m.program("picked");
    let rows: Vec<Vec<f32>> = (-2..6).map(|k| vec![f32::from_bits(k as u32)]).collect();
    for (row, (bits, _)) in rows
        .iter()
        .zip(eval::<Native>(&p, &Globals::default(), &rows))
    {
        let k = row[0].to_bits() as i32;
        let want = match k {
            0 => 10,
            1 => 25,
            2 => 5,
            _ => -1,
        };
        assert_eq!(bits[0] as i32, want, "picked({k})");
    }
    let p = m.program("table");
    let rows: Vec<Vec<f32>> = (0..40).map(|i| vec![i as f32 * 0.5]).collect();
    for (row, (bits, _)) in rows
        .iter()
        .zip(eval::<Native>(&p, &Globals::default(), &rows))
    {
        let x = row[0];
        let i = (x as i32 % 4) as usize;
        let mut arr = [1.0f32, 2.0, 3.0, 4.0];
        arr[i] = x;
        assert_eq!(
            f32::from_bits(bits[0]),
            arr[3 - i] + arr[i] * 10.0,
            "table({x})"
        );
    }
}

const STRUCTS: &str = "
struct LightSample { vec3 l; float scale; bool ok; };
struct Local { vec3 n; vec3 l; vec3 v; float nl; float nv; vec3 light; };
LightSample sample_light(vec3 l, float s) {
    if (s < 0.0) {
        return LightSample(vec3(0.0), 0.0, false);
    }
    return LightSample(normalize(l), s * 2.0, true);
}
vec3 diffuse_term(Local loc) {
    LightSample ls = sample_light(loc.l, loc.nl);
    if (!ls.ok) {
        return vec3(-1.0);
    }
    return ls.l * ls.scale + loc.light * loc.nv;
}
float converted(float x) {
    int i = int(x);
    uint u = uint(abs(x));
    return max(0, x) + float(i) / 2 + 2 / (1 + x * x) + float(u);
}";

#[test]
fn structs_are_returned_and_passed_by_member() {
    let m = model(STRUCTS);
    let p = m.program("diffuse_term");
    let (l, nl, nv, light) = (
        p.slot(0, &["l"]).unwrap(),
        p.slot(0, &["nl"]).unwrap(),
        p.slot(0, &["nv"]).unwrap(),
        p.slot(0, &["light"]).unwrap(),
    );
    assert_eq!(p.slot_type(0, &["light"]).as_deref(), Some("vec3"));
    assert_eq!((l, nl, nv, light), (3, 9, 10, 11));
    let mut next = crate::lanes::xorshift(0xdead_beef);
    let rows: Vec<Vec<f32>> = (0..300)
        .map(|_| (0..14).map(|_| uniform(&mut next, -2.0, 2.0)).collect())
        .collect();
    for (row, (bits, _)) in rows
        .iter()
        .zip(eval::<Native>(&p, &Globals::default(), &rows))
    {
        let got = floats(&bits);
        let s = row[nl] as f64;
        if s < 0.0 {
            assert_eq!(got, [-1.0; 3]);
            continue;
        }
        let lv = normalize(d3(row, 1));
        for k in 0..3 {
            let want = lv[k] * s * 2.0 + row[light + k] as f64 * row[nv] as f64;
            assert!(close(got[k], want, 1e-6), "{} ≠ {want}", got[k]);
        }
    }
}

#[test]
fn ints_convert_to_floats_as_glsl_says() {
    let m = model(STRUCTS);
    let p = m.program("converted");
    let rows: Vec<Vec<f32>> = (0..200).map(|i| vec![i as f32 * 0.37 - 30.0]).collect();
    for (row, (bits, _)) in rows
        .iter()
        .zip(eval::<Native>(&p, &Globals::default(), &rows))
    {
        let x = row[0] as f64;
        let want = x.max(0.0) + x.trunc() / 2.0 + 2.0 / (1.0 + x * x) + x.abs().trunc();
        assert!(close(f32::from_bits(bits[0]), want, 1e-6), "converted({x})");
    }
}

const NON_FINITE: &str = "
float divided(float x) {
    float a = x - x;
    float b = 1.0 / a;
    return b * 2.0;
}
float guarded(float x) {
    float b = 1.0 / x;
    if (x == 0.0) { b = 0.0; }
    int k = int(x) / int(x - x);
    return b + float(k % (k - k));
}";

#[test]
fn a_division_by_zero_is_reported_at_its_line() {
    let m = model(NON_FINITE);
    let p = m.program("divided");
    let rows = vec![vec![1.0], vec![f32::INFINITY]];
    let out = eval::<Native>(&p, &Globals::default(), &rows);
    assert_eq!(f32::from_bits(out[0].0[0]), f32::INFINITY);
    let span = out[0].1.expect("reported");
    assert_eq!(m.line(span), m.line_of("1.0 / a"));
    // ∞ − ∞ is NaN already at the line before.
    assert_eq!(m.line(out[1].1.expect("reported")), m.line_of("x - x"));
    // Integer division by zero does not trap, and a non-finite value the
    // code discards is not reported.
    let p = m.program("guarded");
    let rows = vec![vec![0.0], vec![4.0]];
    let out = eval::<Native>(&p, &Globals::default(), &rows);
    assert_eq!(f32::from_bits(out[0].0[0]), 0.0);
    assert_eq!(out[0].1, None);
    assert_eq!(f32::from_bits(out[1].0[0]), 0.25);
}

#[test]
fn unsupported_constructs_are_refused_with_their_line() {
    let m = model(
        "
float slope(float x) {
    return dFdx(x) * 2.0;
}
mat2 twice(mat2 a) { return a * 2.0; }",
    );
    match m.compile("slope") {
        Err(InterpError::Unsupported { what, span }) => {
            assert!(what.contains("derivatives"), "{what}");
            assert_eq!(m.line(span), m.line_of("dFdx"));
        }
        other => panic!("{other:?}"),
    }
    match m.compile("twice") {
        Err(InterpError::Unsupported { what, .. }) => assert!(what.contains("matrices"), "{what}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn globals_are_checked_by_name_and_type() {
    let m = model(GGX);
    assert!(matches!(
        Globals::by_name(&m.module, &[("alpha", Value::F32(0.1))]),
        Err(InterpError::BadInput { field, .. }) if field == "alpha"
    ));
    let wrong = Value::Struct(vec![("alphaG".to_string(), Value::I32(1))]);
    assert!(matches!(
        Globals::by_name(&m.module, &[("material", wrong)]),
        Err(InterpError::BadInput { .. })
    ));
    let p = m.program("ggx");
    let mut out = Outputs::new(&p);
    assert_eq!(
        p.run_scalar(&Inputs::new(&p), &Globals::default(), 1, &mut out, None),
        Err(InterpError::MissingGlobal {
            name: "material".to_string()
        })
    );
}

#[test]
fn a_trace_lists_stores_and_returns_in_order() {
    let m = model(GGX);
    let p = m.program("ggx");
    let g = ggx_globals(&m, 0.5);
    let mut inputs = Inputs::new(&p);
    let n = Vec3::Z;
    let l = Vec3::new(0.6, 0.0, 0.8);
    let v = Vec3::new(0.0, 0.6, 0.8);
    for (i, x) in [n, l, v].into_iter().enumerate() {
        inputs.set_vec3(3 * i, 0, x);
    }
    let mut out = Outputs::new(&p);
    let mut trace = Trace::new(0);
    p.run_scalar(&inputs, &g, 1, &mut out, Some(&mut trace))
        .unwrap();
    let names: Vec<&str> = trace.entries.iter().map(|e| e.name.as_str()).collect();
    // naga copies arguments into locals; then the learner's locals.
    let first_local = names.iter().position(|&n| n == "nl").unwrap();
    assert_eq!(
        &names[first_local..],
        [
            "nl", "nv", "h", "a", "nh", "a", "a2", "t", "D_GGX", "nx", "a", "a2", "G1", "nx", "a",
            "a2", "G1", "f"
        ],
        "{names:?}"
    );
    assert_eq!(trace.entries[first_local].value, Value::F32(0.8));
    let f = trace.entries.last().unwrap();
    assert_eq!(f.kind, TraceKind::Store);
    assert_eq!(m.line(f.span), m.line_of("float f = D_GGX"));
    let Value::F32(fv) = f.value else { panic!() };
    assert_eq!(out.vec3(0, 0), Vec3::new(1.0, 0.5, 0.25) * fv);
    // The traced run gives the bits of the untraced one.
    let mut plain = Outputs::new(&p);
    p.run_scalar(&inputs, &g, 1, &mut plain, None).unwrap();
    assert_eq!(plain.value(0), out.value(0));
}

/// Every model on backend `B` against the one-lane run, bit for bit.
#[inline(always)]
fn same_bits<B: Backend>() {
    let cases: [(&str, &[&str], usize); 5] = [
        (BLINN_PHONG, &["blinn"], 9),
        (GGX, &["ggx"], 9),
        (LOOPS, &["series", "triangle"], 1),
        (BRANCHES, &["branchy", "table"], 1),
        (STRUCTS, &["diffuse_term", "converted"], 14),
    ];
    for (source, names, _) in cases {
        let m = model(source);
        let g = if source == GGX {
            ggx_globals(&m, 0.2)
        } else {
            Globals::default()
        };
        for name in names {
            let p = m.program(name);
            let slots = p.arguments().iter().map(|a| a.ty.slots()).sum::<usize>();
            let mut next = crate::lanes::xorshift(0x0bad_cafe);
            let rows: Vec<Vec<f32>> = (0..333)
                .map(|_| (0..slots).map(|_| uniform(&mut next, -3.0, 3.0)).collect())
                .collect();
            // Any NaN is the same value (their signs follow the operand
            // order the compiler chose).
            let canon = |v: Vec<(Vec<u32>, Option<Span>)>| -> Vec<(Vec<u32>, Option<Span>)> {
                v.into_iter()
                    .map(|(b, s)| {
                        let b = b
                            .into_iter()
                            .map(|x| {
                                if f32::from_bits(x).is_nan() {
                                    0x7fc0_0000
                                } else {
                                    x
                                }
                            })
                            .collect();
                        (b, s)
                    })
                    .collect()
            };
            let lanes = canon(eval::<B>(&p, &g, &rows));
            let one = canon(eval::<Scalar>(&p, &g, &rows));
            for (i, (a, b)) in lanes.iter().zip(&one).enumerate() {
                assert_eq!(
                    a,
                    b,
                    "{name} on {}, lane {i}: {:?}",
                    std::any::type_name::<B>(),
                    rows[i]
                );
            }
        }
    }
}

#[test]
fn every_backend_gives_the_one_lane_bits() {
    crate::lanes::on_every_backend!(same_bits);
}

/// A quick measurement, not a test (`cargo test --lib interp_speed --
/// --ignored --nocapture`): the Blinn-Phong and GGX programs over a
/// 1280×720 frame's worth of lanes on this CPU's lanes.
#[test]
#[ignore]
fn interp_speed() {
    for (source, name) in [(BLINN_PHONG, "blinn"), (GGX, "ggx")] {
        let m = model(source);
        let p = m.program(name);
        let g = if source == GGX {
            ggx_globals(&m, 0.3)
        } else {
            Globals::default()
        };
        let rows = nlv_rows(4096, 0x1357_9bdf);
        let lanes = 1280 * 720;
        let cpu = crate::lanes::Cpu::detect();
        let mut sum = 0.0f32;
        let start = std::time::Instant::now();
        p.run_batches(
            cpu,
            &g,
            lanes,
            |first, n, inputs| {
                for lane in 0..n {
                    let row = &rows[(first + lane) % rows.len()];
                    for (slot, &v) in row.iter().enumerate() {
                        inputs.set_f32(slot, lane, v);
                    }
                }
            },
            |_, n, out| {
                for lane in 0..n {
                    sum += out.f32(0, lane);
                }
            },
        )
        .unwrap();
        let t = start.elapsed();
        println!(
            "{name}: {} instructions, {lanes} lanes on {} in {:.1} ms ({:.1} ns per lane, checksum {sum})",
            p.instructions(),
            cpu.isa().name(),
            t.as_secs_f64() * 1e3,
            t.as_secs_f64() * 1e9 / lanes as f64
        );
    }
}
