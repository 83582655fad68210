// The web page in a real browser (Debian's chromium, headless, driven by playwright-core) against
// a real tunnelsight-server on loopback with a database the built CLI imported from
// samples/memorial-615b: the page lists the experiment, plays, draws a route and shows the same
// FED and times as `tunnelsight dose` for that route, sweeps, answers a sight line and a sensor
// series, follows a shared session; and a --require-read-token server refuses the page without the
// token and serves it with one. Screenshots of each view go to OUT/ (and with --docs DIR there).
// It prints the timings measured in the browser (docs/web.md); none of them decides the outcome.
//
// Usage: node tests/browser/run.mjs --bin BUILD_DIR --out OUT_DIR [--docs DIR]
// Fails (exit 1, one line saying what is missing) without chromium, node's packages or the binaries.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, writeFileSync, chmodSync, copyFileSync, rmSync, readFileSync } from 'node:fs';
import { createServer, request } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const web = join(repo, 'web');
const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const bin = resolve(arg('--bin', join(repo, 'build', 'ci')));
const out = resolve(arg('--out', join(bin, 'tests', 'browser', 'out')));
const docs = arg('--docs', '');
const chromiumPath = process.env.TS_CHROMIUM || '/usr/bin/chromium';
const serverBin = join(bin, 'server', 'tunnelsight-server');
const cliBin = join(bin, 'server', 'cli', 'tunnelsight');
const EXPERIMENT = 'memorial-615b';
const started = Date.now();
const children = [];
let failures = 0;

function fail(message) {
  console.error(`browser test: FAILED: ${message}`);
  process.exitCode = 1;
  cleanup();
  process.exit(1);
}

function check(ok, what) {
  if (ok) console.log(`  ok   ${what}`);
  else {
    console.log(`  FAIL ${what}`);
    failures++;
  }
}

const tempDirs = [];

function cleanup() {
  for (const c of children) if (c.exitCode === null) c.kill('SIGTERM');
  for (const d of tempDirs.splice(0)) rmSync(d, { recursive: true, force: true });
}

for (const [path, what] of [
  [chromiumPath, 'chromium (apt-get install chromium: deploy/packages.txt)'],
  [join(web, 'node_modules', 'playwright-core'), "web/node_modules (run `npm ci` in web/, or build the ts_web target)"],
  [serverBin, 'the built tunnelsight-server'],
  [cliBin, 'the built tunnelsight CLI'],
]) {
  if (!existsSync(path)) fail(`${what} not found at ${path}`);
}
const { chromium } = await import(join(web, 'node_modules', 'playwright-core', 'index.mjs'));

mkdirSync(out, { recursive: true });
const work = mkdtempSync(join(tmpdir(), 'ts-browser-'));
tempDirs.push(work);
const dist = join(out, 'dist');

// The page, built from web/src as `npm run build` builds it (nothing downloaded).
const build = spawnSync(process.execPath, [join(web, 'build.mjs'), '--outdir', dist], { encoding: 'utf8' });
if (build.status !== 0) fail(`the page did not build: ${build.stderr || build.stdout}`);

const db = join(work, 'ts.db');
// memorial-615b (a keyframe every 30 s) and the small FDS case of the import tests (one a
// second: 16 keyframes a second at 16x, for the playback figure).
const fdsCase = join(repo, 'tests', 'data', 'import', 'fds-model-tunnel');
for (const args of [
  ['import', join(repo, 'samples', EXPERIMENT)],
  ['import', '--fds', join(fdsCase, 'model_tunnel.fds'), join(fdsCase, 'model_tunnel_devc.csv')],
]) {
  const imported = spawnSync(cliBin, ['--db', db, ...args], { encoding: 'utf8' });
  if (imported.status !== 0) fail(`tunnelsight ${args.join(' ')}: ${imported.stderr}`);
}
const DENSE = 'model_tunnel';

function freePort() {
  return new Promise((res) => {
    const s = createServer().listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => res(port));
    });
  });
}

