// The lab's lobe and energy view: for the lighting model shown and the
// material of the object the controls edit (or of the object clicked), the
// lobe in the plane of incidence, as a polar plot and as a graph, and the
// directional albedo curve with its sentence (POST /api/plots). A click on
// the picture plots the lobe at that point: its angle between N and L, and
// its V marked.
import { lab } from './state.js';
import { $ } from './dom.js';
import { post } from './messages.js';
const view = $('plots');

// The point explained last: incidence and view angle, and its object.
let at = null;

// At the evaluation of largest weight (the point itself under Phong and
// Flat shading, the nearest vertex under Gouraud): θi = acos(N·L) of the
// first light that has a direction; θo = acos(N·V), positive when V lies on
// the mirror side of N (its tangent part opposite L's).
function angles(ex) {
  const ev = (ex.evaluations || []).reduce((a, b) => (!a || b.weight > a.weight ? b : a), null);
  if (!ev) return null;
  const light = (ev.lights || []).find((l) => Array.isArray(l.L));
  if (!light) return null;
  const [N, V, L] = [ev.N, ev.V, light.L];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const clamp = (x) => Math.max(-1, Math.min(1, x));
  const nl = clamp(dot(N, L));
  const nv = clamp(dot(N, V));
  const tangent = (a, d) => a.map((x, k) => x - d * N[k]);
  const side = dot(tangent(L, nl), tangent(V, nv)) <= 0 ? 1 : -1;
  const deg = (r) => (r * 180) / Math.PI;
  const object = ex.surface && ex.surface.kind === 'object' ? ex.surface.object : null;
  return { incidence: deg(Math.acos(Math.max(0, nl))), view: side * deg(Math.acos(Math.max(0, nv))), object };
}

function request() {
  const req = { scene: lab.scene, object: lab.objectIndex || 0 };
  if (at) {
    req.incidence = Math.round(at.incidence * 100) / 100;
    req.view = Math.round(at.view * 100) / 100;
    if (at.object !== null) req.object = at.object;
  }
  return req;
}

let shownFor = null;
async function refresh() {
  if (!view.open) return;
  const req = request();
  const key = JSON.stringify(req);
  if (key === shownFor) return;
  shownFor = key;
  try {
    const res = await post('/api/plots', req);
    const answer = await res.json();
    if (!res.ok) {
      const rules = (answer.problems || []).map((p) => `${p.code}: ${p.rule}`).join('; ');
      throw new Error(rules || `the server answered ${res.status}`);
    }
    if (shownFor !== key) return;
    $('plot-lobe').innerHTML = answer.lobe;
    $('plot-cartesian').innerHTML = answer.cartesian;
    $('plot-albedo').innerHTML = answer.albedo;
    $('plot-solid').src = answer.solid;
    $('plots-summary').textContent = answer.summary;
    $('plots-object').textContent = `object ${req.object}`;
    $('plots-incidence').textContent = `${Math.round(answer.incidence * 10) / 10}°`
      + (req.view === undefined ? '' : `, V at ${Math.round(req.view * 10) / 10}°`);
    view.dataset.shown = answer.lighting;
  } catch (err) {
    shownFor = null;
    $('plots-summary').textContent = `No plots: ${err.message}`;
  }
}

view.addEventListener('toggle', refresh);
window.addEventListener('lightlab:drawn', refresh);
window.addEventListener('lightlab:explained', (e) => {
  at = angles(e.detail);
  refresh();
});
