// A 2D canvas that keeps its backing store at the element's size × devicePixelRatio and asks for a
// redraw when that changes.

export class Canvas2D {
  readonly canvas = document.createElement('canvas');
  readonly ctx: CanvasRenderingContext2D;
  /** Size in CSS pixels. */
  width = 0;
  height = 0;
  private readonly observer: ResizeObserver;

  constructor(parent: HTMLElement, private readonly onResize: () => void) {
    parent.append(this.canvas);
    this.ctx = this.canvas.getContext('2d')!;
    this.observer = new ResizeObserver(() => this.fit());
    this.observer.observe(this.canvas);
  }

  /** Match the backing store to the element; true when it changed. */
  fit(): boolean {
    const r = this.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
    if (w === this.canvas.width && h === this.canvas.height && r.width === this.width) return false;
    this.canvas.width = w;
    this.canvas.height = h;
    this.width = r.width;
    this.height = r.height;
    this.onResize();
    return true;
  }

  /** Clear and set the transform to CSS pixels. */
  begin(): CanvasRenderingContext2D {
    const dpr = this.canvas.width / Math.max(1, this.width);
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return this.ctx;
  }
}

/** A Path2D through the points under x ↦ ox + s·x, y ↦ oy − s·y. */
export function curvePath(xy: ArrayLike<number>, s: number, ox: number, oy: number, closed: boolean): Path2D {
  const p = new Path2D();
  const n = xy.length / 2;
  if (n === 0) return p;
  p.moveTo(ox + s * xy[0], oy - s * xy[1]);
  for (let i = 1; i < n; i++) p.lineTo(ox + s * xy[2 * i], oy - s * xy[2 * i + 1]);
  if (closed) p.closePath();
  return p;
}
