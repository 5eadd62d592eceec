//! A soak of the lab server: many clients drawing pictures at once for a
//! while, as tabs dragging a slider would. Starts `lightlab serve` on a free
//! loopback port, runs the clients, and prints the latency of every answer
//! (median, p99, max), the errors, and the server's resident memory before
//! and after.
//!
//! ```text
//! cargo build --release
//! cargo run --release --example lab_soak -- [CLIENTS] [SECONDS] [BINARY]
//! ```
//!
//! The defaults are 64 clients, 60 seconds and `target/release/lightlab`.
//! Each client keeps one connection and asks, one request after another,
//! for an 800×600 PNG of the default scene under Phong lighting and Phong
//! shading, moving the light a little each time (the page's default
//! transfer and a slider drag).

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The resident memory of process `pid` (VmRSS and its peak VmHWM), in KiB.
fn rss_kib(pid: u32) -> (u64, u64) {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|v| v.split_whitespace().next())
            .and_then(|v| v.parse().ok())
            .unwrap_or(0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

/// Starts the server; the child and the address it printed.
fn start(binary: &str) -> (Child, SocketAddr) {
    let mut child = Command::new(binary)
        .args(["serve", "--port", "0", "--host", "127.0.0.1"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {binary}: {e} (cargo build --release first)"));
    let mut line = String::new();
    BufReader::new(child.stdout.take().expect("piped"))
        .read_line(&mut line)
        .expect("the address line");
    let addr = line
        .split_whitespace()
        .find_map(|w| w.strip_prefix("http://"))
        .and_then(|w| w.trim_end_matches('/').parse().ok())
        .unwrap_or_else(|| panic!("no address in {line:?}"));
    (child, addr)
}

/// One keep-alive connection speaking just enough HTTP/1.1.
struct Client {
    addr: SocketAddr,
    stream: TcpStream,
    reader: BufReader<TcpStream>,
}

impl Client {
    fn connect(addr: SocketAddr) -> std::io::Result<Client> {
        let stream = TcpStream::connect(addr)?;
        stream.set_read_timeout(Some(Duration::from_secs(120)))?;
        let reader = BufReader::new(stream.try_clone()?);
        Ok(Client {
            addr,
            stream,
            reader,
        })
    }

    /// Sends one request; the status and the body.
    fn send(&mut self, method: &str, path: &str, body: &[u8]) -> std::io::Result<(u16, Vec<u8>)> {
        let head = format!(
            "{method} {path} HTTP/1.1\r\nHost: {}\r\nOrigin: http://{}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n",
            self.addr,
            self.addr,
            body.len()
        );
        self.stream.write_all(head.as_bytes())?;
        self.stream.write_all(body)?;
        let mut line = String::new();
        self.reader.read_line(&mut line)?;
        let status = line
            .split_whitespace()
            .nth(1)
            .and_then(|s| s.parse().ok())
            .unwrap_or(0);
        let mut len = 0usize;
        loop {
            line.clear();
            self.reader.read_line(&mut line)?;
            let l = line.trim_end();
            if l.is_empty() {
                break;
            }
            if let Some((k, v)) = l.split_once(':') {
                if k.eq_ignore_ascii_case("content-length") {
                    len = v.trim().parse().unwrap_or(0);
                }
            }
        }
        let mut body = vec![0; len];
        self.reader.read_exact(&mut body)?;
        Ok((status, body))
    }
}

/// The `q` quantile of sorted `v`.
fn quantile(v: &[Duration], q: f64) -> Duration {
    if v.is_empty() {
        return Duration::ZERO;
    }
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let clients: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(64);
    let seconds: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(60);
    let binary = args
        .next()
        .unwrap_or_else(|| "target/release/lightlab".to_string());

    let (mut child, addr) = start(&binary);
    let pid = child.id();
    let (rss_start, _) = rss_kib(pid);
    let mut warm = Client::connect(addr).expect("connect");
    let (status, scene) = warm.send("GET", "/api/scene", b"").expect("the scene");
    assert_eq!(status, 200);
    let scene: serde_json::Value = serde_json::from_slice(&scene).expect("scene JSON");
    let request = move |i: usize| {
        let mut s = scene.clone();
        s["LightSource"][0]["position"][0] = serde_json::json!(2.0 + (i % 60) as f64 / 10.0);
        serde_json::json!({
            "scene": s, "width": 800, "height": 600, "format": "png",
            "lighting": "Phong", "shading": "Phong",
        })
        .to_string()
    };
    let (status, _) = warm
        .send("POST", "/api/render", request(0).as_bytes())
        .expect("a first picture");
    assert_eq!(status, 200);
    let (rss_warm, _) = rss_kib(pid);

    let started = Instant::now();
    let deadline = started + Duration::from_secs(seconds);
    let threads: Vec<_> = (0..clients)
        .map(|c| {
            let request = request.clone();
            std::thread::spawn(move || {
                let mut times = Vec::new();
                let mut errors = Vec::new();
                let mut client = Client::connect(addr).ok();
                let mut i = c;
                while Instant::now() < deadline {
                    let body = request(i);
                    i += 1;
                    let t = Instant::now();
                    let answer = match client.as_mut() {
                        Some(cl) => cl.send("POST", "/api/render", body.as_bytes()),
                        None => Err(std::io::Error::other("not connected")),
                    };
                    match answer {
                        Ok((200, png)) if png.starts_with(b"\x89PNG") => times.push(t.elapsed()),
                        Ok((status, _)) => errors.push(format!("status {status}")),
                        Err(e) => {
                            errors.push(e.to_string());
                            client = Client::connect(addr).ok();
                        }
                    }
                }
                (times, errors)
            })
        })
        .collect();
    let mut times = Vec::new();
    let mut errors = Vec::new();
    for t in threads {
        let (tm, er) = t.join().expect("a client thread");
        times.extend(tm);
        errors.extend(er);
    }
    let wall = started.elapsed();
    let (rss_end, rss_peak) = rss_kib(pid);
    // Still serving afterwards.
    let after = Client::connect(addr)
        .and_then(|mut c| c.send("GET", "/", b""))
        .map(|(status, _)| status);
    let _ = child.kill();
    let _ = child.wait();

    times.sort();
    println!(
        "{clients} clients × {:.0} s, 800×600 PNG, Phong/Phong: {} answers ({:.1}/s), {} errors",
        wall.as_secs_f64(),
        times.len(),
        times.len() as f64 / wall.as_secs_f64(),
        errors.len()
    );
    println!(
        "latency: p50 {:.1} ms, p99 {:.1} ms, max {:.1} ms",
        quantile(&times, 0.5).as_secs_f64() * 1e3,
        quantile(&times, 0.99).as_secs_f64() * 1e3,
        times.last().copied().unwrap_or_default().as_secs_f64() * 1e3
    );
    println!(
        "server RSS: {:.1} MiB at start, {:.1} MiB after one picture, {:.1} MiB after the soak (peak {:.1} MiB)",
        rss_start as f64 / 1024.0,
        rss_warm as f64 / 1024.0,
        rss_end as f64 / 1024.0,
        rss_peak as f64 / 1024.0
    );
    println!(
        "afterwards: {}",
        match &after {
            Ok(status) => format!("GET / answered {status}"),
            Err(e) => format!("GET / failed: {e}"),
        }
    );
    for e in errors.iter().take(10) {
        println!("error: {e}");
    }
    if !errors.is_empty() || !matches!(after, Ok(200)) {
        std::process::exit(1);
    }
}
