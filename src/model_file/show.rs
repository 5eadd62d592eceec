//! A built-in lighting model written as a file of lightlab's format
//! (`lightlab model show NAME`): its descriptor's name, summary and
//! parameters, and its terms' shader code, the one definition
//! `lightlab export` uses too.

use crate::export::shader::model_code;
use crate::lighting::params::ParamKind;
use crate::lighting::LightingModel;

/// A number as a parameter line writes it: the shortest text that reads
/// back as the same `f32`.
fn num(x: f32) -> String {
    format!("{x}")
}

/// `model` as a lightlab model file: loading it gives the built-in's
/// terms, its parameters' ranges and defaults.
pub fn builtin_source(model: LightingModel) -> String {
    let d = model.descriptor();
    let mut out = String::from("lightlab model\n");
    out.push_str(&format!(
        "# {} as a model file ({}), written by `lightlab model show {}`:\n\
         # a starting point for a model of your own (docs/MODEL_FILES.md).\n\n",
        d.title,
        d.doc_link(),
        d.name
    ));
    out.push_str(&format!(
        "::begin model\nname {}\nsummary {}\n::end model\n\n",
        d.title, d.summary
    ));
    out.push_str("::begin parameters\n");
    out.push_str("# float|int NAME MIN MAX DEFAULT \"doc\"; colour NAME R G B \"doc\" (0..255)\n");
    for &p in d.params {
        let s = p.spec();
        let line = match s.kind {
            ParamKind::Number | ParamKind::Integer => format!(
                "{} {} {} {} {} \"{}\"",
                match s.kind {
                    ParamKind::Integer => "int",
                    ParamKind::Number | ParamKind::Colour => "float",
                },
                s.key,
                num(s.min),
                num(s.max),
                num(d.default_of(p)),
                s.doc
            ),
            ParamKind::Colour => {
                let [r, g, b] = p.default_colour();
                format!("colour {} {r} {g} {b} \"{}\"", s.key, s.doc)
            }
        };
        out.push_str(&line);
        out.push('\n');
    }
    out.push_str("::end parameters\n\n::begin shader\n");
    out.push_str(model_code(model).trim_start_matches('\n'));
    out.push_str("::end shader\n");
    out
}
