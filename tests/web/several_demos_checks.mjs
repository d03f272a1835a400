// The web face with several demonstrations of one task (issue 36; docs/promp.md, docs/web.md),
// run by browser_test.mjs with its helpers (`t`): several files uploaded through the page at once,
// one of them broken (its extraction's error on its own row, the rest learned from), one on another path (named an outlier
// on the version page with its distance, and left out by the page's button); the explorer's band
// (mean +- 2 std) held to spread=1's numbers and the aligned demos behind it to the API's; imported
// elsewhere, the version links none of its origin's demos and offers no learning again.
import fs from 'node:fs';
import path from 'node:path';

// The example at another pace and place (as tests/api/test_versions_from_demos.py makes them): its
// start moved by dx in x (fading out), `bump` metres in y and `lift` in z over the middle half.
function variant(rows, speed, dx, bump, lift = 0) {
  const T = rows.at(-1)[0];
  const lines = rows.map(r => {
    const u = r[0] / T;
    const w = u >= 0.25 && u <= 0.75 ? 0.5 * (1 + Math.cos(2 * Math.PI * (u - 0.5) / 0.5)) : 0;
    return [r[0] / speed, r[1] + dx * (1 - u), r[2] + bump * w, r[3] + lift * w, ...r.slice(4, 8), r[8]].map(v => v.toFixed(6)).join(',');
  });
  return ['t,x,y,z,qw,qx,qy,qz,grip', ...lines].join('\n') + '\n';
}

