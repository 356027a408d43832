// The page of one run: the layers and paths on the map, the replay, the verdict, the repairs
// and the per-tick timings.
import { DataSource, joinPath } from '../data/source';
import { Manifest, parseTrajectory, Paths, planAt, Ticks, Trajectory } from '../data/viewFormat';
import { formatNumber, h } from '../ui/dom';
import { css, gradientCss } from './colormaps';
import { GROUPS, LayerCatalog } from './layerCatalog';
import { MapView } from './mapView';
import { PathLayers, ReplayState, RunOverlay } from './overlays';
import { LegendSpec } from './rasterStyle';
import { TimingCharts } from './timingCharts';
import { publish } from '../ui/testState';

interface RunFiles {
  summary: Record<string, unknown>;
  trajectory: Trajectory;
  manifest: Manifest | null;
  paths: Paths | null;
  ticks: Ticks | null;
}

async function loadRun(source: DataSource, dir: string): Promise<RunFiles> {
  const p = (f: string) => joinPath(dir, f);
  const json = async <T>(f: string): Promise<T> => JSON.parse(await source.text(f)) as T;
  const manifest = source.has(p('view/manifest.json')) ? await json<Manifest>(p('view/manifest.json')) : null;
  if (manifest && manifest.format_version > 1)
    throw new Error(`view format ${manifest.format_version} is newer than this viewer (1)`);
  const view = (f: string | undefined) => (f ? p(joinPath('view', f)) : '');
  const [summary, trajectoryText, paths, ticks] = await Promise.all([
    source.has(p('summary.json')) ? json<Record<string, unknown>>(p('summary.json')) : Promise.resolve({}),
    source.has(p('trajectory.csv')) ? source.text(p('trajectory.csv')) : Promise.resolve(''),
    manifest && source.has(view(manifest.paths)) ? json<Paths>(view(manifest.paths)) : Promise.resolve(null),
    manifest && source.has(view(manifest.ticks)) ? json<Ticks>(view(manifest.ticks)) : Promise.resolve(null),
  ]);
  return { summary, trajectory: parseTrajectory(trajectoryText), manifest, paths: paths ?? pathsFromSummary(summary), ticks };
}

// A run without view/ (a benchmark's trial) still has its start, goal and verdict.
function pathsFromSummary(s: Record<string, unknown>): Paths | null {
  const pose = (v: unknown) => (Array.isArray(v) && v.length === 3 ? (v as [number, number, number]) : null);
  const start = pose(s.start),
    goal = pose(s.goal);
  if (!start || !goal) return null;
  const where = s.failure_where as { x?: number; y?: number; detail?: string } | null;
  const outcome = String(s.outcome ?? 'unknown');
  return {
    start,
    goal,
    outcome,
    reason: where?.detail ?? '',
    failure: where && where.x !== undefined && where.y !== undefined ? { outcome, x: where.x, y: where.y, detail: where.detail ?? '' } : null,
    repairs: Number(s.repairs ?? 0),
    reseeds: Number(s.reseeds ?? 0),
    plans: [],
  };
}

const OUTCOME_COLOURS: Record<string, string> = {
  success: '#2ca02c',
  collision: '#d62728',
  attitude: '#ff7f0e',
  immobilized: '#8c564b',
  timeout: '#9467bd',
  planner_failed: '#7f7f7f',
};

