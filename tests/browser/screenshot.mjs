// Writes docs/lab.png: the lab with Phong lighting and shading, a pixel
// explained. Run after `cargo build --release`:
//
//   node tests/browser/screenshot.mjs [output.png]
import path from 'node:path';
import { root, startBrowser, startServer, stopServer } from './lib.mjs';

async function main() {
  const out = process.argv[2] || path.join(root, 'docs', 'lab.png');
  const server = await startServer();
  const browser = await startBrowser({ width: 1280, height: 900 });
  try {
    const page = await browser.context.newPage();
    await page.goto(server.url);
    const settle = async () => page.waitForFunction(() => {
      const lab = window.__lab;
      return lab && lab.renders > 0 && !lab.inflight && !lab.dirty;
    });
    await settle();
    await page.selectOption('#lighting', 'Phong');
    await page.selectOption('#shading', 'Phong');
    await page.evaluate(() => {
      const set = (id, v) => {
        const e = document.getElementById(id);
        e.value = v;
        e.dispatchEvent(new Event('input', { bubbles: true }));
      };
      set('base_colour', '#d2553c');
      set('ks', '0.8');
      set('alpha', '520');
    });
    await settle();
    await page.click('#view', { position: { x: 440, y: 250 } });
    await page.waitForFunction(() => window.__lab.explains > 0);
    await page.screenshot({ path: out, fullPage: false });
    console.log(`wrote ${out}`);
  } finally {
    await browser.close();
    stopServer(server);
  }
}

main().catch((err) => {
  console.error(err && err.stack ? err.stack : err);
  process.exitCode = 1;
});
