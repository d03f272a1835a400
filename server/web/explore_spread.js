// A version learned from several demos in the explorer (docs/promp.md#spread, docs/web.md): the
// band the server serves with spread=1 (the mean +- 2 of its per-sample position_std, per axis) and
// the demos aligned on the learned clock (GET .../versions/{n}/aligned_demos), drawn behind it.
import { api, skillPath } from './api.js';
import { h } from './dom.js';

export const BAND_SIGMAS = 2;
const BAND_COLOR = '#1f5fbf';

// Axis k's band: position -+ BAND_SIGMAS * position_std at every served sample.
export function positionBand(traj, k) {
  return { name: `mean ± ${BAND_SIGMAS}σ`, x: traj.t, color: BAND_COLOR,
    lo: traj.position.map((p, i) => p[k] - BAND_SIGMAS * traj.position_std[i][k]),
    hi: traj.position.map((p, i) => p[k] + BAND_SIGMAS * traj.position_std[i][k]) };
}

// The demos aligned in time, each { t, pos, grip, demo_id, used, outlier }, or null (none served).
export async function alignedDemos(lib, skill, n) {
  try {
    const doc = await api(`${skillPath(lib, skill)}/versions/${n}/aligned_demos`);
    return doc.demos.map(d => ({ t: doc.t, pos: d.position, grip: d.grip, demo_id: d.demo_id, used: d.used, outlier: d.outlier }));
  } catch { return null; }
}

// What the band and the lines behind it are.
export function spreadNote(traj, aligned) {
  const widest = Math.max(...traj.position_std.map(s => Math.hypot(...s)));
  return h('p', { id: 'spread-note', class: 'muted' },
    `The shaded band on X, Y and Z is the mean ± ${BAND_SIGMAS} standard deviations of the served position (spread=1, widest ${(widest * 1000).toFixed(1)} mm as one σ's norm): the demonstrations' spread, carried to this start and goal. `,
    aligned ? `Behind it, the ${aligned.length} demonstrations aligned in time (in their own frame, on this trajectory's clock by phase${aligned.some(a => a.outlier) ? '; outliers in red' : ''}).`
      : 'The aligned demonstrations could not be fetched.',
    ' The orientation\'s spread (about the tool\'s own axes) is in the JSON and CSV, not drawn on the Euler angles.');
}
