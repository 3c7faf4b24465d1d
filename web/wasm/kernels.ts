// Loads the kernels wasm once (shared by every lab) and turns Rust panics into JS Errors with the
// panic message, so no bare "unreachable executed" ever reaches the page. The wasm is fetched and
// compiled once per page: the page instantiates the compiled module and hands the same module to
// each flow worker (kernelsModule), which instantiates it without fetching or compiling.
import init, * as k from '../pkg/kernels/decflow_wasm.js';
import wasmUrl from '../pkg/kernels/decflow_wasm_bg.wasm?url';
import { guardWith } from './guard';
import { compileWasm, initWasmModule } from './load';
import type { ErrorCodeName } from '../generated/choices';

export type Kernels = typeof k;
export type { DecComplex, Mesh, MeshData } from '../pkg/kernels/decflow_wasm.js';
let compiling: Promise<WebAssembly.Module> | undefined;
let loading: Promise<Kernels> | undefined;

let compiled: WebAssembly.Module | undefined;

/** The kernels wasm, compiled once (a failure is not kept: the next call tries again). */
export function kernelsModule(): Promise<WebAssembly.Module> {
  compiling ??= compileWasm(wasmUrl, 'the kernels wasm').then(
    (m) => (compiled = m),
    (e) => {
      compiling = undefined;
      throw e;
    },
  );
  return compiling;
}

/** The compiled kernels module once kernelsModule (or loadKernels) has resolved, for a worker's
 *  first message; undefined before (the worker then fetches and compiles its own). */
export function compiledKernels(): WebAssembly.Module | undefined {
  return compiled;
}

export function loadKernels(): Promise<Kernels> {
  // A failure names the wasm's URL (./load) and is not kept: the next call tries again.
  loading ??= kernelsModule()
    .then((m) => initWasmModule(init, m, 'the kernels wasm'))
    .then(
      () => k,
      (e) => {
        loading = undefined;
        throw e;
      },
    );
  return loading;
}

/** An error thrown by the kernels: its stable `code` and whether halving the step is the fix. */
export interface KernelError extends Error {
  code: ErrorCodeName;
  retrySmallerStep: boolean;
}

export function isKernelError(e: unknown): e is KernelError {
  return e instanceof Error && typeof (e as Partial<KernelError>).code === 'string';
}

/** Run a kernel call; a trap (Rust panic) becomes an Error carrying the panic message (./guard). */
export function guard<T>(what: string, f: () => T): T {
  return guardWith(k, what, f);
}
