// The lights of the picture on the page, drawn over it: a point or
// spotlight's position, a spotlight's cone, a directional light's
// direction (an arrow into the room's centre), each labelled with its
// number. Not drawn over a compare sheet.
import { lab } from './state.js';
import { $ } from './dom.js';
import { CAT } from './catalogue.js';
import { get } from './scenefile.js';
import { observer, room } from './scene.js';
import { cameraBasis, cross, dotv, normalize, project } from './camera.js';

export function drawGizmos() {
  const svg = $('gizmos');
  svg.innerHTML = '';
  const s = lab.shown;
  if (!s || !$('show-lights').checked || s.compare !== 'off') return;
  const scene = JSON.parse(s.scene);
  const obs = observer();
  const { position: eye, direction: dir } = obs;
  const fov = obs.fov;
  const [w, h] = [s.width, s.height];
  svg.setAttribute('viewBox', `0 0 ${w} ${h}`);
  const ns = 'http://www.w3.org/2000/svg';
  const add = (tag, attrs, text) => {
    const e = document.createElementNS(ns, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (text) e.textContent = text;
    svg.appendChild(e);
    return e;
  };
  const at = (p) => project(eye, dir, fov, w, h, p);
  // A segment cut where it passes behind the camera; its visible start.
  const { f } = cameraBasis(dir);
  const depth = (p) => dotv([p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]], f);
  const NEAR = 0.05;
  const segment = (a, b, attrs) => {
    let [da, db] = [depth(a), depth(b)];
    if (da < NEAR && db < NEAR) return null;
    const cut = (x, y, dx, dy) => { const t = (NEAR - dx) / (dy - dx); return x.map((c, i) => c + (y[i] - c) * t); };
    if (da < NEAR) { a = cut(a, b, da, db); da = NEAR; }
    if (db < NEAR) { b = cut(b, a, db, da); }
    const [p, q] = [at(a), at(b)];
    if (p && q) add('line', { x1: p[0], y1: p[1], x2: q[0], y2: q[1], ...attrs });
    return p;
  };
  const lights = get(scene, 'LightSource', []);
  const r = room();
  const centre = r.map((v) => v / 2);
  const reach = Math.hypot(...r) * 0.18;
  (Array.isArray(lights) ? lights : [lights]).forEach((l, k) => {
    const type = get(l, 'type', 'point');
    const colour = k === lab.lightIndex ? '#ffd23c' : '#bfc6d0';
    const d = normalize(get(l, 'direction', [0, -1, 0]).map(Number));
    if (type === 'directional') {
      const from = centre.map((c, i) => c - d[i] * reach * 1.5);
      segment(from, centre, { class: 'gizmo directional', stroke: colour, 'stroke-width': 2, 'marker-end': 'url(#gizmo-arrow)' });
      const q = at(from);
      if (q) add('text', { x: q[0] + 6, y: q[1] - 6, fill: colour, class: 'gizmo-label' }, `#${k} directional`);
      return;
    }
    if (type !== 'point' && type !== 'spotlight') return;
    const p = get(l, 'position', centre).map(Number);
    // The position, when it is in front of the camera.
    let q = depth(p) >= NEAR ? at(p) : null;
    if (q) add('circle', { class: `gizmo ${type}`, cx: q[0], cy: q[1], r: 6, fill: 'none', stroke: colour, 'stroke-width': 2 });
    if (type === 'spotlight') {
      // Four rays on the cone's edge and its axis, each `reach` long.
      const angle = Number(get(l, 'angle', CAT.scene.spot_angle)) * Math.PI / 180;
      const a = normalize(cross(d, Math.abs(d[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0]));
      const b = cross(d, a);
      const start = segment(p, p.map((c, i) => c + d[i] * reach), { class: 'gizmo cone-axis', stroke: colour, 'stroke-dasharray': '4 4' });
      q = q || start;
      for (const [sa, sb] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
        const e = d.map((c, i) => Math.cos(angle) * c + Math.sin(angle) * (sa * a[i] + sb * b[i]));
        segment(p, p.map((c, i) => c + e[i] * reach), { class: 'gizmo cone', stroke: colour, 'stroke-width': 1.5 });
      }
    }
    if (q) add('text', { x: q[0] + 9, y: q[1] - 9, fill: colour, class: 'gizmo-label' }, `#${k} ${type}`);
  });
  const defs = add('defs', {});
  const m = document.createElementNS(ns, 'marker');
  for (const [k, v] of Object.entries({ id: 'gizmo-arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7, orient: 'auto' })) m.setAttribute(k, v);
  const path = document.createElementNS(ns, 'path');
  path.setAttribute('d', 'M0,0 L10,5 L0,10 z');
  path.setAttribute('fill', '#ffd23c');
  m.appendChild(path);
  defs.appendChild(m);
}
$('show-lights').addEventListener('change', drawGizmos);
