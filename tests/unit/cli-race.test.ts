// decflow race (the seed's Figure 3, docs/flows.md#flows-figure-3): the JSON has exactly the keys
// of the issue, each flow spends its budget within 10 %, takes at least one step and lowers W
// (implicit MCF and the conformal flow), flow names are checked against the kernels' choices, and a
// flow that refuses the mesh says why while the others run.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernels } from '../../cli/wasm.mjs';
import { decflow, decflowJson } from './helpers';

const dir = mkdtempSync(join(tmpdir(), 'decflow-race-'));
const obj = (p: ArrayLike<number>, f: ArrayLike<number>) => {
  let s = '';
  for (let i = 0; i < p.length; i += 3) s += `v ${p[i]} ${p[i + 1]} ${p[i + 2]}\n`;
  for (let i = 0; i < f.length; i += 3) s += `f ${f[i] + 1} ${f[i + 1] + 1} ${f[i + 2] + 1}\n`;
  return s;
};
let blob = '';
let grid = '';
/** W of the noisy sphere as the kernels measure it (the SurfaceFlow's state before any step). */
let w0 = 0;

const KEYS = ['area', 'flow', 'qc_mean', 'seconds', 'step_sizes', 'steps', 'volume', 'willmore'];

beforeAll(async () => {
  const k = await loadKernels();
  // 642 vertices, W ≈ 135 (the round sphere's is 4π): room for every flow to lower it
  const b = k.exampleSurface('noisy-sphere', 3);
  blob = join(dir, 'noisy-sphere.obj');
  writeFileSync(blob, obj(b.positions, b.faces));
  const f = new k.SurfaceFlow(b.positions, b.faces, '{}');
  w0 = JSON.parse(f.state()).willmore;
  f.free();
  b.free();
  // an open square: the conformal flow refuses it (boundary), MCF flows it
  const p: number[] = [];
  const t: number[] = [];
  const n = 8;
  for (let i = 0; i <= n; i++) for (let j = 0; j <= n; j++) p.push(i / n, j / n, 0.05 * Math.sin(i + 2 * j));
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const a = i * (n + 1) + j;
      t.push(a, a + n + 1, a + 1, a + 1, a + n + 1, a + n + 2);
    }
  }
  grid = join(dir, 'grid.obj');
  writeFileSync(grid, obj(p, t));
});

describe('decflow race', () => {
  it('runs each flow for its budget within 10 %, at least one step each, and W falls', () => {
    const S = 1.5;
    const res = decflowJson('race', blob, '--seconds', String(S), '--flows', 'cotan,conformal,explicit-mcf');
    expect(Object.keys(res).sort()).toEqual(['flows', 'seconds']);
    expect(res.seconds).toBe(S);
    expect(res.flows.map((f: { flow: string }) => f.flow)).toEqual(['cotan', 'conformal', 'explicit-mcf']);
    for (const f of res.flows) {
      expect(Object.keys(f).sort()).toEqual(KEYS);
      expect(f.steps).toBeGreaterThanOrEqual(1);
      expect(f.step_sizes).toHaveLength(f.steps);
      expect(Math.abs(f.seconds - S)).toBeLessThanOrEqual(0.1 * S);
      for (const x of [f.willmore, f.volume, f.area, f.qc_mean]) expect(Number.isFinite(x)).toBe(true);
      expect(f.qc_mean).toBeGreaterThanOrEqual(1);
    }
    const [cotan, conformal, explicit] = res.flows;
    expect(cotan.willmore).toBeLessThan(w0);
    expect(conformal.willmore).toBeLessThan(w0);
    // the largest stable steps: conformal τ ≤ 1; explicit MCF many more, far smaller steps than implicit
    expect(Math.max(...conformal.step_sizes)).toBeLessThanOrEqual(1);
    expect(explicit.steps).toBeGreaterThan(cotan.steps);
    expect(explicit.step_sizes[0]).toBeLessThan(cotan.step_sizes[0] / 100);
  });

  it('--max-steps caps the steps; Laplacian aliases and flow:laplacian name the flows', () => {
    const res = decflowJson('race', blob, '--seconds', '30', '--max-steps', '2', '--flows', 'umbrella,mcf:scale-umbrella,explicit-mcf:umbrella');
    expect(res.flows.map((f: { flow: string }) => f.flow)).toEqual(['umbrella', 'scale-umbrella', 'explicit-mcf:umbrella']);
    for (const f of res.flows) expect(f.steps).toBe(2);
  });

  it('a flow that refuses the mesh keeps the input and says why; the others run', () => {
    const res = decflowJson('race', grid, '--seconds', '0.3', '--flows', 'conformal,cotan');
    const [conformal, cotan] = res.flows;
    expect(conformal.steps).toBe(0);
    expect(conformal.qc_mean).toBe(1);
    expect(conformal.stopped).toMatch(/set-up failed: .*boundary/);
    expect(cotan.steps).toBeGreaterThanOrEqual(1);
  });

  it('unknown flows and bad numbers are usage errors naming the choices', () => {
    const r = decflow('race', blob, '--flows', 'cotan,willmore');
    expect(r.code).toBe(2);
    expect(r.stderr).toContain("unknown flow 'willmore'");
    expect(r.stderr).toContain('cotan, umbrella');
    expect(r.stderr).toContain('explicit-mcf');
    expect(decflow('race', blob, '--seconds', '-1').code).toBe(2);
    expect(decflow('race', blob, '--max-steps', '1.5').code).toBe(2);
    expect(decflow('race', blob, '--flows', 'conformal:cotan').code).toBe(2);
  });

  it('without --json prints a table with a row per flow', () => {
    const r = decflow('race', blob, '--seconds', '0.2', '--max-steps', '1', '--flows', 'cotan,explicit-mcf');
    expect(r.code).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines[0]).toContain('0.2 s per flow');
    expect(lines.filter((l) => /^(cotan|explicit-mcf)\s+1\s/.test(l))).toHaveLength(2);
  });
});
