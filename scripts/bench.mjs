// `npm run bench [-- --reps N --filter TEXT] [--references] [--io] [--conformal]`: every named case natively (cargo, release) and in
// WASM under Node, repeated; prints a table of medians and the WASM/native ratio, plus machine info.
// Then the bytes of the optimised static build (`npm run build`, scripts/bytes.mjs), per file and
// per lab beside the targets; left out when --filter names something else, or with
// --no-bytes; `--filter bytes` prints only these (no timed cases). `--filter native-big`
// runs the opt-in native-only rows (decflow-bench's NATIVE_ONLY: an MCF step on a torus past WASM's
// 4 GB, with the process's peak resident memory; docs/huge-meshes.md#huge-native).
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { cpus, totalmem } from 'node:os';
import { join } from 'node:path';
import { bootstrap } from './bootstrap.mjs';
import { buildWasm } from './build-wasm.mjs';
import { buildSite } from './build.mjs';
import { bytesReport } from './bytes.mjs';
import { nativeBinary } from '../cli/native.mjs';
import { ROOT, RUST, capture, log, must, run } from './lib.mjs';

const references = process.argv.includes('--references');
// `--io`: only the OBJ-in rows (bench/obj-io.mjs: the 76 MB torus, reader / edges / diagnostics /
// `decflow info`, with libigl's reader under --references), then the same file opened in the
// browser (bench/obj-drop.mjs: choose → first frame / report / flow set up; not with --no-browser)
const io = process.argv.includes('--io');
// `--conformal`: only the conformal-steps rows (bench/conformal-steps.mjs: the first adaptive steps on
// the shared closed meshes, WASM beside native, against issue 16's per-step targets)
const conformal = process.argv.includes('--conformal');
const noBytes = process.argv.includes('--no-bytes');
const passthrough = process.argv.slice(2).filter((a) => !['--references', '--no-bytes', '--io', '--no-browser', '--conformal'].includes(a));
const filterAt = passthrough.indexOf('--filter');
const bytes = !noBytes && (filterAt < 0 || 'bytes'.includes(passthrough[filterAt + 1] ?? ''));
const onlyBytes = bytes && filterAt >= 0 && passthrough[filterAt + 1] === 'bytes';

function collect(cmd, args, opts) {
  return new Promise((ok, fail) => {
    const child = spawn(cmd, args, { stdio: ['ignore', 'pipe', 'inherit'], ...opts });
    let out = '';
    child.stdout.on('data', (d) => (out += d));
    child.on('exit', (code) => (code === 0 ? ok(out) : fail(new Error(`${cmd} exited with ${code}`))));
  });
}
/** The reference runs' environment: BLAS on one thread, as decflow's rows. */
const ONE_THREAD = { ...process.env, OPENBLAS_NUM_THREADS: '1', OMP_NUM_THREADS: '1' };
const parse = (out) => out.split('\n').filter((l) => l.startsWith('{')).map((l) => JSON.parse(l));

/**
 * The Python for the reference runs: a venv in .cache/refenv with libigl, scipy and (when it builds)
 * scikit-sparse 0.4.16 against Debian's SuiteSparse (0.5 needs a newer SuiteSparse than Debian 12's).
 * Installed once; later runs only check.
 */
