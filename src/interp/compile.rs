//! naga's IR lowered to the flat program: every expression becomes
//! register instructions (one per scalar slot), every call is inlined,
//! and control flow becomes mask operations and jumps over the batch.
//!
//! Masks: [`EXEC`] holds the lanes the code at a point runs for. `if`
//! narrows it to the condition's lanes and then to the others, `return`,
//! `break` and `continue` take the lanes out of it (into the function's
//! return mask, the loop's or switch's break mask and the loop's continue
//! mask), and each construct's end gives it back to the lanes that
//! continue there. Stores write only the lanes of `EXEC`; the other
//! instructions compute every lane, since a temporary's inactive lanes are
//! never read. A jump skips a branch, or ends a loop, where `EXEC` has no
//! lane left.

use std::collections::HashMap;

use naga::valid::ModuleInfo;
use naga::{
    BinaryOperator, Block, Expression, Function, Handle, Literal, MathFunction, Module,
    RelationalFunction, Span, Statement, UnaryOperator,
};

use super::program::{
    Cmp, Code, Cvt, GlobalSlot, Op, Param, Program, Reg, TraceKind, TracePoint, EXEC, F1, F2, F3,
    I1, I2,
};
use super::value::{Kind, Ty};
use super::{InterpError, Limits};

/// An instruction while compiling: jumps name labels, and trace points go
/// only into the traced code.
#[derive(Debug, Clone, Copy)]
enum Item {
    Op(Op, Span),
    Trace(Op, Span),
    Label(u32),
}

/// What an expression gives: a value in registers, or a pointer.
#[derive(Debug, Clone)]
enum Val {
    Value(Ty, Vec<Reg>),
    Ptr(Place),
}

/// Where a pointer points: into the registers of a variable.
#[derive(Debug, Clone)]
struct Place {
    /// The variable's first register and type.
    base: Reg,
    var_ty: Ty,
    /// The pointee's type and its first slot past `base`, plus one index
    /// known only per lane: (its register, the element's slots, the
    /// number of elements).
    ty: Ty,
    offset: usize,
    dynamic: Option<(Reg, u32, u32)>,
    /// A named local: its stores are trace points.
    name: Option<String>,
    uniform: bool,
}

/// An enclosing construct that `break` or `continue` leaves.
#[derive(Debug, Clone, Copy)]
enum Ctx {
    Loop { brk: Reg, cont: Reg },
    Switch { brk: Reg },
}

/// One function being inlined.
struct Frame<'m> {
    f: &'m Function,
    args: Vec<Val>,
    locals: Vec<Option<Place>>,
    exprs: Vec<Option<Val>>,
    emitted: Vec<bool>,
    ret: Reg,
    ret_val: Vec<Reg>,
    ctx: Vec<Ctx>,
    /// How many `return`, `break` and `continue` were compiled.
    leaves: usize,
}

pub(crate) struct Compiler<'m> {
    module: &'m Module,
    limits: Limits,
    body: Vec<Item>,
    prologue: Vec<Item>,
    in_prologue: bool,
    regs: usize,
    labels: u32,
    loops: Vec<Span>,
    points: Vec<TracePoint>,
    globals: Vec<GlobalSlot>,
    consts: HashMap<u32, Reg>,
    depth: usize,
    span: Span,
}

type R<T> = Result<T, InterpError>;

fn unsupported(what: impl Into<String>, span: Span) -> InterpError {
    InterpError::Unsupported {
        what: what.into(),
        span,
    }
}

/// Marks the expressions some `Emit` of `block` covers.
fn mark(block: &Block, out: &mut [bool]) {
    for st in block.iter() {
        match st {
            Statement::Emit(range) => {
                for h in range.clone() {
                    if let Some(m) = out.get_mut(h.index()) {
                        *m = true;
                    }
                }
            }
            Statement::Block(b) => mark(b, out),
            Statement::If { accept, reject, .. } => {
                mark(accept, out);
                mark(reject, out);
            }
            Statement::Switch { cases, .. } => cases.iter().for_each(|c| mark(&c.body, out)),
            Statement::Loop {
                body, continuing, ..
            } => {
                mark(body, out);
                mark(continuing, out);
            }
            _ => {}
        }
    }
}

impl<'m> Compiler<'m> {
    pub(crate) fn compile(
        module: &'m Module,
        _info: &'m ModuleInfo,
        entry: Handle<Function>,
        limits: Limits,
    ) -> R<Program> {
        let f = module
            .functions
            .try_get(entry)
            .map_err(|_| unsupported("a function the module lacks", Span::UNDEFINED))?;
        let mut c = Compiler {
            module,
            limits,
            body: Vec::new(),
            prologue: Vec::new(),
            in_prologue: false,
            regs: 1, // EXEC
            labels: 0,
            loops: Vec::new(),
            points: Vec::new(),
            globals: Vec::new(),
            consts: HashMap::new(),
            depth: 0,
            span: Span::UNDEFINED,
        };
        let mut params = Vec::new();
        let mut args = Vec::new();
        let mut slot = 0;
        for a in &f.arguments {
            let ty = c.type_of(a.ty, Span::UNDEFINED)?;
            let first_reg = c.alloc(ty.slots())?;
            params.push(Param {
                name: a.name.clone(),
                ty: ty.clone(),
                first_slot: slot,
                first_reg,
            });
            slot += ty.slots();
            args.push(Val::Value(
                ty.clone(),
                (first_reg..first_reg + ty.slots() as Reg).collect(),
            ));
        }
        let result = match &f.result {
            Some(r) => {
                let ty = c.type_of(r.ty, Span::UNDEFINED)?;
                let first = c.alloc(ty.slots())?;
                let regs: Vec<Reg> = (first..first + ty.slots() as Reg).collect();
                Some((ty, regs))
            }
            None => None,
        };
        let ret = c.alloc(1)?;
        let mut frame = Frame::new(f, args, ret, result.as_ref());
        c.function(&mut frame)?;
        let name = f.name.clone().unwrap_or_else(|| "the function".to_string());
        let (prologue, _) = c.layout(&c.prologue, false);
        let (code, _) = c.layout(&c.body, false);
        let (traced, _) = c.layout(&c.body, true);
        Ok(Program {
            prologue,
            code,
            traced,
            registers: c.regs,
            loops: c.loops,
            params,
            input_slots: slot,
            globals: c.globals,
            result,
            points: c.points,
            limits,
            name,
        })
    }

    /// The items as code: labels resolved to instruction indices, trace
    /// points kept or left out.
    fn layout(&self, items: &[Item], traced: bool) -> (Code, usize) {
        let mut at = vec![0u32; self.labels as usize];
        let mut pos = 0u32;
        for item in items {
            match item {
                Item::Op(..) => pos += 1,
                Item::Trace(..) => pos += traced as u32,
                Item::Label(l) => at[*l as usize] = pos,
            }
        }
        let mut code = Code::default();
        for item in items {
            let (op, span) = match *item {
                Item::Op(op, span) => (op, span),
                Item::Trace(op, span) if traced => (op, span),
                Item::Trace(..) | Item::Label(_) => continue,
            };
            let here = code.ops.len() as u32;
            let op = match op {
                Op::Jump { to } => Op::Jump {
                    to: at[to as usize],
                },
                Op::JumpIfNone { m, to } => Op::JumpIfNone {
                    m,
                    to: at[to as usize],
                },
                Op::LoopTop { id, cost } => Op::LoopTop {
                    id,
                    cost: at[cost as usize].saturating_sub(here).max(1),
                },
                other => other,
            };
            code.ops.push(op);
            code.spans.push(span);
        }
        (code, pos as usize)
    }

    // ---- registers, labels, instructions ----

    fn alloc(&mut self, n: usize) -> R<Reg> {
        let first = self.regs;
        if first + n > self.limits.max_registers {
            return Err(InterpError::TooLarge {
                what: "registers",
                limit: self.limits.max_registers,
            });
        }
        self.regs += n;
        Ok(first as Reg)
    }

    fn reg(&mut self) -> R<Reg> {
        self.alloc(1)
    }

    fn label(&mut self) -> u32 {
        self.labels += 1;
        self.labels - 1
    }

