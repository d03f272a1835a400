// The API reference, drawn from the server's own OpenAPI document (/v1/openapi.json): every
// operation by tag with its parameters, request body and responses, and the schemas. Written
// here rather than a bundled Swagger UI or Redoc: those need inline styles or scripts a strict
// Content-Security-Policy refuses, and a page of plain DOM is enough to read a contract.
import { api } from './api.js';
import { h } from './dom.js';

function refName(ref) { return ref.replace('#/components/schemas/', ''); }

function schemaText(s) {
  if (!s) return '';
  if (s.$ref) return h('a', { href: `#/api`, dataset: { schema: refName(s.$ref) }, class: 'schema-ref' }, refName(s.$ref));
  if (s.type === 'array') return ['array of ', schemaText(s.items)];
  if (s.oneOf || s.anyOf) return (s.oneOf || s.anyOf).map((x, i) => [i ? ' | ' : '', schemaText(x)]);
  const parts = [s.type || 'object'];
  if (s.enum) parts.push(` (${s.enum.join(', ')})`);
  if (s.format) parts.push(` ${s.format}`);
  return parts.join('');
}

function operation(path, method, op) {
  const id = `op-${op.operationId || method + path}`;
  return h('details', { class: 'operation', id },
    h('summary', {}, h('span', { class: `method ${method}` }, method.toUpperCase()), ' ', h('code', {}, path), ' ', h('span', { class: 'muted' }, op.summary || '')),
    op.description ? h('p', {}, op.description) : null,
    (op.parameters || []).length ? h('table', {}, h('thead', {}, h('tr', {}, ['Parameter', 'In', 'Type', 'Description'].map(t => h('th', {}, t)))),
      h('tbody', {}, op.parameters.map(p => h('tr', {}, h('td', {}, h('code', {}, p.name), p.required ? ' *' : ''), h('td', {}, p.in), h('td', {}, schemaText(p.schema)), h('td', {}, p.description || ''))))) : null,
    op.requestBody ? h('p', {}, 'Body: ', Object.entries(op.requestBody.content || {}).map(([type, c], i) => [i ? ', ' : '', h('code', {}, type), ' ', schemaText(c.schema)])) : null,
    h('ul', { class: 'responses' }, Object.entries(op.responses || {}).map(([status, r]) => h('li', {}, h('code', {}, status), ' ', r.description || '',
      r.content ? [' — ', Object.keys(r.content).map((t, i) => [i ? ', ' : '', h('code', {}, t)])] : ''))));
}

export async function apiPage() {
  const doc = await api('/v1/openapi.json');
  const byTag = new Map();
  for (const [path, item] of Object.entries(doc.paths || {}))
    for (const [method, op] of Object.entries(item))
      if (['get', 'put', 'post', 'delete', 'patch', 'head'].includes(method)) {
        const tag = (op.tags && op.tags[0]) || 'other';
        if (!byTag.has(tag)) byTag.set(tag, []);
        byTag.get(tag).push(operation(path, method, op));
      }
  const schemas = Object.entries(doc.components?.schemas || {});
  const search = h('input', { type: 'search', id: 'api-search', placeholder: 'Filter operations', 'aria-label': 'Filter operations' });
  const order = (doc.tags || []).map(t => t.name);
  const rank = tag => (order.includes(tag) ? order.indexOf(tag) : order.length);
  const groups = h('div', {}, [...byTag].sort((a, b) => rank(a[0]) - rank(b[0])).map(([tag, ops]) => h('section', { class: 'tag' }, h('h2', {}, tag), ops)));
  search.addEventListener('input', () => {
    const q = search.value.toLowerCase();
    for (const op of groups.querySelectorAll('.operation')) op.hidden = q && !op.textContent.toLowerCase().includes(q);
  });
  const schemaList = h('div', { id: 'schemas' }, schemas.map(([name, s]) => h('details', { class: 'schema', id: `schema-${name}` },
    h('summary', {}, h('code', {}, name), ' ', h('span', { class: 'muted' }, s.description ? s.description.split('\n')[0] : '')),
    h('pre', { class: 'code' }, JSON.stringify(s, null, 2)))));
  groups.addEventListener('click', e => {
    const ref = e.target.closest('.schema-ref');
    if (!ref) return;
    e.preventDefault();
    const target = document.getElementById(`schema-${ref.dataset.schema}`);
    if (target) { target.open = true; target.scrollIntoView(); }
  });
  return h('section', {},
    h('h1', {}, `${doc.info?.title || 'API'} ${doc.info?.version || ''}`),
    h('p', {}, doc.info?.description?.split('\n')[0] || '', ' The document itself: ', h('a', { href: '/v1/openapi.json' }, '/v1/openapi.json'), '.'),
    search, groups, h('h2', {}, 'Schemas'), schemaList);
}
