//! The lab's answer to a request head it cannot read.
//!
//! hyper answers a request head it cannot parse (400), or one over
//! [`MAX_HEAD`] bytes or [`MAX_HEADERS`] headers (431), by itself: a bare
//! status line with an empty body, then it closes the connection. Every
//! other answer of the lab carries `{"problems": [...]}`, so the connection's
//! writes go through [`Answers`], which puts the lab's own answer in place of
//! such an answer.
//!
//! [`Answers`] tells hyper's own answers from the routes' by the [`Ledger`]:
//! the routes record the body length of every answer they give, in order, so
//! [`Answers`] knows where each answer ends and the next begins. A final
//! answer's head written when the routes have recorded none is hyper's.

use std::collections::VecDeque;
use std::io;
use std::pin::Pin;
use std::sync::{Mutex, MutexGuard};
use std::task::{Context, Poll};

use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};

use super::http::Response;
use super::{MAX_HEAD, MAX_HEADERS};
use crate::error::{ErrorCode, Problem};

/// The body lengths of the answers the routes gave on one connection and
/// that are not yet written, oldest first.
#[derive(Default)]
pub(crate) struct Ledger {
    bodies: Mutex<VecDeque<u64>>,
}

impl Ledger {
    fn lock(&self) -> MutexGuard<'_, VecDeque<u64>> {
        // A panic while holding the lock leaves a whole queue behind.
        self.bodies.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Records an answer about to be written with a body of `bytes` bytes
    /// (0 for an answer to `HEAD`, which hyper sends without its body).
    pub(crate) fn record(&self, bytes: u64) {
        self.lock().push_back(bytes);
    }

    fn next(&self) -> Option<u64> {
        self.lock().pop_front()
    }
}

/// The lab's answer in place of hyper's own answer with `status`: the
/// status, a JSON body of one problem about the request head, and
/// `Connection: close` (hyper closes the connection after it).
pub(crate) fn answer_for(status: u16) -> Vec<u8> {
    let problem = match status {
        431 | 414 => Problem::new(
            ErrorCode::HeadTooLarge,
            format!(
                "the request head (request line and headers) must be at most {MAX_HEAD} bytes, with at most {MAX_HEADERS} headers"
            ),
        ),
        _ => Problem::new(
            ErrorCode::ParseError,
            "the request head must be HTTP/1.1: a request line `METHOD /path HTTP/1.1`, then `Name: value` header lines, then an empty line",
        ),
    }
    .field("request head");
    let resp = Response::problem(status, problem);
    let body = match resp.body {
        super::http::Body::Owned(v) => v,
        super::http::Body::Static(b) | super::http::Body::Borrowed(b) => b.to_vec(),
    };
    let reason = hyper::StatusCode::from_u16(status)
        .ok()
        .and_then(|s| s.canonical_reason())
        .unwrap_or("Bad Request");
    let mut out = format!(
        "HTTP/1.1 {status} {reason}\r\ncontent-type: {}\r\ncontent-length: {}\r\ncache-control: no-store\r\nx-content-type-options: nosniff\r\nconnection: close\r\n\r\n",
        resp.content_type,
        body.len()
    )
    .into_bytes();
    out.extend_from_slice(&body);
    out
}

/// Where the bytes written so far leave the answer being written.
enum Out {
    /// In a head: `written` of its bytes written, the last four of them in
    /// `window` (its end is `\r\n\r\n`), then `body` bytes of body.
    Head {
        written: u64,
        window: u32,
        body: u64,
    },
    /// In a body, with this many bytes to go.
    Body(u64),
    /// Holding back the start of hyper's own head until its end is
    /// written (hyper writes a head whole; this is for a write split
    /// anyway).
    Collecting(Vec<u8>),
    /// Writing the lab's answer in place of hyper's head of `replaced`
    /// bytes, `pos` bytes of it written.
    Replacing {
        bytes: Vec<u8>,
        pos: usize,
        replaced: usize,
    },
}

impl Out {
    const FRESH: Out = Out::Head {
        written: 0,
        window: 0,
        body: 0,
    };
}

/// A connection's stream, whose writes put the lab's answer in place of
/// hyper's empty one (see the module's docs).
pub(crate) struct Answers<S> {
    inner: S,
    ledger: std::sync::Arc<Ledger>,
    out: Out,
}

impl<S> Answers<S> {
    pub(crate) fn new(inner: S, ledger: std::sync::Arc<Ledger>) -> Self {
        Answers {
            inner,
            ledger,
            out: Out::FRESH,
        }
    }

