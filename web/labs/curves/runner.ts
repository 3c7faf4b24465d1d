// One flow of one panel: the kernels' CurveFlow, its step size, its last report, its history, and
// why it stopped (a blow-up keeps the last good curve). No DOM.
//
// Positions flow step size: a fraction of the maximum stable step τ_max ≈ 2/λ_max(Hess E), which
// scales with the shortest edge cubed (docs/curves.md#curve-stable-step). The flow shortens and lengthens edges, so
// a τ_max computed once goes stale within a few steps on noisy curves; the runner re-estimates it
// (kernels' tauMax, a power iteration) periodically and whenever the shortest edge has shrunk by
// 20 %, and in between scales the estimate by (h_min/h_min at the estimate)³.
import type { CurveKernels } from '../../wasm/curve-kernels';
import { guardWith } from '../../wasm/guard';
import { minEdgeLength } from './geometry';
import { History } from './history';
import type { FlowName } from './settings';

type FlowKernels = Pick<CurveKernels, 'CurveFlow' | 'takeLastPanic'>;
type Flow = InstanceType<CurveKernels['CurveFlow']>;

export interface Report {
  step: number;
  energy: number;
  length: number;
  closure_error: number;
  turning_number: number;
  max_edge_length_change: number;
}

/** Re-estimate τ_max at least this often (steps) … */
export const REESTIMATE_EVERY = 300;
/** … and when the shortest edge falls below this fraction of its value at the last estimate. */
export const REESTIMATE_SHRINK = 0.8;

/** The kernels' report (JSON, the CLI's keys). */
export function toReport(json: string): Report {
  return JSON.parse(json) as Report;
}

export class FlowRunner {
  readonly history = new History();
  report: Report;
  /** The raw τ of the last step (world units for the positions flow). */
  tau = 0;
  /** Why the flow stopped, if it did. */
  error?: string;
  private flow: Flow;
  private points?: Float64Array;
  private est = { tauMax: 0, hMin: 0, atStep: -Infinity };

  constructor(private readonly k: FlowKernels, readonly name: FlowName, readonly initial: Float64Array) {
    this.flow = this.guard('starting the flow', () => new k.CurveFlow(initial, JSON.stringify({ flow: name })));
    this.report = toReport(this.flow.report());
    this.history.push(0, this.report, true);
  }

  /** A call into the kernels; a panic becomes an Error with its message (web/wasm/guard.ts). */
  private guard<T>(what: string, f: () => T): T {
    return guardWith(this.k, what, f);
  }

  /** The current points (cached until the next step). */
  current(): Float64Array {
    this.points ??= this.guard('reading the curve', () => this.flow.points());
    return this.points;
  }

  /** The raw τ for the next step, from the scale-free setting (fraction of τ_max, or τ itself). */
  rawTau(setting: number): number {
    if (this.name !== 'positions') return setting;
    const h = minEdgeLength(this.current());
    const e = this.est;
    if (this.report.step - e.atStep >= REESTIMATE_EVERY || h < REESTIMATE_SHRINK * e.hMin) {
      e.tauMax = this.guard('estimating the stable step', () => this.flow.tauMax());
      e.hMin = h;
      e.atStep = this.report.step;
    }
    return setting * e.tauMax * Math.min(1, (h / e.hMin) ** 3);
  }

  /** Current τ_max estimate of the positions flow (0 before the first step). */
  get tauMax(): number {
    return this.est.tauMax;
  }

  /** Run up to `count` steps; returns how many were taken (fewer when the flow stopped). */
  advance(count: number, setting: number): number {
    let done = 0;
    while (done < count && this.error === undefined) {
      const tau = this.rawTau(setting);
      try {
        const r = this.guard('a flow step', () => this.flow.step(tau));
        this.tau = tau;
        this.points = undefined;
        this.report = toReport(r);
        this.history.push(this.report.step, this.report);
        done++;
      } catch (e) {
        this.error = `Stopped at step ${this.report.step + 1}: ${e instanceof Error ? e.message : String(e)}. The last good curve is shown; Reset starts again.`;
      }
    }
    return done;
  }

  free(): void {
    this.flow.free();
  }
}
