// The HTTP API (/v1, docs/api.md) as the page calls it. The token lives in sessionStorage: this
// tab only, gone when it closes; it is sent as a bearer token and never put in a URL.
const TOKEN_KEY = 'mimic.token';

export function token() { return sessionStorage.getItem(TOKEN_KEY) || ''; }
export function setToken(value) {
  if (value) sessionStorage.setItem(TOKEN_KEY, value);
  else sessionStorage.removeItem(TOKEN_KEY);
}

// A failed request: the problem document's code, detail and field (RFC 9457).
export class ApiError extends Error {
  constructor(status, problem) {
    super(problem?.detail || `HTTP ${status}`);
    this.status = status;
    this.code = problem?.code || 'http_' + status;
    this.field = problem?.field || null;
  }
  describe() { return `${this.message}${this.field ? ` (${this.field})` : ''} [${this.status} ${this.code}]`; }
}

// Who shows the token dialog when the server answers 401 or 403 (app.js, the router, sets it).
let onAuthFailure = () => {};
export function handleAuthFailures(fn) { onAuthFailure = fn; }

function headers(extra = {}) {
  const h = { ...extra };
  const t = token();
  if (t) h.Authorization = 'Bearer ' + t;
  return h;
}

async function failure(res) {
  let problem = null;
  try { problem = await res.json(); } catch { /* not a problem document */ }
  const err = new ApiError(res.status, problem);
  if (res.status === 401 || res.status === 403) onAuthFailure(err);
  return err;
}

// JSON in, JSON out; `raw: true` gives the Response (images, CSV).
export async function api(path, { method = 'GET', body, raw = false, accept = 'application/json' } = {}) {
  const init = { method, headers: headers({ Accept: accept }) };
  if (body !== undefined) {
    init.body = JSON.stringify(body);
    init.headers['Content-Type'] = 'application/json';
  }
  const res = await fetch(path, init);
  if (!res.ok) throw await failure(res);
  if (raw) return res;
  if (res.status === 204) return null;
  return res.json();
}

// An image (or SVG) the API serves, as a blob: URL an <img> can show (an <img src> could not
// carry the token).
export async function imageUrl(path, accept = 'image/*') {
  const res = await api(path, { raw: true, accept });
  return URL.createObjectURL(await res.blob());
}

// Uploads a file with progress (fetch cannot report upload progress; XMLHttpRequest can).
export function upload(path, file, contentType, onProgress) {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open('POST', path);
    for (const [k, v] of Object.entries(headers({ 'Content-Type': contentType, Accept: 'application/json' }))) xhr.setRequestHeader(k, v);
    xhr.upload.onprogress = e => { if (e.lengthComputable) onProgress(e.loaded, e.total); };
    xhr.onload = () => {
      let doc = null;
      try { doc = JSON.parse(xhr.responseText); } catch { /* empty */ }
      if (xhr.status >= 200 && xhr.status < 300) return resolve(doc);
      const err = new ApiError(xhr.status, doc);
      if (xhr.status === 401 || xhr.status === 403) onAuthFailure(err);
      reject(err);
    };
    xhr.onerror = () => reject(new ApiError(0, { detail: 'the upload did not reach the server', code: 'network' }));
    xhr.send(file);
  });
}

// Every page of a listing (the API pages by ?after=).
export async function all(path, key) {
  const items = [];
  let after = null;
  for (let page = 0; page < 1000; ++page) {
    const sep = path.includes('?') ? '&' : '?';
    const doc = await api(`${path}${sep}limit=1000${after !== null ? `&after=${enc(after)}` : ''}`);
    items.push(...doc[key]);
    if (doc.next_after === null || doc.next_after === undefined) break;
    after = doc.next_after;
  }
  return items;
}

export const enc = encodeURIComponent;
export function skillPath(lib, skill) { return `/v1/libraries/${enc(lib)}/skills/${enc(skill)}`; }
