//! The worker threads of a one-shot command that renders (`lightlab
//! render`, `compare`, `explain`): the calling thread and one more thread
//! per core, each held to a core of its own for the few milliseconds the
//! command lasts.
//!
//! Left to itself, the kernel was seen to queue a worker that had just
//! been started, or woken for the next stage, behind the busy main thread
//! on the same core, for up to 3.8 ms, while the other core stood idle
//! (`perf sched timehist`, on a 2-core virtual machine; BENCHMARKS.md,
//! "One core per thread in `lightlab render`"). The main thread then drew
//! the whole frame alone. A thread held to its own core is never queued
//! behind another of the command's threads.
//!
//! A new thread starts with its parent's affinity, so the calling thread
//! takes on the core of each worker it starts, and last its own: worker
//! `i` gets the `i`-th of the allowed cores counted from the one the caller
//! runs on, and the caller the core after the last worker's. For two
//! cores that moves the caller once.
//!
//! Where the threads cannot be held (fewer than two allowed cores, or an
//! affinity call refused), they are left to the kernel: the pool works
//! the same, only placed less well.

use rayon::{ThreadBuilder, ThreadPool, ThreadPoolBuildError, ThreadPoolBuilder};

/// The stack of every thread a command works on (the command's own and
/// every worker's) in a build with debug assertions: the dev profile of
/// `cargo build` and `cargo run`, and the test profile. Not optimised, the
/// band-drawing functions keep the locals of every lighting model they
/// inline in one frame of several megabytes, past the 8 MiB of a main
/// thread and the 2 MiB of a spawned one. This is address space reserved,
/// not memory used: only the pages a frame touches are ever mapped. `None`
/// (the system's defaults) in a release build, whose frames are small.
pub fn work_stack() -> Option<usize> {
    cfg!(debug_assertions).then_some(256 << 20)
}

/// Runs `command` where its threads have the stack of [`work_stack`]: on a
/// thread of its own started with that stack, rayon's global pool built
/// with it first; or on the calling thread, as it is, where no stack is
/// asked for. Returns the command's exit code (101, Rust's, for a panic,
/// which has been reported).
pub fn with_work_stack(command: fn() -> i32) -> i32 {
    let Some(size) = work_stack() else {
        return command();
    };
    // The global pool (the lab's frames, albedo's curves) starts its
    // threads with this stack; nothing has built it yet.
    if let Err(e) = builder().build_global() {
        errln!("lightlab: cannot start the worker threads: {e}");
        return 1;
    }
    let thread = std::thread::Builder::new()
        .name("lightlab".into())
        .stack_size(size)
        .spawn(command);
    match thread.map(std::thread::JoinHandle::join) {
        Ok(Ok(code)) => code,
        Ok(Err(_)) => 101,
        Err(e) => {
            errln!("lightlab: cannot start the command's thread: {e}");
            1
        }
    }
}

/// A pool builder whose threads have the stack of [`work_stack`].
pub fn builder() -> ThreadPoolBuilder {
    let builder = ThreadPoolBuilder::new();
    match work_stack() {
        Some(size) => builder.stack_size(size),
        None => builder,
    }
}

/// A pool whose workers are the calling thread and threads started for
/// it, `RAYON_NUM_THREADS` of them where that is set, else one per core
/// this process may run on, each held to a core of its own while there are cores
/// enough. The calling thread stays one of the pool's workers as long as
/// the pool lives.
pub fn one_thread_per_core() -> Result<ThreadPool, ThreadPoolBuildError> {
    let cores = Cores::allowed();
    let mut builder = builder().use_current_thread();
    // One thread per allowed core, counted from the affinity already read:
    // rayon's own count (`available_parallelism`) reads the cgroup's CPU
    // quota from three files first, 0.08-0.16 ms of a 7 ms command on a
    // virtual machine. `RAYON_NUM_THREADS`, where set, is left to rayon.
    if std::env::var_os("RAYON_NUM_THREADS").is_none() && !cores.0.is_empty() {
        builder = builder.num_threads(cores.0.len());
    }
    let pool = builder
        .spawn_handler(|thread| {
            // Worker 0 is the calling thread; workers 1.. are started here.
            cores.hold_caller_to(thread.index().saturating_sub(1));
            spawn(thread)
        })
        .build()?;
    let workers = pool.current_num_threads();
    if workers > 1 {
        cores.hold_caller_to(workers - 1);
    }
    Ok(pool)
}

