// The trajectory explorer: a start and goal (and orientations) for one version, the paper's
// Fig. 5 panels (x, y, z, yaw, pitch, roll, gripper over time; the demonstration against the
// generated trajectory) and the orientation as a rotation vector from the start beside them, the
// robot's limits (the tool's speeds and accelerations against them, samples past a limit marked,
// every limit's peak and margin), a 3D view of both paths, downloads, and the same query as curl
// and mimic. For a version learned from several demos, the band the server gives (spread=1) and
// the demos aligned behind the mean (explore_spread.js); with obstacles in the request, them drawn
// in 3D and each one's clearance (explore_obstacles.js).
import { ApiError, api, enc, skillPath, token } from './api.js';
import { append, code, download, h, num, table } from './dom.js';
import { current } from './page.js';
import { COLORS, linePlot } from './plot.js';
import { pathView } from './view3d.js';
import { clearanceSection, obstacleFields, parseObstacles, refusalSection } from './explore_obstacles.js';
import { obstacleShapes } from './obstacle_shapes.js';
import { alignedDemos, positionBand, spreadNote } from './explore_spread.js';
import { eulerSeriesZYX, nearLockSpans, unwrap, unwrapNear } from './euler.js';
import { rotationVectorSeries } from './rotation_vector.js';

const FIELDS = ['start', 'goal', 'start_orientation', 'goal_orientation', 'duration', 'dt', 'limits'];
const OBSTACLE_FIELDS = ['obstacles', 'obstacles_policy', 'held_size'];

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

// aligned: the demos aligned on the common clock, each [{ t, pos, grip }] (explore_spread.js), drawn
// thin behind; the band (position only: x, y, z) from the reply's position_std.
function panels(traj, demo, aligned) {
  const t = traj.t;
  const angles = eulerSeriesZYX(traj.orientation);
  const dAngles = demo ? eulerSeriesZYX(demo.quat) : [];
  const behind = pick => (aligned || []).map((a, i) => ({ name: 'aligned demos', legend: i === 0, x: a.t, y: pick(a), color: a.outlier ? '#e8a09b' : '#b8c4d6', width: 1 }));
  const panel = (title, unit, gen, dem, id, step = false, k = null) => linePlot({ title, yLabel: unit, id, height: 170,
    bands: k !== null && traj.position_std ? [positionBand(traj, k)] : [],
    series: [...(k !== null ? behind(a => a.pos.map(p => p[k])) : id === 'plot-gripper' ? behind(a => a.grip) : []),
      demo && !aligned ? { name: 'demonstration', x: demo.t, y: dem, color: COLORS.demo, dash: '5 3', step } : null,
      { name: 'generated', x: t, y: gen, color: COLORS.generated, step }].filter(Boolean) });
  const axis = k => traj.position.map(p => p[k]);
  const dAxis = k => demo ? demo.pos.map(p => p[k]) : [];
  const dAngle = k => unwrap(dAngles.map(a => a[k]));
  // The generated angles on the drawn demonstration's branch, so that the two do not end 2 pi
  // apart (euler.js).
  const angle = k => {
    const own = unwrap(angles.map(a => a[k]));
    return demo && !aligned ? unwrapNear(own, t, dAngle(k), demo.t) : own;
  };
  return [nearLockNote(t, angles), h('div', { class: 'panels', id: 'fig5' },
    panel('X', 'm', axis(0), dAxis(0), 'plot-x', false, 0), panel('Y', 'm', axis(1), dAxis(1), 'plot-y', false, 1), panel('Z', 'm', axis(2), dAxis(2), 'plot-z', false, 2),
    panel('Yaw', 'rad', angle(0), dAngle(0), 'plot-yaw'), panel('Pitch', 'rad', angle(1), dAngle(1), 'plot-pitch'), panel('Roll', 'rad', angle(2), dAngle(2), 'plot-roll'),
    panel('Gripper', '1 closed', traj.gripper, demo ? demo.grip : [], 'plot-gripper', true))];
}

