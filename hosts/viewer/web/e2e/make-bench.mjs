// Assembles a small benchmark directory in the layout of `tplan bench --out` (docs/viewer.md)
// from one recorded run, for the browser test when the build has no `tplan bench`:
//   node make-bench.mjs RUN_DIR BENCH_DIR
// Two planners on two pairs; the second planner's trials have no view/ (as a bench writes
// them), and trials.csv carries an extra column a reader must not trip over.
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const [runDir, benchDir] = process.argv.slice(2);
if (!runDir || !benchDir) throw new Error('usage: make-bench.mjs RUN_DIR BENCH_DIR');
const summary = JSON.parse(readFileSync(join(runDir, 'summary.json'), 'utf8'));
mkdirSync(join(benchDir, 'runs'), { recursive: true });
const planners = [
  { name: 'vd_rrt_star', label: 'Hybrid (VD-RRT* + VD-D* Lite)', layers: true },
  { name: 'rrt_star_geometric', label: 'RRT* (geometric)', layers: false },
];
const rows = ['map_seed,map_index,pair,planner,outcome,failure_reason,path_length_m,planning_cpu_ms,repairs,tick_p99_ms,oracle_cost,feasible,note'];
for (const p of planners)
  for (const pair of [0, 1]) {
    const id = `0-${pair}-${p.name}`;
    const dir = join(benchDir, 'runs', id);
    cpSync(runDir, dir, { recursive: true });
    if (!p.layers) rmSync(join(dir, 'view'), { recursive: true, force: true });
    const outcome = pair === 0 ? summary.outcome : 'timeout';
    writeFileSync(join(dir, 'summary.json'), JSON.stringify({ ...summary, outcome }, null, 2));
    const length = summary.path_length_m * (1 + 0.1 * pair);
    rows.push([101, 0, pair, p.name, outcome, outcome === 'success' ? '' : outcome, length, summary.planning_cpu_ms, summary.repairs, summary.tick_ms?.p99 ?? '', summary.oracle_cost ?? '', summary.feasible ?? '', 'x'].join(','));
  }
writeFileSync(join(benchDir, 'trials.csv'), rows.join('\n') + '\n');
const stat = (v) => ({ mean: v, sd: 0 });
writeFileSync(join(benchDir, 'summary.json'), JSON.stringify({
  commit: summary.commit ?? 'unknown', config_hash: 'fabricated', machine: 'viewer-e2e',
  planners: planners.map((p) => ({
    name: p.name, label: p.label, trials: 2, success_pct: summary.outcome === 'success' ? 50 : 0,
    success_feasible_pct: null, path_length_m: stat(summary.path_length_m), cpu_ms: stat(summary.planning_cpu_ms),
    repair_ms: { p50: 1, p99: 2 }, cost_ratio: { mean: 1.1, p95: 1.2 }, failures: { timeout: 1 },
  })),
}, null, 2));
writeFileSync(join(benchDir, 'summary.md'), '| planner | trials |\n|---|---|\n');
console.log(`make-bench: ${rows.length - 1} trials in ${benchDir}`);
