// The Surfaces lab's own wasm (web/pkg/surfaces, rust/decflow-wasm-surfaces;
// docs/building.md#build-surfaces) under Node: it holds the meshes, the OBJ reader and the surface
// flows and none of the DEC lab, gives the same meshes, reports and flow steps as the full kernels
// module (the same facade code, decflow-wasm-mesh), and turns bad input and a panic into Errors.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernels } from '../../cli/wasm.mjs';
import { guardWith } from '../../web/wasm/guard';
import { loadPkg } from './helpers';

type Surfaces = typeof import('../../web/pkg/surfaces/decflow_surfaces.js');
let s: Surfaces;
let k: Awaited<ReturnType<typeof loadKernels>>;
beforeAll(async () => {
  s = await loadPkg<Surfaces>('surfaces', 'decflow_surfaces');
  k = await loadKernels();
});

/** `steps` steps of the surface flow `options` on the bumpy blob in module `m`; the positions after each. */
function run(m: Pick<Surfaces, 'SurfaceFlow' | 'exampleSurface'>, options: object, dt: number, steps: number): Float64Array[] {
  const mesh = m.exampleSurface('bumpy-blob', 2);
  const f = new m.SurfaceFlow(mesh.positions, mesh.faces, JSON.stringify(options));
  const out: Float64Array[] = [];
  for (let i = 0; i < steps; i++) {
    f.adaptiveStep(dt);
    out.push(f.positions());
  }
  f.free();
  mesh.free();
  return out;
}

describe('the surfaces wasm', () => {
  it('exports the meshes and surface flows and none of the DEC lab', () => {
    for (const name of ['Mesh', 'parseObj', 'objText', 'SurfaceFlow', 'RaceFlow', 'exampleSurface', 'icosphere', 'takeLastPanic', 'kernelsVersion'])
      expect(name in s, name).toBe(true);
    for (const name of ['DecComplex', 'meshOperator', 'meshOperatorsJson', 'complexJson']) {
      expect(name in s, name).toBe(false);
      expect(name in k, `${name} in the full kernels`).toBe(true);
    }
    expect(s.kernelsVersion()).toBe(k.kernelsVersion());
  });
  it('reads an OBJ to the same mesh and report as the full kernels', () => {
    const ico = k.icosphere(2);
    const obj = new TextEncoder().encode(k.objText(ico.positions, ico.faces));
    const [a, b] = [s.Mesh.fromObjBytes(obj), k.Mesh.fromObjBytes(obj)];
    expect(a.infoJson()).toBe(b.infoJson());
    expect(a.positions).toEqual(b.positions);
    expect(a.faces).toEqual(b.faces);
    a.free();
    b.free();
    ico.free();
  });
  it('gives the same MCF and conformal steps as the full kernels, bit for bit', () => {
    for (const [options, dt] of [[{ flow: 'mcf', laplacian: 'cotan' }, 1e-3], [{ flow: 'conformal' }, 0.5]] as const) {
      const ours = run(s, options, dt, 3);
      const start = s.exampleSurface('bumpy-blob', 2).positions;
      expect(ours[2].some((x, i) => x !== start[i]), `${options.flow} moved`).toBe(true);
      expect(ours, options.flow).toEqual(run(k, options, dt, 3));
    }
  });
  it("an adaptive step's phases add up to its time, a refused try's tail under `refused`", () => {
    const mesh = s.exampleSurface('bumpy-blob', 3);
    const f = new s.SurfaceFlow(mesh.positions, mesh.faces, JSON.stringify({ flow: 'conformal' }));
    const t0 = performance.now();
    const r = JSON.parse(f.adaptiveStep(8));
    const wall = (performance.now() - t0) / 1000;
    f.free();
    mesh.free();
    expect(r.halvings).toBeGreaterThanOrEqual(1);
    const phases = r.phases as Record<string, number>;
    expect(phases.refused).toBeGreaterThan(0);
    for (const p of ['curvature', 'assemble', 'factor', 'eigen', 'edges', 'poisson', 'normalize']) expect(phases[p], p).toBeGreaterThan(0);
    const sum = Object.values(phases).reduce((a, b) => a + b, 0);
    // every try's phases are counted (they used to be overwritten by the last try's)
    expect(sum).toBeLessThanOrEqual(wall);
    expect(sum).toBeGreaterThan(0.8 * wall);
  });
  it('reports a malformed OBJ with its line, and a panic as an Error with its message', () => {
    expect(() => s.Mesh.fromObjBytes(new TextEncoder().encode('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n'))).toThrow(/line 4/);
    expect(() => guardWith(s, 'debug', () => s.debugPanic('deliberate surfaces panic'))).toThrow(/debug failed inside the kernels: deliberate surfaces panic/);
    // the module still works after the trap
    expect(s.icosphere(1).faceCount).toBe(80);
  });
});
