// Numbers as the page shows and edits them.
export const round3 = (v) => Math.round(v * 1000) / 1000;
export const hex = (rgb) => '#' + rgb.map((c) => Math.max(0, Math.min(255, Math.round(c)))
  .toString(16).padStart(2, '0')).join('');
export const unhex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
// A 0..1000 slider for a 0..1000 value on a log scale: v = 1001^(t/1000) - 1.
const LOG_BASE = Math.log(1001);
export const fromLog = (t) => Math.exp((t / 1000) * LOG_BASE) - 1;
export const toLog = (v) => Math.round((1000 * Math.log(Math.max(0, v) + 1)) / LOG_BASE);
export const fmt = (n) => {
  if (typeof n !== 'number' || !isFinite(n)) return String(n);
  if (Number.isInteger(n)) return String(n);
  return String(Math.round(n * 10000) / 10000);
};
export const isNumArray = (v) => Array.isArray(v) && v.length > 0 && v.length <= 4 && v.every((n) => typeof n === 'number');
export const vecText = (v) => isNumArray(v) ? '(' + v.map(fmt).join(', ') + ')' : null;
