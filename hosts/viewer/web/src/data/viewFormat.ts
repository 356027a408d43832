// The view data of a run (format_version 1, docs/viewer.md): view/manifest.json, its layers,
// view/paths.json and view/ticks.json; and the run's own summary.json and trajectory.csv.
import { column, numericColumn, parseCsv } from './csv';

export interface Grid {
  origin: [number, number];
  resolution: number;
  nx: number;
  ny: number;
}

export interface LayerEntry {
  id: string;
  source: string;
  name: string;
  kind: 'float' | 'label';
  meaning: string;
  unit: string;
  file: string;
  dtype: 'uint16' | 'uint8';
  byte_order: 'little';
  shape: [number, number];
  stride: number;
  scale?: number;
  offset?: number;
  min?: number;
  max?: number;
  legend?: string[];
  codes: { unknown: number; plus_infinity?: number; minus_infinity?: number; max_finite?: number };
  cells?: Record<string, number>;
}

export interface Manifest {
  format: string;
  format_version: number;
  kind: 'run';
  grid: Grid;
  stored_grid: Grid;
  stride: number;
  layers: LayerEntry[];
  vehicle: {
    name: string;
    footprint_length_m: number;
    footprint_width_m: number;
    wheel_radius_m: number;
    sinkage_limit: number;
    pitch_limit_rad: number;
    roll_limit_rad: number;
  };
  paths: string;
  ticks: string;
  summary: string;
  trajectory: string;
}

export interface Plan {
  index: number;
  t: number;
  tick: number;
  action: string;
  trigger: string;
  tick_ms: number | null;
  repair_ms: number | null;
  expansions: number | null;
  length_m: number;
  samples: number;
  path: { x: number[]; y: number[]; reverse?: number[] };
}

export interface Paths {
  start: [number, number, number];
  goal: [number, number, number];
  outcome: string;
  reason: string;
  failure: { outcome: string; x: number; y: number; detail: string } | null;
  repairs: number;
  reseeds: number;
  plans: Plan[];
}

export interface Ticks {
  rate_hz: number;
  ticks: number;
  unit: string;
  per_tick: Record<string, number[]>;
  per_call: Record<string, number[]>;
}

// A decoded raster: codes as stored, the values they stand for on demand.
export class Raster {
  readonly codes: Uint16Array | Uint8Array;
  constructor(
    readonly entry: LayerEntry,
    buffer: ArrayBuffer,
  ) {
    const [ny, nx] = entry.shape;
    const expected = nx * ny * (entry.dtype === 'uint16' ? 2 : 1);
    if (buffer.byteLength !== expected)
      throw new Error(`${entry.file}: ${buffer.byteLength} bytes, the manifest says ${expected}`);
    this.codes = entry.dtype === 'uint16' ? littleEndianUint16(buffer) : new Uint8Array(buffer);
  }
  get nx() {
    return this.entry.shape[1];
  }
  get ny() {
    return this.entry.shape[0];
  }
  // The value of stored cell (ix, iy), iy = 0 the southern row; labels give the class index
  // (-1 unknown).
  value(ix: number, iy: number): number {
    return decodeCode(this.entry, this.codes[iy * this.nx + ix]);
  }
  values(): Float32Array {
    const out = new Float32Array(this.codes.length);
    const lut = decodeTable(this.entry);
    for (let i = 0; i < out.length; ++i) out[i] = lut[this.codes[i]];
    return out;
  }
}

function littleEndianUint16(buffer: ArrayBuffer): Uint16Array {
  const probe = new Uint8Array(new Uint16Array([1]).buffer);
  if (probe[0] === 1) return new Uint16Array(buffer);
  const view = new DataView(buffer);
  const out = new Uint16Array(buffer.byteLength / 2);
  for (let i = 0; i < out.length; ++i) out[i] = view.getUint16(2 * i, true);
  return out;
}

export function decodeCode(e: LayerEntry, code: number): number {
  if (code === e.codes.unknown) return e.kind === 'label' ? -1 : NaN;
  if (e.kind === 'label') return code;
  if (code === e.codes.plus_infinity) return Infinity;
  if (code === e.codes.minus_infinity) return -Infinity;
  return (e.offset ?? 0) + (e.scale ?? 1) * code;
}

// Every code's value, for decoding a whole raster by lookup.
export function decodeTable(e: LayerEntry): Float32Array {
  const n = e.dtype === 'uint16' ? 65536 : 256;
  const lut = new Float32Array(n);
  for (let c = 0; c < n; ++c) lut[c] = decodeCode(e, c);
  return lut;
}

export interface Trajectory {
  t: Float64Array;
  x: Float64Array;
  y: Float64Array;
  yaw: Float64Array;
  speed: Float64Array;
  pitch: Float64Array;
  roll: Float64Array;
  crossTrack: Float64Array;
  length: number;
}

export function parseTrajectory(text: string): Trajectory {
  const table = parseCsv(text);
  const get = (...names: string[]) => {
    const i = column(table, ...names);
    return i >= 0 ? numericColumn(table, i) : new Float64Array(table.rows.length).fill(NaN);
  };
  return {
    t: get('t_s', 't'),
    x: get('x_m', 'x'),
    y: get('y_m', 'y'),
    yaw: get('yaw_rad', 'yaw'),
    speed: get('speed_mps'),
    pitch: get('pitch_rad'),
    roll: get('roll_rad'),
    crossTrack: get('cross_track_m'),
    length: table.rows.length,
  };
}

// The last sample at or before t (0 when t precedes them all).
export function sampleAt(times: Float64Array, t: number): number {
  let lo = 0,
    hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// The plan committed at time t: the last one produced at or before it.
export function planAt(plans: Plan[], t: number): number {
  let k = -1;
  for (let i = 0; i < plans.length; ++i) if (plans[i].t <= t + 1e-9) k = i;
  return k;
}
