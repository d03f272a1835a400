// The state every page shares with the router (app.js): which render is current, what to stop
// when the page changes, the notice line, and when a render is ready. Pages and the router
// import it; it imports no page and not the router, so the imports only point down.

let generation = 0;  // a view still loading when the user moves on must not draw over the next one
let cleanup = [];

// Views register what to stop (polling timers) when the page changes.
export function onLeave(fn) { cleanup.push(fn); }
export function current(gen) { return gen === generation; }

export function notify(message, kind = 'error') {
  const el = document.getElementById('notice');
  el.textContent = message;
  el.className = kind;
  el.hidden = !message;
}

// What the page says it has finished (docs/web.md#when-a-page-is-ready; tests/web/ wait for it,
// bench/ times it): <body data-render> counts the renders begun, <body data-ready> is the route
// the latest one drew once its fetches (those the view passed to loading()) have settled. It is
// removed the moment a render begins, so it never speaks of a page no longer shown.
let loads = [];
export function loading(promise) { loads.push(promise); return promise; }

// A render begins: it becomes the current one, the last page's timers stop and its notice goes.
// Returns the render's generation, for current() and markReady().
export function beginRender() {
  const gen = ++generation;
  delete document.body.dataset.ready;
  document.body.dataset.render = String(gen);
  loads = [];
  for (const fn of cleanup.splice(0)) fn();
  notify('');
  return gen;
}

async function settled() {
  for (let seen = 0; seen < loads.length;) {
    const batch = loads.slice(seen);
    seen = loads.length;
    await Promise.allSettled(batch);
  }
}

// The render `gen` has drawn `hash`: once its fetches settle, say so, unless a later render began.
export async function markReady(gen, hash) {
  await settled();
  if (!current(gen)) return;
  document.body.dataset.ready = hash;
  window.mimicReadyAt = performance.now();
}
