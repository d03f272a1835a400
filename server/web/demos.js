// Demos: every upload with its status and live progress, and one demo: its quality report, a
// filmstrip of its frames with the hand drawn, the 3D wrist path, the grasp signal with its
// thresholds, and raw against filtered angles with the rotation between frames (the paper's
// Fig. 4, drawn by the server; the report beside it gives the orientation's jitter).
import { all, api, imageUrl } from './api.js';
import { append, download, facts, flatten, h, num, table, when } from './dom.js';
import { current, loading, onLeave } from './page.js';
import { COLORS, linePlot } from './plot.js';
import { pathView } from './view3d.js';

const ACTIVE = new Set(['queued', 'running']);

function progressBar(p) {
  const total = p?.frames_total || 0, done = p?.frames_done || 0;
  return h('progress', { max: total || 1, value: total ? done : 0, title: total ? `${done} of ${total} frames` : 'waiting' });
}

function statusBadge(status) {
  return h('span', { class: `badge status-${status}` }, status);
}

// Polls `fn` every `ms` while the view is shown and `fn` says to go on.
function poll(gen, ms, fn) {
  let timer = null;
  const tick = async () => {
    if (!current(gen)) return;
    let again = false;
    try { again = await fn(); } catch { again = true; }
    if (again && current(gen)) timer = setTimeout(tick, ms);
  };
  timer = setTimeout(tick, ms);
  onLeave(() => clearTimeout(timer));
}

export async function demosPage(gen) {
  const demos = await all('/v1/demos', 'demos');
  demos.sort((a, b) => b.id - a.id);
  const rows = h('div');
  const draw = list => rows.replaceChildren(list.length ? table([
    ['Demo', d => h('a', { href: `#/demos/${d.id}` }, `#${d.id}`)],
    ['Name', d => d.name],
    ['Format', d => d.format],
    ['Status', d => statusBadge(d.status)],
    ['Progress', d => ACTIVE.has(d.status) ? progressBar(d.progress) : d.report?.frames_total ? `${d.report.frames_total} frames` : ''],
    ['Uploaded', d => when(d.created_at)],
  ], list, { id: 'demos-table' }) : h('p', { class: 'muted' }, 'No demos yet. ', h('a', { href: '#/upload' }, 'Upload one')));
  draw(demos);
  if (demos.some(d => ACTIVE.has(d.status)))
    poll(gen, 1000, async () => {
      const fresh = (await all('/v1/demos', 'demos')).sort((a, b) => b.id - a.id);
      draw(fresh);
      return fresh.some(d => ACTIVE.has(d.status));
    });
  return h('section', {}, h('h1', {}, 'Demos'), rows);
}

function jobsTable(jobs) {
  return table([
    ['Job', j => `#${j.id}`],
    ['Kind', j => j.kind],
    ['State', j => statusBadge(j.state)],
    ['Learns', j => j.learn ? `${j.learn.library}/${j.learn.skill}` : '—'],
    ['Result', j => j.result_version && j.learn ? h('a', { href: `#/skills/${encodeURIComponent(j.learn.library)}/${encodeURIComponent(j.learn.skill)}/versions/${j.result_version}` }, `v${j.result_version}`) : j.error ? `${j.error.code}: ${j.error.message}` : ''],
    ['Updated', j => when(j.updated_at)],
  ], jobs, { id: 'jobs-table' });
}

function reportFacts(report) {
  if (!report) return h('p', { class: 'muted' }, 'No report yet.');
  const shown = v => (typeof v === 'number' && !Number.isInteger(v) ? num(v, 3) : Array.isArray(v) ? v.join(', ') : v === null ? '—' : String(v));
  const pairs = Object.entries(flatten(report)).map(([k, v]) => [k.replaceAll('_', ' '), shown(v)]);
  return h('div', { id: 'quality-report' }, facts(pairs));
}

async function thumbnail(id, n, width) {
  const img = h('img', { alt: `frame ${n}`, width, loading: 'lazy', dataset: { frame: n } });
  loading(imageUrl(`/v1/demos/${id}/frames/${n}?width=${width}`, 'image/jpeg').then(url => { img.src = url; }, () => { img.alt = `frame ${n}: not available`; img.classList.add('missing'); }));
  return img;
}

async function filmstrip(demo) {
  const total = demo.report?.frames_total || demo.progress?.frames_total || 0;
  if (!total) return null;
  const count = Math.min(8, total);
  const picks = [...Array(count).keys()].map(i => Math.round(i * (total - 1) / Math.max(1, count - 1)));
  const large = h('div', { class: 'frame-large' });
  const slider = h('input', { type: 'range', min: 0, max: total - 1, value: picks[Math.floor(count / 2)], id: 'frame-slider', 'aria-label': 'Frame' });
  const showLarge = async () => large.replaceChildren(await thumbnail(demo.id, Number(slider.value), 640));
  slider.addEventListener('change', showLarge);
  const strip = h('div', { class: 'filmstrip', id: 'filmstrip' }, await Promise.all(picks.map(async n => {
    const img = await thumbnail(demo.id, n, 200);
    img.addEventListener('click', () => { slider.value = n; showLarge(); });
    return img;
  })));
  showLarge();
  return h('div', {}, strip, h('label', { class: 'slider' }, 'Frame ', slider), large);
}

