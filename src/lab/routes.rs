//! The lab's one route table: every path it answers, with its method and
//! what answers it; the page's own files are the second table of the same
//! kind, in [`super::assets`]. A request is routed by looking its path up
//! in the two: a path in neither is 404, a path with another method 405.

use super::buffers::Buffers;
use super::http::{Body, Request, Response};
use super::request::short;
use super::{assets, catalogue, check, export, picture, pixel, plots, Shared};
use crate::error::{ErrorCode, Problem};

/// The methods a route answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Method {
    /// `GET`, and `HEAD` (the same answer without its body).
    Get,
    /// `POST`.
    Post,
}

impl Method {
    /// Whether a request's `method` is one this route answers.
    fn accepts(self, method: &str) -> bool {
        match self {
            Method::Get => matches!(method, "GET" | "HEAD"),
            Method::Post => method == "POST",
        }
    }

    /// The `Allow` header of a 405 answer.
    fn allow(self) -> &'static str {
        match self {
            Method::Get => "GET, HEAD",
            Method::Post => "POST",
        }
    }
}

/// A route's handler: the request body, what every connection shares and
/// the connection's buffers in, the answer out (it may borrow the buffers).
pub(crate) type Handler = for<'b> fn(&[u8], &Shared, &'b mut Buffers) -> Response<'b>;

/// What answers a route.
#[derive(Clone, Copy)]
pub(crate) enum Answer {
    /// A file embedded in the binary, with its content type.
    File {
        content_type: &'static str,
        body: &'static str,
    },
    /// A handler run for each request.
    Handler(Handler),
}

/// One route: a method, a path and what answers it.
#[derive(Clone, Copy)]
pub(crate) struct Route {
    pub method: Method,
    pub path: &'static str,
    pub answer: Answer,
}

/// The lab's JSON API (docs in [`super`]).
pub(crate) const API: &[Route] = &[
    Route {
        method: Method::Get,
        path: "/api/scene",
        answer: Answer::Handler(|_, shared, _| {
            Response::json(200, shared.scene_json.clone().into_bytes())
        }),
    },
    Route {
        method: Method::Get,
        path: "/api/models",
        answer: Answer::Handler(|_, _, _| Response::json(200, catalogue::catalogue_json())),
    },
    Route {
        method: Method::Post,
        path: "/api/render",
        answer: Answer::Handler(picture::api_render),
    },
    Route {
        method: Method::Post,
        path: "/api/explain",
        answer: Answer::Handler(|body, _, _| pixel::api_explain(body)),
    },
    Route {
        method: Method::Post,
        path: "/api/check",
        answer: Answer::Handler(|body, _, _| check::api_check(body)),
    },
    Route {
        method: Method::Post,
        path: "/api/export",
        answer: Answer::Handler(|body, _, _| export::api_export(body)),
    },
    Route {
        method: Method::Post,
        path: "/api/plots",
        answer: Answer::Handler(|body, _, _| plots::api_plots(body)),
    },
];

/// Every route: the page's files, then the API.
pub(crate) fn all() -> impl Iterator<Item = &'static Route> {
    assets::ASSETS.iter().chain(API)
}

/// Routes one request.
pub(crate) fn handle<'b>(
    req: &Request<'_>,
    shared: &Shared,
    bufs: &'b mut Buffers,
) -> Response<'b> {
    let Some(route) = all().find(|r| r.path == req.path) else {
        return not_found(req);
    };
    if !route.method.accepts(req.method) {
        return wrong_method(req, route.method.allow());
    }
    match route.answer {
        Answer::File { content_type, body } => {
            Response::ok(content_type, Body::Static(body.as_bytes()))
        }
        Answer::Handler(handler) => handler(req.body, shared, bufs),
    }
}

fn not_found(req: &Request<'_>) -> Response<'static> {
    let paths: Vec<&str> = all().map(|r| r.path).collect();
    Response::problem(
        404,
        Problem::new(
            ErrorCode::NotFound,
            format!("no such page; the lab serves {}", paths.join(", ")),
        )
        .field("path")
        .value(short(req.path)),
    )
}

fn wrong_method(req: &Request<'_>, allow: &'static str) -> Response<'static> {
    Response::problem(
        405,
        Problem::new(
            ErrorCode::MethodNotAllowed,
            format!("{} accepts {allow}", short(req.path)),
        )
        .field("method")
        .value(short(req.method)),
    )
    .header("Allow", allow)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_is_routed_once() {
        let paths: Vec<&str> = all().map(|r| r.path).collect();
        for (i, p) in paths.iter().enumerate() {
            assert!(p.starts_with('/'), "{p}");
            assert!(!paths[..i].contains(p), "{p} is routed twice");
        }
    }
}
