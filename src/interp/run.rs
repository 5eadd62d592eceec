//! Running a [`Program`] over a batch of lanes: the inputs, globals and
//! outputs of a run, the trace, and the loop that dispatches each
//! instruction once for the whole batch.

use glam::Vec3;
use naga::{Handle, Module, Span};

use super::math;
use super::program::{Cmp, Code, Cvt, Op, Program, Reg, TraceKind, EXEC, F1, F2, F3, I1, I2};
use super::value::{Kind, Ty, Value};
use super::{InterpError, Limits};
use crate::lanes::{Backend, Cpu, OnLanes, Scalar, F8, M8, MAX_LANES};

/// Registers per value of a batch: a batch is `CHUNKS` lane values.
pub(crate) const CHUNKS: usize = 8;

/// The most lanes of one run: `CHUNKS` values of the widest backend.
pub const MAX_BATCH: usize = CHUNKS * MAX_LANES;

type Lanes<B> = [F8<B>; CHUNKS];

/// The program's arguments for each lane of a run, slot by slot (see
/// [`Program::arguments`]): floats as themselves, integers and booleans by
/// the setters for them.
#[derive(Debug, Clone)]
pub struct Inputs {
    slots: usize,
    data: Vec<f32>,
}

impl Inputs {
    /// Zeroed inputs for `program`'s arguments.
    pub fn new(program: &Program) -> Inputs {
        Inputs {
            slots: program.input_slots,
            data: vec![0.0; program.input_slots * MAX_BATCH],
        }
    }

    /// Slot `slot` of lane `lane` (below [`MAX_BATCH`]).
    pub fn set_f32(&mut self, slot: usize, lane: usize, v: f32) {
        self.data[slot * MAX_BATCH + lane] = v;
    }

    /// Slots `slot`, `slot + 1`, `slot + 2` of lane `lane`: a vec3.
    pub fn set_vec3(&mut self, slot: usize, lane: usize, v: Vec3) {
        for (i, c) in v.to_array().into_iter().enumerate() {
            self.set_f32(slot + i, lane, c);
        }
    }

    /// An `int` slot.
    pub fn set_i32(&mut self, slot: usize, lane: usize, v: i32) {
        self.set_f32(slot, lane, f32::from_bits(v as u32));
    }

    /// A `uint` slot.
    pub fn set_u32(&mut self, slot: usize, lane: usize, v: u32) {
        self.set_f32(slot, lane, f32::from_bits(v));
    }

    /// A `bool` slot.
    pub fn set_bool(&mut self, slot: usize, lane: usize, v: bool) {
        self.set_f32(slot, lane, f32::from_bits(if v { u32::MAX } else { 0 }));
    }
}

/// The values of a module's global variables for a run, by name: uniforms
/// (model parameters, a `material` block) must all be given; private
/// globals not given start from their initialisers.
#[derive(Debug, Clone, Default)]
pub struct Globals {
    values: Vec<(Handle<naga::GlobalVariable>, Vec<u32>)>,
}

impl Globals {
    /// The globals named in `values`, each checked against the module's
    /// declaration: an unknown name or a value of another type is an error
    /// naming it.
    pub fn by_name(module: &Module, values: &[(&str, Value)]) -> Result<Globals, InterpError> {
        let mut out = Globals::default();
        for (name, v) in values {
            let found = module.global_variables.iter().find(|(_, g)| {
                g.name.as_deref() == Some(*name)
                    && matches!(
                        g.space,
                        naga::AddressSpace::Private | naga::AddressSpace::Uniform
                    )
            });
            let Some((h, g)) = found else {
                let names: Vec<&str> = module
                    .global_variables
                    .iter()
                    .filter_map(|(_, g)| g.name.as_deref())
                    .collect();
                return Err(InterpError::BadInput {
                    field: name.to_string(),
                    value: v.to_string(),
                    rule: format!(
                        "is not a global variable of the module (it has: {})",
                        names.join(", ")
                    ),
                });
            };
            let inner = &module
                .types
                .get_handle(g.ty)
                .map_err(|_| InterpError::BadInput {
                    field: name.to_string(),
                    value: v.to_string(),
                    rule: "has a type the module lacks".to_string(),
                })?
                .inner;
            let ty =
                Ty::of(module, inner, &Limits::default()).map_err(|w| InterpError::BadInput {
                    field: name.to_string(),
                    value: v.to_string(),
                    rule: format!("is of a type the interpreter cannot hold ({w})"),
                })?;
            let mut bits = Vec::with_capacity(ty.slots());
            ty.bits_of(v, name, &mut bits)?;
            out.values.retain(|(o, _)| *o != h);
            out.values.push((h, bits));
        }
        Ok(out)
    }

