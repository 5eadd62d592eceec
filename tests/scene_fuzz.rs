//! Nothing panics on any input (docs/SCENE_FORMAT.md#error-codes): well over 100,000 generated inputs
//! — random bytes, mutated valid files, token soup, deep nesting, huge
//! numbers, NaN-like tokens, very long strings and keys — are thrown at the
//! scene reader. Each must end in a scene or a structured error with at
//! least one problem; an accepted scene must be valid and round-trip.
//!
//! The generator is seeded (set `LIGHTLAB_FUZZ_SEED` to try other seeds);
//! a failing input is written to the test scratch directory and named.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use lightlab::io::{parse_scene, Missing};
use lightlab::scene::validate::validate;
use lightlab::Scene;

/// xorshift64*: small, fast, deterministic.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.max(1))
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in 0..n (n > 0).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Clone>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())].clone()
    }
    fn chance(&mut self, one_in: usize) -> bool {
        self.below(one_in) == 0
    }
}

fn seed() -> u64 {
    std::env::var("LIGHTLAB_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x05ee_d1ab_u64)
}

fn data(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

/// The valid files mutations start from.
fn corpus() -> Vec<String> {
    let files = vec![
        data("valid-AllInputs.json"),
        data("valid-MissingData.json"),
        data("full-example.json"),
        Scene::default().to_json_string(),
    ];
    for f in &files[2..] {
        assert!(Scene::from_json_str(f).is_ok());
    }
    files
}

/// Runs the reader on `text` in both modes, noting each outcome in
/// `seen`; returns a description of what went wrong, if anything did.
fn check(text: &str, seen: &mut Outcomes) -> Option<String> {
    for missing in [Missing::Refuse, Missing::UseDefaults] {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            let result = parse_scene(text, Some("fuzz.json"), missing);
            // Rendering the error must not panic either.
            if let Err(e) = &result {
                let _ = e.to_string();
            }
            result
        }));
        match outcome {
            Err(panic) => {
                let msg = panic
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                return Some(format!("panicked ({missing:?}): {msg}"));
            }
            Ok(Err(e)) => {
                seen.codes
                    .extend(e.problems.iter().map(|p| p.code.as_str()));
                if e.problems.is_empty() {
                    return Some("an error without problems".into());
                }
                if let Some(p) = e.problems.iter().find(|p| p.rule.is_empty()) {
                    return Some(format!("a problem without a rule: {p:?}"));
                }
                if e.problems.len() > lightlab::io::MAX_PROBLEMS {
                    return Some(format!("{} problems", e.problems.len()));
                }
            }
            Ok(Ok(scene)) => {
                seen.accepted += 1;
                if let Err(e) = validate(&scene) {
                    return Some(format!("accepted an invalid scene: {e}"));
                }
                let again = parse_scene(&scene.to_json_string(), None, Missing::Refuse);
                if again.as_ref() != Ok(&scene) {
                    return Some(format!("accepted scene does not round-trip: {again:?}"));
                }
            }
        }
    }
    None
}

/// What the inputs led to: how many were accepted, which codes appeared.
#[derive(Default)]
struct Outcomes {
    accepted: usize,
    codes: std::collections::BTreeSet<&'static str>,
}

/// Checks every input, counting them; on the first failure writes the
/// input out and fails the test with its name.
struct Harness {
    count: usize,
    label: &'static str,
    seen: Outcomes,
}

impl Harness {
    fn new(label: &'static str) -> Self {
        Harness {
            count: 0,
            label,
            seen: Outcomes::default(),
        }
    }

    fn feed(&mut self, text: &str) {
        self.count += 1;
        if let Some(what) = check(text, &mut self.seen) {
            let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("scene_fuzz");
            std::fs::create_dir_all(&dir).unwrap();
            let path = dir.join(format!("{}-{}.json", self.label, self.count));
            std::fs::write(&path, text).unwrap();
            let start: String = text.chars().take(200).collect();
            panic!(
                "{} input #{}: {what}\n  saved to {}\n  starts: {start:?}",
                self.label,
                self.count,
                path.display()
            );
        }
    }

