// Line plots as SVG, drawn from the numbers the API returned. Each series' <path> carries those
// numbers (data-x, data-y) and the <svg> its axis ranges and plot box (data-x-range, data-y-range,
// data-box), so what is drawn can be checked against the API (tests/web/).
import { bounds } from './bounds.js';
import { h, svg } from './dom.js';

export const COLORS = { demo: '#888888', generated: '#1f5fbf', raw: '#c0c0c0', filtered: '#d0342c', accent: '#ffb000' };

function niceTicks(lo, hi, count = 5) {
  const span = hi - lo || 1;
  const step0 = span / count;
  const mag = 10 ** Math.floor(Math.log10(step0));
  const step = [1, 2, 2.5, 5, 10].map(m => m * mag).find(s => s >= step0);
  const ticks = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) ticks.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return ticks;
}

function label(t) {
  const a = Math.abs(t);
  return a !== 0 && (a < 1e-3 || a >= 1e4) ? t.toExponential(1) : String(Number(t.toPrecision(4)));
}

// series: [{ name, x: [...], y: [...], color, dash, step, width, legend }]; hlines: [{ y, label, color }];
// bands: [{ name, x, lo: [...], hi: [...], color }], a shaded region between lo and hi, drawn first.
// A series with legend: false is drawn but not named (each of many alike: the aligned demos).
export function linePlot({ title, xLabel = 't [s]', yLabel = '', series, hlines = [], bands = [], width = 560, height = 190, id }) {
  const box = { left: 56, right: width - 12, top: 24, bottom: height - 34 };
  const xs = series.flatMap(s => s.x).concat(bands.flatMap(b => b.x)).filter(Number.isFinite);
  const ys = series.flatMap(s => s.y).concat(hlines.map(l => l.y), bands.flatMap(b => b.lo.concat(b.hi))).filter(Number.isFinite);
  let [x0, x1] = xs.length ? bounds(xs) : [0, 1];
  let [y0, y1] = ys.length ? bounds(ys) : [0, 1];
  if (x1 === x0) x1 = x0 + 1;
  if (y1 - y0 < 1e-9) { y0 -= 0.5; y1 += 0.5; }
  const pad = (y1 - y0) * 0.06;
  y0 -= pad; y1 += pad;
  const px = x => box.left + (x - x0) / (x1 - x0) * (box.right - box.left);
  const py = y => box.bottom - (y - y0) / (y1 - y0) * (box.bottom - box.top);
  const grid = [
    ...niceTicks(x0, x1).map(t => [svg('line', { x1: px(t), x2: px(t), y1: box.top, y2: box.bottom, class: 'grid' }),
      svg('text', { x: px(t), y: box.bottom + 14, 'text-anchor': 'middle', class: 'tick' }, label(t))]),
    ...niceTicks(y0, y1, 4).map(t => [svg('line', { x1: box.left, x2: box.right, y1: py(t), y2: py(t), class: 'grid' }),
      svg('text', { x: box.left - 6, y: py(t) + 4, 'text-anchor': 'end', class: 'tick' }, label(t))]),
  ];
  const paths = series.map(s => {
    let d = '';
    let pen = false;
    for (let i = 0; i < s.x.length; ++i) {
      if (!Number.isFinite(s.y[i]) || !Number.isFinite(s.x[i])) { pen = false; continue; }  // a gap in the data
      const X = px(s.x[i]).toFixed(2), Y = py(s.y[i]).toFixed(2);
      if (s.step && pen && i > 0) d += `H${X}V${Y}`;
      else d += `${pen ? 'L' : 'M'}${X},${Y}`;
      pen = true;
    }
    return svg('path', { d, fill: 'none', stroke: s.color, 'stroke-width': s.width || 1.6, 'stroke-dasharray': s.dash,
      'data-series': s.name, 'data-x': JSON.stringify(s.x), 'data-y': JSON.stringify(s.y) });
  });
  // A band's outline: along hi forwards, back along lo (its samples are finite: the server's).
  const shaded = bands.map(b => {
    const fwd = b.x.map((x, i) => `${px(x).toFixed(2)},${py(b.hi[i]).toFixed(2)}`);
    const back = b.x.map((x, i) => `${px(x).toFixed(2)},${py(b.lo[i]).toFixed(2)}`).reverse();
    return svg('path', { d: b.x.length ? `M${fwd.join('L')}L${back.join('L')}Z` : '', fill: b.color, 'fill-opacity': 0.22, stroke: 'none',
      'data-band': b.name, 'data-x': JSON.stringify(b.x), 'data-lo': JSON.stringify(b.lo), 'data-hi': JSON.stringify(b.hi) });
  });
  const lines = hlines.map(l => [svg('line', { x1: box.left, x2: box.right, y1: py(l.y), y2: py(l.y), stroke: l.color || '#555', 'stroke-dasharray': '4 3', 'data-hline': l.label }),
    svg('text', { x: box.right - 4, y: py(l.y) - 4, 'text-anchor': 'end', class: 'tick' }, l.label)]);
  const named = bands.map(b => ({ name: b.name, color: b.color, band: true })).concat(series.filter(s => s.name && s.legend !== false));
  const legend = named.map((s, i) => svg('g', { transform: `translate(${box.left + 8 + i * 120},${12})` },
    s.band ? svg('rect', { x: 0, y: -5, width: 18, height: 10, fill: s.color, 'fill-opacity': 0.22 })
      : svg('line', { x1: 0, x2: 18, y1: 0, y2: 0, stroke: s.color, 'stroke-width': 2, 'stroke-dasharray': s.dash }),
    svg('text', { x: 22, y: 4, class: 'legend' }, s.name)));
  const plot = svg('svg', { viewBox: `0 0 ${width} ${height}`, class: 'plot', role: 'img', 'aria-label': title, id,
    'data-x-range': JSON.stringify([x0, x1]), 'data-y-range': JSON.stringify([y0, y1]), 'data-box': JSON.stringify(box) },
    svg('rect', { x: box.left, y: box.top, width: box.right - box.left, height: box.bottom - box.top, class: 'frame' }),
    grid, shaded, lines, paths, legend,
    svg('text', { x: (box.left + box.right) / 2, y: height - 4, 'text-anchor': 'middle', class: 'axis' }, xLabel),
    svg('text', { x: 12, y: (box.top + box.bottom) / 2, 'text-anchor': 'middle', class: 'axis', transform: `rotate(-90 12 ${(box.top + box.bottom) / 2})` }, yLabel));
  return h('figure', { class: 'plot' }, plot, title ? h('figcaption', {}, title) : null);
}