    fn push(&mut self, item: Item) -> R<()> {
        if self.body.len() + self.prologue.len() >= self.limits.max_instructions {
            return Err(InterpError::TooLarge {
                what: "instructions",
                limit: self.limits.max_instructions,
            });
        }
        if self.in_prologue {
            self.prologue.push(item);
        } else {
            self.body.push(item);
        }
        Ok(())
    }

    fn emit(&mut self, op: Op) -> R<()> {
        self.push(Item::Op(op, self.span))
    }

    fn place_label(&mut self, l: u32) -> R<()> {
        self.push(Item::Label(l))
    }

    /// A register holding the constant `bits` in every lane.
    fn konst(&mut self, bits: u32) -> R<Reg> {
        if let Some(&r) = self.consts.get(&bits) {
            return Ok(r);
        }
        let d = self.reg()?;
        let was = std::mem::replace(&mut self.in_prologue, true);
        let pushed = self.emit(Op::Const { d, bits });
        self.in_prologue = was;
        pushed?;
        self.consts.insert(bits, d);
        Ok(d)
    }

    fn kf(&mut self, x: f32) -> R<Reg> {
        self.konst(x.to_bits())
    }

    /// `d = f(a)` into a new register.
    fn new1(&mut self, make: impl FnOnce(Reg) -> Op) -> R<Reg> {
        let d = self.reg()?;
        self.emit(make(d))?;
        Ok(d)
    }

    fn fop2(&mut self, f: F2, a: Reg, b: Reg) -> R<Reg> {
        self.new1(|d| Op::F2 { f, d, a, b })
    }

    fn fop1(&mut self, f: F1, a: Reg) -> R<Reg> {
        self.new1(|d| Op::F1 { f, d, a })
    }

    // ---- types ----

    fn type_of(&self, h: Handle<naga::Type>, span: Span) -> R<Ty> {
        let t = self
            .module
            .types
            .get_handle(h)
            .map_err(|_| unsupported("a type the module lacks", span))?;
        let mut ty =
            Ty::of(self.module, &t.inner, &self.limits).map_err(|w| unsupported(w, span))?;
        if let Ty::Struct(name, _) = &mut ty {
            name.clone_from(&t.name);
        }
        Ok(ty)
    }

    // ---- functions ----

    /// The body of `fr`'s function, its locals set to their initial values
    /// and its return value to zero first.
    fn function(&mut self, fr: &mut Frame<'m>) -> R<()> {
        let f = fr.f;
        self.emit(Op::Const { d: fr.ret, bits: 0 })?;
        for &r in &fr.ret_val.clone() {
            self.emit(Op::Const { d: r, bits: 0 })?;
        }
        for (h, lv) in f.local_variables.iter() {
            let span = f.local_variables.get_span(h);
            let ty = self.type_of(lv.ty, span)?;
            let base = self.alloc(ty.slots())?;
            match lv.init {
                Some(init) => {
                    let (_, v) = self.value(fr, init)?;
                    if v.len() != ty.slots() {
                        return Err(unsupported("an initialiser of another type", span));
                    }
                    for (j, a) in v.into_iter().enumerate() {
                        self.emit(Op::Copy {
                            d: base + j as Reg,
                            a,
                        })?;
                    }
                }
                None => {
                    for j in 0..ty.slots() {
                        self.emit(Op::Const {
                            d: base + j as Reg,
                            bits: 0,
                        })?;
                    }
                }
            }
            fr.locals[h.index()] = Some(Place {
                base,
                var_ty: ty.clone(),
                ty,
                offset: 0,
                dynamic: None,
                name: lv.name.clone(),
                uniform: false,
            });
        }
        self.block(fr, &f.body)
    }

    fn block(&mut self, fr: &mut Frame<'m>, block: &'m Block) -> R<()> {
        for (st, span) in block.span_iter() {
            self.span = *span;
            if self.statement(fr, st, *span)? {
                // The rest of the block runs for no lane.
                break;
            }
        }
        Ok(())
    }

    /// Compiles one statement; true where no lane goes on past it.
    fn statement(&mut self, fr: &mut Frame<'m>, st: &'m Statement, span: Span) -> R<bool> {
        match st {
            Statement::Emit(range) => {
                for h in range.clone() {
                    self.expr(fr, h)?;
                }
                Ok(false)
            }
            Statement::Block(b) => {
                self.block(fr, b)?;
                Ok(false)
            }
            Statement::If {
                condition,
                accept,
                reject,
            } => {
                let c = self.scalar(fr, *condition, span)?;
                self.span = span;
                let saved = self.reg()?;
                self.emit(Op::Copy { d: saved, a: EXEC })?;
                self.emit(Op::And {
                    d: EXEC,
                    a: saved,
                    b: c,
                })?;
                let (l_else, l_end) = (self.label(), self.label());
                self.emit(Op::JumpIfNone {
                    m: EXEC,
                    to: l_else,
                })?;
                let leaves = fr.leaves;
                self.block(fr, accept)?;
                self.span = span;
                self.place_label(l_else)?;
                if !reject.is_empty() {
                    self.emit(Op::AndNot {
                        d: EXEC,
                        a: saved,
                        b: c,
                    })?;
                    self.emit(Op::JumpIfNone { m: EXEC, to: l_end })?;
                    self.block(fr, reject)?;
                    self.span = span;
                    self.place_label(l_end)?;
                }
                self.rejoin(fr, saved, leaves, true)?;
                Ok(false)
            }
            Statement::Switch { selector, cases } => {
                self.switch(fr, *selector, cases, span)?;
                Ok(false)
            }
            Statement::Loop {
                body,
                continuing,
                break_if,
            } => {
                self.lp(fr, body, continuing, *break_if, span)?;
                Ok(false)
            }
            Statement::Break => {
                let brk = match fr.ctx.last() {
                    Some(Ctx::Loop { brk, .. }) | Some(Ctx::Switch { brk }) => *brk,
                    None => return Err(unsupported("`break` outside a loop or switch", span)),
                };
                self.leave(fr, brk)?;
                Ok(true)
            }
            Statement::Continue => {
                let Some(cont) = fr.ctx.iter().rev().find_map(|c| match c {
                    Ctx::Loop { cont, .. } => Some(*cont),
                    Ctx::Switch { .. } => None,
                }) else {
                    return Err(unsupported("`continue` outside a loop", span));
                };
                self.leave(fr, cont)?;
                Ok(true)
            }
            Statement::Return { value } => {
                if let Some(v) = value {
                    let (_, regs) = self.value(fr, *v)?;
                    self.span = span;
                    if regs.len() != fr.ret_val.len() {
                        return Err(unsupported("a return value of another type", span));
                    }
                    for (d, a) in fr.ret_val.clone().into_iter().zip(regs) {
                        self.emit(Op::Masked { d, a })?;
                    }
                }
                let ret = fr.ret;
                self.leave(fr, ret)?;
                Ok(true)
            }
            Statement::Kill => Err(unsupported("`discard`", span)),
            Statement::ControlBarrier(_) | Statement::MemoryBarrier(_) => {
                Err(unsupported("barriers", span))
            }
            Statement::Store { pointer, value } => {
                let place = self.pointer(fr, *pointer, span)?;
                let (_, v) = self.value(fr, *value)?;
                self.span = span;
                self.store(&place, &v, span)?;
                if let Some(name) = &place.name {
                    let id = self.points.len() as u32;
                    self.points.push(TracePoint {
                        kind: TraceKind::Store,
                        name: name.clone(),
                        span,
                        regs: (place.base..place.base + place.var_ty.slots() as Reg).collect(),
                        ty: place.var_ty.clone(),
                    });
                    self.push(Item::Trace(Op::Trace { id }, span))?;
                }
                Ok(false)
            }
            Statement::ImageStore { .. } => Err(unsupported("image stores", span)),
            Statement::Atomic { .. } | Statement::ImageAtomic { .. } => {
                Err(unsupported("atomic operations", span))
            }
            Statement::WorkGroupUniformLoad { .. } => Err(unsupported("workgroup memory", span)),
            Statement::Call {
                function,
                arguments,
                result,
            } => {
                self.call(fr, *function, arguments, *result, span)?;
                Ok(false)
            }
            Statement::RayQuery { .. }
            | Statement::RayPipelineFunction(_)
            | Statement::HitObject { .. } => Err(unsupported("ray tracing", span)),
            Statement::SubgroupBallot { .. }
            | Statement::SubgroupGather { .. }
            | Statement::SubgroupCollectiveOperation { .. }
            | Statement::SubgroupBallotFindBit { .. } => {
                Err(unsupported("subgroup operations", span))
            }
            Statement::CooperativeStore { .. } => Err(unsupported("cooperative matrices", span)),
            Statement::DebugPrintf { .. } => Err(unsupported("debugPrintfEXT", span)),
        }
    }

