//! `lightlab model`: built-in lighting models as model files, and checking
//! a model file (docs/MODEL_FILES.md).

use std::path::PathBuf;

use clap::{Args, Subcommand};
use lightlab::lighting::LightingModel;
use lightlab::model_file::{builtin_source, ModelFile, ModelParam, ModelValue};

// Arguments of `lightlab model` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct ModelArgs {
    #[command(subcommand)]
    pub command: ModelCommand,
}

// What `lightlab model` does (a plain comment: see `Command`; each
// variant's doc comment is its description).
#[derive(Subcommand, Debug)]
pub enum ModelCommand {
    /// Print a built-in lighting model as a model file of lightlab's own format, to start a model of your own from.
    Show {
        /// The built-in model, e.g. ggx (case, '-', '_' and spaces do not matter).
        #[arg(long_help = super::common::lighting_help("The built-in model to print"))]
        name: String,
    },
    /// Load and validate a model file (.brdf or lightlab's own); print `ok` and a summary or every problem.
    Check {
        /// The model file to check.
        file: PathBuf,
    },
    /// List the built-in lighting models, one name a line.
    List,
}

/// Runs `lightlab model`: exit 0, or 2 for a model name or file refused (1
/// for a file that cannot be read).
pub fn run(args: ModelArgs) -> i32 {
    match args.command {
        ModelCommand::Show { name } => match lightlab::io::names::lighting_model(&name, "NAME") {
            Ok(model) => {
                out!("{}", builtin_source(model));
                0
            }
            Err(e) => super::report(&e),
        },
        ModelCommand::List => {
            for m in LightingModel::ALL {
                outln!("{}", m.name());
            }
            0
        }
        ModelCommand::Check { file } => match ModelFile::load(&file) {
            Ok(model) => {
                outln!("ok {}: {}", file.display(), summary(&model));
                for note in &model.notes {
                    errln!("note {}:{}: {}", file.display(), note.line, note.message);
                }
                0
            }
            Err(e) => super::report(&e),
        },
    }
}

/// A parameter in a few words, e.g. `float n 1..1000 = 100`.
fn param_text(p: &ModelParam) -> String {
    let ty = p.ty.word();
    match p.default {
        ModelValue::Float(v) => format!("{ty} {} {}..{} = {v}", p.name, p.min, p.max),
        ModelValue::Int(v) => format!("{ty} {} {}..{} = {v}", p.name, p.min, p.max),
        ModelValue::Bool(v) => format!("{ty} {} = {v}", p.name),
        ModelValue::Colour([r, g, b]) => format!("{ty} {} = ({r}, {g}, {b})", p.name),
    }
}

/// One line: format, name, parameters, the functions lightlab calls.
pub fn summary(m: &ModelFile) -> String {
    let params: Vec<String> = m.params.iter().map(param_text).collect();
    let functions: Vec<&str> = m.entries.named().iter().map(|(n, _)| *n).collect();
    let count = match m.params.len() {
        1 => "1 parameter".to_string(),
        n => format!("{n} parameters"),
    };
    let list = if params.is_empty() {
        String::new()
    } else {
        format!(" ({})", params.join(", "))
    };
    format!(
        "{} `{}`, {count}{list}, {} {}",
        m.kind.title(),
        m.name,
        if functions.len() == 1 {
            "function"
        } else {
            "functions"
        },
        functions.join(", ")
    )
}
