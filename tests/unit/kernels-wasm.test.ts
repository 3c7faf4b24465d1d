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
