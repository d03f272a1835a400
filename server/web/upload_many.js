// Several recordings, one skill (docs/promp.md, docs/web.md#upload): each file is uploaded as a
// demo of its own (its own progress bar, its own error), each demo followed until it is extracted,
// then one version is learned from every demo that was (POST .../versions with demos: [ids]).
// The server answers that POST with a job to follow (202), as it answers one demo's learning, or
// with the version (200: the same demos and params learned before); both lead to the version.
import { api, enc, skillPath, upload } from './api.js';
import { code, h } from './dom.js';
import { current } from './page.js';
import { learnedVersion, until } from './learned_version.js';

// One row per file: its name, a progress bar and a state line (ids: upload-file-{i}, ...).
export function fileRow(file, i, format) {
  const bar = h('progress', { max: 1, value: 0, id: `upload-file-progress-${i}` });
  const state = h('span', { class: 'muted', id: `upload-file-state-${i}` }, `${format}, ${(file.size / 1e6).toFixed(2)} MB: waiting`);
  const row = h('li', { id: `upload-file-${i}`, class: 'upload-file' }, h('strong', {}, file.name), ' ', state, bar);
  return { row, bar, state, set: (text, kind = 'muted') => { state.textContent = text; state.className = kind; } };
}

// A demo until it is extracted (its id) or failed (null, the reason in its row).
function extracted(gen, id, row) {
  return until(gen, 500, async () => {
    const demo = await api(`/v1/demos/${id}`);
    const p = demo.progress || {};
    if (p.frames_total) { row.bar.max = p.frames_total; row.bar.value = p.frames_done; }
    if (demo.status === 'done') { row.bar.value = row.bar.max; row.set(`demo #${id}: extracted`, 'ok'); return id; }
    if (demo.status === 'failed') { row.set(`demo #${id}: extraction failed: ${demo.error?.message || demo.error?.code || 'see the demo'}`, 'error'); return null; }
    row.set(`demo #${id}: ${demo.status}${p.frames_total ? ` (${p.frames_done} of ${p.frames_total} frames)` : ''}`);
    return undefined;
  });
}

// Uploads `files` ([{ file, format, type }]) to demos, then learns lib/skill from them all with
// `params` (the versions body's: an upload takes learning parameters only with ?learn=).
export async function learnFromMany({ gen, files, lib, skill, params, excludeOutliers, log }) {
  const list = h('ol', { id: 'upload-files' });
  const rows = files.map((f, i) => fileRow(f.file, i, f.format));
  list.append(...rows.map(r => r.row));
  const line = h('p', { id: 'upload-state' }, `Uploading ${files.length} recordings…`);
  log.replaceChildren(list, line);
  const ids = [];
  // One after another: each upload gets the link to itself, and the server extracts them in order.
  for (const [i, f] of files.entries()) {
    const row = rows[i];
    row.set('uploading');
    try {
      const q = new URLSearchParams({ format: f.format, name: f.file.name });
      const reply = await upload(`/v1/demos?${q}`, f.file, f.type, (done, total) => { row.bar.max = total; row.bar.value = done; });
      row.row.dataset.demo = reply.demo.id;
      row.set(`demo #${reply.demo.id}${reply.reused ? ' (uploaded before: its demo again)' : ''}: extracting`);
      ids.push([i, reply.demo.id]);
    } catch (err) {
      row.set(`not uploaded: ${err.describe ? err.describe() : String(err)}`, 'error');
    }
  }
  const done = [];
  try {
    for (const [i, id] of ids) {
      const got = await extracted(gen, id, rows[i]);
      if (got !== null && !done.includes(got)) done.push(got);
    }
  } catch { return; }  // the page was left: nothing more to show
  if (!current(gen)) return;
  if (done.length < 2) {
    line.replaceChildren(h('span', { class: 'error' }, `${done.length} of ${files.length} recordings became demos: a version needs at least 2. See each file above.`));
    return;
  }
  const left = files.length - done.length;
  line.textContent = `Learning ${lib}/${skill} from ${done.length} demos${left ? ` (${left} of the files left out: see above)` : ''}…`;
  try {
    const body = { demos: done, params };
    if (excludeOutliers) body.exclude_outliers = true;
    const reply = await api(`${skillPath(lib, skill)}/versions`, { method: 'POST', body });
    const n = await learnedVersion(gen, reply, text => { line.textContent = text; });
    const href = `#/skills/${enc(lib)}/${enc(skill)}/versions/${n}`;
    line.replaceChildren('Learned ', h('a', { href, id: 'upload-version-link' }, `${lib}/${skill} v${n}`),
      ` from demos ${done.map(d => `#${d}`).join(', ')}${left ? `; ${left} of the files left out` : ''}.`);
    log.append(code(`mimic versions learn ${lib}/${skill}${done.map(d => ` --demo ${d}`).join('')}${excludeOutliers ? ' --exclude-outliers' : ''}`));
  } catch (err) {
    if (err.message === 'left the page') return;
    line.replaceChildren(h('span', { class: 'error' }, `Learning from demos ${done.map(d => `#${d}`).join(', ')} failed: ${err.describe ? err.describe() : err.message}`));
  }
}
