// The trajectory explorer: a start and goal (and orientations) for one version, the paper's
// Fig. 5 panels (x, y, z, yaw, pitch, roll, gripper over time; the demonstration against the
// generated trajectory), the robot's limits (the tool's speeds and accelerations against them,
// samples past a limit marked, every limit's peak and margin), a 3D view of both paths,
// downloads, and the same query as curl and mimic.
import { api, enc, skillPath, token } from './api.js';
import { append, code, download, h, num, table } from './dom.js';
import { current } from './page.js';
import { COLORS, linePlot } from './plot.js';
import { pathView } from './view3d.js';

// Z-Y-X Euler angles of a unit quaternion [w, x, y, z] (docs/conventions.md: yaw about z, then
// pitch about y, then roll about x; pitch in [-pi/2, pi/2]).
export function eulerZYX([w, x, y, z]) {
  const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
  const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  return [yaw, pitch, roll];
}

// No jumps of 2 pi between neighbours (as the server unwraps a track's angles).
function unwrap(series) {
  const out = [];
  let offset = 0;
  series.forEach((v, i) => {
    if (!Number.isFinite(v)) { out.push(v); return; }
    const prev = out.slice(0, i).reverse().find(Number.isFinite);
    if (prev !== undefined) {
      while (v + offset - prev > Math.PI) offset -= 2 * Math.PI;
      while (v + offset - prev < -Math.PI) offset += 2 * Math.PI;
    }
    out.push(v + offset);
  });
  return out;
}

const FIELDS = ['start', 'goal', 'start_orientation', 'goal_orientation', 'duration', 'dt', 'limits'];

function parseList(text, n) {
  const parts = text.split(',').map(s => Number(s.trim()));
  return parts.length === n && parts.every(Number.isFinite) ? parts : null;
}

// The demonstration as the version learned it, on the generated trajectory's time axis (by phase).
function demoSeries(content, duration) {
  let t, pos, quat, grip;
  if (content.kind === 'hand_track') {
    const s = content.samples.filter(x => x.valid || x.interpolated);
    t = s.map(x => x.t); pos = s.map(x => x.wrist); quat = s.map(x => x.gripper); grip = s.map(x => (x.grasp ? 1 : 0));
  } else {
    t = content.t; pos = content.position; quat = content.orientation; grip = content.grip;
  }
  if (!t.length) return null;
  const t0 = t[0], span = (t[t.length - 1] - t0) || 1;
  return { t: t.map(x => (x - t0) / span * duration), pos, quat, grip };
}

function panels(traj, demo) {
  const t = traj.t;
  const angles = traj.orientation.map(eulerZYX);
  const dAngles = demo ? demo.quat.map(eulerZYX) : [];
  const panel = (title, unit, gen, dem, id, step = false) => linePlot({ title, yLabel: unit, id, height: 170,
    series: [demo ? { name: 'demonstration', x: demo.t, y: dem, color: COLORS.demo, dash: '5 3', step } : null,
      { name: 'generated', x: t, y: gen, color: COLORS.generated, step }].filter(Boolean) });
  const axis = k => traj.position.map(p => p[k]);
  const dAxis = k => demo ? demo.pos.map(p => p[k]) : [];
  const angle = k => unwrap(angles.map(a => a[k]));
  const dAngle = k => unwrap(dAngles.map(a => a[k]));
  return h('div', { class: 'panels', id: 'fig5' },
    panel('X', 'm', axis(0), dAxis(0), 'plot-x'), panel('Y', 'm', axis(1), dAxis(1), 'plot-y'), panel('Z', 'm', axis(2), dAxis(2), 'plot-z'),
    panel('Yaw', 'rad', angle(0), dAngle(0), 'plot-yaw'), panel('Pitch', 'rad', angle(1), dAngle(1), 'plot-pitch'), panel('Roll', 'rad', angle(2), dAngle(2), 'plot-roll'),
    panel('Gripper', '1 closed', traj.gripper, demo ? demo.grip : [], 'plot-gripper', true));
}

