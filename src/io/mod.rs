//! Scene files in and out (SPEC §3, §7).

pub mod atomic;

pub use atomic::write_atomic;
