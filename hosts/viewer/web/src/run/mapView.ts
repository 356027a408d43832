// The map: a raster (and an optional second one to swipe against) drawn cell-exact with pan and
// zoom, and the paths, the vehicle and the markers drawn over it in world coordinates.
import { Grid } from '../data/viewFormat';

export interface Overlay {
  draw(ctx: CanvasRenderingContext2D, view: MapView): void;
}

export class MapView {
  readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;
  private image: HTMLCanvasElement | null = null;
  private compare: HTMLCanvasElement | null = null;
  private swipe = 0.5; // fraction of the width left of the split
  private grid: Grid | null = null;
  private bounds: [number, number, number, number] = [0, 0, 1, 1];
  // The world point at the canvas centre and the pixels per metre.
  private cx = 0;
  private cy = 0;
  private scale = 1;
  private overlays: Overlay[] = [];
  private pending = false;
  onHover: (x: number, y: number, inside: boolean) => void = () => {};

  constructor(parent: HTMLElement) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'map-canvas';
    this.canvas.dataset.testid = 'map-canvas';
    parent.appendChild(this.canvas);
    this.ctx = this.canvas.getContext('2d')!;
    new ResizeObserver(() => this.resize()).observe(parent);
    this.installPanZoom();
    this.resize();
  }

  // The world rectangle to fit: the grid, or the paths when there is no raster.
  setBounds(x0: number, y0: number, x1: number, y1: number) {
    this.bounds = [x0, y0, x1, y1];
    this.fit();
  }

  setGrid(grid: Grid) {
    this.grid = grid;
  }

  setImage(image: ImageData | null) {
    this.image = image ? toCanvas(image) : null;
    this.redraw();
  }

  setCompare(image: ImageData | null) {
    this.compare = image ? toCanvas(image) : null;
    this.redraw();
  }

  setSwipe(fraction: number) {
    this.swipe = fraction;
    this.redraw();
  }

  setOverlays(o: Overlay[]) {
    this.overlays = o;
    this.redraw();
  }

  fit() {
    const [x0, y0, x1, y1] = this.bounds;
    const w = this.canvas.clientWidth || 1,
      h = this.canvas.clientHeight || 1;
    this.cx = (x0 + x1) / 2;
    this.cy = (y0 + y1) / 2;
    this.scale = 0.95 * Math.min(w / Math.max(x1 - x0, 1e-6), h / Math.max(y1 - y0, 1e-6));
    this.redraw();
  }

  centreOn(x: number, y: number, metresAcross?: number) {
    this.cx = x;
    this.cy = y;
    if (metresAcross) this.scale = (this.canvas.clientWidth || 1) / metresAcross;
    this.redraw();
  }

  toScreen(x: number, y: number): [number, number] {
    const w = this.canvas.clientWidth,
      h = this.canvas.clientHeight;
    return [(x - this.cx) * this.scale + w / 2, h / 2 - (y - this.cy) * this.scale];
  }

  toWorld(sx: number, sy: number): [number, number] {
    const w = this.canvas.clientWidth,
      h = this.canvas.clientHeight;
    return [(sx - w / 2) / this.scale + this.cx, (h / 2 - sy) / this.scale + this.cy];
  }

  get pixelsPerMetre() {
    return this.scale;
  }

  redraw() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.draw();
    });
  }

  // Synchronous, for tests and screenshots.
  draw() {
    const ctx = this.ctx;
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const w = this.canvas.clientWidth,
      h = this.canvas.clientHeight;
    ctx.fillStyle = '#e9ecef';
    ctx.fillRect(0, 0, w, h);
    if (this.grid && this.image) {
      this.drawRaster(this.image, 0, w);
      if (this.compare) {
        const split = this.swipe * w;
        this.drawRaster(this.compare, split, w);
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.moveTo(split, 0);
        ctx.lineTo(split, h);
        ctx.stroke();
      }
    }
    for (const o of this.overlays) o.draw(ctx, this);
  }

  private drawRaster(image: HTMLCanvasElement, clipFrom: number, clipTo: number) {
    const g = this.grid!;
    const ctx = this.ctx;
    const [sx, sy] = this.toScreen(g.origin[0], g.origin[1] + g.ny * g.resolution);
    const size = g.resolution * this.scale;
    ctx.save();
    ctx.beginPath();
    ctx.rect(clipFrom, 0, clipTo - clipFrom, this.canvas.clientHeight);
    ctx.clip();
    ctx.imageSmoothingEnabled = false; // each cell as it is: no averaging across obstacles
    ctx.drawImage(image, sx, sy, g.nx * size, g.ny * size);
    ctx.restore();
  }

  private resize() {
    const dpr = window.devicePixelRatio || 1;
    const rect = this.canvas.parentElement!.getBoundingClientRect();
    const first = this.canvas.width === 300 && this.canvas.height === 150;
    this.canvas.width = Math.max(1, Math.round(rect.width * dpr));
    this.canvas.height = Math.max(1, Math.round(rect.height * dpr));
    this.canvas.style.width = `${rect.width}px`;
    this.canvas.style.height = `${rect.height}px`;
    if (first) this.fit();
    else this.redraw();
  }

  private installPanZoom() {
    let drag: { x: number; y: number; cx: number; cy: number } | null = null;
    this.canvas.addEventListener('pointerdown', (e) => {
      drag = { x: e.offsetX, y: e.offsetY, cx: this.cx, cy: this.cy };
      this.canvas.setPointerCapture(e.pointerId);
    });
    this.canvas.addEventListener('pointerup', () => (drag = null));
    this.canvas.addEventListener('pointermove', (e) => {
      if (drag) {
        this.cx = drag.cx - (e.offsetX - drag.x) / this.scale;
        this.cy = drag.cy + (e.offsetY - drag.y) / this.scale;
        this.redraw();
      }
      const [x, y] = this.toWorld(e.offsetX, e.offsetY);
      this.onHover(x, y, true);
    });
    this.canvas.addEventListener('pointerleave', () => this.onHover(0, 0, false));
    this.canvas.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const [x, y] = this.toWorld(e.offsetX, e.offsetY);
        const k = Math.exp(-e.deltaY * 0.0015);
        this.scale = Math.min(Math.max(this.scale * k, 0.01), 2000);
        // Keep the point under the cursor where it is.
        const [x2, y2] = this.toWorld(e.offsetX, e.offsetY);
        this.cx += x - x2;
        this.cy += y - y2;
        this.redraw();
      },
      { passive: false },
    );
  }
}

function toCanvas(image: ImageData): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = image.width;
  c.height = image.height;
  c.getContext('2d')!.putImageData(image, 0, 0);
  return c;
}
