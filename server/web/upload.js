// Upload: a recording dropped (or chosen) on the page goes to POST /v1/demos with the skill to
// learn and its parameters; the page then follows the demo and its jobs until the version exists.
// Several recordings at once learn one version from them all (upload_many.js, docs/promp.md).
import { api, all, enc, upload } from './api.js';
import { code, h, when } from './dom.js';
import { current, notify, onLeave } from './page.js';
import { learnFromMany } from './upload_many.js';

// The upload's format from the file's name (the server checks it against the bytes).
export function formatOf(name) {
  const n = name.toLowerCase();
  if (n.endsWith('.csv')) return ['csv', 'text/csv'];
  if (n.endsWith('.json')) return ['json', 'application/json'];
  if (n.endsWith('.bag')) return ['bag', 'application/x-rosbag'];
  if (n.endsWith('.zip')) return ['archive', 'application/zip'];
  return ['archive', 'application/octet-stream'];
}

const PARAMS = [
  ['bases', 'number', 'Gaussian bases per dimension (default: the server\'s)'],
  ['formulation', ['', 'scaled', 'modified', 'original'], 'DMP formulation'],
  ['orientation', ['', 'dmp', 'euler', 'replay'], 'How orientation is learned'],
  ['filter_window', 'number', 'Mean filter window in frames (default: a third of a second)'],
  ['grasp_threshold', 'text', 'Grasp threshold in metres, or auto'],
];

// The learning parameters as the versions body's params (numbers as numbers).
function paramsBody(params) {
  const out = {};
  for (const [key, input] of params) {
    if (!input.value) continue;
    const numeric = input.type === 'number' || (key === 'grasp_threshold' && input.value !== 'auto');
    out[key] = numeric ? Number(input.value) : input.value;
  }
  return out;
}

export async function uploadPage(gen) {
  const file = h('input', { type: 'file', id: 'upload-file', multiple: true, accept: '.zip,.tar,.gz,.tgz,.xz,.zst,.bag,.csv,.json' });
  const chosen = h('p', { class: 'muted', id: 'upload-chosen' }, 'No file chosen.');
  const exclude = h('input', { type: 'checkbox', id: 'upload-exclude-outliers' });
  const excludeLabel = h('label', { class: 'check', hidden: true, title: 'docs/promp.md#outliers' }, exclude,
    'Leave out demonstrations far from the others (exclude_outliers: more than 3 of their spreads away)');
  let picked = [];
  const pick = list => {
    picked = [...list];
    const describe = f => `${f.name} (${(f.size / 1e6).toFixed(2)} MB, sent as ${formatOf(f.name)[0]})`;
    chosen.textContent = !picked.length ? 'No file chosen.' : picked.length === 1 ? describe(picked[0])
      : `${picked.length} recordings, learned as one version: ${picked.map(describe).join(', ')}`;
    excludeLabel.hidden = picked.length < 3;  // no outlier is named among 2 (docs/promp.md#outliers)
    nameLabel.hidden = picked.length > 1;  // several: each demo is named by its file
    submit.textContent = picked.length > 1 ? `Upload ${picked.length} and learn one version` : 'Upload and learn';
  };
  file.addEventListener('change', () => pick(file.files));
  const drop = h('div', { class: 'dropzone', id: 'dropzone', tabindex: 0 },
    h('p', {}, 'Drop recordings here: an archive of frames (zip, tar, tar.gz, tar.xz, tar.zst), a RealSense .bag, or a trajectory CSV / JSON. Several demonstrations of one task learn one version from them all.'),
    h('label', { class: 'button secondary' }, 'Choose files', file), chosen);
  drop.addEventListener('dragover', e => { e.preventDefault(); drop.classList.add('over'); });
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', e => { e.preventDefault(); drop.classList.remove('over'); pick(e.dataTransfer.files); });
  const libraries = await all('/v1/libraries', 'libraries').catch(() => []);
  const lib = h('input', { id: 'upload-library', required: true, placeholder: 'library', list: 'known-libraries', value: libraries[0]?.name || 'lab' });
  const skill = h('input', { id: 'upload-skill', required: true, placeholder: 'skill', value: 'new-skill' });
  const name = h('input', { id: 'upload-name', placeholder: 'demo name (optional)' });
  const nameLabel = h('label', {}, 'Demo name', name);
  const params = PARAMS.map(([key, kind, help]) => {
    const input = Array.isArray(kind)
      ? h('select', { id: `param-${key}`, name: key }, kind.map(o => h('option', { value: o }, o || 'default')))
      : h('input', { id: `param-${key}`, name: key, type: kind === 'number' ? 'number' : 'text', placeholder: 'default' });
    return [key, input, h('label', { title: help }, key, input)];
  });
  const bar = h('progress', { id: 'upload-progress', max: 1, value: 0, hidden: true });
  const log = h('div', { id: 'upload-log' });
  const submit = h('button', { type: 'submit', id: 'upload-submit' }, 'Upload and learn');
  const form = h('form', { id: 'upload-form', onsubmit: async e => {
    e.preventDefault();
    if (!picked.length) { notify('Choose a recording first.'); return; }
    const learning = new URLSearchParams();
    for (const [key, input] of params) if (input.value) learning.set(key, input.value);
    submit.disabled = true;
    try {
      // The library is made on the way, as `mimic upload --learn` does.
      if (!libraries.some(l => l.name === lib.value)) {
        await api('/v1/libraries', { method: 'POST', body: { name: lib.value } }).catch(err => { if (err.status !== 409) throw err; });
      }
      if (picked.length > 1) {
        const files = picked.map(f => { const [format, type] = formatOf(f.name); return { file: f, format, type }; });
        await learnFromMany({ gen, files, lib: lib.value, skill: skill.value, params: paramsBody(params),
          excludeOutliers: exclude.checked && !excludeLabel.hidden, log });
        return;
      }
      const picked1 = picked[0];
      const [format, type] = formatOf(picked1.name);
      const query = new URLSearchParams({ format, learn: `${lib.value}/${skill.value}` });
      if (name.value) query.set('name', name.value);
      for (const [key, value] of learning) query.set(key, value);
      bar.hidden = false;
      log.replaceChildren(h('p', {}, `Uploading ${picked1.name}…`));
      const reply = await upload(`/v1/demos?${query}`, picked1, type, (done, total) => { bar.max = total; bar.value = done; });
      log.append(h('p', {}, 'Stored as ', h('a', { href: `#/demos/${reply.demo.id}`, id: 'upload-demo-link' }, `demo #${reply.demo.id}`),
        reply.reused ? ' (the same recording was uploaded before: its demo again)' : '', '.'),
      code(`mimic upload ${picked1.name} --learn ${lib.value}/${skill.value} --wait`));
      follow(reply.demo.id, gen, log);
    } catch (err) {
      notify(err.describe ? err.describe() : String(err));
      log.append(h('p', { class: 'error' }, err.describe ? err.describe() : String(err)));
    } finally {
      submit.disabled = false;
    }
  } },
  drop,
  h('datalist', { id: 'known-libraries' }, libraries.map(l => h('option', { value: l.name }))),
  h('div', { class: 'form-row' }, h('label', {}, 'Library', lib), h('label', {}, 'Skill', skill), nameLabel),
  h('details', {}, h('summary', {}, 'Learning parameters'), h('div', { class: 'form-row' }, params.map(p => p[2]))),
  excludeLabel,
  submit, bar);
  return h('section', {}, h('h1', {}, 'Upload demonstrations'), form, log);
}