    fn feed_bytes(&mut self, bytes: &[u8]) {
        self.feed(&String::from_utf8_lossy(bytes));
    }
}

/// Pieces of JSON and of scene files, for insertions and token soup.
const TOKENS: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "\"",
    "'",
    "\\",
    "/",
    "//",
    "/*",
    "*/",
    "\n",
    " ",
    "\t",
    "\r\n",
    "true",
    "false",
    "null",
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "1e400",
    "-1e400",
    "NaN",
    "Infinity",
    "\"\\u0000\"",
    "\"\\ud800\"",
    "\"\\uZZZZ\"",
    "\"é\"",
    "\"\u{1F600}\"",
    "\u{feff}",
    "\"Height\"",
    "\"Width\"",
    "\"Depth\"",
    "\"LightingModel\"",
    "\"ShadingModel\"",
    "\"Room\"",
    "\"Object\"",
    "\"LightSource\"",
    "\"Observer\"",
    "\"type\"",
    "\"position\"",
    "\"size\"",
    "\"base_colour\"",
    "\"spec_colour\"",
    "\"ka\"",
    "\"kd\"",
    "\"ks\"",
    "\"alpha\"",
    "\"detail\"",
    "\"direction\"",
    "\"light_colour\"",
    "\"intensity\"",
    "\"angle\"",
    "\"falloff\"",
    "\"fov\"",
    "\"postion\"",
    "\"sphere\"",
    "\"cube\"",
    "\"torus\"",
    "\"teapot\"",
    "\"point\"",
    "\"spot\"",
    "\"spotlight\"",
    "\"directional\"",
    "\"ambient\"",
    "\"inverse-square\"",
    "\"none\"",
    "\"Phong\"",
    "\"Blinn-Phong\"",
    "\"Flat\"",
    "\"Gouraud\"",
    "\"Diffuse-Wrap\"",
    "[1, 2, 3]",
    "[0, 0, 0]",
    "[255, 255, 255]",
    "[5, 5, 5]",
    "[]",
    "{}",
];

/// Numbers at and past the edges, and things that look like numbers.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "1e400",
    "-1e400",
    "1e309",
    "-1e309",
    "1e-400",
    "1.7976931348623157e308",
    "3.4028236e38",
    "18446744073709551616",
    "4294967296",
    "255",
    "256",
    "NaN",
    "-NaN",
    "Infinity",
    "-Infinity",
    "nan",
    "inf",
    "0x10",
    "1_000",
    ".5",
    "+1",
    "1.",
    "1e",
    "01",
    "-",
    "1e+",
    "--1",
];

/// A number token of an extreme kind.
fn wild_number(rng: &mut Rng) -> String {
    match rng.below(8) {
        0 => rng.pick(NUMBERS).to_string(),
        1 => format!("{}", rng.next() as i64),
        2 => format!("{}e{}", rng.below(10), rng.below(700) as i64 - 350),
        3 => format!("-{}.{}", rng.next(), rng.next()),
        4 => "9".repeat(1 + rng.below(400)),
        5 => format!("0.{}", "0".repeat(rng.below(400))) + "1",
        6 => f32::from_bits(rng.next() as u32).to_string(),
        _ => f64::from_bits(rng.next()).to_string(),
    }
}

fn mutate(rng: &mut Rng, corpus: &[String], base: &[u8]) -> Vec<u8> {
    let mut b = base.to_vec();
    for _ in 0..1 + rng.below(6) {
        let len = b.len().max(1);
        match rng.below(7) {
            // flip a bit
            0 if !b.is_empty() => {
                let i = rng.below(b.len());
                b[i] ^= 1 << rng.below(8);
            }
            // replace a byte with any byte
            1 if !b.is_empty() => {
                let i = rng.below(b.len());
                b[i] = rng.next() as u8;
            }
            // insert a token
            2 => {
                let i = rng.below(len);
                let t = rng.pick(TOKENS).as_bytes();
                b.splice(i.min(b.len())..i.min(b.len()), t.iter().copied());
            }
            // insert an extreme number
            3 => {
                let i = rng.below(len).min(b.len());
                let n = wild_number(rng);
                b.splice(i..i, n.bytes());
            }
            // delete a range
            4 if !b.is_empty() => {
                let i = rng.below(b.len());
                let n = 1 + rng.below(16.min(b.len() - i));
                b.drain(i..i + n);
            }
            // splice in a piece of another file
            5 => {
                let other = corpus[rng.below(corpus.len())].as_bytes();
                let from = rng.below(other.len());
                let to = from + rng.below(other.len() - from + 1);
                let i = rng.below(len).min(b.len());
                b.splice(i..i, other[from..to].iter().copied());
            }
            // duplicate a range
            _ if !b.is_empty() => {
                let i = rng.below(b.len());
                let n = rng.below(64.min(b.len() - i) + 1);
                let piece: Vec<u8> = b[i..i + n].to_vec();
                let j = rng.below(b.len());
                b.splice(j..j, piece);
            }
            _ => {}
        }
    }
    b
}

