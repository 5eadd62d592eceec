// lightlab's lab page. The page holds its scene as scene-file JSON (the keys
// of a scene file) and sends it with every request: the server keeps no
// state, so many tabs work at once.
'use strict';

(() => {
  // ---------------------------------------------------------------- state
  const lab = {
    scene: {},          // the scene being edited (scene-file JSON)
    start: {},          // the starting scene, for reset
    size: [800, 600],   // the picture size (of the whole picture)
    compare: 'off',
    channel: 'final',   // the channel drawn (docs/MODELS.md#channels)
    oneLight: false,    // only the light the controls edit
    objectIndex: 0,     // which object the controls edit
    lightIndex: 0,      // which light the controls edit
    inflight: false,    // a render request is on its way
    dirty: false,       // the scene changed since the last request was sent
    since: null,        // when the oldest change not yet shown was made
    renders: 0,         // pictures drawn
    latencies: [],      // change-to-picture times, ms
    serverMs: [],       // time the server spent on each picture, ms
    shown: null,        // what the canvas shows: scene, panels, sizes
    errors: 0,          // render requests refused
    // How pictures travel: PNG (the default: measured faster from input to
    // picture than raw bytes, which are 10 times larger) or raw RGBA bytes
    // for putImageData (?format=rgba).
    format: new URLSearchParams(location.search).get('format') === 'rgba' ? 'rgba' : 'png',
  };
  window.__lab = lab;   // for the page's tests and the curious

  const $ = (id) => document.getElementById(id);
  const canvas = $('view');
  const ctx = canvas.getContext('2d');

  // ------------------------------------------------- scene-file helpers
  // Keys of scene files match case-insensitively (docs/SCENE_FORMAT.md).
  function keyOf(obj, name) {
    if (!obj || typeof obj !== 'object') return null;
    const low = name.toLowerCase();
    for (const k of Object.keys(obj)) if (k.toLowerCase() === low) return k;
    return null;
  }
  function get(obj, name, fallback) {
    const k = keyOf(obj, name);
    return k === null || obj[k] === undefined || obj[k] === null ? fallback : obj[k];
  }
  function put(obj, name, value) {
    const k = keyOf(obj, name);
    obj[k === null ? name : k] = value;
  }
  function remove(obj, name) {
    const k = keyOf(obj, name);
    if (k !== null) delete obj[k];
  }
  const norm = (s) => String(s).toLowerCase().replace(/[-_ ]/g, '');
  const clone = (v) => JSON.parse(JSON.stringify(v));

  function room() {
    const d = CAT.scene.room;
    return [get(lab.scene, 'Width', d), get(lab.scene, 'Height', d), get(lab.scene, 'Depth', d)]
      .map(Number);
  }

  // The first entry of a list key (a single entry is also accepted in files);
  // made into a one-element list so it can be edited in place.
  // The list `name` of the scene (made a list if the file gave one entry).
  function listOf(name, make) {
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
  const newObject = () => ({ type: CAT.shapes[0].name });
  const newLight = () => ({ type: CAT.lights[0].name, position: share(CAT.scene.light_at) });
  // The object and the light the controls edit (chosen in the Object and
  // Light menus; the first of each to begin with).
  const object = () => entryOf('Object', lab.objectIndex, newObject);
  const light = () => entryOf('LightSource', lab.lightIndex, newLight);
  function observer() {
    let v = get(lab.scene, 'Observer', undefined);
    if (Array.isArray(v)) v = v[0];
    const pos = get(v, 'position', share(CAT.scene.observer_at));
    const target = share(CAT.scene.observer_looks_at);
    const dir = get(v, 'direction', [0, 1, 2].map((i) => target[i] - pos[i]));
    return { position: pos.map(Number), direction: dir.map(Number), fov: Number(get(v, 'fov', CAT.scene.fov)) };
  }

  // What the server knows about models, parameters, lights and shapes
  // (GET /api/models): the menus, sliders and defaults are built from it,
  // so the page repeats none of the server's names or defaults.
  let CAT = null;
  const byName = {};        // folded name or alias → { kind, value }
  function learn(kind, value, names) {
    for (const n of names) byName[kind + ':' + norm(n)] = value;
  }
  function catalogue(cat) {
    CAT = cat;
    for (const m of cat.lighting) learn('lighting', m, [m.title, m.name, ...m.aliases]);
    for (const s of cat.shading) learn('shading', s, [s]);
    for (const l of cat.lights) learn('light', l, [l.name]);
    learn('light', cat.lights.find((l) => l.name === 'spotlight'), ['spot']);
    for (const s of cat.shapes) learn('shape', s, [s.name]);
  }
  const find = (kind, name) => byName[kind + ':' + norm(name || '')];
  const modelOf = () => find('lighting', get(lab.scene, 'LightingModel', CAT.scene.lighting))
    || find('lighting', CAT.scene.lighting);
  const lightingOf = () => modelOf().title;
  const shadingOf = () => find('shading', get(lab.scene, 'ShadingModel', CAT.scene.shading))
    || CAT.scene.shading;
  const lightTypeOf = () => (find('light', get(light(), 'type', '')) || CAT.lights[0]).name;
  const shapeOf = () => (find('shape', get(object(), 'type', '')) || CAT.shapes[0]).name;
  const defaultIntensity = (type) => find('light', type).intensity;
  const paramOf = (key) => CAT.params.find((p) => p.key === key);
  // A parameter's default under the current lighting model (a model may
  // have its own, as Half-Lambert's kd).
  function paramDefault(key) {
    const own = modelOf().defaults.find(([k]) => k === key);
    return own ? own[1] : paramOf(key).default;
  }

  function lightPosition() {
    return get(light(), 'position', share(CAT.scene.light_at)).map(Number);
  }
  function intensityOf() {
    const i = get(light(), 'intensity', defaultIntensity(lightTypeOf()));
    return Array.isArray(i) ? Math.max(...i.map(Number)) : Number(i);
  }
  function setIntensity(v) {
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
  function aim() {
    const t = lightTypeOf();
    if (!$('aim').checked || (t !== 'spotlight' && t !== 'directional')) return;
    const p = lightPosition();
    const o = get(object(), 'position', room().map((v) => v / 2)).map(Number);
    const d = [0, 1, 2].map((i) => round3(o[i] - p[i]));
    if (d.some((c) => c !== 0)) put(light(), 'direction', d);
  }
  const round3 = (v) => Math.round(v * 1000) / 1000;

  // --------------------------------------------------- colours & sliders
  const hex = (rgb) => '#' + rgb.map((c) => Math.max(0, Math.min(255, Math.round(c)))
    .toString(16).padStart(2, '0')).join('');
  const unhex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
  // A 0..1000 slider for a 0..1000 value on a log scale: v = 1001^(t/1000) - 1.
  const LOG_BASE = Math.log(1001);
  const fromLog = (t) => Math.exp((t / 1000) * LOG_BASE) - 1;
  const toLog = (v) => Math.round((1000 * Math.log(Math.max(0, v) + 1)) / LOG_BASE);
  const fmt = (n) => {
    if (typeof n !== 'number' || !isFinite(n)) return String(n);
    if (Number.isInteger(n)) return String(n);
    return String(Math.round(n * 10000) / 10000);
  };

  // --------------------------------------------------- scene → controls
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

  function syncControls() {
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

  // --------------------------------------------------- controls → scene
  function changed() {
    lab.dirty = true;
    if (lab.since === null) lab.since = performance.now();
    pump();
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
  function buildParams() {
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
  function buildMenus() {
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

  function setLightType(type) {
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

  // --------------------------------------------------------- keyboard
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

  // The page's keys work wherever focus is (menus and sliders included:
  // the capture phase takes them first), except in fields that take text.
  function takesText(t) {
    if (!t || !t.closest) return false;
    if (t.closest('textarea, [contenteditable="true"]')) return true;
    const input = t.closest('input');
    return Boolean(input) && !['range', 'checkbox', 'radio', 'button', 'color', 'file'].includes(input.type);
  }
  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (takesText(e.target)) return;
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

  $('object-pick').addEventListener('change', () => { lab.objectIndex = Number($('object-pick').value); syncControls(); });
  $('light-pick').addEventListener('change', () => {
    lab.lightIndex = Number($('light-pick').value);
    syncControls();
    if (lab.oneLight) changed();
  });

  function reset() {
    lab.scene = clone(lab.start);
    lab.objectIndex = 0;
    lab.lightIndex = 0;
    syncControls();
    clearProblems();
    say('Back to the starting scene.');
    changed();
  }
  $('reset').addEventListener('click', reset);

  // ----------------------------------------------------------- messages
  let sayTimer = null;
  function say(text, kind) {
    const s = $('status');
    s.textContent = text;
    s.className = kind || '';
    clearTimeout(sayTimer);
    if (kind !== 'warn') sayTimer = setTimeout(() => { if (s.textContent === text) s.textContent = ''; }, 6000);
  }

  function problemItem(p) {
    const li = document.createElement('li');
    const code = document.createElement('code');
    code.className = 'code';
    code.textContent = p.code;
    li.appendChild(code);
    const where = [];
    if (p.file) where.push(p.file + (p.line ? `:${p.line}:${p.column}` : ''));
    else if (p.line) where.push(`line ${p.line}, column ${p.column}`);
    if (p.field) where.push(p.field);
    const text = document.createElement('span');
    text.textContent = ' ' + [where.join(' '), p.value !== undefined ? `= ${p.value}` : '']
      .filter(Boolean).join(' ') + ': ' + p.rule;
    li.appendChild(text);
    if (p.snippet) {
      const pre = document.createElement('pre');
      pre.textContent = p.snippet;
      li.appendChild(pre);
    }
    return li;
  }

  function showProblems(title, problems) {
    const box = $('problems');
    box.innerHTML = '';
    const h = document.createElement('p');
    h.className = 'title';
    h.textContent = title;
    box.appendChild(h);
    const ul = document.createElement('ul');
    (problems || []).forEach((p) => ul.appendChild(problemItem(p)));
    box.appendChild(ul);
    box.hidden = false;
  }
  function clearProblems() {
    delete $('problems').dataset.file;
    $('problems').hidden = true;
    $('problems').innerHTML = '';
  }

  async function problemsOf(res) {
    try {
      const body = await res.json();
      return body.problems || [];
    } catch (_) {
      return [{ code: 'HTTP_' + res.status, rule: res.statusText || 'request refused' }];
    }
  }

  // ------------------------------------------------------------ render
  // Panels keep the picture's shape, and their rows its width.
  function panelSize() {
    const [w, h] = lab.size;
    const grid = CAT.compare.find((c) => c.value === lab.compare) || { columns: 1 };
    return [Math.floor(w / grid.columns), Math.floor(h / grid.columns)];
  }

  // Only the newest state is drawn: one request at a time, and when the
  // scene changed meanwhile, exactly one more with the newest state.
  async function pump() {
    if (lab.inflight || !lab.dirty) return;
    lab.dirty = false;
    lab.inflight = true;
    const since = lab.since;
    lab.since = null;
    const [pw, ph] = panelSize();
    const sceneText = JSON.stringify(lab.scene);
    const req = { scene: lab.scene, width: pw, height: ph };
    let drawn = false;
    if (lab.compare !== 'off') req.compare = lab.compare;
    if (lab.channel !== 'final') req.channel = lab.channel;
    if (lab.oneLight) req.light = lab.lightIndex;
    if (lab.format === 'png') req.format = 'png';
    try {
      const res = await fetch('/api/render', {
        method: 'POST',
        headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify(req),
      });
      if (!res.ok) {
        lab.errors++;
        showProblems('This scene cannot be drawn:', await problemsOf(res));
      } else {
        const timing = /dur=([\d.]+)/.exec(res.headers.get('Server-Timing') || '');
        if (timing) lab.serverMs.push(Number(timing[1]));
        if (lab.serverMs.length > 1000) lab.serverMs.shift();
        const w = Number(res.headers.get('X-Width'));
        const h = Number(res.headers.get('X-Height'));
        let picture;
        if (lab.format === 'png') {
          // Exact pixels: no colour conversion, no premultiplication.
          picture = await createImageBitmap(await res.blob(),
            { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
          if (picture.width !== w || picture.height !== h) throw new Error('the picture has the wrong size');
        } else {
          const buf = await res.arrayBuffer();
          if (buf.byteLength !== w * h * 4) throw new Error('the picture has the wrong size');
          picture = new ImageData(new Uint8ClampedArray(buf), w, h);
        }
        if (canvas.width !== w || canvas.height !== h) {
          canvas.width = w;
          canvas.height = h;
        }
        if (lab.format === 'png') {
          ctx.drawImage(picture, 0, 0);
          picture.close();
        } else {
          ctx.putImageData(picture, 0, 0);
        }
        lab.shown = {
          scene: sceneText,
          width: w, height: h, pw, ph,
          columns: Number(res.headers.get('X-Columns')) || 1,
          rows: Number(res.headers.get('X-Rows')) || 1,
          panels: (res.headers.get('X-Panels') || '').split(',').map((s) => s.split('/')),
          compare: req.compare || 'off',
        };
        drawLabels();
        drawGizmos();
        if (lab.explainedScene !== sceneText || lab.shown.compare !== lab.explainedCompare) {
          // The explanation belongs to an earlier picture.
          $('marker').hidden = true;
          $('overlay').innerHTML = '';
          if (!$('explain').hidden) $('explain').classList.add('stale');
        }
        lab.renders++;
        window.dispatchEvent(new Event('lightlab:drawn'));
        if (since !== null) {
          lab.latencies.push(performance.now() - since);
          if (lab.latencies.length > 1000) lab.latencies.shift();
        }
        if (!$('problems').dataset.file) clearProblems();
        drawn = true;
      }
    } catch (err) {
      lab.errors++;
      showProblems('The lab server did not answer:', [{ code: 'NETWORK', rule: String(err.message || err) }]);
    } finally {
      lab.inflight = false;
      // Tell whoever waits for pictures (the page's tests), then send the
      // newest state if it changed meanwhile.
      if (drawn) window.dispatchEvent(new CustomEvent('lab:drawn', { detail: { renders: lab.renders } }));
      if (lab.dirty) pump();
    }
  }

  // Model names as titles (any spelling the scene-file rules accept).
  const title = (name) => {
    const m = find('lighting', name);
    return m ? m.title : find('shading', name) || name;
  };
  function drawLabels() {
    const box = $('labels');
    box.innerHTML = '';
    const s = lab.shown;
    // Shown 1:1: one canvas pixel per CSS pixel, never resampled.
    canvas.style.width = s.width + 'px';
    canvas.style.height = s.height + 'px';
    if (s.compare === 'off') return;
    s.panels.forEach(([l, sh, ch], i) => {
      const col = i % s.columns;
      const row = Math.floor(i / s.columns);
      const div = document.createElement('div');
      div.className = 'panel';
      div.style.left = (100 * col / s.columns) + '%';
      div.style.top = (100 * row / s.rows) + '%';
      div.style.width = (100 / s.columns) + '%';
      div.style.height = (100 / s.rows) + '%';
      const span = document.createElement('span');
      const lt = title(l);
      const st = title(sh);
      const channel = CAT.channels.find((c) => c.name === ch);
      span.textContent = s.compare === 'lighting' ? lt
        : s.compare === 'shading' ? st
          : s.compare === 'channel' ? (channel ? channel.title : ch) : `${lt} · ${st}`;
      if (s.compare === 'both' || s.compare === 'shading') span.title = `${lt} lighting, ${st} shading`;
      div.appendChild(span);
      box.appendChild(div);
    });
  }

  // ----------------------------------------------------------- explain
  canvas.addEventListener('click', async (e) => {
    $('frame').focus();
    const s = lab.shown;
    if (!s) return;
    const rect = canvas.getBoundingClientRect();
    const px = Math.min(s.width - 1, Math.max(0, Math.floor((e.clientX - rect.left) * s.width / rect.width)));
    const py = Math.min(s.height - 1, Math.max(0, Math.floor((e.clientY - rect.top) * s.height / rect.height)));
    const col = Math.min(s.columns - 1, Math.floor(px / s.pw));
    const row = Math.min(s.rows - 1, Math.floor(py / s.ph));
    const [lighting, shading] = s.panels[row * s.columns + col] || [];
    const x = px - col * s.pw;
    const y = py - row * s.ph;
    const marker = $('marker');
    marker.style.left = (100 * (px + 0.5) / s.width) + '%';
    marker.style.top = (100 * (py + 0.5) / s.height) + '%';
    marker.hidden = false;
    lab.explainAt = { col, row };
    lab.explainedScene = s.scene;
    lab.explainedCompare = s.compare;
    const body = { scene: JSON.parse(s.scene), width: s.pw, height: s.ph, x, y };
    if (lighting) body.lighting = lighting;
    if (shading) body.shading = shading;
    try {
      const res = await fetch('/api/explain', {
        method: 'POST',
        headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify(body),
      });
      if (!res.ok) {
        showProblems('This pixel cannot be explained:', await problemsOf(res));
        return;
      }
      showExplanation(await res.json(), { x, y, lighting, shading, panel: s.compare !== 'off' });
    } catch (err) {
      showProblems('The lab server did not answer:', [{ code: 'NETWORK', rule: String(err.message || err) }]);
    }
  });

  function el(tag, cls, text) {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  }
  const isNumArray = (v) => Array.isArray(v) && v.length > 0 && v.length <= 4 && v.every((n) => typeof n === 'number');
  const vecText = (v) => isNumArray(v) ? '(' + v.map(fmt).join(', ') + ')' : null;

  // Any JSON value as a readable tree of tables.
  function tree(v) {
    if (v === null || v === undefined) return el('span', 'null', 'none');
    if (typeof v === 'number') return el('span', 'num', fmt(v));
    if (typeof v === 'boolean') return el('span', 'bool', v ? 'yes' : 'no');
    if (typeof v === 'string') return el('span', 'str', v);
    if (isNumArray(v)) return el('span', 'vec', vecText(v));
    if (Array.isArray(v)) {
      if (v.length === 0) return el('span', 'null', 'none');
      const ol = el('ol', 'tree-list');
      ol.start = 0;
      v.forEach((item) => { const li = el('li'); li.appendChild(tree(item)); ol.appendChild(li); });
      return ol;
    }
    const table = el('table', 'tree');
    for (const [k, val] of Object.entries(v)) {
      const tr = el('tr');
      tr.appendChild(el('th', null, k));
      const td = el('td');
      td.appendChild(tree(val));
      tr.appendChild(td);
      table.appendChild(tr);
    }
    return table;
  }

  // A 0..1 colour (or 0..255 with `bytes`) as a CSS colour.
  function swatch(rgb, bytes) {
    const s = el('span', 'swatch');
    if (isNumArray(rgb)) {
      const c = rgb.map((v) => Math.max(0, Math.min(255, Math.round(bytes ? Number(v) : Number(v) * 255))));
      s.style.background = `rgb(${c.join(',')})`;
      s.title = bytes ? `(${c.join(', ')})` : vecText(rgb);
    }
    return s;
  }
  // A value for a table cell: vectors and colours as (x, y, z), the rest as a tree.
  function cell(v, cls) {
    const td = el('td', cls);
    if (v === undefined || v === null) td.appendChild(el('span', 'null', '–'));
    else if (typeof v === 'number' || isNumArray(v)) td.appendChild(el('span', 'num', termText(v)));
    else td.appendChild(tree(v));
    return td;
  }
  function termText(t) {
    if (t === undefined || t === null) return '';
    if (typeof t === 'number') return fmt(t);
    if (isNumArray(t)) return vecText(t);
    return JSON.stringify(t);
  }
  // Rows of `name: value` for the keys of `obj` given in `keys` ([key, title]).
  function facts(obj, keys) {
    const table = el('table', 'facts');
    for (const [k, title] of keys) {
      const v = get(obj, k, undefined);
      if (v === undefined) continue;
      const tr = el('tr');
      tr.appendChild(el('th', null, title));
      tr.appendChild(cell(v));
      table.appendChild(tr);
    }
    return table;
  }
  function section(parent, title, cls) {
    const sec = el('section', 'known' + (cls ? ' ' + cls : ''));
    sec.appendChild(el('h3', null, title));
    parent.appendChild(sec);
    return sec;
  }

  // The fields of the explain document (its JSON format, version 1) that
  // have their own place on the page; every other field is shown as a tree.
  const KNOWN = new Set(['version', 'pixel', 'size', 'lighting', 'shading', 'gamma', 'eye', 'ray', 'hit',
    'background', 'surface', 'polygon', 'p', 'distance', 'barycentrics', 'vertices', 'normal', 'material',
    'evaluations', 'combine', 'colour', 'output', 'final']);
  const LIGHT_KNOWN = new Set(['index', 'type', 'position', 'direction', 'colour', 'intensity', 'falloff',
    'i_formula', 'distance', 'cone', 'i', 'L', 'n_dot_l', 'R', 'r_dot_v', 'H', 'n_dot_h', 'specular_vector',
    'quantities', 'terms', 'sum']);

  function showExplanation(ex, where) {
    lab.explained = ex;
    window.dispatchEvent(new CustomEvent('lightlab:explained', { detail: ex }));
    lab.explains = (lab.explains || 0) + 1;
    $('explain').classList.remove('stale');
    const sum = $('explain-summary');
    sum.innerHTML = '';
    const fin = get(ex, 'final', null);
    const head = el('p', 'final');
    head.appendChild(swatch(fin, true));
    const px = get(ex, 'pixel', [where.x, where.y]);
    const lighting = get(ex, 'lighting', where.lighting);
    const shading = get(ex, 'shading', where.shading);
    const models = lighting || shading
      ? ` — ${title(lighting) || '?'} lighting, ${title(shading) || '?'} shading`
      : '';
    head.appendChild(el('span', null, ` Pixel (${Array.isArray(px) ? px.join(', ') : px})${models}: `));
    head.appendChild(el('strong', 'final-value', isNumArray(fin) ? `final = (${fin.join(', ')})` : 'final = ?'));
    sum.appendChild(head);
    const hit = get(ex, 'hit', undefined);
    const surface = get(ex, 'surface', null);
    if (hit === false) {
      sum.appendChild(el('p', 'hit', 'The camera ray through this pixel hits nothing: the background colour is shown.'));
    } else if (hit === true) {
      const name = surface && typeof surface === 'object' ? get(surface, 'name', get(surface, 'kind', 'a surface')) : 'a surface';
      const poly = get(ex, 'polygon', null);
      let text = `The camera ray hits ${name}`;
      if (poly && typeof poly === 'object') {
        const part = get(poly, 'kind', '') === 'quad' ? `, triangle ${get(poly, 'part', 0)} of it` : '';
        text += `, ${get(poly, 'kind', 'polygon')} ${get(poly, 'index', '?')}${part}`;
      }
      const p = get(ex, 'p', null);
      if (isNumArray(p)) text += `, at p = ${vecText(p)}`;
      sum.appendChild(el('p', 'hit', text + '.'));
    }

    const known = $('explain-known');
    known.innerHTML = '';
    const grid = el('div', 'explain-grid');
    known.appendChild(grid);
    if (surface && typeof surface === 'object') {
      section(grid, 'Surface').appendChild(tree(surface));
    }
    const poly = get(ex, 'polygon', null);
    if (poly && typeof poly === 'object') {
      section(grid, 'Polygon').appendChild(tree(poly));
    }
    const geo = facts(ex, [['p', 'p (the point)'], ['distance', '|p − eye|'], ['eye', 'eye'],
      ['barycentrics', 'barycentrics']]);
    if (geo.rows.length) section(grid, 'Point').appendChild(geo);
    const normal = get(ex, 'normal', null);
    if (normal && typeof normal === 'object') {
      const sec = section(grid, 'Normal');
      const d = get(normal, 'description', null);
      if (d) sec.appendChild(el('p', 'note', String(d)));
      sec.appendChild(facts(normal, [['source', 'source'], ['N', 'N']]));
    }
    const material = get(ex, 'material', null);
    if (material && typeof material === 'object') {
      const sec = section(grid, 'Material');
      // The parameters the explained model reads (the document names the
      // colours base, spec, cool and warm).
      const model = find('lighting', lighting) || modelOf();
      const infoKey = (k) => k.replace(/_colour$/, '');
      const t = facts(material, model.params.map((k) => {
        const p = paramOf(k);
        return [infoKey(k), p.kind === 'colour' ? `${p.symbol} (${infoKey(k)})` : p.symbol];
      }));
      for (const k of ['base', 'spec']) {
        const v = get(material, k, null);
        const row = [...t.rows].find((r) => r.firstChild.textContent.includes(`(${k})`));
        if (row && isNumArray(v)) row.lastChild.prepend(swatch(v));
      }
      sec.appendChild(t);
    }

    const evals = get(ex, 'evaluations', []);
    if (Array.isArray(evals) && evals.length) {
      const weights = evals.map((e) => Number(get(e, 'weight', 0)));
      const top = weights.indexOf(Math.max(...weights));
      evals.forEach((ev, j) => known.appendChild(evaluation(ev, j, evals.length, j === top)));
    }
    const combine = get(ex, 'combine', null);
    if (combine && typeof combine === 'object') {
      const sec = section(known, 'The pixel\'s colour');
      sec.appendChild(facts(combine, [['formula', 'how'], ['weights', 'weights'], ['value', 'colour (0..1)']]));
      const out = get(ex, 'output', null);
      if (out) sec.appendChild(el('p', 'formula', String(out)));
      const f = el('p', 'final');
      f.appendChild(swatch(fin, true));
      f.appendChild(el('strong', null, isNumArray(fin) ? ` final = (${fin.join(', ')})` : ''));
      sec.appendChild(f);
    }

    // Fields this page has no place for (a newer explain): shown as they are.
    const others = Object.keys(ex || {}).filter((k) => !KNOWN.has(k));
    if (others.length) {
      const sec = section(known, 'More');
      const t = el('table', 'tree');
      for (const k of others) {
        const tr = el('tr');
        tr.appendChild(el('th', null, k));
        tr.appendChild(cell(ex[k]));
        t.appendChild(tr);
      }
      sec.appendChild(t);
    }

    const all = $('explain-tree');
    all.innerHTML = '';
    all.appendChild(tree(ex));
    $('explain').hidden = false;
    drawOverlay(ex);
  }

  // One lighting model evaluation: the vectors and each light's terms.
  function evaluation(ev, j, count, open) {
    const box = el('details', 'evaluation');
    box.open = open;
    const at = get(ev, 'at', 'point');
    const where = at === 'vertex' ? `vertex ${get(ev, 'vertex', j)}` : at === 'centroid' ? 'the polygon\'s centroid' : 'p';
    const w = get(ev, 'weight', null);
    box.appendChild(el('summary', null,
      `The lighting model evaluated at ${where}${count > 1 && w !== null ? ` (weight ${fmt(Number(w))})` : ''}`
      + (isNumArray(get(ev, 'clamped', null)) ? `: colour ${vecText(get(ev, 'clamped', null))}` : '')));
    const vectors = el('table', 'vectors');
    const hr = el('tr');
    ['', 'x', 'y', 'z'].forEach((h) => hr.appendChild(el('th', null, h)));
    vectors.appendChild(hr);
    const vrow = (name, v, title) => {
      if (!isNumArray(v)) return;
      const tr = el('tr');
      const th = el('th', null, name);
      if (title) th.title = title;
      tr.appendChild(th);
      v.forEach((c) => tr.appendChild(el('td', 'num', fmt(c))));
      vectors.appendChild(tr);
    };
    vrow('p', get(ev, 'p', null), 'the point evaluated');
    vrow('N', get(ev, 'N', null), 'the unit normal');
    vrow('V', get(ev, 'V', null), 'towards the eye');
    box.appendChild(vectors);

    const lights = get(ev, 'lights', []);
    (Array.isArray(lights) ? lights : []).forEach((l, k) => box.appendChild(lightBlock(l, k)));
    const tail = facts(ev, [['sum', 'sum of the lights'], ['clamped', 'clamped to [0, 1]']]);
    const other = Object.keys(ev || {}).filter((k) => !['at', 'vertex', 'weight', 'p', 'N', 'V', 'lights', 'sum', 'clamped'].includes(k));
    for (const k of other) {
      const tr = el('tr');
      tr.appendChild(el('th', null, k));
      tr.appendChild(cell(ev[k]));
      tail.appendChild(tr);
    }
    box.appendChild(tail);
    return box;
  }

  function lightBlock(l, k) {
    const div = el('div', 'light');
    const type = get(l, 'type', '');
    div.appendChild(el('h4', null, `Light ${get(l, 'index', k)}${type ? ` (${type})` : ''}`));
    const iformula = get(l, 'i_formula', null);
    const info = facts(l, [['i', 'i(p)'], ['distance', '|p − p0|'], ['cone', 'cone factor']]);
    if (iformula) {
      const tr = el('tr');
      tr.appendChild(el('th', null, 'i formula'));
      tr.appendChild(el('td', 'formula', String(iformula)));
      info.prepend(tr);
    }
    div.appendChild(info);
    const spec = get(l, 'specular_vector', null);
    const vectors = el('table', 'vectors');
    const names = { L: 'to the light', R: 'reflected L: 2(N·L)N − L', H: 'half-vector: normalize(L + V)' };
    for (const [name, dot, dotName] of [['L', 'n_dot_l', 'N·L'], ['R', 'r_dot_v', 'R·V'], ['H', 'n_dot_h', 'N·H']]) {
      const v = get(l, name, null);
      if (!isNumArray(v)) continue;
      const tr = el('tr');
      if (spec && spec === name) tr.className = 'used';
      const th = el('th', null, name + (spec === name ? ' ★' : ''));
      th.title = names[name] + (spec === name ? ' (used by this model\'s specular term)' : '');
      tr.appendChild(th);
      v.forEach((c) => tr.appendChild(el('td', 'num', fmt(c))));
      const d = get(l, dot, null);
      tr.appendChild(el('td', 'dot', d === null ? '' : `${dotName} = ${fmt(Number(d))}`));
      vectors.appendChild(tr);
    }
    if (vectors.rows.length) div.appendChild(vectors);

    // The model's own quantities (D, G, F, q, …) before its terms.
    const quantities = get(l, 'quantities', []);
    if (Array.isArray(quantities) && quantities.length) {
      const q = el('table', 'quantities');
      for (const x of quantities) {
        const tr = el('tr');
        tr.appendChild(el('th', null, String(get(x, 'name', ''))));
        const v = get(x, 'value', []);
        tr.appendChild(el('td', 'num', Array.isArray(v) && v.length === 1 ? fmt(v[0]) : termText(v)));
        tr.appendChild(el('td', 'formula', String(get(x, 'formula', ''))));
        q.appendChild(tr);
      }
      div.appendChild(q);
    }

    const terms = get(l, 'terms', null);
    if (terms && typeof terms === 'object') {
      const t = el('table', 'terms');
      const hr = el('tr');
      ['term', 'value', 'formula', 'with the numbers'].forEach((h) => hr.appendChild(el('th', null, h)));
      t.appendChild(hr);
      for (const [name, term] of Object.entries(terms)) {
        const tr = el('tr');
        const used = !(term && typeof term === 'object' && get(term, 'used', true) === false);
        if (!used) tr.className = 'unused';
        tr.appendChild(el('th', null, name));
        if (term && typeof term === 'object' && !Array.isArray(term)) {
          const value = get(term, 'value', null);
          // A colour whose channels are equal reads best as one number.
          const same = isNumArray(value) && value.every((c) => c === value[0]);
          const td = same ? el('td', 'num') : cell(value, 'num');
          if (same) td.appendChild(el('span', 'num', fmt(value[0])));
          if (isNumArray(value)) td.prepend(swatch(value));
          tr.appendChild(td);
          tr.appendChild(el('td', 'formula', used ? String(get(term, 'formula', '') || '') : 'not in this model'));
          const note = get(term, 'note', null);
          tr.appendChild(el('td', 'formula', String(get(term, 'substituted', '') || '') + (note ? ` (${note})` : '')));
        } else {
          tr.appendChild(cell(term, 'num'));
          tr.appendChild(el('td'));
          tr.appendChild(el('td'));
        }
        t.appendChild(tr);
      }
      div.appendChild(t);
    }
    const rest = facts(l, [['sum', 'this light\'s sum']]);
    for (const key of Object.keys(l || {}).filter((x) => !LIGHT_KNOWN.has(x))) {
      const tr = el('tr');
      tr.appendChild(el('th', null, key));
      tr.appendChild(cell(l[key]));
      rest.appendChild(tr);
    }
    const more = facts(l, [['position', 'p0'], ['direction', 'direction'], ['colour', 'Cl'],
      ['intensity', 'I'], ['falloff', 'falloff']]);
    for (const r of [...more.rows]) rest.appendChild(r);
    div.appendChild(rest);
    return div;
  }

  // ------------------------------------------------------------ overlay
  // The explained point's vectors drawn over the picture, projected with
  // the camera of docs/MODELS.md#camera (N white, L amber, V cyan, R magenta, H green).
  // The camera's forward, right and up vectors (docs/MODELS.md#camera).
  function cameraBasis(dir) {
    const f = normalize(dir);
    const up = Math.abs(f[1]) > 1 - 1e-6 ? (f[1] > 0 ? [0, 0, -1] : [0, 0, 1]) : [0, 1, 0];
    const r = normalize(cross(f, up));
    return { f, r, u: cross(r, f) };
  }
  function project(eye, dir, fov, w, h, p) {
    const { f, r, u } = cameraBasis(dir);
    const d = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
    const x = dotv(d, r); const y = dotv(d, u); const z = dotv(d, f);
    if (z <= 1e-4) return null;
    const t = Math.tan((fov * Math.PI / 180) / 2);
    const nx = x / (z * t * (w / h));
    const ny = y / (z * t);
    return [(nx + 1) / 2 * w, (1 - ny) / 2 * h];
  }
  const dotv = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const normalize = (a) => { const l = Math.hypot(...a) || 1; return a.map((c) => c / l); };

  // The lights of the picture on the page, drawn over it: a point or
  // spotlight's position, a spotlight's cone, a directional light's
  // direction (an arrow into the room's centre), each labelled with its
  // number. Not drawn over a compare sheet.
  function drawGizmos() {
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

  function drawOverlay(ex) {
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

  // ------------------------------------------------- load and save files
  let pendingFile = null;
  $('file').addEventListener('change', async (e) => {
    const f = e.target.files && e.target.files[0];
    if (!f) return;
    const text = await f.text();
    e.target.value = '';
    await check(f.name, text, false);
  });

  async function check(name, text, defaults) {
    $('ask').hidden = true;
    let res;
    try {
      res = await fetch('/api/check', {
        method: 'POST',
        headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ text, defaults, file: name }),
      });
    } catch (err) {
      showProblems('The lab server did not answer:', [{ code: 'NETWORK', rule: String(err.message || err) }]);
      return;
    }
    let answer = null;
    try { answer = await res.json(); } catch (_) { answer = null; }
    if (res.ok && answer && answer.ok) {
      delete $('problems').dataset.file;
      clearProblems();
      lab.start = clone(answer.scene || {});
      lab.scene = clone(lab.start);
      lab.objectIndex = 0;
      lab.lightIndex = 0;
      syncControls();
      say(`Loaded ${name}${defaults ? ' (with the defaults for the missing values)' : ''}.`);
      changed();
      return;
    }
    const problems = (answer && answer.problems) || [];
    if (answer && Array.isArray(answer.missing) && answer.missing.length) {
      pendingFile = { name, text };
      const listed = (answer.defaults || []).map((d) => `${d.key} = ${d.default}`).join(', ');
      $('ask-text').textContent = `${name} leaves out ${answer.missing.join(', ')}. `
        + `Use the defaults${listed ? ` (${listed})` : ''}?`;
      $('ask').hidden = false;
      clearProblems();
      $('ask-yes').focus();
      return;
    }
    showProblems(`${name} was not loaded — it has ${problems.length} problem${problems.length === 1 ? '' : 's'}:`, problems);
    $('problems').dataset.file = name;
  }
  $('ask-yes').addEventListener('click', () => {
    if (pendingFile) check(pendingFile.name, pendingFile.text, true);
    pendingFile = null;
  });
  $('ask-no').addEventListener('click', () => {
    $('ask').hidden = true;
    say(`${pendingFile ? pendingFile.name : 'The file'} was not loaded.`);
    pendingFile = null;
  });

  // A scene as a scene file: two-space indents, arrays of numbers on one
  // line ([5, 1.5, 5]), as `lightlab init` writes them.
  function sceneText(scene) {
    const flat = (v) => Array.isArray(v) && v.every((x) => typeof x === 'number');
    const write = (v, indent) => {
      if (flat(v)) return `[${v.join(', ')}]`;
      const inner = indent + '  ';
      if (Array.isArray(v)) {
        if (v.length === 0) return '[]';
        return `[\n${v.map((x) => inner + write(x, inner)).join(',\n')}\n${indent}]`;
      }
      if (v && typeof v === 'object') {
        const keys = Object.keys(v);
        if (keys.length === 0) return '{}';
        return `{\n${keys.map((k) => `${inner}${JSON.stringify(k)}: ${write(v[k], inner)}`).join(',\n')}\n${indent}}`;
      }
      return JSON.stringify(v);
    };
    return write(scene, '') + '\n';
  }

  $('save').addEventListener('click', () => {
    const blob = new Blob([sceneText(lab.scene)], { type: 'application/json' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'scene.json';
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
    say('Saved the scene as scene.json.');
  });

  // ------------------------------------------------------------- start
  async function start() {
    try {
      catalogue(await (await fetch('/api/models')).json());
      buildMenus();
      buildParams();
      const res = await fetch('/api/scene');
      lab.start = await res.json();
    } catch (err) {
      lab.start = {};
      showProblems('The lab server did not answer:', [{ code: 'NETWORK', rule: String(err.message || err) }]);
    }
    lab.scene = clone(lab.start);
    syncControls();
    changed();
  }
  start();
})();
