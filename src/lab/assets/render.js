// The render loop: every change asks for a picture (POST /api/render), one
// request at a time, and the newest state is always the one drawn.
import { lab } from './state.js';
import { $, canvas, ctx } from './dom.js';
import { CAT, title } from './catalogue.js';
import { clearProblems, post, problemsOf, showProblems, showUnanswered } from './messages.js';
import { drawGizmos } from './gizmos.js';

// The scene changed: draw it.
export function changed() {
  lab.dirty = true;
  if (lab.since === null) lab.since = performance.now();
  pump();
}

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
    const res = await post('/api/render', req);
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
    showUnanswered(err);
  } finally {
    lab.inflight = false;
    // Tell whoever waits for pictures (the page's tests), then send the
    // newest state if it changed meanwhile.
    if (drawn) window.dispatchEvent(new CustomEvent('lab:drawn', { detail: { renders: lab.renders } }));
    if (lab.dirty) pump();
  }
}

// The panels' labels over a compare sheet.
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
