//! The generated shader: the learner's shader block wrapped into a
//! `#version 450` fragment shader, parsed by naga's GLSL front end,
//! checked for the functions lightlab calls and the bounds, and validated.

use std::path::Path;

use naga::valid::{Capabilities, ValidationFlags, Validator};
use naga::{Expression, Function, Handle, Literal, Module, Scalar, ScalarKind, Span, Statement};
use naga::{TypeInner, VectorSize};

use super::format::{at, Parsed};
use super::{Entries, ModelFile, ModelKind, ParamSlot, Position, SourceMap};
use crate::error::{Error, ErrorCode, Problem, Result};
use crate::lighting::shader::{LOCAL, SHARED};

/// The most functions a model file's shader defines.
pub const MAX_FUNCTIONS: usize = 256;

/// The most expressions (naga's IR) in all of a model file's functions
/// together.
pub const MAX_EXPRESSIONS: usize = 32_768;

/// The most scalars one variable's type holds (an array's elements times
/// each one's components).
pub const MAX_ARRAY_COMPONENTS: usize = 1024;

/// The most GLSL problems reported from one file.
const MAX_REPORTED: usize = 100;

/// The signature a `.brdf` file's function has.
pub(super) const BRDF_SIGNATURE: &str = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";

/// The term functions of lightlab's format, in the order they are summed.
pub(super) const TERM_FUNCTIONS: [&str; 3] = ["ambient_term", "diffuse_term", "specular_term"];

/// The generated shader for `p`, and where the learner's lines lie in it.
fn generate(p: &Parsed) -> (String, SourceMap) {
    let mut out = String::from("#version 450\n");
    match p.kind {
        ModelKind::Brdf => {
            out.push_str(
                "// lightlab's wrapper of a BRDF Explorer .brdf file (docs/MODEL_FILES.md).\n",
            );
            if !p.params.is_empty() {
                out.push_str("// The file's parameters, set for each run.\n");
            }
            for param in &p.params {
                out.push_str(&format!("{} {};\n", param.ty.glsl(), param.name));
            }
        }
        ModelKind::Terms => {
            out.push_str("// lightlab's wrapper of a lightlab model file (docs/MODEL_FILES.md).\n");
            out.push_str(LOCAL);
            out.push('\n');
            out.push_str(SHARED);
            if !p.params.is_empty() {
                out.push_str("\n// The file's parameters, set for each run.\nstruct Material {\n");
                for param in &p.params {
                    out.push_str(&format!("    {} {};\n", param.ty.glsl(), param.name));
                }
                out.push_str("};\nMaterial material;\n");
            }
        }
    }
    out.push_str("\n// ---- The model file's shader block.\n");
    let start = out.len();
    for line in &p.shader.lines {
        out.push_str(line);
        out.push('\n');
    }
    let end = out.len();
    out.push_str("// ---- End of the model file's shader block.\n\nvoid main() {}\n");
    let map = SourceMap {
        start,
        end,
        first_line: p.shader.begin_line + 1,
        begin_line: p.shader.begin_line,
        end_line: p.shader.end_line,
    };
    (out, map)
}

/// What a compile needs to report positions.
struct Ctx<'a> {
    path: &'a Path,
    text: &'a str,
    shader: &'a str,
    map: &'a SourceMap,
}

impl Ctx<'_> {
    /// A problem at a span of the generated shader, with the learner's
    /// line as its snippet.
    fn problem(&self, code: ErrorCode, span: Span, rule: impl Into<String>) -> Problem {
        let pos = self
            .map
            .span_position(self.shader, span)
            .unwrap_or(Position {
                line: self.map.begin_line,
                column: 1,
            });
        self.at(code, pos, rule)
    }

    fn at(&self, code: ErrorCode, pos: Position, rule: impl Into<String>) -> Problem {
        let mut p = at(code, self.path, pos.line, pos.column, rule);
        if let Some(line) = self.text.lines().nth(pos.line - 1) {
            if !line.trim().is_empty() {
                p.snippet = Some(line.replace('\t', " "));
            }
        }
        p
    }
}