export async function showRun(root: HTMLElement, source: DataSource, dir: string, backToBench: boolean) {
  const files = await loadRun(source, dir);
  const { summary, trajectory, manifest, paths, ticks } = files;
  root.replaceChildren();
  const outcome = String(summary.outcome ?? paths?.outcome ?? 'unknown');
  const where = (summary.failure_where ?? null) as { x?: number; y?: number; detail?: string } | null;

  // Layout.
  const layerList = h('div', { class: 'layer-list', 'data-testid': 'layer-list' });
  const legend = h('div', { class: 'legend', 'data-testid': 'legend' });
  const compareSelect = h('select', { 'data-testid': 'compare-select' }, h('option', { value: '' }, 'none'));
  const swipe = h('input', { type: 'range', min: 0, max: 1000, value: 500, 'data-testid': 'swipe' });
  const toggles = h('div', { class: 'toggles' });
  const mapWrap = h('div', { class: 'map-wrap' });
  const readout = h('div', { class: 'readout', 'data-testid': 'cell-readout' }, 'Hover a cell to read it.');
  const verdict = h('div', { class: 'card verdict', 'data-testid': 'verdict', 'data-outcome': outcome });
  const summaryCard = h('div', { class: 'card' });
  const repairs = h('div', { class: 'card repairs' });
  const slider = h('input', { type: 'range', min: 0, max: Math.max(0, trajectory.length - 1), value: 0, 'data-testid': 'time-slider' });
  const timeLabel = h('span', { class: 'time-label', 'data-testid': 'time-label' }, 't = 0.00 s');
  const play = h('button', { 'data-testid': 'play' }, '▶ play');
  const speed = h('select', { 'data-testid': 'speed' }, ...[1, 5, 20, 50].map((s) => h('option', { value: s, ...(s === 5 ? { selected: true } : {}) }, `${s}×`)));
  const charts = h('section', { class: 'charts' });
  const title = h('h1', {}, backToBench ? `Trial ${dir.replace(/^runs\//, '')}` : `Run ${source.listing.name}`);
  root.append(
    h('div', { class: 'run-header' }, backToBench ? h('a', { href: '#/', class: 'back', 'data-testid': 'back' }, '← benchmark') : null, title,
      h('span', { class: 'badge', style: `background:${OUTCOME_COLOURS[outcome] ?? '#555'}`, 'data-testid': 'outcome' }, outcome)),
    h('div', { class: 'run-body' },
      h('aside', { class: 'side' }, h('h2', {}, 'Layers'), layerList, h('h3', {}, 'Legend'), legend, h('h3', {}, 'Swipe against'), compareSelect, swipe, h('h3', {}, 'Paths'), toggles),
      h('div', { class: 'map-column' }, mapWrap, h('div', { class: 'timeline' }, play, speed, slider, timeLabel)),
      h('aside', { class: 'side right' }, verdict, readout, summaryCard, repairs)),
    charts,
  );

  // Map and replay state.
  const map = new MapView(mapWrap);
  const show: PathLayers = { seed: true, repairs: true, committed: true, trajectory: true };
  const state: ReplayState = { sample: 0, plan: paths && paths.plans.length ? 0 : -1, highlight: -1 };
  const vehicle = manifest?.vehicle;
  const overlay = new RunOverlay(paths, trajectory, show, state, [vehicle?.footprint_length_m ?? 0.5, vehicle?.footprint_width_m ?? 0.4]);
  map.setOverlays([overlay]);
  fitMap(map, manifest, paths, trajectory);

  for (const key of Object.keys(show) as (keyof PathLayers)[]) {
    const box = h('input', { type: 'checkbox', checked: true, 'data-testid': `toggle-${key}` });
    box.addEventListener('change', () => {
      show[key] = box.checked;
      map.redraw();
    });
    toggles.append(h('label', {}, box, ` ${key}`));
  }

  // Layers.
  const catalog = manifest ? new LayerCatalog(source, joinPath(dir, 'view'), manifest) : null;
  let current = '';
  const selectLayer = async (id: string) => {
    if (!catalog) return;
    current = id;
    layerList.querySelectorAll('input').forEach((i) => ((i as HTMLInputElement).checked = i.value === id));
    const s = await catalog.style(id);
    if (current !== id) return;
    map.setImage(s.image);
    renderLegend(legend, s.legend);
    publish({ currentLayer: id, legendTitle: s.legend.title });
  };
  if (catalog && manifest) {
    map.setGrid(manifest.stored_grid);
    for (const group of Object.keys(GROUPS)) {
      const choices = catalog.choices.filter((c) => c.group === group);
      if (!choices.length) continue;
      layerList.append(h('div', { class: 'group' }, GROUPS[group]));
      for (const c of choices) {
        const input = h('input', { type: 'radio', name: 'layer', value: c.id, 'data-testid': `layer-${c.id}` });
        input.addEventListener('change', () => selectLayer(c.id));
        layerList.append(h('label', { class: 'layer' }, input, ` ${c.title}`, c.unit && c.unit !== '1' ? h('span', { class: 'unit' }, ` [${c.unit}]`) : null));
        compareSelect.append(h('option', { value: c.id }, `${group}/${c.title}`));
      }
    }
    compareSelect.addEventListener('change', async () => {
      const id = compareSelect.value;
      map.setCompare(id ? (await catalog.style(id)).image : null);
    });
    swipe.addEventListener('input', () => map.setSwipe(Number(swipe.value) / 1000));
    const initial = ['belief/c_total', 'truth/elevation'].find((id) => catalog.entry(id)) ?? catalog.choices[0]?.id;
    if (initial) await selectLayer(initial);
    catalog.loadAll(() => publish({ loadedLayers: catalog.loaded.size })).catch((e) => console.error(e));
  } else {
    layerList.append(h('p', { class: 'note', 'data-testid': 'no-layers' }, 'This run directory has no view/ data (the trial was not recorded with layers): trajectory, verdict and summary only.'));
  }

  // Cell readout.
  map.onHover = (x, y, inside) => {
    if (!inside || !catalog || !manifest) return;
    const g = manifest.stored_grid;
    const ix = Math.floor((x - g.origin[0]) / g.resolution),
      iy = Math.floor((y - g.origin[1]) / g.resolution);
    if (ix < 0 || iy < 0 || ix >= g.nx || iy >= g.ny) {
      readout.replaceChildren(h('b', {}, `(${x.toFixed(2)}, ${y.toFixed(2)}) m`), ' off the map');
      return;
    }
    readout.replaceChildren(renderReadout(catalog, ix, iy, x, y, manifest));
  };

  // Verdict, summary and repairs.
  renderVerdict(verdict, outcome, where, summary, () => {
    const f = overlay.failurePoint();
    if (f) map.centreOn(f[0], f[1], 20);
    setSample(trajectory.length - 1);
  });
  renderSummary(summaryCard, summary);
  renderRepairs(repairs, files.manifest ? paths : null, (i) => {
    state.highlight = i;
    const p = paths!.plans[i];
    setSample(sampleFor(trajectory, p.t));
  });

  // Replay.
  const setSample = (k: number) => {
    if (trajectory.length === 0) return;
    k = Math.max(0, Math.min(trajectory.length - 1, Math.round(k)));
    state.sample = k;
    slider.value = String(k);
    const t = trajectory.t[k];
    state.plan = paths ? planAt(paths.plans, t) : -1;
    timeLabel.textContent = `t = ${t.toFixed(2)} s  (${k + 1}/${trajectory.length})  v = ${formatNumber(trajectory.speed[k], 2)} m/s`;
    timing?.setTime(t);
    map.redraw();
    publish({ sample: k, time: t, plan: state.plan });
  };
  slider.addEventListener('input', () => setSample(Number(slider.value)));
  let playing = false;
  let last = 0;
  let simTime = 0;
  const step = (now: number) => {
    if (!playing) return;
    const dt = (now - last) / 1000;
    last = now;
    simTime += dt * Number(speed.value);
    let k = state.sample;
    while (k + 1 < trajectory.length && trajectory.t[k + 1] <= simTime) ++k;
    setSample(k);
    if (k >= trajectory.length - 1) return stop();
    requestAnimationFrame(step);
  };
  const stop = () => {
    playing = false;
    play.textContent = '▶ play';
  };
  play.addEventListener('click', () => {
    if (playing) return stop();
    if (state.sample >= trajectory.length - 1) setSample(0);
    playing = true;
    play.textContent = '❚❚ pause';
    simTime = trajectory.t[state.sample] ?? 0;
    last = performance.now();
    requestAnimationFrame(step);
  });

  // Timings.
  let timing: TimingCharts | null = null;
  if (ticks && ticks.ticks > 0) {
    const lineCanvas = h('canvas', { 'data-testid': 'timing-chart' });
    const boxCanvas = h('canvas', { 'data-testid': 'module-chart' });
    const log = h('input', { type: 'checkbox', 'data-testid': 'timing-log' });
    log.addEventListener('change', () => timing?.setLogScale(log.checked));
    charts.append(
      h('div', { class: 'chart-card' }, h('h2', {}, 'Per-tick timings ', h('label', { class: 'small' }, log, ' log scale')), h('div', { class: 'chart-box' }, lineCanvas)),
      h('div', { class: 'chart-card' }, h('h2', {}, 'Module timings (every tick or call)'), h('div', { class: 'chart-box' }, boxCanvas)),
    );
    timing = new TimingCharts(lineCanvas, boxCanvas, ticks);
  } else {
    charts.append(h('p', { class: 'note' }, 'No per-tick timings (view/ticks.json) for this run.'));
  }
  setSample(0);
  publish({
    page: 'run',
    dir,
    outcome,
    layers: catalog ? catalog.choices.map((c) => c.id) : [],
    plans: paths?.plans.length ?? 0,
    repairs: paths ? paths.plans.filter((p) => p.action !== 'seeded').length : 0,
    hasViewData: manifest !== null,
    trajectorySamples: trajectory.length,
    timingSeries: timing?.moduleCount ?? 0,
    failurePoint: overlay.failurePoint(),
    ready: true,
  });
  map.draw();
}

