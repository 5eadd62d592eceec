//! The HTTP/1.1 server under the lab: `hyper` on a one-thread `tokio`
//! runtime, the routes of [`super::routes`] on a small pool of blocking
//! threads (drawing is CPU work; the thread that reads and writes sockets
//! never draws).
//!
//! Slow or stuck clients cannot hold the server: a request head must arrive
//! within [`HEAD_TIMEOUT`] (of the connection opening, or of its previous
//! answer, so an idle keep-alive connection closes then too), a body within
//! [`BODY_TIMEOUT`] of its head, and a client that stops reading is dropped
//! after [`WRITE_TIMEOUT`]. At [`MAX_CONNECTIONS`] open connections, the
//! least recently active one that is not being answered is closed to make
//! room for the new one; only when every one of them is being answered does
//! a new connection get 503.

use std::collections::HashMap;
use std::convert::Infallible;
use std::io;
use std::net::TcpListener as StdListener;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

use bytes::Bytes;
use http_body_util::BodyExt;
use hyper::body::{Body as _, Incoming};
use hyper::header::{
    HeaderName, HeaderValue, CACHE_CONTROL, CONTENT_TYPE, EXPECT, X_CONTENT_TYPE_OPTIONS,
};
use hyper::server::conn::http1;
use hyper::service::service_fn;
use hyper::StatusCode;
use hyper_util::rt::{TokioIo, TokioTimer};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::watch;
use tokio::task::{AbortHandle, Id, JoinSet};
use tokio::time::{sleep, timeout, timeout_at, Instant};
use tokio_io_timeout::TimeoutStream;

use super::body::{lend, Chunk, Home, OutBody};
use super::buffers::Buffers;
use super::http::{Body, Request, Response};
use super::routes;
use super::unreadable::{Answers, Ledger};
use super::{Shared, MAX_BODY, MAX_CONNECTIONS, MAX_HEAD, MAX_HEADERS};
use crate::error::{Error, ErrorCode, Problem};

/// How long a connection may take to send a whole request head, counted
/// from when it opens or from its previous answer (so also how long an idle
/// keep-alive connection stays open).
pub const HEAD_TIMEOUT: Duration = Duration::from_secs(10);

/// How long a request body may take to arrive, counted from its head.
pub const BODY_TIMEOUT: Duration = Duration::from_secs(30);

/// How long a write may wait on a client that does not read.
pub const WRITE_TIMEOUT: Duration = Duration::from_secs(30);

/// Threads the routes run on (each render waits for one of the renderer
/// pool's few renderers, so more would only wait).
const HANDLER_THREADS: usize = 16;

/// After refusing a request whose body is still coming, the lab reads and
/// throws away this much of it, for at most [`DRAIN_TIME`], so the answer
/// reaches the client before the connection closes (closing on unread data
/// resets the connection, and the client may lose the answer).
const DRAIN_BYTES: usize = 64 << 20;
const DRAIN_TIME: Duration = Duration::from_secs(2);

/// How long stopping the server waits for requests being answered.
const STOP_GRACE: Duration = Duration::from_secs(10);

/// One connection's state: its buffers, whether a route is working on its
/// request, and when it last did something.
struct Conn {
    home: Arc<Home>,
    busy: AtomicBool,
    /// [`Shared::ticks`] at its opening or its last request or answer: the
    /// lowest is the connection idle the longest.
    active: AtomicU64,
}

impl Conn {
    fn touch(&self, shared: &Shared) {
        let tick = shared.ticks.fetch_add(1, Ordering::Relaxed);
        self.active.store(tick, Ordering::Relaxed);
    }
}

/// Marks a connection busy while a route works on its request (and not
/// once the request is done with, however it ends).
struct BusyGuard<'a>(&'a Conn);

impl<'a> BusyGuard<'a> {
    fn new(conn: &'a Conn) -> Self {
        conn.busy.store(true, Ordering::Relaxed);
        BusyGuard(conn)
    }
}