/// Compiles the parsed file into a validated module.
pub(super) fn compile(p: Parsed, text: &str, path: &Path) -> Result<ModelFile> {
    let (shader, map) = generate(&p);
    let ctx = Ctx {
        path,
        text,
        shader: &shader,
        map: &map,
    };
    // naga is not to end the process on any file: a panic of its own is
    // reported as the file's problem.
    let naga_failed = |what: &str| {
        Error::one(ctx.at(
            ErrorCode::ModelParseError,
            Position {
                line: map.begin_line,
                column: 1,
            },
            format!("naga's {what} failed on this shader (an internal error of naga)"),
        ))
    };
    let parsed = std::panic::catch_unwind(|| {
        let mut frontend = naga::front::glsl::Frontend::default();
        let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
        frontend.parse(&options, &shader)
    })
    .map_err(|_| naga_failed("GLSL front end"))?;
    let mut module = parsed.map_err(|e| {
        let problems = e
            .errors
            .iter()
            .take(MAX_REPORTED)
            .map(|err| ctx.problem(ErrorCode::ModelParseError, err.meta, err.kind.to_string()))
            .collect();
        Error { problems }
    })?;
    check_size(&module, &ctx)?;
    convert_int_returns(&mut module);
    let entries = entries(&module, p.kind, &ctx)?;
    let validated = std::panic::catch_unwind(|| {
        Validator::new(ValidationFlags::all(), Capabilities::empty()).validate(&module)
    })
    .map_err(|_| naga_failed("validator"))?;
    let info = validated.map_err(|e| {
        let spans: Vec<Span> = e.spans().map(|(s, _)| *s).collect();
        let span = spans
            .iter()
            .rev()
            .copied()
            .find(|s| {
                s.to_range()
                    .is_some_and(|r| map.position(&shader, r.start).is_some())
            })
            .or_else(|| spans.first().copied())
            .unwrap_or_default();
        let mut parts = vec![e.as_inner().to_string()];
        let mut source = std::error::Error::source(e.as_inner());
        while let Some(s) = source {
            parts.push(s.to_string());
            source = s.source();
        }
        Error::one(ctx.problem(ErrorCode::ModelTypeError, span, readable(&module, &parts)))
    })?;
    let slots = slots(&module, &p)?;
    Ok(ModelFile {
        name: p.name,
        summary: p.summary,
        kind: p.kind,
        params: p.params,
        path: path.to_path_buf(),
        source: text.to_string(),
        shader,
        source_map: map,
        module,
        info,
        entries,
        slots,
        notes: p.notes,
    })
}

/// naga's validation message, its chain of causes joined, made easier to
/// read: "Function [0] 'BRDF' is invalid" becomes "in function `BRDF`",
/// "Expression [12] is invalid" (which the position already says) goes,
/// a mistyped `return` names the type wanted, and types written as naga's IR (`Scalar(Scalar { kind: Float, width:
/// 4 })`) are written as GLSL (`float`).
fn readable(module: &Module, parts: &[String]) -> String {
    let mut kept = Vec::new();
    let mut function: Option<&Function> = None;
    for part in parts {
        if let Some(rest) = part.strip_prefix("Function [") {
            if let (Some(open), true) = (rest.find('\''), rest.ends_with("' is invalid")) {
                let name = &rest[open + 1..rest.len() - "' is invalid".len()];
                function = module
                    .functions
                    .iter()
                    .map(|(_, f)| f)
                    .find(|f| f.name.as_deref() == Some(name));
                kept.push(format!("in function `{name}`"));
                continue;
            }
        }
        if part.starts_with("Expression [") && part.ends_with("] is invalid") {
            continue;
        }
        // naga names the types by their handles here; say which it wants.
        if part.starts_with("The `return` expression ") {
            if let Some(r) = function.and_then(|f| f.result.as_ref()) {
                kept.push(format!(
                    "the value returned is not a `{}`, the function's return type",
                    type_name(module, r.ty)
                ));
                continue;
            }
        }
        kept.push(part.clone());
    }
    let mut text = kept.join(": ");
    // The types a message may name, longest written form first.
    let scalars = [Scalar::F32, Scalar::I32, Scalar::U32, Scalar::BOOL];
    let mut types: Vec<(String, String)> = Vec::new();
    for s in scalars {
        let inner = TypeInner::Scalar(s);
        types.push((format!("{inner:?}"), type_name_inner(module, &inner, None)));
        for size in [VectorSize::Bi, VectorSize::Tri, VectorSize::Quad] {
            let inner = TypeInner::Vector { size, scalar: s };
            types.push((format!("{inner:?}"), type_name_inner(module, &inner, None)));
        }
    }
    for (h, t) in module.types.iter() {
        types.push((format!("{:?}", t.inner), type_name(module, h)));
    }
    types.sort_by_key(|(debug, _)| std::cmp::Reverse(debug.len()));
    for (debug, name) in types {
        text = text.replace(&debug, &format!("`{name}`"));
    }
    text
}

