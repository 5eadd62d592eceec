//! The lab: an interactive page, served by lightlab itself, where a learner
//! changes the lighting model, the material and the light and sees the
//! picture change at once.
//!
//! The server is stateless: every tab holds its own scene (as scene-file
//! JSON, docs/SCENE_FORMAT.md keys) and sends it with each request, so any number of tabs
//! work at once. Every scene sent goes through [`crate::io::parse_scene`], so
//! an invalid scene gets the same problems as `lightlab check`.
//!
//! # Endpoints
//!
//! | method and path | request | answer |
//! |---|---|---|
//! | `GET /` | | the page (HTML) |
//! | `GET /app.js` and the other scripts it imports, `GET /style.css`, `GET /favicon.ico` | | the page's ES modules (`text/javascript`), its style and icon |
//! | `GET /api/scene` | | the starting scene as scene-file JSON |
//! | `GET /api/models` | | [`catalogue::Catalogue`]: the lighting models, material parameters, shading models, compare grids, light types and shapes the page builds its controls from |
//! | `POST /api/render` | [`RenderRequest`] | the picture, see below |
//! | `POST /api/explain` | [`ExplainRequest`] | [`crate::explain::Explanation`] as JSON |
//! | `POST /api/check` | [`CheckRequest`] | [`CheckAnswer`] as JSON |
//! | `POST /api/export` | `ExportRequest` | the GLSL and WGSL as JSON, or the WebGL2 page |
//! | `POST /api/plots` | `PlotsRequest`: `scene`, `lighting`, `object`, `incidence`, `view` | the model's polar and cartesian lobes and albedo curve (SVG), its 3D lobe (a PNG data URL) and the albedo's sentence, as JSON |
//!
//! `/api/render` answers with raw RGBA bytes (`application/octet-stream`,
//! `width·height·4` bytes, rows from the top: ready for `putImageData`, no
//! encoding cost) or, with `"format": "png"`, a PNG. Its headers describe the
//! picture: `X-Width`, `X-Height` (the whole picture), `X-Columns`, `X-Rows`,
//! `X-Panel-Width`, `X-Panel-Height` and `X-Panels`, a comma-separated list of
//! `lighting/shading` model names, one per panel, row by row. Without
//! `compare` there is one panel; `"compare": "lighting"` gives every
//! lighting model, at most four a row, `"shading"` the three shading models
//! side by side, `"both"` every combination (a row per lighting model, a
//! column per shading model), `"channel"` every channel of the picture
//! (its `X-Panels` entries then `lighting/shading/channel`): the grids of [`crate::compare::CompareBy::grid`],
//! listed by `GET /api/models`. `width` and `height` are the size of one panel. `Server-Timing`
//! gives the time spent drawing (and encoding) the picture.
//!
//! Every path is in one route table (`routes.rs`, with the page's files in
//! `assets.rs`): its method, its path and what answers it.
//!
//! # Errors
//!
//! Every refused request gets a 4xx or 5xx status and a JSON body
//! `{"problems": [...]}`, the serde form of [`crate::Error`]:
//!
//! | status | when | codes |
//! |---|---|---|
//! | 400 | the request head is not HTTP/1.1 (field `request head`), the body is not JSON, or a request field is missing, unknown or of the wrong type | PARSE_ERROR, FILE_EMPTY, MISSING_FIELD, UNKNOWN_FIELD, TYPE_MISMATCH |
//! | 403 | `Host` (or an absolute request target) names another host than the lab, or a request other than `GET`/`HEAD` comes from a page of another site (`Origin`); see below | FORBIDDEN_HOST (field `Host` or `Origin`) |
//! | 404 | unknown path | NOT_FOUND (field `path`) |
//! | 405 | known path, wrong method (the `Allow` header lists the right ones) | METHOD_NOT_ALLOWED (field `method`) |
//! | 413 | the body is over [`MAX_BODY`] bytes (by `Content-Length`, or as a chunked body arrives) | BODY_TOO_LARGE (field `body`) |
//! | 431 | the request head is over [`MAX_HEAD`] bytes or has more than [`MAX_HEADERS`] headers | HEAD_TOO_LARGE (field `request head`) |
//! | 422 | the scene or a value is invalid, the picture or the scene too large | as `lightlab check`; IMAGE_TOO_LARGE; INVALID_MESH (field `Object`); INVALID_LIGHTING_MODEL, INVALID_SHADING_MODEL for the overrides |
//! | 500 | an internal failure (the server goes on serving) | INTERNAL |
//! | 503 | all [`MAX_CONNECTIONS`] connections have a request being answered | BUSY |
//!
//! A request head the HTTP layer cannot parse gets 400 (PARSE_ERROR), and
//! one over [`MAX_HEAD`] bytes or of more than [`MAX_HEADERS`] headers 431
//! (HEAD_TOO_LARGE), both with the field `request head`, and the connection
//! is closed.
//!
//! A scene in `/api/render` and `/api/explain` that leaves out the room size
//! or the models gets the defaults (the page always sends whole scenes);
//! `/api/check` refuses such a scene unless asked for the defaults, and when
//! those keys are all that is wrong lists them in `missing` (with their
//! `defaults`) so the page can ask.
//!
//! Pictures are drawn by [`crate::render::Renderer`]s kept in a pool and
//! reused from request to request: after a tab's first frame, its next
//! frames of the same size allocate no picture buffers and re-tessellate
//! nothing unless the shapes changed. A picture is at most [`MAX_SIDE`]
//! pixels on a side and a scene at most [`MAX_TRIANGLES`] triangles.
//!
//! # HTTP
//!
//! HTTP/1.1 as clients send it: keep-alive, `Content-Length` or chunked
//! request bodies, `Expect: 100-continue`. A connection must send each
//! request head within [`HEAD_TIMEOUT`] (of opening, or of its previous
//! answer: an idle keep-alive connection is closed then) and its body within
//! [`BODY_TIMEOUT`], or it is closed; so is one whose client stops reading
//! its answer for [`WRITE_TIMEOUT`]. Past [`MAX_CONNECTIONS`] open
//! connections, the one idle the longest (not being answered) is closed to
//! make room, so connections that send nothing cannot keep others out.
//! Drawing runs on a few handler threads, never on the thread that reads
//! and writes the connections.
//!
//! The lab answers only requests addressed to itself, against DNS
//! rebinding (a page of another site pointing its own name at this
//! machine): `Host` must be `127.0.0.1:PORT`, `localhost:PORT`,
//! `[::1]:PORT`, the address listened on (any IP address when that is
//! `0.0.0.0` or `::`), or a name given with [`Lab::allow_host`]
//! (`lightlab serve --allow-host NAME`). A request other than `GET` and
//! `HEAD` that carries an `Origin` must come from one of those too.
//!
//! A [`Responder`] gives the same answers without a server.
//!
//! ```no_run
//! use lightlab::{lab::Lab, Scene};
//!
//! let lab = Lab::bind("127.0.0.1:0", &Scene::default()).unwrap();
//! println!("{}", lab.url());
//! lab.run().unwrap();
//! ```

