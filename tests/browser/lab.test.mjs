// The lab page in headless Chromium, against a real `lightlab serve`:
// switching the lighting model, the arrow keys (and the controls that keep
// them), a slider, compare, explain (the pixel clicked, at fractional
// offsets and device pixel ratios; the explanation in sight), the layout at
// 1024, 1280 and 1920 wide, loading files, several tabs, and the
// input-to-picture latency (printed as a figure, not asserted). Exits
// non-zero on any failure. It runs the binary named by LIGHTLAB_BIN when
// set, else target/release/lightlab.
//
//   cargo build --release && (cd tests/browser && npm ci) && node tests/browser/lab.test.mjs
import assert from 'node:assert/strict';
import { startBrowser, startServer, stopServer } from './lib.mjs';

// ------------------------------------------------------------- helpers

// Helpers the page's tests run in the page: picture statistics computed
// from the canvas pixels.
function installHelpers() {
  window.__t = {
    pixels() {
      const c = document.getElementById('view');
      return { w: c.width, h: c.height, d: c.getContext('2d').getImageData(0, 0, c.width, c.height).data };
    },
    pixel(x, y) {
      const c = document.getElementById('view');
      return Array.from(c.getContext('2d').getImageData(x, y, 1, 1).data.slice(0, 3));
    },
    // Luminance sum, and the centroid of the brightest pixels (those within
    // 2% of the brightest) in a region (default: the whole picture).
    stats(region) {
      const { w, h, d } = this.pixels();
      const r = region || { x: 0, y: 0, w, h };
      const lum = (i) => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      let max = 0;
      let sum = 0;
      for (let y = r.y; y < r.y + r.h; y++) {
        for (let x = r.x; x < r.x + r.w; x++) {
          const l = lum((y * w + x) * 4);
          sum += l;
          if (l > max) max = l;
        }
      }
      let cx = 0; let cy = 0; let n = 0;
      for (let y = r.y; y < r.y + r.h; y++) {
        for (let x = r.x; x < r.x + r.w; x++) {
          if (lum((y * w + x) * 4) >= max * 0.98) { cx += x; cy += y; n++; }
        }
      }
      return { sum, max, cx: cx / n, cy: cy / n, n, w, h };
    },
    // A hash of a region, to tell pictures apart.
    hash(region) {
      const { w, d } = this.pixels();
      const r = region;
      let hsh = 2166136261;
      for (let y = r.y; y < r.y + r.h; y++) {
        for (let x = r.x; x < r.x + r.w; x++) {
          const i = (y * w + x) * 4;
          hsh = Math.imul(hsh ^ d[i], 16777619) ^ Math.imul(d[i + 1], 31) ^ d[i + 2];
        }
      }
      return hsh >>> 0;
    },
  };
}

// Waits until the page has drawn the newest state (nothing in flight, no
// change waiting) and at least one picture more than `after`.
async function settled(page, after) {
  await page.waitForFunction((n) => {
    const lab = window.__lab;
    return lab && !lab.inflight && !lab.dirty && lab.renders > n;
  }, after, { timeout: 30000 });
}
const renders = (page) => page.evaluate(() => window.__lab.renders);
const stats = (page, region) => page.evaluate((r) => window.__t.stats(r), region);

// Does `action` and waits for the picture it causes.
async function andDrawn(page, action) {
  const n = await renders(page);
  await action();
  await settled(page, n);
}

// Sets a range input as a drag does: the value, then an input event.
async function setSlider(page, id, value) {
  await andDrawn(page, () => page.evaluate(([i, v]) => {
    const s = document.getElementById(i);
    s.value = String(v);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }, [id, value]));
}

async function openLab(context, url) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // Script errors; refused requests (4xx the page shows) are expected.
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) errors.push(m.text());
  });
  await page.addInitScript(installHelpers);
  await page.goto(url);
  await settled(page, 0);
  page.errors = errors;
  return page;
}

