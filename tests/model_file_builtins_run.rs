//! Every built-in model's own model file (`lightlab model show NAME`), run
//! by the interpreter, gives the built-in's terms: the same three terms at
//! random normals, light and view directions, materials and lights, as the
//! native lane code computes them (`lighting::evaluate`). So the model-file
//! format, the front end, the interpreter and the exported shader code
//! (whose term bodies the files carry) all compute what the renderer does.

use glam::Vec3;
use lightlab::interp::{Globals, Inputs, Limits, Outputs, Program, Value};
use lightlab::lighting::params::ParamValue;
use lightlab::lighting::{
    evaluate, Colour, Falloff, LightSource, LightType, LightingModel, Material, Param, ParamKind,
    PreparedLight, PreparedMaterial, PreparedValue,
};
use lightlab::model_file::{builtin_source, Entries, ModelFile};

/// xorshift32: deterministic, so a failure repeats.
struct Rng(u32);

impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 17;
        self.0 ^= self.0 << 5;
        (self.0 >> 8) as f32 / (1u32 << 24) as f32
    }

    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next()
    }

    fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            if (0.05..=1.0).contains(&v.length_squared()) {
                return v.normalize();
            }
        }
    }

    fn colour(&mut self) -> Colour {
        let mut c = || (self.next() * 255.99) as u8;
        Colour::new(c(), c(), c())
    }
}

/// A material with every parameter drawn from its whole range.
fn random_material(rng: &mut Rng) -> Material {
    let mut m = Material::default();
    for p in Param::ALL {
        let s = p.spec();
        let v = match s.kind {
            ParamKind::Number => ParamValue::Number(rng.range(s.min, s.max)),
            ParamKind::Integer => ParamValue::Integer(rng.range(s.min, s.max + 0.999) as u32),
            ParamKind::Colour => ParamValue::Colour(rng.colour().to_array()),
        };
        m.set(p, v);
    }
    m
}

/// The `material` global of a model file: the prepared value of each
/// parameter the model reads, under its scene-file key.
fn material_global(model: LightingModel, m: &PreparedMaterial) -> Value {
    let members = model
        .descriptor()
        .params
        .iter()
        .map(|&p| {
            let v = match m.value(p) {
                PreparedValue::Number(x) => Value::F32(x),
                PreparedValue::Integer(n) => Value::I32(n),
                PreparedValue::Colour(c) => {
                    Value::Vector(c.to_array().iter().map(|&x| Value::F32(x)).collect())
                }
            };
            (p.key().to_string(), v)
        })
        .collect();
    Value::Struct(members)
}

/// Whether `got` is `want` within what f32 rounding in another order
/// gives: 2·10⁻⁴ of the larger of 1 and the value, per channel.
fn close(got: Vec3, want: Vec3) -> bool {
    (got - want)
        .abs()
        .cmple(Vec3::splat(2e-4) * want.abs().max(Vec3::ONE))
        .all()
}

#[test]
fn every_builtin_model_file_computes_the_builtins_terms() {
    const SAMPLES: usize = 1500;
    for model in LightingModel::ALL {
        let file = ModelFile::parse(&builtin_source(model), format!("{}.model", model.name()))
            .unwrap_or_else(|e| panic!("{}: its own file does not load: {e}", model.name()));
        let Entries::Terms {
            ambient,
            diffuse,
            specular,
        } = file.entries
        else {
            panic!(
                "{}: a built-in's file is of lightlab's own format",
                model.name()
            );
        };
        let compile = |f: Option<naga::Handle<naga::Function>>| {
            f.map(|f| Program::compile(&file.module, &file.info, f, Limits::default()).unwrap())
        };
        let programs = [compile(ambient), compile(diffuse), compile(specular)];
        let mut rng = Rng(0x9e37_79b9 ^ model.index() as u32);
        let (mut agree, mut worst) = (0, String::new());
        for sample in 0..SAMPLES {
            let material = random_material(&mut rng);
            let m = PreparedMaterial::new(&material, model);
            let (n, l, v) = (rng.unit(), rng.unit(), rng.unit());
            let light = PreparedLight::new(&LightSource {
                kind: LightType::Directional,
                position: Vec3::ZERO,
                direction: -l,
                colour: rng.colour(),
                intensity: Vec3::new(
                    rng.range(0.1, 2.0),
                    rng.range(0.1, 2.0),
                    rng.range(0.1, 2.0),
                ),
                angle: 30.0,
                falloff: Falloff::None,
            });
            let (want, s) = evaluate(model, &m, &light, Vec3::ZERO, n, v);
            let s = s.expect("a directional light is defined everywhere");
            let globals =
                Globals::by_name(&file.module, &[("material", material_global(model, &m))])
                    .unwrap();
            let mut got = [Vec3::ZERO; 3];
            for (term, program) in programs.iter().enumerate() {
                let Some(p) = program else { continue };
                let mut inputs = Inputs::new(p);
                let slot =
                    |name: &str| p.slot(0, &[name]).unwrap_or_else(|| panic!("Local.{name}"));
                inputs.set_vec3(slot("n"), 0, n);
                inputs.set_vec3(slot("l"), 0, s.l);
                inputs.set_vec3(slot("v"), 0, v);
                inputs.set_f32(slot("nl"), 0, n.dot(s.l));
                inputs.set_f32(slot("nv"), 0, n.dot(v));
                inputs.set_vec3(slot("light"), 0, s.i * light.colour);
                let mut out = Outputs::new(p);
                p.run_scalar(&inputs, &globals, 1, &mut out, None).unwrap();
                got[term] = match out.non_finite(0) {
                    Some(_) => Vec3::ZERO,
                    None => out.vec3(0, 0),
                };
            }
            let want = [want.ambient, want.diffuse, want.specular];
            if (0..3).all(|t| close(got[t], want[t])) {
                agree += 1;
            } else if worst.is_empty() {
                worst = format!(
                    "sample {sample}: N {n}, L {}, V {v}, {material:?}: file {got:?}, built-in {want:?}",
                    s.l
                );
            }
        }
        // Toon's bands and hard highlight are steps, where the last bit
        // of N·H may fall either side; everywhere else the two agree.
        let need = SAMPLES * 995 / 1000;
        assert!(
            agree >= need,
            "{}: {agree} of {SAMPLES} samples agree, fewer than {need}; first: {worst}",
            model.name()
        );
    }
}
