// The web face in a real browser: Debian's Chromium, headless, driven by playwright-core (pinned
// in tests/tools/node). mimicd runs on 127.0.0.1 with a data folder of its own and a token.
//   upload a synthesized demonstration through the page, follow its jobs, open the new version,
//   explore a trajectory and hold the plotted numbers to the API's (rotation vectors too), set an
//   alias, meet a 401, read the API page; several recordings learned as one version (the outlier named and left
//   out, the explorer's band and aligned demos: several_demos_checks.mjs); obstacles in the
//   explorer (obstacle_checks.mjs); every page without console errors or failed requests, at 1280x800 and at
//   390x844 (screenshots in --out), and none wider than a phone.
// With --bench: each page's load time with 100 versions in the library, printed (bench/web_pages.sh).
//
// usage: node browser_test.mjs --mimicd BIN --mimic BIN --tools DIR --csv examples/pick-and-place.csv --out DIR [--bench]
import { spawn, execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { severalDemos } from './several_demos_checks.mjs';
import { obstacles } from './obstacle_checks.mjs';
import { eulerSeriesZYX, nearLockSpans } from '../../server/web/euler.js';
import { rotationVectorSeries } from '../../server/web/rotation_vector.js';

const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1] && !all[i + 1].startsWith('--') ? all[i + 1] : true]);
  return acc;
}, []));
for (const need of ['mimicd', 'mimic', 'tools', 'csv', 'out'])
  if (!args[need]) { console.error(`browser_test: --${need} is required`); process.exit(2); }
const require = createRequire(path.join(path.resolve(args.tools), 'node_modules', 'x.js'));
const { chromium } = require('playwright-core');

const TOKEN = 'web-test-admin-token';
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'mimic-web-'));
fs.mkdirSync(args.out, { recursive: true });
let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
  return ok;
};
const sleep = ms => new Promise(r => setTimeout(r, ms));
const show = v => { const t = typeof v === 'string' ? v : JSON.stringify(v); return t && t.length > 300 ? t.slice(0, 300) + '…' : String(t); };

// A check on something that becomes true (the page drawing, the server finishing): `read` again
// every 100 ms until `ok` holds or `timeout` ms pass; a failure names the last value seen.
// `what` may be a function of that value. Never a single read of a page still drawing.
async function eventually(what, read, ok = v => v === true, { timeout = 20000 } = {}) {
  const deadline = Date.now() + timeout;
  for (;;) {
    let value, held = false;
    try { value = await read(); held = Boolean(ok(value)); } catch (err) { value = `error: ${String(err.message).split('\n')[0]}`; }
    const name = typeof what === 'function' ? what(value) : what;
    if (held) return check(true, name);
    if (Date.now() >= deadline) return check(false, `${name} (still not so after ${timeout / 1000} s; last seen: ${show(value)})`);
    await sleep(100);
  }
}
// The number of elements a selector (or a locator) matches, until it is `n`.
const counted = (page, target, n, what, options) =>
  eventually(what, () => (typeof target === 'string' ? page.locator(target) : target).count(), c => c === n, options);

// --- the server -------------------------------------------------------------------------------
async function startServer() {
  const portFile = path.join(work, 'port');
  const log = fs.openSync(path.join(work, 'mimicd.log'), 'w');
  const proc = spawn(args.mimicd, ['--port', '0', '--port-file', portFile, '--data-dir', path.join(work, 'data'), '--token', TOKEN],
    { stdio: ['ignore', log, log] });
  for (const deadline = Date.now() + 60000; Date.now() < deadline;) {
    if (fs.existsSync(portFile) && fs.readFileSync(portFile, 'utf8').trim()) return { proc, port: Number(fs.readFileSync(portFile, 'utf8')) };
    if (proc.exitCode !== null) break;
    await sleep(100);
  }
  throw new Error('mimicd did not start: ' + fs.readFileSync(path.join(work, 'mimicd.log'), 'utf8'));
}

function client(base) {
  return async (method, p, body, type = 'application/json') => {
    const res = await fetch(base + p, { method, body: body === undefined ? undefined : (typeof body === 'string' || body instanceof Buffer ? body : JSON.stringify(body)),
      headers: { Authorization: `Bearer ${TOKEN}`, 'Content-Type': type } });
    const text = await res.text();
    if (!res.ok) throw new Error(`${method} ${p}: ${res.status} ${text}`);
    return text ? JSON.parse(text) : null;
  };
}

