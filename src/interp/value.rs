//! Values as the caller sees them ([`Value`]) and as the program holds
//! them ([`Ty`]: a type flattened into scalar slots, one register each).

use std::fmt;

use naga::{Module, ScalarKind, TypeInner};

use super::{InterpError, Limits};

/// One value of the program's types: what globals are given as and what a
/// trace records.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A `float`.
    F32(f32),
    /// An `int`.
    I32(i32),
    /// A `uint`.
    U32(u32),
    /// A `bool`.
    Bool(bool),
    /// A vector's components, in order.
    Vector(Vec<Value>),
    /// A structure's members by name, in declaration order.
    Struct(Vec<(String, Value)>),
    /// An array's elements.
    Array(Vec<Value>),
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fn list(f: &mut fmt::Formatter<'_>, items: &[Value]) -> fmt::Result {
            for (i, v) in items.iter().enumerate() {
                if i > 0 {
                    write!(f, ", ")?;
                }
                write!(f, "{v}")?;
            }
            Ok(())
        }
        match self {
            Value::F32(x) => write!(f, "{x}"),
            Value::I32(x) => write!(f, "{x}"),
            Value::U32(x) => write!(f, "{x}u"),
            Value::Bool(x) => write!(f, "{x}"),
            Value::Vector(items) => {
                write!(f, "vec{}(", items.len())?;
                list(f, items)?;
                write!(f, ")")
            }
            Value::Array(items) => {
                write!(f, "[")?;
                list(f, items)?;
                write!(f, "]")
            }
            Value::Struct(members) => {
                write!(f, "{{")?;
                for (i, (name, v)) in members.iter().enumerate() {
                    if i > 0 {
                        write!(f, ",")?;
                    }
                    write!(f, " {name}: {v}")?;
                }
                write!(f, " }}")
            }
        }
    }
}

/// The kind of one scalar slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// f32, held as itself.
    F32,
    /// i32, held as its bits.
    I32,
    /// u32, held as its bits.
    U32,
    /// A boolean, held as a mask: all bits set for true, zero for false.
    Bool,
}

impl Kind {
    /// The kind of a naga scalar, or an error naming it.
    pub(crate) fn of(scalar: naga::Scalar) -> Result<Kind, String> {
        match (scalar.kind, scalar.width) {
            (ScalarKind::Float, 4) => Ok(Kind::F32),
            (ScalarKind::Sint, 4) => Ok(Kind::I32),
            (ScalarKind::Uint, 4) => Ok(Kind::U32),
            (ScalarKind::Bool, _) => Ok(Kind::Bool),
            (ScalarKind::Float, w) => Err(format!("{}-bit floats", w * 8)),
            (ScalarKind::Sint, w) | (ScalarKind::Uint, w) => Err(format!("{}-bit integers", w * 8)),
            (ScalarKind::AbstractInt, _) | (ScalarKind::AbstractFloat, _) => {
                Err("abstract (untyped) numbers".to_string())
            }
        }
    }

    /// The value of one slot's bits.
    pub(crate) fn value(self, bits: u32) -> Value {
        match self {
            Kind::F32 => Value::F32(f32::from_bits(bits)),
            Kind::I32 => Value::I32(bits as i32),
            Kind::U32 => Value::U32(bits),
            Kind::Bool => Value::Bool(bits != 0),
        }
    }

    /// GLSL's name of the kind.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Kind::F32 => "float",
            Kind::I32 => "int",
            Kind::U32 => "uint",
            Kind::Bool => "bool",
        }
    }
}

/// A type the interpreter can hold: its scalars flattened into slots in
/// declaration order (a vec3 is three slots, a struct its members' slots
/// one after the other).
#[derive(Debug, Clone, PartialEq)]
pub enum Ty {
    /// One slot.
    Scalar(Kind),
    /// `n` slots of one kind.
    Vector(u8, Kind),
    /// Members by name.
    Struct(Option<String>, Vec<(String, Ty)>),
    /// `n` elements.
    Array(Box<Ty>, u32),
}

impl Ty {
    /// The interpreter's form of a naga type, or an error naming what it
    /// cannot hold.
    pub(crate) fn of(module: &Module, inner: &TypeInner, limits: &Limits) -> Result<Ty, String> {
        let ty = Ty::of_inner(module, inner, 0)?;
        if ty.slots() > limits.max_variable_slots {
            return Err(format!(
                "a value of {} scalars (at most {})",
                ty.slots(),
                limits.max_variable_slots
            ));
        }
        Ok(ty)
    }

