// The Curves lab's own wasm (web/pkg/curves, rust/decflow-wasm-curves; docs/building.md#build-curves)
// under Node: it holds the curve flows and none of the mesh kernels, gives the same curves as the
// full kernels module (the same facade code, decflow-wasm-base), and turns a panic into an Error.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernels } from '../../cli/wasm.mjs';
import { guardWith } from '../../web/wasm/guard';
import { CURVE_FLOW_NAMES, CURVE_PRESET_NAMES } from '../../web/generated/choices';
import { loadPkg } from './helpers';

type Curves = typeof import('../../web/pkg/curves/decflow_curves.js');
let c: Curves;
let k: Awaited<ReturnType<typeof loadKernels>>;
beforeAll(async () => {
  c = await loadPkg<Curves>('curves', 'decflow_curves');
  k = await loadKernels();
});

/** `steps` steps of flow `flow` from `start` in module `m`, at a quarter of its stable step; the points after each. */
function run(m: Pick<Curves, 'CurveFlow'>, flow: string, start: Float64Array, steps: number): Float64Array[] {
  const f = new m.CurveFlow(start, JSON.stringify({ flow }));
  const tau = flow === 'positions' ? 0.25 * f.tauMax() : 0.05;
  const out: Float64Array[] = [];
  for (let i = 0; i < steps; i++) {
    f.step(tau);
    out.push(f.points());
  }
  f.free();
  return out;
}

describe('the curves wasm', () => {
  it('exports the curve flows and none of the mesh kernels', () => {
    for (const name of ['CurveFlow', 'curvePreset', 'curveFromSketch', 'takeLastPanic', 'kernelsVersion']) expect(name in c, name).toBe(true);
    for (const name of ['Mesh', 'SurfaceFlow', 'DecComplex', 'icosphere', 'choicesJson']) expect(name in c, name).toBe(false);
    expect(c.kernelsVersion()).toBe(k.kernelsVersion());
  });
  it('gives the same presets and the same flow steps as the full kernels, bit for bit', () => {
    for (const preset of CURVE_PRESET_NAMES) expect(c.curvePreset(preset, 96), preset).toEqual(k.curvePreset(preset, 96));
    const start = k.curvePreset('noisy-circle', 64);
    for (const flow of CURVE_FLOW_NAMES) {
      const ours = run(c, flow, start, 5);
      expect(ours[4].some((x, i) => x !== start[i]), `${flow} moved`).toBe(true);
      expect(ours, flow).toEqual(run(k, flow, start, 5));
    }
  });
  it('reports bad input as a coded Error, and a panic as an Error with its message', () => {
    expect(() => c.curvePreset('no-such-preset', 32)).toThrow(/no-such-preset/);
    expect(() => new c.CurveFlow(new Float64Array([0, 0, 1]), '{}')).toThrow(/pairs/);
    expect(() => guardWith(c, 'debug', () => c.debugPanic('deliberate curves panic'))).toThrow(/debug failed inside the kernels: deliberate curves panic/);
    // the module still works after the trap
    expect(c.curvePreset('ellipse', 16)).toHaveLength(32);
  });
});
