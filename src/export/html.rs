//! The standalone page: one HTML file that draws the scene with WebGL2,
//! as `lightlab render` does at that size, into a canvas of exactly that
//! many pixels, with the meshes, the uniform blocks and the shader code
//! embedded (nothing fetched from anywhere).

use base64::engine::general_purpose::STANDARD;
use base64::Engine;
use serde::Serialize;

use super::mesh::{surface_meshes, Layout};
use super::shader::GlslVersion;
use super::uniforms::{self, DepthRange};
use super::Export;

/// What the page's script reads: sizes, blocks and meshes as base64 of
/// little-endian bytes.
#[derive(Serialize)]
struct PageData<'a> {
    width: u32,
    height: u32,
    vertex_shader: &'a str,
    fragment_shader: &'a str,
    /// The attributes' names, in location order (each a vec3).
    attributes: Vec<&'static str>,
    /// The Frame block's bytes.
    frame: String,
    surfaces: Vec<SurfaceData>,
}

#[derive(Serialize)]
struct SurfaceData {
    name: String,
    /// The Material block's bytes.
    material: String,
    /// f32 vertex attributes, interleaved.
    vertices: String,
    /// u32 indices; empty for Flat shading's triangle list.
    indices: String,
    /// Vertices to draw.
    count: usize,
}

fn b64_f32(v: &[f32]) -> String {
    let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
    STANDARD.encode(bytes)
}

fn b64_u32(v: &[u32]) -> String {
    let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
    STANDARD.encode(bytes)
}

/// Text safe inside HTML.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page.
pub fn page(e: &Export) -> String {
    let (vert, frag) = e.glsl_version(GlslVersion::Es300);
    let layout = Layout::of(e.spec.shading);
    let meshes = surface_meshes(e.scene(), &e.geometry, layout);
    let surfaces = meshes
        .iter()
        .map(|m| SurfaceData {
            name: m.name.clone(),
            material: STANDARD.encode(uniforms::material_bytes(&e.materials[m.surface])),
            vertices: b64_f32(&m.vertices),
            indices: b64_u32(&m.indices),
            count: m.triangles * 3,
        })
        .collect();
    let data = PageData {
        width: e.camera.width,
        height: e.camera.height,
        vertex_shader: &vert,
        fragment_shader: &frag,
        attributes: layout.attributes().iter().map(|a| a.name).collect(),
        frame: STANDARD.encode(uniforms::frame_bytes(
            &e.camera,
            DepthRange::MinusOneToOne,
            e.gamma,
            &e.lights,
        )),
        surfaces,
    };
    // serde_json escapes no '<': keep "</script>" out of the script element.
    let json = serde_json::to_string(&data)
        .expect("the page data is plain strings and numbers")
        .replace("</", "<\\/");
    let d = e.spec.lighting.descriptor();
    let title = format!(
        "{} — {} lighting, {} shading",
        e.source,
        d.title,
        e.spec.shading.title()
    );
    let (w, h) = (e.camera.width, e.camera.height);
    fill(
        TEMPLATE,
        &[
            ("title", escape(&title)),
            ("width", w.to_string()),
            ("height", h.to_string()),
            ("vertex", escape(&vert)),
            ("fragment", escape(&frag)),
            ("data", json),
        ],
    )
}