/// How many scalars a value of type `ty` holds.
fn components(module: &Module, ty: Handle<naga::Type>) -> usize {
    match &module.types[ty].inner {
        TypeInner::Scalar(_) | TypeInner::Atomic(_) => 1,
        TypeInner::Vector { size, .. } => *size as usize,
        TypeInner::Matrix { columns, rows, .. } => *columns as usize * *rows as usize,
        TypeInner::Array { base, size, .. } | TypeInner::BindingArray { base, size } => {
            let n = match size {
                naga::ArraySize::Constant(n) => n.get() as usize,
                naga::ArraySize::Pending(_) | naga::ArraySize::Dynamic => 1,
            };
            n.saturating_mul(components(module, *base))
        }
        TypeInner::Struct { members, .. } => members
            .iter()
            .map(|m| components(module, m.ty))
            .fold(0usize, usize::saturating_add),
        TypeInner::CooperativeMatrix { .. }
        | TypeInner::Pointer { .. }
        | TypeInner::ValuePointer { .. }
        | TypeInner::Image { .. }
        | TypeInner::Sampler { .. }
        | TypeInner::AccelerationStructure { .. }
        | TypeInner::RayQuery { .. }
        | TypeInner::HitObject => 1,
    }
}

/// The bounds: functions, expressions, the size of every variable.
fn check_size(module: &Module, ctx: &Ctx) -> Result<()> {
    if let Some((h, _)) = module.functions.iter().nth(MAX_FUNCTIONS) {
        return Err(ctx
            .problem(
                ErrorCode::ModelTooLarge,
                module.functions.get_span(h),
                format!("at most {MAX_FUNCTIONS} functions"),
            )
            .into());
    }
    let mut total = 0usize;
    for (h, f) in module.functions.iter() {
        total += f.expressions.len();
        if total > MAX_EXPRESSIONS {
            return Err(ctx
                .problem(
                    ErrorCode::ModelTooLarge,
                    module.functions.get_span(h),
                    format!(
                        "the shader is too long: at most {MAX_EXPRESSIONS} expressions in all, \
                         reached in this function"
                    ),
                )
                .into());
        }
    }
    let too_big = |ty| components(module, ty) > MAX_ARRAY_COMPONENTS;
    let rule = |what: &str| {
        format!("{what} is too large: a variable holds at most {MAX_ARRAY_COMPONENTS} numbers")
    };
    for (h, g) in module.global_variables.iter() {
        if too_big(g.ty) {
            return Err(ctx
                .problem(
                    ErrorCode::ModelTooLarge,
                    module.global_variables.get_span(h),
                    rule(&format!("`{}`", g.name.as_deref().unwrap_or("this global"))),
                )
                .into());
        }
    }
    for (_, f) in module.functions.iter() {
        for (h, v) in f.local_variables.iter() {
            if too_big(v.ty) {
                return Err(ctx
                    .problem(
                        ErrorCode::ModelTooLarge,
                        f.local_variables.get_span(h),
                        rule(&format!(
                            "`{}`",
                            v.name.as_deref().unwrap_or("this variable")
                        )),
                    )
                    .into());
            }
        }
    }
    Ok(())
}

