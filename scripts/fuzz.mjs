// `node scripts/fuzz.mjs [--runs N] [--seconds S] [target ...]`: coverage-guided fuzzing with
// cargo-fuzz (libFuzzer) of the OBJ reader, the complex builder and the flows' entry points
// (rust/fuzz/fuzz_targets). Installs cargo-fuzz if missing; runs on stable Rust through
// RUSTC_BOOTSTRAP=1 with the sanitizer off (-s none). Prints executed inputs per target.
// Crashes land in rust/fuzz/artifacts/<target>/; turn each into a unit test (see docs/fuzzing.md).
import { spawn } from 'node:child_process';
import { join } from 'node:path';
import { RUST, capture, log, must } from './lib.mjs';

const args = process.argv.slice(2);
const value = (f, d) => (args.includes(f) ? args[args.indexOf(f) + 1] : d);
const runs = Number(value('--runs', '4000000'));
const seconds = Number(value('--seconds', '900'));
const named = args.filter((a, i) => !a.startsWith('--') && !['--runs', '--seconds'].includes(args[i - 1]));
const targets = named.length ? named : ['obj_reader', 'complex_builder', 'flows'];
const env = { ...process.env, RUSTC_BOOTSTRAP: '1' };
const dir = join(RUST, 'fuzz');

if (capture('cargo', ['fuzz', '--version']) === null) {
  log('installing cargo-fuzz');
  await must('cargo', ['install', 'cargo-fuzz']);
}
let total = 0;
const rows = [];
for (const t of targets) {
  const out = await new Promise((ok) => {
    const child = spawn('cargo', ['fuzz', 'run', t, '-s', 'none', '-O', '--', `-runs=${runs}`, `-max_total_time=${seconds}`, '-max_len=4096', '-print_final_stats=1'],
      { cwd: dir, env, stdio: ['ignore', 'inherit', 'pipe'] });
    let err = '';
    child.stderr.on('data', (d) => {
      err += d;
      if (err.length > 1 << 20) err = err.slice(-(1 << 19));
    });
    child.on('exit', (code) => ok({ code, err }));
  });
  const m = out.err.match(/stat::number_of_executed_units:\s*(\d+)/) ?? out.err.match(/Done (\d+) runs/);
  const n = m ? Number(m[1]) : 0;
  total += n;
  const crashed = out.code !== 0;
  rows.push(`${t}: ${n} inputs, ${crashed ? `FAILED (exit ${out.code}; see rust/fuzz/artifacts/${t})` : 'no crash'}`);
  if (crashed) process.stderr.write(out.err.slice(-4000));
}
for (const r of rows) console.log(r);
console.log(`total: ${total} inputs executed`);