// Clicks the screen pixel where the browser drew canvas pixel (x, y) and
// resolves with the pixel the page explained. The canvas is painted black
// with (x, y) white and a screenshot tells where that was drawn, so the
// place clicked does not depend on the page's own arithmetic.
async function clickDrawnPixel(page, x, y) {
  await page.evaluate(([px, py]) => {
    window.scrollTo(0, 0);
    if (!document.getElementById('t-bare')) {
      const st = document.createElement('style');
      st.id = 't-bare';
      st.textContent = '#marker, #gizmos, #overlay, #labels { visibility: hidden !important; }';
      document.head.appendChild(st);
    }
    const c = document.getElementById('view');
    const g = c.getContext('2d');
    g.fillStyle = '#000';
    g.fillRect(0, 0, c.width, c.height);
    g.fillStyle = '#fff';
    g.fillRect(px, py, 1, 1);
  }, [x, y]);
  const shot = (await page.screenshot()).toString('base64');
  const found = await page.evaluate(async (png) => {
    const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${png}`)).blob());
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d');
    g.drawImage(bmp, 0, 0);
    const dpr = window.devicePixelRatio;
    const r = document.getElementById('view').getBoundingClientRect();
    // Only the canvas's box (and a pixel round it): the page has white text.
    const [x0, y0] = [Math.max(0, Math.floor(r.left * dpr) - 1), Math.max(0, Math.floor(r.top * dpr) - 1)];
    const [x1, y1] = [Math.min(bmp.width, Math.ceil(r.right * dpr) + 1), Math.min(bmp.height, Math.ceil(r.bottom * dpr) + 1)];
    const d = g.getImageData(x0, y0, x1 - x0, y1 - y0).data;
    let box = null;
    for (let sy = y0; sy < y1; sy++) {
      for (let sx = x0; sx < x1; sx++) {
        const i = ((sy - y0) * (x1 - x0) + (sx - x0)) * 4;
        // Wholly white: at a fractional ratio the device pixels on the
        // drawn pixel's edges are blends.
        if (d[i] + d[i + 1] + d[i + 2] > 740) {
          box = box || { l: sx, t: sy, r: sx, b: sy };
          box.l = Math.min(box.l, sx); box.t = Math.min(box.t, sy);
          box.r = Math.max(box.r, sx); box.b = Math.max(box.b, sy);
        }
      }
    }
    return box && { x: (box.l + box.r + 1) / 2 / dpr, y: (box.t + box.b + 1) / 2 / dpr };
  }, shot);
  assert.ok(found, `canvas pixel (${x}, ${y}) is drawn on the screen`);
  const before = await page.evaluate(() => window.__lab.explains || 0);
  await page.mouse.click(found.x, found.y);
  await page.waitForFunction((n) => (window.__lab.explains || 0) > n, before);
  return page.evaluate(() => window.__lab.explained.pixel);
}

async function press(page, key, times = 1) {
  for (let i = 0; i < times; i++) {
    await andDrawn(page, () => page.keyboard.press(key));
  }
}

const median = (xs) => {
  const s = xs.slice().sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const percentile = (xs, p) => {
  const s = xs.slice().sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.ceil((p / 100) * s.length) - 1)];
};

// Input-to-picture latency: `count` slider changes, each timed from the
// input event to the frame after the new picture is drawn.
async function latency(page, count, id, values) {
  return page.evaluate(async ([n, sliderId, vals]) => {
    const slider = document.getElementById(sliderId);
    window.__lab.serverMs.length = 0;
    const times = [];
    for (let i = 0; i < n; i++) {
      const drawn = new Promise((resolve) => {
        const on = () => {
          const lab = window.__lab;
          if (lab.inflight || lab.dirty) return;
          window.removeEventListener('lab:drawn', on);
          requestAnimationFrame(() => resolve(performance.now()));
        };
        window.addEventListener('lab:drawn', on);
      });
      const t0 = performance.now();
      slider.value = String(vals[i % vals.length]);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      times.push((await drawn) - t0);
    }
    return { times, server: window.__lab.serverMs.slice() };
  }, [count, id, values]);
}

// ------------------------------------------------------------ the test

const EXPLAIN_EXAMPLE = {
  version: 1,
  pixel: [400, 300],
  size: [800, 600],
  lighting: 'phong',
  shading: 'phong',
  hit: true,
  background: [0, 0, 0],
  surface: { kind: 'object', object: 0, shape: 'sphere', wall: null, name: 'sphere (object 0)' },
  polygon: { index: 1568, kind: 'triangle', part: 0, triangle: 1568, face_normal: [0.0462, 0.3365, 0.9405], centroid: [5.0453, 2.0278, 6.4001] },
  p: [5.0031, 1.9709, 6.4226],
  distance: 3.2449,
  normal: { source: 'interpolated', description: 'Phong shading: the vertex normals interpolated', N: [0.0018, 0.3143, 0.9493] },
  material: { base: [1, 1, 1], spec: [1, 1, 1], ka: 0.1, kd: 1, ks: 0.5, alpha: 10 },
  evaluations: [{
    at: 'point', vertex: null, weight: 1, p: [5.0031, 1.9709, 6.4226], N: [0.0018, 0.3143, 0.9493], V: [-0.00096, 0.3171, 0.9484],
    lights: [{
      index: 0, type: 'point', position: [7.5, 8, 8], direction: null, colour: [1, 1, 1], intensity: [40, 40, 40],
      falloff: 'inverse-square', i_formula: 'i = I / |p − p0|²', distance: 6.7136, cone: null, i: [0.8875, 0.8875, 0.8875],
      L: [0.3719, 0.898, 0.235], n_dot_l: 0.5059, R: [-0.3701, -0.5801, 0.7257], r_dot_v: 0.5046,
      H: [0.2, 0.7, 0.68], n_dot_h: 0.93, specular_vector: 'R',
      terms: {
        ambient: { used: true, formula: 'ka · i · Cb ⊙ Cl', substituted: '0.1 · 0.8875 · (1 ⊙ 1)', note: null, value: [0.0887, 0.0887, 0.0887] },
        diffuse: { used: true, formula: 'kd · max(0, N·L) · i · Cb ⊙ Cl', substituted: '1 · max(0, 0.5059) · 0.8875 · (1 ⊙ 1)', note: null, value: [0.449, 0.449, 0.449] },
        specular: { used: true, formula: 'ks · max(0, R·V)^alpha · i · Cs ⊙ Cl', substituted: '0.5 · max(0, 0.5046)^10 · 0.8875 · (1 ⊙ 1)', note: null, value: [0.000475, 0.000475, 0.000475] },
      },
      sum: [0.5382, 0.5382, 0.5382],
      glossiness_hint: 'a light field from a newer version',
    }],
    sum: [0.5382, 0.5382, 0.5382],
    clamped: [0.5382, 0.5382, 0.5382],
  }],
  combine: { formula: 'the colour evaluated at p', weights: [1], value: [0.5382, 0.5382, 0.5382] },
  colour: [0.5382, 0.5382, 0.5382],
  output: 'final = round(255 · clamp(colour, 0, 1)) per channel (docs/MODELS.md#output)',
  final: [137, 137, 137],
  future_field: { from: 'a newer explain', numbers: [1, 2, 3] },
};

async function main() {
  const server = await startServer();
  const browser = await startBrowser();
  const results = [];
  const step = async (name, fn) => {
    const t = Date.now();
    await fn();
    results.push(name);
    console.log(`ok - ${name} (${Date.now() - t} ms)`);
  };
  try {
    const page = await openLab(browser.context, server.url);
    const whole = { x: 0, y: 0, w: 800, h: 600 };

    await step('the page opens on the served scene at 800x600', async () => {
      const s = await stats(page);
      assert.equal(s.w, 800);
      assert.equal(s.h, 600);
      assert.ok(s.max >= 200, `the default scene's lit side is bright (max ${s.max})`);
      assert.equal(await page.inputValue('#lighting'), 'Lambert');
      assert.equal(await page.inputValue('#shading'), 'Gouraud');
    });

    await step('switching the lighting model to Phong adds ambient and specular light', async () => {
      const before = await stats(page);
      const h0 = await page.evaluate((r) => window.__t.hash(r), whole);
      await andDrawn(page, () => page.selectOption('#lighting', 'Phong'));
      const after = await stats(page);
      const h1 = await page.evaluate((r) => window.__t.hash(r), whole);
      assert.notEqual(h0, h1, 'the picture changed');
      // docs/MODELS.md#lighting-models with kd = 1: Phong = Lambert's diffuse + ambient + specular.
      assert.ok(after.sum > before.sum, `brighter: ${after.sum} > ${before.sum}`);
      const scene = await page.evaluate(() => window.__lab.shown.scene);
      assert.match(scene, /"LightingModel":"Phong"/);
    });

    await step('arrow keys move the light, and the brightest region follows', async () => {
      // Lambert: the brightest region is where N points at the light.
      await andDrawn(page, () => page.selectOption('#lighting', 'Lambert'));
      await page.focus('#frame');
      const x0 = Number(await page.inputValue('#lx'));
      const a = await stats(page);
      await press(page, 'ArrowLeft', 8);
      const x1 = Number(await page.inputValue('#lx'));
      assert.ok(x1 < x0, `light x ${x0} -> ${x1}`);
      const b = await stats(page);
      assert.ok(b.cx < a.cx - 5, `the bright region moved left: ${a.cx.toFixed(1)} -> ${b.cx.toFixed(1)}`);
      await press(page, 'ArrowRight', 12);
      const c = await stats(page);
      assert.ok(c.cx > b.cx + 5, `the bright region moved right: ${b.cx.toFixed(1)} -> ${c.cx.toFixed(1)}`);
      const y0 = Number(await page.inputValue('#ly'));
      await press(page, 'ArrowDown', 10);
      const d = await stats(page);
      assert.ok(Number(await page.inputValue('#ly')) < y0);
      assert.ok(d.cy > c.cy + 5, `lower light, lower bright region: ${c.cy.toFixed(1)} -> ${d.cy.toFixed(1)}`);
      const z0 = Number(await page.inputValue('#lz'));
      await press(page, 'PageUp', 2);
      assert.ok(Number(await page.inputValue('#lz')) < z0, 'PageUp moves the light away from the observer (towards -z)');
      await press(page, 'PageDown', 2);
      assert.equal(Number(await page.inputValue('#lz')), z0);
    });

    await step('a focused menu or slider keeps its arrow keys; elsewhere they move the light; the picture is shown 1:1', async () => {
      const lx = () => page.inputValue('#lx');
      const x0 = await lx();
      // A menu: its arrows choose, the light stays.
      await page.focus('#lighting');
      await andDrawn(page, () => page.keyboard.press('ArrowDown'));
      assert.notEqual(await page.inputValue('#lighting'), 'Lambert', 'ArrowDown chose the next model');
      await andDrawn(page, () => page.keyboard.press('ArrowUp'));
      assert.equal(await page.inputValue('#lighting'), 'Lambert', 'ArrowUp chose Lambert again');
      assert.equal(await lx(), x0, 'the light did not move');
      // A slider: its arrows move it, the light stays.
      await andDrawn(page, () => page.selectOption('#lighting', 'Phong'));
      await page.focus('#ka');
      const ka0 = Number(await page.inputValue('#ka'));
      await andDrawn(page, () => page.keyboard.press('ArrowRight'));
      const ka1 = Number(await page.inputValue('#ka'));
      assert.ok(ka1 > ka0, `ArrowRight moved ka: ${ka0} -> ${ka1}`);
      await andDrawn(page, () => page.keyboard.press('ArrowLeft'));
      assert.equal(Number(await page.inputValue('#ka')), ka0, 'ArrowLeft moved it back');
      assert.equal(await lx(), x0, 'the light did not move');
      // Escape gives the keys back to the light.
      await page.keyboard.press('Escape');
      assert.equal(await page.evaluate(() => document.activeElement.id), 'frame');
      await press(page, 'ArrowLeft', 2);
      assert.ok(Number(await lx()) < Number(x0), 'the light moved');
      // A checkbox has no arrow keys of its own: they move the light.
      await page.focus('#show-lights');
      await press(page, 'ArrowRight', 2);
      assert.equal(await lx(), x0, 'the light moved back');
      assert.equal(await page.inputValue('#lighting'), 'Phong');
      assert.equal(Number(await page.inputValue('#ka')), ka0);
      // The page says so.
      assert.match(await page.textContent('#keys'), /slider, menu or text field/);
      await andDrawn(page, () => page.selectOption('#lighting', 'Lambert'));
      const box = await page.evaluate(() => {
        const c = document.getElementById('view');
        const r = c.getBoundingClientRect();
        return { w: c.width, h: c.height, cssW: r.width, cssH: r.height };
      });
      assert.equal(`${box.cssW}x${box.cssH}`, `${box.w}x${box.h}`, 'one canvas pixel per CSS pixel');
      assert.equal(await page.isChecked('#aim'), false, 'the scene\'s own light directions are kept unless asked');
    });

    await step('a move out of the room stops at the wall and the page says so', async () => {
      await press(page, 'ArrowRight', 30);
      assert.equal(Number(await page.inputValue('#lx')), 10, 'the light stops at x = width');
      const status = await page.textContent('#status');
      assert.match(status, /stopped at the wall/);
      await press(page, 'ArrowUp', 30);
      assert.equal(Number(await page.inputValue('#ly')), 10);
      assert.match(await page.textContent('#status'), /stopped at the ceiling/);
    });

    await step('p, s, d, a set the light type; + and - the intensity; r resets', async () => {
      for (const [key, type] of [['s', 'spotlight'], ['d', 'directional'], ['a', 'ambient'], ['p', 'point']]) {
        await press(page, key);
        assert.equal(await page.inputValue('#light-type'), type);
        const scene = JSON.parse(await page.evaluate(() => window.__lab.shown.scene));
        assert.equal(scene.LightSource[0].type, type);
      }
      const i0 = Number(await page.textContent('#intensity-out'));
      const s0 = await stats(page);
      await press(page, '+');
      const i1 = Number(await page.textContent('#intensity-out'));
      assert.ok(i1 > i0, `intensity ${i0} -> ${i1}`);
      assert.ok((await stats(page)).sum > s0.sum, 'a brighter light, a brighter picture');
      await press(page, '-', 2);
      assert.ok(Number(await page.textContent('#intensity-out')) < i1);
      await press(page, 'r');
      const start = await page.evaluate(() => JSON.stringify(window.__lab.start));
      assert.equal(await page.evaluate(() => window.__lab.shown.scene), start, 'r restores the starting scene');
      assert.equal(Number(await page.inputValue('#lx')), 7.5);
    });

    await step('raising ks brightens the Phong highlight', async () => {
      await andDrawn(page, () => page.selectOption('#lighting', 'Phong'));
      // A dark grey object, so the white highlight stands out.
      await setSlider(page, 'base_colour', '#404040');
      await setSlider(page, 'ks', 0.1);
      const low = await stats(page);
      await setSlider(page, 'ks', 0.9);
      const high = await stats(page);
      assert.equal(await page.textContent('#ks-out'), '0.9');
      assert.ok(high.sum > low.sum, `brighter with more ks: ${high.sum} > ${low.sum}`);
      // Around the highlight (the brightest spot at ks 0.9; its core is
      // saturated either way, so take its surroundings too).
      const box = { x: Math.max(0, Math.round(high.cx) - 50), y: Math.max(0, Math.round(high.cy) - 50), w: 100, h: 100 };
      await setSlider(page, 'ks', 0.1);
      const lowSpot = await stats(page, box);
      await setSlider(page, 'ks', 0.9);
      const highSpot = await stats(page, box);
      assert.ok(highSpot.sum > lowSpot.sum * 1.2, `the highlight brightens: ${lowSpot.sum} -> ${highSpot.sum}`);
      assert.ok(highSpot.max > lowSpot.max, `its peak too: ${lowSpot.max} -> ${highSpot.max}`);
    });

    await step('the menus come from /api/models; GGX shows its roughness slider, which changes the picture', async () => {
      const models = await page.evaluate(async () => (await (await fetch('/api/models')).json()).lighting.map((m) => m.title));
      const menu = await page.$$eval('#lighting option', (o) => o.map((e) => e.value));
      assert.deepEqual(menu, models, 'one menu entry per model the server lists, in its order');
      assert.ok(models.includes('GGX') && models.length >= 12, models.join(', '));
      assert.ok(await page.isHidden('#roughness-row'), 'Phong reads no roughness');
      await andDrawn(page, () => page.selectOption('#lighting', 'GGX'));
      assert.ok(await page.isVisible('#roughness-row'), 'GGX reads roughness');
      assert.ok(await page.isHidden('#alpha-row'), 'GGX reads no alpha');
      assert.match(await page.textContent('#model-doc'), /docs\/MODELS\.md#ggx/);
      await setSlider(page, 'roughness', 0.1);
      const sharp = await stats(page);
      const sharpHash = await page.evaluate(() => window.__t.hash({ x: 0, y: 0, w: 800, h: 600 }));
      await setSlider(page, 'roughness', 0.8);
      const rough = await stats(page);
      assert.equal(await page.textContent('#roughness-out'), '0.8');
      const scene = JSON.parse(await page.evaluate(() => window.__lab.shown.scene));
      assert.equal(scene.LightingModel, 'GGX');
      assert.equal(scene.Object[0].roughness, 0.8);
      assert.notEqual(await page.evaluate(() => window.__t.hash({ x: 0, y: 0, w: 800, h: 600 })), sharpHash);
      assert.ok(sharp.max >= rough.max, `a smooth surface has the brighter highlight: ${sharp.max} >= ${rough.max}`);
      await andDrawn(page, () => page.selectOption('#lighting', 'Phong'));
    });

    await step('dragging a slider draws only the newest state', async () => {
      const n = await renders(page);
      await page.evaluate(() => {
        const s = document.getElementById('ka');
        for (let i = 1; i <= 50; i++) {
          s.value = String(i / 100);
          s.dispatchEvent(new Event('input', { bubbles: true }));
        }
      });
      await settled(page, n);
      const drawn = (await renders(page)) - n;
      assert.ok(drawn <= 2, `50 inputs in one go, ${drawn} pictures drawn`);
      const scene = JSON.parse(await page.evaluate(() => window.__lab.shown.scene));
      assert.equal(scene.Object[0].ka, 0.5, 'the picture shows the last value');
    });

    await step('compare shows every lighting model, labelled, then the three shading models, then the channels', async () => {
      const cat = await page.evaluate(async () => (await fetch('/api/models')).json());
      await andDrawn(page, () => page.selectOption('#compare', 'lighting'));
      const labels = await page.$$eval('#labels .panel span', (s) => s.map((e) => e.textContent));
      assert.deepEqual(labels, cat.lighting.map((m) => m.title));
      const grid = cat.compare.find((c) => c.value === 'lighting');
      const shown = await page.evaluate(() => window.__lab.shown);
      assert.equal(shown.columns, grid.columns);
      assert.equal(shown.rows, grid.rows);
      // Panels keep the picture's shape and their rows its width.
      const [pw, ph] = [Math.floor(800 / grid.columns), Math.floor(600 / grid.columns)];
      assert.equal(shown.width, pw * grid.columns);
      assert.equal(shown.height, ph * grid.rows);
      const hashes = await page.evaluate(([n, cols, w, h]) => [...Array(n).keys()].map((i) =>
        window.__t.hash({ x: (i % cols) * w, y: Math.floor(i / cols) * h, w, h })), [labels.length, grid.columns, pw, ph]);
      assert.equal(new Set(hashes).size, labels.length, 'a different panel for every model');
      // Each label sits over its own panel.
      const boxes = await page.$$eval('#labels .panel', (ps) => ps.map((p) => {
        const r = p.getBoundingClientRect();
        return [Math.round(r.left), Math.round(r.top), Math.round(r.width), Math.round(r.height)];
      }));
      const frame = await page.$eval('#view', (c) => { const r = c.getBoundingClientRect(); return [r.left, r.top, r.width]; });
      assert.equal(new Set(boxes.map((b) => `${b[0]},${b[1]}`)).size, labels.length);
      assert.ok(Math.abs(boxes[1][0] - (frame[0] + frame[2] / grid.columns)) <= 2, 'the second panel is right of the first');
      await andDrawn(page, () => page.selectOption('#compare', 'shading'));
      const labels3 = await page.$$eval('#labels .panel span', (s) => s.map((e) => e.textContent));
      assert.deepEqual(labels3, ['Flat', 'Gouraud', 'Phong']);
      await andDrawn(page, () => page.selectOption('#compare', 'channel'));
      const labels9 = await page.$$eval('#labels .panel span', (s) => s.map((e) => e.textContent));
      assert.deepEqual(labels9, cat.channels.map((c) => c.title));
      await andDrawn(page, () => page.selectOption('#compare', 'off'));
      assert.equal(await page.$$eval('#labels .panel', (p) => p.length), 0);
    });

    await step('clicking a pixel explains it; the final colour is the canvas pixel', async () => {
      const canvas = await page.$('#view');
      const box = await canvas.boundingBox();
      for (const [x, y] of [[400, 300], [420, 260], [30, 580]]) {
        const clicked = await page.evaluate(() => window.__lab.explains || 0);
        await canvas.click({ position: { x: (x + 0.5) * box.width / 800, y: (y + 0.5) * box.height / 600 } });
        await page.waitForFunction((n) => (window.__lab.explains || 0) > n, clicked);
        assert.ok(await page.isVisible('#explain'));
        const text = await page.textContent('#explain-summary');
        const m = text.match(/final = \((\d+), (\d+), (\d+)\)/);
        assert.ok(m, `final colour shown: ${text}`);
        // The pixel under the pointer.
        const at = text.match(/Pixel \((\d+), (\d+)\)/);
        assert.ok(at, `the pixel is named: ${text}`);
        const [ex, ey] = [Number(at[1]), Number(at[2])];
        assert.deepEqual([ex, ey], [x, y], `clicked (${x}, ${y}), explained (${ex}, ${ey})`);
        const pixel = await page.evaluate(([px, py]) => window.__t.pixel(px, py), [ex, ey]);
        assert.deepEqual(m.slice(1).map(Number), pixel, `final colour at (${ex}, ${ey}) is the canvas pixel`);
      }
    });

    await step('an explanation in the full explain format shows N, L, V, R, the terms and unknown fields', async () => {
      await page.route('**/api/explain', (route) => route.fulfill({ json: EXPLAIN_EXAMPLE }));
      const old = await page.evaluate(() => window.__lab.explains || 0);
      await page.click('#view', { position: { x: 400.5, y: 300.5 } });
      await page.waitForFunction((n) => (window.__lab.explains || 0) > n, old);
      await page.unroute('**/api/explain');
      const known = await page.textContent('#explain-known');
      for (const want of ['sphere (object 0)', '1568', 'interpolated', 'Light 0', 'N·L = 0.5059', 'R·V = 0.5046',
        'kd · max(0, N·L) · i · Cb ⊙ Cl', '1 · max(0, 0.5059) · 0.8875 · (1 ⊙ 1)', '(0.5382, 0.5382, 0.5382)',
        'future_field', 'a newer explain', 'glossiness_hint', 'i = I / |p − p0|²']) {
        assert.ok(known.includes(want), `the explanation shows ${want}`);
      }
      const terms = await page.$$eval('#explain-known table.terms tr', (rows) => rows.map((r) => r.textContent));
      assert.ok(terms.some((t) => t.startsWith('diffuse') && t.includes('0.449')), `the diffuse term's value: ${terms}`);
      assert.ok(terms.some((t) => t.startsWith('specular') && t.includes('0.0005')), 'the specular term\'s value');
      const summary = await page.textContent('#explain-summary');
      assert.match(summary, /final = \(137, 137, 137\)/);
      assert.match(summary, /hits sphere \(object 0\), triangle 1568/);
      const vectorRows = await page.$$eval('#explain-known table.vectors th', (t) => t.map((e) => e.textContent));
      for (const v of ['N', 'V', 'L', 'R ★', 'H']) assert.ok(vectorRows.includes(v), `vector ${v} listed`);
      const arrows = await page.$$eval('#overlay line', (l) => l.length);
      assert.equal(arrows, 4, 'N, V, L and R drawn over the picture');
    });

    await step('loading an invalid file shows its problems with codes and fields', async () => {
      const bad = '{ "Height": 10, "Width": 10, "Depth": 10, "LightingModel": "Phong", "ShadingModel": "Flat",\n'
        + '  "Object": [{ "type": "sphere", "ka": 2, "base_colour": [300, 0, 0] }] }';
      const before = await page.evaluate(() => window.__lab.shown.scene);
      await page.setInputFiles('#file', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(bad) });
      await page.waitForSelector('#problems:not([hidden])');
      const text = await page.textContent('#problems');
      assert.match(text, /bad\.json was not loaded/);
      assert.match(text, /COEFFICIENT_TOO_HIGH/);
      assert.match(text, /Object\[0\]\.ka/);
      assert.match(text, /INVALID_R/);
      assert.match(text, /Object\[0\]\.base_colour/);
      assert.match(text, /bad\.json:2:/, 'with the line');
      assert.equal(await page.evaluate(() => window.__lab.shown.scene), before, 'the scene is unchanged');
      const malformed = '{ "Height": 10, "Width": }';
      await page.setInputFiles('#file', { name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from(malformed) });
      await page.waitForFunction(() => /broken\.json was not loaded/.test(document.getElementById('problems').textContent));
      assert.match(await page.textContent('#problems'), /PARSE_ERROR/);
    });

    await step('a file missing its size and models asks whether to use the defaults', async () => {
      const text = '{ "Object": { "type": "cube", "position": [5, 1, 5] } }';
      await page.setInputFiles('#file', { name: 'nosize.json', mimeType: 'application/json', buffer: Buffer.from(text) });
      await page.waitForSelector('#ask:not([hidden])');
      const q = await page.textContent('#ask-text');
      for (const k of ['Height', 'Width', 'Depth', 'LightingModel', 'ShadingModel']) assert.match(q, new RegExp(k));
      assert.match(q, /Width = 10/);
      const n = await renders(page);
      await page.click('#ask-yes');
      await settled(page, n);
      assert.equal(await page.inputValue('#shape'), 'cube');
      assert.match(await page.textContent('#status'), /Loaded nosize\.json/);
      const scene = JSON.parse(await page.evaluate(() => window.__lab.shown.scene));
      assert.equal(scene.Width, 10);
      assert.equal(scene.Object[0].type, 'cube');
    });

    await step('saving writes the current scene as a scene file', async () => {
      const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
      assert.equal(download.suggestedFilename(), 'scene.json');
      const stream = await download.createReadStream();
      let text = '';
      for await (const chunk of stream) text += chunk;
      const saved = JSON.parse(text);
      const shown = JSON.parse(await page.evaluate(() => window.__lab.shown.scene));
      assert.deepEqual(saved, shown);
    });

    await step('the Code view shows the shaders of the models shown and downloads the page', async () => {
      await andDrawn(page, () => page.selectOption('#lighting', 'Blinn-Phong'));
      await page.click('#code summary');
      await page.waitForFunction(() => document.getElementById('code').dataset.shown === 'true', null, { timeout: 30000 });
      const frag = await page.textContent('#code-fragment');
      assert.match(frag, /^#version 330 core/);
      assert.match(frag, /Blinn-Phong lighting \(docs\/MODELS\.md#blinn-phong\)/);
      // Under the lab's Gouraud shading the lighting is in the vertex shader.
      assert.match(await page.textContent('#code-vertex'), /vec3 specular_term\(Local x\)/);
      assert.match(await page.textContent('#code-wgsl'), /@fragment/);
      // Another model: the code follows the picture.
      await andDrawn(page, () => page.selectOption('#lighting', 'Toon'));
      await page.waitForFunction(() => /Toon lighting/.test(document.getElementById('code-fragment').textContent), null, { timeout: 30000 });
      const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download-page')]);
      assert.match(download.suggestedFilename(), /^lightlab-toon-.*\.html$/);
      const stream = await download.createReadStream();
      let html = '';
      for await (const chunk of stream) html += chunk;
      assert.match(html, /<canvas id="picture" width="\d+" height="\d+"/);
      await page.click('#code summary');
      await andDrawn(page, () => page.selectOption('#lighting', 'Phong'));
    });

    await step('the Object and Light menus choose which object and light the controls edit', async () => {
      await andDrawn(page, () => page.evaluate(() => {
        const lab = window.__lab;
        lab.scene.Object = [lab.scene.Object[0], { type: 'cube', position: [2.5, 1, 4], size: 0.8 }];
        lab.scene.LightSource = [lab.scene.LightSource[0], { type: 'point', position: [2, 8, 8], intensity: 10 }];
        document.getElementById('lighting').dispatchEvent(new Event('input'));
      }));
      await page.waitForFunction(() => document.querySelectorAll('#object-pick option').length === 2);
      const firstShape = await page.evaluate(() => window.__lab.scene.Object[0].type);
      await page.selectOption('#object-pick', '1');
      assert.equal(await page.inputValue('#shape'), 'cube', 'the menu shows object 1');
      await andDrawn(page, () => page.selectOption('#shape', 'torus'));
      let scene = JSON.parse(await page.evaluate(() => window.__lab.shown.scene));
      assert.equal(scene.Object[1].type, 'torus');
      assert.equal(scene.Object[0].type, firstShape, 'object 0 is untouched');
      await page.selectOption('#light-pick', '1');
      const x0 = Number(await page.inputValue('#lx'));
      assert.equal(x0, 2, 'the sliders show light 1');
      await page.focus('#frame');
      await press(page, 'ArrowRight', 1);
      scene = JSON.parse(await page.evaluate(() => window.__lab.shown.scene));
      assert.ok(scene.LightSource[1].position[0] > 2, 'light 1 moved');
      const start = JSON.parse(await page.evaluate(() => JSON.stringify(window.__lab.start)));
      assert.deepEqual(scene.LightSource[0].position, start.LightSource[0].position, 'light 0 stayed');
      await andDrawn(page, () => page.keyboard.press('r'));
      assert.equal(await page.inputValue('#object-pick'), '0');
    });

    await step('the lights are drawn over the picture and can be hidden', async () => {
      assert.equal(await page.isChecked('#show-lights'), true);
      // A light in view: in the middle of the room, at the eye's height.
      await setSlider(page, 'lz', 5);
      await setSlider(page, 'ly', 3.5);
      await page.focus('#frame');
      await andDrawn(page, () => page.keyboard.press('s'));
      const spot = await page.evaluate(() => ({
        circles: document.querySelectorAll('#gizmos circle.spotlight').length,
        cone: document.querySelectorAll('#gizmos line.cone').length,
        label: document.querySelector('#gizmos text') && document.querySelector('#gizmos text').textContent,
      }));
      assert.deepEqual(spot, { circles: 1, cone: 4, label: '#0 spotlight' });
      await andDrawn(page, () => page.keyboard.press('d'));
      assert.equal(await page.evaluate(() => document.querySelectorAll('#gizmos line.directional').length), 1);
      await page.click('#show-lights');
      assert.equal(await page.evaluate(() => document.getElementById('gizmos').childElementCount), 0);
      await page.click('#show-lights');
      await andDrawn(page, () => page.keyboard.press('p'));
      assert.equal(await page.evaluate(() => document.querySelectorAll('#gizmos circle.point').length), 1);
    });

    await step('the Channel menu draws one term on its own; the parts add up to the picture', async () => {
      // Phong shading: clamping happens at the pixel (under Gouraud it
      // happens at the vertices, so a pixel below 255 may still be clamped).
      await andDrawn(page, () => page.selectOption('#lighting', 'Phong'));
      await andDrawn(page, () => page.selectOption('#shading', 'Phong'));
      const whole = await page.evaluate(() => window.__t.pixels().d.slice());
      const parts = [];
      for (const c of ['ambient', 'diffuse', 'specular']) {
        await andDrawn(page, () => page.selectOption('#channel', c));
        parts.push(await page.evaluate(() => window.__t.pixels().d.slice()));
      }
      const diffuse = parts[1];
      let changedPx = 0;
      let fits = 0;
      let unclamped = 0;
      for (let i = 0; i < whole.length; i += 4) {
        if (whole[i] !== diffuse[i]) changedPx++;
        if (whole[i] < 255 && whole[i + 1] < 255 && whole[i + 2] < 255) {
          unclamped++;
          if ([0, 1, 2].every((c) => Math.abs(parts[0][i + c] + parts[1][i + c] + parts[2][i + c] - whole[i + c]) <= 3)) fits++;
        }
      }
      assert.ok(changedPx > 1000, `the diffuse channel differs from the picture (${changedPx} pixels)`);
      assert.ok(fits / unclamped >= 0.99, `${(100 * fits / unclamped).toFixed(2)} % of unclamped pixels add up`);
      // A click still explains the pixel.
      await page.click('#view', { position: { x: 400, y: 300 } });
      await page.waitForFunction(() => !document.getElementById('explain').hidden, null, { timeout: 30000 });
      await andDrawn(page, () => page.selectOption('#channel', 'final'));
      const back = await page.evaluate(() => window.__t.pixels().d.slice());
      assert.deepEqual(back, whole, 'the final channel is the picture again');
      await andDrawn(page, () => page.selectOption('#shading', 'Gouraud'));
    });

    await step('the lobe and energy view shows the model\'s albedo curve and follows a click', async () => {
      await andDrawn(page, () => page.selectOption('#lighting', 'GGX'));
      // Phong shading: the point clicked is where the model is evaluated.
      await andDrawn(page, () => page.selectOption('#shading', 'Phong'));
      await page.waitForFunction(() => document.getElementById('plots').dataset.shown === 'GGX', null, { timeout: 30000 });
      // The albedo plot has the model's curve and the ρ = 1 line; the
      // sentence says where GGX creates energy.
      assert.ok(await page.$('#plot-albedo svg polyline'), 'an albedo curve is drawn');
      assert.match(await page.textContent('#plots-summary'), /GGX creates energy/);
      assert.ok(await page.$('#plot-lobe svg polyline.lobe'), 'a polar lobe is drawn');
      assert.ok(await page.$('#plot-cartesian svg polyline.lobe'), 'a cartesian lobe is drawn');
      assert.match(await page.getAttribute('#plot-solid', 'src'), /^data:image\/png;base64,/);
      // A click on the sphere plots the lobe at that point, V marked; a
      // click elsewhere on it moves both.
      const clickAt = async (x, y) => {
        const before = await page.textContent('#plots-incidence');
        await page.click('#view', { position: { x, y } });
        await page.waitForFunction((b) => document.getElementById('plots-incidence').textContent !== b, before, { timeout: 30000 })
          .catch(async (e) => {
            const now = await page.textContent('#plots-incidence');
            const summary = await page.textContent('#plots-summary');
            throw new Error(`the plots did not follow the click at (${x}, ${y}): ${before} → ${now}; ${summary}; page errors: ${page.errors.join('; ')}; ${e.message}`);
          });
        return page.textContent('#plots-incidence');
      };
      const first = await clickAt(385, 285);
      assert.match(first, /V at -?\d/);
      assert.ok(await page.$('#plot-lobe svg line.view'), 'V is drawn on the polar lobe');
      const second = await clickAt(365, 250);
      assert.notEqual(second, first, `the incidence follows the click (${first} → ${second})`);
      await andDrawn(page, () => page.selectOption('#lighting', 'Phong'));
      await andDrawn(page, () => page.selectOption('#shading', 'Gouraud'));
      await page.waitForFunction(() => document.getElementById('plots').dataset.shown === 'Phong', null, { timeout: 30000 });
    });

    await step('the normal channel and the Vertex normals menu', async () => {
      await andDrawn(page, () => page.selectOption('#channel', 'normal'));
      // At the picture's centre the sphere faces the camera: (N + 1)/2 has
      // blue above red and green.
      const [r, g, b] = await page.evaluate(() => window.__t.pixel(400, 300));
      assert.ok(b > 180 && b > r && b > g, `normal colour at the centre (${r}, ${g}, ${b})`);
      const welded = await page.evaluate(() => window.__t.pixels().d.slice());
      await andDrawn(page, () => page.selectOption('#normals', 'face'));
      assert.match(await page.evaluate(() => JSON.stringify(window.__lab.scene)), /"normals":\s*"face"/);
      const face = await page.evaluate(() => window.__t.pixels().d.slice());
      let changed = 0;
      for (let i = 0; i < face.length; i += 4) if (face[i] !== welded[i]) changed++;
      assert.ok(changed > 1000, `face normals change the normal channel (${changed} pixels)`);
      await andDrawn(page, () => page.selectOption('#normals', 'welded'));
      assert.doesNotMatch(await page.evaluate(() => JSON.stringify(window.__lab.scene)), /normals/);
      await andDrawn(page, () => page.selectOption('#channel', 'final'));
    });

    await step('two tabs keep their own scenes', async () => {
      const other = await openLab(browser.context, server.url);
      await andDrawn(other, () => other.selectOption('#shape', 'torus'));
      const mine = await page.evaluate(() => window.__lab.shown.scene);
      await andDrawn(page, () => page.selectOption('#lighting', 'Blinn-Phong'));
      const theirs = JSON.parse(await other.evaluate(() => window.__lab.shown.scene));
      assert.equal(theirs.Object[0].type, 'torus');
      assert.equal(theirs.LightingModel, 'Lambert');
      assert.notEqual(mine, await page.evaluate(() => window.__lab.shown.scene));
      assert.equal(JSON.parse(await page.evaluate(() => window.__lab.shown.scene)).Object[0].type, 'cube');
      assert.deepEqual(other.errors, []);
      await other.close();
    });

    assert.deepEqual(page.errors, [], 'no script errors on the page');

    // ------------------------------------------- clicks and the layout
    await step('a click explains the pixel drawn under it, at fractional offsets and device pixel ratios', async () => {
      // 1.5 is also what a zoom of 150 % gives.
      for (const dpr of [1, 2, 1.5]) {
        const b = dpr === 1 ? browser : await startBrowser({ width: 1500, height: 1100 }, dpr);
        try {
          const p = await openLab(b.context, server.url);
          for (const offset of [0.109, 0.5, 0.75, 0]) {
            // Shifts the picture so that its top and left edges are
            // `offset` past a whole CSS pixel.
            const top = await p.evaluate((o) => {
              const frame = document.getElementById('frame');
              const view = document.getElementById('view');
              frame.style.margin = '0';
              const r = view.getBoundingClientRect();
              const past = (v) => (((o - (v % 1)) % 1) + 1) % 1;
              frame.style.marginTop = `${past(r.top)}px`;
              frame.style.marginLeft = `${past(r.left)}px`;
              return view.getBoundingClientRect().top;
            }, offset);
            assert.ok(Math.abs((top % 1) - offset) < 0.02 || Math.abs((top % 1) - offset) > 0.98, `the canvas's top is at ${top}, ${offset} past a whole pixel`);
            for (const [x, y] of [[100, 100], [799, 599], [0, 0], [400, 301]]) {
              const explained = await clickDrawnPixel(p, x, y);
              assert.deepEqual(explained, [x, y], `devicePixelRatio ${dpr}, offset ${offset}: clicked the drawn (${x}, ${y})`);
            }
          }
          assert.deepEqual(p.errors, []);
          await p.close();
        } finally {
          if (b !== browser) await b.close();
        }
      }
    });

    await step('the explanation is in sight after a click at 1280 and 1920 wide; at 1024 the picture is whole', async () => {
      for (const [width, height] of [[1280, 800], [1920, 1080]]) {
        const p = await openLab(browser.context, server.url);
        await p.setViewportSize({ width, height });
        const clicked = await p.evaluate(() => window.__lab.explains || 0);
        await p.click('#view', { position: { x: 400.5, y: 300.5 } });
        await p.waitForFunction((n) => (window.__lab.explains || 0) > n, clicked);
        const { ex, view } = await p.evaluate(() => {
          const box = (id) => {
            const r = document.getElementById(id).getBoundingClientRect();
            return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
          };
          return { ex: box('explain'), view: { w: innerWidth, h: innerHeight } };
        });
        const inside = ex.left >= 0 && ex.top >= 0 && ex.right <= view.w && ex.bottom <= view.h;
        assert.ok(inside, `${width}x${height}: the explanation ${JSON.stringify(ex)} is in the window ${JSON.stringify(view)}`);
        if (width === 1920) {
          const canvas = await p.evaluate(() => document.getElementById('view').getBoundingClientRect().right);
          assert.ok(ex.left >= canvas, `1920 wide: the explanation (left ${ex.left}) is beside the picture (right ${canvas})`);
        }
        assert.deepEqual(p.errors, []);
        await p.close();
      }
      const p = await openLab(browser.context, server.url);
      await p.setViewportSize({ width: 1024, height: 768 });
      const seen = await p.evaluate(() => {
        const c = document.getElementById('view');
        const r = c.getBoundingClientRect();
        // The picture's corners are the canvas itself, seen: no scroller
        // clips it and nothing covers it.
        const corners = [[r.left + 0.5, r.top + 0.5], [r.right - 0.5, r.top + 0.5],
          [r.left + 0.5, r.bottom - 0.5], [r.right - 0.5, r.bottom - 0.5]];
        const stage = document.getElementById('stage');
        return {
          rect: { left: r.left, top: r.top, right: r.right, bottom: r.bottom, w: r.width, h: r.height },
          window: { w: document.documentElement.clientWidth, h: innerHeight },
          corners: corners.map(([x, y]) => document.elementFromPoint(x, y) === c),
          scrolls: stage.scrollWidth > stage.clientWidth,
        };
      });
      assert.equal(`${seen.rect.w}x${seen.rect.h}`, '800x600');
      assert.ok(seen.rect.left >= 0 && seen.rect.top >= 0 && seen.rect.right <= seen.window.w
        && seen.rect.bottom <= seen.window.h, `1024 wide: the picture ${JSON.stringify(seen.rect)} is in the window ${JSON.stringify(seen.window)}`);
      assert.deepEqual(seen.corners, [true, true, true, true], 'its four corners are seen');
      assert.equal(seen.scrolls, false, 'in no inner scroller');
      assert.deepEqual(p.errors, []);
      await p.close();
    });

    // ------------------------------------------------------- latency
    await step('input-to-picture latency at 800x600 (a figure, not asserted)', async () => {
      const runs = [
        // Moving the light: the renderer keeps its tessellation.
        ['light x', 'lx', [4, 6]],
        // A material change (see the note in the lab's renderer pool).
        ['ks', 'ks', [0.3, 0.9]],
      ];
      for (const format of ['rgba', 'png']) {
        const p = await openLab(browser.context, `${server.url}?format=${format}`);
        await andDrawn(p, () => p.selectOption('#lighting', 'Phong'));
        await andDrawn(p, () => p.selectOption('#shading', 'Phong'));
        assert.equal((await stats(p)).w, 800);
        for (const [name, id, values] of runs) {
          await latency(p, 5, id, values); // warm up
          const { times, server: srv } = await latency(p, 50, id, values);
          console.log(`# latency ${format.toUpperCase()} 800x600 Phong lighting, Phong shading, 50 changes of ${name}: `
            + `median ${median(times).toFixed(1)} ms, p95 ${percentile(times, 95).toFixed(1)} ms `
            + `(server render median ${median(srv).toFixed(1)} ms)`);
        }
        assert.deepEqual(p.errors, []);
        await p.close();
      }
    });
    console.log(`# ${results.length} checks passed`);
  } finally {
    await browser.close();
    stopServer(server);
  }
}

main().catch((err) => {
  console.error('not ok -', err && err.stack ? err.stack : err);
  process.exitCode = 1;
});
