// The page of a benchmark: the Table II summary, per-planner distributions, and the trials,
// filterable by planner, outcome and map; a trial opens its run.
import { BarController, BarElement, CategoryScale, Chart, Legend, LinearScale, Tooltip } from 'chart.js';
import { BoxAndWiskers, BoxPlotController } from '@sgratzl/chartjs-chart-boxplot';
import { TabulatorFull as Tabulator } from 'tabulator-tables';
import 'tabulator-tables/dist/css/tabulator_simple.min.css';
import { column, numericColumn, parseCsv, rowObjects, Table } from '../data/csv';
import { DataSource } from '../data/source';
import { formatNumber, h } from '../ui/dom';
import { publish } from '../ui/testState';
import { MAP_COLUMNS, matchTrials, runIds } from './trials';

Chart.register(BarController, BarElement, CategoryScale, LinearScale, Legend, Tooltip, BoxPlotController, BoxAndWiskers);

interface PlannerSummary {
  name: string;
  label?: string;
  trials?: number;
  success_pct?: number;
  success_feasible_pct?: number;
  path_length_m?: { mean?: number; sd?: number };
  cpu_ms?: { mean?: number; sd?: number };
  repair_ms?: { p50?: number; p99?: number };
  cost_ratio?: { mean?: number; p95?: number };
  failures?: Record<string, number>;
}

const OUTCOMES = ['success', 'collision', 'attitude', 'immobilized', 'timeout', 'planner_failed'];
const OUTCOME_COLOURS = ['#2ca02c', '#d62728', '#ff7f0e', '#8c564b', '#9467bd', '#7f7f7f'];
const PLANNER_COLOURS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2'];

const known = (v: unknown) => v !== undefined && v !== null;
const pm = (m?: { mean?: number; sd?: number }) => (m && known(m.mean) ? `${formatNumber(m.mean)} ± ${formatNumber(m.sd)}` : '—');
const pair = (a: unknown, b: unknown, f: (x: unknown, y: unknown) => string) => (known(a) || known(b) ? f(a, b) : '—');

function summaryTable(planners: PlannerSummary[]): HTMLElement {
  const head = ['Planner', 'Trials', 'Success [%]', 'Success among feasible [%]', 'Path length [m]', 'CPU per trial [ms]', 'Repair p50 / p99 [ms]', 'Cost / oracle mean (p95)', 'Failures'];
  return h('table', { class: 'table2', 'data-testid': 'table2' },
    h('thead', {}, h('tr', {}, ...head.map((c) => h('th', {}, c)))),
    h('tbody', {}, ...planners.map((p) => h('tr', { 'data-testid': 'table2-row' },
      h('td', {}, p.label ?? p.name),
      h('td', {}, formatNumber(p.trials)),
      h('td', {}, formatNumber(p.success_pct)),
      h('td', {}, formatNumber(p.success_feasible_pct)),
      h('td', {}, pm(p.path_length_m)),
      h('td', {}, pm(p.cpu_ms)),
      h('td', {}, pair(p.repair_ms?.p50, p.repair_ms?.p99, (a, b) => `${formatNumber(a)} / ${formatNumber(b)}`)),
      h('td', {}, pair(p.cost_ratio?.mean, p.cost_ratio?.p95, (a, b) => `${formatNumber(a)} (${formatNumber(b)})`)),
      h('td', {}, Object.entries(p.failures ?? {}).map(([k, v]) => `${k}: ${v}`).join(', ') || '—')))));
}

// The numeric columns worth a distribution, with a derived cost ratio when both costs exist.
function numericColumns(t: Table): { name: string; values: Float64Array }[] {
  // Indices, seeds and poses are not results.
  const skip = new Set(['trial', 'pair', 'pair_index', 'seed', 'run_seed', ...MAP_COLUMNS]);
  const out: { name: string; values: Float64Array }[] = [];
  t.header.forEach((name, i) => {
    if (skip.has(name) || /^(start|goal)_/.test(name)) return;
    const v = numericColumn(t, i);
    const finite = v.filter((x) => Number.isFinite(x)).length;
    if (finite > 0 && finite >= 0.5 * t.rows.filter((r) => r[i] !== '').length) out.push({ name, values: v });
  });
  const cost = column(t, 'path_cost'),
    oracle = column(t, 'oracle_cost');
  if (cost >= 0 && oracle >= 0 && column(t, 'cost_ratio') < 0) {
    const c = numericColumn(t, cost),
      o = numericColumn(t, oracle);
    out.unshift({ name: 'cost_ratio (path_cost / oracle_cost)', values: c.map((x, i) => x / o[i]) });
  }
  return out;
}

