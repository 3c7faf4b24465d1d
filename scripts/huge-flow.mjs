// `node scripts/huge-flow.mjs`: a ~2M-vertex generated mesh through every surface flow in the
// kernels' WASM under Node (the code the page runs, 4 GB of WASM memory at most); each case runs in
// its own Node process under GNU time (peak resident memory, wall time) and must either flow (one
// step, finite positions, volume / area / Willmore energy on the trend of the same flow at ¼ and ½
// the resolution) or be refused with a message. Writes docs/huge-meshes.md.
// `node scripts/huge-flow.mjs --case NAME` runs one case and prints one JSON line.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ROOT, log } from './lib.mjs';

// A 2048 × 1024 torus of revolution: 2,097,152 vertices, 4,194,304 triangles. It is genus 1, which
// the conformal flow refuses by design, so the conformal flow also runs on the largest generated
// genus-0 mesh, the level-8 icosphere (655,362 vertices).
const TORUS = [2048, 1024];
// and the largest the OBJ reader accepts (4M vertices): 2896 × 1380 = 3,996,480 vertices
const TORUS_4M = [2896, 1380];
/** Where the measured part of docs/huge-meshes.md ends and the hand-written part begins. */
const MEASURED_END = '<!-- end of the part written by scripts/huge-flow.mjs -->';
const CASES = {
  'mcf-cotan-pcg': { label: 'implicit MCF, cotan, t = h² (auto: PCG)', mesh: 'torus', laplacian: 'cotan', t: 1, solver: 'auto' },
  'mcf-umbrella-pcg': { label: 'implicit MCF, umbrella, t = 1 (auto: PCG)', mesh: 'torus', laplacian: 'umbrella', t: 1, solver: 'auto' },
  'mcf-cotan-direct': { label: 'implicit MCF, cotan, t = 100 h² (direct Cholesky)', mesh: 'torus', laplacian: 'cotan', t: 100, solver: 'direct' },
  'mcf-cotan-direct-4m': { label: 'implicit MCF, cotan, t = 100 h² (direct Cholesky), 4.0M-V torus', mesh: 'torus4m', laplacian: 'cotan', t: 100, solver: 'direct' },
  'mcf-cotan-auto-4m': { label: 'implicit MCF, cotan, t = 100 h² (auto), 4.0M-V torus', mesh: 'torus4m', laplacian: 'cotan', t: 100, solver: 'auto' },
  'conformal-torus': { label: 'conformal flow, τ = 0.5 (2.1M-V torus)', mesh: 'torus', conformal: true },
  'conformal-sphere': { label: 'conformal flow, τ = 0.5 (655k-V icosphere, slightly squashed)', mesh: 'icosphere', conformal: true },
};

/** The case's mesh; `scale` ¼ or ⅛ gives the same shape at a quarter or an eighth of the resolution. */
function makeMesh(k, kind, scale = 1) {
  const dims = (d) => d.map((n) => Math.round(n * scale));
  const m = kind === 'torus' ? k.torusMesh(1, 0.4, ...dims(TORUS)) : kind === 'torus4m' ? k.torusMesh(1, 0.4, ...dims(TORUS_4M))
    : k.icosphere(8 + Math.log2(scale));
  const positions = m.positions;
  // squash the sphere so the conformal flow has something to do
  if (kind === 'icosphere') for (let i = 2; i < positions.length; i += 3) positions[i] *= 0.7;
  const faces = m.faces;
  m.free();
  return { positions, faces };
}

/** Enclosed volume (1/6 Σ a·(b×c)) and area, recomputed here from the positions. */
function measure(p, f) {
  let volume = 0, area = 0;
  for (let i = 0; i < f.length; i += 3) {
    const a = 3 * f[i], b = 3 * f[i + 1], c = 3 * f[i + 2];
    const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
    const v = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    area += 0.5 * Math.hypot(...n);
    volume += (p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) - p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c])
      + p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c])) / 6;
  }
  return { volume, area };
}

