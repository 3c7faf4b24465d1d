// The kernels wasm under Node: loads, generates meshes, and converts panics into Errors.
import { beforeAll, describe, expect, it } from 'vitest';
import { guard, loadKernels } from '../../cli/wasm.mjs';

let k: Awaited<ReturnType<typeof loadKernels>>;
beforeAll(async () => {
  k = await loadKernels();
});

describe('kernels wasm', () => {
  it('generates an icosphere with 10·4^n + 2 vertices on the unit sphere', () => {
    for (const level of [0, 1, 3]) {
      const m = k.icosphere(level);
      expect(m.vertexCount).toBe(10 * 4 ** level + 2);
      expect(m.faceCount).toBe(20 * 4 ** level);
      const p = m.positions;
      for (let i = 0; i < p.length; i += 3) expect(Math.hypot(p[i], p[i + 1], p[i + 2])).toBeCloseTo(1, 12);
      expect(Math.max(...m.faces)).toBe(m.vertexCount - 1);
      m.free();
    }
  });
  it('rejects bad arguments with an Error, not a trap', () => {
    expect(() => k.icosphere(99)).toThrow(/at most 8/);
  });
  it('a Rust panic reaches JS as an Error carrying the panic message', () => {
    expect(() => guard(k, 'debug', () => k.debugPanic('deliberate test panic'))).toThrow(/deliberate test panic/);
  });
  it('lists its benchmark cases', () => {
    expect(k.benchCases().length).toBeGreaterThan(0);
  });
});

describe('DEC operators as typed arrays', () => {
  it('d1·d0 = 0 exactly and the cotan Laplacian equals d0ᵀ⋆1d0 on an icosphere', () => {
    const ico = k.icosphere(2);
    const mesh = k.Mesh.fromArrays(ico.positions, ico.faces);
    const d0 = mesh.operator('d0');
    const d1 = mesh.operator('d1');
    const s1 = mesh.operator('hodge1');
    const L = mesh.operator('laplacian');
    const nV = mesh.vertexCount, nE = mesh.edgeCount;
    expect([d0.nrows, d0.ncols, d1.nrows, d1.ncols]).toEqual([nE, nV, mesh.faceCount, nE]);
    // Dense products on this small mesh (162 V) are fine for a test.
    const dense = (t: { nrows: number; ncols: number; rows: Uint32Array; cols: Uint32Array; values: Float64Array }) => {
      const a = Array.from({ length: t.nrows }, () => new Float64Array(t.ncols));
      t.rows.forEach((r, i) => (a[r][t.cols[i]] += t.values[i]));
      return a;
    };
    const D0 = dense(d0), D1 = dense(d1), S1 = dense(s1), LL = dense(L);
    for (let f = 0; f < D1.length; f++) {
      for (let v = 0; v < nV; v++) {
        let s = 0;
        for (let e = 0; e < nE; e++) s += D1[f][e] * D0[e][v];
        expect(s).toBe(0);
      }
    }
    let maxErr = 0;
    for (let i = 0; i < nV; i++) {
      for (let j = 0; j < nV; j++) {
        let s = 0;
        for (let e = 0; e < nE; e++) s += D0[e][i] * S1[e][e] * D0[e][j];
        maxErr = Math.max(maxErr, Math.abs(s - LL[i][j]));
      }
    }
    expect(maxErr).toBeLessThan(1e-12);
    [d0, d1, s1, L].forEach((t) => t.free());
    mesh.free();
    ico.free();
  });
  it('OBJ text with an error names the line', () => {
    expect(() => k.Mesh.fromObjBytes(new TextEncoder().encode('v 0 0 0\nf 1 2 3\n'))).toThrow(/line 2/);
  });
});
