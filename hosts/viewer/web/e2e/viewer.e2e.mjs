// The viewer's end-to-end test: Debian's Chromium (never a downloaded browser), driven by
// playwright-core, opens `tplan view` on a recorded run and on a benchmark, and the
// `tplan export-html` pages offline; it checks what renders and saves screenshots.
//   node viewer.e2e.mjs --tplan BIN --run DIR --bench DIR --run-html FILE --bench-html FILE
//                       --artifacts DIR [--chromium /usr/bin/chromium]
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdirSync, readFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const args = Object.fromEntries(
  process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []),
);
for (const k of ['tplan', 'run', 'bench', 'run-html', 'bench-html', 'artifacts'])
  if (!args[k]) throw new Error(`missing --${k}`);
mkdirSync(args.artifacts, { recursive: true });
const shot = (page, name) => page.screenshot({ path: join(args.artifacts, `${name}.png`), fullPage: true });

// `tplan view DIR --port 0`, resolved with the URL it prints.
function startView(dir) {
  return new Promise((resolve, reject) => {
    const proc = spawn(args.tplan, ['view', dir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve({ proc, url: m[0] });
    });
    proc.stderr.on('data', (d) => (err += d));
    proc.on('exit', (code) => reject(new Error(`tplan view exited ${code}: ${err}`)));
    setTimeout(() => reject(new Error(`tplan view printed no URL: ${out} ${err}`)), 20000);
  });
}

