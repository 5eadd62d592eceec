//! A reused renderer allocates nothing per frame after the first, whether
//! the next frame changes nothing, a material, a light or the models — the
//! lab's render loop (issue: speed, memory).
//!
//! Counts heap allocations with a counting global allocator, per thread;
//! the renders run on a one-thread rayon pool, so everything a frame does
//! happens on the thread that counts (and no other test's work is counted).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use glam::Vec3;
use lightlab::render::Renderer;
use lightlab::scene::{LightingModel, ShadingModel};
use lightlab::{RenderOptions, Scene};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    ALLOCATIONS.with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn frames_after_the_first_allocate_nothing() {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    pool.install(|| {
        let mut scene = Scene::default();
        let mut opts = RenderOptions::sized(320, 240);
        opts.shading = Some(ShadingModel::Phong);
        let mut r = Renderer::new();
        r.render(&scene, &opts).unwrap();
        r.render(&scene, &opts).unwrap();

        let same = allocations_during(|| {
            r.render(&scene, &opts).unwrap();
        });
        assert_eq!(same, 0, "an unchanged frame allocated");

        scene.objects[0].material.ks = 0.9;
        let changed = allocations_during(|| {
            r.render(&scene, &opts).unwrap();
        });
        assert_eq!(changed, 0, "a material change allocated");
        scene.lights[0].position += Vec3::new(-1.0, 0.0, 0.0);
        let changed = allocations_during(|| {
            r.render(&scene, &opts).unwrap();
        });
        assert_eq!(changed, 0, "a light change allocated");

        for (lighting, shading) in [
            (LightingModel::Lambert, ShadingModel::Phong),
            (LightingModel::Phong, ShadingModel::Phong),
        ] {
            opts.lighting = Some(lighting);
            opts.shading = Some(shading);
            let n = allocations_during(|| {
                r.render(&scene, &opts).unwrap();
            });
            assert_eq!(n, 0, "{lighting:?}/{shading:?} allocated");
        }

        // The picture really changed with the material: the check above is
        // not vacuous.
        let before = r.image().data.clone();
        scene.objects[0].material.ks = 0.0;
        r.render(&scene, &opts).unwrap();
        assert_ne!(r.image().data, before);
    });
}

#[test]
fn switching_shading_models_allocates_only_the_first_time() {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    pool.install(|| {
        let scene = Scene::default();
        let mut r = Renderer::new();
        let models = [
            ShadingModel::Flat,
            ShadingModel::Gouraud,
            ShadingModel::Phong,
        ];
        // First pass: each model's buffers grow once.
        for shading in models {
            let mut opts = RenderOptions::sized(200, 150);
            opts.shading = Some(shading);
            r.render(&scene, &opts).unwrap();
        }
        for shading in models {
            let mut opts = RenderOptions::sized(200, 150);
            opts.shading = Some(shading);
            let n = allocations_during(|| {
                r.render(&scene, &opts).unwrap();
            });
            assert_eq!(n, 0, "{shading:?} allocated on a later frame");
        }
    });
}