    /// The lanes of `EXEC` leave into mask `into`.
    fn leave(&mut self, fr: &mut Frame<'m>, into: Reg) -> R<()> {
        self.emit(Op::Or {
            d: into,
            a: into,
            b: EXEC,
        })?;
        self.emit(Op::Const { d: EXEC, bits: 0 })?;
        fr.leaves += 1;
        Ok(())
    }

    /// `EXEC` after a construct entered with the lanes `saved`: those lanes
    /// that have not returned, broken out (of the innermost loop or switch,
    /// where `with_break`) or continued since.
    fn rejoin(&mut self, fr: &Frame<'m>, saved: Reg, leaves: usize, with_break: bool) -> R<()> {
        if fr.leaves == leaves {
            return self.emit(Op::Copy { d: EXEC, a: saved });
        }
        self.emit(Op::AndNot {
            d: EXEC,
            a: saved,
            b: fr.ret,
        })?;
        if with_break {
            if let Some(Ctx::Loop { brk, .. } | Ctx::Switch { brk }) = fr.ctx.last() {
                self.emit(Op::AndNot {
                    d: EXEC,
                    a: EXEC,
                    b: *brk,
                })?;
            }
        }
        let cont = fr.ctx.iter().rev().find_map(|c| match c {
            Ctx::Loop { cont, .. } => Some(*cont),
            Ctx::Switch { .. } => None,
        });
        if let Some(cont) = cont {
            self.emit(Op::AndNot {
                d: EXEC,
                a: EXEC,
                b: cont,
            })?;
        }
        Ok(())
    }

    fn lp(
        &mut self,
        fr: &mut Frame<'m>,
        body: &'m Block,
        continuing: &'m Block,
        break_if: Option<Handle<Expression>>,
        span: Span,
    ) -> R<()> {
        let id = self.loops.len() as u32;
        self.loops.push(span);
        let (brk, cont) = (self.reg()?, self.reg()?);
        let (top, end, exit) = (self.label(), self.label(), self.label());
        self.emit(Op::Const { d: brk, bits: 0 })?;
        self.emit(Op::LoopEnter { id })?;
        self.place_label(top)?;
        self.emit(Op::LoopTop { id, cost: end })?;
        self.emit(Op::JumpIfNone { m: EXEC, to: exit })?;
        self.emit(Op::Const { d: cont, bits: 0 })?;
        fr.ctx.push(Ctx::Loop { brk, cont });
        self.block(fr, body)?;
        self.span = span;
        self.emit(Op::Or {
            d: EXEC,
            a: EXEC,
            b: cont,
        })?;
        self.block(fr, continuing)?;
        if let Some(b) = break_if {
            let c = self.scalar(fr, b, span)?;
            self.span = span;
            let t = self.new1(|d| Op::And { d, a: EXEC, b: c })?;
            self.emit(Op::Or {
                d: brk,
                a: brk,
                b: t,
            })?;
            self.emit(Op::AndNot {
                d: EXEC,
                a: EXEC,
                b: c,
            })?;
        }
        fr.ctx.pop();
        self.span = span;
        self.place_label(end)?;
        self.emit(Op::Jump { to: top })?;
        self.place_label(exit)?;
        self.emit(Op::Copy { d: EXEC, a: brk })
    }

    fn switch(
        &mut self,
        fr: &mut Frame<'m>,
        selector: Handle<Expression>,
        cases: &'m [naga::SwitchCase],
        span: Span,
    ) -> R<()> {
        let (ty, sel) = self.value(fr, selector)?;
        let signed = ty.scalar_kind() == Some(Kind::I32);
        let sel = *sel
            .first()
            .ok_or_else(|| unsupported("a switch on a composite", span))?;
        self.span = span;
        let saved = self.reg()?;
        self.emit(Op::Copy { d: saved, a: EXEC })?;
        let brk = self.reg()?;
        self.emit(Op::Const { d: brk, bits: 0 })?;
        let mut masks = Vec::with_capacity(cases.len());
        let mut any = self.konst(0)?;
        for case in cases {
            let bits = match case.value {
                naga::SwitchValue::I32(v) => Some(v as u32),
                naga::SwitchValue::U32(v) => Some(v),
                naga::SwitchValue::Default => None,
            };
            match bits {
                Some(bits) => {
                    let k = self.konst(bits)?;
                    let m = self.new1(|d| Op::I2 {
                        f: I2::Cmp(Cmp::Eq),
                        signed,
                        d,
                        a: sel,
                        b: k,
                    })?;
                    any = self.new1(|d| Op::Or { d, a: any, b: m })?;
                    masks.push(Some(m));
                }
                None => masks.push(None),
            }
        }
        let default = self.new1(|d| Op::AndNot {
            d,
            a: saved,
            b: any,
        })?;
        fr.ctx.push(Ctx::Switch { brk });
        let leaves = fr.leaves;
        let mut falls = false;
        for (case, m) in cases.iter().zip(masks) {
            let m = m.unwrap_or(default);
            if falls {
                let t = self.new1(|d| Op::And { d, a: saved, b: m })?;
                self.emit(Op::Or {
                    d: EXEC,
                    a: EXEC,
                    b: t,
                })?;
            } else {
                self.emit(Op::And {
                    d: EXEC,
                    a: saved,
                    b: m,
                })?;
            }
            let skip = self.label();
            self.emit(Op::JumpIfNone { m: EXEC, to: skip })?;
            self.block(fr, &case.body)?;
            self.span = span;
            self.place_label(skip)?;
            falls = case.fall_through;
        }
        fr.ctx.pop();
        // Every lane that entered goes on, but those that returned or
        // continued the enclosing loop.
        let changed = fr.leaves;
        fr.leaves = leaves + 1;
        self.rejoin(fr, saved, leaves, false)?;
        fr.leaves = changed;
        Ok(())
    }

    fn call(
        &mut self,
        fr: &mut Frame<'m>,
        function: Handle<Function>,
        arguments: &[Handle<Expression>],
        result: Option<Handle<Expression>>,
        span: Span,
    ) -> R<()> {
        if self.depth >= self.limits.max_call_depth {
            return Err(InterpError::TooLarge {
                what: "nested calls",
                limit: self.limits.max_call_depth,
            });
        }
        let callee = self
            .module
            .functions
            .try_get(function)
            .map_err(|_| unsupported("a call to a function the module lacks", span))?;
        let mut args = Vec::with_capacity(arguments.len());
        for &a in arguments {
            args.push(self.expr(fr, a)?);
        }
        self.span = span;
        let saved = self.reg()?;
        self.emit(Op::Copy { d: saved, a: EXEC })?;
        let result_ty = match &callee.result {
            Some(r) => {
                let ty = self.type_of(r.ty, span)?;
                let first = self.alloc(ty.slots())?;
                Some((
                    ty.clone(),
                    (first..first + ty.slots() as Reg).collect::<Vec<_>>(),
                ))
            }
            None => None,
        };
        let ret = self.reg()?;
        let mut frame = Frame::new(callee, args, ret, result_ty.as_ref());
        self.depth += 1;
        let done = self.function(&mut frame);
        self.depth -= 1;
        done?;
        self.span = span;
        self.emit(Op::Copy { d: EXEC, a: saved })?;
        if let Some((ty, regs)) = result_ty {
            let name = callee
                .name
                .clone()
                .unwrap_or_else(|| "a function".to_string());
            let id = self.points.len() as u32;
            self.points.push(TracePoint {
                kind: TraceKind::Return,
                name,
                span,
                regs: regs.clone(),
                ty: ty.clone(),
            });
            self.push(Item::Trace(Op::Trace { id }, span))?;
            if let Some(r) = result {
                if let Some(slot) = fr.exprs.get_mut(r.index()) {
                    *slot = Some(Val::Value(ty, regs));
                }
            }
        }
        Ok(())
    }

