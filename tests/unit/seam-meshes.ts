// Meshes and measures of the seam tests (tests/unit/seams.test.ts, surface-texture.test.ts).
import type { SeamSplit } from '../../web/widgets/seams';

/** A torus of revolution (R, r) with nu × nv vertices, vertex k = i·nv + j at u = i/nu, v = j/nv (the kernels' numbering). */
export function torus(nu: number, nv: number, R = 1, r = 0.5) {
  const positions = new Float64Array(3 * nu * nv), uvs = new Float64Array(2 * nu * nv), tri: number[] = [];
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const k = i * nv + j, [a, b] = [(2 * Math.PI * i) / nu, (2 * Math.PI * j) / nv];
      positions.set([(R + r * Math.cos(b)) * Math.cos(a), (R + r * Math.cos(b)) * Math.sin(a), r * Math.sin(b)], 3 * k);
      uvs.set([i / nu, j / nv], 2 * k);
      const id = (x: number, y: number) => (x % nu) * nv + (y % nv);
      tri.push(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return { positions, uvs, faces: new Uint32Array(tri) };
}

/** The largest spread of a triangle's corner u (or v) over every triangle: 6 numbers a triangle. */
export function maxSpread(corners: ArrayLike<number>, axis: 0 | 1): number {
  let worst = 0;
  for (let t = 0; t < corners.length; t += 6) {
    const x = [0, 1, 2].map((k) => corners[t + 2 * k + axis]);
    worst = Math.max(worst, Math.max(...x) - Math.min(...x));
  }
  return worst;
}

/** Corner (u, v) of a split, 6 numbers a triangle. */
export const cornersOf = (s: SeamSplit) => Array.from(s.faces).flatMap((r) => [s.uvs[2 * r], s.uvs[2 * r + 1]]);
