// The explained point's vectors drawn over the picture, projected with
// the camera of docs/MODELS.md#camera (N white, L amber, V cyan, R magenta, H green).
import { lab } from './state.js';
import { $ } from './dom.js';
import { CAT } from './catalogue.js';
import { get } from './scenefile.js';
import { observer } from './scene.js';
import { isNumArray } from './numbers.js';
import { project } from './camera.js';

export function drawOverlay(ex) {
  const svg = $('overlay');
  svg.innerHTML = '';
  const s = lab.shown;
  if (!s || !ex || !$('show-vectors').checked || lab.explainedScene !== s.scene) return;
  const evals = get(ex, 'evaluations', []);
  if (!Array.isArray(evals) || !evals.length) return;
  const ev = evals.reduce((a, b) => (Number(get(b, 'weight', 0)) > Number(get(a, 'weight', 0)) ? b : a));
  const p = get(ev, 'p', null);
  if (!isNumArray(p)) return;
  const scene = JSON.parse(s.scene);
  const obs = Array.isArray(get(scene, 'Observer', null)) ? get(scene, 'Observer')[0] : get(scene, 'Observer', {});
  const eye = get(ex, 'eye', observer().position);
  const dir = get(obs, 'direction', observer().direction);
  const fov = Number(get(obs, 'fov', CAT.scene.fov));
  const size = get(ex, 'size', [s.pw, s.ph]);
  const [pw, ph] = size;
  const { col, row } = lab.explainAt || { col: 0, row: 0 };
  svg.setAttribute('viewBox', `0 0 ${s.width} ${s.height}`);
  const ox = col * pw; const oy = row * ph;
  const p2 = project(eye, dir, fov, pw, ph, p);
  if (!p2) return;
  const len = Math.max(0.4, Number(get(ex, 'distance', 3)) * 0.12);
  const arrow = (v, colour, name) => {
    if (!isNumArray(v)) return;
    const q = project(eye, dir, fov, pw, ph, [0, 1, 2].map((i) => p[i] + v[i] * len));
    if (!q) return;
    const line = document.createElementNS('http://www.w3.org/2000/svg', 'line');
    line.setAttribute('x1', ox + p2[0]); line.setAttribute('y1', oy + p2[1]);
    line.setAttribute('x2', ox + q[0]); line.setAttribute('y2', oy + q[1]);
    line.setAttribute('stroke', colour);
    line.setAttribute('stroke-width', Math.max(1.5, s.width / 400));
    line.setAttribute('marker-end', 'url(#arrow-' + name + ')');
    svg.appendChild(line);
    const label = document.createElementNS('http://www.w3.org/2000/svg', 'text');
    label.setAttribute('x', ox + q[0] + 3); label.setAttribute('y', oy + q[1] - 3);
    label.setAttribute('fill', colour);
    label.textContent = name;
    svg.appendChild(label);
  };
  const defs = document.createElementNS('http://www.w3.org/2000/svg', 'defs');
  const COLOURS = { N: '#ffffff', L: '#ffb000', V: '#00e5ff', R: '#ff40ff', H: '#40ff40' };
  for (const [name, colour] of Object.entries(COLOURS)) {
    const m = document.createElementNS('http://www.w3.org/2000/svg', 'marker');
    m.setAttribute('id', 'arrow-' + name);
    m.setAttribute('viewBox', '0 0 10 10'); m.setAttribute('refX', '9'); m.setAttribute('refY', '5');
    m.setAttribute('markerWidth', '6'); m.setAttribute('markerHeight', '6'); m.setAttribute('orient', 'auto');
    const path = document.createElementNS('http://www.w3.org/2000/svg', 'path');
    path.setAttribute('d', 'M0,0 L10,5 L0,10 z');
    path.setAttribute('fill', colour);
    m.appendChild(path);
    defs.appendChild(m);
  }
  svg.appendChild(defs);
  arrow(get(ev, 'N', null), COLOURS.N, 'N');
  arrow(get(ev, 'V', null), COLOURS.V, 'V');
  const lights = get(ev, 'lights', []);
  const l0 = Array.isArray(lights) ? lights.find((l) => isNumArray(get(l, 'L', null))) : null;
  if (l0) {
    arrow(get(l0, 'L', null), COLOURS.L, 'L');
    const sv = get(l0, 'specular_vector', null);
    if (sv === 'R' || sv === 'H') arrow(get(l0, sv, null), COLOURS[sv], sv);
  }
}

$('show-vectors').addEventListener('change', () => drawOverlay(lab.explained));