// Follows the demo's jobs until the learned version exists (or a job fails).
function follow(demoId, gen, log) {
  const line = h('p', { id: 'upload-state' }, 'Waiting for the jobs…');
  const bar = h('progress', { max: 1, value: 0 });
  log.append(line, bar);
  let timer = null;
  const tick = async () => {
    if (!current(gen)) return;
    try {
      const [demo, jobs] = await Promise.all([api(`/v1/demos/${demoId}`), all(`/v1/jobs?demo=${demoId}`, 'jobs')]);
      const p = demo.progress || {};
      if (p.frames_total) { bar.max = p.frames_total; bar.value = p.frames_done; }
      const failed = jobs.find(j => j.state === 'failed');
      const learned = jobs.find(j => j.kind === 'learn' && j.state === 'done' && j.result_version);
      if (failed) {
        line.replaceChildren(h('span', { class: 'error' }, `${failed.kind} failed: ${failed.error?.code}: ${failed.error?.message}`));
        return;
      }
      if (learned) {
        bar.value = bar.max;
        const href = `#/skills/${enc(learned.learn.library)}/${enc(learned.learn.skill)}/versions/${learned.result_version}`;
        line.replaceChildren('Learned ', h('a', { href, id: 'upload-version-link' }, `${learned.learn.library}/${learned.learn.skill} v${learned.result_version}`), ` at ${when(learned.updated_at)}.`);
        return;
      }
      const running = jobs.find(j => j.state === 'running') || jobs.find(j => j.state === 'queued');
      line.textContent = running ? `${running.kind}: ${running.state}${p.frames_total && running.kind === 'extract' ? ` (${p.frames_done} of ${p.frames_total} frames)` : ''}` : `demo ${demo.status}`;
    } catch { /* try again */ }
    timer = setTimeout(tick, 500);
  };
  tick();
  onLeave(() => clearTimeout(timer));
}
