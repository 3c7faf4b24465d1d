// `npm test`: every suite — Rust (cargo test), TS unit (vitest), e2e (Playwright in Debian's
// Chromium) — after installing what is missing and building. Ends with one line per suite and one
// line `N passed, N failed, N skipped` summed over all suites, and exits non-zero on any failure.
// Skipped counts every test that did not run by design: cargo's ignored tests (those that need
// ../shared when it is absent, and the slow stress and timing runs that are #[ignore]d on purpose;
// the rust line says how many of each), vitest's skipped and todo tests, Playwright's skipped and
// fixme tests. A test file that fails to load, or a suite that fails to build, counts as failed.
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { bootstrap } from './bootstrap.mjs';
import { buildSite } from './build.mjs';
import { ROOT, RUST, log } from './lib.mjs';
import { cargoCounts, playwrightCounts, summaryLine, vitestCounts } from './test-counts.mjs';

const only = process.argv.slice(2).filter((a) => !a.startsWith('-')); // e.g. `npm test -- rust unit`
const want = (s) => only.length === 0 || only.includes(s);
const results = [];

/** Run, stream output through, and keep a copy of stdout for parsing. */
function runTee(cmd, args, opts = {}) {
  return new Promise((ok) => {
    const child = spawn(cmd, args, { cwd: ROOT, stdio: ['ignore', 'pipe', 'inherit'], ...opts });
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      process.stdout.write(d);
    });
    child.on('error', (e) => ok({ code: 127, out: `${out}\n${e.message}` }));
    child.on('exit', (code) => ok({ code: code ?? 1, out }));
  });
}

async function rustSuite() {
  const { code, out } = await runTee('cargo', ['test', '--release', '--no-fail-fast', '--workspace', '--exclude', 'decflow-wasm',
    '--exclude', 'decflow-wasm-base', '--exclude', 'decflow-wasm-curves', '--exclude', 'decflow-wasm-mesh', '--exclude', 'decflow-wasm-surfaces',
    '--exclude', 'decflow-render', '--color', 'never'], { cwd: RUST });
  return { name: 'rust', ...cargoCounts(code, out) };
}

async function unitSuite() {
  const report = join(ROOT, 'test-results', 'unit.json');
  rmSync(report, { force: true });
  const { code } = await runTee(join(ROOT, 'node_modules', '.bin', 'vitest'),
    ['run', '--reporter=default', '--reporter=json', `--outputFile.json=${report}`]);
  const j = existsSync(report) ? JSON.parse(readFileSync(report, 'utf8')) : null;
  return { name: 'unit', ...vitestCounts(code, j, ROOT) };
}

async function e2eSuite() {
  const report = join(ROOT, 'test-results', 'e2e.json');
  rmSync(report, { force: true });
  const { code } = await runTee(join(ROOT, 'node_modules', '.bin', 'playwright'), ['test']);
  const j = existsSync(report) ? JSON.parse(readFileSync(report, 'utf8')) : null;
  return { name: 'e2e', ...playwrightCounts(code, j) };
}

const t0 = Date.now();
try {
  await bootstrap({ browser: want('e2e') });
  mkdirSync(join(ROOT, 'test-results'), { recursive: true });
  // The unit and e2e suites drive the real WASM build and the built site.
  if (want('unit') || want('e2e')) await buildSite({ optimize: false });
} catch (e) {
  log(`set-up failed: ${e.message}`);
  console.log('0 passed, 1 failed, 0 skipped');
  process.exit(1);
}
if (want('rust')) results.push(await rustSuite());
if (want('unit')) results.push(await unitSuite());
if (want('e2e')) results.push(await e2eSuite());

const sum = (k) => results.reduce((a, r) => a + r[k], 0);
const total = { passed: sum('passed'), failed: sum('failed'), skipped: sum('skipped') };
console.log('');
for (const r of results) console.log(`${r.name}: ${summaryLine(r)}${r.note ? ` (${r.note})` : ''}`);
log(`all suites in ${((Date.now() - t0) / 1000).toFixed(0)} s`);
console.log(summaryLine(total));
process.exit(total.failed > 0 || results.length === 0 ? 1 : 0);
