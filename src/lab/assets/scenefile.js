// Reading and writing scene-file JSON. Keys of scene files match
// case-insensitively (docs/SCENE_FORMAT.md).
export function keyOf(obj, name) {
  if (!obj || typeof obj !== 'object') return null;
  const low = name.toLowerCase();
  for (const k of Object.keys(obj)) if (k.toLowerCase() === low) return k;
  return null;
}
export function get(obj, name, fallback) {
  const k = keyOf(obj, name);
  return k === null || obj[k] === undefined || obj[k] === null ? fallback : obj[k];
}
export function put(obj, name, value) {
  const k = keyOf(obj, name);
  obj[k === null ? name : k] = value;
}
export function remove(obj, name) {
  const k = keyOf(obj, name);
  if (k !== null) delete obj[k];
}
// A name as the scene-file rules compare it: case, '-', '_' and spaces do not matter.
export const norm = (s) => String(s).toLowerCase().replace(/[-_ ]/g, '');
export const clone = (v) => JSON.parse(JSON.stringify(v));

// A scene as a scene file: two-space indents, arrays of numbers on one
// line ([5, 1.5, 5]), as `lightlab init` writes them.
export function sceneText(scene) {
  const flat = (v) => Array.isArray(v) && v.every((x) => typeof x === 'number');
  const write = (v, indent) => {
    if (flat(v)) return `[${v.join(', ')}]`;
    const inner = indent + '  ';
    if (Array.isArray(v)) {
      if (v.length === 0) return '[]';
      return `[\n${v.map((x) => inner + write(x, inner)).join(',\n')}\n${indent}]`;
    }
    if (v && typeof v === 'object') {
      const keys = Object.keys(v);
      if (keys.length === 0) return '{}';
      return `{\n${keys.map((k) => `${inner}${JSON.stringify(k)}: ${write(v[k], inner)}`).join(',\n')}\n${indent}}`;
    }
    return JSON.stringify(v);
  };
  return write(scene, '') + '\n';
}