// |v| of each sample's vector, and the rate of a column by central differences.
const norm = v => Math.hypot(...v);
function rate(t, column) {
  return column.map((_, i) => {
    const a = Math.max(0, i - 1), b = Math.min(column.length - 1, i + 1);
    return b > a ? norm(column[b].map((x, k) => x - column[a][k])) / (t[b] - t[a]) : 0;
  });
}

// The tool's speeds and accelerations against the robot's limits (dashed lines), the samples
// past a limit drawn again in red, and the reply's table of every limit's peak and margin.
function limitsSection(traj, robot) {
  const t = traj.t, tr = robot.cartesian.translation, rot = robot.cartesian.rotation;
  const panel = (title, unit, y, limit, id) => {
    const over = y.map(v => (v > limit ? v : NaN));
    return linePlot({ title, yLabel: unit, id, height: 150, hlines: [{ y: limit, label: `limit ${limit} ${unit}`, color: '#b42318' }],
      series: [{ name: 'generated', x: t, y, color: COLORS.generated },
        over.some(Number.isFinite) ? { name: 'past the limit', x: t, y: over, color: '#b42318', width: 3 } : null].filter(Boolean) });
  };
  const f = traj.feasibility, s = traj.time_scaling;
  const summary = traj.limits === 'none' ? `limits=none: the raw DMP, not held to the ${robot.name}'s limits.`
    : `${f.within_limits ? 'Within every limit' : 'PAST A LIMIT'} of the ${robot.name}` +
      (s.factor > 1 ? `; time-scaled ${num(s.factor, 3)}x by ${s.binding_limit} (${num(s.requested_duration, 2)} s asked, ${num(s.duration, 2)} s served).` : '; as asked.');
  const peaks = f ? Object.entries(f.peaks).map(([name, p]) => ({ name, ...p })) : [];
  return h('div', { id: 'explore-limits' },
    h('p', { id: 'limits-summary', class: f && !f.within_limits ? 'error' : '' }, summary),
    h('div', { class: 'panels' },
      panel('Tool speed', 'm/s', traj.velocity.map(norm), tr.velocity, 'plot-speed'),
      panel('Tool acceleration', 'm/s^2', traj.acceleration.map(norm), tr.acceleration, 'plot-acceleration'),
      panel('Angular speed', 'rad/s', traj.angular_velocity.map(norm), rot.velocity, 'plot-angular-speed'),
      panel('Angular acceleration', 'rad/s^2', rate(t, traj.angular_velocity), rot.acceleration, 'plot-angular-acceleration')),
    peaks.length ? table([['limit', p => p.name], ['peak', p => `${num(p.peak, 4)} ${p.unit}`], ['limit', p => `${num(p.limit, 4)} ${p.unit}`],
      ['margin', p => num(p.margin, 4)], ['joint', p => p.joint || ''], ['at', p => `${num(p.t, 3)} s`],
      ['', p => (p.within ? 'within' : h('strong', { class: 'error' }, 'PAST'))]], peaks, { id: 'limits-table' }) : null);
}

