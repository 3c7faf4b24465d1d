// Messages between the Surfaces lab and its flow workers (one worker per panel). The option names
// and value types are the kernels' (web/generated/choices.ts).
import type { ConformalConstraintsName, EigenMethodName, ErrorCodeName, LaplacianName, NormalizationName, SolverName, SurfaceFieldName } from '../generated/choices';

/** Implicit MCF's options (the kernels' McfOptions, camelCase). */
export interface McfFlowOptions {
  flow: 'mcf';
  laplacian: LaplacianName;
  fixedLaplacian: boolean;
  normalize: NormalizationName;
  fixBoundary: boolean;
  solver: SolverName;
}

/** The conformal flow's options (the kernels' ConformalOptions, camelCase; each optional). */
export interface ConformalFlowOptions {
  flow: 'conformal';
  eigen?: { method?: EigenMethodName };
  /** The constraint set (the kernels' `conformal_constraints` choice). */
  constraints?: ConformalConstraintsName;
}

/** Explicit (forward Euler) MCF's options: MCF's keys without the solver (the kernels' McfOptions;
 *  the step is a fraction of the stable limit, docs/mcf.md#mcf-explicit). */
export interface ExplicitMcfFlowOptions {
  flow: 'explicit-mcf';
  laplacian: LaplacianName;
  fixedLaplacian: boolean;
  normalize: NormalizationName;
  fixBoundary: boolean;
}

/** The options object the kernels' SurfaceFlow takes: the flow and its options. */
export type FlowOptions = McfFlowOptions | ConformalFlowOptions | ExplicitMcfFlowOptions;

/** One step's numbers (the kernels' JSON report plus the wall time of the step). */
export interface FlowReport {
  step: number;
  volume: number;
  area: number;
  willmore: number;
  qc_mean?: number;
  qc_max?: number;
  eigen_residual?: number;
  solver?: string;
  cg_iterations?: number;
  symbolic_reused?: boolean;
  seconds?: number;
  h2?: number;
  /** MCF: faces with a corner angle below 1° after the step. */
  slivers?: number;
  /** MCF: faces turned over (normal by more than 90°) in the step. */
  turned_over?: number;
  /** MCF: set while the triangulation degrades (the flow stops when it breaks down). */
  quality_warning?: string | null;
  /** Adaptive step: the step size that worked, and how often it was halved to get there. */
  step_used?: number;
  halvings?: number;
  /** Race: the budget spent so far (the sum of the step times, seconds). */
  race_spent?: number;
}

/** The end of a race (seed Figure 3): the values after the last step, as the CLI's
 *  `decflow race --json` gives them per flow; `stopped` says why a flow ended early. */
export interface RaceSummary {
  flow: string;
  steps: number;
  seconds: number;
  willmore: number;
  volume: number;
  area: number;
  qc_mean?: number;
  step_sizes?: number[];
  stopped?: string;
}

export type ColorField = 'none' | SurfaceFieldName;

export type ToWorker =
  /** `module`: the kernels wasm compiled by the page (the worker instantiates it instead of
   *  fetching and compiling its own copy). */
  | { type: 'init'; positions: Float64Array; faces: Uint32Array; options: FlowOptions; module?: WebAssembly.Module; race?: string }
  /** `step` in the flow's scale-free unit (multiples of its time unit: h² or 1 for MCF, τ for the
   *  conformal flow); `adaptive`: retry a refused step with the step halved and go on at it. */
  | { type: 'run'; step: number; adaptive: boolean; steps: number; colorMap: ColorField }
  /** The race: step until `seconds` of step time are spent (a step whose predicted time, the
   *  last one's, would overrun by more than 10 % is not started), each step streamed back, then
   *  'race-done'. `step`/`adaptive` as in 'run', for a flow without the kernels' race stepper. */
  | { type: 'race'; seconds: number; step: number; adaptive: boolean; colorMap: ColorField };

export type FromWorker =
  | { type: 'ready'; report: FlowReport; field?: Float32Array }
  | { type: 'step'; report: FlowReport; positions: Float64Array; field?: Float32Array }
  | { type: 'done'; steps: number }
  | { type: 'race-done'; summary: RaceSummary }
  | { type: 'error'; message: string; step: number; code?: ErrorCodeName; retrySmallerStep?: boolean };
