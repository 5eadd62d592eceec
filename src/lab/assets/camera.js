// The camera of docs/MODELS.md#camera, to draw points of the room over the
// picture, and the vector maths it needs.
export const dotv = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const normalize = (a) => { const l = Math.hypot(...a) || 1; return a.map((c) => c / l); };

// The camera's forward, right and up vectors.
export function cameraBasis(dir) {
  const f = normalize(dir);
  const up = Math.abs(f[1]) > 1 - 1e-6 ? (f[1] > 0 ? [0, 0, -1] : [0, 0, 1]) : [0, 1, 0];
  const r = normalize(cross(f, up));
  return { f, r, u: cross(r, f) };
}
// Where `p` appears on a `w`×`h` picture (null behind the camera).
export function project(eye, dir, fov, w, h, p) {
  const { f, r, u } = cameraBasis(dir);
  const d = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
  const x = dotv(d, r); const y = dotv(d, u); const z = dotv(d, f);
  if (z <= 1e-4) return null;
  const t = Math.tan((fov * Math.PI / 180) / 2);
  const nx = x / (z * t * (w / h));
  const ny = y / (z * t);
  return [(nx + 1) / 2 * w, (1 - ny) / 2 * h];
}
