// decflow complex --dual / cycles / hodge / poisson: the mathematics of the JSON they print
// (docs/dec.md#dec-cli): Hodge-star closed forms, generators that are independent cycles, a Hodge
// decomposition that sums, is orthogonal and has a closed harmonic part, a Poisson residual
// recomputed from `decflow ops`; errors that name the file, key and index.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { rankModP, sphereMesh, toObj, torusMesh } from './dec-meshes';
import { loadKernels } from '../../cli/wasm.mjs';
import { ROOT, SHARED, decflow, decflowJson } from './helpers';

const dir = mkdtempSync(join(tmpdir(), 'decflow-dec-lab-'));
const file = (name: string, text: string) => {
  const p = join(dir, name);
  writeFileSync(p, text);
  return p;
};
const torusObj = file('torus.obj', toObj(torusMesh(12, 8)));
const sphereObj = file('sphere.obj', toObj(sphereMesh(3)));

describe('decflow complex --dual', () => {
  const s = 1; // vertices (±1, ±1, ±1) alternate: a regular tetrahedron of edge a = 2√2
  const tet = file('tet.json', JSON.stringify({ simplices: [[0, 1, 2, 3]], vertices: [[s, s, s], [s, -s, -s], [-s, s, -s], [-s, -s, s]] }));
  it('gives the closed-form stars of a regular tetrahedron for both duals', () => {
    const a = 2 * Math.SQRT2, V = a ** 3 / (6 * Math.SQRT2);
    // ⋆0 = V/4; ⋆1 = a/(12√2) (two right triangles with legs the inradii a/(2√3) and a/(2√6), over a);
    // ⋆2 = (a/(2√6)) / ((√3/4)a²) = √2/(3a); ⋆3 = 1/V
    const want = [V / 4, a / (12 * Math.SQRT2), Math.SQRT2 / (3 * a), 1 / V];
    for (const dual of ['circumcentric', 'barycentric']) {
      const r = decflowJson('complex', tet, '--dual', dual);
      expect(r).toMatchObject({ dimension: 3, f_vector: [4, 6, 4, 1], betti: [1, 0, 0, 0], dual });
      expect(r.simplices_by_dim[1]).toEqual([[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]);
      r.hodge.forEach((diag: number[], k: number) => {
        expect(diag).toHaveLength(r.f_vector[k]);
        for (const x of diag) expect(x).toBeCloseTo(want[k], 12);
      });
    }
  });
  it('sums dual volumes to the total volume on an irregular solid, circumcentric signed', () => {
    // two tetrahedra sharing a face, one obtuse: Σ |⋆v| = V and Σ 1/⋆3 = V
    const p = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.3, 1], [0.9, 0.9, -0.1]];
    const vol = (t: number[]) => {
      const [o, b, c, d] = t.map((i) => p[i]);
      const u = b.map((x, i) => x - o[i]), v = c.map((x, i) => x - o[i]), w = d.map((x, i) => x - o[i]);
      return Math.abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
    };
    const tets = [[0, 1, 2, 3], [1, 2, 4, 3]];
    const V = tets.map(vol).reduce((x, y) => x + y);
    const f = file('two.json', JSON.stringify({ simplices: tets, vertices: p }));
    for (const dual of ['circumcentric', 'barycentric']) {
      const r = decflowJson('complex', f, '--dual', dual);
      const vertexStar = r.hodge[0] as number[]; // |⋆v| / |v| with |v| = 1
      expect(vertexStar.reduce((x, y) => x + y)).toBeCloseTo(V, 12);
      expect((r.hodge[3] as number[]).map((x) => 1 / x).reduce((x, y) => x + y)).toBeCloseTo(V, 12);
    }
  });
  it('equals the mesh ⋆1 (cotan) on a 2D complex given with [x, y] points', () => {
    const s3 = Math.sqrt(3);
    const f = file('rh.json', JSON.stringify({ simplices: [[0, 1, 2], [1, 3, 2]], vertices: [[0, 0], [1, 0], [0.5, s3 / 2], [1.5, s3 / 2]] }));
    const r = decflowJson('complex', f, '--dual', 'circumcentric');
    const edges: number[][] = r.simplices_by_dim[1];
    const i12 = edges.findIndex((e) => e[0] === 1 && e[1] === 2);
    expect(r.hodge[1][i12]).toBeCloseTo(1 / s3, 12); // interior edge: (cot 60° + cot 60°)/2
    expect(r.hodge[1][0]).toBeCloseTo(1 / (2 * s3), 12); // boundary edge 0–1
    for (const x of r.hodge[2]) expect(x).toBeCloseTo(4 / s3, 12); // 1/A
  });
  it('keeps the old output without --dual and names the fault in bad input', () => {
    const r = decflowJson('complex', file('plain.json', JSON.stringify({ simplices: [[0, 1, 2], [2, 3]] })));
    expect(Object.keys(r).sort()).toEqual(['betti', 'dimension', 'euler_characteristic', 'f_vector']);
    const noPos = decflow('complex', file('nopos.json', '{"simplices": [[0,1,2]]}'), '--dual', 'barycentric', '--json');
    expect(noPos.code).not.toBe(0);
    expect(noPos.stderr).toContain('vertices');
    const bad = decflow('complex', file('bad.json', '{"simplices": [[0,1],[1,2,-1]]}'), '--json');
    expect(bad.stderr).toMatch(/bad\.json: simplices\[1\]\[2\]/);
    const oob = decflow('complex', file('oob.json', '{"simplices": [[0,1,5]], "vertices": [[0,0],[1,0],[0,1]]}'), '--dual', 'circumcentric');
    expect(oob.stderr).toContain('simplices[0][2]: vertex 5 is out of range');
    const np = decflow('complex', file('np.json', '{"simplices": [[0,1,2],[2,3]], "vertices": [[0,0],[1,0],[0,1],[2,2]]}'), '--dual', 'circumcentric');
    expect(np.stderr).toContain('not pure');
    const voronoi = decflow('complex', tet, '--dual', 'voronoi');
    expect(voronoi.stderr).toContain("unknown dual 'voronoi' (use barycentric, circumcentric)");
    expect(voronoi.code).toBe(2);
  });
});