/// GLSL 4.20 and later convert a returned value to the function's return
/// type where an implicit conversion exists (`float f() { return 0; }`);
/// naga's GLSL front end does not, and its validator then refuses the
/// return. This makes each integer literal returned from a function
/// returning `float` a `float` literal.
fn convert_int_returns(module: &mut Module) {
    let float = |module: &Module, f: &Function| {
        f.result
            .as_ref()
            .is_some_and(|r| module.types[r.ty].inner == TypeInner::Scalar(Scalar::F32))
    };
    let mut handles = Vec::new();
    for (h, f) in module.functions.iter() {
        if float(module, f) {
            handles.push(h);
        }
    }
    for h in handles {
        let f = &mut module.functions[h];
        let mut body = std::mem::take(&mut f.body);
        convert_block(&mut body, &mut f.expressions);
        f.body = body;
    }
}

fn convert_block(block: &mut naga::Block, exprs: &mut naga::Arena<Expression>) {
    for (statement, _) in block.span_iter_mut() {
        match statement {
            Statement::Return { value: Some(value) } => {
                let literal = match exprs[*value] {
                    Expression::Literal(Literal::I32(n)) => Some(n as f32),
                    Expression::Literal(Literal::U32(n)) => Some(n as f32),
                    Expression::Literal(Literal::I64(n)) => Some(n as f32),
                    Expression::Literal(Literal::U64(n)) => Some(n as f32),
                    Expression::Literal(Literal::AbstractInt(n)) => Some(n as f32),
                    _ => None,
                };
                if let Some(x) = literal {
                    let span = exprs.get_span(*value);
                    *value = exprs.append(Expression::Literal(Literal::F32(x)), span);
                }
            }
            Statement::Block(b) => convert_block(b, exprs),
            Statement::If { accept, reject, .. } => {
                convert_block(accept, exprs);
                convert_block(reject, exprs);
            }
            Statement::Switch { cases, .. } => {
                for c in cases {
                    convert_block(&mut c.body, exprs);
                }
            }
            Statement::Loop {
                body, continuing, ..
            } => {
                convert_block(body, exprs);
                convert_block(continuing, exprs);
            }
            // No nested blocks, no value returned.
            Statement::Return { value: None }
            | Statement::Emit(_)
            | Statement::Break
            | Statement::Continue
            | Statement::Kill
            | Statement::ControlBarrier(_)
            | Statement::MemoryBarrier(_)
            | Statement::Store { .. }
            | Statement::ImageStore { .. }
            | Statement::Atomic { .. }
            | Statement::ImageAtomic { .. }
            | Statement::WorkGroupUniformLoad { .. }
            | Statement::Call { .. }
            | Statement::RayQuery { .. }
            | Statement::RayPipelineFunction(..)
            | Statement::HitObject { .. }
            | Statement::SubgroupBallot { .. }
            | Statement::SubgroupGather { .. }
            | Statement::SubgroupCollectiveOperation { .. }
            | Statement::SubgroupBallotFindBit { .. }
            | Statement::CooperativeStore { .. }
            | Statement::DebugPrintf { .. } => {}
        }
    }
}

/// A type as GLSL writes it, for messages.
fn type_name(module: &Module, ty: Handle<naga::Type>) -> String {
    let t = &module.types[ty];
    type_name_inner(module, &t.inner, t.name.as_deref())
}

