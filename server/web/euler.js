// Z-Y-X Euler angles for the explorer's plots (docs/conventions.md: yaw about z, then pitch about
// y, then roll about x; pitch in [-pi/2, pi/2]).

const qmul = ([aw, ax, ay, az], [bw, bx, by, bz]) => [
  aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
  aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw];

// Within this of pitch +-pi/2 (|cos pitch| below it) yaw and roll are not apart: only their sum
// or difference is, and atan2 of two rounding errors gives any yaw at all.
const kGimbal = 1e-6;

export function eulerZYX([w, x, y, z]) {
  const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
  const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  return [yaw, pitch, roll];
}

// One per quaternion, continuous where the orientation is: at gimbal lock the yaw is held at the
// previous sample's and the roll is what that leaves (q = q_z(yaw) q_y(pitch) q_x(roll), exactly),
// so a hand held pointing straight down plots as it moves, not as noise between -pi and pi.
export function eulerSeriesZYX(quats) {
  let yaw = 0;
  return quats.map(q => {
    const a = eulerZYX(q);
    if (Math.cos(a[1]) >= kGimbal) { yaw = a[0]; return a; }
    const undo = qmul([Math.cos(a[1] / 2), 0, -Math.sin(a[1] / 2), 0], qmul([Math.cos(yaw / 2), 0, 0, -Math.sin(yaw / 2)], q));
    return [yaw, a[1], 2 * Math.atan2(undo[1], undo[0])];
  });
}
