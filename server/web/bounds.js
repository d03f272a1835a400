// The least and greatest of many numbers, by a loop: Math.min(...values) passes every value as an
// argument, and a long trajectory at 1 kHz with its aligned demos passes more than an engine takes.
export function bounds(values) {
  let lo = Infinity, hi = -Infinity;
  for (const v of values) { if (v < lo) lo = v; if (v > hi) hi = v; }
  return [lo, hi];
}
