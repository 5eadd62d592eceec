//! The lab: an interactive page, served by lightlab itself, where a learner
//! changes the lighting model, the material and the light and sees the
//! picture change at once.
//!
//! The server is stateless: every tab holds its own scene (as scene-file
//! JSON, SPEC §3 keys) and sends it with each request, so any number of tabs
//! work at once. Every scene sent goes through [`crate::io::parse_scene`], so
//! an invalid scene gets the same problems as `lightlab check`.
//!
//! # Endpoints
//!
//! | method and path | request | answer |
//! |---|---|---|
//! | `GET /` | | the page (HTML) |
//! | `GET /app.js`, `GET /style.css` | | its script and style |
//! | `GET /api/scene` | | the starting scene as scene-file JSON |
//! | `POST /api/render` | [`RenderRequest`] | the picture, see below |
//! | `POST /api/explain` | [`ExplainRequest`] | [`crate::explain::Explanation`] as JSON |
//! | `POST /api/check` | [`CheckRequest`] | [`CheckAnswer`] as JSON |
//!
//! `/api/render` answers with raw RGBA bytes (`application/octet-stream`,
//! `width·height·4` bytes, rows from the top: ready for `putImageData`, no
//! encoding cost) or, with `"format": "png"`, a PNG. Its headers describe the
//! picture: `X-Width`, `X-Height` (the whole picture), `X-Columns`, `X-Rows`,
//! `X-Panel-Width`, `X-Panel-Height` and `X-Panels`, a comma-separated list of
//! `lighting/shading` model names, one per panel, row by row. Without
//! `compare` there is one panel; `"compare": "lighting"` gives the four
//! lighting models in a 2×2 grid, `"shading"` the three shading models side by
//! side, `"both"` all twelve (a row per lighting model, a column per shading
//! model). `width` and `height` are the size of one panel. `Server-Timing`
//! gives the time spent drawing (and encoding) the picture.
//!
//! # Errors
//!
//! Every refused request gets a 4xx status and a JSON body
//! `{"problems": [...]}`, the serde form of [`crate::Error`]:
//!
//! | status | when | codes |
//! |---|---|---|
//! | 400 | the body is not JSON, or a request field is missing, unknown or of the wrong type | PARSE_ERROR, FILE_EMPTY, MISSING_FIELD, UNKNOWN_FIELD, TYPE_MISMATCH |
//! | 404 | unknown path | INVALID_FILE_NAME (field `path`) |
//! | 405 | known path, wrong method | INVALID_FILE_NAME (field `method`) |
//! | 411 | a chunked body (send `Content-Length`) | TYPE_MISMATCH |
//! | 413 | the body is over [`MAX_BODY`] bytes | TOO_MANY_ENTRIES (field `body`) |
//! | 422 | the scene or a value is invalid, the picture or the scene too large | as `lightlab check`; IMAGE_TOO_LARGE; INVALID_MESH (field `Object`); INVALID_LIGHTING_MODEL, INVALID_SHADING_MODEL for the overrides |
//! | 431 | the request head is over 16 KiB | TOO_MANY_ENTRIES (field `head`) |
//! | 500 | an internal failure (the server goes on serving) | NO_DATA_TO_WRITE |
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
//! A [`Responder`] gives the same answers without a server.
//!
//! ```no_run
//! use lightlab::{lab::Lab, Scene};
//!
//! let lab = Lab::bind("127.0.0.1:0", &Scene::default()).unwrap();
//! println!("{}", lab.url());
//! lab.run().unwrap();
//! ```

mod api;
mod assets;
mod http;
mod pool;
mod respond;

pub use api::{AskedDefault, CheckAnswer, CheckRequest, ExplainRequest, RenderRequest};
pub use respond::{Answer, Responder};

use std::io;
use std::net::{SocketAddr, TcpListener, TcpStream, ToSocketAddrs};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::thread;
use std::time::Duration;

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
/// (the limit of one shape, SPEC §3).
pub const MAX_TRIANGLES: u64 = crate::geometry::shapes::MAX_TRIANGLES;

