// lightlab's lab page, an ES module importing the others: the catalogue
// of models first, then the controls built from it, the starting scene,
// and its first picture.
import { lab } from './state.js';
import { catalogue } from './catalogue.js';
import { clone } from './scenefile.js';
import { showUnanswered } from './messages.js';
import { changed } from './render.js';
import { buildMenus, buildParams, syncControls } from './controls.js';
import './explain.js';
import './keyboard.js';
import './files.js';
import './code.js';
import './plots.js';

async function start() {
  try {
    catalogue(await (await fetch('/api/models')).json());
    buildMenus();
    buildParams();
    const res = await fetch('/api/scene');
    lab.start = await res.json();
  } catch (err) {
    lab.start = {};
    showUnanswered(err);
  }
  lab.scene = clone(lab.start);
  syncControls();
  changed();
}
start();
