// The kernels wasm under Node: loads, generates meshes, converts panics into Errors, and gives the
// DEC operators of small meshes with the values derived by hand in closed-forms.ts.
import { beforeAll, describe, expect, it } from 'vitest';
import { guard, loadKernels } from '../../cli/wasm.mjs';
import { CLOSED_FORMS, arraysOf, laplacianOf, star1Of } from './closed-forms';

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

type Triplets = { nrows: number; ncols: number; rows: Uint32Array; cols: Uint32Array; values: Float64Array; free(): void };
const denseOf = (t: Triplets) => {
  const a = Array.from({ length: t.nrows }, () => new Float64Array(t.ncols));
  t.rows.forEach((r, i) => (a[r][t.cols[i]] += t.values[i]));
  return a;
};
const near = (got: number, want: number, what: string) =>
  expect(Math.abs(got - want), `${what}: ${got} vs closed form ${want}`).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.abs(want)));

describe('DEC operators as typed arrays', () => {
  for (const c of CLOSED_FORMS) {
    it(`${c.name}: ⋆0 (both duals), ⋆1, ⋆2, d0, d1 and the cotan Laplacian equal their closed forms`, () => {
      const { positions, faces } = arraysOf(c);
      const mesh = k.Mesh.fromArrays(positions, faces);
      const nV = c.points.length;
      const ops = JSON.parse(k.meshOperatorsJson(mesh, 'circumcentric'));
      const edges: [number, number][] = ops.edges;
      const diag = (name: string) => {
        const t = k.meshOperator(mesh, name) as Triplets;
        const d = denseOf(t);
        t.free();
        return d.map((row, i) => row[i]);
      };
      diag('hodge0').forEach((v, i) => near(v, c.star0Barycentric[i], `⋆0 barycentric [${i}]`));
      (ops.hodge0 as number[]).forEach((v, i) => near(v, c.star0Circumcentric[i], `⋆0 circumcentric [${i}]`));
      diag('hodge2').forEach((v, f) => near(v, c.star2[f], `⋆2 [${f}]`));
      expect(edges).toHaveLength(c.star1.length);
      diag('hodge1').forEach((v, e) => near(v, star1Of(c, ...edges[e]), `⋆1 of edge ${edges[e].join('–')}`));
      // d0: −1 at each edge's tail, +1 at its head; d1: +1 where the face walks the edge as
      // oriented, −1 against it
      const d0 = k.meshOperator(mesh, 'd0') as Triplets, d1 = k.meshOperator(mesh, 'd1') as Triplets;
      const D0 = denseOf(d0), D1 = denseOf(d1);
      edges.forEach(([a, b], e) => D0[e].forEach((v, i) => expect(v, `d0[${e},${i}]`).toBe(i === a ? -1 : i === b ? 1 : 0)));
      c.faces.forEach((f, fi) => {
        const want = new Array(edges.length).fill(0);
        for (let n = 0; n < 3; n++) {
          const [a, b] = [f[n], f[(n + 1) % 3]];
          const e = edges.findIndex(([x, y]) => (x === a && y === b) || (x === b && y === a));
          want[e] = edges[e][0] === a ? 1 : -1;
        }
        expect(Array.from(D1[fi]), `d1 row ${fi}`).toEqual(want);
      });
      const L = k.meshOperator(mesh, 'laplacian') as Triplets;
      const got = denseOf(L), want = laplacianOf(c);
      for (let i = 0; i < nV; i++) for (let j = 0; j < nV; j++) near(got[i][j], want[i][j], `L[${i},${j}]`);
      [d0, d1, L].forEach((t) => t.free());
      mesh.free();
    });
  }
  it('d1·d0 = 0 exactly and the cotan Laplacian is assembled as d0ᵀ⋆1d0 on an icosphere', () => {
    const ico = k.icosphere(2);
    const mesh = k.Mesh.fromArrays(ico.positions, ico.faces);
    const d0 = k.meshOperator(mesh, 'd0');
    const d1 = k.meshOperator(mesh, 'd1');
    const s1 = k.meshOperator(mesh, 'hodge1');
    const L = k.meshOperator(mesh, 'laplacian');
    const nV = mesh.vertexCount, nE = mesh.edgeCount;
    expect([d0.nrows, d0.ncols, d1.nrows, d1.ncols]).toEqual([nE, nV, mesh.faceCount, nE]);
    // Dense products on this small mesh (162 V) are fine for a test. (This checks the assembly
    // only; the values themselves are checked against closed forms above.)
    const D0 = denseOf(d0), D1 = denseOf(d1), S1 = denseOf(s1), LL = denseOf(L);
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
  it('examples with a natural parametrisation carry (u, v); the genus-2 plate has none', () => {
    // smooth torus at resolution 1: 12 × 6 vertices, u = i/12 around the axis, v = j/6 around the tube
    const t = k.exampleSurface('torus', 1);
    const uv = t.uvs!;
    expect(uv.length).toBe(2 * t.vertexCount);
    const p = t.positions;
    for (let i = 0; i < t.vertexCount; i++) {
      const u = Math.atan2(p[3 * i + 1], p[3 * i]) / (2 * Math.PI);
      expect(Math.abs(((u - uv[2 * i] + 1.5) % 1) - 0.5)).toBeLessThan(1e-9);
      expect(uv[2 * i + 1]).toBeCloseTo((i % 6) / 6, 12);
    }
    t.free();
    // sphere: colatitude v = acos(z/|p|)/π
    const s = k.exampleSurface('noisy-sphere', 1);
    for (let i = 0; i < s.vertexCount; i++) {
      const q = s.positions.slice(3 * i, 3 * i + 3);
      expect(s.uvs![2 * i + 1]).toBeCloseTo(Math.acos(q[2] / Math.hypot(q[0], q[1], q[2])) / Math.PI, 9);
    }
    s.free();
    const g = k.exampleSurface('bumpy-genus-2', 0);
    expect(g.uvs).toBeUndefined();
    expect(g.vertexCount).toBe(88 * 4 - 2);
    g.free();
  });
});
