// The obstacles of a trajectory request (docs/obstacles.md, schema/obstacles.schema.json) as wire
// frames for the 3D view (view3d.js): a sphere as three great circles, a box as its twelve edges
// (turned by its yaw about z), a vertical cylinder as its two rims and four sides. Each obstacle
// also gets its margin, drawn dashed: the shape grown by the margin (a box's corners kept square),
// which is what the path's clearance is held to.

const CIRCLE = 32;

function ring(centre, radius, axisA, axisB) {
  const pts = [];
  for (let i = 0; i <= CIRCLE; ++i) {
    const a = 2 * Math.PI * i / CIRCLE, c = Math.cos(a), s = Math.sin(a);
    pts.push(centre.map((v, k) => v + radius * (c * axisA[k] + s * axisB[k])));
  }
  return pts;
}

const X = [1, 0, 0], Y = [0, 1, 0], Z = [0, 0, 1];

function sphere(p, r) {
  return [ring(p, r, X, Y), ring(p, r, X, Z), ring(p, r, Y, Z)];
}

function box(p, size, yaw = 0) {
  const c = Math.cos(yaw), s = Math.sin(yaw);
  const corner = (i, j, k) => {
    const x = (i ? 0.5 : -0.5) * size[0], y = (j ? 0.5 : -0.5) * size[1], z = (k ? 0.5 : -0.5) * size[2];
    return [p[0] + c * x - s * y, p[1] + s * x + c * y, p[2] + z];
  };
  const edges = [];
  for (const k of [0, 1]) edges.push([corner(0, 0, k), corner(1, 0, k), corner(1, 1, k), corner(0, 1, k), corner(0, 0, k)]);
  for (const [i, j] of [[0, 0], [1, 0], [1, 1], [0, 1]]) edges.push([corner(i, j, 0), corner(i, j, 1)]);
  return edges;
}

function cylinder(p, r, height) {
  const bottom = [p[0], p[1], p[2] - height / 2], top = [p[0], p[1], p[2] + height / 2];
  const sides = [0, 1, 2, 3].map(q => {
    const a = q * Math.PI / 2, d = [r * Math.cos(a), r * Math.sin(a), 0];
    return [bottom.map((v, k) => v + d[k]), top.map((v, k) => v + d[k])];
  });
  return [ring(bottom, r, X, Y), ring(top, r, X, Y), ...sides];
}

// The lines of one obstacle grown by `grow` metres (0: the obstacle itself).
export function obstacleLines(o, grow = 0) {
  const p = o.position;
  if (o.shape === 'sphere') return sphere(p, o.radius + grow);
  if (o.shape === 'box') return box(p, o.size.map(v => v + 2 * grow), o.yaw || 0);
  if (o.shape === 'cylinder') return cylinder(p, o.radius + grow, o.height + 2 * grow);
  return [];
}

export const DEFAULT_MARGIN = 0.02;  // docs/obstacles.md#margin

export function obstacleName(o, i) { return o.name || `obstacles[${i}]`; }

// What view3d.js draws: each obstacle (its colour saying whether the path kept its margin, where the
// reply says: kept[i] true, false, or undefined before a reply) and its margin, dashed.
export function obstacleShapes(list, kept = []) {
  return list.flatMap((o, i) => {
    const color = kept[i] === false ? '#b42318' : kept[i] === true ? '#067647' : '#b54708';
    const margin = o.margin ?? DEFAULT_MARGIN;
    return [{ name: obstacleName(o, i), lines: obstacleLines(o), color, label: o.position },
      margin > 0 ? { name: `${obstacleName(o, i)} margin`, lines: obstacleLines(o, margin), color, dash: [3, 3] } : null].filter(Boolean);
  });
}
