// A flow worker: owns one SurfaceFlow (kernels wasm) so stepping never blocks the page. Steps are
// streamed back one by one (positions as transferable Float32Arrays). Cancelling = the page
// terminates this worker and starts a fresh one from the last state it received.
import init, { SurfaceFlow, takeLastPanic } from '../pkg/kernels/decflow_wasm.js';
import wasmUrl from '../pkg/kernels/decflow_wasm_bg.wasm?url';
import type { ColorField, FlowReport, FromWorker, ToWorker } from './surface-flow-protocol';

const ready = init({ module_or_path: wasmUrl });
let flow: SurfaceFlow | undefined;
let h2 = 1;
/** The operator's time unit: h² for cotan and scale-dependent umbrella, 1 for the umbrella. */
let unit = 1;
const post = (m: FromWorker, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

function message(e: unknown): string {
  if (e instanceof WebAssembly.RuntimeError) return `the kernels failed: ${takeLastPanic() ?? e.message}`;
  return e instanceof Error ? e.message : String(e);
}

function field(kind: ColorField): Float32Array | undefined {
  if (!flow || kind === 'none') return undefined;
  return new Float32Array(kind === 'mean-curvature' ? flow.meanCurvature() : flow.displacement());
}

self.onmessage = async (ev: MessageEvent<ToWorker>) => {
  await ready;
  const m = ev.data;
  try {
    if (m.type === 'init') {
      flow?.free();
      const o = m.options;
      flow = new SurfaceFlow(m.positions, m.faces, o.laplacian, o.fixedLaplacian, o.normalize, o.fixBoundary, o.solver);
      h2 = flow.h2();
      unit = flow.timeUnit();
      post({ type: 'ready', report: { ...(JSON.parse(flow.state()) as FlowReport), h2 } });
    } else if (m.type === 'run') {
      if (!flow) throw new Error('no mesh loaded');
      for (let i = 0; i < m.steps; i++) {
        const t0 = performance.now();
        let report: FlowReport;
        try {
          report = JSON.parse(flow.step(m.tOverH2 * unit)) as FlowReport;
        } catch (e) {
          post({ type: 'error', message: message(e), step: i });
          return;
        }
        report.seconds = (performance.now() - t0) / 1000;
        const positions = flow.positions();
        const f = field(m.colorMap);
        post({ type: 'step', report, positions, field: f }, f ? [positions.buffer, f.buffer] : [positions.buffer]);
        await new Promise((r) => setTimeout(r, 0));
      }
      post({ type: 'done', steps: m.steps });
    }
  } catch (e) {
    post({ type: 'error', message: message(e), step: 0 });
  }
};
