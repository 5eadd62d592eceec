//! Command-line interface: argument parsing and dispatch to one module per
//! subcommand. Exit codes: 0 success, 2 invalid input (a scene with
//! problems, an unknown flag, a flag's value or combination refused), 1 any
//! other failure (a file that cannot be read or written). Standard output
//! and standard error go through [`stdio`], which never panics.

use clap::{Parser, Subcommand};

#[macro_use]
mod stdio;

mod albedo;
mod bench;
mod check;
mod common;
mod compare;
mod explain;
mod export;
mod init;
mod lobe;
mod material;
mod model;
mod output;
mod pool;
mod render;
pub mod scene_arg;
mod serve;
mod size;

/// lightlab: classic lighting and shading models, rendered in software.
#[derive(Parser, Debug)]
#[command(name = "lightlab", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
///
/// Each subcommand's arguments are built only when it is the one run
/// (`defer`): building all ten subcommands' flags took a tenth of a
/// millisecond and some 25 fresh heap pages at every start. Each
/// variant's doc comment is its description in `lightlab --help` and in its
/// own help. The argument structs, flattened ones too, carry plain comments:
/// clap would apply their doc comments as the description when it builds the
/// deferred subcommand, over the variant's.
#[derive(Subcommand, Debug)]
#[command(defer = true)]
pub enum Command {
    /// Render a scene (or the built-in default scene) to a PNG file.
    Render(render::RenderArgs),
    /// Serve the interactive lab page on this machine.
    Serve(serve::ServeArgs),
    /// Measure rendering speed on the benchmark scenes.
    Bench(bench::BenchArgs),
    /// Load and validate a scene file; print `ok` and a summary or every problem.
    Check(check::CheckArgs),
    /// Write the default scene as a scene file to start from.
    Init(init::InitArgs),
    /// Explain how one pixel got its colour, term by term.
    Explain(explain::ExplainArgs),
    /// Render the scene under every lighting and/or shading model into one labelled sheet.
    Compare(compare::CompareArgs),
    /// Directional albedo of each lighting model: which create or lose energy.
    Albedo(albedo::AlbedoArgs),
    /// Write the scene as code: a WebGL2 page, GLSL or WGSL shaders, or OBJ meshes.
    Export(export::ExportArgs),
    /// Plot each lighting model's reflected intensity in the plane of incidence (polar lobe plot).
    Lobe(lobe::LobeArgs),
    /// Model files: print a built-in model as one (`model show ggx`), check one (`model check my.brdf`), list the built-ins.
    Model(model::ModelArgs),
}

/// Parses the arguments, runs the subcommand and returns the exit code, on
/// threads with the stack the command needs ([`pool::with_work_stack`]).
pub fn main() -> i32 {
    pool::with_work_stack(run)
}

/// Parses the arguments, runs the subcommand and returns the exit code.
fn run() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    match cli.command {
        Command::Render(args) => render::run(args),
        Command::Serve(args) => serve::run(args),
        Command::Bench(args) => bench::run(args),
        Command::Check(args) => check::run(args),
        Command::Init(args) => init::run(args),
        Command::Explain(args) => explain::run(args),
        Command::Compare(args) => compare::run(args),
        Command::Lobe(args) => lobe::run(args),
        Command::Export(args) => export::run(args),
        Command::Albedo(args) => albedo::run(args),
        Command::Model(args) => model::run(args),
    }
}

/// Prints an error's problems to stderr and returns the exit code for it:
/// 2 for invalid input, 1 for other failures.
pub fn report(err: &lightlab::Error) -> i32 {
    errln!("{err}");
    exit_code(err)
}

/// The exit code for `err`: 2 when any problem is about the input (a
/// scene's content, a flag's value), 1 when every one is about something
/// else (a file that cannot be read or written, an encoding failure).
pub fn exit_code(err: &lightlab::Error) -> i32 {
    if err.problems.iter().any(is_invalid_input) {
        2
    } else {
        1
    }
}

/// Whether a problem is about the input: a flag's value (its field names the
/// flag) or any code but the two about files and writing.
fn is_invalid_input(p: &lightlab::Problem) -> bool {
    use lightlab::ErrorCode::*;
    if p.field.as_deref().is_some_and(|f| f.starts_with("--")) {
        return true;
    }
    match p.code {
        // The lab's failures of its own (answered 503 and 500).
        InvalidFileName | NoDataToWrite | Busy | Internal => false,
        // A request the lab refuses.
        NotFound | MethodNotAllowed | BodyTooLarge | HeadTooLarge | ForbiddenHost => true,
        InvalidFileType
        | FileEmpty
        | ParseError
        | TypeMismatch
        | UnknownField
        | MissingField
        | InvalidR
        | InvalidG
        | InvalidB
        | CoefficientTooLow
        | CoefficientTooHigh
        | HeightTooSmall
        | HeightTooLarge
        | WidthTooSmall
        | WidthTooLarge
        | DepthTooSmall
        | DepthTooLarge
        | InvalidObjectPosition
        | InvalidLightPosition
        | InvalidObsvPosition
        | OverlappingPositions
        | InvalidShape
        | InvalidLightType
        | InvalidFalloff
        | InvalidNormals
        | InvalidShadingModel
        | InvalidLightingModel
        | InvalidDirection
        | SamePoints
        | InvalidMesh
        | PolygonShapesMismatch
        | TooFewPoints
        | TooManyPoints
        | TooManyEntries
        | ImageTooLarge
        | InvalidOption
        | ModelParseError
        | ModelParameterError
        | ModelEntryError
        | ModelTypeError
        | ModelTooLarge => true,
    }
}

/// Both results, or every problem of the two.
pub fn both<A, B>(
    a: Result<A, lightlab::Error>,
    b: Result<B, lightlab::Error>,
) -> Result<(A, B), lightlab::Error> {
    match (a, b) {
        (Ok(a), Ok(b)) => Ok((a, b)),
        (a, b) => {
            let mut problems = Vec::new();
            if let Err(e) = a {
                problems.extend(e.problems);
            }
            if let Err(e) = b {
                problems.extend(e.problems);
            }
            Err(lightlab::Error { problems })
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    use super::Cli;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    /// Building a deferred subcommand (as parsing does) keeps the variant's
    /// description: an argument struct with a doc comment would replace it
    /// in the subcommand's own help (see `Command`).
    #[test]
    fn each_subcommand_keeps_its_description_once_built() {
        let listed = Cli::command();
        let mut built = Cli::command();
        built.build();
        let mut n = 0;
        for sub in listed.get_subcommands() {
            let name = sub.get_name();
            let b = built.find_subcommand(name).expect("the same subcommands");
            let text = |a: Option<&clap::builder::StyledStr>| a.map(|s| s.to_string());
            assert!(sub.get_about().is_some(), "{name} has a description");
            assert_eq!(
                text(b.get_about()),
                text(sub.get_about()),
                "{name}'s description"
            );
            assert_eq!(
                text(b.get_long_about()),
                text(sub.get_long_about()),
                "{name}'s long description"
            );
            assert!(
                b.get_arguments().next().is_some(),
                "{name}'s flags are built"
            );
            n += 1;
        }
        assert_eq!(n, 11);
    }
}