    fn get(&self, h: Handle<naga::GlobalVariable>) -> Option<&[u32]> {
        self.values
            .iter()
            .find(|(o, _)| *o == h)
            .map(|(_, b)| b.as_slice())
    }
}

/// The function's result for each lane of the last run, and which lanes'
/// results are not finite.
#[derive(Debug, Clone)]
pub struct Outputs {
    ty: Option<Ty>,
    kinds: Vec<Kind>,
    data: Vec<u32>,
    non_finite: Vec<Option<Span>>,
    lanes: usize,
}

impl Outputs {
    /// Outputs for `program`'s result.
    pub fn new(program: &Program) -> Outputs {
        let ty = program.result.as_ref().map(|(t, _)| t.clone());
        let mut kinds = Vec::new();
        if let Some(t) = &ty {
            t.kinds(&mut kinds);
        }
        Outputs {
            data: vec![0; kinds.len() * MAX_BATCH],
            ty,
            kinds,
            non_finite: vec![None; MAX_BATCH],
            lanes: 0,
        }
    }

    /// The lanes of the last run.
    pub fn lanes(&self) -> usize {
        self.lanes
    }

    /// Result slot `slot` of lane `lane`, as a float.
    pub fn f32(&self, slot: usize, lane: usize) -> f32 {
        f32::from_bits(self.bits(slot, lane))
    }

    /// Result slot `slot` of lane `lane`, as bits.
    pub fn bits(&self, slot: usize, lane: usize) -> u32 {
        self.data[slot * MAX_BATCH + lane]
    }

    /// Result slots `slot..slot + 3` of lane `lane`: a vec3 (slot 0 for a
    /// function returning one).
    pub fn vec3(&self, slot: usize, lane: usize) -> Vec3 {
        Vec3::new(
            self.f32(slot, lane),
            self.f32(slot + 1, lane),
            self.f32(slot + 2, lane),
        )
    }

    /// The whole result of lane `lane` (`None` for a void function).
    pub fn value(&self, lane: usize) -> Option<Value> {
        let bits: Vec<u32> = (0..self.kinds.len()).map(|s| self.bits(s, lane)).collect();
        self.ty.as_ref().map(|t| t.value(&bits))
    }

    /// Where lane `lane`'s result has a float that is NaN or infinite: the
    /// span of the first instruction whose value was not finite in that
    /// lane (undefined where none was: a non-finite argument returned as
    /// it came). `None` where the result is finite.
    pub fn non_finite(&self, lane: usize) -> Option<Span> {
        self.non_finite.get(lane).copied().flatten()
    }
}

/// One record of a [`Trace`].
#[derive(Debug, Clone, PartialEq)]
pub struct TraceEntry {
    /// A store or a return.
    pub kind: TraceKind,
    /// The variable's or the function's name.
    pub name: String,
    /// Where in the source: the store statement or the call.
    pub span: Span,
    /// The variable's value after the store, or the returned value.
    pub value: Value,
}