function sampleFor(t: Trajectory, time: number) {
  for (let k = 0; k < t.length; ++k) if (t.t[k] >= time) return k;
  return t.length - 1;
}

function fitMap(map: MapView, manifest: Manifest | null, paths: Paths | null, t: Trajectory) {
  if (manifest) {
    const g = manifest.grid;
    map.setBounds(g.origin[0], g.origin[1], g.origin[0] + g.nx * g.resolution, g.origin[1] + g.ny * g.resolution);
    return;
  }
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  const add = (x: number, y: number) => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    x0 = Math.min(x0, x);
    y0 = Math.min(y0, y);
    x1 = Math.max(x1, x);
    y1 = Math.max(y1, y);
  };
  for (let k = 0; k < t.length; ++k) add(t.x[k], t.y[k]);
  if (paths) add(paths.start[0], paths.start[1]), add(paths.goal[0], paths.goal[1]);
  if (x0 > x1) (x0 = 0), (y0 = 0), (x1 = 10), (y1 = 10);
  const m = 0.1 * Math.max(x1 - x0, y1 - y0, 5);
  map.setBounds(x0 - m, y0 - m, x1 + m, y1 + m);
}

function renderLegend(e: HTMLElement, l: LegendSpec) {
  e.replaceChildren(h('div', { class: 'legend-title' }, l.title + (l.unit && l.unit !== '1' ? ` [${l.unit}]` : '')));
  if (l.kind === 'bar' && l.colormap) {
    e.append(
      h('div', { class: 'bar-row' },
        h('div', { class: 'bar', style: `background:${gradientCss(l.colormap)}` }),
        h('div', { class: 'bar-labels' }, h('span', {}, formatNumber(l.max)), h('span', {}, formatNumber(l.min)))),
    );
  }
  for (const c of [...(l.classes ?? []), ...l.extra])
    e.append(h('div', { class: 'swatch-row' }, h('span', { class: 'swatch', style: `background:${css(c.colour)}` }), c.name));
}

