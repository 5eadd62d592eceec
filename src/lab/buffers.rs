//! The buffers a connection keeps from request to request.

/// Buffers a connection keeps from request to request.
#[derive(Default)]
pub(crate) struct Buffers {
    /// The request body.
    pub body: Vec<u8>,
    /// The picture being sent (RGBA, or RGB on its way to PNG).
    pub out: Vec<u8>,
    /// The PNG being sent.
    pub png: Vec<u8>,
}

impl Buffers {
    /// Buffers over this many bytes are let go after the answer, so one
    /// large picture does not keep its memory for the connection's life.
    const KEEP_BYTES: usize = 8 << 20;

    /// Lets go of any buffer that grew past [`Buffers::KEEP_BYTES`].
    pub fn trim(&mut self) {
        for b in [&mut self.body, &mut self.out, &mut self.png] {
            if b.capacity() > Self::KEEP_BYTES {
                *b = Vec::new();
            }
        }
    }
}
