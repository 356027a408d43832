// Per-tick module timings (Chart.js): a line per module that ran every tick, against sim time,
// with the slider's time marked; and the distribution of every module's samples.
import {
  Chart,
  Decimation,
  Legend,
  LinearScale,
  LineController,
  LineElement,
  LogarithmicScale,
  CategoryScale,
  PointElement,
  Tooltip,
  Plugin,
} from 'chart.js';
import { BoxPlotController, BoxAndWiskers } from '@sgratzl/chartjs-chart-boxplot';
import { Ticks } from '../data/viewFormat';

Chart.register(
  LineController, LineElement, PointElement, LinearScale, LogarithmicScale, CategoryScale,
  Decimation, Legend, Tooltip, BoxPlotController, BoxAndWiskers,
);

const COLOURS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f'];

export class TimingCharts {
  private readonly line: Chart;
  private cursor = 0;

  constructor(lineCanvas: HTMLCanvasElement, boxCanvas: HTMLCanvasElement, ticks: Ticks) {
    const modules = Object.keys(ticks.per_tick).sort((a, b) => (a === 'total' ? -1 : b === 'total' ? 1 : a.localeCompare(b)));
    const dt = 1 / ticks.rate_hz;
    const self = this;
    const cursorPlugin: Plugin<'line'> = {
      id: 'tpCursor',
      afterDatasetsDraw(chart) {
        const x = chart.scales.x.getPixelForValue(self.cursor);
        const { top, bottom } = chart.chartArea;
        const ctx = chart.ctx;
        ctx.save();
        ctx.strokeStyle = '#d62728';
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.moveTo(x, top);
        ctx.lineTo(x, bottom);
        ctx.stroke();
        ctx.restore();
      },
    };
    this.line = new Chart(lineCanvas, {
      type: 'line',
      data: {
        datasets: modules.map((m, k) => ({
          label: m,
          data: ticks.per_tick[m].map((y, i) => ({ x: i * dt, y })),
          borderColor: COLOURS[k % COLOURS.length],
          borderWidth: 1,
          pointRadius: 0,
          indexAxis: 'x' as const,
        })),
      },
      options: {
        animation: false,
        parsing: false,
        normalized: true,
        responsive: true,
        maintainAspectRatio: false,
        interaction: { mode: 'nearest', axis: 'x', intersect: false },
        plugins: {
          decimation: { enabled: true, algorithm: 'lttb', samples: 800 },
          legend: { position: 'top' },
          tooltip: { enabled: true },
        },
        scales: {
          x: { type: 'linear', title: { display: true, text: 'sim time [s]' } },
          y: { type: 'linear', beginAtZero: true, title: { display: true, text: 'wall time per tick [ms]' } },
        },
      },
      plugins: [cursorPlugin],
    });
    const all = { ...ticks.per_call, ...ticks.per_tick };
    const names = Object.keys(all).filter((m) => all[m].length > 0).sort();
    new Chart(boxCanvas, {
      type: 'boxplot',
      data: {
        labels: names.map((m) => `${m} (${all[m].length}${ticks.per_tick[m] ? ' ticks' : ' calls'})`),
        datasets: [
          {
            label: 'ms per tick or call',
            // A log axis has no 0: the 0.1 us rounding quantum stands in for it.
            data: names.map((m) => all[m].map((v) => Math.max(v, 1e-4))),
            backgroundColor: 'rgba(31,119,180,0.25)',
            borderColor: '#1f77b4',
            borderWidth: 1,
            outlierRadius: 1.5,
            itemRadius: 0,
          },
        ],
      },
      options: {
        animation: false,
        responsive: true,
        maintainAspectRatio: false,
        indexAxis: 'y',
        plugins: { legend: { display: false } },
        scales: {
          x: {
            type: 'logarithmic',
            title: { display: true, text: 'ms (log)' },
            ticks: { callback: (v) => (isDecade(Number(v)) ? formatMs(Number(v)) : '') },
          },
          y: { ticks: { autoSkip: false } },
        },
      },
    });
  }

  // A log y axis shows the modules' milliseconds beside the re-seeds' seconds.
  setLogScale(log: boolean) {
    const y = this.line.options.scales!.y!;
    (y as { type: string }).type = log ? 'logarithmic' : 'linear';
    (y as { beginAtZero?: boolean }).beginAtZero = !log;
    for (const d of this.line.data.datasets)
      for (const p of d.data as { x: number; y: number; raw?: number }[]) {
        if (p.raw === undefined) p.raw = p.y;
        p.y = log ? Math.max(p.raw, 1e-4) : p.raw;
      }
    this.line.update();
  }

  setTime(t: number) {
    this.cursor = t;
    this.line.draw();
  }

  get moduleCount() {
    return this.line.data.datasets.length;
  }
}

function isDecade(v: number): boolean {
  const e = Math.log10(v);
  return Math.abs(e - Math.round(e)) < 1e-9;
}

function formatMs(v: number): string {
  if (v >= 1000) return `${v / 1000} s`;
  if (v >= 1) return `${v} ms`;
  if (v >= 1e-3) return `${v * 1000} µs`;
  return `${v * 1e6} ns`;
}