function renderReadout(catalog: LayerCatalog, ix: number, iy: number, x: number, y: number, manifest: Manifest): HTMLElement {
  const rows: HTMLElement[] = [];
  const value = (id: string) => {
    const r = catalog.loaded.get(id);
    return r ? r.value(ix, iy) : undefined;
  };
  const soil = (id: string) => {
    const r = catalog.loaded.get(id);
    if (!r) return undefined;
    const v = r.value(ix, iy);
    return v < 0 ? 'unknown' : (r.entry.legend?.[v] ?? String(v));
  };
  const add = (label: string, v: string | undefined, testid?: string) => {
    if (v === undefined) return;
    rows.push(h('tr', testid ? { 'data-testid': testid } : {}, h('th', {}, label), h('td', {}, v)));
  };
  const num = (id: string, unit = '', k = 1) => {
    const v = value(id);
    return v === undefined ? undefined : `${formatNumber(v * k)}${unit}`;
  };
  add('soil (belief)', soil('belief/soil_label'), 'readout-soil');
  add('soil (truth)', soil('truth/soil_label'));
  const limit = manifest.vehicle.sinkage_limit;
  add('sinkage z/R (truth)', num('truth/true_sinkage', limit ? ` (limit ${formatNumber(limit)})` : ''), 'readout-sinkage');
  add('slope (belief)', num('belief/slope', '°', 180 / Math.PI), 'readout-slope');
  add('C_total (belief)', num('belief/c_total'), 'readout-cost');
  add('C_soil mean / UCB', value('belief/c_soil') === undefined ? undefined : `${num('belief/c_soil')} / ${num('belief/c_soil_ucb')}`);
  add('C_slope', num('belief/c_slope'));
  for (const r of catalog.loaded.values()) {
    const e = r.entry;
    if (['soil_label', 'true_sinkage', 'slope', 'c_total', 'c_soil', 'c_soil_ucb', 'c_slope'].includes(e.name) && e.source !== 'prior') continue;
    if (e.kind === 'label') add(`${e.source} ${e.name}`, soil(e.id));
    else add(`${e.source} ${e.name}`, num(e.id, e.unit && e.unit !== '1' ? ` ${e.unit}` : ''));
  }
  return h('div', {},
    h('div', { class: 'readout-head' }, `cell (${ix}, ${iy}) at (${x.toFixed(2)}, ${y.toFixed(2)}) m`),
    h('table', {}, h('tbody', {}, ...rows)));
}

