// The controls: menus and sliders built from the catalogue, set from the
// scene (scene → controls) and editing it (controls → scene).
import { lab } from './state.js';
import { $, el } from './dom.js';
import { CAT, find, lightingOf, modelOf, paramDefault, shadingOf, defaultIntensity } from './catalogue.js';
import { clone, get, put, remove } from './scenefile.js';
import {
  aim, intensityOf, light, lightPosition, lightTypeOf, listOf, newLight, newObject, object, room,
  setIntensity, shapeOf,
} from './scene.js';
import { fmt, fromLog, hex, round3, toLog, unhex } from './numbers.js';
import { clearProblems, say } from './messages.js';
import { changed } from './render.js';

// A menu of the scene's objects or lights, `#k type`, on entry `index`.
function fillPick(id, list, index) {
  const sel = $(id);
  const items = list.map((e, k) => `#${k} ${get(e, 'type', '?')}`);
  if (sel.options.length !== items.length || items.some((t, k) => sel.options[k].textContent !== t)) {
    sel.innerHTML = '';
    items.forEach((t, k) => sel.appendChild(new Option(t, String(k))));
  }
  sel.value = String(Math.min(index, list.length - 1));
  sel.disabled = list.length < 2;
}

export function syncControls() {
  fillPick('object-pick', listOf('Object', newObject), lab.objectIndex);
  fillPick('light-pick', listOf('LightSource', newLight), lab.lightIndex);
  $('lighting').value = lightingOf();
  $('shading').value = shadingOf();
  $('compare').value = lab.compare;
  const o = object();
  const shape = shapeOf();
  $('shape').value = shape;
  fillDetail(shape, get(o, 'detail', null));
  // The first rule is the default: a scene leaves it out.
  $('normals').value = get(o, 'normals', CAT.normals[0].name);
  // The current model's parameters, each at the object's value or its default.
  const model = modelOf();
  $('model-note').textContent = model.summary[0].toUpperCase() + model.summary.slice(1) + '.';
  $('model-doc').textContent = model.doc;
  for (const p of CAT.params) {
    const row = $(p.key + '-row');
    row.hidden = !model.params.includes(p.key);
    const v = get(o, p.key, paramDefault(p.key));
    if (p.kind === 'colour') {
      $(p.key).value = hex(v);
    } else {
      $(p.key).value = logScale(p) ? toLog(Number(v)) : Number(v);
      $(p.key + '-out').textContent = fmt(Number(v));
    }
  }

  const l = light();
  const type = lightTypeOf();
  $('light-type').value = type;
  $('light_colour').value = hex(get(l, 'light_colour', [255, 255, 255]));
  const inten = intensityOf();
  $('intensity').value = toLog(inten);
  $('intensity-out').textContent = fmt(inten);
  const angle = Number(get(l, 'angle', CAT.scene.spot_angle));
  $('angle').value = angle;
  $('angle-out').textContent = fmt(angle) + '°';
  $('angle').disabled = type !== 'spotlight';
  const r = room();
  const p = lightPosition();
  ['lx', 'ly', 'lz'].forEach((id, i) => {
    $(id).max = r[i];
    $(id).step = r[i] / 200;
    $(id).value = p[i];
    $(id + '-out').textContent = fmt(round3(p[i]));
    $(id).disabled = type === 'ambient' || type === 'directional' && !$('aim').checked;
  });
}

function fillDetail(shape, detail) {
  const sel = $('detail');
  const s = find('shape', shape);
  // Halvings and doublings of the default, within the shape's limits.
  const d = { def: s.detail, choices: [] };
  for (let k = -3; k <= 2; k++) {
    const c = Math.round(s.detail * 2 ** k);
    if (c >= s.min_detail && c <= s.max_detail && !d.choices.includes(c)) d.choices.push(c);
  }
  sel.innerHTML = '';
  const add = (value, text) => {
    const opt = document.createElement('option');
    opt.value = value;
    opt.textContent = text;
    sel.appendChild(opt);
  };
  add('', `Shape's default (${d.def})`);
  const choices = d.choices.slice();
  if (detail !== null && !choices.includes(Number(detail))) choices.push(Number(detail));
  choices.sort((a, b) => a - b).forEach((c) => add(String(c), String(c)));
  sel.value = detail === null ? '' : String(detail);
}


function onInput(id, fn) {
  $(id).addEventListener('input', (e) => {
    fn(e.target.value, e.target);
    changed();
  });
}

onInput('lighting', (v) => { put(lab.scene, 'LightingModel', v); syncControls(); });
onInput('shading', (v) => put(lab.scene, 'ShadingModel', v));
onInput('compare', (v) => { lab.compare = v; });
onInput('channel', (v) => { lab.channel = v; });
$('one-light').addEventListener('change', () => { lab.oneLight = $('one-light').checked; changed(); });
onInput('size', (v) => { lab.size = v.split('x').map(Number); });
onInput('shape', (v) => {
  put(object(), 'type', v);
  remove(object(), 'detail');
  fillDetail(v, null);
});
onInput('normals', (v) => {
  if (v === CAT.normals[0].name) remove(object(), 'normals');
  else put(object(), 'normals', v);
});
onInput('detail', (v) => {
  if (v === '') remove(object(), 'detail');
  else put(object(), 'detail', Number(v));
});
// An integer parameter with a wide range (alpha) gets a logarithmic slider.
const logScale = (p) => p.kind === 'integer' && p.max >= 100;

