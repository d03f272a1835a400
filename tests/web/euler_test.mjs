// server/web/euler.js: the explorer's yaw, pitch and roll are continuous through gimbal lock (a
// hand pointing straight down, pitch pi/2), where atan2 of rounding errors gives any yaw, and into
// and out of it, as served (to 9 decimals).
import assert from 'node:assert/strict';
import { eulerSeriesZYX, eulerZYX, nearLockSpans } from '../../server/web/euler.js';

const qmul = ([aw, ax, ay, az], [bw, bx, by, bz]) => [
  aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
  aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw];
const about = (axis, a) => { const q = [Math.cos(a / 2), 0, 0, 0]; q[axis] = Math.sin(a / 2); return q; };
const fromEuler = (yaw, pitch, roll) => qmul(about(3, yaw), qmul(about(2, pitch), about(1, roll)));
// The turn between two orientations (atan2 of the relative quaternion: exact near zero and for a
// quaternion a little off unit, where acos of a dot product is not).
const angle = (p, q) => { const [w, x, y, z] = qmul(p, [q[0], -q[1], -q[2], -q[3]]); return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w)); };

// Pitch at pi/2 with rounding noise, the roll turning slowly: every sample's angles give back its
// quaternion, and neighbours differ by no more than the motion.
const quats = Array.from({ length: 200 }, (_, k) => {
  const q = fromEuler(0.3, Math.PI / 2, 0.01 * k);
  return q.map(v => v + (Math.sin(7 * k) * 1e-13));
});
const raw = quats.map(eulerZYX);
assert.ok(Math.max(...raw.slice(1).map((a, k) => Math.abs(a[0] - raw[k][0]))) > 0.5,
  'the plain decomposition must jump here, or the test proves nothing');
const series = eulerSeriesZYX(quats);
series.forEach((a, k) => assert.ok(angle(fromEuler(...a), quats[k]) < 1e-5, `sample ${k}: angles do not give the quaternion`));
series.slice(1).forEach((a, k) => {
  for (let i = 0; i < 3; ++i) assert.ok(Math.abs(a[i] - series[k][i]) < 0.05, `sample ${k + 1}, angle ${i}: jumps`);
});
// Every sample's angles give back its quaternion, and neighbours differ by no more than `most`.
function continuous(quats, most, what) {
  const a = eulerSeriesZYX(quats);
  a.forEach((e, k) => assert.ok(angle(fromEuler(...e), quats[k]) < 1e-6, `${what}, sample ${k}: angles do not give the quaternion`));
  a.slice(1).forEach((e, k) => {
    for (let i = 0; i < 3; ++i) {
      const step = Math.atan2(Math.sin(e[i] - a[k][i]), Math.cos(e[i] - a[k][i]));  // as unwrapped
      assert.ok(Math.abs(step) < most, `${what}, sample ${k + 1}, angle ${i}: jumps ${step.toFixed(3)}`);
    }
  });
  return a;
}
const served = q => q.map(v => Number(v.toFixed(9)));  // the API's default precision

// As served: a tool pointing straight down turning about the base's z, each quaternion to 9
// decimals (1e-9 off unit; asin read that as 4e-5 from the lock, and rounding chose the roll).
continuous(Array.from({ length: 100 }, (_, k) => served(fromEuler(0, Math.PI / 2, -0.7 + 0.004 * k))), 0.05, 'served to 9 decimals');

// Leaving the lock: held pointing down (the yaw undecided), then tipping up with the yaw at 2.5:
// the yaw is the one it leaves with from the start, no jump of 2.5 where it leaves.
const leaving = continuous(Array.from({ length: 100 }, (_, k) =>
  served(fromEuler(2.5, Math.PI / 2 - 0.02 * Math.max(0, k - 49), 0.01 * k))), 0.05, 'leaving the lock');
assert.ok(Math.abs(leaving[0][0] - 2.5) < 1e-6, `held at the lock the yaw is ${leaving[0][0]}, not the 2.5 it leaves with`);

// In and out: tipping down to the lock, held there while the yaw turns 0.9, tipping up again;
// the yaw goes from the one it entered with to the one it leaves with.
const through = Array.from({ length: 90 }, (_, k) => {
  const pitch = Math.min(Math.PI / 2, 1.0 + 0.03 * k, 1.0 + 0.03 * (89 - k));
  return served(fromEuler(0.3 + 0.03 * k, pitch, 0.2));
});
const passed = continuous(through, 0.05, 'in and out of the lock');
passed.forEach((e, k) => assert.ok(Math.abs(e[0] - (0.3 + 0.03 * k)) < 1e-3, `in and out, sample ${k}: yaw ${e[0]}, not ${0.3 + 0.03 * k}`));

// The spans near the lock the explorer names: where |pitch| is within the margin of pi/2, as
// [first, last] times of each run.
const times = through.map((_, k) => 0.1 * k);
const spans = nearLockSpans(times, passed, 0.1);
const inside = passed.map(e => Math.abs(e[1]) > Math.PI / 2 - 0.1);
assert.equal(spans.length, 1, `one span near the lock, not ${JSON.stringify(spans)}`);
assert.deepEqual(spans[0], [times[inside.indexOf(true)], times[inside.lastIndexOf(true)]]);
assert.deepEqual(nearLockSpans([0, 1, 2, 3], [[0, 1.6, 0], [0, 0, 0], [0, -1.6, 0], [0, -1.6, 0]], 0.1), [[0, 0], [2, 3]]);
assert.deepEqual(nearLockSpans([0, 1], [[0, 0.2, 0], [0, -0.3, 0]], 0.1), []);

// Away from the lock it is the plain decomposition.
const free = [fromEuler(0.4, 0.2, -0.7)];
assert.deepEqual(eulerSeriesZYX(free), free.map(eulerZYX));
console.log('ok   Euler angles continuous through gimbal lock, into it and out of it');
