// The library: libraries and their skills (searchable), and one skill with its versions and
// aliases (MLflow's registry view).
import { all, api, enc, skillPath, token } from './api.js';
import { append, code, facts, h, num, table, when } from './dom.js';
import { notify } from './page.js';

function matches(text, query) {
  return !query || text.toLowerCase().includes(query.toLowerCase());
}

export async function libraryPage(only) {
  const libraries = only ? [await api(`/v1/libraries/${enc(only)}`)] : await all('/v1/libraries', 'libraries');
  const skills = (await Promise.all(libraries.map(l => all(`/v1/libraries/${enc(l.name)}/skills`, 'skills')))).flat();
  const search = h('input', { type: 'search', id: 'skill-search', placeholder: 'Search skills: name, library, description, tag', 'aria-label': 'Search skills' });
  const body = h('div');
  const draw = () => {
    const q = search.value.trim();
    const shown = skills.filter(s => matches([s.library, s.name, s.description, ...Object.entries(s.tags || {}).flat()].join(' '), q));
    body.replaceChildren(shown.length === 0
      ? h('p', { class: 'muted' }, skills.length ? 'No skill matches.' : 'The library is empty: upload a demonstration to learn the first skill.', ' ', h('a', { href: '#/upload' }, 'Upload'))
      : table([
        ['Skill', s => h('a', { href: `#/skills/${enc(s.library)}/${enc(s.name)}` }, `${s.library}/${s.name}`)],
        ['Versions', s => String(s.version_count)],
        ['Latest', s => s.latest_version ? h('a', { href: `#/skills/${enc(s.library)}/${enc(s.name)}/versions/${s.latest_version}` }, `v${s.latest_version}`) : '—'],
        ['Aliases', s => Object.entries(s.aliases || {}).map(([a, v]) => h('span', { class: 'badge' }, `${a} → v${v}`))],
        ['Description', s => s.description || ''],
        ['Created', s => when(s.created_at)],
      ], shown, { class: 'skills' }));
  };
  search.addEventListener('input', draw);
  draw();
  return h('section', {},
    h('h1', {}, only ? `Library ${only}` : 'Skill library'),
    h('p', { class: 'muted' }, `${libraries.length} ${libraries.length === 1 ? 'library' : 'libraries'}, ${skills.length} skills.`,
      only ? [' ', h('a', { href: '#/' }, 'All libraries')] : []),
    search, body);
}