mod assets;
mod body;
mod buffers;
pub mod catalogue;
mod check;
mod export;
mod hosts;
mod http;
mod picture;
mod pixel;
mod plots;
mod pool;
mod request;
mod respond;
mod routes;
mod server;
mod unreadable;

pub use check::{AskedDefault, CheckAnswer, CheckRequest};
pub use hosts::AllowedHost;
pub use picture::RenderRequest;
pub use pixel::ExplainRequest;
pub use respond::{Answer, Responder};
pub use server::{BODY_TIMEOUT, HEAD_TIMEOUT, WRITE_TIMEOUT};

use std::io;
use std::net::{SocketAddr, TcpListener, ToSocketAddrs};
use std::sync::atomic::AtomicU64;
use std::sync::Arc;
use std::thread;

use tokio::sync::Notify;

use crate::scene::Scene;

/// The largest request body accepted, in bytes (1 MiB).
pub const MAX_BODY: usize = 1 << 20;

/// The largest request head (request line and headers) accepted, in bytes.
pub const MAX_HEAD: usize = 16 << 10;

/// The largest side of a picture the lab draws, in pixels (a whole compare
/// grid included). Smaller than the renderer's own limit, so a request
/// cannot make the server hold gigabytes.
pub const MAX_SIDE: u32 = 4096;

/// The most triangles a scene the lab draws may have, all objects together
/// (the limit of one shape, docs/SCENE_FORMAT.md).
pub const MAX_TRIANGLES: u64 = crate::geometry::shapes::MAX_TRIANGLES;

/// The most headers a request may have.
pub const MAX_HEADERS: usize = 64;

/// The most connections open at once. Past it, the connection idle the
/// longest is closed to make room; when every one has a request being
/// answered, a new connection gets 503 (BUSY).
pub const MAX_CONNECTIONS: usize = 512;

/// What every connection shares: the starting scene, the renderers, the
/// names the lab answers to and the stop signal.
pub(crate) struct Shared {
    /// The starting scene as scene-file JSON.
    pub(crate) scene_json: String,
    /// Renderers reused from request to request.
    pub(crate) renderers: pool::RendererPool,
    /// The names the lab answers to.
    hosts: hosts::Hosts,
    /// Notified to stop serving.
    stop: Notify,
    /// A count of connections' events (openings, requests, answers), to
    /// tell which connection has been idle the longest.
    ticks: AtomicU64,
}

/// A bound, not yet running lab server.
pub struct Lab {
    listener: TcpListener,
    scene_json: String,
    allowed: Vec<AllowedHost>,
}

