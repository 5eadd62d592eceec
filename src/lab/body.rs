//! The body of an answer on the wire: bytes the answer holds, or one of the
//! connection's buffers lent to it, which goes back to the connection once
//! the bytes are written. So a tab drawing frame after frame of one size
//! sends each picture straight from the buffer it was drawn into, with no
//! copy and no new allocation.

use std::convert::Infallible;
use std::pin::Pin;
use std::sync::{Arc, Mutex, MutexGuard};
use std::task::{Context, Poll};

use bytes::{Buf, Bytes};
use hyper::body::{Frame, SizeHint};

use super::buffers::Buffers;

/// A connection's buffers, shared between its requests (one at a time) and
/// the answers lent one of them.
#[derive(Default)]
pub(crate) struct Home {
    bufs: Mutex<Buffers>,
}

impl Home {
    fn lock(&self) -> MutexGuard<'_, Buffers> {
        // A panic while holding the lock leaves whole buffers behind (a
        // swap or a push), so a poisoned lock is safe to go on with.
        self.bufs.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Takes the buffers out for one request (the lock is held only for the
    /// swap, never while a request is handled).
    pub(crate) fn take(&self) -> Buffers {
        std::mem::take(&mut *self.lock())
    }

    /// Takes only the body buffer out, to read a request body into.
    pub(crate) fn take_body(&self) -> Vec<u8> {
        std::mem::take(&mut self.lock().body)
    }

    /// Puts buffers back after a request, keeping for each the larger of
    /// the one given and the one already home (a buffer lent to the
    /// previous answer may have come back meanwhile).
    pub(crate) fn put_back(&self, mut bufs: Buffers) {
        bufs.trim();
        let mut home = self.lock();
        for slot in Slot::ALL {
            let (mine, theirs) = (slot.of(&mut home), slot.of(&mut bufs));
            if theirs.capacity() > mine.capacity() {
                theirs.clear();
                std::mem::swap(mine, theirs);
            }
        }
        home.trim();
    }

    /// Takes back one buffer from a written answer.
    fn give_back(&self, slot: Slot, mut buf: Vec<u8>) {
        let mut home = self.lock();
        let mine = slot.of(&mut home);
        if buf.capacity() > mine.capacity() {
            buf.clear();
            *mine = buf;
        }
        home.trim();
    }
}

/// Which of the [`Buffers`] a lent buffer belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Body,
    Out,
    Png,
}

impl Slot {
    const ALL: [Slot; 3] = [Slot::Body, Slot::Out, Slot::Png];

    fn of(self, bufs: &mut Buffers) -> &mut Vec<u8> {
        match self {
            Slot::Body => &mut bufs.body,
            Slot::Out => &mut bufs.out,
            Slot::Png => &mut bufs.png,
        }
    }
}

/// The bytes of an answer, as handed to the connection.
pub(crate) enum Chunk {
    /// Bytes the answer owns (or embedded ones).
    Bytes(Bytes),
    /// A range of a connection's buffer, lent until the chunk is dropped.
    Lent(Lent),
}

/// A connection buffer lent to an answer: `buf[pos..end]` is still to send.
pub(crate) struct Lent {
    buf: Vec<u8>,
    pos: usize,
    end: usize,
    slot: Slot,
    home: Arc<Home>,
}

impl Drop for Lent {
    fn drop(&mut self) {
        self.home
            .give_back(self.slot, std::mem::take(&mut self.buf));
    }
}

impl Buf for Chunk {
    fn remaining(&self) -> usize {
        match self {
            Chunk::Bytes(b) => b.remaining(),
            Chunk::Lent(l) => l.end - l.pos,
        }
    }

    fn chunk(&self) -> &[u8] {
        match self {
            Chunk::Bytes(b) => b.chunk(),
            Chunk::Lent(l) => &l.buf[l.pos..l.end],
        }
    }

    fn advance(&mut self, n: usize) {
        match self {
            Chunk::Bytes(b) => b.advance(n),
            Chunk::Lent(l) => {
                assert!(n <= l.end - l.pos, "advanced past the end of a chunk");
                l.pos += n;
            }
        }
    }
}

/// Lends the buffer of `bufs` that holds the `len` bytes at address `addr`
/// (the body an answer borrowed from them) to the answer, or `None` when
/// those bytes are in none of them.
///
/// The answer's borrow has ended by now, so its slice cannot be copied any
/// more; its address is only compared with the buffers', never read.
pub(crate) fn lend(bufs: &mut Buffers, addr: usize, len: usize, home: &Arc<Home>) -> Option<Chunk> {
    if len == 0 {
        return Some(Chunk::Bytes(Bytes::new()));
    }
    for slot in Slot::ALL {
        let buf = slot.of(bufs);
        let base = buf.as_ptr() as usize;
        if addr >= base && addr - base + len <= buf.len() {
            let pos = addr - base;
            return Some(Chunk::Lent(Lent {
                buf: std::mem::take(buf),
                pos,
                end: pos + len,
                slot,
                home: Arc::clone(home),
            }));
        }
    }
    None
}

/// An answer's body: at most one chunk, of known length.
pub(crate) struct OutBody {
    chunk: Option<Chunk>,
}

impl OutBody {
    /// A body of these bytes.
    pub(crate) fn new(chunk: Chunk) -> Self {
        OutBody {
            chunk: (chunk.remaining() > 0).then_some(chunk),
        }
    }

    /// An empty body.
    pub(crate) fn empty() -> Self {
        OutBody { chunk: None }
    }
}

impl hyper::body::Body for OutBody {
    type Data = Chunk;
    type Error = Infallible;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        _cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Chunk>, Infallible>>> {
        Poll::Ready(self.chunk.take().map(|c| Ok(Frame::data(c))))
    }

    fn is_end_stream(&self) -> bool {
        self.chunk.is_none()
    }

    fn size_hint(&self) -> SizeHint {
        SizeHint::with_exact(self.chunk.as_ref().map_or(0, |c| c.remaining() as u64))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lent_buffer_goes_home_when_written() {
        let home = Arc::new(Home::default());
        let mut bufs = Buffers {
            out: vec![7u8; 1000],
            ..Buffers::default()
        };
        let (addr, len) = (bufs.out[10..20].as_ptr() as usize, 10);
        let mut chunk = lend(&mut bufs, addr, len, &home).expect("the bytes are in `out`");
        assert!(bufs.out.is_empty(), "the buffer itself is lent, not copied");
        assert_eq!(chunk.remaining(), 10);
        assert_eq!(chunk.chunk(), &[7u8; 10]);
        chunk.advance(4);
        assert_eq!(chunk.remaining(), 6);
        home.put_back(bufs);
        assert_eq!(home.take().out.capacity(), 0, "nothing came back yet");
        drop(chunk);
        assert!(home.take().out.capacity() >= 1000, "back home once dropped");
    }

    #[test]
    fn bytes_outside_the_buffers_are_not_lent() {
        let home = Arc::new(Home::default());
        let mut bufs = Buffers {
            png: vec![1u8; 100],
            ..Buffers::default()
        };
        let elsewhere = [0u8; 8];
        assert!(lend(&mut bufs, elsewhere.as_ptr() as usize, 8, &home).is_none());
        // A range running past a buffer's end is not in it either.
        let addr = bufs.png[90..].as_ptr() as usize;
        assert!(lend(&mut bufs, addr, 20, &home).is_none());
        assert_eq!(bufs.png.len(), 100);
        assert!(matches!(
            lend(&mut bufs, addr, 10, &home),
            Some(Chunk::Lent(_))
        ));
    }
}
