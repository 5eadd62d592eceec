//! The lab's HTTP interface, tested over real connections to a server on an
//! ephemeral port: the page is served, pictures have the asked size and
//! change with the model, explain and check answer with the documented JSON,
//! bad requests get 4xx with structured problems and the server goes on
//! serving, and concurrent clients each get their own scene's picture.
//! HTTP as clients send it (keep-alive, chunked bodies, `Expect:
//! 100-continue`), requests addressed to other hosts or sent by other
//! sites refused, and neither a flood of half-sent requests nor random
//! bytes keep the server from serving.

mod common;

use std::collections::HashMap;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::Duration;

use lightlab::lab::{self, LabHandle};
use lightlab::scene::LightingModel;
use lightlab::Scene;
use serde_json::{json, Value};

use common::{decode_png, root, run, Scratch, BIN};

// ------------------------------------------------------------- a client

/// An HTTP answer.
struct Answer {
    status: u16,
    headers: HashMap<String, String>,
    body: Vec<u8>,
}

impl Answer {
    fn header(&self, name: &str) -> &str {
        self.headers
            .get(&name.to_ascii_lowercase())
            .map(String::as_str)
            .unwrap_or("")
    }
    fn json(&self) -> Value {
        serde_json::from_slice(&self.body).unwrap_or_else(|e| {
            panic!(
                "not JSON ({e}): {}",
                String::from_utf8_lossy(&self.body[..self.body.len().min(300)])
            )
        })
    }
    /// `(code, field)` of every problem in a `{"problems": [...]}` body.
    fn problems(&self) -> Vec<(String, String)> {
        let v = self.json();
        let list = v["problems"].as_array().expect("a problems array").clone();
        list.iter()
            .map(|p| {
                (
                    p["code"].as_str().expect("a code").to_string(),
                    p["field"].as_str().unwrap_or("").to_string(),
                )
            })
            .collect()
    }
    fn codes(&self) -> Vec<String> {
        self.problems().into_iter().map(|(c, _)| c).collect()
    }
}

/// Reads one answer (head and `Content-Length` body) from `reader`.
fn read_answer(reader: &mut impl BufRead) -> Answer {
    let mut line = String::new();
    reader.read_line(&mut line).expect("status line");
    let status: u16 = line
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("bad status line {line:?}"));
    let mut headers = HashMap::new();
    loop {
        line.clear();
        reader.read_line(&mut line).expect("header line");
        let l = line.trim_end();
        if l.is_empty() {
            break;
        }
        let (k, v) = l.split_once(':').expect("a header");
        headers.insert(k.trim().to_ascii_lowercase(), v.trim().to_string());
    }
    let len: usize = headers
        .get("content-length")
        .map(|v| v.parse().expect("a number"))
        .expect("every answer has a Content-Length");
    let mut body = vec![0; len];
    reader.read_exact(&mut body).expect("the body");
    Answer {
        status,
        headers,
        body,
    }
}

fn connect(addr: SocketAddr) -> TcpStream {
    let s = TcpStream::connect(addr).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
    s
}

/// One request on a new connection.
fn request(addr: SocketAddr, method: &str, path: &str, body: &[u8]) -> Answer {
    let mut s = connect(addr);
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    s.write_all(body).unwrap();
    read_answer(&mut BufReader::new(s))
}

fn get(addr: SocketAddr, path: &str) -> Answer {
    request(addr, "GET", path, b"")
}

fn post(addr: SocketAddr, path: &str, body: &Value) -> Answer {
    request(addr, "POST", path, body.to_string().as_bytes())
}

fn server() -> LabHandle {
    lab::start("127.0.0.1:0", &Scene::default()).expect("the lab starts on an ephemeral port")
}

/// The default scene as the page holds it (scene-file JSON).
fn default_scene(addr: SocketAddr) -> Value {
    let a = get(addr, "/api/scene");
    assert_eq!(a.status, 200);
    a.json()
}

/// An RGBA picture as RGB triples.
fn rgb_of(rgba: &[u8]) -> Vec<[u8; 3]> {
    rgba.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect()
}

fn render_rgba(addr: SocketAddr, req: &Value) -> (u32, u32, Vec<[u8; 3]>) {
    let a = post(addr, "/api/render", req);
    assert_eq!(
        a.status,
        200,
        "render refused: {}",
        String::from_utf8_lossy(&a.body)
    );
    assert_eq!(a.header("content-type"), "application/octet-stream");
    let w: u32 = a.header("x-width").parse().unwrap();
    let h: u32 = a.header("x-height").parse().unwrap();
    assert_eq!(a.body.len(), (w * h * 4) as usize);
    assert!(
        a.body.chunks_exact(4).all(|p| p[3] == 255),
        "every pixel is opaque"
    );
    (w, h, rgb_of(&a.body))
}

// ------------------------------------------------------------------ tests

#[test]
fn page_script_and_style_are_served() {
    let lab = server();
    let addr = lab.local_addr();
    let page = get(addr, "/");
    assert_eq!(page.status, 200);
    assert!(page.header("content-type").starts_with("text/html"));
    let html = String::from_utf8(page.body).unwrap();
    for needle in [
        "<canvas",
        "/app.js",
        "/style.css",
        "id=\"lighting\"",
        "id=\"compare\"",
    ] {
        assert!(html.contains(needle), "the page has {needle}");
    }
    assert!(
        html.contains("<script type=\"module\" src=\"/app.js\">"),
        "the page's script is an ES module"
    );
    // Every script of the page is served, as JavaScript (a module served
    // otherwise is refused by the browser), and every module one imports
    // is served too.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lab/assets");
    let mut scripts = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name.ends_with(".js") {
            scripts.push(name);
        }
    }
    assert!(scripts.len() > 3, "{scripts:?}");
    let mut all_text = String::new();
    for name in &scripts {
        let js = get(addr, &format!("/{name}"));
        assert_eq!(js.status, 200, "/{name}");
        assert_eq!(
            js.header("content-type"),
            "text/javascript; charset=utf-8",
            "/{name}"
        );
        let text = String::from_utf8(js.body).unwrap();
        assert_eq!(
            text,
            std::fs::read_to_string(dir.join(name)).unwrap(),
            "/{name} as written"
        );
        let imports = text
            .match_indices(" from './")
            .chain(text.match_indices("import './"));
        for (i, m) in imports {
            let rest = &text[i + m.len()..];
            let imported = &rest[..rest.find('\'').unwrap()];
            assert!(
                scripts.iter().any(|s| s == imported),
                "{name} imports {imported}"
            );
        }
        all_text.push_str(&text);
    }
    assert!(all_text.contains("/api/render"));
    assert!(
        !all_text.contains("window.__lab."),
        "the modules import one another, not a global"
    );
    let css = get(addr, "/style.css");
    assert_eq!(css.status, 200);
    assert!(css.header("content-type").starts_with("text/css"));
    assert!(css.body.len() > 100, "the style is not empty");
    // The page needs nothing from elsewhere: no absolute URLs.
    assert!(!html.contains("http://") && !html.contains("https://"));
}

