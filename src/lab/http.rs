//! A small HTTP/1.1 connection loop over `std::net`, with `httparse` for the
//! request head: keep-alive, `Content-Length` bodies up to [`MAX_BODY`],
//! `Expect: 100-continue`, and one set of buffers per connection reused
//! from request to request.

use std::io::{self, Read, Write};
use std::net::{Shutdown, TcpStream};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

use super::api::{self, Buffers};
use super::{Shared, MAX_BODY, MAX_HEAD};
use crate::error::{Error, ErrorCode, Problem};

/// The most headers a request may have.
const MAX_HEADERS: usize = 64;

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
    /// Bytes in one of the connection's buffers.
    Borrowed(&'a [u8]),
}

impl Body<'_> {
    fn bytes(&self) -> &[u8] {
        match self {
            Body::Static(b) => b,
            Body::Owned(v) => v,
            Body::Borrowed(b) => b,
        }
    }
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

fn reason(status: u16) -> &'static str {
    match status {
        100 => "Continue",
        200 => "OK",
        204 => "No Content",
        400 => "Bad Request",
        404 => "Not Found",
        405 => "Method Not Allowed",
        411 => "Length Required",
        413 => "Payload Too Large",
        422 => "Unprocessable Entity",
        431 => "Request Header Fields Too Large",
        500 => "Internal Server Error",
        503 => "Service Unavailable",
        _ => "Unknown",
    }
}

/// What the head of a request says, copied out of the read buffer.
struct Head {
    method: String,
    path: String,
    content_length: usize,
    chunked: bool,
    expect_continue: bool,
    keep_alive: bool,
    head_len: usize,
}

enum HeadResult {
    Head(Head),
    /// The client closed the connection (or went idle) between requests.
    Closed,
    /// The head is malformed or too large: answer and close.
    Refuse(u16, Problem),
}

/// Per-connection state: the bytes read but not yet used, and the buffers.
struct Conn {
    stream: TcpStream,
    inbuf: Vec<u8>,
    head_out: Vec<u8>,
    bufs: Buffers,
}

/// Serves one connection until the client closes it, goes idle, or a
/// request asks to close.
pub(crate) fn serve_connection(stream: TcpStream, shared: &Shared) {
    let mut conn = Conn {
        stream,
        inbuf: Vec::with_capacity(8 << 10),
        head_out: Vec::with_capacity(512),
        bufs: Buffers::default(),
    };
    loop {
        let head = match read_head(&mut conn) {
            HeadResult::Head(h) => h,
            HeadResult::Closed => return,
            HeadResult::Refuse(status, problem) => {
                let resp = Response::problem(status, problem);
                let _ = write_response(&mut conn.stream, &mut conn.head_out, &resp, false, false);
                close_gently(&mut conn.stream);
                return;
            }
        };
        conn.inbuf.drain(..head.head_len);
        let is_head = head.method == "HEAD";

        if head.chunked {
            let resp = Response::problem(
                411,
                Problem::new(
                    ErrorCode::TypeMismatch,
                    "send the body with a Content-Length, not chunked",
                )
                .field("Transfer-Encoding"),
            );
            let _ = write_response(&mut conn.stream, &mut conn.head_out, &resp, false, is_head);
            close_gently(&mut conn.stream);
            return;
        }
        if head.content_length > MAX_BODY {
            let resp = Response::problem(
                413,
                Problem::new(
                    ErrorCode::TooManyEntries,
                    format!("the request body must be at most {MAX_BODY} bytes"),
                )
                .field("body")
                .value(format!("{} bytes", head.content_length)),
            );
            let _ = write_response(&mut conn.stream, &mut conn.head_out, &resp, false, is_head);
            if !head.expect_continue {
                close_gently(&mut conn.stream);
            }
            return;
        }
        if head.expect_continue
            && head.content_length > 0
            && conn
                .stream
                .write_all(b"HTTP/1.1 100 Continue\r\n\r\n")
                .is_err()
        {
            return;
        }
        if read_body(&mut conn, head.content_length).is_err() {
            return;
        }

        let Conn {
            stream,
            head_out,
            bufs,
            ..
        } = &mut conn;
        let mut body = std::mem::take(&mut bufs.body);
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            let req = Request {
                method: &head.method,
                path: &head.path,
                body: &body,
            };
            let resp = api::handle(&req, shared, bufs);
            write_response(stream, head_out, &resp, head.keep_alive, is_head)
        }));
        body.clear();
        bufs.body = body;
        bufs.trim();
        let keep = match outcome {
            Ok(Ok(())) => head.keep_alive,
            Ok(Err(_)) => false,
            Err(_) => {
                // A handler panicked: answer 500 and drop the connection's
                // buffers, which may be half-written.
                *bufs = Buffers::default();
                let resp = Response::problem(
                    500,
                    Problem::new(
                        ErrorCode::NoDataToWrite,
                        "internal failure while handling the request; the server goes on serving",
                    ),
                );
                let _ = write_response(stream, head_out, &resp, false, is_head);
                false
            }
        };
        if !keep {
            let _ = conn.stream.shutdown(Shutdown::Both);
            return;
        }
    }
}

