#!/usr/bin/env python3
"""Mesa's llvmpipe and lightlab, side by side, on the same frame.

Draws the triangles of a `lightlab bench` case (exported by the
`export_frame` example: the same vertices, vertex normals, materials, lights
and camera) with OpenGL on llvmpipe, Mesa's software rasteriser, through a
headless EGL context: per-pixel Blinn-Phong on the interpolated world
position and normal, depth test, back-face culling, into an RGBA8 framebuffer
of the case's size. Each frame is clear + draw + glFinish; the figure is the
median. In the same session it runs `lightlab bench` on the same cases (2
threads; widest lanes and AVX2 lanes) and prints one table. It also checks
that the two pictures agree (mean difference per channel, share of pixels
within 2 levels), so the frame really is the same work.

Not run by CI. Needs Debian's Mesa (libegl1, libegl-mesa0, libgl1-mesa-dri)
and, from pip, moderngl and numpy:

    python3 -m venv .venv-llvmpipe && .venv-llvmpipe/bin/pip install moderngl numpy
    cargo build --release --example export_frame
    .venv-llvmpipe/bin/python tools/llvmpipe/compare.py

llvmpipe uses LP_NUM_THREADS rasteriser threads; the script sets it to 2 (the
bench's threads) unless it is already set.
"""

import argparse
import json
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import zlib

os.environ.setdefault("LP_NUM_THREADS", "2")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import moderngl  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

VERTEX = """
#version 330
uniform vec3 eye;
uniform vec3 cam_right;
uniform vec3 cam_up;
uniform vec3 cam_forward;
uniform float sx;
uniform float sy;
uniform float near;
uniform float far;
in vec3 in_position;
in vec3 in_normal;
out vec3 v_position;
out vec3 v_normal;
void main() {
    vec3 d = in_position - eye;
    vec3 c = vec3(dot(d, cam_right), dot(d, cam_up), dot(d, cam_forward));
    float z = (c.z * (far + near) - 2.0 * far * near) / (far - near);
    gl_Position = vec4(c.x * sx, c.y * sy, z, c.z);
    v_position = in_position;
    v_normal = in_normal;
}
"""

FRAGMENT_HEAD = """
#version 330
uniform vec3 eye;
uniform vec3 l_position[MAX_LIGHTS];
uniform vec3 l_direction[MAX_LIGHTS];
uniform vec3 l_radiance[MAX_LIGHTS];
uniform float l_cos_outer[MAX_LIGHTS];
uniform float l_cone_scale[MAX_LIGHTS];
uniform vec3 m_base;
uniform vec3 m_spec;
uniform vec3 m_k;  // ka, kd, ks
uniform int m_alpha;
in vec3 v_position;
in vec3 v_normal;
out vec4 colour;

vec3 unit_or_zero(vec3 v) {
    float l2 = dot(v, v);
    return l2 > 0.0 ? v * inversesqrt(l2) : vec3(0.0);
}

// max(0, x)^alpha by repeated squaring, as lightlab computes it.
float power(float x) {
    float base = max(x, 0.0);
    float result = 1.0;
    for (int e = m_alpha; e > 0; e >>= 1) {
        if ((e & 1) == 1) result *= base;
        base *= base;
    }
    return result;
}

void main() {
    vec3 n = unit_or_zero(v_normal);
    vec3 p = v_position;
    vec3 v = unit_or_zero(eye - p);
    vec3 sum = vec3(0.0);
"""

FRAGMENT_TAIL = """
    colour = vec4(clamp(sum, 0.0, 1.0), 1.0);
}
"""


def fragment_shader(lights):
    """Per-pixel Blinn-Phong (docs/MODELS.md#blinn-phong) for these lights, each one's kind and
    falloff compiled in (as lightlab's lanes branch on them per register,
    not per pixel): straight-line code, which is what llvmpipe runs best."""
    body = []
    for i, l in enumerate(lights):
        rad = f"l_radiance[{i}]"
        if l["kind"] == 3:
            body.append(f"    sum += m_k.x * m_base * {rad};")
            continue
        body.append("    {")
        if l["kind"] == 2:
            body.append(f"        vec3 l = -l_direction[{i}];\n        float scale = 1.0;")
        else:
            body.append(f"        vec3 to_light = l_position[{i}] - p;")
            body.append("        float d2 = dot(to_light, to_light);")
            body.append("        float r = inversesqrt(d2);")
            body.append("        vec3 l = to_light * r;")
            scale = {2: "r * r", 1: "r", 0: "1.0"}[l["falloff"]]
            body.append(f"        float scale = d2 > 1e-12 ? {scale} : 0.0;")
            if l["kind"] == 1:
                body.append(
                    f"        scale *= clamp((-dot(l, l_direction[{i}]) - l_cos_outer[{i}]) * l_cone_scale[{i}], 0.0, 1.0);"
                )
        body.append("        float ndl = dot(n, l);")
        body.append("        vec3 h = unit_or_zero(l + v);")
        body.append("        float s = power(dot(n, h));")
        body.append(f"        vec3 specular = ndl > 0.0 ? m_k.z * m_spec * {rad} * (s * scale) : vec3(0.0);")
        body.append(
            f"        sum += m_k.x * m_base * {rad} * scale + m_k.y * m_base * {rad} * (max(ndl, 0.0) * scale) + specular;"
        )
        body.append("    }")
    head = FRAGMENT_HEAD.replace("MAX_LIGHTS", str(max(1, len(lights))))
    return head + "\n".join(body) + FRAGMENT_TAIL


