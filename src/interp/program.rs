//! The flat program: register instructions ([`Op`]), each one executed
//! over every lane of a batch before the next, and what the run needs to
//! know besides the code (arguments, globals, loops, trace points).

use naga::{Handle, Span};

use super::value::Ty;
use super::Limits;

/// A register: one scalar slot for every lane of a batch.
pub(crate) type Reg = u32;

/// The execution mask: the lanes the code at this point runs for.
pub(crate) const EXEC: Reg = 0;

/// Float functions of one operand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum F1 {
    Neg,
    Abs,
    Floor,
    Ceil,
    Fract,
    Trunc,
    Round,
    Sqrt,
    InverseSqrt,
    Exp,
    Exp2,
    Log,
    Log2,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Asinh,
    Acosh,
    Atanh,
    Sign,
    Saturate,
    Radians,
    Degrees,
}

/// Float functions of two operands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum F2 {
    Add,
    Sub,
    Mul,
    Div,
    /// x − y·trunc(x/y): naga's `%` on floats.
    Rem,
    Min,
    Max,
    Pow,
    Atan2,
    /// step(edge = a, x = b).
    Step,
}

/// Float functions of three operands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum F3 {
    Clamp,
    Mix,
    SmoothStep,
    /// a·b + c, rounded twice (no fused multiply-add).
    MulAdd,
}

/// Comparisons, giving masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Cmp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

/// Integer operations on 32-bit words (`signed` chooses i32 or u32 where
/// they differ).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum I2 {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    And,
    Or,
    Xor,
    Shl,
    Shr,
    Min,
    Max,
    Cmp(Cmp),
}

/// Integer operations of one operand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum I1 {
    Neg,
    Not,
    Abs,
    Sign,
}

/// Conversions between kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Cvt {
    /// f32 → i32, toward zero, saturating, NaN → 0.
    FToI,
    /// f32 → u32, toward zero, saturating, NaN → 0.
    FToU,
    /// i32 → f32, rounded to nearest.
    IToF,
    /// u32 → f32, rounded to nearest.
    UToF,
    /// A word → a mask: set where it is not zero.
    NonZero,
}

/// One instruction. Jumps hold label numbers while compiling and
/// instruction indices once the program is laid out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Op {
    /// d = the constant with these bits, in every lane.
    Const {
        d: Reg,
        bits: u32,
    },
    /// d = a.
    Copy {
        d: Reg,
        a: Reg,
    },
    /// d = a in the lanes of [`EXEC`], unchanged elsewhere: a store.
    Masked {
        d: Reg,
        a: Reg,
    },
    F1 {
        f: F1,
        d: Reg,
        a: Reg,
    },
    F2 {
        f: F2,
        d: Reg,
        a: Reg,
        b: Reg,
    },
    F3 {
        f: F3,
        d: Reg,
        a: Reg,
        b: Reg,
        c: Reg,
    },
    /// A float comparison's mask.
    FCmp {
        c: Cmp,
        d: Reg,
        a: Reg,
        b: Reg,
    },
    I1 {
        f: I1,
        signed: bool,
        d: Reg,
        a: Reg,
    },
    I2 {
        f: I2,
        signed: bool,
        d: Reg,
        a: Reg,
        b: Reg,
    },
    Cvt {
        f: Cvt,
        d: Reg,
        a: Reg,
    },
    /// Mask operations (booleans are masks).
    Not {
        d: Reg,
        a: Reg,
    },
    And {
        d: Reg,
        a: Reg,
        b: Reg,
    },
    Or {
        d: Reg,
        a: Reg,
        b: Reg,
    },
    /// a & !b.
    AndNot {
        d: Reg,
        a: Reg,
        b: Reg,
    },
    Xor {
        d: Reg,
        a: Reg,
        b: Reg,
    },
    /// d = a where mask c, else b.
    Select {
        d: Reg,
        c: Reg,
        a: Reg,
        b: Reg,
    },
    /// d = register `base + i·stride` per lane, i the lane's index in
    /// `index` (i32 or u32 bits) clamped to 0..len.
    LoadIndexed {
        d: Reg,
        base: Reg,
        stride: u32,
        len: u32,
        index: Reg,
    },
    /// register `base + i·stride` = a per lane of [`EXEC`], i as above.
    StoreIndexed {
        base: Reg,
        stride: u32,
        len: u32,
        index: Reg,
        a: Reg,
    },
    Jump {
        to: u32,
    },
    /// Jumps when no lane of mask `m` is set.
    JumpIfNone {
        m: Reg,
        to: u32,
    },
    /// Resets loop `id`'s count of iterations.
    LoopEnter {
        id: u32,
    },
    /// Counts an iteration of loop `id`, whose body is `cost`
    /// instructions, against the limits.
    LoopTop {
        id: u32,
        cost: u32,
    },
    /// Records trace point `id` (a store or a call's return).
    Trace {
        id: u32,
    },
}

