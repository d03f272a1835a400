// One version: its parameters, quality report, lineage, digest and aliases; and two versions side
// by side.
import { api, enc, skillPath, token } from './api.js';
import { code, facts, flatten, h, table, when } from './dom.js';
import { notify } from './page.js';
import { distributionReport } from './distribution_report.js';

function value(v) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') return Number.isInteger(v) ? String(v) : String(Number(v.toPrecision(6)));
  if (typeof v === 'object') return JSON.stringify(v);
  return String(v);
}

function keyValues(obj, id) {
  const rows = Object.entries(flatten(obj));
  return rows.length ? table([['Name', ([k]) => h('code', {}, k)], ['Value', ([, v]) => value(v)]], rows, { id }) : h('p', { class: 'muted' }, 'none');
}

export async function versionPage(lib, skill, n, gen) {
  const [v, info] = await Promise.all([api(`${skillPath(lib, skill)}/versions/${n}`), api(skillPath(lib, skill))]);
  const aliases = Object.entries(info.aliases || {}).filter(([, to]) => to === n).map(([a]) => a);
  const archive = h('button', { type: 'button', class: 'secondary', id: 'archive-button', onclick: async () => {
    try {
      await api(`${skillPath(lib, skill)}/versions/${n}`, { method: 'PATCH', body: { archived: !v.archived } });
      location.reload();
    } catch (err) { notify(err.describe()); }
  } }, v.archived ? 'Unarchive' : 'Archive');
  const quick = h('form', { class: 'inline', id: 'version-alias-form', onsubmit: async e => {
    e.preventDefault();
    const alias = e.target.elements.alias.value;
    try {
      await api(`${skillPath(lib, skill)}/aliases/${enc(alias)}`, { method: 'PUT', body: { version: n } });
      notify(`alias ${alias} → v${n}`, 'ok');
      aliasList.replaceChildren(...[...aliases, alias].filter((a, i, all) => all.indexOf(a) === i).map(a => h('span', { class: 'badge' }, a)));
    } catch (err) { notify(err.describe()); }
  } }, h('input', { name: 'alias', placeholder: 'alias', required: true, 'aria-label': 'Alias' }), h('button', { type: 'submit' }, `Point alias at v${n}`));
  const aliasList = h('span', { id: 'version-aliases' }, aliases.length ? aliases.map(a => h('span', { class: 'badge' }, a)) : '—');
  const lineage = v.lineage || {};
  return h('section', {},
    h('p', { class: 'crumbs' }, h('a', { href: '#/' }, 'Library'), ' / ', h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}` }, `${lib}/${skill}`)),
    h('h1', {}, `${lib}/${skill} v${n}`),
    h('div', { class: 'toolbar' },
      h('a', { class: 'button', id: 'explore-link', href: `#/skills/${enc(lib)}/${enc(skill)}/versions/${n}/explore` }, 'Explore trajectories'),
      v.demo ? h('a', { class: 'button secondary', href: `#/demos/${v.demo}` }, `Demo #${v.demo}`) : null,
      archive),
    facts([
      ['Aliases', aliasList],
      ['Digest', h('code', { id: 'digest' }, v.digest)],
      // v.demos: this store's demos; imported (none), the lineage's ids name the origin's demos.
      lineage.demos ? ['Demos', v.demos?.length ? v.demos.map((id, i) => [i ? ', ' : '', h('a', { href: `#/demos/${id}` }, `#${id}`)])
        : [lineage.demos.map(d => `#${d.demo_id}`).join(', '), ' (imported: of the store it came from)']]
        : ['Demo', v.demo ? h('a', { href: `#/demos/${v.demo}` }, `#${v.demo}`) : '— (imported)'],
      ['Recording sha256', h('code', {}, lineage.recording_sha256 || lineage.recording?.sha256 || '—')],
      ['Created', when(v.created_at)],
      ['Archived', v.archived ? 'yes: not served by an alias or as the latest' : 'no'],
      ['Description', v.description || '—'],
    ]),
    quick,
    h('h2', {}, 'Parameters'), keyValues(v.params, 'params-table'),
    v.quality?.distribution ? [h('h2', {}, 'Demonstrations'), distributionReport(lib, skill, v, gen)] : null,
    h('h2', {}, 'Quality'), keyValues(v.quality, 'quality-table'),
    h('h2', {}, 'Lineage'), keyValues(lineage, 'lineage-table'),
    Object.keys(v.tags || {}).length ? [h('h2', {}, 'Tags'), keyValues(v.tags, 'tags-table')] : null,
    h('h2', {}, 'From the command line'),
    code(`mimic versions show ${lib}/${skill}:${n}\ncurl -s ${location.origin}${skillPath(lib, skill)}/versions/${n}${token() ? ' -H "Authorization: Bearer $MIMIC_TOKEN"' : ''}`));
}

export async function comparePage(lib, skill, a, b) {
  const [va, vb] = await Promise.all([a, b].map(n => api(`${skillPath(lib, skill)}/versions/${n}`)));
  const sections = [['params', 'Parameters'], ['quality', 'Quality'], ['lineage', 'Lineage']];
  return h('section', {},
    h('p', { class: 'crumbs' }, h('a', { href: '#/' }, 'Library'), ' / ', h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}` }, `${lib}/${skill}`)),
    h('h1', {}, `${lib}/${skill}: v${a} and v${b}`),
    facts([['Digests', `${va.digest === vb.digest ? 'equal' : 'different'}`]]),
    sections.map(([key, title]) => {
      const fa = flatten(va[key]), fb = flatten(vb[key]);
      const keys = [...new Set([...Object.keys(fa), ...Object.keys(fb)])].sort();
      return [h('h2', {}, title), table([
        ['Name', k => h('code', {}, k)],
        [`v${a}`, k => value(fa[k])],
        [`v${b}`, k => value(fb[k])],
      ], keys, { class: `compare ${key}` })];
    }).flat());
}

// Marks rows that differ (after the table is in the page).
document.addEventListener('rendered', () => {
  for (const row of document.querySelectorAll('table.compare tbody tr')) {
    const cells = row.querySelectorAll('td');
    if (cells.length === 3 && cells[1].textContent !== cells[2].textContent) row.classList.add('differs');
  }
});