impl Drop for BusyGuard<'_> {
    fn drop(&mut self) {
        self.0.busy.store(false, Ordering::Relaxed);
    }
}

/// Serves on `listener` until [`Shared::stop`] is notified, then lets the
/// requests being answered finish (for at most [`STOP_GRACE`]).
pub(crate) fn run(listener: StdListener, shared: Arc<Shared>) -> io::Result<()> {
    if tokio::runtime::Handle::try_current().is_ok() {
        return Err(io::Error::other(
            "the lab runs its own runtime: start it from a plain thread (Lab::spawn), not from async code",
        ));
    }
    listener.set_nonblocking(true)?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_io()
        .enable_time()
        .max_blocking_threads(HANDLER_THREADS)
        .thread_name("lab-handler")
        .build()?;
    let result = runtime.block_on(serve(listener, shared));
    runtime.shutdown_timeout(Duration::from_secs(1));
    result
}

/// The open connections: their tasks, and what eviction needs of each.
struct Connections {
    tasks: JoinSet<()>,
    open: HashMap<Id, (AbortHandle, Arc<Conn>)>,
}

impl Connections {
    /// Forgets connections that have ended.
    fn reap(&mut self) {
        while let Some(done) = self.tasks.try_join_next_with_id() {
            self.forget(done);
        }
    }

    fn forget(&mut self, done: Result<(Id, ()), tokio::task::JoinError>) {
        let id = match done {
            Ok((id, ())) => id,
            Err(e) => e.id(),
        };
        self.open.remove(&id);
    }

    /// Closes the least recently active connection not being answered;
    /// false when every connection is being answered.
    fn evict_one(&mut self) -> bool {
        let victim = self
            .open
            .iter()
            .filter(|(_, (_, c))| !c.busy.load(Ordering::Relaxed))
            .min_by_key(|(_, (_, c))| c.active.load(Ordering::Relaxed))
            .map(|(id, _)| *id);
        match victim.and_then(|id| self.open.remove(&id)) {
            Some((abort, _)) => {
                abort.abort();
                true
            }
            None => false,
        }
    }
}

async fn serve(listener: StdListener, shared: Arc<Shared>) -> io::Result<()> {
    let listener = TcpListener::from_std(listener)?;
    let mut builder = http1::Builder::new();
    builder
        .timer(TokioTimer::new())
        .header_read_timeout(HEAD_TIMEOUT)
        .max_headers(MAX_HEADERS)
        .max_header_size(MAX_HEAD);
    let (stop_tx, stop_rx) = watch::channel(false);
    let mut conns = Connections {
        tasks: JoinSet::new(),
        open: HashMap::new(),
    };
    loop {
        tokio::select! {
            _ = shared.stop.notified() => break,
            Some(done) = conns.tasks.join_next_with_id() => conns.forget(done),
            accepted = listener.accept() => match accepted {
                Ok((stream, _)) => {
                    conns.reap();
                    if conns.open.len() >= MAX_CONNECTIONS && !conns.evict_one() {
                        refuse_busy(stream);
                        continue;
                    }
                    let conn = Arc::new(Conn {
                        home: Arc::new(Home::default()),
                        busy: AtomicBool::new(false),
                        active: AtomicU64::new(0),
                    });
                    conn.touch(&shared);
                    let task = connection(stream, &builder, &shared, &conn, stop_rx.clone());
                    let abort = conns.tasks.spawn(task);
                    conns.open.insert(abort.id(), (abort, conn));
                }
                // Out of file descriptors and the like: wait a moment, go on.
                Err(_) => sleep(Duration::from_millis(10)).await,
            },
        }
    }
    // Stop: no new connections; idle ones close now, and those with a
    // request being answered finish it and close.
    drop(listener);
    for (abort, conn) in conns.open.values() {
        if !conn.busy.load(Ordering::Relaxed) {
            abort.abort();
        }
    }
    let _ = stop_tx.send(true);
    let _ = timeout(STOP_GRACE, async {
        while conns.tasks.join_next().await.is_some() {}
    })
    .await;
    conns.tasks.shutdown().await;
    Ok(())
}

