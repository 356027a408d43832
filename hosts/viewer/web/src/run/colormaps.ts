// The same colours as the hosts' PNG figures (hosts/common/colormap.cpp): viridis for values,
// Paul Tol's schemes for soil classes, grey for unknown, black for obstacles.
export type Rgb = [number, number, number];

const VIRIDIS: Rgb[] = [
  [0.267, 0.005, 0.329], [0.282, 0.095, 0.417], [0.279, 0.175, 0.483], [0.259, 0.252, 0.525],
  [0.23, 0.322, 0.546], [0.199, 0.388, 0.555], [0.173, 0.449, 0.558], [0.149, 0.508, 0.557],
  [0.128, 0.567, 0.551], [0.12, 0.622, 0.535], [0.154, 0.68, 0.504], [0.239, 0.736, 0.456],
  [0.361, 0.786, 0.388], [0.506, 0.829, 0.3], [0.668, 0.862, 0.196], [0.835, 0.886, 0.103],
  [0.993, 0.906, 0.144],
];

const CATEGORIES: Rgb[] = [
  [0.267, 0.467, 0.667], [0.933, 0.4, 0.467], [0.133, 0.533, 0.2], [0.8, 0.733, 0.267],
  [0.4, 0.8, 0.933], [0.667, 0.2, 0.467], [0.2, 0.133, 0.533], [0.267, 0.667, 0.6],
  [0.6, 0.6, 0.2], [0.867, 0.8, 0.467], [0.533, 0.133, 0.333], [0.067, 0.467, 0.2],
  [0.8, 0.4, 0.467], [0.667, 0.267, 0.6],
];

export const UNKNOWN: Rgb = [0.62, 0.62, 0.62];
export const OBSTACLE: Rgb = [0, 0, 0];

function lerp(table: Rgb[], t: number): Rgb {
  if (!(t > 0)) return table[0];
  if (t >= 1) return table[table.length - 1];
  const x = t * (table.length - 1);
  const i = Math.floor(x);
  const f = x - i;
  const a = table[i],
    b = table[i + 1];
  return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
}

export const viridis = (t: number): Rgb => lerp(VIRIDIS, t);

// Blue - white - red around 0 (t = 0.5), for differences.
const DIVERGING: Rgb[] = [
  [0.129, 0.4, 0.675], [0.404, 0.663, 0.812], [0.82, 0.898, 0.941], [0.969, 0.969, 0.969],
  [0.992, 0.859, 0.78], [0.937, 0.541, 0.384], [0.698, 0.094, 0.169],
];
export const diverging = (t: number): Rgb => lerp(DIVERGING, t);

export function category(i: number): Rgb {
  const n = CATEGORIES.length;
  return CATEGORIES[((i % n) + n) % n];
}

export function css(c: Rgb, alpha = 1): string {
  const [r, g, b] = c.map((v) => Math.round(v * 255));
  return alpha === 1 ? `rgb(${r},${g},${b})` : `rgba(${r},${g},${b},${alpha})`;
}

export function gradientCss(map: (t: number) => Rgb, steps = 16): string {
  const stops = [];
  for (let k = 0; k <= steps; ++k) stops.push(css(map(k / steps)));
  return `linear-gradient(to top, ${stops.join(',')})`;
}
