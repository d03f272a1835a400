// Obstacles in the explorer (issue 37; docs/obstacles.md, docs/web.md), run by browser_test.mjs with
// its helpers (`t`): an obstacle added with the form's button, a cup under the carry typed in and
// cleared (the reply's clearance shown per obstacle, the cup drawn in 3D with its margin), an
// obstacle at the goal refused (the 422's named obstacle and time of closest approach, the best
// path found drawn in its place), a bad value's 400 naming the field, and obstacles that are not
// JSON refused before any request.
const START = [0.37, -0.34, 0.22], GOAL = [0.51, 0.11, 0.31];
const mm = m => `${(m * 1000).toFixed(1)} mm`;

export async function obstacles(t, exampleDemo) {
  const { page, base, call, check, eventually, counted, goto, navigate, shoot, allowed, waitJob } = t;
  // The example learned with the defaults (as tests/api/test_obstacles_api.py learns it).
  const learned = await call('POST', '/v1/libraries/perf/skills/paper/versions', { demo: exampleDemo });
  if ((await waitJob(call, learned.job.id)).state !== 'done') throw new Error('learning perf/paper failed');
  const explore = `#/skills/perf/paper/versions/1/explore`;
  const q = `start=${START.join(',')}&goal=${GOAL.join(',')}`;
  const api = `/v1/libraries/perf/skills/paper/trajectory?version=1&${q}&dt=0.01&format=json`;
  const plain = await call('GET', api);
  const mid = plain.position[Math.floor(plain.t.length / 2)];
  // A cup under the middle of the carry, its top 6 cm below the TCP: within its margin of the held
  // sponge, which the plan holds wherever a grasp can (down to 4.95 cm below the TCP,
  // docs/obstacles.md#held-object).
  const cup = { name: 'cup', shape: 'cylinder', position: [mid[0], mid[1], (mid[2] - 0.06) / 2], radius: 0.04, height: mid[2] - 0.06, margin: 0.02 };

  await goto(page, base, `${explore}?${q}`);
  await page.click('#add-cylinder');
  await eventually('"Add a cylinder" puts one between the start and the goal', () => page.inputValue('#q-obstacles').then(JSON.parse),
    list => list.length === 1 && list[0].shape === 'cylinder' && list[0].position.every((v, k) => Math.abs(v - (START[k] + GOAL[k]) / 2) < 1e-3));
  await page.fill('#q-obstacles', JSON.stringify([cup]));
  await navigate(page, () => page.click('#explore-submit'));
  await eventually('the request the form made carries the obstacles', () => page.evaluate(() => new URLSearchParams(location.hash.split('?')[1]).get('obstacles')),
    text => JSON.stringify(JSON.parse(text)) === JSON.stringify([cup]));
  const avoided = await call('GET', `${api}&obstacles=${encodeURIComponent(JSON.stringify([cup]))}`);
  const c = avoided.obstacles.clearances[0];
  const detoured = (avoided.obstacles.detours || []).length > 0;
  check(avoided.obstacles.clear && c.kept && (detoured || avoided.obstacles.coupling_strength > 0), 'the API leads the path over or around the cup and keeps its margin');
  await eventually('the explorer shows the cup\'s clearance as the reply has it', () => page.$$eval('#clearance-table tbody tr', trs => trs.map(tr => [...tr.cells].map(x => x.textContent))),
    rows => rows.length === 1 && rows[0][0] === 'cup' && rows[0][1] === 'cylinder' && rows[0][2] === mm(c.clearance) && rows[0][3] === mm(c.margin) &&
      rows[0][4] === `${c.t.toFixed(3)} s` && rows[0][5] === 'kept');
  await eventually('the summary says every margin is kept, and how', () => page.textContent('#obstacles-summary'),
    s => s.startsWith('Every margin kept') && (!detoured || s.includes('Detours') && s.includes('cup by')));
  await eventually('the 3D view draws the cup and its margin with the path', () => page.$eval('#explore-3d', c => [JSON.parse(c.dataset.shapes), JSON.parse(c.dataset.paths)]),
    ([shapes, paths]) => JSON.stringify(shapes) === '["cup","cup margin"]' && paths.includes('generated'));
  await eventually('the plotted path is the one led around the cup', () => page.$eval('#plot-z path[data-series="generated"]', p => JSON.parse(p.dataset.y)),
    z => z.length === avoided.t.length && z.every((v, i) => v === avoided.position[i][2]));
  await shoot(page, 'desktop-explore-obstacles');

  // An obstacle at the goal: no path keeps its margin. The 422 names it; the best path is drawn.
  const atGoal = [{ name: 'post', shape: 'sphere', position: GOAL, radius: 0.03 }];
  allowed.push('422', 'status of 422');
  await goto(page, base, `${explore}?${q}&obstacles=${encodeURIComponent(JSON.stringify(atGoal))}`);
  const best = await call('GET', `${api}&obstacles_policy=best_effort&obstacles=${encodeURIComponent(JSON.stringify(atGoal))}`);
  const bc = best.obstacles.clearances[0];
  await eventually('a 422 names the obstacle, its clearance and the time of closest approach', () => page.textContent('#obstacle-refusal'),
    s => s.includes('422 obstacle_not_cleared') && s.includes('post (obstacles[0]) is not cleared') && s.includes(`at t = ${bc.t.toFixed(3)} s`) &&
      s.includes(`within ${mm(bc.clearance)}`));
  await eventually('the best path found is drawn in 3D, marked as not served', () => page.$eval('#explore-3d', c => JSON.parse(c.dataset.paths)),
    paths => paths.includes('best path found (not served)'));
  await eventually('its clearance is marked as not kept', () => page.textContent('#clearance-table tbody tr td:last-child'), s => s === 'NOT KEPT');
  await shoot(page, 'desktop-explore-refused');
  allowed.splice(allowed.indexOf('422'), 2);

  // A bad value: the server's 400 naming the field, shown with the form.
  allowed.push('400', 'status of 400');
  await goto(page, base, `${explore}?${q}&obstacles=${encodeURIComponent(JSON.stringify([{ shape: 'sphere', position: GOAL, radius: -1 }]))}`);
  await eventually('a bad radius is the server\'s 400 naming obstacles[0].radius', () => page.textContent('#trajectory-error'),
    s => s.includes('(obstacles[0].radius) [400 '));
  await counted(page, '#explore-form', 1, 'and the form stays to put it right');
  allowed.splice(allowed.indexOf('400'), 2);

  // Not JSON: said before any request is made.
  await goto(page, base, `${explore}?${q}&obstacles=${encodeURIComponent('[{"shape": "sphere",')}`);
  await eventually('obstacles that are not JSON are refused on the page', () => page.textContent('#obstacles-error'), s => s.startsWith('obstacles is not JSON'));
  await counted(page, '#fig5', 0, 'and no trajectory is drawn for them');
  return { obstacles: `${explore}?${q}&obstacles=${encodeURIComponent(JSON.stringify([cup]))}` };
}
