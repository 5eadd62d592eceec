//! A pool of [`Renderer`]s shared by the threads that answer requests.
//!
//! A renderer keeps its buffers and the scene's tessellation between frames,
//! so a tab that drags a slider gets every frame after the first without
//! allocating or re-tessellating. The pool hands out the renderer returned
//! last (the one most likely to hold the same scene's geometry) and bounds
//! how many render at once, which also bounds the memory they hold.

use std::sync::{Condvar, Mutex, MutexGuard};

use crate::error::Result;
use crate::render::{Image, RenderOptions, Renderer};
use crate::scene::Scene;

/// A renderer that has drawn more pixels than this is dropped on return
/// instead of kept, so one huge picture does not pin its buffers for good.
const KEEP_PIXELS: usize = 4 << 20;
/// Likewise for a renderer holding a scene of more triangles than this.
const KEEP_TRIANGLES: usize = 500_000;

/// A pooled renderer.
#[derive(Default)]
struct Slot {
    renderer: Renderer,
}

struct State {
    idle: Vec<Slot>,
    out: usize,
}

/// The pool: idle renderers and how many are in use.
pub(crate) struct RendererPool {
    state: Mutex<State>,
    freed: Condvar,
    max: usize,
}

impl RendererPool {
    /// A pool letting at most `max` renderers (at least 1) work at once.
    pub(crate) fn new(max: usize) -> Self {
        RendererPool {
            state: Mutex::new(State {
                idle: Vec::new(),
                out: 0,
            }),
            freed: Condvar::new(),
            max: max.max(1),
        }
    }

    /// A pool sized for this machine: one renderer per core, from two to
    /// four (each renderer already draws on every core; more at once would
    /// only add memory).
    pub(crate) fn for_machine() -> Self {
        let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
        RendererPool::new(cores.clamp(2, 4))
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        // A panic while holding the lock leaves the state consistent (a
        // push or a pop), so a poisoned lock is safe to go on with.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Waits for a free renderer (reusing an idle one when there is one).
    pub(crate) fn take(&self) -> PooledRenderer<'_> {
        let mut state = self.lock();
        while state.idle.is_empty() && state.out >= self.max {
            state = self.freed.wait(state).unwrap_or_else(|e| e.into_inner());
        }
        let slot = state.idle.pop().unwrap_or_default();
        state.out += 1;
        PooledRenderer {
            pool: self,
            slot: Some(slot),
        }
    }

    /// Renderers idle in the pool.
    #[cfg(test)]
    pub(crate) fn idle(&self) -> usize {
        self.lock().idle.len()
    }

    fn give_back(&self, renderer: Option<Slot>) {
        let mut state = self.lock();
        state.out = state.out.saturating_sub(1);
        if let Some(r) = renderer {
            state.idle.push(r);
        }
        drop(state);
        self.freed.notify_one();
    }
}

/// A renderer on loan from the pool; it goes back when dropped (or is
/// thrown away after a panic or a very large picture).
pub(crate) struct PooledRenderer<'a> {
    pool: &'a RendererPool,
    slot: Option<Slot>,
}

impl PooledRenderer<'_> {
    /// Renders `scene` with the loaned renderer (which keeps its buffers,
    /// and its tessellation while the shapes stay the same; materials,
    /// lights and models are taken afresh every frame).
    pub(crate) fn render(&mut self, scene: &Scene, options: &RenderOptions) -> Result<&Image> {
        let slot = self.slot.as_mut().expect("present until dropped");
        slot.renderer.render(scene, options)
    }

    /// What the loaned renderer draws: a channel, one light (every loan
    /// sets it, so no request sees another's).
    pub(crate) fn set_view(&mut self, view: crate::render::View) {
        let slot = self.slot.as_mut().expect("present until dropped");
        slot.renderer.set_view(view);
    }
}

impl Drop for PooledRenderer<'_> {
    fn drop(&mut self) {
        let slot = self.slot.take().filter(|s| {
            let img = s.renderer.image();
            !std::thread::panicking()
                && (img.width as usize) * (img.height as usize) <= KEEP_PIXELS
                && s.renderer.stats().triangles <= KEEP_TRIANGLES
        });
        self.pool.give_back(slot);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renderers_are_reused_and_bounded() {
        let pool = RendererPool::new(2);
        {
            let _a = pool.take();
            let _b = pool.take();
            assert_eq!(pool.idle(), 0);
        }
        assert_eq!(pool.idle(), 2);
        let _c = pool.take();
        assert_eq!(
            pool.idle(),
            1,
            "an idle renderer is reused, not a new one made"
        );
    }

    #[test]
    fn a_third_taker_waits_for_a_free_renderer() {
        let pool = std::sync::Arc::new(RendererPool::new(1));
        let first = pool.take();
        let p = std::sync::Arc::clone(&pool);
        let waiter = std::thread::spawn(move || {
            let _r = p.take();
        });
        std::thread::sleep(std::time::Duration::from_millis(50));
        assert!(!waiter.is_finished(), "the second taker must wait");
        drop(first);
        waiter.join().unwrap();
        assert_eq!(pool.idle(), 1);
    }
}