export async function explorePage(lib, skill, n, queryText, gen) {
  const version = await api(`${skillPath(lib, skill)}/versions/${n}?include_skill=true`);
  const doc = version.skill_document;
  const given = new URLSearchParams(queryText);
  const initial = {
    start: given.get('start') || doc.position.start.map(v => num(v, 4)).join(','),
    goal: given.get('goal') || doc.position.goal.map(v => num(v, 4)).join(','),
    start_orientation: given.get('start_orientation') || '',
    goal_orientation: given.get('goal_orientation') || '',
    duration: given.get('duration') || '',
    dt: given.get('dt') || '0.01',
    limits: given.get('limits') || '',
  };
  const inputs = Object.fromEntries(FIELDS.map(f => [f, h('input', { id: `q-${f}`, name: f, value: initial[f],
    placeholder: { start: 'x,y,z', goal: 'x,y,z', start_orientation: 'w,x,y,z (optional)', goal_orientation: 'w,x,y,z (optional)', duration: `${num(doc.tau, 2)} s (the demo's)`, dt: '0.01', limits: 'panda (or none: the raw DMP)' }[f] })]));
  const out = h('div', { id: 'explore-result' });
  const form = h('form', { id: 'explore-form', onsubmit: e => {
    e.preventDefault();
    const q = new URLSearchParams();
    for (const f of FIELDS) if (inputs[f].value.trim()) q.set(f, inputs[f].value.trim());
    location.hash = `#/skills/${enc(lib)}/${enc(skill)}/versions/${n}/explore?${q}`;
  } },
  h('div', { class: 'form-row' }, FIELDS.map(f => h('label', {}, f.replace('_', ' '), inputs[f]))),
  h('button', { type: 'submit', id: 'explore-submit' }, 'Generate'));
  const section = h('section', {},
    h('p', { class: 'crumbs' }, h('a', { href: '#/' }, 'Library'), ' / ', h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}` }, `${lib}/${skill}`), ' / ',
      h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}/versions/${n}` }, `v${n}`)),
    h('h1', {}, `Trajectories of ${lib}/${skill} v${n}`),
    h('p', { class: 'muted' }, `Learned from a demonstration from [${doc.position.start.map(v => num(v, 3)).join(', ')}] to [${doc.position.goal.map(v => num(v, 3)).join(', ')}] in ${num(doc.tau, 2)} s.`),
    form, out);

  const query = new URLSearchParams({ version: String(n) });
  for (const f of FIELDS) {
    const v = initial[f].trim();
    if (!v) continue;
    if ((f === 'start' || f === 'goal') && !parseList(v, 3)) { out.append(h('p', { class: 'error' }, `${f} must be x,y,z in metres`)); return section; }
    if (f.endsWith('orientation') && !parseList(v, 4)) { out.append(h('p', { class: 'error' }, `${f} must be w,x,y,z`)); return section; }
    query.set(f, v);
  }
  const path = `${skillPath(lib, skill)}/trajectory?${query}`;
  const [traj, demoContent, robot] = await Promise.all([
    api(`${path}&format=json`),
    version.demo ? api(`/v1/demos/${version.demo}/track?format=json`).catch(() => null) : null,
    api('/v1/robot')]);
  if (!current(gen)) return section;
  const duration = traj.t[traj.t.length - 1] - traj.t[0];
  const served = traj.time_scaling ? traj.time_scaling.duration : Number(initial.duration) || doc.tau;
  const demo = demoContent ? demoSeries(demoContent, served) : null;
  const url = `${location.origin}${path}`;
  const auth = token() ? ' -H "Authorization: Bearer $MIMIC_TOKEN"' : '';
  const flags = FIELDS.filter(f => query.has(f)).map(f => ` --${f.replace('_', '-')} ${query.get(f)}`).join('');
  append(out, [
    h('p', { id: 'explore-summary' }, `${traj.t.length} samples over ${num(duration, 3)} s; `,
      traj.reached_goal ? 'reached the goal' : `ended ${num(traj.goal_distance * 1000, 1)} mm from the goal`, '.'),
    h('div', { class: 'toolbar' },
      h('button', { type: 'button', class: 'secondary', id: 'download-json', onclick: () => download(`${skill}-v${n}.json`, 'application/json', JSON.stringify(traj)) }, 'Download JSON'),
      h('button', { type: 'button', class: 'secondary', id: 'download-csv', onclick: async () => {
        const res = await api(`${path}&format=csv`, { raw: true, accept: 'text/csv' });
        download(`${skill}-v${n}.csv`, 'text/csv', await res.text());
      } }, 'Download CSV')),
    h('h2', {}, 'Fig. 5: demonstration and generated'),
    panels(traj, demo),
    h('h2', {}, `Limits of the ${robot.name}`),
    limitsSection(traj, robot),
    h('h2', {}, 'Paths in 3D'),
    pathView([demo ? { name: 'demonstration', points: demo.pos, color: COLORS.demo } : null,
      { name: 'generated', points: traj.position, color: COLORS.generated }].filter(Boolean), { id: 'explore-3d' }),
    h('h2', {}, 'The same query'),
    code(`curl -s '${url}&format=csv'${auth} -o trajectory.csv`),
    code(`mimic trajectory ${lib}/${skill}:${n}${flags} --server ${location.origin}${token() ? ' --token "$MIMIC_TOKEN"' : ''} -o trajectory.csv`)]);
  return section;
}
