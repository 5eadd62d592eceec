//! Vectors filled in stretches, each stretch by a task of its own: how the
//! prepared scene's flat arrays are written on every core at once, several
//! arrays by the same task.
//!
//! A [`Filling`] of `total` elements is cut into [`Stretch`]es of given
//! lengths, in order. Each stretch is pushed to from its start and then
//! [`Stretch::finish`]ed, which checks that it holds as many elements as
//! it was cut for. Only once the stretches of the last cut hold all
//! `total` elements between them is [`Filling::into_vec`] the vector.

use std::mem::MaybeUninit;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A vector of `total` elements being filled in stretches.
pub(super) struct Filling<T> {
    out: Vec<T>,
    total: usize,
    /// Elements in the finished stretches of the last cut.
    finished: AtomicUsize,
}

impl<T> Filling<T> {
    /// Room for `total` elements, none written.
    pub(super) fn new(total: usize) -> Self {
        Filling {
            out: Vec::with_capacity(total),
            total,
            finished: AtomicUsize::new(0),
        }
    }

    /// The vector's slots cut in order into stretches of `lens` elements,
    /// which must sum to the total (panics otherwise). A new cut forgets
    /// the stretches finished in an earlier one.
    pub(super) fn stretches(&mut self, lens: &[usize]) -> Vec<Stretch<'_, T>> {
        assert_eq!(
            lens.iter().sum::<usize>(),
            self.total,
            "the stretches cover the vector"
        );
        let Filling {
            out,
            total,
            finished,
        } = self;
        *finished.get_mut() = 0;
        let finished = &*finished;
        let mut rest = &mut out.spare_capacity_mut()[..*total];
        lens.iter()
            .map(|&n| {
                let (slots, after) = std::mem::take(&mut rest).split_at_mut(n);
                rest = after;
                Stretch {
                    slots,
                    written: 0,
                    finished,
                }
            })
            .collect()
    }

    /// The filled vector (panics unless every stretch of the last cut was
    /// finished).
    pub(super) fn into_vec(mut self) -> Vec<T> {
        assert_eq!(
            *self.finished.get_mut(),
            self.total,
            "every stretch is finished"
        );
        // SAFETY: the last cut's stretches are disjoint and cover the first
        // `total` slots (checked in `stretches`), and each counts in
        // `finished` only once, when it is finished with every one of its
        // slots written (pushes go in order from its start). So all
        // `total` slots are written. Earlier cuts count for nothing: each
        // cut starts the count again, and a stretch can no longer be
        // finished once a later cut has been made (it borrowed `self`).
        unsafe { self.out.set_len(self.total) };
        self.out
    }
}

/// A stretch of a [`Filling`]'s slots, pushed to in order from its start.
pub(super) struct Stretch<'a, T> {
    slots: &'a mut [MaybeUninit<T>],
    written: usize,
    finished: &'a AtomicUsize,
}

impl<T> Stretch<'_, T> {
    /// Writes the stretch's next element (panics past its end).
    pub(super) fn push(&mut self, value: T) {
        self.slots[self.written].write(value);
        self.written += 1;
    }

    /// Ends the stretch (panics unless every slot of it was written).
    pub(super) fn finish(self) {
        assert_eq!(
            self.written,
            self.slots.len(),
            "a part pushes as many elements as counted"
        );
        // The tasks' writes are ordered before `into_vec` by the join that
        // waits for them; the count needs no ordering of its own.
        self.finished.fetch_add(self.written, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rayon::prelude::*;

    /// Each stretch filled by its own task: parts `i` pushes
    /// `i·10, i·10 + 1, …`.
    fn filled(lens: &[usize], pushed: &[usize]) -> Vec<u32> {
        let mut out = Filling::new(lens.iter().sum());
        out.stretches(lens)
            .into_par_iter()
            .enumerate()
            .for_each(|(i, mut s)| {
                for k in 0..pushed[i] {
                    s.push((i * 10 + k) as u32);
                }
                s.finish();
            });
        out.into_vec()
    }

    #[test]
    fn stretches_are_concatenated_in_order() {
        assert_eq!(filled(&[2, 0, 3], &[2, 0, 3]), [0, 1, 20, 21, 22]);
        assert_eq!(filled(&[], &[]), Vec::<u32>::new());
    }

    #[test]
    #[should_panic(expected = "as many elements as counted")]
    fn a_stretch_with_fewer_elements_than_counted_is_refused() {
        filled(&[2, 3], &[2, 2]);
    }

    #[test]
    #[should_panic]
    fn a_stretch_with_more_elements_than_counted_is_refused() {
        filled(&[2, 3], &[3, 3]);
    }

    #[test]
    #[should_panic(expected = "every stretch is finished")]
    fn an_unfinished_stretch_is_refused() {
        let mut out = Filling::<u32>::new(3);
        let mut s = out.stretches(&[1, 2]).into_iter();
        let mut first = s.next().unwrap();
        first.push(7);
        first.finish();
        drop(s);
        out.into_vec();
    }

    /// Stretches finished in an earlier cut do not count for a later one.
    #[test]
    #[should_panic(expected = "every stretch is finished")]
    fn a_new_cut_starts_the_count_again() {
        let mut out = Filling::<u32>::new(2);
        for mut s in out.stretches(&[1, 1]) {
            s.push(1);
            s.finish();
        }
        let _unfinished = out.stretches(&[2]);
        out.into_vec();
    }

    #[test]
    #[should_panic(expected = "cover the vector")]
    fn stretches_must_cover_the_vector() {
        let mut out = Filling::<u32>::new(4);
        out.stretches(&[1, 2]);
    }
}
