// Loads the Curves lab's wasm once (docs/building.md#build-curves): rust/decflow-wasm-curves, the
// curve flows, presets and sketch clean-up of the kernels and nothing of the meshes, surface flows
// or DEC lab — a fraction of the full kernels' bytes (./kernels). Same facade code as there
// (rust/decflow-wasm-base), so the same calls give the same curves in either module.
import init, * as c from '../pkg/curves/decflow_curves.js';
import wasmUrl from '../pkg/curves/decflow_curves_bg.wasm?url';
import { initWasm } from './load';

/** What the Curves lab calls; the full kernels module (./kernels) has the same members. */
export type CurveKernels = Pick<typeof c, 'CurveFlow' | 'curvePreset' | 'curveFromSketch' | 'takeLastPanic' | 'kernelsVersion'>;

let loading: Promise<CurveKernels> | undefined;

/** The curves module, fetched and instantiated once per page. @throws LoadError naming its URL
 *  (a failure is not kept: the next call tries again). */
export function loadCurveKernels(): Promise<CurveKernels> {
  loading ??= initWasm(init, wasmUrl, 'the curves wasm').then(
    () => c,
    (e) => {
      loading = undefined;
      throw e;
    },
  );
  return loading;
}
