// The scene being edited: its room, the object and the light the controls
// edit, the observer, and the light's position and intensity.
import { lab } from './state.js';
import { $ } from './dom.js';
import { CAT, find, defaultIntensity } from './catalogue.js';
import { get, put } from './scenefile.js';
import { round3 } from './numbers.js';

export function room() {
  const d = CAT.scene.room;
  return [get(lab.scene, 'Width', d), get(lab.scene, 'Height', d), get(lab.scene, 'Depth', d)]
    .map(Number);
}

// The list `name` of the scene (made a list if the file gave one entry).
export function listOf(name, make) {
  let v = get(lab.scene, name, undefined);
  if (v && typeof v === 'object' && !Array.isArray(v)) v = [v];
  if (!Array.isArray(v)) v = [];
  if (v.length === 0) v.push(make());
  put(lab.scene, name, v);
  return v;
}
// Entry `index` of the list `name` (the last one if there are fewer).
function entryOf(name, index, make) {
  const v = listOf(name, make);
  return v[Math.min(index, v.length - 1)];
}
const share = (s) => room().map((v, i) => v * s[i]);
export const newObject = () => ({ type: CAT.shapes[0].name });
export const newLight = () => ({ type: CAT.lights[0].name, position: share(CAT.scene.light_at) });
// The object and the light the controls edit (chosen in the Object and
// Light menus; the first of each to begin with).
export const object = () => entryOf('Object', lab.objectIndex, newObject);
export const light = () => entryOf('LightSource', lab.lightIndex, newLight);
export function observer() {
  let v = get(lab.scene, 'Observer', undefined);
  if (Array.isArray(v)) v = v[0];
  const pos = get(v, 'position', share(CAT.scene.observer_at));
  const target = share(CAT.scene.observer_looks_at);
  const dir = get(v, 'direction', [0, 1, 2].map((i) => target[i] - pos[i]));
  return { position: pos.map(Number), direction: dir.map(Number), fov: Number(get(v, 'fov', CAT.scene.fov)) };
}

export const lightTypeOf = () => (find('light', get(light(), 'type', '')) || CAT.lights[0]).name;
export const shapeOf = () => (find('shape', get(object(), 'type', '')) || CAT.shapes[0]).name;

export function lightPosition() {
  return get(light(), 'position', share(CAT.scene.light_at)).map(Number);
}
export function intensityOf() {
  const i = get(light(), 'intensity', defaultIntensity(lightTypeOf()));
  return Array.isArray(i) ? Math.max(...i.map(Number)) : Number(i);
}
export function setIntensity(v) {
  v = Math.max(0, Math.min(1000, v));
  v = Math.round(v * 1000) / 1000;
  const i = get(light(), 'intensity', null);
  if (Array.isArray(i)) {
    const m = Math.max(...i.map(Number));
    put(light(), 'intensity', m > 0 ? i.map((c) => Math.round((c * v / m) * 1000) / 1000) : [v, v, v]);
  } else {
    put(light(), 'intensity', v);
  }
}

// Point spot and directional lights at the object, if asked to.
export function aim() {
  const t = lightTypeOf();
  if (!$('aim').checked || (t !== 'spotlight' && t !== 'directional')) return;
  const p = lightPosition();
  const o = get(object(), 'position', room().map((v) => v / 2)).map(Number);
  const d = [0, 1, 2].map((i) => round3(o[i] - p[i]));
  if (d.some((c) => c !== 0)) put(light(), 'direction', d);
}
