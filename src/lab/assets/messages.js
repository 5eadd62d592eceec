// What the page tells the learner: a short status line, and the problems
// of a refused request or file.
import { $ } from './dom.js';

let sayTimer = null;
export function say(text, kind) {
  const s = $('status');
  s.textContent = text;
  s.className = kind || '';
  clearTimeout(sayTimer);
  if (kind !== 'warn') sayTimer = setTimeout(() => { if (s.textContent === text) s.textContent = ''; }, 6000);
}

function problemItem(p) {
  const li = document.createElement('li');
  const code = document.createElement('code');
  code.className = 'code';
  code.textContent = p.code;
  li.appendChild(code);
  const where = [];
  if (p.file) where.push(p.file + (p.line ? `:${p.line}:${p.column}` : ''));
  else if (p.line) where.push(`line ${p.line}, column ${p.column}`);
  if (p.field) where.push(p.field);
  const text = document.createElement('span');
  text.textContent = ' ' + [where.join(' '), p.value !== undefined ? `= ${p.value}` : '']
    .filter(Boolean).join(' ') + ': ' + p.rule;
  li.appendChild(text);
  if (p.snippet) {
    const pre = document.createElement('pre');
    pre.textContent = p.snippet;
    li.appendChild(pre);
  }
  return li;
}

export function showProblems(title, problems) {
  const box = $('problems');
  box.innerHTML = '';
  const h = document.createElement('p');
  h.className = 'title';
  h.textContent = title;
  box.appendChild(h);
  const ul = document.createElement('ul');
  (problems || []).forEach((p) => ul.appendChild(problemItem(p)));
  box.appendChild(ul);
  box.hidden = false;
}
// The server could not be reached.
export function showUnanswered(err) {
  showProblems('The lab server did not answer:', [{ code: 'NETWORK', rule: String(err.message || err) }]);
}
export function clearProblems() {
  delete $('problems').dataset.file;
  $('problems').hidden = true;
  $('problems').innerHTML = '';
}

// The problems of a refused answer.
export async function problemsOf(res) {
  try {
    const body = await res.json();
    return body.problems || [];
  } catch (_) {
    return [{ code: 'HTTP_' + res.status, rule: res.statusText || 'request refused' }];
  }
}

// POSTs `body` as JSON to `path`.
export function post(path, body) {
  return fetch(path, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
  });
}