/// Replaces the value of a numeric member (after `": "`) with an extreme number.
fn swap_a_number(rng: &mut Rng, base: &str) -> String {
    let digits: Vec<usize> = base
        .char_indices()
        .filter(|(i, c)| {
            c.is_ascii_digit()
                && !base[..*i].ends_with(|p: char| p.is_ascii_digit() || p == '.' || p == '-')
        })
        .map(|(i, _)| i)
        .collect();
    if digits.is_empty() {
        return base.to_string();
    }
    let start = rng.pick(&digits);
    let end = base[start..]
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
        .map_or(base.len(), |e| start + e);
    format!("{}{}{}", &base[..start], wild_number(rng), &base[end..])
}

#[test]
fn random_bytes() {
    let mut rng = Rng::new(seed());
    let mut h = Harness::new("bytes");
    for _ in 0..20_000 {
        let n = rng.below(256);
        let bytes: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
        h.feed_bytes(&bytes);
        // Mostly printable, starting like a scene file.
        let mut text = String::from("{");
        for _ in 0..rng.below(200) {
            text.push((32 + rng.below(95)) as u8 as char);
        }
        h.feed(&text);
    }
    assert_eq!(h.count, 40_000);
}

#[test]
fn mutated_valid_files() {
    let corpus = corpus();
    let mut rng = Rng::new(seed() ^ 0x9e37_79b9);
    let mut h = Harness::new("mutated");
    for _ in 0..50_000 {
        let base = rng.pick(&corpus);
        let m = mutate(&mut rng, &corpus, base.as_bytes());
        h.feed_bytes(&m);
    }
    for _ in 0..10_000 {
        let mut text = rng.pick(&corpus);
        for _ in 0..1 + rng.below(4) {
            text = swap_a_number(&mut rng, &text);
        }
        h.feed(&text);
    }
    assert_eq!(h.count, 60_000);
    // The mutations reach past the JSON parser into the scene rules.
    assert!(h.seen.accepted > 1_000, "{} accepted", h.seen.accepted);
    assert!(h.seen.codes.len() >= 15, "{:?}", h.seen.codes);
    eprintln!(
        "mutated: {} accepted, codes {:?}",
        h.seen.accepted, h.seen.codes
    );
}

/// Keys of scene files (and near misses), for generated JSON.
const KEYS: &[&str] = &[
    "Height",
    "Width",
    "Depth",
    "LightingModel",
    "ShadingModel",
    "Room",
    "Object",
    "LightSource",
    "Observer",
    "type",
    "position",
    "size",
    "base_colour",
    "spec_colour",
    "ka",
    "kd",
    "ks",
    "alpha",
    "detail",
    "direction",
    "light_colour",
    "intensity",
    "angle",
    "falloff",
    "fov",
    "postion",
    "HEIGHT",
    "objects",
    "",
    "\\u0000",
];

/// Values that fit scene keys (and some that do not).
const VALUES: &[&str] = &[
    "\"sphere\"",
    "\"cube\"",
    "\"torus\"",
    "\"teapot\"",
    "\"point\"",
    "\"spot\"",
    "\"directional\"",
    "\"ambient\"",
    "\"inverse-linear\"",
    "\"none\"",
    "\"Phong\"",
    "\"Lambert\"",
    "\"Flat\"",
    "\"Gouraud\"",
    "\"half lambert\"",
    "\"x\"",
    "true",
    "false",
    "null",
    "0",
    "1",
    "5",
    "10",
    "0.5",
    "-1",
    "100",
    "1e400",
    "[1, 2, 3]",
    "[5, 5, 5]",
    "[0, 0, 0]",
    "[255, 0, 255]",
    "[256, 0, 0]",
    "[1, 2]",
    "[]",
    "{}",
];

