//! `lightlab bench`: the speed-target scenes, measured in-process.

use clap::Args;
use lightlab::bench::{measure_with, scaling_cases, target_cases, Case, Measurement};
use lightlab::render::InstructionSet;

// Arguments of `lightlab bench` (a plain comment: see `Command`).
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print a JSON array, one object per case.
    #[arg(long)]
    pub json: bool,
    /// Frames measured per case (after warm-up), at least 1.
    #[arg(long, default_value_t = 50, value_parser = at_least_one)]
    pub frames: usize,
    /// Also run the scaling grid (4 sizes × 3 triangle counts).
    #[arg(long)]
    pub scaling: bool,
    /// Worker threads, at least 1 (default: one per core).
    #[arg(long, value_parser = at_least_one)]
    pub threads: Option<usize>,
    /// Run only the cases whose "scene shading lighting WIDTHxHEIGHT" contains this text.
    #[arg(long)]
    pub only: Option<String>,
    /// Lanes' instruction set: baseline, avx2 or avx512 (default: the
    /// widest this CPU has; a wider one than it has falls back to that).
    #[arg(long, value_parser = parse_isa)]
    pub isa: Option<InstructionSet>,
}

fn at_least_one(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(0) => Err("must be at least 1".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(format!("{s:?} is not a whole number: {e}")),
    }
}

fn parse_isa(s: &str) -> Result<InstructionSet, String> {
    InstructionSet::ALL
        .into_iter()
        .find(|i| i.name() == s)
        .ok_or_else(|| format!("{s:?} is not one of baseline, avx2, avx512"))
}

/// Runs `lightlab bench`: on rayon's global pool, or on a pool of
/// `--threads` workers.
pub fn run(args: BenchArgs) -> i32 {
    let Some(n) = args.threads else {
        return measure(&args);
    };
    match super::pool::builder().num_threads(n).build() {
        Ok(pool) => pool.install(|| measure(&args)),
        Err(e) => {
            errln!("cannot start {n} threads: {e}");
            1
        }
    }
}

/// Measures the cases `args` asks for and prints them.
fn measure(args: &BenchArgs) -> i32 {
    let mut cases = target_cases();
    if args.scaling {
        cases.extend(scaling_cases());
    }
    if let Some(only) = &args.only {
        let labels: Vec<String> = cases.iter().map(|c| c.label()).collect();
        cases.retain(|c| c.label().contains(only.as_str()));
        if cases.is_empty() {
            let e = lightlab::Error::one(
                lightlab::Problem::new(
                    lightlab::ErrorCode::InvalidOption,
                    format!("matches none of the cases: {}", labels.join("; ")),
                )
                .field("--only")
                .value(only.as_str()),
            );
            return super::report(&e);
        }
    }
    let mut results: Vec<Measurement> = Vec::new();
    // Each name column as wide as its header or its longest entry.
    let width = |header: &str, entry: &dyn Fn(&Case) -> String| {
        cases
            .iter()
            .map(|c| entry(c).chars().count())
            .chain([header.chars().count()])
            .max()
            .unwrap_or(0)
    };
    let (ws, wh, wl) = (
        width("scene", &|c| c.name.clone()),
        width("shading", &|c| c.shading().name().to_string()),
        width("lighting", &|c| c.lighting().name().to_string()),
    );
    if !args.json {
        outln!(
            "{:<ws$} {:<wh$} {:<wl$} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>3} lanes",
            "scene",
            "shading",
            "lighting",
            "size",
            "tris",
            "median",
            "p95",
            "Mpx/s",
            "Mtri/s",
            "thr"
        );
    }
    for case in &cases {
        match measure_with(
            case,
            10,
            args.frames,
            args.isa.unwrap_or(lightlab::render::Cpu::detect().isa()),
        ) {
            Ok(m) => {
                if !args.json {
                    outln!(
                        "{:<ws$} {:<wh$} {:<wl$} {:>9} {:>9} {:>7.2}ms {:>7.2}ms {:>9.1} {:>8.1} {:>3} {}",
                        m.scene,
                        m.shading,
                        m.lighting,
                        format!("{}x{}", m.width, m.height),
                        m.triangles,
                        m.median_ms,
                        m.p95_ms,
                        m.mpixel_per_s,
                        m.mtriangles_per_s,
                        m.threads,
                        m.instruction_set
                    );
                }
                results.push(m);
            }
            Err(e) => return super::report(&e),
        }
    }
    if args.json {
        match serde_json::to_string_pretty(&results) {
            Ok(s) => outln!("{s}"),
            Err(e) => {
                errln!("{e}");
                return 1;
            }
        }
    }
    0
}
