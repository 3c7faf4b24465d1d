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
  for (let i = 0; i < reps; i++) {
    const t = performance.now();
    c.run();
    times.push(performance.now() - t);
  }
  times.sort((a, b) => a - b);
  c.free();
  console.log(JSON.stringify({ name, reps, median_ms: times[reps >> 1], min_ms: times[0], checksum }));
}