/// Reads until a whole request head is in `conn.inbuf`, and parses it.
fn read_head(conn: &mut Conn) -> HeadResult {
    let mut chunk = [0u8; 8192];
    loop {
        if !conn.inbuf.is_empty() {
            let mut headers = [httparse::EMPTY_HEADER; MAX_HEADERS];
            let mut req = httparse::Request::new(&mut headers);
            match req.parse(&conn.inbuf) {
                Ok(httparse::Status::Complete(head_len)) if head_len <= MAX_HEAD => {
                    return parse_head(&req, head_len);
                }
                Ok(httparse::Status::Complete(_)) => return head_too_large(),
                Ok(httparse::Status::Partial) => {}
                Err(httparse::Error::TooManyHeaders) => {
                    return HeadResult::Refuse(
                        431,
                        Problem::new(
                            ErrorCode::TooManyEntries,
                            format!("a request may have at most {MAX_HEADERS} headers"),
                        )
                        .field("head"),
                    );
                }
                Err(e) => {
                    return HeadResult::Refuse(
                        400,
                        Problem::new(
                            ErrorCode::ParseError,
                            format!("malformed HTTP request: {e}"),
                        )
                        .field("head"),
                    );
                }
            }
        }
        if conn.inbuf.len() > MAX_HEAD {
            return head_too_large();
        }
        match conn.stream.read(&mut chunk) {
            Ok(0) => return HeadResult::Closed,
            Ok(n) => conn.inbuf.extend_from_slice(&chunk[..n]),
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(_) => return HeadResult::Closed,
        }
    }
}

fn head_too_large() -> HeadResult {
    HeadResult::Refuse(
        431,
        Problem::new(
            ErrorCode::TooManyEntries,
            format!("the request head must be at most {MAX_HEAD} bytes"),
        )
        .field("head"),
    )
}

fn parse_head(req: &httparse::Request<'_, '_>, head_len: usize) -> HeadResult {
    let method = req.method.unwrap_or("GET").to_string();
    let full_path = req.path.unwrap_or("/");
    let path = full_path
        .split(['?', '#'])
        .next()
        .unwrap_or("/")
        .to_string();
    let http10 = req.version == Some(0);
    let mut content_length = 0usize;
    let mut chunked = false;
    let mut expect_continue = false;
    let mut keep_alive = !http10;
    for h in req.headers.iter() {
        let value = String::from_utf8_lossy(h.value);
        let value = value.trim();
        if h.name.eq_ignore_ascii_case("content-length") {
            match value.parse::<u64>() {
                // Anything past the limit is refused the same way, however large.
                Ok(n) => content_length = usize::try_from(n).unwrap_or(usize::MAX),
                Err(_) => {
                    return HeadResult::Refuse(
                        400,
                        Problem::new(ErrorCode::ParseError, "Content-Length must be a number")
                            .field("Content-Length")
                            .value(value),
                    )
                }
            }
        } else if h.name.eq_ignore_ascii_case("transfer-encoding") {
            chunked = !value.eq_ignore_ascii_case("identity");
        } else if h.name.eq_ignore_ascii_case("expect") {
            expect_continue = value.eq_ignore_ascii_case("100-continue");
        } else if h.name.eq_ignore_ascii_case("connection") {
            let v = value.to_ascii_lowercase();
            if v.contains("close") {
                keep_alive = false;
            } else if v.contains("keep-alive") {
                keep_alive = true;
            }
        }
    }
    HeadResult::Head(Head {
        method,
        path,
        content_length,
        chunked,
        expect_continue,
        keep_alive,
        head_len,
    })
}

