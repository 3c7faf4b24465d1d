// `decflow --native`: the native CLI (rust/decflow-cli) prints the same JSON and text as the WASM
// CLI for every command on small meshes, clean and broken: byte for byte for info, ops, complex,
// cycles and version (and the mcf / conformal summaries); hodge and poisson the same JSON with
// every number within 1e-12 relative (a sparse Cholesky solve: faer sums in another order with
// x86-64's SIMD than in wasm32, so the last digits differ); for the flows the same JSON less the
// timing fields (TIMING), positions within 1e-9 relative (mcf, curve) and 1e-7 (conformal, an
// eigensolver in the loop). The automatic switch to the native build (cli/auto-native.mjs) is
// tested with a lowered limit.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { nativeBinary } from '../../cli/native.mjs';
import { loadKernels } from '../../cli/wasm.mjs';
import { decflow } from './helpers';

const dir = mkdtempSync(join(tmpdir(), 'decflow-native-'));
const files: Record<string, string> = {};

/** The keys that hold wall times (seconds), left out before the flows' JSON is compared. */
const TIMING = ['seconds', 'phases', 'phase_seconds'];

beforeAll(async () => {
  nativeBinary(); // builds it once (cargo), so the timed calls below only run it
  const k = await loadKernels();
  const obj = (m: { positions: Float64Array; faces: Uint32Array }, drop = 0, squash = 1) => {
    let s = '';
    for (let i = 0; i < m.positions.length; i += 3) s += `v ${m.positions[i]} ${m.positions[i + 1]} ${m.positions[i + 2] * squash}\n`;
    for (let i = 3 * drop; i < m.faces.length; i += 3) s += `f ${m.faces[i] + 1} ${m.faces[i + 1] + 1} ${m.faces[i + 2] + 1}\n`;
    return s;
  };
  const sphere = k.icosphere(2);
  const torus = k.torusMesh(1, 0.4, 12, 8);
  const blob = k.exampleSurface('bumpy-blob', 3);
  const nt = torus.positions.length / 3;
  const texts: Record<string, string> = {
    sphere: obj(sphere),
    holed: obj(torus, 5),
    torus: obj(torus),
    blob: obj(blob),
    // a non-manifold edge, a duplicate face, a repeated vertex, an unreferenced vertex, an unknown keyword
    broken: 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\nv 9 9 9\nf 1 2 3\nf 1 2 4\nf 1 2 5\nf 3 2 1\nf 1 1 2\nfoo\n',
    bad: 'v 0 0 0\nv 1 0 x\nf 1 2 3\n',
  };
  const curve = k.curvePreset('star', 48);
  const points = Array.from({ length: curve.length / 2 }, (_, i) => [curve[2 * i], curve[2 * i + 1]]);
  const ne = 3 * nt; // a torus: E = 3V
  const json: Record<string, unknown> = {
    curve: { points },
    // the boundary of a tetrahedron with positions, and a triangle with its edges and a loose edge
    tet: { simplices: [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]], vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]] },
    loops: { simplices: [[0, 1], [1, 2], [2, 0], [2, 3], [3, 4], [4, 2], [5]] },
    form: { values: Array.from({ length: ne }, (_, i) => Math.sin(0.7 * i) + 0.3 * Math.cos(1.3 * i)) },
    rho: { rho: Array.from({ length: nt }, (_, i) => Math.cos(0.41 * i)) },
  };
  sphere.free();
  torus.free();
  blob.free();
  for (const [name, text] of Object.entries(texts)) writeFileSync((files[name] = join(dir, `${name}.obj`)), text);
  for (const [name, v] of Object.entries(json)) writeFileSync((files[name] = join(dir, `${name}.json`)), JSON.stringify(v));
}, 900_000);

/** `decflow args…` with extra environment variables. */
function decflowEnv(env: Record<string, string>, ...args: string[]) {
  const bin = fileURLToPath(new URL('../../cli/decflow.mjs', import.meta.url));
  const r = spawnSync(process.execPath, [bin, ...args], { encoding: 'utf8', env: { ...process.env, ...env } });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

const both = (...args: string[]) => [decflow(...args), decflow('--native', ...args)];

/** Same stdout, stderr and exit code. */
function same(...args: string[]) {
  const [w, n] = both(...args);
  expect(n.code, `${args.join(' ')}: ${n.stderr}`).toBe(w.code);
  expect(n.stdout, args.join(' ')).toBe(w.stdout);
  expect(n.stderr, args.join(' ')).toBe(w.stderr);
}

/** `v` without the TIMING keys, at any depth. */
function untimed(v: unknown): unknown {
  if (Array.isArray(v)) return v.map(untimed);
  if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).filter(([key]) => !TIMING.includes(key)).map(([key, x]) => [key, untimed(x)]));
  return v;
}

