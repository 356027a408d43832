// What is drawn over the map: the seed, the repairs and the committed path, the driven
// trajectory up to the slider's time, the vehicle, start, goal and where the trial failed.
import { Paths, Plan, Trajectory } from '../data/viewFormat';
import { MapView, Overlay } from './mapView';

export interface PathLayers {
  seed: boolean;
  repairs: boolean;
  committed: boolean;
  trajectory: boolean;
}

export interface ReplayState {
  sample: number; // trajectory index at the slider
  plan: number; // the plan committed then (-1 none)
  highlight: number; // a plan picked in the repair list (-1 none)
}

const SEED = '#1f77b4';
const REPAIR = '#ff7f0e';
const COMMITTED = '#d62728';
const DRIVEN = '#111';

function polyline(ctx: CanvasRenderingContext2D, view: MapView, xs: ArrayLike<number>, ys: ArrayLike<number>, n = xs.length) {
  ctx.beginPath();
  // Sub-pixel steps add nothing but time on a 10k-sample path.
  let lx = NaN,
    ly = NaN;
  for (let i = 0; i < n; ++i) {
    const [sx, sy] = view.toScreen(xs[i], ys[i]);
    if (i === 0) ctx.moveTo(sx, sy);
    else if (i === n - 1 || Math.abs(sx - lx) + Math.abs(sy - ly) >= 0.75) ctx.lineTo(sx, sy);
    else continue;
    lx = sx;
    ly = sy;
  }
  ctx.stroke();
}

function planPath(ctx: CanvasRenderingContext2D, view: MapView, p: Plan) {
  polyline(ctx, view, p.path.x, p.path.y);
}

function cross(ctx: CanvasRenderingContext2D, sx: number, sy: number, r: number) {
  ctx.beginPath();
  ctx.moveTo(sx - r, sy - r);
  ctx.lineTo(sx + r, sy + r);
  ctx.moveTo(sx - r, sy + r);
  ctx.lineTo(sx + r, sy - r);
  ctx.stroke();
}

function pose(ctx: CanvasRenderingContext2D, view: MapView, x: number, y: number, yaw: number, fill: string, label: string) {
  const [sx, sy] = view.toScreen(x, y);
  ctx.save();
  ctx.translate(sx, sy);
  ctx.rotate(-yaw);
  ctx.fillStyle = fill;
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  ctx.moveTo(9, 0);
  ctx.lineTo(-6, 6);
  ctx.lineTo(-6, -6);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  ctx.restore();
  ctx.fillStyle = '#111';
  ctx.font = '12px sans-serif';
  ctx.fillText(label, sx + 10, sy - 8);
}

export class RunOverlay implements Overlay {
  constructor(
    private readonly paths: Paths | null,
    private readonly trajectory: Trajectory,
    private readonly show: PathLayers,
    private readonly state: ReplayState,
    private readonly footprint: [number, number],
  ) {}

  draw(ctx: CanvasRenderingContext2D, view: MapView) {
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    const plans = this.paths?.plans ?? [];
    if (this.show.repairs) {
      ctx.setLineDash([6, 4]);
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = REPAIR;
      for (let i = 1; i < plans.length; ++i) if (i !== this.state.plan) planPath(ctx, view, plans[i]);
      ctx.setLineDash([]);
    }
    if (this.show.seed && plans.length > 0) {
      ctx.lineWidth = 2;
      ctx.strokeStyle = SEED;
      planPath(ctx, view, plans[0]);
    }
    if (this.show.committed && this.state.plan >= 0) {
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = COMMITTED;
      planPath(ctx, view, plans[this.state.plan]);
    }
    if (this.state.highlight >= 0 && plans[this.state.highlight]) {
      ctx.lineWidth = 5;
      ctx.strokeStyle = 'rgba(255, 215, 0, 0.85)';
      planPath(ctx, view, plans[this.state.highlight]);
    }
    const t = this.trajectory;
    if (this.show.trajectory && t.length > 0) {
      ctx.lineWidth = 1;
      ctx.strokeStyle = 'rgba(0,0,0,0.25)';
      polyline(ctx, view, t.x, t.y);
      ctx.lineWidth = 2.5;
      ctx.strokeStyle = DRIVEN;
      polyline(ctx, view, t.x, t.y, this.state.sample + 1);
    }
    // Where each repair or re-seed was made: the vehicle's position then.
    if (this.show.repairs)
      for (let i = 1; i < plans.length; ++i) {
        const k = sampleIndex(t, plans[i].t);
        if (k < 0) continue;
        const [sx, sy] = view.toScreen(t.x[k], t.y[k]);
        ctx.fillStyle = plans[i].action === 'reseeded' ? '#9467bd' : REPAIR;
        ctx.beginPath();
        ctx.arc(sx, sy, 4, 0, 2 * Math.PI);
        ctx.fill();
      }
    if (this.paths) {
      const [gx, gy, gyaw] = this.paths.goal;
      const [x0, y0, yaw0] = this.paths.start;
      pose(ctx, view, x0, y0, yaw0, '#2ca02c', 'start');
      pose(ctx, view, gx, gy, gyaw, '#17becf', 'goal');
    }
    if (t.length > 0) this.vehicle(ctx, view, this.state.sample);
    const f = this.failurePoint();
    if (f) {
      const [sx, sy] = view.toScreen(f[0], f[1]);
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 6;
      cross(ctx, sx, sy, 9);
      ctx.strokeStyle = '#e00';
      ctx.lineWidth = 3;
      cross(ctx, sx, sy, 9);
    }
  }

  // A judged failure has a place; a planner failure or a timeout ends where the vehicle stood.
  failurePoint(): [number, number] | null {
    const outcome = this.paths?.outcome;
    if (!outcome || outcome === 'success') return null;
    if (this.paths?.failure) return [this.paths.failure.x, this.paths.failure.y];
    const t = this.trajectory;
    if (t.length > 0) return [t.x[t.length - 1], t.y[t.length - 1]];
    return this.paths ? [this.paths.start[0], this.paths.start[1]] : null;
  }

  private vehicle(ctx: CanvasRenderingContext2D, view: MapView, k: number) {
    const t = this.trajectory;
    const [sx, sy] = view.toScreen(t.x[k], t.y[k]);
    const ppm = view.pixelsPerMetre;
    // The footprint to scale, never smaller than a readable marker.
    const l = Math.max(this.footprint[0] * ppm, 14),
      w = Math.max(this.footprint[1] * ppm, 9);
    ctx.save();
    ctx.translate(sx, sy);
    ctx.rotate(-t.yaw[k]);
    ctx.fillStyle = '#ffd400';
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 1.5;
    ctx.fillRect(-l / 2, -w / 2, l, w);
    ctx.strokeRect(-l / 2, -w / 2, l, w);
    ctx.beginPath();
    ctx.moveTo(l / 2, 0);
    ctx.lineTo(l / 2 - Math.min(l, w) / 2, -w / 2);
    ctx.lineTo(l / 2 - Math.min(l, w) / 2, w / 2);
    ctx.closePath();
    ctx.fillStyle = '#111';
    ctx.fill();
    ctx.restore();
  }
}

function sampleIndex(t: Trajectory, time: number): number {
  if (t.length === 0) return -1;
  let lo = 0,
    hi = t.length - 1;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (t.t[mid] < time) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
