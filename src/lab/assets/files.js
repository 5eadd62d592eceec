// Scene files: loading one (checked by POST /api/check, which may ask
// about the defaults for a missing size or model) and saving the scene.
import { lab } from './state.js';
import { $ } from './dom.js';
import { clone, sceneText } from './scenefile.js';
import { clearProblems, post, say, showProblems, showUnanswered } from './messages.js';
import { changed } from './render.js';
import { syncControls } from './controls.js';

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
    res = await post('/api/check', { text, defaults, file: name });
  } catch (err) {
    showUnanswered(err);
    return;
  }
  let answer = null;
  try { answer = await res.json(); } catch (_) { answer = null; }
  if (res.ok && answer && answer.ok) {
    delete $('problems').dataset.file;
    clearProblems();
    lab.start = clone(answer.scene || {});
    lab.scene = clone(lab.start);
    lab.objectIndex = 0;
    lab.lightIndex = 0;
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
  const blob = new Blob([sceneText(lab.scene)], { type: 'application/json' });
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = 'scene.json';
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  say('Saved the scene as scene.json.');
});
