// `lightlab export --format html` in headless Chromium: the page, opened
// from disk, draws lightlab's picture. For each case the canvas pixels are
// compared with `lightlab render` of the same scene and size; the share of
// pixels within 2/255 and the largest difference are printed, and the share
// must reach 98 % (96 % under Flat shading). Exits non-zero on any failure.
//
// It runs the binary named by LIGHTLAB_BIN when set, else
// target/release/lightlab.
//
//   cargo build --release && (cd tests/browser && npm ci) && node tests/browser/export.test.mjs
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { lightlabBin, root, startBrowser } from './lib.mjs';

const bin = lightlabBin();
const trio = path.join(root, 'tests', 'data', 'export-trio.json');

const CASES = [
  { name: 'default scene, Blinn-Phong, Phong shading', scene: null, lighting: 'blinn-phong', shading: 'phong' },
  { name: 'default scene, GGX, Gouraud shading', scene: null, lighting: 'ggx', shading: 'gouraud' },
  { name: 'default scene, Oren-Nayar, Flat shading', scene: null, lighting: 'oren-nayar', shading: 'flat' },
  { name: 'teapot, torus and cube; spot, point and ambient lights; Phong, Phong shading', scene: trio, lighting: 'phong', shading: 'phong' },
  { name: 'teapot, torus and cube; Toon, Flat shading, sRGB output', scene: trio, lighting: 'toon', shading: 'flat', gamma: true },
];
const SIZE = '640x480';
const TOLERANCE = 2;

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'lightlab-export-'));
const browser = await startBrowser({ width: 1000, height: 800 });
let failures = 0;
try {
  for (const [i, c] of CASES.entries()) {
    const args = [...(c.scene ? [c.scene] : []), '--size', SIZE, '--lighting', c.lighting, '--shading', c.shading,
      ...(c.gamma ? ['--gamma'] : [])];
    const png = path.join(dir, `case${i}.png`);
    const html = path.join(dir, `case${i}.html`);
    execFileSync(bin, ['render', ...args, '-o', png]);
    execFileSync(bin, ['export', ...args, '-o', html]);
    const page = await browser.context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push(`fetched ${r.url()}`); });
    await page.goto(pathToFileURL(html).href);
    await page.waitForFunction(() => document.body.dataset.drawn, null, { timeout: 60000 });
    const reference = fs.readFileSync(png).toString('base64');
    const r = await page.evaluate(async ({ reference, tolerance }) => {
      const canvas = document.getElementById('picture');
      const style = getComputedStyle(canvas);
      const gl = canvas.getContext('webgl2');
      const w = canvas.width;
      const h = canvas.height;
      const got = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, got);
      const blob = new Blob([Uint8Array.from(atob(reference), (ch) => ch.charCodeAt(0))], { type: 'image/png' });
      const bitmap = await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
      const off = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = off.getContext('2d');
      ctx.drawImage(bitmap, 0, 0);
      const want = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
      let within = 0;
      let largest = 0;
      let atEdge = 0;
      let largestInside = 0;
      // A pixel is at an edge when a neighbour of it in lightlab's picture
      // differs from it by more than the tolerance: there coverage decides
      // which of two colours a pixel gets.
      const edge = (x, y) => {
        const k = (y * w + x) * 4;
        for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
          const nx = x + dx;
          const ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const n = (ny * w + nx) * 4;
          for (let c = 0; c < 3; c++) if (Math.abs(want[k + c] - want[n + c]) > tolerance) return true;
        }
        return false;
      };
      for (let y = 0; y < h; y++) {
        for (let x = 0; x < w; x++) {
          const g = ((h - 1 - y) * w + x) * 4; // readPixels rows run bottom-up
          const k = (y * w + x) * 4;
          let d = 0;
          for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(got[g + c] - want[k + c]));
          if (d <= tolerance) within++;
          else if (edge(x, y)) atEdge++;
          else if (d > largestInside) largestInside = d;
          if (d > largest) largest = d;
        }
      }
      return {
        drawn: document.body.dataset.drawn, w, h, cssW: style.width, cssH: style.height,
        refW: bitmap.width, refH: bitmap.height, share: within / (w * h), largest,
        off: w * h - within, atEdge, largestInside,
      };
    }, { reference, tolerance: TOLERANCE });
    const need = c.shading === 'flat' ? 0.96 : 0.98;
    const line = `${c.name}: ${(100 * r.share).toFixed(3)} % of ${r.w}x${r.h} pixels within ${TOLERANCE}/255 `
      + `(needs ${100 * need} %), largest difference ${r.largest}/255; of the ${r.off} other pixels ${r.atEdge} lie at an edge, `
      + `the rest differ by at most ${r.largestInside}/255`;
    console.log(line);
    try {
      assert.equal(r.drawn, 'true', `the page drew (${errors.join('; ')})`);
      assert.deepEqual(errors, [], 'no script errors and nothing fetched');
      assert.equal(`${r.w}x${r.h}`, SIZE, 'the canvas has the export size');
      assert.equal(`${r.cssW} ${r.cssH}`, `${r.w}px ${r.h}px`, 'the canvas is shown 1:1');
      assert.equal(`${r.refW}x${r.refH}`, SIZE);
      assert.ok(r.share >= need, line);
    } catch (e) {
      failures++;
      console.error(`FAIL ${e.message}`);
    }
    await page.close();
  }
} finally {
  await browser.close();
  fs.rmSync(dir, { recursive: true, force: true });
}
if (failures > 0) {
  console.error(`${failures} export case(s) failed`);
  process.exit(1);
}
console.log('export pages: all cases passed');
