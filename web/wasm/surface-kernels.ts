// Loads the Surfaces lab's wasm once (docs/building.md#build-surfaces): rust/decflow-wasm-surfaces,
// the meshes, the OBJ reader, the generated examples, the surface flows and the race of the kernels,
// without the DEC lab, the operator tables and the simplicial complexes of the full kernels
// (./kernels). Same facade code as there (rust/decflow-wasm-mesh), so the same calls give the same
// meshes and flows in either module. The page fetches and compiles it once and hands the compiled
// module to each worker of the lab (the flow workers, the OBJ reader), which instantiates it without
// fetching or compiling (./load#sharedWasm).
import init, * as s from '../pkg/surfaces/decflow_surfaces.js';
import wasmUrl from '../pkg/surfaces/decflow_surfaces_bg.wasm?url';
import { guardWith } from './guard';
import { sharedWasm } from './load';

/** What the Surfaces lab and <decflow-surface> call; the full kernels module has the same members. */
export type SurfaceKernels = typeof s;
export type { Mesh, MeshData } from '../pkg/surfaces/decflow_surfaces.js';

const shared = sharedWasm(init, wasmUrl, 'the kernels wasm', s);

/** The compiled module once surfaceKernelsModule (or loadSurfaceKernels) has resolved, for a
 *  worker's first message; undefined before (the worker then fetches and compiles its own). */
export const compiledSurfaceKernels = shared.compiled;

/** The Surfaces module instantiated in this thread. A failure names the wasm's URL (./load) and is
 *  not kept: the next call tries again. */
export const loadSurfaceKernels: () => Promise<SurfaceKernels> = shared.load;

/** Run a call into the Surfaces module; a trap (Rust panic) becomes an Error carrying the panic message (./guard). */
export function guard<T>(what: string, f: () => T): T {
  return guardWith(s, what, f);
}
