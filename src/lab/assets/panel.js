// The explanation panel: the explain document of a pixel (its JSON format,
// docs/EXPLAIN_JSON.md) as the page shows it: a summary, the point, normal
// and material, each evaluation of the lighting model with every light's
// vectors, quantities and terms, and every field as a tree.
import { lab } from './state.js';
import { $, el } from './dom.js';
import { find, modelOf, paramOf, title } from './catalogue.js';
import { get } from './scenefile.js';
import { fmt, isNumArray, vecText } from './numbers.js';
import { drawOverlay } from './overlay.js';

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

export function showExplanation(ex, where) {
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
