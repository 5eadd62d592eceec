//! Checking `--size`: each side from 1 to 8192 pixels, refused as an
//! invalid option otherwise.

use lightlab::{Error, Problem};

/// `size` (as parsed from `text`) checked against the image limits; the
/// problems name `--size` and the text given.
pub fn checked(text: &str, size: (u32, u32)) -> Result<(u32, u32), Error> {
    lightlab::render::check_size(size.0, size.1).map_err(|e| on_flag(e, text))?;
    Ok(size)
}

/// `err`'s problems, as problems of the `--size` value `text`.
pub fn on_flag(err: Error, text: &str) -> Error {
    let problems = err
        .problems
        .into_iter()
        .map(|p| Problem {
            field: Some("--size".into()),
            value: Some(text.to_string()),
            ..p
        })
        .collect();
    Error { problems }
}