/** ∂ of a 1-chain given as [edge, coefficient] pairs, per vertex. */
const boundary1 = (edges: number[][], c: number[][]) => {
  const b = new Map<number, number>();
  for (const [e, x] of c) {
    b.set(edges[e][1], (b.get(edges[e][1]) ?? 0) + x);
    b.set(edges[e][0], (b.get(edges[e][0]) ?? 0) - x);
  }
  return [...b.values()].every((v) => v === 0);
};

/** Columns of ∂2 (per face: its three edges with signs), from the printed numbering. */
const faceColumns = (edges: number[][], faces: number[][]) => {
  const index = new Map(edges.map(([a, b], i) => [`${a},${b}`, i]));
  return faces.map((f) => {
    const col = new Map<number, number>();
    for (let n = 0; n < 3; n++) {
      const [a, b] = [f[n], f[(n + 1) % 3]];
      const fwd = index.get(`${a},${b}`);
      if (fwd !== undefined) col.set(fwd, (col.get(fwd) ?? 0) + 1);
      else col.set(index.get(`${b},${a}`)!, (col.get(index.get(`${b},${a}`)!) ?? 0) - 1);
    }
    return col;
  });
};

describe('decflow cycles', () => {
  it('gives independent H1 cycles of a torus in the mesh numbering of decflow ops', () => {
    const r = decflowJson('cycles', torusObj);
    expect(r.betti).toEqual([1, 2, 1]);
    expect(r.edges).toEqual(decflowJson('ops', torusObj).edges);
    expect(r.h1).toHaveLength(2);
    for (const g of r.h1) expect(boundary1(r.edges, g)).toBe(true);
    const d2 = faceColumns(r.edges, r.faces);
    const gens = r.h1.map((g: number[][]) => new Map(g.map(([e, x]) => [e, x])));
    // independent in homology: rank [∂2 | generators] = rank ∂2 + β1
    expect(rankModP([...d2, ...gens])).toBe(rankModP(d2) + 2);
    // the H2 generator is the sum of the faces (consistently oriented), a cycle
    expect(r.h2).toHaveLength(1);
    const total = new Map<number, number>();
    for (const [f, x] of r.h2[0]) for (const [e, s] of d2[f]) total.set(e, (total.get(e) ?? 0) + s * x);
    expect([...total.values()].every((v) => v === 0)).toBe(true);
  });
  it('drops the torsion loop of a Klein bottle over ℚ (JSON complex)', () => {
    // 4 × 4 grid, i periodic, crossing j = 4 flips i
    const m = 4, n = 4;
    const map = (i: number, j: number) => (j >= n ? ((-i % m + m) % m) * n + (j - n) : (i % m) * n + j);
    const s: number[][] = [];
    for (let i = 0; i < m; i++) for (let j = 0; j < n; j++) {
      const [a, b, c, d] = [map(i, j), map(i + 1, j), map(i + 1, j + 1), map(i, j + 1)];
      s.push([a, b, c], [a, c, d]);
    }
    const r = decflowJson('cycles', file('klein.json', JSON.stringify({ simplices: s })));
    expect(r.betti).toEqual([1, 1, 0]);
    expect(r.betti_z2).toEqual([1, 2, 1]);
    expect(r.h1).toHaveLength(1);
    expect(r.h2).toHaveLength(0);
    expect(boundary1(r.edges, r.h1[0])).toBe(true);
    const d2 = faceColumns(r.edges, r.faces);
    expect(rankModP([...d2, new Map(r.h1[0].map(([e, x]: number[]) => [e, x]))])).toBe(rankModP(d2) + 1);
  });
});