/// A random JSON value built from scene keys and values, `depth` levels deep at most.
fn json_value(rng: &mut Rng, depth: usize, out: &mut String) {
    match rng.below(if depth == 0 { 2 } else { 5 }) {
        0 => out.push_str(rng.pick(VALUES)),
        1 => out.push_str(&wild_number(rng)),
        2 | 3 => {
            out.push('{');
            for i in 0..rng.below(8) {
                if i > 0 {
                    out.push(',');
                }
                out.push('"');
                out.push_str(rng.pick(KEYS));
                out.push_str("\": ");
                json_value(rng, depth - 1, out);
            }
            out.push('}');
        }
        _ => {
            out.push('[');
            for i in 0..rng.below(5) {
                if i > 0 {
                    out.push(',');
                }
                json_value(rng, depth - 1, out);
            }
            out.push(']');
        }
    }
}

#[test]
fn generated_json() {
    let mut rng = Rng::new(seed() ^ 0x51f1);
    let mut h = Harness::new("json");
    for _ in 0..10_000 {
        // A scene-shaped object whose members are random.
        let mut text = String::from("{");
        for (i, key) in KEYS[..9].iter().enumerate() {
            if rng.chance(4) {
                continue;
            }
            if i > 0 {
                text.push(',');
            }
            text.push_str(&format!("\"{key}\": "));
            json_value(&mut rng, 4, &mut text);
        }
        text.push('}');
        h.feed(&text.replace("{,", "{"));
        // Any JSON value.
        let mut text = String::new();
        json_value(&mut rng, 6, &mut text);
        h.feed(&text);
    }
    assert_eq!(h.count, 20_000);
    assert!(h.seen.codes.len() >= 15, "{:?}", h.seen.codes);
}

#[test]
fn token_soup() {
    let mut rng = Rng::new(seed() ^ 0x7f4a_7c15);
    let mut h = Harness::new("tokens");
    for _ in 0..20_000 {
        let mut text = String::from(if rng.chance(8) { "" } else { "{" });
        for _ in 0..rng.below(120) {
            text.push_str(rng.pick(TOKENS));
            if rng.chance(3) {
                text.push(' ');
            }
        }
        h.feed(&text);
    }
    assert_eq!(h.count, 20_000);
    eprintln!(
        "token soup: {} accepted, codes {:?}",
        h.seen.accepted, h.seen.codes
    );
}

#[test]
fn deep_nesting() {
    let mut h = Harness::new("deep");
    for n in [63, 64, 65, 66, 100, 1000, 100_000] {
        h.feed(&"[".repeat(n));
        h.feed(&"{".repeat(n));
        h.feed(&format!("{{\"Object\": {}", "[".repeat(n)));
        h.feed(&format!("{{\"a\": {}1{}}}", "[".repeat(n), "]".repeat(n)));
        h.feed(&format!("{{{}}}", "\"a\": {".repeat(n) + &"}".repeat(n)));
        h.feed(&format!(
            "{{\"Object\": {}{{}}{}}}",
            "[".repeat(n),
            "]".repeat(n)
        ));
        h.feed(&"[{".repeat(n));
        // Brackets hidden in strings and comments do not count, but
        // unbalanced quotes must not hide real brackets.
        h.feed(&format!("{{\"a\": \"{}\"}}", "[".repeat(n)));
        h.feed(&format!("{{/* {} */}}", "[".repeat(n)));
        h.feed(&format!("{{// {}\n}}", "[".repeat(n)));
        h.feed(&format!("{{\"a\": '\\'{}'}}", "[".repeat(n)));
        h.feed(&format!("{{\"a\": \"\\\"{}", "[".repeat(n)));
        h.feed(&format!("{{\"a\": \"\\\\\"{}", "[".repeat(n)));
        h.feed(&format!("{{ /*/ {}", "[".repeat(n)));
        h.feed(&format!("{{ '\"' {}", "[".repeat(n)));
        h.feed(&format!("{{ \"'\" {}", "[".repeat(n)));
        h.feed(&format!("{{ \r// x\r{}", "[".repeat(n)));
    }
    let mut rng = Rng::new(seed() ^ 0x1234);
    for _ in 0..2_000 {
        let mut text = String::from("{\"a\": ");
        for _ in 0..rng.below(300) {
            text.push_str(rng.pick(&[
                "[", "{\"k\": ", "]", "}", ",", "\"", "'", "\\", "/*", "*/", "//", "\n", "1",
            ]));
        }
        h.feed(&text);
    }
    assert!(h.count > 2_000);
}