    // ---- places ----

    fn pointer(&mut self, fr: &mut Frame<'m>, h: Handle<Expression>, span: Span) -> R<Place> {
        match self.expr(fr, h)? {
            Val::Ptr(p) => Ok(p),
            Val::Value(..) => Err(unsupported("a value where a pointer is expected", span)),
        }
    }

    fn load(&mut self, p: &Place, span: Span) -> R<Val> {
        let n = p.ty.slots();
        let first = p.base + p.offset as Reg;
        let regs = match p.dynamic {
            None if p.uniform => (first..first + n as Reg).collect(),
            None => {
                let mut out = Vec::with_capacity(n);
                for j in 0..n as Reg {
                    out.push(self.new1(|d| Op::Copy { d, a: first + j })?);
                }
                out
            }
            Some((index, stride, len)) => {
                let mut out = Vec::with_capacity(n);
                for j in 0..n as Reg {
                    out.push(self.new1(|d| Op::LoadIndexed {
                        d,
                        base: first + j,
                        stride,
                        len,
                        index,
                    })?);
                }
                out
            }
        };
        let _ = span;
        Ok(Val::Value(p.ty.clone(), regs))
    }

    fn store(&mut self, p: &Place, v: &[Reg], span: Span) -> R<()> {
        if p.uniform {
            return Err(unsupported("a store to a uniform", span));
        }
        if v.len() != p.ty.slots() {
            return Err(unsupported("a store of another type", span));
        }
        let first = p.base + p.offset as Reg;
        for (j, &a) in v.iter().enumerate() {
            let d = first + j as Reg;
            match p.dynamic {
                None => self.emit(Op::Masked { d, a })?,
                Some((index, stride, len)) => self.emit(Op::StoreIndexed {
                    base: d,
                    stride,
                    len,
                    index,
                    a,
                })?,
            }
        }
        Ok(())
    }

    fn global(&mut self, g: Handle<naga::GlobalVariable>, span: Span) -> R<Val> {
        let slot = match self.globals.iter().find(|s| s.handle == g) {
            Some(s) => s.clone(),
            None => {
                let gv = self
                    .module
                    .global_variables
                    .try_get(g)
                    .map_err(|_| unsupported("a global the module lacks", span))?;
                let uniform = match gv.space {
                    naga::AddressSpace::Private | naga::AddressSpace::Function => false,
                    naga::AddressSpace::Uniform => true,
                    naga::AddressSpace::Handle => {
                        return Err(unsupported("textures and samplers", span))
                    }
                    naga::AddressSpace::WorkGroup => {
                        return Err(unsupported("workgroup memory", span))
                    }
                    naga::AddressSpace::Storage { .. } => {
                        return Err(unsupported("storage buffers", span))
                    }
                    naga::AddressSpace::Immediate => {
                        return Err(unsupported("push constants", span))
                    }
                    naga::AddressSpace::TaskPayload
                    | naga::AddressSpace::RayPayload
                    | naga::AddressSpace::IncomingRayPayload => {
                        return Err(unsupported("mesh and ray payloads", span))
                    }
                };
                let ty = self.type_of(gv.ty, span)?;
                let init = match gv.init {
                    Some(init) => {
                        let bits = self.const_bits(init, 0)?;
                        if bits.len() != ty.slots() {
                            return Err(unsupported("an initialiser of another type", span));
                        }
                        bits
                    }
                    None => vec![0; ty.slots()],
                };
                let first_reg = self.alloc(ty.slots())?;
                let name = gv
                    .name
                    .clone()
                    .unwrap_or_else(|| format!("global {}", g.index()));
                let s = GlobalSlot {
                    handle: g,
                    name,
                    uniform,
                    ty,
                    first_reg,
                    init,
                };
                self.globals.push(s.clone());
                s
            }
        };
        Ok(Val::Ptr(Place {
            base: slot.first_reg,
            var_ty: slot.ty.clone(),
            ty: slot.ty,
            offset: 0,
            dynamic: None,
            name: None,
            uniform: slot.uniform,
        }))
    }

    /// The bits of a constant expression of the module.
    fn const_bits(&self, h: Handle<Expression>, depth: usize) -> R<Vec<u32>> {
        let span = self.module.global_expressions.get_span(h);
        if depth > 64 {
            return Err(unsupported("constants nested more than 64 deep", span));
        }
        let e = self
            .module
            .global_expressions
            .try_get(h)
            .map_err(|_| unsupported("a constant the module lacks", span))?;
        match e {
            Expression::Literal(l) => Ok(vec![literal_bits(l, span)?.1]),
            Expression::Constant(c) => {
                let c = self
                    .module
                    .constants
                    .try_get(*c)
                    .map_err(|_| unsupported("a constant the module lacks", span))?;
                self.const_bits(c.init, depth + 1)
            }
            Expression::ZeroValue(t) => Ok(vec![0; self.type_of(*t, span)?.slots()]),
            Expression::Compose { components, .. } => {
                let mut out = Vec::new();
                for &c in components {
                    out.extend(self.const_bits(c, depth + 1)?);
                }
                Ok(out)
            }
            Expression::Splat { size, value } => {
                let v = self.const_bits(*value, depth + 1)?;
                Ok(v.repeat(*size as usize))
            }
            _ => Err(unsupported("this kind of constant expression", span)),
        }
    }

    // ---- expressions ----

    fn value(&mut self, fr: &mut Frame<'m>, h: Handle<Expression>) -> R<(Ty, Vec<Reg>)> {
        match self.expr(fr, h)? {
            Val::Value(ty, regs) => Ok((ty, regs)),
            Val::Ptr(_) => Err(unsupported(
                "a pointer where a value is expected",
                fr.f.expressions.get_span(h),
            )),
        }
    }

    fn scalar(&mut self, fr: &mut Frame<'m>, h: Handle<Expression>, span: Span) -> R<Reg> {
        let (_, regs) = self.value(fr, h)?;
        match regs.as_slice() {
            [r] => Ok(*r),
            _ => Err(unsupported("a composite where a scalar is expected", span)),
        }
    }

    fn expr(&mut self, fr: &mut Frame<'m>, h: Handle<Expression>) -> R<Val> {
        if let Some(Some(v)) = fr.exprs.get(h.index()) {
            return Ok(v.clone());
        }
        let e =
            fr.f.expressions
                .try_get(h)
                .map_err(|_| unsupported("an expression the function lacks", self.span))?;
        let mut span = fr.f.expressions.get_span(h);
        if !span.is_defined() {
            span = self.span;
        }
        let timeless = matches!(
            e,
            Expression::FunctionArgument(_)
                | Expression::GlobalVariable(_)
                | Expression::LocalVariable(_)
                | Expression::CallResult(_)
                | Expression::Literal(_)
                | Expression::Constant(_)
                | Expression::ZeroValue(_)
        );
        let deferred = !timeless && !fr.emitted.get(h.index()).copied().unwrap_or(false);
        let (was_prologue, was_span) = (self.in_prologue, self.span);
        if deferred {
            // A constant expression of the function: computed once, before
            // the code runs.
            self.in_prologue = true;
        }
        self.span = span;
        let v = self.expr_inner(fr, e, span);
        self.in_prologue = was_prologue;
        self.span = was_span;
        let v = v?;
        if let Some(slot) = fr.exprs.get_mut(h.index()) {
            *slot = Some(v.clone());
        }
        Ok(v)
    }

