//! What the fuzz targets share: the properties every scene text and every
//! lab answer must have, and the limits that keep one execution fast.
//!
//! A property that does not hold panics, which libFuzzer reports as a crash
//! and saves the input under `fuzz/artifacts/TARGET/`.

pub mod scene_text;

use std::cell::RefCell;
use std::sync::Once;

use lightlab::error::Error;
use lightlab::io::{only_asked_keys_missing, parse_scene, scene_to_json, Missing, MAX_PROBLEMS};
use lightlab::lab::{self, Answer, ExplainRequest, RenderRequest, Responder};
use lightlab::scene::validate::validate;
use lightlab::Scene;
use serde_json::value::RawValue;
use serde_json::Value;

/// The largest panel drawn while fuzzing, in pixels (64×64): a request for
/// a larger picture that the lab would draw is passed over, so an
/// execution takes about a millisecond. Sizes the lab refuses (over
/// [`lab::MAX_SIDE`] on a side) still go through: they are cheap.
pub const MAX_FUZZ_PIXELS: u64 = 64 * 64;

/// The most triangles a scene drawn while fuzzing may have; scenes with
/// more that the lab would still draw (up to [`lab::MAX_TRIANGLES`]) are
/// passed over, as for [`MAX_FUZZ_PIXELS`].
pub const MAX_FUZZ_TRIANGLES: u64 = 50_000;

/// Draws on one thread: the fuzzer runs one execution at a time, and more
/// threads would only add scheduling noise.
pub fn one_thread() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build_global();
    });
}

// ------------------------------------------------------------ scene text

/// Reads `text` as a scene file with both missing-key policies and checks
/// what the reader documents:
///
/// - an error has 1 to [`MAX_PROBLEMS`] problems, each with a rule, and
///   prints and serialises;
/// - an accepted scene is valid and loads back, equal, from its own file;
/// - both policies accept the same scene, or the refusing one fails only
///   on the asked keys ([`lightlab::io::ASKED_KEYS`]) and the defaults
///   then succeed.
pub fn check_scene_text(text: &str) {
    let refuse = parse_scene(text, Some("fuzz.json"), Missing::Refuse);
    let defaults = parse_scene(text, Some("fuzz.json"), Missing::UseDefaults);
    check_outcome(&refuse);
    check_outcome(&defaults);
    match (&refuse, &defaults) {
        (Ok(a), Ok(b)) => assert_eq!(a, b, "the two policies accepted different scenes"),
        (Ok(_), Err(e)) => {
            panic!("accepted when refusing missing keys, refused with defaults: {e}")
        }
        (Err(e), Ok(_)) => assert!(
            only_asked_keys_missing(e).is_some(),
            "accepted with defaults, but refused for more than the asked keys: {e}"
        ),
        (Err(e), Err(_)) => assert!(
            only_asked_keys_missing(e).is_none(),
            "only asked keys were missing, yet the defaults did not help: {e}"
        ),
    }
}

fn check_outcome(result: &Result<Scene, Error>) {
    match result {
        Err(e) => check_error(e),
        Ok(scene) => {
            if let Err(e) = validate(scene) {
                panic!("accepted an invalid scene: {e}");
            }
            let again = parse_scene(&scene_to_json(scene), None, Missing::Refuse);
            assert_eq!(
                again.as_ref(),
                Ok(scene),
                "an accepted scene does not round-trip"
            );
        }
    }
}

fn check_error(e: &Error) {
    assert!(!e.problems.is_empty(), "an error without problems");
    assert!(
        e.problems.len() <= MAX_PROBLEMS,
        "{} problems, over the limit",
        e.problems.len()
    );
    if let Some(p) = e.problems.iter().find(|p| p.rule.is_empty()) {
        panic!("a problem without a rule: {p:?}");
    }
    let _ = e.to_string();
    serde_json::to_vec(e).expect("an error serialises");
}

// ------------------------------------------------------------ the lab

thread_local! {
    static LAB: RefCell<Responder> = RefCell::new(Responder::new(&Scene::default()));
}

/// The lab's endpoints that take a JSON body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Endpoint {
    /// `POST /api/render`.
    Render,
    /// `POST /api/explain`.
    Explain,
    /// `POST /api/check`.
    Check,
}

impl Endpoint {
    fn path(self) -> &'static str {
        match self {
            Endpoint::Render => "/api/render",
            Endpoint::Explain => "/api/explain",
            Endpoint::Check => "/api/check",
        }
    }
}