/** Starts the server; resolves {tcp, http, log} once it prints where it listens. */
async function startServer(extra) {
  const httpPort = await freePort();
  const child = spawn(serverBin, ['--db', db, '--listen', '127.0.0.1:0', '--http', `127.0.0.1:${httpPort}`, '--web-root', dist, ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
  children.push(child);
  let log = '';
  const tcp = await new Promise((res, rej) => {
    const timer = setTimeout(() => rej(new Error(`the server printed no "listening on": ${log}`)), 10000);
    const onData = (d) => {
      log += d;
      const m = /listening on 127\.0\.0\.1:(\d+)/.exec(log);
      if (m) {
        clearTimeout(timer);
        res(Number(m[1]));
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('exit', (code, signal) => rej(new Error(`the server exited (${signal || `status ${code}`}) before listening: ${log}`)));
  }).catch((e) => fail(e.message));
  child.removeAllListeners('exit');
  return { child, tcp, httpPort, log: () => log };
}

/** Stops a server and waits for it: the next one serves the same database. */
function stopServer(server) {
  if (server.child.exitCode !== null) return Promise.resolve();
  return new Promise((res) => {
    server.child.once('exit', res);
    server.child.kill('SIGTERM');
  });
}

/** Whether 127.0.0.1:port answers a WebSocket upgrade at /ws (101), within `ms`. */
async function speaksWebSocket(port, ms) {
  const deadline = Date.now() + ms;
  while (Date.now() < deadline) {
    const ok = await new Promise((res) => {
      const req = request({ host: '127.0.0.1', port, path: '/ws', headers: { Connection: 'Upgrade', Upgrade: 'websocket', 'Sec-WebSocket-Version': '13', 'Sec-WebSocket-Key': 'dGhlIHNhbXBsZSBub25jZQ==' } });
      req.on('upgrade', (resp, socket) => {
        socket.destroy();
        res(resp.statusCode === 101);
      });
      req.on('response', () => res(false));
      req.on('error', () => res(false));
      req.setTimeout(500, () => (req.destroy(), res(false)));
      req.end();
    });
    if (ok) return true;
    await new Promise((r) => setTimeout(r, 100));
  }
  return false;
}

/** The page's address on this server's --http, once it answers WebSocket /ws. */
async function pageUrl(server) {
  if (!(await speaksWebSocket(server.httpPort, 5000))) fail(`the server does not answer a WebSocket upgrade at /ws on --http 127.0.0.1:${server.httpPort}: ${server.log()}`);
  return `http://127.0.0.1:${server.httpPort}/`;
}

function cli(server, args, token) {
  const r = spawnSync(cliBin, ['--server', `127.0.0.1:${server.tcp}`, ...(token ? ['--token', token] : []), ...args], { encoding: 'utf8' });
  if (r.status !== 0) fail(`tunnelsight ${args.join(' ')}: ${r.stderr}`);
  return r.stdout;
}

const userData = mkdtempSync(join(tmpdir(), 'ts-chromium-'));
tempDirs.push(userData);
const context = await chromium.launchPersistentContext(userData, {
  executablePath: chromiumPath,
  headless: true,
  acceptDownloads: true,
  viewport: { width: 1400, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
}).catch((e) => fail(`chromium did not start: ${e.message}`));
context.setDefaultTimeout(10000);
// A hang fails the test with what it was doing rather than running into ctest's timeout.
setTimeout(() => fail('the test ran past 100 s'), 100000).unref();
const consoleErrors = [];
context.on('page', (p) => p.on('pageerror', (e) => consoleErrors.push(String(e))));

/** Page-side times from navigation start (performance marks the page sets), ms. */
function pageMarks(page) {
  return page.evaluate(() => {
    const at = (name) => (performance.getEntriesByName(name)[0] || { startTime: NaN }).startTime;
    return { firstPaintMs: at('first-contentful-paint'), scriptMs: at('ts-script'), helloMs: at('ts-hello'), listedPageMs: at('ts-listed'), metadataMs: at('ts-metadata'), scenesOpenMs: at('ts-scenes-open'), heatMapsPageMs: at('ts-heat-maps') };
  });
}

/** Moves the page's seek bar to `s` seconds after ignition, as a drag does. */
function seekTo(page, s) {
  return page.locator('#seek').evaluate((e, v) => {
    e.value = String(v);
    e.dispatchEvent(new Event('input'));
  }, s);
}

/** Passes when `condition` (a waitForFunction promise) comes true in time. */
function checkSoon(condition, what) {
  return condition.then(
    () => check(true, what),
    () => check(false, what),
  );
}

async function shot(page, selector, name) {
  const path = join(out, name);
  await page.locator(selector).screenshot({ path });
  if (docs) {
    mkdirSync(docs, { recursive: true });
    copyFileSync(path, join(docs, name));
  }
}

const figures = {};
try {
  // ---- An open server: the whole page.
  const server = await startServer([]);
  const url = await pageUrl(server);
  console.log(`browser test: page ${url} (tunnelsight-server --http, WebSocket /ws)`);
  const page = await context.newPage();
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  const t0 = Date.now();
  await page.goto(url);
  await page.locator(`#experiments tr[data-name="${EXPERIMENT}"]`).waitFor({ timeout: 10000 });
  figures.listedMs = Date.now() - t0;
  // The server's first use of an experiment (its field model, the first frames) may be slow on a
  // loaded machine: this wait is an upper bound, not a figure.
  await page.waitForFunction(() => window.tsPage.metrics.framesDrawn >= 2, null, { timeout: 30000 });
  figures.heatMapMs = Date.now() - t0;
  Object.assign(figures, await pageMarks(page));
  check(await page.locator('#meta-title').textContent().then((t) => t.startsWith(EXPERIMENT)), 'the experiment is listed and its metadata shown');
  check((await page.locator('#metadata').textContent()).includes('853.4 m long'), 'the tunnel is described with units');
  await shot(page, '#experiments-panel', 'experiments.png');
  await shot(page, '#metadata-panel', 'metadata.png');

  // Playback on the server's clock: seek, play at 16x, the heat maps follow.
  await seekTo(page, 500);
  await page.waitForFunction(() => Math.abs(Number(document.getElementById('clock').dataset.t) - 500) < 0.01, null, { timeout: 5000 });
  await page.selectOption('#speed', '16');
  await page.waitForFunction(() => window.tsPage.scenes.state.speed === 16);
  const before = await page.evaluate(() => ({ ...window.tsPage.metrics }));
  await page.click('#play');
  const playT0 = Date.now();
  await page.waitForTimeout(4000);
  await page.click('#play');
  const playS = (Date.now() - playT0) / 1000;
  const after = await page.evaluate(() => ({ ...window.tsPage.metrics, t: Number(document.getElementById('clock').dataset.t) }));
  check(after.t > 540, `playback moved the playhead (500 s -> ${after.t.toFixed(1)} s after ignition at 16x)`);
  figures.playback = { seconds: playS, passed: after.passed - before.passed, onTime: after.drawnOnTime - before.drawnOnTime, dropped: after.dropped - before.dropped, drawn: after.framesDrawn - before.framesDrawn, minLeadMs: after.minLeadMs, maxDrawMs: after.maxDrawMs };
  check(figures.playback.passed >= 1, 'keyframes were passed and drawn while playing');
  await seekTo(page, 600);
  await page.waitForFunction(() => Math.abs(Number(document.getElementById('clock').dataset.t) - 600) < 0.01 && window.tsPage.drawn.plan !== '');

  // A route on the plan: two clicks, then the dose, compared with the CLI's for the same route.
  const clickAt = async (sel, view, x, v) => {
    const [px, py] = await page.evaluate(([k, a, b]) => window.tsPage[k].toPx(a, b), [view, x, v]);
    await page.locator(sel).click({ position: { x: px, y: py } });
  };
  await clickAt('#plan', 'plan', 640, 0);
  await clickAt('#plan', 'plan', 850, 0);
  await page.fill('#walk-speed', '0.8');
  await page.fill('#walk-start', '600');
  await page.click('#dose-go');
  await page.locator('#dose-summary[data-done="1"]').waitFor({ timeout: 10000 });
  const doseRuns = [];
  for (let i = 2; i <= 4; i++) {
    await page.click('#dose-go');
    await page.locator(`#dose-summary[data-done="${i}"]`).waitFor({ timeout: 10000 });
  }
  doseRuns.push(...(await page.evaluate(() => window.tsPage.route.metrics.doseMs)));
  figures.doseMs = doseRuns;
  const waypoints = await page.evaluate(() => window.tsPage.route.waypoints);
  const ignition = await page.evaluate(() => window.tsPage.meta.ignition_s);
  const routeFile = join(work, 'route.csv');
  writeFileSync(routeFile, `x_m,y_m,z_m\n${waypoints.map((w) => `${w.x},${w.y},${w.z}`).join('\n')}\n`);
  const doseText = cli(server, ['dose', EXPERIMENT, '--route', routeFile, '--speed', '0.8', '--start', String(ignition + 600)]);
  const m = /FED ([\d.]+) \(gas ([\d.]+), co2 ([\d.]+), heat ([\d.]+)\), governed by (\w+)/.exec(doseText);
  const cross = (level) => new RegExp(`FED ${level}: t = ([\\d.]+) s at \\(([-\\d.]+), ([-\\d.]+), ([-\\d.]+)\\)`).exec(doseText);
  const cell = (id) => page.locator(`#dose-summary [data-id="${id}"]`).textContent();
  if (!m) fail(`unexpected dose output: ${doseText}`);
  check((await cell('fed')) === m[1], `FED on the page ${await cell('fed')} = the CLI's ${m[1]}`);
  check((await cell('fed-gas')) === m[2] && (await cell('fed-co2')) === m[3] && (await cell('fed-heat')) === m[4], `gas, CO2, heat parts equal the CLI's (${m[2]}, ${m[3]}, ${m[4]})`);
  check((await cell('governing')) === m[5], `governing part: ${m[5]}`);
  for (const [level, id] of [['0.3', 'fed-0.3'], ['1.0', 'fed-1']]) {
    const c = cross(level);
    const text = await cell(id);
    if (!c) {
      check(text === 'not reached' && doseText.includes(`FED ${level}: not reached`), `FED ${level} not reached on either`);
      continue;
    }
    const pm = /^([\d.]+) s after ignition at \(([-\d.]+), ([-\d.]+), ([-\d.]+)\) m$/.exec(text);
    const pageT = pm ? (Number(pm[1]) + ignition).toFixed(1) : '';
    check(pm && pageT === c[1] && pm[2] === c[2] && pm[3] === c[3] && pm[4] === c[4], `FED ${level}: page "${text}" = CLI t = ${c[1]} s at (${c[2]}, ${c[3]}, ${c[4]})`);
  }
  await shot(page, '#sections-panel', 'sections.png');

  // Exports of the dose: the CSV has every sub-step; the PNG is an image.
  const [csvDownload] = await Promise.all([page.waitForEvent('download'), page.click('#dose-csv')]);
  const csvPath = join(out, 'dose.csv');
  await csvDownload.saveAs(csvPath);
  const csv = readFileSync(csvPath, 'utf8').trim().split('\n');
  const steps = await page.evaluate(() => window.tsPage.route.dose.steps.length);
  check(csv[0].startsWith('t_s,t_since_ignition_s,x_m') && csv.length === steps + 1, `dose CSV: header and ${steps} sub-steps`);
  const [pngDownload] = await Promise.all([page.waitForEvent('download'), page.click('#dose-png')]);
  const pngPath = join(out, 'dose-export.png');
  await pngDownload.saveAs(pngPath);
  check(readFileSync(pngPath).subarray(1, 4).toString() === 'PNG', 'dose PNG export is a PNG');

  // The departure sweep, compared with the CLI's latest safe departure.
  await page.fill('#sweep-from', '0');
  await page.fill('#sweep-to', '600');
  await page.fill('#sweep-every', '60');
  await page.click('#sweep-go');
  await page.locator('#sweep-summary [data-id="latest-safe"]').waitFor({ timeout: 10000 });
  const sweepText = cli(server, ['sweep', EXPERIMENT, '--route', routeFile, '--speed', '0.8', '--from', String(ignition), '--to', String(ignition + 600), '--every', '60']);
  const safe = /latest safe departure t = ([\d.]+) s/.exec(sweepText);
  const pageSafe = await page.locator('#sweep-summary [data-id="latest-safe"]').textContent();
  if (safe) check(pageSafe === `${(Number(safe[1]) - ignition).toFixed(1)} s after ignition`, `latest safe departure: page "${pageSafe}", CLI t = ${safe[1]} s`);
  else check(pageSafe.startsWith('none') && /no safe departure|reaches FED 0.3/i.test(sweepText), `no safe departure on either ("${pageSafe}")`);
  const [sweepCsv] = await Promise.all([page.waitForEvent('download'), page.click('#sweep-csv')]);
  await sweepCsv.saveAs(join(out, 'sweep.csv'));
  const sweepRows = readFileSync(join(out, 'sweep.csv'), 'utf8').trim().split('\n');
  check(sweepRows[0].startsWith('start_s,start_since_ignition_s,t_fed_0_3_s') && sweepRows.length === 12, `sweep CSV: header and ${sweepRows.length - 1} departures (0 .. 600 s every 60 s)`);
  await shot(page, '#route-panel', 'route.png');

  // A sight line from a point on the side view, and the CLI's answer for the same question.
  await page.selectOption('#sight-dir', '1,0,0');
  await clickAt('#side', 'side', 585, 1.8);
  await page.locator('#visibility [data-id="sight-distance"]').waitFor({ timeout: 10000 });
  const sight = await page.evaluate(() => window.tsPage.sight);
  const visText = cli(server, ['visibility', EXPERIMENT, '--t', String(sight.t), '--from', `${sight.from.x},${sight.from.y},${sight.from.z}`, '--dir', '1,0,0', '--json']);
  const vis = JSON.parse(visText);
  check(Math.abs(vis.distance_m - sight.reply.distance_m) < 1e-9 && vis.reason === sight.reply.reason, `sight distance ${sight.reply.distance_m.toFixed(1)} m (${sight.reply.reason}) = the CLI's`);

  // A sensor's series from a click on its mark.
  const sensor = await page.evaluate(() => window.tsPage.side.sensorMarks.find((s) => s.sensor.id === 'TC_207_D'));
  await page.locator('#side').click({ position: { x: sensor.px, y: sensor.py } });
  await page.locator('#sensor-summary [data-id="sensor-id"]').waitFor({ timeout: 10000 });
  check((await page.locator('#sensor-summary [data-id="sensor-id"]').textContent()).startsWith('TC_207_D'), 'a click on a sensor mark plots its series');
  await shot(page, '#sensor-panel', 'sensor.png');
  await shot(page, '#sections-panel', 'sections-sight.png');

  // Another field: the scenes are updated and redrawn with its scale and unit.
  await page.selectOption('#field', 'visibility');
  await checkSoon(
    page.waitForFunction(() => /^Visibility \(m\)/.test(window.tsPage.plan.title) && /^Visibility \(m\)/.test(window.tsPage.side.title), null, { timeout: 10000 }),
    'a change of field redraws both sections in its unit (visibility, m)',
  );
  await shot(page, '#sections-panel', 'sections-visibility.png');

  // A second page follows the first one's session: the lead's seek moves it.
  const session = await page.evaluate(() => window.tsPage.scenes.session);
  const follower = await context.newPage();
  await follower.goto(url);
  await follower.locator(`#experiments tr[data-name="${EXPERIMENT}"]`).waitFor({ timeout: 10000 });
  await follower.waitForFunction(() => window.tsPage.metrics.framesDrawn >= 2, null, { timeout: 10000 });
  figures.second = await pageMarks(follower);
  figures.earlyKeyframes = await page.evaluate(() => window.tsPage.scenes.earlyKeyframes || 0);
  await follower.fill('#join-name', session);
  await follower.click('#join');
  await follower.waitForFunction((s) => window.tsPage.scenes.session === s && !window.tsPage.scenes.leading, session, { timeout: 5000 });
  await seekTo(page, 900);
  await checkSoon(
    follower.waitForFunction(() => Math.abs(Number(document.getElementById('clock').dataset.t) - 900) < 0.01, null, { timeout: 5000 }),
    "a follower page moves with the lead's seek (900 s)",
  );
  check(await follower.locator('#play').isDisabled(), 'the follower\'s playback controls are disabled');
  await follower.click('#own');
  await checkSoon(
    follower.waitForFunction((s) => window.tsPage.scenes.leading && window.tsPage.scenes.session !== s && !document.getElementById('play').disabled, session, { timeout: 10000 }),
    'the follower leaves and leads a session of its own again',
  );
  await follower.close();

  // Playback where keyframes are dense: one a second, played at 16x for 3 s.
  await page.locator(`#experiments tr[data-name="${DENSE}"]`).click();
  await page.waitForFunction((n) => window.tsPage.meta.name === n && window.tsPage.drawn.plan !== '' && window.tsPage.drawn.side !== '', DENSE, { timeout: 10000 });
  await page.selectOption('#speed', '16');
  await page.waitForFunction(() => window.tsPage.scenes.state.speed === 16);
  const denseBefore = await page.evaluate(() => {
    Object.assign(window.tsPage.metrics, { minLeadMs: Infinity, maxDrawMs: 0 });
    return { ...window.tsPage.metrics };
  });
  await page.click('#play');
  const denseT0 = Date.now();
  await page.waitForTimeout(3000);
  await page.click('#play');
  const denseAfter = await page.evaluate(() => ({ ...window.tsPage.metrics, t: Number(document.getElementById('clock').dataset.t) }));
  figures.dense = { seconds: (Date.now() - denseT0) / 1000, t: denseAfter.t, passed: denseAfter.passed - denseBefore.passed, onTime: denseAfter.drawnOnTime - denseBefore.drawnOnTime, dropped: denseAfter.dropped - denseBefore.dropped, drawn: denseAfter.framesDrawn - denseBefore.framesDrawn, minLeadMs: denseAfter.minLeadMs, maxDrawMs: denseAfter.maxDrawMs };
  check(figures.dense.passed >= 1, `the FDS case (10 m long, a keyframe a second) plays too (to ${denseAfter.t.toFixed(1)} s after ignition)`);
  await page.close();
  await stopServer(server);

  // ---- A token-protected server: refused without the read token, served with it.
  const token = 'browser-test-read-token-0123456789';
  const tokens = join(work, 'tokens');
  writeFileSync(tokens, `${token} read\n`);
  chmodSync(tokens, 0o600);
  const locked = await startServer(['--tokens', tokens, '--require-read-token']);
  const lockedUrl = await pageUrl(locked);
  const p2 = await context.newPage();
  await p2.goto(lockedUrl);
  await p2.waitForFunction(() => /read token/.test(document.getElementById('error').textContent), null, { timeout: 10000 });
  check((await p2.locator('#experiments tbody tr').count()) === 0, 'without a token: "needs a read token", no experiment listed');
  await shot(p2, 'body', 'token-needed.png');
  await p2.fill('#token', 'not-the-token-but-long-enough');
  await p2.click('#connect');
  await checkSoon(p2.waitForFunction(() => /not valid/.test(document.getElementById('error').textContent), null, { timeout: 10000 }), 'a wrong token: "the token is not valid on this server"');
  await p2.fill('#token', token);
  await p2.click('#connect');
  await checkSoon(p2.locator(`#experiments tr[data-name="${EXPERIMENT}"]`).waitFor({ timeout: 10000 }), 'with the read token the experiment is listed');
  await p2.close();
} catch (e) {
  console.log(`  FAIL ${e.stack || e}`);
  for (const p of context.pages()) {
    const state = await p
      .evaluate(() => {
        const t = window.tsPage;
        const scenes = t.scenes ? Object.values(t.scenes.byKind).map((s) => ({ kind: s.kind, id: s.id, version: s.version, times: s.times.length, cached: [...s.frames.keys()] })) : [];
        return JSON.stringify({ error: document.getElementById('error').textContent, status: document.getElementById('conn-status').textContent, experiment: t.meta && t.meta.name, session: t.scenes && t.scenes.session, clock: t.scenes && t.scenes.state, scenes, marks: performance.getEntriesByType('mark').map((m) => `${m.name}@${m.startTime.toFixed(0)}`) });
      })
      .catch(() => '?');
    console.log(`  page ${p.url()}: ${state}`);
  }
  failures++;
} finally {
  await context.close().catch(() => {});
  cleanup();
}

check(consoleErrors.length === 0, `no script errors on the page${consoleErrors.length ? `: ${consoleErrors.join('; ')}` : ''}`);
const p = figures.playback || {};
const ms = (v) => (Number.isFinite(v) ? v.toFixed(0) : '?');
console.log(`browser figures: after navigation (loopback): first contentful paint ${ms(figures.firstPaintMs)} ms, script running ${ms(figures.scriptMs)} ms, hello answered ${ms(figures.helloMs)} ms, experiments listed ${ms(figures.listedPageMs)} ms, metadata shown ${ms(figures.metadataMs)} ms, session joined and scenes open ${ms(figures.scenesOpenMs)} ms, both heat maps drawn ${ms(figures.heatMapsPageMs)} ms (seen by the test: listed ${figures.listedMs} ms, heat maps ${figures.heatMapMs} ms)`);
if (figures.second) console.log(`browser figures: a second page, the experiment already in use: first contentful paint ${ms(figures.second.firstPaintMs)} ms, listed ${ms(figures.second.listedPageMs)} ms, both heat maps drawn ${ms(figures.second.heatMapsPageMs)} ms`);
if (figures.earlyKeyframes) console.log(`browser figures: keyframes that came before their scene's OpenSceneReply (kept, then used): ${figures.earlyKeyframes}`);
if (figures.doseMs) console.log(`browser figures: route dose answered and drawn ${figures.doseMs.map((v) => v.toFixed(0)).join(', ')} ms (4 runs)`);
console.log(`browser figures: playing at 16x for ${p.seconds?.toFixed(1)} s: ${p.passed} keyframes passed, ${p.onTime} drawn when reached, ${p.dropped} dropped (not there in time, or jumped over), ${p.drawn} section redraws; each keyframe there at least ${ms(p.minLeadMs)} ms before the playhead reached it; the slowest redraw of a section took ${p.maxDrawMs?.toFixed(1)} ms`);
const d = figures.dense || {};
console.log(`browser figures: ${DENSE} (a keyframe a second) at 16x for ${d.seconds?.toFixed(1)} s: ${d.passed} keyframes passed (${(d.passed / d.seconds).toFixed(1)} a second), ${d.onTime} drawn when reached, ${d.dropped} dropped (not there in time, or jumped over), ${d.drawn} section redraws; each keyframe there at least ${ms(d.minLeadMs)} ms before the playhead; slowest redraw ${d.maxDrawMs?.toFixed(1)} ms`);
console.log(`browser test: ${failures === 0 ? 'passed' : `${failures} check(s) FAILED`} in ${((Date.now() - started) / 1000).toFixed(1)} s`);
process.exit(failures === 0 ? 0 : 1);