    fn expr_inner(&mut self, fr: &mut Frame<'m>, e: &'m Expression, span: Span) -> R<Val> {
        let timed = |what: &str, c: &Self| {
            if c.in_prologue {
                Err(unsupported(format!("{what} outside an Emit"), span))
            } else {
                Ok(())
            }
        };
        match e {
            Expression::Literal(l) => {
                let (k, bits) = literal_bits(l, span)?;
                Ok(Val::Value(Ty::Scalar(k), vec![self.konst(bits)?]))
            }
            Expression::Constant(c) => {
                let cst = self
                    .module
                    .constants
                    .try_get(*c)
                    .map_err(|_| unsupported("a constant the module lacks", span))?;
                let ty = self.type_of(cst.ty, span)?;
                let bits = self.const_bits(cst.init, 0)?;
                if bits.len() != ty.slots() {
                    return Err(unsupported("a constant of another type", span));
                }
                let mut regs = Vec::with_capacity(bits.len());
                for b in bits {
                    regs.push(self.konst(b)?);
                }
                Ok(Val::Value(ty, regs))
            }
            Expression::Override(_) => Err(unsupported("pipeline overrides", span)),
            Expression::ZeroValue(t) => {
                let ty = self.type_of(*t, span)?;
                let z = self.konst(0)?;
                Ok(Val::Value(ty.clone(), vec![z; ty.slots()]))
            }
            Expression::Compose { ty, components } => {
                let ty = self.type_of(*ty, span)?;
                let mut regs = Vec::with_capacity(ty.slots());
                for &c in components {
                    regs.extend(self.value(fr, c)?.1);
                }
                if regs.len() != ty.slots() {
                    return Err(unsupported("a constructor of the wrong size", span));
                }
                Ok(Val::Value(ty, regs))
            }
            Expression::Access { base, index } => {
                let b = self.expr(fr, *base)?;
                let i = self.scalar(fr, *index, span)?;
                match b {
                    Val::Ptr(p) => {
                        if p.dynamic.is_some() {
                            return Err(unsupported(
                                "two indices known only at run time into one variable",
                                span,
                            ));
                        }
                        let (elem, len) = element(&p.ty, span)?;
                        let stride = elem.slots() as u32;
                        Ok(Val::Ptr(Place {
                            ty: elem,
                            dynamic: Some((i, stride, len)),
                            ..p
                        }))
                    }
                    Val::Value(ty, regs) => {
                        let (elem, len) = element(&ty, span)?;
                        let stride = elem.slots();
                        let base = self.alloc(regs.len())?;
                        for (j, &a) in regs.iter().enumerate() {
                            self.emit(Op::Copy {
                                d: base + j as Reg,
                                a,
                            })?;
                        }
                        let mut out = Vec::with_capacity(stride);
                        for j in 0..stride as Reg {
                            out.push(self.new1(|d| Op::LoadIndexed {
                                d,
                                base: base + j,
                                stride: stride as u32,
                                len,
                                index: i,
                            })?);
                        }
                        Ok(Val::Value(elem, out))
                    }
                }
            }
            Expression::AccessIndex { base, index } => match self.expr(fr, *base)? {
                Val::Ptr(p) => {
                    let (off, ty) =
                        p.ty.part(*index)
                            .ok_or_else(|| unsupported("an index past the end", span))?;
                    Ok(Val::Ptr(Place {
                        ty,
                        offset: p.offset + off,
                        ..p
                    }))
                }
                Val::Value(ty, regs) => {
                    let (off, sub) = ty
                        .part(*index)
                        .ok_or_else(|| unsupported("an index past the end", span))?;
                    let regs = regs
                        .get(off..off + sub.slots())
                        .ok_or_else(|| unsupported("an index past the end", span))?
                        .to_vec();
                    Ok(Val::Value(sub, regs))
                }
            },
            Expression::Splat { size, value } => {
                let (ty, regs) = self.value(fr, *value)?;
                let (Some(k), [r]) = (ty.scalar_kind(), regs.as_slice()) else {
                    return Err(unsupported("a splat of a composite", span));
                };
                Ok(Val::Value(
                    Ty::Vector(*size as u8, k),
                    vec![*r; *size as usize],
                ))
            }
            Expression::Swizzle {
                size,
                vector,
                pattern,
            } => {
                let (ty, regs) = self.value(fr, *vector)?;
                let k = ty
                    .scalar_kind()
                    .ok_or_else(|| unsupported("a swizzle of a composite", span))?;
                let mut out = Vec::with_capacity(*size as usize);
                for c in &pattern[..*size as usize] {
                    out.push(
                        *regs
                            .get(*c as usize)
                            .ok_or_else(|| unsupported("a swizzle past the end", span))?,
                    );
                }
                Ok(Val::Value(Ty::Vector(*size as u8, k), out))
            }
            Expression::FunctionArgument(i) => {
                timed("an argument", self)?;
                fr.args
                    .get(*i as usize)
                    .cloned()
                    .ok_or_else(|| unsupported("an argument the function lacks", span))
            }
            Expression::GlobalVariable(g) => self.global(*g, span),
            Expression::LocalVariable(l) => fr
                .locals
                .get(l.index())
                .cloned()
                .flatten()
                .map(Val::Ptr)
                .ok_or_else(|| unsupported("a local the function lacks", span)),
            Expression::Load { pointer } => {
                timed("a load", self)?;
                let p = self.pointer(fr, *pointer, span)?;
                self.load(&p, span)
            }
            Expression::ImageSample { .. }
            | Expression::ImageLoad { .. }
            | Expression::ImageQuery { .. } => Err(unsupported("textures and images", span)),
            Expression::Unary { op, expr } => {
                let (ty, regs) = self.value(fr, *expr)?;
                let k = ty
                    .scalar_kind()
                    .ok_or_else(|| unsupported("an operator on a composite", span))?;
                let mut out = Vec::with_capacity(regs.len());
                for a in regs {
                    out.push(match (op, k) {
                        (UnaryOperator::Negate, Kind::F32) => self.fop1(F1::Neg, a)?,
                        (UnaryOperator::Negate, Kind::I32 | Kind::U32) => {
                            self.new1(|d| Op::I1 {
                                f: I1::Neg,
                                signed: true,
                                d,
                                a,
                            })?
                        }
                        (UnaryOperator::LogicalNot | UnaryOperator::BitwiseNot, Kind::Bool) => {
                            self.new1(|d| Op::Not { d, a })?
                        }
                        (UnaryOperator::BitwiseNot, Kind::I32 | Kind::U32) => {
                            self.new1(|d| Op::I1 {
                                f: I1::Not,
                                signed: true,
                                d,
                                a,
                            })?
                        }
                        (UnaryOperator::Negate, Kind::Bool)
                        | (UnaryOperator::LogicalNot, Kind::F32 | Kind::I32 | Kind::U32)
                        | (UnaryOperator::BitwiseNot, Kind::F32) => {
                            return Err(unsupported(format!("{op:?} on {}", k.name()), span))
                        }
                    });
                }
                Ok(Val::Value(ty, out))
            }
            Expression::Binary { op, left, right } => self.binary(fr, *op, *left, *right, span),
            Expression::Select {
                condition,
                accept,
                reject,
            } => {
                let (_, c) = self.value(fr, *condition)?;
                let (ty, a) = self.value(fr, *accept)?;
                let (_, b) = self.value(fr, *reject)?;
                if a.len() != b.len() || (c.len() != 1 && c.len() != a.len()) {
                    return Err(unsupported("a select of mismatched sizes", span));
                }
                let mut out = Vec::with_capacity(a.len());
                for j in 0..a.len() {
                    let cj = c[if c.len() == 1 { 0 } else { j }];
                    let (aj, bj) = (a[j], b[j]);
                    out.push(self.new1(|d| Op::Select {
                        d,
                        c: cj,
                        a: aj,
                        b: bj,
                    })?);
                }
                Ok(Val::Value(ty, out))
            }
            Expression::Derivative { .. } => {
                Err(unsupported("derivatives (dFdx, dFdy, fwidth)", span))
            }
            Expression::Relational { fun, argument } => {
                let (_, regs) = self.value(fr, *argument)?;
                match fun {
                    RelationalFunction::All | RelationalFunction::Any => {
                        let mut acc = regs[0];
                        for &r in &regs[1..] {
                            acc = if *fun == RelationalFunction::All {
                                self.new1(|d| Op::And { d, a: acc, b: r })?
                            } else {
                                self.new1(|d| Op::Or { d, a: acc, b: r })?
                            };
                        }
                        Ok(Val::Value(Ty::Scalar(Kind::Bool), vec![acc]))
                    }
                    RelationalFunction::IsNan | RelationalFunction::IsInf => {
                        let inf = self.kf(f32::INFINITY)?;
                        let mut out = Vec::with_capacity(regs.len());
                        for a in regs.iter().copied() {
                            out.push(if *fun == RelationalFunction::IsNan {
                                self.new1(|d| Op::FCmp {
                                    c: Cmp::Ne,
                                    d,
                                    a,
                                    b: a,
                                })?
                            } else {
                                let m = self.new1(|d| Op::F1 { f: F1::Abs, d, a })?;
                                self.new1(|d| Op::FCmp {
                                    c: Cmp::Eq,
                                    d,
                                    a: m,
                                    b: inf,
                                })?
                            });
                        }
                        let ty = if out.len() == 1 {
                            Ty::Scalar(Kind::Bool)
                        } else {
                            Ty::Vector(out.len() as u8, Kind::Bool)
                        };
                        Ok(Val::Value(ty, out))
                    }
                }
            }
            Expression::Math {
                fun,
                arg,
                arg1,
                arg2,
                arg3,
            } => {
                let mut args = Vec::with_capacity(4);
                for a in [Some(*arg), *arg1, *arg2, *arg3].into_iter().flatten() {
                    args.push(self.value(fr, a)?);
                }
                self.math(*fun, &args, span)
            }
            Expression::As { expr, target } => {
                let (ty, regs) = self.value(fr, *expr)?;
                let from = ty
                    .scalar_kind()
                    .ok_or_else(|| unsupported("a conversion of a composite", span))?;
                let to = Kind::of(*target).map_err(|w| unsupported(w, span))?;
                let mut out = Vec::with_capacity(regs.len());
                for a in regs.iter().copied() {
                    out.push(self.convert(from, to, a)?);
                }
                let ty = match ty {
                    Ty::Vector(n, _) => Ty::Vector(n, to),
                    _ => Ty::Scalar(to),
                };
                Ok(Val::Value(ty, out))
            }
            Expression::Bitcast { expr, ty } => {
                let (from, regs) = self.value(fr, *expr)?;
                let to = self.type_of(*ty, span)?;
                if to.slots() != regs.len()
                    || from.scalar_kind() == Some(Kind::Bool)
                    || to.scalar_kind().is_none()
                    || to.scalar_kind() == Some(Kind::Bool)
                {
                    return Err(unsupported("this bitcast", span));
                }
                Ok(Val::Value(to, regs))
            }
            Expression::CallResult(_) => Err(unsupported("a call's result before the call", span)),
            Expression::AtomicResult { .. } => Err(unsupported("atomic operations", span)),
            Expression::WorkGroupUniformLoadResult { .. } => {
                Err(unsupported("workgroup memory", span))
            }
            Expression::ArrayLength(_) => Err(unsupported("runtime-sized arrays", span)),
            Expression::RayQueryVertexPositions { .. }
            | Expression::RayQueryProceedResult
            | Expression::RayQueryGetIntersection { .. }
            | Expression::HitObjectQuery { .. } => Err(unsupported("ray tracing", span)),
            Expression::SubgroupBallotResult | Expression::SubgroupOperationResult { .. } => {
                Err(unsupported("subgroup operations", span))
            }
            Expression::CooperativeLoad { .. } | Expression::CooperativeMultiplyAdd { .. } => {
                Err(unsupported("cooperative matrices", span))
            }
        }
    }

