//! The request and the answer as the routes in [`super::routes`] see them:
//! plain method, path and body bytes in, status, headers and body out. The
//! HTTP layer ([`super::server`]) builds the one and sends the other.

use crate::error::{Error, ErrorCode, Problem};

/// A request's method, path and body, as the handlers see it.
pub(crate) struct Request<'a> {
    /// `GET`, `POST`, ...
    pub method: &'a str,
    /// The path without the query string.
    pub path: &'a str,
    /// The body (empty for none).
    pub body: &'a [u8],
}

/// An answer's body.
pub(crate) enum Body<'a> {
    /// Embedded bytes.
    Static(&'static [u8]),
    /// Bytes made for this answer.
    Owned(Vec<u8>),
    /// Bytes in one of the connection's buffers (sent without copying: the
    /// buffer is lent to the answer and comes back once it is written).
    Borrowed(&'a [u8]),
}

/// An answer: status, content type, extra headers and body.
pub(crate) struct Response<'a> {
    pub status: u16,
    pub content_type: &'static str,
    pub headers: Vec<(&'static str, String)>,
    pub body: Body<'a>,
}

impl<'a> Response<'a> {
    /// A 200 answer.
    pub fn ok(content_type: &'static str, body: Body<'a>) -> Self {
        Response {
            status: 200,
            content_type,
            headers: Vec::new(),
            body,
        }
    }

    /// A JSON answer with `status`.
    pub fn json(status: u16, body: Vec<u8>) -> Self {
        Response {
            status,
            content_type: "application/json",
            headers: Vec::new(),
            body: Body::Owned(body),
        }
    }

    /// An error answer: `status` and `{"problems": [...]}`.
    pub fn problems(status: u16, err: &Error) -> Self {
        let body = serde_json::to_vec(err).unwrap_or_else(|_| b"{\"problems\":[]}".to_vec());
        Response::json(status, body)
    }

    /// The answer refusing a request for `err`: 500 when the failure is
    /// the lab's own (a problem coded INTERNAL), else 422 (the scene or a
    /// value is invalid).
    pub fn refused(err: &Error) -> Self {
        let internal = err.problems.iter().any(|p| p.code == ErrorCode::Internal);
        Response::problems(if internal { 500 } else { 422 }, err)
    }

    /// An error answer of one problem.
    pub fn problem(status: u16, problem: Problem) -> Self {
        Response::problems(status, &Error::one(problem))
    }

    /// Adds a header.
    pub fn header(mut self, name: &'static str, value: impl Into<String>) -> Self {
        self.headers.push((name, value.into()));
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_internal_failure_is_a_500_and_a_refused_value_a_422() {
        let internal = Error::new(ErrorCode::Internal, "the renderer returned no picture");
        assert_eq!(Response::refused(&internal).status, 500);
        let invalid = Error::new(ErrorCode::ImageTooLarge, "at most 4096x4096");
        assert_eq!(Response::refused(&invalid).status, 422);
    }
}