/**
 * Set-up and one step of the case's flow on a mesh: the report, the positions, the step taken, and
 * V, A, W before and after. MCF steps by `t`, or by the case's t in units of this mesh's h² when
 * `t` is not given; the conformal flow by τ = 0.5.
 */
function flowOnce(k, guard, c, { positions, faces }, t) {
  const options = c.conformal ? { flow: 'conformal' } : { flow: 'mcf', laplacian: c.laplacian, solver: c.solver };
  const flow = guard(k, 'set-up', () => new k.SurfaceFlow(positions, faces, JSON.stringify(options)));
  try {
    const w0 = JSON.parse(flow.state()).willmore;
    const t0 = performance.now();
    const step = c.conformal ? 0.5 : t ?? c.t * flow.timeUnit();
    const r = JSON.parse(guard(k, 'step 1', () => flow.step(step)));
    const step_s = (performance.now() - t0) / 1000;
    const p = flow.positions();
    const before = { ...measure(positions, faces), willmore: w0 }, after = { ...measure(p, faces), willmore: r.willmore };
    return { r, p, step, step_s, before, after };
  } finally {
    flow.free();
  }
}

const rel = (o, q) => (o.after[q] - o.before[q]) / o.before[q];

/**
 * Does the huge mesh continue the trend of the same step (the same t, not the same t/h²) on the same
 * shape at ⅛ and ¼ of its resolution? The relative changes of V, A (MCF only: the conformal flow
 * restores the area) and W converge to those of the smooth surface at second order in the edge
 * length, so from ⅛ → ¼ → full resolution the differences shrink by about 15/48: the last one must
 * be at most half the one before (or below 1e-3 of the change), with the same sign, never 0, throughout.
 * "finite" alone would accept a flow that did nothing.
 */
function trend(c, runs) {
  const out = { vertices: runs.map((o) => o.vertices), ok: true, checks: {} };
  for (const q of c.conformal ? ['volume', 'willmore'] : ['volume', 'area', 'willmore']) {
    const [s, m, b] = runs.map((o) => rel(o, q));
    const ratio = Math.abs(b - m) / Math.abs(m - s);
    // a change of exactly 0 (a flow that returned its input) has no sign
    const ok = b !== 0 && Math.sign(s) === Math.sign(b) && Math.sign(m) === Math.sign(b) && (ratio <= 0.5 || Math.abs(b - m) <= 1e-3 * Math.abs(b));
    out.checks[q] = { relative_change: [s, m, b], difference_ratio: ratio, ok };
    out.ok &&= ok;
  }
  return out;
}

async function runCase(name) {
  const c = CASES[name];
  const { loadKernels, guard } = await import('../cli/wasm.mjs');
  const k = await loadKernels();
  const t0 = performance.now();
  const mesh = makeMesh(k, c.mesh);
  const out = { case: name, vertices: mesh.positions.length / 3, faces: mesh.faces.length / 3 };
  try {
    const big = flowOnce(k, guard, c, mesh);
    out.setup_s = (performance.now() - t0) / 1000 - big.step_s;
    out.step_s = big.step_s;
    const { r, p } = big;
    out.finite = p.every(Number.isFinite);
    out.solver = r.solver;
    out.warning = r.warning;
    out.cg_iterations = r.cg_iterations;
    out.eigen_method = r.eigen_method;
    out.eigen_iterations = r.eigen_iterations;
    out.phases = r.phases;
    out.before = big.before;
    out.after = big.after;
    // the same step at an eighth and a quarter of the resolution: the huge one must continue their trend
    const runs = [0.125, 0.25].map((s) => {
      const m = makeMesh(k, c.mesh, s);
      return { vertices: m.positions.length / 3, ...flowOnce(k, guard, c, m, big.step) };
    });
    runs.push({ vertices: out.vertices, ...big });
    out.trend = trend(c, runs);
    out.ok = out.finite && out.trend.ok;
  } catch (e) {
    out.ok = false;
    out.error = String(e.message ?? e);
  }
  out.wasm_memory_mb = Math.round((k.wasmMemoryBytes?.() ?? 0) / 2 ** 20);
  console.log(JSON.stringify(out));
}

