// Loads the kernels wasm (the same --target web build the page uses) synchronously under Node,
// and turns Rust panics into Errors carrying the panic message.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { setFlagsFromString } from 'node:v8';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const PKG = join(dirname(fileURLToPath(import.meta.url)), '..', 'web', 'pkg', 'kernels');

export class CliError extends Error {
  /** @param {string} message @param {number} [code] */
  constructor(message, code = 1) {
    super(message);
    this.code = code;
  }
}

/** Input files from this size on make the kernels compile optimised up front (`eagerCompile`). */
export const EAGER_COMPILE_BYTES = 32 * 2 ** 20;

/**
 * Whether `args` name an input file of at least `EAGER_COMPILE_BYTES`. V8 first runs wasm in its
 * baseline compiler and optimises a function only after it has run a while — but a call already
 * running stays baseline code, and a big file's few long calls (parse, topology, diagnostics) run
 * start to end in it. Compiling the whole module optimised up front costs ≈ 0.5 s here, so it pays
 * only for big inputs: `decflow info` on the 76 MB torus 1.82 s → 1.39–1.64 s
 * (docs/building.md#build-obj-speed). Pure: sizes only.
 * @param {string[]} args
 */
export function eagerCompile(args) {
  return args.some((a) => !a.startsWith('-') && (statSync(a, { throwIfNoEntry: false })?.size ?? 0) >= EAGER_COMPILE_BYTES);
}

let eager = false;

/** Compile the kernels optimised up front when they load (the command's input is big: `eagerCompile`). */
export function compileEagerly() {
  eager = true;
}

/** The kernels' WASM memory once `loadKernels` has run (cli/io.mjs reads OBJ files straight into it). */
let memory;

/** @returns {WebAssembly.Memory | undefined} */
export function kernelMemory() {
  return memory;
}

/** @returns {Promise<typeof import('../web/pkg/kernels/decflow_wasm.js')>} */
export async function loadKernels() {
  const wasm = join(PKG, 'decflow_wasm_bg.wasm');
  if (!existsSync(wasm)) {
    throw new CliError('the WASM build is missing: run `npm run build:wasm` (or `npm start`) first', 2);
  }
  const k = await import(join(PKG, 'decflow_wasm.js'));
  if (eager) setFlagsFromString('--no-liftoff'); // before the module is compiled (`eagerCompile`)
  memory = k.initSync({ module: readFileSync(wasm) }).memory;
  return k;
}

/** Run a kernel call; a trap (Rust panic) becomes an Error carrying the panic message. */
export function guard(k, what, f) {
  try {
    return f();
  } catch (e) {
    if (e instanceof WebAssembly.RuntimeError) {
      throw new CliError(`${what} failed inside the kernels: ${k.takeLastPanic() ?? e.message}`);
    }
    throw e;
  }
}