/// Moves the body (`len` bytes, some maybe already read) into `conn.bufs.body`.
fn read_body(conn: &mut Conn, len: usize) -> io::Result<()> {
    let body = &mut conn.bufs.body;
    body.clear();
    let from_inbuf = len.min(conn.inbuf.len());
    body.extend_from_slice(&conn.inbuf[..from_inbuf]);
    conn.inbuf.drain(..from_inbuf);
    let rest = len - from_inbuf;
    if rest > 0 {
        let start = body.len();
        body.resize(len, 0);
        conn.stream.read_exact(&mut body[start..])?;
    }
    Ok(())
}

/// Writes the status line, headers and body.
fn write_response(
    stream: &mut TcpStream,
    head: &mut Vec<u8>,
    resp: &Response<'_>,
    keep_alive: bool,
    is_head: bool,
) -> io::Result<()> {
    use std::fmt::Write as _;
    let body = resp.body.bytes();
    let mut text = String::with_capacity(256);
    let _ = write!(
        text,
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: {}\r\n",
        resp.status,
        reason(resp.status),
        resp.content_type,
        body.len(),
        if keep_alive { "keep-alive" } else { "close" },
    );
    for (name, value) in &resp.headers {
        let _ = write!(text, "{name}: {value}\r\n");
    }
    text.push_str("\r\n");
    head.clear();
    head.extend_from_slice(text.as_bytes());
    if is_head || body.is_empty() {
        stream.write_all(head)?;
    } else if body.len() <= 64 << 10 {
        // Small bodies: one write, one packet.
        head.extend_from_slice(body);
        stream.write_all(head)?;
    } else {
        stream.write_all(head)?;
        stream.write_all(body)?;
    }
    stream.flush()
}

/// After an error answer that leaves the body unread: stop writing, read
/// (and throw away) what the client still sends for a moment, then close.
/// Closing with unread data would reset the connection and could lose the
/// answer before the client reads it.
fn close_gently(stream: &mut TcpStream) {
    let _ = stream.shutdown(Shutdown::Write);
    let _ = stream.set_read_timeout(Some(Duration::from_millis(200)));
    let deadline = Instant::now() + Duration::from_secs(2);
    let mut sink = [0u8; 16 << 10];
    let mut drained = 0usize;
    while Instant::now() < deadline && drained < 64 << 20 {
        match stream.read(&mut sink) {
            Ok(0) | Err(_) => break,
            Ok(n) => drained += n,
        }
    }
    let _ = stream.shutdown(Shutdown::Both);
}

/// Answers 503 to a connection over the limit.
pub(crate) fn refuse_busy(mut stream: TcpStream) {
    let _ = stream.set_write_timeout(Some(Duration::from_secs(1)));
    let resp = Response::problem(
        503,
        Problem::new(
            ErrorCode::TooManyEntries,
            format!(
                "the lab serves at most {} connections at once",
                super::MAX_CONNECTIONS
            ),
        ),
    );
    let mut head = Vec::new();
    let _ = write_response(&mut stream, &mut head, &resp, false, false);
    let _ = stream.shutdown(Shutdown::Both);
}