/// The task serving one connection.
fn connection(
    stream: TcpStream,
    builder: &http1::Builder,
    shared: &Arc<Shared>,
    conn: &Arc<Conn>,
    mut stop: watch::Receiver<bool>,
) -> impl std::future::Future<Output = ()> + Send + 'static {
    let _ = stream.set_nodelay(true);
    let mut io = TimeoutStream::new(stream);
    io.set_write_timeout(Some(WRITE_TIMEOUT));
    let (shared, conn) = (Arc::clone(shared), Arc::clone(conn));
    let ledger = Arc::new(Ledger::default());
    let io = Answers::new(Box::pin(io), Arc::clone(&ledger));
    let service = service_fn(move |req: hyper::Request<Incoming>| {
        let head = req.method() == hyper::Method::HEAD;
        let answer = respond(req, Arc::clone(&shared), Arc::clone(&conn));
        recorded(Arc::clone(&ledger), head, answer)
    });
    let connection = builder.serve_connection(TokioIo::new(io), service);
    async move {
        tokio::pin!(connection);
        tokio::select! {
            _ = connection.as_mut() => {}
            _ = stop.changed() => {
                connection.as_mut().graceful_shutdown();
                let _ = connection.await;
            }
        }
    }
}

/// The answer of `answer`, its body's length recorded in `ledger` (none
/// for an answer to `HEAD`, which is sent without it) before hyper writes it.
async fn recorded<E>(
    ledger: Arc<Ledger>,
    head: bool,
    answer: impl std::future::Future<Output = Result<hyper::Response<OutBody>, E>>,
) -> Result<hyper::Response<OutBody>, E> {
    let resp = answer.await?;
    let bytes = if head {
        0
    } else {
        resp.body().size_hint().exact().unwrap_or(0)
    };
    ledger.record(bytes);
    Ok(resp)
}

/// Answers 503 on a connection over the limit, then closes it.
fn refuse_busy(stream: TcpStream) {
    let mut builder = http1::Builder::new();
    builder
        .keep_alive(false)
        .timer(TokioTimer::new())
        .header_read_timeout(Duration::from_secs(2))
        .max_headers(MAX_HEADERS)
        .max_header_size(MAX_HEAD);
    let ledger = Arc::new(Ledger::default());
    let io = Answers::new(stream, Arc::clone(&ledger));
    let service = service_fn(move |req: hyper::Request<Incoming>| {
        let head = req.method() == hyper::Method::HEAD;
        recorded(Arc::clone(&ledger), head, busy(req))
    });
    let connection = builder.serve_connection(TokioIo::new(io), service);
    tokio::spawn(async move {
        let _ = timeout(Duration::from_secs(5), connection).await;
    });
}

/// The 503 answer of [`refuse_busy`].
async fn busy(req: hyper::Request<Incoming>) -> Result<hyper::Response<OutBody>, Infallible> {
    let expect_continue = expects_continue(&req);
    let err = Error::new(
            ErrorCode::Busy,
            format!(
                "the lab is answering {MAX_CONNECTIONS} connections' requests at once; try again in a moment"
            ),
        );
    Ok(refuse(503, err, req.into_body(), expect_continue))
}

/// Why a connection is closed without an answer: its body did not arrive
/// (in time, or at all).
#[derive(Debug)]
struct BodyFailed;

impl std::fmt::Display for BodyFailed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("the request body did not arrive")
    }
}

impl std::error::Error for BodyFailed {}

fn expects_continue<B>(req: &hyper::Request<B>) -> bool {
    req.headers()
        .get(EXPECT)
        .is_some_and(|v| v.as_bytes().eq_ignore_ascii_case(b"100-continue"))
}