function renderVerdict(e: HTMLElement, outcome: string, where: { x?: number; y?: number; detail?: string } | null, summary: Record<string, unknown>, goThere: () => void) {
  e.replaceChildren(
    h('h2', {}, 'Verdict'),
    h('div', { class: 'verdict-outcome', style: `color:${OUTCOME_COLOURS[outcome] ?? '#555'}` }, outcome),
    where?.detail ? h('div', { class: 'verdict-detail', 'data-testid': 'verdict-detail' }, where.detail) : '',
    where && where.x !== undefined ? h('div', {}, `at (${formatNumber(where.x)}, ${formatNumber(where.y)}) m`) : '',
    summary.feasible !== undefined ? h('div', {}, `oracle: ${summary.feasible === null ? 'not run' : summary.feasible ? 'feasible' : 'infeasible'}`) : '',
    outcome !== 'success' ? h('button', { onclick: goThere as EventListener, 'data-testid': 'goto-failure' }, 'show where it ended') : '',
  );
}

function renderSummary(e: HTMLElement, s: Record<string, unknown>) {
  const tick = (s.tick_ms ?? {}) as Record<string, unknown>;
  const rows: [string, unknown, string?][] = [
    ['path length', s.path_length_m, 'm'],
    ['path cost J (truth)', s.path_cost],
    ['oracle cost', s.oracle_cost],
    ['planning CPU', s.planning_cpu_ms, 'ms'],
    ['sim time', s.sim_time_s, 's'],
    ['wall time', s.wall_time_s, 's'],
    ['repairs / re-seeds', `${s.repairs ?? '—'} / ${s.reseeds ?? '—'}`],
    ['tick p50 / p99', `${formatNumber(tick.p50)} / ${formatNumber(tick.p99)}`, 'ms'],
    ['seed', s.seed === undefined ? undefined : String(s.seed)],
    ['commit', s.commit],
  ];
  e.replaceChildren(
    h('h2', {}, 'Summary'),
    h('table', { 'data-testid': 'summary-table' }, h('tbody', {}, ...rows.map(([k, v, u]) =>
      h('tr', {}, h('th', {}, k), h('td', {}, typeof v === 'number' ? `${formatNumber(v)}${u ? ' ' + u : ''}` : `${v ?? '—'}${u && typeof v === 'string' ? ' ' + u : ''}`))))),
  );
}

function renderRepairs(e: HTMLElement, paths: Paths | null, pick: (i: number) => void) {
  e.replaceChildren(h('h2', {}, 'Seed and repairs'));
  if (!paths) {
    e.append(h('p', { class: 'note' }, 'No plan history (view/paths.json).'));
    return;
  }
  const body = h('tbody', {});
  paths.plans.forEach((p, i) => {
    const row = h('tr', { 'data-testid': 'repair-row', class: 'clickable' },
      h('td', {}, String(i)),
      h('td', {}, p.t.toFixed(2)),
      h('td', {}, p.action),
      // "lethal: lethal terrain under the footprint": the kind in the table, the rest on hover.
      h('td', { title: p.trigger }, p.trigger.split(':')[0] || (i === 0 ? '—' : '')),
      h('td', {}, formatNumber(p.tick_ms)),
      h('td', {}, p.repair_ms === null ? '—' : formatNumber(p.repair_ms)),
      h('td', {}, p.expansions === null ? '—' : String(p.expansions)),
      h('td', {}, formatNumber(p.length_m)));
    row.addEventListener('click', () => {
      body.querySelectorAll('tr').forEach((r) => r.classList.remove('picked'));
      row.classList.add('picked');
      pick(i);
    });
    body.append(row);
  });
  e.append(
    h('table', { class: 'repair-table', 'data-testid': 'repair-table' },
      h('thead', {}, h('tr', {}, ...['#', 't [s]', 'action', 'trigger', 'tick [ms]', 'repair [ms]', 'expansions', 'length [m]'].map((c) => h('th', {}, c)))),
      body),
    h('p', { class: 'note' }, 'tick [ms]: wall time of the tick that produced the path (the repair or re-seed included); repair [ms] and expansions: the repairer\'s, summed over the ticks a sliced repair took.'),
  );
}