// One control per material parameter, from the catalogue; those the
// current model does not read are hidden.
export function buildParams() {
  const box = $('params');
  box.innerHTML = '';
  const colours = el('div', 'colours');
  for (const p of CAT.params) {
    if (p.kind === 'colour') {
      const label = el('label', null, titleOf(p) + ' ');
      label.id = p.key + '-row';
      label.title = p.doc;
      const input = el('input');
      input.type = 'color';
      input.id = p.key;
      label.appendChild(input);
      colours.appendChild(label);
      input.addEventListener('input', () => { put(object(), p.key, unhex(input.value)); changed(); });
      continue;
    }
    const row = el('div', 'slider');
    row.id = p.key + '-row';
    const label = el('label', null, titleOf(p));
    label.htmlFor = p.key;
    label.title = p.doc;
    const input = el('input');
    input.type = 'range';
    input.id = p.key;
    if (logScale(p)) {
      input.min = 0; input.max = 1000; input.step = 1;
      input.title = `${p.min}–${p.max} on a logarithmic scale`;
    } else {
      input.min = p.min; input.max = p.max;
      input.step = p.kind === 'integer' ? 1 : (p.max - p.min) / 100;
    }
    const out = el('output');
    out.id = p.key + '-out';
    out.htmlFor = p.key;
    row.append(label, input, out);
    box.appendChild(row);
    input.addEventListener('input', () => {
      let v = Number(input.value);
      if (logScale(p)) v = Math.round(fromLog(v));
      else if (p.kind === 'integer') v = Math.round(v);
      else v = Math.round(v * 10000) / 10000;
      put(object(), p.key, v);
      out.textContent = fmt(v);
      changed();
    });
  }
  box.appendChild(colours);
}
const titleOf = (p) => ({ Cb: 'Base colour', Cs: 'Specular colour' }[p.symbol]
  || `${p.key.replace(/_/g, ' ')}${p.symbol !== p.key ? ` (${p.symbol})` : ''}`);

// The menus, from the catalogue.
export function buildMenus() {
  const opt = (sel, value, text) => {
    const o = el('option', null, text);
    o.value = value;
    sel.appendChild(o);
  };
  const lighting = $('lighting');
  lighting.innerHTML = '';
  const groups = {};
  for (const m of CAT.lighting) {
    if (!groups[m.group]) {
      groups[m.group] = el('optgroup');
      groups[m.group].label = m.group_title;
      lighting.appendChild(groups[m.group]);
    }
    opt(groups[m.group], m.title, m.title);
  }
  const shading = $('shading');
  shading.innerHTML = '';
  CAT.shading.forEach((s) => opt(shading, s, s));
  const compare = $('compare');
  compare.innerHTML = '';
  CAT.compare.forEach((c) => opt(compare, c.value, c.label));
  const channel = $('channel');
  channel.innerHTML = '';
  CAT.channels.forEach((c) => opt(channel, c.name, c.title));
  channel.value = lab.channel;
  const normals = $('normals');
  normals.innerHTML = '';
  CAT.normals.forEach((r) => opt(normals, r.name, r.title));
  const shape = $('shape');
  shape.innerHTML = '';
  CAT.shapes.forEach((s) => opt(shape, s.name, s.name[0].toUpperCase() + s.name.slice(1)));
  const type = $('light-type');
  type.innerHTML = '';
  CAT.lights.forEach((l) => opt(type, l.name,
    `${l.name[0].toUpperCase() + l.name.slice(1)} (${l.name[0]})`));
}
onInput('light_colour', (v) => put(light(), 'light_colour', unhex(v)));
onInput('light-type', (v) => setLightType(v));
onInput('intensity', (v) => {
  setIntensity(fromLog(Number(v)));
  $('intensity-out').textContent = fmt(intensityOf());
});
onInput('angle', (v) => {
  put(light(), 'angle', Number(v));
  $('angle-out').textContent = v + '°';
});
['lx', 'ly', 'lz'].forEach((id, axis) => onInput(id, (v) => {
  const p = lightPosition();
  p[axis] = round3(Number(v));
  put(light(), 'position', p);
  $(id + '-out').textContent = fmt(p[axis]);
  aim();
}));
$('aim').addEventListener('change', () => { aim(); syncControls(); changed(); });

export function setLightType(type) {
  const l = light();
  put(l, 'type', type);
  setIntensity(defaultIntensity(type));
  if (!find('light', type).positional) remove(l, 'falloff');
  aim();
  syncControls();
  const words = { point: 'a point light', spotlight: 'a spotlight', directional: 'a directional light',
    ambient: 'an ambient light (no position or direction: it lights every point equally)' };
  say(`The light is now ${words[type]}.`);
}

$('object-pick').addEventListener('change', () => { lab.objectIndex = Number($('object-pick').value); syncControls(); });
$('light-pick').addEventListener('change', () => {
  lab.lightIndex = Number($('light-pick').value);
  syncControls();
  if (lab.oneLight) changed();
});

export function reset() {
  lab.scene = clone(lab.start);
  lab.objectIndex = 0;
  lab.lightIndex = 0;
  syncControls();
  clearProblems();
  say('Back to the starting scene.');
  changed();
}
$('reset').addEventListener('click', reset);