describe('decflow hodge', () => {
  const mesh = torusMesh(12, 8);
  const ops = decflowJson('ops', torusObj);
  const edges: number[][] = ops.edges;
  // ω = d(xy) + a rotation around the axis (not exact: harmonic content) + a local swirl
  const values = edges.map(([a, b]) => {
    const [p, q] = [mesh.p[a], mesh.p[b]];
    return q[0] * q[1] - p[0] * p[1] + 0.5 * (p[0] * q[1] - p[1] * q[0]) + 0.1 * Math.sin(3 * p[2] + q[0]);
  });
  const form = file('form.json', JSON.stringify({ values }));
  it('decomposes a 1-form on a torus: sums, orthogonal, exact = d0 α, harmonic closed, dimension 2', () => {
    const parts = join(dir, 'parts.json');
    const r = decflowJson('hodge', torusObj, '--form', form, '--out', parts);
    expect(r.harmonic_dimension).toBe(2);
    expect(['diagonal-cotan', 'whitney-galerkin']).toContain(r.inner_product);
    expect(r.reconstruction_error).toBeLessThan(1e-10);
    expect(r.orthogonality_error).toBeLessThan(1e-10);
    expect(r.coexact_residual).toBeLessThan(1e-8);
    for (const k of ['exact', 'coexact', 'harmonic', 'total']) expect(r.norms[k]).toBeGreaterThan(1e-3);
    const P = JSON.parse(readFileSync(parts, 'utf8'));
    values.forEach((w, e) => {
      expect(P.exact[e] + P.coexact[e] + P.harmonic[e]).toBeCloseTo(w, 10);
      const [a, b] = edges[e];
      expect(P.alpha[b] - P.alpha[a]).toBeCloseTo(P.exact[e], 10);
    });
    // d1 h = 0 on every face, with the faces' halfedge signs
    const d2 = faceColumns(edges, mesh.f);
    for (const col of d2) {
      let s = 0;
      for (const [e, sg] of col) s += sg * P.harmonic[e];
      expect(Math.abs(s)).toBeLessThan(1e-10);
    }
    expect(P.beta).toHaveLength(mesh.f.length);
    const w = decflowJson('hodge', torusObj, '--form', form, '--inner-product', 'whitney-galerkin');
    expect(w.inner_product).toBe('whitney-galerkin');
    expect(w.orthogonality_error).toBeLessThan(1e-10);
  });
  it('has no harmonic part on a sphere and refuses open surfaces and bad forms', () => {
    const sphereEdges = decflowJson('ops', sphereObj).edges;
    const f2 = file('sform.json', JSON.stringify({ values: sphereEdges.map((_: number[], i: number) => Math.sin(i)) }));
    const r = decflowJson('hodge', sphereObj, '--form', f2);
    expect(r.harmonic_dimension).toBe(0);
    expect(r.norms.harmonic).toBe(0);
    const open = file('open.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    const e1 = decflow('hodge', open, '--form', file('f3.json', '{"values": [1, 2, 3]}'));
    expect(e1.code).not.toBe(0);
    expect(e1.stderr).toContain('closed surface');
    const e2 = decflow('hodge', torusObj, '--form', file('bad.json', '{"values": [1, "x"]}'));
    expect(e2.stderr).toContain('bad.json: values[1] must be a finite number');
    const e3 = decflow('hodge', torusObj, '--form', file('short.json', '{"values": [1, 2]}'));
    expect(e3.stderr).toMatch(/torus\.obj: .*needs \d+ values/);
    expect(decflow('hodge', torusObj).stderr).toContain('--form');
  });
});

describe('decflow hodge on real meshes', () => {
  it.skipIf(!SHARED)('uses the Whitney inner product where cotan weights are not positive (skips without ../shared)', async () => {
    const k = await loadKernels();
    for (const [name, genus] of [['spot', 0], ['rocker-arm', 1]] as const) {
      const obj = join(SHARED!, 'meshes', `${name}.obj`);
      const bytes = readFileSync(obj);
      const mesh = k.Mesh.fromObjBytes(bytes);
      expect(Array.from(k.meshOperator(mesh, 'hodge1').values).some((w) => w <= 0)).toBe(true);
      const [pos, edges] = [mesh.positions, mesh.edges];
      mesh.free();
      const values = Array.from({ length: edges.length / 2 }, (_, e) => {
        const [a, b] = [edges[2 * e], edges[2 * e + 1]];
        return Math.sin(3 * pos[3 * a]) * pos[3 * b + 1] - pos[3 * a + 2] * pos[3 * b];
      });
      const r = decflowJson('hodge', obj, '--form', file(`${name}-form.json`, JSON.stringify({ values })));
      expect(r.inner_product).toBe('whitney-galerkin');
      expect(r.harmonic_dimension).toBe(2 * genus);
      expect(r.reconstruction_error).toBeLessThan(1e-10);
      expect(r.orthogonality_error).toBeLessThan(1e-10);
      expect(r.harmonic_closed_error).toBeLessThan(1e-10);
      expect(r.coexact_residual).toBeLessThan(1e-8);
      const d = decflow('hodge', obj, '--form', file(`${name}-f2.json`, JSON.stringify({ values })), '--inner-product', 'diagonal-cotan');
      expect(d.stderr).toContain('whitney-galerkin');
    }
  });
});

describe('decflow poisson', () => {
  it('solves Δφ = ρ − ρ̄ with the residual recomputed from decflow ops', () => {
    const m = sphereMesh(3);
    const rho = m.p.map((q) => q[2] + 0.3);
    const r = decflowJson('poisson', sphereObj, '--rho', file('rho.json', JSON.stringify({ rho })));
    const ops = decflowJson('ops', sphereObj);
    const A: number[] = ops.hodge0;
    const area = A.reduce((x, y) => x + y);
    const mean = A.reduce((s, a, i) => s + a * rho[i], 0) / area;
    expect(r.rho_mean[0]).toBeCloseTo(mean, 12);
    const Lphi = new Array(m.p.length).fill(0);
    for (const [i, j, v] of ops.laplacian) Lphi[i] += v * r.phi[j];
    m.p.forEach((_, i) => expect(-Lphi[i] / A[i]).toBeCloseTo(rho[i] - mean, 8));
    expect(A.reduce((s, a, i) => s + a * r.phi[i], 0)).toBeCloseTo(0, 12);
    expect(r.residual).toBeLessThan(1e-10);
    // Δz = −2z on the unit sphere: φ ≈ −z/2
    m.p.forEach((q, i) => expect(Math.abs(r.phi[i] + q[2] / 2)).toBeLessThan(0.02));
    const bad = decflow('poisson', sphereObj, '--rho', file('r2.json', '{"rho": [1, 2]}'));
    expect(bad.stderr).toContain('one per vertex');
  });
});

describe('DEC commands', () => {
  it('have --help and deliver JSON through pipes', () => {
    for (const c of ['complex', 'cycles', 'hodge', 'poisson']) {
      const h = decflow(c, '--help');
      expect(h.code).toBe(0);
      expect(h.stdout).toMatch(new RegExp(`usage: decflow ${c}`));
    }
    // the option lists come from the kernels' choices
    expect(decflow('hodge', '--help').stdout).toContain('--inner-product auto|diagonal-cotan|whitney-galerkin');
    expect(decflow('complex', '--help').stdout).toContain('--dual barycentric|circumcentric');
    const badInner = decflow('hodge', torusObj, '--form', 'x.json', '--inner-product', 'l2');
    expect(badInner.code).toBe(2);
    expect(badInner.stderr).toContain("unknown inner-product 'l2' (use auto, diagonal-cotan, whitney-galerkin)");
    const bin = join(ROOT, 'cli', 'decflow.mjs');
    const r = spawnSync('sh', ['-c', `node "${bin}" cycles "${torusObj}" --json | wc -c`], { encoding: 'utf8' });
    expect(Number(r.stdout.trim())).toBe(decflow('cycles', torusObj, '--json').stdout.length);
  });
});