/// What one lane of a run did, in the order it did it: every store to a
/// named local variable and every call's return.
#[derive(Debug, Clone, Default)]
pub struct Trace {
    /// The lane recorded.
    pub lane: usize,
    /// The records, at most [`Limits::max_trace_entries`].
    pub entries: Vec<TraceEntry>,
    /// Whether records were left out past that limit.
    pub truncated: bool,
}

impl Trace {
    /// An empty trace of lane `lane`.
    pub fn new(lane: usize) -> Trace {
        Trace {
            lane,
            ..Trace::default()
        }
    }
}

/// A program's registers for runs on backend `B`, kept from run to run.
#[derive(Debug)]
pub struct Runner<'p, B: Backend> {
    program: &'p Program,
    regs: Vec<Lanes<B>>,
    counts: Vec<u64>,
}

impl Program {
    /// A runner of this program on backend `B`: its registers, with the
    /// constants computed.
    pub(crate) fn runner<B: Backend>(&self) -> Runner<'_, B> {
        let mut r = Runner {
            program: self,
            regs: vec![[F8::splat(0.0); CHUNKS]; self.registers],
            counts: vec![0; self.loops.len()],
        };
        // The prologue has no loops and no trace points: it cannot fail.
        let _ = r.exec(&self.prologue, CHUNKS, false, None, None);
        r
    }

    /// The lanes of one run on backend `B`.
    pub(crate) fn batch<B: Backend>() -> usize {
        CHUNKS * B::LANES
    }

    /// Runs the program for `lanes` lanes on `cpu`'s eight-lane registers,
    /// in batches: `fill(first, n, inputs)` sets lanes `0..n` of `inputs`
    /// to the arguments of lanes `first..first + n`, and `take(first, n,
    /// outputs)` reads their results. The batches are [`MAX_BATCH`] lanes
    /// or fewer.
    pub fn run_batches(
        &self,
        cpu: Cpu,
        globals: &Globals,
        lanes: usize,
        fill: impl FnMut(usize, usize, &mut Inputs),
        take: impl FnMut(usize, usize, &Outputs),
    ) -> Result<(), InterpError> {
        struct Job<'a, F, T> {
            program: &'a Program,
            globals: &'a Globals,
            lanes: usize,
            fill: F,
            take: T,
        }
        impl<F, T> OnLanes for Job<'_, F, T>
        where
            F: FnMut(usize, usize, &mut Inputs),
            T: FnMut(usize, usize, &Outputs),
        {
            type Output = Result<(), InterpError>;
            #[inline(always)]
            fn run<S: Backend, W: Backend>(mut self) -> Self::Output {
                let mut runner = self.program.runner::<S>();
                let mut inputs = Inputs::new(self.program);
                let mut out = Outputs::new(self.program);
                let batch = Program::batch::<S>();
                let mut first = 0;
                while first < self.lanes {
                    let n = batch.min(self.lanes - first);
                    (self.fill)(first, n, &mut inputs);
                    runner.run(&inputs, self.globals, n, &mut out, None)?;
                    (self.take)(first, n, &out);
                    first += n;
                }
                Ok(())
            }
        }
        cpu.run8(Job {
            program: self,
            globals,
            lanes,
            fill,
            take,
        })
    }

    /// Runs the program for lanes `0..n` of `inputs` (at most 8) one lane
    /// at a time, as `explain` does, recording `trace.lane` into `trace`
    /// where given: the same bits as every batch gives.
    pub fn run_scalar(
        &self,
        inputs: &Inputs,
        globals: &Globals,
        n: usize,
        out: &mut Outputs,
        trace: Option<&mut Trace>,
    ) -> Result<(), InterpError> {
        self.runner::<Scalar>().run(inputs, globals, n, out, trace)
    }
}

