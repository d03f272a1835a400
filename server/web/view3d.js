// A 3D view of paths (the wrist, a trajectory) on a canvas: an orthographic projection turned by
// dragging (or the arrow keys), with the base frame's axes. Enough to see a path's shape and where
// it starts and ends, without a 3D library.
import { bounds } from './bounds.js';
import { h } from './dom.js';

// paths: [{ name, points: [[x, y, z], ...], color, legend (false: not named on the canvas) }]; shapes: wire frames drawn with them
// ([{ name, lines: [[[x, y, z], ...], ...], color, dash, label: [x, y, z] (where its name goes) }],
// the obstacles of obstacle_shapes.js). The canvas lists what it drew in data-paths and data-shapes.
export function pathView(paths, { id, height = 320, shapes = [] } = {}) {
  const canvas = h('canvas', { class: 'view3d', id, tabindex: 0, 'aria-label': '3D view of ' + paths.map(p => p.name).concat(shapes.filter(s => s.label).map(s => s.name)).join(', ') + ' (drag to turn)',
    dataset: { paths: JSON.stringify(paths.map(p => p.name)), shapes: JSON.stringify(shapes.map(s => s.name)) } });
  let yaw = -0.7, pitch = 0.5;
  const all = paths.flatMap(p => p.points).concat(shapes.flatMap(s => s.lines.flat()));
  const axis = [0, 1, 2].map(k => bounds(all.map(p => p[k])));
  const lo = axis.map(b => b[0]), hi = axis.map(b => b[1]);
  const centre = lo.map((l, k) => (l + hi[k]) / 2);
  const extent = Math.max(...hi.map((v, k) => v - lo[k]), 1e-3);
  // The view's rotation (about z, then tilted toward the viewer), unscaled.
  const turn = p => {
    const [x, y, z] = p.map((v, k) => (v - centre[k]) / extent);
    const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
    const xr = cy * x - sy * y, yr = sy * x + cy * y;
    return [xr, cp * z - sp * yr];
  };
  let project = p => p;
  // Fits what is drawn (the paths and the axes) to the canvas, whichever way it is turned.
  const fit = (w, hgt, extra) => {
    const pts = all.concat(extra).map(turn);
    const flat = [0, 1].map(k => bounds(pts.map(p => p[k])));
    const lo2 = flat.map(b => b[0]), hi2 = flat.map(b => b[1]);
    const s = 0.85 * Math.min(w / Math.max(hi2[0] - lo2[0], 1e-6), hgt / Math.max(hi2[1] - lo2[1], 1e-6));
    const mid = [0, 1].map(k => (lo2[k] + hi2[k]) / 2);
    project = p => { const [a, b] = turn(p); return [w / 2 + (a - mid[0]) * s, hgt / 2 - (b - mid[1]) * s]; };
  };
  const draw = () => {
    const ratio = window.devicePixelRatio || 1;
    const w = canvas.clientWidth || 480, hgt = height;
    canvas.width = w * ratio; canvas.height = hgt * ratio;
    canvas.style.height = hgt + 'px';
    const ctx = canvas.getContext('2d');
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, w, hgt);
    const axes = [['x', [extent * 0.3, 0, 0], '#d0342c'], ['y', [0, extent * 0.3, 0], '#2a9d3c'], ['z', [0, 0, extent * 0.3], '#1f5fbf']];
    fit(w, hgt, axes.map(([, d]) => centre.map((c, k) => c + d[k])));
    const origin = project(centre);
    ctx.font = '12px sans-serif';
    for (const [name, d, color] of axes) {
      const end = project(centre.map((c, k) => c + d[k]));
      ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(...origin); ctx.lineTo(...end); ctx.stroke();
      ctx.fillText(name, end[0] + 3, end[1] - 3);
    }
    for (const shape of shapes) {
      ctx.strokeStyle = shape.color; ctx.lineWidth = 1.2;
      ctx.setLineDash(shape.dash || []);
      for (const line of shape.lines) {
        ctx.beginPath();
        line.forEach((p, k) => { const q = project(p); if (k) ctx.lineTo(...q); else ctx.moveTo(...q); });
        ctx.stroke();
      }
      ctx.setLineDash([]);
      if (shape.label) { const q = project(shape.label); ctx.fillStyle = shape.color; ctx.fillText(shape.name, q[0] + 4, q[1]); }
    }
    let named = 0;
    paths.forEach(path => {
      ctx.strokeStyle = path.color; ctx.lineWidth = 2;
      ctx.beginPath();
      path.points.forEach((p, k) => { const q = project(p); if (k) ctx.lineTo(...q); else ctx.moveTo(...q); });
      ctx.stroke();
      for (const [k, mark] of [[0, 'start'], [path.points.length - 1, 'end']]) {
        if (!path.points.length) continue;
        const q = project(path.points[k]);
        ctx.fillStyle = path.color;
        ctx.beginPath(); ctx.arc(q[0], q[1], mark === 'start' ? 4 : 6, 0, 2 * Math.PI); ctx.fill();
      }
      ctx.fillStyle = path.color;
      if (path.legend !== false) ctx.fillText(path.name, 10, 18 + 16 * named++);
    });
    ctx.fillStyle = '#666';
    ctx.fillText(`drag to turn · ${(extent * 100).toFixed(1)} cm across`, 10, hgt - 8);
  };
  let dragging = null;
  canvas.addEventListener('pointerdown', e => { dragging = [e.clientX, e.clientY, yaw, pitch]; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener('pointermove', e => {
    if (!dragging) return;
    yaw = dragging[2] + (e.clientX - dragging[0]) * 0.01;
    pitch = Math.max(-1.5, Math.min(1.5, dragging[3] + (e.clientY - dragging[1]) * 0.01));
    draw();
  });
  canvas.addEventListener('pointerup', () => { dragging = null; });
  canvas.addEventListener('keydown', e => {
    const turn = { ArrowLeft: [-0.1, 0], ArrowRight: [0.1, 0], ArrowUp: [0, -0.1], ArrowDown: [0, 0.1] }[e.key];
    if (!turn) return;
    e.preventDefault();
    yaw += turn[0]; pitch = Math.max(-1.5, Math.min(1.5, pitch + turn[1]));
    draw();
  });
  new ResizeObserver(draw).observe(canvas);
  return canvas;
}