#[test]
fn the_starting_scene_is_the_one_served() {
    let mut scene = Scene::default();
    scene.objects[0].shape = lightlab::scene::Shape::Torus;
    let lab = lab::start("127.0.0.1:0", &scene).unwrap();
    let served = get(lab.local_addr(), "/api/scene");
    assert_eq!(served.status, 200);
    let text = String::from_utf8(served.body).unwrap();
    assert_eq!(Scene::from_json_str(&text).unwrap(), scene);
}

#[test]
fn render_has_the_asked_size_and_changes_with_the_lighting_model() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);

    // The default size is 800×600 (docs/MODELS.md#camera).
    let (w, h, _) = render_rgba(addr, &json!({ "scene": scene }));
    assert_eq!((w, h), (800, 600));

    let (w, h, lambert) = render_rgba(
        addr,
        &json!({ "scene": scene, "width": 160, "height": 120, "lighting": "Lambert" }),
    );
    assert_eq!((w, h), (160, 120));
    let (_, _, phong) = render_rgba(
        addr,
        &json!({ "scene": scene, "width": 160, "height": 120, "lighting": "Phong" }),
    );
    assert_ne!(
        lambert, phong,
        "the picture changes with the lighting model"
    );
    // docs/MODELS.md#lighting-models with the default material (kd = 1): Phong adds an ambient and a
    // specular term to Lambert's diffuse, so no pixel gets darker and the
    // picture as a whole gets brighter.
    let sum = |img: &[[u8; 3]]| -> u64 { img.iter().flatten().map(|&c| u64::from(c)).sum() };
    for (i, (l, p)) in lambert.iter().zip(&phong).enumerate() {
        for c in 0..3 {
            assert!(
                u16::from(p[c]) + 1 >= u16::from(l[c]),
                "pixel {i}: Phong {p:?} darker than Lambert {l:?}"
            );
        }
    }
    assert!(sum(&phong) > sum(&lambert));

    // The same scene with the model set in the scene itself, not as an
    // override, gives the same picture.
    let mut as_phong = scene.clone();
    as_phong["LightingModel"] = json!("Phong");
    let (_, _, phong2) = render_rgba(
        addr,
        &json!({ "scene": as_phong, "width": 160, "height": 120 }),
    );
    assert_eq!(phong, phong2);
}

#[test]
fn png_and_rgba_carry_the_same_pixels() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let (_, _, raw) = render_rgba(
        addr,
        &json!({ "scene": scene, "width": 200, "height": 150 }),
    );
    let a = post(
        addr,
        "/api/render",
        &json!({ "scene": scene, "width": 200, "height": 150, "format": "png" }),
    );
    assert_eq!(a.status, 200);
    assert_eq!(a.header("content-type"), "image/png");
    let (w, h, rgb) = decode_png(&a.body);
    assert_eq!((w, h), (200, 150));
    let decoded: Vec<[u8; 3]> = rgb.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    assert_eq!(decoded, raw);
}

#[test]
fn compare_gives_one_labelled_panel_per_model_each_equal_to_its_own_render() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let (pw, ph) = (120u32, 90u32);
    // Every lighting model, at most four a row.
    let every: Vec<String> = LightingModel::ALL
        .iter()
        .map(|m| format!("{}/gouraud", m.name()))
        .collect();
    let n = LightingModel::COUNT as u32;
    let channels: Vec<String> = lightlab::render::Channel::ALL
        .iter()
        .map(|c| format!("lambert/gouraud/{}", c.name()))
        .collect();
    let cases = [
        (
            "lighting",
            4u32,
            n.div_ceil(4),
            every.iter().map(String::as_str).collect(),
        ),
        (
            "shading",
            3,
            1,
            vec!["lambert/flat", "lambert/gouraud", "lambert/phong"],
        ),
        (
            "channel",
            4,
            channels.len().div_ceil(4) as u32,
            channels.iter().map(String::as_str).collect(),
        ),
    ];
    for (by, cols, rows, panels) in cases {
        let a = post(
            addr,
            "/api/render",
            &json!({ "scene": scene, "width": pw, "height": ph, "compare": by }),
        );
        assert_eq!(a.status, 200);
        assert_eq!(a.header("x-columns"), cols.to_string());
        assert_eq!(a.header("x-rows"), rows.to_string());
        assert_eq!(a.header("x-panel-width"), pw.to_string());
        let names: Vec<String> = a
            .header("x-panels")
            .split(',')
            .map(str::to_lowercase)
            .collect();
        assert_eq!(names, panels, "the panels of compare={by}");
        let (w, h) = (pw * cols, ph * rows);
        assert_eq!(a.body.len(), (w * h * 4) as usize);
        let sheet = rgb_of(&a.body);
        for (i, name) in panels.iter().enumerate() {
            let parts: Vec<&str> = name.split('/').collect();
            let (l, s) = (parts[0], parts[1]);
            let channel = parts.get(2).copied().unwrap_or("final");
            let (_, _, alone) = render_rgba(
                addr,
                &json!({ "scene": scene, "width": pw, "height": ph, "lighting": l, "shading": s, "channel": channel }),
            );
            let (col, row) = (i as u32 % cols, i as u32 / cols);
            for y in 0..ph {
                for x in 0..pw {
                    let got = sheet[((row * ph + y) * w + col * pw + x) as usize];
                    assert_eq!(
                        got,
                        alone[(y * pw + x) as usize],
                        "{by} panel {name} at ({x}, {y})"
                    );
                }
            }
        }
    }
}

