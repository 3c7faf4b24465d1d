// Small pure geometry helpers on interleaved x, y arrays (closed polygons).

export interface Box {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/** Shortest edge of the closed polygon (including the closing edge). */
export function minEdgeLength(xy: ArrayLike<number>): number {
  const n = xy.length / 2;
  let m = Infinity;
  for (let i = 0; i < n; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    const h = Math.hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]);
    if (h < m) m = h;
  }
  return m;
}

/** Bounding box, grown to include `into` when given. */
export function bounds(xy: ArrayLike<number>, into?: Box): Box {
  const b = into ?? { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let i = 0; i < xy.length; i += 2) {
    const x = xy[i], y = xy[i + 1];
    if (x < b.minX) b.minX = x;
    if (x > b.maxX) b.maxX = x;
    if (y < b.minY) b.minY = y;
    if (y > b.maxY) b.maxY = y;
  }
  return b;
}

/**
 * How thin a point set is: sqrt(λ_min/λ_max) of its covariance, 0 for points on a line, 1 for a
 * round blob. A hand-drawn "straight line" passes the kernels' exact collinearity test but is
 * still no closed curve, so the lab rejects shapes below a threshold.
 */
export function thinness(xy: ArrayLike<number>): number {
  const n = xy.length / 2;
  if (n < 2) return 0;
  let mx = 0, my = 0;
  for (let i = 0; i < n; i++) {
    mx += xy[2 * i];
    my += xy[2 * i + 1];
  }
  mx /= n;
  my /= n;
  let sxx = 0, syy = 0, sxy = 0;
  for (let i = 0; i < n; i++) {
    const dx = xy[2 * i] - mx, dy = xy[2 * i + 1] - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  const tr = sxx + syy;
  if (!(tr > 0)) return 0;
  const disc = Math.sqrt(((sxx - syy) / 2) ** 2 + sxy * sxy);
  const hi = tr / 2 + disc, lo = Math.max(0, tr / 2 - disc);
  return Math.sqrt(lo / hi);
}

/** Half the span of lab coordinates across the drawing canvas's shorter side (presets fit inside). */
export const LAB_HALF_SPAN = 1.6;

/** Canvas (CSS px, y down) → lab coordinates: centred, y up, the shorter side spanning ±LAB_HALF_SPAN. */
export function canvasToLab(px: ArrayLike<number>, width: number, height: number): Float64Array {
  const s = Math.min(width, height) / (2 * LAB_HALF_SPAN);
  const out = new Float64Array(px.length);
  for (let i = 0; i < px.length; i += 2) {
    out[i] = (px[i] - width / 2) / s;
    out[i + 1] = (height / 2 - px[i + 1]) / s;
  }
  return out;
}

/** Interleaved x, y → [[x, y], …]. */
export function toPairs(xy: ArrayLike<number>): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i + 1 < xy.length; i += 2) out.push([xy[i], xy[i + 1]]);
  return out;
}
