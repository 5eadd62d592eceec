//! `lightlab bench` as a user runs it: the JSON fields the speed issue
//! asks for, the case filter, the instruction-set choice and its errors.
//! (Times are printed, never asserted: machines here are shared.)

mod common;

use std::process::Output;

use common::{root, run};

fn bench(args: &[&str]) -> Output {
    run(root(), &[&["bench"], args].concat())
}

fn json(o: &Output) -> Vec<serde_json::Value> {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON array")
}

#[test]
fn json_has_one_object_per_case_with_the_fields_asked_for() {
    let o = bench(&[
        "--json",
        "--frames",
        "3",
        "--only",
        "default phong blinn-phong 640x480",
    ]);
    let cases = json(&o);
    assert_eq!(cases.len(), 1, "{cases:?}");
    let c = &cases[0];
    assert_eq!(c["scene"], "default");
    assert_eq!(c["shading"], "phong");
    assert_eq!(c["lighting"], "blinn-phong");
    assert_eq!(c["width"], 640);
    assert_eq!(c["height"], 480);
    // The default scene: the 4,096-triangle sphere's mesh plus the room.
    assert_eq!(c["triangles"], 10_880);
    assert_eq!(c["frames"], 3);
    let (median, p95) = (
        c["median_ms"].as_f64().unwrap(),
        c["p95_ms"].as_f64().unwrap(),
    );
    assert!(median > 0.0 && p95 >= median, "{c}");
    assert!(c["threads"].as_u64().unwrap() >= 1);
    let isa = c["instruction_set"].as_str().unwrap();
    assert!(["baseline", "avx2", "avx512"].contains(&isa), "{isa}");
}

#[test]
fn there_is_a_row_per_lighting_model() {
    // The default scene at 1280×720 with Phong shading, once per model.
    let o = bench(&["--json", "--frames", "1", "--only", "default phong"]);
    let rows: Vec<(String, u64)> = json(&o)
        .iter()
        .filter(|c| c["width"] == 1280)
        .map(|c| {
            (
                c["lighting"].as_str().unwrap().to_string(),
                c["height"].as_u64().unwrap(),
            )
        })
        .collect();
    let names: Vec<&str> = lightlab::scene::LightingModel::ALL
        .iter()
        .map(|m| m.name())
        .collect();
    let mut got: Vec<&str> = rows.iter().map(|(l, _)| l.as_str()).collect();
    got.sort();
    let mut want = names.clone();
    want.sort();
    assert_eq!(got, want);
    assert!(rows.iter().all(|(_, h)| *h == 720));
}

#[test]
fn the_instruction_set_can_be_chosen_and_a_wrong_name_is_an_error() {
    let o = bench(&[
        "--json",
        "--frames",
        "2",
        "--only",
        "default flat",
        "--isa",
        "baseline",
        "--threads",
        "1",
    ]);
    let cases = json(&o);
    assert_eq!(cases.len(), 1);
    assert_eq!(cases[0]["instruction_set"], "baseline");
    assert_eq!(cases[0]["shading"], "flat");
    assert_eq!(cases[0]["threads"], 1);

    let bad = bench(&["--isa", "avx1024"]);
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("--isa") && err.contains("avx1024"), "{err}");
    assert!(err.contains("baseline, avx2, avx512"), "{err}");
}

#[test]
fn the_table_names_every_column() {
    let o = bench(&["--frames", "2", "--only", "default flat"]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    let mut lines = out.lines();
    let head = lines.next().unwrap();
    for col in [
        "scene", "shading", "lighting", "size", "median", "p95", "Mpx/s", "thr", "lanes",
    ] {
        assert!(head.contains(col), "{head}");
    }
    let row = lines.next().unwrap();
    assert!(
        row.starts_with("default") && row.contains("1280x720"),
        "{row}"
    );
}

/// Where each whitespace-separated field of `line` starts and ends.
fn fields(line: &str) -> Vec<(usize, usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in line.char_indices().chain([(line.len(), ' ')]) {
        match (c == ' ', start) {
            (false, None) => start = Some(i),
            (true, Some(s)) => {
                out.push((s, i, &line[s..i]));
                start = None;
            }
            (false, Some(_)) | (true, None) => {}
        }
    }
    out
}

#[test]
fn the_columns_hold_the_longest_names_in_line() {
    // The longest lighting model's name, 22 characters.
    let o = bench(&[
        "--frames",
        "1",
        "--only",
        "default phong normalized-blinn-phong",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    let mut lines = out.lines();
    let head = fields(lines.next().unwrap());
    let rows: Vec<&str> = lines.collect();
    assert!(!rows.is_empty());
    for row in rows {
        let row = fields(row);
        assert_eq!(row[2].2, "normalized-blinn-phong", "{row:?}");
        // scene, shading and lighting start under their headers; size ends
        // under its header (it is right-aligned).
        for k in 0..3 {
            assert_eq!(row[k].0, head[k].0, "{:?} under {:?}", row[k], head[k]);
        }
        assert_eq!(row[3].1, head[3].1, "{:?} under {:?}", row[3], head[3]);
    }
}
