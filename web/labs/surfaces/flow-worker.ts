// One panel's flow off the main thread: a Worker (web/workers/surface-flow.worker.ts) that owns
// the kernels' SurfaceFlow, the input mesh, the last good state it sent and its last report. A
// failed or cancelled step loses nothing: the panel keeps the last good state. No DOM.
import type { ColorField, FlowOptions, FlowReport, FromWorker, RaceSummary, ToWorker } from '../../workers/surface-flow-protocol';
import type { ErrorCodeName } from '../../generated/choices';
import { compiledSurfaceKernels } from '../../wasm/surface-kernels';
import type { PanelMesh } from './state';

/** Why a flow stopped: the kernels' message and error code (typed across the boundary). */
export interface FlowFailure {
  message: string;
  code?: ErrorCodeName;
  retrySmallerStep: boolean;
}

export interface FlowEvents {
  /** Set up on a mesh (report of step 0, or of the state it resumed from). */
  ready(report: FlowReport): void;
  /** One step done: its report (steps counted from the input) and positions. */
  step(report: FlowReport, positions: Float64Array, field: Float32Array | undefined): void;
  failed(f: FlowFailure): void;
}

export class FlowWorker {
  private worker?: Worker;
  private pending?: () => void;
  /** The running race's summary sink. */
  private raced?: (s: RaceSummary) => void;
  /** The race entry the flow was set up for (`load`'s `race`), kept for a cancel. */
  private raceEntry?: string;
  /** The mesh Reset goes back to. */
  input?: PanelMesh;
  /** Last good state (float64) and the faces it belongs to. */
  current?: PanelMesh;
  report?: FlowReport;
  failed = false;

  constructor(private readonly on: FlowEvents) {}

  /** Start (or restart) on `mesh`; `resume`: it is a later state of the same input (a changed
   *  option or a cancelled step), so the step count goes on. Resolves when the flow is set up. */
  load(mesh: PanelMesh, options: FlowOptions, resume = false, race?: string): Promise<void> {
    this.raceEntry = race;
    if (!resume) {
      this.input = mesh;
      this.report = undefined;
    }
    this.current = mesh;
    this.failed = false;
    this.worker?.terminate();
    const w = (this.worker = new Worker(new URL('../../workers/surface-flow.worker.ts', import.meta.url), { type: 'module' }));
    w.onmessage = (e: MessageEvent<FromWorker>) => this.receive(e.data);
    // A worker whose script did not load reports an error without a message.
    w.onerror = (e) =>
      this.fail({ message: e.message ? `worker error: ${e.message}` : 'could not start the flow worker (its script did not load)', retrySmallerStep: false });
    return new Promise((resolve) => {
      this.settle();
      this.pending = resolve;
      // the page's compiled kernels: the worker instantiates them, no fetch, no compile
      const msg: ToWorker = { type: 'init', positions: mesh.positions.slice(), faces: mesh.faces.slice(), options, module: compiledSurfaceKernels(), race };
      w.postMessage(msg);
    });
  }

  /** Run `steps` steps of `step` (the flow's scale-free unit); resolves after the last one or a
   *  failure. Does nothing once failed. */
  run(step: number, adaptive: boolean, steps: number, colorMap: ColorField): Promise<void> {
    if (!this.worker || this.failed) return Promise.resolve();
    return new Promise<void>((resolve) => {
      this.settle();
      this.pending = resolve;
      const msg: ToWorker = { type: 'run', step, adaptive, steps, colorMap };
      this.worker!.postMessage(msg);
    });
  }

  /** Race for `seconds` of step time (the worker's race loop, web/workers/race-loop.ts); resolves
   *  with the summary, or undefined when the race was cancelled or the worker failed. */
  race(seconds: number, step: number, adaptive: boolean, colorMap: ColorField): Promise<RaceSummary | undefined> {
    if (!this.worker || this.failed) return Promise.resolve(undefined);
    return new Promise((resolve) => {
      this.settle();
      let summary: RaceSummary | undefined;
      this.raced = (s) => (summary = s);
      this.pending = () => resolve(summary);
      const msg: ToWorker = { type: 'race', seconds, step, adaptive, colorMap };
      this.worker!.postMessage(msg);
    });
  }

  /** Stop a running step now: the worker is replaced by a fresh one on the last good state. */
  cancel(options: FlowOptions): Promise<void> {
    this.settle();
    if (!this.current) return Promise.resolve();
    return this.load(this.current, options, true, this.raceEntry);
  }

  get busy(): boolean {
    return this.pending !== undefined;
  }

  private settle(): void {
    const p = this.pending;
    this.pending = undefined;
    p?.();
  }

  private receive(m: FromWorker): void {
    if (m.type === 'ready') {
      // a resumed flow keeps its step count and history; a new one starts at its step 0
      if (!this.report) this.report = m.report;
      this.on.ready(this.report);
      this.settle();
    } else if (m.type === 'step') {
      this.report = { ...m.report, step: (this.report?.step ?? 0) + 1 };
      this.current = { positions: m.positions, faces: this.current!.faces };
      this.on.step(this.report, m.positions, m.field);
    } else if (m.type === 'done') {
      this.settle();
    } else if (m.type === 'race-done') {
      this.raced?.(m.summary);
      this.raced = undefined;
      this.settle();
    } else if (m.type === 'error') {
      this.fail({ message: m.message, code: m.code, retrySmallerStep: m.retrySmallerStep ?? false });
    }
  }

  private fail(f: FlowFailure): void {
    this.failed = true;
    this.on.failed(f);
    this.settle();
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = undefined;
    this.settle();
  }
}