#[test]
fn explain_answers_with_the_final_colour_of_the_rendered_pixel() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let (w, h) = (160u32, 120u32);
    let (_, _, img) = render_rgba(
        addr,
        &json!({ "scene": scene, "width": w, "height": h, "lighting": "Blinn-Phong" }),
    );
    // The image centre is the sphere's centre (the default observer looks
    // at it, docs/SCENE_FORMAT.md#the-default-scene), and a corner is the room.
    for (x, y) in [(w / 2, h / 2), (3, 3), (w - 1, h - 1)] {
        let a = post(
            addr,
            "/api/explain",
            &json!({ "scene": scene, "width": w, "height": h, "x": x, "y": y, "lighting": "Blinn-Phong" }),
        );
        assert_eq!(
            a.status,
            200,
            "explain refused: {}",
            String::from_utf8_lossy(&a.body)
        );
        assert_eq!(a.header("content-type"), "application/json");
        let v = a.json();
        let fin: Vec<u8> = v["final"]
            .as_array()
            .expect("a final colour")
            .iter()
            .map(|c| c.as_u64().unwrap() as u8)
            .collect();
        assert_eq!(
            fin,
            img[(y * w + x) as usize].to_vec(),
            "final colour at ({x}, {y})"
        );
    }
    // A pixel outside the picture is refused.
    let a = post(
        addr,
        "/api/explain",
        &json!({ "scene": scene, "width": w, "height": h, "x": w, "y": 0 }),
    );
    assert_eq!(a.status, 422);
    assert!(a.problems().iter().any(|(_, f)| f == "x"));
}