/// A type's inner form as GLSL writes it; `name` is the type's own name
/// (a struct's).
fn type_name_inner(module: &Module, inner: &TypeInner, name: Option<&str>) -> String {
    let named = |fallback: String| name.map_or(fallback, str::to_string);
    let scalar = |s: &Scalar| match (s.kind, s.width) {
        (ScalarKind::Float, 8) => "double",
        (ScalarKind::Float, _) => "float",
        (ScalarKind::Sint, _) => "int",
        (ScalarKind::Uint, _) => "uint",
        (ScalarKind::Bool, _) => "bool",
        (ScalarKind::AbstractInt, _) => "int",
        (ScalarKind::AbstractFloat, _) => "float",
    };
    let prefix = |s: &Scalar| match s.kind {
        ScalarKind::Float | ScalarKind::AbstractFloat => "",
        ScalarKind::Sint | ScalarKind::AbstractInt => "i",
        ScalarKind::Uint => "u",
        ScalarKind::Bool => "b",
    };
    match inner {
        TypeInner::Scalar(s) => scalar(s).to_string(),
        TypeInner::Vector { size, scalar: s } => format!("{}vec{}", prefix(s), *size as u8),
        TypeInner::Matrix { columns, rows, .. } => {
            format!("mat{}x{}", *columns as u8, *rows as u8)
        }
        TypeInner::Pointer { base, .. } => format!("out {}", type_name(module, *base)),
        TypeInner::Array { base, size, .. } => match size {
            naga::ArraySize::Constant(n) => format!("{}[{n}]", type_name(module, *base)),
            naga::ArraySize::Pending(_) | naga::ArraySize::Dynamic => {
                format!("{}[]", type_name(module, *base))
            }
        },
        TypeInner::Struct { .. } => named("struct".to_string()),
        TypeInner::Atomic(s) => format!("atomic {}", scalar(s)),
        TypeInner::CooperativeMatrix { .. }
        | TypeInner::ValuePointer { .. }
        | TypeInner::Image { .. }
        | TypeInner::Sampler { .. }
        | TypeInner::AccelerationStructure { .. }
        | TypeInner::RayQuery { .. }
        | TypeInner::HitObject
        | TypeInner::BindingArray { .. } => named(format!("{inner:?}")),
    }
}

/// `RESULT NAME(TYPE name, …)` of a function, for messages.
fn signature(module: &Module, f: &Function) -> String {
    let args: Vec<String> = f
        .arguments
        .iter()
        .map(|a| {
            let t = type_name(module, a.ty);
            match &a.name {
                Some(n) => format!("{t} {n}"),
                None => t,
            }
        })
        .collect();
    let result = f
        .result
        .as_ref()
        .map_or("void".to_string(), |r| type_name(module, r.ty));
    format!(
        "{result} {}({})",
        f.name.as_deref().unwrap_or(""),
        args.join(", ")
    )
}

fn is_vec3(module: &Module, ty: Handle<naga::Type>) -> bool {
    module.types[ty].inner
        == TypeInner::Vector {
            size: VectorSize::Tri,
            scalar: Scalar::F32,
        }
}

/// The handle of the function named `name` with the right signature, if
/// one is defined; an error naming the expected signature where functions
/// of that name exist but none has it.
fn find(
    module: &Module,
    name: &str,
    expected: &str,
    fits: &dyn Fn(&Function) -> bool,
    ctx: &Ctx,
) -> std::result::Result<Option<Handle<Function>>, Box<Problem>> {
    let named: Vec<(Handle<Function>, &Function)> = module
        .functions
        .iter()
        .filter(|(_, f)| f.name.as_deref() == Some(name))
        .collect();
    if let Some(&(h, _)) = named.iter().find(|(_, f)| fits(f)) {
        return Ok(Some(h));
    }
    match named.first() {
        None => Ok(None),
        Some(&(h, f)) => Err(Box::new(ctx.problem(
            ErrorCode::ModelEntryError,
            module.functions.get_span(h),
            format!("expected `{expected}`, found `{}`", signature(module, f)),
        ))),
    }
}

