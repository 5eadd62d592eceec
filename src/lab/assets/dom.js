// The page's elements: by id, and new ones.
export const $ = (id) => document.getElementById(id);

// A new element `tag`, with a class and a text if given.
export function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

// The picture: the canvas the server's pictures are drawn on.
export const canvas = $('view');
export const ctx = canvas.getContext('2d');
