// The explorer's obstacles (docs/obstacles.md): the request's obstacles as the JSON array the API
// takes (with buttons that add a sphere, a box or a vertical cylinder at the path's middle, to edit),
// the policy and the held object; the reply's clearance per obstacle; and a 422's named obstacle
// with its clearance, margin and time of closest approach.
import { h, num, table } from './dom.js';
import { DEFAULT_MARGIN, obstacleName } from './obstacle_shapes.js';

// The obstacles' text as a list, or a message saying what is wrong with it.
export function parseObstacles(text) {
  if (!text.trim()) return { list: [] };
  let list;
  try { list = JSON.parse(text); } catch (err) { return { error: `obstacles is not JSON: ${err.message}` }; }
  if (!Array.isArray(list)) return { error: 'obstacles must be a JSON array of obstacles' };
  const bad = list.findIndex(o => !o || typeof o !== 'object' || !Array.isArray(o.position) || o.position.length !== 3);
  if (bad >= 0) return { error: `obstacles[${bad}].position must be [x, y, z] in metres` };
  return { list };
}

const TEMPLATES = {
  sphere: at => ({ shape: 'sphere', position: at, radius: 0.04, margin: DEFAULT_MARGIN }),
  box: at => ({ shape: 'box', position: at, size: [0.08, 0.08, 0.08], yaw: 0, margin: DEFAULT_MARGIN }),
  cylinder: at => ({ shape: 'cylinder', position: at, radius: 0.04, height: 0.12, margin: DEFAULT_MARGIN }),
};

// The form's obstacle fields. `middle` is where an added obstacle starts: the path's middle sample.
export function obstacleFields(initial, middle) {
  const text = h('textarea', { id: 'q-obstacles', name: 'obstacles', rows: 4, spellcheck: 'false',
    placeholder: '[{"name": "cup", "shape": "cylinder", "position": [0.45, -0.1, 0.06], "radius": 0.04, "height": 0.12, "margin": 0.02}]' }, initial.obstacles);
  const policy = h('select', { id: 'q-obstacles_policy', name: 'obstacles_policy' },
    ['', 'strict', 'best_effort'].map(o => h('option', { value: o, selected: o === initial.obstacles_policy }, o || 'strict (default)')));
  const held = h('input', { id: 'q-held_size', name: 'held_size', value: initial.held_size, placeholder: 'sx,sy,sz (default the sponge) or none' });
  const add = shape => h('button', { type: 'button', class: 'secondary small', id: `add-${shape}`, onclick: () => {
    const parsed = parseObstacles(text.value);
    const list = parsed.list || [];
    const at = middle.map(v => Number(v.toFixed(3)));
    list.push({ name: `${shape}${list.length + 1}`, ...TEMPLATES[shape](at) });
    text.value = JSON.stringify(list);
  } }, `Add a ${shape}`);
  const element = h('fieldset', { class: 'obstacles' }, h('legend', {}, 'Obstacles (base frame, metres)'),
    h('label', { class: 'wide' }, 'obstacles: a JSON array of spheres, boxes and vertical cylinders, each with its margin', text),
    h('div', { class: 'toolbar' }, add('sphere'), add('box'), add('cylinder')),
    h('div', { class: 'form-row' }, h('label', {}, 'obstacles policy', policy), h('label', {}, 'held size', held)));
  return { element, values: () => ({ obstacles: text.value.trim(), obstacles_policy: policy.value, held_size: held.value.trim() }) };
}

const mm = m => `${num(m * 1000, 1)} mm`;

// The reply's obstacles member: per obstacle its clearance along the served path, margin, time.
export function clearanceSection(reply, list) {
  const o = reply.obstacles;
  if (!o) return null;
  return h('div', { id: 'explore-obstacles' },
    h('p', { id: 'obstacles-summary', class: o.clear ? '' : 'error' },
      o.clear ? `Every margin kept (${o.policy}).` : `NOT CLEAR: served as the best path found (obstacles_policy=${o.policy}); the margins marked below are not kept.`,
      o.detours && o.detours.length
        ? ` Detours (docs/obstacles.md#detours): ${o.detours.map(d => `${d.obstacle} by ${mm(Math.hypot(...d.offset))}${d.offset[0] === 0 && d.offset[1] === 0 ? ' up' : ' across'}`).join(', ')}.`
        : ` Coupling strength ${num(o.coupling_strength, 4)}${o.coupling_strength === 0 ? ' (the plain DMP cleared them)' : ''}.`),
    table([
      ['Obstacle', c => c.obstacle],
      ['Shape', (c, i) => list[o.clearances.indexOf(c)]?.shape || ''],
      ['Clearance', c => mm(c.clearance)],
      ['Margin', c => mm(c.margin)],
      ['Closest at', c => `${num(c.t, 3)} s`],
      ['', c => (c.kept ? 'kept' : h('strong', { class: 'error' }, 'NOT KEPT'))],
    ], o.clearances, { id: 'clearance-table' }));
}

// A strict request that kept no margin (422 obstacle_not_cleared, field obstacles[i]): the named
// obstacle, the server's account, and from the best path found (asked again with best_effort) the
// clearance and time of closest approach.
export function refusalSection(err, list, best) {
  const i = Number((err.field || '').match(/^obstacles\[(\d+)\]/)?.[1]);
  const named = Number.isInteger(i) && list[i] ? obstacleName(list[i], i) : err.field;
  const c = Number.isInteger(i) ? best?.obstacles?.clearances?.[i] : null;
  return h('div', { id: 'obstacle-refusal' },
    h('p', { class: 'error' }, h('strong', {}, `422 ${err.code}: `), `${named} (${err.field}) is not cleared`,
      c ? `: the gripper comes within ${mm(c.clearance)} of it (margin ${mm(c.margin)}) at t = ${num(c.t, 3)} s` : '', '.'),
    h('p', { class: 'muted' }, err.message),
    best ? h('p', {}, 'Drawn below: the best path found (obstacles_policy=best_effort), not served under strict.') : null);
}
