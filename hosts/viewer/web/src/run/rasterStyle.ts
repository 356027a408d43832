// How a layer is coloured, cell by cell, into an RGBA image (north up).
import { category, diverging, OBSTACLE, Rgb, UNKNOWN, viridis } from './colormaps';
import { Raster } from '../data/viewFormat';

export interface LegendSpec {
  kind: 'bar' | 'classes';
  title: string;
  unit: string;
  min?: number;
  max?: number;
  colormap?: (t: number) => Rgb;
  classes?: { name: string; colour: Rgb }[];
  extra: { name: string; colour: Rgb }[];
}

export interface Styled {
  image: ImageData;
  legend: LegendSpec;
}

// A raster of float values (derived layers) or of stored codes.
export interface FloatField {
  nx: number;
  ny: number;
  values: Float32Array;
}

function put(image: ImageData, nx: number, ny: number, i: number, c: Rgb, alpha = 255) {
  // Row iy = 0 is the southern edge: it goes to the bottom of the image.
  const ix = i % nx,
    iy = (i / nx) | 0;
  const o = ((ny - 1 - iy) * nx + ix) * 4;
  image.data[o] = c[0] * 255;
  image.data[o + 1] = c[1] * 255;
  image.data[o + 2] = c[2] * 255;
  image.data[o + 3] = alpha;
}

function blankImage(nx: number, ny: number): ImageData {
  return new ImageData(nx, ny);
}

// Values through viridis: a lookup on the stored code, which is linear in the value.
export function styleFloat(r: Raster): Styled {
  const e = r.entry;
  const image = blankImage(r.nx, r.ny);
  const lut: Rgb[] = new Array(65536);
  const maxFinite = e.codes.max_finite ?? 65532;
  for (let c = 0; c <= maxFinite; ++c) lut[c] = viridis(c / maxFinite);
  lut[e.codes.unknown] = UNKNOWN;
  if (e.codes.plus_infinity !== undefined) lut[e.codes.plus_infinity] = OBSTACLE;
  if (e.codes.minus_infinity !== undefined) lut[e.codes.minus_infinity] = OBSTACLE;
  for (let i = 0; i < r.codes.length; ++i) put(image, r.nx, r.ny, i, lut[r.codes[i]]);
  return { image, legend: barLegend(e.name, e.unit, e.min ?? 0, e.max ?? 0, viridis, e.cells) };
}

export function styleLabels(r: Raster): Styled {
  const e = r.entry;
  const image = blankImage(r.nx, r.ny);
  for (let i = 0; i < r.codes.length; ++i) {
    const c = r.codes[i];
    put(image, r.nx, r.ny, i, c === e.codes.unknown ? UNKNOWN : category(c));
  }
  const classes = (e.legend ?? []).map((name, i) => ({ name, colour: category(i) }));
  return {
    image,
    legend: { kind: 'classes', title: e.name, unit: '', classes, extra: [{ name: 'unknown', colour: UNKNOWN }] },
  };
}

const FREE: Rgb = [0.96, 0.96, 0.93];
const OCCUPIED: Rgb = [0.55, 0.08, 0.08];

export function styleOccupancy(r: Raster): Styled {
  const e = r.entry;
  const image = blankImage(r.nx, r.ny);
  for (let i = 0; i < r.codes.length; ++i) {
    const v = r.value(i % r.nx, (i / r.nx) | 0);
    put(image, r.nx, r.ny, i, Number.isNaN(v) ? UNKNOWN : v > 0.5 ? OCCUPIED : FREE);
  }
  return {
    image,
    legend: {
      kind: 'classes',
      title: e.name,
      unit: '',
      classes: [
        { name: 'free', colour: FREE },
        { name: 'occupied', colour: OCCUPIED },
      ],
      extra: [{ name: 'unknown', colour: UNKNOWN }],
    },
  };
}

// Elevation as shaded relief: viridis by height, shaded by a light from the north-west 45°
// up (the cartographers' convention).
export function styleRelief(field: FloatField, resolution: number, title: string): Styled {
  const { nx, ny, values } = field;
  const image = blankImage(nx, ny);
  const [lo, hi] = finiteRange(values);
  const az = (315 * Math.PI) / 180,
    alt = Math.PI / 4;
  // Light direction in ENU: azimuth clockwise from north.
  const lx = Math.sin(az) * Math.cos(alt),
    ly = Math.cos(az) * Math.cos(alt),
    lz = Math.sin(alt);
  const at = (ix: number, iy: number) =>
    values[Math.min(ny - 1, Math.max(0, iy)) * nx + Math.min(nx - 1, Math.max(0, ix))];
  for (let iy = 0; iy < ny; ++iy)
    for (let ix = 0; ix < nx; ++ix) {
      const i = iy * nx + ix;
      const h = values[i];
      if (!Number.isFinite(h)) {
        put(image, nx, ny, i, Number.isNaN(h) ? UNKNOWN : OBSTACLE);
        continue;
      }
      let gx = (at(ix + 1, iy) - at(ix - 1, iy)) / (2 * resolution);
      let gy = (at(ix, iy + 1) - at(ix, iy - 1)) / (2 * resolution);
      if (!Number.isFinite(gx)) gx = 0;
      if (!Number.isFinite(gy)) gy = 0;
      const norm = Math.hypot(gx, gy, 1);
      const shade = Math.max(0, (-gx * lx - gy * ly + lz) / norm);
      const base = viridis(hi > lo ? (h - lo) / (hi - lo) : 0.5);
      const k = 0.35 + 0.65 * shade;
      put(image, nx, ny, i, [base[0] * k, base[1] * k, base[2] * k]);
    }
  return { image, legend: barLegend(title, 'm', lo, hi, viridis) };
}

// Differences (mosaic - prior, UCB - mean) on a diverging scale symmetric around 0.
export function styleDifference(field: FloatField, title: string, unit: string): Styled {
  const { nx, ny, values } = field;
  const image = blankImage(nx, ny);
  const [lo, hi] = finiteRange(values);
  const m = Math.max(Math.abs(lo), Math.abs(hi)) || 1;
  for (let i = 0; i < values.length; ++i) {
    const v = values[i];
    put(image, nx, ny, i, Number.isNaN(v) ? UNKNOWN : !Number.isFinite(v) ? OBSTACLE : diverging(0.5 + v / (2 * m)));
  }
  return { image, legend: barLegend(title, unit, -m, m, diverging) };
}

export function finiteRange(values: Float32Array): [number, number] {
  let lo = Infinity,
    hi = -Infinity;
  for (let i = 0; i < values.length; ++i) {
    const v = values[i];
    if (Number.isFinite(v)) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  return lo <= hi ? [lo, hi] : [0, 0];
}

function barLegend(
  title: string,
  unit: string,
  min: number,
  max: number,
  colormap: (t: number) => Rgb,
  cells?: Record<string, number>,
): LegendSpec {
  const extra = [{ name: 'unknown', colour: UNKNOWN }];
  if (!cells || (cells.plus_infinity ?? 0) + (cells.minus_infinity ?? 0) > 0)
    extra.push({ name: 'obstacle / lethal (∞)', colour: OBSTACLE });
  return { kind: 'bar', title, unit, min, max, colormap, extra };
}