/// `(code, field)` of each problem `lightlab check` prints for `path`.
fn cli_check(path: &std::path::Path) -> Vec<(String, String)> {
    let out = run(root(), &["check", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    String::from_utf8_lossy(&out.stderr)
        .lines()
        .filter(|l| l.starts_with(|c: char| c.is_ascii_uppercase()))
        .map(|l| {
            let mut words = l.split_whitespace();
            let code = words.next().unwrap().to_string();
            let _file = words.next();
            let field = words.next().unwrap_or("").trim_end_matches(':').to_string();
            (code, field)
        })
        .collect()
}

#[test]
fn check_reports_the_same_codes_and_fields_as_the_command() {
    let lab = server();
    let addr = lab.local_addr();
    let text = r#"{ "Height": 10, "Width": 10, "Depth": 10, "LightingModel": "Phong", "ShadingModel": "Flat",
  "Object": [{ "type": "sphere", "ka": 2, "base_colour": [300, 0, 0] }],
  // a comment, as scene files may have
  "LightSource": [{ "type": "lazer" }], }"#;
    let a = post(
        addr,
        "/api/check",
        &json!({ "text": text, "file": "bad.json" }),
    );
    assert_eq!(a.status, 422);
    let v = a.json();
    assert_eq!(v["ok"], json!(false));
    assert!(
        v.get("missing").is_none(),
        "defaults would not help this file"
    );
    let got = a.problems();
    for want in [
        ("COEFFICIENT_TOO_HIGH", "Object[0].ka"),
        ("INVALID_R", "Object[0].base_colour"),
        ("INVALID_LIGHT_TYPE", "LightSource[0].type"),
    ] {
        assert!(
            got.contains(&(want.0.to_string(), want.1.to_string())),
            "{want:?} in {got:?}"
        );
    }
    assert!(v["problems"]
        .as_array()
        .unwrap()
        .iter()
        .all(|p| p["file"] == json!("bad.json") && p["line"].is_u64()));

    let dir = Scratch::new("lab-check");
    let path = dir.join("bad.json");
    std::fs::write(&path, text).unwrap();
    let mut cli = cli_check(&path);
    let mut lab_problems = got.clone();
    cli.sort();
    lab_problems.sort();
    assert_eq!(lab_problems, cli, "the lab and `lightlab check` agree");
}

#[test]
fn check_asks_about_a_missing_size_or_model_and_applies_the_defaults() {
    let lab = server();
    let addr = lab.local_addr();
    let text = r#"{ "Object": { "type": "cube" } }"#;
    let a = post(
        addr,
        "/api/check",
        &json!({ "text": text, "file": "m.json" }),
    );
    assert_eq!(a.status, 422);
    let v = a.json();
    let missing: Vec<&str> = v["missing"]
        .as_array()
        .expect("the keys to ask about")
        .iter()
        .map(|k| k.as_str().unwrap())
        .collect();
    let mut sorted = missing.clone();
    sorted.sort();
    assert_eq!(
        sorted,
        ["Depth", "Height", "LightingModel", "ShadingModel", "Width"]
    );
    let defaults: HashMap<&str, &str> = v["defaults"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| (d["key"].as_str().unwrap(), d["default"].as_str().unwrap()))
        .collect();
    // docs/SCENE_FORMAT.md defaults.
    assert_eq!(defaults["Width"], "10");
    assert_eq!(defaults["LightingModel"], "Lambert");
    assert_eq!(defaults["ShadingModel"], "Gouraud");
    assert!(a.codes().iter().all(|c| c == "MISSING_FIELD"));

    let a = post(
        addr,
        "/api/check",
        &json!({ "text": text, "file": "m.json", "defaults": true }),
    );
    assert_eq!(a.status, 200);
    let v = a.json();
    assert_eq!(v["ok"], json!(true));
    let scene = Scene::from_json_str(&v["scene"].to_string()).unwrap();
    assert_eq!((scene.width, scene.height, scene.depth), (10.0, 10.0, 10.0));
    assert_eq!(scene.objects[0].shape, lightlab::scene::Shape::Cube);

    // A missing size together with another problem: nothing to ask.
    let a = post(
        addr,
        "/api/check",
        &json!({ "text": r#"{ "Object": { "type": "cube", "ks": -1 } }"# }),
    );
    assert_eq!(a.status, 422);
    assert!(a.json().get("missing").is_none());
    assert!(a.codes().contains(&"COEFFICIENT_TOO_LOW".to_string()));
}

#[test]
fn bad_requests_get_4xx_with_problems_and_the_server_goes_on() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);

    // Malformed JSON.
    let a = request(addr, "POST", "/api/render", b"{\"scene\": {");
    assert_eq!(a.status, 400);
    assert_eq!(a.codes(), ["PARSE_ERROR"]);
    let a = request(addr, "POST", "/api/render", b"");
    assert_eq!(a.status, 400);
    // A request field of the wrong type, unknown, or missing.
    let a = post(addr, "/api/render", &json!({ "scene": scene, "width": -5 }));
    assert_eq!(a.status, 400);
    assert_eq!(a.codes(), ["TYPE_MISMATCH"]);
    let a = post(addr, "/api/render", &json!({ "scene": scene, "widht": 5 }));
    assert_eq!(a.status, 400);
    assert_eq!(a.problems(), [("UNKNOWN_FIELD".into(), "widht".into())]);
    let a = post(addr, "/api/render", &json!({ "width": 5 }));
    assert_eq!(a.problems(), [("MISSING_FIELD".into(), "scene".into())]);
    // Out-of-range scene values: the scene's problems.
    let mut bad = scene.clone();
    bad["Object"][0]["ks"] = json!(5);
    bad["Height"] = json!(1000);
    let a = post(addr, "/api/render", &json!({ "scene": bad }));
    assert_eq!(a.status, 422);
    let got = a.problems();
    assert!(got.contains(&("COEFFICIENT_TOO_HIGH".into(), "Object[0].ks".into())));
    assert!(got.contains(&("HEIGHT_TOO_LARGE".into(), "Height".into())));
    // Unknown model names.
    let a = post(
        addr,
        "/api/render",
        &json!({ "scene": scene, "lighting": "tooon" }),
    );
    assert_eq!(a.status, 422);
    assert_eq!(a.codes(), ["INVALID_LIGHTING_MODEL"]);
    // Huge sizes: over docs/MODELS.md#camera's limit, over the lab's, and a whole compare
    // grid over the lab's.
    for req in [
        json!({ "scene": scene, "width": 100000, "height": 600 }),
        json!({ "scene": scene, "width": 5000, "height": 5000 }),
        json!({ "scene": scene, "width": 4000, "height": 4000, "compare": "lighting" }),
        json!({ "scene": scene, "width": 1u64 << 40, "height": 1u64 << 40 }),
    ] {
        let a = post(addr, "/api/render", &req);
        assert_eq!(a.status, 422, "{req}");
        assert_eq!(a.codes(), ["IMAGE_TOO_LARGE"]);
    }
    let a = post(
        addr,
        "/api/explain",
        &json!({ "scene": scene, "width": 9000, "height": 10, "x": 0, "y": 0 }),
    );
    assert_eq!(a.status, 422);
    assert_eq!(a.codes(), ["IMAGE_TOO_LARGE"]);
    // Too many triangles in all: 64 spheres at their finest.
    let mut heavy = scene.clone();
    heavy["Object"] = json!((0..64)
        .map(|i| json!({ "type": "sphere", "size": 0.3, "detail": 1400,
            "position": [1 + i % 8, 1.5, 1 + i / 8] }))
        .collect::<Vec<_>>());
    let a = post(addr, "/api/render", &json!({ "scene": heavy }));
    assert_eq!(a.status, 422);
    assert_eq!(a.problems(), [("INVALID_MESH".into(), "Object".into())]);
    // Nesting deep enough to overflow a naive recursive parser.
    let deep = format!(
        "{{\"scene\": {}{}}}",
        "[".repeat(100_000),
        "]".repeat(100_000)
    );
    let a = request(addr, "POST", "/api/render", deep.as_bytes());
    assert!(a.status == 400 || a.status == 422, "{}", a.status);
    // A scene that is an array is not a scene document at all.
    let codes = a.codes();
    assert!(
        codes == ["PARSE_ERROR"] || codes == ["INVALID_FILE_TYPE"],
        "{codes:?}"
    );
    // Unknown path, wrong method.
    let a = get(addr, "/secret/../../etc/passwd");
    assert_eq!(a.status, 404);
    assert_eq!(a.problems(), [("NOT_FOUND".into(), "path".into())]);
    let a = get(addr, "/api/render");
    assert_eq!(a.status, 405);
    assert_eq!(a.header("allow"), "POST");
    assert_eq!(
        a.problems(),
        [("METHOD_NOT_ALLOWED".into(), "method".into())]
    );
    // An oversized body, sent in full.
    let big = vec![b' '; lab::MAX_BODY + 1];
    let a = request(addr, "POST", "/api/check", &big);
    assert_eq!(a.status, 413);
    assert_eq!(a.problems(), [("BODY_TOO_LARGE".into(), "body".into())]);
    // An absurd Content-Length with no body behind it.
    let mut s = connect(addr);
    s.write_all(
        format!(
            "POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: 999999999999999\r\n\r\n"
        )
        .as_bytes(),
    )
    .unwrap();
    let a = read_answer(&mut BufReader::new(s));
    assert_eq!(a.status, 413);
    assert_eq!(a.problems(), [("BODY_TOO_LARGE".into(), "body".into())]);
    // A malformed request head, and an oversized one: the same JSON
    // problems as every other refusal, naming the request head.
    let head_refused = |a: Answer, status: u16, code: &str| {
        assert_eq!(a.status, status);
        assert_eq!(a.header("Content-Type"), "application/json");
        assert_eq!(a.problems(), [(code.into(), "request head".into())]);
        let rule = a.json()["problems"][0]["rule"]
            .as_str()
            .unwrap()
            .to_string();
        assert!(!rule.is_empty());
        rule
    };
    let mut s = connect(addr);
    s.write_all(b"\x01\x02 nonsense\r\n\r\n").unwrap();
    let rule = head_refused(read_answer(&mut BufReader::new(s)), 400, "PARSE_ERROR");
    assert!(rule.contains("HTTP/1.1"), "{rule}");
    let mut s = connect(addr);
    let long = format!(
        "GET / HTTP/1.1\r\nX-Long: {}\r\n\r\n",
        "a".repeat(lab::MAX_HEAD + 10)
    );
    let _ = s.write_all(long.as_bytes());
    let rule = head_refused(read_answer(&mut BufReader::new(s)), 431, "HEAD_TOO_LARGE");
    assert!(rule.contains(&lab::MAX_HEAD.to_string()), "{rule}");
    let mut s = connect(addr);
    let many: String = (0..=lab::MAX_HEADERS)
        .map(|i| format!("X-H{i}: {i}\r\n"))
        .collect();
    let _ = s.write_all(format!("GET / HTTP/1.1\r\nHost: {addr}\r\n{many}\r\n").as_bytes());
    let rule = head_refused(read_answer(&mut BufReader::new(s)), 431, "HEAD_TOO_LARGE");
    assert!(rule.contains(&lab::MAX_HEADERS.to_string()), "{rule}");
    // After answers on a connection kept alive, a malformed head is still
    // told apart from them.
    let mut s = connect(addr);
    let req = format!(
        "GET /api/scene HTTP/1.1\r\nHost: {addr}\r\n\r\nHEAD / HTTP/1.1\r\nHost: {addr}\r\n\r\n"
    );
    s.write_all(req.as_bytes()).unwrap();
    s.write_all(b"GET / HTTP/1.1\r\nBad Header\r\n\r\n")
        .unwrap();
    let mut r = BufReader::new(s);
    assert_eq!(read_answer(&mut r).json(), default_scene(addr));
    let mut line = String::new();
    while line != "\r\n" {
        line.clear();
        r.read_line(&mut line).unwrap();
    }
    head_refused(read_answer(&mut r), 400, "PARSE_ERROR");

    // Still serving, pictures included.
    assert_eq!(get(addr, "/").status, 200);
    let (w, h, _) = render_rgba(addr, &json!({ "scene": scene, "width": 64, "height": 48 }));
    assert_eq!((w, h), (64, 48));
}

#[test]
fn one_connection_serves_many_requests() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let body = json!({ "scene": scene, "width": 80, "height": 60 }).to_string();
    let mut s = connect(addr);
    let mut reader = BufReader::new(s.try_clone().unwrap());
    for i in 0..5 {
        let head = format!(
            "POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\n\r\n",
            body.len()
        );
        s.write_all(head.as_bytes()).unwrap();
        s.write_all(body.as_bytes()).unwrap();
        let a = read_answer(&mut reader);
        assert_eq!(a.status, 200, "request {i}");
        assert_eq!(a.body.len(), 80 * 60 * 4);
        // HTTP/1.1 keeps the connection open unless told otherwise.
        assert_ne!(a.header("connection"), "close");
    }
}

