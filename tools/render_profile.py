#!/usr/bin/env python3
"""Where the milliseconds of `lightlab render` go.

Runs `lightlab render -v` many times per size and takes the median of each
phase it reports (thread pool start, scene, tessellation, drawing and PNG encoding, writing),
and measures the whole command's wall time with hyperfine (`apt-get install
hyperfine`), next to `lightlab --version` (process start and exit with
nothing to do). What the whole command takes beyond the phases is process
start (loading, argument parsing) and exit.

    cargo build --release
    python3 tools/render_profile.py              # 1280x720 and 800x600
    python3 tools/render_profile.py --runs 100 640x480

Not run by CI.
"""

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PHASES = ["threads", "scene", "tessellation", "drawing and PNG encoding", "writing", "total"]


def phases(binary, size, out, runs):
    got = {p: [] for p in PHASES}
    for _ in range(runs):
        err = subprocess.run(
            [binary, "render", "--size", size, "-o", out, "--force", "-v"],
            check=True, capture_output=True, text=True,
        ).stderr
        for p in PHASES:
            m = re.search(re.escape(p) + r" ([0-9.]+) ms", err)
            got[p].append(float(m.group(1)))
    return {p: statistics.median(v) for p, v in got.items()}


def wall(commands, runs):
    if not shutil.which("hyperfine"):
        sys.exit("hyperfine is needed for the wall times (apt-get install hyperfine)")
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run(
            ["hyperfine", "-N", "-w", "5", "-r", str(runs), "--export-json", f.name] + commands,
            check=True, stdout=subprocess.DEVNULL,
        )
        results = json.load(open(f.name))["results"]
    return [statistics.median(r["times"]) * 1e3 for r in results]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lightlab", default=os.path.join(ROOT, "target/release/lightlab"))
    ap.add_argument("--runs", type=int, default=60)
    ap.add_argument("sizes", nargs="*", default=["1280x720", "800x600"])
    args = ap.parse_args()
    out = os.path.join(tempfile.mkdtemp(), "profile.png")
    b = args.lightlab
    commands = [f"{b} render --size {s} -o {out} --force" for s in args.sizes] + [f"{b} --version"]
    walls = wall(commands, args.runs)
    print("| phase | " + " | ".join(args.sizes) + " |")
    print("|---|" + "---:|" * len(args.sizes))
    rows = [phases(b, s, out, args.runs) for s in args.sizes]
    for p in PHASES[:-1]:
        print(f"| {p} | " + " | ".join(f"{r[p]:.2f} ms" for r in rows) + " |")
    print("| in the process, from the thread pool to the file written | "
          + " | ".join(f"{r['total']:.2f} ms" for r in rows) + " |")
    print("| the rest: process start (loader, arguments) and exit | "
          + " | ".join(f"{w - r['total']:.2f} ms" for w, r in zip(walls, rows)) + " |")
    print("| **whole command, wall (hyperfine median)** | "
          + " | ".join(f"**{w:.2f} ms**" for w in walls[:-1]) + " |")
    print(f"\n`lightlab --version` (start and exit only): {walls[-1]:.2f} ms")


if __name__ == "__main__":
    main()