impl Lab {
    /// Binds the server to `addr` (use port 0 for an ephemeral port);
    /// `scene` is what `GET /api/scene` and the page start from.
    pub fn bind(addr: impl ToSocketAddrs, scene: &Scene) -> io::Result<Lab> {
        let listener = listen(addr)?;
        Ok(Lab {
            listener,
            scene_json: crate::io::scene_to_json(scene),
            allowed: Vec::new(),
        })
    }

    /// Also answers requests addressed to `host` (see [`AllowedHost`]), for
    /// a lab reached under another name, e.g. through a proxy.
    pub fn allow_host(mut self, host: AllowedHost) -> Lab {
        self.allowed.push(host);
        self
    }

    /// The address actually bound (with the real port when 0 was asked for).
    pub fn local_addr(&self) -> io::Result<SocketAddr> {
        self.listener.local_addr()
    }

    /// The page's address, e.g. `http://127.0.0.1:7878/`.
    pub fn url(&self) -> String {
        match self.local_addr() {
            Ok(addr) => url_of(addr),
            Err(_) => String::from("http://127.0.0.1/"),
        }
    }

    fn into_parts(self) -> io::Result<(TcpListener, Arc<Shared>)> {
        let addr = self.listener.local_addr()?;
        let shared = Arc::new(Shared {
            scene_json: self.scene_json,
            renderers: pool::RendererPool::for_machine(),
            hosts: hosts::Hosts::new(addr, self.allowed),
            stop: Notify::new(),
            ticks: AtomicU64::new(0),
        });
        Ok((self.listener, shared))
    }

    /// Serves until the process ends (or [`LabHandle::stop`] is called on a
    /// spawned server). Runs its own small runtime on this thread, so call
    /// it from outside any async runtime.
    pub fn run(self) -> io::Result<()> {
        let (listener, shared) = self.into_parts()?;
        server::run(listener, shared)
    }

    /// Serves on a background thread; the handle stops it.
    pub fn spawn(self) -> io::Result<LabHandle> {
        let (listener, shared) = self.into_parts()?;
        let addr = listener.local_addr()?;
        let serving = Arc::clone(&shared);
        let thread = thread::Builder::new()
            .name("lab-server".into())
            .spawn(move || server::run(listener, serving))?;
        Ok(LabHandle {
            addr,
            shared,
            thread: Some(thread),
        })
    }
}

/// Starts a lab server on a background thread, bound to `addr` (port 0
/// picks a free port; [`LabHandle::local_addr`] tells which).
///
/// ```no_run
/// let lab = lightlab::lab::start("127.0.0.1:0", &lightlab::Scene::default()).unwrap();
/// println!("serving on {}", lab.local_addr());
/// lab.stop();
/// ```
pub fn start(addr: impl ToSocketAddrs, scene: &Scene) -> io::Result<LabHandle> {
    Lab::bind(addr, scene)?.spawn()
}

/// A lab server running on a background thread.
pub struct LabHandle {
    addr: SocketAddr,
    shared: Arc<Shared>,
    thread: Option<thread::JoinHandle<io::Result<()>>>,
}

impl LabHandle {
    /// The address the server listens on.
    pub fn local_addr(&self) -> SocketAddr {
        self.addr
    }

    /// The page's address.
    pub fn url(&self) -> String {
        url_of(self.addr)
    }

    /// Stops accepting connections and waits for the server to end (open
    /// connections finish the request being answered).
    pub fn stop(mut self) {
        self.stop_now();
    }

    fn stop_now(&mut self) {
        self.shared.stop.notify_one();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for LabHandle {
    fn drop(&mut self) {
        if self.thread.is_some() {
            self.stop_now();
        }
    }
}

/// How many connections the system may hold for the server before it
/// accepts them (the listen backlog): a burst of new connections waits
/// there instead of being turned away.
const BACKLOG: i32 = 1024;

/// Binds a listener to the first of `addr`'s addresses that can be bound.
fn listen(addr: impl ToSocketAddrs) -> io::Result<TcpListener> {
    use socket2::{Domain, Protocol, Socket, Type};
    let mut last = io::Error::new(io::ErrorKind::InvalidInput, "no address to listen on");
    for addr in addr.to_socket_addrs()? {
        let bound = Socket::new(Domain::for_address(addr), Type::STREAM, Some(Protocol::TCP))
            .and_then(|socket| {
                // As the standard library does: rebinding a port whose old
                // connections are still closing works.
                #[cfg(unix)]
                socket.set_reuse_address(true)?;
                socket.bind(&addr.into())?;
                socket.listen(BACKLOG)?;
                Ok(socket)
            });
        match bound {
            Ok(socket) => return Ok(socket.into()),
            Err(e) => last = e,
        }
    }
    Err(last)
}

fn url_of(addr: SocketAddr) -> String {
    match addr {
        SocketAddr::V4(a) => format!("http://{}:{}/", a.ip(), a.port()),
        SocketAddr::V6(a) => format!("http://[{}]:{}/", a.ip(), a.port()),
    }
}
