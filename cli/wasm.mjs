// Loads the kernels wasm (the same --target web build the page uses) synchronously under Node,
// and turns Rust panics into Errors carrying the panic message.
import { existsSync, readFileSync } from 'node:fs';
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

/** @returns {Promise<typeof import('../web/pkg/kernels/decflow_wasm.js')>} */
export async function loadKernels() {
  const wasm = join(PKG, 'decflow_wasm_bg.wasm');
  if (!existsSync(wasm)) {
    throw new CliError('the WASM build is missing: run `npm run build:wasm` (or `npm start`) first', 2);
  }
  const k = await import(join(PKG, 'decflow_wasm.js'));
  k.initSync({ module: readFileSync(wasm) });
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
