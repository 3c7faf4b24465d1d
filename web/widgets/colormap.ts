// Per-vertex scalar → rgb colours for the viewer. Diverging (blue–white–red) around the median for
// signed quantities such as mean curvature, sequential for magnitudes such as displacement. The
// range is robust: the 2nd–98th percentile, so a few spikes do not wash out the picture.

function percentile(sorted: Float32Array, q: number): number {
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))))];
}

const lerp = (a: number[], b: number[], t: number) => a.map((x, i) => x + (b[i] - x) * t);
const BLUE = [0.17, 0.35, 0.78], WHITE = [0.92, 0.9, 0.86], RED = [0.8, 0.2, 0.15];
const DARK = [0.12, 0.16, 0.32], WARM = [0.98, 0.78, 0.35];

export function colorize(values: Float32Array, kind: 'diverging' | 'sequential'): Float32Array {
  const n = values.length;
  const out = new Float32Array(3 * n);
  const finite = values.filter(Number.isFinite).sort();
  if (finite.length === 0) return out.fill(0.6);
  if (kind === 'diverging') {
    const mid = percentile(finite, 0.5);
    const span = Math.max(Math.abs(percentile(finite, 0.98) - mid), Math.abs(mid - percentile(finite, 0.02)), 1e-12);
    for (let i = 0; i < n; i++) {
      const t = Math.max(-1, Math.min(1, (values[i] - mid) / span));
      out.set(t < 0 ? lerp(WHITE, BLUE, -t) : lerp(WHITE, RED, t), 3 * i);
    }
  } else {
    const hi = Math.max(percentile(finite, 0.98), 1e-12);
    for (let i = 0; i < n; i++) out.set(lerp(DARK, WARM, Math.max(0, Math.min(1, values[i] / hi))), 3 * i);
  }
  return out;
}