    fn convert(&mut self, from: Kind, to: Kind, a: Reg) -> R<Reg> {
        let cvt = |c: &mut Self, f: Cvt| c.new1(|d| Op::Cvt { f, d, a });
        match (from, to) {
            (Kind::F32, Kind::F32)
            | (Kind::I32, Kind::I32 | Kind::U32)
            | (Kind::U32, Kind::I32 | Kind::U32)
            | (Kind::Bool, Kind::Bool) => Ok(a),
            (Kind::F32, Kind::I32) => cvt(self, Cvt::FToI),
            (Kind::F32, Kind::U32) => cvt(self, Cvt::FToU),
            (Kind::I32, Kind::F32) => cvt(self, Cvt::IToF),
            (Kind::U32, Kind::F32) => cvt(self, Cvt::UToF),
            (Kind::I32 | Kind::U32, Kind::Bool) => cvt(self, Cvt::NonZero),
            (Kind::F32, Kind::Bool) => {
                let z = self.kf(0.0)?;
                self.new1(|d| Op::FCmp {
                    c: Cmp::Ne,
                    d,
                    a,
                    b: z,
                })
            }
            (Kind::Bool, Kind::F32 | Kind::I32 | Kind::U32) => {
                let (one, zero) = if to == Kind::F32 {
                    (self.kf(1.0)?, self.kf(0.0)?)
                } else {
                    (self.konst(1)?, self.konst(0)?)
                };
                self.new1(|d| Op::Select {
                    d,
                    c: a,
                    a: one,
                    b: zero,
                })
            }
        }
    }

    fn binary(
        &mut self,
        fr: &mut Frame<'m>,
        op: BinaryOperator,
        left: Handle<Expression>,
        right: Handle<Expression>,
        span: Span,
    ) -> R<Val> {
        use BinaryOperator as B;
        let (lt, l) = self.value(fr, left)?;
        let (rt, r) = self.value(fr, right)?;
        let (Some(k), Some(_)) = (lt.scalar_kind(), rt.scalar_kind()) else {
            return Err(unsupported(format!("{op:?} on composites"), span));
        };
        let n = l.len().max(r.len());
        if l.len() != r.len() && l.len() != 1 && r.len() != 1 {
            return Err(unsupported(
                format!("{op:?} on vectors of different sizes"),
                span,
            ));
        }
        let bad = || unsupported(format!("{op:?} on {}", k.name()), span);
        let cmp = |op: B| match op {
            B::Equal => Some(Cmp::Eq),
            B::NotEqual => Some(Cmp::Ne),
            B::Less => Some(Cmp::Lt),
            B::LessEqual => Some(Cmp::Le),
            B::Greater => Some(Cmp::Gt),
            B::GreaterEqual => Some(Cmp::Ge),
            B::Add
            | B::Subtract
            | B::Multiply
            | B::Divide
            | B::Modulo
            | B::And
            | B::ExclusiveOr
            | B::InclusiveOr
            | B::LogicalAnd
            | B::LogicalOr
            | B::ShiftLeft
            | B::ShiftRight => None,
        };
        let is_cmp = cmp(op).is_some();
        let mut out = Vec::with_capacity(n);
        for j in 0..n {
            let a = l[if l.len() == 1 { 0 } else { j }];
            let b = r[if r.len() == 1 { 0 } else { j }];
            let d = self.reg()?;
            let instr = match k {
                Kind::F32 => match (op, cmp(op)) {
                    (_, Some(c)) => Op::FCmp { c, d, a, b },
                    (B::Add, None) => Op::F2 {
                        f: F2::Add,
                        d,
                        a,
                        b,
                    },
                    (B::Subtract, None) => Op::F2 {
                        f: F2::Sub,
                        d,
                        a,
                        b,
                    },
                    (B::Multiply, None) => Op::F2 {
                        f: F2::Mul,
                        d,
                        a,
                        b,
                    },
                    (B::Divide, None) => Op::F2 {
                        f: F2::Div,
                        d,
                        a,
                        b,
                    },
                    (B::Modulo, None) => Op::F2 {
                        f: F2::Rem,
                        d,
                        a,
                        b,
                    },
                    _ => return Err(bad()),
                },
                Kind::I32 | Kind::U32 => {
                    let signed = k == Kind::I32;
                    let f = match (op, cmp(op)) {
                        (_, Some(c)) => I2::Cmp(c),
                        (B::Add, None) => I2::Add,
                        (B::Subtract, None) => I2::Sub,
                        (B::Multiply, None) => I2::Mul,
                        (B::Divide, None) => I2::Div,
                        (B::Modulo, None) => I2::Rem,
                        (B::And, None) => I2::And,
                        (B::InclusiveOr, None) => I2::Or,
                        (B::ExclusiveOr, None) => I2::Xor,
                        (B::ShiftLeft, None) => I2::Shl,
                        (B::ShiftRight, None) => I2::Shr,
                        _ => return Err(bad()),
                    };
                    Op::I2 { f, signed, d, a, b }
                }
                Kind::Bool => match op {
                    B::And | B::LogicalAnd => Op::And { d, a, b },
                    B::InclusiveOr | B::LogicalOr => Op::Or { d, a, b },
                    B::NotEqual | B::ExclusiveOr => Op::Xor { d, a, b },
                    B::Equal => {
                        let x = self.new1(|d| Op::Xor { d, a, b })?;
                        Op::Not { d, a: x }
                    }
                    _ => return Err(bad()),
                },
            };
            self.emit(instr)?;
            out.push(d);
        }
        let kind = if is_cmp { Kind::Bool } else { k };
        let ty = if n == 1 {
            Ty::Scalar(kind)
        } else {
            Ty::Vector(n as u8, kind)
        };
        Ok(Val::Value(ty, out))
    }