impl Op {
    /// The float register this instruction writes, if it computes a float:
    /// the one the non-finite watch looks at.
    pub(crate) fn float_result(&self) -> Option<Reg> {
        match *self {
            Op::F1 { d, .. } | Op::F2 { d, .. } | Op::F3 { d, .. } => Some(d),
            Op::Cvt {
                f: Cvt::IToF | Cvt::UToF,
                d,
                ..
            } => Some(d),
            Op::Const { .. }
            | Op::Copy { .. }
            | Op::Masked { .. }
            | Op::FCmp { .. }
            | Op::I1 { .. }
            | Op::I2 { .. }
            | Op::Cvt { .. }
            | Op::Not { .. }
            | Op::And { .. }
            | Op::Or { .. }
            | Op::AndNot { .. }
            | Op::Xor { .. }
            | Op::Select { .. }
            | Op::LoadIndexed { .. }
            | Op::StoreIndexed { .. }
            | Op::Jump { .. }
            | Op::JumpIfNone { .. }
            | Op::LoopEnter { .. }
            | Op::LoopTop { .. }
            | Op::Trace { .. } => None,
        }
    }
}

/// Code laid out for running: instructions and the source span of each.
#[derive(Debug, Clone, Default)]
pub(crate) struct Code {
    pub(crate) ops: Vec<Op>,
    pub(crate) spans: Vec<Span>,
}

/// What a trace point records.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TraceKind {
    /// A store to a named local variable: the variable's value after it.
    Store,
    /// A call's return: the returned value.
    Return,
}

/// A trace point of the program.
#[derive(Debug, Clone)]
pub(crate) struct TracePoint {
    pub(crate) kind: TraceKind,
    pub(crate) name: String,
    pub(crate) span: Span,
    pub(crate) regs: Vec<Reg>,
    pub(crate) ty: Ty,
}

/// An argument of the program's function.
#[derive(Debug, Clone)]
pub struct Param {
    /// Its name in the source, if it has one.
    pub name: Option<String>,
    pub(crate) ty: Ty,
    /// Its first input slot ([`super::Inputs`]); its slots follow in order.
    pub first_slot: usize,
    pub(crate) first_reg: Reg,
}

/// A global variable the program reads or writes.
#[derive(Debug, Clone)]
pub(crate) struct GlobalSlot {
    pub(crate) handle: Handle<naga::GlobalVariable>,
    pub(crate) name: String,
    pub(crate) uniform: bool,
    pub(crate) ty: Ty,
    pub(crate) first_reg: Reg,
    /// The initial value's bits (zero where it has no initialiser).
    pub(crate) init: Vec<u32>,
}

/// A compiled function: see the module documentation.
#[derive(Debug, Clone)]
pub struct Program {
    /// Runs once per runner: the constants.
    pub(crate) prologue: Code,
    /// The function, without trace points.
    pub(crate) code: Code,
    /// The function with its trace points.
    pub(crate) traced: Code,
    pub(crate) registers: usize,
    pub(crate) loops: Vec<Span>,
    pub(crate) params: Vec<Param>,
    pub(crate) input_slots: usize,
    pub(crate) globals: Vec<GlobalSlot>,
    pub(crate) result: Option<(Ty, Vec<Reg>)>,
    pub(crate) points: Vec<TracePoint>,
    pub(crate) limits: Limits,
    pub(crate) name: String,
}