async function waitJob(call, id) {
  let job;
  for (const deadline = Date.now() + 300000; Date.now() < deadline;) {  // 5 min at most
    job = await call('GET', `/v1/jobs/${id}`);
    if (job.state === 'done' || job.state === 'failed') return job;
    await sleep(100);
  }
  throw new Error(`job ${id} did not finish within 5 min: ${show(job)}`);
}

// A skill of 100 versions (the example learned with 100 numbers of bases): what pages must carry.
async function seed(call) {
  await call('POST', '/v1/libraries', { name: 'perf' });
  const up = await call('POST', '/v1/demos?learn=perf/many&name=example&bases=10', fs.readFileSync(args.csv), 'text/csv');
  let job = await waitJob(call, up.job.id);
  if (job.next_job) job = await waitJob(call, job.next_job);
  for (let first = 11; first < 110; first += 25) {  // in batches, below the job queue's limit
    const jobs = [];
    for (let bases = first; bases < Math.min(first + 25, 110); ++bases)
      jobs.push((await call('POST', '/v1/libraries/perf/skills/many/versions', { demo: up.demo.id, params: { bases } })).job.id);
    for (const id of jobs) if ((await waitJob(call, id)).state !== 'done') throw new Error(`learning job ${id} failed`);
  }
  await call('PUT', '/v1/libraries/perf/skills/many/aliases/stable', { version: 7 });
}

