// A flow worker: owns one SurfaceFlow (the kernels' facade over MCF or the conformal flow, picked by
// `options.flow`) so stepping never blocks the page. Steps are streamed back one by one (positions
// as transferable arrays). A run asked to be adaptive (the lab asks for the flows whose kernels'
// default is the adaptive step: the conformal flow) retries a refused step with the step halved
// and goes on at the smaller step.
// The kernels come as the page's compiled WebAssembly.Module in the first 'init' message.
// Cancelling = the page terminates this worker and starts a fresh one from the last state it received.
import * as wasm from '../pkg/surfaces/decflow_surfaces.js';
import { Mesh, SurfaceFlow, takeLastPanic } from '../pkg/surfaces/decflow_surfaces.js';
import type { ErrorCodeName } from '../generated/choices';
import { startKernels } from './kernels-in-worker';
import { race } from './race-loop';
import { raceReport, raceSummary, type RaceFlowClass, type RaceFlowLike } from './race-stepper';
import type { ColorField, FlowReport, FromWorker, RaceSummary, ToWorker } from './surface-flow-protocol';

let flow: SurfaceFlow | undefined;
let h2 = 1;
/** The race entry of the last init (the flow's name in a race summary). */
let raceEntry = '';
/** The faces of the last init (a race builds its own flow on them). */
let faces: Uint32Array = new Uint32Array(0);
/** The kernels' RaceFlow (its own largest stable step per flow), when this build has it. */
const RaceFlow = (wasm as unknown as { RaceFlow?: RaceFlowClass }).RaceFlow;
/** The race's flow while one runs (positions come from it). */
let racer: RaceFlowLike | undefined;
/** Adaptive runs: the step that worked last (it only ever shrinks; a new init resets it). */
let kept = Infinity;
const post = (m: FromWorker, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

function failure(e: unknown, step: number): FromWorker {
  if (e instanceof WebAssembly.RuntimeError) return { type: 'error', message: `the kernels failed: ${takeLastPanic() ?? e.message}`, step };
  const err = e as { message?: string; code?: ErrorCodeName; retrySmallerStep?: boolean };
  return { type: 'error', message: err?.message ?? String(e), step, code: err?.code, retrySmallerStep: err?.retrySmallerStep };
}

/** Per-vertex values for the colour map (a field the flow lacks falls back to mean curvature). */
function field(kind: ColorField): Float32Array | undefined {
  if (!flow || kind === 'none') return undefined;
  const f = flow.field(kind) ?? flow.field('mean-curvature');
  return f ? new Float32Array(f) : undefined;
}

/** Post one step's report and the positions (and the colour field) to the page. */
function sendStep(report: FlowReport, colorMap: ColorField): void {
  const positions = racer ? racer.positions() : flow!.positions();
  // the race's flow has no colour fields: its steps are drawn plain or textured
  const f = racer ? undefined : field(colorMap);
  post({ type: 'step', report, positions, field: f }, f ? [positions.buffer, f.buffer] : [positions.buffer]);
}

function stepOnce(m: { step: number; adaptive: boolean }): FlowReport {
  const f = flow!;
  const dt = m.step * f.timeUnit();
  if (!m.adaptive) return JSON.parse(f.step(dt)) as FlowReport;
  const r = JSON.parse(f.adaptiveStep(Math.min(dt, kept))) as FlowReport;
  kept = r.step_used ?? kept;
  return r;
}

self.onmessage = async (ev: MessageEvent<ToWorker>) => {
  const m = ev.data;
  try {
    await startKernels(m.type === 'init' ? m.module : undefined);
    if (m.type === 'init') {
      flow?.free();
      kept = Infinity;
      raceEntry = m.race ?? m.options.flow;
      faces = m.faces;
      racer?.free();
      racer = undefined;
      flow = new SurfaceFlow(m.positions, m.faces, JSON.stringify(m.options));
      const state = JSON.parse(flow.state()) as FlowReport;
      h2 = state.h2 ?? h2;
      post({ type: 'ready', report: { ...state, h2 } });
    } else if (m.type === 'run') {
      if (!flow) throw new Error('no mesh loaded');
      for (let i = 0; i < m.steps; i++) {
        const t0 = performance.now();
        let report: FlowReport;
        try {
          // after a race, Step goes on with the race's flow
          report = racer ? raceReport(racer.step()) : stepOnce(m);
        } catch (e) {
          post(failure(e, i));
          return;
        }
        report.seconds = (performance.now() - t0) / 1000;
        sendStep(report, m.colorMap);
        await new Promise((r) => setTimeout(r, 0));
      }
      post({ type: 'done', steps: m.steps });
    } else if (m.type === 'race') {
      if (!flow) throw new Error('no mesh loaded');
      // the set-up counts in the flow's time, as `decflow race` counts it
      const t0 = performance.now();
      if (RaceFlow) {
        racer?.free();
        const mesh = Mesh.fromArrays(flow.positions(), faces);
        try {
          racer = new RaceFlow(mesh, flow.positions(), raceEntry);
        } finally {
          mesh.free();
        }
      }
      const setup = (performance.now() - t0) / 1000;
      let lastReport: FlowReport | undefined;
      const sizes: number[] = [];
      const end = await race(m.seconds, {
        step: () => (racer ? raceReport(racer.step()) : stepOnce(m)),
        now: () => performance.now(),
        done: (report, seconds, spent) => {
          lastReport = { ...report, seconds, race_spent: spent };
          sizes.push(report.step_used ?? m.step);
          sendStep(lastReport, m.colorMap);
          return new Promise((r) => setTimeout(r, 0));
        },
      }, setup);
      const r = lastReport ?? (JSON.parse(flow.state()) as FlowReport);
      const summary: RaceSummary = racer ? raceSummary(racer, end.seconds, end.stopped) : {
        flow: raceEntry,
        steps: end.steps,
        seconds: end.seconds,
        willmore: r.willmore,
        volume: r.volume,
        area: r.area,
        qc_mean: r.qc_mean,
        step_sizes: sizes,
        ...(end.stopped ? { stopped: end.stopped } : {}),
      };
      post({ type: 'race-done', summary });
    }
  } catch (e) {
    post(failure(e, 0));
  }
};