#[test]
fn concurrent_clients_with_different_scenes_get_their_own_pictures() {
    let lab = server();
    let addr = lab.local_addr();
    let base = default_scene(addr);
    let (w, h) = (120u32, 90u32);
    // A red sphere and a blue cube: each client's own colour and shape.
    let mut red = base.clone();
    red["Object"][0]["base_colour"] = json!([255, 0, 0]);
    let mut blue = base.clone();
    blue["Object"][0]["base_colour"] = json!([0, 0, 255]);
    blue["Object"][0]["type"] = json!("cube");
    blue["Object"][0]["size"] = json!(1.2);
    blue["Object"][0]["position"] = json!([5, 1.2, 5]);
    let scenes = [red, blue];
    let refs: Vec<Vec<[u8; 3]>> = scenes
        .iter()
        .map(|s| render_rgba(addr, &json!({ "scene": s, "width": w, "height": h })).2)
        .collect();
    assert_ne!(refs[0], refs[1]);
    // The image centre shows the object (docs/SCENE_FORMAT.md#the-default-scene's observer looks at it):
    // white light on a red or blue base gives only that channel.
    let centre = ((h / 2) * w + w / 2) as usize;
    assert!(refs[0][centre][0] > 0 && refs[0][centre][1] == 0 && refs[0][centre][2] == 0);
    assert!(refs[1][centre][2] > 0 && refs[1][centre][0] == 0 && refs[1][centre][1] == 0);

    let threads: Vec<_> = (0..4)
        .map(|t| {
            let scene = scenes[t % 2].clone();
            let want = refs[t % 2].clone();
            std::thread::spawn(move || {
                for i in 0..6 {
                    let (_, _, got) =
                        render_rgba(addr, &json!({ "scene": scene, "width": w, "height": h }));
                    assert!(got == want, "client {t}, picture {i} is its own scene's");
                }
            })
        })
        .collect();
    for t in threads {
        t.join().expect("a client failed");
    }
}

#[test]
fn serve_prints_the_address_and_serves_the_page() {
    let mut child = std::process::Command::new(BIN)
        .args(["serve", "--port", "0", "--host", "127.0.0.1"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let url = line
        .split_whitespace()
        .find(|w| w.starts_with("http://127.0.0.1:"))
        .map(str::to_string);
    let result = url.as_deref().map(|u| {
        let hostport = u
            .trim_start_matches("http://")
            .trim_end_matches('/')
            .to_string();
        get(hostport.parse().unwrap(), "/").status
    });
    let _ = child.kill();
    let _ = child.wait();
    assert_eq!(
        result,
        Some(200),
        "serve printed {line:?} and served the page"
    );
}

#[test]
fn serve_refuses_an_invalid_scene_file_like_check() {
    let dir = Scratch::new("lab-serve");
    std::fs::write(dir.join("bad.json"), r#"{ "Object": { "type": "blob" } }"#).unwrap();
    let out = run(&dir, &["serve", "--port", "0", "bad.json"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("INVALID_SHAPE"), "{err}");
}

#[test]
fn every_change_shows_even_when_the_renderer_is_reused() {
    // One client, one connection after another: the server reuses its
    // renderers, and each picture must still be that of the scene sent.
    let lab = server();
    let addr = lab.local_addr();
    let base = default_scene(addr);
    let (w, h) = (160u32, 120u32);
    let mut previous: Option<Vec<[u8; 3]>> = None;
    type Edit = Box<dyn Fn(&mut Value)>;
    let mut edits: Vec<Edit> = vec![
        Box::new(|s| s["LightingModel"] = json!("Phong")),
        Box::new(|s| s["Object"][0]["ks"] = json!(0.9)),
        Box::new(|s| s["Object"][0]["alpha"] = json!(100)),
        Box::new(|s| s["Object"][0]["base_colour"] = json!([255, 0, 0])),
        Box::new(|s| s["Object"][0]["kd"] = json!(0.5)),
        Box::new(|s| s["LightSource"][0]["position"] = json!([2, 8, 8])),
        Box::new(|s| s["ShadingModel"] = json!("Flat")),
        Box::new(|s| s["Object"][0]["detail"] = json!(12)),
    ];
    let mut scene = base.clone();
    for (i, edit) in edits.drain(..).enumerate() {
        edit(&mut scene);
        let (_, _, got) = render_rgba(addr, &json!({ "scene": scene, "width": w, "height": h }));
        let parsed = Scene::from_json_str(&scene.to_string()).unwrap();
        let fresh = lightlab::render(&parsed, &lightlab::RenderOptions::sized(w, h)).unwrap();
        let want: Vec<[u8; 3]> = fresh
            .data
            .chunks_exact(3)
            .map(|p| [p[0], p[1], p[2]])
            .collect();
        assert!(got == want, "edit {i}: the picture is the scene sent");
        if let Some(prev) = &previous {
            assert!(prev != &got, "edit {i} changed the picture");
        }
        previous = Some(got);
    }
    // docs/MODELS.md#lighting-models: more ks, more specular light, never less.
    let mut low = base.clone();
    low["LightingModel"] = json!("Phong");
    low["Object"][0]["ks"] = json!(0.1);
    let mut high = low.clone();
    high["Object"][0]["ks"] = json!(0.9);
    let (_, _, a) = render_rgba(addr, &json!({ "scene": low, "width": w, "height": h }));
    let (_, _, b) = render_rgba(addr, &json!({ "scene": high, "width": w, "height": h }));
    assert!(a.iter().zip(&b).all(|(x, y)| (0..3).all(|c| y[c] >= x[c])));
    assert!(a != b);
}

// ------------------------------------------------------- HTTP hardening

/// Reads the rest of `s` until the server closes it (or `limit` bytes).
fn read_to_close(s: &mut TcpStream, limit: usize) -> std::io::Result<Vec<u8>> {
    let mut all = Vec::new();
    let mut chunk = [0u8; 8192];
    while all.len() < limit {
        match s.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => all.extend_from_slice(&chunk[..n]),
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionReset => break,
            Err(e) => return Err(e),
        }
    }
    Ok(all)
}

/// `body` in HTTP chunked encoding, cut into pieces of `piece` bytes.
fn chunked(body: &[u8], piece: usize) -> Vec<u8> {
    let mut out = Vec::new();
    for part in body.chunks(piece) {
        out.extend_from_slice(format!("{:x}\r\n", part.len()).as_bytes());
        out.extend_from_slice(part);
        out.extend_from_slice(b"\r\n");
    }
    out.extend_from_slice(b"0\r\n\r\n");
    out
}

/// A small deterministic generator for the random-bytes test.
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> usize {
        (self.next() % n) as usize
    }
    fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next() as u8).collect()
    }
}