// Where the generated pitch comes within 5 degrees of +-90 degrees (yaw and roll there move
// 1 / sin 5 deg = 11 or more times faster than the tool turns), said above the panels, so that
// their swings are not read as the tool's.
const kNearLockDeg = 5;
function nearLockNote(t, angles) {
  const spans = nearLockSpans(t, angles, kNearLockDeg * Math.PI / 180);
  if (!spans.length) return null;
  const when = spans.slice(0, 3).map(([a, b]) => `${num(a, 2)} to ${num(b, 2)} s`).join(', ') + (spans.length > 3 ? ', ...' : '');
  return h('p', { class: 'muted', id: 'gimbal-note' }, `From ${when} the pitch is within ${kNearLockDeg}° of ±90° (the tool pointing nearly straight down or up): `,
    'there yaw and roll move more than ten times faster than the tool turns, and at 90° only their sum or difference is defined (gimbal lock). ',
    'The rotation vector below the panels has no such singularity.');
}

// Beside the paper's Euler angles, the orientation as each sample's rotation vector from the first
// (rotation_vector.js): no gimbal lock, so continuous where yaw and roll swing at pitch +-pi/2.
function rotationVectorPanels(traj, demo) {
  const gen = rotationVectorSeries(traj.orientation);
  const dem = demo && demo.quat.length ? rotationVectorSeries(demo.quat) : null;
  const panel = (axis, k) => linePlot({ title: `Turn from the start about ${axis}`, yLabel: 'rad', id: `plot-rotvec-${axis}`, height: 170,
    series: [dem ? { name: 'demonstration', x: demo.t, y: dem.map(r => r[k]), color: COLORS.demo, dash: '5 3' } : null,
      { name: 'generated', x: traj.t, y: gen.map(r => r[k]), color: COLORS.generated }].filter(Boolean) });
  return h('div', { class: 'panels', id: 'rotation-vector' }, panel('x', 0), panel('y', 1), panel('z', 2));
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
    obstacles: given.get('obstacles') || '',
    obstacles_policy: given.get('obstacles_policy') || '',
    held_size: given.get('held_size') || '',
  };
  const several = Boolean(version.quality?.distribution);  // learned from several demos: it has a spread
  const inputs = Object.fromEntries(FIELDS.map(f => [f, h('input', { id: `q-${f}`, name: f, value: initial[f],
    placeholder: { start: 'x,y,z', goal: 'x,y,z', start_orientation: 'w,x,y,z (optional)', goal_orientation: 'w,x,y,z (optional)', duration: `${num(doc.tau, 2)} s (the demo's)`, dt: '0.01', limits: 'panda (or none: the raw DMP)' }[f] })]));
  const out = h('div', { id: 'explore-result' });
  const ends = ['start', 'goal'].map(f => parseList(initial[f], 3) || doc.position[f]);
  const obstacleForm = obstacleFields(initial, ends[0].map((v, k) => (v + ends[1][k]) / 2));
  const form = h('form', { id: 'explore-form', onsubmit: e => {
    e.preventDefault();
    const q = new URLSearchParams();
    for (const f of FIELDS) if (inputs[f].value.trim()) q.set(f, inputs[f].value.trim());
    for (const [f, v] of Object.entries(obstacleForm.values())) if (v) q.set(f, v);
    location.hash = `#/skills/${enc(lib)}/${enc(skill)}/versions/${n}/explore?${q}`;
  } },
  h('div', { class: 'form-row' }, FIELDS.map(f => h('label', {}, f.replace('_', ' '), inputs[f]))),
  obstacleForm.element,
  h('button', { type: 'submit', id: 'explore-submit' }, 'Generate'));
  const section = h('section', {},
    h('p', { class: 'crumbs' }, h('a', { href: '#/' }, 'Library'), ' / ', h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}` }, `${lib}/${skill}`), ' / ',
      h('a', { href: `#/skills/${enc(lib)}/${enc(skill)}/versions/${n}` }, `v${n}`)),
    h('h1', {}, `Trajectories of ${lib}/${skill} v${n}`),
    h('p', { class: 'muted' }, `Learned from ${several ? `${version.quality.distribution.used} demonstrations (their mean)` : 'a demonstration'} from [${doc.position.start.map(v => num(v, 3)).join(', ')}] to [${doc.position.goal.map(v => num(v, 3)).join(', ')}] in ${num(doc.tau, 2)} s.`),
    form, out);

  const query = new URLSearchParams({ version: String(n) });
  for (const f of FIELDS) {
    const v = initial[f].trim();
    if (!v) continue;
    if ((f === 'start' || f === 'goal') && !parseList(v, 3)) { out.append(h('p', { class: 'error' }, `${f} must be x,y,z in metres`)); return section; }
    if (f.endsWith('orientation') && !parseList(v, 4)) { out.append(h('p', { class: 'error' }, `${f} must be w,x,y,z`)); return section; }
    query.set(f, v);
  }
  const parsed = parseObstacles(initial.obstacles);
  if (parsed.error) { out.append(h('p', { class: 'error', id: 'obstacles-error' }, parsed.error)); return section; }
  const obstacles = parsed.list;
  if (obstacles.length) {
    query.set('obstacles', JSON.stringify(obstacles));
    for (const f of ['obstacles_policy', 'held_size']) if (initial[f]) query.set(f, initial[f]);
  }
  if (several) query.set('spread', '1');
  const path = `${skillPath(lib, skill)}/trajectory?${query}`;
  // A strict request that keeps no margin is a 422 naming the obstacle: the best path is asked for
  // again (best_effort) to show where it comes closest. Any other refusal is shown with the form.
  let refusal = null;
  const trajectory = api(`${path}&format=json`).catch(async err => {
    if (!(err instanceof ApiError)) throw err;
    refusal = err;
    if (err.code !== 'obstacle_not_cleared') return null;
    const best = new URLSearchParams(query);
    best.set('obstacles_policy', 'best_effort');
    return api(`${skillPath(lib, skill)}/trajectory?${best}&format=json`).catch(() => null);
  });
  const [traj, demoContent, robot, aligned] = await Promise.all([
    trajectory,
    version.demo ? api(`/v1/demos/${version.demo}/track?format=json`).catch(() => null) : null,
    api('/v1/robot'),
    several ? alignedDemos(lib, skill, n) : null]);
  if (!current(gen)) return section;
  if (refusal) {
    out.append(refusal.code === 'obstacle_not_cleared' ? refusalSection(refusal, obstacles, traj)
      : h('p', { class: 'error', id: 'trajectory-error' }, refusal.describe()));
    if (!traj) return section;
  }
  const duration = traj.t[traj.t.length - 1] - traj.t[0];
  const served = traj.time_scaling ? traj.time_scaling.duration : Number(initial.duration) || doc.tau;
  const demo = demoContent ? demoSeries(demoContent, served) : null;
  const behind = aligned ? aligned.map(a => ({ ...a, t: a.t.map(x => x / (a.t.at(-1) || 1) * served) })) : null;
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
    several ? spreadNote(traj, behind) : null,
    panels(traj, demo, behind),
    h('h2', {}, 'Orientation as a rotation vector'),
    h('p', { class: 'muted', id: 'rotation-vector-note' }, 'The turn from each curve\'s first orientation to each sample\'s: ',
      'its axis (x, y, z of the base frame) times its angle in radians. It has no gimbal lock: where the pitch above nears ',
      '\u00b1\u03c0/2 and yaw and roll swing, this stays continuous.'),
    rotationVectorPanels(traj, demo && !behind ? demo : null),
    h('h2', {}, `Limits of the ${robot.name}`),
    limitsSection(traj, robot),
    obstacles.length ? [h('h2', {}, 'Obstacles'), clearanceSection(traj, obstacles)] : null,
    h('h2', {}, obstacles.length ? 'Paths and obstacles in 3D' : 'Paths in 3D'),
    pathView([demo && !behind ? { name: 'demonstration', points: demo.pos, color: COLORS.demo } : null,
      ...(behind || []).map((a, i) => ({ name: i ? `aligned demo ${i}` : 'aligned demos', points: a.pos, color: a.outlier ? '#e8a09b' : '#b8c4d6', legend: i === 0 })),
      { name: refusal ? 'best path found (not served)' : 'generated', points: traj.position, color: refusal ? '#b42318' : COLORS.generated }].filter(Boolean),
    { id: 'explore-3d', shapes: obstacleShapes(obstacles, traj.obstacles?.clearances.map(c => c.kept)) }),
    h('h2', {}, 'The same query'),
    code(`curl -s '${url}&format=csv'${auth} -o trajectory.csv`),
    obstacles.length ? code(`cat > obstacles.json <<'EOF'\n[${obstacles.map(o => JSON.stringify(o)).join(',\n ')}]\nEOF`) : null,
    code(`mimic trajectory ${lib}/${skill}:${n}${flags}${obstacles.length ? ' --obstacles obstacles.json' : ''}${OBSTACLE_FIELDS.slice(1).filter(f => query.has(f)).map(f => ` --${f.replace('_', '-')} ${query.get(f)}`).join('')} --server ${location.origin}${token() ? ' --token "$MIMIC_TOKEN"' : ''} -o trajectory.csv`)]);
  return section;
}
