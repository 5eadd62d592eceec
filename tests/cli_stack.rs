//! Every command works on threads whose stacks it sets itself, whatever
//! the defaults are. In a build with debug assertions (`cargo run`, the dev
//! profile) the renderer's unoptimised frames reach tens of megabytes, far
//! past a main thread's usual 8 MiB and a spawned thread's 2 MiB; a
//! command that left its work to the default stacks overflowed there. The
//! commands here run with defaults far too small for that work: 32 KiB for
//! the main thread (`ulimit -s`) and 16 KiB for every thread started
//! without a size of its own (`RUST_MIN_STACK`).
#![cfg(all(target_os = "linux", debug_assertions))]

mod common;

use std::process::{Command, Stdio};

use common::cli::{stderr, Dir, BIN};

/// The main thread's stack, in KiB: small, with room still for
/// the program's start and its arguments.
const MAIN: u32 = 32;
/// The stack of a thread started without a size, in KiB: the smallest a
/// thread may have.
const THREAD: u32 = 16;

#[test]
fn every_command_works_with_tiny_default_stacks() {
    let dir = Dir::new("stack");
    let commands: [&[&str]; 7] = [
        &["render", "--size", "64x48", "-o", "r.png"],
        &["compare", "--size", "32x24", "-o", "c.png"],
        &["explain", "--size", "64x48", "--pixel", "32,24"],
        &["lobe", "--plot", "3d", "-o", "l.png"],
        &["albedo", "-o", "a.png"],
        &["export", "-o", "e.html"],
        &["bench", "--frames", "1", "--only", "default flat"],
    ];
    for args in commands {
        let out = Command::new("/bin/sh")
            .arg("-c")
            .arg(format!("ulimit -s {MAIN} && exec \"$0\" \"$@\""))
            .arg(BIN)
            .args(args)
            .current_dir(&dir.0)
            // A small stack leaves little room for the environment: only
            // what the command needs.
            .env_clear()
            .env("RUST_MIN_STACK", (THREAD * 1024).to_string())
            .stdin(Stdio::null())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
    }
}