#[test]
fn a_chunked_render_request_gets_the_same_picture() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let req = json!({ "scene": scene, "width": 96, "height": 72, "lighting": "Phong" });
    let (_, _, want) = render_rgba(addr, &req);
    let body = req.to_string();
    let mut s = connect(addr);
    let mut reader = BufReader::new(s.try_clone().unwrap());
    // Twice on one connection: the chunked body is read to its end.
    for piece in [7, 1000] {
        let head = format!(
            "POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"
        );
        s.write_all(head.as_bytes()).unwrap();
        s.write_all(&chunked(body.as_bytes(), piece)).unwrap();
        let a = read_answer(&mut reader);
        assert_eq!(
            a.status,
            200,
            "chunked in pieces of {piece}: {}",
            String::from_utf8_lossy(&a.body)
        );
        assert_eq!((a.header("x-width"), a.header("x-height")), ("96", "72"));
        assert!(rgb_of(&a.body) == want, "the picture of the scene sent");
    }
    // A chunked body over the limit is refused as it arrives.
    let mut s = connect(addr);
    let head =
        format!("POST /api/check HTTP/1.1\r\nHost: {addr}\r\nTransfer-Encoding: chunked\r\n\r\n");
    s.write_all(head.as_bytes()).unwrap();
    let big = vec![b' '; lab::MAX_BODY + 10];
    let _ = s.write_all(&chunked(&big, 64 << 10));
    let a = read_answer(&mut BufReader::new(s));
    assert_eq!(a.status, 413);
    assert_eq!(a.problems(), [("BODY_TOO_LARGE".into(), "body".into())]);
}

#[test]
fn expect_100_continue_is_answered_before_the_body_is_sent() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let body = json!({ "scene": scene, "width": 40, "height": 30 }).to_string();
    let mut s = connect(addr);
    let mut reader = BufReader::new(s.try_clone().unwrap());
    let head = format!(
        "POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\nExpect: 100-continue\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    // The interim answer comes first, with no body sent yet.
    let mut line = String::new();
    reader.read_line(&mut line).unwrap();
    assert!(line.starts_with("HTTP/1.1 100"), "{line:?}");
    line.clear();
    reader.read_line(&mut line).unwrap();
    assert_eq!(line, "\r\n");
    s.write_all(body.as_bytes()).unwrap();
    let a = read_answer(&mut reader);
    assert_eq!(a.status, 200);
    assert_eq!(a.body.len(), 40 * 30 * 4);

    // Too large a body is refused at once, without asking for it.
    let mut s = connect(addr);
    let head = format!(
        "POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\nExpect: 100-continue\r\n\r\n",
        lab::MAX_BODY + 1
    );
    s.write_all(head.as_bytes()).unwrap();
    let a = read_answer(&mut BufReader::new(s));
    assert_eq!(a.status, 413);
    assert_eq!(a.problems(), [("BODY_TOO_LARGE".into(), "body".into())]);
}

#[test]
fn requests_of_different_kinds_share_one_connection() {
    let lab = server();
    let addr = lab.local_addr();
    let mut s = connect(addr);
    let mut reader = BufReader::new(s.try_clone().unwrap());
    s.write_all(format!("GET /api/scene HTTP/1.1\r\nHost: {addr}\r\n\r\n").as_bytes())
        .unwrap();
    let first = read_answer(&mut reader);
    assert_eq!(first.status, 200);
    let scene = first.json();
    let body = json!({ "scene": scene, "width": 8, "height": 6 }).to_string();
    // Two requests written at once (pipelined) are answered in order.
    let two = format!(
        "POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\n\r\n{body}GET /nope HTTP/1.1\r\nHost: {addr}\r\n\r\n",
        body.len()
    );
    s.write_all(two.as_bytes()).unwrap();
    let a = read_answer(&mut reader);
    assert_eq!(a.status, 200);
    assert_eq!(a.body.len(), 8 * 6 * 4);
    let b = read_answer(&mut reader);
    assert_eq!(b.status, 404);
    assert_eq!(b.codes(), ["NOT_FOUND"]);
    // `Connection: close` is honoured: the answer, then the end.
    s.write_all(format!("GET / HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n").as_bytes())
        .unwrap();
    let c = read_answer(&mut reader);
    assert_eq!(c.status, 200);
    let mut rest = Vec::new();
    reader.read_to_end(&mut rest).unwrap();
    assert!(rest.is_empty());
}

/// A GET of `path` with `Host: host` (and `extra` headers) on a new connection.
fn get_as(addr: SocketAddr, host: &str, path: &str) -> Answer {
    let mut s = connect(addr);
    s.write_all(
        format!("GET {path} HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n").as_bytes(),
    )
    .unwrap();
    read_answer(&mut BufReader::new(s))
}

/// A POST to `/api/check` with `Origin: origin`.
fn check_from(addr: SocketAddr, origin: &str) -> Answer {
    let body = json!({ "text": "{}", "defaults": true }).to_string();
    let mut s = connect(addr);
    s.write_all(
        format!(
            "POST /api/check HTTP/1.1\r\nHost: {addr}\r\nOrigin: {origin}\r\nContent-Type: text/plain\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
            body.len()
        )
        .as_bytes(),
    )
    .unwrap();
    read_answer(&mut BufReader::new(s))
}

