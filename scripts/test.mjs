// `npm test`: every suite — Rust (cargo test), TS unit (vitest), e2e (Playwright in Debian's
// Chromium) — after installing what is missing and building. Ends with one line
// `N passed, N failed` summed over all suites, and exits non-zero on any failure.
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { bootstrap } from './bootstrap.mjs';
import { buildSite } from './build.mjs';
import { ROOT, RUST, log } from './lib.mjs';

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
    '--exclude', 'decflow-render', '--color', 'never'], { cwd: RUST });
  let passed = 0, failed = 0;
  for (const m of out.matchAll(/test result: \w+\. (\d+) passed; (\d+) failed/g)) {
    passed += Number(m[1]);
    failed += Number(m[2]);
  }
  if (code !== 0 && failed === 0) failed = 1; // a build failure counts as a failure
  return { name: 'rust', passed, failed };
}

async function unitSuite() {
  const report = join(ROOT, 'test-results', 'unit.json');
  rmSync(report, { force: true });
  const { code } = await runTee(join(ROOT, 'node_modules', '.bin', 'vitest'),
    ['run', '--reporter=default', '--reporter=json', `--outputFile.json=${report}`]);
  let passed = 0, failed = 0;
  if (existsSync(report)) {
    const j = JSON.parse(readFileSync(report, 'utf8'));
    passed = j.numPassedTests;
    failed = j.numFailedTests + (j.numRuntimeErrorTests ?? 0);
  }
  if (code !== 0 && failed === 0) failed = 1;
  return { name: 'unit', passed, failed };
}

async function e2eSuite() {
  const report = join(ROOT, 'test-results', 'e2e.json');
  rmSync(report, { force: true });
  const { code } = await runTee(join(ROOT, 'node_modules', '.bin', 'playwright'), ['test']);
  let passed = 0, failed = 0, skipped = 0;
  if (existsSync(report)) {
    const s = JSON.parse(readFileSync(report, 'utf8')).stats;
    passed = s.expected + (s.flaky ?? 0);
    failed = s.unexpected;
    skipped = s.skipped;
  }
  if (code !== 0 && failed === 0) failed = 1;
  return { name: 'e2e', passed, failed, skipped };
}

const t0 = Date.now();
try {
  await bootstrap({ browser: want('e2e') });
  mkdirSync(join(ROOT, 'test-results'), { recursive: true });
  // The unit and e2e suites drive the real WASM build and the built site.
  if (want('unit') || want('e2e')) await buildSite({ optimize: false });
} catch (e) {
  log(`set-up failed: ${e.message}`);
  console.log('0 passed, 1 failed');
  process.exit(1);
}
if (want('rust')) results.push(await rustSuite());
if (want('unit')) results.push(await unitSuite());
if (want('e2e')) results.push(await e2eSuite());

const passed = results.reduce((a, r) => a + r.passed, 0);
const failed = results.reduce((a, r) => a + r.failed, 0);
console.log('');
for (const r of results) console.log(`${r.name}: ${r.passed} passed, ${r.failed} failed${r.skipped ? `, ${r.skipped} skipped` : ''}`);
log(`all suites in ${((Date.now() - t0) / 1000).toFixed(0)} s`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed > 0 || results.length === 0 ? 1 : 0);
