// The drawing canvas: pointer events (mouse, touch, pen) collect a stroke, which closes on release
// and is handed on in lab coordinates. Between strokes it shows the lab's starting curve.
import { Canvas2D, curvePath } from './canvas2d';
import { canvasToLab, LAB_HALF_SPAN } from './geometry';

export class SketchPad {
  private readonly c: Canvas2D;
  private stroke: number[] = [];
  private pointer: number | undefined;
  private curve: Float64Array = new Float64Array();

  constructor(parent: HTMLElement, private readonly onStroke: (lab: Float64Array) => void) {
    this.c = new Canvas2D(parent, () => this.draw());
    const el = this.c.canvas;
    el.id = 'curve-sketch';
    el.setAttribute('aria-label', 'Drawing area: draw a closed curve with the mouse, a finger or a pen');
    el.addEventListener('pointerdown', (e) => this.down(e));
    el.addEventListener('pointermove', (e) => this.move(e));
    el.addEventListener('pointerup', (e) => this.up(e));
    el.addEventListener('pointercancel', (e) => this.up(e));
  }

  /** The curve to show when not drawing (lab coordinates). */
  setCurve(xy: Float64Array): void {
    this.curve = xy;
    this.draw();
  }

  private add(e: PointerEvent): void {
    const r = this.c.canvas.getBoundingClientRect();
    const events = typeof e.getCoalescedEvents === 'function' ? e.getCoalescedEvents() : [];
    for (const ev of events.length ? events : [e]) this.stroke.push(ev.clientX - r.left, ev.clientY - r.top);
  }

  private down(e: PointerEvent): void {
    if (this.pointer !== undefined || (e.pointerType === 'mouse' && e.button !== 0)) return;
    e.preventDefault();
    this.pointer = e.pointerId;
    this.c.canvas.setPointerCapture(e.pointerId);
    this.stroke = [];
    this.add(e);
    this.draw();
  }

  private move(e: PointerEvent): void {
    if (e.pointerId !== this.pointer) return;
    this.add(e);
    this.draw();
  }

  private up(e: PointerEvent): void {
    if (e.pointerId !== this.pointer) return;
    this.pointer = undefined;
    if (e.type === 'pointerup') this.add(e);
    const stroke = canvasToLab(this.stroke, this.c.width, this.c.height);
    this.stroke = [];
    this.draw();
    if (e.type === 'pointerup') this.onStroke(stroke);
  }

  private draw(): void {
    const { width: w, height: h } = this.c;
    if (w < 2 || h < 2) return;
    const ctx = this.c.begin();
    const s = Math.min(w, h) / (2 * LAB_HALF_SPAN);
    ctx.lineJoin = 'round';
    if (this.stroke.length >= 4) {
      ctx.lineWidth = 2;
      ctx.strokeStyle = '#e6e8ee';
      ctx.stroke(pixelPath(this.stroke));
    } else {
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = '#e0a458';
      ctx.stroke(curvePath(this.curve, s, w / 2, h / 2, true));
    }
  }
}

function pixelPath(px: number[]): Path2D {
  const p = new Path2D();
  p.moveTo(px[0], px[1]);
  for (let i = 2; i < px.length; i += 2) p.lineTo(px[i], px[i + 1]);
  return p;
}
