//! `lightlab serve`: the interactive lab page.

use std::io::Write;
use std::net::{IpAddr, SocketAddr, ToSocketAddrs};
use std::path::PathBuf;

use clap::Args;
use lightlab::lab::{AllowedHost, Lab};
use lightlab::{Error, ErrorCode, Problem};

// Arguments of `lightlab serve` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct ServeArgs {
    /// The scene the page starts from; the built-in default scene when left out.
    pub scene: Option<PathBuf>,
    /// The port to listen on; 0 picks a free one (the address is printed).
    #[arg(long, default_value_t = 7878)]
    pub port: u16,
    /// The address to listen on. The default serves this machine only.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
    /// Also answer requests addressed to NAME (e.g. `lab.example`, on any
    /// port, or `lab.example:8080`), for a lab reached under another name.
    /// Without it the lab answers only to 127.0.0.1, localhost, [::1] and
    /// the --host address, on its port. May be given more than once.
    #[arg(long = "allow-host", value_name = "NAME")]
    pub allow_host: Vec<AllowedHost>,
    /// Use the defaults for a missing room size, shading or lighting model
    /// without asking.
    #[arg(long)]
    pub defaults: bool,
}

/// The addresses `--host` names (an IP address, with or without `[ ]`, or
/// a name this machine resolves), with `port`; INVALID_OPTION otherwise.
fn addresses(host: &str, port: u16) -> Result<Vec<SocketAddr>, Error> {
    let bare = host.trim_start_matches('[').trim_end_matches(']');
    let refuse = |why: String| -> Error {
        Problem::new(
            ErrorCode::InvalidOption,
            format!("not an IP address or a host name this machine resolves ({why})"),
        )
        .field("--host")
        .value(host)
        .into()
    };
    match (bare, port).to_socket_addrs() {
        Ok(list) => {
            let list: Vec<SocketAddr> = list.collect();
            if list.is_empty() {
                Err(refuse("it names no address".into()))
            } else {
                Ok(list)
            }
        }
        Err(e) => Err(refuse(e.to_string())),
    }
}

/// Why the lab cannot listen, with an honest code: BUSY (exit 1) for a
/// port another program holds; INVALID_OPTION on `--host` or `--port`
/// (exit 2) for an address not of this machine or a port this user may not
/// take; INTERNAL (exit 1) otherwise.
fn not_listening(args: &ServeArgs, e: &std::io::Error) -> Error {
    use std::io::ErrorKind;
    let at = format!("{}:{}", args.host, args.port);
    let problem = match e.kind() {
        ErrorKind::AddrInUse => Problem::new(
            ErrorCode::Busy,
            format!(
                "cannot listen on {at}: another program is using the port ({e}); \
                 choose another with --port, or --port 0 for a free one"
            ),
        ),
        ErrorKind::AddrNotAvailable => Problem::new(
            ErrorCode::InvalidOption,
            format!("cannot listen on {at}: not an address of this machine ({e})"),
        )
        .field("--host")
        .value(args.host.as_str()),
        ErrorKind::PermissionDenied => Problem::new(
            ErrorCode::InvalidOption,
            format!(
                "cannot listen on {at}: this user may not take that port ({e}); \
                 ports below 1024 usually need privileges"
            ),
        )
        .field("--port")
        .value(args.port.to_string()),
        _ => Problem::new(ErrorCode::Internal, format!("cannot listen on {at}: {e}")),
    };
    problem.into()
}

/// Runs `lightlab serve`: prints the page's address and serves until stopped.
pub fn run(args: ServeArgs) -> i32 {
    let addrs = match addresses(&args.host, args.port) {
        Ok(a) => a,
        Err(e) => return super::report(&e),
    };
    // The same loading as every subcommand: on a terminal a missing size
    // or model is asked about (docs/SCENE_FORMAT.md#error-codes).
    let scene = match super::scene_arg::load_scene_arg(args.scene.as_deref(), args.defaults) {
        Ok(scene) => scene,
        Err(code) => return code,
    };
    let host = args.host.trim_start_matches('[').trim_end_matches(']');
    let mut lab = match Lab::bind(&addrs[..], &scene) {
        Ok(lab) => lab,
        Err(e) => return super::report(&not_listening(&args, &e)),
    };
    // A --host given by name is a name the lab answers to, on its port.
    if host.parse::<IpAddr>().is_err() {
        let port = lab.local_addr().map_or(args.port, |a| a.port());
        match format!("{host}:{port}").parse::<AllowedHost>() {
            Ok(name) => lab = lab.allow_host(name),
            Err(e) => {
                errln!("--host: {e}");
                return 2;
            }
        }
    }
    for name in args.allow_host {
        lab = lab.allow_host(name);
    }
    let mut out = std::io::stdout();
    let _ = writeln!(out, "lightlab lab: {}", lab.url());
    let _ = writeln!(out, "Open it in a browser; press Ctrl+C to stop.");
    let _ = out.flush();
    match lab.run() {
        Ok(()) => 0,
        Err(e) => {
            errln!("the lab stopped: {e}");
            1
        }
    }
}
