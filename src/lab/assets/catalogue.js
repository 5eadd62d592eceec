// What the server knows about models, parameters, lights and shapes
// (GET /api/models): the menus, sliders and defaults are built from it, so
// the page repeats none of the server's names or defaults.
import { lab } from './state.js';
import { get, norm } from './scenefile.js';

export let CAT = null;
const byName = {};        // folded name or alias → { kind, value }
function learn(kind, value, names) {
  for (const n of names) byName[kind + ':' + norm(n)] = value;
}
export function catalogue(cat) {
  CAT = cat;
  for (const m of cat.lighting) learn('lighting', m, [m.title, m.name, ...m.aliases]);
  for (const s of cat.shading) learn('shading', s, [s]);
  for (const l of cat.lights) learn('light', l, [l.name]);
  learn('light', cat.lights.find((l) => l.name === 'spotlight'), ['spot']);
  for (const s of cat.shapes) learn('shape', s, [s.name]);
}
export const find = (kind, name) => byName[kind + ':' + norm(name || '')];
export const modelOf = () => find('lighting', get(lab.scene, 'LightingModel', CAT.scene.lighting))
  || find('lighting', CAT.scene.lighting);
export const lightingOf = () => modelOf().title;
export const shadingOf = () => find('shading', get(lab.scene, 'ShadingModel', CAT.scene.shading))
  || CAT.scene.shading;
export const defaultIntensity = (type) => find('light', type).intensity;
export const paramOf = (key) => CAT.params.find((p) => p.key === key);
// A parameter's default under the current lighting model (a model may
// have its own, as Half-Lambert's kd).
export function paramDefault(key) {
  const own = modelOf().defaults.find(([k]) => k === key);
  return own ? own[1] : paramOf(key).default;
}
// Model names as titles (any spelling the scene-file rules accept).
export const title = (name) => {
  const m = find('lighting', name);
  return m ? m.title : find('shading', name) || name;
};
