//! `lab::Responder` answers as the server does: for the same requests, a
//! server on an ephemeral port and a responder give the same status, content
//! type, picture headers and body (the fuzz targets in `fuzz/` rely on it).

use std::collections::HashMap;
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::Duration;

use lightlab::compare::CompareBy;
use lightlab::lab::{self, Responder};
use lightlab::scene::LightingModel;
use lightlab::Scene;
use serde_json::json;

/// Status, headers (names in lower case) and body of one HTTP answer.
struct HttpAnswer {
    status: u16,
    headers: HashMap<String, String>,
    body: Vec<u8>,
}

/// One request on its own connection, read to the end.
fn http(addr: SocketAddr, method: &str, path: &str, body: &[u8]) -> HttpAnswer {
    let mut s = TcpStream::connect(addr).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    s.write_all(body).unwrap();
    let mut all = Vec::new();
    s.read_to_end(&mut all).expect("the answer");
    let split = all
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a head");
    let head = String::from_utf8(all[..split].to_vec()).expect("a text head");
    let mut lines = head.split("\r\n");
    let status = lines
        .next()
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|s| s.parse().ok())
        .expect("a status");
    let headers = lines
        .map(|l| {
            let (k, v) = l.split_once(':').expect("a header");
            (k.trim().to_ascii_lowercase(), v.trim().to_string())
        })
        .collect();
    HttpAnswer {
        status,
        headers,
        body: all[split + 4..].to_vec(),
    }
}

#[test]
fn a_responder_answers_as_the_server_does() {
    let scene = Scene::default();
    let server = lab::start("127.0.0.1:0", &scene).expect("a server");
    let addr = server.local_addr();
    let mut responder = Responder::new(&scene);

    let small = json!({
        "Width": 4, "Height": 3, "Depth": 4,
        "LightingModel": "Phong", "ShadingModel": "Flat",
        "Object": {"type": "cube", "position": [2, 1, 2], "size": 0.5},
    });
    let requests: Vec<(&str, &str, Vec<u8>)> =
        vec![
        ("GET", "/api/scene", Vec::new()),
        ("GET", "/app.js", Vec::new()),
        (
            "POST",
            "/api/render",
            json!({"scene": small, "width": 12, "height": 8}).to_string().into_bytes(),
        ),
        (
            "POST",
            "/api/render",
            json!({"scene": small, "width": 6, "height": 4, "compare": "both", "format": "png"})
                .to_string()
                .into_bytes(),
        ),
        (
            "POST",
            "/api/explain",
            json!({"scene": small, "width": 12, "height": 8, "x": 6, "y": 4})
                .to_string()
                .into_bytes(),
        ),
        (
            "POST",
            "/api/check",
            json!({"text": "{\"Object\": {\"type\": \"cube\"}}"}).to_string().into_bytes(),
        ),
        ("POST", "/api/check", b"{\"text\": 1}".to_vec()),
        ("POST", "/api/render", b"not json".to_vec()),
        ("POST", "/api/render", json!({"scene": {"Width": -1}}).to_string().into_bytes()),
        ("GET", "/api/render", Vec::new()),
        ("GET", "/nowhere", Vec::new()),
    ];
    for (method, path, body) in &requests {
        let want = http(addr, method, path, body);
        let got = responder.respond(method, path, body);
        let what = format!("{method} {path} {}", String::from_utf8_lossy(body));
        assert_eq!(got.status, want.status, "{what}");
        assert_eq!(
            Some(got.content_type),
            want.headers.get("content-type").map(String::as_str),
            "{what}"
        );
        for (name, value) in &got.headers {
            if *name != "Server-Timing" {
                assert_eq!(
                    want.headers.get(&name.to_ascii_lowercase()),
                    Some(value),
                    "{what}: header {name}"
                );
            }
        }
        assert_eq!(got.body, want.body, "{what}: the body");
    }
    server.stop();
}

#[test]
fn a_responder_draws_pictures_of_the_asked_size() {
    let mut responder = Responder::new(&Scene::default());
    let body = json!({"scene": {}, "width": 10, "height": 7, "compare": "lighting"});
    let answer = responder.respond("POST", "/api/render", body.to_string().as_bytes());
    assert_eq!(answer.status, 200);
    assert_eq!(answer.content_type, "application/octet-stream");
    // The lighting grid of 10×7 panels, 4 bytes a pixel.
    let (columns, rows) = CompareBy::Lighting.grid();
    assert_eq!(answer.body.len(), (10 * columns * 7 * rows * 4) as usize);
    let header = |n: &str| {
        answer
            .headers
            .iter()
            .find(|(k, _)| *k == n)
            .map(|(_, v)| v.clone())
    };
    assert_eq!(header("X-Width"), Some((10 * columns).to_string()));
    assert_eq!(
        header("X-Panels").map(|p| p.split(',').count()),
        Some(LightingModel::COUNT)
    );
}