async function referenceEnv() {
  const env = join(ROOT, '.cache', 'refenv');
  const py = join(env, 'bin', 'python');
  const has = (mod) => capture(py, ['-c', `import ${mod}`]) !== null;
  if (!has('igl')) {
    log('setting up the reference Python (libigl, scipy) in .cache/refenv');
    await must('python3', ['-m', 'venv', env]);
    await must(join(env, 'bin', 'pip'), ['install', '-q', 'libigl', 'scipy', 'numpy']);
  }
  if (!has('sksparse.cholmod')) {
    log('trying scikit-sparse 0.4.16 (CHOLMOD) against Debian libsuitesparse-dev');
    const apt = { env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } };
    if ((await run('apt-get', ['install', '-y', '-q', 'libsuitesparse-dev'], apt)) !== 0 ||
        (await run(join(env, 'bin', 'pip'), ['install', '-q', 'scikit-sparse==0.4.16'])) !== 0) {
      log('scikit-sparse did not install: the CHOLMOD rows are left out');
    }
  }
  // CHOLMOD's supernodal factorisation is BLAS-bound: with Debian's reference BLAS (what
  // libsuitesparse-dev pulls in) it factors ~3× slower than with OpenBLAS (131k-vertex torus,
  // t = 100 h²: 1.57 s against 0.54 s), which is not how anyone runs it. OpenBLAS takes over
  // libblas.so.3 through Debian's alternatives; the runs use one thread (OPENBLAS_NUM_THREADS=1).
  if (!existsSync('/usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3')) {
    log('installing OpenBLAS (libopenblas0-pthread) for CHOLMOD');
    const apt = { env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } };
    if ((await run('apt-get', ['install', '-y', '-q', 'libopenblas0-pthread'], apt)) !== 0) {
      log('OpenBLAS did not install: CHOLMOD runs on the reference BLAS (≈ 3× slower factorisations)');
    }
  }
  return py;
}

/** The bytes rows: the optimised static build, then what each page of it fetches. */
async function printBytes() {
  log('bytes: the optimised static build (npm run build), then the built site in headless Chromium');
  await buildSite({ optimize: true });
  console.log(await bytesReport());
}

await bootstrap();
if (onlyBytes) {
  await printBytes();
  process.exit(0);
}
await buildWasm({ only: 'decflow-wasm' });
if (conformal) {
  log('decflow-native (cargo build --release -p decflow-cli)');
  const bin = nativeBinary();
  process.exit(await run(process.execPath, [join(ROOT, 'bench', 'conformal-steps.mjs'), '--native', bin, ...passthrough], { cwd: ROOT }));
}
if (io) {
  const py = references ? ['--references', process.env.DECFLOW_REF_PYTHON ?? (await referenceEnv())] : [];
  const code = await run(process.execPath, [join(ROOT, 'bench', 'obj-io.mjs'), ...passthrough, ...py], { cwd: ROOT });
  if (code !== 0 || process.argv.includes('--no-browser')) process.exit(code);
  // the browser row: the same file opened in the optimised static build (bench/obj-drop.mjs)
  await buildSite({ optimize: true });
  const drop = parse(await collect(process.execPath, [join(ROOT, 'bench', 'obj-drop.mjs'), join(ROOT, '.cache', 'torus-1m-6.obj'), ...passthrough], { cwd: ROOT }));
  console.log('\nbrowser, headless Chromium (bench/obj-drop.mjs), target first frame ≤ 2000 ms:');
  for (const r of drop) console.log(`| ${r.name} | ${r.median_ms.toFixed(0)} ms | runs ${r.runs.join(', ')} |`);
  process.exit(0);
}
log('native cases (cargo run --release -p decflow-bench)');
const native = parse(await collect('cargo', ['run', '--quiet', '--release', '-p', 'decflow-bench', '--', ...passthrough], { cwd: RUST }));
log('wasm cases (node bench/wasm-runner.mjs)');
const wasm = parse(await collect(process.execPath, [join(ROOT, 'bench', 'wasm-runner.mjs'), ...passthrough], { cwd: ROOT }));