    fn dot(&mut self, a: &[Reg], b: &[Reg], k: Kind) -> R<Reg> {
        let mut acc = None;
        for (&x, &y) in a.iter().zip(b) {
            let p = match k {
                Kind::F32 => self.fop2(F2::Mul, x, y)?,
                Kind::I32 | Kind::U32 | Kind::Bool => self.new1(|d| Op::I2 {
                    f: I2::Mul,
                    signed: true,
                    d,
                    a: x,
                    b: y,
                })?,
            };
            acc = Some(match (acc, k) {
                (None, _) => p,
                (Some(s), Kind::F32) => self.fop2(F2::Add, s, p)?,
                (Some(s), Kind::I32 | Kind::U32 | Kind::Bool) => self.new1(|d| Op::I2 {
                    f: I2::Add,
                    signed: true,
                    d,
                    a: s,
                    b: p,
                })?,
            });
        }
        acc.ok_or(InterpError::Unsupported {
            what: "a dot product of nothing".to_string(),
            span: self.span,
        })
    }

    fn math(&mut self, fun: MathFunction, args: &[(Ty, Vec<Reg>)], span: Span) -> R<Val> {
        use MathFunction as M;
        let arity = |n: usize| -> R<()> {
            if args.len() == n {
                Ok(())
            } else {
                Err(unsupported(
                    format!("{fun:?} with {} arguments", args.len()),
                    span,
                ))
            }
        };
        let (ty0, a0) = args
            .first()
            .cloned()
            .ok_or_else(|| unsupported(format!("{fun:?} without arguments"), span))?;
        let k = ty0
            .scalar_kind()
            .ok_or_else(|| unsupported(format!("{fun:?} of a composite"), span))?;
        let float = |what: M| -> R<()> {
            if k == Kind::F32 {
                Ok(())
            } else {
                Err(unsupported(format!("{what:?} of {}", k.name()), span))
            }
        };
        let width = args.iter().map(|(_, r)| r.len()).max().unwrap_or(1);
        let shaped = |n: usize, kind: Kind| {
            if n == 1 {
                Ty::Scalar(kind)
            } else {
                Ty::Vector(n as u8, kind)
            }
        };
        let at = |i: usize, j: usize| -> Reg {
            let r = &args[i].1;
            r[if r.len() == 1 { 0 } else { j.min(r.len() - 1) }]
        };
        // Component-wise float functions.
        let f1 = match fun {
            M::Cos => Some(F1::Cos),
            M::Cosh => Some(F1::Cosh),
            M::Sin => Some(F1::Sin),
            M::Sinh => Some(F1::Sinh),
            M::Tan => Some(F1::Tan),
            M::Tanh => Some(F1::Tanh),
            M::Acos => Some(F1::Acos),
            M::Asin => Some(F1::Asin),
            M::Atan => Some(F1::Atan),
            M::Asinh => Some(F1::Asinh),
            M::Acosh => Some(F1::Acosh),
            M::Atanh => Some(F1::Atanh),
            M::Radians => Some(F1::Radians),
            M::Degrees => Some(F1::Degrees),
            M::Ceil => Some(F1::Ceil),
            M::Floor => Some(F1::Floor),
            M::Round => Some(F1::Round),
            M::Fract => Some(F1::Fract),
            M::Trunc => Some(F1::Trunc),
            M::Exp => Some(F1::Exp),
            M::Exp2 => Some(F1::Exp2),
            M::Log => Some(F1::Log),
            M::Log2 => Some(F1::Log2),
            M::Sqrt => Some(F1::Sqrt),
            M::InverseSqrt => Some(F1::InverseSqrt),
            M::Saturate => Some(F1::Saturate),
            M::Abs if k == Kind::F32 => Some(F1::Abs),
            M::Sign if k == Kind::F32 => Some(F1::Sign),
            _ => None,
        };
        if let Some(f) = f1 {
            arity(1)?;
            float(fun)?;
            let mut out = Vec::with_capacity(a0.len());
            for &a in &a0 {
                out.push(self.fop1(f, a)?);
            }
            return Ok(Val::Value(ty0, out));
        }
        let f2 = match fun {
            M::Min if k == Kind::F32 => Some(F2::Min),
            M::Max if k == Kind::F32 => Some(F2::Max),
            M::Pow => Some(F2::Pow),
            M::Atan2 => Some(F2::Atan2),
            M::Step => Some(F2::Step),
            _ => None,
        };
        if let Some(f) = f2 {
            arity(2)?;
            float(fun)?;
            let mut out = Vec::with_capacity(width);
            for j in 0..width {
                out.push(self.fop2(f, at(0, j), at(1, j))?);
            }
            return Ok(Val::Value(shaped(width, Kind::F32), out));
        }
        let f3 = match fun {
            M::Clamp if k == Kind::F32 => Some(F3::Clamp),
            M::Mix => Some(F3::Mix),
            M::SmoothStep => Some(F3::SmoothStep),
            M::Fma => Some(F3::MulAdd),
            _ => None,
        };
        if let Some(f) = f3 {
            arity(3)?;
            float(fun)?;
            if args[2].0.scalar_kind() != Some(Kind::F32) {
                return Err(unsupported(
                    format!("{fun:?} with a boolean selector"),
                    span,
                ));
            }
            let mut out = Vec::with_capacity(width);
            for j in 0..width {
                let (a, b, c) = (at(0, j), at(1, j), at(2, j));
                out.push(self.new1(|d| Op::F3 { f, d, a, b, c })?);
            }
            return Ok(Val::Value(shaped(width, Kind::F32), out));
        }
        let signed = k == Kind::I32;
        let int2 = |c: &mut Self, f: I2, a: Reg, b: Reg| c.new1(|d| Op::I2 { f, signed, d, a, b });
        match fun {
            M::Abs | M::Sign => {
                arity(1)?;
                let f = if fun == M::Abs { I1::Abs } else { I1::Sign };
                let mut out = Vec::with_capacity(a0.len());
                for &a in &a0 {
                    out.push(self.new1(|d| Op::I1 { f, signed, d, a })?);
                }
                Ok(Val::Value(ty0, out))
            }
            M::Min | M::Max | M::Clamp => {
                arity(if fun == M::Clamp { 3 } else { 2 })?;
                let mut out = Vec::with_capacity(width);
                for j in 0..width {
                    let v = match fun {
                        M::Min => int2(self, I2::Min, at(0, j), at(1, j))?,
                        M::Max => int2(self, I2::Max, at(0, j), at(1, j))?,
                        _ => {
                            let lo = int2(self, I2::Max, at(0, j), at(1, j))?;
                            int2(self, I2::Min, lo, at(2, j))?
                        }
                    };
                    out.push(v);
                }
                Ok(Val::Value(shaped(width, k), out))
            }
            M::Dot => {
                arity(2)?;
                let d = self.dot(&a0, &args[1].1, k)?;
                Ok(Val::Value(Ty::Scalar(k), vec![d]))
            }
            M::Cross => {
                arity(2)?;
                float(fun)?;
                let (a, b) = (&a0, &args[1].1);
                if a.len() != 3 || b.len() != 3 {
                    return Err(unsupported("cross of vectors that are not vec3", span));
                }
                let mut out = Vec::with_capacity(3);
                for (i, j) in [(1, 2), (2, 0), (0, 1)] {
                    let p = self.fop2(F2::Mul, a[i], b[j])?;
                    let q = self.fop2(F2::Mul, b[i], a[j])?;
                    out.push(self.fop2(F2::Sub, p, q)?);
                }
                Ok(Val::Value(Ty::Vector(3, Kind::F32), out))
            }
            M::Length | M::Distance => {
                arity(if fun == M::Length { 1 } else { 2 })?;
                float(fun)?;
                let v = if fun == M::Distance {
                    let mut v = Vec::with_capacity(width);
                    for j in 0..width {
                        v.push(self.fop2(F2::Sub, at(0, j), at(1, j))?);
                    }
                    v
                } else {
                    a0.clone()
                };
                let l = if v.len() == 1 {
                    self.fop1(F1::Abs, v[0])?
                } else {
                    let s = self.dot(&v, &v, Kind::F32)?;
                    self.fop1(F1::Sqrt, s)?
                };
                Ok(Val::Value(Ty::Scalar(Kind::F32), vec![l]))
            }
            M::Normalize => {
                arity(1)?;
                float(fun)?;
                let s = self.dot(&a0, &a0, Kind::F32)?;
                let r = self.fop1(F1::InverseSqrt, s)?;
                let mut out = Vec::with_capacity(a0.len());
                for &a in &a0 {
                    out.push(self.fop2(F2::Mul, a, r)?);
                }
                Ok(Val::Value(ty0, out))
            }
            M::FaceForward => {
                arity(3)?;
                float(fun)?;
                let d = self.dot(&args[2].1, &args[1].1, Kind::F32)?;
                let z = self.kf(0.0)?;
                let m = self.new1(|dd| Op::FCmp {
                    c: Cmp::Lt,
                    d: dd,
                    a: d,
                    b: z,
                })?;
                let mut out = Vec::with_capacity(a0.len());
                for &a in &a0 {
                    let n = self.fop1(F1::Neg, a)?;
                    out.push(self.new1(|d| Op::Select { d, c: m, a, b: n })?);
                }
                Ok(Val::Value(ty0, out))
            }
            M::Reflect => {
                // I − 2·dot(N, I)·N
                arity(2)?;
                float(fun)?;
                let (i, n) = (&a0, &args[1].1);
                let d = self.dot(n, i, Kind::F32)?;
                let two = self.kf(2.0)?;
                let t = self.fop2(F2::Mul, two, d)?;
                let mut out = Vec::with_capacity(i.len());
                for (&ic, &nc) in i.iter().zip(n) {
                    let s = self.fop2(F2::Mul, t, nc)?;
                    out.push(self.fop2(F2::Sub, ic, s)?);
                }
                Ok(Val::Value(ty0, out))
            }
            M::Refract => {
                // k = 1 − η²·(1 − dot(N, I)²); 0 where k < 0, else
                // η·I − (η·dot(N, I) + √k)·N.
                arity(3)?;
                float(fun)?;
                let (i, n) = (&a0, &args[1].1);
                let eta = args[2].1[0];
                let d = self.dot(n, i, Kind::F32)?;
                let one = self.kf(1.0)?;
                let zero = self.kf(0.0)?;
                let dd = self.fop2(F2::Mul, d, d)?;
                let q = self.fop2(F2::Sub, one, dd)?;
                let e2 = self.fop2(F2::Mul, eta, eta)?;
                let e2q = self.fop2(F2::Mul, e2, q)?;
                let kk = self.fop2(F2::Sub, one, e2q)?;
                let neg = self.new1(|x| Op::FCmp {
                    c: Cmp::Lt,
                    d: x,
                    a: kk,
                    b: zero,
                })?;
                let k0 = self.fop2(F2::Max, kk, zero)?;
                let sk = self.fop1(F1::Sqrt, k0)?;
                let ed = self.fop2(F2::Mul, eta, d)?;
                let t = self.fop2(F2::Add, ed, sk)?;
                let mut out = Vec::with_capacity(i.len());
                for (&ic, &nc) in i.iter().zip(n) {
                    let a = self.fop2(F2::Mul, eta, ic)?;
                    let b = self.fop2(F2::Mul, t, nc)?;
                    let v = self.fop2(F2::Sub, a, b)?;
                    out.push(self.new1(|x| Op::Select {
                        d: x,
                        c: neg,
                        a: zero,
                        b: v,
                    })?);
                }
                Ok(Val::Value(ty0, out))
            }
            M::Cos
            | M::Cosh
            | M::Sin
            | M::Sinh
            | M::Tan
            | M::Tanh
            | M::Acos
            | M::Asin
            | M::Atan
            | M::Atan2
            | M::Asinh
            | M::Acosh
            | M::Atanh
            | M::Radians
            | M::Degrees
            | M::Ceil
            | M::Floor
            | M::Round
            | M::Fract
            | M::Trunc
            | M::Exp
            | M::Exp2
            | M::Log
            | M::Log2
            | M::Pow
            | M::Saturate
            | M::Mix
            | M::Step
            | M::SmoothStep
            | M::Fma
            | M::Sqrt
            | M::InverseSqrt => Err(unsupported(format!("{fun:?} of {}", k.name()), span)),
            M::Modf
            | M::Frexp
            | M::Ldexp
            | M::Dot4I8Packed
            | M::Dot4U8Packed
            | M::Outer
            | M::Inverse
            | M::Transpose
            | M::Determinant
            | M::QuantizeToF16
            | M::CountTrailingZeros
            | M::CountLeadingZeros
            | M::CountOneBits
            | M::ReverseBits
            | M::ExtractBits
            | M::InsertBits
            | M::FirstTrailingBit
            | M::FirstLeadingBit
            | M::Pack4x8snorm
            | M::Pack4x8unorm
            | M::Pack2x16snorm
            | M::Pack2x16unorm
            | M::Pack2x16float
            | M::Pack4xI8
            | M::Pack4xU8
            | M::Pack4xI8Clamp
            | M::Pack4xU8Clamp
            | M::Unpack4x8snorm
            | M::Unpack4x8unorm
            | M::Unpack2x16snorm
            | M::Unpack2x16unorm
            | M::Unpack2x16float
            | M::Unpack4xI8
            | M::Unpack4xU8 => Err(unsupported(format!("the function {fun:?}"), span)),
        }
    }
}