let browser;
const servers = [];
before(async () => {
  browser = await chromium.launch({
    executablePath: args.chromium ?? '/usr/bin/chromium',
    headless: true,
    // Playwright gives every launch a fresh temporary profile (its --user-data-dir).
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
});
after(async () => {
  await browser?.close();
  for (const s of servers) s.proc.kill('SIGTERM');
});

async function open(url, { offline = false } = {}) {
  const context = await browser.newContext({ viewport: { width: 1600, height: 1000 } });
  const errors = [];
  if (offline) {
    // The exported page must need nothing but itself.
    await context.route('**/*', (route) => (route.request().url().startsWith('file:') ? route.continue() : route.abort()));
    await context.setOffline(true);
  }
  const page = await context.newPage();
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(url);
  await ready(page);
  return { page, context, errors };
}

async function ready(page) {
  await page.waitForFunction(() => window.__tpViewer && window.__tpViewer.ready === true, null, { timeout: 60000 });
  const s = await state(page);
  assert.equal(s.error, undefined, `the page says: ${s.error}`);
  await frames(page);
  return s;
}

const state = (page) => page.evaluate(() => window.__tpViewer);
const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// Distinct colours and the share of pixels that are not the empty background.
async function canvasStats(page, testid) {
  return page.evaluate((id) => {
    const c = document.querySelector(`[data-testid="${id}"]`);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    let painted = 0;
    for (let i = 0; i < d.length; i += 16) {
      const key = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      colours.add(key);
      if (d[i + 3] > 0 && key !== 0xe9ecef && key !== 0xffffff) ++painted;
    }
    return { colours: colours.size, painted: painted / (d.length / 16) };
  }, testid);
}

// Pixels that differ between two moments of the map (something was drawn, moved or hidden),
// compared inside the page: a canvas is megabytes.
async function snapshot(page) {
  await frames(page);
  await page.evaluate(() => {
    const c = document.querySelector('[data-testid="map-canvas"]');
    window.__e2eSnapshot = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  });
}
async function changedSinceSnapshot(page) {
  await frames(page);
  return page.evaluate(() => {
    const c = document.querySelector('[data-testid="map-canvas"]');
    const now = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const was = window.__e2eSnapshot;
    let n = 0;
    for (let i = 0; i < now.length; i += 4)
      if (now[i] !== was[i] || now[i + 1] !== was[i + 1] || now[i + 2] !== was[i + 2]) ++n;
    return n;
  });
}

function csvRows(file) {
  return readFileSync(file, 'utf8').split('\n').filter((l) => l.length > 0).length - 1;
}

async function checkRun(page, dir, name) {
  const s = await state(page);
  const summary = JSON.parse(readFileSync(join(dir, 'summary.json'), 'utf8'));
  const paths = JSON.parse(readFileSync(join(dir, 'view/paths.json'), 'utf8'));
  const manifest = JSON.parse(readFileSync(join(dir, 'view/manifest.json'), 'utf8'));
  assert.equal(s.page, 'run');
  assert.equal(s.outcome, summary.outcome);
  assert.equal(s.trajectorySamples, csvRows(join(dir, 'trajectory.csv')));
  assert.equal(s.plans, paths.plans.length);
  assert.ok(s.plans >= 1, 'at least the seed');
  assert.equal(s.repairs, paths.plans.length - 1);
  for (const l of manifest.layers) assert.ok(s.layers.includes(l.id), `layer ${l.id} offered`);
  for (const id of ['belief/c_total', 'belief/c_soil_ucb', 'belief/slope', 'truth/soil_label', 'truth/true_sinkage', 'prior/elevation', 'belief/occupancy', 'derived/mosaic-prior', 'derived/ucb-mean'])
    assert.ok(s.layers.includes(id), `layer ${id} offered`);
  assert.equal(await page.locator('[data-testid="repair-row"]').count(), paths.plans.length);
  const verdict = await page.locator('[data-testid="verdict"]').innerText();
  assert.ok(verdict.includes(summary.outcome), `verdict shows ${summary.outcome}: ${verdict}`);
  if (summary.failure_where?.detail) assert.ok(verdict.includes(summary.failure_where.detail.slice(0, 20)));
  if (summary.outcome !== 'success') assert.ok(Array.isArray(s.failurePoint), 'where it failed is marked');

  // The map is drawn: a raster with many colours covering most of the canvas.
  const first = await canvasStats(page, 'map-canvas');
  assert.ok(first.colours > 50 && first.painted > 0.3, `map not blank: ${JSON.stringify(first)}`);
  await shot(page, `${name}-c_total`);

  // Every kind of layer renders and gets its legend.
  for (const id of ['truth/elevation', 'truth/soil_label', 'belief/slope', 'belief/occupancy', 'truth/true_sinkage', 'derived/mosaic-prior', 'derived/ucb-mean', 'prior/elevation']) {
    await page.locator(`[data-testid="layer-${id}"]`).check();
    await page.waitForFunction((want) => window.__tpViewer.currentLayer === want, id);
    const st = await canvasStats(page, 'map-canvas');
    assert.ok(st.colours >= 3 && st.painted > 0.3, `${id} not blank: ${JSON.stringify(st)}`);
    if (id === 'truth/soil_label') {
      const legend = manifest.layers.find((l) => l.id === id).legend;
      assert.equal(await page.locator('[data-testid="legend"] .swatch-row').count(), legend.length + 1, 'one swatch per class and unknown');
      await shot(page, `${name}-soil`);
    }
    if (id === 'truth/elevation') await shot(page, `${name}-relief`);
  }

  // The paths are drawn: hiding them changes the picture.
  await snapshot(page);
  for (const k of ['seed', 'repairs', 'committed', 'trajectory']) await page.locator(`[data-testid="toggle-${k}"]`).uncheck();
  const hidden = await changedSinceSnapshot(page);
  assert.ok(hidden > 200, `seed, repairs and trajectory are on the map: ${hidden} px`);
  for (const k of ['seed', 'repairs', 'committed', 'trajectory']) await page.locator(`[data-testid="toggle-${k}"]`).check();

  // Hovering a cell reads its soil, sinkage, slope and cost.
  const box = await page.locator('[data-testid="map-canvas"]').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForFunction(() => window.__tpViewer.loadedLayers >= 10 || false, null, { timeout: 30000 }).catch(() => {});
  await page.mouse.move(box.x + box.width / 2 + 3, box.y + box.height / 2 + 3);
  const readout = await page.locator('[data-testid="cell-readout"]').innerText();
  for (const word of ['soil', 'sinkage', 'slope', 'C_total']) assert.ok(readout.includes(word), `readout has ${word}: ${readout}`);

  // The time slider moves the vehicle; play advances it.
  await snapshot(page);
  const mid = Math.floor(s.trajectorySamples / 2);
  await page.locator('[data-testid="time-slider"]').fill(String(mid));
  await page.waitForFunction((k) => window.__tpViewer.sample === k, mid);
  const label = await page.locator('[data-testid="time-label"]').innerText();
  assert.ok(label.includes(`(${mid + 1}/`), label);
  const moved = await changedSinceSnapshot(page);
  assert.ok(moved > 50, `the vehicle moved on the map: ${moved} px`);
  await shot(page, `${name}-slider`);
  await page.locator('[data-testid="play"]').click();
  await page.waitForFunction((k) => window.__tpViewer.sample > k, mid, { timeout: 10000 });
  await page.locator('[data-testid="play"]').click();

  // Per-tick module timings as a chart.
  assert.ok(s.timingSeries >= 3, `per-tick series: ${s.timingSeries}`);
  const chart = await canvasStats(page, 'timing-chart');
  assert.ok(chart.colours > 3, 'timing chart drawn');

  // A repair picked in the list is highlighted at its time.
  if (paths.plans.length > 1) {
    await page.locator('[data-testid="repair-row"]').nth(1).click();
    const t = (await state(page)).time;
    assert.ok(Math.abs(t - paths.plans[1].t) < 0.05, `slider at the repair: ${t} vs ${paths.plans[1].t}`);
  }
  await shot(page, `${name}-run`);
}

test('tplan view: a recorded run', async () => {
  const server = await startView(args.run);
  servers.push(server);
  const { page, errors } = await open(server.url);
  await checkRun(page, args.run, 'view');
  assert.deepEqual(errors, []);
});

async function checkBench(page, dir, name) {
  const s = await state(page);
  const summary = JSON.parse(readFileSync(join(dir, 'summary.json'), 'utf8'));
  const trials = readFileSync(join(dir, 'trials.csv'), 'utf8').split('\n').filter((l) => l).map((l) => l.split(','));
  const header = trials.shift();
  assert.equal(s.page, 'bench');
  assert.equal(s.planners, summary.planners.length);
  assert.equal(s.trials, trials.length);
  assert.equal(await page.locator('[data-testid="table2-row"]').count(), summary.planners.length);
  assert.ok(s.runsFound >= 1, 'trials matched to their run directories');
  assert.ok((await canvasStats(page, 'distribution-chart')).colours > 3, 'distributions drawn');
  assert.ok((await canvasStats(page, 'outcome-chart')).colours > 3, 'outcomes drawn');
  await shot(page, `${name}-bench`);

  // Filters: planner, then outcome.
  const planner = header.indexOf('planner'), outcome = header.indexOf('outcome');
  const first = trials[0][planner];
  await page.locator('[data-testid="filter-planner"]').selectOption(first);
  await page.waitForFunction((n) => window.__tpViewer.visibleTrials === n, trials.filter((r) => r[planner] === first).length);
  const o = trials[0][outcome];
  await page.locator('[data-testid="filter-outcome"]').selectOption(o);
  await page.waitForFunction((n) => window.__tpViewer.visibleTrials === n, trials.filter((r) => r[planner] === first && r[outcome] === o).length);
  await shot(page, `${name}-bench-filtered`);

  // A trial opens its run: one that drove, when there is one.
  await page.locator('[data-testid="filter-planner"]').selectOption('');
  const drove = trials.find((r) => r[outcome] === 'success') ?? trials.find((r) => r[outcome] !== 'planner_failed');
  await page.locator('[data-testid="filter-outcome"]').selectOption(drove ? drove[outcome] : '');
  await page.waitForFunction(() => window.__tpViewer.visibleTrials > 0);
  await page.locator('.tabulator-row').first().click();
  await page.waitForFunction(() => location.hash.startsWith('#/run/runs/'));
  const rs = await ready(page);
  assert.equal(rs.page, 'run');
  const trialDir = decodeURIComponent(await page.evaluate(() => location.hash.slice('#/run/'.length)));
  const trialSummary = JSON.parse(readFileSync(join(dir, trialDir, 'summary.json'), 'utf8'));
  assert.equal(rs.outcome, trialSummary.outcome);
  const rows = csvRows(join(dir, trialDir, 'trajectory.csv'));
  if (name === 'view') assert.equal(rs.trajectorySamples, rows);
  else assert.ok(rows === 0 || (rs.trajectorySamples > 0 && rs.trajectorySamples <= rows), 'thinned, not lost');
  const hasLayers = existsSync(join(dir, trialDir, 'view/manifest.json'));
  if (!hasLayers) assert.equal(await page.locator('[data-testid="no-layers"]').count(), 1);
  const st = await canvasStats(page, 'map-canvas');
  assert.ok(st.colours > 3, `trial map drawn: ${JSON.stringify(st)}`);
  await shot(page, `${name}-trial`);
  await page.locator('[data-testid="back"]').click();
  const back = await ready(page);
  assert.equal(back.page, 'bench');
}

test('tplan view: a benchmark, and a trial opened from its table', async () => {
  const server = await startView(args.bench);
  servers.push(server);
  const { page, errors } = await open(server.url);
  await checkBench(page, args.bench, 'view');
  assert.deepEqual(errors, []);
});

test('tplan export-html: the run page offline', async () => {
  const { page, errors } = await open(pathToFileURL(args['run-html']).href, { offline: true });
  await checkRun(page, args.run, 'export');
  assert.deepEqual(errors, []);
});

test('tplan export-html: the benchmark page offline', async () => {
  const { page, errors } = await open(pathToFileURL(args['bench-html']).href, { offline: true });
  await checkBench(page, args.bench, 'export');
  assert.deepEqual(errors, []);
});