    fn of_inner(module: &Module, inner: &TypeInner, depth: usize) -> Result<Ty, String> {
        if depth > 16 {
            return Err("types nested more than 16 deep".to_string());
        }
        let sub = |h: naga::Handle<naga::Type>| -> Result<Ty, String> {
            let t = module
                .types
                .get_handle(h)
                .map_err(|_| "a type the module lacks".to_string())?;
            let mut ty = Ty::of_inner(module, &t.inner, depth + 1)?;
            if let Ty::Struct(name, _) = &mut ty {
                name.clone_from(&t.name);
            }
            Ok(ty)
        };
        match *inner {
            TypeInner::Scalar(s) => Ok(Ty::Scalar(Kind::of(s)?)),
            TypeInner::Vector { size, scalar } => Ok(Ty::Vector(size as u8, Kind::of(scalar)?)),
            TypeInner::Struct { ref members, .. } => {
                let mut out = Vec::with_capacity(members.len());
                for (i, m) in members.iter().enumerate() {
                    let name = m.name.clone().unwrap_or_else(|| format!("member{i}"));
                    out.push((name, sub(m.ty)?));
                }
                Ok(Ty::Struct(None, out))
            }
            TypeInner::Array { base, size, .. } => match size {
                naga::ArraySize::Constant(n) => {
                    let elem = sub(base)?;
                    if n.get() as usize * elem.slots() > 1 << 16 {
                        return Err(format!("an array of {n} elements"));
                    }
                    Ok(Ty::Array(Box::new(elem), n.get()))
                }
                naga::ArraySize::Pending(_) => Err("arrays sized by overrides".to_string()),
                naga::ArraySize::Dynamic => Err("runtime-sized arrays".to_string()),
            },
            TypeInner::Matrix { .. } => Err("matrices".to_string()),
            TypeInner::CooperativeMatrix { .. } => Err("cooperative matrices".to_string()),
            TypeInner::Atomic(_) => Err("atomics".to_string()),
            TypeInner::Pointer { .. } | TypeInner::ValuePointer { .. } => {
                Err("pointers as values".to_string())
            }
            TypeInner::Image { .. } => Err("images and textures".to_string()),
            TypeInner::Sampler { .. } => Err("samplers".to_string()),
            TypeInner::AccelerationStructure { .. } | TypeInner::RayQuery { .. } => {
                Err("ray queries".to_string())
            }
            TypeInner::HitObject => Err("hit objects".to_string()),
            TypeInner::BindingArray { .. } => Err("binding arrays".to_string()),
        }
    }

    /// The number of scalar slots.
    pub(crate) fn slots(&self) -> usize {
        match self {
            Ty::Scalar(_) => 1,
            Ty::Vector(n, _) => *n as usize,
            Ty::Struct(_, members) => members.iter().map(|(_, t)| t.slots()).sum(),
            Ty::Array(elem, n) => elem.slots() * *n as usize,
        }
    }

    /// The kind of every slot, in order.
    pub(crate) fn kinds(&self, out: &mut Vec<Kind>) {
        match self {
            Ty::Scalar(k) => out.push(*k),
            Ty::Vector(n, k) => out.extend(std::iter::repeat_n(*k, *n as usize)),
            Ty::Struct(_, members) => members.iter().for_each(|(_, t)| t.kinds(out)),
            Ty::Array(elem, n) => (0..*n).for_each(|_| elem.kinds(out)),
        }
    }

    /// The kind of a scalar or vector, `None` for composites.
    pub(crate) fn scalar_kind(&self) -> Option<Kind> {
        match self {
            Ty::Scalar(k) | Ty::Vector(_, k) => Some(*k),
            Ty::Struct(..) | Ty::Array(..) => None,
        }
    }

    /// Component, element or member `i`: its first slot and type.
    pub(crate) fn part(&self, i: u32) -> Option<(usize, Ty)> {
        match self {
            Ty::Scalar(_) => None,
            Ty::Vector(n, k) => (i < *n as u32).then_some((i as usize, Ty::Scalar(*k))),
            Ty::Struct(_, members) => {
                let mut offset = 0;
                for (j, (_, t)) in members.iter().enumerate() {
                    if j == i as usize {
                        return Some((offset, t.clone()));
                    }
                    offset += t.slots();
                }
                None
            }
            Ty::Array(elem, n) => (i < *n).then(|| (i as usize * elem.slots(), (**elem).clone())),
        }
    }

