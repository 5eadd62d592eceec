//! The interpreter of model files: a function of naga's IR (parsed and
//! validated by the front end) compiled once into a flat [`Program`] of
//! register instructions, then run over batches of lanes on the crate's
//! lane backends, so that a learner's GLSL lights pixels like a built-in
//! model's lane code.
//!
//! # How it works
//!
//! - **Program** (`compile.rs`, `program.rs`): every value is flattened
//!   into scalar slots (a `vec3` is three, a struct its members' slots in
//!   order) and every slot is a register. Each naga expression becomes one
//!   instruction per slot (`Compose`, `Swizzle`, `Splat` and constant
//!   indices only rename registers); every call is inlined; constants are
//!   computed once per runner.
//! - **Batches** (`run.rs`): a register holds `CHUNKS` lane values
//!   of the backend (64 lanes on eight-lane backends, 128 on AVX-512's
//!   sixteen, 8 on the one-lane `Scalar`), and each instruction is
//!   dispatched once for all of them.
//! - **Masks** (`compile.rs`): divergent `if`, `switch`, loops, `break`,
//!   `continue` and early `return` narrow and restore an execution mask;
//!   stores write only its lanes, a lane that returned keeps its value, and
//!   a branch or loop no lane takes is jumped over.
//! - **Bits**: float arithmetic is the lane types' IEEE operations, and the
//!   functions no instruction set has are written in them (`math.rs`, on
//!   `exp` and `ln` of `src/lanes/math.rs`), so every backend and the
//!   one-lane run give the same bits. Integer operations run lane by lane
//!   on the words, wrapping, with WGSL's values where a division by zero
//!   would trap.
//! - **Safety**: the program's size, registers, variables and call depth
//!   are bounded at compile time, each loop's iterations and the whole
//!   run's loop work at run time ([`Limits`]); nothing in a validated
//!   module panics: what the interpreter does not support is an
//!   [`InterpError::Unsupported`] naming it and its span.
//!
//! # Calling it
//!
//! ```ignore
//! let program = Program::compile(&module, &info, function, Limits::default())?;
//! // The arguments' slots: a `Local` struct argument's members by name.
//! let n_slot = program.slot(0, &["n"]).unwrap();   // vec3: n_slot..n_slot + 3
//! let nl_slot = program.slot(0, &["nl"]).unwrap(); // float
//! let globals = Globals::by_name(&module, &[
//!     ("alphaG", Value::F32(0.2)),
//!     ("material", Value::Struct(vec![("kd".into(), Value::F32(0.8))])),
//! ])?;
//! // The renderer: lanes in batches on the CPU's lanes.
//! program.run_batches(cpu, &globals, points.len(),
//!     |first, n, inputs| for lane in 0..n {
//!         inputs.set_vec3(n_slot, lane, points[first + lane].n);
//!         inputs.set_f32(nl_slot, lane, points[first + lane].nl);
//!     },
//!     |first, n, out| for lane in 0..n {
//!         let c = out.vec3(0, lane);           // a vec3 result
//!         let bad = out.non_finite(lane);      // Some(span): count it as 0
//!     })?;
//! // explain: one lane, traced; the same bits as the batches.
//! let mut inputs = Inputs::new(&program);
//! let mut out = Outputs::new(&program);
//! inputs.set_vec3(n_slot, 0, n);
//! let mut trace = Trace::new(0);
//! program.run_scalar(&inputs, &globals, 1, &mut out, Some(&mut trace))?;
//! for e in &trace.entries { /* e.name, e.span, e.value */ }
//! ```
//!
//! A `uniform` global the function uses must be given; private globals
//! start from their initialisers unless given. [`InterpError::TooSlow`]
//! names the loop's span and how many iterations it ran.
//!
//! # Not supported
//!
//! Matrices, textures and samplers, derivatives, `discard`, atomics,
//! barriers, storage and workgroup memory, doubles and other widths than
//! 32 bits, runtime-sized arrays, two run-time indices into one variable,
//! `modf`/`frexp`/`ldexp`, the bit and packing functions: each is refused
//! at compile time with its span.