    /// How many of `bytes` (the start of what hyper writes next) belong to
    /// the part of the answer being written; at the start of a head, also
    /// learns whose answer it is, and whether to replace it.
    fn limit(&mut self, bytes: &[u8]) -> usize {
        if let Out::Head {
            written: 0,
            body,
            window,
        } = &mut self.out
        {
            let interim = bytes.starts_with(b"HTTP/1.1 1") || bytes.starts_with(b"HTTP/1.0 1");
            if !interim {
                match self.ledger.next() {
                    Some(len) => *body = len,
                    None => {
                        self.out = Out::Collecting(Vec::new());
                        return self.collect(bytes);
                    }
                }
            }
            *window = 0;
        }
        match self.out {
            Out::Head { window, .. } => head_end(window, bytes).unwrap_or(bytes.len()),
            Out::Body(left) => usize::try_from(left).unwrap_or(usize::MAX).min(bytes.len()),
            Out::Collecting(_) => self.collect(bytes),
            Out::Replacing { replaced, .. } => replaced,
        }
    }

    /// Takes `bytes` into hyper's head being collected: all of them while
    /// its end is still to come, else up to its end, and then the lab's
    /// answer is to be written in its place.
    fn collect(&mut self, bytes: &[u8]) -> usize {
        let Out::Collecting(head) = &mut self.out else {
            return 0;
        };
        let window = head
            .iter()
            .rev()
            .take(4)
            .rev()
            .fold(0u32, |w, &b| (w << 8) | u32::from(b));
        match head_end(window, bytes) {
            Some(end) => {
                head.extend_from_slice(&bytes[..end]);
                let status = status_of(head);
                self.out = Out::Replacing {
                    bytes: answer_for(status),
                    pos: 0,
                    replaced: end,
                };
                end
            }
            None => {
                head.extend_from_slice(bytes);
                bytes.len()
            }
        }
    }

    /// Moves past `bytes`, just written.
    fn advance(&mut self, bytes: &[u8]) {
        let mut rest = bytes;
        while !rest.is_empty() {
            match &mut self.out {
                Out::Head {
                    written,
                    window,
                    body,
                } => {
                    let (take, ended) = match head_end(*window, rest) {
                        Some(end) => (end, true),
                        None => (rest.len(), false),
                    };
                    for &b in &rest[..take] {
                        *window = (*window << 8) | u32::from(b);
                    }
                    *written += take as u64;
                    rest = &rest[take..];
                    if ended {
                        self.out = match *body {
                            0 => Out::FRESH,
                            n => Out::Body(n),
                        };
                    }
                }
                Out::Body(left) => {
                    let take = usize::try_from(*left).unwrap_or(usize::MAX).min(rest.len());
                    *left -= take as u64;
                    rest = &rest[take..];
                    if *left == 0 {
                        self.out = Out::FRESH;
                    }
                }
                // Taken by `collect`, written in one go by `poll_write`.
                Out::Collecting(_) | Out::Replacing { .. } => return,
            }
        }
    }
}

/// Where the head whose last written bytes are `window` ends in `bytes`
/// (the index just past its `\r\n\r\n`), if it does.
fn head_end(mut window: u32, bytes: &[u8]) -> Option<usize> {
    const END: u32 = u32::from_be_bytes(*b"\r\n\r\n");
    for (i, &b) in bytes.iter().enumerate() {
        window = (window << 8) | u32::from(b);
        if window == END {
            return Some(i + 1);
        }
    }
    None
}

/// The status of an answer's status line (`HTTP/1.1 431 ...`).
fn status_of(head: &[u8]) -> u16 {
    head.get(9..12)
        .and_then(|s| std::str::from_utf8(s).ok())
        .and_then(|s| s.parse().ok())
        .unwrap_or(400)
}

impl<S: AsyncWrite + Unpin> Answers<S> {
    /// Writes the rest of the lab's answer in place of hyper's; Ready with
    /// the length of hyper's head once it is all written.
    fn poll_replace(&mut self, cx: &mut Context<'_>) -> Poll<io::Result<usize>> {
        loop {
            let Out::Replacing {
                bytes,
                pos,
                replaced,
            } = &mut self.out
            else {
                return Poll::Ready(Ok(0));
            };
            if *pos == bytes.len() {
                let n = *replaced;
                self.out = Out::FRESH;
                return Poll::Ready(Ok(n));
            }
            match Pin::new(&mut self.inner).poll_write(cx, &bytes[*pos..]) {
                Poll::Ready(Ok(0)) => return Poll::Ready(Err(io::ErrorKind::WriteZero.into())),
                Poll::Ready(Ok(n)) => *pos += n,
                Poll::Ready(Err(e)) => return Poll::Ready(Err(e)),
                Poll::Pending => return Poll::Pending,
            }
        }
    }
}

