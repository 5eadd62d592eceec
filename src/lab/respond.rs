//! Answering lab requests without a socket: the same routes and handlers
//! the server runs, called directly with a method, a path and a body.
//!
//! Useful to test or fuzz the JSON API, or to embed the lab's answers in
//! another server. Unlike the server, a [`Responder`] does not catch a
//! panicking handler (the server answers 500 and goes on): a panic reaches
//! the caller, so a fuzzer or a test sees it.
//!
//! ```
//! use lightlab::lab::Responder;
//! use lightlab::Scene;
//!
//! let mut lab = Responder::new(&Scene::default());
//! let answer = lab.respond("POST", "/api/check", br#"{"text": "{}", "defaults": true}"#);
//! assert_eq!(answer.status, 200);
//! assert_eq!(answer.content_type, "application/json");
//! ```

use std::net::SocketAddr;
use std::sync::atomic::AtomicU64;

use tokio::sync::Notify;

use super::buffers::Buffers;
use super::http::{Body, Request};
use super::routes;
use super::{hosts, pool, Shared};
use crate::scene::Scene;

/// What the lab answers to one request.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Answer {
    /// The HTTP status, e.g. 200 or 422.
    pub status: u16,
    /// The `Content-Type`.
    pub content_type: &'static str,
    /// The extra headers (`X-Width`, `Allow`, ...), in the order sent.
    pub headers: Vec<(&'static str, String)>,
    /// The body, as sent for a GET or POST.
    pub body: Vec<u8>,
}

/// The lab's request handling, without a server: a starting scene, a
/// renderer pool and buffers reused from request to request, as one
/// connection of a running lab has.
pub struct Responder {
    shared: Shared,
    bufs: Buffers,
}

impl Responder {
    /// A responder whose `GET /api/scene` answers `scene`.
    pub fn new(scene: &Scene) -> Responder {
        Responder {
            shared: Shared {
                scene_json: crate::io::scene_to_json(scene),
                renderers: pool::RendererPool::new(1),
                // No connections, so no Host to check and nothing to stop.
                hosts: hosts::Hosts::new(SocketAddr::from(([127, 0, 0, 1], 0)), Vec::new()),
                stop: Notify::new(),
                ticks: AtomicU64::new(0),
            },
            bufs: Buffers::default(),
        }
    }

    /// Answers `method path` with `body` (empty for none) as the server
    /// would; `path` is without a query string. The limits of the HTTP
    /// layer (head and body size, chunked bodies) are not applied here.
    pub fn respond(&mut self, method: &str, path: &str, body: &[u8]) -> Answer {
        let req = Request { method, path, body };
        let resp = routes::handle(&req, &self.shared, &mut self.bufs);
        let body = match resp.body {
            Body::Static(b) => b.to_vec(),
            Body::Owned(v) => v,
            Body::Borrowed(b) => b.to_vec(),
        };
        let answer = Answer {
            status: resp.status,
            content_type: resp.content_type,
            headers: resp.headers,
            body,
        };
        self.bufs.trim();
        answer
    }
}