mod compile;
mod math;
mod program;
mod run;
mod value;

#[cfg(test)]
mod tests;

use naga::valid::ModuleInfo;
use naga::{Function, Handle, Module, Span};

pub use program::{Param, Program, TraceKind};
pub use run::{Globals, Inputs, Outputs, Trace, TraceEntry, MAX_BATCH};
pub use value::{Kind, Value};

/// The bounds a program is compiled and run within.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Iterations of one loop each time it is entered.
    pub max_loop_iterations: u64,
    /// Instructions run inside loops over a whole run (each iteration
    /// counts its body's length).
    pub max_steps: u64,
    /// Instructions of the program, calls inlined.
    pub max_instructions: usize,
    /// Registers (scalar slots) of the program.
    pub max_registers: usize,
    /// Scalars of one variable or value (arrays included).
    pub max_variable_slots: usize,
    /// Calls nested inside one another.
    pub max_call_depth: usize,
    /// Records of one trace.
    pub max_trace_entries: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_loop_iterations: 65_536,
            max_steps: 4_000_000,
            max_instructions: 65_536,
            max_registers: 16_384,
            max_variable_slots: 4_096,
            max_call_depth: 32,
            max_trace_entries: 4_096,
        }
    }
}

/// Why a function cannot be compiled or run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InterpError {
    /// A construct the interpreter does not run, at `span`.
    #[error("{what} cannot be run by lightlab's interpreter")]
    Unsupported {
        /// What it is, in words.
        what: String,
        /// Where it is in the module's source.
        span: Span,
    },
    /// A loop ran past the limits: it had run `limit` iterations.
    #[error("the loop ran past {limit} iterations")]
    TooSlow {
        /// The loop statement's span.
        span: Span,
        /// The iterations it ran.
        limit: u64,
    },
    /// The program is larger than the limits allow.
    #[error("the program needs more than {limit} {what}")]
    TooLarge {
        /// Of what: instructions, registers, nested calls.
        what: &'static str,
        /// The limit.
        limit: usize,
    },
    /// A value given to the program does not fit it.
    #[error("{field} = {value}: {rule}")]
    BadInput {
        /// Which input.
        field: String,
        /// Its value.
        value: String,
        /// What it must be.
        rule: String,
    },
    /// A uniform global the function reads was not given.
    #[error("the uniform {name} was not given a value")]
    MissingGlobal {
        /// Its name.
        name: String,
    },
}

impl Program {
    /// Compiles `entry` of `module` (validated, `info` being its
    /// validation) and every function it calls.
    pub fn compile(
        module: &Module,
        info: &ModuleInfo,
        entry: Handle<Function>,
        limits: Limits,
    ) -> Result<Program, InterpError> {
        compile::Compiler::compile(module, info, entry, limits)
    }

    /// The function's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The function's arguments, with their first input slots.
    pub fn arguments(&self) -> &[Param] {
        &self.params
    }

    /// The input slot of argument `arg`'s member at `path` (empty for the
    /// argument itself); its slots follow in order (x, y, z of a vec3).
    pub fn slot(&self, arg: usize, path: &[&str]) -> Option<usize> {
        let p = self.params.get(arg)?;
        let (offset, _) = p.ty.member_slot(path)?;
        Some(p.first_slot + offset)
    }

    /// The GLSL type name of argument `arg`'s member at `path`.
    pub fn slot_type(&self, arg: usize, path: &[&str]) -> Option<String> {
        let p = self.params.get(arg)?;
        let (_, ty) = p.ty.member_slot(path)?;
        Some(ty.name())
    }

    /// The result's slots (0 for a void function).
    pub fn result_slots(&self) -> usize {
        self.result.as_ref().map_or(0, |(t, _)| t.slots())
    }

    /// The result slot of the result's member at `path`.
    pub fn result_slot(&self, path: &[&str]) -> Option<usize> {
        let (ty, _) = self.result.as_ref()?;
        ty.member_slot(path).map(|(o, _)| o)
    }

    /// The instructions of the program (calls inlined), for the figures.
    pub fn instructions(&self) -> usize {
        self.code.ops.len()
    }
}
