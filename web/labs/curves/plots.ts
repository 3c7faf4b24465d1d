// Live plots of a panel's metrics over steps: four small uPlot charts (energy, total length,
// closure error, turning number), fed from the runner's history plus its current report.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import type { History, Metric } from './history';
import { METRICS } from './history';

const LABELS: Record<Metric, string> = {
  energy: 'energy',
  length: 'length',
  closure_error: 'closure error',
  turning_number: 'turning number',
};

const PLOT_HEIGHT = 74;
const AXIS = { stroke: '#9aa3b2', grid: { stroke: '#2a2e37', width: 1 }, ticks: { stroke: '#2a2e37', width: 1 }, font: '9px system-ui', size: 24 };

/** y range with a margin; a flat series gets a band around its value instead of [0, 100]. */
function padRange(_u: uPlot, lo: number, hi: number): uPlot.Range.MinMax {
  if (!(Number.isFinite(lo) && Number.isFinite(hi))) return [0, 1];
  const span = hi - lo;
  const pad = span > 1e-9 * Math.max(Math.abs(hi), Math.abs(lo)) ? span * 0.08 : Math.abs(hi) * 0.05 || 1;
  return [lo - pad, hi + pad];
}

function options(width: number): uPlot.Options {
  return {
    width,
    height: PLOT_HEIGHT,
    padding: [6, 8, 0, 0],
    legend: { show: false },
    cursor: { show: false },
    scales: { x: { time: false }, y: { range: padRange } },
    axes: [
      { ...AXIS, size: 18, space: 34, gap: 2, values: (_u, splits) => splits.map((v) => (v >= 1000 ? `${+(v / 1000).toPrecision(3)}k` : String(v))) },
      { ...AXIS, size: 38, gap: 2, values: (_u, splits) => splits.map((v) => (Math.abs(v) >= 1e4 || (v !== 0 && Math.abs(v) < 1e-2) ? v.toExponential(0) : String(+v.toPrecision(3)))) },
    ],
    series: [{}, { stroke: '#e0a458', width: 1.25, points: { show: false } }],
  };
}

export class MetricPlots {
  readonly root = document.createElement('div');
  private readonly plots = new Map<Metric, uPlot>();
  private readonly observer: ResizeObserver;
  private width = 0;

  constructor(parent: HTMLElement) {
    this.root.className = 'curve-plots';
    parent.append(this.root);
    this.observer = new ResizeObserver(() => this.resize());
    this.observer.observe(this.root);
  }

  private cellWidth(): number {
    return Math.max(80, Math.floor(this.root.clientWidth / 2) - 4);
  }

  private resize(): void {
    const w = this.cellWidth();
    if (this.root.clientWidth === 0 || w === this.width) return;
    this.width = w;
    if (this.plots.size === 0) {
      for (const m of METRICS) {
        const cell = document.createElement('div');
        cell.dataset.plot = m;
        const label = document.createElement('div');
        label.className = 'plot-label';
        label.textContent = LABELS[m];
        cell.append(label);
        this.root.append(cell);
        this.plots.set(m, new uPlot(options(w), [[], []], cell));
      }
    } else {
      for (const p of this.plots.values()) p.setSize({ width: w, height: PLOT_HEIGHT });
    }
  }

  /** Redraw from the history, ending at the current values. */
  update(h: History, current: { step: number } & Record<Metric, number>): void {
    if (this.plots.size === 0) return;
    const xs = h.steps.slice();
    const tail = xs.length === 0 || xs[xs.length - 1] !== current.step;
    if (tail) xs.push(current.step);
    for (const [m, plot] of this.plots) {
      const ys = h.values[m].slice();
      if (tail) ys.push(current[m]);
      plot.setData([xs, ys]);
    }
  }
}