#[test]
fn requests_for_another_host_or_from_another_site_are_refused() {
    let lab = server();
    let addr = lab.local_addr();
    let port = addr.port();
    for host in [
        format!("127.0.0.1:{port}"),
        format!("localhost:{port}"),
        format!("[::1]:{port}"),
    ] {
        assert_eq!(get_as(addr, &host, "/").status, 200, "{host}");
    }
    for host in [
        "evil.example".to_string(),
        format!("evil.example:{port}"),
        format!("127.0.0.1:{}", port ^ 1),
        format!("localhost.evil.example:{port}"),
    ] {
        let a = get_as(addr, &host, "/api/scene");
        assert_eq!(a.status, 403, "{host}");
        let v = a.json();
        assert_eq!(v["problems"][0]["code"], "FORBIDDEN_HOST");
        assert_eq!(v["problems"][0]["field"], "Host");
        assert_eq!(v["problems"][0]["value"], json!(host));
    }
    // No Host at all (HTTP/1.0 lets one leave it out).
    let mut s = connect(addr);
    s.write_all(b"GET / HTTP/1.0\r\n\r\n").unwrap();
    let a = read_answer(&mut BufReader::new(s));
    assert_eq!(a.status, 403);
    assert_eq!(a.codes(), ["FORBIDDEN_HOST"]);

    // A POST from a page of another site is refused; from the lab's own
    // page, or from no page at all, it is answered.
    for origin in [
        "http://evil.example",
        "null",
        &format!("http://evil.example:{port}"),
    ] {
        let a = check_from(addr, origin);
        assert_eq!(a.status, 403, "{origin}");
        assert_eq!(a.problems(), [("FORBIDDEN_HOST".into(), "Origin".into())]);
    }
    for origin in [
        format!("http://127.0.0.1:{port}"),
        format!("http://localhost:{port}"),
    ] {
        assert_eq!(check_from(addr, &origin).status, 200, "{origin}");
    }
    assert_eq!(
        post(
            addr,
            "/api/check",
            &json!({ "text": "{}", "defaults": true })
        )
        .status,
        200
    );
}

#[test]
fn allowed_hosts_are_served_under_their_name() {
    let allowed: lab::AllowedHost = "lab.example".parse().unwrap();
    let lab = lab::Lab::bind("127.0.0.1:0", &Scene::default())
        .unwrap()
        .allow_host(allowed)
        .spawn()
        .unwrap();
    let addr = lab.local_addr();
    assert_eq!(get_as(addr, "lab.example", "/").status, 200);
    assert_eq!(get_as(addr, "LAB.example:8443", "/").status, 200);
    assert_eq!(get_as(addr, &addr.to_string(), "/").status, 200);
    assert_eq!(get_as(addr, "other.example", "/").status, 403);
    assert_eq!(check_from(addr, "https://lab.example").status, 200);
    assert_eq!(check_from(addr, "https://other.example").status, 403);
}

/// A `lightlab serve` child process, killed when dropped.
struct Served(std::process::Child);

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts `lightlab serve --port 0 ARGS`; the child and the address printed.
fn serve_child(args: &[&str]) -> (Served, SocketAddr) {
    let mut child = Served(
        std::process::Command::new(BIN)
            .args(["serve", "--port", "0"])
            .args(args)
            .stdin(std::process::Stdio::null())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap(),
    );
    let mut line = String::new();
    BufReader::new(child.0.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let addr = line
        .split_whitespace()
        .find_map(|w| w.strip_prefix("http://"))
        .and_then(|w| w.trim_end_matches('/').parse().ok())
        .unwrap_or_else(|| panic!("serve printed {line:?}"));
    (child, addr)
}

#[test]
fn serve_allow_host_serves_under_another_name_and_refuses_bad_names() {
    let (child, addr) = serve_child(&[
        "--allow-host",
        "lab.example",
        "--allow-host",
        "other.example:9",
    ]);
    let answers = [
        get_as(addr, "lab.example", "/").status,
        get_as(addr, "other.example:9", "/").status,
        get_as(addr, "other.example", "/").status,
        get_as(addr, "evil.example", "/").status,
        get_as(addr, &addr.to_string(), "/").status,
    ];
    drop(child);
    assert_eq!(answers, [200, 200, 403, 403, 200]);

    let out = run(
        root(),
        &[
            "serve",
            "--port",
            "0",
            "--allow-host",
            "http://lab.example/",
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--allow-host") && err.contains("http://lab.example/"),
        "{err}"
    );
}

/// Opens `n` connections that each send part of a request and then nothing.
fn half_sent(addr: SocketAddr, n: usize) -> Vec<TcpStream> {
    (0..n)
        .map(|i| {
            let mut s = connect(addr);
            let part = match i % 3 {
                0 => "POST /api/render HTTP/1.1\r\nHost: 127".to_string(),
                1 => format!("POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: 5000\r\n\r\n{{\"scene\":"),
                _ => "G".to_string(),
            };
            s.write_all(part.as_bytes()).unwrap();
            s
        })
        .collect()
}

/// A new client is served while `flood` is open (a read timeout of several
/// seconds bounds the wait, so a server that makes it wait for the flood's
/// timeouts fails).
fn served_despite(addr: SocketAddr, scene: &Value) {
    let mut s = TcpStream::connect(addr).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
    s.write_all(format!("GET / HTTP/1.1\r\nHost: {addr}\r\n\r\n").as_bytes())
        .unwrap();
    let mut reader = BufReader::new(s.try_clone().unwrap());
    assert_eq!(read_answer(&mut reader).status, 200);
    let body = json!({ "scene": scene, "width": 32, "height": 24 }).to_string();
    s.write_all(
        format!(
            "POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\n\r\n{body}",
            body.len()
        )
        .as_bytes(),
    )
    .unwrap();
    let a = read_answer(&mut reader);
    assert_eq!(a.status, 200);
    assert_eq!(a.body.len(), 32 * 24 * 4);
}

#[test]
fn three_hundred_half_sent_requests_do_not_keep_a_new_client_out() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let flood = half_sent(addr, 300);
    served_despite(addr, &scene);
    served_despite(addr, &scene);
    drop(flood);
}

#[test]
fn past_the_connection_limit_the_longest_idle_connections_make_room() {
    // In a process of its own, so the server's and the flood's sockets do
    // not add up against one process's file limit.
    let (_lab, addr) = serve_child(&[]);
    let scene = default_scene(addr);
    let mut flood = half_sent(addr, lab::MAX_CONNECTIONS + 40);
    served_despite(addr, &scene);
    // The first connections of the flood, idle the longest, were closed to
    // make room: reading one ends at once instead of waiting for a timeout.
    let first = &mut flood[0];
    first
        .set_read_timeout(Some(Duration::from_secs(5)))
        .unwrap();
    let got = read_to_close(first, 1 << 16).expect("closed, not timed out");
    assert!(
        got.is_empty(),
        "closed without an answer: {:?}",
        String::from_utf8_lossy(&got)
    );
    drop(flood);
    served_despite(addr, &scene);
}

#[test]
fn random_bytes_do_not_stop_the_server() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    let heads = [
        String::new(),
        "GET / HTTP/1.1\r\n".to_string(),
        format!("POST /api/render HTTP/1.1\r\nHost: {addr}\r\n"),
        format!("POST /api/render HTTP/1.1\r\nHost: {addr}\r\nContent-Length: 64\r\n\r\n"),
        format!("POST /api/check HTTP/1.1\r\nHost: {addr}\r\nTransfer-Encoding: chunked\r\n\r\n"),
    ];
    let mut statuses = HashMap::new();
    for i in 0..1500 {
        let mut s = connect(addr);
        s.set_read_timeout(Some(Duration::from_secs(20))).unwrap();
        let mut msg = heads[i % heads.len()].as_bytes().to_vec();
        let n = 1 + rng.below(2048);
        msg.extend(rng.bytes(n));
        let _ = s.write_all(&msg);
        // No more to send: the server must answer or close, not wait.
        let _ = s.shutdown(std::net::Shutdown::Write);
        let got = read_to_close(&mut s, 1 << 20).expect("an answer or a close, not a hang");
        let status = std::str::from_utf8(&got[..got.len().min(12)])
            .ok()
            .and_then(|l| l.strip_prefix("HTTP/1.1 "))
            .and_then(|l| l.get(..3))
            .unwrap_or("none")
            .to_string();
        *statuses.entry(status).or_insert(0) += 1;
    }
    // Random bytes are never a request the lab would carry out.
    assert!(!statuses.contains_key("200"), "{statuses:?}");
    assert!(statuses.keys().any(|k| k.starts_with('4')), "{statuses:?}");
    served_despite(addr, &scene);
}