/// Starts a worker as rayon's own spawner does, with the name and stack
/// size it asks for.
fn spawn(thread: ThreadBuilder) -> std::io::Result<()> {
    let mut builder = std::thread::Builder::new();
    if let Some(name) = thread.name() {
        builder = builder.name(name.to_owned());
    }
    if let Some(size) = thread.stack_size() {
        builder = builder.stack_size(size);
    }
    builder.spawn(|| thread.run())?;
    Ok(())
}

/// The cores this process may run on, from the one the calling thread is
/// on; empty where there are fewer than two (nothing to spread over).
struct Cores(Vec<usize>);

impl Cores {
    #[cfg(target_os = "linux")]
    fn allowed() -> Cores {
        use rustix::thread::{sched_getaffinity, sched_getcpu, CpuSet};
        let Ok(set) = sched_getaffinity(None) else {
            return Cores(Vec::new());
        };
        let mut cores: Vec<usize> = (0..CpuSet::MAX_CPU).filter(|&c| set.is_set(c)).collect();
        if cores.len() < 2 {
            return Cores(Vec::new());
        }
        let here = sched_getcpu();
        if let Some(at) = cores.iter().position(|&c| c == here) {
            cores.rotate_left(at);
        }
        Cores(cores)
    }

    #[cfg(not(target_os = "linux"))]
    fn allowed() -> Cores {
        Cores(Vec::new())
    }

    /// Holds the calling thread to the `k`-th core (round the list again
    /// past its end). Best effort: a refusal leaves the thread free.
    fn hold_caller_to(&self, k: usize) {
        #[cfg(target_os = "linux")]
        if !self.0.is_empty() {
            let mut set = rustix::thread::CpuSet::new();
            set.set(self.0[k % self.0.len()]);
            let _ = rustix::thread::sched_setaffinity(None, &set);
        }
        #[cfg(not(target_os = "linux"))]
        let _ = k;
    }
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    /// Each worker, the calling thread among them, ends held to one core,
    /// and as long as there are cores enough no two share one; unless
    /// `RAYON_NUM_THREADS` says otherwise, there is one per allowed core.
    #[test]
    fn each_worker_is_held_to_a_core_of_its_own() {
        let allowed = rustix::thread::sched_getaffinity(None).unwrap();
        let count = allowed.count() as usize;
        if rustix::thread::sched_setaffinity(None, &allowed).is_err() {
            return; // this system refuses affinities: nothing can be held
        }
        // In a thread of its own: the test leaves that thread held to a core.
        std::thread::spawn(move || {
            let pool = one_thread_per_core().unwrap();
            let n = pool.current_num_threads();
            let cores: Vec<Vec<usize>> = pool.broadcast(|_| {
                let set = rustix::thread::sched_getaffinity(None).unwrap();
                (0..rustix::thread::CpuSet::MAX_CPU)
                    .filter(|&c| set.is_set(c))
                    .collect()
            });
            assert_eq!(cores.len(), n);
            if count < 2 || n < 2 {
                return; // one core, or one thread: nothing to spread
            }
            if std::env::var_os("RAYON_NUM_THREADS").is_none() {
                assert_eq!(n, count, "one worker per allowed core");
            }
            for held in &cores {
                assert_eq!(held.len(), 1, "held to one core: {cores:?}");
                assert!(allowed.is_set(held[0]), "an allowed core: {cores:?}");
            }
            let mut distinct: Vec<usize> = cores.iter().map(|c| c[0]).collect();
            distinct.sort_unstable();
            distinct.dedup();
            assert_eq!(
                distinct.len(),
                n.min(count),
                "spread over the cores: {cores:?}"
            );
        })
        .join()
        .unwrap();
    }
}
