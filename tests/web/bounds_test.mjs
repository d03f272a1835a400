// server/web/bounds.js: the range of more numbers than a call can take as arguments (a 10 s
// trajectory at 1 kHz with its aligned demos, as the explorer plots it).
import assert from 'node:assert/strict';
import { bounds } from '../../server/web/bounds.js';

const many = Array.from({ length: 3_000_000 }, (_, k) => Math.sin(k) * 0.5 + (k === 1234567 ? 9 : 0));
assert.throws(() => Math.min(...many), RangeError, 'spreading this many arguments must overflow, or the test proves nothing');
assert.deepEqual(bounds(many), [many.reduce((a, b) => (b < a ? b : a)), 9 + Math.sin(1234567) * 0.5]);
assert.deepEqual(bounds([2, -1, 5]), [-1, 5]);
assert.deepEqual(bounds([]), [Infinity, -Infinity]);
console.log('ok   bounds of 3,000,000 numbers, where spreading them throws');