export async function showBench(root: HTMLElement, source: DataSource, openTrial: (id: string) => void) {
  const summary = JSON.parse(await source.text('summary.json')) as Record<string, unknown>;
  const planners = (summary.planners ?? []) as PlannerSummary[];
  const trials = source.has('trials.csv') ? parseCsv(await source.text('trials.csv')) : { header: [], rows: [] };
  const ids = runIds(source.listing.files);
  const runOf = matchTrials(trials, ids);
  root.replaceChildren();

  const meta = Object.entries(summary).filter(([, v]) => v === null || typeof v !== 'object');
  root.append(
    h('h1', {}, `Benchmark ${source.listing.name}`),
    h('div', { class: 'meta' }, ...meta.map(([k, v]) => h('span', {}, h('b', {}, k), ` ${v}`))),
    h('section', { class: 'card' }, h('h2', {}, 'Summary (Table II)'), summaryTable(planners)),
  );

  // Distributions.
  const plannerCol = column(trials, 'planner', 'planner_name');
  const outcomeCol = column(trials, 'outcome');
  const plannerNames = plannerCol >= 0 ? [...new Set(trials.rows.map((r) => r[plannerCol]))] : planners.map((p) => p.name);
  const labelOf = (name: string) => planners.find((p) => p.name === name)?.label ?? name;
  const metrics = numericColumns(trials);
  const metricSelect = h('select', { 'data-testid': 'metric-select' }, ...metrics.map((m, i) => h('option', { value: i }, m.name)));
  const preferred = metrics.findIndex((m) => m.name === 'path_length_m');
  if (preferred >= 0) metricSelect.value = String(preferred);
  const boxCanvas = h('canvas', { 'data-testid': 'distribution-chart' });
  const outcomeCanvas = h('canvas', { 'data-testid': 'outcome-chart' });
  root.append(
    h('section', { class: 'charts' },
      h('div', { class: 'chart-card' }, h('h2', {}, 'Per-planner distribution of ', metricSelect), h('div', { class: 'chart-box' }, boxCanvas)),
      h('div', { class: 'chart-card' }, h('h2', {}, 'Outcomes per planner'), h('div', { class: 'chart-box' }, outcomeCanvas))),
  );
  const valuesFor = (m: number) => plannerNames.map((p) => {
    const out: number[] = [];
    trials.rows.forEach((r, i) => {
      const v = metrics[m].values[i];
      if (r[plannerCol] === p && Number.isFinite(v)) out.push(v);
    });
    return out;
  });
  const box = new Chart(boxCanvas, {
    type: 'boxplot',
    data: {
      labels: plannerNames.map(labelOf),
      datasets: [{ label: metrics[0]?.name ?? '', data: metrics.length ? valuesFor(Number(metricSelect.value)) : [],
        backgroundColor: plannerNames.map((_, i) => PLANNER_COLOURS[i % PLANNER_COLOURS.length] + '55'),
        borderColor: plannerNames.map((_, i) => PLANNER_COLOURS[i % PLANNER_COLOURS.length]), borderWidth: 1, outlierRadius: 2, itemRadius: 0 }],
    },
    options: { animation: false, responsive: true, maintainAspectRatio: false, plugins: { legend: { display: false } } },
  });
  metricSelect.addEventListener('change', () => {
    box.data.datasets[0].data = valuesFor(Number(metricSelect.value));
    box.data.datasets[0].label = metrics[Number(metricSelect.value)].name;
    box.update();
  });
  const seen = outcomeCol >= 0 ? [...new Set(trials.rows.map((r) => r[outcomeCol]))] : [];
  const outcomes = [...OUTCOMES.filter((o) => seen.includes(o)), ...seen.filter((o) => !OUTCOMES.includes(o))];
  new Chart(outcomeCanvas, {
    type: 'bar',
    data: {
      labels: plannerNames.map(labelOf),
      datasets: outcomes.map((o) => ({
        label: o,
        data: plannerNames.map((p) => trials.rows.filter((r) => r[plannerCol] === p && r[outcomeCol] === o).length),
        backgroundColor: OUTCOME_COLOURS[OUTCOMES.indexOf(o)] ?? '#17becf',
      })),
    },
    options: { animation: false, responsive: true, maintainAspectRatio: false, scales: { x: { stacked: true }, y: { stacked: true, title: { display: true, text: 'trials' } } } },
  });

  // The trial list.
  const rows: Record<string, string | number>[] = rowObjects(trials).map((r, i) => ({ ...r, _run: runOf[i], _row: i }));
  const mapCol = MAP_COLUMNS.find((c) => trials.header.includes(c));
  const filterSelect = (label: string, field: string | undefined, testid: string) => {
    const values = field ? [...new Set(rows.map((r) => String(r[field])))].sort((a, b) => a.localeCompare(b, undefined, { numeric: true })) : [];
    const s = h('select', { 'data-testid': testid, 'data-field': field ?? '' }, h('option', { value: '' }, `all`), ...values.map((v) => h('option', { value: v }, v)));
    return { s, el: h('label', {}, `${label} `, s), field };
  };
  const filters = [
    filterSelect('planner', trials.header[plannerCol], 'filter-planner'),
    filterSelect('outcome', trials.header[outcomeCol], 'filter-outcome'),
    filterSelect('map', mapCol, 'filter-map'),
  ];
  const count = h('span', { class: 'count', 'data-testid': 'trial-count' });
  const tableEl = h('div', { 'data-testid': 'trial-table' });
  root.append(h('section', { class: 'card' }, h('h2', {}, 'Trials'), h('div', { class: 'filters' }, ...filters.map((f) => f.el), count), tableEl,
    h('p', { class: 'note' }, 'Click a trial to open its run (trajectory, verdict, summary; its layers when the trial wrote view/).')));

  // What a reader scans for first, then every other column as the file has it.
  const first = ['trial', ...MAP_COLUMNS, 'pair', 'planner', 'outcome', 'failure_reason', 'path_length_m', 'planning_cpu_ms', 'repairs', 'cost_ratio'];
  const ordered = [...first.filter((c) => trials.header.includes(c)), ...trials.header.filter((c) => !first.includes(c))];
  const columns = ordered.map((c) => ({ title: c, field: c, headerSort: true }));
  const table = new Tabulator(tableEl, {
    data: rows,
    columns: [...columns, { title: 'run', field: '_run', headerSort: false, formatter: (cell) => (cell.getValue() ? '▶ open' : '—') }],
    layout: 'fitDataStretch',
    height: '420px',
    renderVertical: 'virtual',
    index: '_row',
  });
  const applyFilters = () => {
    const active = filters.filter((f) => f.field && f.s.value !== '');
    if (active.length) table.setFilter(active.map((f) => ({ field: f.field!, type: '=', value: castLike(rows, f.field!, f.s.value) })));
    else table.clearFilter(true);
  };
  const showCount = () => {
    const n = table.getDataCount('active');
    count.textContent = `${n} of ${rows.length} trials`;
    publish({ visibleTrials: n });
  };
  filters.forEach((f) => f.s.addEventListener('change', applyFilters));
  table.on('dataFiltered', () => setTimeout(showCount));
  table.on('tableBuilt', () => {
    showCount();
    publish({ page: 'bench', planners: planners.length, trials: rows.length, runsFound: runOf.filter((r) => r).length, ready: true });
  });
  table.on('rowClick', (_e, row) => {
    const id = row.getData()._run as string;
    if (id) openTrial(id);
  });
}

// Filter values compare like the column's values: numbers as numbers.
function castLike(rows: Record<string, unknown>[], field: string, value: string): string | number {
  return rows.some((r) => typeof r[field] === 'number' && String(r[field]) === value) ? Number(value) : value;
}