/// The functions lightlab calls, each with its signature checked.
fn entries(module: &Module, kind: ModelKind, ctx: &Ctx) -> Result<Entries> {
    let begin = Position {
        line: ctx.map.begin_line,
        column: 1,
    };
    match kind {
        ModelKind::Brdf => {
            let fits = |f: &Function| {
                f.arguments.len() == 5
                    && f.arguments.iter().all(|a| is_vec3(module, a.ty))
                    && f.result.as_ref().is_some_and(|r| is_vec3(module, r.ty))
            };
            match find(module, "BRDF", BRDF_SIGNATURE, &fits, ctx).map_err(|p| Error::one(*p))? {
                Some(h) => Ok(Entries::Brdf(h)),
                None => Err(ctx
                    .at(
                        ErrorCode::ModelEntryError,
                        begin,
                        format!(
                            "no function `BRDF`: a .brdf file's shader block defines \
                             `{BRDF_SIGNATURE}`"
                        ),
                    )
                    .into()),
            }
        }
        ModelKind::Terms => {
            let local = module
                .types
                .iter()
                .find(|(_, t)| t.name.as_deref() == Some("Local"))
                .map(|(h, _)| h);
            let fits = |f: &Function| {
                f.arguments.len() == 1
                    && Some(f.arguments[0].ty) == local
                    && f.result.as_ref().is_some_and(|r| is_vec3(module, r.ty))
            };
            let mut found = [None; 3];
            let mut problems = Vec::new();
            for (slot, name) in found.iter_mut().zip(TERM_FUNCTIONS) {
                let expected = format!("vec3 {name}(Local x)");
                match find(module, name, &expected, &fits, ctx) {
                    Ok(h) => *slot = h,
                    Err(p) => problems.push(*p),
                }
            }
            if !problems.is_empty() {
                return Err(Error { problems });
            }
            if found.iter().all(Option::is_none) {
                // A misspelt term function, named where there is one.
                let near = module.functions.iter().find_map(|(h, f)| {
                    let name = f.name.as_deref()?;
                    crate::io::names::suggest(name, &TERM_FUNCTIONS).map(|t| (h, name, t))
                });
                let rule = "no term function: a lightlab model file's shader block defines at \
                            least one of `vec3 ambient_term(Local x)`, `vec3 diffuse_term(Local \
                            x)` and `vec3 specular_term(Local x)`";
                return Err(match near {
                    Some((h, name, t)) => ctx.problem(
                        ErrorCode::ModelEntryError,
                        module.functions.get_span(h),
                        format!("{rule}; `{name}` is none of them: did you mean `{t}`?"),
                    ),
                    None => ctx.at(ErrorCode::ModelEntryError, begin, rule),
                }
                .into());
            }
            Ok(Entries::Terms {
                ambient: found[0],
                diffuse: found[1],
                specular: found[2],
            })
        }
    }
}

/// Each parameter's global in the module.
fn slots(module: &Module, p: &Parsed) -> Result<Vec<ParamSlot>> {
    let global = |name: &str| {
        module
            .global_variables
            .iter()
            .find(|(_, g)| g.name.as_deref() == Some(name))
            .map(|(h, _)| h)
    };
    let missing = |what: &str| {
        Error::new(
            ErrorCode::Internal,
            format!("the generated shader has no global for {what}"),
        )
    };
    match p.kind {
        ModelKind::Brdf => p
            .params
            .iter()
            .map(|param| {
                global(&param.name)
                    .map(|global| ParamSlot {
                        global,
                        member: None,
                    })
                    .ok_or_else(|| missing(&param.name))
            })
            .collect(),
        ModelKind::Terms => {
            if p.params.is_empty() {
                return Ok(Vec::new());
            }
            let g = global("material").ok_or_else(|| missing("material"))?;
            let TypeInner::Struct { members, .. } =
                &module.types[module.global_variables[g].ty].inner
            else {
                return Err(missing("material's members"));
            };
            p.params
                .iter()
                .map(|param| {
                    members
                        .iter()
                        .position(|m| m.name.as_deref() == Some(param.name.as_str()))
                        .map(|i| ParamSlot {
                            global: g,
                            member: Some(i as u32),
                        })
                        .ok_or_else(|| missing(&param.name))
                })
                .collect()
        }
    }
}
