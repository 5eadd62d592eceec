// A click on the picture explains its pixel (POST /api/explain): the
// panel it fell in, the pixel in that panel, and the marker on it.
import { lab } from './state.js';
import { $, canvas } from './dom.js';
import { post, problemsOf, showProblems, showUnanswered } from './messages.js';
import { showExplanation } from './panel.js';

// The canvas pixel the browser drew under the point (clientX, clientY), in
// CSS pixels of the window. The browser draws the canvas from the edges of
// its box rounded to whole CSS pixels (the box itself may sit at a
// fractional offset), its pixels spread evenly between them, and only then
// scales to the device's pixels; so the point is mapped from those rounded
// edges, with the canvas's own width and height, at any offset, zoom and
// devicePixelRatio. Points on the frame's border give the edge pixel.
export function canvasPixel(clientX, clientY) {
  const r = canvas.getBoundingClientRect();
  const [left, right] = [Math.round(r.left), Math.round(r.right)];
  const [top, bottom] = [Math.round(r.top), Math.round(r.bottom)];
  const x = Math.floor((clientX - left) * canvas.width / (right - left));
  const y = Math.floor((clientY - top) * canvas.height / (bottom - top));
  return [Math.min(canvas.width - 1, Math.max(0, x)), Math.min(canvas.height - 1, Math.max(0, y))];
}

// Where the pointer was let go over the picture. A click's own clientX and
// clientY are whole CSS pixels in Chromium, a pointer event's are exact.
let released = null;
const frame = $('frame');
frame.addEventListener('pointerup', (e) => { released = [e.clientX, e.clientY]; });

// The listener is on the picture's frame, not the canvas: the browser
// tells which element was clicked from the canvas's box before its edges
// are rounded to device pixels, so a click on the drawn edge may land on
// the frame's border just outside it.
frame.addEventListener('click', async (e) => {
  const exact = released && Math.abs(released[0] - e.clientX) < 1 && Math.abs(released[1] - e.clientY) < 1;
  const [cx, cy] = exact ? released : [e.clientX, e.clientY];
  released = null;
  frame.focus();
  const s = lab.shown;
  if (!s) return;
  const [px, py] = canvasPixel(cx, cy);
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
    const res = await post('/api/explain', body);
    if (!res.ok) {
      showProblems('This pixel cannot be explained:', await problemsOf(res));
      return;
    }
    showExplanation(await res.json(), { x, y, lighting, shading, panel: s.compare !== 'off' });
    // Beside the picture on a wide window, below it on a narrower one:
    // either way in sight, the picture scrolled as little as it takes.
    $('explain').scrollIntoView({ block: 'nearest', inline: 'nearest' });
  } catch (err) {
    showUnanswered(err);
  }
});
