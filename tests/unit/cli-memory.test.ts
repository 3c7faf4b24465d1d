// The WASM-or-native choice (cli/memory.mjs): pure functions of the mesh size, checked against the
// WASM memory measured in docs/huge-meshes.md (2.1M- and 4.0M-vertex tori) and against the rules of
// the kernels' solver choice; and the vertex count read from OBJ bytes (cli/auto-native.mjs).
import { describe, expect, it } from 'vitest';
import { countVertices } from '../../cli/auto-native.mjs';
import { CG_MAX_RATIO, choose, factorValues, factors, smallestTooLarge, wasmBytes, WASM_LIMIT_BYTES } from '../../cli/memory.mjs';

const MB = 2 ** 20;
const TORUS_2M = 2048 * 1024;
const TORUS_4M = 2896 * 1380;

describe('the WASM memory estimate', () => {
  it('factors: DEC solves and the conformal flow always, MCF by its solver and step', () => {
    for (const command of ['conformal', 'hodge', 'poisson']) expect(factors({ command })).toBe(true);
    expect(factors({ command: 'mcf', solver: 'direct', stepRatio: 1 })).toBe(true);
    expect(factors({ command: 'mcf', solver: 'cg', stepRatio: 1e6 })).toBe(false);
    expect(factors({ command: 'mcf', solver: 'auto', stepRatio: CG_MAX_RATIO * 0.99 })).toBe(false);
    expect(factors({ command: 'mcf', solver: 'auto', stepRatio: CG_MAX_RATIO })).toBe(true);
  });

  it('grows faster than the vertex count (fill-in), and is monotone', () => {
    expect(factorValues(4e6) / factorValues(1e6)).toBeGreaterThan(4);
    let last = 0;
    for (let n = 1e3; n < 1e8; n *= 1.7) {
      const b = wasmBytes({ command: 'poisson', vertices: n });
      expect(b).toBeGreaterThan(last);
      last = b;
    }
  });

  it('is never below the measured WASM memory, and at most 40 % above it', () => {
    // docs/huge-meshes.md: MCF on the 2.1M-vertex torus with PCG (t = h²) 1371 MB, with the direct
    // solver (t = 100 h²) 3102 MB; the conformal flow on the 655k-vertex icosphere 3096 MB
    const measured: [Parameters<typeof wasmBytes>[0], number][] = [
      [{ command: 'mcf', vertices: TORUS_2M, solver: 'auto', stepRatio: 1 }, 1371],
      [{ command: 'mcf', vertices: TORUS_2M, solver: 'direct', stepRatio: 100 }, 3102],
      [{ command: 'conformal', vertices: 655_362 }, 3096],
    ];
    for (const [o, mb] of measured) {
      const ratio = wasmBytes(o) / MB / mb;
      expect(ratio, JSON.stringify(o)).toBeGreaterThanOrEqual(1);
      expect(ratio, JSON.stringify(o)).toBeLessThan(1.4);
    }
  });

  it('says the direct solve on the 4.0M torus does not fit, as measured, and what to do', () => {
    const direct = (vertices: number) => wasmBytes({ command: 'mcf', vertices, solver: 'direct', stepRatio: 100 });
    expect(choose({ bytes: direct(TORUS_2M / 4), nativeBuilt: true })).toBe('wasm');
    expect(choose({ bytes: direct(TORUS_4M), nativeBuilt: true })).toBe('native');
    expect(choose({ bytes: direct(TORUS_4M), nativeBuilt: false })).toBe('advise');
    // PCG on the 4M torus ran in WASM (3392 MB)
    expect(choose({ bytes: wasmBytes({ command: 'mcf', vertices: TORUS_4M, solver: 'cg' }), nativeBuilt: true })).toBe('wasm');
    // the conformal flow ran on the 655k-vertex icosphere (3096 MB of WASM memory); its direct
    // eigensolver factors the quaternionic system, 16 times the scalar one
    expect(choose({ bytes: wasmBytes({ command: 'conformal', vertices: 655_362 }), nativeBuilt: true })).toBe('wasm');
    expect(choose({ bytes: wasmBytes({ command: 'conformal', vertices: 655_362, eigen: 'krylov' }), nativeBuilt: true })).toBe('native');
  });

  it('smallestTooLarge is the first vertex count past the limit', () => {
    const o = { command: 'mcf', solver: 'direct', stepRatio: 100 };
    const n = smallestTooLarge(o);
    expect(n).toBeGreaterThan(TORUS_2M / 2);
    expect(n).toBeLessThanOrEqual(TORUS_4M);
    expect(wasmBytes({ ...o, vertices: n })).toBeGreaterThan(WASM_LIMIT_BYTES);
    expect(wasmBytes({ ...o, vertices: n - 1 })).toBeLessThanOrEqual(WASM_LIMIT_BYTES);
    expect(smallestTooLarge({ command: 'mcf', solver: 'cg' }, 1e15)).toBe(Infinity);
    expect(choose({ bytes: 2000, nativeBuilt: true, limit: 1000 })).toBe('native');
  });
});

describe('countVertices', () => {
  it('counts `v` lines only (not vt, vn, comments, faces), with CRLF and tabs', () => {
    const text = 'v 0 0 0\nvt 0 0\nvn 0 0 1\n# v 1 1 1\nv\t1 0 0\r\nv 0 1 0\r\nf 1 2 3\nv 0 0 1';
    expect(countVertices(Buffer.from(text))).toBe(4);
    expect(countVertices(Buffer.from(''))).toBe(0);
    expect(countVertices(Buffer.from('v 1 2 3'))).toBe(1);
  });
});
