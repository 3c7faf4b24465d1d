// The kernels in a worker (the flow workers, the OBJ reader): instantiated from the page's compiled
// module when the first message brings one (web/wasm/kernels.ts#kernelsModule), else fetched and
// compiled here. Once per worker.
import init from '../pkg/kernels/decflow_wasm.js';
import wasmUrl from '../pkg/kernels/decflow_wasm_bg.wasm?url';
import { initWasm, initWasmModule } from '../wasm/load';

let ready: Promise<void> | undefined;

/** Resolves when the kernels can be called. @throws LoadError when they do not load. */
export function startKernels(module?: WebAssembly.Module): Promise<void> {
  return (ready ??= module ? initWasmModule(init, module, 'the kernels wasm') : initWasm(init, wasmUrl, 'the kernels wasm'));
}