// Reference figures (docs/solvers.md#solver-measurements; measured on this kind of machine, native,
// one thread): CHOLMOD via scikit-sparse (analyse / factor / solve) plus libigl's cotmatrix +
// massmatrix assembly, and the Jacobi-PCG prototype. A step with a reused symbolic analysis costs
// assembly + factor + solve; a first step adds the analysis.
const REFERENCES = {
  'mcf cotan step 10k V t=100h² (direct, symbolic reused)': ['CHOLMOD+igl', 14 + 32 + 4],
  'mcf cotan step 41k V t=100h² (direct, symbolic reused)': ['CHOLMOD+igl', 55 + 136 + 16],
  'mcf cotan step 164k V t=100h² (direct, symbolic reused)': ['CHOLMOD+igl', 226 + 721 + 70],
  'mcf cotan first step 10k V t=100h² (set-up + analyse + factor)': ['CHOLMOD+igl', 14 + 8 + 32 + 4],
  'mcf cotan first step 41k V t=100h² (set-up + analyse + factor)': ['CHOLMOD+igl', 55 + 29 + 136 + 16],
  'mcf cotan first step 164k V t=100h² (set-up + analyse + factor)': ['CHOLMOD+igl', 226 + 140 + 721 + 70],
  'mcf cotan step 10k V t=h² (auto: pcg)': ['CHOLMOD+igl', 14 + 32 + 4],
  'mcf cotan step 41k V t=h² (auto: pcg)': ['CHOLMOD+igl', 55 + 136 + 16],
  'mcf cotan step 164k V t=h² (auto: pcg)': ['CHOLMOD+igl', 226 + 721 + 70],
};

