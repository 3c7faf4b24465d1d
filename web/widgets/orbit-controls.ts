// Pointer input for an orbit camera: drag (mouse, pen, one finger) rotates, wheel or a two-finger
// pinch zooms. Emits deltas only; the camera itself lives in the renderer.

export interface OrbitTarget {
  orbit(dx: number, dy: number): void;
  zoom(factor: number): void;
  changed(): void;
}

export function attachOrbitControls(el: HTMLElement, target: OrbitTarget): () => void {
  const pointers = new Map<number, { x: number; y: number }>();
  let pinch = 0;
  const rad = (px: number) => (px / Math.max(el.clientWidth, 1)) * Math.PI * 1.5;

  const down = (e: PointerEvent) => {
    el.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (pointers.size === 2) pinch = spread();
  };
  const move = (e: PointerEvent) => {
    const p = pointers.get(e.pointerId);
    if (!p) return;
    if (pointers.size === 1) {
      target.orbit(-rad(e.clientX - p.x), rad(e.clientY - p.y));
    }
    p.x = e.clientX;
    p.y = e.clientY;
    if (pointers.size === 2) {
      const s = spread();
      if (pinch > 0 && s > 0) target.zoom(pinch / s);
      pinch = s;
    }
    target.changed();
  };
  const up = (e: PointerEvent) => {
    pointers.delete(e.pointerId);
    pinch = 0;
  };
  const wheel = (e: WheelEvent) => {
    e.preventDefault();
    target.zoom(Math.exp(e.deltaY * 0.001));
    target.changed();
  };
  function spread(): number {
    const [a, b] = [...pointers.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  }
  el.addEventListener('pointerdown', down);
  el.addEventListener('pointermove', move);
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', up);
  el.addEventListener('wheel', wheel, { passive: false });
  return () => {
    el.removeEventListener('pointerdown', down);
    el.removeEventListener('pointermove', move);
    el.removeEventListener('pointerup', up);
    el.removeEventListener('pointercancel', up);
    el.removeEventListener('wheel', wheel);
  };
}