def export(label, exporter):
    out = tempfile.NamedTemporaryFile(suffix=".json", delete=False).name
    subprocess.run([exporter, label, out], check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        frame = json.load(f)
    os.unlink(out)
    return frame


class Peer:
    """One case drawn by OpenGL."""

    def __init__(self, ctx, frame):
        self.ctx = ctx
        w, h = frame["width"], frame["height"]
        cam = frame["camera"]
        lights = frame["lights"]
        prog = ctx.program(vertex_shader=VERTEX, fragment_shader=fragment_shader(lights))
        prog["eye"].value = tuple(cam["eye"])
        prog["cam_right"].value = tuple(cam["right"])
        prog["cam_up"].value = tuple(cam["up"])
        prog["cam_forward"].value = tuple(cam["forward"])
        prog["sx"].value = 1.0 / (cam["tan_half_fov"] * cam["aspect"])
        prog["sy"].value = 1.0 / cam["tan_half_fov"]
        prog["near"].value = cam["near"]
        prog["far"].value = 100.0
        for key in ("position", "direction", "radiance", "cos_outer", "cone_scale"):
            if "l_" + key in prog:
                values = [tuple(l[key]) if isinstance(l[key], list) else l[key] for l in lights]
                u = prog["l_" + key]
                u.value = values if u.array_length > 1 else values[0]
        pos = np.array(frame["positions"], dtype="f4").reshape(-1, 3)
        nor = np.array(frame["normals"], dtype="f4").reshape(-1, 3)
        vbo = ctx.buffer(np.hstack([pos, nor]).astype("f4").tobytes())
        # The triangles come surface by surface: one draw per surface, its
        # material in uniforms.
        tris = np.array(frame["triangles"], dtype="u4").reshape(-1, 3)
        surface = np.array(frame["surface"], dtype="u4")[tris[:, 0]]
        order = np.argsort(surface, kind="stable")
        tris, surface = tris[order], surface[order]
        ibo = ctx.buffer(tris.tobytes())
        self.vao = ctx.vertex_array(
            prog, [(vbo, "3f 3f", "in_position", "in_normal")], ibo, index_element_size=4
        )
        self.draws = []
        for i, m in enumerate(frame["materials"]):
            (where,) = np.nonzero(surface == i)
            if len(where):
                self.draws.append((m, int(where[0]) * 3, len(where) * 3))
        self.prog = prog
        self.fbo = ctx.framebuffer(
            color_attachments=[ctx.renderbuffer((w, h), 4)],
            depth_attachment=ctx.depth_renderbuffer((w, h)),
        )
        self.size = (w, h)

    def frame(self):
        ctx = self.ctx
        self.fbo.use()
        ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        ctx.front_face = "ccw"
        ctx.cull_face = "back"
        self.fbo.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
        prog = self.prog
        for m, first, count in self.draws:
            prog["m_base"].value = tuple(m["base"])
            prog["m_spec"].value = tuple(m["spec"])
            prog["m_k"].value = (m["ka"], m["kd"], m["ks"])
            prog["m_alpha"].value = m["alpha"]
            self.vao.render(moderngl.TRIANGLES, vertices=count, first=first)
        ctx.finish()

    def time(self, warmup, frames):
        for _ in range(warmup):
            self.frame()
        times = []
        for _ in range(frames):
            t = time.perf_counter()
            self.frame()
            times.append((time.perf_counter() - t) * 1e3)
        times.sort()
        return statistics.median(times), times[min(len(times) - 1, int(len(times) * 0.95))]

    def picture(self):
        w, h = self.size
        rgb = np.frombuffer(self.fbo.read(components=3, alignment=1), dtype="u1").reshape(h, w, 3)
        return rgb[::-1]


def read_png_rgb(path):
    """Decodes an 8-bit RGB PNG (any filter) with zlib and numpy."""
    data = open(path, "rb").read()
    i, idat, w, h = 8, b"", 0, 0
    while i < len(data):
        n = struct.unpack(">I", data[i : i + 4])[0]
        kind = data[i + 4 : i + 8]
        if kind == b"IHDR":
            w, h = struct.unpack(">II", data[i + 8 : i + 16])
        elif kind == b"IDAT":
            idat += data[i + 8 : i + 8 + n]
        i += 12 + n
    raw = np.frombuffer(zlib.decompress(idat), dtype="u1").reshape(h, 3 * w + 1)
    out = np.zeros((h, 3 * w), dtype="u1")
    for y in range(h):
        f, row = raw[y, 0], raw[y, 1:].astype(np.int32)
        prev = out[y - 1].astype(np.int32) if y else np.zeros(3 * w, np.int32)
        if f == 0:
            cur = row
        elif f == 2:
            cur = (row + prev) & 255
        else:
            cur = np.zeros(3 * w, np.int32)
            for x in range(3 * w):
                a = cur[x - 3] if x >= 3 else 0
                b, c = prev[x], (prev[x - 3] if x >= 3 else 0)
                if f == 1:
                    pred = a
                elif f == 3:
                    pred = (a + b) // 2
                else:
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[x] = (row[x] + pred) & 255
        out[y] = cur.astype("u1")
    return out.reshape(h, w, 3)


def lightlab_bench(binary, only, isa, frames):
    cmd = [binary, "bench", "--json", "--only", only, "--frames", str(frames)]
    if isa:
        cmd += ["--isa", isa]
    rows = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    return rows[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lightlab", default=os.path.join(ROOT, "target/release/lightlab"))
    ap.add_argument("--exporter", default=os.path.join(ROOT, "target/release/examples/export_frame"))
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds; the median of their medians")
    ap.add_argument("cases", nargs="*", default=["default phong blinn-phong 1280x720", "default phong blinn-phong 640x480"])
    args = ap.parse_args()

    ctx = moderngl.create_standalone_context(backend="egl")
    renderer = ctx.info["GL_RENDERER"]
    print(f"OpenGL: {renderer}, {ctx.info['GL_VERSION']}; LP_NUM_THREADS={os.environ['LP_NUM_THREADS']}")
    if "llvmpipe" not in renderer:
        sys.exit("not llvmpipe: the comparison is with Mesa's software rasteriser")

    rows = []
    for label in args.cases:
        frame = export(label, args.exporter)
        peer = Peer(ctx, frame)
        w, h = peer.size
        # The pictures must agree for the timings to compare the same work.
        png = tempfile.NamedTemporaryFile(suffix=".png", delete=False).name
        subprocess.run(
            [args.lightlab, "render", "--size", f"{w}x{h}", "--shading", "phong",
             "--lighting", "blinn-phong", "-o", png, "--force"],
            check=True, stdout=subprocess.DEVNULL,
        )
        ours = read_png_rgb(png).astype(np.int32)
        os.unlink(png)
        peer.frame()
        theirs = peer.picture().astype(np.int32)
        diff = np.abs(ours - theirs)
        close = float(np.mean(np.max(diff, axis=2) <= 2))
        gl, wide, avx2 = [], [], []
        for _ in range(args.rounds):
            gl.append(peer.time(10, args.frames))
            wide.append(lightlab_bench(args.lightlab, label, None, args.frames))
            avx2.append(lightlab_bench(args.lightlab, label, "avx2", args.frames))
        med = lambda xs: statistics.median(xs)  # noqa: E731
        rows.append({
            "case": label,
            "llvmpipe_ms": med([g[0] for g in gl]),
            "llvmpipe_p95_ms": med([g[1] for g in gl]),
            "lightlab_ms": med([r["median_ms"] for r in wide]),
            "lightlab_lanes": wide[0]["instruction_set"],
            "lightlab_avx2_ms": med([r["median_ms"] for r in avx2]),
            "mean_diff": float(diff.mean()),
            "within_2": close,
        })

    print()
    print("| case | llvmpipe (p95) | lightlab, widest lanes | lightlab, AVX2 lanes | lightlab / llvmpipe | pictures |")
    print("|---|---:|---:|---:|---:|---|")
    for r in rows:
        print(
            f"| {r['case']} | {r['llvmpipe_ms']:.2f} ms ({r['llvmpipe_p95_ms']:.2f}) "
            f"| {r['lightlab_ms']:.2f} ms ({r['lightlab_lanes']}) | {r['lightlab_avx2_ms']:.2f} ms "
            f"| {r['lightlab_ms'] / r['llvmpipe_ms']:.2f}× / {r['lightlab_avx2_ms'] / r['llvmpipe_ms']:.2f}× "
            f"| mean difference {r['mean_diff']:.3f}/255, {100 * r['within_2']:.1f}% of pixels within 2 |"
        )


if __name__ == "__main__":
    main()