const fmt = (ms) => (ms === undefined ? '—' : ms < 1 ? `${(ms * 1000).toFixed(1)} µs` : `${ms.toFixed(2)} ms`);
const rows = native.map((n) => {
  const w = wasm.find((x) => x.name === n.name);
  const ref = REFERENCES[n.name];
  return [n.name, fmt(n.median_ms), fmt(w?.median_ms), w ? (w.median_ms / n.median_ms).toFixed(2) : '—',
    ref ? `${ref[0]} ${fmt(ref[1])}` : '', ref && w ? (w.median_ms / ref[1]).toFixed(2) : '', String(n.reps)];
});
const head = ['case', 'native median', 'wasm median', 'wasm/native', 'reference (docs/solvers.md)', 'wasm/ref', 'reps'];
const widths = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
const line = (r) => '| ' + r.map((c, i) => c.padEnd(widths[i])).join(' | ') + ' |';
console.log(`\nmachine: ${cpus()[0]?.model ?? 'unknown cpu'} × ${cpus().length}, ${(totalmem() / 2 ** 30).toFixed(0)} GiB, node ${process.version}`);
console.log(line(head));
console.log('|' + widths.map((w) => '-'.repeat(w + 2)).join('|') + '|');
for (const r of rows) console.log(line(r));
// Phase breakdowns (median ms per phase) for the cases that mark phases.
for (const n of native.filter((x) => x.phases_ms && Object.keys(x.phases_ms).length)) {
  const w = wasm.find((x) => x.name === n.name);
  console.log(`\nphases of "${n.name}" (median ms): ` + Object.keys(n.phases_ms)
    .map((k) => `${k} ${n.phases_ms[k].toFixed(1)} / ${w?.phases_ms?.[k]?.toFixed(1) ?? '—'}`).join(', ') + '  (native / wasm)');
}
// Peak resident memory of the native-only rows (the whole process, set-up included).
for (const n of native.filter((x) => x.peak_rss_mb !== undefined)) {
  console.log(`\npeak resident memory of "${n.name}": ${n.peak_rss_mb} MB (native process, set-up included)`);
}
// `--references` with the native-only direct rows: CHOLMOD (scikit-sparse) + libigl on the same torus
// and t (bench/references.py --torus NU NV, its first step: assembly, analysis, factor, solve), after
// decflow's rows, one process at a time (each needs gigabytes).
const bigDirect = native.filter((x) => x.peak_rss_mb !== undefined && /\(direct\)/.test(x.name));
if (references && bigDirect.length) {
  const py = process.env.DECFLOW_REF_PYTHON ?? (await referenceEnv());
  const s = (ms) => `${(ms / 1000).toFixed(1)} s`;
  console.log('\nbeyond wasm32: decflow-native against CHOLMOD + igl on the same system (M + tL, t = 100 h², first step):');
  console.log('| torus | decflow first step | decflow step, analysis reused | decflow peak | CHOLMOD first step (assemble / analyse / factor / solve) | CHOLMOD step, analysis reused | CHOLMOD peak | first-step ratio |');
  console.log('|---|---|---|---|---|---|---|---|');
  for (const n of bigDirect) {
    const [, nu, nv] = /(\d+)×(\d+)/.exec(n.name);
    const out = await collect(py, [join(ROOT, 'bench', 'references.py'), '--torus', nu, nv, '--ratio', '100'], { cwd: ROOT, env: ONE_THREAD }).catch((e) => `{"error": "${e.message}"}`);
    const r = parse(out)[0] ?? {};
    if (r.error || r.step_s === undefined) {
      console.log(`| ${nu}×${nv} | ${s(n.first_ms)} | ${s(n.median_ms)} | ${n.peak_rss_mb} MB | did not run: ${r.error ?? 'no output'} | | | |`);
      continue;
    }
    const ms = (x) => x * 1000;
    console.log(`| ${nu}×${nv} (${r.vertices} V) | ${s(n.first_ms)} | ${s(n.median_ms)} | ${n.peak_rss_mb} MB | ${s(ms(r.step_s))} (${r.assemble_s.toFixed(1)} / ${r.analyse_s.toFixed(1)} / ${r.factor_s.toFixed(1)} / ${r.solve_s.toFixed(1)}) | ${s(ms(r.assemble_s + r.factor_s + r.solve_s))} | ${r.peak_mb.toFixed(0)} MB | ${(n.first_ms / ms(r.step_s)).toFixed(2)} |`);
  }
}
// `--references`: one MCF step of libigl + scipy (and CHOLMOD via scikit-sparse when installed) on
// the same meshes, run now, in this process's machine, beside decflow's rows.
if (references && native.some((x) => x.name.startsWith('mcf'))) {
  const dir = join(ROOT, '.cache', 'bench-meshes');
  await collect(process.execPath, [join(ROOT, 'bench', 'export-meshes.mjs'), dir], { cwd: ROOT });
  const py = process.env.DECFLOW_REF_PYTHON ?? (await referenceEnv());
  log(`reference runs (${py} bench/references.py)`);
  const refs = parse(await collect(py, [join(ROOT, 'bench', 'references.py'), dir, '--reps', '5'], { cwd: ROOT, env: ONE_THREAD }));
  const size = { '10k': '10k', '41k': '41k', '164k': '164k' };
  const ours = (mesh, ratio) => {
    const name = ratio === 1 ? `mcf cotan step ${size[mesh]} V t=h² (auto: pcg)` : `mcf cotan step ${size[mesh]} V t=100h² (direct, symbolic reused)`;
    return [native.find((x) => x.name === name), wasm.find((x) => x.name === name)];
  };
  const rh = ['mesh', 't', 'reference', 'reference median', 'decflow native', 'decflow wasm', 'wasm/reference', 'native/reference'];
  const rr = refs.map((r) => {
    const [n, w] = ours(r.mesh, r.t_over_h2);
    return [r.mesh, `${r.t_over_h2}h²`, r.solver, fmt(r.median_ms), fmt(n?.median_ms), fmt(w?.median_ms),
      w ? (w.median_ms / r.median_ms).toFixed(2) : '—', n ? (n.median_ms / r.median_ms).toFixed(2) : '—'];
  });
  const rw = rh.map((h, i) => Math.max(h.length, ...rr.map((r) => r[i].length)));
  const rl = (r) => '| ' + r.map((c, i) => c.padEnd(rw[i])).join(' | ') + ' |';
  console.log('\nreference implicit MCF step (same meshes, this run):');
  console.log(rl(rh));
  console.log('|' + rw.map((w) => '-'.repeat(w + 2)).join('|') + '|');
  for (const r of rr) console.log(rl(r));
}
if (bytes) await printBytes();
const checks = native.filter((n) => { const w = wasm.find((x) => x.name === n.name); return w && Math.abs(w.checksum - n.checksum) > 1e-9 * (1 + Math.abs(n.checksum)); });
if (checks.length) {
  console.error(`checksum mismatch between native and wasm: ${checks.map((c) => c.name).join(', ')}`);
  process.exit(1);
}