export async function severalDemos(t) {
  const { page, base, call, work, args, check, eventually, counted, goto, navigate, shoot, allowed } = t;
  const rows = fs.readFileSync(args.csv, 'utf8').split('\n').filter(l => /^\d/.test(l)).map(l => l.split(',').map(Number));
  const shapes = [[1.0, 0, 0], [0.9, 0.01, 0.02], [1.1, -0.01, -0.02], [0.95, 0.02, 0.01], [1.05, -0.02, -0.01], [1.0, 0, 0, 0.2]];
  const files = shapes.map((s, i) => {
    const file = path.join(work, `${i === 5 ? 'another-path' : `showing-${i}`}.csv`);
    fs.writeFileSync(file, variant(rows, ...s));
    return file;
  });
  const broken = path.join(work, 'broken.csv');
  fs.writeFileSync(broken, 't,x,y,z\nnot,a,number,here\n');

  // Seven files at once: six learned as one version, the broken one refused on its own row.
  await goto(page, base, '#/upload');
  await page.setInputFiles('#upload-file', [...files, broken]);
  await eventually('seven files chosen: one version from them all, outliers may be left out, each demo named by its file',
    () => page.evaluate(() => [document.getElementById('upload-chosen').textContent, document.getElementById('upload-submit').textContent,
      document.getElementById('upload-exclude-outliers').closest('label').hidden, document.getElementById('upload-name').closest('label').hidden]),
    ([chosen, button, hidden, nameHidden]) => chosen.startsWith('7 recordings') && button === 'Upload 7 and learn one version' && hidden === false && nameHidden === true);
  await page.fill('#upload-library', 'web');
  await page.fill('#upload-skill', 'from-six');
  await page.click('#upload-submit');
  await eventually('the upload page learns one version from the six good files',
    () => page.getAttribute('#upload-version-link', 'href').catch(() => null), href => /#\/skills\/web\/from-six\/versions\/1$/.test(href || ''), { timeout: 120000 });
  await eventually('every good file has its own row, its demo extracted', () => page.evaluate(n => [...Array(n).keys()]
    .map(i => document.getElementById(`upload-file-state-${i}`)?.textContent || ''), 6), states => states.every(s => /^demo #\d+: extracted$/.test(s)));
  await eventually('the broken file\'s row says why its extraction failed, in red', () => page.$eval('#upload-file-state-6', e => [e.textContent, e.className]),
    ([s, kind]) => /^demo #\d+: extraction failed: line 2, column t: /.test(s) && kind === 'error');
  await eventually('the page says a file was left out', () => page.textContent('#upload-state'), s => s.includes('1 of the files left out'));
  const v1 = await call('GET', '/v1/libraries/web/skills/from-six/versions/1');
  const ids = await page.evaluate(() => [...document.querySelectorAll('#upload-files li[data-demo]')].slice(0, 6).map(li => Number(li.dataset.demo)));
  check(JSON.stringify(v1.lineage.demos.map(d => d.demo_id)) === JSON.stringify(ids), `the version's lineage is the six demos uploaded (${ids})`);
  await shoot(page, 'desktop-upload-several');

  // The version page: the outlier named with its distance in the others' spreads, and left out.
  const report = v1.quality.distribution;
  const odd = report.per_demo[5];
  check(odd.outlier && !report.per_demo.slice(0, 5).some(d => d.outlier), 'the API flags the sixth (another path) alone');
  await navigate(page, () => page.click('#upload-version-link'));
  await eventually('the version page names the outlier and why', () => page.textContent('#outlier-summary'),
    s => s.includes('1 of 6 demonstrations is an outlier') && s.includes('another-path.csv') && s.includes(odd.reason));
  await eventually('its row gives its distance as the API has it', () => page.$$eval('#demos-report-table tbody tr', trs => trs.map(tr => [...tr.cells].map(c => c.textContent))),
    cells => cells.length === 6 && cells[5][4] === odd.outlier_distance.toFixed(2) && cells[5][7].startsWith('outlier: ') && cells[0][7] === '');
  await shoot(page, 'desktop-version-outlier');
  await navigate(page, () => page.click('#exclude-outliers-button'));
  await eventually('the button learns the version without the outlier', () => page.evaluate(() => location.hash), h => h === '#/skills/web/from-six/versions/2');
  const v2 = await call('GET', '/v1/libraries/web/skills/from-six/versions/2');
  check(v2.quality.distribution.used === 5 && v2.quality.distribution.per_demo[5].used === false, 'version 2 learned from the five, the outlier left out');
  await eventually('version 2\'s page says the outlier was left out', () => page.textContent('#outlier-summary'), s => s.includes('Left out of this version'));
  await counted(page, '#exclude-outliers-button', 0, 'no button to leave out what is already left out');

  // Imported into another library: its demos are not in this store (its `demo` is null), so the page
  // links none of the lineage's ids (the origin's) and offers no learning again without the outlier.
  // As text: a parse and print in JavaScript may write a number otherwise, and the digests would differ.
  const exported = await page.evaluate(async () => (await fetch('/v1/libraries/web/export',
    { headers: { Authorization: `Bearer ${sessionStorage.getItem('mimic.token')}` } })).text());
  check(exported.split('"name":"web"').length === 2, 'the export names its library once');
  await call('POST', '/v1/libraries/import', exported.replace('"name":"web"', '"name":"web-imported"'));
  check((await call('GET', '/v1/libraries/web-imported/skills/from-six/versions/1')).demo === null, 'the imported version has no local demo');
  await goto(page, base, '#/skills/web-imported/from-six/versions/1');
  await eventually('the imported version names its outlier, unlinked', () => page.$eval('#outlier-summary', e => [e.textContent, e.querySelectorAll('a').length]),
    ([s, links]) => s.includes('another-path.csv') && s.includes('of the store it was imported from') && links === 0);
  await counted(page, '#demos-report-table a', 0, 'no demo of the report linked');
  await counted(page, '#exclude-outliers-button', 0, 'no learning again from demos this store does not have');
  await eventually('the page says why it cannot learn again', () => page.textContent('#exclude-outliers-unavailable'), s => s.includes('its demos are not in this store'));

  // The explorer (at the mean's own start and goal, where the aligned demos lie around the band):
  // the band is the served mean +- 2 std, the aligned demos behind it the API's.
  await goto(page, base, '#/skills/web/from-six/versions/1/explore');
  const q = `start=${await page.inputValue('#q-start')}&goal=${await page.inputValue('#q-goal')}`;
  const traj = await call('GET', `/v1/libraries/web/skills/from-six/trajectory?version=1&${q}&dt=0.01&spread=1&format=json`);
  const aligned = await call('GET', '/v1/libraries/web/skills/from-six/versions/1/aligned_demos');
  for (const [id, k] of [['plot-x', 0], ['plot-y', 1], ['plot-z', 2]]) {
    await eventually(`${id}: the band is the served position -+ 2 position_std`, () => page.$eval(`#${id} path[data-band]`, p => ({
      name: p.dataset.band, x: JSON.parse(p.dataset.x), lo: JSON.parse(p.dataset.lo), hi: JSON.parse(p.dataset.hi) })),
    b => b.name === 'mean ± 2σ' && b.x.length === traj.t.length && b.x.every((x, i) => x === traj.t[i]) &&
      b.lo.every((v, i) => Math.abs(v - (traj.position[i][k] - 2 * traj.position_std[i][k])) < 1e-12) &&
      b.hi.every((v, i) => Math.abs(v - (traj.position[i][k] + 2 * traj.position_std[i][k])) < 1e-12));
    await eventually(`${id}: every demo aligned behind it, as the API aligns them`, () => page.$$eval(`#${id} path[data-series="aligned demos"]`,
      ps => ps.map(p => JSON.parse(p.dataset.y))), ys => ys.length === 6 && ys.every((y, d) => y.every((v, i) => v === aligned.demos[d].position[i][k])));
  }
  check(traj.position_std.some(s => Math.hypot(...s) > 0.003), 'the served band is not empty (wider than 3 mm somewhere)');
  // The example points straight down (pitch pi/2) for its first half, served to 9 decimals: yaw
  // and roll plotted without noise there and without a jump where it leaves (a turn per sample
  // is at most the rotational speed limit times dt, 0.025 rad; a step of up to 0.05 allows for
  // Euler angles stretching near the pole).
  for (const id of ['plot-yaw', 'plot-roll'])
    await eventually(s => `${id}: continuous into and out of gimbal lock (largest step ${s?.toFixed?.(3)} rad)`,
      () => page.$eval(`#${id} path[data-series="generated"]`, p => { const y = JSON.parse(p.dataset.y); return Math.max(...y.slice(1).map((v, i) => Math.abs(v - y[i]))); }),
      s => s < 0.05);
  await eventually('the explorer says what the band is', () => page.textContent('#spread-note'), s => s.includes('mean ± 2 standard deviations') && s.includes('6 demonstrations aligned'));
  await shoot(page, 'desktop-explore-band');
  // A one-demo version has no band (spread=1 would be a 422).
  await goto(page, base, '#/skills/web/from-video/versions/1/explore');
  await counted(page, '#fig5 path[data-band]', 0, 'a version learned from one demo draws no band');
  return { several: `#/skills/web/from-six/versions/1`, band: `#/skills/web/from-six/versions/1/explore?${q}` };
}
