// Shared by the browser scripts: start `lightlab serve` on a free port and a
// headless Chromium with a fresh profile, and stop both. The binary is the
// one named by the environment variable LIGHTLAB_BIN when it is set, else
// target/release/lightlab; Chromium is CHROMIUM, else /usr/bin/chromium.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

// The lightlab binary the scripts run: $LIGHTLAB_BIN, else
// target/release/lightlab.
export function lightlabBin() {
  const bin = process.env.LIGHTLAB_BIN
    ? path.resolve(process.env.LIGHTLAB_BIN)
    : path.join(root, 'target', 'release', 'lightlab');
  if (!fs.existsSync(bin)) {
    throw new Error(`${bin} is missing: run cargo build --release first, or name a binary in LIGHTLAB_BIN`);
  }
  return bin;
}

// Starts `lightlab serve --port 0 [args]`; resolves with the page's URL
// (printed on the first line) and the child process.
export function startServer(args = []) {
  const bin = lightlabBin();
  const child = spawn(bin, ['serve', '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => {
      child.kill();
      reject(new Error(`lightlab serve printed no address within 30 s: ${out} ${stderr}`));
    }, 30000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/[^\s]+\//);
      if (m) {
        clearTimeout(timer);
        resolve({ url: m[0], child });
      }
    });
    child.on('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`lightlab serve exited with ${code}: ${stderr}`));
    });
  });
}

// A headless Chromium with a fresh user data dir; `close()` removes it.
// `deviceScaleFactor` is the pages' devicePixelRatio.
export async function startBrowser(viewport = { width: 1500, height: 1100 }, deviceScaleFactor = 1) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'lightlab-chromium-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: ARGS,
    viewport,
    deviceScaleFactor,
    acceptDownloads: true,
  });
  return {
    context,
    async close() {
      await context.close().catch(() => {});
      fs.rmSync(userDataDir, { recursive: true, force: true });
    },
  };
}

export function stopServer(server) {
  if (server && server.child.exitCode === null) server.child.kill();
}
