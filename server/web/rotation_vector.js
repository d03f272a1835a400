// The explorer's orientation without a singularity (docs/web.md#orientation-plots): each sample's
// rotation vector from the series' first orientation, r_k = log(q_k q_0^-1), the turn's axis in
// the base frame times its angle in radians. Euler angles swing at pitch +-pi/2; this does not.
import { qmul } from './euler.js';

const unit = q => { const n = Math.hypot(...q) || 1; return q.map(v => v / n); };
const conj = ([w, x, y, z]) => [w, -x, -y, -z];
const gap = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

// exp, the inverse: the unit quaternion turning by |r| about r.
export function quatOfRotationVector(r) {
  const angle = Math.hypot(...r);
  const s = angle > 1e-12 ? Math.sin(angle / 2) / angle : 0.5;
  return [Math.cos(angle / 2), r[0] * s, r[1] * s, r[2] * s];
}

// One [x, y, z] per quaternion. A rotation by a about u is also one by a + 2 pi n about u for every
// integer n (and q, -q are one rotation): the principal log (a in [0, pi]) jumps where the turn
// passes pi, so each sample takes the n nearest the previous sample's vector, continuous as long
// as the samples are (a turn past pi reads as |r| > pi, not as a flip to the other side).
// A sample that is not a quaternion (a gap) is a gap, [NaN, NaN, NaN]; the first that is, the start.
export function rotationVectorSeries(quats) {
  const given = q => Array.isArray(q) && q.length === 4 && q.every(Number.isFinite) && q.some(v => v !== 0);
  const first = quats.find(given);
  if (!first) return quats.map(() => [NaN, NaN, NaN]);
  const back = conj(unit(first));
  let prev = [0, 0, 0], axis = null;
  return quats.map(q => {
    if (!given(q)) return [NaN, NaN, NaN];
    let [w, x, y, z] = qmul(unit(q), back);
    if (w < 0) [w, x, y, z] = [-w, -x, -y, -z];
    const s = Math.hypot(x, y, z);
    const angle = 2 * Math.atan2(s, w);  // in [0, pi]
    if (s > 1e-12) axis = [x / s, y / s, z / s];  // the identity has every axis: keep the last
    if (!axis) return (prev = [0, 0, 0]);
    let best = null;
    for (let n = -2; n <= 2; ++n) {
      const c = axis.map(v => v * (angle + 2 * Math.PI * n));
      if (!best || gap(c, prev) < gap(best, prev)) best = c;
    }
    return (prev = best);
  });
}
