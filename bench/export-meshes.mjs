// Writes the benchmark spheres (levels 5–7: 10k, 41k, 164k vertices) as OBJ into a folder, so the
// reference tools (bench/references.py) time exactly the meshes decflow's benchmark uses.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { writeObj } from '../cli/io.mjs';
import { loadKernels } from '../cli/wasm.mjs';

const dir = process.argv[2];
mkdirSync(dir, { recursive: true });
const k = await loadKernels();
for (const level of [5, 6, 7]) {
  const m = k.benchmarkSphere(level);
  writeObj(k, join(dir, `bench-sphere-${level}.obj`), m.positions, m.faces);
  m.free();
}
