// `node bench/conformal-steps.mjs [--reps N] [--steps N] [--before DIR] [--native BIN] [--meshes a,b]`:
// the first conformal steps (τ = 0.5, the adaptive step: a refused step retried with τ halved) on the
// shared closed meshes, the wall time of each step — refused tries included, since the user waits
// for them — beside issue 16's targets (docs/conformal.md#conformal-screening).
// WASM under Node: the kernels compiled, then one untimed run of the same steps (V8's tier-up and
// the symbolic analyses are a first-use cost of the page, not of a step), then `--reps` timed runs
// from the input (flow.reset(), analyses kept), medians per step. `--before DIR` times a second
// kernels build (e.g. the starting commit's web/pkg/kernels) the same way in the same run.
// `--native BIN`: decflow-native (rust/decflow-cli) in a fresh process per run, same steps.
// The meshes are read from ../shared/meshes (never copied); absent there, the row says skipped.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(fileURLToPath(import.meta.url), '..', '..');
const SHARED = join(ROOT, '..', 'shared', 'meshes');
const args = process.argv.slice(2);
const value = (flag) => {
  const i = args.indexOf(flag);
  return i >= 0 ? args[i + 1] : undefined;
};
const reps = Math.max(1, Number(value('--reps') ?? 3));
const steps = Math.max(1, Number(value('--steps') ?? 4));
/** Issue 16's per-step targets (s); the other meshes are measured without one. */
const TARGET = { spot: 0.1, nefertiti: 1, 'rocker-arm': 0.5 };
const meshes = (value('--meshes') ?? 'spot,cheburashka,rocker-arm,nefertiti').split(',');
const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

async function kernels(dir) {
  const k = await import(join(resolve(dir), 'decflow_wasm.js'));
  k.initSync({ module: readFileSync(join(dir, 'decflow_wasm_bg.wasm')) });
  return k;
}

/** `steps` adaptive steps from the input: [{s, halvings, tau, method, w}] per step. */
function run(flow) {
  const out = [];
  let tau = 0.5;
  for (let i = 0; i < steps; i++) {
    const t = performance.now();
    const r = JSON.parse(flow.adaptiveStep(tau));
    out.push({ s: (performance.now() - t) / 1000, halvings: r.halvings, tau: r.step_used, method: r.eigen_method, w: r.willmore });
    tau = r.step_used;
  }
  return out;
}

/** Per step: the median wall time over `reps` runs after one untimed run, and the last run's report. */
function wasmSteps(k, file) {
  const m = k.Mesh.fromObjBytes(readFileSync(file));
  const flow = new k.SurfaceFlow(m.positions, m.faces, JSON.stringify({ flow: 'conformal' }));
  m.free();
  run(flow);
  const runs = [];
  for (let r = 0; r < reps; r++) {
    flow.reset();
    runs.push(run(flow));
  }
  flow.free();
  return runs[0].map((_, i) => ({ ...runs[runs.length - 1][i], s: median(runs.map((x) => x[i].s)) }));
}

/** The same steps natively, a fresh process per run; medians per step. */
function nativeSteps(bin, file) {
  const runs = [];
  for (let r = 0; r < reps; r++) {
    const p = spawnSync(bin, ['conformal', file, '--steps', String(steps), '--json'], { encoding: 'utf8', maxBuffer: 1 << 28 });
    if (p.status !== 0) throw new Error(`${bin} conformal ${file}: ${p.stderr}`);
    runs.push(JSON.parse(p.stdout).steps.slice(1).map((x) => ({ s: x.seconds, halvings: x.halvings, tau: x.step_used, method: x.eigen_method, w: x.willmore })));
  }
  return runs[0].map((_, i) => ({ ...runs[runs.length - 1][i], s: median(runs.map((x) => x[i].s)) }));
}

const after = await kernels(join(ROOT, 'web', 'pkg', 'kernels'));
const beforeDir = value('--before');
const before = beforeDir ? await kernels(beforeDir) : undefined;
const native = value('--native');
const cell = (x) => (x ? `${x.s.toFixed(3)} s${x.halvings ? ` (${x.halvings} refused)` : ''}${x.method === 'preconditioned' ? '' : ` [${x.method}]`}` : '—');
console.log(`conformal steps, τ = 0.5 adaptive, WASM under Node ${process.version} (after one untimed run), medians of ${reps}; [krylov] = the factorisation of K was used`);
console.log(`| mesh | step | target | ${before ? 'WASM before | ' : ''}WASM | ${native ? 'native | ' : ''}τ used | W |`);
console.log(`|---|---|---|${before ? '---|' : ''}---|${native ? '---|' : ''}---|---|`);
const skipped = [];
const notes = [];
for (const name of meshes) {
  const file = join(SHARED, `${name}.obj`);
  if (!existsSync(file)) {
    skipped.push(name);
    continue;
  }
  const a = wasmSteps(after, file);
  const b = before ? wasmSteps(before, file) : undefined;
  const n = native ? nativeSteps(native, file) : undefined;
  for (let i = 0; i < steps; i++) {
    const t = TARGET[name];
    const met = t === undefined ? '' : a[i].s <= t ? ' met' : ' not met';
    console.log(`| ${name} | ${i + 1} | ${t === undefined ? '—' : `≤ ${t} s${met}`} | ${b ? `${cell(b[i])} | ` : ''}${cell(a[i])} | ${n ? `${cell(n[i])} | ` : ''}${a[i].tau} | ${a[i].w.toPrecision(8)} |`);
  }
  if (b) notes.push(`${name}: W after ${steps} steps, before/after relative difference ${(Math.abs(b[steps - 1].w - a[steps - 1].w) / a[steps - 1].w).toExponential(1)}`);
}
for (const n of notes) console.log(n);
if (skipped.length) console.log(`skipped (no ../shared/meshes): ${skipped.join(', ')}`);
