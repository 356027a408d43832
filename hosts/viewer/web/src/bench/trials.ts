// A benchmark's trials (trials.csv) and the run directory of each (runs/<MAP>-<PAIR>-<PLANNER>/).
// Columns are read by name; the map and pair columns go by a few names.
import { Table, column } from '../data/csv';

export const MAP_COLUMNS = ['map', 'map_index', 'map_id', 'map_seed'];
export const PAIR_COLUMNS = ['pair', 'pair_index', 'pair_id'];
export const RUN_COLUMNS = ['run', 'run_dir', 'dir'];

// The numbers in a name, or the name itself: "map03" and "3" both give "3".
function key(s: string): string {
  const numbers = s.match(/\d+/g);
  return numbers ? numbers.map(Number).join('.') : s.toLowerCase();
}

function plannerKey(s: string): string {
  return s.toLowerCase().replace(/[^a-z0-9]+/g, '_');
}

// The trial directories found in the listing: runs/<id>/summary.json.
export function runIds(files: string[]): string[] {
  const ids = new Set<string>();
  for (const f of files) {
    const m = f.match(/^runs\/([^/]+)\/(summary\.json|trajectory\.csv)$/);
    if (m) ids.add(m[1]);
  }
  return [...ids].sort();
}

// For every row of trials.csv, the run id that holds it ('' when there is none).
export function matchTrials(table: Table, ids: string[]): string[] {
  const idSet = new Set(ids);
  const run = column(table, ...RUN_COLUMNS);
  const maps = MAP_COLUMNS.map((c) => column(table, c)).filter((i) => i >= 0);
  const pair = column(table, ...PAIR_COLUMNS);
  const planner = column(table, 'planner', 'planner_name');
  const byKey = new Map<string, string>();
  for (const id of ids) {
    const m = id.match(/^([^-]+)-([^-]+)-(.+)$/);
    if (m) byKey.set(`${key(m[1])}|${key(m[2])}|${plannerKey(m[3])}`, id);
  }
  return table.rows.map((row) => {
    if (run >= 0 && row[run]) {
      const r = row[run].replace(/^runs\//, '').replace(/\/$/, '');
      if (idSet.has(r)) return r;
    }
    if (pair < 0 || planner < 0) return '';
    for (const mi of maps) {
      const direct = `${row[mi]}-${row[pair]}-${row[planner]}`;
      if (idSet.has(direct)) return direct;
      const k = byKey.get(`${key(row[mi])}|${key(row[pair])}|${plannerKey(row[planner])}`);
      if (k) return k;
    }
    return '';
  });
}
