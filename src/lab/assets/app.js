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
    inflight: false,    // a render request is on its way
    dirty: false,       // the scene changed since the last request was sent
    since: null,        // when the oldest change not yet shown was made
    renders: 0,         // pictures drawn
    latencies: [],      // change-to-picture times, ms
    shown: null,        // what the canvas shows: scene, panels, sizes
    errors: 0,          // render requests refused
    // How pictures travel: raw RGBA bytes for putImageData (the default:
    // no encoding or decoding on either side) or PNG (?format=png).
    format: new URLSearchParams(location.search).get('format') === 'png' ? 'png' : 'rgba',
  };
  window.__lab = lab;   // for the page's tests and the curious

  const $ = (id) => document.getElementById(id);
  const canvas = $('view');
  const ctx = canvas.getContext('2d');

  // ------------------------------------------------- scene-file helpers
  // Keys of scene files match case-insensitively (SPEC §3).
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
    return [get(lab.scene, 'Width', 10), get(lab.scene, 'Height', 10), get(lab.scene, 'Depth', 10)]
      .map(Number);
  }

  // The first entry of a list key (a single entry is also accepted in files);
  // made into a one-element list so it can be edited in place.
  function firstOf(name, make) {
    let v = get(lab.scene, name, undefined);
    if (Array.isArray(v)) {
      if (v.length === 0) v.push(make());
      return v[0];
    }
    if (v && typeof v === 'object') {
      put(lab.scene, name, [v]);
      return v;
    }
    const entry = make();
    put(lab.scene, name, [entry]);
    return entry;
  }
  const object = () => firstOf('Object', () => ({ type: 'sphere', position: [5, 1.5, 5], size: 1.5 }));
  const light = () => firstOf('LightSource', () => {
    const r = room();
    return { type: 'point', position: [r[0] * 0.75, r[1] * 0.8, r[2] * 0.8] };
  });
  function observer() {
    let v = get(lab.scene, 'Observer', undefined);
    if (Array.isArray(v)) v = v[0];
    const r = room();
    const pos = get(v, 'position', [r[0] * 0.5, r[1] * 0.3, r[2] * 0.95]);
    const target = [r[0] * 0.5, r[1] * 0.15, r[2] * 0.5];
    const dir = get(v, 'direction', [0, 1, 2].map((i) => target[i] - pos[i]));
    return { position: pos.map(Number), direction: dir.map(Number) };
  }

  // SPEC §3 defaults, for keys a scene leaves out.
  const LIGHTING = { lambert: 'Lambert', diffuse: 'Lambert', lambertian: 'Lambert',
    halflambert: 'Half-Lambert', modlambert: 'Half-Lambert', diffusewrap: 'Half-Lambert',
    phong: 'Phong', blinnphong: 'Blinn-Phong' };
  const SHADING = { flat: 'Flat', gouraud: 'Gouraud', phong: 'Phong' };
  const LIGHT_TYPES = { point: 'point', spotlight: 'spotlight', spot: 'spotlight',
    directional: 'directional', ambient: 'ambient' };
  const SHAPES = { sphere: 'sphere', cube: 'cube', torus: 'torus', teapot: 'teapot' };
  const DETAILS = {
    sphere: { def: 64, choices: [8, 16, 32, 64, 128, 256] },
    torus: { def: 48, choices: [8, 16, 24, 48, 96, 192] },
    cube: { def: 1, choices: [1, 2, 4, 8, 16] },
    teapot: { def: 8, choices: [2, 4, 8, 16, 32] },
  };
  const defaultIntensity = (type) => (type === 'point' || type === 'spotlight' ? 40 : 1);
  const lightingOf = () => LIGHTING[norm(get(lab.scene, 'LightingModel', 'Lambert'))] || 'Lambert';
  const shadingOf = () => SHADING[norm(get(lab.scene, 'ShadingModel', 'Gouraud'))] || 'Gouraud';
  const lightTypeOf = () => LIGHT_TYPES[norm(get(light(), 'type', 'point'))] || 'point';
  const shapeOf = () => SHAPES[norm(get(object(), 'type', 'sphere'))] || 'sphere';

  function lightPosition() {
    const r = room();
    return get(light(), 'position', [r[0] * 0.75, r[1] * 0.8, r[2] * 0.8]).map(Number);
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
  function syncControls() {
    $('lighting').value = lightingOf();
    $('shading').value = shadingOf();
    $('compare').value = lab.compare;
    const o = object();
    const shape = shapeOf();
    $('shape').value = shape;
    fillDetail(shape, get(o, 'detail', null));
    for (const k of ['ka', 'kd', 'ks']) {
      const dflt = { ka: 0.1, kd: 1.0, ks: 0.5 }[k];
      const v = Number(get(o, k, dflt));
      $(k).value = v;
      $(k + '-out').textContent = fmt(v);
    }
    const alpha = Number(get(o, 'alpha', 10));
    $('alpha').value = toLog(alpha);
    $('alpha-out').textContent = String(alpha);
    $('base_colour').value = hex(get(o, 'base_colour', [255, 255, 255]));
    $('spec_colour').value = hex(get(o, 'spec_colour', [255, 255, 255]));

    const l = light();
    const type = lightTypeOf();
    $('light-type').value = type;
    $('light_colour').value = hex(get(l, 'light_colour', [255, 255, 255]));
    const inten = intensityOf();
    $('intensity').value = toLog(inten);
    $('intensity-out').textContent = fmt(inten);
    const angle = Number(get(l, 'angle', 30));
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
    const d = DETAILS[shape];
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

  onInput('lighting', (v) => put(lab.scene, 'LightingModel', v));
  onInput('shading', (v) => put(lab.scene, 'ShadingModel', v));
  onInput('compare', (v) => { lab.compare = v; });
  onInput('size', (v) => { lab.size = v.split('x').map(Number); });
  onInput('shape', (v) => {
    put(object(), 'type', v);
    remove(object(), 'detail');
    fillDetail(v, null);
  });
  onInput('detail', (v) => {
    if (v === '') remove(object(), 'detail');
    else put(object(), 'detail', Number(v));
  });
  for (const k of ['ka', 'kd', 'ks']) {
    onInput(k, (v) => {
      put(object(), k, Number(v));
      $(k + '-out').textContent = fmt(Number(v));
    });
  }
  onInput('alpha', (v) => {
    const a = Math.round(fromLog(Number(v)));
    put(object(), 'alpha', a);
    $('alpha-out').textContent = String(a);
  });
  onInput('base_colour', (v) => put(object(), 'base_colour', unhex(v)));
  onInput('spec_colour', (v) => put(object(), 'spec_colour', unhex(v)));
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
    if (type !== 'point' && type !== 'spotlight') remove(l, 'falloff');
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

  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    if (t && t.closest && t.closest('input, select, textarea')) return;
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
    if (handled) e.preventDefault();
  });

  function brighter(f) {
    const before = intensityOf();
    setIntensity(before > 0 ? before * f : (f > 1 ? 0.1 : 0));
    syncControls();
    say(`Light intensity ${fmt(intensityOf())}.`);
    changed();
  }

  function reset() {
    lab.scene = clone(lab.start);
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
  function panelSize() {
    const [w, h] = lab.size;
    switch (lab.compare) {
      case 'lighting': return [Math.floor(w / 2), Math.floor(h / 2)];
      case 'shading':
      case 'both': return [Math.floor(w / 3), Math.floor(h / 3)];
      default: return [w, h];
    }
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
    if (lab.compare !== 'off') req.compare = lab.compare;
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
        lab.renders++;
        if (since !== null) {
          lab.latencies.push(performance.now() - since);
          if (lab.latencies.length > 1000) lab.latencies.shift();
        }
        if (!$('problems').dataset.file) clearProblems();
        window.dispatchEvent(new CustomEvent('lab:drawn', { detail: { renders: lab.renders } }));
      }
    } catch (err) {
      lab.errors++;
      showProblems('The lab server did not answer:', [{ code: 'NETWORK', rule: String(err.message || err) }]);
    } finally {
      lab.inflight = false;
      if (lab.dirty) pump();
    }
  }

  const TITLES = { lambert: 'Lambert', 'half-lambert': 'Half-Lambert', phong: 'Phong',
    'blinn-phong': 'Blinn-Phong', flat: 'Flat', gouraud: 'Gouraud' };
  function drawLabels() {
    const box = $('labels');
    box.innerHTML = '';
    const s = lab.shown;
    canvas.style.maxWidth = s.width + 'px';
    $('frame').style.maxWidth = s.width + 'px';
    if (s.compare === 'off') return;
    s.panels.forEach(([l, sh], i) => {
      const col = i % s.columns;
      const row = Math.floor(i / s.columns);
      const div = document.createElement('div');
      div.className = 'panel';
      div.style.left = (100 * col / s.columns) + '%';
      div.style.top = (100 * row / s.rows) + '%';
      div.style.width = (100 / s.columns) + '%';
      div.style.height = (100 / s.rows) + '%';
      const span = document.createElement('span');
      const lt = TITLES[l] || l;
      const st = l === 'phong' && sh === 'phong' ? 'Phong' : (TITLES[sh] || sh);
      span.textContent = s.compare === 'lighting' ? lt
        : s.compare === 'shading' ? st : `${lt} · ${st}`;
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

  function swatch(rgb) {
    const s = el('span', 'swatch');
    s.style.background = `rgb(${rgb.map(Number).join(',')})`;
    return s;
  }

  function termText(t) {
    if (t === undefined || t === null) return '';
    if (typeof t === 'number') return fmt(t);
    if (isNumArray(t)) return vecText(t);
    return JSON.stringify(t);
  }

  function showExplanation(ex, where) {
    const sum = $('explain-summary');
    sum.innerHTML = '';
    const fin = get(ex, 'final', null);
    const head = el('p', 'final');
    if (Array.isArray(fin)) head.appendChild(swatch(fin));
    const px = get(ex, 'pixel', [where.x, where.y]);
    head.appendChild(el('span', null,
      ` Pixel (${px.join(', ')})${where.panel ? ` of the ${TITLES[where.lighting] || where.lighting} · ${TITLES[where.shading] || where.shading} panel` : ''}: `));
    head.appendChild(el('strong', 'final-value', Array.isArray(fin) ? `final = (${fin.join(', ')})` : 'final = ?'));
    sum.appendChild(head);
    const hit = get(ex, 'hit', undefined);
    if (hit !== undefined) {
      sum.appendChild(el('p', 'hit', hit ? 'The camera ray hit a surface.' : 'The camera ray hit nothing: background.'));
    }

    const known = $('explain-known');
    known.innerHTML = '';
    for (const name of ['object', 'polygon']) {
      const v = get(ex, name, undefined);
      if (v === undefined) continue;
      const sec = el('div', 'known');
      sec.appendChild(el('h3', null, name === 'object' ? 'Object' : 'Polygon'));
      sec.appendChild(tree(v));
      known.appendChild(sec);
    }
    const vectors = get(ex, 'vectors', undefined);
    if (vectors && typeof vectors === 'object' && !Array.isArray(vectors)) {
      const sec = el('div', 'known');
      sec.appendChild(el('h3', null, 'Vectors'));
      const table = el('table', 'vectors');
      const hr = el('tr');
      ['', 'x', 'y', 'z'].forEach((h) => hr.appendChild(el('th', null, h)));
      table.appendChild(hr);
      const names = { N: 'normal', L: 'to the light', V: 'to the eye', R: 'reflected L', H: 'half-vector' };
      for (const [k, v] of Object.entries(vectors)) {
        const tr = el('tr');
        const th = el('th', null, k);
        if (names[k]) th.title = names[k];
        tr.appendChild(th);
        if (isNumArray(v)) v.forEach((c) => tr.appendChild(el('td', 'num', fmt(c))));
        else { const td = el('td'); td.colSpan = 3; td.appendChild(tree(v)); tr.appendChild(td); }
        table.appendChild(tr);
      }
      sec.appendChild(table);
      known.appendChild(sec);
    }
    const lights = get(ex, 'lights', undefined);
    if (Array.isArray(lights) && lights.length) {
      const sec = el('div', 'known');
      sec.appendChild(el('h3', null, 'Each light'));
      const table = el('table', 'lights');
      const hr = el('tr');
      ['#', 'type', 'ambient', 'diffuse', 'specular', 'formula'].forEach((h) => hr.appendChild(el('th', null, h)));
      table.appendChild(hr);
      lights.forEach((l, i) => {
        const tr = el('tr');
        const terms = get(l, 'terms', {}) || {};
        tr.appendChild(el('td', null, String(i)));
        tr.appendChild(el('td', null, String(get(l, 'type', get(l, 'kind', '')))));
        for (const t of ['ambient', 'diffuse', 'specular']) tr.appendChild(el('td', 'num', termText(get(terms, t, undefined))));
        tr.appendChild(el('td', 'formula', String(get(l, 'formula', ''))));
        table.appendChild(tr);
      });
      sec.appendChild(table);
      known.appendChild(sec);
    }

    const all = $('explain-tree');
    all.innerHTML = '';
    all.appendChild(tree(ex));
    $('explain').hidden = false;
  }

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

  $('save').addEventListener('click', () => {
    const blob = new Blob([JSON.stringify(lab.scene, null, 2) + '\n'], { type: 'application/json' });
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
