// server/web/rotation_vector.js: the explorer's rotation vectors from the start are continuous
// where the Euler angles are not (a hand crossing gimbal lock and leaving it) and where the turn
// passes pi, and each gives back its sample's quaternion.
import assert from 'node:assert/strict';
import { eulerSeriesZYX, qmul } from '../../server/web/euler.js';
import { quatOfRotationVector, rotationVectorSeries } from '../../server/web/rotation_vector.js';

const about = (axis, a) => { const q = [Math.cos(a / 2), 0, 0, 0]; q[axis] = Math.sin(a / 2); return q; };
const fromEuler = (yaw, pitch, roll) => qmul(about(3, yaw), qmul(about(2, pitch), about(1, roll)));
// The turn between two orientations (atan2: exact near zero, where acos of a dot product is not).
const angle = (p, q) => { const [w, x, y, z] = qmul(p, [q[0], -q[1], -q[2], -q[3]]); return 2 * Math.atan2(Math.hypot(x, y, z), Math.abs(w)); };
const gap = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

// Every vector gives back its quaternion (exp(r_k) q_0 = +-q_k), and neighbours are no further
// apart than a few times the turn between their quaternions.
function holds(quats, what) {
  const r = rotationVectorSeries(quats);
  assert.equal(r.length, quats.length);
  assert.deepEqual(r[0], [0, 0, 0], `${what}: the first sample is the start`);
  r.forEach((v, k) => assert.ok(angle(qmul(quatOfRotationVector(v), quats[0]), quats[k]) < 1e-9, `${what}, sample ${k}: not its quaternion`));
  r.slice(1).forEach((v, k) => assert.ok(gap(v, r[k]) <= 3 * angle(quats[k], quats[k + 1]) + 1e-9,
    `${what}, sample ${k + 1}: jumps ${gap(v, r[k]).toFixed(3)} rad for a turn of ${angle(quats[k], quats[k + 1]).toFixed(3)}`));
  return r;
}

// 1. A hand tipping forward through pointing straight down and on (pitch past pi/2, as the
// paper's skill does at about 2 s), then back up, yawing and rolling slowly, sampled at 10 Hz as
// a demonstration is: leaving the lock the Euler yaw and roll jump by about pi; the rotation
// vector does not.
const tip = Array.from({ length: 41 }, (_, k) => {
  const s = k / 40;
  return qmul(about(3, 0.4 + 0.3 * s), qmul(about(2, 1.0 + 1.2 * Math.sin(Math.PI * s)), about(1, -0.2 + 0.5 * s)));
});
const euler = eulerSeriesZYX(tip);
const step = i => Math.max(...euler.slice(1).map((a, k) => Math.abs(Math.atan2(Math.sin(a[i] - euler[k][i]), Math.cos(a[i] - euler[k][i])))));
assert.ok(step(0) > 2.5 && step(2) > 2.5, `the Euler yaw and roll must jump here, or the test proves nothing (${step(0)}, ${step(2)})`);
holds(tip, 'through the lock');

// 2. Exactly at the lock with rounding noise, then leaving it: the same.
const held = Array.from({ length: 60 }, (_, k) => {
  const pitch = k < 30 ? Math.PI / 2 : Math.PI / 2 - 0.05 * (k - 29);
  return fromEuler(0.3, pitch, 0.01 * k).map(v => v + Math.sin(7 * k) * 1e-13);
});
holds(held, 'held at the lock, then leaving it');

// 3. A turn about z past pi (to 1.5 pi): the principal log flips to the other side at pi; this
// goes on, |r| past pi.
const turn = Array.from({ length: 76 }, (_, k) => about(3, 0.02 * Math.PI * k));
const r = holds(turn, 'a turn past pi');
assert.ok(Math.abs(r.at(-1)[2] - 1.5 * Math.PI) < 1e-9, `the turn past pi ends at ${r.at(-1)[2]}, not 1.5 pi`);

// 4. Relative to the start, about the base axes: a start tipped about x, then turned 0.5 about
// the base's z, reads as [0, 0, 0.5]; and q and -q are one orientation.
const start = about(1, 0.7);
const r2 = rotationVectorSeries([start, qmul(about(3, 0.5), start).map(v => -v)]);
assert.ok(gap(r2[1], [0, 0, 0.5]) < 1e-12, `a turn about the base's z reads ${r2[1]}`);
assert.deepEqual(rotationVectorSeries([]), []);

// 5. A gap (no quaternion) is a gap, not the end of the curve: the samples after it go on.
const gapped = rotationVectorSeries([null, turn[0], [NaN, 0, 0, 0], turn[10], turn[20]]);
assert.ok(gapped[0].every(Number.isNaN) && gapped[2].every(Number.isNaN), 'a gap is drawn as a gap');
assert.deepEqual([gapped[1], gapped[3], gapped[4]], [r[0], r[10], r[20]]);
console.log('ok   rotation vectors from the start continuous through gimbal lock and past pi');