#[test]
fn extreme_values() {
    let mut h = Harness::new("values");
    let base = Scene::default().to_json_string();
    for v in [
        "1e400",
        "-1e400",
        "1e309",
        "-1e309",
        "1e-400",
        "-0",
        "0",
        "3.4028236e38",
        "3.4028235e38",
        "1.401298464324817e-45",
        "1e-46",
        "18446744073709551616",
        "4294967295",
        "4294967296",
        "-4294967296",
        "1e20",
        "255.0000001",
        "254.9999999",
        "100.000001",
        "99.9999999",
        "NaN",
        "Infinity",
        "-Infinity",
        "null",
        "true",
        "\"10\"",
        "[]",
        "{}",
        "[1e400]",
    ] {
        // Every numeric member, one at a time.
        let mut start = 0;
        while let Some(i) = base[start..].find(": ") {
            let at = start + i + 2;
            let end = base[at..].find([',', '\n']).map_or(base.len(), |e| at + e);
            h.feed(&format!("{}{v}{}", &base[..at], &base[end..]));
            start = at;
        }
        // Every number inside an array.
        for (i, _) in base.match_indices(|c: char| c.is_ascii_digit()) {
            if base[..i].ends_with("[") || base[..i].ends_with(", ") {
                let end = base[i..].find([',', ']']).map_or(base.len(), |e| i + e);
                h.feed(&format!("{}{v}{}", &base[..i], &base[end..]));
            }
        }
    }
    assert!(h.count > 1_000, "{}", h.count);
}

#[test]
fn very_long_strings_and_keys() {
    let mut h = Harness::new("long");
    for n in [1_000, 100_000, 1_000_000] {
        let long = "x".repeat(n);
        h.feed(&format!("{{\"{long}\": 1}}"));
        h.feed(&format!("{{\"Object\": {{\"type\": \"{long}\"}}}}"));
        h.feed(&format!("{{\"LightingModel\": \"{long}\"}}"));
        h.feed(&format!("{{\"Height\": {}}}", "9".repeat(n)));
        h.feed(&format!("{{\"Height\": 0.{}1}}", "0".repeat(n)));
        h.feed(&format!("{{\"Object\": {{\"{long}\": [1, 2, 3]}}}}"));
        h.feed(&format!("{{\"a\": \"{}\"}}", "\\u00e9".repeat(n / 6)));
        h.feed(&format!("{{\"a\": \"{}", "é".repeat(n)));
        h.feed(&format!("{{{}", " ".repeat(n)));
        h.feed(&format!("{{\n{}}}", "// comment\n".repeat(n / 10)));
        h.feed(&"\n".repeat(n));
        h.feed(&format!("{}{{}}", "\n".repeat(n)));
    }
    // Many members and many problems.
    let members: Vec<String> = (0..50_000).map(|i| format!("\"key{i}\": {i}")).collect();
    h.feed(&format!("{{{}}}", members.join(",")));
    let objects: Vec<&str> =
        vec!["{\"type\": \"cube\", \"ka\": -1, \"kd\": 9, \"postion\": 1}"; 5_000];
    h.feed(&format!("{{\"Object\": [{}]}}", objects.join(",")));
    // Over the size limit.
    h.feed(&format!(
        "{{\"a\": \"{}\"}}",
        "x".repeat(lightlab::io::MAX_BYTES)
    ));
    assert!(h.count > 30);
}
