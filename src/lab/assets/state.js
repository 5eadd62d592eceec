// What the page holds: the scene being edited (scene-file JSON, the keys of
// a scene file), how it is drawn, and what the canvas shows. The server
// keeps no state, so many tabs work at once.
export const lab = {
  scene: {},          // the scene being edited (scene-file JSON)
  start: {},          // the starting scene, for reset
  size: [800, 600],   // the picture size (of the whole picture)
  compare: 'off',
  channel: 'final',   // the channel drawn (docs/MODELS.md#channels)
  oneLight: false,    // only the light the controls edit
  objectIndex: 0,     // which object the controls edit
  lightIndex: 0,      // which light the controls edit
  inflight: false,    // a render request is on its way
  dirty: false,       // the scene changed since the last request was sent
  since: null,        // when the oldest change not yet shown was made
  renders: 0,         // pictures drawn
  latencies: [],      // change-to-picture times, ms
  serverMs: [],       // time the server spent on each picture, ms
  shown: null,        // what the canvas shows: scene, panels, sizes
  errors: 0,          // render requests refused
  // How pictures travel: PNG (the default: measured faster from input to
  // picture than raw bytes, which are 10 times larger) or raw RGBA bytes
  // for putImageData (?format=rgba).
  format: new URLSearchParams(location.search).get('format') === 'rgba' ? 'rgba' : 'png',
};

// For the page's tests and the curious (the page's modules import `lab`).
window.__lab = lab;
