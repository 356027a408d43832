// trials.csv and trajectory.csv: comma-separated, a header row, no quoted commas in the values
// the hosts write; quoted fields are read all the same.

export interface Table {
  header: string[];
  rows: string[][];
}

function splitRow(line: string): string[] {
  if (!line.includes('"')) return line.split(',');
  const out: string[] = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < line.length; ++i) {
    const c = line[i];
    if (quoted) {
      if (c === '"' && line[i + 1] === '"') (field += '"'), ++i;
      else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') out.push(field), (field = '');
    else field += c;
  }
  out.push(field);
  return out;
}

export function parseCsv(text: string): Table {
  const lines = text.split(/\r?\n/).filter((l) => l.length > 0);
  if (lines.length === 0) return { header: [], rows: [] };
  return { header: splitRow(lines[0]).map((h) => h.trim()), rows: lines.slice(1).map(splitRow) };
}

// The index of the first of `names` in the header, or -1: columns are found by name, never by
// position, so that a file with more columns reads the same.
export function column(table: Table, ...names: string[]): number {
  for (const n of names) {
    const i = table.header.indexOf(n);
    if (i >= 0) return i;
  }
  return -1;
}

export function numericColumn(table: Table, index: number): Float64Array {
  const out = new Float64Array(table.rows.length);
  for (let r = 0; r < table.rows.length; ++r) {
    const v = table.rows[r][index];
    out[r] = v === undefined || v === '' ? NaN : Number(v);
  }
  return out;
}

// A row as an object keyed by the header, numbers converted where the whole field is one.
export function rowObjects(table: Table): Record<string, string | number>[] {
  return table.rows.map((row) => {
    const o: Record<string, string | number> = {};
    table.header.forEach((h, i) => {
      const v = row[i] ?? '';
      const n = Number(v);
      o[h] = v !== '' && Number.isFinite(n) ? n : v;
    });
    return o;
  });
}