impl<S: AsyncRead + Unpin> AsyncRead for Answers<S> {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_read(cx, buf)
    }
}

impl<S: AsyncWrite + Unpin> AsyncWrite for Answers<S> {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let this = &mut *self;
        if !matches!(this.out, Out::Replacing { .. }) {
            let limit = this.limit(buf);
            if matches!(this.out, Out::Collecting(_)) {
                // Held back, not written: hyper's head has not ended yet.
                return Poll::Ready(Ok(limit));
            }
            if !matches!(this.out, Out::Replacing { .. }) {
                let poll = Pin::new(&mut this.inner).poll_write(cx, &buf[..limit]);
                if let Poll::Ready(Ok(n)) = poll {
                    this.advance(&buf[..n]);
                }
                return poll;
            }
        }
        this.poll_replace(cx)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let this = &mut *self;
        let Some(first) = bufs.iter().find(|b| !b.is_empty()) else {
            return Poll::Ready(Ok(0));
        };
        // A head is written from one slice (hyper encodes it whole), and
        // so is what ends a part; a body may span several.
        let in_body = match this.out {
            Out::Body(left) => Some(left),
            Out::Head { .. } | Out::Collecting(_) | Out::Replacing { .. } => None,
        };
        let Some(mut left) = in_body else {
            return Pin::new(this).poll_write(cx, first);
        };
        let mut slices = Vec::with_capacity(bufs.len());
        for b in bufs {
            if left == 0 {
                break;
            }
            let take = usize::try_from(left).unwrap_or(usize::MAX).min(b.len());
            slices.push(io::IoSlice::new(&b[..take]));
            left -= take as u64;
        }
        let poll = Pin::new(&mut this.inner).poll_write_vectored(cx, &slices);
        if let Poll::Ready(Ok(n)) = poll {
            // Only the count matters in a body.
            if let Out::Body(left) = &mut this.out {
                *left -= n as u64;
                if *left == 0 {
                    this.out = Out::FRESH;
                }
            }
        }
        poll
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_flush(cx)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Everything written through `Answers`, given hyper's writes in pieces.
    fn through(ledger: &[u64], writes: &[&[u8]]) -> Vec<u8> {
        let l = std::sync::Arc::new(Ledger::default());
        for &n in ledger {
            l.record(n);
        }
        let mut a = Answers::new(Vec::new(), l);
        let waker = std::task::Waker::noop();
        let mut cx = Context::from_waker(waker);
        for w in writes {
            let mut rest: &[u8] = w;
            while !rest.is_empty() {
                match Pin::new(&mut a).poll_write(&mut cx, rest) {
                    Poll::Ready(Ok(n)) => rest = &rest[n..],
                    other => panic!("{other:?}"),
                }
            }
        }
        a.inner
    }

    const OURS: &[u8] = b"HTTP/1.1 400 Bad Request\r\ncontent-type: application/json\r\ncontent-length: 5\r\n\r\nHTTP/";
    const HYPERS: &[u8] =
        b"HTTP/1.1 431 Request Header Fields Too Large\r\ncontent-length: 0\r\n\r\n";

    #[test]
    fn the_routes_answers_pass_and_hypers_own_is_replaced() {
        // A route's answer, whose body looks like a head, then hyper's.
        let out = through(&[5], &[OURS, HYPERS]);
        assert_eq!(&out[..OURS.len()], OURS);
        let rest = &out[OURS.len()..];
        assert_eq!(rest, answer_for(431).as_slice());
        let text = String::from_utf8_lossy(rest);
        assert!(text.contains("\"code\":\"HEAD_TOO_LARGE\""), "{text}");
        assert!(text.contains("\"field\":\"request head\""), "{text}");
        // Split anywhere, the same bytes.
        let all = [OURS, HYPERS].concat();
        for cut in 1..all.len() {
            let out2 = through(&[5], &[&all[..cut], &all[cut..]]);
            assert_eq!(out2, out, "cut at {cut}");
        }
        // An interim answer is no route's: it passes and takes no entry.
        let cont: &[u8] = b"HTTP/1.1 100 Continue\r\n\r\n";
        let out = through(&[5], &[cont, OURS]);
        assert_eq!(out, [cont, OURS].concat());
    }

    #[test]
    fn an_unparsable_head_gets_a_parse_error() {
        let text = String::from_utf8(answer_for(400)).unwrap();
        assert!(text.starts_with("HTTP/1.1 400 Bad Request\r\n"), "{text}");
        assert!(text.contains("\"code\":\"PARSE_ERROR\""), "{text}");
        let (head, body) = text.split_once("\r\n\r\n").unwrap();
        assert!(head.contains(&format!("content-length: {}", body.len())));
    }
}
