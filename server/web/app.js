// The web face of mimicd: one page, its views chosen by the URL's #fragment, every fact fetched
// from the HTTP API (/v1) as any client would (docs/web.md). This is the router: it imports the
// pages; the state they share with it is page.js, so no page imports this module.
import { ApiError, handleAuthFailures, setToken, token } from './api.js';
import { clear, h } from './dom.js';
import { beginRender, current, markReady, notify } from './page.js';
import { libraryPage, skillPage } from './library.js';
import { versionPage, comparePage } from './version.js';
import { demosPage, demoPage } from './demos.js';
import { uploadPage } from './upload.js';
import { explorePage } from './explore.js';
import { apiPage } from './apidoc.js';

const routes = [
  [/^#?\/?$/, () => libraryPage(), 'library'],
  [/^#\/libraries\/([^/]+)$/, m => libraryPage(m[1]), 'library'],
  [/^#\/skills\/([^/]+)\/([^/]+)$/, m => skillPage(m[1], m[2]), 'library'],
  [/^#\/skills\/([^/]+)\/([^/]+)\/versions\/(\d+)$/, (m, gen) => versionPage(m[1], m[2], Number(m[3]), gen), 'library'],
  [/^#\/skills\/([^/]+)\/([^/]+)\/compare\/(\d+)\/(\d+)$/, m => comparePage(m[1], m[2], Number(m[3]), Number(m[4])), 'library'],
  [/^#\/skills\/([^/]+)\/([^/]+)\/versions\/(\d+)\/explore(?:\?(.*))?$/, (m, gen) => explorePage(m[1], m[2], Number(m[3]), m[4] || '', gen), 'library'],
  [/^#\/demos$/, (m, gen) => demosPage(gen), 'demos'],
  [/^#\/demos\/(\d+)$/, (m, gen) => demoPage(Number(m[1]), gen), 'demos'],
  [/^#\/upload$/, (m, gen) => uploadPage(gen), 'upload'],
  [/^#\/api$/, () => apiPage(), 'api'],
];

const view = () => document.getElementById('view');

async function render() {
  const gen = beginRender();
  const hash = location.hash || '#/';
  const match = routes.map(([re, page, nav]) => [hash.match(re), page, nav]).find(([m]) => m);
  for (const a of document.querySelectorAll('[data-nav]')) a.classList.toggle('active', match && a.dataset.nav === match[2]);
  const root = view();
  if (!match) {
    clear(root).append(h('h1', {}, 'Not found'), h('p', {}, 'No page at ', h('code', {}, hash), '. ', h('a', { href: '#/' }, 'The library')));
    await markReady(gen, hash);
    return;
  }
  try {
    const content = await match[1](match[0].map(s => s && decodeURIComponent(s)), gen);
    if (!current(gen)) return;
    clear(root).append(content);
    document.title = (root.querySelector('h1')?.textContent || 'Mimic') + ' · Mimic';
    root.dispatchEvent(new CustomEvent('rendered', { bubbles: true }));
    await markReady(gen, hash);
  } catch (err) {
    if (!current(gen)) return;
    clear(root).append(h('h1', {}, 'Cannot show this page'),
      h('p', { class: 'error' }, err instanceof ApiError ? err.describe() : String(err)));
    await markReady(gen, hash);
  }
}

// The token dialog: asked for when the server answers 401 (or 403: a token of too low a scope).
function setUpToken() {
  const dialog = document.getElementById('token-dialog');
  const input = document.getElementById('token-input');
  const reason = document.getElementById('token-reason');
  const defaultReason = reason.textContent;
  const button = document.getElementById('token-button');
  const label = () => { button.textContent = token() ? 'Token ✓' : 'Token'; };
  const open = why => {
    reason.textContent = why || defaultReason;
    input.value = token();
    if (!dialog.open) dialog.showModal();
    input.focus();
  };
  button.addEventListener('click', () => open());
  dialog.addEventListener('close', () => {
    if (dialog.returnValue === 'save') setToken(input.value.trim());
    if (dialog.returnValue === 'forget') setToken('');
    label();
    if (dialog.returnValue === 'save' || dialog.returnValue === 'forget') render();
  });
  handleAuthFailures(err => {
    const why = err.status === 401
      ? (token() ? 'The server refused this token (unknown, revoked or mistyped). ' : 'This request needs a token. ') + err.message
      : 'This token may not do that: ' + err.message;
    notify(why);
    open(why);
  });
  label();
}

setUpToken();
window.addEventListener('hashchange', render);
render();