function aliasEditor(lib, skill, aliases, versions, redraw) {
  const name = h('input', { id: 'alias-name', placeholder: 'alias, e.g. stable', pattern: '[A-Za-z0-9_\\-][A-Za-z0-9._\\-]{0,63}', required: true });
  const version = h('select', { id: 'alias-version', 'aria-label': 'Version' },
    versions.map(v => h('option', { value: v.number }, `v${v.number}`)));
  const form = h('form', { class: 'inline', id: 'alias-form', onsubmit: async e => {
    e.preventDefault();
    try {
      await api(`${skillPath(lib, skill)}/aliases/${enc(name.value)}`, { method: 'PUT', body: { version: Number(version.value) } });
      notify(`alias ${name.value} → v${version.value}`, 'ok');
      redraw();
    } catch (err) { notify(err.describe ? err.describe() : String(err)); }
  } }, name, version, h('button', { type: 'submit' }, 'Set alias'));
  const rows = Object.entries(aliases).map(([a, v]) => ({ a, v }));
  return h('div', { class: 'aliases' },
    rows.length ? table([
      ['Alias', r => h('code', {}, r.a)],
      ['Version', r => h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}/versions/${r.v}` }, `v${r.v}`)],
      ['', r => h('button', { type: 'button', class: 'secondary small', onclick: async () => {
        try { await api(`${skillPath(lib, skill)}/aliases/${enc(r.a)}`, { method: 'DELETE' }); redraw(); } catch (err) { notify(err.describe()); }
      } }, 'Remove')],
    ], rows, { id: 'alias-table' }) : h('p', { class: 'muted' }, 'No aliases yet.'),
    form,
    token() ? null : h('p', { class: 'muted small' }, 'Setting an alias needs a token with write scope when the server has one.'));
}

export async function skillPage(lib, skill) {
  const [info, versions] = await Promise.all([api(skillPath(lib, skill)), all(`${skillPath(lib, skill)}/versions`, 'versions')]);
  const holder = h('section');
  const redraw = async () => {
    const fresh = await skillPage(lib, skill);
    holder.replaceWith(fresh);
  };
  const byVersion = {};
  for (const [a, v] of Object.entries(info.aliases || {})) (byVersion[v] ||= []).push(a);
  const filter = h('input', { type: 'search', id: 'version-search', placeholder: 'Filter versions: number, parameter, tag', 'aria-label': 'Filter versions' });
  const showArchived = h('input', { type: 'checkbox', id: 'show-archived' });
  const chosen = new Set();
  const compare = h('a', { class: 'button disabled', id: 'compare-link', href: '#' }, 'Compare two versions');
  const updateCompare = () => {
    const [a, b] = [...chosen].sort((x, y) => x - y);
    const ok = chosen.size === 2;
    compare.classList.toggle('disabled', !ok);
    compare.href = ok ? `#/skills/${enc(lib)}/${enc(skill)}/compare/${a}/${b}` : '#';
  };
  const list = h('div');
  const draw = () => {
    const q = filter.value.trim();
    const shown = versions.filter(v => (showArchived.checked || !v.archived) &&
      matches([`v${v.number}`, JSON.stringify(v.params), JSON.stringify(v.tags), (byVersion[v.number] || []).join(' '), v.description].join(' '), q))
      .sort((x, y) => y.number - x.number);
    list.replaceChildren(table([
      ['', v => h('input', { type: 'checkbox', 'aria-label': `choose v${v.number} to compare`, checked: chosen.has(v.number), onchange: e => {
        if (e.target.checked) chosen.add(v.number); else chosen.delete(v.number);
        updateCompare();
      } })],
      ['Version', v => h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}/versions/${v.number}` }, `v${v.number}`)],
      ['Aliases', v => (byVersion[v.number] || []).map(a => h('span', { class: 'badge' }, a))],
      ['Demo', v => v.demo ? h('a', { href: `#/demos/${v.demo}` }, `#${v.demo}`) : '—'],
      ['Formulation', v => `${v.params?.formulation ?? ''} · ${v.params?.bases ?? ''} bases`],
      ['Reproduction RMSE', v => v.quality?.reproduction_rmse !== undefined ? `${num(v.quality.reproduction_rmse * 1000, 2)} mm` : ''],
      ['Created', v => when(v.created_at)],
      ['', v => v.archived ? h('span', { class: 'badge muted' }, 'archived') : ''],
    ], shown, { id: 'versions-table' }));
  };
  filter.addEventListener('input', draw);
  showArchived.addEventListener('change', draw);
  draw();
  append(holder, [
    h('p', { class: 'crumbs' }, h('a', { href: '#/' }, 'Library'), ' / ', h('a', { href: `#/libraries/${enc(lib)}` }, lib)),
    h('h1', {}, `${lib}/${skill}`),
    info.description ? h('p', {}, info.description) : null,
    facts([['Versions', String(info.version_count)], ['Latest', info.latest_version ? `v${info.latest_version}` : '—'],
      ['Default alias', info.default_alias || '—'], ['Tags', Object.entries(info.tags || {}).map(([k, v]) => `${k}: ${v}`).join(', ') || '—'],
      ['Created', when(info.created_at)]]),
    h('h2', {}, 'Versions'),
    h('div', { class: 'toolbar' }, filter, h('label', { class: 'check' }, showArchived, ' show archived'), compare),
    list,
    h('h2', {}, 'Aliases'),
    aliasEditor(lib, skill, info.aliases || {}, versions, redraw),
    h('h2', {}, 'From the command line'),
    code(`mimic versions ${lib}/${skill}\nmimic alias ${lib}/${skill} stable ${info.latest_version ?? 1}`)]);
  return holder;
}
