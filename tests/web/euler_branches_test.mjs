// server/web/euler.js (unwrapNear): the explorer's generated yaw and roll are unwrapped onto the
// demonstration's branch, so that two curves of one orientation do not end 2 pi apart after
// leaving gimbal lock; angles that truly differ are left where they are.
import assert from 'node:assert/strict';
import { eulerSeriesZYX, qmul, unwrap, unwrapNear } from '../../server/web/euler.js';

const about = (axis, a) => { const q = [Math.cos(a / 2), 0, 0, 0]; q[axis] = Math.sin(a / 2); return q; };
// A hand tipping forward past pointing straight down (pitch past pi/2) and back, yawing and
// rolling slowly over s in [0, 1]; `beside` tilts it about the base's x, passing the pole on one
// side or the other.
const tip = (s, beside = 0) => qmul(about(1, beside),
  qmul(about(3, 0.4 + 0.3 * s), qmul(about(2, 1.0 + 1.2 * Math.sin(Math.PI * s)), about(1, -0.2 + 0.5 * s))));
const times = n => Array.from({ length: n + 1 }, (_, k) => k / n);
const column = (angles, i) => unwrap(angles.map(a => a[i]));
const isTurns = (a, b) => a.every((v, k) => { const n = (v - b[k]) / (2 * Math.PI); return Math.abs(n - Math.round(n)) < 1e-9; });

// The demonstration at 10 samples per unit, the generated trajectory at 100, 0.02 rad beside it:
// each unwrapped alone, they leave the lock different ways round and end 2 pi apart.
const demoT = times(40), genT = times(400);
const demo = eulerSeriesZYX(demoT.map(s => tip(s)));
const gen = eulerSeriesZYX(genT.map(s => tip(s, 0.02)));
for (const [i, name] of [[0, 'yaw'], [2, 'roll']]) {
  const d = column(demo, i), alone = column(gen, i);
  assert.ok(Math.abs(Math.abs(alone.at(-1) - d.at(-1)) - 2 * Math.PI) < 0.5,
    `${name}: unwrapped alone the two must end 2 pi apart, or the test proves nothing (${alone.at(-1)}, ${d.at(-1)})`);
  const near = unwrapNear(alone, genT, d, demoT);
  assert.ok(isTurns(near, alone), `${name}: moved by other than whole turns (another orientation)`);
  assert.ok(Math.abs(near[0] - d[0]) < 0.1 && Math.abs(near.at(-1) - d.at(-1)) < 0.3,
    `${name}: starts ${near[0]} against ${d[0]}, ends ${near.at(-1)} against ${d.at(-1)}`);
  // Wherever the hand is away from the lock, the two curves lie together.
  genT.forEach((s, k) => {
    if (gen[k][1] < 1.3) assert.ok(Math.abs(near[k] - d[Math.round(s * 40)]) < 0.2, `${name} at ${s}: ${near[k]} against ${d[Math.round(s * 40)]}`);
  });
}

// It starts on the demonstration's branch: one series 2 pi above another of the same angles is
// brought down from its first sample on.
const flat = times(20).map(s => 0.5 * s);
assert.deepEqual(unwrapNear(flat.map(v => v + 2 * Math.PI), times(20), flat, times(20)).map(v => Math.round(v * 1e9)),
  flat.map(v => Math.round(v * 1e9)));

// Angles that truly differ (the whole path turned 0.9 pi about z, or 1.1 pi, away from the lock)
// are left as unwrapped alone, or moved by one whole turn to lie within pi of the demonstration.
const low = s => qmul(about(3, 0.4 + 2 * s), about(2, 0.3 * s));
const lowDemo = column(eulerSeriesZYX(demoT.map(s => low(s))), 0);
for (const turn of [0.9, 1.1, -0.9]) {
  const alone = column(eulerSeriesZYX(genT.map(s => qmul(about(3, turn * Math.PI), low(s)))), 0);
  const near = unwrapNear(alone, genT, lowDemo, demoT);
  assert.ok(isTurns(near, alone) && new Set(near.map((v, k) => Math.round((v - alone[k]) / (2 * Math.PI)))).size === 1,
    `turned ${turn} pi: moved other than by one constant number of turns`);
  near.forEach((v, k) => assert.ok(Math.abs(v - lowDemo[Math.round(genT[k] * 40)]) < Math.PI,
    `turned ${turn} pi: ${v} at ${genT[k]} is more than pi from the demonstration`));
}

// With no demonstration (or none finite) the series is as unwrapped.
assert.deepEqual(unwrapNear([1, 2, NaN, 3], [0, 1, 2, 3], [], []), [1, 2, NaN, 3]);
assert.deepEqual(unwrapNear([1, NaN], [0, 1], [NaN], [0]), [1, NaN]);
console.log('ok   the generated Euler angles unwrapped onto the demonstration\'s branch');
