// Loads the full kernels wasm once (the DEC lab, the library's API and course elements but
// <decflow-surface>) and turns Rust panics into JS Errors with the panic message, so no bare
// "unreachable executed" ever reaches the page. The wasm is fetched and compiled once per page
// (./load#sharedWasm). The Surfaces lab runs on its own smaller module (./surface-kernels,
// docs/building.md#build-surfaces), the Curves lab on the curves module (./curve-kernels).
import init, * as k from '../pkg/kernels/decflow_wasm.js';
import wasmUrl from '../pkg/kernels/decflow_wasm_bg.wasm?url';
import { guardWith } from './guard';
import { sharedWasm } from './load';
import type { ErrorCodeName } from '../generated/choices';

export type Kernels = typeof k;
export type { DecComplex, Mesh, MeshData } from '../pkg/kernels/decflow_wasm.js';
/** The kernels instantiated in this thread (fetched and compiled once). A failure names the
 *  wasm's URL (./load) and is not kept: the next call tries again. */
export const loadKernels: () => Promise<Kernels> = sharedWasm(init, wasmUrl, 'the kernels wasm', k).load;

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
