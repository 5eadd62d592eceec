//! Where a model's terms put the quantities they compute on the way (D, G,
//! F, q, …): nowhere in the renderer, and `explain`'s list of quantities
//! when one point is explained. So the numbers `explain` shows are the
//! values the terms computed, by the same code, not a second computation.

use super::Steps;
use crate::lanes::{Backend, Scalar, F8, V8};

/// A place for a model's intermediate quantities, in the order the terms
/// compute them.
pub(crate) trait Record<B: Backend> {
    /// Whether anything is kept. A value computed only to be recorded (a
    /// constant of the material, say) is computed only where this holds.
    const KEEPS: bool;

    /// A scalar quantity: its symbol, how it is computed, its value.
    fn scalar(&mut self, name: &'static str, formula: &'static str, value: F8<B>);

    /// A per-channel quantity.
    fn colour(&mut self, name: &'static str, formula: &'static str, value: V8<B>);
}

/// The renderer's record: keeps nothing, and compiles to nothing.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Unrecorded;

impl<B: Backend> Record<B> for Unrecorded {
    const KEEPS: bool = false;

    #[inline(always)]
    fn scalar(&mut self, _: &'static str, _: &'static str, _: F8<B>) {}

    #[inline(always)]
    fn colour(&mut self, _: &'static str, _: &'static str, _: V8<B>) {}
}

/// `explain`'s record: the one point's quantities, as its steps list them.
impl Record<Scalar> for Steps {
    const KEEPS: bool = true;

    fn scalar(&mut self, name: &'static str, formula: &'static str, value: F8<Scalar>) {
        self.quantity(name, formula, value.get(0));
    }

    fn colour(&mut self, name: &'static str, formula: &'static str, value: V8<Scalar>) {
        self.quantity3(name, formula, value.lane(0));
    }
}