impl<B: Backend> Runner<'_, B> {
    /// Runs the program for lanes `0..n` (at most [`Program::batch`]) of
    /// `inputs`, with `globals`, into `out`; records lane `trace.lane` into
    /// `trace` where given. A loop past the limits is
    /// [`InterpError::TooSlow`]; a result that is not finite is reported in
    /// `out` per lane, not as an error.
    #[inline(always)]
    pub(crate) fn run(
        &mut self,
        inputs: &Inputs,
        globals: &Globals,
        n: usize,
        out: &mut Outputs,
        trace: Option<&mut Trace>,
    ) -> Result<(), InterpError> {
        let p = self.program;
        let batch = Program::batch::<B>();
        if n > batch {
            return Err(InterpError::BadInput {
                field: "lanes".to_string(),
                value: n.to_string(),
                rule: format!("must be at most {batch} on this instruction set"),
            });
        }
        if inputs.slots != p.input_slots
            || out.kinds.len() != p.result.as_ref().map_or(0, |(t, _)| t.slots())
        {
            return Err(InterpError::BadInput {
                field: "inputs".to_string(),
                value: format!("{} slots", inputs.slots),
                rule: format!("must be made for this program ({} slots)", p.input_slots),
            });
        }
        out.lanes = n;
        out.non_finite[..n].fill(None);
        if n == 0 {
            return Ok(());
        }
        let chunks = n.div_ceil(B::LANES);
        let mut first = [None; MAX_BATCH];
        self.start(inputs, globals, n, chunks)?;
        match trace {
            None => self.exec(&p.code, chunks, false, None, None)?,
            Some(t) => {
                if t.lane >= n {
                    return Err(InterpError::BadInput {
                        field: "trace lane".to_string(),
                        value: t.lane.to_string(),
                        rule: format!("must be one of the {n} lanes run"),
                    });
                }
                self.exec(&p.traced, chunks, true, Some(t), Some(&mut first))?
            }
        }
        let any_bad = self.read(out, n, chunks);
        if any_bad {
            // Run again, watching each float instruction: the same bits,
            // and the first instruction per lane whose value was not finite.
            if first.iter().all(Option::is_none) {
                self.start(inputs, globals, n, chunks)?;
                self.exec(&p.code, chunks, true, None, Some(&mut first))?;
            }
            for (lane, at) in first.iter().enumerate().take(n) {
                let bad = out.kinds.iter().enumerate().any(|(s, k)| {
                    *k == Kind::F32 && !f32::from_bits(out.bits(s, lane)).is_finite()
                });
                if bad {
                    out.non_finite[lane] = Some(at.unwrap_or(Span::UNDEFINED));
                }
            }
        }
        Ok(())
    }

    /// Copies the result into `out`; true where a float of it is not finite.
    fn read(&self, out: &mut Outputs, n: usize, chunks: usize) -> bool {
        let Some((_, regs)) = &self.program.result else {
            return false;
        };
        let mut bad = false;
        for (s, &r) in regs.iter().enumerate() {
            let float = out.kinds[s] == Kind::F32;
            for c in 0..chunks {
                let v = self.regs[r as usize][c].to_array();
                for (l, x) in v.as_ref().iter().enumerate() {
                    let lane = c * B::LANES + l;
                    if lane < n {
                        out.data[s * MAX_BATCH + lane] = x.to_bits();
                        bad |= float && !x.is_finite();
                    }
                }
            }
        }
        bad
    }

    /// The registers at the start of a run: the lanes, arguments and globals.
    fn start(
        &mut self,
        inputs: &Inputs,
        globals: &Globals,
        n: usize,
        chunks: usize,
    ) -> Result<(), InterpError> {
        let p = self.program;
        for c in 0..CHUNKS {
            let live = n.saturating_sub(c * B::LANES).min(B::LANES);
            self.regs[EXEC as usize][c] = M8::<B>::first(live).as_lanes();
        }
        for param in &p.params {
            for j in 0..param.ty.slots() {
                let slot = param.first_slot + j;
                let reg = &mut self.regs[param.first_reg as usize + j];
                for (c, r) in reg.iter_mut().enumerate().take(chunks) {
                    *r = F8::load(&inputs.data[slot * MAX_BATCH + c * B::LANES..]);
                }
            }
        }
        for g in &p.globals {
            let bits = match globals.get(g.handle) {
                Some(b) => b,
                None if g.uniform => {
                    return Err(InterpError::MissingGlobal {
                        name: g.name.clone(),
                    })
                }
                None => g.init.as_slice(),
            };
            if bits.len() != g.ty.slots() {
                return Err(InterpError::BadInput {
                    field: g.name.clone(),
                    value: format!("{} scalars", bits.len()),
                    rule: format!("must be a {}", g.ty.name()),
                });
            }
            for (j, &b) in bits.iter().enumerate() {
                self.regs[g.first_reg as usize + j] = [F8::splat(f32::from_bits(b)); CHUNKS];
            }
        }
        Ok(())
    }

    /// Executes `code` over the first `chunks` values of each register;
    /// with `watch`, notes in `first` the span of the first instruction
    /// whose float value was not finite in each active lane.
    #[inline(always)]
    fn exec(
        &mut self,
        code: &Code,
        chunks: usize,
        watch: bool,
        mut trace: Option<&mut Trace>,
        mut first: Option<&mut [Option<Span>; MAX_BATCH]>,
    ) -> Result<(), InterpError> {
        let limits: &Limits = &self.program.limits;
        let r = &mut self.regs;
        let mut steps = 0u64;
        let mut pc = 0;
        while let Some(&op) = code.ops.get(pc) {
            pc += 1;
            match op {
                Op::Const { d, bits } => {
                    let v = F8::splat(f32::from_bits(bits));
                    r[d as usize][..chunks].fill(v);
                }
                Op::Copy { d, a } => r[d as usize] = r[a as usize],
                Op::Masked { d, a } => {
                    let (e, x) = (r[EXEC as usize], r[a as usize]);
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        o[c] = F8::select(e[c].as_mask(), x[c], o[c]);
                    }
                }
                Op::F1 { f, d, a } => {
                    let x = r[a as usize];
                    let o = &mut r[d as usize];
                    macro_rules! each {
                        ($e:expr) => {
                            for c in 0..chunks {
                                o[c] = $e(x[c]);
                            }
                        };
                    }
                    match f {
                        F1::Neg => each!(|v: F8<B>| -v),
                        F1::Abs => each!(math::abs),
                        F1::Floor => each!(|v: F8<B>| v.floor()),
                        F1::Ceil => each!(|v: F8<B>| -(-v).floor()),
                        F1::Fract => each!(|v: F8<B>| v - v.floor()),
                        F1::Trunc => each!(math::trunc),
                        F1::Round => each!(math::round),
                        F1::Sqrt => each!(|v: F8<B>| v.sqrt()),
                        F1::InverseSqrt => each!(|v: F8<B>| F8::splat(1.0) / v.sqrt()),
                        F1::Exp => each!(|v: F8<B>| v.exp()),
                        F1::Exp2 => each!(math::exp2),
                        F1::Log => each!(math::log),
                        F1::Log2 => each!(math::log2),
                        F1::Sin => each!(math::sin),
                        F1::Cos => each!(math::cos),
                        F1::Tan => each!(math::tan),
                        F1::Asin => each!(math::asin),
                        F1::Acos => each!(math::acos),
                        F1::Atan => each!(math::atan),
                        F1::Sinh => each!(math::sinh),
                        F1::Cosh => each!(math::cosh),
                        F1::Tanh => each!(math::tanh),
                        F1::Asinh => each!(math::asinh),
                        F1::Acosh => each!(math::acosh),
                        F1::Atanh => each!(math::atanh),
                        F1::Sign => each!(math::sign),
                        F1::Saturate => each!(|v: F8<B>| v.max(F8::splat(0.0)).min(F8::splat(1.0))),
                        F1::Radians => {
                            each!(|v: F8<B>| v * F8::splat(std::f32::consts::PI / 180.0))
                        }
                        F1::Degrees => {
                            each!(|v: F8<B>| v * F8::splat(180.0 / std::f32::consts::PI))
                        }
                    }
                }
                Op::F2 { f, d, a, b } => {
                    let (x, y) = (r[a as usize], r[b as usize]);
                    let o = &mut r[d as usize];
                    macro_rules! each {
                        ($e:expr) => {
                            for c in 0..chunks {
                                o[c] = $e(x[c], y[c]);
                            }
                        };
                    }
                    match f {
                        F2::Add => each!(|p: F8<B>, q: F8<B>| p + q),
                        F2::Sub => each!(|p: F8<B>, q: F8<B>| p - q),
                        F2::Mul => each!(|p: F8<B>, q: F8<B>| p * q),
                        F2::Div => each!(|p: F8<B>, q: F8<B>| p / q),
                        F2::Rem => each!(|p: F8<B>, q: F8<B>| p - q * math::trunc(p / q)),
                        F2::Min => each!(|p: F8<B>, q: F8<B>| p.min(q)),
                        F2::Max => each!(|p: F8<B>, q: F8<B>| p.max(q)),
                        F2::Pow => each!(math::pow),
                        F2::Atan2 => each!(math::atan2),
                        F2::Step => each!(|e: F8<B>, v: F8<B>| F8::select(
                            e.gt(v),
                            F8::splat(0.0),
                            F8::splat(1.0)
                        )),
                    }
                }
                Op::F3 { f, d, a, b, c: cc } => {
                    let (x, y, z) = (r[a as usize], r[b as usize], r[cc as usize]);
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        let (p, q, s) = (x[c], y[c], z[c]);
                        o[c] = match f {
                            F3::Clamp => p.max(q).min(s),
                            F3::Mix => p * (F8::splat(1.0) - s) + q * s,
                            F3::SmoothStep => math::smoothstep(p, q, s),
                            F3::MulAdd => p * q + s,
                        };
                    }
                }
                Op::FCmp { c: cmp, d, a, b } => {
                    let (x, y) = (r[a as usize], r[b as usize]);
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        let (p, q) = (x[c], y[c]);
                        let m = match cmp {
                            Cmp::Eq => !p.ne(q),
                            Cmp::Ne => p.ne(q),
                            Cmp::Lt => q.gt(p),
                            Cmp::Le => p.le(q),
                            Cmp::Gt => p.gt(q),
                            Cmp::Ge => q.le(p),
                        };
                        o[c] = m.as_lanes();
                    }
                }
                Op::I1 { f, signed, d, a } => {
                    let x = r[a as usize];
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        o[c] = words1(x[c], |v| int1(f, signed, v));
                    }
                }
                Op::I2 { f, signed, d, a, b } => {
                    let (x, y) = (r[a as usize], r[b as usize]);
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        o[c] = words2(x[c], y[c], |p, q| int2(f, signed, p, q));
                    }
                }
                Op::Cvt { f, d, a } => {
                    let x = r[a as usize];
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        o[c] = words1(x[c], |v| convert(f, v));
                    }
                }
                Op::Not { d, a } => {
                    let x = r[a as usize];
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        o[c] = (!x[c].as_mask()).as_lanes();
                    }
                }
                Op::And { d, a, b } => masks2(r, d, a, b, chunks, |p, q| p.and(q)),
                Op::Or { d, a, b } => masks2(r, d, a, b, chunks, |p, q| p.or(q)),
                Op::AndNot { d, a, b } => masks2(r, d, a, b, chunks, |p, q| p.and_not(q)),
                Op::Xor { d, a, b } => masks2(r, d, a, b, chunks, |p, q| p.or(q).and_not(p.and(q))),
                Op::Select { d, c: m, a, b } => {
                    let (s, x, y) = (r[m as usize], r[a as usize], r[b as usize]);
                    let o = &mut r[d as usize];
                    for c in 0..chunks {
                        o[c] = F8::select(s[c].as_mask(), x[c], y[c]);
                    }
                }
                Op::LoadIndexed {
                    d,
                    base,
                    stride,
                    len,
                    index,
                } => {
                    let idx = r[index as usize];
                    let mut o = r[d as usize];
                    for c in 0..chunks {
                        let i = idx[c].to_array();
                        let mut v = o[c].to_array();
                        for l in 0..B::LANES {
                            let at =
                                base as usize + clamp_index(i.as_ref()[l], len) * stride as usize;
                            if let Some(src) = r.get(at) {
                                v.as_mut()[l] = src[c].get(l);
                            }
                        }
                        o[c] = F8::from_array(v);
                    }
                    r[d as usize] = o;
                }
                Op::StoreIndexed {
                    base,
                    stride,
                    len,
                    index,
                    a,
                } => {
                    let (idx, x, e) = (r[index as usize], r[a as usize], r[EXEC as usize]);
                    for c in 0..chunks {
                        let (i, m) = (idx[c].to_array(), e[c].as_mask());
                        for l in 0..B::LANES {
                            if !m.get(l) {
                                continue;
                            }
                            let at =
                                base as usize + clamp_index(i.as_ref()[l], len) * stride as usize;
                            if let Some(dst) = r.get_mut(at) {
                                let mut v = dst[c].to_array();
                                v.as_mut()[l] = x[c].get(l);
                                dst[c] = F8::from_array(v);
                            }
                        }
                    }
                }
                Op::Jump { to } => pc = to as usize,
                Op::JumpIfNone { m, to } => {
                    if !r[m as usize][..chunks].iter().any(|v| v.as_mask().any()) {
                        pc = to as usize;
                    }
                }
                Op::LoopEnter { id } => self.counts[id as usize] = 0,
                Op::LoopTop { id, cost } => {
                    let n = &mut self.counts[id as usize];
                    *n += 1;
                    steps += cost as u64;
                    if *n > limits.max_loop_iterations || steps > limits.max_steps {
                        return Err(InterpError::TooSlow {
                            span: self.program.loops[id as usize],
                            limit: *n - 1,
                        });
                    }
                }
                Op::Trace { id } => {
                    if let Some(t) = trace.as_deref_mut() {
                        let (c, l) = (t.lane / B::LANES, t.lane % B::LANES);
                        if r[EXEC as usize][c].as_mask().get(l) {
                            if t.entries.len() >= limits.max_trace_entries {
                                t.truncated = true;
                            } else if let Some(point) = self.program.points.get(id as usize) {
                                let bits: Vec<u32> = point
                                    .regs
                                    .iter()
                                    .map(|&g| r[g as usize][c].get(l).to_bits())
                                    .collect();
                                t.entries.push(TraceEntry {
                                    kind: point.kind,
                                    name: point.name.clone(),
                                    span: point.span,
                                    value: point.ty.value(&bits),
                                });
                            }
                        }
                    }
                }
            }
            if watch {
                if let (Some(d), Some(first)) = (op.float_result(), first.as_deref_mut()) {
                    let span = code.spans[pc - 1];
                    let (o, e) = (r[d as usize], r[EXEC as usize]);
                    for c in 0..chunks {
                        let (v, m) = (o[c].to_array(), e[c].as_mask());
                        for l in 0..B::LANES {
                            let lane = c * B::LANES + l;
                            if m.get(l) && first[lane].is_none() && !v.as_ref()[l].is_finite() {
                                first[lane] = Some(span);
                            }
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

/// A lane index: the word as i32, clamped to 0..len.
#[inline(always)]
fn clamp_index(x: f32, len: u32) -> usize {
    let i = x.to_bits() as i32;
    (i.max(0) as usize).min(len.saturating_sub(1) as usize)
}

#[inline(always)]
fn masks2<B: Backend>(
    r: &mut [Lanes<B>],
    d: Reg,
    a: Reg,
    b: Reg,
    chunks: usize,
    f: impl Fn(M8<B>, M8<B>) -> M8<B>,
) {
    let (x, y) = (r[a as usize], r[b as usize]);
    let o = &mut r[d as usize];
    for c in 0..chunks {
        o[c] = f(x[c].as_mask(), y[c].as_mask()).as_lanes();
    }
}

/// `f` on each lane's word.
#[inline(always)]
fn words1<B: Backend>(x: F8<B>, f: impl Fn(u32) -> u32) -> F8<B> {
    let mut v = x.to_array();
    for w in v.as_mut() {
        *w = f32::from_bits(f(w.to_bits()));
    }
    F8::from_array(v)
}

/// `f` on each lane's pair of words.
#[inline(always)]
fn words2<B: Backend>(x: F8<B>, y: F8<B>, f: impl Fn(u32, u32) -> u32) -> F8<B> {
    let (mut v, w) = (x.to_array(), y.to_array());
    for (p, q) in v.as_mut().iter_mut().zip(w.as_ref()) {
        *p = f32::from_bits(f(p.to_bits(), q.to_bits()));
    }
    F8::from_array(v)
}

#[inline(always)]
fn mask(c: bool) -> u32 {
    if c {
        u32::MAX
    } else {
        0
    }
}

/// An integer operation of one operand, wrapping.
#[inline(always)]
fn int1(f: I1, signed: bool, a: u32) -> u32 {
    match (f, signed) {
        (I1::Neg, _) => a.wrapping_neg(),
        (I1::Not, _) => !a,
        (I1::Abs, true) => (a as i32).wrapping_abs() as u32,
        (I1::Abs, false) => a,
        (I1::Sign, true) => (a as i32).signum() as u32,
        (I1::Sign, false) => (a > 0) as u32,
    }
}

/// An integer operation of two operands, wrapping, with WGSL's values
/// where Rust's would panic: x / 0 = x, x % 0 = 0, shifts by the amount's
/// low five bits.
#[inline(always)]
fn int2(f: I2, signed: bool, a: u32, b: u32) -> u32 {
    let (sa, sb) = (a as i32, b as i32);
    match f {
        I2::Add => a.wrapping_add(b),
        I2::Sub => a.wrapping_sub(b),
        I2::Mul => a.wrapping_mul(b),
        I2::Div if b == 0 => a,
        I2::Div if signed => sa.wrapping_div(sb) as u32,
        I2::Div => a / b,
        I2::Rem if b == 0 => 0,
        I2::Rem if signed => sa.wrapping_rem(sb) as u32,
        I2::Rem => a % b,
        I2::And => a & b,
        I2::Or => a | b,
        I2::Xor => a ^ b,
        I2::Shl => a << (b & 31),
        I2::Shr if signed => (sa >> (b & 31)) as u32,
        I2::Shr => a >> (b & 31),
        I2::Min if signed => sa.min(sb) as u32,
        I2::Min => a.min(b),
        I2::Max if signed => sa.max(sb) as u32,
        I2::Max => a.max(b),
        I2::Cmp(c) => mask(match (c, signed) {
            (Cmp::Eq, _) => a == b,
            (Cmp::Ne, _) => a != b,
            (Cmp::Lt, true) => sa < sb,
            (Cmp::Lt, false) => a < b,
            (Cmp::Le, true) => sa <= sb,
            (Cmp::Le, false) => a <= b,
            (Cmp::Gt, true) => sa > sb,
            (Cmp::Gt, false) => a > b,
            (Cmp::Ge, true) => sa >= sb,
            (Cmp::Ge, false) => a >= b,
        }),
    }
}

#[inline(always)]
fn convert(f: Cvt, a: u32) -> u32 {
    match f {
        Cvt::FToI => f32::from_bits(a) as i32 as u32,
        Cvt::FToU => f32::from_bits(a) as u32,
        Cvt::IToF => (a as i32 as f32).to_bits(),
        Cvt::UToF => (a as f32).to_bits(),
        Cvt::NonZero => mask(a != 0),
    }
}
