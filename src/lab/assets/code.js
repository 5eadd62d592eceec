// The lab's Code view: the GLSL and WGSL of the picture on the page, as
// `lightlab export` writes them (POST /api/export), a copy button for each,
// and the standalone WebGL2 page of the scene as a download.
import { lab } from './state.js';
import { $ } from './dom.js';
import { post } from './messages.js';
const view = $('code');

// The scene, size and models the page shows.
function request(format) {
  const [width, height] = lab.size;
  return { scene: lab.scene, width, height, format };
}

async function exported(format) {
  const res = await post('/api/export', request(format));
  if (!res.ok) {
    const answer = await res.json().catch(() => ({ problems: [] }));
    const rules = (answer.problems || []).map((p) => `${p.code}: ${p.rule}`).join('; ');
    throw new Error(rules || `the server answered ${res.status}`);
  }
  return res;
}

let shownFor = null;
async function refresh() {
  if (!view.open) return;
  const key = JSON.stringify(request('code'));
  if (key === shownFor) return;
  shownFor = key;
  try {
    const code = await (await exported('code')).json();
    if (shownFor !== key) return;
    $('code-models').textContent = `${code.lighting} lighting, ${code.shading} shading`;
    $('code-vertex').textContent = code.vertex;
    $('code-fragment').textContent = code.fragment;
    $('code-wgsl').textContent = code.wgsl;
    view.dataset.shown = 'true';
  } catch (err) {
    shownFor = null;
    $('code-models').textContent = `No code: ${err.message}`;
  }
}

view.addEventListener('toggle', refresh);
window.addEventListener('lightlab:drawn', refresh);

for (const part of ['vertex', 'fragment', 'wgsl']) {
  $(`copy-${part}`).addEventListener('click', async () => {
    const text = $(`code-${part}`).textContent;
    try {
      await navigator.clipboard.writeText(text);
      $(`copy-${part}`).textContent = 'Copied';
    } catch {
      // No clipboard: select the text for Ctrl+C instead.
      const range = document.createRange();
      range.selectNodeContents($(`code-${part}`));
      const sel = getSelection();
      sel.removeAllRanges();
      sel.addRange(range);
      $(`copy-${part}`).textContent = 'Selected: press Ctrl+C';
    }
    setTimeout(() => { $(`copy-${part}`).textContent = 'Copy'; }, 2000);
  });
}

$('download-page').addEventListener('click', async () => {
  try {
    const res = await exported('html');
    const blob = await res.blob();
    const name = /filename="([^"]+)"/.exec(res.headers.get('Content-Disposition') || '');
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name ? name[1] : 'lightlab.html';
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  } catch (err) {
    $('code-models').textContent = `No page: ${err.message}`;
  }
});