/// `template` with each `{{key}}` replaced by its value, in one pass (so a
/// value is never read as a key).
fn fill(template: &str, values: &[(&str, String)]) -> String {
    let mut out =
        String::with_capacity(template.len() + values.iter().map(|v| v.1.len()).sum::<usize>());
    let mut rest = template;
    while let Some(start) = rest.find("{{") {
        out.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        match after.find("}}").and_then(|end| {
            let key = &after[..end];
            values
                .iter()
                .find(|(k, _)| *k == key)
                .map(|(_, v)| (end, v))
        }) {
            Some((end, v)) => {
                out.push_str(v);
                rest = &after[end + 2..];
            }
            None => {
                out.push_str("{{");
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

const TEMPLATE: &str = r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{{title}}</title>
<style>
  body { font: 15px/1.45 system-ui, sans-serif; margin: 1.5em; color: #222; background: #fafafa; }
  canvas { display: block; background: #000; }
  pre { background: #fff; border: 1px solid #ddd; padding: 0.8em; overflow: auto; font-size: 12px; }
  summary { cursor: pointer; font-weight: 600; margin-top: 1em; }
  #status { color: #a00; }
</style>
</head>
<body>
<h1>{{title}}</h1>
<p>Drawn by this browser's WebGL2 with the shaders below, the picture <code>lightlab render</code> draws at {{width}}×{{height}} pixels.
The formulas are those of lightlab's docs/MODELS.md.</p>
<canvas id="picture" width="{{width}}" height="{{height}}" style="width: {{width}}px; height: {{height}}px"></canvas>
<p id="status"></p>
<details>
<summary>Shader code</summary>
<h2>Vertex shader</h2>
<pre id="vertex-source">{{vertex}}</pre>
<h2>Fragment shader</h2>
<pre id="fragment-source">{{fragment}}</pre>
</details>
<script type="application/json" id="scene-data">{{data}}</script>
<script>
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("scene-data").textContent);
  const canvas = document.getElementById("picture");
  const status = document.getElementById("status");
  function fail(message) {
    status.textContent = message;
    document.body.dataset.drawn = "failed";
    throw new Error(message);
  }
  function bytes(b64) {
    const s = atob(b64);
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out;
  }
  const gl = canvas.getContext("webgl2", {
    antialias: false, alpha: false, depth: true, stencil: false,
    premultipliedAlpha: false, preserveDrawingBuffer: true,
  });
  if (!gl) fail("This browser has no WebGL2.");

  function compile(type, source) {
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) fail("Shader error: " + gl.getShaderInfoLog(s));
    return s;
  }
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl.VERTEX_SHADER, data.vertex_shader));
  gl.attachShader(program, compile(gl.FRAGMENT_SHADER, data.fragment_shader));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) fail("Link error: " + gl.getProgramInfoLog(program));
  gl.useProgram(program);

  // The uniform blocks: Frame at binding 0, Material at binding 1.
  function block(name, binding) {
    const index = gl.getUniformBlockIndex(program, name);
    if (index !== gl.INVALID_INDEX) gl.uniformBlockBinding(program, index, binding);
  }
  block("Frame", 0);
  block("Material", 1);
  function uniformBuffer(b64) {
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.UNIFORM_BUFFER, buffer);
    gl.bufferData(gl.UNIFORM_BUFFER, bytes(b64), gl.STATIC_DRAW);
    return buffer;
  }
  gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, uniformBuffer(data.frame));

  // One vertex array per surface; attributes interleaved, each a vec3.
  const stride = 12 * data.attributes.length;
  const surfaces = data.surfaces.map((s) => {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    const vbo = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
    gl.bufferData(gl.ARRAY_BUFFER, bytes(s.vertices), gl.STATIC_DRAW);
    data.attributes.forEach((_, location) => {
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, 3, gl.FLOAT, false, stride, 12 * location);
    });
    const indexed = s.indices.length > 0;
    if (indexed) {
      const ibo = gl.createBuffer();
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, bytes(s.indices), gl.STATIC_DRAW);
    }
    gl.bindVertexArray(null);
    return { vao, indexed, count: s.count, material: uniformBuffer(s.material) };
  });

  gl.viewport(0, 0, data.width, data.height);
  gl.clearColor(0, 0, 0, 1);
  gl.clearDepth(1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LESS);
  gl.enable(gl.CULL_FACE);
  gl.cullFace(gl.BACK);
  gl.frontFace(gl.CCW);
  for (const s of surfaces) {
    gl.bindBufferBase(gl.UNIFORM_BUFFER, 1, s.material);
    gl.bindVertexArray(s.vao);
    if (s.indexed) gl.drawElements(gl.TRIANGLES, s.count, gl.UNSIGNED_INT, 0);
    else gl.drawArrays(gl.TRIANGLES, 0, s.count);
  }
  gl.bindVertexArray(null);
  gl.finish();
  document.body.dataset.drawn = "true";
})();
</script>
</body>
</html>
"#;
