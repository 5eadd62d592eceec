//! The names the command-line tests use for [`super`]'s scratch folder and
//! runner.

#[allow(unused_imports)]
pub use super::{run, stderr, Scratch as Dir, BIN};