fn too_large(value: String) -> Error {
    Error::one(
        Problem::new(
            ErrorCode::BodyTooLarge,
            format!("the request body must be at most {MAX_BODY} bytes"),
        )
        .field("body")
        .value(value),
    )
}

/// One request: the host check, the body, then the route on a handler
/// thread.
async fn respond(
    req: hyper::Request<Incoming>,
    shared: Arc<Shared>,
    conn: Arc<Conn>,
) -> Result<hyper::Response<OutBody>, BodyFailed> {
    conn.touch(&shared);
    let expect_continue = expects_continue(&req);
    let (parts, mut body) = req.into_parts();
    if let Err(err) = shared
        .hosts
        .check(&parts.method, &parts.uri, &parts.headers)
    {
        return Ok(refuse(403, err, body, expect_continue));
    }
    let declared = body.size_hint().lower();
    if declared > MAX_BODY as u64 {
        let problem = too_large(format!("{declared} bytes"));
        return Ok(refuse(413, problem, body, expect_continue));
    }
    let mut buf = conn.home.take_body();
    buf.clear();
    buf.reserve(declared as usize);
    match read_body(&mut body, &mut buf).await {
        Ok(()) => {}
        Err(BodyError::TooLarge) => {
            let problem = too_large(format!("more than {MAX_BODY} bytes"));
            return Ok(refuse(413, problem, body, false));
        }
        Err(BodyError::Failed) => return Err(BodyFailed),
    }
    drop(body);

    let busy = BusyGuard::new(&conn);
    let job = {
        let (shared, conn) = (Arc::clone(&shared), Arc::clone(&conn));
        let method = parts.method.as_str().to_owned();
        let path = parts.uri.path().to_owned();
        tokio::task::spawn_blocking(move || answer(&method, &path, buf, &shared, &conn))
    };
    let resp = job
        .await
        .unwrap_or_else(|_| internal("the request's handler stopped; the server goes on serving"));
    drop(busy);
    conn.touch(&shared);
    Ok(resp)
}

enum BodyError {
    /// Over [`MAX_BODY`].
    TooLarge,
    /// Broken off, malformed, or not all there within [`BODY_TIMEOUT`].
    Failed,
}

/// Reads a whole request body (`Content-Length` or chunked) into `buf`.
async fn read_body(body: &mut Incoming, buf: &mut Vec<u8>) -> Result<(), BodyError> {
    let deadline = Instant::now() + BODY_TIMEOUT;
    loop {
        let frame = match timeout_at(deadline, body.frame()).await {
            Ok(Some(Ok(frame))) => frame,
            Ok(None) => return Ok(()),
            Ok(Some(Err(_))) | Err(_) => return Err(BodyError::Failed),
        };
        if let Some(data) = frame.data_ref() {
            if buf.len() + data.len() > MAX_BODY {
                return Err(BodyError::TooLarge);
            }
            buf.extend_from_slice(data);
        }
    }
}

/// An answer refusing a request before its body was read. The rest of the
/// body is read and thrown away in the background (see [`DRAIN_BYTES`]),
/// except when the client waits for `100 Continue` before sending it: then
/// it is told not to send it at all.
fn refuse(
    status: u16,
    err: Error,
    body: Incoming,
    expect_continue: bool,
) -> hyper::Response<OutBody> {
    if !expect_continue && !body.is_end_stream() {
        tokio::spawn(drain(body));
    }
    plain(Response::problems(status, &err))
}

async fn drain(mut body: Incoming) {
    let deadline = Instant::now() + DRAIN_TIME;
    let mut seen = 0usize;
    while seen < DRAIN_BYTES {
        match timeout_at(deadline, body.frame()).await {
            Ok(Some(Ok(frame))) => seen += frame.data_ref().map_or(0, Bytes::len),
            Ok(Some(Err(_)) | None) | Err(_) => break,
        }
    }
}