function parent() {
  const rows = [];
  for (const [name, c] of Object.entries(CASES)) {
    const r = spawnSync('/usr/bin/time', ['-f', '%M %e', process.execPath, fileURLToPath(import.meta.url), '--case', name],
      { encoding: 'utf8', maxBuffer: 1 << 26, timeout: 1_200_000 });
    const timing = (r.stderr.trim().split('\n').pop() ?? '').split(' ');
    const [kb, secs] = [Number(timing[0]), Number(timing[1])];
    const line = r.stdout.split('\n').find((l) => l.startsWith('{'));
    let result;
    if (!line) {
      result = `crashed (exit ${r.status}): ${r.stderr.trim().split('\n').slice(-3).join(' ')}`;
    } else {
      const o = JSON.parse(line);
      const offTrend = o.trend && !o.trend.ok ? Object.entries(o.trend.checks).filter(([, v]) => !v.ok).map(([q]) => q).join(', ') : '';
      result = o.ok
        ? `flows: 1 step in ${o.step_s.toFixed(1)} s (set-up ${o.setup_s.toFixed(1)} s)${o.solver ? `, ${o.solver}${o.cg_iterations ? ` ${o.cg_iterations} it` : ''}` : ''}${o.eigen_method ? `, eigensolver ${o.eigen_method} ${o.eigen_iterations} it` : ''}, finite, V/A/W on the trend of ⅛ and ¼ resolution${o.warning ? ` (${o.warning})` : ''}`
        : o.error ? `refused: ${o.error}` : `WRONG: ${o.finite ? '' : 'non-finite positions; '}${offTrend ? `off the trend of ⅛ and ¼ resolution: ${offTrend}` : ''}`;
      result += `; WASM memory ${o.wasm_memory_mb} MB`;
      if (!rows.length) rows.meshNote = `${o.vertices.toLocaleString('en')} vertices, ${o.faces.toLocaleString('en')} triangles`;
    }
    rows.push([c.label, result.replace(/\|/g, '\\|'), `${(kb / 1024).toFixed(0)} MB`, `${secs.toFixed(1)} s`]);
    log(`${c.label}: ${result}`);
  }
  const md = `# Huge meshes through the flows

Produced by \`node scripts/huge-flow.mjs\` (rerun it to refresh this page). The mesh is generated by
the kernels (\`torusMesh(1, 0.4, ${TORUS.join(', ')})\`: ${rows.meshNote ?? 'see the script'}; the conformal
flow, genus 0 only, also on the level-8 icosphere with z × 0.7, 655,362 vertices); each row is one
Node process running the kernels' WASM (the code the page runs; WASM memory is 4 GB at most), set-up
plus one step, measured with GNU time (peak resident memory of the whole process, wall time). Every
case must either flow (finite positions, and the relative changes of volume, area and Willmore energy
continuing the trend of the same step at ⅛ and ¼ of the resolution) or be refused with a message;
none may crash.
Machine: ${cpus()[0]?.model ?? 'unknown'} × ${cpus().length}, node ${process.version}.

| flow | result | peak memory | time |
|---|---|---|---|
${rows.map((r) => `| ${r.join(' | ')} |`).join('\n')}
`;
  // the sections after the table (the native build, the memory estimate) are written by hand: kept
  const page = join(ROOT, 'docs', 'huge-meshes.md');
  const old = existsSync(page) ? readFileSync(page, 'utf8') : '';
  writeFileSync(page, `${md}\n${old.includes(MEASURED_END) ? old.slice(old.indexOf(MEASURED_END)) : `${MEASURED_END}\n`}`);
  log('wrote docs/huge-meshes.md');
}

const i = process.argv.indexOf('--case');
if (i > 0) await runCase(process.argv[i + 1]);
else parent();