/// Sends `body` to `endpoint` (unless it would draw a picture or a scene
/// over the fuzzing limits) and checks the answer: 200, 400 or 422; a
/// refusal is `{"problems": [...]}` with at least one problem; a picture
/// has the size its headers give; an explanation and a check answer are
/// JSON, and a checked scene loads back.
pub fn check_lab(endpoint: Endpoint, body: &[u8]) {
    one_thread();
    if too_slow(endpoint, body) {
        return;
    }
    let answer = LAB.with(|lab| lab.borrow_mut().respond("POST", endpoint.path(), body));
    match answer.status {
        200 => check_ok(endpoint, &answer),
        400 | 422 => check_refusal(endpoint, &answer),
        s => panic!(
            "{} answered {s}: {}",
            endpoint.path(),
            String::from_utf8_lossy(&answer.body)
        ),
    }
}

/// Whether the request asks for more drawing than the fuzzing limits allow
/// (one the lab would refuse anyway is not too slow).
fn too_slow(endpoint: Endpoint, body: &[u8]) -> bool {
    let (width, height, scene) = match endpoint {
        Endpoint::Check => return false,
        Endpoint::Render => match serde_json::from_slice::<RenderRequest<'_>>(body) {
            Ok(r) => (r.width, r.height, r.scene),
            Err(_) => return false,
        },
        Endpoint::Explain => match serde_json::from_slice::<ExplainRequest<'_>>(body) {
            Ok(r) => (r.width, r.height, r.scene),
            Err(_) => return false,
        },
    };
    let side = u64::from(lab::MAX_SIDE);
    if width <= side && height <= side && width * height > MAX_FUZZ_PIXELS {
        return true;
    }
    match request_scene(scene) {
        Some(scene) => {
            let triangles: u64 = scene
                .objects
                .iter()
                .map(|o| o.shape.triangle_count(o.effective_detail()))
                .fold(0, u64::saturating_add);
            triangles > MAX_FUZZ_TRIANGLES && triangles <= lab::MAX_TRIANGLES
        }
        None => false,
    }
}

/// The scene of a request as the lab reads it: an object as written, a
/// string as a scene file's text, missing keys defaulted.
fn request_scene(raw: &RawValue) -> Option<Scene> {
    let text = raw.get();
    let owned;
    let text = if text.starts_with('"') {
        owned = serde_json::from_str::<String>(text).ok()?;
        owned.as_str()
    } else {
        text
    };
    parse_scene(text, None, Missing::UseDefaults).ok()
}

fn header<'a>(answer: &'a Answer, name: &str) -> Option<&'a str> {
    answer
        .headers
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, v)| v.as_str())
}

fn json(answer: &Answer) -> Value {
    assert_eq!(answer.content_type, "application/json");
    serde_json::from_slice(&answer.body)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&answer.body)))
}

fn check_ok(endpoint: Endpoint, answer: &Answer) {
    match endpoint {
        Endpoint::Render => {
            let size = |name| -> usize {
                header(answer, name)
                    .and_then(|v| v.parse().ok())
                    .unwrap_or_else(|| panic!("a picture without a numeric {name}"))
            };
            let (w, h) = (size("X-Width"), size("X-Height"));
            let (cols, rows) = (size("X-Columns"), size("X-Rows"));
            let (pw, ph) = (size("X-Panel-Width"), size("X-Panel-Height"));
            assert_eq!((w, h), (pw * cols, ph * rows), "grid size");
            let panels = header(answer, "X-Panels").unwrap_or_default();
            assert_eq!(panels.split(',').count(), cols * rows, "one name per panel");
            match answer.content_type {
                "application/octet-stream" => {
                    assert_eq!(answer.body.len(), w * h * 4, "RGBA bytes for {w}x{h}");
                    assert!(
                        answer.body.chunks_exact(4).all(|p| p[3] == 255),
                        "an RGBA picture is opaque"
                    );
                }
                "image/png" => assert!(answer.body.starts_with(b"\x89PNG\r\n\x1a\n"), "PNG"),
                other => panic!("a picture of type {other}"),
            }
        }
        Endpoint::Explain => {
            let v = json(answer);
            assert!(v.get("pixel").is_some(), "an explanation names its pixel");
        }
        Endpoint::Check => {
            let v = json(answer);
            assert_eq!(v["ok"], Value::Bool(true), "200 means ok");
            let scene = v.get("scene").expect("a valid scene comes back");
            let back = parse_scene(&scene.to_string(), None, Missing::Refuse);
            if let Err(e) = back {
                panic!("the checked scene does not load back: {e}");
            }
        }
    }
}

fn check_refusal(endpoint: Endpoint, answer: &Answer) {
    let v = json(answer);
    let problems = v["problems"]
        .as_array()
        .unwrap_or_else(|| panic!("a refusal without problems: {v}"));
    assert!(!problems.is_empty(), "a refusal with no problem: {v}");
    for p in problems {
        assert!(p["code"].is_string(), "a problem without a code: {p}");
        assert!(
            p["rule"].as_str().is_some_and(|r| !r.is_empty()),
            "a problem without a rule: {p}"
        );
    }
    if endpoint == Endpoint::Check && answer.status == 422 {
        assert_eq!(v["ok"], Value::Bool(false), "422 means not ok");
    }
}
