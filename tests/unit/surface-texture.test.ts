// The Surfaces lab's texture (web/labs/surfaces/texture.ts, docs/conventions.md#conv-texture-seams)
// on the kernels' own meshes: each example declares its chart, the bumpy torus and the noisy sphere
// split with no triangle across a seam, an OBJ with `vt` gets one render vertex per (vertex, vt)
// pair and a mesh without them none (the solid checker).
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernels } from '../../cli/wasm.mjs';
import { exampleChart, meshTexture } from '../../web/labs/surfaces/texture';
import { gather, squareCellScale, unwrapCorners } from '../../web/widgets/seams';
import { cornersOf, maxSpread } from './seam-meshes';

describe("the kernels' meshes through the lab's texture module", () => {
  let k: Awaited<ReturnType<typeof loadKernels>>;
  beforeAll(async () => {
    k = await loadKernels();
  });
  const k_ = (name: string) => {
    const d = k.exampleSurface(name);
    const out = { p: d.positions, f: d.faces, uv: d.uvs! };
    d.free();
    return out;
  };
  it('the examples declare their chart: tori and spheres, none on the genus-2 plate', () => {
    expect(exampleChart('bumpy-torus')).toBe('torus');
    expect(exampleChart('torus')).toBe('torus');
    expect(exampleChart('noisy-sphere')).toBe('sphere');
    expect(exampleChart('bumpy-blob')).toBe('sphere');
    expect(exampleChart('bumpy-genus-2')).toBeUndefined();
  });
  it('cells about square: u scaled by 2 on the spheres and the bumpy torus (R = 1, r = 0.5), by 3 on r = 0.4', () => {
    for (const [name, k] of [['noisy-sphere', 2], ['bumpy-blob', 2], ['bumpy-torus', 2], ['torus', 3], ['noisy-torus', 3]] as const) {
      const d = k_(name);
      expect(squareCellScale(d.p, d.f, unwrapCorners(d.f, d.uv, exampleChart(name)!)), name).toEqual([k, 1]);
    }
  });
  for (const [name, spreadU, spreadV] of [['bumpy-torus', 1 / 16, 1 / 8], ['noisy-sphere', 0.5, 0.5]] as const) {
    it(`${name}: after the split no triangle spans more than ½ (after scaling), positions gather back`, () => {
      const d = k.exampleSurface(name, 2);
      const [p, f, uv] = [d.positions, d.faces, d.uvs!];
      d.free();
      const m = k.Mesh.fromArrays(p, f);
      const s = meshTexture(p, f, m, { uvs: uv, chart: exampleChart(name)! })!;
      m.free();
      const c = cornersOf(s);
      const [ku, kv] = squareCellScale(p, f, unwrapCorners(f, uv, exampleChart(name)!));
      expect(maxSpread(c, 0) / ku).toBeLessThanOrEqual(spreadU + 1e-6);
      expect(maxSpread(c, 1) / kv).toBeLessThanOrEqual(spreadV + 1e-6);
      const g = gather(p, s.vertexOf, 3);
      for (let r = 0; r < s.vertexOf.length; r++) for (let x = 0; x < 3; x++) expect(g[3 * r + x]).toBe(Math.fround(p[3 * s.vertexOf[r] + x]));
      expect(s.vertexOf.length).toBeGreaterThan(p.length / 3);
    });
  }
  it('an OBJ with vt: one render vertex per distinct (vertex, vt) pair; without vt: none (solid checker)', () => {
    const text = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\nf 1/1 2/2 3/3\nf 1/1 3/5 4/4\n';
    const m = k.Mesh.fromObjBytes(new TextEncoder().encode(text));
    const s = meshTexture(m.positions, m.faces, m)!;
    expect(Array.from(s.vertexOf)).toEqual([0, 1, 2, 2, 3]);
    expect(Array.from(s.uvs)).toEqual([0, 0, 1, 0, 1, 1, 0.5, 0.5, 0, 1]);
    m.free();
    const plain = k.Mesh.fromObjBytes(new TextEncoder().encode('v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n'));
    expect(meshTexture(plain.positions, plain.faces, plain)).toBeUndefined();
    plain.free();
  });
});
