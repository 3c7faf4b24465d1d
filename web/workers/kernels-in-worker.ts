// The Surfaces lab's kernels in a worker (the flow workers, the OBJ reader): the Surfaces module
// (web/wasm/surface-kernels.ts, docs/building.md#build-surfaces), instantiated from the page's
// compiled module when the first message brings one, else fetched and compiled here. Once per worker.
import init from '../pkg/surfaces/decflow_surfaces.js';
import wasmUrl from '../pkg/surfaces/decflow_surfaces_bg.wasm?url';
import { initWasm, initWasmModule } from '../wasm/load';

let ready: Promise<void> | undefined;

/** Resolves when the kernels can be called. @throws LoadError when they do not load. */
export function startKernels(module?: WebAssembly.Module): Promise<void> {
  return (ready ??= module ? initWasmModule(init, module, 'the kernels wasm') : initWasm(init, wasmUrl, 'the kernels wasm'));
}