function trackPlots(track) {
  const samples = track.samples.filter(s => s.valid || s.interpolated);
  if (!samples.length) return h('p', { class: 'muted' }, 'No hand in any frame.');
  const t = track.samples.map(s => s.t);
  const of = f => track.samples.map(s => (s.valid || s.interpolated) ? f(s) : NaN);
  const close = track.grasp_close_below, open = track.grasp_open_above;
  // The grasp measure's signal: the whole hand's opening (closure), else the thumb-index distance.
  const closure = track.grasp_measure === 'closure';
  const level = v => (closure ? num(v, 2) : `${num(v * 100, 1)} cm`);
  const hlines = [{ y: close, label: `closes below ${level(close)}`, color: COLORS.filtered }];
  if (Math.abs(open - close) > 1e-9) hlines.push({ y: open, label: `opens above ${level(open)}`, color: COLORS.generated });
  return h('div', { class: 'plots' },
    pathView([{ name: 'wrist (observed and filled in)', points: samples.map(s => s.wrist), color: COLORS.generated }], { id: 'wrist-3d' }),
    linePlot({ title: 'Wrist position', yLabel: 'm', id: 'wrist-plot', series: ['x', 'y', 'z'].map((axis, k) => ({ name: axis, x: t, y: of(s => s.wrist[k]), color: ['#d0342c', '#2a9d3c', '#1f5fbf'][k] })) }),
    linePlot({ title: `Grasp signal (${track.grasp_measure} measure${track.grasp_threshold === 'auto' ? ', threshold chosen from this demonstration' : ''})`, yLabel: closure ? 'hand opening' : 'thumb–index [m]', id: 'grasp-plot', hlines,
      series: [{ name: closure ? 'hand opening' : 'thumb–index', x: t, y: of(s => (closure ? s.hand_opening ?? NaN : s.thumb_index)), color: COLORS.demo }] }),
    linePlot({ title: 'Grasp flag', yLabel: '1 closed', id: 'grasp-flag-plot', height: 120,
      series: [{ name: 'grasp', x: t, y: of(s => (s.grasp ? 1 : 0)), color: COLORS.filtered, step: true }] }));
}

export async function demoPage(id, gen) {
  const [demo, jobs] = await Promise.all([api(`/v1/demos/${id}`), all(`/v1/jobs?demo=${id}`, 'jobs')]);
  const status = h('span', { id: 'demo-status' }, statusBadge(demo.status));
  const progress = h('div', { id: 'demo-progress' }, ACTIVE.has(demo.status) ? progressBar(demo.progress) : null);
  const jobsBox = h('div', {}, jobsTable(jobs));
  const section = h('section', {},
    h('p', { class: 'crumbs' }, h('a', { href: '#/demos' }, 'Demos')),
    h('h1', {}, `Demo #${demo.id}: ${demo.name}`),
    facts([['Status', status], ['Format', demo.format], ['Recording sha256', h('code', {}, demo.recording.sha256)],
      ['Kind', demo.content_kind || '—'], ['Uploaded', when(demo.created_at)], ['Updated', when(demo.updated_at)]]),
    progress,
    demo.error ? h('p', { class: 'error', id: 'demo-error' }, `${demo.error.code}: ${demo.error.message}${demo.error.field ? ` (${demo.error.field})` : ''}`) : null,
    h('h2', {}, 'Jobs'), jobsBox,
    h('h2', {}, 'Quality report'), reportFacts(demo.report));
  const busy = ACTIVE.has(demo.status) || jobs.some(j => ACTIVE.has(j.state));
  if (busy) {
    poll(gen, 700, async () => {
      const [d, js] = await Promise.all([api(`/v1/demos/${id}`), all(`/v1/jobs?demo=${id}`, 'jobs')]);
      status.replaceChildren(statusBadge(d.status));
      progress.replaceChildren(ACTIVE.has(d.status) ? progressBar(d.progress) : '');
      jobsBox.replaceChildren(jobsTable(js));
      const still = ACTIVE.has(d.status) || js.some(j => ACTIVE.has(j.state));
      if (!still || (d.status === 'done' && demo.status !== 'done')) { window.dispatchEvent(new HashChangeEvent('hashchange')); return false; }
      return still;
    });
  }
  if (demo.status === 'done' && demo.content_kind === 'hand_track') {
    const track = await api(`/v1/demos/${id}/track?format=json`);
    if (!current(gen)) return section;
    if (demo.format === 'archive' || demo.format === 'bag') append(section, [h('h2', {}, 'Frames'), await filmstrip(demo)]);
    section.append(h('h2', {}, 'Hand track'), trackPlots(track));
    const fig4 = h('img', { id: 'fig4', alt: 'yaw, pitch and roll raw and filtered, the thumb-index distance and the grasp flag (the paper\'s Fig. 4)', class: 'figure' });
    loading(imageUrl(`/v1/demos/${id}/track?format=svg`, 'image/svg+xml').then(url => { fig4.src = url; }));
    const turn = demo.report?.orientation_jitter_deg;
    const jitter = turn ? h('p', { id: 'orientation-jitter' }, `Rotation between frames: median ${num(turn.raw.median, 1)}° raw, ${num(turn.filtered.median, 1)}° filtered; largest ${num(turn.raw.max, 1)}° raw, ${num(turn.filtered.max, 1)}° filtered.`) : null;
    section.append(h('h2', {}, 'Orientation: raw and filtered (Fig. 4)'), ...(jitter ? [jitter] : []), fig4);
  } else if (demo.status === 'done' && demo.content_kind === 'demonstration') {
    const csvLink = h('a', { href: '#', onclick: async e => {
      e.preventDefault();
      const res = await api(`/v1/demos/${id}/track?format=csv`, { raw: true, accept: 'text/csv' });
      download(`demo-${id}.csv`, 'text/csv', await res.text());
    } }, 'Download the trajectory as CSV');
    section.append(h('h2', {}, 'Trajectory'), h('p', {}, 'This demo was uploaded as a trajectory: ', csvLink));
  }
  return section;
}