// --- the browser ------------------------------------------------------------------------------
// Console errors, page errors, failed requests and error statuses, each with what the page was.
function watch(page, problems, allowed) {
  page.on('console', m => { if (m.type() === 'error' && !allowed.some(a => m.text().includes(a))) problems.push(`console: ${m.text()}`); });
  page.on('pageerror', e => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', r => { if (!r.failure()?.errorText.includes('ERR_ABORTED')) problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`); });
  page.on('response', r => { if (r.status() >= 400 && !allowed.some(a => String(r.status()) === a)) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
}

// What the page says it has finished (server/web/page.js, docs/web.md#when-a-page-is-ready):
// <body data-render> counts the renders begun in this document, <body data-ready> is the route
// the latest one drew once its fetches settled (removed while a render is under way).
const renders = page => page.evaluate(() => Number(document.body?.dataset.render || 0)).catch(() => 0);

// Until a render begun after `before` (renders() read before the action) has drawn the route
// the address bar names: a marker left by the page before can never satisfy it.
async function ready(page, before = 0, timeout = 60000) {
  try {
    await page.waitForFunction(b => Number(document.body.dataset.render || 0) > b && document.body.dataset.ready === (location.hash || '#/'),
      before, { timeout });
  } catch (err) {
    const seen = await page.evaluate(() => ({ url: location.href, ...document.body.dataset })).catch(e => e.message);
    throw new Error(`the page did not say it was ready within ${timeout / 1000} s (renders before: ${before}; now: ${show(seen)}): ${err.message.split('\n')[0]}`);
  }
}

// The page's word itself, read once on purpose the moment ready() returns: what a page must have
// done before it may say so (a check that fails if the marker comes early or is stale).
async function atReady(page, what, fn) {
  const seen = await page.evaluate(fn);
  return check(seen === true, `${what}${seen === true ? '' : ` (seen: ${show(seen)})`}`);
}

// An action that changes what the page shows (a click, a new #fragment), then ready().
async function navigate(page, action) {
  const before = await renders(page);
  await action();
  await ready(page, before);
}

async function goto(page, base, hash) {
  const here = page.url().startsWith(base + '/') ? (new URL(page.url()).hash || '#/') : null;
  if (here === null) { await page.goto(`${base}/${hash}`); await ready(page); }
  else if (here === hash) { await page.reload(); await ready(page); }  // the same fragment is no hashchange
  else await navigate(page, () => page.evaluate(h => { location.hash = h; }, hash));
}

async function shoot(page, name) {
  const file = path.join(args.out, `${name}.png`);
  await page.screenshot({ path: file, fullPage: true });
  return file;
}

async function main() {
  if (!args.bench) execFileSync(args.mimic, ['synth', 'paper', path.join(work, 'demo.zip'), '--fps', '10'], { stdio: 'inherit' });
  const { proc, port } = await startServer();
  const base = `http://127.0.0.1:${port}`;
  const call = client(base);
  const browser = await chromium.launch({
    executablePath: process.env.MIMIC_CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
  });
  try {
    await seed(call);
    if (args.bench) await bench(browser, base);
    else await tests(browser, base, call);
  } finally {
    await browser.close();
    proc.kill('SIGTERM');
    for (let i = 0; i < 100 && proc.exitCode === null; ++i) await sleep(100);
    if (proc.exitCode === null) proc.kill('SIGKILL');
    fs.rmSync(work, { recursive: true, force: true });
  }
}

async function tests(browser, base, call) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  const allowed = [];
  watch(page, problems, allowed);

  // The page's own headers: a Content-Security-Policy without inline scripts.
  const index = await fetch(base + '/');
  const csp = index.headers.get('content-security-policy') || '';
  check(csp.includes("script-src 'self'") && !csp.includes('unsafe-inline'), `/ has a CSP without inline scripts: ${csp}`);
  const html = await index.text();
  check(!/<script(?![^>]*\bsrc=)/.test(html) && !/\son[a-z]+=/.test(html), 'index.html has no inline script or handler');

  // The library, with the token entered through its dialog (kept in sessionStorage only).
  await page.goto(base + '/');
  await ready(page);
  await counted(page, page.locator('table.skills').getByText('perf/many'), 1, 'the library lists perf/many');
  await page.click('#token-button');
  await page.fill('#token-input', TOKEN);
  await navigate(page, () => page.click('#token-dialog button[value=save]'));
  await eventually('the token is in the tab\'s sessionStorage, not localStorage',
    () => page.evaluate(() => [sessionStorage.getItem('mimic.token'), localStorage.length]), ([kept, local]) => kept === TOKEN && local === 0);
  await page.fill('#skill-search', 'zzz-no-such-skill');
  await counted(page, page.getByText('No skill matches.'), 1, 'searching filters the skills');
  await page.fill('#skill-search', '');
  await counted(page, page.locator('table.skills').getByText('perf/many'), 1, 'clearing the search shows every skill again');

  // Upload through the page and follow the jobs to the new version.
  await goto(page, base, '#/upload');
  await eventually('no progress bar before an upload', () => page.isVisible('#upload-progress'), shown => shown === false);
  await page.setInputFiles('#upload-file', path.join(work, 'demo.zip'));
  await page.fill('#upload-library', 'web');
  await page.fill('#upload-skill', 'from-video');
  await page.click('#upload-submit');
  await page.waitForSelector('#upload-progress', { state: 'visible' });
  await page.waitForSelector('#upload-version-link', { timeout: 360000 });
  const versionHref = await page.getAttribute('#upload-version-link', 'href');
  check(/#\/skills\/web\/from-video\/versions\/1$/.test(versionHref), `the upload became a version: ${versionHref}`);
  const demoId = Number((await page.getAttribute('#upload-demo-link', 'href')).split('/').pop());
  await shoot(page, 'desktop-upload');

  // The new version: its digest as the API has it.
  await navigate(page, () => page.click('#upload-version-link'));
  const apiVersion = await call('GET', '/v1/libraries/web/skills/from-video/versions/1');
  await eventually('the version page shows the API\'s digest', () => page.textContent('#digest'), d => d === apiVersion.digest);
  await eventually('the version page lists its parameters', () => page.locator('#params-table').getByText('formulation').count(), n => n > 0);

  // The demo: filmstrip with the hand drawn, 3D wrist path, grasp signal with thresholds, Fig. 4.
  await goto(page, base, `#/demos/${demoId}`);
  await atReady(page, 'the demo page says it is ready once its frames and Fig. 4 are fetched', () => {
    const imgs = [...document.querySelectorAll('#filmstrip img, #fig4')];
    return imgs.length === 9 && imgs.every(i => i.src.startsWith('blob:')) || imgs.map(i => i.src.slice(0, 5));
  });
  await eventually('the demo\'s frames and Fig. 4 are drawn', () => page.evaluate(() => [...document.querySelectorAll('#filmstrip img, #fig4')]
    .map(i => ({ id: i.id || i.dataset.frame, drawn: i.complete && i.naturalWidth > 0 }))), imgs => imgs.length === 9 && imgs.every(i => i.drawn), { timeout: 60000 });
  await counted(page, '#filmstrip img', 8, 'the demo shows a filmstrip of 8 frames');
  await eventually('the grasp signal is drawn with its threshold', () => page.locator('#grasp-plot [data-hline]').count(), n => n >= 1);
  await counted(page, '#wrist-3d', 1, 'the demo shows the 3D wrist path');
  const turn = (await call('GET', `/v1/demos/${demoId}`)).report.orientation_jitter_deg;
  check((await page.textContent('#orientation-jitter')).includes(`median ${turn.raw.median.toFixed(1)}° raw, ${turn.filtered.median.toFixed(1)}° filtered`),
    'beside Fig. 4 the demo gives the report\'s orientation jitter, raw and filtered');
  const frame = await fetch(`${base}/v1/demos/${demoId}/frames/10?width=200`, { headers: { Authorization: `Bearer ${TOKEN}` } });
  check(frame.headers.get('content-type') === 'image/jpeg' && frame.headers.get('x-landmarks-drawn') === 'true', 'a frame with the hand has its landmarks drawn');
  await shoot(page, 'desktop-demo');

  // The explorer: what is plotted is what the API serves.
  const q = 'start=0.37,-0.34,0.22&goal=0.51,0.11,0.31';
  await goto(page, base, `#/skills/web/from-video/versions/1/explore?${q}`);
  const traj = await call('GET', `/v1/libraries/web/skills/from-video/trajectory?version=1&${q}&dt=0.01&format=json`);
  const plotted = async (id, series) => page.$eval(`#${id} path[data-series="${series}"]`, p => ({ x: JSON.parse(p.dataset.x), y: JSON.parse(p.dataset.y), d: p.getAttribute('d'),
    xr: JSON.parse(p.ownerSVGElement.dataset.xRange), yr: JSON.parse(p.ownerSVGElement.dataset.yRange), box: JSON.parse(p.ownerSVGElement.dataset.box) }));
  // The points a panel draws are the API's, and its first and last are drawn where the axis puts
  // those numbers.
  const drawnAsServed = k => p => {
    const same = p.y.length === traj.t.length && p.y.every((v, i) => v === traj.position[i][k]) && p.x.every((v, i) => v === traj.t[i]);
    const px = v => p.box.left + (v - p.xr[0]) / (p.xr[1] - p.xr[0]) * (p.box.right - p.box.left);
    const py = v => p.box.bottom - (v - p.yr[0]) / (p.yr[1] - p.yr[0]) * (p.box.bottom - p.box.top);
    const first = p.d.match(/^M([-\d.]+),([-\d.]+)/);
    const last = p.d.match(/L([-\d.]+),([-\d.]+)$/);
    const near = (m, x, y) => m && Math.abs(Number(m[1]) - px(x)) < 0.01 && Math.abs(Number(m[2]) - py(y)) < 0.01;
    return same && near(first, p.x[0], p.y[0]) && near(last, p.x.at(-1), p.y.at(-1));
  };
  for (const [id, k] of [['plot-x', 0], ['plot-y', 1], ['plot-z', 2]])
    await eventually(p => `${id}: the plotted points are the API's (${p?.y?.length} of ${traj.t.length})`, () => plotted(id, 'generated'), drawnAsServed(k));
  await eventually('plot-gripper: the plotted gripper is the API\'s', () => plotted('plot-gripper', 'generated'),
    grip => grip.y.length === traj.gripper.length && grip.y.every((v, i) => v === traj.gripper[i]));
  await counted(page, '#fig5 path[data-series="demonstration"]', 7, 'every Fig. 5 panel has the demonstration beside the trajectory');
  // Beside Fig. 5 the orientation as rotation vectors from the start: the served quaternions', and
  // the demonstration's; the Euler curves of one orientation end on one branch, not 2 pi apart.
  const turns = rotationVectorSeries(traj.orientation);
  for (const [k, axis] of ['x', 'y', 'z'].entries())
    await eventually(`plot-rotvec-${axis}: the rotation vectors of the API's quaternions`, () => plotted(`plot-rotvec-${axis}`, 'generated'),
      p => p.y.length === turns.length && p.y.every((v, i) => Math.abs(v - turns[i][k]) < 1e-12) && p.y[0] === 0);
  await counted(page, '#rotation-vector path[data-series="demonstration"]', 3, 'every rotation-vector panel has the demonstration');
  // The synthesized hand points within a few degrees of straight down in the middle: the page says
  // when, from the served quaternions.
  const near = nearLockSpans(traj.t, eulerSeriesZYX(traj.orientation), 5 * Math.PI / 180);
  if (check(near.length > 0, 'the served pitch comes within 5° of 90° (else the note is not shown)'))
    await eventually(s => `the explorer says where the pitch nears 90° (${s})`, () => page.textContent('#gimbal-note'),
      s => s.startsWith(`From ${near[0][0].toFixed(2)} to ${near[0][1].toFixed(2)} s`) && s.includes('within 5° of ±90°') && s.includes('rotation vector'));
  for (const id of ['plot-yaw', 'plot-roll']) {
    const [g, d] = [await plotted(id, 'generated'), await plotted(id, 'demonstration')];
    check(Math.abs(g.y.at(-1) - d.y.at(-1)) < Math.PI, `${id}: the generated ends on the demonstration's branch (${g.y.at(-1).toFixed(2)}, ${d.y.at(-1).toFixed(2)})`);
  }
  await eventually('the explorer gives the curl command of what it shows', () => page.locator('pre.code').first().textContent(),
    curl => curl.includes(`/v1/libraries/web/skills/from-video/trajectory?version=1&start=0.37%2C-0.34%2C0.22`));
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download-csv')]);
  const csvText = fs.readFileSync(await download.path(), 'utf8');
  check(csvText.split('\n').filter(Boolean).length === traj.t.length + 1, 'the CSV download has every sample');
  await shoot(page, 'desktop-explore');
  // The robot's limits on the plots: the tool's speed against the served limit, every limit's
  // peak in the table; the raw DMP asked for too fast (limits=none) drawn past the limit, marked.
  const robot = await call('GET', '/v1/robot');
  const speed = await page.$eval('#plot-speed line[data-hline]', l => l.dataset.hline);
  check(speed === `limit ${robot.cartesian.translation.velocity} m/s`, `the tool speed's plot draws the robot's limit (${speed})`);
  check(await page.locator('#limits-table tbody tr').count() === Object.keys(traj.feasibility.peaks).length &&
        !(await page.locator('#limits-table strong.error').count()), 'the limits table lists every limit, none past');
  await goto(page, base, `#/skills/web/from-video/versions/1/explore?${q}&duration=0.6&limits=none`);
  await page.waitForSelector('#limits-summary');
  check(await page.locator('#explore-limits path[data-series="past the limit"]').count() > 0 &&
        (await page.locator('#limits-summary').textContent()).includes('limits=none'), 'the raw DMP past a limit is marked where it is');

  // An alias set from the skill page.
  await goto(page, base, '#/skills/perf/many');
  await counted(page, '#versions-table tbody tr', 100, 'the skill page lists 100 versions');
  await page.fill('#alias-name', 'candidate');
  await page.selectOption('#alias-version', '42');
  await page.click('#alias-form button[type=submit]');
  await page.waitForSelector('#alias-table >> text=candidate');
  check((await call('GET', '/v1/libraries/perf/skills/many/aliases/candidate')).version === 42, 'the alias set on the page is the API\'s');
  await page.check('#versions-table tbody tr:nth-child(1) input[type=checkbox]');
  await page.check('#versions-table tbody tr:nth-child(2) input[type=checkbox]');
  await navigate(page, () => page.click('#compare-link'));
  await atReady(page, 'ready after the compare link means the comparison is drawn', () => document.querySelectorAll('table.compare').length === 3);
  await eventually('the compare link opens the two versions chosen', () => page.evaluate(() => location.hash), h => h === '#/skills/perf/many/compare/99/100');
  await counted(page, 'table.compare', 3, 'two versions compared side by side');
  await shoot(page, 'desktop-skill-compare');

  // A wrong token: the 401 is met with the token dialog, not a broken page.
  await goto(page, base, '#/skills/perf/many');
  await page.evaluate(() => sessionStorage.setItem('mimic.token', 'wrong-token'));
  allowed.push('401', 'status of 401');
  await page.fill('#alias-name', 'refused');
  await page.click('#alias-form button[type=submit]');
  await page.waitForSelector('#token-dialog[open]');
  await eventually('a 401 opens the token dialog saying why', () => page.textContent('#token-reason'), t => t.includes('refused this token'));
  await shoot(page, 'desktop-401');
  await page.fill('#token-input', TOKEN);
  await navigate(page, () => page.click('#token-dialog button[value=save]'));
  allowed.splice(0);

  // Several demonstrations of one task (issue 36), and obstacles in the explorer (issue 37).
  const helpers = { page, base, call, work, args, check, eventually, counted, goto, navigate, shoot, allowed, waitJob };
  const several = await severalDemos(helpers);
  const scene = await obstacles(helpers, (await call('GET', '/v1/libraries/perf/skills/many/versions/1')).demo);

  // The API page: every operation of the served document.
  const openapi = await call('GET', '/v1/openapi.json');
  const operations = Object.values(openapi.paths).flatMap(item => Object.keys(item).filter(m => ['get', 'put', 'post', 'delete', 'patch'].includes(m))).length;
  await goto(page, base, '#/api');
  await counted(page, '.operation', operations, `the API page shows all ${operations} operations`);

  // Every page at both sizes: no errors, nothing wider than the window.
  const pages = { library: '#/', skill: '#/skills/perf/many', version: '#/skills/perf/many/versions/7', demos: '#/demos',
    demo: `#/demos/${demoId}`, upload: '#/upload', explore: `#/skills/web/from-video/versions/1/explore?${q}`, api: '#/api',
    'version-several': several.several, 'explore-band': several.band, 'explore-obstacles': scene.obstacles };
  for (const [w, hgt, label] of [[1280, 800, 'desktop'], [390, 844, 'phone']]) {
    await page.setViewportSize({ width: w, height: hgt });
    for (const [name, hash] of Object.entries(pages)) {
      await goto(page, base, hash);
      await atReady(page, `${label} ${name}: ready means this page is drawn`, () => {
        const h1 = document.querySelector('#view > section h1');
        return Boolean(h1) && document.title === `${h1.textContent} · Mimic` || document.getElementById('view').textContent.slice(0, 80);
      });
      // A lazy image (the filmstrip's) loads once a person scrolls to it: each poll scrolls to the
      // first one still pending, as they would; then back to the top for the screenshot.
      await eventually(`${label} ${name}: every image drawn`, () => page.evaluate(() => {
        const pending = [...document.images].filter(i => !i.complete);
        pending[0]?.scrollIntoView();
        return pending.map(i => i.alt);
      }), pending => pending.length === 0);
      await page.evaluate(() => window.scrollTo(0, 0));
      await eventually(wide => `${label} ${name}: fits the window (${wide} px over; ${label}-${name}.png)`,
        () => page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth), wide => wide <= 1);
      // No value shown as JavaScript's placeholders for a missing one.
      await eventually(`${label} ${name}: no 'null', 'undefined' or '[object Object]' shown`, () => page.evaluate(() => {
        const walker = document.createTreeWalker(document.querySelector('main'), NodeFilter.SHOW_TEXT);
        const found = [];
        for (let n = walker.nextNode(); n; n = walker.nextNode())
          if (/^(null|undefined|NaN)$|\[object Object\]/.test(n.textContent.trim())) found.push(n.textContent.trim());
        return found;
      }), junk => junk.length === 0);
      await shoot(page, `${label}-${name}`);
    }
  }
  check(problems.length === 0, `no console errors or failed requests${problems.length ? ':\n  ' + problems.join('\n  ') : ''}`);
  await context.close();
}

// Load time of each page with 100 versions: a fresh tab to the view drawn (median of 5).
async function bench(browser, base) {
  const pages = { library: '#/', skill: '#/skills/perf/many', version: '#/skills/perf/many/versions/50',
    compare: '#/skills/perf/many/compare/1/100', explore: '#/skills/perf/many/versions/50/explore', demos: '#/demos', api: '#/api' };
  for (const [name, hash] of Object.entries(pages)) {
    const times = [];
    for (let i = 0; i < 6; ++i) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
      await context.addInitScript(t => sessionStorage.setItem('mimic.token', t), TOKEN);
      const page = await context.newPage();
      await page.goto(`${base}/${hash}`);
      await ready(page);  // a fresh tab: its first render
      if (i > 0) times.push(await page.evaluate(() => window.mimicReadyAt));  // the first warms the server
      await context.close();
    }
    times.sort((a, b) => a - b);
    console.log(`${name.padEnd(8)} median ${times[2].toFixed(0)} ms, max ${times.at(-1).toFixed(0)} ms (navigation start to view drawn)`);
  }
}

main().then(() => {
  if (!args.bench) console.log(failures ? `${failures} checks failed` : 'all checks passed');
  process.exit(failures ? 1 : 0);
}, err => { console.error(err); process.exit(1); });
