// The automatic choice between WASM and the native build (docs/huge-meshes.md#huge-native): before
// a command that factors a matrix (mcf, conformal, hodge, poisson) loads its OBJ mesh into WASM, the
// vertices are counted in the file and cli/memory.mjs estimates the peak memory. Past WASM's 4 GB
// the native build (rust/decflow-cli) runs instead with the same arguments when it is built, and
// otherwise the message says how to build it and the command goes on in WASM.
// `decflow --wasm <command> …` skips the check; DECFLOW_WASM_LIMIT_BYTES lowers the limit (tests).
import { readFileSync, statSync } from 'node:fs';
import { parseArgs } from './args.mjs';
import { MAX_INPUT_BYTES } from './io.mjs';
import { choose, factors, gigabytes, minObjBytes, smallestTooLarge, wasmBytes, WASM_LIMIT_BYTES } from './memory.mjs';
import { builtBinary, runBinary } from './native.mjs';

/** The commands that factor a matrix, each with what it factors. */
export const FACTORING = new Set(
  Object.keys({
    mcf: 'the system (M + tL) of a direct step',
    conformal: 'E(ρ) and the cotan Poisson system',
    hodge: 'the Hodge Laplacians of 0- and 2-forms',
    poisson: 'the cotan Laplacian',
  }),
);

/** Vertex lines (`v x y z`) in OBJ bytes. */
export function countVertices(buf) {
  const isSpace = (c) => c === 0x20 || c === 0x09;
  let n = buf.length > 1 && buf[0] === 0x76 && isSpace(buf[1]) ? 1 : 0;
  for (let i = buf.indexOf('\nv'); i >= 0; i = buf.indexOf('\nv', i + 2)) if (isSpace(buf[i + 2])) n++;
  return n;
}

/** Mean squared edge length of the parsed triangles (each side once per face: on a closed mesh the
 * mean over the edges, which count twice). */
function meanSquaredEdge(positions, faces) {
  let sum = 0;
  for (let f = 0; f < faces.length; f += 3) {
    for (let s = 0; s < 3; s++) {
      const a = 3 * faces[f + s], b = 3 * faces[f + ((s + 1) % 3)];
      sum += (positions[a] - positions[b]) ** 2 + (positions[a + 1] - positions[b + 1]) ** 2 + (positions[a + 2] - positions[b + 2]) ** 2;
    }
  }
  return faces.length ? sum / faces.length : NaN;
}

/** MCF's step in units of its Laplacian's time unit (h² or 1), from the OBJ bytes. */
async function stepRatio(bytes, flags) {
  const { loadKernels } = await import('./wasm.mjs');
  const { defaultOf, meta, pick } = await import('./choices.mjs');
  const k = await loadKernels();
  const laplacian = flags.laplacian === undefined ? defaultOf(k, 'laplacian') : pick(k, 'laplacian', 'laplacian', String(flags.laplacian));
  const t = Number(flags.step);
  if (meta(k, 'laplacian', laplacian, 'time_unit') === 'dimensionless') return t;
  const parsed = k.parseObj(bytes);
  const h2 = meanSquaredEdge(parsed.positions, parsed.faces);
  parsed.free();
  return t / h2;
}

/**
 * Runs the native build instead when `cmd argv…` would not fit in WASM: its exit code, or
 * undefined to go on in WASM (small enough, not an OBJ, options the command itself will refuse).
 * @param {string} cmd @param {string[]} argv @param {{ARGS: {values?: string[], switches?: string[]}}} mod
 */
export async function autoNative(cmd, argv, mod, { stderr = (s) => process.stderr.write(s) } = {}) {
  if (!FACTORING.has(cmd) || !mod.ARGS) return undefined;
  let flags, positional;
  try {
    ({ flags, positional } = parseArgs(argv, mod.ARGS));
  } catch {
    return undefined; // the command reports it
  }
  const path = positional[0];
  if (flags.help || !/\.obj$/i.test(path ?? '')) return undefined;
  const limit = Number(process.env.DECFLOW_WASM_LIMIT_BYTES) || WASM_LIMIT_BYTES;
  const eigen = ['krylov', 'direct'].includes(String(flags.eigen)) ? 'krylov' : undefined;
  const o = { command: cmd, solver: cmd === 'mcf' ? String(flags.solver ?? 'auto') : undefined, eigen };
  if (!factors({ ...o, stepRatio: Infinity })) return undefined; // mcf --solver cg
  let size;
  try {
    size = statSync(path).size;
  } catch {
    return undefined;
  }
  if (size > MAX_INPUT_BYTES || size < minObjBytes(smallestTooLarge({ ...o, stepRatio: Infinity }, limit))) return undefined;
  const bytes = readFileSync(path);
  const vertices = countVertices(bytes);
  const est = { ...o, vertices, stepRatio: Infinity };
  if (!(wasmBytes(est) > limit)) return undefined;
  if (cmd === 'mcf' && o.solver === 'auto') {
    try {
      est.stepRatio = await stepRatio(bytes, flags);
    } catch {
      return undefined;
    }
  }
  if (!factors(est)) return undefined; // PCG: the mesh itself fits (the OBJ reader's limits)
  const need = wasmBytes(est);
  const bin = builtBinary();
  const choice = choose({ bytes: need, nativeBuilt: bin !== undefined, limit });
  if (choice === 'wasm') return undefined;
  const head = `decflow: ${cmd} on ${vertices.toLocaleString('en')} vertices needs ${gigabytes(need)}, more than WASM's ${limit === WASM_LIMIT_BYTES ? '4 GB' : gigabytes(limit).slice(1)}`;
  if (choice === 'advise') {
    stderr(`${head}: build the native CLI (\`cargo build --release -p decflow-cli\` in rust/, or run \`npx decflow --native ${cmd} …\` once) and it runs instead; trying WASM\n`);
    return undefined;
  }
  stderr(`${head}: running the native build\n`);
  return runBinary(bin, [cmd, ...argv]);
}
