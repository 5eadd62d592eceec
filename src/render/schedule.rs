//! The order the bands of a frame are drawn in, and how the threads share
//! them.
//!
//! A band's cost varies several-fold over a picture (a sphere's bands shade
//! its specular highlight on top of the wall behind it; the last band may
//! have a few rows). Splitting the bands in halves, one half per thread,
//! leaves one thread idle while the other finishes its last expensive band.
//! Instead each band gets an estimate of its cost when the triangles are
//! binned ([`BandPlan::add`]), the bands are ordered from the most to the
//! least expensive, and every thread takes the next band of that order as
//! soon as it is free ([`Claims`]): the largest-first rule of list
//! scheduling, so the bands left at the end, when a thread may wait for the
//! other, are the cheapest. Which thread draws which band changes nothing
//! in the picture: bands share no pixel.

use std::sync::atomic::{AtomicUsize, Ordering};

/// Estimated pixels' worth of work per row of a triangle in a band, beyond
/// its pixels: finding the row's run and setting up its first block.
const ROW_COST: u64 = 8;

/// Each band's estimated cost and the order they are drawn in.
#[derive(Debug, Default)]
pub(crate) struct BandPlan {
    cost: Vec<u64>,
    order: Vec<u32>,
}

impl BandPlan {
    /// Starts a frame of `bands` bands, all of cost zero (keeps the
    /// buffers: no allocation once a frame with as many bands was planned).
    pub(crate) fn clear(&mut self, bands: usize) {
        self.cost.clear();
        self.cost.resize(bands, 0);
    }

    /// Adds a triangle's `rows` rows of up to `width` pixels to band `b`'s
    /// estimate (its bounding box inside the band).
    #[inline]
    pub(crate) fn add(&mut self, b: usize, rows: u32, width: u32) {
        self.cost[b] += u64::from(rows) * (u64::from(width) + ROW_COST);
    }

    /// Adds `other`'s estimates (of as many bands) to these.
    pub(crate) fn absorb(&mut self, other: &BandPlan) {
        for (c, o) in self.cost.iter_mut().zip(&other.cost) {
            *c += o;
        }
    }

    /// The bands from the most to the least expensive (ties by position,
    /// so the order depends only on the estimates).
    pub(crate) fn order(&mut self) -> Order<'_> {
        let cost = &self.cost;
        self.order.clear();
        self.order.extend(0..cost.len() as u32);
        self.order
            .sort_unstable_by_key(|&b| (std::cmp::Reverse(cost[b as usize]), b));
        Order(&self.order)
    }
}

/// A permutation of the bands 0..n (only [`BandPlan::order`] makes one).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Order<'a>(&'a [u32]);

/// Hands out the chunks of a slice (one per band) in an [`Order`], each
/// exactly once, to whichever thread asks next.
pub(crate) struct Claims<'a, T> {
    /// The slice's first element.
    base: *mut T,
    len: usize,
    chunk: usize,
    order: &'a [u32],
    next: AtomicUsize,
    _slice: std::marker::PhantomData<&'a mut [T]>,
}

// SAFETY: a `Claims` gives each chunk to one caller only (see `next`), so
// sharing it between threads shares no element; the elements move between
// threads, hence `T: Send`.
unsafe impl<T: Send> Sync for Claims<'_, T> {}

impl<'a, T> Claims<'a, T> {
    /// `data` in chunks of `chunk` elements (the last may be shorter),
    /// handed out in `order`.
    ///
    /// # Panics
    /// If `chunk` is zero or `order` is not an order of exactly `data`'s
    /// chunks.
    pub(crate) fn new(data: &'a mut [T], chunk: usize, order: Order<'a>) -> Self {
        assert!(chunk > 0, "empty chunks");
        let chunks = data.len().div_ceil(chunk);
        assert_eq!(order.0.len(), chunks, "an order of {chunks} chunks");
        Claims {
            base: data.as_mut_ptr(),
            len: data.len(),
            chunk,
            order: order.0,
            next: AtomicUsize::new(0),
            _slice: std::marker::PhantomData,
        }
    }

    /// The next chunk in the order and its index, or `None` when every
    /// chunk was handed out.
    pub(crate) fn next(&self) -> Option<(usize, &'a mut [T])> {
        // Each value of the counter is taken once, so each position of the
        // order, and so each chunk (a permutation), goes to one caller.
        let at = self.next.fetch_add(1, Ordering::Relaxed);
        let i = *self.order.get(at)? as usize;
        let start = i * self.chunk;
        let len = self.chunk.min(self.len - start);
        // SAFETY: i < chunks (the order is a permutation of 0..chunks), so
        // the chunk lies inside the slice, and no other caller gets it
        // while `'a` borrows the slice mutably.
        Some((i, unsafe {
            std::slice::from_raw_parts_mut(self.base.add(start), len)
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_most_expensive_band_comes_first_and_ties_keep_their_places() {
        let mut plan = BandPlan::default();
        plan.clear(4);
        plan.add(1, 2, 10); // 2·(10 + 8) = 36
        plan.add(3, 4, 100); // 432
        plan.add(2, 2, 10); // 36
        assert_eq!(plan.order().0, &[3, 1, 2, 0]);
    }

    #[test]
    fn every_chunk_is_claimed_once_across_threads() {
        let mut plan = BandPlan::default();
        plan.clear(34);
        for b in 0..34 {
            plan.add(b, 1, (b * 7 % 5) as u32);
        }
        let mut data = vec![0u32; 1000];
        let claims = Claims::new(&mut data, 30, plan.order());
        std::thread::scope(|s| {
            for _ in 0..4 {
                s.spawn(|| {
                    while let Some((i, chunk)) = claims.next() {
                        for v in chunk {
                            *v += i as u32 + 1;
                        }
                    }
                });
            }
        });
        for (k, &v) in data.iter().enumerate() {
            assert_eq!(v, (k / 30) as u32 + 1, "element {k}");
        }
    }

    #[test]
    #[should_panic(expected = "an order of 2 chunks")]
    fn an_order_of_other_chunks_is_refused() {
        let mut plan = BandPlan::default();
        plan.clear(3);
        let mut data = vec![0u8; 10];
        let _ = Claims::new(&mut data, 5, plan.order());
    }
}