impl<'m> Frame<'m> {
    fn new(
        f: &'m Function,
        args: Vec<Val>,
        ret: Reg,
        result: Option<&(Ty, Vec<Reg>)>,
    ) -> Frame<'m> {
        let mut emitted = vec![false; f.expressions.len()];
        mark(&f.body, &mut emitted);
        Frame {
            f,
            args,
            locals: vec![None; f.local_variables.len()],
            exprs: vec![None; f.expressions.len()],
            emitted,
            ret,
            ret_val: result.map(|(_, r)| r.clone()).unwrap_or_default(),
            ctx: Vec::new(),
            leaves: 0,
        }
    }
}

/// A literal's kind and bits.
fn literal_bits(l: &Literal, span: Span) -> R<(Kind, u32)> {
    match *l {
        Literal::F32(x) => Ok((Kind::F32, x.to_bits())),
        Literal::I32(x) => Ok((Kind::I32, x as u32)),
        Literal::U32(x) => Ok((Kind::U32, x)),
        Literal::Bool(b) => Ok((Kind::Bool, if b { u32::MAX } else { 0 })),
        Literal::F64(_) => Err(unsupported("doubles", span)),
        Literal::F16(_) => Err(unsupported("half floats", span)),
        Literal::U16(_) | Literal::I16(_) => Err(unsupported("16-bit integers", span)),
        Literal::U64(_) | Literal::I64(_) => Err(unsupported("64-bit integers", span)),
        Literal::AbstractInt(_) | Literal::AbstractFloat(_) => {
            Err(unsupported("abstract (untyped) numbers", span))
        }
    }
}

/// The element type and count of a vector or array.
fn element(ty: &Ty, span: Span) -> R<(Ty, u32)> {
    match ty {
        Ty::Vector(n, k) => Ok((Ty::Scalar(*k), *n as u32)),
        Ty::Array(elem, n) => Ok(((**elem).clone(), *n)),
        Ty::Scalar(_) | Ty::Struct(..) => {
            Err(unsupported("an index into a scalar or struct", span))
        }
    }
}
