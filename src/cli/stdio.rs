//! Standard output and standard error for the subcommands.
//!
//! [`out!`] and [`outln!`] write as `print!` and `println!` do, but never
//! panic. A reader that has gone away (`lightlab albedo | head -3`) ends
//! the command quietly, with exit code 0: whatever the command writes to
//! files is written before it prints, so nothing is lost (ripgrep ends the
//! same way). Any other failure to write (`lightlab explain > /dev/full`)
//! is reported on standard error and ends the command with exit code 1.
//!
//! [`errln!`] and [`err!`] write to standard error as `eprintln!` and
//! `eprint!` do, but a standard error that cannot be written is left
//! unwritten, with nothing to tell it to: the command goes on and ends with
//! its own exit code.

use std::fmt;
use std::io::{ErrorKind, Write};

/// `print!` through [`write`].
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::stdio::write(format_args!($($arg)*))
    };
}

/// `println!` through [`write`].
macro_rules! outln {
    () => {
        $crate::cli::stdio::write(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::cli::stdio::write(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// `eprint!` through [`write_err`].
macro_rules! err {
    ($($arg:tt)*) => {
        $crate::cli::stdio::write_err(format_args!($($arg)*))
    };
}

/// `eprintln!` through [`write_err`].
macro_rules! errln {
    ($($arg:tt)*) => {
        $crate::cli::stdio::write_err(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// Writes `args` to standard output, or ends the process as the module
/// says.
pub fn write(args: fmt::Arguments<'_>) {
    let mut out = std::io::stdout().lock();
    // The newline of `outln!` flushes the line; a partial line waits for
    // the next one, or for the end of the process.
    if let Err(e) = out.write_fmt(args) {
        failed(e);
    }
}

/// Writes `bytes` (a file's contents, for `-o -`) to standard output and
/// flushes it, or ends the process as the module says.
pub fn write_bytes(bytes: &[u8]) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(bytes).and_then(|()| out.flush()) {
        failed(e);
    }
}

/// Ends the process after a failure to write standard output.
fn failed(e: std::io::Error) -> ! {
    if e.kind() == ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    errln!("lightlab: cannot write to standard output: {e}");
    std::process::exit(1);
}

/// Writes `args` to standard error, if it can be written.
pub fn write_err(args: fmt::Arguments<'_>) {
    let _ = std::io::stderr().lock().write_fmt(args);
}
