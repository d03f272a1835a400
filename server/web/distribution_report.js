// The quality report of a version learned from several demos (quality.distribution, docs/promp.md):
// every demonstration with its alignment cost, its distance from the others in units of their
// spread (an outlier past 3, with the server's reason), whether it was learned from and its
// leave-one-out error; and, where an outlier was learned from, the same demos learned again
// without it (exclude_outliers).
import { api, enc, skillPath } from './api.js';
import { h, num, table } from './dom.js';
import { notify } from './page.js';
import { learnedVersion } from './learned_version.js';

const mm = metres => `${num(metres * 1000, 1)} mm`;

// The demos of the version (v.demos[i], this store's, is input i of the report; lineage.demos[i] its
// name). An imported version has no local demos (v.demos is empty): its lineage's ids name the
// origin's demos, so they are not linked.
function demoLink(v, i) {
  const d = v.lineage?.demos?.[i];
  const id = v.demos?.[i];
  if (!d && id == null) return `input ${i}`;
  const label = `#${id ?? d.demo_id}${d?.demo_name ? ` ${d.demo_name}` : ''}`;
  return id != null ? h('a', { href: `#/demos/${id}` }, label) : `${label} (of the store it was imported from)`;
}

export function distributionReport(lib, skill, v, gen) {
  const q = v.quality?.distribution;
  if (!q) return null;
  const rows = q.per_demo || [];
  const outliers = rows.filter(d => d.outlier);
  const learnedFromOutlier = outliers.some(d => d.used);
  const local = (v.demos?.length ?? 0) > 0;
  const again = learnedFromOutlier && !local
    ? h('p', { id: 'exclude-outliers-unavailable', class: 'muted' },
      'Learning again without the outliers needs the demos themselves: this version was imported, and its demos are not in this store.')
    : learnedFromOutlier ? h('button', { type: 'button', id: 'exclude-outliers-button', onclick: async () => {
    again.disabled = true;
    try {
      const demos = v.demos;
      const reply = await api(`${skillPath(lib, skill)}/versions`, { method: 'POST', body: { demos, params: v.params, exclude_outliers: true } });
      if (reply.job) notify(`learning without the outliers: job #${reply.job.id}`, 'ok');
      const number = await learnedVersion(gen, reply);
      location.hash = `#/skills/${enc(lib)}/${enc(skill)}/versions/${number}`;
    } catch (err) {
      if (err.message === 'left the page') return;
      notify(err.describe ? err.describe() : String(err));
      again.disabled = false;
    }
  } }, `Learn again without ${outliers.length === 1 ? 'the outlier' : `the ${outliers.length} outliers`}`) : null;
  const summary = outliers.length
    ? h('p', { id: 'outlier-summary', class: learnedFromOutlier ? 'error' : '' },
      `${outliers.length} of ${q.demos} demonstrations ${outliers.length === 1 ? 'is an outlier' : 'are outliers'}: `,
      outliers.map((d, k) => [k ? '; ' : '', demoLink(v, d.index), ': ', d.reason || `${num(d.outlier_distance, 1)} of the others' spreads away`]),
      learnedFromOutlier ? '. This version learned from them.' : '. Left out of this version (exclude_outliers).')
    : h('p', { id: 'outlier-summary', class: 'muted' }, q.demos >= 3
      ? `No outlier: every demonstration is within 3 of the others' spreads of their mean.`
      : 'With 2 demonstrations no outlier can be named (docs/promp.md#outliers).');
  return h('div', { id: 'distribution-report' },
    h('p', {}, `Learned from ${q.used} of ${q.demos} demonstrations, aligned onto input ${q.reference} (mean alignment cost ${mm(q.alignment_cost)} per pair); `,
      `spread ${mm(q.spread.start.position)} / ${mm(q.spread.middle.position)} / ${mm(q.spread.end.position)} at start, middle and end; `,
      `leave-one-out error ${mm(q.loo_rmse)} mean, ${mm(q.loo_max)} worst.`),
    summary, again,
    table([
      ['Input', d => String(d.index)],
      ['Demo', d => demoLink(v, d.index)],
      ['Duration', d => `${num(d.duration, 2)} s`],
      ['Alignment cost', d => mm(d.alignment_cost)],
      ['Distance (others\' spreads)', d => d.outlier ? h('strong', { class: 'error' }, num(d.outlier_distance, 2)) : num(d.outlier_distance, 2)],
      ['Leave-one-out', d => mm(d.loo_rmse)],
      ['Used', d => d.used ? 'yes' : h('span', { class: 'error' }, 'left out')],
      ['Why', d => [d.outlier ? h('span', { class: 'error' }, `outlier: ${d.reason || 'more than 3 of the others\' spreads away'}`) : '',
        d.grasp_differs ? `${d.outlier ? '; ' : ''}its grasp schedule differs from the one learned` : ''].filter(Boolean)],
    ], rows, { id: 'demos-report-table' }));
}
