// server/web/euler.js: the explorer's yaw, pitch and roll are continuous through gimbal lock (a
// hand pointing straight down, pitch pi/2), where atan2 of rounding errors gives any yaw.
import assert from 'node:assert/strict';
import { eulerSeriesZYX, eulerZYX } from '../../server/web/euler.js';

const qmul = ([aw, ax, ay, az], [bw, bx, by, bz]) => [
  aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
  aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw];
const about = (axis, a) => { const q = [Math.cos(a / 2), 0, 0, 0]; q[axis] = Math.sin(a / 2); return q; };
const fromEuler = (yaw, pitch, roll) => qmul(about(3, yaw), qmul(about(2, pitch), about(1, roll)));
const angle = (p, q) => 2 * Math.acos(Math.min(1, Math.abs(p.reduce((s, v, i) => s + v * q[i], 0))));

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
// Away from the lock it is the plain decomposition.
const free = [fromEuler(0.4, 0.2, -0.7)];
assert.deepEqual(eulerSeriesZYX(free), free.map(eulerZYX));
console.log('ok   Euler angles continuous through gimbal lock');