/// Runs the route for one request, on a handler thread.
fn answer(
    method: &str,
    path: &str,
    mut body: Vec<u8>,
    shared: &Shared,
    conn: &Conn,
) -> hyper::Response<OutBody> {
    let mut bufs = conn.home.take();
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let req = Request {
            method,
            path,
            body: &body,
        };
        let Response {
            status,
            content_type,
            headers,
            body: out,
        } = routes::handle(&req, shared, &mut bufs);
        // Bytes borrowed from the buffers are remembered by address, so
        // the borrow ends here and the buffer they are in can be lent.
        let chunk = match out {
            Body::Static(b) => Ok(Chunk::Bytes(Bytes::from_static(b))),
            Body::Owned(v) => Ok(Chunk::Bytes(Bytes::from(v))),
            Body::Borrowed(s) => Err((s.as_ptr() as usize, s.len())),
        };
        let chunk = match chunk {
            Ok(chunk) => chunk,
            Err((addr, len)) => match lend(&mut bufs, addr, len, &conn.home) {
                Some(chunk) => chunk,
                None => {
                    return internal("the answer's bytes are in none of the connection's buffers")
                }
            },
        };
        wire(status, content_type, &headers, chunk)
            .unwrap_or_else(|err| plain(Response::problems(500, &err)))
    }));
    let resp = match outcome {
        Ok(resp) => resp,
        Err(_) => {
            // The buffers may be half-written: start afresh.
            bufs = Buffers::default();
            internal("internal failure while handling the request; the server goes on serving")
        }
    };
    body.clear();
    bufs.body = body;
    conn.home.put_back(bufs);
    resp
}

/// A 500 answer.
fn internal(rule: &str) -> hyper::Response<OutBody> {
    plain(Response::problem(
        500,
        Problem::new(ErrorCode::Internal, rule),
    ))
}

/// An answer that borrows nothing.
fn plain(resp: Response<'static>) -> hyper::Response<OutBody> {
    let Response {
        status,
        content_type,
        headers,
        body,
    } = resp;
    let chunk = Chunk::Bytes(match body {
        Body::Static(b) | Body::Borrowed(b) => Bytes::from_static(b),
        Body::Owned(v) => Bytes::from(v),
    });
    wire(status, content_type, &headers, chunk).unwrap_or_else(|_| {
        let mut resp = hyper::Response::new(OutBody::empty());
        *resp.status_mut() = StatusCode::INTERNAL_SERVER_ERROR;
        resp
    })
}

/// The HTTP response of an answer: its status, content type, the headers
/// every answer has, its own headers and its body.
fn wire(
    status: u16,
    content_type: &str,
    headers: &[(&'static str, String)],
    chunk: Chunk,
) -> Result<hyper::Response<OutBody>, Error> {
    let bad = |what: &str, value: &str| {
        Error::one(
            Problem::new(
                ErrorCode::Internal,
                format!("the answer has an invalid {what}"),
            )
            .value(value.chars().take(200).collect::<String>()),
        )
    };
    let mut resp = hyper::Response::new(OutBody::new(chunk));
    *resp.status_mut() =
        StatusCode::from_u16(status).map_err(|_| bad("status", &status.to_string()))?;
    let h = resp.headers_mut();
    h.insert(
        CONTENT_TYPE,
        HeaderValue::from_str(content_type).map_err(|_| bad("content type", content_type))?,
    );
    h.insert(CACHE_CONTROL, HeaderValue::from_static("no-store"));
    h.insert(X_CONTENT_TYPE_OPTIONS, HeaderValue::from_static("nosniff"));
    for (name, value) in headers {
        let n = HeaderName::from_bytes(name.as_bytes()).map_err(|_| bad("header name", name))?;
        let v = HeaderValue::from_str(value).map_err(|_| bad(&format!("{name} header"), value))?;
        h.append(n, v);
    }
    Ok(resp)
}