/// The most connections served at once; more are answered 503 and closed.
pub const MAX_CONNECTIONS: usize = 128;

/// How long an idle keep-alive connection stays open.
const IDLE_TIMEOUT: Duration = Duration::from_secs(60);

/// What every connection shares: the starting scene, the renderers, the
/// stop flag and the connection count.
pub(crate) struct Shared {
    /// The starting scene as scene-file JSON.
    pub(crate) scene_json: String,
    /// Renderers reused from request to request.
    pub(crate) renderers: pool::RendererPool,
    stop: AtomicBool,
    connections: AtomicUsize,
}

/// A bound, not yet running lab server.
pub struct Lab {
    listener: TcpListener,
    shared: Arc<Shared>,
}

impl Lab {
    /// Binds the server to `addr` (use port 0 for an ephemeral port);
    /// `scene` is what `GET /api/scene` and the page start from.
    pub fn bind(addr: impl ToSocketAddrs, scene: &Scene) -> io::Result<Lab> {
        let listener = TcpListener::bind(addr)?;
        Ok(Lab {
            listener,
            shared: Arc::new(Shared {
                scene_json: crate::io::scene_to_json(scene),
                renderers: pool::RendererPool::for_machine(),
                stop: AtomicBool::new(false),
                connections: AtomicUsize::new(0),
            }),
        })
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

    /// Serves until the process ends (or [`LabHandle::stop`] is called on a
    /// spawned server). Each connection gets its own thread and buffers.
    pub fn run(self) -> io::Result<()> {
        let Lab { listener, shared } = self;
        for stream in listener.incoming() {
            if shared.stop.load(Ordering::SeqCst) {
                break;
            }
            match stream {
                Ok(stream) => accept(stream, &shared),
                // Out of file descriptors and the like: wait a moment, go on.
                Err(_) => thread::sleep(Duration::from_millis(10)),
            }
        }
        Ok(())
    }

    /// Serves on a background thread; the handle stops it.
    pub fn spawn(self) -> io::Result<LabHandle> {
        let addr = self.local_addr()?;
        let shared = Arc::clone(&self.shared);
        let thread = thread::Builder::new()
            .name("lab-accept".into())
            .spawn(move || self.run())?;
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

    /// Stops accepting connections and waits for the accept thread to end
    /// (open connections finish their current request).
    pub fn stop(mut self) {
        self.stop_now();
    }

    fn stop_now(&mut self) {
        self.shared.stop.store(true, Ordering::SeqCst);
        // Wake the accept loop.
        let _ = TcpStream::connect_timeout(&self.addr, Duration::from_secs(1));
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

fn url_of(addr: SocketAddr) -> String {
    match addr {
        SocketAddr::V4(a) => format!("http://{}:{}/", a.ip(), a.port()),
        SocketAddr::V6(a) => format!("http://[{}]:{}/", a.ip(), a.port()),
    }
}

/// Hands a new connection to its own thread, or refuses it when too many
/// are open.
fn accept(stream: TcpStream, shared: &Arc<Shared>) {
    if shared.stop.load(Ordering::SeqCst) {
        return;
    }
    let open = shared.connections.fetch_add(1, Ordering::SeqCst);
    if open >= MAX_CONNECTIONS {
        shared.connections.fetch_sub(1, Ordering::SeqCst);
        http::refuse_busy(stream);
        return;
    }
    let _ = stream.set_nodelay(true);
    let _ = stream.set_read_timeout(Some(IDLE_TIMEOUT));
    let _ = stream.set_write_timeout(Some(IDLE_TIMEOUT));
    let conn_shared = Arc::clone(shared);
    let spawned = thread::Builder::new()
        .name("lab-conn".into())
        .spawn(move || {
            http::serve_connection(stream, &conn_shared);
            conn_shared.connections.fetch_sub(1, Ordering::SeqCst);
        });
    if spawned.is_err() {
        shared.connections.fetch_sub(1, Ordering::SeqCst);
    }
}
