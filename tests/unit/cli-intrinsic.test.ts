// The intrinsic Delaunay Laplacian everywhere the others are: `decflow ops --laplacian`, `decflow
// mcf --laplacian`, `Mesh.operator('laplacian:intrinsic-delaunay')`.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadKernels } from '../../cli/wasm.mjs';
import { decflow, decflowJson } from './helpers';

const dir = mkdtempSync(join(tmpdir(), 'decflow-intrinsic-'));
let sphere = '';
let flat = '';
type Triplet = [number, number, number];

beforeAll(async () => {
  const k = await loadKernels();
  const m = k.icosphere(1); // small: the JSON stays below a pipe's 64 KB (issue 13 item 1)
  const obj = (scaleZ: number) => {
    let s = '';
    const p = m.positions, f = m.faces;
    for (let i = 0; i < p.length; i += 3) s += `v ${p[i]} ${p[i + 1]} ${p[i + 2] * scaleZ}\n`;
    for (let i = 0; i < f.length; i += 3) s += `f ${f[i] + 1} ${f[i + 1] + 1} ${f[i + 2] + 1}\n`;
    return s;
  };
  sphere = join(dir, 'sphere.obj');
  flat = join(dir, 'flat.obj'); // a flattened ellipsoid: many non-Delaunay edges
  writeFileSync(sphere, obj(1));
  writeFileSync(flat, obj(0.1));
  m.free();
});

const rowSums = (t: Triplet[], n: number) => {
  const s = new Array(n).fill(0);
  for (const [i, , v] of t) s[i] += v;
  return s;
};

describe('the intrinsic Delaunay Laplacian', () => {
  it('decflow ops --laplacian intrinsic-delaunay: equals cotan on a Delaunay mesh, the other operators unchanged', () => {
    const cot = decflowJson('ops', sphere);
    const id = decflowJson('ops', sphere, '--laplacian', 'intrinsic-delaunay');
    for (const key of ['edges', 'hodge0', 'hodge1', 'hodge2', 'd0', 'd1']) expect(id[key]).toEqual(cot[key]);
    expect(id.laplacian.length).toBe(cot.laplacian.length);
    id.laplacian.forEach(([i, j, v]: Triplet, n: number) => {
      expect([i, j]).toEqual(cot.laplacian[n].slice(0, 2));
      expect(Math.abs(v - cot.laplacian[n][2])).toBeLessThan(1e-12 * Math.max(1, Math.abs(v)));
    });
  });
  it('on a flattened ellipsoid its off-diagonals are ≤ 0 where cotan has positive ones; rows sum to 0; symmetric', () => {
    const cot = decflowJson('ops', flat).laplacian as Triplet[];
    const id = decflowJson('ops', flat, '--laplacian', 'intrinsic-delaunay').laplacian as Triplet[];
    expect(cot.some(([i, j, v]) => i !== j && v > 0)).toBe(true);
    const scale = Math.max(...id.map((t) => Math.abs(t[2])));
    expect(id.every(([i, j, v]) => i === j || v <= 1e-12 * scale)).toBe(true);
    expect(rowSums(id, 42).every((s) => Math.abs(s) < 1e-12 * scale)).toBe(true);
    const at = new Map(id.map(([i, j, v]) => [`${i},${j}`, v]));
    expect(id.every(([i, j, v]) => at.get(`${j},${i}`) === v)).toBe(true);
  });
  it('decflow mcf --laplacian intrinsic-delaunay flows (area falls step by step), and an unknown name lists it', () => {
    const res = decflowJson('mcf', flat, '--laplacian', 'intrinsic-delaunay', '--step', '1e-3', '--steps', '3');
    expect(res.laplacian).toBe('intrinsic-delaunay');
    expect(res.steps).toHaveLength(4);
    for (let i = 1; i < 4; i++) expect(res.steps[i].area).toBeLessThan(res.steps[i - 1].area);
    // on the round sphere (already Delaunay) it is the cotan flow
    const a = decflowJson('mcf', sphere, '--laplacian', 'intrinsic-delaunay', '--step', '1e-2', '--steps', '2');
    const b = decflowJson('mcf', sphere, '--laplacian', 'cotan', '--step', '1e-2', '--steps', '2');
    expect(Math.abs(a.steps[2].volume - b.steps[2].volume)).toBeLessThan(1e-9);
    const bad = decflow('mcf', flat, '--laplacian', 'delaunay', '--step', '1');
    expect(bad.code).toBe(2);
    expect(bad.stderr).toContain('intrinsic-delaunay');
  });
  it("Mesh.operator('laplacian:intrinsic-delaunay') in the wasm API, refused with its code on a non-manifold mesh", async () => {
    const k = await loadKernels();
    const ico = k.icosphere(2);
    const mesh = k.Mesh.fromArrays(ico.positions, ico.faces);
    const id = k.meshOperator(mesh, 'laplacian:intrinsic-delaunay');
    const cot = k.meshOperator(mesh, 'laplacian');
    expect(Array.from(id.rows)).toEqual(Array.from(cot.rows));
    id.values.forEach((v: number, n: number) => expect(Math.abs(v - cot.values[n])).toBeLessThan(1e-12 * Math.max(1, Math.abs(v))));
    mesh.free();
    const bow = k.Mesh.fromArrays(new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]), new Uint32Array([0, 1, 2, 1, 0, 3, 0, 1, 4]));
    let err: { code?: string } | undefined;
    try {
      k.meshOperator(bow, 'laplacian:intrinsic-delaunay');
    } catch (e) {
      err = e as { code?: string };
    }
    expect(err?.code).toBe('non-manifold');
    expect(() => k.meshOperator(bow, 'laplacian:nope')).toThrow(/unknown Laplacian 'nope'/);
    bow.free();
    ico.free();
  });
});