/** Numbers within `rel` relative (or 1e-12 absolute, for values that are rounding noise around 0); everything else equal. */
function close(a: unknown, b: unknown, rel: number, at = '$'): void {
  if (typeof a === 'number' && typeof b === 'number') {
    const d = Math.abs(a - b);
    if (!(d <= rel * Math.max(Math.abs(a), Math.abs(b)) || d <= 1e-12)) throw new Error(`${at}: ${a} vs ${b}`);
    return;
  }
  if (Array.isArray(a) && Array.isArray(b)) {
    expect(b.length, at).toBe(a.length);
    a.forEach((x, i) => close(x, b[i], rel, `${at}[${i}]`));
    return;
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    expect(Object.keys(b).sort(), at).toEqual(Object.keys(a).sort());
    for (const key of Object.keys(a)) close((a as Record<string, unknown>)[key], (b as Record<string, unknown>)[key], rel, `${at}.${key}`);
    return;
  }
  expect(b, at).toEqual(a);
}

/** Runs a command both ways with --json: the same JSON less timing, numbers within `rel`. */
function sameFlow(rel: number, ...args: string[]) {
  const [w, n] = both(...args, '--json');
  expect(w.code, w.stderr).toBe(0);
  expect(n.code, n.stderr).toBe(w.code);
  expect(n.stderr).toBe(w.stderr);
  const [jw, jn] = [JSON.parse(w.stdout), JSON.parse(n.stdout)];
  close(untimed(jw), untimed(jn), rel);
  return [jw, jn];
}

/** A summary with its error figures (rounding noise below 1e-10, x.xxe-N) masked. */
const masked = (s: string) => s.replace(/\d\.\d+e-(1\d|[2-9]\d)/g, 'x.xxe-N');

/** Vertex positions of an OBJ file. */
const positions = (path: string) => readFileSync(path, 'utf8').split('\n').filter((l) => l.startsWith('v ')).map((l) => l.slice(2).split(' ').map(Number));

