// Texture seams (web/widgets/seams.ts, docs/conventions.md#conv-texture-seams): periodic charts
// unwrapped per triangle, per-corner OBJ coordinates split into one render vertex per (vertex, vt)
// pair, the render-vertex → vertex map gathering positions, and the cell scale, on meshes built
// here (the kernels' own examples: tests/unit/surface-texture.test.ts).
import { describe, expect, it } from 'vitest';
import { gather, splitChart, splitCorners, squareCellScale, unwrapCorners } from '../../web/widgets/seams';
import { cornersOf, maxSpread, torus } from './seam-meshes';

describe('a periodic chart (torus)', () => {
  const { positions, uvs, faces } = torus(16, 8);
  it('unwrapped per triangle, no corner uv spans more than ½ (raw, the seam triangles span almost the whole period)', () => {
    const raw = Array.from(faces).flatMap((v) => [uvs[2 * v], uvs[2 * v + 1]]);
    expect(maxSpread(raw, 0)).toBeCloseTo(15 / 16, 12);
    expect(maxSpread(raw, 1)).toBeCloseTo(7 / 8, 12);
    const c = unwrapCorners(faces, uvs, 'torus');
    expect(maxSpread(c, 0)).toBeCloseTo(1 / 16, 6);
    expect(maxSpread(c, 1)).toBeCloseTo(1 / 8, 6);
  });
  it('split: one render vertex per grid point of the unwrapped (nu + 1) × (nv + 1) grid; positions gathered equal the originals', () => {
    const s = splitChart(positions, faces, uvs, 'torus');
    expect(s.vertexOf.length).toBe(17 * 9);
    expect(s.faces.length).toBe(faces.length);
    for (let c = 0; c < faces.length; c++) expect(s.vertexOf[s.faces[c]]).toBe(faces[c]);
    const g = gather(positions, s.vertexOf, 3);
    for (let r = 0; r < s.vertexOf.length; r++)
      for (let k = 0; k < 3; k++) expect(g[3 * r + k]).toBe(Math.fround(positions[3 * s.vertexOf[r] + k]));
    // the split's own corner uvs: no triangle spans more than a cell; cells about square (u scaled by 2 here)
    const c = cornersOf(s);
    expect(maxSpread(c, 0)).toBeCloseTo(2 / 16, 6);
    expect(maxSpread(c, 1)).toBeCloseTo(1 / 8, 6);
    // gather writes into the array it is given (no allocation per frame)
    const again = gather(positions, s.vertexOf, 3, g);
    expect(again).toBe(g);
  });
  it('whole-number cell scales follow the lengths: u is twice as long as v on R = 1, r = 0.5, three times on R = 1.5', () => {
    const c = unwrapCorners(faces, uvs, 'torus');
    expect(squareCellScale(positions, faces, c)).toEqual([2, 1]);
    const t = torus(16, 8, 1.5, 0.5);
    expect(squareCellScale(t.positions, t.faces, unwrapCorners(t.faces, t.uvs, 'torus'))).toEqual([3, 1]);
    // a sheet whose v unit is 4 times as long as its u unit
    const sheet = { p: new Float64Array([0, 0, 0, 1, 0, 0, 1, 4, 0, 0, 4, 0]), f: new Uint32Array([0, 1, 2, 0, 2, 3]) };
    const uv = new Float32Array([0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1]);
    expect(squareCellScale(sheet.p, sheet.f, uv)).toEqual([1, 4]);
    expect(squareCellScale(sheet.p, sheet.f, new Float32Array(12))).toEqual([1, 1]);
  });
});

describe('a sphere chart', () => {
  it('a pole corner takes the mean u of its triangle; only u wraps', () => {
    // a fan of 4 triangles around the north pole (vertex 0, its u arbitrary), u across the seam
    const uvs = new Float64Array([0.5, 0, 0.9, 0.1, 0.15, 0.1, 0.4, 0.1, 0.65, 0.1]);
    const faces = new Uint32Array([0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1]);
    const c = unwrapCorners(faces, uvs, 'sphere');
    expect(Array.from(c.slice(0, 6))).toEqual([Math.fround(1.025), 0, Math.fround(0.9), Math.fround(0.1), Math.fround(1.15), Math.fround(0.1)]);
    expect(c[6]).toBeCloseTo(0.275, 6);
    expect(maxSpread(c, 0)).toBeLessThan(0.3);
    // v never wraps on a sphere: a colatitude triangle from 0.1 to 0.9 (not a mesh, a rule check) stays
    const v = unwrapCorners(new Uint32Array([0, 1, 2]), new Float64Array([0.2, 0.1, 0.2, 0.9, 0.25, 0.5]), 'sphere');
    expect(Array.from(v).filter((_, i) => i % 2 === 1)).toEqual([0.1, 0.9, 0.5].map(Math.fround));
  });
  it('bad lengths are refused with the numbers', () => {
    expect(() => unwrapCorners(new Uint32Array([0, 1, 5]), new Float64Array(6), 'torus')).toThrow(/vertex 5, but uvs has 3/);
    expect(() => splitCorners(new Uint32Array([0, 1, 2]), new Float32Array(4))).toThrow(/2 numbers per corner \(6\), got 4/);
  });
});

describe('per-corner coordinates (OBJ vt)', () => {
  it('render vertices are the distinct (vertex, vt) pairs, with their vt', () => {
    // a square of two triangles; vertex 2 has two vt (a seam), vertex 0 one vt used twice and one
    // vt index whose (u, v) repeats another's (kept apart: the key is the vt index)
    const faces = new Uint32Array([0, 1, 2, 0, 2, 3]);
    const vt = [[0, 0], [1, 0], [1, 1], [0.5, 0.5], [0, 1], [0, 0]];
    const keys = new Uint32Array([0, 1, 2, 5, 3, 4]);
    const corner = Array.from(keys).flatMap((t) => vt[t]);
    const s = splitCorners(faces, corner, keys);
    const pairs = new Set(Array.from(faces, (v, c) => `${v}/${keys[c]}`));
    expect(s.vertexOf.length).toBe(pairs.size);
    expect(Array.from(s.vertexOf)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(Array.from(s.uvs)).toEqual([0, 0, 1, 0, 1, 1, 0, 0, 0.5, 0.5, 0, 1]);
    // without keys, equal (u, v) share a render vertex
    expect(splitCorners(faces, corner).vertexOf.length).toBe(5);
  });
});
