// A click on the picture explains its pixel (POST /api/explain): the
// panel it fell in, the pixel in that panel, and the marker on it.
import { lab } from './state.js';
import { $, canvas } from './dom.js';
import { post, problemsOf, showProblems, showUnanswered } from './messages.js';
import { showExplanation } from './panel.js';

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
    const res = await post('/api/explain', body);
    if (!res.ok) {
      showProblems('This pixel cannot be explained:', await problemsOf(res));
      return;
    }
    showExplanation(await res.json(), { x, y, lighting, shading, panel: s.compare !== 'off' });
  } catch (err) {
    showUnanswered(err);
  }
});
