// Z-Y-X Euler angles for the explorer's plots (docs/conventions.md: yaw about z, then pitch about
// y, then roll about x; pitch in [-pi/2, pi/2]).

export const qmul = ([aw, ax, ay, az], [bw, bx, by, bz]) => [
  aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
  aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw];

// Within this of pitch +-pi/2 (|cos pitch| below it) yaw and roll are not apart: only their sum
// or difference is, and atan2 of two rounding errors gives any yaw at all.
const kGimbal = 1e-6;

const unit = q => { const n = Math.hypot(...q) || 1; return q.map(v => v / n); };
const nearestTurn = (v, to) => to + Math.atan2(Math.sin(v - to), Math.cos(v - to));

// The angles and cos pitch of the unit quaternion's rotation matrix, cos pitch as the length of
// (cos yaw, sin yaw) cos pitch: not from asin, which reads a quaternion served to 9 decimals (off
// unit by 1e-9) at the lock as a pitch 4e-5 from it, where rounding then picks yaw and roll.
function decompose(q) {
  const [w, x, y, z] = unit(q);
  const sy = 2 * (w * z + x * y), cy = 1 - 2 * (y * y + z * z);
  const c = Math.hypot(sy, cy);
  return { yaw: Math.atan2(sy, cy), pitch: Math.atan2(2 * (w * y - z * x), c),
    roll: Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)), locked: c < kGimbal };
}

export function eulerZYX(q) {
  const a = decompose(q);
  return [a.yaw, a.pitch, a.roll];
}

// One per quaternion, continuous where the orientation is (docs/web.md#orientation-plots): in a
// run of samples at gimbal lock the yaw goes from the one the run entered with to the one it
// leaves with (held at the one it has where it has one only; 0 where none), and the roll is what
// that leaves (q = q_z(yaw) q_y(pitch) q_x(roll), exactly). So a hand held pointing straight
// down plots as it moves, not as noise between -pi and pi, and leaves the lock without a jump.
export function eulerSeriesZYX(quats) {
  const raw = quats.map(decompose);
  const yaws = raw.map(a => a.yaw);
  for (let i = 0; i < raw.length; ++i) {
    if (!raw[i].locked) continue;
    let j = i;
    while (j < raw.length && raw[j].locked) ++j;
    const before = i > 0 ? yaws[i - 1] : null;
    const after = j < raw.length ? (before === null ? yaws[j] : nearestTurn(yaws[j], before)) : null;
    for (let k = i; k < j; ++k)
      yaws[k] = before === null ? (after ?? 0) : after === null ? before : before + (after - before) * (k - i + 1) / (j - i + 1);
    i = j - 1;
  }
  return quats.map((q, k) => {
    const a = raw[k];
    if (!a.locked) return [a.yaw, a.pitch, a.roll];
    const yaw = yaws[k];
    const undo = qmul([Math.cos(a.pitch / 2), 0, -Math.sin(a.pitch / 2), 0], qmul([Math.cos(yaw / 2), 0, 0, -Math.sin(yaw / 2)], unit(q)));
    return [yaw, a.pitch, 2 * Math.atan2(undo[1], undo[0])];
  });
}

// The spans of time [from, to] where |pitch| is within `within` rad of pi/2 (angles from
// eulerSeriesZYX at times t): there yaw and roll move 1 / cos pitch times faster than the tool
// turns (1 / sin within or more), which the explorer says beside the plots.
export function nearLockSpans(t, angles, within) {
  const spans = [];
  angles.forEach((a, k) => {
    if (!(Math.abs(a[1]) > Math.PI / 2 - within)) return;
    const last = spans.at(-1);
    if (last && last.end === k - 1) { last.end = k; last.to = t[k]; } else spans.push({ from: t[k], to: t[k], end: k });
  });
  return spans.map(({ from, to }) => [from, to]);
}

// No jumps of 2 pi between neighbours (as the server unwraps a track's angles): each sample the
// turn of 2 pi nearest the previous finite one.
export function unwrap(series) {
  const out = [];
  let offset = 0, prev;
  for (const v of series) {
    if (!Number.isFinite(v)) { out.push(v); continue; }
    if (prev !== undefined) {
      while (v + offset - prev > Math.PI) offset -= 2 * Math.PI;
      while (v + offset - prev < -Math.PI) offset += 2 * Math.PI;
    }
    out.push((prev = v + offset));
  }
  return out;
}

// An unwrapped angle (at times t) moved by turns of 2 pi onto the branch of a reference series
// (the demonstration, at times refT, unwrapped): it starts on the turn nearest the reference's
// sample nearest in time, and moves to the nearest turn again wherever it has come more than
// 3 pi / 2 from the reference. Passing near gimbal lock, where yaw and roll can change by more
// than pi between samples, each series' unwrap may take the other way round the pole: the two
// then describe the same orientation 2 pi apart. Once started, angles that truly differ by more
// than pi / 2 (modulo 2 pi) are never moved; angles that agree, moved, come back together.
export function unwrapNear(series, t, ref, refT) {
  const finite = refT.map((_, j) => j).filter(j => Number.isFinite(ref[j]));
  if (!finite.length) return series.slice();
  const turns = d => 2 * Math.PI * Math.round(d / (2 * Math.PI));
  let j = 0, offset = null;
  return series.map((v, i) => {
    if (!Number.isFinite(v)) return v;
    while (j + 1 < finite.length && Math.abs(refT[finite[j + 1]] - t[i]) <= Math.abs(refT[finite[j]] - t[i])) ++j;
    const r = ref[finite[j]];
    if (offset === null || Math.abs(v + offset - r) > 1.5 * Math.PI) offset = turns(r - v);
    return v + offset;
  });
}