#[test]
fn export_gives_the_code_and_the_page_of_the_scene_shown() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let a = post(
        addr,
        "/api/export",
        &json!({"scene": scene, "width": 320, "height": 240, "lighting": "ggx", "shading": "phong"}),
    );
    assert_eq!(a.status, 200);
    let code = a.json();
    // The same code `lightlab export` writes for that scene and those models.
    let opts = lightlab::RenderOptions {
        lighting: Some(lightlab::scene::LightingModel::Ggx),
        shading: Some(lightlab::scene::ShadingModel::Phong),
        ..lightlab::RenderOptions::sized(320, 240)
    };
    let e = lightlab::export::Export::new(&Scene::default(), &opts, "the lab's scene").unwrap();
    let (vertex, fragment) = e.glsl();
    assert_eq!(code["vertex"].as_str().unwrap(), vertex);
    assert_eq!(code["fragment"].as_str().unwrap(), fragment);
    assert_eq!(code["wgsl"].as_str().unwrap(), e.wgsl());
    assert_eq!(code["lighting"], "GGX");
    let page = post(
        addr,
        "/api/export",
        &json!({"scene": scene, "width": 320, "height": 240, "format": "html"}),
    );
    assert_eq!(page.status, 200);
    assert!(page.header("content-type").starts_with("text/html"));
    assert!(page
        .header("content-disposition")
        .contains("attachment; filename=\"lightlab-"));
    assert!(String::from_utf8(page.body)
        .unwrap()
        .contains(r#"width="320" height="240""#));
    // Refusals name the field.
    let bad = post(
        addr,
        "/api/export",
        &json!({"scene": scene, "format": "png"}),
    );
    assert_eq!(bad.status, 400);
    assert_eq!(
        bad.problems(),
        vec![("TYPE_MISMATCH".into(), "format".into())]
    );
    let bad = post(
        addr,
        "/api/export",
        &json!({"scene": scene, "lighting": "phongg"}),
    );
    assert_eq!(bad.status, 422);
    assert_eq!(bad.codes(), vec!["INVALID_LIGHTING_MODEL".to_string()]);
    assert_eq!(get(addr, "/api/export").status, 405);
    let js = get(addr, "/code.js");
    assert_eq!(js.status, 200);
    assert!(String::from_utf8(js.body).unwrap().contains("/api/export"));
}

#[test]
fn plots_give_the_models_lobes_and_albedo_curve_for_the_object() {
    let lab = server();
    let addr = lab.local_addr();
    let scene = default_scene(addr);
    let a = post(
        addr,
        "/api/plots",
        &json!({"scene": scene, "lighting": "ggx", "incidence": 30, "view": -20}),
    );
    assert_eq!(a.status, 200);
    let p = a.json();
    assert_eq!(p["lighting"], "GGX");
    assert_eq!(p["incidence"], 30.0);
    // The same plots `lightlab lobe` and `lightlab albedo` draw for the
    // default object's coefficients.
    let m = &Scene::default().objects[0].material;
    let params = lightlab::lobe::LobeParams {
        incidence: 30.0,
        view: Some(-20.0),
        ..lightlab::lobe::LobeParams::of_material(m)
    };
    let model = [lightlab::scene::LightingModel::Ggx];
    let curves = lightlab::lobe::lobe_curves(&model, &params, lightlab::lobe::SAMPLES).unwrap();
    assert_eq!(
        p["lobe"].as_str().unwrap(),
        lightlab::lobe::lobe_svg(&curves, &params, 480, 300).unwrap()
    );
    assert!(p["lobe"].as_str().unwrap().contains(r#"class="view""#));
    assert!(p["cartesian"].as_str().unwrap().contains(r#"class="lobe""#));
    assert!(p["solid"]
        .as_str()
        .unwrap()
        .starts_with("data:image/png;base64,iVBOR"));
    let albedo = lightlab::albedo::albedo_curves(&model, &params).unwrap();
    assert_eq!(
        p["albedo"].as_str().unwrap(),
        lightlab::albedo::albedo_svg(&albedo, 480, 300).unwrap()
    );
    assert_eq!(p["summary"].as_str().unwrap(), albedo[0].summary());
    // Refusals name the field.
    let bad = post(addr, "/api/plots", &json!({"scene": scene, "object": 3}));
    assert_eq!(bad.status, 422);
    assert_eq!(
        bad.problems(),
        vec![("INVALID_OPTION".into(), "object".into())]
    );
    let bad = post(addr, "/api/plots", &json!({"scene": scene, "view": 120}));
    assert_eq!(bad.status, 422);
    assert_eq!(
        bad.problems(),
        vec![("INVALID_DIRECTION".into(), "view".into())]
    );
    assert_eq!(get(addr, "/api/plots").status, 405);
    let js = get(addr, "/plots.js");
    assert_eq!(js.status, 200);
    assert!(String::from_utf8(js.body).unwrap().contains("/api/plots"));
}