describe('decflow --native', () => {
  for (const name of ['sphere', 'holed', 'broken']) {
    it(`info and ops on the ${name} mesh: the same JSON and text as WASM`, () => {
      for (const args of [['info', files[name], '--json'], ['info', files[name]], ['ops', files[name], '--json'],
        ['ops', files[name], '--laplacian', 'umbrella', '--dual', 'circumcentric', '--json'], ['ops', files[name]]]) {
        same(...args);
      }
    });
  }

  it('version, and complex and cycles of JSON complexes: the same bytes', () => {
    same('version', '--json');
    same('version');
    for (const cx of [files.tet, files.loops]) {
      same('complex', cx, '--json');
      same('complex', cx);
      same('cycles', cx, '--json');
      same('cycles', cx);
    }
    same('complex', files.tet, '--dual', 'circumcentric', '--json');
    same('complex', files.tet, '--dual', 'barycentric');
  });

  it('cycles of OBJ meshes: the same bytes', () => {
    for (const m of [files.torus, files.holed, files.sphere]) {
      same('cycles', m, '--json');
      same('cycles', m);
    }
  });

  it('hodge and poisson: the same JSON within 1e-12, --out files included; the same summaries', () => {
    for (const inner of [[], ['--inner-product', 'whitney-galerkin']]) {
      const [wo, no] = [join(dir, 'parts-wasm.json'), join(dir, 'parts-native.json')];
      sameFlow(1e-12, 'hodge', files.torus, '--form', files.form, ...inner, '--out', wo);
      decflow('--native', 'hodge', files.torus, '--form', files.form, ...inner, '--out', no);
      close(JSON.parse(readFileSync(wo, 'utf8')), JSON.parse(readFileSync(no, 'utf8')), 1e-12);
      const [w, n] = both('hodge', files.torus, '--form', files.form, ...inner);
      expect(masked(n.stdout)).toBe(masked(w.stdout));
    }
    sameFlow(1e-12, 'poisson', files.torus, '--rho', files.rho);
    const [w, n] = both('poisson', files.torus, '--rho', files.rho);
    expect(masked(n.stdout)).toBe(masked(w.stdout));
    sameFlow(1e-12, 'poisson', files.holed, '--rho', files.rho); // with a boundary
    same('poisson', files.sphere, '--rho', files.rho, '--json'); // 96 values for 162 vertices: the kernels' message
  });

  it('mcf: the same reports (less timing) and final positions within 1e-9', () => {
    for (const extra of [['--laplacian', 'cotan', '--step', '0.01', '--normalize', 'volume'],
      ['--laplacian', 'umbrella', '--step', '1', '--solver', 'direct'],
      ['--laplacian', 'cotan', '--step', '0.003', '--solver', 'cg', '--fix-boundary'],
      ['--laplacian', 'intrinsic-delaunay', '--step', '0.02', '--adaptive']]) {
      const mesh = extra.includes('--fix-boundary') ? files.holed : files.blob;
      const [wo, no] = [join(dir, 'mcf-wasm.obj'), join(dir, 'mcf-native.obj')];
      const [jw] = sameFlow(1e-9, 'mcf', mesh, ...extra, '--steps', '3', '--out', wo);
      expect(jw.steps).toHaveLength(4);
      decflow('--native', 'mcf', mesh, ...extra, '--steps', '3', '--out', no);
      close(positions(wo), positions(no), 1e-9);
    }
  });

  it('mcf and conformal text summaries: the same lines', () => {
    same('mcf', files.blob, '--laplacian', 'cotan', '--step', '0.01', '--steps', '2');
    same('conformal', files.blob, '--step', '0.5', '--steps', '2');
  });

  it('conformal: the same reports (less timing) and positions within 1e-7', () => {
    const [wo, no] = [join(dir, 'cf-wasm.obj'), join(dir, 'cf-native.obj')];
    const [jw] = sameFlow(1e-7, 'conformal', files.blob, '--step', '0.5', '--steps', '2', '--out', wo);
    expect(jw.steps).toHaveLength(3);
    expect(Object.keys(jw.phase_seconds).length).toBeGreaterThan(0);
    decflow('--native', 'conformal', files.blob, '--step', '0.5', '--steps', '2', '--out', no);
    close(positions(wo), positions(no), 1e-7);
    sameFlow(1e-7, 'conformal', files.torus, '--steps', '1', '--eigen', 'krylov', '--no-adaptive');
  });

  it('curve: the same reports and points within 1e-9', () => {
    for (const flow of ['positions', 'isometric', 'isometric-closed', 'isometric-first-order', 'isometric-poisson']) {
      const step = flow === 'positions' ? '1e-5' : '0.2';
      sameFlow(1e-9, 'curve', files.curve, '--flow', flow, '--step', step, '--steps', '20', '--every', '5');
    }
    const [w, n] = both('curve', files.curve, '--flow', 'isometric-closed', '--step', '0.2', '--steps', '5');
    expect(masked(n.stdout)).toBe(masked(w.stdout));
  });

  it('errors name the file and the line, with the same exit codes', () => {
    const [w, n] = both('info', files.bad);
    expect([w.code, n.code]).toEqual([1, 1]);
    expect(n.stderr).toBe(w.stderr);
    const [wd, nd] = both('ops', files.sphere, '--dual', 'nope');
    expect([wd.code, nd.code]).toEqual([2, 2]);
    expect(nd.stderr).toBe(wd.stderr);
    const [wm, nm] = both('info', join(dir, 'missing.obj'));
    expect(nm.stderr).toBe(wm.stderr);
  });

  it('usage errors and refusals: the same messages and exit codes', () => {
    for (const args of [['mcf', files.sphere, '--laplacian', 'nope', '--step', '1'], ['mcf', files.sphere, '--step', '-1'],
      ['mcf', files.sphere, '--step', '1', '--steps', '1.5'], ['mcf'], ['conformal', files.holed, '--steps', '1'],
      ['conformal', files.sphere, '--no-projection', '--constraints', 'conformal-no-handles'], ['hodge', files.torus],
      ['hodge', files.holed, '--form', files.form], ['poisson', files.torus]]) {
      same(...args);
    }
  });

  it('more usage errors, unknown options and --help: the same as WASM', () => {
    for (const args of [['cycles'], ['complex', join(dir, 'missing.json')],
      ['curve', files.curve, '--step', '0.1', '--steps', '3'], ['curve', files.curve, '--flow', 'positions', '--step', '0', '--steps', '3'],
      ['curve', files.curve, '--flow', 'positions', '--step', '0.1'], ['mcf', files.sphere, '--step', '1', '--bogus'],
      ['hodge', files.torus, '--form=x', '--no-such=1'], ['mcf', '--help'], ['cycles', '--help']]) {
      same(...args);
    }
  });

  it('switches to the native build by itself past the memory limit, saying so; --wasm does not', () => {
    const env = { DECFLOW_WASM_LIMIT_BYTES: '1000' };
    const args = ['poisson', files.torus, '--rho', files.rho, '--json'];
    const w = decflow(...args);
    const a = decflowEnv(env, ...args);
    expect(a.code, a.stderr).toBe(0);
    expect(a.stderr).toMatch(/^decflow: poisson on 96 vertices needs ~0\.0 GB, more than WASM's 0\.0 GB: running the native build\n$/);
    close(JSON.parse(w.stdout), JSON.parse(a.stdout), 1e-12);
    const forced = decflowEnv(env, '--wasm', ...args);
    expect(forced.stderr).toBe('');
    expect(forced.stdout).toBe(w.stdout);
    // MCF with PCG factors nothing: no switch; under auto it factors from t = 30 time units on
    const cg = decflowEnv(env, 'mcf', files.torus, '--step', '0.001', '--solver', 'cg');
    expect(cg.code, cg.stderr).toBe(0);
    expect(cg.stderr).toBe('');
    const small = decflowEnv(env, 'mcf', files.torus, '--step', '1e-6', '--json');
    expect([small.code, small.stderr]).toEqual([0, '']);
    const h2 = JSON.parse(small.stdout).h2;
    for (const [step, laplacian, native] of [[25 * h2, 'cotan', false], [35 * h2, 'cotan', true], [25, 'umbrella', false], [35, 'umbrella', true]] as const) {
      const r = decflowEnv(env, 'mcf', files.torus, '--laplacian', laplacian, '--step', String(step));
      expect(r.code, r.stderr).toBe(0);
      expect(r.stderr.includes('running the native build'), `${laplacian} t = ${step}: ${r.stderr}`).toBe(native);
    }
  });
});
