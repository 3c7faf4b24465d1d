// Times the kernels' benchmark cases in WASM under Node: the same Rust code as the native runner,
// with performance.now() around each call. Prints one JSON line per case, like decflow-bench.
import { guard, loadKernels } from '../cli/wasm.mjs';

const args = process.argv.slice(2);
const value = (flag) => {
  const i = args.indexOf(flag);
  return i >= 0 ? args[i + 1] : undefined;
};
const reps = Math.max(1, Number(value('--reps') ?? 7));
const filter = value('--filter') ?? '';
const k = await loadKernels();
for (const name of k.benchCases().filter((n) => n.includes(filter))) {
  const c = guard(k, name, () => new k.BenchCase(name));
  const checksum = c.run(); // warm-up, not timed
  const times = [];
  const phases = {};
  for (let i = 0; i < reps; i++) {
    const t = performance.now();
    const r = JSON.parse(c.runMarked());
    times.push(performance.now() - t);
    for (const [k, v] of Object.entries(r.phases_ms)) (phases[k] ??= []).push(v);
  }
  times.sort((a, b) => a - b);
  c.free();
  const phases_ms = Object.fromEntries(Object.entries(phases).map(([k, v]) => [k, v.sort((a, b) => a - b)[v.length >> 1]]));
  console.log(JSON.stringify({ name, reps, median_ms: times[reps >> 1], min_ms: times[0], checksum, phases_ms }));
}
