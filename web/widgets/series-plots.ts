// Small live line plots of named quantities over steps (uPlot), one chart per quantity, side by side.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

export interface Series {
  key: string;
  label: string;
}

const HEIGHT = 70;
const AXIS = { stroke: '#9aa3b2', grid: { stroke: '#2a2e37', width: 1 }, ticks: { stroke: '#2a2e37', width: 1 }, font: '9px system-ui' };
const fmt = (v: number) => (Math.abs(v) >= 1e4 || (v !== 0 && Math.abs(v) < 1e-2) ? v.toExponential(1) : String(+v.toPrecision(3)));

function range(_u: uPlot, lo: number, hi: number): uPlot.Range.MinMax {
  if (!(Number.isFinite(lo) && Number.isFinite(hi))) return [0, 1];
  const span = hi - lo;
  const pad = span > 1e-9 * Math.max(Math.abs(hi), Math.abs(lo)) ? span * 0.08 : Math.abs(hi) * 0.05 || 1;
  return [lo - pad, hi + pad];
}

export class SeriesPlots {
  readonly root = document.createElement('div');
  private readonly charts: uPlot[] = [];
  private readonly xs: number[] = [];
  private readonly ys: number[][];
  private pending = 0;

  constructor(parent: HTMLElement, private readonly series: Series[]) {
    this.root.className = 'series-plots';
    this.ys = series.map(() => []);
    parent.append(this.root);
    for (const s of series) {
      const cell = document.createElement('div');
      cell.className = 'plot-cell';
      cell.dataset.plot = s.key;
      const label = document.createElement('div');
      label.className = 'plot-label';
      label.textContent = s.label;
      cell.append(label);
      this.root.append(cell);
      const chart = new uPlot({
        width: 80, height: HEIGHT, padding: [4, 6, 0, 0], legend: { show: false }, cursor: { show: false },
        scales: { x: { time: false }, y: { range } },
        axes: [{ ...AXIS, size: 16, space: 30 }, { ...AXIS, size: 36, values: (_u, s) => s.map(fmt) }],
        series: [{}, { stroke: '#e0a458', width: 1.25, points: { show: false } }],
      }, [[], []], cell);
      this.charts.push(chart);
      // Each chart follows its cell's width (the cells share the row equally).
      new ResizeObserver(() => {
        const w = Math.max(60, Math.floor(cell.clientWidth));
        if (w !== chart.width) chart.setSize({ width: w, height: HEIGHT });
      }).observe(cell);
    }
  }

  clear(): void {
    this.xs.length = 0;
    this.ys.forEach((y) => (y.length = 0));
    this.schedule();
  }

  push(x: number, values: Record<string, number>): void {
    this.xs.push(x);
    this.series.forEach((s, i) => this.ys[i].push(values[s.key]));
    this.schedule();
  }

  private schedule(): void {
    if (!this.pending) this.pending = requestAnimationFrame(() => this.redraw());
  }

  private redraw(): void {
    this.pending = 0;
    this.charts.forEach((c, i) => c.setData([this.xs, this.ys[i]]));
  }
}
