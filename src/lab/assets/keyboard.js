// The keyboard: the arrow keys and PageUp/PageDown move the light the
// controls edit (left, right, up, down, away and nearer, as the camera
// sees the room), p s d a choose its type, + and - its intensity, r resets;
// except in a control with keys of its own (see `keepsKey`).
import { put } from './scenefile.js';
import { aim, intensityOf, light, lightPosition, lightTypeOf, observer, room, setIntensity } from './scene.js';
import { fmt, round3 } from './numbers.js';
import { say } from './messages.js';
import { $ } from './dom.js';
import { changed } from './render.js';
import { reset, setLightType, syncControls } from './controls.js';

// The world axis (0 x, 2 z) and sign closest to a horizontal camera vector.
function horizontalAxis(v) {
  return Math.abs(v[0]) >= Math.abs(v[2]) ? [0, Math.sign(v[0]) || 1] : [2, Math.sign(v[2]) || 1];
}
function cameraAxes() {
  const f = observer().direction;
  const len = Math.hypot(f[0], f[2]);
  // right = f × up (up = +y): (−f.z, 0, f.x)
  const right = len > 1e-9 ? [-f[2], 0, f[0]] : [1, 0, 0];
  const fwd = len > 1e-9 ? [f[0], 0, f[2]] : [0, 0, -1];
  return { right: horizontalAxis(right), forward: horizontalAxis(fwd) };
}
const AXIS = ['x', 'y', 'z'];
const frame = $('frame');

function moveLight(axis, sign) {
  const r = room();
  const p = lightPosition();
  const step = Math.max(...r) / 40;
  const want = round3(p[axis] + sign * step);
  const got = Math.max(0, Math.min(r[axis], want));
  const wall = axis === 1 ? (sign < 0 ? 'floor' : 'ceiling') : 'wall';
  if (got !== want || got === p[axis]) {
    p[axis] = got;
    put(light(), 'position', p);
    aim();
    syncControls();
    say(`The light stopped at the ${wall} (${AXIS[axis]} = ${fmt(got)}): it cannot leave the room.`, 'warn');
    changed();
    return;
  }
  p[axis] = got;
  put(light(), 'position', p);
  aim();
  syncControls();
  const type = lightTypeOf();
  say(type === 'ambient'
    ? 'Light moved — an ambient light has no position, so the picture does not change.'
    : `Light at (${p.map((c) => fmt(round3(c))).join(', ')}).`);
  changed();
}

// The page's keys work wherever focus is, except where a control has keys
// of its own: a field that takes text (a number field included), a menu
// (its arrows, Page and letter keys choose) and a slider (its arrows and
// Page keys move it). There, Escape gives the keys back to the light.
function takesText(t) {
  if (!t || !t.closest) return false;
  if (t.closest('textarea, [contenteditable="true"]')) return true;
  const input = t.closest('input');
  return Boolean(input) && !['range', 'checkbox', 'radio', 'button', 'color', 'file'].includes(input.type);
}
const SLIDER_KEYS = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End']);
function keepsKey(t, key) {
  if (takesText(t) || (t && t.closest && t.closest('select'))) return true;
  const range = t && t.closest && t.closest('input[type="range"]');
  return Boolean(range) && SLIDER_KEYS.has(key);
}
document.addEventListener('keydown', (e) => {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  if (e.key === 'Escape' && e.target !== frame && keepsKey(e.target, 'ArrowLeft')) {
    frame.focus();
    say('The keys move the light again.');
    e.preventDefault();
    return;
  }
  if (keepsKey(e.target, e.key)) return;
  const axes = cameraAxes();
  let handled = true;
  switch (e.key) {
    case 'ArrowLeft': moveLight(axes.right[0], -axes.right[1]); break;
    case 'ArrowRight': moveLight(axes.right[0], axes.right[1]); break;
    case 'ArrowUp': moveLight(1, 1); break;
    case 'ArrowDown': moveLight(1, -1); break;
    case 'PageUp': moveLight(axes.forward[0], axes.forward[1]); break;
    case 'PageDown': moveLight(axes.forward[0], -axes.forward[1]); break;
    case 'p': case 'P': setLightType('point'); changed(); break;
    case 's': case 'S': setLightType('spotlight'); changed(); break;
    case 'd': case 'D': setLightType('directional'); changed(); break;
    case 'a': case 'A': setLightType('ambient'); changed(); break;
    case '+': case '=': brighter(1.25); break;
    case '-': case '_': brighter(0.8); break;
    case 'r': case 'R': reset(); break;
    default: handled = false;
  }
  if (handled) {
    e.preventDefault();
    e.stopPropagation();
  }
}, true);

function brighter(f) {
  const before = intensityOf();
  setIntensity(before > 0 ? before * f : (f > 1 ? 0.1 : 0));
  syncControls();
  say(`Light intensity ${fmt(intensityOf())}.`);
  changed();
}
