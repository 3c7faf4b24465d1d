// A panel's curve view: the current curve over the faint initial one, fitted to both.
import { Canvas2D, curvePath } from './canvas2d';
import { bounds } from './geometry';

export class CurveView {
  private readonly c: Canvas2D;
  private initial: Float64Array = new Float64Array();
  private current: Float64Array = new Float64Array();
  private open = false;
  frames = 0;

  constructor(parent: HTMLElement) {
    this.c = new Canvas2D(parent, () => this.draw());
  }

  get canvas(): HTMLCanvasElement {
    return this.c.canvas;
  }

  setInitial(xy: Float64Array): void {
    this.initial = xy;
  }

  /** Draw `xy` (an open chain when `open`, with the closing gap dashed). */
  show(xy: Float64Array, open: boolean): void {
    this.current = xy;
    this.open = open;
    this.draw();
  }

  draw(): void {
    const { width: w, height: h } = this.c;
    if (w < 2 || h < 2) return;
    const ctx = this.c.begin();
    const b = bounds(this.current, bounds(this.initial));
    const span = Math.max(b.maxX - b.minX, b.maxY - b.minY);
    if (!(span > 0 && Number.isFinite(span))) return;
    const pad = 10;
    const s = Math.min(w - 2 * pad, h - 2 * pad) / span;
    const ox = w / 2 - s * (b.minX + b.maxX) / 2, oy = h / 2 + s * (b.minY + b.maxY) / 2;
    ctx.lineJoin = 'round';
    ctx.lineWidth = 1;
    ctx.strokeStyle = 'rgba(154, 163, 178, 0.35)';
    ctx.stroke(curvePath(this.initial, s, ox, oy, true));
    ctx.lineWidth = 1.75;
    ctx.strokeStyle = '#e0a458';
    ctx.stroke(curvePath(this.current, s, ox, oy, !this.open));
    const n = this.current.length / 2;
    if (this.open && n > 1) {
      ctx.setLineDash([4, 4]);
      ctx.lineWidth = 1;
      ctx.strokeStyle = 'rgba(255, 123, 114, 0.8)';
      ctx.beginPath();
      ctx.moveTo(ox + s * this.current[2 * n - 2], oy - s * this.current[2 * n - 1]);
      ctx.lineTo(ox + s * this.current[0], oy - s * this.current[1]);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    this.frames++;
    this.c.canvas.dataset.frames = String(this.frames);
  }
}