    /// The slot of member `path[0]`, then of its member `path[1]`, …
    pub(crate) fn member_slot(&self, path: &[&str]) -> Option<(usize, &Ty)> {
        let Some((first, rest)) = path.split_first() else {
            return Some((0, self));
        };
        let Ty::Struct(_, members) = self else {
            return None;
        };
        let mut offset = 0;
        for (name, t) in members {
            if name == first {
                let (o, t) = t.member_slot(rest)?;
                return Some((offset + o, t));
            }
            offset += t.slots();
        }
        None
    }

    /// The value held in `bits` (one word per slot, `self.slots()` of them).
    pub(crate) fn value(&self, bits: &[u32]) -> Value {
        let mut at = 0;
        self.value_at(bits, &mut at)
    }

    fn value_at(&self, bits: &[u32], at: &mut usize) -> Value {
        let mut next = |k: Kind| {
            let v = k.value(bits.get(*at).copied().unwrap_or(0));
            *at += 1;
            v
        };
        match self {
            Ty::Scalar(k) => next(*k),
            Ty::Vector(n, k) => Value::Vector((0..*n).map(|_| next(*k)).collect()),
            Ty::Struct(_, members) => Value::Struct(
                members
                    .iter()
                    .map(|(name, t)| (name.clone(), t.value_at(bits, at)))
                    .collect(),
            ),
            Ty::Array(elem, n) => Value::Array((0..*n).map(|_| elem.value_at(bits, at)).collect()),
        }
    }

    /// GLSL's name of the type (structs by their members).
    pub(crate) fn name(&self) -> String {
        match self {
            Ty::Scalar(k) => k.name().to_string(),
            Ty::Vector(n, Kind::F32) => format!("vec{n}"),
            Ty::Vector(n, Kind::I32) => format!("ivec{n}"),
            Ty::Vector(n, Kind::U32) => format!("uvec{n}"),
            Ty::Vector(n, Kind::Bool) => format!("bvec{n}"),
            Ty::Struct(Some(name), _) => name.clone(),
            Ty::Struct(None, members) => {
                let names: Vec<&str> = members.iter().map(|(n, _)| n.as_str()).collect();
                format!("struct {{ {} }}", names.join(", "))
            }
            Ty::Array(elem, n) => format!("{}[{n}]", elem.name()),
        }
    }

    /// Appends the bits of `value`, which must have this type, to `out`;
    /// otherwise an error naming the part (`at`) whose value does not fit.
    pub(crate) fn bits_of(
        &self,
        value: &Value,
        at: &str,
        out: &mut Vec<u32>,
    ) -> Result<(), InterpError> {
        let wrong = || InterpError::BadInput {
            field: at.to_string(),
            value: value.to_string(),
            rule: format!("must be a {}", self.name()),
        };
        match (self, value) {
            (Ty::Scalar(Kind::F32), Value::F32(x)) => out.push(x.to_bits()),
            (Ty::Scalar(Kind::I32), Value::I32(x)) => out.push(*x as u32),
            (Ty::Scalar(Kind::U32), Value::U32(x)) => out.push(*x),
            (Ty::Scalar(Kind::Bool), Value::Bool(x)) => out.push(if *x { u32::MAX } else { 0 }),
            (Ty::Vector(n, k), Value::Vector(items)) if items.len() == *n as usize => {
                for (i, item) in items.iter().enumerate() {
                    Ty::Scalar(*k).bits_of(item, &format!("{at}[{i}]"), out)?;
                }
            }
            (Ty::Array(elem, n), Value::Array(items)) if items.len() == *n as usize => {
                for (i, item) in items.iter().enumerate() {
                    elem.bits_of(item, &format!("{at}[{i}]"), out)?;
                }
            }
            (Ty::Struct(_, members), Value::Struct(given)) => {
                for (name, _) in given {
                    if !members.iter().any(|(m, _)| m == name) {
                        return Err(InterpError::BadInput {
                            field: format!("{at}.{name}"),
                            value: value.to_string(),
                            rule: format!("is not a member of {at} ({})", self.name()),
                        });
                    }
                }
                for (name, t) in members {
                    let Some((_, v)) = given.iter().find(|(g, _)| g == name) else {
                        return Err(InterpError::BadInput {
                            field: format!("{at}.{name}"),
                            value: "nothing".to_string(),
                            rule: format!("must be given (a {})", t.name()),
                        });
                    };
                    t.bits_of(v, &format!("{at}.{name}"), out)?;
                }
            }
            (Ty::Scalar(_), _) | (Ty::Vector(..), _) | (Ty::Array(..), _) | (Ty::Struct(..), _) => {
                return Err(wrong())
            }
        }
        Ok(())
    }
}
